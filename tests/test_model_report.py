"""``symeom.report`` / ``symeom report``: numbers checked against results from elsewhere.

* steady-state gains and preloads: eom_pkg's (``tests/data/eom_pkg/*.json``);
* rotation centres: a compound pendulum (its pivot), a four-bar coupler (Kennedy's
  theorem, by hand below), a swing-axle car (the roll centre of the hand geometry);
* crossings: the bicycle's weave and capsize speeds (Meijaard et al. 2007), the
  shimmy wheel's stable range and the rolling disc's critical speed (closed forms
  derived below), the truck-trailer's (the exact Routh-Hurwitz path of
  :mod:`symeom.analysis.boundaries`, an independent method).
"""

from __future__ import annotations

import importlib
import json

import numpy as np
import pytest
import sympy as sp
from eom_checks import reference_preloads
from eom_reference import DATA, reference

import symeom
from symeom import Body, Load, RigidPoint, Spring, System, catalog


def _example_report(reports: dict, name: str, **point):
    """The installed report of ``eom_examples.<name>`` (eom convention, quick), or one at
    ``point`` from the same equations."""
    res = reports[f"eom_examples.{name}"][0]
    if not point or all(res.point.get(k) == v for k, v in point.items()):
        return res
    free = {s.name for s in res.equations.free_symbols}
    if set(point) <= free:
        return symeom.report(res.equations, point=point, quick=True, compiled=res.compiled)
    module = importlib.import_module(f"symeom.models.eom_examples.{name}")
    eqs = catalog.load_equations(f"eom_examples.{name}", convention="eom", cache=True,
                                 **{k: v for k, v in point.items() if k == module.ARGUMENT})
    return symeom.report(eqs, quick=True)


WITH_GAINS = sorted(p.stem for p in DATA.glob("*.json")
                    if "dc_gain" in json.loads(p.read_text())["cases"][0])


@pytest.mark.parametrize("name", WITH_GAINS)
def test_gains_and_preloads_equal_eom_pkg(name, installed_reports):
    case = reference(name)["cases"][0]
    module = importlib.import_module(f"symeom.models.eom_examples.{name}")
    point = {module.ARGUMENT: case["x"]} if module.ARGUMENT else {}
    res = _example_report(installed_reports, name, **point)
    want = np.array(case["dc_gain"]["data"], dtype=float).reshape(case["dc_gain"]["shape"])
    if name == "ellis_benchmark":
        # eom_pkg's record says -0.469 ("dc_gain_from": "explicit"): -C A^-1 B of its
        # 6-state explicit model, whose A is singular (the lateral position and the
        # heading, which Octave's minreal kept: nstates_minreal = 6), so the number is
        # whatever rounding leaves in the last LU pivot.  Its own descriptor matrices in
        # the record give G(s) = 1.2593, 1.2642 at s = 1e-2, 1e-3 (below, rounding of the
        # zero pair takes over), tending to the steady state of the hand yaw-plane model:
        # the hitch angle per radian of front steer, -c A^-1 B (eom_vehicle_checks).
        from eom_vehicle_checks import yaw_plane_trailer_model

        p = {q.name: q.default for q in module.PARAMETERS}
        A, B, c = yaw_plane_trailer_model(p["u"], p["a"], p["b"], p["d"], p["e"],
                                          p["length"] - p["e"], p["cf"], p["cr"], p["ct"],
                                          p["m"], p["Izz"], p["mt"], p["Itzz"])
        want = np.array([[-c @ np.linalg.solve(A, B)]])
        np.testing.assert_allclose(want, 1.2648, rtol=1e-4)  # the number of the docs
        np.testing.assert_allclose(res.gain, want, rtol=1e-9)
        D = case["descriptor"]
        Ad, Bd, Cd, Dd, Ed = (np.array(D[k]["data"], float).reshape(D[k]["shape"])
                              for k in "ABCDE")
        g = [(Cd @ np.linalg.solve(s * Ed - Ad, Bd) + Dd).item() for s in (1e-2, 1e-3)]
        assert abs(g[1] - want.item()) < abs(g[0] - want.item()) < 0.01
        return
    np.testing.assert_allclose(res.gain, want, rtol=1e-8, atol=1e-12)
    header, rows = res.tables["dc_gain"]
    np.testing.assert_allclose(np.array([r[1:] for r in rows], float), want, rtol=1e-8,
                               atol=1e-12)
    if "preloads" not in case:
        return
    got: dict[str, list] = {}
    for item, _, value in res.tables["preloads"][1]:
        got.setdefault(item, []).append(value)
    want_pre = reference_preloads(name)
    system = res.equations.system
    compared = 0
    for item, values in want_pre.items():
        if item not in got or len(got[item]) != values.size:
            continue
        mine = np.array(got[item])
        if type(system[item]).__name__ in ("RigidPoint", "NhPoint"):
            # rows along a basis of the directions normal to the axis, which eom_pkg
            # picks from a null space: compare the force and the moment vectors' sizes
            nf = system[item].forces
            mine = np.array([np.linalg.norm(mine[:nf]), np.linalg.norm(mine[nf:])])
            values = np.array([np.linalg.norm(values[:nf]), np.linalg.norm(values[nf:])])
        np.testing.assert_allclose(mine, values, rtol=1e-8, atol=1e-8,
                                   err_msg=f"{name}: preload of {item}")
        compared += 1
    assert compared, f"{name}: no preload compared"


