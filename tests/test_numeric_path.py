"""The float path (:func:`symeom.numeric.derive_numeric`) against the exact path.

Two independent computations of the same equations (the exact path reduces in
exact rational arithmetic, ``symeom.derive``; the float path in NumPy with its
own partition, statics, Hessians, massless and nonholonomic reductions), compared
by the rules of ``float_checks.assert_same`` (names and order of the signals,
the matrices to 1e-12, the eigenvalues to 1e-10 of the spectral radius, defective
zero clusters by count) for every example of EoM's suite and the thesis models;
every other installed model: ``test_numeric_path_all_models.py``.

And for bad input the same errors as the exact path (cases of
``tests/test_errors.py`` and ``tests/test_core_reduction.py``).
"""

from __future__ import annotations

import importlib
import warnings

import numpy as np
import pytest
import sympy as sp
from float_checks import assert_same

import symeom
from symeom import Body, FlexPoint, RigidPoint, System
from symeom.models.eom_examples import EXAMPLES
from symeom.numeric import derive_numeric

SAMPLES = {
    "quarter_car": {}, "bounce_pitch": {}, "half_car": {}, "yaw_plane": {}, "shimmy": {},
    "smd": {}, "smd_wing": {}, "half_car_wings": {}, "bicycle": {},
}


def _example(name):
    return getattr(importlib.import_module(f"symeom.models.eom_examples.{name}"), name)


@pytest.mark.parametrize("name", EXAMPLES)
def test_examples_float_path_equals_exact_path(name):
    system = _example(name)()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", symeom.ModelWarning)
        exact = symeom.derive(system, convention="eom")
        num = derive_numeric(system, convention="eom")
    assert_same(exact, num)


@pytest.mark.parametrize("name", ["truck_trailer", "bicycle_rider", "disk", "wing"])
def test_moving_examples_in_the_consistent_convention(name):
    """Bodies moving at the nominal speed: the consistent convention's velocity rows."""
    system = _example(name)()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", symeom.ModelWarning)
        assert_same(symeom.derive(system), derive_numeric(system))


@pytest.mark.parametrize("name", sorted(SAMPLES))
def test_samples_float_path_equals_exact_path(name):
    build = getattr(importlib.import_module(f"symeom.models.{name}"), name)
    system = build(symbolic=(), **SAMPLES[name])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", symeom.ModelWarning)
        exact = symeom.derive(system)
        num = derive_numeric(system)
    assert_same(exact, num)


@pytest.mark.parametrize("coordinates", ["joints", ["chassis_z", "chassis_pitch",
                                                     "front_unsprung_z", "rear_unsprung_z"]])
def test_chosen_coordinates(coordinates):
    """Coordinates given by name and the joint coordinates, both conventions."""
    from symeom.models.half_car import half_car

    system = half_car(symbolic=())
    for convention in ("consistent", "eom"):
        assert_same(symeom.derive(system, convention, coordinates=coordinates),
                    derive_numeric(system, convention, coordinates=coordinates))


def test_bicycle_in_joint_coordinates_and_combined_coordinate():
    """The Whipple bicycle in joint coordinates (a nonholonomic reduction), and a
    combination of coordinates for the half car."""
    from symeom.models.bicycle import bicycle
    from symeom.models.half_car import half_car

    bike = bicycle(symbolic=())
    assert_same(symeom.derive(bike, coordinates="joints"),
                derive_numeric(bike, coordinates="joints"))
    car = half_car(symbolic=())
    coords = [("heave", {"chassis_z": 1, "front_unsprung_z": sp.Rational(1, 2)}),
              "chassis_pitch", "front_unsprung_z", "rear_unsprung_z"]
    assert_same(symeom.derive(car, coordinates=coords), derive_numeric(car, coordinates=coords))


def test_numeric_equations_print_decimals_and_compile_at_once():
    from symeom.models.quarter_car import quarter_car

    num = derive_numeric(quarter_car(symbolic=()))
    text = num.to_markdown()
    assert "| `sprung_z_dot` |" in text and "/" not in text.split("**M**")[1]
    model = num.compile()
    assert model.parameter_names == ()
    A = model.state_space().A
    assert A.shape == (4, 4)
    # the quarter car's sprung-mass row of A: -(ks) / ms on the sprung displacement
    assert np.isclose(A[2, 0], -num.K[0, 0] / num.M[0, 0])


# ------------------------------------------------------------------ bad input
def _block(mass=1.0):
    s = System("block")
    s.add(Body("block", mass=mass, inertia=(1.0, 1.0, 1.0), location=(0, 0, 1)))
    return s


def _slider(s, name="slider"):
    s.add(RigidPoint(name, ("block", "ground"), (0, 0, 1), 2, 3, axis=(0, 0, 1)))


def _spring(s):
    s.add(FlexPoint("spring", ("block", "ground"), (0, 0, 0.5), 1, 0, axis=(0, 0, 1),
                    stiffness=(100.0, 0), damping=(2.0, 0)))


def _redundant():
    s = _block()
    _slider(s)
    _slider(s, "second slider")
    _spring(s)
    return s


def _unbalanced():
    from symeom import weight

    s = _block()
    s.add(RigidPoint("guide", ("block", "ground"), (0, 0, 1), 2, 3, axis=(0, 0, 1)))
    s.add(weight(s["block"], 9.81))
    return s


