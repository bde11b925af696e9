"""Structural decisions at a generic point: ranks, pivots, independent rows.

Which constraints are independent, which coordinates can be dependent, whether
a static problem is determinate: these are questions about the *structure* of
matrices whose entries may be symbols.  They are answered at a random
*rational* point of the symbols, exactly (over the rationals) whenever the
entries evaluate to rationals there, so that the answer cannot depend on the
scale of the numbers (a 1e-10 kg mass and a 1e8 N/m spring are as safe as
ones).  Where irrational constants remain (``sqrt(2)``, ``cos(pi/10)``) the
matrix is evaluated in floating point, rows and columns are scaled to unit
size (equilibrated), and ranks use a relative singular-value tolerance.

A random point gives a wrong answer only if it happens to lie on a surface
where the generic rank drops (probability zero for a continuous draw; with
the large random denominators used here, negligible).
"""

from __future__ import annotations

import random
from collections.abc import Iterable

import numpy as np
import sympy as sp
from sympy.polys.matrices import DomainMatrix

from .memo import remember

__all__ = ["GenericMatrix", "generic_point", "generic_zero"]

RTOL = 1e-10


def generic_point(symbols: Iterable[sp.Symbol], seed: int = 20190101) -> dict:
    """Random rationals in about [0.7, 1.3] for the symbols, the same for the same names.

    Symbols declared negative get the negated value, so the point respects
    the sign assumptions of the model.
    """
    out = {}
    for s in sorted(symbols, key=lambda s: s.name):
        value = _SYMBOL_VALUES.get((s, seed))
        if value is None:
            rng = random.Random(f"{seed}:{s.name}")
            value = sp.Rational(rng.randint(7_000_001, 13_000_000), 10_000_019)
            value = remember(_SYMBOL_VALUES, (s, seed), -value if s.is_negative else value)
        out[s] = value
    return out


#: (symbol, seed) -> its generic value; expression -> its value at the default point
_SYMBOL_VALUES: dict = {}
_VALUES: dict = {}


def _generic_value(e: sp.Expr) -> sp.Expr:
    """``e`` at the default generic point (the value of a symbol depends only on its
    name and sign, so each expression's value is remembered; a bounded memo)."""
    v = _VALUES.get(e)
    if v is None:
        symbols = e.free_symbols
        v = remember(_VALUES, e, e.xreplace(generic_point(symbols)) if symbols else e)
    return v


def _floats_of(vals: list) -> list[float]:
    """The values as floats (30 digits, then rounded), each distinct irrational one
    evaluated once (a constraint Jacobian repeats a few hinge-axis radicals, and the
    same Jacobian is tested with many candidate rows)."""
    out = []
    for v in vals:
        if v.is_Rational:
            out.append(float(v))
            continue
        x = _FLOATS.get(v)
        if x is None:
            x = remember(_FLOATS, v, complex(sp.N(v, 30)).real)
        out.append(x)
    return out


#: irrational value -> its float (a bounded memo)
_FLOATS: dict = {}


