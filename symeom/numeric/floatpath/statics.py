"""Static equilibrium and tangent stiffness in floating point.

The exact path's :class:`symeom.symbolic.preload.Statics`, in NumPy: the
unknown elastic forces from ``T^T H_u^T lam_u = -T^T f`` (determinate) or from
the linear static problem with the items' stiffness (indeterminate); the
constraint forces from ``J^T lam_c = -(f + H^T lam_e)``, redundant ones shared
by least norm (the pseudo-inverse; without redundancy a square solve refined
once by least squares); the same
:class:`~symeom.errors.StaticEquilibriumError` where no forces balance the loads.
Indeterminate systems are solved as the forces of least complementary energy
(``lam_u = W pinv(T^T H_u^T W) rhs``, ``W W^T = S_u``), which are the exact
path's ``S_u H_u T x`` for any solution ``x`` of its stiffness problem, without
forming that problem's squared condition.  Entries of ``T^T H^T`` and ``T^T f``
below ``NOISE`` of their Cauchy-Schwarz bound are roundings of zero and are
zeroed before any rank decision (the float ``T`` is accurate to ~1e-13 of its
columns where coordinates are badly scaled; kept, such a row of noise passes the
equilibrated rank test as independent).  The static problem is solved only when some
item's Hessian survives the reduction, as in the exact path.  Zero tests are
relative to the size of the loads (``1e-9``, as the exact path's numeric
branch).
"""

from __future__ import annotations

from functools import cached_property
from typing import Any

import numpy as np

from ...errors import StaticEquilibriumError
from .assembly import as_float
from .hessians import float_hessian
from .rank import column_norms, independent_rows, rank

__all__ = ["FloatStatics"]

ZERO = 1e-9
#: Size, relative to its Cauchy-Schwarz bound, below which an entry of ``T^T H^T`` or
#: ``T^T f`` is a rounding of zero.
NOISE = 1e-11
#: Size, relative to the largest constraint reaction, below which a reaction from the
#: pseudo-inverse is a rounding of zero.
ZERO_REACTION = 1e-10


