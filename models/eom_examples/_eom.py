"""Helpers that translate eom_pkg's input-file conventions into symeom items.

Only conventions that differ are here; everything else maps one to one
(``rigid_point`` -> :class:`~symeom.RigidPoint`, ``flex_point`` ->
:class:`~symeom.FlexPoint`, ``load`` -> :class:`~symeom.Load`, ...).
"""

from __future__ import annotations

import sympy as sp

from symeom import Beam, Body
from symeom import thin_rod as public_thin_rod
from symeom.parameters import exact_float


def thin_rod(name: str, end1, end2, mass, **body) -> Body:
    """eom_pkg's ``thin_rod(name, end1, end2, mass)``: :func:`symeom.thin_rod` with the two
    ends as separate arguments (the public function takes them as a pair)."""
    return public_thin_rod(name, (end1, end2), mass, **body)


def beam(name: str, bodies, locations, stiffness, perp=None, **kw) -> Beam:
    """eom_pkg's ``beam``: ``stiffness`` there is EI/L [N m]; symeom's Beam takes EI.

    eom_pkg builds the bending planes from an arbitrary null-space basis of the
    beam axis, so its beams are only meaningful with equal stiffness in both
    planes, as here; ``perp`` (any direction not along the beam) defaults to the
    coordinate axis least aligned with it.
    """
    p1, p2 = sp.Matrix(list(locations[0])), sp.Matrix(list(locations[1]))
    d = p2 - p1
    length = sp.sqrt(d.dot(d))
    if perp is None:
        k = min(range(3), key=lambda i: abs(float(d[i])))
        perp = [1 if i == k else 0 for i in range(3)]
    ei = sp.sympify(stiffness) * length
    return Beam(name, bodies, locations, stiffness=(ei, ei), perp=perp, **kw)


def unit_axis(axis) -> tuple:
    """eom_pkg normalizes every ``axis`` (``item_init``); symeom requires unit axes.

    Returns ``axis / |axis|`` exactly (radicals for numbers, expressions for symbols).
    """
    if all(type(c) is int or (type(c) is float and len(repr(c)) <= 8) for c in axis):
        # short decimals are the decimals they read as; a rational over the square root
        # of a rational is already in lowest form, no simplification needed
        a = [exact_float(float(c)) for c in axis]
        n = sp.sqrt(sum(c**2 for c in a))
        return tuple(c / n for c in a)
    a = sp.Matrix([sp.nsimplify(c) if isinstance(c, float) else sp.sympify(c) for c in axis])
    n = sp.sqrt(sum(c**2 for c in a))
    return tuple(sp.simplify(c / n) for c in a)
