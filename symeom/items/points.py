"""Point items: rigid (holonomic) point, flexible point, nonholonomic point.

``forces``/``moments`` count the constrained (or elastic) directions, with
EoM's meaning: 3 = all three global axes, 2 = the plane perpendicular to
``axis``, 1 = along ``axis``, 0 = none.  Body 1 minus body 2 is the sense of
every relative motion.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import sympy as sp

from ..errors import ModelWarning
from ._base import matrix
from ._geometry import check_unit_axis, direction_rows, vanishes
from ._hessians import point_hessian
from .api import Constraint, Context, Contribution, Elastic, Item, Joint, Rows, point_rows
from .fields import argument, body_pair, count, option, optional, scalar_pair, text, vector3


@dataclass(frozen=True)
class _PointItem(Item):
    """Fields shared by the point items (see the module docstring)."""

    name: str = argument(text)
    bodies: tuple[str, str] = argument(body_pair)
    location: sp.Matrix = argument(vector3)
    forces: int = argument(count)
    moments: int = argument(count)
    axis: sp.Matrix | None = option(optional(vector3), default=None)
    if TYPE_CHECKING:  # a field of RigidPoint and NhPoint, always None on a FlexPoint
        @property
        def rolling_axis(self) -> sp.Matrix | None: ...

    def joint(self) -> Joint:
        """What the held directions make: a hinge (3 forces, 2 moments), a slider
        (2 forces, 3 moments), a ball joint (3, 0), a rolling contact (a
        ``rolling_axis``), else a rigid point constraint."""
        if (self.forces, self.moments) == (3, 2):
            return Joint.HINGE
        if (self.forces, self.moments) == (2, 3):
            return Joint.SLIDER
        if self.rolling_axis is not None:
            return Joint.ROLLING
        if (self.forces, self.moments) == (3, 0):
            return Joint.BALL
        return Joint.RIGID


def _point_rows(item: _PointItem, ctx: Context
                ) -> tuple[Rows, sp.Matrix, sp.Matrix, sp.Matrix | None, tuple]:
    """Rows of a point item at its location, with the direction bases and radii."""
    needs_axis = item.forces in (1, 2) or item.moments in (1, 2)
    unit = check_unit_axis(item.axis, item.name) if needs_axis else item.axis
    if item.rolling_axis is not None:
        check_unit_axis(item.rolling_axis, item.name, "rolling_axis")
    for b in item.bodies:
        ctx.body(b, item.name)
    bf = direction_rows(item.forces, unit)
    bm = direction_rows(item.moments, unit)
    loc = item.location
    rows = point_rows(ctx, item.name, item.bodies, (loc, loc), bf, bm)
    radii = tuple(ctx.radius(b, loc, item.name) for b in item.bodies)
    return rows, bf, bm, unit, radii


def _hessian(item: _PointItem, rows: Rows, bf: sp.Matrix, bm: sp.Matrix,
             unit: sp.Matrix | None, radii: tuple) -> Callable:
    return point_hessian(rows, item.forces, item.moments, bf, bm, unit, radii,
                         item.rolling_axis, constraint=isinstance(item, RigidPoint))


@dataclass(frozen=True)
class RigidPoint(_PointItem):
    """A rigid point constraint (hinge, slider, ball joint, contact...).

    Parameters
    ----------
    name : str
    bodies : (str or Body, str or Body)
    location : 3-vector
        The joint point [m].
    forces, moments : int 0..3
        Constrained translations and rotations (see module docstring).
        Examples: hinge about ``axis``: 3, 2; slider along ``axis``: 2, 3;
        ball joint: 3, 0.
    axis : unit 3-vector, optional
        Needed when ``forces`` or ``moments`` is 1 or 2.
    rolling_axis : unit 3-vector, optional
        For rolling contacts (body 1 rolls on body 2); affects only the tangent
        stiffness.
    """

    rolling_axis: sp.Matrix | None = option(optional(vector3), default=None)

    def contributions(self, ctx: Context) -> list[Contribution]:
        """Position-level constraint rows, saying which joint they are; the reaction gives
        the point geometric stiffness."""
        rows, bf, bm, unit, radii = _point_rows(self, ctx)
        if rows.nrows == 0:
            return []
        self._warn_if_rolling_without_axis(ctx, radii)
        joint = self.joint()
        axis = self.rolling_axis if joint is Joint.ROLLING else unit
        return [Constraint(self, rows, holonomic=True,
                           hessian=_hessian(self, rows, bf, bm, unit, radii),
                           joint=joint, axis=axis)]

    def _warn_if_rolling_without_axis(self, ctx: Context, radii: tuple) -> None:
        """A contact of a spinning body off its spin axis without ``rolling_axis``.

        Without it the tangent stiffness treats the contact as a material point of
        the wheel held in place, which adds a spurious stiffness (``-m g r`` in
        pitch for a wheel on the ground) and can make a rolling disc look unstable
        at every speed.  An axle or hub on the spin axis is not a contact.
        """
        if self.rolling_axis is not None or self.forces == 0 or self.moments == 3:
            return
        for b, r in zip(self.bodies, radii, strict=True):
            w = ctx.body(b, self.name).angular_velocity
            if any(c != 0 for c in w) and not all(vanishes(c) for c in w.cross(r)):
                rolling_without_axis(self.name, b, stacklevel=5)
                return


def rolling_without_axis(item: str, body: str, stacklevel: int = 5) -> None:
    """Warn that the contact ``item`` of the spinning ``body`` has no ``rolling_axis``."""
    warnings.warn(
        f"item '{item}': a contact of the spinning body '{body}' away from its "
        "spin axis has no rolling_axis, so it is held as a material point of the "
        "body (a spurious stiffness against the spin; a rolling wheel needs "
        "rolling_axis along its axle)", ModelWarning, stacklevel=stacklevel)


@dataclass(frozen=True)
class NhPoint(_PointItem):
    """A nonholonomic point constraint: relative *velocity* is zero, not displacement.

    Same fields as :class:`RigidPoint` (without ``rolling_axis``).  Typical
    use: a tyre that cannot slip sideways (``forces=1``, ``axis`` lateral).
    """

    @property
    def rolling_axis(self) -> None:
        """None: a nonholonomic point has no reaction, so no rolling stiffness."""
        return None

    def contributions(self, ctx: Context) -> list[Contribution]:
        """Velocity-level constraint rows only: no reaction stiffness."""
        rows = _point_rows(self, ctx)[0]
        if not rows.nrows:
            return []
        return [Constraint(self, rows, holonomic=False, hessian=None, joint=self.joint(),
                           axis=self.axis)]


@dataclass(frozen=True)
class FlexPoint(_PointItem):
    """A point spring-damper with translational and/or rotational stiffness.

    Parameters
    ----------
    name : str
    bodies : (str or Body, str or Body)
    location : 3-vector [m]
    forces, moments : int 0..3
        Elastic translations and rotations (see module docstring).
    axis : unit 3-vector, optional
    stiffness : (k, k_rot), default (0, 0)
        [N/m], [N m/rad], repeated along each elastic direction.
    damping : (c, c_rot), default (0, 0)
        [N s/m], [N m s/rad].
    s_mtx, d_mtx : square matrix, optional
        Full stiffness / damping matrices in the item's direction basis
        (rows: forces then moments), of size ``forces + moments``; override
        ``stiffness``/``damping``.
    rolling_axis : unit 3-vector, optional
    """

    stiffness: tuple = option(scalar_pair, default=(0, 0))
    damping: tuple = option(scalar_pair, default=(0, 0))
    s_mtx: sp.Matrix | None = option(default=None)
    d_mtx: sp.Matrix | None = option(default=None)
    rolling_axis: sp.Matrix | None = option(optional(vector3), default=None)

    def check(self) -> None:
        """``s_mtx`` and ``d_mtx`` are square of size ``forces + moments``."""
        size = self.forces + self.moments
        for f in ("s_mtx", "d_mtx"):
            value = getattr(self, f)
            if value is not None:
                object.__setattr__(self, f, matrix(value, self.name, f, size))

    def contributions(self, ctx: Context) -> list[Contribution]:
        """Elastic rows with ``stiffness``/``damping`` repeated along each direction, or the
        full ``s_mtx``/``d_mtx``; the static force gives the point geometric stiffness."""
        rows, bf, bm, unit, radii = _point_rows(self, ctx)
        nf, nm = self.forces, self.moments
        if nf + nm == 0:
            return []
        S = self.s_mtx if self.s_mtx is not None else sp.diag(*([self.stiffness[0]] * nf
                                                                + [self.stiffness[1]] * nm))
        D = self.d_mtx if self.d_mtx is not None else sp.diag(*([self.damping[0]] * nf
                                                                + [self.damping[1]] * nm))
        return [Elastic(self, rows, sp.Matrix(S), sp.Matrix(D), sp.zeros(nf + nm, nf + nm), {},
                        _hessian(self, rows, bf, bm, unit, radii))]
