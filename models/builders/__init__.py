"""Builders that add a vehicle's sub-assemblies to a System (EoM_samples' ``susp.jl``,
``tire.jl``, ``drive.jl`` and the corners of its A-arm full cars).

Each builder adds the items of one corner (or one axle's driveline) with names
prefixed by the corner (``"LF "``, ``"LR "``), so that a car is written for the
left side and :func:`symeom.mirror` adds the right::

    _suspension.py  double A-arm corner with push-rod, bell-crank and anti-roll arm
    _a_arm.py       double A-arm corners from hard points (AArmGeometry): arms as
                    links to a massless axle, or a lower A-arm body and upper links
    _tyre.py        tyre with a contact patch: vertical rate and the transient
                    (relaxation-length) lateral and longitudinal lag; a point tyre
                    (vertical rate, slip dampers, no lag)
    _driveline.py   open differential, plunging half-shaft and CV joint
    _steering.py    rack-and-pinion steering gear

(the modules are private so that the model catalog, which lists every public
module of ``symeom.models`` as a model, does not take them for models; the
functions are public here).
Geometry in metres, x forward, y left, z up, the origin on the ground under the
car's mass centre; ``a`` is the axle's x position (negative for a rear axle).
"""

from ._a_arm import AArmGeometry, a_arm_corner, five_link_corner
from ._driveline import differential_drive
from ._steering import rack_and_pinion
from ._suspension import a_arm_pushrod_corner
from ._tyre import point_tyre, transient_tyre

__all__ = ["AArmGeometry", "a_arm_corner", "a_arm_pushrod_corner", "differential_drive",
           "five_link_corner", "point_tyre", "rack_and_pinion", "transient_tyre"]
