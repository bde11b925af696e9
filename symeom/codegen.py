"""Code generation: the one elimination-and-printing core behind numeric models.

:func:`module_source` turns :class:`~symeom.equations.Equations` into the text
of a standalone Python module that imports only NumPy at top level (and
python-control lazily inside ``ss()``).  :func:`symeom.compiled.compile_equations`
executes exactly the same text, so a compiled model and a generated module
evaluate with the same code.

The generated module holds

* ``PARAMETERS``: ``(name, default, unit, description)`` per parameter, in
  keyword order; ``STATES``, ``INPUTS``, ``OUTPUTS``; ``SHAPES``;
* ``_kernel``: one function computing all eleven matrices
  ``M, C, K, F, G, R, S, Cq, Cv, Ca, D`` from one common-subexpression
  elimination (:func:`sympy.cse`) shared across them;
* ``_speed_kernel``: when every matrix is a Laurent polynomial in the speed
  (see :func:`symeom.compiled.speed_polynomial`), the speed-free coefficient
  matrices of each power of the speed, again from one shared elimination;
* a copy of the runtime class :class:`NumericModel` (the source of this
  module's own class, copied verbatim), and the functions ``matrices``,
  ``state_space``, ``ss``, ``eigenvalues`` and ``evaluation_path``.

Generation is deterministic: the same equations give byte-identical text
(no timestamps, no dependence on hashing or dict order, numbered
elimination symbols ``_x0, _x1, ...``).
"""

from __future__ import annotations

import argparse
import inspect
import keyword
import textwrap
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np
import sympy as sp
from sympy.printing.numpy import NumPyPrinter

from . import errors as _errors
from .errors import NonFiniteError, ParameterError, SingularMassError

__all__ = [
    "MATRIX_NAMES",
    "Matrices",
    "NumericModel",
    "StateSpaceMatrices",
    "codegen_main",
    "load_equations",
    "module_source",
    "write_module",
]

#: The matrices of the structured form, in the order of :class:`Matrices`.
MATRIX_NAMES = ("M", "C", "K", "F", "G", "R", "S", "Cq", "Cv", "Ca", "D")

_RESERVED = {"np", "annotations", "NamedTuple"}


# =====================================================================================
# Runtime.  Everything from here to the "end of runtime" marker is copied verbatim
# (with inspect.getsource) into every generated module: it may use only NumPy,
# NamedTuple and the error classes, never SymPy or symeom.
# =====================================================================================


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


# =====================================================================================
# end of runtime
# =====================================================================================

_RUNTIME = (
    _errors.ModelError,
    _errors.ParameterError,
    _errors.NonFiniteError,
    _errors.SingularMassError,
    Matrices,
    StateSpaceMatrices,
    _bshape,
    _fit,
    _block,
    _sort_eigenvalues,
    NumericModel,
)


def _runtime_source() -> str:
    return "\n\n".join(inspect.getsource(obj).rstrip() + "\n" for obj in _RUNTIME)


class _Printer(NumPyPrinter):
    """NumPy printer writing ``np.`` and plain reciprocals."""

    def _module_format(self, fqn, register=True):
        text = super()._module_format(fqn, register)
        return "np." + text[len("numpy.") :] if text.startswith("numpy.") else text

    def _print_Pow(self, expr, rational=False):
        if expr.exp == -1:
            return f"1/{self.parenthesize(expr.base, sp.printing.precedence.PRECEDENCE['Pow'])}"
        return super()._print_Pow(expr, rational=rational)


class _Parameter(NamedTuple):
    name: str
    default: float | None
    unit: str
    description: str
    ident: str
    declared: bool


def _parameter_table(eqs, allow_undeclared: bool) -> list[_Parameter]:
    """Declared parameters in order, then the other free symbols by name."""
    table: list[_Parameter] = []
    seen: set[str] = set()
    for p in eqs.parameters:
        if p.name in seen:
            continue
        seen.add(p.name)
        default = None if p.default is None else float(p.default)
        table.append(_Parameter(p.name, default, p.unit or "", p.description or "", "", True))
    free = sorted({s.name for s in eqs.free_symbols} - seen)
    if free and not allow_undeclared:
        raise ParameterError(
            None,
            f"model {eqs.name!r}: undeclared free symbol(s) {', '.join(free)}: "
            "declare them as parameters (with default and unit) before generating code",
        )
    table += [_Parameter(n, None, "", "", "", False) for n in free]
    idents = []
    for i, p in enumerate(table):
        ok = p.name.isidentifier() and not keyword.iskeyword(p.name)
        ok = ok and not p.name.startswith("_") and p.name not in _RESERVED
        idents.append(p.name if ok else f"_p{i}")
    return [p._replace(ident=ident) for p, ident in zip(table, idents, strict=True)]


