"""EoM_samples' swing-axle full car: the roll centres from the linkage by hand, the roll
stiffness by hand, and the left-right symmetry.

Roll axis.  With the four contact points pinned to the ground (laterally and
vertically; the test adds those pins), each swing axle can only turn about its
contact point, so its pivot on the chassis, (a, 0, hf), may only move normal to the
line from the left contact patch and normal to the line from the right one: not at
all.  The same holds at the rear, (-b, 0, hr): the chassis keeps one freedom, the
rotation about the line through the two pivots, the roll axis through the front
and rear roll centres.  Its rotation centre (:func:`symeom.analysis.screw.rotation_centre`
of the chassis' motion in that freedom) is the point of that line nearest the mass
centre, and its direction the line's.

Roll stiffness (no weights: no preloads).  In that roll ``phi`` (hf = hr: about x)
the axles stay put; each spring's chassis end moves vertically by ``y_s phi``
(``y_s = t/2 - 0.15``; its damper likewise); each anti-roll arm, whose drop link
holds its tip at the axle, turns by ``y_b phi / 0.2`` about y (``y_b = t/2 - r/2``,
the arm 0.2 m long; its hinge is at the roll centre height, so the roll does not
move it sideways), in opposite senses left and right, so the bar twists by
``2 y_b phi / 0.2``::

    K_phi = 2 kf y_sf^2 + 2 kr y_sr^2 + krf (2 y_bf / 0.2)^2 + krr (2 y_br / 0.2)^2
    C_phi = 2 cf y_sf^2 + 2 cr y_sr^2

against the chassis' inertia about the axis, ``Ix + m (hG - h)^2``: the roots of
``I s^2 + C_phi s + K_phi``.

Symmetry: equal lateral forces on both sides (``Y_lf = Y_rf``) load the car
antisymmetrically and move neither bounce nor pitch; opposite ones (pushing both
tyres outwards) load it symmetrically and move neither roll, yaw nor the lateral
position, at every frequency (transfer functions from the matrices).
"""

from __future__ import annotations

import numpy as np
import pytest
from eom_checks import assert_same_roots, assert_symbolic_equals_numeric, roots_of
from sample_checks import transfer

import symeom
from symeom import RigidPoint
from symeom.analysis.body_modes import body_maps
from symeom.analysis.screw import rotation_centre
from symeom.models.eom_samples import roll_centre as sample

D0 = {p.name: p.default for p in sample.PARAMETERS}


def pinned(**values):
    """The sample with its contact points held laterally and vertically, no weights."""
    s = sample.roll_centre(g=0.0, **values)
    v = {**D0, **values}
    for c, x, y in (("LF", v["a"], v["tf"] / 2), ("LR", -v["b"], v["tr"] / 2),
                    ("RF", v["a"], -v["tf"] / 2), ("RR", -v["b"], -v["tr"] / 2)):
        s.add(RigidPoint(f"{c} pin", (f"{c} wheel", "ground"), (x, y, 0), forces=2, moments=0,
                         axis=(1, 0, 0)))
    return s


@pytest.mark.parametrize("hf, hr", [(0.3, 0.4), (0.05, 0.25)])
def test_the_chassis_rolls_about_the_line_of_the_swing_axle_pivots(hf, hr):
    eqs = symeom.derive(pinned(hf=hf, hr=hr))
    assert len(eqs.coordinates) == 1
    names, locations, T = body_maps(eqs)
    k = names.index("chassis")
    axis = rotation_centre(locations[k], T[k, :3, 0], T[k, 3:, 0])
    front, rear = np.array([D0["a"], 0, hf]), np.array([-D0["b"], 0, hr])
    e = (front - rear) / np.linalg.norm(front - rear)
    G = np.array([0, 0, D0["hG"]])
    nearest = rear + ((G - rear) @ e) * e
    np.testing.assert_allclose(axis.point, nearest, atol=1e-12)
    assert abs(axis.direction @ e) == pytest.approx(1.0, abs=1e-12)
    assert axis.pitch_m_rad == pytest.approx(0.0, abs=1e-12)


def test_roll_stiffness_and_inertia_by_hand():
    values = {"krf": 1500.0, "kr": 20000.0, "tr": 1.5, "r": 0.315}
    v = {**D0, **values}
    eqs = symeom.derive(pinned(**values))
    K_phi = C_phi = 0.0
    for t, k, c, karb in ((v["tf"], v["kf"], v["cf"], v["krf"]),
                          (v["tr"], v["kr"], v["cr"], v["krr"])):
        ys, yb = t / 2 - 0.15, t / 2 - v["r"] / 2
        K_phi += 2 * k * ys**2 + karb * (2 * yb / 0.2) ** 2
        C_phi += 2 * c * ys**2
    inertia = v["Ix"] + v["m"] * (v["hG"] - v["hf"]) ** 2
    assert_same_roots(roots_of(eqs), np.roots([inertia, C_phi, K_phi]), rtol=1e-12)


@pytest.fixture(scope="module")
def numeric():
    return symeom.derive(sample.roll_centre())


def test_lateral_and_vertical_motions_decouple(numeric):
    eqs = numeric
    i = {n: k for k, n in enumerate(eqs.inputs)}
    o = {n: k for k, n in enumerate(eqs.outputs)}
    for s in (0.3j, 2.0 + 5.0j, 40.0j):
        G = transfer(eqs, s)
        same = G[:, i["Y_lf"]] + G[:, i["Y_rf"]]
        outwards = G[:, i["Y_lf"]] - G[:, i["Y_rf"]]
        scale = np.abs(G).max()
        for name in ("z_G", "θ"):
            assert abs(same[o[name]]) <= 1e-9 * scale, name
        for name in ("ϕ", "r", "β", "y", "ψ"):
            assert abs(outwards[o[name]]) <= 1e-9 * scale, name
        assert abs(same[o["ϕ"]]) > 1e-6 * scale and abs(outwards[o["z_G"]]) > 1e-6 * scale


def test_yaw_moments_are_the_forces_times_their_arms(numeric):
    D = np.array(numeric.D.evalf(), dtype=float)
    o = {n: k for k, n in enumerate(numeric.outputs)}
    for k, name in enumerate(numeric.inputs):
        arm = D0["a"] if name.endswith("f") else -D0["b"]
        want = np.zeros(len(numeric.inputs))
        want[k] = arm
        np.testing.assert_allclose(D[o["N" + name[1:]]], want, atol=1e-15)


@pytest.mark.slow
def test_symbolic_equals_numeric(numeric):
    names = ("u", "m", "kf", "cf", "krf", "kt", "cfy", "Ix", "g")
    sym = symeom.derive(sample.roll_centre(symbolic=names))
    assert_symbolic_equals_numeric(sym, numeric)
