"""Constraint elimination by coordinate partitioning.

EoM removes the constraints with SVD null spaces, which gives a state basis
with no physical meaning.  Here the orthogonal complement is built by
partitioning instead: the independent coordinates ``q`` are chosen among the
bodies' own coordinates (or given as linear combinations of them), and ::

    p = T q,   [J; C_q] T = [0; I]

so the dependent coordinates are solved from the constraint equations ``J p =
0`` exactly.  The same is done at velocity level for nonholonomic constraints
(``q' = R q + S v``).  Rank decisions are numeric at a generic point; the
solves are exact.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import sympy as sp

from ..errors import (
    ContradictoryConstraintError,
    ModelError,
    NoDynamicsError,
    RedundantConstraintError,
)
from .linalg import (
    choose_pivot_columns,
    independent_rows,
    numeric_point,
    numeric_rank,
    solve_exact,
    to_numeric,
)

CoordinateSpec = str | tuple[str, dict]


def check_independent(rows: sp.Matrix, owners, label: str) -> None:
    """Raise RedundantConstraintError naming the items whose rows repeat others."""
    if rows.shape[0] == 0:
        return
    a = to_numeric(rows, numeric_point(rows.free_symbols))
    keep, drop = independent_rows(a)
    if not drop:
        return
    names = []
    for con, r0, n in owners:
        if any(r0 <= r < r0 + n for r in drop) and con.name not in names:
            names.append(con.name)
    raise RedundantConstraintError(
        names[0] if len(names) == 1 else None,
        f"redundant {label}: {', '.join(repr(n) for n in names)} repeat(s) what other "
        f"constraints already impose ({len(drop)} dependent row(s)); remove or relax them",
    )


def _selection(specs: Sequence[CoordinateSpec], names: list[str], what: str) -> sp.Matrix:
    rows = []
    for spec in specs:
        if isinstance(spec, str):
            if spec not in names:
                raise ModelError(None, f"unknown {what} '{spec}' (known: {', '.join(names)})")
            r = sp.zeros(1, len(names))
            r[names.index(spec)] = 1
        else:
            label, combo = spec
            r = sp.zeros(1, len(names))
            for k, c in combo.items():
                if k not in names:
                    raise ModelError(None, f"{what} '{label}' uses unknown coordinate '{k}'")
                r[names.index(k)] = sp.sympify(c)
        rows.append(r)
    return sp.Matrix.vstack(*rows) if rows else sp.zeros(0, len(names))


def spec_name(spec: CoordinateSpec) -> str:
    return spec if isinstance(spec, str) else spec[0]


def partition(
    J: sp.Matrix,
    names: list[str],
    preference: list[int],
    chosen: Sequence[CoordinateSpec] | None = None,
    what: str = "coordinate",
) -> tuple[sp.Matrix, list[str]]:
    """Independent coordinates and the map ``T`` from them to all coordinates.

    Parameters
    ----------
    J : Matrix (m x n)
        Constraint rows (independent).
    names : list of str
        Names of the n coordinates.
    preference : list of int
        Coordinate indices, most wanted as independent first.
    chosen : list, optional
        Independent coordinates given by the user: names, or ``(name,
        {coordinate: coefficient})`` linear combinations.

    Returns
    -------
    T : Matrix (n x (n - m))
    independent : list of str
    """
    m, n = J.shape
    dof = n - m
    point = numeric_point(J.free_symbols)
    Jn = to_numeric(J, point)
    if chosen is not None:
        chosen = list(chosen)
        if len(chosen) != dof:
            raise ContradictoryConstraintError(
                None, f"{len(chosen)} {what}s given, but the system has {dof} degrees of freedom")
        Csel = _selection(chosen, names, what)
        full = J.col_join(Csel)
        fn = to_numeric(full, numeric_point(full.free_symbols))
        if numeric_rank(fn) < n:
            raise ContradictoryConstraintError(
                None, f"the chosen {what}s {[spec_name(c) for c in chosen]} are not independent "
                      "given the constraints")
        if all(isinstance(c, str) for c in chosen):
            ind = [names.index(c) for c in chosen]
            dep = [j for j in range(n) if j not in ind]
            return _partition_T(J, ind, dep, n), [spec_name(c) for c in chosen]
        rhs = sp.zeros(m, dof).col_join(sp.eye(dof))
        return solve_exact(full, rhs), [spec_name(c) for c in chosen]
    if m == 0:
        ind = list(preference)
        return _partition_T(J, ind, [], n), [names[j] for j in ind]
    dep = choose_pivot_columns(Jn, list(reversed(preference)))
    if len(dep) < m:
        raise RedundantConstraintError(None, "the constraints are rank deficient")
    ind = [j for j in preference if j not in dep]
    return _partition_T(J, ind, dep, n), [names[j] for j in ind]


def _partition_T(J: sp.Matrix, ind: list[int], dep: list[int], n: int) -> sp.Matrix:
    T = sp.zeros(n, len(ind))
    for k, j in enumerate(ind):
        T[j, k] = 1
    if dep:
        X = solve_exact(J.extract(list(range(J.shape[0])), dep),
                        -J.extract(list(range(J.shape[0])), ind))
        for r, j in enumerate(dep):
            T[j, :] = X[r, :]
    return T


def check_mass(Mq: sp.Matrix, coordinates: list[str], body_of, massless: set[str]) -> None:
    """Raise a clear error if the reduced mass matrix is singular."""
    from ..errors import SingularMassError, UnderconstrainedError

    if Mq.shape[0] == 0:
        raise NoDynamicsError(None, "the system has no degree of freedom")
    a = to_numeric(Mq, numeric_point(Mq.free_symbols))
    if numeric_rank(a) == a.shape[0]:
        return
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
    raise SingularMassError(body, f"the reduced mass matrix is singular along '{coord}'")