def _canonical(eqs, table) -> dict[str, sp.Matrix]:
    """The matrices with every symbol replaced by a plain symbol of its identifier."""
    by_name = {p.name: sp.Symbol(p.ident) for p in table}
    rep = {s: by_name[s.name] for s in eqs.free_symbols}
    return {n: m.xreplace(rep) for n, m in eqs.matrices().items()}


def _emit(name, args, blocks, doc, printer) -> list[str]:
    """A kernel function: one CSE over all entries of ``blocks``.

    ``blocks`` is a list of ``(variable, matrix, shape_args)``; the function
    returns the variables in a tuple, grouped by ``group`` when given.
    """
    entries, where = [], []
    for k, (_, m, _) in enumerate(blocks):
        for i in range(m.rows):
            for j in range(m.cols):
                if m[i, j] != 0:
                    entries.append(m[i, j])
                    where.append((k, i, j))
    subs, reduced = sp.cse(entries, symbols=sp.numbered_symbols("_x"), order="canonical")
    lines = [f"def {name}({', '.join(args)}):", f'    """{doc}"""']
    for sym, expr in subs:
        lines.append(f"    {sym} = {printer.doprint(expr)}")
    assigned: dict[int, list[str]] = {}
    for (k, i, j), expr in zip(where, reduced, strict=True):
        assigned.setdefault(k, []).append(
            f"    {blocks[k][0]}[..., {i}, {j}] = {printer.doprint(expr)}"
        )
    for k, (var, m, shape_args) in enumerate(blocks):
        batch = f"_bshape({', '.join(shape_args)}) + " if shape_args else ""
        lines.append(f"    {var} = np.zeros({batch}{tuple(m.shape)!r})")
        lines += assigned.get(k, [])
    return lines


def _depends(mats, table) -> dict[str, tuple[str, ...]]:
    idents = [p.ident for p in table]
    out = {}
    for n, m in mats.items():
        names = {s.name for s in m.free_symbols}
        out[n] = tuple(p.name for p, ident in zip(table, idents, strict=True) if ident in names)
    return out


def _speed_blocks(eqs, table, speed: str | None):
    """Coefficient matrices of each power of the speed, or None."""
    if speed is None or speed not in {p.name for p in table}:
        return None
    if speed not in {s.name for s in eqs.free_symbols}:
        return None
    from .compiled import speed_polynomial

    poly = speed_polynomial(eqs, speed=speed)
    if poly is None:
        return None
    by_name = {p.name: sp.Symbol(p.ident) for p in table}
    rep = {s: by_name[s.name] for s in eqs.free_symbols}
    return {n: {k: c.xreplace(rep) for k, c in sorted(terms.items())} for n, terms in poly.items()}


def _table_text(rows: list[tuple[str, ...]], indent: str = "    ") -> list[str]:
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    lines = []
    for r in rows:
        cells = (cell.ljust(w) for cell, w in zip(r, widths, strict=True))
        lines.append((indent + "  ".join(cells)).rstrip())
    return lines


def _doc_escape(text: str) -> str:
    return str(text).replace("\\", "\\\\").replace('"""', '\\"\\"\\"')


def _signals(names, units) -> str:
    units = list(units or [])
    parts = []
    for k, n in enumerate(names):
        unit = units[k] if k < len(units) and units[k] else ""
        parts.append(f"{n} [{unit}]" if unit else n)
    return ", ".join(parts) if parts else "(none)"


