"""One rule for the structural zero roots, wherever they are set apart.

A hand-made state matrix with both hazards: a Jordan block of structural zeros (a
lateral position ``y`` fed by a heading ``psi``, itself fed by a yaw rate) and a soft
physical mode whose singular value is ``3e-11`` of the largest once balanced (a stiff
model's first bending mode, commit 3b17979): the rank test of ``1e-11 n ||A||`` that the
analysis used before took it for two more zeros (4, not 2).  States ``(y, psi, x1, x2, x3)``::

    y'  = u psi + x1          psi' = x1
    x1' = x2                  x2'  = -k x1 + force
    x3' = -w x3

with ``k = 1e-9`` and ``w = 1e6`` (``x3``'s diagonal survives balancing).  By hand the
roots are ``0, 0`` (a Jordan block: ``psi`` feeds ``y``), ``+-i sqrt(k)`` and ``-w``; the
output ``x1`` does not see ``y`` or ``psi`` and has the steady state
``x1 = force / k``; the output ``y`` integrates ``x1`` and has no finite gain.
"""

from __future__ import annotations

import numpy as np
import pytest

from symeom.analysis.deflation import (
    nonzero_modes,
    nonzero_roots,
    steady_state_gain,
    structural_zero_count,
)
from symeom.analysis.stability import structural_zero_roots
from symeom.errors import ModelError
from symeom.numeric.eigen import _eigvals_deflated

K, W, U = 1e-9, 1e6, 5.0
A = np.array([[0, U, 1.0, 0, 0], [0, 0, 1.0, 0, 0], [0, 0, 0, 1.0, 0], [0, 0, -K, 0, 0],
              [0, 0, 0, 0, -W]])
B = np.array([[0.0], [0], [0], [1], [0]])
HAND = np.array([1j * np.sqrt(K), -1j * np.sqrt(K), -W])


def test_every_path_counts_the_same_two_zeros_and_keeps_the_soft_mode():
    assert structural_zero_count(A) == 2
    assert int(structural_zero_roots(A)) == 2
    assert int(structural_zero_roots(np.stack([A, A]))[1]) == 2
    compiled = _eigvals_deflated(A)  # what compiled models' eigenvalues() return
    assert np.sum(compiled == 0) == 2
    rest = np.sort_complex(compiled[compiled != 0])
    np.testing.assert_allclose(rest, np.sort_complex(HAND), rtol=1e-9)
    np.testing.assert_allclose(np.sort_complex(nonzero_roots(A)), np.sort_complex(HAND),
                               rtol=1e-9)
    s, V, z = nonzero_modes(A)
    assert z == 2
    np.testing.assert_allclose(A @ V, V * s, atol=1e-9 * np.abs(A).max())


def test_gain_of_an_output_the_zeros_do_not_reach():
    import control

    sys = control.ss(A, B, [[0, 0, 1.0, 0, 0]], [[0.0]])
    np.testing.assert_allclose(steady_state_gain(sys), [[1 / K]], rtol=1e-9)
    with pytest.raises(ModelError, match="infinite"):
        steady_state_gain(control.ss(A, B, [[1.0, 0, 0, 0, 0]], [[0.0]]))
