"""Exact rational functions with factored denominators: sums and products with no gcd.

SymPy's field of fractions cancels after every addition and multiplication,
and a multivariate gcd of large numerators costs seconds (a fully symbolic
bicycle in its default coordinates: minutes, and the time depended on the hash
seed through the order of the generators).  In the derivation the
denominators come from very few places (a kinematic group's constraint map
divides by one small determinant, a nonholonomic solve by another), so here a
denominator is kept as a product of powers of irreducible factors, each found
once by factoring a (small) denominator polynomial:

* a product multiplies the numerators and adds the exponents;
* a sum brings the terms to the least common denominator, which is the
  maximum of the exponents (no gcd), and adds the numerators;
* only when a result is turned back into an expression are the factors that
  divide the numerator divided out, by exact division.

The result is a reduced fraction of expanded polynomials (the factors are
irreducible), the same rational function as the field's.  The polynomials are
FLINT's (``python-flint``'s ``fmpq_mpoly``, in C): products, exact divisions
and factorizations there cost a small fraction of SymPy's pure-Python ring,
which was most of a large model's derivation time.  Generators are the
expressions' symbols and their non-polynomial atoms (``sqrt(h**2 + 1)``,
``sin(lam)``) as in :func:`symeom.symbolic.linalg.field_of`, always in the
same order (:func:`sympy.default_sort_key`), so nothing depends on the hash
seed.  Floats and atoms that are not such generators are refused
(:class:`Unsupported`); the callers then use SymPy's field.
"""

from __future__ import annotations

from collections.abc import Iterable

import sympy as sp
from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpz
from flint.utils.flint_exceptions import DomainError
from sympy.core.sorting import default_sort_key

from .memo import remember
from .poly_expr import ExprBuilder, to_sympy

__all__ = ["FactoredField", "Frac", "Unsupported", "generators", "is_reduced"]


class Unsupported(Exception):
    """An expression this representation does not take (floats, unknown atoms)."""


def generators(exprs: Iterable[sp.Expr]) -> tuple[dict, dict]:
    """``(subs, back)``: non-polynomial atoms -> powers of new generators, and back.

    ``x**(p/q)`` becomes ``g**p`` with ``g = x**(1/q)``; other non-integer powers,
    functions and constants such as ``pi`` become generators.  Atoms are numbered in
    :func:`sympy.default_sort_key` order, so the result does not depend on the hash seed.
    """
    pows: set = set()
    funcs: set = set()
    for e in exprs:
        if e.is_Rational or e.is_Symbol:
            continue
        p, f, _ = _atoms_of(e)
        pows |= p
        funcs |= f
    gens: dict = {}
    subs: dict = {}
    for pw in sorted(pows, key=default_sort_key):
        if pw.exp.is_Rational:
            root = pw.base ** sp.Rational(1, pw.exp.q)
            if root not in gens:
                gens[root] = sp.Dummy(f"g{len(gens)}")
            subs[pw] = gens[root] ** pw.exp.p
        else:
            if pw not in gens:
                gens[pw] = sp.Dummy(f"g{len(gens)}")
            subs[pw] = gens[pw]
    for f in sorted(funcs, key=default_sort_key):
        if f not in subs:
            if f not in gens:
                gens[f] = sp.Dummy(f"g{len(gens)}")
            subs[f] = gens[f]
    return subs, {d: a for a, d in gens.items()}


def _atoms_of(e: sp.Expr) -> tuple[frozenset, frozenset, frozenset]:
    """``e``'s non-integer powers, functions and constants (``pi``), and free symbols,
    in one walk of its tree (the same entries recur in many fields: a bounded memo)."""
    hit = _ATOMS.get(e)
    if hit is not None:
        return hit
    pows, funcs, symbols = set(), set(), set()
    bound = False
    for node in sp.preorder_traversal(e):
        if node.is_Symbol:
            symbols.add(node)
        elif node.is_Pow:
            if not node.exp.is_Integer:
                pows.add(node)
        elif isinstance(node, sp.Function | sp.NumberSymbol):
            funcs.add(node)
        elif getattr(node, "bound_symbols", None):
            bound = True
    if bound:  # an integral or a lambda (never in the derivation): the symbols the slow way
        symbols = set(e.free_symbols)
    return remember(_ATOMS, e, (frozenset(pows), frozenset(funcs), frozenset(symbols)))


#: expression -> (non-integer powers, functions and constants, free symbols)
_ATOMS: dict = {}


