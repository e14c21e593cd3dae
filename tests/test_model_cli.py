"""Model files and the model / modes commands."""

import json
import math

import numpy as np
import pytest

from cli_helpers import assert_usage_error, run

from msds._validate import ParameterError
from msds.fe import assemble
from msds.model_file import dump_model, load_model, loads_model
from msds.parameters import LinearBearing, MagneticBearing, ShaftBearing


def test_model_file_round_trip(paper_model, tmp_path):
    text = dump_model(paper_model)
    again = loads_model(text)
    assert again == paper_model
    p = tmp_path / "m.toml"
    p.write_text(text)
    a, b = assemble(paper_model), assemble(load_model(p))
    np.testing.assert_array_equal(a.K, b.K)
    np.testing.assert_array_equal(a.M, b.M)


SHAFT = "[[shaft]]\nname='s'\nnodes=[0,1]\nouter_radius=0.01\nmaterial={E=2e11,nu=0.3,rho=7800}\n"


@pytest.mark.parametrize("text,needle", [
    ("shaft = 3", "m.toml: shaft: must be an array of tables"),
    (SHAFT + "colour='red'", "m.toml: shaft[0].colour: unknown key"),
    ("[[shaft]]\nname='s'\nnodes=[0,1]\nmaterial={E=2e11,nu=0.3,rho=7800}", "m.toml: shaft[0]: missing key outer_radius"),
    ("[[shaft]]\nname='s'\nnodes=[0,1]\nouter_radius=0.01", "m.toml: shaft[0]: missing key material"),
    (SHAFT + "[[bearing]]\nkind='magic'\nname='b'", "m.toml: bearing[0].kind: must be 'amb', 'linear' or 'intershaft'"),
    (SHAFT + "[[disc]]\nname='d'\nshaft='s'\nnode=7\nmass=1\nId=0\nIp=0", "m.toml: disc[0].node: node 7 is outside"),
    ("[[shaft]\n", "m.toml: not valid TOML"),
    (SHAFT.replace("outer_radius", "outer_radus"), "m.toml: shaft[0].outer_radus: unknown key (did you mean 'outer_radius'?)"),
    (SHAFT + "[[disc]]\nname='d'\nshaft='s'\nnode=1\nmas=1\nId=0\nIp=0", "m.toml: disc[0].mas: unknown key (did you mean 'mass'?)"),
    (SHAFT + "[[discs]]\nname='d'", "m.toml: discs: unknown key (did you mean 'disc'?)"),
    (SHAFT + "[[disc]]\nname='d'\nshaft='s'\nnode=true\nmass=1\nId=0\nIp=0", "m.toml: disc[0].node: must be an integer"),
    (SHAFT + "[[disc]]\nname='d'\nshaft='s'\nnode=1\nmass='a'\nId=0\nIp=0", "m.toml: disc[0].mass: must be a number, got a string"),
    (SHAFT + "[[disc]]\nname='d'\nshaft='s'\nnode=1\nmass=true\nId=0\nIp=0", "m.toml: disc[0].mass: must be a number, got a boolean"),
    (SHAFT + "[[disc]]\nname='d'\nshaft='t'\nnode=1\nmass=1\nId=0\nIp=0", "m.toml: disc[0].shaft: unknown shaft 't'"),
    (SHAFT.replace("nodes=[0,1]", "nodes=[0,'a']"), "m.toml: shaft[0].nodes[1]: must be a number, got a string"),
    (SHAFT.replace("nodes=[0,1]", "nodes=[0,inf]"), "m.toml: shaft[0].nodes[1]: must be finite"),
    (SHAFT.replace("rho=7800", "rho=7800, density=1"), "m.toml: shaft[0].material.density: unknown key"),
    (SHAFT.replace("material={E=2e11,nu=0.3,rho=7800}", "material='steel'"), "m.toml: shaft[0].material: must be a table"),
    (SHAFT + "[[sleeve]]\nname='a'\nshaft='s'\nnode=0\nlength=0.04\nouter_radius=0.03\ninterference=1e-5\n"
     "span=[0, 0.5, 1]\nmaterial={E=2e11,nu=0.3,rho=7800}", "m.toml: sleeve[0].span: must hold 2 numbers, got 3"),
    (SHAFT + "[[disc]]\nname='d'\nshaft='s'\nnode=1\nmass=-1\nId=0\nIp=0", "m.toml: disc[0]: disc 'd' mass must be > 0"),
    (SHAFT + "[[disc]]\nname='d'\nshaft='s'\nnode=2\nmass=1\nId=0\nIp=0", "m.toml: disc[0].node: node 2 is outside shaft 's' (valid 0..1)"),
    (SHAFT + "[[disc]]\nname='d'\nshaft='s'\nnode=1\nmass=nan\nId=0\nIp=0", "m.toml: disc[0].mass: must be finite, got nan"),
    ("x = " + "[" * 3000 + "]" * 3000 + "\n" + SHAFT, "m.toml: nested too deeply"),
    ("a.b.c.d.e.f.g = 1\n" + SHAFT, "m.toml: nested deeper than 6 levels"),
])
def test_malformed_model_files(text, needle):
    """Every message starts with the file and the TOML path of the offending key."""
    with pytest.raises(ParameterError) as info:
        loads_model(text, source="m.toml")
    assert str(info.value).startswith(needle), str(info.value)


