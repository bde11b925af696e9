"""``symeom docs``: build the documentation site locally and open it.

The sources are the ``docs/`` folder of a symeom checkout (an editable install,
``pip install -e ".[docs]"``); a wheel does not carry them.  The build is
``python -m sphinx -W --keep-going -b html docs docs/_build/html``: warnings are errors,
and no network is needed (math is MathML, figures are made from the installed models).
"""

from __future__ import annotations

import argparse
import importlib.util
import subprocess
import sys
import webbrowser
from pathlib import Path

from .commands import CliError

__all__ = ["DOCS_EXTRA", "cmd_docs", "docs_source"]

#: What to install for the build.
DOCS_EXTRA = 'pip install -e ".[docs]"'
_NEEDED = ("sphinx", "myst_parser", "numpydoc", "latex2mathml")


def docs_source(source: str | Path | None = None) -> Path:
    """The folder with the docs' ``conf.py``: ``source``, else ``docs/`` beside the package.

    Raises
    ------
    CliError
        When there is no ``conf.py`` there (symeom installed from a wheel, not a checkout).
    """
    if source is not None:
        folder = Path(source)
    else:
        folder = Path(__file__).resolve().parents[2] / "docs"
    if not (folder / "conf.py").is_file():
        raise CliError(f"no documentation sources at {folder} (no conf.py): the docs are "
                       "built from a checkout of symeom; clone it and run 'symeom docs' "
                       f"there after {DOCS_EXTRA}, or name the folder with --source")
    return folder


def cmd_docs(args: argparse.Namespace) -> int:
    """``symeom docs [--open] [--source DIR] [--out DIR]``."""
    source = docs_source(args.source)
    missing = [m for m in _NEEDED if importlib.util.find_spec(m) is None]
    if missing:
        raise CliError(f"building the docs needs {', '.join(missing)}: install the docs "
                       f"extra, {DOCS_EXTRA} (in {source.parent})")
    out = Path(args.out) if args.out else source / "_build" / "html"
    command = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
               str(source), str(out)]
    print("building the docs: " + " ".join(command[1:]), flush=True)
    status = subprocess.call(command)
    if status != 0:
        raise CliError(f"the docs build failed (sphinx exit status {status}; its messages "
                       "are above)")
    index = (out / "index.html").resolve()
    print(f"docs written to {index}")
    if args.open:
        webbrowser.open(index.as_uri())
    return 0
