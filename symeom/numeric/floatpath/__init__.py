"""The float path: equations of motion of numeric models, derived in NumPy.

:func:`derive_numeric` runs the exact path's recipe (same items, reduction,
coordinates, conventions and errors) in floating point for a model without
symbols, and returns :class:`NumericEquations` (float matrices, immediate
``compile()``).  See ``docs/guide/numeric-path.md``.
"""

from .derive import derive_numeric
from .equations import NumericEquations
from .rank import RTOL
from .sampled import derive_float_coefficients

__all__ = ["RTOL", "NumericEquations", "derive_float_coefficients", "derive_numeric"]
