"""Shared helpers of the item classes: field conversion, checks and body references.

Every numeric field of an item goes through :func:`scalar` (or :func:`vector3`,
:func:`matrix`), so an item refuses nonsense when it is constructed, with a
:class:`~symeom.errors.ModelError` subclass naming the item and the field:
strings (never parsed), booleans, complex numbers, arrays, NaN and infinity.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp
from sympy.polys.domains import QQ, ZZ
from sympy.polys.matrices import DomainMatrix

from ..errors import FieldError, GeometryError, ModelError
from ..parameters import exact_ratio, item_symbols, signal_name, to_sympy

__all__ = [
    "body_name", "check_count", "flag", "item_symbols", "matrix", "nonnegative",
    "pair", "plain_floats", "plain_fractions", "scalar", "signal_name", "vector3",
]


def scalar(value: Any, item: str | None = None, field: str = "value") -> sp.Expr:
    """An exact, finite, real SymPy scalar (numbers become rationals).

    Raises
    ------
    FieldError
        For a string, bool, complex number, array, sequence or matrix.
    NonFiniteError
        For NaN or infinity.
    """
    return to_sympy(value, item, field)


def vector3(value: Any, item: str, field: str) -> sp.Matrix:
    """A 3-vector (column ``sympy.Matrix``) from a sequence of numbers/expressions."""
    if type(value) is tuple or type(value) is list:
        ratios = _plain_ratios(value)
        if ratios is not None:
            return _ratio_column(ratios)
    elif isinstance(value, sp.MatrixBase) and value.shape == (3, 1) and \
            getattr(value, "_rep", None) is not None and value._rep.domain in (ZZ, QQ):
        return _ratio_column([(int(x.numerator), int(x.denominator))
                              for x in value._rep.to_list_flat()])
    shape = getattr(value, "shape", None)
    if shape is not None and len(shape) == 2 and 1 not in shape:
        raise GeometryError(item, f"{field} must be a 3-vector, got a {shape[0]}x{shape[1]} "
                                  f"matrix{_matrix_hint(field)}")
    if isinstance(value, str | bytes | dict | set):
        raise GeometryError(item, f"{field} must be a 3-vector, got {value!r}")
    try:
        vals = list(value)
    except TypeError:
        raise GeometryError(item, f"{field} must be a 3-vector, got {value!r}") from None
    if len(vals) != 3:
        raise GeometryError(item, f"{field} must have 3 components, got {len(vals)}")
    if all(_is_sequence(v) for v in vals):
        raise GeometryError(item, f"{field} must be a 3-vector, got a nested sequence (a "
                                  f"matrix){_matrix_hint(field)}")
    return _column([scalar(v, item, f"{field}[{k}]") for k, v in enumerate(vals)])


def _plain_ratios(values: list | tuple) -> list[tuple[int, int]] | None:
    """``(p, q)`` of three plain finite numbers (int, float, Fraction, SymPy rational),
    as :func:`scalar` would make them exact; None if any is something else (a symbol,
    NaN, a string: :func:`scalar` says what is wrong with it)."""
    if len(values) != 3:
        return None
    out = []
    for v in values:
        if type(v) is int:
            out.append((v, 1))
        elif isinstance(v, float):
            if not math.isfinite(v):
                return None
            out.append(exact_ratio(float(v)))
        elif isinstance(v, sp.Rational):
            out.append((int(v.p), int(v.q)))
        elif isinstance(v, sp.Float) and v.is_finite:
            out.append(exact_ratio(float(v)))
        elif isinstance(v, Fraction):
            out.append((v.numerator, v.denominator))
        else:
            return None
    return out


def _ratio_column(ratios: list[tuple[int, int]]) -> sp.Matrix:
    """The column of rationals ``p/q`` in SymPy's internal form (as :func:`_column`)."""
    if all(q == 1 for _, q in ratios):
        rep = DomainMatrix({i: {0: ZZ(p)} for i, (p, _) in enumerate(ratios) if p},
                           (len(ratios), 1), ZZ)
    else:
        rep = DomainMatrix({i: {0: QQ(p, q)} for i, (p, q) in enumerate(ratios) if p},
                           (len(ratios), 1), QQ)
    return sp.MutableDenseMatrix._fromrep(rep)


def plain_floats(m: sp.Matrix) -> list[float] | None:
    """The entries of a matrix of rational numbers as floats (row by row), read from
    SymPy's internal form without making SymPy numbers; None if it holds anything else."""
    rep = getattr(m, "_rep", None)
    if rep is None or rep.domain not in (ZZ, QQ):
        return None
    return [float(x) for x in rep.to_list_flat()]


