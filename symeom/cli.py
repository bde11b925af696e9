"""The ``symeom`` command line.

::

    symeom derive MODEL [--symbols u,hoff] [--format markdown|latex] [--convention eom]
    symeom eig MODEL --param u=10:70:10 [--param hoff=0.1] [--convention eom]
    symeom codegen MODEL -o FILE
    symeom study half-car-wings --out DIR [--quick]

MODEL is a module name in ``models/`` (``half_car_wings``; dashes allowed) or a
path to a model file.  Errors are one line on stderr and a non-zero exit.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .catalog import load_model
from .errors import ModelError


class CliError(ValueError):
    """A user error on the command line (printed as one line)."""


def parse_param(text: str) -> tuple[str, np.ndarray | float]:
    """``name=value`` or ``name=start:stop:step`` (stop included)."""
    name, eq, value = text.partition("=")
    if not eq or not name:
        raise CliError(f"bad parameter '{text}': use name=value or name=start:stop:step")
    try:
        if ":" in value:
            parts = [float(v) for v in value.split(":")]
            if len(parts) != 3 or parts[2] <= 0:
                raise ValueError
            start, stop, step = parts
            n = int(round((stop - start) / step)) + 1
            return name, start + step * np.arange(n)
        return name, float(value)
    except ValueError:
        raise CliError(f"bad parameter value in '{text}'") from None


def _symbols(text: str | None):
    if text is None:
        return None
    if text == "all":
        return "all"
    return tuple(s for s in text.split(",") if s)


def _build(model_fn, symbolic):
    try:
        return model_fn() if symbolic is None else model_fn(symbolic=symbolic)
    except ModelError as e:
        raise CliError(str(e)) from None


def cmd_derive(args) -> int:
    from .symbolic import derive

    system = _build(load_model(args.model), _symbols(args.symbols))
    eqs = derive(system, convention=args.convention)
    if args.format == "latex":
        print(eqs.latex(("M", "C", "K", "F", "G")))
    else:
        print(eqs.to_markdown())
        A, B, C, D = (None,) * 4
        if args.state_space:
            A, B, C, D = eqs.state_space()
            import sympy as sp

            for n, m in (("A", A), ("B", B), ("C", C), ("D", D)):
                print(f"$$\\mathbf{{{n}}} = {sp.latex(m)}$$\n")
    print(f"\n(derived in {eqs.derivation_seconds:.2f} s)")
    return 0


def cmd_eig(args) -> int:
    from .analysis import modal_table
    from .symbolic import derive

    system = _build(load_model(args.model), _symbols(args.symbols))
    eqs = derive(system, convention=args.convention)
    num = eqs.compile()
    params = dict(parse_param(p) for p in args.param)
    known = {p.name for p in num.parameters}
    unknown = sorted(set(params) - known)
    if unknown:
        raise CliError(f"unknown parameter(s) {', '.join(unknown)}; "
                       f"known: {', '.join(sorted(known))}")
    swept = {k: v for k, v in params.items() if isinstance(v, np.ndarray)}
    fixed = {k: v for k, v in params.items() if not isinstance(v, np.ndarray)}
    grids = [dict()]
    for k, values in swept.items():
        grids = [{**g, k: float(v)} for g in grids for v in values]
    for g in grids:
        table = modal_table(num, **fixed, **g)
        print(table.to_markdown() if args.format == "markdown" else table)
        print()
    return 0


def cmd_codegen(args) -> int:
    from .catalog import load_equations, regenerate_codegen
    from .numeric import write_module

    if args.all:
        for path in regenerate_codegen(args.root):
            print(path)
        return 0
    if args.model is None:
        raise CliError("codegen needs a MODEL (or --all)")
    symbols = _symbols(args.symbols)
    eqs = load_equations(args.model, convention=args.convention,
                         **({} if symbols is None else {"symbolic": symbols}))
    out = Path(args.output) if args.output else Path("codegen") / f"{eqs.name}.py"
    write_module(eqs, out, speed=eqs.speed)
    print(out)
    return 0


def cmd_study(args) -> int:
    from .studies.half_car_wings import run_study

    if args.name.replace("_", "-") != "half-car-wings":
        raise CliError(f"unknown study '{args.name}' (available: half-car-wings)")
    path = run_study(args.out, quick=args.quick, progress=not args.no_progress)
    print(f"report written to {path}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="symeom", description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="command", required=True)

    def common(sp_, optional=False):
        sp_.add_argument("model", nargs="?" if optional else None,
                         help="installed model (e.g. half_car_wings) or file.py")
        sp_.add_argument("--symbols", help="comma-separated symbolic parameters, or 'all'")
        sp_.add_argument("--convention", choices=("consistent", "eom"), default="consistent")

    d = sub.add_parser("derive", help="closed-form M, C, K, F, G (and state space)")
    common(d)
    d.add_argument("--format", choices=("markdown", "latex"), default="markdown")
    d.add_argument("--state-space", action="store_true", help="also print A, B, C, D")
    d.set_defaults(func=cmd_derive)

    e = sub.add_parser("eig", help="modal tables over parameter values")
    common(e)
    e.add_argument("--param", action="append", default=[],
                   help="name=value or name=start:stop:step (repeatable)")
    e.add_argument("--format", choices=("text", "markdown"), default="text")
    e.set_defaults(func=cmd_eig)

    c = sub.add_parser("codegen", help="write a standalone NumPy module")
    common(c, optional=True)
    c.add_argument("-o", "--output", help="output file (default codegen/<name>.py)")
    c.add_argument("--all", action="store_true",
                   help="regenerate the committed modules of codegen/ (every model, all "
                        "parameters symbolic)")
    c.add_argument("--root", default=".", help="repository root for --all (default: .)")
    c.set_defaults(func=cmd_codegen)

    s = sub.add_parser("study", help="the half car with wings study, report to a folder")
    s.add_argument("name", help="half-car-wings")
    s.add_argument("--out", required=True, help="output folder")
    s.add_argument("--quick", action="store_true", help="coarse grids (under a minute)")
    s.add_argument("--no-progress", action="store_true", help="no progress output")
    s.set_defaults(func=cmd_study)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``symeom`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (CliError, ModelError, TypeError, ValueError) as e:
        print(f"symeom: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
