"""Exact sparse linear algebra on symbolic matrices.

Everything symbolic in symeom is solved here, with SymPy's ``DomainMatrix``
over the rational-function field of the matrix's symbols: exact, sparse, and
far faster than ``Matrix.inv``.  Rank decisions (which constraints are
independent, which coordinates can be dependent) are made numerically at a
random point, where a symbolic rank test would be unreliable and slow.
"""

from __future__ import annotations

import numpy as np
import sympy as sp
from sympy.polys.matrices import DomainMatrix

from ..parameters import numeric_point

__all__ = [
    "cancel_matrix", "choose_pivot_columns", "congruence", "independent_rows", "numeric_point",
    "numeric_rank", "product", "solve_exact", "to_numeric",
]


def _domain_pair(A: sp.Matrix, B: sp.Matrix):
    """Convert A and B to DomainMatrices over one common field."""
    dA = DomainMatrix.from_Matrix(A)
    dB = DomainMatrix.from_Matrix(B)
    K = dA.domain.unify(dB.domain)
    if not K.is_Field:
        K = K.get_field()
    return dA.convert_to(K), dB.convert_to(K)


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
    dA, dB = _domain_pair(A, B)
    X = dA.to_sparse().lu_solve(dB.to_sparse())
    return X.to_Matrix()


def cancel_matrix(m: sp.Matrix) -> sp.Matrix:
    """Put every entry of ``m`` in canonical rational form (via the field)."""
    if m.shape[0] == 0 or m.shape[1] == 0:
        return m
    return DomainMatrix.from_Matrix(m).to_field().to_Matrix()


def to_numeric(m: sp.Matrix, point: dict) -> np.ndarray:
    """Evaluate a symbolic matrix at a point to a float array."""
    if m.shape[0] == 0 or m.shape[1] == 0:
        return np.zeros(m.shape)
    if point:
        f = sp.lambdify(list(point), m, modules="numpy")
        return np.asarray(f(*point.values()), dtype=float).reshape(m.shape)
    return np.array(m.evalf(), dtype=float).reshape(m.shape)


def numeric_rank(a: np.ndarray, rtol: float = 1e-9) -> int:
    """Rank with a relative singular-value tolerance."""
    if a.size == 0:
        return 0
    s = np.linalg.svd(a, compute_uv=False)
    return int(np.sum(s > rtol * max(s[0], 1.0)))


def independent_rows(a: np.ndarray, rtol: float = 1e-9) -> tuple[list[int], list[int]]:
    """Split row indices into a maximal independent set (first come first kept) and the rest."""
    keep: list[int] = []
    drop: list[int] = []
    basis = np.zeros((0, a.shape[1]))
    scale = max(np.abs(a).max(initial=0.0), 1.0)
    for i, row in enumerate(a):
        trial = np.vstack([basis, row])
        if numeric_rank(trial, rtol) > basis.shape[0] and np.linalg.norm(row) > rtol * scale:
            basis = trial
            keep.append(i)
        else:
            drop.append(i)
    return keep, drop


def choose_pivot_columns(a: np.ndarray, order: list[int], rtol: float = 1e-9) -> list[int]:
    """Columns of ``a`` (rows independent) that form a non-singular square block.

    Columns are tried in ``order`` (most wanted as pivots first); a column is
    taken when it raises the rank of the chosen set.
    """
    chosen: list[int] = []
    r = 0
    for j in order:
        trial = chosen + [j]
        if numeric_rank(a[:, trial], rtol) > r:
            chosen = trial
            r += 1
            if r == a.shape[0]:
                break
    return chosen


def _common_domain(mats):
    from sympy.polys.constructor import construct_domain

    elems = [e for m in mats for e in m]
    if not elems:
        return None, []
    K, conv = construct_domain(elems, field=True)
    out, k = [], 0
    for m in mats:
        n = m.shape[0] * m.shape[1]
        rows = [conv[k + i * m.shape[1] : k + (i + 1) * m.shape[1]] for i in range(m.shape[0])]
        out.append(DomainMatrix(rows, m.shape, K).to_sparse())
        k += n
    return K, out


def product(*mats: sp.Matrix) -> sp.Matrix:
    """Exact product of a chain of matrices, computed sparsely over one field."""
    shape = (mats[0].shape[0], mats[-1].shape[1])
    if any(m.shape[0] == 0 or m.shape[1] == 0 for m in mats):
        return sp.zeros(*shape)
    _, dms = _common_domain(mats)
    out = dms[0]
    for d in dms[1:]:
        out = out * d
    return out.to_Matrix()


def congruence(T: sp.Matrix, X: sp.Matrix, T2: sp.Matrix | None = None) -> sp.Matrix:
    """``T^T X T2`` (T2 defaults to T), exact and sparse."""
    T2 = T if T2 is None else T2
    return product(T.T, X, T2)
