"""The notebooks as the book shows them: the test session's book build (``book_build`` in conftest.py, every
notebook executed) leaves each notebook executed and its figure data, which must match the reviewed references in
tests/reference (regenerate with tests/regenerate_references.py, from a book build); and one notebook runs
under papermill with its parameters overridden."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from notebook_runs import (NOTEBOOKS, REFERENCE, VOLATILE, book_outputs, data_files, errors, executed_in_book,
                           execute, images)

ROOT = Path(__file__).resolve().parent.parent
#: Relative tolerance on reference numbers (deterministic code; allows BLAS and libm differences).
RTOL = 1e-6
#: RMS tolerance of the image comparison (0-255 grey levels).
IMAGE_RMS = 2.0


@pytest.fixture(scope="session")
def executed(book_build):
    """``run(nb) -> (data folder, executed notebook)`` from the session's book build."""
    data, _ = book_outputs(book_build)
    cache = {}

    def run(nb):
        if nb.stem not in cache:
            cache[nb.stem] = (data, executed_in_book(nb, book_build))
        return cache[nb.stem]

    return run


def _by(prefix):
    return next(n for n in NOTEBOOKS if n.stem.startswith(prefix))


def _close(a, b, path=""):
    """Recursive comparison with RTOL; the atol scales with the magnitude of the reference array."""
    if isinstance(b, dict):
        assert set(a) == set(b), f"{path}: keys differ"
        for k in b:
            if k not in VOLATILE:
                _close(a[k], b[k], f"{path}.{k}")
    elif isinstance(b, list) and b and isinstance(b[0], (list, dict, str)):
        assert len(a) == len(b), f"{path}: lengths differ"
        for i, (x, y) in enumerate(zip(a, b)):
            _close(x, y, f"{path}[{i}]")
    elif isinstance(b, (list, float, int)) and not isinstance(b, bool) or b is None:
        a, b = (np.asarray(np.nan if x is None else x, dtype=float) for x in (a, b))
        scale = np.nanmax(np.abs(b)) if np.any(np.isfinite(b)) else 0.0
        np.testing.assert_allclose(a, b, rtol=RTOL, atol=RTOL * scale, err_msg=path, equal_nan=True)
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


@pytest.mark.notebook
@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[n.stem for n in NOTEBOOKS])
def test_notebook_runs_without_errors(nb, executed):
    _, ex = executed(nb)
    assert errors(ex) == []
    assert any("parameters" in c.get("metadata", {}).get("tags", []) for c in ex["cells"])


@pytest.mark.notebook
@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[n.stem for n in NOTEBOOKS])
def test_notebook_data_matches_reference(nb, executed):
    d, _ = executed(nb)
    ref = REFERENCE / nb.stem
    files = sorted(ref.glob("*.json"))
    assert files, f"no reference data for {nb.stem}; run tests/regenerate_references.py"
    assert [f.name for f in files] == data_files(nb), "the references are not the files the notebook writes"
    for f in files:
        _close(json.loads((d / f.name).read_text()), json.loads(f.read_text()), f.name)


def _pinned_matplotlib():
    req = (ROOT / "requirements.txt").read_text()
    return re.search(r"^matplotlib==(\S+)$", req, re.M).group(1)


@pytest.mark.notebook
@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[n.stem for n in NOTEBOOKS])
def test_notebook_figures_match_reference(nb, executed, tmp_path):
    import matplotlib
    from matplotlib.testing.compare import compare_images

    if matplotlib.__version__ != _pinned_matplotlib():
        pytest.skip(f"matplotlib {matplotlib.__version__} differs from the pinned {_pinned_matplotlib()}: "
                    "images are not comparable")
    _, ex = executed(nb)
    got = images(ex)
    refs = sorted((REFERENCE / nb.stem).glob("fig_*.png"))
    assert len(got) == len(refs), f"{nb.stem}: {len(got)} figures, {len(refs)} references"
    for k, (png, ref) in enumerate(zip(got, refs)):
        actual = tmp_path / f"{nb.stem}_fig_{k:02d}.png"
        actual.write_bytes(png)
        msg = compare_images(str(ref), str(actual), tol=IMAGE_RMS)
        assert msg is None, msg


