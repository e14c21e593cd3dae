"""The stored study of smaller Ritz bases with static correction vectors (book/data/basis_static.json, from
``benchmarks/basis_static.py``) has what the benchmarks page reads, and its bases and step counts are this code's:
recomputed from the reductions and the march's own grid (no run-up is marched, so this is cheap).  A regression
check of the stored file, not a validation: the validation is the study itself, against every mode of the model."""

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from msds.solvers import runup as runup_module
from msds.solvers.runup import DEFAULT_METHOD, ETD_BANDS_STEPS_PER_PERIOD, N_MODES, _etd_growth_m, march_grid
from msds.uncertainty import RotorProblem, interval_points

ROOT = Path(__file__).resolve().parent.parent
STORED = ROOT / "book" / "data" / "basis_static.json"


@pytest.fixture(scope="module")
def study():
    return json.loads(STORED.read_text())


def test_fields_the_page_reads(study):
    assert study["schema"] == 3 and study["samples"] == 126 and study["default_method"] == DEFAULT_METHOD
    rows, ref = study["rows"], study["reference"]
    assert study["n_modes_default"] == N_MODES and ref["size"] > N_MODES
    assert sum(r["default"] for r in rows) == 1
    d = next(r for r in rows if r["default"])
    assert (d["modes"], d["static"], d["disc_vectors"], d["size"], d["method"]) == (N_MODES, [], False, N_MODES,
                                                                                   DEFAULT_METHOD)
    cases = {(r["modes"], tuple(r["static"]), r["disc_vectors"]) for r in rows}
    assert len(rows) == 2 * len(cases) and {r["method"] for r in rows} == {"etd", "etd-bands"} >= {DEFAULT_METHOD}
    assert any(r["size"] < d["size"] for r in rows) and any(r["size"] == d["size"] and r["static"] for r in rows)
    for r in rows:
        assert r["lambda_error"] == pytest.approx(r["lambda"] - ref["lambda"], abs=1e-15)
        assert r["size"] >= r["modes"] and (r["size"] > r["modes"]) == bool(r["static"] or r["disc_vectors"])
        assert all(math.isfinite(r[k]) and r[k] >= 0 for k in ("envelope_error", "peak_error", "seconds",
                                                                  "top_frequency"))
    conv = study["converged"]
    sweep = conv["steps_per_period"]
    assert ETD_BANDS_STEPS_PER_PERIOD in [s["steps_per_period"] for s in sweep]
    assert [s["steps_per_period"] for s in sweep] == sorted(s["steps_per_period"] for s in sweep)
    assert all(math.isfinite(s[k]) for s in sweep for k in ("lambda_error", "envelope_error", "seconds"))
    assert all(0 < s["step_error_nominal"] <= s["step_error"] for s in sweep)  # the nominal is one of the samples
    assert conv["same_basis"]["dt"] == study["reference"]["dt"] and conv["same_basis"]["steps"] > sweep[-1]["steps"]
    wide = study["wide_box"]["rows"]
    assert {(r["modes"], tuple(r["static"]), r["method"]) for r in wide} == {
        (m, st, method) for m, st in ((N_MODES, ()), (conv["modes"], tuple(conv["static"])))
        for method in ("etd", "etd-bands")}


