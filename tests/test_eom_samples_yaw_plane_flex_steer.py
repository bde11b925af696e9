"""EoM_samples' yaw plane with steer compliance, against the hand model of
``yaw_plane_steer_reference`` (virtual work in the chassis' lateral position and
heading and the two wheels' compliance steer angles; massless wheels are first-order
coordinates), and the steady state of a bicycle model whose axles have the
effective cornering stiffness ``C / (1 + C (l + pt) / (k l^2))``: yaw-rate gain
``u / (L + K u^2)``, understeer angle per lateral acceleration ``K``.
"""

from __future__ import annotations

import numpy as np
import pytest
from eom_checks import assert_same_roots, assert_symbolic_equals_numeric, roots_of
from sample_checks import steady_gain
from yaw_plane_steer_reference import descriptor_roots, hand_matrices, understeer_gradient

import symeom
from symeom.models.eom_samples import yaw_plane_flex_steer as sample

D0 = {p.name: p.default for p in sample.PARAMETERS}
SOFT = {"kf": 2e6, "kr": 3e6, "lf": 0.03, "ptf": 0.02, "ptr": 0.04, "muf": 20.0, "mur": 25.0}


@pytest.mark.parametrize("values, convention", [
    ({}, "consistent"), (SOFT, "eom"),
    ({**SOFT, "muf": 0.0, "mur": 0.0, "u": 30.0}, "consistent")])
def test_roots_equal_the_hand_model(values, convention):
    eqs = symeom.derive(sample.yaw_plane_flex_steer(**values), convention=convention)
    M, C, K, _ = hand_matrices({**D0, **values}, flex=True, roll=False)
    assert_same_roots(roots_of(eqs), descriptor_roots(M, C, K), rtol=1e-9, atol=1e-6)


@pytest.mark.parametrize("values", [{}, {"kf": 2e6, "kr": 3e6, "u": 25.0}])
def test_steady_state_is_the_bicycle_with_compliant_axles(values):
    v = {**D0, **values}
    eqs = symeom.derive(sample.yaw_plane_flex_steer(**values))
    # the steady turn at 0.01 rad/s (the headings and the path are free: two zero roots)
    gain = dict(zip(eqs.outputs, steady_gain(eqs, omega=1e-2)[:, 0], strict=True))
    K = understeer_gradient(v, flex=True, roll=False)
    L, u = v["a"] + v["b"], v["u"]
    assert gain["r"] == pytest.approx(u / (L + K * u**2), rel=2e-5)
    assert gain["α_u"] / gain["ru"] == pytest.approx(np.degrees(K) * 9.81, rel=1e-4)
    assert gain["a_y"] == pytest.approx(gain["ru"], rel=2e-5)
    # each wheel's compliance steer: -(l + pt) F / (k l^2) of its axle force
    for axle, x in (("f", v["b"]), ("r", v["a"])):
        force = v["ms"] * 9.81 * gain["ru"] * x / L  # the axle's share of m a_y [N per deg]
        lever, trail = v[f"l{axle}"], v[f"pt{axle}"]
        want = np.degrees((lever + trail) * force / (v[f"k{axle}"] * lever**2))
        assert abs(gain[f"γ_{axle}"]) == pytest.approx(want, rel=2e-5)


#: every parameter but the wheel masses (a symbolic mass is not zero: the wheels would
#: be second-order bodies)
SYMBOLIC = tuple(p.name for p in sample.PARAMETERS if p.name not in ("muf", "mur"))


def test_symbolic_equals_numeric():
    sym = symeom.derive(sample.yaw_plane_flex_steer(symbolic=SYMBOLIC))
    assert_symbolic_equals_numeric(sym, symeom.derive(sample.yaw_plane_flex_steer()))


def test_zero_speed_is_refused():
    with pytest.raises(symeom.ModelError, match="speed"):
        sample.yaw_plane_flex_steer(u=0)