def test_papermill_overrides_a_notebook_s_parameters(tmp_path):
    """A notebook is a parameterised script: papermill's values replace those of its ``parameters`` cell (here
    notebook 01's quick run over a wider interference range), and its figure data follow them."""
    pytest.importorskip("papermill")
    nb = _by("01_")
    ex = execute(nb, tmp_path, {"delta_max": 0.03e-3})
    assert errors(ex) == []
    assert any("injected-parameters" in c.get("metadata", {}).get("tags", []) for c in ex["cells"])
    delta = np.array(json.loads((tmp_path / "fig3.json").read_text())["delta"])
    assert delta.size == 7 and delta[0] == pytest.approx(0.005e-3) and delta[-1] == pytest.approx(0.03e-3)
    assert len(images(ex)) == len(list((REFERENCE / nb.stem).glob("fig_*.png")))


# ---- physics checks on the figure data (independent of the references)


@pytest.mark.notebook
def test_fig3_data(executed):
    d, _ = executed(_by("01_"))
    data = json.loads((d / "fig3.json").read_text())
    lit = np.array(data["literal pi/64, radial"])
    assert lit[-1] / lit[0] - 1 == pytest.approx(0.16, abs=0.01)  # +16 % over 0.005-0.02 mm
    con = np.array(data["contracted, radial"])
    assert con[-1] / con[0] - 1 == pytest.approx(-0.0022, abs=0.0003)


@pytest.mark.notebook
def test_fig4_data(executed):
    """Fig. 4's claims as the notebook states them: the consistent model sits on the shaft-only bound, the
    printed Eq. (13) far from it; the run-up peak of the preset's reading is the calibrated 580 rad/s."""
    d, _ = executed(_by("03_"))
    data = json.loads((d / "fig4.json").read_text())
    lo = np.array(data["lower bound: shaft only"])
    con = np.array(data["consistent (contracted section)"])
    lit = np.array(data["Eq. (13) as printed (the preset's reading)"])
    assert np.abs(con / lo - 1).max() < 0.01  # consistent: within 1 % of the shaft-only bound
    assert np.abs(lit / lo - 1).max() > 0.2   # literal pi/64: far from it
    assert data["peaks"]["Eq. (13) as printed (the preset's reading)"][0] == pytest.approx(580.0, rel=0.01)
    assert data["inside"]["consistent (contracted section)"] > 0.95 > data["inside"][
        "Eq. (13) as printed (the preset's reading)"]


@pytest.mark.notebook
def test_interval_notebooks_data(executed):
    """The statements of notebooks 4-6 hold for the numbers they compute."""
    d4, _ = executed(_by("04_"))
    f = json.loads((d4 / "fig5_7.json").read_text())
    lp = np.array(f["lambda"]["peak"])
    assert np.all(np.diff(lp) > 0)                 # lambda grows with the uncertain degree
    assert 0.8 < f["power"]["peak"][1] < 1.6       # roughly like a power of the degree
    for target in ("envelope", "trace"):           # the other readings are wider on the same run-ups
        assert np.all(np.array(f["lambda"][target]) >= lp - 1e-12)
    assert max(f["validation"]) < 0.05             # Chebyshev within 5 % of the band of a full-model scan
    d5, _ = executed(_by("05_"))
    c8 = json.loads((d5 / "fig8.json").read_text())["cases"]
    assert c8["fig8a"]["lam"] == pytest.approx(c8["fig8b"]["lam"], rel=1e-9)  # independent of e: linear model
    assert c8["fig8c"]["lam"] == pytest.approx(c8["fig8d"]["lam"], rel=1e-9)
    assert c8["fig8b"]["exceeds_gap"] and not c8["fig8a"]["exceeds_gap"]     # e = 2e-3 m leaves the air gap
    d6, _ = executed(_by("06_"))
    c9 = json.loads((d6 / "fig9.json").read_text())["cases"]
    assert [c9[k]["period_revolutions"] for k in ("fig9a", "fig9b", "fig9c")] == [5, 5, 5]
    beats = [c9[k]["beat_revolutions"] for k in ("fig9a", "fig9b", "fig9c")]
    assert beats == pytest.approx([5.0, 2.5, 5 / 3])                          # the beat shortens with r_u
    tr = [c9[k]["trace"] for k in ("fig9a", "fig9b", "fig9c")]                # read off the time traces:
    rev = 2 * np.pi / 580.0
    assert [t["period"] / rev for t in tr] == pytest.approx([5, 5, 5], rel=1e-12)   # x repeats after 5 revolutions,
    assert [t["beat"] / rev for t in tr] == pytest.approx(beats, rel=1e-12)         # its radius after the beat
    assert np.all(np.diff([t["outer_period"] for t in tr]) < 0)                     # the outer period shortens


