"""``python -m msds interval ... --sensitivity``: the indices in the JSON equal the library's."""

import json

import pytest

from cli_helpers import assert_usage_error, run


def test_interval_steady_sensitivity_json_matches_the_api():
    from msds.uncertainty import RotorProblem, interval_analysis
    from msds.uncertainty.sensitivity import one_at_a_time, sobol_indices

    r = run("interval", "steady", "--uncertainty", "0.9", "--sensitivity", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    s = d["sensitivity"]
    assert s["sobol"]["variables"] == ["amb1", "amb2", "amb3"] and s["evaluations"] == 0
    assert d["evaluations"] == 126  # no solves beyond the interval analysis
    p = RotorProblem(response="steady", degree=0.9)
    res = interval_analysis(p, 3)
    ref = sobol_indices(res.surrogate)
    assert s["sobol"]["first_order"] == pytest.approx(ref.first_order.tolist(), rel=1e-10, abs=1e-14)
    assert s["sobol"]["total"] == pytest.approx(ref.total.tolist(), rel=1e-10, abs=1e-14)
    tn = sobol_indices(res.surrogate, "truncnorm")
    assert s["sobol_truncnorm"]["total"] == pytest.approx(tn.total.tolist(), rel=1e-10, abs=1e-14)
    oat = one_at_a_time(res.surrogate, res.nominal)
    assert s["one_at_a_time"]["lambda_peak"] == pytest.approx(oat.lambda_peak.tolist(), rel=1e-10, abs=1e-14)
    assert "Sobol (uniform)" in r.stderr


def test_interval_shared_sensitivity_is_one_variable():
    d = json.loads(run("interval", "steady", "--uncertainty", "0.5", "--variables", "shared", "--sensitivity",
                       "--json").stdout)
    assert d["sensitivity"]["sobol"]["variables"] == ["all fits"]
    assert d["sensitivity"]["sobol"]["first_order"] == pytest.approx([1.0])


def test_without_the_flag_there_is_no_sensitivity():
    d = json.loads(run("interval", "steady", "--uncertainty", "0.5", "--json").stdout)
    assert "sensitivity" not in d


def test_sensitivity_needs_the_tensor_grid():
    assert_usage_error(run("interval", "steady", "--uncertainty", "0.5", "--grid", "sparse", "--sensitivity"),
                       "--sensitivity needs --grid tensor")