class FloatStatics:
    """The static problem of one float derivation (see the module docstring)."""

    def __init__(self, fa: Any, part: Any, dropped: list[Any]) -> None:
        self.fa, self.part = fa, part
        self.dropped = {(id(p), r) for p, r in dropped}
        self.asm = fa.asm

    @cached_property
    def unloaded(self) -> bool:
        if np.any(self.fa.load != 0):
            return False
        return all(v == 0 for it in self.fa.elastic for v in it.record.known.values())

    def reduced_hessian(self, item: Any, lam: np.ndarray) -> tuple[np.ndarray, float]:
        """The item's tangent stiffness for reaction ``lam`` in ``q``, ``sum T_i^T H_ij T_j``
        over its body blocks, and the size of its terms (for zero tests)."""
        nq = self.part.nq
        if not np.any(lam):
            return np.zeros((nq, nq)), 0.0
        terms = float_hessian(item.record.hessian, np.asarray(lam, dtype=float), as_float,
                              self.fa.convention)
        index = self._moving_index
        slot: dict[int, int] = {}
        placed = []
        for rb, r0, cb, c0, m in terms:
            i, j = index.get(rb), index.get(cb)
            if i is None or j is None:
                continue  # ground, or a body the coordinates do not move
            placed.append((6 * slot.setdefault(i, len(slot)) + r0,
                           6 * slot.setdefault(j, len(slot)) + c0, m))
        if not placed:
            return np.zeros((nq, nq)), 0.0
        H = np.zeros((6 * len(slot), 6 * len(slot)))
        for r, c, m in placed:
            H[r : r + m.shape[0], c : c + m.shape[1]] += m
        Tb = np.vstack([self._body_T[i] for i in slot])
        t = float(np.abs(Tb).max())
        return Tb.T @ H @ Tb, t * float(np.abs(H).max()) * t

    @cached_property
    def _body_T(self) -> list[np.ndarray]:
        T = self.part.T
        return [T[6 * k : 6 * k + 6] for k in range(T.shape[0] // 6)]

    @cached_property
    def _moving_index(self) -> dict[str, int]:
        """Index of every body that some coordinate moves, by name."""
        return {b.name: k for k, b in enumerate(self.asm.bodies) if np.any(self._body_T[k])}

    def survives(self, item: Any) -> bool:
        """Whether the item's Hessian is non-zero in ``q``.

        The Hessian is linear in the reaction, so it vanishes for every reaction exactly
        when it vanishes at a generic one: one evaluation at fixed, unrelated weights
        of the rows (a cancellation between rows there would need the weights to be
        tuned to the geometry)."""
        if item.record.hessian is None:
            return False
        nrows = item.rows.shape[0]
        generic = 0.5 + (np.arange(1, nrows + 1) * 0.6180339887498949) % 1.0
        h, size = self.reduced_hessian(item, generic)
        return bool(size and np.abs(h).max() > ZERO * size)

    # ------------------------------------------------------------ the elastic forces
    @cached_property
    def _static_system(self) -> tuple[dict[int, np.ndarray], list[tuple[Any, int]], np.ndarray,
                                      np.ndarray]:
        T = self.part.T
        rhs = -(T.T @ self.fa.load)
        known, unknown = {}, []
        for it in self.fa.elastic:
            rec = it.record
            lam = np.zeros(it.rows.shape[0])
            stiff = as_float(rec.stiffness)
            for r in range(lam.size):
                if r in rec.known:
                    lam[r] = float(rec.known[r])
                elif np.any(stiff[r]):
                    unknown.append((it, r))
            known[id(it)] = lam
            if np.any(lam):
                rhs = rhs - T.T @ (it.rows.T @ lam)
        A = np.column_stack([T.T @ it.rows[r] for it, r in unknown]) if unknown else \
            np.zeros((self.part.nq, 0))
        # Rounding of zeros: T comes from a float null-space solve (relative error up to
        # ~1e-13 of its columns where the coordinates are badly scaled), so an entry that
        # is zero in exact arithmetic (a vertical spring's force along the chassis' y, by
        # left-right cancellation) is noise of that size relative to the Cauchy-Schwarz
        # bound |T_i| |row_j|.  Left in, the rank tests below (which equilibrate rows)
        # would count such a row as independent and solve on noise.
        t_norm = column_norms(T)
        if unknown:
            r_norm = np.array([np.linalg.norm(it.rows[r]) for it, r in unknown])
            A[np.abs(A) <= NOISE * np.outer(t_norm, r_norm)] = 0.0
        f_norm = float(np.linalg.norm(self.fa.load)) + sum(
            float(np.linalg.norm(it.rows.T @ lam)) for it in self.fa.elastic
            if np.any(lam := known[id(it)]))
        rhs[np.abs(rhs) <= NOISE * t_norm * f_norm] = 0.0
        return known, unknown, A, rhs

    def _scale(self) -> float:
        T = self.part.T
        f = np.abs(self.fa.load).max() * (np.abs(T).max() if T.size else 1.0)
        known = [abs(float(v)) for it in self.fa.elastic for v in it.record.known.values()]
        return max([f] + known + [1e-300])

    def _zero(self, v: np.ndarray) -> bool:
        return not v.size or float(np.abs(v).max()) <= ZERO * self._scale()

    def check_equilibrium(self) -> None:
        _, unknown, A, rhs = self._static_system
        if self._zero(rhs):
            return
        if not unknown:
            self._unbalanced(rhs)
        if rank(np.column_stack([A, rhs])) > rank(A):
            self._unbalanced_part(A, rhs)

    def _unbalanced_part(self, A: np.ndarray, rhs: np.ndarray) -> None:
        x, *_ = np.linalg.lstsq(A, rhs, rcond=None)
        self._unbalanced(rhs - A @ x, np.abs(rhs).max())

    def _unbalanced(self, res: np.ndarray, scale: float | None = None) -> None:
        scale = max(np.abs(res).max() if scale is None else scale, 1e-300)
        bad = [self.part.names[i] for i in range(len(res)) if abs(res[i]) > ZERO * scale]
        raise StaticEquilibriumError(
            None, "the static loads are not in equilibrium in the reference configuration: "
                  f"unbalanced along {', '.join(bad) or 'some coordinate'} (nothing holds the "
                  "system there)")

    @cached_property
    def elastic_forces(self) -> dict[int, np.ndarray]:
        """``id(FloatItem) -> lam_e`` of every elastic item."""
        known, unknown, A, rhs = self._static_system
        out = {k: v.copy() for k, v in known.items()}
        if self._zero(rhs) or not unknown:
            if not self._zero(rhs):
                self._unbalanced(rhs)
            return out
        nq = self.part.nq
        if rank(A) == A.shape[1]:
            if rank(np.column_stack([A, rhs])) > A.shape[1]:
                self._unbalanced_part(A, rhs)
            rows = independent_rows(A)[0]
            lam_u = np.linalg.solve(A[rows], rhs[rows])
        else:
            K = np.zeros((nq, nq))
            by_item: dict[int, list] = {}
            for k, (it, r) in enumerate(unknown):
                by_item.setdefault(id(it), [it, [], []])[1].append(r)
                by_item[id(it)][2].append(k)
            for it, rs, ks in by_item.values():
                H = A[:, ks].T
                K += H.T @ as_float(it.record.stiffness)[np.ix_(rs, rs)] @ H
            rk = rank(K)
            if rk < nq and rank(np.column_stack([K, rhs])) > rk:
                raise StaticEquilibriumError(
                    None, "statically indeterminate, and the stiffness of the flexible items "
                          "does not fix the preloads either (a loaded mechanism, or redundant "
                          "rigid constraints)")
            W = _stiffness_root(by_item.values(), len(unknown))
            if W is not None:
                lam_u = _least_complementary_energy(A, W, rhs)
            else:
                lam_u = self._solve_stiffness(K, A, rhs, by_item, len(unknown))
        for k, (it, r) in enumerate(unknown):
            out[id(it)][r] = lam_u[k]
        return out

    @staticmethod
    def _solve_stiffness(K: np.ndarray, A: np.ndarray, rhs: np.ndarray, by_item: dict,
                         n: int) -> np.ndarray:
        """The exact path's recipe as it is, for an indefinite stiffness: ``K x = rhs`` on
        the independent rows of ``K``, the other coordinates at zero, ``lam_u = S H x``."""
        keep = independent_rows(K)[0]
        x = np.zeros(K.shape[0])
        x[keep] = np.linalg.solve(K[np.ix_(keep, keep)], rhs[keep])
        lam_u = np.zeros(n)
        for it, rs, ks in by_item.values():
            lam_u[ks] = as_float(it.record.stiffness)[np.ix_(rs, rs)] @ (A[:, ks].T @ x)
        return lam_u

    # ------------------------------------------------------------ the constraint forces
    @cached_property
    def constraint_forces(self) -> dict[int, np.ndarray]:
        """``id(FloatItem) -> lam_c`` of every holonomic constraint."""
        fa = self.fa
        need = -fa.load.copy()
        lam_e = self.elastic_forces
        for it in fa.elastic:
            lam = lam_e[id(it)]
            if np.any(lam):
                need -= it.rows.T @ lam
        cons = fa.constraints
        if not cons:
            return {}
        Jt = np.vstack([c.rows for c in cons]).T
        # Redundant constraints share by least norm, as the exact path's
        # ``P (P^T P)^-1 lam_keep`` (which is the least-norm solution of ``J^T lam = need``
        # whichever rows are declared redundant): the pseudo-inverse, with singular values
        # below 1e-10 of the largest taken as zero (rounding of the geometry is ~1e-16).
        owners = [(c, r) for c in cons for r in range(c.rows.shape[0])]
        if all((id(c.placed), r) not in self.dropped for c, r in owners):
            # determinate: a square solve keeps structural zeros exact (a symmetric
            # vehicle's lateral reactions), which an SVD smears to roundings; one step of
            # refinement on all the rows by least squares recovers the digits a badly
            # conditioned choice of rows loses (1e-8 on the full cars)
            rows = independent_rows(Jt)[0]
            lam = np.linalg.solve(Jt[rows], need[rows])
            step, *_ = np.linalg.lstsq(Jt, need - Jt @ lam, rcond=1e-10)
            step[(lam == 0) & (np.abs(step) <= ZERO_REACTION * np.abs(lam).max(initial=0.0))] = 0
            lam = lam + step
        else:
            lam, *_ = np.linalg.lstsq(Jt, need, rcond=1e-10)
            lam[np.abs(lam) <= ZERO_REACTION * np.abs(lam).max(initial=0.0)] = 0.0
        out, k = {}, 0
        for c in cons:
            nr = c.rows.shape[0]
            out[id(c)] = lam[k : k + nr]
            k += nr
        return out

    def tangent_stiffness(self) -> np.ndarray:
        """The surviving items' Hessians in ``q``, summed (nq x nq)."""
        total = np.zeros((self.part.nq, self.part.nq))
        if self.unloaded:
            return total
        for it in self.fa.constraints + self.fa.elastic:
            if not self.survives(it):
                continue
            constraint = any(it is c for c in self.fa.constraints)
            forces = self.constraint_forces if constraint else self.elastic_forces
            total += self.reduced_hessian(it, forces[id(it)])[0]
        return total

    def preloads(self) -> dict[str, np.ndarray]:
        """Static force of each constraint and flexible item, in its own rows."""
        out = {it.name: self.constraint_forces[id(it)] for it in self.fa.constraints}
        out.update({it.name: self.elastic_forces[id(it)] for it in self.fa.elastic})
        return out


def _row_scale(a: np.ndarray) -> np.ndarray:
    """One over the largest entry of each row (one for a zero row)."""
    m = np.abs(a).max(axis=1) if a.size else np.ones(a.shape[0])
    m[m == 0] = 1.0
    return 1.0 / m


def _stiffness_root(items: Any, n: int) -> np.ndarray | None:
    """``W`` with ``W W^T = S_u`` (block by item, from the symmetric eigen-decomposition),
    or None if some block is not symmetric positive semi-definite."""
    W = np.zeros((n, n))
    for it, rs, ks in items:
        S = as_float(it.record.stiffness)[np.ix_(rs, rs)]
        size = float(np.abs(S).max())
        if np.abs(S - S.T).max() > 1e-12 * size:
            return None
        w, V = np.linalg.eigh((S + S.T) / 2)
        if w.min() < -1e-12 * size:
            return None
        W[np.ix_(ks, ks)] = V * np.sqrt(np.clip(w, 0.0, None))
    return W


def _least_complementary_energy(A: np.ndarray, W: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """The exact path's ``lam_u = S H x`` with ``(H^T S H) x = rhs``, as the forces of least
    complementary energy ``lam^T S^-1 lam / 2`` among those in equilibrium.

    With ``S = W W^T`` and ``B = A W``, ``lam = W y`` where ``y = B^T x`` is the least-norm
    solution of ``B y = rhs`` (whatever solution ``x`` the exact path picks): a truncated
    SVD of ``B``, never of ``K = B B^T`` (whose condition is the square, 1e16 for a car
    whose coordinates are scaled by 1e5).  Scaling the rows of ``B y = rhs`` leaves its
    solutions, hence the least-norm one, unchanged: so the rows are equilibrated, and the
    rank is the scale-free one of :func:`.rank.rank`."""
    B = A @ W
    r = rank(B)
    if r == 0:
        return np.zeros(A.shape[1])
    Dr = _row_scale(B)
    U, sv, Vt = np.linalg.svd(Dr[:, None] * B, full_matrices=False)
    y = Vt[:r].T @ ((U[:, :r].T @ (Dr * rhs)) / sv[:r])
    return W @ y
