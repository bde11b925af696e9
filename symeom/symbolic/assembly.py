"""Assembly: collect the items' contributions in the 6-per-body coordinates.

Coordinates are EoM's: per body ``[x, y, z, roll, pitch, yaw]``, small global
perturbations from the reference configuration (rotations about the global
axes), ground last.  Each item says what it contributes
(:mod:`symeom.items._contrib`); this module only gathers the records by kind
and places their per-body blocks in the full coordinate vector.  It knows no
item types.

Velocities across items (dampers, nonholonomic points, body-frame sensors)
are ``rows * p' + vrows * p``; ``vrows`` depends on the convention (see
:func:`velocity_rows`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..errors import ModelError
from ..items import GROUND, Body
from ..items._contrib import (
    Constraint,
    Context,
    Elastic,
    Inertia,
    Input,
    Output,
    Rows,
    StaticLoad,
)
from ..items._geometry import skew
from ..parameters import signal_name
from .system import System

COORDINATE_SUFFIXES = ("x", "y", "z", "roll", "pitch", "yaw")
COORDINATE_UNITS = ("m", "m", "m", "rad", "rad", "rad")


@dataclass
class Placed:
    """A contribution with its rows placed in the full coordinates (nrows x 6N)."""

    record: object
    rows: sp.Matrix

    @property
    def item(self):
        return self.record.item

    @property
    def name(self) -> str:
        return self.record.item.name

    @property
    def nrows(self) -> int:
        return self.rows.shape[0]


@dataclass
class Assembly:
    """Everything the later steps need, in the full 6-per-body coordinates.

    Matrices are ``6N x 6N`` with the ground as the last body (N = bodies + 1);
    :meth:`drop_ground` removes its block.
    """

    system: System
    bodies: list[Body]
    body_names: list[str]
    mass: sp.Matrix
    velocity: sp.Matrix  # V: w = p' + V p (EoM kinematics)
    momentum: sp.Matrix
    constraints: list[Placed] = field(default_factory=list)
    nonholonomic: list[Placed] = field(default_factory=list)
    elastic: list[Placed] = field(default_factory=list)
    inputs: list[Placed] = field(default_factory=list)
    outputs: list[Placed] = field(default_factory=list)
    load_force: sp.Matrix | None = None
    load_stiffness: sp.Matrix | None = None

    @property
    def n(self) -> int:
        """Number of bodies including ground."""
        return len(self.bodies)

    @property
    def coordinate_names(self) -> list[str]:
        return [f"{signal_name(b)}_{s}" for b in self.body_names[:-1] for s in COORDINATE_SUFFIXES]

    def index(self, body: str) -> int:
        return self.body_names.index(body)

    def place(self, rows: Rows) -> sp.Matrix:
        """The rows as an ``nrows x 6N`` matrix."""
        out = sp.zeros(rows.nrows, 6 * self.n)
        for b, blk in rows.blocks:
            k = 6 * self.index(b)
            out[:, k : k + 6] += blk
        return out

    def add_blocks(self, mtx: sp.Matrix, blocks) -> None:
        """Add (row body, column body, 6x6) blocks into a ``6N x 6N`` matrix."""
        for rb, cb, blk in blocks:
            i, j = 6 * self.index(rb), 6 * self.index(cb)
            mtx[i : i + 6, j : j + 6] += blk

    def drop_ground(self, m: sp.Matrix, rows: bool = True, cols: bool = True) -> sp.Matrix:
        d = 6 * (self.n - 1)
        if rows:
            m = m[:d, :]
        if cols:
            m = m[:, :d]
        return m


def assemble(system: System) -> Assembly:
    """Collect every item's contributions into matrices of the 6-per-body coordinates.

    Raises
    ------
    ModelError
        (and subclasses) naming the item: unknown body, zero length, bad axis,
        negative mass, non-positive-definite inertia.
    """
    bodies = system.bodies + [Body(GROUND)]
    names = [b.name for b in bodies]
    N = len(bodies)
    ctx = Context(system.bodies)
    mass = sp.zeros(6 * N, 6 * N)
    V = sp.zeros(6 * N, 6 * N)
    mom = sp.zeros(6 * N, 6 * N)
    asm = Assembly(system, bodies, names, mass, V, mom)
    force = sp.zeros(6 * N, 1)
    kload = sp.zeros(6 * N, 6 * N)
    for item in system.items:
        contribute = getattr(item, "contributions", None)
        if contribute is None:
            raise ModelError(getattr(item, "name", None),
                             f"unsupported item type {type(item).__name__} (it has no "
                             "contributions(ctx) method)")
        for rec in contribute(ctx):
            if isinstance(rec, Inertia):
                s = 6 * asm.index(rec.body.name)
                mass[s : s + 6, s : s + 6] = rec.mass
                mom[s : s + 6, s : s + 6] = rec.momentum
                V[s : s + 6, s : s + 6] = rec.kinematics
            elif isinstance(rec, StaticLoad):
                i = 6 * asm.index(rec.body)
                force[i : i + 6, 0] += rec.force
                asm.add_blocks(kload, rec.stiffness)
            elif isinstance(rec, Constraint):
                target = asm.constraints if rec.holonomic else asm.nonholonomic
                target.append(Placed(rec, asm.place(rec.rows)))
            elif isinstance(rec, Elastic):
                asm.elastic.append(Placed(rec, asm.place(rec.rows)))
            elif isinstance(rec, Input):
                asm.inputs.append(Placed(rec, asm.place(rec.rows)))
            elif isinstance(rec, Output):
                asm.outputs.append(Placed(rec, asm.place(rec.rows)))
            else:
                raise ModelError(item.name, f"unknown contribution {type(rec).__name__}")
    asm.load_force = force
    asm.load_stiffness = kload
    actuator_names = [a.name for a in asm.inputs]
    for s in asm.outputs:
        if s.record.actuator is not None and s.record.actuator not in actuator_names:
            raise ModelError(s.name, f"unknown actuator '{s.record.actuator}'")
    return asm


def velocity_rows(asm: Assembly, placed: Placed, convention: str) -> sp.Matrix:
    """Coefficients on ``p`` of the velocity across an item (``rows p' + vrows p``).

    ``convention="eom"``: EoM's body-frame velocities, ``rows * V``, which for an
    item between two bodies moving at ``v0`` adds ``v0 x (theta1 - theta2)``.

    ``convention="consistent"``: the relative velocity of the two attachment
    points expressed in the frame of the first body (of the second if the first
    is ground): only ``b_f skew(v0_1 - v0_2)`` on that body's rotation.  For an
    item tied to ground the two conventions agree.  Rows without a point pair
    (beams, membranes) get no speed terms.
    """
    if convention == "eom":
        return placed.rows * asm.velocity
    out = sp.zeros(*placed.rows.shape)
    rel = placed.record.rows.relative
    if rel is None:
        return out
    b1, b2, bf = rel
    frame = b2 if b1 == GROUND else b1
    dv = asm.bodies[asm.index(b1)].velocity - asm.bodies[asm.index(b2)].velocity
    nf = bf.shape[0]
    if nf and any(c != 0 for c in dv):
        k = 6 * asm.index(frame)
        out[:nf, k + 3 : k + 6] = bf * skew(dv)
    return out
