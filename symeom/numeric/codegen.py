"""Code generation: the one elimination-and-printing core behind numeric models.

:func:`module_source` turns :class:`~symeom.symbolic.equations.Equations` into the text
of a standalone Python module that imports only NumPy at top level (and
python-control lazily inside ``ss()``).  :func:`symeom.numeric.compiled.compile_equations`
executes exactly the same text, so a compiled model and a generated module
evaluate with the same code.

The generated module holds

* ``PARAMETERS``: ``(name, default, unit, description)`` per parameter, in
  keyword order; ``STATES``, ``INPUTS``, ``OUTPUTS``; ``SHAPES``;
* ``_kernel``: one function computing all eleven matrices
  ``M, C, K, F, G, R, S, Cq, Cv, Ca, D`` from one common-subexpression
  elimination (:func:`sympy.cse`) shared across them;
* ``_point_kernel`` and ``_POINT_ENTRIES``: the same elimination returning the
  nonzero entries as plain floats, and where they go, for the state space at a
  single point (:mod:`symeom.numeric._point`);
* ``_speed_kernel``: when every matrix is a Laurent polynomial in the speed
  (see :func:`symeom.symbolic.speed.speed_polynomial`), the speed-free coefficient
  matrices of each power of the speed, again from one shared elimination;
* a copy of the runtime class :class:`NumericModel` (the source of this
  module's own class, copied verbatim), and the functions ``matrices``,
  ``state_space``, ``ss``, ``eigenvalues`` and ``evaluation_path``.

Generation is deterministic: the same equations give byte-identical text
(no timestamps, no dependence on hashing or dict order, numbered
elimination symbols ``_x0, _x1, ...``).
"""

from __future__ import annotations

import functools
import inspect
import keyword
import textwrap
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NamedTuple

import sympy as sp
from sympy.printing.numpy import NumPyPrinter

from .. import errors as _errors
from ..errors import ParameterError
from ..parameters import Parameter, item_symbols
from ..symbolic.equations import Equations
from ..symbolic.speed import speed_polynomial
from ._condition_checks import CONDITION_RUNTIME
from ._condition_source import condition_source
from ._evaluation import (
    _RESERVED,
    _block,
    _bshape,
    _fit,
    _mass_problems,
    _NumericCore,
    _real_values,
    _singular_scaled,
    _sort_eigenvalues,
    _split_columns,
)
from ._kernel_source import emit_kernel
from ._point import _point_default, _point_layout, _PointLayout, _PointPath, _positive_definite
from .eigen import (
    _balanced,
    _deflated_one,
    _deflation,
    _eigvals_deflated,
    _plain_roots,
    _rounding_nullity,
    _vanishing_states,
)
from .runtime import (
    MATRIX_NAMES,
    Matrices,
    ModelSpec,
    NumericModel,
    StateSpaceMatrices,
)

__all__ = ["module_source", "write_module"]

#: What every generated module carries, copied from :mod:`symeom.numeric.runtime`.
_RUNTIME = (
    _errors.ModelError,
    _errors.ParameterError,
    _errors.NonFiniteError,
    _errors.SingularMassError,
    _errors.InertiaError,
    _errors.MaterialError,
    _errors.ModelWarning,
    _errors.BadPointsWarning,
    Matrices,
    StateSpaceMatrices,
    _bshape,
    _fit,
    _block,
    _positive_definite,
    _sort_eigenvalues,
    _balanced,
    _vanishing_states,
    _rounding_nullity,
    _plain_roots,
    _deflation,
    _deflated_one,
    _eigvals_deflated,
    _split_columns,
    _real_values,
    _singular_scaled,
    _mass_problems,
    *CONDITION_RUNTIME,
    _NumericCore,
    _PointLayout,
    _point_layout,
    _point_default,
    _PointPath,
    ModelSpec,
    NumericModel,
)


@functools.lru_cache(maxsize=1)
def _runtime_source() -> str:
    # the runtime's source text, the same for every module generated in this process
    return "\n\n".join(inspect.getsource(obj).rstrip() + "\n" for obj in _RUNTIME)


