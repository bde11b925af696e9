"""The exact core on the large models: derivation times over several hash seeds.

::

    python benchmarks/bench_symbolic_scale.py [--seeds 0 1 2 3] [--only NAME ...]
        [--limit SECONDS] [--code-root PATH --label before]

Targets (issues 19 and 22):

* (a) ``full_car_a_arm_pushrod`` with twelve symbols, the speed and eleven
  suspension and body parameters (``bench_samples.SYMBOLIC``), derives in at most 60 s;
* (b) the fully symbolic bicycles (``bicycle``: Whipple, ``bicycle_rider``), the
  motorcycle (``genta_bike``) and the bicycle with trailer (``bmd_bike_trailer``),
  ``symbolic="all"`` in their default coordinates, in at most 5 s each, whatever
  the hash seed.

Each derivation runs once in a fresh process with ``PYTHONHASHSEED`` set (set
and dict order change with it), after a warm-up derivation of a small model,
with the SymPy cache cleared; one that has not finished after ``--limit`` is
stopped and shown as "> limit".  ``--code-root`` times another checkout of
symeom (the code before a change) under ``--label``.  Writes
``results/symbolic_scale.json`` (labels kept side by side) and the table
``docs/benchmarks/symbolic-scale.md``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

from _common import HERE, machine_info, write_json

#: name -> (module, builder, symbolic parameters, target [s], what it is)
CASES = {
    "full_car_a_arm_pushrod": (
        "symeom.models.eom_samples.full_car_a_arm_pushrod", "full_car_a_arm_pushrod",
        ("u", "ks", "cs", "kt", "ct", "cf", "cr", "karb", "m", "Ix", "Iy", "Iz"), 60.0,
        "A-arm push-rod full car, 12 symbols: the speed and 11 suspension and body parameters"),
    "bicycle": ("symeom.models.bicycle", "bicycle", "all", 5.0,
                "Whipple bicycle (Meijaard 2007), all symbolic"),
    "bicycle_rider": ("symeom.models.eom_examples.bicycle_rider", "bicycle_rider", "all", 5.0,
                      "EoM's Whipple bicycle with rider, all symbolic"),
    "genta_bike": ("symeom.models.eom_examples.genta_bike", "genta_bike", "all", 5.0,
                   "motorcycle (Genta), all symbolic"),
    "bmd_bike_trailer": ("symeom.models.eom_examples.bmd_bike_trailer", "bmd_bike_trailer",
                         "all", 5.0, "bicycle towing a child trailer, all symbolic"),
}

_CHILD = r"""
import json, signal, sys, time, warnings
root = {root!r}
if root:
    sys.path.insert(0, root)
import importlib
import symeom
from sympy.core.cache import clear_cache
if root:
    assert symeom.__file__.startswith(root), symeom.__file__
warnings.simplefilter("ignore")
symeom.derive(importlib.import_module("symeom.models.quarter_car").quarter_car(symbolic="all"))
build = getattr(importlib.import_module({module!r}), {builder!r})
system = build(symbolic={symbolic!r})
clear_cache()
def give_up(*_):
    raise TimeoutError
signal.signal(signal.SIGALRM, give_up)
signal.alarm({limit})
t0 = time.perf_counter()
try:
    eqs = symeom.derive(system)
    out = {{"seconds": time.perf_counter() - t0, "states": len(eqs.states)}}
except TimeoutError:
    out = {{"seconds": None}}
