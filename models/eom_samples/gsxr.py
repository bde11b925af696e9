"""Sports motorcycle with rider, suspension and slipping tyres (EoM_samples ``input_ex_GSXR``).

The masses, inertias, hard points and suspension rates are, as far as could be
checked here (the paper itself was not at hand), those of Sharp, Evangelou and
Limebeer's Suzuki GSX-R1000 (R. S. Sharp, S. Evangelou, D. J. N. Limebeer,
"Advances in the modelling of motorcycle dynamics", Multibody System Dynamics
12 (2004) 251-283); the model is a simplified version of theirs: a rigid frame
(no twist freedom at the steering head), the rider's upper body welded to the
frame (no rider lean or yaw), no steering damper, no aerodynamics, and tyres
with slip damping only (no relaxation length, camber thrust, aligning moment or
crown radius).  z up,
x forward, the rear contact at the origin.

Eight bodies move forward at ``u``: the 'Frame' (with engine and the rider's
lower body), the rider's 'Upper body' (joined by the 'Seat', a weld), the
'Upper fork' (the 'Steering head' hinge about ``(sin E, 0, -cos E)``, down the
steer axis, caster ``E``), the 'Lower fork' (the 'Fork slider' along the fork
tubes ``p4 - p6``, sprung by the 'Right front spring' and 'Left front spring',
``kf / 2`` and ``cf / 2`` each, 0.1 m either side), the 'Swing arm' ('Swing
arm pivot' hinge about y), the massless 'Bell crank' (its 'Bell crank pivot' on
the frame, the 'Pull rod (dogbone)' link to the swing arm, the 'Rear spring'
``kr``, ``cr`` to the frame), the two wheels ('Front axle', 'Rear axle'
hinges), which spin at ``u / r`` about y.  Two massless 'contact patch' bodies
stay at rest, as in the file (a massless body at rest follows its constraints).

Each tyre: a vertical spring at the contact point ('Front tire, vertical'
``ktf``, 'Rear tire, vertical' ``ktr``, rolling about y), a longitudinal slip
damper ``C_kappa / u`` between the wheel and the ground (a force of ``C_kappa``
times the slip ratio) and a lateral slip damper ``C_alpha / u`` between the
wheel and the ground at the contact point (``C_alpha`` times the slip angle).
The patch is tied to its wheel in every direction ('... contact patch
constraint', forces normal to y and all moments, and '... tire, sidewall' along
y, both rigid in the file) and nothing else acts on it: it carries no force.
symeom warns that the sidewall holds a point of the spinning wheel without a
rolling axis; with no force through it, that adds nothing.  Inputs: the 'Front brake' torque
between the front wheel and the lower fork [N m] and the 'Front bump', a road
displacement under the front tyre (gain ``ktf``) [m]; outputs the frame's 'Yaw
rate' [rad/s], 'Roll angle' and 'Pitch angle' [rad] and 'Bump' [m].

Differences from the input file, and why:

* **The lateral slip dampers ('Front tire, lateral', 'Rear tire, lateral') join
  the wheels to the ground**, as the file's longitudinal ones do; the file
  joins the contact patches, which are at rest.  A damper to ground acts on
  the body-frame velocity of its body, ``v_y - u psi`` for a body moving at
  ``u`` (the slip angle times ``u``); on a body at rest it sees ``v_y`` alone:
  a tyre that resists the global lateral velocity instead of the slip and gives
  no force when the machine yaws (built so, the machine is unstable at 20 m/s
  with roots 4.3 +/- 1.8i 1/s).  The patches cannot move at ``u`` instead: they
  are welded to spinning wheels, and a welded body moving at ``u`` without
  spinning is a nominal motion the weld does not allow (symeom refuses it).
* The numbers of the file are parameters (:data:`PARAMETERS`, the file's
  names; inertia vectors split as ``I_m_xx`` ...; the tyre coefficients 20000
  and 60000 are ``C_alpha`` and ``C_kappa``); the hard points ``p2`` ...
  ``p22`` are geometry, :data:`POINTS`.
* Axes in the x-z plane (the steer axis from ``E``, the fork tubes
  ``p4 - p6``) are exact rational unit vectors (from the rational tangent of
  the half angle, within 1e-16 of the file's), so that the exact algebra needs
  no square roots for them; a symbolic ``E`` keeps ``sin E``, ``cos E``.
* Units of the signals (the file keeps EoM's defaults).

``ARGUMENT = "u"``: the forward speed [m/s]; ``u = 0`` is refused (the slip
dampers are ``C / u``).  The file's own run uses ``u = 20``.

Coordinates.  symeom's default coordinates take the upper fork's lateral
displacement for the steer; its mass centre lies 0.3 mm from the steer axis, so
that coordinate is badly scaled (mass-matrix entries of order 1e7), and with
very stiff tyres (``C_alpha`` a thousand times the default) double-precision
roots lose their small members.  :func:`steer_coordinates` gives the steer angle
instead (the fork's rotation relative to the frame about the steer axis):
``symeom.derive(system, coordinates=steer_coordinates(system))``.
"""

