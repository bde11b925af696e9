"""Hand-derived lean/heading equations of one rolling wheel with bodies that lean with it.

Used by the rolling-disc examples (disk, ex_14, ex_15) as an independent check.

Model.  A wheel (mass ``m``, radius ``r``, diametral inertia ``A``, polar
inertia ``C``) rolls upright along x at speed ``v`` (spin ``Omega = v/r``
about +y) without slipping sideways.  Other rigid bodies lean and yaw with
the wheel's (non-spinning) frame.  Coordinates: lean ``phi`` (about the
contact line, +x), heading ``psi`` (about +z) and the lateral position ``Y``
of the contact point; the forward speed is held at ``v``.  A body whose mass
centre sits ``a`` ahead of and ``c`` above the contact point has, to first
order, the lateral velocity ``Y' + a psi' - c phi'``; its height is
``c cos(phi)``.  With ``I`` its inertia matrix (global axes at the reference),
the Lagrangian to second order is::

    T = sum_i [ m_i/2 (Y' + a_i psi' - c_i phi')^2 + 1/2 (Ixx phi'^2 + 2 Ixz phi' psi'
               + Izz psi'^2)_i ] + C Omega psi' phi      (+ constants, total derivatives)
    V = -1/2 g (sum_i m_i c_i) phi^2

(the last term of ``T`` is the cross term of the spin ``1/2 C (Omega + psi' sin phi)^2``;
the wheel's own ``A`` enters as ``Ixx = Izz = A``).  The no-side-slip
constraint ``Y' = v psi`` is nonholonomic: it enters through a multiplier on
the ``Y`` equation only, so the ``phi`` and ``psi`` equations are, with
``Y'' = v psi'``::

    M11 phi'' + M12 psi'' - (v sum m c + C Omega) psi' - g (sum m c) phi = 0
    M12 phi'' + M22 psi'' + (v sum m a) psi' + C Omega phi' = 0

    M11 = sum (m c^2 + Ixx),  M12 = sum (-m a c + Ixz),  M22 = sum (m a^2 + Izz).

For the lone disc this is the textbook pair ``(A + m r^2) phi'' - (C + m r^2)
Omega psi' - m g r phi = 0``, ``A psi'' + C Omega phi' = 0``: upright rolling is
stable when ``(C + m r^2) C Omega^2 > A m g r``, i.e. ``v^2 > g r / 3`` for the
thin disc (``A = m r^2/4``, ``C = m r^2/2``).  A body behind the contact
(``a < 0``) gives the Chaplygin-sleigh term ``v m a psi'`` in the heading
equation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LeaningBody:
    """A body that leans and yaws with the wheel frame (the wheel itself included)."""

    m: float
    a: float  # mass centre ahead of the contact point [m]
    c: float  # mass centre above the contact point [m]
    Ixx: float
    Izz: float
    Ixz: float = 0.0  # inertia-matrix entry (minus the positive-integral product)


def lateral_state_matrix(bodies, C: float, r: float, v: float, g: float) -> np.ndarray:
    """State matrix of ``(phi, phi', psi')`` (the hand model of the module docstring)."""
    sm_c = sum(b.m * b.c for b in bodies)
    sm_a = sum(b.m * b.a for b in bodies)
    M = np.array([[sum(b.m * b.c**2 + b.Ixx for b in bodies),
                   sum(-b.m * b.a * b.c + b.Ixz for b in bodies)],
                  [sum(-b.m * b.a * b.c + b.Ixz for b in bodies),
                   sum(b.m * b.a**2 + b.Izz for b in bodies)]])
    spin = C * v / r
    # M [phi'', psi''] = rhs(phi, phi', psi')
    rhs = np.array([[g * sm_c, 0.0, v * sm_c + spin],
                    [0.0, -spin, -v * sm_a]])
    acc = np.linalg.solve(M, rhs)
    return np.array([[0.0, 1.0, 0.0], acc[0], acc[1]])


def lateral_roots(bodies, C: float, r: float, v: float, g: float) -> np.ndarray:
    """The eigenvalues of :func:`lateral_state_matrix` (the heading and lateral position
    add two more zero roots)."""
    return np.linalg.eigvals(lateral_state_matrix(bodies, C, r, v, g))
