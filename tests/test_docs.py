"""The documentation site: its API reference, the notebook reprs, ``symeom docs``, and the
built gallery as a browser shows it.

The browser test reads ``docs/_build/html`` (``.ci/run`` builds it before pytest); where it
is absent it builds it (sphinx installed) or skips, and it skips where chromium is absent.
"""

from __future__ import annotations

import html
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import control
import numpy as np
import pytest
import sympy as sp

import symeom

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
BUILT = DOCS / "_build" / "html"


# ------------------------------------------------------------------------- API reference
def documented_names() -> list[str]:
    text = (DOCS / "api" / "index.md").read_text(encoding="utf-8")
    names = []
    for block in re.findall(r"\.\. autosummary::\n((?:   .*\n|\n)*)", text):
        names += [line.strip() for line in block.splitlines()
                  if line.strip() and not line.strip().startswith(":")]
    return names


def test_api_reference_lists_exactly_the_public_names():
    """Every name of ``symeom.__all__`` has an autosummary entry (so a page), once."""
    names = documented_names()
    assert len(names) == len(set(names)), "a name is listed twice"
    missing = sorted(set(symeom.__all__) - set(names))
    extra = sorted(set(names) - set(symeom.__all__))
    assert not missing, f"public names without an API page (add to docs/api/index.md): {missing}"
    assert not extra, f"docs/api/index.md lists names that are not public: {extra}"


def test_every_public_name_has_a_built_page():
    if not (BUILT / "api" / "index.html").exists():
        pytest.skip("docs not built (sphinx-build -W -b html docs docs/_build/html)")
    pages = {p.stem for p in (BUILT / "api" / "generated").glob("*.html")}
    assert {f"symeom.{n}" for n in symeom.__all__} <= pages


# ---------------------------------------------------------------------- notebook reprs
def test_equations_show_themselves_in_latex():
    """One mass on a spring and a damper: m z'' + c z' + k z = F u."""
    from symeom.models.smd import smd

    eqs = symeom.derive(smd(symbolic="all"))
    tex = eqs._repr_latex_()
    assert tex.startswith("$$") and tex.endswith("$$")
    for m in ("M", "C", "K", "F"):
        assert rf"\mathbf{{{m}}} = " in tex
    m, c, k = (sp.latex(sp.Symbol(n)) for n in ("m", "c", "k"))
    assert all(s in tex for s in (m, c, k))
    # the LaTeX the notebook shows converts to MathML (what the docs build does)
    from latex2mathml.converter import convert

    assert "<mi>k</mi>" in convert(tex.strip("$"))


def test_modal_table_shows_itself_as_html():
    """x'' + 0.4 x' + 4 x = u: s = -0.2 +/- j sqrt(3.96), omega_n = 2 rad/s, zeta = 0.1."""
    tab = symeom.modal_table(control.ss([[0, 1], [-4, -0.4]], [[0], [1]], [[1, 0]], [[0]]))
    page = tab._repr_html_()
    cells = [html.unescape(c) for c in re.findall(r"<td[^>]*>([^<]*)</td>", page)]
    assert page.count("<tr>") == 3                        # header + two roots
    assert cells[1] == "-0.2" and cells[2] in ("1.99", "1.990")
    assert f"{2 / (2 * np.pi):.4g}" in cells and "0.1" in cells
    assert "<th>zeta [-]</th>" in page


def test_frequency_response_shows_itself_as_html():
    """G = 1/(s^2 + 0.2 s + 1): the peak |G| = 1/(2 zeta sqrt(1 - zeta^2)) = 5.025 near
    omega = sqrt(1 - 2 zeta^2) = 0.9899 rad/s (zeta = 0.1)."""
    sys_ = control.ss([[0, 1], [-1, -0.2]], [[0], [1]], [[1, 0]], [[0]],
                      inputs=["force"], outputs=["x"])
    w = np.linspace(0.5, 1.5, 20001)
    fr = symeom.frequency_response(sys_, w)
    (y, u, peak, f_peak), = fr.peaks()
    assert (y, u) == ("x", "force")
    np.testing.assert_allclose(peak, 1 / (2 * 0.1 * np.sqrt(1 - 0.01)), rtol=1e-6)
    np.testing.assert_allclose(f_peak * 2 * np.pi, np.sqrt(1 - 2 * 0.01), rtol=1e-4)
    page = fr._repr_html_()
    assert "<td>x</td><td>force</td>" in page and f"{peak:.4g}" in page
    batch = symeom.frequency_response(sys_, w[:5])
    batch.response = np.stack([batch.response] * 3)
    assert "a batch of shape (3,)" in batch._repr_html_()
    with pytest.raises(ValueError, match="single response"):
        batch.peaks()


# ------------------------------------------------------------------------- symeom docs
def test_symeom_docs_says_how_to_install_the_extra(monkeypatch, capsys):
    import importlib.util

    from symeom.cli import main

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "sphinx" else real(name, *a))
    assert main(["docs"]) == 2
    err = capsys.readouterr().err
    assert "sphinx" in err and 'pip install -e ".[docs]"' in err


