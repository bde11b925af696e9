"""The sub-commands of ``symeom``: models, derive, eig, codegen, study."""

from __future__ import annotations

import argparse
import itertools
import math
import os
import sys
import tempfile
import textwrap
import time
from pathlib import Path
from typing import Any

import numpy as np

from .. import catalog
from ..errors import InertiaError, ModelError, ParameterError
from ..symbolic.equations import Equations
from .formatting import (
    equations_latex,
    equations_markdown,
    equations_text,
    number,
    values_text,
)

__all__ = ["CliError", "cmd_codegen", "cmd_derive", "cmd_eig", "cmd_models", "cmd_report",
           "cmd_study", "parse_param", "run_report"]

#: points of one ``start:stop:step`` range
MAX_POINTS = 1_000_000
#: modal tables one ``eig`` call prints (the product of all ranges)
MAX_TABLES = 10_000


class CliError(ValueError):
    """A user error on the command line (printed as one line)."""


# ----------------------------------------------------------------------------- parameters
def parse_param(text: str) -> tuple[str, np.ndarray | float]:
    """``name=value`` or ``name=start:stop:step`` (stop included).

    Raises
    ------
    CliError
        For a malformed text, a value that is not finite, an empty range, a
        step that is not positive or a range of more than :data:`MAX_POINTS`.
    """
    name, eq, value = text.partition("=")
    name = name.strip()
    if not eq or not name:
        raise CliError(f"bad parameter '{text}': use name=value or name=start:stop:step")
    try:
        parts = [float(v) for v in value.split(":")]
    except ValueError:
        raise CliError(f"bad parameter value in '{text}': not a number") from None
    if not all(math.isfinite(v) for v in parts):
        raise CliError(f"bad parameter value in '{text}': not a finite number")
    if len(parts) == 1:
        return name, parts[0]
    if len(parts) != 3:
        raise CliError(f"bad range in '{text}': use name=start:stop:step")
    start, stop, step = parts
    if step <= 0:
        raise CliError(f"bad range in '{text}': the step must be positive")
    if stop < start:
        raise CliError(f"empty range in '{text}': stop {number(stop)} is below start "
                       f"{number(start)}")
    n = math.floor((stop - start) / step * (1 + 1e-12) + 1e-9) + 1
    if n > MAX_POINTS:
        raise CliError(f"range '{text}' has {n:.3g} points (limit {MAX_POINTS:,}): use a "
                       "larger step")
    return name, start + step * np.arange(n)


def _symbols(text: str | None) -> tuple[str, ...] | str | None:
    if text is None:
        return None
    if text.strip() == "all":
        return "all"
    return tuple(s.strip() for s in text.split(",") if s.strip())


def _units(spec: str) -> dict[str, str]:
    return {p.name: p.unit for p in catalog.model_parameters(spec)}


