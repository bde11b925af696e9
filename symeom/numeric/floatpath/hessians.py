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

from ...items._hessians import Term, line_terms, point_terms
from ...items.api import hessian_blocks

__all__ = ["float_hessian", "float_point_terms"]


def _skew(v: np.ndarray) -> np.ndarray:
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _captured(fn: Any) -> dict[str, Any]:
    cells = fn.__closure__ or ()
    return {name: cell.cell_contents for name, cell in zip(fn.__code__.co_freevars, cells,
                                                           strict=True)}


def float_hessian(fn: Any, lam: np.ndarray, as_float: Callable[[Any], np.ndarray],
                  convention: str = "consistent") -> list[Term]:
    """``fn(lam)`` in ``convention`` as float :data:`~symeom.items._hessians.Term` pieces
    ``(row body, row offset, column body, column offset, float matrix)``."""
    if getattr(fn, "float_blocks", False):  # already in floats (.contributions)
        return fn(lam, convention)
    kind = fn.__qualname__.split(".")[0]
    env = _captured(fn)
    try:
        if kind == "point_hessian":
            r1, r2 = (as_float(r).reshape(3) for r in env["radii"])
            b3 = env["b3_eom"] if convention == "eom" else env["b3_exact"]
            outer = None if env["outer"] is None else as_float(env["outer"])
            return float_point_terms(env["b1"], env["b2"], b3, as_float(env["bf"]),
                                     as_float(env["bm"]), r1, r2, env["forces"], env["kind"],
                                     outer, lam)
        if kind == "line_hessian":
            P = float(lam[0])
            if P == 0:
                return []
            return line_terms(env["b1"], env["b2"], as_float(env["t1"]), as_float(env["t2"]),
                              P, float(env["length"]))
    except KeyError:  # the item's Hessian closes over other names: evaluate it as it is
        pass
    blocks = hessian_blocks(fn, sp.Matrix([sp.Float(float(x)) for x in lam]), convention)
    return [(a, 0, b, 0, as_float(blk)) for a, b, blk in blocks]


def float_point_terms(b1: str, b2: str, b3: str, bf: np.ndarray, bm: np.ndarray,
                      r1: np.ndarray, r2: np.ndarray, forces: int, kind: str | None,
                      outer: np.ndarray | None, lam: np.ndarray) -> list[Term]:
    """:func:`~symeom.items._hessians.point_terms` of the reaction ``lam`` in floats."""
    if not np.any(lam):
        return []
    ff = _skew(bf.T @ lam[:forces] if forces else np.zeros(3))
    return point_terms(b1, b2, b3, ff, _skew(r1) @ ff, _skew(r2) @ ff, kind,
                       lambda: _skew(bm.T @ lam[forces:] if bm.shape[0] else np.zeros(3)),
                       outer)
