"""Double A-arm corners built from hard points (EoM_samples' ``input_ex_full_car_A_arm``,
``input_ex_full_car_A_arm_diff`` and ``input_full_car_steering``)."""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any

import sympy as sp

from symeom import Body, Link, RigidPoint, Spring, System

Point = tuple[Any, Any, Any]


@dataclass(frozen=True)
class AArmGeometry:
    """The hard points of a left-side double A-arm corner (EoM_samples' ``susp`` struct).

    Every point is relative to the tyre's contact point (x forward, y left, z up,
    [m]); a left corner has its inboard points at negative y.  The builders add
    ``(a, track / 2, 0)``.

    Attributes
    ----------
    r : number or expr
        Wheel radius [m] (the wheel centre is ``(0, 0, r)``).
    ubj, lbj : 3-tuples
        Upper and lower ball joints.
    uaapf, uaapr, laapf, laapr : 3-tuples
        Upper and lower A-arm pivots on the chassis, front and rear legs.
    itre, otre : 3-tuples
        Inner and outer tie-rod ends.
    sle, sue : 3-tuples
        Spring lower end (on the lower A-arm or the axle) and upper end (chassis).
    """

    r: Any
    ubj: Point
    lbj: Point
    uaapf: Point
    uaapr: Point
    laapf: Point
    laapr: Point
    itre: Point
    otre: Point
    sle: Point
    sue: Point

    @classmethod
    def specification(cls, r: Any) -> AArmGeometry:
        """The geometry of EoM_samples' ``specifications/full_car_specs.jl`` (front and
        rear alike), for the wheel radius ``r`` [m]; its inner tie-rod end sits
        0.033863 m below the wheel centre."""
        return cls(r=r, ubj=(0, -0.15, 2 * r), lbj=(0, -0.1, r / 2),
                   uaapf=(0.15, -0.4, 1.75 * r), uaapr=(-0.15, -0.4, 1.75 * r),
                   laapf=(0.15, -0.5, r / 2), laapr=(-0.15, -0.5, r / 2),
                   itre=(-0.2, -0.45, r - 0.033863), otre=(-0.2, -0.12, r),
                   sle=(0, -0.2, r / 2), sue=(0, -0.3, 2 * r))

    @classmethod
    def steering(cls, r: Any) -> AArmGeometry:
        """The default ``susp`` of EoM_samples' ``input_full_car_steering`` for the wheel
        radius ``r`` [m]: the tie-rod level with the lower ball joint, 0.1 m behind it."""
        return cls(r=r, ubj=(0, -0.15, 2 * r), lbj=(0, -0.1, r / 2),
                   uaapf=(0.15, -0.4, 2 * r), uaapr=(-0.15, -0.4, 2 * r),
                   laapf=(0.15, -0.5, r / 2), laapr=(0, -0.5, r / 2),
                   itre=(-0.1, -0.45, r / 2), otre=(-0.1, -0.12, r / 2),
                   sle=(0, -0.2, r / 2), sue=(0, -0.3, 2 * r))

    def placed(self, a: Any, track: Any) -> dict[str, Point]:
        """Every hard point in vehicle coordinates, the contact point at ``(a, track/2, 0)``."""
        shift = (a, track / 2, 0)
        return {f.name: tuple(p + d for p, d in zip(getattr(self, f.name), shift, strict=True))
                for f in fields(self) if f.name != "r"}


