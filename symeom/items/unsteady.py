"""Unsteady lift of a wing: Wagner's indicial function as first-order lag states.

A sudden change of the angle of attack builds the circulatory lift up over the
distance the air takes to cross a few chords: Wagner's function ``phi(s)``, in
semi-chords travelled ``s = 2 U t / c``, goes from 1/2 at ``s = 0`` to 1.  A
rational approximation::

    phi(s) = 1 - sum_i A_i exp(-b_i s)

(R. T. Jones 1940: ``A = 0.165, 0.335``, ``b = 0.0455, 0.3``) is realised by one
first-order state per term and per lagged velocity channel ``w_c`` of the wing::

    y_i' = lam_i (w_c - y_i),      lam_i = 2 U b_i / c                   [1/s]
    circulatory force = (q S / U) A[:, c] ((1 - sum A_i) w_c + sum A_i y_i)

so the force's transfer from ``w_c`` is ``1 - sum A_i s / (s + lam_i)``, which is
the approximation of Theodorsen's ``C(k)`` at the reduced frequency ``k =
omega c / (2 U)``; at zero frequency it is 1: the quasi-steady wing exactly.

The lagged channels are the velocity components of the wing (``v, w, p, q, r``
in the 6-vector ``[u, v, w, p, q, r]`` of :mod:`symeom.items.wing`) whose
derivative column is not zero; the speed change ``u`` (dynamic pressure) is
not lagged.  The non-circulatory (apparent-mass) terms of thin-airfoil theory
are in :func:`apparent_mass`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike

from ..errors import FieldError, ModelError
from .api import Condition, LagStates, Rows
from .fields import POSITIVE, Requirement

__all__ = ["IndicialFunction", "LagStates", "apparent_mass", "damping_inertance", "qs_over_u",
           "theodorsen", "wagner"]

CHANNELS = ("u", "v", "w", "p", "q", "r")
#: The range of the amplitudes' sum (an exponent is POSITIVE).
AMPLITUDE_SUM = Requirement(lower=0.0, upper=1.0)


@dataclass(frozen=True)
class IndicialFunction:
    """A rational indicial function ``phi(s) = 1 - sum_i A_i exp(-b_i s)``.

    Parameters
    ----------
    amplitudes : tuple of expr
        ``A_i`` (dimensionless); ``1 - sum A_i`` is the instantaneous fraction, which
        must lie in [0, 1]: ``0 <= sum A_i <= 1``.
    exponents : tuple of expr
        ``b_i > 0`` [1 / semi-chord travelled].
    name : str

    Notes
    -----
    What physics requires of an indicial lift function: each term decays (``b_i >
    0``; ``b_i = 0`` is a lag that never relaxes, a pole at zero and no steady lift,
    ``b_i < 0`` an unstable lag state), and the circulatory lift right after a
    step lies between none and the steady lift, ``0 <= phi(0) = 1 - sum A_i <= 1``
    (Wagner's function starts at 1/2, Kuessner's at 0; potential flow's shed
    vorticity never raises the lift above the steady value, nor reverses it).
    Numbers are checked when a Wing takes the function; symbols give
    :meth:`conditions`, checked when numbers go in (``Equations.subs``,
    compiled models, generated modules).
    """

    amplitudes: tuple
    exponents: tuple
    name: str = "custom"

    @classmethod
    def jones(cls) -> IndicialFunction:
        """R. T. Jones' two-pole approximation of Wagner's function (NACA Rep. 681, 1940)."""
        return cls((sp.Rational(165, 1000), sp.Rational(335, 1000)),
                   (sp.Rational(455, 10000), sp.Rational(3, 10)), "jones")

    @classmethod
    def make(cls, value: Any, item: str) -> IndicialFunction | None:
        """From a Wing's ``unsteady=`` field: None / "quasi-steady", "jones", or an instance."""
        if value is None or value == "quasi-steady":
            return None
        if value == "jones":
            return cls.jones()
        if isinstance(value, IndicialFunction):
            amps = tuple(sp.sympify(a) for a in value.amplitudes)
            exps = tuple(sp.sympify(b) for b in value.exponents)
            if not amps or len(amps) != len(exps):
                raise FieldError(item, "unsteady: an IndicialFunction needs as many "
                                       "amplitudes as exponents (at least one)")
            for b in exps:
                if b.is_number and not b > 0:
                    raise ModelError(item, f"unsteady: exponent {float(b):.6g} must be "
                                           "positive (a lag that decays)")
            total = sum(amps, sp.Integer(0))
            if total.is_number and not 0 <= total <= 1:
                raise ModelError(item, f"unsteady: sum(amplitudes) {AMPLITUDE_SUM.text()}, "
                                       f"got {float(total):.6g} (1 - sum A_i is the "
                                       "circulatory lift at once after a step, between none "
                                       "and the steady lift)")
            return cls(amps, exps, value.name)
        raise FieldError(item, "unsteady must be None, 'quasi-steady', 'jones' or an "
                               f"IndicialFunction, got {value!r}")

    def conditions(self, item: str) -> list[Condition]:
        """The requirements its symbolic coefficients leave open, for the Wing ``item``:
        ``unsteady.exponents[i]`` positive, ``sum(unsteady.amplitudes)`` in [0, 1]
        (:class:`~symeom.items.api.Condition` records, refused with a ModelError)."""
        out = [Condition(item, f"unsteady.exponents[{i}]", "range", (b,), POSITIVE.bounds,
                         "ModelError")
               for i, b in enumerate(self.exponents) if getattr(b, "free_symbols", None)]
        total = sum(self.amplitudes, sp.Integer(0))
        if total.free_symbols:
            out.append(Condition(item, "sum(unsteady.amplitudes)", "range", (total,),
                                 AMPLITUDE_SUM.bounds, "ModelError"))
        return out

    @property
    def instantaneous(self) -> sp.Expr:
        """``phi(0) = 1 - sum A_i`` (1/2 for Wagner's function)."""
        return 1 - sum(self.amplitudes)

    def step(self, s: ArrayLike) -> np.ndarray:
        """``phi(s)`` at semi-chords travelled ``s`` (numeric)."""
        s = np.asarray(s, dtype=float)
        out = np.ones_like(s)
        for a, b in zip(self.amplitudes, self.exponents, strict=True):
            out -= float(a) * np.exp(-float(b) * s)
        return out

    def transfer(self, k: ArrayLike) -> np.ndarray:
        """The approximation of Theodorsen's ``C(k)``: ``1 - sum A_i i k / (i k + b_i)``."""
        ik = 1j * np.asarray(k, dtype=float)
        out = np.ones_like(ik)
        for a, b in zip(self.amplitudes, self.exponents, strict=True):
            out -= float(a) * ik / (ik + float(b))
        return out

    def error(self, k_max: float = 2.0, n: int = 2001) -> float:
        """``max |transfer(k) - C(k)|`` over ``0 < k <= k_max`` (the approximation's error)."""
        k = np.linspace(k_max / n, k_max, n)
        return float(np.max(np.abs(self.transfer(k) - theodorsen(k))))