from __future__ import annotations

import math

import sympy as sp

from symeom import (
    Actuator,
    Body,
    FlexPoint,
    Link,
    ModelError,
    Parameter,
    ParameterSet,
    RigidPoint,
    Sensor,
    Spring,
    System,
    model,
    weight,
)
from symeom.parameters import exact_float

ARGUMENT = "u"


def _point(*xyz: str) -> tuple[sp.Rational, ...]:
    return tuple(sp.Rational(c) for c in xyz)


#: The file's hard points [m] (x forward, z up; all in the plane of symmetry y = 0).
POINTS = {
    "p2": _point("1.173", "0", "0.749"),     # steering head
    "p3": _point("1.164", "0", "0.77"),      # upper fork mass centre
    "p4": _point("1.342", "0", "0.426"),     # fork slider
    "p5": _point("1.365", "0", "0.324"),     # lower fork mass centre
    "p6": _point("1.410", "0", "0.282"),     # front wheel centre
    "p7": _point("0.0", "0", "0.297"),       # rear wheel centre
    "p8": _point("0.6779", "0", "0.4724"),   # frame mass centre
    "p9": _point("0.364", "0", "0.8438"),    # seat
    "p10": _point("0.415", "0", "1.14"),     # rider upper body mass centre
    "p11": _point("0.549", "0", "0.3608"),   # swing arm pivot
    "p13": _point("0.487", "0", "0.4888"),   # rear spring, frame end
    "p14": _point("0.196", "0", "0.3113"),   # swing arm mass centre
    "p19": _point("0.539", "0", "0.1878"),   # bell crank pivot
    "p20": _point("0.4946", "0", "0.1522"),  # bell crank, pull rod end
    "p21": _point("0.4443", "0", "0.1782"),  # bell crank, spring end
    "p22": _point("0.3722", "0", "0.2748"),  # swing arm, pull rod end
}

