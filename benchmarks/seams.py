"""Measures of the seams between the stages (issue 23's closing note), from the source.

Run ``python benchmarks/seams.py [CHECKOUT]`` (``--mypy``: the type checker too).  It prints

* the five longest functions of the package (lines from ``def`` to the last line of the
  body, docstring included), with file and line;
* the five widest signatures (named parameters, ``self``/``cls`` not counted, ``*args``
  and ``**kwargs`` counted as one each);
* the tuple returns between stages: functions whose return annotation is a bare
  ``tuple[A, B]`` (not the sequence ``tuple[X, ...]``) or that ``return a, b`` (a tuple
  display of two or more values), and
  whose name is used in a module of *another* stage (imported by name, or called as an
  attribute ``.name(``).  Stages are the folders (items, symbolic, numeric, analysis,
  studies, cli), ``catalog``/``cache`` together, and the top-level modules as ``base``;
  the generated runtime copy in codegen/ is not part of the package and not scanned.
  Private helpers (``_name``) count only when another stage imports them by name.
* with ``--mypy``: mypy's summary line on the configured files (``pyproject.toml``).

The counts are a syntactic proxy, stated so that they can be reproduced, not a proof.
"""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

_ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
#: the checkout to measure: this one, or a folder given on the command line (an old commit's
#: ``git archive``)
ROOT = Path(_ARGS[0]).resolve() if _ARGS else Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "symeom"
FOLDERS = ("items", "symbolic", "numeric", "analysis", "studies", "cli")


def stage_of(path: Path) -> str:
    """The stage a module belongs to (its folder below ``symeom/``, or base/catalog)."""
    parts = path.relative_to(PACKAGE).parts
    if parts[0] in FOLDERS:
        return parts[0]
    return "catalog" if parts[0] in ("catalog.py", "cache.py") else "base"


def modules() -> list[tuple[Path, ast.Module, str]]:
    """Every module of the package with its syntax tree and source."""
    out = []
    for path in sorted(PACKAGE.rglob("*.py")):
        text = path.read_text(encoding="utf-8")
        out.append((path, ast.parse(text), text))
    return out


def functions(tree: ast.Module) -> list[ast.FunctionDef | ast.AsyncFunctionDef]:
    """Every function and method of a module (nested ones included)."""
    return [n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef)]


def parameter_count(fn: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    """Named parameters (``self``/``cls`` not counted; ``*args``, ``**kw`` one each)."""
    a = fn.args
    names = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]
    if names and names[0] in ("self", "cls"):
        names = names[1:]
    return len(names) + (a.vararg is not None) + (a.kwarg is not None)


def _own_returns(fn: ast.AST) -> list[ast.Return]:
    """The return statements of ``fn`` itself (not of functions nested in it)."""
    found: list[ast.Return] = []
    stack = list(ast.iter_child_nodes(fn))
    while stack:
        node = stack.pop()
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda):
            continue
        if isinstance(node, ast.Return):
            found.append(node)
        stack.extend(ast.iter_child_nodes(node))
    return found


def positional_count(fn: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    """Parameters that can be passed by position (``self``/``cls`` not counted)."""
    names = [x.arg for x in fn.args.posonlyargs + fn.args.args]
    return len(names) - (bool(names) and names[0] in ("self", "cls"))


def returns_tuple(fn: ast.FunctionDef | ast.AsyncFunctionDef) -> bool:
    """True if the return annotation is a bare ``tuple[...]`` or a ``return a, b``."""
    ann = fn.returns
    if ann is not None:
        text = ast.unparse(ann).strip("'\"")
        if re.match(r"^(tuple|Tuple)\b", text) and ", ...]" not in text:
            return True  # a record of fixed length (``tuple[X, ...]`` is a sequence)
    return any(isinstance(r.value, ast.Tuple) and len(r.value.elts) >= 2
               for r in _own_returns(fn))


def uses_by_stage(mods: list[tuple[Path, ast.Module, str]]) -> dict[str, set[str]]:
    """Names imported by name, or called as ``.name(``, per stage."""
    used: dict[str, set[str]] = {}
    for path, tree, _ in mods:
        names = used.setdefault(stage_of(path), set())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                names.update(a.name for a in node.names)
            elif isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
                names.add(node.func.attr)
    return used


def main() -> None:
    mods = modules()
    rows = []
    for path, tree, _ in mods:
        for fn in functions(tree):
            end = fn.end_lineno or fn.lineno
            rows.append((end - fn.lineno + 1, parameter_count(fn), fn, path))
    rel = lambda p: p.relative_to(ROOT).as_posix()  # noqa: E731
    print("Longest functions (lines):")
    for n, _, fn, path in sorted(rows, key=lambda r: (-r[0], rel(r[3])))[:5]:
        print(f"  {n:4d}  {fn.name}  {rel(path)}:{fn.lineno}")
    print("Widest signatures (parameters):")
    for _, k, fn, path in sorted(rows, key=lambda r: (-r[1], rel(r[3])))[:5]:
        print(f"  {k:4d}  ({positional_count(fn)} positional)  {fn.name}  {rel(path)}:{fn.lineno}")
    used = uses_by_stage(mods)
    crossing = []
    for path, tree, _ in mods:
        stage = stage_of(path)
        others = set().union(*(v for s, v in used.items() if s != stage))
        imported = set().union(*(
            {a.name for n in ast.walk(t) if isinstance(n, ast.ImportFrom) for a in n.names}
            for p, t, _ in mods if stage_of(p) != stage))
        for fn in functions(tree):
            if fn.name.startswith("__") or not returns_tuple(fn):
                continue
            if fn.name in (imported if fn.name.startswith("_") else others):
                crossing.append(f"{rel(path)}:{fn.lineno} {fn.name}")
    print(f"Tuple returns between stages: {len(crossing)}")
    for line in crossing:
        print(f"  {line}")
    if "--mypy" in sys.argv:
        run = subprocess.run([sys.executable, "-m", "mypy"], cwd=ROOT, capture_output=True,
                             text=True, check=False)
        lines = (run.stdout.strip() or run.stderr.strip()).splitlines()
        print(f"mypy (files of pyproject.toml): {lines[-1] if lines else '(no output)'}")


if __name__ == "__main__":
    main()
