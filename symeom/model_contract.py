"""The model contract: what a model function declares, checked in one place.

A model is a Python function ``name(symbolic=(), **values) -> System``.  Its
module may declare, next to it:

* ``PARAMETERS``: a tuple of :class:`~symeom.parameters.Parameter` (name,
  default, unit, description), the keywords the function accepts;
* ``PRESETS``: named parameter sets, ``{"A": {"mw": 1.2, ...}, ...}``;
* ``ARGUMENT``: for a port of an eom_pkg input file, the parameter that carries
  the input function's scalar argument (or ``None``);
* ``<name>_equations(symbolic=..., convention=..., **values) -> Equations``: a
  model that must be derived in a special way (chosen coordinates and speeds,
  as the bicycle's lean and steer).

The installed models say so with the :func:`model` decorator (and
:func:`model_equations` for the last one)::

    @model(parameters=PARAMETERS, presets=PRESETS)
    def half_car_wings(symbolic=("u",), preset=None, **values) -> System:
        ...

A model file without the decorator is read the same way from its module's
names (:func:`contract_of`).  Either way :meth:`ModelContract.checked` checks
everything once and raises one :class:`~symeom.errors.ModelContractError` naming the
module and listing every problem; the catalog, the command line and the
studies only read the resulting :class:`ModelContract`.
"""

from __future__ import annotations

import inspect
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from numbers import Real
from types import MappingProxyType
from typing import Any

from .errors import ModelContractError, ParameterError
from .parameters import Parameter

__all__ = ["ModelContract", "ModelDescription", "contract_of", "model", "model_equations"]

_ATTRIBUTE = "__symeom_model__"
_EMPTY: Mapping[str, Mapping[str, float]] = MappingProxyType({})


def _signature(fn: Callable) -> Mapping[str, inspect.Parameter] | None:
    try:
        return inspect.signature(fn).parameters
    except (TypeError, ValueError):
        return None


def _takes(fn: Callable, name: str) -> bool:
    """``fn`` accepts the keyword ``name`` (by name, or through ``**kwargs``)."""
    sig = _signature(fn)
    return sig is not None and (name in sig or any(
        p.kind == p.VAR_KEYWORD for p in sig.values()))


@dataclass(frozen=True)
class ModelDescription:
    """What ``symeom models NAME`` shows of a model.

    Attributes
    ----------
    name : str
        The model's name (``half_car_wings``, ``eom_examples.disk``).
    description : str
        The first paragraph of the module (or function) docstring, on one line.
    parameters : tuple of Parameter
        Its parameters with defaults [SI units].
    presets : mapping
        Named parameter sets (preset name -> {parameter: value}).
    symbolic : tuple of str
        The parameters the model keeps symbolic by default.
    """

    name: str
    description: str
    parameters: tuple[Parameter, ...]
    presets: Mapping[str, Mapping[str, float]]
    symbolic: tuple[str, ...]


