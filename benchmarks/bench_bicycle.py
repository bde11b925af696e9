"""Benchmark: the Whipple bicycle derived symbolically, symeom vs sympy.physics.mechanics.

Derivations timed (wall clock, build + derivation + state matrix):

* ``symeom, v``: :func:`symeom.models.bicycle.bicycle_equations` symbolic in the speed
  only, state matrix from ``Equations.state_space()``;
* ``symeom, all``: every parameter symbolic, also through
  ``Equations.state_space()`` (which solves the mass matrix block by block and
  leaves a block with many symbols as nested fractions);
* ``sympy KanesMethod (variant), all``: a Kane's-method model of the same
  bicycle written here (:func:`kane_bicycle`: yaw, lean, pitch, steer and wheel
  rates; the front-contact velocity as 3 constraints and its height as the
  configuration constraint), ``KanesMethod.linearize(A_and_B=True)`` with
  Cramer solvers, as SymPy's own ``test_kane3.py`` does.  Two frame layouts
  (``--peer tilted axis``) trade time against expression size.

Each result's state matrix is evaluated at the Table 1 defaults and v = 5 m/s;
its lean/steer eigenvalues must equal those of the published ``M, C1, K0, K2``
(Meijaard et al. 2007), else the script exits with status 1.  ``count_ops`` is
that of the state matrix as returned (full, and its lean/steer 4 x 4 block).

Usage::

    python benchmarks/bench_bicycle.py                    # symeom x5, SymPy "tilted" x1: ~6 min
    python benchmarks/bench_bicycle.py --peer tilted axis  # both SymPy layouts: ~17 min
    python benchmarks/bench_bicycle.py --quick            # CI smoke: symeom (v) x1, no peer

Writes a markdown table to stdout and JSON to ``benchmarks/results/bicycle.json``
(``bicycle_quick.json`` with ``--quick``).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import sympy as sp

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, machine_info, summary, write_json  # noqa: E402

from symeom.models.bicycle import PARAMETERS, bicycle_equations  # noqa: E402

PUBLISHED_M = np.array([[80.81722, 2.31941332208709], [2.31941332208709, 0.29784188199686]])
PUBLISHED_C1 = np.array([[0.0, 33.86641391492494], [-0.85035641456978, 1.68540397397560]])
PUBLISHED_K0 = np.array([[-80.95, -2.59951685249872], [-2.59951685249872, -0.80329488458618]])
PUBLISHED_K2 = np.array([[0.0, 76.59734589573222], [0.0, 2.65431523794604]])
SPEED = 5.0  # m/s, eigenvalue check
DEFAULTS = {p.name: p.default for p in PARAMETERS}
SYMEOM_LEAN_STEER = [0, 1, 7, 8]  # states [q (7), v (3)]
KANE_LEAN_STEER = [1, 2, 3, 4]  # states [yaw, lean, steer, lean rate, steer rate, rear rate]


# -------------------------------------------------------------- reference
def published_eigenvalues(v: float) -> np.ndarray:
    """Roots of ``M q'' + v C1 q' + (g K0 + v^2 K2) q = 0`` with the published matrices."""
    Mi = np.linalg.inv(PUBLISHED_M)
    g = DEFAULTS["g"]
    A = np.block([[np.zeros((2, 2)), np.eye(2)],
                  [-Mi @ (g * PUBLISHED_K0 + v**2 * PUBLISHED_K2), -Mi @ (v * PUBLISHED_C1)]])
    return np.linalg.eigvals(A)


def root_error(a: np.ndarray, b: np.ndarray) -> float:
    """Largest distance between two root sets after the best pairing."""
    from scipy.optimize import linear_sum_assignment

    cost = np.abs(a[:, None] - b[None, :])
    i, j = linear_sum_assignment(cost)
    return float(cost[i, j].max())


def evaluate(A: sp.Matrix, values: dict) -> np.ndarray:
    """``A`` at numbers keyed by symbol name, as floats."""
    rep = {s: sp.Float(values[s.name], 30) for s in A.free_symbols}
    return np.array(A.xreplace(rep).evalf(30), dtype=float)


# ------------------------------------------------------------------ symeom
def symeom_state_matrix(symbolic) -> sp.Matrix:
    """Build, derive and form the state matrix with symeom's own API."""
    return bicycle_equations(symbolic=symbolic).state_space()[0]


