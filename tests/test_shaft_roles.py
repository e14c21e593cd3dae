"""Shaft roles come from the speed ratios, never from the order or the names of the shafts.

Reordering the shafts permutes every global DOF, so the linear solves round differently: the
dynamic stiffness of the paper rotor has a condition number of about 4e6 near 200 rad/s, and the
measured differences are 5e-12 (steady state) and 1.2e-12 (run-up) relative.  The tolerance is
RTOL = 1e-10: a role mix-up changes these numbers by 0.5 % or more (the issue measured 43.66 um
against 43.44 um and a run-up peak moving from 176.6 to 208.7 rad/s).
"""

import dataclasses
import json
import math

import numpy as np
import pytest

from cli_helpers import assert_usage_error, run
from rotors import reversed_shafts, single_shaft_toml

from msds._validate import ParameterError
from msds.cli import model_summary
from msds.fe import assemble
from msds.model_file import dump_model, loads_model
from msds.solvers.harmonic import common_period, excitation_ratios, orbit_window, steady_state, unbalance_set
from msds.solvers.runup import runup

RTOL = 1e-10


@pytest.fixture(scope="module")
def reversed_rotor(paper_model):
    return assemble(reversed_shafts(paper_model))


def _ub(rotor, discs=("disc2", "disc3")):
    return unbalance_set(rotor, discs, 2e-5)


def test_reversed_shafts_really_move_the_dofs(paper_rotor, reversed_rotor):
    assert paper_rotor.dofs.shaft_names == ("inner", "outer")
    assert reversed_rotor.dofs.shaft_names == ("outer", "inner")
    assert list(reversed_rotor.speed_ratios) == [1.2, 1.0]
    assert not np.array_equal(paper_rotor.disc_dofs, reversed_rotor.disc_dofs)


@pytest.mark.parametrize("speed", [200.0, 580.0, 1000.0])
@pytest.mark.parametrize("discs", [("disc2", "disc3"), ("disc3", "disc4"), ("disc1",)])
def test_steady_state_does_not_depend_on_shaft_order(paper_rotor, reversed_rotor, speed, discs):
    a = steady_state(paper_rotor, speed, _ub(paper_rotor, discs), disc="disc1")
    b = steady_state(reversed_rotor, speed, _ub(reversed_rotor, discs), disc="disc1")
    assert a.revolutions == b.revolutions == {("disc2", "disc3"): 5.0, ("disc3", "disc4"): 5 / 6,
                                              ("disc1",): 1.0}[discs]
    np.testing.assert_allclose(b.amplitude, a.amplitude, rtol=RTOL)
    scale = np.abs(a.x).max()
    np.testing.assert_allclose(b.x, a.x, rtol=0, atol=RTOL * scale)
    np.testing.assert_allclose(b.y, a.y, rtol=0, atol=RTOL * scale)


def test_steady_state_default_disc_is_the_first(paper_rotor):
    ub = _ub(paper_rotor)
    assert steady_state(paper_rotor, 580.0, ub).disc == "disc1"
    assert steady_state(paper_rotor, 580.0, ub).amplitude == steady_state(paper_rotor, 580.0, ub, disc="disc1").amplitude
    assert steady_state(paper_rotor, 580.0, ub, disc="disc4").amplitude != \
        steady_state(paper_rotor, 580.0, ub).amplitude


def test_runup_does_not_depend_on_shaft_order(paper_rotor, reversed_rotor):
    a = runup(paper_rotor, _ub(paper_rotor), speed_end=300.0, disc="disc1")
    b = runup(reversed_rotor, _ub(reversed_rotor), speed_end=300.0, disc="disc1")
    assert a.dt == b.dt and a.n_modes == b.n_modes
    scale = np.abs(a.x).max()
    np.testing.assert_allclose(b.x, a.x, rtol=0, atol=RTOL * scale)
    np.testing.assert_allclose(b.y, a.y, rtol=0, atol=RTOL * scale)


