"""The active-wing study's numbers: ride, stall, Bode plots, stability, design checks.

Compute functions never plot or print; progress lines come from the run only.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ...analysis import (
    frequency_response,
    iso2631_weighting,
    road_inputs,
    stability_margin,
    wheelbase_filter,
)
from ...analysis.control_design import (
    GainSchedule,
    closed_loop,
    observer_controller,
    riccati_residual,
    shaped_inputs,
    signal_indices,
)
from ...items.wing import thesis_a2_derivatives
from ..half_car_wings.numerics import _interpolated_road
from ..runner import run_steps
from .design import (
    CONTROLS,
    MEASURED,
    PITCH_FACTOR_M_RAD,
    ROAD,
    WHEELBASE_M,
    ActiveModels,
    DesignWeights,
    Limits,
    Settings,
    derive_models,
    design_at,
    design_schedule,
)
from .simulation import lift_slope, limited_simulation
from .vehicles import vehicles_study

__all__ = ["ActiveResults", "compute_study", "controller_at", "iso_weighted_rms"]

CARS = ("no wings", "C", "active")


@dataclass
class ActiveResults:
    """Everything the report shows."""

    settings: Settings
    weights: DesignWeights
    limits: Limits
    models: ActiveModels
    schedule: GainSchedule | None = None
    ride: list = field(default_factory=list)
    linear_ride: list = field(default_factory=list)
    simulations: dict = field(default_factory=dict)
    bode: dict = field(default_factory=dict)
    stability: dict = field(default_factory=dict)
    checks: dict = field(default_factory=dict)
    vehicles: dict = field(default_factory=dict)
    seconds: dict = field(default_factory=dict)


def controller_at(models: ActiveModels, schedule: GainSchedule, u_m_s: float,
                  w: DesignWeights) -> tuple[Any, Any, Any]:
    """Shaped model at ``u`` with the schedule's interpolated gains: (shaped, lqr, obs)."""
    shaped = shaped_inputs(models.ss("active", u_m_s), {r: w.road_corner(u_m_s) for r in ROAD})
    lqr, obs = schedule.at(u_m_s)
    return shaped, lqr, obs


def active_loop(models: ActiveModels, schedule: GainSchedule, u_m_s: float,
                w: DesignWeights) -> Any:
    """The active car at ``u`` with its observer-based controller (linear, no limits)."""
    shaped, lqr, obs = controller_at(models, schedule, u_m_s, w)
    ctrl = observer_controller(shaped, lqr, obs)
    return closed_loop(models.ss("active", u_m_s), ctrl, MEASURED, CONTROLS)


def iso_weighted_rms(x: np.ndarray, dt: float, weighting: str) -> float:
    """ISO 2631-1 weighted RMS of a sampled signal (weighting applied to its DFT)."""
    X = np.fft.rfft(x - np.mean(x))
    f = np.fft.rfftfreq(x.size, dt)
    W = np.abs(iso2631_weighting(weighting, np.maximum(f, 1e-6)))
    Y = np.fft.irfft(W * X, n=x.size)
    return float(np.sqrt(np.mean(Y**2)))


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


def _wing(u_m_s: float) -> dict:
    """Stall and servo numbers of the active car's wings at speed ``u``."""
    from ...catalog import model_parameters

    p = {q.name: float(q.default) for q in model_parameters("half_car_active_wings")}
    der = thesis_a2_derivatives(p["span"], p["chord"], p["alpha0"])
    return {"alpha0": p["alpha0"], "qS": 0.5 * p["rho"] * u_m_s**2 * p["span"] * p["chord"],
            "lift_slope": lift_slope({k: float(v) for k, v in der.items()}),
            "k_servo": p["k_servo"], "c_servo": p["c_servo"]}