def theodorsen(k: ArrayLike) -> np.ndarray:
    """Theodorsen's function ``C(k) = H1(k) / (H1(k) + i H0(k))`` (Hankel functions of the
    second kind) at reduced frequencies ``k > 0`` (``C -> 1`` as ``k -> 0``)."""
    from scipy.special import hankel2

    k = np.asarray(k, dtype=float)
    h0, h1 = hankel2(0, k), hankel2(1, k)
    return h1 / (h1 + 1j * h0)


def wagner(s: ArrayLike, k_max: float = 100.0, n: int = 50001) -> np.ndarray:
    """Wagner's function from Theodorsen's: ``phi(s) = 2/pi int_0^inf Re C(k) sin(k s)/k dk``
    (Garrick 1938), ``s >= 0`` in semi-chords travelled (``phi(0) = 1/2``, the limit from
    ``s > 0``).

    The constant part ``Re C -> 1/2`` integrates exactly (``1/2``); the rest decays
    like ``1/k^2`` and is integrated by the trapezoidal rule on ``(0, k_max]``.
    """
    s = np.atleast_1d(np.asarray(s, dtype=float))
    k = np.linspace(k_max / (n - 1), k_max, n - 1)
    F = np.real(theodorsen(k)) - 0.5
    out = np.empty_like(s)
    for j, sj in enumerate(s):
        g = F * np.sin(k * sj) / k
        # [0, k_0]: the integrand starts at (F(0) - 1/2) s = s/2
        sliver = 0.5 * k[0] * (0.5 * sj + g[0])
        out[j] = 0.5 + 2 / np.pi * (np.trapezoid(g, k) + sliver)
    return out


def lagged_channels(bracket: sp.Matrix) -> list[int]:
    """Velocity channels (v, w, p, q, r) whose column of the bracket is not zero."""
    return [c for c in range(1, 6) if any(e != 0 for e in bracket.col(c))]


def lag_record(wing: Any, rows: Rows, U: sp.Expr, qs_over_u: sp.Expr, bracket: sp.Matrix,
               indicial: IndicialFunction) -> LagStates | None:
    """The :class:`LagStates` of ``wing`` (None if no channel is lagged)."""
    from ..parameters import signal_name

    chans = lagged_channels(bracket)
    if not chans:
        return None
    base = signal_name(wing.name)
    n = len(indicial.amplitudes)
    names = tuple(tuple(f"{base}_lag{i + 1}" if len(chans) == 1 else
                        f"{base}_{CHANNELS[c]}_lag{i + 1}" for i in range(n)) for c in chans)
    poles = tuple(2 * U * b / wing.chord for b in indicial.exponents)
    force = tuple(qs_over_u * bracket[:, c] for c in chans)
    units = tuple("m/s" if c < 3 else "rad/s" for c in chans)
    return LagStates(wing, rows, tuple(chans), names, poles, tuple(indicial.amplitudes), force,
                     units)


