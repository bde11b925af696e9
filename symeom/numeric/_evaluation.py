"""Evaluation core of numeric models: parameter values, kernels and the checks of results.

Split from :mod:`symeom.numeric.runtime` (whose module docstring says what is
checked); like it, everything here is copied verbatim into every generated
module, so it may use only NumPy, ``NamedTuple``, the error classes and
(imported where it is used) ``warnings``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from typing import Any, NamedTuple

import numpy as np

from ..errors import (
    BadPointsWarning,
    InertiaError,
    ModelError,
    NonFiniteError,
    ParameterError,
    SingularMassError,
)
from ._condition_checks import _condition_problems

#: The matrices of the structured form, in the order of :class:`Matrices`.
MATRIX_NAMES = ("M", "C", "K", "F", "G", "R", "S", "Fq", "Cq", "Cv", "Ca", "D")

_RESERVED = {"np", "annotations", "NamedTuple"}


class Matrices(NamedTuple):
    """Numeric matrices of ``q' = R q + S v + Fq u``, ``M v' + C v + K q = F u + G u'``,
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
    Fq: np.ndarray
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


def _bshape(*arrays: Any) -> tuple[int, ...]:
    """Broadcast shape of the given arrays (``()`` for none)."""
    return np.broadcast_shapes(*(np.shape(a) for a in arrays))


def _fit(b: np.ndarray, batch: tuple[int, ...]) -> np.ndarray:
    """``b`` broadcast to the batch shape (no copy, and no call when it already fits)."""
    return b if b.shape[:-2] == batch else np.broadcast_to(b, batch + b.shape[-2:])


def _block(rows: list[list[np.ndarray]]) -> np.ndarray:
    """Assemble a block matrix from rows of ``(..., r, c)`` blocks with broadcasting."""
    if all(b.ndim == 2 for row in rows for b in row):  # one point: nothing to broadcast
        return np.concatenate([np.concatenate(row, axis=1) for row in rows], axis=0)
    batch = np.broadcast_shapes(*(b.shape[:-2] for row in rows for b in row))
    return np.concatenate(
        [np.concatenate([_fit(b, batch) for b in row], axis=-1) for row in rows], axis=-2
    )


def _singular_scaled(M: np.ndarray) -> np.ndarray:
    """Where ``M (..., n, n)`` is singular to rounding once scaled to a unit diagonal
    (``D M D``, ``D = diag(M)^-1/2``: the units of the coordinates do not matter, so a
    1e-160 kg body beside a 1 kg one is regular); a zero or negative diagonal entry is
    singular.  Boolean array of the batch shape."""
    with np.errstate(all="ignore"):
        d = np.diagonal(M, axis1=-2, axis2=-1)
        ok = np.all(d > 0, axis=-1) & np.isfinite(M).all(axis=(-2, -1))
        s = 1.0 / np.sqrt(np.where(d > 0, d, 1.0))
        scaled = np.where(ok[..., None, None], M * s[..., :, None] * s[..., None, :], 0.0)
        sv = np.linalg.svd(scaled, compute_uv=False)
        return ~(ok & (sv[..., -1] > sv[..., 0] * M.shape[-1] * np.finfo(float).eps))


def _split_columns(X: np.ndarray, widths: list[int]) -> list[np.ndarray]:
    """``X (..., n, sum(widths))`` cut into column blocks of the given widths."""
    out, start = [], 0
    for w in widths:
        out.append(X[..., start : start + w])
        start += w
    return out


def _sort_eigenvalues(w: Any) -> np.ndarray:
    """Sort eigenvalues along the last axis: descending ``|s|``, then descending ``Im s``.

    Complex-conjugate pairs have equal modulus, so they are adjacent, the one
    with positive imaginary part first.
    """
    w = np.asarray(w, dtype=complex)
    order = np.lexsort((-w.imag, -np.abs(w)), axis=-1)
    return np.take_along_axis(w, order, axis=-1)


def _real_values(given: Any) -> tuple[np.ndarray | None, str]:
    """``given`` as a float array, or a text saying why it is not a real number/array."""
    try:
        value = np.asarray(given)
    except (TypeError, ValueError):
        return None, "a real number or array"
    if np.iscomplexobj(value):
        return None, ("real: complex values are not supported (their imaginary part would "
                      "be dropped)")
    if value.dtype.kind == "O":
        if any(x is None or isinstance(x, str | bytes | bool) for x in value.ravel()):
            return None, "a real number or array"
        try:
            value = value.astype(float)
        except (TypeError, ValueError):
            return None, "a real number or array"
    elif value.dtype.kind not in "iuf":
        return None, "a real number or array"
    return value.astype(float, copy=False), ""


