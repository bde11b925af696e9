"""Tangent-stiffness (Hessian) blocks of the built-in line and point items.

EoM's geometric stiffness: how a preloaded item's reaction turns with the bodies.
The records of :mod:`symeom.items.api` carry these as ``hessian(lam)`` callables.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import sympy as sp

from ._geometry import skew
from .api import GROUND, Block, Rows

__all__ = ["Term", "line_hessian", "line_terms", "point_hessian", "point_kind",
           "point_terms", "reference_body"]


#: One piece of a Hessian, written once for SymPy and NumPy matrices alike: ``(row body,
#: row offset, column body, column offset, matrix)``, the matrix placed at those offsets
#: (0: translations, 3: rotations) of the 6x6 block of the two bodies.
Term = tuple[str, int, str, int, Any]


def line_terms(b1: str, b2: str, t1: Any, t2: Any, P: Any, length: Any) -> list[Term]:
    """The terms of EoM's line_stretch_hessian under tension ``P`` (see :func:`line_hessian`),
    for ``t1``, ``t2`` (3x6) of SymPy or NumPy."""
    c = P / length
    out: list[Term] = [(a, 0, b, 0, c * ta.T @ tb) for (a, ta), (b, tb) in
                       (((b1, t1), (b1, t1)), ((b2, t2), (b2, t2)), ((b1, t1), (b2, t2)),
                        ((b2, t2), (b1, t1)))]
    out += [(b, 0, b, 3, -P * t.T) for b, t in ((b1, t1), (b2, t2))]
    return out


def point_terms(b1: str, b2: str, b3: str, ff: Any, ff1: Any, ff2: Any, kind: str | None,
                moment: Callable[[], Any], outer: Any) -> list[Term]:
    """The terms of EoM's point_hessian (see :func:`point_hessian`), for 3x3 matrices of
    SymPy or NumPy: ``ff = skew(f)``, ``ff1, ff2 = skew(r1) ff, skew(r2) ff``; ``kind``
    ``"rolling"`` (``outer`` = the rolling axis' ``a a^T``), ``"hinge"`` (``outer = u u^T``
    of the hinge axis), ``"cv"`` (one moment) or None; ``moment()`` gives ``skew(m)``."""
    T, R = 0, 3
    out: list[Term] = [
        (b1, T, b1, R, -ff), (b1, T, b3, R, ff), (b2, T, b2, R, ff), (b2, T, b3, R, -ff),
        (b1, R, b1, R, -ff1), (b1, R, b3, R, ff1), (b2, R, b2, R, ff2), (b2, R, b3, R, -ff2),
        (b2, R, b1, T, -ff), (b2, R, b2, T, ff), (b2, R, b1, R, ff1.T), (b2, R, b2, R, -ff2.T)]
    if kind == "rolling":
        f3 = -ff1.T @ outer
        out += [(b1, R, b1, R, -f3), (b1, R, b2, R, f3), (b2, R, b2, R, -f3), (b2, R, b1, R, f3)]
    elif kind == "hinge":
        f3 = moment() @ outer
        out += [(b1, R, b1, R, -f3), (b2, R, b2, R, f3)]
    elif kind == "cv":
        f3 = moment() / 2
        out += [(b1, R, b1, R, -f3), (b1, R, b2, R, f3), (b2, R, b2, R, f3), (b2, R, b1, R, -f3)]
    return out


def point_kind(rolling: bool, moments: int, has_axis: bool) -> str | None:
    """Which extra terms a point item's Hessian has: ``"rolling"`` (a rolling axis),
    ``"hinge"`` (two moments about an axis), ``"cv"`` (one moment) or None."""
    if rolling:
        return "rolling"
    if moments == 2 and has_axis:  # a hinge always has its axis
        return "hinge"
    return "cv" if moments == 1 else None


def _blocks(terms: list[Term]) -> list[Block]:
    """SymPy 6x6 blocks ``(row body, column body, block)``, one per term."""
    out: list[Block] = []
    for rb, r0, cb, c0, m in terms:
        if m.shape != (6, 6):
            blk = sp.zeros(6, 6)
            blk[r0 : r0 + m.shape[0], c0 : c0 + m.shape[1]] = m
            m = blk
        out.append((rb, cb, m))
    return out


def line_hessian(rows: Rows, unit: sp.Matrix, radii: tuple, length: sp.Expr) -> Callable:
    """Tangent stiffness of a line item under tension ``P`` (EoM's line_stretch_hessian).

    The string stiffness ``(P / L) t_i^T t_j`` with ``t1 = [-skew(n), skew(n) skew(r1)]``,
    ``t2 = [skew(n), -skew(n) skew(r2)]``, and the rotation of the preload with
    each body, ``-P t_i^T`` on that body's rotation columns (:func:`line_terms`).
    """
    if rows.relative is None:
        raise ValueError("a point or line item's rows carry their two bodies")
    b1, b2 = rows.relative[0], rows.relative[1]
    su = skew(unit)
    t1 = (-su).row_join(su * skew(radii[0]))
    t2 = su.row_join(-su * skew(radii[1]))

    def blocks(lam: sp.Matrix) -> list[Block]:
        P = lam[0]
        if P == 0:
            return []
        return _blocks(line_terms(b1, b2, t1, t2, P, length))

    return blocks


def point_hessian(rows: Rows, forces: int, moments: int, bf: sp.Matrix, bm: sp.Matrix,
                  unit: sp.Matrix | None, radii: tuple, rolling_axis: sp.Matrix | None,
                  constraint: bool = False) -> Callable:
    """Tangent stiffness of a point item's reaction (EoM's point_hessian).

    With ``f = b_f^T lam_f``, ``m = b_m^T lam_m``, ``F = skew(f)``, ``F_i = skew(r_i) F``:
    the rotation of the force and moment with the bodies, the sliding terms on
    body 2, and the rolling (``rolling_axis``), hinge (2 moments) and CV-joint
    (1 moment) terms (:func:`point_terms`).  The force turns with a reference body "3"
    (:func:`reference_body`); the returned ``blocks(lam, convention)`` gives the
    blocks in either convention.
    """
    if rows.relative is None:
        raise ValueError("a point or line item's rows carry their two bodies")
    b1, b2 = rows.relative[0], rows.relative[1]
    rolling = rolling_axis is not None and any(c != 0 for c in rolling_axis)
    b3_eom = reference_body(b1, b2, forces, moments, rolling, constraint, "eom")
    b3_exact = reference_body(b1, b2, forces, moments, rolling, constraint, "consistent")
    kind = point_kind(rolling, moments, unit is not None)
    outer = (rolling_axis * rolling_axis.T if kind == "rolling" and rolling_axis is not None
             else unit * unit.T if kind == "hinge" and unit is not None else None)

    def blocks(lam: sp.Matrix, convention: str = "consistent") -> list[Block]:
        if all(e == 0 for e in lam):
            return []
        b3 = b3_eom if convention == "eom" else b3_exact
        ff = skew(bf.T * lam[:forces, :])
        ff1 = skew(radii[0]) * ff
        ff2 = skew(radii[1]) * ff
        return _blocks(point_terms(b1, b2, b3, ff, ff1, ff2, kind,
                                   lambda: skew(bm.T * lam[forces:, :]), outer))

    return blocks


def reference_body(b1: str, b2: str, forces: int, moments: int, rolling: bool,
                   constraint: bool, convention: str) -> str:
    """The body a point item's force direction turns with (EoM's body "3").

    EoM: body 2 for 1 or 2 forces, fewer than 2 moments and no rolling axis (the
    frames can misalign), otherwise ground.  For 1 or 2 *constrained* forces with
    2 or 3 moments (a slider, a cylindrical or planar joint) the held directions
    are fixed in the bodies, not in space: ground turns EoM's normal reaction the
    wrong way (a one-sided coupling, a non-symmetric ``K`` for a conservative
    system), so ``convention="consistent"`` takes body 2 (the same as body 1, the
    two turning together about the held axes), which is the exact linearization.
    ``convention="eom"`` keeps EoM's choice.
    """
    if forces not in (1, 2) or rolling:
        return GROUND
    if moments < 2 or (constraint and convention != "eom"):
        return b2
    return GROUND
