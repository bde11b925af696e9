"""The nominal (steady) motion must satisfy the constraints between moving bodies.

Every body has a nominal velocity ``v0`` and angular velocity ``w0`` (zero by
default).  A constraint's rows give the relative motion across it,
``sum_b J_b p_b``; the same rows applied to the nominal velocities,
``sum_b J_b [v0_b; w0_b]``, are the relative velocity the nominal motion would
need across the constraint.  For a constraint between two bodies (neither of
them ground) that must be zero, or no steady motion exists to linearize about:
a car at 20 m/s hitched to a trailer at 10 m/s, a wheel whose hub moves with
another speed than the fork holding it.  The derivation then refuses, naming
the item, the bodies and their velocities.

A massless body at rest is not checked either: it carries no momentum, so its
nominal motion is no statement about the steady motion; it moves as the
constraints make it (a tyre's contact patch that follows the wheel "in
rotation" does not spin with it, as in EoM's samples).  Where its constraints
join it only to bodies translating at one velocity (a suspension arm between a
chassis and an upright), the consistent convention's velocity terms take it at
that velocity (:func:`~symeom.symbolic.assembly.carried_velocities`).

Constraints to ground are not checked: as in EoM they hold the *perturbation*
of the motion (the ``speed`` constraint of a vehicle holds its forward speed
perturbation at zero, a slider its vertical motion), and the ground in a
vehicle model is the road the nominal motion runs over.

Symbolic velocities are decided exactly: the residual must simplify to zero
identically (``u`` and ``u`` pass, ``u1`` and ``u2`` do not, whatever the
values), because the equations are derived for every value of the symbols;
numeric residuals are zero to rounding (1e-12 of the terms).
"""

from __future__ import annotations

import sympy as sp

from ..errors import ContradictoryConstraintError
from ..items import GROUND
from .assembly import Assembly
from .blocks import canonical_sum

__all__ = ["check_nominal_motion", "follows_constraints", "nominal_motion_error"]


def _nominal(asm: Assembly, body: str) -> sp.Matrix:
    """``[v0; w0]`` of a body."""
    b = asm.bodies[asm.body_index(body)]
    return sp.Matrix.vstack(b.velocity, b.angular_velocity)


def _is_zero(terms: list[sp.Expr]) -> bool:
    """Whether a sum of terms is zero: exactly, or to rounding when all are numbers."""
    total = sp.Add(*terms)
    if total == 0:
        return True
    if not total.free_symbols:
        scale = sum(abs(float(t)) for t in terms)
        return abs(float(total)) <= 1e-12 * scale
    try:  # an exact rational-function zero first (cheap); simplify only when that fails
        if canonical_sum(terms) == 0:
            return True
    except (sp.polys.polyerrors.BasePolynomialError, TypeError, ValueError):
        pass
    if sp.simplify(total) == 0:
        return True
    exact = sp.nsimplify(total, rational=True)  # decimals written for exact values
    return bool(sp.simplify(exact) == 0)


def follows_constraints(asm: Assembly, body: str) -> bool:
    """A massless body at rest: its motion is whatever its constraints make it."""
    b = asm.bodies[asm.body_index(body)]
    return (b.mass == 0 and all(i == 0 for i in b.inertia)
            and not any(e != 0 for e in _nominal(asm, body)))


def describe_motion(asm: Assembly, body: str) -> str:
    b = asm.bodies[asm.body_index(body)]
    text = f"'{body}' velocity {tuple(b.velocity)}"
    if any(w != 0 for w in b.angular_velocity):
        text += f", angular velocity {tuple(b.angular_velocity)}"
    return text


def check_nominal_motion(asm: Assembly) -> None:
    """Refuse constraints between moving bodies that their nominal velocities violate.

    Raises
    ------
    ContradictoryConstraintError
        Naming the constraint, the bodies with their nominal velocities and the
        relative velocity across the constraint that would be needed.
    """
    for placed in asm.constraints + asm.nonholonomic:
        rows = placed.record.rows
        bodies = list(dict.fromkeys(rows.bodies))
        if GROUND in bodies or len([b for b in bodies if not follows_constraints(asm, b)]) < 2:
            continue
        if all(not any(e != 0 for e in _nominal(asm, b)) for b in bodies):
            continue
        terms: list[list[sp.Expr]] = [[] for _ in range(rows.nrows)]
        for b, blk in rows.blocks:
            v = _nominal(asm, b)
            for i in range(rows.nrows):
                terms[i] += [blk[i, j] * v[j] for j in range(6) if blk[i, j] != 0 and v[j] != 0]
        bad = [sp.Add(*t) for t in terms if not _is_zero(t)]
        if bad:
            shown = ", ".join(str(sp.nsimplify(r) if r.is_Float else r) for r in bad)
            raise nominal_motion_error(placed.name, placed.record.holonomic,
                                       [describe_motion(asm, b) for b in bodies], shown)


def nominal_motion_error(item: str, holonomic: bool, bodies: list[str],
                         shown: str) -> ContradictoryConstraintError:
    """The refusal of a constraint that the nominal motion violates (both paths)."""
    kind = "constraint" if holonomic else "nonholonomic constraint"
    return ContradictoryConstraintError(
        item,
        f"the nominal motion violates this {kind}: it joins "
        f"{' and '.join(bodies)}, and these velocities "
        f"would need a relative velocity {shown} [m/s or rad/s] across it (zero "
        "exactly: give the joined bodies a compatible steady motion, e.g. the same "
        "forward speed symbol); there is no steady motion to linearize about")