def _mass_problems(M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per point of the mass matrices ``M (..., n, n)``: 0 fine, 1 not finite, 2 not positive
    semi-definite, 3 singular; and the smallest eigenvalue of the symmetric part."""
    n = M.shape[-1]
    finite = np.isfinite(M).all(axis=(-2, -1))
    code = np.where(finite, 0, 1)
    if n == 0:
        return code, np.zeros(code.shape)
    safe = np.where(finite[..., None, None], M, np.eye(n))
    sym = (safe + np.swapaxes(safe, -1, -2)) / 2
    scale = np.abs(safe).max(axis=(-2, -1))
    symmetric = np.abs(safe - sym).max(axis=(-2, -1)) <= 1e-9 * scale
    with np.errstate(all="ignore"):
        if symmetric.all():
            ev = np.linalg.eigvalsh(sym)
            low, high = ev[..., 0], np.abs(ev).max(axis=-1)
            negative = low < -1e-10 * high
            singular = ~negative & (low <= high * n * np.finfo(float).eps)
            if singular.any():  # or only badly scaled (a 1e-160 kg body beside a 1 kg one)
                singular &= _singular_scaled(sym)
        else:  # not a mass matrix of symeom's; only regularity can be tested
            sv = np.linalg.svd(safe, compute_uv=False)
            low, negative = sv[..., -1], np.zeros(code.shape, bool)
            singular = ~(sv[..., -1] > sv[..., 0] * n * np.finfo(float).eps)
    code = np.where(finite & negative, 2, code)
    code = np.where(finite & singular, 3, code)
    return code, low


class _NumericCore:
    """Evaluation and checks behind :class:`NumericModel` (parameters, kernels, bad points)."""

    # set by NumericModel.__init__
    name: str
    parameter_table: tuple[tuple[str, float | None, str, str], ...]
    parameter_names: tuple[str, ...]
    unused_names: tuple[str, ...]
    shapes: dict[str, tuple[int, int]]
    speed: str | None
    _index: dict[str, int]
    _depends: dict[str, tuple[str, ...]]
    _kernel: Callable[..., tuple[np.ndarray, ...]]
    _speed_kernel: Callable[..., tuple[list[np.ndarray], ...]] | None
    _speed_powers: dict[str, tuple[int, ...]] | None
    _rows: list[int] | None
    _cols: list[int] | None
    _conditions: tuple
    _condition_kernel: Callable[..., tuple] | None

    def _error(self, cls: type[ModelError], problem: str) -> ModelError:
        """An exception ``cls`` whose message starts with the model name."""
        return cls(None, f"model {self.name!r}: {problem}")

    def _keywords_only(self, args: tuple, method: str) -> None:
        if args:
            raise self._error(
                ParameterError,
                f"{method}() takes the parameters as keywords only, e.g. "
                f"{method}({(self.parameter_names or ('name',))[0]}=...); got {len(args)} "
                "positional argument(s)",
            )

    def _values(self, params: dict[str, Any]) -> tuple[list[np.ndarray], tuple[int, ...]]:
        """Resolve keyword values to float arrays, in kernel order; also the batch shape."""
        unknown = [k for k in params if k not in self._index and k not in self.unused_names]
        if unknown:
            raise self._error(
                ParameterError,
                f"unknown parameter(s) {', '.join(repr(k) for k in unknown)}; "
                f"known: {', '.join(self.parameter_names + self.unused_names)}",
            )
        values: list[np.ndarray] = []
        extra: list[np.ndarray] = []
        missing: list[str] = []
        table = list(self.parameter_table) + [(n, None, "", "") for n in self.unused_names]
        for k, (pname, default, unit, _) in enumerate(table):
            given = params.get(pname, default)
            if given is None:
                if k < len(self.parameter_table):
                    missing.append(pname)
                continue
            if type(given) is float or type(given) is int:  # the common case, checked cheaply
                try:
                    number = float(given)
                except OverflowError:  # an int beyond the float range
                    number = math.inf
                value, finite = np.array(number), math.isfinite(number)
            else:
                checked, need = _real_values(given)
                if checked is None:
                    label = f"{pname!r} [{unit}]" if unit else repr(pname)
                    raise self._error(ParameterError, f"parameter {label} must be {need}, "
                                                      f"got {given!r}")
                value, finite = checked, np.isfinite(checked).all()
            if not finite:
                raise self._error(NonFiniteError, f"parameter {pname!r} is not finite: {given!r}")
            (values if k < len(self.parameter_table) else extra).append(value)
        if missing:
            raise self._error(
                ParameterError,
                f"no value for parameter(s) {', '.join(repr(m) for m in missing)}, "
                "which have no default: pass them as keywords",
            )
        if all(v.ndim == 0 for v in values) and all(v.ndim == 0 for v in extra):
            return values, ()
        try:
            batch = np.broadcast_shapes(*(v.shape for v in values + extra))
        except ValueError:
            names = [n for n in self.parameter_names] + [n for n in self.unused_names
                                                         if n in params]
            shapes = ", ".join(f"{n} {v.shape}" for n, v in zip(names, values + extra,
                                                                strict=True) if v.ndim)
            raise self._error(
                ParameterError, f"parameter arrays do not broadcast together: {shapes}"
            ) from None
        return values, batch

    def _point(self, values: list[np.ndarray], names: Iterable[str], shape: tuple[int, ...],
               index: tuple, offset: int = 0) -> str:
        """``name=value`` text of the parameters ``names`` at ``index`` of ``shape``."""
        parts = []
        for n in names:
            v = np.broadcast_to(values[self._index[n]], shape)[index]
            parts.append(f"{n}={float(v)!r}")
        index = tuple(int(i) for i in index)
        if index and shape[0] > 1:
            index = (index[0] + offset,) + index[1:]
        where = f" (batch index {index})" if shape else ""
        return (", ".join(parts) if parts else "the constant values") + where

    def _use_speed_path(self, values: list[np.ndarray]) -> bool:
        if self._speed_kernel is None or self.speed is None:
            return False
        i = self._index[self.speed]
        return values[i].ndim > 0 and all(v.ndim == 0 for j, v in enumerate(values) if j != i)

    def _speed_matrices(self, values: list[np.ndarray]) -> list[np.ndarray]:
        kernel, powers_of = self._speed_kernel, self._speed_powers
        if self.speed is None or kernel is None or powers_of is None:
            raise RuntimeError("the speed path is taken only when the model has one")
        i = self._index[self.speed]
        speed = values[i][..., None, None]
        has_zero = not np.all(speed)
        coefficients = kernel(*(v for j, v in enumerate(values) if j != i))
        powers = {}
        out = []
        for name, coeffs in zip(Matrices._fields, coefficients, strict=True):
            total = None
            for p, c in zip(powers_of[name], coeffs, strict=True):
                if p == 0:
                    term = c
                else:
                    if p not in powers:
                        powers[p] = speed**p
                    term = c * powers[p]
                    if p < 0 and has_zero:  # 0 * inf: the entries without u**p stay finite
                        term = np.where(c != 0, term, 0.0)
                total = term if total is None else total + term
            out.append(np.zeros(self.shapes[name]) if total is None else total)
        return out

    def _evaluate(self, values: list[np.ndarray]) -> Matrices:
        """All matrices, each at the batch shape of the parameters it depends on (unchecked)."""
        with np.errstate(all="ignore"):
            if self._use_speed_path(values):
                return Matrices(*self._speed_matrices(values))
            return Matrices(*self._kernel(*values))

    def _select(self, mats: Matrices) -> Matrices:
        """The matrices of this (sub)system: the chosen output rows and input columns."""
        rows, cols = self._rows, self._cols
        if rows is None and cols is None:
            return mats
        d = mats._asdict()
        if cols is not None:
            for n in ("F", "G", "Fq", "D"):
                d[n] = d[n][..., :, cols]
        if rows is not None:
            for n in ("Cq", "Cv", "Ca", "D"):
                d[n] = d[n][..., rows, :]
        return Matrices(**d)

    def _condition_problems(self, values: list[np.ndarray], batch: tuple[int, ...],
                            offset: int = 0) -> tuple[list[np.ndarray], list]:
        """The items' conditions on their symbolic fields (:func:`_condition_problems`)."""
        return _condition_problems(self, values, batch, offset)

    def _checked(self, values: list[np.ndarray], batch: tuple[int, ...], needs: Iterable[str],
                 offset: int = 0, solve: bool = True
                 ) -> tuple[Matrices, np.ndarray | None, list]:
        """Evaluate and check the matrices ``needs`` (M also regular when ``solve``).

        Returns the matrices with every bad point made harmless (non-finite entries
        zero, M the identity), the mask of bad points at ``batch`` (None if none) and the
        problems found, ``(error class, [descriptions of up to 3 points], count)``.  At a
        single point (``batch == ()``) the first problem is raised instead.
        """
        masks, problems = self._condition_problems(values, batch, offset)
        mats = self._select(self._evaluate(values))
        fixed = {}
        for name in needs:
            m = getattr(mats, name)
            if name == "M":
                code, low = _mass_problems(m)
                if not solve:
                    code = np.where(code == 3, 0, code)
                bad = code != 0
            else:
                finite = np.isfinite(m)
                bad = ~finite.all(axis=(-2, -1))
            if not bad.any():
                continue
            masks.append(bad)
            shape, texts = bad.shape, []
            for index in np.argwhere(bad)[:3]:
                index = tuple(index)
                at = self._point(values, self._depends[name], shape, index, offset)
                if name == "M" and code[index] == 2:
                    cls: type[ModelError] = InertiaError
                    text = (f"mass matrix M is not positive semi-definite (smallest eigenvalue "
                            f"{float(low[index]):.6g}) at {at}: a negative mass or moment of "
                            "inertia")
                elif name == "M" and code[index] == 3:
                    cls, text = SingularMassError, f"mass matrix M is singular at {at}"
                else:
                    cls = NonFiniteError
                    i, j = np.argwhere(~np.isfinite(m[index]))[0]
                    text = f"matrix {name} is not finite (entry [{i}, {j}]) at {at}"
                texts.append((cls, text))
            problems.append((texts, int(bad.sum()) * int(np.prod(batch) // max(bad.size, 1))))
            if name == "M":
                fixed[name] = np.where(bad[..., None, None], np.eye(m.shape[-1]), m)
            else:
                fixed[name] = np.where(finite, m, 0.0)
        if not problems:
            return mats, None, []
        if not batch:
            cls, text = problems[0][0][0]
            raise self._error(cls, text)
        mask = np.zeros(batch, bool)
        for bad in masks:
            mask |= np.broadcast_to(bad, batch)
        return mats._replace(**fixed), mask, problems

    def _warn(self, problems: list, nbad: int, total: int) -> None:
        """One :class:`BadPointsWarning` naming (some of) the bad points."""
        if not nbad:
            return
        import warnings

        texts = [t for p in problems for _, t in p[0]]
        more = " ..." if len(texts) > 3 or sum(p[1] for p in problems) > len(texts) else ""
        warnings.warn(
            f"model {self.name!r}: {nbad} of {total} points could not be evaluated, their "
            f"results are NaN: {'; '.join(texts[:3])}{more}",
            BadPointsWarning,
            stacklevel=3,
        )

    def _finish(self, results: Iterable[np.ndarray], batch: tuple[int, ...],
                mask: np.ndarray | None, problems: list) -> list[np.ndarray]:
        """Results broadcast to the batch, NaN at the bad points (with the warning)."""
        out = []
        for r in results:
            r = np.array(np.broadcast_to(r, batch + r.shape[len(r.shape) - 2:]))
            if mask is not None:
                r[mask] = np.nan
            out.append(r)
        if mask is not None:
            self._warn(problems, int(mask.sum()), int(mask.size))
        return out

    def _solve_mass(self, mats: Matrices, values: list[np.ndarray], rhs: list[np.ndarray]
                    ) -> list[np.ndarray]:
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
            raise self._overflow_or_singular(M, B, values)
        return _split_columns(X, widths)

    def _overflow_or_singular(self, M: np.ndarray, B: np.ndarray, values: list[np.ndarray]
                              ) -> ModelError:
        """The true reason a solve with ``M`` failed: a singular ``M``, or an ``M^-1 K``
        (say) too large for double precision although ``M`` itself is regular."""
        with np.errstate(all="ignore"):
            sv = np.linalg.svd(M, compute_uv=False)
        regular = np.isfinite(sv).all() and bool(np.all(~_singular_scaled(M)))
        if not (regular and np.isfinite(B).all()):
            return self._error(SingularMassError, self._singular_message(M, values))
        at = self._point(values, self._depends["M"], M.shape[:-2],
                         tuple(0 for _ in M.shape[:-2]))
        m_low, b_high = float(np.min(sv[..., -1])), float(np.max(np.abs(B)))
        return self._error(NonFiniteError, (
            f"M^-1 [K C F G] overflows double precision at {at}: M is regular (smallest "
            f"singular value {m_low:.3g}) but the forces over it (largest {b_high:.3g}) "
            f"exceed {np.finfo(float).max:.3g}; the values span too wide a range for floating "
            "point (rescale the units), the symbolic equations are exact"))

    def _singular_message(self, M: np.ndarray, values: list[np.ndarray]) -> str:
        bad = _singular_scaled(M)
        index = tuple(np.argwhere(bad)[0]) if bad.any() else tuple(0 for _ in M.shape[:-2])
        return "mass matrix M is singular at " + self._point(
            values, self._depends["M"], M.shape[:-2], index
        )
