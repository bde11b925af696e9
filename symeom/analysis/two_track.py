"""Two-track random roads: left and right wheel tracks, partly correlated (EoM's ``dz``).

EoM's ``random_road(dz=...)`` draws the right track's phases as ``phi_R = phi_L + dz *
U(0, 2 pi)`` per spatial frequency, with the same amplitudes: both tracks have the
ISO 8608 spectrum, and their cross-spectrum is ``G_d(n) gamma(dz)`` with the
frequency-independent coherence (the expectation over the phase shift)::

    gamma(dz) = E[exp(i dphi)] = (exp(i 2 pi dz) - 1) / (i 2 pi dz),   gamma(0) = 1,
    gamma(1) = 0 (independent tracks).

:func:`two_track_road` draws such a pair; :func:`two_track_rms` gives the exact expected
RMS of outputs of a four-wheel model driven by it (front/rear of each track delayed by
the wheelbase), in the frequency domain.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ._core import model_parameters
from .frequency import frequency_response
from .ride import iso2631_weighting, road_psd_time
from .road import RandomRoad, random_road

__all__ = ["track_coherence", "two_track_rms", "two_track_road"]


def track_coherence(dz: float) -> complex:
    """Expected ``exp(i (phi_R - phi_L))`` for EoM's phase shift ``dz * U(0, 2 pi)``."""
    if not 0.0 <= dz <= 1.0:
        raise ValueError(f"dz must be in [0, 1] (0: same track, 1: independent), got {dz}")
    if dz == 0.0:
        return 1.0 + 0.0j
    w = 2 * np.pi * dz
    return complex((np.exp(1j * w) - 1) / (1j * w))


def two_track_road(road_class: float = 5, length: float = 100.0,
                   shortest_wavelength: float = 0.05, dz: float = 0.5,
                   seed: int | np.random.Generator | None = None
                   ) -> tuple[RandomRoad, RandomRoad]:
    """Left and right tracks of one ISO 8608 road, partly correlated.

    Parameters
    ----------
    road_class, length, shortest_wavelength, seed
        As :func:`~symeom.analysis.road.random_road` (the left track is that road).
    dz : float in [0, 1]
        0: both tracks the same; 1: independent phases (EoM's ``dz``).

    Returns
    -------
    (RandomRoad, RandomRoad)
        Left and right track.
    """
    track_coherence(dz)  # checks dz
    rng = np.random.default_rng(seed)
    left = random_road(road_class, length, shortest_wavelength, seed=rng)
    shift = dz * rng.random(left.phases_rad.size) * 2 * np.pi
    right = RandomRoad(left.amplitudes_m, left.spatial_frequencies_cyc_m,
                       left.phases_rad + shift, left.road_class, left.length_m,
                       left.shortest_wavelength_m)
    return left, right


def two_track_rms(sys: Any, outputs: Sequence[str], *, u_m_s: float, wheelbase_m: float,
                  dz: float, road_class: float = 5,
                  inputs: Sequence[str] = ("lf_bump", "rf_bump", "lr_bump", "rr_bump"),
                  length: float = 100.0, shortest_wavelength: float = 0.05,
                  n_frequencies: int = 4000, weighting: dict | None = None,
                  output_derivative: int = 0,
                  params: Mapping[str, Any] | None = None, **kwargs: Any) -> dict[str, float]:
    """Expected RMS of outputs on a two-track ISO 8608 road at constant speed.

    With ``H_L = G_lf + G_lr e^{-j w l/u}``, ``H_R`` alike and the coherence ``gamma``::

        S_y = S_z (|H_L|^2 + |H_R|^2 + 2 Re(H_L conj(H_R) conj(gamma)))

    integrated over ``u/L .. u/B`` (trapezoid rule on a log grid).

    Parameters
    ----------
    sys : control.StateSpace or compiled model
    outputs : sequence of str
    u_m_s, wheelbase_m, dz, road_class
        Speed [m/s], wheelbase [m], track correlation (see :func:`track_coherence`),
        ISO 8608 class.
    inputs : four str
        Road inputs left front, right front, left rear, right rear [m].
    weighting : dict output -> ISO 2631-1 weighting name, optional
    output_derivative : int
        0: the outputs; 2: their second derivatives (accelerations of displacements).
    params : mapping, optional
        Model parameters of a compiled model.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    dict output -> RMS
    """
    params = model_parameters(two_track_rms, sys, params, kwargs, locals())
    f = u_m_s * np.logspace(np.log10(1 / length), np.log10(1 / shortest_wavelength),
                            n_frequencies)
    fr = frequency_response(sys, inputs=list(inputs), outputs=list(outputs), frequency_hz=f,
                            params=params)
    G = np.asarray(fr.response)  # (ny, 4, nf)
    delay = np.exp(-2j * np.pi * f * wheelbase_m / u_m_s)
    HL = G[:, 0, :] + G[:, 2, :] * delay
    HR = G[:, 1, :] + G[:, 3, :] * delay
    gamma = track_coherence(dz)
    jw = (2j * np.pi * f) ** output_derivative
    S = road_psd_time(road_class, u_m_s, f)
    out = {}
    for i, name in enumerate(outputs):
        w = jw * (iso2631_weighting(weighting[name], f) if weighting and name in weighting
                  else 1.0)
        hl, hr = w * HL[i], w * HR[i]
        Sy = S * (np.abs(hl) ** 2 + np.abs(hr) ** 2 + 2 * np.real(hl * np.conj(hr)
                                                                  * np.conj(gamma)))
        out[name] = float(np.sqrt(np.trapezoid(np.maximum(Sy, 0.0), f)))
    return out