def _free_node():
    s = _block()
    _slider(s)
    _spring(s)
    s.add(Body("node", mass=0, location=(0, 0, 2)))
    s.add(RigidPoint("node slider", ("node", "ground"), (0, 0, 2), 2, 3, axis=(0, 0, 1)))
    return s


def _no_inertia():
    """A point mass free in x and pitch, in the coordinates x + pitch and x - pitch: the
    mass matrix m/4 [[1, 1], [1, 1]] is singular with no zero row (not a massless one)."""
    s = System("point")
    s.add(Body("block", mass=1.0, location=(0, 0, 1)))
    s.add(RigidPoint("slide", ("block", "ground"), (0, 0, 1), 2, 0, axis=(1, 0, 0)))
    s.add(RigidPoint("hinge", ("block", "ground"), (0, 0, 1), 0, 2, axis=(0, 1, 0)))
    return s


SUM_DIFFERENCE = [("s", {"block_x": 1, "block_pitch": 1}),
                  ("d", {"block_x": 1, "block_pitch": -1})]


@pytest.mark.parametrize("build, kwargs, error, match", [
    (_redundant, {}, symeom.RedundantConstraintError, r"'second slider'.*repeat"),
    (lambda: (lambda s: (_slider(s), _spring(s), s)[-1])(_block()), {"coordinates": ["block_x"]},
     symeom.ContradictoryConstraintError, "not independent"),
    (_unbalanced, {}, symeom.StaticEquilibriumError, "block_z"),
    (_free_node, {}, symeom.UnderconstrainedError, r"'node'.*massless"),
    (_no_inertia, {"coordinates": SUM_DIFFERENCE}, symeom.SingularMassError,
     r"mass matrix is singular along 's'"),
], ids=["redundant", "contradictory", "unbalanced", "massless", "singular mass"])
def test_same_errors_as_the_exact_path(build, kwargs, error, match):
    with pytest.raises(error, match=match):
        symeom.derive(build(), **kwargs)
    with pytest.raises(error, match=match):
        derive_numeric(build(), **kwargs)


def test_rank_decisions_do_not_depend_on_the_scale():
    """A 1e-10 kg block on a 1e8 N/m spring: the float path's rank decisions are
    equilibrated, so the tiny mass is a mass (not a zero) and the roots are sqrt(k/m)."""
    s = System("tiny")
    s.add(Body("block", mass=1e-10, inertia=(1e-12, 1e-12, 1e-12), location=(0, 0, 1)))
    s.add(RigidPoint("slider", ("block", "ground"), (0, 0, 1), 2, 3, axis=(0, 0, 1)))
    s.add(FlexPoint("spring", ("block", "ground"), (0, 0, 0.5), 1, 0, axis=(0, 0, 1),
                    stiffness=(1e8, 0)))
    ev = derive_numeric(s).eigenvalues()
    assert np.allclose(np.sort(np.abs(ev.imag)), [1e9, 1e9], rtol=1e-12)


def test_symbols_are_refused_by_name():
    from symeom.models.quarter_car import quarter_car

    with pytest.raises(symeom.ModelError, match=r"needs numbers.*\bks\b"):
        derive_numeric(quarter_car(symbolic=("ks",)))


# ------------------------------------------------------------------ floats in the exact path
def test_floats_stay_floats_until_an_item_takes_them():
    """``sympy.sin`` of a float parameter is a number: no ``sin(3141592653589793/10**16)``
    in the bicycle's matrices; an exact input (``sympy.pi / 10``) stays exact."""
    from symeom.models.eom_examples import bicycle_rider as bike

    eqs = symeom.derive(bike.bicycle_rider(), convention="eom")
    # numbers only (the lengths of lines between float-built points are square roots)
    assert all(e.is_number and not e.atoms(sp.Function) for m in eqs.matrices().values()
               for e in m)
    assert eqs.M.is_zero_matrix is False and all(e.is_Rational for e in eqs.M)
    p = symeom.ParameterSet(bike.PARAMETERS, (), {"lam": sp.pi / 10, "w": sp.Rational(51, 50),
                                                  "g": 9.81}, "bicycle_rider")
    assert sp.sin(p["lam"]) == sp.sqrt(5) / 4 - sp.Rational(1, 4)  # exact, not a float
    assert p["w"] == sp.Rational(51, 50) and isinstance(p["g"], sp.Float)


def test_exact_float_reads_decimals_and_keeps_float_precision():
    """The door rule: a decimal is its decimal, also after float arithmetic; other
    floats become a short rational within 8 ulps."""
    import math

    from symeom.parameters import exact_float

    assert exact_float(1.189) == sp.Rational(1189, 1000)
    assert exact_float(1.189 + 0.3) == sp.Rational(1489, 1000)  # 1.4889999999999999 in floats
    assert exact_float(0.1 + 0.2) == sp.Rational(3, 10)
    assert exact_float(-2.5e-7) == sp.Rational(-1, 4000000)
    for x in (math.sin(math.pi / 10), 16975 / 9.81, math.e * 1e-7, -math.pi * 1e9):
        r = exact_float(x)
        assert abs(float(r) - x) <= 8 * math.ulp(x)
        assert r.q < 1e12  # not the 17-digit decimal
