"""Derive every sample of EoM.jl's suite (``symeom.models.eom_samples``), numeric and symbolic.

::

    python benchmarks/bench_samples.py [--only NAME ...] [--limit SECONDS]

For each sample: the number of states, its argument, the derivation time with
numbers (the model's defaults, the exact path ``symeom.derive``) and with the
parameters of :data:`SYMBOLIC` as symbols (every parameter unless listed), each
once in a fresh process with a cold SymPy cache; for the cars of
:data:`FLOAT_PATH` also the float path ``symeom.derive_numeric`` and how far its
K is from the exact one.  Writes ``results/samples.json`` and the table
``docs/benchmarks/eom-samples.md``, with the "what it is" and "checked against"
columns from :data:`DESCRIPTIONS`.
"""

from __future__ import annotations

import argparse
import importlib
import json
import subprocess
import sys
import time
import warnings

from _common import HERE, machine_info, write_json
from _common import fmt_s as s

#: sample -> (what it is, what its tests check it against)
DESCRIPTIONS = {
    "pendulum_1dof": ("compound pendulum on a hinge", "hand: m g r / (Ix + m r^2), static gains"),
    "pendulum_spring": ("pendulum held by a preloaded spring",
                        "independent linearizer (roots, spring tension)"),
    "pendulum_2dof": ("block on a string, planar (Anderson)",
                      "independent linearizer; static gain 1"),
    "double_pendulum": ("double pendulum of thin rods", "hand M, K; independent linearizer"),
    "cross_axis_double_pendulum": ("double pendulum with crossed hinges",
                                   "exact symbolic roots 3g/4l, 3g/2l"),
    "top": ("heavy symmetric top on a point", "hand characteristic polynomial (symbolic); "
            "critical spin sqrt(4 A m g h)/C"),
    "ziegler": ("Ziegler's column, follower load", "two-rod analysis; flutter loads undamped "
                "and damped (Ziegler's paradox)"),
    "n_dof": ("two rows of blocks on springs", "closed-form chain frequencies"),
    "beam": ("cantilever of beam elements", "Euler-Bernoulli convergence (n = 1-4); exact "
             "tip stiffness"),
    "hanging_chain": ("15 blocks on pairs of strings", "closed-form x swing; one block by hand; "
                      "independent linearizer (3 blocks)"),
    "bricard": ("Bricard's overconstrained six-hinge loop", "mobility 1 (count: 0); independent "
                "linearizer, least-norm reactions"),
    "drag_race": ("pitch-plane car under traction and drag", "hand load transfer h/(a+b), "
                  "bounce-pitch M, C, K"),
    "b_train": ("tractor with two trailers, yaw plane", "hand chain model (3 speeds, both "
                "conventions); low-speed kinematics"),
    "bendy_bus": ("articulated bus, damped joint, pushing drive", "hand chain model with "
                  "follower forces; low-speed kinematics"),
    "full_car_ride": ("full car ride model, mirrored left side", "written-out full model; "
                      "sym/antisym decoupling; hand halves"),
    "quarter_car_a_arm_pushrod": ("A-arm push-rod quarter car, transient tyre",
                                  "tyre lag by hand (3 speeds); statics"),
    "full_car_a_arm_pushrod": ("A-arm push-rod full car: transient tyres, differentials, "
                               "anti-roll bar", "benchmark only (see the guide)"),
    "full_car_a_arm": ("full car, A-arms as links, linear tyres, anti-roll bars",
                       "sym/antisym decoupling; statics and wheel rates from the link "
                       "kinematics; Ackermann, understeer gradient"),
    "full_car_a_arm_diff": ("full car, A-arms, open differentials, linear tyres",
                            "decoupling; statics by virtual work; diff half-sum speed; "
                            "understeer gradient (slow tests)"),
    "full_car_steering": ("full car, A-arms, rack-and-pinion steering",
                          "decoupling; statics and wheel rates by hand; steering ratio "
                          "10:1 from the geometry"),
    "pyramid": ("pyramid of blocks on strings", "independent linearizer (1 and 2 rows)"),
    "five_bar_pendulum": ("five-bar loop with springs (IFToMM)", "independent linearizer with "
                          "the file's zero preloads"),
    "planar_loops": ("15 blocks pinned into planar loops", "mobility 1; independent "
                     "linearizer (slow test)"),
    "yaw_plane_flex_steer": ("yaw plane, massless wheels on steer-compliance hinges",
                             "hand virtual-work model (both conventions); bicycle with "
                             "C / (1 + C (l + pt) / (k l^2))"),
    "yaw_plane_roll_steer": ("yaw plane that rolls, roll-steer hinges", "hand virtual-work "
                             "model; understeer + (tan ef + tan er) k_phi"),
    "yaw_plane_flex_roll_steer": ("yaw plane: roll steer and steer compliance in series",
                                  "hand virtual-work model (quasi-static and first-order "
                                  "massless parts); steady turn"),
    "roll_centre": ("full car on swing axles, anti-roll bars (mirrored)", "roll axis through "
                    "the pivots (rotation centre); roll stiffness by hand; L/R decoupling"),
    "quarter_car_planar_a_arm": ("planar A-arm corner under a lateral load, transient tyre",
                                 "instant-centre kinematics by hand (4 geometries); Y / R "
                                 "path-curvature stiffness"),
    "gsxr": ("sports motorcycle (Sharp et al. 2004 GSX-R1000): rider, suspension, slip tyres",
             "independent linearizer (lateral; all with the fork locked); Whipple limit "
             "(Meijaard 2007); low-speed pendulum; Hamiltonian without damping"),
}

