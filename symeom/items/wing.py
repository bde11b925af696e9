"""Aerodynamic surface item (thesis Chapter 3).

Axes are the vehicle's: x forward, y left, z up, with the body-frame velocity
perturbation ``w = [u, v, w, p, q, r]`` of the wing's body at the wing point.
The wing adds the aerodynamic force ``f = (q S / U) A w`` where ``A`` is the
bracket of thesis eq. 3.39::

    [ CXu   0      CXw   0         c/2 CXq    0        ]
    [ 0     CYv    0     b/2 CYp   0          b/2 CYr  ]
    [ CZu   0      CZw   0         c/2 CZq    0        ]
    [ 0     b Clv  0     b^2/2 Clp 0          b^2/2 Clr]
    [ c Cmu 0      c Cmw 0         c^2/2 Cmq  0        ]
    [ 0     b Cnv  0     b^2/2 Cnp 0          b^2/2 Cnr]

with ``q = rho U^2 / 2``, ``S = span * chord``, ``b = span``, ``c = chord``.
In EoM's terms it is a flex point to ground with damping matrix
``-(q S / U) A``.  Because ``w_z = z' + U theta_y``, a tilt of the body at
speed U changes the angle of attack: a stiffness ``q S CZw`` per radian, and a
plunge velocity damps (eq. 3.12).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from ..errors import FieldError, ModelError
from ._base import flag, nonnegative, scalar, vector3
from .airfoil import LiftCurve, cambered_coefficients, naca4
from .api import (
    GROUND,
    BodyState,
    Condition,
    Context,
    Contribution,
    Elastic,
    Input,
    Item,
    Output,
    StaticLoad,
    point_rows,
)
from .fields import NONNEGATIVE, POSITIVE, argument, body_ref, option, optional, text
from .unsteady import IndicialFunction, damping_inertance, unsteady_parts

DERIVATIVE_NAMES = (
    "CXu", "CXw", "CXq", "CYv", "CYp", "CYr", "CZu", "CZw", "CZq",
    "Clv", "Clp", "Clr", "Cmu", "Cmw", "Cmq", "Cnv", "Cnp", "Cnr",
)
STATIC_NAMES = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")


def _positive_length(value: Any, item: str, field: str) -> sp.Expr:
    """A span or chord [m]: positive (by value, or by its symbols' assumptions)."""
    v = scalar(value, item, field)
    if v.is_Rational:  # a plain number: no assumptions to ask (they cost ~0.2 ms)
        if v.p <= 0:
            raise ModelError(item, f"{field} must be positive, got {v}")
        return v
    if (v.is_number and not v > 0) or v.is_nonpositive:
        raise ModelError(item, f"{field} must be positive, got {v}")
    return v


def _derivatives(value: Any, item: str, field: str) -> dict:
    """Stability derivatives by name (``DERIVATIVE_NAMES``), each a scalar."""
    if value is not None and not isinstance(value, dict):
        raise FieldError(item, "derivatives must be a dict of stability derivatives, got "
                               f"{type(value).__name__}")
    value = dict(value or {})
    bad = sorted(set(value) - set(DERIVATIVE_NAMES))
    if bad:
        raise ModelError(item, f"unknown derivative name(s) {', '.join(bad)}; "
                               f"known: {', '.join(DERIVATIVE_NAMES)}")
    return {k: scalar(v, item, f"derivatives[{k!r}]") for k, v in value.items()}


def _density(value: Any, item: str, field: str) -> sp.Expr:
    """An air density [kg/m^3], not negative."""
    rho = scalar(value, item, field)
    nonnegative(rho, item, field, ModelError, "air density rho")
    return rho


def _static(value: Any, item: str, field: str) -> dict | None:
    """Static coefficients by name (``STATIC_NAMES``), or None."""
    if value is None:
        return None
    if not isinstance(value, dict):
        raise FieldError(item, "static must be a dict of static coefficients or None, got "
                               f"{type(value).__name__}")
    bad = sorted(set(value) - set(STATIC_NAMES))
    if bad:
        raise ModelError(item, f"unknown static coefficient(s) {', '.join(bad)}")
    return {k: scalar(v, item, f"static[{k!r}]") for k, v in value.items()}


def _unsteady(value: Any, item: str, field: str) -> IndicialFunction | None:
    """None / "quasi-steady" (no lag), "jones", or an :class:`IndicialFunction`."""
    return IndicialFunction.make(value, item)


def _lift_curve(value: Any, item: str, field: str) -> LiftCurve | None:
    """A :class:`~symeom.items.airfoil.LiftCurve`, or None."""
    if value is not None and not isinstance(value, LiftCurve):
        raise FieldError(item, f"{field} must be a LiftCurve or None, got "
                               f"{type(value).__name__}")
    return value


@dataclass(frozen=True)
class Wing(Item):
    """An aerodynamic surface attached to a body.

    Parameters
    ----------
    name : str
    body : str or Body
        The body the wing is fixed to.
    location : 3-vector
        Reference point (quarter chord) [m].
    span, chord : number or expr
        [m], both positive.
    derivatives : dict
        Stability derivatives (names in ``DERIVATIVE_NAMES``; missing ones are
        zero), per radian, in the x-forward / z-up axes above.
    rho : number, default 1.23
        Air density [kg/m^3], not negative.
    airspeed : number or expr, optional
        Airspeed U [m/s]; default: the body's nominal forward speed.
    static : dict, optional
        Static coefficients ``CX, CY, CZ, Cl, Cm, Cn`` at the reference state;
        their force ``q S [CX, CY, CZ, b Cl, c Cm, b Cn]`` enters the static
        equilibrium (preload) as a follower load.  ``None``: no static load.
    unsteady : None, "quasi-steady", "jones" or IndicialFunction, default None
        Lift lag (:mod:`symeom.items.unsteady`): ``None`` is the quasi-steady wing of
        the thesis; ``"jones"`` R. T. Jones' two-pole approximation of Wagner's
        function; the lag states are coordinates ``<wing>_lag1, ...`` (``<wing>_w_lag1``
        ... when several velocity channels are lagged) [m/s or rad/s].
    apparent_mass : bool, optional
        Add thin-airfoil apparent mass (non-circulatory lift and moment, reference
        point at the quarter chord, lift along z); default: with ``unsteady`` for a
        wing lifting along z (``CZw`` not zero).
    lift_curve : LiftCurve, optional
        Nonlinear lift for time simulation with stall: the wing then has an input
        ``<wing>_stall_lift`` [N] (a force along its z axis at the wing point) and an
        output ``<wing>_alpha`` [rad] (its angle-of-attack perturbation ``-w_z / U``:
        tilt, body angle of attack and plunge velocity over airspeed), used by
        :func:`symeom.analysis.stall_feedback`.
    """

    name: str = argument(text)
    body: str = argument(body_ref)
    location: sp.Matrix = argument(vector3)
    span: sp.Expr = argument(_positive_length, requires=POSITIVE)
    chord: sp.Expr = argument(_positive_length, requires=POSITIVE)
    derivatives: dict = option(_derivatives, default=None)
    rho: sp.Expr = option(_density, default=1.23, requires=NONNEGATIVE)
    airspeed: sp.Expr | None = option(optional(scalar), default=None)
    static: dict | None = option(_static, default=None)
    unsteady: IndicialFunction | None = option(_unsteady, default=None)
    apparent_mass: bool | None = option(optional(flag), default=None)
    lift_curve: LiftCurve | None = option(_lift_curve, default=None)

    def check(self) -> None:
        """Apparent mass (default: with ``unsteady``) and stall need lift along z."""
        lifts_along_z = self.derivatives.get("CZw", 0) != 0
        if self.apparent_mass is None:
            object.__setattr__(self, "apparent_mass", self.unsteady is not None and lifts_along_z)
        elif self.apparent_mass and not lifts_along_z:
            raise ModelError(self.name, "apparent_mass is the thin-airfoil added mass of a "
                                        "wing lifting along z (CZw); this wing has no CZw")
        if self.lift_curve is not None and not lifts_along_z:
            raise ModelError(self.name, "lift_curve needs the lift slope CZw (a wing lifting "
                                        "along z); this wing has none")

    def conditions(self) -> list[Condition]:
        """The fields' open requirements and those of a symbolic indicial function
        (:meth:`~symeom.items.unsteady.IndicialFunction.conditions`)."""
        out = super().conditions()
        if self.unsteady is not None:
            out += self.unsteady.conditions(self.name)
        return out

    @property
    def bodies(self) -> tuple[str, str]:
        return (self.body, GROUND)

    @property
    def area(self) -> sp.Expr:
        """Planform area S = span * chord [m^2]."""
        return self.span * self.chord

    def speed(self, body: BodyState) -> sp.Expr:
        """Airspeed U [m/s] (the body's forward speed unless given)."""
        U = self.airspeed if self.airspeed is not None else body.velocity[0]
        if U == 0:
            why = ("the given airspeed is 0" if self.airspeed is not None
                   else "the body has no forward speed and no airspeed is given")
            raise ModelError(self.name, f"zero airspeed: {why}, so q S / U is undefined")
        return U

    def bracket(self) -> sp.Matrix:
        """The 6x6 bracket of thesis eq. 3.39 (dimensionless coefficients times lengths)."""
        return wing_bracket(self.derivatives, self.span, self.chord, sp.Matrix)

    def damping_matrix(self, body: BodyState) -> sp.Matrix:
        """EoM-style damping matrix ``-(q S / U) A`` [N s/m, ...] (force = -D w)."""
        return damping_inertance(self.rho, self.speed(body), self.span, self.chord,
                                 self.bracket(), False, sp.Matrix, sp.pi)[0]

    def static_force(self, body: BodyState) -> sp.Matrix | None:
        """Static force and moment at the wing point, body axes [N, N m], or None."""
        if not self.static:
            return None
        return wing_static_force(self.static, self.rho, self.speed(body), self.span,
                                 self.chord, sp.Matrix)

    def contributions(self, ctx: Context) -> list[Contribution]:
        """Six damping rows to still air (forces and moments at the wing point) and,
        with static coefficients, their follower load."""
        body = ctx.body(self.body, self.name)
        loc = self.location
        rows = point_rows(ctx, self.name, (self.body, GROUND), (loc, loc), sp.eye(3),
                          sp.eye(3))
        U = self.speed(body)
        damping, inertance, lag = unsteady_parts(self, rows, U, self.unsteady,
                                                 bool(self.apparent_mass))
        out: list[Contribution] = [Elastic(self, rows, sp.zeros(6, 6), damping, inertance)]
        if lag is not None:
            out.append(lag)
        if self.lift_curve is not None:
            out += self._stall_signals(ctx, U)
        f0 = self.static_force(body)
        if f0 is not None:
            # follower load: the derivatives already hold its change with attitude
            out.append(StaticLoad(self, self.body, rows.blocks[0][1].T * f0))
        return out

    def _stall_signals(self, ctx: Context, U: sp.Expr) -> list[Contribution]:
        """The stall-lift input (force along z) and the angle-of-attack output."""
        loc = self.location
        zrow = point_rows(ctx, self.name, (self.body, GROUND), (loc, loc),
                          sp.Matrix([[0, 0, 1]]), sp.zeros(0, 3))
        return [Input(WingSignal(f"{self.name} stall lift", self), zrow, -1, 0, "N"),
                Output(WingSignal(f"{self.name} alpha", self), zrow, 1 / U, 2, "body", None,
                       0, "rad")]

    @classmethod
    def flat_plate(cls, name: str, body: Any, location: Any, span: Any, chord: Any,
                   alpha0: Any = 0, cl_alpha: Any = 2 * sp.pi, rho: Any = 1.23,
                   airspeed: Any = None, orientation: str = "horizontal",
                   static_load: bool = True, **options: Any) -> Wing:
        """A thin flat-plate wing with derivatives estimated from its geometry.

        Thesis eqs. 3.43-3.46 with ``AR = span / chord``::

            CL_alpha = cl_alpha / (1 + cl_alpha / (pi AR))
            CL0 = CL_alpha alpha0,  CD0 = CL0^2 / (pi AR),  CD_alpha = 2 CL0 CL_alpha / (pi AR)

        and, in the x-forward / z-up axes (angle of attack ``alpha = alpha0 - w/U``)::

            CXu = -2 CD0,  CXw = CD_alpha - CL0,  CZu = 2 CL0,  CZw = -(CL_alpha + CD0)

        A ``"vertical"`` fin has its lift along y instead (side force from
        sideslip ``v/U``): ``CYv = -(CL_alpha + CD0)``, ``CXu = -2 CD0``.

        Parameters
        ----------
        alpha0 : number or expr
            Reference angle of attack [rad] (negative: downforce).
        cl_alpha : number or expr, default 2 pi
            2-D lift slope [1/rad].  With floats among ``span, chord, alpha0,
            cl_alpha`` and no symbols the coefficients are computed in floats
            (:func:`plate_lift`); exact inputs keep ``pi`` exact.
        static_load : bool, default True
            Put the static lift and drag ``q S (CL0, CD0)`` into the preload.
        **options
            ``unsteady``, ``apparent_mass``, ``lift_curve`` as for :class:`Wing`.
        """
        CLa, CL0, CD0, CDa = plate_lift(span, chord, alpha0, cl_alpha, name)
        span, chord = scalar(span, name, "span"), scalar(chord, name, "chord")
        static_load = flag(static_load, name, "static_load")
        if orientation == "horizontal":
            der = {"CXu": -2 * CD0, "CXw": CDa - CL0, "CZu": 2 * CL0, "CZw": -(CLa + CD0)}
            static = {"CX": -CD0, "CZ": CL0}
        elif orientation == "vertical":
            der = {"CXu": -2 * CD0, "CYv": -(CLa + CD0)}
            static = {"CX": -CD0, "CY": CL0}
        else:
            raise ModelError(name, f"orientation must be 'horizontal' or 'vertical', "
                                   f"got {orientation!r}")
        return cls(name, body, location, span, chord, derivatives=der, rho=rho,
                   airspeed=airspeed, static=static if static_load else None, **options)

    @classmethod
    def naca(cls, name: str, body: Any, location: Any, span: Any, chord: Any, code: str,
             alpha0: Any = 0, rho: Any = 1.23, airspeed: Any = None, static_load: bool = True,
             **options: Any) -> Wing:
        """A wing of NACA 4-digit section ``code`` by thin-airfoil theory.

        :func:`~symeom.items.airfoil.naca4` gives the zero-lift angle and the quarter-chord
        moment; the derivatives are :meth:`flat_plate`'s with the lift counted from the
        zero-lift angle, and the static lift, drag and moment
        ``q S (CL0, CD0, c cm_c/4)`` enter the static equilibrium (``static_load``).
        The reference point is the quarter chord.  Without ``lift_curve`` in
        ``options`` none is set; pass ``LiftCurve(alpha0=..., alpha_zero_lift=
        naca4(code).alpha_zero_lift)`` for stall.

        Parameters
        ----------
        code : str
            ``"2412"`` say.
        alpha0 : number or expr
            Geometric angle of attack of the chord at the reference state [rad].
        """
        span, chord = scalar(span, name, "span"), scalar(chord, name, "chord")
        alpha0 = scalar(alpha0, name, "alpha0")
        static_load = flag(static_load, name, "static_load")
        try:
            section = naca4(code)
        except FieldError as err:
            raise FieldError(name, err.problem) from None
        der, static = cambered_coefficients(span, chord, section, alpha0)
        return cls(name, body, location, span, chord, derivatives=der, rho=rho,
                   airspeed=airspeed, static=static if static_load else None, **options)


@dataclass(frozen=True)
class WingSignal:
    """The named owner of a wing's stall input or angle-of-attack output."""

    name: str
    wing: Wing


def wing_bracket(derivatives: Mapping[str, Any], span: Any, chord: Any,
                 matrix: Callable[[list], Any]) -> Any:
    """The 6x6 bracket ``A`` of thesis eq. 3.39, written once for SymPy and NumPy.

    Parameters
    ----------
    derivatives : mapping
        Stability derivatives by name (``DERIVATIVE_NAMES``; missing ones are zero)
        [1/rad].
    span, chord : number or expr
        ``b`` and ``c`` [m].
    matrix : callable
        Builds a matrix from a list of rows (``sympy.Matrix``, or a NumPy one).

    Returns
    -------
    Matrix or ndarray (6, 6)
        Dimensionless coefficients times lengths [1, m, m^2].
    """
    def d(k: str) -> Any:
        return derivatives.get(k, 0)

    b, c = span, chord
    return matrix([
        [d("CXu"), 0, d("CXw"), 0, c / 2 * d("CXq"), 0],
        [0, d("CYv"), 0, b / 2 * d("CYp"), 0, b / 2 * d("CYr")],
        [d("CZu"), 0, d("CZw"), 0, c / 2 * d("CZq"), 0],
        [0, b * d("Clv"), 0, b**2 / 2 * d("Clp"), 0, b**2 / 2 * d("Clr")],
        [c * d("Cmu"), 0, c * d("Cmw"), 0, c**2 / 2 * d("Cmq"), 0],
        [0, b * d("Cnv"), 0, b**2 / 2 * d("Cnp"), 0, b**2 / 2 * d("Cnr")]])


def wing_static_force(static: Mapping[str, Any], rho: Any, U: Any, span: Any, chord: Any,
                      matrix: Callable[[list], Any]) -> Any:
    """The static force ``q S [CX, CY, CZ, b Cl, c Cm, b Cn]`` at the wing point, body axes
    [N, N m], written once for SymPy and NumPy.

    Parameters
    ----------
    static : mapping
        Static coefficients by name (``STATIC_NAMES``; missing ones are zero).
    rho, U, span, chord : number or expr
        Air density [kg/m^3], airspeed [m/s], span and chord [m].
    matrix : callable
        Builds a matrix from a list of rows (``sympy.Matrix``, or a NumPy one).

    Returns
    -------
    Matrix or ndarray (6, 1)
    """
    def s(k: str) -> Any:
        return static.get(k, 0)

    qS = rho * U**2 / 2 * (span * chord)
    b, c = span, chord
    return qS * matrix([[s("CX")], [s("CY")], [s("CZ")], [b * s("Cl")], [c * s("Cm")],
                        [b * s("Cn")]])


def _lift(span: Any, chord: Any, alpha0: Any, cla: Any, pi: Any) -> tuple[Any, Any, Any, Any]:
    AR = span / chord
    CLa = cla / (1 + cla / (pi * AR))
    CL0 = CLa * alpha0
    return CLa, CL0, CL0**2 / (pi * AR), 2 * CL0 * CLa / (pi * AR)


def _is_float(value: Any) -> bool:
    return isinstance(value, float | np.floating) or bool(getattr(value, "is_Float", False))


def plate_lift(span: Any, chord: Any, alpha0: Any, cl_alpha: Any, item: str
               ) -> tuple[Any, Any, Any, Any]:
    """A flat plate's lift and drag coefficients, thesis eqs. 3.43-3.46 (``AR = span /
    chord``)::

        CL_alpha = cl_alpha / (1 + cl_alpha / (pi AR))
        CL0 = CL_alpha alpha0,  CD0 = CL0^2 / (pi AR),  CD_alpha = 2 CL0 CL_alpha / (pi AR)

    Numbers in, numbers out: with a float among the inputs (Python, NumPy or SymPy) and
    no symbols they are Python floats (``pi`` a float too: SymPy's exact algebra with
    ``pi`` costs ~2 ms after a cache clear); otherwise exact SymPy expressions.

    Parameters
    ----------
    span, chord : number or expr
        [m].
    alpha0 : number or expr
        Reference angle of attack [rad].
    cl_alpha : number or expr
        2-D lift slope [1/rad].
    item : str
        The wing's name, for errors.

    Returns
    -------
    CL_alpha, CL0, CD0, CD_alpha : float or expr
        [1/rad], [1], [1], [1/rad].

    Raises
    ------
    FieldError
        For an input that is not a real number or expression.
    """
    raw = (span, chord, alpha0, cl_alpha)
    exact = [scalar(v, item, f) for v, f in zip(raw, ("span", "chord", "alpha0", "cl_alpha"),
                                                 strict=True)]
    if any(_is_float(v) for v in raw) and not any(e.free_symbols for e in exact):
        try:
            return _lift(float(span), float(chord), float(alpha0), float(cl_alpha), math.pi)
        except ZeroDivisionError:
            pass  # a zero chord (or lift slope): exactly, and the Wing says what is wrong
    return _lift(exact[0], exact[1], exact[2], exact[3], sp.pi)


def thesis_a2_derivatives(span: Any, chord: Any, alpha0: Any = -5 * sp.pi / 180,
                          cl_alpha: Any = 2 * sp.pi) -> dict:
    """The wing derivatives exactly as the thesis input file (Appendix A.2) writes them.

    ``CXu = -2 CD0, CXw = -CD_alpha + CL0, CZu = 2 CL0, CZw = -CL_alpha - CD0``.
    This differs from :meth:`Wing.flat_plate` in the sign of ``CXw``: the thesis
    takes it from the aircraft (z-down) table, while ``CZu`` is z-up; in
    consistent z-up axes ``CXw = CD_alpha - CL0``.  Use this set to reproduce
    the thesis numbers (Tables B.3-B.4).
    """
    CLa, CL0, CD0, CDa = plate_lift(span, chord, alpha0, cl_alpha, "wing")
    return {"CXu": -2 * CD0, "CXw": -CDa + CL0, "CZu": 2 * CL0, "CZw": -CLa - CD0}
