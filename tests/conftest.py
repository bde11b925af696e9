"""Shared fixtures: a private equation cache, one quick study run for the study and browser
tests."""

from __future__ import annotations

import contextlib
import io
import os
from pathlib import Path

# One BLAS thread, set before NumPy loads OpenBLAS: the tests' matrices are small, and on a
# loaded 2-core machine OpenBLAS's threads wait on each other (a QR of the A-arm car's
# constraint Jacobian took 1-21 s instead of 0.13 s)
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import pytest  # noqa: E402


@pytest.fixture(scope="session", autouse=True)
def private_equation_cache(tmp_path_factory):
    """The tests' derived-equation cache lives in a temporary folder, never the user's."""
    folder = tmp_path_factory.mktemp("symeom-cache")
    saved = {k: os.environ.get(k) for k in ("SYMEOM_CACHE_DIR", "SYMEOM_CACHE")}
    os.environ["SYMEOM_CACHE_DIR"] = str(folder)
    os.environ.pop("SYMEOM_CACHE", None)
    yield folder
    for k, v in saved.items():
        if v is None:
            os.environ.pop(k, None)
        else:
            os.environ[k] = v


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


@pytest.fixture(scope="session")
def installed_reports(tmp_path_factory) -> dict:
    """``symeom report NAME --quick`` of every installed model, once (EoM's examples in
    the eom convention): ``name -> (ModelReport, folder)``."""
    import warnings

    from symeom import catalog
    from symeom.cli import build_parser
    from symeom.cli.commands import run_report

    root = tmp_path_factory.mktemp("reports")
    out = {}
    for name in catalog.model_names():
        folder = root / name.replace(".", "_")
        argv = ["report", name, "--out", str(folder), "--quick", "--no-progress"]
        if name.startswith("eom_examples."):
            argv += ["--convention", "eom"]
        with warnings.catch_warnings(), contextlib.redirect_stdout(io.StringIO()):
            warnings.simplefilter("ignore")
            out[name] = (run_report(build_parser().parse_args(argv)), folder)
    return out
