"""Massless rigid two-point link item."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ._base import body_name, pair, vector3
from ._contrib import Constraint, line_hessian
from .spring import line_rows


@dataclass(frozen=True, init=False)
class Link:
    """A massless rigid link: the distance between two points stays constant.

    Parameters
    ----------
    name : str
    bodies : (str or Body, str or Body)
    locations : (3-vector, 3-vector)
        End points [m] (distinct).  The link's tension is solved from static
        equilibrium and gives a geometric stiffness.
    """

    name: str
    bodies: tuple[str, str]
    locations: tuple[sp.Matrix, sp.Matrix]

    def __init__(self, name, bodies, locations):
        set_ = object.__setattr__
        set_(self, "name", str(name))
        set_(self, "bodies", tuple(body_name(b) for b in pair(bodies, name, "bodies")))
        set_(self, "locations", tuple(vector3(p, name, "locations")
                                       for p in pair(locations, name, "locations")))

    def contributions(self, ctx) -> list:
        """One constraint row along the line; its tension gives the line geometric stiffness."""
        rows, unit, radii, length = line_rows(self, ctx, twist=False)
        return [Constraint(self, rows, True, line_hessian(rows, unit, radii, length))]
