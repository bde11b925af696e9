"""EoM_samples' full car with rack-and-pinion steering (``input_full_car_steering``), by hand.

Derived once, with the rack's slide ``Rack_y`` chosen as the steering coordinate
(so that the reflection y -> -y maps the coordinates onto themselves) and a
pinion-angle sensor added (outputs do not change M, C, K).  Corner kinematics:
``a_arm_checks.a_arm_motion`` (NumPy, from the hard points, chassis and rack held).

1. Symmetry: ``P X P = X`` for M, C, K: bounce, pitch and the wheels in phase do not
   couple with roll, yaw, sideslip and steering (the rack's slide and the pinion
   turn are antisymmetric).
2. Statics: ``a = b``, so every tyre carries ``g (m / 4 + mu)``; by virtual work
   over the corner's one freedom the spring carries ``T = (Z z_w' - mu g z_u') / l'``
   (tension positive; ``z_w'``, ``z_u'``, ``l'`` the rates of the wheel centre, the
   upright's mass centre 0.1 m inboard and the spring length).
3. Wheel rates without gravity, chassis and rack held: one wheel stores
   ``(kt + kw) z^2 / 2`` with ``kw = kf MR^2 + krf (z_d / 0.25)^2`` (the anti-roll
   arm is 0.25 m long, ``z_d`` the drop link's rise per wheel rise); both wheels
   together leave the bar untwisted, ``kw = kf MR^2``.
4. Steering ratio: the pinion (radius 0.01 m) moves the rack ``0.01`` m per rad; the
   tie-rod lies along y, so the rack's slide ``dy`` is the outer tie-rod end's
   sideways motion, and the upright turns about its kingpin axis ``k`` (lower to
   upper ball joint, both at x = 0): the end 0.1 m behind the kingpin moves
   sideways ``-0.1 k_z w`` for a turn ``w`` about ``k``, whose yaw is ``k_z w``: the
   road wheel steers ``-dy / 0.1``, whatever the kingpin's inclination.  Both wheels
   alike (parallel steer): ``delta / theta = -0.01 / 0.1 = -0.1``, a 10:1 ratio.
5. The symbolic derivation (the one the checks evaluate) equals the numeric one
   (slow test).
"""

from __future__ import annotations

import pytest
from a_arm_checks import (
    a_arm_motion,
    assert_mirror_symmetric,
    compiled_matrices,
    point_velocity,
    spring_rate_ratio,
)
from eom_checks import assert_symbolic_equals_numeric
from float_checks import assert_float_equals_exact

import symeom
from symeom import Sensor
from symeom.models.builders import AArmGeometry
from symeom.models.eom_samples import full_car_steering as sample

D = {p.name: p.default for p in sample.PARAMETERS}
SYMBOLIC = ("g", "kf", "kr", "krf", "krr", "kt")
COORDINATES = ["Chassis_x", "Chassis_y", "Chassis_z", "Chassis_roll", "Chassis_pitch",
               "Chassis_yaw", "Rack_y"] + [f"{c}_Upright_z" for c in ("LF", "LR", "RF", "RR")] \
    + [f"{c}_Wheelhub_pitch" for c in ("LF", "LR", "RF", "RR")]


def car(symbolic=()):
    s = sample.full_car_steering(symbolic=symbolic)
    x, z = s["Pinion housing"].location[0], s["Pinion housing"].location[2]
    s.add(Sensor("pinion angle", ("Chassis", "Pinion"), ((x, 0, z), (x + 0.1, 0, z)),
                 twist=True, units="rad"))
    return s


@pytest.fixture(scope="module")
def eqs():
    return symeom.derive(car(SYMBOLIC), coordinates=COORDINATES)


@pytest.fixture(scope="module")
def num(eqs):
    return eqs.compile()


def corner(front: bool) -> dict:
    a, t = (D["a"], D["tf"]) if front else (-D["b"], D["tr"])
    r, y0 = D["r"], t / 2
    hp = {k: tuple(float(c) for c in v)
          for k, v in AArmGeometry.steering(r).placed(a, t).items()}
    tw = a_arm_motion(hp)
    dz = point_velocity(tw, 1, (a, y0, r))[2]
    return {"dz": dz, "dz_upright": point_velocity(tw, 1, (a, y0 - 0.1, r))[2],
            "dl": spring_rate_ratio(tw, 0, hp),
            "z_d": point_velocity(tw, 0, hp["sle"])[2] / dz}