class Frac:
    """``num / prod(factor_i ** k_i)``; ``den`` maps factor indices to exponents."""

    __slots__ = ("field", "num", "den")

    def __init__(self, field: FactoredField, num: fmpq_mpoly, den: dict[int, int]):
        self.field, self.num, self.den = field, num, den

    def __bool__(self) -> bool:
        return not self.num.is_zero()

    def __neg__(self) -> Frac:
        return Frac(self.field, -self.num, self.den)

    def __mul__(self, other: Frac) -> Frac:
        if not self.den:
            return Frac(self.field, self.num * other.num, other.den)
        if not other.den:
            return Frac(self.field, self.num * other.num, self.den)
        den = dict(self.den)
        for i, k in other.den.items():
            den[i] = den.get(i, 0) + k
        return Frac(self.field, self.num * other.num, den)

    def __add__(self, other: Frac) -> Frac:
        if self.den == other.den:
            return Frac(self.field, self.num + other.num, self.den)
        den = dict(self.den)
        for i, k in other.den.items():
            if k > den.get(i, 0):
                den[i] = k
        lift = self.field.lift
        return Frac(self.field, lift(self.num, self.den, den) + lift(other.num, other.den, den),
                    den)

    def inverse(self) -> Frac:
        """``1 / self`` (the numerator is factored into new denominator factors)."""
        coeff, factors = self.field.factor(self.num)
        num = self.field.power_product(self.den) * (1 / coeff)
        return Frac(self.field, num, factors)

    def __pow__(self, n: int) -> Frac:
        if n < 0:
            return self.inverse() ** (-n)
        return Frac(self.field, self.num ** n, {i: k * n for i, k in self.den.items()})


def _key(p: fmpq_mpoly) -> tuple:
    """A hashable key of a polynomial (its terms, in the ring's order)."""
    return tuple(p.terms())


