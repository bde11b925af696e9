"""The gallery: one page per installed model, generated when the docs build starts.

For every name of :func:`symeom.catalog.model_names` this writes ``gallery/<name>.md``:
the model module's docstring, its parameters, the item table, a drawing of the items'
geometry, the equations (in closed form in the model's argument when they are small), the
modal table at the defaults, a root locus over the model's ``ARGUMENT`` (or its default
symbol) and a Bode plot of the first input to the first output.  The numbers and the
drawing come from the functions of ``symeom report`` (:mod:`symeom.studies.model_report`):
its item table and axonometric drawing, its modal table without the structural zero roots,
its tracked, deflated roots over the argument and its frequency grid.  Figures are PNG at a
modest resolution; a page is written again only when its model's sources or symeom
changed (the key is :func:`symeom.cache.source_hash` and the symeom version), and the
equations come from symeom's equation cache, so a second build takes seconds.
"""

from __future__ import annotations

import hashlib
import inspect
import json
import multiprocessing
import re
import sys
import time
import warnings
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp

#: Figure resolution of the gallery PNGs [dpi].
DPI = 72
#: Largest number of coordinates whose M, C, K are printed in full.
SMALL = 4
#: Largest count_ops of a matrix printed in full.
SMALL_OPS = 400
#: Models whose derivation takes minutes (the gallery build has a budget of about two):
#: their pages show the docstring, parameters, items and drawing, and say how to get the
#: rest (``symeom derive`` / ``symeom report``).
LIGHT = {"eom_samples.full_car_a_arm_pushrod", "eom_samples.quarter_car_a_arm_pushrod",
         "eom_samples.full_car_a_arm", "eom_samples.full_car_a_arm_diff",
         "eom_samples.full_car_steering"}
#: Processes that write the pages.
WORKERS = 2
#: Points of the root locus.
LOCUS_POINTS = 41


def _rst(doc: str) -> str:
    return "```{eval-rst}\n" + inspect.cleandoc(doc) + "\n```\n"


def _md_cell(x: Any) -> str:
    return str(x).replace("|", "\\|").replace("$", "\\$").replace("\n", " ")


