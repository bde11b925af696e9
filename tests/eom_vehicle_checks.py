"""Checks shared by the vehicle examples' tests (``test_eom_examples_<vehicle>.py``).

* :func:`nonzero_roots` - the non-zero roots of a derivation, split off as in
  :mod:`eom_reference`;
* :func:`assert_roots_close` - two root sets equal after pairing;
* :func:`assert_symbolic_equals_numeric` - the all-symbolic derivation,
  substituted with the defaults, equals the numeric derivation;
* :func:`yaw_plane_trailer_model` (and its roots) - an independent hand-derived linear
  model of a truck with a hinged single-axle trailer (truck_trailer and ellis_benchmark).
"""

from __future__ import annotations

import numpy as np
import sympy as sp
from eom_reference import match, split_roots, state_matrix

import symeom


def nonzero_roots(eqs, **params) -> tuple[np.ndarray, int]:
    """(non-zero roots, number of zero roots) of ``eqs`` at ``params`` (compiled)."""
    A = state_matrix(eqs, **params)
    return split_roots(np.linalg.eigvals(A), A)


def assert_roots_close(got, want, rtol: float = 1e-9) -> None:
    """Root sets equal to ``rtol`` (relative) after one-to-one pairing."""
    got, want = np.asarray(got, complex), np.asarray(want, complex)
    err = match(got, want)
    assert err <= rtol, (f"roots differ by {err:.2e}\ngot : {np.sort_complex(got)}\n"
                         f"want: {np.sort_complex(want)}")


def _as_float(m: sp.Matrix) -> np.ndarray:
    return np.array(m.evalf(), dtype=float) if m.shape[0] * m.shape[1] else np.zeros(m.shape)


def assert_symbolic_equals_numeric(sym_system, num_system, convention: str = "eom",
                                   rtol: float = 1e-12):
    """Derive both systems; every matrix of the symbolic one at its defaults equals the
    numeric one (``M, C, K, F, G, R, S`` and the outputs ``Cq, Cv, Ca, D``).

    Returns the two :class:`~symeom.Equations` (symbolic, numeric).
    """
    sym = symeom.derive(sym_system, convention=convention)
    num = symeom.derive(num_system, convention=convention)
    assert sym.coordinates == num.coordinates and sym.speeds == num.speeds
    assert sym.inputs == num.inputs and sym.outputs == num.outputs
    values = {p.symbol: sp.Float(p.default, 30) for p in sym.parameters}
    assert sym.free_symbols <= set(values), sym.free_symbols - set(values)
    for name, m in sym.matrices().items():
        got = _as_float(m.xreplace(values))
        want = _as_float(getattr(num, name))
        scale = max(1.0, float(np.abs(want).max(initial=0.0)))
        np.testing.assert_allclose(got, want, rtol=rtol, atol=rtol * scale, err_msg=name)
    return sym, num


def yaw_plane_trailer_model(u, a, b, d, e, h, cf, cr, ct, m, I, mt, It
                            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B, c)`` of the linear truck + single-axle trailer in the yaw plane, by hand:
    ``x' = A x + B delta`` (delta the front tyres' steer angle [rad]) and the hitch
    angle ``gamma = c x``.

    Derivation (small angles, constant forward speed ``u``, lateral tyre force
    ``-C * slip angle``).  Global coordinates: ``y`` (truck mass centre), ``psi``
    (truck heading), ``psi_t`` (trailer heading); the hitch lies ``d`` behind the
    truck's mass centre, the trailer's mass centre ``e`` and its axle ``e + h``
    behind the hitch, so the trailer's mass centre is at
    ``y_t = y - d psi - e psi_t`` and its axle at ``y - d psi - (e + h) psi_t``.
    Kinetic energy ``T = m y'^2/2 + I psi'^2/2 + mt y_t'^2/2 + It psi_t'^2/2``
    (the forward motion adds only a total time derivative at first order).
    A tyre at a point ``P`` of a body of heading ``phi`` slips at the angle
    ``(y_P' - u phi)/u`` (lateral velocity in the body's axes over ``u``); its force
    ``-C (y_P' - u phi)/u`` does virtual work on ``delta y_P``.

    With ``v = y' - u psi`` (lateral velocity in truck axes), ``r = psi'`` and the
    hitch angle ``gamma = psi - psi_t``, every slip depends only on
    ``(v, r, gamma, gamma')``::

        front:   v + a r                     rear: v - b r
        trailer: v - d r - (e + h)(r - gamma') + u gamma

    and the accelerations are ``y'' = v' + u r``, ``psi'' = r'``,
    ``psi_t'' = r' - gamma''``.  Lagrange's equations ``M q'' = Q`` then give the
    4-state model ``x = (v, r, gamma, gamma')``; its roots are the non-zero roots
    of the full model (whose extra zero roots are y, the heading and, with an
    ``nh_point`` speed constraint, x).  The steady state of a constant steer angle
    is ``x = -A^-1 B delta`` (all four states have non-zero roots).
    """
    # q = (y, psi, psi_t); mass matrix from T
    jt = np.array([1.0, -d, -e])  # y_t = jt . q
    M = np.diag([m, I, It]) + mt * np.outer(jt, jt)
    # tyre slip velocities as rows on x = (v, r, gamma, gamma') and their lever rows on q
    tyres = (
        (cf, np.array([1.0, a, 0.0, 0.0]), np.array([1.0, a, 0.0])),
        (cr, np.array([1.0, -b, 0.0, 0.0]), np.array([1.0, -b, 0.0])),
        (ct, np.array([1.0, -d - (e + h), u, e + h]), np.array([1.0, -d, -(e + h)])),
    )
    Q = np.zeros((3, 4))  # generalized forces Q = Q x
    for c, slip, lever in tyres:
        Q -= (c / u) * np.outer(lever, slip)
    # q'' = T_a (v', r', gamma'') + (u r, 0, 0)
    Ta = np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 1.0, -1.0]])
    drift = np.zeros((3, 4))
    drift[0, 1] = u
    rhs = np.linalg.solve(M @ Ta, Q - M @ drift)  # rows: v', r', gamma''
    A = np.zeros((4, 4))
    A[0], A[1], A[3] = rhs[0], rhs[1], rhs[2]
    A[2, 3] = 1.0
    # steer angle delta at the front tyre: its slip is (v + a r)/u - delta, so its force
    # gains cf delta, applied at the front axle (lever row (1, a, 0))
    steer = np.linalg.solve(M @ Ta, cf * np.array([1.0, a, 0.0]))
    B = np.array([steer[0], steer[1], 0.0, steer[2]])
    return A, B, np.array([0.0, 0.0, 1.0, 0.0])


def yaw_plane_trailer_roots(u, a, b, d, e, h, cf, cr, ct, m, I, mt, It) -> np.ndarray:
    """Roots of :func:`yaw_plane_trailer_model` (the non-zero roots of the full model)."""
    return np.linalg.eigvals(yaw_plane_trailer_model(u, a, b, d, e, h, cf, cr, ct, m, I, mt,
                                                     It)[0])
