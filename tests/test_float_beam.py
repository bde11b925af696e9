"""The float path's own beam rows and matrices against the exact path and a hand result.

:class:`symeom.Beam` has its float twin in :mod:`symeom.numeric.floatpath.contributions`
(the rows, EoM's bending stiffness and lumped mass in NumPy); these cases check it
against :meth:`Beam.contributions` in SymPy, and a cantilever against beam theory.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from float_checks import assert_float_equals_exact

from symeom import (
    Beam,
    Body,
    GeometryError,
    ModelError,
    RigidPoint,
    System,
    derive,
    derive_numeric,
    weight,
)


def _cantilever(m: float, ei: float, length: float) -> System:
    """A point mass at the tip of a beam clamped to ground, free to move along y and turn
    about z only (the rest held by a planar guide)."""
    s = System("cantilever")
    s.add(Body("tip", mass=m, location=(length, 0, 0)))
    s.add(RigidPoint("guide", ("tip", "ground"), (length, 0, 0), forces=2, moments=0,
                     axis=(0, 1, 0)))  # x and z held
    s.add(RigidPoint("plane", ("tip", "ground"), (length, 0, 0), forces=0, moments=2,
                     axis=(0, 0, 1)))  # roll and pitch held
    s.add(Beam("beam", ("tip", "ground"), ((length, 0, 0), (0, 0, 0)), stiffness=(ei, ei),
               perp=(0, 0, 1)))
    return s


def test_cantilever_tip_frequency():
    """Euler-Bernoulli cantilever with a tip mass and a massless, inertia-free tip rotation:
    the tip stiffness ``EI/L^3 [[12, -6L], [-6L, 4L^2]]`` condensed over the rotation is
    ``3 EI / L^3``, so the roots are ``+-j sqrt(3 EI / (m L^3))``."""
    m, ei, length = 2.5, 40.0, 0.8
    w = np.sqrt(3 * ei / (m * length**3))
    for derive_with in (derive, derive_numeric):
        roots = np.sort_complex(derive_with(_cantilever(m, ei, length)).compile().eigenvalues())
        assert np.allclose(np.abs(roots.imag), w, rtol=1e-12)
        assert np.allclose(roots.real, 0.0, atol=1e-9 * w)


@pytest.mark.parametrize("convention", ["consistent", "eom"])
def test_oblique_beam_with_mass_equals_exact(convention):
    """Two bodies on an oblique beam with mass per length, unequal bending stiffnesses, a
    perp not normal to the beam and a moving frame, hung from ground by a second beam:
    the float path's matrices and roots equal the exact path's."""
    s = System("beams")
    s.add(Body("a", mass=3.0, inertia=(0.2, 0.3, 0.25), products=(0.01, 0.0, -0.02),
               location=(0.1, 0.2, 0.9), velocity=(4.0, 0, 0)))
    s.add(Body("b", mass=1.2, inertia=(0.05, 0.07, 0.06), location=(0.7, -0.3, 1.4),
               velocity=(4.0, 0, 0)))
    s.add(Beam("ab", ("a", "b"), ((0.15, 0.1, 1.0), (0.6, -0.25, 1.3)),
               stiffness=(800.0, 1500.0), perp=(0.3, 1.0, 0.2), mass_per_length=0.7))
    s.add(Beam("ground a", ("ground", "a"), ((0, 0, 0), (0.1, 0.2, 0.9)),
               stiffness=(2.0e4, 3.0e4), perp=(1, 0, 0), mass_per_length=1.5))
    s.add(Beam("ground b", ("b", "ground"), ((0.7, -0.3, 1.4), (0.9, -0.5, 0)),
               stiffness=(1.0e4, 1.0e4), perp=(0, 1, 0)))
    s.add(weight(s.items[0]))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        exact, num = derive(s, convention=convention), derive_numeric(s, convention=convention)
    assert_float_equals_exact(exact, num)


@pytest.mark.parametrize(("kw", "kind"), [
    (dict(locations=((0, 0, 1), (0, 0, 1)), perp=(1, 0, 0)), GeometryError),
    (dict(locations=((0, 0, 1), (0, 0, 0)), perp=(0, 0, 2)), GeometryError),
    (dict(locations=((0, 0, 1), (0, 0, 0)), perp=(1, 0, 0), bodies=("a", "a")), ModelError),
    (dict(locations=((0, 0, 1), (0, 0, 0)), perp=(1, 0, 0), bodies=("a", "nobody")),
     ModelError),
])
def test_bad_beam_same_error(kw, kind):
    """A zero-length beam, a perp along the beam, a beam from a body to itself and one to an
    unknown body: the float path raises the exact path's error, word for word."""
    errors = []
    for derive_with in (derive, derive_numeric):
        s = System("bad")
        s.add(Body("a", mass=1.0, inertia=(1, 1, 1), location=(0, 0, 1)))
        args = dict(bodies=("a", "ground"), stiffness=(1.0, 1.0)) | kw
        s.add(Beam("beam", **args))
        with pytest.raises(kind) as info:
            derive_with(s)
        errors.append(str(info.value))
    assert errors[0] == errors[1]
