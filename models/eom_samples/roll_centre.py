"""Full car on swing axles, for roll-centre studies (EoM_samples ``input_ex_roll_centre``).

A 'chassis' (``m``; ``Ix``, ``Iy``, ``Iz``) at (0, 0, ``hG``) moving forward at
``u`` ('fixed speed' holds its forward perturbation) rides on four swing axles,
written for the left side and mirrored (:func:`symeom.mirror`).  Per corner:
the massless 'LF axle' turns about x on the chassis at the car's centre line,
(a, 0, ``hf``) ('LF susp'); the 'LF wheel' (``muf``, no inertia) spins on it
('LF wheel bearing') and does not slide forward ('LF wheel, X'); the 'LF
spring' (``kf``, ``cf``) stands on the axle 0.15 m inboard of the wheel; a
massless 'LF anti-roll arm', hinged about y on the chassis 0.2 m ahead of the
axle, is pulled by the vertical 'LF drop link' and twists the 'F anti-roll' bar
(``krf`` [N m/rad]) against its mirror image; the tyre is a vertical spring
'LF tire, Z' (``kt``) and a lateral slip damper 'LF tire, Y' (``cfy / u``).  The
rear is the same with ``b``, ``tr``, ``hr``, ``kr``, ``cr``, ``krr``, ``mur``,
``cry``.  Every body carries its weight.

Each swing axle's instant centre is its pivot on the centre line, so the roll
centre of each axle is that pivot, at ``hf`` and ``hr``, and the chassis rolls
about the line through them (see the tests).  The inputs are the four tyres'
lateral forces 'Y_lf', 'Y_lr', 'Y_rf', 'Y_rr' [N] (for an external tyre model;
the input file's study sets ``cfy = cry = 0`` and closes the loop with a
nonlinear tyre); outputs: the tyres' yaw moments 'N_lf' ... (``a`` or ``-b``
times the force, fed through), vertical forces 'Z_lf' ... and slip angles
'α_lf' ..., and 'r' [deg/s], 'z_G' [mm], 'ϕ', 'θ', 'β', 'α_u-δ' [deg], 'ru'
[m/s^2], 'y' [m], 'ψ' [deg].

Differences from the input file: the anti-roll arms move forward at ``u`` with
the chassis they are hinged to (the file leaves them at rest, a nominal motion
the hinge does not allow: symeom refuses it; they are massless, so nothing
else changes); ``g`` is a parameter (the file's 9.81); the yaw-moment sensors 'N_lf' ...
read the chassis with gain 0 and the force fed through (the file reads ground
against ground, which symeom refuses as a sensor joining a body to itself; the
reading is the same, ``a Y_lf``).  The file's function is
``input_full_car_rc``.  ``ARGUMENT = None``: the file's study is a time history,
not a sweep.
"""

from __future__ import annotations

import sympy as sp

from symeom import (
    Actuator,
    Body,
    FlexPoint,
    Link,
    Parameter,
    ParameterSet,
    RigidPoint,
    Sensor,
    Spring,
    System,
    mirror,
    model,
    weight,
)

ARGUMENT = None

