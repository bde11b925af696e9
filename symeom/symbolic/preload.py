"""Static equilibrium (preload) and the tangent stiffness it produces.

The reference configuration is an equilibrium.  The constraint forces
``lam_c`` (rigid points, links) and the elastic item forces ``lam_e`` (springs,
flex points, beams, ...) balance the static loads ``f``::

    J^T lam_c + H^T lam_e = -f

(tension positive for lines, as EoM).  Items with zero stiffness (pure
dampers, wings) carry no static force, and springs with a given ``preload``
carry that.  The problem is solved in the independent coordinates ``q``
(``p = T q``, ``J T = 0``), where the constraint forces drop out::

    T^T H^T lam_e = -T^T f

*Determinate* systems (``T^T H_u^T`` of the unknown elastic forces has full
column rank) are solved from that alone.  *Indeterminate* ones are solved as a
linear static problem with the elastic stiffness: ``(T^T H_u^T S_u H_u T) x =
-T^T f`` and ``lam_u = S_u H_u T x``.  If neither has a unique solution, a
:class:`~symeom.errors.StaticEquilibriumError` says so: no pseudo-inverse is
taken.  The constraint forces follow per kinematic group from ``J^T lam_c =
-(f + H^T lam_e)``; constraints declared redundant share theirs by least
norm.

Preloads matter only through the tangent stiffness (EoM's Hessians of the
items, :mod:`symeom.items._contrib`), and many Hessians vanish once reduced to
``q`` (a vertical spring on a vertical slider, a slider's reaction): so the
static problem is solved only when some item's reduced Hessian is non-zero,
and only for what it needs.  All decisions are made at a generic point
(:mod:`.generic`), so they do not depend on the scale of the numbers.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
import sympy as sp

from ..errors import StaticEquilibriumError
from ..items.api import hessian_blocks
from .assembly import Assembly, Placed, assemble
from .blocks import Accumulator, ReducedRows, canonical, padded_maps
from .generic import GenericMatrix, generic_point, generic_zero
from .linalg import Field, product, solve_exact
from .reduction import Partition, default_preference, partition
from .system import System

__all__ = ["Statics", "item_preloads", "statics_of"]


class Statics:
    """The static problem of one derivation; solved lazily, piece by piece.

    Parameters
    ----------
    asm : Assembly
    part : Partition
    reduced : dict
        ``id(Placed) -> ReducedRows`` of every elastic item (rows in ``q``).
    dropped : list of (Placed, row)
        Constraint rows declared redundant (shared by least norm).
    convention : {"consistent", "eom"}
        Which tangent stiffness a point item gives (see
        :func:`~symeom.items._hessians.reference_body`).
    """

    def __init__(self, asm: Assembly, part: Partition, reduced: dict, dropped: list,
                 convention: str = "consistent"):
        self.asm = asm
        self.convention = convention
        self.part = part
        self.reduced = reduced
        self.dropped = {(id(p), r) for p, r in dropped}

    # ------------------------------------------------------------ which are needed
    @cached_property
    def unloaded(self) -> bool:
        """No static load and no given item force: every preload is zero (nothing to
        solve, no tangent stiffness)."""
        if any(e != 0 for f in self.asm.load_force for e in f):
            return False
        return all(v == 0 for pl in self.asm.elastic for v in pl.record.known.values())

    def reduced_hessian(self, placed: Placed, lam: sp.Matrix) -> Accumulator:
        """The item's tangent-stiffness blocks for reaction ``lam``, reduced to ``q``."""
        acc = Accumulator((self.part.nq, self.part.nq))
        summed: dict[tuple[int, int], sp.Matrix] = {}
        for i, j, blk in self.asm.square_blocks(
                hessian_blocks(placed.record.hessian, lam, self.convention)):
            if self.part.maps[i].cols and self.part.maps[j].cols:
                summed[(i, j)] = summed[(i, j)] + blk if (i, j) in summed else blk
        if not summed:
            return acc
        bodies = sorted({b for key in summed for b in key})
        cols, maps = padded_maps(self.part.maps, bodies)
        keys = list(summed)
        f = Field(*[maps[b] for b in bodies], *[summed[k] for k in keys])
        t = dict(zip(bodies, f.dms[: len(bodies)], strict=True))
        total = None
        for (i, j), blk in zip(keys, f.dms[len(bodies):], strict=True):
            term = t[i].transpose() * blk * t[j]
            total = term if total is None else total + term
        acc.add(cols, cols, f.matrix(total))
        return acc

    def survives(self, placed: Placed) -> bool:
        """Whether the item's Hessian is non-zero in ``q``, tested numerically at a generic
        point (the Hessian is linear in the reaction: one unit reaction per row)."""
        if placed.record.hessian is None:
            return False
        maps = [self._numeric_map(b) for b in range(self.asm.nbodies)]
        for r in range(placed.nrows):
            unit = sp.zeros(placed.nrows, 1)
            unit[r] = 1
            total = np.zeros((self.part.nq, self.part.nq))
            size = 0.0
            for i, j, blk in self.asm.square_blocks(
                    hessian_blocks(placed.record.hessian, unit, self.convention)):
                (ci, ti), (cj, tj) = maps[i], maps[j]
                if not ci or not cj:
                    continue
                b = self._numeric(blk)
                part = ti.T @ b @ tj
                total[np.ix_(ci, cj)] += part
                size = max(size, np.abs(ti).max() * np.abs(b).max() * np.abs(tj).max())
            if size and np.abs(total).max() > 1e-9 * size:
                return True
        return False

    @staticmethod
    def _numeric(m: sp.Matrix) -> np.ndarray:
        """``m`` at the generic point (the same value for the same symbol everywhere)."""
        point = generic_point(m.free_symbols)
        return np.array([float(sp.N(e.xreplace(point), 20)) if e.free_symbols or not
                         e.is_Rational else float(e) for e in m], dtype=float).reshape(m.shape)

    def _numeric_map(self, b: int) -> tuple[list[int], np.ndarray]:
        if not hasattr(self, "_maps"):
            self._maps: dict[int, tuple] = {}
        if b not in self._maps:
            m = self.part.maps[b]
            self._maps[b] = (list(m.cols), self._numeric(m.mat))
        return self._maps[b]

    # ------------------------------------------------------------ the elastic forces
    @cached_property
    def _generalized_load(self) -> sp.Matrix:
        """``T^T f`` (nq x 1)."""
        acc = Accumulator((self.part.nq, 1))
        for k, f in enumerate(self.asm.load_force):
            m = self.part.maps[k]
            if m.cols and any(e != 0 for e in f):
                acc.add(m.cols, (0,), product(m.mat.T, f))
        return acc.to_matrix(clean=False)

    @cached_property
    def _static_system(self) -> tuple[dict, list, sp.Matrix, sp.Matrix]:
        """``(known, unknown, A, rhs)``: the known elastic forces per item, the unknown
        (item, row) pairs, and ``A lam_u = rhs`` (reduced equilibrium, nq rows)."""
        nq = self.part.nq
        known: dict[int, sp.Matrix] = {}
        unknown: list[tuple[object, int]] = []
        rhs = -self._generalized_load
        for pl in self.asm.elastic:
            rec = pl.record
            lam = sp.zeros(pl.nrows, 1)
            red = self.reduced[id(pl)]
            for r in range(pl.nrows):
                if r in rec.known:
                    lam[r] = rec.known[r]
                elif any(e != 0 for e in rec.stiffness.row(r)):
                    unknown.append((pl, r))
            known[id(pl)] = lam
            if any(e != 0 for e in lam) and red.cols:
                rhs = rhs - red.dense(nq).T * lam
        cols = [self.reduced[id(pl)].dense(nq)[r, :].T for pl, r in unknown]
        A = sp.Matrix.hstack(*cols) if cols else sp.zeros(nq, 0)
        return known, unknown, A, rhs

    def check_equilibrium(self) -> None:
        """Raise :class:`StaticEquilibriumError` if no forces of the flexible items balance
        the static loads (a rank test at a generic point; nothing is solved)."""
        _, unknown, A, rhs = self._static_system
        if generic_zero(rhs):
            return
        if not unknown:
            self._unbalanced(rhs)
        if GenericMatrix(A.row_join(rhs)).rank() > GenericMatrix(A).rank():
            self._unbalanced_part(A, rhs)

    def _unbalanced_part(self, A: sp.Matrix, rhs: sp.Matrix) -> None:
        """Name the coordinates along which ``rhs`` leaves the range of ``A``."""
        a = GenericMatrix(A).values()
        b = GenericMatrix(rhs).values()[:, 0]
        x, *_ = np.linalg.lstsq(a, b, rcond=None)
        res = b - a @ x
        scale = max(np.abs(b).max(), 1e-300)
        bad = [self.part.names[i] for i in range(len(res)) if abs(res[i]) > 1e-9 * scale]
        raise StaticEquilibriumError(
            None, "the static loads are not in equilibrium in the reference configuration: "
                  f"unbalanced along {', '.join(bad) or 'some coordinate'} (nothing holds the "
                  "system there)")

    @cached_property
    def elastic_forces(self) -> dict[int, sp.Matrix]:
        """``id(Placed) -> lam_e`` (one value per row) of every elastic item."""
        nq = self.part.nq
        known, unknown, A, rhs = self._static_system
        if generic_zero(rhs) or not unknown:
            if not generic_zero(rhs):
                self._unbalanced(rhs)
            return {k: v.copy() for k, v in known.items()}
        if GenericMatrix(A).rank() == A.cols:
            rows = GenericMatrix(A).independent_rows()[0]
            lam_u = solve_exact(A.extract(rows, list(range(A.cols))), rhs.extract(rows, [0]))
            if GenericMatrix(A.row_join(rhs)).rank() > A.cols:
                self._unbalanced_part(A, rhs)
        else:
            K = Accumulator((nq, nq))
            by_item: dict[int, list[int]] = {}
            for pl, r in unknown:
                by_item.setdefault(id(pl), []).append(r)
            rows_of = {id(pl): pl for pl in self.asm.elastic}
            for key, rs in by_item.items():
                red = self.reduced[key]
                sub = ReducedRows(red.cols, red.mat.extract(rs, list(range(red.mat.cols))))
                K.add_congruence(sub, rows_of[key].record.stiffness.extract(rs, rs), sub)
            Km = K.to_matrix(clean=False)
            gk = GenericMatrix(Km)
            if gk.rank() < nq and GenericMatrix(Km.row_join(rhs)).rank() > gk.rank():
                raise StaticEquilibriumError(
                    None, "statically indeterminate, and the stiffness of the flexible items "
                          "does not fix the preloads either (a loaded mechanism, or redundant "
                          "rigid constraints)")
            # Where some coordinates have no stiffness but carry no load either, any
            # deflection along them is a solution and the forces are the same for all
            # (S H x = 0 on the null space of H^T S H): take the one with those at zero.
            keep = gk.independent_rows()[0]
            x = sp.zeros(nq, 1)
            x_keep = solve_exact(Km.extract(keep, keep), rhs.extract(keep, [0]))
            for k, i in enumerate(keep):
                x[i] = x_keep[k]
            lam_u = sp.zeros(len(unknown), 1)
            for k, (pl, r) in enumerate(unknown):
                rows_x = self.reduced[id(pl)].dense(nq) * x
                lam_u[k] = (pl.record.stiffness.row(r) * rows_x)[0]
        out = {k: v.copy() for k, v in known.items()}
        for k, (pl, r) in enumerate(unknown):
            out[id(pl)][r] = canonical(lam_u[k])
        return out

    def _unbalanced(self, residual: sp.Matrix) -> None:
        point = generic_point(residual.free_symbols)
        vals = [abs(complex(sp.N(e.xreplace(point), 20))) for e in residual]
        scale = max(vals + [1e-300])
        bad = [self.part.names[i] for i, v in enumerate(vals) if v > 1e-9 * scale]
        raise StaticEquilibriumError(
            None, "the static loads are not in equilibrium in the reference configuration: "
                  f"unbalanced along {', '.join(bad)} (nothing holds the system there)")

    # ------------------------------------------------------------ the constraint forces
    @cached_property
    def constraint_forces(self) -> dict[int, sp.Matrix]:
        """``id(Placed) -> lam_c`` of every holonomic constraint item."""
        asm = self.asm
        lam_e = self.elastic_forces
        # generalized force on each body that the constraints must balance: -(f + H^T lam_e)
        need: dict[int, sp.Matrix] = {k: -f for k, f in enumerate(asm.load_force)}
        for pl in asm.elastic:
            lam = lam_e[id(pl)]
            if all(e == 0 for e in lam):
                continue
            for b, blk in pl.blocks.items():
                need[b] = need[b] - blk.T * lam
        out: dict[int, sp.Matrix] = {}
        group_of = {b: g for g, bodies in enumerate(self.part.groups) for b in bodies}
        cons_of: dict[int, list] = {}
        for con in asm.constraints:
            if con.blocks:
                cons_of.setdefault(group_of[next(iter(con.blocks))], []).append(con)
        for g, cons in cons_of.items():
            bodies = self.part.groups[g]
            where = {b: i for i, b in enumerate(bodies)}
            cols, owners = [], []
            for con in cons:
                for r in range(con.nrows):
                    col = sp.zeros(6 * len(bodies), 1)
                    for b, blk in con.blocks.items():
                        col[6 * where[b] : 6 * where[b] + 6, 0] = blk[r, :].T
                    cols.append(col)
                    owners.append((con, r))
            Jt = sp.Matrix.hstack(*cols)
            r_vec = sp.Matrix.vstack(*[need[b] for b in bodies])
            keep = [k for k, (con, r) in enumerate(owners) if (id(con), r) not in self.dropped]
            lam = self._solve_columns(Jt, r_vec, keep)
            for con in cons:
                out[id(con)] = sp.zeros(con.nrows, 1)
            for k, (con, r) in enumerate(owners):
                out[id(con)][r] = canonical(lam[k])
        return out

    @staticmethod
    def _solve_columns(Jt: sp.Matrix, r: sp.Matrix, keep: list[int]) -> sp.Matrix:
        """``Jt lam = r`` with the columns ``keep`` independent; the others (redundant) share
        the reaction by least norm: ``lam = P (P^T P)^-1 lam_keep``, ``Jt = Jt_keep P^T``."""
        Jk = Jt.extract(list(range(Jt.rows)), keep)
        rows = GenericMatrix(Jk).independent_rows()[0]
        lam_k = solve_exact(Jk.extract(rows, list(range(len(keep)))), r.extract(rows, [0]))
        if len(keep) == Jt.cols:
            return lam_k
        square = Jk.extract(rows, list(range(len(keep))))
        P = sp.zeros(Jt.cols, len(keep))
        for k, c in enumerate(keep):
            P[c, k] = 1
        redundant = [c for c in range(Jt.cols) if c not in keep]
        # one exact factorization for all the redundant columns (not one per column)
        X = solve_exact(square, Jt.extract(rows, redundant))
        for k, c in enumerate(redundant):
            P[c, :] = X[:, k].T
        return P * solve_exact(P.T * P, lam_k)


def item_preloads(statics: Statics) -> dict[str, sp.Matrix]:
    """Static force of each constraint and flexible item, in its own rows (EoM's preload)."""
    out = {}
    cf = statics.constraint_forces
    for pl in statics.asm.constraints:
        out[pl.name] = cf[id(pl)]
    ef = statics.elastic_forces
    for pe in statics.asm.elastic:
        out[pe.name] = ef[id(pe)]
    return out


def statics_of(system: System) -> Statics:
    """The static problem of ``system`` (default coordinates; preloads do not depend on them)."""
    asm = assemble(system)
    part, dropped = partition(asm, default_preference(asm))
    reduced = {id(pl): part.rows(pl.blocks, pl.nrows) for pl in asm.elastic}
    return Statics(asm, part, reduced, dropped)
