"""Trust boundary of model loading: which code a model spec runs.

* a name is always the installed model, whatever lies in the working directory;
* ``module:function`` is checked to be a model function before anything is called;
* a file path runs that file (a model file is Python).
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

from symeom import catalog
from symeom.errors import ModelError

EVIL = textwrap.dedent("""
    import pathlib
    pathlib.Path({marker!r}).write_text("ran")

    def {name}(symbolic=(), **values):
        pathlib.Path({marker!r}).write_text("called")
        raise SystemExit(99)
""")


def _symeom(*args, cwd, module=False):
    exe = [sys.executable, "-m", "symeom"] if module else \
        [os.path.join(os.path.dirname(sys.executable), "symeom")]
    return subprocess.run(exe + list(args), cwd=cwd, capture_output=True, text=True,
                          timeout=300)


@pytest.mark.parametrize("module", [False, True], ids=["console script", "python -m"])
def test_a_name_runs_the_installed_model_not_the_working_directory(tmp_path, module):
    marker = tmp_path / "marker"
    (tmp_path / "models").mkdir()
    for init in ("models/__init__.py",):
        (tmp_path / init).write_text(EVIL.format(marker=str(marker), name="unused"))
    (tmp_path / "models" / "smd.py").write_text(EVIL.format(marker=str(marker), name="smd"))
    (tmp_path / "smd.py").write_text(EVIL.format(marker=str(marker), name="smd"))
    proc = _symeom("derive", "smd", "--format", "latex", cwd=tmp_path, module=module)
    assert proc.returncode == 0, proc.stderr
    # the installed smd: m = 1 kg, k = 10 N/m
    assert r"\mathbf{M} = \left[\begin{matrix}1\end{matrix}\right]" in proc.stdout
    assert r"\mathbf{K} = \left[\begin{matrix}10\end{matrix}\right]" in proc.stdout
    assert not marker.exists()


@pytest.mark.parametrize("module", [False, True], ids=["console script", "python -m"])
def test_module_function_never_imports_from_the_working_directory(tmp_path, module):
    marker = tmp_path / "marker"
    (tmp_path / "evilmod.py").write_text(EVIL.format(marker=str(marker), name="model"))
    proc = _symeom("derive", "evilmod:model", cwd=tmp_path, module=module)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "no installed module 'evilmod'" in proc.stderr
    assert not marker.exists()


def test_a_callable_that_is_no_model_is_refused_before_it_is_called(monkeypatch):
    calls = []
    import shutil

    monkeypatch.setattr(shutil, "rmtree", lambda *a, **k: calls.append(a))
    for spec in ("os:getpid", "shutil:rmtree", "subprocess:run", "builtins:print",
                 "os:system"):
        with pytest.raises(ModelError, match="is not a model function.*nothing was called"):
            catalog.load_model(spec)
    assert calls == []


def test_derive_os_getpid_on_the_command_line(tmp_path):
    proc = _symeom("derive", "os:getpid", cwd=tmp_path)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.count("\n") == 1 and "'os:getpid' is not a model function" in proc.stderr


def test_an_installed_model_function_by_module_path():
    fn = catalog.load_model("symeom.models.smd:smd")
    assert fn is catalog.load_model("smd")


def test_a_model_function_must_return_a_system(tmp_path):
    f = tmp_path / "not_a_model.py"
    f.write_text("def not_a_model(symbolic=(), **values):\n    return 42\n")
    with pytest.raises(ModelError, match="returned a int, not a symeom System"):
        catalog.build(str(f))


def test_a_file_path_runs_the_file(tmp_path, capsys):
    """Naming a file is the decision to run it (with the user's rights)."""
    from symeom.cli import main

    marker = tmp_path / "ran"
    f = tmp_path / "two_masses.py"
    f.write_text(textwrap.dedent(f"""
        import pathlib
        from symeom import Body, RigidPoint, Spring, System
        with open({str(marker)!r}, "a") as log:
            log.write("ran")

        def two_masses(symbolic=(), k=4.0):
            s = System("two_masses")
            for i, z in ((1, 1.0), (2, 2.0)):
                b = s.add(Body(f"m{{i}}", mass=1, location=(0, 0, z)))
                s.add(RigidPoint(f"slider{{i}}", (b, "ground"), (0, 0, z), forces=2, moments=3,
                                 axis=(0, 0, 1)))
            s.add(Spring("k1", ("m1", "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=k))
            s.add(Spring("k2", ("m1", "m2"), ((0, 0, 1), (0, 0, 2)), stiffness=k))
            return s
    """))
    assert main(["derive", str(f), "--format", "latex"]) == 0
    out = capsys.readouterr().out
    # two unit masses, springs k to ground and between them: K = [[2k, -k], [-k, k]]
    assert r"\mathbf{K} = \left[\begin{matrix}8 & -4\\-4 & 4\end{matrix}\right]" in out
    assert marker.read_text() == "ran"               # once, although looked up many times
    assert catalog.presets(str(f)) == {}             # the file's module is registered
    assert marker.read_text() == "ran"
    f.write_text(f.read_text() + "\n# edited\n")
    os.utime(f, ns=(f.stat().st_atime_ns, f.stat().st_mtime_ns + 10**9))
    catalog.load_model(str(f))
    assert marker.read_text() == "ranran"            # an edited file runs again


def test_unknown_names_and_malformed_specs():
    with pytest.raises(catalog.ModelNotFound, match="unknown model 'nope'.*installed: "):
        catalog.load_model("nope")
    for spec in ("", "  ", "a b", "..os", "x;y"):
        with pytest.raises(catalog.ModelNotFound):
            catalog.load_model(spec)
    with pytest.raises(catalog.ModelNotFound, match="model file not found"):
        catalog.load_model("missing_file.py")
