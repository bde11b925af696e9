"""Issue 12: nonsense is refused at the door with a ModelError naming the item and field.

Each case here was accepted silently, or failed deep inside SymPy/NumPy, before the
checks of ``symeom.items._base`` / ``symeom.parameters``.  Every test asserts the error
class and that the message names the item (or model) and the field.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

import symeom
from symeom import (
    Actuator,
    Beam,
    Body,
    FlexPoint,
    Load,
    RigidPoint,
    Sensor,
    Spring,
    System,
    Wing,
    weight,
)
from symeom.errors import (
    DuplicateNameError,
    FieldError,
    GeometryError,
    InertiaError,
    ModelError,
    NonFiniteError,
    ParameterError,
    UnderconstrainedError,
)
from symeom.models.half_car import half_car
from symeom.models.quarter_car import quarter_car

NAN, INF = float("nan"), float("inf")


def _block(**body) -> System:
    s = System("test")
    b = s.add(Body("block", **{"mass": 1.0, "location": (0, 0, 1), **body}))
    s.add(RigidPoint("slider", (b, "ground"), (0, 0, 1), forces=2, moments=3, axis=(0, 0, 1)))
    s.add(Spring("spring", (b, "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=10))
    return s


# ----------------------------------------------------------- nonsense accepted silently
def test_string_mass_is_refused_not_parsed():
    with pytest.raises(FieldError, match=r"'block'.*mass must be a real number.*string 'abc'.*"
                                         r"not parsed.*sympy.Symbol\('abc'"):
        Body("block", mass="abc")


def test_string_expression_is_never_evaluated():
    """A string is refused before anything could parse (and so run) it."""
    with pytest.raises(FieldError, match=r"'coil'.*stiffness.*string.*not parsed"):
        Spring("coil", ("a", "ground"), ((0, 0, 1), (0, 0, 0)),
               stiffness="__import__('os').getpid()")
    with pytest.raises(FieldError, match=r"'block'.*location\[2\].*string '1'"):
        Body("block", mass=1, location=(0, 0, "1"))


def test_string_through_a_model_keyword():
    with pytest.raises(ParameterError, match=r"'half_car'.*parameter 'kf'.*string 'stiff'"):
        half_car(kf="stiff")


def test_inertia_violating_the_triangle_inequality():
    """Principal moments of any body satisfy Izz <= Ixx + Iyy (sum of r^2 terms)."""
    with pytest.raises(InertiaError, match=r"'block'.*triangle inequality.*3 > 1 \+ 1"):
        Body("block", mass=1, inertia=(1, 1, 3))
    # with a product: [[2, -1, 0], [-1, 2, 0], [0, 0, 4.5]] has principal moments
    # (1, 3, 4.5), and 4.5 > 1 + 3 although the diagonal (2, 2, 4.5) looks fine
    with pytest.raises(InertiaError, match=r"'block'.*triangle"):
        Body("block", mass=1, inertia=(2, 2, 4.5), products=(1, 0, 0))
    # the thin disc (equality) and planar inertias with zero moments stay legal
    Body("disc", mass=1, inertia=(1, 1, 2))
    Body("chassis", mass=1, inertia=(0, 3267.0, 0))
    a, b = sp.symbols("a b", positive=True)
    with pytest.raises(InertiaError, match=r"'block'.*triangle"):
        Body("block", mass=1, inertia=(a, b, a + b + 1))


def test_negative_air_density():
    with pytest.raises(ModelError, match=r"'wing'.*negative air density rho -1.23"):
        Wing("wing", "block", (0, 0, 1), 1.0, 0.2, rho=-1.23)
    with pytest.raises(ModelError, match=r"'wing'.*negative air density"):
        Wing.flat_plate("wing", "block", (0, 0, 1), 1.0, 0.2, -0.05, rho=-1.0)


def test_mass_symbol_declared_negative():
    m = sp.Symbol("m", negative=True)
    with pytest.raises(InertiaError, match=r"'block'.*negative mass m.*assumptions"):
        Body("block", mass=m)
    with pytest.raises(InertiaError, match=r"'block'.*moment of inertia Iyy"):
        Body("block", mass=1, inertia=(0, -sp.Symbol("I", positive=True), 0))
    with pytest.raises(InertiaError, match=r"'beam'.*negative mass_per_length"):
        Beam("beam", ("a", "b"), ((0, 0, 0), (1, 0, 0)), (1, 1), (0, 0, 1),
             mass_per_length=m)


def test_boolean_field_given_a_symbol():
    t = sp.Symbol("t")
    with pytest.raises(FieldError, match=r"'coil'.*twist must be True or False, got t"):
        Spring("coil", ("a", "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=1, twist=t)
    with pytest.raises(FieldError, match=r"'push'.*twist"):
        Actuator("push", ("a", "ground"), ((0, 0, 1), (0, 0, 0)), twist="yes")
    with pytest.raises(FieldError, match=r"'z'.*twist"):
        Sensor("z", ("a", "ground"), ((0, 0, 1), (0, 0, 0)), twist=2)
    with pytest.raises(FieldError, match=r"'w'.*static_load"):
        Wing.flat_plate("w", "a", (0, 0, 0), 1.0, 0.2, static_load=t)
    assert Spring("c", ("a", "ground"), ((0, 0, 1), (0, 0, 0)), 1, twist=1).twist is True


# -------------------------------------------------------------- deep SymPy/NumPy errors
@pytest.mark.parametrize("bad", [NAN, INF, -INF, np.float64("nan"), sp.nan, sp.oo, sp.zoo])
def test_non_finite_fields(bad):
    with pytest.raises(NonFiniteError, match=r"'block'.*mass is not finite"):
        Body("block", mass=bad)
    with pytest.raises(NonFiniteError, match=r"'coil'.*stiffness is not finite"):
        Spring("coil", ("a", "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=bad)
    with pytest.raises(NonFiniteError, match=r"'block'.*location\[1\] is not finite"):
        Body("block", mass=1, location=(0, bad, 0))
    with pytest.raises(NonFiniteError, match=r"'wing'.*span is not finite"):
        Wing("wing", "a", (0, 0, 0), bad, 0.2)
    with pytest.raises(NonFiniteError, match=r"'wing'.*derivatives\['CZw'\] is not finite"):
        Wing("wing", "a", (0, 0, 0), 1.0, 0.2, derivatives={"CZw": bad})
    with pytest.raises(NonFiniteError, match=r"'push'.*gain is not finite"):
        Actuator("push", ("a", "ground"), ((0, 0, 1), (0, 0, 0)), gain=bad)
    with pytest.raises(NonFiniteError, match=r"'bush'.*damping\[1\] is not finite"):
        FlexPoint("bush", ("a", "ground"), (0, 0, 0), 3, 3, damping=(1, bad))


def test_non_finite_model_keyword():
    with pytest.raises(NonFiniteError, match=r"'quarter_car'.*parameter 'ks' is not finite"):
        quarter_car(ks=NAN)
    with pytest.raises(NonFiniteError, match=r"'quarter_car'.*parameter 'ms' is not finite"):
        quarter_car(symbolic=("ms",), ms=INF)


def test_complex_stiffness():
    with pytest.raises(FieldError, match=r"'coil'.*stiffness.*complex number \(35000\+5000j\)"):
        Spring("coil", ("a", "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=35000 + 5000j)
    with pytest.raises(FieldError, match=r"'coil'.*stiffness.*complex value"):
        Spring("coil", ("a", "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=1 + sp.I)
    with pytest.raises(ParameterError, match=r"'half_car'.*parameter 'kf'.*complex"):
        half_car(kf=35000 + 5000j)


def test_full_inertia_matrix_where_three_moments_are_expected():
    J = [[1, 0, 0], [0, 2, 0], [0, 0, 2.5]]
    with pytest.raises(GeometryError, match=r"'block'.*inertia must be a 3-vector.*matrix.*"
                                            r"three moments"):
        Body("block", mass=1, inertia=J)
    with pytest.raises(GeometryError, match=r"'block'.*inertia must be a 3-vector, got a 3x3"):
        Body("block", mass=1, inertia=np.array(J))
    with pytest.raises(GeometryError, match=r"'block'.*inertia must be a 3-vector, got a 3x3"):
        Body("block", mass=1, inertia=sp.Matrix(J))


def test_s_mtx_of_the_wrong_size():
    with pytest.raises(FieldError, match=r"'bush'.*s_mtx must be 2x2 \(forces \+ moments = "
                                         r"2\), got 3x3"):
        FlexPoint("bush", ("a", "ground"), (0, 0, 0), forces=2, moments=0, axis=(0, 0, 1),
                  s_mtx=np.eye(3))
    with pytest.raises(FieldError, match=r"'bush'.*d_mtx must be 1x1"):
        FlexPoint("bush", ("a", "ground"), (0, 0, 0), forces=1, moments=0, axis=(0, 0, 1),
                  d_mtx=[[1, 2]])
    ok = FlexPoint("bush", ("a", "ground"), (0, 0, 0), 1, 1, axis=(0, 0, 1),
                   s_mtx=[[1, 0.5], [0.5, 2]])
    assert ok.s_mtx == sp.Matrix([[1, sp.Rational(1, 2)], [sp.Rational(1, 2), 2]])


def test_mass_given_as_a_numpy_array():
    with pytest.raises(FieldError, match=r"'block'.*mass.*array of shape \(1,\)"):
        Body("block", mass=np.array([5.0]))
    assert Body("block", mass=np.array(5.0)).mass == 5  # a 0-d array is a number
    assert Body("block", mass=np.float32(2.5)).mass == sp.Rational(5, 2)
    with pytest.raises(FieldError, match=r"'block'.*mass.*list"):
        Body("block", mass=[5.0])


def test_weight_with_a_two_component_gravity():
    b = Body("block", mass=2)
    with pytest.raises(GeometryError, match=r"'block weight'.*g must have 3 components, got 2"):
        weight(b, g=(0, 9.81))
    w = weight(b, g=(0, 0, -9.81))
    assert list(w.force) == [0, 0, -2 * sp.Rational(981, 100)]
    with pytest.raises(FieldError, match=r"'block weight'.*g.*string"):
        weight(b, g="9.81")


def test_boolean_and_string_are_not_numbers():
    with pytest.raises(FieldError, match=r"'block'.*mass.*boolean True"):
        Body("block", mass=True)
    with pytest.raises(FieldError, match=r"'load'.*force\[0\].*string"):
        Load("load", "block", force=("1", 0, 0))


def test_massless_body_whose_name_is_a_prefix_of_another():
    """The error names the massless body 'arm_upper', not the massive 'arm' whose name is
    a prefix of it (before: 'the system has no mass', naming nothing)."""
    s = System("t")
    s.add(Body("arm", mass=1, inertia=(1, 1, 1), location=(0, 0, 1)))
    s.add(Body("arm_upper", mass=0, location=(0, 0, 2)))
    s.add(RigidPoint("weld", ("arm", "ground"), (0, 0, 1), 3, 3))
    s.add(RigidPoint("pin", ("arm_upper", "ground"), (0, 0, 2), 3, 2, axis=(0, 0, 1)))
    with pytest.raises(UnderconstrainedError, match=r"'arm_upper'.*massless.*arm_upper_yaw"):
        symeom.derive(s)


# --------------------------------------------------------------- names after sanitising
def test_bodies_whose_names_collide_after_sanitising():
    s = System("t")
    s.add(Body("front wheel", mass=1))
    with pytest.raises(DuplicateNameError, match=r"'front wheel' and 'front-wheel'.*"
                                                 r"front_wheel_x"):
        s.add(Body("front-wheel", mass=1))


def test_sensors_whose_names_collide_after_sanitising():
    s = System("t")
    s.add(Body("block", mass=1))
    s.add(Sensor("z pos", ("block", "ground"), ((0, 0, 1), (0, 0, 0))))
    with pytest.raises(DuplicateNameError, match=r"sensors 'z pos' and 'z-pos'.*'z_pos'"):
        s.add(Sensor("z-pos", ("block", "ground"), ((0, 0, 1), (0, 0, 0))))
    s.add(Actuator("z-pos", ("block", "ground"), ((0, 0, 1), (0, 0, 0))))  # an input: fine
    with pytest.raises(DuplicateNameError, match=r"actuators 'z-pos' and 'z.pos'"):
        s.add(Actuator("z.pos", ("block", "ground"), ((0, 0, 1), (0, 0, 0))))


def test_legal_values_are_unchanged():
    """The checks refuse nonsense only: exact conversion of the usual values."""
    b = Body("block", mass=1.189, inertia=(1, 2, 2.5), location=(0, 0, sp.Symbol("h")))
    assert b.mass == sp.Rational(1189, 1000)
    assert b.location[2] == sp.Symbol("h")
    assert math.isclose(float(symeom.derive(_block()).K[0, 0]), 10.0)


# ------------------------------------------------------------------------ Equations.subs
@pytest.fixture(scope="module")
def block_with_assumptions():
    """m x'' + k x = 0 with m, k positive symbols and a gravity g that drops out of K."""
    m, k, g = sp.Symbol("m", positive=True), sp.Symbol("k", positive=True), sp.Symbol("g")
    s = System("block")
    b = s.add(Body("block", mass=m, location=(0, 0, 1)))
    s.add(weight(b, g))
    s.add(RigidPoint("slider", (b, "ground"), (0, 0, 1), forces=2, moments=3, axis=(0, 0, 1)))
    s.add(Spring("spring", (b, "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=k))
    return symeom.derive(s)


def test_subs_by_name_matches_symbols_with_assumptions(block_with_assumptions):
    eqs = block_with_assumptions
    assert eqs.subs({"m": 2}).M == sp.Matrix([[2]])  # before: silently unchanged (m)
    assert eqs.subs({sp.Symbol("k"): 3}).K == sp.Matrix([[3]])  # a Symbol without assumptions
    assert eqs.subs({"g": 9.81}).K == eqs.K  # the model's own symbol, dropped out: accepted


def test_subs_unknown_name_and_bad_value_raise(block_with_assumptions):
    with pytest.raises(ParameterError, match=r"model 'block'.*unknown symbol\(s\) mm.*"
                                             r"symbols are g, k, m"):
        block_with_assumptions.subs({"mm": 2})
    with pytest.raises(ParameterError, match=r"'m' must be a real number.*string '2'"):
        block_with_assumptions.subs({"m": "2"})
    with pytest.raises(NonFiniteError, match=r"'k' is not finite"):
        block_with_assumptions.subs({"k": NAN})