def test_mirror_symmetry(num):
    assert_mirror_symmetric(compiled_matrices(num), COORDINATES)


def test_static_loads_and_spring_preloads_by_hand(eqs):
    values = {p.symbol: p.default for p in eqs.parameters}
    pre = {k: float(v[0].xreplace(values)) for k, v in eqs.preloads.items() if len(v) == 1}
    g = D["g"]
    for c in ("LF", "LR", "RF", "RR"):
        mu = D["muf"] if c[1] == "F" else D["mur"]
        Z = g * (D["m"] / 4 + mu)
        assert pre[f"{c} Tire, Z"] == pytest.approx(Z, rel=1e-12)
        k = corner(c[1] == "F")
        T = (Z * k["dz"] - mu * g * k["dz_upright"]) / k["dl"]
        assert pre[f"{c} Suspension spring"] == pytest.approx(T, rel=1e-9)
    assert abs(pre["Front Anti-roll bar"]) < 1e-9 and abs(pre["Gear"]) < 1e-9


@pytest.mark.parametrize("front", [True, False])
def test_wheel_rates_by_hand(eqs, num, front):
    n = compiled_matrices(num, g=0.0)
    left, right = ("LF", "RF") if front else ("LR", "RR")
    i, j = COORDINATES.index(f"{left}_Upright_z"), COORDINATES.index(f"{right}_Upright_z")
    kt, ks, kbar = D["kt"], D["kf" if front else "kr"], D["krf" if front else "krr"]
    z_per_q = n["Cq"][eqs.outputs.index(f"Zs_{left.lower()}"), i] / kt
    k = corner(front)
    MR = k["dl"] / k["dz"]
    K = n["K"]
    single = K[i, i] / z_per_q ** 2 - kt
    both = (K[i, i] + 2 * K[i, j] + K[j, j]) / (2 * z_per_q ** 2) - kt
    assert single == pytest.approx(ks * MR ** 2 + kbar * (k["z_d"] / 0.25) ** 2, rel=1e-9)
    assert both == pytest.approx(ks * MR ** 2, rel=1e-9)


def test_steering_ratio_by_hand(eqs, num):
    Cq = compiled_matrices(num)["Cq"]
    rack = COORDINATES.index("Rack_y")
    pinion = Cq[eqs.outputs.index("pinion_angle"), rack]
    assert pinion == pytest.approx(1 / 0.01, rel=1e-12)  # rad per m of rack
    for wheel in ("δ_lf", "δ_rf"):
        assert Cq[eqs.outputs.index(wheel), rack] / pinion == pytest.approx(-0.1, rel=1e-9)
    for wheel in ("δ_lr", "δ_rr"):  # the rear tie-rods end on the chassis
        assert Cq[eqs.outputs.index(wheel), rack] == 0


@pytest.fixture(scope="module")
def exact_numeric():
    return symeom.derive(car(), coordinates=COORDINATES)


@pytest.mark.slow
def test_symbolic_equals_numeric(eqs, exact_numeric):
    assert_symbolic_equals_numeric(eqs, exact_numeric)


@pytest.mark.slow
def test_float_path_equals_exact_path(exact_numeric):
    """``derive_numeric`` equals the exact path (matrices, roots, every preload): it once
    refused this statically indeterminate car as 'unbalanced along some coordinate'."""
    num = symeom.derive_numeric(car(), coordinates=COORDINATES)
    assert_float_equals_exact(exact_numeric, num)
    for c in ("LF", "LR", "RF", "RR"):
        Z = D["g"] * (D["m"] / 4 + (D["muf"] if c[1] == "F" else D["mur"]))
        assert num.preloads[f"{c} Tire, Z"][0] == pytest.approx(Z, rel=1e-9)


def test_zero_speed_refused():
    with pytest.raises(symeom.ModelError, match="Tire, X"):
        sample.full_car_steering(u=0.0)
