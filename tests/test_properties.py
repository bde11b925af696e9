"""Property tests: random spring-mass-damper chains and trees against hand assembly.

Every body is a block on a vertical slider (``RigidPoint`` forces=2, moments=3, axis z)
at height ``depth`` (1 for a body hanging from the ground).  Body ``i`` hangs from its
parent (a lower-numbered body, or the ground) by a vertical spring-damper ``(k_i, c_i)``;
some bodies also have a vertical spring ``kg_i`` to the ground above them (which makes
the statics indeterminate).  Optionally every body has its weight ``m_i g``.

The expected matrices, assembled by hand in this file: ``M = diag(m)``; each spring or
damper of value ``v`` between bodies ``a`` and ``b`` adds ``v`` to ``[a, a]`` and
``[b, b]`` and ``-v`` to ``[a, b]`` and ``[b, a]`` (to ground: ``[a, a]`` only).  Gravity
changes nothing: the springs are vertical, so their preload (tension along the line)
gives only a transverse geometric stiffness, which the sliders take.  The eigenvalues of
``[[0, I], [-M^-1 K, -M^-1 C]]`` from NumPy on these hand matrices are the reference for
symeom's compiled model.

Profiles: ``HYPOTHESIS_PROFILE=ci`` (default: four examples per test, derandomized, up
to 10 bodies, 6 with gravity, 3 fully symbolic: a few seconds of CPU) or
``HYPOTHESIS_PROFILE=thorough`` (300 examples per test, 1-15 bodies, 6 fully symbolic).
Failures that hypothesis shrinks are kept below as ``@example`` regression cases.
"""

from __future__ import annotations

import os

import numpy as np
import sympy as sp
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from scipy.optimize import linear_sum_assignment

import symeom
from symeom import Body, RigidPoint, Spring, System, weight

