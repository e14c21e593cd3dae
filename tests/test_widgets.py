"""The explorers' callbacks: set control values, check the data behind the figure."""

import numpy as np
import pytest

pytest.importorskip("ipywidgets")

from msds import widgets as w  # noqa: E402
from msds.fit import InterferenceFit, fit_state  # noqa: E402


def test_interference_explorer_follows_its_controls():
    e = w.interference_explorer()
    png0 = e.image.value
    e.controls["delta_um"].value = 10.0
    assert e.data["contact_pressure"] == pytest.approx(float(fit_state(InterferenceFit(delta=1e-5)).contact_pressure))
    assert e.image.value != png0
    e.controls["reading"].value = "diametral"
    assert e.data["contact_pressure"] == pytest.approx(float(fit_state(InterferenceFit(delta=1e-5)).contact_pressure) / 2)
    e.controls["sleeve_mm"].value = 14.0  # c close to b: still valid
    assert e.data["K_i"]["bonded"] > e.data["K_i"]["shaft"]


def test_campbell_explorer_matches_the_solver():
    from msds.fe import assemble
    from msds.presets.paper_rotor import paper_model, paper_stiffness
    from msds.solvers import campbell, critical_speeds

    e = w.campbell_explorer()
    e.controls["ratio"].value = 1.5
    e.controls["kp"].value = 2.0
    v = e.values()
    model = paper_model({"amb_kp": 2.0, "amb_kd": v["kd_ms"] * 1e-3, "intershaft_k": 10 ** v["log_kisb"],
                         "speed_ratio": 1.5})
    crit = critical_speeds(campbell(assemble(model, **paper_stiffness()), np.linspace(0, 1500, 31), n_modes=8),
                           forward_only=True)
    assert [c["speed"] for c in e.data["criticals"]] == pytest.approx([c.speed for c in crit])
    assert e.data["k_eq"] == pytest.approx(model.bearings[0].k_eq)


def test_orbit_explorer_lambda_independent_of_eccentricity():
    e = w.orbit_explorer()
    lam0, z0 = e.data["lambda"], e.data["amplitude"]
    e.controls["log_e"].value = np.log10(2e-4) + 1.0
    assert e.data["lambda"] == pytest.approx(lam0, rel=1e-9)
    assert e.data["amplitude"] == pytest.approx(10 * z0, rel=1e-9)
    e.controls["unbalance"].value = "discs 1, 2 and 3"
    x, y = np.array(e.data["x"]), np.array(e.data["y"])
    assert np.ptp(np.hypot(x, y)) > 0.05 * np.hypot(x, y).max()  # two frequencies: a ring, not a circle


def test_runup_explorer_band_and_progress():
    e = w.runup_explorer()
    seen = []
    e.progress.observe(lambda ch: seen.append(ch["new"]), names="value")
    e.controls["degree"].value = 0.3
    lo, nom, hi = (np.array(e.data[k]) for k in ("lower", "nominal", "upper"))
    assert np.all(lo <= nom + 1e-15) and np.all(nom <= hi + 1e-15)
    assert e.data["evaluations"] == 28
    assert len(seen) > 10 and seen[-1] == 1.0  # the bar moved during the computation


def test_invalid_input_shows_in_status_not_as_an_exception():
    e = w.interference_explorer()
    e.controls["sleeve_mm"].min = 5.0
    e.controls["sleeve_mm"].value = 10.0  # smaller than the 12.5 mm shaft
    assert "invalid input" in e.status.value and "sleeve_outer_radius" in e.status.value


def test_static_snapshot_in_the_mime_bundle():
    data, _ = w.interference_explorer()._repr_mimebundle_()
    assert {"image/png", "application/vnd.jupyter.widget-view+json"} <= set(data)
