"""Peer derivation: the 4-DOF half car with :mod:`sympy.physics.mechanics` (Kane's method).

The same physics as ``models/half_car.py``, every parameter a symbol:

* chassis (mass ``m``, pitch inertia ``I``) in bounce ``z`` and pitch ``theta``; the
  frame ``B`` is ``N`` turned by ``theta`` about ``N.y`` (``N``: x forward, y left, z
  up), so a positive ``theta`` turns ``B.x`` towards ``-N.z``: **nose down positive**,
  the sign of symeom's ``chassis_pitch``;
* two unsprung masses ``muf``, ``mur`` sliding vertically (``z_f``, ``z_r``);
* suspensions ``kf, cf`` and ``kr, cr`` along ``N.z`` between the chassis points
  ``a B.x`` and ``-b B.x`` and the unsprung masses;
* tyres ``kt`` along ``N.z`` from the unsprung masses to the road inputs ``u_f``, ``u_r``;
* gravity ``g`` on all three bodies, balanced at ``q = 0`` by the static spring preloads.

Mapping to ``derive(half_car(symbolic="all"), convention="consistent")``: the
coordinates ``[z, theta, z_f, z_r]`` are symeom's ``[chassis_z, chassis_pitch,
front_unsprung_z, rear_unsprung_z]`` one to one (identity, same signs), the inputs
``[u_f, u_r]`` its ``[front_bump, rear_bump]``.  The forward speed does not enter
(the consistent convention makes the half car's equations independent of ``u``).
"""

from __future__ import annotations

import sympy as sp
from sympy.physics import mechanics as me


def half_car_kane(A_and_B: bool = False):
    """Derive and linearize the half car with :class:`sympy.physics.mechanics.KanesMethod`.

    Parameters
    ----------
    A_and_B : bool, default False
        False: ``KanesMethod.linearize(A_and_B=False)``, whose ``(M_full, A_full, B_full)``
        give ``M``, ``C``, ``K``, ``F`` directly (the form symeom derives, no inverse of
        ``M``).  True: the explicit state space ``A``, ``B`` (symbolic inverse of ``M``).

    Returns
    -------
    dict
        ``"M"``, ``"C"``, ``"K"``, ``"F"`` (sympy.Matrix, coordinates ``[z, theta, z_f,
        z_r]``, inputs ``[u_f, u_r]``) when ``A_and_B`` is False, else ``"A"`` and
        ``"B"`` (states ``[q, q']``); always ``"symbols"``: the parameter symbols by name.
    """
    names = "a b m I kf kr cf cr kt muf mur g"
    a, b, m, I, kf, kr, cf, cr, kt, muf, mur, g = syms = sp.symbols(names, real=True)
    z, th, zf, zr = q = me.dynamicsymbols("z theta z_f z_r")
    w = me.dynamicsymbols("w_z w_theta w_f w_r")
    uf, ur = r = me.dynamicsymbols("u_f u_r")

    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (th, N.y))
    B.set_ang_vel(N, w[1] * N.y)
    O = me.Point("O")
    O.set_vel(N, 0)
    Pc = O.locatenew("Pc", z * N.z)
    Pc.set_vel(N, w[0] * N.z)
    Pf = Pc.locatenew("Pf", a * B.x)  # front suspension top
    Pr = Pc.locatenew("Pr", -b * B.x)  # rear suspension top
    Pf.v2pt_theory(Pc, N, B)
    Pr.v2pt_theory(Pc, N, B)
    Qf = O.locatenew("Qf", zf * N.z)  # front unsprung mass
    Qf.set_vel(N, w[2] * N.z)
    Qr = O.locatenew("Qr", zr * N.z)
    Qr.set_vel(N, w[3] * N.z)

    chassis = me.RigidBody("chassis", Pc, B, m, (me.inertia(B, 0, I, 0), Pc))
    front = me.Particle("front", Qf, muf)
    rear = me.Particle("rear", Qr, mur)

    # static spring forces (positive: compression, pushing the chassis up)
    ff0 = m * g * b / (a + b)
    fr0 = m * g * a / (a + b)
    tf0, tr0 = ff0 + muf * g, fr0 + mur * g
    hf = Pf.pos_from(O).dot(N.z) - zf  # suspension extension from the static length
    hr = Pr.pos_from(O).dot(N.z) - zr
    hf_dot = Pf.vel(N).dot(N.z) - w[2]
    hr_dot = Pr.vel(N).dot(N.z) - w[3]
    susp_f = ff0 - kf * hf - cf * hf_dot
    susp_r = fr0 - kr * hr - cr * hr_dot
    tyre_f = tf0 - kt * (zf - uf)
    tyre_r = tr0 - kt * (zr - ur)
    loads = [
        (Pc, -m * g * N.z),
        (Qf, -muf * g * N.z),
        (Qr, -mur * g * N.z),
        (Pf, susp_f * N.z),
        (Qf, -susp_f * N.z),
        (Pr, susp_r * N.z),
        (Qr, -susp_r * N.z),
        (Qf, tyre_f * N.z),
        (Qr, tyre_r * N.z),
    ]
    kde = [qi.diff() - wi for qi, wi in zip(q, w, strict=True)]
    kane = me.KanesMethod(N, q_ind=q, u_ind=w, kd_eqs=kde)
    kane.kanes_equations([chassis, front, rear], loads)

    op = {qi: 0 for qi in q} | {wi: 0 for wi in w} | {ri: 0 for ri in r}
    op |= {wi.diff(): 0 for wi in w}
    out = {"symbols": {s.name: s for s in syms}}
    lin = kane.to_linearizer(linear_solver="LU")
    lin.r = sp.Matrix(r)
    if A_and_B:
        A, Bm = lin.linearize(op_point=op, A_and_B=True, simplify=False)
        out["A"], out["B"] = sp.Matrix(A), sp.Matrix(Bm)
        return out
    M_full, A_full, B_full = lin.linearize(op_point=op, A_and_B=False, simplify=False)
    n = len(q)
    # Rows [kinematics; dynamics].  The dynamic rows are Kane's ``fr + fr* = 0``, i.e.
    # ``-(M w' + C w + K q - F r) = 0``: M_full = -M, A_full = [K, C], B_full = -F there.
    out["M"] = sp.Matrix(-M_full[n:, n:]).applyfunc(sp.cancel)
    out["K"] = sp.Matrix(A_full[n:, :n]).applyfunc(sp.cancel)
    out["C"] = sp.Matrix(A_full[n:, n:]).applyfunc(sp.cancel)
    out["F"] = sp.Matrix(-B_full[n:, :]).applyfunc(sp.cancel)
    return out