class GenericMatrix:
    """A matrix evaluated at a generic point, exactly where possible.

    Parameters
    ----------
    m : sympy.Matrix
    point : dict, optional
        Values of the symbols (default: :func:`generic_point` of the matrix's own).
    """

    def __init__(self, m: sp.Matrix, point: dict | None = None):
        self.shape = m.shape
        if point is None:
            vals = [e if e.is_Number else _generic_value(e) for e in m]
        else:
            vals = [e.xreplace(point) if e.free_symbols else e for e in m]
        if all(v.is_Rational for v in vals):
            self.exact = DomainMatrix([[sp.QQ(int(v.p), int(v.q))
                                        for v in vals[i * m.cols:(i + 1) * m.cols]]
                                       for i in range(m.rows)], m.shape, sp.QQ)
            self.numeric = None
        else:
            self.exact = None
            a = np.array(_floats_of(vals), dtype=float)
            self.numeric = a.reshape(m.shape) if m.rows and m.cols else np.zeros(m.shape)

    # ------------------------------------------------------------ helpers
    def _equilibrated(self, a: np.ndarray) -> np.ndarray:
        a = a.copy()
        for axis in (1, 0):
            scale = np.abs(a).max(axis=axis, keepdims=True)
            scale[scale == 0] = 1.0
            a = a / scale
        return a

    @staticmethod
    def _rank_float(a: np.ndarray) -> int:
        if a.size == 0:
            return 0
        s = np.linalg.svd(a, compute_uv=False)
        return int(np.sum(s > RTOL * max(s[0], 1e-300))) if s[0] > 0 else 0

    # ------------------------------------------------------------ queries
    def rank(self) -> int:
        """Generic rank."""
        if 0 in self.shape:
            return 0
        if self.exact is not None:
            return self.exact.rank()
        return self._rank_float(self._equilibrated(self._floats()))

    def pivot_columns(self, order: list[int]) -> list[int]:
        """Columns taken greedily in ``order`` whenever they raise the rank of those taken."""
        if 0 in self.shape:
            return []
        if self.exact is not None:
            perm = self.exact.extract(list(range(self.shape[0])), list(order))
            _, pivots = perm.rref()
            return [order[k] for k in pivots]
        a = self._equilibrated(self._floats())
        # One pass of Gram-Schmidt (twice, for orthogonality) instead of a singular value
        # decomposition per candidate: a column raises the rank when its part outside the
        # span of those taken exceeds the rank tolerance, RTOL times the largest singular
        # value (of the whole matrix: an upper bound of every submatrix's).
        top = np.linalg.norm(a, 2) if a.size else 0.0
        if top == 0:
            return []
        tol = RTOL * top
        basis = np.zeros((self.shape[0], 0))
        chosen: list[int] = []
        for j in order:
            r = a[:, j].copy()
            for _ in range(2):
                r -= basis @ (basis.T @ r)
            norm = np.linalg.norm(r)
            if norm > tol:
                chosen.append(j)
                basis = np.column_stack([basis, r / norm])
                if len(chosen) == self.shape[0]:
                    break
        return chosen

    def independent_rows(self) -> tuple[list[int], list[int]]:
        """Rows split into a maximal independent set (first come, first kept) and the rest."""
        t = GenericMatrix.__new__(GenericMatrix)
        t.shape = (self.shape[1], self.shape[0])
        t.exact = self.exact.transpose() if self.exact is not None else None
        t.numeric = self.numeric.T if self.numeric is not None else None
        keep = t.pivot_columns(list(range(self.shape[0])))
        return keep, [i for i in range(self.shape[0]) if i not in keep]

    def values(self) -> np.ndarray:
        """The matrix as floats."""
        if self.exact is not None:
            return np.array(self.exact.to_Matrix(), dtype=float).reshape(self.shape)
        return self._floats()

    def _floats(self) -> np.ndarray:
        """The float entries of a matrix that is not held exactly."""
        if self.numeric is None:
            raise RuntimeError("a GenericMatrix holds either exact or float entries")
        return self.numeric

    def is_zero(self) -> bool:
        """All entries zero at the point (exactly, or to rounding)."""
        if self.exact is not None:
            return self.exact.is_zero_matrix
        return not np.any(self.numeric)


def generic_zero(m: sp.Matrix, point: dict | None = None) -> bool:
    """Whether every entry vanishes at a generic point: exactly where the entries evaluate
    to rationals, else to rounding relative to the size of each entry's terms."""
    if point is None:
        point = generic_point(m.free_symbols)
    for e in m:
        if e == 0:
            continue
        v = e.xreplace(point) if e.free_symbols else e
        if v.is_Rational:
            if v != 0:
                return False
            continue
        terms = sp.Add.make_args(sp.expand(v))
        size = sum(abs(complex(sp.N(t, 30))) for t in terms)
        if abs(complex(sp.N(v, 30))) > 1e-12 * max(size, 1e-300):
            return False
    return True
