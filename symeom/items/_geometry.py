"""Small exact vector helpers: skew matrices, unit vectors, direction bases."""

from __future__ import annotations

import sympy as sp

from ..errors import GeometryError
from ..parameters import numeric_point


def skew(v: sp.Matrix) -> sp.Matrix:
    """Skew-symmetric matrix of a 3-vector: ``skew(a) * b == a x b``."""
    x, y, z = v
    return sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def vanishes(e: sp.Expr) -> bool:
    """Whether ``e`` is zero: as a rational function of its symbols and atoms (cheap),
    else as ``simplify`` shows (trigonometric identities)."""
    return e == 0 or sp.cancel(e) == 0 or sp.simplify(e) == 0


def numeric_value(expr: sp.Expr) -> float:
    """The value of ``expr`` at a generic point of its symbols (see ``numeric_point``)."""
    expr = sp.sympify(expr)
    if expr.free_symbols:
        expr = expr.xreplace(numeric_point(expr.free_symbols))
    return float(expr)


def length(v: sp.Matrix) -> sp.Expr:
    """Exact Euclidean length, simplified where that is cheap."""
    n2 = sp.expand(sum(c**2 for c in v))
    return sp.sqrt(n2) if n2.free_symbols or n2.is_Rational else sp.sqrt(sp.nsimplify(n2))


def unit_between(p1: sp.Matrix, p2: sp.Matrix, item: str) -> tuple[sp.Matrix, sp.Expr]:
    """Unit vector from p1 to p2 and the distance; zero length is an error."""
    d = p2 - p1
    if all(c == 0 for c in d) or numeric_value(sum(c**2 for c in d)) < 1e-24:
        raise GeometryError(item, "zero length: its two locations coincide")
    L = length(d)
    return (d / L).applyfunc(sp.simplify if L.free_symbols else (lambda e: e)), L


def check_unit_axis(axis: sp.Matrix | None, item: str, field: str = "axis") -> sp.Matrix:
    """Return ``axis`` after checking it is a unit vector."""
    if axis is None:
        raise GeometryError(item, f"{field} is needed for this choice of forces/moments")
    n2 = numeric_value(sum(c**2 for c in axis))
    if n2 < 1e-24:
        raise GeometryError(item, f"{field} is the zero vector")
    if abs(n2 - 1.0) > 1e-9:
        raise GeometryError(item, f"{field} must be a unit vector, its length is {n2 ** 0.5:.6g}")
    return axis


def perpendicular_basis(unit: sp.Matrix) -> sp.Matrix:
    """Two unit vectors (3x2) spanning the plane normal to ``unit``.

    Deterministic and exact: for a coordinate axis the other two axes in
    right-handed order; otherwise built from the coordinate axis least aligned
    with ``unit``.  Always ``unit . (n1 x n2) = +1``.
    """
    key = tuple(unit)
    hit = _BASES.get(key)
    if hit is None:
        hit = _BASES[key] = sp.ImmutableMatrix(_perpendicular_basis(unit))
        if len(_BASES) > 10_000:
            _BASES.clear()
    return sp.Matrix(hit)


#: unit vector -> its perpendicular basis (the same hinge or steering axis recurs in
#: many items, and simplifying a symbolic basis costs a tenth of a second)
_BASES: dict = {}


def _perpendicular_basis(unit: sp.Matrix) -> sp.Matrix:
    comps = list(unit)
    zeros = [c == 0 for c in comps]
    if sum(zeros) == 2:
        k = zeros.index(False)
        i, j = (k + 1) % 3, (k + 2) % 3
        n1, n2 = sp.zeros(3, 1), sp.zeros(3, 1)
        n1[i], n2[j] = 1, 1
        if sp.sign(comps[k]) < 0:
            n1, n2 = n2, n1
        return n1.row_join(n2)
    mags = [abs(numeric_value(c)) for c in comps]
    e = sp.zeros(3, 1)
    e[mags.index(min(mags))] = 1
    c = e.cross(unit)
    tidy = sp.simplify if unit.free_symbols else sp.radsimp  # numbers: no search needed
    n1 = (c / length(c)).applyfunc(tidy)
    n2 = unit.cross(n1).applyfunc(tidy)
    return n1.row_join(n2)


def direction_rows(count: int, unit: sp.Matrix | None) -> sp.Matrix:
    """EoM's b-matrix: 3 -> I, 2 -> perpendicular basis (transposed), 1 -> unit^T, 0 -> empty."""
    if count == 3:
        return sp.eye(3)
    if count == 0:
        return sp.zeros(0, 3)
    if unit is None:
        raise ValueError(f"{count} held directions need a direction")
    if count == 1:
        return unit.T
    return perpendicular_basis(unit).T
