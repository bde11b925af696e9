"""The item extension API: what an item is, and what it contributes to the equations.

An item is a frozen dataclass deriving from :class:`Item`.  It declares its
fields once (:func:`~symeom.items.fields.argument` for the name, bodies and
locations, :func:`~symeom.items.fields.option` for everything else, each with
its converter and check) and implements one method, ``contributions(ctx)``,
that returns a list of the records below, in the bodies' own coordinates (per
body ``p_b = [x, y, z, roll, pitch, yaw]``: small global displacements and
rotations from the reference configuration).  The symbolic stage
(:mod:`symeom.symbolic.assembly`) only collects the records; it knows no item
types.  Adding an item type is therefore one module (see
``docs/guide/adding-an-item.md``).

The common currency is :class:`Rows`: a few rows of a Jacobian, stored per body
they touch, whose product with the body coordinates is the item's relative
motion (body 1 minus body 2, EoM's sense).  The same rows give constraint
equations (rigid points, links), deflections (springs, flex points, beams,
membranes), input force directions (actuators) and readings (sensors).
"""

from __future__ import annotations

import inspect
from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, fields
from enum import StrEnum
from typing import Any, ClassVar, NamedTuple, Protocol, Union

import sympy as sp

from ..errors import ModelError, UnknownBodyError
from ._geometry import skew

__all__ = [
    "GROUND", "Block", "BodyState", "Condition", "Constraint", "Context", "Contribution", "Elastic",
    "Inertia", "Input", "Item", "Joint", "LagStates", "Named", "Output", "Rows", "SignalNaming",
    "StaticLoad", "hessian_blocks", "point_rows", "requirement_text",
]

GROUND = "ground"

#: A 6x6 block of a matrix in the body coordinates: (row body, column body, block).
Block = tuple[str, str, sp.Matrix]

#: ``hessian(lam)``: the tangent-stiffness blocks of an item's static force ``lam``.
#: A Hessian that also takes ``convention`` (a point item's) gets the derivation's.
Hessian = Callable[[sp.Matrix], list[Block]]


def hessian_blocks(hessian: Callable, lam: Any, convention: str) -> list:
    """The blocks of ``hessian(lam)`` in ``convention``.

    Parameters
    ----------
    hessian : callable
        An item's ``hessian``; one with a ``convention`` parameter (the point items')
        is given it, any other is called as ``hessian(lam)``.
    lam : Matrix or ndarray
        The item's static force (its reaction or preload, one entry per row).
    convention : {"consistent", "eom"}

    Returns
    -------
    list of (str, str, 6x6 matrix)
        ``(row body, column body, block)``.
    """
    if "convention" in inspect.signature(hessian).parameters:
        return hessian(lam, convention=convention)
    return hessian(lam)


class SignalNaming(NamedTuple):
    """How an item's name becomes a coordinate or signal name (for clash messages).

    ``System.add`` refuses two items of the same naming whose names become the same
    once sanitised (``"front wheel"`` and ``"front-wheel"``), and says
    ``"<plural> 'a' and 'b' both give the <becomes> 'front_wheel<suffix>'"``.
    """

    plural: str
    becomes: str
    suffix: str


class Condition(NamedTuple):
    """What a symbolic field value must satisfy, checked when numbers are put in.

    ``kind`` is ``"range"`` (one value within ``bounds = (lower, lower_strict, upper,
    upper_strict)``, None for unbounded), ``"triangle"`` (three nonzero principal
    moments, each at most the sum of the other two) or ``"inertia"`` (the six
    values ``Ixx, Iyy, Izz, Ixy, Iyz, Izx`` form a positive semi-definite inertia
    matrix whose principal moments satisfy the triangle inequality).  ``error``
    names the :mod:`symeom.errors` class raised, the one the item raises for a
    number at construction.
    """

    item: str
    field: str
    kind: str
    values: tuple
    bounds: tuple | None
    error: str


