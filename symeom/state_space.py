"""The one state-space record of every stage: ``A, B, C, D`` with labelled signals.

``x' = A x + B u``, ``y = C x + D u``.  The symbolic stage
(:meth:`~symeom.symbolic.equations.Equations.state_space`, SymPy matrices), the compiled
models (:meth:`~symeom.numeric.compiled.CompiledModel.state_space`, arrays with leading
batch dimensions) and the analysis toolkit (:class:`~symeom.analysis.LinearSystem`) all
give the shape :class:`StateSpaceLike`: the four matrices and the names of the states,
inputs and outputs.  :class:`LabelledStateSpace` is the record the first two return; it
unpacks as ``A, B, C, D`` (it is the 4-tuple it replaces, with the labels as attributes)
and converts to a :class:`control.StateSpace` with the labels (:meth:`~LabelledStateSpace.
to_control`), as python-control users expect.

A generated module (``codegen/``) imports only NumPy: its ``state_space()`` returns its own
copy of :class:`~symeom.numeric.StateSpaceMatrices` (the same ``A, B, C, D`` fields) and it
names the signals in its ``STATES``, ``INPUTS``, ``OUTPUTS``;
:meth:`LabelledStateSpace.of_model` labels such a result (or any compiled model's).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any, NamedTuple, Protocol, runtime_checkable

import numpy as np

from .errors import ParameterError

if TYPE_CHECKING:
    import control

__all__ = ["LabelledStateSpace", "StateSpaceLike"]


@runtime_checkable
class StateSpaceLike(Protocol):
    """What every stage's state space has: the matrices and the signal names."""

    @property
    def A(self) -> Any: ...  # noqa: N802 (the names of the state-space form)

    @property
    def B(self) -> Any: ...  # noqa: N802

    @property
    def C(self) -> Any: ...  # noqa: N802

    @property
    def D(self) -> Any: ...  # noqa: N802

    @property
    def states(self) -> Sequence[str]: ...

    @property
    def inputs(self) -> Sequence[str]: ...

    @property
    def outputs(self) -> Sequence[str]: ...


class _Matrices(NamedTuple):
    A: Any
    B: Any
    C: Any
    D: Any


def _as_array(m: Any, what: str) -> np.ndarray:
    """A matrix (SymPy or array) as floats, refused by name when it holds symbols."""
    if isinstance(m, np.ndarray):
        return np.asarray(m, dtype=float)
    free: set[Any] = getattr(m, "free_symbols", set())
    if free:
        names = ", ".join(sorted(str(s) for s in free))
        raise ParameterError(None, f"{what} holds the symbols {names}: substitute numbers "
                                   "(Equations.subs) or compile the equations first")
    rows, cols = getattr(m, "shape", np.shape(m))
    return np.array(np.asarray(m).tolist() if rows and cols else np.zeros((rows, cols)),
                    dtype=float).reshape(rows, cols)


