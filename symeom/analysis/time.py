"""Exact time simulation of linear systems on uniform time grids.

The input is held between samples either constant (``method="zoh"``) or linearly
interpolated (``method="foh"``, first-order hold: this is what
:func:`control.forced_response` assumes).  Both are discretised exactly with the matrix
exponential of an augmented matrix; the recursion ``x[k+1] = Ad x[k] + f[k]`` is run in
modal coordinates with :func:`scipy.signal.lfilter` (fast) when ``A`` is well
diagonalisable, otherwise as a plain loop.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ._core import LinearSystem, as_linear_system, finite_array, model_parameters, resolve_indices
from .discrete import discretize

if TYPE_CHECKING:
    import control

__all__ = ["delayed_input", "discretize", "impulse", "simulate", "step"]

_MODAL_COND_MAX = 1e5


def _recursion(
    Ad: np.ndarray,
    B0: np.ndarray,
    B1: np.ndarray,
    U: np.ndarray,
    x0: np.ndarray,
    lam_dt: np.ndarray | None,
    V: np.ndarray | None,
) -> np.ndarray:
    """States ``x[0..nt-1]`` of ``x[k+1] = Ad x[k] + B0 u[k] + B1 u[k+1]``.

    In modal coordinates ``z = V^-1 x`` the recursion is one first-order filter
    per mode; the input matrices are transformed (``V^-1 B``, n x m) rather than
    the whole input history.
    """
    n = Ad.shape[0]
    nt = U.shape[1]
    X = np.empty((n, nt))
    X[:, 0] = x0
    if nt == 1:
        return X
    if V is not None and lam_dt is not None:
        import scipy.signal

        mu = np.exp(lam_dt)
        W = np.linalg.solve(V, np.hstack([B0, B1, x0[:, None]]).astype(complex))
        m = B0.shape[1]
        G = W[:, :m] @ U[:, :-1] + W[:, m : 2 * m] @ U[:, 1:]
        z0 = W[:, 2 * m]
        Z = np.empty((n, nt - 1), dtype=complex)
        for i in range(n):
            Z[i], _ = scipy.signal.lfilter([1.0], [1.0, -mu[i]], G[i], zi=[mu[i] * z0[i]])
        X[:, 1:] = np.real(V @ Z)
        return X
    F = B0 @ U[:, :-1] + B1 @ U[:, 1:]
    for k in range(nt - 1):
        X[:, k + 1] = Ad @ X[:, k] + F[:, k]
    return X


def _input_array(u: Any, t: np.ndarray, m: int) -> np.ndarray:
    if callable(u):
        u = u(t)
    U = finite_array(u, "U", " (the input samples)")
    if U.ndim == 0:
        return np.full((m, t.size), float(U))
    if U.ndim == 1:
        if m == 1 and U.size == t.size:
            return U[None, :]
        if U.size == m:
            return np.repeat(U[:, None], t.size, axis=1)
        raise ValueError(f"input of shape {U.shape} does not fit {m} inputs x {t.size} times")
    if U.shape == (m, t.size):
        return U
    if U.shape == (t.size, m):
        return U.T
    raise ValueError(f"input of shape {U.shape} does not fit {m} inputs x {t.size} times")


def _uniform_dt(t: np.ndarray) -> float:
    if t.ndim != 1 or t.size < 1:
        raise ValueError("t must be a 1-D array of times")
    if t.size == 1:
        return 0.0
    dt = (t[-1] - t[0]) / (t.size - 1)
    if dt <= 0 or not np.allclose(np.diff(t), dt):
        raise ValueError("t must be uniformly spaced and increasing")
    return float(dt)


def _simulate_lin(
    lin: LinearSystem,
    t: np.ndarray,
    U: np.ndarray,
    x0: np.ndarray,
    method: str,
    algorithm: str,
) -> tuple[np.ndarray, np.ndarray]:
    n = lin.A.shape[0]
    dt = _uniform_dt(t)
    if n == 0:
        return np.zeros((0, t.size)), lin.D @ U
    if t.size == 1:
        X = x0[:, None].astype(float)
        return X, lin.C @ X + lin.D @ U
    Ad, B0, B1 = discretize(lin.A, lin.B, dt, method)
    V = lam_dt = None
    if algorithm not in ("auto", "modal", "direct"):
        raise ValueError("algorithm must be 'auto', 'modal' or 'direct'")
    if algorithm in ("auto", "modal"):
        lam, Vm = np.linalg.eig(lin.A)
        if algorithm == "modal" or np.linalg.cond(Vm) <= _MODAL_COND_MAX:
            V, lam_dt = Vm, lam * dt
    X = _recursion(Ad, B0, B1, U, x0, lam_dt, V)
    return X, lin.C @ X + lin.D @ U


def simulate(
    sys_or_compiled: Any,
    t: Any,
    U: Any = 0.0,
    x0: Any = None,
    /,
    *,
    inputs: Sequence[str | int] | None = None,
    method: str = "foh",
    algorithm: str = "auto",
    feedback: Callable | None = None,
    feedback_inputs: Sequence[str] | None = None,
    rtol: float = 1e-6,
    atol: float = 1e-9,
    params: Mapping[str, Any] | None = None,
    **kwargs: Any,
) -> control.TimeResponseData:
    """Forced response on a uniform time grid (exact for the chosen input hold), or with a
    state-dependent input ``feedback`` solved to a tolerance.

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    t : array_like, shape (nt,)
        Uniformly spaced times [s].
    U : array_like or callable
        Input samples, shape ``(nu, nt)`` (or ``(nt,)`` for one input, a scalar or an
        ``(nu,)`` constant), or a callable ``U(t) -> such an array``.  Units of the model's
        inputs.  Positional only (with ``t``, ``x0``), so that a model parameter named
        ``u`` (the forward speed) can be passed as a keyword.
    x0 : array_like, optional
        Initial state (default zero).
    inputs : list of str or int, optional
        The inputs that ``U`` feeds (in that order); the others are zero.  Default: all.
    method : {"foh", "zoh"}
        Input hold between samples: ``"foh"`` (linear interpolation, matches
        :func:`control.forced_response`) or ``"zoh"`` (piecewise constant).
    algorithm : {"auto", "modal", "direct"}
        Recursion in modal coordinates (fast, for well diagonalisable ``A``) or direct loop.
    feedback : callable ``f(t, x, y)``, optional
        Forces on named inputs that depend on the time [s], states and outputs:
        returns ``{input name: value}`` (or, with ``feedback_inputs`` or an attribute
        ``f.inputs``, an array in that order), added to ``U``.  The response is then
        integrated by adaptive Dormand-Prince steps to ``rtol``/``atol`` (see
        :mod:`symeom.analysis.feedback`; with a linear ``f`` it equals the closed-loop
        linear simulation); ``algorithm`` is not used.  Stall of wings:
        :func:`symeom.analysis.stall_feedback`.
    feedback_inputs : list of str, optional
        The inputs ``feedback`` returns values for, in order.
    rtol, atol : float
        Relative and absolute (state units) tolerances of the feedback integration.
    params : mapping, optional
        Scalar parameter values of a compiled model.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    control.TimeResponseData
        With the model's output, state and input labels; ``u`` holds all inputs
        (with ``feedback``: the prescribed plus the feedback values).

    Examples
    --------
    Step of ``x' = -x + u`` (exact with either hold, the input is constant):

    >>> import control
    >>> sys = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]])
    >>> t = np.linspace(0.0, 1.0, 11)
    >>> res = simulate(sys, t, np.ones_like(t))
    >>> bool(np.isclose(res.outputs[-1], 1 - np.exp(-1.0)))
    True
    """
    params = model_parameters(simulate, sys_or_compiled, params, kwargs, locals())
    lin = as_linear_system(sys_or_compiled, params=params)
    lin.require_unbatched("simulate")
    t = finite_array(t, "t", " [s]").ravel()
    m = lin.B.shape[1]
    iu = resolve_indices(inputs, lin.inputs, "input")
    Usel = _input_array(U, t, len(iu))
    U = np.zeros((m, t.size))
    U[iu, :] = Usel
    n = lin.A.shape[0]
    x0a = np.zeros(n) if x0 is None else finite_array(x0, "x0", " (the initial state)").ravel()
    if x0a.size != n:
        raise ValueError(f"x0 has {x0a.size} entries, the system has {n} states")
    if feedback is not None:
        from .feedback import simulate_with_feedback

        _uniform_dt(t)
        X, Y, U = simulate_with_feedback(lin, t, U, x0a, feedback, feedback_inputs, method,
                                         rtol, atol)
    else:
        X, Y = _simulate_lin(lin, t, U, x0a, method, algorithm)
    import control

    return control.TimeResponseData(
        t,
        Y,
        X,
        U,
        issiso=(m == 1 and lin.C.shape[0] == 1),
        output_labels=lin.outputs,
        state_labels=lin.states,
        input_labels=lin.inputs,
        sysname=lin.name or None,
        params=dict(params) or None,
        plot_inputs=True,
    )


def _traces(
    sys_or_compiled: Any,
    t: Any,
    input: str | int | Sequence[str | int] | None,
    kind: str,
    params: dict[str, Any],
) -> control.TimeResponseData:
    lin = as_linear_system(sys_or_compiled, params=params)
    lin.require_unbatched(kind)
    t = finite_array(t, "t", " [s]").ravel()
    _uniform_dt(t)
    iu = resolve_indices(input, lin.inputs, "input")
    n, m, p = lin.A.shape[0], lin.B.shape[1], lin.C.shape[0]
    Y = np.empty((p, len(iu), t.size))
    X = np.empty((n, len(iu), t.size))
    U = np.zeros((m, len(iu), t.size))
    for k, j in enumerate(iu):
        if kind == "impulse":
            Uj = np.zeros((m, t.size))
            Xk, Yk = _simulate_lin(lin, t, Uj, lin.B[:, j].astype(float), "zoh", "auto")
        else:
            Uj = np.zeros((m, t.size))
            Uj[j] = 1.0
            Xk, Yk = _simulate_lin(lin, t, Uj, np.zeros(n), "zoh", "auto")
        Y[:, k], X[:, k], U[:, k] = Yk, Xk, Uj
    import control

    return control.TimeResponseData(
        t,
        Y,
        X,
        U,
        issiso=(len(iu) == 1 and p == 1),
        output_labels=lin.outputs,
        state_labels=lin.states,
        input_labels=lin.inputs,
        trace_labels=[f"From {lin.inputs[j]}" for j in iu],
        trace_types=[kind] * len(iu),
        multi_trace=True,
        sysname=lin.name or None,
        params=dict(params) or None,
        plot_inputs=False,
    )


def impulse(
    sys_or_compiled: Any,
    t: Any,
    input: str | int | Sequence[str | int] | None = None,
    *, params: Mapping[str, Any] | None = None, **kwargs: Any,
) -> control.TimeResponseData:
    """Unit impulse response ``y(t) = C e^{At} B_j`` for each chosen input ``j``.

    The direct term ``D δ(t)`` is omitted (as in EoM and :func:`control.impulse_response`).

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    t : array_like
        Uniform times [s] starting at 0.
    input : str, int or list, optional
        Inputs to excite (one trace each, default all).
    params : mapping, optional
        Scalar parameter values of a compiled model.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    control.TimeResponseData
        Multi-trace: ``y`` has shape ``(ny, ntraces, nt)`` [output unit per input unit
        per second]; ``outputs`` is squeezed for SISO systems, as in python-control.

    Examples
    --------
    >>> import control
    >>> res = impulse(control.ss([[-2.0]], [[1.0]], [[3.0]], [[0.0]]), [0.0, 0.5])
    >>> bool(np.allclose(res.y[0, 0], 3 * np.exp(-2 * np.array([0.0, 0.5]))))
    True
    """
    params = model_parameters(impulse, sys_or_compiled, params, kwargs, locals())
    return _traces(sys_or_compiled, t, input, "impulse", params)


def step(
    sys_or_compiled: Any,
    t: Any,
    input: str | int | Sequence[str | int] | None = None,
    *, params: Mapping[str, Any] | None = None, **kwargs: Any,
) -> control.TimeResponseData:
    """Unit step response (zero initial state) for each chosen input.

    Parameters
    ----------
    sys_or_compiled : control.StateSpace or compiled model
    t : array_like
        Uniform times [s] starting at 0.
    input : str, int or list, optional
        Inputs stepped (one trace each, default all).
    params : mapping, optional
        Scalar parameter values of a compiled model.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    control.TimeResponseData
        Multi-trace, ``y`` of shape ``(ny, ntraces, nt)`` (``outputs`` squeezed for SISO,
        as in python-control).

    Examples
    --------
    >>> import control
    >>> res = step(control.ss([[-2.0]], [[1.0]], [[2.0]], [[0.0]]), np.linspace(0, 10, 101))
    >>> round(float(res.y[0, 0, -1]), 6)
    1.0
    """
    params = model_parameters(step, sys_or_compiled, params, kwargs, locals())
    return _traces(sys_or_compiled, t, input, "step", params)


def delayed_input(
    signal: Any | Callable[[np.ndarray], np.ndarray],
    t: Any,
    delay_s: float,
    fill: float = 0.0,
) -> np.ndarray:
    """The signal delayed by ``delay_s``: ``s(t - delay)`` (``fill`` before it starts).

    Use it for the rear wheel: rear input = front input delayed by ``wheelbase / u``.
    With a road profile function ``z(x)`` it is simply ``z(u t - wheelbase)`` (see
    :func:`symeom.analysis.road.road_inputs`).

    Parameters
    ----------
    signal : array_like, shape (nt,) or (k, nt), or callable ``s(t)``
        Samples on ``t`` (delayed by linear interpolation) or a function of time
        (evaluated exactly at ``t - delay``).
    t : array_like, shape (nt,)
        Times [s].
    delay_s : float
        Delay [s], ``>= 0``.
    fill : float
        Value for ``t - delay < t[0]``.

    Returns
    -------
    ndarray, same shape as the samples

    Examples
    --------
    >>> t = np.arange(5.0)
    >>> delayed_input(t**2, t, 2.0)
    array([0., 0., 0., 1., 4.])
    """
    t = np.asarray(t, dtype=float).ravel()
    if delay_s < 0:
        raise ValueError("delay_s must be non-negative")
    td = t - delay_s
    if callable(signal):
        out = np.asarray(signal(td), dtype=float)
        return np.where(td < t[0], fill, out)
    s = np.asarray(signal, dtype=float)
    if s.shape[-1] != t.size:
        raise ValueError("signal samples must have the length of t along the last axis")
    flat = s.reshape(-1, t.size)
    out = np.vstack([np.interp(td, t, row, left=fill) for row in flat])
    return out.reshape(s.shape)
