"""Rotation centres: the instantaneous screw axis of every body in every mode.

In a mode ``q(t) = Re(q_hat e^{s t})`` each rigid body moves with a mass-centre
displacement ``d`` and a small rotation ``theta`` (its six EoM coordinates,
global axes), both complex amplitudes.  Velocities are ``s`` times these, so the
screw axis of the velocities and of the displacements is the same.  For a real
motion ``(d, theta)`` the instantaneous screw axis has the direction
``theta / |theta|`` and its point nearest the mass centre ``c`` is ::

    r = c + (theta x d) / |theta|^2

(``d = theta x (c - r) + p theta`` with the pitch ``p = theta.d / |theta|^2``
[m/rad] along the axis).  This is EoM's ``centre``: for a roll mode of a car, the
roll centre; for a pendulum, its pivot.

Complex modes (damped or gyroscopic) have no single axis: the parts in and out
of phase turn about different axes.  As EoM does, the body's six amplitudes are
first turned by the phase of its largest entry (so that entry is real and
positive) and the real part is used; ``out_of_phase`` reports how much was left
out, ``|Im| / |Re|`` of the turned amplitudes (0 for a real mode).

A body that only translates (``|theta| |d|`` tiny against ``|d|^2 / L``, ``L`` the
size of the model) has its axis at infinity: ``point`` is NaN and
``at_infinity`` is True.  A body at rest in the mode has no axis (NaN, ``moves``
False).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["ScrewAxis", "rotation_centre", "rotation_centres"]


@dataclass(frozen=True)
class ScrewAxis:
    """The instantaneous screw axis of one body in one mode.

    Attributes
    ----------
    point : ndarray, shape (3,)
        The axis point nearest the body's mass centre [m] (NaN at infinity or at rest).
    direction : ndarray, shape (3,)
        Unit direction of the rotation (right-hand rule) (NaN without rotation).
    pitch_m_rad : float
        Translation along the axis per radian [m/rad].
    at_infinity : bool
        The body translates only (no finite axis).
    moves : bool
        The body moves in the mode at all.
    out_of_phase : float
        ``|Im| / |Re|`` of the phase-turned amplitudes (0: a real mode).
    """

    point: np.ndarray
    direction: np.ndarray
    pitch_m_rad: float
    at_infinity: bool
    moves: bool
    out_of_phase: float


def rotation_centre(location: Any, translation: Any, rotation: Any, length: float = 1.0,
                    rtol: float = 1e-9) -> ScrewAxis:
    """The screw axis of a body moving by ``translation`` and ``rotation``.

    Parameters
    ----------
    location : array_like, shape (3,)
        The body's mass centre [m].
    translation : array_like, shape (3,)
        Mass-centre displacement (complex amplitude allowed) [m].
    rotation : array_like, shape (3,)
        Small rotation about the global axes (complex amplitude allowed) [rad].
    length : float
        A length of the model [m]: an axis farther than ``length / rtol`` from the
        mass centre counts as at infinity.
    rtol : float
        Relative size below which a motion is zero.

    Returns
    -------
    ScrewAxis

    Examples
    --------
    A body at (1, 0, 0) that turns about z through the origin moves along y:

    >>> ax = rotation_centre([1, 0, 0], [0, 0.1, 0], [0, 0, 0.1])
    >>> ax.point.round(12).tolist(), ax.direction.tolist()
    ([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])
    """
    c = np.asarray(location, dtype=float)
    z = np.concatenate([np.asarray(translation, complex), np.asarray(rotation, complex)])
    nan3 = np.full(3, np.nan)
    big = float(np.abs(z).max()) if z.size else 0.0
    if big == 0.0 or not np.isfinite(big):
        return ScrewAxis(nan3, nan3, float("nan"), False, False, float("nan"))
    k = int(np.argmax(np.abs(z)))
    z = z * np.exp(-1j * np.angle(z[k]))
    re = z.real
    spread = float(np.linalg.norm(z.imag) / max(np.linalg.norm(re), np.finfo(float).tiny))
    d, th = re[:3], re[3:]
    nth, nd = float(np.linalg.norm(th)), float(np.linalg.norm(d))
    scale = max(length, np.finfo(float).tiny)
    if nth * scale <= rtol * nd:  # the axis is farther than scale / rtol away
        return ScrewAxis(nan3, nan3, float("nan"), True, True, spread)
    r = c + np.cross(th, d) / nth**2
    return ScrewAxis(r, th / nth, float(th @ d) / nth**2, False, True, spread)


def rotation_centres(locations: Any, motions: Any, length: float = 1.0) -> list[list[ScrewAxis]]:
    """:func:`rotation_centre` of every body (columns) in every mode (rows).

    Parameters
    ----------
    locations : array_like, shape (nbodies, 3)
        Mass centres [m].
    motions : array_like, shape (nmodes, nbodies, 6)
        Complex amplitudes ``(x, y, z, roll, pitch, yaw)`` per mode and body, as
        :func:`symeom.analysis.body_modes.body_mode_motions` returns.
    length : float
        A length of the model [m] (see :func:`rotation_centre`).

    Returns
    -------
    list of list of ScrewAxis
        ``[mode][body]``.
    """
    loc = np.asarray(locations, dtype=float)
    mot = np.asarray(motions, dtype=complex)
    return [[rotation_centre(loc[b], mot[m, b, :3], mot[m, b, 3:], length)
             for b in range(loc.shape[0])] for m in range(mot.shape[0])]
