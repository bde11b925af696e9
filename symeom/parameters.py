"""Model parameters: names, defaults, units, and the choice of which are symbols.

Every model in ``models/`` follows one contract::

    def half_car(symbolic=("u",), **values) -> System

``values`` override the defaults; names listed in ``symbolic`` (or
``symbolic="all"``) become SymPy symbols of that name.  The numbers the model
was built with are remembered on the :class:`~symeom.symbolic.system.System`, so that a
compiled model can use them as defaults.
"""

from __future__ import annotations

import math
import random
import re
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction
from functools import lru_cache
from numbers import Number
from typing import Any, NoReturn

import numpy as np
import sympy as sp

from .errors import FieldError, ModelError, NonFiniteError, ParameterError


@dataclass(frozen=True)
class Parameter:
    """One model parameter.

    Parameters
    ----------
    name : str
        Keyword name (also the SymPy symbol name).
    default : float or None
        Default value in SI units (None: a value must always be given).
    unit : str
        Unit, e.g. ``"kg"``, ``"N/m"``, ``"m/s"``.
    description : str
        What the parameter is.
    """

    name: str
    default: float | None
    unit: str = ""
    description: str = ""

    @property
    def symbol(self) -> sp.Symbol:
        """The SymPy symbol of this parameter (real)."""
        return sp.Symbol(self.name, real=True)


def _describe(value: object) -> str:
    """A short description of a rejected value for error messages."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


#: Floats within this many units in the last place of a short rational become it.
FLOAT_ULPS = 8


def _simplest_between(ln: int, ld: int, hn: int, hd: int) -> tuple[int, int]:
    """The fraction with the smallest denominator in ``[ln/ld, hn/hd]`` (``0 < ln/ld``), by
    continued fractions: ``(numerator, denominator)``."""
    # convergents h/k of the common continued-fraction prefix of both ends
    h0, h1, k0, k1 = 0, 1, 1, 0
    while True:
        a, r = divmod(ln, ld)
        if r == 0 or (a + 1) * hd <= hn:  # an integer a or a + 1 lies in [lo, hi]
            a = a if r == 0 else a + 1
            return a * h1 + h0, a * k1 + k0
        h0, h1, k0, k1 = h1, a * h1 + h0, k1, a * k1 + k0
        # both ends lie in (a, a + 1): continue with the reciprocals of their remainders
        ln, ld, hn, hd = hd, hn - a * hd, ld, r


@lru_cache(maxsize=4096)
def exact_float(number: float) -> sp.Rational:
    """The exact rational a float stands for: the simplest one within a few ulps.

    A decimal input is its decimal (``1.189 -> 1189/1000``), also after float
    arithmetic (``1.189 + 0.3 -> 1489/1000``, not ``1.4889999999999999``);
    a transcendental value (``sin(0.314...)``) becomes a rational of about eight
    digits over eight digits within ``FLOAT_ULPS`` ulps (relative 2e-15) of
    it: the float's information, no more, so that the exact algebra stays
    cheap.  ``number`` must be finite.
    """
    if number.is_integer():
        return sp.Integer(int(number))
    return sp.Rational(*exact_ratio(number))


def exact_ratio(number: float) -> tuple[int, int]:
    """:func:`exact_float` as ``(numerator, denominator)`` in lowest terms (Python ints),
    for callers that build SymPy's internal rationals directly (``number`` finite)."""
    if number.is_integer():
        return int(number), 1
    text = repr(number)
    if len(text.lstrip("-").replace(".", "").lstrip("0")) <= 12 and "e" not in text:
        whole, _, frac = text.partition(".")  # a short decimal is what was meant
        p, q = int(whole + frac), 10 ** len(frac)
        g = math.gcd(p, q)
        return p // g, q // g
    x = abs(number)
    n, d = x.as_integer_ratio()  # exact: d and the ulp's denominator are powers of two
    tn, td = (FLOAT_ULPS * math.ulp(x)).as_integer_ratio()
    D = max(d, td)
    n, tn = n * (D // d), tn * (D // td)
    if n - tn <= 0:
        p, q = x.as_integer_ratio()
    else:
        p, q = _simplest_between(n - tn, D, n + tn, D)
    sp_, sq = _decimal_ratio(text.lstrip("-"))
    if sq < q:
        p, q = sp_, sq
    return (-p if number < 0 else p), q


def _decimal_ratio(text: str) -> tuple[int, int]:
    """``(p, q)`` in lowest terms of a decimal in ``repr`` form (``"1.5e-07"``, ``"12.25"``)."""
    mantissa, _, exponent = text.partition("e")
    whole, _, frac = mantissa.partition(".")
    p, q = int(whole + frac), 10 ** len(frac)
    e = int(exponent) if exponent else 0
    if e >= 0:
        p *= 10 ** e
    else:
        q *= 10 ** -e
    g = math.gcd(p, q)
    return p // g, q // g


def exact_floats(expr: sp.Expr) -> sp.Expr:
    """``expr`` with every ``sympy.Float`` replaced by :func:`exact_float` of it."""
    floats = expr.atoms(sp.Float)
    return expr.xreplace({f: exact_float(float(f)) for f in floats}) if floats else expr


def to_number(value: Any, item: str | None = None, field: str = "value",
              error: type[ModelError] | None = None) -> sp.Expr:
    """A parameter value as a model computes with it: a float stays a float.

    Floats (Python, NumPy) become ``sympy.Float``, so that functions of them
    evaluate at once (``sympy.sin(0.3) -> 0.2955...``) instead of staying
    ``sin(3/10)``; they become exact rationals when they enter an item
    (:func:`to_sympy`).  Everything else is :func:`to_sympy`: ints, Fractions,
    ``sympy.Rational`` and expressions such as ``sympy.pi / 4`` stay exact.
    """
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, float | np.floating) and not isinstance(value, bool):
        number = float(value)
        if not math.isfinite(number):
            raise NonFiniteError(item, f"{field} is not finite: {number!r}")
        return sp.Float(number)
    return to_sympy(value, item, field, error)