class ModelCall:
    """What the command line asks of a model: preset, values, symbols; and how to say it."""

    def __init__(self, args: Any, allow_ranges: bool = False):
        self.spec = args.model
        catalog.load_model(self.spec)  # unknown model or not a model function: say so first
        self.args = args
        params = [parse_param(p) for p in getattr(args, "param", [])]
        names = [n for n, _ in params]
        twice = sorted({n for n in names if names.count(n) > 1})
        if twice:
            raise CliError(f"parameter(s) given twice: {', '.join(twice)}")
        self.swept = {n: v for n, v in params if isinstance(v, np.ndarray)}
        self.fixed = {n: v for n, v in params if not isinstance(v, np.ndarray)}
        if self.swept and not allow_ranges:
            raise CliError(f"ranges are for 'symeom eig': give single values to "
                           f"'{args.command}' ({', '.join(self.swept)})")
        known = catalog.model_parameters(self.spec)
        if known:
            unknown = sorted(set(names) - {p.name for p in known})
            if unknown:
                raise CliError(f"unknown parameter(s) {', '.join(unknown)} for "
                               f"{self.spec}; known: {', '.join(p.name for p in known)}")
        self.preset = args.preset
        self.preset_values = self._preset_values()
        self.units = _units(self.spec)

    def _preset_values(self) -> dict[str, float]:
        if self.preset is None:
            return {}
        try:
            return catalog.contract(self.spec).preset_values(self.preset)
        except ParameterError as e:
            raise CliError(e.problem) from None

    def symbols(self, base: Any | None = None) -> tuple[str, ...] | str:
        """The symbolic names: asked (or the model's default), without the fixed values."""
        asked = _symbols(self.args.symbols)
        if asked is None:
            asked = catalog.default_symbolic(self.spec) if base is None else base
        if asked == "all":
            asked = tuple(p.name for p in catalog.model_parameters(self.spec)) or "all"
        if asked == "all":
            return "all"
        names = [n for n in asked if n not in self.fixed]
        return tuple(names + [n for n in self.swept if n not in names])

    def kwargs(self, symbolic: Any, **extra: float) -> dict[str, Any]:
        """Keyword arguments of the model function."""
        declared = catalog.contract(self.spec)
        accepted = declared.function_parameters
        takes_preset = declared.takes_preset
        values = dict(self.fixed)
        if self.preset is not None and not takes_preset:
            values = {**self.preset_values, **values}
        out: dict[str, Any] = {**values, **extra}
        if "symbolic" in accepted or any(p.kind == p.VAR_KEYWORD for p in accepted.values()):
            out["symbolic"] = symbolic
        elif self.args.symbols is not None:
            raise CliError(f"'{self.spec}' takes no 'symbolic' argument: --symbols cannot "
                           "apply to it")
        if self.preset is not None and takes_preset:
            out["preset"] = self.preset
        return out

    def equations(self, symbolic: Any, cache: bool) -> Equations:
        try:
            return catalog.load_equations(self.spec, convention=self.args.convention,
                                          cache=cache, **self.kwargs(symbolic))
        except ModelError:
            raise
        except TypeError as e:
            raise CliError(f"{self.spec}: {e}") from None

    def label(self) -> str:
        """``half_car_wings, preset C (mbc = 5 kg, ...), kf = 40000 N/m, eom convention``."""
        parts = [self.spec.replace("-", "_")]
        if self.preset is not None:
            shown = {k: v for k, v in self.preset_values.items() if k not in self.fixed}
            parts.append(f"preset {self.preset} ({values_text(shown, self.units)})")
        elif catalog.presets(self.spec):
            parts.append(f"no preset (--preset {', '.join(catalog.presets(self.spec))})")
        if self.fixed:
            parts.append(values_text(self.fixed, self.units))
        parts.append(f"{self.args.convention} convention")
        return ", ".join(parts)


# ----------------------------------------------------------------------------- commands
def cmd_models(args: argparse.Namespace) -> int:
    """``symeom models [MODEL]``."""
    names = catalog.model_names() if args.model is None else [args.model]
    if args.model is None:
        print("Installed models (symeom derive NAME; 'symeom models NAME' for the parameters).")
        print("A model file (my_car.py) works wherever a name does: it is Python and runs "
              "with your rights.\n")
    for name in names:
        info = catalog.describe_model(name)
        print(f"{info.name}: {info.description}")
        params = info.parameters
        sym = set(info.symbolic)
        if args.model is None:
            text = ", ".join(f"{p.name}{'*' if p.name in sym else ''}" for p in params)
            print(textwrap.fill(f"parameters: {text or '-'}", width=92,
                                initial_indent="  ", subsequent_indent="    "))
            if info.presets:
                print(f"  presets: {', '.join(info.presets)}")
            continue
        print("\n  name        default     unit        description")
        for p in params:
            star = " (symbolic by default)" if p.name in sym else ""
            print(f"  {p.name:<11} {number(p.default):<11} {p.unit or '-':<11} "
                  f"{p.description}{star}")
        for key, values in info.presets.items():
            print(f"  preset {key}: {values_text(values, _units(name))}")
    if args.model is None:
        print("\n(* = symbolic by default)")
    return 0


def cmd_derive(args: argparse.Namespace) -> int:
    """``symeom derive``: the closed-form equations."""
    call = ModelCall(args)
    eqs = call.equations(call.symbols(), cache=not args.no_cache)
    fmt = args.format or ("text" if sys.stdout.isatty() else "markdown")
    if fmt == "latex":
        print(equations_latex(eqs, exact=args.exact))
    elif fmt == "markdown":
        print(equations_markdown(eqs, exact=args.exact, state_space=args.state_space,
                                 title=call.label()))
    else:
        print(equations_text(eqs, exact=args.exact, state_space=args.state_space,
                             title=call.label()))
    print(f"\n(derived in {eqs.derivation_seconds:.2f} s)")
    return 0


