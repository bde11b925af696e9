"""Fields that must lie in a range, given as symbols, are checked when numbers go in.

An item refuses a negative thickness given as a number at construction; given
as a symbol ``t``, the requirement travels with the equations
(``Equations.conditions``) and is checked by ``Equations.subs``, by compiled
models and by generated modules, with the item's own error class, naming the
item, the field and the value.  One kind of condition per test: positive
(a triangle's thickness and modulus, a wing's span and chord), a range (a
Poisson ratio in (-1, 0.5]), not negative (a body's mass, a beam's mass per
length, an air density), an inertia matrix positive semi-definite and its
principal moments within the triangle inequality, a wing's indicial exponent
positive and the sum of its amplitudes in [0, 1].

Good values must give the roots they gave before: each model is compared with
a hand derivation (written in the test's docstring) or with the same model built
from numbers, which never carries a condition (an independent path).
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import symeom
from symeom import (
    Beam,
    Body,
    FlexPoint,
    IndicialFunction,
    Parameter,
    RigidPoint,
    Spring,
    System,
    Triangle3,
    Wing,
)
from symeom.errors import BadPointsWarning, InertiaError, MaterialError, ModelError
from symeom.numeric import write_module

ROOT = Path(__file__).resolve().parent.parent
SHEET = {"t": 0.002, "E": 7e10, "nu": 0.33, "m": 2.0}


def _import(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _both(eqs, tmp_path: Path, name: str) -> list:
    """The compiled model and the generated module of ``eqs``."""
    return [eqs.compile(), _import(write_module(eqs, tmp_path / f"{name}.py"), name)]


def _by_imag(w) -> np.ndarray:
    """Roots ordered by their imaginary part (their real parts are rounding here)."""
    w = np.asarray(w)
    return w[np.argsort(w.imag, kind="stable")]


def _refused(model, cls: type, pattern: str, **values) -> None:
    """A single point with a bad value raises ``cls`` (the module's own copy of it)."""
    own = getattr(model, cls.__name__, cls)
    with pytest.raises((cls, own), match=pattern) as info:
        model.eigenvalues(**values)
    with pytest.raises((cls, own), match=pattern):
        model.state_space(**values)
    with pytest.raises((cls, own), match=pattern):
        model.matrices(**values)
    return info.value


# ------------------------------------------------------------------ a triangle
def sheet(numbers: dict | None = None) -> System:
    """A right triangle (0,0), (1,0), (0,1) [m] of plane-stress sheet; nodes 0 and 2 are
    held, node 1 (mass m) moves in the plane.  With symbols unless ``numbers``."""
    sym = {n: sp.Symbol(n, real=True) for n in SHEET}
    v = numbers or sym
    s = System("sheet", [Parameter(n, d) for n, d in SHEET.items()])
    pts = ((0, 0, 0), (1, 0, 0), (0, 1, 0))
    for k, p in enumerate(pts):
        s.add(Body(f"n{k}", mass=v["m"] if k == 1 else 1, location=p))
    s.add(RigidPoint("fix0", ("n0", "ground"), pts[0], forces=3, moments=3))
    s.add(RigidPoint("fix2", ("n2", "ground"), pts[2], forces=3, moments=3))
    s.add(RigidPoint("in plane", ("n1", "ground"), pts[1], forces=1, moments=3, axis=(0, 0, 1)))
    s.add(Triangle3("skin", ["n0", "n1", "n2"], pts, modulus=v["E"], poisson_ratio=v["nu"],
                    thickness=v["t"]))
    return s


@pytest.fixture(scope="module")
def sheet_models(tmp_path_factory):
    eqs = symeom.derive(sheet())
    return eqs, _both(eqs, tmp_path_factory.mktemp("cond"), "sheet_cond")


def _sheet_roots(t, E, nu, m):
    """By hand: node 1's shape function is N1 = x, so its strain is (u_x, 0, u_y) and its
    stiffness t A B^T C B = t A E / (1 - nu^2) diag(1, (1 - nu) / 2), A = 1/2: the
    frequencies are sqrt(t A E / ((1 - nu^2) m)) along x and sqrt(t A E / (2 (1 + nu) m))
    along y [rad/s]."""
    wx = np.sqrt(t * 0.5 * E / ((1 - nu**2) * m))
    wy = np.sqrt(t * 0.5 * E / (2 * (1 + nu) * m))
    return np.array([1j * wx, -1j * wx, 1j * wy, -1j * wy])


def test_negative_thickness_modulus_and_poisson_ratio_out_of_range_are_refused(sheet_models):
    eqs, models = sheet_models
    assert [(c.item, c.field) for c in eqs.conditions] == [
        ("n1", "mass"), ("skin", "modulus"), ("skin", "poisson_ratio"), ("skin", "thickness")]
    for model in models:
        err = _refused(model, MaterialError, r"item 'skin': thickness must be positive, got "
                                             r"-0.01 \(model 'sheet', at t=-0.01\)", t=-0.01)
        assert err.item == "skin"
        _refused(model, MaterialError, r"'skin': thickness must be positive, got 0 ", t=0.0)
        _refused(model, MaterialError, r"'skin': modulus must be positive, got -7e\+10", E=-7e10)
        _refused(model, MaterialError, r"'skin': poisson_ratio must lie in \(-1, 0.5\], got 0.6",
                 nu=0.6)
        _refused(model, MaterialError, r"'skin': poisson_ratio must lie in \(-1, 0.5\], got -1 ",
                 nu=-1.0)
        _refused(model, InertiaError, r"'n1': mass must not be negative, got -2", m=-2.0)


def test_good_sheet_values_give_the_hand_roots_and_the_numeric_build(sheet_models):
    _, models = sheet_models
    numeric = symeom.derive(sheet(SHEET)).compile()  # numbers: checked at construction only
    assert numeric.equations.conditions == ()
    expected = _sheet_roots(**SHEET)
    for model in models:
        got = model.eigenvalues()
        np.testing.assert_allclose(_by_imag(got), _by_imag(expected), rtol=1e-12)
        np.testing.assert_allclose(got, numeric.eigenvalues(), rtol=1e-12)
        at_half = model.eigenvalues(nu=0.5, t=1e-3)  # nu = 0.5 lies in the range
        np.testing.assert_allclose(_by_imag(at_half),
                                   _by_imag(_sheet_roots(1e-3, 7e10, 0.5, 2.0)),
                                   rtol=1e-12)


def test_a_grid_with_bad_points_gives_nan_there_and_one_warning_naming_them(sheet_models):
    """A batch follows the runtime's rule for bad points (as a negative mass does): NaN
    there, one BadPointsWarning naming the item, the field and the value; the others are
    the single-point roots."""
    _, models = sheet_models
    t = np.array([[1e-3, -1e-3, 2e-3], [3e-3, 1e-3, -5e-3]])
    for model in models:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            w = model.eigenvalues(t=t)
        texts = [str(c.message) for c in caught if issubclass(c.category, Warning)]
        assert len(texts) == 1 and "2 of 6 points" in texts[0]
        assert "item 'skin': thickness must be positive, got -0.001 at t=-0.001 (batch " \
               "index (0, 1))" in texts[0]
        assert np.isnan(w[0, 1]).all() and np.isnan(w[1, 2]).all()
        np.testing.assert_allclose(w[1, 0], model.eigenvalues(t=3e-3), rtol=1e-12)
        with pytest.warns((BadPointsWarning, getattr(model, "BadPointsWarning", Warning)),
                          match="poisson_ratio must lie"):
            bad = model.matrices(nu=[0.3, 0.7])
        assert np.isnan(bad.K[1]).all() and np.isfinite(bad.K[0]).all()


def test_subs_refuses_a_value_the_item_refuses_and_keeps_the_rest(sheet_models):
    eqs, _ = sheet_models
    with pytest.raises(MaterialError, match=r"item 'skin': thickness must be positive, got "
                                            r"-0.01$"):
        eqs.subs({"t": -0.01})
    with pytest.raises(MaterialError, match=r"poisson_ratio must lie in \(-1, 0.5\], got 0.7"):
        eqs.subs({"nu": 0.7})
    half = eqs.subs({"t": 0.001})
    assert [c.field for c in half.conditions] == ["mass", "modulus", "poisson_ratio"]
    with pytest.raises(MaterialError, match="'skin': poisson_ratio"):
        half.compile().eigenvalues(nu=0.8)
    with pytest.raises(MaterialError, match="thickness must be positive"):  # same as by number
        sheet({**SHEET, "t": -0.01})


# ----------------------------------------------------------- inertia matrices
def rotor(products: bool = False) -> System:
    """A body on a ball joint at its centre of mass, held by a torsion spring k_r about
    every axis; moments Ixx, Iyy, Izz (and a product Ixy when ``products``)."""
    names = ["Ixx", "Iyy", "Izz"] + (["Ixy"] if products else [])
    sym = {n: sp.Symbol(n, real=True) for n in names}
    s = System("rotor", [Parameter("Ixx", 2.0), Parameter("Iyy", 3.0), Parameter("Izz", 4.0)]
               + ([Parameter("Ixy", 0.5)] if products else []))
    s.add(Body("rotor", mass=1, inertia=(sym["Ixx"], sym["Iyy"], sym["Izz"]),
               products=(sym.get("Ixy", 0), 0, 0)))
    s.add(RigidPoint("ball", ("rotor", "ground"), (0, 0, 0), forces=3, moments=0))
    s.add(FlexPoint("torsion", ("rotor", "ground"), (0, 0, 0), forces=0, moments=3,
                    stiffness=(0, 24)))
    return s


def test_symbolic_moments_of_inertia_negative_or_against_the_triangle_inequality(tmp_path):
    """By hand: s = +-j sqrt(k_r / I) about each axis, k_r = 24 N m/rad."""
    eqs = symeom.derive(rotor())
    for model in _both(eqs, tmp_path, "rotor_cond"):
        got = model.eigenvalues()
        want = [1j * np.sqrt(24 / i) * sign for i in (2.0, 3.0, 4.0) for sign in (1, -1)]
        np.testing.assert_allclose(_by_imag(got), _by_imag(want), rtol=1e-12)
        _refused(model, InertiaError, r"item 'rotor': moment of inertia Iyy must not be "
                                      r"negative, got -3 \(model 'rotor', at Iyy=-3.0\)", Iyy=-3.0)
        _refused(model, InertiaError, r"'rotor': principal moments of inertia 1, 1, 3 violate "
                                      r"the triangle inequality.*Ixx=1.0, Iyy=1.0, Izz=3.0",
                 Ixx=1.0, Iyy=1.0, Izz=3.0)
        np.testing.assert_allclose(_by_imag(model.eigenvalues(Ixx=1.0, Iyy=1.0, Izz=2.0)),
                                   _by_imag([1j * np.sqrt(24), -1j * np.sqrt(24)] * 2
                                                   + [1j * np.sqrt(12), -1j * np.sqrt(12)]),
                                   rtol=1e-12)  # a flat plate: Izz = Ixx + Iyy is allowed


def test_symbolic_product_of_inertia_must_keep_the_matrix_positive_semi_definite(tmp_path):
    """By hand: the x-y block [[Ixx, -Ixy], [-Ixy, Iyy]] has eigenvalues
    (Ixx + Iyy)/2 +- sqrt(((Ixx - Iyy)/2)^2 + Ixy^2); with Ixx = 2, Iyy = 3, Ixy = 3 the
    smaller is 2.5 - sqrt(9.25) < 0."""
    eqs = symeom.derive(rotor(products=True))
    for model in _both(eqs, tmp_path, "rotor_products"):
        _refused(model, InertiaError, r"'rotor': inertia matrix is not positive semi-definite "
                                      r"\(eigenvalues -0.541381, ", Ixy=3.0)
        lam = 2.5 + np.array([-1, 1]) * np.sqrt(0.25 + 0.25)
        want = [1j * np.sqrt(24 / i) * sign for i in (*lam, 4.0) for sign in (1, -1)]
        np.testing.assert_allclose(_by_imag(model.eigenvalues()), _by_imag(want),
                                   rtol=1e-12)


# -------------------------------------------------------------- wings and beams
def test_wing_span_chord_and_air_density(tmp_path):
    """The spring-mass-wing with its span, chord and air density as symbols: refused where
    the Wing refuses numbers; good values give the roots of the model built from them."""
    from symeom.models.smd_wing import smd_wing

    eqs = symeom.derive(smd_wing(symbolic=("V", "span", "chord", "rho")))
    numeric = symeom.derive(smd_wing(symbolic=("V",), span=1.5, chord=0.3, rho=1.1)).compile()
    for model in _both(eqs, tmp_path, "smd_wing_cond"):
        err = _refused(model, ModelError, r"item 'wing': span must be positive, got -1 ",
                       span=-1.0)
        assert type(err).__name__ == "ModelError" and err.item == "wing"
        _refused(model, ModelError, r"'wing': chord must be positive, got 0 ", chord=0.0)
        _refused(model, ModelError, r"'wing': rho must not be negative, got -1.23", rho=-1.23)
        u = np.linspace(5.0, 40.0, 8)
        np.testing.assert_allclose(model.eigenvalues(V=u, span=1.5, chord=0.3, rho=1.1),
                                   numeric.eigenvalues(V=u), rtol=1e-12)


def plunging_plate(amplitude, exponent) -> System:
    """A plate (m = 10 kg) on a plunge spring k = 1000 N/m at U = 20 m/s, its wing (span 1,
    chord 0.5 m, rho = 1.2, CZw = -2 pi, no apparent mass) lagged by the one-term indicial
    function phi(s) = 1 - A exp(-b s)."""
    s = System("plunge", [Parameter("A1", 0.5), Parameter("b1", 0.3)])
    body = s.add(Body("plate", mass=10, inertia=(1, 1, 1), velocity=(20, 0, 0)))
    s.add(RigidPoint("guide", (body, "ground"), (0, 0, 0), forces=2, moments=3,
                     axis=(0, 0, 1)))
    s.add(Spring("spring", (body, "ground"), ((0, 0, 0), (0, 0, -1)), stiffness=1000))
    s.add(Wing("wing", body, (0, 0, 0), 1.0, 0.5, derivatives={"CZw": -2 * sp.pi}, rho=1.2,
               unsteady=IndicialFunction((amplitude,), (exponent,)), apparent_mass=False))
    return s


def _plunge_roots(A: float, b: float) -> np.ndarray:
    """By hand: the wing's quasi-steady force is -c_a z' with c_a = rho U S |CZw| / 2 =
    1.2 * 20 * 0.5 * pi; lagged, -c_a ((1 - A) z' + A y) with y' = lam (z' - y), lam =
    2 U b / c.  So m z'' + k z + c_a s ((1 - A) + A lam / (s + lam)) z = 0:
    m s^3 + (m lam + c_a (1 - A)) s^2 + (k + c_a lam) s + k lam = 0."""
    m, k, ca, lam = 10.0, 1000.0, 1.2 * 20 * 0.5 * np.pi, 2 * 20 * b / 0.5
    return np.roots([m, m * lam + ca * (1 - A), k + ca * lam, k * lam])


def test_wing_indicial_exponents_and_amplitudes(tmp_path):
    """A symbolic exponent b of the lift lag must be positive (b = 0 never relaxes, b < 0
    is an unstable lag) and the amplitudes' sum within [0, 1] (the lift at once after a
    step lies between none and the steady lift): refused as the Wing refuses numbers;
    good values give the hand cubic's roots, the boundaries A = 0 and 1 included."""
    A1, b1 = sp.symbols("A1 b1", real=True)
    eqs = symeom.derive(plunging_plate(A1, b1))
    assert [(c.item, c.field) for c in eqs.conditions] == [
        ("wing", "unsteady.exponents[0]"), ("wing", "sum(unsteady.amplitudes)")]
    for model in _both(eqs, tmp_path, "plunge_cond"):
        err = _refused(model, ModelError, r"item 'wing': unsteady.exponents\[0\] must be "
                                          r"positive, got -0.3 \(model 'plunge', at b1=-0.3\)",
                       b1=-0.3)
        assert type(err).__name__ == "ModelError" and err.item == "wing"
        _refused(model, ModelError, r"'wing': unsteady.exponents\[0\] must be positive, got 0 ",
                 b1=0.0)
        _refused(model, ModelError, r"'wing': sum\(unsteady.amplitudes\) must lie in \[0, 1\], "
                                    r"got 1.2", A1=1.2)
        _refused(model, ModelError, r"sum\(unsteady.amplitudes\) must lie in \[0, 1\], got -0.1",
                 A1=-0.1)
        for A, b in ((0.5, 0.3), (1.0, 0.13), (0.0, 2.0)):
            np.testing.assert_allclose(np.sort_complex(model.eigenvalues(A1=A, b1=b)),
                                       np.sort_complex(_plunge_roots(A, b)), rtol=1e-9)
        with pytest.warns((BadPointsWarning, getattr(model, "BadPointsWarning", Warning)),
                          match=r"unsteady.exponents\[0\] must be positive, got -0.1"):
            w = model.eigenvalues(b1=[0.3, -0.1])
        assert np.isnan(w[1]).all()
        np.testing.assert_allclose(np.sort_complex(w[0]), np.sort_complex(_plunge_roots(0.5, 0.3)),
                                   rtol=1e-9)
    with pytest.raises(ModelError, match=r"item 'wing': unsteady.exponents\[0\] must be "
                                         r"positive, got -1$"):
        eqs.subs({"b1": -1})
    with pytest.raises(ModelError, match=r"sum\(unsteady.amplitudes\) must lie in \[0, 1\]"):
        eqs.subs({"A1": 2})
    with pytest.raises(ModelError, match=r"item 'wing': unsteady: sum\(amplitudes\) must lie "
                                         r"in \[0, 1\], got 1.2"):  # as by number
        plunging_plate(1.2, 0.3)
    with pytest.raises(ModelError, match="item 'wing': unsteady: exponent -0.3 must be positive"):
        plunging_plate(0.5, -0.3)


def test_beam_mass_per_length(tmp_path):
    """A block on a massless-spring beam with a symbolic mass per length: a negative one is
    refused; a good one gives the roots of the beam built with that number."""
    mu = sp.Symbol("mu", real=True)

    def cantilever(value):
        s = System("cantilever", [Parameter("mu", 0.5, "kg/m")])
        s.add(Body("tip", mass=1, inertia=(0.1, 0.1, 0.1), location=(1, 0, 0)))
        s.add(RigidPoint("guide", ("tip", "ground"), (1, 0, 0), forces=2, moments=2,
                         axis=(0, 0, 1)))
        s.add(Beam("beam", ("tip", "ground"), ((1, 0, 0), (0, 0, 0)), stiffness=(3.0, 3.0),
                   perp=(0, 0, 1), mass_per_length=value))
        return s

    eqs = symeom.derive(cantilever(mu))
    numeric = symeom.derive(cantilever(0.5)).compile()
    for model in _both(eqs, tmp_path, "beam_cond"):
        _refused(model, InertiaError, r"item 'beam': mass_per_length must not be negative, got "
                                      r"-0.5", mu=-0.5)
        np.testing.assert_allclose(model.eigenvalues(), numeric.eigenvalues(), rtol=1e-12)


def test_a_generated_module_with_conditions_is_the_same_under_other_hash_seeds(sheet_models):
    """The conditions' table and kernel are written in item and field order, one canonical
    elimination: the same text in a fresh interpreter with another hash seed."""
    from symeom.numeric import module_source

    eqs, _ = sheet_models
    code = ("import sys, symeom; from test_symbolic_conditions import sheet; "
            "from symeom.numeric import module_source; "
            "sys.stdout.write(module_source(symeom.derive(sheet())))")
    env = dict(os.environ, PYTHONHASHSEED="4242")
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "tests"), str(ROOT),
                                         env.get("PYTHONPATH", "")])
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=True)
    assert out.stdout == module_source(eqs) and "_CONDITIONS = (\n    ('n1', 'mass'" in out.stdout