def _docstring(eqs, table, shapes, powers, speed) -> str:
    nq, nv = len(eqs.coordinates), len(eqs.speeds)
    nu, ny = len(eqs.inputs), len(eqs.outputs)
    nx = nq + nv
    lines = [
        f"Linear model {eqs.name!r}: numeric matrices, generated by symeom.codegen.",
        "",
        "Equations (``convention={!r}``)::".format(getattr(eqs, "convention", "")),
        "",
        "    q' = R q + S v                     (kinematics)",
        "    M v' + C v + K q = F u + G u'      (dynamics)",
        "    y  = Cq q + Cv v + Ca v' + D u     (outputs)",
        "    x' = A x + B u,  y = C x + D u     (state space, x = [q, v - M^-1 G u])",
        "",
        "Parameters (keywords; SI units; each a float or an array, arrays broadcast together)::",
        "",
    ]
    unused = set(table_names_unused(eqs, table))
    rows = [("name", "default", "unit", "description")]
    for p in table:
        desc = p.description + (" (does not appear in the matrices)" if p.name in unused else "")
        rows.append((p.name, "required" if p.default is None else repr(p.default), p.unit, desc))
    lines += _table_text(rows)
    coord_units = getattr(eqs, "coordinate_units", None)
    signals = [
        f"Coordinates q ({nq}): {_signals(eqs.coordinates, coord_units)}",
        f"Speeds v ({nv}): {_signals(eqs.speeds, [])}",
        f"States x ({nx}): {', '.join(eqs.states) or '(none)'}",
        f"Inputs u ({nu}): {_signals(eqs.inputs, eqs.input_units)}",
        f"Outputs y ({ny}): {_signals(eqs.outputs, eqs.output_units)}",
    ]
    lines.append("")
    for text in signals:
        lines += textwrap.wrap(
            text, width=88, subsequent_indent="    ", break_on_hyphens=False, break_long_words=False
        )
    lines += ["", "Shapes (``...`` is the broadcast shape of the parameter values)::", ""]
    lines.append("    matrices():")
    lines += [
        "        " + ", ".join(f"{n} (..., {r}, {c})" for n, (r, c) in shapes[k : k + 4])
        for k in range(0, len(shapes), 4)
    ]
    lines += [
        "    state_space():",
        f"        A (..., {nx}, {nx}), B (..., {nx}, {nu}), C (..., {ny}, {nx}), "
        f"D (..., {ny}, {nu})",
        f"    eigenvalues(): (..., {nx})",
        "",
    ]
    if powers is not None:
        used = sorted({k for terms in powers.values() for k in terms})
        text = (
            f"Speed {speed!r}: every matrix is a Laurent polynomial in it (powers "
            f"{', '.join(str(k) for k in used)}).  When {speed!r} is an array and every other "
            f"parameter a scalar, the stack is built as sum_k C_k * {speed}**k from coefficient "
            "matrices evaluated once (``evaluation_path()`` tells which path is used)."
        )
        lines += textwrap.wrap(text, width=88) + [""]
    lines += [
        "Functions: ``matrices(**params)``, ``state_space(**params)``, ``ss(**params)``,",
        "``eigenvalues(chunk=None, **params)`` (sorted by descending |s|, then descending Im s),",
        "``evaluation_path(**params)``.  Only NumPy is imported at top level;",
        "python-control is imported inside ``ss()``.",
    ]
    return "\n".join(_doc_escape(line) for line in lines) + "\n"


def table_names_unused(eqs, table) -> list[str]:
    """Names of declared parameters that appear in no matrix."""
    free = {s.name for s in eqs.free_symbols}
    return [p.name for p in table if p.name not in free]


def _source(eqs, *, allow_undeclared: bool, speed: str | None = "u") -> str:
    """The generated module text (the shared core of codegen and compile)."""
    table = _parameter_table(eqs, allow_undeclared)
    mats = _canonical(eqs, table)
    printer = _Printer({"fully_qualified_modules": True, "inline": True})
    args = [p.ident for p in table]
    deps = _depends(mats, table)
    ident_of = {p.name: p.ident for p in table}
    shapes = [(n, tuple(mats[n].shape)) for n in MATRIX_NAMES]
    zero = [n for n in MATRIX_NAMES if mats[n].is_zero_matrix]

    blocks = [(f"_{n}", mats[n], [ident_of[d] for d in deps[n]]) for n in MATRIX_NAMES]
    kernel = _emit(
        "_kernel",
        args,
        blocks,
        "All matrices, each at the broadcast shape of the parameters it depends on.",
        printer,
    )
    kernel.append(f"    return ({', '.join(b[0] for b in blocks)})")

    powers = _speed_blocks(eqs, table, speed)
    if powers is not None:
        speed_args = [p.ident for p in table if p.name != speed]
        sblocks, groups = [], []
        for n in MATRIX_NAMES:
            group = []
            for k, coeff in powers[n].items():
                var = f"_{n}_{'m' if k < 0 else 'p'}{abs(k)}"
                sblocks.append((var, coeff, []))
                group.append(var)
            groups.append(group)
        skernel = _emit(
            "_speed_kernel",
            speed_args,
            sblocks,
            f"Coefficient matrices of the powers of {speed!r} (the other parameters, scalars).",
            printer,
        )
        skernel.append(
            "    return ("
            + ", ".join("(" + ", ".join(g) + ("," if len(g) == 1 else "") + ")" for g in groups)
            + ")"
        )
        speed_powers = tuple((n, tuple(powers[n])) for n in MATRIX_NAMES)
    else:
        skernel = ["_speed_kernel = None"]
        speed_powers = None

    out = ['"""' + _docstring(eqs, table, shapes, powers, speed) + '"""', ""]
    out += ["from __future__ import annotations", "", "from typing import NamedTuple", ""]
    out += ["import numpy as np", ""]
    out.append(f"NAME = {eqs.name!r}")
    out.append("PARAMETERS = (")
    out += [f"    {(p.name, p.default, p.unit, p.description)!r}," for p in table]
    out.append(")")
    out.append(f"STATES = {tuple(eqs.states)!r}")
    out.append(f"INPUTS = {tuple(eqs.inputs)!r}")
    out.append(f"OUTPUTS = {tuple(eqs.outputs)!r}")
    out.append(f"SHAPES = {tuple(shapes)!r}")
    out.append(f"SPEED = {speed if powers is not None else None!r}")
    out.append(f"_DEPENDS = {tuple((n, deps[n]) for n in MATRIX_NAMES)!r}")
    out.append(f"_ZERO = {tuple(zero)!r}")
    out.append(f"_SPEED_POWERS = {speed_powers!r}")
    out += ["", ""]
    out.append(_runtime_source().rstrip())
    out += ["", ""]
    out += kernel
    out += ["", ""]
    out += skernel
    out += ["", ""]
    out.append(_API)
    text = "\n".join(out).rstrip() + "\n"
    compile(text, "<symeom generated>", "exec")  # fail here, not at import, on a bug
    return text


