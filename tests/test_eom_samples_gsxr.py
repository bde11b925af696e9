"""EoM_samples' GSX-R motorcycle: an independent linearizer, the Whipple limit, the
structural zero roots, conservation and the low-speed limits.

References (none of them symeom's output):

* **Independent linearizer** (``lagrange_reference.py``): every body with six
  coordinates and finite rotations, every joint as nonlinear equations of points
  and body-fixed directions, the static reactions and spring forces from the
  equilibrium, the stiffness as the Hessian of the Lagrangian.  Added here: each
  tyre's vertical spring acts on the height of the *geometric* contact point, the
  lowest point of the wheel's rim, ``z_c - r sqrt(1 - n_z^2)`` (``n`` the axle
  direction), so rolling comes from the geometry, not from a rolling-axis rule;
  the lateral slip damper ``C_alpha / u`` acts on the velocity of the wheel's
  contact point along its body-fixed lateral direction, ``v_y - u psi`` (slip
  angle times ``u``); the longitudinal one ``C_kappa / u`` on the contact point's
  velocity along x, ``v_x - r theta_y'``; the wheels' gyroscopic moments come from
  Euler's equations, ``I theta'' - h0 x theta' = tau`` with ``h0 = (0, Iyy u / r,
  0)``.
* **Whipple limit** (Meijaard et al. 2007, Appendix A, with the composite rear
  frame ``B`` = frame + rider + swing arm and front frame ``H`` = both fork
  parts): as the tyres' slip stiffnesses grow, the slip vanishes and the lateral
  roots become the Whipple model's, ``M q'' + v C1 q' + (g K0 + v^2 K2) q = 0``.
  The suspension and the vertical tyre springs move in the plane of symmetry and
  do not couple with lean and steer at first order.
* **Low-speed limit, by hand.**  At ``u -> 0`` the slip dampers ``C / u`` hold the
  contacts.  With the steering locked, the machine is one rigid body that can
  only lean about the line through the contacts (the x axis), an inverted
  pendulum: ``I0 phi'' = m g h phi``, ``I0 = sum (Ixx_i + m_i z_i^2)``,
  ``m h = sum m_i z_i``, so ``s = sqrt(m g h / I0)``.  With the steering free,
  Whipple's zero-speed ``det(M s^2 + g K0) = 0``.
* **Conservation.**  Without dampers and tyre slip forces the machine floats on
  its vertical tyre springs: a conservative gyroscopic system (``M = M^T``,
  ``K = K^T``, ``C = -C^T``), whose roots are symmetric about the imaginary axis.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import sympy as sp
from eom_checks import assert_same_roots
from lagrange_reference import Jet, Reference, state_roots, unit_and_normals
from test_bicycle import _appendix_a

import symeom
from symeom.models.eom_samples import gsxr as sample

D = {p.name: p.default for p in sample.PARAMETERS}
P = {k: np.array([float(c) for c in v]) for k, v in sample.POINTS.items()}
EX, EY, EZ = np.eye(3)


def _quiet(fn, *args, **kwargs):
    """The sidewall rigid points warn that they hold a point of the spinning wheel off
    its axis; they carry no force here (nothing acts on the contact patches)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", symeom.ModelWarning)
        return fn(*args, **kwargs)


def roots(**values) -> np.ndarray:
    """symeom's roots (float path)."""
    return _quiet(symeom.derive_numeric, sample.gsxr(**values)).compile().eigenvalues()


def nonzero(s: np.ndarray, tol: float = 1e-4) -> np.ndarray:
    return s[np.abs(s) > tol]


