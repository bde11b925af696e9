"""The ten sections of the study, computed: plain dataclasses and dictionaries.

Compute functions never plot or print; progress lines come from
:func:`~.run.run_study` only.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.optimize import minimize

from ...analysis import frequency_response, stability_margin, wheelbase_filter
from ..runner import run_steps
from .configuration import (
    CONFIGURATIONS,
    CONVENTIONS,
    SPEED_M_S,
    WHEELBASE_M,
    ZERO_TOL,
    Settings,
    StudyModels,
    derive_models,
)
from .numerics import (
    batched_ride,
    critical_speeds,
    eigenvalues_of,
    rms,
    road_simulation,
)
from .unsteady import beyond_quasi_steady_study

__all__ = ["StudyResults", "compute_study"]


@dataclass
class StudyResults:
    """Everything the report shows (one attribute per section, plain data)."""

    settings: Settings
    models: StudyModels
    orientation: dict = field(default_factory=dict)
    sensitivity: dict = field(default_factory=dict)
    frequency: dict = field(default_factory=dict)
    wing_angles: dict = field(default_factory=dict)
    masses_speeds: dict = field(default_factory=dict)
    ride: dict = field(default_factory=dict)
    optimum: dict = field(default_factory=dict)
    conventions: dict = field(default_factory=dict)
    beyond: dict = field(default_factory=dict)
    seconds: dict = field(default_factory=dict)


def orientation_study(models: StudyModels, settings: Settings) -> dict:
    """Section 2: no wings, A, B on the level-5 road at 50 m/s (both conventions)."""
    sims, rows = {}, []
    for conv in CONVENTIONS:
        for cfg in ("no wings", "A", "B"):
            sim = road_simulation(models, cfg, conv, 5, settings)
            if conv == "consistent":
                sims[cfg] = sim
            rows.append({"convention": conv, "configuration": cfg,
                         "bounce_rms_m": rms(sim["bounce_m"]),
                         "bounce_peak_m": float(np.max(np.abs(sim["bounce_m"]))),
                         "pitch_rms_rad": rms(sim["pitch_rad"]),
                         "pitch_peak_rad": float(np.max(np.abs(sim["pitch_rad"])))})
    return {"simulations": sims, "rows": rows}


def sensitivity_study(models: StudyModels, settings: Settings,
                      progress: Callable[[str], None] | None = None) -> dict:
    """Section 3: critical speed and ride maps over (voff_f, voff_r), hoff = 0.1 m.

    ``progress`` is called before each part (critical speeds per convention, ride).
    """
    say = progress or (lambda text: None)
    v = np.linspace(0.0, settings.voff_max_m, settings.grid_n)
    vf, vr = np.meshgrid(v, v, indexing="ij")
    out: dict[str, Any] = {"voff_m": v, "voff_f": vf, "voff_r": vr}
    n = vf.size
    for conv in models.wings:
        say(f"      map: critical speeds of {n} linkages, {conv} convention "
            f"({settings.speeds_m_s.size} speeds, then bisection)")
        out[f"critical_{conv}"] = critical_speeds(models.wings[conv], settings.speeds_m_s,
                                                  hoff=0.1, voff_f=vf, voff_r=vr)
    num = models.wings["consistent"]
    say(f"      map: ride RMS of {n} linkages ({settings.n_frequencies} frequencies)")
    ride = batched_ride(num, SPEED_M_S, 5, settings.n_frequencies, hoff=0.1, voff_f=vf,
                        voff_r=vr)
    base = batched_ride(models.nowings["consistent"], SPEED_M_S, 5, settings.n_frequencies)
    stable = out["critical_consistent"] > SPEED_M_S
    for key, val in ride.items():
        out[key] = np.where(stable, val, np.nan)
        out[f"{key}_nowings"] = float(base[key])
    return out


def frequency_study(models: StudyModels, speeds: Iterable[float] = (10, 30, 40, 50)) -> dict:
    """Section 4: wheelbase-filtered bounce and pitch responses, no wings vs C."""
    f = np.logspace(-1, 2, 600)
    out: dict[str, Any] = {"frequency_hz": f, "speeds": list(speeds), "curves": {},
                           "bands": []}
    for u in out["speeds"]:
        for cfg in ("no wings", "C"):
            num, params = models.model(cfg)
            fr = frequency_response(num, outputs=["bounce", "pitch"], frequency_hz=f,
                                    u=float(u), **params)
            G = wheelbase_filter(fr, "front_bump", "rear_bump", WHEELBASE_M, float(u))
            out["curves"][(u, cfg)] = 20 * np.log10(np.abs(G.response[:, 0, :]))
        for lo, hi in ((0.1, 1.0), (1.0, 10.0)):
            band = (f >= lo) & (f <= hi)
            diff = out["curves"][(u, "C")] - out["curves"][(u, "no wings")]
            out["bands"].append({"speed_m_s": u, "band_hz": f"{lo:g}-{hi:g}",
                                 "bounce_change_db": float(diff[0, band].mean()),
                                 "pitch_change_db": float(diff[1, band].mean())})
    return out


def wing_angle_study(models: StudyModels, settings: Settings, stall_deg: float = 15.0) -> dict:
    """Section 5: wing tilt angles of configuration C at 50 m/s on road levels 3 and 5."""
    sims, rows = {}, []
    for level in (3, 5):
        sim = road_simulation(models, "C", "consistent", level, settings)
        sims[level] = sim
        for side in ("front", "rear"):
            for what in ("wing_angle", "angle_of_attack"):
                x = sim[f"{side}_{what}_deg"]
                rows.append({"road_level": level, "signal": f"{side}_{what}",
                             "rms_deg": rms(x), "peak_deg": float(np.max(np.abs(x))),
                             "fraction_beyond_stall": float(np.mean(np.abs(x) > stall_deg))})
    return {"simulations": sims, "rows": rows, "stall_deg": stall_deg}


def masses_speeds_study(models: StudyModels, settings: Settings) -> dict:
    """Section 6: modal tables of C, G-J at 50 m/s, root loci over 10-70 m/s, speed effect."""
    tables = {}
    for cfg in ("no wings", "C", "G", "H", "I", "J"):
        num, params = models.model(cfg)
        tables[cfg] = eigenvalues_of(num, u=SPEED_M_S, **params)
    u = np.linspace(10.0, 70.0, 61 if settings.quick else 241)
    loci = {}
    for cfg in ("no wings", "C"):
        num, params = models.model(cfg)
        loci[cfg] = eigenvalues_of(num, u=u, **params)
    crit = []
    for cfg in CONFIGURATIONS:
        row = {"configuration": cfg}
        for conv in CONVENTIONS:
            num, params = models.model(cfg, conv)
            row[f"critical_speed_{conv}_m_s"] = float(
                critical_speeds(num, settings.speeds_m_s, **params))
        crit.append(row)
    speed_rows = []
    for speed in (10.0, 30.0, 40.0, 50.0, 60.0, 70.0):
        for cfg in ("no wings", "C"):
            num, params = models.model(cfg)
            stable = float(stability_margin(num, zero_tol=ZERO_TOL, u=speed, **params)) < 0
            r = batched_ride(num, speed, 5, settings.n_frequencies, **params)
            speed_rows.append({"speed_m_s": speed, "configuration": cfg, "stable": stable,
                               **{k: (float(v) if stable else np.nan) for k, v in r.items()}})
    return {"eigenvalues": tables, "locus_speeds": u, "loci": loci, "critical": crit,
            "speed_rows": speed_rows}


def ride_study(models: StudyModels, settings: Settings) -> dict:
    """Section 7: ISO 2631-1 weighted RMS for every configuration, class 5 road, 50 m/s."""
    rows = []
    for cfg in CONFIGURATIONS:
        row: dict[str, Any] = {"configuration": cfg}
        for conv in CONVENTIONS:
            num, params = models.model(cfg, conv)
            stable = float(stability_margin(num, zero_tol=ZERO_TOL, u=SPEED_M_S, **params)) < 0
            r = batched_ride(num, SPEED_M_S, 5, settings.n_frequencies, **params)
            keys = r if conv == "consistent" else ("a_v_m_s2",)
            for k in keys:
                row[f"{k}_{conv}" if conv == "eom" else k] = float(r[k]) if stable else np.nan
            row[f"stable_{conv}"] = stable
        rows.append(row)
    return {"rows": rows}


def _linkage_numbers(num: Any, x: np.ndarray, settings: Settings) -> dict:
    vf, vr = float(x[0]), float(x[1])
    r = batched_ride(num, SPEED_M_S, 5, settings.n_frequencies, hoff=0.1, voff_f=vf, voff_r=vr)
    crit = float(critical_speeds(num, np.linspace(1.0, 150.0, 150), hoff=0.1, voff_f=vf,
                                 voff_r=vr))
    # thesis eq. 5.3: d(alpha)/d(x) = l_BC / (l_AB l_DE), l_AB = 0.1 m, l_DE = 0.1 m
    return {"voff_f_m": vf, "voff_r_m": vr, "ratio_front_rad_m": (0.046 - vf) / 0.01,
            "ratio_rear_rad_m": (0.046 - vr) / 0.01, "critical_speed_m_s": crit,
            **{k: float(v) for k, v in r.items()}}


def optimal_linkage(models: StudyModels, settings: Settings, sensitivity: dict,
                    required_m_s: float = 1.2 * SPEED_M_S,
                    progress: Callable[[str], None] | None = None) -> dict:
    """Section 8: minimise a_v at 50 m/s (class 5) s.t. critical speed >= 1.2 x 50 m/s.

    SLSQP over ``(voff_f, voff_r)`` in ``[0, 0.04]^2`` m, from configuration C and from
    the best feasible point of the sensitivity map.  The constraint is the stability
    margin ``-max Re(s) >= 0`` on a speed grid up to ``required_m_s`` (a smooth stand-in
    for the critical speed; the result's critical speed is checked afterwards).
    """
    num = models.wings["consistent"]
    check_u = np.linspace(1.0, required_m_s, 40)

    def objective(x: np.ndarray) -> float:
        r = batched_ride(num, SPEED_M_S, 5, settings.n_frequencies, hoff=0.1,
                         voff_f=float(x[0]), voff_r=float(x[1]))
        return float(r["a_v_m_s2"])

    def margin(x: np.ndarray) -> float:
        m = stability_margin(num, zero_tol=ZERO_TOL, u=check_u, hoff=0.1, voff_f=float(x[0]),
                             voff_r=float(x[1]))
        return float(-np.max(m))

    starts = {"configuration C": np.array([0.0, 0.005])}
    feas = sensitivity["critical_consistent"] >= required_m_s
    if feas.any():
        av = np.where(feas, sensitivity["a_v_m_s2"], np.inf)
        i = np.unravel_index(np.argmin(av), av.shape)
        starts["best feasible map point"] = np.array([sensitivity["voff_f"][i],
                                                      sensitivity["voff_r"][i]])
    say = progress or (lambda text: None)
    runs = []
    for label, x0 in starts.items():
        say(f"      SLSQP from {label}")
        res = minimize(objective, x0, method="SLSQP", bounds=[(0.0, 0.04)] * 2,
                       constraints=[{"type": "ineq", "fun": lambda x: 100.0 * margin(x)}],
                       options={"maxiter": settings.opt_maxiter, "ftol": 1e-9, "eps": 1e-5})
        nums = _linkage_numbers(num, res.x, settings)
        runs.append({"start": label, "x0": x0, "success": bool(res.success),
                     "message": str(res.message), "iterations": int(res.nit),
                     "evaluations": int(res.nfev),
                     "feasible": nums["critical_speed_m_s"] >= required_m_s - 1e-3, **nums})
    feasible = [r for r in runs if r["feasible"]]
    best = min(feasible, key=lambda r: r["a_v_m_s2"]) if feasible else None
    return {"required_m_s": required_m_s, "runs": runs, "best": best,
            "C": _linkage_numbers(num, np.array([0.0, 0.005]), settings),
            "nowings": {k: float(v) for k, v in
                        batched_ride(models.nowings["consistent"], SPEED_M_S, 5,
                                     settings.n_frequencies).items()}}


def conventions_study(models: StudyModels, masses_speeds: dict) -> dict:
    """Section 9: headline numbers in both conventions."""
    eig = {}
    for cfg in ("no wings", "C"):
        for conv in CONVENTIONS:
            num, params = models.model(cfg, conv)
            eig[(cfg, conv)] = eigenvalues_of(num, u=SPEED_M_S, **params)
    crit = {r["configuration"]: r for r in masses_speeds["critical"]}
    return {"eigenvalues": eig, "critical": {c: crit[c] for c in ("B", "C")}}


def compute_study(settings: Settings, progress: Callable[[str], None] | None = None,
                  models: StudyModels | None = None, cache: bool = True) -> StudyResults:
    """Compute every section of the study.

    Parameters
    ----------
    settings : Settings
        Grids (see :meth:`Settings.make`).
    progress : callable, optional
        Called with one line of text per step.
    models : StudyModels, optional
        Already derived models (default: derived here).
    cache : bool
        Use the disk cache of derived equations when deriving here.

    Returns
    -------
    StudyResults
    """
    say = progress or (lambda text: None)
    t0 = time.perf_counter()
    models = models or derive_models(say, cache=cache)
    res = StudyResults(settings, models, seconds={"derive": time.perf_counter() - t0})
    steps = (
        ("orientation", "wing orientation: road simulations", lambda: orientation_study(
            models, settings)),
        ("sensitivity", f"wing sensitivity: {settings.grid_n}x{settings.grid_n} map",
         lambda: sensitivity_study(models, settings, say)),
        ("frequency", "frequency responses", lambda: frequency_study(models)),
        ("wing_angles", "wing tilt angles", lambda: wing_angle_study(models, settings)),
        ("masses_speeds", "unsprung masses and speeds", lambda: masses_speeds_study(
            models, settings)),
        ("ride", "ride quality (ISO 2631-1)", lambda: ride_study(models, settings)),
        ("optimum", "optimal linkage (SLSQP)", lambda: optimal_linkage(
            models, settings, res.sensitivity, progress=say)),
        ("conventions", "both conventions", lambda: conventions_study(
            models, res.masses_speeds)),
        ("beyond", "beyond quasi-steady: lift lag, stall, damped hinge",
         lambda: beyond_quasi_steady_study(settings, cache)),
    )
    run_steps(res, steps, say)
    return res
