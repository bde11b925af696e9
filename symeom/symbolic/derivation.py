"""The recipe: from a System to its symbolic linearized equations of motion.

One call per step (thesis Chapter 2)::

    assemble -> constraints and flexible items -> static preload -> tangent
    stiffness -> Newton-Euler in 6-per-body coordinates -> partition the
    coordinates -> (nonholonomic speeds) -> outputs -> Equations

With ``w = p' + V p`` (body-frame velocities, eq. 2.11) the Newton-Euler
equations ``mass w' + L w + K p = F u + G u' + reactions`` become, in ``p``,
``mass p'' + (mass V + L) p' + (K + L V) p``.  The inertial part of ``L V``
vanishes; the damper part ``H^T D H V`` is where the conventions differ (see
:func:`symeom.symbolic.assembly.velocity_rows`).
"""

from __future__ import annotations

import time
from collections.abc import Sequence

import sympy as sp

from ..errors import ModelError
from .assembly import COORDINATE_UNITS, Assembly, assemble, signal_name, velocity_rows
from .equations import Equations
from .linalg import cancel_matrix, congruence, product, solve_exact
from .preload import constraint_rows, elastic_rows, solve_preload, tangent_stiffness
from .reduction import CoordinateSpec, check_independent, check_mass, partition
from .system import System

CONVENTIONS = ("consistent", "eom")


def derive(
    system: System,
    convention: str = "consistent",
    coordinates: Sequence[CoordinateSpec] | None = None,
    speeds: Sequence[CoordinateSpec] | None = None,
) -> Equations:
    """Derive the linearized equations of motion of ``system`` symbolically.

    Parameters
    ----------
    system : System
    convention : {"consistent", "eom"}, default "consistent"
        Velocity across items.  ``"consistent"``: the relative velocity of the
        two attachment points in the frame of the first body (ground at rest).
        ``"eom"``: EoM's body-frame velocities ``w = p' + V p`` of each body,
        which adds ``u (theta1 - theta2)`` to a damper between two bodies moving
        at ``u``; use it to reproduce EoM and the thesis tables.
    coordinates : list, optional
        The independent coordinates: names such as ``"chassis_z"`` or
        ``(name, {"front_yaw": 1, "rear_yaw": -1})`` linear combinations.
        Default: chosen deterministically, preferring bodies with mass, in
        definition order, and each body's x, y, z, roll, pitch, yaw in that order.
    speeds : list, optional
        Independent speeds of a nonholonomic system (names ``<coordinate>_dot``
        or combinations of them); default chosen as for ``coordinates``.

    Returns
    -------
    Equations

    Raises
    ------
    ModelError
        (subclasses) for bad input, naming the item.

    Examples
    --------
    >>> import symeom
    >>> from symeom.models.quarter_car import quarter_car
    >>> eqs = symeom.derive(quarter_car(symbolic="all"))
    >>> eqs.coordinates
    ['sprung_z', 'unsprung_z']
    """
    if convention not in CONVENTIONS:
        raise ModelError(None, f"convention must be one of {CONVENTIONS}, got {convention!r}")
    t0 = time.perf_counter()
    asm = assemble(system)
    d = 6 * (asm.n - 1)

    J, J_owners = constraint_rows(asm)
    check_independent(J[:, :d], J_owners, "constraints")
    nh_rows, nh_owners, r = [], [], 0
    for con in asm.nonholonomic:
        nh_rows.append(con)
        nh_owners.append((con, J.shape[0] + r, con.nrows))
        r += con.nrows
    if nh_rows:
        both = J.col_join(sp.Matrix.vstack(*[c.rows for c in nh_rows]))
        check_independent(both[:, :d], J_owners + nh_owners, "constraints")

    el = elastic_rows(asm)
    pre = solve_preload(asm, J, el)
    Kt = tangent_stiffness(asm, J_owners, el, pre)

    K6, C6, M6 = _newton_euler(asm, el, Kt, convention)
    F6, G6 = _inputs(asm)

    names = asm.coordinate_names
    preference = _preference(asm)
    T, q_names = partition(J[:, :d], names, preference, coordinates)

    massless = {b.name for b in asm.bodies[:-1] if b.mass == 0}
    Mq = congruence(T, M6)
    check_mass(Mq, q_names, lambda c: _body_of(asm, c), massless)
    Cq = congruence(T, C6)
    Kq = congruence(T, K6)
    Fq = product(T.T, F6)
    Gq = product(T.T, G6)
    nq = len(q_names)

    if nh_rows:
        A_nh = product(sp.Matrix.vstack(*[c.rows[:, :d] for c in nh_rows]), T)
        Vrows = sp.Matrix.vstack(*[velocity_rows(asm, c, convention)[:, :d] for c in nh_rows])
        B_nh = product(Vrows, T)
        qdot = [f"{q}_dot" for q in q_names]
        check_independent(A_nh, [(c, i, 1) for i, c in enumerate(_expand(nh_rows))],
                          "nonholonomic constraints")
        S, v_names = partition(A_nh, qdot, list(range(nq)), speeds, what="speed")
        R = -product(_nh_solve_map(A_nh, qdot, v_names), B_nh)
        M = congruence(S, Mq)
        MR_C = product(Mq, R) + Cq
        C = product(S.T, MR_C, S)
        K = product(S.T, product(MR_C, R) + Kq)
        F = product(S.T, Fq)
        G = product(S.T, Gq)
    else:
        S, R = sp.eye(nq), sp.zeros(nq, nq)
        v_names = [f"{q}_dot" for q in q_names]
        M, C, K, F, G = Mq, Cq, Kq, Fq, Gq

    Cq_out, Cv_out, Ca_out, D_out = _outputs(asm, T, R, S, convention)

    eqs = Equations(
        name=system.name,
        convention=convention,
        coordinates=q_names,
        speeds=v_names,
        inputs=[signal_name(a.name) for a in asm.inputs],
        outputs=[signal_name(s.name) for s in asm.outputs],
        M=_clean(M), C=_clean(C), K=_clean(K), F=_clean(F), G=_clean(G),
        R=_clean(R), S=_clean(S),
        Cq=_clean(Cq_out), Cv=_clean(Cv_out), Ca=_clean(Ca_out), D=_clean(D_out),
        parameters=list(system.parameters),
        input_units=[a.record.units for a in asm.inputs],
        output_units=[s.record.units for s in asm.outputs],
        coordinate_units=[_unit_of(c) for c in q_names],
        speed=_speed_symbol(asm),
        system=system,
    )
    eqs.preloads = _item_preloads(J_owners, el, pre)
    eqs.derivation_seconds = time.perf_counter() - t0
    return eqs


