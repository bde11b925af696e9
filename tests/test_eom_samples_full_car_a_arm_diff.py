"""EoM_samples' full car with A-arms and open differentials (``input_ex_full_car_A_arm_diff``).

One numeric derivation (about 40 s: a slow module), with a spin sensor per wheel
added (outputs do not change M, C, K): each wheel's spin about y relative to the
chassis, on the same line sense as the axle-speed sensors.  Corner kinematics:
``a_arm_checks.a_arm_motion`` (NumPy, the hard points of the specification).

1. Symmetry: ``P X P = X`` for M, C, K (``a_arm_checks.mirror_map``).
2. Statics: each front tyre carries ``g (m b / (2 L) + muf)``, each rear
   ``g (m a / (2 L) + mur)``; by virtual work over the corner's freedom the spring
   carries ``T = (Z z_w' - mu g z_u') / l'`` (``z_u'`` the upright's mass centre 0.1 m
   inboard of the wheel centre); the anti-roll bars, the differentials' gears and the
   tyres' longitudinal points carry nothing.
3. Open differential: the carrier turns at the half sum of the side gears, and the
   side gears with the wheels (plunge and CV joints pass the spin): for every state
   the axle speed reads ``(w_left + w_right) / 2`` of the wheels' spin sensors.

Steady cornering is checked on ``full_car_a_arm`` (the same hard points).  Here the
yaw gain at 22.4 m/s is the two-axle model's to 1e-4 with the wheels' spin inertia
``Iw = 0`` but 1.2e-3 above it with the default 1.75 kg m^2 (the spinning wheels'
gyroscopic couples in the turn), which is not derived by hand here, so not
asserted.
"""

from __future__ import annotations

import pytest
from a_arm_checks import a_arm_motion, assert_mirror_symmetric, point_velocity, spring_rate_ratio
from float_checks import assert_float_equals_exact
from sample_checks import matrices

import symeom
from symeom import Sensor
from symeom.models.builders import AArmGeometry
from symeom.models.eom_samples import full_car_a_arm_diff as sample

pytestmark = pytest.mark.slow

D = {p.name: p.default for p in sample.PARAMETERS}


def car():
    """The sample with a spin sensor per wheel."""
    s = sample.full_car_a_arm_diff()
    for c, x, y in (("LF", D["a"], D["tf"] / 2), ("RF", D["a"], -D["tf"] / 2),
                    ("LR", -D["b"], D["tr"] / 2), ("RR", -D["b"], -D["tr"] / 2)):
        s.add(Sensor(f"{c} spin", (f"{c} Wheel+hub", "Chassis"),
                     ((x, y, D["r"]), (x, y - 0.1, D["r"])), twist=True, order=2,
                     units="rad/s"))
    return s


@pytest.fixture(scope="module")
def eqs():
    return symeom.derive(car())


def test_float_path_equals_exact_path(eqs):
    """``derive_numeric`` equals the exact path (matrices, roots, every preload) and gives
    the hand tyre loads: it once gave 8306 / 1119 N front tyres and an unstable root at
    +0.20 1/s on this statically indeterminate car.

    The free car's zero roots are compared by count up to 1e-3 of the spectral radius
    (70 1/s): in exact arithmetic zero is a four-fold root (two Jordan chains, see
    ``test_heading_is_a_steady_state``); in floats, of either path, that defective
    cluster splits by a root of the rounding, to about 0.0055 1/s (8e-5 of the
    radius, too near the default 1e-4), while the next root is at 6.5 1/s."""
    num = symeom.derive_numeric(car())
    assert_float_equals_exact(eqs, num, zero_roots=1e-3)
    g, m, a, b = D["g"], D["m"], D["a"], D["b"]
    for c in ("LF", "RF", "LR", "RR"):
        front = c[1] == "F"
        Z = g * (m * (b if front else a) / (2 * (a + b)) + (D["muf"] if front else D["mur"]))
        assert num.preloads[f"{c} Tire Z"][0] == pytest.approx(Z, rel=1e-9)


@pytest.fixture(scope="module")
def n(eqs):
    return matrices(eqs)


def test_mirror_symmetry(eqs, n):
    assert_mirror_symmetric(n, eqs.coordinates)


