"""Float coefficients for a model with a few symbols: the float path, sampled and fitted.

Where only a few parameters are symbols -- the forward speed, say -- the
matrices are (Laurent) polynomials in them: a nominal velocity ``v`` gives
``C`` terms in ``v`` and ``K`` terms in ``v**2``, a tyre's cornering damping
``C_alpha / u``.  :func:`derive_float_coefficients` finds those polynomials
without exact algebra.  It derives the system in floating point
(:func:`.derive_numeric`) at sample values of the symbols: geometrically spaced
from a quarter to four times each parameter's default (with its sign), a tensor
grid for several symbols.  It fits every entry in the monomials ``x**p`` (``p``
from a few candidate exponent sets, smallest first) by least squares with twice
as many samples as unknowns, and accepts a fit only when it reproduces every
sample to ``FIT_RTOL`` (1e-11) of the largest entry of its matrix: far above the
rounding of the derivation (1e-15), far below the error of a wrong exponent set.
The result is an ordinary :class:`~symeom.symbolic.equations.Equations` whose
entries are sums of ``sympy.Float`` coefficients times powers of the symbols, so
everything that takes the exact path's equations (``compile()``, printing,
python-control) takes these.

Sound where it answers: the coordinates and every structural decision are those
of the float path at each sample (the same at all of them, or the fit is
refused), and the fitted polynomials equal the sampled matrices to ``FIT_RTOL``.
Where no candidate fits (a symbol under a square root or a trigonometric
function, a rational elimination), where a sample value is refused, or where an
item cannot be rebuilt at numbers, the exact path (:func:`symeom.derive`)
answers instead.
"""

from __future__ import annotations

import dataclasses
import itertools
import time
import warnings
from collections.abc import Sequence
from typing import Any

import numpy as np
import sympy as sp

from ...errors import ModelError
from ...symbolic.equations import Equations
from ...symbolic.reduction import CoordinateSpec
from ...symbolic.system import System
from .._evaluation import MATRIX_NAMES
from .derive import derive_numeric

__all__ = ["FIT_RTOL", "derive_float_coefficients"]

#: Largest residual of an accepted fit, relative to the largest entry of its matrix.
FIT_RTOL = 1e-11

#: Candidate exponents of each symbol, tried in this order.
EXPONENT_SETS = ((0, 1, 2), (-1, 0, 1, 2), (-2, -1, 0, 1, 2, 3), (-3, -2, -1, 0, 1, 2, 3, 4))

#: At most this many symbols (the tensor grid grows as the power of their number).
MAX_SYMBOLS = 3


def derive_float_coefficients(system: System, convention: str = "consistent",
                              coordinates: Sequence[CoordinateSpec] | str | None = None,
                              speeds: Sequence[CoordinateSpec] | None = None) -> Equations:
    """The equations of a system with a few symbols, with float coefficients.

    Same arguments, coordinates, conventions and errors as :func:`symeom.derive`;
    see the module docstring for the method.  A system without symbols gives the
    float path's matrices as SymPy matrices of floats.

    Returns
    -------
    Equations
        Entries are polynomials in the symbols (negative powers allowed) with
        ``sympy.Float`` coefficients; ``derivation_seconds`` is the wall time.
        Where the dependence is not such a polynomial, the exact path's result.

    Examples
    --------
    >>> from symeom.models.quarter_car import quarter_car
    >>> from symeom.numeric import derive_float_coefficients
    >>> eqs = derive_float_coefficients(quarter_car(symbolic=("ks",)))
    >>> sorted(s.name for s in eqs.K.free_symbols)
    ['ks']
    """
    t0 = time.perf_counter()
    symbols = sorted(_free_symbols(system), key=lambda s: s.name)
    eqs = None
    if len(symbols) <= MAX_SYMBOLS:
        eqs = _fitted(system, symbols, convention, coordinates, speeds)
    if eqs is None:
        from ...symbolic.derivation import derive

        eqs = derive(system, convention=convention, coordinates=coordinates, speeds=speeds)
    eqs.derivation_seconds = time.perf_counter() - t0
    return eqs


def _free_symbols(system: System) -> set[sp.Symbol]:
    out: set[sp.Symbol] = set()
    for item in system.items:
        if dataclasses.is_dataclass(item):
            for f in dataclasses.fields(item):
                out |= _symbols_in(getattr(item, f.name))
    return out


def _symbols_in(value: Any) -> set[sp.Symbol]:
    if isinstance(value, sp.Basic | sp.MatrixBase):
        return set(value.free_symbols)
    if isinstance(value, tuple | list):
        out: set[sp.Symbol] = set()
        for v in value:
            out |= _symbols_in(v)
        return out
    return set()


def _replaced(value: Any, values: dict[sp.Symbol, sp.Expr]) -> Any:
    if isinstance(value, sp.Basic | sp.MatrixBase):
        return value.xreplace(values)
    if isinstance(value, tuple | list):
        return type(value)(_replaced(v, values) for v in value)
    return value


class _NotRebuilt(Exception):
    """An item cannot be rebuilt at numbers (not a dataclass, or its fields refuse)."""


