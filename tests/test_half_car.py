"""The thesis half car (Table 4.1) against Tables B.1-B.4, in both conventions."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import symeom
from helpers import assert_printed, eigen_quantities, numeric_state_matrix
from symeom.models.half_car import half_car
from symeom.models.half_car_wings import half_car_wings

# Thesis Appendix B, typed from the tables: (real, imag, realhz, imaghz) and
# (nfreq, zeta, tau, lambda).
TABLE_B1 = [
    ("-12.24", "81.17", "-1.95", "12.92"),
    ("-12.24", "-81.17", "-1.95", "-12.92"),
    ("-10.08", "81.14", "-1.6", "12.91"),
    ("-10.08", "-81.14", "-1.6", "-12.91"),
    ("-0.71", "8.25", "-0.11", "1.31"),
    ("-0.71", "-8.25", "-0.11", "-1.31"),
    ("-0.36", "4.89", "-5.68×10^{-2}", "0.78"),
    ("-0.36", "-4.89", "-5.68×10^{-2}", "-0.78"),
]
TABLE_B2 = [
    ("13.06", "0.15", "8.17×10^{-2}", "7.74×10^{-2}"),
    ("13.06", "0.15", "8.17×10^{-2}", "7.74×10^{-2}"),
    ("13.01", "0.12", "9.93×10^{-2}", "7.74×10^{-2}"),
    ("13.01", "0.12", "9.93×10^{-2}", "7.74×10^{-2}"),
    ("1.32", "8.6×10^{-2}", "1.4", "0.76"),
    ("1.32", "8.6×10^{-2}", "1.4", "0.76"),
    ("0.78", "7.29×10^{-2}", "2.8", "1.29"),
    ("0.78", "7.29×10^{-2}", "2.8", "1.29"),
]
TABLE_B3 = [
    ("-9.59", "79.49", "-1.53", "12.65"),
    ("-9.59", "-79.49", "-1.53", "-12.65"),
    ("-11.74", "79.82", "-1.87", "12.7"),
    ("-11.74", "-79.82", "-1.87", "-12.7"),
    ("-0.88", "6.22", "-0.14", "0.99"),
    ("-0.88", "-6.22", "-0.14", "-0.99"),
    ("-0.19", "0", "-3.05×10^{-2}", "0"),
    ("-0.64", "0", "-0.1", "0"),
]
TABLE_B4 = [
    ("12.74", "0.12", "0.1", "7.9×10^{-2}"),
    ("12.74", "0.12", "0.1", "7.9×10^{-2}"),
    ("12.84", "0.15", "8.52×10^{-2}", "7.87×10^{-2}"),
    ("12.84", "0.15", "8.52×10^{-2}", "7.87×10^{-2}"),
    ("1", "0.14", "1.13", "1.01"),
    ("1", "0.14", "1.13", "1.01"),
    (None, None, "5.23", None),
    (None, None, "1.56", None),
]


def check_tables(eigenvalues: np.ndarray, table_eig, table_analysis) -> None:
    """Match each printed row to the nearest computed root and compare every column."""
    remaining = list(eigenvalues)
    for row, ana in zip(table_eig, table_analysis, strict=True):
        ref = complex(float(row[0]), float(row[1]))
        k = int(np.argmin([abs(z - ref) for z in remaining]))
        s = remaining.pop(k)
        assert_printed(s.real, row[0], "real")
        assert_printed(s.imag, row[1], "imag")
        assert_printed(s.real / (2 * np.pi), row[2], "realhz")
        assert_printed(s.imag / (2 * np.pi), row[3], "imaghz")
        q = eigen_quantities(s)
        for key, text in zip(("nfreq", "zeta", "tau", "lambda"), ana, strict=True):
            if text is None:
                assert np.isnan(q[key]), (key, s)
            else:
                assert_printed(q[key], text, key)


def eigs(eqs, **values):
    return np.linalg.eigvals(numeric_state_matrix(eqs, values))


def test_baseline_eom_convention_reproduces_tables_b1_b2():
    eqs = symeom.derive(half_car(), convention="eom")
    assert eqs.coordinates == ["chassis_z", "chassis_pitch", "front_unsprung_z",
                               "rear_unsprung_z"]
    check_tables(eigs(eqs, u=50), TABLE_B1, TABLE_B2)


def test_baseline_consistent_convention_is_independent_of_speed():
    eqs = symeom.derive(half_car(), convention="consistent")
    u = sp.Symbol("u", real=True)
    assert all(u not in m.free_symbols for m in eqs.matrices().values())
    # and it equals the EoM result in the limit u -> 0 (where the artefact vanishes)
    eom = symeom.derive(half_car(), convention="eom")
    e0 = np.sort_complex(eigs(eom, u=0))
    assert np.allclose(np.sort_complex(eigs(eqs)), e0, rtol=1e-10)


def test_symbolic_result_at_numbers_equals_numeric_derivation():
    sym = symeom.derive(half_car(symbolic="all"), convention="eom")
    num = symeom.derive(half_car(symbolic=(), u=50), convention="eom")
    values = {p.symbol: p.default for p in sym.parameters}
    for name, m in sym.matrices().items():
        a = np.array(m.xreplace(values).evalf(30), dtype=float)
        b = np.array(getattr(num, name).evalf(30), dtype=float)
        assert np.allclose(a, b, rtol=1e-9, atol=1e-9 * max(1, np.abs(b).max())), name


def test_wings_configuration_c_eom_reproduces_tables_b3_b4():
    eqs = symeom.derive(half_car_wings(preset="C"), convention="eom")
    check_tables(eigs(eqs, u=50), TABLE_B3, TABLE_B4)


def test_wings_symbolic_in_linkage_equals_numeric():
    sym = symeom.derive(half_car_wings(preset="C", symbolic=("u", "hoff", "voff_f", "voff_r")),
                        convention="eom")
    num = symeom.derive(half_car_wings(preset="C", symbolic=(), u=50), convention="eom")
    values = {p.symbol: p.default for p in sym.parameters}
    for name in ("M", "C", "K", "F", "Cq", "Cv"):
        a = np.array(getattr(sym, name).xreplace(values).evalf(30), dtype=float)
        b = np.array(getattr(num, name).evalf(30), dtype=float)
        assert np.allclose(a, b, rtol=1e-9, atol=1e-9 * max(1, np.abs(b).max())), name


def test_wing_sensitivity_is_linkage_ratio():
    """Thesis eq. 5.3: d alpha / d x = l_BC / (l_AB l_DE), from the derived outputs.

    The front wing angle output (deg, relative to the chassis) in the static
    limit is a function of position only (Cq); suspension compression at the
    front axle is x = z_unsprung - (z_chassis - a theta).  Expected row:
    (180/pi) ratio [-1, a, 1, 0] (a compression tilts the wing, sign by the
    side of the bell crank hinge) with l_AB = hoff, l_BC = 0.046 - voff_f,
    l_DE = 0.1.
    """
    eqs = symeom.derive(half_car_wings(symbolic=("hoff", "voff_f", "voff_r", "a", "b", "u")))
    hoff, voff_f, voff_r, a = (sp.Symbol(n, real=True) for n in ("hoff", "voff_f", "voff_r", "a"))
    row = eqs.Cq[eqs.outputs.index("front_wing_angle"), :]
    ratio_f = (sp.Rational(46, 1000) - voff_f) / (hoff * sp.Rational(1, 10))
    travel = sp.Matrix([[-1, a, 1, 0]])
    sign = sp.sign(sp.simplify(row[2] / ratio_f).subs({hoff: 1}))
    assert sp.simplify(row - sign * 180 / sp.pi * ratio_f * travel) == sp.zeros(1, 4)
    row_r = eqs.Cq[eqs.outputs.index("rear_wing_angle"), :]
    ratio_r = (sp.Rational(46, 1000) - voff_r) / (hoff * sp.Rational(1, 10))
    b = sp.Symbol("b", real=True)
    travel_r = sp.Matrix([[-1, -b, 0, 1]])
    assert sp.simplify(row_r[3] ** 2 - (180 / sp.pi * ratio_r) ** 2) == 0
    assert sp.simplify(row_r - row_r[3] * travel_r) == sp.zeros(1, 4)


@pytest.mark.parametrize("convention", ["eom", "consistent"])
def test_wings_fully_symbolic_in_table_4_1(convention):
    names = ("u", "a", "b", "m", "I", "kf", "kr", "cf", "cr", "kt", "muf", "mur", "mbc", "hoff",
             "voff_f", "voff_r", "span", "chord")
    eqs = symeom.derive(half_car_wings(preset="C", symbolic=names), convention=convention)
    num = symeom.derive(half_car_wings(preset="C", symbolic=(), u=50), convention=convention)
    values = {p.symbol: p.default for p in eqs.parameters}
    ev = np.sort_complex(eigs(eqs, **{s.name: v for s, v in values.items()}))
    assert np.allclose(ev, np.sort_complex(eigs(num)), rtol=1e-9)
