"""Full car with double A-arms, open differentials and linear tyres, mirrored
(EoM_samples ``input_ex_full_car_A_arm_diff``).

A 'Chassis' (``m``; ``Ix``, ``Iy``, ``Iz``) at (0, 0, ``hG``) moving at ``u``, free in
all six directions, with its weight.  Each left corner ('LF' at x = ``a``, 'LR' at
x = ``-b``) is :func:`~symeom.models.builders.a_arm_corner`: the massless
'Wheel+hub' (spin inertia ``Iw``, spinning at ``u / r``) on the 'Upright' (``muf``,
``mur``, with its weight), the upper A-arm as two links and the tie-rod link to
the chassis, the massless 'Lower A-arm' body with its pivots, the 'Suspension
spring' (``kf``, ``cf`` / ``kr``, ``cr``) and an anti-roll arm with its drop link, at
the hard points of :class:`~symeom.models.builders.AArmGeometry`.  Tyres
(:func:`~symeom.models.builders.point_tyre`): 'Tire Z' (``kt``), the slip damper
'Tire' (``cfy / u``, ``cry / u`` per tyre) and the rigid 'Tire X' (no longitudinal
slip).  Each axle has an open differential
(:func:`~symeom.models.builders.differential_drive`: carrier, spider gear,
half-shafts with plunge and CV joints) with the input 'Front axle torque' /
'Rear axle torque' and the output 'Front axle speed' / 'Rear axle speed'.  The
anti-roll bars 'Front Anti-roll bar', 'Rear anti-roll bar' (``krf``, ``krr``
[N m/rad]).  Per corner the inputs 'Tire Y', 'Tire Fz' (tyre forces [N]),
'Brake' [N m] and 'Tire z' (road [m]) and the outputs 'Tire α', 'Tire load',
'Camber', 'Roll steer'; for the chassis 'u', 'v', 'w', 'p', 'q', 'r', 'x', 'y',
'z', 'ϕ', 'θ', 'ψ', 'zddot_P', 'β' [°], 'α_u' and the inputs 'Xa' and the steer
'δ_f' [rad], which only feeds through to the front slip angles.
:func:`symeom.mirror` adds the right side.

Parameter defaults: EoM_samples' ``full_car_A_arm_diff.jl`` with its
``specifications/full_car_specs.jl`` (front weight fraction 0.55 of 2.63 m;
cornering stiffnesses 1437 and 1507 N/deg per tyre).

Differences from the input file: three names the file gives twice (symeom names
items uniquely): the rigid longitudinal point 'LF Tire' is 'LF Tire X', the
vertical force input 'LF Tire Z' is 'LF Tire Fz' and the tyre load sensor 'LF Tire
Z' is 'LF Tire load' (the same for every corner); the front and rear geometries
are one (``AArmGeometry.specification(r)``, as in the specs file); the dummy steer
input 'δ_f' acts between the chassis and the ground with a zero gain (EoM
attaches it to the chassis at both ends; symeom refuses an item between a body
and itself); the rigid 'Tire X' is a rolling contact (``rolling_axis`` y; the file
holds a material point of the spinning wheel, a spurious stiffness against the
spin).  At ``u = 0`` the file leaves the slip dampers and slip-angle
sensors out; so does this model, and also 'β' and 'α_u' (their gains divide by
``u``).  ``ARGUMENT = None``: EoM_samples' scripts run it at one speed
(the speed ``u`` is a parameter like the others).

Zero roots: the free rolling ``x`` (a Jordan chain: ``x`` grows at a constant
speed perturbation) and the lateral position with the heading (a chain: at a
constant heading ``psi`` the car drives straight, ``y' = u psi``, nothing deflects
and no tyre slips), a four-fold zero in exact arithmetic.  The massless lower
A-arms are declared at rest; they move with the chassis
(:func:`symeom.symbolic.assembly.carried_velocities`): taken at rest, their
suspension dampers saw the chassis pass at ``u`` and resisted the heading, a root
at +9.2e-6 1/s.
"""

from __future__ import annotations

import math

import sympy as sp

