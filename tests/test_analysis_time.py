"""Time simulation against python-control, scipy.signal.lsim and closed forms.

``control.forced_response`` interpolates the input linearly between samples (first-order
hold; see its source: augmented ``expm`` with ``udot = (u1 - u0)/dt``), so it is compared
with ``method="foh"``.  ``method="zoh"`` is compared with ``scipy.signal.lsim(...,
interp=False)`` (piecewise-constant input).  The step response of the oscillator has the
closed form ``1 - e^{-ζωt} (cos ω_d t + ζ/sqrt(1-ζ²) sin ω_d t)``.
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
import scipy.signal

from symeom.analysis import delayed_input, impulse, simulate, step
from symeom.analysis._testing import FakeBouncePitch, FakeOscillator

T = np.linspace(0.0, 5.0, 2501)


def inputs_2(t: np.ndarray) -> np.ndarray:
    return np.vstack([0.05 * np.sin(7.0 * t) + 0.01 * t, 0.03 * np.cos(11.0 * t**1.2)])


def max_rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.mark.parametrize("algorithm", ["auto", "modal", "direct"])
def test_foh_matches_forced_response(algorithm):
    fake = FakeBouncePitch()
    params = {"a": 1.1, "b": 1.4}
    U = inputs_2(T)
    x0 = np.array([0.01, -0.02, 0.0, 0.1])
    ours = simulate(fake, T, U, x0, algorithm=algorithm, **params)
    ref = control.forced_response(fake.ss(**params), T, U, x0)
    assert max_rel(ours.outputs, ref.outputs) < 1e-10
    assert max_rel(ours.states, ref.states) < 1e-10
    assert list(ours.output_labels) == ["z", "theta"]
    assert list(ours.state_labels) == fake.states
    assert list(ours.input_labels) == ["zf", "zr"]


def test_zoh_matches_scipy_lsim():
    fake = FakeBouncePitch()
    sys = fake.ss()
    U = inputs_2(T)
    ours = simulate(fake, T, U, method="zoh")
    _, y, x = scipy.signal.lsim((sys.A, sys.B, sys.C, sys.D), U.T, T, interp=False)
    assert max_rel(ours.outputs, y.T) < 1e-9
    assert max_rel(ours.states, x.T) < 1e-9


def test_inputs_selection_and_callable():
    fake = FakeBouncePitch()
    only_front = simulate(fake, T, lambda t: np.sin(3 * t), inputs=["zf"])
    both = simulate(fake, T, np.vstack([np.sin(3 * T), 0 * T]))
    np.testing.assert_allclose(only_front.outputs, both.outputs, rtol=1e-13, atol=1e-16)
    with pytest.raises(ValueError, match="uniformly"):
        simulate(fake, np.array([0.0, 0.1, 0.3]), 0.0)


def test_step_closed_form_and_control():
    m, c, k = 2.0, 1.2, 50.0
    wn, z = math.sqrt(k / m), c / (2 * math.sqrt(k * m))
    wd = wn * math.sqrt(1 - z**2)
    t = np.linspace(0, 10, 1001)
    res = step(FakeOscillator(), t, m=m, c=c, k=k)
    exact = 1 - np.exp(-z * wn * t) * (np.cos(wd * t) + z / math.sqrt(1 - z**2) * np.sin(wd * t))
    np.testing.assert_allclose(res.y[0, 0], exact, atol=1e-12)
    ref = control.step_response(FakeOscillator().ss(m=m, c=c, k=k), t)
    np.testing.assert_allclose(res.y, ref.y, atol=1e-11)
    # also equals simulate with a constant input (zoh exact)
    sim = simulate(FakeOscillator(), t, 1.0, method="zoh", m=m, c=c, k=k)
    np.testing.assert_allclose(sim.outputs, res.y[:, 0], atol=1e-12)


def test_impulse_matches_control_and_closed_form():
    m, c, k = 2.0, 1.2, 50.0
    wn, z = math.sqrt(k / m), c / (2 * math.sqrt(k * m))
    wd = wn * math.sqrt(1 - z**2)
    t = np.linspace(0, 10, 1001)
    res = impulse(FakeOscillator(), t, m=m, c=c, k=k)
    exact = (k / m) / wd * np.exp(-z * wn * t) * np.sin(wd * t)
    np.testing.assert_allclose(res.y[0, 0], exact, atol=1e-12)
    bp = FakeBouncePitch()
    t2 = np.linspace(0, 3, 301)
    ours = impulse(bp, t2)
    ref = control.impulse_response(bp.ss(), t2)
    assert ours.y.shape == (2, 2, 301)
    assert max_rel(ours.y, ref.y) < 1e-10
    one = impulse(bp, t2, input="zr")
    np.testing.assert_allclose(one.y[:, 0], ours.y[:, 1])


def test_delayed_input():
    t = np.linspace(0, 1, 101)
    s = np.sin(2 * np.pi * t)
    d = delayed_input(s, t, 0.25)
    np.testing.assert_allclose(d[25:], s[:-25], atol=1e-12)
    assert np.all(d[:25] == 0.0)
    f = delayed_input(lambda tt: np.sin(2 * np.pi * tt), t, 0.123)
    np.testing.assert_allclose(f[13:], np.sin(2 * np.pi * (t[13:] - 0.123)))
    two = delayed_input(np.vstack([s, 2 * s]), t, 0.25)
    np.testing.assert_allclose(two[1], 2 * d)


@pytest.mark.parametrize("seed", [0, 1])
def test_random_mimo_matches_forced_response(seed):
    np.random.seed(seed)
    sys = control.rss(8, 2, 3, strictly_proper=False)
    t = np.linspace(0, 4, 801)
    rng = np.random.default_rng(seed)
    U = np.cumsum(rng.standard_normal((3, t.size)), axis=1) * 0.05
    x0 = rng.standard_normal(8)
    ours = simulate(sys, t, U, x0)
    ref = control.forced_response(sys, t, U, x0)
    assert max_rel(ours.outputs, ref.outputs) < 1e-10
