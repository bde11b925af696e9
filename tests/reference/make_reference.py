"""Record the derived matrices of every model as reference forms.

The scaling work on the symbolic core (issue 11) must not change any result.
This script was run once on the implementation *before* that work (git tag
``legacy-core``) and wrote ``forms.json.gz``; ``tests/test_reference_forms.py``
checks that today's derivation gives matrices symbolically equal to these.

Usage (from the repository root, with the package importable)::

    python tests/reference/make_reference.py [--only NAME ...] [--out FILE]

Each case is ``(model, variant)``: ``symbolic="all"`` and the model's default
symbols, in both conventions.  Entries are stored with :func:`sympy.srepr`-free
plain strings (``sympy.sstr`` with exact rationals); symbols are matched by
name when the test parses them back.
"""

from __future__ import annotations

import argparse
import gzip
import importlib
import json
import sys
import time
from pathlib import Path

import sympy as sp

MATRICES = ("M", "C", "K", "F", "G", "R", "S", "Cq", "Cv", "Ca", "D")


def cases():
    """(case id, builder) pairs; a builder returns Equations."""
    def model(name):
        for mod in (f"symeom.models.{name}", f"symeom.models.{name}"):
            try:
                return importlib.import_module(mod)
            except ModuleNotFoundError:
                continue
        raise ModuleNotFoundError(name)

    import symeom

    plain = ("smd", "quarter_car", "bounce_pitch", "yaw_plane", "shimmy", "half_car",
             "half_car_wings", "smd_wing", "aircraft")
    out = []
    for name in plain:
        for sym in ("default", "all"):
            for conv in ("consistent", "eom"):
                def build(name=name, sym=sym, conv=conv):
                    fn = getattr(model(name), name)
                    system = fn() if sym == "default" else fn(symbolic="all")
                    return symeom.derive(system, convention=conv)
                out.append((f"{name}/{sym}/{conv}", build))
    # variants with their own structure
    out.append(("shimmy_fin/all/consistent",
                lambda: symeom.derive(model("shimmy").shimmy(symbolic="all", fin=True))))
    out.append(("half_car_wings_C/default/eom",
                lambda: symeom.derive(model("half_car_wings").half_car_wings(preset="C"),
                                      convention="eom")))
    for sym in ("default", "all"):
        for conv in ("consistent", "eom"):
            def build(sym=sym, conv=conv):
                bic = model("bicycle")
                kw = {} if sym == "default" else {"symbolic": "all"}
                return bic.bicycle_equations(convention=conv, **kw)
            out.append((f"bicycle_equations/{sym}/{conv}", build))
    out.append(("bicycle/none/consistent",
                lambda: symeom.derive(model("bicycle").bicycle(symbolic=()))))
    return out


def record(eqs) -> dict:
    return {
        "coordinates": list(eqs.coordinates),
        "speeds": list(eqs.speeds),
        "inputs": list(eqs.inputs),
        "outputs": list(eqs.outputs),
        "matrices": {n: [[sp.sstr(e, full_prec=True) for e in getattr(eqs, n).row(i)]
                         for i in range(getattr(eqs, n).shape[0])]
                     + ([] if getattr(eqs, n).shape[0] else [])
                     for n in MATRICES},
        "shapes": {n: list(getattr(eqs, n).shape) for n in MATRICES},
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--out", default=str(Path(__file__).with_name("forms.json.gz")))
    args = ap.parse_args(argv)
    path = Path(args.out)
    data = {}
    if path.exists():
        with gzip.open(path, "rt") as fh:
            data = json.load(fh)
    for cid, build in cases():
        if args.only and not any(cid.startswith(o) for o in args.only):
            continue
        t0 = time.perf_counter()
        data[cid] = record(build())
        print(f"{cid}: {time.perf_counter() - t0:.2f} s", file=sys.stderr)
    with gzip.open(path, "wt") as fh:
        json.dump(data, fh, sort_keys=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
