"""Exact linear algebra on symbolic matrices, over small rational-function fields.

Everything symbolic in symeom is solved and multiplied here, with SymPy's
``DomainMatrix`` over the field of rational functions of *the entries' own*
symbols: exact, sparse, and far faster than ``Matrix.inv`` or expression
arithmetic.  The callers keep the matrices small (one item, one body, one
kinematic group at a time), so each field has few generators.

Non-polynomial atoms (``sqrt(h**2 - h + 1)`` from a symbolic length,
``Abs(...)``, ``sin(lam)``) become generators of their own: SymPy would
otherwise fall back to its expression domain, which simplifies after every
operation and is orders of magnitude slower.  Treating such an atom as an
independent generator ignores its algebraic relations (``g**2 = h**2 - h +
1``), which is harmless here: results are exact rational functions of the
atoms, every decision about singularity is made numerically at a generic point
with the true values (:mod:`.generic`), and SymPy folds ``sqrt(p)**2`` back to
``p`` when the result is turned into expressions.
"""

from __future__ import annotations

from collections.abc import Iterable

import sympy as sp
from sympy.polys.constructor import construct_domain
from sympy.polys.domains.domain import Domain
from sympy.polys.matrices import DomainMatrix

from .fraction_matrix import FracMatrix
from .fractions import FactoredField, Unsupported, generators

__all__ = [
    "Field", "UnionFind", "field_of", "product",
    "solve_blockwise",
    "solve_exact", "solve_sparse",
]


def field_of(exprs: list, field: bool | None = None) -> tuple:
    """``(K, elements, back)``: the field of the expressions' symbols and atoms, the
    expressions as its elements, and the map from generators back to atoms.

    ``x**(p/q)`` becomes ``g**p`` with the generator ``g = x**(1/q)`` (``sqrt(2)``
    included); other non-polynomial atoms (``sin(lam)``, ``Abs(h)``, ``x**y``,
    ``pi``) are generators.
    """
    subs, back = generators(exprs)
    if subs:
        exprs = [e.xreplace(subs) for e in exprs]
    # by default a polynomial ring where no entry has a symbolic denominator (products
    # there need no gcd), else the field of fractions
    if field is None:
        field = any(not sp.fraction(e)[1].is_number for e in exprs)
    K, elems = construct_domain(exprs, field=field)
    if not field and not K.is_Ring:
        K, elems = construct_domain(exprs, field=True)
    return K, elems, back


def _to_expr(K: Domain, x: object, back: dict) -> sp.Expr:
    e = K.to_sympy(x)
    return e.xreplace(back) if back else e


def _domain_matrices(mats: list[sp.Matrix], field: bool | None = None
                     ) -> tuple[Domain, list[DomainMatrix], dict]:
    elems = [e for m in mats for e in m]
    K, conv, back = field_of(elems, field) if elems else (sp.QQ, [], {})
    out, k = [], 0
    for m in mats:
        if not (m.rows and m.cols):
            out.append(DomainMatrix.zeros(m.shape, K).to_sparse())
            continue
        rows = [conv[k + i * m.cols : k + (i + 1) * m.cols] for i in range(m.rows)]
        out.append(DomainMatrix(rows, m.shape, K).to_sparse())
        k += m.rows * m.cols
    return K, out, back


def _to_Matrix(dm: DomainMatrix, K: Domain, back: dict) -> sp.Matrix:
    out = sp.zeros(*dm.shape)
    for (i, j), x in dm.to_dok().items():
        out[i, j] = _to_expr(K, x, back)
    return out


