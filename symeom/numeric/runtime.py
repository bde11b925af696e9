"""The runtime of numeric models: evaluation, state space, eigenvalues.

Everything in this module is copied verbatim (with :func:`inspect.getsource`)
into every generated module by :mod:`symeom.numeric.codegen`, so it may use
only NumPy, ``NamedTuple`` and the error classes, never SymPy or the rest of
symeom.  :class:`symeom.numeric.compiled.CompiledModel` subclasses
:class:`NumericModel`, so a compiled model and a generated module run the same
code.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..errors import NonFiniteError, ParameterError, SingularMassError

__all__ = ["Matrices", "NumericModel", "StateSpaceMatrices"]

#: The matrices of the structured form, in the order of :class:`Matrices`.
MATRIX_NAMES = ("M", "C", "K", "F", "G", "R", "S", "Cq", "Cv", "Ca", "D")

_RESERVED = {"np", "annotations", "NamedTuple"}


class Matrices(NamedTuple):
    """Numeric matrices of ``q' = R q + S v``, ``M v' + C v + K q = F u + G u'``,
    ``y = Cq q + Cv v + Ca v' + D u``.

    Each field is an array of shape ``(..., rows, columns)``, where ``...`` is the
    broadcast shape of the parameter values.
    """

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    F: np.ndarray
    G: np.ndarray
    R: np.ndarray
    S: np.ndarray
    Cq: np.ndarray
    Cv: np.ndarray
    Ca: np.ndarray
    D: np.ndarray


class StateSpaceMatrices(NamedTuple):
    """Numeric state space ``x' = A x + B u``, ``y = C x + D u``.

    States are ``x = [q, v - M^-1 G u]``.  Shapes ``(..., nx, nx)``,
    ``(..., nx, nu)``, ``(..., ny, nx)``, ``(..., ny, nu)``.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray


def _bshape(*arrays):
    """Broadcast shape of the given arrays (``()`` for none)."""
    return np.broadcast_shapes(*(np.shape(a) for a in arrays))


def _fit(b, batch):
    """``b`` broadcast to the batch shape (no copy, and no call when it already fits)."""
    return b if b.shape[:-2] == batch else np.broadcast_to(b, batch + b.shape[-2:])


def _block(rows):
    """Assemble a block matrix from rows of ``(..., r, c)`` blocks with broadcasting."""
    batch = np.broadcast_shapes(*(b.shape[:-2] for row in rows for b in row))
    return np.concatenate(
        [np.concatenate([_fit(b, batch) for b in row], axis=-1) for row in rows], axis=-2
    )


def _sort_eigenvalues(w):
    """Sort eigenvalues along the last axis: descending ``|s|``, then descending ``Im s``.

    Complex-conjugate pairs have equal modulus, so they are adjacent, the one
    with positive imaginary part first.
    """
    w = np.asarray(w, dtype=complex)
    order = np.lexsort((-w.imag, -np.abs(w)), axis=-1)
    return np.take_along_axis(w, order, axis=-1)


