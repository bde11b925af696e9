"""Checks shared by the EoM_samples tests (``test_eom_samples_*.py``).

Transfer functions straight from the derived matrices (an independent path to the
compiled state space), and the steady-state gains of models with rigid-body
modes (a free heading or lateral position: ``dc_gain`` refuses those, yet the
outputs that do not depend on them have a steady state).
"""

from __future__ import annotations

import numpy as np


def matrices(eqs, **values) -> dict[str, np.ndarray]:
    """The numeric matrices of ``eqs`` (symbolic parameters at their defaults, or ``values``)."""
    subs = {p.symbol: values.get(p.name, p.default) for p in eqs.parameters}
    out = {}
    for k in ("M", "C", "K", "F", "G", "R", "S", "Fq", "Cq", "Cv", "Ca", "D"):
        m = getattr(eqs, k)
        out[k] = np.array((m.subs(subs) if subs else m).evalf(), dtype=float).reshape(m.shape)
    return out


def transfer(eqs, s: complex, **values) -> np.ndarray:
    """``G(s)``, outputs by inputs, from the derived matrices of the structured form
    ``q' = R q + S v + Fq u``, ``M v' + C v + K q = F u + G u'``,
    ``y = Cq q + Cv v + Ca v' + D u`` (``Ca`` with ``v' = M^-1 (F u - C v - K q)``, as
    symeom and EoM): ``q = (s I - R)^-1 (S v + Fq u)`` and
    ``(M s + C + K (s I - R)^-1 S) v = (F + G s - K (s I - R)^-1 Fq) u``."""
    return transfer_of(matrices(eqs, **values), s)


def transfer_of(n: dict, s: complex) -> np.ndarray:
    """:func:`transfer` from numeric matrices ``n`` (``M, C, K, F, G, R, S, Cq, Cv, Ca, D``,
    and ``Fq`` if not zero)."""
    nq = n["R"].shape[0]
    Q = np.linalg.solve(s * np.eye(nq) - n["R"], n["S"])  # q = Q v + W u
    Fq = n.get("Fq", np.zeros((nq, n["F"].shape[1])))
    W = np.linalg.solve(s * np.eye(nq) - n["R"], Fq)
    v = np.linalg.solve(n["M"] * s + n["C"] + n["K"] @ Q, n["F"] + n["G"] * s - n["K"] @ W)
    q = Q @ v + W
    acc = np.linalg.solve(n["M"], n["F"] - n["C"] @ v - n["K"] @ q)
    return n["Cq"] @ q + n["Cv"] @ v + n["Ca"] @ acc + n["D"]


def steady_gain(eqs, omega: float = 1e-6, **values) -> np.ndarray:
    """``G(j omega)`` at a very low frequency: the steady state of outputs that have one,
    also when the model has rigid-body modes (poles at zero)."""
    return transfer(eqs, 1j * omega, **values).real


def articulated_roots(u, units, hitches, tyres, joints=(), followers=()) -> np.ndarray:
    """Non-zero roots of a chain of rigid units in the yaw plane at forward speed ``u``, by hand.

    Coordinates ``q = (y, psi_1 ... psi_N)``: the lateral position of unit 1's mass
    centre and the headings.  ``hitches[k] = (d_k, e_k)``: the hitch between units k
    and k+1 lies ``d_k`` behind unit k's mass centre and ``e_k`` ahead of unit k+1's.
    A point ``xi`` ahead of unit k's mass centre is at ``x_P = sum_j a_j cos psi_j``,
    ``y_P = y + sum_j a_j sin psi_j`` (``a_1 = -d_1``, ``a_j = -(e_(j-1) + d_j)``,
    ``a_k = xi - e_(k-1)``; ``a_1 = xi`` on unit 1), unit 1's mass centre held at
    ``x = 0`` in the frame moving at ``u``.  Kinetic energy of the lateral and yaw
    motions (the forward motion adds a total time derivative at first order);
    tyres ``(k, xi, C)`` with the force ``-C (y_P' - u psi_k) / u`` on ``y_P``; torsion
    joints ``(k, stiffness, damping)`` between units k and k+1; follower forces
    ``(k, xi, F)`` of magnitude F along unit k's heading, whose virtual work
    ``F (cos psi_k dx_P + sin psi_k dy_P)`` gives ``Q_y = F psi_k`` and
    ``Q_psi_j = F a_j (psi_k - psi_j)``.
    """
    N = len(units)
    n = N + 1

    def lever(k, xi):
        a = np.zeros(n)
        a[0] = 1.0
        if k == 0:
            a[1] = xi
            return a
        a[1] = -hitches[0][0]
        for j in range(1, k):
            a[1 + j] = -(hitches[j - 1][1] + hitches[j][0])
        a[1 + k] = xi - hitches[k - 1][1]
        return a

    M = np.zeros((n, n))
    for k, (m, I) in enumerate(units):
        J = lever(k, 0.0)
        M += m * np.outer(J, J)
        M[1 + k, 1 + k] += I
    Qc, Qk = np.zeros((n, n)), np.zeros((n, n))
    for k, xi, C in tyres:
        J = lever(k, xi)
        Qc -= (C / u) * np.outer(J, J)
        Qk[:, 1 + k] += C * J
    for k, stiffness, damping in joints:
        e = np.zeros(n)
        e[1 + k], e[2 + k] = 1.0, -1.0
        Qk -= stiffness * np.outer(e, e)
        Qc -= damping * np.outer(e, e)
    for k, xi, F in followers:
        a = lever(k, xi)
        Qk[0, 1 + k] += F
        for j in range(N):
            Qk[1 + j, 1 + k] += F * a[1 + j]
            Qk[1 + j, 1 + j] -= F * a[1 + j]
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [np.linalg.solve(M, Qk), np.linalg.solve(M, Qc)]])
    s = np.linalg.eigvals(A)
    return s[np.abs(s) > 1e-6 * np.abs(s).max()]


def nonzero_roots(eqs, tol: float = 1e-6) -> np.ndarray:
    """symeom's roots without the zero ones (rigid-body modes), relative to the largest."""
    s = eqs.compile().eigenvalues()
    return s[np.abs(s) > tol * np.abs(s).max()]
