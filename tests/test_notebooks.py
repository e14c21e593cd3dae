"""Every notebook runs under papermill with its quick parameters and writes its figure data."""

import json
from pathlib import Path

import numpy as np
import pytest

papermill = pytest.importorskip("papermill")

NOTEBOOKS = sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("[0-9][0-9]_*.ipynb"))


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    """Run each notebook once per test session; return {stem: output_dir}."""
    out = {}

    def run(nb):
        if nb.stem not in out:
            d = tmp_path_factory.mktemp(nb.stem)
            papermill.execute_notebook(str(nb), str(d / nb.name), parameters={"quick": True, "output_dir": str(d)},
                                       kernel_name="python3", progress_bar=False, cwd=str(nb.parent))
            out[nb.stem] = d
        return out[nb.stem]

    return run


@pytest.mark.notebook
@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[n.stem for n in NOTEBOOKS])
def test_notebook_runs(nb, executed):
    d = executed(nb)
    assert (d / nb.name).exists()


@pytest.mark.notebook
def test_fig3_data(executed):
    nb = next(n for n in NOTEBOOKS if n.stem.startswith("01_"))
    data = json.loads((executed(nb) / "fig3.json").read_text())
    lit = np.array(data["literal pi/64, radial"])
    assert lit[-1] / lit[0] - 1 == pytest.approx(0.16, abs=0.01)  # +16 % over 0.005-0.02 mm
    con = np.array(data["contracted, radial"])
    assert con[-1] / con[0] - 1 == pytest.approx(-0.0022, abs=0.0003)


@pytest.mark.notebook
def test_fig4_data(executed):
    nb = next(n for n in NOTEBOOKS if n.stem.startswith("03_"))
    data = json.loads((executed(nb) / "fig4.json").read_text())
    lo = np.array(data["lower bound: shaft only"])
    con = np.array(data["δ = 0.015 mm, consistent (contracted)"])
    lit = np.array(data["δ = 0.015 mm, Eq. (13) as printed (π/64)"])
    assert np.abs(con / lo - 1).max() < 0.01  # consistent: within 1 % of the shaft-only bound
    assert np.abs(lit / lo - 1).max() > 0.2   # literal pi/64: far from it
