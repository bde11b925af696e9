"""Stability margin and critical speed of parameterised linear models."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import brentq

from ._core import batched_eigvals, finite_eigvals, is_compiled_model, state_matrix
from .deflation import structural_zero_count
from .modal import modal_order

__all__ = ["CriticalSpeed", "critical_speed", "stability_margin", "structural_zero_roots"]


def _max_real(s: np.ndarray, zero_tol: float, zeros: np.ndarray | None = None) -> np.ndarray:
    """``max Re(s)`` without the roots ``|s| <= zero_tol`` and, per point, the ``zeros``
    roots of smallest modulus (the structural zero roots); NaN where ``s`` is NaN."""
    s = np.asarray(s, dtype=complex)
    ignore = np.abs(s) <= zero_tol
    if zeros is not None and np.any(zeros):
        rank = np.argsort(np.argsort(np.abs(s), axis=-1, kind="stable"), axis=-1)
        ignore |= rank < np.asarray(zeros)[..., None]
    re = np.where(ignore, -np.inf, s.real)
    out = np.max(re, axis=-1) if s.shape[-1] else np.full(s.shape[:-1], -np.inf)
    return np.where(np.isnan(s).any(axis=-1), np.nan, out) if s.shape[-1] else out


def structural_zero_roots(A: np.ndarray) -> np.ndarray:
    """Number of structural zero eigenvalues of ``A`` (per matrix of a stack).

    The count is :func:`~symeom.analysis.deflation.structural_zero_count`, the rule
    that also deflates the compiled models' eigenvalues (states whose row or column
    vanishes at rounding level, then a null space at 16 ulps of the balanced ``A``).
    Rounding moves a defective pair of zero roots to about ``sqrt(eps ||A||)``, far
    above any fixed tolerance on the eigenvalues, but leaves the matrix entries and
    singular values at ``eps ||A||``: an ignorable lateral position and heading of a
    vehicle, say, are found for what they are.

    Parameters
    ----------
    A : ndarray, shape ``S + (n, n)``

    Returns
    -------
    ndarray of int, shape ``S`` (0 where ``A`` is not finite)
    """
    A = np.asarray(A, dtype=float)
    n = A.shape[-1]
    flat = A.reshape((-1, n, n))
    out = np.zeros(flat.shape[0], dtype=int)
    for k, a in enumerate(flat):
        if n and np.isfinite(a).all():
            out[k] = structural_zero_count(a)
    return out.reshape(A.shape[:-2])


def stability_margin(sys_or_compiled: Any, *, zero_tol: float = 0.0, **params: Any) -> Any:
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
    *,
    speed: str = "u",
    low: float = 1.0,
    high: float = 100.0,
    n: int = 200,
    tol: float = 1e-6,
    zero_tol: float = 0.0,
    structural: bool = True,
    **params: Any,
) -> CriticalSpeed:
    """Smallest speed in ``[low, high]`` at which a root crosses into ``Re(s) > 0``.

    The largest real part ``f(u) = max Re(s(u))`` is evaluated on ``n`` equally spaced
    speeds (one batched call); the first sign change from ``<= 0`` to ``> 0`` is
    bracketed and refined with :func:`scipy.optimize.brentq` to ``tol`` [m/s].
    Structural zero roots (rigid-body modes, ignorable coordinates such as a vehicle's
    lateral position and heading, which rounding turns into a pair ``+-1e-8``) are
    ignored: at each speed, as many roots of smallest modulus as
    :func:`structural_zero_roots` finds in the state matrix.  Speeds where the model
    cannot be evaluated (NaN, with the model's warning) are skipped.

    Parameters
    ----------
    compiled : compiled model
        Must have the parameter ``speed`` and a ``state_space(**params)`` method.
    speed : str
        Name of the speed parameter [m/s].
    low, high : float
        Search range [m/s]; ``low = 0`` is fine when ``A`` is finite there.
    n : int
        Number of grid points (the first crossing can be missed if two crossings fall
        within one grid interval).
    tol : float
        Absolute tolerance on the speed [m/s].
    zero_tol : float, default 0
        Also ignore roots with ``|s| <= zero_tol`` [rad/s].
    structural : bool, default True
        Ignore the structural zero roots (see above).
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

    def roots(u):
        A = state_matrix(compiled, **{speed: u}, **params)
        zeros = structural_zero_roots(A) if structural else None
        return finite_eigvals(A), zeros

    def f(u: float) -> float:
        # a batch of one: the same evaluation path (and rounding) as the grid, so the
        # bracket the grid found is a bracket here too
        s, zeros = roots(np.array([u]))
        return float(_max_real(s, zero_tol, zeros)[0])

    grid = np.linspace(low, high, n)
    s_grid, z_grid = roots(grid)
    f_grid = _max_real(s_grid, zero_tol, z_grid)
    ok = np.nonzero(np.isfinite(f_grid) | (f_grid == -np.inf))[0]
    if ok.size == 0:
        return CriticalSpeed(False, float("nan"), "", complex("nan"), float("nan"), -1, False,
                             speed)
    if f_grid[ok[0]] > 0:
        u_c, unstable_low = float(grid[ok[0]]), True
    else:
        above = ok[f_grid[ok] > 0]
        if above.size == 0:
            return CriticalSpeed(
                False, float("nan"), "", complex("nan"), float("nan"), -1, False, speed
            )
        i = int(above[0])
        j = int(ok[ok < i][-1])
        u_c = brentq(f, grid[j], grid[i], xtol=tol, rtol=4 * np.finfo(float).eps)
        unstable_low = False
    # identify the crossing root just above the boundary
    u_probe = min(u_c + max(tol, 1e-9 * abs(u_c)), high) if not unstable_low else u_c
    s_c = roots(u_c)[0]
    s_p, z_p = roots(u_probe)
    ignore = np.abs(s_p) <= zero_tol
    if z_p is not None and z_p:
        ignore |= np.argsort(np.argsort(np.abs(s_p), kind="stable")) < int(z_p)
    re_p = np.where(ignore, -np.inf, s_p.real)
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
