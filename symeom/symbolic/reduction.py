"""Constraint elimination by coordinate partitioning, one kinematic group at a time.

EoM removes the constraints with SVD null spaces, which gives a state basis
with no physical meaning.  Here the orthogonal complement is built by
partitioning instead: the independent coordinates ``q`` are chosen among the
bodies' own coordinates (or given as linear combinations of them), and ::

    p = T q,   [J; C_q] T = [0; I]

so the dependent coordinates are solved from the constraint equations ``J p =
0`` exactly.  Bodies joined by constraints form a *kinematic group*; ``J`` is
block diagonal over the groups, so each group is partitioned and solved on its
own, and ``T`` is kept as one small block per body (:class:`Partition`).  The
same is done at velocity level for nonholonomic constraints
(``q' = R q + S v``).  Rank decisions are made at a generic point
(:mod:`.generic`); the solves are exact.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..errors import (
    ContradictoryConstraintError,
    FieldError,
    ModelError,
    ModelWarning,
    NoDynamicsError,
    NonFiniteError,
    RedundantConstraintError,
    SingularMassError,
    UnderconstrainedError,
)
from ..items import Joint
from ..items.api import Constraint
from .assembly import Assembly, Placed, signal_name
from .blocks import ReducedRows
from .generic import GenericMatrix
from .linalg import UnionFind, product, solve_exact, solve_sparse
from .near_redundancy import NEAR_RTOL, NearRedundancy, near_dependent_rows

CoordinateSpec = str | tuple[str, dict]

__all__ = ["CoordinateSpec", "Partition", "check_mass", "partition", "partition_dense"]


def spec_name(spec: CoordinateSpec) -> str:
    return spec if isinstance(spec, str) else spec[0]


def _spec_coords(spec: CoordinateSpec, names: list[str], what: str) -> dict[int, sp.Expr]:
    """Coordinate index -> coefficient of a chosen coordinate (name or combination)."""
    if isinstance(spec, str):
        if spec not in names:
            raise ModelError(None, f"unknown {what} '{spec}' (known: {', '.join(names)})")
        return {names.index(spec): sp.Integer(1)}
    label, combo = spec
    out = {}
    for k, c in combo.items():
        if k not in names:
            raise ModelError(None, f"{what} '{label}' uses unknown coordinate '{k}'")
        if isinstance(c, str | bytes):
            raise FieldError(None, f"{what} '{label}': the coefficient of '{k}' is the string "
                                   f"{c!r}; give a number or a SymPy expression")
        try:
            coef = sp.sympify(c, strict=True)
        except (sp.SympifyError, TypeError, ValueError):
            raise FieldError(None, f"{what} '{label}': the coefficient of '{k}' is a "
                                   f"{type(c).__name__}, not a number or a SymPy "
                                   "expression") from None
        if coef.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            raise NonFiniteError(None, f"{what} '{label}': the coefficient of '{k}' is {coef}; "
                                       "give finite numbers")
        out[names.index(k)] = coef
    return out


def redundancy_message(names: list[str], dropped: int, label: str) -> str:
    return (f"redundant {label}: {', '.join(repr(n) for n in names)} repeat(s) what other "
            f"constraints already impose ({dropped} dependent row(s)); remove or relax them")


@dataclass
class Partition:
    """``p = T q`` as one block per body.

    Attributes
    ----------
    names : list of str
        The independent coordinates ``q``.
    maps : list of ReducedRows
        Per body, its 6 coordinates in terms of ``q`` (columns: indices in ``q``).
    groups : list of list of int
        The kinematic groups: bodies joined by constraints (or chosen coordinates).
    """

    names: list[str]
    maps: list[ReducedRows]
    groups: list[list[int]]

    @property
    def nq(self) -> int:
        return len(self.names)

    def rows(self, blocks: dict[int, sp.Matrix], nrows: int) -> ReducedRows:
        """Rows given per body, in terms of ``q``: ``sum_b blocks[b] T_b``."""
        parts = [ReducedRows(self.maps[b].cols, product(blk, self.maps[b].mat))
                 for b, blk in blocks.items() if self.maps[b].cols]
        return ReducedRows.combine(parts, nrows)

    def dense(self) -> sp.Matrix:
        """The whole ``T`` (6 N x nq)."""
        return sp.Matrix.vstack(*[m.dense(self.nq) for m in self.maps]) if self.maps else \
            sp.zeros(0, self.nq)


def partition(asm: Assembly, preference: list[int], chosen: Sequence[CoordinateSpec] | None = None,
              ) -> tuple[Partition, list]:
    """Independent coordinates and, per body, the map from them to its coordinates.

    Parameters
    ----------
    asm : Assembly
    preference : list of int
        Coordinate indices (6 per body), most wanted as independent first.
    chosen : list, optional
        Independent coordinates given by the user: names, or ``(name,
        {coordinate: coefficient})`` linear combinations.

    Returns
    -------
    Partition
    dropped : list of (Placed, row)
        Constraint rows left out as redundant (only with the system's
        ``redundant_constraints="least_norm"``).

    Raises
    ------
    RedundantConstraintError, ContradictoryConstraintError
    """
    n = asm.nbodies
    names = asm.coordinate_names
    if isinstance(chosen, str):
        if chosen != "joints":
            raise ModelError(None, f"coordinates must be a list or 'joints', got {chosen!r}")
        chosen = joint_coordinates(asm, preference)
    groups = UnionFind(n)
    for con in asm.constraints:
        groups.join(con.blocks)
    specs = None
    if chosen is not None:
        specs = [(spec, _spec_coords(spec, names, "coordinate")) for spec in chosen]
        for _, spec_coords in specs:
            groups.join({c // 6 for c in spec_coords})
    members = groups.classes()
    rows_of: dict[int, list] = {g: [] for g in members}
    for con in asm.constraints:
        if con.blocks:
            rows_of[groups.find(next(iter(con.blocks)))].append(con)

    rank_of = {c: k for k, c in enumerate(preference)}
    reduced_J: dict[int, sp.Matrix] = {}
    dropped: list = []
    redundant_names: list[str] = []
    near_names: list[str] = []
    for g, bodies in members.items():
        J, owners = _group_rows(rows_of[g], bodies)
        if J.rows:
            gm = GenericMatrix(J)
            keep, drop = gm.independent_rows()
            near = near_dependent_rows(gm.values()[keep])
            if near is not None:
                near_names += _near_names(asm, near, [owners[r] for r in keep])
                drop = sorted(drop + [keep[i] for i in near.dependent])
                keep = [r for r in keep if r not in drop]
            for r in drop:
                dropped.append(owners[r])
                if owners[r][0].name not in redundant_names:
                    redundant_names.append(owners[r][0].name)
            if drop:
                J = J.extract(keep, list(range(J.cols)))
        reduced_J[g] = J
    total = 6 * n - sum(J.rows for J in reduced_J.values())
    if specs is not None and len(specs) != total:
        raise ContradictoryConstraintError(
            None, f"{len(specs)} coordinates given, but the system has {total} degrees of freedom")
    group_T: dict[int, tuple[list[int], sp.Matrix, list[int]]] = {}
    for g, bodies in members.items():
        coords = [6 * b + k for b in bodies for k in range(6)]
        local = {c: i for i, c in enumerate(coords)}
        J = reduced_J[g]
        dof = len(coords) - J.rows
        if specs is None:
            pref = sorted(coords, key=lambda c: rank_of[c])
            dep = GenericMatrix(J).pivot_columns([local[c] for c in reversed(pref)]) if J.rows \
                else []
            if len(dep) < J.rows:
                raise RedundantConstraintError(None, "the constraints are rank deficient")
            ind = [local[c] for c in pref if local[c] not in dep]
            group_T[g] = (ind, _partition_T(J, ind, dep, len(coords)),
                          [rank_of[coords[i]] for i in ind])
            continue
        mine = [(k, s, cs) for k, (s, cs) in enumerate(specs)
                if groups.find(next(iter(cs)) // 6) == g]
        labels = [spec_name(s) for _, s, _ in mine]
        if len(mine) != dof:
            raise ContradictoryConstraintError(
                None, f"the chosen coordinates {labels} are not independent given the "
                      f"constraints (the bodies {[asm.bodies[b].name for b in bodies]} "
                      f"have {dof} degrees of freedom together)")
        Csel = sp.zeros(len(mine), len(coords))
        for r, (_, _, cs) in enumerate(mine):
            for c, coef in cs.items():
                Csel[r, local[c]] = coef
        full = J.col_join(Csel)
        if GenericMatrix(full).rank() < len(coords):
            raise ContradictoryConstraintError(
                None, f"the chosen coordinates {labels} are not independent given the "
                      "constraints")
        if all(isinstance(s, str) for _, s, _ in mine):
            ind = [next(local[c] for c in cs) for _, _, cs in mine]
            T = _partition_T(J, ind, [i for i in range(len(coords)) if i not in ind],
                             len(coords))
        else:
            ind = list(range(dof))
            T = solve_exact(full, sp.zeros(J.rows, dof).col_join(sp.eye(dof)))
        group_T[g] = (ind, T, [k for k, _, _ in mine])
    if redundant_names:
        if asm.system.redundant_constraints != "least_norm":
            raise RedundantConstraintError(
                redundant_names[0] if len(redundant_names) == 1 else None,
                redundancy_message(redundant_names, len(dropped), "constraints"))
        within = (f" ({', '.join(map(repr, near_names))} only to within rounding: their "
                  "geometry is not exactly redundant, taken as meant)" if near_names else "")
        warnings.warn(
            f"{asm.system.name}: redundant constraints accepted as declared "
            f"(redundant_constraints='least_norm'): {', '.join(map(repr, redundant_names))} "
            f"repeat(s) what the others impose ({len(dropped)} dependent row(s)){within}; the "
            "reactions are shared by least norm", ModelWarning, stacklevel=3)

    # number the independent coordinates: by preference (default) or the user's order
    keys = sorted((key, g, k) for g, (_, _, ks) in group_T.items() for k, key in enumerate(ks))
    position = {(g, k): q for q, (_, g, k) in enumerate(keys)}
    q_names = [""] * len(keys)
    maps: dict[int, ReducedRows] = {}
    for g, bodies in members.items():
        ind, T, _ = group_T[g]
        cols = tuple(position[(g, k)] for k in range(T.cols))
        coords = [6 * b + k for b in bodies for k in range(6)]
        for k in range(T.cols):
            if specs is None:
                q_names[cols[k]] = names[coords[ind[k]]]
        for i, b in enumerate(bodies):
            maps[b] = ReducedRows(cols, T[6 * i : 6 * i + 6, :])
    if specs is not None:
        q_names = [spec_name(s) for s, _ in specs]
    return Partition(q_names, [maps[b] for b in range(n)],
                     [members[g] for g in sorted(members)]), dropped


def joint_coordinates(asm: Assembly, preference: list[int]) -> list[CoordinateSpec]:
    """Independent coordinates along the joints: hinge angles, body rotations, translations.

    Every hinge (a constraint that says it is a :attr:`~symeom.items.Joint.HINGE`) offers
    the rotation
    of its second body relative to its first about the hinge axis, named
    ``<hinge>_angle``; then come the bodies' rotations (roll, pitch, yaw) and
    then their translations, bodies in the default order.  Candidates are taken
    greedily, per kinematic group, whenever they are independent of the
    constraints and of those already taken.  For linkages and vehicles with
    hinged parts (a bicycle's steer, a pendulum) this keeps the constraint
    solution simple: the dependent coordinates follow by numeric lever arms
    instead of by division by symbolic ones.
    """
    names = asm.coordinate_names
    candidates: list[tuple[CoordinateSpec, dict[int, sp.Expr]]] = []
    for con in asm.constraints:
        rec = con.record
        if rec.joint is not Joint.HINGE:
            continue
        axis = rec.axis
        if axis is None:  # a hinge record always carries its axis
            continue
        first, second = rec.rows.bodies[:2]
        combo: dict[str, sp.Expr] = {}
        for sign, b in ((1, second), (-1, first)):
            k = asm.index(b)
            if k is None:
                continue
            for j in range(3):
                if axis[j] != 0:
                    key = names[6 * k + 3 + j]
                    combo[key] = combo.get(key, 0) + sign * axis[j]
        combo = {k: v for k, v in combo.items() if v != 0}
        if combo:
            angle = (f"{signal_name(con.name)}_angle", combo)
            candidates.append((angle, _spec_coords(angle, names, "coordinate")))
    # then the bodies' rotations, then their translations (each in the default order)
    candidates += [(names[c], {c: sp.Integer(1)}) for c in preference if c % 6 >= 3]
    candidates += [(names[c], {c: sp.Integer(1)}) for c in preference if c % 6 < 3]
    groups = UnionFind(asm.nbodies)
    for con in asm.constraints:
        groups.join(con.blocks)
    members = groups.classes()
    chosen: list[tuple[int, CoordinateSpec]] = []
    for g, bodies in members.items():
        cons = [c for c in asm.constraints if c.blocks and groups.find(next(iter(c.blocks))) == g]
        J, _ = _group_rows(cons, bodies)
        if J.rows:
            keep, _ = GenericMatrix(J).independent_rows()
            J = J.extract(keep, list(range(J.cols)))
        coords = [6 * b + k for b in bodies for k in range(6)]
        local = {c: i for i, c in enumerate(coords)}
        rows = J
        for order, (spec, cs) in enumerate(candidates):
            if rows.rows == len(coords):
                break
            if not all(c in local for c in cs):
                continue
            row = sp.zeros(1, len(coords))
            for c, coef in cs.items():
                row[0, local[c]] = coef
            trial = rows.col_join(row)
            if GenericMatrix(trial).rank() == trial.rows:
                rows = trial
                chosen.append((order, spec))
    return [spec for _, spec in sorted(chosen, key=lambda t: t[0])]


def _near_names(asm: Assembly, near: NearRedundancy, owners: list) -> list[str]:
    """The constraints of a near redundancy (refused unless the system declares
    ``redundant_constraints="least_norm"``, which takes them as redundant)."""
    names: list[str] = []
    for i in near.involved:
        if owners[i][0].name not in names:
            names.append(owners[i][0].name)
    if asm.system.redundant_constraints == "least_norm":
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


def _group_rows(cons: list[Placed[Constraint]], bodies: list[int]) -> tuple[sp.Matrix, list]:
    """Constraint rows of a group over its bodies' coordinates, and (Placed, row) per row."""
    where = {b: i for i, b in enumerate(bodies)}
    blocks, owners = [], []
    for con in cons:
        m = sp.zeros(con.nrows, 6 * len(bodies))
        for b, blk in con.blocks.items():
            m[:, 6 * where[b] : 6 * where[b] + 6] = blk
        blocks.append(m)
        owners += [(con, r) for r in range(con.nrows)]
    J = sp.Matrix.vstack(*blocks) if blocks else sp.zeros(0, 6 * len(bodies))
    return J, owners


def _partition_T(J: sp.Matrix, ind: list[int], dep: list[int], n: int) -> sp.Matrix:
    T = sp.zeros(n, len(ind))
    for k, j in enumerate(ind):
        T[j, k] = 1
    if dep:
        rows = list(range(J.rows))
        X = solve_sparse(J.extract(rows, dep), -J.extract(rows, ind))
        for r, j in enumerate(dep):
            T[j, :] = X[r, :]
    return T


def partition_dense(J: sp.Matrix, names: list[str], preference: list[int],
                    chosen: Sequence[CoordinateSpec] | None = None, what: str = "coordinate",
                    ) -> tuple[sp.Matrix, list[str]]:
    """Independent coordinates of a small dense system ``J x = 0`` and ``x = T q``
    (used for the nonholonomic speeds, over the few coordinates ``q``)."""
    m, n = J.shape
    dof = n - m
    if chosen is not None:
        chosen = list(chosen)
        if len(chosen) != dof:
            raise ContradictoryConstraintError(
                None, f"{len(chosen)} {what}s given, but the system has {dof} degrees of freedom")
        Csel = sp.zeros(len(chosen), n)
        for r, spec in enumerate(chosen):
            for c, coef in _spec_coords(spec, names, what).items():
                Csel[r, c] = coef
        full = J.col_join(Csel)
        if GenericMatrix(full).rank() < n:
            raise ContradictoryConstraintError(
                None, f"the chosen {what}s {[spec_name(c) for c in chosen]} are not independent "
                      "given the constraints")
        if all(isinstance(c, str) for c in chosen):
            given = [spec_name(c) for c in chosen]
            ind = [names.index(c) for c in given]
            return _partition_T(J, ind, [j for j in range(n) if j not in ind], n), given
        return solve_exact(full, sp.zeros(m, dof).col_join(sp.eye(dof))), \
            [spec_name(c) for c in chosen]
    if m == 0:
        return _partition_T(J, list(preference), [], n), [names[j] for j in preference]
    dep = GenericMatrix(J).pivot_columns(list(reversed(preference)))
    if len(dep) < m:
        raise RedundantConstraintError(None, "the constraints are rank deficient")
    ind = [j for j in preference if j not in dep]
    return _partition_T(J, ind, dep, n), [names[j] for j in ind]


def check_independent(rows: sp.Matrix, owners: list, label: str) -> None:
    """Raise RedundantConstraintError naming the items whose rows repeat others."""
    if rows.shape[0] == 0:
        return
    _, drop = GenericMatrix(rows).independent_rows()
    if not drop:
        return
    names = []
    for con, r0, n in owners:
        if any(r0 <= r < r0 + n for r in drop) and con.name not in names:
            names.append(con.name)
    raise RedundantConstraintError(names[0] if len(names) == 1 else None,
                                   redundancy_message(names, len(drop), label))


def check_mass(Mq: sp.Matrix, coordinates: list[str], body_of: Callable[[str], str],
               massless: set[str]) -> None:
    """Raise a clear error if the reduced mass matrix is singular."""
    if Mq.shape[0] == 0:
        raise NoDynamicsError(None, "the system has no degree of freedom")
    gm = GenericMatrix(Mq)
    if gm.rank() == Mq.shape[0]:
        return
    a = gm.values()
    w, v = np.linalg.eigh((a + a.T) / 2)
    null = v[:, np.argmin(np.abs(w))]
    k = int(np.argmax(np.abs(null)))
    coord = coordinates[k]
    body = body_of(coord)
    if body in massless:
        raise UnderconstrainedError(
            body, f"massless body with coordinate '{coord}' that the constraints do not "
                  "determine: constrain it, or give it mass")
    if a.shape[0] and np.allclose(a, 0):
        raise NoDynamicsError(None, "the system has no mass: nothing to accelerate")
    hint = ""
    if coord.endswith(("_roll", "_pitch", "_yaw")):
        hint = ("; a body with no moment of inertia about that axis needs a constraint on its "
                "rotation (e.g. a RigidPoint with moments=3, or a slider) or an inertia")
    raise SingularMassError(body, f"the reduced mass matrix is singular along '{coord}'{hint}")


def default_preference(asm: Assembly) -> list[int]:
    """Coordinates in the default order of preference: bodies with mass first, in
    definition order, each body's x, y, z, roll, pitch, yaw."""
    massive: list[int] = []
    massless: list[int] = []
    for k, b in enumerate(asm.bodies):
        (massless if b.mass == 0 else massive).append(k)
    return [6 * k + j for k in massive + massless for j in range(6)]
