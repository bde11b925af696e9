"""Benchmark 4: peak memory of a 1 000 000-point speed sweep of eigenvalues (chunked).

The compiled half car with wings (``half_car_wings(preset="C")``, u symbolic) is pickled
(the pickle holds only the generated source) and a **fresh subprocess** runs::

    symeom.numeric.sweep_eigenvalues(num, u=numpy.linspace(1, 70, points))

with the default chunk (``NumericModel.chunk_entries / nx**2`` points per chunk).  The child
reports the peak traced memory of the sweep (``tracemalloc``: NumPy allocations are traced;
the speeds and the result array included) and the process's peak resident set size
(``resource.getrusage(RUSAGE_SELF).ru_maxrss``, and ``VmHWM`` of ``/proc/self/status``)
before and after the sweep (interpreter, NumPy and SymPy included).  The target is below
1 GiB.  The sweep's time is measured under tracemalloc (slightly slower than without).

Linux carries ``ru_maxrss`` across ``exec``: a child started directly by this (large)
process would report the parent's peak.  The child is therefore started through a small
launcher process (parent -> launcher -> child), so that its ``ru_maxrss`` is its own; it
agrees with ``VmHWM``, which belongs to the child's address space alone.

Usage::

    python benchmarks/bench_memory.py [--quick] [--points 1000000]
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import HERE, machine_info, write_json

TARGET_MIB = 1024.0

#: A small interpreter that runs its arguments as a command (see the module docstring).
LAUNCHER = "import subprocess, sys; sys.exit(subprocess.run(sys.argv[1:]).returncode)"


def vm_hwm_mib() -> float | None:
    """Peak resident set size of this address space (``VmHWM``) [MiB], Linux only."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    return None


def child(model_path: str, points: int, chunk: int | None) -> dict:
    """Run in the subprocess: load the model, sweep, measure."""
    import resource
    import tracemalloc

    import numpy as np

    with open(model_path, "rb") as f:
        num = pickle.load(f)
    from symeom.numeric import sweep_eigenvalues

    num.eigenvalues(u=np.linspace(1.0, 70.0, 10))  # warm up the kernels
    rss_before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    hwm_before = vm_hwm_mib()
    tracemalloc.start()
    t0 = time.perf_counter()
    u = np.linspace(1.0, 70.0, points)
    eig = sweep_eigenvalues(num, chunk, u=u)
    seconds = time.perf_counter() - t0
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    rss_after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    hwm_after = vm_hwm_mib()
    nx = len(num.states)
    return {
        "points": points,
        "states": nx,
        "chunk_points": int(chunk or max(1, num.chunk_entries // (nx * nx))),
        "seconds_under_tracemalloc": seconds,
        "tracemalloc_peak_mib": peak / 2**20,
        "result_mib": eig.nbytes / 2**20,
        "maxrss_before_sweep_mib": rss_before,
        "maxrss_peak_mib": rss_after,
        "vmhwm_before_sweep_mib": hwm_before,
        "vmhwm_peak_mib": hwm_after,
        "finite": bool(np.isfinite(eig).all()),
    }


def run(quick: bool = False, points: int | None = None, chunk: int | None = None) -> dict:
    """Derive and compile in this process, then measure the sweep in a subprocess.

    Parameters
    ----------
    quick : bool
        20 000 points instead of 1 000 000.
    points : int, optional
        Override the number of points.
    chunk : int, optional
        Points per chunk (default: the model's).

    Returns
    -------
    dict
        The child's measurements and ``below_target`` (both peaks below 1 GiB).
    """
    import symeom
    from symeom.models.half_car_wings import half_car_wings

    points = points or (20_000 if quick else 1_000_000)
    num = symeom.derive(half_car_wings(preset="C")).compile()
    with tempfile.TemporaryDirectory() as tmp:
        model = Path(tmp) / "model.pkl"
        out = Path(tmp) / "out.json"
        model.write_bytes(pickle.dumps(num))
        cmd = [sys.executable, "-c", LAUNCHER,
               sys.executable, str(Path(__file__).resolve()), "--child", str(model),
               "--points", str(points), "--json", str(out)]
        if chunk:
            cmd += ["--chunk", str(chunk)]
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(
            [str(HERE.parent)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep)
                                  if p])}
        subprocess.run(cmd, check=True, env=env)
        res = json.loads(out.read_text())
    res["below_target"] = bool(
        res["tracemalloc_peak_mib"] < TARGET_MIB and res["maxrss_peak_mib"] < TARGET_MIB
    )
    res["target_mib"] = TARGET_MIB
    res["benchmark"] = "memory"
    res["quick"] = quick
    res["model"] = 'half_car_wings(preset="C"), u symbolic'
    return res


def main(argv=None) -> int:
    """Command line entry point (also the subprocess's, with ``--child``)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--points", type=int)
    parser.add_argument("--chunk", type=int)
    parser.add_argument("--results-dir", type=str, default=str(HERE / "results"))
    parser.add_argument("--child", help=argparse.SUPPRESS)
    parser.add_argument("--json", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        Path(args.json).write_text(json.dumps(child(args.child, args.points, args.chunk)))
        return 0
    res = run(args.quick, args.points, args.chunk)
    res["machine"] = machine_info()
    out = write_json(Path(args.results_dir) / "memory.json", res)
    print(json.dumps({k: v for k, v in res.items() if k != "machine"}, indent=1))
    print(f"written: {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