def _bodies(p):
    """(name, mass, inertia matrix about the mass centre (z up), mass centre)."""
    def inertia(xx, yy, zz, zx=0.0):
        return np.array([[xx, 0, -zx], [0, yy, 0], [-zx, 0, zz]])

    return [
        ("Frame", p["m_m"], inertia(p["I_m_xx"], p["I_m_yy"], p["I_m_zz"], p["P_m_zx"]),
         P["p8"]),
        ("Upper body", p["m_ub"], inertia(p["I_ub_xx"], p["I_ub_yy"], p["I_ub_zz"],
                                          p["P_ub_zx"]), P["p10"]),
        ("Upper fork", p["m_ff_u"], inertia(p["I_ff_u_xx"], p["I_ff_u_yy"], p["I_ff_u_zz"]),
         P["p3"]),
        ("Lower fork", p["m_ff_l"], np.zeros((3, 3)), P["p5"]),
        ("Swing arm", p["m_sa"], inertia(p["I_sa_xx"], p["I_sa_yy"], p["I_sa_zz"]), P["p14"]),
        ("Bell crank", 0.0, np.zeros((3, 3)), (P["p19"] + P["p20"] + P["p21"]) / 3),
        ("Front wheel", p["m_fw"], inertia(p["I_fw_xx"], p["I_fw_yy"], p["I_fw_xx"]), P["p6"]),
        ("Rear wheel", p["m_rw"], inertia(p["I_rw_xx"], p["I_rw_yy"], p["I_rw_xx"]), P["p7"]),
    ]


def reference_matrices(lock_fork: bool = False, **values) -> dict:
    """The independent linearizer's reduced ``M, C, K`` (gyroscopic moments included) and
    the reflection ``y -> -y`` in its coordinates; ``lock_fork`` welds the fork tubes."""
    p = {**D, **values}
    u = p["u"]
    bodies = _bodies(p)
    r = Reference(len(bodies), speed=u)
    for name, m, inertia, at in bodies:
        r.body(name, m, inertia, at)
        if m:
            r.weight(name, p["g"])
    r.link("Swing arm", P["p22"], "Bell crank", P["p20"])
    r.spring(r.line_length("Frame", P["p13"], "Bell crank", P["p21"]), p["kr"], p["cr"])
    for b1, b2, at in (("Swing arm", "Rear wheel", P["p7"]), ("Swing arm", "Frame", P["p11"]),
                       ("Bell crank", "Frame", P["p19"]), ("Lower fork", "Front wheel", P["p6"])):
        r.coincide(b1, b2, at)
        r.align(b2, b1, EY, (EX, EZ))
    r.coincide("Upper body", "Frame", P["p9"])
    r.weld_rotation("Upper body", "Frame")
    E = p["E"]
    steer, n1, n2 = unit_and_normals((np.sin(E), 0, -np.cos(E)))
    r.coincide("Upper fork", "Frame", P["p2"])
    r.align("Upper fork", "Frame", steer, (n1, n2))
    tubes = P["p4"] - P["p6"]
    _, t1, t2 = unit_and_normals(tubes)
    r.coincide("Upper fork", "Lower fork", P["p4"], None if lock_fork else (t1, t2))
    r.weld_rotation("Upper fork", "Lower fork")
    for side in () if lock_fork else (-0.1, 0.1):
        off = np.array([0, side, 0])
        r.spring(r.line_length("Upper fork", P["p6"] + 2.7 * tubes + off,
                               "Lower fork", P["p6"] + 0.2 * tubes + off), p["kf"] / 2,
                 p["cf"] / 2)
    spin = []
    for wheel, centre, kt in (("Front wheel", P["p6"], p["ktf"]),
                              ("Rear wheel", P["p7"], p["ktr"])):
        radius = centre[2]
        contact = np.array([centre[0], 0, 0])
        axle = r.direction(wheel, EY)
        height = r.point(wheel, centre)[2] - radius * (1 - axle[2] * axle[2]).sqrt()
        r.spring(height, kt)
        r.slip_damper(wheel, contact, EY, p["C_alpha"] / u)
        along = r.point(wheel, contact)[0]
        r.slip_dampers.append((along, Jet.const(0.0, r.n), p["C_kappa"] / u))
        k = 6 * r.bodies[wheel].index + 3
        spin.append((k, p["I_fw_yy" if wheel == "Front wheel" else "I_rw_yy"] * u / radius))
    ref = r.linearize()
    assert ref["static_residual"] < 1e-8
    gyro = np.zeros((r.n, r.n))
    for k, h in spin:  # -skew(h0) on the rotation rates, h0 = (0, h, 0)
        gyro[k, k + 2] -= h
        gyro[k + 2, k] += h
    T = ref["T"]
    mirror = np.kron(np.eye(len(bodies)), np.diag([1, -1, 1, -1, 1, -1]))
    return {"M": ref["M"], "C": ref["C"] + T.T @ gyro @ T, "K": ref["K"],
            "mirror": T.T @ mirror @ T}


