"""ISO 8608 random road profiles (thesis section 4.3, EoM ``random_road``).

The road is a sum of cosines with spatial frequencies ``n_i = i Δn`` (``i = 1..N``,
``Δn = 1/L``, ``N = round(L/B)``) and random phases::

    a_i  = sqrt(Δn) 2^k 1e-4 / n_i                      [m]
    z(x) = sum_i a_i cos(2π n_i x + φ_i) - z(0)          [m]

(thesis eq. 4.6 with ``n0 = 0.1`` cycles/m: ``2^k 1e-3 n0 / n_i = 2^k 1e-4 / n_i``).

Which PSD level does the class index ``k`` give?  With eq. 4.3, a one-sided displacement
PSD ``G_d(n_i) = a_i^2 / (2 Δn) = 4^k 1e-8 / (2 n_i^2)``, i.e.
``G_d(n) = G_d(n0) (n / n0)^-2`` with::

    G_d(n0) = 4^k 1e-8 / (2 * 0.1^2) = 4^k * 0.5e-6 m^3 = 2^(2k - 1) 1e-6 m^3

k = 3, 4, ..., 9 gives 32, 128, 512, 2048, 8192, 32768, 131072 (x 1e-6 m^3): exactly the
ISO 8608 class *boundaries* of thesis Table 4.2 (A-B, B-C, C-D, ..., G-H, Table 4.3).  For
k = 5 (C-D, the thesis' choice) ``G_d(n0) = 512e-6 m^3``, consistent with the standard.
The profile variance is ``sum a_i^2 / 2 = sum G_d(n_i) Δn`` (one-sided PSD convention).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["N0_CYC_M", "RandomRoad", "psd_level", "random_road", "road_inputs", "road_psd"]

#: Reference spatial frequency of ISO 8608 [cycles/m].
N0_CYC_M = 0.1


def _check_class(road_class: float) -> float:
    k = float(road_class)
    if not 3 <= k <= 9:
        raise ValueError(
            f"road_class must be between 3 (A-B) and 9 (G-H) (thesis Table 4.3); got {k:g}"
        )
    return k


def psd_level(road_class: float) -> float:
    """ISO 8608 displacement PSD level ``G_d(n0)`` [m^3] at ``n0 = 0.1`` cycles/m.

    ``G_d(n0) = 4^k * 0.5e-6 m^3``; integer ``k = 3..9`` are the class boundaries A-B .. G-H
    (thesis Tables 4.2 and 4.3), e.g. ``k = 5`` (C-D) gives ``512e-6 m^3``.

    Parameters
    ----------
    road_class : float
        Roughness index ``k`` in ``[3, 9]`` (non-integer values interpolate geometrically).

    Returns
    -------
    float
        ``G_d(n0)`` [m^3] (one-sided PSD in m^2/(cycle/m)).

    Examples
    --------
    >>> psd_level(5)
    0.000512
    """
    k = _check_class(road_class)
    return 4.0**k * 0.5e-6


def road_psd(road_class: float, n_cyc_m: Any) -> np.ndarray:
    """One-sided spatial displacement PSD ``G_d(n) = G_d(n0) (n / n0)^-2`` [m^3].

    Parameters
    ----------
    road_class : float
        Roughness index ``k`` in ``[3, 9]``.
    n_cyc_m : array_like
        Spatial frequency [cycles/m], positive.

    Returns
    -------
    ndarray

    Examples
    --------
    >>> float(road_psd(5, 0.1))
    0.000512
    """
    n = np.asarray(n_cyc_m, dtype=float)
    return psd_level(road_class) * (n / N0_CYC_M) ** -2


@dataclass
class RandomRoad:
    """A realisation of an ISO 8608 random road (sum of cosines).

    Attributes
    ----------
    amplitudes_m : ndarray, shape (N,)
        Cosine amplitudes ``a_i`` [m].
    spatial_frequencies_cyc_m : ndarray, shape (N,)
        ``n_i = i / L`` [cycles/m], ``i = 1..N``.
    phases_rad : ndarray, shape (N,)
        Phases ``φ_i`` [rad], uniform in ``[0, 2π)``.
    road_class : float
        Roughness index ``k``.
    length_m : float
        Road length ``L`` = longest wavelength [m]; the profile is ``L``-periodic.
    shortest_wavelength_m : float
        ``B`` [m] (approximately ``1 / n_N``).

    Examples
    --------
    >>> road = random_road(5, length=100.0, seed=1)
    >>> abs(float(road.profile(0.0))) < 1e-15
    True
    """

    amplitudes_m: np.ndarray
    spatial_frequencies_cyc_m: np.ndarray
    phases_rad: np.ndarray
    road_class: float
    length_m: float
    shortest_wavelength_m: float

    @property
    def z0_m(self) -> float:
        """Raw sum at ``x = 0``, subtracted so that ``profile(0) = 0`` [m]."""
        return float(np.sum(self.amplitudes_m * np.cos(self.phases_rad)))

    @property
    def psd_cyc_m(self) -> np.ndarray:
        """Line PSD ``a_i^2 / (2 Δn)`` [m^3] (equals ``G_d(n_i)``, thesis eq. 4.3)."""
        return self.amplitudes_m**2 * self.length_m / 2.0

    @property
    def variance_m2(self) -> float:
        """Mean-square of the profile about its mean over one period [m^2]."""
        return float(np.sum(self.amplitudes_m**2) / 2.0)

    def _fft_profile(self, n_samples: int) -> np.ndarray:
        """Profile at ``x_j = j L / n_samples``, ``j = 0..n_samples-1`` (exact, via FFT)."""
        N = self.amplitudes_m.size
        if n_samples < 2 * N + 1:
            raise ValueError("FFT sampling needs n_samples >= 2 N + 1")
        spec = np.zeros(n_samples, dtype=complex)
        spec[1 : N + 1] = 0.5 * self.amplitudes_m * np.exp(1j * self.phases_rad)
        z = 2.0 * np.real(np.fft.ifft(spec) * n_samples)
        return z - self.z0_m

    def profile(self, x_m: Any) -> np.ndarray:
        """Road height ``z(x)`` [m] at positions ``x_m`` [m] (any shape; periodic in L).

        Uses an exact FFT evaluation when ``x_m`` is a uniform grid whose step divides
        ``L``; otherwise a chunked direct cosine sum.

        Examples
        --------
        >>> road = random_road(3, length=10.0, seed=0)
        >>> bool(np.isclose(road.profile(10.0), 0.0))
        True
        """
        x = np.asarray(x_m, dtype=float)
        flat = x.ravel()
        L = self.length_m
        N = self.amplitudes_m.size
        if flat.size > 8 and np.ptp(flat) > 0:
            dx = flat[1] - flat[0]
            if dx > 0 and np.allclose(np.diff(flat), dx, rtol=1e-12, atol=1e-12 * L):
                m = L / dx
                M = int(round(m))
                if abs(m - M) < 1e-9 * max(M, 1) and M >= 2 * N + 1 and M <= 2**24:
                    r = flat / dx
                    j = np.rint(r)
                    if np.allclose(r, j, rtol=0.0, atol=1e-6):
                        base = self._fft_profile(M)
                        return base[j.astype(np.int64) % M].reshape(x.shape)
        out = np.empty(flat.size)
        w = 2 * np.pi * self.spatial_frequencies_cyc_m
        chunk = max(1, 2_000_000 // max(N, 1))
        for s in range(0, flat.size, chunk):
            xs = flat[s : s + chunk]
            out[s : s + chunk] = np.cos(np.outer(xs, w) + self.phases_rad) @ self.amplitudes_m
        return (out - self.z0_m).reshape(x.shape)

    __call__ = profile

    def sample(self, n_samples: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Uniform samples over one period ``[0, L)``: ``(x_m, z_m)``.

        Parameters
        ----------
        n_samples : int, optional
            Default ``10 N`` (EoM: 10 points per shortest wavelength).

        Examples
        --------
        >>> x, z = random_road(5, length=100.0, seed=2).sample()
        >>> x.shape, float(x[1])
        ((20000,), 0.005)
        """
        N = self.amplitudes_m.size
        M = int(n_samples) if n_samples is not None else 10 * N
        x = np.arange(M) * (self.length_m / M)
        return x, self.profile(x)


