"""Single items against textbook results: beam, inerter, torsion spring, pendulum, coordinates."""

from __future__ import annotations

import sympy as sp

import symeom
from symeom import Beam, Body, Link, RigidPoint, Spring, System, weight

P = lambda n: sp.Symbol(n, positive=True)  # noqa: E731


def test_guided_cantilever_beam_stiffness_is_12_EI_over_L3():
    """A massless beam from a wall to a block that slides without rotating: k = 12 EI / L^3."""
    EI, L, m = P("EI"), P("L"), P("m")
    s = System("beam")
    b = s.add(Body("block", mass=m, location=(L, 0, 0)))
    s.add(RigidPoint("guide", (b, "ground"), (L, 0, 0), forces=2, moments=3, axis=(0, 0, 1)))
    s.add(Beam("beam", ("ground", b), ((0, 0, 0), (L, 0, 0)), stiffness=(EI, EI),
               perp=(0, 0, 1)))
    eqs = symeom.derive(s)
    assert eqs.coordinates == ["block_z"]
    assert sp.simplify(eqs.K[0, 0] - 12 * EI / L**3) == 0


def test_inerter_adds_to_the_mass():
    m, k, bi = P("m"), P("k"), P("b")
    s = System("inerter")
    blk = s.add(Body("block", mass=m, location=(0, 0, 1)))
    s.add(RigidPoint("slider", (blk, "ground"), (0, 0, 1), forces=2, moments=3, axis=(0, 0, 1)))
    s.add(Spring("spring", (blk, "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=k, inertance=bi))
    eqs = symeom.derive(s)
    assert sp.simplify(eqs.M[0, 0] - (m + bi)) == 0 and sp.simplify(eqs.K[0, 0] - k) == 0


def test_torsion_spring_on_a_shaft():
    """A disc on a torsion spring about z: I psi'' + kt psi = 0."""
    I, kt = P("I"), P("kt")
    s = System("torsion")
    d = s.add(Body("disc", mass=1, inertia=(1, 1, I), location=(0, 0, 0)))
    s.add(RigidPoint("bearing", (d, "ground"), (0, 0, 0), forces=3, moments=2, axis=(0, 0, 1)))
    s.add(Spring("shaft", (d, "ground"), ((0, 0, 0), (0, 0, -1)), stiffness=kt, twist=True))
    eqs = symeom.derive(s)
    assert eqs.coordinates == ["disc_yaw"]
    assert sp.simplify(eqs.M[0, 0] - I) == 0 and sp.simplify(eqs.K[0, 0] - kt) == 0


def test_pendulum_gravity_stiffness_from_load_and_hinge_preload():
    """Point mass m hanging a distance l below a hinge: m l^2 theta'' + m g l theta = 0.

    The stiffness comes only from the preload: the weight's load stiffness and
    the hinge force's tangent stiffness, so it checks both.
    """
    m, g, l = P("m"), P("g"), P("l")
    s = System("pendulum")
    bob = s.add(Body("bob", mass=m, location=(0, 0, -l)))
    s.add(weight(bob, g))
    s.add(RigidPoint("pivot", (bob, "ground"), (0, 0, 0), forces=3, moments=2, axis=(0, 1, 0)))
    eqs = symeom.derive(s, coordinates=["bob_pitch"])
    assert sp.simplify(eqs.M[0, 0] - m * l**2) == 0
    assert sp.simplify(eqs.K[0, 0] - m * g * l) == 0
    default = symeom.derive(s)  # the bob's x is preferred (translations first)
    assert default.coordinates == ["bob_x"]
    assert sp.simplify(default.K[0, 0] / default.M[0, 0] - g / l) == 0


def test_string_pendulum_with_a_link():
    """The same pendulum held by a massless link (tension preload): planar x, same frequency."""
    m, g, l = P("m"), P("g"), P("l")
    s = System("string pendulum")
    bob = s.add(Body("bob", mass=m, location=(0, 0, -l)))
    s.add(weight(bob, g))
    s.add(RigidPoint("plane", (bob, "ground"), (0, 0, -l), forces=1, moments=3, axis=(0, 1, 0)))
    s.add(Link("string", (bob, "ground"), ((0, 0, -l), (0, 0, 0))))
    eqs = symeom.derive(s)
    assert eqs.coordinates == ["bob_x"]
    assert sp.simplify(eqs.K[0, 0] / eqs.M[0, 0] - g / l) == 0
    assert sp.simplify(eqs.preloads["string"][0] - m * g) == 0


def test_chosen_coordinates_as_combinations():
    """Bounce-pitch in suspension-point coordinates z_f = z - a theta, z_r = z + b theta.

    With p = T x, T = inverse of [[1, -a], [1, b]], the mass matrix must be
    T^T diag(m, I) T (a hand transform of eq. 2.49's M).
    """
    from symeom.models.bounce_pitch import bounce_pitch

    a, b, m, I = (sp.Symbol(n, real=True) for n in ("a", "b", "m", "I"))
    coords = [("front_point_z", {"chassis_z": 1, "chassis_pitch": -a}),
              ("rear_point_z", {"chassis_z": 1, "chassis_pitch": b})]
    eqs = symeom.derive(bounce_pitch(symbolic=("a", "b", "m", "I"), u=0), coordinates=coords)
    assert eqs.coordinates == ["front_point_z", "rear_point_z"]
    T = sp.Matrix([[1, -a], [1, b]]).inv()
    assert (eqs.M - T.T * sp.diag(m, I) * T).applyfunc(sp.simplify).is_zero_matrix
