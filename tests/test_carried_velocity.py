"""Massless bodies declared at rest move as their constraints carry them (consistent convention).

A suspension arm without mass is declared at rest and pinned to a chassis moving at
``u``: it moves at ``u``.  A damper between it and the chassis then has no relative
speed; taking the arm at rest gave the damper a speed-dependent stiffness
``c b_f [v0]x`` on the arm's rotation (the A-arm full cars' suspension dampers: a
heading root at +9.2e-6 1/s in place of a structural zero, a ride root moved by 10 %).
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import symeom
from symeom import Body, FlexPoint, Link, RigidPoint, Spring, System


def suspension(u=20.0, c=1000.0):
    """A 'cart' (10 kg) and a 'wheel' (1 kg), both moving at ``u`` along x and guided to
    vertical motion; a massless 'arm' at rest hinged to the cart at P = (0, 0.2, 0.5)
    about the inclined axis a = (0.6, 0, 0.8), its tip (0, 0.6, 0.5) linked vertically
    to the wheel centre (0, 0.6, 0.2); a damper ``c`` from the arm at A = (0, 0.4, 0.5) to
    the cart at B = (0, 0.3, 0.8); a tyre spring (1000 N/m) from the wheel to ground."""
    s = System("suspension")
    for name, m, z in (("cart", 10.0, 0.5), ("wheel", 1.0, 0.2)):
        s.add(Body(name, mass=m, inertia=(1.0, 1.0, 1.0), location=(0, 0.6 if m < 5 else 0, z),
                   velocity=(u, 0, 0)))
        s.add(RigidPoint(f"{name} guide", (name, "ground"), (0, 0, z), forces=2, moments=3,
                         axis=(0, 0, 1)))
    s.add(Body("arm", location=(0, 0.4, 0.5)))
    s.add(RigidPoint("hinge", ("arm", "cart"), (0, 0.2, 0.5), forces=3, moments=2,
                     axis=(0.6, 0, 0.8)))
    s.add(Link("drop link", ("arm", "wheel"), ((0, 0.6, 0.5), (0, 0.6, 0.2))))
    s.add(Spring("damper", ("arm", "cart"), ((0, 0.4, 0.5), (0, 0.3, 0.8)), stiffness=0,
                 damping=c))
    s.add(FlexPoint("tyre", ("wheel", "ground"), (0, 0.6, 0.0), forces=1, moments=0,
                    axis=(0, 0, 1), stiffness=(1000.0, 0)))
    return s


@pytest.mark.parametrize("derive", [symeom.derive, symeom.derive_numeric],
                         ids=["exact", "float"])
def test_a_damper_on_a_carried_arm_sees_no_speed(derive):
    """By hand, in (cart_z, wheel_z): the arm turns by ``t`` about a; its tip rises by
    ``(a x (0, 0.4, 0)) . z t = 0.24 t = wheel_z - cart_z``; A moves by
    ``a x (0, 0.2, 0) t = (-0.16, 0, 0.12) t`` relative to the cart, so the damper
    (along ``(0, -0.1, 0.3) / sqrt 0.1``) shortens by ``0.036 t / sqrt 0.1``:
    ``C = c 0.225 [[1, -1], [-1, 1]]``, ``K = diag(0, 1000)``, ``M = diag(10, 1)``, the
    same at 0 and at 20 m/s (the arm moves with the cart and the wheel).  Taken at
    rest, the arm once gave the damper a stiffness ``c [b_f] [v0]x`` on its yaw."""
    eqs = derive(suspension())
    assert list(eqs.coordinates) == ["cart_z", "wheel_z"]
    M, C, K = (np.array(sp.Matrix(m).evalf(), dtype=float) for m in (eqs.M, eqs.C, eqs.K))
    assert np.allclose(M, np.diag([10.0, 1.0]), rtol=1e-12, atol=1e-12)
    assert np.allclose(C, 225.0 * np.array([[1, -1], [-1, 1]]), rtol=1e-12, atol=1e-9)
    assert np.allclose(K, np.diag([0.0, 1000.0]), rtol=1e-12, atol=1e-9)


def test_carried_only_by_one_translation():
    """``carried_velocities`` (hand cases): an arm joined to two bodies at ``v0`` moves at
    ``v0``; one joined to ground too (a contact patch on the road), to bodies at two
    speeds, or to a spinning wheel, keeps its declared rest; so does a body with mass."""
    from symeom.symbolic.assembly import carried_velocities

    v = (sp.Integer(5), 0, 0)
    bodies = [Body("chassis", mass=1, location=(0, 0, 0), velocity=v),
              Body("upright", mass=1, location=(1, 0, 0), velocity=v),
              Body("arm", location=(0.5, 0, 0)),
              Body("second arm", location=(0.5, 0.5, 0)),
              Body("patch", location=(1, 0, -0.3)),
              Body("wheel", mass=1, location=(1, 0, 0.3), velocity=v,
                   angular_velocity=(0, 2, 0)),
              Body("hub arm", location=(1, 0.2, 0.3)),
              Body("slow", mass=1, location=(2, 0, 0), velocity=(1, 0, 0)),
              Body("between", location=(2, 1, 0)),
              Body("heavy", mass=1, location=(3, 0, 0))]
    links = [({0, 2}, False), ({2, 1}, False), ({2, 3}, False),  # arm, and an arm on the arm
             ({4, 1}, False), ({4}, True),  # patch: upright and road
             ({6, 5}, False),  # on the spinning wheel
             ({8, 0}, False), ({8, 7}, False),  # between bodies at 5 and 1 m/s
             ({9, 0}, False)]  # has mass: its own (zero) velocity is a statement
    out = carried_velocities(bodies, links)
    assert set(out) == {2, 3}
    assert out[2] == sp.Matrix(v) and out[3] == sp.Matrix(v)
