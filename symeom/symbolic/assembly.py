"""Assembly: collect the items' contributions, body by body.

Coordinates are EoM's: per body ``[x, y, z, roll, pitch, yaw]``, small global
perturbations from the reference configuration (rotations about the global
axes).  Each item says what it contributes (:mod:`symeom.items.api`);
this module only gathers the records by kind, keeps every block attached to
the body it belongs to (bodies by index, ground dropped: its coordinates are
zero), and checks what concerns the whole system.  It knows no item types,
and it never builds a matrix over all the bodies.

Velocities across items (dampers, nonholonomic points, body-frame sensors)
are ``rows * p' + vrows * p``; ``vrows`` depends on the convention (see
:func:`velocity_rows`).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Generic, TypeVar

import sympy as sp

from ..errors import ModelError
from ..items import GROUND, Body
from ..items._geometry import skew
from ..items.api import (
    Block,
    Constraint,
    Context,
    Elastic,
    Inertia,
    Input,
    Item,
    LagStates,
    Named,
    Output,
    Rows,
    StaticLoad,
)
from ..parameters import signal_name
from .system import System

COORDINATE_SUFFIXES = ("x", "y", "z", "roll", "pitch", "yaw")
COORDINATE_UNITS = ("m", "m", "m", "rad", "rad", "rad")

#: Blocks of an item's rows per body index (ground dropped).
BodyBlocks = dict[int, sp.Matrix]


#: The kinds of contribution that carry rows (placed on the bodies they touch).
RowRecord = TypeVar("RowRecord", Constraint, Elastic, Input, Output)


@dataclass
class Placed(Generic[RowRecord]):
    """A contribution with its row blocks keyed by body index (ground dropped)."""

    record: RowRecord
    blocks: BodyBlocks
    nrows: int

    @property
    def item(self) -> Item | Named:
        return self.record.item

    @property
    def name(self) -> str:
        return self.record.item.name


@dataclass
class Assembly:
    """The system's contributions, per body.

    Attributes
    ----------
    bodies : list of Body
        In definition order (ground excluded).
    mass, momentum, kinematics : list of Matrix
        Per body, 6x6: mass block, nominal momentum (added to damping), EoM's
        ``V`` block of ``w = p' + V p``.
    load_force : list of Matrix
        Per body, 6x1 static load at the centre of mass.
    load_stiffness : list of (int, int, Matrix)
        Load-stiffness blocks by (row body, column body).
    constraints, nonholonomic, elastic, inputs, outputs : list of Placed
    lag_states : list of LagStates
        First-order states of items (a wing's lift lag), see :mod:`.lag`.
    """

    system: System
    bodies: list
    mass: list[sp.Matrix]
    momentum: list[sp.Matrix]
    kinematics: list[sp.Matrix]
    load_force: list[sp.Matrix]
    load_stiffness: list[tuple[int, int, sp.Matrix]] = field(default_factory=list)
    constraints: list[Placed[Constraint]] = field(default_factory=list)
    nonholonomic: list[Placed[Constraint]] = field(default_factory=list)
    elastic: list[Placed[Elastic]] = field(default_factory=list)
    inputs: list[Placed[Input]] = field(default_factory=list)
    outputs: list[Placed[Output]] = field(default_factory=list)
    lag_states: list[LagStates] = field(default_factory=list)

    def __post_init__(self) -> None:
        self._index = {b.name: k for k, b in enumerate(self.bodies)}
        self._carried: dict[int, sp.Matrix] | None = None

    @property
    def nbodies(self) -> int:
        return len(self.bodies)

    @property
    def coordinate_names(self) -> list[str]:
        return [f"{signal_name(b.name)}_{s}" for b in self.bodies for s in COORDINATE_SUFFIXES]

    def index(self, body: str) -> int | None:
        """Index of a body; None for ground."""
        return None if body == GROUND else self._index[body]

    def body_index(self, body: str) -> int:
        """Index of a body that is not ground."""
        return self._index[body]

    def place(self, record: RowRecord) -> Placed[RowRecord]:
        """A row-carrying record with its blocks keyed by body index."""
        return Placed(record, self.blocks_of(record.rows), record.rows.nrows)

    def velocity(self, body: str) -> sp.Matrix:
        """Nominal velocity of a body: its own, or the one its constraints carry it at
        (:func:`carried_velocities`); zero for ground."""
        if body == GROUND:
            return sp.zeros(3, 1)
        if self._carried is None:
            self._carried = carried_velocities(
                self.bodies, [(set(c.blocks), any(b == GROUND for b, _ in c.record.rows.blocks))
                              for c in self.constraints])
        k = self._index[body]
        return self._carried.get(k, self.bodies[k].velocity)

    def blocks_of(self, rows: Rows) -> BodyBlocks:
        """Row blocks keyed by body index, ground dropped, same body summed."""
        out: BodyBlocks = {}
        for b, blk in rows.blocks:
            k = self.index(b)
            if k is None:
                continue
            out[k] = out[k] + blk if k in out else blk
        return out

    def square_blocks(self, blocks: Iterable[Block]) -> list[tuple[int, int, sp.Matrix]]:
        """(row body, column body, 6x6) blocks by index, any block touching ground dropped."""
        out = []
        for rb, cb, blk in blocks:
            i, j = self.index(rb), self.index(cb)
            if i is not None and j is not None:
                out.append((i, j, blk))
        return out


def assemble(system: System) -> Assembly:
    """Collect every item's contributions, per body.

    Raises
    ------
    ModelError
        (and subclasses) naming the item: unknown body, zero length, bad axis,
        negative mass, non-positive-definite inertia.
    """
    bodies = system.bodies
    n = len(bodies)
    ctx = Context(bodies)
    z6 = sp.zeros(6, 6)
    asm = Assembly(system, bodies, [z6] * n, [z6] * n, [z6] * n, [sp.zeros(6, 1)] * n)
    for item in system.items:
        contribute = getattr(item, "contributions", None)
        if contribute is None:
            raise ModelError(getattr(item, "name", None),
                             f"unsupported item type {type(item).__name__} (it has no "
                             "contributions(ctx) method)")
        for rec in contribute(ctx):
            if isinstance(rec, Inertia):
                k = asm.body_index(rec.body.name)
                asm.mass[k], asm.momentum[k], asm.kinematics[k] = (rec.mass, rec.momentum,
                                                                   rec.kinematics)
            elif isinstance(rec, StaticLoad):
                k = asm.body_index(rec.body)
                asm.load_force[k] = _add_loads(asm.load_force[k], rec.force)
                asm.load_stiffness += asm.square_blocks(rec.stiffness)
            elif isinstance(rec, Constraint):
                (asm.constraints if rec.holonomic else asm.nonholonomic).append(asm.place(rec))
            elif isinstance(rec, Elastic):
                asm.elastic.append(asm.place(rec))
            elif isinstance(rec, Input):
                asm.inputs.append(asm.place(rec))
            elif isinstance(rec, Output):
                asm.outputs.append(asm.place(rec))
            elif isinstance(rec, LagStates):
                asm.lag_states.append(rec)
            else:
                raise ModelError(item.name, f"unknown contribution {type(rec).__name__}")
    actuator_names = [a.name for a in asm.inputs]
    for s in asm.outputs:
        if s.record.actuator is not None and s.record.actuator not in actuator_names:
            raise ModelError(s.name, f"unknown actuator '{s.record.actuator}'")
    return asm


def _at_rest_massless(body: Body) -> bool:
    return (body.mass == 0 and all(i == 0 for i in body.inertia)
            and all(e == 0 for e in body.velocity) and all(e == 0 for e in body.angular_velocity))


def carried_velocities(bodies: list, links: Iterable[tuple[set[int], bool]]
                       ) -> dict[int, sp.Matrix]:
    """The nominal velocity of the massless bodies at rest that their constraints carry.

    A massless body declared at rest moves as its constraints make it
    (:mod:`.nominal`): a suspension arm pinned to a chassis and an upright that both
    move at ``v0`` moves at ``v0``.  So a damper between the arm and the chassis has no
    relative speed, and the consistent convention must not see one (at rest, the arm
    would seem to fall behind the chassis at ``v0``: a speed-dependent stiffness
    ``c b_f [v0]x`` on the arm's rotation).  A group of such bodies, joined by
    constraints (``links``: the body indices of each constraint and whether it holds
    ground) only to bodies that all translate at one velocity ``v0 != 0`` without
    spin, moves at ``v0``; a group that touches ground, or bodies with different
    motions or a spin (a contact patch between a wheel and the road), keeps its
    declared rest.

    Returns
    -------
    dict
        Body index -> ``v0`` (3x1), for the carried bodies only.
    """
    free = {k for k, b in enumerate(bodies) if _at_rest_massless(b)}
    touches: dict[int, set[int | None]] = {k: set() for k in free}
    for members, grounded in links:
        for k in members & free:
            touches[k] |= (members - {k}) | ({None} if grounded else set())
    out: dict[int, sp.Matrix] = {}
    seen: set[int] = set()
    for start in sorted(touches):
        if start in seen or not touches[start]:
            continue
        group: set[int] = set()
        stack, outside = [start], set[int | None]()
        while stack:
            k = stack.pop()
            if k in group:
                continue
            group.add(k)
            for j in touches[k]:
                if j is not None and j in free:
                    stack.append(j)
                else:
                    outside.add(j)
        seen |= group
        if None in outside:
            continue
        motions = {(tuple(bodies[j].velocity), tuple(bodies[j].angular_velocity))
                   for j in outside if j is not None}
        if len(motions) != 1:
            continue
        (v0, w0), = motions
        if all(e == 0 for e in w0) and any(e != 0 for e in v0):
            out.update({k: sp.Matrix(v0) for k in group})
    return out


def velocity_rows(asm: Assembly, placed: Placed, convention: str) -> BodyBlocks:
    """Coefficients on ``p`` of the velocity across an item (``rows p' + vrows p``).

    ``convention="eom"``: EoM's body-frame velocities, ``rows * V``, which for an
    item between two bodies moving at ``v0`` adds ``v0 x (theta1 - theta2)``.

    ``convention="consistent"``: the relative velocity of the two attachment
    points expressed in the frame of the first body (of the second if the first
    is ground): only ``b_f skew(v0_1 - v0_2)`` on that body's rotation, with the
    velocity a massless body at rest is carried at (:meth:`Assembly.velocity`).  For an
    item tied to ground the two conventions agree.  Rows without a point pair
    (beams, membranes) get no speed terms.
    """
    out: BodyBlocks = {}
    if convention == "eom":
        for k, blk in placed.blocks.items():
            v = asm.kinematics[k]
            if any(e != 0 for e in v):
                out[k] = blk * v
        return out
    rel = placed.record.rows.relative
    if rel is None:
        return out
    b1, b2, bf = rel
    frame = asm.index(b2 if b1 == GROUND else b1)
    dv = asm.velocity(b1) - asm.velocity(b2)
    nf = bf.shape[0]
    if nf and frame is not None and any(c != 0 for c in dv):
        blk = sp.zeros(placed.nrows, 6)
        blk[:nf, 3:] = bf * skew(dv)
        out[frame] = blk
    return out


def _add_loads(total: sp.Matrix, force: sp.Matrix) -> sp.Matrix:
    """``total + force``, where numbers that cancel to rounding (1e-12 of the terms: a trim
    lift computed in floats against the weight it carries) are an exact zero, so that the
    exact equilibrium test does not see a residual of 1e-16 N as an unbalanced load."""
    out = total + force
    for i, (a, b, c) in enumerate(zip(total, force, out, strict=True)):
        if c != 0 and a.is_number and b.is_number and a != 0 and b != 0:
            if abs(complex(c)) <= 1e-12 * (abs(complex(a)) + abs(complex(b))):
                out[i] = sp.S.Zero
    return out

