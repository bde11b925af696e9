"""The float path: the linearized equations of motion of a system without symbols.

The recipe of :func:`symeom.derive` (:mod:`symeom.symbolic.derivation`), step
for step, in NumPy: the same items and assembly, the same choice of
coordinates (:mod:`.reduction`), the same conventions, static preloads and
tangent stiffness (:mod:`.statics`), massless coordinates and nonholonomic
speeds, and the same errors for bad input.  Only the arithmetic differs:
floats (relative rounding about 1e-15) instead of exact rationals, and rank
decisions with a scale-free tolerance (:mod:`.rank`) instead of exact ones.
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ...errors import (
    ModelError,
    ModelWarning,
    NoDynamicsError,
    SingularMassError,
    UnderconstrainedError,
)
from ...symbolic.assembly import signal_name
from ...symbolic.derivation import CONVENTIONS, _body_of, _unit_of
from ...symbolic.near_redundancy import velocity_near_redundancy
from ...symbolic.nominal import describe_motion, follows_constraints, nominal_motion_error
from ...symbolic.reduction import CoordinateSpec, default_preference, redundancy_message
from .assembly import FloatAssembly, NotANumber, as_float, float_assembly
from .equations import NumericEquations
from .massless import eliminate_massless
from .rank import independent_rows, is_negligible, rank
from .reduction import float_partition, select_speeds
from .statics import FloatStatics

__all__ = ["derive_numeric"]


def derive_numeric(system: Any, convention: str = "consistent",
                   coordinates: Sequence[CoordinateSpec] | str | None = None,
                   speeds: Sequence[CoordinateSpec] | None = None) -> NumericEquations:
    """Derive the linearized equations of motion of a numeric ``system`` in floating point.

    Same arguments, coordinates, conventions and errors as :func:`symeom.derive`;
    every item value must be a number (a model built with ``symbolic=()``).

    Returns
    -------
    NumericEquations
        Float matrices ``M, C, K, F, G, R, S, Cq, Cv, Ca, D``; ``compile()`` is
        immediate.

    Raises
    ------
    ModelError
        (subclasses) for bad input, naming the item; also when an item holds a symbol.

    Examples
    --------
    >>> from symeom.models.quarter_car import quarter_car
    >>> from symeom.numeric import derive_numeric
    >>> eqs = derive_numeric(quarter_car(symbolic=()))
    >>> eqs.M.shape
    (2, 2)
    """
    if convention not in CONVENTIONS:
        raise ModelError(None, f"convention must be one of {CONVENTIONS}, got {convention!r}")
    t0 = time.perf_counter()
    try:
        eqs = _derive(system, convention, coordinates, speeds)
    except NotANumber as exc:
        raise ModelError(system.name, f"the float path needs numbers, but the model has the "
                         f"symbol(s) {exc}: give them values (e.g. symbolic=()) or derive "
                         "exactly with symeom.derive") from None
    eqs.derivation_seconds = time.perf_counter() - t0
    return eqs


def _check_nominal_motion(fa: FloatAssembly) -> None:
    """:func:`symeom.symbolic.nominal.check_nominal_motion` in floats: the constraint
    rows between two moving bodies applied to their nominal velocities vanish."""
    asm = fa.asm
    nominal = np.concatenate([np.concatenate([as_float(b.velocity).ravel(),
                                              as_float(b.angular_velocity).ravel()])
                              for b in asm.bodies]) if asm.bodies else np.zeros(0)
    for holonomic, it in [(True, c) for c in fa.constraints] + [
            (False, c) for c in fa.nonholonomic]:
        names = [asm.bodies[k].name for k in it.bodies]
        if len([b for b in names if not follows_constraints(asm, b)]) < 2:
            continue
        terms = it.rows * nominal  # (rows, 6 nb): each term of each row's sum
        if not np.any(terms):
            continue
        residual = terms.sum(axis=1)
        bad = np.abs(residual) > 1e-12 * np.abs(terms).sum(axis=1)
        if np.any(bad):
            shown = ", ".join(f"{r:.6g}" for r in residual[bad])
            raise nominal_motion_error(it.name, holonomic,
                                       [describe_motion(asm, b) for b in names], shown)


def _derive(system: Any, convention: str, coordinates: Sequence[CoordinateSpec] | str | None,
            speeds: Sequence[CoordinateSpec] | None) -> NumericEquations:
    fa = float_assembly(system, convention)
    asm = fa.asm
    _check_nominal_motion(fa)
    part, dropped = float_partition(fa, default_preference(asm), coordinates)
    T, nq = part.T, part.nq
    M = T.T @ fa.mass @ T
    C = T.T @ fa.damping @ T
    K = T.T @ (fa.stiffness + fa.load_stiffness) @ T
    # the size of the terms each entry of M is summed from: a mass is a rounding of zero
    # only relative to them (a 1e-14 kg body next to a 1 kg one is a body with mass)
    M_terms = np.abs(T).T @ np.abs(fa.mass) @ np.abs(T)
    for it in fa.elastic:
        rec = it.record
        H = it.rows @ T
        Hv = it.vrows @ T if it.vrows is not None else None
        S, D, Mi = (as_float(m) for m in (rec.stiffness, rec.damping, rec.inertance))
        K += H.T @ S @ H
        C += H.T @ D @ H
        M += H.T @ Mi @ H
        if np.any(Mi):
            M_terms += np.abs(H).T @ np.abs(Mi) @ np.abs(H)
        if Hv is not None:
            K += H.T @ D @ Hv
            C += H.T @ Mi @ Hv
    statics = FloatStatics(fa, part, dropped)
    statics.check_equilibrium()
    K += statics.tangent_stiffness()
    F, G = _inputs(fa, T)
    body_of = lambda c: _body_of(asm, c)  # noqa: E731
    massless = {b.name for b in asm.bodies if b.mass == 0}
    q_names = part.names
    red = eliminate_massless(M, M_terms, C, K, F, G, q_names, bool(fa.nonholonomic), body_of)
    Fq = None
    if red is not None:
        q_names, v_names, Fq = red.coordinates, red.speeds, red.Fq
        M, C, K, F, G, R, S = red.M, red.C, red.K, red.F, red.G, red.R, red.S
        _check_mass(M, [v[: -len("_dot")] for v in v_names], body_of, massless)
        Cq, Cv, Ca, Dm = _outputs(fa, T, R, S, red.P, Fq)
        if red.H is not None:
            Dm = Dm + _static_feedthrough(fa, T, red.H)
    else:
        _check_mass(M, q_names, body_of, massless)
        if fa.nonholonomic:
            R, S, v_names, M, C, K, F, G = _nonholonomic(system, fa, T, q_names, speeds,
                                                         M, C, K, F, G, dropped)
        else:
            R, S = np.zeros((nq, nq)), np.eye(nq)
            v_names = [f"{q}_dot" for q in q_names]
        Cq, Cv, Ca, Dm = _outputs(fa, T, R, S)
    return NumericEquations(
        name=system.name, convention=convention, coordinates=list(q_names),
        speeds=list(v_names), inputs=[signal_name(a.name) for a in fa.inputs],
        outputs=[signal_name(s.name) for s in fa.outputs],
        M=M, C=C, K=K, F=F, G=G, R=R, S=S, Cq=Cq, Cv=Cv, Ca=Ca, D=Dm, Fq=Fq,
        input_units=[a.record.units for a in fa.inputs],
        output_units=[s.record.units for s in fa.outputs],
        coordinate_units=[_unit_of(c) for c in q_names],
        speed=None,  # the speed symbol of the exact path: here every velocity is a number
        system=system, statics=statics)


def _inputs(fa: FloatAssembly, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    nq, nu = T.shape[1], len(fa.inputs)
    F, G = np.zeros((nq, nu)), np.zeros((nq, nu))
    for k, it in enumerate(fa.inputs):
        rows = it.rows @ T
        F[:, k] = -(float(as_float(it.record.gain)) * rows).sum(axis=0)
        G[:, k] = -(float(as_float(it.record.rate_gain)) * rows).sum(axis=0)
    return F, G


def _outputs(fa: FloatAssembly, T: np.ndarray, R: np.ndarray, S: np.ndarray,
             P: np.ndarray | None = None, Fq: np.ndarray | None = None
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``Cq, Cv, Ca, D`` of the sensors with ``q' = R q + S v (+ Fq u)``, the readings
    taken in all coordinates ``q_all = P q`` (the exact path's ``_outputs``; the static
    deflection ``H u`` of condensed coordinates is :func:`_static_feedthrough`'s)."""
    nq, nv = R.shape[1], S.shape[1]
    ny, nu = len(fa.outputs), len(fa.inputs)
    Cq, Cv, Ca, D = np.zeros((ny, nq)), np.zeros((ny, nv)), np.zeros((ny, nv)), np.zeros((ny, nu))
    act = [a.name for a in fa.inputs]
    for i, it in enumerate(fa.outputs):
        rec = it.record
        cT = (-float(as_float(rec.gain)) * (it.rows @ T)).sum(axis=0)
        cV = None
        if rec.frame == "body" and it.vrows is not None:
            cV = (-float(as_float(rec.gain)) * (it.vrows @ T)).sum(axis=0)
        if P is not None:
            cT = cT @ P
            cV = cV @ P if cV is not None else None
        if rec.order == 1:
            Cq[i] = cT
        elif rec.order == 2:
            Cq[i], Cv[i] = cT @ R, cT @ S
            if cV is not None:
                Cq[i] += cV
            if Fq is not None:
                D[i] += cT @ Fq
        else:
            if Fq is not None:
                size = float(np.abs(cT).max(initial=0.0)) * float(np.abs(Fq).max())
                if not is_negligible(cT @ Fq, size):
                    raise ModelError(it.name, "reads the acceleration of a massless "
                                              "coordinate that an input moves directly (it "
                                              "would need the input's rate): read a position "
                                              "there, or give the body mass")
                D[i] += cT @ R @ Fq
                if cV is not None:
                    D[i] += cV @ Fq
            Ca[i] = cT @ S
            Cq[i], Cv[i] = cT @ R @ R, cT @ R @ S
            if cV is not None:
                Cq[i] += cV @ R
                Cv[i] += cV @ S
        if rec.actuator is not None:
            D[i, act.index(rec.actuator)] += float(as_float(rec.actuator_gain))
    return Cq, Cv, Ca, D