def random_road(
    road_class: float = 5,
    length: float = 100.0,
    shortest_wavelength: float = 0.05,
    seed: int | np.random.Generator | None = None,
) -> RandomRoad:
    """Generate an ISO 8608 random road like EoM's ``random_road`` (thesis A.2.3, eq. 4.6).

    Parameters
    ----------
    road_class : float
        Roughness index ``k`` (3 = A-B smooth highway ... 9 = G-H), thesis Table 4.3.
        ``G_d(n0) = 4^k 0.5e-6 m^3`` (see :func:`psd_level`).  Unlike EoM, values outside
        ``[3, 9]`` raise ``ValueError`` instead of being clamped with a warning.
    length : float
        Road length = longest wavelength ``L`` [m]; ``Δn = 1/L``.
    shortest_wavelength : float
        ``B`` [m]; ``N = round(L / B)`` cosines.
    seed : int or numpy.random.Generator, optional
        Seed for the random phases (``numpy.random.default_rng``).

    Returns
    -------
    RandomRoad

    Examples
    --------
    >>> road = random_road(5, length=100.0, shortest_wavelength=0.05, seed=0)
    >>> road.amplitudes_m.size
    2000
    >>> bool(np.allclose(road.psd_cyc_m, road_psd(5, road.spatial_frequencies_cyc_m)))
    True
    """
    k = _check_class(road_class)
    if length <= 0 or shortest_wavelength <= 0:
        raise ValueError("length and shortest_wavelength must be positive")
    rng = np.random.default_rng(seed)
    dn = 1.0 / length
    N = int(round(length / shortest_wavelength))
    if N < 1:
        raise ValueError("length must be at least the shortest wavelength")
    n = dn * np.arange(1, N + 1)
    phi = rng.random(N) * 2 * np.pi
    a = np.sqrt(dn) * 2.0**k * 1e-4 / n
    return RandomRoad(a, n, phi, k, float(length), float(shortest_wavelength))