def _by_name(summary):
    """The summary keyed by names and shaft-local indices (global indices depend on the shaft order)."""
    node = {n["index"]: (n["shaft"], n["shaft_node"]) for n in summary["nodes"]}
    key = lambda d, **extra: {**{k: x for k, x in d.items() if k not in ("index", "node", "nodes", "elements")},  # noqa: E731
                              **extra}
    return {
        "nodes": sorted((n["shaft"], n["shaft_node"], n["z"]) for n in summary["nodes"]),
        "elements": sorted((e["shaft"], node[e["nodes"][0]], e["length"], e["outer_radius"], e["inner_radius"],
                            e["EI"], e["sleeve"] or "") for e in summary["elements"]),
        "discs": {d["name"]: key(d, at=node[d["node"]]) for d in summary["discs"]},
        "sleeves": {s["name"]: key(s, at=node[s["node"]]) for s in summary["sleeves"]},
        "bearings": {b["name"]: key(b, at=[node[i] for i in b["nodes"]]) for b in summary["bearings"]},
        "speed_ratios": summary["speed_ratios"], "n_dof": summary["n_dof"],
    }


def test_model_summary_does_not_depend_on_shaft_order(paper_rotor, reversed_rotor):
    a, b = _by_name(model_summary(paper_rotor)), _by_name(model_summary(reversed_rotor))
    assert a == b  # exact: the summary is the inputs, no solve involved
    assert a["speed_ratios"] == {"inner": 1.0, "outer": 1.2}


def test_reversed_model_file_gives_the_preset_numbers(tmp_path, paper_model):
    """The same through a model file and the command line (the issue's reproduction)."""
    p = tmp_path / "reversed.toml"
    p.write_text(dump_model(reversed_shafts(paper_model)))
    assert loads_model(p.read_text()).shafts[0].name == "outer"
    lit = ["--stiffness-model", "literal"]  # the preset's reading; a model file's default is 'contracted'
    for cmd in (["steady", "--speed", "200"], ["runup", "--speed-end", "300"]):
        ref = json.loads(run(*cmd, "--json").stdout)
        got = json.loads(run(*cmd, "--model", str(p), *lit, "--unbalance", "disc2,disc3", "--json").stdout)
        key = "amplitude"
        np.testing.assert_allclose(got[key], ref[key], rtol=RTOL, atol=RTOL * np.max(ref[key]))
        assert got["disc"] == ref["disc"] == "disc1"
    assert got["peak_speed"] == ref["peak_speed"] and got["excitation_ratios"] == [1.0, 1.2]
    # --speed-ratio sets the shaft whose ratio is not 1, wherever it is listed.
    a = json.loads(run("steady", "--speed", "580", "--speed-ratio", "1.4", "--json").stdout)
    b = json.loads(run("steady", "--speed", "580", "--speed-ratio", "1.4", "--model", str(p), *lit, "--unbalance",
                       "disc2,disc3", "--json").stdout)
    assert b["amplitude"] == pytest.approx(a["amplitude"], rel=RTOL) and a["revolutions"] == 5.0  # 7/5


# ---- one shaft at ratio 2: it is excited at twice the reference speed


def _single(ratio):
    return assemble(loads_model(single_shaft_toml(speed_ratio=ratio)))


def test_single_shaft_at_ratio_two_steady_state():
    """Ratio 2 at reference speed w is the same rotor as ratio 1 at 2w; its orbit repeats every half turn."""
    two, one = _single(2.0), _single(1.0)
    w = 150.0
    a = steady_state(two, w, unbalance_set(two, ("d",), 1e-4))
    b = steady_state(one, 2 * w, unbalance_set(one, ("d",), 1e-4))
    assert a.revolutions == 0.5 and b.revolutions == 1.0
    assert a.t[-1] == pytest.approx(np.pi / w, rel=1e-15) == b.t[-1]
    assert float(a.amplitude) == pytest.approx(float(b.amplitude), rel=1e-12)
    # One forward turn in the window: the 2x excitation, not 1x.
    ang = np.unwrap(np.arctan2(a.y, a.x))
    assert ang[-1] - ang[0] == pytest.approx(2 * np.pi, rel=1e-9)