from symeom import (
    Actuator,
    Body,
    Parameter,
    ParameterSet,
    Sensor,
    Spring,
    System,
    mirror,
    model,
    weight,
)
from symeom.models.builders import AArmGeometry, a_arm_corner, differential_drive, point_tyre

ARGUMENT = None

_DTR = math.pi / 180

PARAMETERS = (
    Parameter("u", 22.4, "m/s", "forward speed"),
    Parameter("m", 1565.0, "kg", "chassis mass"),
    Parameter("a", 2.63 * 0.45, "m", "chassis mass centre to front axle"),
    Parameter("b", 2.63 * 0.55, "m", "chassis mass centre to rear axle"),
    Parameter("tf", 1.8, "m", "front track"),
    Parameter("tr", 1.8, "m", "rear track"),
    Parameter("hG", 0.57, "m", "chassis mass centre height"),
    Parameter("Ix", 818.0, "kg m^2", "chassis roll inertia"),
    Parameter("Iy", 3267.0, "kg m^2", "chassis pitch inertia"),
    Parameter("Iz", 3508.0, "kg m^2", "chassis yaw inertia"),
    Parameter("kf", 50000.0, "N/m", "front spring rate"),
    Parameter("kr", 50000.0, "N/m", "rear spring rate"),
    Parameter("cf", 1800.0, "N s/m", "front damping"),
    Parameter("cr", 1700.0, "N s/m", "rear damping"),
    Parameter("krf", 1000.0, "N m/rad", "front anti-roll bar torsion rate"),
    Parameter("krr", 800.0, "N m/rad", "rear anti-roll bar torsion rate"),
    Parameter("muf", 50.0, "kg", "front unsprung mass (per wheel)"),
    Parameter("mur", 50.0, "kg", "rear unsprung mass (per wheel)"),
    Parameter("cfy", 1437 / _DTR, "N/rad", "front cornering stiffness (per tyre)"),
    Parameter("cry", 1507 / _DTR, "N/rad", "rear cornering stiffness (per tyre)"),
    Parameter("kt", 180000.0, "N/m", "tyre vertical stiffness"),
    Parameter("Iw", 1.75, "kg m^2", "wheel spin inertia"),
    Parameter("r", 0.315, "m", "wheel radius"),
    Parameter("g", 9.81, "m/s^2", "gravitational acceleration (-z)"),
)


