"""Yaw plane model with steer compliance (EoM_samples ``input_ex_yaw_plane_flex_steer``).

The single-track model of :mod:`symeom.models.yaw_plane` (thesis eq. 2.40) with
each tyre on a massless wheel body that can steer against a spring: the 'chassis'
(``ms``, ``Izs``) at the origin, held in the ground plane ('road') at the forward
speed ``u`` ('speed'); the 'front wheel' (``muf``, no inertia) at (a, 0, 0) turns
about the vertical 'front hinge' ``lf`` ahead of the axle and is held by the
lateral 'front flex' spring ``kf`` at the axle (the rear likewise, ``lr``,
``kr``).  The tyres are lateral dampers ``C / u`` ('front tire', 'rear tire') at
the pneumatic trails ``ptf``, ``ptr`` behind the axles.

A lateral tyre force ``F`` at the trail, ``l + pt`` behind the hinge, steers the
wheel out of the turn by ``-(l + pt) F / (k l^2)``: in a steady state the axle
acts as a tyre of the cornering stiffness ``C / (1 + C (l + pt) / (k l^2))``
(see the tests).  Each compliant wheel adds one first-order state (a massless
body between a spring and a damper), unless ``muf``/``mur`` give it mass.

Input 'δ_f': the front steer angle [deg] (gain ``cf pi / 180``; the file's rear
steer input is not added in the file either).  Outputs, as in the file (the
sensors read ground relative to chassis, so a positive steer input gives a
positive yaw rate): 'r' [deg/s], 'β' [deg], 'α_u' (understeer angle
δ - (a + b) r / u) [deg], 'a_y' [g], the flex angles 'γ_f', 'γ_r' [deg], the
slip angles 'α_f', 'α_r' [deg] and 'ru' (u r, the steady lateral acceleration)
[g].

Differences from the input file: none in the items.  ``u = 0`` is refused as in
the file (the tyres are ``C / u``).  ``ARGUMENT = "u"``.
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
    Parameter("lf", 0.02, "m", "front steer hinge ahead of the axle"),
    Parameter("lr", 0.02, "m", "rear steer hinge ahead of the axle"),
    Parameter("kf", 1e8, "N/m", "front steer compliance spring"),
    Parameter("kr", 1e8, "N/m", "rear steer compliance spring"),
)


@model(parameters=PARAMETERS, argument=ARGUMENT)
def yaw_plane_flex_steer(symbolic=(), **values) -> System:
    """Build the yaw plane model with steer compliance.

    Parameters
    ----------
    symbolic : iterable of str or "all", default ()
        Parameters that become SymPy symbols.
    **values
        See :data:`PARAMETERS`.

    Returns
    -------
    System
        Chassis lateral and yaw, two wheel steer coordinates; input ``δ_f`` [deg];
        outputs ``r`` [deg/s], ``β``, ``α_u``, ``γ_f``, ``γ_r``, ``α_f``, ``α_r``
        [deg], ``a_y``, ``ru`` [g].

    Raises
    ------
    ModelError
        If ``u`` is zero.
    """
    p = ParameterSet(PARAMETERS, symbolic, values, "yaw_plane_flex_steer")
    u = p["u"]
    if u == 0:
        raise ModelError(None, "yaw_plane_flex_steer: the speed u must be non-zero "
                               "(the tyres are C / u)")
    s = System("yaw_plane_flex_steer", p.parameters())
    common.chassis(s, p["ms"], p["Izs"], 0, u)
    common.massless_body(s, "front wheel", p["a"], u, p["muf"])
    common.massless_body(s, "rear wheel", -p["b"], u, p["mur"])
    common.compliant_wheel(s, p, "front wheel", "chassis", "front hinge", "front flex", True)
    common.compliant_wheel(s, p, "rear wheel", "chassis", "rear hinge", "rear flex", False)
    common.tyres_and_steer(s, p, "front wheel", "rear wheel")
    common.plane_constraints(s, roll=False)
    common.sensors(s, p, (("front wheel", "chassis"), ("rear wheel", "chassis")))
    return s