class FactoredField:
    """Rational functions of the given expressions' symbols and atoms (see the module).

    Parameters
    ----------
    exprs : iterable of sympy.Expr
        Every expression to be converted (it fixes the generators).

    Raises
    ------
    Unsupported
        For floats and atoms that are neither symbols nor generators.
    """

    def __init__(self, exprs: Iterable[sp.Expr]):
        exprs = list(exprs)
        if any(e.has(sp.Float) for e in exprs):
            raise Unsupported("floats")
        self.subs, self.back = generators(exprs)
        symbols: set = set()
        for e in exprs:
            if e.is_Symbol:
                symbols.add(e)
            elif not e.is_Rational:
                symbols |= _atoms_of(e)[2]
        gens = sorted(symbols, key=default_sort_key) + list(self.back)
        # the atoms in place of their generators, for turning results back into expressions
        self.atoms = [self.back.get(g, g) for g in gens]
        self.roots = any(a.is_Pow for a in self.back.values())
        # generators x0 > x1 > ... in lexicographic order, as SymPy's ring of ``gens``
        self.ring = fmpq_mpoly_ctx.get(tuple(f"x{i}" for i in range(max(len(gens), 1))), "lex")
        self.ngens = self.ring.nvars()
        self.gens = self.ring.gens()
        self.zero = self.ring.from_dict({})
        self.one = self.ring.constant(1)
        self.index = {g: i for i, g in enumerate(gens)}
        self.factors: list[fmpq_mpoly] = []
        self._factor_id: dict = {}
        self._factored: dict = {}
        self._powers: dict = {}
        self._memo: dict = {}
        self._builder = ExprBuilder(self.atoms, self.roots)

    # ------------------------------------------------------------ conversion
    def convert(self, e: sp.Expr) -> Frac:
        """``e`` as a :class:`Frac`."""
        return self._convert(e)

    def _convert(self, e: sp.Expr) -> Frac:
        hit = self._memo.get(e)
        if hit is not None:
            return hit
        out: Frac | None
        if e.is_Rational:
            out = Frac(self, self.ring.constant(fmpq(int(e.p), int(e.q))), {})
        elif e in self.index:
            out = Frac(self, self.gens[self.index[e]], {})
        elif e in self.subs:
            out = self._convert(self.subs[e])
        elif e.is_Add:
            out = self._add(e)
        elif e.is_Mul:
            term = self._monomial(e)
            if term is not None:
                out = Frac(self, self.ring.from_dict({term[0]: term[1]}), {})
            else:
                parts = [self._convert(a) for a in e.args]
                out = parts[0]
                for p in parts[1:]:
                    out = out * p
        elif e.is_Pow and e.exp.is_Integer:
            if e.exp < 0:
                out = self._reciprocal(e.base) ** int(-e.exp)
            else:
                out = self._convert(e.base) ** int(e.exp)
        else:
            raise Unsupported(f"atom {e}")
        assert out is not None
        self._memo[e] = out
        return out

    def _monomial(self, e: sp.Expr) -> tuple | None:
        """``(exponents, coefficient)`` of a rational times powers of generators (or None)."""
        index = self.index
        if e.is_Rational:
            return (0,) * self.ngens, fmpq(int(e.p), int(e.q))
        args = e.args if e.is_Mul else (e,)
        expv = [0] * self.ngens
        coeff = fmpq(1)
        for a in args:
            if a.is_Rational:
                coeff = coeff * fmpq(int(a.p), int(a.q))
                continue
            base, n = (a.base, a.exp) if a.is_Pow else (a, sp.S.One)
            i = index.get(base)
            if i is None and base in self.subs:  # an atom: a power of its generator
                g = self.subs[base]
                g, k = (g.base, g.exp) if g.is_Pow else (g, sp.S.One)
                i, n = index.get(g), n * k
            if i is None or not n.is_Integer or n < 0:
                return None
            expv[i] += int(n)
        return tuple(expv), coeff

    def _add(self, e: sp.Expr) -> Frac:
        """A sum: its polynomial monomials gathered into one polynomial, the rest converted."""
        terms: dict = {}
        rest = []
        for a in e.args:
            m = self._monomial(a) if a not in self._memo else None
            if m is None:
                rest.append(self._convert(a))
            else:
                terms[m[0]] = terms.get(m[0], 0) + m[1]
        terms = {m: c for m, c in terms.items() if c}
        if terms:
            rest.append(Frac(self, self.ring.from_dict(terms), {}))
        return self._sum(rest)

    def _reciprocal(self, base: sp.Expr) -> Frac:
        """``1 / base``, with the factorization of a polynomial ``base`` remembered
        across fields (the same determinant recurs in every item of a group)."""
        x = self._convert(base)
        if x.den:
            return x.inverse()
        # (not with radicals: SymPy folds sqrt(p)**2 into p in the remembered factors)
        hit = None if self.roots else _FACTORED.get(base)
        if hit is None:
            coeff, found = self.factor(x.num)
            if not self.roots:
                remember(_FACTORED, base, [(self._as_expr(self.factors[i]), k)
                                           for i, k in found.items()], limit=20_000)
            return Frac(self, self.ring.constant(1 / coeff), found)
        den: dict[int, int] = {}
        lc = fmpq(1)  # the leading coefficient of a product is the product of theirs
        for f_expr, k in hit:
            f = _normalised(self._convert(f_expr).num)
            i = self._register(f)
            den[i] = den.get(i, 0) + k
            lc = lc * f.leading_coefficient() ** k
        return Frac(self, self.ring.constant(lc / x.num.leading_coefficient()), den)

    def _register(self, f: fmpq_mpoly) -> int:
        """Index of the normalised irreducible factor ``f`` (added if new)."""
        fkey = _key(f)
        i = self._factor_id.get(fkey)
        if i is None:
            i = self._factor_id[fkey] = len(self.factors)
            self.factors.append(f)
        return i

    def _sum(self, terms: list[Frac]) -> Frac:
        """Sum over the least common denominator."""
        if len(terms) == 1:
            return terms[0]
        den: dict[int, int] = {}
        for t in terms:
            for i, k in t.den.items():
                if k > den.get(i, 0):
                    den[i] = k
        acc = self.ring.from_dict({})
        for t in terms:
            acc.iadd(self.lift(t.num, t.den, den))
        return Frac(self, acc, den)

    def sum(self, terms: list[Frac]) -> Frac:
        return self._sum(terms) if terms else Frac(self, self.zero, {})

    # ------------------------------------------------------------ factors
    def factor(self, p: fmpq_mpoly) -> tuple:
        """``(c, {factor index: exponent})`` with ``p = c * prod(factor ** exponent)``."""
        key = _key(p)
        hit = self._factored.get(key)
        if hit is not None:
            return hit
        if p.is_zero():
            raise ZeroDivisionError("division by zero")
        # divide out the factors already known (a power of a constraint determinant,
        # expanded), then factor only what is left
        known: list = []
        rest = p
        for f in self.factors:
            while True:
                q = exact_quotient(rest, f)
                if q is None:
                    break
                rest = q
                known.append((f, 1))
        parts = [] if rest.is_constant() else rest.factor()[1]
        den: dict[int, int] = {}
        prod = self.one
        for f, k in known + list(parts):
            f = _normalised(f)
            i = self._register(f)
            den[i] = den.get(i, 0) + int(k)
            prod = prod * f ** int(k)
        out = (p.leading_coefficient() / prod.leading_coefficient(), den)
        self._factored[key] = out
        return out

    def _power(self, i: int, k: int) -> fmpq_mpoly:
        hit = self._powers.get((i, k))
        if hit is None:
            hit = self._powers[(i, k)] = self.factors[i] ** k
        return hit

    def power_product(self, den: dict[int, int]) -> fmpq_mpoly:
        out = self.one
        for i, k in sorted(den.items()):
            if k:
                out = out * self._power(i, k)
        return out

    def lift(self, num: fmpq_mpoly, den: dict[int, int], target: dict[int, int]
             ) -> fmpq_mpoly:
        """``num`` over ``den`` rewritten over the multiple ``target`` of ``den``."""
        for i, k in sorted(target.items()):
            extra = k - den.get(i, 0)
            if extra:
                num = num * self._power(i, extra)
        return num

    def cancel(self, x: Frac) -> Frac:
        """``x`` with the denominator's factors that divide the numerator divided out."""
        num = x.num
        if not x.den or num.is_zero():
            return x if x.den or not num.is_zero() else Frac(self, num, {})
        den = dict(x.den)
        for i in sorted(den):
            f = self.factors[i]
            while den[i]:
                q = exact_quotient(num, f)
                if q is None:
                    break
                num, den[i] = q, den[i] - 1
        return Frac(self, num, {i: k for i, k in den.items() if k})

    # ------------------------------------------------------------ back to SymPy
    def reduced(self, x: Frac) -> tuple[fmpq_mpoly, fmpq_mpoly]:
        """Numerator and denominator with the common factors divided out, both with
        integer coefficients and no common content, the denominator's leading
        coefficient positive."""
        if x.num.is_zero():
            return self.zero, self.one
        x = self.cancel(x)
        num = x.num
        d = self.power_product(x.den)
        # the one rational scale that makes both integer with no common content
        scale = _primitive_scale(num.coeffs() + d.coeffs())
        if d.leading_coefficient() < 0:
            scale = -scale
        return num * scale, d * scale

    def _as_expr(self, p: fmpq_mpoly) -> sp.Expr:
        """``p`` as a SymPy expression in the atoms (see :func:`.poly_expr.as_expr`)."""
        return self._builder.build(p.terms()) if not p.is_zero() else sp.S.Zero

    def to_expr(self, x: Frac) -> sp.Expr:
        num, den = self.reduced(x)
        if not self.index:
            return sp.S.Zero if num.is_zero() else \
                to_sympy(num.leading_coefficient() / den.leading_coefficient())
        out = self._as_expr(num) if den == self.one else self._as_expr(num) / self._as_expr(den)
        remember(_REDUCED, out, True, limit=100_000)
        return out


