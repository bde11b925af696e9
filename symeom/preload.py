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

from .assembly import Assembly, Connector
from .errors import StaticEquilibriumError
from .geometry import skew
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
    owners: list[tuple[Connector, int, int]]  # connector, first row, number of rows
    known: dict[int, sp.Expr]  # row -> known static force


def elastic_rows(asm: Assembly) -> ElasticRows:
    """Stack springs, flex points, beams and wings (EoM's order, wings last)."""
    blocks = []
    owners = []
    known: dict[int, sp.Expr] = {}
    r = 0
    for con in asm.springs:
        it = con.item
        blocks.append((con.rows, sp.Matrix([[it.stiffness]]), sp.Matrix([[it.damping]]),
                       sp.Matrix([[it.inertance]])))
        if it.preload is not None:
            known[r] = it.preload
        owners.append((con, r, 1))
        r += 1
    for con in asm.flex_points:
        it = con.item
        nf, nm = it.forces, it.moments
        S = it.s_mtx if it.s_mtx is not None else sp.diag(*([it.stiffness[0]] * nf
                                                            + [it.stiffness[1]] * nm))
        D = it.d_mtx if it.d_mtx is not None else sp.diag(*([it.damping[0]] * nf
                                                            + [it.damping[1]] * nm))
        n = nf + nm
        if n == 0:
            continue
        blocks.append((con.rows, sp.Matrix(S), sp.Matrix(D), sp.zeros(n, n)))
        owners.append((con, r, n))
        r += n
    for con, rows, S, Mi in asm.beams:
        blocks.append((rows, S, sp.zeros(8, 8), Mi))
        owners.append((con, r, 8))
        r += 8
    for con, D, _ in asm.wings:
        blocks.append((con.rows, sp.zeros(6, 6), D, sp.zeros(6, 6)))
        owners.append((con, r, 6))
        r += 6
    ncol = 6 * asm.n
    if not blocks:
        z = sp.zeros(0, 0)
        return ElasticRows(sp.zeros(0, ncol), z, z, z, [], {})
    H = sp.Matrix.vstack(*[b[0] for b in blocks])
    S = sp.diag(*[b[1] for b in blocks])
    D = sp.diag(*[b[2] for b in blocks])
    Mi = sp.diag(*[b[3] for b in blocks])
    for i in range(S.shape[0]):
        if all(e == 0 for e in S.row(i)) and i not in known:
            known[i] = sp.Integer(0)
    return ElasticRows(H, S, D, Mi, owners, known)


def constraint_rows(asm: Assembly) -> tuple[sp.Matrix, list[tuple[Connector, int, int]]]:
    """Holonomic constraint rows J: links, then rigid points (EoM's order)."""
    rows, owners, r = [], [], 0
    for con in asm.links + asm.rigid_points:
        if con.nrows == 0:
            continue
        rows.append(con.rows)
        owners.append((con, r, con.nrows))
        r += con.nrows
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


def _line_hessian(mtx: sp.Matrix, con: Connector, P) -> None:
    if P == 0:
        return
    i1, i2 = con.body_index
    su = skew(con.unit)
    t1 = (-su).row_join(su * skew(con.radius[0]))
    t2 = su.row_join(-su * skew(con.radius[1]))
    c = P / con.length
    for (a, ta), (b, tb) in (((i1, t1), (i1, t1)), ((i2, t2), (i2, t2)),
                             ((i1, t1), (i2, t2)), ((i2, t2), (i1, t1))):
        mtx[6 * a : 6 * a + 6, 6 * b : 6 * b + 6] += c * ta.T * tb
    mtx[6 * i1 : 6 * i1 + 6, 6 * i1 + 3 : 6 * i1 + 6] -= P * t1.T
    mtx[6 * i2 : 6 * i2 + 6, 6 * i2 + 3 : 6 * i2 + 6] -= P * t2.T


def _point_hessian(mtx: sp.Matrix, con: Connector, lam: sp.Matrix, ground: int) -> None:
    it = con.item
    nf, nm = it.forces, it.moments
    if all(e == 0 for e in lam):
        return
    p1, p2 = (6 * i for i in con.body_index)
    ra = getattr(it, "rolling_axis", None)
    rolling = ra is not None and any(c != 0 for c in ra)
    p3 = p2 if (nm < 2 and nf in (1, 2) and not rolling) else 6 * ground
    frc = con.bf.T * lam[:nf, :]
    mmt = con.bm.T * lam[nf:, :]
    ff = skew(frc)
    ff1 = skew(con.radius[0]) * ff
    ff2 = skew(con.radius[1]) * ff
    T, R = slice(0, 3), slice(3, 6)

    def add(r0, rs, c0, cs, m):
        mtx[r0 + rs.start : r0 + rs.stop, c0 + cs.start : c0 + cs.stop] += m

    add(p1, T, p1, R, -ff)
    add(p1, T, p3, R, ff)
    add(p2, T, p2, R, ff)
    add(p2, T, p3, R, -ff)
    add(p1, R, p1, R, -ff1)
    add(p1, R, p3, R, ff1)
    add(p2, R, p2, R, ff2)
    add(p2, R, p3, R, -ff2)
    add(p2, R, p1, T, -ff)
    add(p2, R, p2, T, ff)
    add(p2, R, p1, R, ff1.T)
    add(p2, R, p2, R, -ff2.T)
    if rolling:
        f3 = -ff1.T * (ra * ra.T)
        add(p1, R, p1, R, -f3)
        add(p1, R, p2, R, f3)
        add(p2, R, p2, R, -f3)
        add(p2, R, p1, R, f3)
    elif nm == 2:
        a = con.unit
        f3 = skew(mmt) * (a * a.T)
        add(p1, R, p1, R, -f3)
        add(p2, R, p2, R, f3)
    elif nm == 1:
        f3 = skew(mmt) / 2
        add(p1, R, p1, R, -f3)
        add(p1, R, p2, R, f3)
        add(p2, R, p2, R, f3)
        add(p2, R, p1, R, -f3)


def tangent_stiffness(asm: Assembly, J_owners, el: ElasticRows, pre: Preload) -> sp.Matrix:
    """EoM's tangent stiffness from the preloads (6N x 6N, ground included)."""
    N = asm.n
    mtx = sp.zeros(6 * N, 6 * N)
    lam_c = pre.constraint_forces
    link_ids = {id(c) for c in asm.links}
    for con, r0, n in J_owners:
        lam = lam_c[r0 : r0 + n, :]
        if id(con) in link_ids:
            _line_hessian(mtx, con, lam[0])
        else:
            _point_hessian(mtx, con, lam, N - 1)
    flex_ids = {id(c) for c in asm.flex_points}
    spring_ids = {id(c) for c in asm.springs}
    for con, r0, n in el.owners:
        lam = pre.elastic_forces[r0 : r0 + n, :]
        if id(con) in spring_ids:
            _line_hessian(mtx, con, lam[0])
        elif id(con) in flex_ids:
            _point_hessian(mtx, con, lam, N - 1)
    return mtx
