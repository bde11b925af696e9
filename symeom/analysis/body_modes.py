"""How each rigid body moves in each mode: the six EoM coordinates of every body.

The derivation writes every body's six coordinates (mass-centre displacement
``x, y, z`` [m], small rotations ``roll, pitch, yaw`` about the global axes
[rad]) in terms of the independent coordinates, ``p_b = T_b q``
(:class:`~symeom.symbolic.reduction.Partition`).  With the eigenvectors of the
state matrix this gives, per mode, the complex amplitudes of every body: what
the rotation centres (:mod:`symeom.analysis.screw`) and the mode animations need.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..errors import ModelError, ModelWarning
from ..parameters import to_sympy
from .deflation import nonzero_modes
from .modal import modal_order

__all__ = ["BodyModes", "body_mode_motions"]


@dataclass
class BodyModes:
    """Body motions per mode.

    Attributes
    ----------
    eigenvalues : ndarray, shape (nmodes,)
        Roots [1/s] in the :func:`~symeom.analysis.modal_table` order.
    bodies : list of str
        Body names (ground excluded).
    locations : ndarray, shape (nbodies, 3)
        Mass centres [m].
    motions : ndarray, shape (nmodes, nbodies, 6), complex
        ``(x, y, z, roll, pitch, yaw)`` amplitudes; each mode scaled so that its
        largest coordinate amplitude (of ``q``) is 1.
    length : float
        Size of the model: the largest distance between mass centres, or 1 m [m].
    """

    eigenvalues: np.ndarray
    bodies: list[str]
    locations: np.ndarray
    motions: np.ndarray
    length: float


def _values(eqs, params: dict) -> dict:
    out = {p.symbol: to_sympy(p.default) for p in eqs.parameters}
    by_name = {p.name: p.symbol for p in eqs.parameters}
    for k, v in params.items():
        if k in by_name:
            out[by_name[k]] = to_sympy(float(v))
    return out


def body_maps(eqs, coordinates=None, **params: float
              ) -> tuple[list[str], np.ndarray, np.ndarray]:
    """``(bodies, locations, T)`` with ``T`` of shape (nbodies, 6, nq) at ``params``.

    ``coordinates`` are the specs the equations were derived with (as given to
    :func:`~symeom.symbolic.derivation.derive`; default: the system's own choice).

    Raises
    ------
    ModelError
        When the equations' coordinates are not the default ones of their system
        (chosen coordinates or condensed massless coordinates): their map to the
        bodies is not kept.
    """
    from ..symbolic.assembly import assemble
    from ..symbolic.reduction import default_preference, partition

    system = eqs.system
    if system is None:
        raise ModelError(None, "the equations carry no system: body motions need it")
    with warnings.catch_warnings():  # the derivation has said it already
        warnings.simplefilter("ignore", ModelWarning)
        asm = assemble(system)
        part, _ = partition(asm, default_preference(asm), coordinates)
    if list(part.names) != list(eqs.coordinates):
        raise ModelError(None, "body motions need the coordinates the equations were "
                               f"derived in ({', '.join(eqs.coordinates)}; the system's "
                               f"map gives {', '.join(part.names)}: massless coordinates "
                               "condensed or other coordinates chosen)")
    values = _values(eqs, params)
    nq = part.nq
    T = np.zeros((asm.nbodies, 6, nq))
    locs = np.zeros((asm.nbodies, 3))
    names = []
    for k, body in enumerate(asm.bodies):
        names.append(body.name)
        m = part.maps[k].dense(nq).xreplace(values)
        T[k] = np.array(m.evalf(), dtype=float)
        locs[k] = np.array(sp.Matrix(body.location).xreplace(values).evalf(),
                           dtype=float).ravel()
    return names, locs, T


def body_mode_motions(eqs, compiled=None, coordinates=None, *, deflate: bool = False,
                      **params: float) -> BodyModes:
    """Every body's motion in every mode of ``eqs`` at ``params``.

    Parameters
    ----------
    eqs : Equations
        Derived in the default coordinates.
    compiled : compiled model, optional
        ``eqs.compile()`` (compiled again when not given).
    coordinates : list, optional
        The coordinate specs of the derivation (see :func:`body_maps`).
    deflate : bool, default False
        Leave out the structural zero roots (rigid-body positions, headings): the
        modes of :func:`~symeom.analysis.deflation.nonzero_modes` only.
    **params
        Parameter values (the others at their defaults).

    Returns
    -------
    BodyModes
    """
    compiled = eqs.compile() if compiled is None else compiled
    names, locs, T = body_maps(eqs, coordinates, **params)
    A = np.asarray(compiled.state_space(**params).A, dtype=float)
    if deflate:
        lam, V, _ = nonzero_modes(A)
    else:
        lam, V = np.linalg.eig(A)
    order = modal_order(lam)
    lam, V = lam[order], V[:, order]
    nq = T.shape[2]
    Q = V[:nq, :]
    big = np.abs(Q).max(axis=0)
    Q = Q / np.where(big > 0, big, 1.0)[None, :]
    motions = np.einsum("bij,jm->mbi", T, Q)
    span = 0.0
    if len(locs) > 1:
        span = float(np.max(np.linalg.norm(locs[:, None, :] - locs[None, :, :], axis=2)))
    return BodyModes(lam, names, locs, motions, span if span > 0 else 1.0)
