"""The pages of the half car with wings report, one function per section.

:func:`render_study` turns :class:`~.compute.StudyResults` into ``report.html``
with the generic builder of :mod:`symeom.studies.html`.
"""

from __future__ import annotations

import html
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp

from ..html import HtmlReport, readable
from .section_unsteady import beyond_headlines, section_beyond_quasi_steady

__all__ = ["FIGURES", "SECTIONS", "headlines", "render_study"]


THESIS_B1 = [complex(-12.24, 81.17), complex(-10.08, 81.14), complex(-0.71, 8.25),
             complex(-0.36, 4.89)]
THESIS_B3 = [complex(-9.59, 79.49), complex(-11.74, 79.82), complex(-0.88, 6.22),
             complex(-0.19, 0), complex(-0.64, 0)]
SECTIONS = ("The model", "Wing orientation", "Wing sensitivity", "Frequency responses",
            "Wing tilt angles", "Unsprung masses and speed", "Ride quality",
            "Optimal linkage", "Both conventions", "Beyond quasi-steady")
#: the report's figures, in order (also written as ``<name>.png``)
FIGURES = ("model_schematic", "orientation_time", "sensitivity_maps", "frequency_responses",
           "wing_angles", "root_locus", "beyond_quasi_steady")


def _signed(x: float, decimals: int = 1) -> str:
    """``+1.4``, ``-0.5``, and ``0.0`` rather than ``-0.0``."""
    text = f"{x:+.{decimals}f}"
    return text[1:] if float(text) == 0 else text


def _pct(new: float, old: float) -> str:
    """Relative change in per cent: whole per cent, one decimal below 1 % (never "+0 %")."""
    change = 100 * (new / old - 1)
    return f"{_signed(change, 1 if abs(change) < 1 else 0)} %"


def _mm(x: float) -> str:
    """A length [m] in mm with three decimals (``0.000``, never ``1.865e-12``)."""
    text = f"{1000 * x:.3f}"
    return "0.000" if float(text) == 0 else text


def _upper(eigs: np.ndarray) -> list[complex]:
    """Roots with Im >= 0, ordered like the thesis tables (|s| descending)."""
    from ...analysis import modal_order

    s = np.asarray(eigs)[modal_order(eigs)]
    return [complex(z) for z in s if z.imag >= -1e-12]


def _crit_text(x: float) -> str:
    return "none below 100 m/s" if np.isinf(x) else f"{x:.2f} m/s"


