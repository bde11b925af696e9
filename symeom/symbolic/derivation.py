"""The recipe: from a System to its symbolic linearized equations of motion.

One call per step (thesis Chapter 2)::

    assemble -> partition the coordinates (per kinematic group) -> Newton-Euler,
    reduced item by item -> static preload and tangent stiffness (where they
    survive the reduction) -> (nonholonomic speeds) -> outputs -> Equations

With ``w = p' + V p`` (body-frame velocities, eq. 2.11) the Newton-Euler
equations ``mass w' + L w + K p = F u + G u' + reactions`` become, in ``p``,
``mass p'' + (mass V + L) p' + (K + L V) p``.  The inertial part of ``L V``
vanishes; the damper part ``H^T D H V`` is where the conventions differ (see
:func:`symeom.symbolic.assembly.velocity_rows`).  Every product is formed per
body or per item in the independent coordinates (``p = T q``), so the cost
follows the size of the model, not the square of its number of bodies.
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Sequence
from typing import NamedTuple

import sympy as sp

from ..errors import ModelError, ModelWarning
from ..items.api import Elastic
from .assembly import (
    COORDINATE_SUFFIXES,
    COORDINATE_UNITS,
    Assembly,
    BodyBlocks,
    Placed,
    assemble,
    signal_name,
    velocity_rows,
)
from .blocks import Accumulator, ReducedRows, canonical, padded_maps
from .conditions import collect
from .equations import Equations
from .generic import GenericMatrix
from .lag import append_lag_states, lag_force_columns, lag_set
from .linalg import Field, product, solve_exact
from .massless import eliminate_massless
from .near_redundancy import exact_velocity_rows, velocity_near_redundancy
from .nominal import check_nominal_motion
from .preload import Statics
from .reduced import ReducedEquations
from .reduction import (
    CoordinateSpec,
    Partition,
    check_independent,
    check_mass,
    default_preference,
    partition,
    partition_dense,
)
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
        ``"joints"``: hinge angles (``<hinge>_angle``, body 2 relative to body
        1 about the hinge axis) first, then the bodies' rotations, then their
        translations.  Default: chosen per kinematic group (bodies joined by
        constraints), preferring bodies with mass, in definition order, and each
        body's x, y, z, roll, pitch, yaw in that order; the constraints then fix
        the others.  So a pendulum hinged at its pivot gets its bob's ``x``
        (the first free coordinate), not the hinge angle: pass
        ``coordinates=["bob_pitch"]`` or ``"joints"`` for the angle (any
        independent choice gives the same dynamics, and the choice never
        depends on which parameters are symbols).  Joint coordinates also keep
        symbolic results short: a fully symbolic bicycle takes about 2 s in the
        default coordinates (a fresh process on a loaded 2-core machine) and under 1 s
        in ``"joints"`` (A of 8.3 k operations); a
        nonholonomic model whose default constraint map divides by symbolic lever
        arms gets a :class:`~symeom.errors.ModelWarning` that says so.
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
    check_nominal_motion(asm)
    part, dropped = partition(asm, default_preference(asm), coordinates)
    if coordinates is None and asm.nonholonomic:
        _warn_if_long_map(system, asm, part)
    nq = part.nq

    # Newton-Euler, reduced body by body and item by item: M_acc q'' + C_acc q' + K_acc q
    M_acc, C_acc, K_acc = (Accumulator((nq, nq)) for _ in range(3))
    for k in range(asm.nbodies):
        _add_body(part.maps[k], asm.mass[k], asm.momentum[k], asm.kinematics[k],
                  M_acc, C_acc, K_acc)
    reduced = {}
    for pl in asm.elastic:
        vrows = velocity_rows(asm, pl, convention)
        reduced[id(pl)] = _add_elastic(part, pl, vrows, M_acc, C_acc, K_acc)
    for i, j, blk in asm.load_stiffness:
        K_acc.add_congruence(part.maps[i], blk, part.maps[j])
    # static preload and the tangent stiffness it gives
    statics = Statics(asm, part, reduced, dropped, convention)
    statics.check_equilibrium()
    _tangent_stiffness(asm, statics, K_acc)

    _check_speeds(speeds, part.names, bool(asm.nonholonomic))
    F, G = _inputs(asm, part)
    nu, ny = F.cols, len(asm.outputs)
    lags = lag_set(asm, asm.lag_states)
    if len(lags):  # lag forces ride along as input columns, channels as outputs
        F = F.row_join(lag_force_columns(lags, part))
        G = G.row_join(sp.zeros(part.nq, len(lags)))
    full = ReducedEquations.holonomic(part.names, M_acc.to_matrix(), C_acc.to_matrix(),
                                      K_acc.to_matrix(), F, G)
    # massless coordinates (first order or condensed), else nonholonomic speeds
    massless = {b.name for b in asm.bodies if b.mass == 0}
    body_of = lambda c: _body_of(asm, c)  # noqa: E731
    eqs = eliminate_massless(full, bool(asm.nonholonomic), body_of)
    if eqs is not None:
        check_mass(eqs.M, [v[: -len("_dot")] for v in eqs.speeds], body_of, massless)
    else:
        check_mass(full.M, full.coordinates, body_of, massless)
        eqs = _nonholonomic(system, asm, part, full, speeds, convention, dropped) \
            if asm.nonholonomic else full
    # outputs, read in all coordinates q_all = P q (+ H u), q' = R q + S v (+ Fq u)
    out = _outputs(asm, part, eqs.R, eqs.S, convention, lags.channels, eqs.Fq,
                   eqs.P if eqs.condensed else None, eqs.H)
    units = [_unit_of(c) for c in eqs.coordinates]
    if len(lags) and eqs.Fq is not None:
        raise ModelError(None, "lag states together with an input on a first-order massless "
                               "coordinate are not supported")
    if len(lags):  # the item-contributed first-order states, appended last
        eqs, out = append_lag_states(lags, eqs, out, nu, ny)
        units += lags.units

    return Equations(
        name=system.name,
        convention=convention,
        coordinates=eqs.coordinates,
        speeds=eqs.speeds,
        inputs=[signal_name(a.name) for a in asm.inputs],
        outputs=[signal_name(s.name) for s in asm.outputs],
        M=_clean(eqs.M), C=_clean(eqs.C), K=_clean(eqs.K), F=_clean(eqs.F), G=_clean(eqs.G),
        R=_clean(eqs.R), S=_clean(eqs.S),
        Fq=_clean(eqs.Fq) if eqs.Fq is not None else sp.zeros(len(eqs.coordinates), nu),
        Cq=_clean(out.Cq), Cv=_clean(out.Cv), Ca=_clean(out.Ca), D=_clean(out.D),
        parameters=list(system.parameters),
        input_units=[a.record.units for a in asm.inputs],
        output_units=[s.record.units for s in asm.outputs],
        coordinate_units=units,
        speed=_speed_symbol(asm),
        system=system,
        statics=statics,
        conditions=collect(system.items),
        derivation_seconds=time.perf_counter() - t0,
    )


def _check_speeds(speeds: Sequence[CoordinateSpec] | None, q_names: list[str],
                  nonholonomic: bool) -> None:
    """Refuse ``speeds=`` that name unknown speeds, or that a holonomic system cannot use."""
    if speeds is None:
        return
    rates = [f"{q}_dot" for q in q_names]
    for spec in speeds:
        names = [spec] if isinstance(spec, str) else list(dict(spec[1]))
        for name in names:
            if name not in rates:
                raise ModelError(None, f"unknown speed '{name}' in speeds= (the coordinate "
                                       f"rates: {', '.join(rates)})")
    if not nonholonomic and list(speeds) != rates:
        raise ModelError(None, "speeds= chooses the independent speeds of a system with "
                               "nonholonomic constraints; this one has none (its speeds are "
                               f"the coordinate rates {', '.join(rates)}): choose "
                               "coordinates= instead")


def _nonholonomic(system: System, asm: Assembly, part: Partition, eqs: ReducedEquations,
                  speeds: Sequence[CoordinateSpec] | None, convention: str, dropped: list,
                  ) -> ReducedEquations:
    """Independent speeds ``v`` (``q' = R q + S v``) and the holonomic equations ``eqs``
    written in them (``dropped``: the holonomic rows left out as redundant)."""
    nq = part.nq
    nh = [part.rows(c.blocks, c.nrows) for c in asm.nonholonomic]
    A_nh = sp.Matrix.vstack(*[r.dense(nq) for r in nh])
    B_nh = sp.Matrix.vstack(*[part.rows(velocity_rows(asm, c, convention), c.nrows).dense(nq)
                              for c in asm.nonholonomic])
    owners, r = [], 0
    for c in asm.nonholonomic:
        owners.append((c, r, c.nrows))
        r += c.nrows
    A_nh, B_nh, keep = _independent_nonholonomic(system, A_nh, B_nh, owners)
    stay = velocity_near_redundancy(system, *exact_velocity_rows(asm, dropped, keep))
    A_nh, B_nh = A_nh.extract(stay, list(range(nq))), B_nh.extract(stay, list(range(nq)))
    qdot = [f"{q}_dot" for q in eqs.coordinates]
    S, v_names = partition_dense(A_nh, qdot, list(range(nq)), speeds, what="speed")
    # small dense algebra over the q, all in one field (converted once)
    f = Field(_nh_solve_map(A_nh, qdot, v_names), B_nh, eqs.M, eqs.C, eqs.K, eqs.F, eqs.G, S)
    X, Bn, Md, Cd, Kd, Fd, Gd, Sd = f.dms
    Rd = -(X * Bn)
    St = Sd.transpose()
    MR_C = Md * Rd + Cd
    return ReducedEquations(
        coordinates=list(eqs.coordinates), speeds=v_names,
        M=f.matrix(St * Md * Sd), C=f.matrix(St * MR_C * Sd), K=f.matrix(St * (MR_C * Rd + Kd)),
        F=f.matrix(St * Fd), G=f.matrix(St * Gd), R=f.matrix(Rd), S=S, P=sp.eye(nq))


def _add_body(T: ReducedRows, mass: sp.Matrix, mom: sp.Matrix, V: sp.Matrix,
              M_acc: Accumulator, C_acc: Accumulator, K_acc: Accumulator) -> None:
    """A body's ``T^T mass T``; in the body frame also ``T^T (mass V + momentum) T`` on the
    rates and ``T^T momentum V T`` on the coordinates."""
    if not T.cols:
        return
    f = Field(T.mat, mass, mom, V)
    t, ms, mo, v = f.dms
    tt = t.transpose()
    M_acc.add(T.cols, T.cols, f.matrix(tt * ms * t))
    moving = any(e != 0 for e in V) or any(e != 0 for e in mom)
    if moving:
        C_acc.add(T.cols, T.cols, f.matrix(tt * (ms * v + mo) * t))
        K_acc.add(T.cols, T.cols, f.matrix(tt * (mo * v) * t))


def _add_elastic(part: Partition, pl: Placed[Elastic], vblocks: BodyBlocks,
                 M_acc: Accumulator, C_acc: Accumulator, K_acc: Accumulator) -> ReducedRows:
    """A flexible item's ``H^T S H + H^T D Hv`` (stiffness), ``H^T D H + H^T Mi Hv``
    (damping) and ``H^T Mi H`` (inertance), ``H`` its rows in ``q`` and ``Hv`` the speed
    terms of its velocity; all in one field.  Returns ``H``."""
    rec = pl.record
    bodies = sorted(set(pl.blocks) | set(vblocks))
    cols, maps = padded_maps(part.maps, bodies)
    if not cols:
        return ReducedRows((), sp.zeros(pl.nrows, 0))
    z = sp.zeros(pl.nrows, 6)
    mats = [pl.blocks.get(b, z) for b in bodies] + [vblocks.get(b, z) for b in bodies]
    mats += [maps[b] for b in bodies] + [rec.stiffness, rec.damping, rec.inertance]
    f = Field(*mats)
    nb = len(bodies)
    rows, vrows, tmaps = f.dms[:nb], f.dms[nb : 2 * nb], f.dms[2 * nb : 3 * nb]
    S, D, Mi = f.dms[3 * nb :]
    H = rows[0] * tmaps[0]
    Hv = vrows[0] * tmaps[0]
    for k in range(1, nb):
        H = H + rows[k] * tmaps[k]
        Hv = Hv + vrows[k] * tmaps[k]
    Ht = H.transpose()
    has = [any(e != 0 for e in m) for m in (rec.stiffness, rec.damping, rec.inertance)]
    has_v = any(any(e != 0 for e in m) for m in vblocks.values())
    if has[0] or (has[1] and has_v):
        K = Ht * S * H if has[0] else None
        if has[1] and has_v:
            K = Ht * D * Hv if K is None else K + Ht * D * Hv
        K_acc.add(cols, cols, f.matrix(K))
    if has[1] or (has[2] and has_v):
        C = Ht * D * H if has[1] else None
        if has[2] and has_v:
            C = Ht * Mi * Hv if C is None else C + Ht * Mi * Hv
        C_acc.add(cols, cols, f.matrix(C))
    if has[2]:
        M_acc.add(cols, cols, f.matrix(Ht * Mi * H))
    return ReducedRows(cols, f.matrix(H))


def _warn_if_long_map(system: System, asm: Assembly, part: Partition, limit: int = 100) -> None:
    """Warn when the default coordinates make the dependent coordinates follow through
    divisions by symbolic expressions in a map of more than ``limit`` operations (a
    fully symbolic bicycle: 405, seconds to reduce; a truck-trailer's hitch: 5), and
    name the joint coordinates if their map is shorter."""
    entries = [e for m in part.maps for e in m.mat if e != 0]
    if not any(sp.fraction(e)[1].free_symbols for e in entries):
        return
    ops = sum(sp.count_ops(e) for e in entries)
    if ops <= limit:
        return
    joints, _ = partition(asm, default_preference(asm), "joints")
    joint_ops = sum(sp.count_ops(e) for m in joints.maps for e in m.mat if e != 0)
    hint = (f"coordinates='joints' ({', '.join(joints.names)}; a map of {joint_ops} "
            "operations) keeps it short" if joint_ops < ops else
            "choose coordinates= whose constraint map is short")
    warnings.warn(
        f"{system.name}: in the default coordinates ({', '.join(part.names)}) the "
        f"constraint map divides by symbolic lever arms ({ops} operations), so the "
        f"nonholonomic results are long (and slower to derive); {hint}",
        ModelWarning, stacklevel=3)


def _tangent_stiffness(asm: Assembly, statics: Statics, K_acc: Accumulator) -> None:
    """Add the Hessians that survive the reduction, with the preloads they need."""
    if statics.unloaded:
        return
    for placed in asm.constraints + asm.elastic:
        if not statics.survives(placed):
            continue
        forces = statics.constraint_forces if placed in asm.constraints else \
            statics.elastic_forces
        lam = forces[id(placed)]
        if all(e == 0 for e in lam):
            continue
        for key, terms in statics.reduced_hessian(placed, lam).terms.items():
            K_acc.terms[key] += terms


def _inputs(asm: Assembly, part: Partition) -> tuple[sp.Matrix, sp.Matrix]:
    nq, nu = part.nq, len(asm.inputs)
    F, G = sp.zeros(nq, nu), sp.zeros(nq, nu)
    for k, a in enumerate(asm.inputs):
        rows = part.rows(a.blocks, a.nrows).dense(nq)
        F[:, k] = -(a.record.gain * rows).T
        G[:, k] = -(a.record.rate_gain * rows).T
    return F, G


class OutputMatrices(NamedTuple):
    """``y = Cq q + Cv v + Ca v' + D u``."""

    Cq: sp.Matrix
    Cv: sp.Matrix
    Ca: sp.Matrix
    D: sp.Matrix


def _outputs(asm: Assembly, part: Partition, R: sp.Matrix, S: sp.Matrix, convention: str,
             extra: Sequence = (), Fq: sp.Matrix | None = None, P: sp.Matrix | None = None,
             H: sp.Matrix | None = None) -> OutputMatrices:
    """Output matrices of the sensors, then of the ``extra`` readings (lag channels).

    The items' rows read all coordinates ``q_all = P q + H u`` (``P``: massless
    coordinates condensed, ``H``: their static deflection by an input) with
    ``q' = R q + S v + Fq u``: a position reading gets ``H``, a rate reading ``Fq``,
    in ``D``; a reading that would need the input's rate (the rate of a condensed
    coordinate an input moves, the acceleration of a first-order one it drives) is
    refused."""
    nq, nv = R.shape[1], S.shape[1]
    readings = list(asm.outputs) + list(extra)
    ny, nu = len(readings), len(asm.inputs)
    Cq, Cv, Ca, D = sp.zeros(ny, nq), sp.zeros(ny, nv), sp.zeros(ny, nv), sp.zeros(ny, nu)
    act_names = [a.name for a in asm.inputs]

    def rate_refused(s: Placed, what: str) -> ModelError:
        return ModelError(s.name, f"reads the {what} of a massless coordinate that an input "
                                  "moves directly (it would need the input's rate): read "
                                  "a position there, or give the body mass")

    for i, s in enumerate(readings):
        it = s.record
        cT = -it.gain * part.rows(s.blocks, s.nrows).dense(part.nq)
        cV = None
        if it.order > 1 and it.frame == "body":
            cV = -it.gain * part.rows(velocity_rows(asm, s, convention),
                                      s.nrows).dense(part.nq)
        if H is not None:  # position readings of q_all: their part H u
            if it.order > 1 and not product(cT, H).is_zero_matrix:
                raise rate_refused(s, "rate")
            if it.order == 1:
                D[i, :] += product(cT, H)
            elif cV is not None and it.order == 2:
                D[i, :] += product(cV, H)
            elif cV is not None and not product(cV, H).is_zero_matrix:
                raise rate_refused(s, "rate")
        if P is not None:
            cT = product(cT, P)
            cV = product(cV, P) if cV is not None else None
        if it.order == 1:
            Cq[i, :] = cT
        else:
            cTR, cTS = product(cT, R), product(cT, S)
            if it.order == 2:
                Cq[i, :] = cTR
                Cv[i, :] = cTS
                if cV is not None:
                    Cq[i, :] += cV
                if Fq is not None:
                    D[i, :] += product(cT, Fq)
            else:
                if Fq is not None:
                    if not product(cT, Fq).is_zero_matrix:
                        raise rate_refused(s, "acceleration")
                    D[i, :] += product(cTR, Fq)
                    if cV is not None:
                        D[i, :] += product(cV, Fq)
                Ca[i, :] = cTS
                Cq[i, :] = product(cTR, R)
                Cv[i, :] = product(cTR, S)
                if cV is not None:
                    Cq[i, :] += product(cV, R)
                    Cv[i, :] += product(cV, S)
        if it.actuator is not None:
            D[i, act_names.index(it.actuator)] += it.actuator_gain
    return OutputMatrices(Cq, Cv, Ca, D)


def _independent_nonholonomic(system: System, A_nh: sp.Matrix, B_nh: sp.Matrix,
                              owners: list) -> tuple[sp.Matrix, sp.Matrix, list[int]]:
    """The nonholonomic rows, in ``q``, without those that repeat others, and those kept.

    Repeated rows are refused, unless the system declares redundant constraints
    (``redundant_constraints="least_norm"``): a velocity constraint carries no static
    reaction, so a repeated one is simply left out (two trailer tyres on one axle).
    """
    if system.redundant_constraints != "least_norm":
        check_independent(A_nh, owners, "constraints")
        return A_nh, B_nh, list(range(A_nh.rows))
    keep, drop = GenericMatrix(A_nh).independent_rows()
    if not drop:
        return A_nh, B_nh, keep
    names = []
    for con, r0, n in owners:
        if any(r0 <= r < r0 + n for r in drop) and con.name not in names:
            names.append(con.name)
    warnings.warn(
        f"{system.name}: redundant nonholonomic constraints accepted as declared "
        f"(redundant_constraints='least_norm'): {', '.join(map(repr, names))} repeat(s) "
        f"what the others impose ({len(drop)} dependent row(s)); left out",
        ModelWarning, stacklevel=3)
    cols = list(range(A_nh.cols))
    return A_nh.extract(keep, cols), B_nh.extract(keep, cols), keep


def _nh_solve_map(A_nh: sp.Matrix, qdot: list[str], v_names: list[str]) -> sp.Matrix:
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
    return solve_exact(full, sp.eye(nq)[:, : A_nh.shape[0]])


def _body_of(asm: Assembly, coord: str) -> str:
    # exact match of "<body>_<suffix>": a prefix match took body "arm" for "arm_upper_yaw"
    prefix, _, suffix = coord.rpartition("_")
    for b in asm.bodies:
        if signal_name(b.name) == prefix and suffix in COORDINATE_SUFFIXES:
            return b.name
    return coord


def _unit_of(coord: str) -> str:
    suffix = coord.rsplit("_", 1)[-1]
    if suffix in COORDINATE_SUFFIXES:
        return COORDINATE_UNITS[COORDINATE_SUFFIXES.index(suffix)]
    return ""


def _speed_symbol(asm: Assembly) -> str | None:
    """The forward-speed parameter: the one symbol in the bodies' nominal x-velocities."""
    syms = set()
    for b in asm.bodies:
        syms |= b.velocity[0].free_symbols
    return next(iter(syms)).name if len(syms) == 1 else None


def _clean(m: sp.Matrix) -> sp.Matrix:
    return m.applyfunc(canonical) if m.rows and m.cols else m
