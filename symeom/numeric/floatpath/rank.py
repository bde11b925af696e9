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

Columns are taken greedily in a given order (distances from a Householder
QR in that order), the same rule as the exact path's ``rref`` pivots, so the float
path chooses the same coordinates.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg.lapack import dgeqrf as _dgeqrf

__all__ = ["RTOL", "column_norms", "equilibrated", "independent_rows", "is_negligible",
           "pivot_columns", "rank"]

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

    With the columns in that order, a Householder QR without pivoting gives, while the
    columns before ``k`` are independent, ``|R[k, k]|`` = the distance of column ``k``
    from their span.  So the columns are taken up to the first one whose distance is
    at most ``RTOL`` times its length; that one is dropped and the QR repeated on the
    columns taken and those after it (one LAPACK call per dependent column met, not a
    loop step per column)."""
    a = equilibrated(a)
    m = a.shape[0]
    pending = list(range(a.shape[1])) if order is None else list(order)
    tol = RTOL * column_norms(a)
    chosen: list[int] = []
    while pending and len(chosen) < m:
        d = np.abs(np.diagonal(_r_factor(a[:, chosen + pending])))[len(chosen):]
        bad = np.flatnonzero(d <= tol[pending[: d.size]])
        if not bad.size:
            chosen += pending[: d.size]
            break
        chosen += pending[: bad[0]]
        pending = pending[bad[0] + 1 :]
    return chosen


def column_norms(a: np.ndarray) -> np.ndarray:
    """The 2-norm of each column: ``numpy.linalg.norm(a, axis=0)``'s very sum, without its
    argument handling (a tenth of the cost on small matrices)."""
    return np.sqrt(np.add.reduce(a * a, axis=0))


def _r_factor(a: np.ndarray) -> np.ndarray:
    """``R`` of the Householder QR of ``a`` (below the diagonal: the reflectors), from
    LAPACK's ``dgeqrf`` directly: ``numpy.linalg.qr(a, mode="r")`` makes the same call
    with ten times the overhead, which the many small matrices here pay."""
    qr, _, _, info = _dgeqrf(a)
    if info != 0:
        raise np.linalg.LinAlgError(f"dgeqrf failed (info {info})")
    return qr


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
