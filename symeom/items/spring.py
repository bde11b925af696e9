"""Two-point spring (with damper and inerter) item."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ._base import body_name, pair, scalar, vector3


@dataclass(frozen=True, init=False)
class Spring:
    """A linear spring-damper-inerter between two points.

    Parameters
    ----------
    name : str
    bodies : (str or Body, str or Body)
    locations : (3-vector, 3-vector)
        End points [m]; the reference length is their distance (must be > 0).
    stiffness : number or expr
        [N/m], or [N m/rad] with ``twist=True``.
    damping : number or expr, default 0
        [N s/m] or [N m s/rad].
    inertance : number or expr, default 0
        [kg] or [kg m^2].
    twist : bool, default False
        Act as a torsion spring about the line through the points.
    preload : number or expr, optional
        Tension at the reference configuration [N]; ``None`` (default): solved
        from static equilibrium.
    """

    name: str
    bodies: tuple[str, str]
    locations: tuple[sp.Matrix, sp.Matrix]
    stiffness: sp.Expr
    damping: sp.Expr
    inertance: sp.Expr
    twist: bool
    preload: sp.Expr | None

    def __init__(self, name, bodies, locations, stiffness, damping=0, inertance=0, twist=False,
                 preload=None):
        set_ = object.__setattr__
        set_(self, "name", str(name))
        set_(self, "bodies", tuple(body_name(b) for b in pair(bodies, name, "bodies")))
        set_(self, "locations", tuple(vector3(p, name, "locations")
                                       for p in pair(locations, name, "locations")))
        set_(self, "stiffness", scalar(stiffness))
        set_(self, "damping", scalar(damping))
        set_(self, "inertance", scalar(inertance))
        set_(self, "twist", bool(twist))
        set_(self, "preload", None if preload is None else scalar(preload))
