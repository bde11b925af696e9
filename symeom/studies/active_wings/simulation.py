"""Closed-loop road simulation with servo and stall limits (the study's own loop).

The plant and the controller are discretised exactly (zero-order hold, step
``dt``); at each step

1. the controller (Kalman filter and LQR gain) gives the tilt commands from the
   previous measurements;
2. the commands are clipped to the servo travel, to keep the estimated angle of attack
   ``alpha0 + (alpha_hat - theta) + theta_cmd`` a guard band inside the stall angle
   (``alpha_hat`` from the Kalman filter, ``theta`` from the servo's encoder), and so
   that the servo moment ``k (theta_cmd - theta) - c theta'`` stays within its limit
   (the servo knows its own angle and rate);
3. each wing's angle of attack ``alpha0 + alpha`` beyond the stall angle loses the
   lift of the excess: the force ``-q S (CL_alpha + CD0) (alpha_tot - clip(alpha_tot))``
   enters through the ``<side>_wing_lift`` input (a flat lift curve past stall);
4. plant and filter advance one step (the filter sees the clipped commands, not the
   stall forces: those are unknown to it).

The passive car C runs through the same loop without a controller (its linkage tilts
the wings), so both see the same stall model; the car without wings has no limits.
This is a small explicit loop of this study; it should move onto
``symeom.analysis.simulate(..., feedback=...)`` once that exists (issue 20).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.linalg import expm

from ...analysis.control_design import signal_indices
from .design import CONTROLS, MEASURED, Limits

__all__ = ["discretize_zoh", "limited_simulation"]


def discretize_zoh(A: np.ndarray, B: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold discretisation ``x+ = Ad x + Bd u``."""
    n, m = A.shape[0], B.shape[1]
    E = expm(np.block([[A, B], [np.zeros((m, n + m))]]) * dt)
    return E[:n, :n], E[:n, n:]


def lift_slope(wing_derivatives: dict) -> float:
    """Lift per unit angle of attack, ``-CZw`` = ``CL_alpha + CD0`` [1/rad]."""
    return float(-wing_derivatives["CZw"])


