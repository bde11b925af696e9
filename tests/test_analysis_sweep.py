"""Eigenvalue sweeps: values against direct eigvals, mode tracking through a crossing,
2-D grids, plots, and a dask.distributed run identical to the in-memory sweep.

Tracking check: in the symmetric toy half car the bounce roots do not depend on the axle
distance ``a = b`` while the pitch roots do (pitch stiffness ``2 a^2 k``); the pitch
frequency crosses the bounce frequency at ``a = sqrt(I/m)``.  A correctly tracked column
must therefore stay exactly constant (the bounce root) through the crossing.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from symeom.analysis import sweep, track_eigenvalues
from symeom.analysis._testing import FakeBouncePitch, FakeOscillator


def sorted_eigs(e: np.ndarray) -> np.ndarray:
    return np.sort_complex(np.round(e, 10))


def test_values_match_direct_eigvals():
    fake = FakeOscillator()
    cs = np.linspace(0.1, 10.0, 60)  # through critical damping c = 4
    res = sweep(fake, progress=False, c=cs, k=4.0)
    assert res.eigenvalues.shape == (60, 2)
    assert res.names == ["c"] and res.fixed == {"k": 4.0}
    for i, c in enumerate(cs):
        direct = np.linalg.eigvals(fake.state_space(c=c, k=4.0)[0])
        np.testing.assert_allclose(sorted_eigs(res.eigenvalues[i]), sorted_eigs(direct), atol=1e-9)
    # continuity: no jumps larger than the grid step would allow
    steps = np.abs(np.diff(res.eigenvalues, axis=0))
    assert np.max(steps) < 1.0


def test_tracking_through_frequency_crossing():
    fake = FakeBouncePitch()  # I/m = 1.5 -> crossing at a = 1.2247
    a = np.linspace(0.8, 1.6, 41)
    res = sweep(fake, progress=False, a=a, b=1.0)  # asymmetric: just runs, right shape
    assert res.eigenvalues.shape == (41, 4)

    class Sym(FakeBouncePitch):  # b = a: symmetric car for every a
        def state_space(self, **p):
            p["b"] = p.get("a", 1.25)
            return super().state_space(**p)

    res = sweep(Sym(), progress=False, a=a, chunk_size=7)
    e = res.eigenvalues
    bounce = np.roots([1000.0, 2 * 1.5e3, 2 * 2.0e4])  # m s^2 + (cf + cr) s + kf + kr
    const_cols = [j for j in range(4) if np.ptp(np.abs(e[:, j])) < 1e-9]
    assert len(const_cols) == 2  # both bounce roots tracked as constant columns
    np.testing.assert_allclose(
        np.sort_complex(e[0, const_cols]), np.sort_complex(bounce), rtol=1e-10
    )
    # untracked (sorted by |s|) columns would swap at the crossing
    untracked = sweep(Sym(), progress=False, track=False, a=a).eigenvalues
    sorted_cols = np.take_along_axis(untracked, np.argsort(-np.abs(untracked), axis=1), 1)
    assert not any(np.ptp(np.abs(sorted_cols[:, j])) < 1e-9 for j in range(4))


def test_grid_2d_and_properties():
    fake = FakeOscillator()
    cs, ks = np.linspace(0.1, 1.0, 5), np.linspace(1.0, 9.0, 4)
    res = sweep(fake, progress=False, c=cs, k=ks)
    assert res.shape == (5, 4)
    g = res.grid
    assert g["c"].shape == (5, 4) and g["k"][0, 3] == 9.0
    np.testing.assert_allclose(res.omega_n_hz[..., 0], np.sqrt(g["k"]) / (2 * np.pi))
    np.testing.assert_allclose(res.zeta[..., 0], g["c"] / (2 * np.sqrt(g["k"])))


def test_track_eigenvalues_permutation_invariant():
    rng = np.random.default_rng(1)
    u = np.linspace(0, 1, 30)
    base = np.stack([-1 + 3j * u, -1 - 3j * u + 0j, -0.5 - u, -3 + 2j * (1 - u)], axis=-1)
    scrambled = np.array([row[rng.permutation(4)] for row in base])
    tracked = track_eigenvalues(scrambled)
    for j in range(4):
        assert np.max(np.abs(np.diff(tracked[:, j]))) < 0.2


def test_progress_and_plots(capsys):
    # progress=True works with or without tqdm installed
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    res = sweep(FakeOscillator(), progress=True, c=np.linspace(0.1, 1, 10), chunk_size=3)
    assert res.eigenvalues.shape == (10, 2)
    for meth in (res.plot_root_locus, res.plot_real_imag, res.plot_frequency_damping):
        fig, ax, lines = meth()
        assert len(lines) >= 2
        plt.close(fig)


@pytest.mark.parametrize("processes", [False, True], ids=["threads", "processes"])
def test_dask_distributed_matches_in_memory(processes):
    da = pytest.importorskip("dask.array")
    distributed = pytest.importorskip("distributed")
    fake = FakeBouncePitch()
    a = np.linspace(0.8, 1.6, 24)
    k = np.linspace(1.5e4, 3.0e4, 6)
    ref = sweep(fake, progress=False, a=a, kf=k)
    kw = {}
    if processes:  # worker processes must be able to import symeom
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        kw["env"] = {"PYTHONPATH": os.pathsep.join([root, os.environ.get("PYTHONPATH", "")])}
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=processes, dashboard_address=None, **kw
    ) as cluster:
        with distributed.Client(cluster) as client:
            assert len(client.scheduler_info()["workers"]) == 2
            res = sweep(fake, progress=False, a=da.from_array(a, chunks=6), kf=k)
    np.testing.assert_array_equal(res.axes["a"], ref.axes["a"])
    np.testing.assert_array_equal(res.eigenvalues, ref.eigenvalues)
