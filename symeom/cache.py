"""A disk cache of derived equations, so that a second run does not derive again.

:meth:`EquationCache.derive` is :func:`symeom.derive` with a cache in front.
An entry is found only when everything that decides the equations is the same:

* the **system**: a fingerprint of every item's fields, exact (numbers as
  SymPy ``srepr``, so symbol assumptions count) -- this covers the model's
  symbols and numeric values;
* the **code of the items' classes**: every user-defined class of each item's
  MRO (in a model file, in a helper module imported anywhere -- also inside
  the model function -- or defined inside the model function), described by
  its bytecode, constants, closures and the module-level values its methods
  read (:func:`class_fingerprint`), so that editing the code that computes an
  item's matrices can never bring back an old entry; a class whose code reads
  something without an exact description is not cached (a
  :class:`~symeom.errors.ModelWarning` says so);
* the **model source**: the source file of the model function's module and
  of the model modules it imports (when the caller names the model function);
* the **convention**;
* the **symeom version and the source of its symbolic core** (``items``,
  ``symbolic``, ``parameters``, ``errors``), and the SymPy and Python versions.

Entries live in the user's cache folder (``$SYMEOM_CACHE_DIR``, else
``$XDG_CACHE_HOME/symeom`` or ``~/.cache/symeom``; ``~/Library/Caches/symeom``
on macOS, ``%LOCALAPPDATA%\\symeom\\cache`` on Windows), one pickle per key,
written atomically.  A stale entry is never found (its key differs); an entry
that cannot be read, or whose stored key or type does not match, is deleted
and the equations are derived again.  ``SYMEOM_CACHE=0`` turns the cache off.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import os
import pickle
import platform
import sys
import tempfile
import time
import warnings
from collections.abc import Callable
from pathlib import Path
from types import CodeType, FunctionType, ModuleType
from typing import Any

import numpy as np
import sympy as sp

from .errors import ModelWarning
from .symbolic import Equations, System, derive

__all__ = ["EquationCache", "cache_folder", "default_cache", "system_fingerprint"]

FORMAT = 1
#: entries kept (least recently used ones beyond this are removed)
MAX_ENTRIES = 200


def cache_folder() -> Path:
    """The user's cache folder for symeom (see the module docstring)."""
    env = os.environ.get("SYMEOM_CACHE_DIR")
    if env:
        return Path(env).expanduser()
    if sys.platform == "win32":
        base = os.environ.get("LOCALAPPDATA") or str(Path.home() / "AppData" / "Local")
        return Path(base) / "symeom" / "cache"
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Caches" / "symeom"
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "symeom"


class Uncacheable(TypeError):
    """A system holds a value the fingerprint cannot describe exactly."""


def _canonical(obj: Any, seen: dict[int, int]) -> str:
    """An exact, deterministic text of ``obj`` (items, SymPy objects, numbers, containers)."""
    if obj is None or isinstance(obj, (bool, int, str, bytes)):
        return repr(obj)
    if isinstance(obj, float):
        return float.hex(obj)
    if isinstance(obj, complex):
        return f"complex({obj.real.hex()},{obj.imag.hex()})"
    if isinstance(obj, sp.MatrixBase):
        return f"Matrix{obj.shape}[" + ",".join(sp.srepr(e) for e in obj) + "]"
    if isinstance(obj, sp.Basic):
        return sp.srepr(obj)
    if isinstance(obj, np.ndarray):
        return f"ndarray({obj.dtype.str},{obj.shape},{obj.tobytes().hex()})"
    if isinstance(obj, np.generic):
        return _canonical(obj.item(), seen)
    if isinstance(obj, (list, tuple)):
        return type(obj).__name__ + "[" + ",".join(_canonical(x, seen) for x in obj) + "]"
    if isinstance(obj, (set, frozenset)):
        return "set[" + ",".join(sorted(_canonical(x, seen) for x in obj)) + "]"
    if isinstance(obj, dict):
        pairs = sorted((_canonical(k, seen), _canonical(v, seen)) for k, v in obj.items())
        return "dict[" + ",".join(f"{k}:{v}" for k, v in pairs) + "]"
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type) or hasattr(obj, "__dict__"):
        if id(obj) in seen:
            return f"ref{seen[id(obj)]}"
        seen[id(obj)] = len(seen)
        cls = type(obj)
        if callable(obj) and not dataclasses.is_dataclass(obj):
            raise Uncacheable(f"cannot fingerprint a {cls.__name__}")
        fields = dict(vars(obj)) if hasattr(obj, "__dict__") else {}
        if dataclasses.is_dataclass(obj):
            for f in dataclasses.fields(obj):
                fields.setdefault(f.name, getattr(obj, f.name))
        body = ",".join(f"{k}={_canonical(v, seen)}" for k, v in sorted(fields.items()))
        return f"{cls.__module__}.{cls.__qualname__}({body})"
    raise Uncacheable(f"cannot fingerprint a {type(obj).__name__}")


