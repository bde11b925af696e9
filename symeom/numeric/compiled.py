"""Compiled numeric models: fast, batched evaluation of symbolic Equations.

:func:`compile_equations` (``Equations.compile()``) generates the same module
text as :func:`symeom.numeric.codegen.module_source` (one common-subexpression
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
from collections.abc import Callable
from typing import Any

import numpy as np

from ..parameters import Parameter
from ..state_space import LabelledStateSpace
from ..symbolic.equations import Equations, register_backend
from ..symbolic.speed import speed_polynomial
from .codegen import _source
from .runtime import Matrices, ModelSpec, NumericModel, StateSpaceMatrices

__all__ = [
    "CompiledModel",
    "LabelledNumericModel",
    "Matrices",
    "StateSpaceMatrices",
    "compile_equations",
    "speed_polynomial",
    "sweep_eigenvalues",
]


class LabelledNumericModel(NumericModel):
    """The runtime model whose ``state_space`` is the labelled record of every stage
    (the float path's models are these; :class:`CompiledModel` is one)."""

    # the runtime's StateSpaceMatrices (a generated module's own copy) with the labels
    def state_space(  # type: ignore[override]
            self, *args: object, **params: Any) -> LabelledStateSpace:
        """Explicit state space ``x' = A x + B u``, ``y = C x + D u``, labelled.

        The runtime's :meth:`~symeom.numeric.runtime.NumericModel.state_space` (the same
        ``A (..., nx, nx)``, ``B``, ``C``, ``D``, states ``x = [q, v - M^-1 G u]``) as
        the :class:`~symeom.state_space.LabelledStateSpace` of every stage: it unpacks
        as ``A, B, C, D`` and names this model's (or subsystem's) states, inputs and
        outputs.

        Parameters
        ----------
        **params : float or array_like
            Parameter values by name (SI units); missing ones take their defaults.

        Returns
        -------
        LabelledStateSpace
        """
        self._keywords_only(args, "state_space")
        floats = self._point_values(params)  # the runtime's state_space, one call less
        point = self._state_space_at(floats) if floats is not None else None
        return LabelledStateSpace._labelled(
            point if point is not None else self._state_space_general(params),
            tuple(self.states), tuple(self.inputs), tuple(self.outputs), str(self.name))


class CompiledModel(LabelledNumericModel):
    """A compiled numeric model of one :class:`~symeom.symbolic.equations.Equations`.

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

    def __init__(self, eqs: Equations | None, source: str, namespace: dict):
        super().__init__(ModelSpec.from_namespace(namespace))
        self.source = source
        self.equations = eqs

    @property
    def parameters(self) -> list[Parameter]:
        """The keyword parameters (``default`` is None when a value is required).

        The :class:`~symeom.parameters.Parameter` records of the equations; the runtime
        (which a generated module copies and which imports only NumPy) keeps them as the
        rows ``(name, default, unit, description)`` of ``parameter_table``.
        """
        return [Parameter(*p) for p in self.parameter_table]


    def __reduce__(self) -> tuple[Callable[..., CompiledModel], tuple[None, str]]:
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


def compile_equations(eqs: Equations, backend: str = "numpy", speed: str | None = "u"
                      ) -> CompiledModel:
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
        then every further free symbol by name, without default.  Symbols of
        the system that dropped out of the equations (say ``h``, ``g`` or ``u``
        in a variant that does not use them) are accepted as keywords without
        effect, so one dictionary of values serves several variants; a name
        that is none of the model's symbols raises
        :class:`~symeom.errors.ParameterError`.

    Raises
    ------
    ValueError
        For an unknown backend.
    """
    if backend != "numpy":
        raise ValueError(f"unknown backend {backend!r}; available: 'numpy'")
    return _rebuild(eqs, _source(eqs, allow_undeclared=True, speed=speed))


register_backend("numpy", compile_equations)


def _rebuild(eqs: Equations | None, source: str) -> CompiledModel:
    """Execute generated ``source`` and wrap its kernels (also used to unpickle)."""
    name = eqs.name if eqs is not None else "model"
    filename = f"<symeom compiled {name}>"
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    namespace: dict = {"__name__": f"symeom_compiled_{name}"}
    exec(compile(source, filename, "exec"), namespace)  # noqa: S102 - our own generated code
    return CompiledModel(eqs, source, namespace)


def sweep_eigenvalues(num: NumericModel, chunk: int | None = None, /, **params: Any
                      ) -> np.ndarray:
    """Eigenvalues over a long sweep in chunks of ``chunk`` points (bounded memory).

    Same as ``num.eigenvalues(chunk=chunk, **params)``; see
    :meth:`NumericModel.eigenvalues`.  Chunks run along the first batch axis.
    ``num`` and ``chunk`` are positional only, so every keyword is a parameter
    of the model (one called ``chunk`` too).

    Returns
    -------
    numpy.ndarray of complex, shape (..., nx)
        Eigenvalues [1/s]: descending ``|s|``, then descending imaginary part.
    """
    if isinstance(num, NumericModel):
        if chunk is None and "chunk" not in num.parameter_names:
            chunk = params.pop("chunk", None)
        return num._eigenvalues(chunk, params)
    return num.eigenvalues(**params) if chunk is None else num.eigenvalues(chunk=chunk, **params)
