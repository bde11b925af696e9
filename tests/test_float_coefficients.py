"""derive_float_coefficients: a model with a few symbols, float coefficients, against the
exact path (an independent derivation in exact rationals with the same symbols)."""

from __future__ import annotations

import warnings

import numpy as np
import sympy as sp

from symeom import Body, Parameter, RigidPoint, Spring, System, derive
from symeom.models.eom_examples.bicycle_rider import bicycle_rider
from symeom.models.eom_examples.yaw_plane import yaw_plane
from symeom.numeric import MATRIX_NAMES, derive_float_coefficients, derive_numeric


def _at(m: sp.Matrix, values: dict) -> np.ndarray:
    if not m.rows or not m.cols:
        return np.zeros(m.shape)
    return np.array(m.xreplace(values).evalf(), dtype=float)


def _assert_equal(exact, floats, points: list[dict], rtol: float = 1e-12) -> None:
    """Every matrix equal at every point, relative to the matrix's largest entry."""
    assert floats.coordinates == exact.coordinates and floats.speeds == exact.speeds
    for values in points:
        for name in MATRIX_NAMES:
            a, b = _at(getattr(exact, name), values), _at(getattr(floats, name), values)
            assert a.shape == b.shape, name
            scale = max(float(np.abs(a).max(initial=0.0)), 1e-300)
            assert np.abs(a - b).max(initial=0.0) <= rtol * scale, (name, values)


def test_bicycle_speed_symbolic_equals_exact():
    """The benchmark bicycle with only ``v`` symbolic: C is linear and K quadratic in v
    (gyroscopic and centrifugal terms), so the fit is exact; equal to the exact path's
    matrices at v = 0, 5 and 20 (outside the sampled range 1.25-20) and eigenvalues."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        exact = derive(bicycle_rider(symbolic=("v",)), convention="eom")
        floats = derive_float_coefficients(bicycle_rider(symbolic=("v",)), convention="eom")
    v = sp.Symbol("v", real=True)
    assert floats.K.free_symbols == {v} and floats.speed == "v"
    assert all(sp.degree(e, v) <= 2 for e in floats.K if e != 0)
    _assert_equal(exact, floats, [{v: 0.0}, {v: 5.0}, {v: 20.0}])
    speeds = np.array([0.5, 5.0, 12.0])
    we, wf = exact.compile().eigenvalues(v=speeds), floats.compile().eigenvalues(v=speeds)
    np.testing.assert_allclose(wf, we, rtol=1e-10, atol=1e-10 * np.abs(we).max())


def test_yaw_plane_two_symbols_equals_exact():
    """The yaw-plane car with the speed and the mass centre position symbolic: the tyre
    terms go as 1/u and the lever arms as a, a**2 (a Laurent polynomial in u)."""
    exact = derive(yaw_plane(symbolic=("u", "a")))
    floats = derive_float_coefficients(yaw_plane(symbolic=("u", "a")))
    u, a = sp.symbols("u a", real=True)
    assert floats.C.free_symbols == {u, a}
    _assert_equal(exact, floats, [{u: 20.0, a: 1.189}, {u: 3.0, a: 0.4}, {u: 70.0, a: 2.5}])


def _off_axis_spring() -> System:
    """A 2 kg body free in x and y on a spring (k = 100 N/m) to the ground point
    (1, h, 0): K = k n n^T with n = (1, h)/sqrt(1 + h^2), entries k h^2/(1 + h^2): no
    polynomial in h, so the exact path must answer."""
    h = sp.Symbol("h", real=True)
    s = System("off_axis")
    s.add(Body("b", mass=2.0))
    s.add(RigidPoint("plane", ("b", "ground"), (0, 0, 0), forces=1, moments=3,
                     axis=(0, 0, 1)))
    s.add(Spring("k", ("b", "ground"), ((0, 0, 0), (1, h, 0)), stiffness=100.0))
    return s


def test_rational_dependence_falls_back_to_the_exact_path():
    exact = derive(_off_axis_spring())
    floats = derive_float_coefficients(_off_axis_spring())
    assert not floats.K.atoms(sp.Float)  # the exact path's rationals
    assert sp.simplify(floats.K - exact.K) == sp.zeros(*exact.K.shape)
    h = sp.Symbol("h", real=True)
    np.testing.assert_allclose(_at(floats.K, {h: 2.0}), 100 / 5 * np.array([[1, 2], [2, 4]]),
                               rtol=1e-14)


def test_without_symbols_the_float_path_matrices():
    """No symbol: the float path's matrices as SymPy floats."""
    floats = derive_float_coefficients(yaw_plane(symbolic=()))
    numeric = derive_numeric(yaw_plane(symbolic=()))
    for name in MATRIX_NAMES:
        np.testing.assert_array_equal(_at(getattr(floats, name), {}), getattr(numeric, name))


def test_sample_the_model_refuses_falls_back_to_the_exact_path():
    """A product of inertia p (default 0.6) with unit moments: the samples reach 4 p =
    2.4, an inertia matrix that is not positive semi-definite, which the body refuses;
    the exact path answers (the roll-yaw mass block [[1, -p], [-p, 1]])."""
    p = sp.Symbol("p", real=True)
    s = System("products", [Parameter("p", 0.6, "kg m^2", "product of inertia")])
    s.add(Body("b", mass=1.0, inertia=(1.0, 1.0, 1.0), products=(0, 0, p)))
    s.add(RigidPoint("pin", ("b", "ground"), (0, 0, 0), forces=3, moments=1, axis=(0, 1, 0)))
    floats = derive_float_coefficients(s)
    assert not floats.M.atoms(sp.Float)
    assert sp.simplify(floats.M - sp.Matrix([[1, -p], [-p, 1]])) == sp.zeros(2, 2)