# ----------------------------------------------------------------------------- centres
def test_compound_pendulum_turns_about_its_pivot():
    """A rod hinged at (0, 0, 1) about y, centre 0.4 m below: every body point moves
    on a circle about the pivot, so the screw axis is the hinge axis through it."""
    s = System("pendulum")
    s.add(Body("rod", mass=2.0, inertia=(0.1, 0.1, 0.01), location=(0, 0, 0.6)))
    s.add(Load("weight", "rod", (0, 0, 0.6), force=(0, 0, -2 * 9.81)))
    s.add(RigidPoint("pivot", ("rod", "ground"), (0, 0, 1.0), forces=3, moments=2,
                     axis=(0, 1, 0)))
    res = symeom.report(s)
    (axis,) = res.centres[0]
    np.testing.assert_allclose(axis.point, [0, 0, 1.0], atol=1e-9)
    np.testing.assert_allclose(abs(axis.direction @ [0, 1, 0]), 1.0, atol=1e-12)
    assert abs(axis.pitch_m_rad) < 1e-12 and axis.out_of_phase < 1e-9


def test_parameters_named_like_analysis_options_reach_the_model():
    """A mass called ``t`` (the time argument of the impulse and step responses): the
    report passes the model's values apart from the analysis options, so the mass-spring
    block on k = 100 N/m with m = 4 kg has the root pair +-j sqrt(k/m) = +-5j 1/s, its
    steady-state gain from force to position is 1/k and its step response ends there."""
    from symeom import Actuator, Parameter, Sensor

    mass = Parameter("t", 1.0, "kg", "the block's mass")
    s = System("block", [mass])
    s.add(Body("block", mass=mass.symbol, location=(0, 0, 0)))
    s.add(RigidPoint("guide", ("block", "ground"), (0, 0, 0), forces=2, moments=3,
                     axis=(0, 0, 1)))
    s.add(Spring("spring", ("block", "ground"), ((0, 0, 0), (0, 0, -1)), stiffness=100))
    s.add(Actuator("force", ("block", "ground"), ((0, 0, 0), (0, 0, -1))))
    s.add(Sensor("z", ("block", "ground"), ((0, 0, 0), (0, 0, -1))))
    res = symeom.report(symeom.derive(s), point={"t": 4.0}, quick=True)
    np.testing.assert_allclose(sorted(res.modal.eigenvalues, key=np.imag), [-5j, 5j],
                               atol=1e-12)
    np.testing.assert_allclose(np.abs(res.gain), [[1 / 100]], rtol=1e-12)


