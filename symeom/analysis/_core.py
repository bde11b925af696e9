"""Shared plumbing of :mod:`symeom.analysis`: turning the accepted inputs into matrices.

Every public analysis function accepts either

1. a :class:`control.StateSpace` (with named states, inputs and outputs), or
2. a *compiled model*: any object with attributes ``states``, ``inputs``, ``outputs``
   (lists of str), ``parameters`` (objects with ``.name``, ``.default``, ``.unit``) and a
   method ``state_space(**params) -> (A, B, C, D)`` whose results broadcast over array
   valued parameters (shape ``S + (n, n)`` etc.).

A plain ``(A, B, C, D)`` tuple of arrays is accepted too (states, inputs and outputs are
then named ``x0, x1, ...``, ``u0, ...``, ``y0, ...``), and a
:class:`~symeom.state_space.LabelledStateSpace` (a ``state_space()`` result) with its labels.

A compiled model may also have ``subsystem(inputs, outputs)`` (symeom's numeric models
do): the functions then evaluate only what they use (:func:`state_matrix` for ``A``,
:func:`linear_system` for some outputs), so an output that is not finite at some
parameter values does not stop the others.  Points of a batch that a model could not
evaluate are NaN (the model warns); the functions carry them through as NaN.
"""

from __future__ import annotations

import functools
import inspect
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import NonFiniteError, ParameterError, UnknownSignalError
from ..state_space import LabelledStateSpace

if TYPE_CHECKING:
    import control

__all__ = [
    "LinearSystem", "analysis_options", "as_linear_system", "finite_array", "is_compiled_model",
    "linear_system", "model_parameters", "resolve_indices", "state_matrix",
]


@functools.cache
def analysis_options(function: Callable[..., Any]) -> dict[str, Any]:
    """The options of an analysis function, with their defaults: its keyword-only
    parameters (``params`` not counted)."""
    return {p.name: p.default for p in inspect.signature(function).parameters.values()
            if p.kind is p.KEYWORD_ONLY and p.name != "params"}


def _differs(value: Any, default: Any) -> bool:
    """True unless ``value`` is ``default`` (or equal to it as a plain value)."""
    if value is default:
        return False
    try:
        return not bool(value == default)
    except (TypeError, ValueError):  # an array compared elementwise
        return True


