"""EoM_samples' yaw plane with steer compliance and roll steer in series, against the hand
model of ``yaw_plane_steer_reference`` (lateral position, heading, roll and the two
compliance steers): its three massless coordinates are damped in two directions only
(the two tyres), so one combination is quasi-static and two are first-order; and the
steady turn: understeer gradient ``(m / L)(b / C_fe - a / C_re) + (tan ef + tan er)
k_phi`` with the compliant axles' ``C_e = C / (1 + C (l + pt) / (k l^2))``.
"""

from __future__ import annotations

import numpy as np
import pytest
from eom_checks import assert_same_roots, assert_symbolic_equals_numeric, roots_of
from sample_checks import steady_gain
from yaw_plane_steer_reference import descriptor_roots, hand_matrices, understeer_gradient

import symeom
from symeom.models.eom_samples import yaw_plane_flex_roll_steer as sample

D0 = {p.name: p.default for p in sample.PARAMETERS}
BOTH = {"ef": 0.1, "er": 0.05, "kf": 2e6, "kr": 3e6, "ptf": 0.02, "ptr": 0.03, "k_phi": 0.01}


@pytest.mark.parametrize("values, convention", [
    ({}, "consistent"), (BOTH, "eom"),
    ({**BOTH, "muf": 20.0, "mur": 25.0, "u": 25.0}, "consistent")])
def test_roots_equal_the_hand_model(values, convention):
    eqs = symeom.derive(sample.yaw_plane_flex_roll_steer(**values), convention=convention)
    M, C, K, _ = hand_matrices({**D0, **values}, flex=True, roll=True)
    assert_same_roots(roots_of(eqs), descriptor_roots(M, C, K), rtol=1e-9, atol=1e-6)


def test_steady_turn_adds_compliance_and_roll_steer():
    values = {"ef": 0.1, "er": 0.05, "kf": 2e6, "kr": 3e6}
    v = {**D0, **values}
    eqs = symeom.derive(sample.yaw_plane_flex_roll_steer(**values))
    gain = dict(zip(eqs.outputs, steady_gain(eqs, omega=1e-2)[:, 0], strict=True))
    K = understeer_gradient(v, flex=True, roll=True)
    L, u = v["a"] + v["b"], v["u"]
    assert gain["r"] == pytest.approx(u / (L + K * u**2), rel=2e-5)
    assert gain["α_u"] / gain["ru"] == pytest.approx(np.degrees(K) * 9.81, rel=1e-4)
    assert gain["ϕ"] / gain["ru"] == pytest.approx(-np.degrees(v["k_phi"]) * 9.81, rel=2e-5)


@pytest.mark.slow
def test_symbolic_equals_numeric():
    names = ("u", "cf", "ms", "kf", "k_phi")
    values = {"ef": 0.1, "er": 0.05}
    sym = symeom.derive(sample.yaw_plane_flex_roll_steer(symbolic=names, **values))
    assert_symbolic_equals_numeric(sym, symeom.derive(sample.yaw_plane_flex_roll_steer(
        **values)))
