"""The numeric stage: symbolic equations compiled into fast NumPy models.

::

    runtime.py    NumericModel: evaluation, state space, eigenvalues (copied into
                  every generated module)
    codegen.py    the printer: Equations -> standalone module text
    compiled.py   CompiledModel: the same text executed in-process (Equations.compile)
    floatpath/    derive_numeric: the derivation of a model without symbols in floats;
                  derive_float_coefficients: a few symbols, float coefficients
"""

from .codegen import module_source, write_module
from .compiled import CompiledModel, compile_equations, sweep_eigenvalues
from .floatpath import NumericEquations, derive_float_coefficients, derive_numeric
from .runtime import MATRIX_NAMES, Matrices, NumericModel, StateSpaceMatrices

__all__ = [
    "MATRIX_NAMES", "CompiledModel", "Matrices", "NumericEquations", "NumericModel",
    "StateSpaceMatrices", "compile_equations", "derive_float_coefficients", "derive_numeric",
    "module_source", "sweep_eigenvalues", "write_module",
]
