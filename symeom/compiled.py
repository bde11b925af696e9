"""Compiled numeric models: fast, batched evaluation of :class:`~symeom.equations.Equations`.

:func:`compile_equations` (``Equations.compile()``) generates the same module
text as :func:`symeom.codegen.module_source` (one common-subexpression
elimination shared across all eleven matrices, printed as NumPy code),
executes it, and wraps its kernels in a :class:`CompiledModel`.

Every parameter may be a scalar or an array; arrays broadcast together and the
results are stacked ``(..., rows, columns)``.  ``M`` is always solved
numerically (a batched :func:`numpy.linalg.solve`; a single factorization when
``M`` does not vary over the batch), never inverted symbolically.

Speed path
----------
When every matrix is a Laurent polynomial in the speed (default parameter
name ``u``; see :func:`speed_polynomial`), a second kernel gives the
speed-free coefficient matrices ``C_k`` of each power ``u**k``.  It is used
when the speed is an array and **every other parameter is a scalar**: the
coefficients are evaluated once and each stack is ``sum_k C_k * u**k``, a few
array operations however large the expressions.  Otherwise (scalar speed, or
any other parameter an array) the general kernel is used.  Both agree to
rounding; :meth:`CompiledModel.evaluation_path` tells which one is taken.
"""

from __future__ import annotations

import linecache

import numpy as np
import sympy as sp
from sympy.polys.polyerrors import BasePolynomialError

from .codegen import MATRIX_NAMES, Matrices, NumericModel, StateSpaceMatrices, _source
from .parameters import Parameter

__all__ = [
    "CompiledModel",
    "Matrices",
    "StateSpaceMatrices",
    "compile_equations",
    "speed_polynomial",
    "sweep_eigenvalues",
]


class CompiledModel(NumericModel):
    """A compiled numeric model of one :class:`~symeom.equations.Equations`.

    Use :func:`compile_equations` (or ``Equations.compile()``) to build it.
    Methods take the parameters as keywords in SI units (see
    :attr:`parameters`); values not given take their defaults.

    Attributes
    ----------
    name : str
        Model name.
    parameters : list of Parameter
        Keyword parameters in order, with default (None: must be passed), unit
        and description.
    states, inputs, outputs : list of str
        Signal names: states are the coordinates, then the speeds.
    speed : str or None
        Name of the speed parameter when the speed path is available.
    source : str
        The generated module text that was executed.
    equations : Equations or None
        The compiled equations (None after unpickling: pickles hold only ``source``).

    Examples
    --------
    >>> num = eqs.compile()                                  # doctest: +SKIP
    >>> num.eigenvalues(u=np.linspace(1.0, 40.0, 1000)).shape  # doctest: +SKIP
    (1000, 4)
    """

    def __init__(self, eqs, source: str, namespace: dict):
        ns = namespace
        super().__init__(
            ns["NAME"],
            ns["PARAMETERS"],
            ns["STATES"],
            ns["INPUTS"],
            ns["OUTPUTS"],
            ns["SHAPES"],
            ns["_DEPENDS"],
            ns["_ZERO"],
            ns["_kernel"],
            ns["SPEED"],
            ns["_SPEED_POWERS"],
            ns["_speed_kernel"],
        )
        self.source = source
        self.equations = eqs

    @property
    def parameters(self) -> list[Parameter]:
        """The keyword parameters (``default`` is None when a value is required)."""
        return [Parameter(*p) for p in self.parameter_table]

    def __reduce__(self):
        # The kernels live in executed source: pickle only the source and rebuild from it
        # (the unpickled model has ``equations = None``).
        return (_rebuild, (None, self.source))

    def __repr__(self) -> str:
        params = ", ".join(self.parameter_names)
        path = f", speed={self.speed!r}" if self.speed else ""
        return (
            f"CompiledModel({self.name!r}, states={self.states}, inputs={self.inputs}, "
            f"outputs={self.outputs}, parameters=[{params}]{path})"
        )


def compile_equations(eqs, backend: str = "numpy", speed: str | None = "u") -> CompiledModel:
    """Compile symbolic equations into a fast batched numeric model.

    Parameters
    ----------
    eqs : Equations
        The symbolic equations.
    backend : {"numpy"}
        Code backend (only NumPy is available).
    speed : str or None, default="u"
        Name of the speed parameter for the Laurent-polynomial path (see the
        module docstring); ``None`` disables it.

    Returns
    -------
    CompiledModel
        Parameters: ``eqs.parameters`` in order with their defaults and units,
        then every further free symbol by name, without default.

    Raises
    ------
    ValueError
        For an unknown backend.
    """
    if backend != "numpy":
        raise ValueError(f"unknown backend {backend!r}; available: 'numpy'")
    return _rebuild(eqs, _source(eqs, allow_undeclared=True, speed=speed))


