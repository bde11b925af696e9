"""The symeom command line: output, and one-line errors with a non-zero exit."""

from __future__ import annotations

import pytest

from symeom.cli import main


def test_derive_prints_closed_form(capsys):
    assert main(["derive", "quarter_car", "--symbols", "all"]) == 0
    out = capsys.readouterr().out
    assert r"\mathbf{M} = \left[\begin{matrix}ms & 0\\0 & \mu\end{matrix}\right]" in out


def test_derive_latex(capsys):
    assert main(["derive", "smd", "--symbols", "m,c,k", "--format", "latex"]) == 0
    assert r"\mathbf{K} = \left[\begin{matrix}k\end{matrix}\right]" in capsys.readouterr().out


def test_eig_over_speeds_eom_convention(capsys):
    assert main(["eig", "half_car", "--param", "u=10:50:40", "--convention", "eom"]) == 0
    out = capsys.readouterr().out
    assert out.count("ModalTable") == 2
    assert "-12.24" in out and "81.17" in out  # thesis Table B.1 at 50 m/s


def test_codegen_writes_module(tmp_path, capsys):
    out = tmp_path / "qc.py"
    assert main(["codegen", "quarter_car", "--symbols", "all", "-o", str(out)]) == 0
    assert "def state_space" in out.read_text()


@pytest.mark.parametrize("argv, message", [
    (["eig", "no_such_model"], "unknown model 'no_such_model'"),
    (["eig", "half_car", "--param", "u"], "bad parameter 'u'"),
    (["eig", "half_car", "--param", "u=abc"], "bad parameter value in 'u=abc'"),
    (["eig", "half_car", "--param", "zz=1"], "unknown parameter(s) zz"),
    (["derive", "half_car", "--symbols", "nope"], "cannot make unknown parameter(s) symbolic"),
    (["study", "full-car", "--out", "x"], "unknown study 'full-car'"),
])
def test_errors_are_one_line(argv, message, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and "Traceback" not in err