print(json.dumps(out))
"""


def measure(name: str, seed: int, limit_s: float, root: str | None) -> dict:
    """One derivation of ``name`` in a fresh process with ``PYTHONHASHSEED=seed``."""
    module, builder, symbolic, _, _ = CASES[name]
    code = _CHILD.format(root=root or "", module=module, builder=builder,
                         symbolic=symbolic if symbolic == "all" else tuple(symbolic),
                         limit=int(limit_s))
    env = {**os.environ, "PYTHONHASHSEED": str(seed)}
    try:
        run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             env=env, timeout=limit_s + 300, check=True)
        return json.loads(run.stdout.strip().splitlines()[-1])
    except subprocess.TimeoutExpired:
        return {"seconds": None}
    except subprocess.CalledProcessError as e:
        return {"seconds": None, "error": e.stderr.strip().splitlines()[-1][:200]}


def run(seeds: list[int], only: list[str] | None, limit_s: float, root: str | None) -> dict:
    res: dict = {"machine": machine_info(), "limit_s": limit_s, "seeds": seeds, "cases": {}}
    t0 = time.perf_counter()
    for name in CASES:
        if only and name not in only:
            continue
        rows = {}
        for seed in seeds:
            rows[str(seed)] = measure(name, seed, limit_s, root)
            print(f"[symbolic-scale] {name} seed {seed}: {rows[str(seed)]}", flush=True)
        res["cases"][name] = rows
    res["wall_s"] = time.perf_counter() - t0
    res["load_after"] = list(os.getloadavg())
    return res


def _fmt(x: float | None, limit: float) -> str:
    return f"> {limit:.0f} s" if x is None else f"{x:.1f} s"


def _median(times: list[float | None]) -> float | None:
    """Median with unfinished runs counted as infinitely long (None if that is the median)."""
    keyed = sorted(times, key=lambda t: float("inf") if t is None else t)
    if len(keyed) % 2:
        return keyed[len(keyed) // 2]
    a, b = keyed[len(keyed) // 2 - 1], keyed[len(keyed) // 2]
    return None if a is None or b is None else statistics.mean([a, b])


def table(res: dict, label: str) -> list[str]:
    seeds = res["seeds"]
    lim = res["limit_s"]
    lines = [f"| model | target | median | {' | '.join(f'seed {s}' for s in seeds)} | "
             "met |", "|---|---:|---:|" + "---:|" * len(seeds) + "---|"]
    for name, rows in res["cases"].items():
        target = CASES[name][3]
        times = [rows[str(s)]["seconds"] for s in seeds]
        med = _median(times)
        worst = None if any(t is None for t in times) else max(times)
        met = "met" if worst is not None and worst <= target else (
            f"missed (worst {_fmt(worst, lim)}, {worst / target:.1f}x)" if worst is not None
            else "missed (unfinished)")
        lines.append(f"| `{name}` | {target:.0f} s | {_fmt(med, lim)} | "
                     f"{' | '.join(_fmt(t, lim) for t in times)} | {met} |")
    m = res["machine"]
    lines += ["", f"{label}: one derivation per seed in a fresh process, `nproc` = "
                  f"{m['nproc']}, load average {m['load_average']} at the start and "
                  f"{[round(x, 2) for x in res.get('load_after', [])]} at the end "
                  f"({res['wall_s']:.0f} s in all): a shared, noisy machine."]
    return lines


def markdown(results: dict) -> str:
    lines = ["# The exact core on the large models, over hash seeds", "",
             "Generated by `python benchmarks/bench_symbolic_scale.py`.  Targets: the A-arm "
             "full car with twelve symbols (the speed and eleven suspension and body "
             "parameters) in at most 60 s; the fully symbolic bicycles, motorcycle and "
             "bicycle with trailer in their default coordinates in at most 5 s each, for "
             "every `PYTHONHASHSEED` (set and dict order must not change the cost).", ""]
    for key, title in (("after", "Now"), ("before", "Before (the code this replaced)")):
        if key in results:
            lines += [f"## {title}", ""] + table(results[key], title) + [""]
    for key, res in results.items():
        if key not in ("after", "before"):
            lines += [f"## {key}", ""] + table(res, key) + [""]
    lines += ["Models: " + "; ".join(f"`{n}`: {c[4]}" for n, c in CASES.items()) + "."]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", nargs="*", type=int, default=[0, 1, 2, 3])
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--limit", type=float, default=300.0,
                    help="stop a derivation after this many seconds")
    ap.add_argument("--code-root", default=None,
                    help="time the symeom checkout at this path instead of this one")
    ap.add_argument("--label", default="after")
    args = ap.parse_args(argv)
    res = run(args.seeds, args.only, args.limit, args.code_root)
    path = HERE / "results" / "symbolic_scale.json"
    results = json.loads(path.read_text()) if path.exists() else {}
    old = results.get(args.label)
    if args.only and old:  # update the cases measured, keep the others
        res["cases"] = {**old["cases"], **res["cases"]}
    results[args.label] = res
    write_json(path, results)
    out = HERE.parent / "docs" / "benchmarks" / "symbolic-scale.md"
    out.write_text(markdown(results))
    print(markdown(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