def corner(front: bool) -> dict:
    a, t = (D["a"], D["tf"]) if front else (-D["b"], D["tr"])
    r, y0 = D["r"], t / 2
    hp = {k: tuple(float(c) for c in v)
          for k, v in AArmGeometry.specification(r).placed(a, t).items()}
    tw = a_arm_motion(hp)
    return {"dz": point_velocity(tw, 1, (a, y0, r))[2],
            "dz_upright": point_velocity(tw, 1, (a, y0 - 0.1, r))[2],
            "dl": spring_rate_ratio(tw, 0, hp)}


def test_static_loads_and_spring_preloads_by_hand(eqs):
    pre = {k: float(v[0]) for k, v in eqs.preloads.items() if len(v) == 1}
    g, m, a, b = D["g"], D["m"], D["a"], D["b"]
    L = a + b
    for c in ("LF", "LR", "RF", "RR"):
        front = c[1] == "F"
        mu = D["muf"] if front else D["mur"]
        Z = g * (m * (b if front else a) / (2 * L) + mu)
        assert pre[f"{c} Tire Z"] == pytest.approx(Z, rel=1e-12)
        k = corner(front)
        T = (Z * k["dz"] - mu * g * k["dz_upright"]) / k["dl"]
        assert pre[f"{c} Suspension spring"] == pytest.approx(T, rel=1e-9)
        assert abs(pre[f"{c} Tire X"]) < 1e-9 * Z and abs(pre[f"{c} Diff gear"]) < 1e-9 * Z
    assert abs(pre["Front Anti-roll bar"]) < 1e-9 and abs(pre["Rear anti-roll bar"]) < 1e-9


@pytest.mark.parametrize("axle, left, right", [("Front", "LF", "RF"), ("Rear", "LR", "RR")])
def test_open_differential_speed_split(eqs, n, axle, left, right):
    row = {o: i for i, o in enumerate(eqs.outputs)}
    for name in ("Cq", "Cv", "Ca"):
        C = n[name]
        carrier = C[row[f"{axle}_axle_speed"]]
        half_sum = (C[row[f"{left}_spin"]] + C[row[f"{right}_spin"]]) / 2
        scale = max(abs(C[row[f"{left}_spin"]]).max(), 1e-300)
        assert abs(carrier - half_sum).max() <= 1e-9 * scale, name
    assert abs(n["Cv"][row[f"{left}_spin"]]).max() > 0  # the wheels do spin



def test_heading_is_a_steady_state(eqs):
    """By hand: at a constant heading ``psi`` the car drives straight along it, ``y' = u
    psi``: nothing deflects and no tyre slips, so the rigid yaw ``w`` (the chassis' yaw 1,
    each upright's ``x`` ``-y_u``: its centre at ``y_u = +-0.8`` m) with the lateral
    velocity ``u`` satisfies ``K w + u C e_y = 0``, and ``K e_y = 0`` (the lateral
    position is free): a Jordan chain of length 2 at zero, exactly.  With the free
    rolling ``x`` (``K`` annihilates the car's rigid translation along x, whose ``C``
    is zero) zero is a four-fold root: the exact state matrix has nullities 2 and 4 of
    ``A`` and ``A^2``.  The massless lower A-arms, declared at rest, once broke the
    chain (their dampers saw the chassis pass at ``u``: a root at +9.2e-6 1/s)."""
    import sympy as sp
    from sympy.polys.matrices import DomainMatrix

    q = eqs.coordinates
    u = sp.nsimplify(D["u"])
    w = sp.zeros(len(q), 1)
    w[q.index("Chassis_yaw")] = 1
    for c, side in (("LF", 1), ("LR", 1), ("RF", -1), ("RR", -1)):
        w[q.index(f"{c}_Upright_x")] = -side * (sp.nsimplify(D["tf"]) / 2 - sp.Rational(1, 10))
    ey = sp.zeros(len(q), 1)
    ey[q.index("Chassis_y")] = 1
    assert (eqs.K * ey).is_zero_matrix
    assert (eqs.K * w + u * eqs.C * ey).is_zero_matrix
    n = len(q)
    field = [DomainMatrix.from_Matrix(m).to_field() for m in (eqs.M, eqs.C, eqs.K)]
    Mi = field[0].inv()
    zero, one = (DomainMatrix.from_Matrix(m).to_field() for m in (sp.zeros(n, n), sp.eye(n)))
    A = zero.hstack(one).vstack((-(Mi * field[2])).hstack(-(Mi * field[1])))
    assert [2 * n - (A ** k).rank() for k in (1, 2, 3)] == [2, 4, 4]
