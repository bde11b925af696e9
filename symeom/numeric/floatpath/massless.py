"""Massless coordinates in floats: first-order, condensed, or split between the two.

The float form of :mod:`symeom.symbolic.massless` (its docstring gives the equations):
the same three cases in the same order, the same coordinates kept, the same errors,
the same record (:class:`~symeom.symbolic.reduced.ReducedEquations`, of arrays).
Only the decisions differ: a coordinate is massless when its row and column of ``M``
are zero to rounding relative to the terms they were summed from, and ranks and null
spaces follow :mod:`.rank`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from itertools import combinations

import numpy as np

from ...errors import ModelError, UnderconstrainedError
from ...symbolic.massless import refuse_all_massless
from ...symbolic.reduced import ReducedEquations
from .rank import is_negligible, rank

__all__ = ["eliminate_massless"]


def eliminate_massless(M: np.ndarray, M_terms: np.ndarray, C: np.ndarray, K: np.ndarray,
                       F: np.ndarray, G: np.ndarray, names: list[str], nonholonomic: bool,
                       body_of: Callable[[str], str | None]) -> ReducedEquations | None:
    """Reduce the massless coordinates of holonomic equations; None if there are none.

    ``M_terms`` holds, entry by entry, the sums of absolute values ``M`` was summed
    from: a coordinate is massless when its row and column of ``M`` are zero to
    rounding relative to them (so a small mass is a mass, whatever the other bodies
    weigh).  ``body_of(coordinate)`` names a coordinate's body for error messages.
    """
    def negligible(i: int) -> bool:
        size = max(float(M_terms[i].max(initial=0.0)), float(M_terms[:, i].max(initial=0.0)))
        return size == 0.0 or (is_negligible(M[i], size) and is_negligible(M[:, i], size))

    n = M.shape[0]
    Z = [i for i in range(n) if negligible(i)]
    if not Z:
        return None
    if len(Z) == n:
        free = [names[i] for i in range(n) if not np.any(C[i]) and not np.any(K[i])]
        refuse_all_massless(free, names, all_damped=rank(C) == n,
                            has_stiffness=bool(np.any(K)), body_of=body_of)
    X = [i for i in range(n) if i not in Z]
    label = ", ".join(repr(names[i]) for i in Z)
    if nonholonomic:
        raise ModelError(None, f"massless coordinate(s) {label} together with nonholonomic "
                               "constraints are not supported: give the body a mass, or "
                               "constrain the coordinate")
    fscale = max(float(np.abs(np.hstack([F, G])).max(initial=0.0)), 1e-300)
    forced = not is_negligible(F[Z], fscale)
    if not is_negligible(G[Z], fscale):
        raise ModelError(None, f"the rate of an input acts directly on the massless "
                               f"coordinate(s) {label} (an inerter or damper actuator): its "
                               "motion would follow the input's rate; not supported: move "
                               "the actuator to a body with mass")
    Czz = C[np.ix_(Z, Z)]
    if rank(Czz) == len(Z):
        return _first_order(M, C, K, F, G, names, Z, X, forced)
    cscale = max(float(np.abs(C).max(initial=0.0)), 1e-300)
    if is_negligible(C[Z], cscale) and is_negligible(C[:, Z], cscale):
        return _condensed(M, C, K, F, G, names, Z, X, forced, body_of)
    split = _split_quasi_static(M, C, K, F, G, Z, cscale)
    if split is None:
        raise ModelError(None, f"the massless coordinate(s) {label} are damped in some "
                               "directions only, and their damping does not separate a "
                               "quasi-static part: not supported; give them mass, or damping "
                               "in every direction")
    kept, P, H, (Mk, Ck, Kk, Fk, Gk) = split
    inner = eliminate_massless(Mk, M_terms[np.ix_(kept, kept)], Ck, Kk, Fk, Gk,
                               [names[i] for i in kept], nonholonomic, body_of)
    if inner is None or inner.condensed:
        raise ModelError(None, f"the massless coordinate(s) {label}: no first-order part "
                               "after the quasi-static one (not supported)")
    return replace(inner, P=P, H=H)


def _first_order(M: np.ndarray, C: np.ndarray, K: np.ndarray, F: np.ndarray, G: np.ndarray,
                 names: list[str], Z: list[int], X: list[int], forced: bool
                 ) -> ReducedEquations:
    """Damped massless coordinates: ``z' = -Czz^-1 (Czx x' + Kz q) + Czz^-1 Fz u``."""
    n, nx = M.shape[0], len(X)
    sol = np.linalg.solve(C[np.ix_(Z, Z)], np.hstack([-C[np.ix_(Z, X)], -K[Z], F[Z]]))
    Sz, Rz, Bz = sol[:, :nx], sol[:, nx : nx + n], sol[:, nx + n :]
    R, S = np.zeros((n, n)), np.zeros((n, nx))
    S[X, np.arange(nx)] = 1.0
    R[Z], S[Z] = Rz, Sz
    Cxz = C[np.ix_(X, Z)]
    Fq = None
    Fx = F[X]
    if forced:  # the bodies feel Cxz z', whose input part moves to their F
        Fq = np.zeros((n, F.shape[1]))
        Fq[Z] = Bz
        Fx = Fx - Cxz @ Bz
    return ReducedEquations(list(names), [f"{names[i]}_dot" for i in X], M[np.ix_(X, X)],
                           C[np.ix_(X, X)] + Cxz @ Sz, K[X] + Cxz @ Rz, Fx, G[X], R, S,
                           np.eye(n), None, Fq)


def _condensed(M: np.ndarray, C: np.ndarray, K: np.ndarray, F: np.ndarray, G: np.ndarray,
               names: list[str], Z: list[int], X: list[int], forced: bool,
               body_of: Callable[[str], str | None]) -> ReducedEquations:
    """Undamped massless coordinates: ``z = -Kzz^-1 Kzx x + Kzz^-1 Fz u``."""
    n, nx = M.shape[0], len(X)
    Kzz = K[np.ix_(Z, Z)]
    if rank(Kzz) < len(Z):
        free = [names[i] for i in Z if not np.any(K[i])] or [names[Z[0]]]
        raise UnderconstrainedError(
            body_of(free[0]), f"massless body with coordinate '{free[0]}' that neither the "
                              "constraints nor any stiffness or damping determine: "
                              "constrain it, or give it mass")
    P = np.zeros((n, nx))
    P[X, np.arange(nx)] = 1.0
    sol = np.linalg.solve(Kzz, np.hstack([-K[np.ix_(Z, X)], F[Z]]))
    P[Z] = sol[:, :nx]
    H = None
    Fx = P.T @ F
    if forced:  # q_all = P q + H u: the bodies feel F_x - K_xz Kzz^-1 F_z
        H = np.zeros((n, F.shape[1]))
        H[Z] = sol[:, nx:]
        Fx = F[X] - K[np.ix_(X, Z)] @ H[Z]
    return ReducedEquations([names[i] for i in X], [f"{names[i]}_dot" for i in X],
                           P.T @ M @ P, P.T @ C @ P, P.T @ K @ P, Fx, P.T @ G,
                           np.zeros((nx, nx)), np.eye(nx), P, H)


def _split_quasi_static(M: np.ndarray, C: np.ndarray, K: np.ndarray, F: np.ndarray,
                        G: np.ndarray, Z: list[int], cscale: float) -> tuple | None:
    """Massless coordinates damped in some directions only: condense the undamped ones.

    The float form of the exact path's ``_split_quasi_static`` (same ``N``, normalized
    to ``I`` on the same ``d`` coordinates ``Zs``, the last indices first): returns the
    kept indices, ``P``, ``H`` (None without input) and the kept equations
    ``(M, C, K, F, G)``, or None when the damping does not separate such directions.
    """
    n = M.shape[0]
    CZ = C[:, Z]
    r = rank(CZ)
    d = len(Z) - r
    if d == 0:
        return None
    Nz = np.linalg.svd(CZ)[2][r:].T  # (len(Z), d): the motions no damper feels
    for Zs_local in combinations(reversed(range(len(Z))), d):
        block = Nz[list(Zs_local)]
        if rank(block) == d:
            break
    else:
        return None
    Nz = Nz @ np.linalg.inv(block)
    N = np.zeros((n, d))
    N[Z] = Nz
    if not is_negligible(N.T @ C, cscale * float(np.abs(N).max())):
        return None
    Zs = [Z[k] for k in Zs_local]
    kept = [i for i in range(n) if i not in Zs]
    P0 = np.zeros((n, len(kept)))
    P0[kept, np.arange(len(kept))] = 1.0
    NtK = N.T @ K
    W = np.linalg.solve(NtK @ N, np.hstack([-NtK @ P0, N.T @ F]))
    P = P0 + N @ W[:, : len(kept)]
    Hw = N @ W[:, len(kept) :]
    # an input moves the static directions where it loads them (N^T F), as N^T K N is regular
    NtF = N.T @ F
    H = None if is_negligible(NtF, float(np.abs(N).max()) * float(np.abs(F).max(initial=0.0))
                              ) else Hw
    Kk = K[kept]
    Fk = F[kept] - Kk @ Hw if H is not None else F[kept]
    return kept, P, H, (M[np.ix_(kept, kept)], C[np.ix_(kept, kept)], Kk @ P, Fk, G[kept])