def lateral(m: dict) -> dict:
    """The antisymmetric (lateral) part: the reduced matrices on the eigenvectors of the
    reflection with eigenvalue -1 (the motions of the plane of symmetry do not couple)."""
    w, V = np.linalg.eigh((m["mirror"] + m["mirror"].T) / 2)
    Q = V[:, w < 0]
    return {k: Q.T @ m[k] @ Q for k in "MCK"}


def symeom_lateral(eqs) -> dict:
    """symeom's lateral block: lateral position, roll and yaw of the frame, and steer
    (``Upper_fork_y``); the test checks that it is decoupled and that ``q' = v`` there."""
    lat = [eqs.coordinates.index(c) for c in LATERAL]
    plane = [i for i in range(len(eqs.coordinates)) if i not in lat]
    for k in "MCKRS":
        m = getattr(eqs, k)
        assert not np.any(m[np.ix_(lat, plane)]) and not np.any(m[np.ix_(plane, lat)]), k
    assert not np.any(eqs.R) and np.array_equal(eqs.S, np.eye(len(eqs.coordinates)))
    return {k: getattr(eqs, k)[np.ix_(lat, lat)] for k in "MCK"}


LATERAL = ("Frame_y", "Frame_roll", "Frame_yaw", "Upper_fork_y")


def symeom_numeric(**values):
    return _quiet(symeom.derive_numeric, sample.gsxr(**values))


def roots_of(m: dict) -> np.ndarray:
    """Roots of ``M q'' + C q' + K q = 0`` with the positions that have no stiffness (the
    null space of ``K``: lateral and forward position, the wheels' spin angles) left out
    of the state: they only add zero roots, and as states they make double-precision
    roots spread by ~sqrt(eps) (a defective zero pair with the heading)."""
    M, C, K = m["M"], m["C"], m["K"]
    n = M.shape[0]
    _, sv, Vt = np.linalg.svd(K)
    k = int((sv <= 1e-10 * sv.max()).sum())
    B = np.roll(Vt.T, k, axis=1)  # the null space first
    M, C, K = (B.T @ X @ B for X in (M, C, K))
    A = np.zeros((2 * n - k, 2 * n - k))
    A[: n - k, n - k:] = np.eye(n)[k:]
    A[n - k:, : n - k] = -np.linalg.solve(M, K[:, k:])
    A[n - k:, n - k:] = -np.linalg.solve(M, C)
    return np.linalg.eigvals(A)


@pytest.mark.parametrize("u", [5.0, 20.0, 50.0])
def test_lateral_roots_equal_independent_linearizer(u):
    """Weave, wobble, capsize and the two fast slip roots agree with the reference."""
    got = nonzero(roots_of(symeom_lateral(symeom_numeric(u=u))))
    want = nonzero(roots_of(lateral(reference_matrices(u=u))))
    assert got.size == want.size == 6
    assert_same_roots(got, want, rtol=1e-8, atol=0)  # of the largest root


