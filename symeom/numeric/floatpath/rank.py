"""Scale-aware rank decisions in floating point: independent rows, pivot columns.

The exact path decides ranks over the rationals at a generic point
(:mod:`symeom.symbolic.generic`).  With floats a zero test needs a tolerance,
and a tolerance needs a scale: a 1e-10 kg mass and a 1e8 N/m spring must be
as safe as ones.  So every matrix is *equilibrated* first (each row, then each
column, divided by its largest entry), which makes the decision independent of
the units of the rows and columns, and then a column counts as independent of
those already taken when its component orthogonal to them is larger than
``RTOL`` (1e-9) times its own length.  Rounding in the float derivation is
about 1e-15 relative, so a genuinely dependent column stays 1e6 below the
tolerance, and an independent one would have to be within 1e-9 of dependent
(an ill-conditioned mechanism at the edge of a lock) to be mistaken.

Columns are taken greedily in a given order (Gram-Schmidt, twice for
stability), the same rule as the exact path's ``rref`` pivots, so the float
path chooses the same coordinates.
"""

from __future__ import annotations

import numpy as np

__all__ = ["RTOL", "equilibrated", "independent_rows", "is_negligible", "pivot_columns", "rank"]

#: Relative size below which an equilibrated column counts as dependent.
RTOL = 1e-9


def equilibrated(a: np.ndarray) -> np.ndarray:
    """``a`` with each row, then each column, scaled to a largest entry of one."""
    a = np.array(a, dtype=float)
    for axis in (1, 0):
        scale = np.abs(a).max(axis=axis, keepdims=True) if a.size else np.ones((1, 1))
        scale[scale == 0] = 1.0
        a = a / scale
    return a


def pivot_columns(a: np.ndarray, order: list[int] | None = None) -> list[int]:
    """Columns of ``a`` taken in ``order`` whenever they are independent of those taken.

    Right-looking Gram-Schmidt: once a column is taken, every later column loses its
    component along it (one rank-one update), so the next column taken is the first
    later one whose remainder is above ``RTOL`` times its own length -- the greedy rule
    in ``len(chosen)`` array operations instead of one loop step per column.  The taken
    column is orthogonalised once more against the basis (twice is enough)."""
    a = equilibrated(a)
    m, n = a.shape
    order = list(range(n)) if order is None else list(order)
    if not order or m == 0:
        return []
    W = a[:, order]
    tol = RTOL * np.linalg.norm(W, axis=0)
    basis = np.zeros((m, min(m, len(order))))
    chosen: list[int] = []
    start = 0
    while len(chosen) < m and start < len(order):
        rest = W[:, start:]
        big = np.flatnonzero((np.linalg.norm(rest, axis=0) > tol[start:]) & (tol[start:] > 0))
        if not big.size:
            break
        k = start + int(big[0])
        q = basis[:, : len(chosen)]
        col = W[:, k] - q @ (q.T @ W[:, k])
        nr = float(np.linalg.norm(col))
        start = k + 1
        if nr <= tol[k]:
            continue
        col /= nr
        basis[:, len(chosen)] = col
        chosen.append(order[k])
        W[:, start:] -= np.outer(col, col @ W[:, start:])
    return chosen


def independent_rows(a: np.ndarray) -> tuple[list[int], list[int]]:
    """Rows split into a maximal independent set (first come, first kept) and the rest."""
    a = np.asarray(a, dtype=float)
    keep = pivot_columns(a.T)
    return keep, [i for i in range(a.shape[0]) if i not in keep]


def rank(a: np.ndarray) -> int:
    """Rank of ``a`` by the rule above."""
    a = np.asarray(a, dtype=float)
    return len(pivot_columns(a)) if a.size else 0


def is_negligible(a: np.ndarray, scale: float) -> bool:
    """Whether every entry of ``a`` is below ``1e-12 * scale`` (rounding of a zero)."""
    a = np.asarray(a, dtype=float)
    return not a.size or float(np.abs(a).max()) <= 1e-12 * max(scale, 1e-300)