def requirement_text(bounds: tuple) -> str:
    """The words of a range ``(lower, lower_strict, upper, upper_strict)`` (None: unbounded):
    ``"must be positive"``, ``"must not be negative"``, ``"must lie in (-1, 0.5]"``."""
    lower, lower_strict, upper, upper_strict = bounds
    if upper is None and lower == 0:
        return "must be positive" if lower_strict else "must not be negative"
    left = "(" if lower_strict else "["
    right = ")" if upper_strict else "]"
    low = "-inf" if lower is None else f"{lower:g}"
    high = "inf" if upper is None else f"{upper:g}"
    return f"must lie in {left}{low}, {high}{right}"


#: Each item class's ``(field name, converter)`` in declaration order, made once.
_CONVERTERS: dict[type, list[tuple[str, Callable[[Any, str, str], Any]]]] = {}


class Item(ABC):
    """Base class of every item (bodies, connectors, loads, inputs, outputs).

    Subclasses are ``@dataclass(frozen=True)`` classes whose fields are declared
    with :func:`~symeom.items.fields.argument` / :func:`~symeom.items.fields.option`:
    construction runs each field's converter (which raises a
    :class:`~symeom.errors.ModelError` subclass naming the item and the field),
    then :meth:`check` for what involves several fields.

    Attributes
    ----------
    name : str
        Unique name in the system.
    signal_naming : SignalNaming or None
        Class attribute: set when the name becomes coordinate or signal names.
    """

    name: str
    signal_naming: ClassVar[SignalNaming | None] = None

    def __post_init__(self) -> None:
        converters = _CONVERTERS.get(type(self))
        if converters is None:
            converters = _CONVERTERS[type(self)] = [
                (f.name, f.metadata["convert"]) for f in fields(self)  # type: ignore[arg-type]
                if f.metadata.get("convert") is not None]
        for name, convert in converters:
            object.__setattr__(self, name, convert(getattr(self, name), self.name, name))
        self.check()

    def check(self) -> None:  # noqa: B027 (a hook: most items need no check)
        """Checks across fields, run after the converters (none by default)."""

    def conditions(self) -> list[Condition]:
        """The requirements (``requires=`` of the fields) that symbolic values leave open.

        A number was checked at construction; a value holding symbols gives a
        ``"range"`` :class:`Condition` (one per symbolic component of a vector
        field, named ``field[k]``), checked when a compiled model or generated
        module is evaluated and when :meth:`Equations.subs` puts numbers in.
        """
        out = []
        for f in fields(self):  # type: ignore[arg-type]
            req = f.metadata.get("requires")
            value = getattr(self, f.name)
            if req is None or value is None:
                continue
            parts = ([(f.name, value)] if not isinstance(value, sp.MatrixBase) else
                     [(f"{f.name}[{k}]", v) for k, v in enumerate(value)])
            out += [Condition(self.name, label, "range", (v,), req.bounds, req.error)
                    for label, v in parts if getattr(v, "free_symbols", None)]
        return out

    @abstractmethod
    def contributions(self, ctx: Context) -> list[Contribution]:
        """The item's records (:class:`Inertia`, :class:`Constraint`, :class:`Elastic`,
        :class:`StaticLoad`, :class:`Input`, :class:`Output`, :class:`LagStates`) for the
        bodies of ``ctx``."""


@dataclass(frozen=True)
class Rows:
    """Jacobian rows of one item: ``relative motion = sum_b blocks[b] p_b``.

    Attributes
    ----------
    blocks : tuple of (body name, Matrix nrows x 6)
        One block per body the rows touch (ground included; it is dropped later).
    nrows : int
    relative : (body 1, body 2, b_f) or None
        For point-to-point rows: the two bodies and the translation directions
        ``b_f`` (the first ``b_f.rows`` rows).  The ``consistent`` velocity
        convention uses them to express the velocity across the item in the
        frame of body 1 (body 2 if body 1 is ground).  ``None``: the rows have
        no such frame (beams, membranes), and only EoM's body-frame velocities
        add speed terms.
    """

    blocks: tuple[tuple[str, sp.Matrix], ...]
    nrows: int
    relative: tuple[str, str, sp.Matrix] | None = None

    @property
    def bodies(self) -> tuple[str, ...]:
        return tuple(b for b, _ in self.blocks)