# -------------------------------------------------------------- SymPy peer
def kane_bicycle(variant: str = "tilted") -> sp.Matrix:
    """Linearized Whipple bicycle by Kane's method (sympy.physics.mechanics), all symbolic.

    Axes as symeom's (x forward, y left, z up), parameters named and signed as
    the benchmark's Table 1 (``zB``, ``zH`` < 0; ``IBxz``, ``IHxz`` are z-down
    matrix entries, so the z-up entry is their negative).  Coordinates: yaw q1,
    lean q2, rear frame pitch q3 (dependent), steer q4 (about the steer axis,
    pointing down); speeds u1..u4 their rates, u5, u6 the wheel rates relative
    to their frames.  Independent: q1, q2, q4 and u2, u4, u5.

    Parameters
    ----------
    variant : {"tilted", "axis"}, default "tilted"
        Frames.  ``"tilted"``: as SymPy's ``test_kane3.py``, the rear frame's
        axes tilted by ``lam`` so that the front frame steers about one of them
        (upright copies only for the inertias); vectors in tilted components.
        ``"axis"``: upright rear frame, the front frame rotated about the steer
        axis ``(sin lam, 0, -cos lam)`` directly.  Same equations; the first is
        faster, the second gives smaller expressions.

    Returns
    -------
    sympy.Matrix
        The 6 x 6 state matrix in ``[q1, q2, q4, u2, u4, u5]`` (symbols ``v`` and
        the Table 1 names).
    """
    import sympy.physics.mechanics as me

    s = {p.name: sp.Symbol(p.name, real=True) for p in PARAMETERS}
    v, g, w, c, lam = s["v"], s["g"], s["w"], s["c"], s["lam"]
    rR, rF = s["rR"], s["rF"]
    q1, q2, q3, q4 = me.dynamicsymbols("q1:5")
    u1, u2, u3, u4, u5, u6 = me.dynamicsymbols("u1:7")

    N = me.ReferenceFrame("N")
    Y = N.orientnew("Y", "Axis", (q1, N.z))  # heading
    L = Y.orientnew("L", "Axis", (q2, Y.x))  # lean
    Y.set_ang_vel(N, u1 * N.z)
    L.set_ang_vel(Y, u2 * Y.x)
    if variant == "tilted":
        # as SymPy's test_kane3: rear frame C tilted by lam (-C.z down the steer axis),
        # the front frame E steering about C.z; upright frames B, H only for inertia
        C = L.orientnew("C", "Axis", (q3 - lam, L.y))
        E = C.orientnew("E", "Axis", (-q4, C.z))
        B = C.orientnew("B", "Axis", (lam, C.y))
        H = E.orientnew("H", "Axis", (lam, E.y))
        C.set_ang_vel(L, u3 * L.y)
        E.set_ang_vel(C, -u4 * C.z)

        def along(x, z):  # components along the tilted axes of an upright (x, z)
            return x * sp.cos(lam) + z * sp.sin(lam), -x * sp.sin(lam) + z * sp.cos(lam)
    elif variant == "axis":
        # upright rear frame B, front frame H rotated about the steer axis itself
        axis_in_b = (sp.sin(lam), -sp.cos(lam))
        B = L.orientnew("B", "Axis", (q3, L.y))
        C = B
        H = B.orientnew("H", "Axis", (q4, axis_in_b[0] * B.x + axis_in_b[1] * B.z))
        E = H
        B.set_ang_vel(L, u3 * L.y)
        H.set_ang_vel(B, u4 * (axis_in_b[0] * B.x + axis_in_b[1] * B.z))

        def along(x, z):
            return x, z
    else:
        raise ValueError(f"unknown variant {variant!r}")
    R = me.ReferenceFrame("R")  # wheels: axisymmetric, orientation not needed
    R.set_ang_vel(C, u5 * C.y)
    F = me.ReferenceFrame("F")
    F.set_ang_vel(E, u6 * E.y)

    P = me.Point("P")  # rear contact, at rest (rolling)
    P.set_vel(N, 0)
    Ro = P.locatenew("Ro", rR * L.z)
    Ro.v2pt_theory(P, N, R)
    bx, bz = along(s["xB"], -s["zB"] - rR)
    Bo = Ro.locatenew("Bo", bx * C.x + bz * C.z)
    Bo.v2pt_theory(Ro, N, C)
    sx, sz = along(w + c, -rR)
    S = Ro.locatenew("S", sx * C.x + sz * C.z)  # steer axis meets the ground
    S.v2pt_theory(Ro, N, C)
    hx, hz = along(s["xH"] - w - c, -s["zH"])
    Ho = S.locatenew("Ho", hx * E.x + hz * E.z)
    Ho.v2pt_theory(S, N, E)
    fx, fz = along(-c, rF)
    Fo = S.locatenew("Fo", fx * E.x + fz * E.z)
    Fo.v2pt_theory(S, N, E)
    up = Y.z - me.dot(Y.z, E.y) * E.y  # in the front wheel plane, towards the sky
    Q = Fo.locatenew("Q", -rF * up.normalize())
    Q.v2pt_theory(Fo, N, F)

    bodies = [
        me.RigidBody("B", Bo, B, s["mB"],
                     (me.inertia(B, s["IBxx"], s["IByy"], s["IBzz"], 0, 0, -s["IBxz"]), Bo)),
        me.RigidBody("H", Ho, H, s["mH"],
                     (me.inertia(H, s["IHxx"], s["IHyy"], s["IHzz"], 0, 0, -s["IHxz"]), Ho)),
        me.RigidBody("R", Ro, R, s["mR"], (me.inertia(C, s["IRxx"], s["IRyy"], s["IRxx"]), Ro)),
        me.RigidBody("F", Fo, F, s["mF"], (me.inertia(E, s["IFxx"], s["IFyy"], s["IFxx"]), Fo)),
    ]
    loads = [(b.masscenter, -b.mass * g * N.z) for b in bodies]
    kd = [q1.diff() - u1, q2.diff() - u2, q3.diff() - u3, q4.diff() - u4]
    KM = me.KanesMethod(
        N, q_ind=[q1, q2, q4], u_ind=[u2, u4, u5], kd_eqs=kd,
        q_dependent=[q3], configuration_constraints=[me.dot(Q.pos_from(P), N.z)],
        u_dependent=[u1, u3, u6],
        velocity_constraints=[me.dot(Q.vel(N), Y.x), me.dot(Q.vel(N), Y.y),
                              me.dot(Q.vel(N), N.z)],
        constraint_solver="CRAMER",
    )
    KM.kanes_equations(bodies, loads)
    op = {q1: 0, q2: 0, q3: 0, q4: 0, u1: 0, u2: 0, u3: 0, u4: 0, u5: v / rR, u6: v / rF}
    op.update({u.diff(): 0 for u in (u1, u2, u3, u4, u5, u6)})
    A, _, _ = KM.linearize(A_and_B=True, op_point=op, linear_solver="CRAMER")
    return sp.Matrix(A)


