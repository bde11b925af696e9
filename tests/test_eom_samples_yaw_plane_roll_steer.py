"""EoM_samples' yaw plane with roll steer, against the hand model of
``yaw_plane_steer_reference`` (lateral position, roll and heading; the chassis' mass
centre ``1/m`` above the roll axis, no roll inertia, so the roll is a first-order
coordinate), and the steady turn: roll ``phi = k_phi a_y``, the axles steered by
``-tan(ef) phi`` and ``tan(er) phi``, understeer gradient
``(m / L)(b / cf - a / cr) + (tan ef + tan er) k_phi``.

Sensor senses as in the file: 'ϕ' reads the roll about +x (line from x = 0.1 to
0, ground relative to chassis), 'γ_f' the chassis' yaw relative to the front
wheel (so ``tan(ef) ϕ``), 'γ_r' likewise (``-tan(er) ϕ``), and a positive steer
input turns right: ``ϕ = -k_phi a_y`` per 'ru' [g] times 9.81 m/s^2 (in degrees).
"""

from __future__ import annotations

import numpy as np
import pytest
from eom_checks import assert_same_roots, assert_symbolic_equals_numeric, roots_of
from sample_checks import steady_gain
from yaw_plane_steer_reference import descriptor_roots, hand_matrices, understeer_gradient

import symeom
from symeom.models.eom_samples import yaw_plane_roll_steer as sample

D0 = {p.name: p.default for p in sample.PARAMETERS}
STEER = {"ef": 0.1, "er": 0.05, "ptf": 0.03, "ptr": 0.02, "k_phi": 0.01}


@pytest.mark.parametrize("values, convention", [
    ({}, "consistent"), (STEER, "eom"),
    ({**STEER, "u": 30.0, "er": -0.08}, "consistent")])
def test_roots_equal_the_hand_model(values, convention):
    eqs = symeom.derive(sample.yaw_plane_roll_steer(**values), convention=convention)
    M, C, K, _ = hand_matrices({**D0, **values}, flex=False, roll=True)
    assert_same_roots(roots_of(eqs), descriptor_roots(M, C, K), rtol=1e-9, atol=1e-6)


@pytest.mark.parametrize("values", [{"ef": 0.1, "er": 0.05}, {"ef": -0.05, "er": 0.12,
                                                              "u": 20.0}])
def test_roll_steer_adds_roll_gradient_times_steer_to_the_understeer(values):
    v = {**D0, **values}
    eqs = symeom.derive(sample.yaw_plane_roll_steer(**values))
    gain = dict(zip(eqs.outputs, steady_gain(eqs, omega=1e-2)[:, 0], strict=True))
    K = understeer_gradient(v, flex=False, roll=True)
    L, u = v["a"] + v["b"], v["u"]
    assert gain["r"] == pytest.approx(u / (L + K * u**2), rel=2e-5)
    assert gain["α_u"] / gain["ru"] == pytest.approx(np.degrees(K) * 9.81, rel=1e-4)
    assert gain["ϕ"] / gain["ru"] == pytest.approx(-np.degrees(v["k_phi"]) * 9.81, rel=2e-5)
    assert gain["γ_f"] / gain["ϕ"] == pytest.approx(np.tan(v["ef"]), rel=1e-6)
    assert gain["γ_r"] / gain["ϕ"] == pytest.approx(-np.tan(v["er"]), rel=1e-6)
    assert gain["a_y"] == pytest.approx(gain["ru"], rel=2e-5)


def test_symbolic_equals_numeric():
    sym = symeom.derive(sample.yaw_plane_roll_steer(symbolic="all", ef=0.1, er=0.05))
    assert_symbolic_equals_numeric(sym, symeom.derive(sample.yaw_plane_roll_steer(ef=0.1,
                                                                                  er=0.05)))