class NumericModel:
    """Fast numeric evaluation of one linear model.

    The model is ``q' = R q + S v``, ``M v' + C v + K q = F u + G u'``,
    ``y = Cq q + Cv v + Ca v' + D u``.  Every method takes the parameters as
    keyword arguments (SI units); each value may be a scalar or an array, and
    arrays broadcast together: results are stacked with shape
    ``(..., rows, columns)``, ``...`` being the broadcast shape.  Parameters not
    given take their defaults.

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
    """

    #: Points per chunk of :meth:`eigenvalues`, in units of ``nx**2`` matrix entries.
    chunk_entries = 2**20

    def __init__(
        self,
        name,
        parameters,
        states,
        inputs,
        outputs,
        shapes,
        depends,
        zero,
        kernel,
        speed=None,
        speed_powers=None,
        speed_kernel=None,
    ):
        self.name = name
        self.parameter_table = tuple(tuple(p) for p in parameters)
        self.parameter_names = tuple(p[0] for p in self.parameter_table)
        self._index = {n: i for i, n in enumerate(self.parameter_names)}
        self.states = list(states)
        self.inputs = list(inputs)
        self.outputs = list(outputs)
        self.shapes = dict(shapes)
        self._depends = dict(depends)
        self._zero = frozenset(zero)
        self._kernel = kernel
        self.speed = speed if speed_kernel is not None else None
        self._speed_powers = dict(speed_powers) if speed_kernel is not None else None
        self._speed_kernel = speed_kernel

    # ------------------------------------------------------------------ parameters
    def _error(self, cls, problem):
        """An exception ``cls`` whose message starts with the model name."""
        return cls(None, f"model {self.name!r}: {problem}")

    def defaults(self):
        """Default value of every parameter (None: no default), by name."""
        return {p[0]: p[1] for p in self.parameter_table}

    def _values(self, params):
        """Resolve keyword values to float arrays, in kernel order; also the batch shape."""
        unknown = [k for k in params if k not in self._index]
        if unknown:
            raise self._error(
                ParameterError,
                f"unknown parameter(s) {', '.join(repr(k) for k in unknown)}; "
                f"known: {', '.join(self.parameter_names)}",
            )
        values, missing = [], []
        for pname, default, unit, _ in self.parameter_table:
            given = params.get(pname, default)
            if given is None:
                missing.append(pname)
                continue
            try:
                value = np.asarray(given, dtype=float)
            except (TypeError, ValueError) as exc:
                raise self._error(
                    ParameterError,
                    f"parameter {pname!r} [{unit}] must be a real number or array, got {given!r}",
                ) from exc
            if not np.isfinite(value).all():
                raise self._error(NonFiniteError, f"parameter {pname!r} is not finite: {given!r}")
            values.append(value)
        if missing:
            raise self._error(
                ParameterError,
                f"no value for parameter(s) {', '.join(repr(m) for m in missing)}, "
                "which have no default: pass them as keywords",
            )
        try:
            batch = np.broadcast_shapes(*(v.shape for v in values))
        except ValueError:
            named = zip(self.parameter_names, values, strict=True)
            shapes = ", ".join(f"{n} {v.shape}" for n, v in named if v.ndim)
            raise self._error(
                ParameterError, f"parameter arrays do not broadcast together: {shapes}"
            ) from None
        return values, batch

    def _point(self, values, names, shape, index):
        """``name=value`` text of the parameters ``names`` at ``index`` of ``shape``."""
        parts = []
        for n in names:
            v = np.broadcast_to(values[self._index[n]], shape)[index]
            parts.append(f"{n}={float(v)!r}")
        where = f" (batch index {tuple(int(i) for i in index)})" if shape else ""
        return (", ".join(parts) if parts else "the constant values") + where

    # ------------------------------------------------------------------ evaluation
    def _use_speed_path(self, values):
        if self._speed_kernel is None:
            return False
        i = self._index[self.speed]
        return values[i].ndim > 0 and all(v.ndim == 0 for j, v in enumerate(values) if j != i)

    def evaluation_path(self, **params):
        """Which evaluation :meth:`matrices` uses for these values.

        Returns
        -------
        {"speed-polynomial", "general"}
            ``"speed-polynomial"`` when the model has a speed kernel, the speed
            is an array and every other parameter is a scalar: the stack is then
            ``sum_k C_k u**k`` of coefficient matrices evaluated once.
        """
        values, _ = self._values(params)
        return "speed-polynomial" if self._use_speed_path(values) else "general"

    def _speed_matrices(self, values):
        i = self._index[self.speed]
        speed = values[i][..., None, None]
        coefficients = self._speed_kernel(*(v for j, v in enumerate(values) if j != i))
        powers = {}
        out = []
        for name, coeffs in zip(Matrices._fields, coefficients, strict=True):
            total = None
            for p, c in zip(self._speed_powers[name], coeffs, strict=True):
                if p == 0:
                    term = c
                else:
                    if p not in powers:
                        powers[p] = speed**p
                    term = c * powers[p]
                total = term if total is None else total + term
            out.append(np.zeros(self.shapes[name]) if total is None else total)
        return out

    def _evaluate(self, values):
        """All matrices, each at the batch shape of the parameters it depends on."""
        with np.errstate(all="ignore"):
            if self._use_speed_path(values):
                mats = Matrices(*self._speed_matrices(values))
            else:
                mats = Matrices(*self._kernel(*values))
        for name, m in zip(Matrices._fields, mats, strict=True):
            bad = ~np.isfinite(m)
            if bad.any():
                first = tuple(np.argwhere(bad)[0])
                index, entry = first[:-2], first[-2:]
                raise self._error(
                    NonFiniteError,
                    f"matrix {name} is not finite (entry [{entry[0]}, {entry[1]}]) at "
                    + self._point(values, self._depends[name], m.shape[:-2], index),
                )
        return mats

    def matrices(self, **params):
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
            (constant and zero matrices included).
        """
        values, batch = self._values(params)
        mats = self._evaluate(values)
        return Matrices(*(np.array(np.broadcast_to(m, batch + m.shape[-2:])) for m in mats))

    def _solve_mass(self, mats, values, rhs):
        """``M^-1 X`` for each ``X`` in ``rhs`` by one batched numeric solve."""
        M = mats.M
        nv = M.shape[-1]
        widths = [r.shape[-1] for r in rhs]
        batch = np.broadcast_shapes(M.shape[:-2], *(r.shape[:-2] for r in rhs))
        if nv == 0:
            return [np.zeros(batch + (0, w)) for w in widths]
        B = np.concatenate([_fit(r, batch) for r in rhs], axis=-1)
        k = B.shape[-1]
        try:
            with np.errstate(all="ignore"):
                if M.ndim == 2 and B.ndim > 2:
                    # One factorization of the constant M for the whole stack.
                    flat = np.moveaxis(B, -2, 0).reshape(nv, -1)
                    X = np.moveaxis(np.linalg.solve(M, flat).reshape((nv,) + batch + (k,)), 0, -2)
                else:
                    X = np.linalg.solve(_fit(M, batch), B)
            singular = not np.isfinite(X).all()
        except np.linalg.LinAlgError:
            singular = True
        if singular:
            raise self._error(SingularMassError, self._singular_message(M, values))
        out, start = [], 0
        for w in widths:
            out.append(X[..., start : start + w])
            start += w
        return out

    def _singular_message(self, M, values):
        with np.errstate(all="ignore"):
            smallest = np.linalg.svd(M, compute_uv=False)
        bad = ~(smallest[..., -1] > smallest[..., 0] * M.shape[-1] * np.finfo(float).eps)
        index = tuple(np.argwhere(bad)[0]) if bad.any() else tuple(0 for _ in M.shape[:-2])
        return "mass matrix M is singular at " + self._point(
            values, self._depends["M"], M.shape[:-2], index
        )

    def _state_space(self, mats, values, full=True):
        """A (and B, C, D when ``full``) at the batch shape of their dependencies."""
        has_g = "G" not in self._zero
        has_ca = "Ca" not in self._zero
        rhs = [mats.K, mats.C]
        if full:
            rhs.append(mats.F)
            if has_g:
                rhs.append(mats.G)
        sol = self._solve_mass(mats, values, rhs)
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
        if has_g:
            MG = sol[3]
            B = _block([[mats.S @ MG], [MF - MC @ MG]])
            D = D + Cv @ MG
        else:
            nq, nu = mats.R.shape[-1], mats.F.shape[-1]
            B = _block([[np.zeros((nq, nu))], [MF]])
        return A, B, _block([[Cq, Cv]]), D

    def state_space(self, **params):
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
            ``D (..., ny, nu)``.
        """
        values, batch = self._values(params)
        ss = self._state_space(self._evaluate(values), values)
        return StateSpaceMatrices(*(np.array(np.broadcast_to(m, batch + m.shape[-2:])) for m in ss))

    def ss(self, **params):
        """A python-control ``StateSpace`` with state, input and output names.

        Parameters
        ----------
        **params : float
            Scalar parameter values by name (SI units).

        Returns
        -------
        control.StateSpace
        """
        values, batch = self._values(params)
        if batch:
            arrays = [n for n, v in zip(self.parameter_names, values, strict=True) if v.ndim]
            raise self._error(
                ParameterError,
                "ss() needs scalar parameters, got arrays for "
                f"{', '.join(repr(a) for a in arrays)}; use state_space() for stacks",
            )
        import control

        A, B, C, D = self._state_space(self._evaluate(values), values)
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

    def eigenvalues(self, chunk=None, **params):
        """Eigenvalues of ``A`` [1/s] over the broadcast parameter shape.

        Sorted by descending modulus ``|s|``, then by descending imaginary part,
        so complex-conjugate pairs are adjacent (positive imaginary part first).

        Parameters
        ----------
        chunk : int, optional
            Points evaluated at once along the first batch axis, which bounds
            the memory of long sweeps.  Default: about ``2**20 / nx**2``.
        **params : float or array_like
            Parameter values by name (SI units).

        Returns
        -------
        numpy.ndarray of complex, shape (..., nx)
        """
        values, batch = self._values(params)
        nx = len(self.states)
        if not batch:
            A = self._state_space(self._evaluate(values), values, full=False)
            return _sort_eigenvalues(np.linalg.eigvals(A))
        out = np.empty(batch + (nx,), dtype=complex)
        per_row = int(np.prod(batch[1:], dtype=np.int64))
        if chunk is None:
            chunk = max(1, self.chunk_entries // max(nx * nx, 1))
        rows = max(1, int(chunk) // max(per_row, 1))
        for start in range(0, batch[0], rows):
            stop = min(start + rows, batch[0])
            part = [v[start:stop] if v.ndim == len(batch) and v.shape[0] > 1 else v for v in values]
            A = self._state_space(self._evaluate(part), part, full=False)
            out[start:stop] = _sort_eigenvalues(np.linalg.eigvals(A))
        return out