def _nonholonomic(system: Any, fa: FloatAssembly, T: np.ndarray, q_names: list[str],
                  speeds: Sequence[CoordinateSpec] | None, M: np.ndarray, C: np.ndarray,
                  K: np.ndarray, F: np.ndarray, G: np.ndarray, dropped: list
                  ) -> tuple[Any, ...]:
    """``R, S, v_names`` of the independent speeds and the equations in them (``dropped``:
    the holonomic rows left out as redundant, (placed, row) pairs)."""
    A = np.vstack([it.rows @ T for it in fa.nonholonomic])
    B = np.vstack([(it.vrows @ T) if it.vrows is not None else np.zeros((it.rows.shape[0],
                                                                          T.shape[1]))
                   for it in fa.nonholonomic])
    owners, r = [], 0
    for it in fa.nonholonomic:
        owners.append((it, r, it.rows.shape[0]))
        r += it.rows.shape[0]
    keep, drop = independent_rows(A)
    if drop:
        names = list(dict.fromkeys(it.name for it, r0, n in owners
                                   if any(r0 <= d < r0 + n for d in drop)))
        if system.redundant_constraints != "least_norm":
            from ...errors import RedundantConstraintError

            raise RedundantConstraintError(names[0] if len(names) == 1 else None,
                                           redundancy_message(names, len(drop), "constraints"))
        warnings.warn(
            f"{system.name}: redundant nonholonomic constraints accepted as declared "
            f"(redundant_constraints='least_norm'): {', '.join(map(repr, names))} repeat(s) "
            f"what the others impose ({len(drop)} dependent row(s)); left out",
            ModelWarning, stacklevel=3)
        A, B = A[keep], B[keep]
    # rows independent only to within rounding: the exact path's rule, over the body
    # coordinates beside the independent holonomic rows
    skip = {(id(p), r) for p, r in dropped}
    held = [(c.placed, r) for c in fa.constraints for r in range(c.rows.shape[0])]
    H = np.vstack([c.rows for c in fa.constraints] or [np.zeros((0, T.shape[0]))])
    kept = [i for i, (p, r) in enumerate(held) if (id(p), r) not in skip]
    V = np.vstack([it.rows for it in fa.nonholonomic])[keep]
    moving = [(it.placed, r) for it in fa.nonholonomic for r in range(it.rows.shape[0])]
    stay = velocity_near_redundancy(system, H[kept], V, [held[i] for i in kept]
                                    + [moving[i] for i in keep])
    A, B = A[stay], B[stay]
    qdot = [f"{q}_dot" for q in q_names]
    S, v_names = select_speeds(A, qdot, speeds)
    nq = len(q_names)
    sel = np.zeros((len(v_names), nq))
    for k, v in enumerate(v_names):
        if v not in qdot:
            raise ModelError(None, "combined speeds are not supported with nonholonomic "
                                   "constraints yet; choose speeds among the coordinate rates")
        sel[k, qdot.index(v)] = 1.0
    X = np.linalg.solve(np.vstack([A, sel]), np.eye(nq)[:, : A.shape[0]])
    R = -(X @ B)
    MR_C = M @ R + C
    return (R, S, v_names, S.T @ M @ S, S.T @ MR_C @ S, S.T @ (MR_C @ R + K), S.T @ F,
            S.T @ G)


