"""What the three yaw-plane steer samples share: the chassis, tyres, steer input and sensors.

EoM_samples' ``input_ex_yaw_plane_flex_steer``, ``_roll_steer`` and
``_flex_roll_steer`` are the single-track model of :mod:`symeom.models.yaw_plane`
with massless wheel bodies between the chassis and the tyres; only the way the
wheels are held differs (a steer-compliance hinge and spring, a roll-steer hinge,
or both in series).  The sensors and the tyres are the same in the three files,
and are built here once.

Sign conventions of the files (kept): the steer input 'δ_f' [deg] pushes the front
tyre towards -y (a right turn), and the sensors read ground relative to chassis,
so that in that turn the yaw rate 'r' [deg/s], the lateral acceleration 'a_y'
and 'ru' [g], the understeer angle 'α_u' = δ - (a + b) r / u [deg] are positive
together.
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from symeom import Actuator, Body, FlexPoint, RigidPoint, Sensor, System

#: Gravitational acceleration of the files' sensors in g [m/s^2].
G_SENSOR = sp.Float(9.81)


def chassis(s: System, mass: Any, yaw_inertia: Any, height: Any, u: Any) -> None:
    """The 'chassis' at (0, 0, ``height``) moving forward at ``u``."""
    s.add(Body("chassis", mass=mass, inertia=(0, 0, yaw_inertia), location=(0, 0, height),
               velocity=(u, 0, 0)))


def massless_body(s: System, name: str, x: Any, u: Any, mass: Any = 0) -> None:
    """A wheel or axle body at (``x``, 0, 0): no inertia, ``mass`` (default none)."""
    s.add(Body(name, mass=mass, location=(x, 0, 0), velocity=(u, 0, 0)))


def tyres_and_steer(s: System, p, front: str, rear: str) -> None:
    """'front tire', 'rear tire' (lateral dampers ``C / u`` at the trails behind the axles,
    on the bodies ``front`` and ``rear``) and the steer input 'δ_f' [deg] on ``front``."""
    u, a, b = p["u"], p["a"], p["b"]
    y = (0, 1, 0)
    xf, xr = a - p["ptf"], -b - p["ptr"]
    s.add(FlexPoint("front tire", (front, "ground"), (xf, 0, 0), forces=1, moments=0, axis=y,
                    damping=(p["cf"] / u, 0)))
    s.add(FlexPoint("rear tire", (rear, "ground"), (xr, 0, 0), forces=1, moments=0, axis=y,
                    damping=(p["cr"] / u, 0)))
    tenth = sp.Rational(1, 10)
    s.add(Actuator("δ_f", (front, "ground"), ((xf, 0, 0), (xf, tenth, 0)),
                   gain=p["cf"] * sp.pi / 180, units="°"))


def plane_constraints(s: System, roll: bool) -> None:
    """Hold the chassis in the ground plane ('road'), or let it roll ('bounce' and 'pitch'
    only), and fix its forward motion ('speed')."""
    O, z = (0, 0, 0), (0, 0, 1)
    if roll:
        s.add(RigidPoint("bounce", ("chassis", "ground"), O, forces=1, moments=0, axis=z))
        s.add(RigidPoint("pitch", ("chassis", "ground"), O, forces=0, moments=1,
                         axis=(0, 1, 0)))
    else:
        s.add(RigidPoint("road", ("chassis", "ground"), O, forces=1, moments=2, axis=z))
    s.add(RigidPoint("speed", ("chassis", "ground"), O, forces=1, moments=0, axis=(1, 0, 0)))


def roll_steer_axle(s: System, p, hinge: str, body: str, upright: str, front: bool) -> None:
    """``body`` hinged to the chassis at the trail point about the axis tilted by ``ef``
    (``er``) from x in the x-z plane, and kept from rolling by the ground (``upright``):
    when the chassis rolls by ``phi`` the body steers by ``-tan(ef) phi`` (front) or
    ``tan(er) phi`` (rear) relative to it."""
    a, b = p["a"], p["b"]
    if front:
        e, x, x_axle = p["ef"], a - p["ptf"], a
        axis = (sp.cos(e), 0, sp.sin(e))
    else:
        e, x, x_axle = p["er"], -b - p["ptr"], -b
        axis = (sp.cos(e), 0, -sp.sin(e))
    s.add(RigidPoint(hinge, (body, "chassis"), (x, 0, 0), forces=3, moments=2, axis=axis))
    s.add(RigidPoint(upright, (body, "ground"), (x_axle, 0, 0), forces=0, moments=1,
                     axis=(1, 0, 0)))


def roll_stiffness(s: System, k_phi: Any) -> None:
    """'roll stiffness' ``1 / k_phi`` about x between the chassis and the ground at the origin."""
    s.add(FlexPoint("roll stiffness", ("chassis", "ground"), (0, 0, 0), forces=0, moments=1,
                    axis=(1, 0, 0), stiffness=(0, 1 / k_phi)))


def compliant_wheel(s: System, p, wheel: str, carrier: str, hinge: str, spring: str,
                    front: bool) -> None:
    """``wheel`` hinged about z to ``carrier`` ``lf`` ahead of the axle (``lr`` for the rear),
    held by a lateral spring ``kf`` (``kr``) at the axle: the wheel steers by
    ``-(l + pt) F / (k l^2)`` under a tyre force ``F`` (compliance steer)."""
    x0 = p["a"] if front else -p["b"]
    lever, k = (p["lf"], p["kf"]) if front else (p["lr"], p["kr"])
    s.add(RigidPoint(hinge, (wheel, carrier), (x0 + lever, 0, 0), forces=3, moments=2,
                     axis=(0, 0, 1)))
    s.add(FlexPoint(spring, (carrier, wheel), (x0, 0, 0), forces=1, moments=0,
                    axis=(0, 1, 0), stiffness=(k, 0)))


def sensors(s: System, p, flex_pairs: tuple[tuple[str, str], tuple[str, str]],
            lateral_acceleration: bool = True, roll: bool = False, height: Any = 0) -> None:
    """The files' sensors: 'r', 'β', 'α_u', ('a_y'), 'γ_f', 'γ_r', 'α_f', 'α_r', ('ϕ'), 'ru'.

    ``flex_pairs``: the (wheel, carrier) bodies whose relative yaw 'γ_f' and 'γ_r' read;
    'a_y' reads at the ``height`` of the mass centre (see the roll-steer sample)."""
    u, a, b = p["u"], p["a"], p["b"]
    deg = 180 / sp.pi
    tenth = sp.Rational(1, 10)
    O, up, side = (0, 0, 0), (0, 0, tenth), (0, tenth, 0)
    cg = ("chassis", "ground")
    s.add(Sensor("r", cg, (O, up), twist=True, order=2, gain=deg, units="°/s"))
    s.add(Sensor("β", cg, (O, side), order=2, frame="body", gain=deg / u, units="°"))
    s.add(Sensor("α_u", cg, (O, up), twist=True, order=2, gain=-deg * (a + b) / u,
                 actuator="δ_f", actuator_gain=1, units="°"))
    if lateral_acceleration:
        s.add(Sensor("a_y", cg, ((0, 0, height), (0, tenth, height)), order=3,
                     gain=1 / G_SENSOR, units="ge"))
    for name, pair, x in (("γ_f", flex_pairs[0], a), ("γ_r", flex_pairs[1], -b)):
        s.add(Sensor(name, pair, ((x, 0, 0), (x, 0, tenth)), twist=True, gain=deg, units="°"))
    s.add(Sensor("α_f", cg, ((a, 0, 0), (a, tenth, 0)), order=2, frame="body", gain=deg / u,
                 actuator="δ_f", actuator_gain=-1, units="°"))
    s.add(Sensor("α_r", cg, ((-b, 0, 0), (-b, tenth, 0)), order=2, frame="body",
                 gain=deg / u, units="°"))
    if roll:
        s.add(Sensor("ϕ", cg, ((tenth, 0, 0), O), twist=True, gain=deg, units="°"))
    s.add(Sensor("ru", cg, (O, up), twist=True, order=2, gain=u / G_SENSOR, units="ge"))