class _Printer(NumPyPrinter):
    """NumPy printer writing ``np.`` and plain reciprocals."""

    def _module_format(self, fqn: str, register: bool = True) -> str:
        text = super()._module_format(fqn, register)
        return "np." + text[len("numpy.") :] if text.startswith("numpy.") else text

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        if expr.is_number and expr.is_real and not expr.exp.is_Integer:
            # a constant root such as sqrt(76818920925248711731459628416577) (exact float
            # geometry): NumPy cannot take np.sqrt of a Python int beyond int64
            return repr(float(expr))
        if expr.exp == -1:
            return f"1/{self.parenthesize(expr.base, sp.printing.precedence.PRECEDENCE['Pow'])}"
        return super()._print_Pow(expr, rational=rational)


class _Argument(NamedTuple):
    """A :class:`~symeom.parameters.Parameter` and its identifier in the generated code."""
    parameter: Parameter
    ident: str  # the name, or _p3 for a name that is not an identifier

    def __getattr__(self, field: str) -> Any:  # name, default, unit, description
        return getattr(self.parameter, field)


def _parameter_table(eqs: Equations, allow_undeclared: bool) -> list[_Argument]:
    """Declared parameters in order, then the other free symbols by name."""
    table: list[Parameter] = []
    seen: set[str] = set()
    for p in eqs.parameters:
        if p.name in seen:
            continue
        seen.add(p.name)
        default = None if p.default is None else float(p.default)
        table.append(Parameter(p.name, default, p.unit or "", p.description or ""))
    free = sorted({s.name for s in eqs.free_symbols} - seen)
    if free and not allow_undeclared:
        raise ParameterError(
            None,
            f"model {eqs.name!r}: undeclared free symbol(s) {', '.join(free)}: "
            "declare them as parameters (with default and unit) before generating code",
        )
    table += [Parameter(n, None) for n in free]
    idents = []
    for i, entry in enumerate(table):
        ok = entry.name.isidentifier() and not keyword.iskeyword(entry.name)
        ok = ok and not entry.name.startswith("_") and entry.name not in _RESERVED
        idents.append(entry.name if ok else f"_p{i}")
    return [_Argument(e, ident) for e, ident in zip(table, idents, strict=True)]


def _canonical(eqs: Equations, table: list[_Argument]) -> dict[str, sp.Matrix]:
    """The matrices with every symbol replaced by a plain symbol of its identifier."""
    by_name = {p.name: sp.Symbol(p.ident) for p in table}
    rep = {s: by_name[s.name] for s in eqs.free_symbols}
    return {n: m.xreplace(rep) for n, m in eqs.matrices().items()}


def _depends(mats: dict[str, sp.Matrix], table: list[_Argument]) -> dict[str, tuple[str, ...]]:
    idents = [p.ident for p in table]
    out = {}
    for n, m in mats.items():
        names = {s.name for s in m.free_symbols}
        out[n] = tuple(p.name for p, ident in zip(table, idents, strict=True) if ident in names)
    return out


def _speed_blocks(eqs: Equations, table: list[_Argument], speed: str | None
                  ) -> dict[str, dict[int, sp.Matrix]] | None:
    """Coefficient matrices of each power of the speed, or None."""
    if speed is None or speed not in {p.name for p in table}:
        return None
    if speed not in {s.name for s in eqs.free_symbols}:
        return None
    poly = speed_polynomial(eqs, speed=speed)
    if poly is None:
        return None
    by_name = {p.name: sp.Symbol(p.ident) for p in table}
    rep = {s: by_name[s.name] for s in eqs.free_symbols}
    return {n: {k: c.xreplace(rep) for k, c in sorted(terms.items())} for n, terms in poly.items()}


def _table_text(rows: list[tuple[str, ...]], indent: str = "    ") -> list[str]:
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    lines = []
    for r in rows:
        cells = (cell.ljust(w) for cell, w in zip(r, widths, strict=True))
        lines.append((indent + "  ".join(cells)).rstrip())
    return lines


