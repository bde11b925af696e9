"""EoM_samples' laterally loaded planar A-arm quarter car, against the corner's kinematics
by hand.

In the y-z plane of the corner, with the chassis held but for its bounce ``z_c``, the
lower arm turns by ``theta`` about its inner pivot C, so the lower ball joint D moves
at ``theta' e x (D - C)`` (``e x (y, z) = (-z, y)``); the upper arm turns about A and
the knuckle (axle and wheel, welded) is the coupler: ``B' = D' + w e x (B - D)``
with ``B' = phi' e x (B - A)`` gives the knuckle's rate ``w`` per ``theta'``, and
every knuckle point ``P`` then moves at ``D' + w e x (P - D)`` (plus ``z_c'``).
That gives, per unit ``theta``, the wheel centre's motion (its mass ``mu``), the
contact point's vertical motion (tyre ``kt``, ``ct``) and lateral motion (the
sidewall ``0.8 kt`` to the massless patch, which slips against ``cf / u``), and
the spring's stretch (``ks``, ``cs``; its lower end is the middle of CD).  No
weight and no lateral load: no preload, no geometric stiffness.  The roots of
``M q'' + C q' + K q = 0`` in ``(z_c, theta, y_patch)``, the patch massless, are
the finite generalized eigenvalues.

The lateral load: with equal parallel arms (the defaults) the knuckle translates on
a circle of the arm length ``R``: the contact point is at ``y_E = y_0 - R (1 - cos
theta)``, so the dead load ``Y`` has the potential ``-Y y_E = (Y / R) z^2 / 2`` in the
suspension travel ``z = R theta``: the corner is stiffer by ``Y / R`` (softer for an
inward load).  The weights add nothing there (every height is linear in ``sin
theta``, the spring stays vertical to second order).  So at the defaults the
wheel rate is ``ks / 4 + Y / R`` (the spring halfway along the arm).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
from eom_checks import assert_same_roots, assert_symbolic_equals_numeric, roots_of

import symeom
from symeom.models.eom_samples import quarter_car_planar_a_arm as sample

D0 = {p.name: p.default for p in sample.PARAMETERS}


def perp(v):
    return np.array([-v[1], v[0]])


def descriptor_roots(M, C, K):
    """Finite roots of ``det(M s^2 + C s + K) = 0`` (M may be singular)."""
    n = M.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-K, -C]])
    B = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), M]])
    s = scipy.linalg.eig(A, B, right=False)
    return s[np.isfinite(s) & (np.abs(s) < 1e9)]


def hand_matrices(Y_over_R=0.0, **values):
    v = {**D0, **values}
    A_, B_ = np.array([v["wui"], v["hui"]]), np.array([v["wuo"], v["huo"]])
    C_, D_ = np.array([v["wli"], v["hli"]]), np.array([v["wlo"], v["hlo"]])
    E_, W_ = np.array([v["tw"] / 2, 0.0]), np.array([v["tw"] / 2, v["r"]])
    S_ = (C_ + D_) / 2
    dD = perp(D_ - C_)  # per theta'
    # B' = phi' perp(B - A) = dD + w perp(B - D): two equations for (phi', w)
    phi, w = np.linalg.solve(np.column_stack([perp(B_ - A_), -perp(B_ - D_)]), dD)
    del phi

    def knuckle(P):
        return dD + w * perp(P - D_)  # (y, z) per theta'

    JW, JE = knuckle(W_), knuckle(E_)
    spring = perp(S_ - C_)[1]  # vertical stretch rate of the spring per theta'
    # coordinates (z_c, theta, y_patch); the chassis' bounce moves every corner point by z_c
    jw_z = np.array([1.0, JW[1], 0.0])
    jw_y = np.array([0.0, JW[0], 0.0])
    je_z = np.array([1.0, JE[1], 0.0])
    side = np.array([0.0, JE[0], -1.0])  # sidewall stretch: contact point minus patch
    js = np.array([0.0, spring, 0.0])
    patch = np.array([0.0, 0.0, 1.0])
    M = v["m"] * np.diag([1.0, 0, 0]) + v["mu"] * (np.outer(jw_z, jw_z) + np.outer(jw_y, jw_y))
    K = (v["ks"] * np.outer(js, js) + v["kt"] * np.outer(je_z, je_z)
         + 0.8 * v["kt"] * np.outer(side, side))
    K[1, 1] += Y_over_R * JE[1] ** 2
    C = (v["cs"] * np.outer(js, js) + v["ct"] * np.outer(je_z, je_z)
         + v["cf"] / v["u"] * np.outer(patch, patch))
    return M, C, K


ZERO_LOADS = {"g": 0.0, "Y": 0.0}


@pytest.mark.parametrize("geometry", [
    {},                                   # equal parallel arms (the defaults)
    {"wui": 0.53, "wli": 0.53},           # the study's short arms
    {"wui": 0.53},                        # mixed: a short upper arm
    {"hui": 0.53, "huo": 0.47, "hlo": 0.12, "wuo": 0.72},  # inclined arms, camber gain
])
def test_roots_equal_the_kinematics_by_hand(geometry):
    eqs = symeom.derive(sample.quarter_car_planar_a_arm(**ZERO_LOADS, **geometry))
    want = descriptor_roots(*hand_matrices(**geometry))
    assert_same_roots(roots_of(eqs), want, rtol=1e-9)


@pytest.mark.parametrize("Y", [-3000.0, 2500.0])
def test_lateral_load_stiffens_the_corner_by_y_over_the_path_radius(Y):
    R = D0["wlo"] - D0["wli"]  # equal parallel arms: the path is a circle of the arm length
    eqs = symeom.derive(sample.quarter_car_planar_a_arm(Y=Y))
    assert eqs.K[0, 0] == pytest.approx(D0["ks"] / 4 + Y / R, rel=1e-12)  # the wheel rate
    want = descriptor_roots(*hand_matrices(Y_over_R=Y / R))
    assert_same_roots(roots_of(eqs), want, rtol=1e-9)


def test_the_road_lifts_the_corner_one_to_one():
    from sample_checks import steady_gain

    eqs = symeom.derive(sample.quarter_car_planar_a_arm(wui=0.53))
    gain = steady_gain(eqs)  # chassis motion, suspension travel, tyre compression by bump
    np.testing.assert_allclose(np.abs(gain.ravel()), [1.0, 0.0, 0.0], atol=1e-9)


def test_symbolic_equals_numeric():
    names = ("u", "cf", "m", "mu", "ks", "cs", "kt", "ct", "Y", "g")
    sym = symeom.derive(sample.quarter_car_planar_a_arm(symbolic=names))
    assert_symbolic_equals_numeric(sym, symeom.derive(sample.quarter_car_planar_a_arm()))
