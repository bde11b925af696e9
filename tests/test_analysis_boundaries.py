"""Exact (symbolic) stability boundaries against the numeric critical-speed search."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import symeom
from symeom.analysis import stability_boundaries
from symeom.models.half_car_wings import half_car_wings


def test_hurwitz_boundary_of_a_flutter_toy():
    """m x'' + (c - d u) x' + k x = 0 loses stability at u = c/d as a complex pair.

    p(s) = m s^2 + (c - d u) s + k; H_1 = a_1 = c - d u vanishes at u = c/d, and
    a_0 = k never does.
    """
    from symeom import Equations
    from symeom.parameters import Parameter

    u = sp.Symbol("u", real=True)
    eqs = Equations("toy", "consistent", ["x"], ["x_dot"], [], [], sp.Matrix([[2]]),
                    sp.Matrix([[3 - u / 10]]), sp.Matrix([[5]]), sp.zeros(1, 0),
                    sp.zeros(1, 0), sp.zeros(1, 1), sp.eye(1), sp.zeros(0, 1), sp.zeros(0, 1),
                    sp.zeros(0, 1), sp.zeros(0, 0), parameters=[Parameter("u", 1.0, "m/s")],
                    speed="u")
    b = stability_boundaries(eqs)
    assert b.divergence_speeds_m_s == []
    assert b.flutter_speeds_m_s == pytest.approx([30.0])
    assert b.kind == "flutter" and b.critical_speed_m_s == pytest.approx(30.0)


@pytest.mark.parametrize("convention", ["eom", "consistent"])
def test_half_car_wings_exact_boundary_equals_numeric_search(convention):
    eqs = symeom.derive(half_car_wings(preset="C"), convention=convention)
    exact = stability_boundaries(eqs)
    numeric = symeom.critical_speed(eqs.compile(), low=1.0, high=100.0)
    assert exact.kind == numeric.kind == "divergence"
    assert exact.critical_speed_m_s == pytest.approx(numeric.speed_m_s, abs=1e-5)
    # a_0(u) is det K(u) up to the leading coefficient of det M
    u = exact.speed
    K = eqs.K.xreplace({p.symbol: sp.nsimplify(p.default, rational=True)
                        for p in eqs.parameters if p.name != "u"})
    detK = sp.lambdify(u, K.det())
    assert abs(detK(exact.critical_speed_m_s)) < 1e-6 * abs(detK(1.0))
    assert np.isfinite(exact.critical_speed_m_s)


def test_maximum_safe_speed_falls_as_wing_sensitivity_rises():
    """Thesis 6.1: "for any choice of wing sensitivity a maximum safe speed exists; as
    wing sensitivity increased, the maximum safe speed decreased" (both conventions).

    Sensitivity l_BC / (l_AB l_DE) = (0.046 - voff) / 0.01 rad/m with hoff = 0.1.
    Each critical speed is checked to be a divergence, i.e. a root of det K(u).
    """
    voff = np.linspace(0.0, 0.04, 5)
    for convention in ("eom", "consistent"):
        eqs = symeom.derive(half_car_wings(preset="C", symbolic=("u", "voff_f", "voff_r")),
                            convention=convention)
        curve = symeom.analysis.critical_speed_curve(eqs.compile(), voff_f=voff, voff_r=voff)
        assert np.all(np.isfinite(curve.speed_m_s))
        assert np.all(np.diff(curve.speed_m_s) > 0)  # less sensitive -> safer
        num = eqs.compile()
        for v, uc in zip(voff, curve.speed_m_s, strict=True):
            d0 = np.linalg.det(num.matrices(u=1.0, voff_f=v, voff_r=v).K)
            assert abs(np.linalg.det(num.matrices(u=uc, voff_f=v, voff_r=v).K)) < 1e-6 * abs(d0)
