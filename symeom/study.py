"""The half car with wings study (thesis Chapter 5), written to a folder.

:func:`run_study` derives the models once, compiles them and computes the
study's numbers; the report module turns them into ``report.html``.
"""

from __future__ import annotations

import csv
import html
from pathlib import Path

from .analysis import critical_speed, modal_table
from .derivation import derive

CONVENTIONS = ("eom", "consistent")


def _models():
    from models.half_car import half_car
    from models.half_car_wings import half_car_wings

    yield "no wings", half_car()
    for preset in ("A", "B", "C"):
        yield f"configuration {preset}", half_car_wings(preset=preset)


def run_study(out: str | Path, quick: bool = False, progress: bool = True) -> Path:
    """Run the study and write ``report.html`` (and CSV files) into ``out``.

    Parameters
    ----------
    out : path
        Output folder (created).
    quick : bool
        Coarser grids, for tests.
    progress : bool
        Print progress lines.

    Returns
    -------
    Path
        The report file.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    sections = []
    rows = []
    for label, system in _models():
        for conv in CONVENTIONS:
            if progress:
                print(f"  {label}, {conv} convention ...", flush=True)
            num = derive(system, convention=conv).compile()
            table = modal_table(num, u=50.0)
            crit = critical_speed(num, low=1.0, high=100.0, n=50 if quick else 200)
            speed = crit.speed_m_s
            rows.append((label, conv, speed))
            sections.append(f"<h3>{html.escape(label)} ({conv} convention), u = 50 m/s</h3>"
                            f"<pre>{html.escape(repr(table))}</pre>"
                            f"<p>Critical speed: {speed:.3f} m/s</p>")
    with open(out / "critical_speeds.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["model", "convention", "critical_speed_m_s"])
        w.writerows(rows)
    page = ("<!DOCTYPE html><html><head><meta charset='utf-8'><title>Half car with wings"
            "</title></head><body><h1>Half car with wings</h1>" + "".join(sections)
            + "</body></html>")
    path = out / "report.html"
    path.write_text(page)
    return path
