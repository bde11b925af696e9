"""Laterally loaded planar double A-arm quarter car (EoM_samples
``input_quarter_car_planar_a_arm``).

A 'Chassis' (``m``, no inertia) at (0, 0, 0.3), held to vertical motion ('Chassis
constraint'), carries one corner in the y-z plane at x = ``a``: the 'LF Upper
arm' and 'LF Lower arm' (massless thin rods from the inner pivots (``wui``,
``hui``), (``wli``, ``hli``) to the outer joints (``wuo``, ``huo``), (``wlo``,
``hlo``), hinged about x to the chassis), the massless 'LF Axle' between them
(a hinge about x at the upper ball joint, a two-force point at the lower), the
'LF Wheel+hub' (``mu``) welded to it ('LF Wheel bearing'), the vertical 'LF
Spring' (``ks``, ``cs``) from the middle of the lower arm to the chassis, and the
transient tyre of :func:`symeom.models.builders.transient_tyre` (``kt``, ``ct``;
sidewall ``0.8 kt`` and the slip damper ``cf / u``).  The weights (``g``) and
the lateral load 'Y' at the contact patch, reacted by the arms, set the
preloads; the linear model then carries their geometric stiffness.

This is the model of Minaker and Johrendt's study of lateral-vertical coupling:
a lateral force at the contact patch changes the vertical stiffness of the
corner by ``Y / R``, ``R`` the radius of curvature of the contact patch's path
(not the swing-arm length to the instant centre, nor the roll centre), and it
jacks the chassis by the slope of that path.  At the defaults the arms are
equal and parallel: the axle translates on a circle of the arm length, the roll
centre is on the ground and the swing arm infinitely long (see the tests).
Input 'LF Bump' (the ground under the tyre [m], gains ``kt``, ``ct``);
outputs 'LF Chassis motion', 'LF Suspension travel', 'LF Tire compression' [m]
(the last with the road fed through).

Differences from the input file: every body moves forward at ``u`` (the file
gives the speed to the wheel only, and welds it to an axle at rest, a nominal
motion the bearing does not allow: symeom refuses it; the speed enters only the
tyre's slip damper); both weights use ``g`` (the file uses 9.81 for the wheel's
whatever ``g`` is); the file's ``kinematics`` result (path curvature, swing arm
length, roll centre height, kept for its report) is not part of the model: the
tests compute those from the geometry.  ``ARGUMENT = "Y"``, the load the study
sweeps.
"""

from __future__ import annotations

from symeom import (
    Actuator,
    Body,
    Load,
    Parameter,
    ParameterSet,
    RigidPoint,
    Sensor,
    Spring,
    System,
    model,
    thin_rod,
    weight,
)
from symeom.models.builders import transient_tyre

ARGUMENT = "Y"

PARAMETERS = (
    Parameter("u", 10.0, "m/s", "forward speed"),
    Parameter("a", 1.2, "m", "axle position"),
    Parameter("cf", 40000.0, "N/rad", "cornering stiffness"),
    Parameter("m", 400.0, "kg", "quarter of the chassis mass"),
    Parameter("mu", 40.0, "kg", "wheel and hub mass"),
    Parameter("r", 0.3, "m", "wheel radius"),
    Parameter("tw", 1.5, "m", "track"),
    Parameter("ks", 80000.0, "N/m", "suspension spring rate"),
    Parameter("cs", 4000.0, "N s/m", "suspension damping"),
    Parameter("kt", 150000.0, "N/m", "tyre vertical stiffness"),
    Parameter("ct", 100.0, "N s/m", "tyre vertical damping"),
    Parameter("hui", 0.49, "m", "upper arm inner pivot height"),
    Parameter("huo", 0.49, "m", "upper ball joint height"),
    Parameter("hli", 0.15, "m", "lower arm inner pivot height"),
    Parameter("hlo", 0.15, "m", "lower ball joint height"),
    Parameter("wui", 0.43, "m", "upper arm inner pivot lateral position"),
    Parameter("wuo", 0.745, "m", "upper ball joint lateral position"),
    Parameter("wli", 0.43, "m", "lower arm inner pivot lateral position"),
    Parameter("wlo", 0.745, "m", "lower ball joint lateral position"),
    Parameter("Y", 1000.0, "N", "lateral load at the contact patch (+y, outwards)"),
    Parameter("g", 9.81, "m/s^2", "gravitational acceleration (-z)"),
)


