"""The float path's records and point rows, shared by the float twins.

:class:`FloatRecord` is a contribution in floats, :class:`Fallback` the signal that an
item needs its own (exact) contributions; :func:`_point_rows` is
:func:`symeom.items.api.point_rows` in NumPy over the bodies' float locations
(:class:`_Geometry`).  The twins are in :mod:`.contributions` and :mod:`.wing`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ...items import GROUND

__all__ = ["Fallback", "FloatRecord"]


class Fallback(Exception):
    """The item's own contributions are needed."""


@dataclass(eq=False)
class FloatRecord:
    """A contribution in floats: ``kind`` is ``constraint``, ``nonholonomic``, ``elastic``,
    ``input``, ``output`` or ``inertia`` / ``load``; the other fields as the exact records."""

    kind: str
    item: object
    blocks: dict = field(default_factory=dict)  # body name -> nrows x 6
    relative: tuple | None = None
    hessian: object = None
    stiffness: Any = None  # elastic: ndarray; load: the (row, column, block) triples
    damping: np.ndarray | None = None
    inertance: np.ndarray | None = None
    known: dict = field(default_factory=dict)
    gain: float = 0.0
    rate_gain: float = 0.0
    order: int = 1
    frame: str = "global"
    actuator: str | None = None
    actuator_gain: float = 0.0
    units: str = ""
    mass: np.ndarray | None = None
    momentum: np.ndarray | None = None
    kinematics: np.ndarray | None = None

    @property
    def nrows(self) -> int:
        return next(iter(self.blocks.values())).shape[0] if self.blocks else 0


def _skew(v: Any) -> np.ndarray:
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _cross(a: Any, b: Any) -> np.ndarray:
    """``a x b`` of two 3-vectors (``np.cross`` costs ten times more at this size)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def _vec(m: Any, as_float: Callable[[Any], np.ndarray]) -> np.ndarray:
    return as_float(m).reshape(-1)


class _Geometry:
    """Body locations and spins in floats, by name (ground at the origin)."""

    def __init__(self, bodies: Any, as_float: Callable[[Any], np.ndarray], ctx: Any = None) -> None:
        self.f = as_float
        self.ctx = ctx
        self.loc: dict[str, np.ndarray] = {GROUND: np.zeros(3)}
        self.spins: dict[str, bool] = {GROUND: False}
        self.omega: dict[str, np.ndarray] = {GROUND: np.zeros(3)}
        for b in bodies:
            self.loc[b.name] = _vec(b.location, as_float)
            self.omega[b.name] = _vec(b.angular_velocity, as_float)
            self.spins[b.name] = bool(np.any(self.omega[b.name]))

    def spin(self, body: str) -> np.ndarray:
        return self.omega[body]

    def location(self, body: str) -> np.ndarray:
        if body not in self.loc:
            raise Fallback  # the item raises UnknownBodyError itself
        return self.loc[body]


def _lever_rows(bf: np.ndarray, r: np.ndarray, size: np.ndarray) -> np.ndarray:
    """The moment arms ``-bf [r]x`` (``r x d`` of each direction ``d``), an entry that is
    a rounding of zero set to zero.  A force along a line through the body's centre
    (``r`` parallel to ``d``: the pyramid's strings) has no arm, but ``d_x r_z - d_z r_x``
    of factors rounded from the absolute positions leaves 1e-16, which the rank
    decisions' equilibration would take for a column (:mod:`.rank` scales each column to
    a largest entry of one).  ``size``: the magnitudes ``r`` was formed from (``|point| +
    |centre|``), whose rounding ``r`` and ``d`` carry; an arm below 64 ulps of them is
    no arm (1e-14 m on a car of metres)."""
    arm = -bf @ _skew(r)
    bound = np.abs(bf) @ np.abs(_skew(size))
    arm[np.abs(arm) <= 64 * np.finfo(float).eps * bound] = 0.0
    return arm


def _point_rows(geo: _Geometry, bodies: tuple[str, str], points: tuple[np.ndarray, np.ndarray],
                bf: np.ndarray, bm: np.ndarray) -> tuple[dict[str, np.ndarray], tuple]:
    """Rows of the relative motion of two attachment points (``point_rows``)."""
    b1, b2 = bodies
    if b1 == b2:
        raise Fallback
    nf, nm = bf.shape[0], bm.shape[0]
    blocks: dict[str, np.ndarray] = {}
    radii = []
    for sign, b, point in ((1.0, b1, points[0]), (-1.0, b2, points[1])):
        centre = geo.location(b)
        r = point - centre
        radii.append(r)
        blk = np.zeros((nf + nm, 6))
        if nf:
            blk[:nf, :3] = bf
            blk[:nf, 3:] = _lever_rows(bf, r, np.abs(point) + np.abs(centre))
        if nm:
            blk[nf:, 3:] = bm
        blocks[b] = blocks[b] + sign * blk if b in blocks else sign * blk
    return blocks, tuple(radii)
