"""Compare symeom's roots with the ones eom_pkg computed (``tests/data/eom_pkg/*.json``).

Used by the ``test_eom_examples_*.py`` files::

    from eom_reference import assert_roots_match, reference_cases

    for case in reference_cases("smd"):
        eqs = symeom.derive(smd(**{ARGUMENT: case.x}), convention="eom")
        assert_roots_match(eqs, case)
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.optimize import linear_sum_assignment

DATA = Path(__file__).resolve().parent / "data" / "eom_pkg"
RTOL = 1e-6


@dataclass(frozen=True)
class ReferenceCase:
    """One row of an eom_pkg results table."""

    example: str
    x: float | None
    nonzero_roots: np.ndarray  # complex, eom_pkg's order
    n_zero: int

    def __repr__(self) -> str:  # shows in pytest ids
        return f"{self.example}(x={self.x})"


def reference(example: str) -> dict:
    """The whole JSON record of an example."""
    return json.loads((DATA / f"{example}.json").read_text())


def reference_cases(example: str, max_states: int | None = None) -> list[ReferenceCase]:
    """The cases (argument values) with eom_pkg's roots; optionally only the small ones."""
    out = []
    for c in reference(example)["cases"]:
        roots = np.array([complex(re, im) for re, im in c["nonzero_roots"]])
        if max_states is not None and c["nstates"] > max_states:
            continue
        out.append(ReferenceCase(example, c["x"], roots, int(c["n_structural_zero_roots"])))
    return out


def state_matrix(eqs, **params) -> np.ndarray:
    """Numeric A of ``eqs`` (compiled; remaining symbols take ``params`` or defaults)."""
    return np.asarray(eqs.compile().state_space(**params).A, dtype=float)


def split_roots(eigenvalues: np.ndarray, A: np.ndarray) -> tuple[np.ndarray, int]:
    """(non-zero roots, number of zero roots); zero means ``|s| <= 1e-6 max(1, ||A||)^(1/2)``.

    The threshold allows for the ``sqrt(eps ||A||)`` spread of a defective
    (Jordan) zero pair, and is far below the smallest non-zero root of any
    example (0.004 1/s, the bicycle near its capsize speed).
    """
    scale = max(1.0, float(np.linalg.norm(A, 2)))
    tol = 1e-6 * np.sqrt(scale)
    zero = np.abs(eigenvalues) <= tol
    return eigenvalues[~zero], int(zero.sum())


def match(got: np.ndarray, want: np.ndarray) -> float:
    """Largest relative difference after pairing the roots one to one (Hungarian)."""
    if got.size != want.size:
        return np.inf
    if got.size == 0:
        return 0.0
    cost = np.abs(got[:, None] - want[None, :]) / np.maximum(np.abs(want)[None, :], 1e-12)
    rows, cols = linear_sum_assignment(cost)
    return float(cost[rows, cols].max())


def assert_roots_match(eqs, case: ReferenceCase, rtol: float = RTOL, **params) -> None:
    """eom_pkg's non-zero roots to ``rtol`` (relative) and its number of zero roots."""
    A = state_matrix(eqs, **params)
    s = np.linalg.eigvals(A)
    nonzero, n_zero = split_roots(s, A)
    assert n_zero == case.n_zero, (
        f"{case}: {n_zero} zero roots, eom_pkg has {case.n_zero}; roots {np.sort_complex(s)}")
    err = match(nonzero, case.nonzero_roots)
    assert err <= rtol, (
        f"{case}: roots differ from eom_pkg by {err:.2e} (relative)\n"
        f"symeom : {np.sort_complex(nonzero)}\neom_pkg: {np.sort_complex(case.nonzero_roots)}")