PARAMETERS = (
    Parameter("u", 20.0, "m/s", "forward speed (non-zero)"),
    Parameter("g", 9.81, "m/s^2", "gravitational acceleration"),
    Parameter("E", 0.4189, "rad", "caster angle of the steer axis"),
    Parameter("m_m", 165.13, "kg", "frame (with engine and the rider's lower body) mass"),
    Parameter("I_m_xx", 11.085, "kg m^2", "frame inertia Ixx"),
    Parameter("I_m_yy", 22.013, "kg m^2", "frame inertia Iyy"),
    Parameter("I_m_zz", 14.982, "kg m^2", "frame inertia Izz"),
    Parameter("P_m_zx", 3.691, "kg m^2", "frame product of inertia Izx (positive integral)"),
    Parameter("m_ub", 33.68, "kg", "rider upper body mass"),
    Parameter("I_ub_xx", 1.428, "kg m^2", "rider upper body inertia Ixx"),
    Parameter("I_ub_yy", 1.347, "kg m^2", "rider upper body inertia Iyy"),
    Parameter("I_ub_zz", 0.916, "kg m^2", "rider upper body inertia Izz"),
    Parameter("P_ub_zx", -0.443, "kg m^2", "rider upper body product of inertia Izx"),
    Parameter("m_ff_u", 9.99, "kg", "upper fork mass"),
    Parameter("I_ff_u_xx", 1.341, "kg m^2", "upper fork inertia Ixx"),
    Parameter("I_ff_u_yy", 1.548, "kg m^2", "upper fork inertia Iyy"),
    Parameter("I_ff_u_zz", 0.4125, "kg m^2", "upper fork inertia Izz"),
    Parameter("m_ff_l", 7.25, "kg", "lower fork (unsprung, without the wheel) mass"),
    Parameter("m_sa", 8.0, "kg", "swing arm mass"),
    Parameter("I_sa_xx", 0.02, "kg m^2", "swing arm inertia Ixx"),
    Parameter("I_sa_yy", 0.259, "kg m^2", "swing arm inertia Iyy"),
    Parameter("I_sa_zz", 0.259, "kg m^2", "swing arm inertia Izz"),
    Parameter("m_fw", 11.9, "kg", "front wheel mass"),
    Parameter("I_fw_xx", 0.27, "kg m^2", "front wheel diametral inertia (x and z)"),
    Parameter("I_fw_yy", 0.484, "kg m^2", "front wheel polar inertia"),
    Parameter("m_rw", 14.7, "kg", "rear wheel mass"),
    Parameter("I_rw_xx", 0.383, "kg m^2", "rear wheel diametral inertia (x and z)"),
    Parameter("I_rw_yy", 0.638, "kg m^2", "rear wheel polar inertia"),
    Parameter("kf", 25000.0, "N/m", "front suspension rate (both fork legs)"),
    Parameter("cf", 2134.0, "N s/m", "front suspension damping (both fork legs)"),
    Parameter("kr", 58570.0, "N/m", "rear spring rate (at the spring)"),
    Parameter("cr", 11650.0, "N s/m", "rear damping (at the spring)"),
    Parameter("ktf", 130000.0, "N/m", "front tyre vertical rate"),
    Parameter("ktr", 141000.0, "N/m", "rear tyre vertical rate"),
    Parameter("C_alpha", 20000.0, "N/rad", "tyre cornering stiffness (each tyre)"),
    Parameter("C_kappa", 60000.0, "N", "tyre longitudinal slip stiffness (each tyre)"),
)


def _unit_xz(x, z) -> tuple:
    """The unit vector along the numbers ``(x, 0, z)``, exact and rational (from the
    rational tangent of the half angle; within 1e-16 of the float direction)."""
    angle = math.atan2(float(x), float(z))  # from +z towards +x
    t = exact_float(math.tan(angle / 2))
    return ((2 * t) / (1 + t**2), 0, (1 - t**2) / (1 + t**2))


def steer_coordinates(system: System) -> list:
    """symeom's default coordinates of :func:`gsxr` with the steer angle for ``Upper_fork_y``.

    The steer is the upper fork's rotation minus the frame's about the steering head
    axis (positive about ``(sin E, 0, -cos E)``, down the axis) [rad].

    Parameters
    ----------
    system : System
        A :func:`gsxr` system.

    Returns
    -------
    list
        Coordinate specifications for :func:`symeom.derive` (``coordinates=``).
    """
    a = system["Steering head"].axis
    steer = {"Upper_fork_roll": a[0], "Upper_fork_yaw": a[2], "Frame_roll": -a[0],
             "Frame_yaw": -a[2]}
    return ["Frame_x", "Frame_y", "Frame_z", "Frame_roll", "Frame_pitch", "Frame_yaw",
            ("steer", steer), "Lower_fork_x", "Swing_arm_x", "Front_wheel_bike_pitch",
            "Rear_wheel_bike_pitch"]


