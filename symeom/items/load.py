"""Constant external load item, and the weight helper."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from ._geometry import skew
from .api import GROUND, Context, Contribution, Item, StaticLoad
from .fields import argument, body_ref, option, scalar, text, vector3


@dataclass(frozen=True)
class Load(Item):
    """A constant force and moment on a body.

    Parameters
    ----------
    name : str
    body : str or Body
        The loaded body.
    location : 3 numbers
        Point of application [m].
    force : 3 numbers, default (0, 0, 0)
        Force [N], global axes.
    moment : 3 numbers, default (0, 0, 0)
        Moment [N m], global axes.
    frame : str, default "ground"
        Body whose axes the load stays fixed in: "ground" for a dead load
        (it gives a load stiffness), the loaded body itself for a follower load.
    """

    name: str = argument(text)
    body: str = argument(body_ref)
    location: sp.Matrix = argument(vector3, default=(0, 0, 0))
    force: sp.Matrix = option(vector3, default=(0, 0, 0))
    moment: sp.Matrix = option(vector3, default=(0, 0, 0))
    frame: str = option(body_ref, default=GROUND)

    @property
    def bodies(self) -> tuple[str, str]:
        return (self.body, self.frame)

    def contributions(self, ctx: Context) -> list[Contribution]:
        """The generalized force at the body's centre of mass and the load stiffness.

        A dead load (``frame`` ground) turns with neither body: its moment about
        the centre of mass changes as the body rotates, ``-skew(F)`` on the
        translations and ``-(skew(r) skew(F) + skew(M))`` on the rotations, with
        the opposite sign on the frame body's rotation columns.
        """
        ctx.body(self.frame, self.name)
        r = ctx.radius(self.body, self.location, self.name)
        F, Mo = self.force, self.moment
        force = F.col_join(Mo + skew(r) * F)
        t = skew(r) * skew(F) + skew(Mo)
        own, frame = sp.zeros(6, 6), sp.zeros(6, 6)
        own[:3, 3:], frame[:3, 3:] = -skew(F), skew(F)
        own[3:, 3:], frame[3:, 3:] = -t, t
        return [StaticLoad(self, self.body, force,
                           ((self.body, self.body, own), (self.body, self.frame, frame)))]


def weight(body: Any, g: Any = 9.81) -> Load:
    """The weight of a body: a dead load ``m g`` along -z at its centre of mass.

    Parameters
    ----------
    body : Body
    g : number, expr or 3-vector, default 9.81
        Gravitational acceleration [m/s^2]; a scalar acts along -z, a vector
        (three components) is the acceleration itself.

    Returns
    -------
    Load
        Named ``"<body> weight"``.
    """
    name = f"{body.name} weight"
    if isinstance(g, list | tuple | sp.MatrixBase) or (isinstance(g, np.ndarray) and g.ndim):
        return Load(name, body, body.location, force=body.mass * vector3(g, name, "g"))
    down = scalar(g, name, "g")
    if isinstance(body.mass, sp.Rational) and isinstance(down, sp.Rational):  # numbers
        return Load(name, body, body.location, force=(0, 0, -body.mass * down))
    return Load(name, body, body.location, force=body.mass * sp.Matrix([0, 0, -down]))