def _item_preloads(J_owners, el, pre) -> dict[str, sp.Matrix]:
    """Static force of each constraint and flexible item, in its own rows (EoM's preload)."""
    out = {}
    for con, r0, n in J_owners:
        out[con.name] = pre.constraint_forces[r0 : r0 + n, :]
    for con, r0, n in el.owners:
        out[con.name] = pre.elastic_forces[r0 : r0 + n, :]
    return out


def _newton_euler(asm: Assembly, el, Kt: sp.Matrix, convention: str):
    """Stiffness, damping and mass in the 6-per-body coordinates (ground dropped)."""
    H = el.H
    if H.shape[0]:
        Hv = sp.Matrix.vstack(*[velocity_rows(asm, con, convention) for con, _, _ in el.owners])
        Ht = H.T
        K_el = product(Ht, el.S, H)
        D_el = product(Ht, el.D, H)
        DV_el = product(Ht, el.D, Hv)
        Mi_el = product(Ht, el.Mi, H)
        MiV_el = product(Ht, el.Mi, Hv)
    else:
        z = sp.zeros(6 * asm.n, 6 * asm.n)
        K_el = D_el = DV_el = Mi_el = MiV_el = z
    V = asm.velocity
    mass = asm.mass + Mi_el
    # inertia: body masses in the body frame (mass V + momentum), inerters between points
    C6 = asm.mass * V + asm.momentum + MiV_el + D_el
    K6 = K_el + Kt + asm.load_stiffness + asm.momentum * V + DV_el
    drop = asm.drop_ground
    return drop(K6), drop(C6), drop(mass)