def _is_user_module(name: str | None) -> bool:
    """Whether a module is the user's code (not symeom's core, the stdlib or a package)."""
    module = sys.modules.get(name or "")
    if module is None:
        return name not in (None, "builtins")
    file = getattr(module, "__file__", None)
    if not file:
        return name not in sys.builtin_module_names
    resolved = str(Path(file).resolve())
    core = str(Path(__file__).resolve().parent)
    if resolved.startswith(core):
        return module.__name__.startswith("symeom.models")
    return not resolved.startswith((sys.base_prefix, sys.prefix))


def _is_user_object(obj: Any) -> bool:
    """Whether a class or function is the user's code: not found under its own name in a
    library module (symeom's core, the stdlib, an installed package).  A class made by
    ``exec`` claims the module ``builtins``; one defined in a function is not reachable
    by its qualified name: both count as the user's."""
    name = getattr(obj, "__module__", None)
    if _is_user_module(name):
        return True
    found: Any = sys.modules.get(name or "")
    for part in getattr(obj, "__qualname__", "<?>").split("."):
        found = getattr(found, part, None)
    return found is not obj


def _code_text(code: CodeType, names: set[str]) -> str:
    """Exact text of a code object (bytecode, constants, nested code); collects its names."""
    names.update(code.co_names)
    consts = []
    for c in code.co_consts:
        if isinstance(c, CodeType):
            consts.append(_code_text(c, names))
        else:
            consts.append(repr(c) if not isinstance(c, float) else float.hex(c))
    return (f"code({code.co_qualname if hasattr(code, 'co_qualname') else code.co_name};"
            f"{code.co_code.hex()};{code.co_names};{code.co_varnames};{code.co_freevars};"
            f"[{','.join(consts)}])")


def _function_text(fn: Any, seen: dict[int, str]) -> str:
    """Exact text of a user function: its code, defaults, closure and the globals it reads."""
    if id(fn) in seen:
        return seen[id(fn)]
    seen[id(fn)] = f"fn-ref{len(seen)}"
    names: set[str] = set()
    parts = [_code_text(fn.__code__, names),
             _canonical(fn.__defaults__, {}), _canonical(fn.__kwdefaults__, {})]
    for cell in fn.__closure__ or ():
        try:
            parts.append(_value_text(cell.cell_contents, seen))
        except ValueError:  # an empty cell
            parts.append("empty")
    glob = getattr(fn, "__globals__", {})
    for name in sorted(names):
        if name in glob:
            parts.append(f"{name}={_value_text(glob[name], seen)}")
    return "function(" + ";".join(parts) + ")"


def _value_text(value: Any, seen: dict[int, str]) -> str:
    """Text of a value user code reads: user classes and functions by their code."""
    if isinstance(value, ModuleType):
        path = getattr(value, "__file__", None)
        if _is_user_module(value.__name__) and path:
            return f"module({value.__name__};{_file_hash(path)})"
        return f"module({value.__name__})"
    if isinstance(value, (staticmethod, classmethod)):
        return type(value).__name__ + "(" + _value_text(value.__func__, seen) + ")"
    if isinstance(value, property):
        return "property(" + ",".join(_value_text(f, seen) for f in
                                      (value.fget, value.fset, value.fdel)) + ")"
    if isinstance(value, type):
        return class_fingerprint(value, seen)
    if isinstance(value, FunctionType):
        if not _is_user_object(value):
            return f"function({value.__module__}.{value.__qualname__})"
        return _function_text(value, seen)
    if isinstance(value, (list, tuple)):
        return type(value).__name__ + "[" + ",".join(_value_text(v, seen) for v in value) + "]"
    if isinstance(value, dict) and all(isinstance(k, str) for k in value):
        return "dict[" + ",".join(f"{k}:{_value_text(v, seen)}"
                                  for k, v in sorted(value.items())) + "]"
    if callable(value) and not _is_user_module(getattr(value, "__module__", None)):
        return f"callable({getattr(value, '__module__', '')}.{getattr(value, '__qualname__', '')})"
    return _canonical(value, {})


#: class attributes that are bookkeeping, not behaviour (the methods made from them are hashed)
_CLASS_BOOKKEEPING = frozenset({"__dict__", "__weakref__", "__module__", "__doc__",
                                "__annotations__", "__dataclass_fields__",
                                "__dataclass_params__", "__match_args__", "_abc_impl"})