def five_link_corner(system: System, corner: str, geometry: AArmGeometry, *, a: Any,
                     track: Any, unsprung_mass: Any, u: Any, ks: Any, cs: Any,
                     front: bool = True, chassis: str = "chassis") -> None:
    """Add a double A-arm corner whose arms are massless links (``input_ex_full_car_A_arm``).

    Items (names prefixed by ``corner``, e.g. ``"LF "``):

    * ``wheel`` (``unsprung_mass``, no inertia) at the wheel centre and the
      massless ``axle`` 0.15 m inboard, joined by the ``wheel bearing`` (spin
      about y); both move forward at ``u`` (the massless anti-roll arm is at rest:
      it moves as its joints make it);
    * five ``Link`` items from the chassis to the axle: ``Tie-rod``,
      ``Upper A-arm, front leg`` / ``rear leg`` (to ``ubj``), ``Lower A-arm,
      front leg`` / ``rear leg`` (to ``lbj``): one freedom is left, the travel;
    * the ``spring`` (``ks``, ``cs``) from the axle at ``sle`` to the chassis at
      ``sue``;
    * the massless ``anti-roll arm``, hinged about y on the chassis (``anti-roll
      hinge``) 0.2 m from the axle (behind it at the front, ahead at the rear),
      ``r / 2`` inboard and 0.1 m below the wheel centre, and the vertical
      ``drop link`` from its end to the axle.  The anti-roll bar between the
      left and right arms is the model's (one per axle).

    Parameters
    ----------
    system : System
    corner : str
        Name prefix, e.g. ``"LF"``.
    geometry : AArmGeometry
    a, track : number or expr
        Axle position and track [m].
    unsprung_mass : number or expr
        Wheel mass [kg]; its weight is the model's (``symeom.weight``).
    u : number or expr
        Forward speed [m/s] of the wheel and the axle.
    ks, cs : number or expr
        Spring rate [N/m] and damping [N s/m].
    front : bool, default True
        Sets the anti-roll arm's side of the axle.
    chassis : str, default "chassis"
        The body the links and the spring attach to.
    """
    c = f"{corner} "
    sgn = 1 if front else -1
    r, y0 = geometry.r, track / 2
    hp = geometry.placed(a, track)
    v = (u, 0, 0)
    system.add(Body(c + "wheel", mass=unsprung_mass, location=(a, y0, r), velocity=v))
    system.add(Body(c + "axle", location=(a, y0 - sp.Rational(15, 100), r), velocity=v))
    for name, inner, outer in (("Tie-rod", "itre", "otre"),
                               ("Upper A-arm, front leg", "uaapf", "ubj"),
                               ("Upper A-arm, rear leg", "uaapr", "ubj"),
                               ("Lower A-arm, front leg", "laapf", "lbj"),
                               ("Lower A-arm, rear leg", "laapr", "lbj")):
        system.add(Link(c + name, (chassis, c + "axle"), (hp[inner], hp[outer])))
    system.add(RigidPoint(c + "wheel bearing", (c + "wheel", c + "axle"), (a, y0, r), forces=3,
                          moments=2, axis=(0, 1, 0)))
    hinge = (a - sp.Rational(1, 5) * sgn, y0 - r / 2, r - sp.Rational(1, 10))
    system.add(Body(c + "anti-roll arm", location=hinge))
    system.add(RigidPoint(c + "anti-roll hinge", (c + "anti-roll arm", chassis), hinge, forces=3,
                          moments=2, axis=(0, 1, 0)))
    system.add(Link(c + "drop link", (c + "anti-roll arm", c + "axle"),
                    ((a, y0 - r / 2, r - sp.Rational(1, 10)), (a, y0 - r / 2, r))))
    system.add(Spring(c + "spring", (c + "axle", chassis), (hp["sle"], hp["sue"]), stiffness=ks,
                      damping=cs))


