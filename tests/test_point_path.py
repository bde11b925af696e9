"""The single-point state space (symeom.numeric._point) against independent paths.

At one point of plain floats ``state_space`` takes its own road (float kernel, one
buffer, ``P = [[A, B], [C, D]]``).  Its results must equal, to 1e-12 relative:

* the general batched path (the same values as arrays of one point: array kernel,
  batched checks, ``_assemble`` of the blocks);
* SymPy's ``Equations.state_space()`` (M inverted symbolically) evaluated with
  ``subs``/``evalf`` at 30 digits;
* python-control's ``frequency_response`` of the same model's ``ss()`` (which is
  built by the general path) for ``symeom.frequency_response`` of a generated module;

and where the point path cannot decide (a division by zero in floats, a negative
mass, a violated item condition) the errors are those of the general path.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from test_compiled import MODELS, _point, _subs_evalf, assert_close

import symeom
from symeom import Equations
from symeom.errors import InertiaError, NonFiniteError
from symeom.numeric import compile_equations
from symeom.parameters import Parameter

ROOT = Path(__file__).resolve().parent.parent


def lagged_input() -> Equations:
    """One mass (constant ``M = 2``: the cached inverse) on a spring to a first-order lag
    state ``w' = (u - w) / tau`` (``R``, ``Fq``), with an input-rate force ``G`` and an
    acceleration output ``Ca``: every block of the point path's assembly is nonzero."""
    k, c, tau, f, g, d = (sp.Symbol(n, real=True) for n in ("k", "c", "tau", "f", "g", "d"))
    return Equations(
        name="lagged_input", convention="eom", coordinates=["z", "w"], speeds=["z_dot"],
        inputs=["u_in"], outputs=["z", "w_plus_u", "z_acc"],
        M=sp.Matrix([[2]]), C=sp.Matrix([[c]]), K=sp.Matrix([[k, -k / 2]]),
        F=sp.Matrix([[f]]), G=sp.Matrix([[g]]),
        R=sp.Matrix([[0, 0], [0, -1 / tau]]), S=sp.Matrix([[1], [0]]),
        Fq=sp.Matrix([[0], [1 / tau]]),
        Cq=sp.Matrix([[1, 0], [0, 1], [0, 0]]), Cv=sp.Matrix([[0], [0], [0]]),
        Ca=sp.Matrix([[0], [0], [1]]), D=sp.Matrix([[0], [d], [0]]),
        parameters=[Parameter("k", 300.0, "N/m"), Parameter("c", 7.0, "N*s/m"),
                    Parameter("tau", 0.2, "s"), Parameter("f", 50.0, "N"),
                    Parameter("g", 3.0, "N*s"), Parameter("d", 0.5, "1")],
    )


def _batched(num, values: dict[str, float]):
    """The general path: the same values as arrays of one point, then that point."""
    return [m[0] for m in num.state_space(**{k: np.array([v]) for k, v in values.items()})]


@pytest.mark.parametrize("build", [*MODELS, lagged_input], ids=lambda f: f.__name__)
def test_point_path_equals_batched_and_symbolic(build):
    eqs = build()
    num = compile_equations(eqs)
    values = _point(eqs, 1.0, seed=5)
    assert num._state_space_at(num._point_values(values)) is not None  # the point path
    point = num.state_space(**values)
    ref = eqs.state_space()
    for p, b, r in zip(point, _batched(num, values), ref, strict=True):
        assert p.shape == b.shape
        assert_close(p, b)
        assert_close(p, _subs_evalf(r, eqs, values))
    # a subsystem: its rows and columns of the full result
    ny, nu = len(num.outputs), len(num.inputs)
    sub = num.subsystem([nu - 1], [ny - 1, 0]).state_space(**values)
    A, B, C, D = point
    for s, full in zip(sub, (A, B[:, [nu - 1]], C[[ny - 1, 0]], D[[ny - 1, 0]][:, [nu - 1]]),
                       strict=True):
        assert_close(s, full)


def test_generated_module_frequency_response_equals_control():
    """A generated module (its own copy of the runtime) at u = 50 m/s: the point path
    equals the batched path, and the frequency response python-control's."""
    import control

    spec = importlib.util.spec_from_file_location("gen_hcw", ROOT / "codegen" / "half_car_wings.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert mod._MODEL._state_space_at(mod._MODEL._point_values({"u": 50.0})) is not None
    for p, b in zip(mod.state_space(u=50.0), _batched(mod, {"u": 50.0}), strict=True):
        assert_close(p, b)
    omega = 2 * np.pi * np.logspace(-1, 2, 60)
    got = symeom.frequency_response(mod._MODEL, omega, u=50.0).response
    ref = np.asarray(control.frequency_response(mod.ss(u=50.0), omega).complex)
    assert got.shape == ref.shape == (6, 2, 60)
    scale = np.abs(ref).max(axis=-1, keepdims=True)  # per output/input pair
    assert (np.abs(got - ref) <= 1e-12 * scale).all()


def test_model_without_point_kernel():
    """The float path's models have no point kernel: the point path reads their arrays."""
    from symeom.models.half_car_wings import half_car_wings

    num = symeom.derive_numeric(half_car_wings(preset="C", symbolic=(), u=50.0)).compile()
    assert num._point_kernel is None
    assert num._state_space_at(num._point_values({})) is not None
    mats = num.matrices()
    ref = num._state_space(mats, [])
    for p, r in zip(num.state_space(), ref, strict=True):
        assert_close(p, r)


def test_point_errors_are_the_general_paths():
    """Where floats cannot decide, the general path names the problem."""
    from test_compiled import yaw_plane

    num = compile_equations(yaw_plane())  # 1/u in the matrices
    with pytest.raises(NonFiniteError, match="not finite"):
        num.state_space(u=0.0)
    quarter = compile_equations(MODELS[0]())
    with pytest.raises(InertiaError, match="not positive semi-definite"):
        quarter.state_space(ms=-400.0)
