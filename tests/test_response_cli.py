"""runup and steady commands."""

import json

import numpy as np
import pytest

from cli_helpers import assert_usage_error, run


def test_runup_json_defaults_fig4():
    r = run("runup", "--speed-end", "600", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert len(d["speed"]) == len(d["amplitude"]) == 300
    k = int(np.argmax(d["amplitude"]))
    assert d["peak_speed"] == d["speed"][k] and d["peak_amplitude"] == d["amplitude"][k]
    assert 150 < d["peak_speed"] < 250  # the lowest forward critical (rigid-body) near 170-230 rad/s


def test_steady_matches_api(paper_rotor):
    from msds.solvers.harmonic import steady_state, unbalance_set

    d = json.loads(run("steady", "--speed", "580", "--json").stdout)
    ss = steady_state(paper_rotor, 580.0, unbalance_set(paper_rotor, ("disc2", "disc3"), 2e-5))
    assert d["amplitude"] == pytest.approx(float(ss.amplitude), rel=1e-12)
    assert len(d["orbit"]["x"]) == len(d["orbit"]["y"])


def test_steady_samples_batch(tmp_path):
    p = tmp_path / "s.csv"
    p.write_text("1.0\n0.5,1,1\n1.5,1,1\n")
    d = json.loads(run("steady", "--speed", "580", "--samples", str(p), "--factors-file", "--json").stdout)
    assert d["n_samples"] == 3 and len(d["amplitudes"]) == 3
    one = json.loads(run("steady", "--speed", "580", "--stiffness-factor", "0.5,1,1", "--json").stdout)
    assert d["amplitudes"][1] == pytest.approx(one["amplitude"], rel=1e-12)


@pytest.mark.parametrize("args,needle", [
    (["runup", "--alpha", "0"], "--alpha"),
    (["runup", "--alpha", "-5"], "--alpha"),
    (["runup", "--speed-start", "100", "--speed-end", "50"], "--speed-end"),
    (["runup", "--unbalance", "disc7"], "disc7"),
    (["runup", "--eccentricity", "-1e-5"], "--eccentricity"),
    (["runup", "--speed-ratio", "0"], "--speed-ratio"),
    (["steady", "--speed", "0"], "--speed"),
    (["steady", "--speed", "500", "--samples", "/nonexistent.csv"], "--samples"),
    (["steady", "--speed", "500", "--delta", "1e-5,x"], "--delta"),
])
def test_response_cli_bad_input(args, needle):
    assert_usage_error(run(*args), needle)


def test_malformed_samples_file(tmp_path):
    p = tmp_path / "bad.csv"
    p.write_text("1e-5,2e-5\n")
    r = run("steady", "--speed", "500", "--samples", str(p))
    assert r.returncode == 2 and "line 1" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_steady_samples_of_interference(tmp_path):
    """Rows of interference values map through the stiffness model; the nominal row reproduces the nominal."""
    p = tmp_path / "d.csv"
    p.write_text("1.5e-5\n0.6e-5,1.5e-5,2.4e-5\n")
    d = json.loads(run("steady", "--speed", "580", "--samples", str(p), "--stiffness-model", "literal",
                       "--json").stdout)
    nominal = json.loads(run("steady", "--speed", "580", "--stiffness-model", "literal", "--json").stdout)
    assert d["amplitudes"][0] == pytest.approx(nominal["amplitude"], rel=1e-12)
    assert d["amplitudes"][1] != pytest.approx(nominal["amplitude"], rel=1e-6)
