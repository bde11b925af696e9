"""Constraints that are independent exactly but redundant to within rounding.

Ranks are decided exactly (:mod:`.generic`), so two bearings meant to share an
axis whose direction was rounded (to 6 digits, say) are, exactly, two
independent constraints: together they lock the hinge they were meant to form,
and the model loses a degree of freedom without a word.  After the exact
decision, :func:`near_dependent_rows` looks at the singular values of the
independent rows (scaled by kind of coordinate and by row): one below
``NEAR_RTOL`` of the largest, but not zero, marks rows that a change of the
geometry at the size of rounding would make redundant.

What is done with them is decided by the system (:func:`symeom.symbolic.reduction.partition`):
with ``redundant_constraints="least_norm"`` (the model says it means redundant
constraints) they are taken as redundant like exact ones; otherwise the
derivation is refused, naming the constraints, because the locked motion changes
every root, not just a digit.

Velocity (nonholonomic) constraints -- knife edges, tyres that cannot slip
sideways -- obey the same rule (:func:`velocity_near_redundancy`): their rows
over the body coordinates, together with the independent holonomic rows they
act beside, are examined the same way, so that two knife edges at one point
whose directions differ by a rounding, or a knife edge nearly along a guide,
are refused with the same message; a velocity row carries no reaction, so
under ``"least_norm"`` a nearly repeated one is left out.
"""

from __future__ import annotations

import warnings
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from ..errors import ModelWarning, RedundantConstraintError
from .generic import GenericMatrix

if TYPE_CHECKING:
    from .assembly import Assembly

__all__ = ["NEAR_RTOL", "NearRedundancy", "exact_velocity_rows", "near_dependent_rows",
           "near_redundancy_names", "velocity_near_redundancy"]

#: Singular values below this fraction of the largest mark near redundancy.  Hard points
#: rounded to 1 um (0.01 mm) over bearings 0.1 m apart tilt an axis by up to 1e-5 (1e-4);
#: the most ill-conditioned model of the suite (EoM's full car with a-arms and pushrods)
#: has 2.7e-3 (the bicycles with their velocity rows 0.03 or more), and a linkage within
#: 1e-4 of a singular position has motion ratios of 1e4.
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


def _equilibrated(values: np.ndarray) -> np.ndarray:
    """Rows over body coordinates (six per body: x, y, z, roll, pitch, yaw) scaled to
    compare: the rotation columns together, then the translation columns together, to
    a largest entry of one (a length scale for the lever arms), then each row.

    Not column by column: the motion a near redundancy locks is often one that no other
    row touches (the yaw of a hinge about z whose second bearing is tilted by 1e-6, the
    free roll of a cart on two knife edges 1e-7 apart), so its column holds only entries
    of the size of the rounding, and scaling it alone to one would hide them."""
    a = np.array(values, dtype=float)
    rotation = (np.arange(a.shape[1]) % 6) >= 3
    for cols in (rotation, ~rotation):
        size = np.abs(a[:, cols]).max(initial=0.0)
        if size > 0:
            a[:, cols] /= size
    scale = np.abs(a).max(axis=1, keepdims=True)
    scale[scale == 0] = 1.0
    return a / scale


def near_dependent_rows(values: np.ndarray) -> NearRedundancy | None:
    """The near dependence of exactly independent rows (their values at the generic point
    of :class:`~symeom.symbolic.generic.GenericMatrix`), or None."""
    if 0 in values.shape or values.shape[0] > values.shape[1]:
        return None
    a = _equilibrated(values)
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


def near_redundancy_names(system: Any, near: NearRedundancy, owners: list) -> list[str]:
    """The names of the constraints of a near redundancy, or its refusal.

    ``owners[i]`` is the (placed constraint, row) of row ``i`` of the rows given to
    :func:`near_dependent_rows`.  Refused (:class:`~symeom.errors.RedundantConstraintError`)
    unless ``system`` declares ``redundant_constraints="least_norm"``, which takes them as
    redundant; the exact and the float path share this rule and its message."""
    names: list[str] = []
    for i in near.involved:
        if owners[i][0].name not in names:
            names.append(owners[i][0].name)
    if system.redundant_constraints == "least_norm":
        return names
    lost = len(near.dependent)
    raise RedundantConstraintError(
        names[0] if len(names) == 1 else None,
        f"nearly redundant constraints: {', '.join(map(repr, names))} are independent only "
        f"by {near.ratio:.2g} (the smallest singular value of their rows over the largest, "
        f"below {NEAR_RTOL:g}), so together they remove {lost} degree(s) of freedom that "
        "exactly redundant constraints would leave free (two bearings meant to share an axis "
        "whose rounded directions differ lock the hinge). If they are meant to be redundant, "
        "give the axes and points exactly (integers, rationals, sympy.sqrt or symbols) and "
        "declare redundant_constraints='least_norm', or declare it as they are (rows within "
        f"{NEAR_RTOL:g} are then taken as redundant); if the geometry is meant to be this "
        "close to a singular position, move it away: linearized about it, the motion ratios "
        "are of the order of the inverse of that ratio")


