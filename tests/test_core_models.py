"""The thesis's hand-derived models (Chapter 2) against symeom's derivation.

Every expected matrix here is typed from the thesis equations, not from
symeom's output.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import symeom
from symeom.models.bounce_pitch import bounce_pitch
from symeom.models.quarter_car import quarter_car
from symeom.models.shimmy import shimmy
from symeom.models.smd import smd
from symeom.models.yaw_plane import yaw_plane

S = lambda name: sp.Symbol(name, real=True)  # noqa: E731


def assert_matrix_equal(a: sp.Matrix, b: sp.Matrix) -> None:
    assert a.shape == b.shape
    diff = (a - b).applyfunc(sp.simplify)
    assert diff.is_zero_matrix, diff


def test_smd_is_m_c_k():
    eqs = symeom.derive(smd(symbolic="all"))
    m, c, k = S("m"), S("c"), S("k")
    assert eqs.coordinates == ["block_z"]
    assert_matrix_equal(eqs.M, sp.Matrix([[m]]))
    assert_matrix_equal(eqs.C, sp.Matrix([[c]]))
    assert_matrix_equal(eqs.K, sp.Matrix([[k]]))
    assert_matrix_equal(eqs.F, sp.Matrix([[1]]))


def test_quarter_car_matches_thesis_2_29_to_2_31():
    """Eqs. 2.29-2.31: M z'' + L z' + K z = F z_g.

    Eq. 2.30 as printed has ``+ k_t z_s``; the force balance of the unsprung
    mass (tyre between it and the road) gives ``+ k_t z_u``, which is what eq.
    2.31's K must hold: K = [[ks, -ks], [-ks, ks + kt]].
    """
    eqs = symeom.derive(quarter_car(symbolic="all"))
    ms, mu, ks, cs, kt = (S(n) for n in ("ms", "mu", "ks", "cs", "kt"))
    assert eqs.coordinates == ["sprung_z", "unsprung_z"]
    assert_matrix_equal(eqs.M, sp.diag(ms, mu))
    assert_matrix_equal(eqs.C, sp.Matrix([[cs, -cs], [-cs, cs]]))
    assert_matrix_equal(eqs.K, sp.Matrix([[ks, -ks], [-ks, ks + kt]]))
    assert_matrix_equal(eqs.F, sp.Matrix([[0], [kt]]))
    assert eqs.G.is_zero_matrix
    # outputs: sprung z, suspension travel z_s - z_u, tyre deflection z_u - z_g
    assert_matrix_equal(eqs.Cq, sp.Matrix([[1, 0], [1, -1], [0, 1]]))
    assert_matrix_equal(eqs.D, sp.Matrix([[0], [0], [-1]]))


def test_bounce_pitch_matches_thesis_2_49_including_G():
    eqs = symeom.derive(bounce_pitch(symbolic=("a", "b", "m", "I", "kf", "kr", "cf", "cr"), u=0))
    a, b, m, I, kf, kr, cf, cr = (S(n) for n in ("a", "b", "m", "I", "kf", "kr", "cf", "cr"))
    assert eqs.coordinates == ["chassis_z", "chassis_pitch"]
    assert_matrix_equal(eqs.M, sp.diag(m, I))
    assert_matrix_equal(eqs.C, sp.Matrix([[cf + cr, b * cr - a * cf],
                                          [b * cr - a * cf, a**2 * cf + b**2 * cr]]))
    assert_matrix_equal(eqs.K, sp.Matrix([[kf + kr, b * kr - a * kf],
                                          [b * kr - a * kf, a**2 * kf + b**2 * kr]]))
    assert_matrix_equal(eqs.F, sp.Matrix([[kf, kr], [-a * kf, b * kr]]))
    assert_matrix_equal(eqs.G, sp.Matrix([[cf, cr], [-a * cf, b * cr]]))


def test_yaw_plane_matches_thesis_2_40():
    """Eq. 2.40 is in body-frame velocities v = y' - u psi, r = psi'.

    With q = (y, psi): y' = v + u psi, y'' = v' + u r.  Substituting into
    M q'' + C q' + K q = F delta must give eq. 2.40 with psi dropping out.
    """
    eqs = symeom.derive(yaw_plane(symbolic="all"))
    u, a, b, m, Izz, cf, cr = (S(n) for n in ("u", "a", "b", "m", "Izz", "cf", "cr"))
    assert eqs.coordinates == ["chassis_y", "chassis_yaw"]
    v, r, vd, rd, psi, delta = sp.symbols("v r vd rd psi delta")
    qdd = sp.Matrix([vd + u * r, rd])
    qd = sp.Matrix([v + u * psi, r])
    q = sp.Matrix([0, psi])  # y itself does not appear (no lateral stiffness)
    lhs = eqs.M * qdd + eqs.C * qd + eqs.K * q - eqs.F * sp.Matrix([delta])
    Mt = sp.diag(m, Izz)
    Lt = sp.Matrix([[cf + cr, a * cf - b * cr + m * u**2],
                    [a * cf - b * cr, a**2 * cf + b**2 * cr]]) / u
    Ft = sp.Matrix([[cf], [a * cf]])
    expected = Mt * sp.Matrix([vd, rd]) + Lt * sp.Matrix([v, r]) - Ft * sp.Matrix([delta])
    assert_matrix_equal(lhs, expected)
    # outputs: yaw rate r, lateral acceleration v' + u r, body slip v/u
    y = eqs.Cq * q + eqs.Cv * qd + eqs.Ca * qdd
    assert_matrix_equal(y, sp.Matrix([r, vd + u * r, v / u]))


def shimmy_polynomial(s, m, I, k, l, a, u):
    """Characteristic polynomial of the swivel wheel, derived by hand.

    Body with mass centre G at the origin, spring k at x = b = l - a, tyre at
    x = -a moving at u.  Lateral y (of G) and yaw psi.  The tyre cannot slip
    sideways: y' - u psi - a psi' = 0 (lateral velocity of the contact point in
    the body frame).  With the tyre's side force lam:

        m y''  = -k (y + b psi) + lam
        I psi'' = -k b (y + b psi) - a lam

    Eliminating lam with y'' = u r + a r' (r = psi'):

        (I + m a^2) r' + m a u r + k l (y + b psi) = 0,  y' = u psi + a r,  psi' = r

    so det(sI - A) times (I + m a^2) is
        (I + m a^2) s^3 + m a u s^2 + k l^2 s + k l u.
    Routh-Hurwitz: stable iff m a u k l^2 > (I + m a^2) k l u, i.e. m a b > I;
    with I = 0.21 m l^2 that is (a/l)(1 - a/l) > 0.21, i.e. 0.3 < a/l < 0.7.
    """
    return (I + m * a**2) * s**3 + m * a * u * s**2 + k * l**2 * s + k * l * u


def test_shimmy_characteristic_polynomial_and_order():
    eqs = symeom.derive(shimmy(symbolic="all"))
    assert len(eqs.states) == 3  # nonholonomic: third order
    A, _, _, _ = eqs.state_space()
    s = sp.Symbol("s")
    m, I, k, l, a, u = (S(n) for n in ("m", "I", "k", "l", "a", "u"))
    cp = sp.Poly(sp.simplify((s * sp.eye(3) - A).det()), s)
    ref = sp.Poly(shimmy_polynomial(s, m, I, k, l, a, u), s)
    ratio = sp.simplify(cp.LC() / ref.LC())
    assert sp.simplify(cp.as_expr() * ref.LC() - ref.as_expr() * cp.LC()) == 0, ratio


@pytest.mark.parametrize("a_over_l", [0.25, 0.29, 0.31, 0.5, 0.69, 0.71, 0.8])
def test_shimmy_stable_exactly_between_0_3_and_0_7(a_over_l):
    eqs = symeom.derive(shimmy(symbolic=(), a=a_over_l))
    A, _, _, _ = eqs.state_space()
    ev = np.linalg.eigvals(np.array(A.evalf(), dtype=float))
    stable = bool(np.all(ev.real < 0))
    assert stable == (0.3 < a_over_l < 0.7), ev