def _at(system: System, values: dict[sp.Symbol, sp.Expr]) -> System:
    """The system with the symbols replaced by numbers."""
    out = System(system.name, system.parameters,
                 redundant_constraints=system.redundant_constraints)
    for item in system.items:
        if not dataclasses.is_dataclass(item) or isinstance(item, type):
            raise _NotRebuilt
        changes = {f.name: _replaced(getattr(item, f.name), values)
                   for f in dataclasses.fields(item)
                   if f.init and _symbols_in(getattr(item, f.name))}
        try:
            out.add(dataclasses.replace(item, **changes) if changes else item)
        except (ModelError, TypeError, ValueError) as exc:
            raise _NotRebuilt from exc
    return out


def _scales(system: System, symbols: list[sp.Symbol]) -> list[float]:
    """A typical value of each symbol: its parameter's default (with its sign), else 1."""
    defaults = {p.name: p.default for p in system.parameters}
    out = []
    for s in symbols:
        d = defaults.get(s.name)
        out.append(float(d) if d is not None and float(d) != 0 else 1.0)
    return out


def _fitted(system: System, symbols: list[sp.Symbol], convention: str,
            coordinates: Sequence[CoordinateSpec] | str | None,
            speeds: Sequence[CoordinateSpec] | None) -> Equations | None:
    scales = _scales(system, symbols)
    cache: dict[tuple[float, ...], Any] = {}

    def sample(x: tuple[float, ...]) -> Any:
        if x not in cache:
            at = _at(system, {s: sp.Float(xi * sc) for s, xi, sc in zip(symbols, x, scales,
                                                                        strict=True)})
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                cache[x] = derive_numeric(at, convention, coordinates, speeds)
        return cache[x]

    try:
        first = derive_numeric(_at(system, {s: sp.Float(sc) for s, sc in zip(symbols, scales,
                                                                             strict=True)}),
                               convention, coordinates, speeds)  # its warnings and errors
    except _NotRebuilt:
        return None
    if not symbols:
        return _equations(system, first, {n: [((), getattr(first, n))] for n in MATRIX_NAMES},
                          [])
    for exponents in EXPONENT_SETS:
        monomials = list(itertools.product(exponents, repeat=len(symbols)))
        per_axis = int(np.ceil((2 * len(monomials)) ** (1 / len(symbols)))) + 1
        axis = 4.0 ** np.linspace(-1.0, 1.0, per_axis)  # x in [1/4, 4] of the scale
        points = list(itertools.product(axis, repeat=len(symbols)))
        try:
            samples = [sample(tuple(float(v) for v in x)) for x in points]
        except (ModelError, _NotRebuilt):
            return None  # a sample value the model refuses: the exact path decides
        if any(e.coordinates != first.coordinates or e.speeds != first.speeds
               for e in samples):
            return None
        X = np.array(points)
        V = np.prod(X[:, None, :] ** np.array(monomials, dtype=float)[None, :, :], axis=2)
        fits: dict[str, list] = {}
        for name in MATRIX_NAMES:
            stack = np.array([getattr(e, name) for e in samples])
            size = float(np.abs(stack).max(initial=0.0))
            flat = stack.reshape(len(samples), -1)
            if size == 0.0:
                fits[name] = []
                continue
            coef = np.linalg.lstsq(V, flat, rcond=None)[0]
            coef[np.abs(coef) <= 1e-14 * size] = 0.0
            if np.abs(V @ coef - flat).max() > FIT_RTOL * size:
                break
            shape = stack.shape[1:]
            fits[name] = [(m, c.reshape(shape)) for m, c in zip(monomials, coef, strict=True)
                          if np.any(c)]
        else:
            return _equations(system, first, fits, symbols, scales)
    return None


def _equations(system: System, first: Any, fits: dict[str, list], symbols: list[sp.Symbol],
               scales: Sequence[float] = ()) -> Equations:
    """:class:`Equations` from the fitted coefficient arrays (in ``x = symbol / scale``)."""
    mats = {}
    for name in MATRIX_NAMES:
        shape = getattr(first, name).shape
        terms = []
        for mono, c in fits[name]:
            factor = sp.Integer(1)
            weight = 1.0
            for s, p, sc in zip(symbols, mono, scales, strict=True):
                factor *= s ** p
                weight /= sc ** p
            terms.append((factor, c * weight))
        entries = [[sp.Add(*(sp.Float(float(c[i, j])) * f for f, c in terms if c[i, j] != 0))
                    for j in range(shape[1])] for i in range(shape[0])]
        mats[name] = sp.Matrix(shape[0], shape[1], [e for row in entries for e in row])
    return Equations(
        name=first.name, convention=first.convention, coordinates=list(first.coordinates),
        speeds=list(first.speeds), inputs=list(first.inputs), outputs=list(first.outputs),
        parameters=list(system.parameters), input_units=list(first.input_units),
        output_units=list(first.output_units), coordinate_units=list(first.coordinate_units),
        speed=_speed_name(system), system=system, statics=None, **mats)


def _speed_name(system: System) -> str | None:
    """The forward-speed parameter: the one symbol in the bodies' nominal x-velocities."""
    syms: set[sp.Symbol] = set()
    for b in system.bodies:
        syms |= b.velocity[0].free_symbols
    return next(iter(syms)).name if len(syms) == 1 else None
