"""The modes command on any model: one speed, few modes, free rotors, shaft order, forward-first, sort order."""

import dataclasses
import json

import numpy as np
import pytest

from cli_helpers import assert_usage_error, run

from msds.model_file import dump_model
from msds.parameters import LinearBearing, Material, RotorModel, Shaft


def strict_json(text):
    """Parse JSON refusing NaN and Infinity (which json.loads would accept)."""
    def bad(x):
        raise AssertionError(f"non-finite number {x} in the JSON")
    return json.loads(text, parse_constant=bad)


def write(tmp_path, model, name="m.toml"):
    p = tmp_path / name
    p.write_text(dump_model(model))
    return str(p)


def test_one_speed(tmp_path):
    r = run("modes", "--speeds", "580:580:1", "--json")
    assert r.returncode == 0, r.stderr
    d = strict_json(r.stdout)
    assert [row["speed"] for row in d["speeds"]] == [580.0]
    assert len(d["speeds"][0]["natural_frequencies"]) == 12 and d["critical_speeds"] == []
    assert "12 modes at 580 rad/s" in r.stderr and r.stderr.count(" rad/s  ") >= 12  # the modes, one a line
    assert_usage_error(run("modes", "--speeds", "580:600:1"), "--speeds")
    assert_usage_error(run("modes", "--speeds", "0:100:0"), "--speeds N")


def test_fewer_modes_than_asked(tmp_path):
    one = RotorModel((Shaft("s", (0.0, 0.5), 0.02),), (),
                     bearings=(LinearBearing("a", "s", 0, 1e6, 1e6), LinearBearing("b", "s", 1, 1e6, 1e6)))
    r = run("modes", "--model", write(tmp_path, one), "--speeds", "0:1000:11", "--json")  # default 12 > 8 modes
    assert r.returncode == 0, r.stderr
    d = strict_json(r.stdout)
    assert d["n_modes"] == 8 and all(len(row["natural_frequencies"]) == 8 for row in d["speeds"])
    assert len(d["warnings"]) == 1 and "12" in d["warnings"][0]
    assert "note:" in r.stderr and "12" in r.stderr
    r = run("modes", "--n-modes", "60", "--speeds", "0:100:3", "--json")  # the preset has 48 DOFs
    assert r.returncode == 0 and "note:" in r.stderr
    assert strict_json(r.stdout)["n_modes"] < 60


def test_free_rotor_has_rigid_body_modes_and_no_zero_critical(tmp_path):
    free = RotorModel((Shaft("s", tuple(np.linspace(0.0, 1.0, 11)), 0.025, 0.0, Material()),), ())
    r = run("modes", "--model", write(tmp_path, free), "--speeds", "0:3000:31", "--json")
    assert r.returncode == 0, r.stderr
    d = strict_json(r.stdout)
    row = d["speeds"][0]
    assert row["mode_type"][:4] == ["rigid-body"] * 4 and row["natural_frequencies"][:4] == [0.0] * 4
    assert row["shaft_energy_fraction"][:4] == [0.0] * 4 and row["whirl"][:4] == ["none"] * 4
    assert all(c["speed"] > 100 and c["mode_type"] != "rigid-body" for c in d["critical_speeds"])


def test_reversed_shafts_same_critical_speeds(tmp_path, paper_model):
    rev = dataclasses.replace(paper_model, shafts=paper_model.shafts[::-1])
    a = strict_json(run("modes", "--speeds", "0:1500:76", "--json").stdout)
    b = strict_json(run("modes", "--model", write(tmp_path, rev), "--stiffness-model", "literal", "--speeds", "0:1500:76",
                        "--json").stdout)
    assert a["excitations"] == b["excitations"] == {"inner": 1.0, "outer": 1.2}
    np.testing.assert_allclose([c["speed"] for c in a["critical_speeds"]], [c["speed"] for c in b["critical_speeds"]],
                               rtol=1e-9)
    assert [c["excitation"] for c in a["critical_speeds"]] == [c["excitation"] for c in b["critical_speeds"]]