PARAMETERS = (
    Parameter("m", 1800.0, "kg", "chassis mass"),
    Parameter("u", 20.0, "m/s", "forward speed"),
    Parameter("a", 1.5, "m", "mass centre to front axle"),
    Parameter("b", 1.5, "m", "mass centre to rear axle"),
    Parameter("tf", 1.6, "m", "front track"),
    Parameter("tr", 1.6, "m", "rear track"),
    Parameter("kf", 30000.0, "N/m", "front suspension stiffness"),
    Parameter("kr", 30000.0, "N/m", "rear suspension stiffness"),
    Parameter("cf", 2500.0, "N s/m", "front suspension damping"),
    Parameter("cr", 2500.0, "N s/m", "rear suspension damping"),
    Parameter("krf", 500.0, "N m/rad", "front anti-roll bar stiffness"),
    Parameter("krr", 500.0, "N m/rad", "rear anti-roll bar stiffness"),
    Parameter("muf", 50.0, "kg", "front wheel mass"),
    Parameter("mur", 50.0, "kg", "rear wheel mass"),
    Parameter("hf", 0.2, "m", "front roll centre height (swing axle pivot)"),
    Parameter("hr", 0.2, "m", "rear roll centre height (swing axle pivot)"),
    Parameter("hG", 0.5, "m", "mass centre height"),
    Parameter("cfy", 40000.0, "N/rad", "front cornering stiffness (per tyre)"),
    Parameter("cry", 40000.0, "N/rad", "rear cornering stiffness (per tyre)"),
    Parameter("Ix", 818.0, "kg m^2", "roll inertia"),
    Parameter("Iy", 3267.0, "kg m^2", "pitch inertia"),
    Parameter("Iz", 3508.0, "kg m^2", "yaw inertia"),
    Parameter("kt", 180000.0, "N/m", "tyre vertical stiffness"),
    Parameter("r", 0.3, "m", "wheel radius"),
    Parameter("g", 9.81, "m/s^2", "gravitational acceleration (-z)"),
)


def _corner(s: System, p, front: bool) -> None:
    """One left corner: wheel, swing axle, spring, anti-roll arm and drop link, tyre."""
    c = "LF" if front else "LR"
    x = p["a"] if front else -p["b"]
    y = (p["tf"] if front else p["tr"]) / 2
    h, k, d, mu, cy = ((p["hf"], p["kf"], p["cf"], p["muf"], p["cfy"]) if front else
                       (p["hr"], p["kr"], p["cr"], p["mur"], p["cry"]))
    u, r, g = p["u"], p["r"], p["g"]
    v = (u, 0, 0)
    X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
    s.add(weight(s.add(Body(f"{c} wheel", mass=mu, location=(x, y, r), velocity=v)), g))
    s.add(weight(s.add(Body(f"{c} axle", location=(x, y - 0.15, r), velocity=v)), g))
    s.add(RigidPoint(f"{c} wheel bearing", (f"{c} wheel", f"{c} axle"), (x, y, r), forces=3,
                     moments=2, axis=Y))
    s.add(RigidPoint(f"{c} wheel, X", (f"{c} wheel", "ground"), (x, y, 0), forces=1, moments=0,
                     axis=X))
    s.add(RigidPoint(f"{c} susp", (f"{c} axle", "chassis"), (x, 0, h), forces=3, moments=2,
                     axis=X))
    arm = (x + (-0.2 if front else 0.2), y - r / 2, r - 0.1)
    s.add(Body(f"{c} anti-roll arm", location=arm, velocity=v))
    s.add(RigidPoint(f"{c} anti-roll hinge", (f"{c} anti-roll arm", "chassis"), arm, forces=3,
                     moments=2, axis=Y))
    s.add(Link(f"{c} drop link", (f"{c} anti-roll arm", f"{c} axle"),
               ((x, y - r / 2, r - 0.1), (x, y - r / 2, r))))
    s.add(Spring(f"{c} spring", (f"{c} axle", "chassis"),
                 ((x, y - 0.15, r), (x, y - 0.15, 2 * r + 0.1)), stiffness=k, damping=d))
    s.add(FlexPoint(f"{c} tire, Z", (f"{c} wheel", "ground"), (x, y, 0), forces=1, moments=0,
                    axis=Z, rolling_axis=Y, stiffness=(p["kt"], 0)))
    s.add(FlexPoint(f"{c} tire, Y", (f"{c} wheel", "ground"), (x, y, 0), forces=1, moments=0,
                    axis=Y, damping=(cy / u, 0)))


