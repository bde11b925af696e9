"""Yaw plane model with steer compliance and roll steer (EoM_samples
``input_ex_yaw_plane_flex_roll_steer``).

The two yaw-plane variants in series: the 'chassis' (``ms``, ``Izs``, no roll
inertia) has its mass centre ``1/ms`` above a roll axis on the ground, held by the
'roll stiffness' ``1/k_phi`` (so ``k_phi`` is the roll gradient [rad per m/s^2],
as in :mod:`.yaw_plane_roll_steer`); the massless 'front axle' is hinged to it at
the trail point about an axis tilted by ``ef`` from x ('front steer hinge') and
kept upright by the ground ('front axle upright'), so it steers by ``-tan(ef)
phi`` when the chassis rolls by ``phi``; the 'front wheel' (``muf``, no inertia)
turns on the axle about the vertical 'front flex hinge' ``lf`` ahead of the axle
against the lateral 'front flex' spring ``kf`` (compliance steer, as in
:mod:`.yaw_plane_flex_steer`); the rear likewise (``er``, ``lr``, ``kr``; the rear
axle steers by ``tan(er) phi``).  The tyres are lateral dampers ``C / u`` at the
pneumatic trails.

Input 'δ_f' [deg] (gain ``cf pi / 180``); outputs as in the file: 'r' [deg/s],
'β', 'α_u', 'γ_f', 'γ_r' (the compliance steer of each wheel on its axle),
'α_f', 'α_r', 'ϕ' [deg], 'ru' [g] (the file has no 'a_y' sensor here).

Differences from the input file: the rigid points that keep the axles upright
are named 'front axle upright' and 'rear axle upright' (the file names them
'front axle' and 'rear axle', like the bodies; symeom's item names are unique).
``u = 0`` is refused as in the file.  ``ARGUMENT = "u"``.
"""

from __future__ import annotations

from symeom import ModelError, Parameter, ParameterSet, System, model

from . import _yaw_plane_steer as common

ARGUMENT = "u"

PARAMETERS = (
    Parameter("u", 10.0, "m/s", "forward speed"),
    Parameter("a", 1.189, "m", "mass centre to front axle"),
    Parameter("b", 2.885 - 1.189, "m", "mass centre to rear axle"),
    Parameter("cf", 80000.0, "N/rad", "front cornering stiffness (axle)"),
    Parameter("cr", 80000.0, "N/rad", "rear cornering stiffness (axle)"),
    Parameter("ptf", 0.0, "m", "front pneumatic trail"),
    Parameter("ptr", 0.0, "m", "rear pneumatic trail"),
    Parameter("ms", 16975 / 9.81, "kg", "chassis mass"),
    Parameter("muf", 0.0, "kg", "front wheel mass"),
    Parameter("mur", 0.0, "kg", "rear wheel mass"),
    Parameter("Izs", 3508.0, "kg m^2", "chassis yaw inertia"),
    Parameter("lf", 0.02, "m", "front compliance hinge ahead of the axle"),
    Parameter("lr", 0.02, "m", "rear compliance hinge ahead of the axle"),
    Parameter("kf", 1e8, "N/m", "front steer compliance spring"),
    Parameter("kr", 1e8, "N/m", "rear steer compliance spring"),
    Parameter("ef", 0.0, "rad", "front roll-steer axis inclination"),
    Parameter("er", 0.0, "rad", "rear roll-steer axis inclination"),
    Parameter("k_phi", 0.005, "rad s^2/m", "roll gradient (roll compliance, the roll moment "
              "per lateral acceleration being 1 kg m)"),
)


@model(parameters=PARAMETERS, argument=ARGUMENT)
def yaw_plane_flex_roll_steer(symbolic=(), **values) -> System:
    """Build the yaw plane model with steer compliance and roll steer.

    Parameters
    ----------
    symbolic : iterable of str or "all", default ()
        Parameters that become SymPy symbols.
    **values
        See :data:`PARAMETERS`.

    Returns
    -------
    System
        Chassis lateral, roll and yaw, two wheel steer coordinates; input ``δ_f``
        [deg]; outputs ``r`` [deg/s], ``β``, ``α_u``, ``γ_f``, ``γ_r``, ``α_f``,
        ``α_r``, ``ϕ`` [deg], ``ru`` [g].

    Raises
    ------
    ModelError
        If ``u`` is zero.
    """
    p = ParameterSet(PARAMETERS, symbolic, values, "yaw_plane_flex_roll_steer")
    u = p["u"]
    if u == 0:
        raise ModelError(None, "yaw_plane_flex_roll_steer: the speed u must be non-zero "
                               "(the tyres are C / u)")
    s = System("yaw_plane_flex_roll_steer", p.parameters())
    a, b = p["a"], p["b"]
    common.chassis(s, p["ms"], p["Izs"], 1 / p["ms"], u)
    common.massless_body(s, "front wheel", a, u, p["muf"])
    common.massless_body(s, "front axle", a, u)
    common.massless_body(s, "rear wheel", -b, u, p["mur"])
    common.massless_body(s, "rear axle", -b, u)
    common.roll_steer_axle(s, p, "front steer hinge", "front axle", "front axle upright", True)
    common.roll_steer_axle(s, p, "rear steer hinge", "rear axle", "rear axle upright", False)
    common.roll_stiffness(s, p["k_phi"])
    common.compliant_wheel(s, p, "front wheel", "front axle", "front flex hinge", "front flex",
                           True)
    common.compliant_wheel(s, p, "rear wheel", "rear axle", "rear flex hinge", "rear flex",
                           False)
    common.tyres_and_steer(s, p, "front wheel", "rear wheel")
    common.plane_constraints(s, roll=True)
    common.sensors(s, p, (("front wheel", "front axle"), ("rear wheel", "rear axle")),
                   lateral_acceleration=False, roll=True)
    return s