def _table(header: list[str], rows: list[list[Any]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(_md_cell(c) for c in r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def argument_of(name: str) -> str | None:
    """The model's scalar argument: its ``ARGUMENT``, else its one default symbol."""
    from symeom import catalog

    module = catalog.model_module(name)
    arg = getattr(module, "ARGUMENT", None)
    if arg:
        return arg
    symbolic = catalog.default_symbolic(name)
    return symbolic[0] if len(symbolic) == 1 else None


def locus_range(default: float) -> np.ndarray:
    """Argument values of the root locus: 0 to twice the default (0 to 10 for a zero default)."""
    top = 2.0 * abs(default) if default else 10.0
    return np.linspace(0.0, top, LOCUS_POINTS)


def _figure(fig: Any, path: Path) -> None:
    fig.savefig(path, dpi=DPI)


def response_figure(name: str, arg: str | None, panels: list) -> Any:
    """One figure: the root locus (the report's tracked roots over the argument, structural
    zero roots left out) and/or the Bode plot.

    Fixed margins, no layout engine and no minor ticks: the gallery draws ~50 of these.
    """
    from matplotlib.figure import Figure
    from matplotlib.ticker import NullLocator

    width = sum(1 if kind == "locus" else 1.1 for kind, _, _ in panels)
    fig = Figure(figsize=(4.6 * width, 3.4))
    gs = fig.add_gridspec(2, len(panels), left=0.08, right=0.98, bottom=0.14, top=0.9,
                          wspace=0.3, hspace=0.12)
    for k, (kind, values, data) in enumerate(panels):
        if kind == "locus":
            ax = fig.add_subplot(gs[:, k])
            s = data
            ax.scatter(s.real.ravel(), s.imag.ravel() / (2 * np.pi), s=5,
                       c=np.repeat(values, s.shape[-1]), cmap="viridis", plotnonfinite=False)
            ax.axvline(0.0, color="k", lw=0.6)
            ax.set_xlabel("real part [1/s]")
            ax.set_ylabel("imaginary part [Hz]")
            ax.set_title(f"root locus, {arg} = {values[0]:g} (dark) to {values[-1]:g} "
                         "(light)", fontsize=8)
            ax.grid(alpha=0.3)
            continue
        g = data.response[0, 0]
        a1 = fig.add_subplot(gs[0, k])
        a2 = fig.add_subplot(gs[1, k], sharex=a1)
        with np.errstate(divide="ignore"):
            a1.semilogx(data.frequency_hz, 20 * np.log10(np.abs(g)))
        a2.semilogx(data.frequency_hz, np.rad2deg(np.unwrap(np.angle(g))))
        a1.set_ylabel("|G| [dB]")
        a2.set_ylabel("phase [deg]")
        a2.set_xlabel("frequency [Hz]")
        a1.set_title(f"Bode: {data.outputs[0]} / {data.inputs[0]}", fontsize=8)
        a1.tick_params(labelbottom=False)
        for a in (a1, a2):
            a.xaxis.set_minor_locator(NullLocator())
            a.grid(alpha=0.3)
    return fig


def model_page(name: str, images: Path) -> tuple[str, dict]:
    """The Markdown page of one model and what it found (for the index)."""
    import matplotlib

    matplotlib.use("Agg")
    from symeom import catalog
    from symeom.analysis import frequency_response
    from symeom.analysis.crossings import tracked_roots
    from symeom.errors import ModelError
    from symeom.parameters import item_symbols, to_sympy
    from symeom.studies.html import readable
    from symeom.studies.model_report.compute import frequency_grid, modes_at
    from symeom.studies.model_report.drawing import draw_model, isometric_figure
    from symeom.studies.model_report.tables import item_rows

    t0 = time.perf_counter()
    timing: dict[str, float] = {}
    info = catalog.describe_model(name)
    module = catalog.model_module(name)
    fn = catalog.load_model(name)
    stem = name.replace(".", "-")
    lines = [f"# `{name}`", ""]
    lines.append(_rst(module.__doc__ or fn.__doc__ or "(no docstring)"))
    lines += [f"Source: `symeom.models.{name}` (`{fn.__name__}(symbolic=(), **values)`).", ""]
    params = info.parameters
    if params:
        lines += ["## Parameters", ""]
        lines.append(_table(["name", "default", "unit", "what it is"],
                            [[f"`{p.name}`", f"{p.default:g}" if isinstance(p.default, float)
                              else p.default, p.unit, p.description] for p in params]))
    arg = argument_of(name)
    symbolic = (arg,) if arg and any(p.name == arg for p in params) else ()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            system = catalog.build(name, symbolic=symbolic)
        except ModelError:  # a structural argument (a mesh size): numbers only
            symbolic = ()
            system = catalog.build(name, symbolic=symbolic)
    lines += ["## Items", ""]
    lines.append(_table(["item", "type", "bodies"],
                        [[item, kind, bodies or "-"] for kind, item, bodies, _ in
                         item_rows(system)]))
    defaults = {p.name: p.default for p in params}
    subs = {s: to_sympy(defaults[s.name]) for s in item_symbols(system.items)
            if s.name in defaults}
    _figure(isometric_figure(draw_model(system, subs), f"{system.name}: the items"),
            images / f"{stem}-items.png")
    lines += [f"![the items of {name}](_images/{stem}-items.png)", ""]

    if name in LIGHT:
        lines += ["## Equations", "", "This model's derivation takes minutes, more than the "
                  "docs build allows per page: `symeom derive " + name + "` prints its "
                  "equations and `symeom report " + name + " --out DIR` makes its full "
                  "report (modes, root locus, Bode plots).", ""]
        found = {"name": name, "description": info.description, "states": None,
                 "argument": None, "seconds": time.perf_counter() - t0, "timing": timing}
        return "\n".join(lines), found
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        eqs = catalog.load_equations(name, convention="consistent", cache=True,
                                     symbolic=symbolic)
    timing["derive"] = time.perf_counter() - t0
    lines += ["## Equations", ""]
    lines.append("Consistent convention, every parameter at its default"
                 + (f" except `{arg}`, kept as a symbol" if symbolic else "") + ".  "
                 f"Coordinates: {', '.join(f'`{c}`' for c in eqs.coordinates)}; inputs: "
                 f"{', '.join(f'`{c}`' for c in eqs.inputs) or 'none'}; outputs: "
                 f"{', '.join(f'`{c}`' for c in eqs.outputs) or 'none'}.")
    lines.append("")
    n = len(eqs.coordinates)
    shown = []
    for m in ("M", "C", "K", "F"):
        mat = getattr(eqs, m)
        if 0 < n <= SMALL and mat.shape[0] and mat.shape[1] and mat.shape[1] <= 6:
            r = readable(mat)
            if sp.count_ops(r) <= SMALL_OPS:
                shown.append(m)
                lines += ["$$", rf"\mathbf{{{m}}} = " + sp.latex(r), "$$", ""]
    if not shown:
        lines += [f"{n} coordinates: the matrices are too large to print here "
                  f"(`symeom derive {name}` prints them).", ""]

    timing["equations"] = time.perf_counter() - t0
    num = eqs.compile()
    timing["compile"] = time.perf_counter() - t0
    point = {arg: defaults[arg]} if symbolic else {}
    found: dict[str, Any] = {"name": name, "description": info.description,
                             "states": None, "argument": arg if symbolic else None}
    try:
        tab, zeros = modes_at(num, point)
        found["states"] = len(num.states)
        at = f" at {arg} = {defaults[arg]:g}" if symbolic else ""
        apart = f"; {zeros} structural zero roots counted apart" if zeros else ""
        lines += ["## Modes", "", f"Eigenvalues{at} (thesis Table B conventions; NaN for "
                  f"real roots{apart}):", "", tab.to_markdown(), ""]
    except Exception as exc:  # a model may have no finite eigenvalues at its defaults
        lines += ["## Modes", "", f"No modal table at the defaults: {exc}", ""]

    timing["modes"] = time.perf_counter() - t0
    panels = []
    if symbolic:
        values = locus_range(float(defaults[arg]))
        panels.append(("locus", values, tracked_roots(num, arg, values)))
    if eqs.inputs and eqs.outputs:
        try:
            grid = frequency_grid(modes_at(num, point)[0], quick=True)
            panels.append(("bode", None, frequency_response(num, frequency_hz=grid,
                                                            params=point)))
        except Exception as exc:  # e.g. a pole at the origin on the grid
            lines += [f"No Bode plot: {exc}", ""]
    timing["responses"] = time.perf_counter() - t0
    if panels:
        _figure(response_figure(name, arg, panels), images / f"{stem}-responses.png")
        what = " and ".join({"locus": f"the root locus over `{arg}`",
                             "bode": "the Bode plot of the first input to the first output"}[k]
                            for k, _, _ in panels)
        lines += ["## Figures", "", f"{what[0].upper()}{what[1:]}.", "",
                  f"![{what}](_images/{stem}-responses.png)", ""]
    found["seconds"] = time.perf_counter() - t0
    found["timing"] = timing
    return "\n".join(lines), found


def _page_job(name: str, images: str) -> tuple[str, dict]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return model_page(name, Path(images))


def _key(name: str) -> str:
    import symeom
    from symeom import catalog
    from symeom.cache import core_hash, source_hash

    text = json.dumps([symeom.__version__, source_hash(catalog.load_model(name)), core_hash(),
                       Path(__file__).read_text()])
    return hashlib.sha256(text.encode()).hexdigest()


def write_gallery(docs: Path, log: Any = print) -> list[str]:
    """Write ``docs/gallery/`` (pages, images, index); return the model names."""
    from symeom import catalog

    out = docs / "gallery"
    images = out / "_images"
    images.mkdir(parents=True, exist_ok=True)
    keys_file = out / ".keys.json"
    keys = json.loads(keys_file.read_text()) if keys_file.exists() else {}
    names = catalog.model_names()
    t0 = time.perf_counter()
    todo = []
    for name in names:
        page = out / f"{name.replace('.', '-')}.md"
        key = _key(name)
        if not (page.exists() and keys.get(name, {}).get("key") == key):
            todo.append((name, key))
    # two processes (CI machines have two cores); pages are independent
    workers = min(WORKERS, len(todo)) or 1
    context = multiprocessing.get_context("fork" if sys.platform != "win32" else "spawn")
    with ProcessPoolExecutor(workers, mp_context=context) as pool:
        futures = {pool.submit(_page_job, name, str(images)): (name, key)
                   for name, key in todo}
        for future in as_completed(futures):
            name, key = futures[future]
            text, info = future.result()
            (out / f"{name.replace('.', '-')}.md").write_text(text)
            keys[name] = {"key": key, "found": info}
            log(f"gallery: {name} ({info['seconds']:.1f} s)")
    found = [keys[name]["found"] for name in names]
    keys_file.write_text(json.dumps(keys, indent=1))
    rows = [[f"[`{f['name']}`]({f['name'].replace('.', '-')}.md)",
             re.sub(r"\s+", " ", f["description"]).replace("`", ""),
             f["states"] if f["states"] is not None else "-",
             f"`{f['argument']}`" if f["argument"] else "-"] for f in found]
    index = ["# Gallery", "",
             f"Every installed model ({len(names)}: `symeom models` lists them), one page "
             "each, generated from the model's module when the docs are built: its "
             "docstring, parameters and items, a drawing of the items, the equations, the "
             "modes at the defaults, a root locus over its argument and a Bode plot.", "",
             _table(["model", "what it is", "states", "argument"], rows), "",
             "```{toctree}", ":hidden:", ":glob:", "", "*", "```", ""]
    (out / "index.md").write_text("\n".join(index))
    log(f"gallery: {len(names)} pages ({time.perf_counter() - t0:.1f} s)")
    return names


def _builder_inited(app: Any) -> None:
    from sphinx.util import logging

    logger = logging.getLogger(__name__)
    write_gallery(Path(app.srcdir), log=logger.info)


def setup(app: Any) -> dict:
    app.connect("builder-inited", _builder_inited)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
