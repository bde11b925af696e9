"""The float path against the exact path on every installed model (issue 22's target).

Every model of :func:`symeom.catalog.model_names` is built with numbers
(``symbolic=()``, its defaults) and derived by both paths, in its own convention
(``eom`` for EoM's examples, ``consistent`` for the others) and, where a body
moves (a nominal velocity or spin), in the other one too; the comparison is
``float_checks.assert_same``: names and order of the coordinates, speeds, inputs
and outputs, ``M, C, K, F, G, R, S, Cq, Cv, Ca, D`` to 1e-12 of each matrix's
2-norm, the roots to 1e-10 of the spectral radius (or ten times their first-order
sensitivity), defective zero clusters by count; and once per model (the statics do
not depend on the convention) every item's preload to 1e-9 of the largest
(``float_checks.assert_preloads_equal``) against the exact statics.  The named
presets of a model are compared too.

Pairs another test already compares are listed in :data:`COVERED` with that test
(checked to exist), so that no derivation runs twice.  The float path refuses no
model: inputs on first-order massless coordinates (``Fq``) and massless coordinates
damped in some directions only are reduced as in the exact path
(``symeom/numeric/floatpath/massless.py``).
"""

from __future__ import annotations

import importlib
import warnings
from types import SimpleNamespace

import pytest
from float_checks import assert_preloads_equal, assert_same

import symeom
from symeom import catalog
from symeom.models.eom_examples import EXAMPLES
from symeom.numeric import derive_numeric
from symeom.symbolic.preload import item_preloads, statics_of

CONVENTIONS = ("consistent", "eom")

_EXAMPLES_TEST = "test_numeric_path::test_examples_float_path_equals_exact_path"
_MOVING_TEST = "test_numeric_path::test_moving_examples_in_the_consistent_convention"
_SAMPLES_TEST = "test_numeric_path::test_samples_float_path_equals_exact_path"

#: (model, convention) -> the test that already compares the two paths there.
COVERED: dict[tuple[str, str], str] = {
    **{(f"eom_examples.{n}", "eom"): _EXAMPLES_TEST for n in EXAMPLES},
    **{(f"eom_examples.{n}", "consistent"): _MOVING_TEST
       for n in ("truck_trailer", "bicycle_rider", "disk", "wing")},
    **{(n, "consistent"): _SAMPLES_TEST
       for n in ("quarter_car", "bounce_pitch", "half_car", "yaw_plane", "shimmy", "smd",
                 "smd_wing", "half_car_wings", "bicycle")},
    ("eom_samples.full_car_a_arm", "consistent"):
        "test_eom_samples_full_car_a_arm::test_float_path_equals_exact_path",
    ("eom_samples.full_car_a_arm_diff", "consistent"):  # with a spin sensor per wheel
        "test_eom_samples_full_car_a_arm_diff::test_float_path_equals_exact_path",
    ("eom_samples.full_car_steering", "consistent"):  # in its chosen coordinates
        "test_eom_samples_full_car_steering::test_float_path_equals_exact_path",
}

#: Near-zero roots compared by count below this fraction of the spectral radius
#: (default 1e-4).  The diff car's free x and its y with the heading (two Jordan
#: chains): a four-fold defective zero that doubles split to 0.0055 1/s (8e-5 of the
#: radius 70 1/s, too near 1e-4; the next root is at 5.9 1/s), see
#: ``test_eom_samples_full_car_a_arm_diff.py``.
ZERO_ROOTS = {"eom_samples.full_car_a_arm_diff": 1e-3}

#: Exact derivations of more than a second (the large cars, chain and pyramid).
SLOW = {"eom_samples.full_car_a_arm", "eom_samples.full_car_a_arm_diff",
        "eom_samples.full_car_a_arm_pushrod", "eom_samples.full_car_steering",
        "eom_samples.hanging_chain", "eom_samples.pyramid", "eom_samples.planar_loops"}


def _own_convention(name: str) -> str:
    return "eom" if name.startswith("eom_examples.") else "consistent"


def moves(system) -> bool:
    """Whether a body has a nominal velocity or spin (the conventions differ only then)."""
    return any(any(v != 0 for v in b.velocity) or any(w != 0 for w in b.angular_velocity)
               for b in system.bodies)


def conventions_of(name: str, system) -> tuple[str, ...]:
    own = _own_convention(name)
    return (own, *(c for c in CONVENTIONS if c != own)) if moves(system) else (own,)


def _quiet(fn, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", symeom.ModelWarning)
        return fn(*args, **kwargs)


def _assert_test_exists(reference: str) -> None:
    module, _, test = reference.partition("::")
    assert callable(getattr(importlib.import_module(module), test, None)), reference


def check_pair(name: str, system, convention: str) -> None:
    """The two paths on one model in one convention."""
    exact = _quiet(symeom.derive, system, convention=convention)
    num = _quiet(derive_numeric, system, convention=convention)
    assert_same(exact, num, relative_to="norm", zero_roots=ZERO_ROOTS.get(name, 1e-4))


def _params(names):
    return [pytest.param(n, marks=pytest.mark.slow) if n in SLOW else n for n in names]


@pytest.mark.parametrize("name", _params(catalog.model_names()))
def test_float_path_equals_exact_path(name):
    system = catalog.build(name, symbolic=())
    for convention in conventions_of(name, system):
        if (name, convention) in COVERED:
            _assert_test_exists(COVERED[name, convention])
            continue
        check_pair(name, system, convention)


#: Models whose preloads another test compares (``float_checks.assert_float_equals_exact``).
PRELOADS_COVERED = {"eom_samples.full_car_a_arm", "eom_samples.full_car_a_arm_diff",
                    "eom_samples.full_car_steering"}


@pytest.mark.parametrize("name", _params(
    n for n in catalog.model_names() if n not in PRELOADS_COVERED))
def test_preloads_equal(name):
    """Every item's static preload, float path against the exact statics
    (``symeom.symbolic.preload``), once per model: the static problem does not depend on
    the convention."""
    system = catalog.build(name, symbolic=())
    num = _quiet(derive_numeric, system, convention=_own_convention(name))
    exact = SimpleNamespace(preloads=item_preloads(_quiet(statics_of, system)))
    assert_preloads_equal(exact, num)


PRESET_CASES = [(n, p) for n in catalog.model_names() for p in catalog.presets(n)]


@pytest.mark.parametrize("name, preset", PRESET_CASES)
def test_presets(name, preset):
    """A model's named parameter sets, in its own convention."""
    system = catalog.build(name, symbolic=(), **catalog.presets(name)[preset])
    check_pair(name, system, _own_convention(name))


def test_the_lists_name_installed_models():
    names = set(catalog.model_names())
    assert {n for n, _ in COVERED} <= names
    assert set(ZERO_ROOTS) | SLOW | PRELOADS_COVERED <= names
    assert len(PRESET_CASES) >= 11  # half_car_wings A-J, truck_trailer_fin's snaking
