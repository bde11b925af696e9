"""The runtime of numeric models: evaluation, state space, eigenvalues.

Everything in this module and in :mod:`symeom.numeric._evaluation` is copied
verbatim (with :func:`inspect.getsource`) into every generated module by
:mod:`symeom.numeric.codegen`, so it may use only NumPy, ``NamedTuple``, the
error classes and (imported where it is used) ``warnings``, never SymPy or the
rest of symeom.  :class:`symeom.numeric.compiled.CompiledModel` subclasses
:class:`NumericModel`, so a compiled model and a generated module run the same
code.

What is checked
---------------
* Parameters are keywords only; a positional argument, an unknown name, a
  string, a complex value (its imaginary part would be dropped silently), NaN
  or infinity is refused with a :class:`~symeom.errors.ParameterError` /
  :class:`~symeom.errors.NonFiniteError` naming the parameter.  Names of the
  model's symbols that dropped out of the equations are accepted and ignored.
* Each result is checked for what it needs only: ``eigenvalues`` needs
  ``M, C, K, R, S`` (not the output matrices), ``state_space`` and ``ss``
  need all of them, a :meth:`NumericModel.subsystem` only its own rows and
  columns.  The mass matrix must be finite, positive semi-definite (a negative
  mass gives an :class:`~symeom.errors.InertiaError`) and regular.
* What the items require of their symbolic fields (a thickness positive, a
  Poisson ratio in range, an inertia matrix positive semi-definite: the
  ``conditions`` of the equations) is checked before every result, with the
  item's own error class naming the item, the field and the value.
* At a single point a failed check raises, naming the matrix and the
  parameter values.  In a batch the bad points are NaN in every result and one
  :class:`~symeom.errors.BadPointsWarning` names them; the other points are
  computed as usual.
* Runtime options (``chunk`` of :meth:`NumericModel.eigenvalues`) never shadow
  a model parameter of the same name.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from ..errors import NonFiniteError, ParameterError
from ._evaluation import (
    MATRIX_NAMES,
    Matrices,
    StateSpaceMatrices,
    _block,
    _NumericCore,
    _sort_eigenvalues,
)
from ._point import _point_default, _point_layout, _PointPath
from .eigen import _eigvals_deflated

if TYPE_CHECKING:
    import control

__all__ = ["MATRIX_NAMES", "Matrices", "ModelSpec", "NumericModel", "StateSpaceMatrices"]


class ModelSpec(NamedTuple):
    """What a :class:`NumericModel` is built from (the names of a generated module).

    ``name``; ``parameters``, rows ``(name, default, unit, description)``;
    ``states``, ``inputs``, ``outputs``, the signal names; ``shapes`` of the matrices;
    ``depends``, the parameters each matrix depends on; ``zero``, the matrices that
    are identically zero; ``kernel(*values)``, the matrices at one point; ``speed``,
    ``speed_powers`` and ``speed_kernel`` for the speed polynomial (optional);
    ``unused``, names accepted without effect; ``conditions``, rows ``(item, field,
    kind, bounds, error, requirement, parameter names)`` of what the items require of
    their symbolic fields, and ``condition_kernel(*values)``, the values they bound;
    ``point_kernel(*floats)``, the nonzero entries of all matrices at one point, placed
    by ``point_entries``, rows ``(matrix, flat positions)`` (optional: without it a
    point is read from ``kernel``).
    """

    name: str
    parameters: tuple
    states: tuple
    inputs: tuple
    outputs: tuple
    shapes: dict
    depends: dict
    zero: tuple
    kernel: Callable[..., tuple[np.ndarray, ...]]
    speed: str | None = None
    speed_powers: dict | None = None
    speed_kernel: Callable[..., tuple[list[np.ndarray], ...]] | None = None
    unused: tuple = ()
    conditions: tuple = ()
    condition_kernel: Callable[..., tuple] | None = None
    point_kernel: Callable[..., tuple] | None = None
    point_entries: tuple = ()

    @classmethod
    def from_namespace(cls, ns: dict) -> ModelSpec:
        """The spec of a generated module's (or compiled source's) global names."""
        return cls(ns["NAME"], ns["PARAMETERS"], ns["STATES"], ns["INPUTS"], ns["OUTPUTS"],
                   ns["SHAPES"], ns["_DEPENDS"], ns["_ZERO"], ns["_kernel"], ns["SPEED"],
                   ns["_SPEED_POWERS"], ns["_speed_kernel"], ns["_UNUSED"],
                   ns.get("_CONDITIONS", ()), ns.get("_condition_kernel"),
                   ns.get("_point_kernel"), ns.get("_POINT_ENTRIES", ()))


class NumericModel(_PointPath, _NumericCore):
    """Fast numeric evaluation of one linear model.

    The model is ``q' = R q + S v``, ``M v' + C v + K q = F u + G u'``,
    ``y = Cq q + Cv v + Ca v' + D u``.  Every method takes the parameters as
    keyword arguments only (SI units); each value may be a real scalar or array,
    and arrays broadcast together: results are stacked with shape
    ``(..., rows, columns)``, ``...`` being the broadcast shape.  Parameters not
    given take their defaults.  Names in ``unused`` (symbols of the model that
    dropped out of the equations, e.g. a gravity that only sets preloads) are
    accepted and change nothing, so one dictionary of values serves several
    variants of a model; any other unknown name raises.

    A result is checked for what it needs only (see the module docstring): at a
    single point a failed check raises, in a batch the bad points are NaN and a
    :class:`~symeom.errors.BadPointsWarning` names them.

    Parameters
    ----------
    name : str
        Model name.
    parameters : sequence of tuple
        ``(name, default, unit, description)`` per parameter, in kernel argument
        order; ``default`` is None when a value must always be passed.
    states, inputs, outputs : sequence of str
        Signal names.
    shapes : sequence of (str, (int, int))
        Shape of each matrix, by name.
    depends : sequence of (str, tuple of str)
        Names of the parameters each matrix depends on.
    zero : sequence of str
        Names of the matrices that are identically zero.
    kernel : callable
        ``kernel(*values) -> 11 arrays`` (the order of :class:`Matrices`).
    speed : str or None
        Name of the speed parameter with a Laurent-polynomial kernel.
    speed_powers : sequence of (str, tuple of int), optional
        Powers of the speed present in each matrix.
    speed_kernel : callable, optional
        ``speed_kernel(*other_values)`` -> per matrix, the coefficient arrays of
        its ``speed_powers`` (all parameters but the speed, scalars).
    unused : sequence of str, optional
        Names accepted as keywords without effect (they are in no matrix).
    """

    #: Points per chunk of :meth:`eigenvalues`, in units of ``nx**2`` matrix entries.
    chunk_entries = 2**20

    def __init__(self, spec: ModelSpec):
        self.name = spec.name
        self.parameter_table = tuple(tuple(p) for p in spec.parameters)
        self.parameter_names = tuple(p[0] for p in self.parameter_table)
        self._index = {n: i for i, n in enumerate(self.parameter_names)}
        self.unused_names = tuple(n for n in spec.unused if n not in self._index)
        self._unused = frozenset(self.unused_names)
        self.states = list(spec.states)
        self.inputs = list(spec.inputs)
        self.outputs = list(spec.outputs)
        self.shapes = dict(spec.shapes)
        self._depends = dict(spec.depends)
        self._zero = frozenset(spec.zero)
        self._kernel = spec.kernel
        self._conditions = tuple(spec.conditions)
        self._condition_kernel = spec.condition_kernel
        has_speed = spec.speed_kernel is not None
        self.speed = spec.speed if has_speed else None
        self._speed_powers = dict(spec.speed_powers or {}) if has_speed else None
        self._speed_kernel = spec.speed_kernel
        # the single-point path (symeom.numeric._point): what does not depend on the values
        self._point_kernel = spec.point_kernel if spec.point_entries else None
        self._point_defaults = [_point_default(p[1]) for p in self.parameter_table]
        self._layout = _point_layout(self.shapes, self._zero, spec.point_entries)
        self._rows = None  # output rows of a subsystem (None: all)
        self._cols = None  # input columns of a subsystem (None: all)

    def defaults(self) -> dict[str, float | None]:
        """Default value of every parameter (None: no default), by name."""
        return {p[0]: p[1] for p in self.parameter_table}

    def evaluation_path(self, *args: object, **params: ArrayLike) -> str:
        """Which evaluation :meth:`matrices` uses for these values.

        Returns
        -------
        {"speed-polynomial", "general"}
            ``"speed-polynomial"`` when the model has a speed kernel, the speed
            is an array and every other parameter is a scalar: the stack is then
            ``sum_k C_k u**k`` of coefficient matrices evaluated once.
        """
        self._keywords_only(args, "evaluation_path")
        values, _ = self._values(params)
        return "speed-polynomial" if self._use_speed_path(values) else "general"

    def matrices(self, *args: object, **params: ArrayLike) -> Matrices:
        """All matrices of the model at the given parameter values.

        Parameters
        ----------
        **params : float or array_like
            Parameter values by name (SI units); missing ones take their defaults.

        Returns
        -------
        Matrices
            ``M, C, K, F, G, R, S, Cq, Cv, Ca, D``, each of shape
            ``(..., rows, columns)`` with ``...`` the broadcast parameter shape
            (constant and zero matrices included).  In a batch, points where a
            matrix is not finite or ``M`` is not positive semi-definite are NaN.
        """
        self._keywords_only(args, "matrices")
        values, batch = self._values(params)
        mats, mask, problems = self._checked(values, batch, Matrices._fields, solve=False)
        return Matrices(*self._finish(mats, batch, mask, problems))

    def _state_space(self, mats: Matrices, values: list[np.ndarray], full: bool = True
                     ) -> Any:
        """A (and B, C, D when ``full``) at the batch shape of their dependencies."""
        sol = self._solve_mass(mats, values, self._mass_rhs(mats, full))
        return self._assemble(mats, sol, full)

    def _mass_rhs(self, mats: Matrices, full: bool = True) -> list[np.ndarray]:
        """The right-hand sides ``[K, C, F, G]`` that ``M`` is solved with (F and G
        only when ``full``; G only when it is not zero)."""
        rhs = [mats.K, mats.C]
        if full:
            rhs.append(mats.F)
            if "G" not in self._zero:
                rhs.append(mats.G)
        return rhs

    def _assemble(self, mats: Matrices, sol: list[np.ndarray], full: bool = True) -> Any:
        """A (and B, C, D when ``full``) from ``sol = M^-1 [K, C, F, G]``."""
        has_g = "G" not in self._zero
        has_ca = "Ca" not in self._zero
        MK, MC = sol[0], sol[1]
        A = _block([[mats.R, mats.S], [-MK, -MC]])
        if not full:
            return A
        MF = sol[2]
        Cq, Cv, D = mats.Cq, mats.Cv, mats.D
        if has_ca:
            Cq = Cq - mats.Ca @ MK
            Cv = Cv - mats.Ca @ MC
            D = D + mats.Ca @ MF
        # q' = R q + S v + Fq u (Fq: inputs on first-order massless coordinates)
        Bq = mats.Fq if "Fq" not in self._zero else None
        if has_g:
            MG = sol[3]
            SG = mats.S @ MG
            B = _block([[SG if Bq is None else SG + Bq], [MF - MC @ MG]])
            D = D + Cv @ MG
        else:
            nq, nu = mats.R.shape[-1], mats.F.shape[-1]
            B = _block([[np.zeros((nq, nu)) if Bq is None else Bq], [MF]])
        return A, B, _block([[Cq, Cv]]), D

    def state_space(self, *args: object, **params: ArrayLike) -> StateSpaceMatrices:
        """Explicit state space ``x' = A x + B u``, ``y = C x + D u``.

        States are ``x = [q, v - M^-1 G u]``; ``M`` is solved numerically.

        Parameters
        ----------
        **params : float or array_like
            Parameter values by name (SI units).

        Returns
        -------
        StateSpaceMatrices
            ``A (..., nx, nx)``, ``B (..., nx, nu)``, ``C (..., ny, nx)``,
            ``D (..., ny, nu)``.  Every matrix is needed, so a non-finite output
            matrix fails too; use :meth:`subsystem` for a part of the outputs.
        """
        self._keywords_only(args, "state_space")
        floats = self._point_values(params)
        if floats is not None:
            point = self._state_space_at(floats)
            if point is not None:
                return point
        return self._state_space_general(params)

    def _state_space_general(self, params: dict[str, ArrayLike]) -> StateSpaceMatrices:
        """:meth:`state_space` by the general (batch) path, with its checks and errors."""
        values, batch = self._values(params)
        mats, mask, problems = self._checked(values, batch, Matrices._fields)
        ss = self._state_space(mats, values)
        return StateSpaceMatrices(*self._finish(ss, batch, mask, problems))

    def subsystem(self, inputs: Iterable[int] | None = None,
                  outputs: Iterable[int] | None = None) -> NumericModel:
        """The same model with only some inputs and outputs (indices, in the given order).

        Its results need only the chosen rows and columns of ``F, G, Cq, Cv, Ca, D``: an
        output that is not finite at some parameter values does not prevent the others
        from being evaluated there.

        Returns
        -------
        NumericModel
        """
        new = object.__new__(type(self))
        new.__dict__.update(self.__dict__)
        if inputs is not None:
            cols = [int(i) for i in inputs]
            base = self._cols if self._cols is not None else list(range(len(self.inputs)))
            new._cols = [base[i] for i in cols]
            new.inputs = [self.inputs[i] for i in cols]
        if outputs is not None:
            rows = [int(i) for i in outputs]
            base = self._rows if self._rows is not None else list(range(len(self.outputs)))
            new._rows = [base[i] for i in rows]
            new.outputs = [self.outputs[i] for i in rows]
        return new

    def ss(self, *args: object, **params: ArrayLike) -> control.StateSpace:
        """A python-control ``StateSpace`` with state, input and output names.

        Parameters
        ----------
        **params : float
            Scalar parameter values by name (SI units).

        Returns
        -------
        control.StateSpace
        """
        self._keywords_only(args, "ss")
        values, batch = self._values(params)
        if batch:
            arrays = [n for n, v in zip(self.parameter_names, values, strict=True) if v.ndim]
            raise self._error(
                ParameterError,
                "ss() needs scalar parameters, got arrays for "
                f"{', '.join(repr(a) for a in arrays)}; use state_space() for stacks",
            )
        import control

        A, B, C, D = self._state_space(self._checked(values, batch, Matrices._fields)[0], values)
        return control.ss(
            A,
            B,
            C,
            D,
            states=self.states,
            inputs=self.inputs,
            outputs=self.outputs,
            name=self.name,
        )

    def _eigenvalues_part(self, values: list[np.ndarray], batch: tuple[int, ...], offset: int
                          ) -> tuple[np.ndarray, np.ndarray | None, list]:
        mats, mask, problems = self._checked(values, batch, ("M", "C", "K", "R", "S"), offset)
        A = self._state_space(mats, values, full=False)
        with np.errstate(all="ignore"):
            finite = np.isfinite(A).all(axis=(-2, -1))
        if not finite.all():  # overflow in M^-1 K, say
            if not batch:
                raise self._error(NonFiniteError, "state matrix A is not finite at "
                                  + self._point(values, self.parameter_names, (), ()))
            grown = np.broadcast_to(~finite, batch)
            mask = grown if mask is None else mask | grown
            problems = problems + [([(NonFiniteError, "state matrix A is not finite")],
                                    int(grown.sum()))]
            A = np.where(finite[..., None, None], A, 0.0)
        w = _sort_eigenvalues(_eigvals_deflated(A))
        if mask is not None:
            w = np.array(np.broadcast_to(w, batch + w.shape[-1:]))
            w[mask] = np.nan
        return w, mask, problems

    def eigenvalues(self, *args: object, **params: ArrayLike) -> np.ndarray:
        """Eigenvalues of ``A`` [1/s] over the broadcast parameter shape.

        Sorted by descending modulus ``|s|``, then by descending imaginary part,
        so complex-conjugate pairs are adjacent (positive imaginary part first).
        Only ``M, C, K, R, S`` are needed (not the output matrices).

        Parameters
        ----------
        chunk : int, optional
            Points evaluated at once along the first batch axis, which bounds
            the memory of long sweeps.  Default: about ``2**20 / nx**2``.  When the
            model has a parameter named ``chunk``, the keyword is that parameter
            (runtime options never shadow parameters); set :attr:`chunk_entries`
            instead.
        **params : float or array_like
            Parameter values by name (SI units).

        Returns
        -------
        numpy.ndarray of complex, shape (..., nx)
            NaN at bad points of a batch (with a :class:`BadPointsWarning`).
        """
        self._keywords_only(args, "eigenvalues")
        chunk = params.pop("chunk", None) if "chunk" not in self._index else None
        return self._eigenvalues(chunk, params)

    def _eigenvalues(self, chunk: object, params: dict[str, ArrayLike]) -> np.ndarray:
        """:meth:`eigenvalues` with the runtime option apart from the parameters."""
        if chunk is not None and (isinstance(chunk, bool) or not isinstance(chunk, int | np.integer)
                                  or chunk < 1):
            raise self._error(ParameterError, f"chunk must be a positive integer, got {chunk!r}")
        values, batch = self._values(params)
        nx = len(self.states)
        if not batch:
            return self._eigenvalues_part(values, batch, 0)[0]
        out = np.empty(batch + (nx,), dtype=complex)
        per_row = int(np.prod(batch[1:], dtype=np.int64))
        if chunk is None:
            chunk = max(1, self.chunk_entries // max(nx * nx, 1))
        rows = max(1, int(chunk) // max(per_row, 1))
        nbad, problems = 0, []
        for start in range(0, batch[0], rows):
            stop = min(start + rows, batch[0])
            part = [v[start:stop] if v.ndim == len(batch) and v.shape[0] > 1 else v for v in values]
            shape = (stop - start,) + batch[1:]
            w, mask, found = self._eigenvalues_part(part, shape, start)
            out[start:stop] = w
            if mask is not None:
                nbad += int(mask.sum())
                problems += found
        self._warn(problems, nbad, int(np.prod(batch)))
        return out
