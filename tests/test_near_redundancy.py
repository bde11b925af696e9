"""Constraints redundant to within rounding are not taken as independent silently.

Two bearings meant to share an axis, or the hinges of a four-bar meant to be
parallel, whose directions come from hard points rounded to 6 digits, are
exactly independent: decided exactly, they lock the motion they were meant to
allow.  symeom refuses them, naming the constraints, unless the system declares
``redundant_constraints="least_norm"`` (the model means redundant constraints),
which takes rows redundant to within 1e-4 as redundant.

References, derived here: a body hinged at its centre of mass about a unit
axis ``n``, held by a torsion spring ``k_r`` on all three rotations, has the one
root pair ``+-j sqrt(k_r / n^T J n)``; the four-bar's roots are those of the same
linkage with exact rational geometry (axis (2, 3, 6)/7 for every hinge), whose
exact redundancy the least-norm option has always handled.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import symeom
from symeom import Body, FlexPoint, NhPoint, RigidPoint, System
from symeom.errors import ModelWarning, RedundantConstraintError

N = np.array([2.0, 3.0, 6.0]) / 7.0  # a rational unit axis, oblique to every plane
E1 = np.array([3.0, -6.0, 2.0]) / 7.0  # completes it to a rational orthonormal triple
E2 = np.array([6.0, 2.0, -3.0]) / 7.0


def _rounded_axis(point: np.ndarray, decimals: int = 6, half: float = 0.05
                  ) -> tuple[float, ...]:
    """A hinge axis as CAD gives it: from two hard points ``2 half`` apart on the axis,
    rounded to ``decimals`` [m] (6: 1 um), normalized in floating point."""
    d = np.round(point + half * N, decimals) - np.round(point - half * N, decimals)
    return tuple(float(c) for c in d / np.linalg.norm(d))


def door(rounded: bool, redundant: str = "error") -> System:
    """A body (J = diag(2, 3, 4) kg m^2) hinged by two bearings on the axis N through its
    centre of mass (the origin) and 0.4 m along it; a torsion spring k_r = 50 N m/rad."""
    s = System("door", redundant_constraints=redundant)
    s.add(Body("door", mass=10, inertia=(2, 3, 4)))
    upper = 0.4 * N
    if rounded:
        axes = (_rounded_axis(np.zeros(3)), _rounded_axis(upper))
        upper = np.round(upper, 6)
    else:
        axes = ((2 / 7, 3 / 7, 6 / 7),) * 2
    for name, at, axis in (("lower bearing", (0, 0, 0), axes[0]),
                           ("upper bearing", tuple(upper), axes[1])):
        s.add(RigidPoint(name, ("door", "ground"), at, forces=3, moments=2, axis=axis))
    s.add(FlexPoint("torsion", ("door", "ground"), (0, 0, 0), forces=0, moments=3,
                    stiffness=(0, 50)))
    return s


def _door_roots() -> np.ndarray:
    """+-j sqrt(k_r / n^T J n): n^T J n = (2*4 + 3*9 + 4*36) / 49 = 179/49 kg m^2."""
    w = np.sqrt(50 / (179 / 49))
    return np.array([1j * w, -1j * w])


def test_nearly_coaxial_bearings_are_refused_naming_both():
    with pytest.raises(RedundantConstraintError,
                       match=r"nearly redundant constraints: 'lower bearing', 'upper bearing' "
                             r"are independent only by .*remove 1 degree\(s\) of freedom.*"
                             r"give the axes and points exactly"):
        symeom.derive(door(rounded=True))


def test_nearly_coaxial_bearings_declared_redundant_give_the_hinge():
    with pytest.warns(ModelWarning, match=r"'upper bearing'.*to within rounding"):
        eqs = symeom.derive(door(rounded=True, redundant="least_norm"))
    assert len(eqs.coordinates) == 1
    w = eqs.compile().eigenvalues()
    np.testing.assert_allclose(w, _door_roots(), rtol=1e-5)  # the axes differ by ~1e-5


def test_exact_coaxial_bearings_are_redundant_exactly():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        eqs = symeom.derive(door(rounded=False, redundant="least_norm"))
    assert not any("within rounding" in str(c.message) for c in caught)
    np.testing.assert_allclose(eqs.compile().eigenvalues(), _door_roots(), rtol=1e-12)
    with pytest.raises(RedundantConstraintError, match="redundant constraints: 'upper bearing'"):
        symeom.derive(door(rounded=False))


def four_bar(rounded: bool, redundant: str = "least_norm") -> System:
    """A four-bar in the plane normal to N: ground pivots A, D, crank AB, coupler BC,
    rocker CD (plane coordinates A (0, 0), B (1, 2), C (4, 3), D (5, 0), times 0.1 m along
    E1, E2); a torsion spring at A.  Every hinge is a RigidPoint holding 3 forces and
    2 moments, so the planar linkage has 3 redundant rows.  ``rounded``: hard points to
    0.01 mm, each hinge axis from two bushing points 0.2 m apart."""
    plane = {"A": (0, 0), "B": (1, 2), "C": (4, 3), "D": (5, 0)}
    if rounded:
        true = {k: 0.1 * (x * E1 + y * E2) for k, (x, y) in plane.items()}
        pts = {k: np.round(p, 5) for k, p in true.items()}
        axis = {k: _rounded_axis(p, 5, 0.1) for k, p in true.items()}
        mid = {k: tuple(np.round((pts[a] + pts[b]) / 2, 5)) for k, (a, b) in
               {"crank": "AB", "coupler": "BC", "rocker": "CD"}.items()}
        at = {k: tuple(float(c) for c in p) for k, p in pts.items()}
    else:
        from fractions import Fraction as Q

        e1, e2 = [Q(3, 7), Q(-6, 7), Q(2, 7)], [Q(6, 7), Q(2, 7), Q(-3, 7)]
        at = {k: tuple(Q(x, 10) * a + Q(y, 10) * b for a, b in zip(e1, e2, strict=True))
              for k, (x, y) in plane.items()}
        axis = {k: (Q(2, 7), Q(3, 7), Q(6, 7)) for k in plane}
        mid = {k: tuple((p + q) / 2 for p, q in zip(at[a], at[b], strict=True)) for k, (a, b) in
               {"crank": "AB", "coupler": "BC", "rocker": "CD"}.items()}
    s = System("four_bar", redundant_constraints=redundant)
    for k, mass in (("crank", 1), ("coupler", 2), ("rocker", 1.5)):
        s.add(Body(k, mass=mass, inertia=(0.01, 0.01, 0.01), location=mid[k]))
    for name, bodies, p in (("A", ("crank", "ground"), "A"), ("B", ("crank", "coupler"), "B"),
                            ("C", ("coupler", "rocker"), "C"), ("D", ("rocker", "ground"), "D")):
        s.add(RigidPoint(f"hinge {name}", bodies, at[p], forces=3, moments=2, axis=axis[p]))
    s.add(FlexPoint("spring A", ("crank", "ground"), at["A"], forces=0, moments=3,
                    stiffness=(0, 20)))
    return s


def test_four_bar_with_rounded_geometry():
    """Refused as it stands; declared redundant it moves as the exact linkage does."""
    with pytest.raises(RedundantConstraintError, match=r"nearly redundant constraints: .*'hinge"):
        symeom.derive(four_bar(rounded=True, redundant="error"))
    with pytest.warns(ModelWarning):
        exact = symeom.derive(four_bar(rounded=False))
    with pytest.warns(ModelWarning, match="to within rounding"):
        rounded = symeom.derive(four_bar(rounded=True))
    assert len(exact.coordinates) == len(rounded.coordinates) == 1
    np.testing.assert_allclose(rounded.compile().eigenvalues(), exact.compile().eigenvalues(),
                               rtol=1e-4)


def test_float_path_refuses_and_accepts_alike():
    """The float path (:func:`symeom.derive_numeric`) decides ranks to 1e-9, so rounded
    axes are independent there too: it must refuse them with the same message, and
    under least norm give the same hinge as the exact path."""
    with pytest.raises(RedundantConstraintError,
                       match=r"nearly redundant constraints: 'lower bearing', 'upper bearing'"):
        symeom.derive_numeric(door(rounded=True))
    with pytest.raises(RedundantConstraintError, match=r"nearly redundant constraints: .*'hinge"):
        symeom.derive_numeric(four_bar(rounded=True, redundant="error"))
    with pytest.warns(ModelWarning, match=r"'upper bearing'.*to within rounding"):
        eqs = symeom.derive_numeric(door(rounded=True, redundant="least_norm"))
    assert len(eqs.coordinates) == 1
    np.testing.assert_allclose(eqs.compile().eigenvalues(), _door_roots(), rtol=1e-5)
    with pytest.warns(ModelWarning, match="to within rounding"):
        rounded = symeom.derive_numeric(four_bar(rounded=True))
    with pytest.warns(ModelWarning):
        exact = symeom.derive(four_bar(rounded=False))
    np.testing.assert_allclose(rounded.compile().eigenvalues(), exact.compile().eigenvalues(),
                               rtol=1e-4)


def z_door(redundant: str = "error") -> System:
    """The door hinged about the global z axis: the upper bearing's axis tilted by 1e-6 rad
    (about x) as rounding leaves it.  Exactly it is locked; as meant it turns about z with
    the torsion spring: +-j sqrt(k_r / J_zz) = +-j sqrt(50 / 4)."""
    s = System("z_door", redundant_constraints=redundant)
    s.add(Body("door", mass=10, inertia=(2, 3, 4)))
    tilt = 1e-6
    for name, at, axis in (("lower bearing", (0, 0, 0), (0, 0, 1)),
                           ("upper bearing", (0, 0, 0.4), (0, np.sin(tilt), np.cos(tilt)))):
        s.add(RigidPoint(name, ("door", "ground"), at, forces=3, moments=2, axis=axis))
    s.add(FlexPoint("torsion", ("door", "ground"), (0, 0, 0), forces=0, moments=3,
                    stiffness=(0, 50)))
    return s


def test_a_rounded_hinge_about_a_global_axis_is_found():
    """The yaw column of the hinge about z holds only the 1e-6 of the tilt: scaled column
    by column it would look like an independent motion (and the door was locked, 'no
    degree of freedom'); the rule scales rotations together and so sees it."""
    for derive in (symeom.derive, symeom.derive_numeric):
        with pytest.raises(RedundantConstraintError,
                           match=r"nearly redundant constraints: 'lower bearing', "
                                 r"'upper bearing'"):
            derive(z_door())
        with pytest.warns(ModelWarning, match="to within rounding"):
            eqs = derive(z_door("least_norm"))
        assert eqs.coordinates == ["door_yaw"]
        w = np.sqrt(50 / 4)
        np.testing.assert_allclose(np.sort(eqs.compile().eigenvalues().imag), [-w, w],
                                   rtol=1e-9)


# velocity (nonholonomic) constraints: knife edges on a cart
M_CART, IZ, A, KX, KY, KT = 2.0, 0.5, 0.4, 8.0, 3.0, 5.0


def cart(second: str | None, angle: float = 0.0, redundant: str = "error") -> System:
    """A cart (m = 2 kg, J_zz = 0.5 kg m^2) held in the ground plane (z, roll, pitch), on
    springs k_x = 8 N/m, k_y = 3 N/m and k_t = 5 N m/rad at its centre (the origin), with a
    knife edge at P = (a, 0, 0), a = 0.4 m, that stops the velocity of P along y.
    ``second``: "edge" adds a second knife edge at P stopping the velocity along
    (-sin angle, cos angle, 0); "guide" a RigidPoint holding P's displacement along it."""
    s = System("cart", redundant_constraints=redundant)
    s.add(Body("cart", mass=M_CART, inertia=(1, 1, IZ)))
    s.add(RigidPoint("plane", ("cart", "ground"), (0, 0, 0), forces=1, moments=2,
                     axis=(0, 0, 1)))
    for name, axis, k in (("k_x", (1, 0, 0), KX), ("k_y", (0, 1, 0), KY)):
        s.add(FlexPoint(name, ("cart", "ground"), (0, 0, 0), forces=1, moments=0, axis=axis,
                        stiffness=(k, 0)))
    s.add(FlexPoint("k_t", ("cart", "ground"), (0, 0, 0), forces=0, moments=1, axis=(0, 0, 1),
                    stiffness=(0, KT)))
    s.add(NhPoint("front edge", ("cart", "ground"), (A, 0, 0), forces=1, moments=0,
                  axis=(0, 1, 0)))
    axis = (-np.sin(angle), np.cos(angle), 0)
    if second == "edge":
        s.add(NhPoint("rear edge", ("cart", "ground"), (A, 0, 0), forces=1, moments=0,
                      axis=axis))
    elif second == "guide":
        s.add(RigidPoint("guide", ("cart", "ground"), (A, 0, 0), forces=1, moments=0,
                         axis=axis))
    return s


def _yaw_about_p() -> float:
    """The cart turning about P (x fixed, y = -a psi): J_P psi'' = -(k_t + a^2 k_y) psi with
    J_P = J_zz + m a^2, so +-j sqrt((k_t + a^2 k_y) / (J_zz + m a^2))."""
    return float(np.sqrt((KT + A**2 * KY) / (IZ + M_CART * A**2)))


def _roots(eqs: object) -> np.ndarray:
    return np.sort_complex(eqs.compile().eigenvalues())  # type: ignore[attr-defined]


def test_one_knife_edge_keeps_the_cart_s_longitudinal_and_yaw_freedom():
    """The velocity of P along y is -a psi' + y' = 0 (y' = -a psi'), x is free: states
    x, y, psi and the speeds x', psi'.  m x'' = -k_x x gives +-j sqrt(k_x/m) = +-2j; the
    yaw about P gives +-j sqrt((k_t + a^2 k_y)/(J_zz + m a^2)); y + a psi is constant
    (one zero root)."""
    w = _yaw_about_p()
    expected = np.sort_complex(np.array([0, 2j, -2j, 1j * w, -1j * w]))
    for derive in (symeom.derive, symeom.derive_numeric):
        eqs = derive(cart(None))
        assert len(eqs.speeds) == 2
        np.testing.assert_allclose(_roots(eqs), expected, atol=1e-9)


def test_knife_edges_a_rounding_apart_are_refused_naming_both():
    """Two knife edges at P whose directions differ by 1e-7 rad are, exactly, independent:
    they would stop P in x too (the cart loses its longitudinal motion, the +-2j pair).
    Refused by both paths with the holonomic rule's message; declared redundant, the
    second is left out and the cart is on one knife edge again."""
    w = _yaw_about_p()
    one_edge = np.sort_complex(np.array([0, 2j, -2j, 1j * w, -1j * w]))
    for derive in (symeom.derive, symeom.derive_numeric):
        with pytest.raises(RedundantConstraintError,
                           match=r"nearly redundant constraints: 'front edge', 'rear edge' are "
                                 r"independent only by .*remove 1 degree\(s\) of freedom"):
            derive(cart("edge", 1e-7))
        with pytest.warns(ModelWarning, match=r"nearly redundant nonholonomic constraints "
                                              r".*'front edge', 'rear edge'.*left out"):
            eqs = derive(cart("edge", 1e-7, redundant="least_norm"))
        np.testing.assert_allclose(_roots(eqs), one_edge, atol=1e-6)


def test_knife_edges_at_a_clear_angle_pivot_the_cart_about_their_point():
    """At 30 degrees the two knife edges stop P in the plane (x' = 0, y' = -a psi'): one
    speed, the cart turns about P.  Roots: 0 (x stays), 0 (y + a psi stays) and
    +-j sqrt((k_t + a^2 k_y)/(J_zz + m a^2))."""
    w = _yaw_about_p()
    expected = np.sort_complex(np.array([0, 0, 1j * w, -1j * w]))
    for derive in (symeom.derive, symeom.derive_numeric):
        eqs = derive(cart("edge", np.pi / 6))
        assert len(eqs.speeds) == 1
        np.testing.assert_allclose(_roots(eqs), expected, atol=1e-9)


def test_a_knife_edge_nearly_along_a_guide_is_refused():
    """A knife edge 1e-7 rad from a holonomic guide at the same point repeats it to within
    rounding (it would stop x as well): refused naming both, in both paths."""
    for derive in (symeom.derive, symeom.derive_numeric):
        with pytest.raises(RedundantConstraintError,
                           match=r"nearly redundant constraints: 'guide', 'front edge'"):
            derive(cart("guide", 1e-7))
