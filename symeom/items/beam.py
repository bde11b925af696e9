"""Massless (or lumped-mass) bending beam item."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ._base import body_name, pair, scalar, vector3


@dataclass(frozen=True, init=False)
class Beam:
    """An Euler-Bernoulli beam in bending between two points.

    Parameters
    ----------
    name : str
    bodies : (str or Body, str or Body)
    locations : (3-vector, 3-vector)
        Beam ends [m].
    stiffness : (EI1, EI2)
        Bending stiffnesses [N m^2] in the two planes (not EI/L).
    perp : 3-vector
        A direction not along the beam, fixing the first bending plane.
    mass_per_length : number, default 0
        [kg/m], lumped onto the ends with EoM's consistent-mass weights.
    """

    name: str
    bodies: tuple[str, str]
    locations: tuple[sp.Matrix, sp.Matrix]
    stiffness: tuple
    perp: sp.Matrix
    mass_per_length: sp.Expr

    def __init__(self, name, bodies, locations, stiffness, perp, mass_per_length=0):
        set_ = object.__setattr__
        set_(self, "name", str(name))
        set_(self, "bodies", tuple(body_name(b) for b in pair(bodies, name, "bodies")))
        set_(self, "locations", tuple(vector3(p, name, "locations")
                                       for p in pair(locations, name, "locations")))
        set_(self, "stiffness", tuple(scalar(k) for k in pair(stiffness, name, "stiffness")))
        set_(self, "perp", vector3(perp, name, "perp"))
        set_(self, "mass_per_length", scalar(mass_per_length))
