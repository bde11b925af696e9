"""Mode shapes, steady-state gains, transmission zeros and Hankel singular values.

Mode shapes are scaled as EoM does (largest entry 0.5) and listed in the order
of :func:`~.modal.modal_table`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.linalg

from ._core import as_linear_system, linear_system, resolve_indices
from .deflation import nonzero_modes
from .modal import IMAG_TOL, modal_order

__all__ = ["ModeShapes", "dc_gain", "hankel_singular_values", "mode_shapes",
           "transmission_zeros"]


@dataclass
class ModeShapes:
    """Eigenvectors restricted to coordinates, EoM normalisation.

    Attributes
    ----------
    eigenvalues : ndarray, shape (n,)
        In :func:`modal_order` (the same order as :func:`modal_table`).
    shapes : ndarray of complex, shape (nq, n)
        Column ``j`` is the mode shape of ``eigenvalues[j]`` on ``coordinates``, divided
        (complex division) so that its largest-magnitude entry equals exactly 0.5.
    coordinates : list of str
        Names of the rows of ``shapes``.
    """

    eigenvalues: np.ndarray
    shapes: np.ndarray
    coordinates: list[str]

    def __repr__(self) -> str:
        lines = ["ModeShapes"]
        head = f"{'':>14}" + "".join(
            f"{'mode ' + str(j + 1):>24}" for j in range(len(self.eigenvalues))
        )
        lines.append(head)
        lines.append(
            f"{'eigenvalue':>14}"
            + "".join(f"{s.real:>11.4g}{s.imag:>+11.4g}j  " for s in self.eigenvalues)
        )
        for name, row in zip(self.coordinates, self.shapes, strict=True):
            lines.append(
                f"{name:>14}" + "".join(f"{v.real:>11.4g}{v.imag:>+11.4g}j  " for v in row)
            )
        return "\n".join(lines)


def _default_coordinates(states: Sequence[str]) -> list[int]:
    n = len(states)
    rates = {s[: -len("_dot")] for s in states if s.endswith("_dot")}
    pos = [i for i, s in enumerate(states) if s in rates]
    if pos:
        return pos
    if n % 2 == 0:
        return list(range(n // 2))
    return list(range(n))


def mode_shapes(
    sys_or_compiled: Any,
    coordinates: Sequence[str | int] | None = None,
    *,
    imag_tol: float = IMAG_TOL,
    deflate: bool = False,
    **params: Any,
) -> ModeShapes:
    """Mode shapes on the position coordinates, largest entry scaled to 0.5 (EoM).

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    coordinates : list of str or int, optional
        States to keep.  Default: the states ``q`` whose rate ``q_dot`` is also a state;
        if there are none, the first ``n/2`` states (``n`` even) or all states (``n`` odd).
    imag_tol : float
        Real-root tolerance used for ordering.
    deflate : bool, default False
        Leave out the structural zero roots (rigid-body positions, headings): the
        modes of :func:`~symeom.analysis.deflation.nonzero_modes` only.
    **params
        Scalar parameter values of a compiled model.

    Returns
    -------
    ModeShapes
        Columns in the :func:`modal_table` order.  Each column is the eigenvector restricted
        to ``coordinates`` divided by ``2 v[k]`` where ``k`` is its largest-magnitude entry,
        so the largest entry is ``0.5 + 0j`` and relative phases are preserved.

    Examples
    --------
    >>> import control
    >>> sys = control.ss([[0, 1], [-4, -0.4]], [[0], [4]], [[1, 0]], [[0]],
    ...                  states=["x", "x_dot"])
    >>> ms = mode_shapes(sys)
    >>> ms.coordinates, complex(ms.shapes[0, 0])
    (['x'], (0.5+0j))
    """
    lin = linear_system(sys_or_compiled, [], [], **params)  # only A is needed
    lin.require_unbatched("mode_shapes")
    if deflate:
        lam, V, _ = nonzero_modes(lin.A)
    else:
        lam, V = np.linalg.eig(lin.A)
    order = modal_order(lam, imag_tol)
    lam, V = lam[order], V[:, order]
    if coordinates is None:
        idx = _default_coordinates(lin.states)
    else:
        idx = resolve_indices(list(coordinates), lin.states, "state")
    Q = V[idx, :]
    k = np.argmax(np.abs(Q), axis=0)
    piv = Q[k, np.arange(Q.shape[1])]
    piv = np.where(piv == 0, 1.0, piv)
    shapes = 0.5 * Q / piv[None, :]
    shapes[k, np.arange(Q.shape[1])] = 0.5  # exact (complex division may round)
    return ModeShapes(lam, shapes, [lin.states[i] for i in idx])


def dc_gain(
    sys_or_compiled: Any,
    inputs: Sequence[str | int] | None = None,
    outputs: Sequence[str | int] | None = None,
    *,
    rcond: float = 1e-12,
    **params: Any,
) -> np.ndarray:
    """Steady-state gain matrix ``-C A^-1 B + D``.

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    inputs, outputs : list of str or int, optional
        Subset (default all).
    rcond : float
        ``A`` is considered singular when ``1 / cond(A) < rcond``.
    **params
        Parameter values of a compiled model (arrays broadcast: result ``S + (ny, nu)``).

    Returns
    -------
    ndarray, shape (ny, nu)
        Rows are outputs, columns inputs, in the units output/input.

    Raises
    ------
    ValueError
        If ``A`` is singular (e.g. rigid-body modes, integrators): the steady-state gain
        does not exist.

    Examples
    --------
    >>> import control
    >>> sys = control.ss([[0, 1], [-4, -0.4]], [[0], [4]], [[1, 0]], [[0]])
    >>> dc_gain(sys)
    array([[1.]])
    """
    lin = linear_system(sys_or_compiled, inputs, outputs, **params)
    A = lin.A
    if A.shape[-1] == 0:
        return np.array(lin.D, dtype=float)
    cond = np.linalg.cond(A)
    if np.any(~np.isfinite(cond)) or np.any(1.0 / cond < rcond):
        raise ValueError(
            "A is singular (condition number "
            f"{np.max(cond):.3g}): the system has a pole at s = 0 (rigid-body mode or "
            "integrator), so the steady-state gain -C A^-1 B + D does not exist"
        )
    return -lin.C @ np.linalg.solve(A, lin.B) + lin.D


def transmission_zeros(
    sys_or_compiled: Any,
    inputs: Sequence[str | int] | None = None,
    outputs: Sequence[str | int] | None = None,
    *,
    max_abs: float = 1e9,
    **params: Any,
) -> np.ndarray:
    """Finite transmission zeros of a square system (EoM ``analyze`` convention).

    The zeros are the finite generalized eigenvalues ``z`` of the pencil
    ``[[A, B], [C, D]] - z [[I, 0], [0, 0]]``.

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    inputs, outputs : list of str or int, optional
        Choose a square subsystem (default all inputs/outputs; must be square).
    max_abs : float
        Generalized eigenvalues with ``|z| >= max_abs`` count as infinite (EoM: 1e9).
    **params
        Scalar parameter values of a compiled model.

    Returns
    -------
    ndarray of complex
        Finite zeros [rad/s], sorted by :func:`modal_order` (may be empty).

    Examples
    --------
    Velocity output of an oscillator has a zero at ``s = 0``:

    >>> import control
    >>> sys = control.ss([[0, 1], [-4, -0.4]], [[0], [4]], [[0, 1]], [[0]])
    >>> np.round(transmission_zeros(sys), 12)
    array([0.+0.j])
    """
    lin = linear_system(sys_or_compiled, inputs, outputs, **params)
    lin.require_unbatched("transmission_zeros")
    n, m, p = lin.A.shape[0], lin.B.shape[1], lin.C.shape[0]
    if m != p:
        raise ValueError(
            f"transmission_zeros needs a square system; got {p} outputs and {m} inputs "
            "(choose inputs=/outputs=)"
        )
    M = np.block([[lin.A, lin.B], [lin.C, lin.D]])
    N = np.zeros_like(M)
    N[:n, :n] = np.eye(n)
    alpha, beta = scipy.linalg.eigvals(M, N, homogeneous_eigvals=True)
    finite = np.abs(beta) > np.abs(alpha) / max_abs
    with np.errstate(divide="ignore", invalid="ignore"):
        z = alpha[finite] / beta[finite]
    z = z[np.isfinite(z) & (np.abs(z) < max_abs)]
    return z[modal_order(z)]


def hankel_singular_values(sys_or_compiled: Any, **params: Any) -> np.ndarray:
    """Hankel singular values of a stable system, descending.

    Computed from the controllability and observability Gramians, the solutions of
    ``A Wc + Wc A^T + B B^T = 0`` and ``A^T Wo + Wo A + C^T C = 0``
    (:func:`scipy.linalg.solve_continuous_lyapunov`); ``sigma_i = sqrt(eig(Wc Wo))``.
    Units are those of output/input (time-domain gain); ``D`` does not enter.

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    **params
        Scalar parameter values of a compiled model.

    Returns
    -------
    ndarray, shape (n,)

    Raises
    ------
    ValueError
        If the system is not asymptotically stable (max Re(s) >= 0).

    Examples
    --------
    ``G = 1/(s + 2)``: one Hankel singular value ``|b c| / (2 a) = 0.25``.

    >>> import control
    >>> hankel_singular_values(control.ss([[-2.0]], [[1.0]], [[1.0]], [[0.0]]))
    array([0.25])
    """
    lin = as_linear_system(sys_or_compiled, **params)
    lin.require_unbatched("hankel_singular_values")
    A, B, C = lin.A, lin.B, lin.C
    lam = np.linalg.eigvals(A)
    if lam.size and np.max(lam.real) >= 0:
        raise ValueError(
            "Hankel singular values need an asymptotically stable system; max Re(s) = "
            f"{np.max(lam.real):.3g} rad/s"
        )
    Wc = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    Wo = scipy.linalg.solve_continuous_lyapunov(A.T, -C.T @ C)
    Wc, Wo = 0.5 * (Wc + Wc.T), 0.5 * (Wo + Wo.T)
    # sqrt(eig(Wc Wo)) via the symmetric product Lc^T Wo Lc (better conditioned)
    w, U = np.linalg.eigh(Wc)
    Lc = U * np.sqrt(np.clip(w, 0.0, None))
    hsv2 = np.linalg.eigvalsh(Lc.T @ Wo @ Lc)
    return np.sqrt(np.clip(hsv2, 0.0, None))[::-1]
