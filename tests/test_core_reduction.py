"""The reduction's newer abilities, each against a hand result.

* massless coordinates: first order when damped (a spring and a damper in
  series), condensed when only sprung (springs in series);
* ``coordinates="joints"`` (hinge angles), also for the symbolic bicycle;
* redundant constraints declared with ``redundant_constraints="least_norm"``;
* a statically indeterminate preload with a free but unloaded direction;
* decisions that do not depend on the scale of the numbers.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import sympy as sp

import symeom
from symeom import Body, FlexPoint, Link, Load, RigidPoint, Spring, System, weight

P = lambda n: sp.Symbol(n, positive=True)  # noqa: E731


def slider(s, body, z):
    s.add(RigidPoint(f"{body} slider", (body, "ground"), (0, 0, z), forces=2, moments=3,
                     axis=(0, 0, 1)))


def eig(eqs, **params):
    return np.sort_complex(np.linalg.eigvals(np.asarray(eqs.compile().state_space(**params).A,
                                                        dtype=float)))


# ------------------------------------------------------------------ massless coordinates
def kelvin_voigt_maxwell(m, k, c) -> System:
    """Block m on spring k and damper c to ground, and through a damper c to a massless
    node held by a spring k to ground (a Maxwell element in parallel)."""
    s = System("freqdamp")
    s.add(Body("block", mass=m, location=(0, 0, 1)))
    slider(s, "block", 1)
    s.add(Body("node", mass=0, location=(0, 0, 0.5)))
    slider(s, "node", 0.5)
    s.add(FlexPoint("series damper", ("block", "node"), (0, 0, 0.75), 1, 0, axis=(0, 0, 1),
                    damping=(c, 0)))
    s.add(FlexPoint("series spring", ("node", "ground"), (0, 0, 0.25), 1, 0, axis=(0, 0, 1),
                    stiffness=(k, 0)))
    s.add(FlexPoint("parallel", ("block", "ground"), (0, 0, 0.25), 1, 0, axis=(0, 0, 1),
                    stiffness=(k, 0), damping=(c, 0)))
    return s


def test_damped_massless_node_is_a_first_order_coordinate():
    """Force balance on the node: c (z' - x') + k z = 0.  With x: m x'' + c x' + k x +
    c (x' - z') = 0, the characteristic polynomial is m c s^3 + (m k + c^2) s^2 + 3 c k s
    + k^2 (three states: x, x', z)."""
    m, k, c = 1.0, 100.0, 2.0
    eqs = symeom.derive(kelvin_voigt_maxwell(m, k, c))
    assert eqs.coordinates == ["block_z", "node_z"] and eqs.speeds == ["block_z_dot"]
    np.testing.assert_allclose(eig(eqs), np.sort_complex(np.roots([m * c, m * k + c * c,
                                                                   3 * c * k, k * k])),
                               rtol=1e-12)
    sym = symeom.derive(kelvin_voigt_maxwell(P("m"), P("k"), P("c")))
    s = sp.Symbol("s")
    A = sym.state_space()[0]
    poly = sp.factor((s * sp.eye(3) - A).det())
    m_, k_, c_ = P("m"), P("k"), P("c")
    expected = (m_ * c_ * s**3 + (m_ * k_ + c_**2) * s**2 + 3 * c_ * k_ * s + k_**2) / (m_ * c_)
    assert sp.simplify(poly - expected) == 0


def test_sprung_massless_node_is_condensed():
    """Springs in series: the massless node follows quasi-statically and the block sees
    k1 k2 / (k1 + k2); the node's displacement reads k1 / (k1 + k2) of the block's."""
    m, k1, k2 = P("m"), P("k1"), P("k2")
    s = System("series")
    s.add(Body("block", mass=m, location=(0, 0, 2)))
    slider(s, "block", 2)
    s.add(Body("node", mass=0, location=(0, 0, 1)))
    slider(s, "node", 1)
    s.add(Spring("upper", ("block", "node"), ((0, 0, 2), (0, 0, 1)), stiffness=k1))
    s.add(Spring("lower", ("node", "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=k2))
    s.add(symeom.Sensor("node z", ("ground", "node"), ((0, 0, 0), (0, 0, 1))))
    eqs = symeom.derive(s)
    assert eqs.coordinates == ["block_z"]
    assert sp.simplify(eqs.K[0, 0] - k1 * k2 / (k1 + k2)) == 0
    assert eqs.M == sp.Matrix([[m]])
    assert sp.simplify(eqs.Cq[0, 0] - k1 / (k1 + k2)) == 0


def test_massless_body_held_by_nothing_is_refused():
    s = System("free node")
    s.add(Body("block", mass=1, location=(0, 0, 1)))
    slider(s, "block", 1)
    s.add(Spring("spring", ("block", "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=5))
    s.add(Body("node", mass=0, location=(0, 0, 2)))
    slider(s, "node", 2)
    with pytest.raises(symeom.UnderconstrainedError, match=r"'node'.*massless"):
        symeom.derive(s)


# ------------------------------------------------------------------ joint coordinates
def test_joint_coordinates_give_the_hinge_angle():
    """Compound pendulum hinged about y at distance L above its centre of mass:
    omega^2 = m g L / (I + m L^2) in the hinge angle."""
    m, g, L, inertia = P("m"), P("g"), P("L"), P("I")
    s = System("pendulum")
    bob = s.add(Body("bob", mass=m, inertia=(inertia, inertia, inertia), location=(0, 0, -L)))
    s.add(weight(bob, g))
    s.add(RigidPoint("hinge", ("ground", bob), (0, 0, 0), forces=3, moments=2, axis=(0, 1, 0)))
    eqs = symeom.derive(s, coordinates="joints")
    assert eqs.coordinates == ["hinge_angle"]
    assert sp.simplify(eqs.K[0, 0] / eqs.M[0, 0] - m * g * L / (inertia + m * L**2)) == 0
    assert symeom.derive(s).coordinates == ["bob_x"]  # the default is unchanged


def test_symbolic_bicycle_in_joint_coordinates():
    """The fully symbolic Whipple bicycle in joint coordinates (steer and wheel hinge
    angles, then the rear frame's rotations and translations); at the benchmark
    parameters its roots are those of Meijaard et al.'s (2007) benchmark matrices at
    v = 5 m/s (their M q'' + v C1 q' + (g K0 + v^2 K2) q = 0)."""
    from symeom.models.bicycle import PARAMETERS, bicycle

    eqs = symeom.derive(bicycle(symbolic="all"), coordinates="joints")
    assert eqs.coordinates[:3] == ["steering_head_angle", "rear_axle_angle", "front_axle_angle"]
    assert eqs.speeds == ["steering_head_angle_dot", "rear_axle_angle_dot",
                          "rear_frame_roll_dot"]
    values = {p.name: p.default for p in PARAMETERS}
    values["v"] = 5.0
    s = eig(eqs, **values)
    nonzero = s[np.abs(s) > 1e-6]
    from meijaard2007 import ROOTS_V5

    want = np.sort_complex(ROOTS_V5)
    np.testing.assert_allclose(np.sort_complex(nonzero), want, rtol=1e-8)


def test_symbolic_bicycle_in_default_coordinates_warns_and_names_joints():
    """Issue 11: the fully symbolic bicycle in its default coordinates did not finish in
    10 minutes, silently.  Its constraint map there divides by symbolic lever arms (405
    operations, against 66 in joint coordinates): derive warns before the slow part and
    names the joint coordinates.  The numeric bicycle, one with only the speed symbolic,
    and the symbolic one in joint coordinates do not warn."""
    from symeom.models.bicycle import bicycle

    with warnings.catch_warnings():
        warnings.simplefilter("error", symeom.ModelWarning)
        with pytest.raises(symeom.ModelWarning, match=r"divides by symbolic lever arms "
                           r"\(405 operations\).*coordinates='joints' \(steering_head_angle"):
            symeom.derive(bicycle(symbolic="all"))  # stops at the warning
        symeom.derive(bicycle())
        symeom.derive(bicycle(symbolic=("v",)))
        symeom.derive(bicycle(symbolic="all"), coordinates="joints")


# ------------------------------------------------------------------ redundant constraints
def hung_by_four_links(redundant: str) -> System:
    """A block (mass m, yaw inertia I) hung at (0, 0, 0) by four vertical links of length
    L from the corners (+-r, +-r, L) of a square: one link more than the 3 that suffice."""
    s = System("quadrifilar", redundant_constraints=redundant)
    block = s.add(Body("block", mass=2.0, inertia=(1.0, 1.0, 0.5), location=(0, 0, 0)))
    s.add(weight(block, 9.81))
    for k, (x, y) in enumerate(((1, 1), (-1, 1), (-1, -1), (1, -1))):
        r = 0.3
        s.add(Link(f"link {k + 1}", ("block", "ground"), ((r * x, r * y, 0), (r * x, r * y, 1.5))))
    return s


def test_redundant_constraints_are_refused_unless_declared():
    with pytest.raises(symeom.RedundantConstraintError, match="link"):
        symeom.derive(hung_by_four_links("error"))


def test_declared_redundant_links_share_the_weight_by_least_norm():
    """Quadrifilar suspension: by symmetry (and least norm) each link carries m g / 4; the
    block swings as a pendulum of length L, and yaws with omega^2 = m g rho^2 / (L I),
    rho = r sqrt(2) (the classic multifilar result)."""
    m, g, L, inertia, r = 2.0, 9.81, 1.5, 0.5, 0.3
    with pytest.warns(symeom.ModelWarning, match="least norm"):
        eqs = symeom.derive(hung_by_four_links("least_norm"))
    for k in range(1, 5):
        assert float(eqs.preloads[f"link {k}"][0]) == pytest.approx(m * g / 4, rel=1e-12)
    w = np.sort(np.abs(eig(eqs).imag))[::2]
    want = np.sort([np.sqrt(g / L), np.sqrt(g / L), np.sqrt(m * g * 2 * r**2 / (L * inertia))])
    np.testing.assert_allclose(w, want, rtol=1e-10)


# ------------------------------------------------------------------ preloads
def test_indeterminate_preload_with_a_free_unloaded_direction():
    """Two parallel vertical springs under a 10 N load, the body free along x (no stiffness,
    no load there): each spring carries 5 N, whatever x does."""
    s = System("two springs")
    s.add(Body("b", mass=1, inertia=(1, 1, 1), location=(0, 0, 1)))
    s.add(RigidPoint("plane", ("b", "ground"), (0, 0, 1), forces=1, moments=3, axis=(0, 1, 0)))
    for name in ("f1", "f2"):
        s.add(FlexPoint(name, ("b", "ground"), (0, 0, 1), 1, 0, axis=(0, 0, 1),
                        stiffness=(100, 0)))
    s.add(Load("w", "b", (0, 0, 1), force=(0, 0, -10)))
    eqs = symeom.derive(s)
    assert eqs.preloads["f1"][0] == 5 and eqs.preloads["f2"][0] == 5
    assert eqs.K == sp.Matrix([[0, 0], [0, 200]])


@pytest.mark.parametrize("k", [1e2, 1e4, 1e6, 1e8])
def test_two_blocks_with_gravity_at_any_stiffness(k):
    """Issue 12: two blocks on vertical sliders with their weights, springs lower-ground,
    between, upper-ground (statically indeterminate): M = I, K = [[2k, -k], [-k, 2k]] at any
    scale of k (the decision once depended on the scale)."""
    s = System("two blocks")
    for name, z in (("lower", 1), ("upper", 2)):
        b = s.add(Body(name, mass=1, location=(0, 0, z)))
        s.add(weight(b))
        slider(s, name, z)
    s.add(Spring("ground spring", ("lower", "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=k))
    s.add(Spring("middle", ("upper", "lower"), ((0, 0, 2), (0, 0, 1)), stiffness=k))
    s.add(Spring("top", ("upper", "ground"), ((0, 0, 2), (0, 0, 3)), stiffness=k))
    eqs = symeom.derive(s)
    kk = sp.nsimplify(k)
    assert eqs.M == sp.eye(2)
    assert eqs.K == sp.Matrix([[2 * kk, -kk], [-kk, 2 * kk]])
    # by hand: K x = -m g (1, 1) gives x = -(m g / k)(1, 1): the ground spring is compressed
    # by m g, the middle one not at all, the top one stretched by m g (tension positive)
    g = sp.Rational("9.81")
    assert eqs.preloads["ground spring"][0] == -g
    assert eqs.preloads["middle"][0] == 0
    assert eqs.preloads["top"][0] == g


def test_a_tiny_mass_is_a_mass():
    """A 1e-10 kg proof mass (a MEMS model in SI units) on a 1 N/m spring: omega = 1e5 rad/s."""
    s = System("mems")
    s.add(Body("proof", mass=1e-10, location=(0, 0, 1)))
    slider(s, "proof", 1)
    s.add(Spring("flexure", ("proof", "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=1.0))
    np.testing.assert_allclose(np.abs(eig(symeom.derive(s)).imag), [1e5, 1e5], rtol=1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        symeom.derive(s)
