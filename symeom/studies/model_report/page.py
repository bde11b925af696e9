"""The report page: one self-contained HTML file with a table of contents."""

from __future__ import annotations

import html
from pathlib import Path

import numpy as np
import sympy as sp

from ..html import HtmlReport, Markup, readable
from ..latex_names import name_markup
from .animation import animation_html
from .drawing import isometric_figure
from .tables import item_rows, numeric_matrices

__all__ = ["render_page"]

#: largest matrix shown on the page (bigger ones are in the CSV files)
MAX_SHOWN = 12
#: largest closed form shown (operations per matrix)
MAX_OPS = 300
SECTIONS = (("model", "The model"), ("statics", "Static equilibrium"),
            ("modes", "Modes"), ("sweep", "Sweep and stability crossings"),
            ("shapes", "Mode shapes and rotation centres"),
            ("frequency", "Frequency response"), ("time", "Time response"))


def _fig(rows=1, cols=1, h=3.6):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8, h * rows))
    fig.subplots_adjust(left=0.1, right=0.97, bottom=0.12 / rows, top=1 - 0.06 / rows,
                        hspace=0.35, wspace=0.3)
    return fig, fig.subplots(rows, cols, squeeze=False)


def _mode_label(r, k: int) -> str:
    row = r.modal.rows[k]
    s = row.eigenvalue
    if abs(s.imag) > 0:
        return f"mode {k + 1}: {row.omega_n_hz:.4g} Hz, zeta {row.zeta:.3g}"
    return f"mode {k + 1}: real root {s.real:.4g} 1/s"


def _modes_to_show(r) -> list[int]:
    """One row per real root and per pair (``+Im`` member); the modal table holds no
    structural zero root."""
    return [k for k, s in enumerate(np.asarray(r.modal.eigenvalues)) if s.imag >= 0]


