"""Parameter sweeps of the eigenvalues with continuous mode tracking."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.optimize import linear_sum_assignment

from ._core import batched_eigvals, is_compiled_model, model_parameters
from .modal import IMAG_TOL, modal_order, modal_properties

__all__ = ["SweepResult", "sweep", "track_eigenvalues"]


def _is_dask(x: Any) -> bool:
    mod = type(x).__module__ or ""
    return mod.startswith("dask") and hasattr(x, "chunks")


def track_eigenvalues(eigs: np.ndarray, axis: int = 0) -> np.ndarray:
    """Reorder eigenvalues so each column follows one mode continuously along ``axis``.

    At each step the eigenvalues of point ``i+1`` are assigned to the modes of point
    ``i`` by minimising the summed distance ``|λ_pred - λ_{i+1}|``
    (:func:`scipy.optimize.linear_sum_assignment`), where ``λ_pred`` is the linear
    extrapolation ``2 λ_i - λ_{i-1}`` (``λ_0`` for the first step), which follows
    crossing branches better than the previous value alone.  The first point is sorted
    with :func:`symeom.analysis.modal.modal_order`.  Points with NaN eigenvalues (bad
    points of a batched evaluation) stay NaN and are skipped: tracking resumes from the
    last good point.

    Parameters
    ----------
    eigs : ndarray, shape ``G + (n,)``
        Eigenvalues on a grid ``G``.
    axis : int
        Grid axis along which to track (other grid axes are tracked independently).

    Returns
    -------
    ndarray, same shape, reordered along the last axis.

    Examples
    --------
    Two real roots that cross:

    >>> u = np.linspace(0, 2, 5)
    >>> e = np.sort(np.stack([-u, -2 + u], axis=-1), axis=-1)
    >>> track_eigenvalues(e)[:, 0].real  # follows -2 + u through the crossing
    array([-2. , -1.5, -1. , -0.5,  0. ])
    """
    e = np.asarray(eigs, dtype=complex)
    grid_nd = e.ndim - 1
    if grid_nd == 0:
        return e[modal_order(e)]
    axis = axis % grid_nd
    e = np.moveaxis(e, axis, 0)
    shp = e.shape
    flat = e.reshape(shp[0], -1, shp[-1]).copy()  # (n0, M, n)
    n0, M, n = flat.shape
    good = np.isfinite(flat).all(axis=-1)  # bad points (NaN) are left as they are
    for j in range(M):
        last: list[int] = []  # the last good points along the axis
        for i in range(n0):
            if not good[i, j]:
                continue
            if not last:
                flat[i, j] = flat[i, j][modal_order(flat[i, j])]
            else:
                k = last[-1]
                pred = flat[k, j]
                if len(last) > 1 and last[-2] == k - 1 and k == i - 1:
                    pred = 2 * flat[k, j] - flat[k - 1, j]
                cost = np.abs(pred[:, None] - flat[i, j][None, :])
                _, col = linear_sum_assignment(cost)
                flat[i, j] = flat[i, j][col]
            last = last[-1:] + [i]
    return np.moveaxis(flat.reshape(shp), 0, axis)


@dataclass
class SweepResult:
    """Eigenvalues over a parameter grid, tracked along the first swept parameter.

    Attributes
    ----------
    axes : dict of str -> ndarray
        The swept parameters and their 1-D values, in grid-axis order.
    fixed : dict
        Scalar parameter values that were held fixed.
    eigenvalues : ndarray of complex, shape ``G + (n,)``
        ``G = tuple(len(v) for v in axes.values())``; column ``k`` follows one mode.

    Examples
    --------
    See :func:`sweep`.
    """

    axes: dict[str, np.ndarray]
    fixed: dict[str, Any]
    eigenvalues: np.ndarray
    imag_tol: float = IMAG_TOL
    _props: dict[str, np.ndarray] | None = field(default=None, repr=False)

    @property
    def names(self) -> list[str]:
        """Swept parameter names (grid-axis order)."""
        return list(self.axes)

    @property
    def shape(self) -> tuple[int, ...]:
        """Grid shape ``G``."""
        return self.eigenvalues.shape[:-1]

    @property
    def grid(self) -> dict[str, np.ndarray]:
        """Full meshgrid arrays (``indexing="ij"``), each of shape ``G``."""
        mesh = np.meshgrid(*self.axes.values(), indexing="ij")
        return dict(zip(self.axes, mesh, strict=True))

    def properties(self) -> dict[str, np.ndarray]:
        """Modal quantities (``omega_n_hz``, ``zeta``, ``tau_s`` ...) of shape ``G + (n,)``."""
        if self._props is None:
            self._props = modal_properties(self.eigenvalues, self.imag_tol)
        return self._props

    @property
    def omega_n_hz(self) -> np.ndarray:
        return self.properties()["omega_n_hz"]

    @property
    def zeta(self) -> np.ndarray:
        return self.properties()["zeta"]

    @property
    def tau_s(self) -> np.ndarray:
        return self.properties()["tau_s"]

    def _param(self, param: str | None) -> tuple[str, np.ndarray, np.ndarray]:
        if not self.axes:
            raise ValueError("nothing was swept")
        name = self.names[0] if param is None else param
        if name not in self.axes:
            raise KeyError(f"{name!r} was not swept; swept: {self.names}")
        ax = self.names.index(name)
        x = self.axes[name]
        e = np.moveaxis(self.eigenvalues, ax, 0).reshape(len(x), -1)
        return name, x, e

    def plot_root_locus(self, ax: Any = None, **line_kw: Any) -> tuple[Any, Any, list[Any]]:
        """Root locus: Im(s) against Re(s) [rad/s], one line per tracked mode.

        Returns
        -------
        fig, ax, lines

        Examples
        --------
        >>> res = sweep(model, c=np.linspace(0.1, 1, 20))  # doctest: +SKIP
        >>> fig, ax, lines = res.plot_root_locus()  # doctest: +SKIP
        """
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots() if ax is None else (ax.figure, ax)
        _, _, e = self._param(None)
        lines = ax.plot(e.real, e.imag, **({"marker": "."} | line_kw))
        ax.axvline(0.0, color="k", lw=0.5)
        ax.set_xlabel("real [rad/s]")
        ax.set_ylabel("imag [rad/s]")
        ax.grid(True)
        return fig, ax, lines

    def plot_real_imag(
        self, param: str | None = None, axes: Any = None, **line_kw: Any
    ) -> tuple[Any, Any, list[Any]]:
        """Re(s) and Im(s) [rad/s] against a swept parameter (default the first).

        Returns
        -------
        fig, (ax_real, ax_imag), lines

        Examples
        --------
        >>> res = sweep(model, c=np.linspace(0.1, 1, 20))  # doctest: +SKIP
        >>> fig, ax, lines = res.plot_real_imag()  # doctest: +SKIP
        """
        import matplotlib.pyplot as plt

        name, x, e = self._param(param)
        if axes is None:
            fig, (a1, a2) = plt.subplots(2, 1, sharex=True)
        else:
            a1, a2 = axes
            fig = a1.figure
        lines = list(a1.plot(x, e.real, **line_kw)) + list(a2.plot(x, e.imag, **line_kw))
        a1.set_ylabel("real [rad/s]")
        a2.set_ylabel("imag [rad/s]")
        a2.set_xlabel(name)
        a1.grid(True)
        a2.grid(True)
        return fig, (a1, a2), lines

    def plot_frequency_damping(
        self, param: str | None = None, axes: Any = None, **line_kw: Any
    ) -> tuple[Any, Any, list[Any]]:
        """Natural frequency [Hz] and damping ratio [-] against a swept parameter.

        Returns
        -------
        fig, (ax_freq, ax_zeta), lines

        Examples
        --------
        >>> res = sweep(model, c=np.linspace(0.1, 1, 20))  # doctest: +SKIP
        >>> fig, ax, lines = res.plot_frequency_damping()  # doctest: +SKIP
        """
        import matplotlib.pyplot as plt

        name, x, e = self._param(param)
        p = modal_properties(e, self.imag_tol)
        if axes is None:
            fig, (a1, a2) = plt.subplots(2, 1, sharex=True)
        else:
            a1, a2 = axes
            fig = a1.figure
        lines = list(a1.plot(x, p["omega_n_hz"], **line_kw))
        lines += list(a2.plot(x, p["zeta"], **line_kw))
        a1.set_ylabel("natural frequency [Hz]")
        a2.set_ylabel("damping ratio [-]")
        a2.set_xlabel(name)
        a1.grid(True)
        a2.grid(True)
        return fig, (a1, a2), lines


def _progress(total: int, enabled: bool) -> Any:
    if not enabled:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None
    return tqdm(total=total, desc="sweep", unit="pt")


def sweep(
    compiled: Any,
    *,
    progress: bool = True,
    chunk_size: int = 4096,
    track: bool = True,
    params: Mapping[str, Any] | None = None,
    **kwargs: Any,
) -> SweepResult:
    """Eigenvalues of a compiled model over a parameter grid, with mode tracking.

    Parameters
    ----------
    compiled : compiled model
        Object with ``eigenvalues(**params)`` (or ``state_space``) broadcasting over
        array-valued parameters.
    progress : bool
        Show a tqdm progress bar (if tqdm is installed) over the chunks.
    chunk_size : int
        Number of grid points per eigenvalue call.
    track : bool
        Track modes along the first swept parameter (:func:`track_eigenvalues`).
    params : mapping, optional
        Parameter values: scalars are held fixed, 1-D arrays are swept (full grid,
        ``indexing="ij"``, axes in keyword order).  If any swept value is a dask array,
        the evaluation is mapped over its chunks with :func:`dask.array.map_blocks` (using
        the active dask scheduler, e.g. a ``dask.distributed.Client``); dask is imported
        only in that case.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    SweepResult

    Examples
    --------
    >>> class Osc:  # m x'' + c x' + k x = k u
    ...     states, inputs, outputs, parameters = ["x", "x_dot"], ["u"], ["x"], []
    ...     def state_space(self, m=1.0, c=0.4, k=4.0):
    ...         m, c, k = np.broadcast_arrays(*(np.asarray(v, float) for v in (m, c, k)))
    ...         A = np.zeros(m.shape + (2, 2)); A[..., 0, 1] = 1
    ...         A[..., 1, 0], A[..., 1, 1] = -k / m, -c / m
    ...         return A, None, None, None
    ...     def eigenvalues(self, **p):
    ...         return np.linalg.eigvals(self.state_space(**p)[0])
    >>> res = sweep(Osc(), progress=False, c=np.linspace(0.1, 1.0, 10))
    >>> res.eigenvalues.shape
    (10, 2)
    """
    grid = model_parameters(sweep, compiled, params, kwargs, locals())
    if not is_compiled_model(compiled) and not hasattr(compiled, "eigenvalues"):
        raise TypeError("sweep needs a compiled model")
    swept: dict[str, Any] = {}
    fixed: dict[str, Any] = {}
    for name, val in grid.items():
        if _is_dask(val):
            if val.ndim != 1:
                raise ValueError(f"swept value {name!r} must be 1-D")
            swept[name] = val
        else:
            arr = np.asarray(val)
            if arr.ndim == 0:
                fixed[name] = val
            elif arr.ndim == 1:
                swept[name] = arr
            else:
                raise ValueError(f"swept value {name!r} must be a scalar or 1-D array")
    if any(_is_dask(v) for v in swept.values()):
        eig, axes = _sweep_dask(compiled, swept, fixed)
    else:
        axes = {k: np.asarray(v) for k, v in swept.items()}
        eig = _sweep_numpy(compiled, axes, fixed, chunk_size, progress)
    if track and axes:
        eig = track_eigenvalues(eig, axis=0)
    elif eig.ndim == 1:
        eig = eig[modal_order(eig)]
    return SweepResult(axes, fixed, eig)


def _sweep_numpy(
    compiled: Any,
    axes: dict[str, np.ndarray],
    fixed: dict[str, Any],
    chunk_size: int,
    progress: bool,
) -> np.ndarray:
    if not axes:
        return np.asarray(batched_eigvals(compiled, params=fixed))
    mesh = np.meshgrid(*axes.values(), indexing="ij")
    shape = mesh[0].shape
    flat = [m.ravel() for m in mesh]
    total = flat[0].size
    bar = _progress(total, progress)
    out = None
    try:
        for s in range(0, total, chunk_size):
            chunk = {k: v[s : s + chunk_size] for k, v in zip(axes, flat, strict=True)}
            e = np.asarray(batched_eigvals(compiled, params={**chunk, **fixed}))
            e = np.broadcast_to(e, (len(chunk[next(iter(chunk))]),) + e.shape[-1:])
            if out is None:
                out = np.empty((total, e.shape[-1]), dtype=complex)
            out[s : s + chunk_size] = e
            if bar is not None:
                bar.update(e.shape[0])
    finally:
        if bar is not None:
            bar.close()
    if out is None:  # no point at all
        out = np.empty((0, 0), dtype=complex)
    return out.reshape(shape + (out.shape[-1],))


def _sweep_dask(
    compiled: Any, swept: dict[str, Any], fixed: dict[str, Any]
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    import dask.array as da

    arrays = [v if _is_dask(v) else da.from_array(np.asarray(v), chunks=-1) for v in swept.values()]
    mesh = da.meshgrid(*arrays, indexing="ij")
    names = list(swept)
    # number of eigenvalues from one evaluation at the first grid point
    first = {k: np.asarray(a[:1].compute()) for k, a in zip(names, arrays, strict=True)}
    n = np.asarray(batched_eigvals(compiled, params={**first, **fixed})).shape[-1]

    def block(*blocks: np.ndarray) -> np.ndarray:
        kw = dict(zip(names, blocks, strict=True))
        e = np.asarray(batched_eigvals(compiled, params={**kw, **fixed}))
        return np.broadcast_to(e, blocks[0].shape + (n,)).astype(complex)

    ev = da.map_blocks(
        block, *mesh, dtype=complex, new_axis=len(mesh), chunks=mesh[0].chunks + ((n,),)
    )
    eig = ev.compute()
    axes = {k: np.asarray(a.compute()) for k, a in zip(names, arrays, strict=True)}
    return eig, axes
