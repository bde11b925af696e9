"""Find and load models: the installed ones (``symeom.models``) and user files.

The command line, the regeneration of ``codegen/`` and the studies all go
through here.  A model is a function ``name(symbolic=(), **values) -> System``;
what its module declares (``PARAMETERS``, ``PRESETS``, ``ARGUMENT``,
``<name>_equations``) is read once, as the checked
:class:`~symeom.model_contract.ModelContract` of :func:`contract`.

Where code comes from is explicit (the trust boundary):

* a **name** (``half_car_wings``, ``half-car-wings``, ``eom_examples.disk``) is
  always an installed model ``symeom.models.<name>``: the name must be one of
  :func:`model_names` before anything is imported, and the working directory
  is never searched, so a ``models/`` folder lying there cannot shadow it;
* a **file path** (``my_car.py``, ``./models/smd.py``, ``path/to/my_car.py:function``)
  runs that file, with the user's rights: a model file is Python, and naming
  it is the decision to run it;
* ``package.module:function`` imports an installed module (which runs its
  top-level code, as ``import`` does) and accepts the function only if it is a
  Python function with a ``symbolic`` parameter, the model contract; this is
  checked before the function is called, so ``os:getpid`` is refused without
  calling anything.  What it returns must be a
  :class:`~symeom.symbolic.system.System` (checked before anything is derived).
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import inspect
import pkgutil
import re
import sys
from collections.abc import Callable
from pathlib import Path
from types import MappingProxyType, ModuleType
from typing import Any

from .errors import ModelContractError, ModelError
from .model_contract import ModelContract, ModelDescription, contract_of
from .parameters import Parameter
from .symbolic import Equations, System, derive
from .user_code import run_user_code, user_code_error

__all__ = [
    "CODEGEN_MODELS", "ModelNotFound", "build", "contract", "default_symbolic",
    "derive_for_codegen",
    "describe_model", "load_equations", "load_model", "model_module", "model_names",
    "model_parameters", "presets", "regenerate_codegen",
]

#: The models with a committed generated module in ``codegen/``.
CODEGEN_MODELS = (
    "smd", "quarter_car", "bounce_pitch", "yaw_plane", "shimmy", "half_car",
    "half_car_wings", "smd_wing", "aircraft", "bicycle",
)

PACKAGE = "symeom.models"
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")


class ModelNotFound(ModelError):
    """No model of that name or path."""


def model_names() -> list[str]:
    """Names of the installed models (``quarter_car``, ``eom_examples.disk``, ...)."""
    pkg = importlib.import_module(PACKAGE)
    out = []
    for info in pkgutil.walk_packages(pkg.__path__, prefix=f"{PACKAGE}."):
        if info.ispkg:
            continue
        name = info.name[len(PACKAGE) + 1 :]
        if not any(part.startswith("_") for part in name.split(".")):
            out.append(name)
    return sorted(out)


def _is_path(target: str) -> bool:
    return target.endswith(".py") or "/" in target or "\\" in target


def _from_file(target: str, func: str) -> Callable:
    file = Path(target).expanduser().resolve()
    if not file.is_file():
        raise ModelNotFound(None, f"model file not found: {target}")
    # a unique module name per file, registered so that presets() and pickling find it
    tag = hashlib.sha1(str(file).encode()).hexdigest()[:10]
    name = f"symeom_user_model_{re.sub(r'[^0-9A-Za-z_]', '_', file.stem)}_{tag}"
    stat = file.stat()
    stamp = (stat.st_mtime_ns, stat.st_size)
    loaded = sys.modules.get(name)
    if loaded is not None and getattr(loaded, "__symeom_stamp__", None) == stamp:
        return _function(loaded, func or file.stem, target)  # run once, until it changes
    spec = importlib.util.spec_from_file_location(name, file)
    if spec is None or spec.loader is None:
        raise ModelNotFound(None, f"cannot load {target} as a Python file")
    module = importlib.util.module_from_spec(spec)
    module.__dict__["__symeom_stamp__"] = stamp
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except ModelError:
        sys.modules.pop(name, None)
        raise
    except Exception as exc:  # the user's file: a syntax error, or an error at import
        sys.modules.pop(name, None)
        raise user_code_error(exc, f"importing the model file {target}") from exc
    except BaseException:
        sys.modules.pop(name, None)
        raise
    return _function(module, func or file.stem, target)


def _installed_module(name: str) -> ModuleType:
    """Import ``name`` as an installed module: never from the working directory."""
    here = {"", ".", str(Path.cwd())}
    saved = list(sys.path)
    sys.path[:] = [p for p in saved if p not in here]
    try:
        if importlib.util.find_spec(name.partition(".")[0]) is None:
            raise ModelNotFound(None, f"no installed module '{name}'")
        return importlib.import_module(name)
    except ModuleNotFoundError as exc:
        if exc.name is not None and not name.startswith(exc.name):
            raise user_code_error(exc, f"importing the module {name}") from exc
        raise ModelNotFound(None, f"no installed module '{name}'") from None
    except ModelError:
        raise
    except Exception as exc:
        raise user_code_error(exc, f"importing the module {name}") from exc
    finally:
        sys.path[:] = saved


def _function(module: ModuleType, func: str, spec: str) -> Callable:
    obj = getattr(module, func, None)
    if obj is None or not callable(obj):
        raise ModelNotFound(None, f"model '{spec}' has no function '{func}'")
    return obj


def _takes_symbolic(fn: Callable) -> bool:
    try:
        return "symbolic" in inspect.signature(fn).parameters
    except (TypeError, ValueError):
        return False


def _check_model_function(fn: Callable, spec: str) -> Callable:
    """Refuse, without calling it, anything that is not a model function."""
    if not (inspect.isfunction(fn) and _takes_symbolic(fn)):
        kind = type(fn).__name__
        raise ModelError(None, f"'{spec}' is not a model function ({kind} without a "
                               "'symbolic' parameter; a model is name(symbolic=(), **values) "
                               "-> System); nothing was called")
    return fn


def load_model(spec: str) -> Callable:
    """The model function that ``spec`` names (see the module docstring), its contract checked.

    Parameters
    ----------
    spec : str
        An installed model name, a file path (``file.py[:function]``) or
        ``package.module:function``.

    Returns
    -------
    callable
        The model function (not called).

    Raises
    ------
    ModelNotFound
        With the installed model names when a name is not installed.
    ModelError
        When ``package.module:function`` names something that is not a model
        function (checked before calling it).
    ModelContractError
        When the model's module breaks the model contract
        (:mod:`symeom.model_contract`).
    """
    return contract(spec).function


def _load_function(spec: str) -> Callable:
    if not isinstance(spec, str) or not spec.strip():
        raise ModelNotFound(None, "no model given: name an installed model (symeom models) "
                                  "or a model file")
    target, _, func = spec.partition(":")
    if _is_path(target):
        return _from_file(target, func)
    name = target.replace("-", "_")
    if not _NAME.match(name):
        raise ModelNotFound(None, f"'{spec}' is neither a model name nor a file path")
    if func:  # package.module:function, an installed module
        return _check_model_function(_function(_installed_module(name), func, spec), spec)
    if name not in model_names():
        known = ", ".join(model_names())
        raise ModelNotFound(None, f"unknown model '{spec}' (installed: {known}; or give a "
                                  "path to a model file)")
    module = importlib.import_module(f"{PACKAGE}.{name}")
    return _function(module, name.rpartition(".")[2], spec)


def model_module(spec: str) -> ModuleType:
    """The module that defines the model function of ``spec``."""
    return sys.modules[load_model(spec).__module__]


def contract(spec: str) -> ModelContract:
    """The checked :class:`~symeom.model_contract.ModelContract` of the model ``spec``.

    Raises
    ------
    ModelContractError
        When the model's module breaks the contract (``PARAMETERS`` that are not
        Parameters, a preset or ``ARGUMENT`` naming an unknown parameter, ...).
    """
    fn = _load_function(spec)
    try:
        return contract_of(fn)
    except ModelContractError as e:
        target = spec.partition(":")[0]
        if not _is_path(target):
            raise
        raise ModelContractError(target, e.problem) from None  # the file, not its module


def presets(spec: str) -> dict[str, dict]:
    """The named parameter sets of a model (its module's ``PRESETS``; ``{}`` if none)."""
    return {k: dict(v) for k, v in contract(spec).presets.items()}


def model_parameters(spec: str) -> tuple[Parameter, ...]:
    """The model's :class:`~symeom.parameters.Parameter` tuple (``PARAMETERS``; ``()`` if none)."""
    return contract(spec).parameters


def default_symbolic(spec: str) -> tuple[str, ...]:
    """The parameter names the model keeps symbolic by default (its ``symbolic=`` default)."""
    return contract(spec).symbolic_default


def describe_model(spec: str) -> ModelDescription:
    """Name, one-line description, parameters, presets and default symbols of a model."""
    return contract(spec).describe(spec.replace("-", "_"))


def build(spec: str, **kwargs: Any) -> System:
    """Call the model function of ``spec`` with ``kwargs`` and check it gave a System.

    Raises
    ------
    ModelError
        When the function is not a model function (no ``symbolic`` parameter;
        checked before calling) or did not return a System.
    """
    fn = contract(spec).function
    system = run_user_code(fn, f"running the model function {fn.__name__}", **kwargs)
    if not isinstance(system, System):
        raise ModelError(None, f"'{spec}' returned a {type(system).__name__}, not a "
                               "symeom System")
    return system


def _call(fn: Callable, spec: str, kwargs: dict) -> Any:
    if kwargs:
        try:
            sig = inspect.signature(fn).parameters
        except (TypeError, ValueError):
            sig = MappingProxyType({})
        takes_any = any(p.kind == p.VAR_KEYWORD for p in sig.values())
        extra = sorted(k for k in kwargs if k not in sig and not takes_any)
        if extra:
            raise ModelError(None, f"'{spec}' takes no argument(s) {', '.join(extra)}")
    return run_user_code(fn, f"running the model function {getattr(fn, '__name__', spec)}",
                         **kwargs)


def load_equations(spec: str, convention: str = "consistent", cache: Any = None,
                   **kwargs: Any) -> Equations:
    """Equations of a model spec.

    The model's own ``<name>_equations`` is used if its module has one (e.g. the
    bicycle's lean/steer form); otherwise the function is called with
    ``kwargs`` and a returned :class:`~symeom.symbolic.equations.Equations` is
    used as is, a :class:`~symeom.symbolic.system.System` derived in ``convention``.

    Parameters
    ----------
    spec : str
        See :func:`load_model`.
    convention : {"consistent", "eom"}
        Velocity convention of :func:`~symeom.symbolic.derivation.derive`.
    cache : EquationCache, bool or None
        Disk cache of derived equations (:mod:`symeom.cache`): an
        :class:`~symeom.cache.EquationCache`, ``True`` for the default one, or
        ``None``/``False`` to derive without it.  Models with their own
        ``<name>_equations`` are never cached.
    **kwargs
        Passed to the model function (``symbolic=...``, parameter values).
    """
    declared = contract(spec)
    fn, special = declared.function, declared.equations
    if special is not None:
        result = _call(special, spec, {"convention": convention, **kwargs})
    else:
        result = _call(fn, spec, kwargs)
    if isinstance(result, Equations):
        return result
    if isinstance(result, System):
        if cache:
            from .cache import default_cache

            store = default_cache() if cache is True else cache
            return store.derive(result, convention=convention, source=fn)
        return derive(result, convention=convention)
    raise ModelError(None, f"'{spec}' returned a {type(result).__name__}, not a symeom System "
                           "or Equations")


def derive_for_codegen(name: str) -> Equations:
    """Equations of ``symeom.models.<name>`` with every parameter symbolic (defaults kept).

    A model that needs chosen coordinates (the bicycle's lean and steer)
    provides ``<name>_equations(symbolic=...)``, which is used instead.
    """
    return load_equations(name, symbolic="all")


def regenerate_codegen(root: str | Path = ".") -> list[Path]:
    """Write ``<root>/codegen/<name>.py`` for every model of :data:`CODEGEN_MODELS`."""
    from .numeric import write_module

    out = []
    for name in CODEGEN_MODELS:
        eqs = derive_for_codegen(name)
        out.append(write_module(eqs, Path(root) / "codegen" / f"{name}.py", speed=eqs.speed))
    return out