def _static_feedthrough(fa: FloatAssembly, T: np.ndarray, H: np.ndarray) -> np.ndarray:
    """``D`` of the outputs from the static deflection ``q_all = P q + H u`` of condensed
    massless coordinates an input moves: a position reading gets its part ``H u``; a
    reading of its rate is refused (the exact path's rule in ``_outputs``)."""
    n = H.shape[0]
    # with R = 0: Cq holds a position reading's row (cT, or cV of a body-frame rate), and
    # Cv, Ca the rate and acceleration readings' rows times H
    Cq0, Cv0, Ca0, _ = _outputs(fa, T, np.zeros((n, n)), H)
    _, raw_v, raw_a, _ = _outputs(fa, T, np.zeros((n, n)), np.eye(n))
    rows = max(float(np.abs(Cq0).max(initial=0.0)), float(np.abs(raw_v).max(initial=0.0)),
               float(np.abs(raw_a).max(initial=0.0)))
    size = rows * float(np.abs(H).max(initial=0.0))
    for i, it in enumerate(fa.outputs):
        if not (is_negligible(Cv0[i], size) and is_negligible(Ca0[i], size)):
            raise ModelError(it.name, "reads the rate of a massless coordinate that an input "
                                      "moves directly (it would need the input's rate): read "
                                      "a position there, or give the body mass")
    return Cq0 @ H


def _check_mass(M: np.ndarray, coordinates: list[str], body_of: Callable[[str], str | None],
                massless: set[str]) -> None:
    """The exact path's :func:`~symeom.symbolic.reduction.check_mass`, with :mod:`.rank`."""
    if M.shape[0] == 0:
        raise NoDynamicsError(None, "the system has no degree of freedom")
    if rank(M) == M.shape[0]:
        return
    w, v = np.linalg.eigh((M + M.T) / 2)
    null = v[:, np.argmin(np.abs(w))]
    coord = coordinates[int(np.argmax(np.abs(null)))]
    body = body_of(coord)
    if body in massless:
        raise UnderconstrainedError(
            body, f"massless body with coordinate '{coord}' that the constraints do not "
                  "determine: constrain it, or give it mass")
    if not np.any(M):
        raise NoDynamicsError(None, "the system has no mass: nothing to accelerate")
    hint = ""
    if coord.endswith(("_roll", "_pitch", "_yaw")):
        hint = ("; a body with no moment of inertia about that axis needs a constraint on its "
                "rotation (e.g. a RigidPoint with moments=3, or a slider) or an inertia")
    raise SingularMassError(body, f"the reduced mass matrix is singular along '{coord}'{hint}")
