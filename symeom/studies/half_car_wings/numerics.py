"""Batched numerics of the study: critical speeds, frequency-domain ride RMS, road runs."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from ...analysis import (
    frequency_response,
    iso2631_weighting,
    random_road,
    road_inputs,
    road_psd_time,
    simulate,
    stability_margin,
    wheelbase_filter,
)
from .configuration import (
    PITCH_FACTOR_M_RAD,
    SPEED_M_S,
    WHEELBASE_M,
    ZERO_TOL,
    Settings,
    StudyModels,
)

__all__ = ["batched_ride", "critical_speeds", "eigenvalues_of", "rms", "road_simulation"]


def critical_speeds(num: Any, speeds_m_s: np.ndarray, *, iterations: int = 40,
                    params: Mapping[str, Any] | None = None, **kwargs: Any) -> np.ndarray:
    """Critical speed (first ``max Re(s) > 0``) at every point of a parameter grid.

    One batched eigenvalue call over ``speeds x grid`` brackets the first crossing,
    then a vectorised bisection refines all points together.

    Parameters
    ----------
    num : compiled model
        With the speed parameter ``u``.
    speeds_m_s : ndarray, shape (ns,)
        Increasing speed grid [m/s].
    iterations : int
        Bisection steps (the bracket shrinks by ``2**iterations``).
    params : mapping, optional
        Other parameters; arrays broadcast to the grid shape ``S``.
    **kwargs
        The same as keywords.

    Returns
    -------
    ndarray, shape S
        Critical speed [m/s]; ``inf`` when stable over the whole grid, ``speeds_m_s[0]``
        when already unstable there.
    """
    arrays = {k: np.asarray(v, dtype=float) for k, v in {**(params or {}), **kwargs}.items()}
    shape = np.broadcast_shapes(*(a.shape for a in arrays.values())) if arrays else ()
    flat = {k: np.broadcast_to(a, shape).ravel() for k, a in arrays.items()}
    npts = int(np.prod(shape)) if shape else 1
    flat = {k: (v if v.size else np.zeros(npts)) for k, v in flat.items()}
    s = np.asarray(speeds_m_s, dtype=float)
    at = {"u": s[:, None], **{k: v[None, :] for k, v in flat.items()}}
    margin = stability_margin(num, zero_tol=ZERO_TOL, params=at)
    margin = np.broadcast_to(margin, (s.size, npts))
    unstable = margin > 0
    found = unstable.any(axis=0)
    first = np.argmax(unstable, axis=0)
    out = np.full(npts, np.inf)
    out[found & (first == 0)] = s[0]
    todo = np.nonzero(found & (first > 0))[0]
    if todo.size:
        lo, hi = s[first[todo] - 1], s[first[todo]]
        sub = {k: v[todo] for k, v in flat.items()}
        for _ in range(iterations):
            mid = 0.5 * (lo + hi)
            margin = stability_margin(num, zero_tol=ZERO_TOL, params={"u": mid, **sub})
            bad = np.broadcast_to(margin, mid.shape) > 0
            hi = np.where(bad, mid, hi)
            lo = np.where(bad, lo, mid)
        out[todo] = 0.5 * (lo + hi)
    return out.reshape(shape)


def batched_ride(num: Any, u_m_s: float, road_class: float = 5, n_frequencies: int = 4000,
                 length_m: float = 100.0, shortest_wavelength_m: float = 0.05,
                 **params: Any) -> dict[str, np.ndarray]:
    """Frequency-domain ride numbers on an ISO 8608 road, over a parameter grid.

    The same integral as :func:`symeom.analysis.ride_rms` (wheelbase filter, one-sided
    road PSD in time, trapezoid rule on a log grid over ``u/L .. u/B``), for array
    parameters at once.

    Parameters
    ----------
    num : compiled model
        With inputs ``front_bump``, ``rear_bump`` and outputs ``bounce`` [m] and
        ``pitch`` = (a+b) theta [m].
    u_m_s : float
        Speed [m/s].
    road_class : float
        ISO 8608 index k (5: class C-D).
    n_frequencies : int
        Integration points.
    length_m, shortest_wavelength_m : float
        Road band (longest and shortest wavelength) [m].
    **params
        Model parameters; arrays broadcast (grid shape ``S``).

    Returns
    -------
    dict of ndarray, shape S
        ``bounce_rms_m``, ``pitch_rms_rad``, ``bounce_acc_wk_m_s2`` (ISO 2631-1 Wk),
        ``pitch_acc_we_rad_s2`` (We), ``a_v_m_s2`` = sqrt(a_wz^2 + (0.4 m/rad a_wθ)^2).
    """
    f = u_m_s * np.logspace(np.log10(1 / length_m), np.log10(1 / shortest_wavelength_m),
                            n_frequencies)
    fr = frequency_response(num, outputs=["bounce", "pitch"], frequency_hz=f, u=u_m_s,
                            **params)
    G = wheelbase_filter(fr, "front_bump", "rear_bump", WHEELBASE_M, u_m_s).response
    G = G[..., :, 0, :]
    road = road_psd_time(road_class, u_m_s, f)
    jw2 = (2j * np.pi * f) ** 2

    def rms(h: np.ndarray, weight: np.ndarray | float = 1.0) -> np.ndarray:
        return np.sqrt(np.trapezoid(np.abs(weight * h) ** 2 * road, f, axis=-1))

    bounce, pitch = G[..., 0, :], G[..., 1, :] / WHEELBASE_M
    out = {
        "bounce_rms_m": rms(bounce),
        "pitch_rms_rad": rms(pitch),
        "bounce_acc_wk_m_s2": rms(jw2 * bounce, iso2631_weighting("Wk", f)),
        "pitch_acc_we_rad_s2": rms(jw2 * pitch, iso2631_weighting("We", f)),
    }
    out["a_v_m_s2"] = np.hypot(out["bounce_acc_wk_m_s2"],
                               PITCH_FACTOR_M_RAD * out["pitch_acc_we_rad_s2"])
    return out


def _interpolated_road(road_class: int, seed: int, length_m: float = 1000.0) -> Any:
    """An ISO 8608 road (thesis: L = 1000 m, B = 0.05 m) as a fast interpolating callable."""
    road = random_road(road_class, length=length_m, shortest_wavelength=0.05, seed=seed)
    x, z = road.sample(2**19)
    period_x = np.append(x, length_m)
    period_z = np.append(z, z[0])
    return lambda xx: np.interp(np.mod(xx, length_m), period_x, period_z)


def road_simulation(models: StudyModels, config: str, convention: str, road_class: int,
                    settings: Settings, u_m_s: float = SPEED_M_S) -> dict[str, np.ndarray]:
    """Time response on the seeded road: front ``z(u t)``, rear ``z(u t - (a+b))``.

    Returns
    -------
    dict of ndarray
        ``t_s``, ``bounce_m``, ``pitch_rad`` (front up positive), and for wing models
        ``front_wing_angle_deg``, ``rear_wing_angle_deg``, ``front_angle_of_attack_deg``,
        ``rear_angle_of_attack_deg``.
    """
    num, params = models.model(config, convention)
    t = np.arange(0.0, settings.duration_s + settings.dt_s / 2, settings.dt_s)
    road = _interpolated_road(road_class, settings.seed)
    zin = road_inputs(road, u_m_s, t, wheelbase_m=WHEELBASE_M)
    res = simulate(num.ss(u=u_m_s, **params), t, zin, inputs=["front_bump", "rear_bump"])
    y = dict(zip(res.output_labels, np.asarray(res.outputs), strict=True))
    out = {"t_s": t, "bounce_m": y["bounce"], "pitch_rad": y["pitch"] / WHEELBASE_M}
    for name in ("front_wing_angle", "rear_wing_angle", "front_angle_of_attack",
                 "rear_angle_of_attack"):
        if name in y:
            out[f"{name}_deg"] = y[name]
    return out


def rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


def eigenvalues_of(num: Any, **params: Any) -> np.ndarray:
    return np.asarray(num.eigenvalues(**params))
