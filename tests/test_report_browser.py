"""The study report as a reader sees it: rendered by headless Chromium."""

from __future__ import annotations

import base64
import re
import shutil
import subprocess
import tempfile

import numpy as np
import pytest

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="chromium not installed (Debian: apt-get install -y chromium)")


def chromium(*args: str) -> None:
    with tempfile.TemporaryDirectory() as profile:
        subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
                        "--disable-background-networking", "--disable-component-update",
                        "--disable-sync", "--no-first-run", f"--user-data-dir={profile}",
                        *args], check=True, capture_output=True, timeout=120)


@pytest.fixture(scope="module")
def rendered(quick_study):
    out = quick_study["out"]
    url = quick_study["report"].resolve().as_uri()
    shot, pdf = out / "screenshot.png", out / "report.pdf"
    chromium(f"--screenshot={shot}", "--window-size=1280,4000", url)
    chromium(f"--print-to-pdf={pdf}", "--no-pdf-header-footer", url)
    return {"png": shot, "pdf": pdf, "html": quick_study["html"]}


def test_screenshot_is_not_blank(rendered):
    from matplotlib.image import imread

    img = imread(rendered["png"])
    assert img.shape[:2] == (4000, 1280)
    rgb = img[..., :3]
    assert rgb.std() > 0.05                      # varied pixels, not one colour
    assert (rgb.mean(axis=2) < 0.5).mean() > 0.01  # some dark text/lines
    # the lower part (figures) is drawn too
    assert rgb[2000:].std() > 0.05


def test_pdf_written(rendered):
    data = rendered["pdf"].read_bytes()
    assert data[:5] == b"%PDF-"
    assert len(data) > 200_000                   # figures included
    assert len(re.findall(rb"/Type\s*/Page[^s]", data)) >= 5


def test_equations_are_mathml_not_tex(rendered):
    page = rendered["html"]
    assert len(re.findall(r"<math\b", page)) >= 6
    assert "$$" not in page and "\\frac" not in page and "\\begin" not in page


def test_every_figure_loaded(rendered):
    srcs = re.findall(r"<img\b[^>]*\bsrc='([^']*)'", rendered["html"])
    assert srcs
    for src in srcs:
        assert src.startswith("data:image/png;base64,"), src[:40]
        raw = base64.b64decode(src.split(",", 1)[1], validate=True)
        assert raw[:8] == b"\x89PNG\r\n\x1a\n"
    assert np.all([len(s) > 10_000 for s in srcs])


# ----------------------------------------------------------------------------- the math font
FONT_PROBE = """<script>
document.fonts.ready.then(() => {
  const faces = [];
  document.fonts.forEach(f => faces.push(f.family.replace(/["']/g, "") + ":" + f.status));
  const out = document.createElement("pre");
  out.id = "fontcheck";
  out.textContent = JSON.stringify({faces: faces,
    math: getComputedStyle(document.querySelector("math")).fontFamily});
  document.body.appendChild(out);
});
</script>"""


def _matrix_page(html: str, keep_font: bool = True) -> str:
    """The report's style and its first equation (M) alone on a page, at 24 px."""
    style = re.search(r"<style>.*?</style>", html, re.S).group(0)
    if not keep_font:
        style = re.sub(r"@font-face \{.*?\}\n", "", style, flags=re.S)
        style = style.replace("math { font-family: 'STIX Two Math', math; }", "")
    eq = re.search(r"<div class='math'>.*?</div>", html, re.S).group(0)
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'>{style}</head>"
            f"<body style='margin:20px; max-width:none'><div style='font-size:24px'>{eq}"
            "</div></body></html>")


def _bracket_ratio(png) -> float:
    """Longest unbroken vertical dark stroke over the height of the whole equation.

    A bracket stretched over the four rows of M is one stroke as tall as the matrix
    (ratio ~1); an unstretched '[' is one text line high (ratio ~1/4 or less).
    """
    from matplotlib.image import imread

    dark = imread(png)[..., :3].mean(axis=2) < 0.6
    rows = np.nonzero(dark.any(axis=1))[0]
    height = rows[-1] - rows[0] + 1
    best = 0
    for col in dark.T:
        edges = np.diff(np.concatenate(([0], col.astype(np.int8), [0])))
        starts, ends = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]
        if starts.size:
            best = max(best, int((ends - starts).max()))
    return best / height


def _shot(tmp_path, name: str, page: str):
    src, png = tmp_path / f"{name}.html", tmp_path / f"{name}.png"
    src.write_text(page, encoding="utf-8")
    chromium(f"--screenshot={png}", "--window-size=1400,600", "--hide-scrollbars",
             "--force-device-scale-factor=1", src.resolve().as_uri())
    return png


def test_embedded_math_font_is_loaded_and_used(rendered, tmp_path):
    import json

    src = tmp_path / "probe.html"
    src.write_text(_matrix_page(rendered["html"]).replace("</body>", FONT_PROBE + "</body>"),
                   encoding="utf-8")
    with tempfile.TemporaryDirectory() as profile:
        dom = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
                              f"--user-data-dir={profile}", "--virtual-time-budget=10000",
                              "--dump-dom", src.resolve().as_uri()],
                             check=True, capture_output=True, text=True, timeout=120).stdout
    found = re.search(r'<pre id="fontcheck">([^<]*)</pre>', dom)
    assert found, dom[-500:]
    state = json.loads(html_unescape(found.group(1)))
    assert state["faces"] == ["STIX Two Math:loaded"]
    assert state["math"].startswith('"STIX Two Math"')


def test_matrix_brackets_stretch_to_the_matrix_height(rendered, tmp_path):
    """With the embedded font the brackets of M span its four rows.

    Without it (the same page, this machine's fonts only: Debian chromium with DejaVu,
    which has DejaVu Math TeX Gyre installed but not used for MathML) the measure was
    0.15 when this test was written: the unstretched '[' is one line high.
    """
    ratio = _bracket_ratio(_shot(tmp_path, "with", _matrix_page(rendered["html"])))
    assert ratio > 0.9, ratio


def html_unescape(text: str) -> str:
    import html

    return html.unescape(text)
