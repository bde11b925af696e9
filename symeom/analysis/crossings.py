"""Stability crossings over a sweep: found on a grid, refined, and described.

Along a swept parameter ``x`` the eigenvalues are tracked mode by mode
(:func:`~symeom.analysis.sweep.track_eigenvalues`); the structural zero roots
(rigid-body positions, headings; counted by
:func:`~symeom.analysis.stability.structural_zero_roots`) are set aside at every
point.  A crossing is a tracked root whose real part changes sign between two
grid points, each side clear of a dead band ``|Re s| <= neutral * max(1, |s|)``
(so a conservative system, whose roots sit on the imaginary axis to rounding,
has none).  The crossing is refined with Brent's method on the real part of the
root nearest the tracked branch, and kept only when that real part is
continuous there (a tracking swap would show as a jump).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._core import model_parameters, state_matrix
from .deflation import nonzero_roots
from .sweep import track_eigenvalues

__all__ = ["Crossing", "nonzero_roots", "stability_crossings", "tracked_roots"]


@dataclass(frozen=True)
class Crossing:
    """A root crossing the imaginary axis at ``parameter = value``.

    Attributes
    ----------
    parameter : str
        The swept parameter.
    value : float
        Where the root crosses (refined to ``xtol``).
    root : complex
        The root there (``Re ~ 0``) [1/s]; the member of a pair with ``Im >= 0``.
    becomes : {"unstable", "stable"}
        What the mode becomes as ``parameter`` increases through ``value``.
    kind : {"oscillatory", "divergence"}
        A complex pair (flutter-like, ``frequency_hz > 0``) or a real root through 0.
    frequency_hz : float
        ``|Im root| / 2 pi`` at the crossing [Hz].
    mode : int
        Column of the tracked sweep (``SweepResult.eigenvalues``) that crosses.
    bracket : tuple of float
        The grid points around the crossing.
    """

    parameter: str
    value: float
    root: complex
    becomes: str
    kind: str
    frequency_hz: float
    mode: int
    bracket: tuple[float, float]

    @property
    def direction(self) -> str:
        """``"stable below, unstable above"`` or the reverse."""
        return ("stable below, unstable above" if self.becomes == "unstable"
                else "unstable below, stable above")


def _roots_on_grid(A: np.ndarray) -> np.ndarray:
    """Non-zero roots per point, shape (n_points, m).

    ``m`` is the most common count over the grid; a point with another count (a
    root passing through zero there, or more zero roots at a special value such
    as zero speed) is left out (NaN): tracking and crossings step over it.
    """
    roots = [nonzero_roots(a) for a in A]
    sizes = [r.size for r in roots]
    m = max(set(sizes), key=sizes.count) if sizes else 0
    out = np.full((len(roots), m), np.nan, complex)
    for i, r in enumerate(roots):
        if r.size == m:
            out[i] = r
    return out


def tracked_roots(compiled: Any, parameter: str, values: Any, *,
                  params: Mapping[str, Any] | None = None, **kwargs: Any) -> np.ndarray:
    """Non-zero roots over the grid (structural zero roots deflated), tracked mode by mode.

    Returns
    -------
    ndarray, shape (n_points, m), complex
        NaN rows where a point has another number of zero roots than most.
    """
    fixed = model_parameters(tracked_roots, compiled, params, kwargs, locals())
    x = np.asarray(values, dtype=float).ravel()
    A = np.asarray(state_matrix(compiled, params={**fixed, parameter: x}))
    return track_eigenvalues(_roots_on_grid(A), axis=0)


def _sign(s: np.ndarray, neutral: float) -> np.ndarray:
    band = neutral * np.maximum(1.0, np.abs(s))
    return np.where(np.isnan(s), 0, np.where(s.real > band, 1, np.where(s.real < -band, -1, 0)))


def stability_crossings(compiled: Any, parameter: str, values: Any, *, neutral: float = 1e-9,
                        xtol: float = 1e-12, tracked: np.ndarray | None = None,
                        params: Mapping[str, Any] | None = None, **kwargs: Any) -> list[Crossing]:
    """Every stability crossing of ``compiled`` along ``parameter``.

    Parameters
    ----------
    compiled : compiled model or control.StateSpace factory
        A model with ``eigenvalues(**params)`` and ``state_space(**params)``
        broadcasting over array parameters (symeom's compiled models).
    parameter : str
        The swept parameter.
    values : array_like
        Its grid, ascending (at least 2 points); crossings are found between
        neighbours, so a grid finer than the spacing of crossings is needed.
    neutral : float
        Relative dead band of the real parts (see the module docstring).
    xtol : float
        Absolute tolerance of the refined values (in the parameter's unit).
    tracked : ndarray, optional
        The grid's non-zero roots tracked mode by mode (:func:`tracked_roots`), when
        already computed.
    params : mapping, optional
        Scalar values of the other parameters.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    list of Crossing
        Ascending in ``value``.

    Examples
    --------
    A damper that turns negative at ``c = 0``:

    >>> from symeom.analysis._testing import FakeOscillator
    >>> [round(c.value, 9) for c in stability_crossings(FakeOscillator(), "c",
    ...                                                 np.linspace(-1, 1, 5))]
    [0.0]
    """
    fixed = model_parameters(stability_crossings, compiled, params, kwargs, locals())
    x = np.asarray(values, dtype=float).ravel()
    if x.size < 2 or np.any(np.diff(x) <= 0):
        raise ValueError(f"the values of {parameter!r} must ascend and be at least two")
    if tracked is None:
        tracked = tracked_roots(compiled, parameter, x, params=fixed)
    signs = _sign(tracked, neutral)

    m = tracked.shape[1]

    def nearest(xv: float, guess: complex) -> complex | None:
        at = {**fixed, parameter: float(xv)}
        s = nonzero_roots(np.asarray(state_matrix(compiled, params=at)))
        if s.size < m:  # the root is so near zero here that the rank tests count it there
            return None
        return complex(s[np.argmin(np.abs(s - guess))]) if s.size else complex(np.nan)

    found: list[Crossing] = []
    for mode in range(tracked.shape[1]):
        branch = tracked[:, mode]
        idx = np.nonzero(~np.isnan(branch))[0]
        runs: list[list[int]] = []  # [sign, first index, last index]
        for i in map(int, idx):
            sg = int(signs[i, mode])
            if runs and runs[-1][0] == sg:
                runs[-1][2] = i
            else:
                runs.append([sg, i, i])
        for k in range(len(runs) - 1):
            (s0, _, e0), (s1, b1, _) = runs[k], runs[k + 1]
            c = None
            if s0 and s1:
                c = _refine(nearest, x, branch, e0, b1, parameter, mode, xtol, neutral)
            elif s0 and k + 2 == len(runs):  # into the neutral band for good
                c = _edge(nearest, x, branch, e0, b1, s0, 0, parameter, mode, xtol, neutral)
            elif s0 == 0 and k == 0:  # out of the band the sweep starts in
                c = _edge(nearest, x, branch, e0, b1, 0, s1, parameter, mode, xtol, neutral)
            elif s0 and k + 2 < len(runs) and runs[k + 2][0] not in (0, s0):
                c = _refine(nearest, x, branch, e0, runs[k + 2][1], parameter, mode, xtol,
                            neutral)  # across a neutral grid point
            if c is not None:
                found.append(c)
    return sorted(found, key=lambda c: c.value)


def _bracket(nearest: Callable[[float, complex], complex | None], guess: Any, a: float, b: float,
             ra: complex, rb: complex, xtol: float) -> Any:
    """Illinois regula falsi on the real part, bisecting every third step.

    Stops when the bracket is below ``xtol`` or its midpoint is so near the
    crossing that the root counts as a zero root there; the crossing and its root
    are then interpolated linearly between the two ends (both still resolved).
    """
    lo, hi, rlo, rhi = a, b, ra, rb
    flo, fhi = ra.real, rb.real
    side = 0
    for k in range(300):
        if hi - lo <= xtol * max(1.0, abs(lo)) or flo == 0 or fhi == 0:
            break
        mid = lo - flo * (hi - lo) / (fhi - flo)
        if k % 3 == 2 or not lo < mid < hi:
            mid = 0.5 * (lo + hi)
        r = nearest(mid, guess(mid))
        if r is None:  # inside the band where the root counts as zero: close in around it
            return _around(nearest, guess, mid, lo, hi, rlo, rhi)
        if not np.isfinite(r.real):
            break
        if (r.real < 0) == (flo < 0):
            lo, rlo, flo = mid, r, r.real
            fhi = fhi / 2 if side == -1 else fhi
            side = -1
        else:
            hi, rhi, fhi = mid, r, r.real
            flo = flo / 2 if side == 1 else flo
            side = 1
    t = 0.0 if rhi.real == rlo.real else -rlo.real / (rhi.real - rlo.real)
    return lo + t * (hi - lo), rlo + t * (rhi - rlo)


def _around(nearest: Callable[[float, complex], complex | None], guess: Any, mid: float,
            lo: float, hi: float, rlo: complex, rhi: complex) -> Any:
    """The crossing from two resolved points just either side of ``mid`` (linear)."""
    step = (hi - lo) * 1e-6
    while step < hi - lo:
        a, b = max(lo, mid - step), min(hi, mid + step)
        ra = rlo if a == lo else nearest(a, guess(a))
        rb = rhi if b == hi else nearest(b, guess(b))
        if ra is not None and rb is not None and ra.real * rb.real <= 0:
            lo, hi, rlo, rhi = a, b, ra, rb
            break
        step *= 2
    t = 0.0 if rhi.real == rlo.real else -rlo.real / (rhi.real - rlo.real)
    return lo + t * (hi - lo), rlo + t * (rhi - rlo)


def _edge(nearest: Callable[[float, complex], complex | None], x: np.ndarray, branch: np.ndarray,
          i0: int, i1: int, s0: int, s1: int, parameter: str, mode: int, xtol: float,
          neutral: float) -> Any:
    """Where a root enters (or leaves) the neutral band: bisection on its sign."""
    a, b = float(x[i0]), float(x[i1])
    sa, sb = branch[i0], branch[i1]
    if min(sa.imag, sb.imag) < -neutral * max(1.0, abs(sa), abs(sb)):
        return None
    off = s0 if s0 else s1  # the sign outside the band

    def guess(xv: float) -> complex:
        t = (xv - a) / (b - a)
        g = sa + t * (sb - sa)
        return complex(g.real, abs(g.imag))

    def outside(xv: float) -> bool:
        r = nearest(xv, guess(xv))
        if r is None:
            return False
        return bool(np.isfinite(r)) and int(np.sign(r.real)) == off and abs(r.real) > \
            neutral * max(1.0, abs(r))

    lo, hi = (a, b) if s0 else (b, a)  # lo outside the band, hi inside
    for _ in range(200):
        if abs(hi - lo) <= xtol * max(1.0, abs(lo)):
            break
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if outside(mid) else (lo, mid)
    xc = 0.5 * (lo + hi)
    root = nearest(xc, guess(xc))
    if root is None:
        root = guess(xc).real * 0 + 1j * abs(guess(xc).imag)
    scale = max(abs(sa), abs(sb), 1.0)
    oscillatory = abs(root.imag) > 1e-6 * scale and abs(sa.imag) > 1e-6 * scale and abs(
        sb.imag) > 1e-6 * scale
    unstable_above = (s1 > 0) if s1 else False
    return Crossing(parameter, float(xc), complex(root.real, abs(root.imag)),
                    "unstable" if unstable_above else "stable",
                    "oscillatory" if oscillatory else "divergence",
                    abs(root.imag) / (2 * np.pi) if oscillatory else 0.0, mode, (a, b))


def _refine(nearest: Callable[[float, complex], complex | None], x: np.ndarray, branch: np.ndarray,
            i0: int, i1: int, parameter: str, mode: int, xtol: float, neutral: float
            ) -> Crossing | None:
    a, b = float(x[i0]), float(x[i1])
    sa, sb = branch[i0], branch[i1]
    if sa.imag < 0 or sb.imag < 0:  # the lower member of a pair: its partner reports it
        if abs(sa.imag) > neutral * max(1.0, abs(sa)) and abs(sb.imag) > neutral * max(
                1.0, abs(sb)):
            return None

    def guess(xv: float) -> complex:
        t = (xv - a) / (b - a)
        g = sa + t * (sb - sa)
        return complex(g.real, abs(g.imag))

    ra, rb = nearest(a, guess(a)), nearest(b, guess(b))
    if ra is None or rb is None:
        return None
    fa, fb = ra.real, rb.real
    if not (np.isfinite(fa) and np.isfinite(fb)) or fa * fb > 0:
        return None
    xc, root = _bracket(nearest, guess, a, b, ra, rb, xtol)
    scale = max(abs(sa), abs(sb), 1.0)
    if abs(root.real) > 1e-6 * scale:  # a jump between branches, not a crossing
        return None
    oscillatory = abs(root.imag) > 1e-7 * scale
    return Crossing(parameter, float(xc), complex(root.real, abs(root.imag)),
                    "unstable" if fb > 0 else "stable",
                    "oscillatory" if oscillatory else "divergence",
                    abs(root.imag) / (2 * np.pi) if oscillatory else 0.0, mode, (a, b))
