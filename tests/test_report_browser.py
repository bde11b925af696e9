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