def _check_swept_masses(call: ModelCall) -> None:
    """Negative masses or inertias anywhere in the ranges: refused as the Python API does.

    A body's mass and inertia are affine in the parameters of the models, so the ends
    of each range are the points to check; the model is built (not derived) there with
    the swept values as numbers.
    """
    names = list(call.swept)
    if not names or len(names) > 4:
        return
    ends = [(float(v[0]), float(v[-1])) for v in call.swept.values()]
    for corner in itertools.product(*ends):
        point = dict(zip(names, corner, strict=True))
        symbols = tuple(n for n in call.symbols() if n not in point) \
            if call.symbols() != "all" else "all"
        if symbols == "all":
            continue
        try:
            system = catalog.build(call.spec, **call.kwargs(symbols, **point))
        except ModelError as e:
            raise CliError(f"at {values_text(point, call.units)}: {e}") from None
        for body in system.bodies:
            for what, value in (("mass", body.mass),) + tuple(
                    (f"inertia {axis}", i) for axis, i in zip(("Ixx", "Iyy", "Izz"),
                                                           body.inertia, strict=True)):
                if not getattr(value, "free_symbols", None) and float(value) < 0:
                    raise InertiaError(body.name, f"negative {what} {number(float(value))} at "
                                                  f"{values_text(point, call.units)}")


def cmd_eig(args: argparse.Namespace) -> int:
    """``symeom eig``: modal tables over parameter values, each labelled with them."""
    from ..analysis import modal_table

    call = ModelCall(args, allow_ranges=True)
    total = math.prod(v.size for v in call.swept.values()) if call.swept else 1
    if total > MAX_TABLES:
        raise CliError(f"the ranges give {total:,} parameter points, one table each (limit "
                       f"{MAX_TABLES:,}): use larger steps")
    _check_swept_masses(call)
    eqs = call.equations(call.symbols(), cache=not args.no_cache)
    num = eqs.compile()
    defaults = {p.name: p.default for p in num.parameters}
    for p in num.parameters:  # units of a model file without a PARAMETERS tuple
        call.units.setdefault(p.name, p.unit)
    swept = list(call.swept)
    label = call.label()
    print(f"# {label}; every other parameter at the model's default "
          f"(symeom models {call.spec})")
    tables = 0
    for values in itertools.product(*(call.swept[n] for n in swept)):
        point = dict(zip(swept, (float(v) for v in values), strict=True))
        at = {**{k: v for k, v in defaults.items() if k not in point}, **point}
        table = modal_table(num, params=point)
        where = f"at {values_text(at, call.units)}" if at else "all parameters as numbers"
        if args.format == "markdown":
            print(f"\n**{label}, {where}**\n")
            print(table.to_markdown())
        else:
            body = repr(table).splitlines()[1:-2]
            print(f"\n{where}:")
            print("\n".join(body))
        tables += 1
    if args.format != "markdown":
        print("\n(real roots have no omega_n, zeta or period: NaN; a negative tau is an "
              "unstable root)")
    return 0


def _codegen_target(args: argparse.Namespace, name: str) -> Path:
    """The module file: the one named by ``-o`` (replaced), or a new ``./<name>.py``.

    Checked (by creating and removing a temporary file beside it; missing folders are
    created) before anything is derived.
    """
    if args.output:
        out = Path(args.output).expanduser()
        if out.is_dir():
            raise CliError(f"-o {args.output} is a folder: name the module file "
                           f"(e.g. {out / (name + '.py')})")
    else:
        out = Path(f"{name}.py")
        if out.exists():
            raise CliError(f"{out} exists and was not named: give -o {out} to replace it, "
                           "or -o another file")
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=out.parent, prefix=f".{out.name}.", suffix=".tmp")
        os.close(fd)
        os.unlink(probe)
    except OSError as e:
        raise CliError(f"cannot write {out}: {e.strerror or e}") from None
    return out


