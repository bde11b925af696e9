"""Self-contained HTML reports: a small page builder any study can use.

:class:`HtmlReport` collects headings, paragraphs, tables, figures (embedded as
base64 PNG and also written next to the report) and equations (MathML from
:func:`sympy.printing.mathml.mathml`, so a browser renders them without network).
The math font STIX Two Math (an OpenType font with a ``MATH`` table; see
``symeom/studies/fonts/README.md``) is embedded as a base64 ``@font-face``, so
brackets stretch to the height of a matrix in any browser, math fonts installed
or not.
"""

from __future__ import annotations

import base64
import functools
import html
import io
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp
from sympy.printing.mathml import mathml

from ..symbolic.equations import decimal

__all__ = [
    "MATH_FONT",
    "HtmlReport",
    "Markup",
    "figure_png",
    "fmt",
    "font_face_css",
    "html_table",
    "mathml_equation",
    "readable",
]

#: The embedded math font: family name and file (``fonts/`` beside this module).
MATH_FONT = ("STIX Two Math", Path(__file__).resolve().parent / "fonts" /
             "STIXTwoMath-Regular.woff")

CSS = """
body { font-family: Georgia, 'DejaVu Serif', serif; max-width: 1180px; margin: 2em auto;
       padding: 0 1em; line-height: 1.45; color: #222; }
h1 { border-bottom: 2px solid #444; } h2 { border-bottom: 1px solid #aaa; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 2px 8px; text-align: left; }
td.num { text-align: right; }
th { background: #eee; } td:first-child, th:first-child { text-align: left; }
caption { caption-side: top; text-align: left; font-style: italic; padding: 4px 0; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-style: italic; font-size: 0.9em; }
.math { overflow-x: auto; overflow-y: hidden; margin: 0.6em 0; font-size: 0.9em; }
math { font-family: 'STIX Two Math', math; }
.group { display: flex; flex-wrap: wrap; gap: 0 1.5em; }
.note { background: #f5f5ee; border-left: 4px solid #bb9; padding: 0.4em 0.8em; }
"""


@functools.lru_cache(maxsize=1)
def font_face_css() -> str:
    """The ``@font-face`` rule of :data:`MATH_FONT`, the font file inlined as base64."""
    family, path = MATH_FONT
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return (f"@font-face {{ font-family: '{family}'; font-style: normal; font-weight: 400; "
            f"src: url(data:font/woff;base64,{data}) format('woff'); }}\n")


def fmt(x: Any, digits: int = 4) -> str:
    """A number for a table: ``digits`` significant digits, NaN as '–', inf as '> ...'."""
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    if isinstance(x, str):
        return x
    if isinstance(x, complex):
        sign = "+" if x.imag >= 0 else "−"
        return f"{x.real:.{digits}g} {sign} {abs(x.imag):.{digits}g}i" if x.imag else \
            f"{x.real:.{digits}g}"
    x = float(x)
    if abs(x) < 1e-12:
        x = 0.0
    if np.isnan(x):
        return "–"
    if np.isinf(x):
        return "none" if x > 0 else "−inf"
    return f"{x:.{digits}g}"


class Markup(str):
    """A table cell that is HTML already (inline MathML of a name): not escaped."""


