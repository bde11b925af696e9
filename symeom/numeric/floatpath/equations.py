"""Equations of motion with float matrices: the result of the float path.

The same structured form as :class:`symeom.symbolic.equations.Equations`::

    q' = R q + S v,   M v' + C v + K q = F u + G u',   y = Cq q + Cv v + Ca v' + D u

with the same attribute names, but every matrix a NumPy array.  They print as
decimals, and :meth:`NumericEquations.compile` wraps the arrays in a
:class:`~symeom.numeric.runtime.NumericModel` at once (nothing to generate),
so ``eigenvalues()``, ``state_space()`` and ``ss()`` are those of every
compiled model.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .._evaluation import MATRIX_NAMES
from ..runtime import ModelSpec, NumericModel

__all__ = ["NumericEquations"]


@dataclass
class NumericEquations:
    """Linearized equations of motion with float matrices (see the module docstring).

    Attributes
    ----------
    name, convention, coordinates, speeds, inputs, outputs
        As :class:`~symeom.symbolic.equations.Equations`.
    M, C, K, F, G, R, S, Cq, Cv, Ca, D : numpy.ndarray
        The matrices, in SI units (coordinates in m and rad).
    derivation_seconds : float
        Wall time of :func:`~symeom.numeric.derive_numeric` [s].
    """

    name: str
    convention: str
    coordinates: list[str]
    speeds: list[str]
    inputs: list[str]
    outputs: list[str]
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    F: np.ndarray
    G: np.ndarray
    R: np.ndarray
    S: np.ndarray
    Cq: np.ndarray
    Cv: np.ndarray
    Ca: np.ndarray
    D: np.ndarray
    input_units: list[str] = field(default_factory=list)
    output_units: list[str] = field(default_factory=list)
    coordinate_units: list[str] = field(default_factory=list)
    speed: str | None = None
    system: object = field(default=None, repr=False, compare=False)
    statics: Any = field(default=None, repr=False, compare=False)
    derivation_seconds: float = float("nan")
    parameters: list = field(default_factory=list)
    #: ``q' = R q + S v + Fq u``; None: zero (the float path refuses inputs on massless
    #: coordinates)
    Fq: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.Fq is None:
            self.Fq = np.zeros((np.shape(self.R)[0], np.shape(self.F)[1]))

    @property
    def states(self) -> list[str]:
        """State names: coordinates, then speeds."""
        return list(self.coordinates) + list(self.speeds)

    @property
    def is_holonomic(self) -> bool:
        """True when every speed is the rate of one coordinate (``v = q'``)."""
        n = len(self.coordinates)
        return len(self.speeds) == n and not np.any(self.R) and np.array_equal(self.S,
                                                                               np.eye(n))

    @property
    def free_symbols(self) -> set:
        """None: the matrices are numbers."""
        return set()

    def matrices(self) -> dict[str, np.ndarray]:
        """All matrices by name (``M`` ... ``D``)."""
        return {n: getattr(self, n) for n in MATRIX_NAMES}

    @property
    def preloads(self) -> dict[str, np.ndarray]:
        """Static force of every constraint and flexible item (EoM's preload) [N, N m]."""
        return self.statics.preloads()

    def compile(self, backend: str = "numpy") -> NumericModel:
        """The numeric model of these matrices (immediate: the arrays are the kernel).

        Returns
        -------
        NumericModel
            No parameters: ``eigenvalues()``, ``state_space()``, ``ss()``,
            ``frequency_response(...)`` of the model as derived.
        """
        if backend != "numpy":
            raise ValueError(f"unknown backend {backend!r}; available: 'numpy'")
        mats = tuple(np.array(getattr(self, n), dtype=float) for n in MATRIX_NAMES)
        zero = tuple(n for n, m in zip(MATRIX_NAMES, mats, strict=True) if not np.any(m))
        return NumericModel(ModelSpec(
            self.name, (), tuple(self.states), tuple(self.inputs), tuple(self.outputs),
            {n: m.shape for n, m in zip(MATRIX_NAMES, mats, strict=True)},
            {n: () for n in MATRIX_NAMES}, zero, lambda: mats))

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of the state matrix [1/s] (order of ``NumericModel.eigenvalues``)."""
        return self.compile().eigenvalues()

    # ------------------------------------------------------------------ printing
    def to_markdown(self, digits: int = 6) -> str:
        """The matrices as Markdown tables of decimals (``digits`` significant digits)."""
        out = [f"## {self.name} (float path, convention={self.convention!r})", ""]
        labels = {"M": (self.speeds, self.speeds), "C": (self.speeds, self.speeds),
                  "K": (self.speeds, self.coordinates), "F": (self.speeds, self.inputs),
                  "G": (self.speeds, self.inputs)}
        for name, (rows, cols) in labels.items():
            m = getattr(self, name)
            if not m.size or not np.any(m):
                continue
            out.append(f"**{name}**\n")
            out.append("| | " + " | ".join(f"`{c}`" for c in cols) + " |")
            out.append("|---" * (len(cols) + 1) + "|")
            for r, row in zip(rows, m, strict=True):
                out.append(f"| `{r}` | " + " | ".join(_decimal(x, digits) for x in row) + " |")
            out.append("")
        return "\n".join(out)

    def __repr__(self) -> str:
        with np.printoptions(precision=6, suppress=False, linewidth=100):
            body = "\n".join(f"{n} =\n{getattr(self, n)}" for n in ("M", "C", "K", "F", "G"))
        return (f"NumericEquations({self.name!r}, convention={self.convention!r}, "
                f"coordinates={self.coordinates}, inputs={self.inputs}, "
                f"outputs={self.outputs})\n{body}")


def _decimal(x: float, digits: int) -> str:
    return "0" if x == 0 else f"{x:.{digits}g}"