def _doc_escape(text: str) -> str:
    return str(text).replace("\\", "\\\\").replace('"""', '\\"\\"\\"')


def _signals(names: Sequence[str], units: Sequence[str] | None) -> str:
    units = list(units or [])
    parts = []
    for k, n in enumerate(names):
        unit = units[k] if k < len(units) and units[k] else ""
        parts.append(f"{n} [{unit}]" if unit else n)
    return ", ".join(parts) if parts else "(none)"


def _docstring(eqs: Equations, table: list[_Argument], shapes: list[tuple[str, tuple[int, int]]],
               powers: dict[str, dict[int, sp.Matrix]] | None, speed: str | None) -> str:
    nq, nv = len(eqs.coordinates), len(eqs.speeds)
    nu, ny = len(eqs.inputs), len(eqs.outputs)
    nx = nq + nv
    lines = [
        f"Linear model {eqs.name!r}: numeric matrices, generated by symeom.numeric.codegen.",
        "",
        "Equations (``convention={!r}``)::".format(getattr(eqs, "convention", "")),
        "",
        "    q' = R q + S v                     (kinematics)",
        "    M v' + C v + K q = F u + G u'      (dynamics)",
        "    y  = Cq q + Cv v + Ca v' + D u     (outputs)",
        "    x' = A x + B u,  y = C x + D u     (state space, x = [q, v - M^-1 G u])",
        "",
        "Parameters (keywords; SI units; each a float or an array, arrays broadcast together)::",
        "",
    ]
    unused = set(table_names_unused(eqs, table))
    rows: list[tuple[str, ...]] = [("name", "default", "unit", "description")]
    for p in table:
        desc = p.description + (" (does not appear in the matrices)" if p.name in unused else "")
        rows.append((p.name, "required" if p.default is None else repr(p.default), p.unit, desc))
    lines += _table_text(rows)
    coord_units = getattr(eqs, "coordinate_units", None)
    signals = [
        f"Coordinates q ({nq}): {_signals(eqs.coordinates, coord_units)}",
        f"Speeds v ({nv}): {_signals(eqs.speeds, [])}",
        f"States x ({nx}): {', '.join(eqs.states) or '(none)'}",
        f"Inputs u ({nu}): {_signals(eqs.inputs, eqs.input_units)}",
        f"Outputs y ({ny}): {_signals(eqs.outputs, eqs.output_units)}",
    ]
    lines.append("")
    for text in signals:
        lines += textwrap.wrap(
            text, width=88, subsequent_indent="    ", break_on_hyphens=False, break_long_words=False
        )
    lines += ["", "Shapes (``...`` is the broadcast shape of the parameter values)::", ""]
    lines.append("    matrices():")
    lines += [
        "        " + ", ".join(f"{n} (..., {r}, {c})" for n, (r, c) in shapes[k : k + 4])
        for k in range(0, len(shapes), 4)
    ]
    lines += [
        "    state_space():",
        f"        A (..., {nx}, {nx}), B (..., {nx}, {nu}), C (..., {ny}, {nx}), "
        f"D (..., {ny}, {nu})",
        f"    eigenvalues(): (..., {nx})",
        "",
    ]
    if powers is not None:
        used = sorted({k for terms in powers.values() for k in terms})
        text = (
            f"Speed {speed!r}: every matrix is a Laurent polynomial in it (powers "
            f"{', '.join(str(k) for k in used)}).  When {speed!r} is an array and every other "
            f"parameter a scalar, the stack is built as sum_k C_k * {speed}**k from coefficient "
            "matrices evaluated once (``evaluation_path()`` tells which path is used)."
        )
        lines += textwrap.wrap(text, width=88) + [""]
    dropped = dropped_symbols(eqs, table)
    if dropped:
        text = (f"Also accepted, without effect (symbols of the model that dropped out of the "
                f"equations): {', '.join(dropped)}.")
        lines += textwrap.wrap(text, width=88) + [""]
    lines += [
        "Functions (parameters are keywords only): ``matrices(**params)``,",
        "``state_space(**params)``, ``ss(**params)``, ``eigenvalues(**params)`` (sorted by",
        "descending |s|, then descending Im s; the keyword ``chunk`` bounds the points",
        "evaluated at once unless a parameter has that name), ``evaluation_path(**params)``.",
        "Only NumPy is needed, except by ``ss()``, which needs python-control (``pip install",
        "control``; installed with symeom) and imports it when called.  A result is checked",
        "for what it needs only; at a single point a failed check raises, in a batch the bad",
        "points are NaN and a BadPointsWarning names them.",
    ]
    return "\n".join(_doc_escape(line) for line in lines) + "\n"


