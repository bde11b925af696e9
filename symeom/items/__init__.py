"""The items a system is built from: one frozen dataclass per kind of item."""

from .beam import Beam
from .body import Body
from .link import Link
from .load import Load, weight
from .points import FlexPoint, NhPoint, RigidPoint
from .signals import Actuator, Sensor
from .spring import Spring

__all__ = [
    "Actuator", "Beam", "Body", "FlexPoint", "Link", "Load", "NhPoint", "RigidPoint",
    "Sensor", "Spring", "weight",
]
