"""The items' tangent-stiffness blocks in floating point.

An item's ``hessian(lam)`` (:mod:`symeom.items.api`: EoM's point and line
Hessians) builds its blocks as SymPy matrices, a few milliseconds a call.  The
float path evaluates the same formulas in NumPy from the geometry the item's
Hessian was made with (the variables it closes over); a Hessian of any other
kind is called as it is and its blocks converted.  The formulas are those of
:func:`~symeom.items._hessians.point_hessian` and
:func:`~symeom.items._hessians.line_hessian`; the test of the float path
against the exact path checks them on every loaded example.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import sympy as sp

from ...items.api import hessian_blocks

__all__ = ["float_hessian"]


def _skew(v: np.ndarray) -> np.ndarray:
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _captured(fn: Any) -> dict[str, Any]:
    cells = fn.__closure__ or ()
    return {name: cell.cell_contents for name, cell in zip(fn.__code__.co_freevars, cells,
                                                           strict=True)}


def float_hessian(fn: Any, lam: np.ndarray, as_float: Callable[[Any], np.ndarray],
                  convention: str = "consistent") -> list[tuple[str, str, np.ndarray]]:
    """``fn(lam)`` in ``convention`` as ``(row body, column body, 6x6 float block)``
    triples."""
    if getattr(fn, "float_blocks", False):  # already in floats (.contributions)
        return fn(lam, convention)
    kind = fn.__qualname__.split(".")[0]
    env = _captured(fn)
    try:
        if kind == "point_hessian":
            return _point(env, lam, as_float, convention)
        if kind == "line_hessian":
            return _line(env, lam, as_float)
    except KeyError:  # the item's Hessian closes over other names: evaluate it as it is
        pass
    blocks = hessian_blocks(fn, sp.Matrix([sp.Float(float(x)) for x in lam]), convention)
    return [(a, b, as_float(blk)) for a, b, blk in blocks]


def _point(env: dict[str, Any], lam: np.ndarray, as_float: Callable[[Any], np.ndarray],
           convention: str) -> list[tuple[str, str, np.ndarray]]:
    forces, moments = env["forces"], env["moments"]
    b1, b2 = env["b1"], env["b2"]
    b3 = env["b3_eom"] if convention == "eom" else env["b3_exact"]
    if not np.any(lam):
        return []
    bf, bm = as_float(env["bf"]), as_float(env["bm"])
    r1, r2 = (as_float(r).reshape(3) for r in env["radii"])
    frc = bf.T @ lam[:forces] if forces else np.zeros(3)
    mmt = bm.T @ lam[forces:] if moments else np.zeros(3)
    ff = _skew(frc)
    ff1, ff2 = _skew(r1) @ ff, _skew(r2) @ ff
    out: list[tuple[str, str, np.ndarray]] = []

    def add(rb: str, rpart: int, cb: str, cpart: int, m: np.ndarray) -> None:
        blk = np.zeros((6, 6))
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
    if env["rolling"]:
        a = as_float(env["rolling_axis"]).reshape(3, 1)
        f3 = -ff1.T @ (a @ a.T)
        add(b1, R, b1, R, -f3)
        add(b1, R, b2, R, f3)
        add(b2, R, b2, R, -f3)
        add(b2, R, b1, R, f3)
    elif moments == 2:
        u = as_float(env["unit"]).reshape(3, 1)
        f3 = _skew(mmt) @ (u @ u.T)
        add(b1, R, b1, R, -f3)
        add(b2, R, b2, R, f3)
    elif moments == 1:
        f3 = _skew(mmt) / 2
        add(b1, R, b1, R, -f3)
        add(b1, R, b2, R, f3)
        add(b2, R, b2, R, f3)
        add(b2, R, b1, R, -f3)
    return out


def _line(env: dict[str, Any], lam: np.ndarray, as_float: Callable[[Any], np.ndarray]
          ) -> list[tuple[str, str, np.ndarray]]:
    P = float(lam[0])
    if P == 0:
        return []
    b1, b2 = env["b1"], env["b2"]
    t1, t2 = as_float(env["t1"]), as_float(env["t2"])
    c = P / float(env["length"])
    out = [(a, b, c * ta.T @ tb) for (a, ta), (b, tb) in
           (((b1, t1), (b1, t1)), ((b2, t2), (b2, t2)), ((b1, t1), (b2, t2)),
            ((b2, t2), (b1, t1)))]
    for b, t in ((b1, t1), (b2, t2)):
        rot = np.zeros((6, 6))
        rot[:, 3:] = -P * t.T
        out.append((b, b, rot))
    return out