def test_four_bar_coupler_turns_about_the_kennedy_instant_centre():
    """Kennedy's theorem: the instant centre of the coupler (2) relative to the ground
    lies on the line of the crank (ground pivot O to joint P) and on the line of the
    rocker (ground pivot G to joint Q); their intersection, solved by hand::

        O + a (P - O) = G + b (Q - G)   (two linear equations in a, b).

    The example's default is a parallelogram (crank and rocker parallel): the coupler
    translates, its centre is at infinity.
    """
    from symeom.models.eom_examples.four_bar import four_bar

    for kwargs in ({"l3": 0.7, "phi": 2.0}, {"l1": 1.2, "l3": 0.8, "phi": 1.6}):
        system = four_bar(**kwargs)
        res = symeom.report(system, convention="eom")
        P, Q, G = (np.array(system[n].location, dtype=float).ravel()[:2]
                   for n in ("pin 2", "pin 3", "pin 4"))
        O = np.zeros(2)
        a, _ = np.linalg.solve(np.column_stack([P - O, -(Q - G)]), G - O)
        kennedy = O + a * (P - O)
        bodies = res.body_modes.bodies
        for mode in res.centres:
            coupler = mode[bodies.index("body 2")]
            np.testing.assert_allclose(coupler.point[:2], kennedy, rtol=1e-8, atol=1e-9)
            np.testing.assert_allclose(abs(coupler.direction[2]), 1.0, atol=1e-9)
            crank, rocker = mode[bodies.index("body 1")], mode[bodies.index("body 3")]
            np.testing.assert_allclose(crank.point[:2], O, atol=1e-9)
            np.testing.assert_allclose(rocker.point[:2], G, atol=1e-9)
    res = symeom.report(four_bar(), convention="eom")
    assert res.centres[0][res.body_modes.bodies.index("body 2")].at_infinity


def swing_axle_car(e: float = 0.25, hj: float = 0.3, half_track: float = 0.75) -> System:
    """A chassis on two swing axles in the y-z plane: each axle is pinned to the ground
    at its tyre contact (0, +-half_track, 0) (no slip, rigid tyre) and hinged to the
    chassis about x at (0, +-e, hj); springs between chassis and axles.  One degree of
    freedom: the chassis rolls."""
    s = System("swing axle car")
    s.add(Body("chassis", mass=800.0, inertia=(300.0, 1000.0, 1000.0), location=(0, 0, 0.55)))
    for side, sign in (("left", 1), ("right", -1)):
        y_c, y_p = sign * half_track, sign * e
        s.add(Body(f"{side} axle", mass=40.0, inertia=(2.0, 1.0, 2.0),
                   location=(0, 0.5 * (y_c + y_p), 0.5 * hj)))
        s.add(RigidPoint(f"{side} contact", (f"{side} axle", "ground"), (0, y_c, 0),
                         forces=2, moments=0, axis=(1, 0, 0)))
        s.add(RigidPoint(f"{side} pivot", (f"{side} axle", "chassis"), (0, y_p, hj),
                         forces=3, moments=2, axis=(1, 0, 0)))
        s.add(Spring(f"{side} spring", ("chassis", f"{side} axle"),
                     ((0, sign * 0.6, 0.6), (0, sign * 0.6, 0.3 * hj)), stiffness=20000.0,
                     damping=800.0))
    s.add(RigidPoint("planar", ("chassis", "ground"), (0, 0, 0.55), forces=1, moments=2,
                     axis=(1, 0, 0)))
    return s


def test_swing_axle_roll_centre_is_where_the_hand_geometry_puts_it():
    """The line from each tyre contact (half_track, 0) through its axle pivot (e, hj)
    meets the centre line at the height ``hj * half_track / (half_track - e)``
    (similar triangles): the roll centre, 0.45 m for (0.25, 0.3, 0.75)."""
    for e, hj, t in ((0.25, 0.3, 0.75), (0.0, 0.35, 0.7), (0.4, 0.2, 0.8)):
        res = symeom.report(swing_axle_car(e, hj, t))
        chassis = res.centres[0][res.body_modes.bodies.index("chassis")]
        np.testing.assert_allclose(chassis.point, [0, 0, hj * t / (t - e)], atol=1e-9)
        np.testing.assert_allclose(abs(chassis.direction[0]), 1.0, atol=1e-12)


