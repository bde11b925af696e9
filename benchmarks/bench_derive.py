"""Benchmark 1: symbolic derivation time of every model, and a sympy.physics.mechanics peer.

Each entry is *build the System + symeom.derive* (or the model's own equations function),
timed cold: SymPy's cache is cleared before every call (``sympy.core.cache.clear_cache``),
so repeats do not reuse each other's work.  All models and the peer are timed round-robin
in one process (see ``_common.side_by_side``).

The peer is the 4-DOF half car with :class:`sympy.physics.mechanics.KanesMethod` and its
``Linearizer`` (``peer_mechanics.py``), compared entry by entry with
``derive(half_car(symbolic="all"), convention="consistent")``.

Usage::

    python benchmarks/bench_derive.py [--quick] [--repeats 5]
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

from _common import HERE, machine_info, side_by_side, write_json


def _models(quick: bool) -> list[tuple[str, str, Callable]]:
    """``(key, description, build_and_derive)`` of the models to time."""
    import symeom
    from symeom.models import (
        aircraft,
        bounce_pitch,
        half_car,
        half_car_wings,
        quarter_car,
        shimmy,
        smd,
        smd_wing,
        yaw_plane,
    )

    d = symeom.derive
    hcw = half_car_wings.half_car_wings
    rows = [
        ("smd", "smd()", lambda: d(smd.smd())),
        ("quarter_car", "quarter_car()", lambda: d(quarter_car.quarter_car())),
        ("bounce_pitch", "bounce_pitch(), u symbolic", lambda: d(bounce_pitch.bounce_pitch())),
        ("yaw_plane", "yaw_plane(), u symbolic", lambda: d(yaw_plane.yaw_plane())),
        ("shimmy", "shimmy(), u symbolic", lambda: d(shimmy.shimmy())),
        ("half_car", "half_car(), u symbolic", lambda: d(half_car.half_car())),
        (
            "half_car_all",
            'half_car(symbolic="all"), consistent (the peer\'s counterpart)',
            lambda: d(half_car.half_car(symbolic="all"), convention="consistent"),
        ),
        ("half_car_wings_C", 'half_car_wings(preset="C"), u symbolic',
         lambda: d(hcw(preset="C"))),
        ("half_car_wings_all", 'half_car_wings(symbolic="all") (Table 4.1 symbols)',
         lambda: d(hcw(symbolic="all"))),
        ("smd_wing", "smd_wing(), V symbolic", lambda: d(smd_wing.smd_wing())),
        ("aircraft", "aircraft(), U0 symbolic", lambda: d(aircraft.aircraft())),
    ]
    if quick:
        keep = {"smd", "quarter_car", "half_car", "half_car_all"}
        return [r for r in rows if r[0] in keep]
    try:
        from symeom.models.bicycle import bicycle_equations

        bicycle_equations()  # works?
        rows.append(("bicycle", "bicycle_equations(), v symbolic (nonholonomic)",
                     bicycle_equations))
    except Exception as exc:  # noqa: BLE001 - optional model, report and go on
        print(f"bicycle skipped: {type(exc).__name__}: {exc}")
    return rows


def run(quick: bool = False, repeats: int = 5) -> dict:
    """Time the derivations; return the results.

    Parameters
    ----------
    quick : bool
        Only the small models (and the peer).
    repeats : int
        Timed repeats of each entry (after one warm-up call).

    Returns
    -------
    dict
        ``rows`` (one per model: key, description, median/min/max seconds, coordinates),
        ``peer`` (timings of KanesMethod with ``A_and_B`` False/True, symeom's counterpart
        and their ratios) and ``peer_check`` (the agreement of ``M, C, K, F`` and ``A, B``).
    """
    import sympy as sp
    from peer_mechanics import compare_with_symeom, half_car_kane

    import symeom
    from symeom.models.half_car import half_car

    models = _models(quick)
    funcs = {key: f for key, _, f in models}
    funcs["peer_kane_MCK"] = half_car_kane
    funcs["peer_kane_AB"] = lambda: half_car_kane(A_and_B=True)
    last: dict = {}
    timings = side_by_side(funcs, repeats, setup=sp.core.cache.clear_cache, last=last)

    rows = []
    for key, desc, _ in models:
        eqs = last[key]
        rows.append({
            "key": key,
            "model": desc,
            "coordinates": len(eqs.coordinates),
            "speeds": len(eqs.speeds),
            "free_symbols": len(eqs.free_symbols),
            **timings[key],
        })
    eqs = symeom.derive(half_car(symbolic="all"), convention="consistent")
    check = compare_with_symeom(last["peer_kane_MCK"], eqs, last["peer_kane_AB"])
    mine = timings["half_car_all"]["median_s"]
    peer = {
        "symeom_s": mine,
        "kane_MCK_s": timings["peer_kane_MCK"]["median_s"],
        "kane_AB_s": timings["peer_kane_AB"]["median_s"],
        "ratio_kane_MCK_over_symeom": timings["peer_kane_MCK"]["median_s"] / mine,
        "ratio_kane_AB_over_symeom": timings["peer_kane_AB"]["median_s"] / mine,
        "kane_MCK": timings["peer_kane_MCK"],
        "kane_AB": timings["peer_kane_AB"],
    }
    return {
        "benchmark": "derive",
        "quick": quick,
        "repeats": repeats,
        "cache": "sympy.core.cache.clear_cache() before every call",
        "rows": rows,
        "peer": peer,
        "peer_check": check,
    }


def main(argv=None) -> int:
    """Command line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--results-dir", type=str, default=str(HERE / "results"))
    args = parser.parse_args(argv)
    from pathlib import Path

    res = run(args.quick, args.repeats)
    res["machine"] = machine_info()
    out = write_json(Path(args.results_dir) / "derive.json", res)
    for r in res["rows"]:
        print(f"{r['key']:22s} {r['median_s']:8.3f} s")
    print(res["peer"]["ratio_kane_MCK_over_symeom"], res["peer_check"])
    print(f"written: {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