def to_sympy(value: Any, item: str | None = None, field: str = "value",
             error: type[ModelError] | None = None) -> sp.Expr:
    """Convert a real number or SymPy expression to an exact SymPy object.

    Python floats (and ``sympy.Float`` inside expressions) become the exact
    rational they stand for (:func:`exact_float`: ``1.189 -> 1189/1000``), so
    that the symbolic algebra stays exact and zero tests are reliable.

    Parameters
    ----------
    value : int, float, numpy real scalar (or 0-d array), Fraction, Decimal or sympy.Expr
        The value.  Strings are refused, never parsed: make a symbol with
        ``sympy.Symbol(name, real=True)`` instead.
    item : str or None
        Owner of the value (item or model name), for error messages.
    field : str
        Name of the field or parameter, for error messages.
    error : type
        The :class:`ModelError` subclass raised for a value of the wrong kind
        (default :class:`FieldError`).

    Raises
    ------
    FieldError (or ``error``)
        For a string, bool, complex number, array, sequence, matrix or a SymPy
        object that is not a scalar expression.
    NonFiniteError
        For NaN or infinity.
    """

    error = FieldError if error is None else error

    def bad(what: str, hint: str = "") -> ModelError:
        return error(item, f"{field} must be a real number or SymPy expression, got {what}"
                           + (f"; {hint}" if hint else ""))

    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, sp.Rational):  # exact numbers as they are (the common case)
        return value
    if isinstance(value, sp.Float) and value.is_finite:  # a float parameter
        return exact_float(float(value))
    if isinstance(value, sp.Basic):
        return _expression(value, item, field, bad)
    if isinstance(value, str):
        return _refuse_string(value, bad)
    if isinstance(value, bool | np.bool_):
        raise bad(f"the boolean {value!r}")
    if isinstance(value, int | np.integer):
        return sp.Integer(int(value))
    if isinstance(value, complex | np.complexfloating):
        raise bad(f"the complex number {value!r}", "complex values are not supported")
    if isinstance(value, float | np.floating):
        number = float(value)
        if not math.isfinite(number):
            raise NonFiniteError(item, f"{field} is not finite: {number!r}")
        return exact_float(number)
    if isinstance(value, Fraction):
        return sp.Rational(value.numerator, value.denominator)
    if isinstance(value, Decimal):
        if not value.is_finite():
            raise NonFiniteError(item, f"{field} is not finite: {value!r}")
        return sp.Rational(str(value))
    if isinstance(value, np.ndarray):
        raise bad(f"an array of shape {value.shape}", "give a single number")
    if isinstance(value, Number):  # other real number types (numbers.Real)
        try:
            number = float(value)  # type: ignore[arg-type]  # complex fails: caught
        except (TypeError, ValueError):
            raise bad(f"{type(value).__name__} {_describe(value)}") from None
        if not math.isfinite(number):
            raise NonFiniteError(item, f"{field} is not finite: {value!r}")
        return sp.nsimplify(value, rational=True)
    if isinstance(value, list | tuple | dict | set):
        raise bad(f"a {type(value).__name__} {_describe(value)}", "give a single number")
    raise bad(f"{type(value).__name__} {_describe(value)}")


def _refuse_string(value: str, bad: Callable[[str, str], ModelError]) -> NoReturn:
    hint = "strings are not parsed"
    if value.isidentifier():
        hint += f"; for a symbol use sympy.Symbol({value!r}, real=True)"
    raise bad(f"the string {value!r}", hint)


def _expression(value: sp.Basic, item: str | None, field: str,
                bad: Callable[..., ModelError]) -> sp.Expr:
    """Checks of a SymPy value: a finite, real-valued scalar expression."""
    if isinstance(value, sp.MatrixBase | sp.matrices.MatrixExpr):
        raise bad(f"a {value.shape[0]}x{value.shape[1]} matrix", "give a single number")
    if not isinstance(value, sp.Expr) or isinstance(value, sp.Tuple):
        raise bad(f"the SymPy object {_describe(value)}")
    if value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise NonFiniteError(item, f"{field} is not finite: {value}")
    if value.has(sp.I) or value.is_extended_real is False:
        raise bad(f"the complex value {value}", "complex values are not supported")
    return exact_floats(value)


