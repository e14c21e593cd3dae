"""Model files and the model / modes commands."""

import json

import numpy as np
import pytest

from cli_helpers import assert_usage_error, run

from msds._validate import ParameterError
from msds.fe import assemble
from msds.model_file import dump_model, load_model, loads_model


def test_model_file_round_trip(paper_model, tmp_path):
    text = dump_model(paper_model)
    again = loads_model(text)
    assert again == paper_model
    p = tmp_path / "m.toml"
    p.write_text(text)
    a, b = assemble(paper_model), assemble(load_model(p))
    np.testing.assert_array_equal(a.K, b.K)
    np.testing.assert_array_equal(a.M, b.M)


@pytest.mark.parametrize("text,needle", [
    ("shaft = 3", "malformed"),
    ("[[shaft]]\nname='s'\nnodes=[0,1]\nouter_radius=0.01\ncolour='red'", "unknown key"),
    ("[[shaft]]\nname='s'\nnodes=[0,1]", "missing key"),
    ("[[shaft]]\nname='s'\nnodes=[0,1]\nouter_radius=0.01\n[[bearing]]\nkind='magic'\nname='b'", "kind"),
    ("[[shaft]]\nname='s'\nnodes=[0,1]\nouter_radius=0.01\n[[disc]]\nname='d'\nshaft='s'\nnode=7\nmass=1\nId=0\nIp=0",
     "node 7"),
    ("[[shaft]\n", "not valid TOML"),
])
def test_malformed_model_files(text, needle):
    with pytest.raises(ParameterError, match=needle):
        loads_model(text)


def test_model_json_is_complete():
    r = run("model", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    # 7 inner + 5 outer nodes: the paper's 5 + 4 and a node at the inner end of each 40 mm AMB sleeve
    assert len(d["nodes"]) == 12 and len(d["elements"]) == 10 and d["n_dof"] == 48
    assert {"shaft", "z"} <= set(d["nodes"][0])
    assert {"nodes", "length", "outer_radius", "inner_radius", "E", "density", "EI"} <= set(d["elements"][0])
    assert {"node", "mass", "Id", "Ip"} <= set(d["discs"][0])
    kinds = sorted(b["kind"] for b in d["bearings"])
    assert kinds == ["amb", "amb", "amb", "intershaft"]
    assert {"kxx", "kyy", "cxx", "cyy", "nodes"} <= set(d["bearings"][0])
    assert d["speed_ratios"] == {"inner": 1.0, "outer": 1.2}


def test_model_json_rebuilds_the_stiffness(preset_rotor):
    """Rebuild K from the JSON alone with an independent assembly (generated element matrices + bearings)."""
    from msds.generated.beam_element import shaft_stiffness

    d = json.loads(run("model", "--json").stdout)
    n = d["n_dof"]
    K = np.zeros((n, n))
    for e in d["elements"]:
        i = 4 * e["nodes"][0]
        j = 4 * e["nodes"][1]
        ke = shaft_stiffness(e["length"], e["EI"])
        idx = list(range(i, i + 4)) + list(range(j, j + 4))
        K[np.ix_(idx, idx)] += ke
    for b in d["bearings"]:
        if b["kind"] == "intershaft":
            a, c = b["nodes"]
            for comp in (0, 1):
                ia, ic = 4 * a + comp, 4 * c + comp
                K[ia, ia] += b["kxx"]
                K[ic, ic] += b["kxx"]
                K[ia, ic] -= b["kxx"]
                K[ic, ia] -= b["kxx"]
        else:
            (a,) = b["nodes"]
            K[4 * a, 4 * a] += b["kxx"]
            K[4 * a + 1, 4 * a + 1] += b["kyy"]
    np.testing.assert_allclose(K, preset_rotor.K, rtol=1e-12, atol=1e-6)


def test_model_matrices_npz(tmp_path, preset_rotor):
    out = tmp_path / "m.npz"
    r = run("model", "--matrices", str(out))
    assert r.returncode == 0, r.stderr
    z = np.load(out)
    assert set(z.files) == {"M", "K", "C", "G_inner", "G_outer", "disc_dofs", "disc_mass"}
    np.testing.assert_array_equal(z["K"], preset_rotor.K)
    assert z["disc_dofs"].shape == (4, 2) and z["disc_dofs"].dtype.kind == "i"
    np.testing.assert_array_equal(z["disc_dofs"][0], [8, 9])  # disc 1 at inner node 2: x, y
    np.testing.assert_allclose(z["G_inner"] + z["G_inner"].T, 0, atol=0)


def test_modes_json():
    r = run("modes", "--speeds", "0:1200:61", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert len(d["speeds"]) == 61
    row = d["speeds"][10]
    assert row["natural_frequencies"] == sorted(row["natural_frequencies"])
    assert set(row["whirl"]) <= {"forward", "backward"}
    from msds import campbell, critical_speeds
    from msds.fe import assemble
    from msds.presets.paper_rotor import paper_model, paper_stiffness

    api = critical_speeds(campbell(assemble(paper_model(), **paper_stiffness()), np.linspace(0, 1200, 61), n_modes=12))
    got = sorted(c["speed"] for c in d["critical_speeds"])
    assert got == pytest.approx(sorted(c.speed for c in api), rel=1e-9)
    assert "first_bending_critical" in d


def test_modes_with_model_file(tmp_path, paper_model):
    p = tmp_path / "m.toml"
    p.write_text(dump_model(paper_model.with_speed_ratio(1.4)))
    d = json.loads(run("modes", "--model", str(p), "--speeds", "0:600:31", "--json").stdout)
    assert d["speed_ratio"] == pytest.approx(1.4)


@pytest.mark.parametrize("args,needle", [
    (["model", "--preset", "nope"], "--preset"),
    (["modes", "--speed-ratio", "0"], "--speed-ratio"),
    (["modes", "--speed-ratio", "-1"], "--speed-ratio"),
    (["modes", "--speeds", "100:10:5"], "--speeds"),
    (["modes", "--speeds", "abc"], "--speeds"),
    (["model", "--model", "/nonexistent/file.toml"], "does not exist"),
    (["model", "--matrices", "/nonexistent/dir/m.npz"], "--matrices"),
    (["modes", "--stiffness-model", "glue"], "--stiffness-model"),
])
def test_model_cli_bad_input(args, needle):
    assert_usage_error(run(*args), needle)


def test_malformed_and_out_of_range_model_files(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[[shaft]]\nname = 's'\nnodes = [0, 1]\nouter_radius = 0.01\n[[disc]]\nname='d'\nshaft='s'\n"
                   "node=3\nmass=1\nId=0\nIp=0\n")
    r = run("model", "--model", str(bad))
    assert r.returncode == 2 and "node 3" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    bad.write_text("this is = = not toml")
    r = run("model", "--model", str(bad))
    assert r.returncode == 2 and "TOML" in r.stderr
