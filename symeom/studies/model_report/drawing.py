"""A drawing of a model from its items' geometry: points, lines and faces in 3D.

Every item becomes primitives whose points are attached to a body (or to the
ground), so the same drawing serves the static isometric figure and the mode
animation (a point of body ``b`` at ``p`` moves by ``d_b + theta_b x (p - c_b)``).

* bodies: a dot at the mass centre, and a line from it to every item point on it
  (the "frame" that shows how the body carries its joints);
* springs, dampers, links, beams, actuators, sensors: a line between their two points;
* rigid points (hinges, sliders, ball joints) and nonholonomic points (rolling
  contacts): a marker at the location, on each of the two bodies;
* triangles: a face over the three nodes; wings: a span x chord rectangle;
* loads: an arrow along the force, scaled to the size of the model.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ...symbolic import System

__all__ = ["Drawing", "Primitive", "draw_model", "isometric_figure", "projection"]

#: colour per item kind (the figure and the animation use the same)
COLOURS = {
    "body": "#1f4e9c", "frame": "#8aa4cf", "spring": "#c0392b", "link": "#444444",
    "beam": "#7d3c98", "rigid point": "#111111", "nh point": "#d35400", "triangle": "#76b7b2",
    "wing": "#2e86c1", "actuator": "#27ae60", "sensor": "#b7950b", "load": "#999999",
    "flex point": "#c0392b",
}


@dataclass
class Primitive:
    """One drawn element: ``kind`` (a key of :data:`COLOURS`), a label, its points.

    ``points`` are ``(body index or -1 for ground, (x, y, z) [m])``; ``shape`` is
    ``"dot"``, ``"marker"``, ``"line"``, ``"dashed"``, ``"face"`` or ``"arrow"``.
    """

    kind: str
    name: str
    shape: str
    points: list[tuple[int, np.ndarray]]


@dataclass
class Drawing:
    """The primitives of a model and its size [m]."""

    bodies: list[str]
    primitives: list[Primitive] = field(default_factory=list)
    size: float = 1.0
    z_up: bool = True

    @property
    def projection(self) -> np.ndarray:
        """The view (z up; a model whose weights point along +z is drawn z down)."""
        P = projection()
        return P if self.z_up else P @ np.diag([1.0, -1.0, -1.0])


def _num(v: sp.MatrixBase | Sequence[sp.Expr | float], values: dict) -> np.ndarray:
    m = sp.Matrix(list(v) if not isinstance(v, sp.MatrixBase) else v)
    return np.array(m.xreplace(values).evalf(), dtype=float).ravel()


def _scalar(v: sp.Expr | float, values: dict) -> float:
    try:
        return float(sp.sympify(v).xreplace(values).evalf())
    except (TypeError, ValueError):
        return float("nan")


def draw_model(system: System, values: dict) -> Drawing:
    """The primitives of every item of ``system`` with the symbols at ``values``.

    Parameters
    ----------
    system : System
    values : dict of sympy.Symbol to number
        Values of the system's symbols.

    Returns
    -------
    Drawing
    """
    bodies = [b.name for b in system.bodies]
    index = {n: i for i, n in enumerate(bodies)}
    centre = {b.name: _num(b.location, values) for b in system.bodies}
    d = Drawing(bodies)

    def at(body: str, p: np.ndarray) -> tuple[int, np.ndarray]:
        return (index.get(body, -1), p)

    def frame(body: str, p: np.ndarray, name: str) -> None:
        if body in centre and np.linalg.norm(p - centre[body]) > 1e-9:
            d.primitives.append(Primitive("frame", name, "line",
                                          [at(body, centre[body]), at(body, p)]))

    loads = []
    for item in system:
        kind = type(item).__name__
        name = str(getattr(item, "name", kind))
        if kind == "Body":
            d.primitives.append(Primitive("body", name, "dot", [at(name, centre[name])]))
            continue
        its = list(getattr(item, "bodies", ()) or [getattr(item, "body", "ground")])
        if hasattr(item, "locations"):
            pts = [_num(p, values) for p in item.locations]
        elif hasattr(item, "location"):
            pts = [_num(item.location, values)] * max(1, min(len(its), 2))
        else:
            continue
        for b, p in zip(its, pts, strict=False):
            frame(b, p, name)
        if kind in ("Triangle3", "Triangle5"):
            d.primitives.append(Primitive("triangle", name, "face",
                                          [at(b, p) for b, p in zip(its, pts, strict=False)]))
        elif kind == "Wing":
            c = pts[0]
            half_s = 0.5 * _scalar(item.span, values)
            half_c = 0.5 * _scalar(item.chord, values)
            corners = [c + np.array([sx * half_c, sy * half_s, 0.0])
                       for sx, sy in ((1, 1), (1, -1), (-1, -1), (-1, 1))]
            d.primitives.append(Primitive("wing", name, "face", [at(its[0], q) for q in corners]))
        elif kind == "Load":
            loads.append((name, its[0], pts[0], _num(item.force, values)))
        elif kind in ("RigidPoint", "NhPoint", "FlexPoint"):
            label = {"RigidPoint": "rigid point", "NhPoint": "nh point",
                     "FlexPoint": "flex point"}[kind]
            d.primitives.append(Primitive(label, name, "marker",
                                          [at(b, pts[0]) for b in its]))
        else:
            label = {"Spring": "spring", "Link": "link", "Beam": "beam",
                     "Actuator": "actuator", "Sensor": "sensor"}.get(kind, "link")
            shape = "dashed" if label in ("actuator", "sensor") else "line"
            d.primitives.append(Primitive(label, name, shape,
                                          [at(b, p) for b, p in zip(its, pts, strict=False)]))
    allp = np.array([p for pr in d.primitives for _, p in pr.points]) if d.primitives else \
        np.zeros((1, 3))
    d.size = float(max(np.ptp(allp, axis=0).max(), 0.1))
    fmax = max((np.linalg.norm(f) for *_, f in loads), default=0.0)
    d.z_up = sum(f[2] for *_, f in loads) <= 0 if loads else True
    for name, body, p, f in loads:
        if fmax > 0 and np.linalg.norm(f) > 0:
            tip = p + 0.25 * d.size * f / fmax
            d.primitives.append(Primitive("load", name, "arrow", [at(body, p), at(body, tip)]))
    return d


def projection(azimuth_deg: float = -60.0, elevation_deg: float = 25.0) -> np.ndarray:
    """The 2 x 3 matrix of an axonometric view (x forward, z up; screen right, up)."""
    az, el = np.radians(azimuth_deg), np.radians(elevation_deg)
    view = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    right = np.cross([0.0, 0.0, 1.0], view)
    right /= np.linalg.norm(right)
    up = np.cross(view, right)
    return np.vstack([right, up])


def isometric_figure(drawing: Drawing, title: str = "") -> Figure:
    """A matplotlib figure of the drawing in one axonometric view."""
    from matplotlib.figure import Figure

    P = drawing.projection
    fig = Figure(figsize=(7.5, 5.0))
    ax = fig.add_axes((0.02, 0.02, 0.96, 0.9))
    seen = set()
    for pr in drawing.primitives:
        xy = np.array([P @ p for _, p in pr.points])
        col = COLOURS.get(pr.kind, "#444")
        lab = pr.kind if pr.kind not in seen and pr.kind != "frame" else None
        seen.add(pr.kind)
        if pr.shape == "dot":
            ax.plot(*xy.T, "o", color=col, ms=9, label=lab)
            ax.annotate(pr.name, xy[0], fontsize=7, xytext=(4, 4), textcoords="offset points")
        elif pr.shape == "marker":
            ax.plot(*xy[:1].T, "s", color=col, ms=5, mfc="none", label=lab)
        elif pr.shape == "face":
            ax.fill(*xy.T, color=col, alpha=0.35, label=lab)
        elif pr.shape == "arrow":
            ax.annotate("", xy[1], xy[0], arrowprops={"arrowstyle": "->", "color": col})
        else:
            ax.plot(*xy.T, "--" if pr.shape == "dashed" else "-", color=col,
                    lw=0.8 if pr.kind == "frame" else 1.6, label=lab)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xticks([])
    ax.set_yticks([])
    up = "up" if drawing.z_up else "down"
    ax.set_title(title or f"model (axonometric view: x forward, z {up})", fontsize=9)
    if seen:
        ax.legend(fontsize=7, loc="best")
    return fig