def test_translation_has_its_axis_at_infinity():
    from symeom.analysis.screw import rotation_centre

    ax = rotation_centre([0, 0, 1], [0.0, 0.0, 0.3], [0, 0, 0])
    assert ax.at_infinity and ax.moves and np.isnan(ax.point).all()
    rest = rotation_centre([0, 0, 1], [0, 0, 0], [0, 0, 0])
    assert not rest.moves


# ----------------------------------------------------------------------------- crossings
def test_bicycle_weave_and_capsize_speeds(installed_reports):
    """Meijaard et al. (2007): weave 4.2923825 m/s, capsize 6.0242620 m/s; to more digits
    the benchmark model's own critical speeds as eom_pkg's record holds them
    (``textbook_critical``, computed from the paper's M, C1, K0, K2, not from EoM)."""
    res = _example_report(installed_reports, "bicycle_rider")
    book = {c["mode"].split(":")[0]: c["x"] for c in reference("bicycle_rider")
            ["textbook_critical"]}
    np.testing.assert_allclose([book["oscillatory"], book["real"]], [4.2923825, 6.0242620],
                               rtol=1e-7)
    got = {c.kind: c for c in res.crossings}
    assert len(res.crossings) == 2 and res.sweep_parameter == "v"
    np.testing.assert_allclose(got["oscillatory"].value, book["oscillatory"], rtol=1e-8)
    assert got["oscillatory"].becomes == "stable"
    np.testing.assert_allclose(got["divergence"].value, book["real"], rtol=1e-8)
    assert got["divergence"].becomes == "unstable"


def test_bicycle_report_leaves_the_structural_zero_roots_out(installed_reports):
    """The bicycle at v = 5 m/s (eom convention): the report's modal table holds exactly
    the four roots of Meijaard et al. (2007), Table 2 (weave pair, capsize, castor); the
    heading and the lateral position (a Jordan block of zeros, which double precision
    resolves only to +-1e-5) are counted apart, as many as eom_pkg's record counts
    (``n_structural_zero_roots``).  Mode shapes, rotation centres, the animation's mode
    selector and the sweep have one entry per such root, none at 1e-5 1/s with a
    rotation centre 4.5e5 m away (the animation: one entry per real root and per
    pair).  The responses last five time constants of the
    slowest of those roots, the capsize: ``5 / 0.322866429 = 15.486 s`` (not 3500 s)."""
    from meijaard2007 import ROOTS_V5

    res, folder = installed_reports["eom_examples.bicycle_rider"]
    assert res.point.get("v", 5.0) == 5.0
    got = np.array([row.eigenvalue for row in res.modal.rows])
    assert got.size == ROOTS_V5.size
    np.testing.assert_allclose(np.sort_complex(got), np.sort_complex(ROOTS_V5), rtol=1e-8)
    case = next(c for c in reference("bicycle_rider")["cases"] if c["x"] == 5)
    assert res.structural_zeros == case["n_structural_zero_roots"] == 2
    assert len(res.tables["modes"][1]) == 4
    assert res.shapes.shapes.shape[1] == 4
    assert len(res.centres) == res.body_modes.motions.shape[0] == 4
    far = [ax.point for axes in res.centres for ax in axes if not ax.at_infinity]
    assert np.abs(far).max() < 100.0  # metres, not the 4.5e5 of a zero root
    assert res.sweep_roots.shape[1] == 4
    page = (folder / "report.html").read_text(encoding="utf-8")
    data = page.split("id='symeom-anim-data'")[1].split(">", 1)[1].split("</script>")[0]
    # one per real root and per pair: castor, weave, capsize
    assert len(json.loads(data)["modes"]) == 3
    capsize = -ROOTS_V5[2].real
    np.testing.assert_allclose(res.time_s[-1], 5 / capsize, rtol=1e-8)


