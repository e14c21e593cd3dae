"""The stored convergence study of the time marches (book/data/march_convergence.json, from
``benchmarks/march_convergence.py``) has what the benchmarks page reads, and its step counts are this code's:
recomputed from the marches' own grids (no march is run, so this is cheap).  A regression check of the stored
file, not a validation: the validation is the study itself, against a ten times finer step."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from msds.solvers.runup import ETD_BANDS_STEPS_PER_PERIOD, ETD_STEPS_PER_PERIOD, march_grid
from msds.uncertainty import RotorProblem, interval_points

STORED = Path(__file__).resolve().parent.parent / "book" / "data" / "march_convergence.json"


@pytest.fixture(scope="module")
def study():
    return json.loads(STORED.read_text())


def _steps(prob, method, spp=None):
    f = prob.factors(interval_points(prob.r))
    return march_grid(prob.reduced(), speed_start=0.0, alpha=500.0, t_end=3.0, factors=f, method=method,
                      steps_per_period=spp).n_steps


def test_fields_the_page_reads(study):
    assert study["schema"] == 1 and study["samples"] == 126 and study["degree"] == 0.9
    rows = study["rows"]
    for method, spp in (("etd", ETD_STEPS_PER_PERIOD), ("etd-bands", ETD_BANDS_STEPS_PER_PERIOD)):
        mine = [r for r in rows if r["method"] == method]
        assert len(mine) >= 3 and sum(r["default"] for r in mine) == 1
        assert next(r for r in mine if r["default"])["steps_per_period"] == spp
    ref = study["reference"]
    for r in rows:
        assert r["lambda_error"] == pytest.approx(r["lambda"] - ref["lambda"], abs=1e-15)
        assert all(math.isfinite(r[k]) and r[k] >= 0 for k in ("envelope_error", "peak_error", "seconds"))
    assert ref["steps"] >= 10 * next(r for r in rows if r["method"] == "etd" and r["default"])["steps"] - 1
    wide = {r["method"]: r["steps"] for r in study["wide_box"]["rows"]}
    assert set(wide) == {"etd", "etd-bands"} and study["wide_box"]["factor_range"][0] < 0.5


def test_stored_steps_are_this_code_s(study):
    prob = RotorProblem(response="runup", target="peak", degree=study["degree"])
    for r in study["rows"]:
        assert _steps(prob, r["method"], r["steps_per_period"]) == r["steps"], (r["method"], r["steps_per_period"])
    wide = RotorProblem(response="runup", target="peak", degree=study["degree"], variables="stiffness")
    f = wide.factors(interval_points(wide.r))
    assert study["wide_box"]["factor_range"] == pytest.approx([f.min(), f.max()], rel=1e-12)
    # The wide box's grids (seconds each) on this basis are those of the basis study's default-basis rows, which
    # tests/test_basis_static.py recomputes: the same counts here (the same reduction, N_MODES modes, no vectors).
    other = json.loads((STORED.parent / "basis_static.json").read_text())["wide_box"]
    assert other["factor_range"] == pytest.approx(study["wide_box"]["factor_range"], rel=1e-12)
    same = {r["method"]: r["steps"] for r in other["rows"] if (r["modes"], r["static"]) == (study["n_modes"], [])}
    assert wide.n_modes == study["n_modes"] and wide.static == ()
    assert {r["method"]: r["steps"] for r in study["wide_box"]["rows"]} == same
    assert np.isfinite(study["reference"]["lambda"])
