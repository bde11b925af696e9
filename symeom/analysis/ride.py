"""Ride: RMS response to ISO 8608 roads in the frequency domain, ISO 2631-1 weightings.

PSD conventions: all PSDs are **one-sided**, per Hz (time) or per cycle/m (space), so
that a mean square is ``∫_0^∞ G(f) df``.

* Road in time at speed ``u``: ``n = f / u`` and ``G_z(f) = G_d(n) / u`` [m^2/Hz].
* Output: ``G_y(f) = |W(f)|^2 |(j2πf)^r H(j2πf)|^2 G_z(f)`` with ``H`` the (wheelbase
  filtered, for two road inputs) transfer function, ``r`` = ``output_derivative`` and
  ``W`` an optional ISO 2631-1 weighting.
* ``RMS = sqrt(∫ G_y df)`` over the road's band ``u / L <= f <= u / B``.

ISO 2631-1:1997 (Annex A) weightings are the products of the analog filters
(``p = j 2π f``, ``ω_i = 2π f_i``)::

    band limiting   H_h = 1 / (1 + sqrt(2) ω1/p + (ω1/p)^2)
                    H_l = 1 / (1 + sqrt(2) p/ω2 + (p/ω2)^2)
    a-v transition  H_t = (1 + p/ω3) / (1 + p/(Q4 ω4) + (p/ω4)^2)
    upward step     H_s = (1 + p/(Q5 ω5) + (p/ω5)^2) / (1 + p/(Q6 ω6) + (p/ω6)^2) (ω5/ω6)^2

with the parameters of :data:`ISO2631_PARAMETERS`.  ``Wk``: vertical (z) acceleration
(seated, standing, recumbent); ``Wd``: horizontal (x, y); ``We``: rotational (rx, ry, rz on
the seat, so pitch and roll angular acceleration); ``Wc``: seat-back x; ``Wj``: head
(recumbent); ``Wf``: motion sickness (z).  The standard's axis multiplying factors
(e.g. 0.4 m/rad for pitch in comfort evaluations) are **not** included.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._core import is_compiled_model, model_parameters, resolve_indices
from .frequency import FrequencyResponse, frequency_response, wheelbase_filter
from .road import RandomRoad, road_psd

__all__ = [
    "ISO2631_PARAMETERS",
    "RmsResult",
    "iso2631_weighting",
    "output_rms",
    "ride_rms",
    "road_psd_time",
    "weighted_rms_acceleration",
]

_INF = float("inf")

#: ISO 2631-1:1997 Table A.1 filter parameters:
#: ``(f1, f2, f3, f4, Q4, f5, Q5, f6, Q6)`` [Hz and -]; ``inf`` = filter stage absent.
ISO2631_PARAMETERS: dict[str, tuple[float, ...]] = {
    "Wk": (0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
    "Wd": (0.4, 100.0, 2.0, 2.0, 0.63, _INF, 1.0, _INF, 1.0),
    "Wf": (0.08, 0.63, _INF, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80),
    "Wc": (0.4, 100.0, 8.0, 8.0, 0.63, _INF, 1.0, _INF, 1.0),
    "We": (0.4, 100.0, 1.0, 1.0, 0.63, _INF, 1.0, _INF, 1.0),
    "Wj": (0.4, 100.0, _INF, _INF, 1.0, 3.75, 0.91, 5.32, 0.91),
}


def iso2631_weighting(name: str, frequency_hz: Any) -> np.ndarray:
    """Complex ISO 2631-1 frequency weighting ``W(j 2π f)`` (analog filter definition).

    Parameters
    ----------
    name : {"Wk", "Wd", "We", "Wc", "Wj", "Wf"}
    frequency_hz : array_like
        Frequencies [Hz], positive.

    Returns
    -------
    ndarray of complex
        ``|W|`` is the weighting factor (dimensionless, acceleration in the weighted
        acceleration out).

    Examples
    --------
    ISO 2631-1 Table 3 lists ``Wk`` = 0.482 at 1 Hz and 1.054 at 6.3 Hz:

    >>> np.round(np.abs(iso2631_weighting("Wk", [1.0, 6.3])), 3)
    array([0.482, 1.054])
    """
    if name not in ISO2631_PARAMETERS:
        raise KeyError(f"unknown weighting {name!r}; known: {sorted(ISO2631_PARAMETERS)}")
    f1, f2, f3, f4, q4, f5, q5, f6, q6 = ISO2631_PARAMETERS[name]
    f = np.asarray(frequency_hz, dtype=float)
    p = 2j * np.pi * f
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * x for x in (f1, f2, f3, f4, f5, f6))
    with np.errstate(divide="ignore", invalid="ignore"):
        hh = 1.0 / (1.0 + np.sqrt(2.0) * w1 / p + (w1 / p) ** 2)
        hl = 1.0 / (1.0 + np.sqrt(2.0) * p / w2 + (p / w2) ** 2)
        num_t = 1.0 + (p / w3 if np.isfinite(w3) else 0.0)
        den_t = 1.0 + (p / (q4 * w4) + (p / w4) ** 2 if np.isfinite(w4) else 0.0)
        ht = num_t / den_t
        if np.isfinite(w5):
            hs = (
                (1.0 + p / (q5 * w5) + (p / w5) ** 2)
                / (1.0 + p / (q6 * w6) + (p / w6) ** 2)
                * (w5 / w6) ** 2
            )
        else:
            hs = 1.0
    return hh * hl * ht * hs


def road_psd_time(road_class: float, u_m_s: float, frequency_hz: Any) -> np.ndarray:
    """Road displacement PSD in time at speed ``u``: ``G_z(f) = G_d(f/u) / u`` [m^2/Hz].

    Parameters
    ----------
    road_class : float
        ISO 8608 index ``k`` (3..9), see :func:`symeom.analysis.road.psd_level`.
    u_m_s : float
        Speed [m/s].
    frequency_hz : array_like
        Time frequency [Hz].

    Returns
    -------
    ndarray
        One-sided PSD [m^2/Hz].

    Examples
    --------
    >>> float(road_psd_time(5, 10.0, 1.0))
    5.12e-05
    """
    if u_m_s <= 0:
        raise ValueError("u_m_s must be positive")
    f = np.asarray(frequency_hz, dtype=float)
    return road_psd(road_class, f / u_m_s) / u_m_s


@dataclass
class RmsResult:
    """RMS values of outputs under a random input.

    Attributes
    ----------
    outputs : list of str
    rms : ndarray, shape (ny,)
        RMS in output units (times s^-r for ``output_derivative = r``, weighted if a
        weighting was applied).
    frequency_hz : ndarray, shape (nf,)
        Integration grid (or the road's line frequencies for a discrete road) [Hz].
    output_psd : ndarray, shape (ny, nf)
        One-sided output PSD [unit^2/Hz] (for a discrete road: line mean squares [unit^2]).
    discrete : bool
        True when summed over the lines of a given :class:`RandomRoad`.
    """

    outputs: list[str]
    rms: np.ndarray
    frequency_hz: np.ndarray
    output_psd: np.ndarray
    discrete: bool = False

    def __getitem__(self, output: str | int) -> float:
        return float(self.rms[resolve_indices(output, self.outputs, "output")[0]])

    def as_dict(self) -> dict[str, float]:
        """``{output: rms}``."""
        return {k: float(v) for k, v in zip(self.outputs, self.rms, strict=True)}

    def __repr__(self) -> str:
        body = ", ".join(f"{k}={v:.6g}" for k, v in self.as_dict().items())
        return f"RmsResult({body})"


def _weight(weighting: str | Callable[[np.ndarray], np.ndarray] | None, f: np.ndarray
            ) -> np.ndarray | float:
    if weighting is None:
        return np.ones_like(f, dtype=complex)
    if callable(weighting):
        return np.asarray(weighting(f), dtype=complex)
    return iso2631_weighting(weighting, f)


def output_rms(
    response: FrequencyResponse,
    input_psd: Callable[[np.ndarray], np.ndarray] | Any,
    *,
    weighting: str | Callable[[np.ndarray], np.ndarray] | None = None,
    output_derivative: int = 0,
    discrete: bool = False,
) -> RmsResult:
    """RMS of every output of a single-input frequency response under a random input.

    ``RMS^2 = ∫ |W(f)|^2 |(j 2π f)^r G(j 2π f)|^2 G_u(f) df`` (trapezoid rule in
    ``f``; use a fine grid, e.g. log-spaced, through any resonance).

    Parameters
    ----------
    response : FrequencyResponse
        With exactly one input (select or wheelbase-filter first); its frequencies are
        the integration grid.
    input_psd : callable or array_like
        One-sided input PSD ``G_u(f)`` [unit^2/Hz] (callable of ``f`` [Hz] or values on
        the grid).  With ``discrete=True``: line mean squares ``a_i^2 / 2`` [unit^2].
    weighting : str or callable, optional
        ISO 2631-1 weighting name (:func:`iso2631_weighting`) or a function of ``f``.
    output_derivative : int
        Differentiate the outputs ``r`` times (``2`` turns displacement into acceleration).
    discrete : bool
        Sum lines instead of integrating.

    Returns
    -------
    RmsResult

    Examples
    --------
    White force (one-sided PSD ``G0`` [N^2/Hz]) on ``m x'' + c x' + k x = F``:
    ``var(x) = G0 / (4 k c)``.

    >>> import control
    >>> m, c, k, G0 = 1.0, 0.4, 4.0, 1.0
    >>> sys = control.ss([[0, 1], [-k / m, -c / m]], [[0], [1 / m]], [[1, 0]], [[0]])
    >>> f = np.logspace(-4, 3, 200001)
    >>> r = output_rms(frequency_response(sys, frequency_hz=f), lambda f: G0 + 0 * f)
    >>> round(float(r.rms[0] ** 2 / (G0 / (4 * k * c))), 4)
    1.0
    """
    if len(response.inputs) != 1:
        raise ValueError(f"output_rms needs a single-input response; got inputs {response.inputs}")
    if response.response.ndim != 3:
        raise ValueError("output_rms needs a response without parameter batch dimensions")
    f = response.frequency_hz
    G = response.response[:, 0, :]
    if output_derivative:
        G = G * (1j * response.omega_rad_s) ** int(output_derivative)
    Wt = _weight(weighting, f)
    Gu = np.asarray(input_psd(f) if callable(input_psd) else input_psd, dtype=float)
    Gu = np.broadcast_to(Gu, f.shape)
    psd = np.abs(Wt * G) ** 2 * Gu
    if discrete:
        ms = psd.sum(axis=-1)
    else:
        ms = np.trapezoid(psd, f, axis=-1)
    return RmsResult(list(response.outputs), np.sqrt(ms), f, psd, discrete)


def ride_rms(
    sys_or_compiled: Any,
    outputs: Sequence[str | int] | str | int | None = None,
    *,
    u_m_s: float,
    road_class: float = 5,
    inputs: Sequence[str | int] | str | int | None = None,
    wheelbase_m: float | None = None,
    length: float = 100.0,
    shortest_wavelength: float = 0.05,
    road: RandomRoad | None = None,
    n_frequencies: int = 6000,
    weighting: str | Callable[[np.ndarray], np.ndarray] | None = None,
    output_derivative: int = 0,
    speed: str = "u",
    params: Mapping[str, Any] | None = None,
    **kwargs: Any,
) -> RmsResult:
    """Exact RMS of outputs on an ISO 8608 road at constant speed (frequency domain).

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    outputs : str, int or list, optional
        Outputs (default all).
    u_m_s : float
        Forward speed [m/s].  For a compiled model with a parameter named ``speed`` that is
        not given in ``params``, that parameter is set to ``u_m_s`` as well.
    road_class : float
        ISO 8608 index ``k`` (3..9); ``G_d(n0) = 4^k 0.5e-6 m^3``.
    inputs : str or int, or (front, rear), optional
        Road input(s).  One input: the road drives it.  Two: front and rear road inputs,
        combined by the wheelbase filter (rear delayed by ``wheelbase_m / u_m_s``).
        Default: all inputs of the system, which must be one or two.  Other inputs are
        held at zero.
    wheelbase_m : float, optional
        Needed for two road inputs [m].
    length, shortest_wavelength : float
        Road band: ``1/length <= n <= 1/shortest_wavelength`` [cycles/m] (as in
        :func:`symeom.analysis.road.random_road`).
    road : RandomRoad, optional
        Use the lines of this realisation instead of the continuous PSD: the result is
        then the exact steady-state RMS of the time response to that road (over one road
        period), ``sqrt(sum |H(f_i)|^2 a_i^2 / 2)``.
    n_frequencies : int
        Number of log-spaced integration points.
    weighting : str or callable, optional
        ISO 2631-1 weighting (``"Wk"``, ``"We"``, ...) applied to the output.
    output_derivative : int
        Differentiate outputs ``r`` times (2: displacement -> acceleration).
    speed : str
        Name of the model's speed parameter.
    params : mapping, optional
        Scalar parameter values of a compiled model.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    RmsResult

    Notes
    -----
    ``G_d ∝ n^-2`` makes the mean square of *displacement-like* outputs (body bounce, which
    follows the road at low frequency) dominated by the longest wavelength ``L``: the
    result then depends on how the band edge is treated, and a discrete road
    (``sum G_d(n_i) Δn`` from ``n_1 = Δn``) gives ``π²/6`` times the continuous
    integral from ``1/L`` for a pure ``n^-2`` spectrum.  Accelerations, pitch under the
    wheelbase filter and suspension deflections vanish at low frequency and are
    insensitive to ``L``.

    Examples
    --------
    Pitch [rad] of a toy half car at 20 m/s on a class C-D road (k = 5):

    >>> from symeom.analysis._testing import FakeBouncePitch
    >>> r = ride_rms(FakeBouncePitch(), "theta", u_m_s=20.0, wheelbase_m=2.5, road_class=5)
    >>> round(r["theta"], 5)
    0.00547
    """
    params = model_parameters(ride_rms, sys_or_compiled, params, kwargs, locals())
    if u_m_s <= 0:
        raise ValueError("u_m_s must be positive")
    if is_compiled_model(sys_or_compiled) and speed not in params:
        names = [getattr(p, "name", p) for p in getattr(sys_or_compiled, "parameters", [])]
        if speed in names:
            params[speed] = u_m_s
    if road is not None:
        n = road.spatial_frequencies_cyc_m
        f = u_m_s * n
        line_ms = road.amplitudes_m**2 / 2.0
    else:
        f = u_m_s * np.logspace(
            np.log10(1.0 / length), np.log10(1.0 / shortest_wavelength), n_frequencies
        )
        line_ms = None
    fr = frequency_response(sys_or_compiled, outputs=outputs, frequency_hz=f, params=params)
    all_inputs = fr.inputs
    sel = resolve_indices(inputs, all_inputs, "input")
    if len(sel) == 1:
        fr1 = fr.select(inputs=sel)
    elif len(sel) == 2:
        if wheelbase_m is None:
            raise ValueError("two road inputs (front, rear) need wheelbase_m")
        fr2 = fr.select(inputs=sel)
        fr1 = wheelbase_filter(fr2, 0, 1, wheelbase_m, u_m_s)
    else:
        raise ValueError(
            f"ride_rms needs one road input or a (front, rear) pair; got {len(sel)} inputs "
            f"{[all_inputs[i] for i in sel]} (pass inputs=)"
        )
    if road is not None:
        return output_rms(
            fr1,
            line_ms,
            weighting=weighting,
            output_derivative=output_derivative,
            discrete=True,
        )
    return output_rms(
        fr1,
        lambda ff: road_psd_time(road_class, u_m_s, ff),
        weighting=weighting,
        output_derivative=output_derivative,
    )


def weighted_rms_acceleration(
    sys_or_compiled: Any,
    outputs: Sequence[str | int] | str | int | None = None,
    *,
    u_m_s: float,
    weighting: str | Callable[[np.ndarray], np.ndarray] = "Wk",
    output_derivative: int = 0,
    params: Mapping[str, Any] | None = None,
    **kwargs: Any,
) -> RmsResult:
    """ISO 2631-1 frequency-weighted RMS acceleration on an ISO 8608 road.

    Thin wrapper of :func:`ride_rms` with a weighting: use ``"Wk"`` for vertical
    acceleration [m/s^2] and ``"We"`` for pitch/roll angular acceleration [rad/s^2].  If
    the outputs are displacements/angles, pass ``output_derivative=2``.

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    outputs : optional
        Acceleration (or displacement, see ``output_derivative``) outputs.
    u_m_s : float
        Speed [m/s].
    weighting : str or callable
        ISO 2631-1 weighting name or function of ``f`` [Hz].
    output_derivative : int
        Number of time derivatives applied to the outputs.
    params : mapping, optional
        Model parameters (passed to :func:`ride_rms`).
    **kwargs
        Passed to :func:`ride_rms` (``road_class``, ``inputs``, ``wheelbase_m``, and
        model parameters as keywords, ...).

    Returns
    -------
    RmsResult
        ``rms`` is ``a_w`` [m/s^2 or rad/s^2].

    Examples
    --------
    Wk-weighted bounce acceleration [m/s^2] from the bounce displacement output:

    >>> from symeom.analysis._testing import FakeBouncePitch
    >>> aw = weighted_rms_acceleration(FakeBouncePitch(), "z", u_m_s=20.0, wheelbase_m=2.5,
    ...                                output_derivative=2)
    >>> round(aw["z"], 3)
    0.321
    """
    return ride_rms(
        sys_or_compiled,
        outputs,
        u_m_s=u_m_s,
        weighting=weighting,
        output_derivative=output_derivative,
        params=params,
        **kwargs,
    )
