"""Item names written in LaTeX (EoM's ``$m_{\\delta}$``) as inline MathML for the pages.

EoM's input files name items in LaTeX for its plots (``$\\phi$``, ``$z_2-z_0$``,
``$\\delta_{\\text{f}}$``, often with the doubled backslashes of an Octave string).
A page shows such a name as presentation MathML, the way it shows the matrices.
The text between ``$`` signs is converted by ``latex2mathml``, the converter the
documentation already uses for its formulas: it knows LaTeX's math (fractions,
roots, accents, fonts, the glyphs of ``\\phi`` and ``\\varphi``, a minus sign for
``-``, one token per script), which a parser of our own covered only in part.
What is ours is what names need around it:

* an Octave string's doubled backslash before a command (``\\\\theta``) is one;
  ``\\mathrm`` is read as ``\\textrm`` (latex2mathml drops its upright shape);
* ``<``, ``>`` and ``&`` in the name stay characters (latex2mathml copies the
  text of ``\\text{...}`` unescaped into its markup), and the markup is written
  anew from its parsed tree, so a name can never inject HTML;
* LaTeX that latex2mathml refuses (``$a_$``, ``$\\left($``), text outside ``$``
  signs and a name with an odd number of them stay text.
"""

from __future__ import annotations

import html
import re
import xml.etree.ElementTree as ET

from latex2mathml.converter import convert

__all__ = ["name_markup"]

_MATHML = "http://www.w3.org/1998/Math/MathML"
#: Characters kept out of latex2mathml's markup: private-use stand-ins, put back as text.
_STAND_IN = {"<": "\ue000", ">": "\ue001", "&": "\ue002"}
_BACK = {v: k for k, v in _STAND_IN.items()}
_DOUBLED = re.compile(r"\\\\(?=[A-Za-z])")


def _restored(text: str | None) -> str | None:
    if text is None:
        return None
    for stand_in, char in _BACK.items():
        text = text.replace(stand_in, char)
    return text


def _math(latex: str) -> str | None:
    """One ``$...$`` segment as a ``<math>`` element, or None if it is not LaTeX."""
    source = _DOUBLED.sub(r"\\", latex).replace("\\mathrm", "\\textrm")
    for char, stand_in in _STAND_IN.items():
        source = source.replace(char, stand_in)
    try:
        tree = ET.fromstring(convert(source, display="inline"))
    except Exception:  # latex2mathml raises many types for what it cannot read
        return None
    for el in tree.iter():
        el.tag = el.tag.removeprefix("{" + _MATHML + "}")
        el.text, el.tail = _restored(el.text), _restored(el.tail)
        el.attrib.pop("display", None)
    tree.set("xmlns", _MATHML)
    return ET.tostring(tree, encoding="unicode", short_empty_elements=True)


def name_markup(name: str) -> str:
    """HTML of an item name: ``$...$`` parts as inline MathML, the rest escaped text.

    Examples
    --------
    >>> name_markup("front axle")
    'front axle'
    >>> name_markup("$z_2$ travel").endswith("<mn>2</mn></msub></mrow></math> travel")
    True
    """
    parts = str(name).split("$")
    if len(parts) < 3 or len(parts) % 2 == 0:
        return html.escape(str(name))
    out = []
    for k, part in enumerate(parts):
        if k % 2 == 0:
            out.append(html.escape(part))
        elif part:
            math = _math(part)
            out.append(math if math is not None else html.escape(f"${part}$"))
    return "".join(out)
