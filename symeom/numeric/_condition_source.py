"""The items' conditions on symbolic fields, as code of a generated module.

:func:`condition_source` turns ``Equations.conditions`` (a thickness ``t`` that
must be positive, an inertia matrix positive semi-definite; see
:mod:`symeom.symbolic.conditions`) into the ``_CONDITIONS`` table and the
``_condition_kernel`` function of a generated module (and of a compiled model,
which executes the same text).  The runtime
(:func:`symeom.numeric._condition_checks._condition_problems`) evaluates
the kernel once per call, vectorized over the parameter arrays, and refuses the
points that violate a condition.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import sympy as sp
from sympy.printing.printer import Printer

from ..items.api import requirement_text
from ..symbolic.equations import Equations

__all__ = ["condition_source"]


def condition_source(eqs: Equations, table: Sequence[Any], printer: Printer
                     ) -> tuple[list[str], list[str]]:
    """The items' conditions on symbolic fields (``eqs.conditions``) over the parameters.

    Returns the lines of the ``_CONDITIONS`` table and of ``_condition_kernel``, which
    gives every condition's values (one shared elimination).  A condition on symbols
    that are not parameters (they dropped out of the equations) is left out.
    """
    by_name = {p.name: sp.Symbol(p.ident) for p in table}
    rows: list[tuple] = []
    exprs: list[sp.Expr] = []
    for c in getattr(eqs, "conditions", ()):
        values = [sp.sympify(v) for v in c.values]
        symbols = set().union(*(v.free_symbols for v in values))
        if not symbols or any(s.name not in by_name for s in symbols):
            continue
        rep = {s: by_name[s.name] for s in symbols}
        names = tuple(p.name for p in table if p.name in {s.name for s in symbols})
        bounds = None if c.bounds is None else tuple(
            None if b is None else (float(b) if not isinstance(b, bool) else b) for b in c.bounds)
        text = requirement_text(c.bounds) if c.bounds is not None else ""
        rows.append((c.item, c.field, c.kind, bounds, c.error, text, names))
        exprs += [v.xreplace(rep) for v in values]
    if not rows:
        return ["_CONDITIONS = ()"], ["_condition_kernel = None"]
    subs, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("_x"), order="canonical")
    lines = [f"def _condition_kernel({', '.join(p.ident for p in table)}):",
             '    """The values the items\' conditions bound (see ``_CONDITIONS``)."""']
    lines += [f"    {sym} = {printer.doprint(expr)}" for sym, expr in subs]
    lines.append("    return (" + "".join(f"{printer.doprint(e)}, " for e in reduced).rstrip()
                 + ")")
    return ["_CONDITIONS = ("] + [f"    {row!r}," for row in rows] + [")"], lines