def a_arm_corner(system: System, corner: str, geometry: AArmGeometry, *, a: Any, track: Any,
                 upright_mass: Any, wheel_inertia: Any, u: Any, ks: Any, cs: Any,
                 front: bool = True, tie_rod_to: str = "Chassis") -> None:
    """Add a double A-arm corner with a lower A-arm body and upper-arm links
    (``input_ex_full_car_A_arm_diff``, ``input_full_car_steering``).

    Items (names prefixed by ``corner``):

    * ``Wheel+hub`` (no mass, spin inertia ``wheel_inertia`` about y, spinning at
      ``u / r``) at the wheel centre; ``Upright`` (``upright_mass``) 0.1 m inboard;
      the ``Wheel bearing`` between them;
    * ``Tie-rod`` (a link from ``tie_rod_to`` at ``itre`` to the upright), and the
      upper A-arm as two links ``Upper A-arm, front leg`` / ``rear leg`` from the
      chassis to the upright at ``ubj``;
    * the massless ``Lower A-arm`` at the centroid of ``lbj``, ``laapf``, ``laapr``:
      ``Lower ball joint`` to the upright, ``Lower A-arm pivot, front leg`` (a ball)
      and ``rear leg`` (forces normal to x): a hinge along x when the pivots lie
      on a line along x;
    * the ``Suspension spring`` (``ks``, ``cs``) from the lower A-arm at ``sle`` to
      the chassis at ``sue``;
    * the massless ``Anti-roll arm`` hinged about y on the chassis (``Anti-roll arm
      pivot``) at ``(a - 0.25, 0.5, sle_z - 0.05)`` (``a + 0.25`` at the rear) and the
      ``Drop link`` from the lower A-arm at ``sle`` 0.05 m down to it.

    The wheel and the upright move forward at ``u``; the massless arms are declared at
    rest: they move as their joints make them, at ``u`` with the chassis and the
    upright (:func:`symeom.symbolic.assembly.carried_velocities`), so the suspension
    damper sees no speed.  The anti-roll bar between the left and right
    arms, the tyre and the driveline are the model's.

    Parameters
    ----------
    system : System
        Must hold (or later receive) ``"Chassis"`` and ``tie_rod_to``.
    corner : str
        Name prefix, e.g. ``"LF"``.
    geometry : AArmGeometry
    a, track : number or expr
        Axle position and track [m].
    upright_mass : number or expr
        Unsprung mass [kg] (its weight is the model's).
    wheel_inertia : number or expr
        Spin inertia of the wheel [kg m^2].
    u : number or expr
        Forward speed [m/s]; the wheel spins at ``u / r``.
    ks, cs : number or expr
        Spring rate [N/m] and damping [N s/m].
    front : bool, default True
        Sets the anti-roll arm's side of the axle.
    tie_rod_to : str, default "Chassis"
        The body of the inner tie-rod end (a steering rack).
    """
    c = f"{corner} "
    sgn = 1 if front else -1
    r, y0 = geometry.r, track / 2
    hp = geometry.placed(a, track)
    v = (u, 0, 0)
    system.add(Body(c + "Wheel+hub", inertia=(0, wheel_inertia, 0), location=(a, y0, r),
                    velocity=v, angular_velocity=(0, u / r, 0)))
    system.add(Body(c + "Upright", mass=upright_mass, location=(a, y0 - sp.Rational(1, 10), r),
                    velocity=v))
    system.add(RigidPoint(c + "Wheel bearing", (c + "Wheel+hub", c + "Upright"), (a, y0, r),
                          forces=3, moments=2, axis=(0, 1, 0)))
    system.add(Link(c + "Tie-rod", (tie_rod_to, c + "Upright"), (hp["itre"], hp["otre"])))
    for leg, pivot in (("front", "uaapf"), ("rear", "uaapr")):
        system.add(Link(f"{c}Upper A-arm, {leg} leg", ("Chassis", c + "Upright"),
                        (hp[pivot], hp["ubj"])))
    centroid = tuple((p + q + s) / 3 for p, q, s in zip(hp["lbj"], hp["laapr"], hp["laapf"],
                                                         strict=True))
    system.add(Body(c + "Lower A-arm", location=centroid))
    system.add(RigidPoint(c + "Lower ball joint", (c + "Lower A-arm", c + "Upright"), hp["lbj"],
                          forces=3, moments=0))
    system.add(RigidPoint(c + "Lower A-arm pivot, front leg", ("Chassis", c + "Lower A-arm"),
                          hp["laapf"], forces=3, moments=0))
    system.add(RigidPoint(c + "Lower A-arm pivot, rear leg", ("Chassis", c + "Lower A-arm"),
                          hp["laapr"], forces=2, moments=0, axis=(1, 0, 0)))
    sle = hp["sle"]
    pivot = (a - sp.Rational(1, 4) * sgn, sp.Rational(1, 2), sle[2] - sp.Rational(1, 20))
    system.add(Body(c + "Anti-roll arm", location=pivot))
    system.add(RigidPoint(c + "Anti-roll arm pivot", ("Chassis", c + "Anti-roll arm"), pivot,
                          forces=3, moments=2, axis=(0, 1, 0)))
    system.add(Link(c + "Drop link", (c + "Lower A-arm", c + "Anti-roll arm"),
                    (sle, (sle[0], sle[1], sle[2] - sp.Rational(1, 20)))))
    system.add(Spring(c + "Suspension spring", (c + "Lower A-arm", "Chassis"), (sle, hp["sue"]),
                      stiffness=ks, damping=cs))
