"""eom_pkg's spring-mass-damper: the template of the example-suite tests.

Each example test checks (1) eom_pkg's roots in the ``eom`` convention
(``tests/data/eom_pkg``), (2) an independent result (here the textbook
``m s^2 + c s + k``), (3) the ``consistent`` convention, and (4) that the
all-symbolic derivation, substituted, equals the numeric one.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from eom_reference import assert_roots_match, reference_cases

import symeom
from symeom.models.eom_examples import smd as example


@pytest.mark.parametrize("case", reference_cases("smd"), ids=repr)
def test_roots_equal_eom_pkg(case):
    assert_roots_match(symeom.derive(example.smd(), convention="eom"), case)


def test_textbook_roots_and_both_conventions_agree():
    # nothing moves forward, so the conventions cannot differ
    k, m, c = 100.0, 1.0, 2.0
    want = np.sort_complex(np.roots([m, c, k]))
    for conv in ("eom", "consistent"):
        eqs = symeom.derive(example.smd(), convention=conv)
        got = np.sort_complex(eqs.compile().eigenvalues())
        np.testing.assert_allclose(got, want, rtol=1e-12)


def test_all_symbolic_equals_numeric():
    sym = symeom.derive(example.smd(symbolic="all"), convention="eom")
    num = symeom.derive(example.smd(), convention="eom")
    values = {p.symbol: p.default for p in sym.parameters}
    for name, m in sym.matrices().items():
        assert sp.simplify(m.xreplace(values) - getattr(num, name)).is_zero_matrix, name
    k, m, c = sp.symbols("k m c", real=True)
    assert sym.M == sp.Matrix([[m]]) and sym.C == sp.Matrix([[c]]) and sym.K == sp.Matrix([[k]])
