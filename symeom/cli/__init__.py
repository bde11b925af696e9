"""The symeom command line.

    symeom models [MODEL]
    symeom derive MODEL [--preset C] [--param kf=40000] [--symbols u,hoff]
                        [--format text|markdown|latex] [--convention eom]
    symeom eig MODEL --param u=10:70:10 [--param hoff=0.1] [--preset C]
    symeom codegen MODEL [-o FILE] [--symbols all]
    symeom study half-car-wings --out DIR [--quick]
    symeom report MODEL [--param NAME=VALUE | NAME=START:STOP:STEP] --out DIR [--quick]
    symeom study active-wings --out DIR [--quick]
    symeom docs [--open]

MODEL is an installed model (``half_car_wings``; dashes allowed) or a path to a
model file.  Errors are one line on stderr and a non-zero exit status (2 for a
problem with the input, 130 after Ctrl-C).
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings
from collections.abc import Sequence
from typing import Any, NoReturn

from .. import catalog
from ..errors import ModelError
from .commands import (
    CliError,
    cmd_codegen,
    cmd_derive,
    cmd_eig,
    cmd_models,
    cmd_report,
    cmd_study,
)
from .docs import cmd_docs

__all__ = ["CliError", "build_parser", "main"]

CONVENTIONS_HELP = (
    "velocity convention: 'consistent' (default) feeds dampers and sensors with the "
    "relative velocity of their attachment points; 'eom' uses each body's own-frame "
    "velocity as B. Minaker's EoM does (reproduces the thesis tables)")


def _version() -> str:
    return sys.modules["symeom"].__version__


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (``symeom derive: error: ... (see --help)``)."""

    def error(self, message: str) -> NoReturn:  # noqa: D401 - argparse API
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _epilog() -> str:
    try:
        names = ", ".join(catalog.model_names())
    except Exception:  # pragma: no cover - a broken model package must not break --help
        names = "(could not list the installed models)"
    import textwrap

    return (
        textwrap.fill(f"models: {names}", width=88, subsequent_indent="  ") + "\n"
        "  'symeom models' describes them (parameters, presets); a path to a model file\n"
        "  (my_car.py or my_car.py:function) works too: it is Python and runs with your rights.\n"
        "conventions: consistent (default): dampers see the relative velocity of their\n"
        "  attachment points; eom: each body's own-frame velocity, as EoM (thesis tables).\n"
        "examples:\n"
        "  symeom derive quarter_car --symbols all\n"
        "  symeom eig half_car_wings --preset C --param u=10:70:10\n"
        "  symeom study half-car-wings --out report --quick")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``symeom`` command."""
    fmt = argparse.RawDescriptionHelpFormatter
    p = _Parser(prog="symeom", formatter_class=fmt, epilog=_epilog(),
                description="symeom: symbolic linearized equations of motion of multibody "
                            "systems (the EoM method in SymPy).")
    p.add_argument("--version", action="version", version=f"symeom {_version()}")
    p.add_argument("--traceback", action="store_true",
                   help="show the Python traceback of an error (for bug reports)")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND",
                           parser_class=_Parser)

    def model_args(sp_: argparse.ArgumentParser, optional: bool = False,
                   values: bool = True) -> None:
        sp_.add_argument("model", nargs="?" if optional else None, metavar="MODEL",
                         help="installed model (e.g. half_car_wings; see 'symeom models') "
                              "or a model file (my_car.py[:function])")
        sp_.add_argument("--symbols", metavar="NAMES",
                         help="comma-separated parameters kept as symbols, or 'all' "
                              "(default: the model's own choice)")
        sp_.add_argument("--preset", metavar="NAME",
                         help="a named parameter set of the model (e.g. half_car_wings A-J)")
        if values:
            sp_.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                             help="a parameter value in SI units (repeatable); any model "
                                  "parameter")
        sp_.add_argument("--convention", choices=("consistent", "eom"), default="consistent",
                         help=CONVENTIONS_HELP)
        sp_.add_argument("--no-cache", action="store_true",
                         help="derive again instead of using the disk cache")

    m = sub.add_parser("models", formatter_class=fmt,
                       help="the installed models: description, parameters, presets")
    m.add_argument("model", nargs="?", metavar="MODEL", help="one model in detail")
    m.set_defaults(func=cmd_models)

    d = sub.add_parser("derive", formatter_class=fmt,
                       help="closed-form M, C, K, F, G and outputs (and state space)")
    model_args(d)
    d.add_argument("--format", choices=("text", "markdown", "latex"), default=None,
                   help="text (default on a terminal), markdown (default otherwise) or latex")
    d.add_argument("--exact", action="store_true",
                   help="print exact fractions instead of decimals")
    d.add_argument("--state-space", action="store_true", help="also print A, B, C, D")
    d.set_defaults(func=cmd_derive)

    e = sub.add_parser("eig", formatter_class=fmt,
                       help="modal tables (eigenvalues, frequencies, damping) at parameter "
                            "values")
    model_args(e, values=False)
    e.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="name=value or name=start:stop:step (stop included), SI units, any "
                        "model parameter (repeatable)")
    e.add_argument("--format", choices=("text", "markdown"), default="text")
    e.set_defaults(func=cmd_eig)

    c = sub.add_parser("codegen", formatter_class=fmt,
                       help="write a standalone NumPy module of a model")
    model_args(c, optional=True)
    c.set_defaults(symbols=None)
    c.add_argument("-o", "--output", metavar="FILE",
                   help="output file (replaced if it exists; default ./<model>.py, never "
                        "overwritten)")
    c.add_argument("--all", action="store_true",
                   help="regenerate the committed modules of codegen/ (every model, all "
                        "parameters symbolic)")
    c.add_argument("--root", default=".", help="repository root for --all (default: .)")
    c.set_defaults(func=cmd_codegen)

    s = sub.add_parser("study", formatter_class=fmt,
                       help="the half car with wings studies (thesis Chapter 5, active "
                            "wings), report to a folder")
    s.add_argument("name", metavar="STUDY",
                   help="half-car-wings (or half_car_wings): the thesis Chapter 5 study; "
                        "active-wings: servo-tilted wings with LQR and Kalman filter")
    s.add_argument("--out", required=True, metavar="DIR",
                   help="output folder: created, or replaced if it holds an earlier report; "
                        "never partly written")
    s.add_argument("--quick", action="store_true", help="coarse grids (about half the time)")
    s.add_argument("--no-progress", action="store_true", help="no progress lines")
    s.add_argument("--no-cache", action="store_true",
                   help="derive the models again instead of using the disk cache")
    s.set_defaults(func=cmd_study)

    r = sub.add_parser("report", formatter_class=fmt,
                       help="a report of any model (modes, sweep, crossings, rotation "
                            "centres, Bode, gains, animation) to a folder")
    model_args(r, values=False)
    r.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="name=value, or name=start:stop:step for the swept quantity (one; "
                        "default: the model's ARGUMENT over its usual range)")
    r.add_argument("--out", required=True, metavar="DIR",
                   help="output folder: created, or replaced if it holds an earlier report; "
                        "never partly written (a symbolic link is followed)")
    r.add_argument("--quick", action="store_true", help="coarse grids")
    r.add_argument("--no-progress", action="store_true", help="no progress lines")
    r.set_defaults(func=cmd_report)

    o = sub.add_parser("docs", formatter_class=fmt,
                       help="build the documentation site (needs the docs extra) and say "
                            "where it is")
    o.add_argument("--open", action="store_true", help="open the built pages in a browser")
    o.add_argument("--source", metavar="DIR",
                   help="the docs folder (default: docs/ of this symeom checkout)")
    o.add_argument("--out", metavar="DIR", help="output folder (default: docs/_build/html)")
    o.set_defaults(func=cmd_docs)
    return p


def _one_line(text: object) -> str:
    return " ".join(str(text).split())


def _show_warning(message: Warning | str, category: type[Warning], filename: str, lineno: int,
                  file: Any = None, line: str | None = None) -> None:
    print(f"symeom: warning: {_one_line(message)}", file=sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``symeom`` console script; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    previous = warnings.showwarning
    warnings.showwarning = _show_warning
    try:
        return args.func(args)
    except BrokenPipeError:  # output piped into head and closed: stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141
    except KeyboardInterrupt as e:
        detail = f": {_one_line(e)}" if str(e) else ""
        print(f"symeom: interrupted{detail}", file=sys.stderr)
        return 130
    except (CliError, ModelError, TypeError, ValueError) as e:
        if args.traceback:
            raise
        print(f"symeom: error: {_one_line(e)}", file=sys.stderr)
        return 2
    except OSError as e:
        if args.traceback:
            raise
        where = f": {e.filename}" if e.filename else ""
        print(f"symeom: error: {_one_line(e.strerror or e)}{where}", file=sys.stderr)
        return 2
    except Exception as e:  # a bug: one line, and the way to the traceback
        if args.traceback:
            raise
        print(f"symeom: internal error: {type(e).__name__}: {_one_line(e)} (rerun with "
              "--traceback and report it)", file=sys.stderr)
        return 1
    finally:
        warnings.showwarning = previous


def run() -> None:  # pragma: no cover - the console script
    """``python -m symeom`` and the ``symeom`` script."""
    if sys.path and sys.path[0] in ("", os.getcwd()):
        sys.path.pop(0)  # python -m puts the working directory first: never import from it
    sys.exit(main())
