"""Issue 12: compiled models and generated modules check their input and each result.

* parameters are keywords only, complex values are refused, runtime keywords never
  shadow a model parameter, symbols that dropped out of the equations are accepted;
* a negative mass reaching a numeric model is refused (M not positive semi-definite);
* each result is checked for what it needs only (eigenvalues need A, not Cv), and in a
  batch the bad points are NaN with a warning naming them, the others unaffected.

Reference numbers come from closed forms (``s = +-j sqrt(k/m)``) or from the symbolic
matrices evaluated by SymPy and solved by NumPy directly, not from the numeric runtime.
"""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest
import sympy as sp
from test_compiled import quarter_car

import symeom
from symeom import Body, Parameter, RigidPoint, Spring, System, weight
from symeom.analysis import critical_speed, frequency_response, modal_table, stability_boundaries
from symeom.analysis import sweep as eigen_sweep
from symeom.errors import BadPointsWarning, InertiaError, NonFiniteError, ParameterError
from symeom.models.half_car_wings import half_car_wings
from symeom.models.yaw_plane import yaw_plane
from symeom.numeric import compile_equations, sweep_eigenvalues, write_module


def _import(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def qc_module(tmp_path_factory):
    """The quarter car of test_compiled as a generated module and a compiled model."""
    eqs = quarter_car()
    path = write_module(eqs, tmp_path_factory.mktemp("gen") / "qc_checks.py")
    return _import(path, "qc_checks"), compile_equations(eqs)


def _block(stiffness_name="k", declare=False) -> System:
    """m x'' + k x = 0 on a vertical slider, with a weight (g) and a height (h) that drop
    out of the equations: the spring is vertical, so its tension adds no stiffness along
    z, and the weight only sets that tension."""
    m, k = sp.Symbol("m", positive=True), sp.Symbol(stiffness_name, positive=True)
    g, h = sp.Symbol("g", positive=True), sp.Symbol("h", positive=True)
    params = [Parameter("m", 2.0, "kg"), Parameter(stiffness_name, 8.0, "N/m")] if declare else []
    s = System("block", params)
    b = s.add(Body("block", mass=m, location=(0, 0, h)))
    s.add(weight(b, g))
    s.add(RigidPoint("slider", (b, "ground"), (0, 0, h), forces=2, moments=3, axis=(0, 0, 1)))
    s.add(Spring("spring", (b, "ground"), ((0, 0, h), (0, 0, 0)), stiffness=k))
    return s


# ----------------------------------------------------------------------------- keywords
def test_parameters_are_keyword_only(qc_module):
    """eigenvalues(50.0) was taken silently as chunk=50."""
    mod, num = qc_module
    for f in (num.eigenvalues, num.matrices, num.state_space, mod.eigenvalues, mod.ss):
        with pytest.raises((ParameterError, mod.ParameterError),
                           match=r"takes the parameters as keywords only.*1 positional"):
            f(50.0)


@pytest.mark.parametrize("value", [np.array([35000 + 5000j, 35000]), [35000 + 5000j, 35000],
                                   35000 + 0j])
def test_complex_parameter_values_are_refused(qc_module, value):
    """Before, a complex array lost its imaginary part without a word."""
    mod, num = qc_module
    for f in (num.eigenvalues, mod.matrices):
        with pytest.raises((ParameterError, mod.ParameterError),
                           match=r"'ks' \[N/m\] must be real: complex values are not supported"):
            f(ks=value)


@pytest.mark.parametrize("value", ["stiff", True, [1.0, None]])
def test_non_numbers_are_refused(qc_module, value):
    with pytest.raises(ParameterError, match=r"'ks'.*must be a real number or array"):
        qc_module[1].matrices(ks=value)


@pytest.mark.parametrize("value", [float("nan"), float("inf"), 10**400, np.float64("nan")])
def test_non_finite_scalars_are_refused(qc_module, value):
    """Plain floats and ints take a fast path; beyond the float range is not finite."""
    with pytest.raises(NonFiniteError, match=r"parameter 'ks' is not finite"):
        qc_module[1].matrices(ks=value)


def test_runtime_keyword_does_not_shadow_a_parameter_named_chunk(tmp_path):
    """A spring stiffness called ``chunk``: ``eigenvalues(chunk=8)`` is that stiffness,
    ``s = +-j sqrt(8 / 2) = +-2j`` (before: the runtime option, and the default 8 N/m)."""
    eqs = symeom.derive(_block("chunk", declare=True))
    for model in (eqs.compile(), _import(write_module(eqs, tmp_path / "ch.py"), "chunky")):
        np.testing.assert_allclose(model.eigenvalues(chunk=32.0, m=2.0), [4j, -4j], rtol=1e-12)
        got = model.eigenvalues(chunk=np.array([2.0, 8.0]), m=2.0)
        np.testing.assert_allclose(got, [[1j, -1j], [2j, -2j]], rtol=1e-12)
    chunked = sweep_eigenvalues(eqs.compile(), 1, chunk=np.array([2.0, 8.0]), m=2.0)
    np.testing.assert_allclose(chunked, [[1j, -1j], [2j, -2j]], rtol=1e-12)  # positional: option
    num = quarter_car().compile()  # without such a parameter, chunk is the option
    ks = np.linspace(2e4, 6e4, 9)
    np.testing.assert_array_equal(num.eigenvalues(chunk=2, ks=ks), num.eigenvalues(ks=ks))
    np.testing.assert_array_equal(sweep_eigenvalues(num, chunk=2, ks=ks), num.eigenvalues(ks=ks))
    with pytest.raises(ParameterError, match="chunk must be a positive integer"):
        num.eigenvalues(chunk=0.5, ks=ks)


def test_symbols_that_dropped_out_are_accepted(tmp_path):
    """One dictionary serves several variants: g and h are the model's symbols although
    the equations do not depend on them; s = +-j sqrt(k/m) whatever they are."""
    eqs = symeom.derive(_block())
    assert {s.name for s in eqs.free_symbols} == {"k", "m"}
    num = eqs.compile()
    assert num.unused_names == ("g", "h")
    np.testing.assert_allclose(num.eigenvalues(m=2.0, k=8.0, g=9.81, h=0.5), [2j, -2j])
    both = num.eigenvalues(m=2.0, k=8.0, g=[9.81, 1.62])  # broadcasts like any parameter
    np.testing.assert_allclose(both, [[2j, -2j], [2j, -2j]])
    with pytest.raises(ParameterError, match=r"unknown parameter\(s\) 'gravity'.*known: k, m, "
                                             r"g, h"):
        num.eigenvalues(m=2.0, k=8.0, gravity=9.81)
    mod = _import(write_module(symeom.derive(_block(declare=True)), tmp_path / "b.py"), "blk")
    assert mod._UNUSED == ("g", "h") and "dropped out of the" in mod.__doc__
    np.testing.assert_allclose(mod.eigenvalues(g=9.81, h=1.0), [2j, -2j])
    with pytest.raises(mod.ParameterError, match="unknown parameter"):
        mod.eigenvalues(gravity=9.81)


# ---------------------------------------------------------------------- negative masses
def test_negative_mass_reaching_a_generated_module(qc_module):
    mod, num = qc_module
    for model in (mod, num):
        with pytest.raises((InertiaError, mod.InertiaError),
                           match=r"M is not positive semi-definite \(smallest eigenvalue -5\) at "
                                 r"ms=-5.0.*negative mass"):
            model.matrices(ms=-5.0)
        with pytest.raises((InertiaError, mod.InertiaError), match="ms=-5.0"):
            model.eigenvalues(ms=-5.0)
    with pytest.warns(BadPointsWarning, match=r"1 of 3 points.*ms=-5.0, mu=40.0 \(batch index "
                                              r"\(1,\)\): a negative mass"):
        eig = num.eigenvalues(ms=[400.0, -5.0, 300.0])
    assert np.isnan(eig[1]).all()
    np.testing.assert_allclose(eig[2], num.eigenvalues(ms=300.0), rtol=1e-12)


# ------------------------------------------------------- results check what they need
@pytest.fixture(scope="module")
def wings():
    """Half car with wings, preset C: its angle-of-attack outputs hold 1/u in Cv."""
    eqs = symeom.derive(half_car_wings(preset="C"))
    return eqs, eqs.compile()


def _reference_matrices(eqs, u):
    """The matrices at the defaults and speed u, evaluated by SymPy (no numeric runtime):
    floats for M, C, K, F, D; SymPy matrices for Cq, Cv (some entries are 1/u)."""
    rep = {p.symbol: p.default for p in eqs.parameters}
    rep[sp.Symbol("u", real=True)] = u
    out = {n: getattr(eqs, n).xreplace(rep) for n in ("M", "C", "K", "F", "Cq", "Cv", "D")}
    for n in ("M", "C", "K", "F", "D"):
        out[n] = np.array(out[n].evalf(30), dtype=float).reshape(out[n].shape)
    return out


def test_eigenvalues_at_zero_speed_need_only_A(wings):
    eqs, num = wings
    assert any(e.has(sp.Symbol("u", real=True)) for e in eqs.Cv)  # w/u outputs
    ref = _reference_matrices(eqs, 0)
    Minv = np.linalg.inv(ref["M"])
    n = ref["M"].shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ ref["K"], -Minv @ ref["C"]]])
    expected = np.sort_complex(np.linalg.eigvals(A))
    np.testing.assert_allclose(np.sort_complex(num.eigenvalues(u=0.0)), expected, rtol=1e-10)
    tab = modal_table(num, u=0.0)
    np.testing.assert_allclose(np.sort_complex(tab.eigenvalues), expected, rtol=1e-10)