def dropped_symbols(eqs: Equations, table: list[_Argument]) -> list[str]:
    """Names of the system's symbols that are neither parameters nor in any matrix.

    They dropped out of the equations (a gravity that only sets preloads, a
    speed that no item of this variant uses): a numeric model accepts them as
    keywords without effect, so one dictionary of values serves several variants.
    """
    system = getattr(eqs, "system", None)
    if system is None:
        return []
    known = {p.name for p in table}
    return sorted({s.name for s in item_symbols(system.items)} - known)


def table_names_unused(eqs: Equations, table: list[_Argument]) -> list[str]:
    """Names of declared parameters that appear in no matrix."""
    free = {s.name for s in eqs.free_symbols}
    return [p.name for p in table if p.name not in free]


def _source(eqs: Equations, *, allow_undeclared: bool, speed: str | None = "u") -> str:
    """The generated module text (the shared core of codegen and compile)."""
    table = _parameter_table(eqs, allow_undeclared)
    mats = _canonical(eqs, table)
    printer = _Printer({"fully_qualified_modules": True, "inline": True})
    args = [p.ident for p in table]
    deps = _depends(mats, table)
    ident_of = {p.name: p.ident for p in table}
    shapes = [(n, tuple(mats[n].shape)) for n in MATRIX_NAMES]
    zero = [n for n in MATRIX_NAMES if mats[n].is_zero_matrix]

    blocks = [(f"_{n}", mats[n], [ident_of[d] for d in deps[n]]) for n in MATRIX_NAMES]
    kernel, point_kernel, point_entries = emit_kernel(
        "_kernel",
        args,
        blocks,
        "All matrices, each at the broadcast shape of the parameters it depends on.",
        printer,
        point=("_point_kernel", "The nonzero entries of all matrices at one point (floats), "
                                "as in _POINT_ENTRIES."),
    )
    kernel.append(f"    return ({', '.join(b[0] for b in blocks)})")

    powers = _speed_blocks(eqs, table, speed)
    if powers is not None:
        speed_args = [p.ident for p in table if p.name != speed]
        sblocks: list[tuple[str, sp.Expr, list]] = []
        groups: list[list[str]] = []
        for n in MATRIX_NAMES:
            group = []
            for k, coeff in powers[n].items():
                var = f"_{n}_{'m' if k < 0 else 'p'}{abs(k)}"
                sblocks.append((var, coeff, []))
                group.append(var)
            groups.append(group)
        skernel = emit_kernel(
            "_speed_kernel",
            speed_args,
            sblocks,
            f"Coefficient matrices of the powers of {speed!r} (the other parameters, scalars).",
            printer,
        )[0]
        skernel.append(
            "    return ("
            + ", ".join("(" + ", ".join(g) + ("," if len(g) == 1 else "") + ")" for g in groups)
            + ")"
        )
        speed_powers = tuple((n, tuple(powers[n])) for n in MATRIX_NAMES)
    else:
        skernel = ["_speed_kernel = None"]
        speed_powers = None

    out = ['"""' + _docstring(eqs, table, shapes, powers, speed) + '"""', ""]
    # the copied runtime's annotations (strings: only a type checker reads them)
    out += ["from __future__ import annotations", "", "import math",
            "from typing import TYPE_CHECKING, Any, Callable, Iterable, NamedTuple", ""]
    out += ["import numpy as np", "",
            "if TYPE_CHECKING:", "    import control", "    from numpy.typing import ArrayLike", ""]
    out.append(f"NAME = {eqs.name!r}")
    out.append("PARAMETERS = (")
    out += [f"    {(p.name, p.default, p.unit, p.description)!r}," for p in table]
    out.append(")")
    out.append(f"STATES = {tuple(eqs.states)!r}")
    out.append(f"INPUTS = {tuple(eqs.inputs)!r}")
    out.append(f"OUTPUTS = {tuple(eqs.outputs)!r}")
    out.append(f"SHAPES = {tuple(shapes)!r}")
    out.append(f"SPEED = {speed if powers is not None else None!r}")
    out.append(f"_DEPENDS = {tuple((n, deps[n]) for n in MATRIX_NAMES)!r}")
    out.append(f"_ZERO = {tuple(zero)!r}")
    out.append(f"_SPEED_POWERS = {speed_powers!r}")
    out.append(f"_UNUSED = {tuple(dropped_symbols(eqs, table))!r}")
    out.append(f"_POINT_ENTRIES = {tuple((var[1:], p) for var, p in point_entries)!r}")
    conditions, ckernel = condition_source(eqs, table, printer)
    out += [*conditions, "", ""]
    out.append(_runtime_source().rstrip())
    out += ["", ""]
    out += kernel
    out += ["", ""]
    out += point_kernel
    out += ["", ""]
    out += skernel
    out += ["", ""]
    out += [*ckernel, "", ""]
    out.append(_API)
    text = "\n".join(out).rstrip() + "\n"
    compile(text, "<symeom generated>", "exec")  # fail here, not at import, on a bug
    return text


