"""``symeom.report`` and ``symeom report``: compute a model report, write its folder."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ...errors import ModelError
from ..output import InterruptGuard, OutputFolderError, check_output_folder, write_csv_rows
from ..runner import publish_folder
from .compute import ModelReport, compute_report

if TYPE_CHECKING:
    from ...symbolic.reduction import CoordinateSpec

__all__ = ["MARKER", "OutputFolderError", "default_sweep", "report"]

MARKER = "symeom-report.json"
#: the EoM examples' sweeps: the range of the values eom_pkg's examples are run at
EOM_SWEEPS = {
    "bicycle_rider": (0.0, 10.0), "bmd_bike_trailer": (0.0, 10.0), "ex_14": (0.0, 10.0),
    "ex_15": (0.0, 10.0), "bounce_pitch": (0.0, 30.0), "half_car": (0.0, 30.0),
    "shimmy": (0.1, 0.9), "yaw_plane": (5.0, 40.0), "truck_trailer": (5.0, 40.0),
    "genta_bike": (1.0, 40.0), "disk": (0.1, 5.0), "wing": (1.0, 40.0),
}
POINTS = (41, 201)  # (quick, full) sweep points


def default_sweep(module: Any, quick: bool = False) -> tuple[str | None, np.ndarray | None]:
    """The model's ``ARGUMENT`` and its range (None when it has none or it is not numeric)."""
    name = getattr(module, "ARGUMENT", None)
    if not name:
        return None, None
    params = {p.name: p for p in getattr(module, "PARAMETERS", ())}
    leaf = module.__name__.rpartition(".")[2]
    n = POINTS[0] if quick else POINTS[1]
    if leaf in EOM_SWEEPS:
        lo, hi = EOM_SWEEPS[leaf]
    elif name in params and float(params[name].default) > 0:
        d = float(params[name].default)
        lo, hi = d / 10, 2 * d
    else:
        return None, None
    return name, np.linspace(lo, hi, n)


def report(system_or_equations: Any, sweep: dict | None = None, out: str | Path | None = None,
           point: dict | None = None, convention: str = "consistent", quick: bool = False,
           coordinates: Sequence[CoordinateSpec] | None = None, progress: bool = False,
           label: str | None = None, compiled: Any = None) -> ModelReport:
    """A report of a model: modes, sweep and crossings, rotation centres, responses.

    Parameters
    ----------
    system_or_equations : System or Equations
        A System is derived (``convention``) with its own symbols; a swept
        quantity must be a symbol of it (build it with ``symbolic=(name,)``).
    sweep : dict, optional
        ``{name: values}``: one swept parameter and its grid (ascending). Default:
        one point.
    out : path, optional
        Folder to write (``report.html``, a CSV per table, a PNG per figure,
        ``README.txt``); checked before any work, written all at once, never
        replacing a folder that holds no earlier report. ``None``: write nothing.
    point : dict, optional
        Parameter values of the reported point (others at their defaults).
    convention : {"consistent", "eom"}
    quick : bool
        Coarse grids.
    coordinates : list, optional
        The coordinate specs the equations were derived with (for the rotation
        centres of models in chosen coordinates).
    progress : bool
        Print one line per step.
    label : str, optional
        The page title (default: the model name).
    compiled : compiled model, optional
        ``equations.compile()`` when already at hand (compiled here otherwise).

    Returns
    -------
    ModelReport
        Every table in :attr:`ModelReport.tables`.

    Raises
    ------
    ModelError, OutputFolderError
        For a bad model, a sweep over something that is not a parameter, or an
        output folder that cannot be used.
    """
    from ...symbolic import Equations, System, derive

    target = check_output_folder(out, MARKER, legacy=False, what="symeom report") \
        if out is not None else None
    t0 = time.perf_counter()

    def say(text: str) -> None:
        if progress:
            print(f"  {time.perf_counter() - t0:5.1f} s  {text}", flush=True)

    if isinstance(system_or_equations, System):
        say("deriving the equations")
        eqs = derive(system_or_equations, convention=convention, coordinates=coordinates)
    elif isinstance(system_or_equations, Equations):
        eqs = system_or_equations
    else:
        raise ModelError(None, f"report needs a System or Equations, got "
                               f"{type(system_or_equations).__name__}")
    sweep = dict(sweep or {})
    if len(sweep) > 1:
        raise ModelError(None, f"report sweeps one quantity; got {', '.join(sweep)}")
    name, values = (next(iter(sweep.items())) if sweep else (None, None))
    names = {p.name for p in eqs.parameters if p.symbol in eqs.free_symbols}
    if name is not None:
        if name not in names:
            raise ModelError(None, f"cannot sweep '{name}': it is not a symbol of "
                                   f"{eqs.name} (symbols: {', '.join(sorted(names)) or 'none'};"
                                   f" build the model with symbolic=('{name}',))")
        values = np.asarray(values, dtype=float).ravel()
        if values.size < 2 or not np.all(np.isfinite(values)) or np.any(np.diff(values) <= 0):
            raise ModelError(None, f"the sweep of '{name}' needs at least two finite "
                                   "ascending values")
    pt = dict(point or {})
    unknown = sorted(set(pt) - {p.name for p in eqs.parameters})
    if unknown:
        raise ModelError(None, f"unknown parameter(s) {', '.join(unknown)} for {eqs.name}")
    res = compute_report(eqs, pt, name, values if name else [], coordinates, quick, say,
                         compiled=compiled)
    res.seconds = time.perf_counter() - t0
    if target is not None:
        write_report(res, target, label or eqs.name, say)
        res.seconds = time.perf_counter() - t0
    return res


def write_report(res: ModelReport, target: Path, label: str,
                 say: Callable[[str], None] = lambda text: None) -> Path:
    """Write the report folder (atomic; see :mod:`symeom.studies.output`)."""
    from .page import render_page

    def fill(tmp: Path, guard: InterruptGuard) -> tuple[dict[str, Any], None]:
        say("writing the tables, figures and report.html")
        tables = res.tables
        for name, (header, rows) in tables.items():
            write_csv_rows(tmp / f"{name}.csv", header, rows)
            guard.check()
        page = render_page(res, tmp, label)
        page.write(tmp / "report.html")
        (tmp / "README.txt").write_text(_readme(res, label, tables), encoding="utf-8")
        return {"report": label, "quick": res.quick, "seconds": round(res.seconds, 2)}, None

    publish_folder(target, fill, MARKER)
    return target / "report.html"


def _readme(res: ModelReport, label: str, tables: dict) -> str:
    lines = [f"symeom report: {label}", "",
             "report.html   the report (self-contained: figures, equations, font, animation)",
             "*.png         its figures", "*.csv         one file per table, SI units:"]
    lines += [f"  {name}.csv" for name in tables]
    lines += ["", "Crossings found:"]
    lines += [f"  {c.parameter} = {c.value:.8g}: {c.direction} ({c.kind})"
              for c in res.crossings] or ["  none"]
    lines += ["", f"{MARKER} marks this folder as a report: a later run with the same --out",
              "replaces the whole folder (files added by hand are removed then)."]
    return "\n".join(lines) + "\n"