def cmd_codegen(args: argparse.Namespace) -> int:
    """``symeom codegen``: one standalone module (or ``--all`` of ``codegen/``)."""
    from ..numeric import write_module

    if args.all:
        for path in catalog.regenerate_codegen(args.root):
            print(path)
        return 0
    if args.model is None:
        raise CliError("codegen needs a MODEL (or --all)")
    call = ModelCall(args)
    leaf = Path(call.spec.partition(":")[2] or call.spec.partition(":")[0]).stem
    leaf = leaf.replace("-", "_").rpartition(".")[2]
    out = _codegen_target(args, leaf + (f"_{call.preset}" if call.preset else ""))
    t0 = time.perf_counter()
    eqs = call.equations(call.symbols(base="all"), cache=not args.no_cache)
    write_module(eqs, out, speed=eqs.speed)
    free = {s.name for s in eqs.free_symbols}
    names = [p.name for p in eqs.parameters if p.name in free]
    print(f"wrote {out} ({call.label()}; {time.perf_counter() - t0:.1f} s)")
    if names:
        print(f"  keyword parameters: {', '.join(names)} (defaults as the model's)")
    else:
        print("  no parameters: every number is fixed in the module (--symbols all keeps "
              "them as keywords)")
    print(f"  use: import {out.stem}; {out.stem}.eigenvalues(...); {out.stem}.ss(...) needs "
          "python-control")
    return 0


def cmd_study(args: argparse.Namespace) -> int:
    """``symeom study half-car-wings|active-wings --out DIR``."""
    from ..studies import active_wings, half_car_wings

    runs = {"half-car-wings": half_car_wings.study_run, "active-wings": active_wings.study_run}
    name = args.name.replace("_", "-")
    if name not in runs:
        raise CliError(f"unknown study '{args.name}' (available: {', '.join(runs)})")
    result = runs[name](args.out, quick=args.quick, progress=not args.no_progress,
                       cache=not args.no_cache)
    for line in result.headlines:
        print(f"  {line}")
    print(f"report written to {result.path} ({result.seconds:.0f} s)")
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    """``symeom report MODEL --out DIR``: the report of any model."""
    res = run_report(args)
    for c in res.crossings:
        print(f"  crossing: {c.parameter} = {c.value:.6g} ({c.direction}, {c.kind}"
              + (f", {c.frequency_hz:.4g} Hz" if c.kind == "oscillatory" else "") + ")")
    print(f"report written to {Path(check_path(args.out)) / 'report.html'} "
          f"({res.seconds:.1f} s)")
    return 0


def run_report(args: argparse.Namespace) -> Any:
    """What ``symeom report`` computes and writes; the :class:`ModelReport`."""
    import inspect

    from ..studies.model_report import default_sweep, report
    from ..studies.output import check_output_folder

    call = ModelCall(args, allow_ranges=True)
    if len(call.swept) > 1:
        raise CliError(f"report sweeps one quantity: give one range, not "
                       f"{', '.join(call.swept)}")
    check_output_folder(args.out, "symeom-report.json", legacy=False, what="symeom report")
    module = catalog.model_module(call.spec)
    name: str | None
    values: np.ndarray | None
    if call.swept:
        name, values = next(iter(call.swept.items()))
    else:
        name, values = default_sweep(module, quick=args.quick)
        if name in call.fixed or (name and name not in {
                p.name for p in catalog.model_parameters(call.spec)}):
            name, values = None, None
    symbols = call.symbols()
    if name is not None and symbols != "all" and name not in symbols:
        symbols = (*symbols, name)
    try:
        eqs = call.equations(symbols, cache=not args.no_cache)
    except ModelError:
        if name is None or call.swept:
            raise
        name, values = None, None  # the argument cannot be a symbol (a mesh size): one point
        eqs = call.equations(call.symbols(), cache=not args.no_cache)
    if name is not None and not call.swept and name not in {s.name for s in eqs.free_symbols}:
        name, values = None, None  # the equations do not depend on the argument: one point
    fn = catalog.load_model(call.spec)
    chooser = getattr(module, f"{fn.__name__}_coordinates", None)
    coordinates = None
    if chooser is not None and eqs.system is not None and \
            len(inspect.signature(chooser).parameters) == 1:
        coordinates = chooser(eqs.system)
    return report(eqs, sweep={name: values} if name else None, out=args.out,
                  quick=args.quick, coordinates=coordinates, progress=not args.no_progress,
                  label=call.label())


def check_path(out: str) -> Path:
    """Where ``--out`` writes (a symbolic link followed)."""
    p = Path(out).expanduser().absolute()
    return p.resolve() if p.is_symlink() else p
