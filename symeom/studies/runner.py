"""The skeleton the studies share: timed steps, CSV rows, a run written all at once.

A study (``symeom study half-car-wings``, ``symeom study active-wings``) is

1. its output folder checked before anything is computed
   (:func:`symeom.studies.output.check_output_folder`);
2. its numbers computed in timed steps, one progress line each (:func:`run_steps`);
3. its CSV files, figures, ``report.html``, ``README.txt`` and marker file written
   into a hidden folder beside the target that replaces it only when complete
   (:func:`run_into_folder`, with :class:`~symeom.studies.output.PartialFolder`
   and :class:`~symeom.studies.output.InterruptGuard`: Ctrl-C or a failure leaves
   the target as it was).

Each study supplies only its own parts: what it computes, its CSV rows, its
report pages and its headline numbers.
"""

from __future__ import annotations

import csv
import json
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

from .output import InterruptGuard, PartialFolder

__all__ = ["StudyRun", "publish_folder", "run_into_folder", "run_steps", "symeom_version",
           "write_csv"]

T = TypeVar("T")

#: A progress callback: one line of text per step.
Say = Callable[[str], None]


def write_csv(path: Path, rows: list[dict]) -> Path:
    """Write a list of dicts (same keys) as CSV; floats with 8 significant digits.

    ``inf`` and ``nan`` are written as such (see the folder's ``README.txt``).
    """
    keys = list(rows[0]) if rows else []
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        for r in rows:
            w.writerow([f"{r[k]:.8g}" if isinstance(r[k], float) else r[k] for k in keys])
    return path


def symeom_version() -> str:
    """The running symeom's version (written into every output folder's marker)."""
    return sys.modules["symeom"].__version__


def run_steps(res: Any, steps: Sequence[tuple[str, str, Callable[[], Any]]], say: Say,
              first: int = 2) -> None:
    """Run a study's steps in order, timed, one progress line each.

    Parameters
    ----------
    res : object
        The study's results; a step's return value, unless None, becomes the
        attribute of its key, and its wall time ``res.seconds[key]`` [s].
    steps : sequence of (key, text, callable)
    say : callable
        Progress: ``"[i/n] text: 1.2 s"``, numbered from ``first`` (step 1 is the
        derivation before them) to ``n = first - 1 + len(steps)``.
    """
    total = first - 1 + len(steps)
    for i, (key, text, fn) in enumerate(steps, start=first):
        t = time.perf_counter()
        value = fn()
        if value is not None:
            setattr(res, key, value)
        res.seconds[key] = time.perf_counter() - t
        say(f"[{i}/{total}] {text}: {res.seconds[key]:.1f} s")


@dataclass
class StudyRun:
    """What a run produced.

    Attributes
    ----------
    path : Path
        The report file (``out/report.html``).
    seconds : float
        Wall time of the run [s].
    headlines : list of str
        The headline numbers, one sentence each.
    results : object
        Everything computed (the study's results class).
    """

    path: Path
    seconds: float
    headlines: list[str] = field(default_factory=list)
    results: Any = None


def run_into_folder(target: Path, study: str, first_step: str, quick: bool, progress: bool,
                    compute: Callable[[Say], Any], write_csvs: Callable[[Any, Path], Any],
                    render: Callable[[Any, Path, Say], Path],
                    headlines: Callable[[Any], list[str]],
                    readme: Callable[[Any, list[str]], str], marker: str) -> StudyRun:
    """Compute a study and write its folder ``target`` (already checked) all at once.

    Parameters
    ----------
    target : Path
        The output folder (see :func:`symeom.studies.output.check_output_folder`).
    study : str
        The study's name, written into the marker file ``marker``.
    first_step : str
        Progress text of step 1 (``"[1/n] deriving ..."``); the target is appended.
    quick, progress : bool
        Coarse grids (recorded in the marker); print one line per step.
    compute : callable
        ``compute(say) -> results``.
    write_csvs, render, headlines, readme : callable
        ``write_csvs(res, folder)``; ``render(res, folder, say)`` writes the figures
        and the report and returns its path; ``headlines(res)``, the headline
        sentences; ``readme(res, headlines)``, the text of ``README.txt``.

    Returns
    -------
    StudyRun
    """
    t0 = time.perf_counter()

    def fill(tmp: Path, guard: InterruptGuard) -> tuple[dict[str, Any], StudyRun]:
        def say(text: str) -> None:
            guard.check()
            if progress:
                print(f"  {time.perf_counter() - t0:5.1f} s  {text}", flush=True)

        say(f"{first_step} ({'quick' if quick else 'full'} run; writing to {target})")
        res = compute(say)
        write_csvs(res, tmp)
        say("writing figures and report.html")
        path = render(res, tmp, say)
        seconds = time.perf_counter() - t0
        lines = headlines(res)
        (tmp / "README.txt").write_text(readme(res, lines), encoding="utf-8")
        run = StudyRun(target / path.name, seconds, lines, res)
        return {"study": study, "quick": quick, "seconds": round(seconds, 1)}, run

    run = publish_folder(target, fill, marker)
    if progress:  # the folder is in place: a late Ctrl-C no longer undoes anything
        print(f"  {time.perf_counter() - t0:5.1f} s  done", flush=True)
    return run


def publish_folder(target: Path, fill: Callable[[Path, InterruptGuard], tuple[dict[str, Any], T]],
                   marker: str) -> T:
    """Write the folder ``target`` all at once, as every study and report does.

    ``fill(folder, guard)`` writes the files into a hidden partial folder beside
    ``target`` (:class:`~symeom.studies.output.PartialFolder`, locked) under an
    :class:`~symeom.studies.output.InterruptGuard`, and returns the marker file's
    leading fields and its own result; the marker ``marker`` is written with them (and
    ``created``, ``symeom``), and the partial folder replaces ``target``.  A failure or
    Ctrl-C discards it and leaves ``target`` as it was (a second Ctrl-C waits for the
    clean-up).

    Returns
    -------
    The second item of ``fill``'s result.
    """
    with InterruptGuard() as guard:
        partial = PartialFolder(target)  # locked; a killed run's folder is cleaned later
        try:
            fields, result = fill(partial.path, guard)
            (partial.path / marker).write_text(json.dumps({
                **fields, "created": time.strftime("%Y-%m-%dT%H:%M:%S"),
                "symeom": symeom_version()}, indent=1) + "\n", encoding="utf-8")
            partial.publish(guard)
        except BaseException:
            guard.deferred = True  # a second Ctrl-C must not stop the clean-up
            partial.discard()
            raise
    return result
