"""The half car with wings study (thesis Chapter 5), computed and written to a folder.

:func:`run_study` derives the two models (half car with and without wings) once per
convention, with the swept quantities symbolic (``u, hoff, voff_f, voff_r, muf, mur``),
compiles them, evaluates every section numerically with arrays, writes CSV files and
renders ``report.html`` with :mod:`symeom.report` (figures from :mod:`symeom.drawing`).

Compute functions return plain dataclasses and dictionaries and never plot or print;
progress lines come from :func:`run_study` only.
"""

from __future__ import annotations

import csv
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import minimize

from .analysis import (
    frequency_response,
    iso2631_weighting,
    random_road,
    road_inputs,
    road_psd_time,
    simulate,
    stability_margin,
    wheelbase_filter,
)
from .derivation import derive
from .equations import Equations

__all__ = [
    "CONFIGURATIONS",
    "CONVENTIONS",
    "PITCH_FACTOR_M_RAD",
    "Settings",
    "StudyModels",
    "StudyResults",
    "batched_ride",
    "compute_study",
    "critical_speeds",
    "derive_models",
    "run_study",
]

CONVENTIONS = ("consistent", "eom")
#: swept quantities kept symbolic in the wing model
SYMBOLS = ("u", "hoff", "voff_f", "voff_r", "muf", "mur")
#: ISO 2631-1 multiplying factor for pitch on a seat surface (comfort) [m/rad]
PITCH_FACTOR_M_RAD = 0.4
WHEELBASE_M = 1.189 + 1.696
SPEED_M_S = 50.0
ZERO_TOL = 1e-8


def _configurations() -> dict[str, dict[str, float] | None]:
    from symeom.models.half_car_wings import PRESETS

    out: dict[str, dict[str, float] | None] = {"no wings": None}
    for name, values in PRESETS.items():
        out[name] = {k: float(v) for k, v in values.items() if k != "mbc"}
    return out


#: label -> wing parameters (``None``: the half car without wings); all with mbc = 5 kg
CONFIGURATIONS = _configurations()


@dataclass(frozen=True)
class Settings:
    """Grids and resolutions of one study run.

    Attributes
    ----------
    quick : bool
        Coarse grids (the ``--quick`` run).
    grid_n : int
        Points per axis of the (voff_f, voff_r) map.
    voff_max_m : float
        Upper end of both map axes [m].
    speeds_m_s : ndarray
        Speed grid of the critical-speed search [m/s].
    dt_s, duration_s : float
        Time step and length of the road simulations [s].
    n_frequencies : int
        Integration points of the frequency-domain RMS values.
    seed : int
        Seed of the ISO 8608 road phases.
    opt_maxiter : int
        Iteration limit of each SLSQP run.
    """

    quick: bool = False
    grid_n: int = 25
    voff_max_m: float = 0.03
    speeds_m_s: np.ndarray = field(default_factory=lambda: np.linspace(1.0, 100.0, 199))
    dt_s: float = 0.001
    duration_s: float = 20.0
    n_frequencies: int = 4000
    seed: int = 2019
    opt_maxiter: int = 60

    @classmethod
    def make(cls, quick: bool) -> Settings:
        """Settings of a full (``quick=False``) or quick run."""
        if quick:
            return cls(True, 9, 0.03, np.linspace(1.0, 100.0, 67), 0.002, 20.0, 1500, 2019, 25)
        return cls()


@dataclass
class StudyModels:
    """The derived and compiled models of the study.

    Attributes
    ----------
    wings, nowings : dict
        Convention -> compiled model (wings: parameters ``u, muf, mur, hoff, voff_f, voff_r``;
        no wings: ``u``).
    equations : dict
        ``(model, convention)`` -> :class:`~symeom.equations.Equations`.
    system : System
        Configuration C, all numbers (for the drawing and the item table).
    seconds : dict
        Derivation and compile times [s].
    """

    wings: dict[str, Any]
    nowings: dict[str, Any]
    equations: dict[tuple[str, str], Equations]
    system: Any
    seconds: dict[str, float]

    def model(self, config: str, convention: str = "consistent") -> tuple[Any, dict[str, float]]:
        """Compiled model and parameter values of a configuration label."""
        values = CONFIGURATIONS[config]
        if values is None:
            return self.nowings[convention], {}
        return self.wings[convention], dict(values)


