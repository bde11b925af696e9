"""EoM_samples' full car with A-arms as links (``input_ex_full_car_A_arm``), by hand.

Corner kinematics (``a_arm_checks.five_link_motion``, NumPy from the hard points):
with the chassis held, the five links leave the axle one freedom; per unit rise
``z'`` of the wheel centre the spring shortens by ``MR`` (the motion ratio, 0.86
here), the drop-link end of the anti-roll arm rises by ``z_b``, the wheel steers by
``beta`` (bump steer) and the contact point moves sideways by ``s`` (scrub).

1. Symmetry: the reflection y -> -y maps the coordinates onto themselves
   (``a_arm_checks.mirror_map``) and ``P X P = X`` for M, C and K: bounce, pitch and
   the wheels in phase never couple with roll, yaw and sideslip.
2. Statics (gravity on): the left-right halves carry equal loads and the pitch
   balance splits the chassis weight by ``b / (a + b)``: each front tyre carries
   ``g (m b / (2 L) + muf)``, each rear ``g (m a / (2 L) + mur)``; the axle is
   massless, so by virtual work the spring carries ``-(Z - mu g) / MR``
   (compression); the anti-roll bars and tie-rods carry nothing (symmetric load).
3. Wheel rates (no gravity, so no preload stiffness; chassis coordinates held): a
   single wheel moving ``z`` stores ``(kt + kw) z^2 / 2`` with
   ``kw = kf MR^2 + krf (z_b / 0.2)^2 - cfy beta s`` (the spring; the anti-roll bar
   twisted by its 0.2 m arm; the tyre's slip force ``cfy * steer`` working
   through the scrub); both wheels together do not twist the bar:
   ``kw = kf MR^2 - cfy beta s``.
4. Steady cornering with linear tyres: the steer ``delta`` is the lateral force
   ``cfy delta`` on each front tyre (inputs ``Y_lf``, ``Y_rf``), and the yaw rate
   per steer is the two-axle result ``u / (L + K u^2)`` with
   ``K = M (b'/Cf - a'/Cr) / L`` (``a_arm_checks.bicycle_yaw_gain``): at 1 m/s
   Ackermann's ``u / L`` (to 1e-6 with the ``K u^2`` correction); at 25 m/s the
   understeer gradient from the gains to 1e-3, the roll steer the bicycle leaves
   out: the bump steer ``beta = -0.0015`` rad/m is the same front and rear (one
   geometry, equal tracks), so in roll both axles steer alike and the yaw rate,
   which sees only their difference, feels what jacking makes of it.  The steady
   state is ``G(j w)`` at ``w = 1e-3`` rad/s (the real part is ``G(0)`` to
   ``(w / 8)^2`` for the slowest handling root near 8 1/s; at 1e-6 the solve with the
   free heading and position loses the digits).
5. The symbolic derivation (17 parameters, the one the checks above evaluate)
   equals the numeric one (slow test).
"""

from __future__ import annotations

import numpy as np
import pytest
from a_arm_checks import (
    assert_mirror_symmetric,
    bicycle_yaw_gain,
    compiled_matrices,
    five_link_motion,
    point_velocity,
    spring_rate_ratio,
)
from eom_checks import assert_symbolic_equals_numeric
from float_checks import assert_float_equals_exact
from sample_checks import transfer_of

import symeom
from symeom.models.builders import AArmGeometry
from symeom.models.eom_samples import full_car_a_arm as sample

D = {p.name: p.default for p in sample.PARAMETERS}


#: The symbolic parameters of the one derivation every test below evaluates.
SYMBOLIC = ("u", "kf", "kr", "cf", "cr", "krf", "krr", "kt", "m", "Ix", "Iy", "Iz", "cfy", "cry",
            "muf", "mur", "g")


@pytest.fixture(scope="module")
def eqs():
    return symeom.derive(sample.full_car_a_arm(symbolic=SYMBOLIC))


@pytest.fixture(scope="module")
def num(eqs):
    return eqs.compile()


def corner(front: bool) -> dict:
    """Motion ratios of a corner per unit rise of the wheel centre (chassis held)."""
    a, t = (D["a"], D["tf"]) if front else (-D["b"], D["tr"])
    r, y0 = D["r"], t / 2
    hp = {k: tuple(float(c) for c in v)
          for k, v in AArmGeometry.specification(r).placed(a, t).items()}
    tw = five_link_motion(hp)
    dz = point_velocity(tw, 0, (a, y0, r))[2]
    return {"MR": -spring_rate_ratio(tw, 0, hp) / dz,
            "z_b": point_velocity(tw, 0, (a, y0 - r / 2, r))[2] / dz,
            "beta": tw[5] / dz,
            "s": point_velocity(tw, 0, (a, y0, 0))[1] / dz}


def test_mirror_symmetry(eqs, num):
    for u in (5.0, 30.0):
        assert_mirror_symmetric(compiled_matrices(num, u=u), eqs.coordinates)


