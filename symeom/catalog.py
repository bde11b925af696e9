"""Find and load models: the installed ones (``symeom.models``) and user files.

The command line, the regeneration of ``codegen/`` and the studies all go
through here.  A model is a function ``name(symbolic=(), **values) -> System``.

Where code comes from is explicit:

* a **name** (``half_car_wings``, ``half-car-wings``, ``eom_examples.disk``) is
  always the installed model ``symeom.models.<name>``; the working directory
  is never searched, so a ``models/`` folder lying there cannot shadow it;
* a **file path** (``my_car.py`` or ``path/to/my_car.py[:function]``) runs that
  file, with the user's rights: a model file is Python;
* ``package.module:function`` imports an installed module; the function must
  return a :class:`~symeom.symbolic.system.System` (checked before anything
  is derived).
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import pkgutil
import sys
from collections.abc import Callable
from pathlib import Path

from .errors import ModelError
from .symbolic import Equations, System, derive

__all__ = [
    "CODEGEN_MODELS", "ModelNotFound", "build", "derive_for_codegen", "load_equations",
    "load_model", "model_names", "presets", "regenerate_codegen",
]

#: The models with a committed generated module in ``codegen/``.
CODEGEN_MODELS = (
    "smd", "quarter_car", "bounce_pitch", "yaw_plane", "shimmy", "half_car",
    "half_car_wings", "smd_wing", "aircraft", "bicycle",
)

PACKAGE = "symeom.models"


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
        leaf = name.rpartition(".")[2]
        if not leaf.startswith("_"):
            out.append(name)
    return sorted(out)


def _from_file(target: str, func: str) -> Callable:
    file = Path(target).expanduser().resolve()
    if not file.is_file():
        raise ModelNotFound(None, f"model file not found: {target}")
    spec = importlib.util.spec_from_file_location(f"symeom_user_model_{file.stem}", file)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return _function(module, func or file.stem, target)


def _function(module, func: str, spec: str) -> Callable:
    obj = getattr(module, func, None)
    if obj is None or not callable(obj):
        raise ModelNotFound(None, f"model '{spec}' has no function '{func}'")
    return obj


def load_model(spec: str) -> Callable:
    """The model function that ``spec`` names (see the module docstring).

    Raises
    ------
    ModelNotFound
        With the known model names when a name is not installed.
    """
    target, _, func = spec.partition(":")
    if target.endswith(".py") or "/" in target or "\\" in target:
        return _from_file(target, func)
    name = target.replace("-", "_")
    if func:  # package.module:function, an installed module
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError:
            raise ModelNotFound(None, f"no installed module '{name}'") from None
        return _function(module, func, spec)
    try:
        module = importlib.import_module(f"{PACKAGE}.{name}")
    except ModuleNotFoundError as e:
        if e.name is not None and not e.name.startswith(PACKAGE):
            raise  # the model itself imports something missing
        known = ", ".join(model_names())
        raise ModelNotFound(None, f"unknown model '{spec}' (installed: {known}; or give a "
                                  "path to a model file)") from None
    return _function(module, name.rpartition(".")[2], spec)


def presets(spec: str) -> dict[str, dict]:
    """The named parameter sets of a model (its module's ``PRESETS``; ``{}`` if none)."""
    module = sys.modules[load_model(spec).__module__]
    return dict(getattr(module, "PRESETS", {}))


def build(spec: str, **kwargs) -> System:
    """Call the model function of ``spec`` with ``kwargs`` and check it gave a System."""
    fn = load_model(spec)
    try:
        accepted = inspect.signature(fn).parameters
    except (TypeError, ValueError):
        accepted = {}
    if "symbolic" not in accepted and not any(p.kind == p.VAR_KEYWORD
                                              for p in accepted.values()):
        raise ModelError(None, f"'{spec}' is not a model function: it takes no 'symbolic' "
                               "argument (a model is name(symbolic=(), **values) -> System)")
    system = fn(**kwargs)
    if not isinstance(system, System):
        raise ModelError(None, f"'{spec}' returned a {type(system).__name__}, not a "
                               "symeom System")
    return system


def load_equations(spec: str, convention: str = "consistent", **kwargs) -> Equations:
    """Equations of a model spec.

    The model's own ``<name>_equations`` is used if its module has one (e.g. the
    bicycle's lean/steer form); otherwise the function is called with
    ``kwargs`` and a returned :class:`~symeom.symbolic.equations.Equations` is
    used as is, a :class:`~symeom.symbolic.system.System` derived in ``convention``.
    """
    fn = load_model(spec)
    module = sys.modules.get(fn.__module__)
    special = getattr(module, f"{fn.__name__}_equations", None)
    result = special(convention=convention, **kwargs) if special else fn(**kwargs)
    if isinstance(result, Equations):
        return result
    if isinstance(result, System):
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
