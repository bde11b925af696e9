"""Rigid body item."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

from ..errors import InertiaError, ModelError
from ._base import nonnegative, plain_floats, plain_fractions
from ._geometry import skew, vanishes
from .api import Condition, Context, Contribution, Inertia, Item, SignalNaming
from .fields import NONNEGATIVE, argument, option, scalar, text, vector3


@dataclass(frozen=True)
class Body(Item):
    """A rigid body.

    Parameters
    ----------
    name : str
        Unique name; its coordinates are named ``<name>_x`` ... ``<name>_yaw``
        (spaces become underscores).
    mass : number or expr, default 0
        Mass [kg], not negative (a symbol declared ``negative=True`` is refused
        too).  Zero is allowed where the constraints determine the motion.
    inertia : 3 numbers, default (0, 0, 0)
        Moments of inertia (Ixx, Iyy, Izz) about the centre of mass, global axes
        [kg m^2] (three numbers, not a 3x3 matrix).  The inertia matrix must be
        positive semi-definite, and when every principal moment is nonzero they
        must satisfy the triangle inequality (each at most the sum of the other
        two), as any real body does.  A zero moment is allowed without that
        check: it is how a planar model leaves out rotations the constraints
        remove (e.g. ``(0, I, 0)`` for a pitch-plane model).
    products : 3 numbers, default (0, 0, 0)
        Products of inertia (Ixy, Iyz, Izx), positive-integral convention
        (the inertia matrix has -Ixy off the diagonal) [kg m^2].
    location : 3 numbers
        Centre of mass in the reference configuration [m] (x forward, y left, z up).
    velocity : 3 numbers, default (0, 0, 0)
        Nominal velocity [m/s]; gives the centripetal terms and, through the
        kinematics, the speed dependence of items attached to the body.
    angular_velocity : 3 numbers, default (0, 0, 0)
        Nominal angular velocity [rad/s] (gyroscopic terms); must lie along a
        principal axis of symmetry.
    """

    #: Names of bodies become coordinate names (System.add keeps them distinct).
    signal_naming = SignalNaming("bodies", "coordinate names", "_x ...")

    name: str = argument(text)
    mass: sp.Expr = option(scalar, default=0, requires=NONNEGATIVE.with_error("InertiaError"))
    inertia: sp.Matrix = option(vector3, default=(0, 0, 0))
    products: sp.Matrix = option(vector3, default=(0, 0, 0))
    location: sp.Matrix = option(vector3, default=(0, 0, 0))
    velocity: sp.Matrix = option(vector3, default=(0, 0, 0))
    angular_velocity: sp.Matrix = option(vector3, default=(0, 0, 0))

    @property
    def inertia_matrix(self) -> sp.Matrix:
        """3x3 inertia matrix about the centre of mass [kg m^2]."""
        ixx, iyy, izz = self.inertia
        ixy, iyz, izx = self.products
        return sp.Matrix([[ixx, -ixy, -izx], [-ixy, iyy, -iyz], [-izx, -iyz, izz]])

    def __hash__(self) -> int:
        return hash(("Body", self.name))

    def contributions(self, ctx: Context) -> list[Contribution]:
        """Mass block, nominal momentum and EoM's kinematic block ``V`` (see :class:`Inertia`)."""
        self._check()
        mass = sp.zeros(6, 6)
        mass[:3, :3] = self.mass * sp.eye(3)
        mass[3:, 3:] = self.inertia_matrix
        momentum = sp.zeros(6, 6)
        momentum[3:, 3:] = -skew(self.inertia_matrix * self.angular_velocity)
        momentum[:3, 3:] = -skew(self.mass * self.velocity)
        kinematics = sp.zeros(6, 6)
        kinematics[:3, 3:] = skew(self.velocity)
        return [Inertia(self, mass, momentum, kinematics)]

    def check(self) -> None:
        """Refuse, at construction, a negative mass or moment (also by the symbols'
        assumptions), an inertia matrix that is not positive semi-definite, and
        principal moments that violate the triangle inequality."""
        nonnegative(self.mass, self.name, "mass", InertiaError)
        moments, products = plain_floats(self.inertia), plain_floats(self.products)
        if moments is None or products is None:  # read as SymPy numbers or expressions
            for axis, moment in zip("xyz", self.inertia, strict=True):
                nonnegative(moment, self.name, f"inertia I{axis}{axis}", InertiaError,
                            f"moment of inertia I{axis}{axis}")
            entries = [*self.inertia, *self.products]
            if not all(e.is_number for e in entries):
                # with symbols only their assumptions can decide (a random point cannot: a
                # product of inertia may be large next to the model's own values)
                self._triangle_symbolic()
                return
            moments, products = [float(e) for e in entries[:3]], [float(e) for e in entries[3:]]
        for axis, moment in zip("xyz", moments, strict=True):
            if moment < 0:
                raise InertiaError(self.name, f"negative moment of inertia I{axis}{axis} "
                                              f"{moment:.6g}")
        ixx, iyy, izz, ixy, iyz, izx = (*moments, *products)
        if ixy == iyz == izx == 0:  # principal axes: the moments are the eigenvalues
            ev = np.array(sorted((ixx, iyy, izz)))
        else:
            ev = np.linalg.eigvalsh(np.array([[ixx, -ixy, -izx], [-ixy, iyy, -iyz],
                                              [-izx, -iyz, izz]]))
        big = max(abs(ev).max(), 1e-300)
        if ev.min() < -1e-9 * big:
            raise InertiaError(
                self.name,
                f"inertia matrix is not positive semi-definite (eigenvalues {np.round(ev, 6)})",
            )
        if ev.min() > 1e-12 * big and ev[2] > (ev[0] + ev[1]) * (1 + 1e-9):
            raise InertiaError(
                self.name,
                f"principal moments of inertia {', '.join(f'{e:.6g}' for e in ev)} violate the "
                f"triangle inequality ({ev[2]:.6g} > {ev[0]:.6g} + {ev[1]:.6g}): no body has "
                "them (check the units and the order Ixx, Iyy, Izz)",
            )

    def conditions(self) -> list[Condition]:
        """The mass not negative; with symbolic moments or products, the inertia matrix
        positive semi-definite with principal moments that satisfy the triangle inequality
        (the checks :meth:`check` makes of numbers), to be checked at evaluation."""
        out = super().conditions()
        if not self.inertia_matrix.free_symbols:
            return out
        moments = tuple(self.inertia)
        if any(p != 0 for p in self.products):
            out.append(Condition(self.name, "inertia", "inertia",
                                 moments + tuple(self.products), None, "InertiaError"))
            return out
        for axis, m in zip("xyz", moments, strict=True):
            if m.free_symbols:
                out.append(Condition(self.name, f"moment of inertia I{axis}{axis}", "range",
                                     (m,), NONNEGATIVE.bounds, "InertiaError"))
        out.append(Condition(self.name, "inertia", "triangle", moments, None, "InertiaError"))
        return out

    def _triangle_symbolic(self) -> None:
        """The triangle inequality where the symbols' assumptions decide it."""
        if any(p != 0 for p in self.products):
            return
        m = list(self.inertia)
        if any(e.is_zero is not False for e in m):
            return
        for k in range(3):
            gap = sp.simplify(m[(k + 1) % 3] + m[(k + 2) % 3] - m[k])
            if gap.is_negative:
                raise InertiaError(self.name, f"moments of inertia {tuple(m)} violate the "
                                              "triangle inequality: no body has them")

    def _check(self) -> None:
        """Refuse a spin that the linearization cannot represent.

        EoM's (and symeom's) coordinates are small rotations about axes that do not
        turn with the nominal spin, and the gyroscopic term is ``-skew(I w0)``.  That
        is exact when the body is symmetric about its spin axis (the inertia does not
        change as it turns: a wheel, a rotor).  About any other axis the inertia in
        those axes varies with the spin angle, the coefficients are periodic, and the
        constant-coefficient result would be wrong (a stable pair instead of the
        intermediate-axis instability), so it is refused.
        """
        w = self.angular_velocity
        if all(c == 0 for c in w):
            return
        J = self.inertia_matrix
        if not all(vanishes(e) for e in w.cross(J * w)):
            raise ModelError(self.name, "angular_velocity must be along a principal axis of "
                                        "inertia (the body would not spin steadily)")
        n2 = sp.cancel(w.dot(w))
        P = sp.eye(3) - (w * w.T) / n2
        across = P * J * P
        iso = across - (across.trace() / 2) * P
        if not all(vanishes(e) for e in iso):
            raise ModelError(
                self.name, "spins about an axis that is not an axis of symmetry: the moments "
                "of inertia across the spin axis differ (or cannot be shown equal), and the "
                "linearization about a steady spin in non-spinning axes is exact only for a "
                "body symmetric about its spin axis; give equal moments across the axis, or "
                "model the spinning part as a symmetric rotor of its own")


