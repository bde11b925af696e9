"""Figures of the half car with wings study (matplotlib).

:func:`draw_schematic` draws a side view of a system from its items' geometry (body
locations, link end points, hinge points, wing locations); the ``plot_*`` functions draw
the study's results.  Every function returns a :class:`matplotlib.figure.Figure` and
leaves saving to the caller (:mod:`.sections`).

The figures are made with :class:`~matplotlib.figure.Figure` directly, not through
``pyplot``: no GUI backend is involved, nothing has to be closed, and a notebook shows
a returned figure once (pyplot's inline display would show it a second time).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

__all__ = [
    "draw_schematic",
    "plot_frequency_responses",
    "plot_root_locus",
    "plot_sensitivity_maps",
    "plot_time_histories",
    "plot_wing_angles",
]

COLORS = {"no wings": "tab:red", "A": "tab:blue", "B": "tab:green", "C": "tab:blue"}


def _xz(vec: Any) -> tuple[float, float]:
    return float(vec[0]), float(vec[2])


def _spring(ax: Any, p0: tuple[float, float], p1: tuple[float, float], color: str = "k",
            width: float = 0.035, turns: int = 5) -> None:
    """A zig-zag spring between two points."""
    p0a, p1a = np.asarray(p0), np.asarray(p1)
    d = p1a - p0a
    length = float(np.hypot(*d))
    if length == 0:
        return
    e = d / length
    n = np.array([-e[1], e[0]])
    s = np.linspace(0.2, 0.8, 2 * turns + 1)
    zig = np.array([0.0] + [(-1) ** k for k in range(1, 2 * turns)] + [0.0]) * width
    pts = [p0a, p0a + 0.2 * d] + [p0a + si * d + zi * n for si, zi in zip(s, zig, strict=True)]
    pts += [p0a + 0.8 * d, p1a]
    arr = np.array(pts)
    ax.plot(arr[:, 0], arr[:, 1], color=color, lw=1.0, zorder=2)


def _draw_items(ax: Any, system: Any, labels: bool) -> None:
    from ...items import Body, FlexPoint, Link, RigidPoint
    from ...items.wing import Wing

    bodies = {b.name: b for b in system.bodies}
    loc = {name: _xz(b.location) for name, b in bodies.items()}  # ground: no entry
    chassis = next(iter(bodies))
    xs = [p[0] for n, p in loc.items() if p is not None]
    ax.axhline(0.0, color="0.3", lw=1.5, zorder=1)
    ax.fill_between([min(xs) - 1, max(xs) + 1], -0.03, 0.0, color="0.85", zorder=0)
    for item in system.items:
        if isinstance(item, FlexPoint):
            b0, b1 = item.bodies
            other = b1 if b0 == chassis else b0
            if loc.get(other) is not None:
                _spring(ax, loc[other], _xz(item.location))
        elif isinstance(item, Link):
            (x0, z0), (x1, z1) = (_xz(p) for p in item.locations)
            ax.plot([x0, x1], [z0, z1], color="tab:red", lw=1.8, zorder=4)
            for body, end in zip(item.bodies, ((x0, z0), (x1, z1)), strict=True):
                if body != chassis and body in bodies and "unsprung" not in body:
                    bx, bz = loc[body]
                    ax.plot([bx, end[0]], [bz, end[1]], color="darkred", lw=2.5, zorder=4,
                            solid_capstyle="round")
        elif isinstance(item, RigidPoint) and chassis in item.bodies and "ground" not in \
                item.bodies:
            x, z = _xz(item.location)
            ax.plot(x, z, "o", ms=6, mfc="white", mec="k", zorder=6)
        elif isinstance(item, Wing):
            x, z = _xz(item.location)
            c = float(item.chord)
            ang = np.deg2rad(5.0)  # alpha0 = -5 deg: leading edge (front, +x) down
            dx, dz = 0.5 * c * np.cos(ang), 0.5 * c * np.sin(ang)
            ax.plot([x - dx, x + dx], [z + dz, z - dz], color="tab:blue", lw=4, zorder=5,
                    solid_capstyle="round")
            if labels:
                ax.annotate(item.name, (x, z - 0.03), ha="center", va="top", fontsize=8,
                            color="tab:blue")
    cx, cz = loc[chassis]
    xf = max(p[0] for n, p in loc.items() if p is not None and "unsprung" in n)
    xr = min(p[0] for n, p in loc.items() if p is not None and "unsprung" in n)
    ax.plot([xr, xf], [cz, cz], color="0.2", lw=5, alpha=0.6, zorder=3,
            solid_capstyle="round")
    ax.plot(cx, cz, marker="o", ms=10, mfc="w", mec="k", zorder=7)
    ax.plot(cx, cz, marker="+", ms=10, color="k", zorder=8)
    for name in bodies:
        if "unsprung" in name:
            x, z = loc[name]
            ax.add_patch(Rectangle((x - 0.06, z - 0.03), 0.12, 0.06, fc="0.6", ec="k",
                                       zorder=5))
            if labels:
                ax.annotate(name, (x - 0.08, z), ha="right", va="center", fontsize=8)
    if labels:
        ax.annotate("chassis (CG)", (cx, cz + 0.03), ha="center", va="bottom", fontsize=8)
    _ = Body  # the body class is only used through system.bodies


def _letters(ax: Any, system: Any, side: str) -> None:
    """Bell-crank point letters A-E (thesis Figs 5.5-5.6) for one side."""
    push = system[f"{side} wing pushrod"]
    drag = system[f"{side} wing drag link"]
    crank = system[f"{side} wing bell crank"]
    hinge = system[f"{side} wing hinge"]
    pts = {"A": _xz(push.locations[1]), "B": _xz(crank.location), "C": _xz(drag.locations[1]),
           "D": _xz(drag.locations[0]), "E": _xz(hinge.location)}
    for k, (x, z) in pts.items():
        ax.annotate(k, (x, z), xytext=(5, 4), textcoords="offset points", fontsize=10,
                    fontweight="bold")


def draw_schematic(system: Any) -> Figure:
    """Side view of the half car with wings from the items' geometry.

    Parameters
    ----------
    system : System
        The model with numeric geometry (e.g. ``half_car_wings(preset="C", symbolic=())``).

    Returns
    -------
    matplotlib.figure.Figure
        Top: the whole car (equal axes); bottom: the front and rear linkages enlarged,
        points A-E as in thesis Figs 5.5-5.6.
    """
    fig = Figure(figsize=(12, 7.2), layout="constrained")
    gs = fig.add_gridspec(2, 2, height_ratios=[1, 1.5])
    ax = fig.add_subplot(gs[0, :])
    _draw_items(ax, system, labels=True)
    ax.set_aspect("equal")
    ax.set_xlim(-2.35, 2.0)
    ax.set_ylim(-0.05, 0.5)
    ax.annotate("", xy=(1.95, 0.47), xytext=(1.6, 0.47),
                arrowprops={"arrowstyle": "->", "lw": 1.5})
    ax.text(1.6, 0.47, "travel, u  ", ha="right", va="center", fontsize=8)
    ax.set_xlabel("x [m] (forward)")
    ax.set_ylabel("z [m]")
    ax.set_title("Half car with linkage-tilted wings, configuration C (side view)")
    for k, (side, x0) in enumerate((("rear", -1.696), ("front", 1.189))):
        axz = fig.add_subplot(gs[1, k])
        _draw_items(axz, system, labels=False)
        if f"{side} wing pushrod" in system:
            _letters(axz, system, side)
        lo, hi = (x0 - 0.45, x0 + 0.2) if side == "rear" else (x0 - 0.2, x0 + 0.55)
        axz.set_xlim(lo, hi)
        axz.set_ylim(0.0, 0.45)
        axz.set_aspect("equal")
        axz.set_xlabel("x [m]")
        axz.set_ylabel("z [m]")
        axz.set_title(f"{side} linkage: bell crank ABC (hinge B), drag link CD, wing arm DE",
                      fontsize=9)
    return fig


def plot_time_histories(sims: dict[str, dict], title: str) -> Figure:
    """Bounce [m] and pitch [rad] time histories of several configurations."""
    fig = Figure(figsize=(11, 6.5), layout="constrained")
    axes = fig.subplots(2, 1, sharex=True)
    for label, sim in sims.items():
        kw = {"color": COLORS.get(label), "lw": 0.8, "label": label}
        axes[0].plot(sim["t_s"], sim["bounce_m"], **kw)
        axes[1].plot(sim["t_s"], sim["pitch_rad"], **kw)
    axes[0].set_ylabel("bounce z [m]")
    axes[1].set_ylabel("pitch θ [rad] (front up +)")
    axes[1].set_xlabel("time t [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", ncols=len(sims), fontsize=9)
    axes[0].set_title(title)
    return fig


def plot_sensitivity_maps(sens: dict, marks: dict[str, tuple[float, float]],
                          optimum: tuple[float, float] | None = None) -> Figure:
    """Critical speed maps (both conventions) and ride maps over (voff_f, voff_r)."""
    mm = 1000.0
    vf, vr = sens["voff_f"] * mm, sens["voff_r"] * mm
    panels = [
        ("critical_consistent", "critical speed [m/s], consistent", "viridis"),
        ("critical_eom", "critical speed [m/s], EoM's convention", "viridis"),
        ("a_v_m_s2", "a_v [m/s²] at 50 m/s (ISO 2631-1)", "magma_r"),
        ("pitch_rms_rad", "pitch RMS [rad] at 50 m/s", "magma_r"),
    ]
    panels = [p for p in panels if p[0] in sens]
    rows = (len(panels) + 1) // 2
    fig = Figure(figsize=(11, 4.5 * rows), layout="constrained")
    axes = fig.subplots(rows, 2, squeeze=False)
    for ax in axes.ravel()[len(panels):]:
        ax.set_visible(False)
    for ax, (key, title, cmap) in zip(axes.ravel(), panels, strict=False):
        data = np.array(sens[key], dtype=float)
        if key.startswith("critical"):
            data = np.minimum(data, 100.0)
        pc = ax.pcolormesh(vf, vr, data, shading="nearest", cmap=cmap)
        fig.colorbar(pc, ax=ax, shrink=0.9)
        if key.startswith("critical"):
            cs = ax.contour(vf, vr, data, levels=[50.0, 60.0], colors=["w", "c"],
                            linewidths=[2.0, 1.2], linestyles=["-", "--"])
            ax.clabel(cs, fmt={50.0: "50 m/s", 60.0: "60 m/s"}, fontsize=8)
        else:
            ax.contour(vf, vr, np.minimum(np.array(sens["critical_consistent"]), 100.0),
                       levels=[50.0, 60.0], colors=["k", "c"], linewidths=[2.0, 1.2],
                       linestyles=["-", "--"])
        for name, (x, y) in marks.items():
            ax.plot(x * mm, y * mm, "o", mfc="none", mec="r", ms=9, mew=1.8)
            ax.annotate(name, (x * mm, y * mm), xytext=(6, 4), textcoords="offset points",
                        color="r", fontweight="bold")
        if optimum is not None:
            ax.plot(optimum[0] * mm, optimum[1] * mm, "*", color="gold", mec="k", ms=14)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("front offset voff_f [mm]")
        ax.set_ylabel("rear offset voff_r [mm]")
    fig.suptitle("Wing sensitivity, hoff = 0.1 m, mbc = 5 kg (red: C-F; star: optimum; "
                 "solid line: 50 m/s stability boundary, dashed: 60 m/s)", fontsize=10)
    return fig


def plot_frequency_responses(fr: dict) -> Figure:
    """Wheelbase-filtered bounce and pitch magnitude [dB] vs frequency [Hz]."""
    speeds = fr["speeds"]
    fig = Figure(figsize=(13, 6.5), layout="constrained")
    axes = fig.subplots(2, len(speeds), sharex=True, sharey="row")
    f = fr["frequency_hz"]
    for j, u in enumerate(speeds):
        for i, out in enumerate(("bounce z / road", "pitch (a+b)θ / road")):
            ax = axes[i, j]
            for cfg in ("no wings", "C"):
                ax.semilogx(f, fr["curves"][(u, cfg)][i], color=COLORS[cfg], lw=1.0,
                            label=cfg if cfg == "no wings" else "configuration C")
            ax.grid(True, which="both", alpha=0.3)
            ax.set_ylim(-60, 25)
            if i == 0:
                ax.set_title(f"u = {u:g} m/s")
            if j == 0:
                ax.set_ylabel(f"{out} [dB]")
            if i == 1:
                ax.set_xlabel("frequency [Hz]")
    axes[0, 0].legend(loc="lower left", fontsize=8)
    return fig


def plot_wing_angles(wa: dict) -> Figure:
    """Front and rear wing tilt angles [deg] with the stall range shaded."""
    sims = wa["simulations"]
    levels = sorted(sims)
    stall = wa["stall_deg"]
    fig = Figure(figsize=(12, 6.5), layout="constrained")
    axes = fig.subplots(len(levels), 2, sharex=True)
    for i, level in enumerate(levels):
        for j, side in enumerate(("front", "rear")):
            ax = axes[i, j]
            sim = sims[level]
            x = sim[f"{side}_wing_angle_deg"]
            lim = max(1.2 * float(np.max(np.abs(x))), stall * 1.3)
            ax.axhspan(stall, lim, color="tab:orange", alpha=0.25, lw=0)
            ax.axhspan(-lim, -stall, color="tab:orange", alpha=0.25, lw=0,
                       label=f"beyond ±{stall:g}° (stall)")
            ax.plot(sim["t_s"], x, lw=0.6, color="tab:blue", label="tilt angle")
            ax.set_ylim(-lim, lim)
            frac = float(np.mean(np.abs(x) > stall))
            ax.set_title(f"{side} wing, road level {level}: {100 * frac:.1f} % of time "
                         "beyond stall", fontsize=10)
            ax.set_ylabel("tilt angle [deg]")
            ax.grid(True, alpha=0.3)
            if i == len(levels) - 1:
                ax.set_xlabel("time t [s]")
    axes[0, 0].legend(loc="upper right", fontsize=8)
    return fig


def plot_root_locus(speeds: np.ndarray, loci: dict[str, np.ndarray]) -> Figure:
    """Root loci over speed: all roots, and the body modes enlarged."""
    fig = Figure(figsize=(12, 5), layout="constrained")
    axes = fig.subplots(1, 2)
    for ax, zoom in zip(axes, (False, True), strict=True):
        for k, (label, eig) in enumerate(loci.items()):
            s = eig.ravel()
            uu = np.repeat(speeds, eig.shape[-1])
            sc = ax.scatter(s.real, s.imag, c=uu, s=6, cmap="viridis",
                            marker="o" if k == 0 else "^", label=label)
        ax.axvline(0, color="k", lw=0.8)
        ax.grid(True, alpha=0.3)
        ax.set_xlabel("real part [rad/s]")
        ax.set_ylabel("imaginary part [rad/s]")
        if zoom:
            ax.set_xlim(-2.5, 1.0)
            ax.set_ylim(-1.0, 11.0)
            ax.set_title("body modes (bounce, pitch, wing divergence)")
        else:
            ax.set_title("all roots")
        ax.legend(loc="upper left", fontsize=8)
    fig.colorbar(sc, ax=axes, label="speed u [m/s]")
    return fig
