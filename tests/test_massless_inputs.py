"""A force input on a first-order (damped) massless coordinate: ``q' = R q + S v + Fq u``.

By hand: a block ``m`` on a spring ``k1`` to the ground and a spring ``k2`` to a
massless node, the node on a damper ``c`` to the ground and pushed by the input
``f``::

    m x'' + (k1 + k2) x - k2 z = 0,        c z' + k2 (z - x) = f

so ``z = (f + k2 x) / (c s + k2)`` and
``x / f = k2 / ((m s^2 + k1 + k2)(c s + k2) - k2^2)``,
``z / f = (m s^2 + k1 + k2) / (same)``, and the node's rate reads the input at once:
``z' / f -> 1 / c`` at high frequency (a feedthrough).  An acceleration reading of
the node would need the input's rate: refused.  Both paths, the exact one
(:func:`symeom.derive`) and the float one (:func:`symeom.numeric.derive_numeric`), are
checked against these.
"""

from __future__ import annotations

import numpy as np
import pytest

import symeom
from symeom import Actuator, Body, FlexPoint, RigidPoint, Sensor, System
from symeom.numeric import derive_numeric

BOTH_PATHS = pytest.mark.parametrize("derive", [symeom.derive, derive_numeric],
                                     ids=["exact", "float"])


def _floats(m) -> np.ndarray:
    return np.array(m.evalf() if hasattr(m, "evalf") else m, dtype=float)

m, k1, k2, c = 2.0, 300.0, 500.0, 40.0


def node_system(acceleration=False):
    s = System("pushed_node")
    s.add(Body("block", mass=m, location=(0, 0, 1)))
    s.add(Body("node", location=(0, 0, 2)))
    for b in ("block", "node"):
        s.add(RigidPoint(f"{b} slider", (b, "ground"), (0, 0, 0), forces=2, moments=3,
                         axis=(0, 0, 1)))
    z = (0, 0, 1)
    s.add(FlexPoint("k1", ("block", "ground"), (0, 0, 1), forces=1, moments=0, axis=z,
                    stiffness=(k1, 0)))
    s.add(FlexPoint("k2", ("node", "block"), (0, 0, 2), forces=1, moments=0, axis=z,
                    stiffness=(k2, 0)))
    s.add(FlexPoint("c", ("node", "ground"), (0, 0, 2), forces=1, moments=0, axis=z,
                    damping=(c, 0)))
    s.add(Actuator("f", ("node", "ground"), ((0, 0, 2), (0, 0, 1))))
    up = ((0, 0, 0), (0, 0, 1))
    s.add(Sensor("x", ("ground", "block"), up))
    s.add(Sensor("z", ("ground", "node"), up))
    s.add(Sensor("z_rate", ("ground", "node"), up, order=2))
    if acceleration:
        s.add(Sensor("z_acc", ("ground", "node"), up, order=3))
    return s


def hand(s):
    den = (m * s**2 + k1 + k2) * (c * s + k2) - k2**2
    return np.array([k2 / den, (m * s**2 + k1 + k2) / den, s * (m * s**2 + k1 + k2) / den])


@BOTH_PATHS
def test_transfer_functions_and_roots_by_hand(derive):
    eqs = derive(node_system())
    Fq = _floats(eqs.Fq).ravel()  # the node's rate per unit force
    np.testing.assert_allclose(np.sort(Fq), [0, 1 / c], atol=1e-15)
    ss = eqs.compile().state_space()
    for s in (0.0, 3.0j, 2.0 + 40.0j, 1e4j):
        G = ss.C @ np.linalg.solve(s * np.eye(ss.A.shape[0]) - ss.A, ss.B) + ss.D
        np.testing.assert_allclose(G[:, 0], hand(s), rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(ss.D[:, 0], [0, 0, 1 / c], atol=1e-15)
    want = np.roots(np.polysub(np.polymul([m, 0, k1 + k2], [c, k2]), [k2**2]))
    np.testing.assert_allclose(np.sort_complex(eqs.compile().eigenvalues()),
                               np.sort_complex(want), rtol=1e-10)


def test_symbolic_state_space_equals_the_compiled_one():
    eqs = symeom.derive(node_system())
    A, B, C, D = (np.array(x.evalf(), dtype=float) for x in eqs.state_space())
    ss = eqs.compile().state_space()
    for got, want in ((A, ss.A), (B, ss.B), (C, ss.C), (D, ss.D)):
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)


@BOTH_PATHS
def test_an_acceleration_reading_of_the_pushed_node_is_refused(derive):
    with pytest.raises(symeom.ModelError, match="z_acc.*acceleration of a massless"):
        derive(node_system(acceleration=True))


@BOTH_PATHS
def test_an_undamped_massless_node_is_condensed_and_a_damped_one_is_first_order(derive):
    """A second massless node B hangs between node A (spring k3) and the ground (k4),
    undamped: it follows A quasi-statically, ``z_B = k3 z_A / (k3 + k4)``, and A sees
    the series rate ``ks = k3 k4 / (k3 + k4)`` to the ground besides its damper:
    ``x / f = k2 / ((m s^2 + k1 + k2)(c s + k2 + ks) - k2^2)``."""
    k3, k4 = 700.0, 900.0
    s = node_system()
    s.add(Body("node B", location=(0, 0, 3)))
    s.add(RigidPoint("node B slider", ("node B", "ground"), (0, 0, 0), forces=2, moments=3,
                     axis=(0, 0, 1)))
    for name, pair, k in (("k3", ("node B", "node"), k3), ("k4", ("node B", "ground"), k4)):
        s.add(FlexPoint(name, pair, (0, 0, 3), forces=1, moments=0, axis=(0, 0, 1),
                        stiffness=(k, 0)))
    s.add(Sensor("zB", ("ground", "node B"), ((0, 0, 0), (0, 0, 1))))
    eqs = derive(s)
    ks = k3 * k4 / (k3 + k4)
    ss = eqs.compile().state_space()
    for p in (0.0, 3.0j, 2.0 + 40.0j):
        den = (m * p**2 + k1 + k2) * (c * p + k2 + ks) - k2**2
        G = (ss.C @ np.linalg.solve(p * np.eye(ss.A.shape[0]) - ss.A, ss.B) + ss.D)[:, 0]
        zA = (m * p**2 + k1 + k2) / den
        np.testing.assert_allclose(G, [k2 / den, zA, p * zA, k3 / (k3 + k4) * zA], rtol=1e-10,
                                   atol=1e-14)
