"""The numbers of a model report: modes, sweep and crossings, centres, responses."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt
import sympy as sp

from ...analysis import (
    default_frequency_grid_hz,
    frequency_response,
    impulse,
    modal_table,
    mode_shapes,
    step,
    transmission_zeros,
)
from ...analysis.body_modes import BodyModes, body_mode_motions
from ...analysis.crossings import Crossing, stability_crossings, tracked_roots
from ...analysis.deflation import steady_state_gain
from ...analysis.screw import ScrewAxis, rotation_centres
from ...errors import ModelError
from ...parameters import to_sympy
from .drawing import Drawing, draw_model

if TYPE_CHECKING:
    from ...symbolic import Equations
    from ...symbolic.reduction import CoordinateSpec

__all__ = ["ModelReport", "compute_report", "frequency_grid", "modes_at"]

#: most Bode curves drawn (the others are in the CSV file)
MAX_PAIRS = 16


@dataclass
class ModelReport:
    """Everything a model report shows (:func:`symeom.report` returns it).

    Attributes
    ----------
    name : str
        Model name.
    equations : Equations
        The derived equations (symbols: the model's own and the swept one).
    compiled : compiled model
    point : dict
        Parameter values of the reported point (the swept one at its default).
    sweep_parameter : str or None
        The swept quantity (None: one point).
    sweep_values : ndarray
        Its grid.
    sweep_roots : ndarray, shape (npoints, nstates)
        Roots tracked mode by mode [1/s] (structural zero roots NaN).
    crossings : list of Crossing
        Every stability crossing, refined.
    modal : ModalTable
        EoM's modal table at the point, the structural zero roots left out.
    structural_zeros : int
        Number of structural zero roots at the point (counted apart).
    shapes : ModeShapes
        Mode shapes on the coordinates (largest entry 0.5), one per row of ``modal``.
    body_modes : BodyModes or None
        Body motions per mode of ``modal`` (None with ``notes["centres"]`` saying why).
    centres : list of list of ScrewAxis
        Rotation centre of each body (inner) in each mode (outer).
    frequency : FrequencyResponse or None
        All input-output pairs; ``pairs`` are the ones drawn.
    gain : ndarray or None
        Steady-state gain (outputs x inputs).
    zeros : ndarray or None
        Transmission zeros (square systems only).
    time_s : ndarray
        Times of the impulse and step responses [s].
    impulse, step : ndarray, shape (ny, nu, nt)
    drawing : Drawing
    notes : dict of str to str
        Why a part is missing, per part.
    """

    name: str
    equations: Any
    compiled: Any
    point: dict
    sweep_parameter: str | None
    sweep_values: np.ndarray
    sweep_roots: np.ndarray
    crossings: list[Crossing]
    modal: Any
    structural_zeros: int
    shapes: Any
    body_modes: BodyModes | None
    centres: list[list[ScrewAxis]]
    frequency: Any
    pairs: list[tuple[int, int]]
    gain: np.ndarray | None
    zeros: np.ndarray | None
    time_s: np.ndarray
    impulse: np.ndarray
    step: np.ndarray
    drawing: Drawing
    quick: bool = False
    notes: dict[str, str] = field(default_factory=dict)
    seconds: float = float("nan")

    _cache: dict = field(default_factory=dict, repr=False)

    def _repr_html_(self) -> str:
        """A summary, so a notebook cell that ends in a report shows it: the point, the
        crossings found over the sweep and EoM's modal table."""
        import html

        point = ", ".join(f"{k} = {v:g}" if isinstance(v, (int, float)) else f"{k} = {v}"
                          for k, v in self.point.items())
        parts = [f"<h4>symeom report: {html.escape(self.name)}</h4>",
                 f"<p>at {html.escape(point) or 'the defaults'}"
                 + (f"; swept {html.escape(self.sweep_parameter)} from "
                    f"{self.sweep_values[0]:g} to {self.sweep_values[-1]:g}"
                    if self.sweep_parameter else "") + "</p>"]
        if self.sweep_parameter:
            found = "".join(f"<li>{html.escape(c.parameter)} = {c.value:.8g}: "
                            f"{html.escape(str(c.direction))} ({html.escape(str(c.kind))})</li>"
                            for c in self.crossings)
            parts.append(f"<p>stability crossings:</p><ul>{found or '<li>none</li>'}</ul>")
        parts.append(self.modal._repr_html_())
        return "".join(parts)

    @property
    def tables(self) -> dict[str, tuple[list[str], list[list]]]:
        """Every table of the report as ``name: (header, rows)`` (the CSV files)."""
        from .tables import report_tables

        if "tables" not in self._cache:
            self._cache["tables"] = report_tables(self)
        return self._cache["tables"]


def modes_at(compiled: Any, point: dict) -> tuple[Any, int]:
    """EoM's modal table at ``point`` without the structural zero roots, and their number.

    Parameters
    ----------
    compiled : compiled model
    point : dict of str to float
        Parameter values (the others at their defaults).

    Returns
    -------
    ModalTable, int
    """
    table = modal_table(compiled, deflate=True, params=point)
    return table, len(compiled.states) - len(table)


def frequency_grid(table: Any, quick: bool = False) -> np.ndarray:
    """The report's frequency grid [Hz] around the modes of ``table`` (coarse when quick)."""
    return default_frequency_grid_hz(table.eigenvalues, 0.02 if quick else 0.005)


def _pairs(eqs: Equations, nf: int) -> list[tuple[int, int]]:
    ny, nu = len(eqs.outputs), len(eqs.inputs)
    allp = [(o, i) for o in range(ny) for i in range(nu)]
    if len(allp) <= MAX_PAIRS:
        return allp
    same = [(o, i) for o, i in allp
            if (eqs.output_units[o] or "") == (eqs.input_units[i] or "")]
    return (same or allp)[:MAX_PAIRS]


def _duration(roots: np.ndarray) -> float:
    """Five times the slowest time constant of the stable roots (or three periods) [s],
    within 20 and 50000 times the fastest one; ``roots`` without the structural zeros."""
    r = np.asarray(roots, dtype=complex)
    r = r[np.isfinite(r) & (r != 0)]
    if r.size == 0:
        return 1.0
    slow = []
    for s in r:
        if s.real < -1e-9 * abs(s):
            slow.append(5.0 / -s.real)
        elif abs(s.imag) > 0:
            slow.append(3 * 2 * np.pi / abs(s.imag))
        else:
            slow.append(3.0 / abs(s.real))
    fast = 1.0 / np.abs(r).max()
    return float(np.clip(max(slow), 20 * fast, 5e4 * fast))


def compute_report(eqs: Equations, point: dict, sweep_parameter: str | None,
                   sweep_values: npt.ArrayLike | None,
                   coordinates: Sequence[CoordinateSpec] | None = None, quick: bool = False,
                   say: Callable[[str], None] = lambda text: None,
                   compiled: Any = None) -> ModelReport:
    """Compute a report of ``eqs`` at ``point``, swept over ``sweep_values``.

    Parameters
    ----------
    eqs : Equations
    point : dict of str to float
        Parameter values of the reported point (others at their defaults).
    sweep_parameter : str or None
    sweep_values : array_like or None
        Unused without ``sweep_parameter``.
    coordinates : list, optional
        The coordinate specs of the derivation (for the body motions).
    quick : bool
        Coarser grids.
    say : callable
        Progress lines.
    compiled : compiled model, optional
        ``eqs.compile()`` (compiled here when not given).
    """
    compiled = eqs.compile() if compiled is None else compiled
    known = {p.name for p in compiled.parameters}
    point = {k: float(v) for k, v in point.items() if k in known}
    notes: dict[str, str] = {}
    say("modes at the reported point")
    table, zeros = modes_at(compiled, point)
    A = np.asarray(compiled.state_space(**point).A, dtype=float)
    shapes = mode_shapes(compiled, deflate=True, params=point)

    values = np.asarray(sweep_values, dtype=float) if sweep_parameter else np.zeros(0)
    roots = np.zeros((0, A.shape[0]), complex)
    crossings: list[Crossing] = []
    if sweep_parameter and values.size >= 2:
        say(f"sweep over {sweep_parameter} ({values.size} points, compiled model)")
        fixed = {k: v for k, v in point.items() if k != sweep_parameter}
        roots = tracked_roots(compiled, sweep_parameter, values, **fixed)
        crossings = stability_crossings(compiled, sweep_parameter, values, tracked=roots,
                                        **fixed)

    say("mode shapes and rotation centres")
    body = None
    centres: list[list[ScrewAxis]] = []
    try:
        body = body_mode_motions(eqs, compiled, coordinates, deflate=True, params=point)
        centres = rotation_centres(body.locations, body.motions, body.length)
    except ModelError as e:
        notes["centres"] = str(e)

    say("frequency and time responses")
    fr = gain = tz = None
    pairs: list[tuple[int, int]] = []
    t = np.zeros(0)
    imp = stp = np.zeros((len(eqs.outputs), len(eqs.inputs), 0))
    if eqs.inputs and eqs.outputs:
        f = frequency_grid(table, quick)
        fr = frequency_response(compiled, frequency_hz=f, params=point)
        pairs = _pairs(eqs, f.size)
        try:
            gain = np.asarray(steady_state_gain(compiled, params=point))
        except (ModelError, ValueError, np.linalg.LinAlgError) as e:
            notes["gain"] = f"no steady-state gain: {e}"
        if len(eqs.inputs) == len(eqs.outputs):
            try:
                tz = np.asarray(transmission_zeros(compiled, params=point))
            except (ModelError, ValueError, np.linalg.LinAlgError) as e:
                notes["zeros"] = f"no transmission zeros: {e}"
        else:
            notes["zeros"] = (f"not square ({len(eqs.outputs)} outputs, {len(eqs.inputs)} "
                              "inputs): no transmission zeros")
        span = _duration(np.asarray(table.eigenvalues))
        t = np.linspace(0.0, span, 301 if quick else 1201)
        imp = np.asarray(impulse(compiled, t, params=point).y).reshape(len(eqs.outputs),
                                                                  len(eqs.inputs), t.size)
        stp = np.asarray(step(compiled, t, params=point).y).reshape(len(eqs.outputs),
                                                               len(eqs.inputs), t.size)
    else:
        notes["responses"] = "the model has no inputs or no outputs: no responses"

    subs = {p.symbol: to_sympy(point.get(p.name, p.default)) for p in eqs.parameters}
    drawing = draw_model(eqs.system, subs) if eqs.system is not None else Drawing([])
    return ModelReport(
        name=eqs.name, equations=eqs, compiled=compiled, point=point,
        sweep_parameter=sweep_parameter if values.size >= 2 else None, sweep_values=values,
        sweep_roots=roots, crossings=crossings, modal=table, structural_zeros=zeros,
        shapes=shapes, body_modes=body, centres=centres, frequency=fr, pairs=pairs,
        gain=gain, zeros=tz, time_s=t, impulse=imp, step=stp, drawing=drawing, quick=quick,
        notes=notes)


def numeric_matrix(m: sp.Matrix, values: dict) -> np.ndarray:
    """A symbolic matrix at ``values`` (names or symbols) as floats."""
    subs = {sp.Symbol(k) if isinstance(k, str) else k: to_sympy(v) for k, v in values.items()}
    return np.array(m.xreplace(subs).evalf(), dtype=float) if m.shape[0] * m.shape[1] else \
        np.zeros(m.shape)
