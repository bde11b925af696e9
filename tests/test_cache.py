"""The disk cache of derived equations: hits, invalidation, and broken entries."""

from __future__ import annotations

import pickle
import shutil
import time

import numpy as np
import pytest
import sympy as sp

from symeom import Body, RigidPoint, Spring, System, cache, catalog
from symeom.cache import EquationCache, system_fingerprint

MATRICES = ("M", "C", "K", "F", "G", "R", "S", "Cq", "Cv", "Ca", "D")


def same(a, b) -> bool:
    return all(getattr(a, n) == getattr(b, n) for n in MATRICES) and \
        a.coordinates == b.coordinates and a.parameters == b.parameters


@pytest.fixture
def store(tmp_path):
    return EquationCache(tmp_path / "cache", enabled=True)


@pytest.fixture
def no_derive(monkeypatch):
    """After this, any real derivation fails the test."""
    def boom(*a, **k):
        raise AssertionError("derived although the cache holds the equations")

    def arm():
        monkeypatch.setattr(cache, "derive", boom)
    return arm


def block(mass=1, k=4, name="block") -> System:
    s = System(name)
    b = s.add(Body("block", mass=mass, location=(0, 0, 1)))
    s.add(RigidPoint("slider", (b, "ground"), (0, 0, 1), forces=2, moments=3, axis=(0, 0, 1)))
    s.add(Spring("spring", (b, "ground"), ((0, 0, 1), (0, 0, 0)), stiffness=k))
    return s


def test_second_derivation_is_a_hit_and_equal(store, no_derive):
    fn = catalog.load_model("half_car")
    first = store.derive(fn(symbolic=("u", "kf")), source=fn)
    assert store.last == "miss" and store.misses == 1
    no_derive()
    second = store.derive(fn(symbolic=("u", "kf")), source=fn)
    assert store.last == "hit" and store.hits == 1
    assert same(first, second)
    assert second.system is not None
    # the compiled models agree too (thesis Table B.1 body modes come from the same matrices)
    np.testing.assert_allclose(first.compile().eigenvalues(u=50.0, kf=35e3),
                               second.compile().eigenvalues(u=50.0, kf=35e3), rtol=0, atol=0)


@pytest.mark.parametrize("change", ["symbols", "value", "convention", "assumptions", "name"])
def test_anything_that_changes_the_equations_changes_the_key(store, change):
    m = sp.Symbol("m", real=True)
    base, conv = block(mass=m), "consistent"
    other, conv2 = {
        "symbols": (block(mass=sp.Symbol("M", real=True)), conv),
        "value": (block(mass=m, k=5), conv),
        "convention": (block(mass=m), "eom"),
        "assumptions": (block(mass=sp.Symbol("m", positive=True)), conv),
        "name": (block(mass=m, name="other"), conv),
    }[change]
    assert store.key(base, conv) != store.key(other, conv2)
    assert store.key(base, conv) == store.key(block(mass=m), conv)   # and only that


def test_model_source_change_invalidates(tmp_path, store):
    src = tmp_path / "mymodel.py"
    text = ("from symeom import Body, RigidPoint, Spring, System\n"
            "def mymodel(symbolic=()):\n"
            "    s = System('mymodel')\n"
            "    b = s.add(Body('block', mass=2, location=(0, 0, 1)))\n"
            "    s.add(RigidPoint('slider', (b, 'ground'), (0, 0, 1), forces=2, moments=3,\n"
            "                     axis=(0, 0, 1)))\n"
            "    s.add(Spring('spring', (b, 'ground'), ((0, 0, 1), (0, 0, 0)), stiffness=8))\n"
            "    return s\n")
    src.write_text(text)
    a = catalog.load_equations(str(src), cache=store)
    assert store.last == "miss"
    catalog.load_equations(str(src), cache=store)
    assert store.last == "hit"
    src.write_text(text + "# edited\n")
    b = catalog.load_equations(str(src), cache=store)
    assert store.last == "miss" and same(a, b)
    assert b.K == sp.Matrix([[8]]) and b.M == sp.Matrix([[2]])