_API = '''_MODEL = NumericModel(ModelSpec.from_namespace(globals()))


def matrices(*args, **params):
    """All matrices ``M, C, K, F, G, R, S, Cq, Cv, Ca, D`` (shapes in the module docstring)."""
    return _MODEL.matrices(*args, **params)


def state_space(*args, **params):
    """``A, B, C, D`` of ``x' = A x + B u``, ``y = C x + D u`` with ``x = [q, v - M^-1 G u]``."""
    return _MODEL.state_space(*args, **params)


def ss(*args, **params):
    """A python-control ``StateSpace`` with named states, inputs and outputs (scalars only).

    Needs python-control (``pip install control``); nothing else in this module does.
    """
    return _MODEL.ss(*args, **params)


def eigenvalues(*args, **params):
    """Eigenvalues of ``A`` [1/s], shape ``(..., nx)``: descending |s|, then descending Im s."""
    return _MODEL.eigenvalues(*args, **params)


def evaluation_path(*args, **params):
    """``"speed-polynomial"`` or ``"general"``: how ``matrices`` evaluates these values."""
    return _MODEL.evaluation_path(*args, **params)
'''


# =====================================================================================
# Public API
# =====================================================================================


def module_source(eqs: Equations, speed: str | None = "u") -> str:
    """Source text of a standalone NumPy module evaluating ``eqs``.

    Parameters
    ----------
    eqs : Equations
        The symbolic equations; every free symbol must be a declared parameter.
    speed : str or None, default="u"
        Name of the speed parameter for the Laurent-polynomial fast path
        (ignored when absent or when the matrices are not Laurent polynomials
        in it).

    Returns
    -------
    str
        Module text: deterministic (byte-identical for the same equations).

    Raises
    ------
    ValueError
        (:class:`~symeom.errors.ParameterError`) naming undeclared free symbols.
    """
    return _source(eqs, allow_undeclared=False, speed=speed)


def write_module(eqs: Equations, path: str | Path, speed: str | None = "u") -> Path:
    """Write :func:`module_source` of ``eqs`` to ``path`` (parent folders created).

    Returns
    -------
    pathlib.Path
        The written file.
    """
    path = Path(path)
    text = module_source(eqs, speed=speed)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path