@dataclass(frozen=True)
class ModelContract:
    """A model function with what its module declares about it, checked.

    Build it with :meth:`checked` (or :func:`model`, :func:`contract_of`), which
    refuses a contract that does not hold.

    Attributes
    ----------
    function : callable
        ``name(symbolic=(), **values) -> System``.
    parameters : tuple of Parameter
        ``PARAMETERS`` (empty for a model file that declares none).
    presets : mapping
        ``PRESETS``: preset name -> {parameter name: value}, read-only.
    argument : str or None
        ``ARGUMENT``: the parameter carrying an eom_pkg input file's argument.
    equations : callable or None
        ``<name>_equations``, used instead of deriving the System.
    """

    function: Callable
    parameters: tuple[Parameter, ...] = ()
    presets: Mapping[str, Mapping[str, float]] = field(default_factory=lambda: _EMPTY)
    argument: str | None = None
    equations: Callable | None = None

    @classmethod
    def checked(cls, function: Callable, parameters: Any = (), presets: Any = None,
                argument: Any = None, equations: Any = None) -> ModelContract:
        """The contract of ``function``, after checking every part of it.

        Raises
        ------
        ModelContractError
            A :class:`~symeom.errors.ModelError` naming the module (``item``) and
            every problem found: a function without a
            ``symbolic`` parameter, ``PARAMETERS`` that are not
            :class:`Parameter` objects (or repeat a name), a preset naming an
            unknown parameter or giving a value that is not a number, an
            ``ARGUMENT`` or a default symbol naming no parameter, an
            equations function that takes no ``symbolic`` or ``convention``.
        """
        where = getattr(function, "__module__", None) or repr(function)
        label = getattr(function, "__name__", type(function).__name__)
        problems: list[str] = []
        if not (inspect.isfunction(function) and "symbolic" in (_signature(function) or {})):
            raise ModelContractError(where, f"'{label}' is not a model function "
                                            f"({type(function).__name__} without a 'symbolic' "
                                            "parameter; a model is name(symbolic=(), **values) "
                                            "-> System)")
        params = _check_parameters(parameters, problems)
        names = {p.name for p in params}
        table = _check_presets(presets, names, problems)
        if argument is not None and (not isinstance(argument, str) or argument not in names):
            problems.append(f"ARGUMENT {argument!r} names no parameter"
                            + (f" (parameters: {', '.join(sorted(names))})" if names else
                               " (the module has no PARAMETERS)"))
        if equations is not None:
            if not inspect.isfunction(equations):
                problems.append(f"the equations function {equations!r} is not a function")
            else:
                missing = [k for k in ("symbolic", "convention") if not _takes(equations, k)]
                if missing:
                    problems.append(f"{equations.__name__} takes no {' or '.join(missing)} "
                                    "argument (it is called as "
                                    "f(symbolic=..., convention=..., **values))")
        contract = cls(function, params, table, argument, equations)
        if params:
            default = contract.symbolic_default
            unknown = [n for n in default if n not in names]
            if unknown:
                problems.append(f"the default symbolic= of {label} names unknown "
                                f"parameter(s) {', '.join(unknown)}")
        if problems:
            raise ModelContractError(where, f"model '{label}' breaks the model contract: "
                                            + "; ".join(problems))
        return contract

    @property
    def name(self) -> str:
        """The function's name."""
        return self.function.__name__

    @property
    def module(self) -> str:
        """The name of the module that defines the function."""
        return self.function.__module__

    @property
    def takes_preset(self) -> bool:
        """The function applies presets itself (it has a ``preset`` keyword)."""
        return "preset" in (_signature(self.function) or {})

    @property
    def symbolic_default(self) -> tuple[str, ...]:
        """The parameter names kept symbolic by default (the ``symbolic=`` default)."""
        default = self.function_parameters["symbolic"].default
        if default is inspect.Parameter.empty or default is None:
            return ()
        if isinstance(default, str):
            return tuple(p.name for p in self.parameters) if default == "all" else (default,)
        return tuple(default)

    @property
    def function_parameters(self) -> Mapping[str, inspect.Parameter]:
        """The parameters of the function's signature."""
        return _signature(self.function) or {}

    def preset_values(self, preset: str) -> dict[str, float]:
        """The parameter values of the preset named ``preset``.

        Raises
        ------
        ParameterError
            When the model has no presets, or none of that name (the message
            lists the known ones).
        """
        if not self.presets:
            raise ParameterError(self.name, f"model '{self.name}' has no presets")
        if preset not in self.presets:
            raise ParameterError(self.name, f"unknown preset {preset!r} for {self.name}; "
                                            f"known: {', '.join(self.presets)}")
        return dict(self.presets[preset])

    def describe(self, name: str) -> ModelDescription:
        """The :class:`ModelDescription` of this model, shown under ``name``."""
        module = sys.modules.get(self.module)
        doc = ((module.__doc__ if module else None) or self.function.__doc__ or "").strip()
        first = doc.split("\n\n")[0].replace("\n", " ").replace("``", "").strip()
        return ModelDescription(name, first, self.parameters, self.presets,
                                self.symbolic_default)


def _check_parameters(parameters: Any, problems: list[str]) -> tuple[Parameter, ...]:
    if isinstance(parameters, Parameter) or not isinstance(parameters, list | tuple):
        problems.append("PARAMETERS must be a tuple of symeom.Parameter, got a "
                        f"{type(parameters).__name__}")
        return ()
    bad = [f"{k} ({type(p).__name__})" for k, p in enumerate(parameters)
           if not isinstance(p, Parameter)]
    if bad:
        problems.append(f"PARAMETERS must hold symeom.Parameter objects; entries {', '.join(bad)}"
                        " are not")
        return ()
    names = [p.name for p in parameters]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        problems.append(f"PARAMETERS names {', '.join(twice)} more than once")
    odd = [n for n in names if not (isinstance(n, str) and n.isidentifier())]
    if odd:
        problems.append(f"parameter names must be Python identifiers: {odd}")
    return tuple(parameters)


