"""Scaling of the symbolic core (issue 11), against sympy.physics.mechanics in the same run.

::

    python benchmarks/bench_scaling.py [--quick] [--repeats 5] [--no-kane3]

Rows (cold SymPy cache before every call; medians of the repeats):

1. the n-mass spring-damper chain, every mass, stiffness and damping a symbol
   (:func:`scaling_models.chain`), ``derive`` + ``state_space()`` for n = 10, 20,
   40, 80, and the fitted growth exponent; the peer is
   ``sympy.physics.mechanics.models.multi_mass_spring_damper(n)`` +
   ``KanesMethod.linearize(A_and_B=True)`` (its A includes M^-1, as symeom's
   state space does) at n = 10 and 20, checked numerically against symeom's A;
2. the 3D full car with every parameter symbolic, and eom_pkg's ``full_car``
   example with numbers;
3. a fully symbolic spring tree with gravity in a statically indeterminate layout,
   n = 3 .. 15 bodies (no cliffs);
4. the fully symbolic Whipple bicycle through the library's API,
   ``bicycle_equations(symbolic="all").state_space()``, against SymPy's own
   ``sympy/physics/mechanics/tests/test_kane3.py::test_bicycle`` (one run; it takes
   minutes), with the operation count of A.

Writes ``results/scaling.json``; :func:`markdown` gives the README table.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np
from _common import HERE, machine_info, side_by_side, write_json
from _common import fmt_ratio as r
from _common import fmt_s as s


def _clear():
    from sympy.core.cache import clear_cache

    clear_cache()


def _symeom_chain(n: int):
    from scaling_models import chain

    import symeom

    eqs = symeom.derive(chain(n))
    return eqs, eqs.state_space()


def _peer_chain(n: int):
    from sympy.physics.mechanics.models import multi_mass_spring_damper

    kane = multi_mass_spring_damper(n)
    A, B = kane.linearize(A_and_B=True)[:2]
    return kane, A


def chain_agreement(n: int = 5) -> float:
    """Largest relative difference of the eigenvalues of the chain's A, symeom vs the peer,
    at random values (the state orders and signs differ; the spectra do not)."""
    eqs, (A, _, _, _) = _symeom_chain(n)
    kane, A_peer = _peer_chain(n)
    rng = np.random.default_rng(0)
    vals = {f"{v}{i}": rng.uniform(0.5, 2.0) for i in range(n) for v in "mkc"}
    ours = np.array(A.xreplace({x: vals[x.name] for x in A.free_symbols}), dtype=float)
    theirs_sym = A_peer.xreplace({x: vals[x.name] for x in A_peer.free_symbols
                                  if x.name in vals})
    theirs = np.array(theirs_sym.evalf(), dtype=float)
    a = np.sort_complex(np.linalg.eigvals(ours))
    b = np.sort_complex(np.linalg.eigvals(theirs))
    return float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-12)))


def _fit_exponent(ns, ts) -> float:
    x, y = np.log(np.asarray(ns, float)), np.log(np.asarray(ts, float))
    return float(np.polyfit(x, y, 1)[0])


def _derive(fn):
    import symeom

    return symeom.derive(fn())


def run(quick: bool = False, repeats: int = 5, kane3: bool = True) -> dict:
    """Run every row; return the results (times in seconds)."""
    from scaling_models import full_car_3d, spring_tree

    out: dict = {"machine": machine_info()}
    t_all = time.perf_counter()
    sizes = (3, 5) if quick else (10, 20, 40, 80)
    peer_sizes = (3,) if quick else (10, 20)
    reps = 1 if quick else repeats

    # 1. chain
    funcs = {f"symeom n={n}": (lambda n=n: _symeom_chain(n)) for n in sizes}
    chain = side_by_side(funcs, reps, warmup=not quick, setup=_clear)
    peer = side_by_side({f"peer n={n}": (lambda n=n: _peer_chain(n)) for n in peer_sizes},
                        1 if quick else min(reps, 3), warmup=False, setup=_clear)
    med = {n: chain[f"symeom n={n}"]["median_s"] for n in sizes}
    out["chain"] = {
        "sizes": list(sizes), "symeom": chain, "peer": peer,
        "exponent": _fit_exponent(sizes, [med[n] for n in sizes]),
        "ratios": {n: peer[f"peer n={n}"]["median_s"] / med[n] for n in peer_sizes if n in med},
        "agreement": chain_agreement(3 if quick else 5),
    }
    print(f"[scaling] chain done: exponent {out['chain']['exponent']:.2f}", flush=True)

    # 2. full cars
    import importlib

    eom_full_car = importlib.import_module("symeom.models.eom_examples.full_car").full_car
    cars = side_by_side({
        "full car 3D, all symbolic": lambda: _derive(lambda: full_car_3d(symbolic=True)),
        "eom_pkg full_car, numeric": lambda: _derive(eom_full_car),
    }, reps, warmup=not quick, setup=_clear)
    out["cars"] = cars

    # 3. spring trees with gravity
    tree_sizes = (3, 4) if quick else (3, 4, 6, 10, 15)
    trees = side_by_side({f"tree n={n}": (lambda n=n: _derive(lambda: spring_tree(n)))
                          for n in tree_sizes}, reps, warmup=not quick, setup=_clear)
    out["trees"] = {"sizes": list(tree_sizes), "times": trees,
                    "exponent": _fit_exponent(tree_sizes, [trees[f"tree n={n}"]["median_s"]
                                                           for n in tree_sizes])}
    print("[scaling] cars and trees done", flush=True)

    # 4. bicycle
    out["bicycle"] = bicycle_row(reps, kane3 and not quick)
    out["wall_s"] = time.perf_counter() - t_all
    return out


def bicycle_row(repeats: int, kane3: bool) -> dict:
    """symeom's fully symbolic bicycle state space vs SymPy's test_kane3 bicycle."""
    import sympy as sp

    from symeom.models.bicycle import bicycle_equations

    def ours():
        return bicycle_equations(symbolic="all").state_space()

    last: dict = {}
    res = side_by_side({"symeom": ours}, repeats, warmup=True, setup=_clear, last=last)
    A = last["symeom"][0]
    row = {"symeom": res["symeom"], "count_ops_A": int(sp.count_ops(A)), "A_shape": A.shape}
    if kane3:
        from sympy.physics.mechanics.tests import test_kane3

        _clear()
        t0 = time.perf_counter()
        test_kane3.test_bicycle()
        row["kane3_s"] = time.perf_counter() - t0
        row["ratio"] = row["kane3_s"] / res["symeom"]["median_s"]
    return row


# ------------------------------------------------------------------------------ table
def markdown(res: dict, peer_ops: dict | None = None) -> str:
    """The README section of these results.

    ``peer_ops``: ``{layout: count_ops(A)}`` of the KanesMethod bicycles of
    ``bench_bicycle.py`` (deterministic counts, from ``bicycle.json``).
    """
    ch = res["chain"]
    lines = ["### Scaling of the derivation (issue 11)", "",
             "Cold SymPy cache before every call; medians "
             f"({ch['symeom'][next(iter(ch['symeom']))]['repeats']} repeats symeom, "
             f"{ch['peer'][next(iter(ch['peer']))]['repeats']} the peer).", "",
             "| n | symeom: derive + state_space() | sympy.mechanics: KanesMethod + "
             "linearize(A_and_B) | peer / symeom |", "|---:|---:|---:|---:|"]
    for n in ch["sizes"]:
        t = ch["symeom"][f"symeom n={n}"]["median_s"]
        p = ch["peer"].get(f"peer n={n}", {}).get("median_s")
        ratio = ch["ratios"].get(n, ch["ratios"].get(str(n)))
        lines.append(f"| {n} | {s(t)} | {s(p)} | {r(ratio)} |")
    lines += ["", f"Fitted growth exponent (symeom, n = {ch['sizes'][0]}..{ch['sizes'][-1]}): "
                  f"**{ch['exponent']:.2f}** (target <= 1.5); the eigenvalues of the two A "
                  f"agree to {ch['agreement']:.1e} (relative, n = 5, random values).", ""]
    cars = res["cars"]
    lines += ["| model | median |", "|---|---:|"]
    for k, v in cars.items():
        lines.append(f"| {k} | {s(v['median_s'])} |")
    tr = res["trees"]
    lines += ["", "Fully symbolic spring trees with gravity (statically indeterminate): " +
              ", ".join(f"n = {n}: {s(tr['times'][f'tree n={n}']['median_s'])}"
                        for n in tr["sizes"]) +
              f" (fitted exponent {tr['exponent']:.2f}).", ""]
    b = res["bicycle"]
    line = (f"Whipple bicycle, every parameter symbolic, `bicycle_equations(symbolic=\"all\")"
            f".state_space()`: {s(b['symeom']['median_s'])}; A is {b['A_shape'][0]}x"
            f"{b['A_shape'][1]} with {b['count_ops_A']} operations")
    if peer_ops:
        line += " (KanesMethod bicycles of `bench_bicycle.py`: " + ", ".join(
            f"{k} {v}" for k, v in peer_ops.items()) + ")"
    if "kane3_s" in b:
        line += (f"; SymPy's own `test_kane3.test_bicycle` in the same run: {s(b['kane3_s'])}, "
                 f"**{r(b['ratio'])}** symeom's time (target 50x)")
    lines += [line + ".", ""]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--no-kane3", action="store_true", help="skip SymPy's test_kane3 bicycle")
    args = ap.parse_args(argv)
    res = run(args.quick, args.repeats, kane3=not args.no_kane3)
    path = write_json(HERE / "results" / ("scaling_quick.json" if args.quick else
                                          "scaling.json"), res)
    print(markdown(res))
    print(f"written {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