def _section_model(rep: HtmlReport, res: Any) -> None:
    from .figures import draw_schematic

    m = res.models
    rep.paragraph(
        "The thesis half car (Table 4.1: m = 1730 kg, I = 3267 kg m², a = 1.189 m, "
        "b = 1.696 m, kf = 35 kN/m, kr = 38 kN/m, cf = 1000 N s/m, cr = 1200 N s/m, "
        "kt = 300 kN/m, muf = mur = 50 kg) with two flat-plate wings (span 2 m, chord "
        "0.35 m, α0 = −5°, 5 kg and 0.1 kg m² each) hinged to the chassis and tilted by "
        "bell cranks (5 kg) driven by the suspension travel.  Wing sensitivity "
        "dα/dx = l_BC/(l_AB l_DE) (thesis eq. 5.3) with l_AB = hoff = 0.1 m, l_DE = 0.1 m "
        "and l_BC = 0.046 m − voff: 4.6 rad/m at voff = 0.  Coordinates: chassis bounce z "
        "[m], chassis pitch θ [rad], front and rear unsprung z [m]; the wings and cranks "
        "are eliminated by the links.  Inputs: front and rear road heights [m].")
    rep.figure(draw_schematic(m.system), "model_schematic",
               "Figure 1. Schematic side view drawn from the model's items (configuration C): "
               "springs = suspensions and tyres, red = pushrods and drag links, dark red = "
               "bell cranks and wing arms, blue = wings, open circles = hinges on the chassis.")
    rows = []
    for item in m.system.items:
        bodies = getattr(item, "bodies", None) or (getattr(item, "body", None),)
        rows.append((item.name, type(item).__name__,
                     ", ".join(str(b) for b in bodies if b is not None) or "–"))
    rep.table(("item", "type", "bodies"), rows, f"Table 1.1. The {len(rows)} items of the "
              "model (configuration C).")
    eqs = m.equations[("wings", "consistent")]
    sym = {p.name: p.symbol for p in eqs.parameters}
    r_f, r_r = sp.symbols("r_f r_r", positive=True)
    shown = eqs.subs({sym["muf"]: 50, sym["mur"]: 50,
                      sym["voff_f"]: sp.Rational(23, 500) - sym["hoff"] * r_f,
                      sym["voff_r"]: sp.Rational(23, 500) - sym["hoff"] * r_r})
    rep.paragraph(
        "Closed-form equations M q'' + C q' + K q = F w (w = front and rear road heights "
        "[m]), consistent convention, derived once in "
        f"{eqs.derivation_seconds:.1f} s"
        + (" (this run read them from the equation cache)"
           if getattr(m, "cached", {}).get("wings, consistent") else "")
        + " with u, hoff, voff_f, voff_r (and "
        "muf, mur, here set to 50 kg) symbolic and all other parameters as numbers.  Shown "
        "with the bell-crank ratios r_f = (0.046 m − voff_f)/hoff and r_r = (0.046 m − "
        "voff_r)/hoff (= l_BC/l_AB; wing sensitivity dα/dx = r/l_DE = 10 r rad/m), entries "
        "expanded, numbers to 4 significant digits, SI units.  q = (chassis_z, "
        "chassis_pitch, front_unsprung_z, rear_unsprung_z).  The wings add u-proportional "
        "damping (C) and u²·r stiffness (K): the aerodynamic force follows the tilt, which "
        "follows the suspension travel.  The r² terms in M are the cranks' and wings' inertia "
        "seen through the linkage.  G (the w' term) is zero.")
    for name in ("M", "C", "K", "F"):
        rep.equation(name, readable(getattr(shown, name)))


def _section_orientation(rep: HtmlReport, res: Any) -> None:
    from .figures import plot_time_histories

    o = res.orientation
    rows = {(r["convention"], r["configuration"]): r for r in o["rows"]}
    base, a, b = (rows[("consistent", c)] for c in ("no wings", "A", "B"))
    rep.paragraph(
        f"Same seeded ISO 8608 level-5 road (L = 1000 m, B = 0.05 m, seed "
        f"{res.settings.seed}) under both axles, front input z(u t), rear z(u t − (a+b)), "
        f"u = 50 m/s, {res.settings.duration_s:g} s, time step {res.settings.dt_s:g} s; "
        f"consistent convention (EoM's in the table).  Configuration A (bell-crank hinges "
        "between the axles) changes the bounce RMS by "
        f"{_pct(a['bounce_rms_m'], base['bounce_rms_m'])} "
        f"and the pitch RMS by {_pct(a['pitch_rms_rad'], base['pitch_rms_rad'])}; configuration "
        f"B (hinges outboard) by {_pct(b['bounce_rms_m'], base['bounce_rms_m'])} and "
        f"{_pct(b['pitch_rms_rad'], base['pitch_rms_rad'])}.  As in the thesis, B is the "
        "orientation that helps (peak pitch "
        f"{base['pitch_peak_rad']:.3f} → {b['pitch_peak_rad']:.3f} rad), although the "
        "displacement RMS values, dominated by long wavelengths the car follows, change "
        "little in bounce.")
    rep.table(("convention", "configuration", "bounce RMS [m]", "bounce peak [m]",
               "pitch RMS [rad]", "pitch peak [rad]"),
              [(r["convention"], r["configuration"], r["bounce_rms_m"], r["bounce_peak_m"],
                r["pitch_rms_rad"], r["pitch_peak_rad"]) for r in o["rows"]],
              "Table 2.1. Time-domain RMS and peak values, level-5 road, 50 m/s.")
    rep.figure(plot_time_histories(o["simulations"], "Level-5 road at 50 m/s, consistent "
                                   "convention (thesis Figs 5.3-5.4)"), "orientation_time",
               "Figure 2. Bounce and pitch time histories: no wings, configurations A and B.")


