"""The float path (:func:`symeom.derive_numeric`) against the exact path: the comparison
rules, shared by ``tests/test_numeric_path*.py`` and the sample tests.

Two independent computations of the same equations: the exact path reduces in
exact rational arithmetic (``symeom.derive``), the float path in NumPy with its
own partition, statics, Hessians, massless and nonholonomic reductions.  They
agree when they have

* the same coordinates, speeds, inputs and outputs, by name and order;
* ``M, C, K, F, G, R, S, Cq, Cv, Ca, D`` to 1e-12 relative to each matrix's
  largest entry, or its 2-norm (``relative_to="norm"``, the issue's rule; for a
  matrix that is zero in exact arithmetic: relative to the largest entry of all
  the model's matrices);
* the eigenvalues to 1e-10 relative to the spectral radius.  Repeated zero roots
  (rigid-body modes, a free chassis' x, y and yaw, genta_bike's lateral drift) are
  defective: a rounding of 1e-16 moves them by its square root times the size of
  the matrix (genta_bike: to +-1.2e-4, or +-7e-5 i from the exact matrices, next
  to a spectral radius of 40), so they are compared by count (those below
  ``zero_roots``, 1e-4 of the spectral radius) and the others one by one, each to
  1e-10 of the spectral radius or, where larger, to ten times its first-order
  sensitivity to the difference of the two state matrices (``kappa_i ||A_exact -
  A_float||``, with ``kappa_i`` the root's condition number: genta_bike's weave
  root moves by 1.5e-8 for a difference of 1e-15 in the matrices);
* and (:func:`assert_float_equals_exact`) every item's static preload to 1e-9 of
  the largest.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
import sympy as sp
from scipy.optimize import linear_sum_assignment

from symeom.numeric import NumericEquations

MATRICES = ("M", "C", "K", "F", "G", "R", "S", "Fq", "Cq", "Cv", "Ca", "D")


def _float(m: sp.Matrix) -> np.ndarray:
    return np.array(m.evalf(20), dtype=float).reshape(m.shape) if 0 not in m.shape else \
        np.zeros(m.shape)


def _exact_as_numeric(eqs) -> NumericEquations:
    fields = {n: _float(getattr(eqs, n)) for n in MATRICES}
    return NumericEquations(eqs.name, eqs.convention, eqs.coordinates, eqs.speeds, eqs.inputs,
                            eqs.outputs, **fields)


def assert_same(exact, num, relative_to: str = "entry", zero_roots: float = 1e-4) -> None:
    """``relative_to``: "entry" (each matrix's largest entry) or "norm" (its 2-norm, for
    coordinates scaled so badly that one entry is a small part of the matrix);
    ``zero_roots``: roots below this fraction of the spectral radius are compared by count
    (a defective cluster of zeros splits by a root of the rounding)."""
    for key in ("coordinates", "speeds", "inputs", "outputs"):
        assert list(getattr(num, key)) == list(getattr(exact, key)), key
    ref = {n: _float(getattr(exact, n)) for n in MATRICES}
    overall = max(np.abs(m).max() for m in ref.values() if m.size)
    for n in MATRICES:
        a, b = ref[n], getattr(num, n)
        assert a.shape == b.shape, n
        if not a.size:
            continue
        scale = (np.abs(a).max() if relative_to == "entry" else np.linalg.norm(a, 2)) \
            or overall
        err = np.abs(a - b).max() / scale
        assert err <= 1e-12, f"{n}: differs by {err:.2e} of its largest entry"
    Ae = _exact_as_numeric(exact).compile().state_space().A
    Af = num.compile().state_space().A
    assert Ae.shape == Af.shape
    if not Ae.size:
        return
    ea, left, right = scipy.linalg.eig(Ae, left=True, right=True)
    eb = np.linalg.eigvals(Af)
    radius = np.abs(ea).max()
    small_a, small_b = np.abs(ea) < zero_roots * radius, np.abs(eb) < zero_roots * radius
    assert small_a.sum() == small_b.sum(), "number of (near) zero roots"
    # first-order sensitivity of each simple root to the difference of the state matrices
    kappa = np.linalg.norm(left, axis=0) * np.linalg.norm(right, axis=0) / np.abs(
        np.sum(left.conj() * right, axis=0))
    spread = np.linalg.norm(Ae - Af, 2)
    ra, rb, ka = ea[~small_a], eb[~small_b], kappa[~small_a]
    cost = np.abs(ra[:, None] - rb[None, :])
    i, j = linear_sum_assignment(cost)
    tol = np.maximum(1e-10 * radius, 10 * ka[i] * spread)
    worst = np.max(cost[i, j] / tol) if i.size else 0.0
    assert worst <= 1, (f"eigenvalues differ by {cost[i, j].max() / radius:.2e} of the spectral "
                        "radius")


def assert_preloads_equal(exact, num, tol: float = 1e-9) -> None:
    """Every item's preload of the float path equals the exact path's, to ``tol`` of the
    largest preload (``exact`` numeric, or symbolic with ``values`` substituted first)."""
    pe = {k: np.array(v.evalf(20), dtype=float).ravel() for k, v in exact.preloads.items()}
    pn = {k: np.asarray(v, dtype=float).ravel() for k, v in num.preloads.items()}
    assert set(pe) == set(pn)
    big = max((np.abs(v).max() for v in pe.values() if v.size), default=0.0)
    for k, v in pe.items():
        err = np.abs(v - pn[k]).max() / (big or 1.0) if v.size else 0.0
        assert err <= tol, f"{k}: exact {v}, float {pn[k]} ({err:.1e} of the largest preload)"


def assert_float_equals_exact(exact, num, zero_roots: float = 1e-4) -> None:
    """M, C, K, F, G, ... to 1e-12 of each matrix's 2-norm, roots to 1e-10
    (:func:`assert_same`; ``zero_roots`` of the spectral radius: the near-zero roots,
    compared by count), and the preloads of every item to 1e-9 of the largest."""
    assert_same(exact, num, relative_to="norm", zero_roots=zero_roots)
    assert_preloads_equal(exact, num)
