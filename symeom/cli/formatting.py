"""What the command line prints: equations as text, Markdown or LaTeX, numbers as decimals.

The equations hold exact rationals (``1.189 -> 1189/1000``); printed for a
reader, every number becomes a decimal with ``digits`` significant digits
(``1730.38``, not ``8651885830784913/5000000000000``) unless ``exact`` is asked.
"""

from __future__ import annotations

import shutil
from collections.abc import Mapping, Sequence
from typing import Any

import sympy as sp

from ..symbolic.equations import Equations, decimal

__all__ = ["decimal", "equations_latex", "equations_markdown", "equations_text", "number",
           "values_text"]

HOLONOMIC = ("M v' + C v + K q = F u + G u'  with v = q'", "y = Cq q + Cv v + Ca v' + D u")
GENERAL = ("q' = R q + S v", "M v' + C v + K q = F u + G u'", "y = Cq q + Cv v + Ca v' + D u")


def number(x: float | None, digits: int = 6) -> str:
    """A parameter value as a reader writes it: ``1730``, ``0.005``, ``1.23e-07`` (``-``:
    no value)."""
    if x is None:
        return "-"
    x = float(x)
    if x == 0:
        return "0"
    text = f"{x:.{digits}g}"
    return text


def values_text(values: Mapping[str, Any], units: Mapping[str, str] | None = None) -> str:
    """``u = 50 m/s, hoff = 0.1 m`` (units where known)."""
    units = units or {}
    parts = []
    for k, v in values.items():
        unit = units.get(k, "")
        parts.append(f"{k} = {number(v)}" + (f" {unit}" if unit and unit != "-" else ""))
    return ", ".join(parts)


def _signals(names: Sequence[str], units: Sequence[str]) -> str:
    units = list(units) + [""] * (len(names) - len(units))
    return ", ".join(f"{n} [{u}]" if u else n for n, u in zip(names, units, strict=False))


def _parameters_lines(eqs: Equations) -> list[str]:
    free = {s.name for s in eqs.free_symbols}
    shown = [p for p in eqs.parameters if p.name in free]
    if not shown:
        return ["symbols: none (every parameter is a number)"]
    return ["symbols (default value):"] + [
        f"  {p.name} = {number(p.default)}" + (f" {p.unit}" if p.unit else "")
        + (f"  ({p.description})" if p.description else "") for p in shown]


def _shown(eqs: Equations) -> list[str]:
    names = ["M", "C", "K", "F", "G"]
    if not eqs.is_holonomic:
        names = ["R", "S"] + names
    return names + ["Cq", "Cv", "Ca", "D"]


def _matrix_block(name: str, m: sp.Matrix, width: int) -> list[str]:
    if not (m.shape[0] and m.shape[1]):
        return [f"{name} = [] (empty, {m.shape[0]} x {m.shape[1]})"]
    if m.is_zero_matrix:
        return [f"{name} = 0 ({m.shape[0]} x {m.shape[1]})"]
    art = sp.pretty(m, use_unicode=True, wrap_line=False)
    lines = art.splitlines()
    if max(len(line) for line in lines) + 4 <= width:
        pad = " " * (len(name) + 3)
        mid = len(lines) // 2
        return [(f"{name} = " if i == mid else pad) + line for i, line in enumerate(lines)]
    out = [f"{name} ({m.shape[0]} x {m.shape[1]}; too wide for the terminal, nonzero entries):"]
    for i in range(m.shape[0]):
        for j in range(m.shape[1]):
            if m[i, j] != 0:
                out.append(f"  {name}[{i},{j}] = {sp.sstr(m[i, j])}")
    return out


def equations_text(eqs: Equations, exact: bool = False, state_space: bool = False,
                   width: int | None = None, title: str | None = None) -> str:
    """A terminal-readable page of the equations (pretty-printed matrices)."""
    width = width or shutil.get_terminal_size((100, 24)).columns
    conv = lambda m: m if exact else decimal(m)  # noqa: E731
    lines = [title or f"{eqs.name}, {eqs.convention} convention", ""]
    lines += ["  " + line for line in (HOLONOMIC if eqs.is_holonomic else GENERAL)]
    lines += ["", "coordinates q: " + _signals(eqs.coordinates, eqs.coordinate_units)]
    if not eqs.is_holonomic:
        lines.append("speeds v: " + ", ".join(eqs.speeds))
    lines.append("inputs u: " + (_signals(eqs.inputs, eqs.input_units) or "none"))
    lines.append("outputs y: " + (_signals(eqs.outputs, eqs.output_units) or "none"))
    lines += _parameters_lines(eqs)
    if not exact:
        lines.append("(numbers as decimals, 6 significant digits; --exact prints fractions)")
    for n in _shown(eqs):
        lines.append("")
        lines += _matrix_block(n, conv(getattr(eqs, n)), width)
    if state_space:
        A, B, C, D = eqs.state_space()
        lines += ["", "state space x' = A x + B u, y = C x + D u, x = [q, v - M^-1 G u]:"]
        for n, m in (("A", A), ("B", B), ("C", C), ("D", D)):
            lines.append("")
            lines += _matrix_block(n, conv(m), width)
    return "\n".join(lines)


def equations_markdown(eqs: Equations, exact: bool = False, state_space: bool = False,
                       title: str | None = None) -> str:
    """Markdown with the matrices as LaTeX blocks (decimals unless ``exact``)."""
    conv = (lambda m: m) if exact else decimal
    lines = [f"## {eqs.name} ({eqs.convention} convention)", ""]
    if title:
        lines += [f"Model: {title}.", ""]
    lines.append("Coordinates: " + ", ".join(f"`{c}`" for c in eqs.coordinates))
    if not eqs.is_holonomic:
        lines.append("Speeds: " + ", ".join(f"`{c}`" for c in eqs.speeds))
    lines.append("Inputs: " + ", ".join(f"`{c}`" for c in eqs.inputs))
    lines.append("Outputs: " + ", ".join(f"`{c}`" for c in eqs.outputs))
    free = {s.name for s in eqs.free_symbols}
    syms = [f"`{p.name}` = {number(p.default)} {p.unit}".rstrip()
            for p in eqs.parameters if p.name in free]
    lines.append("Symbols (default): " + (", ".join(syms) if syms else "none"))
    lines.append("")
    for n in _shown(eqs):
        m = getattr(eqs, n)
        if m.shape[0] and m.shape[1]:
            lines += ["$$", rf"\mathbf{{{n}}} = " + sp.latex(conv(m)), "$$", ""]
    if state_space:
        for n, m in zip("ABCD", eqs.state_space(), strict=True):
            lines += ["$$", rf"\mathbf{{{n}}} = " + sp.latex(conv(m)), "$$", ""]
    return "\n".join(lines).rstrip() + "\n"


def equations_latex(eqs: Equations, exact: bool = False,
                    which: Sequence[str] = ("M", "C", "K", "F", "G")) -> str:
    """One LaTeX line: the coordinate vector and the chosen matrices."""
    if exact:
        return eqs.latex(tuple(which))
    shown = eqs.subs({})
    for n in which:
        setattr(shown, n, decimal(getattr(eqs, n)))
    return shown.latex(tuple(which))
