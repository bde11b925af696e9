"""Full car with double A-arms and a rack-and-pinion steering system, mirrored
(EoM_samples ``input_full_car_steering``, "EoM Sedan").

A 'Chassis' (``m``; ``Ix``, ``Iy``, ``Iz``) at (0, 0, ``hG``) moving at ``u``, free in
all six directions, with its weight.  Each left corner ('LF' at x = ``a``, 'LR' at
x = ``-b``) is :func:`~symeom.models.builders.a_arm_corner` at the file's default
hard points (:meth:`~symeom.models.builders.AArmGeometry.steering`): the
massless 'Wheel+hub' (spin inertia ``Iw``) on the 'Upright' (``muf``, ``mur``), the
upper A-arm as two links, the lower A-arm body, the 'Suspension spring' (``kf``,
``cf`` / ``kr``, ``cr``) and an anti-roll arm; the front tie-rods end on the
steering 'Rack', the rear ones on the chassis.  The steering gear
(:func:`~symeom.models.builders.rack_and_pinion`): the 'Rack' (20 kg) slides
sideways, the 'Pinion' (0.2 kg m^2 about x, radius 0.01 m) drives it, the input
'L' is the steering torque [N m].  Tyres: 'Tire, Z' (``kt``, ``ct``) and the
longitudinal slip damper 'Tire, X' (``20000 / u``); the lateral tyre forces are
the inputs 'Y_lf' ... and the aligning moments 'N_lf' ... (EoM_samples' driver script
closes the loop with a nonlinear tyre), so the car alone has no lateral
stiffness (its free steering, yaw and roll then have a slow real root, -0.0039 1/s
at 80 km/h; +0.040 1/s in ``convention="eom"``, whose body-frame velocities give
the suspension dampers between the chassis and the massless lower A-arms, declared
at rest, a speed-dependent stiffness).  Outputs per corner (lf, lr, rf, rr):
'Zs_lf',
'Zd_lf' (tyre load, spring and damper parts), 'u_lf', 'v_lf' (contact point
velocities in the wheel's frame), 'δ_lf' (steer angle relative to the chassis),
'γ_lf' (camber); for the chassis 'β', 'Chassis p', 'Chassis q', 'r', 'y', 'z',
'ϕ', 'θ', 'ψ', 'ru' and 'α_u-δ'.
:func:`symeom.mirror` adds the right side.

Parameter defaults are the file's (its ``chassis`` and ``susp`` structs and
keyword defaults), except the speed: the file's default ``u = 0`` divides by zero
in 'Tire, X' (and 'β'), which symeom refuses (``ModelError``); ``u`` is
EoM_samples' driver speed, 80 km/h.

Differences from the input file: the pinion's rotary damper, a second item named
'Pinion housing' in the file (symeom names items uniquely), is the 'Column
damper'; the rack and the pinion move forward at ``u`` with the chassis (the
file leaves them at rest, a nominal motion the rack housing does not allow).
``ARGUMENT = None``: EoM_samples' scripts run it at one speed (the speed ``u`` is
a parameter like the others).
"""

from __future__ import annotations

import sympy as sp

from symeom import (
    Actuator,
    Body,
    ModelError,
    Parameter,
    ParameterSet,
    Sensor,
    Spring,
    System,
    mirror,
    model,
    weight,
)
from symeom.models.builders import AArmGeometry, a_arm_corner, point_tyre, rack_and_pinion

ARGUMENT = None

PARAMETERS = (
    Parameter("u", 80 / 3.6, "m/s", "forward speed"),
    Parameter("m", 1800.0, "kg", "chassis mass"),
    Parameter("hG", 0.5, "m", "chassis mass centre height"),
    Parameter("Ix", 818.0, "kg m^2", "chassis roll inertia"),
    Parameter("Iy", 3267.0, "kg m^2", "chassis pitch inertia"),
    Parameter("Iz", 3508.0, "kg m^2", "chassis yaw inertia"),
    Parameter("a", 1.5, "m", "chassis mass centre to front axle"),
    Parameter("b", 1.5, "m", "chassis mass centre to rear axle"),
    Parameter("tf", 1.5, "m", "front track"),
    Parameter("tr", 1.5, "m", "rear track"),
    Parameter("kf", 30000.0, "N/m", "front spring rate"),
    Parameter("kr", 30000.0, "N/m", "rear spring rate"),
    Parameter("cf", 2500.0, "N s/m", "front damping"),
    Parameter("cr", 2500.0, "N s/m", "rear damping"),
    Parameter("krf", 500.0, "N m/rad", "front anti-roll bar torsion rate"),
    Parameter("krr", 500.0, "N m/rad", "rear anti-roll bar torsion rate"),
    Parameter("muf", 20.0, "kg", "front unsprung mass (per wheel)"),
    Parameter("mur", 20.0, "kg", "rear unsprung mass (per wheel)"),
    Parameter("kt", 180000.0, "N/m", "tyre vertical stiffness"),
    Parameter("ct", 100.0, "N s/m", "tyre vertical damping"),
    Parameter("r", 0.3, "m", "wheel radius"),
    Parameter("Iw", 1.0, "kg m^2", "wheel spin inertia"),
    Parameter("g", 9.81, "m/s^2", "gravitational acceleration (-z)"),
)