def test_frequency_response_of_the_finite_outputs_at_zero_speed(wings):
    eqs, num = wings
    ref = _reference_matrices(eqs, 0)
    rows = [eqs.outputs.index("bounce"), eqs.outputs.index("pitch")]
    n = ref["M"].shape[0]
    Minv = np.linalg.inv(ref["M"])
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ ref["K"], -Minv @ ref["C"]]])
    B = np.vstack([np.zeros_like(ref["F"]), Minv @ ref["F"]])
    Cq = np.array(ref["Cq"].extract(rows, list(range(n))), dtype=float)
    Cv = np.array(ref["Cv"].extract(rows, list(range(n))), dtype=float)
    C, D = np.hstack([Cq, Cv]), ref["D"][rows]
    w = np.array([0.5, 7.0, 60.0])
    fr = frequency_response(num, w, outputs=["bounce", "pitch"], u=0.0)
    for k, wk in enumerate(w):
        G = C @ np.linalg.solve(1j * wk * np.eye(2 * n) - A, B) + D
        np.testing.assert_allclose(fr.response[..., k], G, rtol=1e-9)
    with pytest.raises(NonFiniteError, match=r"matrix Cv is not finite.*u=0.0"):
        frequency_response(num, w, u=0.0)  # the angle-of-attack outputs are 1/u there
    # a batch over speed: the finite outputs need no warning at u = 0 either
    fr2 = frequency_response(num, w, outputs=["bounce", "pitch"], u=np.array([0.0, 30.0]))
    np.testing.assert_allclose(fr2.response[0], fr.response, rtol=1e-12)


