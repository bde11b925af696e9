"""Run the study: compute, write the CSV files and the report into a folder."""

from __future__ import annotations

import csv
import time
from pathlib import Path

from .compute import StudyResults, compute_study
from .configuration import Settings

__all__ = ["run_study", "write_csvs"]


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
    from .sections import render_study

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
