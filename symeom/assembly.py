"""Assembly: the items' contributions in the 6-per-body coordinates.

Coordinates are EoM's: per body ``[x, y, z, roll, pitch, yaw]``, small global
perturbations from the reference configuration (rotations about the global
axes).  Every two-body item gives Jacobian rows "body 1 minus body 2"::

    row = [b_f, -b_f skew(r1); 0, b_m] on body 1  -  the same with r2 on body 2

with ``b_f``/``b_m`` the item's force/moment directions and ``r`` the point's
radius from each body's centre of mass.  The same rows give constraint
equations (rigid points, links), deflections (springs, flex points), input
force directions (actuators) and readings (sensors).

Velocities across items (dampers, nonholonomic points, body-frame sensors)
are ``rows * p' + vrows * p``; ``vrows`` depends on the convention (see
:func:`velocity_rows`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from .errors import GeometryError, InertiaError, ModelError, UnknownBodyError
from .geometry import check_unit_axis, direction_rows, skew, unit_between
from .items import Actuator, Beam, Body, FlexPoint, Link, Load, NhPoint, RigidPoint, Sensor, Spring
from .linalg import numeric_point, to_numeric
from .system import GROUND, System

COORDINATE_SUFFIXES = ("x", "y", "z", "roll", "pitch", "yaw")
COORDINATE_UNITS = ("m", "m", "m", "rad", "rad", "rad")


def signal_name(name: str) -> str:
    """A python-control friendly signal name: no spaces, dots or LaTeX."""
    out = []
    for ch in name:
        if ch.isalnum() or ch == "_":
            out.append(ch)
        elif ch in " -.":
            out.append("_")
    s = "".join(out).strip("_")
    while "__" in s:
        s = s.replace("__", "_")
    return s or "signal"


@dataclass
class Connector:
    """Resolved geometry of one item acting between two bodies."""

    item: object
    body_index: tuple[int, int]
    radius: tuple[sp.Matrix, sp.Matrix]
    unit: sp.Matrix | None
    length: sp.Expr | None
    bf: sp.Matrix
    bm: sp.Matrix
    rows: sp.Matrix  # nrows x 6N

    @property
    def name(self) -> str:
        return self.item.name

    @property
    def nrows(self) -> int:
        return self.bf.shape[0] + self.bm.shape[0]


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
    links: list[Connector] = field(default_factory=list)
    rigid_points: list[Connector] = field(default_factory=list)
    nh_points: list[Connector] = field(default_factory=list)
    springs: list[Connector] = field(default_factory=list)
    flex_points: list[Connector] = field(default_factory=list)
    beams: list[tuple[Connector, sp.Matrix, sp.Matrix, sp.Matrix]] = field(default_factory=list)
    wings: list[tuple[Connector, sp.Matrix, sp.Matrix]] = field(default_factory=list)
    actuators: list[Connector] = field(default_factory=list)
    sensors: list[Connector] = field(default_factory=list)
    load_force: sp.Matrix | None = None
    load_stiffness: sp.Matrix | None = None

    @property
    def n(self) -> int:
        """Number of bodies including ground."""
        return len(self.bodies)

    @property
    def coordinate_names(self) -> list[str]:
        return [f"{signal_name(b)}_{s}" for b in self.body_names[:-1] for s in COORDINATE_SUFFIXES]

    def drop_ground(self, m: sp.Matrix, rows: bool = True, cols: bool = True) -> sp.Matrix:
        d = 6 * (self.n - 1)
        if rows:
            m = m[:d, :]
        if cols:
            m = m[:, :d]
        return m


def _body_index(names: list[str], name: str, item: str) -> int:
    try:
        return names.index(name)
    except ValueError:
        known = ", ".join(n for n in names)
        raise UnknownBodyError(item, f"unknown body '{name}' (bodies: {known})") from None


def _check_body(b: Body, point: dict) -> None:
    m = b.mass
    if m.free_symbols:
        mval = float(m.xreplace({s: point.get(s, 1.0) for s in m.free_symbols}))
    else:
        mval = float(m)
    if mval < 0:
        raise InertiaError(b.name, f"negative mass {m}")
    inertia = to_numeric(b.inertia_matrix, {s: point.get(s, 1.0)
                                             for s in b.inertia_matrix.free_symbols})
    ev = np.linalg.eigvalsh(inertia)
    if ev.min() < -1e-9 * max(1.0, abs(ev).max()):
        raise InertiaError(
            b.name,
            f"inertia matrix is not positive semi-definite (eigenvalues {np.round(ev, 6)})",
        )
    if any(c != 0 for c in b.angular_velocity):
        h = b.inertia_matrix * b.angular_velocity
        c = b.angular_velocity.cross(h)
        if any(sp.simplify(e) != 0 for e in c):
            raise ModelError(b.name, "angular_velocity must be along a principal axis "
                                     "(the body is not spinning about an axis of symmetry)")


def _rows(N: int, idx: tuple[int, int], r: tuple, bf: sp.Matrix, bm: sp.Matrix) -> sp.Matrix:
    nf, nm = bf.shape[0], bm.shape[0]
    out = sp.zeros(nf + nm, 6 * N)
    for sign, b, rad in ((1, idx[0], r[0]), (-1, idx[1], r[1])):
        blk = sp.zeros(nf + nm, 6)
        if nf:
            blk[:nf, :3] = bf
            blk[:nf, 3:] = -bf * skew(rad)
        if nm:
            blk[nf:, 3:] = bm
        out[:, 6 * b : 6 * b + 6] += sign * blk
    return out


def _connector(item, names, bodies, N, locations, forces, moments, unit, length) -> Connector:
    b1, b2 = item.bodies
    i1 = _body_index(names, b1, item.name)
    i2 = _body_index(names, b2, item.name)
    if i1 == i2:
        raise ModelError(item.name, f"connects body '{b1}' to itself")
    r1 = locations[0] - bodies[i1].location
    r2 = locations[1] - bodies[i2].location
    bf = direction_rows(forces, unit)
    bm = direction_rows(moments, unit)
    rows = _rows(N, (i1, i2), (r1, r2), bf, bm)
    return Connector(item, (i1, i2), (r1, r2), unit, length, bf, bm, rows)


def _point_connector(item, names, bodies, N) -> Connector:
    needs_axis = item.forces in (1, 2) or item.moments in (1, 2)
    unit = check_unit_axis(item.axis, item.name) if needs_axis else item.axis
    if item.rolling_axis is not None:
        check_unit_axis(item.rolling_axis, item.name, "rolling_axis")
    loc = item.location
    return _connector(item, names, bodies, N, (loc, loc), item.forces, item.moments, unit, None)


def _line_connector(item, names, bodies, N, twist: bool) -> Connector:
    unit, L = unit_between(item.locations[0], item.locations[1], item.name)
    return _connector(item, names, bodies, N, item.locations, int(not twist), int(twist), unit, L)


def _beam_matrices(con: Connector, beam: Beam):
    """Beam rows (8 x 6N), stiffness and lumped mass (8 x 8), as EoM's line_bend_jacobian."""
    unit, L = con.unit, con.length
    t = unit.cross(beam.perp)
    if all(sp.simplify(c) == 0 for c in t):
        raise GeometryError(beam.name, "perp must not be parallel to the beam")
    t = (t / sp.sqrt(sum(c**2 for c in t))).applyfunc(sp.simplify)
    nu = (-unit.cross(t)).row_join(t)
    N = con.rows.shape[1] // 6
    rows = sp.zeros(8, 6 * N)
    for k, (b, rad) in enumerate(zip(con.body_index, con.radius, strict=True)):
        blk = sp.zeros(4, 6)
        blk[:2, :3] = nu.T
        blk[:2, 3:] = -nu.T * skew(rad)
        blk[2:, 3:] = nu.T
        rows[4 * k : 4 * k + 4, 6 * b : 6 * b + 6] += blk
    l = L
    Dm = sp.Matrix([[0, 0, 0, -1, 0, 0, 0, 1], [2 / l, 0, 0, 1, -2 / l, 0, 0, 1],
                    [0, 0, -1, 0, 0, 0, 1, 0], [0, 2 / l, -1, 0, 0, -2 / l, -1, 0]])
    ei1, ei2 = beam.stiffness
    S = (Dm.T * sp.diag(ei1, 3 * ei1, ei2, 3 * ei2) * Dm) / l
    E = sp.Matrix([[6, 0, 0, l, 6, 0, 0, -l], [8, 0, 0, l, -8, 0, 0, l],
                   [0, 6, -l, 0, 0, 6, l, 0], [0, 8, -l, 0, 0, -8, -l, 0]])
    Mi = beam.mass_per_length * l / 432 * (E.T * sp.diag(sp.Rational(111, 37), 1,
                                                          sp.Rational(111, 37), 1) * E)
    return rows, S, Mi


