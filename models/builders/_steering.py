"""A rack-and-pinion steering gear (EoM_samples ``input_full_car_steering``)."""

from __future__ import annotations

from typing import Any

import sympy as sp

from symeom import Actuator, Body, FlexPoint, RigidPoint, System

_CENTIMETRE = sp.Rational(1, 100)


def rack_and_pinion(system: System, at: Any, *, rack_mass: Any = 20, pinion_inertia: Any = 0.2,
                    pinion_radius: Any = _CENTIMETRE, column_damping: Any = 5,
                    chassis: str = "Chassis", velocity: Any = (0, 0, 0)) -> None:
    """Add a steering rack, its pinion and the steering torque input on ``chassis``.

    Items:

    * ``"Rack"`` (``rack_mass``) at ``at`` (the rack's axis, on the car's centre
      line), sliding along y in the ``"Rack housing"``;
    * ``"Pinion"`` (spin inertia ``pinion_inertia`` about x, no mass), its axis
      ``2 pinion_radius`` above the rack, turning about x in the ``"Pinion
      housing"``;
    * the ``"Gear"``: one contact force along y at ``pinion_radius`` below the pinion
      axis, so the rack moves ``y = pinion_radius * theta`` for a pinion (steering
      wheel) rotation ``theta`` about +x;
    * the input ``"L"``: the steering torque [N m] between pinion and chassis about
      the pinion axis, and the ``"Column damper"`` (``column_damping`` [N m s/rad]).

    The tie-rods attach to ``"Rack"`` (``a_arm_corner(..., tie_rod_to="Rack")``);
    with steering arms of length ``l`` (the x distance from the kingpin to the outer
    tie-rod end) the road wheels steer ``pinion_radius / l`` rad per rad of pinion.

    Parameters
    ----------
    system : System
    at : 3-tuple
        The rack's reference point [m].
    rack_mass : number or expr, default 20
        [kg].
    pinion_inertia : number or expr, default 0.2
        [kg m^2], the steering wheel and column included.
    pinion_radius : number or expr, default 0.01
        [m].
    column_damping : number or expr, default 5
        [N m s/rad].
    chassis : str, default "Chassis"
    velocity : 3-tuple, default (0, 0, 0)
        Nominal velocity of the rack and the pinion [m/s]: the chassis' (they ride
        on it).
    """
    x, y, z = at
    axis_z = z + 2 * pinion_radius
    system.add(Body("Rack", mass=rack_mass, location=(x, y, z), velocity=velocity))
    system.add(RigidPoint("Rack housing", ("Rack", chassis), (x, y, z), forces=2, moments=3,
                          axis=(0, 1, 0)))
    system.add(Body("Pinion", inertia=(pinion_inertia, 0, 0),
                    location=(x - sp.Rational(1, 10), y, axis_z), velocity=velocity))
    system.add(RigidPoint("Pinion housing", ("Pinion", chassis), (x, y, axis_z), forces=3,
                          moments=2, axis=(1, 0, 0)))
    system.add(RigidPoint("Gear", ("Pinion", "Rack"), (x, y, axis_z - pinion_radius), forces=1,
                          moments=0, axis=(0, 1, 0)))
    system.add(Actuator("L", ("Pinion", chassis), ((x - sp.Rational(1, 5), y, axis_z),
                                                   (x - sp.Rational(3, 10), y, axis_z)),
                        twist=True, units="N*m"))
    system.add(FlexPoint("Column damper", ("Pinion", chassis),
                         (x - sp.Rational(2, 5), y, axis_z), forces=0, moments=1,
                         axis=(1, 0, 0), damping=(0, column_damping)))
