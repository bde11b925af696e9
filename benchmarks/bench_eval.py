"""Benchmark: eigenvalues of a model over a sweep of one parameter (by default the speed).

Methods, timed as medians of ``--repeats`` (>= 5) runs in one process:

(a) ``compiled``: ``Equations.compile()`` then ``num.eigenvalues(**{sweep: values})``
    (matrix evaluation, batched numeric solve with M, assembly of A, eigvals, sort);
(c) ``subs+evalf``: ``A.subs(values).evalf()`` of the symbolic state matrix from
    ``Equations.state_space()`` then ``numpy.linalg.eigvals``, point by point.  Only run
    for small N; larger N are extrapolated linearly from the per-point time (marked);
(d) ``floor``: ``numpy.linalg.eigvals`` on a precomputed stack of the same A matrices.

It also measures the peak memory (tracemalloc: NumPy allocations are traced) of a
chunked sweep of 1 000 000 points (100 000 with ``--quick``); the target is < 1 GB.

Usage::

    python benchmarks/bench_eval.py                       # tests' quarter car
    python benchmarks/bench_eval.py --model yaw_plane     # tests' yaw plane (speed path)
    python benchmarks/bench_eval.py --model symeom.models.half_car_wings:half_car_wings
    python benchmarks/bench_eval.py --quick               # CI smoke

``--model`` is a built-in name (``quarter_car``, ``yaw_plane``: the hand-written
equations of ``tests/test_compiled.py``) or a callable path ``pkg.module:function``
/ ``path/file.py:function`` returning ``Equations`` (or a system, derived with
``symeom.derive``).  Results: a markdown table on stdout and JSON in
``benchmarks/results/``.
"""

from __future__ import annotations

import argparse
import json
import platform
import resource
import statistics
import sys
import time
import tracemalloc
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
for _p in (ROOT, ROOT / "tests"):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

import numpy as np  # noqa: E402
import sympy as sp  # noqa: E402

from symeom.catalog import load_equations  # noqa: E402
from symeom.numeric import compile_equations  # noqa: E402

BUILTINS = ("quarter_car", "yaw_plane", "bounce_pitch", "towed_caster")


def load_model(spec: str):
    """Equations of a built-in test model or of a callable path."""
    if spec in BUILTINS:
        import test_compiled

        return getattr(test_compiled, spec)()
    return load_equations(spec)


def sweep_values(eqs, name: str, n: int) -> np.ndarray:
    """``n`` values of the swept parameter: 1..60 m/s for the speed, else 0.5..1.5 x default."""
    if name == "u":
        return np.linspace(1.0, 60.0, n)
    default = {p.name: p.default for p in eqs.parameters}[name]
    return default * np.linspace(0.5, 1.5, n)


def median_time(func, repeats: int) -> float:
    """Median wall time [s] of ``repeats`` calls after one warm-up call."""
    func()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        func()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def subs_evalf_time(eqs, a_sym, name: str, n: int, repeats: int) -> float:
    """Median time [s] of subs+evalf+eigvals over ``n`` points."""
    values = sweep_values(eqs, name, n)
    base = {p.symbol: p.default for p in eqs.parameters if p.name != name}
    sym = next(p.symbol for p in eqs.parameters if p.name == name)
    shape = a_sym.shape

    def run():
        for v in values:
            a = np.array(a_sym.subs({**base, sym: float(v)}).evalf(), dtype=float)
            np.linalg.eigvals(a.reshape(shape))

    return median_time(run, repeats)