def _fork_locked(system):
    """``system`` with the telescopic fork welded (no slider, no fork springs)."""
    locked = symeom.System(f"{system.name}, fork locked", system.parameters)
    for item in system:
        if item.name not in ("Fork slider", "Right front spring", "Left front spring"):
            locked.add(item)
    locked.add(symeom.RigidPoint("Fork weld", ("Upper fork", "Lower fork"),
                                 tuple(sample.POINTS["p4"]), forces=3, moments=3))
    return locked


def test_all_roots_equal_independent_linearizer_with_the_fork_locked():
    """With the telescopic fork welded (no slider, no fork springs), every root agrees to
    1e-9: the rear linkage's and the tyres' geometric stiffness, the slip dampers, the
    gyroscopic moments (with the slider, see the next test)."""
    eqs = _quiet(symeom.derive_numeric, _fork_locked(sample.gsxr(u=20.0)))
    got = nonzero(roots_of({k: getattr(eqs, k) for k in "MCK"}))
    want = nonzero(roots_of(reference_matrices(lock_fork=True, u=20.0)))
    assert got.size == want.size == 14
    assert_same_roots(got, want, rtol=1e-8, atol=0)  # of the largest root


def test_all_roots_equal_independent_linearizer():
    eqs = symeom_numeric(u=20.0)
    got = nonzero(roots_of({k: getattr(eqs, k) for k in "MCK"}))
    want = nonzero(roots_of(reference_matrices(u=20.0)))
    assert got.size == want.size == 16
    assert_same_roots(got, want, rtol=1e-8, atol=0)  # of the largest root




# ---------------------------------------------------------------- Whipple limit
def _composite(parts):
    """Mass, mass centre and inertia matrix about it, in the benchmark's z-down axes."""
    m = sum(b[1] for b in parts)
    c = sum(b[1] * b[3] for b in parts) / m
    inertia = sum(b[2] + b[1] * ((b[3] - c) @ (b[3] - c) * np.eye(3)
                                 - np.outer(b[3] - c, b[3] - c)) for b in parts)
    flip = np.diag([1.0, -1.0, -1.0])  # (x, y, z) up -> (x, -y, -z): y right, z down
    return m, flip @ c, flip @ inertia @ flip


def whipple_matrices(p=D):
    """Meijaard et al.'s ``M, C1, K0, K2`` for the machine as four rigid bodies."""
    bodies = {b[0]: b for b in _bodies(p)}
    mB, cB, IB = _composite([bodies[n] for n in ("Frame", "Upper body", "Swing arm")])
    mH, cH, IH = _composite([bodies[n] for n in ("Upper fork", "Lower fork")])
    w = P["p6"][0]
    trail = P["p2"][0] + P["p2"][2] * np.tan(p["E"]) - w  # where the steer axis meets the road
    return _appendix_a(dict(
        w=w, c=trail, lam=p["E"], rR=P["p7"][2], mR=p["m_rw"], IRxx=p["I_rw_xx"],
        IRyy=p["I_rw_yy"], xB=cB[0], zB=cB[2], mB=mB, IBxx=IB[0, 0], IBzz=IB[2, 2],
        IBxz=IB[0, 2], xH=cH[0], zH=cH[2], mH=mH, IHxx=IH[0, 0], IHzz=IH[2, 2],
        IHxz=IH[0, 2], rF=P["p6"][2], mF=p["m_fw"], IFxx=p["I_fw_xx"], IFyy=p["I_fw_yy"]))


def whipple_roots(v: float) -> np.ndarray:
    M, C1, K0, K2 = whipple_matrices()
    return state_roots(M, v * C1, D["g"] * K0 + v**2 * K2)


def slow_lateral_roots(system, below: float = 100.0) -> np.ndarray:
    """The lateral roots under ``below`` (without the fast slip roots), in the steer-angle
    coordinates of :func:`~symeom.models.eom_samples.gsxr.steer_coordinates`."""
    eqs = _quiet(symeom.derive_numeric, system, coordinates=sample.steer_coordinates(system))
    lat = [eqs.coordinates.index(c) for c in ("Frame_y", "Frame_roll", "Frame_yaw", "steer")]
    s = nonzero(roots_of({k: getattr(eqs, k)[np.ix_(lat, lat)] for k in "MCK"}))
    return s[np.abs(s) < below]


