"""Float contributions of the common items, for the float path.

Building an item's contributions as SymPy matrices costs most of a numeric
derivation (a few hundred small matrix operations for a car).  For the common
items -- bodies, rigid, flexible and nonholonomic points, springs, links, beams,
actuators, sensors and wings (:mod:`.wing`) -- the float path computes the same rows, blocks and
Hessians from the item's fields in NumPy, by the formulas of
:mod:`symeom.items.api` and :mod:`symeom.items._geometry` (point rows,
EoM's direction bases, line and point Hessians).

A spinning body runs its own spin checks and a contact of a spinning body without
a rolling axis its own warning.  Anything out of the ordinary is left to the item
itself (:class:`Fallback`): an axis that is not a unit vector or a zero-length
line (their errors), an unknown body, an item of any other type or with fields of
other names.  The item's own ``contributions(ctx)`` then runs, so the errors and
warnings are the item's.
``tests/test_numeric_path.py`` checks the result against the exact path on
every example.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ...items._hessians import Term, line_terms, point_kind, reference_body
from ...items.beam import bending_matrices
from ...items.points import rolling_without_axis
from .hessians import float_point_terms
from .rows import Fallback, FloatRecord, _cross, _Geometry, _point_rows, _skew, _vec
from .wing import wing_records

__all__ = ["Fallback", "FloatRecord", "twin_records"]


class FloatHessian:
    """An item's Hessian ``lam -> [Term]`` in floats, built here
    (:func:`.hessians.float_hessian` calls it as it is)."""

    float_blocks = True

    def __init__(self, terms: Callable[[np.ndarray, str], list[Term]]):
        self.terms = terms

    def __call__(self, lam: np.ndarray, convention: str = "consistent") -> list[Term]:
        return self.terms(lam, convention)


def _unit_axis(axis: Any, geo: _Geometry) -> np.ndarray:
    if axis is None:
        raise Fallback
    a = _vec(axis, geo.f)
    n2 = float(a @ a)
    if n2 < 1e-24 or abs(n2 - 1.0) > 1e-9:
        raise Fallback  # check_unit_axis raises its GeometryError
    return a


def _perpendicular_basis(unit: np.ndarray) -> np.ndarray:
    """:func:`symeom.items._geometry.perpendicular_basis` in floats (3 x 2)."""
    zeros = [c == 0 for c in unit]
    if sum(zeros) == 2:
        k = zeros.index(False)
        i, j = (k + 1) % 3, (k + 2) % 3
        n1, n2 = np.zeros(3), np.zeros(3)
        n1[i], n2[j] = 1.0, 1.0
        if unit[k] < 0:
            n1, n2 = n2, n1
        return np.column_stack([n1, n2])
    mags = list(np.abs(unit))
    e = np.zeros(3)
    e[mags.index(min(mags))] = 1.0
    c = _cross(e, unit)
    n1 = c / np.linalg.norm(c)
    return np.column_stack([n1, _cross(unit, n1)])


def _direction_rows(count: int, unit: Any) -> np.ndarray:
    if count == 3:
        return np.eye(3)
    if count == 0:
        return np.zeros((0, 3))
    if count == 1:
        return unit.reshape(1, 3)
    return _perpendicular_basis(unit).T


def _point_hessian(b1: str, b2: str, forces: int, moments: int, bf: np.ndarray, bm: np.ndarray,
                   unit: Any, radii: tuple, rolling_axis: Any = None,
                   constraint: bool = False) -> FloatHessian:
    prep: dict[str, Any] = {}  # made at the first call: most items carry no static force

    def terms(lam: np.ndarray, convention: str) -> list[Term]:
        if not prep:
            rolling = bool(rolling_axis is not None and np.any(rolling_axis))
            prep.update({c: reference_body(b1, b2, forces, moments, rolling, constraint, c)
                         for c in ("eom", "consistent")})
            prep["kind"] = kind = point_kind(rolling, moments, unit is not None)
            prep["outer"] = (np.outer(rolling_axis, rolling_axis) if kind == "rolling"
                             else np.outer(unit, unit) if kind == "hinge" else None)
        b3 = prep["eom" if convention == "eom" else "consistent"]
        return float_point_terms(b1, b2, b3, bf, bm, radii[0], radii[1], forces, prep["kind"],
                                 prep["outer"], lam)

    return FloatHessian(terms)


def _line_hessian(b1: str, b2: str, unit: np.ndarray, radii: tuple, length: float
                  ) -> FloatHessian:
    prep: list[np.ndarray] = []  # t1, t2, made at the first call

    def terms(lam: np.ndarray, convention: str) -> list[Term]:
        P = float(lam[0])
        if P == 0:
            return []
        if not prep:
            su = _skew(unit)
            prep.extend((np.hstack([-su, su @ _skew(radii[0])]),
                         np.hstack([su, -su @ _skew(radii[1])])))
        return line_terms(b1, b2, prep[0], prep[1], P, length)

    return FloatHessian(terms)


def _point_item(item: Any, geo: _Geometry) -> list[FloatRecord]:
    kind = type(item).__name__
    rolling_axis = getattr(item, "rolling_axis", None)
    if rolling_axis is not None:
        rolling_axis = _unit_axis(rolling_axis, geo)  # else check_unit_axis raises
    forces, moments = item.forces, item.moments
    needs_axis = forces in (1, 2) or moments in (1, 2)
    unit = _unit_axis(item.axis, geo) if needs_axis else (
        None if item.axis is None else _vec(item.axis, geo.f))
    b1, b2 = item.bodies
    geo.location(b1), geo.location(b2)  # unknown bodies: the item's error
    loc = _vec(item.location, geo.f)
    if kind == "RigidPoint" and rolling_axis is None and (geo.spins[b1] or geo.spins[b2]) \
            and forces and moments < 3:
        # a contact of a spinning body away from its spin axis: the item's own warning
        for b in item.bodies:
            w, r = geo.spin(b), loc - geo.location(b)
            if np.abs(_cross(w, r)).max() > 1e-12 * np.abs(w).max() * np.abs(r).max():
                rolling_without_axis(item.name, b)
                break
    bf, bm = _direction_rows(forces, unit), _direction_rows(moments, unit)
    blocks, radii = _point_rows(geo, item.bodies, (loc, loc), bf, bm)
    n = forces + moments
    if n == 0:
        return []
    rel = (b1, b2, bf)
    if kind == "NhPoint":
        return [FloatRecord("nonholonomic", item, blocks, rel)]
    hess = _point_hessian(b1, b2, forces, moments, bf, bm, unit, radii, rolling_axis,
                          constraint=kind == "RigidPoint")
    if kind == "RigidPoint":
        return [FloatRecord("constraint", item, blocks, rel, hess)]
    f = geo.f
    S = f(item.s_mtx) if item.s_mtx is not None else np.diag(
        [float(f(item.stiffness[0]))] * forces + [float(f(item.stiffness[1]))] * moments)
    D = f(item.d_mtx) if item.d_mtx is not None else np.diag(
        [float(f(item.damping[0]))] * forces + [float(f(item.damping[1]))] * moments)
    return [FloatRecord("elastic", item, blocks, rel, hess, S, D, np.zeros((n, n)))]


def _line_item(item: Any, geo: _Geometry) -> list[FloatRecord]:
    kind = type(item).__name__
    p1, p2 = (_vec(p, geo.f) for p in item.locations)
    d = p2 - p1
    L2 = float(d @ d)
    if not np.any(d) or L2 < 1e-24:
        raise Fallback  # the item's zero-length GeometryError
    length = L2 ** 0.5
    unit = d / length
    twist = bool(getattr(item, "twist", False))
    bf, bm = _direction_rows(int(not twist), unit), _direction_rows(int(twist), unit)
    b1, b2 = item.bodies
    blocks, radii = _point_rows(geo, item.bodies, (p1, p2), bf, bm)
    rel = (b1, b2, bf)
    f = geo.f
    if kind == "Link":
        return [FloatRecord("constraint", item, blocks, rel,
                            _line_hessian(b1, b2, unit, radii, length))]
    if kind == "Spring":
        known = {} if item.preload is None else {0: float(f(item.preload))}
        return [FloatRecord("elastic", item, blocks, rel,
                            _line_hessian(b1, b2, unit, radii, length),
                            np.array([[float(f(item.stiffness))]]),
                            np.array([[float(f(item.damping))]]),
                            np.array([[float(f(item.inertance))]]), known)]
    if kind == "Actuator":
        return [FloatRecord("input", item, blocks, rel, gain=float(f(item.gain)),
                            rate_gain=float(f(item.rate_gain)), units=item.units)]
    return [FloatRecord("output", item, blocks, rel, gain=float(f(item.gain)), order=item.order,
                        frame=item.frame, actuator=item.actuator,
                        actuator_gain=float(f(item.actuator_gain)), units=item.units)]


def _steady_spin(J: np.ndarray, w: np.ndarray) -> bool:
    """Whether ``w`` lies along an axis of symmetry of ``J`` (to rounding), as
    :meth:`symeom.items.body.Body._check` decides exactly."""
    size = max(float(np.abs(J).max()), 1e-300)
    n2 = float(w @ w)
    if np.abs(_cross(w, J @ w)).max() > 1e-12 * size * n2:
        return False
    P = np.eye(3) - np.outer(w, w) / n2
    across = P @ J @ P
    return bool(np.abs(across - (np.trace(across) / 2) * P).max() <= 1e-12 * size)


def _body(item: Any, geo: _Geometry) -> list[FloatRecord]:
    f = geo.f
    m = float(f(item.mass))
    ixx, iyy, izz = _vec(item.inertia, f)
    ixy, iyz, izx = _vec(item.products, f)
    J = np.array([[ixx, -ixy, -izx], [-ixy, iyy, -iyz], [-izx, -iyz, izz]])  # inertia_matrix
    if geo.spins[item.name] and not _steady_spin(J, _vec(item.angular_velocity, f)):
        item._check()  # the body's own spin errors
    v = _vec(item.velocity, f)
    mass = np.zeros((6, 6))
    mass[:3, :3] = m * np.eye(3)
    mass[3:, 3:] = J
    momentum = np.zeros((6, 6))
    momentum[:3, 3:] = -_skew(m * v)
    momentum[3:, 3:] = -_skew(J @ _vec(item.angular_velocity, f))
    kin = np.zeros((6, 6))
    kin[:3, 3:] = _skew(v)
    return [FloatRecord("inertia", item, mass=mass, momentum=momentum, kinematics=kin)]


def _load(item: Any, geo: _Geometry) -> list[FloatRecord]:
    """A dead load: the generalized force at the centre of mass and its stiffness."""
    f = geo.f
    geo.location(item.frame)
    r = _vec(item.location, f) - geo.location(item.body)
    F, Mo = _vec(item.force, f), _vec(item.moment, f)
    t = _skew(r) @ _skew(F) + _skew(Mo)
    own, frame = np.zeros((6, 6)), np.zeros((6, 6))
    own[:3, 3:], frame[:3, 3:] = -_skew(F), _skew(F)
    own[3:, 3:], frame[3:, 3:] = -t, t
    rec = FloatRecord("load", item, mass=np.concatenate([F, Mo + _cross(r, F)]))
    rec.stiffness = ((item.body, item.body, own), (item.body, item.frame, frame))
    return [rec]


def _beam(item: Any, geo: _Geometry) -> list[FloatRecord]:
    """:meth:`symeom.items.beam.Beam.contributions` in floats: eight elastic rows (per
    end two transverse displacements and two rotations) and EoM's bending stiffness and
    lumped mass (:func:`~symeom.items.beam.bending_matrices`, shared with the item)."""
    f = geo.f
    p1, p2 = (_vec(p, f) for p in item.locations)
    d = p2 - p1
    L2 = float(d @ d)
    if not np.any(d) or L2 < 1e-24:
        raise Fallback  # the item's zero-length GeometryError
    b1, b2 = item.bodies
    if b1 == b2:
        raise Fallback  # the item's error
    length = L2 ** 0.5
    unit = d / length
    t = _cross(unit, _vec(item.perp, f))
    tn = float(np.linalg.norm(t))
    if tn < 1e-12:
        raise Fallback  # parallel (the item's GeometryError) or nearly so: exactly
    t = t / tn
    nu_t = np.vstack([-_cross(unit, t), t])  # 2 x 3: the two transverse directions
    blocks: dict[str, np.ndarray] = {}
    for k, (b, loc) in enumerate(((b1, p1), (b2, p2))):
        r = loc - geo.location(b)
        blk = np.zeros((8, 6))
        blk[4 * k : 4 * k + 2, :3] = nu_t
        blk[4 * k : 4 * k + 2, 3:] = -nu_t @ _skew(r)
        blk[4 * k + 2 : 4 * k + 4, 3:] = nu_t
        blocks[b] = blk
    ei1, ei2 = (float(f(e)) for e in item.stiffness)
    S, Mi = bending_matrices(length, ei1, ei2, float(f(item.mass_per_length)),
                             lambda rows: np.array(rows, dtype=float),
                             lambda *d: np.diag(np.array(d, dtype=float)), 111 / 37)
    return [FloatRecord("elastic", item, blocks, None, None, S, np.zeros((8, 8)), Mi)]


_TWINS = {"Beam": _beam, "Body": _body, "Load": _load, "RigidPoint": _point_item,
          "FlexPoint": _point_item, "NhPoint": _point_item, "Spring": _line_item,
          "Link": _line_item, "Actuator": _line_item, "Sensor": _line_item, "Wing": wing_records}


def twin_records(item: Any, geo: _Geometry) -> list[FloatRecord]:
    """The float contributions of ``item``; :class:`Fallback` if it needs its own."""
    twin = _TWINS.get(type(item).__name__)
    if twin is None or type(item).__module__.split(".")[:2] != ["symeom", "items"]:
        raise Fallback
    try:
        return twin(item, geo)
    except (AttributeError, TypeError, ValueError, KeyError):
        raise Fallback from None  # fields of other names or kinds: the item's own way


def geometry(bodies: Any, as_float: Callable[[Any], np.ndarray], ctx: Any) -> _Geometry:
    """Body locations and spins in floats, for :func:`twin_records`."""
    return _Geometry(bodies, as_float, ctx)
