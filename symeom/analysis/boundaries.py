"""Exact stability boundaries in the forward speed, from the symbolic equations.

Where the matrices are polynomial in the speed ``u`` (and ``1/u``), the
characteristic polynomial ``p(s) = det(M s^2 + C s + K)`` has coefficients
``a_k(u)`` polynomial in ``u`` after clearing powers of ``1/u``.  A root crosses
the imaginary axis either

* through ``s = 0`` (divergence): ``a_0(u) = 0``, i.e. ``det K(u) = 0``; or
* as a complex pair ``s = +/- j w`` (flutter-like): the Hurwitz determinant
  ``H_{n-1}(u)`` of ``p`` vanishes (Routh-Hurwitz: with all ``a_k > 0`` the
  polynomial is stable iff all Hurwitz minors are positive, and a pair
  crosses exactly where the last one but one changes sign).

Both are polynomials in ``u`` alone once the other parameters have numbers;
their positive real roots are the candidate critical speeds.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp
from sympy.polys.matrices import DomainMatrix

from ._core import model_parameters

__all__ = [
    "CriticalSpeedCurve", "StabilityBoundaries", "critical_speed_curve", "stability_boundaries",
]


@dataclass
class StabilityBoundaries:
    """Exact boundaries of :func:`stability_boundaries`.

    Attributes
    ----------
    speed : sympy.Symbol
        The speed symbol.
    characteristic : sympy.Poly
        ``p(s)`` with coefficients polynomial in the speed.
    divergence : sympy.Expr
        ``a_0(u)`` (proportional to ``det K(u)``): zero where a real root passes ``s = 0``.
    hurwitz : sympy.Expr
        ``H_{n-1}(u)``: zero where a complex pair crosses the imaginary axis.
    divergence_speeds_m_s, flutter_speeds_m_s : list of float
        Positive real roots of each [m/s], ascending.
    critical_speed_m_s : float
        Smallest root at which the system is unstable just above it (NaN if none).
    kind : str
        ``"divergence"`` or ``"flutter"`` for that root.
    """

    speed: sp.Symbol
    characteristic: sp.Poly
    divergence: sp.Expr
    hurwitz: sp.Expr
    divergence_speeds_m_s: list[float] = field(default_factory=list)
    flutter_speeds_m_s: list[float] = field(default_factory=list)
    critical_speed_m_s: float = float("nan")
    kind: str = ""


def _hurwitz_det(coeffs: list, order: int) -> sp.Expr:
    """Determinant of the leading ``order`` x ``order`` Hurwitz minor of a_n s^n + ... + a_0.

    ``coeffs`` are ``[a_n, ..., a_0]``.  Entry (i, j) of the Hurwitz matrix is
    ``a_{n - (2 j - i)}`` (1-based), zero outside ``0..n``.
    """
    n = len(coeffs) - 1
    rows = []
    for i in range(1, order + 1):
        row = []
        for j in range(1, order + 1):
            k = 2 * j - i  # index into [a_n, ..., a_0]
            row.append(coeffs[k] if 0 <= k <= n else sp.Integer(0))
        rows.append(row)
    dm = DomainMatrix.from_Matrix(sp.Matrix(rows))
    return dm.domain.to_sympy(dm.det())


def _positive_roots(expr: sp.Expr, u: sp.Symbol) -> list[float]:
    """Positive real roots of a polynomial in ``u`` by exact isolation (QQ[u]), to 1e-12."""
    if expr == 0 or not sp.sympify(expr).has(u):
        return []
    poly = sp.Poly(expr, u, domain=sp.QQ)
    sqf = sp.Poly(sp.quo(poly, sp.gcd(poly, poly.diff(u))), u, domain=sp.QQ)
    out = []
    for (a, b), _ in sqf.intervals(inf=0):
        if b <= 0:
            continue
        a, b = sqf.refine_root(a, b, eps=sp.Rational(1, 10**12))
        out.append(float((a + b) / 2))
    return sorted(x for x in out if x > 0)


def stability_boundaries(eqs: Any, speed: str | None = None, values: dict | None = None,
                         check: bool = True) -> StabilityBoundaries:
    """Divergence and flutter boundaries in the speed, exactly (SymPy).

    Parameters
    ----------
    eqs : Equations
        Holonomic equations (``M, C, K`` square), polynomial in the speed and its inverse.
    speed : str, optional
        Speed parameter (default ``eqs.speed``).
    values : dict, optional
        Numbers for the other symbols (names or symbols); default: the
        parameters' defaults.  Numbers are made exact rationals (and pi a
        30-digit rational), so the polynomials are exact in ``QQ[u]``.
    check : bool, default True
        Find which root is the critical speed by evaluating the eigenvalues
        just below and above each root.

    Returns
    -------
    StabilityBoundaries

    Examples
    --------
    >>> import symeom
    >>> from symeom.models.half_car_wings import half_car_wings
    >>> eqs = symeom.derive(half_car_wings(preset="C"), convention="eom")
    >>> b = symeom.analysis.stability_boundaries(eqs)
    >>> round(b.critical_speed_m_s, 3), b.kind
    (50.122, 'divergence')
    """
    if not eqs.is_holonomic:
        raise ValueError("stability_boundaries needs a holonomic system (square M, C, K)")
    name = speed or eqs.speed or "u"
    u = sp.Symbol(name, real=True)
    subs = {p.symbol: sp.nsimplify(p.default, rational=True)
            for p in eqs.parameters if p.name != name}
    for k, v in (values or {}).items():
        sym = k if isinstance(k, sp.Symbol) else sp.Symbol(str(k), real=True)
        subs[sym] = sp.nsimplify(v, rational=True)
    s = sp.Symbol("s")
    # pi (from lift slopes 2 pi) as a 30-digit rational keeps the algebra in QQ[u]
    pi_q = sp.Rational(str(sp.N(sp.pi, 32)))
    mats = [m.xreplace(subs).xreplace({sp.pi: pi_q}) for m in (eqs.M, eqs.C, eqs.K)]
    free = set().union(*(m.free_symbols for m in mats)) - {u}
    if free:
        raise ValueError(f"give values for {sorted(x.name for x in free)}")
    pencil = mats[0] * s**2 + mats[1] * s + mats[2]
    n = pencil.shape[0]
    num, _ = sp.fraction(sp.together(pencil.det(method="berkowitz")))
    p = sp.Poly(sp.expand(num), s)
    coeffs = [sp.expand(c) for c in p.all_coeffs()]
    if coeffs[0].could_extract_minus_sign():
        coeffs = [-c for c in coeffs]
    a0 = coeffs[-1]
    order = 2 * n - 1
    hurwitz = _hurwitz_det(coeffs, order) if order >= 1 else sp.Integer(1)
    div = _positive_roots(a0, u)
    flut = _positive_roots(hurwitz, u)
    result = StabilityBoundaries(u, sp.Poly(sum(c * s**k for k, c in enumerate(reversed(coeffs))),
                                            s), a0, hurwitz, div, flut)
    if check:
        from ..numeric import compile_equations

        num_model = compile_equations(eqs, speed=name)
        fixed = {k.name: float(v) for k, v in subs.items()}
        cands = sorted([(r, "divergence") for r in div] + [(r, "flutter") for r in flut])
        for r, kind in cands:
            hi = num_model.eigenvalues(**{**fixed, name: r * (1 + 1e-6) + 1e-9})
            if np.max(hi.real) > 0:
                result.critical_speed_m_s, result.kind = r, kind
                break
    return result


@dataclass
class CriticalSpeedCurve:
    """Critical speed along a path of parameter values (see :func:`critical_speed_curve`).

    Attributes
    ----------
    values : dict of str to ndarray
        The parameter values along the path.
    speed_m_s : ndarray
        Critical speed at each point [m/s] (NaN where stable over the range).
    kind : list of str
        ``"divergence"`` / ``"flutter"`` / ``""`` per point.
    """

    values: dict
    speed_m_s: np.ndarray
    kind: list

    def plot(self, x: str | None = None, ax: Any = None) -> tuple[Any, ...]:
        """Critical speed against one parameter; returns ``(fig, ax, lines)``."""
        import matplotlib.pyplot as plt

        x = x or next(iter(self.values))
        if ax is None:
            fig, ax = plt.subplots()
        else:
            fig = ax.figure
        lines = ax.plot(self.values[x], self.speed_m_s, marker="o")
        ax.set_xlabel(x)
        ax.set_ylabel("critical speed [m/s]")
        ax.grid(True)
        return fig, ax, lines


def critical_speed_curve(compiled: Any, *, speed: str = "u", low: float = 1.0,
                         high: float = 300.0,
                         params: Mapping[str, Any] | None = None, **kwargs: Any
                         ) -> CriticalSpeedCurve:
    """Maximum safe (critical) speed along a path of parameter values.

    Parameters
    ----------
    compiled : CompiledModel
    speed : str, default "u"
    low, high : float
        Speed range searched [m/s].
    params : mapping, optional
        Parameter values: 1-D arrays of one common length (the path), or scalars.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    CriticalSpeedCurve

    Examples
    --------
    >>> import numpy as np, symeom
    >>> from symeom.models.half_car_wings import half_car_wings
    >>> eqs = symeom.derive(half_car_wings(preset="C", symbolic=("u", "voff_f", "voff_r")))
    >>> v = np.array([0.0, 0.02])
    >>> curve = symeom.analysis.critical_speed_curve(eqs.compile(), voff_f=v, voff_r=v)
    >>> bool(curve.speed_m_s[1] > curve.speed_m_s[0])
    True
    """
    path = model_parameters(critical_speed_curve, compiled, params, kwargs, locals())
    from .stability import critical_speed

    arrays = {k: np.atleast_1d(np.asarray(v, dtype=float)) for k, v in path.items()}
    n = max(a.size for a in arrays.values())
    arrays = {k: np.broadcast_to(a, (n,)) for k, a in arrays.items()}
    speeds = np.full(n, np.nan)
    kinds = []
    for i in range(n):
        c = critical_speed(compiled, speed=speed, low=low, high=high,
                           params={k: float(a[i]) for k, a in arrays.items()})
        speeds[i] = c.speed_m_s if c.found else np.nan
        kinds.append(c.kind)
    return CriticalSpeedCurve(arrays, speeds, kinds)