def _section_sensitivity(rep: HtmlReport, res: Any) -> None:
    from .configuration import CONFIGURATIONS
    from .figures import plot_sensitivity_maps

    s = res.sensitivity
    n = res.settings.grid_n
    cc, ce = s["critical_consistent"], s["critical_eom"]
    marks = {c: ((CONFIGURATIONS[c] or {})["voff_f"], (CONFIGURATIONS[c] or {})["voff_r"])
             for c in ("C", "D", "E", "F")}
    best = res.optimum.get("best")
    av = s["a_v_m_s2"]
    i = np.unravel_index(np.nanargmin(av), av.shape)
    rep.paragraph(
        f"{n} × {n} grid of front and rear bell-crank offsets voff_f, voff_r = 0 … "
        f"{1000 * res.settings.voff_max_m:g} mm (dα/dx = 4.6 … "
        f"{(0.046 - res.settings.voff_max_m) / 0.01:.1f} rad/m), hoff = 0.1 m, mbc = 5 kg.  "
        "Critical speed = first speed at which an eigenvalue enters Re(s) > 0 (batched "
        "eigenvalues on a speed grid, then a vectorised bisection).  Consistent convention: "
        f"critical speeds {np.min(cc):.1f} … {np.max(np.minimum(cc, 100)):.1f} m/s, stable "
        f"at 50 m/s in {100 * np.mean(cc > 50):.0f} % of the map; EoM's convention: "
        f"{np.min(ce):.1f} … {np.max(np.minimum(ce, 100)):.1f} m/s, stable at 50 m/s in "
        f"{100 * np.mean(ce > 50):.0f} % (the thesis Figs 5.7-5.8 show this map: the most "
        "sensitive linkages are unstable near 50 m/s).  The loss of stability is a "
        "divergence (a real root crossing zero).  Ride at 50 m/s on a class 5 (C-D) road, "
        "frequency domain with the wheelbase filter (consistent): a_v = "
        f"{np.nanmin(av):.3f} … {np.nanmax(av):.3f} m/s² (no wings "
        f"{s['a_v_m_s2_nowings']:.3f} m/s²), lowest at voff_f = {1000 * s['voff_f'][i]:.1f} mm, "
        f"voff_r = {1000 * s['voff_r'][i]:.1f} mm — the most sensitive corner, right at the "
        "stability limit.")
    rep.figure(plot_sensitivity_maps(s, marks, (best["voff_f_m"], best["voff_r_m"])
                                     if best else None), "sensitivity_maps",
               "Figure 3. Critical speed in both conventions, ISO 2631-1 a_v and pitch RMS "
               "(consistent; blank = unstable at 50 m/s) over the linkage offsets.")


def _section_frequency(rep: HtmlReport, res: Any) -> None:
    from .figures import plot_frequency_responses

    fr = res.frequency
    b50 = [b for b in fr["bands"] if b["speed_m_s"] == 50]
    rep.paragraph(
        "Bounce z and pitch (a+b)θ per metre of road, front and rear inputs combined by the "
        "wheelbase filter G_f + G_r e^(−jω(a+b)/u) (thesis eq. 4.20), consistent convention, "
        "no wings vs configuration C.  Mean change of configuration C in dB: "
        + "; ".join(f"{b['speed_m_s']:g} m/s, {b['band_hz']} Hz: bounce "
                    f"{_signed(b['bounce_change_db'])}, pitch {_signed(b['pitch_change_db'])}"
                    for b in fr["bands"])
        + f".  At 50 m/s the wings lower both responses by about "
        f"{-b50[1]['bounce_change_db']:.0f} dB between 1 and 10 Hz (thesis: about 5 dB) and "
        "raise pitch below 1 Hz; at 10 m/s they hardly matter.  The wheelbase filter's "
        "zeros (bounce at odd multiples of u/(2(a+b)), pitch at multiples of u/(a+b)) move "
        "up with speed.")
    rep.table(("speed [m/s]", "band [Hz]", "bounce change [dB]", "pitch change [dB]"),
              [(b["speed_m_s"], b["band_hz"], b["bounce_change_db"], b["pitch_change_db"])
               for b in fr["bands"]], "Table 4.1. Configuration C minus no wings, mean over "
              "each band (log-spaced points).", digits=3)
    rep.figure(plot_frequency_responses(fr), "frequency_responses",
               "Figure 4. Wheelbase-filtered frequency responses (thesis Figs 5.13, "
               "5.32-5.34).")