def test_oversized_and_undecodable_model_files(tmp_path):
    from msds.model_file import MAX_FILE_BYTES

    big = tmp_path / "big.toml"
    big.write_text("#" * (MAX_FILE_BYTES + 1))
    with pytest.raises(ParameterError, match=r"big\.toml.*bytes.*MAX_FILE_BYTES"):
        load_model(big)
    latin = tmp_path / "latin.toml"
    latin.write_bytes(SHAFT.encode() + "name2 = 'caf\xe9'".encode("latin-1"))
    with pytest.raises(ParameterError, match=r"latin\.toml.*not UTF-8.*0xe9"):
        load_model(latin)
    with pytest.raises(ParameterError, match="is not a file"):
        load_model(tmp_path)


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
    z = np.load(out)  # no pickles: every array, the names and the README included, is plain
    assert set(z.files) == {"M", "K", "C", "G_inner", "G_outer", "disc_dofs", "disc_mass", "disc_names",
                            "shaft_names", "speed_ratios", "README"}
    np.testing.assert_array_equal(z["K"], preset_rotor.K)
    assert z["disc_dofs"].shape == (4, 2) and z["disc_dofs"].dtype.kind == "i"
    np.testing.assert_array_equal(z["disc_dofs"][0], [8, 9])  # disc 1 at inner node 2: x, y
    np.testing.assert_allclose(z["G_inner"] + z["G_inner"].T, 0, atol=0)
    assert list(z["shaft_names"]) == ["inner", "outer"] and list(z["speed_ratios"]) == [1.0, 1.2]
    assert list(z["disc_names"]) == ["disc1", "disc2", "disc3", "disc4"]
    readme = " ".join(z["README"])
    assert "per unit of its OWN spin speed" in readme and "speed_ratios[s]" in readme
    # The stated convention rebuilds the solver's gyroscopic matrix at 580 rad/s exactly.
    G = sum(ratio * z[f"G_{name}"] for name, ratio in zip(z["shaft_names"], z["speed_ratios"]))
    np.testing.assert_allclose(580.0 * G, preset_rotor.gyroscopic(580.0), rtol=0, atol=0)


def test_model_matrices_npz_write_errors(tmp_path):
    folder = tmp_path / "d.npz"
    folder.mkdir()
    assert_usage_error(run("model", "--matrices", str(folder)), "is a folder")
    # /proc refuses new files even to root (a read-only folder would not stop root).
    assert_usage_error(run("model", "--matrices", "/proc/msds-m.npz"), "--matrices: cannot write '/proc/msds-m.npz'")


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
    bad.write_text(SHAFT + "[[disc]]\nname='d'\nshaft='s'\nnode=3\nmass=1\nId=0\nIp=0\n")
    assert_usage_error(run("model", "--model", str(bad)), f"{bad}: disc[0].node: node 3 is outside shaft 's'")
    bad.write_text("this is = = not toml")
    assert_usage_error(run("model", "--model", str(bad)), f"{bad}: not valid TOML")


def test_geometry_disc_from_a_file_is_the_annulus():
    """A disc given by density, thickness and radii in the file: m = rho pi (ro^2 - ri^2) t, Ip = m (ro^2 + ri^2) / 2,
    Id = m (3 (ro^2 + ri^2) + t^2) / 12 (a uniform annulus), with every length in metres as the file states."""
    rho, t, ro, ri = 7800.0, 0.03, 0.1, 0.02
    (d,) = loads_model(SHAFT + f"[[disc]]\nname='d'\nshaft='s'\nnode=1\ndensity={rho}\nthickness={t}\n"
                               f"outer_radius={ro}\ninner_radius={ri}\n").discs
    m = rho * math.pi * (ro**2 - ri**2) * t
    assert d.mass == pytest.approx(m, rel=1e-12)
    assert d.Ip == pytest.approx(m / 2 * (ro**2 + ri**2), rel=1e-12)
    assert d.Id == pytest.approx(m / 12 * (3 * (ro**2 + ri**2) + t**2), rel=1e-12)


