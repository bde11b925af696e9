"""Yaw plane model with roll steer (EoM_samples ``input_ex_yaw_plane_roll_steer``).

The single-track model of :mod:`symeom.models.yaw_plane` (thesis eq. 2.40) that
may also roll: the 'chassis' (``m``, yaw inertia ``Iz``, no roll inertia) has
its mass centre at the height ``1/m`` above a roll axis on the ground, held by the
'roll stiffness' ``1/k_phi`` about x; 'bounce', 'pitch' and 'speed' hold the
rest.  The roll moment of the lateral acceleration ``a_y`` is then ``m (1/m) a_y =
a_y``, so ``k_phi`` is the roll gradient [rad per m/s^2].  Each tyre is on a
massless wheel body hinged to the chassis at the trail point about an axis
tilted by ``ef`` (front, upwards to the front) or ``er`` (rear) from x, and kept
upright by the ground ('front wheel upright', 'rear wheel upright': no roll of
the wheel): when the chassis rolls by ``phi`` the front wheel steers by
``-tan(ef) phi`` and the rear by ``tan(er) phi``, which adds
``(tan ef + tan er) k_phi`` to the understeer gradient (see the tests).  At the
defaults ``ef = er = 0`` there is no roll steer.

Input 'δ_f' [deg] (gain ``cf pi / 180``); outputs as in the file (ground relative
to chassis, so a positive steer input gives a positive yaw rate): 'r' [deg/s],
'β', 'α_u' (δ - (a + b) r / u), 'γ_f', 'γ_r' (the wheels' steer relative to the
chassis: the roll steer), 'α_f', 'α_r', 'ϕ' [deg], 'a_y', 'ru' [g].

Differences from the input file: the rigid points that keep the wheels upright
are named 'front wheel upright' and 'rear wheel upright' (the file names them
'front wheel' and 'rear wheel', like the bodies; symeom's item names are
unique).  'a_y' reads at the mass centre, ``1/m`` above the file's point on the
roll axis: with no roll inertia the chassis' roll rate follows the steer input at
once (a first-order roll coordinate the input acts on), so the acceleration of a
point off the mass centre would need the input's rate; EoM takes the
acceleration of such a coordinate as zero (its pseudo-inverse of the mass matrix),
which is the reading at the mass centre.  ``u = 0`` is refused as in the file.  ``ARGUMENT = "u"``.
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
    Parameter("m", 16975 / 9.81, "kg", "mass"),
    Parameter("Iz", 3508.0, "kg m^2", "yaw inertia"),
    Parameter("ef", 0.0, "rad", "front roll-steer axis inclination"),
    Parameter("er", 0.0, "rad", "rear roll-steer axis inclination"),
    Parameter("k_phi", 0.005, "rad s^2/m", "roll gradient (roll compliance, the roll moment "
              "per lateral acceleration being 1 kg m)"),
    Parameter("ptf", 0.0, "m", "front pneumatic trail"),
    Parameter("ptr", 0.0, "m", "rear pneumatic trail"),
)


@model(parameters=PARAMETERS, argument=ARGUMENT)
def yaw_plane_roll_steer(symbolic=(), **values) -> System:
    """Build the yaw plane model with roll steer.

    Parameters
    ----------
    symbolic : iterable of str or "all", default ()
        Parameters that become SymPy symbols.
    **values
        See :data:`PARAMETERS`.

    Returns
    -------
    System
        Chassis lateral, roll and yaw; input ``δ_f`` [deg]; outputs ``r`` [deg/s],
        ``β``, ``α_u``, ``γ_f``, ``γ_r``, ``α_f``, ``α_r``, ``ϕ`` [deg], ``a_y``,
        ``ru`` [g].

    Raises
    ------
    ModelError
        If ``u`` is zero.
    """
    p = ParameterSet(PARAMETERS, symbolic, values, "yaw_plane_roll_steer")
    u = p["u"]
    if u == 0:
        raise ModelError(None, "yaw_plane_roll_steer: the speed u must be non-zero "
                               "(the tyres are C / u)")
    s = System("yaw_plane_roll_steer", p.parameters())
    common.chassis(s, p["m"], p["Iz"], 1 / p["m"], u)
    common.massless_body(s, "front wheel", p["a"], u)
    common.massless_body(s, "rear wheel", -p["b"], u)
    common.roll_steer_axle(s, p, "front hinge", "front wheel", "front wheel upright", True)
    common.roll_steer_axle(s, p, "rear hinge", "rear wheel", "rear wheel upright", False)
    common.roll_stiffness(s, p["k_phi"])
    common.tyres_and_steer(s, p, "front wheel", "rear wheel")
    common.plane_constraints(s, roll=True)
    common.sensors(s, p, (("front wheel", "chassis"), ("rear wheel", "chassis")), roll=True,
                   height=1 / p["m"])
    return s