class ParameterSet(Mapping):
    """The resolved parameters of one model build.

    Indexing by name gives the value to build the model with: a SymPy symbol
    for symbolic parameters, otherwise the number as given: a float as a
    ``sympy.Float`` (so that ``sympy.sin`` of it is a number at once; it becomes
    an exact rational where it enters an item), an exact value (int,
    ``Rational``, ``sympy.pi / 4``) as it is.

    Parameters
    ----------
    spec : sequence of Parameter
        The model's parameters with their defaults.
    symbolic : iterable of str or "all"
        Names that become symbols.
    values : mapping
        Overrides of the defaults: real numbers or SymPy expressions (strings,
        complex numbers, arrays, NaN and infinity are refused with a
        :class:`~symeom.errors.ParameterError` or
        :class:`~symeom.errors.NonFiniteError` naming the parameter).
    model : str
        Model name, for error messages.
    """

    def __init__(
        self,
        spec: Iterable[Parameter],
        symbolic: Iterable[str] | str = (),
        values: Mapping | None = None,
        model: str = "model",
    ):
        self.spec = {p.name: p for p in spec}
        values = dict(values or {})
        unknown = sorted(set(values) - set(self.spec))
        if unknown:
            raise ParameterError(
                model,
                f"unknown parameter(s) {', '.join(unknown)}; "
                f"known: {', '.join(self.spec)}",
            )
        if isinstance(symbolic, str):
            symbolic = list(self.spec) if symbolic == "all" else [symbolic]
        symbolic = list(symbolic)
        bad = sorted(set(symbolic) - set(self.spec))
        if bad:
            raise ParameterError(
                model, f"cannot make unknown parameter(s) symbolic: {', '.join(bad)}"
            )
        self.symbolic = tuple(n for n in self.spec if n in symbolic)
        self.defaults: dict[str, float | None] = {}
        self._values: dict[str, sp.Basic] = {}
        for name, p in self.spec.items():
            given = to_number(values.get(name, p.default), model, f"parameter {name!r}",
                              ParameterError)
            if name in self.symbolic:
                self._values[name] = p.symbol
                self.defaults[name] = p.default if given.free_symbols else float(given)
            else:
                self._values[name] = given

    def __getitem__(self, name: str) -> sp.Expr:
        return self._values[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)

    def parameters(self) -> list[Parameter]:
        """The symbolic parameters, with the numbers this build would use."""
        out = []
        for n in self.symbolic:
            p = self.spec[n]
            out.append(Parameter(p.name, self.defaults[n], p.unit, p.description))
        return out


_PLAIN_NAME = re.compile(r"[A-Za-z0-9_ .\-]*")
_TO_UNDERSCORE = str.maketrans(" -.", "___")


def signal_name(name: str) -> str:
    """A python-control friendly signal name: no spaces, dots or LaTeX.

    Letters, digits and underscores are kept, spaces, hyphens and dots become
    underscores, everything else is dropped; repeated underscores collapse and
    leading/trailing ones go (``"front wheel"`` and ``"front-wheel"`` both give
    ``"front_wheel"``, which is why :meth:`System.add` refuses such pairs).
    """
    if _PLAIN_NAME.fullmatch(name):  # ASCII letters, digits and separators: the common case
        s = name.translate(_TO_UNDERSCORE).strip("_")
    else:
        out = []
        for ch in name:
            if ch.isalnum() or ch == "_":
                out.append(ch)
            elif ch in " -.":
                out.append("_")
        s = "".join(out).strip("_")
    while "__" in s:
        s = s.replace("__", "_")
    return s or "signal"


def item_symbols(items: Iterable[object]) -> set[sp.Symbol]:
    """Every SymPy symbol held in the fields of ``items`` (of a System).

    Used to tell a model's own symbols, also those that dropped out of the
    equations (a gravity that only sets preloads, say), from unknown names.
    """
    out: set[sp.Symbol] = set()

    def visit(v: object) -> None:
        if isinstance(v, sp.Basic | sp.MatrixBase):
            out.update(v.free_symbols)
        elif isinstance(v, list | tuple | set | frozenset):
            for e in v:
                visit(e)
        elif isinstance(v, dict):
            for e in v.values():
                visit(e)

    for item in items:
        fields = getattr(item, "__dataclass_fields__", None)
        values = ([getattr(item, f) for f in fields] if fields
                  else list(getattr(item, "__dict__", {}).values()))
        for v in values:
            visit(v)
    return out


def numeric_point(symbols: Iterable[sp.Symbol], seed: int = 12345) -> dict:
    """Random values in [0.7, 1.3] for symbols: a generic point for rank and sign tests."""
    rng = random.Random(seed)
    return {s: rng.uniform(0.7, 1.3) for s in sorted(symbols, key=lambda s: s.name)}