@pytest.mark.parametrize("v", [5.0, 20.0])
def test_stiff_tyres_give_the_whipple_roots(v):
    """Slip stiffnesses 1e4 and 1e5 times the defaults: the four slow lateral roots
    approach Meijaard's, the error falling as 1/C (the slip is ~ force / C)."""
    want = whipple_roots(v)
    errors = []
    for scale in (1e4, 1e5):
        got = slow_lateral_roots(sample.gsxr(u=v, C_alpha=D["C_alpha"] * scale,
                                             C_kappa=D["C_kappa"] * scale))
        assert got.size == 4
        errors.append(max(np.abs(got[:, None] - want[None, :]).min(axis=1)))
    scale = np.abs(want).max()
    assert errors[0] < 2e-4 * scale and 8 < errors[0] / errors[1] < 12


# ------------------------------------------------------------- low-speed limits
def test_low_speed_capsize_is_the_inverted_pendulum_with_the_steering_locked():
    """Steering head welded, ``u -> 0``: the lean root is ``sqrt(m g h / I0)`` about the
    contact line (module docstring); the error is of order ``u``."""
    bodies = _bodies(D)
    mh = sum(m * at[2] for _, m, _, at in bodies)
    I0 = sum(inertia[0, 0] + m * at[2] ** 2 for _, m, inertia, at in bodies)
    want = np.sqrt(mh * D["g"] / I0)
    for u, tol in ((1e-2, 2e-2), (1e-3, 2e-3)):
        system = sample.gsxr(u=u)
        locked = symeom.System("gsxr, steer locked", system.parameters)
        for item in system:
            if item.name != "Steering head":
                locked.add(item)
        locked.add(symeom.RigidPoint("Steering lock", ("Upper fork", "Frame"),
                                     tuple(sample.POINTS["p2"]), forces=3, moments=3))
        eqs = _quiet(symeom.derive_numeric, locked)
        lat = [eqs.coordinates.index(c) for c in ("Frame_y", "Frame_roll", "Frame_yaw")]
        s = nonzero(roots_of({k: getattr(eqs, k)[np.ix_(lat, lat)] for k in "MCK"}))
        s = s[np.abs(s) < 100]
        assert s.size == 2
        np.testing.assert_allclose(np.sort(s.real), [-want, want], rtol=tol)
        assert not np.any(s.imag)


def test_low_speed_roots_are_whipples_at_rest():
    """Steering free, ``u -> 0``: the roots of ``det(M s^2 + g K0) = 0`` (the machine
    falls, and the front frame flops, both real and unstable)."""
    M, _, K0, _ = whipple_matrices()
    want = np.sort(np.sqrt(np.linalg.eigvals(-np.linalg.solve(M, D["g"] * K0)).real))
    got = slow_lateral_roots(sample.gsxr(u=1e-3))
    assert got.size == 4 and not np.any(got.imag)
    np.testing.assert_allclose(np.sort(got.real), np.concatenate([-want[::-1], want]),
                               rtol=2e-3)


# ------------------------------------------------------- zeros and conservation
def test_structural_zero_roots():
    """Exactly four motions have no stiffness (the forward and lateral position, the
    wheels' spin angles: the null space of ``K``), and two more roots are zero: the
    heading (a straight run in a new direction, ``y' = u psi``) and the forward speed
    (both wheels rolling faster without slip: no tyre force).  Every other root is well
    away from zero."""
    for u in (5.0, 40.0):
        n = symeom_numeric(u=u)
        sv = np.linalg.svd(n.K, compute_uv=False)
        # four at round-off (~eps |K|), then a gap of eight decades
        assert sv[-4] < 1e-15 * sv[0] and sv[-5] > 1e8 * sv[-4]
        s = roots_of({k: getattr(n, k) for k in "MCK"})  # the four positions left out
        small = np.abs(s) < 1e-6 * np.abs(s).max()
        assert small.sum() == 2 and np.abs(s[~small]).min() > 1e-2