def compare_with_symeom(peer: dict, eqs, peer_ab: dict | None = None) -> dict:
    """Compare the peer's ``M, C, K, F`` with symeom's, symbolically and at random numbers.

    Parameters
    ----------
    peer : dict
        Output of :func:`half_car_kane` (``A_and_B=False``).
    eqs : symeom.Equations
        ``derive(half_car(symbolic="all"), convention="consistent")``.
    peer_ab : dict, optional
        Output of ``half_car_kane(A_and_B=True)``: its ``A``, ``B`` are also compared with
        ``eqs.state_space()`` at random numbers (a check free of sign conventions).

    Returns
    -------
    dict
        ``symbolic_equal`` (bool: every entry difference of ``M, C, K, F`` simplifies to
        zero, the speed ``u``, if present, set to an arbitrary value),
        ``max_rel_diff_random`` (largest difference relative to the largest entry, over five
        random parameter sets in [0.5, 2]), ``max_rel_diff_state_space`` (the same for
        ``A``, ``B``; None without ``peer_ab``) and ``mapping`` (text).
    """
    import numpy as np

    by_name = {s.name: s for s in eqs.free_symbols}
    rep = {by_name[k]: v for k, v in peer["symbols"].items() if k in by_name}
    equal = True
    worst = 0.0
    rng = np.random.default_rng(0)
    for key in ("M", "C", "K", "F"):
        mine = getattr(eqs, key).xreplace(rep)
        if "u" in by_name:
            mine = mine.xreplace({by_name["u"]: sp.Rational(37, 3)})
        diff = (mine - peer[key]).applyfunc(sp.simplify)
        equal = equal and diff.is_zero_matrix
        for _ in range(5):
            vals = {s: float(rng.uniform(0.5, 2.0)) for s in peer["symbols"].values()}
            x = np.array(mine.xreplace(vals).evalf(), dtype=float)
            y = np.array(peer[key].xreplace(vals).evalf(), dtype=float)
            scale = max(np.abs(y).max(), 1e-300)
            worst = max(worst, float(np.abs(x - y).max() / scale))
    worst_ab = None
    if peer_ab is not None:
        worst_ab = 0.0
        A, Bm, _, _ = eqs.state_space()
        pairs = ((A.xreplace(rep), peer_ab["A"]), (Bm.xreplace(rep), peer_ab["B"]))
        for mine, theirs in pairs:
            if "u" in by_name:
                mine = mine.xreplace({by_name["u"]: sp.Rational(37, 3)})
            for _ in range(5):
                vals = {s: float(rng.uniform(0.5, 2.0)) for s in peer["symbols"].values()}
                x = np.array(mine.xreplace(vals).evalf(), dtype=float)
                y = np.array(theirs.xreplace(vals).evalf(), dtype=float)
                scale = max(np.abs(y).max(), 1e-300)
                worst_ab = max(worst_ab, float(np.abs(x - y).max() / scale))
    return {
        "symbolic_equal": bool(equal),
        "max_rel_diff_random": worst,
        "max_rel_diff_state_space": worst_ab,
        "mapping": (
            "peer [z, theta, z_f, z_r] = symeom [chassis_z, chassis_pitch, front_unsprung_z, "
            "rear_unsprung_z] (identity; theta about N.y with z up: nose down positive, as "
            "symeom); inputs [u_f, u_r] = [front_bump, rear_bump]"
        ),
    }


if __name__ == "__main__":
    import time

    import symeom
    from symeom.models.half_car import half_car

    t0 = time.perf_counter()
    peer = half_car_kane()
    print(f"KanesMethod + linearize: {time.perf_counter() - t0:.3f} s")
    eqs = symeom.derive(half_car(symbolic="all"), convention="consistent")
    print(compare_with_symeom(peer, eqs, half_car_kane(A_and_B=True)))