def test_shimmy_stable_range(installed_reports):
    """Schwab & Meijaard's swivel wheel (the example's docstring): ``s^3 + (1 + mu)(v/l)
    s^2 + wn^2 s + (v/l) wn^2``, ``mu = (ab - r^2)/(a^2 + r^2)``, ``r^2 = 0.21 l^2``.
    Hurwitz for a cubic: stable iff ``(1 + mu) wn^2 (v/l) > (v/l) wn^2``, i.e. ``mu > 0``:
    ``a_l (1 - a_l) > 0.21``, so ``0.3 < a_l < 0.7``."""
    res = _example_report(installed_reports, "shimmy")
    values = [c.value for c in res.crossings]
    np.testing.assert_allclose(values, [0.3, 0.7], atol=1e-9)
    assert [c.becomes for c in res.crossings] == ["stable", "unstable"]
    assert all(c.kind == "oscillatory" for c in res.crossings)


def test_rolling_disc_critical_speed(installed_reports):
    """The upright rolling thin disc (inertias m r^2 (1/4, 1/2, 1/4)) is stable above
    ``sqrt(g r / 3)`` (Schwab & Meijaard 2003; the input file's comment)."""
    res = _example_report(installed_reports, "disk")
    (c,) = res.crossings
    np.testing.assert_allclose(c.value, np.sqrt(9.8 * 0.5 / 3), rtol=1e-8)
    assert c.becomes == "stable"


def test_truck_trailer_critical_speed(installed_reports):
    """Against exact algebra: ``det(s I - A(u)) = s^z q(s, u)`` with the state matrix in
    closed form (rational numbers); a real root crosses ``s = 0`` where ``q(0, u)``
    vanishes, found by exact root isolation in ``u``."""
    res = _example_report(installed_reports, "truck_trailer")
    A = res.equations.state_space()[0]
    u = next(p.symbol for p in res.equations.parameters if p.name == "u")
    s = sp.Symbol("s")
    A = A.applyfunc(lambda e: sp.nsimplify(e, rational=True))
    p = sp.Poly(sp.factor(sp.cancel((s * sp.eye(A.rows) - A).det(method="berkowitz"))), s)
    coeffs = p.all_coeffs()[::-1]
    q0 = next(c for c in coeffs if sp.simplify(c) != 0)
    num = sp.Poly(sp.numer(sp.together(q0)), u)
    roots = sorted(float(r) for r in num.real_roots() if 5 < float(r) < 40)
    (c,) = res.crossings
    assert c.kind == "divergence" and c.becomes == "unstable"
    np.testing.assert_allclose(c.value, roots[0], rtol=1e-9)


def test_conservative_system_has_no_crossings():
    """A spring-mass system without damping sits on the imaginary axis for every k."""
    from symeom.analysis.crossings import stability_crossings

    k = sp.Symbol("k", positive=True)
    s = System("smd", [symeom.Parameter("k", 100.0, "N/m", "stiffness")])
    s.add(Body("block", mass=1.0, location=(0, 0, 0)))
    s.add(RigidPoint("slider", ("block", "ground"), (0, 0, 0), forces=2, moments=3,
                     axis=(0, 0, 1)))
    s.add(Spring("spring", ("block", "ground"), ((0, 0, 0), (0, 0, -1)), stiffness=k))
    compiled = symeom.derive(s).compile()
    assert stability_crossings(compiled, "k", np.linspace(10, 1000, 30)) == []


# ----------------------------------------------------------------------------- every model
def test_every_installed_model_has_a_whole_report(installed_reports):
    """Each installed model's quick report: the folder, the page's sections, a modal row
    per state, the swept quantity where the model has an ARGUMENT it depends on."""
    assert set(installed_reports) == set(catalog.model_names())
    for name, (res, folder) in installed_reports.items():
        files = {p.name for p in folder.iterdir()}
        assert {"report.html", "README.txt", "symeom-report.json", "modes.csv",
                "items.csv", "drawing.png"} <= files, name
        page = (folder / "report.html").read_text(encoding="utf-8")
        for anchor in ("model", "statics", "modes", "sweep", "shapes", "frequency", "time"):
            assert f"id='{anchor}'" in page, (name, anchor)
        assert len(res.modal.rows) + res.structural_zeros == len(res.compiled.states), name
        if res.equations.inputs and res.equations.outputs:
            assert {"bode.png", "time.png", "frequency_response.csv"} <= files, name
        assert res.body_modes is not None or "centres" in res.notes, name
        if res.body_modes is not None:
            assert "symeom-anim" in page, name
        module = catalog.model_module(name)
        arg = getattr(module, "ARGUMENT", None)
        if arg and arg in {s.name for s in res.equations.free_symbols}:
            assert res.sweep_parameter == arg and "sweep.png" in files, name