def apparent_mass(rho: Any, span: Any, chord: Any, U: Any,
                  matrix: Callable[[list], Any] = sp.Matrix, pi: Any = sp.pi
                  ) -> tuple[Any, Any]:
    """Thin-airfoil apparent-mass terms of a wing with reference point at its quarter chord.

    Theodorsen's non-circulatory lift and moment with the pitch axis at the quarter
    chord (``a = -1/2``, semi-chord ``b = c/2``), per unit span::

        L_nc = rho pi b^2 (h'' + U alpha' + b/2 alpha'')
        M_nc = rho pi b^2 (-b/2 h'' - U b alpha' - 3/8 b^2 alpha'')     (nose up)

    With ``h = -z`` (plunge down), ``alpha = -theta_y`` and the body-frame velocity
    ``w_z = z' + U theta_y`` this is, for the whole span (``m_a = rho pi c^2 span / 4``),
    ``F_z = -m_a (w_z' + c/4 q')`` and ``M_y = -m_a (c/4 w_z' + 3 c^2/32 q' + c U/4 q)``:
    an inertance on the rows and a pitch damping.

    Parameters
    ----------
    rho : number or expr
        Air density [kg/m^3].
    span, chord : number or expr
        [m].
    U : number or expr
        Airspeed [m/s].
    matrix : callable, default sympy.Matrix
        Builds a matrix from a list of rows (a NumPy one for floats).
    pi : number or expr, default sympy.pi
        ``numpy.pi`` for floats.

    Returns
    -------
    inertance, damping : Matrix or ndarray 6x6
        Force ``-(inertance w' + damping w)`` at the wing point [kg, kg m, kg m^2; N m s].
    """
    ma = rho * pi * chord**2 * span / 4
    z = [0] * 6
    Mi = matrix([z, z, [0, 0, ma, 0, ma * chord / 4, 0], z,
                 [0, 0, ma * chord / 4, 0, 3 * ma * chord**2 / 32, 0], z])
    D = matrix([z, z, z, z, [0, 0, 0, 0, ma * chord * U / 4, 0], z])
    return Mi, D


def qs_over_u(rho: Any, U: Any, span: Any, chord: Any) -> Any:
    """``q S / U = rho U S / 2`` [kg/s] with ``S = span chord``, SymPy or float."""
    return rho * U * (span * chord) / 2


def damping_inertance(rho: Any, U: Any, span: Any, chord: Any, bracket: Any,
                      with_apparent_mass: bool, matrix: Callable[[list], Any], pi: Any,
                      lagged: Sequence[int] = (), instantaneous: Any = 1
                      ) -> tuple[Any, Any]:
    """A wing's damping and inertance (force ``-(D w + Mi w')``), written once for SymPy
    and NumPy: the quasi-steady ``-(q S / U) A`` of the bracket ``A``, its ``lagged``
    columns kept at their ``instantaneous`` part ``1 - sum A_i``, plus the apparent mass.

    Parameters
    ----------
    rho, U, span, chord : number or expr
        Air density [kg/m^3], airspeed [m/s], span and chord [m].
    bracket : Matrix or ndarray (6, 6)
        :func:`symeom.items.wing.bracket`.
    with_apparent_mass : bool
    matrix : callable
        Builds a matrix from a list of rows (``sympy.Matrix``, or a NumPy one).
    pi : number or expr
        ``sympy.pi`` or ``numpy.pi``.
    lagged : sequence of int
        Channels whose force partly comes through lag states.
    instantaneous : number or expr
        ``1 - sum A_i`` of the indicial function.

    Returns
    -------
    damping, inertance : Matrix or ndarray (6, 6)
    """
    D = -qs_over_u(rho, U, span, chord) * bracket
    for c in lagged:
        D[:, c] = instantaneous * D[:, c]
    if not with_apparent_mass:
        return D, matrix([[0] * 6] * 6)
    Mi, Dnc = apparent_mass(rho, span, chord, U, matrix, pi)
    return D + Dnc, Mi


def unsteady_parts(wing: Any, rows: Rows, U: sp.Expr, indicial: IndicialFunction | None,
                   with_apparent_mass: bool) -> tuple[sp.Matrix, sp.Matrix, LagStates | None]:
    """The wing's damping and inertance (force ``-(D w + Mi w')``) and its lag states.

    The lagged columns of the quasi-steady damping keep their instantaneous part
    ``1 - sum A_i``; the rest of their force comes through the lag states.
    """
    bracket = wing.bracket()
    lag, lagged, inst = None, [], sp.Integer(1)
    if indicial is not None:
        lag = lag_record(wing, rows, U, qs_over_u(wing.rho, U, wing.span, wing.chord),
                         bracket, indicial)
        lagged, inst = lagged_channels(bracket), indicial.instantaneous
    D, Mi = damping_inertance(wing.rho, U, wing.span, wing.chord, bracket,
                              with_apparent_mass, sp.Matrix, sp.pi, lagged, inst)
    return D, Mi, lag