class Field:
    """Several small matrices converted once into one field, to be multiplied there.

    Converting an expression into a field element costs more than most
    products in the field, so the matrices an item or a body needs are
    converted together, once; ``dms`` are their ``DomainMatrix`` forms and
    :meth:`matrix` turns a result back into a ``sympy.Matrix``.
    """

    def __init__(self, *mats: sp.Matrix):
        if all(e.is_Rational for m in mats for e in m):
            self.K = sp.QQ
            self.back: dict = {}
            self.dms = [DomainMatrix.from_Matrix(m).convert_to(sp.QQ).to_sparse()
                        if m.rows and m.cols else DomainMatrix.zeros(m.shape, sp.QQ)
                        for m in mats]
            return
        self.K = None
        try:  # factored denominators: products with no gcd (see .fractions)
            self.fractions = FactoredField(e for m in mats for e in m)
            self.dms = [FracMatrix.from_matrix(self.fractions, m) for m in mats]
            return
        except Unsupported:
            pass
        self.K, self.dms, self.back = _domain_matrices(list(mats))

    def matrix(self, dm: DomainMatrix | FracMatrix) -> sp.Matrix:
        if isinstance(dm, FracMatrix):
            return dm.to_Matrix()
        return _to_Matrix(dm, self.K, self.back)


def solve_exact(A: sp.Matrix, B: sp.Matrix) -> sp.Matrix:
    """Solve ``A X = B`` exactly (A square and non-singular).

    Raises
    ------
    ZeroDivisionError
        If A is singular.
    """
    if A.shape[0] == 0:
        return sp.zeros(0, B.shape[1])
    if B.shape[1] == 0:
        return sp.zeros(A.shape[1], 0)
    if A.shape[0] != A.shape[1]:
        raise ValueError("solve_exact needs a square matrix")
    try:  # factored denominators, FLINT polynomials (see .fractions)
        f = FactoredField(list(A) + list(B))
    except Unsupported:
        K, (dA, dB), back = _domain_matrices([A, B], field=True)
        return _to_Matrix(dA.lu_solve(dB), K, back)
    return _eliminate(f, A, B).to_Matrix()


def _eliminate(f: FactoredField, A: sp.Matrix, B: sp.Matrix) -> FracMatrix:
    """``A^-1 B`` by Gauss-Jordan elimination over ``f``, sparse rows of ``[A | B]``.

    The pivot of each column is the candidate with the shortest numerator (ties: the
    first row), so the factors that the pivots' inverses bring in stay small; after each
    step the denominator factors that divide an entry's numerator are divided out.
    """
    n, m = A.shape[0], B.shape[1]
    rows: list[dict] = []
    for i in range(n):
        row = {j: f.convert(A[i, j]) for j in range(n) if A[i, j] != 0}
        row.update({n + k: f.convert(B[i, k]) for k in range(m) if B[i, k] != 0})
        rows.append({j: x for j, x in row.items() if x})
    for c in range(n):
        cands = [r for r in range(c, n) if c in rows[r]]
        if not cands:
            raise ZeroDivisionError("matrix is singular")
        p = min(cands, key=lambda r: (len(rows[r][c].num), r))
        rows[c], rows[p] = rows[p], rows[c]
        inv = rows[c][c].inverse()
        pivot = {j: f.cancel(x * inv) for j, x in rows[c].items() if j != c}
        rows[c] = pivot
        for r in range(n):
            a = rows[r].pop(c, None) if r != c else None
            if a is None:
                continue
            row = rows[r]
            for j, x in pivot.items():
                y = -(a * x)
                y = f.cancel(row[j] + y) if j in row else f.cancel(y)
                if y:
                    row[j] = y
                else:
                    row.pop(j, None)
    out = {i: {j - n: x for j, x in row.items() if j >= n} for i, row in enumerate(rows)}
    return FracMatrix(f, (n, m), {i: r for i, r in out.items() if r})


