"""The yaw-plane model with steer compliance and roll steer, by hand (virtual work).

Coordinates ``q = (y, psi, phi, gamma_f, gamma_r)`` (``phi`` and the ``gamma`` only
where the model has them): the lateral displacement of the chassis' point at the
origin (on the roll axis, on the ground), the heading, the roll about x and each
wheel's compliance steer on its carrier; the chassis moves forward at ``u``.

* The chassis' mass centre is ``h`` above the origin: its lateral displacement is
  ``y - h phi`` (no roll inertia, yaw inertia ``Iz``).
* A roll-steer hinge at ``x_s`` (the trail point) tilted by ``e`` from x, with the
  axle kept upright by the ground, turns the axle by ``eps phi`` relative to the
  chassis, ``eps = -tan(ef)`` at the front and ``tan(er)`` at the rear (the axle's
  rotation ``theta n`` about the hinge axis ``n`` cancels the chassis' roll:
  ``theta n_x = -phi``; its yaw part is ``theta n_z``); a point of the axle ``d``
  ahead of the hinge then moves sideways by ``eps phi d``.
* A compliance hinge at ``x_h`` (``l`` ahead of the axle) lets the wheel turn by
  ``gamma`` on the axle; the lateral spring ``k`` at the axle is stretched by
  ``-l gamma``: the stiffness ``k l^2`` on ``gamma``.

So a wheel point at ``x`` is at ``y + x psi + (x - x_s) eps phi + (x - x_h) gamma``
and the wheel's heading is ``psi + eps phi + gamma``.  The tyre at the trail point
``x_t`` pushes with ``F = -(C / u) (y_t' - u heading)`` plus, at the front, the
steer input ``-C (pi / 180) delta`` (the file's actuator pushes towards -y), so with
``J = dy_t/dq`` and ``H = d heading/dq``: ``C += (C / u) J J^T``, ``K -= C J H^T``,
``F = -(C pi / 180) J``.  The roll stiffness is ``1 / k_phi``.  Wheel masses sit at
the axles.  The roots are the finite generalized eigenvalues (massless
coordinates have first-order dynamics or none).

Steady state: a tyre on a compliant wheel steers out of its force by
``-(l + pt) F / (k l^2)``, so the axle acts with ``C_e = C / (1 + C (l + pt) / (k
l^2))``; the roll ``phi = k_phi a_y`` (the roll moment of ``m a_y`` at ``h = 1/m``)
steers the axles by ``eps phi``; the understeer gradient is
``K = (m / L)(b / C_fe - a / C_re) + (tan ef + tan er) k_phi`` [rad per m/s^2] (the
rear steering into the turn, the front out of it, both understeer), the yaw-rate
gain ``u / (L + K u^2)``.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg


def hand_matrices(v: dict, flex: bool, roll: bool, front_mass_at_axle: bool = True):
    """``M, C, K, F`` of the hand model at the parameter values ``v`` (the sample's names:
    ``m``/``ms``, ``Iz``/``Izs``)."""
    m = v.get("ms", v.get("m"))
    Iz = v.get("Izs", v.get("Iz"))
    a, b, u = v["a"], v["b"], v["u"]
    names = ["y", "psi"] + (["phi"] if roll else []) + (["gf", "gr"] if flex else [])
    n = len(names)
    ix = {k: i for i, k in enumerate(names)}

    def e(k):
        out = np.zeros(n)
        out[ix[k]] = 1.0
        return out

    h = 1 / m if roll else 0.0
    M = m * np.outer(e("y") - h * e("phi") if roll else e("y"), e("y") - h * e("phi")
                     if roll else e("y")) + Iz * np.outer(e("psi"), e("psi"))
    C, K, F = np.zeros((n, n)), np.zeros((n, n)), np.zeros(n)
    if roll:
        K += np.outer(e("phi"), e("phi")) / v["k_phi"]
    for front in (True, False):
        x0 = a if front else -b
        xt = a - v["ptf"] if front else -b - v["ptr"]
        c = v["cf"] if front else v["cr"]
        eps = (-np.tan(v["ef"]) if front else np.tan(v["er"])) if roll else 0.0
        xs = xt  # the roll-steer hinge is at the trail point

        def lateral(x, front=front, x0=x0, eps=eps, xs=xs):
            J = e("y") + x * e("psi")
            if roll:
                J = J + (x - xs) * eps * e("phi")
            if flex:
                lever = v["lf"] if front else v["lr"]
                J = J + (x - (x0 + lever)) * e("gf" if front else "gr")
            return J

        heading = e("psi") + (eps * e("phi") if roll else 0) + (
            e("gf" if front else "gr") if flex else 0)
        J = lateral(xt)
        C += (c / u) * np.outer(J, J)
        K -= c * np.outer(J, heading)
        if front:
            F -= c * np.pi / 180 * J
        if flex:
            lever, k = (v["lf"], v["kf"]) if front else (v["lr"], v["kr"])
            g = e("gf" if front else "gr")
            K += k * lever**2 * np.outer(g, g)
            mu = v["muf"] if front else v["mur"]
            Jw = lateral(x0)
            M += mu * np.outer(Jw, Jw)
    return M, C, K, F


def descriptor_roots(M, C, K):
    """Finite roots of ``det(M s^2 + C s + K) = 0`` (``M`` may be singular)."""
    n = M.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-K, -C]])
    B = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), M]])
    s = scipy.linalg.eig(A, B, right=False)
    return s[np.isfinite(s) & (np.abs(s) < 1e12)]


def understeer_gradient(v: dict, flex: bool, roll: bool) -> float:
    """``K`` [rad per m/s^2] (see the module docstring)."""
    m = v.get("ms", v.get("m"))
    L = v["a"] + v["b"]
    cf, cr = v["cf"], v["cr"]
    if flex:
        cf = cf / (1 + cf * (v["lf"] + v["ptf"]) / (v["kf"] * v["lf"] ** 2))
        cr = cr / (1 + cr * (v["lr"] + v["ptr"]) / (v["kr"] * v["lr"] ** 2))
    K = m / L * (v["b"] / cf - v["a"] / cr)
    if roll:
        K += (np.tan(v["ef"]) + np.tan(v["er"])) * v["k_phi"]
    return K