@dataclass(frozen=True)
class Inertia:
    """A body's mass and nominal motion.

    ``mass`` is the 6x6 block ``diag(m I, I_b)``; ``momentum`` the terms of the
    nominal momentum added to the damping (centripetal ``-skew(m v0)`` and
    gyroscopic ``-skew(I w0)``); ``kinematics`` the block ``V`` of EoM's
    body-frame velocities ``w = p' + V p`` (``skew(v0)`` on the rotations).
    """

    body: Item
    mass: sp.Matrix
    momentum: sp.Matrix
    kinematics: sp.Matrix


class Joint(StrEnum):
    """What kind of joint a :class:`Constraint` is.

    ``HINGE``: rotation about ``axis`` free, the rest held (its angle can be a
    coordinate, ``derive(coordinates="joints")``); ``SLIDER``: translation along
    ``axis`` free; ``BALL``: translations held, rotations free; ``ROLLING``: a
    rolling contact (``axis`` the rolling axis); ``LINK``: a distance held;
    ``RIGID``: any other set of held directions (a weld, a planar contact ...).
    """

    RIGID = "rigid"
    HINGE = "hinge"
    SLIDER = "slider"
    BALL = "ball"
    ROLLING = "rolling"
    LINK = "link"


@dataclass(frozen=True)
class Constraint:
    """Rows held at zero: at position level (``holonomic``) or velocity level only.

    ``joint`` says what the constraint is, with ``axis`` its axis where it has
    one (a hinge's, a slider's).  ``hessian(lam)`` gives the tangent-stiffness
    blocks of the constraint's reaction ``lam`` (one value per row), EoM's
    geometric stiffness; ``None`` if the item has none (nonholonomic points).
    """

    item: Item
    rows: Rows
    holonomic: bool = True
    hessian: Hessian | None = None
    joint: Joint = Joint.RIGID
    axis: sp.Matrix | None = None


@dataclass(frozen=True)
class Elastic:
    """A flexible item: force ``-(S delta + D delta' + Mi delta'')`` along its rows.

    ``known`` maps a row to its static force when that is given (a spring's
    preload); rows without stiffness carry no static force.  ``hessian`` as for
    :class:`Constraint`, of the static force in the item's rows.
    """

    item: Item
    rows: Rows
    stiffness: sp.Matrix
    damping: sp.Matrix
    inertance: sp.Matrix
    known: dict[int, sp.Expr] = field(default_factory=dict)
    hessian: Hessian | None = None


@dataclass(frozen=True)
class StaticLoad:
    """A constant generalized force on a body and the stiffness it brings.

    ``force`` is 6x1 at the body's centre of mass (force, moment); ``stiffness``
    holds the load-stiffness blocks (zero for a follower load).
    """

    item: Item
    body: str
    force: sp.Matrix
    stiffness: tuple[Block, ...] = ()


@dataclass(frozen=True)
class Input:
    """An actuator: generalized force ``-(gain rows)^T u - (rate_gain rows)^T u'``."""

    item: Item | Named
    rows: Rows
    gain: sp.Expr
    rate_gain: sp.Expr
    units: str


@dataclass(frozen=True)
class Output:
    """A sensor: ``-gain`` times the rows' motion (order 1, 2 or 3; global or body frame)."""

    item: Item | Named
    rows: Rows
    gain: sp.Expr
    order: int
    frame: str
    actuator: str | None
    actuator_gain: sp.Expr
    units: str


