"""Full car with double A-arms as massless links and linear tyres, mirrored
(EoM_samples ``input_ex_full_car_A_arm``).

A 'chassis' (``m``; ``Ix``, ``Iy``, ``Iz``) at (0, 0, ``hG``) moving at ``u``, free in
all six directions, with its weight.  Each left corner ('LF' at x = ``a``, 'LR' at
x = ``-b``) is :func:`~symeom.models.builders.five_link_corner`: the 'wheel'
(``muf``, ``mur``, with its weight) on the massless 'axle', which five links
(tie-rod, two legs of each A-arm) hold to the chassis at the hard points of
:class:`~symeom.models.builders.AArmGeometry`; the 'spring' (``kf``, ``cf`` /
``kr``, ``cr``) and an anti-roll arm with a drop link.  The tyres
(:func:`~symeom.models.builders.point_tyre`): 'tire, Z' (``kt``), 'tire, Y' (the
slip damper ``cfy / u``, ``cry / u`` per tyre) and the rigid 'wheel, X' (no
longitudinal slip: the wheels' spin is free and massless).  The anti-roll bars
'F anti-roll', 'R anti-roll' (``krf``, ``krr`` [N m/rad], torsion between the left
and right arms). Inputs per corner (lf, lr, rf, rr): the tyre forces 'Y_lf' [N] (a
nonlinear tyre closes the loop in EoM_samples' time histories) and the road 'u_lf'
[m]; for the car the 'm_lr', 'm_rr' axle torques, the aerodynamic force 'Xa' and the
steer angle 'δ' [°], which only feeds through to the front slip-angle sensors.
Outputs: the tyre loads 'Z_lf', slip angles 'α_lf', yaw rate 'r' [°/s], 'z_G' [mm],
roll 'ϕ', pitch 'θ', sideslip 'β', understeer angle 'α_u' [°], 'zddot_P' [g], 'x_G',
'u_G' [km/h], 'y' [m], 'ψ' [°]. :func:`symeom.mirror` adds the right side.

Parameter defaults: the input file has none; they are those of EoM_samples'
``full_car_A_arm_time_history.jl`` (``r = 0.315``, ``u = 22.4``, ``a``, ``b``
from 2.631 m and the front weight fraction 0.55) and its
``specifications/full_car_specs.jl`` (geometry, springs, dampers, anti-roll
bars), except the cornering stiffnesses: that script sets them to zero (its
nonlinear tyre model supplies the lateral forces); here they are the linear
tyre of ``full_car_A_arm_diff.jl`` (1437 and 1507 N/deg per tyre), so that the
model corners on its own.

Differences from the input file: the front and rear geometries are one
(``AArmGeometry.specification(r)``, as in the specs file; the geometry is not a
parameter); ``r`` is one radius front and rear; the massless bodies carry no
weight item (it is zero); the dummy steer input 'δ' acts between the chassis and
the ground with a zero gain (EoM attaches it to the ground at both ends; symeom
refuses an item between a body and itself); the tyre-load sensors 'Z_lf' feed the
road through with ``-kt`` (the file's ``+kt`` adds the road's rise to the wheel's,
``kt (z_w + z_r)``; ``-kt`` is the load change ``kt (z_w - z_r)`` that EoM_samples'
script subtracts from the static load, as in ``input_ex_full_car_A_arm_diff``);
the rigid 'wheel, X' is a rolling contact (``rolling_axis`` y; the file holds a
material point of the wheel); sensors whose EoM units are degrees keep EoM's gains
(180/π).  ``ARGUMENT = None``: EoM_samples' scripts run it at
one speed (the speed ``u`` is a parameter like the others).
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
from symeom.models.builders import AArmGeometry, five_link_corner, point_tyre

ARGUMENT = None

_DTR = math.pi / 180

PARAMETERS = (
    Parameter("u", 22.4, "m/s", "forward speed"),
    Parameter("m", 1565.0, "kg", "chassis mass"),
    Parameter("a", 2.631 * 0.45, "m", "chassis mass centre to front axle"),
    Parameter("b", 2.631 * 0.55, "m", "chassis mass centre to rear axle"),
    Parameter("tf", 1.5, "m", "front track"),
    Parameter("tr", 1.5, "m", "rear track"),
    Parameter("hG", 0.5, "m", "chassis mass centre height"),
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
    Parameter("r", 0.315, "m", "wheel radius"),
    Parameter("g", 9.81, "m/s^2", "gravitational acceleration (-z)"),
)


@model(parameters=PARAMETERS, argument=ARGUMENT)
def full_car_a_arm(symbolic=(), **values) -> System:
    """Build the mirrored A-arm full car with linear tyres.

    Parameters
    ----------
    symbolic : iterable of str or "all", default ()
        Parameters that become SymPy symbols.
    **values
        See :data:`PARAMETERS`.

    Returns
    -------
    System
        Inputs ``Y_lf`` ... [N], ``u_lf`` ... [m], ``m_lr``, ``m_rr`` [N m], ``Xa`` [N],
        ``δ`` [°]; outputs as the module docstring lists them.
    """
    p = ParameterSet(PARAMETERS, symbolic, values, "full_car_a_arm")
    s = System("full_car_a_arm", p.parameters())
    u, a, b, hG, kt, g = p["u"], p["a"], p["b"], p["hG"], p["kt"], p["g"]
    geometry = AArmGeometry.specification(p["r"])
    chassis = s.add(Body("chassis", mass=p["m"], inertia=(p["Ix"], p["Iy"], p["Iz"]),
                         location=(0, 0, hG), velocity=(u, 0, 0)))
    s.add(weight(chassis, g))
    corners = (("LF", a, p["tf"], "f", True), ("LR", -b, p["tr"], "r", False))
    for c, x, track, axle, front in corners:
        five_link_corner(s, c, geometry, a=x, track=track, unsprung_mass=p[f"mu{axle}"], u=u,
                         ks=p[f"k{axle}"], cs=p[f"c{axle}"], front=front)
        s.add(weight(s[f"{c} wheel"], g))
    for c, x, track, axle, _ in corners:
        point_tyre(s, f"{c} wheel", (x, track / 2, 0), vertical=f"{c} tire, Z", kt=kt,
                   lateral=f"{c} tire, Y", cornering=p[f"c{axle}y"], u=u,
                   longitudinal=f"{c} wheel, X")
    r = geometry.r
    tenth = sp.Rational(1, 10)
    for name, axle, x, track, k in (("F anti-roll", "F", a - 2 * tenth, p["tf"], p["krf"]),
                                    ("R anti-roll", "R", -b + 2 * tenth, p["tr"], p["krr"])):
        y = track / 2 - 2 * tenth
        s.add(Spring(name, (f"L{axle} anti-roll arm", f"R{axle} anti-roll arm"),
                     ((x, y, r - tenth), (x, -y, r - tenth)), stiffness=k, twist=True))
    for c, x, track in (("lf", a, p["tf"]), ("lr", -b, p["tr"])):
        y = track / 2
        wheel = f"{c.upper()} wheel"
        s.add(Actuator(f"Y_{c}", (wheel, "ground"), ((x, y, 0), (x, y - tenth, 0))))
        s.add(Actuator(f"u_{c}", (wheel, "ground"), ((x, y, tenth), (x, y, 0)), gain=kt,
                       units="m"))
        s.add(Sensor(f"Z_{c}", (wheel, "ground"), ((x, y, tenth), (x, y, 0)), gain=kt,
                     actuator=f"u_{c}", actuator_gain=-kt, units="N"))
        s.add(Sensor(f"α_{c}", (wheel, "ground"), ((x, y, 0), (x, y - tenth, 0)), order=2,
                     frame="body", gain=1 / u, units="rad",
                     **({"actuator": "δ", "actuator_gain": -_DTR} if c == "lf" else {})))
    y = p["tr"] / 2
    s.add(Actuator("m_lr", ("LR wheel", "chassis"), ((-b, y, r), (-b, y - tenth, r)), twist=True,
                   units="N*m"))
    mirror(s)
    _chassis_signals(s, a, b, p["tf"], hG, u)
    return s


def _chassis_signals(s: System, a, b, tf, hG, u) -> None:
    """The sensors and actuators the file adds after mirroring."""
    deg = 180 / sp.pi
    tenth = sp.Rational(1, 10)
    G, low = (0, 0, sp.Rational(1, 4)), (0, 0, 0)
    both = ("chassis", "ground")
    s.add(Sensor("r", both, (G, low), twist=True, order=2, gain=deg, units="°/s"))
    s.add(Sensor("z_G", both, (G, low), gain=1000, units="mm"))
    s.add(Sensor("ϕ", both, (G, (-tenth, 0, G[2])), twist=True, gain=deg, units="°"))
    s.add(Sensor("θ", both, (G, (0, -tenth, G[2])), twist=True, gain=deg, units="°"))
    s.add(Sensor("β", both, (G, (0, -tenth, G[2])), order=2, frame="body", gain=deg / u,
                 units="°"))
    s.add(Sensor("α_u", both, ((0, 0, hG), (0, 0, -tenth)), twist=True, order=2,
                 gain=-deg * (a + b) / u, actuator="δ", actuator_gain=1, units="°"))
    s.add(Sensor("zddot_P", both, ((a / 2, tf / 4, hG), (a / 2, tf / 4, hG - tenth)), order=3,
                 gain=1 / sp.Float(9.81), units="g"))
    s.add(Sensor("x_G", both, ((0, 0, hG), (-tenth, 0, hG)), units="m"))
    s.add(Sensor("u_G", both, ((0, 0, hG), (-tenth, 0, hG)), order=2, gain=sp.Float(3.6),
                 units="km/hr"))
    s.add(Actuator("Xa", both, ((0, 0, hG), (tenth, 0, hG))))
    s.add(Sensor("y", both, (low, (0, -tenth, 0)), units="m"))
    s.add(Sensor("ψ", both, (low, (0, 0, -tenth)), twist=True, gain=deg, units="°"))
    s.add(Actuator("δ", both, (low, (0, 0, -tenth)), gain=0, units="°"))
