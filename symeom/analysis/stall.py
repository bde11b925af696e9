"""Stall of wings in time simulation: the nonlinear lift curve as a feedback force.

A wing with a :class:`~symeom.items.airfoil.LiftCurve` has an input
``<wing>_stall_lift`` (a force along its z axis) and an output ``<wing>_alpha``
(its angle-of-attack perturbation).  The linear model already carries the
linear lift ``q S CL_alpha alpha'``; the feedback adds the difference::

    f = q S (CL(alpha0 + alpha') - CL_alpha (alpha0 + alpha' - alpha_L0))

which is zero while ``|alpha0 + alpha'| <= stall``, so with a linear lift curve the
simulation is the linear one.  The correction is quasi-static (applied without
the lift lag of an unsteady wing; dynamic stall is not modelled) and acts at
the wing point, along the wing's z axis (the lift direction for small angles).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import sympy as sp

from ..errors import ModelError
from ..items.wing import Wing
from ..parameters import signal_name
from ._core import model_parameters

__all__ = ["StallFeedback", "stall_feedback", "time_beyond_stall"]


class StallFeedback:
    """``f(t, x, y)`` for :func:`~symeom.analysis.simulate`: stall lift of the wings.

    Attributes
    ----------
    inputs : list of str
        ``<wing>_stall_lift`` of each wing (the order of the returned array).
    alpha_outputs : list of str
        ``<wing>_alpha`` of each wing.
    wings : list of str
    alpha0, dynamic_area, cl_alpha : ndarray
        Per wing: reference angle [rad], ``q S`` [N], linear slope [1/rad].
    """

    def __init__(self, wings: list[Any], model_outputs: list[str], alpha0: Any, qS: Any,
                 cl_alpha: Any, curves: list[Any]) -> None:
        self.wings = [w.name for w in wings]
        self.inputs = [f"{signal_name(w.name)}_stall_lift" for w in wings]
        self.alpha_outputs = [f"{signal_name(w.name)}_alpha" for w in wings]
        missing = [n for n in self.alpha_outputs if n not in model_outputs]
        if missing:
            raise ModelError(None, f"the model has no output(s) {', '.join(missing)}: keep the "
                                   "wings' alpha outputs when choosing a subsystem")
        self._rows = [list(model_outputs).index(n) for n in self.alpha_outputs]
        self.alpha0 = np.asarray(alpha0, dtype=float)
        self.dynamic_area = np.asarray(qS, dtype=float)
        self.cl_alpha = np.asarray(cl_alpha, dtype=float)
        self.curves = list(curves)
        self._stall = [c.stall for c in self.curves]
        self._width = [math.radians(c.stall_width_deg) for c in self.curves]
        self._a0, self._qS, self._cla = (list(map(float, v)) for v in
                                         (self.alpha0, self.dynamic_area, self.cl_alpha))

    def angles(self, y: np.ndarray) -> np.ndarray:
        """Total angles of attack ``alpha0 + alpha'`` [rad] from outputs ``y`` (rows: outputs,
        any trailing shape)."""
        y = np.asarray(y, dtype=float)
        return self.alpha0.reshape((-1,) + (1,) * (y.ndim - 1)) + y[self._rows]

    def __call__(self, t: float, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        out = np.zeros(len(self.inputs))
        for i, r in enumerate(self._rows):
            a = self._a0[i] + float(y[r])
            stall = self._stall[i]
            if -stall <= a <= stall:  # the linear range: nothing to add (the fast path)
                continue
            c, cla = self.curves[i], self._cla[i]
            law = c.post_stall
            if law == "flat_plate":
                cl = c.cn_max * math.sin(a) * math.cos(a)
                width = self._width[i]
                if width > 0:
                    ratio = min(1.0, float(abs(a) - stall) / width)
                    blend = ratio * ratio * (3 - 2 * ratio)
                    cl = (1 - blend) * cla * (a - c.alpha_zero_lift) + blend * cl
            elif law == "saturate":
                cl = cla * (math.copysign(stall, a) - c.alpha_zero_lift)
            else:
                cl = float(c.cl(a, cla))
            out[i] = self._qS[i] * (cl - cla * (a - c.alpha_zero_lift))
        return out


    def batch(self, t: np.ndarray, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
        """The forces at many samples at once (rows of ``X``, ``Y``): shape (nt, nwings)."""
        Y = np.asarray(Y, dtype=float)
        out = np.zeros((Y.shape[0], len(self.inputs)))
        for i, r in enumerate(self._rows):
            a = self._a0[i] + Y[:, r]
            beyond = np.abs(a) > self._stall[i]
            if not beyond.any():
                continue
            c, cla = self.curves[i], self._cla[i]
            ab = a[beyond]
            out[beyond, i] = self._qS[i] * (c.cl(ab, cla) - cla * (ab - c.alpha_zero_lift))
        return out


def _value(expr: Any, values: dict) -> float:
    v = sp.sympify(expr).xreplace(values)
    if v.free_symbols:
        names = ", ".join(sorted(s.name for s in v.free_symbols))
        raise ModelError(None, f"stall_feedback needs values for {names}")
    return float(v)


def stall_feedback(model: Any, *, system: Any = None, lift_curve: Any = None,
                   params: Mapping[str, Any] | None = None, **kwargs: Any) -> StallFeedback:
    """The stall feedback of the wings with a lift curve in a compiled model.

    Parameters
    ----------
    model : compiled model (or anything with ``outputs``)
        The model that is simulated (its outputs must include ``<wing>_alpha``).
    system : System, optional
        Default: ``model.equations.system``.
    lift_curve : LiftCurve, optional
        Use this curve for every wing instead of the wings' own (another post-stall
        law on the same model: the curve does not enter the linear equations).
    params : mapping, optional
        Parameter values (those of the model's symbols that the wings use, the
        speed say); the others take their defaults.
    **kwargs
        The same as keywords (as before ``params``); a model parameter named
        like an option of this function must go in ``params``.

    Returns
    -------
    StallFeedback
        Pass it as ``simulate(model, t, U, feedback=...)``.
    """
    params = model_parameters(stall_feedback, model, params, kwargs, locals())
    if system is None:
        eqs = getattr(model, "equations", None)
        system = getattr(eqs, "system", None)
        if system is None:
            raise ModelError(None, "stall_feedback needs the System (system=...): the model "
                                   "does not carry its equations")
    wings = [it for it in system.items if isinstance(it, Wing) and it.lift_curve is not None]
    if not wings:
        raise ModelError(None, f"{system.name} has no wing with a lift_curve")
    values = {p.symbol: p.default for p in system.parameters}
    by_name = {p.symbol.name: p.symbol for p in system.parameters}
    for k, v in params.items():
        if k in by_name:
            values[by_name[k]] = v
    bodies = {b.name: b for b in system.bodies}
    a0, qS, cla = [], [], []
    for w in wings:
        U = w.speed(bodies[w.body])
        curve = lift_curve or w.lift_curve
        assert curve is not None  # the wings were chosen by their lift curves
        a0.append(curve.alpha0)
        qS.append(_value(w.rho * U**2 / 2 * w.area, values))
        cla.append(-_value(w.derivatives["CZw"], values))
    curves = [lift_curve or w.lift_curve for w in wings]
    return StallFeedback(wings, model.outputs, a0, qS, cla, curves)


def time_beyond_stall(feedback: StallFeedback, y: np.ndarray) -> np.ndarray:
    """Fraction of the samples in which each wing is beyond its stall angle."""
    a = feedback.angles(y)
    stall = np.array(feedback._stall).reshape((-1,) + (1,) * (a.ndim - 1))
    return np.mean(np.abs(a) > stall, axis=tuple(range(1, a.ndim)))

