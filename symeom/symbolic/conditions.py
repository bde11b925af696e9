"""The items' open requirements on symbolic values (a thickness ``t`` that must be positive).

An item checks its numbers at construction; a field given as a symbol can only
be checked once a number is put in.  :func:`collect` gathers each item's
:class:`~symeom.items.api.Condition` records when the equations are derived;
:class:`~symeom.symbolic.equations.Equations` carries them, :meth:`Equations.subs`
checks those its numbers decide (:func:`substituted`), and the numeric stage
compiles the rest into every compiled model and generated module, which refuse
parameter values that violate them.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import sympy as sp

from .. import errors
from ..items.api import Condition, requirement_text

__all__ = ["collect", "substituted"]


def collect(items: Iterable[object]) -> tuple[Condition, ...]:
    """The conditions of the items, in item order (items without the hook give none)."""
    out: list[Condition] = []
    for item in items:
        hook = getattr(item, "conditions", None)
        if hook is not None:
            out += hook()
    return tuple(out)


def substituted(conditions: Iterable[Condition], rep: dict) -> tuple[Condition, ...]:
    """The conditions after ``xreplace(rep)``: those now free of symbols are checked
    (a violated one raises its item's error) and dropped, the others kept."""
    out = []
    for c in conditions:
        values = tuple(sp.sympify(v).xreplace(rep) for v in c.values)
        if any(v.free_symbols for v in values):
            out.append(c._replace(values=values))
            continue
        problem = violation(c, [float(v) for v in values])
        if problem:
            raise getattr(errors, c.error, errors.ModelError)(c.item, problem)
    return tuple(out)


def violation(c: Condition, numbers: list[float]) -> str:
    """What is wrong with the condition ``c`` at these numbers ("" if it holds)."""
    if c.kind == "range" and c.bounds is not None:
        (v,), (lower, lower_strict, upper, upper_strict) = numbers, c.bounds
        bad = ((lower is not None and (v <= lower if lower_strict else v < lower))
               or (upper is not None and (v >= upper if upper_strict else v > upper)))
        return f"{c.field} {requirement_text(c.bounds)}, got {v:.6g}" if bad else ""
    if c.kind == "triangle":
        ev = np.sort(np.array(numbers))
    else:
        ixx, iyy, izz, ixy, iyz, izx = numbers
        J = np.array([[ixx, -ixy, -izx], [-ixy, iyy, -iyz], [-izx, -iyz, izz]])
        ev = np.linalg.eigvalsh(J)
        big = max(abs(ev).max(), 1e-300)
        if ev[0] < -1e-9 * big:
            return ("inertia matrix is not positive semi-definite (eigenvalues "
                    f"{', '.join(f'{e:.6g}' for e in ev)})")
    if ev[0] > 0 and ev[2] > (ev[0] + ev[1]) * (1 + 1e-9):
        return (f"principal moments of inertia {', '.join(f'{e:.6g}' for e in ev)} violate "
                "the triangle inequality: no body has them")
    return ""