def assemble(system: System) -> Assembly:
    """Resolve every item of ``system`` into matrices of the 6-per-body coordinates.

    Raises
    ------
    ModelError
        (and subclasses) naming the item: unknown body, zero length, bad axis,
        negative mass, non-positive-definite inertia.
    """
    from .items.wing import Wing  # local: the wing module imports assembly helpers

    bodies = system.bodies + [Body(GROUND)]
    names = [b.name for b in bodies]
    N = len(bodies)
    symbols = set()
    for b in bodies:
        symbols |= b.mass.free_symbols | b.inertia_matrix.free_symbols
    point = numeric_point(symbols)
    for b in bodies[:-1]:
        _check_body(b, point)

    mass = sp.zeros(6 * N, 6 * N)
    V = sp.zeros(6 * N, 6 * N)
    mom = sp.zeros(6 * N, 6 * N)
    for k, b in enumerate(bodies[:-1]):
        s = 6 * k
        mass[s : s + 3, s : s + 3] = b.mass * sp.eye(3)
        mass[s + 3 : s + 6, s + 3 : s + 6] = b.inertia_matrix
        h = b.inertia_matrix * b.angular_velocity
        mom[s + 3 : s + 6, s + 3 : s + 6] = -skew(h)
        mom[s : s + 3, s + 3 : s + 6] = -skew(b.mass * b.velocity)
        V[s : s + 3, s + 3 : s + 6] = skew(b.velocity)

    asm = Assembly(system, bodies, names, mass, V, mom)
    force = sp.zeros(6 * N, 1)
    kload = sp.zeros(6 * N, 6 * N)
    for item in system.items:
        if isinstance(item, Body):
            continue
        if isinstance(item, Load):
            i = _body_index(names, item.body, item.name)
            g = _body_index(names, item.frame, item.name)
            r = item.location - bodies[i].location
            F, Mo = item.force, item.moment
            force[6 * i : 6 * i + 3, 0] += F
            force[6 * i + 3 : 6 * i + 6, 0] += Mo + skew(r) * F
            kload[6 * i : 6 * i + 3, 6 * i + 3 : 6 * i + 6] -= skew(F)
            kload[6 * i : 6 * i + 3, 6 * g + 3 : 6 * g + 6] += skew(F)
            t = skew(r) * skew(F) + skew(Mo)
            kload[6 * i + 3 : 6 * i + 6, 6 * i + 3 : 6 * i + 6] -= t
            kload[6 * i + 3 : 6 * i + 6, 6 * g + 3 : 6 * g + 6] += t
        elif isinstance(item, Link):
            asm.links.append(_line_connector(item, names, bodies, N, twist=False))
        elif isinstance(item, Spring):
            asm.springs.append(_line_connector(item, names, bodies, N, twist=item.twist))
        elif isinstance(item, RigidPoint):
            asm.rigid_points.append(_point_connector(item, names, bodies, N))
        elif isinstance(item, NhPoint):
            asm.nh_points.append(_point_connector(item, names, bodies, N))
        elif isinstance(item, FlexPoint):
            asm.flex_points.append(_point_connector(item, names, bodies, N))
        elif isinstance(item, Beam):
            con = _line_connector(item, names, bodies, N, twist=False)
            rows, S, Mi = _beam_matrices(con, item)
            asm.beams.append((con, rows, S, Mi))
        elif isinstance(item, Wing):
            i = _body_index(names, item.body, item.name)
            loc = item.location
            con = _connector(item, names, bodies, N, (loc, loc), 3, 3, None, None)
            con.item = item
            D = item.damping_matrix(bodies[i])
            f0 = item.static_force(bodies[i])
            asm.wings.append((con, D, f0))
            if f0 is not None:
                # follower load: the derivatives already hold the change with attitude
                force[6 * i : 6 * i + 6, 0] += con.rows[:, 6 * i : 6 * i + 6].T * f0
        elif isinstance(item, Actuator):
            asm.actuators.append(_line_connector(item, names, bodies, N, twist=item.twist))
        elif isinstance(item, Sensor):
            asm.sensors.append(_line_connector(item, names, bodies, N, twist=item.twist))
        else:
            raise ModelError(getattr(item, "name", None),
                             f"unsupported item type {type(item).__name__}")
    asm.load_force = force
    asm.load_stiffness = kload
    actuator_names = [a.name for a in asm.actuators]
    for s in asm.sensors:
        if s.item.actuator is not None and s.item.actuator not in actuator_names:
            raise ModelError(s.name, f"unknown actuator '{s.item.actuator}'")
    return asm


def velocity_rows(asm: Assembly, con: Connector, convention: str) -> sp.Matrix:
    """Coefficients on ``p`` of the velocity across an item (``rows p' + vrows p``).

    ``convention="eom"``: EoM's body-frame velocities, ``rows * V``, which for an
    item between two bodies moving at ``v0`` adds ``v0 x (theta1 - theta2)``.

    ``convention="consistent"``: the relative velocity of the two attachment
    points expressed in the frame of the first body (of the second if the first
    is ground): only ``b_f skew(v0_1 - v0_2)`` on that body's rotation.  For an
    item tied to ground the two conventions agree.
    """
    if convention == "eom":
        return con.rows * asm.velocity
    i1, i2 = con.body_index
    ground = asm.n - 1
    frame = i2 if i1 == ground else i1
    dv = asm.bodies[i1].velocity - asm.bodies[i2].velocity
    out = sp.zeros(con.rows.shape[0], con.rows.shape[1])
    nf = con.bf.shape[0]
    if nf and any(c != 0 for c in dv):
        out[:nf, 6 * frame + 3 : 6 * frame + 6] = con.bf * skew(dv)
    return out
