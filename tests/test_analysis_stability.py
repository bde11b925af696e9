"""Critical speed and stability margin on models with known boundaries.

``x'' + (c - d u) x' + (k - e u^2) x = f``: with ``e = 0`` the damping vanishes at
``u = c/d`` (flutter, roots ``±j sqrt(k)``); with ``d = 0`` the stiffness vanishes at
``u = sqrt(k/e)`` (divergence, a real root through 0).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from symeom.analysis import critical_speed, stability_margin
from symeom.analysis._testing import FakeFlutter, FakeOscillator


def test_flutter_speed():
    res = critical_speed(FakeFlutter(), low=1, high=100, k=100.0, c=2.0, d=0.05, e=0.0)
    assert res.found and not res.unstable_at_low
    assert res.speed_m_s == pytest.approx(40.0, abs=1e-6)
    assert res.kind == "flutter"
    assert res.frequency_hz == pytest.approx(10.0 / (2 * math.pi), rel=1e-6)
    assert res.eigenvalue.imag > 0 and abs(res.eigenvalue.real) < 1e-6
    assert res.mode_index == 0  # +imag member listed first
    assert "flutter" in repr(res)


def test_divergence_speed():
    res = critical_speed(
        FakeFlutter(), speed="u", low=1, high=100, n=50, k=100.0, c=2.0, d=0.0, e=0.04
    )
    assert res.found
    assert res.speed_m_s == pytest.approx(50.0, abs=1e-6)
    assert res.kind == "divergence"
    assert abs(res.eigenvalue) < 1e-5 and res.frequency_hz == 0.0


def test_first_of_two_boundaries_and_not_found():
    # flutter at 40 m/s, divergence at 50 m/s: the smaller one is reported
    res = critical_speed(FakeFlutter(), k=100.0, c=2.0, d=0.05, e=0.04)
    assert res.speed_m_s == pytest.approx(40.0, abs=1e-6) and res.kind == "flutter"
    none = critical_speed(FakeFlutter(), low=1, high=30, d=0.05, c=2.0)
    assert not none.found and math.isnan(none.speed_m_s)
    low = critical_speed(FakeFlutter(), c=-1.0)
    assert low.found and low.unstable_at_low and low.speed_m_s == 1.0
    with pytest.raises(TypeError):
        critical_speed(FakeFlutter(), u=3.0)
    with pytest.raises(TypeError):
        critical_speed(FakeFlutter().ss())


def test_stability_margin():
    # underdamped oscillator: max Re = -c / (2 m)
    assert stability_margin(FakeOscillator(), m=2.0, c=1.2, k=50.0) == pytest.approx(-0.3)
    assert stability_margin(FakeOscillator().ss(m=2.0, c=1.2, k=50.0)) == pytest.approx(-0.3)
    cs = np.array([0.4, 1.0, 20.0])
    marg = stability_margin(FakeOscillator(), c=cs)  # m = 1, k = 4
    over = -cs[2] / 2 + math.sqrt(cs[2] ** 2 / 4 - 4)  # overdamped: slow real root
    np.testing.assert_allclose(marg, [-0.2, -0.5, over], rtol=1e-10)
