"""runup and steady commands."""

import json

import numpy as np
import pytest

from cli_helpers import assert_usage_error, run


def test_runup_json_defaults_fig4():
    """The Fig. 4 case on the calibrated preset: the peak of the trace is the calibrated 580 rad/s (within 1 %),
    and the per-revolution envelope reaches exactly the trace's peak."""
    r = run("runup", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert len(d["speed"]) == len(d["amplitude"]) == len(d["speed_at_max"])
    # 0-1500 rad/s at 500 rad/s^2: phase 1500^2 / (2 * 500) = 2250 rad, 358.1 revolutions -> 359 windows
    assert len(d["speed"]) == 359
    k = int(np.argmax(d["amplitude"]))
    assert d["peak_amplitude"] == d["amplitude"][k] and d["peak_speed"] == d["speed_at_max"][k]
    assert d["peak_speed"] == pytest.approx(580.0, rel=0.01)
    assert d["stiffness_model"] == "literal" and d["section"] == "pi/64"


def test_runup_delta_route_equals_factors_route():
    """--delta computes stiffness factors on the nominal rotor: the same answer as the interval path's sample."""
    from msds.presets.paper_rotor import paper_model, paper_stiffness
    from msds.fe.assembly import sleeve_stiffness
    from msds.uncertainty import RotorProblem

    d = [1.2e-5, 1.5e-5, 1.9e-5]
    a = json.loads(run("runup", "--delta", ",".join(map(str, d)), "--speed-end", "700", "--json").stdout)
    prob = RotorProblem(response="runup", target="peak", speed_end=700.0)
    x = np.array([[di / 1.5e-5 - 1 for di in d]]) / prob.degree
    b = prob.run(x)
    assert a["peak_amplitude"] == pytest.approx(float(b.peak_amplitude[0]), rel=1e-9)
    assert a["peak_speed"] == pytest.approx(float(b.peak_speed[0]), rel=1e-12)


def test_steady_matches_api(preset_rotor):
    from msds.solvers.harmonic import steady_state, unbalance_set

    d = json.loads(run("steady", "--speed", "580", "--json").stdout)
    ss = steady_state(preset_rotor, 580.0, unbalance_set(preset_rotor, ("disc2", "disc3"), 2e-5))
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


def test_air_gap_warnings(preset_rotor):
    """The air gap limits the AMB journals, not a disc. Fig. 8b's case (e = 2e-3 m) drives the journals of AMB 1 and
    AMB 2 beyond it: the JSON and stderr name them, with the journals' radii of msds.journal_amplitudes; Fig. 8a's
    (e = 2e-4 m) does not. A run-up whose disc 1 exceeds the gap while every journal stays inside it warns of
    nothing; five times its unbalance takes the journals beyond it."""
    from msds.presets import load_preset
    from msds.solvers.harmonic import journal_amplitudes, unbalance_set

    gap = load_preset()["assumptions"]["amb_air_gap"]["value"]
    big = run("steady", "--speed", "580", "--unbalance", "disc1,disc2", "--eccentricity", "2e-3", "--json")
    d = json.loads(big.stdout)
    ref = journal_amplitudes(preset_rotor, 580.0, unbalance_set(preset_rotor, ("disc1", "disc2"), 2e-3))
    assert d["journal_amplitudes"] == pytest.approx(ref, rel=1e-12)
    over = sorted(name for name, r in ref.items() if r > gap)
    assert over == ["AMB1", "AMB2"] and len(d["warnings"]) == 2
    for name, w in zip(over, d["warnings"]):
        assert f"the journal at {name} reaches {ref[name] * 1e3:.3g} mm, beyond its AMB air gap {gap * 1e3:.3g} mm" in w
    assert big.stderr.count("warning:") == 2
    small = json.loads(run("steady", "--speed", "580", "--unbalance", "disc1,disc2", "--eccentricity", "2e-4",
                           "--json").stdout)
    assert small["warnings"] == [] and small["amplitude"] < gap
    r = json.loads(run("runup", "--speed-end", "800", "--eccentricity", "9e-5", "--json").stdout)
    assert r["peak_amplitude"] > gap and max(r["journal_peak_amplitudes"].values()) < gap and r["warnings"] == []
    r = json.loads(run("runup", "--speed-end", "800", "--eccentricity", "4.5e-4", "--json").stdout)
    assert sorted(n for n, a in r["journal_peak_amplitudes"].items() if a > gap) == ["AMB1", "AMB2", "AMB3"]
    assert len(r["warnings"]) == 3 and all("the run-up: the journal at AMB" in w for w in r["warnings"])


def test_steady_disc_and_points_per_rev_reach_the_solver(preset_rotor):
    """--disc disc3 is disc 3's orbit (not the default disc 1's), sampled --points-per-rev times per revolution over
    the common period of the 1x and 1.2x lines (5 revolutions): 16 * 5 + 1 points."""
    from msds.solvers.harmonic import steady_state, unbalance_set

    d = json.loads(run("steady", "--speed", "580", "--disc", "disc3", "--points-per-rev", "16", "--json").stdout)
    ub = unbalance_set(preset_rotor, ("disc2", "disc3"), 2e-5)
    ss = steady_state(preset_rotor, 580.0, ub, disc="disc3")
    assert d["disc"] == "disc3" and d["amplitude"] == pytest.approx(float(ss.amplitude), rel=1e-12)
    assert float(steady_state(preset_rotor, 580.0, ub).amplitude) != pytest.approx(d["amplitude"], rel=1e-3)
    assert d["revolutions"] == 5 and len(d["orbit"]["t"]) == len(d["orbit"]["x"]) == 16 * 5 + 1
    assert d["orbit"]["t"][-1] == pytest.approx(5 * 2 * np.pi / 580.0, rel=1e-12)


def test_runup_starts_at_speed_start():
    """--speed-start 300 to 700 rad/s at 500 rad/s^2: the trace starts at 300 rad/s and lasts 400 / 500 = 0.8 s."""
    d = json.loads(run("runup", "--speed-start", "300", "--speed-end", "700", "--trace", "--json").stdout)
    tr = d["trace"]
    assert tr["speed"][0] == pytest.approx(300.0) and tr["speed"][-1] == pytest.approx(700.0)
    assert tr["t"][-1] == pytest.approx(0.8, rel=1e-9)
    assert min(d["speed"]) >= 300.0