def test_symeom_version_and_core_source_are_in_the_key(store, monkeypatch):
    import sys

    s = block()
    before = store.key(s)
    cache.core_hash.cache_clear()
    monkeypatch.setattr(sys.modules["symeom"], "__version__", "0.0.0-test")
    try:
        assert store.key(s) != before
    finally:
        monkeypatch.undo()
        cache.core_hash.cache_clear()
    assert store.key(s) == before


@pytest.mark.parametrize("damage", ["garbage", "truncated", "wrong key", "wrong type",
                                    "old format"])
def test_a_broken_entry_is_derived_again(store, damage):
    s = block(k=6)
    good = store.derive(s)
    path = store.path(store.key(s))
    raw = path.read_bytes()
    entry = pickle.loads(raw)
    path.write_bytes({
        "garbage": b"not a pickle at all",
        "truncated": raw[: len(raw) // 2],
        "wrong key": pickle.dumps({**entry, "key": "0" * 64}),
        "wrong type": pickle.dumps({**entry, "equations": "K = 6"}),
        "old format": pickle.dumps({**entry, "format": -1}),
    }[damage])
    again = store.derive(block(k=6))
    assert store.last == "miss" and same(good, again)
    assert again.K == sp.Matrix([[6]])
    assert pickle.loads(path.read_bytes())["key"] == store.key(s)   # rewritten, valid


def test_stale_entries_are_never_found(store):
    store.derive(block(k=6))
    assert store.get(store.key(block(k=7))) is None


def test_unwritable_folder_still_derives(tmp_path):
    f = tmp_path / "file"
    f.write_text("")
    broken = EquationCache(f / "sub", enabled=True)
    eqs = broken.derive(block(k=3))
    assert broken.last == "miss" and eqs.K == sp.Matrix([[3]])


def test_switched_off_by_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("SYMEOM_CACHE", "0")
    store = EquationCache(tmp_path)
    store.derive(block())
    assert store.last == "off" and not any(tmp_path.iterdir())


def test_cache_folder_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("SYMEOM_CACHE_DIR", str(tmp_path / "x"))
    assert cache.cache_folder() == tmp_path / "x"
    monkeypatch.delenv("SYMEOM_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    if cache.sys.platform.startswith("linux"):
        assert cache.cache_folder() == tmp_path / "xdg" / "symeom"


def test_fingerprint_is_exact_for_floats():
    a, b = block(mass=1.0), block(mass=1.0 + 2**-40)
    assert system_fingerprint(a) != system_fingerprint(b)


def test_study_models_second_derivation_from_the_cache(tmp_path, monkeypatch):
    """The study's models: the second derive_models reads every model from disk."""
    from symeom.studies.half_car_wings import derive_models

    monkeypatch.setenv("SYMEOM_CACHE_DIR", str(tmp_path / "study-cache"))
    t0 = time.perf_counter()
    cold = derive_models(conventions=("consistent",))
    t1 = time.perf_counter()
    warm = derive_models(conventions=("consistent",))
    t2 = time.perf_counter()
    assert not any(cold.cached.values()) and all(warm.cached.values())
    for key in cold.equations:
        assert same(cold.equations[key], warm.equations[key])
    p = dict(u=50.0, hoff=0.1, voff_f=0.0, voff_r=0.005)
    np.testing.assert_array_equal(cold.wings["consistent"].eigenvalues(**p),
                                  warm.wings["consistent"].eigenvalues(**p))
    # loading is far cheaper than deriving (compiling is the same work both times)
    assert (t2 - t1) < (t1 - t0)
    shutil.rmtree(tmp_path / "study-cache")


def test_entries_hold_the_equations_without_the_system(store):
    store.derive(block())
    files = list(store.folder.glob("*/*.pickle"))
    assert len(files) == 1
    entry = pickle.loads(files[0].read_bytes())
    assert entry["equations"].system is None and entry["equations"].K == sp.Matrix([[4]])