@model(parameters=PARAMETERS, argument=ARGUMENT)
def full_car_steering(symbolic=(), **values) -> System:
    """Build the mirrored A-arm full car with rack-and-pinion steering.

    Parameters
    ----------
    symbolic : iterable of str or "all", default ()
        Parameters that become SymPy symbols.
    **values
        See :data:`PARAMETERS`.

    Returns
    -------
    System
        Inputs ``L`` [N m], ``Y_lf`` ... [N], ``N_lf`` ... [N m]; outputs as the module
        docstring lists them.
    """
    p = ParameterSet(PARAMETERS, symbolic, values, "full_car_steering")
    s = System("full_car_steering", p.parameters())
    u, a, b, hG, kt, ct, r = p["u"], p["a"], p["b"], p["hG"], p["kt"], p["ct"], p["r"]
    if sp.sympify(u).is_zero:
        raise ModelError("LF Tire, X", "the speed u must be non-zero (the slip damper is "
                                       "20000 / u)")
    geometry = AArmGeometry.steering(r)
    s.add(weight(s.add(Body("Chassis", mass=p["m"], inertia=(p["Ix"], p["Iy"], p["Iz"]),
                            location=(0, 0, hG), velocity=(u, 0, 0))), p["g"]))
    tenth = sp.Rational(1, 10)
    z_arm = geometry.sle[2] - sp.Rational(1, 20)
    for c, x, track, axle, front in (("LF", a, p["tf"], "f", True),
                                     ("LR", -b, p["tr"], "r", False)):
        y = track / 2
        a_arm_corner(s, c, geometry, a=x, track=track, upright_mass=p[f"mu{axle}"],
                     wheel_inertia=p["Iw"], u=u, ks=p[f"k{axle}"], cs=p[f"c{axle}"],
                     front=front, tie_rod_to="Rack" if front else "Chassis")
        s.add(weight(s[f"{c} Upright"], p["g"]))
        end = (x - sp.Rational(1, 4) * (1 if front else -1), sp.Rational(45, 100), z_arm)
        s.add(Spring("Front Anti-roll bar" if front else "Rear anti-roll bar",
                     (f"{c} Anti-roll arm", f"R{c[1]} Anti-roll arm"),
                     (end, (end[0], -end[1], end[2])), stiffness=p[f"kr{axle}"], twist=True))
        wheel, low = f"{c} Wheel+hub", c.lower()
        point_tyre(s, wheel, (x, y, 0), vertical=f"{c} Tire, Z", kt=kt, ct=ct,
                   longitudinal=f"{c} Tire, X", longitudinal_damping=20000 / u)
        ground, down = (x, y, 0), (x, y, -tenth)
        centre, back = (x, y, r), (x - tenth, y, r)
        s.add(Actuator(f"Y_{low}", (wheel, "ground"), (ground, (x, y - tenth, 0))))
        s.add(Actuator(f"N_{low}", (wheel, "ground"), (ground, down), twist=True, units="N*m"))
        s.add(Sensor(f"Zs_{low}", (wheel, "ground"), (ground, down), gain=kt, units="N"))
        s.add(Sensor(f"Zd_{low}", (wheel, "ground"), (ground, down), order=2, gain=ct,
                     units="N"))
        s.add(Sensor(f"u_{low}", (wheel, "ground"), (centre, back), order=2, frame="body",
                     units="m/s"))
        s.add(Sensor(f"v_{low}", (wheel, "ground"), (ground, (x, y - tenth, 0)), order=2,
                     frame="body", units="m/s"))
        s.add(Sensor(f"δ_{low}", (wheel, "Chassis"), (centre, (x, y, r - tenth)), twist=True,
                     units="rad"))
        s.add(Sensor(f"γ_{low}", (wheel, "ground"), (centre, back), twist=True, units="rad"))
    mirror(s)
    _chassis_signals(s, a, b, hG, u)
    itre = geometry.itre
    rack_and_pinion(s, (a + itre[0], 0, itre[2]), velocity=(u, 0, 0))
    return s


def _chassis_signals(s: System, a, b, hG, u) -> None:
    """The chassis sensors the file adds after mirroring."""
    tenth = sp.Rational(1, 10)
    G = (0, 0, hG)
    back, side, down = (-tenth, 0, hG), (0, -tenth, hG), (0, 0, hG - tenth)
    both = ("Chassis", "ground")
    s.add(Sensor("β", both, (G, side), gain=1 / u, order=2, frame="body", units="rad"))
    s.add(Sensor("Chassis p", both, (G, back), twist=True, order=2, units="rad/s"))
    s.add(Sensor("Chassis q", both, (G, side), twist=True, order=2, units="rad/s"))
    s.add(Sensor("r", both, (G, down), twist=True, order=2, units="rad/s"))
    s.add(Sensor("y", both, (G, side)))
    s.add(Sensor("z", both, (G, down)))
    s.add(Sensor("ϕ", both, (G, back), twist=True, units="rad"))
    s.add(Sensor("θ", both, (G, side), twist=True, units="rad"))
    s.add(Sensor("ψ", both, (G, down), twist=True, units="rad"))
    s.add(Sensor("ru", both, (G, down), twist=True, order=2, gain=u, units="m/s^2"))
    s.add(Sensor("α_u-δ", both, (G, down), twist=True, order=2, gain=-(a + b) / u,
                 units="m/s^2"))
