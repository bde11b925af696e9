"""Item names written in LaTeX (EoM's ``$m_{\\delta}$``) as inline MathML for the pages.

EoM's input files name items in LaTeX for its plots (``$\\phi$``, ``$z_2-z_0$``,
``$\\delta_{\\text{f}}$``, often with the doubled backslashes of an Octave string).
A page shows such a name as presentation MathML, the way it shows the matrices:
the text between ``$`` signs is read as the small part of LaTeX that names use
(letters, digits, operators, Greek letters, ``_`` and ``^``, braces, ``\\text``,
``\\mathrm``, accents such as ``\\dot``); any other command shows as its name.
Text outside ``$`` signs, and a name with an odd number of them, stays text.
"""

from __future__ import annotations

import html
import re
import unicodedata

__all__ = ["name_markup"]

_TOKEN = re.compile(r"\\+([A-Za-z]+)|\\+(.)|([A-Za-z])|([0-9])|(\s+)|(.)")
_TEXT = {"text", "textrm", "mathrm", "textit", "mathit", "operatorname", "mbox", "textbf",
         "mathbf"}
_ACCENTS = {"dot": "˙", "ddot": "¨", "hat": "^", "bar": "¯", "tilde": "~", "vec": "→"}
_SYMBOLS = {"cdot": "·", "times": "×", "pm": "±", "infty": "∞", "partial": "∂",
            "prime": "′", "circ": "∘", "deg": "°", "to": "→", "le": "≤", "ge": "≥"}
_VARIANTS = {"varphi": "φ", "varepsilon": "ε", "vartheta": "ϑ", "varrho": "ϱ",
             "varsigma": "ς", "varpi": "ϖ", "lambda": "λ", "Lambda": "Λ"}


def _greek(name: str) -> str | None:
    if name in _VARIANTS:
        return _VARIANTS[name]
    case = "CAPITAL" if name[0].isupper() else "SMALL"
    try:
        return unicodedata.lookup(f"GREEK {case} LETTER {name.upper()}")
    except KeyError:
        return None


class _Parser:
    """Recursive descent over the tokens of one ``$...$`` segment."""

    def __init__(self, source: str):
        self.tokens = [m for m in _TOKEN.finditer(source) if not m.group(5)]
        self.at = 0

    def _peek(self):
        return self.tokens[self.at] if self.at < len(self.tokens) else None

    def _digit_after(self) -> bool:
        after = self.tokens[self.at + 1] if self.at + 1 < len(self.tokens) else None
        return after is not None and bool(after.group(4))

    def sequence(self) -> str:
        out = []
        while (tok := self._peek()) is not None and tok.group(0) != "}":
            out.append(self.scripted())
        return "".join(out)

    def _raw_argument(self) -> str:
        """The text of the next group (or token), for ``\\text{...}``."""
        tok = self._peek()
        if tok is None:
            return ""
        self.at += 1
        if tok.group(0) != "{":
            return tok.group(1) or tok.group(0)
        depth, parts = 1, []
        while (tok := self._peek()) is not None:
            self.at += 1
            depth += {"{": 1, "}": -1}.get(tok.group(0), 0)
            if depth == 0:
                break
            parts.append(tok.group(1) or tok.group(2) or tok.group(0))
        return "".join(parts)

    def scripted(self) -> str:
        base = self.atom()
        sub = sup = None
        while (tok := self._peek()) is not None and tok.group(0) in ("_", "^"):
            self.at += 1
            arg = self.atom(script=True)
            if tok.group(0) == "_":
                sub = arg
            else:
                sup = arg
        if sub is not None and sup is not None:
            return f"<msubsup>{base}{sub}{sup}</msubsup>"
        if sub is not None:
            return f"<msub>{base}{sub}</msub>"
        if sup is not None:
            return f"<msup>{base}{sup}</msup>"
        return base

    def atom(self, script: bool = False) -> str:
        """One atom; a script (after ``_`` or ``^``) takes one digit, as in LaTeX."""
        tok = self._peek()
        if tok is None:
            return "<mrow></mrow>"
        self.at += 1
        command, other, letter, number = tok.group(1), tok.group(2), tok.group(3), tok.group(4)
        if tok.group(0) == "{":
            inner = self.sequence()
            if self._peek() is not None:
                self.at += 1  # the closing brace
            return f"<mrow>{inner}</mrow>"
        if command:
            if command in _TEXT:
                return f"<mtext>{html.escape(self._raw_argument())}</mtext>"
            if command in _ACCENTS:
                return (f"<mover accent='true'>{self.atom()}"
                        f"<mo>{_ACCENTS[command]}</mo></mover>")
            if command in _SYMBOLS:
                return f"<mo>{_SYMBOLS[command]}</mo>"
            greek = _greek(command)
            return f"<mi>{greek}</mi>" if greek else \
                f"<mi mathvariant='normal'>{html.escape(command)}</mi>"
        if other is not None:  # \, \; \\ ... : spacing
            return "<mspace width='0.2em'/>"
        if letter:
            return f"<mi>{letter}</mi>"
        if number:
            while not script and (nxt := self._peek()) is not None and (
                    nxt.group(4) or (nxt.group(0) == "." and self._digit_after())):
                number += nxt.group(0)
                self.at += 1
            return f"<mn>{number}</mn>"
        if tok.group(0) == "}":
            return ""
        return f"<mo>{html.escape(tok.group(0))}</mo>"


def name_markup(name: str) -> str:
    """HTML of an item name: ``$...$`` parts as inline MathML, the rest escaped text.

    Examples
    --------
    >>> name_markup("$m_{\\\\delta}$")
    "<math xmlns='http://www.w3.org/1998/Math/MathML'><msub><mi>m</mi><mrow><mi>δ</mi></mrow></msub></math>"
    >>> name_markup("front axle")
    'front axle'
    """
    parts = str(name).split("$")
    if len(parts) < 3 or len(parts) % 2 == 0:
        return html.escape(str(name))
    out = []
    for k, part in enumerate(parts):
        if k % 2 == 0:
            out.append(html.escape(part))
        elif part:
            out.append("<math xmlns='http://www.w3.org/1998/Math/MathML'>"
                       f"{_Parser(part).sequence()}</math>")
    return "".join(out)
