"""Massless (or lumped-mass) bending beam item."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy as sp

from ..errors import GeometryError, InertiaError
from ._base import nonnegative
from ._geometry import skew, unit_between
from .api import Context, Contribution, Elastic, Item, Rows
from .fields import (
    NONNEGATIVE,
    argument,
    body_pair,
    location_pair,
    option,
    scalar,
    scalar_pair,
    text,
    vector3,
)


@dataclass(frozen=True)
class Beam(Item):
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

    name: str = argument(text)
    bodies: tuple[str, str] = argument(body_pair)
    locations: tuple[sp.Matrix, sp.Matrix] = argument(location_pair)
    stiffness: tuple = argument(scalar_pair)
    perp: sp.Matrix = argument(vector3)
    mass_per_length: sp.Expr = option(scalar, default=0,
                                      requires=NONNEGATIVE.with_error("InertiaError"))

    def check(self) -> None:
        """A mass per length that is not negative."""
        nonnegative(self.mass_per_length, self.name, "mass_per_length", InertiaError)

    def contributions(self, ctx: Context) -> list[Contribution]:
        """Eight elastic rows (EoM's line_bend_jacobian): per end two transverse
        displacements and two rotations, both ends with + sign; the stiffness
        ``(1/l) D^T diag(EI1, 3 EI1, EI2, 3 EI2) D`` relates them to the
        relative rotations and the shear/curvature modes of the two planes, and the
        mass per length is lumped with EoM's consistent weights."""
        unit, l = unit_between(self.locations[0], self.locations[1], self.name)
        t = unit.cross(self.perp)
        if all(sp.simplify(c) == 0 for c in t):
            raise GeometryError(self.name, "perp must not be parallel to the beam")
        t = (t / sp.sqrt(sum(c**2 for c in t))).applyfunc(sp.simplify)
        nu = (-unit.cross(t)).row_join(t)
        blocks = []
        for k, (b, loc) in enumerate(zip(self.bodies, self.locations, strict=True)):
            r = ctx.radius(b, loc, self.name)
            blk = sp.zeros(8, 6)
            blk[4 * k : 4 * k + 2, :3] = nu.T
            blk[4 * k : 4 * k + 2, 3:] = -nu.T * skew(r)
            blk[4 * k + 2 : 4 * k + 4, 3:] = nu.T
            blocks.append((b, blk))
        if self.bodies[0] == self.bodies[1]:
            from ..errors import ModelError

            raise ModelError(self.name, f"connects body '{self.bodies[0]}' to itself")
        ei1, ei2 = self.stiffness
        S, Mi = bending_matrices(l, ei1, ei2, self.mass_per_length, sp.Matrix, sp.diag,
                                 sp.Rational(111, 37))
        return [Elastic(self, Rows(tuple(blocks), 8, None), S, sp.zeros(8, 8), Mi)]


def bending_matrices(l: Any, ei1: Any, ei2: Any, mass_per_length: Any,
                     matrix: Callable[[list], Any], diag: Callable[..., Any], ratio: Any
                     ) -> tuple[Any, Any]:
    """A beam's 8x8 stiffness and lumped mass in its eight rows (EoM's line_bend_jacobian
    and consistent-mass weights), written once for SymPy and NumPy.

    ``S = (1/l) D^T diag(EI1, 3 EI1, EI2, 3 EI2) D`` relates the rows to the relative
    rotations and the shear/curvature modes of the two bending planes; the mass per
    length [kg/m] is lumped as ``(m' l / 432) E^T diag(w, 1, w, 1) E`` with EoM's weight
    ``w = ratio = 111/37``.  ``matrix``/``diag`` build a matrix from rows / a diagonal one
    (``sympy.Matrix``/``sympy.diag``, or NumPy's); ``l`` the length [m], ``EI`` [N m^2].
    """
    Dm = matrix([[0, 0, 0, -1, 0, 0, 0, 1], [2 / l, 0, 0, 1, -2 / l, 0, 0, 1],
                 [0, 0, -1, 0, 0, 0, 1, 0], [0, 2 / l, -1, 0, 0, -2 / l, -1, 0]])
    S = (Dm.T @ diag(ei1, 3 * ei1, ei2, 3 * ei2) @ Dm) / l
    E = matrix([[6, 0, 0, l, 6, 0, 0, -l], [8, 0, 0, l, -8, 0, 0, l],
                [0, 6, -l, 0, 0, 6, l, 0], [0, 8, -l, 0, 0, -8, -l, 0]])
    Mi = mass_per_length * l / 432 * (E.T @ diag(ratio, 1, ratio, 1) @ E)
    return S, Mi