def derive_models(progress: Callable[[str], None] | None = None,
                  conventions: Iterable[str] = CONVENTIONS) -> StudyModels:
    """Derive and compile the half car with and without wings in both conventions.

    Parameters
    ----------
    progress : callable, optional
        Called with a short text per step.
    conventions : iterable of str
        Conventions to derive (the full study needs both).

    Returns
    -------
    StudyModels
    """
    from symeom.models.half_car import half_car
    from symeom.models.half_car_wings import half_car_wings

    say = progress or (lambda text: None)
    wings, nowings, equations, seconds = {}, {}, {}, {}
    for conv in conventions:
        for key, system in (("wings", half_car_wings(symbolic=SYMBOLS, mbc=5)),
                            ("no wings", half_car(symbolic=("u",)))):
            t0 = time.perf_counter()
            eqs = derive(system, convention=conv)
            t1 = time.perf_counter()
            num = eqs.compile()
            seconds[f"{key}, {conv}"] = time.perf_counter() - t0
            say(f"derived {key} ({conv} convention) in {t1 - t0:.1f} s, "
                f"compiled in {time.perf_counter() - t1:.1f} s")
            equations[(key, conv)] = eqs
            (wings if key == "wings" else nowings)[conv] = num
    return StudyModels(wings, nowings, equations, half_car_wings(preset="C", symbolic=()),
                       seconds)


