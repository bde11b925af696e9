"""Inputs and outputs: actuators and sensors."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ._base import body_name, flag, pair, scalar, vector3
from ._contrib import Input, Output
from .spring import line_rows


@dataclass(frozen=True, init=False)
class Actuator:
    """A force (or moment) between two points, proportional to an input ``u``.

    The generalized force is ``gain * u + rate_gain * u'`` along the line of
    the points; a positive input pushes the points apart (the force on body 1
    points from location 2 to location 1).

    Parameters
    ----------
    name : str
        Also the input's signal name (spaces become underscores).
    bodies, locations : pairs
    gain, rate_gain : number or expr, default 1, 0
        Include any unit conversion (e.g. the tyre stiffness for a road
        displacement input: gain = kt [N/m] with units "m").
    twist : bool, default False
        A moment about the line instead of a force.
    units : str, default "N"
        Units of the input signal.
    """

    #: Names of actuators become input signal names (System.add keeps them distinct).
    name_kind = ("actuators", "input signal name", "")

    name: str
    bodies: tuple[str, str]
    locations: tuple[sp.Matrix, sp.Matrix]
    gain: sp.Expr
    rate_gain: sp.Expr
    twist: bool
    units: str

    def __init__(self, name, bodies, locations, gain=1, rate_gain=0, twist=False, units="N"):
        set_ = object.__setattr__
        set_(self, "name", str(name))
        set_(self, "bodies", tuple(body_name(b) for b in pair(bodies, name, "bodies")))
        set_(self, "locations", tuple(vector3(p, name, "locations")
                                       for p in pair(locations, name, "locations")))
        set_(self, "gain", scalar(gain, name, "gain"))
        set_(self, "rate_gain", scalar(rate_gain, name, "rate_gain"))
        set_(self, "twist", flag(twist, name, "twist"))
        set_(self, "units", str(units))

    def contributions(self, ctx) -> list:
        """Force (or moment) directions along the line, with the gains."""
        rows = line_rows(self, ctx, self.twist)[0]
        return [Input(self, rows, self.gain, self.rate_gain, self.units)]


@dataclass(frozen=True, init=False)
class Sensor:
    """A measurement of the relative motion of two points.

    The reading is ``gain`` times the extension of location 1 -> location 2
    (body 2 relative to body 1 along the line), or with ``twist`` the rotation of
    body 2 relative to body 1 about the line.

    Parameters
    ----------
    name : str
        Also the output's signal name (spaces become underscores).
    bodies, locations : pairs
    gain : number or expr, default 1
    order : {1, 2, 3}, default 1
        Displacement, velocity or acceleration.
    frame : {"global", "body"}, default "global"
        Velocities/accelerations as time derivatives of global displacements,
        or body-frame velocities (EoM's frame 0; order 2 or 3 only).
    twist : bool, default False
    actuator : str, optional
        Name of an actuator whose input feeds through to this output with
        ``actuator_gain``.
    actuator_gain : number, default -1
    units : str, default "m"
    """

    #: Names of sensors become output signal names (System.add keeps them distinct).
    name_kind = ("sensors", "output signal name", "")

    name: str
    bodies: tuple[str, str]
    locations: tuple[sp.Matrix, sp.Matrix]
    gain: sp.Expr
    order: int
    frame: str
    twist: bool
    actuator: str | None
    actuator_gain: sp.Expr
    units: str

    def __init__(self, name, bodies, locations, gain=1, order=1, frame="global", twist=False,
                 actuator=None, actuator_gain=-1, units="m"):
        from ..errors import ModelError

        set_ = object.__setattr__
        set_(self, "name", str(name))
        set_(self, "bodies", tuple(body_name(b) for b in pair(bodies, name, "bodies")))
        set_(self, "locations", tuple(vector3(p, name, "locations")
                                       for p in pair(locations, name, "locations")))
        set_(self, "gain", scalar(gain, name, "gain"))
        if isinstance(order, bool) or order not in (1, 2, 3):
            raise ModelError(name, f"order must be 1, 2 or 3, got {order!r}")
        if frame in (0, "body", "local"):
            frame = "body"
        elif frame in (1, "global", "ground"):
            frame = "global"
        else:
            raise ModelError(name, f"frame must be 'global' or 'body', got {frame!r}")
        if frame == "body" and order == 1:
            raise ModelError(name, "a body-frame sensor must measure velocity or acceleration "
                                   "(order 2 or 3)")
        set_(self, "order", int(order))
        set_(self, "frame", frame)
        set_(self, "twist", flag(twist, name, "twist"))
        set_(self, "actuator", None if actuator is None else body_name(actuator))
        set_(self, "actuator_gain", scalar(actuator_gain, name, "actuator_gain"))
        set_(self, "units", str(units))

    def contributions(self, ctx) -> list:
        """Reading rows along the line, with the gain, order and frame."""
        rows = line_rows(self, ctx, self.twist)[0]
        return [Output(self, rows, self.gain, self.order, self.frame, self.actuator,
                       self.actuator_gain, self.units)]
