"""A free block with a wing (eom_pkg ``input_ex_wing``).

A block of mass ``m`` and inertia ``I`` about each axis at the origin, moving
at (``v``, 0, 0) with its weight (``g`` along -z), carries a ``wing`` 'wing 1'
at (0, 0, 0.5) of airspeed ``v``, ``chord`` 0.1 m and ``span`` 3 m (air
density ``rho`` = 1.23, eom_pkg's default).  There are no constraints: six
degrees of freedom.  Actuator and sensor act along z.

Quirks of the input file, kept on purpose:

- eom_pkg's wing knows the lower-case stability derivatives ``cxu ... cnr``
  only; the input file's ``cl0, cd0, cm0, cla, cda, cma, clu, cdu`` are not
  wing fields (eom_pkg ignores them with a warning), so only ``cmu`` = 1 and
  ``cmq`` = 1 act: a pitching moment ``(q S / v) (c Cmu u + c^2/2 Cmq q)``
  from the body-frame forward and pitch velocities at the wing point
  (``q S / v = rho v S / 2``).  Here they are ``Cmu`` and ``Cmq``.

Changed on purpose:

- In eom_pkg the wing is an elastic item of zero stiffness whose six rows
  join the static equilibrium, so the wing carries the weight as its preload
  (the trim lift ``m g``), a force that turns with the block and adds no
  tangent stiffness.  symeom's wings carry only the static force of their
  static coefficients, so the trim is given explicitly: a static lift
  coefficient ``CZ = m g / (q S)`` with ``q = rho v^2 / 2``, the same follower
  force.
- At ``v = 0`` eom_pkg divides 0/0 (``q S / v``) and gives NaN; here building
  the model raises a :class:`~symeom.ModelError` naming the wing (zero
  airspeed).  With ``v`` symbolic the matrices hold ``rho v S / 2`` (the
  division cancels), so a compiled model evaluates finitely as v -> 0 (the
  wing damping vanishes); but at v = 0 itself there is no lift to hold the
  weight, no equilibrium to linearise about: use v > 0.

``ARGUMENT = "v"``: the first argument of the input file, forward speed =
airspeed [m/s].
"""

from __future__ import annotations

from symeom import Actuator, Body, Parameter, ParameterSet, Sensor, System, Wing, model, weight

ARGUMENT = "v"

PARAMETERS = (
    Parameter("v", 10.0, "m/s", "forward speed = airspeed"),
    Parameter("m", 1.0, "kg", "block mass"),
    Parameter("I", 1.0, "kg m^2", "block moment of inertia about each axis"),
    Parameter("g", 9.81, "m/s^2", "gravitational acceleration (-z)"),
    Parameter("chord", 0.1, "m", "wing chord"),
    Parameter("span", 3.0, "m", "wing span"),
    Parameter("rho", 1.23, "kg/m^3", "air density"),
    Parameter("Cmu", 1.0, "1", "pitching-moment derivative with forward speed (eom_pkg cmu)"),
    Parameter("Cmq", 1.0, "1/rad", "pitching-moment derivative with pitch rate (eom_pkg cmq)"),
)


@model(parameters=PARAMETERS, argument=ARGUMENT)
def wing(symbolic=(), **values) -> System:
    """Build eom_pkg's free block with a wing (``input_ex_wing``).

    Parameters
    ----------
    symbolic : iterable of str or "all", default ()
        Parameters that become SymPy symbols.
    **values
        ``v`` [m/s], ``m`` [kg], ``I`` [kg m^2], ``g`` [m/s^2], ``chord``,
        ``span`` [m], ``rho`` [kg/m^3], ``Cmu``, ``Cmq``.

    Returns
    -------
    System
        Six coordinates (the block's x, y, z, roll, pitch, yaw); input
        ``actuator_1`` [N] along z, output ``sensor_1`` [m].

    Raises
    ------
    ModelError
        At zero airspeed (``v = 0``), where the wing's ``q S / v`` is undefined.
    """
    p = ParameterSet(PARAMETERS, symbolic, values, "wing")
    s = System("wing", p.parameters())
    v = p["v"]
    block = s.add(Body("block", mass=p["m"], inertia=(p["I"],) * 3, location=(0, 0, 0),
                       velocity=(v, 0, 0)))
    s.add(weight(block, p["g"]))
    area = p["chord"] * p["span"]
    if v == 0:
        # let the wing say why: it refuses a zero airspeed before anything divides by it
        Wing("wing 1", "block", (0, 0, 0.5), span=p["span"], chord=p["chord"], airspeed=v,
             rho=p["rho"]).speed(block)
    # CZ = m g / (q S); written so that SymPy Floats multiply as numbers (2 * Float and
    # Float**2 go through Mul and Pow, ten times slower), the same expression for symbols
    trim_lift = p["m"] * p["g"] * 2 / (p["rho"] * v * v * area)
    s.add(Wing("wing 1", "block", (0, 0, 0.5), span=p["span"], chord=p["chord"],
               derivatives={"Cmu": p["Cmu"], "Cmq": p["Cmq"]}, rho=p["rho"], airspeed=v,
               static={"CZ": trim_lift}))
    s.add(Actuator("actuator 1", ("block", "ground"), ((0.05, 0, 1), (0.05, 0, 0))))
    s.add(Sensor("sensor 1", ("block", "ground"), ((0, 0.05, 1), (0, 0.05, 0))))
    return s
