"""Notebook 09 runs quick (papermill) and the qualitative statements of its prose hold for the numbers it computes
(so that a change of the preset that makes the prose wrong fails here)."""

import json

import numpy as np
import pytest

pytest.importorskip("papermill")

from notebook_runs import NOTEBOOKS, errors, execute  # noqa: E402

NB = next(n for n in NOTEBOOKS if n.stem.startswith("09_"))


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    d = tmp_path_factory.mktemp("nb09")
    ex = execute(NB, d)
    assert errors(ex) == []
    assert any("parameters" in c.get("metadata", {}).get("tags", []) for c in ex["cells"])
    return json.loads((d / "beyond.json").read_text())


@pytest.mark.notebook
def test_sensitivity_statements(data):
    s = data["sensitivity"]
    S, T = np.array(s["first_order"]), np.array(s["total"])
    assert np.all(T >= S - 1e-9) and abs(S.sum()) <= 1 + 1e-9                # indices of a variance decomposition
    # "AMB 3, on the outer shaft far from disc 1's mode, hardly matters": least variance and least strain energy
    assert np.argmin(T) == 2 and T[2] < 0.01 and np.argmin(s["energy_shares"]) == 2
    # The sampling check runs on the full model over its own speed range; compare with the surrogate's indices
    # over that range. Jansen's estimators have a standard error of order 1/sqrt(n) (n = 64 in the quick run:
    # 0.125), so the tolerance is 1.5/sqrt(n): a smoke test of the estimator, not a validation of the indices
    # (tests/test_sensitivity.py checks those against closed forms and against n = 512).
    tol = 1.5 / np.sqrt(s["n_jansen"])
    np.testing.assert_allclose(s["jansen_total"], s["check_total"], atol=tol)
    np.testing.assert_allclose(s["jansen_first_order"], s["check_first_order"], atol=tol)


@pytest.mark.notebook
def test_distribution_statements(data):
    d = data["distributions"]
    lo, hi = d["interval"]
    for kind in ("uniform", "truncnorm"):
        q = d[kind]["quantiles_change"]
        assert lo <= q[0] < 0 < q[2] <= hi                                   # the interval is the envelope
    tn, un = d["truncnorm"]["quantiles_change"], d["uniform"]["quantiles_change"]
    assert tn[2] - tn[0] < un[2] - un[0] < hi - lo


@pytest.mark.notebook
def test_model_form_loosening_and_stability_statements(data):
    t = data["timoshenko"]
    assert np.all(np.array(t["frequencies_t"]) < np.array(t["frequencies_eb"]))  # "shear lowers every frequency"
    lo = data["loosening"]
    assert all(lo[k]["band_share"] < 0.25 for k in ("amb1", "amb2", "amb3"))  # "only a small part of the band"
    assert lo["amb3"]["opens_low"] < 1500.0 < lo["amb3"]["opens"]            # opens inside the run-up at the low end
    st = data["stability"]
    assert st["preset"]["lowest_log_decrement"] > 0 and st["preset"]["kp_over_limit"] > 1
    lowest = np.array([[np.nan if x is None else x for x in row] for row in st["lowest"]])
    assert np.all(lowest[np.isfinite(lowest)] > 0)                           # "stable everywhere" on the map
    assert all(q > 0 for q in st["q_threshold"].values())