def html_table(header: Sequence[str], rows: Sequence[Sequence[Any]], caption: str = "",
               digits: int = 4) -> str:
    """An HTML table; cells are formatted with :func:`fmt` and escaped (but
    :class:`Markup` cells)."""
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)

    def cell(c: Any) -> str:
        if isinstance(c, Markup):
            return f"<td>{c}</td>"
        num = isinstance(c, (int, float, complex, np.number)) and not isinstance(c, bool)
        return f"<td{' class=num' if num else ''}>{html.escape(fmt(c, digits))}</td>"

    body = "".join("<tr>" + "".join(cell(c) for c in r) + "</tr>" for r in rows)
    cap = f"<caption>{html.escape(caption)}</caption>" if caption else ""
    return f"<table>{cap}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def figure_png(fig: Any, path: Path | None = None, dpi: int = 110) -> str:
    """Base64 PNG of a matplotlib figure (also written to ``path``); closes a pyplot figure."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    if getattr(fig.canvas, "manager", None) is not None:  # made with pyplot
        import matplotlib.pyplot as plt

        plt.close(fig)
    data = buf.getvalue()
    if path is not None:
        Path(path).write_bytes(data)
    return base64.b64encode(data).decode("ascii")


def readable(m: sp.Matrix, digits: int = 4) -> sp.Matrix:
    """Entries expanded, numbers rounded to ``digits`` significant digits.

    Numbers that read as integers at ``digits`` digits print as integers (``2200 u``,
    ``-2035``; not ``2200.0 u``, ``-2035.0``).
    """
    return decimal(m.applyfunc(sp.expand), digits)


def mathml_equation(lhs: str, expr: Any) -> str:
    """``<math display="block">`` of ``lhs = expr`` (presentation MathML)."""
    body = mathml(expr, printer="presentation")
    left = f"<mi mathvariant='bold'>{html.escape(lhs)}</mi>" if len(lhs) == 1 else \
        mathml(sp.Symbol(lhs), printer="presentation")
    return ("<div class='math'><math xmlns='http://www.w3.org/1998/Math/MathML' "
            f"display='block'><mrow>{left}<mo>=</mo>{body}</mrow></math></div>")


class HtmlReport:
    """A small HTML document builder (one self-contained page).

    Parameters
    ----------
    title : str
        Page title and first heading.
    out : Path, optional
        Folder where figures are also written as PNG files.
    on_figure : callable, optional
        Called with the figure's name before each figure is drawn (progress).
    """

    def __init__(self, title: str, out: Path | None = None,
                 on_figure: Callable[[str], None] | None = None):
        self.title = title
        self.out = out
        self.on_figure = on_figure
        self.parts: list[str] = [f"<h1>{html.escape(title)}</h1>"]
        self.figures: list[Path] = []

    def heading(self, text: str, level: int = 2, anchor: str | None = None) -> None:
        """A section heading (``id`` = ``anchor``)."""
        ident = f" id='{html.escape(anchor)}'" if anchor else ""
        self.parts.append(f"<h{level}{ident}>{html.escape(text)}</h{level}>")

    def paragraph(self, text: str, escape: bool = True, css: str = "") -> None:
        """A paragraph (``escape=False`` for trusted inline HTML)."""
        cls = f" class='{css}'" if css else ""
        self.parts.append(f"<p{cls}>{html.escape(text) if escape else text}</p>")

    def raw(self, markup: str) -> None:
        """Trusted HTML."""
        self.parts.append(markup)

    def table(self, header: Sequence[str], rows: Sequence[Sequence[Any]], caption: str = "",
              digits: int = 4) -> None:
        """A table (see :func:`html_table`)."""
        self.parts.append(html_table(header, rows, caption, digits))

    def figure(self, fig: Any, name: str, caption: str) -> None:
        """Embed a matplotlib figure; write it to ``out/name.png`` as well."""
        if self.on_figure is not None:
            self.on_figure(name)
        path = self.out / f"{name}.png" if self.out is not None else None
        data = figure_png(fig, path)
        if path is not None:
            self.figures.append(path)
        self.parts.append(f"<figure><img alt='{html.escape(caption)}' "
                          f"src='data:image/png;base64,{data}'>"
                          f"<figcaption>{html.escape(caption)}</figcaption></figure>")

    def equation(self, lhs: str, expr: Any) -> None:
        """A displayed MathML equation ``lhs = expr``."""
        self.parts.append(mathml_equation(lhs, expr))

    def to_html(self) -> str:
        """The complete page."""
        return ("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
                f"<title>{html.escape(self.title)}</title><style>{font_face_css()}{CSS}"
                "</style></head><body>"
                + "\n".join(self.parts) + "</body></html>")

    def write(self, path: Path) -> Path:
        """Write the page (UTF-8) and return its path."""
        path = Path(path)
        path.write_text(self.to_html(), encoding="utf-8")
        return path
