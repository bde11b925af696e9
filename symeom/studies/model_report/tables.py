"""The tables of a model report (each written as a CSV file and shown on the page)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import sympy as sp

from ...parameters import to_sympy

if TYPE_CHECKING:
    from ...analysis.crossings import Crossing
    from ...symbolic import System

#: a ModelReport (not imported, even for the type checker: compute imports this module,
#: and tests/test_layout.py forbids import cycles, TYPE_CHECKING ones included)
_Report = Any

__all__ = ["item_rows", "numeric_matrices", "report_tables"]


def _text(v: Any) -> str:
    if isinstance(v, (sp.MatrixBase, list, tuple)):
        return "(" + ", ".join(_text(c) for c in v) + ")"
    try:
        return f"{float(v):.6g}"
    except (TypeError, ValueError):
        return str(v)


def item_rows(system: System) -> list[list[str]]:
    """``[type, name, bodies, location(s)]`` of every item."""
    rows = []
    for item in system:
        kind = type(item).__name__
        bodies = getattr(item, "bodies", None) or getattr(item, "body", "")
        if isinstance(bodies, (tuple, list)):
            bodies = " – ".join(map(str, bodies))
        if hasattr(item, "locations"):
            where = " → ".join(_text(p) for p in item.locations)
        else:
            where = _text(getattr(item, "location", ""))
        rows.append([kind, str(item.name), str(bodies), where])
    return rows


def numeric_matrices(report: _Report) -> dict[str, np.ndarray]:
    """``M, C, K, F, G`` at the reported point."""
    if "matrices" in report._cache:
        return report._cache["matrices"]
    eqs = report.equations
    symbols = [p.symbol for p in eqs.parameters]
    values = [float(report.point.get(p.name, p.default)) for p in eqs.parameters]
    out = {}
    for name in ("M", "C", "K", "F", "G"):
        m = getattr(eqs, name)
        if m.rows * m.cols == 0:
            out[name] = np.zeros(m.shape)
            continue
        try:
            fn = sp.lambdify(symbols, m, modules="numpy", cse=True)
            out[name] = np.array(fn(*values), dtype=float).reshape(m.shape)
        except (TypeError, ValueError, AttributeError):  # exact big numbers: evaluate
            subs = {p.symbol: to_sympy(report.point.get(p.name, p.default))
                    for p in eqs.parameters}
            out[name] = np.array(m.xreplace(subs).evalf(), dtype=float)
    report._cache["matrices"] = out
    return out


def _c(z: complex) -> list[float]:
    return [float(np.real(z)), float(np.imag(z))]


def report_tables(r: _Report) -> dict[str, tuple[list[str], list[list]]]:
    """``name: (header, rows)`` of every table of the report ``r``."""
    eqs = r.equations
    t: dict[str, tuple[list[str], list[list]]] = {}
    if eqs.system is not None:
        t["items"] = (["type", "name", "bodies", "location_m"], item_rows(eqs.system))
    t["preloads"] = (["item", "row", "preload_N_or_Nm"], [
        [name, k, float(v)] for name, m in _preloads(r).items() for k, v in enumerate(m)])
    t["modes"] = (["root_real_1_s", "root_imag_rad_s", "natural_frequency_hz",
                   "damping_ratio", "time_constant_s", "period_s"],
                  [[float(row.eigenvalue.real), float(row.eigenvalue.imag),
                    float(row.omega_n_hz), float(row.zeta), float(row.tau_s),
                    float(row.period_s)] for row in r.modal.rows])
    if r.sweep_parameter:
        header = [r.sweep_parameter] + [f"mode{m}_{p}" for m in range(r.sweep_roots.shape[1])
                                        for p in ("real_1_s", "imag_rad_s")]
        t["sweep_roots"] = (header, [[float(x)] + [v for z in row for v in _c(z)]
                                     for x, row in zip(r.sweep_values, r.sweep_roots,
                                                       strict=True)])
        t["crossings"] = (["parameter", "value", "direction", "kind", "frequency_hz",
                           "root_real_1_s", "root_imag_rad_s", "mode", "dominant"],
                          [[c.parameter, c.value, c.direction, c.kind, c.frequency_hz,
                            *_c(c.root), c.mode, dominant_at(r, c)] for c in r.crossings])
    t["mode_shapes"] = (["mode", "coordinate", "magnitude", "phase_deg"], [
        [m, coord, float(abs(r.shapes.shapes[i, m])),
         float(np.degrees(np.angle(r.shapes.shapes[i, m])))]
        for m in range(r.shapes.shapes.shape[1])
        for i, coord in enumerate(r.shapes.coordinates)])
    if r.body_modes is not None:
        rows = []
        for m, axes in enumerate(r.centres):
            for b, ax in enumerate(axes):
                rows.append([m, r.body_modes.bodies[b], *ax.point.tolist(),
                             *ax.direction.tolist(), ax.pitch_m_rad, ax.at_infinity,
                             ax.moves, ax.out_of_phase])
        t["rotation_centres"] = (["mode", "body", "x_m", "y_m", "z_m", "axis_x", "axis_y",
                                  "axis_z", "pitch_m_rad", "at_infinity", "moves",
                                  "out_of_phase"], rows)
    if r.gain is not None:
        t["dc_gain"] = (["output"] + list(eqs.inputs),
                        [[o] + [float(v) for v in r.gain[k]] for k, o in enumerate(eqs.outputs)])
    if r.zeros is not None:
        t["transmission_zeros"] = (["real_1_s", "imag_rad_s"], [_c(z) for z in r.zeros])
    if r.frequency is not None:
        f = r.frequency.frequency_hz
        mag, ph = r.frequency.magnitude_db, r.frequency.phase_deg
        cols = [(o, i) for o in range(len(eqs.outputs)) for i in range(len(eqs.inputs))]
        header = ["frequency_hz"] + [f"{eqs.outputs[o]}/{eqs.inputs[i]}_{p}"
                                     for o, i in cols for p in ("db", "deg")]
        t["frequency_response"] = (header, [[float(f[k])] + [float(a[o, i, k])
                                                            for o, i in cols
                                                            for a in (mag, ph)]
                                           for k in range(f.size)])
        for kind, y in (("impulse", r.impulse), ("step", r.step)):
            header = ["t_s"] + [f"{eqs.outputs[o]}/{eqs.inputs[i]}" for o, i in cols]
            t[kind] = (header, [[float(r.time_s[k])] + [float(y[o, i, k]) for o, i in cols]
                                for k in range(r.time_s.size)])
    for name, matrix in numeric_matrices(r).items():
        t[f"matrix_{name}"] = ([f"col{j}" for j in range(matrix.shape[1])],
                               [list(map(float, row)) for row in matrix])
    return t


def _preloads(r: _Report) -> dict[str, np.ndarray]:
    eqs = r.equations
    subs = {p.symbol: to_sympy(r.point.get(p.name, p.default)) for p in eqs.parameters}
    out: dict[str, np.ndarray] = {}
    import warnings

    from ...errors import ModelWarning

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ModelWarning)
            pre = eqs.preloads
    except Exception as e:  # noqa: BLE001 - a model whose statics cannot be solved
        r.notes["preloads"] = f"no preloads: {e}"
        return out
    for name, m in pre.items():
        out[name] = np.array(sp.Matrix(m).xreplace(subs).evalf(), dtype=float).ravel()
    return out


def dominant_at(r: _Report, c: Crossing) -> str:
    """The coordinate that dominates the mode of crossing ``c`` (at the crossing)."""
    from ...analysis import mode_shapes

    point = {**r.point, c.parameter: c.value}
    try:
        ms = mode_shapes(r.compiled, params=point)
    except Exception:  # noqa: BLE001 - a name only
        return ""
    k = int(np.argmin(np.abs(ms.eigenvalues - c.root)))
    return ms.coordinates[int(np.argmax(np.abs(ms.shapes[:, k])))]