def test_without_damping_and_slip_the_roots_are_hamiltonian():
    """No suspension damping, no tyre slip forces: a conservative gyroscopic system
    floating on its vertical tyre springs; its roots come in pairs ``s, -s``."""
    system = sample.gsxr(u=20.0, cf=0, cr=0, C_alpha=0, C_kappa=0)
    eqs = _quiet(symeom.derive_numeric, system, coordinates=sample.steer_coordinates(system))
    assert np.abs(eqs.C + eqs.C.T).max() < 1e-12 * np.abs(eqs.C).max()  # gyroscopic only
    s = nonzero(roots_of({k: getattr(eqs, k) for k in "MCK"}), 1e-6)
    assert s.real.max() > 1  # it falls over: a quartet +-a +-bi
    assert_same_roots(s, -s, rtol=1e-9, atol=0)


# ------------------------------------------------------ symbolic and conventions
SYMBOLIC = ("u", "g", "C_alpha", "C_kappa", "kf", "cf", "kr", "cr", "ktf", "ktr")


def test_symbolic_derivation_equals_numeric():
    """Speed, gravity, tyre and suspension rates symbolic (the benchmark also derives
    every parameter symbolic): at the defaults every matrix equals the float path's
    numeric derivation; at other speeds the roots too."""
    sym = _quiet(symeom.derive, sample.gsxr(symbolic=SYMBOLIC))
    num = symeom_numeric()
    assert sym.coordinates == num.coordinates and sym.outputs == num.outputs
    values = {p.symbol: sp.Float(p.default, 30) for p in sym.parameters}
    assert sym.free_symbols <= set(values)
    for name, m in sym.matrices().items():
        got = np.array(m.xreplace(values).evalf(), dtype=float).reshape(m.shape)
        want = np.asarray(getattr(num, name), dtype=float)
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(want).max(
            initial=1.0), err_msg=name)
    model = sym.compile()
    for u in (3.0, 45.0):
        # the structural zeros (a defective cluster: doubles spread it by ~sqrt(eps), see
        # roots_of) as a count; the others to 1e-9
        got, want = model.eigenvalues(u=u, kr=40000.0), roots(u=u, kr=40000.0)
        assert got.size - nonzero(got).size == want.size - nonzero(want).size
        assert_same_roots(nonzero(got), nonzero(want), rtol=1e-9)


def test_conventions_differ_only_through_the_dampers_and_the_slider():
    """The fork and rear dampers join bodies that move together at ``u``: there EoM's
    body-frame velocities add a speed-dependent artefact that ``consistent`` removes.
    The fork slider's normal reaction turns with ground in EoM, with the fork in
    ``consistent`` (its tangent stiffness, see test_slider_geometric_stiffness).
    Without the dampers, and with the fork welded, both are the same equations; with the
    slider, M and C still are, K is not; with the fork welded and the rear damper, K
    is not either."""
    def both(system):
        return [_quiet(symeom.derive_numeric, system, convention=c)
                for c in ("eom", "consistent")]

    same = both(_fork_locked(sample.gsxr(cf=0, cr=0)))
    for k in "MCK":
        np.testing.assert_allclose(getattr(same[0], k), getattr(same[1], k), rtol=0, atol=0)
    slider = both(sample.gsxr(cf=0, cr=0))
    for k in "MC":
        np.testing.assert_allclose(getattr(slider[0], k), getattr(slider[1], k), rtol=0, atol=0)
    assert np.abs(slider[0].K - slider[1].K).max() > 0
    differ = both(_fork_locked(sample.gsxr()))  # the rear damper's artefact
    assert np.abs(differ[0].K - differ[1].K).max() > 0