def _section_wing_angles(rep: HtmlReport, res: Any) -> None:
    from .figures import plot_wing_angles

    wa = res.wing_angles
    r = {(x["road_level"], x["signal"]): x for x in wa["rows"]}
    f5, r5 = r[(5, "front_wing_angle")], r[(5, "rear_wing_angle")]
    f3, r3 = r[(3, "front_wing_angle")], r[(3, "rear_wing_angle")]
    rep.paragraph(
        "Wing tilt angle relative to the chassis (outputs front_wing_angle, rear_wing_angle "
        "[deg]) of configuration C at 50 m/s, consistent convention, on the level-5 road of "
        "section 2 and on a level-3 road with the same phases (so exactly 1/4 of the "
        f"amplitudes).  Level 5: front peak {f5['peak_deg']:.1f}° (RMS {f5['rms_deg']:.1f}°), "
        f"beyond ±{wa['stall_deg']:g}° for {100 * f5['fraction_beyond_stall']:.1f} % of the "
        f"time; rear peak {r5['peak_deg']:.1f}°, {100 * r5['fraction_beyond_stall']:.1f} % — "
        "the linear wing model is not valid there.  Level 3: front peak "
        f"{f3['peak_deg']:.1f}°, rear {r3['peak_deg']:.1f}° (thesis Figs 5.16-5.17: within "
        "±7° and ±5°), never beyond stall.  Most of the tilt is wheel-hop content "
        "(~13 Hz).  The angle of attack from body motion alone stays within "
        f"{r[(5, 'front_angle_of_attack')]['peak_deg']:.1f}° on level 5.")
    rep.table(("road level", "signal", "RMS [deg]", "peak [deg]", "time beyond stall"),
              [(x["road_level"], x["signal"], x["rms_deg"], x["peak_deg"],
                f"{100 * x['fraction_beyond_stall']:.1f} %") for x in wa["rows"]],
              "Table 5.1. Wing angles, configuration C, 50 m/s.")
    rep.figure(plot_wing_angles(wa), "wing_angles",
               "Figure 5. Wing tilt angles with the stall range (±15°) shaded (thesis Figs "
               "5.14-5.17).")


def _modal_rows(eigs: np.ndarray) -> list[tuple]:
    from ...analysis import modal_order
    from ...analysis.modal import ModalTable

    tab = ModalTable(np.asarray(eigs)[modal_order(eigs)], {})
    return [(r.num, r.real, r.imag, r.omega_n_hz, r.zeta, r.tau_s) for r in tab.rows]