def road_inputs(
    road: RandomRoad | Callable[[np.ndarray], np.ndarray],
    u_m_s: float,
    t_s: Any,
    wheelbase_m: float | None = None,
    before_start: str = "zero",
) -> np.ndarray:
    """Time histories of the road under the front (and rear) wheel at constant speed.

    Front: ``z(u t)``; rear: ``z(u t - wheelbase)``, i.e. delayed by ``wheelbase / u``.

    Parameters
    ----------
    road : RandomRoad or callable
        Road profile ``z(x)`` [m] (vectorised callable of ``x`` [m]).
    u_m_s : float
        Forward speed [m/s], positive.
    t_s : array_like, shape (nt,)
        Times [s].
    wheelbase_m : float, optional
        Distance front-to-rear axle [m]; ``None`` returns only the front input.
    before_start : {"zero", "periodic"}
        Road height for ``x < 0`` (the rear wheel before it reaches ``x = 0``): ``"zero"``
        (flat road; the random road starts at ``z(0) = 0``) or ``"periodic"`` (the road
        repeats with period ``L``; only for :class:`RandomRoad`).

    Returns
    -------
    ndarray, shape (nt,) or (2, nt)
        ``z`` [m]; rows front, rear when ``wheelbase_m`` is given.

    Examples
    --------
    >>> road = random_road(5, length=100.0, seed=0)
    >>> t = np.linspace(0.0, 2.0, 201)
    >>> zf, zr = road_inputs(road, 20.0, t, wheelbase_m=2.0)
    >>> bool(np.allclose(zr[10:], zf[:-10]))
    True
    """
    if u_m_s <= 0:
        raise ValueError("u_m_s must be positive")
    if before_start not in ("zero", "periodic"):
        raise ValueError("before_start must be 'zero' or 'periodic'")
    t = np.asarray(t_s, dtype=float)
    prof = road.profile if isinstance(road, RandomRoad) else road
    x = u_m_s * t

    def height(xx: np.ndarray) -> np.ndarray:
        z = np.asarray(prof(xx), dtype=float)
        if before_start == "zero":
            z = np.where(xx < 0, 0.0, z)
        elif not isinstance(road, RandomRoad):
            raise ValueError("before_start='periodic' needs a RandomRoad")
        return z

    zf = height(x)
    if wheelbase_m is None:
        return zf
    return np.stack([zf, height(x - wheelbase_m)])
