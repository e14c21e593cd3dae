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
