"""Every model in models/ has its generated module committed in codegen/, fresh and right.

The committed file must equal a fresh generation byte for byte, and its
numbers must equal the compiled model and a direct SymPy evaluation (1e-12).
Regenerate with ``symeom codegen --all`` after changing a model or
the generator.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from symeom.catalog import CODEGEN_MODELS, derive_for_codegen
from symeom.numeric import module_source

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module", params=CODEGEN_MODELS)
def generated(request):
    name = request.param
    eqs = derive_for_codegen(name)
    path = ROOT / "codegen" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"codegen_{name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return name, eqs, path, module


def test_committed_module_is_fresh(generated):
    name, eqs, path, _ = generated
    assert path.read_text() == module_source(eqs, speed=eqs.speed), (
        f"codegen/{name}.py is stale: run symeom codegen --all")


def test_committed_module_matches_compiled_and_sympy(generated):
    name, eqs, _, module = generated
    num = eqs.compile()
    mats = module.matrices()
    ref = num.matrices()
    defaults = {p.symbol: p.default for p in eqs.parameters}
    for key, m in eqs.matrices().items():
        direct = np.array(m.xreplace(defaults).evalf(30), dtype=float).reshape(m.shape)
        got = np.asarray(getattr(mats, key))
        scale = max(1.0, np.abs(direct).max(initial=0.0))
        assert np.allclose(got, direct, rtol=1e-12, atol=1e-12 * scale), (name, key)
        assert np.allclose(got, np.asarray(getattr(ref, key)), rtol=1e-12,
                           atol=1e-12 * scale), (name, key)
    assert [p[0] for p in module.PARAMETERS] == [p.name for p in num.parameters]
    assert list(module.STATES) == num.states