def class_fingerprint(cls: type, seen: dict[int, str] | None = None) -> str:
    """Exact text of the code of a class: every user class of its MRO, method by method.

    symeom's own item classes and third-party classes are named only (the core
    hash and the package versions cover them); a user's class -- in a model
    file, a helper module imported anywhere, or defined inside the model
    function -- is described by its bytecode, constants and the module-level
    values its methods read, so that any change to the code that computes an
    item's matrices changes the key, whether or not its file is known.

    Raises
    ------
    Uncacheable
        If a method reads a value that has no exact description.
    """
    seen = {} if seen is None else seen
    if id(cls) in seen:
        return seen[id(cls)]
    seen[id(cls)] = f"class-ref{len(seen)}"
    parts = []
    for base in cls.__mro__:
        if not _is_user_object(base):
            parts.append(f"{base.__module__}.{base.__qualname__}")
            continue
        attrs = ",".join(f"{k}={_value_text(v, seen)}" for k, v in sorted(vars(base).items())
                         if k not in _CLASS_BOOKKEEPING)
        parts.append(f"{base.__module__}.{base.__qualname__}{{{attrs}}}")
    return "class(" + ";".join(parts) + ")"


def items_code_fingerprint(system: System) -> str:
    """SHA-256 of the code of the classes of the system's items (see :func:`class_fingerprint`)."""
    seen: dict[int, str] = {}
    classes = sorted({type(i) for i in system.items} | {type(system)},
                     key=lambda c: (c.__module__, c.__qualname__, id(c)))
    try:
        text = "|".join(class_fingerprint(c, seen) for c in classes)
    except (Uncacheable, RecursionError) as e:
        raise Uncacheable(f"the code of an item class cannot be fingerprinted ({e})") from None
    return hashlib.sha256(text.encode()).hexdigest()


def system_fingerprint(system: System) -> str:
    """SHA-256 of an exact description of the system (name, options, parameters, items).

    Raises
    ------
    Uncacheable
        If an item holds a value that has no exact description (then nothing is cached).
    """
    text = _canonical({"name": system.name, "parameters": list(system.parameters),
                       "options": {k: v for k, v in vars(system).items()
                                   if k not in ("items", "_by_name", "parameters", "name")},
                       "items": list(system.items)}, {})
    return hashlib.sha256(text.encode()).hexdigest()


def _file_hash(path: str | os.PathLike) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@functools.lru_cache(maxsize=1)
def core_hash() -> str:
    """Hash of the symeom version and the source of the stages that derive the equations."""
    __version__ = sys.modules["symeom"].__version__
    root = Path(__file__).resolve().parent
    files = [root / "parameters.py", root / "errors.py"]
    for stage in ("items", "symbolic"):
        files += sorted((root / stage).rglob("*.py"))
    h = hashlib.sha256(f"symeom {__version__}; sympy {sp.__version__}; python "
                       f"{platform.python_version()}; format {FORMAT}".encode())
    for f in files:
        h.update(str(f.relative_to(root)).encode())
        h.update(_file_hash(f).encode())
    return h.hexdigest()


def _model_modules(module: ModuleType) -> list[ModuleType]:
    """The model's module and the model modules it uses (its globals), recursively.

    Third-party and symeom-core modules are left out (their versions and the core
    hash are part of the key already).
    """
    prefix = (sys.base_prefix, sys.prefix)
    core = str(Path(__file__).resolve().parent)
    out: dict[str, ModuleType] = {}
    todo = [module]
    while todo:
        m = todo.pop()
        file = getattr(m, "__file__", None)
        if m.__name__ in out or not file or not file.endswith(".py"):
            continue
        resolved = str(Path(file).resolve())
        in_core = resolved.startswith(core) and not m.__name__.startswith("symeom.models")
        if m is not module and (in_core or resolved.startswith(prefix)):
            continue
        out[m.__name__] = m
        for value in vars(m).values():
            dep = value if isinstance(value, ModuleType) else \
                sys.modules.get(getattr(value, "__module__", "") or "")
            if isinstance(dep, ModuleType):
                todo.append(dep)
    return [out[k] for k in sorted(out)]


def source_hash(fn: Callable | ModuleType) -> str:
    """Hash of the source files of a model function's module and of its model imports."""
    module = fn if isinstance(fn, ModuleType) else sys.modules.get(fn.__module__)
    if module is None:
        return "unknown"
    h = hashlib.sha256()
    for m in _model_modules(module):
        h.update(m.__name__.encode())
        h.update(_file_hash(m.__file__ or "").encode())  # every one has a file
    return h.hexdigest()


def _discard(path: Path) -> None:
    try:
        path.unlink(missing_ok=True)
    except OSError:
        pass