#: sample -> the symbolic parameters (default: all)
SYMBOLIC = {
    "pendulum_spring": ("m", "k", "Ix", "g", "yp", "zp"),
    "b_train": ("u", "cf", "cr", "c2", "c3", "m2", "d1"),
    "bendy_bus": ("u", "k", "Γ", "c1", "c3", "mr"),
    "full_car_ride": ("u", "a", "b", "tf", "tr", "kf", "kr", "cf", "cr", "kt", "muf", "mur",
                      "m", "Ix", "Iy"),
    "quarter_car_a_arm_pushrod": ("u", "m", "kt", "ct", "ks", "cs", "cf"),
    "full_car_a_arm_pushrod": ("u", "ks", "cs", "kt", "ct", "cf", "cr", "karb", "m", "Ix",
                               "Iy", "Iz"),
    "full_car_a_arm": ("u", "kf", "kr", "cf", "cr", "krf", "krr", "kt", "m", "Ix", "Iy", "Iz",
                       "cfy", "cry", "muf", "mur", "g"),
    "full_car_a_arm_diff": ("u", "kf", "kr", "cf", "cr", "krf", "krr", "kt", "m", "Ix", "Iy",
                            "Iz"),
    "full_car_steering": ("u", "kf", "kr", "cf", "cr", "krf", "krr", "kt", "ct", "m", "Ix", "Iy",
                          "Iz"),
    "five_bar_pendulum": ("k1", "k2"),  # the file balances its own masses only
    # a symbolic wheel mass is not zero: the massless wheels would become bodies
    "yaw_plane_flex_steer": ("u", "a", "b", "cf", "cr", "ptf", "ptr", "ms", "Izs", "lf", "lr",
                             "kf", "kr"),
    # the geometry stays numeric (with it, 14 symbols: no result in 150 s)
    "yaw_plane_flex_roll_steer": ("u", "cf", "cr", "ms", "Izs", "kf", "kr", "k_phi"),
    # the suspension, tyre and inertia parameters (the geometry stays numeric)
    "roll_centre": ("u", "m", "kf", "kr", "cf", "cr", "krf", "krr", "kt", "cfy", "cry", "muf",
                    "mur", "Ix", "Iy", "Iz", "g"),
    "quarter_car_planar_a_arm": ("u", "cf", "m", "mu", "ks", "cs", "kt", "ct", "Y", "g"),
}


def measure(name: str, limit_s: float) -> dict:
    """Derivation times (numeric, symbolic) and the size of one sample in this process; a
    derivation is given up after ``limit_s`` (time None)."""
    import signal

    from sympy.core.cache import clear_cache

    import symeom

    module = importlib.import_module(f"symeom.models.eom_samples.{name}")
    build = getattr(module, name)
    symeom.derive(importlib.import_module("symeom.models.eom_samples.n_dof").n_dof())  # warm-up
    out = {"argument": module.ARGUMENT, "symbolic": SYMBOLIC.get(name, "all")}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", symeom.ModelWarning)
        for key, kwargs in (("numeric", {}), ("symbolic", {"symbolic": out["symbolic"]})):
            clear_cache()

            def give_up(*_):
                raise TimeoutError

            old = signal.signal(signal.SIGALRM, give_up)
            signal.alarm(int(limit_s))
            t0 = time.perf_counter()
            try:
                eqs = symeom.derive(build(**kwargs))
                out[f"{key}_s"] = time.perf_counter() - t0
            except TimeoutError:
                out[f"{key}_s"] = None
                eqs = None
            finally:
                signal.alarm(0)
                signal.signal(signal.SIGALRM, old)
            system = build(**kwargs)
            out["items"], out["bodies"] = len(system.items), len(system.bodies)
            if eqs is not None and key == "numeric":
                out["states"] = len(eqs.states)
            if key == "symbolic":
                out["symbols"] = len(system.parameters) if kwargs["symbolic"] == "all" \
                    else len(kwargs["symbolic"])
        if name in FLOAT_PATH:
            out["float"] = _float_path(build)
    return out


#: Samples whose float-path derivation (``symeom.derive_numeric``) is timed as well.
FLOAT_PATH = ("full_car_a_arm_pushrod", "full_car_a_arm", "full_car_a_arm_diff",
              "full_car_steering", "gsxr")


