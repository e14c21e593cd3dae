"""The model-files page: its textbook file is right, and it documents every key the reader accepts."""

import re
from pathlib import Path

import numpy as np
import pytest

import msds
from msds import model_file as mf

PAGE = (Path(__file__).resolve().parent.parent / "book" / "model_files.md").read_text()


def _textbook():
    return re.search(r'textbook = """\\\n(.*?)"""', PAGE, re.S).group(1)


def test_the_textbook_rotor_matches_friswell_example_5_9_1():
    """The page's file is the rotor of tests/test_model.py::test_friswell_example_5_9_1 (ROSS values)."""
    from test_model import single_shaft

    model = msds.loads_model(_textbook(), source="textbook.toml")
    ref = single_shaft()
    a, b = msds.assemble(model), msds.assemble(ref)
    np.testing.assert_allclose(a.M, b.M, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(a.K, b.K, rtol=1e-12, atol=1e-6)
    w = msds.modes(a, 0.0, n_modes=6).natural_frequencies
    ross = np.array([86.65811435, 86.65811435, 274.31285391, 274.31285391, 716.78631221, 716.78631221])
    assert np.all(np.abs(w / ross - 1) < 0.005)


def test_the_page_documents_every_key():
    keys = set(mf._MATERIAL) | set(mf._TOP) | set(mf._AMB_PHYSICS)
    for group in (mf._SHAFT, mf._DISC_MASS, mf._DISC_GEOMETRY, mf._SLEEVE, mf._AMB_EQ, mf._AMB_PHYS, mf._LINEAR,
                  mf._INTERSHAFT):
        for ks in group:
            keys |= set(ks)
    missing = sorted(k for k in keys if f"`{k}`" not in PAGE and f"`[[{k}]]`" not in PAGE and f"{k} =" not in PAGE)
    assert missing == []
    for needle in ("rotary inertia", "no shear", "Campbell-tracked order", "defaults to 0", "no default material"):
        assert needle in PAGE.replace("**", "").replace("\n", " ").replace("The bore defaults", "defaults")


@pytest.mark.parametrize("kind", ["linear", "amb", "intershaft"])
def test_every_bearing_key_in_its_table(kind):
    """The bearing tables are complete (the page once showed the linear bearing's keys as '...')."""
    groups = {"linear": mf._LINEAR, "amb": mf._AMB_EQ + mf._AMB_PHYS, "intershaft": mf._INTERSHAFT}[kind]
    section = PAGE.split(f'`kind = "{kind}"`', 1)[1].split("`kind = ", 1)[0].split("### ", 1)[0]
    keys = {k for ks in groups for k in ks} - {"kind"}
    assert sorted(k for k in keys if f"`{k}`" not in section) == []


def test_commands_on_the_textbook_file(tmp_path):
    """model, modes, steady and runup on the page's file (a model without the paper's names)."""
    import json

    from cli_helpers import run

    p = tmp_path / "textbook.toml"
    p.write_text(_textbook())
    d = json.loads(run("model", "--model", str(p), "--json").stdout)
    assert d["n_dof"] == 28 and d["speed_ratios"] == {"shaft": 1.0} and [x["name"] for x in d["discs"]] == \
        ["disc1", "disc2"]
    m = json.loads(run("modes", "--model", str(p), "--speeds", "0:400:5", "--n-modes", "6", "--json").stdout)
    ross = [86.65811435, 86.65811435, 274.31285391, 274.31285391, 716.78631221, 716.78631221]
    np.testing.assert_allclose(m["speeds"][0]["natural_frequencies"], ross, rtol=0.005)
    s = json.loads(run("steady", "--model", str(p), "--speed", "300", "--disc", "disc2", "--json").stdout)
    rotor = msds.assemble(msds.loads_model(_textbook()))
    api = msds.steady_state(rotor, 300.0, msds.unbalance_set(rotor, ("disc1", "disc2"), 2e-5), disc="disc2")
    assert s["disc"] == "disc2" and s["amplitude"] == pytest.approx(float(api.amplitude), rel=1e-12)
    r = json.loads(run("runup", "--model", str(p), "--speed-end", "200", "--json").stdout)
    assert r["disc"] == "disc1" and r["excitation_ratios"] == [1.0] and r["revolutions"] == 1.0
    res = msds.runup(rotor, msds.unbalance_set(rotor, ("disc1", "disc2"), 2e-5), speed_end=200.0, disc="disc1",
                     cutoff=1e-9)
    np.testing.assert_allclose(r["amplitude"], msds.envelope(res).amplitude, rtol=1e-12)
    assert r["peak_amplitude"] == pytest.approx(float(res.peak_amplitude), rel=1e-12)
