"""Constraints that are independent exactly but redundant to within rounding.

Ranks are decided exactly (:mod:`.generic`), so two bearings meant to share an
axis whose direction was rounded (to 6 digits, say) are, exactly, two
independent constraints: together they lock the hinge they were meant to form,
and the model loses a degree of freedom without a word.  After the exact
decision, :func:`near_dependent_rows` looks at the singular values of the
independent rows (equilibrated, as the float rank decisions are): one below
``NEAR_RTOL`` of the largest, but not zero, marks rows that a change of the
geometry at the size of rounding would make redundant.

What is done with them is decided by the system (:func:`symeom.symbolic.reduction.partition`):
with ``redundant_constraints="least_norm"`` (the model says it means redundant
constraints) they are taken as redundant like exact ones; otherwise the
derivation is refused, naming the constraints, because the locked motion changes
every root, not just a digit.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = ["NEAR_RTOL", "NearRedundancy", "near_dependent_rows"]

#: Singular values below this fraction of the largest mark near redundancy.  Hard points
#: rounded to 1 um (0.01 mm) over bearings 0.1 m apart tilt an axis by up to 1e-5 (1e-4);
#: the most ill-conditioned model of the suite (EoM's full car with a-arms and pushrods)
#: has 3.6e-3, and a linkage within 1e-4 of a singular position has motion ratios of 1e4.
NEAR_RTOL = 1e-4


class NearRedundancy(NamedTuple):
    """Rows of a constraint Jacobian that are redundant to within ``NEAR_RTOL``.

    ``dependent``: rows that repeat earlier ones to within it (first come, first
    kept); ``involved``: every row taking part in the near dependence (the
    dependent rows and those they nearly repeat); ``ratio``: the smallest singular
    value over the largest.
    """

    dependent: list[int]
    involved: list[int]
    ratio: float


def near_dependent_rows(values: np.ndarray) -> NearRedundancy | None:
    """The near dependence of exactly independent rows (their values at the generic point
    of :class:`~symeom.symbolic.generic.GenericMatrix`), or None."""
    if 0 in values.shape or values.shape[0] > values.shape[1]:
        return None
    a = values.copy()
    for axis in (1, 0):  # equilibrated as the float rank decisions are
        scale = np.abs(a).max(axis=axis, keepdims=True)
        scale[scale == 0] = 1.0
        a = a / scale
    u, s, _ = np.linalg.svd(a, full_matrices=False)
    if not s[0] > 0:
        return None
    tol = NEAR_RTOL * s[0]
    small = s < tol
    if not small.any():
        return None
    weight = np.linalg.norm(u[:, small], axis=1)
    involved = [int(i) for i in np.flatnonzero(weight > 0.05 * weight.max())]
    # first come, first kept: a row is dependent when its part outside the span of the
    # rows kept before it is below the tolerance (Gram-Schmidt, twice for orthogonality)
    basis = np.zeros((a.shape[1], 0))
    dependent = []
    for i in range(a.shape[0]):
        r = a[i].copy()
        for _ in range(2):
            r -= basis @ (basis.T @ r)
        norm = np.linalg.norm(r)
        if norm > tol:
            basis = np.column_stack([basis, r / norm])
        else:
            dependent.append(i)
    for i in reversed(involved):  # a dependence spread over many rows: blame the last ones
        if len(dependent) >= int(small.sum()):
            break
        if i not in dependent:
            dependent.append(i)
    return NearRedundancy(dependent, involved, float(s[-1] / s[0]))
