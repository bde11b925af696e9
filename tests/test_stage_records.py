"""One parameter record and one state-space record across the stages (issue 23).

The quarter car (``models/quarter_car.py``): its ``PARAMETERS`` are the declared source
of the parameter records, and its state matrix is derived by hand.  With states
``x = [zs, zu, zs', zu']`` (sprung and unsprung heights, the road ``r`` the input)::

    ms zs'' = -ks (zs - zu) - cs (zs' - zu')
    mu zu'' =  ks (zs - zu) + cs (zs' - zu') - kt (zu - r)

so the lower rows of ``A`` are ``[-ks/ms, ks/ms, -cs/ms, cs/ms]`` and
``[ks/mu, -(ks + kt)/mu, cs/mu, -cs/mu]``, and ``B = [0, 0, 0, kt/mu]``.
"""

from __future__ import annotations

import pickle
import types

import control
import numpy as np
import pytest
import sympy as sp

import symeom
from symeom import LabelledStateSpace, Parameter, ParameterError, StateSpaceLike, catalog
from symeom.analysis import _testing as fakes
from symeom.analysis._core import as_linear_system
from symeom.models import quarter_car as qc_module
from symeom.numeric import module_source


@pytest.fixture(scope="module")
def quarter_car():
    eqs = symeom.derive(qc_module.quarter_car(symbolic="all"))
    return eqs, eqs.compile()


@pytest.fixture(scope="module")
def generated(quarter_car):
    eqs, _ = quarter_car
    module = types.ModuleType("quarter_car_generated")
    exec(compile(module_source(eqs), "<quarter_car_generated>", "exec"), module.__dict__)
    return module


def _fields(p):
    return (p.name, p.default, p.unit, p.description)


def test_one_parameter_record_in_every_stage(quarter_car, generated):
    """The model file's records reach the catalog, the equations, the compiled model and
    the generated module's rows unchanged, as the one class ``symeom.Parameter``."""
    eqs, num = quarter_car
    declared = qc_module.PARAMETERS
    stages = {
        "catalog": catalog.model_parameters("quarter_car"),
        "describe_model": catalog.describe_model("quarter_car").parameters,
        "equations": eqs.parameters,
        "compiled": num.parameters,
        "generated module": [Parameter(*row) for row in generated.PARAMETERS],
    }
    for stage, records in stages.items():
        by_name = {p.name: p for p in records}
        for p in declared:
            if stage in ("compiled", "generated module") and p.name not in by_name:
                continue  # g only sets preloads: a compiled model accepts it as unused
            assert type(by_name[p.name]) is Parameter, stage
            assert _fields(by_name[p.name]) == _fields(p), stage
    assert {p.name for p in num.parameters} >= {"ms", "mu", "ks", "cs", "kt"}
    assert fakes.Parameter is Parameter  # the analysis fakes use the same record
    # the symbol of a record is the one the equations hold
    assert {p.symbol for p in eqs.parameters if p.name != "g"} <= eqs.free_symbols | {
        sp.Symbol("g", real=True)}


def _hand_A_B(ms, mu, ks, cs, kt):
    A = np.array([[0, 0, 1, 0], [0, 0, 0, 1],
                  [-ks / ms, ks / ms, -cs / ms, cs / ms],
                  [ks / mu, -(ks + kt) / mu, cs / mu, -cs / mu]])
    B = np.array([[0.0], [0.0], [0.0], [kt / mu]])
    return A, B


def test_one_state_space_record_in_every_stage(quarter_car, generated):
    eqs, num = quarter_car
    values = {p.name: p.default for p in qc_module.PARAMETERS}
    A_hand, B_hand = _hand_A_B(*(values[n] for n in ("ms", "mu", "ks", "cs", "kt")))
    labels = (tuple(eqs.states), tuple(eqs.inputs), tuple(eqs.outputs))
    assert labels[0] == ("sprung_z", "unsprung_z", "sprung_z_dot", "unsprung_z_dot")

    symbolic = eqs.state_space()
    compiled = num.state_space()
    lin = as_linear_system(num)
    for record in (symbolic, compiled, lin):
        assert isinstance(record, StateSpaceLike)
        assert (tuple(record.states), tuple(record.inputs), tuple(record.outputs)) == labels
    for record in (symbolic, compiled):
        assert isinstance(record, LabelledStateSpace)
        A, B, C, D = record  # still unpacks as the 4-tuple
        assert A is record.A and D is record[3] and len(record) == 4
    at = {sp.Symbol(n, real=True): sp.Rational(str(v)) for n, v in values.items()}
    A_sym = np.array(symbolic.A.subs(at).tolist(), dtype=float)
    np.testing.assert_allclose(A_sym, A_hand, rtol=1e-14, atol=1e-12)
    np.testing.assert_allclose(compiled.A, A_hand, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(compiled.B, B_hand, rtol=1e-12)

    # to python-control, with the labels, from every stage
    for record in (compiled, lin, LabelledStateSpace.of_model(generated,
                                                              generated.state_space())):
        sys = record.to_control()
        assert isinstance(sys, control.StateSpace)
        assert (tuple(sys.state_labels), tuple(sys.input_labels),
                tuple(sys.output_labels)) == labels
        np.testing.assert_allclose(sys.A, A_hand, rtol=1e-12, atol=1e-9)
    # a state space of a tuple keeps its labels in the analysis toolkit
    assert as_linear_system(compiled).outputs == list(eqs.outputs)


def test_the_record_refuses_what_it_cannot_convert(quarter_car):
    eqs, num = quarter_car
    with pytest.raises(ParameterError, match=r"A holds the symbols .*ms"):
        eqs.state_space().to_control()
    batch = num.state_space(ms=np.array([300.0, 400.0]))
    assert batch.batch_shape == (2,) and batch.states == tuple(eqs.states)
    with pytest.raises(ParameterError, match=r"batch of shape \(2,\)"):
        batch.to_control()
    sub = num.subsystem([0], [1]).state_space()
    assert sub.outputs == (eqs.outputs[1],) and sub.C.shape == (1, 4)


def test_the_record_is_a_value(quarter_car):
    _, num = quarter_car
    ss = num.state_space()
    back = pickle.loads(pickle.dumps(ss))
    assert type(back) is LabelledStateSpace
    assert (back.states, back.inputs, back.outputs, back.name) == \
        (ss.states, ss.inputs, ss.outputs, ss.name)
    np.testing.assert_array_equal(back.A, ss.A)
    half = ss._replace(D=ss.D * 0.5)
    assert half.outputs == ss.outputs and np.array_equal(half.D, ss.D * 0.5)
    with pytest.raises(AttributeError):
        ss.states = ("x",)