def _section_masses(rep: HtmlReport, res: Any) -> None:
    from .figures import plot_root_locus

    ms = res.masses_speeds
    crit = {r["configuration"]: r for r in ms["critical"]}
    hop = {c: max(abs(z.imag) for z in e) / (2 * np.pi) for c, e in ms["eigenvalues"].items()}
    rep.paragraph(
        "Configurations G-J keep the linkage of C and change the unsprung masses (Table "
        "5.2: G 70/70, H 30/70, I 70/30, J 40/60 kg front/rear), consistent convention, "
        "u = 50 m/s.  The body modes do not change (the wings act through the suspension "
        "travel, not the wheel mass), the critical speed stays "
        f"{_crit_text(crit['C']['critical_speed_consistent_m_s'])} for C and G-J, and "
        "the highest wheel-hop frequency moves from "
        f"{hop['C']:.1f} Hz (50 kg) to {hop['G']:.1f} Hz (G, 70 kg) and {hop['H']:.1f} Hz "
        "(H, 30 kg front) — the thesis's 10-16 Hz.")
    rep.raw("<div class='group'>")
    for cfg, e in ms["eigenvalues"].items():
        rep.table(("mode", "real [rad/s]", "imag [rad/s]", "ω_n [Hz]", "ζ", "τ [s]"),
                  _modal_rows(e), f"Table 6.{list(ms['eigenvalues']).index(cfg) + 1}. "
                  f"Eigenvalues, {cfg}, 50 m/s, consistent convention.")
    rep.raw("</div>")
    rep.table(("configuration", "critical speed, consistent [m/s]",
               "critical speed, EoM's convention [m/s]"),
              [(r["configuration"], r["critical_speed_consistent_m_s"],
                r["critical_speed_eom_m_s"]) for r in ms["critical"]],
              "Table 6.7. Critical speed per configuration, search 1-100 m/s ('none': "
              "stable throughout).")
    rows = ms["speed_rows"]
    rep.paragraph(
        "Speed effect (section 5.4 of the thesis), class 5 road, frequency domain: the wings' "
        "gain in a_v grows with speed, "
        + "; ".join(f"{r1['speed_m_s']:g} m/s: {r0['a_v_m_s2']:.3f} → "
                    f"{r1['a_v_m_s2']:.3f} m/s²" if r1["stable"] else
                    f"{r1['speed_m_s']:g} m/s: configuration C unstable"
                    for r0, r1 in zip(rows[0::2], rows[1::2], strict=True))
        + " (no wings → C).")
    rep.table(("speed [m/s]", "configuration", "stable", "bounce RMS [m]", "pitch RMS [rad]",
               "a_wz (Wk) [m/s²]", "a_wθ (We) [rad/s²]", "a_v [m/s²]"),
              [(r["speed_m_s"], r["configuration"], r["stable"], r["bounce_rms_m"],
                r["pitch_rms_rad"], r["bounce_acc_wk_m_s2"], r["pitch_acc_we_rad_s2"],
                r["a_v_m_s2"]) for r in rows], "Table 6.8. Ride over speed (consistent).")
    rep.figure(plot_root_locus(ms["locus_speeds"], ms["loci"]), "root_locus",
               "Figure 6. Root locus over 10-70 m/s, consistent convention: no wings (its "
               "roots do not move with speed in this convention) and configuration C.")


def _section_ride(rep: HtmlReport, res: Any) -> None:
    rows = res.ride["rows"]
    by = {r["configuration"]: r for r in rows}
    best = min((r for r in rows if r["stable_consistent"]), key=lambda r: r["a_v_m_s2"])
    rep.paragraph(
        "ISO 2631-1 frequency-weighted RMS accelerations at the chassis CG, class 5 (C-D) "
        "road, 50 m/s, wheelbase filter, frequency domain (exact for the stationary random "
        "road): a_wz = Wk-weighted vertical acceleration, a_wθ = We-weighted pitch "
        "acceleration and a_v = √(a_wz² + (0.4 m/rad · a_wθ)²) (seat-surface factor for "
        "pitch).  Consistent convention, with a_v in EoM's convention in the last column.  "
        f"Without wings a_v = {by['no wings']['a_v_m_s2']:.3f} m/s²; configuration C "
        f"{by['C']['a_v_m_s2']:.3f} m/s² "
        f"({_pct(by['C']['a_v_m_s2'], by['no wings']['a_v_m_s2'])}), A "
        f"{by['A']['a_v_m_s2']:.3f} m/s² ({_pct(by['A']['a_v_m_s2'], by['no wings']['a_v_m_s2'])}"
        f"), lowest {best['configuration']} {best['a_v_m_s2']:.3f} m/s².  Unsprung masses "
        "(same linkage as C): a_wz "
        + ", ".join(f"{c} {by[c]['bounce_acc_wk_m_s2']:.3f}" for c in ("C", "G", "H", "I", "J"))
        + " m/s² — unlike the displacements of section 6, the weighted acceleration, which "
        "stresses 4-8 Hz, does depend on the wheel masses.")
    rep.table(("configuration", "bounce RMS [m]", "pitch RMS [rad]", "a_wz (Wk) [m/s²]",
               "a_wθ (We) [rad/s²]", "a_v [m/s²]", "a_v, EoM's convention [m/s²]"),
              [(r["configuration"], r["bounce_rms_m"], r["pitch_rms_rad"],
                r["bounce_acc_wk_m_s2"], r["pitch_acc_we_rad_s2"], r["a_v_m_s2"],
                r["a_v_m_s2_eom"] if r["stable_eom"] else "unstable") for r in rows],
              "Table 7.1. Ride quality of every configuration, 50 m/s, class 5 road.")


