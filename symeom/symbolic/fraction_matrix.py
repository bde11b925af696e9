"""Sparse matrices of factored-denominator fractions (:mod:`.fractions`), for products.

The products of an item's or a body's small blocks are formed here, entry by entry
over the least common denominator of each sum, and turned back into expressions
once, at the end.
"""

from __future__ import annotations

import sympy as sp

from .fractions import FactoredField

__all__ = ["FracMatrix"]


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
