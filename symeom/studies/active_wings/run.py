"""Run the active-wing study into a folder (written all at once, as the wing study's)."""

from __future__ import annotations

from pathlib import Path

from ..half_car_wings.output import MARKER, check_output_folder
from ..runner import StudyRun, run_into_folder, write_csv
from .compute import ActiveResults, compute_study
from .design import Settings

__all__ = ["run_study", "study_run", "write_csvs"]


def write_csvs(res: ActiveResults, out: Path) -> list[Path]:
    """The study's CSV files."""
    s = res.stability
    stab = [{"speed_m_s": float(u), **{f"max_real_{k}".replace(" ", "_").replace(",", "")
                                       .replace("/", ""): float(v[i])
                                       for k, v in s["max_real"].items()}}
            for i, u in enumerate(s["speeds_m_s"])]
    v = res.vehicles
    files = {"ride_limited.csv": res.ride, "ride_linear.csv": res.linear_ride,
             "stability.csv": stab}
    if v:
        files.update({"trailer_fin.csv": v["trailer"]["rows"],
                      "full_car_two_track.csv": v["full_car"]["rows"],
                      "yaw_plane_downforce.csv": v["yaw_plane"]["rows"]})
    return [write_csv(out / name, rows) for name, rows in files.items()]


def _readme(res: ActiveResults, lines: list[str]) -> str:
    return ("Actively tilted wings on the half car (symeom study active-wings)\n\n"
            "Headline numbers:\n" + "".join(f"  - {h}\n" for h in lines) +
            "\nFiles: report.html (self-contained), *.png (its figures), *.csv (SI "
            "units; nan = unstable there, not computed).\n")


def study_run(out: str | Path, quick: bool = False, progress: bool = True,
              cache: bool = True) -> StudyRun:
    """Run the study into the folder ``out``; the report, headlines and results."""
    from .report import headlines, render_study

    target = check_output_folder(out)
    return run_into_folder(
        target, "active-wings", "[1/8] deriving the three cars", quick, progress,
        lambda say: compute_study(Settings.make(quick), say, cache=cache), write_csvs,
        render_study, headlines, _readme, MARKER)


def run_study(out: str | Path, quick: bool = False, progress: bool = True,
              cache: bool = True) -> Path:
    """Run the study; the path of ``report.html`` (see :func:`study_run`)."""
    return study_run(out, quick, progress, cache).path
