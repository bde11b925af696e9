"""ISO 8608 random road: class levels, amplitudes, sample PSD (Welch) and wheel inputs.

References: thesis Table 4.2 (class boundaries, 1e-6 m^3) with Table 4.3 (k = 3..9), thesis
eq. 4.3 / EoM ``random_road`` amplitude formula, and scipy.signal.welch on a long profile.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal

from symeom.analysis import psd_level, random_road, road_inputs, road_psd

# thesis Table 4.2 lower limits of classes B..H = upper limits of A..G (1e-6 m^3)
TABLE_4_2_BOUNDARIES = {3: 32, 4: 128, 5: 512, 6: 2048, 7: 8192, 8: 32768, 9: 131072}


def test_psd_level_is_iso_class_boundary():
    for k, level in TABLE_4_2_BOUNDARIES.items():
        assert psd_level(k) == pytest.approx(level * 1e-6, rel=1e-14)
    assert road_psd(5, 0.2) == pytest.approx(512e-6 / 4)
    with pytest.raises(ValueError):
        psd_level(10)


def test_amplitudes_follow_eom_formula_and_eq_4_3():
    L, B, k = 100.0, 0.05, 5
    road = random_road(k, length=L, shortest_wavelength=B, seed=42)
    N = round(L / B)
    n = np.arange(1, N + 1) / L
    assert road.amplitudes_m.size == N
    np.testing.assert_allclose(road.spatial_frequencies_cyc_m, n, rtol=1e-14)
    np.testing.assert_allclose(road.amplitudes_m, np.sqrt(1 / L) * 2.0**k * 1e-4 / n, rtol=1e-14)
    # thesis eq. 4.3: G_d(n_i) = A_i^2 / (2 dn)
    np.testing.assert_allclose(road.amplitudes_m**2 / (2 / L), road_psd(k, n), rtol=1e-12)
    assert np.all((road.phases_rad >= 0) & (road.phases_rad < 2 * np.pi))
    assert road.profile(0.0) == pytest.approx(0.0, abs=1e-15)


def test_seed_reproducible():
    a = random_road(4, length=50.0, seed=3)
    b = random_road(4, length=50.0, seed=np.random.default_rng(3))
    c = random_road(4, length=50.0, seed=4)
    np.testing.assert_array_equal(a.phases_rad, b.phases_rad)
    assert not np.allclose(a.phases_rad, c.phases_rad)


def test_fft_and_direct_profile_agree():
    road = random_road(6, length=20.0, shortest_wavelength=0.1, seed=1)
    x_uniform = np.arange(4000) * (20.0 / 4000)  # FFT path
    x_jitter = x_uniform + 1e-3 * np.sin(x_uniform)  # direct path
    z_fft = road.profile(x_uniform)
    z_dir = np.array([road.profile(np.array([xx]))[0] for xx in x_uniform[:50]])
    np.testing.assert_allclose(z_fft[:50], z_dir, atol=1e-12)
    z_j = road.profile(x_jitter)
    assert z_j.shape == x_jitter.shape
    # periodic with L
    np.testing.assert_allclose(road.profile(x_uniform + 20.0), z_fft, atol=1e-12)


def test_sample_psd_matches_iso_slope():
    k, L, B = 5, 2000.0, 0.1
    road = random_road(k, length=L, shortest_wavelength=B, seed=7)
    M = 200_000
    x, z = road.sample(M)
    dx = x[1]
    # variance over one period is exactly sum a_i^2 / 2
    assert np.mean((z - z.mean()) ** 2) == pytest.approx(road.variance_m2, rel=1e-10)
    n, G = scipy.signal.welch(z, fs=1 / dx, nperseg=8192, detrend="constant")
    band = (n >= 0.1) & (n <= 5.0)
    ratio = G[band] / road_psd(k, n[band])
    assert np.mean(ratio) == pytest.approx(1.0, abs=0.05)
    # decade-wise agreement of the slope
    for lo, hi in [(0.1, 0.5), (0.5, 2.0), (2.0, 5.0)]:
        sel = (n[band] >= lo) & (n[band] < hi)
        assert np.mean(ratio[sel]) == pytest.approx(1.0, abs=0.15)


def test_road_inputs_delay():
    road = random_road(5, length=100.0, seed=0)
    u, wb = 25.0, 2.5
    t = np.arange(0, 2.0, 0.002)  # wheelbase delay = 0.1 s = 50 samples
    zf, zr = road_inputs(road, u, t, wheelbase_m=wb)
    np.testing.assert_allclose(zr[50:], zf[:-50], atol=1e-12)
    assert np.all(zr[:50] == 0.0)  # rear wheel before the road start: flat road
    _, zr_p = road_inputs(road, u, t, wheelbase_m=wb, before_start="periodic")
    np.testing.assert_allclose(zr_p[:50], road.profile(u * t[:50] - wb + 100.0), atol=1e-12)
    only_front = road_inputs(lambda x: np.sin(x), u, t)
    np.testing.assert_allclose(only_front, np.sin(u * t))
