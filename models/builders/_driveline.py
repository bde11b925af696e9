"""An open differential and one half-shaft (EoM_samples ``drive!``)."""

from __future__ import annotations

from symeom import Actuator, Body, RigidPoint, Sensor, System


def differential_drive(system: System, corner: str, *, a, track, r, front: bool,
                       gear_offset=-0.1) -> None:
    """Add the axle's differential (once) and the half-shaft of ``corner``.

    The differential (``"Front ..."`` or ``"Rear ..."``, massless): the carrier
    ``"<axle> differential"`` at ``(a, 0, r)`` turns about y on the chassis
    (``"<axle> diff bearing"``), the spider gear ``"<axle> diff gear"`` at
    ``(a + gear_offset, 0, r)`` turns about x in the carrier; input
    ``"<axle> axle torque"`` (a moment about -y between carrier and chassis) and
    output ``"<axle> axle speed"``.  The half-shaft of ``corner`` (massless):
    ``"<corner> Stub axle"`` at y = 0.1 turns about y in the carrier
    (``"<corner> Axle bearing"``) and meshes with the spider at
    ``(a + gear_offset, 0.1, r)`` (``"<corner> Diff gear"``: one contact force along z);
    ``"<corner> Axle"`` joins it with a plunging joint (``"<corner> Plunge joint"``:
    free to slide along y, no relative spin) and drives the wheel through a CV
    joint (``"<corner> CV joint"``: ball joint that transmits the spin about y).
    With the right half-shaft mirrored, the side gears satisfy
    ``w_left + w_right = 2 w_carrier``: an open differential.

    Parameters
    ----------
    system : System
        Must hold (or later receive) ``"Chassis"`` and ``"<corner> Wheel+hub"``.
    corner : str
        Name prefix, e.g. ``"LF"``.
    a, track, r : number or expr
        Axle position, track and wheel-centre height [m].
    front : bool
        Names the differential ``"Front ..."`` (else ``"Rear ..."``).
    gear_offset : number, default -0.1
        x of the spider gear relative to the axle [m]: -0.1 in ``drive.jl``, +0.1 in
        ``input_ex_full_car_A_arm_diff`` (where it is, fore or aft, does not change
        the kinematics).
    """
    axle = "Front" if front else "Rear"
    carrier, spider = f"{axle} differential", f"{axle} diff gear"
    y, x = (0, 1, 0), (1, 0, 0)
    if carrier not in system:
        system.add(Body(carrier, location=(a, 0, r)))
        system.add(Body(spider, location=(a + gear_offset, 0, r)))
        system.add(RigidPoint(f"{axle} diff bearing", (carrier, "Chassis"), (a, 0, r), forces=3,
                              moments=2, axis=y))
        system.add(RigidPoint(f"{axle} diff gear bearing", (spider, carrier),
                              (a + gear_offset, 0, r), forces=3, moments=2, axis=x))
        line = ((a, 0, r), (a, -0.1, r))
        system.add(Actuator(f"{axle} axle torque", (carrier, "Chassis"), line, twist=True,
                            units="N*m"))
        system.add(Sensor(f"{axle} axle speed", (carrier, "Chassis"), line, twist=True, order=2,
                          units="rad/s"))
    shaft, stub = f"{corner} Axle", f"{corner} Stub axle"
    system.add(Body(shaft, location=(a, track / 4, r)))
    system.add(Body(stub, location=(a, 0.1, r)))
    system.add(RigidPoint(f"{corner} CV joint", (shaft, f"{corner} Wheel+hub"),
                          (a, track / 2 - 0.1, r), forces=3, moments=1, axis=y))
    system.add(RigidPoint(f"{corner} Plunge joint", (shaft, stub), (a, 0.1, r), forces=2,
                          moments=1, axis=y))
    system.add(RigidPoint(f"{corner} Axle bearing", (stub, carrier), (a, 0.1, r), forces=3,
                          moments=2, axis=y))
    system.add(RigidPoint(f"{corner} Diff gear", (stub, spider), (a + gear_offset, 0.1, r),
                          forces=1, moments=0, axis=(0, 0, 1)))