_API = '''_MODEL = NumericModel(
    NAME, PARAMETERS, STATES, INPUTS, OUTPUTS, SHAPES, _DEPENDS, _ZERO, _kernel,
    SPEED, _SPEED_POWERS, _speed_kernel,
)


def matrices(**params):
    """All matrices ``M, C, K, F, G, R, S, Cq, Cv, Ca, D`` (shapes in the module docstring)."""
    return _MODEL.matrices(**params)


def state_space(**params):
    """``A, B, C, D`` of ``x' = A x + B u``, ``y = C x + D u`` with ``x = [q, v - M^-1 G u]``."""
    return _MODEL.state_space(**params)


def ss(**params):
    """A python-control ``StateSpace`` with named states, inputs and outputs (scalars only)."""
    return _MODEL.ss(**params)


def eigenvalues(chunk=None, **params):
    """Eigenvalues of ``A`` [1/s], shape ``(..., nx)``: descending |s|, then descending Im s."""
    return _MODEL.eigenvalues(chunk, **params)


def evaluation_path(**params):
    """``"speed-polynomial"`` or ``"general"``: how ``matrices`` evaluates these values."""
    return _MODEL.evaluation_path(**params)
'''


# =====================================================================================
# Public API
# =====================================================================================


def module_source(eqs, speed: str | None = "u") -> str:
    """Source text of a standalone NumPy module evaluating ``eqs``.

    Parameters
    ----------
    eqs : Equations
        The symbolic equations; every free symbol must be a declared parameter.
    speed : str or None, default="u"
        Name of the speed parameter for the Laurent-polynomial fast path
        (ignored when absent or when the matrices are not Laurent polynomials
        in it).

    Returns
    -------
    str
        Module text: deterministic (byte-identical for the same equations).

    Raises
    ------
    ValueError
        (:class:`~symeom.errors.ParameterError`) naming undeclared free symbols.
    """
    return _source(eqs, allow_undeclared=False, speed=speed)


def write_module(eqs, path, speed: str | None = "u") -> Path:
    """Write :func:`module_source` of ``eqs`` to ``path`` (parent folders created).

    Returns
    -------
    pathlib.Path
        The written file.
    """
    path = Path(path)
    text = module_source(eqs, speed=speed)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def load_equations(spec: str):
    """Equations from a model spec: ``pkg.module:function``, ``path/file.py[:function]``
    or a bare model name (looked up as ``symeom.models.<name>``).

    The function is called without arguments; a returned
    :class:`~symeom.equations.Equations` is used as is, anything else is
    passed to ``symeom.derive``.
    """
    from .cli import load_model

    obj = load_model(spec)
    result = obj() if callable(obj) else obj
    from .equations import Equations

    if isinstance(result, Equations):
        return result
    import symeom

    derive = getattr(symeom, "derive", None)
    if derive is None:
        raise TypeError(f"{spec} gave a {type(result).__name__}, and symeom.derive is missing")
    return derive(result)


def codegen_main(argv: Sequence[str] | None = None) -> int:
    """Command line ``symeom codegen MODEL -o FILE``.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status (0 on success).
    """
    parser = argparse.ArgumentParser(
        prog="symeom codegen",
        description="Write a standalone NumPy module of a model's linear equations.",
    )
    parser.add_argument("model", help="pkg.module:function, path/file.py[:function], or a name")
    parser.add_argument("-o", "--output", help="output file (default: codegen/<name>.py)")
    parser.add_argument("--speed", default="u", help="speed parameter name (default: u)")
    args = parser.parse_args(argv)
    eqs = load_equations(args.model)
    out = Path(args.output) if args.output else Path("codegen") / f"{eqs.name}.py"
    write_module(eqs, out, speed=args.speed or None)
    print(out)
    return 0
