"""Structural zero roots set apart exactly: the remaining roots and the steady-state gain.

The generalized null space ``N = ker A^k`` of the state matrix (rigid-body
positions, headings: the structural zero roots) and the range ``R = range A^k``
are complementary invariant subspaces, so in the basis ``T = [N, R]`` the state
matrix is block diagonal, ``A -> diag(A_N, A_R)`` with ``A_N`` nilpotent.  Hence

* the other roots are the eigenvalues of ``A_R`` alone (rounding no longer moves
  a small root beside a Jordan block of zeros, which double precision would
  resolve only to ``sqrt(eps ||A||)``);
* ``G(s) = C_N (sI - A_N)^-1 B_N + C_R (sI - A_R)^-1 B_R + D``, where the first
  term is the finite sum ``sum_j C_N A_N^j B_N / s^(j+1)``.  When all those Markov
  parameters vanish the zero roots are uncontrollable or unobservable (EoM's
  ``minreal`` removes them) and the steady-state gain is ``D - C_R A_R^-1 B_R``.

``N`` and the left null space (``R`` is its orthogonal complement) are found
by the rank tests of :func:`~symeom.analysis.stability.structural_zero_roots`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from scipy.linalg import null_space

from ..errors import ModelError
from ._core import linear_system, model_parameters

__all__ = ["nonzero_roots", "steady_state_gain", "zero_subspace"]


def zero_subspace(A: np.ndarray, rtol: float = 1e-11) -> np.ndarray:
    """Orthonormal basis (n, z) of ``ker A^k``, the structural zero roots' subspace."""
    a = np.asarray(A, dtype=float)
    n = a.shape[0]
    tol = rtol * n * max(np.linalg.norm(a, 2) if n else 0.0, np.finfo(float).tiny)
    basis = np.zeros((n, 0))
    while basis.shape[1] < n:
        proj = a - basis @ (basis.T @ a)
        _, sv, vt = np.linalg.svd(proj)
        dim = int(np.sum(sv <= tol))
        if dim <= basis.shape[1]:
            break
        basis = vt[n - dim:].T
    return basis


def _split(A: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """``(T, A_N, A_R, z)`` with ``T = [N, R]`` (see the module docstring)."""
    N = zero_subspace(A)
    z = N.shape[1]
    L = zero_subspace(A.T)
    R = null_space(L.T) if z else np.eye(A.shape[0])
    T = np.hstack([N, R])
    At = np.linalg.solve(T, A @ T)
    return T, At[:z, :z], At[z:, z:], z


def nonzero_roots(A: np.ndarray, rtol: float = 1e-11) -> np.ndarray:
    """The eigenvalues of ``A`` without its structural zero roots (see the module docstring).

    Parameters
    ----------
    A : ndarray, shape (n, n)
    rtol : float
        Relative tolerance of the rank tests (on the balanced ``A``).

    Returns
    -------
    ndarray, shape (n - z,), complex

    Examples
    --------
    >>> A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -2.0]])
    >>> nonzero_roots(A).round(12).tolist()
    [(-2+0j)]
    """
    from scipy.linalg import matrix_balance

    a = np.asarray(A, dtype=float)
    if a.shape[0] == 0 or not np.isfinite(a).all():
        return np.full(a.shape[0], np.nan, complex)
    a = matrix_balance(a, permute=False, separate=False)[0]
    N = zero_subspace(a, rtol)
    if N.shape[1] == 0:
        return np.linalg.eigvals(a).astype(complex)
    W = null_space(N.T)  # A N in span N: W^T A W holds the other roots
    return np.linalg.eigvals(W.T @ a @ W).astype(complex)


def steady_state_gain(sys_or_compiled: Any, *, rtol: float = 1e-8,
                      params: Mapping[str, Any] | None = None, **kwargs: Any
                      ) -> np.ndarray:
    """Steady-state gain (outputs x inputs), structural zero roots removed when they
    do not reach the outputs (EoM: the gain of the minimal realization).

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    rtol : float
        A Markov parameter ``C_N A_N^j B_N`` below ``rtol (|C| |B| + |D|)`` is zero.
    params : mapping, optional
        Scalar parameter values of a compiled model.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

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
    params = model_parameters(steady_state_gain, sys_or_compiled, params, kwargs, locals())
    lin = linear_system(sys_or_compiled, None, None, params=params)
    A, B, C, D = (np.asarray(m, dtype=float) for m in (lin.A, lin.B, lin.C, lin.D))
    T, A_N, A_R, z = _split(A)
    Bt = np.linalg.solve(T, B)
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
