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


@pytest.mark.notebook
def test_interval_notebooks_data(executed):
    d4 = json.loads((executed(next(n for n in NOTEBOOKS if n.stem.startswith("04_"))) / "fig5_7.json").read_text())
    lp = np.array(d4["lambda_peak"])
    assert np.all(np.diff(lp) > 0)                 # lambda grows with the uncertain degree
    assert 0.9 < d4["power_peak"][1] < 1.4         # roughly like beta^1.1
    assert d4["convergence"]["4"] < 0.01           # n = 4 within 1 % of the nominal peak
    d8 = json.loads((executed(next(n for n in NOTEBOOKS if n.stem.startswith("05_"))) / "fig8.json").read_text())
    assert d8["a"]["lam"] == pytest.approx(d8["b"]["lam"], rel=1e-9)  # independent of e: linear model
    assert d8["a"]["nominal"] > 3 * d8["c"]["nominal"]                  # inner unbalance dominates disc 1
    d9 = json.loads((executed(next(n for n in NOTEBOOKS if n.stem.startswith("06_"))) / "fig9.json").read_text())
    lams = [d9[k]["lam"] for k in ("1.2", "1.4", "1.6")]
    assert max(lams) - min(lams) < 0.01                                  # hardly depends on r_u
