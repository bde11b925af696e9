"""Ride RMS in the frequency domain against white-noise closed form and time simulation;
ISO 2631-1 weightings against the standard's tabulated values.

White noise convention: a one-sided force PSD ``G_F`` [N^2/Hz] (so that
``var = ∫_0^∞ G df``; equal to ``4π S0`` for a two-sided PSD ``S0`` per rad/s) on
``m x'' + c x' + k x = F`` gives ``var(x) = ∫_0^∞ |H(f)|^2 G_F df = G_F / (4 k c)``
(Crandall: ``π S0 / (k c)``).  In the test oscillator ``F = k u`` so
``var(x) = k G_u / (4 c)``.

Tabulated weightings: ISO 2631-1:1997, Table 3 (``Wk``) and Table 3 (``Wd``), factors x 1000
at the nominal one-third-octave frequencies (values quoted from the standard; the
standard computes them from the Annex A filters at the nominal frequencies).
"""

from __future__ import annotations

import numpy as np
import pytest

from symeom.analysis import (
    frequency_response,
    iso2631_weighting,
    output_rms,
    random_road,
    ride_rms,
    road_inputs,
    road_psd_time,
    simulate,
    weighted_rms_acceleration,
)
from symeom.analysis._testing import FakeBouncePitch, FakeOscillator

WK_TABLE = {  # f [Hz]: 1000 * |Wk|
    0.5: 418,
    0.63: 459,
    0.8: 477,
    1.0: 482,
    1.25: 484,
    1.6: 494,
    2.0: 531,
    2.5: 631,
    3.15: 804,
    4.0: 967,
    5.0: 1039,
    6.3: 1054,
    8.0: 1036,
    10.0: 988,
    12.5: 902,
    16.0: 768,
    20.0: 636,
    25.0: 513,
    31.5: 405,
    40.0: 314,
    50.0: 246,
    63.0: 186,
    80.0: 132,
}
WD_TABLE = {
    0.5: 853,
    0.63: 944,
    0.8: 992,
    1.0: 1011,
    1.25: 1008,
    1.6: 968,
    2.0: 890,
    2.5: 776,
    3.15: 642,
    4.0: 512,
    5.0: 409,
    6.3: 323,
    8.0: 253,
}


@pytest.mark.parametrize("name,table", [("Wk", WK_TABLE), ("Wd", WD_TABLE)])
def test_iso2631_weighting_against_table(name, table):
    f = np.array(list(table))
    ref = np.array(list(table.values())) / 1000
    w = np.abs(iso2631_weighting(name, f))
    # tabulated to 3 significant digits
    np.testing.assert_allclose(w, ref, rtol=1.5e-3, atol=6e-4)


def test_weighting_structure():
    f = np.array([1e-3, 1e4])
    for name in ("Wk", "Wd", "We", "Wc", "Wj"):
        assert np.all(np.abs(iso2631_weighting(name, f)) < 1e-3)  # band-limited
    # We: velocity-proportional (|We| ~ f3/f = 1/f) between the band limits
    f = np.array([5.0, 10.0, 20.0])
    np.testing.assert_allclose(np.abs(iso2631_weighting("We", f)) * f, 1.0, rtol=0.05)
    with pytest.raises(KeyError):
        iso2631_weighting("Wx", 1.0)


def test_white_noise_sdof_closed_form():
    m, c, k, Gu = 1.5, 0.6, 40.0, 2e-3
    f = np.logspace(-4, 3, 100_001)
    fr = frequency_response(FakeOscillator(), frequency_hz=f, outputs="x", m=m, c=c, k=k)
    res = output_rms(fr, lambda ff: np.full_like(ff, Gu))
    assert res["x"] ** 2 == pytest.approx(k * Gu / (4 * c), rel=1e-4)


def test_road_psd_time_conversion():
    # G_z(f) df = G_d(n) dn with n = f/u
    u = 25.0
    f = np.array([0.5, 2.0, 10.0])
    np.testing.assert_allclose(road_psd_time(5, u, f), 512e-6 * (f / u / 0.1) ** -2 / u)


@pytest.fixture(scope="module")
def half_car_time_history():
    """Bounce acceleration and pitch of the toy half car on a class-5 road, 2 road periods."""
    fake = FakeBouncePitch()
    params = {"a": 1.1, "b": 1.4}  # wheelbase 2.5 m, asymmetric
    u, wb = 20.0, 2.5
    road = random_road(5, length=200.0, shortest_wavelength=0.5, seed=11)
    dt = 1e-3
    t = np.arange(0, 20000 + 1) * dt  # 2 periods of L/u = 10 s
    U = road_inputs(road, u, t, wheelbase_m=wb, before_start="periodic")
    sys = fake.ss(**params)
    res = simulate(sys, t, U)
    A, B = sys.A, sys.B
    z_ddot = A[2] @ res.states + B[2] @ U
    last = slice(10000, 20000)  # one full period in steady state
    ms = {"z_ddot": np.mean(z_ddot[last] ** 2), "theta": np.mean(res.outputs[1, last] ** 2)}
    return fake, params, u, wb, road, ms


def test_ride_rms_discrete_equals_time_simulation(half_car_time_history):
    fake, params, u, wb, road, ms = half_car_time_history
    acc = ride_rms(fake, "z", u_m_s=u, wheelbase_m=wb, road=road, output_derivative=2, **params)
    pitch = ride_rms(fake, "theta", u_m_s=u, wheelbase_m=wb, road=road, **params)
    assert acc.discrete
    assert acc["z"] ** 2 == pytest.approx(ms["z_ddot"], rel=1e-4)
    assert pitch["theta"] ** 2 == pytest.approx(ms["theta"], rel=1e-4)


def test_ride_rms_continuous_within_5_percent_of_time_simulation(half_car_time_history):
    fake, params, u, wb, road, ms = half_car_time_history
    kw = dict(u_m_s=u, road_class=5, wheelbase_m=wb, length=200.0, shortest_wavelength=0.5)
    acc = ride_rms(fake, "z", output_derivative=2, **kw, **params)
    pitch = ride_rms(fake, ["theta"], inputs=["zf", "zr"], **kw, **params)
    assert acc["z"] == pytest.approx(np.sqrt(ms["z_ddot"]), rel=0.05)
    assert pitch["theta"] == pytest.approx(np.sqrt(ms["theta"]), rel=0.05)
    # the speed parameter 'u' of the model is set from u_m_s
    assert pitch.rms.shape == (1,)


def test_weighted_rms_acceleration():
    fake = FakeBouncePitch()
    kw = dict(u_m_s=20.0, road_class=5, wheelbase_m=2.5)
    plain = ride_rms(fake, "z", output_derivative=2, **kw)
    aw = weighted_rms_acceleration(fake, "z", output_derivative=2, **kw)
    f = aw.frequency_hz
    manual = np.trapezoid(np.abs(iso2631_weighting("Wk", f)) ** 2 * plain.output_psd[0], f)
    assert aw["z"] ** 2 == pytest.approx(manual, rel=1e-12)
    assert aw["z"] < plain["z"]
    pitch_we = weighted_rms_acceleration(fake, "theta", weighting="We", output_derivative=2, **kw)
    assert pitch_we["theta"] > 0
    with pytest.raises(ValueError, match="wheelbase"):
        ride_rms(fake, "z", u_m_s=20.0)
