"""Frequency response against python-control and closed forms; wheelbase filter by hand.

References: ``G(jω) = k / (k - m ω^2 + j c ω)`` for the oscillator,
``control.frequency_response`` (to 1e-10 relative), and thesis section 4.3.1: on a
symmetric car a road wavelength equal to the wheelbase excites only bounce (front and rear
in phase) and a wavelength of twice the wheelbase only pitch.
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from symeom.analysis import (
    FrequencyResponse,
    default_frequency_grid_hz,
    evaluate_transfer,
    frequency_response,
    wheelbase_filter,
)
from symeom.analysis._testing import FakeBouncePitch, FakeOscillator

OMEGA = np.logspace(-2, 3, 801)


def rel_err(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300)))


def test_sdof_closed_form():
    m, c, k = 2.0, 1.2, 50.0
    fr = frequency_response(FakeOscillator(), OMEGA, outputs="x", m=m, c=c, k=k)
    exact = k / (k - m * OMEGA**2 + 1j * c * OMEGA)
    assert rel_err(fr.response[0, 0], exact) < 1e-12
    acc = frequency_response(FakeOscillator(), OMEGA, outputs="x_ddot", m=m, c=c, k=k)
    assert rel_err(acc.response[0, 0], -(OMEGA**2) * exact) < 1e-10  # uses D = k/m
    np.testing.assert_allclose(fr.frequency_hz, OMEGA / (2 * math.pi))
    np.testing.assert_allclose(fr.magnitude_db[0, 0], 20 * np.log10(np.abs(exact)), atol=1e-10)
    np.testing.assert_allclose(fr.phase_deg[0, 0], np.angle(exact, deg=True), atol=1e-9)
    assert fr.phase_deg_unwrapped[0, 0, -1] == pytest.approx(-180.0, abs=0.1)


@pytest.mark.parametrize("params", [{}, {"a": 1.0, "b": 1.6, "kf": 2.5e4, "cr": 900.0}])
def test_matches_python_control(params):
    fake = FakeBouncePitch()
    sys = fake.ss(**params)
    ref = control.frequency_response(sys, OMEGA).frdata
    for method in ("auto", "modal", "solve"):
        fr = frequency_response(fake, OMEGA, method=method, **params)
        assert fr.response.shape == (2, 2, OMEGA.size)
        assert rel_err(fr.response, ref) < 1e-10
    fr = frequency_response(sys, OMEGA)
    assert fr.inputs == ["zf", "zr"] and fr.outputs == ["z", "theta"]
    np.testing.assert_array_equal(fr["theta", "zr"], fr.response[1, 1])


def test_defective_matrix_falls_back_to_solve():
    # Jordan block: not diagonalisable
    A = np.array([[-1.0, 1.0], [0.0, -1.0]])
    B = np.array([[0.0], [1.0]])
    C = np.array([[1.0, 0.0]])
    D = np.zeros((1, 1))
    G = evaluate_transfer(A, B, C, D, 1j * OMEGA)
    exact = 1.0 / (1j * OMEGA + 1.0) ** 2
    assert rel_err(G[0, 0], exact) < 1e-12


def test_batched_parameters():
    fake = FakeOscillator()
    cs = np.array([0.1, 0.4, 2.0])
    fr = frequency_response(fake, OMEGA[:50], c=cs)
    assert fr.response.shape == (3, 3, 1, 50)
    for i, c in enumerate(cs):
        single = frequency_response(fake, OMEGA[:50], c=c)
        np.testing.assert_allclose(fr.response[i], single.response, rtol=1e-12)


def test_default_grid_and_hz_input():
    fake = FakeOscillator()
    fr = frequency_response(fake, frequency_hz=[0.5, 1.0])
    np.testing.assert_allclose(fr.omega_rad_s, [math.pi, 2 * math.pi])
    f = default_frequency_grid_hz(np.linalg.eigvals(fake.state_space()[0]))
    # |s| = 2 rad/s = 0.318 Hz -> from 10^floor(log10(0.159)) to 10^ceil(log10(0.637))
    assert f[0] == pytest.approx(0.1) and f[-1] == pytest.approx(1.0)
    fr_default = frequency_response(fake)
    assert fr_default.frequency_hz[0] == pytest.approx(0.1)
    with pytest.raises(TypeError):
        frequency_response(fake, [1.0], frequency_hz=[1.0])


def test_wheelbase_filter_by_hand_symmetric_car():
    fake = FakeBouncePitch()  # a = b = 1.25 m, symmetric
    wb = 2.5
    u = 20.0
    tau = wb / u
    for lam, bounce_factor, pitch_factor in [(wb, 2.0, 0.0), (2 * wb, 0.0, 2.0)]:
        w = 2 * math.pi * u / lam
        fr = frequency_response(fake, [w])
        Gzf, Gtf = fr["z", "zf"][0], fr["theta", "zf"][0]
        # symmetry of the toy: rear input gives the same bounce and opposite pitch
        assert fr["z", "zr"][0] == pytest.approx(Gzf, rel=1e-12)
        assert fr["theta", "zr"][0] == pytest.approx(-Gtf, rel=1e-12)
        comb = wheelbase_filter(fr, "zf", "zr", wheelbase_m=wb, u_m_s=u)
        assert comb.inputs == ["zf"]
        assert comb["z", 0][0] == pytest.approx(bounce_factor * Gzf, abs=1e-12 * abs(Gzf))
        assert comb["theta", 0][0] == pytest.approx(pitch_factor * Gtf, abs=1e-12 * abs(Gtf))
        # same from the system directly, with a name for the combined input
        direct = wheelbase_filter(fake, 0, 1, wb, u, omega_rad_s=[w], name="road")
        assert direct.inputs == ["road"]
        np.testing.assert_allclose(direct.response, comb.response, rtol=1e-14)
        assert math.isclose(w * tau, 2 * math.pi * wb / lam)


def test_wheelbase_filter_phase_formula():
    # static system y = u_f + u_r: |G| = |1 + exp(-j 2 pi wb / lambda)| = 2 |cos(pi wb/lambda)|
    sys = control.ss(np.zeros((0, 0)), np.zeros((0, 2)), np.zeros((1, 0)), [[1.0, 1.0]])
    wb, u = 3.0, 15.0
    lam = np.array([1.0, 2.0, 4.5, 6.0, 17.0])
    w = 2 * math.pi * u / lam
    fr = wheelbase_filter(sys, 0, 1, wb, u, omega_rad_s=w)
    np.testing.assert_allclose(
        np.abs(fr.response[0, 0]), 2 * np.abs(np.cos(np.pi * wb / lam)), atol=1e-12
    )
    np.testing.assert_allclose(fr.response[0, 0], 1 + np.exp(-2j * np.pi * wb / lam), atol=1e-12)


def test_plot_returns_fig_axes_lines():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fr = frequency_response(FakeBouncePitch(), np.logspace(0, 2, 50))
    fig, (a1, a2), lines = fr.plot(outputs=["z"])
    assert len(lines) == 2 and a1.get_ylabel() == "magnitude [dB]"
    assert a2.get_xlabel() == "frequency [Hz]"
    plt.close(fig)
    assert isinstance(fr, FrequencyResponse)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_mimo_matches_python_control(seed):
    np.random.seed(seed)  # control.rss draws from numpy's global generator
    sys = control.rss(10, 3, 2, strictly_proper=False)
    w = np.logspace(-2, 2, 400)
    ref = control.frequency_response(sys, w).frdata
    for method in ("modal", "solve"):
        G = frequency_response(sys, w, method=method).response
        assert np.max(np.abs(G - ref) / np.abs(ref)) < 1e-10
