"""The float path (:func:`symeom.derive_numeric`) against the exact path, preloads included."""

from __future__ import annotations

import numpy as np
from test_numeric_path import assert_same


def assert_preloads_equal(exact, num, tol: float = 1e-9) -> None:
    """Every item's preload of the float path equals the exact path's, to ``tol`` of the
    largest preload (``exact`` numeric, or symbolic with ``values`` substituted first)."""
    pe = {k: np.array(v.evalf(20), dtype=float).ravel() for k, v in exact.preloads.items()}
    pn = {k: np.asarray(v, dtype=float).ravel() for k, v in num.preloads.items()}
    assert set(pe) == set(pn)
    big = max(np.abs(v).max() for v in pe.values() if v.size)
    for k, v in pe.items():
        err = np.abs(v - pn[k]).max() / big if v.size else 0.0
        assert err <= tol, f"{k}: exact {v}, float {pn[k]} ({err:.1e} of the largest preload)"


def assert_float_equals_exact(exact, num, zero_roots: float = 1e-4) -> None:
    """M, C, K, F, G, ... to 1e-12 of each matrix's 2-norm, roots to 1e-10
    (``assert_same``; ``zero_roots`` of the spectral radius: the near-zero roots, compared
    by count), and the preloads of every item to 1e-9 of the largest."""
    assert_same(exact, num, relative_to="norm", zero_roots=zero_roots)
    assert_preloads_equal(exact, num)