class LabelledStateSpace(_Matrices):
    """``A, B, C, D`` of ``x' = A x + B u``, ``y = C x + D u`` with the signal names.

    Unpacks (and compares, and indexes) as the tuple ``(A, B, C, D)``; ``states``,
    ``inputs``, ``outputs`` (tuples of str) and ``name`` are attributes.

    Parameters
    ----------
    A, B, C, D : sympy.Matrix or numpy.ndarray
        The matrices; arrays may carry leading batch dimensions (``A`` of shape
        ``S + (nx, nx)``), one per parameter array of the evaluation.
    states, inputs, outputs : sequence of str
        Names of the entries of ``x``, ``u``, ``y``.
    name : str
        The system's name.

    Examples
    --------
    >>> import numpy as np
    >>> ss = LabelledStateSpace(np.array([[-1.0]]), np.array([[1.0]]), np.array([[2.0]]),
    ...                         np.zeros((1, 1)), states=["x"], inputs=["u"], outputs=["y"])
    >>> A, B, C, D = ss
    >>> ss.to_control().output_labels
    ['y']
    """

    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    name: str

    def __new__(cls, A: Any, B: Any, C: Any, D: Any, *, states: Iterable[str] = (),
                inputs: Iterable[str] = (), outputs: Iterable[str] = (), name: str = ""
                ) -> LabelledStateSpace:
        self = super().__new__(cls, A, B, C, D)
        labels = {"states": tuple(states), "inputs": tuple(inputs),
                  "outputs": tuple(outputs), "name": str(name)}
        for key, value in labels.items():
            object.__setattr__(self, key, value)
        return self

    def __setattr__(self, key: str, value: Any) -> None:
        raise AttributeError(f"LabelledStateSpace is immutable (setting {key!r})")

    def _replace(self, **changes: Any) -> LabelledStateSpace:
        """A copy with some matrices or labels replaced (labels kept unless given)."""
        fields = {k: changes.pop(k, getattr(self, k))
                  for k in ("A", "B", "C", "D", "states", "inputs", "outputs", "name")}
        if changes:
            raise TypeError(f"unknown fields {sorted(changes)}")
        return type(self)(**fields)

    def __reduce__(self) -> tuple[Any, ...]:
        return (_rebuild, (type(self), tuple(self), self.states, self.inputs, self.outputs,
                           self.name))

    def __repr__(self) -> str:
        shape = getattr(self.A, "shape", ())
        return (f"{type(self).__name__}({self.name!r}, A{tuple(shape)}, "
                f"states={list(self.states)}, inputs={list(self.inputs)}, "
                f"outputs={list(self.outputs)})")

    @property
    def batch_shape(self) -> tuple[int, ...]:
        """Leading (parameter) dimensions of the matrices (``()`` for one system)."""
        return tuple(np.shape(self.A)[:-2]) if isinstance(self.A, np.ndarray) else ()

    def to_control(self) -> control.StateSpace:
        """A :class:`control.StateSpace` with these state, input and output labels.

        Raises
        ------
        ParameterError
            A matrix holds SymPy symbols, or the matrices are a batch (several systems).
        """
        import control

        if self.batch_shape:
            raise ParameterError(None, f"to_control() needs one system, got a batch of shape "
                                       f"{self.batch_shape} (evaluate at scalar parameters)")
        A, B, C, D = (_as_array(m, n) for m, n in zip(self, "ABCD", strict=True))
        return control.ss(A, B, C, D, states=list(self.states) or None,
                          inputs=list(self.inputs) or None,
                          outputs=list(self.outputs) or None, name=self.name or None)

    @classmethod
    def _labelled(cls, matrices: Iterable[Any], states: tuple[str, ...],
                  inputs: tuple[str, ...], outputs: tuple[str, ...], name: str
                  ) -> LabelledStateSpace:
        """The record of ``matrices`` (four) with labels already tuples of str (no checks:
        the compiled models' fast construction)."""
        self = tuple.__new__(cls, matrices)
        object.__setattr__(self, "states", states)
        object.__setattr__(self, "inputs", inputs)
        object.__setattr__(self, "outputs", outputs)
        object.__setattr__(self, "name", name)
        return self

    @classmethod
    def of_model(cls, model: Any, matrices: Iterable[Any]) -> LabelledStateSpace:
        """``matrices`` (``A, B, C, D`` of ``model.state_space()``) labelled with the
        model's ``states``, ``inputs``, ``outputs`` (``STATES``, ... of a generated
        module) and ``name``."""
        def names(attr: str) -> tuple[str, ...]:
            return tuple(getattr(model, attr, None) or getattr(model, attr.upper(), ()))

        A, B, C, D = matrices
        return cls(A, B, C, D, states=names("states"), inputs=names("inputs"),
                   outputs=names("outputs"),
                   name=str(getattr(model, "name", None) or getattr(model, "NAME", "")))


def _rebuild(cls: type[LabelledStateSpace], matrices: tuple[Any, ...],
             states: tuple[str, ...], inputs: tuple[str, ...], outputs: tuple[str, ...],
             name: str) -> LabelledStateSpace:
    A, B, C, D = matrices
    return cls(A, B, C, D, states=states, inputs=inputs, outputs=outputs, name=name)