def _inputs(asm: Assembly):
    d = 6 * (asm.n - 1)
    if not asm.inputs:
        return sp.zeros(d, 0), sp.zeros(d, 0)
    F = sp.Matrix.hstack(*[-(a.record.gain * a.rows[:, :d]).T for a in asm.inputs])
    G = sp.Matrix.hstack(*[-(a.record.rate_gain * a.rows[:, :d]).T for a in asm.inputs])
    return F, G


def _outputs(asm: Assembly, T, R, S, convention: str):
    d = 6 * (asm.n - 1)
    nq, nv = T.shape[1], S.shape[1]
    ny, nu = len(asm.outputs), len(asm.inputs)
    Cq, Cv, Ca, D = sp.zeros(ny, nq), sp.zeros(ny, nv), sp.zeros(ny, nv), sp.zeros(ny, nu)
    act_names = [a.name for a in asm.inputs]
    TR, TS = product(T, R), product(T, S)
    for i, s in enumerate(asm.outputs):
        it = s.record
        c = -it.gain * s.rows[:, :d]
        cT = product(c, T)
        if it.order == 1:
            Cq[i, :] = cT
        else:
            cTR, cTS = product(c, TR), product(c, TS)
            cV = -it.gain * velocity_rows(asm, s, convention)[:, :d] if it.frame == "body" else None
            if it.order == 2:
                Cq[i, :] = cTR
                Cv[i, :] = cTS
                if cV is not None:
                    Cq[i, :] += product(cV, T)
            else:
                Ca[i, :] = cTS
                Cq[i, :] = product(cTR, R)
                Cv[i, :] = product(cTR, S)
                if cV is not None:
                    Cq[i, :] += product(cV, TR)
                    Cv[i, :] += product(cV, TS)
        if it.actuator is not None:
            D[i, act_names.index(it.actuator)] = it.actuator_gain
    return Cq, Cv, Ca, D


def _nh_solve_map(A_nh, qdot, v_names):
    """X with q' = X [-B q; v]: the first block of [A; C_v]^-1 (so R = -X_1 B)."""
    nq = len(qdot)
    sel = sp.zeros(len(v_names), nq)
    # S has unit rows for chosen speeds when they are plain coordinates' rates
    for k, v in enumerate(v_names):
        if v in qdot:
            sel[k, qdot.index(v)] = 1
        else:
            raise ModelError(None, "combined speeds are not supported with nonholonomic "
                                   "constraints yet; choose speeds among the coordinate rates")
    full = A_nh.col_join(sel)
    inv_first = solve_exact(full, sp.eye(nq)[:, : A_nh.shape[0]])
    return inv_first


def _expand(cons):
    out = []
    for c in cons:
        out += [c] * c.nrows
    return out


def _preference(asm: Assembly) -> list[int]:
    massive, massless = [], []
    for k, b in enumerate(asm.bodies[:-1]):
        (massless if b.mass == 0 else massive).append(k)
    return [6 * k + j for k in massive + massless for j in range(6)]


def _body_of(asm: Assembly, coord: str) -> str:
    # exact match of "<body>_<suffix>": a prefix match took body "arm" for "arm_upper_yaw"
    prefix, _, suffix = coord.rpartition("_")
    for b in asm.body_names[:-1]:
        if signal_name(b) == prefix and suffix in ("x", "y", "z", "roll", "pitch", "yaw"):
            return b
    return coord


def _unit_of(coord: str) -> str:
    from .assembly import COORDINATE_SUFFIXES

    suffix = coord.rsplit("_", 1)[-1]
    if suffix in COORDINATE_SUFFIXES:
        return COORDINATE_UNITS[COORDINATE_SUFFIXES.index(suffix)]
    return ""


def _speed_symbol(asm: Assembly) -> str | None:
    """The forward-speed parameter: the one symbol in the bodies' nominal x-velocities."""
    syms = set()
    for b in asm.bodies[:-1]:
        syms |= b.velocity[0].free_symbols
    return next(iter(syms)).name if len(syms) == 1 else None


def _clean(m: sp.Matrix) -> sp.Matrix:
    return cancel_matrix(m) if m.free_symbols else m
