"""Constraint elimination in floating point: the exact path's partition, in NumPy.

The same rule as :func:`symeom.symbolic.reduction.partition`: the constraint
rows ``J`` (all holonomic constraints over the body coordinates ``p``) are
block diagonal over the kinematic groups, so taking the dependent coordinates
greedily in reverse preference order over the whole ``J`` picks, group by
group, the very coordinates the exact path picks; ``p = T q`` with
``T[ind] = I`` and ``T[dep] = -J_dep^-1 J_ind``.  Redundant rows, a wrong
number of chosen coordinates and dependent chosen coordinates raise the exact
path's errors; ranks are decided by :mod:`.rank`.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from typing import Any

import numpy as np

from ...errors import (
    ContradictoryConstraintError,
    ModelError,
    ModelWarning,
    RedundantConstraintError,
)
from ...symbolic.linalg import UnionFind
from ...symbolic.reduction import (
    CoordinateSpec,
    _spec_coords,
    joint_coordinates,
    redundancy_message,
    spec_name,
)
from .rank import independent_rows, pivot_columns, rank

__all__ = ["FloatPartition", "float_partition", "select_speeds"]


class FloatPartition:
    """``p = T q`` (``T``: ``6 N x nq``), the names of ``q`` and the kinematic groups."""

    def __init__(self, names: list[str], T: np.ndarray, groups: list[list[int]]):
        self.names, self.T, self.groups = names, T, groups

    @property
    def nq(self) -> int:
        return len(self.names)


def float_partition(fa: Any, preference: list[int], chosen: Sequence[CoordinateSpec] | str | None
                    = None) -> tuple[FloatPartition, list[Any]]:
    """Independent coordinates and ``T``; also the constraint rows dropped as redundant.

    Raises
    ------
    RedundantConstraintError, ContradictoryConstraintError, ModelError
    """
    asm = fa.asm
    n, names = fa.n, asm.coordinate_names
    if isinstance(chosen, str):
        if chosen != "joints":
            raise ModelError(None, f"coordinates must be a list or 'joints', got {chosen!r}")
        from ...symbolic.assembly import assemble

        chosen = joint_coordinates(assemble(asm.system), preference)  # the exact rule
    groups = UnionFind(asm.nbodies)
    for con in fa.constraints:
        groups.join(con.bodies)
    specs = None
    if chosen is not None:
        specs = [(spec, _spec_coords(spec, names, "coordinate")) for spec in chosen]
        for _, coords in specs:
            groups.join({c // 6 for c in coords})
    members = groups.classes()
    J = np.vstack([c.rows for c in fa.constraints]) if fa.constraints else np.zeros((0, n))
    owners = [(c.placed, r) for c in fa.constraints for r in range(c.rows.shape[0])]
    keep, drop = independent_rows(J) if J.shape[0] else ([], [])
    dropped = [owners[r] for r in drop]
    redundant = list(dict.fromkeys(owners[r][0].name for r in drop))
    J = J[keep]
    dof = n - J.shape[0]
    if specs is not None:
        if len(specs) != dof:
            raise ContradictoryConstraintError(
                None, f"{len(specs)} coordinates given, but the system has {dof} degrees of "
                      "freedom")
        T = _chosen_T(J, specs, members, groups, asm)
        q_names = [spec_name(s) for s, _ in specs]
    else:
        rank_of = {c: k for k, c in enumerate(preference)}
        pref = sorted(range(n), key=lambda c: rank_of[c])
        dep = pivot_columns(J, list(reversed(pref))) if J.shape[0] else []
        if len(dep) < J.shape[0]:
            raise RedundantConstraintError(None, "the constraints are rank deficient")
        depset = set(dep)
        ind = [c for c in pref if c not in depset]
        T = _partition_T(J, ind, dep, n)
        q_names = [names[c] for c in ind]
    if redundant:
        if asm.system.redundant_constraints != "least_norm":
            raise RedundantConstraintError(
                redundant[0] if len(redundant) == 1 else None,
                redundancy_message(redundant, len(dropped), "constraints"))
        warnings.warn(
            f"{asm.system.name}: redundant constraints accepted as declared "
            f"(redundant_constraints='least_norm'): {', '.join(map(repr, redundant))} "
            f"repeat(s) what the others impose ({len(dropped)} dependent row(s)); the "
            "reactions are shared by least norm", ModelWarning, stacklevel=4)
    return FloatPartition(q_names, T, [members[g] for g in sorted(members)]), dropped


def _partition_T(J: np.ndarray, ind: list[int], dep: list[int], n: int) -> np.ndarray:
    """``T`` with unit rows for ``ind`` and ``-J_dep^-1 J_ind`` for ``dep``.

    An entry below 16 ulps of the sizes it was formed from (``|J_dep^-1| |J_ind|``) is
    the rounding of an exact zero (a lever arm that cancels) and is set to zero, so
    that structural zeros stay zeros in every product that follows."""
    T = np.zeros((n, len(ind)))
    T[ind, np.arange(len(ind))] = 1.0
    if dep:
        inv = np.linalg.inv(J[:, dep])
        X = -(inv @ J[:, ind])
        X[np.abs(X) <= 16 * np.finfo(float).eps * (np.abs(inv) @ np.abs(J[:, ind]))] = 0.0
        T[dep, :] = X
    return T


def _chosen_T(J: np.ndarray, specs: list[tuple[Any, dict]], members: dict[int, list[int]],
              groups: UnionFind, asm: Any) -> np.ndarray:
    """``T`` of user-chosen coordinates (names or combinations), group by group."""
    n = J.shape[1]
    dof = n - J.shape[0]
    Csel = np.zeros((len(specs), n))
    for r, (_, cs) in enumerate(specs):
        for c, coef in cs.items():
            Csel[r, c] = float(coef)
    for g, bodies in members.items():
        cols = [6 * b + k for b in bodies for k in range(6)]
        rows_g = [r for r in range(J.shape[0]) if np.any(J[r, cols])]
        mine = [r for r, (_, cs) in enumerate(specs) if groups.find(next(iter(cs)) // 6) == g]
        labels = [spec_name(specs[r][0]) for r in mine]
        if len(mine) != len(cols) - len(rows_g):
            raise ContradictoryConstraintError(
                None, f"the chosen coordinates {labels} are not independent given the "
                      f"constraints (the bodies {[asm.bodies[b].name for b in bodies]} "
                      f"have {len(cols) - len(rows_g)} degrees of freedom together)")
        full = np.vstack([J[np.ix_(rows_g, cols)], Csel[np.ix_(mine, cols)]])
        if rank(full) < len(cols):
            raise ContradictoryConstraintError(
                None, f"the chosen coordinates {labels} are not independent given the "
                      "constraints")
    full = np.vstack([J, Csel])
    rhs = np.vstack([np.zeros((J.shape[0], dof)), np.eye(dof)])
    return np.linalg.solve(full, rhs)


def select_speeds(A: np.ndarray, names: list[str], chosen: Sequence[CoordinateSpec] | None,
                  what: str = "speed"
                  ) -> tuple[np.ndarray, list[str]]:
    """``x = S v`` for the small dense system ``A x = 0`` (the nonholonomic speeds), as
    :func:`symeom.symbolic.reduction.partition_dense` with the natural preference."""
    m, n = A.shape
    dof = n - m
    if chosen is not None:
        chosen = list(chosen)
        if len(chosen) != dof:
            raise ContradictoryConstraintError(
                None, f"{len(chosen)} {what}s given, but the system has {dof} degrees of freedom")
        Csel = np.zeros((len(chosen), n))
        for r, spec in enumerate(chosen):
            for c, coef in _spec_coords(spec, names, what).items():
                Csel[r, c] = float(coef)
        full = np.vstack([A, Csel])
        if rank(full) < n:
            raise ContradictoryConstraintError(
                None, f"the chosen {what}s {[spec_name(c) for c in chosen]} are not independent "
                      "given the constraints")
        rhs = np.vstack([np.zeros((m, dof)), np.eye(dof)])
        return np.linalg.solve(full, rhs), [spec_name(c) for c in chosen]
    if m == 0:
        return np.eye(n), list(names)
    dep = pivot_columns(A, list(reversed(range(n))))
    if len(dep) < m:
        raise RedundantConstraintError(None, "the constraints are rank deficient")
    ind = [j for j in range(n) if j not in dep]
    return _partition_T(A, ind, dep, n), [names[j] for j in ind]