def _section_optimum(rep: HtmlReport, res: Any) -> None:
    o = res.optimum
    c, best, nw = o["C"], o["best"], o["nowings"]
    cols = ("voff_f_m", "voff_r_m", "ratio_front_rad_m", "ratio_rear_rad_m",
            "critical_speed_m_s", "bounce_rms_m", "pitch_rms_rad", "bounce_acc_wk_m_s2",
            "pitch_acc_we_rad_s2", "a_v_m_s2")
    header = ("case", "voff_f [mm]", "voff_r [mm]", "dα/dx front [rad/m]", "dα/dx rear [rad/m]",
              "critical speed [m/s]", "bounce RMS [m]", "pitch RMS [rad]", "a_wz [m/s²]",
              "a_wθ [rad/s²]", "a_v [m/s²]")
    def cells(r: dict) -> tuple:
        return (_mm(r["voff_f_m"]), _mm(r["voff_r_m"])) + tuple(r[k] for k in cols[2:])

    rows = [("configuration C (fails the constraint)" if c["critical_speed_m_s"] <
             o["required_m_s"] else "configuration C",) + cells(c)]
    rows += [(f"SLSQP from {r['start']}" + ("" if r["feasible"] else " (infeasible)"),)
             + cells(r) for r in o["runs"]]
    rows.append(("no wings", "–", "–", "–", "–", "none", nw["bounce_rms_m"],
                 nw["pitch_rms_rad"], nw["bounce_acc_wk_m_s2"], nw["pitch_acc_we_rad_s2"],
                 nw["a_v_m_s2"]))
    text = (f"Minimise a_v (section 7) at 50 m/s on the class 5 road over (voff_f, voff_r) "
            f"in [0, 0.04] m², hoff = 0.1 m, subject to a critical speed ≥ 1.2 × 50 = "
            f"{o['required_m_s']:g} m/s (as the stability margin −max Re(s) ≥ 0 on 1-"
            f"{o['required_m_s']:g} m/s), scipy.optimize SLSQP from configuration C and from "
            "the best feasible point of the map, consistent convention.  Configuration C "
            f"itself is infeasible (critical speed {c['critical_speed_m_s']:.1f} m/s), so the "
            "optimum may cost ride quality to gain the critical speed.  ")
    if best is None:
        text += "No feasible point was found."
    else:
        text += (f"Optimum: voff_f = {_mm(best['voff_f_m'])} mm, voff_r = "
                 f"{_mm(best['voff_r_m'])} mm (dα/dx = {best['ratio_front_rad_m']:.2f} / "
                 f"{best['ratio_rear_rad_m']:.2f} rad/m front / rear), critical speed "
                 f"{best['critical_speed_m_s']:.1f} m/s (the constraint is active), a_v = "
                 f"{best['a_v_m_s2']:.3f} m/s² vs {c['a_v_m_s2']:.3f} m/s² for C "
                 f"({_pct(best['a_v_m_s2'], c['a_v_m_s2'])}, but C fails the "
                 f"{o['required_m_s']:g} m/s constraint) and {nw['a_v_m_s2']:.3f} m/s² "
                 f"without wings.  Compared with C it changes the front sensitivity by "
                 f"{best['ratio_front_rad_m'] - c['ratio_front_rad_m']:+.2f} rad/m and the rear "
                 f"by {best['ratio_rear_rad_m'] - c['ratio_rear_rad_m']:+.2f} rad/m, gains "
                 f"{_pct(best['critical_speed_m_s'], c['critical_speed_m_s'])} critical speed, "
                 f"and changes the bounce RMS by {_pct(best['bounce_rms_m'], c['bounce_rms_m'])}"
                 f" and the pitch RMS by {_pct(best['pitch_rms_rad'], c['pitch_rms_rad'])}.")
    rep.paragraph(text)
    rep.table(header, rows, "Table 8.1. Optimal linkage vs configuration C (consistent).")