def ride_study(res: ActiveResults, say: Callable[[str], None]) -> None:
    """Limited time simulations of the three cars at every speed and road class."""
    st, models = res.settings, res.models
    t = np.arange(0.0, st.duration_s, st.dt_s)
    keep = ("bounce", "pitch", "bounce_acc", "pitch_acc")
    for level in st.road_classes:
        road = _interpolated_road(level, st.seed)
        for u in st.speeds_m_s:
            z = np.asarray(road_inputs(road, u, t, wheelbase_m=WHEELBASE_M)).reshape(2, -1)
            for car in CARS:
                plant = models.ss(car, u)
                stable = float(stability_margin(plant, zero_tol=1e-8)) < 0
                row: dict[str, Any] = {"road_class": level, "speed_m_s": u, "car": car,
                                       "stable": stable}
                if not stable and car != "active":
                    res.ride.append({**row, **dict.fromkeys(
                        ("a_v_m_s2", "bounce_rms_m", "pitch_rms_rad", "front_tilt_rms_deg",
                         "rear_tilt_rms_deg", "beyond_stall_pct"), np.nan)})
                    continue
                wing = _wing(u) if car != "no wings" else None
                ctrl = controller_at(models, res.schedule, u, res.weights) \
                    if car == "active" else None
                outs = keep + (("front_tilt", "rear_tilt") if car == "active" else
                               ("front_wing_angle", "rear_wing_angle") if car == "C" else ())
                sim = limited_simulation(plant, z, st.dt_s, res.limits, ctrl, wing, outs)
                if car == "C":  # the passive model's wing angles are in degrees
                    sim["front_tilt"] = np.deg2rad(sim.pop("front_wing_angle"))
                    sim["rear_tilt"] = np.deg2rad(sim.pop("rear_wing_angle"))
                a_z = iso_weighted_rms(sim["bounce_acc"], st.dt_s, "Wk")
                a_p = iso_weighted_rms(sim["pitch_acc"], st.dt_s, "We")
                row["a_v_m_s2"] = float(np.hypot(a_z, PITCH_FACTOR_M_RAD * a_p))
                row["bounce_rms_m"] = _rms(sim["bounce"])
                row["pitch_rms_rad"] = _rms(sim["pitch"]) / WHEELBASE_M
                for side in ("front", "rear"):
                    row[f"{side}_tilt_rms_deg"] = (np.rad2deg(_rms(sim[f"{side}_tilt"]))
                                                   if wing else np.nan)
                if wing:
                    stall = np.deg2rad(res.limits.stall_deg)
                    beyond = np.maximum(np.abs(sim["front_alpha_total"]),
                                        np.abs(sim["rear_alpha_total"])) > stall
                    row["beyond_stall_pct"] = 100.0 * float(np.mean(beyond))
                else:
                    row["beyond_stall_pct"] = np.nan
                res.ride.append(row)
                if u == 50.0:
                    res.simulations[(level, car)] = {"t_s": t, **sim}
        say(f"      road class {level}: {len(st.speeds_m_s)} speeds x 3 cars simulated")


def linear_ride_study(res: ActiveResults) -> None:
    """Frequency-domain a_v (no limits) on the class-5 road, three cars, every speed."""
    from ...analysis import ride_rms

    for u in res.settings.speeds_m_s:
        for car in CARS:
            sys = active_loop(res.models, res.schedule, u, res.weights) if car == "active" \
                else res.models.ss(car, u)
            stable = float(stability_margin(sys, zero_tol=1e-8)) < 0
            row = {"speed_m_s": u, "car": car, "stable": stable}
            if stable:
                kw = dict(u_m_s=u, road_class=5, inputs=ROAD, wheelbase_m=WHEELBASE_M)
                az = ride_rms(sys, ["bounce_acc"], weighting="Wk", **kw)["bounce_acc"]
                ap = ride_rms(sys, ["pitch_acc"], weighting="We", **kw)["pitch_acc"]
                row["a_v_m_s2"] = float(np.hypot(az, PITCH_FACTOR_M_RAD * ap))
            else:
                row["a_v_m_s2"] = np.nan
            res.linear_ride.append(row)


def bode_study(res: ActiveResults, speeds: tuple = (30.0, 50.0, 70.0)) -> None:
    """Wheelbase-filtered bounce and pitch responses to the road, three cars."""
    f = np.logspace(-1, np.log10(30.0), 400)
    res.bode = {"frequency_hz": f, "speeds": speeds, "curves": {}}
    for u in speeds:
        for car in CARS:
            sys = active_loop(res.models, res.schedule, u, res.weights) if car == "active" \
                else res.models.ss(car, u)
            if float(stability_margin(sys, zero_tol=1e-8)) >= 0:
                continue
            fr = frequency_response(sys, inputs=ROAD, outputs=["bounce", "pitch"],
                                    frequency_hz=f)
            G = wheelbase_filter(fr, ROAD[0], ROAD[1], WHEELBASE_M, u).response[:, 0, :]
            G = G / np.array([[1.0], [WHEELBASE_M]])  # pitch [m] -> [rad]
            res.bode["curves"][(u, car)] = 20 * np.log10(np.abs(G))


