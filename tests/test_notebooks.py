"""Every notebook in notebooks/ runs without error (nbclient, the venv's python3 kernel),
and shows each figure once."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")
pytest.importorskip("ipykernel")

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
#: figures each notebook draws: 02 one plt.subplots; 03 draw_schematic,
#: plot_sensitivity_maps, plot_frequency_responses
FIGURES = {"01-closed-form-half-car.ipynb": 0, "02-shimmy-and-fin.ipynb": 1,
           "03-wing-study.ipynb": 3}
WIDGET = "application/vnd.jupyter.widget-view+json"


def test_notebooks_found():
    assert len(NOTEBOOKS) >= 3
    assert {p.name for p in NOTEBOOKS} >= set(FIGURES)


@pytest.fixture(scope="module", params=NOTEBOOKS, ids=lambda p: p.name)
def executed(request):
    path = request.param
    nb = nbformat.read(path, as_version=4)
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"), \
        "commit notebooks without outputs"
    client = nbclient.NotebookClient(nb, timeout=180, kernel_name="python3",
                                     resources={"metadata": {"path": str(ROOT)}})
    client.execute()
    return path, nb


def _outputs(nb):
    for cell in nb.cells:
        if cell.cell_type == "code":
            yield cell, cell.get("outputs", [])


def test_notebook_runs(executed):
    _, nb = executed
    errors = [o for _, outs in _outputs(nb) for o in outs if o.get("output_type") == "error"]
    assert not errors


def test_each_figure_is_shown_once(executed):
    path, nb = executed
    per_cell = [sum("image/png" in o.get("data", {}) for o in outs) for _, outs in _outputs(nb)]
    assert max(per_cell, default=0) <= 1, per_cell
    assert sum(per_cell) == FIGURES[path.name], per_cell
    texts = [o["data"].get("text/plain", "") for _, outs in _outputs(nb) for o in outs
             if "data" in o and "image/png" not in o["data"]]
    assert not [t for t in texts if "<Figure size" in t]     # a figure shown as text only


def test_sliders_where_ipywidgets_is_installed(executed):
    path, nb = executed
    if path.name != "03-wing-study.ipynb":
        pytest.skip("no sliders in this notebook")
    outs = [o for _, o_ in _outputs(nb) for o in o_]
    widgets = [o for o in outs if WIDGET in o.get("data", {})]
    if importlib.util.find_spec("ipywidgets") is None:
        assert not widgets
    else:
        assert widgets, "ipywidgets is installed but no slider was shown"
        text = "".join(o.get("text", "") for o in outs)
        assert "ipywidgets not installed" not in text
