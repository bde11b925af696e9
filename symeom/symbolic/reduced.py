"""The equations of motion in independent coordinates and speeds: one record per stage.

Every reduction of :func:`symeom.derive` (none, massless coordinates,
nonholonomic constraints) hands on the same record::

    q' = R q + S v + Fq u,    M v' + C v + K q = F u + G u',    q_all = P q

(``Fq`` is non-zero only where an input acts on a damped massless coordinate.)

``q_all`` are the coordinates the outputs are read in (``P = I`` unless
massless coordinates were condensed out statically).  The matrices are
``sympy.Matrix`` in the exact path and NumPy arrays in the float path
(:mod:`symeom.numeric.floatpath.massless`): one record for both.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy as sp

__all__ = ["ReducedEquations"]

#: ``sympy.Matrix`` (exact path) or ``numpy.ndarray`` (float path)
Matrix = Any


@dataclass(frozen=True)
class ReducedEquations:
    """Dynamics and kinematics in the independent coordinates ``q`` and speeds ``v``.

    Attributes
    ----------
    coordinates, speeds : list of str
        Names of ``q`` and ``v``.
    M, C, K, F, G : sympy.Matrix
        ``M v' + C v + K q = F u + G u'``.
    R, S : sympy.Matrix
        Kinematics ``q' = R q + S v (+ Fq u)``.
    P : sympy.Matrix
        ``q_all = P q``: all the coordinates before static condensation.
    H : sympy.Matrix or None
        ``q_all = P q + H u`` when a force input acts on a condensed massless
        coordinate (its static deflection per unit input); else None.
    Fq : sympy.Matrix or None
        ``q' = R q + S v + Fq u`` when a force input acts on a first-order (damped)
        massless coordinate (its rate per unit input); else None.
    """

    coordinates: list[str]
    speeds: list[str]
    M: Matrix
    C: Matrix
    K: Matrix
    F: Matrix
    G: Matrix
    R: Matrix
    S: Matrix
    P: Matrix
    #: ``q_all = P q + H u`` when an input acts on a condensed massless coordinate
    H: Matrix | None = None
    #: ``q' = R q + S v + Fq u`` when an input acts on a first-order massless coordinate
    Fq: Matrix | None = None

    @classmethod
    def holonomic(cls, coordinates: list[str], M: sp.Matrix, C: sp.Matrix, K: sp.Matrix,
                  F: sp.Matrix, G: sp.Matrix) -> ReducedEquations:
        """``v = q'``: ``R = 0``, ``S = P = I``."""
        n = len(coordinates)
        return cls(list(coordinates), [f"{q}_dot" for q in coordinates], M, C, K, F, G,
                   sp.zeros(n, n), sp.eye(n), sp.eye(n))

    @property
    def condensed(self) -> bool:
        """True when coordinates were condensed out (``P`` is not square)."""
        return self.P.shape[0] != self.P.shape[1]