def _section_conventions(rep: HtmlReport, res: Any) -> None:
    cv = res.conventions
    e = cv["eigenvalues"]
    rep.paragraph(
        "EoM feeds dampers (and flex points, nonholonomic points, body-frame sensors) with "
        "each body's velocity in its own frame, w = p' + V p.  For a damper between two "
        "bodies that both move forward at u this adds u (θ1 − θ2) to the relative velocity, "
        "so the suspension dampers act like u-proportional stiffness and even the wingless "
        "car's eigenvalues depend on speed (K[0,1] gains (cf + cr) u).  The consistent "
        "convention uses the relative velocity of the two attachment points, which an exact "
        "nonlinear linearization gives; tyres and wings tied to the air or ground still see "
        "the slip and angle of attack from body rotation.  EoM's convention reproduces the "
        "thesis Tables B.1-B.4 digit for digit (left columns); the study uses the consistent "
        "convention everywhere else, with EoM's numbers alongside where the thesis quotes "
        "them (sections 2, 3, 6, 7).", css="note")
    for cfg, thesis, tab in (("no wings", THESIS_B1, "B.1"), ("C", THESIS_B3, "B.3")):
        eom, con = _upper(e[(cfg, "eom")]), _upper(e[(cfg, "consistent")])
        left = list(thesis)
        ordered = []
        for z in eom:
            k = int(np.argmin([abs(t - z) for t in left])) if left else -1
            ordered.append(left.pop(k) if k >= 0 else "")
        n = max(len(eom), len(con))
        rows = [(i + 1, ordered[i] if i < len(ordered) else "", eom[i] if i < len(eom) else "",
                 con[i] if i < len(con) else "") for i in range(n)]
        rep.table(("mode", f"thesis Table {tab}", "EoM's convention", "consistent"), rows,
                  f"Table 9.{1 if cfg == 'no wings' else 2}. Eigenvalues [rad/s] at 50 m/s, "
                  f"{cfg} (upper half plane; conjugates omitted).", digits=4)
    crit = cv["critical"]
    rep.table(("configuration", "critical speed, EoM's convention [m/s]",
               "critical speed, consistent [m/s]"),
              [(k, v["critical_speed_eom_m_s"], v["critical_speed_consistent_m_s"])
               for k, v in crit.items()],
              "Table 9.3. Critical speeds (thesis: C unstable just above 50 m/s, Table 5.3 at "
              "51 m/s has a positive real root).")
    nw = res.models.equations
    for conv in ("eom", "consistent"):
        rep.paragraph(f"Stiffness matrix of the car without wings, {conv} convention "
                      "(q = chassis_z, chassis_pitch, front_unsprung_z, rear_unsprung_z):")
        rep.equation("K", readable(nw[("no wings", conv)].K))


