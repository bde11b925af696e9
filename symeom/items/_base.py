"""Shared helpers of the item classes: field conversion and body references."""

from __future__ import annotations

import sympy as sp

from ..parameters import to_sympy


def vector3(value, item: str, field: str) -> sp.Matrix:
    """A 3-vector (column ``sympy.Matrix``) from a sequence of numbers/expressions."""
    from ..errors import GeometryError

    try:
        vals = list(value)
    except TypeError:
        raise GeometryError(item, f"{field} must be a 3-vector, got {value!r}") from None
    if len(vals) != 3:
        raise GeometryError(item, f"{field} must have 3 components, got {len(vals)}")
    return sp.Matrix([to_sympy(v) for v in vals])


def body_name(b) -> str:
    """The name of a body given as a name or as a Body."""
    return b if isinstance(b, str) else b.name


def pair(value, item: str, field: str) -> tuple:
    """Exactly two entries (bodies or locations)."""
    from ..errors import ModelError

    vals = tuple(value)
    if len(vals) != 2:
        raise ModelError(item, f"{field} must have exactly 2 entries, got {len(vals)}")
    return vals


def scalar(value):
    """An exact SymPy scalar (numbers become rationals)."""
    return to_sympy(value)


def check_count(item: str, field: str, n) -> int:
    """Forces/moments count: an integer 0..3."""
    from ..errors import ModelError

    if n not in (0, 1, 2, 3):
        raise ModelError(item, f"{field} must be 0, 1, 2 or 3, got {n!r}")
    return int(n)
