"""Spinning bodies: what the linearization can represent, and contacts that should roll.

Issue 12: a body spinning about a principal axis that is not an axis of symmetry
was linearized with constant coefficients in non-spinning axes, giving a stable
pair +-1.1547i where Euler's equations give the intermediate-axis instability
+-0.577.  It is refused now; a symmetric spin still derives, with the inertial
nutation frequency.  A spinning wheel's contact without ``rolling_axis`` warns.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import symeom
from symeom import Body, NhPoint, RigidPoint, System, weight


def free_spinner(inertia, omega) -> System:
    s = System("spinner")
    s.add(Body("top", mass=1, inertia=inertia, angular_velocity=omega))
    return s


def test_spin_about_the_intermediate_axis_is_refused():
    """Euler: I1 w1' = (I2 - I3) W w3, I3 w3' = (I1 - I2) W w1 about the middle axis y
    (I = 1, 2, 3; W = 1) gives s^2 = W^2 (I2 - I3)(I1 - I2) / (I1 I3) = 1/3: unstable.
    symeom's constant-coefficient form cannot give that, so it refuses."""
    with pytest.raises(symeom.ModelError, match=r"'top'.*not an axis of symmetry"):
        symeom.derive(free_spinner((1, 2, 3), (0, 1, 0)))


def test_spin_about_a_symmetry_axis_nutates_at_c_omega_over_a():
    """A free body symmetric about its spin axis (A = 1 across, C = 2 along, W = 3 rad/s):
    in non-spinning axes the transverse rotations nutate at C W / A = 6 rad/s."""
    eqs = symeom.derive(free_spinner((1, 2, 1), (0, 3, 0)))
    s = np.linalg.eigvals(np.asarray(eqs.compile().state_space().A, dtype=float))
    nutation = sorted(abs(x.imag) for x in s if abs(x) > 1e-9)
    np.testing.assert_allclose(nutation, [6.0, 6.0], rtol=1e-12)


def test_spin_off_a_principal_axis_is_refused():
    with pytest.raises(symeom.ModelError, match="principal axis"):
        symeom.derive(free_spinner((1, 2, 1), (0, 1, 1)))


def rolling_disc(rolling_axis) -> System:
    """A thin disc (m = 4, r = 0.5) rolling at 2 m/s: contact at the ground below its
    centre, no lateral slip."""
    m, r, v = 4.0, 0.5, 2.0
    s = System("disc")
    wheel = s.add(Body("wheel", mass=m, inertia=(m * r**2 / 4, m * r**2 / 2, m * r**2 / 4),
                       location=(0, 0, r), velocity=(v, 0, 0), angular_velocity=(0, v / r, 0)))
    s.add(weight(wheel, 9.8))
    s.add(RigidPoint("contact", (wheel, "ground"), (0, 0, 0), forces=2, moments=0,
                     axis=(0, 1, 0), rolling_axis=rolling_axis))
    s.add(NhPoint("no slip", (wheel, "ground"), (0, 0, 0), forces=1, moments=0, axis=(0, 1, 0)))
    return s


def test_a_contact_of_a_spinning_wheel_without_rolling_axis_warns():
    with pytest.warns(symeom.ModelWarning, match=r"'contact'.*rolling_axis"):
        symeom.derive(rolling_disc(None))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        symeom.derive(rolling_disc((0, 1, 0)))


def test_an_axle_on_the_spin_axis_does_not_warn():
    """A hub bearing lies on the spin axis: it is not a rolling contact."""
    s = System("wheel on an axle")
    s.add(Body("wheel", mass=2, inertia=(0.1, 0.2, 0.1), location=(0, 0, 1),
               angular_velocity=(0, 5, 0)))
    s.add(RigidPoint("axle", ("wheel", "ground"), (0, 0, 1), forces=3, moments=2,
                     axis=(0, 1, 0)))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        symeom.derive(s)
