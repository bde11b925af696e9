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


# ------------------------------------------------- structural zero roots (issue 12)
def _tractor_semitrailer(C3=6.0e5, e2=4.0):
    """Tractor-semitrailer in the yaw plane: linear tyres as lateral dampers C/u to ground
    (side force C times the slip angle), a hitch hinge about z, default coordinates.

    Its lateral position and heading are ignorable: det(M s^2 + C s + K) has the factor
    s^2 exactly (a defective pair: a heading error makes the rig drift sideways at u psi),
    which rounding moves to about +-1e-8 rad/s, above the former zero_tol = 1e-8.
    """
    import sympy as sp

    from symeom import Body, FlexPoint, RigidPoint, System

    u = sp.Symbol("u", positive=True)
    m1, I1, a1, b1, c1 = 7000.0, 2.0e4, 1.2, 2.4, 2.0  # tractor: cg to axles and hitch [m]
    m2, I2, d2 = 2.0e4, 3.0e5, 5.0  # trailer: hitch ahead of the cg, axle e2 behind it
    C1, C2 = 2.0e5, 5.0e5  # cornering stiffnesses [N/rad]
    s = System("tractor_semitrailer")
    tr = s.add(Body("tractor", mass=m1, inertia=(0, 0, I1), location=(0, 0, 1.0),
                    velocity=(u, 0, 0)))
    xt = -c1 - d2
    tl = s.add(Body("trailer", mass=m2, inertia=(0, 0, I2), location=(xt, 0, 1.0),
                    velocity=(u, 0, 0)))
    s.add(RigidPoint("tractor xz", (tr, "ground"), (0, 0, 1.0), 2, 0, axis=(0, 1, 0)))
    s.add(RigidPoint("tractor roll pitch", (tr, "ground"), (0, 0, 1.0), 0, 2, axis=(0, 0, 1)))
    s.add(RigidPoint("hitch", (tr, tl), (-c1, 0, 1.0), 3, 2, axis=(0, 0, 1)))
    for name, body, x, C in (("front tyre", tr, a1, C1), ("rear tyre", tr, -b1, C2),
                             ("trailer tyre", tl, xt - e2, C3)):
        s.add(FlexPoint(name, (body, "ground"), (x, 0, 0), 1, 0, axis=(0, 1, 0),
                        damping=(C / u, 0)))
    return s


def _deflated_characteristic(eqs):
    """Coefficients (in u) of det(M s^2 + C s + K) / s^2, exactly; asserts the s^2 factor."""
    import sympy as sp

    s = sp.Symbol("s")
    (u,) = eqs.free_symbols
    num, _ = sp.fraction(sp.together((eqs.M * s**2 + eqs.C * s + eqs.K).det()))
    coeffs = sp.Poly(sp.expand(num), s).all_coeffs()
    assert coeffs[-2:] == [0, 0]  # two structural zero roots, exactly
    return u, coeffs[:-2]


def test_tractor_semitrailer_no_false_divergence():
    """Before: "divergence at 1.65 m/s" from the rounded pair of zero roots."""
    import symeom
    from symeom.analysis.stability import structural_zero_roots

    eqs = symeom.derive(_tractor_semitrailer())
    assert eqs.coordinates == ["tractor_y", "tractor_yaw", "trailer_y"]
    num = eqs.compile()
    u, coeffs = _deflated_characteristic(eqs)
    for speed in (1.0, 2.0, 10.0, 40.0):
        q = [float(c.subs(u, speed)) for c in coeffs]
        assert np.all(np.roots(q).real < 0)  # every other root is stable
        assert structural_zero_roots(num.state_space(u=speed).A) == 2
    res = critical_speed(num, low=1.0, high=40.0)
    assert not res.found, res
    old = critical_speed(num, low=1.0, high=40.0, zero_tol=1e-8, structural=False)
    assert old.found and old.kind == "divergence"  # what the magnitude test alone says


def test_tractor_semitrailer_snaking_speed_equals_hurwitz_crossing():
    """A light trailer tyre (C3 = 1e5 N/rad, axle 0.5 m behind the cg) snakes: a complex
    pair crosses where the Hurwitz determinant of the deflated quartic
    a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0, H3 = a3 a2 a1 - a4 a1^2 - a3^2 a0, vanishes
    (all a_k > 0 there).  Its root in u is isolated exactly in QQ[u]."""
    import sympy as sp

    import symeom

    eqs = symeom.derive(_tractor_semitrailer(C3=1.0e5, e2=0.5))
    u, (a4, a3, a2, a1, a0) = _deflated_characteristic(eqs)
    H3 = sp.Poly(sp.expand(a3 * a2 * a1 - a4 * a1**2 - a3**2 * a0), u, domain=sp.QQ)
    squarefree = sp.Poly(sp.quo(H3, sp.gcd(H3, H3.diff(u))), u)
    crossings = [float((lo + hi) / 2) for (lo, hi), _ in
                 squarefree.intervals(eps=sp.Rational(1, 10**12)) if hi > 1]
    res = critical_speed(eqs.compile(), low=1.0, high=60.0)
    assert res.found and res.kind == "flutter" and not res.unstable_at_low
    assert res.speed_m_s == pytest.approx(min(crossings), abs=1e-5)
    assert all(float(sp.Poly(c, u).eval(res.speed_m_s)) > 0 for c in (a4, a3, a2, a1, a0))
