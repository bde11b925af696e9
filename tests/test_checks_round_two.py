"""No silently wrong answer, round two (issue 25): one test group per kind.

Each test builds the bad (or borderline) input from the physics and asserts either
the refusal (error type, and the names the message must give) or the right number,
computed by hand in the docstring.
"""

from __future__ import annotations

import math
import sys
import textwrap
import warnings

import numpy as np
import pytest
import sympy as sp

import symeom
from symeom import Actuator, Body, RigidPoint, Sensor, Spring, System, catalog
from symeom.cache import EquationCache, class_fingerprint
from symeom.errors import (
    ContradictoryConstraintError,
    FieldError,
    ModelError,
    ModelWarning,
    NoDynamicsError,
    NonFiniteError,
    UnknownSignalError,
    UserCodeError,
)


def smd(mass=1.0, stiffness=100.0, damping=0.0, cls=Spring, actuator=True) -> System:
    """Block on a vertical slider, spring-damper to ground: ``m z'' + c z' + k z = f``."""
    s = System("smd")
    b = s.add(Body("block", mass=mass, location=(0, 0, 1)))
    s.add(RigidPoint("slider", (b, "ground"), (0, 0, 1), forces=2, moments=3, axis=(0, 0, 1)))
    s.add(cls("spring", (b, "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=stiffness,
              damping=damping))
    if actuator:
        s.add(Actuator("f", (b, "ground"), ((0, 0, 1), (0, 0, 0))))
        s.add(Sensor("z", (b, "ground"), ((0, 0, 1), (0, 0, 0))))
    return s


# ------------------------------------------------------------------------ stale cache
HELPER = """
    import sympy as sp
    from symeom import Spring
    from symeom.items.spring import line_elastic

    STIFFNESS = {k}

    class ComputedSpring(Spring):
        def contributions(self, ctx):
            k = sp.Float(STIFFNESS)
            return [line_elastic(self, ctx, False, sp.Matrix([[k]]), sp.Matrix([[0]]),
                                 sp.Matrix([[0]]), {{}})]
"""
MODEL = """
    from symeom import Body, RigidPoint, System

    def mycar(symbolic=()):
        import {helper} as helper  # imported inside the model function
        s = System("mycar")
        b = s.add(Body("block", mass=1.0, location=(0, 0, 1)))
        s.add(RigidPoint("slider", (b, "ground"), (0, 0, 1), forces=2, moments=3,
                         axis=(0, 0, 1)))
        s.add(helper.ComputedSpring("spring", (b, "ground"), ((0, 0, 1), (0, 0, 0)),
                                    stiffness=1))
        return s
"""


def _root(eqs) -> float:
    return float(np.max(np.abs(np.asarray(eqs.compile().eigenvalues()))))


def test_changed_helper_module_imported_inside_the_model_is_never_stale(tmp_path, monkeypatch):
    """The helper's class computes k = 400 N/m, then 900 N/m: |root| = sqrt(k/m) = 20, then 30
    rad/s, although the item fields (stiffness=1) and the model file are unchanged."""
    helper = f"helper_i25_{tmp_path.name.replace('-', '_')}"
    (tmp_path / f"{helper}.py").write_text(textwrap.dedent(HELPER.format(k=400.0)))
    model = tmp_path / "mycar.py"
    model.write_text(textwrap.dedent(MODEL.format(helper=helper)))
    monkeypatch.syspath_prepend(str(tmp_path))
    store = EquationCache(tmp_path / "cache", enabled=True)
    first = catalog.load_equations(str(model), cache=store)
    assert store.last == "miss" and _root(first) == pytest.approx(20.0, rel=1e-12)
    assert _root(catalog.load_equations(str(model), cache=store)) == pytest.approx(20.0)
    assert store.last == "hit"
    # a new process: the helper is imported afresh from the changed file
    (tmp_path / f"{helper}.py").write_text(textwrap.dedent(HELPER.format(k=900.0)))
    monkeypatch.delitem(sys.modules, helper)
    second = catalog.load_equations(str(model), cache=store)
    assert store.last == "miss" and _root(second) == pytest.approx(30.0, rel=1e-12)


def test_item_class_defined_inside_the_model_function_is_fingerprinted():
    """Two classes of the same name and fields whose methods differ by a constant get
    different fingerprints; identical code gets identical ones."""
    def make(k):
        class Local(Spring):
            def contributions(self, ctx):
                return [sp.Float(k)]  # only the code's identity matters here
        return Local

    def make_const(text):
        ns = {"Spring": Spring}
        exec(f"class Local(Spring):\n    def contributions(self, ctx):\n"
             f"        return {text}\n", ns)
        return ns["Local"]

    assert class_fingerprint(make_const("400.0")) != class_fingerprint(make_const("900.0"))
    assert class_fingerprint(make_const("400.0")) == class_fingerprint(make_const("400.0"))
    assert class_fingerprint(make(1.0)) != class_fingerprint(make(2.0))  # closure values


def test_what_cannot_be_fingerprinted_is_not_cached_and_says_so(tmp_path):
    """A method reading a module-level object without an exact description (a lock):
    derived every time, with a ModelWarning naming the reason."""
    import threading

    lock = threading.Lock()

    class Locked(Spring):
        def contributions(self, ctx):
            with lock:
                return Spring.contributions(self, ctx)

    store = EquationCache(tmp_path / "cache", enabled=True)
    with pytest.warns(ModelWarning, match="not cached"):
        eqs = store.derive(smd(cls=Locked))
    assert store.last == "off" and store.uncacheable
    assert not list((tmp_path / "cache").glob("*/*.pickle"))
    assert _root(eqs) == pytest.approx(10.0)


# ------------------------------------------------------------ impossible steady motions
def car_trailer(v_car, v_trailer) -> System:
    """A car on a longitudinal slider and a trailer joined to it by a ball hitch at
    x = -1.5 m, its axle held laterally, vertically and in roll: one degree of freedom."""
    s = System("car_trailer")
    car = s.add(Body("car", mass=1000, inertia=(300, 1200, 1300), location=(0, 0, 0.5),
                     velocity=(v_car, 0, 0)))
    trailer = s.add(Body("trailer", mass=500, inertia=(100, 400, 450),
                         location=(-3, 0, 0.5), velocity=(v_trailer, 0, 0)))
    s.add(RigidPoint("car on road", (car, "ground"), (0, 0, 0.5), forces=2, moments=3,
                     axis=(1, 0, 0)))
    s.add(RigidPoint("hitch", (car, trailer), (-1.5, 0, 0.5), forces=3, moments=0))
    s.add(RigidPoint("trailer axle", (trailer, "ground"), (-3, 0, 0.5), forces=2, moments=1,
                     axis=(1, 0, 0)))
    return s


def test_hitched_bodies_at_different_speeds_are_refused():
    """20 m/s against 10 m/s across the hitch: a relative velocity of 10 m/s along x."""
    with pytest.raises(ContradictoryConstraintError) as err:
        symeom.derive(car_trailer(20, 10))
    text = str(err.value)
    assert "hitch" in text and "'car'" in text and "'trailer'" in text
    assert "20" in text and "10" in text


def test_symbolic_speeds_are_decided_exactly():
    """The same symbol u on both bodies derives; u1 and u2 are refused (not equal for all
    values); 0.3 * (20 / 0.3) and 20 are equal to rounding."""
    u, u1, u2 = sp.symbols("u u1 u2", positive=True)
    symeom.derive(car_trailer(u, u))
    symeom.derive(car_trailer(0.3 * (20 / 0.3), 20))
    with pytest.raises(ContradictoryConstraintError, match="u1 - u2|u2 - u1|-u1 \\+ u2"):
        symeom.derive(car_trailer(u1, u2))


def test_spinning_wheel_in_a_moving_fork_is_a_steady_motion():
    """A wheel spinning about its axle (y) in a frame moving at 5 m/s: the hinge leaves the
    spin free and the hub moves with the frame, so nothing is refused; a hub that moves
    at another speed is."""
    def rig(v_wheel):
        s = System("wheel")
        frame = s.add(Body("frame", mass=10, inertia=(1, 1, 1), location=(0, 0, 0.3),
                           velocity=(5, 0, 0)))
        wheel = s.add(Body("wheel", mass=2, inertia=(0.1, 0.2, 0.1), location=(0, 0, 0.3),
                           velocity=(v_wheel, 0, 0), angular_velocity=(0, 5 / 0.3, 0)))
        s.add(RigidPoint("frame guide", (frame, "ground"), (0, 0, 0.3), forces=3, moments=3))
        s.add(RigidPoint("axle", (wheel, frame), (0, 0, 0.3), forces=3, moments=2,
                         axis=(0, 1, 0)))
        return s

    symeom.derive(rig(5))
    with pytest.raises(ContradictoryConstraintError, match="axle"):
        symeom.derive(rig(4))


def test_the_float_path_refuses_the_same_impossible_motion():
    """``derive_numeric`` checks the nominal motion as ``derive`` does (same item, same
    relative velocity of 10 m/s), and accepts the compatible one."""
    with pytest.raises(ContradictoryConstraintError, match="hitch") as err:
        symeom.derive_numeric(car_trailer(20, 10))
    assert "'car'" in str(err.value) and "10" in str(err.value)
    symeom.derive_numeric(car_trailer(20, 20))


def test_a_massless_body_at_rest_follows_its_constraints():
    """A massless contact patch locked to a spinning wheel in every rotation (as EoM's
    samples build a tyre) has no momentum, so its nominal motion says nothing about the
    steady motion: not refused.  A massive body at rest locked to the same wheel is."""
    def rig(patch_mass):
        s = System("patch")
        wheel = s.add(Body("wheel", mass=2, inertia=(0.1, 0.2, 0.1), location=(0, 0, 0.3),
                           velocity=(5, 0, 0), angular_velocity=(0, 5 / 0.3, 0)))
        s.add(RigidPoint("wheel guide", (wheel, "ground"), (0, 0, 0.3), forces=2,
                         moments=3, axis=(0, 0, 1)))
        s.add(Spring("wheel spring", (wheel, "ground"), ((0, 0, 0.3), (0, 0, 0)),
                     stiffness=1000))
        patch = s.add(Body("patch", mass=patch_mass, location=(0, 0, 0)))
        s.add(RigidPoint("patch lock", (patch, wheel), (0, 0, 0), forces=2, moments=3,
                         axis=(0, 1, 0)))
        s.add(Spring("patch spring", (patch, wheel), ((0, 0, 0), (0, 1, 0)), stiffness=50))
        return s

    symeom.derive(rig(0))
    with pytest.raises(ContradictoryConstraintError, match="patch lock"):
        symeom.derive(rig(1))


# ----------------------------------------------------------- errors in the user's code
@pytest.mark.parametrize("source, line, kind", [
    ("def broken(symbolic=()):\n    return (\n", 2, "SyntaxError"),
    ("import os\nimport no_such_module_i25\n", 2, "ModuleNotFoundError"),
    ("def boom(symbolic=()):\n    x = 1\n    return x / 0\n", 3, "ZeroDivisionError"),
])
def test_errors_in_the_model_file_name_file_and_line(tmp_path, capsys, source, line, kind):
    """The command line prints one line naming the file, the line and the exception, exit
    status 2, and no request to report a symeom bug."""
    from symeom.cli import main

    name = {"SyntaxError": "broken", "ModuleNotFoundError": "imports", "ZeroDivisionError":
            "boom"}[kind]
    f = tmp_path / f"{name}.py"
    f.write_text(source)
    status = main(["eig", str(f), "--no-cache"])
    err = capsys.readouterr().err
    assert status == 2, err
    assert str(f) in err and f"line {line}" in err and kind in err
    assert "internal error" not in err and "report" not in err


def test_model_function_error_from_python_api_is_a_user_code_error(tmp_path):
    """Raised inside symeom's API by a wrong call in the model (a keyword Body does not
    take): the error names the user's line, and chains the original."""
    f = tmp_path / "badcall.py"
    f.write_text("from symeom import Body, System\n\ndef badcall(symbolic=()):\n"
                 "    s = System('x')\n    s.add(Body('b', weight=3))\n    return s\n")
    with pytest.raises(UserCodeError) as err:
        catalog.build(str(f))
    assert err.value.lineno == 5 and err.value.filename == str(f)
    assert isinstance(err.value.__cause__, TypeError)


def test_symeom_refusals_inside_the_model_function_pass_unchanged(tmp_path):
    f = tmp_path / "negmass.py"
    f.write_text("from symeom import Body, System\n\ndef negmass(symbolic=()):\n"
                 "    s = System('x')\n    s.add(Body('b', mass=-1))\n    return s\n")
    with pytest.raises(ModelError, match="item 'b'") as err:
        catalog.build(str(f))
    assert not isinstance(err.value, UserCodeError)


# ------------------------------------------------------------------------ true reasons
def test_zero_mass_with_damping_is_called_first_order():
    with pytest.raises(NoDynamicsError, match="first-order") as err:
        symeom.derive(smd(mass=0, stiffness=10, damping=2))
    assert "constraints do not determine" not in str(err.value)


def test_overflow_of_k_over_m_is_not_called_a_singular_mass():
    """m = 1e-160 kg, k = 1e160 N/m: k/m = 1e320 overflows double precision, M is regular."""
    model = symeom.derive(smd(mass=1e-160, stiffness=1e160, actuator=False)).compile()
    with pytest.raises(NonFiniteError, match="overflows double precision") as err:
        model.eigenvalues()
    assert "singular" not in str(err.value).split("regular")[0]


def test_a_truly_singular_mass_is_still_called_singular():
    m = sp.Symbol("m")
    model = symeom.derive(smd(mass=m, actuator=False)).compile()
    with pytest.raises(symeom.SingularMassError):
        model.eigenvalues(m=0.0)


# ------------------------------------------------------------------ missing capability
def test_plane_stress_poisson_half_is_accepted_directly_and_through_a_symbol():
    """Plane stress C = E/(1 - nu^2) [[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu)/2]]: at
    nu = 1/2 its eigenvalues E/(1-nu^2) (1 +- nu) and E/(1-nu^2) (1-nu)/2 are 2E, 2E/3, E/3:
    regular.  Directly and through a symbol give the same matrices."""
    from symeom.items.triangle import Triangle3 as Triangle
    from symeom.items.triangle import material_matrix

    nu = sp.Symbol("nu")
    C = material_matrix(1, sp.Rational(1, 2))
    assert sorted(C.eigenvals()) == [sp.Rational(1, 3), sp.Rational(2, 3), 2]
    direct = Triangle("sheet", ("a", "b", "c"), ((0, 0, 0), (1, 0, 0), (0, 1, 0)),
                      modulus=1e6, poisson_ratio=0.5, thickness=1e-3)
    symbolic = Triangle("sheet", ("a", "b", "c"), ((0, 0, 0), (1, 0, 0), (0, 1, 0)),
                        modulus=1e6, poisson_ratio=nu, thickness=1e-3)
    assert sp.simplify(direct.material - symbolic.material.subs(nu, 0.5)).is_zero_matrix
    with pytest.raises(symeom.MaterialError, match=r"\(-1, 0.5\]"):
        Triangle("sheet", ("a", "b", "c"), ((0, 0, 0), (1, 0, 0), (0, 1, 0)),
                 modulus=1e6, poisson_ratio=0.51, thickness=1e-3)


# ----------------------------------------------------------------- bad values at the door
@pytest.fixture(scope="module")
def oscillator():
    return symeom.derive(smd(mass=1.0, stiffness=4.0, damping=0.4)).compile()


def test_nan_frequency_is_refused(oscillator):
    for kw in ({"omega_rad_s": [1.0, math.nan]}, {"frequency_hz": [math.inf]}):
        with pytest.raises(NonFiniteError, match="omega_rad_s|frequency_hz"):
            symeom.analysis.frequency_response(oscillator, **kw)


def test_unknown_input_name_is_the_library_error(oscillator):
    with pytest.raises(UnknownSignalError, match="'nope'.*'f'"):
        symeom.analysis.frequency_response(oscillator, [1.0], inputs=["nope"])
    with pytest.raises(ModelError):  # the library's type, still a KeyError for old callers
        symeom.analysis.frequency_response(oscillator, [1.0], outputs=["nope"])


def test_nan_in_a_simulated_input_is_refused(oscillator):
    t = np.linspace(0, 1, 11)
    U = np.ones_like(t)
    U[4] = math.nan
    with pytest.raises(NonFiniteError, match=r"U\[4\]"):
        symeom.analysis.simulate(oscillator, t, U)
    with pytest.raises(NonFiniteError, match="x0"):
        symeom.analysis.simulate(oscillator, t, 0.0, [math.nan, 0.0])
    with pytest.raises(NonFiniteError, match="U"):
        symeom.analysis.simulate(oscillator, t, lambda tt: tt * math.nan)


def test_unknown_speed_names_are_refused():
    with pytest.raises(ModelError, match="unknown speed 'nope'"):
        symeom.derive(smd(), speeds=["nope"])
    with pytest.raises(ModelError, match="nonholonomic"):  # valid name, but nothing to choose
        symeom.derive(car_trailer(0, 0), speeds=[("s", {"car_x_dot": 2})])
    symeom.derive(smd(), speeds=["block_z_dot"])  # the default itself is fine


@pytest.mark.parametrize("bad", [math.nan, float("inf"), sp.nan, sp.zoo])
def test_nan_coefficients_in_a_coordinate_combination_are_refused(bad):
    with pytest.raises(NonFiniteError, match="'lift'.*block_z"):
        symeom.derive(smd(), coordinates=[("lift", {"block_z": bad})])


def test_string_coefficient_in_a_combination_is_refused():
    with pytest.raises(FieldError, match="'lift'"):
        symeom.derive(smd(), coordinates=[("lift", {"block_z": "2"})])


def test_no_warning_for_good_input(oscillator):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fr = symeom.analysis.frequency_response(oscillator, [2.0])
    # x'' + 0.4 x' + 4 x = f at omega = 2: |G| = 1 / (0.4 * 2) = 1.25
    assert float(fr.magnitude[0, 0, 0]) == pytest.approx(1.25, rel=1e-12)


# ---------------------------------------------- an input on a massless, sprung coordinate
def node_model(node_damping=0.0) -> System:
    """Block m = 2 kg on a vertical slider, k1 = 100 N/m (c1 = 1 N s/m) to ground; a
    massless node above it, joined to it by k2 = 50 N/m (damper c2); the force f acts on
    the node."""
    s = System("node")
    b = s.add(Body("block", mass=2.0, location=(0, 0, 1)))
    n = s.add(Body("node", mass=0, location=(0, 0, 2)))
    for x in (b, n):
        s.add(RigidPoint(f"slider {x.name}", (x, "ground"), tuple(x.location), forces=2,
                         moments=3, axis=(0, 0, 1)))
    s.add(Spring("k1", (b, "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=100.0, damping=1.0))
    s.add(Spring("k2", (n, b), ((0, 0, 2), (0, 0, 1)), stiffness=50.0, damping=node_damping))
    s.add(Actuator("f", (n, "ground"), ((0, 0, 2), (0, 0, 0))))
    s.add(Sensor("z", (n, "ground"), ((0, 0, 2), (0, 0, 0))))
    s.add(Sensor("x", (b, "ground"), ((0, 0, 1), (0, 0, 0))))
    return s


def test_input_on_a_massless_node_passes_quasi_statically():
    """The node balances f = k2 (z - x): z = x + f / k2, and the block feels k2 (z - x) = f:
    2 x'' + x' + 100 x = f.  So F = [1], the output z = x + f/50 (D = 1/50), and the
    static gains z/f = 1/100 + 1/50 = 0.03 m/N, x/f = 0.01 m/N."""
    eqs = symeom.derive(node_model())
    assert eqs.coordinates == ["block_z"]
    assert eqs.M == sp.Matrix([[2]]) and eqs.K == sp.Matrix([[100]])
    assert eqs.F == sp.Matrix([[1]])
    assert eqs.D == sp.Matrix([[sp.Rational(1, 50)], [0]])
    fr = symeom.analysis.frequency_response(eqs.compile(), [1e-9])
    np.testing.assert_allclose(np.abs(fr.response[:, 0, 0]), [0.03, 0.01], rtol=1e-9)


def test_input_on_a_damped_massless_node_is_a_first_order_coordinate_it_drives():
    """With the damper c2 = 3 N s/m beside k2 the node is first order and f drives it
    (``q' = R q + S v + Fq u``): the node still passes f to the block at once,
    2 x'' + x' + 100 x = f, and its stretch r = z - x follows 3 r' + 50 r = f, so
    x/f = 1/(2 s^2 + s + 100), z/f = x/f + 1/(3 s + 50) and the roots are the block's
    pair and -50/3."""
    eqs = symeom.derive(node_model(node_damping=3.0))
    ss = eqs.compile().state_space()
    for s in (0.0, 5.0j, 1.0 + 30.0j):
        x = 1 / (2 * s**2 + s + 100)
        G = ss.C @ np.linalg.solve(s * np.eye(ss.A.shape[0]) - ss.A, ss.B) + ss.D
        np.testing.assert_allclose(np.abs(G[:, 0]), np.abs([x + 1 / (3 * s + 50), x]),
                                   rtol=1e-10)
    want = np.concatenate([np.roots([2, 1, 100]), [-50 / 3]])
    np.testing.assert_allclose(np.sort_complex(eqs.compile().eigenvalues()),
                               np.sort_complex(want), rtol=1e-10)