def test_single_shaft_at_ratio_two_runup_phase():
    """Phase r (w0 t + alpha t^2 / 2) and gyroscopics r w G: ratio 2 at alpha equals ratio 1 at 2 alpha, exactly."""
    two, one = _single(2.0), _single(1.0)
    a = runup(two, unbalance_set(two, ("d",), 1e-4), speed_end=200.0, alpha=400.0, disc="d")
    b = runup(one, unbalance_set(one, ("d",), 1e-4), speed_end=400.0, alpha=800.0, disc="d")
    assert a.t.size == b.t.size
    scale = np.abs(b.x).max()
    np.testing.assert_allclose(a.x, b.x, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(a.y, b.y, rtol=0, atol=1e-12 * scale)
    # ... and it differs from the same shaft run at ratio 1 (the 1x excitation).
    c = runup(one, unbalance_set(one, ("d",), 1e-4), speed_end=200.0, alpha=400.0, disc="d")
    assert np.abs(c.radius).max() < 0.5 * np.abs(a.radius).max()


def test_single_shaft_at_ratio_two_on_the_command_line(tmp_path):
    two, one = tmp_path / "two.toml", tmp_path / "one.toml"
    two.write_text(single_shaft_toml(speed_ratio=2.0))
    one.write_text(single_shaft_toml(speed_ratio=1.0))
    a = json.loads(run("runup", "--model", str(two), "--speed-end", "200", "--alpha", "400", "--json").stdout)
    b = json.loads(run("runup", "--model", str(one), "--speed-end", "400", "--alpha", "800", "--json").stdout)
    assert a["revolutions"] == 0.5 and b["revolutions"] == 1.0  # one revolution of the unbalanced shaft
    assert a["excitation_ratios"] == [2.0] and a["disc"] == "d"
    np.testing.assert_allclose(a["amplitude"], b["amplitude"], rtol=1e-12, atol=1e-12 * max(b["amplitude"]))
    np.testing.assert_allclose(np.array(a["speed"]) * 2, b["speed"], rtol=1e-12)
    s = json.loads(run("steady", "--model", str(two), "--speed", "150", "--json").stdout)
    assert s["revolutions"] == 0.5 and s["orbit"]["t"][-1] == pytest.approx(np.pi / 150)


# ---- the helpers


@pytest.mark.parametrize("ratios,revs", [((1.0, 1.2), 5.0), ((1.2,), 5 / 6), ((2.0,), 0.5), ((1.0, 2.0), 1.0),
                                         ((1.5, 2.5), 2.0), ((2.5, 1.5), 2.0), ((1.2, 1.0, 1.2), 5.0), ((), 1.0),
                                         ((1.0, 0.75, 1.2), 20.0), ((1.0, math.sqrt(2)), 40.0)])
def test_common_period(ratios, revs):
    n = common_period(ratios)
    assert n == pytest.approx(revs, rel=1e-15)
    for r in ratios:  # every frequency completes whole turns in the window (unless quasi-periodic)
        if r != math.sqrt(2):
            assert r * n == pytest.approx(round(r * n), abs=1e-9)


def test_orbit_window_is_the_two_shaft_case():
    assert [orbit_window(r) for r in (1.2, 1.4, 1.6, 1.0, math.pi)] == [5, 5, 5, 1, 40]
    assert common_period([1.0, 1.25]) == orbit_window(1.25) == 4


def test_excitation_ratios_come_from_the_loaded_shafts(paper_rotor, reversed_rotor):
    for r in (paper_rotor, reversed_rotor):
        assert excitation_ratios(r, _ub(r)) == (1.0, 1.2)
        assert excitation_ratios(r, _ub(r, ("disc3", "disc4"))) == (1.2,)
        assert excitation_ratios(r, _ub(r, ("disc1",))) == (1.0,)
        assert excitation_ratios(r, ()) == ()


def test_with_speed_ratio_picks_the_shaft_by_ratio(paper_model):
    for m in (paper_model, reversed_shafts(paper_model)):
        assert m.with_speed_ratio(1.4).shaft("outer").speed_ratio == 1.4
        assert m.with_speed_ratio(1.4).shaft("inner").speed_ratio == 1.0
    both_one = paper_model.with_speed_ratio(1.0)
    with pytest.raises(ParameterError, match=r"shaft must be given: .* this model has 0 \(inner=1, outer=1\)"):
        both_one.with_speed_ratio(1.4)
    assert both_one.with_speed_ratio(1.4, shaft="inner").shaft("inner").speed_ratio == 1.4
    single = loads_model(single_shaft_toml())
    assert single.with_speed_ratio(2.0).shafts[0].speed_ratio == 2.0
    with pytest.raises(ParameterError, match="unknown shaft 'outer'"):
        single.with_speed_ratio(2.0, shaft="outer")


def test_speed_ratio_flag_ambiguity_and_shaft_flag(tmp_path, paper_model):
    p = tmp_path / "ones.toml"
    p.write_text(dump_model(paper_model.with_speed_ratio(1.0)))
    assert_usage_error(run("steady", "--speed", "300", "--model", str(p), "--speed-ratio", "1.3"),
                       "--speed-ratio is ambiguous for this model (speed ratios inner=1, outer=1): name the shaft "
                       "with --shaft NAME")
    a = json.loads(run("steady", "--speed", "300", "--model", str(p), "--stiffness-model", "literal", "--speed-ratio",
                       "1.3", "--shaft", "outer", "--unbalance", "disc2,disc3", "--json").stdout)
    b = json.loads(run("steady", "--speed", "300", "--speed-ratio", "1.3", "--json").stdout)
    assert a["amplitude"] == pytest.approx(b["amplitude"], rel=RTOL)
    assert_usage_error(run("steady", "--speed", "300", "--shaft", "outer"), "--shaft names the shaft --speed-ratio sets")
    assert_usage_error(run("steady", "--speed", "300", "--speed-ratio", "1.3", "--shaft", "middle"),
                       "--shaft: unknown shaft 'middle' (shafts: inner, outer)")


def test_disc_flag(tmp_path):
    d4 = json.loads(run("steady", "--speed", "580", "--disc", "disc4", "--json").stdout)
    d1 = json.loads(run("steady", "--speed", "580", "--json").stdout)
    assert d4["disc"] == "disc4" and d1["disc"] == "disc1" and d4["amplitude"] != d1["amplitude"]
    assert_usage_error(run("runup", "--disc", "disc9"), "--disc: unknown disc 'disc9' (discs: disc1, disc2, disc3, disc4)")
    p = tmp_path / "one.toml"
    p.write_text(single_shaft_toml())
    s = json.loads(run("steady", "--model", str(p), "--speed", "100", "--json").stdout)  # no disc1 in this model
    assert s["disc"] == "d"
    i = json.loads(run("interval", "steady", "--uncertainty", "0.3", "--variables", "shared", "--disc", "disc3",
                       "--json").stdout)
    from msds.uncertainty import RotorProblem, interval_analysis

    ref = interval_analysis(RotorProblem(response="steady", variables="shared", degree=0.3, disc="disc3"), 1)
    assert i["disc"] == "disc3" and i["nominal"] == pytest.approx(float(ref.nominal), rel=1e-12)
    assert i["nominal"] != pytest.approx(json.loads(run("interval", "steady", "--uncertainty", "0.3", "--variables",
                                                        "shared", "--json").stdout)["nominal"], rel=1e-3)