@dataclass(frozen=True)
class LagStates:
    """First-order aerodynamic lag states of a wing (a wing's lift lag, :mod:`.unsteady`).

    For each lagged channel ``c`` (a row index into the wing's six velocity rows)
    and each term ``i``: the state ``names[c][i]`` with ``y' = poles[i] (w_c - y)``
    and the force ``force[c] * weights[i] * y`` on the rows (``force[c]`` a 6x1
    column, forces and moments at the wing point).
    """

    item: Item
    rows: Rows
    channels: tuple[int, ...]
    names: tuple[tuple[str, ...], ...]
    poles: tuple[sp.Expr, ...]
    weights: tuple[sp.Expr, ...]
    force: tuple[sp.Matrix, ...]
    units: tuple[str, ...]


#: What ``Item.contributions`` returns a list of.
Contribution = Union[Inertia, Constraint, Elastic, StaticLoad, Input, Output,  # noqa: UP007
                     LagStates]


class Named(Protocol):
    """The owner of a signal that is not an item itself (a wing's stall channels)."""

    @property
    def name(self) -> str: ...


class BodyState(Protocol):
    """What an item may read of a body (a :class:`~symeom.items.Body`, or ground)."""

    @property
    def name(self) -> str: ...
    @property
    def mass(self) -> sp.Expr: ...
    @property
    def location(self) -> sp.Matrix: ...
    @property
    def velocity(self) -> sp.Matrix: ...
    @property
    def angular_velocity(self) -> sp.Matrix: ...


class _Ground(NamedTuple):
    """The fixed frame, as far as an item asks about a body."""

    name: str = GROUND
    mass: sp.Expr = sp.Integer(0)
    location: sp.Matrix = sp.zeros(3, 1)
    velocity: sp.Matrix = sp.zeros(3, 1)
    angular_velocity: sp.Matrix = sp.zeros(3, 1)


class Context:
    """What an item may ask while it builds its contributions: the bodies.

    Parameters
    ----------
    bodies : sequence of Body
        The system's bodies, ground excluded (it is added here, at the origin,
        at rest).
    """

    def __init__(self, bodies: Sequence[BodyState]):
        self._bodies: dict[str, BodyState] = {b.name: b for b in bodies}
        self._bodies[GROUND] = _Ground()

    def body(self, name: str, item: str) -> BodyState:
        """The body called ``name`` (a Body, or ground: at the origin, at rest);
        an :class:`UnknownBodyError` naming ``item`` if none."""
        try:
            return self._bodies[name]
        except KeyError:
            known = ", ".join(self._bodies)
            raise UnknownBodyError(item, f"unknown body '{name}' (bodies: {known})") from None

    def radius(self, body: str, point: sp.Matrix, item: str) -> sp.Matrix:
        """Vector from the centre of mass of ``body`` to ``point`` [m]."""
        return point - self.body(body, item).location


def point_rows(ctx: Context, item: str, bodies: tuple[str, str], points: tuple, bf: sp.Matrix,
               bm: sp.Matrix) -> Rows:
    """Rows of the relative motion of two attachment points, body 1 minus body 2.

    Translation rows ``b_f (x + theta x r)`` then rotation rows ``b_m theta``::

        [b_f, -b_f skew(r1); 0, b_m] on body 1  -  the same with r2 on body 2

    ``bf`` (``nf x 3``) and ``bm`` (``nm x 3``) are the translation and rotation
    directions (unit rows, global axes); either may have no rows.
    """
    b1, b2 = bodies
    if b1 == b2:
        raise ModelError(item, f"connects body '{b1}' to itself")
    nf, nm = bf.shape[0], bm.shape[0]
    blocks = []
    for sign, b, point in ((1, b1, points[0]), (-1, b2, points[1])):
        r = ctx.radius(b, point, item)
        blk = sp.zeros(nf + nm, 6)
        if nf:
            blk[:nf, :3] = bf
            blk[:nf, 3:] = -bf * skew(r)
        if nm:
            blk[nf:, 3:] = bm
        blocks.append((b, sign * blk))
    return Rows(tuple(blocks), nf + nm, (b1, b2, bf))