def headlines(res: Any) -> list[str]:
    """The study's headline numbers, one sentence each (report summary and closing lines)."""
    o, r = res.optimum, {x["configuration"]: x for x in res.ride["rows"]}
    crit = {x["configuration"]: x for x in res.masses_speeds["critical"]}
    best, c = o["best"], o["C"]
    if best is None:
        optimum = "The optimiser found no linkage with the required critical speed."
    else:
        fails = c["critical_speed_m_s"] < o["required_m_s"]
        optimum = (
            f"Optimal linkage with critical speed ≥ {o['required_m_s']:g} m/s: voff_f = "
            f"{_mm(best['voff_f_m'])} mm, voff_r = {_mm(best['voff_r_m'])} mm, a_v "
            f"{best['a_v_m_s2']:.3f} m/s² ({_pct(best['a_v_m_s2'], c['a_v_m_s2'])} vs C"
            + (f", which fails the {o['required_m_s']:g} m/s constraint with "
               f"{c['critical_speed_m_s']:.2f} m/s" if fails else "") + ").")
    return [
        "Configuration C critical speed: "
        f"{crit['C']['critical_speed_eom_m_s']:.2f} m/s in EoM's convention (thesis: unstable "
        f"above ~50 m/s), {crit['C']['critical_speed_consistent_m_s']:.2f} m/s in the "
        f"consistent one; B: {crit['B']['critical_speed_eom_m_s']:.2f} / "
        f"{crit['B']['critical_speed_consistent_m_s']:.2f} m/s; A and the wingless car do not "
        "lose stability below 100 m/s.",
        f"Ride at 50 m/s, class 5 road: a_v {r['no wings']['a_v_m_s2']:.3f} m/s² without "
        f"wings, {r['C']['a_v_m_s2']:.3f} m/s² with C "
        f"({_pct(r['C']['a_v_m_s2'], r['no wings']['a_v_m_s2'])}); pitch RMS "
        f"{_pct(r['C']['pitch_rms_rad'], r['no wings']['pitch_rms_rad'])}; A makes it worse "
        f"({_pct(r['A']['a_v_m_s2'], r['no wings']['a_v_m_s2'])}).",
        optimum,
        "On a level-5 road the wings of C tilt beyond ±15° (stall) "
        f"{100 * res.wing_angles['rows'][4]['fraction_beyond_stall']:.0f} % (front) of the "
        "time; on level 3 never.",
    ] + beyond_headlines(res)


def render_study(res: Any, out: Path, progress: Any = None) -> Path:
    """Render :class:`~.compute.StudyResults` into ``out/report.html`` (and PNGs).

    Parameters
    ----------
    res : StudyResults
    out : Path
        Folder of the report and its figures.
    progress : callable, optional
        Called with one line of text before each figure is written.

    Returns
    -------
    Path
        The report file.
    """
    done: list[str] = []

    def on_figure(name: str) -> None:
        done.append(name)
        if progress is not None:
            progress(f"      figure {len(done)}/{len(FIGURES)}: {name}.png")

    rep = HtmlReport("Half car with linkage-tilted wings: the thesis Chapter 5 study", out,
                     on_figure=on_figure)
    mode = "quick run, coarse grids" if res.settings.quick else "full run"
    cached = [k for k, v in getattr(res.models, "cached", {}).items() if v]
    rep.paragraph(
        f"Generated by <code>symeom study half-car-wings</code> ({mode}, "
        f"{sum(res.seconds.values()):.0f} s of computing"
        + (", equations from the disk cache" if cached else "") + ").  Convention: "
        "<b>consistent</b> unless a table says otherwise; EoM's convention, which reproduces "
        "the thesis tables, is shown alongside in sections 2, 3, 6, 7 and 9.  The numbers "
        "are also in the CSV files beside this page (SI units; <code>inf</code> = no critical "
        "speed in the range searched, <code>nan</code> = not computed because unstable; see "
        "README.txt).", escape=False)
    rep.raw("<ul>" + "".join(f"<li>{html.escape(s)}</li>" for s in headlines(res)) + "</ul>")
    rep.raw("<p>Sections: " + ", ".join(f"<a href='#s{i}'>{i}. {html.escape(t)}</a>"
                                        for i, t in enumerate(SECTIONS, 1)) + "</p>")
    renderers = (_section_model, _section_orientation, _section_sensitivity,
                 _section_frequency, _section_wing_angles, _section_masses, _section_ride,
                 _section_optimum, _section_conventions, section_beyond_quasi_steady)
    for i, (title, fn) in enumerate(zip(SECTIONS, renderers, strict=True), 1):
        rep.heading(f"{i}. {title}", anchor=f"s{i}")
        fn(rep, res)
    return rep.write(Path(out) / "report.html")