def velocity_near_redundancy(system: Any, holonomic: np.ndarray, velocity: np.ndarray,
                             owners: list) -> list[int]:
    """The velocity (nonholonomic) rows that stay after the near-redundancy rule.

    Parameters
    ----------
    system : System
        Its ``redundant_constraints`` decides: refused, or left out with a warning.
    holonomic : ndarray
        The independent holonomic constraint rows over the body coordinates.
    velocity : ndarray
        The exactly independent velocity constraint rows over the same coordinates.
    owners : list of (constraint, row)
        For each row of ``[holonomic; velocity]``.

    Returns
    -------
    list of int
        The indices of the ``velocity`` rows kept (all of them unless ``"least_norm"``
        takes some as redundant).

    Raises
    ------
    RedundantConstraintError
        Rows redundant to within ``NEAR_RTOL`` (the message of :func:`near_redundancy_names`).
    """
    nv = velocity.shape[0]
    if not nv:
        return []
    # only the holonomic rows linked to the velocity rows through shared coordinates (the
    # kinematic groups they act in): other groups were judged on their own
    cols = np.any(velocity != 0, axis=0)
    rows = np.zeros(holonomic.shape[0], dtype=bool)
    while True:
        more = ~rows & np.any(holonomic[:, cols] != 0, axis=1)
        if not more.any():
            break
        rows |= more
        cols |= np.any(holonomic[rows] != 0, axis=0)
    linked = np.flatnonzero(rows)
    stack = np.vstack([holonomic[linked], velocity])
    near = near_dependent_rows(stack)
    h = linked.size
    dependent = [i - h for i in near.dependent if i >= h] if near is not None else []
    if near is None or not dependent:
        return list(range(nv))
    stack_owners = [owners[i] for i in linked] + owners[holonomic.shape[0]:]
    names = near_redundancy_names(system, NearRedundancy(dependent, near.involved, near.ratio),
                                  stack_owners)
    warnings.warn(
        f"{system.name}: nearly redundant nonholonomic constraints accepted as declared "
        f"(redundant_constraints='least_norm'): {', '.join(map(repr, names))} repeat(s) what "
        f"the others impose to within rounding ({len(dependent)} row(s), independent only by "
        f"{near.ratio:.2g}; their geometry is not exactly redundant, taken as meant); left out",
        ModelWarning, stacklevel=4)
    return [i for i in range(nv) if i not in dependent]


def exact_velocity_rows(asm: Assembly, dropped: list, keep: list[int]
                        ) -> tuple[np.ndarray, np.ndarray, list]:
    """The exact path's arguments of :func:`velocity_near_redundancy`: the independent
    holonomic rows (all but ``dropped``, (placed, row) pairs) and the nonholonomic rows
    ``keep`` (indices over ``asm.nonholonomic``'s rows), at the generic point, over the
    body coordinates; and the owners of their rows."""
    skip = {(id(p), r) for p, r in dropped}
    width = 6 * asm.nbodies

    def rows_of(placed: list, wanted: Any) -> tuple[list[np.ndarray], list]:
        out, owners, k = [], [], 0
        for con in placed:
            take = [r for r in range(con.nrows) if wanted(con, r, k + r)]
            k += con.nrows
            if not take:
                continue
            a = np.zeros((con.nrows, width))
            for b, blk in con.blocks.items():
                a[:, 6 * b : 6 * b + 6] = GenericMatrix(blk).values()
            out.append(a[take])
            owners += [(con, r) for r in take]
        return out, owners

    linked = {b for con in asm.nonholonomic for b in con.blocks}
    while True:  # the bodies of the kinematic groups the velocity rows act in
        more = {b for con in asm.constraints if linked & con.blocks.keys()
                for b in con.blocks} - linked
        if not more:
            break
        linked |= more
    held, held_owners = rows_of(asm.constraints, lambda c, r, _: (id(c), r) not in skip
                                and bool(linked & c.blocks.keys()))
    wanted = set(keep)
    moving, moving_owners = rows_of(asm.nonholonomic, lambda c, r, k: k in wanted)
    return (np.vstack(held) if held else np.zeros((0, width)),
            np.vstack(moving) if moving else np.zeros((0, width)), held_owners + moving_owners)