def _float_path(build) -> dict:
    """Time of ``derive_numeric`` and the largest relative difference of its K from the exact
    path's (the exact derivation repeated), or the error it raised."""
    import numpy as np

    import symeom

    system = build()
    t0 = time.perf_counter()
    try:
        eqs = symeom.derive_numeric(system)
    except symeom.ModelError as exc:
        return {"error": type(exc).__name__}
    out = {"s": time.perf_counter() - t0}
    exact = symeom.derive(build())
    K = np.array(exact.K.evalf(), dtype=float)
    out["K_rel_diff"] = float(np.abs(eqs.K - K).max() / np.abs(K).max())
    return out


def measure_in_subprocess(name: str, limit_s: float) -> dict:
    code = (f"import json, sys; sys.path.insert(0, {str(HERE)!r}); import bench_samples as b; "
            f"print(json.dumps(b.measure({name!r}, {limit_s!r})))")
    try:
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             timeout=2 * limit_s + 120, check=True).stdout
        return json.loads(out.strip().splitlines()[-1])
    except subprocess.TimeoutExpired:
        return {"error": f"no result in {2 * limit_s + 120:.0f} s"}


def run(only=None, limit_s: float = 600.0) -> dict:
    from symeom.models.eom_samples import SAMPLES

    res = {"machine": machine_info(), "samples": {}, "limit_s": limit_s}
    t0 = time.perf_counter()
    for name in SAMPLES:
        if only and name not in only:
            continue
        res["samples"][name] = e = measure_in_subprocess(name, limit_s)
        print(f"[samples] {name}: {e}", flush=True)
    res["wall_s"] = time.perf_counter() - t0
    return res


def markdown(res: dict) -> str:
    m = res["machine"]
    lines = ["# EoM.jl's sample suite: sizes and derivation times", "",
             "Generated by `python benchmarks/bench_samples.py`; what each sample is and how it is "
             "checked: [the guide](../guide/eom-samples.md).", "",
             "| sample | what it is | states | argument | checked against | derive: numeric / "
             "symbolic |", "|---|---|---:|---|---|---|"]
    for name, e in res["samples"].items():
        what, check = DESCRIPTIONS[name]
        if "error" in e:
            lines.append(f"| `{name}` | {what} | - | - | {check} | {e['error']} |")
            continue
        arg = f"`{e['argument']}`" if e["argument"] else "-"

        def t(x):
            return s(x) if x is not None else f"> {res['limit_s']:.0f} s"

        which = "all" if e["symbolic"] == "all" else "listed"
        lines.append(f"| `{name}` | {what} | {e.get('states', '-')} | {arg} | {check} | "
                     f"{t(e['numeric_s'])} / {t(e['symbolic_s'])} ({e['symbols']} symbols, "
                     f"{which}) |")
    lines += ["", "Symbolic sets that are not every parameter (`benchmarks/bench_samples.py`, "
                  "`SYMBOLIC`):", ""]
    for name, names in SYMBOLIC.items():
        if name in res["samples"]:
            lines.append(f"- `{name}`: {', '.join(f'`{n}`' for n in names)}")
    floats = [(n, e["float"]) for n, e in res["samples"].items() if "float" in e]
    if floats:
        lines += ["", "The float path (`symeom.derive_numeric`, NumPy) of the largest cars "
                      "and `gsxr`, against the exact path with numbers (the table's "
                      "'numeric'):", ""]
        for name, f in floats:
            lines.append(f"- `{name}`: " + (f"refused ({f['error']})" if "error" in f else
                         f"{s(f['s'])}, K differs from the exact path's by "
                         f"{f['K_rel_diff']:.1e} of its largest entry"))
    lines += ["", f"Times: one derivation each in a fresh process after a warm-up, SymPy cache "
                  f"cleared ({res['wall_s']:.0f} s in all), `nproc` = {m['nproc']}, load "
                  f"average {m['load_average']} at the start: a shared, noisy machine."]
    for r in res.get("remeasured", []):
        lines[-1] += (f"  Re-measured alone (`--only`): {', '.join(f'`{n}`' for n in r['only'])}, "
                      f"load average {r['load_average']} at its start.")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--limit", type=float, default=600.0,
                    help="give a derivation up after this many seconds")
    args = ap.parse_args(argv)
    res = run(args.only, args.limit)
    path = HERE / "results" / "samples.json"
    if args.only and path.exists():  # update the rows measured, keep the others
        old = json.loads(path.read_text())
        res["samples"] = {**old["samples"], **res["samples"]}
        res["wall_s"] += old.get("wall_s", 0.0)
        # the footer's machine is the full run's; say when the re-measured rows ran
        res["remeasured"] = [r for r in old.get("remeasured", []) if r["only"] != args.only]
        res["remeasured"].append({"only": args.only,
                                  "load_average": res["machine"]["load_average"]})
        res["machine"] = old["machine"]
    write_json(path, res)
    out = HERE.parent / "docs" / "benchmarks" / "eom-samples.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(markdown(res))
    print(markdown(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