def test_default_sweeps_of_the_examples(installed_reports):
    """The swept quantity is the example's ARGUMENT over the range eom_pkg runs it at."""
    from symeom.studies.model_report.run import EOM_SWEEPS

    for leaf, (lo, hi) in EOM_SWEEPS.items():
        res = installed_reports[f"eom_examples.{leaf}"][0]
        if res.sweep_parameter is None:
            continue
        assert (res.sweep_values[0], res.sweep_values[-1]) == (lo, hi), leaf


def _mathml_structure(markup: str) -> list:
    """The MathML of ``markup`` as nested lists: a token (mi, mn, mo) is its text, mtext
    ``("mtext", text)``, mrow its children in line, any other element ``(tag, *children)``."""
    import xml.etree.ElementTree as ET

    def walk(el) -> list:
        tag = el.tag.split("}")[-1]
        kids = [x for child in el for x in walk(child)]
        if tag in ("mi", "mn", "mo"):
            return [el.text]
        if tag == "mtext":
            return [("mtext", el.text)]
        if tag in ("mrow", "math"):
            return kids
        return [(tag, *kids)]

    assert markup.startswith("<math") and markup.endswith("</math>"), markup
    return walk(ET.fromstring(markup))


def test_latex_item_names_render_as_mathml(installed_reports):
    """EoM names items in LaTeX (the bicycle's actuator ``$m_{\\delta}$``, the yaw plane's
    ``$\\\\delta_{\\\\text{f}}$`` with an Octave string's doubled backslashes): the item
    table shows them as MathML, by LaTeX's rules (a script takes one token or a group;
    Greek letters by name, ``\\phi`` the stroked phi and ``\\varphi`` the open one; ``-`` a
    minus sign; ``\\text`` and ``\\mathrm`` upright), never as ``$...$`` source; markup in
    a name stays text."""
    from symeom.studies.latex_names import name_markup

    def shape(name: str) -> list:
        return _mathml_structure(name_markup(name))

    assert shape("$m_{\\delta}$") == [("msub", "m", "\u03b4")]
    assert shape("$\\\\delta_{\\\\text{f}}$") == [("msub", "\u03b4", ("mtext", "f"))]
    assert shape("$z_20$") == [("msub", "z", "2"), "0"]
    assert shape("$z_2-z_0$") == [("msub", "z", "2"), "\u2212", ("msub", "z", "0")]
    assert shape("$\\phi$") == ["\u03d5"] and shape("$\\varphi$") == ["\u03c6"]
    assert shape("$\\omega_{\\mathrm{n}}$") == [("msub", "\u03c9", ("mtext", "n"))]
    assert shape("$\\dot{x}_1$") == [("msub", ("mover", "x", "\u02d9"), "1")]
    assert shape("$\\frac{a}{2}$") == [("mfrac", "a", "2")]
    assert shape("$\\text{a<b} & c$") == [("mtext", "a<b"), "&", "c"]
    assert "<script" not in name_markup("$\\text{<script>x</script>}$")
    assert name_markup("$a_$ rear") == "$a_$ rear"  # not LaTeX: text
    assert name_markup("a <b>") == "a &lt;b&gt;"
    assert name_markup("cost $5") == "cost $5"  # one dollar sign: text
    page = (installed_reports["eom_examples.bicycle_rider"][1] / "report.html").read_text(
        encoding="utf-8")
    items = page.split("Items (items.csv)")[1].split("</table>")[0]
    assert "$" not in items
    assert "<td>" + name_markup("$m_{\\delta}$") + "</td>" in items
