"""The state space at a single parameter point, in plain floats and one buffer.

Like :mod:`symeom.numeric.runtime`, everything here is copied verbatim into every
generated module, so it may use only NumPy and the standard library.

At one point (every value given a Python ``float`` or ``int``, the others their
defaults) an array per matrix, broadcasting and per-entry array writes cost far more
than the arithmetic, so :meth:`_PointPath._state_space_at` takes another road:

1. the values are read as floats (:meth:`_PointPath._point_values`);
2. ``_point_kernel`` (the elimination of ``_kernel``, generated beside it) returns the
   nonzero entries of all the matrices, and one scatter places them, by the
   positions ``_POINT_ENTRIES`` turned into buffer offsets when the model is built
   (:func:`_point_layout`), in a buffer that holds ``M``, the right-hand sides
   ``[K, C, F, G]`` and the system matrix ``P = [[A, B], [C, D]]`` with its known
   blocks ``[R, S, Fq]`` and ``[Cq, Cv, D]`` already in place (a model without a
   point kernel, such as the float path's, copies its kernel's arrays there);
3. ``M`` is checked (exactly symmetric, or symmetric to rounding; strictly
   diagonally dominant with a positive diagonal, or Cholesky factorable) and solved
   numerically once; ``-M^-1 [K, C]`` and ``M^-1 F`` are the
   speed rows of ``[A, B]``, ``Ca`` and ``G`` are folded in by two products.

Anything doubtful returns None and the general path decides, with its checks and
messages: a value that is not a plain finite number or an unused name, a division
by zero or overflow in floats, an item condition that does not hold, ``M`` not
symmetric positive definite, a result that is not finite.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from ._condition_checks import _all_hold
from ._evaluation import Matrices, StateSpaceMatrices


def _positive_definite(M: np.ndarray) -> bool:
    """Whether the square matrix ``M`` is symmetric (to rounding) and positive definite."""
    if np.abs(M - M.T).max() > 1e-9 * np.abs(M).max():
        return False
    try:
        np.linalg.cholesky(M)
    except np.linalg.LinAlgError:
        return False
    return True


class _PointLayout(NamedTuple):
    """Where :meth:`_PointPath._state_space_at` keeps the matrices of one point.

    One flat buffer of ``size`` floats: ``M`` (``nv x nv``) from 0, the right-hand
    sides ``[K, C, F, G]`` (``nv x width``) from ``rhs``, the system matrix ``P``
    (``(nx + ny) x (nx + nu)``) from ``system``, ``Ca`` (``ny x nv``) from ``ca``.
    ``entries``: the offset of each entry of the point kernel; ``blocks``: per nonzero
    matrix, its name and the offsets of all its entries (row-major); ``sign``: -1 on
    the ``K, C`` columns of ``M^-1 [K, C, F]``, +1 on the ``F`` columns.
    """

    nq: int
    nv: int
    nu: int
    ny: int
    width: int
    rhs: int
    system: int
    ca: int
    size: int
    entries: np.ndarray
    blocks: tuple
    sign: np.ndarray


def _point_layout(shapes: dict, zero: frozenset, entries: tuple) -> _PointLayout:
    """The :class:`_PointLayout` of a model's matrix ``shapes`` (``entries``: the point
    kernel's ``_POINT_ENTRIES``, flat positions within each matrix)."""
    nq, nv = shapes["R"][0], shapes["M"][0]
    nu, ny = shapes["F"][1], shapes["Cq"][0]
    nx = nq + nv
    width = nx + nu + (nu if "G" not in zero else 0)
    rhs = nv * nv
    system = rhs + nv * width
    ca = system + (nx + ny) * (nx + nu)
    size = ca + (ny * nv if "Ca" not in zero else 0)
    # (start, row length, first row, first column) of each matrix in the buffer
    place = {"M": (0, nv, 0, 0), "K": (rhs, width, 0, 0), "C": (rhs, width, 0, nq),
             "F": (rhs, width, 0, nx), "G": (rhs, width, 0, nx + nu),
             "R": (system, nx + nu, 0, 0), "S": (system, nx + nu, 0, nq),
             "Fq": (system, nx + nu, 0, nx), "Cq": (system, nx + nu, nx, 0),
             "Cv": (system, nx + nu, nx, nq), "D": (system, nx + nu, nx, nx),
             "Ca": (ca, nv, 0, 0)}

    def offsets(name: str, flat: Any) -> list[int]:
        start, row, first_row, first_col = place[name]
        cols = shapes[name][1]
        return [start + (first_row + k // cols) * row + first_col + k % cols for k in flat]

    placed = [i for name, flat in entries for i in offsets(name, flat)]
    blocks = tuple((name, np.array(offsets(name, range(r * c)), dtype=np.intp))
                   for name, (r, c) in shapes.items() if name not in zero and r * c)
    sign = np.concatenate([-np.ones(nx), np.ones(nu)])
    return _PointLayout(nq, nv, nu, ny, width, rhs, system, ca, size,
                        np.array(placed, dtype=np.intp), blocks, sign)


def _point_default(default: Any) -> float | None:
    """A parameter's default as a finite float, or None (none, or the general path's to
    judge)."""
    try:
        value = float(default)
    except (TypeError, ValueError, OverflowError):
        return None
    return value if math.isfinite(value) else None


class _PointPath:
    """The single-point evaluation of :class:`NumericModel` (see the module docstring)."""

    # set by NumericModel.__init__
    _index: dict[str, int]
    _unused: frozenset
    _point_defaults: list[float | None]
    _point_kernel: Any
    _layout: _PointLayout
    _kernel: Any
    _conditions: tuple
    _condition_kernel: Any
    _depends: dict[str, tuple[str, ...]]
    _rows: list[int] | None
    _cols: list[int] | None

    def _point_values(self, params: dict[str, Any]) -> list[float] | None:
        """The values in kernel order as floats when every given value is a plain finite
        Python number (or NumPy float) of a parameter and the others have defaults;
        else None."""
        values = list(self._point_defaults)
        index = self._index
        for name, given in params.items():
            kind = type(given)
            if kind is not float and kind is not int and not isinstance(given, float):
                return None  # arrays, strings, bools, complex: the general path
            try:
                number = float(given)
            except OverflowError:
                return None
            if not math.isfinite(number):
                return None
            i = index.get(name)
            if i is None:
                if name in self._unused:
                    continue
                return None
            values[i] = number
        return None if None in values else values  # type: ignore[return-value]

    def _state_space_at(self, values: list[float]) -> Any:
        """``StateSpaceMatrices`` at one point of float ``values``, or None where the
        general path must decide (see the module docstring)."""
        layout = self._layout
        try:
            with np.errstate(all="ignore"):
                if self._conditions and self._condition_kernel is not None and not _all_hold(
                        self._conditions, self._condition_kernel(*values)):
                    return None
                buf = np.zeros(layout.size)
                if self._point_kernel is not None:
                    buf[layout.entries] = np.fromiter(self._point_kernel(*values), float,
                                                      layout.entries.size)
                else:
                    for (_, at), m in zip(layout.blocks, self._point_arrays(values),
                                          strict=True):
                        buf[at] = np.ravel(m)
                return self._solve_point(buf, layout)
        except (ArithmeticError, TypeError, ValueError):  # LinAlgError is a ValueError
            return None

    def _point_arrays(self, values: list[float]) -> list[np.ndarray]:
        """The nonzero matrices of ``_kernel`` at one point, in the layout's order."""
        mats = dict(zip(Matrices._fields, self._kernel(*values), strict=True))
        return [mats[name] for name, _ in self._layout.blocks]

    def _solve_point(self, buf: np.ndarray, layout: _PointLayout) -> Any:
        nq, nv, nu, ny, width = layout.nq, layout.nv, layout.nu, layout.ny, layout.width
        nx = nq + nv
        P = buf[layout.system : layout.ca].reshape(nx + ny, nx + nu)
        if nv:
            M = buf[: layout.rhs].reshape(nv, nv)
            rhs = buf[layout.rhs : layout.system].reshape(nv, width)
            M_inv = self._constant_mass_inverse(M)
            if M_inv is not None:
                X = M_inv @ rhs
            else:
                if not (M == M.T).all():
                    if not _positive_definite(M):
                        return None
                elif not (2 * M.diagonal() > np.abs(M).sum(axis=1)).all():
                    # not strictly diagonally dominant with a positive diagonal (which is
                    # positive definite by Gershgorin's theorem, as most mass matrices are)
                    np.linalg.cholesky(M)  # raises unless positive definite
                X = np.linalg.solve(M, rhs)
            # the speed rows of [A, B]: -M^-1 K, -M^-1 C, M^-1 F
            np.multiply(X[:, : nx + nu], layout.sign, out=P[nq:nx])
            if layout.ca < layout.size:  # y += Ca v': [Cq, Cv, D] += Ca [-MK, -MC, MF]
                Ca = buf[layout.ca :].reshape(ny, nv)
                P[nx:] += Ca @ P[nq:nx]
            if width > nx + nu:  # x = [q, v - M^-1 G u]: [B; D] += [S; -MC; Cv] M^-1 G
                P[:, nx:] += P[:, nq:nx] @ X[:, nx + nu :]
        if self._rows is not None or self._cols is not None:
            rows = list(range(nx)) + [nx + i for i in (self._rows if self._rows is not None
                                                       else range(ny))]
            cols = list(range(nx)) + [nx + j for j in (self._cols if self._cols is not None
                                                       else range(nu))]
            P = P[np.ix_(rows, cols)]
        # every matrix reaches P, so a non-finite entry shows in its sum (which may also
        # overflow for finite entries: the general path decides)
        if not math.isfinite(P.sum()):
            return None
        return StateSpaceMatrices(P[:nx, :nx], P[:nx, nx:], P[nx:, :nx], P[nx:, nx:])

    def _constant_mass_inverse(self, M: np.ndarray) -> np.ndarray | None:
        """``M^-1`` when M depends on no parameter: checked and inverted once, then reused.

        None when M depends on parameters (or is not symmetric positive definite).
        """
        if self._depends.get("M"):
            return None
        M_inv = self.__dict__.get("_mass_inverse")
        if M_inv is None:
            if not (np.isfinite(M).all() and _positive_definite(M)):
                return None
            M_inv = self._mass_inverse = np.linalg.inv(M)
        return M_inv