def stability_study(res: ActiveResults) -> None:
    """Largest real part up to 100 m/s: open cars, scheduled loop, loop with the 50 m/s gain."""
    speeds = res.settings.stability_speeds_m_s
    fixed = GainSchedule.design(lambda u: res.models.ss("active", u), [50.0],
                                lambda s, u: design_at(s, u, res.weights)[1],
                                lambda s, u: design_at(s, u, res.weights)[2])
    curves = {k: np.empty(speeds.size) for k in
              ("no wings", "C", "active, scheduled", "active, 50 m/s gains")}
    for i, u in enumerate(speeds):
        curves["no wings"][i] = float(stability_margin(res.models.ss("no wings", u), zero_tol=1e-8))
        curves["C"][i] = float(stability_margin(res.models.ss("C", u), zero_tol=1e-8))
        for key, sched in (("active, scheduled", res.schedule), ("active, 50 m/s gains", fixed)):
            curves[key][i] = float(stability_margin(active_loop(res.models, sched, u,
                                                                res.weights), zero_tol=1e-8))
    critical = {}
    for key, c in curves.items():
        bad = np.nonzero(c > 0)[0]
        critical[key] = float(speeds[bad[0]]) if bad.size else np.inf
    res.stability = {"speeds_m_s": speeds, "max_real": curves, "first_unstable_m_s": critical}


def design_checks(res: ActiveResults, u_m_s: float = 50.0) -> None:
    """Riccati residual and separation principle of the 50 m/s design (shown in the report)."""
    shaped, lqr, obs = design_at(res.models.ss("active", u_m_s), u_m_s, res.weights)
    iu = signal_indices(list(shaped.input_labels), CONTROLS, "input")
    A, B = np.asarray(shaped.A), np.asarray(shaped.B)[:, iu]
    ric, gain = riccati_residual(A, B, lqr)
    loop = closed_loop(res.models.ss("active", u_m_s), observer_controller(shaped, lqr, obs),
                       MEASURED, CONTROLS)
    n = res.models.ss("active", u_m_s).nstates
    sep = np.concatenate([np.linalg.eigvals(A[:n, :n] - B[:n] @ lqr.K[:, :n]), obs.poles])
    got = np.sort_complex(np.linalg.eigvals(np.asarray(loop.A)))
    want = np.sort_complex(sep)
    res.checks = {"speed_m_s": u_m_s, "riccati_residual": ric, "gain_residual": gain,
                  "separation_error": float(np.max(np.abs(got - want)) / np.max(np.abs(want))),
                  "controller_poles": np.linalg.eigvals(A - B @ lqr.K),
                  "observer_poles": obs.poles}


def compute_study(settings: Settings, progress: Callable[[str], None] | None = None,
                  cache: bool = True, weights: DesignWeights | None = None,
                  limits: Limits | None = None) -> ActiveResults:
    """Every number of the study (see the module docstring)."""
    say = progress or (lambda text: None)
    t0 = time.perf_counter()
    models = derive_models(say, cache)
    res = ActiveResults(settings, weights or DesignWeights(), limits or Limits(), models,
                        seconds={"derive": time.perf_counter() - t0})
    steps = (
        ("schedule", "controller designs per speed",
         lambda: setattr(res, "schedule", design_schedule(models, settings.design_speeds_m_s,
                                                           res.weights))),
        ("checks", "design checks", lambda: design_checks(res)),
        ("ride", "road simulations with limits", lambda: ride_study(res, say)),
        ("linear_ride", "linear ride (frequency domain)", lambda: linear_ride_study(res)),
        ("bode", "closed-loop Bode plots", lambda: bode_study(res)),
        ("stability", "closed-loop stability up to 100 m/s", lambda: stability_study(res)),
        ("vehicles", "wings on other vehicles", lambda: setattr(
            res, "vehicles", vehicles_study(settings.quick) if settings.vehicles else {})),
    )
    run_steps(res, steps, say)
    return res
