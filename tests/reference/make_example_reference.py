"""Record EoM's example suite as derived by the implementation before the scaling work.

The example models were written after the core was reworked, but they use only
the public item API, so the old core (git tag ``legacy-core``) can derive most
of them.  Run this with the old core first on the path and the models of this
checkout mapped to ``symeom.models``::

    git worktree add --detach /tmp/legacy legacy-core
    PYTHONPATH=/tmp/legacy python tests/reference/make_example_reference.py

It writes ``example_forms.json.gz``: for every example the old core derives
(numbers and all-symbolic, ``convention="eom"``) the matrices as in
``forms.json.gz``, and for the others the error it raised (those need what the
old core lacked: massless coordinates, least-norm redundant constraints,
membrane triangles, ...).
"""

from __future__ import annotations

import gzip
import importlib
import json
import signal
import sys
import time
import types
from pathlib import Path

HERE = Path(__file__).resolve().parent
MODELS = HERE.parent.parent / "models"
LIMIT_S = 120


def _map_models():
    import symeom

    if not hasattr(symeom, "models"):
        pkg = types.ModuleType("symeom.models")
        pkg.__path__ = [str(MODELS)]
        sys.modules["symeom.models"] = pkg
        symeom.models = pkg


def main() -> int:
    _map_models()
    from make_reference import record

    import symeom

    print(f"core: {symeom.__file__}", file=sys.stderr)
    examples = importlib.import_module("symeom.models.eom_examples").EXAMPLES
    out: dict = {}

    def give_up(*_):
        raise TimeoutError(f"more than {LIMIT_S} s")

    signal.signal(signal.SIGALRM, give_up)
    for name in examples:
        for sym in ("default", "all"):
            key = f"{name}/{sym}/eom"
            t0 = time.perf_counter()
            signal.alarm(LIMIT_S)
            try:
                module = importlib.import_module(f"symeom.models.eom_examples.{name}")
                build = getattr(module, name)
                system = build() if sym == "default" else build(symbolic="all")
                out[key] = record(symeom.derive(system, convention="eom"))
                status = "recorded"
            except Exception as e:  # the old core cannot: say why
                out[key] = {"error": f"{type(e).__name__}: {e}"[:300]}
                status = out[key]["error"][:100]
            finally:
                signal.alarm(0)
            print(f"{key}: {time.perf_counter() - t0:.2f} s {status}", file=sys.stderr)
    with gzip.open(HERE / "example_forms.json.gz", "wt") as fh:
        json.dump(out, fh, sort_keys=True)
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(HERE))
    sys.exit(main())
