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
irreducible), the same rational function as the field's.  Generators are the
expressions' symbols and their non-polynomial atoms (``sqrt(h**2 + 1)``,
``sin(lam)``) as in :func:`symeom.symbolic.linalg.field_of`, always in the
same order (:func:`sympy.default_sort_key`), so nothing depends on the hash
seed.  Floats and atoms that are not such generators are refused
(:class:`Unsupported`); the callers then use SymPy's field.
"""

from __future__ import annotations

from collections.abc import Iterable

import sympy as sp
from sympy.core.sorting import default_sort_key
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyElement, PolyRing

__all__ = ["FactoredField", "Frac", "FracMatrix", "Unsupported", "generators", "is_reduced"]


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
        pows |= {p for p in e.atoms(sp.Pow) if not p.exp.is_Integer}
        funcs |= e.atoms(sp.Function, sp.NumberSymbol)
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


class Frac:
    """``num / prod(factor_i ** k_i)``; ``den`` maps factor indices to exponents."""

    __slots__ = ("field", "num", "den")

    def __init__(self, field: FactoredField, num: PolyElement, den: dict[int, int]):
        self.field, self.num, self.den = field, num, den

    def __bool__(self) -> bool:
        return bool(self.num)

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
        num = self.field.power_product(self.den) * self.field.ring.ground_new(QQ.one / coeff)
        return Frac(self.field, num, factors)

    def __pow__(self, n: int) -> Frac:
        if n < 0:
            return self.inverse() ** (-n)
        return Frac(self.field, self.num ** n, {i: k * n for i, k in self.den.items()})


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
            symbols |= e.free_symbols
        gens = sorted(symbols, key=default_sort_key) + list(self.back)
        # the atoms in place of their generators, for turning results back into expressions
        self.atoms = [self.back.get(g, g) for g in gens]
        self.roots = any(a.is_Pow for a in self.back.values())
        self.ring = PolyRing(gens, QQ) if gens else PolyRing([sp.Dummy("one")], QQ)
        self.index = {g: i for i, g in enumerate(gens)}
        self.factors: list[PolyElement] = []
        self._factor_id: dict = {}
        self._factored: dict = {}
        self._powers: dict = {}
        self._memo: dict = {}

    # ------------------------------------------------------------ conversion
    def convert(self, e: sp.Expr) -> Frac:
        """``e`` as a :class:`Frac`."""
        return self._convert(e)

    def _convert(self, e: sp.Expr) -> Frac:
        hit = self._memo.get(e)
        if hit is not None:
            return hit
        ring = self.ring
        out: Frac | None
        if e.is_Rational:
            out = Frac(self, ring.ground_new(QQ(int(e.p), int(e.q))), {})
        elif e in self.index:
            out = Frac(self, ring.gens[self.index[e]], {})
        elif e in self.subs:
            out = self._convert(self.subs[e])
        elif e.is_Add:
            out = self._sum([self._convert(a) for a in e.args])
        elif e.is_Mul:
            out = self._monomial(e)
            if out is None:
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

    def _monomial(self, e: sp.Expr) -> Frac | None:
        """A product of a rational and powers of generators, built directly (or None)."""
        expv = [0] * self.ring.ngens
        coeff = QQ.one
        for a in e.args:
            if a.is_Rational:
                coeff = coeff * QQ(int(a.p), int(a.q))
                continue
            base, n = (a.base, a.exp) if a.is_Pow else (a, sp.S.One)
            i = self.index.get(base)
            if i is None or not n.is_Integer or n < 0:
                return None
            expv[i] += int(n)
        return Frac(self, self.ring.from_dict({tuple(expv): coeff}), {})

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
                if len(_FACTORED) > 20_000:
                    _FACTORED.clear()
                _FACTORED[base] = [(self.factors[i].as_expr(*self.atoms), k)
                                   for i, k in found.items()]
            return Frac(self, self.ring.ground_new(QQ.one / coeff), found)
        den: dict[int, int] = {}
        lc = QQ.one  # the leading coefficient of a product is the product of theirs
        for f_expr, k in hit:
            f = _normalised(self._convert(f_expr).num)
            i = self._register(f)
            den[i] = den.get(i, 0) + k
            lc = lc * f.LC ** k
        return Frac(self, self.ring.ground_new(lc / x.num.LC), den)

    def _register(self, f: PolyElement) -> int:
        """Index of the normalised irreducible factor ``f`` (added if new)."""
        fkey = tuple(sorted(f.items()))
        i = self._factor_id.get(fkey)
        if i is None:
            i = self._factor_id[fkey] = len(self.factors)
            self.factors.append(f)
        return i

    def _sum(self, terms: list[Frac]) -> Frac:
        """Sum over the least common denominator, numerators added in one pass."""
        den: dict[int, int] = {}
        for t in terms:
            for i, k in t.den.items():
                if k > den.get(i, 0):
                    den[i] = k
        acc: dict = {}
        zero = self.ring.domain.zero
        for t in terms:
            for m, c in self.lift(t.num, t.den, den).items():
                v = acc.get(m, zero) + c
                if v:
                    acc[m] = v
                else:
                    acc.pop(m, None)
        return Frac(self, self.ring.from_dict(acc) if acc else self.ring.zero, den)

    def sum(self, terms: list[Frac]) -> Frac:
        return self._sum(terms) if terms else Frac(self, self.ring.zero, {})

    # ------------------------------------------------------------ factors
    def factor(self, p: PolyElement) -> tuple:
        """``(c, {factor index: exponent})`` with ``p = c * prod(factor ** exponent)``."""
        key = tuple(sorted(p.items()))
        hit = self._factored.get(key)
        if hit is not None:
            return hit
        if not p:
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
        _, parts = rest.factor_list() if rest.degrees() != (0,) * self.ring.ngens \
            else (None, [])
        den: dict[int, int] = {}
        prod = self.ring.one
        for f, k in known + list(parts):
            f = _normalised(f)
            i = self._register(f)
            den[i] = den.get(i, 0) + k
            prod = prod * f ** k
        out = (p.LC / prod.LC, den)
        self._factored[key] = out
        return out

    def _power(self, i: int, k: int) -> PolyElement:
        hit = self._powers.get((i, k))
        if hit is None:
            hit = self._powers[(i, k)] = self.factors[i] ** k
        return hit

    def power_product(self, den: dict[int, int]) -> PolyElement:
        out = self.ring.one
        for i, k in sorted(den.items()):
            if k:
                out = out * self._power(i, k)
        return out

    def lift(self, num: PolyElement, den: dict[int, int], target: dict[int, int]) -> PolyElement:
        """``num`` over ``den`` rewritten over the multiple ``target`` of ``den``."""
        for i, k in sorted(target.items()):
            extra = k - den.get(i, 0)
            if extra:
                num = num * self._power(i, extra)
        return num

    # ------------------------------------------------------------ back to SymPy
    def reduced(self, x: Frac) -> tuple[PolyElement, PolyElement]:
        """Numerator and denominator with the common factors divided out, both with
        integer coefficients and no common content, the denominator's leading
        coefficient positive."""
        num = x.num
        if not num:
            return self.ring.zero, self.ring.one
        den = dict(x.den)
        for i in sorted(den):
            f = self.factors[i]
            while den[i]:
                q = exact_quotient(num, f)
                if q is None:
                    break
                num, den[i] = q, den[i] - 1
        d = self.power_product(den)
        cn, num = num.clear_denoms()
        cd, d = d.clear_denoms()
        # num/d as given = (num' / cn) / (d' / cd) = (cd * num') / (cn * d')
        num, d = num * self.ring.domain.convert(cd), d * self.ring.domain.convert(cn)
        g = QQ.gcd(_content(num), _content(d))
        if g != 1:
            num, d = num.quo_ground(g), d.quo_ground(g)
        if d.LC < 0:
            num, d = -num, -d
        return num, d

    def to_expr(self, x: Frac) -> sp.Expr:
        num, den = self.reduced(x)
        if not self.index:
            return num.as_expr()
        a = self.atoms
        out = num.as_expr(*a) if den == self.ring.one else num.as_expr(*a) / den.as_expr(*a)
        if len(_REDUCED) > 100_000:
            _REDUCED.clear()
        _REDUCED[out] = True
        return out


#: results of :meth:`FactoredField.to_expr`, already reduced (a bounded memo)
_REDUCED: dict = {}
#: polynomial expression -> (content, [(irreducible factor, exponent)]) (a bounded memo)
_FACTORED: dict = {}


def is_reduced(e: sp.Expr) -> bool:
    """Whether ``e`` came out of :meth:`FactoredField.to_expr` (so reducing it again
    would give it back)."""
    return e in _REDUCED


def exact_quotient(p: PolyElement, f: PolyElement) -> PolyElement | None:
    """``p / f`` if ``f`` divides ``p`` exactly, else None.

    Division with a heap of the remainder's monomials (largest first, lexicographic
    order), so each step finds the leading term in logarithmic time where SymPy's
    ``div`` searches the whole remainder; ``f`` is a small irreducible factor here.
    """
    import heapq

    if not p:
        return p
    if any(a < b for a, b in zip(p.degrees(), f.degrees(), strict=True)):
        return None
    if p.ring.order.alias != "lex":
        q, r = p.div(f)
        return None if r else q
    lm_f, lc_f = f.LM, f.LC
    rest_f = [(m, c) for m, c in f.items() if m != lm_f]
    r = dict(p)
    heap = [tuple(-a for a in m) for m in r]
    heapq.heapify(heap)
    quotient: dict = {}
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        m = tuple(-a for a in pop(heap))
        c = r.pop(m, None)
        if not c:
            continue
        shift = tuple(a - b for a, b in zip(m, lm_f, strict=True))
        if min(shift) < 0:
            return None
        t = c / lc_f
        quotient[shift] = t
        for mf, cf in rest_f:
            mm = tuple(a + b for a, b in zip(shift, mf, strict=True))
            v = r.get(mm)
            if v is None:
                r[mm] = -t * cf
                push(heap, tuple(-a for a in mm))
            else:
                v = v - t * cf
                if v:
                    r[mm] = v
                else:
                    del r[mm]
    return p.ring.from_dict(quotient)


def _content(p: PolyElement) -> object:
    g = QQ.zero
    for c in p.values():
        g = QQ.gcd(g, c)
    return g


def _normalised(f: PolyElement) -> PolyElement:
    """``f`` primitive with integer coefficients and a positive leading coefficient."""
    _, f = f.clear_denoms()
    c = _content(f)
    if c != 1:
        f = f.quo_ground(c)
    return -f if f.LC < 0 else f


class FracMatrix:
    """A sparse matrix of :class:`Frac` (rows of ``{column: entry}``), for products."""

    __slots__ = ("field", "shape", "rows")

    def __init__(self, field: FactoredField, shape: tuple[int, int], rows: dict):
        self.field, self.shape, self.rows = field, shape, rows

    @classmethod
    def from_matrix(cls, field: FactoredField, m: sp.Matrix) -> FracMatrix:
        rows: dict = {}
        for (i, j), e in m.todok().items():
            if e != 0:
                rows.setdefault(i, {})[j] = field.convert(e)
        return cls(field, m.shape, rows)

    def __mul__(self, other: FracMatrix) -> FracMatrix:
        if self.shape[1] != other.shape[0]:
            raise ValueError("matrix shapes do not match")
        out: dict = {}
        for i, row in self.rows.items():
            terms: dict = {}
            for k, a in row.items():
                for j, b in other.rows.get(k, {}).items():
                    terms.setdefault(j, []).append(a * b)
            entries = {j: self.field.sum(ts) for j, ts in terms.items()}
            entries = {j: x for j, x in entries.items() if x}
            if entries:
                out[i] = entries
        return FracMatrix(self.field, (self.shape[0], other.shape[1]), out)

    def __add__(self, other: FracMatrix) -> FracMatrix:
        if self.shape != other.shape:
            raise ValueError("matrix shapes do not match")
        out = {i: dict(r) for i, r in self.rows.items()}
        for i, row in other.rows.items():
            mine = out.setdefault(i, {})
            for j, b in row.items():
                x = mine[j] + b if j in mine else b
                if x:
                    mine[j] = x
                else:
                    mine.pop(j, None)
        return FracMatrix(self.field, self.shape, {i: r for i, r in out.items() if r})

    def __neg__(self) -> FracMatrix:
        return FracMatrix(self.field, self.shape,
                          {i: {j: -x for j, x in r.items()} for i, r in self.rows.items()})

    def transpose(self) -> FracMatrix:
        out: dict = {}
        for i, row in self.rows.items():
            for j, x in row.items():
                out.setdefault(j, {})[i] = x
        return FracMatrix(self.field, (self.shape[1], self.shape[0]), out)

    def to_Matrix(self) -> sp.Matrix:
        out = sp.zeros(*self.shape)
        for i, row in self.rows.items():
            for j, x in row.items():
                out[i, j] = self.field.to_expr(x)
        return out