@model(parameters=PARAMETERS, argument=ARGUMENT)
def gsxr(symbolic=(), **values) -> System:
    """Build the motorcycle of ``input_ex_GSXR``.

    Parameters
    ----------
    symbolic : iterable of str or "all", default ()
        Parameters that become SymPy symbols.
    **values
        See :data:`PARAMETERS`: ``u`` [m/s] (non-zero), ``g`` [m/s^2], caster ``E``
        [rad], masses [kg], inertias [kg m^2], rates [N/m], dampings [N s/m],
        tyre slip stiffnesses ``C_alpha`` [N/rad] and ``C_kappa`` [N].

    Returns
    -------
    System
        Inputs ``Front_brake`` [N m] and ``Front_bump`` [m]; outputs
        ``Yaw_rate`` [rad/s], ``Roll_angle``, ``Pitch_angle`` [rad] and ``Bump`` [m].

    Raises
    ------
    ModelError
        If ``u`` is zero.
    """
    p = ParameterSet(PARAMETERS, symbolic, values, "gsxr")
    u, g = p["u"], p["g"]
    if u == 0:
        raise ModelError("gsxr", "the speed u must be non-zero (the tyre slip dampers are "
                                 "C_alpha / u and C_kappa / u)")
    P = {k: sp.Matrix(v) for k, v in POINTS.items()}
    s = System("gsxr", p.parameters())
    v = (u, 0, 0)
    y_ax, x_ax, z_ax = (0, 1, 0), (1, 0, 0), (0, 0, 1)

    def body(name, at, mass=0, inertia=(0, 0, 0), products=(0, 0, 0), spin_radius=None,
             with_weight=True, moving=True):
        w = (0, 0, 0) if spin_radius is None else (0, u / spin_radius, 0)
        b = Body(name, mass=mass, inertia=inertia, products=products, location=at,
                 velocity=v if moving else (0, 0, 0), angular_velocity=w)
        s.add(b)
        if with_weight:
            s.add(weight(b, g))

    body("Frame", P["p8"], p["m_m"], (p["I_m_xx"], p["I_m_yy"], p["I_m_zz"]),
         (0, 0, p["P_m_zx"]))
    body("Upper body", P["p10"], p["m_ub"], (p["I_ub_xx"], p["I_ub_yy"], p["I_ub_zz"]),
         (0, 0, p["P_ub_zx"]))
    body("Upper fork", P["p3"], p["m_ff_u"], (p["I_ff_u_xx"], p["I_ff_u_yy"], p["I_ff_u_zz"]))
    body("Lower fork", P["p5"], p["m_ff_l"])
    body("Swing arm", P["p14"], p["m_sa"], (p["I_sa_xx"], p["I_sa_yy"], p["I_sa_zz"]))
    body("Bell crank", (P["p19"] + P["p20"] + P["p21"]) / 3)
    rf, rr = P["p6"][2], P["p7"][2]
    body("Front wheel, bike", P["p6"], p["m_fw"], (p["I_fw_xx"], p["I_fw_yy"], p["I_fw_xx"]),
         spin_radius=rf)
    body("Rear wheel, bike", P["p7"], p["m_rw"], (p["I_rw_xx"], p["I_rw_yy"], p["I_rw_xx"]),
         spin_radius=rr)

    s.add(Link("Pull rod (dogbone)", ("Swing arm", "Bell crank"), (P["p22"], P["p20"])))
    s.add(Spring("Rear spring", ("Frame", "Bell crank"), (P["p13"], P["p21"]),
                 stiffness=p["kr"], damping=p["cr"]))
    for name, pair, at in (("Rear axle", ("Swing arm", "Rear wheel, bike"), P["p7"]),
                           ("Swing arm pivot", ("Swing arm", "Frame"), P["p11"]),
                           ("Bell crank pivot", ("Bell crank", "Frame"), P["p19"])):
        s.add(RigidPoint(name, pair, at, forces=3, moments=2, axis=y_ax))
    s.add(RigidPoint("Seat", ("Upper body", "Frame"), P["p9"], forces=3, moments=3))
    E = p["E"]
    steer = (sp.sin(E), 0, -sp.cos(E)) if isinstance(E, sp.Symbol) else \
        _unit_xz(sp.sin(E), -sp.cos(E))
    s.add(RigidPoint("Steering head", ("Upper fork", "Frame"), P["p2"], forces=3, moments=2,
                     axis=steer))
    s.add(RigidPoint("Front axle", ("Lower fork", "Front wheel, bike"), P["p6"], forces=3,
                     moments=2, axis=y_ax))

    front, rear = sp.Matrix([P["p6"][0], 0, 0]), sp.Matrix([0, 0, 0])
    tyres = (("Front", front, "Front wheel, bike", p["ktf"]),
             ("Rear", rear, "Rear wheel, bike", p["ktr"]))
    for end, at, wheel, kt in tyres:
        patch = f"{end} contact patch"
        body(patch, at, with_weight=False, moving=False)
        s.add(FlexPoint(f"{end} tire, lateral", (wheel, "ground"), at, forces=1, moments=0,
                        axis=y_ax, damping=(p["C_alpha"] / u, 0)))
        s.add(RigidPoint(f"{patch} constraint", (patch, wheel), at, forces=2, moments=3,
                         axis=y_ax))
        s.add(RigidPoint(f"{end} tire, sidewall", (wheel, patch), at, forces=1, moments=0,
                         axis=y_ax))
        s.add(FlexPoint(f"{end} tire, longitudinal", (wheel, "ground"), at, forces=1,
                        moments=0, axis=x_ax, damping=(p["C_kappa"] / u, 0)))
        s.add(FlexPoint(f"{end} tire, vertical", (wheel, "ground"), at, forces=1, moments=0,
                        axis=z_ax, rolling_axis=y_ax, stiffness=(kt, 0)))

    tubes = P["p4"] - P["p6"]
    s.add(RigidPoint("Fork slider", ("Upper fork", "Lower fork"), P["p4"], forces=2, moments=3,
                     axis=_unit_xz(tubes[0], tubes[2])))
    for name, side in (("Right front spring", -1), ("Left front spring", 1)):
        off = sp.Matrix([0, side * sp.Rational(1, 10), 0])
        s.add(Spring(name, ("Upper fork", "Lower fork"),
                     (P["p6"] + sp.Rational(27, 10) * tubes + off,
                      P["p6"] + sp.Rational(1, 5) * tubes + off),
                     stiffness=p["kf"] / 2, damping=p["cf"] / 2))

    tenth = sp.Rational(1, 10)
    p8 = P["p8"]
    s.add(Sensor("Yaw rate", ("Frame", "ground"), (p8, p8 - sp.Matrix([0, 0, tenth])),
                 order=2, twist=True, units="rad/s"))
    s.add(Sensor("Roll angle", ("Frame", "ground"), (p8, p8 + sp.Matrix([tenth, 0, 0])),
                 twist=True, units="rad"))
    s.add(Sensor("Pitch angle", ("Frame", "ground"), (p8, p8 - sp.Matrix([0, tenth, 0])),
                 twist=True, units="rad"))
    s.add(Sensor("Bump", ("Frame", "ground"), (p8, p8 - sp.Matrix([0, 0, tenth]))))
    s.add(Actuator("Front brake", ("Front wheel, bike", "Lower fork"),
                   (P["p6"], P["p6"] + sp.Matrix([0, tenth, 0])), twist=True, units="N m"))
    s.add(Actuator("Front bump", ("Front wheel, bike", "ground"),
                   (front, front - sp.Matrix([0, 0, tenth])), gain=p["ktf"], units="m"))
    return s
