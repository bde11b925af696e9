"""The exact core's fast paths against SymPy's own arithmetic.

* :mod:`symeom.symbolic.fractions` (sums and products over factored denominators,
  no gcd per operation) against ``sympy.cancel`` of the same expressions: the
  same rational function, and reduced (numerator and denominator coprime, so
  ``cancel`` leaves it as it is);
* :func:`~symeom.symbolic.linalg.solve_sparse` (block by block) against
  ``Matrix.LUsolve`` of the whole system;
* the printed result of a derivation step is the same for every hash seed (the
  generators are ordered by ``default_sort_key``, not by set order).
"""

from __future__ import annotations

import os
import subprocess
import sys

import sympy as sp

from symeom.symbolic.blocks import canonical_sum
from symeom.symbolic.fraction_matrix import FracMatrix
from symeom.symbolic.fractions import FactoredField, exact_quotient
from symeom.symbolic.linalg import product, solve_sparse

a, b, c, h, lam = sp.symbols("a b c h lam", positive=True)


def _same(x: sp.Expr, y: sp.Expr) -> bool:
    return sp.cancel(sp.together(x - y)) == 0


def test_sum_is_reduced_and_equal_to_cancel():
    d = a * sp.cos(lam) + b  # a lever arm: the determinant of a constraint map
    terms = [a ** 2 / d ** 2, -b * a / d, (a * b * sp.cos(lam) + b ** 2) / d ** 2 * a,
             sp.sqrt(h ** 2 + 1) / (d * (c + 1)), 3 * c / (c + 1)]
    got = canonical_sum(terms)
    want = sp.cancel(sp.Add(*terms))
    assert _same(got, want)
    num, den = sp.fraction(sp.together(got))
    # reduced: no common factor left between numerator and denominator
    assert sp.gcd(sp.expand(num), sp.expand(den)).is_number


def test_cancellation_of_a_determinant_power():
    """(a d^2 + b d) / d^3 with d irreducible is (a d + b) / d^2: the factor found once."""
    d = a * sp.sin(lam) + b * c + 1
    expr = sp.expand(a * d ** 2 + b * d) / sp.expand(d ** 3)
    got = canonical_sum([expr])
    num, den = sp.fraction(got)
    assert sp.expand(den - sp.expand(d ** 2)) == 0 or sp.expand(den + sp.expand(d ** 2)) == 0
    assert _same(got, (a * d + b) / d ** 2)


def test_products_equal_sympy_matrix_products():
    d = a * sp.cos(lam) + h
    T = sp.Matrix([[1, 0], [-a / d, b / d], [sp.sqrt(2) * c, 1 / (c + 1)]])
    M = sp.diag(a, b, c)
    got = product(T.T, M, T)
    want = (T.T * M * T).applyfunc(sp.cancel)
    assert all(_same(g, w) for g, w in zip(got, want, strict=True))
    f = FactoredField(list(T) + list(M))
    t, m = FracMatrix.from_matrix(f, T), FracMatrix.from_matrix(f, M)
    again = (t.transpose() * m * t + (-(t.transpose() * m * t))).to_Matrix()
    assert again == sp.zeros(2, 2)


def test_exact_quotient():
    from flint import fmpq, fmpq_mpoly_ctx

    x, y, z = fmpq_mpoly_ctx.get(("x", "y", "z"), "lex").gens()
    f = x * y - 3 * z + 1
    g = x ** 3 + y * z ** 2 - fmpq(1, 2)
    assert exact_quotient(f * g, f) == g
    assert exact_quotient(f * g * f, f) == f * g
    assert exact_quotient(f * g + 1, f) is None
    assert exact_quotient(g, f) is None


def test_solve_sparse_equals_dense_solve():
    """Two decoupled blocks (two corners of a car) and a coupled right-hand side."""
    A = sp.Matrix([[a, 1, 0, 0], [1, b, 0, 0], [0, 0, c, sp.sqrt(3)], [0, 0, 2, h]])
    B = sp.Matrix([[1, a], [0, 1], [h, 0], [0, 0]])
    P = sp.Matrix([[0, 0, 1, 0], [1, 0, 0, 0], [0, 0, 0, 1], [0, 1, 0, 0]])
    got = solve_sparse(P * A * P.T, P * B)  # permuted, so the blocks are interleaved
    want = (P * A * P.T).LUsolve(P * B)
    assert all(_same(g, w) for g, w in zip(got, want, strict=True))


def test_result_does_not_depend_on_the_hash_seed():
    """This process's (random or given) seed against a fresh process with another."""
    code = ("import sympy as sp\n"
            "from symeom.symbolic.blocks import canonical_sum\n"
            "a, b, lam = sp.symbols('a b lam')\n"
            "d = a*sp.cos(lam) + b*sp.sin(lam) + sp.sqrt(a**2 + 1)\n"
            "print(sp.srepr(canonical_sum([a/d, b**2/d**2, sp.sqrt(2)*b/(a + sp.pi)])))\n")
    here = {}
    exec(code.replace("print(", "here['out'] = ("), {"here": here})
    seed = "1" if os.environ.get("PYTHONHASHSEED") == "0" else "0"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={**os.environ, "PYTHONHASHSEED": seed}, check=True)
    assert run.stdout.strip() == here["out"]


def test_expressions_built_as_sympy_builds_them():
    """The shortcut that turns a polynomial back into an expression (sorted terms,
    ``_from_args``) gives the very expression ``Add(*[Mul(c, *powers)])`` does: equal,
    same tree, same hash (else sums of such entries would not cancel); atoms whose
    powers SymPy rewrites (``Abs(x)**2`` of a real x, ``exp``) take SymPy's way."""
    from sympy.polys.polyutils import expr_from_dict

    x = sp.Symbol("x", real=True)
    cases = [
        [a, b, sp.sin(lam), sp.cos(lam), sp.pi],
        [x, sp.Abs(x), c],
        [a, sp.exp(b), sp.E],
    ]
    for atoms in cases:
        rng = __import__("random").Random(len(atoms))
        terms = []
        for _ in range(12):
            coeff = sp.Rational(rng.randint(-9, 9) or 1, rng.randint(1, 4))
            terms.append(coeff * sp.Mul(*[g ** rng.randint(0, 3) for g in atoms]))
        expr = sp.Add(*terms) + 7
        f = FactoredField([expr])
        got = f.to_expr(f.convert(expr))
        p = f.convert(expr).num
        num, den = f.reduced(f.convert(expr))
        want = expr_from_dict({m: sp.Rational(int(c.p), int(c.q)) for m, c in num.terms()},
                              *f.atoms) / int(den.leading_coefficient())
        assert got == want and sp.srepr(got) == sp.srepr(want) and hash(got) == hash(want)
        assert sp.expand(got - expr) == 0 and not p.is_zero()
