"""The interval command."""

import json

import pytest

from cli_helpers import assert_usage_error, run


def test_interval_steady_json_and_api_agree():
    from msds.uncertainty import RotorProblem, interval_analysis

    r = run("interval", "steady", "--uncertainty", "0.6", "--stiffness-model", "literal", "--unbalance",
            "disc1,disc2", "--eccentricity", "2e-4", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert {"nominal", "lower", "upper", "lambda", "evaluations"} <= set(d)
    assert d["evaluations"] == 126 and d["lower"] <= d["nominal"] <= d["upper"]
    p = RotorProblem(response="steady", degree=0.6, stiffness_model="literal", unbalance=("disc1", "disc2"),
                     eccentricity=2e-4)
    assert d["lambda"] == pytest.approx(interval_analysis(p, 3).lambda_peak, rel=1e-12)


def test_interval_runup_json():
    r = run("interval", "runup", "--uncertainty", "0.3", "--speed-end", "400", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert len(d["speed"]) == len(d["nominal"]) == len(d["lower"]) == len(d["upper"]) == 26  # 25.5 revolutions
    assert all(lo <= n <= up for lo, n, up in zip(d["lower"], d["nominal"], d["upper"]))
    assert d["lambda_max"] >= d["lambda_peak"] > 0 and d["evaluations"] == 126
    by = d["lambda_by_bounds"]
    assert by["scan"] == d["lambda_peak"] and by["inclusion"] >= by["scan"]
    assert d["stiffness_model"] == "literal"


def test_interval_runup_targets_agree_with_the_api():
    from msds.uncertainty import RotorProblem, interval_analysis

    for target in ("peak", "trace"):
        r = run("interval", "runup", "--uncertainty", "0.5", "--speed-end", "300", "--target", target, "--json")
        assert r.returncode == 0, r.stderr
        d = json.loads(r.stdout)
        p = RotorProblem(response="runup", degree=0.5, speed_end=300.0, target=target)
        own = interval_analysis(p, 3, signed=target == "trace").lambda_peak
        if target == "trace":  # the bands of x(t), and beside them lambda of the peak amplitude
            assert d["lambda_of_bands"] == pytest.approx(own, rel=1e-9)
            peak = RotorProblem(response="runup", degree=0.5, speed_end=300.0, target="peak")
            own = interval_analysis(peak, 3).lambda_peak
        assert d["lambda_peak"] == pytest.approx(own, rel=1e-9)


@pytest.mark.parametrize("extra,kw,evaluations", [
    (["--variables", "shared"], dict(variables="shared"), 6),  # r = 1: m = 5 points + the nominal
    (["--variables", "stiffness"], dict(variables="stiffness"), 126),
    (["--grid", "sparse", "--level", "2"], dict(grid="sparse", level=2), None),
    (["--bounds", "inclusion"], dict(bounds="inclusion"), 126),
])
def test_interval_variants(extra, kw, evaluations):
    """Each variant reaches the API with its options: same numbers, same solve count, ordered bounds."""
    from msds.uncertainty import RotorProblem, interval_analysis, sparse_points

    r = run("interval", "steady", "--uncertainty", "0.2", *extra, "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    p = RotorProblem(response="steady", degree=0.2, variables=kw.pop("variables", "fits"))
    ref = interval_analysis(p, p.r, **kw)
    if evaluations is None:
        evaluations = len(sparse_points(3, 2)) + 1
    assert d["evaluations"] == ref.evaluations == evaluations
    for key in ("nominal", "lower", "upper"):
        assert d[key] == pytest.approx(float(getattr(ref, key)), rel=1e-12), key
    assert d["lambda"] == pytest.approx(ref.lambda_peak, rel=1e-12)
    assert d["lower"] < d["nominal"] < d["upper"] and d["lambda"] > 0
    assert d["method"] == ref.method


def test_interval_inclusion_is_wider_than_the_scan():
    scan = json.loads(run("interval", "steady", "--uncertainty", "0.2", "--json").stdout)
    inc = json.loads(run("interval", "steady", "--uncertainty", "0.2", "--bounds", "inclusion", "--json").stdout)
    assert inc["nominal"] == scan["nominal"]
    assert inc["lower"] < scan["lower"] and inc["upper"] > scan["upper"]


@pytest.mark.parametrize("args,needle", [
    (["steady", "--uncertainty", "0"], "--uncertainty"),
    (["steady", "--uncertainty", "1"], "--uncertainty"),
    (["steady", "--uncertainty", "0.5", "--order", "4", "--points", "4"], "--points"),
    (["steady", "--uncertainty", "0.5", "--variables", "all"], "--variables"),
    (["steady", "--uncertainty", "0.5", "--wrong"], "--wrong"),
    (["runup", "--uncertainty", "0.5", "--alpha", "-1"], "--alpha"),
    (["steady", "--uncertainty", "0.5", "--unbalance", "disc0"], "disc0"),
])
def test_interval_bad_input(args, needle):
    assert_usage_error(run("interval", *args), needle)


def test_interval_speed_ratio_reaches_the_problem():
    """--speed-ratio 1.4 is the outer rotor's ratio of the study: the API's numbers at 1.4, not the default 1.2's."""
    from msds.uncertainty import RotorProblem, interval_analysis

    d = json.loads(run("interval", "steady", "--uncertainty", "0.2", "--variables", "shared", "--speed-ratio", "1.4",
                       "--json").stdout)
    ref = interval_analysis(RotorProblem(response="steady", degree=0.2, variables="shared", speed_ratio=1.4), 1)
    default = interval_analysis(RotorProblem(response="steady", degree=0.2, variables="shared"), 1)
    assert d["nominal"] == pytest.approx(float(ref.nominal), rel=1e-12)
    assert d["lambda"] == pytest.approx(ref.lambda_peak, rel=1e-12)
    assert float(default.nominal) != pytest.approx(float(ref.nominal), rel=1e-3)