def thin_rod(name: str, ends: Any, mass: Any, **body: Any) -> Body:
    """A slender uniform rod of ``mass`` [kg] between two points [m] (EoM's ``thin_rod``).

    Parameters
    ----------
    name : str
    ends : two 3-vectors
        The rod's end points [m], global axes.
    mass : number or expr
        Mass [kg].
    **body
        Further :class:`Body` fields (``velocity``, ``angular_velocity``).

    Returns
    -------
    Body
        Mass centre at the midpoint; inertia about it
        ``-(m/12) skew(L)^2 = (m/12)(|L|^2 I - L L^T)`` in global axes, ``L`` the
        rod vector: ``m |L|^2 / 12`` across the rod, zero along it.  Products of
        inertia in the positive-integral convention (``Ixy = (m/12) Lx Ly``).

    Raises
    ------
    ModelError
        If ``ends`` is not a pair of points, or the two ends coincide.

    Examples
    --------
    >>> rod = thin_rod("rod", ((0, 0, 0), (0, 0, 2)), mass=3)
    >>> tuple(rod.location), tuple(rod.inertia)
    ((0, 0, 1), (1, 1, 0))
    """
    if isinstance(ends, str) or len(ends) != 2:
        raise ModelError(name, f"ends must be two points, got {ends!r}")
    p1, p2 = (vector3(p, name, "ends") for p in ends)
    m = scalar(mass, name, "mass")
    e1, e2 = plain_fractions(p1), plain_fractions(p2)
    if e1 is not None and e2 is not None and isinstance(m, sp.Rational):
        # numbers: the same exact arithmetic in Python fractions (SymPy's is slow)
        Lf = [b - a for a, b in zip(e1, e2, strict=True)]
        if not any(Lf):
            raise ModelError(name, "the rod's two ends coincide (zero length)")
        cf = Fraction(int(m.p), int(m.q)) / 12
        LL = sum(x * x for x in Lf)
        return Body(name, mass=mass, inertia=[cf * (LL - x * x) for x in Lf],
                    products=[cf * Lf[0] * Lf[1], cf * Lf[1] * Lf[2], cf * Lf[2] * Lf[0]],
                    location=[(a + b) / 2 for a, b in zip(e1, e2, strict=True)], **body)
    L = p2 - p1
    if all(sp.sympify(c).is_zero for c in L):
        raise ModelError(name, "the rod's two ends coincide (zero length)")
    c = m / 12
    inertia = [c * (L.dot(L) - L[k] ** 2) for k in range(3)]
    products = [c * L[0] * L[1], c * L[1] * L[2], c * L[2] * L[0]]
    return Body(name, mass=mass, inertia=inertia, products=products,
                location=tuple((p1 + p2) / 2), **body)
