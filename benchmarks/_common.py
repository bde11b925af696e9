"""Shared helpers of the benchmarks: import paths, machine description, side-by-side timing.

Timing rules used by every benchmark here:

* every compared method is called once untimed (warm-up: imports, caches, page faults),
  then ``repeats`` times **round-robin** (method 1, method 2, ..., method 1, ...), so that
  the noise of a shared machine hits all methods alike;
* the median of the repeats is quoted (also min and max), and ratios are ratios of medians.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
for _p in (ROOT, HERE):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))


def cpu_model() -> str:
    """CPU model name from ``/proc/cpuinfo`` (``platform.processor()`` elsewhere)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.lower().startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine_info() -> dict:
    """Description of the machine and the software versions.

    Returns
    -------
    dict
        ``nproc`` (CPUs usable by this process, as ``nproc`` prints), ``cpu_count`` (all
        CPUs), ``cpu_model``, ``load_average`` (1, 5, 15 min), ``platform``, and the
        versions of Python, NumPy, SciPy, SymPy and python-control.
    """
    import control
    import numpy
    import scipy
    import sympy

    try:
        nproc = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        nproc = os.cpu_count()
    try:
        load = [round(x, 2) for x in os.getloadavg()]
    except OSError:
        load = None
    return {
        "nproc": nproc,
        "cpu_count": os.cpu_count(),
        "cpu_model": cpu_model(),
        "load_average": load,
        "platform": platform.platform(),
        "python": platform.python_version(),
        "numpy": numpy.__version__,
        "scipy": scipy.__version__,
        "sympy": sympy.__version__,
        "control": control.__version__,
        "blas_threads_env": {
            k: os.environ[k]
            for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
            if k in os.environ
        },
    }


def summary(times: list[float]) -> dict:
    """Median, min, max and all times [s] of one method."""
    return {
        "median_s": statistics.median(times),
        "min_s": min(times),
        "max_s": max(times),
        "repeats": len(times),
        "times_s": times,
    }


def side_by_side(
    funcs: dict[str, Callable[[], object]],
    repeats: int,
    warmup: bool = True,
    setup: Callable[[], object] | None = None,
    last: dict | None = None,
    number: int = 1,
) -> dict[str, dict]:
    """Time several methods round-robin in one process.

    Parameters
    ----------
    funcs : dict of str -> callable
        The methods, called without arguments.
    repeats : int
        Timed calls of each method.
    warmup : bool, default True
        Call each method once, untimed, first.
    setup : callable, optional
        Called (untimed) before every call, e.g. ``sympy.core.cache.clear_cache``.
    last : dict, optional
        Filled with the return value of each method's last call.
    number : int, default 1
        Calls per timed sample (the sample is their mean, as ``timeit``'s ``number``).
        For sub-millisecond methods: a single call right after a slow, allocation-heavy
        one (python-control's) finds the CPU caches cold and pays a few hundred
        microseconds that belong to the order of the calls, not to the method.

    Returns
    -------
    dict of str -> dict
        :func:`summary` of each method.
    """
    times: dict[str, list[float]] = {k: [] for k in funcs}
    if warmup:
        for f in funcs.values():
            if setup is not None:
                setup()
            f()
    for _ in range(repeats):
        for k, f in funcs.items():
            if setup is not None:
                setup()
            t0 = time.perf_counter()
            for _ in range(number):
                value = f()
            times[k].append((time.perf_counter() - t0) / number)
            if last is not None:
                last[k] = value
            del value
    return {k: summary(v) for k, v in times.items()}


def write_json(path: Path, data: dict) -> Path:
    """Write ``data`` as indented JSON (creating the folder); return the path."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=2, default=_jsonable) + "\n")
    return path


def _jsonable(obj):
    import numpy as np

    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def fmt_s(seconds: float | None) -> str:
    """A time in engineering-style units (``12.3 ms``)."""
    if seconds is None:
        return "-"
    if seconds >= 100:
        return f"{seconds:.0f} s"
    if seconds >= 1:
        return f"{seconds:.3g} s"
    if seconds >= 1e-3:
        return f"{seconds * 1e3:.3g} ms"
    return f"{seconds * 1e6:.3g} µs"


def fmt_ratio(x: float | None) -> str:
    """A ratio with 3 significant digits (``1.07x``, ``3.1e+04x``)."""
    if x is None:
        return "-"
    if x >= 1e4:
        return f"{x:.2g}x"
    return f"{x:.3g}x"
