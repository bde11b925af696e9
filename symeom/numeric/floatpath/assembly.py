"""The assembly of a numeric system as float arrays over all body coordinates.

The items and :func:`symeom.symbolic.assembly.assemble` are the exact path's:
every item gives its contributions as small exact matrices of numbers, and
here each is turned into floats once and scattered into arrays over the ``6 N``
body coordinates ``p`` (per body ``x, y, z, roll, pitch, yaw``).  Dense arrays
are cheap at this size (a few hundred coordinates) and keep the float path's
algebra to plain NumPy products.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp

from ...errors import ModelError
from ...items import GROUND
from ...items.api import (
    Constraint,
    Context,
    Elastic,
    Inertia,
    Input,
    LagStates,
    Output,
    StaticLoad,
)
from ...symbolic.assembly import Assembly, Placed, carried_velocities
from .contributions import Fallback, FloatRecord, geometry, twin_records

__all__ = ["FloatAssembly", "FloatItem", "as_float", "float_assembly"]


def as_float(m: Any) -> np.ndarray:
    """A SymPy matrix (or number) of numbers as a float array."""
    if isinstance(m, np.ndarray):
        return m
    if isinstance(m, float | int):
        return np.asarray(float(m))
    if isinstance(m, sp.MatrixBase):
        rep = getattr(m, "_rep", None)  # SymPy's DomainMatrix of a dense matrix: fast
        if rep is None:
            return np.array([float(e) for e in m], dtype=float).reshape(m.shape)
        K = rep.domain
        if K.is_QQ or K.is_ZZ:  # the common case: rationals, read without SymPy numbers
            return np.array([float(x) for x in rep.to_list_flat()],
                            dtype=float).reshape(m.shape)
        out = np.zeros(m.shape)
        for (i, j), x in rep.to_dok().items():
            out[i, j] = _number(K.to_sympy(x))
        return out
    if isinstance(m, sp.Rational):
        return np.asarray(m.p / m.q)  # correctly rounded, as float(m)
    return np.asarray(_number(m))


class NotANumber(TypeError):
    """An entry holds a symbol: the float path needs numbers."""


def _number(e: Any) -> float:
    try:
        return float(e)
    except TypeError:
        raise NotANumber(", ".join(sorted(s.name for s in sp.sympify(e).free_symbols))) \
            from None


@dataclass(eq=False)
class FloatItem:
    """One placed contribution: its rows over ``p`` and the velocity rows on ``p``."""

    placed: Any
    rows: np.ndarray
    vrows: np.ndarray | None = None
    bodies: tuple[int, ...] = ()

    @property
    def record(self) -> Any:
        return self.placed.record

    @property
    def name(self) -> str:
        return self.placed.name


@dataclass
class FloatAssembly:
    """Float arrays of an :class:`~symeom.symbolic.assembly.Assembly` (``n = 6 N``).

    Attributes
    ----------
    mass, damping, stiffness : ndarray (n, n)
        The bodies' ``mass``, ``mass V + momentum`` and ``momentum V`` (body frame).
    load : ndarray (n,)
        Static loads at the centres of mass [N, N m]; an entry below 64 ulps of the
        loads' magnitudes summed into it is a rounding of zero and set to zero.
    load_stiffness : ndarray (n, n)
    constraints, nonholonomic, elastic, inputs, outputs : list of FloatItem
    convention : str
        The derivation's convention (the point items' tangent stiffness depends on it).
    """

    asm: Assembly
    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    load: np.ndarray
    load_stiffness: np.ndarray
    constraints: list[FloatItem] = field(default_factory=list)
    nonholonomic: list[FloatItem] = field(default_factory=list)
    elastic: list[FloatItem] = field(default_factory=list)
    inputs: list[FloatItem] = field(default_factory=list)
    outputs: list[FloatItem] = field(default_factory=list)

    velocities: list = field(default_factory=list)
    convention: str = "consistent"

    @property
    def n(self) -> int:
        return self.mass.shape[0]

    def velocity(self, body: str) -> np.ndarray:
        """Nominal velocity of a body [m/s] (ground: zero)."""
        k = self.asm.index(body)
        return np.zeros(3) if k is None else self.velocities[k]


def _rows(blocks: dict, nrows: int, n: int) -> np.ndarray:
    out = np.zeros((nrows, n))
    for b, blk in blocks.items():
        out[:, 6 * b : 6 * b + 6] = as_float(blk)
    return out


def _velocity_rows(fa: FloatAssembly, kin: list, bodies: Any, relative: Any, rows: np.ndarray,
                   convention: str) -> np.ndarray | None:
    """:func:`symeom.symbolic.assembly.velocity_rows` over ``p`` in floats (None: zero)."""
    asm = fa.asm
    if convention == "eom":
        out, any_ = np.zeros_like(rows), False
        for b in bodies:
            if kin[b] is not None:
                sl = slice(6 * b, 6 * b + 6)
                out[:, sl] = rows[:, sl] @ kin[b]
                any_ = True
        return out if any_ else None
    if relative is None:
        return None
    b1, b2, bf = relative
    frame = asm.index(b2 if b1 == GROUND else b1)
    dv = fa.velocity(b1) - fa.velocity(b2)
    nf = bf.shape[0]
    if not nf or frame is None or not np.any(dv):
        return None
    x, y, z = dv
    out = np.zeros_like(rows)
    out[:nf, 6 * frame + 3 : 6 * frame + 6] = as_float(bf) @ np.array(
        [[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return out


@dataclass(eq=False)
class _TwinPlaced:
    """A float contribution in the place of an exact ``Placed``."""

    record: object
    name: str


#: The exact assembly's per-body matrices, unused here (the arrays below hold them).
_Z66, _Z61 = sp.ImmutableDenseMatrix.zeros(6, 6), sp.ImmutableDenseMatrix.zeros(6, 1)

_KINDS = {"constraint": "constraints", "nonholonomic": "nonholonomic", "elastic": "elastic",
          "input": "inputs", "output": "outputs"}


def float_assembly(system: Any, convention: str) -> FloatAssembly:
    """The system's contributions as float arrays over the body coordinates.

    The common items give them in floats (:mod:`.contributions`); every other item
    (or any item in an unusual case) gives its exact contributions, converted.

    Raises
    ------
    ModelError
        As :func:`symeom.symbolic.assembly.assemble` (unsupported item, unknown actuator);
        the items' own errors.
    NotANumber
        If some contribution still holds a symbol (the float path needs numbers).
    """
    bodies = system.bodies
    nb = len(bodies)
    n = 6 * nb
    asm = Assembly(system, bodies, [_Z66] * nb, [_Z66] * nb, [_Z66] * nb, [_Z61] * nb)
    ctx = Context(bodies)
    geo = geometry(bodies, as_float, ctx)
    mass, damping, stiffness = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    fa = FloatAssembly(asm, mass, damping, stiffness, np.zeros(n), np.zeros((n, n)),
                       convention=convention)
    fa.velocities = [_vec3(b.velocity) for b in bodies]
    kin: list = [None] * nb
    placed: list = []  # (kind, placed, blocks by index, relative)
    load_size = np.zeros(n)  # the sum of the loads' magnitudes, entry by entry

    def inertia(k: int, ms: Any, mo: Any, v: Any) -> None:
        sl = slice(6 * k, 6 * k + 6)
        mass[sl, sl], damping[sl, sl], stiffness[sl, sl] = ms, ms @ v + mo, mo @ v
        kin[k] = v if np.any(v) else None

    for item in system.items:
        try:
            recs = twin_records(item, geo)
        except Fallback:
            recs = None
        if recs is not None:
            for rec in recs:
                if rec.kind == "inertia":
                    inertia(asm.body_index(item.name), rec.mass, rec.momentum, rec.kinematics)
                    continue
                if rec.kind == "load":  # force in ``mass``, blocks in ``stiffness``
                    k = asm.body_index(item.body)
                    force = np.asarray(rec.mass)
                    fa.load[6 * k : 6 * k + 6] += force
                    load_size[6 * k : 6 * k + 6] += np.abs(force)
                    for i, j, blk in asm.square_blocks(rec.stiffness):
                        fa.load_stiffness[6 * i : 6 * i + 6, 6 * j : 6 * j + 6] += blk
                    continue
                blocks: dict[int, np.ndarray] = {}
                for b, blk in rec.blocks.items():
                    kb = asm.index(b)
                    if kb is not None:
                        blocks[kb] = blocks[kb] + blk if kb in blocks else blk
                # named as its owner: the item, or a wing's stall signal
                owner = getattr(rec.item, "name", item.name)
                placed.append((_KINDS[rec.kind], _TwinPlaced(rec, owner), blocks, rec.nrows,
                               rec.relative))
            continue
        contribute = getattr(item, "contributions", None)
        if contribute is None:
            raise ModelError(getattr(item, "name", None),
                             f"unsupported item type {type(item).__name__} (it has no "
                             "contributions(ctx) method)")
        for rec in contribute(ctx):
            if isinstance(rec, Inertia):
                inertia(asm.body_index(rec.body.name), *(as_float(m) for m in
                                                   (rec.mass, rec.momentum, rec.kinematics)))
            elif isinstance(rec, StaticLoad):
                k = asm.body_index(rec.body)
                f0 = as_float(rec.force)[:, 0]
                fa.load[6 * k : 6 * k + 6] += f0
                load_size[6 * k : 6 * k + 6] += np.abs(f0)
                for i, j, blk in asm.square_blocks(rec.stiffness):
                    fa.load_stiffness[6 * i : 6 * i + 6, 6 * j : 6 * j + 6] += as_float(blk)
            elif isinstance(rec, Constraint | Elastic | Input | Output):
                pl: Any = Placed(rec, asm.blocks_of(rec.rows), rec.rows.nrows)
                kind = ("inputs" if isinstance(rec, Input) else "outputs"
                        if isinstance(rec, Output) else "elastic" if isinstance(rec, Elastic)
                        else "constraints" if rec.holonomic else "nonholonomic")
                placed.append((kind, pl, pl.blocks, pl.nrows, rec.rows.relative))
            elif isinstance(rec, LagStates):
                raise ModelError(item.name, "has lag states (an unsteady wing's lift lag), "
                                            "which the float path does not carry: derive "
                                            "this model with symeom.derive")
            else:
                raise ModelError(item.name, f"unknown contribution {type(rec).__name__}")
    # loads that cancel (a wing's trim lift and the weight, each rounded on its own) leave
    # a rounding of their size: zero, as in exact arithmetic
    fa.load[np.abs(fa.load) <= 64 * np.finfo(float).eps * load_size] = 0.0
    carried = carried_velocities(bodies, [
        (set(blocks), _holds_ground(pl.record)) for kind, pl, blocks, _, _ in placed
        if kind == "constraints"])
    for k, v0 in carried.items():
        fa.velocities[k] = _vec3(v0)
    for kind, pl, blocks, nrows, relative in placed:
        it = FloatItem(pl, _rows(blocks, nrows, n), bodies=tuple(sorted(blocks)))
        if kind in ("nonholonomic", "elastic", "outputs"):
            it.vrows = _velocity_rows(fa, kin, blocks, relative, it.rows, convention)
        getattr(fa, kind).append(it)
    names = [a.name for a in fa.inputs]
    for s in fa.outputs:
        if s.record.actuator is not None and s.record.actuator not in names:
            raise ModelError(s.name, f"unknown actuator '{s.record.actuator}'")
    return fa


def _holds_ground(record: Any) -> bool:
    """Whether a constraint record (a float twin's or an item's own) acts on ground."""
    if isinstance(record, FloatRecord):
        return GROUND in record.blocks
    return any(b == GROUND for b, _ in record.rows.blocks)


def _vec3(m: Any) -> np.ndarray:
    return as_float(m).reshape(3)
