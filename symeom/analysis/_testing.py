"""Small fake *compiled models* with the interface the analysis toolkit expects.

They are used by the tests and examples of :mod:`symeom.analysis` and document the
interface: attributes ``states``, ``inputs``, ``outputs`` (lists of str), ``parameters``
(:class:`~symeom.parameters.Parameter` records) and methods ``state_space(**params)``
(a :class:`~symeom.state_space.LabelledStateSpace`),
``ss(**params)`` and ``eigenvalues(**params)`` that broadcast over array parameters.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..parameters import Parameter
from ..state_space import LabelledStateSpace

__all__ = ["FakeBouncePitch", "FakeFlutter", "FakeOscillator", "Parameter"]


class _FakeModel:
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    parameters: list[Parameter]
    name = "fake"

    def _values(self, params: dict[str, Any]) -> dict[str, np.ndarray]:
        known = {p.name for p in self.parameters}
        unknown = set(params) - known
        if unknown:
            raise TypeError(f"unknown parameters {sorted(unknown)}; known: {sorted(known)}")
        vals = [np.asarray(params.get(p.name, p.default), dtype=float) for p in self.parameters]
        wide = np.broadcast_arrays(*vals)
        return {p.name: v for p, v in zip(self.parameters, wide, strict=True)}

    def state_space(self, **params: Any) -> LabelledStateSpace:  # pragma: no cover - abstract
        raise NotImplementedError

    def ss(self, **params: Any) -> Any:
        import control

        A, B, C, D = self.state_space(**params)
        if A.ndim != 2:
            raise ValueError("ss() needs scalar parameters")
        return control.ss(
            A, B, C, D, states=self.states, inputs=self.inputs, outputs=self.outputs, name=self.name
        )

    def eigenvalues(self, **params: Any) -> np.ndarray:
        return np.linalg.eigvals(self.state_space(**params)[0])


class FakeOscillator(_FakeModel):
    """Single-DOF oscillator ``m x'' + c x' + k x = k u``.

    States ``x, x_dot``; input ``u`` [m] (base-spring displacement); outputs ``x`` [m],
    ``x_dot`` [m/s], ``x_ddot`` [m/s^2] (the last with feed-through ``D = k/m``).
    """

    states = ["x", "x_dot"]
    inputs = ["u"]
    outputs = ["x", "x_dot", "x_ddot"]
    parameters = [
        Parameter("m", 1.0, "kg"),
        Parameter("c", 0.4, "N s/m"),
        Parameter("k", 4.0, "N/m"),
    ]
    name = "oscillator"

    def state_space(self, **params: Any) -> LabelledStateSpace:
        v = self._values(params)
        m, c, k = v["m"], v["c"], v["k"]
        S = m.shape
        A = np.zeros(S + (2, 2))
        A[..., 0, 1] = 1.0
        A[..., 1, 0] = -k / m
        A[..., 1, 1] = -c / m
        B = np.zeros(S + (2, 1))
        B[..., 1, 0] = k / m
        C = np.zeros(S + (3, 2))
        C[..., 0, 0] = 1.0
        C[..., 1, 1] = 1.0
        C[..., 2, :] = A[..., 1, :]
        D = np.zeros(S + (3, 1))
        D[..., 2, 0] = k / m
        return LabelledStateSpace.of_model(self, (A, B, C, D))


class FakeBouncePitch(_FakeModel):
    """Bounce-pitch toy "half car" (no unsprung masses) on two road inputs.

    Front/rear body points are at heights ``z + a θ`` and ``z - b θ`` (``θ`` positive
    front up); springs ``kf, kr`` to the road ``zf, zr``; dampers
    ``cf, cr`` act on the absolute body-point velocities (so no input derivative).
    States ``z, theta, z_dot, theta_dot``; inputs ``zf, zr`` [m]; outputs ``z`` [m],
    ``theta`` [rad].  With ``a = b, kf = kr, cf = cr`` bounce and pitch decouple.  The
    speed ``u`` is a (dummy) parameter so that speed-dependent code paths can be run.
    """

    states = ["z", "theta", "z_dot", "theta_dot"]
    inputs = ["zf", "zr"]
    outputs = ["z", "theta"]
    parameters = [
        Parameter("m", 1000.0, "kg"),
        Parameter("I", 1500.0, "kg m^2"),
        Parameter("a", 1.25, "m"),
        Parameter("b", 1.25, "m"),
        Parameter("kf", 2.0e4, "N/m"),
        Parameter("kr", 2.0e4, "N/m"),
        Parameter("cf", 1.5e3, "N s/m"),
        Parameter("cr", 1.5e3, "N s/m"),
        Parameter("u", 20.0, "m/s"),
    ]
    name = "bounce_pitch"

    def state_space(self, **params: Any) -> LabelledStateSpace:
        v = self._values(params)
        m, I, a, b = v["m"], v["I"], v["a"], v["b"]
        kf, kr, cf, cr = v["kf"], v["kr"], v["cf"], v["cr"]
        S = m.shape
        K = np.zeros(S + (2, 2))
        K[..., 0, 0] = kf + kr
        K[..., 0, 1] = a * kf - b * kr
        K[..., 1, 0] = a * kf - b * kr
        K[..., 1, 1] = a**2 * kf + b**2 * kr
        Cd = np.zeros(S + (2, 2))
        Cd[..., 0, 0] = cf + cr
        Cd[..., 0, 1] = a * cf - b * cr
        Cd[..., 1, 0] = a * cf - b * cr
        Cd[..., 1, 1] = a**2 * cf + b**2 * cr
        Minv = np.zeros(S + (2, 2))
        Minv[..., 0, 0] = 1.0 / m
        Minv[..., 1, 1] = 1.0 / I
        F = np.zeros(S + (2, 2))  # generalized forces per unit road input
        F[..., 0, 0] = kf
        F[..., 0, 1] = kr
        F[..., 1, 0] = a * kf
        F[..., 1, 1] = -b * kr
        A = np.zeros(S + (4, 4))
        A[..., 0:2, 2:4] = np.eye(2)
        A[..., 2:4, 0:2] = -Minv @ K
        A[..., 2:4, 2:4] = -Minv @ Cd
        B = np.zeros(S + (4, 2))
        B[..., 2:4, :] = Minv @ F
        C = np.zeros(S + (2, 4))
        C[..., 0, 0] = 1.0
        C[..., 1, 1] = 1.0
        D = np.zeros(S + (2, 2))
        return LabelledStateSpace.of_model(self, (A, B, C, D))


class FakeFlutter(_FakeModel):
    """``x'' + (c - d u) x' + (k - e u^2) x = f``: flutter at ``u = c/d``, divergence at
    ``u = sqrt(k/e)``.  States ``x, x_dot``; input ``f``; output ``x``.
    """

    states = ["x", "x_dot"]
    inputs = ["f"]
    outputs = ["x"]
    parameters = [
        Parameter("k", 100.0, "N/m"),
        Parameter("c", 2.0, "N s/m"),
        Parameter("d", 0.05, "N s^2/m^2"),
        Parameter("e", 0.0, "N s^2/m^3"),
        Parameter("u", 10.0, "m/s"),
    ]
    name = "flutter"

    def state_space(self, **params: Any) -> LabelledStateSpace:
        v = self._values(params)
        k, c, d, e, u = v["k"], v["c"], v["d"], v["e"], v["u"]
        S = k.shape
        A = np.zeros(S + (2, 2))
        A[..., 0, 1] = 1.0
        A[..., 1, 0] = -(k - e * u**2)
        A[..., 1, 1] = -(c - d * u)
        B = np.zeros(S + (2, 1))
        B[..., 1, 0] = 1.0
        C = np.zeros(S + (1, 2))
        C[..., 0, 0] = 1.0
        D = np.zeros(S + (1, 1))
        return LabelledStateSpace.of_model(self, (A, B, C, D))
