"""Statically indeterminate preloads in the float path, against hand results and the exact path.

The preloads of an indeterminate system are fixed by the stiffness of the elastic items
(compatibility): the deflections ``x`` solve ``(H^T S H) x = -f`` and each item carries
``S H x``.  For each system below the hand solution is written in the test's
docstring; the float path (:func:`symeom.derive_numeric`) and the exact path
(:func:`symeom.derive`) must both give it, and equal each other (M, C, K, F, G to
1e-12, roots to 1e-10, preloads to 1e-9: ``float_checks``).  The full cars of
EoM_samples are compared with the exact path in their own test modules
(``test_eom_samples_full_car_*.py``), where the exact derivation is made anyway.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from float_checks import assert_float_equals_exact

import symeom
from symeom import Body, FlexPoint, Spring, System, weight
from symeom.numeric import derive_numeric

G = 9.81


def both(system):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", symeom.ModelWarning)
        exact, num = symeom.derive(system), derive_numeric(system)
    assert_float_equals_exact(exact, num)
    return exact, num


def _vertical(name, x, y, k):
    return FlexPoint(name, ("bar", "ground"), (x, y, 0.0), 1, 0, axis=(0, 0, 1),
                     stiffness=(k, 0))


def test_bar_on_three_springs_shares_by_stiffness_and_lever():
    """A rigid bar (mass ``m``, weight ``W = m g``, centre of mass at ``x_G = 0.3``) on three
    vertical springs ``k_i`` at ``x_i = -1, 0.5, 2``: one redundant support.  The bar
    sinks ``w`` and pitches so that spring ``i`` compresses ``d_i = w + phi x_i`` (a rigid
    bar stays straight); force and moment balance,
    ``sum k_i d_i = W`` and ``sum k_i d_i x_i = W x_G``, give
    ``[[sum k, sum k x], [sum k x, sum k x^2]] (w, phi) = W (1, x_G)`` and the support
    forces ``k_i d_i`` (the preload of each flex point, positive pushing the bar up, as
    a tyre's load).  Statics alone would not fix them: any forces with these two sums
    balance the bar."""
    m, xg = 120.0, 0.3
    xs, ks = np.array([-1.0, 0.5, 2.0]), np.array([1.0e4, 3.0e4, 2.0e4])
    s = System("bar on three springs")
    s.add(Body("bar", mass=m, inertia=(5.0, 40.0, 42.0), location=(xg, 0.0, 0.0)))
    s.add(weight(s["bar"], G))
    for i, (x, k) in enumerate(zip(xs, ks, strict=True)):
        s.add(_vertical(f"spring {i}", x, 0.0, k))
    W = m * G
    N = np.array([[ks.sum(), ks @ xs], [ks @ xs, ks @ xs**2]])
    w, phi = np.linalg.solve(N, W * np.array([1.0, xg]))
    hand = ks * (w + phi * xs)
    assert np.isclose(hand.sum(), W) and np.isclose(hand @ xs, W * xg)
    exact, num = both(s)
    for i in range(3):
        assert num.preloads[f"spring {i}"][0] == pytest.approx(hand[i], rel=1e-12)
        assert float(exact.preloads[f"spring {i}"][0]) == pytest.approx(hand[i], rel=1e-12)


def test_mass_between_two_springs_and_their_lateral_stiffness():
    """A mass ``m`` between a spring above (``k1``, to the ground at ``z = +L``) and one
    below (``k2``, to the ground at ``z = -L``), under its weight.  Sinking ``w``
    stretches the upper one (tension ``k1 w``) and compresses the lower one (tension
    ``-k2 w``); both push the mass up: ``(k1 + k2) w = m g``, so
    ``T1 = k1 m g / (k1 + k2)``, ``T2 = -k2 m g / (k1 + k2)`` (one equation, two
    unknowns: indeterminate).  Their tensions give the string stiffness ``T / L`` across
    each line, so the lateral stiffness of the mass is ``(T1 + T2) / L``
    (``= (k1 - k2) m g / ((k1 + k2) L)``, negative here: the compressed spring is the
    stiffer).  With the upper spring's preload given as ``P``, the system is
    determinate: ``T2 = P - m g``."""
    m, L, k1, k2 = 2.0, 0.5, 300.0, 500.0

    def build(preload=None):
        s = System("mass between springs")
        s.add(Body("mass", mass=m, inertia=(0.1, 0.1, 0.1), location=(0, 0, 0)))
        s.add(weight(s["mass"], G))
        s.add(Spring("upper", ("mass", "ground"), ((0, 0, 0), (0, 0, L)), k1, damping=1.0,
                     preload=preload))
        s.add(Spring("lower", ("mass", "ground"), ((0, 0, 0), (0, 0, -L)), k2, damping=1.0))
        return s

    T1, T2 = k1 * m * G / (k1 + k2), -k2 * m * G / (k1 + k2)
    exact, num = both(build())
    assert num.preloads["upper"][0] == pytest.approx(T1, rel=1e-12)
    assert num.preloads["lower"][0] == pytest.approx(T2, rel=1e-12)
    ix = num.coordinates.index("mass_x")
    iz = num.coordinates.index("mass_z")
    assert num.K[ix, ix] == pytest.approx((T1 + T2) / L, rel=1e-12)
    assert num.K[iz, iz] == pytest.approx(k1 + k2, rel=1e-12)
    P = 7.0
    exact, num = both(build(P))
    assert num.preloads["upper"][0] == pytest.approx(P, rel=1e-12)
    assert num.preloads["lower"][0] == pytest.approx(P - m * G, rel=1e-12)


def test_body_on_four_springs_with_a_roll_bar():
    """A body (``m``, centre of mass at ``(x_G, y_G) = (0.2, 0.05)``) on four vertical
    corner springs ``k_i`` at ``(+-a, +-t)`` and a roll bar: a torsion flex point
    ``k_phi`` about x between the body and the ground.  Three loaded freedoms (sink
    ``w``, roll ``phi``, pitch ``theta``), four springs and the bar: indeterminate.  The
    body is rigid, so spring ``i`` compresses ``d_i = w - phi y_i + theta x_i`` (a roll
    ``phi`` about x lifts the +y side, a pitch ``theta`` about y lowers the +x end) and
    the bar twists by ``phi``; force, roll and pitch balance
    ``sum k_i d_i = W``, ``-sum k_i d_i y_i + k_phi phi = -W y_G`` (the weight's
    moment about x, ``y_G (-W)``), ``sum k_i d_i x_i = W x_G``
    are the 3 x 3 normal equations
    ``N (w, phi, theta) = W (1, -y_G, x_G)`` with ``N = sum k_i g_i g_i^T +
    k_phi e_2 e_2^T``, ``g_i = (1, -y_i, x_i)``.  The springs carry ``k_i d_i`` and the
    bar the moment ``-k_phi phi`` (its preload, in its own sign)."""
    m, xg, yg, a, t = 800.0, 0.2, 0.05, 1.3, 0.75
    corners = np.array([(a, t), (a, -t), (-a, t), (-a, -t)])
    ks = np.array([3.0e4, 3.2e4, 2.5e4, 2.6e4])
    k_phi = 2.0e4
    s = System("body on four springs")
    s.add(Body("bar", mass=m, inertia=(300.0, 1200.0, 1300.0), location=(xg, yg, 0.3)))
    s.add(weight(s["bar"], G))
    for i, ((x, y), k) in enumerate(zip(corners, ks, strict=True)):
        s.add(_vertical(f"spring {i}", x, y, k))
    s.add(FlexPoint("roll bar", ("bar", "ground"), (0.0, 0.0, 0.3), 0, 1, axis=(1, 0, 0),
                    stiffness=(0, k_phi)))
    W = m * G
    g = np.column_stack([np.ones(4), -corners[:, 1], corners[:, 0]])
    N = (g.T * ks) @ g
    N[1, 1] += k_phi
    w, phi, theta = np.linalg.solve(N, W * np.array([1.0, -yg, xg]))
    hand = ks * (g @ np.array([w, phi, theta]))
    exact, num = both(s)
    for i in range(4):
        assert num.preloads[f"spring {i}"][0] == pytest.approx(hand[i], rel=1e-12)
    bar = num.preloads["roll bar"][0]
    assert abs(bar) == pytest.approx(k_phi * abs(phi), rel=1e-12)
    assert abs(bar) > 1.0  # the offset centre of mass rolls the body: the bar is loaded