def test_symeom_docs_without_sources(tmp_path, capsys):
    from symeom.cli import main

    assert main(["docs", "--source", str(tmp_path)]) == 2
    assert "no documentation sources" in capsys.readouterr().err


# ----------------------------------------------------------------- the gallery in a browser
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def built() -> Path:
    if not (BUILT / "gallery" / "index.html").exists():
        pytest.importorskip("sphinx")
        subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b",
                        "html", str(DOCS), str(BUILT)], check=True, timeout=900)
    return BUILT


def test_gallery_has_a_page_per_installed_model(built):
    from symeom.catalog import model_names

    pages = {p.stem for p in (built / "gallery").glob("*.html")} - {"index"}
    assert pages == {n.replace(".", "-") for n in model_names()}


PROBE = """<!DOCTYPE html><html><head><meta charset='utf-8'></head><body>
<pre id='probe'>waiting</pre>
<script>
const pages = PAGES;
const results = {};
pages.forEach(name => {
  const frame = document.createElement('iframe');
  frame.style.width = '1000px'; frame.style.height = '800px';
  frame.onload = () => {
    // a frame's load event comes after its images have loaded (or failed), so the check
    // is synchronous, and the last frame's report lands before this page's own load
    // event, which waits for every frame: no timing is involved
    const doc = frame.contentDocument;
    const imgs = [...doc.images];
    results[name] = {images: imgs.length,
                     loaded: imgs.filter(i => i.complete && i.naturalWidth > 0).length,
                     math: doc.getElementsByTagName('math').length,
                     tex: doc.body.innerText.includes('$$') ||
                          doc.body.innerText.includes('\\begin{')};
    if (Object.keys(results).length === pages.length)
      document.getElementById('probe').textContent = JSON.stringify(results);
  };
  frame.src = name;
  document.body.appendChild(frame);
});
</script></body></html>"""


@pytest.mark.skipif(CHROMIUM is None, reason="chromium not installed (apt-get install chromium)")
def test_every_gallery_page_renders_with_its_figures(built):
    """Headless Chromium loads every gallery page from disk (no network) in one run: a
    probe page frames them all and reports, per page, the images that loaded and the
    MathML elements; every image a page holds must have loaded (complete, with a size), and
    no TeX may be left."""
    import json

    pages = sorted(p.name for p in (built / "gallery").glob("*.html"))
    assert len(pages) > 40
    probe = built / "gallery" / ".probe.html"
    probe.write_text(PROBE.replace("PAGES", json.dumps(pages)), encoding="utf-8")
    try:
        with tempfile.TemporaryDirectory() as profile:
            dom = subprocess.run(
                [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run", "--allow-file-access-from-files",
                 f"--user-data-dir={profile}", "--virtual-time-budget=60000", "--dump-dom",
                 probe.as_uri()], check=True, capture_output=True, text=True,
                timeout=300).stdout
    finally:
        probe.unlink()
    found = re.search(r"<pre id=\"probe\">(\{.*\})</pre>", dom, re.S)
    assert found, "the probe did not finish: " + dom[-500:]
    results = json.loads(html.unescape(found.group(1)))
    assert sorted(results) == pages
    failures = []
    for name, r in results.items():
        source = (built / "gallery" / name).read_text(encoding="utf-8")
        if r["images"] != source.count("<img ") or r["images"] < (name != "index.html"):
            failures.append(f"{name}: {r['images']} images shown")
        if r["loaded"] != r["images"]:
            failures.append(f"{name}: {r['loaded']} of {r['images']} images decoded")
        if r["tex"]:
            failures.append(f"{name}: TeX left unconverted")
        if "<math" in source and r["math"] == 0:
            failures.append(f"{name}: MathML not in the document")
    assert not failures, failures
    # the drawing, and the root locus / Bode figure of every model that has them
    with_figures = [n for n, r in results.items() if r["images"] >= 2]
    assert len(with_figures) >= 40
    assert sum(r["math"] > 0 for r in results.values()) >= 20


def test_model_report_shows_itself_as_html():
    """The bicycle_rider report over v: Meijaard (2007) weave 4.29238 m/s and capsize
    6.02426 m/s (eom_pkg's convention) are the crossings the summary lists."""
    from symeom.models.eom_examples.bicycle_rider import bicycle_rider

    rep = symeom.report(bicycle_rider(symbolic=("v",)), sweep={"v": np.linspace(3.0, 7.0, 9)},
                        convention="eom", quick=True)
    page = rep._repr_html_()
    speeds = [float(x) for x in re.findall(r"<li>v = ([0-9.]+):", page)]
    assert any(abs(x - 4.2924) < 1e-3 for x in speeds), page[:600]
    assert any(abs(x - 6.0243) < 1e-3 for x in speeds), page[:600]
    assert "<table class='symeom-modal'>" in page and "swept v from 3 to 7" in page
