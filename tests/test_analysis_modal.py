"""Modal tables, mode shapes, gains, zeros and Hankel values against closed forms.

Independent references: the single-DOF oscillator ``m x'' + c x' + k x = k u``
(``omega_n = sqrt(k/m)``, ``zeta = c / (2 sqrt(k m))``, ``s = -zeta omega_n ± j omega_n
sqrt(1 - zeta^2)``), python-control (``dcgain``), the thesis Tables B.2 and B.4 (rounded
values), first-order Hankel value ``|b c| / (2 a)`` and Gramians by quadrature.
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

from symeom.analysis import (
    dc_gain,
    hankel_singular_values,
    modal_order,
    modal_properties,
    modal_table,
    mode_shapes,
    transmission_zeros,
)
from symeom.analysis._testing import FakeBouncePitch, FakeOscillator

M, C, K = 2.0, 1.2, 50.0
WN = math.sqrt(K / M)  # 5 rad/s
ZETA = C / (2 * math.sqrt(K * M))  # 0.06
WD = WN * math.sqrt(1 - ZETA**2)


def block_system(eigs: list[complex]) -> control.StateSpace:
    """Real block-diagonal system with the given (upper-half-plane or real) eigenvalues."""
    blocks = []
    for s in eigs:
        if s.imag > 0:
            blocks.append(np.array([[s.real, s.imag], [-s.imag, s.real]]))
        else:
            blocks.append(np.array([[s.real]]))
    A = scipy.linalg.block_diag(*blocks)
    n = A.shape[0]
    return control.ss(A, np.ones((n, 1)), np.ones((1, n)), [[0.0]])


def test_sdof_closed_form():
    tab = modal_table(FakeOscillator(), m=M, c=C, k=K)
    assert len(tab) == 2
    r1, r2 = tab.rows
    assert r1.num == 1 and r2.num == 2
    assert r1.imag > 0 and r2.imag < 0  # positive imaginary part first
    assert r1.real == pytest.approx(-ZETA * WN, rel=1e-12)
    assert r1.imag == pytest.approx(WD, rel=1e-12)
    assert r2.imag == pytest.approx(-WD, rel=1e-12)
    for r in (r1, r2):
        assert r.omega_n_hz == pytest.approx(WN / (2 * math.pi), rel=1e-12)
        assert r.zeta == pytest.approx(ZETA, rel=1e-12)
        assert r.tau_s == pytest.approx(1 / (ZETA * WN), rel=1e-12)
        assert r.period_s == pytest.approx(2 * math.pi / WD, rel=1e-12)
        assert r.real_hz == pytest.approx(-ZETA * WN / (2 * math.pi), rel=1e-12)
    assert abs(r1.imag_hz) == pytest.approx(WD / (2 * math.pi), rel=1e-12)
    # column access and eigenvalue array
    assert np.allclose(tab.zeta, ZETA)
    assert tab.eigenvalues.shape == (2,)
    assert tab[1] == r2


def test_same_table_from_statespace_and_compiled():
    fake = FakeOscillator()
    t1 = modal_table(fake, m=M, c=C, k=K)
    t2 = modal_table(fake.ss(m=M, c=C, k=K))
    np.testing.assert_allclose(t1.eigenvalues, t2.eigenvalues, rtol=1e-14)
    with pytest.raises(ValueError, match="scalar"):
        modal_table(fake, c=np.array([0.1, 0.2]))
    with pytest.raises(TypeError):
        modal_table(fake.ss(), c=1.0)


def test_thesis_table_b2_b4_values():
    # Table B.2 row 1/2 and 5/6, Table B.4 rows 7/8 (rounded to the printed digits).
    tab = modal_table(block_system([-12.24 + 81.17j, -0.71 + 8.25j, -0.19 + 0j, -0.64 + 0j]))
    rows = tab.rows
    assert [round(r.imag, 2) for r in rows] == [81.17, -81.17, 8.25, -8.25, 0.0, 0.0]
    # descending |s|: -0.64 before -0.19
    assert [round(r.real, 2) for r in rows[4:]] == [-0.64, -0.19]
    r = rows[0]
    assert round(r.omega_n_hz, 2) == 13.06
    assert round(r.zeta, 2) == 0.15
    assert f"{r.tau_s:.3g}" == "0.0817"
    assert f"{r.period_s:.3g}" == "0.0774"
    assert (round(r.real_hz, 2), round(r.imag_hz, 2)) == (-1.95, 12.92)
    r = rows[2]
    assert (round(r.omega_n_hz, 2), f"{r.zeta:.2g}", round(r.tau_s, 1), round(r.period_s, 2)) == (
        1.32,
        "0.086",
        1.4,
        0.76,
    )
    # Table B.4 row 7 (printed s = -0.19, tau 5.23: the unrounded root is -0.191)
    r7 = rows[5]
    assert math.isnan(r7.omega_n_hz) and math.isnan(r7.zeta) and math.isnan(r7.period_s)
    assert r7.tau_s == pytest.approx(1 / 0.19)
    assert round(rows[4].tau_s, 2) == 1.56  # s = -0.64


def test_special_roots():
    p = modal_properties(np.array([0.0, 0.3, 2j, -2j, 1 + 1j, 1e-11j]))
    assert np.isinf(p["tau_s"][0]) and np.isnan(p["omega_n_hz"][0])
    assert p["tau_s"][1] == pytest.approx(-1 / 0.3)  # unstable real root: negative tau
    assert np.isinf(p["tau_s"][2]) and p["zeta"][2] == 0.0
    assert p["period_s"][2] == pytest.approx(math.pi)
    assert p["zeta"][4] == pytest.approx(-1 / math.sqrt(2))  # unstable pair
    assert np.isnan(p["zeta"][5])  # |imag| below 1e-10 counts as real


def test_modal_order_deterministic():
    s = np.array([-1.0, -1 - 5j, -2 + 1j, -1 + 5j, -2 - 1j, -3.0, 0.5 + 5j, 0.5 - 5j])
    rng = np.random.default_rng(0)
    ref = s[modal_order(s)]
    for _ in range(5):
        perm = rng.permutation(s.size)
        np.testing.assert_array_equal(s[perm][modal_order(s[perm])], ref)
    # conjugates adjacent, +imag first
    for a, b in zip(ref[:-2:2], ref[1:-2:2], strict=True):
        if abs(a.imag) > 0:
            assert a == np.conj(b) and a.imag > 0
    assert np.all(np.diff(np.abs(ref)) <= 1e-12)


def test_formatting():
    tab = modal_table(
        block_system([-12.24 + 81.17j, -0.19 + 0j]),
    )
    text = repr(tab)
    assert "omega_n [Hz]" in text and "NaN" in text and "13.06" in text
    md = tab.to_markdown().splitlines()
    assert md[0].startswith("| num |") and len(md) == 2 + 3
    tex = tab.to_latex(caption="Eigenvalues", label="tab:eig")
    assert r"\begin{tabular}" in tex and r"\caption{Eigenvalues}" in tex and "NaN" in tex
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            tab.to_pandas()
    else:
        df = tab.to_pandas()
        assert list(df.index) == [1, 2, 3]


def test_mode_shapes_symmetric_bounce_pitch():
    fake = FakeBouncePitch()
    ms = mode_shapes(fake)
    assert ms.coordinates == ["z", "theta"]
    assert ms.shapes.shape == (2, 4)
    # largest entry exactly 0.5 (complex division)
    k = np.argmax(np.abs(ms.shapes), axis=0)
    np.testing.assert_array_equal(ms.shapes[k, np.arange(4)], 0.5)
    # symmetric car: pure bounce and pure pitch modes
    for j in range(4):
        col = ms.shapes[:, j]
        assert min(abs(col[0]), abs(col[1])) < 1e-12
    # order equals the modal table
    np.testing.assert_allclose(ms.eigenvalues, modal_table(fake).eigenvalues, rtol=1e-12)


def test_mode_shapes_are_eigenvectors():
    fake = FakeBouncePitch()
    params = {"a": 1.1, "b": 1.5, "kf": 2.2e4}
    A = fake.state_space(**params)[0]
    ms = mode_shapes(fake, coordinates=["z", "theta", "z_dot", "theta_dot"], **params)
    for j, s in enumerate(ms.eigenvalues):
        v = ms.shapes[:, j]
        np.testing.assert_allclose(A @ v, s * v, atol=1e-9 * np.abs(s))
        assert np.max(np.abs(v)) == pytest.approx(0.5, rel=1e-14)
    ms2 = mode_shapes(fake.ss(**params), coordinates=[0])
    assert ms2.coordinates == ["z"]


def test_dc_gain():
    fake = FakeOscillator()
    g = dc_gain(fake, m=M, c=C, k=K)
    np.testing.assert_allclose(g, [[1.0], [0.0], [0.0]], atol=1e-14)  # x/u = k/k
    np.testing.assert_allclose(g, control.dcgain(fake.ss(m=M, c=C, k=K)).reshape(3, 1), atol=1e-14)
    bp = FakeBouncePitch()
    np.testing.assert_allclose(dc_gain(bp, a=1.1), control.dcgain(bp.ss(a=1.1)), rtol=1e-12)
    gb = dc_gain(fake, c=np.array([0.2, 0.4]))  # broadcasting
    assert gb.shape == (2, 3, 1)
    free_mass = control.ss([[0, 1], [0, 0]], [[0], [1]], [[1, 0]], [[0]])
    with pytest.raises(ValueError, match="singular"):
        dc_gain(free_mass)


def test_transmission_zeros():
    fake = FakeOscillator()
    assert transmission_zeros(fake, outputs=["x"]).size == 0
    np.testing.assert_allclose(transmission_zeros(fake, outputs=["x_dot"]), [0.0], atol=1e-12)
    z = transmission_zeros(fake, outputs=["x_ddot"])
    np.testing.assert_allclose(z, [0.0, 0.0], atol=1e-6)
    with pytest.raises(ValueError, match="square"):
        transmission_zeros(fake)
    # y = x + x_dot/p -> zero at s = -p
    sys = control.ss([[0, 1], [-4, -0.4]], [[0], [4]], [[1, 0.5]], [[0]])
    np.testing.assert_allclose(transmission_zeros(sys), [-2.0], rtol=1e-12)


def test_hankel_first_order_closed_form():
    a, b, c = 3.0, 2.0, 5.0
    hsv = hankel_singular_values(control.ss([[-a]], [[b]], [[c]], [[0.0]]))
    np.testing.assert_allclose(hsv, [abs(b * c) / (2 * a)], rtol=1e-13)


def test_hankel_sdof_against_quadrature_gramians():
    sys = FakeOscillator().ss(m=M, c=C, k=K)
    A, B, Cm = sys.A, sys.B, sys.C[:1]
    Wc = scipy.integrate.quad_vec(
        lambda t: scipy.linalg.expm(A * t) @ B @ B.T @ scipy.linalg.expm(A.T * t),
        0,
        200,
        epsabs=1e-13,
        epsrel=1e-11,
        limit=500,
    )[0]
    Wo = scipy.integrate.quad_vec(
        lambda t: scipy.linalg.expm(A.T * t) @ Cm.T @ Cm @ scipy.linalg.expm(A * t),
        0,
        200,
        epsabs=1e-13,
        epsrel=1e-11,
        limit=500,
    )[0]
    # closed-form controllability Gramian of x'' + 2 zeta wn x' + wn^2 x = b u
    bb = K / M
    np.testing.assert_allclose(
        np.diag(Wc), [bb**2 / (4 * ZETA * WN**3), bb**2 / (4 * ZETA * WN)], rtol=1e-8
    )
    ref = np.sort(np.sqrt(np.linalg.eigvals(Wc @ Wo).real))[::-1]
    hsv = hankel_singular_values(control.ss(A, B, Cm, [[0.0]]))
    np.testing.assert_allclose(hsv, ref, rtol=1e-7)
    # invariance under a state transformation
    T = np.array([[2.0, 1.0], [0.3, -1.0]])
    Ti = np.linalg.inv(T)
    hsv_t = hankel_singular_values(control.ss(T @ A @ Ti, T @ B, Cm @ Ti, [[0.0]]))
    np.testing.assert_allclose(hsv_t, hsv, rtol=1e-10)
    unstable = control.ss([[0.1]], [[1.0]], [[1.0]], [[0.0]])
    with pytest.raises(ValueError, match="stable"):
        hankel_singular_values(unstable)
