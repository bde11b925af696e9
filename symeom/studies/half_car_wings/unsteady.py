"""Section 10, "Beyond quasi-steady": lift lag, stall and a damped wing hinge.

Configuration C at 50 m/s on the level-3 and level-5 roads of section 5, with
the wings

* quasi-steady (the thesis model),
* unsteady: Wagner's lift lag by R. T. Jones' approximation plus apparent mass,
* unsteady with stall: the flat-plate post-stall lift beyond +/-15 deg, a
  feedback force in the time simulation (:func:`symeom.analysis.stall_feedback`),
* the same with a rotary damper on each wing hinge.

Ride (bounce, pitch) and tilt RMS, the time beyond stall, the chassis Bode plots
(wheelbase filtered) and the critical speeds.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ... import catalog
from ...analysis import (
    frequency_response,
    road_inputs,
    simulate,
    stall_feedback,
    time_beyond_stall,
    wheelbase_filter,
)
from .configuration import CONFIGURATIONS, SPEED_M_S, WHEELBASE_M, Settings
from .numerics import _interpolated_road, critical_speeds, rms

__all__ = ["HINGE_DAMPING", "VARIANTS", "beyond_quasi_steady_study"]

#: rotary damper on each wing hinge [N m s/rad]; through the linkage (4.6 / 4.1 rad/m) it
#: adds about 420 / 340 N s/m to the front / rear suspension dampers (1000 / 1200 N s/m)
HINGE_DAMPING = 20.0
VARIANTS = ("quasi-steady", "unsteady", "unsteady + stall", "unsteady + stall, damped hinge")
#: relative tolerance of the stall simulations (adaptive Dormand-Prince)
STALL_RTOL = 1e-5


def _models(cache: bool = True) -> dict[str, Any]:
    """The three linear models (the stall variants share the unsteady ones)."""
    from ...cache import EquationCache, default_cache

    store = default_cache() if cache else EquationCache(enabled=False)
    build = catalog.load_model("half_car_wings")
    C = dict(CONFIGURATIONS["C"] or {})
    out = {}
    for key, opts in (("quasi-steady", {}), ("unsteady", {"unsteady": "jones"}),
                      ("damped hinge", {"unsteady": "jones", "hinge_damping": HINGE_DAMPING})):
        system = build(symbolic=("u",), mbc=5, stall=True, **C, **opts)
        out[key] = store.derive(system, convention="consistent", source=build).compile()
    return out


def _run(num: Any, t: np.ndarray, zin: np.ndarray, stall: bool) -> dict[str, Any]:
    fb = stall_feedback(num, u=SPEED_M_S)
    options: dict[str, Any] = {"feedback": fb, "rtol": STALL_RTOL} if stall else {}
    res = simulate(num, t, zin, inputs=["front_bump", "rear_bump"], params={"u": SPEED_M_S},
                   **options)
    y = np.asarray(res.outputs)
    sig = dict(zip(res.output_labels, y, strict=True))
    beyond = time_beyond_stall(fb, y)
    alpha_deg = np.degrees(fb.angles(y))
    return {
        "bounce_rms_mm": 1000 * rms(sig["bounce"]),
        "pitch_rms_mrad": 1000 * rms(sig["pitch"] / WHEELBASE_M),
        "front_tilt_rms_deg": rms(sig["front_wing_angle"]),
        "rear_tilt_rms_deg": rms(sig["rear_wing_angle"]),
        "front_beyond_stall": float(beyond[0]), "rear_beyond_stall": float(beyond[1]),
        "front_alpha_peak_deg": float(np.max(np.abs(alpha_deg[0]))),
        "rear_alpha_peak_deg": float(np.max(np.abs(alpha_deg[1]))),
        "t_s": t, "front_alpha_deg": alpha_deg[0], "bounce_m": sig["bounce"],
    }


def beyond_quasi_steady_study(settings: Settings, cache: bool = True) -> dict:
    """Compute the section (module docstring); ``cache``: take the equations from the
    disk cache (:mod:`symeom.cache`) when it holds them.

    Returns
    -------
    dict
        ``rows`` (one per road level and variant), ``critical`` (critical speed per
        linear model [m/s], ``inf`` if none below the grid's end), ``bode``
        (``frequency_hz`` and per variant the bounce and pitch magnitudes [dB]),
        ``simulations`` (level 5, for the figure), ``hinge_damping``, ``rtol``,
        ``duration_s``.
    """
    models = _models(cache)
    duration = settings.duration_s if not settings.quick else min(settings.duration_s, 2.0)
    t = np.arange(0.0, duration + settings.dt_s / 2, settings.dt_s)
    rows, sims = [], {}
    for level in (3, 5):
        road = _interpolated_road(level, settings.seed)
        zin = road_inputs(road, SPEED_M_S, t, wheelbase_m=WHEELBASE_M)
        for variant, key, stall in (("quasi-steady", "quasi-steady", False),
                                    ("unsteady", "unsteady", False),
                                    ("unsteady + stall", "unsteady", True),
                                    ("unsteady + stall, damped hinge", "damped hinge", True)):
            r = _run(models[key], t, zin, stall)
            if level == 5:
                sims[variant] = {k: r[k] for k in ("t_s", "front_alpha_deg", "bounce_m")}
            rows.append({"road_level": level, "variant": variant,
                         **{k: v for k, v in r.items() if not isinstance(v, np.ndarray)}})
    critical = {key: float(critical_speeds(num, settings.speeds_m_s)[()])
                for key, num in models.items()}
    f = np.logspace(-1, 2, 400)
    bode = {"frequency_hz": f}
    for key, num in models.items():
        fr = frequency_response(num, inputs=["front_bump", "rear_bump"],
                                outputs=["bounce", "pitch"], frequency_hz=f, u=SPEED_M_S)
        G = wheelbase_filter(fr, "front_bump", "rear_bump", WHEELBASE_M, SPEED_M_S)
        bode[key] = 20 * np.log10(np.abs(G.response[:, 0, :]))
    return {"rows": rows, "critical": critical, "bode": bode, "simulations": sims,
            "hinge_damping": HINGE_DAMPING, "rtol": STALL_RTOL, "duration_s": duration,
            "stall_deg": 15.0, "alpha0_deg": math.degrees(-5 * math.pi / 180)}
