"""Bad input gives a ModelError subclass whose message names the item and the problem."""

from __future__ import annotations

import pytest

import symeom
from symeom import Body, FlexPoint, Link, RigidPoint, Spring, System, Wing


def block_system(name="block", mass=1.0, **body) -> System:
    s = System("test")
    b = s.add(Body(name, mass=mass, location=(0, 0, 1), **body))
    s.add(RigidPoint("slider", (b, "ground"), (0, 0, 1), forces=2, moments=3, axis=(0, 0, 1)))
    s.add(Spring("spring", (b, "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=10))
    return s


def test_valid_block_derives():
    eqs = symeom.derive(block_system())
    assert eqs.coordinates == ["block_z"]


def test_unknown_body():
    s = block_system()
    s.add(Spring("extra", ("block", "chassis"), ((0, 0, 1), (0, 0, 0)), stiffness=1))
    with pytest.raises(symeom.UnknownBodyError, match=r"'extra'.*unknown body 'chassis'"):
        symeom.derive(s)


def test_duplicate_item_name():
    s = block_system()
    with pytest.raises(symeom.DuplicateNameError, match=r"'spring'.*already"):
        s.add(Spring("spring", ("block", "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=1))


def test_zero_length_link():
    s = block_system()
    s.add(Link("rod", ("block", "ground"), ((0, 0, 1), (0, 0, 1))))
    with pytest.raises(symeom.GeometryError, match=r"'rod'.*zero length"):
        symeom.derive(s)


def test_zero_length_spring():
    s = block_system()
    s.add(Spring("coil", ("block", "ground"), ((0, 0, 0.5), (0, 0, 0.5)), stiffness=1))
    with pytest.raises(symeom.GeometryError, match=r"'coil'.*zero length"):
        symeom.derive(s)


def test_negative_mass():
    with pytest.raises(symeom.InertiaError, match=r"'block'.*negative mass"):
        symeom.derive(block_system(mass=-1.0))


def test_non_positive_definite_inertia():
    with pytest.raises(symeom.InertiaError, match=r"'block'.*not positive semi-definite"):
        symeom.derive(block_system(inertia=(1.0, 1.0, 1.0), products=(2.0, 0.0, 0.0)))


@pytest.mark.parametrize("axis, problem", [((0, 0, 0), "zero vector"),
                                           ((0, 0, 2), "must be a unit vector")])
def test_bad_axis(axis, problem):
    s = System("test")
    b = s.add(Body("block", mass=1, location=(0, 0, 1)))
    s.add(RigidPoint("slider", (b, "ground"), (0, 0, 1), forces=2, moments=3, axis=axis))
    with pytest.raises(symeom.GeometryError, match=rf"'slider'.*{problem}"):
        symeom.derive(s)


def test_redundant_constraints():
    s = block_system()
    s.add(RigidPoint("second slider", ("block", "ground"), (0, 0, 1), forces=2, moments=3,
                     axis=(0, 0, 1)))
    with pytest.raises(symeom.RedundantConstraintError, match=r"'second slider'.*repeat"):
        symeom.derive(s)


def test_contradictory_coordinate_choice():
    with pytest.raises(symeom.ContradictoryConstraintError, match="not independent"):
        symeom.derive(block_system(), coordinates=["block_x"])


def test_underconstrained_massless_body():
    """A massless node on a slider that nothing else holds has a free coordinate.

    (A massless node held by a spring is legal: it follows quasi-statically, see
    tests/test_core_reduction.py.)"""
    s = block_system()
    node = s.add(Body("node", mass=0, location=(0, 0, 2)))
    s.add(RigidPoint("node slider", (node, "ground"), (0, 0, 2), forces=2, moments=3,
                     axis=(0, 0, 1)))
    with pytest.raises(symeom.UnderconstrainedError, match=r"'node'.*massless"):
        symeom.derive(s)


def test_zero_mass_legal_when_constraints_determine_motion():
    """Like the thesis bell cranks (mbc = 0): a massless body carried by constraints."""
    s = block_system()
    crank = s.add(Body("crank", mass=0, location=(0.5, 0, 1)))
    s.add(RigidPoint("crank hinge", ("block", crank), (0.5, 0, 1), forces=3, moments=3))
    assert symeom.derive(s).coordinates == ["block_z"]


def test_no_dynamics():
    s = System("test")
    b = s.add(Body("block", mass=1, location=(0, 0, 1)))
    s.add(RigidPoint("weld", (b, "ground"), (0, 0, 1), forces=3, moments=3))
    with pytest.raises(symeom.NoDynamicsError, match="no degree of freedom"):
        symeom.derive(s)


def test_unbalanced_static_load():
    s = System("test")
    b = s.add(Body("block", mass=1, location=(0, 0, 1)))
    s.add(symeom.weight(b))
    with pytest.raises(symeom.StaticEquilibriumError, match="block_z"):
        symeom.derive(s)


def test_wing_without_airspeed():
    s = block_system()
    s.add(Wing.flat_plate("wing", "block", (0, 0, 1), 1.0, 0.2, 0.05))
    with pytest.raises(symeom.ModelError, match=r"'wing'.*zero airspeed"):
        symeom.derive(s)


@pytest.mark.parametrize("span, chord, which", [(0, 0.2, "span"), (1.0, -0.2, "chord")])
def test_wing_non_positive_geometry(span, chord, which):
    with pytest.raises(symeom.ModelError, match=rf"'wing'.*{which} must be positive"):
        Wing("wing", "block", (0, 0, 1), span, chord)


def test_wing_unknown_derivative():
    with pytest.raises(symeom.ModelError, match=r"'wing'.*unknown derivative name.*CLalpha"):
        Wing("wing", "block", (0, 0, 1), 1.0, 0.2, derivatives={"CLalpha": 5.0})


def test_unknown_model_parameter():
    from symeom.models.half_car import half_car

    with pytest.raises(symeom.ParameterError, match="unknown parameter.*kk"):
        half_car(kk=1.0)


def test_flex_point_bad_count():
    with pytest.raises(symeom.ModelError, match=r"'bush'.*forces must be 0, 1, 2 or 3"):
        FlexPoint("bush", ("block", "ground"), (0, 0, 0), forces=4, moments=0)