def _tyre_signals(s: System, p) -> None:
    """The left tyres' lateral force inputs and their yaw moment, load and slip outputs,
    in the file's order (both actuators, then the sensors by kind)."""
    tenth = sp.Rational(1, 10)
    corners = (("LF", "lf", p["a"], p["tf"] / 2), ("LR", "lr", -p["b"], p["tr"] / 2))
    for c, lc, x, y in corners:
        s.add(Actuator(f"Y_{lc}", (f"{c} wheel", "ground"), ((x, y, 0), (x, y - tenth, 0))))
        # the yaw moment is the force fed through; symeom's sensors join two different bodies
        s.add(Sensor(f"N_{lc}", ("chassis", "ground"), ((0, 0, 0), (1, 0, 0)), gain=0,
                     units="N*m", actuator=f"Y_{lc}", actuator_gain=x))
    for c, lc, x, y in corners:
        s.add(Sensor(f"Z_{lc}", (f"{c} wheel", "ground"), ((x, y, tenth), (x, y, 0)),
                     gain=p["kt"], units="N"))
    for c, lc, x, y in corners:
        s.add(Sensor(f"α_{lc}", (f"{c} wheel", "ground"), ((x, y, 0), (x, y - tenth, 0)),
                     order=2, frame="body", gain=1 / p["u"], units="rad"))


@model(parameters=PARAMETERS, argument=ARGUMENT)
def roll_centre(symbolic=(), **values) -> System:
    """Build the swing-axle full car.

    Parameters
    ----------
    symbolic : iterable of str or "all", default ()
        Parameters that become SymPy symbols.
    **values
        See :data:`PARAMETERS`.

    Returns
    -------
    System
        Inputs ``Y_lf``, ``Y_lr``, ``Y_rf``, ``Y_rr`` [N]; outputs listed in the
        module docstring.
    """
    p = ParameterSet(PARAMETERS, symbolic, values, "roll_centre")
    s = System("roll_centre", p.parameters())
    u, hG, r = p["u"], p["hG"], p["r"]
    chassis = s.add(Body("chassis", mass=p["m"], inertia=(p["Ix"], p["Iy"], p["Iz"]),
                         location=(0, 0, hG), velocity=(u, 0, 0)))
    s.add(weight(chassis, p["g"]))
    s.add(RigidPoint("fixed speed", ("chassis", "ground"), (0, 0, hG), forces=1, moments=0,
                     axis=(1, 0, 0)))
    _corner(s, p, True)
    _corner(s, p, False)
    _tyre_signals(s, p)
    mirror(s)
    for name, x, t, k in (("F anti-roll", p["a"] - 0.2, p["tf"], p["krf"]),
                          ("R anti-roll", -p["b"] + 0.2, p["tr"], p["krr"])):
        side = name[0]
        s.add(Spring(name, (f"L{side} anti-roll arm", f"R{side} anti-roll arm"),
                     ((x, t / 2 - 0.2, r - 0.1), (x, -t / 2 + 0.2, r - 0.1)), stiffness=k,
                     twist=True, preload=0))
    deg = 180 / sp.pi
    tenth = sp.Rational(1, 10)
    cg = ("chassis", "ground")
    top, O = (0, 0, sp.Rational(1, 4)), (0, 0, 0)
    s.add(Sensor("r", cg, (top, O), twist=True, order=2, gain=deg, units="°/s"))
    s.add(Sensor("z_G", cg, (top, O), gain=1000, units="mm"))
    s.add(Sensor("ϕ", cg, (top, (-tenth, 0, top[2])), twist=True, gain=deg, units="°"))
    s.add(Sensor("θ", cg, (top, (0, -tenth, top[2])), twist=True, gain=deg, units="°"))
    s.add(Sensor("β", cg, (top, (0, -tenth, top[2])), order=2, frame="body", gain=deg / u,
                 units="°"))
    L = p["a"] + p["b"]
    s.add(Sensor("α_u-δ", cg, ((0, 0, hG), (0, 0, -tenth)), twist=True, order=2,
                 gain=-deg * L / u, units="°"))
    s.add(Sensor("ru", cg, ((0, 0, hG), (0, 0, -tenth)), twist=True, order=2, gain=u,
                 units="m/s/s"))
    s.add(Sensor("y", cg, (O, (0, -tenth, 0)), units="m"))
    s.add(Sensor("ψ", cg, (O, (0, 0, -tenth)), twist=True, gain=deg, units="°"))
    return s