#: results of :meth:`FactoredField.to_expr`, already reduced (a bounded memo)
_REDUCED: dict = {}
#: polynomial expression -> (content, [(irreducible factor, exponent)]) (a bounded memo)
_FACTORED: dict = {}


def is_reduced(e: sp.Expr) -> bool:
    """Whether ``e`` came out of :meth:`FactoredField.to_expr` (so reducing it again
    would give it back)."""
    return e in _REDUCED


def exact_quotient(p: fmpq_mpoly, f: fmpq_mpoly) -> fmpq_mpoly | None:
    """``p / f`` if ``f`` divides ``p`` exactly, else None (FLINT's exact division)."""
    if p.is_zero():
        return p
    try:
        return p / f
    except DomainError:
        return None


def _primitive_scale(coeffs: list[fmpq]) -> fmpq:
    """The positive rational that makes the rationals ``coeffs`` integers with no common
    factor (the lcm of their denominators over the gcd of the numerators it gives)."""
    lcm = fmpz(1)
    for c in coeffs:
        lcm = lcm.lcm(c.q)
    g = fmpz(0)
    for c in coeffs:
        g = g.gcd(c.p * (lcm // c.q))
    return fmpq(lcm, g)


def _normalised(f: fmpq_mpoly) -> fmpq_mpoly:
    """``f`` primitive with integer coefficients and a positive leading coefficient."""
    f = f * _primitive_scale(f.coeffs())
    return -f if f.leading_coefficient() < 0 else f
