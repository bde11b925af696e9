"""Output folders of the studies and reports: checked first, written all at once.

A run writes everything into a hidden temporary folder beside the target,
``.DIR.partial-<pid>-<random>``, and moves it into place only when the report is
complete; an earlier report there is first renamed to ``.DIR.old-<pid>-<random>``
and removed after the move.  So an interrupted or failed run leaves the target as
it was.  The target is checked before anything is computed:

* a symbolic link to a folder is followed: the report is written where the link
  points and the link stays a link (a link to nothing, or to a file, is refused);
* a non-empty folder that holds no earlier report (no marker file) is refused;
* what earlier runs left beside the target when they were killed (SIGKILL, power
  loss) is removed: a partial folder is locked (``fcntl.flock``) by the run that
  writes it, and the lock dies with the process, so a folder whose lock can be
  taken belongs to no live run; folders without a lock are judged by the process
  id in their name.  Another live run's folder is never touched.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import re
import shutil
import signal
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

__all__ = [
    "InterruptGuard", "OutputFolderError", "PartialFolder", "check_output_folder",
    "remove_stale", "write_csv_rows",
]

#: the lock file inside a partial folder (removed before the folder is published)
LOCK = ".symeom-writing"
#: an unlocked partial folder without a process id is stale after this long [s]
STALE_AFTER_S = 3600.0
_OWN_SUFFIXES = {".html", ".png", ".csv", ".txt", ".json", ".pdf"}
_PID = re.compile(r"^(\d+)-")


class OutputFolderError(ValueError):
    """The output folder cannot be used (named, checked, before anything is computed)."""


def _is_earlier_report(folder: Path, marker: str, legacy: bool) -> bool:
    if (folder / marker).is_file():
        return True
    return legacy and (folder / "report.html").is_file() and all(
        e.is_file() and e.suffix in _OWN_SUFFIXES for e in folder.iterdir())


def _resolve_link(out: str | os.PathLike, target: Path) -> Path:
    """``target`` itself, or where it points when it is a symbolic link (checked)."""
    if not target.is_symlink():
        return target
    real = target.resolve()
    if not real.exists():
        raise OutputFolderError(f"{out} is a symbolic link to {real}, which does not exist: "
                                "create that folder or name another one")
    if not real.is_dir():
        raise OutputFolderError(f"{out} is a symbolic link to the file {real}, not to a "
                                "folder: name a folder for the report")
    return real


def check_output_folder(out: str | os.PathLike, marker: str = "symeom-study.json",
                        legacy: bool = True, what: str = "this study") -> Path:
    """The output folder (a symbolic link resolved), after checking that a run may write it.

    The folder may be new (its parents are created), empty, or hold an earlier
    report (``marker`` in it; with ``legacy``, also a folder of only a
    ``report.html`` and CSV/PNG/text files, what earlier versions wrote); it is
    then replaced as a whole at the end of the run.  What killed runs left beside
    it is removed (:func:`remove_stale`).

    Parameters
    ----------
    out : path
        The folder asked for (``--out``).
    marker : str
        File name that marks a finished report folder.
    legacy : bool
        Accept the marker-less folders of earlier versions of the study.
    what : str
        How the error messages name the writer ("this study", "symeom report").

    Raises
    ------
    OutputFolderError
        For an empty name, a file, a link to nothing or to a file, the working
        folder or one above it, a non-empty folder that holds no earlier report,
        or a place that cannot be written (tried by creating a temporary folder
        beside the target).
    """
    if out is None or not str(out).strip():
        raise OutputFolderError("--out is empty: name the folder for the report (e.g. "
                                "--out report)")
    target = Path(os.path.normpath(Path(out).expanduser().absolute()))
    target = _resolve_link(out, target)
    if target.exists() and not target.is_dir():
        raise OutputFolderError(f"{out} is a file, not a folder: name a new folder for "
                                "the report")
    cwd = Path.cwd().resolve()
    real = target.resolve()
    if real == cwd or real in cwd.parents or real.parent == real:
        raise OutputFolderError(f"{out} is the working folder or one above it: name a new "
                                "folder for the report (e.g. --out report)")
    if target.is_dir() and any(target.iterdir()) and not _is_earlier_report(
            target, marker, legacy):
        raise OutputFolderError(f"{out} is not empty and holds no earlier report of {what} "
                                f"(no {marker}): name a new or empty folder")
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        probe = tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.check-")
        os.rmdir(probe)
    except OSError as e:
        raise OutputFolderError(f"cannot write the report to {out}: "
                                f"{e.strerror or e}") from None
    if target.is_dir() and not os.access(target, os.W_OK | os.X_OK):
        raise OutputFolderError(f"cannot replace {out}: no permission to remove its files")
    remove_stale(target)
    return target


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's live process
        return True
    return True


def _is_stale(folder: Path, kind: str) -> bool:
    """True for a partial/old folder that no live run owns."""
    lock = folder / LOCK
    if kind == "partial" and lock.is_file():
        try:
            fd = os.open(lock, os.O_RDWR)
        except OSError:
            return False
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            return False  # held: a live run writes it
        finally:
            os.close(fd)  # closing drops our lock again
        return True
    tail = folder.name.split(f".{kind}-", 1)[-1]
    found = _PID.match(tail)
    if found:
        return not _pid_alive(int(found.group(1)))
    try:  # an earlier version's name without a process id: judge by age
        return time.time() - folder.stat().st_mtime > STALE_AFTER_S
    except OSError:
        return False


def remove_stale(target: Path) -> list[Path]:
    """Remove the ``.DIR.partial-*`` and ``.DIR.old-*`` folders of dead runs beside ``target``.

    Returns
    -------
    list of Path
        The folders removed.
    """
    removed: list[Path] = []
    try:
        entries = list(target.parent.iterdir())
    except OSError:
        return removed
    for entry in entries:
        for kind in ("partial", "old"):
            if entry.name.startswith(f".{target.name}.{kind}-") and entry.is_dir() \
                    and not entry.is_symlink() and _is_stale(entry, kind):
                shutil.rmtree(entry, ignore_errors=True)
                removed.append(entry)
    return removed


class InterruptGuard:
    """Ctrl-C that always stops the run.

    The SIGINT handler records the interrupt before raising ``KeyboardInterrupt``,
    so an interrupt that some library swallows (one raised inside a weak-reference
    callback is printed and dropped by Python) still stops the run at the next
    :meth:`check`.  ``deferred`` holds it back while the finished folder is moved
    into place.
    """

    def __init__(self) -> None:
        self.interrupted = False
        self.deferred = False
        self._previous: Any = None  # the handler signal.signal() returned

    def handler(self, signum: int, frame: Any) -> None:
        self.interrupted = True
        if not self.deferred:
            raise KeyboardInterrupt

    def check(self) -> None:
        if self.interrupted and not self.deferred:
            raise KeyboardInterrupt

    def __enter__(self) -> InterruptGuard:
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, self.handler)
        return self

    def __exit__(self, *exc: object) -> None:
        if self._previous is not None:
            signal.signal(signal.SIGINT, self._previous)


class PartialFolder:
    """The hidden folder a run writes into, locked while it is written.

    ``path`` is ``.DIR.partial-<pid>-<random>`` beside the target, readable as
    the finished report will be (mkdtemp makes it private).  :meth:`publish`
    moves it into place; :meth:`discard` removes it.
    """

    def __init__(self, target: Path):
        self.target = target
        self.path = Path(tempfile.mkdtemp(dir=target.parent,
                                          prefix=f".{target.name}.partial-{os.getpid()}-"))
        self._fd: int | None = os.open(self.path / LOCK, os.O_RDWR | os.O_CREAT, 0o600)
        fcntl.flock(self._fd, fcntl.LOCK_EX)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(self.path, 0o777 & ~umask)

    def _unlock(self) -> None:
        if self._fd is not None:
            with contextlib.suppress(OSError):
                os.unlink(self.path / LOCK)
            os.close(self._fd)
            self._fd = None

    def publish(self, guard: InterruptGuard) -> None:
        """Move the finished folder to the target, replacing an earlier report there."""
        guard.check()
        guard.deferred = True
        out = self.target
        try:
            self._unlock()
            if out.exists():
                old = Path(tempfile.mkdtemp(dir=out.parent,
                                            prefix=f".{out.name}.old-{os.getpid()}-"))
                os.rmdir(old)
                os.rename(out, old)
                try:
                    os.rename(self.path, out)
                except BaseException:
                    os.rename(old, out)
                    raise
                shutil.rmtree(old, ignore_errors=True)
            else:
                os.rename(self.path, out)
        finally:
            guard.deferred = False

    def discard(self) -> None:
        """Remove the folder (after a failure or an interrupt)."""
        self._unlock()
        shutil.rmtree(self.path, ignore_errors=True)


def write_csv_rows(path: Path, header: list[str], rows: list[list]) -> Path:
    """A CSV file; floats with 10 significant digits, ``inf``/``nan`` as such."""
    import csv

    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([f"{v:.10g}" if isinstance(v, float) else v for v in r])
    return path
