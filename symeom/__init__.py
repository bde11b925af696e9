"""symeom: symbolic linearized equations of motion of multibody systems.

The EoM method (B. Minaker; thesis of M. Sun, 2019) in SymPy: describe a
system as items whose coefficients may be symbols, derive ``M, C, K, F, G``
and the state space in closed form, compile them to fast NumPy functions and
analyse them with python-control.

Data flows one way, and so do the imports of the stage packages::

    items/     the parts a model is built from, each owning its contribution
    symbolic/  System -> derive -> Equations (M, C, K, F, G, outputs, state space)
    numeric/   Equations -> compiled model / generated NumPy module
    analysis/  modes, frequency and time responses, roads, ride, stability
    studies/   reports built on all of the above (the half car with wings)
    catalog.py finds and loads the installed models (symeom.models)
    cli/       the symeom command
    model_contract.py  what a model file declares (@model), checked once
    parameters.py      the one parameter record (Parameter) of every stage
    state_space.py     the one state-space record (LabelledStateSpace) of every stage
"""

from typing import Any

from . import analysis, items, numeric
from .analysis import (
    CriticalSpeed,
    FrequencyResponse,
    ModalTable,
    ModeShapes,
    RandomRoad,
    RmsResult,
    SweepResult,
    critical_speed,
    dc_gain,
    frequency_response,
    hankel_singular_values,
    modal_table,
    mode_shapes,
    random_road,
    ride_rms,
    simulate,
    stability_margin,
    sweep,
    transmission_zeros,
    weighted_rms_acceleration,
    wheelbase_filter,
)
from .errors import (
    BadPointsWarning,
    ContradictoryConstraintError,
    DuplicateNameError,
    FeedbackError,
    FieldError,
    GeometryError,
    InertiaError,
    MaterialError,
    ModelContractError,
    ModelError,
    ModelWarning,
    NoDynamicsError,
    NonFiniteError,
    ParameterError,
    RedundantConstraintError,
    SingularMassError,
    StaticEquilibriumError,
    UnderconstrainedError,
    UnknownBodyError,
    UnknownSignalError,
    UserCodeError,
)
from .items import (
    Actuator,
    Beam,
    Body,
    FlexPoint,
    Item,
    Joint,
    Link,
    Load,
    NhPoint,
    RigidPoint,
    Sensor,
    Spring,
    Triangle3,
    Triangle5,
    thin_rod,
    weight,
)
from .items.airfoil import LiftCurve, NacaSection, naca4
from .items.unsteady import IndicialFunction
from .items.wing import Wing
from .model_contract import (
    ModelContract,
    ModelDescription,
    contract_of,
    model,
    model_equations,
)
from .numeric import NumericEquations, derive_float_coefficients, derive_numeric
from .parameters import Parameter, ParameterSet
from .state_space import LabelledStateSpace, StateSpaceLike
from .symbolic import Equations, System, derive, mirror


def report(system_or_equations: Any, sweep: Any = None, out: Any = None, **kwargs: Any) -> Any:
    """A report of a model (see :func:`symeom.studies.model_report.report`)."""
    from .studies.model_report import report as _report

    return _report(system_or_equations, sweep=sweep, out=out, **kwargs)


__version__ = "0.2.0"

__all__ = [
    "Actuator",
    "BadPointsWarning",
    "Beam",
    "Body",
    "ContradictoryConstraintError",
    "CriticalSpeed",
    "DuplicateNameError",
    "Equations",
    "FeedbackError",
    "FieldError",
    "FlexPoint",
    "FrequencyResponse",
    "GeometryError",
    "IndicialFunction",
    "InertiaError",
    "Item",
    "Joint",
    "LabelledStateSpace",
    "LiftCurve",
    "Link",
    "Load",
    "MaterialError",
    "ModalTable",
    "ModeShapes",
    "ModelContract",
    "ModelContractError",
    "ModelDescription",
    "ModelError",
    "ModelWarning",
    "NacaSection",
    "NhPoint",
    "NoDynamicsError",
    "NonFiniteError",
    "NumericEquations",
    "Parameter",
    "ParameterError",
    "ParameterSet",
    "RandomRoad",
    "RedundantConstraintError",
    "RigidPoint",
    "RmsResult",
    "Sensor",
    "SingularMassError",
    "Spring",
    "StateSpaceLike",
    "StaticEquilibriumError",
    "SweepResult",
    "System",
    "Triangle3",
    "Triangle5",
    "UnderconstrainedError",
    "UnknownBodyError",
    "UnknownSignalError",
    "UserCodeError",
    "Wing",
    "analysis",
    "contract_of",
    "critical_speed",
    "dc_gain",
    "derive",
    "derive_float_coefficients",
    "derive_numeric",
    "frequency_response",
    "hankel_singular_values",
    "items",
    "mirror",
    "modal_table",
    "mode_shapes",
    "model",
    "model_equations",
    "naca4",
    "numeric",
    "random_road",
    "report",
    "ride_rms",
    "simulate",
    "stability_margin",
    "sweep",
    "thin_rod",
    "transmission_zeros",
    "weight",
    "weighted_rms_acceleration",
    "wheelbase_filter",
]
