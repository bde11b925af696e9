"""Massless coordinates: first-order or quasi-static instead of second-order.

A coordinate with no mass of its own (a massless node between a spring and a
damper, eom_pkg's ``freqdamp``) has no acceleration term; its row of the
equations of motion is a force balance::

    C_zx v_x + C_zz z' + K_zq q = F_z u + G_z u'        (M_zz = 0, M_zx = 0)

* With damping on it (``C_zz`` non-singular) it is a *first-order* coordinate:
  ``z' = -C_zz^-1 (C_zx v_x + K_zq q - F_z u)``, which is the kinematic form
  ``q' = R q + S v + Fq u`` with the speeds ``v = x'`` of the massive coordinates
  only (``Fq = 0`` unless an input acts on ``z``: a steer force at a compliant
  massless wheel); the bodies feel ``C_xz z'``, whose input part moves to their
  ``F``.
* With only springs on it (``C`` has no entry in its rows and columns) it
  follows the others quasi-statically, ``z = -K_zz^-1 K_zx x`` (static
  condensation), and drops out of the coordinates.

* Damped in some directions only (``C N = 0`` for some motions ``N`` of the
  massless coordinates, as a rolling chassis without roll inertia between two
  compliant massless wheels): the undamped combinations are condensed first
  (``_split_quasi_static``), the rest are first-order.

All are exact for a massless coordinate.  A force input acting directly on a
condensed coordinate (``F_z`` non-zero) passes quasi-statically to the bodies
its springs hold: ``z = -K_zz^-1 K_zx x + K_zz^-1 F_z u``, so the bodies feel
``F_x - K_xz K_zz^-1 F_z`` and outputs reading ``z`` get ``K_zz^-1 F_z`` in
``D`` (``ReducedEquations.H``).  An input rate (``G_z``) on a massless
coordinate, and a coordinate that is partly damped, are refused with a clear
error; so is a system with no mass at all (named as the first-order or static
system it is).  This is EoM's descriptor
reduction (a singular E, index one) done symbolically.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

import sympy as sp

from ..errors import ModelError, NoDynamicsError, UnderconstrainedError
from .generic import GenericMatrix, generic_zero
from .linalg import product, solve_blockwise
from .reduced import ReducedEquations

__all__ = ["eliminate_massless"]


def _massless_indices(M: sp.Matrix) -> list[int]:
    return [i for i in range(M.rows) if all(e == 0 for e in M.row(i)) and
            all(e == 0 for e in M.col(i))]


def _held_by_nothing(C: sp.Matrix, K: sp.Matrix, names: list[str]) -> list[str]:
    """Coordinates that no stiffness or damping touches."""
    return [names[i] for i in range(C.rows)
            if all(e == 0 for e in C.row(i)) and all(e == 0 for e in K.row(i))]


def _refuse_all_massless(C: sp.Matrix, K: sp.Matrix, names: list[str],
                         body_of: Callable[[str], str]) -> None:
    """No coordinate has mass: say what the system is instead of blaming the constraints
    (unless a coordinate is held by nothing at all: that is the true reason)."""
    refuse_all_massless(_held_by_nothing(C, K, names), names,
                        all_damped=GenericMatrix(C).rank() == C.rows,
                        has_stiffness=not generic_zero(K), body_of=body_of)


def refuse_all_massless(free: list[str], names: list[str], *, all_damped: bool,
                        has_stiffness: bool, body_of: Callable[[str], str | None]) -> None:
    """Raise the refusal of a system in which no coordinate has mass.

    The facts are decided by the caller in its own numbers (exactly here, in floats by
    the float path), so both paths refuse alike: ``free``, the coordinates that
    neither damping nor stiffness holds; ``all_damped``, whether ``C`` is regular (a
    first-order system); ``has_stiffness``, whether ``K`` is not zero.

    Raises
    ------
    UnderconstrainedError, NoDynamicsError
    """
    if free:
        raise UnderconstrainedError(
            body_of(free[0]), f"massless body with coordinate '{free[0]}' that neither the "
                              "constraints nor any stiffness or damping determine: "
                              "constrain it, or give it mass")
    label = ", ".join(repr(n) for n in names)
    if all_damped:
        raise NoDynamicsError(None, f"no coordinate has mass ({label}): with its damping this "
                                    "is a first-order system C q' + K q = F u, with no "
                                    "second-order part; symeom's equations M v' + C v + K q "
                                    "need at least one coordinate with mass: give a body mass "
                                    "(or an inerter)")
    if has_stiffness:
        raise NoDynamicsError(None, f"no coordinate has mass ({label}) and not all are damped: "
                                    "the system is static (K q = F u) or partly first-order, "
                                    "with nothing to accelerate: give a body mass")
    raise NoDynamicsError(None, "the system has no mass: nothing to accelerate")


def eliminate_massless(eqs: ReducedEquations, nonholonomic: bool, body_of: Callable[[str], str]
                       ) -> ReducedEquations | None:
    """Reduce massless coordinates (see the module docstring); None if there are none.

    ``eqs`` are the holonomic equations (``v = q'``); ``body_of(coordinate)`` names
    the body of a coordinate for error messages.
    """
    M, C, K, F, G, names = eqs.M, eqs.C, eqs.K, eqs.F, eqs.G, eqs.coordinates
    Z = _massless_indices(M)
    if not Z:
        return None
    if len(Z) == M.rows:
        _refuse_all_massless(C, K, names, body_of)
    X = [i for i in range(M.rows) if i not in Z]
    label = ", ".join(repr(names[i]) for i in Z)
    if nonholonomic:
        raise ModelError(None, f"massless coordinate(s) {label} together with nonholonomic "
                               "constraints are not supported: give the body a mass, or "
                               "constrain the coordinate")
    every = list(range(M.rows))
    forced = not generic_zero(F.extract(Z, list(range(F.cols))))
    if not generic_zero(G.extract(Z, list(range(G.cols)))):
        raise ModelError(None, f"the rate of an input acts directly on the massless "
                               f"coordinate(s) {label} (an inerter or damper actuator): its "
                               "motion would follow the input's rate; not supported: move "
                               "the actuator to a body with mass")
    Czz = C.extract(Z, Z)
    if GenericMatrix(Czz).rank() == len(Z):
        # first order: z' = -Czz^-1 (Czx x' + Kz q) + Czz^-1 Fz u
        cols = list(range(F.cols))
        rhs = (-C.extract(Z, X)).row_join(-K.extract(Z, every)).row_join(F.extract(Z, cols))
        sol = solve_blockwise(Czz, rhs)
        Sz, Rz = sol[:, : len(X)], sol[:, len(X): len(X) + M.rows]
        Bz = sol[:, len(X) + M.rows:]
        R, S = sp.zeros(M.rows, M.rows), sp.zeros(M.rows, len(X))
        for k, i in enumerate(X):
            S[i, k] = 1
        Fq = sp.zeros(M.rows, F.cols) if forced else None
        for k, i in enumerate(Z):
            R[i, :] = Rz[k, :]
            S[i, :] = Sz[k, :]
            if Fq is not None:
                Fq[i, :] = Bz[k, :]
        Cxz = C.extract(X, Z)
        Fx = F.extract(X, cols)  # the x rows feel Cxz z', whose input part moves to F
        return ReducedEquations(
            coordinates=list(names), speeds=[f"{names[i]}_dot" for i in X],
            M=M.extract(X, X), C=C.extract(X, X) + product(Cxz, Sz),
            K=K.extract(X, every) + product(Cxz, Rz),
            F=Fx - product(Cxz, Bz) if forced else Fx, G=G.extract(X, list(range(G.cols))),
            R=R, S=S, P=sp.eye(M.rows), Fq=Fq)
    if generic_zero(C.extract(Z, every)) and generic_zero(C.extract(every, Z)):
        Kzz = K.extract(Z, Z)
        if GenericMatrix(Kzz).rank() < len(Z):
            free = [names[i] for i in Z if all(e == 0 for e in K.row(i))] or [names[Z[0]]]
            raise UnderconstrainedError(
                body_of(free[0]), f"massless body with coordinate '{free[0]}' that neither the "
                                  "constraints nor any stiffness or damping determine: "
                                  "constrain it, or give it mass")
        P = sp.zeros(M.rows, len(X))
        for k, i in enumerate(X):
            P[i, k] = 1
        cols = list(range(F.cols))
        sol = solve_blockwise(Kzz, (-K.extract(Z, X)).row_join(F.extract(Z, cols)))
        Pz, Hz = sol[:, : len(X)], sol[:, len(X):]
        for k, i in enumerate(Z):
            P[i, :] = Pz[k, :]
        H = sp.zeros(M.rows, F.cols)  # q_all = P q + H u: the static deflection by the input
        for k, i in enumerate(Z):
            H[i, :] = Hz[k, :]
        # x rows: K_xz z = K_xz Pz x + K_xz Hz u, so the force on the bodies the springs
        # hold is F_x - K_xz Hz (P^T K P = K_xx + K_xz Pz, as K_zx + K_zz Pz = 0)
        Fx = F.extract(X, cols) - product(K.extract(X, Z), Hz) if forced else product(P.T, F)
        return ReducedEquations(
            coordinates=[names[i] for i in X], speeds=[f"{names[i]}_dot" for i in X],
            M=product(P.T, M, P), C=product(P.T, C, P), K=product(P.T, K, P),
            F=Fx, G=product(P.T, G),
            R=sp.zeros(len(X), len(X)), S=sp.eye(len(X)), P=P, H=H if forced else None)
    split = _split_quasi_static(eqs, Z, X)
    if split is None:
        raise ModelError(None, f"the massless coordinate(s) {label} are damped in some "
                               "directions only, and their damping does not separate a "
                               "quasi-static part: not supported; give them mass, or damping "
                               "in every direction")
    reduced, P, H = split
    inner = eliminate_massless(reduced, nonholonomic, body_of)
    if inner is None or inner.condensed:
        raise ModelError(None, f"the massless coordinate(s) {label}: no first-order part "
                               "after the quasi-static one (not supported)")
    return ReducedEquations(inner.coordinates, inner.speeds, inner.M, inner.C, inner.K,
                            inner.F, inner.G, inner.R, inner.S, P, H, inner.Fq)


def _split_quasi_static(eqs: ReducedEquations, Z: list[int], X: list[int]
                        ) -> tuple[ReducedEquations, sp.Matrix, sp.Matrix | None] | None:
    """Massless coordinates damped in some directions only: condense the undamped ones.

    ``N`` spans the motions of the massless coordinates that no damper feels
    (``C N = 0``, ``N^T C = 0``); along them the equations are static,
    ``N^T (K q_all - F u) = 0``.  With ``q_all = P0 q + N w`` (``q`` all coordinates
    but ``d = dim N`` massless ones, ``Zs``, where ``N`` is normalized to ``I``),
    ``w = (N^T K N)^-1 N^T (F u - K P0 q)``, so ``q_all = P q + H u``; the rows of
    ``Zs`` follow from the static ones and the others', which are kept (``M N = 0``
    and ``C N = 0``: no input rate appears).  Returns the kept equations (their
    massless coordinates now all damped), ``P`` and ``H`` (None without input), or
    None when the damping does not separate such directions.
    """
    M, C, K, F, G, names = eqs.M, eqs.C, eqs.K, eqs.F, eqs.G, eqs.coordinates
    n = M.rows
    null = C.extract(list(range(n)), Z).nullspace()
    if not null:
        return None
    Nz = sp.Matrix.hstack(*null)
    d = Nz.cols
    for Zs_local in _subsets(len(Z), d):
        block = Nz.extract(Zs_local, list(range(d)))
        if GenericMatrix(block).rank() == d:
            break
    else:
        return None
    Nz = product(Nz, block.inv())
    N = sp.zeros(n, d)
    for k, i in enumerate(Z):
        N[i, :] = Nz[k, :]
    if not generic_zero(product(N.T, C)):
        return None
    Zs = [Z[k] for k in Zs_local]
    kept = [i for i in range(n) if i not in Zs]
    P0 = sp.zeros(n, len(kept))
    for k, i in enumerate(kept):
        P0[i, k] = 1
    NtK = product(N.T, K)
    W = solve_blockwise(product(NtK, N), (-product(NtK, P0)).row_join(product(N.T, F)))
    P = P0 + product(N, W[:, : len(kept)])
    Hw = product(N, W[:, len(kept):])
    forced = not generic_zero(Hw)
    cols = list(range(F.cols))
    reduced = ReducedEquations.holonomic(
        [names[i] for i in kept], M.extract(kept, kept), C.extract(kept, kept),
        product(K.extract(kept, list(range(n))), P),
        F.extract(kept, cols) - product(K.extract(kept, list(range(n))), Hw),
        G.extract(kept, list(range(G.cols))))
    return reduced, P, Hw if forced else None


def _subsets(n: int, d: int) -> Iterator[list[int]]:
    """Index subsets of size ``d`` of ``range(n)``, the last indices first."""
    from itertools import combinations

    return (list(c) for c in combinations(reversed(range(n)), d))
