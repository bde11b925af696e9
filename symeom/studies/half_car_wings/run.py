"""Run the study: compute, write the CSV files and the report into a folder.

The output folder is written all at once: everything goes into a temporary
folder beside it, which replaces the target only when the report is complete,
so an interrupted or failed run leaves the target as it was.  The target is
checked before anything is computed.  The skeleton is shared with the other
studies (:mod:`symeom.studies.runner`); this module holds the study's CSV rows.
"""

from __future__ import annotations

from pathlib import Path

from ..output import InterruptGuard
from ..runner import StudyRun, run_into_folder, write_csv
from .compute import StudyResults, compute_study
from .configuration import Settings
from .output import MARKER, OutputFolderError, check_output_folder, folder_readme

__all__ = ["OutputFolderError", "StudyRun", "run_study", "study_run", "write_csv", "write_csvs"]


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
        "beyond_quasi_steady.csv": res.beyond["rows"],
        "beyond_quasi_steady_critical.csv": [{"model": k, "critical_speed_m_s": v}
                                             for k, v in res.beyond["critical"].items()],
    }
    return [write_csv(out / name, rows) for name, rows in files.items()]


_InterruptGuard = InterruptGuard


def study_run(out: str | Path, quick: bool = False, progress: bool = True,
              cache: bool = True) -> StudyRun:
    """Run the study into the folder ``out`` (see :func:`run_study`); details of the run."""
    from .sections import headlines, render_study

    target = check_output_folder(out)
    return run_into_folder(
        target, "half-car-wings", "[1/10] deriving the models", quick, progress,
        lambda say: compute_study(Settings.make(quick), say, cache=cache),
        lambda res, tmp: write_csvs(res, tmp), render_study, headlines,
        lambda res, lines: folder_readme(res, lines), MARKER)


def run_study(out: str | Path, quick: bool = False, progress: bool = True,
              cache: bool = True) -> Path:
    """Run the study and write ``report.html``, figures (PNG) and CSV files into ``out``.

    Parameters
    ----------
    out : path
        Output folder: created (with its parents), or replaced as a whole if it
        holds an earlier report of this study; any other non-empty folder or a
        file is refused before anything is computed (:class:`OutputFolderError`).
        The folder is written all at once: an interrupted run leaves it unchanged.
    quick : bool
        Coarser grids (about half the time of a full run).
    progress : bool
        Print one line per step.
    cache : bool
        Use the disk cache of derived equations (:mod:`symeom.cache`).

    Returns
    -------
    Path
        The report file.
    """
    return study_run(out, quick, progress, cache).path