# ----------------------------------------------------- the slider's tangent stiffness
def test_slider_geometric_stiffness():
    """A 'guide' (2 kg, Iyy 1) hinged to ground at the origin about y, its mass centre at
    ``0.5 a``, ``a = (3/5, 0, 4/5)``, held by a spring (5000 N/m) from ``0.5 a`` to
    (1.3, 0, 0.4); a 'block' (3 kg, Iyy 0.3) at ``a`` slides along ``a`` on it (slider,
    2 forces normal to ``a``, 3 moments), on a spring (2000 N/m) along ``a``; both weigh.

    By hand, in the guide's angle ``t`` and the slide ``s`` (block at ``(1 + s) a(t)``):
    ``V = g (4 + 3 s) a_z(t) + spring terms``, the static tensions -58.86 N (holder,
    length 1, ``L' = -0.4``, ``L'' = 0.39``) and -23.544 N (slide), so
    ``K = [[-4 g 0.8 - 58.86 (0.39) + 5000 (0.4)^2, -3 g 0.6], [-3 g 0.6, 2000]]``,
    ``M = diag(1 + 2/4 + 0.3 + 3, 3)``: ``omega = 12.46202, 25.82071`` rad/s (the
    independent linearizer agrees to 1e-9).  The slider carries a normal reaction of
    17.66 N (``3 g 0.6``).  EoM (``convention="eom"``) keeps that reaction's direction
    fixed in space as the guide turns: it cancels the weight's change along the guide,
    so ``K_st = 0`` while ``K_ts = -3 g 0.6`` (a non-symmetric K)."""
    a = (sp.Rational(3, 5), 0, sp.Rational(4, 5))
    s = symeom.System("slider")
    for name, m, inertia, at in (("guide", 2, (1, 1, 1), (0.3, 0, 0.4)),
                                 ("block", 3, (0.2, 0.3, 0.4), (0.6, 0, 0.8))):
        s.add(symeom.Body(name, mass=m, inertia=inertia, location=at))
        s.add(symeom.weight(s[name]))
    s.add(symeom.RigidPoint("hinge", ("guide", "ground"), (0, 0, 0), forces=3, moments=2,
                            axis=(0, 1, 0)))
    s.add(symeom.Spring("holder", ("guide", "ground"), ((0.3, 0, 0.4), (1.3, 0, 0.4)),
                        stiffness=5000))
    s.add(symeom.RigidPoint("slider", ("guide", "block"), (0.6, 0, 0.8), forces=2, moments=3,
                            axis=a))
    s.add(symeom.Spring("slide spring", ("block", "guide"), ((0.6, 0, 0.8), (0.15, 0, 0.2)),
                        stiffness=2000))
    g = 9.81
    K = np.array([[-4 * g * 0.8 - 58.86 * 0.39 + 5000 * 0.16, -3 * g * 0.6],
                  [-3 * g * 0.6, 2000.0]])
    want = np.sqrt(np.linalg.eigvals(np.linalg.solve(np.diag([4.8, 3.0]), K)))
    eqs = symeom.derive(s)
    got = eqs.compile().eigenvalues()
    np.testing.assert_allclose(np.sort(got.imag[got.imag > 0]), np.sort(want), rtol=1e-9)
    K[1, 0] = 0.0
    want = np.sqrt(np.linalg.eigvals(np.linalg.solve(np.diag([4.8, 3.0]), K)))
    got = symeom.derive(s, convention="eom").compile().eigenvalues()
    np.testing.assert_allclose(np.sort(got.imag[got.imag > 0]), np.sort(want), rtol=1e-9)


def test_zero_speed_is_refused():
    with pytest.raises(symeom.ModelError, match="u must be non-zero"):
        sample.gsxr(u=0)
