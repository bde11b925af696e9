"""The half car with wings study (``symeom study half-car-wings --quick``)."""

from __future__ import annotations

import base64
import csv
import math
import re

import numpy as np
import pytest

import symeom
from symeom.studies.half_car_wings import SECTIONS, batched_ride, critical_speeds, derive_models

# thesis Table B.3 (configuration C, EoM's convention, 50 m/s), upper half plane
TABLE_B3 = [(-9.59, 79.49), (-11.74, 79.82), (-0.88, 6.22), (-0.19, 0.0), (-0.64, 0.0)]
TABLE_B1 = [(-12.24, 81.17), (-10.08, 81.14), (-0.71, 8.25), (-0.36, 4.89)]


def read_csv(path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def floats(rows, key) -> np.ndarray:
    return np.array([float(r[key]) for r in rows])


@pytest.fixture(scope="module")
def models():
    return derive_models()


def test_run_succeeds_with_progress(quick_study):
    assert quick_study["code"] == 0
    lines = quick_study["stdout"].splitlines()
    for k in range(1, 10):
        assert any(f"[{k}/9]" in line for line in lines), k
    assert "report written to" in lines[-1]


def test_every_section_present(quick_study):
    page = quick_study["html"]
    for i, title in enumerate(SECTIONS, 1):
        assert f"<h2 id='s{i}'>{i}. {title}</h2>" in page
    # each section states its numbers in text: a paragraph with digits follows each heading
    parts = re.split(r"<h2 id='s\d'>", page)[1:]
    assert len(parts) == 9
    for part in parts:
        assert re.search(r"<p[^>]*>[^<]*\d", part), part[:200]


def test_figures_embedded_and_written(quick_study):
    page, out = quick_study["html"], quick_study["out"]
    srcs = re.findall(r"<img[^>]*src='([^']*)'", page)
    assert len(srcs) == 6
    for src in srcs:
        assert src.startswith("data:image/png;base64,")
        assert base64.b64decode(src.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(list(out.glob("*.png"))) >= 6


def test_equations_are_mathml(quick_study):
    page = quick_study["html"]
    assert page.count("<math ") >= 6
    assert "$$" not in page and "\\frac" not in page


def test_csv_numbers_finite(quick_study):
    out = quick_study["out"]
    for name in ("orientation_rms", "frequency_response", "frequency_bands", "wing_angles",
                 "eigenvalues_50ms", "conventions_eigenvalues"):
        rows = read_csv(out / f"{name}.csv")
        assert rows, name
        for r in rows:
            for k, v in r.items():
                try:
                    x = float(v)
                except ValueError:
                    continue
                assert math.isfinite(x), (name, k, v)
    sens = read_csv(out / "sensitivity_map.csv")
    assert len(sens) == 81
    crit = floats(sens, "critical_consistent")
    assert not np.isnan(crit).any() and (crit > 0).all()   # inf = stable up to 100 m/s
    stable = crit > 50
    assert np.isfinite(floats(sens, "a_v_m_s2")[stable]).all()
    assert np.isnan(floats(sens, "a_v_m_s2")[~stable]).all()
    ride = read_csv(out / "ride_quality.csv")
    assert [r["configuration"] for r in ride] == ["no wings", *"ABCDEFGHIJ"]
    for key in ("bounce_rms_m", "pitch_rms_rad", "bounce_acc_wk_m_s2", "a_v_m_s2"):
        assert np.isfinite(floats(ride, key)).all(), key


def test_eom_convention_reproduces_table_b3_in_report(quick_study):
    rows = [r for r in read_csv(quick_study["out"] / "conventions_eigenvalues.csv")
            if r["model"] == "C" and r["convention"] == "eom"]
    s = floats(rows, "real_rad_s") + 1j * floats(rows, "imag_rad_s")
    upper = [z for z in s if z.imag >= 0]
    assert len(upper) == 5
    for re_, im in TABLE_B3:
        z = min(upper, key=lambda z: abs(z - complex(re_, im)))
        assert (round(z.real, 2), round(z.imag, 2)) == (re_, im)
    rows = [r for r in read_csv(quick_study["out"] / "conventions_eigenvalues.csv")
            if r["model"] == "no wings" and r["convention"] == "eom"]
    s = floats(rows, "real_rad_s") + 1j * floats(rows, "imag_rad_s")
    for re_, im in TABLE_B1:
        z = min(s, key=lambda z: abs(z - complex(re_, im)))
        assert (round(z.real, 2), round(z.imag, 2)) == (re_, im)
    page = quick_study["html"]
    for text in ("-11.74 + 79.82i", "-9.59 + 79.49i", "-0.88 + 6.22i", "-12.24 + 81.17i"):
        assert text in page


def test_critical_speeds_match_independent_values(quick_study):
    crit = {r["configuration"]: r for r in read_csv(quick_study["out"] / "critical_speeds.csv")}
    # EoM's convention: C unstable just above 50 m/s (thesis Table 5.3 at 51 m/s)
    assert 50.0 < float(crit["C"]["critical_speed_eom_m_s"]) < 51.0
    assert float(crit["no wings"]["critical_speed_consistent_m_s"]) == math.inf
    assert float(crit["C"]["critical_speed_consistent_m_s"]) == pytest.approx(55.07, abs=0.01)


def test_vectorised_numbers_equal_library_functions(models):
    num = models.wings["consistent"]
    params = dict(hoff=0.1, voff_f=0.0, voff_r=0.005)
    ref = symeom.critical_speed(num, low=1.0, high=100.0, n=100, **params).speed_m_s
    grid = critical_speeds(num, np.linspace(1.0, 100.0, 100), hoff=0.1,
                           voff_f=np.array([0.0, 0.01]), voff_r=np.array([0.005, 0.01]))
    assert grid[0] == pytest.approx(ref, abs=1e-6)
    d = symeom.critical_speed(num, low=1.0, high=100.0, n=100, hoff=0.1, voff_f=0.01,
                              voff_r=0.01).speed_m_s
    assert grid[1] == pytest.approx(d, abs=1e-6)
    r = batched_ride(num, 50.0, 5, 6000, **params)
    kw = dict(u_m_s=50.0, road_class=5, wheelbase_m=2.885, inputs=["front_bump", "rear_bump"],
              **params)
    rb = symeom.ride_rms(num, "bounce", **kw)["bounce"]
    aw = symeom.weighted_rms_acceleration(num, "bounce", weighting="Wk", output_derivative=2,
                                          **kw)["bounce"]
    ap = symeom.weighted_rms_acceleration(num, "pitch", weighting="We", output_derivative=2,
                                          **kw)["pitch"]
    assert float(r["bounce_rms_m"]) == pytest.approx(rb, rel=1e-9)
    assert float(r["bounce_acc_wk_m_s2"]) == pytest.approx(aw, rel=1e-9)
    assert float(r["pitch_acc_we_rad_s2"]) == pytest.approx(ap / 2.885, rel=1e-9)


def test_optimum_is_feasible_and_reported(quick_study):
    rows = read_csv(quick_study["out"] / "optimal_linkage.csv")
    assert rows[0]["case"] == "configuration C"
    opt = [r for r in rows[1:] if r["feasible"] == "True"]
    assert opt, "no feasible optimum"
    for r in opt:
        assert float(r["critical_speed_m_s"]) >= 60.0 - 1e-3
        assert 0.0 <= float(r["voff_f_m"]) <= 0.04 and 0.0 <= float(r["voff_r_m"]) <= 0.04
    assert "Optimal linkage vs configuration C" in quick_study["html"]
