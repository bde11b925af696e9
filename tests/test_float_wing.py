"""The float path's own wing (:mod:`symeom.numeric.floatpath.wing`) against the exact path.

A :class:`symeom.Wing` has a float twin: its rows, bracket, damping, apparent mass,
stall signals and static follower load in NumPy, by the formulas the item itself uses.
These cases check that the twin is what the float path takes (the item's SymPy
``contributions`` is not called), that it equals the exact path, and that what it does
not twin (lift lag, a wing of another module, the errors) goes the item's own way.
"""

from __future__ import annotations

import warnings

import pytest
import sympy as sp
from float_checks import assert_float_equals_exact

import symeom
from symeom import (
    Body,
    LiftCurve,
    ModelError,
    RigidPoint,
    Spring,
    System,
    Wing,
    derive,
    derive_numeric,
    weight,
)
from symeom.items.wing import Wing as ItemWing
from symeom.models.eom_examples.wing import wing as eom_wing


def _no_exact_wing(monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(self, ctx):
        raise AssertionError(f"the float path called {self.name}'s SymPy contributions")

    monkeypatch.setattr(ItemWing, "contributions", refuse)


def _derive_both(system_of, convention):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return derive(system_of(), convention=convention), derive_numeric(
            system_of(), convention=convention)


def _sprung_wing(wing_class: type = Wing, wing_body: str = "b", **wing_options) -> System:
    """A body on springs with a wing off its centre, moving forward, weight trimmed in part
    by the wing's static lift (the rest by the springs' preload)."""
    s = System("sprung wing")
    body = s.add(Body("b", mass=12.0, inertia=(0.8, 1.1, 1.3), products=(0.0, 0.05, 0.0),
                      location=(0.2, 0.0, 0.6), velocity=(15.0, 0, 0)))
    s.add(weight(body))
    s.add(RigidPoint("guide", ("b", "ground"), (0.2, 0.0, 0.6), forces=2, moments=1,
                     axis=(0, 0, 1)))  # x, y and yaw held
    for name, x, y in (("left", 0.7, 0.3), ("right", 0.7, -0.3), ("rear", -0.3, 0.0)):
        s.add(Spring(name, ("b", "ground"), ((x, y, 0.6), (x, y, 0.0)),
                     stiffness=4.0e3, damping=30.0))
    s.add(wing_class("w", wing_body, (0.45, 0.1, 0.9), span=1.4, chord=0.35,
               derivatives={"CXu": -0.05, "CXw": 0.3, "CXq": 0.1, "CZu": 0.4, "CZw": -4.5,
                            "CZq": -1.2, "Cmu": 0.02, "Cmw": -0.6, "Cmq": -2.0, "CYv": -0.3,
                            "Clp": -0.4, "Cnr": -0.1},
               rho=1.2, static={"CX": -0.02, "CZ": 0.5, "Cm": -0.05}, **wing_options))
    return s


@pytest.mark.parametrize("convention", ["consistent", "eom"])
def test_eom_example_wing_takes_the_twin(monkeypatch, convention):
    """eom_pkg's wing example: the float path builds the wing without its SymPy
    contributions, and equals the exact path."""
    exact = derive(eom_wing(), convention=convention)
    _no_exact_wing(monkeypatch)
    assert_float_equals_exact(exact, derive_numeric(eom_wing(), convention=convention))


@pytest.mark.parametrize("convention", ["consistent", "eom"])
@pytest.mark.parametrize("options", [
    {},
    {"apparent_mass": True},
    {"airspeed": 18.0},
    {"lift_curve": LiftCurve()},
    {"lift_curve": LiftCurve(), "apparent_mass": True, "airspeed": 12.0},
], ids=["plain", "apparent-mass", "airspeed", "stall", "stall-apparent-mass"])
def test_twinned_options_equal_exact(monkeypatch, convention, options):
    """Full bracket, static follower load with a moment, apparent mass, a given airspeed,
    the stall input and angle-of-attack output: twinned, and equal to the exact path
    (inputs and outputs by name)."""
    exact = derive(_sprung_wing(**options), convention=convention)
    _no_exact_wing(monkeypatch)
    num = derive_numeric(_sprung_wing(**options), convention=convention)
    assert num.inputs == [str(u) for u in exact.inputs]
    assert num.outputs == [str(y) for y in exact.outputs]
    assert_float_equals_exact(exact, num)


class _OtherWing(ItemWing):
    """A wing of another module: the twin is only for the items' own class."""


def test_wing_of_another_module_falls_back():
    """Falls back to its own (SymPy) contributions and still equals the exact path."""
    exact, num = _derive_both(lambda: _sprung_wing(_OtherWing), "consistent")
    assert_float_equals_exact(exact, num)


def test_lift_lag_goes_the_items_way(monkeypatch):
    """``unsteady`` is not twinned: the float path asks the item for its contributions
    (whose lag states it refuses by name, pointing to the exact path, which derives
    them)."""
    calls = []
    own = ItemWing.contributions

    def spy(self, ctx):
        calls.append(self.name)
        return own(self, ctx)

    monkeypatch.setattr(ItemWing, "contributions", spy)
    with pytest.raises(ModelError, match=r"w.*lag states .*derive this model with "
                                         r"symeom.derive"):
        derive_numeric(_sprung_wing(unsteady="jones"))
    assert calls == ["w"]
    assert symeom.derive(_sprung_wing(unsteady="jones")).M.rows > 0


@pytest.mark.parametrize(("change", "match"), [
    (dict(airspeed=0), "zero airspeed"),
    (dict(wing_body="nowhere"), "unknown body"),
    (dict(wing_body="ground", airspeed=5.0), "to itself"),
])
def test_errors_are_the_items(change, match):
    """Zero airspeed, an unknown body, a wing on ground: the exact item's errors."""
    for path in (derive, derive_numeric):
        with pytest.raises(ModelError, match=match):
            path(_sprung_wing(**change))


def test_flat_plate_numbers_in_numbers_out():
    """Floats in: the flat plate's coefficients in floats, equal to the exact ones (with
    the floats' rationals and an exact pi) to rounding; exact inputs keep pi exact and
    symbols stay symbols."""
    span, chord, alpha0 = 1.2, 0.3, -0.08
    floats = Wing.flat_plate("w", "b", (0, 0, 0), sp.Float(span), chord, alpha0)
    exact = Wing.flat_plate("w", "b", (0, 0, 0), sp.Rational(6, 5), sp.Rational(3, 10),
                            sp.Rational(-2, 25))
    assert not any(v.has(sp.pi) for v in floats.derivatives.values())
    assert all(v.has(sp.pi) for v in exact.derivatives.values())
    for k, v in exact.derivatives.items():
        assert float(floats.derivatives[k]) == pytest.approx(float(v), rel=1e-14)
    for k, v in exact.static.items():
        assert float(floats.static[k]) == pytest.approx(float(v), rel=1e-14)
    s = sp.Symbol("s", positive=True)
    symbolic = Wing.flat_plate("w", "b", (0, 0, 0), s, 0.3, alpha0)
    assert symbolic.derivatives["CZw"].free_symbols == {s}
    assert symbolic.derivatives["CZw"].has(sp.pi)
    with pytest.raises(ModelError, match="chord must be positive"):
        Wing.flat_plate("w", "b", (0, 0, 0), span, 0.0, alpha0)