def limited_simulation(plant: Any, road: np.ndarray, dt: float, limits: Limits,
                       controller: Any = None, wing: dict | None = None,
                       outputs: tuple = ()) -> dict[str, np.ndarray]:
    """Simulate one car on a road with servo and stall limits.

    Parameters
    ----------
    plant : control.StateSpace
        The car at its speed (inputs ``front_bump, rear_bump`` and, with wings,
        ``front_wing_lift, rear_wing_lift``; the active car also the tilt commands).
    road : ndarray (2, nt)
        Road heights under the front and rear tyres [m].
    dt : float
        Step [s].
    limits : Limits
    controller : tuple, optional
        ``(shaped, lqr, observer)`` of :func:`~.design.design_at` (gains possibly
        interpolated): the Kalman filter ``xh' = Aa xh + Ba u + L (y - Ca xh - Da u)`` is
        driven by the applied (limited) commands ``u``, the command is ``-K xh``.
    wing : dict, optional
        ``alpha0`` [rad], ``qS`` [N], ``lift_slope`` [1/rad], ``k_servo``, ``c_servo``:
        with it, the stall (and for the active car the servo) limits apply.
    outputs : tuple of str
        Outputs to record (besides the limited signals).

    Returns
    -------
    dict of ndarray (nt,)
        The recorded outputs, ``front_alpha_total``/``rear_alpha_total`` [rad] and for
        the active car ``front_command``/``rear_command`` [rad] after the limits.
    """
    labels = list(plant.input_labels)
    A, B, C, D = (np.asarray(m) for m in (plant.A, plant.B, plant.C, plant.D))
    Ad, Bd = discretize_zoh(A, B, dt)
    nt = road.shape[1]
    iroad = signal_indices(labels, ["front_bump", "rear_bump"], "input")
    out_labels = list(plant.output_labels)
    rec = {o: np.empty(nt) for o in outputs}
    irec = signal_indices(out_labels, list(outputs), "output")
    active = controller is not None
    if wing is not None:
        ilift = signal_indices(labels, ["front_wing_lift", "rear_wing_lift"], "input")
        ialpha = signal_indices(out_labels, ["front_alpha", "rear_alpha"], "output")
        for side in ("front", "rear"):
            rec[f"{side}_alpha_total"] = np.empty(nt)
        stall = np.deg2rad(limits.stall_deg)
        lift_per_rad = wing["qS"] * wing["lift_slope"]
    if active:
        iu = signal_indices(labels, CONTROLS, "input")
        iy = signal_indices(out_labels, MEASURED, "output")
        itilt = signal_indices(out_labels, ["front_tilt", "rear_tilt"], "output")
        irate = signal_indices(out_labels, ["front_tilt_rate", "rear_tilt_rate"], "output")
        shaped, lqr, obs = controller
        ju = signal_indices(list(shaped.input_labels), CONTROLS, "input")
        jy = signal_indices(list(shaped.output_labels), MEASURED, "output")
        Aa, Ba = np.asarray(shaped.A), np.asarray(shaped.B)[:, ju]
        Ca, Da = np.asarray(shaped.C)[jy], np.asarray(shaped.D)[np.ix_(jy, ju)]
        L, K = obs.L, lqr.K
        Acd, Bcd = discretize_zoh(Aa - L @ Ca, np.hstack([Ba - L @ Da, L]), dt)
        xc = np.zeros(Aa.shape[0])
        travel = np.deg2rad(limits.tilt_deg)
        if wing is None:
            raise ValueError("the actively tilted car needs its wing data (wing=)")
        k, c, wing_alpha0 = wing["k_servo"], wing["c_servo"], wing["alpha0"]
        # the filter's estimate of each wing's angle of attack (no feedthrough: a velocity)
        ja = signal_indices(list(shaped.output_labels), ["front_alpha", "rear_alpha"],
                            "output")
        C_alpha = np.asarray(shaped.C)[ja]
        guard = None if limits.stall_guard_deg is None else \
            np.deg2rad(limits.stall_deg - limits.stall_guard_deg)
        for side in ("front", "rear"):
            rec[f"{side}_command"] = np.empty(nt)
    x = np.zeros(A.shape[0])
    uvec = np.zeros(B.shape[1])
    for step in range(nt):
        uvec[:] = 0.0
        uvec[iroad] = road[:, step]
        y_nofeed = C @ x  # outputs without the feedthrough of this step's inputs
        if active:
            cmd = np.clip(-K @ xc, -travel, travel)
            theta, rate = y_nofeed[itilt], y_nofeed[irate]
            if guard is not None:
                # alpha follows the tilt one to one: keep alpha0 + (alpha_hat - theta) + cmd
                # within the stall angle less the guard
                body = wing_alpha0 + C_alpha @ xc - theta
                cmd = np.clip(cmd, -guard - body, guard - body)
            # servo moment k (cmd - theta) - c rate within +/- moment limit
            lo = theta + (-limits.moment_n_m + c * rate) / k
            hi = theta + (limits.moment_n_m + c * rate) / k
            cmd = np.clip(cmd, lo, hi)
            uvec[iu] = cmd
            rec["front_command"][step], rec["rear_command"][step] = cmd
        if wing is not None:
            total = wing["alpha0"] + y_nofeed[ialpha]
            excess = total - np.clip(total, -stall, stall)
            uvec[ilift] = -lift_per_rad * excess
            rec["front_alpha_total"][step], rec["rear_alpha_total"][step] = total
        y = y_nofeed + D @ uvec
        for name, i in zip(outputs, irec, strict=True):
            rec[name][step] = y[i]
        if active:
            xc = Acd @ xc + Bcd @ np.concatenate([cmd, y[iy]])
        x = Ad @ x + Bd @ uvec
    return rec