def render_page(r, out: Path | None, label: str) -> HtmlReport:
    """The page of the report ``r`` (figures also written to ``out`` when given)."""
    eqs = r.equations
    page = HtmlReport(f"symeom report: {label}", out)
    toc = "".join(f"<li><a href='#{a}'>{html.escape(t)}</a></li>" for a, t in SECTIONS)
    at = {p.name: r.point.get(p.name, p.default) for p in r.compiled.parameters}
    point = ", ".join(f"{k} = {float(v):.6g}" for k, v in at.items()) or \
        "all parameters are numbers"
    page.paragraph(f"Reported point: {point}; convention {eqs.convention}; "
                   f"{len(eqs.coordinates)} coordinates, {len(eqs.inputs)} inputs, "
                   f"{len(eqs.outputs)} outputs. Computed in {r.seconds:.1f} s"
                   f"{' (quick mode: coarse grids)' if r.quick else ''}.")
    page.raw(f"<nav><h2>Contents</h2><ol>{toc}</ol></nav>")

    page.heading("The model", anchor="model")
    if eqs.system is not None:
        items = [[kind, Markup(name_markup(name)), *rest]
                 for kind, name, *rest in item_rows(eqs.system)]
        page.table(["type", "name", "bodies", "location(s) [m]"], items, "Items (items.csv)")
        page.figure(isometric_figure(r.drawing), "drawing", "The model from its items' "
                    "geometry (axonometric view)")
    free = sorted(s.name for s in eqs.free_symbols)
    nums = numeric_matrices(r)
    long = []
    for name in ("M", "C", "K", "F", "G"):
        m = getattr(eqs, name)
        if max(m.shape) > MAX_SHOWN or m.rows * m.cols == 0:
            page.paragraph(f"{name} is {m.rows} x {m.cols}: in matrix_{name}.csv (numbers "
                           "at the reported point).", css="note")
        elif free and sp.count_ops(m) <= MAX_OPS:
            page.equation(name, readable(m))
        else:
            if free:
                long.append(name)
            page.equation(name, readable(sp.Matrix(nums[name])))
    if free:
        page.paragraph(f"Symbols: {', '.join(free)} (closed form); the CSV files hold the "
                       "numbers at the reported point."
                       + (f" {', '.join(long)}: numbers at the reported point (the closed "
                          f"form has more than {MAX_OPS} operations: symeom derive prints "
                          "it)." if long else ""))

    page.heading("Static equilibrium", anchor="statics")
    pre = r.tables["preloads"][1]
    if pre:
        pre = [[Markup(name_markup(item)), *rest] for item, *rest in pre]
        page.table(["item", "row", "preload [N or N m]"], pre, "Preloads (preloads.csv): "
                   "rows in EoM's order (forces then moments; lines: tension positive)")
    else:
        page.paragraph(r.notes.get("preloads", "No connector carries a preload."))

    page.heading("Modes", anchor="modes")
    page.table(["#", "root [1/s]", "f_n [Hz]", "zeta", "tau [s]", "period [s]"],
               [[row.num, row.eigenvalue, row.omega_n_hz, row.zeta, row.tau_s, row.period_s]
                for row in r.modal.rows], "EoM's modal table (modes.csv)", digits=6)
    page.paragraph(f"Structural zero roots (rigid-body positions and headings, counted "
                   f"apart): {r.structural_zeros}.")

    page.heading("Sweep and stability crossings", anchor="sweep")
    if r.sweep_parameter:
        _sweep_figures(page, r)
        rows = [[c.value, c.direction, c.kind, c.frequency_hz, c.root, dom]
                for c, dom in zip(r.crossings, [row[-1] for row in r.tables["crossings"][1]],
                                  strict=True)]
        if rows:
            page.table([r.sweep_parameter, "direction", "kind", "f [Hz]", "root", "mode"],
                       rows, "Stability crossings, refined (crossings.csv)", digits=8)
        else:
            page.paragraph(f"No root crosses the imaginary axis for {r.sweep_parameter} in "
                           f"[{r.sweep_values[0]:.4g}, {r.sweep_values[-1]:.4g}].")
    else:
        page.paragraph(r.notes.get("sweep", "One point: the model has no swept quantity "
                                            "(give --param NAME=START:STOP:STEP)."))

    page.heading("Mode shapes and rotation centres", anchor="shapes")
    show = _modes_to_show(r)
    rows = []
    for k in show:
        col = r.shapes.shapes[:, k]
        top = np.argsort(-np.abs(col))[:3]
        rows.append([_mode_label(r, k), "; ".join(
            f"{r.shapes.coordinates[i]} {abs(col[i]):.3g}∠{np.degrees(np.angle(col[i])):.0f}°"
            for i in top if abs(col[i]) > 1e-6)])
    page.table(["mode", "dominant coordinates (magnitude ∠ phase)"], rows,
               "Mode shapes (mode_shapes.csv; largest entry 0.5)")
    if r.body_modes is not None:
        rows = []
        for k in show:
            for b, ax in enumerate(r.centres[k]):
                if not ax.moves:
                    continue
                where = "at infinity (translation)" if ax.at_infinity else \
                    "(" + ", ".join(f"{v:.4g}" for v in ax.point) + ")"
                axis = "–" if ax.at_infinity else \
                    "(" + ", ".join(f"{v:.3g}" for v in ax.direction) + ")"
                rows.append([_mode_label(r, k), r.body_modes.bodies[b], where, axis,
                             ax.pitch_m_rad, ax.out_of_phase])
        page.table(["mode", "body", "rotation centre [m]", "axis", "pitch [m/rad]",
                    "out of phase"], rows, "Rotation centres: the point of the instantaneous "
                   "screw axis nearest the mass centre (rotation_centres.csv)")
        labels = [_mode_label(r, k) for k in show]
        page.raw(animation_html(r.drawing, r.body_modes.locations,
                                r.body_modes.motions[show], labels))
    else:
        page.paragraph(f"Rotation centres and animation not available: "
                       f"{r.notes.get('centres', '')}", css="note")

    page.heading("Frequency response", anchor="frequency")
    if r.frequency is not None:
        _bode(page, r)
        if r.gain is not None:
            page.table(["output \\ input"] + list(eqs.inputs),
                       [[o] + list(r.gain[k]) for k, o in enumerate(eqs.outputs)],
                       "Steady-state gains (dc_gain.csv)", digits=6)
        else:
            page.paragraph(r.notes.get("gain", ""), css="note")
        if r.zeros is not None:
            page.paragraph("Transmission zeros [1/s]: " + (", ".join(
                f"{z.real:.5g}{z.imag:+.5g}i" for z in r.zeros) or "none"))
        else:
            page.paragraph(r.notes.get("zeros", ""), css="note")
        page.heading("Time response", anchor="time")
        _time(page, r)
    else:
        page.paragraph(r.notes.get("responses", ""), css="note")
        page.heading("Time response", anchor="time")
        page.paragraph(r.notes.get("responses", ""), css="note")
    return page


