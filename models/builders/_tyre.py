"""Tyres: with a massless contact patch (vertical rate and a transient lateral lag), or
acting at the contact point (vertical rate and slip dampers, no lag)."""

from __future__ import annotations

import sympy as sp

from symeom import Body, FlexPoint, ModelError, RigidPoint, System


def transient_tyre(system: System, corner: str, *, a, track, kt, ct, cornering, u) -> None:
    """Add a tyre under the wheel ``"<corner> Wheel+hub"`` (EoM_samples ``tire!``).

    Items, all at the contact point ``(a, track / 2, 0)``:

    * ``"<corner> Tire, vertical"``: wheel to ground along z, ``kt`` [N/m] and
      ``ct`` [N s/m], rolling about y (``rolling_axis``);
    * ``"<corner> Contact patch"``: a massless body that follows the wheel
      vertically and in rotation (``"<corner> Contact patch constraint"``:
      forces normal to y, all moments), free to move sideways against
    * ``"<corner> Tire, sidewall"``: the lateral carcass stiffness ``0.8 kt`` between
      wheel and patch, and
    * ``"<corner> Tire, horizontal"``: the patch's slip against the ground, a damper
      ``cornering / u`` [N s/m] along x and y (the force ``cornering`` [N/rad] times
      the slip angle, lateral velocity over ``u``).

    The spring and the damper in series make the lateral force lag the slip with
    the time constant ``tau = cornering / (0.8 kt u) = sigma / u``, ``sigma`` the
    relaxation length: the transient, speed-dependent tyre of the thesis' shimmy
    models and of EoM.

    Parameters
    ----------
    system : System
        Must hold (or later receive) the body ``"<corner> Wheel+hub"``.
    corner : str
        Name prefix, e.g. ``"LF"``.
    a, track : number or expr
        Axle position [m] and track [m] (the tyre at ``y = track / 2``).
    kt, ct : number or expr
        Vertical stiffness [N/m] and damping [N s/m].
    cornering : number or expr
        Cornering stiffness [N/rad] (also used longitudinally, as EoM does).
    u : number or expr
        Forward speed [m/s], not zero.

    Raises
    ------
    ModelError
        If ``u`` is zero.
    """
    if sp.sympify(u).is_zero:
        raise ModelError(f"{corner} Tire, horizontal", "the speed u must be non-zero (the "
                                                       "slip damper is cornering / u)")
    wheel, patch = f"{corner} Wheel+hub", f"{corner} Contact patch"
    at = (a, track / 2, 0)
    system.add(FlexPoint(f"{corner} Tire, vertical", (wheel, "ground"), at, forces=1, moments=0,
                         axis=(0, 0, 1), rolling_axis=(0, 1, 0), stiffness=(kt, 0),
                         damping=(ct, 0)))
    system.add(Body(patch, location=at))
    system.add(RigidPoint(f"{corner} Contact patch constraint", (patch, wheel), at, forces=2,
                          moments=3, axis=(0, 1, 0)))
    system.add(FlexPoint(f"{corner} Tire, sidewall", (wheel, patch), at, forces=1, moments=0,
                         axis=(0, 1, 0), stiffness=(kt * 4 / 5, 0)))
    system.add(FlexPoint(f"{corner} Tire, horizontal", (patch, "ground"), at, forces=2,
                         moments=0, axis=(0, 0, 1), damping=(cornering / u, 0)))


def point_tyre(system: System, wheel: str, at, *, vertical: str, kt, ct=0,
               lateral: str | None = None, cornering=0, longitudinal: str | None = None,
               longitudinal_damping=None, u=None) -> None:
    """Add a tyre acting at the contact point of ``wheel``, without a contact patch body.

    The steady-state (no lag) tyre of EoM_samples' A-arm full cars:

    * ``vertical``: wheel to ground along z, ``kt`` [N/m] and ``ct`` [N s/m],
      rolling about y (``rolling_axis``);
    * ``lateral`` (optional): the slip damper ``cornering / u`` [N s/m] along y, the
      lateral force ``-cornering * alpha`` of the slip angle ``alpha = v / u``;
    * ``longitudinal`` (optional): along x, the slip damper ``longitudinal_damping``
      [N s/m], or with ``longitudinal_damping=None`` a rigid point (the contact
      point does not slide forward; the wheel's spin takes up the motion), a
      rolling contact about y (``rolling_axis``: the tangent stiffness of its
      reaction is that of a rolling wheel, not of a material point held in place;
      EoM's input files leave the rolling axis out).

    Parameters
    ----------
    system : System
    wheel : str
        The wheel body.
    at : 3-tuple
        Contact point [m].
    vertical, lateral, longitudinal : str
        Item names (the input files name them differently).
    kt, ct : number or expr
        Vertical stiffness [N/m] and damping [N s/m].
    cornering : number or expr, default 0
        Cornering stiffness of this tyre [N/rad].
    longitudinal_damping : number or expr, optional
        Longitudinal slip damping [N s/m] (EoM_samples write ``C_x / u``).
    u : number or expr
        Forward speed [m/s]; needed, not zero, with ``lateral``.

    Raises
    ------
    ModelError
        If ``lateral`` is given with a zero (or no) speed.
    """
    system.add(FlexPoint(vertical, (wheel, "ground"), at, forces=1, moments=0, axis=(0, 0, 1),
                         rolling_axis=(0, 1, 0), stiffness=(kt, 0), damping=(ct, 0)))
    if lateral is not None:
        if u is None or sp.sympify(u).is_zero:
            raise ModelError(lateral, "the speed u must be non-zero (the slip damper is "
                                      "cornering / u)")
        system.add(FlexPoint(lateral, (wheel, "ground"), at, forces=1, moments=0,
                             axis=(0, 1, 0), damping=(cornering / u, 0)))
    if longitudinal is not None:
        if longitudinal_damping is None:
            system.add(RigidPoint(longitudinal, (wheel, "ground"), at, forces=1, moments=0,
                                  axis=(1, 0, 0), rolling_axis=(0, 1, 0)))
        else:
            system.add(FlexPoint(longitudinal, (wheel, "ground"), at, forces=1, moments=0,
                                 axis=(1, 0, 0), damping=(longitudinal_damping, 0)))
