"""Benchmark 3: frequency response and time history of the half car with wings at u = 50 m/s.

System: ``derive(half_car_wings(preset="C")).compile()`` at ``u = 50`` (8 states, 2 road
inputs, 6 outputs).

Frequency response, 1 000 frequencies (0.1-100 Hz, log spaced), all 6 x 2 pairs:

* ``symeom.frequency_response(num, omega, u=50)`` (compiled model: includes evaluating the
  state space) and ``symeom.frequency_response(sys, omega)`` (the same StateSpace that
  python-control gets);
* ``control.frequency_response(sys, omega)``;
* floors written here from precomputed ``A, B, C, D``: a batched NumPy solve of
  ``(jωI - A) X = B``, and the modal form ``C V diag(1/(jω - λ)) V^-1 B + D``.

Time history, 20 s at 500 Hz (10 001 samples) on an ISO 8608 class C-D random road
(``random_road(5, seed=0)``, ``road_inputs`` for the front and rear wheels):

* ``symeom.simulate`` (FOH, python-control's input interpolation; and ZOH);
* ``control.forced_response(sys, t, U)`` (FOH, a direct recursion) and, for ZOH,
  ``control.forced_response(control.c2d(sys, dt, "zoh"), t, U)``;
* floors written here: FOH and ZOH recursions in modal coordinates (analytic per-mode
  coefficients, one ``scipy.signal.lfilter`` per mode), states and outputs.

``simulate``'s input argument is named ``u``, like the model's speed, so
``simulate(num, t, U, u=50.0)`` is impossible; the compiled model is passed through a small
adapter fixing ``u = 50`` (:class:`AtSpeed`; it calls ``num.state_space(u=50)`` on every
call, as ``simulate(num, ...)`` would).

Agreement with python-control: the largest ``|G_symeom - G_control|`` of each
output/input pair divided by that pair's largest ``|G_control|`` (and likewise per output
for the time histories); the maximum over the pairs is reported.

Usage::

    python benchmarks/bench_response.py [--quick] [--repeats 5]
"""

from __future__ import annotations

import argparse

import numpy as np
from _common import HERE, machine_info, side_by_side, write_json

SPEED = 50.0
# consecutive calls per timed sample (see side_by_side's ``number``)
FR_CALLS = 20
TH_CALLS = 3


class AtSpeed:
    """A compiled model with its speed fixed (works around ``simulate``'s ``u`` argument).

    Parameters
    ----------
    num : CompiledModel
    **params
        Fixed parameter values, e.g. ``u=50.0``.
    """

    def __init__(self, num, **params):
        self.num = num
        self.params = params
        self.states, self.inputs, self.outputs = num.states, num.inputs, num.outputs
        self.parameters = num.parameters
        self.name = num.name

    def state_space(self, **params):
        """``num.state_space`` at the fixed values (others from ``params``)."""
        return self.num.state_space(**{**self.params, **params})


def fr_solve(A, B, C, D, omega):
    """Floor: batched solve ``(jωI - A) X = B``; ``G`` of shape ``(p, m, nf)``."""
    n = A.shape[0]
    Ms = (1j * omega)[:, None, None] * np.eye(n) - A
    X = np.linalg.solve(Ms, np.broadcast_to(B, (omega.size,) + B.shape))
    G = C @ X + D
    return np.moveaxis(G, 0, -1)


def fr_modal(A, B, C, D, omega):
    """Floor: modal form ``(C V) diag(1/(jω - λ)) (V^-1 B) + D``; shape ``(p, m, nf)``."""
    lam, V = np.linalg.eig(A)
    CV = C @ V
    WB = np.linalg.solve(V, B)
    p, m, n = C.shape[0], B.shape[1], A.shape[0]
    R = (CV[:, None, :] * WB.T[None, :, :]).reshape(p * m, n)  # residues (p*m, n)
    H = 1.0 / (1j * omega[None, :] - lam[:, None])  # (n, nf)
    return (R @ H).reshape(p, m, omega.size) + D[:, :, None]