def _check_presets(presets: Any, names: set[str], problems: list[str]
                   ) -> Mapping[str, Mapping[str, float]]:
    if presets is None:
        return _EMPTY
    if not isinstance(presets, Mapping):
        problems.append(f"PRESETS must be a dict of name -> {{parameter: value}}, got a "
                        f"{type(presets).__name__}")
        return _EMPTY
    table = {}
    for key, values in presets.items():
        if not isinstance(values, Mapping):
            problems.append(f"preset {key!r} must be a dict of parameter values, got a "
                            f"{type(values).__name__}")
            continue
        unknown = sorted(str(n) for n in values if n not in names)
        if unknown and names:
            problems.append(f"preset {key!r} names unknown parameter(s) {', '.join(unknown)}")
        elif unknown:
            problems.append(f"preset {key!r} sets {', '.join(unknown)} but the module has no "
                            "PARAMETERS")
        odd = sorted(str(n) for n, v in values.items()
                     if isinstance(v, bool) or not isinstance(v, Real))
        if odd:
            problems.append(f"preset {key!r} gives non-numeric value(s) for {', '.join(odd)}")
        table[key] = MappingProxyType(dict(values))
    return MappingProxyType(table)


def model(*, parameters: Any = (), presets: Any = None,
          argument: Any = None) -> Callable[[Callable], Callable]:
    """Declare a function as a model and check its contract when the module is imported.

    Parameters
    ----------
    parameters : tuple of Parameter
        The module's ``PARAMETERS``.
    presets : dict or None
        The module's ``PRESETS``.
    argument : str or None
        The module's ``ARGUMENT`` (eom_pkg ports).

    Returns
    -------
    callable
        A decorator that returns the function itself, with its
        :class:`ModelContract` attached.

    Raises
    ------
    ModelContractError
        When the contract does not hold (see :meth:`ModelContract.checked`).

    Examples
    --------
    >>> from symeom import Parameter, ParameterSet, System, model
    >>> PARAMETERS = (Parameter("m", 1.0, "kg", "mass"),)
    >>> @model(parameters=PARAMETERS)
    ... def block(symbolic=(), **values):
    ...     p = ParameterSet(PARAMETERS, symbolic, values, "block")
    ...     return System("block", p.parameters())
    >>> contract_of(block).parameters[0].name
    'm'
    """

    def declare(function: Callable) -> Callable:
        contract = ModelContract.checked(function, parameters, presets, argument)
        setattr(function, _ATTRIBUTE, contract)
        return function

    return declare


def model_equations(function: Callable) -> Callable[[Callable], Callable]:
    """Declare the special derivation of the model ``function`` (its ``<name>_equations``).

    Use it on a function ``f(symbolic=..., convention=..., **values) ->
    Equations`` defined after the model function, which must already carry
    :func:`model`.

    Raises
    ------
    ModelContractError
        When ``function`` is not declared with :func:`model`, or the
        equations function does not take ``symbolic`` and ``convention``.
    """
    declared = getattr(function, _ATTRIBUTE, None)
    if not isinstance(declared, ModelContract):
        raise ModelContractError(getattr(function, "__module__", None),
                         f"@model_equations({getattr(function, '__name__', function)!r}): "
                         "declare the model function with @model first")

    def declare(equations: Callable) -> Callable:
        contract = ModelContract.checked(function, declared.parameters, declared.presets,
                                         declared.argument, equations)
        setattr(function, _ATTRIBUTE, contract)
        return equations

    return declare


def contract_of(function: Callable) -> ModelContract:
    """The checked :class:`ModelContract` of a model function.

    A function declared with :func:`model` carries it; for any other function
    (a user's model file) it is read from the module's ``PARAMETERS``,
    ``PRESETS``, ``ARGUMENT`` and ``<name>_equations`` and checked the same way.

    Raises
    ------
    ModelContractError
        When the contract does not hold (see :meth:`ModelContract.checked`).
    """
    declared = getattr(function, _ATTRIBUTE, None)
    if isinstance(declared, ModelContract) and declared.function is function:
        return declared
    module = sys.modules.get(getattr(function, "__module__", None) or "")
    names = vars(module) if module is not None else {}
    equations = names.get(f"{getattr(function, '__name__', '')}_equations")
    return ModelContract.checked(function, names.get("PARAMETERS", ()), names.get("PRESETS"),
                                 names.get("ARGUMENT"), equations)