# --------------------------------------------------------------------------- numerics
def critical_speeds(num: Any, speeds_m_s: np.ndarray, iterations: int = 40,
                    **params: Any) -> np.ndarray:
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
    **params
        Other parameters; arrays broadcast to the grid shape ``S``.

    Returns
    -------
    ndarray, shape S
        Critical speed [m/s]; ``inf`` when stable over the whole grid, ``speeds_m_s[0]``
        when already unstable there.
    """
    arrays = {k: np.asarray(v, dtype=float) for k, v in params.items()}
    shape = np.broadcast_shapes(*(a.shape for a in arrays.values())) if arrays else ()
    flat = {k: np.broadcast_to(a, shape).ravel() for k, a in arrays.items()}
    npts = int(np.prod(shape)) if shape else 1
    flat = {k: (v if v.size else np.zeros(npts)) for k, v in flat.items()}
    s = np.asarray(speeds_m_s, dtype=float)
    margin = stability_margin(num, ZERO_TOL, u=s[:, None],
                              **{k: v[None, :] for k, v in flat.items()})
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
            bad = np.broadcast_to(stability_margin(num, ZERO_TOL, u=mid, **sub), mid.shape) > 0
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


def _interpolated_road(road_class: int, seed: int, length_m: float = 1000.0):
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


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


def _eig(num: Any, **params: Any) -> np.ndarray:
    return np.asarray(num.eigenvalues(**params))


# --------------------------------------------------------------------------- sections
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
                         "bounce_rms_m": _rms(sim["bounce_m"]),
                         "bounce_peak_m": float(np.max(np.abs(sim["bounce_m"]))),
                         "pitch_rms_rad": _rms(sim["pitch_rad"]),
                         "pitch_peak_rad": float(np.max(np.abs(sim["pitch_rad"])))})
    return {"simulations": sims, "rows": rows}


def sensitivity_study(models: StudyModels, settings: Settings) -> dict:
    """Section 3: critical speed and ride maps over (voff_f, voff_r), hoff = 0.1 m."""
    v = np.linspace(0.0, settings.voff_max_m, settings.grid_n)
    vf, vr = np.meshgrid(v, v, indexing="ij")
    out: dict[str, Any] = {"voff_m": v, "voff_f": vf, "voff_r": vr}
    for conv in models.wings:
        out[f"critical_{conv}"] = critical_speeds(models.wings[conv], settings.speeds_m_s,
                                                  hoff=0.1, voff_f=vf, voff_r=vr)
    num = models.wings["consistent"]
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
                             "rms_deg": _rms(x), "peak_deg": float(np.max(np.abs(x))),
                             "fraction_beyond_stall": float(np.mean(np.abs(x) > stall_deg))})
    return {"simulations": sims, "rows": rows, "stall_deg": stall_deg}


def masses_speeds_study(models: StudyModels, settings: Settings) -> dict:
    """Section 6: modal tables of C, G-J at 50 m/s, root loci over 10-70 m/s, speed effect."""
    tables = {}
    for cfg in ("no wings", "C", "G", "H", "I", "J"):
        num, params = models.model(cfg)
        tables[cfg] = _eig(num, u=SPEED_M_S, **params)
    u = np.linspace(10.0, 70.0, 61 if settings.quick else 241)
    loci = {}
    for cfg in ("no wings", "C"):
        num, params = models.model(cfg)
        loci[cfg] = _eig(num, u=u, **params)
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
            stable = float(stability_margin(num, ZERO_TOL, u=speed, **params)) < 0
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
            stable = float(stability_margin(num, ZERO_TOL, u=SPEED_M_S, **params)) < 0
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
                    required_m_s: float = 1.2 * SPEED_M_S) -> dict:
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
        m = stability_margin(num, ZERO_TOL, u=check_u, hoff=0.1, voff_f=float(x[0]),
                             voff_r=float(x[1]))
        return float(-np.max(m))

    starts = {"configuration C": np.array([0.0, 0.005])}
    feas = sensitivity["critical_consistent"] >= required_m_s
    if feas.any():
        av = np.where(feas, sensitivity["a_v_m_s2"], np.inf)
        i = np.unravel_index(np.argmin(av), av.shape)
        starts["best feasible map point"] = np.array([sensitivity["voff_f"][i],
                                                      sensitivity["voff_r"][i]])
    runs = []
    for label, x0 in starts.items():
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
            eig[(cfg, conv)] = _eig(num, u=SPEED_M_S, **params)
    crit = {r["configuration"]: r for r in masses_speeds["critical"]}
    return {"eigenvalues": eig, "critical": {c: crit[c] for c in ("B", "C")}}


def compute_study(settings: Settings, progress: Callable[[str], None] | None = None,
                  models: StudyModels | None = None) -> StudyResults:
    """Compute every section of the study.

    Parameters
    ----------
    settings : Settings
        Grids (see :meth:`Settings.make`).
    progress : callable, optional
        Called with one line of text per step.
    models : StudyModels, optional
        Already derived models (default: derived here).

    Returns
    -------
    StudyResults
    """
    say = progress or (lambda text: None)
    t0 = time.perf_counter()
    models = models or derive_models(say)
    res = StudyResults(settings, models, seconds={"derive": time.perf_counter() - t0})
    steps = (
        ("orientation", "wing orientation: road simulations", lambda: orientation_study(
            models, settings)),
        ("sensitivity", f"wing sensitivity: {settings.grid_n}x{settings.grid_n} map",
         lambda: sensitivity_study(models, settings)),
        ("frequency", "frequency responses", lambda: frequency_study(models)),
        ("wing_angles", "wing tilt angles", lambda: wing_angle_study(models, settings)),
        ("masses_speeds", "unsprung masses and speeds", lambda: masses_speeds_study(
            models, settings)),
        ("ride", "ride quality (ISO 2631-1)", lambda: ride_study(models, settings)),
        ("optimum", "optimal linkage (SLSQP)", lambda: optimal_linkage(
            models, settings, res.sensitivity)),
        ("conventions", "both conventions", lambda: conventions_study(
            models, res.masses_speeds)),
    )
    for i, (attr, text, fn) in enumerate(steps, start=2):
        t = time.perf_counter()
        setattr(res, attr, fn())
        res.seconds[attr] = time.perf_counter() - t
        say(f"[{i}/9] {text}: {res.seconds[attr]:.1f} s")
    return res


# --------------------------------------------------------------------------- output
def write_csv(path: Path, rows: list[dict]) -> Path:
    """Write a list of dicts (same keys) as CSV; floats with 8 significant digits."""
    keys = list(rows[0]) if rows else []
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        for r in rows:
            w.writerow([f"{r[k]:.8g}" if isinstance(r[k], float) else r[k] for k in keys])
    return path


def _eig_rows(eigs: dict) -> list[dict]:
    return [{"model": k[0] if isinstance(k, tuple) else k,
             "convention": k[1] if isinstance(k, tuple) else "consistent",
             "real_rad_s": float(s.real), "imag_rad_s": float(s.imag)}
            for k, vals in eigs.items() for s in vals]


def write_csvs(res: StudyResults, out: Path) -> list[Path]:
    """All CSV files of the study into ``out``."""
    sens = res.sensitivity
    grid = [{"voff_f_m": float(sens["voff_f"][i, j]), "voff_r_m": float(sens["voff_r"][i, j]),
             **{k: float(sens[k][i, j]) for k in ("critical_consistent", "critical_eom",
                                                   "bounce_rms_m", "pitch_rms_rad",
                                                   "a_v_m_s2")}}
            for i in range(sens["voff_f"].shape[0]) for j in range(sens["voff_f"].shape[1])]
    sim = res.orientation["simulations"]
    step = max(1, int(round(0.01 / res.settings.dt_s)))
    time_rows = [{"t_s": float(sim["no wings"]["t_s"][k]),
                  **{f"{key}_{c}".replace(" ", "_"): float(sim[c][key][k])
                     for c in sim for key in ("bounce_m", "pitch_rad")}}
                 for k in range(0, sim["no wings"]["t_s"].size, step)]
    fr = res.frequency
    fr_rows = [{"frequency_hz": float(f), **{f"{o}_db_{u}m_s_{c}".replace(" ", "_"):
                                            float(fr["curves"][(u, c)][io, k])
                                            for u in fr["speeds"] for c in ("no wings", "C")
                                            for io, o in enumerate(("bounce", "pitch"))}}
               for k, f in enumerate(fr["frequency_hz"])]
    opt = res.optimum
    opt_rows = [{"case": "configuration C", **opt["C"]}] + [
        {"case": f"SLSQP from {r['start']}",
         **{k: v for k, v in r.items() if k not in ("start", "x0", "message")}}
        for r in opt["runs"]]
    opt_rows = [{k: r.get(k, "") for k in opt_rows[-1]} for r in opt_rows]
    files = {
        "orientation_rms.csv": res.orientation["rows"],
        "orientation_time.csv": time_rows,
        "sensitivity_map.csv": grid,
        "frequency_response.csv": fr_rows,
        "frequency_bands.csv": fr["bands"],
        "wing_angles.csv": res.wing_angles["rows"],
        "eigenvalues_50ms.csv": _eig_rows(res.masses_speeds["eigenvalues"]),
        "critical_speeds.csv": res.masses_speeds["critical"],
        "speed_effect.csv": res.masses_speeds["speed_rows"],
        "ride_quality.csv": res.ride["rows"],
        "optimal_linkage.csv": opt_rows,
        "conventions_eigenvalues.csv": _eig_rows(res.conventions["eigenvalues"]),
    }
    return [write_csv(out / name, rows) for name, rows in files.items()]


def run_study(out: str | Path, quick: bool = False, progress: bool = True) -> Path:
    """Run the study and write ``report.html``, figures (PNG) and CSV files into ``out``.

    Parameters
    ----------
    out : path
        Output folder (created).
    quick : bool
        Coarser grids (under a minute on two cores).
    progress : bool
        Print one line per step.

    Returns
    -------
    Path
        The report file.
    """
    from .report import render_study

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()

    def say(text: str) -> None:
        if progress:
            print(f"  {time.perf_counter() - t0:5.1f} s  {text}", flush=True)

    say(f"[1/9] deriving the models ({'quick' if quick else 'full'} run)")
    res = compute_study(Settings.make(quick), say)
    write_csvs(res, out)
    say("writing figures and report.html")
    path = render_study(res, out)
    say(f"done in {time.perf_counter() - t0:.1f} s")
    return path
