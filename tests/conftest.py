"""Shared fixtures: one quick study run for the study and browser tests."""

from __future__ import annotations

import contextlib
import io
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def quick_study(tmp_path_factory) -> dict:
    """Run ``symeom study half-car-wings --quick`` once; its folder, report and output."""
    from symeom.cli import main

    out = tmp_path_factory.mktemp("study")
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        code = main(["study", "half-car-wings", "--out", str(out), "--quick"])
    report = Path(out) / "report.html"
    return {"out": Path(out), "report": report, "stdout": buf.getvalue(), "code": code,
            "html": report.read_text(encoding="utf-8") if report.exists() else ""}