def _modal_coefficients(lam, dt, hold):
    """Per-mode ``(mu, beta0, beta1)`` of ``z[k+1] = mu z[k] + beta0 w[k] + beta1 w[k+1]``.

    ``w = V^-1 B u``; ZOH: ``beta0 = (mu - 1)/λ``, ``beta1 = 0``; FOH (input linear between
    samples): ``beta1 = ((mu - 1)/λ - dt) / (λ dt)``, ``beta0 = (mu - 1)/λ - beta1``.
    Series for ``|λ dt| < 1e-3`` (no cancellation).
    """
    x = lam * dt
    mu = np.exp(x)
    small = np.abs(x) < 1e-3
    xs = np.where(small, 1.0, x)
    # gamma = int_0^dt e^{λ s} ds, kappa = int_0^dt e^{λ(dt - s)} s ds / dt
    gamma = np.where(small, dt * (1 + x / 2 + x**2 / 6 + x**3 / 24),
                     dt * np.expm1(xs) / xs)
    kappa = np.where(small, dt * (0.5 + x / 6 + x**2 / 24 + x**3 / 120),
                     (gamma - dt) / np.where(small, 1.0, lam * dt))
    if hold == "zoh":
        return mu, gamma, np.zeros_like(gamma)
    return mu, gamma - kappa, kappa


def sim_modal(A, B, C, D, t, U, hold="foh"):
    """Floor: exact ZOH/FOH recursion in modal coordinates; returns ``(X, Y)``."""
    import scipy.signal

    dt = t[1] - t[0]
    lam, V = np.linalg.eig(A)
    W = np.linalg.solve(V, B) @ U  # modal inputs (n, nt)
    mu, b0, b1 = _modal_coefficients(lam, dt, hold)
    F = b0[:, None] * W[:, :-1] + b1[:, None] * W[:, 1:]
    Z = np.zeros((A.shape[0], t.size), dtype=complex)
    for i in range(A.shape[0]):
        Z[i, 1:] = scipy.signal.lfilter([1.0], [1.0, -mu[i]], F[i])
    X = np.real(V @ Z)
    return X, C @ X + D @ U


def _pairwise_rel(x, y, axis=-1) -> float:
    """Max over pairs of ``max|x - y| / max|y|`` along ``axis`` (0 for an all-zero pair)."""
    num = np.max(np.abs(x - y), axis=axis)
    den = np.max(np.abs(y), axis=axis)
    ok = den > 0
    return float(np.max(num[ok] / den[ok])) if ok.any() else 0.0


