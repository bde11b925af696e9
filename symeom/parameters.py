"""Model parameters: names, defaults, units, and the choice of which are symbols.

Every model in ``models/`` follows one contract::

    def half_car(symbolic=("u",), **values) -> System

``values`` override the defaults; names listed in ``symbolic`` (or
``symbolic="all"``) become SymPy symbols of that name.  The numbers the model
was built with are remembered on the :class:`~symeom.symbolic.system.System`, so that a
compiled model can use them as defaults.
"""

from __future__ import annotations

import random
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from numbers import Number

import sympy as sp

from .errors import ParameterError


@dataclass(frozen=True)
class Parameter:
    """One model parameter.

    Parameters
    ----------
    name : str
        Keyword name (also the SymPy symbol name).
    default : float
        Default value in SI units.
    unit : str
        Unit, e.g. ``"kg"``, ``"N/m"``, ``"m/s"``.
    description : str
        What the parameter is.
    """

    name: str
    default: float
    unit: str = ""
    description: str = ""

    @property
    def symbol(self) -> sp.Symbol:
        """The SymPy symbol of this parameter (real)."""
        return sp.Symbol(self.name, real=True)


def to_sympy(value):
    """Convert a number or expression to an exact SymPy object.

    Python floats become exact rationals of their shortest decimal form
    (``1.189 -> 1189/1000``), so that the symbolic algebra stays exact and
    zero tests are reliable.
    """
    if isinstance(value, sp.Basic):
        if value.has(sp.Float):
            return sp.nsimplify(value, rational=True)
        return value
    if isinstance(value, bool):
        return sp.Integer(int(value))
    if isinstance(value, int):
        return sp.Integer(value)
    if isinstance(value, float):
        return sp.Rational(repr(float(value)))  # float() also for numpy.float64
    if isinstance(value, Number):
        return sp.nsimplify(value, rational=True)
    return sp.sympify(value)


class ParameterSet(Mapping):
    """The resolved parameters of one model build.

    Indexing by name gives the value to build the model with: a SymPy symbol
    for symbolic parameters, an exact number otherwise.

    Parameters
    ----------
    spec : sequence of Parameter
        The model's parameters with their defaults.
    symbolic : iterable of str or "all"
        Names that become symbols.
    values : mapping
        Overrides of the defaults (numbers or SymPy expressions).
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
        self.defaults: dict[str, float] = {}
        self._values: dict[str, sp.Basic] = {}
        for name, p in self.spec.items():
            given = values.get(name, p.default)
            if name in self.symbolic:
                self._values[name] = p.symbol
                if isinstance(given, sp.Basic) and given.free_symbols:
                    self.defaults[name] = p.default
                else:
                    self.defaults[name] = float(given)
            else:
                self._values[name] = to_sympy(given)

    def __getitem__(self, name: str):
        return self._values[name]

    def __iter__(self):
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)

    def symbol_defaults(self) -> dict[sp.Symbol, float]:
        """Default numbers of the symbolic parameters, keyed by symbol."""
        return {self.spec[n].symbol: self.defaults[n] for n in self.symbolic}

    def parameters(self) -> list[Parameter]:
        """The symbolic parameters, with the numbers this build would use."""
        out = []
        for n in self.symbolic:
            p = self.spec[n]
            out.append(Parameter(p.name, self.defaults[n], p.unit, p.description))
        return out


def numeric_point(symbols, seed: int = 12345) -> dict:
    """Random values in [0.7, 1.3] for symbols: a generic point for rank and sign tests."""
    rng = random.Random(seed)
    return {s: rng.uniform(0.7, 1.3) for s in sorted(symbols, key=lambda s: s.name)}