def test_stored_bases_and_steps_are_this_code_s(study, monkeypatch):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        from basis_static import basis
    finally:
        sys.path.pop(0)
    prob = RotorProblem(response="runup", target="peak", degree=study["degree"])
    rotor = prob.rotor()
    f = prob.factors(interval_points(3))
    for r in study["rows"]:
        red = basis(rotor, prob, r["modes"], tuple(r["static"]), r["disc_vectors"])
        assert red.basis.shape[1] == r["size"], r
        assert float(red.frequencies.max()) == pytest.approx(r["top_frequency"], rel=1e-9), r
        grid = march_grid(red, speed_start=0.0, alpha=500.0, t_end=3.0, factors=f, method=r["method"])
        assert grid.n_steps == r["steps"], r
    assert np.isfinite(study["reference"]["lambda"])
    conv = study["converged"]
    red = basis(rotor, prob, conv["modes"], tuple(conv["static"]), conv["disc_vectors"])
    for s in conv["steps_per_period"]:
        grid = march_grid(red, speed_start=0.0, alpha=500.0, t_end=3.0, factors=f, method=conv["method"],
                          steps_per_period=s["steps_per_period"])
        assert grid.n_steps == s["steps"], s
    wide = RotorProblem(response="runup", target="peak", degree=study["degree"], variables="stiffness")
    rotor_w = wide.rotor()
    fw = wide.factors(interval_points(3))
    assert [fw.min(), fw.max()] == pytest.approx(study["wide_box"]["factor_range"], rel=1e-12)
    checks = []  # the banded grid's stability checks, as it makes them: (matrices, rows, speeds, w, spectral radius)

    def recorded(red, m, rows, speeds, w_lin=0.0):
        rho = _etd_growth_m(red, m, rows, speeds, w_lin)
        checks.append((m, rows, speeds, w_lin, rho))
        return rho

    for r in study["wide_box"]["rows"]:  # seconds each: every sample's one-step map is checked in every band
        red = basis(rotor_w, wide, r["modes"], tuple(r["static"]), r["disc_vectors"])
        assert red.basis.shape[1] == r["size"], r
        default = (r["modes"], r["static"], r["method"]) == (N_MODES, [], "etd-bands")
        with monkeypatch.context() as mp:
            if default:
                mp.setattr(runup_module, "_etd_growth_m", recorded)
            grid = march_grid(red, speed_start=0.0, alpha=500.0, t_end=3.0, factors=fw, method=r["method"])
        assert grid.n_steps == r["steps"], r
        if default:
            bands = grid.bands
    # Every sample of the wide box has a contracting one-step map in every band of its grid: at a step stable at the
    # box's corners, a sample with one sleeve stiffer and one softer (1.53, 0.14, *) grew by 1.012 per step in the
    # band about 330 rad/s, and its run-up peaked at 150 m (lambda of the peak 1.5e8 %, printed by chapter 4).
    # Read off the checks the grid made (recomputing them took 5 s): each band's own matrices were checked for all
    # the box's distinct samples at each of the band's two end speeds, and contracted.
    rows = np.unique(fw, axis=0)
    for b in bands:
        half = 0.5 * 500.0 * b["h"] * b["n"]
        mine = [c for c in checks if c[0] is b["m"] and c[1].shape == rows.shape and np.array_equal(c[1], rows)]
        assert len(mine) == 2, b["w"]
        assert all(w_lin == b["w"] for _, _, _, w_lin, _ in mine), b["w"]
        speeds = np.concatenate([np.atleast_1d(c[2]) for c in mine])
        assert np.allclose(np.sort(speeds), (b["w"] - half, b["w"] + half), rtol=1e-12), b["w"]
        assert all(rho <= 1 + 1e-9 for *_, rho in mine), b["w"]


def test_the_problem_s_static_vectors_are_the_study_s():
    """RotorProblem(static=...) builds the study's basis (the page recommends it) and refuses what reduce does."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        from basis_static import basis
    finally:
        sys.path.pop(0)
    prob = RotorProblem(response="runup", target="peak", degree=0.9, n_modes=24, static=("sleeves",))
    mine, theirs = prob.reduced(), basis(prob.rotor(), prob, 24, ("sleeves",), False)
    assert mine.basis.shape == (prob.rotor().n_dof, 36)
    np.testing.assert_array_equal(mine.frequencies, theirs.frequencies)
    assert RotorProblem(static=["sleeves", "sleeves"]).static == ("sleeves",)
    for bad, msg in (("sleeves", "static must be a tuple of names"), (("discs",), "static must be one of")):
        with pytest.raises(ValueError, match=msg):
            RotorProblem(static=bad)