def run(quick: bool = False, repeats: int = 5) -> dict:
    """Run the frequency-response and time-history benchmark; return the results.

    Parameters
    ----------
    quick : bool
        200 frequencies and a 2 s time history.
    repeats : int
        Timed repeats of each method.

    Returns
    -------
    dict
        ``frequency`` and ``time`` sections: method timings, ratios and the agreement
        with python-control.
    """
    import control

    import symeom
    from symeom.models.half_car_wings import half_car_wings

    eqs = symeom.derive(half_car_wings(preset="C"))
    num = eqs.compile()
    wheelbase = 1.189 + 1.696
    A, B, C, D = (np.asarray(m) for m in num.state_space(u=SPEED))
    sys = num.ss(u=SPEED)

    nf = 200 if quick else 1000
    omega = 2 * np.pi * np.logspace(-1, 2, nf)
    last: dict = {}
    tf = side_by_side(
        {
            "symeom_compiled": lambda: symeom.frequency_response(num, omega, u=SPEED).response,
            "symeom_statespace": lambda: symeom.frequency_response(sys, omega).response,
            "control": lambda: control.frequency_response(sys, omega).complex,
            "floor_solve": lambda: fr_solve(A, B, C, D, omega),
            "floor_modal": lambda: fr_modal(A, B, C, D, omega),
        },
        repeats,
        last=last,
        number=1 if quick else FR_CALLS,
    )
    ref = last["control"]
    fr_agree = {k: _pairwise_rel(v, ref) for k, v in last.items() if k != "control"}
    med = {k: v["median_s"] for k, v in tf.items()}
    frequency = {
        "frequencies": nf,
        "calls_per_sample": 1 if quick else FR_CALLS,
        "pairs": f"{len(num.outputs)} outputs x {len(num.inputs)} inputs",
        "timings": tf,
        "ratios": {
            "symeom_compiled_over_floor_modal": med["symeom_compiled"] / med["floor_modal"],
            "symeom_statespace_over_floor_modal": med["symeom_statespace"] / med["floor_modal"],
            "control_over_floor_modal": med["control"] / med["floor_modal"],
            "control_over_symeom_compiled": med["control"] / med["symeom_compiled"],
            "floor_solve_over_floor_modal": med["floor_solve"] / med["floor_modal"],
        },
        "max_rel_diff_vs_control": fr_agree,
    }

    duration = 2.0 if quick else 20.0
    rate = 500.0
    t = np.arange(int(round(duration * rate)) + 1) / rate
    road = symeom.random_road(5, length=100.0, shortest_wavelength=0.5, seed=0)
    U = symeom.analysis.road_inputs(road, SPEED, t, wheelbase_m=wheelbase)
    fixed = AtSpeed(num, u=SPEED)
    dsys = control.c2d(sys, t[1] - t[0], "zoh")
    last = {}
    tt = side_by_side(
        {
            "symeom_foh": lambda: symeom.simulate(fixed, t, U).y,
            "control_foh": lambda: control.forced_response(sys, t, U).y,
            "floor_modal_foh": lambda: sim_modal(A, B, C, D, t, U, "foh")[1],
            "symeom_zoh": lambda: symeom.simulate(fixed, t, U, method="zoh").y,
            "control_zoh": lambda: control.forced_response(dsys, t, U).y,
            "floor_modal_zoh": lambda: sim_modal(A, B, C, D, t, U, "zoh")[1],
        },
        repeats,
        last=last,
        number=1 if quick else TH_CALLS,
    )
    med = {k: v["median_s"] for k, v in tt.items()}
    time_agree = {
        "symeom_foh": _pairwise_rel(last["symeom_foh"], last["control_foh"]),
        "floor_modal_foh": _pairwise_rel(last["floor_modal_foh"], last["control_foh"]),
        "symeom_zoh": _pairwise_rel(last["symeom_zoh"], last["control_zoh"]),
        "floor_modal_zoh": _pairwise_rel(last["floor_modal_zoh"], last["control_zoh"]),
    }
    time_section = {
        "samples": int(t.size),
        "duration_s": duration,
        "rate_hz": rate,
        "calls_per_sample": 1 if quick else TH_CALLS,
        "road": "random_road(5, length=100, shortest_wavelength=0.5, seed=0), front+rear",
        "timings": tt,
        "ratios": {
            "symeom_foh_over_floor": med["symeom_foh"] / med["floor_modal_foh"],
            "symeom_zoh_over_floor": med["symeom_zoh"] / med["floor_modal_zoh"],
            "control_foh_over_floor": med["control_foh"] / med["floor_modal_foh"],
            "control_zoh_over_floor": med["control_zoh"] / med["floor_modal_zoh"],
            "control_foh_over_symeom": med["control_foh"] / med["symeom_foh"],
        },
        "max_rel_diff_vs_control": time_agree,
    }
    return {
        "benchmark": "response",
        "model": 'half_car_wings(preset="C") compiled, u = 50 m/s',
        "quick": quick,
        "repeats": repeats,
        "frequency": frequency,
        "time": time_section,
    }


def main(argv=None) -> int:
    """Command line entry point."""
    from pathlib import Path

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--results-dir", type=str, default=str(HERE / "results"))
    args = parser.parse_args(argv)
    res = run(args.quick, args.repeats)
    res["machine"] = machine_info()
    out = write_json(Path(args.results_dir) / "response.json", res)
    for sec in ("frequency", "time"):
        for k, v in res[sec]["timings"].items():
            print(f"{sec:9s} {k:20s} {v['median_s'] * 1e3:9.3f} ms")
        print(res[sec]["ratios"])
        print(res[sec]["max_rel_diff_vs_control"])
    print(f"written: {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