def solve_sparse(A: sp.Matrix, B: sp.Matrix) -> sp.Matrix:
    """Solve ``A X = B`` exactly, one independent block of ``A`` at a time.

    The rows and columns of a sparse ``A`` (a constraint Jacobian: each body's
    rows touch few others) fall apart into blocks coupled by no entry (connected
    parts of its row-column graph); a non-singular ``A`` has square blocks, each
    solved on its own (dense elimination over a block's own small field, and
    only for the columns of ``B`` that its rows touch), so a full car's four
    corners cost four small solves instead of one large one.  Same result as
    :func:`solve_exact`.

    Raises
    ------
    ZeroDivisionError
        If A is singular.
    """
    m, n = A.shape
    if m != n:
        raise ValueError("solve_sparse needs a square matrix")
    X = sp.zeros(n, B.cols)
    if not (n and B.cols):
        return X
    parts = UnionFind(m + n)
    for (i, j) in A.todok():
        parts.join((i, m + j))
    for members in parts.classes().values():
        rows = [k for k in members if k < m]
        cols = [k - m for k in members if k >= m]
        if len(rows) != len(cols):
            raise ZeroDivisionError("matrix is singular")
        rhs_cols = sorted({j for i in rows for j in range(B.cols) if B[i, j] != 0})
        if not rhs_cols:
            continue
        X_b = solve_exact(A.extract(rows, cols), B.extract(rows, rhs_cols))
        for a, i in enumerate(cols):
            for b, j in enumerate(rhs_cols):
                X[i, j] = X_b[a, b]
    return X


def product(*mats: sp.Matrix) -> sp.Matrix:
    """Exact product of a chain of matrices, computed sparsely.

    Rational matrices are multiplied over the rationals; anything else in the
    rational-function field of the few symbols (and function atoms such as
    ``sin(lam)``) of these matrices, so every entry comes out canonical (a
    reduced fraction of expanded polynomials) instead of as a growing tree.
    """
    shape = (mats[0].shape[0], mats[-1].shape[1])
    if any(m.shape[0] == 0 or m.shape[1] == 0 for m in mats):
        return sp.zeros(*shape)
    if all(e.is_Rational for m in mats for e in m):
        out = DomainMatrix.from_Matrix(mats[0]).convert_to(sp.QQ).to_sparse()
        for m in mats[1:]:
            out = out * DomainMatrix.from_Matrix(m).convert_to(sp.QQ).to_sparse()
        return out.to_Matrix()
    f = Field(*mats)
    out = f.dms[0]
    for d in f.dms[1:]:
        out = out * d
    return f.matrix(out)


class UnionFind:
    """Union-find over ``0 .. n-1``; each class is represented by its smallest member."""

    def __init__(self, n: int):
        self.parent = list(range(n))

    def find(self, i: int) -> int:
        while self.parent[i] != i:
            self.parent[i] = self.parent[self.parent[i]]
            i = self.parent[i]
        return i

    def join(self, items: Iterable[int]) -> None:
        """Put all of ``items`` in one class."""
        items = list(items)
        for a in items[1:]:
            ra, rb = self.find(items[0]), self.find(a)
            if ra != rb:
                self.parent[max(ra, rb)] = min(ra, rb)

    def classes(self) -> dict[int, list[int]]:
        """Representative -> members (ascending), in ascending order of representatives."""
        out: dict[int, list[int]] = {}
        for i in range(len(self.parent)):
            out.setdefault(self.find(i), []).append(i)
        return out


def diagonal_blocks(M: sp.Matrix) -> list[list[int]]:
    """Index sets of the diagonal blocks of ``M``: connected groups of its non-zero pattern."""
    n = M.rows
    groups = UnionFind(n)
    for i in range(n):
        for j in range(n):
            if i != j and (M[i, j] != 0 or M[j, i] != 0):
                groups.join((i, j))
    return list(groups.classes().values())


def solve_blockwise(M: sp.Matrix, B: sp.Matrix) -> sp.Matrix:
    """Solve ``M X = B`` block by block over the diagonal blocks of ``M``.

    A mass matrix is usually block diagonal (each kinematic group, each
    decoupled body), so each block is solved in the small field of its own
    entries and its rows of ``B``.
    """
    X = sp.zeros(M.rows, B.cols)
    cols = list(range(B.cols))
    for idx in diagonal_blocks(M):
        X_b = solve_exact(M.extract(idx, idx), B.extract(idx, cols))
        for k, i in enumerate(idx):
            X[i, :] = X_b[k, :]
    return X