def test_single_shaft_at_ratio_two(tmp_path):
    sh = Shaft("rotor", tuple(np.linspace(0.0, 0.8, 9)), 0.01, 0.0, Material(E=2e11, nu=0.3, rho=1e-3), speed_ratio=2)
    from msds.parameters import Disc
    model = RotorModel((sh,), (Disc("d", "rotor", 4, 12.0, 0.05, 0.1),),
                       bearings=(LinearBearing("a", "rotor", 0, 5e5, 5e5), LinearBearing("b", "rotor", 8, 5e5, 5e5)))
    d = strict_json(run("modes", "--model", write(tmp_path, model), "--speeds", "0:400:41", "--json").stdout)
    assert d["excitations"] == {"rotor": 2.0}
    fwd = [c for c in d["critical_speeds"] if c["whirl"] == "forward"]
    assert len(fwd) == 1 and fwd[0]["ratio"] == 2.0 and fwd[0]["frequency"] == pytest.approx(2 * fwd[0]["speed"])


def test_forward_first_and_by_speed():
    r = run("modes", "--speeds", "0:1500:76", "--json")
    d = strict_json(r.stdout)
    whirl = [c["whirl"] for c in d["critical_speeds"]]
    k = whirl.index("backward")
    assert k > 0 and set(whirl[:k]) == {"forward"} and set(whirl[k:]) == {"backward"}
    for part in (d["critical_speeds"][:k], d["critical_speeds"][k:]):
        assert [c["speed"] for c in part] == sorted(c["speed"] for c in part)
    lines = r.stderr.splitlines()
    assert lines.index(next(x for x in lines if "forward whirl" in x)) < lines.index(
        next(x for x in lines if "backward whirl" in x))
    s = strict_json(run("modes", "--speeds", "0:1500:76", "--critical-order", "speed", "--json").stdout)
    speeds = [c["speed"] for c in s["critical_speeds"]]
    assert speeds == sorted(speeds) and sorted(speeds) == sorted(c["speed"] for c in d["critical_speeds"])
    assert_usage_error(run("modes", "--critical-order", "whirl"), "--critical-order")


def test_sort_frequency_or_tracked():
    f = strict_json(run("modes", "--speeds", "0:1500:31", "--json").stdout)
    t = strict_json(run("modes", "--speeds", "0:1500:31", "--sort", "tracked", "--json").stdout)
    assert all(row["natural_frequencies"] == sorted(row["natural_frequencies"]) for row in f["speeds"])
    assert all(row["branch"] == list(range(12)) for row in t["speeds"])
    # the same modes either way, and the tracked order is not ascending somewhere (branches cross)
    assert any(row["natural_frequencies"] != sorted(row["natural_frequencies"]) for row in t["speeds"])
    for a, b in zip(f["speeds"], t["speeds"]):
        assert [b["natural_frequencies"][j] for j in a["branch"]] == a["natural_frequencies"]
    assert_usage_error(run("modes", "--sort", "name"), "--sort")


def test_non_finite_results_are_refused_not_written(monkeypatch, capsys):
    """Should the solver ever return NaN, the command exits 2 with one line instead of writing invalid JSON."""
    import msds.solvers as solvers
    from msds.cli import main

    real = solvers.campbell

    def poisoned(*args, **kw):
        c = real(*args, **kw)
        f = c.frequencies.copy()
        f[1, 2] = np.nan
        return dataclasses.replace(c, frequencies=f)

    monkeypatch.setattr(solvers, "campbell", poisoned)
    assert main(["modes", "--speeds", "0:100:3", "--json"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.strip().splitlines()) == 1 and "non-finite natural frequencies" in err


def test_bending_threshold_reaches_the_classification():
    """A mode is "bending" exactly when its shaft strain-energy share exceeds --bending-threshold (else "rigid"):
    at 0.8 the preset has modes of share between 0.5 and 0.8 that the default threshold calls bending."""
    d = strict_json(run("modes", "--speeds", "580:580:1", "--bending-threshold", "0.8", "--json").stdout)
    (row,) = d["speeds"]
    shares = row["shaft_energy_fraction"]
    assert any(0.5 < s <= 0.8 for s in shares)  # the threshold matters for this rotor
    assert row["mode_type"] == ["bending" if s > 0.8 else "rigid" for s in shares]
