"""Sparse block algebra for the reduction: small dense blocks, scattered sums.

An item touches two or three bodies, and after the constraints are eliminated
each body's motion depends on the few independent coordinates of its own
kinematic group.  So every product the derivation needs is a product of small
dense blocks (an item's rows times the bodies' maps to the coordinates), and
every reduced matrix is a sum of such blocks scattered into place.  Doing the
algebra that way, instead of with whole ``6N x 6N`` matrices over one field of
all the model's symbols, keeps the cost proportional to the size of the model.

Entries are plain SymPy expressions; a final :func:`canonical` per entry puts each
in a canonical, compact form over its own few symbols.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass

import sympy as sp

from .fractions import FactoredField, Unsupported, is_reduced
from .linalg import field_of, product

__all__ = ["Accumulator", "ReducedRows", "canonical", "canonical_sum", "padded_maps"]


@dataclass
class ReducedRows:
    """Rows in the independent coordinates: ``mat`` over the coordinates ``cols``."""

    cols: tuple[int, ...]
    mat: sp.Matrix

    @property
    def nrows(self) -> int:
        return self.mat.rows

    def scaled(self, factor: sp.Expr) -> ReducedRows:
        return ReducedRows(self.cols, self.mat * factor)

    def dense(self, ncols: int) -> sp.Matrix:
        """As ``nrows x ncols`` (zeros elsewhere)."""
        out = sp.zeros(self.mat.rows, ncols)
        for k, c in enumerate(self.cols):
            out[:, c] = self.mat[:, k]
        return out

    @staticmethod
    def combine(parts: list[ReducedRows], nrows: int) -> ReducedRows:
        """Sum of row blocks over the union of their coordinates."""
        cols = sorted({c for p in parts for c in p.cols})
        where = {c: k for k, c in enumerate(cols)}
        terms: dict[tuple[int, int], list] = defaultdict(list)
        for p in parts:
            for k, c in enumerate(p.cols):
                for i in range(nrows):
                    e = p.mat[i, k]
                    if e != 0:
                        terms[(i, where[c])].append(e)
        mat = sp.zeros(nrows, len(cols))
        for (i, j), ts in terms.items():
            mat[i, j] = sp.Add(*ts)
        return ReducedRows(tuple(cols), mat)


def padded_maps(maps: list[ReducedRows], bodies: Iterable[int]) -> tuple[tuple[int, ...], dict]:
    """The bodies' maps to ``q`` over the union of their coordinates.

    Returns the union ``cols`` and, per body, its map as ``6 x len(cols)``.
    """
    cols = tuple(sorted({c for b in bodies for c in maps[b].cols}))
    where = {c: k for k, c in enumerate(cols)}
    out = {}
    for b in bodies:
        m = sp.zeros(6, len(cols))
        for k, c in enumerate(maps[b].cols):
            m[:, where[c]] = maps[b].mat[:, k]
        out[b] = m
    return cols, out


class Accumulator:
    """A reduced matrix built as a sum of scattered blocks.

    Parameters
    ----------
    shape : (int, int)
    """

    def __init__(self, shape: tuple[int, int]):
        self.shape = shape
        self.terms: dict[tuple[int, int], list] = defaultdict(list)

    def add(self, rows: tuple[int, ...], cols: tuple[int, ...], block: sp.Matrix) -> None:
        """Add ``block`` at rows ``rows`` and columns ``cols``."""
        for i, r in enumerate(rows):
            for j, c in enumerate(cols):
                e = block[i, j]
                if e != 0:
                    self.terms[(r, c)].append(e)

    def add_congruence(self, left: ReducedRows, middle: sp.Matrix, right: ReducedRows) -> None:
        """Add ``left^T middle right``."""
        if not left.cols or not right.cols:
            return
        self.add(left.cols, right.cols, product(left.mat.T, middle, right.mat))

    def to_matrix(self, clean: bool = True) -> sp.Matrix:
        """The sum, each entry in canonical form (see :func:`canonical_sum`) when ``clean``."""
        out = sp.zeros(*self.shape)
        for (i, j), ts in self.terms.items():
            out[i, j] = canonical_sum(ts) if clean else sp.Add(*ts)
        return out


def canonical_sum(terms: list) -> sp.Expr:
    """:func:`canonical` of a sum, added up in the rational-function field of its own atoms."""
    if all(t.is_Rational for t in terms):
        return sp.Add(*terms)
    try:  # factored denominators: no gcd per addition (see .fractions)
        f = FactoredField(terms)
        return f.to_expr(f.sum([f.convert(t) for t in terms]))
    except Unsupported:
        pass
    K, elems, back = field_of(terms)
    total = K.zero
    for e in elems:
        total += e
    out = K.to_sympy(total)
    return out.xreplace(back) if back else out


def canonical(e: sp.Expr) -> sp.Expr:
    """A canonical compact form of one entry: a reduced fraction of expanded polynomials
    in the entry's own symbols and function atoms (``sin(lam)``, ``sqrt(2)``); exact
    numbers stay as they are."""
    if e.is_Rational or is_reduced(e):
        return e
    return canonical_sum([e])
