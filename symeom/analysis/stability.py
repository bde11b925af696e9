"""Stability margin and critical speed of parameterised linear models."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import brentq

from ._core import batched_eigvals, is_compiled_model
from .modal import modal_order

__all__ = ["CriticalSpeed", "critical_speed", "stability_margin"]


def _max_real(s: np.ndarray, zero_tol: float) -> np.ndarray:
    re = np.where(np.abs(s) <= zero_tol, -np.inf, s.real)
    return np.max(re, axis=-1) if s.shape[-1] else np.full(s.shape[:-1], -np.inf)


def stability_margin(sys_or_compiled: Any, zero_tol: float = 0.0, **params: Any) -> Any:
    """Largest real part of the eigenvalues [rad/s] (negative: asymptotically stable).

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    zero_tol : float
        Eigenvalues with ``|s| <= zero_tol`` (rigid-body modes) are ignored; default 0
        ignores nothing.
    **params
        Parameter values of a compiled model; arrays broadcast (result of shape ``S``).

    Returns
    -------
    float or ndarray
        ``max Re(s)`` [rad/s]; ``-inf`` if no eigenvalue is left.

    Examples
    --------
    >>> import control
    >>> stability_margin(control.ss([[0, 1], [-4, -0.4]], [[0], [1]], [[1, 0]], [[0]]))
    -0.2
    """
    s = batched_eigvals(sys_or_compiled, **params)
    out = _max_real(s, zero_tol)
    return float(np.round(out, 15)) if np.ndim(out) == 0 else out


@dataclass
class CriticalSpeed:
    """Result of :func:`critical_speed`.

    Attributes
    ----------
    found : bool
        Whether a stability boundary was found in ``[low, high]``.
    speed_m_s : float
        Smallest speed at which an eigenvalue enters ``Re(s) > 0`` (NaN if not found; equal
        to ``low`` if the model is already unstable there, see ``unstable_at_low``).
    kind : str
        ``"divergence"`` (a real root crosses through s = 0), ``"flutter"`` (a complex pair
        crosses the imaginary axis), or ``""`` if not found.
    eigenvalue : complex
        The crossing root just above the critical speed [rad/s]; for flutter the
        ``+Im`` member.
    frequency_hz : float
        ``|Im(s)| / 2π`` at the crossing [Hz] (0 for divergence).
    mode_index : int
        0-based index of the crossing root in :func:`symeom.analysis.modal_table` order at
        the critical speed (the ``+Im`` member for pairs).
    unstable_at_low : bool
        The model is already unstable at ``low``.
    speed_name : str
        The parameter that was varied.
    """

    found: bool
    speed_m_s: float
    kind: str
    eigenvalue: complex
    frequency_hz: float
    mode_index: int
    unstable_at_low: bool
    speed_name: str

    def __repr__(self) -> str:
        if not self.found:
            return f"CriticalSpeed(found=False, no crossing in range, speed={self.speed_name})"
        return (
            f"CriticalSpeed({self.speed_name} = {self.speed_m_s:.6g} m/s, kind={self.kind}, "
            f"eigenvalue={self.eigenvalue:.6g}, frequency_hz={self.frequency_hz:.4g}, "
            f"mode_index={self.mode_index}, unstable_at_low={self.unstable_at_low})"
        )


def critical_speed(
    compiled: Any,
    speed: str = "u",
    low: float = 1.0,
    high: float = 100.0,
    n: int = 200,
    tol: float = 1e-6,
    zero_tol: float = 1e-8,
    **params: Any,
) -> CriticalSpeed:
    """Smallest speed in ``[low, high]`` at which a root crosses into ``Re(s) > 0``.

    The largest real part ``f(u) = max Re(s(u))`` is evaluated on ``n`` equally spaced
    speeds (one batched eigenvalue call); the first sign change from ``<= 0`` to ``> 0``
    is bracketed and refined with :func:`scipy.optimize.brentq` to ``tol`` [m/s].
    Roots with ``|s| <= zero_tol`` (rigid-body modes, pure integrators) are ignored.

    Parameters
    ----------
    compiled : compiled model
        Must have the parameter ``speed`` and an ``eigenvalues(**params)`` method (or
        ``state_space``).
    speed : str
        Name of the speed parameter [m/s].
    low, high : float
        Search range [m/s].
    n : int
        Number of grid points (the first crossing can be missed if two crossings fall
        within one grid interval).
    tol : float
        Absolute tolerance on the speed [m/s].
    zero_tol : float
        Eigenvalue magnitude [rad/s] below which roots are ignored.
    **params
        Other (scalar) parameter values.

    Returns
    -------
    CriticalSpeed

    Examples
    --------
    An oscillator with damping ``c - d u`` flutters at ``u = c / d = 40 m/s``:

    >>> from symeom.analysis._testing import FakeFlutter
    >>> res = critical_speed(FakeFlutter(), low=1, high=100, k=100.0, c=2.0, d=0.05)
    >>> res.kind, round(res.speed_m_s, 6), round(res.frequency_hz, 4)
    ('flutter', 40.0, 1.5915)
    """
    if not is_compiled_model(compiled):
        raise TypeError("critical_speed needs a compiled model with a speed parameter")
    if speed in params:
        raise TypeError(f"{speed!r} is the swept speed; do not pass it as a parameter")
    if not low < high or n < 2:
        raise ValueError("need low < high and n >= 2")
    grid = np.linspace(low, high, n)
    s_grid = batched_eigvals(compiled, **{speed: grid}, **params)
    f_grid = _max_real(s_grid, zero_tol)

    def f(u: float) -> float:
        return float(_max_real(batched_eigvals(compiled, **{speed: u}, **params), zero_tol))

    if f_grid[0] > 0:
        u_c, unstable_low = float(low), True
    else:
        above = np.nonzero(f_grid > 0)[0]
        if above.size == 0:
            return CriticalSpeed(
                False, float("nan"), "", complex("nan"), float("nan"), -1, False, speed
            )
        i = int(above[0])
        u_c = brentq(f, grid[i - 1], grid[i], xtol=tol, rtol=4 * np.finfo(float).eps)
        unstable_low = False
    # identify the crossing root just above the boundary
    u_probe = min(u_c + max(tol, 1e-9 * abs(u_c)), high) if not unstable_low else u_c
    s_c = np.asarray(batched_eigvals(compiled, **{speed: u_c}, **params))
    s_p = np.asarray(batched_eigvals(compiled, **{speed: u_probe}, **params))
    re_p = np.where(np.abs(s_p) <= zero_tol, -np.inf, s_p.real)
    cand = s_p[int(np.argmax(re_p))]
    if cand.imag < 0:
        cand = np.conj(cand)
    order = modal_order(s_c)
    s_sorted = s_c[order]
    mode_index = int(np.argmin(np.abs(s_sorted - cand)))
    scale = max(1.0, abs(cand))
    kind = "flutter" if abs(cand.imag) > 1e-6 * scale else "divergence"
    return CriticalSpeed(
        True,
        float(u_c),
        kind,
        complex(cand),
        float(abs(cand.imag) / (2 * np.pi)) if kind == "flutter" else 0.0,
        mode_index,
        unstable_low,
        speed,
    )
