"""Tangent-stiffness (Hessian) blocks of the built-in line and point items.

EoM's geometric stiffness: how a preloaded item's reaction turns with the bodies.
The records of :mod:`symeom.items.api` carry these as ``hessian(lam)`` callables.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from ._geometry import skew
from .api import GROUND, Block, Rows

__all__ = ["line_hessian", "point_hessian", "reference_body"]


def line_hessian(rows: Rows, unit: sp.Matrix, radii: tuple, length: sp.Expr) -> Callable:
    """Tangent stiffness of a line item under tension ``P`` (EoM's line_stretch_hessian).

    The string stiffness ``(P / L) t_i^T t_j`` with ``t1 = [-skew(n), skew(n) skew(r1)]``,
    ``t2 = [skew(n), -skew(n) skew(r2)]``, and the rotation of the preload with
    each body, ``-P t_i^T`` on that body's rotation columns.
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
        c = P / length
        out = [(a, b, c * ta.T * tb) for (a, ta), (b, tb) in
               (((b1, t1), (b1, t1)), ((b2, t2), (b2, t2)), ((b1, t1), (b2, t2)),
                ((b2, t2), (b1, t1)))]
        for b, t in ((b1, t1), (b2, t2)):
            rot = sp.zeros(6, 6)
            rot[:, 3:] = -P * t.T
            out.append((b, b, rot))
        return out

    return blocks


def point_hessian(rows: Rows, forces: int, moments: int, bf: sp.Matrix, bm: sp.Matrix,
                  unit: sp.Matrix | None, radii: tuple, rolling_axis: sp.Matrix | None,
                  constraint: bool = False) -> Callable:
    """Tangent stiffness of a point item's reaction (EoM's point_hessian).

    With ``f = b_f^T lam_f``, ``m = b_m^T lam_m``, ``F = skew(f)``, ``F_i = skew(r_i) F``:
    the rotation of the force and moment with the bodies, the sliding terms on
    body 2, and the rolling (``rolling_axis``), hinge (2 moments) and CV-joint
    (1 moment) terms.  The force turns with a reference body "3"
    (:func:`reference_body`); the returned ``blocks(lam, convention)`` gives the
    blocks in either convention.
    """
    if rows.relative is None:
        raise ValueError("a point or line item's rows carry their two bodies")
    b1, b2 = rows.relative[0], rows.relative[1]
    rolling = rolling_axis is not None and any(c != 0 for c in rolling_axis)
    b3_eom = reference_body(b1, b2, forces, moments, rolling, constraint, "eom")
    b3_exact = reference_body(b1, b2, forces, moments, rolling, constraint, "consistent")

    def blocks(lam: sp.Matrix, convention: str = "consistent") -> list[Block]:
        if all(e == 0 for e in lam):
            return []
        b3 = b3_eom if convention == "eom" else b3_exact
        frc = bf.T * lam[:forces, :]
        mmt = bm.T * lam[forces:, :]
        ff = skew(frc)
        ff1 = skew(radii[0]) * ff
        ff2 = skew(radii[1]) * ff
        out: list[Block] = []

        def add(rb: str, rpart: int, cb: str, cpart: int, m: sp.Matrix) -> None:
            blk = sp.zeros(6, 6)
            blk[3 * rpart : 3 * rpart + 3, 3 * cpart : 3 * cpart + 3] = m
            out.append((rb, cb, blk))

        T, R = 0, 1
        add(b1, T, b1, R, -ff)
        add(b1, T, b3, R, ff)
        add(b2, T, b2, R, ff)
        add(b2, T, b3, R, -ff)
        add(b1, R, b1, R, -ff1)
        add(b1, R, b3, R, ff1)
        add(b2, R, b2, R, ff2)
        add(b2, R, b3, R, -ff2)
        add(b2, R, b1, T, -ff)
        add(b2, R, b2, T, ff)
        add(b2, R, b1, R, ff1.T)
        add(b2, R, b2, R, -ff2.T)
        if rolling and rolling_axis is not None:
            f3 = -ff1.T * (rolling_axis * rolling_axis.T)
            add(b1, R, b1, R, -f3)
            add(b1, R, b2, R, f3)
            add(b2, R, b2, R, -f3)
            add(b2, R, b1, R, f3)
        elif moments == 2 and unit is not None:  # a hinge always has its axis
            f3 = skew(mmt) * (unit * unit.T)
            add(b1, R, b1, R, -f3)
            add(b2, R, b2, R, f3)
        elif moments == 1:
            f3 = skew(mmt) / 2
            add(b1, R, b1, R, -f3)
            add(b1, R, b2, R, f3)
            add(b2, R, b2, R, f3)
            add(b2, R, b1, R, -f3)
        return out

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
