"""EoM_samples' pyramid of blocks on strings: the independent linearizer.

``lagrange_reference.Reference`` writes every string as a length constraint
between material points (finite rotations), finds the tensions from the static
equilibrium with the weights and reduces to the null space of the constraints;
one row (a block on four strings, two pairs at 45 degrees: a V) and two rows
(3 blocks, 12 strings) are compared root for root.
"""

from __future__ import annotations

import numpy as np
import pytest
from eom_checks import assert_same_roots, assert_symbolic_equals_numeric, roots_of
from lagrange_reference import Reference, state_roots

import symeom
from symeom.models.eom_samples import pyramid as sample


def reference(rows, m=1.0, I=0.1, g=9.81):
    n = rows * (rows + 1) // 2
    r = Reference(n)
    centre = {}
    for i in range(1, rows + 1):
        for j in range(1, i + 1):
            c = np.array([0.3 * (i + j) - 1.8, 0, 0.3 * (j - i) - 0.3])
            centre[(i, j)] = c
            r.body(f"b{i}{j}", m, (I, I, I), c)
            r.weight(f"b{i}{j}", g)
    for (i, j), c in centre.items():
        for dx, dy, up in ((-1, 1, (i - 1, j)), (-1, -1, (i - 1, j)), (1, 1, (i, j + 1)),
                           (1, -1, (i, j + 1))):
            other = "ground" if i == j else f"b{up[0]}{up[1]}"
            lo = c + [dx * 0.1, dy * 0.1 - c[1], 0.1]
            hi = c + [dx * 0.2, dy * 0.1 - c[1], 0.2]
            r.link(f"b{i}{j}", lo, other, hi)
    return r.linearize()


@pytest.mark.parametrize("rows", [1, 2])
def test_roots_equal_the_reference(rows):
    ref = reference(rows)
    eqs = symeom.derive(sample.pyramid(rows=rows))
    assert_same_roots(roots_of(eqs), state_roots(ref["M"], ref["C"], ref["K"]), rtol=1e-7)


def test_symbolic_equals_numeric():
    assert_symbolic_equals_numeric(symeom.derive(sample.pyramid(symbolic="all", rows=2)),
                                   symeom.derive(sample.pyramid(rows=2)))


def test_float_path_equals_the_reference_in_y_and_pitch():
    """The float path on four rows (10 blocks, 40 strings) against the independent
    linearizer, root for root, in the exact path's coordinates.

    By hand, a block on two V's of strings at 45 degrees in the x-z plane, the pairs at
    y = +-0.1: a string along ``d = (s, 0, 1)/sqrt 2`` (``s = -1`` up to the left, ``+1``
    to the right) fixes ``d . (t + theta x r)`` of its end ``r = (0, e, 0)``
    (``e = +-0.1``), ``theta x r = e (-yaw, 0, roll)``: ``s x + z + e (roll - s yaw)``.
    The two ``e`` give ``s x + z = 0`` and ``roll = s yaw``, the two ``s``: x, z, roll and
    yaw held to first order (relative to the blocks above), y and pitch free.
    The strings' lines pass through the centres (no pitch arm): in floats, the arms
    ``d_x r_z - d_z r_x`` once left 1e-16, which the rank decisions took for a column
    (x and z chosen in place of pitch, and damped roots at 0.33 1/s of an undamped
    pyramid)."""
    rows = 4
    ref = reference(rows)
    num = symeom.derive_numeric(sample.pyramid(rows=rows))
    assert num.coordinates == [f"block_{i}{j}_{c}" for i in range(1, rows + 1)
                               for j in range(1, i + 1) for c in ("y", "pitch")]
    assert_same_roots(num.compile().eigenvalues(), state_roots(ref["M"], ref["C"], ref["K"]),
                      rtol=1e-7)
