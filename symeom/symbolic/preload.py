"""Static equilibrium (preload) and the tangent stiffness it produces.

The reference configuration is an equilibrium.  The constraint forces
``lam_c`` (rigid points, links) and the elastic item forces ``lam_e`` (springs,
flex points, beams) balance the static loads ``f``::

    J^T lam_c + H^T lam_e = -f

(tension positive for lines, as EoM).  Items with zero stiffness (pure dampers,
wings) carry no static force, and springs with a given ``preload`` carry that.

*Determinate* systems (the remaining unknowns are fixed by equilibrium alone)
are solved exactly.  *Indeterminate* ones are solved as a linear static
problem with the elastic stiffness: find the deflection ``x`` with ``J x = 0``
and ``J^T lam_c + H^T S H x = -f``; then ``lam_e = S H x``.  If that has no
unique solution either, a :class:`~symeom.errors.StaticEquilibriumError` says
so: no pseudo-inverse is taken.

The tangent stiffness follows EoM: the Hessians of lines (string stiffness and
the rotation of the preload with the bodies) and of points (the rotation of
constraint forces and moments), plus the stiffness of dead loads.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..errors import StaticEquilibriumError
from .assembly import Assembly, Placed
from .linalg import (
    cancel_matrix,
    independent_rows,
    numeric_point,
    numeric_rank,
    solve_exact,
    to_numeric,
)


@dataclass
class ElasticRows:
    """All flexible items stacked: rows H, stiffness S, damping D, inertance Mi."""

    H: sp.Matrix
    S: sp.Matrix
    D: sp.Matrix
    Mi: sp.Matrix
    owners: list[tuple[Placed, int, int]]  # item, first row, number of rows
    known: dict[int, sp.Expr]  # row -> known static force


def elastic_rows(asm: Assembly) -> ElasticRows:
    """Stack the flexible items in definition order."""
    owners = []
    known: dict[int, sp.Expr] = {}
    r = 0
    for pl in asm.elastic:
        rec = pl.record
        for k, v in rec.known.items():
            known[r + k] = v
        owners.append((pl, r, pl.nrows))
        r += pl.nrows
    ncol = 6 * asm.n
    if not owners:
        z = sp.zeros(0, 0)
        return ElasticRows(sp.zeros(0, ncol), z, z, z, [], {})
    H = sp.Matrix.vstack(*[pl.rows for pl in asm.elastic])
    S = sp.diag(*[pl.record.stiffness for pl in asm.elastic])
    D = sp.diag(*[pl.record.damping for pl in asm.elastic])
    Mi = sp.diag(*[pl.record.inertance for pl in asm.elastic])
    for i in range(S.shape[0]):
        if all(e == 0 for e in S.row(i)) and i not in known:
            known[i] = sp.Integer(0)
    return ElasticRows(H, S, D, Mi, owners, known)


def constraint_rows(asm: Assembly) -> tuple[sp.Matrix, list[tuple[Placed, int, int]]]:
    """Holonomic constraint rows J, in definition order."""
    rows, owners, r = [], [], 0
    for pl in asm.constraints:
        rows.append(pl.rows)
        owners.append((pl, r, pl.nrows))
        r += pl.nrows
    J = sp.Matrix.vstack(*rows) if rows else sp.zeros(0, 6 * asm.n)
    return J, owners


@dataclass
class Preload:
    """Solution of the static problem."""

    constraint_forces: sp.Matrix  # lam_c, one per row of J
    elastic_forces: sp.Matrix  # lam_e, one per row of H
    determinate: bool


def solve_preload(asm: Assembly, J: sp.Matrix, el: ElasticRows) -> Preload:
    """Solve ``J^T lam_c + H^T lam_e = -f`` exactly (see module docstring)."""
    d = 6 * (asm.n - 1)
    f = asm.load_force[:d, :]
    Jt = J[:, :d].T
    Ht = el.H[:, :d].T
    ne = el.H.shape[0]
    known_rows = sorted(el.known)
    unknown_rows = [i for i in range(ne) if i not in el.known]
    rhs = -f
    for i in known_rows:
        if el.known[i] != 0:
            rhs = rhs - Ht[:, i] * el.known[i]
    A = Jt.row_join(sp.Matrix.hstack(*[Ht[:, i] for i in unknown_rows])) if unknown_rows else Jt
    lam_e = sp.zeros(ne, 1)
    for i in known_rows:
        lam_e[i] = el.known[i]
    nc = J.shape[0]
    if rhs.applyfunc(sp.simplify).is_zero_matrix:
        return Preload(sp.zeros(nc, 1), lam_e, True)
    if A.shape[1] == 0:
        bad = [asm.coordinate_names[i] for i in range(d) if sp.simplify(rhs[i]) != 0]
        raise StaticEquilibriumError(
            None, "the static loads are not in equilibrium in the reference configuration: "
                  f"unbalanced along {', '.join(bad)} (nothing holds the system there)")
    syms = A.free_symbols | rhs.free_symbols
    point = numeric_point(syms)
    An = to_numeric(A, point)
    if numeric_rank(An) == A.shape[1]:
        keep, drop = independent_rows(An)
        lam = solve_exact(A.extract(keep, list(range(A.shape[1]))), rhs.extract(keep, [0]))
        if drop:
            res = A.extract(drop, list(range(A.shape[1]))) * lam - rhs.extract(drop, [0])
            resn = to_numeric(res, {s: point[s] for s in res.free_symbols if s in point})
            scale = max(1.0, float(np.abs(to_numeric(rhs, point)).max()))
            bad = [drop[k] for k in range(len(drop)) if abs(resn[k, 0]) > 1e-8 * scale]
            if bad:
                names = [asm.coordinate_names[i] for i in bad]
                raise StaticEquilibriumError(
                    None,
                    "the static loads are not in equilibrium in the reference configuration: "
                    f"unbalanced along {', '.join(names)} (nothing holds the system there)",
                )
        lam_c = lam[:nc, :]
        for k, i in enumerate(unknown_rows):
            lam_e[i] = lam[nc + k]
        return Preload(cancel_matrix(lam_c), cancel_matrix(lam_e), True)
    # Statically indeterminate: use the stiffness of the flexible items.
    Hu = el.H.extract(unknown_rows, list(range(d))) if unknown_rows else sp.zeros(0, d)
    Su = el.S.extract(unknown_rows, unknown_rows) if unknown_rows else sp.zeros(0, 0)
    Ke = Hu.T * Su * Hu
    Jd = J[:, :d]
    kkt = sp.BlockMatrix([[Ke, Jd.T], [Jd, sp.zeros(nc, nc)]]).as_explicit()
    kkt_rhs = rhs.col_join(sp.zeros(nc, 1))
    kn = to_numeric(kkt, numeric_point(kkt.free_symbols | syms))
    if numeric_rank(kn) < kkt.shape[0]:
        raise StaticEquilibriumError(
            None,
            "statically indeterminate, and the stiffness of the flexible items does not fix "
            "the preloads either (a loaded mechanism, or redundant rigid constraints)",
        )
    sol = solve_exact(kkt, kkt_rhs)
    x = sol[:d, :]
    lam_c = sol[d:, :]
    lam_u = Su * Hu * x
    for k, i in enumerate(unknown_rows):
        lam_e[i] = lam_u[k]
    return Preload(cancel_matrix(lam_c), cancel_matrix(lam_e), False)


def tangent_stiffness(asm: Assembly, J_owners, el: ElasticRows, pre: Preload) -> sp.Matrix:
    """EoM's tangent stiffness from the preloads (6N x 6N, ground included)."""
    N = asm.n
    mtx = sp.zeros(6 * N, 6 * N)
    for owners, lam_all in ((J_owners, pre.constraint_forces), (el.owners, pre.elastic_forces)):
        for pl, r0, n in owners:
            if pl.record.hessian is not None:
                asm.add_blocks(mtx, pl.record.hessian(lam_all[r0 : r0 + n, :]))
    return mtx
