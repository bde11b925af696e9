"""Hand checks shared by the A-arm full cars of EoM_samples (``test_eom_samples_full_car_*``).

* :func:`five_link_motion`, :func:`a_arm_motion`: the instantaneous motion of one
  corner with the chassis held, from the hard points alone (NumPy, not symeom): each
  rigid body has a twist ``(v, w)`` (velocity at the origin and angular velocity), a
  point ``p`` on it moves at ``v + w x p``; a link from a fixed point asks
  ``e . (v + w x p) = 0`` along the link ``e``, a ball joint equal velocities of two
  bodies at the point, a hinge pivot the components normal to its axis.  One freedom
  is left (the travel): the null vector of those rows.
* :func:`mirror_map`: the reflection y -> -y on body coordinates
  (``LF <-> RF``, ``LR <-> RR``; x, z, pitch keep their sign, y, roll, yaw change it).
* :func:`bicycle_yaw_gain`: the steady yaw rate per steer angle of the linear
  two-axle model with the masses at their axles and the chassis.
"""

from __future__ import annotations

import numpy as np


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _null_twist(rows: list[np.ndarray]) -> np.ndarray:
    A = np.array(rows)
    _, s, vt = np.linalg.svd(A)
    assert A.shape[1] - np.sum(s > 1e-9 * s[0]) == 1, "the corner should have one freedom"
    return vt[-1]


def _row(nb: int, body: int, p, e) -> np.ndarray:
    """Coefficients of ``e . (v_b + w_b x p)`` in the twists of ``nb`` bodies."""
    r = np.zeros(6 * nb)
    p, e = np.asarray(p, float), np.asarray(e, float)
    r[6 * body:6 * body + 3] = e
    r[6 * body + 3:6 * body + 6] = np.cross(p, e)
    return r


def point_velocity(twist: np.ndarray, body: int, p) -> np.ndarray:
    v, w = twist[6 * body:6 * body + 3], twist[6 * body + 3:6 * body + 6]
    return v + np.cross(w, np.asarray(p, float))


def five_link_motion(hp: dict) -> np.ndarray:
    """Twist of the axle (one body) held by the five links from the chassis."""
    rows = [_row(1, 0, hp[outer], _unit(np.subtract(hp[outer], hp[inner])))
            for inner, outer in (("itre", "otre"), ("uaapf", "ubj"), ("uaapr", "ubj"),
                                 ("laapf", "lbj"), ("laapr", "lbj"))]
    return _null_twist(rows)


def a_arm_motion(hp: dict) -> np.ndarray:
    """Twists of the lower A-arm (body 0) and the upright (body 1), the tie-rod's inner end
    (chassis or rack) held."""
    ex = np.eye(3)
    rows = [_row(2, 0, hp["laapf"], e) for e in ex]            # front pivot: ball
    rows += [_row(2, 0, hp["laapr"], e) for e in ex[1:]]       # rear pivot: normal to x
    rows += [_row(2, 0, hp["lbj"], e) - _row(2, 1, hp["lbj"], e) for e in ex]  # ball joint
    for inner in ("uaapf", "uaapr"):
        rows.append(_row(2, 1, hp["ubj"], _unit(np.subtract(hp["ubj"], hp[inner]))))
    rows.append(_row(2, 1, hp["otre"], _unit(np.subtract(hp["otre"], hp["itre"]))))
    return _null_twist(rows)


def spring_rate_ratio(twist, body: int, hp: dict) -> float:
    """Rate of change of the spring length (sle on ``body``, sue on the chassis)."""
    return -float(_unit(np.subtract(hp["sue"], hp["sle"])) @ point_velocity(twist, body,
                                                                           hp["sle"]))


MIRROR_SIGN = {"x": 1, "y": -1, "z": 1, "roll": -1, "pitch": 1, "yaw": -1}


def mirror_map(coordinates: list[str]) -> np.ndarray:
    """Signed permutation P with ``P q`` the mirror image of the motion ``q``."""
    swap = {"LF": "RF", "RF": "LF", "LR": "RR", "RR": "LR"}
    idx = {c: i for i, c in enumerate(coordinates)}
    P = np.zeros((len(idx), len(idx)))
    for c, i in idx.items():
        side = c[:2]
        image = swap[side] + c[2:] if side in swap else c
        P[idx[image], i] = MIRROR_SIGN[c.rsplit("_", 1)[1]]
    return P


def assert_mirror_symmetric(n: dict, coordinates: list[str], names=("M", "C", "K")) -> None:
    """``P X P = X`` for the matrices ``names`` of ``n``: symmetric motions (``P q = q``:
    bounce, pitch, the wheels in phase) and antisymmetric ones (roll, yaw, lateral) do not
    couple, each is a closed set of modes."""
    P = mirror_map(coordinates)
    assert np.allclose(P @ P, np.eye(len(P)))
    for name in names:
        X = n[name]
        assert np.abs(P @ X @ P - X).max() <= 1e-9 * np.abs(X).max(), name
        S, A = (np.eye(len(P)) + P) / 2, (np.eye(len(P)) - P) / 2
        assert np.abs(S @ X @ A).max() <= 1e-9 * np.abs(X).max(), name


def bicycle_yaw_gain(u, *, m, muf, mur, a, b, Cf, Cr) -> float:
    """Steady yaw rate per front steer angle [1/s] of the linear two-axle model.

    The chassis (``m`` at x = 0) and the unsprung masses (``2 muf`` at x = a, ``2 mur`` at
    x = -b) share the mass centre ``x_G = 2 (muf a - mur b) / M``, ``M = m + 2 muf +
    2 mur``; with ``a' = a - x_G``, ``b' = b + x_G``, ``L = a + b`` and the axle cornering
    stiffnesses ``Cf``, ``Cr``: the lateral and yaw balance of the steady turn (every
    mass accelerates at ``u r`` towards the centre) gives the axle forces ``Yf = M u r b'
    / L``, ``Yr = M u r a' / L``, and the slip angles ``Yf / Cf = delta - (v + a' r) / u``,
    ``Yr / Cr = -(v - b' r) / u``; eliminating ``v``::

        r / delta = u / (L + K u^2),    K = M (b' / Cf - a' / Cr) / L

    (``K`` the understeer gradient [rad s^2/m]; ``u / L`` at low speed, Ackermann).
    """
    M = m + 2 * muf + 2 * mur
    xg = 2 * (muf * a - mur * b) / M
    L = a + b
    K = M * ((b + xg) / Cf - (a - xg) / Cr) / L
    return u / (L + K * u * u)


def compiled_matrices(num, **values) -> dict[str, np.ndarray]:
    """The matrices of a compiled model at ``values`` (defaults for the others)."""
    return {k: np.asarray(v, dtype=float) for k, v in num.matrices(**values)._asdict().items()}