@model(parameters=PARAMETERS, argument=ARGUMENT)
def full_car_a_arm_diff(symbolic=(), **values) -> System:
    """Build the mirrored A-arm full car with open differentials.

    Parameters
    ----------
    symbolic : iterable of str or "all", default ()
        Parameters that become SymPy symbols.
    **values
        See :data:`PARAMETERS`.

    Returns
    -------
    System
        Inputs and outputs as the module docstring lists them.
    """
    p = ParameterSet(PARAMETERS, symbolic, values, "full_car_a_arm_diff")
    s = System("full_car_a_arm_diff", p.parameters())
    u, a, b, hG, kt, r = p["u"], p["a"], p["b"], p["hG"], p["kt"], p["r"]
    geometry = AArmGeometry.specification(r)
    s.add(weight(s.add(Body("Chassis", mass=p["m"], inertia=(p["Ix"], p["Iy"], p["Iz"]),
                            location=(0, 0, hG), velocity=(u, 0, 0))), p["g"]))
    tenth = sp.Rational(1, 10)
    sliding = not sp.sympify(u).is_zero
    for c, x, track, axle, front in (("LF", a, p["tf"], "f", True),
                                     ("LR", -b, p["tr"], "r", False)):
        y = track / 2
        a_arm_corner(s, c, geometry, a=x, track=track, upright_mass=p[f"mu{axle}"],
                     wheel_inertia=p["Iw"], u=u, ks=p[f"k{axle}"], cs=p[f"c{axle}"],
                     front=front)
        s.add(weight(s[f"{c} Upright"], p["g"]))
        point_tyre(s, f"{c} Wheel+hub", (x, y, 0), vertical=f"{c} Tire Z", kt=kt,
                   lateral=f"{c} Tire" if sliding else None, cornering=p[f"c{axle}y"], u=u,
                   longitudinal=f"{c} Tire X")
        wheel = f"{c} Wheel+hub"
        ground, down = (x, y, 0), (x, y, -tenth)
        if sliding:
            s.add(Sensor(f"{c} Tire α", (wheel, "ground"), (ground, (x, y - tenth, 0)),
                         frame="body", order=2, gain=1 / u, units="rad",
                         **({"actuator": "δ_f", "actuator_gain": -1} if front else {})))
        s.add(Actuator(f"{c} Tire Y", (wheel, "ground"), (ground, (x, y - tenth, 0))))
        s.add(Actuator(f"{c} Tire Fz", (wheel, "ground"), (ground, down)))
        s.add(Actuator(f"{c} {'Brake' if front else 'brake'}", (wheel, f"{c} Upright"),
                       ((x, y, r), (x, y + tenth, r)), twist=True, units="N*m"))
        s.add(Actuator(f"{c} Tire z", (wheel, "ground"), (ground, down), gain=kt, units="m"))
        s.add(Sensor(f"{c} Tire load", (wheel, "ground"), (ground, down), gain=kt,
                     actuator=f"{c} Tire z", actuator_gain=-kt, units="N"))
        s.add(Sensor(f"{c} Camber", (wheel, "ground"), ((x, y, r), (x - tenth, y, r)),
                     twist=True, units="rad"))
        s.add(Sensor(f"{c} Roll steer", (wheel, "Chassis"), ((x, y, r), (x, y, r - tenth)),
                     twist=True, units="rad"))
        differential_drive(s, c, a=x, track=track, r=r, front=front, gear_offset=tenth)
    z_arm = geometry.sle[2] - sp.Rational(1, 20)
    for name, axle, x in (("Front Anti-roll bar", "F", a - sp.Rational(1, 4)),
                          ("Rear anti-roll bar", "R", -b + sp.Rational(1, 4))):
        end = (x, sp.Rational(45, 100), z_arm)
        s.add(Spring(name, (f"L{axle} Anti-roll arm", f"R{axle} Anti-roll arm"),
                     (end, (end[0], -end[1], end[2])), stiffness=p[f"kr{axle.lower()}"],
                     twist=True))
    mirror(s)
    _chassis_signals(s, a, b, hG, u)
    return s


def _chassis_signals(s: System, a, b, hG, u) -> None:
    """The sensors and actuators the file adds after mirroring."""
    tenth = sp.Rational(1, 10)
    G = (0, 0, hG)
    back, side, down = (-tenth, 0, hG), (0, -tenth, hG), (0, 0, hG - tenth)
    both = ("Chassis", "ground")
    for name, to, twist, order in (("u", back, False, 2), ("v", side, False, 2),
                                   ("w", down, False, 2), ("p", back, True, 2),
                                   ("q", side, True, 2), ("r", down, True, 2),
                                   ("x", back, False, 1), ("y", side, False, 1),
                                   ("z", down, False, 1), ("ϕ", back, True, 1),
                                   ("θ", side, True, 1), ("ψ", down, True, 1)):
        s.add(Sensor(name, both, (G, to), twist=twist, order=order,
                     units=("rad" if twist else "m") + ("/s" if order == 2 else "")))
    s.add(Sensor("zddot_P", both, ((a / 2, 0, hG), (a / 2, 0, hG - tenth)), order=3,
                 units="m/s^2"))
    origin = (0, 0, 0)
    if not sp.sympify(u).is_zero:  # both readings divide by the speed
        _slip_sensors(s, origin, a, b, u)
    s.add(Actuator("Xa", both, (G, (tenth, 0, hG))))
    s.add(Actuator("δ_f", both, (G, (tenth, 0, hG)), gain=0, units="rad"))


def _slip_sensors(s: System, origin, a, b, u) -> None:
    tenth = sp.Rational(1, 10)
    both = ("Chassis", "ground")
    s.add(Sensor("β", both, (origin, (0, tenth, 0)), order=2, frame="body",
                 gain=180 / sp.pi / u, units="°"))
    s.add(Sensor("α_u", both, (origin, (0, 0, tenth)), twist=True, order=2, gain=-(a + b) / u,
                 actuator="δ_f", actuator_gain=1, units="rad"))