def model_parameters(function: Callable[..., Any], model: Any,
                     params: Mapping[str, Any] | None, kwargs: Mapping[str, Any],
                     given: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The model parameter values an analysis function was given, options kept apart.

    Model parameters go in ``params=`` (a mapping, as in python-control's
    ``input_output_response``); as plain keywords (``**kwargs``) they still work.  A
    keyword that names both one of ``function``'s options and a parameter of ``model``
    is bound by Python to the option: in the keyword form such a call is refused, naming
    both, when the option is given a value other than its default (``given``: the
    function's arguments, ``locals()`` at its start), so that the parameter goes in
    ``params=`` and the option stays an option.

    Raises
    ------
    ParameterError
        ``params`` is not a mapping with string keys, a name is given both in ``params``
        and as a keyword, or (keyword form) an option is set whose name is also a
        parameter of the model.
    """
    where = f"{getattr(function, '__name__', 'analysis')}()"
    if params is not None and not (isinstance(params, Mapping)
                                   and all(isinstance(k, str) for k in params)):
        raise ParameterError(None, f"{where}: params must be a mapping of parameter names to "
                                   f"values, got {type(params).__name__}")
    if params is None:
        # only an option set to another value than its default can hide a parameter
        set_options = [] if given is None else [
            n for n, d in analysis_options(function).items()
            if n in given and _differs(given[n], d)]
        clash: list[str] = []
        if set_options:
            model_names = {str(getattr(p, "name", p)) for p in getattr(model, "parameters", ())}
            clash = sorted(n for n in set_options if n in model_names)
        if clash:
            listed = ", ".join(repr(n) for n in clash)
            raise ParameterError(
                getattr(model, "name", None),
                f"{listed} is both a model parameter and an option of {where}: the keyword "
                f"sets the option; pass the model parameters as params={{{clash[0]!r}: ...}} "
                "(and the option as a keyword)")
        return dict(kwargs)
    both = sorted(set(params) & set(kwargs))
    if both:
        raise ParameterError(None, f"{where}: parameter(s) {', '.join(both)} given both in "
                                   "params= and as keywords; give each once")
    return {**params, **kwargs}


def is_compiled_model(obj: Any) -> bool:
    """Return True if ``obj`` looks like a compiled symeom model (duck typing)."""
    return hasattr(obj, "state_space") and hasattr(obj, "states") and not _is_statespace(obj)


def _is_statespace(obj: Any) -> bool:
    # an object can only be a StateSpace if python-control has been imported already,
    # so avoid importing it (slow) just for this check
    control = sys.modules.get("control")
    return control is not None and isinstance(obj, control.StateSpace)


@dataclass
class LinearSystem:
    """Numeric linear system ``x' = A x + B u``, ``y = C x + D u`` with names.

    The analysis toolkit's :class:`~symeom.state_space.StateSpaceLike` (the shape of
    every stage's state space), with the parameter values it was evaluated at.

    The matrices may carry leading batch dimensions ``S`` (``A`` of shape ``S + (n, n)``)
    when a compiled model was evaluated with array-valued parameters.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    name: str = ""
    params: dict[str, Any] = field(default_factory=dict)

    @property
    def batch_shape(self) -> tuple[int, ...]:
        """Leading (parameter) dimensions ``S`` of the matrices."""
        return self.A.shape[:-2]

    def require_unbatched(self, what: str) -> None:
        """Raise ``ValueError`` if the system has batch dimensions."""
        if self.batch_shape:
            raise ValueError(
                f"{what} needs scalar parameter values; got parameter arrays giving batch "
                f"shape {self.batch_shape} (use symeom.analysis.sweep for parameter grids)"
            )

    def to_control(self) -> control.StateSpace:
        """A :class:`control.StateSpace` with the state, input and output labels (one
        system: no batch dimensions)."""
        self.require_unbatched("to_control")
        return LabelledStateSpace(self.A, self.B, self.C, self.D, states=self.states,
                                  inputs=self.inputs, outputs=self.outputs,
                                  name=self.name).to_control()

    def select(
        self,
        inputs: Sequence[str | int] | str | int | None = None,
        outputs: Sequence[str | int] | str | int | None = None,
    ) -> LinearSystem:
        """Return the subsystem with the chosen inputs/outputs (names or indices)."""
        if inputs is None and outputs is None:
            return self
        iu = resolve_indices(inputs, self.inputs, "input")
        iy = resolve_indices(outputs, self.outputs, "output")
        return LinearSystem(
            self.A,
            self.B[..., :, iu],
            self.C[..., iy, :],
            self.D[..., iy, :][..., :, iu],
            list(self.states),
            [self.inputs[i] for i in iu],
            [self.outputs[i] for i in iy],
            self.name,
            dict(self.params),
        )


def finite_array(value: Any, name: str, what: str = "") -> np.ndarray:
    """``value`` as a float array, refused by name if it holds NaN or infinity.

    Raises
    ------
    NonFiniteError
        Naming the argument and the first bad entries.
    """
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as e:
        raise NonFiniteError(None, f"{name} must be real numbers{what}: {e}") from None
    if np.isfinite(arr).all():
        return arr
    bad = ~np.isfinite(arr)
    if bad.any():
        where = np.argwhere(bad)[:3]
        shown = ", ".join(f"{name}[{', '.join(map(str, w))}] = {arr[tuple(w)]}" if arr.ndim
                          else f"{name} = {float(arr)}" for w in where)
        raise NonFiniteError(None, f"{name} holds {int(bad.sum())} non-finite value(s) "
                                   f"({shown}){what}; give finite numbers")
    return arr


def resolve_indices(
    selection: Sequence[str | int] | str | int | None, names: Sequence[str], kind: str
) -> list[int]:
    """Translate names or indices into a list of indices into ``names``.

    ``None`` selects everything; a single str/int selects one entry.
    """
    if selection is None:
        return list(range(len(names)))
    if isinstance(selection, str | int | np.integer):
        selection = [selection]
    out = []
    for s in selection:
        if isinstance(s, str):
            if s not in names:
                raise UnknownSignalError(None, f"unknown {kind} {s!r}; the model's {kind}s: "
                                               f"{list(names)}")
            out.append(list(names).index(s))
        else:
            if isinstance(s, bool) or not isinstance(s, int | np.integer):
                raise UnknownSignalError(None, f"{kind} {s!r} is neither a name nor an index; "
                                               f"the model's {kind}s: {list(names)}")
            i = int(s)
            if not -len(names) <= i < len(names):
                raise UnknownSignalError(None, f"{kind} index {i} out of range for "
                                               f"{len(names)} {kind}s")
            out.append(i % len(names))
    return out


def _labels(obj: Any, attr: str, n: int, prefix: str) -> list[str]:
    names = getattr(obj, attr, None)
    if names is None:
        return [f"{prefix}{i}" for i in range(n)]
    names = list(map(str, names))
    return names if len(names) == n else [f"{prefix}{i}" for i in range(n)]


def as_linear_system(sys: Any, *, params: Mapping[str, Any] | None = None,
                     **kwargs: Any) -> LinearSystem:
    """Convert a StateSpace, compiled model or ``(A, B, C, D)`` tuple to :class:`LinearSystem`.

    Parameters
    ----------
    sys : control.StateSpace, compiled model or tuple
        The system.  Parameter values ``params`` are only allowed for compiled models.
    params : mapping, optional
        Parameter values forwarded to ``sys.state_space``.
    **kwargs
        Parameter values as keywords (as ``params``).

    Returns
    -------
    LinearSystem

    Examples
    --------
    >>> import control
    >>> lin = as_linear_system(control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]]))
    >>> lin.A.shape
    (1, 1)
    """
    return _as_linear_system(sys, model_parameters(as_linear_system, sys, params, kwargs,
                                                   locals()))


def _as_linear_system(sys: Any, params: dict[str, Any]) -> LinearSystem:
    """:func:`as_linear_system` with the parameter values already gathered."""
    if _is_statespace(sys):
        if params:
            raise TypeError(
                "parameter values were given but a control.StateSpace has no parameters: "
                f"{sorted(params)}"
            )
        A, B, C, D = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
        n, m, p = A.shape[0], B.shape[1], C.shape[0]
        return LinearSystem(
            A,
            B,
            C,
            D,
            [str(s) for s in sys.state_labels] if n else [],
            [str(s) for s in sys.input_labels] if m else [],
            [str(s) for s in sys.output_labels] if p else [],
            str(getattr(sys, "name", "") or ""),
        )
    if is_compiled_model(sys):
        A, B, C, D = sys.state_space(**params)
        A, B, C, D = np.asarray(A), np.asarray(B), np.asarray(C), np.asarray(D)
        n, m, p = A.shape[-1], B.shape[-1], C.shape[-2]
        return LinearSystem(
            A,
            B,
            C,
            D,
            _labels(sys, "states", n, "x"),
            _labels(sys, "inputs", m, "u"),
            _labels(sys, "outputs", p, "y"),
            str(getattr(sys, "name", "") or ""),
            dict(params),
        )
    if isinstance(sys, tuple | list) and len(sys) == 4:
        if params:
            raise TypeError("parameter values were given for a plain (A, B, C, D) tuple")
        A, B, C, D = (np.atleast_2d(np.asarray(m, dtype=float)) for m in sys)
        n, m, p = A.shape[-1], B.shape[-1], C.shape[-2]
        # a LabelledStateSpace (a state_space() result) brings its labels
        return LinearSystem(
            A,
            B,
            C,
            D,
            _labels(sys, "states", n, "x"),
            _labels(sys, "inputs", m, "u"),
            _labels(sys, "outputs", p, "y"),
            str(getattr(sys, "name", "") or ""),
        )
    raise TypeError(
        "expected a control.StateSpace, a compiled symeom model (with .state_space()) or an "
        f"(A, B, C, D) tuple; got {type(sys).__name__}"
    )


def linear_system(
    sys: Any,
    inputs: Sequence[str | int] | str | int | None = None,
    outputs: Sequence[str | int] | str | int | None = None,
    *,
    params: Mapping[str, Any] | None = None,
    **kwargs: Any,
) -> LinearSystem:
    """:func:`as_linear_system` of the chosen inputs and outputs only.

    A compiled model with ``subsystem`` (symeom's numeric models) evaluates just those
    rows and columns, so an output that is not finite at these parameter values (an angle
    of attack ``w / u`` at ``u = 0``, say) does not prevent the others.  Model parameters
    go in ``params`` (or as keywords, see :func:`model_parameters`).
    """
    return _linear_system(sys, inputs, outputs,
                          model_parameters(linear_system, sys, params, kwargs, locals()))


def _linear_system(sys: Any, inputs: Sequence[str | int] | str | int | None,
                   outputs: Sequence[str | int] | str | int | None, params: dict[str, Any]
                   ) -> LinearSystem:
    """:func:`linear_system` with the parameter values already gathered
    (:func:`model_parameters`, once per analysis call)."""
    if is_compiled_model(sys) and hasattr(sys, "subsystem") and (
        inputs is not None or outputs is not None
    ):
        iu = None if inputs is None else resolve_indices(inputs, list(sys.inputs), "input")
        iy = None if outputs is None else resolve_indices(outputs, list(sys.outputs), "output")
        return _as_linear_system(sys.subsystem(iu, iy), params)
    return _as_linear_system(sys, params).select(inputs, outputs)


def state_matrix(sys: Any, *, params: Mapping[str, Any] | None = None,
                 **kwargs: Any) -> np.ndarray:
    """The state matrix ``A`` only (shape ``S + (n, n)``); for symeom's compiled models
    without evaluating the output matrices (which ``A`` does not need).  Model parameters
    go in ``params`` (or as keywords)."""
    params = model_parameters(state_matrix, sys, params, kwargs, locals())
    if is_compiled_model(sys) and hasattr(sys, "subsystem"):
        return np.asarray(sys.subsystem([], []).state_space(**params).A)
    return as_linear_system(sys, params=params).A


def batched_eigvals(sys: Any, *, params: Mapping[str, Any] | None = None,
                    **kwargs: Any) -> np.ndarray:
    """Eigenvalues, shape ``S + (n,)``, using ``sys.eigenvalues`` when the model has it.

    Points of a batch where ``A`` cannot be formed are NaN (the compiled model warns);
    only ``A`` is needed, not the output matrices.  Model parameters go in ``params``
    (or as keywords).
    """
    params = model_parameters(batched_eigvals, sys, params, kwargs, locals())
    if is_compiled_model(sys) and hasattr(sys, "eigenvalues"):
        return np.asarray(sys.eigenvalues(**params))
    return finite_eigvals(state_matrix(sys, params=params))


def finite_eigvals(A: np.ndarray) -> np.ndarray:
    """Eigenvalues of a stack of matrices; NaN where a matrix is not finite (a bad point)."""
    A = np.asarray(A)
    finite = np.isfinite(A).all(axis=(-2, -1))
    if finite.all():
        return np.linalg.eigvals(A)
    out = np.full(A.shape[:-1], np.nan, dtype=complex)
    out[finite] = np.linalg.eigvals(A[finite])
    return out
