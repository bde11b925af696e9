"""The tangent stiffness of a slider's normal reaction, derived by hand.

A slider (2 forces normal to its axis, 3 moments) holds its block on a line fixed in
the guide: when the guide turns, the normal reaction turns with it.  EoM takes the
reaction's direction as fixed in space for a joint with 2 or 3 held moments (its
point Hessian's reference body "3" is ground); ``convention="eom"`` keeps that,
``convention="consistent"`` turns it with the guide (the exact linearization).
"""

from __future__ import annotations

import numpy as np
import pytest

import symeom

G = 9.81
M1, J1, L1 = 2.0, 0.1, 0.5  # guide: mass [kg], Ixx [kg m^2], centre on the rail [m]
M2, J2, L2 = 1.5, 0.05, 1.0  # block: mass, Ixx, rest position on the rail
K1, B, H = 4000.0, 0.8, 0.5  # holding spring [N/m], its point on the rail, its height
K2 = 1500.0  # the block's spring along the rail [N/m]


def rail(order: tuple[str, str], moments: int = 3) -> symeom.System:
    """A rail (the 'guide') along y hinged to ground at the origin about x, held by a
    vertical spring at ``y = B``; a block slides along it (a slider, or with
    ``moments=2`` a cylindrical joint: the block also spins freely about the rail), on a
    spring to the hinge."""
    s = symeom.System("rail")
    for name, m, ixx, at in (("guide", M1, J1, L1), ("block", M2, J2, L2)):
        s.add(symeom.Body(name, mass=m, inertia=(ixx, 1, 1), location=(0, at, 0)))
        s.add(symeom.weight(s[name], G))
    s.add(symeom.RigidPoint("hinge", ("guide", "ground"), (0, 0, 0), forces=3, moments=2,
                            axis=(1, 0, 0)))
    s.add(symeom.Spring("holder", ("guide", "ground"), ((0, B, 0), (0, B, H)),
                        stiffness=K1))
    s.add(symeom.RigidPoint("slider", order, (0, L2, 0), forces=2, moments=moments,
                            axis=(0, 1, 0)))
    s.add(symeom.Spring("rail spring", ("block", "guide"), ((0, L2, 0), (0, 0, 0)),
                        stiffness=K2))
    return s


def hand_frequencies(convention: str) -> np.ndarray:
    """In the rail's angle ``t`` (about x) and the slide ``s``: the block at
    ``(L2 + s) (0, cos t, sin t)``, so ``V = G (M1 L1 + M2 (L2 + s)) sin t
    + K1 (B sin t)^2 / 2 + K2 s^2 / 2`` (the holder's length ``H - B sin t + O(t^4)``:
    its tension adds nothing; the rail spring's length is ``L2 + s``, its tension 0):
    ``K = [[K1 B^2, M2 G], [M2 G, K2]]``, ``M = diag(J1 + M1 L1^2 + J2 + M2 L2^2, M2)``.

    EoM keeps the block's normal reaction (``M2 G``, up) fixed in space: as the rail
    tilts it cancels the weight's component along the rail, ``K_st = 0``, and the two
    motions decouple: ``omega^2 = K1 B^2 / I, K2 / M2``.
    """
    inertia = J1 + M1 * L1**2 + J2 + M2 * L2**2
    if convention == "eom":
        return np.sort(np.sqrt([K1 * B**2 / inertia, K2 / M2]))
    # det(K - omega^2 M) = 0: I M2 w^4 - (I K2 + M2 K1 B^2) w^2 + K1 B^2 K2 - (M2 G)^2 = 0
    a, b, c = inertia * M2, -(inertia * K2 + M2 * K1 * B**2), K1 * B**2 * K2 - (M2 * G)**2
    w2 = (-b + np.array([-1.0, 1.0]) * np.sqrt(b * b - 4 * a * c)) / (2 * a)
    return np.sort(np.sqrt(w2))


def _frequencies(M: np.ndarray, K: np.ndarray) -> np.ndarray:
    """The non-zero natural frequencies [rad/s] (the cylindrical joint's free spin has
    none)."""
    w2 = np.linalg.eigvals(np.linalg.solve(M, K)).real
    return np.sort(np.sqrt(w2[np.abs(w2) > 1e-9 * np.abs(w2).max()]))


@pytest.mark.parametrize("moments", [3, 2])
@pytest.mark.parametrize("order", [("block", "guide"), ("guide", "block")])
@pytest.mark.parametrize("convention", ["consistent", "eom"])
def test_slider_on_a_tilting_rail(convention, order, moments):
    """Exact and float path, either body first, slider or cylindrical joint: the hand
    frequencies, and in the consistent convention a symmetric K (a conservative
    system)."""
    exact = symeom.derive(rail(order, moments), convention=convention)
    floats = symeom.derive_numeric(rail(order, moments), convention=convention)
    want = hand_frequencies(convention)
    Ke = np.array(exact.K, dtype=float)
    np.testing.assert_allclose(floats.K, Ke, rtol=1e-12, atol=1e-9 * np.abs(Ke).max())
    for M, K in ((np.array(exact.M, dtype=float), Ke), (floats.M, floats.K)):
        np.testing.assert_allclose(_frequencies(M, K), want, rtol=1e-10)
        asymmetry = np.abs(K - K.T).max() / np.abs(K).max()
        if convention == "consistent":
            assert asymmetry < 1e-13
        else:
            assert asymmetry > 1e-4  # EoM's one-sided coupling
