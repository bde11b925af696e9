"""eom_pkg's ex_7: a torsion pendulum.

Checks: eom_pkg's roots and dc gain; the textbook ``omega = sqrt(k / I)`` and
static gain ``1 / k``; both conventions (nothing moves); the all-symbolic
derivation (``M = I``, ``K = k`` exactly).
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from eom_checks import (
    assert_conventions_equal,
    assert_dc_gain_matches,
    assert_symbolic_equals_numeric,
    roots_of,
)
from eom_reference import assert_roots_match, reference_cases

import symeom
from symeom.models.eom_examples import ex_7 as example


@pytest.fixture(scope="module")
def eqs():
    return symeom.derive(example.ex_7(), convention="eom")


@pytest.mark.parametrize("case", reference_cases("ex_7"), ids=repr)
def test_roots_equal_eom_pkg(eqs, case):
    assert_roots_match(eqs, case)


def test_dc_gain_equals_eom_pkg(eqs):
    assert_dc_gain_matches(eqs, "ex_7")


def test_textbook_and_both_conventions(eqs):
    w = np.sqrt(100.0 / 2.0)
    np.testing.assert_allclose(roots_of(eqs), [-1j * w, 1j * w], atol=1e-12)
    np.testing.assert_allclose(symeom.dc_gain(eqs.compile()), [[1 / 100.0]], rtol=1e-12)
    assert_conventions_equal(eqs, symeom.derive(example.ex_7(), convention="consistent"))


def test_all_symbolic_equals_numeric(eqs):
    sym = symeom.derive(example.ex_7(symbolic="all"), convention="eom")
    assert_symbolic_equals_numeric(sym, eqs)
    I, k = sp.symbols("I k", real=True)
    assert sym.M == sp.Matrix([[I]]) and sym.K == sp.Matrix([[k]])
