"""Polynomials back into SymPy expressions, as SymPy itself would build them.

``Add(*[Mul(c, *powers)])`` flattens every term generically (numbers folded,
powers of a base merged, arguments sorted), which is most of the time spent in
turning a large result back into expressions.  Where the atoms are symbols or
functions other than ``exp`` nothing is left to fold or merge, so the factors
and terms are only sorted, with SymPy's own key, and the tree is made with
``_from_args``: the very expression the constructors give (same arguments, same
order, same hash).  Other atoms (radicals, ``exp``, a power SymPy rewrites such as
``Abs(x)**2`` of a real ``x``) take SymPy's way.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import sympy as sp
from flint import fmpq
from sympy.polys.polyutils import expr_from_dict

try:  # SymPy's own argument order (private: where a release moves it, SymPy's way only)
    from sympy.core.basic import _args_sortkey
except ImportError:  # pragma: no cover - depends on the SymPy release
    _args_sortkey = None

__all__ = ["ExprBuilder", "to_sympy"]


def to_sympy(c: fmpq) -> sp.Rational:
    """A FLINT rational as a SymPy one."""
    return sp.Integer(int(c.p)) if c.q == 1 else sp.Rational(int(c.p), int(c.q))


class ExprBuilder:
    """Expressions of polynomials in ``atoms`` (one per generator, in order).

    Parameters
    ----------
    atoms : sequence of sympy.Expr
    roots : bool
        Whether some atom is a power (a radical): then always SymPy's way.
    """

    def __init__(self, atoms: Sequence[sp.Expr], roots: bool):
        self.atoms = list(atoms)
        self.plain = _args_sortkey is not None and not roots and not any(
            isinstance(a, sp.exp) or a is sp.E for a in self.atoms)
        self._powers: dict = {}

    def build(self, terms: Iterable[tuple[tuple[int, ...], fmpq]]) -> sp.Expr:
        """The sum of ``coefficient * prod(atom_i ** exponent_i)`` over ``terms``."""
        terms = list(terms)
        if not self.plain:
            return self._sympy_way(terms)
        args = []
        const = None
        for m, c in terms:
            coeff = to_sympy(c)
            factors = [self._power(i, k) for i, k in enumerate(m) if k]
            if not factors:
                const = coeff
                continue
            if any(f is None for f in factors):
                return self._sympy_way(terms)
            if len(factors) > 1:
                factors.sort(key=_args_sortkey)
            if coeff is not sp.S.One:
                factors.insert(0, coeff)
            args.append(sp.Mul._from_args(factors, True) if len(factors) > 1 else factors[0])
        args.sort(key=_args_sortkey)
        if const is not None:
            args.insert(0, const)
        if not args:
            return sp.S.Zero
        return sp.Add._from_args(args, True) if len(args) > 1 else args[0]

    def _sympy_way(self, terms: list) -> sp.Expr:
        return expr_from_dict({m: to_sympy(c) for m, c in terms}, *self.atoms)

    def _power(self, i: int, k: int) -> sp.Expr | None:
        """``atom_i ** k`` where SymPy keeps it a power of the atom, else None."""
        key = (i, k)
        hit = self._powers.get(key, False)
        if hit is False:
            a = self.atoms[i]
            hit = a if k == 1 else sp.Pow(a, k)
            if k != 1 and not (hit.is_Pow and hit.base == a and hit.exp == k):
                hit = None
            self._powers[key] = hit
        return hit