@model(parameters=PARAMETERS, argument=ARGUMENT)
def quarter_car_planar_a_arm(symbolic=(), **values) -> System:
    """Build the laterally loaded planar A-arm quarter car.

    Parameters
    ----------
    symbolic : iterable of str or "all", default ()
        Parameters that become SymPy symbols.
    **values
        See :data:`PARAMETERS`.

    Returns
    -------
    System
        Chassis bounce, the suspension's one freedom, the contact patch's lateral
        slip (first order); input ``LF_Bump`` [m]; outputs ``LF_Chassis_motion``,
        ``LF_Suspension_travel``, ``LF_Tire_compression`` [m].

    Raises
    ------
    ModelError
        If ``u`` is zero (the tyre's slip damper is ``cf / u``).
    """
    p = ParameterSet(PARAMETERS, symbolic, values, "quarter_car_planar_a_arm")
    s = System("quarter_car_planar_a_arm", p.parameters())
    a, tw, r, u, g = p["a"], p["tw"], p["r"], p["u"], p["g"]
    v = (u, 0, 0)
    x = (1, 0, 0)
    s.add(weight(s.add(Body("Chassis", mass=p["m"], location=(0, 0, 0.3), velocity=v)), g))
    s.add(RigidPoint("Chassis constraint", ("Chassis", "ground"), (0, 0, 0.3), forces=2,
                     moments=3, axis=(0, 0, 1)))
    wheel = s.add(Body("LF Wheel+hub", mass=p["mu"], location=(a, tw / 2, r), velocity=v))
    s.add(weight(wheel, g))
    s.add(Body("LF Axle", location=(a, tw / 2 - 0.15, r), velocity=v))
    inner_l, outer_l = (a, p["wli"], p["hli"]), (a, p["wlo"], p["hlo"])
    inner_u, outer_u = (a, p["wui"], p["hui"]), (a, p["wuo"], p["huo"])
    s.add(thin_rod("LF Lower arm", (inner_l, outer_l), 0, velocity=v))
    s.add(thin_rod("LF Upper arm", (inner_u, outer_u), 0, velocity=v))
    s.add(RigidPoint("LF Wheel bearing", ("LF Wheel+hub", "LF Axle"), (a, tw / 2, r), forces=3,
                     moments=3))
    s.add(RigidPoint("LF Upper A-Arm pivot", ("LF Upper arm", "Chassis"), inner_u, forces=3,
                     moments=2, axis=x))
    s.add(RigidPoint("LF Lower A-Arm pivot", ("LF Lower arm", "Chassis"), inner_l, forces=3,
                     moments=2, axis=x))
    s.add(RigidPoint("LF Upper ball joint", ("LF Upper arm", "LF Axle"), outer_u, forces=3,
                     moments=2, axis=x))
    s.add(RigidPoint("LF Lower ball joint", ("LF Lower arm", "LF Axle"), outer_l, forces=2,
                     moments=0, axis=x))
    yw, zw = (p["wlo"] + p["wli"]) / 2, (p["hlo"] + p["hli"]) / 2
    s.add(Spring("LF Spring", ("LF Lower arm", "Chassis"), ((a, yw, zw), (a, yw, zw + 0.4)),
                 stiffness=p["ks"], damping=p["cs"]))
    s.add(Load("Y", "LF Wheel+hub", (a, tw / 2, 0), force=(0, p["Y"], 0)))
    transient_tyre(s, "LF", a=a, track=tw, kt=p["kt"], ct=p["ct"], cornering=p["cf"], u=u)
    line = ((a, tw / 2, r), (a, tw / 2, r - 0.1))
    s.add(Sensor("LF Chassis motion", ("Chassis", "ground"), line, units="m"))
    s.add(Sensor("LF Suspension travel", ("Chassis", "LF Wheel+hub"), line, units="m"))
    s.add(Sensor("LF Tire compression", ("LF Wheel+hub", "ground"), line, actuator="LF Bump",
                 units="m"))
    s.add(Actuator("LF Bump", ("LF Wheel+hub", "ground"), ((a, tw / 2, 0), (a, tw / 2, -0.1)),
                   gain=p["kt"], rate_gain=p["ct"], units="m"))
    return s
