"""The study's models and settings: configurations A-J, grids, derivation.

The two models (half car with and without wings, thesis Chapter 5) are derived
once per convention with the swept quantities symbolic (``u, hoff, voff_f,
voff_r, muf, mur``) and compiled; everything after that is array evaluation.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ... import catalog
from ...symbolic import Equations

__all__ = ["CONFIGURATIONS", "CONVENTIONS", "PITCH_FACTOR_M_RAD", "Settings", "StudyModels",
           "derive_models"]

CONVENTIONS = ("consistent", "eom")
#: swept quantities kept symbolic in the wing model
SYMBOLS = ("u", "hoff", "voff_f", "voff_r", "muf", "mur")
#: ISO 2631-1 multiplying factor for pitch on a seat surface (comfort) [m/rad]
PITCH_FACTOR_M_RAD = 0.4
WHEELBASE_M = 1.189 + 1.696
SPEED_M_S = 50.0
ZERO_TOL = 1e-8


def _configurations() -> dict[str, dict[str, float] | None]:
    out: dict[str, dict[str, float] | None] = {"no wings": None}
    for name, values in catalog.presets("half_car_wings").items():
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
        ``(model, convention)`` -> :class:`~symeom.symbolic.equations.Equations`.
    system : System
        Configuration C, all numbers (for the drawing and the item table).
    seconds : dict
        Derivation (or cache load) and compile times [s].
    cached : dict
        ``"wings, consistent"`` ... -> True where the equations came from the disk cache.
    """

    wings: dict[str, Any]
    nowings: dict[str, Any]
    equations: dict[tuple[str, str], Equations]
    system: Any
    seconds: dict[str, float]
    cached: dict[str, bool] = field(default_factory=dict)

    def model(self, config: str, convention: str = "consistent") -> tuple[Any, dict[str, float]]:
        """Compiled model and parameter values of a configuration label."""
        values = CONFIGURATIONS[config]
        if values is None:
            return self.nowings[convention], {}
        return self.wings[convention], dict(values)


def derive_models(progress: Callable[[str], None] | None = None,
                  conventions: Iterable[str] = CONVENTIONS, cache: bool = True) -> StudyModels:
    """Derive and compile the half car with and without wings in both conventions.

    Parameters
    ----------
    progress : callable, optional
        Called with a short text per step.
    conventions : iterable of str
        Conventions to derive (the full study needs both).
    cache : bool
        Take the equations from the disk cache (:mod:`symeom.cache`) when it holds
        them, and store them there otherwise.

    Returns
    -------
    StudyModels
    """
    from ...cache import EquationCache, default_cache

    store = default_cache() if cache else EquationCache(enabled=False)
    half_car = catalog.load_model("half_car")
    half_car_wings = catalog.load_model("half_car_wings")
    say = progress or (lambda text: None)
    wings: dict[str, Any] = {}
    nowings: dict[str, Any] = {}
    equations: dict[Any, Any] = {}
    seconds: dict[Any, Any] = {}
    cached: dict[Any, Any] = {}
    for conv in conventions:
        for key, fn, system in (
                ("wings", half_car_wings, half_car_wings(symbolic=SYMBOLS, mbc=5)),
                ("no wings", half_car, half_car(symbolic=("u",)))):
            t0 = time.perf_counter()
            eqs = store.derive(system, convention=conv, source=fn)
            t1 = time.perf_counter()
            num = eqs.compile()
            seconds[f"{key}, {conv}"] = time.perf_counter() - t0
            cached[f"{key}, {conv}"] = store.last == "hit"
            how = (f"loaded {key} ({conv} convention) from the cache in {t1 - t0:.1f} s "
                   f"(derived in {eqs.derivation_seconds:.1f} s when stored)"
                   if store.last == "hit" else
                   f"derived {key} ({conv} convention) in {t1 - t0:.1f} s")
            say(f"{how}, compiled in {time.perf_counter() - t1:.1f} s")
            equations[(key, conv)] = eqs
            (wings if key == "wings" else nowings)[conv] = num
    return StudyModels(wings, nowings, equations, half_car_wings(preset="C", symbolic=()),
                       seconds, cached)