def test_critical_speed_from_zero_speed(wings):
    """critical_speed(low=0) raised (Cv at u = 0); it equals the exact boundary."""
    eqs, num = wings
    exact = stability_boundaries(eqs)
    res = critical_speed(num, low=0.0, high=100.0)
    assert res.kind == exact.kind == "divergence"
    assert res.speed_m_s == pytest.approx(exact.critical_speed_m_s, abs=1e-5)


def test_batch_marks_bad_points_and_keeps_the_others(wings):
    eqs, num = wings
    speeds = np.array([0.0, 20.0, 40.0])
    with pytest.warns(BadPointsWarning, match=r"1 of 3 points.*matrix Cv .*u=0.0 .*batch "
                                              r"index \(0,\)"):
        ss = num.state_space(u=speeds)
    assert np.isnan(ss.C[0]).all() and np.isnan(ss.A[0]).all()
    for i in (1, 2):
        single = num.state_space(u=speeds[i])
        for a, b in zip(ss, single, strict=True):
            np.testing.assert_allclose(a[i], b, rtol=1e-12)
    # a sweep over the yaw-plane model (A holds 1/u): u = 0 is NaN, the rest tracked as usual
    num_yaw = symeom.derive(yaw_plane()).compile()
    u = np.array([5.0, 0.0, 10.0, 15.0])
    with pytest.warns(BadPointsWarning, match=r"u=0.0"):
        res = eigen_sweep(num_yaw, progress=False, u=u)
    assert np.isnan(res.eigenvalues[1]).all()
    for i in (0, 2, 3):
        np.testing.assert_allclose(np.sort_complex(res.eigenvalues[i]),
                                   np.sort_complex(num_yaw.eigenvalues(u=u[i])), rtol=1e-12)
