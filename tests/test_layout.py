"""The package layout keeps its design: stages import one way, files stay small.

Stages, lowest first (a module may import its own stage and any lower one)::

    errors, parameters  <-  items  <-  symbolic  <-  numeric  <-  analysis
        <-  catalog, cache  <-  studies  <-  cli, __main__

The top-level ``symeom/__init__.py`` wires the stages together and is exempt.
Model files (``symeom.models``) sit above everything: they use the public API,
and no stage below the catalog may import them.
"""

from __future__ import annotations

import ast
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PKG = ROOT / "symeom"

LAYERS = {
    "symeom.errors": 0, "symeom.parameters": 0, "symeom.model_contract": 0,
    "symeom.state_space": 0,
    "symeom.items": 1,
    "symeom.symbolic": 2,
    "symeom.numeric": 3,
    "symeom.analysis": 4,
    "symeom.catalog": 5, "symeom.cache": 5, "symeom.user_code": 5,
    "symeom.studies": 6,
    "symeom.cli": 7, "symeom.__main__": 7,
    "symeom.models": 8,
}
MAX_LINES = 500


def _module_name(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    if parts and parts[0] == "models":  # installed as symeom.models
        parts = ["symeom"] + parts
    return ".".join(parts)


def _layer(module: str) -> int | None:
    best = None
    for prefix, rank in LAYERS.items():
        if module == prefix or module.startswith(prefix + "."):
            if best is None or len(prefix) > len(best[0]):
                best = (prefix, rank)
    return None if best is None else best[1]


def _imports(path: Path) -> list[tuple[int, str]]:
    """(line, absolute module) of every import in the file, nested ones included."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            subs = [f"{mod}.{a.name}" for a in node.names
                    if mod == "symeom" and _layer(f"{mod}.{a.name}") is not None]
            # "from .. import catalog" imports the submodule symeom.catalog only
            out += [(node.lineno, m) for m in subs] if len(subs) == len(node.names) else \
                [(node.lineno, mod)]
    return out


def _library_files():
    return sorted(p for p in PKG.rglob("*.py") if p != PKG / "__init__.py")


@pytest.mark.parametrize("path", _library_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_imports_run_one_way(path):
    here = _layer(_module_name(path))
    assert here is not None, f"{path} belongs to no stage: add it to LAYERS"
    bad = []
    for line, mod in _imports(path):
        if mod == "symeom":
            bad.append((line, mod, "the top-level package (import the stage instead)"))
            continue
        if not mod.startswith("symeom."):
            continue
        there = _layer(mod)
        if there is not None and there > here:
            bad.append((line, mod, f"stage {there} above this file's stage {here}"))
    assert not bad, f"{path.relative_to(ROOT)} imports upward: {bad}"


def test_the_rule_catches_an_upward_import(tmp_path, monkeypatch):
    """The checker itself: a symbolic module importing the command line is caught."""
    fake = PKG / "symbolic" / "_layout_probe.py"
    fake.write_text("from ..cli import main\n")
    try:
        with pytest.raises(AssertionError, match="imports upward"):
            test_imports_run_one_way(fake)
    finally:
        fake.unlink()


def test_no_file_is_too_long():
    long = {str(p.relative_to(ROOT)): n for p in PKG.rglob("*.py")
            if (n := len(p.read_text().splitlines())) > MAX_LINES}
    assert not long, f"split these by concern (over {MAX_LINES} lines): {long}"


def test_items_own_their_contributions():
    """Every item class is an Item with its own contributions; the symbolic stage knows no
    item type: it imports the public extension API (``items.api``) and the geometry only."""
    import symeom.items as items

    classes = [getattr(items, n) for n in items.__all__ if isinstance(getattr(items, n), type)]
    item_classes = [c for c in classes if issubclass(c, items.Item) and c is not items.Item]
    assert len(item_classes) == 13, item_classes
    for cls in item_classes:
        assert "contributions" not in getattr(cls, "__abstractmethods__", ()), cls.__name__
    for path in (PKG / "symbolic").glob("*.py"):
        for _, mod in _imports(path):
            assert not (mod.startswith("symeom.items.") and mod.rpartition(".")[2] not in
                        ("api", "_geometry")), f"{path.name} imports item module {mod}"


def test_items_have_no_hand_written_init():
    """Item fields are declared (``items.fields``): no item dataclass writes its own
    ``__init__``; ``Item.__post_init__`` runs the declared converters."""
    for path in (PKG / "items").glob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ClassDef) and any(
                    "dataclass" in ast.unparse(d) for d in node.decorator_list):
                names = {f.name for f in node.body if isinstance(f, ast.FunctionDef)}
                assert "__init__" not in names, f"{path.name}: {node.name} writes __init__"


def _import_graph() -> dict[str, set[str]]:
    """Module -> the symeom modules it imports (nested imports included), a submodule
    named in ``from package import name`` counted as that submodule."""
    files = {_module_name(p): p for p in PKG.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for name, path in files.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        edges = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                edges |= {a.name for a in node.names if a.name in files}
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")
                    base = base[: len(base) - node.level + 1]
                    mod = ".".join(base + ([node.module] if node.module else []))
                else:
                    mod = node.module or ""
                for a in node.names:
                    sub = f"{mod}.{a.name}"
                    if sub in files:
                        edges.add(sub)
                    elif mod in files:
                        edges.add(mod)
        graph[name] = edges - {name}
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_cycles():
    """No two modules import each other, directly or through others (lazy imports inside
    functions included).  A package's ``__init__`` re-exporting its modules is no cycle as
    long as those modules do not import the package back."""
    assert _cycles(_import_graph()) == []


def test_the_cycle_check_catches_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_package_list_matches_the_folders():
    conf = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    listed = set(conf["packages"])
    mapping = conf["package-dir"]
    found = {_module_name(p.parent) for p in PKG.rglob("__init__.py")}
    found |= {_module_name(p.parent)
              for p in (ROOT / mapping["symeom.models"]).rglob("__init__.py")}
    assert listed == found


def test_no_top_level_models_package_is_imported():
    offenders = []
    for path in list(ROOT.glob("tests/*.py")) + list(ROOT.glob("benchmarks/*.py")) + \
            list(PKG.rglob("*.py")) + list((ROOT / "models").rglob("*.py")):
        for line, mod in _imports(path):
            if mod == "models" or mod.startswith("models."):
                offenders.append(f"{path.relative_to(ROOT)}:{line}")
    assert not offenders


def test_installed_models_come_from_the_package():
    import symeom.models

    assert Path(symeom.models.__file__).resolve().parent == (ROOT / "models").resolve()


def test_normal_install_puts_models_under_symeom(tmp_path):
    """``pip install .`` (not editable) installs symeom.models and no top-level models."""
    target = tmp_path / "site"
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
         "--target", str(target), str(ROOT)],
        capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert (target / "symeom" / "models" / "half_car_wings.py").is_file()
    assert not (target / "models").exists()
    check = subprocess.run(
        [sys.executable, "-c",
         "import symeom.models.quarter_car as q, symeom; "
         "from symeom.models.quarter_car import quarter_car; "
         "print(q.__file__); print(len(symeom.derive(quarter_car()).coordinates))"],
        capture_output=True, text=True, timeout=120, cwd=tmp_path,
        env={"PYTHONPATH": str(target), "PATH": ""})
    assert check.returncode == 0, check.stderr
    first, second = check.stdout.split()
    assert Path(first).resolve().is_relative_to(target.resolve())
    assert second == "2"


def test_the_package_ships_its_types():
    """PEP 561: ``symeom/py.typed`` exists and is package data, so that a type checker
    run on a user's code reads symeom's annotations (mypy checks them in CI)."""
    conf = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]
    assert (ROOT / "symeom" / "py.typed").is_file()
    assert "py.typed" in conf["setuptools"]["package-data"]["symeom"]
    checked = set(conf["mypy"]["files"])
    assert {"symeom/analysis", "symeom/cli", "symeom/studies", "symeom/catalog.py",
            "symeom/cache.py"} <= checked