settings.register_profile(
    "ci", max_examples=4, deadline=None, derandomize=True, database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "thorough", max_examples=300, deadline=None, database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
PROFILE = os.environ.get("HYPOTHESIS_PROFILE", "ci")
settings.load_profile(PROFILE)
THOROUGH = PROFILE == "thorough"

#: Largest numbers of bodies drawn: numeric without / with gravity, and fully symbolic.
MAX_BODIES = 15 if THOROUGH else 10
MAX_BODIES_GRAVITY = 15 if THOROUGH else 6
MAX_BODIES_SYMBOLIC = 6 if THOROUGH else 3
G = 9.81


# ------------------------------------------------------------------------ the models
def build(parents, m, k, c, kg, g) -> System:
    """The tree of the module docstring (values numbers or SymPy symbols; kg 0: none)."""
    depth: list[int] = []
    for p in parents:
        depth.append(1 if p < 0 else depth[p] + 1)
    s = System("tree")
    bodies = []
    for i, d in enumerate(depth):
        loc = (0, 0, d)
        b = s.add(Body(f"b{i}", mass=m[i], location=loc))
        bodies.append(b)
        s.add(RigidPoint(f"slider {i}", (b, "ground"), loc, forces=2, moments=3, axis=(0, 0, 1)))
        if g != 0:
            s.add(weight(b, g))
    for i, p in enumerate(parents):
        top, other = ((0, 0, 0), "ground") if p < 0 else ((0, 0, depth[p]), bodies[p])
        s.add(Spring(f"spring {i}", (bodies[i], other), ((0, 0, depth[i]), top),
                     stiffness=k[i], damping=c[i]))
        if kg[i] != 0:
            s.add(Spring(f"ground spring {i}", (bodies[i], "ground"),
                         ((0, 0, depth[i]), (0, 0, depth[i] + sp.Rational(1, 2))), kg[i]))
    return s


def hand_matrices(parents, m, k, c, kg):
    """M, C, K assembled by hand (module docstring)."""
    n = len(parents)
    M, C, K = np.diag(np.asarray(m, float)), np.zeros((n, n)), np.zeros((n, n))
    for i, p in enumerate(parents):
        for X, v in ((K, k[i]), (C, c[i])):
            X[i, i] += v
            if p >= 0:
                X[p, p] += v
                X[i, p] -= v
                X[p, i] -= v
        K[i, i] += kg[i]
    return M, C, K


def _order(eqs) -> list[int]:
    """Body index of each coordinate ``b<i>_z`` of the derived equations."""
    assert all(q.endswith("_z") for q in eqs.coordinates)
    return [int(q[1:-2]) for q in eqs.coordinates]


def _as_float(m) -> np.ndarray:
    return np.array(m.evalf(), dtype=float).reshape(m.shape)


def assert_same_eigenvalues(actual, expected, rtol=1e-9):
    """Equal as sets, to ``rtol`` times the spectral radius (matched by assignment)."""
    actual, expected = np.asarray(actual, complex), np.asarray(expected, complex)
    assert actual.shape == expected.shape
    cost = np.abs(actual[:, None] - expected[None, :])
    r, c = linear_sum_assignment(cost)
    scale = max(np.abs(expected).max(), np.finfo(float).tiny)
    assert cost[r, c].max() <= rtol * scale, (actual, expected)


# ------------------------------------------------------------------------ strategies
def _magnitude(lo: float, hi: float):
    """Positive numbers log-uniform over decades ``10**lo .. 10**hi`` (shrinking to 1)."""
    return st.floats(min_value=lo, max_value=hi, allow_nan=False).map(lambda e: 10.0**e)


@st.composite
def trees(draw, max_bodies: int, masses=(-3.0, 3.0)):
    n = draw(st.integers(1, max_bodies))
    if draw(st.booleans()):
        parents = [i - 1 for i in range(n)]  # a chain
    else:
        parents = [draw(st.integers(-1, i - 1)) for i in range(n)]
    m = [draw(_magnitude(*masses)) for _ in range(n)]
    k = [draw(_magnitude(-1.0, 7.0)) for _ in range(n)]
    c = [draw(st.one_of(st.just(0.0), _magnitude(-2.0, 4.0))) for _ in range(n)]
    kg = [draw(st.one_of(st.just(0.0), _magnitude(-1.0, 7.0))) for _ in range(n)]
    return parents, m, k, c, kg


def check_numeric(parents, m, k, c, kg, g):
    eqs = symeom.derive(build(parents, m, k, c, kg, g))
    order = _order(eqs)
    M, C, K = hand_matrices(parents, m, k, c, kg)
    M, C, K = (X[np.ix_(order, order)] for X in (M, C, K))
    for got, want in ((eqs.M, M), (eqs.C, C), (eqs.K, K)):
        np.testing.assert_allclose(_as_float(got), want, rtol=1e-12,
                                   atol=1e-12 * np.abs(want).max())
    n = len(parents)
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    assert_same_eigenvalues(eqs.compile().eigenvalues(), np.linalg.eigvals(A))


# --------------------------------------------------------------------------- numeric
@given(trees(MAX_BODIES))
@example(([-1], [1.0], [4.0], [0.0], [0.0]))
def test_numeric_trees_without_gravity(tree):
    check_numeric(*tree, g=0)


@given(trees(MAX_BODIES_GRAVITY))
# issue 12: two blocks, springs lower-ground, between and upper-ground, k = 1e4 and 1e6
# N/m (statically indeterminate); reported refused with StaticEquilibriumError
@example(([-1, 0], [1.0, 1.0], [1e4, 1e4], [0.0, 0.0], [0.0, 1e4]))
@example(([-1, 0], [1.0, 1.0], [1e6, 1e6], [0.0, 0.0], [0.0, 1e6]))
def test_numeric_trees_with_gravity(tree):
    check_numeric(*tree, g=G)


@given(trees(4, masses=(-12.0, 3.0)))
@example(([-1], [1e-10], [1.0], [0.0], [0.0]))
def test_numeric_trees_with_tiny_masses(tree):
    check_numeric(*tree, g=0)


# -------------------------------------------------------------------------- symbolic
def _symbols(parents, kg):
    P = lambda name: sp.Symbol(name, positive=True)  # noqa: E731
    n = len(parents)
    return ([P(f"m{i}") for i in range(n)], [P(f"k{i}") for i in range(n)],
            [P(f"c{i}") for i in range(n)], [P(f"kg{i}") if kg[i] else 0 for i in range(n)])


@given(trees(MAX_BODIES_SYMBOLIC), st.booleans())
@example(([-1, 0], [1.0, 2.0], [3.0, 5.0], [0.5, 0.0], [0.0, 7.0]), True)
def test_symbolic_derivation_substituted_equals_numeric(tree, gravity):
    parents, m, k, c, kg = tree
    g = G if gravity else 0
    ms, ks, cs, kgs = _symbols(parents, kg)
    sym = symeom.derive(build(parents, ms, ks, cs, kgs, sp.Symbol("g", positive=True)
                              if gravity else 0))
    num = symeom.derive(build(parents, m, k, c, kg, g))
    assert sym.coordinates == num.coordinates
    values = dict(zip(ms + ks + cs, m + k + c, strict=True))
    values.update({s: v for s, v in zip(kgs, kg, strict=True) if s != 0})
    values[sp.Symbol("g", positive=True)] = G
    for name in ("M", "C", "K"):
        got = _as_float(getattr(sym, name).xreplace(values))
        want = _as_float(getattr(num, name))
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12 * np.abs(want).max())


def test_all_symbolic_chain_with_gravity():
    """An all-symbolic 6-body chain with gravity and ground springs on every other body
    (statically indeterminate).  Its cost is a benchmark (benchmarks/bench_scaling.py,
    the spring trees), not a timed test: this checks the result, the last body's K
    entry k5 + kg5 by hand (its two springs in parallel)."""
    parents, kg = [-1, 0, 1, 2, 3, 4], [0, 1, 0, 1, 0, 1]
    ms, ks, cs, kgs = _symbols(parents, kg)
    eqs = symeom.derive(build(parents, ms, ks, cs, kgs, sp.Symbol("g", positive=True)))
    last = _order(eqs).index(5)
    assert eqs.K[last, last] == ks[5] + kgs[5]