TWO = SHAFT + SHAFT.replace("name='s'", "name='t'")


@pytest.mark.parametrize("table,built", [
    ("kind='linear'\nname='b'\nshaft='s'\nnode=0\nkxx=1e6\nkyy=2e6\ncxx=10\ncyy=20\nkxy=3e5\nkyx=-4e5\ncxy=5\ncyx=-6",
     LinearBearing("b", "s", 0, kxx=1e6, kyy=2e6, cxx=10.0, cyy=20.0, kxy=3e5, kyx=-4e5, cxy=5.0, cyx=-6.0)),
    ("kind='amb'\nname='b'\nshaft='s'\nnode=1\nk_eq=1.6e6\nc_eq=1.7e3", MagneticBearing("b", "s", 1, 1.6e6, 1.7e3)),
    ("kind='amb'\nname='b'\nshaft='s'\nnode=1\nair_gap=4e-4\npole_area=4e-4\nturns=300\nbias_current=2.5\n"
     "sensor_gain=1.7e4\namplifier_gain=0.7\nkp=2.0\nkd=6e-4\npole_half_angle=0.3",
     MagneticBearing.from_physics("b", "s", 1, air_gap=4e-4, pole_area=4e-4, turns=300.0, bias_current=2.5,
                                  sensor_gain=1.7e4, amplifier_gain=0.7, kp=2.0, kd=6e-4, pole_half_angle=0.3)),
    ("kind='intershaft'\nname='b'\nshaft_a='s'\nnode_a=1\nshaft_b='t'\nnode_b=0\nk=5e7\nc=200",
     ShaftBearing("b", "s", 1, "t", 0, 5e7, 200.0)),
])
def test_every_bearing_value_in_a_file_is_read(table, built):
    """Each bearing kind with every optional value away from its default equals the one built in Python."""
    (b,) = loads_model(TWO + "[[bearing]]\n" + table + "\n").bearings
    assert b == built


def test_model_json_of_a_file_is_in_si_units(tmp_path):
    """``model --json`` of a file: each element's E, density and EI = E pi (ro^4 - ri^4) / 4 (a tube), and an
    anisotropic, cross-coupled bearing's eight coefficients, exactly as the file gives them."""
    p = tmp_path / "m.toml"
    p.write_text(SHAFT.replace("outer_radius=0.01", "outer_radius=0.01\ninner_radius=0.004")
                 + "[[bearing]]\nkind='linear'\nname='b'\nshaft='s'\nnode=1\nkxx=1e6\nkyy=2e6\ncxx=10\ncyy=20\n"
                 "kxy=3e5\nkyx=-4e5\ncxy=5\ncyx=-6\n")
    d = json.loads(run("model", "--model", p, "--json").stdout)
    (e,) = d["elements"]
    assert (e["E"], e["density"], e["outer_radius"], e["inner_radius"]) == (2e11, 7800.0, 0.01, 0.004)
    assert e["EI"] == pytest.approx(2e11 * math.pi / 4 * (0.01**4 - 0.004**4), rel=1e-12)
    (b,) = d["bearings"]
    assert {k: b[k] for k in ("kxx", "kyy", "cxx", "cyy", "kxy", "kyx", "cxy", "cyx")} == dict(
        kxx=1e6, kyy=2e6, cxx=10.0, cyy=20.0, kxy=3e5, kyx=-4e5, cxy=5.0, cyx=-6.0)
    assert b["nodes"] == [1]


def test_model_json_disc_nodes_are_global(paper_model):
    """A disc's "node" indexes the JSON's own node list (global), on the disc's shaft and at its node there: the
    outer shaft's discs are not at the inner shaft's node of the same local number."""
    d = json.loads(run("model", "--json").stdout)
    for disc, x in zip(d["discs"], paper_model.discs, strict=True):
        node = d["nodes"][disc["node"]]
        assert (node["shaft"], node["shaft_node"]) == (x.shaft, x.node), disc["name"]
    assert {x.shaft for x in paper_model.discs} == {"inner", "outer"}


def test_speed_ratio_sets_the_shaft_named():
    """--shaft picks the shaft --speed-ratio sets, even the one the default would not (the inner shaft)."""
    d = json.loads(run("model", "--speed-ratio", "1.5", "--shaft", "inner", "--json").stdout)
    assert d["speed_ratios"] == {"inner": 1.5, "outer": 1.2}
    assert json.loads(run("model", "--speed-ratio", "1.5", "--json").stdout)["speed_ratios"] == {"inner": 1.0,
                                                                                               "outer": 1.5}