def memory_sweep(num, name: str, values: np.ndarray) -> dict:
    """Peak traced memory and time of a chunked eigenvalue sweep."""
    tracemalloc.start()
    t0 = time.perf_counter()
    eig = num.eigenvalues(**{name: values})
    seconds = time.perf_counter() - t0
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    rss_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return {
        "points": int(values.size),
        "seconds": seconds,
        "tracemalloc_peak_mb": peak / 2**20,
        "result_mb": eig.nbytes / 2**20,
        "process_max_rss_mb": rss_kb / 1024,
        "chunk_points": int(num.chunk_entries // max(len(num.states) ** 2, 1)),
    }


def run(args) -> dict:
    """Run the benchmark; return the results (also written as JSON)."""
    eqs = load_model(args.model)
    names = [p.name for p in eqs.parameters]
    name = args.sweep or ("u" if "u" in names else names[0])
    t0 = time.perf_counter()
    num = compile_equations(eqs)
    compile_s = time.perf_counter() - t0
    sizes = (10, 1000, 10000) if args.quick else (10, 1000, 100000)
    symbolic_sizes = (10,) if args.quick else (10, 100)
    path = num.evaluation_path(**{name: sweep_values(eqs, name, 2)})

    a_sym, state_space_s = None, None
    if not args.skip_symbolic:
        t0 = time.perf_counter()
        a_sym = eqs.state_space()[0]
        state_space_s = time.perf_counter() - t0
        measured = {n: subs_evalf_time(eqs, a_sym, name, n, args.repeats) for n in symbolic_sizes}
        c_per_point = min(t / n for n, t in measured.items())

    rows = []
    for n in sizes:
        values = sweep_values(eqs, name, n)
        a_s = median_time(lambda v=values: num.eigenvalues(**{name: v}), args.repeats)
        stack = num.state_space(**{name: values}).A
        d_s = median_time(lambda s=stack: np.linalg.eigvals(s), args.repeats)
        row = {"N": n, "compiled_s": a_s, "floor_s": d_s, "ratio_a_d": a_s / d_s}
        if a_sym is not None:
            row["subs_evalf_extrapolated"] = n not in measured
            row["subs_evalf_s"] = measured.get(n, c_per_point * n)
            row["ratio_c_a"] = row["subs_evalf_s"] / a_s
        rows.append(row)

    mem_points = 100_000 if args.quick else 1_000_000
    memory = memory_sweep(num, name, sweep_values(eqs, name, mem_points))
    return {
        "model": args.model,
        "name": eqs.name,
        "states": len(num.states),
        "sweep": name,
        "evaluation_path": path,
        "repeats": args.repeats,
        "quick": args.quick,
        "compile_s": compile_s,
        "symbolic_state_space_s": state_space_s,
        "rows": rows,
        "memory": memory,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "sympy": sp.__version__,
        "machine": platform.machine(),
    }


def markdown(result: dict) -> str:
    """The results as a markdown table with a short header."""
    lines = [
        f"### eigenvalues of `{result['name']}` ({result['states']} states) over "
        f"`{result['sweep']}` (path: {result['evaluation_path']})",
        "",
        f"compile: {result['compile_s']:.3f} s"
        + (
            f"; symbolic state space for (c): {result['symbolic_state_space_s']:.3f} s"
            if result["symbolic_state_space_s"] is not None
            else ""
        )
        + f"; medians of {result['repeats']} repeats",
        "",
        "| N | (a) compiled [s] | (c) subs+evalf [s] | (d) eigvals floor [s] | (a)/(d) | (c)/(a) |",
        "|---:|---:|---:|---:|---:|---:|",
    ]
    for r in result["rows"]:
        if "subs_evalf_s" in r:
            mark = " (extrapolated)" if r["subs_evalf_extrapolated"] else ""
            c_text, ca = f"{r['subs_evalf_s']:.3g}{mark}", f"{r['ratio_c_a']:.3g}"
        else:
            c_text, ca = "skipped", "-"
        lines.append(
            f"| {r['N']} | {r['compiled_s']:.3g} | {c_text} | {r['floor_s']:.3g} "
            f"| {r['ratio_a_d']:.2f} | {ca} |"
        )
    m = result["memory"]
    ok = "below" if m["tracemalloc_peak_mb"] < 1024 else "ABOVE"
    lines += [
        "",
        f"chunked sweep of {m['points']} points: {m['seconds']:.2f} s, tracemalloc peak "
        f"{m['tracemalloc_peak_mb']:.1f} MB ({ok} the 1 GB target; result array "
        f"{m['result_mb']:.1f} MB; chunks of {m['chunk_points']} points); process max RSS "
        f"{m['process_max_rss_mb']:.0f} MB (interpreter and SymPy included).",
    ]
    return "\n".join(lines)


def main(argv=None) -> int:
    """Command line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default="quarter_car", help="built-in name or module:function")
    parser.add_argument("--sweep", help="parameter to sweep (default: u if present, else first)")
    parser.add_argument("--quick", action="store_true", help="small sizes, for CI smoke tests")
    parser.add_argument("--repeats", type=int, default=5, help="timed repeats (>= 5)")
    parser.add_argument("--skip-symbolic", action="store_true", help="skip method (c)")
    parser.add_argument("--output", type=Path, default=HERE / "results", help="JSON folder")
    args = parser.parse_args(argv)
    args.repeats = max(5, args.repeats)
    result = run(args)
    print(markdown(result))
    args.output.mkdir(parents=True, exist_ok=True)
    tag = result["name"] + ("_quick" if args.quick else "")
    out = args.output / f"bench_eval_{tag}.json"
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"\nwritten: {out.relative_to(ROOT) if out.is_relative_to(ROOT) else out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