# ---- notebook 09: the qualitative statements of its prose hold for the numbers it computes (so that a change of
# the preset that makes the prose wrong fails here), on the book's run, as its reference check


@pytest.fixture(scope="module")
def beyond(executed):
    d, ex = executed(_by("09_"))
    assert any("parameters" in c.get("metadata", {}).get("tags", []) for c in ex["cells"])
    return json.loads((d / "beyond.json").read_text())


@pytest.mark.notebook
def test_sensitivity_statements(beyond):
    s = beyond["sensitivity"]
    S, T = np.array(s["first_order"]), np.array(s["total"])
    assert np.all(T >= S - 1e-9) and abs(S.sum()) <= 1 + 1e-9                # indices of a variance decomposition
    # "AMB 3, on the outer shaft far from disc 1's mode, hardly matters": least variance and least strain energy
    assert np.argmin(T) == 2 and T[2] < 0.01 and np.argmin(s["energy_shares"]) == 2
    # The sampling check runs on the full model over its own speed range; compare with the surrogate's indices
    # over that range. Jansen's estimators have a standard error of order 1/sqrt(n) (n = 256 in the book's run:
    # 0.0625), so the tolerance is 1.5/sqrt(n): a smoke test of the estimator, not a validation of the indices
    # (tests/test_sensitivity.py checks those against closed forms and against n = 512).
    tol = 1.5 / np.sqrt(s["n_jansen"])
    np.testing.assert_allclose(s["jansen_total"], s["check_total"], atol=tol)
    np.testing.assert_allclose(s["jansen_first_order"], s["check_first_order"], atol=tol)


@pytest.mark.notebook
def test_distribution_statements(beyond):
    d = beyond["distributions"]
    lo, hi = d["interval"]
    for kind in ("uniform", "truncnorm"):
        q = d[kind]["quantiles_change"]
        assert lo <= q[0] < 0 < q[2] <= hi                                   # the interval is the envelope
    tn, un = d["truncnorm"]["quantiles_change"], d["uniform"]["quantiles_change"]
    assert tn[2] - tn[0] < un[2] - un[0] < hi - lo


@pytest.mark.notebook
def test_model_form_loosening_and_stability_statements(beyond):
    t = beyond["timoshenko"]
    assert np.all(np.array(t["frequencies_t"]) < np.array(t["frequencies_eb"]))  # "shear lowers every frequency"
    lo = beyond["loosening"]
    assert all(lo[k]["band_share"] < 0.25 for k in ("amb1", "amb2", "amb3"))  # "only a small part of the band"
    assert lo["amb3"]["opens_low"] < 1500.0 < lo["amb3"]["opens"]            # opens inside the run-up at the low end
    st = beyond["stability"]
    assert st["preset"]["lowest_log_decrement"] > 0 and st["preset"]["kp_over_limit"] > 1
    lowest = np.array([[np.nan if x is None else x for x in row] for row in st["lowest"]])
    assert np.all(lowest[np.isfinite(lowest)] > 0)                           # "stable everywhere" on the map
    assert all(q > 0 for q in st["q_threshold"].values())