def _rebuild(eqs, source: str) -> CompiledModel:
    """Execute generated ``source`` and wrap its kernels (also used to unpickle)."""
    name = eqs.name if eqs is not None else "model"
    filename = f"<symeom compiled {name}>"
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    namespace: dict = {"__name__": f"symeom_compiled_{name}"}
    exec(compile(source, filename, "exec"), namespace)  # noqa: S102 - our own generated code
    return CompiledModel(eqs, source, namespace)


def sweep_eigenvalues(num: NumericModel, chunk: int | None = None, **params) -> np.ndarray:
    """Eigenvalues over a long sweep in chunks of ``chunk`` points (bounded memory).

    Same as ``num.eigenvalues(chunk, **params)``; see
    :meth:`NumericModel.eigenvalues`.  Chunks run along the first batch axis.

    Returns
    -------
    numpy.ndarray of complex, shape (..., nx)
        Eigenvalues [1/s]: descending ``|s|``, then descending imaginary part.
    """
    return num.eigenvalues(chunk, **params)


def _laurent(expr: sp.Expr, u: sp.Symbol) -> dict[int, sp.Expr] | None:
    """``{k: c_k}`` with ``expr = sum_k c_k u**k`` and ``c_k`` free of ``u``, or None."""
    if u not in expr.free_symbols:
        return {0: expr} if expr != 0 else {}
    for form in (sp.together, sp.cancel):
        try:
            num, den = sp.fraction(form(expr))
            dpoly = sp.Poly(den, u)
            if len(dpoly.terms()) != 1:
                continue
            shift = dpoly.terms()[0][0][0]
            dcoeff = dpoly.as_expr() / u**shift
            npoly = sp.Poly(num, u)
        except BasePolynomialError:
            continue
        out = {}
        for (k,), c in sorted(npoly.as_dict(native=False).items()):
            coeff = c / dcoeff
            if coeff != 0:
                out[k - shift] = coeff
        if all(u not in c.free_symbols for c in out.values()):
            return out
    return None


def speed_polynomial(eqs, speed: str = "u") -> dict[str, dict[int, sp.Matrix]] | None:
    """Split every matrix into a Laurent polynomial in the speed.

    For example the Whipple bicycle ``M q'' + u C1 q' + (K0 + u**2 K2) q`` gives
    ``{"M": {0: M}, "C": {1: C1}, "K": {0: K0, 2: K2}, ...}``, and the yaw-plane
    model's ``C`` (terms in ``1/u`` and ``u``) gives powers ``-1`` and ``1``.

    Parameters
    ----------
    eqs : Equations
        The symbolic equations.
    speed : str, default="u"
        Name of the speed symbol [m/s].

    Returns
    -------
    dict or None
        Per matrix name, a dict ``power -> coefficient Matrix`` (free of the
        speed; zero coefficients and all-zero matrices omitted, so a zero
        matrix gives ``{}``), such that ``matrix == sum_k coeff_k * speed**k``.
        None when some entry is not a Laurent polynomial in the speed (e.g.
        ``sqrt(u)``, ``sin(u)`` or ``1/(1 + u)``).
    """
    symbols = [s for s in eqs.free_symbols if s.name == speed]
    u = symbols[0] if symbols else sp.Symbol(speed, real=True)
    if len(symbols) > 1:  # same name, different assumptions: treat as one symbol
        eqs = eqs.subs({s: u for s in symbols[1:]})
    out: dict[str, dict[int, sp.Matrix]] = {}
    for name in MATRIX_NAMES:
        m = getattr(eqs, name)
        terms: dict[int, dict[tuple[int, int], sp.Expr]] = {}
        for i in range(m.rows):
            for j in range(m.cols):
                if m[i, j] == 0:
                    continue
                split = _laurent(m[i, j], u)
                if split is None:
                    return None
                for k, c in split.items():
                    terms.setdefault(k, {})[(i, j)] = c
        out[name] = {}
        for k in sorted(terms):
            coeff = sp.zeros(m.rows, m.cols)
            for (i, j), c in terms[k].items():
                coeff[i, j] = c
            out[name][k] = coeff
    return out