@dataclasses.dataclass
class EquationCache:
    """Derived equations on disk (see the module docstring).

    Parameters
    ----------
    folder : path, optional
        Where the entries go (default :func:`cache_folder`).
    enabled : bool, optional
        ``False`` derives every time (default: on unless ``SYMEOM_CACHE=0``).

    Attributes
    ----------
    hits, misses : int
        Lookups answered from disk / derived, in this object's life.
    last : {"hit", "miss", "off"} or None
        What the last :meth:`derive` call did.
    uncacheable : str or None
        Why the last uncached system could not be fingerprinted.
    """

    folder: Path | None = None
    enabled: bool | None = None
    hits: int = 0
    misses: int = 0
    last: str | None = None
    uncacheable: str | None = None

    def __post_init__(self) -> None:
        self.folder = Path(self.folder) if self.folder is not None else cache_folder()
        if self.enabled is None:
            self.enabled = os.environ.get("SYMEOM_CACHE", "1").strip().lower() not in (
                "0", "no", "off", "false")

    def key(self, system: System, convention: str = "consistent",
            source: Callable | ModuleType | None = None) -> str:
        """The entry key of a derivation (hex SHA-256)."""
        parts = [core_hash(), convention, system_fingerprint(system),
                 items_code_fingerprint(system),
                 source_hash(source) if source is not None else "-"]
        return hashlib.sha256("|".join(parts).encode()).hexdigest()

    @property
    def _root(self) -> Path:
        """``folder``, which ``__post_init__`` has set."""
        return self.folder if self.folder is not None else cache_folder()

    def path(self, key: str) -> Path:
        """File of an entry."""
        return self._root / f"{key[:2]}" / f"{key}.pickle"

    def get(self, key: str) -> Equations | None:
        """The cached equations of ``key``, or None (a broken entry is removed)."""
        path = self.path(key)
        try:
            with open(path, "rb") as f:
                entry = pickle.load(f)
        except OSError:  # no entry, or no cache folder
            return None
        except Exception:  # unreadable, truncated, from another version: derive again
            _discard(path)
            return None
        if not (isinstance(entry, dict) and entry.get("format") == FORMAT
                and entry.get("key") == key and isinstance(entry.get("equations"), Equations)):
            _discard(path)
            return None
        try:
            os.utime(path)  # recently used
        except OSError:
            pass
        return entry["equations"]

    def put(self, key: str, eqs: Equations) -> Path | None:
        """Store ``eqs`` under ``key`` (atomically); None if the folder cannot be written."""
        path = self.path(key)
        entry = {"format": FORMAT, "key": key, "created": time.time(),
                 "equations": dataclasses.replace(eqs, system=None)}
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".pickle")
            try:
                with os.fdopen(fd, "wb") as f:
                    pickle.dump(entry, f, protocol=pickle.HIGHEST_PROTOCOL)
                os.replace(tmp, path)
            except BaseException:
                Path(tmp).unlink(missing_ok=True)
                raise
        except (OSError, pickle.PicklingError, TypeError, AttributeError):
            return None
        self._prune()
        return path

    def _prune(self) -> None:
        try:
            entries = sorted(self._root.glob("*/*.pickle"), key=lambda p: p.stat().st_mtime)
        except OSError:
            return
        for old in entries[:-MAX_ENTRIES] if len(entries) > MAX_ENTRIES else ():
            _discard(old)

    def clear(self) -> int:
        """Remove every entry; the number removed."""
        n = 0
        for p in self._root.glob("*/*.pickle"):
            _discard(p)
            n += 1
        return n

    def derive(self, system: System, convention: str = "consistent",
               source: Callable | ModuleType | None = None) -> Equations:
        """:func:`symeom.derive` of ``system``, from the cache when it holds this derivation.

        Parameters
        ----------
        system : System
            The model.
        convention : {"consistent", "eom"}
            Velocity convention.
        source : callable or module, optional
            The model function (its source files become part of the key).

        Returns
        -------
        Equations
            With ``system`` attached; ``derivation_seconds`` is the time of the
            original derivation.
        """
        if not self.enabled:
            self.last = "off"
            return derive(system, convention=convention)
        try:
            key = self.key(system, convention, source)
        except Uncacheable as e:
            self.last = "off"
            self.uncacheable = str(e)
            warnings.warn(f"not cached: {e}; the equations are derived every time",
                          ModelWarning, stacklevel=2)
            return derive(system, convention=convention)
        eqs = self.get(key)
        if eqs is not None:
            self.hits += 1
            self.last = "hit"
            return dataclasses.replace(eqs, system=system)
        eqs = derive(system, convention=convention)
        self.misses += 1
        self.last = "miss"
        self.put(key, eqs)
        return eqs


@functools.cache
def _default(folder: str, enabled: bool) -> EquationCache:
    return EquationCache(Path(folder), enabled)


def default_cache() -> EquationCache:
    """The process-wide cache of :func:`cache_folder` (honours ``SYMEOM_CACHE``)."""
    enabled = os.environ.get("SYMEOM_CACHE", "1").strip().lower() not in (
        "0", "no", "off", "false")
    return _default(str(cache_folder()), enabled)
