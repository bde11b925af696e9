"""Descriptor and state-space forms, and the static preload, against independent results."""

from __future__ import annotations

import numpy as np
import scipy.linalg
import sympy as sp

import symeom
from symeom import Body, RigidPoint, Spring, System, weight
from symeom.models.bounce_pitch import bounce_pitch
from symeom.models.shimmy import shimmy


def _num(m):
    return np.array(sp.Matrix(m).evalf(), dtype=float)


def _tf(A, B, C, D, s, E=None):
    E = np.eye(A.shape[0]) if E is None else E
    return C @ np.linalg.solve(s * E - A, B) + D


def test_descriptor_and_state_space_agree_with_second_order_form():
    """G(s) = (F + s G)/(M s^2 + C s + K) mapped to the outputs, for bounce-pitch (G != 0).

    The reference transfer function is built directly from M, C, K, F, G and the
    output matrices: y = (Cq + s Cv + s^2 Ca) q, q = (M s^2 + C s + K)^-1 (F + s G) u + D u.
    """
    eqs = symeom.derive(bounce_pitch(symbolic=(), u=0))
    M, C, K, F, G = (_num(getattr(eqs, n)) for n in "MCKFG")
    Cq, Cv, Ca, D = (_num(getattr(eqs, n)) for n in ("Cq", "Cv", "Ca", "D"))
    E_, A_, B_, C_, D_, states = eqs.descriptor()
    A, B, Cs, Ds = (_num(m) for m in eqs.state_space())
    assert len(states) == 6  # q, v and the input-rate block
    for s in (0.3j, 2.0 + 5.0j, 40j):
        q = np.linalg.solve(M * s**2 + C * s + K, F + s * G)
        ref = (Cq + s * Cv + s**2 * Ca) @ q + D
        assert np.allclose(_tf(A, B, Cs, Ds, s), ref, rtol=1e-10)
        assert np.allclose(_tf(_num(A_), _num(B_), _num(C_), _num(D_), s, _num(E_)), ref,
                           rtol=1e-10)


def test_descriptor_eigenvalues_of_nonholonomic_shimmy():
    eqs = symeom.derive(shimmy(symbolic=()))
    E, A, _, _, _, _ = eqs.descriptor()
    gen = scipy.linalg.eigvals(_num(A), _num(E))
    ss = np.linalg.eigvals(_num(eqs.state_space()[0]))
    assert np.allclose(np.sort_complex(gen), np.sort_complex(ss), rtol=1e-10)


def test_statically_indeterminate_preload_follows_stiffness():
    """A block on a slider hanging from two parallel springs: m g splits as k1 : k2.

    Equilibrium alone cannot split the weight between the springs; symeom then
    solves the linear static problem with the springs' stiffness (documented in
    symeom.preload), which gives tension_i = k_i m g / (k1 + k2).
    """
    m, g, k1, k2 = (sp.Symbol(n, positive=True) for n in ("m", "g", "k1", "k2"))
    s = System("two springs")
    b = s.add(Body("block", mass=m, location=(0, 0, 0)))
    s.add(weight(b, g))
    s.add(RigidPoint("slider", (b, "ground"), (0, 0, 0), forces=2, moments=3, axis=(0, 0, 1)))
    s.add(Spring("left", (b, "ground"), ((0, 0, 0), (0, 0, 1)), stiffness=k1))
    s.add(Spring("right", (b, "ground"), ((0, 0, 0), (0, 0, 2)), stiffness=k2))
    eqs = symeom.derive(s)
    assert sp.simplify(eqs.preloads["left"][0] - k1 * m * g / (k1 + k2)) == 0
    assert sp.simplify(eqs.preloads["right"][0] - k2 * m * g / (k1 + k2)) == 0
    assert sp.simplify(eqs.K[0, 0] - (k1 + k2)) == 0


def test_determinate_preload_is_static_balance():
    """Half car tyres carry the axle loads: m g b/(a+b) + muf g at the front."""
    from symeom.models.half_car import half_car

    eqs = symeom.derive(half_car(symbolic=("a", "b", "m", "muf", "mur", "g")))
    a, b, m, muf, mur, g = (sp.Symbol(n, real=True) for n in ("a", "b", "m", "muf", "mur", "g"))
    front = eqs.preloads["front tire"][0]
    assert sp.simplify(front - (m * g * b / (a + b) + muf * g)) == 0
    assert sp.simplify(eqs.preloads["front susp"][0] - m * g * b / (a + b)) == 0