def test_static_loads_and_spring_preloads_by_hand(eqs):
    g, m, a, b = D["g"], D["m"], D["a"], D["b"]
    L = a + b
    pre = {k: float(sp_val[0].subs({s: D[s.name] for s in sp_val[0].free_symbols}))
           for k, sp_val in eqs.preloads.items() if len(sp_val) == 1}
    for side in ("L", "R"):
        for axle, share, mu, front in (("F", b, D["muf"], True), ("R", a, D["mur"], False)):
            c = side + axle
            Z = g * (m * share / (2 * L) + mu)
            assert pre[f"{c} tire, Z"] == pytest.approx(Z, rel=1e-12)
            assert pre[f"{c} spring"] == pytest.approx(-(Z - mu * g) / corner(front)["MR"],
                                                       rel=1e-9)
            assert abs(pre[f"{c} Tie-rod"]) < 1e-9 * Z
    assert abs(pre["F anti-roll"]) < 1e-9 and abs(pre["R anti-roll"]) < 1e-9


@pytest.mark.parametrize("front", [True, False])
def test_wheel_rates_by_hand(eqs, num, front):
    n = compiled_matrices(num, g=0.0)
    c = eqs.coordinates
    left, right = ("LF", "RF") if front else ("LR", "RR")
    i, j = c.index(f"{left}_wheel_x"), c.index(f"{right}_wheel_x")
    kt, ks, kbar, cy = D["kt"], D["kf" if front else "kr"], D["krf" if front else "krr"], \
        D["cfy" if front else "cry"]
    z_per_q = n["Cq"][eqs.outputs.index(f"Z_{left.lower()}"), i] / kt  # the wheel's rise
    k = corner(front)
    K = n["K"]
    single = K[i, i] / z_per_q ** 2 - kt
    both = (K[i, i] + 2 * K[i, j] + K[j, j]) / (2 * z_per_q ** 2) - kt
    tyre = -cy * k["beta"] * k["s"]
    assert single == pytest.approx(ks * k["MR"] ** 2 + kbar * (k["z_b"] / 0.2) ** 2 + tyre,
                                   rel=1e-9)
    assert both == pytest.approx(ks * k["MR"] ** 2 + tyre, rel=1e-9)


def yaw_gain(eqs, num, u):
    """Steady yaw rate [rad/s] per front steer angle [rad]: the lateral forces cfy * delta."""
    G = transfer_of(compiled_matrices(num, u=u), 1e-3j).real
    r = eqs.outputs.index("r")
    per_newton = G[r, eqs.inputs.index("Y_lf")] + G[r, eqs.inputs.index("Y_rf")]
    return D["cfy"] * per_newton * np.pi / 180  # the sensor reads deg/s


def test_steady_cornering_ackermann_and_understeer(eqs, num):
    hand = dict(m=D["m"], muf=D["muf"], mur=D["mur"], a=D["a"], b=D["b"], Cf=2 * D["cfy"],
                Cr=2 * D["cry"])
    L = D["a"] + D["b"]
    assert yaw_gain(eqs, num, 1.0) == pytest.approx(bicycle_yaw_gain(1.0, **hand), rel=1e-6)
    assert yaw_gain(eqs, num, 1.0) == pytest.approx(1.0 / L, rel=2e-3)  # Ackermann
    u = 25.0
    K_model = (u / yaw_gain(eqs, num, u) - L) / u ** 2
    K_hand = (u / bicycle_yaw_gain(u, **hand) - L) / u ** 2
    assert K_hand > 0  # understeer: the front tyres carry more load per unit cornering stiffness
    assert K_model == pytest.approx(K_hand, rel=1e-3)


@pytest.fixture(scope="module")
def exact_numeric():
    return symeom.derive(sample.full_car_a_arm())


@pytest.mark.slow
def test_symbolic_equals_numeric(eqs, exact_numeric):
    assert_symbolic_equals_numeric(eqs, exact_numeric)


@pytest.mark.slow
def test_float_path_equals_exact_path(exact_numeric):
    """``derive_numeric`` equals the exact path (matrices, roots, every preload) and gives
    the hand loads of check 2: the statically indeterminate car (four tyres, four springs,
    two anti-roll bars on a free chassis) once had its float preloads off by 4 %."""
    num = symeom.derive_numeric(sample.full_car_a_arm())
    assert_float_equals_exact(exact_numeric, num)
    g, m, a, b = D["g"], D["m"], D["a"], D["b"]
    for c in ("LF", "RF", "LR", "RR"):
        front = c[1] == "F"
        Z = g * (m * (b if front else a) / (2 * (a + b)) + (D["muf"] if front else D["mur"]))
        assert num.preloads[f"{c} tire, Z"][0] == pytest.approx(Z, rel=1e-9)
    for bar in ("F anti-roll", "R anti-roll"):
        assert abs(num.preloads[bar][0]) < 1e-9 * Z


def test_zero_speed_refused():
    with pytest.raises(symeom.ModelError, match="tire, Y"):
        sample.full_car_a_arm(u=0.0)