# ------------------------------------------------------------------- runner
def timed(fn, repeats: int):
    """Result and wall times of ``repeats`` cold calls of ``fn`` (SymPy cache cleared)."""
    times, out = [], None
    for _ in range(repeats):
        sp.core.cache.clear_cache()
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return out, times


def measure(label: str, symbolic: str, fn, repeats: int, lean_steer: list[int]) -> dict:
    A, times = timed(fn, repeats)
    values = dict(DEFAULTS, v=SPEED)
    ev = np.linalg.eigvals(evaluate(A, values)[np.ix_(lean_steer, lean_steer)])
    return {
        "derivation": label,
        "symbolic": symbolic,
        **summary(times),
        "state_shape": list(A.shape),
        "count_ops_A": int(sp.count_ops(A)),
        "count_ops_A_lean_steer": int(sp.count_ops(A.extract(lean_steer, lean_steer))),
        "eigenvalues_v5": [[z.real, z.imag] for z in np.sort_complex(ev)],
        "eigenvalue_error_v5": root_error(ev, published_eigenvalues(SPEED)),
    }


def markdown(rows: list[dict]) -> str:
    head = ("| derivation | symbolic | runs | median time [s] | A shape | count_ops(A) "
            "| count_ops(A lean/steer) | max abs root error at v=5 [1/s] |")
    lines = [head, "|" + "---|" * 8]
    for r in rows:
        lines.append(
            f"| {r['derivation']} | {r['symbolic']} | {r['repeats']} | "
            f"{r['median_s']:.2f} | {r['state_shape'][0]}x{r['state_shape'][1]} | "
            f"{r['count_ops_A']} | {r['count_ops_A_lean_steer']} | "
            f"{r['eigenvalue_error_v5']:.1e} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help="CI smoke: symeom symbolic in v only, 1 run, no SymPy peer")
    ap.add_argument("--repeats", type=int, default=5, help="symeom runs (median), default 5")
    ap.add_argument("--peer-repeats", type=int, default=1,
                    help="SymPy Kane runs per variant, default 1 (4-5 min each)")
    ap.add_argument("--peer", nargs="+", choices=("tilted", "axis"), default=["tilted"],
                    help="frame variant(s) of the SymPy model (see kane_bicycle); "
                         "'axis' takes about 10 min")
    ap.add_argument("--output", type=Path, default=None, help="JSON file to write")
    args = ap.parse_args(argv)
    repeats = 1 if args.quick else args.repeats
    out = args.output or ROOT / "benchmarks" / "results" / (
        "bicycle_quick.json" if args.quick else "bicycle.json")

    rows = [measure("symeom", "v", lambda: symeom_state_matrix(("v",)), repeats,
                    SYMEOM_LEAN_STEER)]
    if not args.quick:
        rows.append(measure("symeom", "all", lambda: symeom_state_matrix("all"), repeats,
                            SYMEOM_LEAN_STEER))
        for variant in args.peer:
            rows.append(measure(f"sympy KanesMethod ({variant})", "all",
                                lambda variant=variant: kane_bicycle(variant),
                                args.peer_repeats, KANE_LEAN_STEER))
    table = markdown(rows)
    print(table)
    ok = all(r["eigenvalue_error_v5"] < 1e-8 for r in rows)
    result = {
        "benchmark": "Whipple bicycle (Meijaard et al. 2007), linearized, symbolic",
        "quick": args.quick,
        "cache": "sympy.core.cache.clear_cache() before every call",
        "machine": machine_info(),
        "eigenvalues_published_v5": [[z.real, z.imag]
                                     for z in np.sort_complex(published_eigenvalues(SPEED))],
        "rows": rows,
        "eigenvalues_agree": ok,
        "markdown": table,
    }
    write_json(out, result)
    print(f"\nwrote {out.relative_to(ROOT) if out.is_relative_to(ROOT) else out}")
    if not ok:
        print("ERROR: eigenvalues at v = 5 m/s differ from the published matrices",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
