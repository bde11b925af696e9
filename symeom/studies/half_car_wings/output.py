"""The study's output folder: checked before computing, described by a README.txt."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

__all__ = ["MARKER", "OutputFolderError", "check_output_folder", "folder_readme"]

#: written into every finished output folder; a folder holding it may be replaced
MARKER = "symeom-study.json"
#: what an earlier version of the study wrote (a folder of only these may be replaced)
_OWN_SUFFIXES = {".html", ".png", ".csv", ".txt", ".json", ".pdf"}


class OutputFolderError(ValueError):
    """The output folder cannot be used (named, checked, before anything is computed)."""


def _is_earlier_report(folder: Path) -> bool:
    entries = list(folder.iterdir())
    if (folder / MARKER).is_file():
        return True
    return (folder / "report.html").is_file() and all(
        e.is_file() and e.suffix in _OWN_SUFFIXES for e in entries)


def check_output_folder(out: str | os.PathLike) -> Path:
    """The resolved output folder, after checking that the study may write it.

    The folder may be new (its parents are created), empty, or hold an earlier
    report of this study (then it is replaced as a whole at the end of the run).

    Raises
    ------
    OutputFolderError
        For an empty name, a file, the working folder or one above it, a
        non-empty folder that holds no earlier report, or a place that cannot
        be written (tried by creating a temporary folder beside the target).
    """
    if out is None or not str(out).strip():
        raise OutputFolderError("--out is empty: name the folder for the report (e.g. "
                                "--out report)")
    target = Path(out).expanduser().absolute()
    target = Path(os.path.normpath(target))
    if target.exists() and not target.is_dir():
        raise OutputFolderError(f"{out} is a file, not a folder: name a new folder for "
                                "the report")
    cwd = Path.cwd().resolve()
    real = target.resolve()
    if real == cwd or real in cwd.parents or real.parent == real:
        raise OutputFolderError(f"{out} is the working folder or one above it: name a new "
                                "folder for the report (e.g. --out report)")
    if target.is_dir() and any(target.iterdir()) and not _is_earlier_report(target):
        raise OutputFolderError(f"{out} is not empty and holds no earlier report of this "
                                f"study (no {MARKER}): name a new or empty folder")
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        probe = tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.check-")
        os.rmdir(probe)
    except OSError as e:
        raise OutputFolderError(f"cannot write the report to {out}: "
                                f"{e.strerror or e}") from None
    if target.is_dir() and not os.access(target, os.W_OK | os.X_OK):
        raise OutputFolderError(f"cannot replace {out}: no permission to remove its files")
    return target


def folder_readme(res: Any, headlines: list[str]) -> str:
    """``README.txt`` of the output folder: what each file holds and how to read it."""
    mode = "quick run, coarse grids" if res.settings.quick else "full run"
    lines = [
        "Half car with linkage-tilted wings: the thesis Chapter 5 study",
        f"Written by `symeom study half-car-wings` ({mode}).",
        "",
        "Headline numbers:",
        *[f"  - {h}" for h in headlines],
        "",
        "Files:",
        "  report.html     the report (self-contained: figures, equations, font embedded)",
        "  *.png           the report's figures",
        "  *.csv           the numbers behind the tables and figures, SI units, one row per",
        "                  point; column names end in their unit (_m, _rad, _m_s, _hz, _db)",
        "",
        "Special values in the CSV files:",
        "  inf  in critical_speed* and critical_* columns: no critical speed, the model is",
        "       stable over the whole speed range searched (1-100 m/s; 1-150 m/s for the",
        "       optimal linkage)",
        "  nan  in ride columns (bounce_rms_m, pitch_rms_rad, a_*): not computed, because",
        "       the model is unstable at that point (a random-road RMS does not exist)",
        "  True/False in stable*/feasible/success columns",
        "",
        "symeom-study.json marks this folder as a study output: a later run with the same",
        "--out replaces the whole folder (files added here by hand are removed then).",
    ]
    return "\n".join(lines) + "\n"
