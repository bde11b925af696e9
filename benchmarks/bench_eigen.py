"""Benchmark 2: eigenvalues of the half car with wings (preset C) over a speed sweep.

Methods, over ``N`` speeds ``u`` in [1, 70] m/s:

(a) ``compiled``: ``num.eigenvalues(u=speeds)`` of ``derive(half_car_wings(preset="C"))
    .compile()`` (u symbolic): speed-polynomial matrices, batched solve with ``M``,
    assembly of ``A``, ``numpy.linalg.eigvals``, sorting;
(b) ``rederive`` (what EoM does): per speed, build ``half_car_wings(preset="C",
    symbolic=(), u=float(u))``, ``symeom.derive`` it with numbers, form the numeric state
    matrix (``numpy.linalg.solve`` with ``M``) and ``eigvals``.  Timed at small ``N`` only
    and extrapolated linearly (each point is an independent derivation);
(c) ``subs+evalf``: ``A.subs(u=...).evalf()`` of the symbolic state matrix
    (``Equations.state_space()``), then ``eigvals``, per point; small ``N``, extrapolated;
(d) ``floor``: ``numpy.linalg.eigvals`` on a precomputed stack of the same ``A`` matrices.

(a) and (d) are timed round-robin at each ``N``.  The methods' eigenvalues are checked
against each other (sorted the same way).

Usage::

    python benchmarks/bench_eigen.py [--quick] [--repeats 5]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from _common import HERE, machine_info, side_by_side, write_json

U_RANGE = (1.0, 70.0)


def speeds(n: int) -> np.ndarray:
    """``n`` speeds [m/s] evenly spaced over :data:`U_RANGE`."""
    return np.linspace(*U_RANGE, n)


def numeric_state_matrix(eqs) -> np.ndarray:
    """``A = [[R, S], [-M^-1 K, -M^-1 C]]`` of numeric equations, as floats."""

    def arr(m):
        return np.array(m.evalf(), dtype=float).reshape(m.shape)

    M, C, K, R, S = (arr(getattr(eqs, k)) for k in ("M", "C", "K", "R", "S"))
    MK = np.linalg.solve(M, K)
    MC = np.linalg.solve(M, C)
    return np.block([[R, S], [-MK, -MC]])


def rederive_eigenvalues(values: np.ndarray) -> np.ndarray:
    """Method (b): a numeric derivation per speed (EoM's way); eigenvalues ``(N, nx)``."""
    import symeom
    from symeom.models.half_car_wings import half_car_wings
    from symeom.numeric.runtime import _sort_eigenvalues

    out = []
    for u in values:
        eqs = symeom.derive(half_car_wings(preset="C", symbolic=(), u=float(u)))
        out.append(np.linalg.eigvals(numeric_state_matrix(eqs)))
    return _sort_eigenvalues(np.array(out))


def subs_evalf_eigenvalues(a_sym, u_sym, values: np.ndarray) -> np.ndarray:
    """Method (c): ``subs`` + ``evalf`` of the symbolic ``A`` per speed; ``(N, nx)``."""
    from symeom.numeric.runtime import _sort_eigenvalues

    out = []
    for u in values:
        a = np.array(a_sym.subs(u_sym, float(u)).evalf(), dtype=float).reshape(a_sym.shape)
        out.append(np.linalg.eigvals(a))
    return _sort_eigenvalues(np.array(out))


def _rel(x: np.ndarray, y: np.ndarray) -> float:
    """Largest ``|x - y| / max(|y|, 1)`` over the entries (eigenvalues in 1/s)."""
    return float(np.max(np.abs(x - y) / np.maximum(np.abs(y), 1.0)))


def run(quick: bool = False, repeats: int = 5) -> dict:
    """Run the eigenvalue benchmark; return the results.

    Parameters
    ----------
    quick : bool
        ``N`` = 10, 100; (b) at 2 points, (c) at 3 points.
    repeats : int
        Timed repeats of every measurement.

    Returns
    -------
    dict
        ``rows`` per ``N`` (seconds of (a)-(d), which are extrapolated, ratios),
        ``per_point_s`` of (b) and (c), ``checks`` (largest eigenvalue differences) and
        the setup times (derivation, compilation, symbolic state space).
    """
    import symeom
    from symeom.models.half_car_wings import half_car_wings
    from symeom.numeric.runtime import _sort_eigenvalues

    t0 = time.perf_counter()
    eqs = symeom.derive(half_car_wings(preset="C"))
    derive_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    num = eqs.compile()
    compile_s = time.perf_counter() - t0
    sizes = (10, 100) if quick else (10, 1000, 100_000)
    b_sizes = (2,) if quick else (10,)
    c_sizes = (3,) if quick else (10, 100)

    rows = []
    checks = {}
    for n in sizes:
        u = speeds(n)
        stack = num.state_space(u=u).A
        last: dict = {}
        t = side_by_side(
            {"a": lambda u=u: num.eigenvalues(u=u), "d": lambda s=stack: np.linalg.eigvals(s)},
            repeats,
            last=last,
        )
        checks[f"a_vs_d_N{n}"] = _rel(last["a"], _sort_eigenvalues(last["d"]))
        rows.append({
            "N": n,
            "compiled_s": t["a"]["median_s"],
            "floor_s": t["d"]["median_s"],
            "compiled": t["a"],
            "floor": t["d"],
            "ratio_a_over_d": t["a"]["median_s"] / t["d"]["median_s"],
        })
        del stack, last

    # (b) numeric re-derivation per point, no warm-up (each call is many derivations)
    b_meas = {}
    for n in b_sizes:
        u = speeds(n)
        last = {}
        t = side_by_side({"b": lambda u=u: rederive_eigenvalues(u)}, repeats, warmup=False,
                         last=last)
        b_meas[n] = t["b"]
        checks[f"b_vs_a_N{n}"] = _rel(last["b"], num.eigenvalues(u=u))
    b_per_point = min(m["median_s"] / n for n, m in b_meas.items())

    # (c) subs + evalf of the symbolic state matrix
    t0 = time.perf_counter()
    a_sym = eqs.state_space()[0]
    state_space_s = time.perf_counter() - t0
    u_sym = next(s for s in eqs.free_symbols if s.name == "u")
    c_meas = {}
    for n in c_sizes:
        u = speeds(n)
        last = {}
        t = side_by_side({"c": lambda u=u: subs_evalf_eigenvalues(a_sym, u_sym, u)}, repeats,
                         last=last)
        c_meas[n] = t["c"]
        checks[f"c_vs_a_N{n}"] = _rel(last["c"], num.eigenvalues(u=u))
    c_per_point = c_meas[max(c_meas)]["median_s"] / max(c_meas)

    for row in rows:
        n = row["N"]
        row["rederive_s"] = b_meas[n]["median_s"] if n in b_meas else b_per_point * n
        row["rederive_extrapolated"] = n not in b_meas
        row["subs_evalf_s"] = c_meas[n]["median_s"] if n in c_meas else c_per_point * n
        row["subs_evalf_extrapolated"] = n not in c_meas
        row["ratio_b_over_a"] = row["rederive_s"] / row["compiled_s"]
        row["ratio_c_over_a"] = row["subs_evalf_s"] / row["compiled_s"]
    return {
        "benchmark": "eigenvalues",
        "model": 'half_car_wings(preset="C"), u symbolic',
        "states": len(num.states),
        "speed_range_m_s": U_RANGE,
        "evaluation_path": num.evaluation_path(u=speeds(2)),
        "quick": quick,
        "repeats": repeats,
        "derive_s": derive_s,
        "compile_s": compile_s,
        "symbolic_state_space_s": state_space_s,
        "rederive_measured": {str(n): m for n, m in b_meas.items()},
        "subs_evalf_measured": {str(n): m for n, m in c_meas.items()},
        "per_point_s": {"rederive": b_per_point, "subs_evalf": c_per_point},
        "rows": rows,
        "checks_max_rel_diff": checks,
    }


def main(argv=None) -> int:
    """Command line entry point."""
    from pathlib import Path

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--results-dir", type=str, default=str(HERE / "results"))
    args = parser.parse_args(argv)
    res = run(args.quick, args.repeats)
    res["machine"] = machine_info()
    out = write_json(Path(args.results_dir) / "eigenvalues.json", res)
    for r in res["rows"]:
        print(r["N"], f"a={r['compiled_s']:.4g} d={r['floor_s']:.4g} a/d={r['ratio_a_over_d']:.3f}"
              f" b/a={r['ratio_b_over_a']:.3g} c/a={r['ratio_c_over_a']:.3g}")
    print(res["checks_max_rel_diff"])
    print(f"written: {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