def _sweep_figures(page, r) -> None:
    x, s = r.sweep_values, r.sweep_roots
    fig, ax = _fig(2, 2, 3.0)
    wn = np.abs(s) / (2 * np.pi)
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = np.where(np.abs(s) > 0, -s.real / np.abs(s), np.nan)
    for m in range(s.shape[1]):
        ax[0, 0].plot(s[:, m].real, s[:, m].imag, ".", ms=2)
        ax[0, 1].plot(x, s[:, m].real, lw=1)
        ax[1, 0].plot(x, wn[:, m], lw=1)
        ax[1, 1].plot(x, zeta[:, m], lw=1)
    for c in r.crossings:
        ax[0, 1].axvline(c.value, color="k", lw=0.6, ls=":")
    ax[0, 0].set(xlabel="real [1/s]", ylabel="imag [rad/s]", title="root locus")
    ax[0, 1].set(xlabel=r.sweep_parameter, ylabel="real part [1/s]")
    ax[1, 0].set(xlabel=r.sweep_parameter, ylabel="natural frequency [Hz]")
    ax[1, 1].set(xlabel=r.sweep_parameter, ylabel="damping ratio", ylim=(-1.05, 1.05))
    for a in ax.ravel():
        a.grid(alpha=0.3)
    page.figure(fig, "sweep", f"Roots over {r.sweep_parameter}, tracked mode by mode "
                "(structural zero roots left out; dotted: crossings)")


def _bode(page, r) -> None:
    eqs, fr = r.equations, r.frequency
    fig, ax = _fig(2, 1, 2.8)
    for o, i in r.pairs:
        ax[0, 0].semilogx(fr.frequency_hz, fr.magnitude_db[o, i], lw=1,
                          label=f"{eqs.outputs[o]}/{eqs.inputs[i]}")
        ax[1, 0].semilogx(fr.frequency_hz, fr.phase_deg[o, i], lw=1)
    ax[0, 0].set(ylabel="magnitude [dB]")
    ax[1, 0].set(xlabel="frequency [Hz]", ylabel="phase [deg]")
    ax[0, 0].legend(fontsize=7)
    for a in ax.ravel():
        a.grid(alpha=0.3)
    n = len(eqs.inputs) * len(eqs.outputs)
    rest = f"; all {n} pairs in frequency_response.csv" if len(r.pairs) < n else ""
    page.figure(fig, "bode", f"Bode plots ({len(r.pairs)} pairs{rest})")


def _time(page, r) -> None:
    eqs = r.equations
    fig, ax = _fig(2, 1, 2.6)
    for o, i in r.pairs:
        lab = f"{eqs.outputs[o]}/{eqs.inputs[i]}"
        ax[0, 0].plot(r.time_s, r.impulse[o, i], lw=1, label=lab)
        ax[1, 0].plot(r.time_s, r.step[o, i], lw=1)
    ax[0, 0].set(ylabel="impulse response")
    ax[1, 0].set(xlabel="time [s]", ylabel="step response")
    ax[0, 0].legend(fontsize=7)
    for a in ax.ravel():
        a.grid(alpha=0.3)
    page.figure(fig, "time", "Impulse and step responses over five slowest time constants "
                "(impulse.csv, step.csv)")
