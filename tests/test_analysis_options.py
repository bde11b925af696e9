"""Analysis options are keyword-only where a function also takes model parameters.

A function ``f(sys, ..., **params)`` passes its stray keywords to the model as parameter
values.  An option taken positionally there (``stability_margin(sys, 1e-8)``) reads as a
parameter value to a reader and silently shifts when an option is added, so every
option with a default is keyword-only; only the signal selections (which inputs,
outputs, coordinates) and the frequency grid stay positional, as in python-control's
``frequency_response(sys, omega)``.  The sweep covers every public function of
:mod:`symeom.analysis`, as python-control's ``kwargs_test`` does for its package.
"""

import inspect

import control
import pytest

import symeom.analysis as analysis

#: Parameters with a default that are not options: signal selections, the frequency
#: grid, the input signal and initial state of a simulation (python-control's
#: ``forced_response(sys, T, U, X0)``) and an already compiled model to reuse.
NOT_OPTIONS = {"inputs", "outputs", "input", "coordinates", "omega_rad_s", "U", "x0",
               "compiled"}


def _functions_with_parameters():
    for name in sorted(analysis.__all__):
        obj = getattr(analysis, name)
        if inspect.isfunction(obj):
            sig = inspect.signature(obj)
            if any(p.kind is p.VAR_KEYWORD for p in sig.parameters.values()):
                yield name, sig


def test_the_sweep_finds_the_functions_that_take_parameters():
    names = {name for name, _ in _functions_with_parameters()}
    assert {"critical_speed", "modal_table", "stability_margin", "sweep"} <= names


@pytest.mark.parametrize(("name", "sig"), list(_functions_with_parameters()),
                         ids=[n for n, _ in _functions_with_parameters()])
def test_options_are_keyword_only(name, sig):
    positional_options = [
        p.name for p in sig.parameters.values()
        if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
        and p.default is not p.empty and p.name not in NOT_OPTIONS
    ]
    assert positional_options == [], f"{name}: make {positional_options} keyword-only"


def test_a_positional_option_is_refused():
    """The old ``stability_margin(sys, zero_tol)`` form fails loudly; the keyword form
    ignores the near-zero root (A = diag(1e-10, -1): roots 1e-10 and -1, by hand)."""
    sys = control.ss([[1e-10, 0], [0, -1]], [[0], [1]], [[1, 0]], [[0]])
    with pytest.raises(TypeError):
        analysis.stability_margin(sys, 1e-8)
    assert float(analysis.stability_margin(sys, zero_tol=1e-8)) == pytest.approx(-1.0)
    assert float(analysis.stability_margin(sys)) == pytest.approx(1e-10, rel=1e-6)


# --- model parameters in params=, apart from the options -------------------------------

from symeom import ParameterError  # noqa: E402
from symeom.analysis._testing import FakeOscillator  # noqa: E402
from symeom.parameters import Parameter  # noqa: E402


class _OscillatorWithZeroTol(FakeOscillator):
    """The oscillator with one more (unused) model parameter named like the option
    ``zero_tol`` of :func:`symeom.analysis.stability_margin`."""

    parameters = [*FakeOscillator.parameters, Parameter("zero_tol", 0.0, "", "a clash")]


@pytest.mark.parametrize(("name", "sig"), list(_functions_with_parameters()),
                         ids=[n for n, _ in _functions_with_parameters()])
def test_every_function_with_model_parameters_takes_params(name, sig):
    p = sig.parameters.get("params")
    assert p is not None and p.kind is p.KEYWORD_ONLY and p.default is None, name


def test_params_equals_the_keywords():
    """``m x'' + c x' + k x = k u`` with m = 1, c = 0.4, k = 9: s = -0.2 +- j sqrt(9 - 0.04)
    (by hand), the same through params= and through keywords."""
    osc = FakeOscillator()
    by_params = analysis.modal_table(osc, params={"k": 9.0})
    by_keywords = analysis.modal_table(osc, k=9.0)
    assert by_params.params == by_keywords.params == {"k": 9.0}
    s = complex(by_params.eigenvalues[0])
    assert s.real == pytest.approx(-0.2) and abs(s.imag) == pytest.approx((9 - 0.04) ** 0.5)
    assert analysis.stability_margin(osc, params={"c": 0.0}) == pytest.approx(0.0, abs=1e-12)
    # both forms together, each name once
    assert analysis.stability_margin(osc, params={"c": 2.0}, k=1.0) == pytest.approx(-1.0)


def test_a_parameter_named_like_an_option_must_go_in_params():
    """Python binds ``zero_tol=`` to the option, so setting it for a model with a parameter
    of that name is refused in the keyword form, naming both; with params= each is what it
    says.  Roots -0.2 +- j sqrt(4 - 0.04) (c = 0.4, k = 4, by hand): margin -0.2."""
    osc = _OscillatorWithZeroTol()
    with pytest.raises(ParameterError, match=r"'zero_tol' is both a model parameter and an "
                                             r"option of stability_margin\(\).*params="):
        analysis.stability_margin(osc, zero_tol=1.0, c=0.4)
    # the option at its default: nothing is ambiguous (the parameter keeps its default)
    assert analysis.stability_margin(osc) == pytest.approx(-0.2)
    assert analysis.stability_margin(osc, params={"zero_tol": 7.0}) == pytest.approx(-0.2)
    # the option ignores |s| <= 1: no root is ignored (|s| = 2); <= 3: every root is
    assert analysis.stability_margin(osc, zero_tol=1.0, params={}) == pytest.approx(-0.2)
    assert analysis.stability_margin(osc, zero_tol=3.0, params={"zero_tol": 1.0}) \
        == analysis.stability_margin(FakeOscillator(), zero_tol=3.0)


def test_params_is_checked():
    osc = FakeOscillator()
    with pytest.raises(ParameterError, match="both in params= and as keywords"):
        analysis.modal_table(osc, params={"k": 9.0}, k=4.0)
    with pytest.raises(ParameterError, match="must be a mapping"):
        analysis.modal_table(osc, params=[("k", 9.0)])