def plain_fractions(m: sp.Matrix) -> list[Fraction] | None:
    """The entries of a matrix of rational numbers as exact Python fractions (row by
    row); None if it holds anything else."""
    rep = getattr(m, "_rep", None)
    if rep is None or rep.domain not in (ZZ, QQ):
        return None
    return [Fraction(int(x.numerator), int(x.denominator)) for x in rep.to_list_flat()]


def _column(entries: list[sp.Expr]) -> sp.Matrix:
    """``sympy.Matrix(entries)``; for rational numbers built directly in SymPy's internal
    (sparse, ZZ or QQ) form, as ``sympy.Matrix`` would, without its domain search (most
    of an item's construction time in a numeric model)."""
    if all(e.is_Integer for e in entries):
        rep = DomainMatrix({i: {0: ZZ(int(e))} for i, e in enumerate(entries) if e},
                           (len(entries), 1), ZZ)
    elif all(e.is_Rational for e in entries):
        rep = DomainMatrix({i: {0: QQ(int(e.p), int(e.q))} for i, e in enumerate(entries)
                            if e}, (len(entries), 1), QQ)
    else:
        return sp.Matrix(entries)
    return sp.MutableDenseMatrix._fromrep(rep)


def _is_sequence(v: object) -> bool:
    if isinstance(v, np.ndarray):
        return v.ndim > 0
    return isinstance(v, list | tuple | sp.MatrixBase)


def _matrix_hint(field: str) -> str:
    if field == "inertia":
        return ("; inertia takes the three moments (Ixx, Iyy, Izz), and products= the "
                "products of inertia (Ixy, Iyz, Izx)")
    return ""


def matrix(value: Any, item: str, field: str, size: int) -> sp.Matrix:
    """A square ``size x size`` matrix of exact scalars (for ``s_mtx``/``d_mtx``)."""
    try:
        rows = [list(r) for r in (value.tolist() if hasattr(value, "tolist") else value)]
    except TypeError:
        raise FieldError(item, f"{field} must be a {size}x{size} matrix, got "
                               f"{value!r}") from None
    if len(rows) != size or any(len(r) != size for r in rows):
        got = "x".join(str(n) for n in ([len(rows)] + sorted({len(r) for r in rows})[:1]))
        raise FieldError(item, f"{field} must be {size}x{size} (forces + moments = {size}), "
                               f"got {got}")
    return sp.Matrix([[scalar(v, item, f"{field}[{i}, {j}]") for j, v in enumerate(r)]
                      for i, r in enumerate(rows)])


def flag(value: Any, item: str, field: str) -> bool:
    """A boolean field: True/False (or 0/1); anything else, a SymPy symbol say, is refused."""
    if isinstance(value, bool | np.bool_):
        return bool(value)
    if isinstance(value, int | np.integer) and value in (0, 1):
        return bool(value)
    raise FieldError(item, f"{field} must be True or False, got {value!r}")


def nonnegative(value: sp.Expr, item: str, field: str, error: type[ModelError] = ModelError,
                what: str = "") -> None:
    """Refuse a value that is negative: a number below zero, or an expression that is
    negative by its symbols' assumptions (``Symbol("m", negative=True)``)."""
    label = what or field
    if value.is_Rational or value.is_Float:  # a plain number (no assumptions to ask)
        if float(value) < 0:
            raise error(item, f"negative {label} {float(value):.6g}")
        return
    if value.is_number:
        if value.is_negative:
            raise error(item, f"negative {label} {float(value):.6g}")
        return
    if value.is_negative or (value.is_nonpositive and value.is_zero is False):
        raise error(item, f"negative {label} {value}: its symbols are declared so "
                          "(check the assumptions, e.g. negative=True)")


def body_name(b: Any) -> str:
    """The name of a body given as a name or as a Body."""
    return b if isinstance(b, str) else b.name


def pair(value: Any, item: str, field: str) -> tuple:
    """Exactly two entries (bodies or locations)."""
    if isinstance(value, str):
        raise ModelError(item, f"{field} must have exactly 2 entries, got the string {value!r}")
    try:
        vals = tuple(value)
    except TypeError:
        raise ModelError(item, f"{field} must have exactly 2 entries, got {value!r}") from None
    if len(vals) != 2:
        raise ModelError(item, f"{field} must have exactly 2 entries, got {len(vals)}")
    return vals


def check_count(item: str, field: str, n: Any) -> int:
    """Forces/moments count: an integer 0..3."""
    if isinstance(n, bool | np.bool_) or n not in (0, 1, 2, 3):
        raise ModelError(item, f"{field} must be 0, 1, 2 or 3, got {n!r}")
    return int(n)
