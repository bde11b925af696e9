"""The float twin of :class:`symeom.items.wing.Wing`, for the float path.

:meth:`Wing.contributions <symeom.items.wing.Wing.contributions>` builds its six
point rows, the bracket of thesis eq. 3.39 and the damping ``-(q S / U) A`` as
SymPy matrices, which costs more than the rest of a small model's derivation.
Here the same rows come from :func:`.rows._point_rows` and the same
matrices from the formulas the item itself uses, written once for SymPy and
NumPy: :func:`~symeom.items.wing.wing_bracket`,
:func:`~symeom.items.unsteady.damping_inertance` (quasi-steady damping and the
apparent mass) and :func:`~symeom.items.wing.wing_static_force` (the follower
load of the static coefficients).  The stall input and the angle-of-attack
output of a wing with a ``lift_curve`` are twinned as well.

Left to the item (:class:`~.rows.Fallback`): a wing with lift lag
(``unsteady``: its :class:`~symeom.items.api.LagStates`), an unknown body, a wing
on ground, and anything that raises (zero airspeed: the item's own error).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ...items import GROUND
from ...items.unsteady import damping_inertance
from ...items.wing import WingSignal, wing_bracket, wing_static_force
from .rows import Fallback, FloatRecord, _Geometry, _point_rows, _vec

__all__ = ["wing_records"]

_EYE3 = np.eye(3)
_Z_ROW = np.array([[0.0, 0.0, 1.0]])
_NO_ROWS = np.zeros((0, 3))


def _matrix(rows: list) -> np.ndarray:
    """A float array from a list of rows (the ``matrix`` of the shared formulas)."""
    return np.array(rows, dtype=float)


def wing_records(item: Any, geo: _Geometry) -> list[FloatRecord]:
    """:meth:`symeom.items.wing.Wing.contributions` in floats.

    Parameters
    ----------
    item : Wing
    geo : _Geometry
        The bodies' locations in floats and the exact :class:`~symeom.items.api.Context`.

    Returns
    -------
    list of FloatRecord
        The six elastic rows of (body, ground) at the wing point with zero stiffness,
        the damping [N s/m, N s, N m s] and inertance [kg, kg m, kg m^2]; with a
        ``lift_curve`` the stall-lift input [N] and the angle-of-attack output [rad];
        with static coefficients their follower load [N, N m] at the centre of mass.

    Raises
    ------
    Fallback
        For the cases the item builds itself (see the module's docstring).
    """
    if item.unsteady is not None or geo.ctx is None:
        raise Fallback  # lag states: the item's LagStates record
    body = item.body
    geo.location(body)  # an unknown body: the item's UnknownBodyError
    if body == GROUND:
        raise Fallback  # the item's "connects body to itself"
    f = geo.f
    # the item's own speed: its zero-airspeed ModelError (a ValueError: falls back)
    U = float(f(item.speed(geo.ctx.body(body, item.name))))
    b, c, rho = (float(f(x)) for x in (item.span, item.chord, item.rho))
    der = {k: float(f(v)) for k, v in item.derivatives.items()}
    D, Mi = damping_inertance(rho, U, b, c, wing_bracket(der, b, c, _matrix),
                              bool(item.apparent_mass), _matrix, np.pi)
    loc = _vec(item.location, f)
    blocks, _ = _point_rows(geo, (body, GROUND), (loc, loc), _EYE3, _EYE3)
    out = [FloatRecord("elastic", item, blocks, (body, GROUND, _EYE3), None,
                       np.zeros((6, 6)), D, Mi)]
    if item.lift_curve is not None:
        zrows, _ = _point_rows(geo, (body, GROUND), (loc, loc), _Z_ROW, _NO_ROWS)
        rel = (body, GROUND, _Z_ROW)
        out.append(FloatRecord("input", WingSignal(f"{item.name} stall lift", item), zrows,
                               rel, gain=-1.0, rate_gain=0.0, units="N"))
        out.append(FloatRecord("output", WingSignal(f"{item.name} alpha", item), zrows, rel,
                               gain=1.0 / U, order=2, frame="body", actuator=None,
                               actuator_gain=0.0, units="rad"))
    if item.static:
        static = {k: float(f(v)) for k, v in item.static.items()}
        f0 = wing_static_force(static, rho, U, b, c, _matrix)[:, 0]
        # follower load: the derivatives already hold its change with attitude
        out.append(FloatRecord("load", item, stiffness=(), mass=blocks[body].T @ f0))
    return out
