"""Time simulation of a linear model with a state-dependent input (nonlinear feedback).

EoM's ``ltisim`` takes an input that depends on the state; this is how nonlinear
forces (stall, an engine map, a driver) go onto a linear model.  Here::

    x' = A x + B (u(t) + f(t, x, y)),     y = C x + D (u(t) + f)

with ``u(t)`` the prescribed samples held as in :func:`~symeom.analysis.simulate`
(linear or constant between samples) and ``f`` the feedback forces on named
inputs.  The ODE is solved by the embedded Runge-Kutta pair of Dormand and
Prince (order 5 with a 4th-order error estimate, the method of MATLAB's ode45
and SciPy's RK45) with adaptive steps to the stated relative and absolute
tolerances (error per step ``||e / (atol + rtol |x|)||_rms <= 1``); the steps
end at every sample so that the kinks of the held input never fall inside one.
Where the feedback is exactly zero at both ends of a sample interval (a stall
force in the linear range of the lift curve) the interval is taken as linear
and stepped exactly by the matrix exponential (as :func:`simulate` does without
feedback); a feedback that switches on and off again within one sample interval
is not seen.
A feedthrough from the feedback inputs to the outputs (``D`` non-zero there) makes
``y`` depend on ``f``: that algebraic loop is solved by fixed-point iteration to the
same relative tolerance.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from ..errors import FeedbackError
from ._core import LinearSystem
from .discrete import discretize

__all__ = ["simulate_with_feedback"]

def _feedback_inputs(f: Callable, names: Sequence[str] | None, lin: LinearSystem, t0: float,
                     x0: np.ndarray, y0: np.ndarray) -> tuple[list[str], bool]:
    """The inputs ``f`` drives and whether it returns a mapping (by name) or an array."""
    if names is None:
        names = getattr(f, "inputs", None)
    if names is not None:
        return list(names), False
    out = f(t0, x0, y0)
    if not isinstance(out, Mapping):
        raise FeedbackError(
            "feedback", "it must return a dict {input name: force} (or pass "
                            "feedback_inputs= and return an array in that order); got "
                            f"{type(out).__name__}")
    return list(out), True


def simulate_with_feedback(lin: LinearSystem, t: np.ndarray, U: np.ndarray, x0: np.ndarray,
                           feedback: Callable, feedback_inputs: Sequence[str] | None = None,
                           method: str = "foh", rtol: float = 1e-6, atol: float = 1e-9,
                           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """States, outputs and total inputs of the model under feedback (module docstring).

    Parameters
    ----------
    lin : LinearSystem
    t : ndarray, shape (nt,)
        Uniform times [s].
    U : ndarray, shape (nu, nt)
        Prescribed inputs (all of the model's inputs).
    x0 : ndarray, shape (n,)
    feedback : callable ``f(t, x, y)``
        Returns ``{input name: value}`` (input units, forces in N) or, with
        ``feedback_inputs`` (or an attribute ``f.inputs``), an array in that order.
        ``x`` are the states, ``y`` the outputs (with the feedback's own feedthrough).
        An optional method ``f.batch(t, X, Y)`` (samples along the first axis, the
        same values as ``f`` row by row) lets stretches where ``f`` is zero be checked
        a chunk at a time (:class:`~symeom.analysis.stall.StallFeedback` has one).
    rtol, atol : float
        Tolerances of the integration (and of the fixed-point loop, ``rtol``).

    Returns
    -------
    X, Y, Utot : ndarray
        ``(n, nt)``, ``(ny, nt)``, ``(nu, nt)`` (prescribed plus feedback inputs).
    """
    if method not in ("foh", "zoh"):
        raise ValueError("method must be 'zoh' or 'foh'")
    A, B, C, D = (np.asarray(m, dtype=float) for m in (lin.A, lin.B, lin.C, lin.D))
    nt = t.size
    y0 = C @ x0 + D @ U[:, 0]
    names, by_name = _feedback_inputs(feedback, feedback_inputs, lin, float(t[0]), x0, y0)
    unknown = [n for n in names if n not in lin.inputs]
    if unknown:
        raise FeedbackError(
            "feedback", f"feedback drives unknown input(s) {', '.join(unknown)}; the "
                            f"model's inputs: {', '.join(lin.inputs)}")
    idx = [lin.inputs.index(n) for n in names]
    Bf, Df = B[:, idx], D[:, idx]
    loop = bool(np.any(Df != 0))
    BU, DU = B @ U, D @ U

    def force(tt: float, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        out = feedback(tt, x, y)
        if by_name:
            try:
                return np.array([float(out[n]) for n in names])
            except (KeyError, TypeError) as err:
                raise FeedbackError(
            "feedback", f"feedback at t = {tt:.6g} s did not return every "
                                    f"input of {names}: {err}") from None
        arr = out if isinstance(out, np.ndarray) else np.asarray(out, dtype=float)
        if arr.shape != (len(names),):
            raise FeedbackError(
            "feedback", f"feedback returned {arr.size} values for the "
                                f"{len(names)} inputs {names}")
        return arr

    def solve_loop(tt: float, x: np.ndarray, y_free: np.ndarray) -> np.ndarray:
        uf = force(tt, x, y_free)
        if not loop:
            return uf
        for _ in range(100):
            new = force(tt, x, y_free + Df @ uf)
            if np.max(np.abs(new - uf)) <= rtol * max(1.0, np.max(np.abs(new))):
                return new
            uf = new
        raise FeedbackError(
            "feedback", "the feedback's algebraic loop (input to output feedthrough) "
                            "did not converge by fixed-point iteration")

    X = np.empty((A.shape[0], nt))
    X[:, 0] = x0
    Uf = np.zeros((len(names), nt))
    foh = method == "foh"
    h = float(t[1] - t[0]) if nt > 1 else 0.0
    if nt > 1:
        Ad, B0, B1 = discretize(A, B, h, method)
        # row-wise (contiguous) per-sample terms of the exact linear step and the outputs
        step_lin = np.ascontiguousarray((B0 @ U[:, :-1] + B1 @ U[:, 1:]).T)
    BUt, DUt = np.ascontiguousarray(BU.T), np.ascontiguousarray(DU.T)
    n = A.shape[0]
    AC = np.vstack([A, C])
    direct = not (loop or by_name)
    k1 = None
    uf_k = solve_loop(float(t[0]), x0, C @ x0 + DUt[0])
    # f.batch(t, X, Y) (rows: samples) lets the linear stretches be checked a chunk at once
    batch = getattr(feedback, "batch", None) if direct else None
    chunk, k = 8, 0
    while k < nt - 1:
        if not np.any(uf_k):
            if batch is not None:
                m = min(chunk, nt - 1 - k)
                Xc = np.empty((m, n))
                xi = X[:, k]
                for j in range(m):
                    xi = Ad @ xi + step_lin[k + j]
                    Xc[j] = xi
                Fc = np.asarray(batch(t[k + 1 : k + 1 + m], Xc, Xc @ C.T + DUt[k + 1 : k + 1 + m]),
                                dtype=float)
                active = np.flatnonzero(np.any(Fc != 0, axis=1))
                good = m if active.size == 0 else int(active[0])
                X[:, k + 1 : k + 1 + good] = Xc[:good].T
                k += good
                k1 = None
                if good == m:
                    chunk = min(2 * chunk, 256)
                    continue
                chunk = 8
            else:
                x_lin = Ad @ X[:, k] + step_lin[k]
                uf_next = solve_loop(float(t[k + 1]), x_lin, C @ x_lin + DUt[k + 1])
                if not np.any(uf_next):
                    X[:, k + 1], uf_k, k1 = x_lin, uf_next, None
                    k += 1
                    continue
        ta, tb = float(t[k]), float(t[k + 1])
        bu0, dbu = BUt[k], (BUt[k + 1] - BUt[k]) if foh else 0.0 * BUt[k]
        du0, ddu = DUt[k], (DUt[k + 1] - DUt[k]) if foh else 0.0 * DUt[k]
        span = tb - ta

        def rhs(tt: float, x: np.ndarray, ta: float = ta, span: float = span,
                bu0: np.ndarray = bu0, dbu: np.ndarray = dbu, du0: np.ndarray = du0,
                ddu: np.ndarray = ddu) -> np.ndarray:
            th = (tt - ta) / span
            z = AC @ x
            y = z[n:] + du0 + th * ddu
            uf = feedback(tt, x, y) if direct else solve_loop(tt, x, y)
            return z[:n] + bu0 + th * dbu + Bf @ uf

        # a held-constant input jumps at the samples: no derivative to carry over
        X[:, k + 1], h, k1 = _dopri_interval(rhs, ta, tb, X[:, k], h, rtol, atol,
                                             k1 if foh else None)
        uf_k = solve_loop(tb, X[:, k + 1], C @ X[:, k + 1] + DUt[k + 1])
        k += 1
    Y0 = C @ X + DU
    if batch is not None:
        Uf = np.asarray(batch(t, X.T, Y0.T), dtype=float).T
    else:
        for k in range(nt):
            Uf[:, k] = solve_loop(float(t[k]), X[:, k], Y0[:, k])
    Utot = U.copy()
    Utot[idx, :] += Uf
    return X, C @ X + D @ Utot, Utot


# Dormand-Prince 5(4) tableau (rows of A padded to 6 stages)
_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0])
_A = np.zeros((6, 6))
for _i, _row in enumerate(((), (1 / 5,), (3 / 40, 9 / 40), (44 / 45, -56 / 15, 32 / 9),
                           (19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729),
                           (9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656))):
    _A[_i, : len(_row)] = _row
_B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
_E = np.array([71 / 57600, 0.0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])


def _dopri_interval(rhs: Callable[[float, np.ndarray], np.ndarray], ta: float, tb: float,
                    x: np.ndarray, h: float, rtol: float, atol: float,
                    k1: np.ndarray | None) -> Any:
    """Integrate from ``ta`` to ``tb`` with adaptive Dormand-Prince steps.

    Returns the state at ``tb``, the step to try next and the derivative there
    (the last stage, reused as the first of the next step: the pair is FSAL);
    ``k1`` must be the derivative at ``(ta, x)`` or None.
    """
    tt = ta
    if k1 is None:
        k1 = rhs(tt, x)
    h = min(h, tb - ta)
    K = np.empty((7, x.size))
    for _ in range(100000):
        if tb - tt <= 1e-14 * max(1.0, abs(tb)):
            return x, h, k1
        last = h >= tb - tt
        step = tb - tt if last else h
        K[0] = k1
        for i in range(1, 6):
            K[i] = rhs(tt + _C[i] * step, x + step * (_A[i, :i] @ K[:i]))
        xn = x + step * (_B @ K[:6])
        K[6] = rhs(tt + step, xn)
        scale = atol + rtol * np.maximum(np.abs(x), np.abs(xn))
        norm = float(np.sqrt(np.mean((step * (_E @ K) / scale) ** 2))) if x.size else 0.0
        if norm <= 1.0:
            tt, x, k1 = (tb if last else tt + step), xn, K[6].copy()
            grow = 5.0 if norm == 0 else min(5.0, 0.9 * norm ** -0.2)
            h = step * grow if not last else max(h, step * grow)
        else:
            h = step * max(0.2, 0.9 * norm ** -0.2)
    raise FeedbackError(
            "feedback", f"the integration did not reach t = {tb:.6g} s (step size collapsed "
                        f"near t = {tt:.6g} s)")
