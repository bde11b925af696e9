"""The A-arm builders on one corner of a held chassis, against the corner kinematics.

``a_arm_checks`` solves the corner's instantaneous motion from the hard points
(NumPy); a corner on a chassis fixed to the ground then has the one travel
coordinate (and the wheel's spin), and without gravity its stiffness at the wheel
centre is the tyre in parallel with the spring through the motion ratio:
``K / (dz/dq)^2 = kt + ks MR^2`` (the anti-roll arm's other end is free).  The
rack and pinion: the rack moves ``pinion_radius`` per radian of the pinion.
"""

from __future__ import annotations

import pytest
from a_arm_checks import a_arm_motion, five_link_motion, point_velocity, spring_rate_ratio
from sample_checks import matrices

import symeom
from symeom import Body, RigidPoint, Sensor, System
from symeom.models.builders import (
    AArmGeometry,
    a_arm_corner,
    five_link_corner,
    point_tyre,
    rack_and_pinion,
)

A, TRACK, R, KS, KT = 1.2, 1.5, 0.3, 40000.0, 200000.0


def held_chassis(name: str) -> System:
    s = System("corner")
    s.add(Body(name, mass=1000, inertia=(500, 1500, 1500), location=(0, 0, 0.5)))
    s.add(RigidPoint("held", (name, "ground"), (0, 0, 0.5), forces=3, moments=3))
    return s


def test_geometry_placed_at_the_contact_point():
    g = AArmGeometry.specification(R)
    hp = g.placed(A, TRACK)
    assert hp["lbj"] == pytest.approx((A, TRACK / 2 - 0.1, R / 2))
    assert hp["itre"] == pytest.approx((A - 0.2, TRACK / 2 - 0.45, R - 0.033863))
    assert set(hp) == {"ubj", "lbj", "uaapf", "uaapr", "laapf", "laapr", "itre", "otre", "sle",
                       "sue"}


@pytest.mark.parametrize("kind", ["links", "arm"])
def test_corner_wheel_rate(kind):
    geometry = AArmGeometry.specification(R)
    hp = geometry.placed(A, TRACK)
    y0 = TRACK / 2
    if kind == "links":
        s = held_chassis("chassis")
        five_link_corner(s, "LF", geometry, a=A, track=TRACK, unsprung_mass=40, u=0, ks=KS,
                         cs=1000)
        wheel, tw = "LF wheel", five_link_motion(hp)
        dz, dl = point_velocity(tw, 0, (A, y0, R))[2], spring_rate_ratio(tw, 0, hp)
    else:
        s = held_chassis("Chassis")
        a_arm_corner(s, "LF", geometry, a=A, track=TRACK, upright_mass=40, wheel_inertia=1,
                     u=0, ks=KS, cs=1000)
        wheel, tw = "LF Wheel+hub", a_arm_motion(hp)
        dz, dl = point_velocity(tw, 1, (A, y0, R))[2], spring_rate_ratio(tw, 0, hp)
    point_tyre(s, wheel, (A, y0, 0), vertical="LF tyre", kt=KT, longitudinal="LF tyre, x")
    s.add(Sensor("z", (wheel, "ground"), ((A, y0, R), (A, y0, R - 0.1))))
    eqs = symeom.derive(s)
    n = matrices(eqs)
    q = [i for i, c in enumerate(eqs.coordinates) if not c.endswith("pitch")]
    assert len(q) == 1  # the travel (the rolling contact holds the spin)
    z_per_q = n["Cq"][0, q[0]]
    assert n["K"][q[0], q[0]] / z_per_q ** 2 == pytest.approx(KT + KS * (dl / dz) ** 2,
                                                              rel=1e-9)


def test_point_tyre_refuses_zero_speed_with_a_slip_damper():
    s = held_chassis("Chassis")
    with pytest.raises(symeom.ModelError, match="LF lateral"):
        point_tyre(s, "Chassis", (0, 0, 0), vertical="LF tyre", kt=KT, lateral="LF lateral",
                   cornering=1e5, u=0)


@pytest.mark.parametrize("radius", [0.01, 0.02])
def test_rack_moves_the_pinion_radius_per_radian(radius):
    s = held_chassis("Chassis")
    rack_and_pinion(s, (1.0, 0, 0.2), pinion_radius=radius)
    s.add(Sensor("rack", ("Chassis", "Rack"), ((1.0, 0, 0.2), (1.0, 0.1, 0.2))))
    z = 0.2 + 2 * radius
    s.add(Sensor("pinion", ("Chassis", "Pinion"), ((1.0, 0, z), (1.1, 0, z)), twist=True))
    eqs = symeom.derive(s)
    n = matrices(eqs)
    assert len(eqs.coordinates) == 1
    assert n["Cq"][0, 0] / n["Cq"][1, 0] == pytest.approx(radius, rel=1e-12)
