"""Structural zero roots set apart exactly: their count, the other roots and modes, the gain.

Which roots are structural zeros (rigid-body positions, headings: roots that are
zero for every parameter value) is decided in one place,
:func:`symeom.numeric.eigen._deflation` (states whose row or column vanishes at
rounding level, then a null space at 16 ulps), the same rule that gives the
compiled models' eigenvalues.  This module builds on that count ``z``:

* the other roots are the eigenvalues of the deflated block (rounding no longer
  moves a small root beside a Jordan block of zeros, which double precision would
  resolve only to ``sqrt(eps ||A||)``);
* the generalized null space ``N = ker A^k`` and a complementary invariant
  subspace ``R`` come from the real Schur form ordered so that the ``z`` roots
  nearest zero lead, ``Q^T A Q = [[A_N, X], [0, A_R]]``, and a Sylvester equation
  that removes ``X``; in the basis ``T = [N, R]`` the state matrix is
  ``diag(A_N, A_R)`` with ``A_N`` nilpotent (to rounding);
* ``G(s) = C_N (sI - A_N)^-1 B_N + C_R (sI - A_R)^-1 B_R + D``, where the first
  term is the finite sum ``sum_j C_N A_N^j B_N / s^(j+1)``.  When all those Markov
  parameters vanish the zero roots are uncontrollable or unobservable (EoM's
  ``minreal`` removes them) and the steady-state gain is ``D - C_R A_R^-1 B_R``;
* the modes of the other roots are the eigenvectors of ``A_R`` taken back through
  ``T`` (what the report's mode shapes, rotation centres and animation show).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.linalg import matrix_balance, qr, schur, solve_sylvester
from scipy.optimize import linear_sum_assignment

from ..errors import ModelError
from ..numeric.eigen import _deflation
from ._core import linear_system

__all__ = ["nonzero_modes", "nonzero_roots", "steady_state_gain", "structural_zero_count",
           "zero_subspace"]


def structural_zero_count(A: np.ndarray) -> int:
    """Number of structural zero roots of one finite real square matrix ``A``.

    Examples
    --------
    A heading that feeds a lateral position (a Jordan block of two zeros) beside a
    damped yaw rate:

    >>> structural_zero_count(np.array([[0, 5.0, 0], [0, 0, 1.0], [0, 0, -2.0]]))
    2
    """
    a = np.asarray(A, dtype=float)
    return _deflation(a)[1] if a.size else 0


def _split(A: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, int]:
    """``(T, T^-1, A_N, A_R, z)`` with ``T^-1 A T = diag(A_N, A_R)`` (module docstring)."""
    n = A.shape[0]
    z = structural_zero_count(A)
    scale = matrix_balance(A, permute=False, separate=True)[1][0]
    Ab = A / scale[:, None] * scale[None, :]  # D^-1 A D, exact (powers of two)
    if z == 0:
        return np.diag(scale), np.diag(1.0 / scale), np.zeros((0, 0)), Ab, 0
    if z == n:
        return np.diag(scale), np.diag(1.0 / scale), Ab, np.zeros((0, 0)), n
    size = np.sort(np.abs(np.linalg.eigvals(Ab)))
    # between the z-th and the next modulus: the z roots nearest zero lead
    cut = np.sqrt(size[z - 1] * size[z]) if size[z - 1] > 0 else 0.5 * size[z]
    Tq, Q, sdim = schur(Ab, output="real", sort=lambda re, im: np.hypot(re, im) <= cut)
    if sdim != z:
        raise ModelError(None, f"the {z} structural zero roots cannot be separated from "
                               "the others (a root as small as they are)")
    X = solve_sylvester(Tq[:z, :z], -Tq[z:, z:], -Tq[:z, z:])
    S = np.eye(n)
    S[:z, z:] = X
    Si = np.eye(n)
    Si[:z, z:] = -X
    T = (scale[:, None] * Q) @ S
    Ti = Si @ (Q.T / scale[None, :])
    return T, Ti, Tq[:z, :z], Tq[z:, z:], z


def zero_subspace(A: np.ndarray) -> np.ndarray:
    """Orthonormal basis (n, z) of ``ker A^k``, the structural zero roots' subspace.

    Examples
    --------
    >>> N = zero_subspace(np.array([[0, 5.0, 0], [0, 0, 1.0], [0, 0, -2.0]]))
    >>> N.shape, bool(np.allclose(np.abs(N[2]), 0))
    ((3, 2), True)
    """
    a = np.asarray(A, dtype=float)
    if a.size == 0:
        return np.zeros((0, 0))
    T, _, _, _, z = _split(a)
    return qr(T[:, :z], mode="economic")[0] if z else np.zeros((a.shape[0], 0))


def nonzero_roots(A: np.ndarray) -> np.ndarray:
    """The eigenvalues of ``A`` without its structural zero roots (see the module docstring).

    Parameters
    ----------
    A : ndarray, shape (n, n)

    Returns
    -------
    ndarray, shape (n - z,), complex
        NaN (all ``n``) when ``A`` is not finite.

    Examples
    --------
    >>> A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -2.0]])
    >>> nonzero_roots(A).round(12).tolist()
    [(-2+0j)]
    """
    a = np.asarray(A, dtype=float)
    if a.shape[0] == 0 or not np.isfinite(a).all():
        return np.full(a.shape[0], np.nan, complex)
    B = _deflation(a)[0]
    return np.linalg.eigvals(B).astype(complex) if B.size else np.zeros(0, complex)


def nonzero_modes(A: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
    """The roots other than the structural zeros, their eigenvectors, and the count ``z``.

    Parameters
    ----------
    A : ndarray, shape (n, n), finite

    Returns
    -------
    roots : ndarray, shape (n - z,), complex
        :func:`nonzero_roots` [1/s], unsorted (:func:`~symeom.analysis.modal_order`
        gives the modal table's order).
    vectors : ndarray, shape (n, n - z), complex
        ``A v = s v`` for each root (unit length), in the state coordinates.
    z : int
        Number of structural zero roots.

    Examples
    --------
    >>> A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -2.0]])
    >>> s, v, z = nonzero_modes(A)
    >>> s.round(12).tolist(), z, bool(np.allclose(A @ v, v * s))
    ([(-2+0j)], 2, True)
    """
    a = np.asarray(A, dtype=float)
    roots = nonzero_roots(a)
    try:
        T, _, _, A_R, z = _split(a)
        lam, W = np.linalg.eig(A_R)
        V = T[:, z:] @ W
    except ModelError:  # a root as small as the zeros: the vectors of A itself, paired
        z = a.shape[0] - roots.size
        lam, V = np.linalg.eig(a)
    if roots.size == 0:
        return roots, np.zeros((a.shape[0], 0), complex), z
    V = V / np.linalg.norm(V, axis=0)[None, :]
    rows, cols = linear_sum_assignment(np.abs(roots[:, None] - lam[None, :]))
    return roots, V[:, cols[np.argsort(rows)]], z


def steady_state_gain(sys_or_compiled: Any, *, rtol: float = 1e-8, **params: Any
                      ) -> np.ndarray:
    """Steady-state gain (outputs x inputs), structural zero roots removed when they
    do not reach the outputs (EoM: the gain of the minimal realization).

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    rtol : float
        A Markov parameter ``C_N A_N^j B_N`` below ``rtol (|C| |B| + |D|)`` is zero.
    **params
        Scalar parameter values of a compiled model.

    Raises
    ------
    ModelError
        When a zero root reaches the outputs: the gain is infinite.

    Examples
    --------
    A mass on a damper (a position that drifts) seen through its velocity:

    >>> import control
    >>> sys = control.ss([[0, 1], [0, -2.0]], [[0], [1.0]], [[0, 1.0]], [[0]])
    >>> steady_state_gain(sys).tolist()
    [[0.5]]
    """
    lin = linear_system(sys_or_compiled, None, None, **params)
    A, B, C, D = (np.asarray(m, dtype=float) for m in (lin.A, lin.B, lin.C, lin.D))
    T, Ti, A_N, A_R, z = _split(A)
    Bt = Ti @ B
    Ct = C @ T
    scale = np.linalg.norm(C) * np.linalg.norm(B) + np.linalg.norm(D)
    power = np.eye(z)
    for _ in range(z):  # A_N is nilpotent: z Markov parameters say it all
        markov = Ct[:, :z] @ power @ Bt[:z]
        if np.abs(markov).max(initial=0.0) > rtol * max(scale, np.finfo(float).tiny):
            raise ModelError(None, "a zero root (rigid-body mode or integrator) reaches the "
                                   "outputs: the steady-state gain is infinite")
        power = power @ A_N
    return D - Ct[:, z:] @ np.linalg.solve(A_R, Bt[z:])
