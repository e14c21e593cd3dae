"""The explorers' callbacks: set control values, check the data behind the figure.

Timings stay out of the assertions (benchmarks/bench_widgets.py measures them)."""

import numpy as np
import pytest

pytest.importorskip("ipywidgets")

import ipywidgets as W  # noqa: E402
from matplotlib.text import Text  # noqa: E402

from msds import widgets as w  # noqa: E402
from msds.fit import InterferenceFit, fit_state  # noqa: E402

#: The run-up explorer's order in the tests: 28 run-ups per batch instead of 126.
RUNUP_ORDER = 2


@pytest.fixture(scope="module")
def runup():
    return w.runup_explorer(order=RUNUP_ORDER)


def _extremes(c):
    """Values to visit for a control: both ends of a slider, every option of a menu."""
    if isinstance(c, W.FloatLogSlider):
        return [c.base ** c.min, c.base ** c.max]
    if isinstance(c, (W.FloatSlider, W.IntSlider)):
        return [c.min, c.max]
    if isinstance(c, (W.Dropdown, W.SelectionSlider)):
        return [v for _, v in c._options_full] if hasattr(c, "_options_full") else list(c.options)
    return []


def _visit_extremes(e):
    """Move every control of ``e`` to each extreme in turn (back to its start after each); return what failed."""
    failed = []
    for name, c in e.controls.items():
        start = c.value
        for x in _extremes(c):
            if x == start:
                continue
            before = dict(e.data)
            c.value = x
            if "invalid input" in e.status.value:
                failed.append(f"{name}={x!r}: {e.status.value}")
            elif e.data == before:
                failed.append(f"{name}={x!r}: the data did not change")
        c.value = start
    return failed


# ---------------------------------------------------------------- every explorer


@pytest.mark.parametrize("name", ["interference_explorer", "campbell_explorer", "orbit_explorer"])
def test_extreme_control_values_update_and_change_the_data(name):
    e = getattr(w, name)()
    assert _visit_extremes(e) == []


def test_runup_extreme_control_values(runup):
    assert _visit_extremes(runup) == []


@pytest.mark.parametrize("name", ["interference_explorer", "campbell_explorer", "orbit_explorer"])
def test_figure_text_is_legible_and_the_figure_fits_a_phone(name):
    e = getattr(w, name)()
    _check_figure(e)


def test_runup_figure_text_is_legible(runup):
    _check_figure(runup)


def _check_figure(e):
    assert e.fig.get_figwidth() <= 5.5
    small = [(t.get_text(), t.get_fontsize()) for t in e.fig.findobj(Text)
             if t.get_visible() and t.get_text().strip() and t.get_fontsize() < 10]
    assert small == []
    from PIL import Image
    import io

    with Image.open(io.BytesIO(e.image.value)) as im:
        assert im.info["dpi"][0] == pytest.approx(e.fig.dpi, abs=0.5)  # the book's legibility check reads it
        assert im.size[0] == round(e.fig.get_figwidth() * e.fig.dpi)


def test_invalid_input_shows_in_status_not_as_an_exception():
    e = w.interference_explorer()
    e.controls["sleeve_mm"].min = 5.0
    e.controls["sleeve_mm"].value = 10.0  # smaller than the 12.5 mm shaft
    assert "invalid input" in e.status.value and "sleeve_outer_radius" in e.status.value


def test_static_snapshot_in_the_mime_bundle():
    data, _ = w.interference_explorer()._repr_mimebundle_()
    assert {"image/png", "application/vnd.jupyter.widget-view+json"} <= set(data)


@pytest.mark.parametrize("name", ["interference_explorer", "campbell_explorer", "orbit_explorer"])
def test_texts_fit_where_they_are_shown(name):
    e = getattr(w, name)()
    static = e.caption()._repr_mimebundle_()[0]
    live = e.widget.children[0].value
    # The book shows the caption's text/html; the dashboard and Jupyter show the widget (empty caption).
    assert "What to notice" in static["text/html"] and e.caption().live == ""
    for word in ("slider", "move ", "Move ", "drag"):
        assert word not in static["text/html"]
    assert "static" not in live and "picture" not in live
    assert "What to notice" in e.widget.children[-1].value


def test_notices_state_numbers_the_explorers_compute(runup):
    """The "what to notice" lines type no number: each is read off the explorer's first update."""
    import re

    e = w.interference_explorer()
    for _, _, title in w._FIT_MODELS:
        x = e.data["curves"][title][-1]  # at the largest interference drawn
        assert f"{x:+.1f} %" in e.notice or f"{x:+.0f} %" in e.notice
    assert e.notice in e.widget.children[-1].value and e.notice in e.caption().static
    o = w.orbit_explorer()
    e0 = o.controls["eccentricity"].value
    e_gap, e_nom = (float(x) for x in re.findall(r"from e = (\S+) m on", o.notice))
    assert e_gap < e_nom  # some sample's journal reaches the gap before the nominal one does
    for factor, exceeds in ((0.97, False), (1.03, True)):  # the notice's eccentricities, to their two digits
        o.controls["eccentricity"].value = factor * e_gap
        assert o.data["exceeds_air_gap"] is exceeds and o.data["journal_worst"] in o.notice
        o.controls["eccentricity"].value = factor * e_nom
        assert (o.data["journal_nominal_max"] > o.data["air_gap"]) is exceeds
    o.controls["eccentricity"].value = e0
    v0 = runup.values()
    for name, x in (("alpha", 500), ("model", "literal"), ("degree", 0.6)):  # the initial state
        runup.controls[name].value = x
    d = runup.data
    widest = d["speed"][int(np.argmax(np.subtract(d["upper"], d["lower"])))]
    assert f"widest at {widest:.0f} rad/s, by the envelope's peak ({d['peak_speed']:.0f} rad/s" in runup.notice
    for name, x in v0.items():
        runup.controls[name].value = x


def test_notebook_intro_has_a_text_for_each_place():
    note = w.dashboard_intro()
    static = note._repr_mimebundle_()[0]["text/html"]
    assert "static" not in note.live and "picture" not in note.live
    assert "slider" not in static.lower() and "dashboard.sh" in static


# ---------------------------------------------------------------- interference


def test_interference_explorer_follows_its_controls():
    e = w.interference_explorer()
    png0 = e.image.value
    e.controls["delta_um"].value = 10.0
    assert e.data["contact_pressure"] == pytest.approx(float(fit_state(InterferenceFit(delta=1e-5)).contact_pressure))
    assert e.image.value != png0
    e.controls["reading"].value = "diametral"
    p = float(fit_state(InterferenceFit(delta=1e-5)).contact_pressure)
    assert e.data["contact_pressure"] == pytest.approx(p / 2)
    e.controls["sleeve_mm"].value = 25.0
    assert e.data["K_i"]["bonded"] > e.data["K_i"]["shaft"]


def test_interference_change_is_visible_on_each_models_own_axis():
    """15 -> 5 um moves every reading's mark by a sizeable part of its own axis (issue 12: it used to be
    flattened by the -93 % line of the pi/64 section), and the stresses scale with delta."""
    e = w.interference_explorer()
    hi = dict(e.data["percent_change"])
    s_hi = np.array(e.data["stress"]["sigma_theta_sleeve"])
    e.controls["delta_um"].value = 5.0
    lo = e.data["percent_change"]
    for ax, title in zip(e.k_axes, hi):
        y0, y1 = ax.get_ylim()
        assert abs(hi[title] - lo[title]) > 0.15 * (y1 - y0), title
        assert np.array(e.data["curves"][title])[0] == pytest.approx(0.0, abs=1e-9)  # from delta = 0
    assert np.array(e.data["stress"]["sigma_theta_sleeve"]) == pytest.approx(s_hi / 3)
    assert e.data["stress"]["sigma_r_shaft"][-1] == pytest.approx(-e.data["contact_pressure"])


# ---------------------------------------------------------------- campbell


def test_campbell_explorer_matches_the_solver():
    from msds.fe import assemble
    from msds.presets.paper_rotor import paper_model, paper_stiffness
    from msds.solvers import campbell, critical_speeds

    e = w.campbell_explorer()
    e.controls["ratio"].value = 1.5
    e.controls["kp"].value = 2.0
    v = e.values()
    # the full assembly at the new ratio, not the explorer's shortcut (the cached rotor with a new ratio)
    model = paper_model({"amb_kp": 2.0, "amb_kd": v["kd_ms"] * 1e-3, "intershaft_k": 10 ** v["log_kisb"],
                         "speed_ratio": 1.5})
    cmp = campbell(assemble(model, **paper_stiffness()), e.speeds, n_modes=8)
    crit = critical_speeds(cmp, order="forward-first")
    assert [c["speed"] for c in e.data["criticals"]] == pytest.approx([c.speed for c in crit])
    assert np.array(e.data["frequencies"]) == pytest.approx(cmp.frequencies)
    assert e.data["k_eq"] == pytest.approx(model.bearings[0].k_eq)


def test_campbell_labels_forward_and_backward_criticals():
    e = w.campbell_explorer()
    whirl = [c["whirl"] for c in e.data["criticals"]]
    assert "forward" in whirl and "backward" in whirl
    assert whirl == sorted(whirl, key=lambda x: x != "forward")  # forward first
    fwd_inner = [c["speed"] for c in e.data["criticals"] if c["whirl"] == "forward" and "inner" in c["shafts"]]
    assert e.data["forward_inner"] == pytest.approx(fwd_inner) and fwd_inner
    shown = sorted(t.get_text() for t in e.labels if t.get_visible())
    assert shown == sorted(f"{x:.0f}" for x in fwd_inner)


# ---------------------------------------------------------------- orbit


def test_orbit_explorer_lambda_independent_of_eccentricity():
    e = w.orbit_explorer()
    lam0, z0 = e.data["lambda"], e.data["amplitude"]
    e.controls["eccentricity"].value = 10 * e.controls["eccentricity"].value
    assert e.data["lambda"] == pytest.approx(lam0, rel=1e-9)
    assert e.data["amplitude"] == pytest.approx(10 * z0, rel=1e-9)
    e.controls["unbalance"].value = "discs 1, 2 and 3"
    x, y = np.array(e.data["x"]), np.array(e.data["y"])
    assert np.ptp(np.hypot(x, y)) > 0.05 * np.hypot(x, y).max()  # two frequencies: a ring, not a circle


def test_orbit_explorer_equals_the_interval_analysis_of_the_problem():
    """The explorer's shortcuts (unit eccentricity, cached and vectorised factors, one batch) give the
    interval analysis of the RotorProblem as the library computes it."""
    from msds.solvers.harmonic import steady_state
    from msds.uncertainty import RotorProblem, interval_analysis

    e = w.orbit_explorer()
    e.controls["speed"].value = 700.0
    e.controls["degree"].value = 0.4
    e.controls["unbalance"].value = "discs 1, 2 and 3"
    v = e.values()
    prob = RotorProblem(response="steady", variables="fits", degree=0.4, stiffness_model="literal",
                        unbalance=("disc1", "disc2", "disc3"), eccentricity=v["eccentricity"], speed=700.0,
                        speed_ratio=v["ratio"])
    res = interval_analysis(prob, prob.r)
    assert e.data["amplitude"] == pytest.approx(float(res.nominal), rel=1e-9)
    assert (e.data["lower"], e.data["upper"]) == pytest.approx((float(res.lower), float(res.upper)), rel=1e-9)
    x = np.random.default_rng(1).uniform(-1, 1, (5, 3))
    assert w._sleeve_factors(prob, x) == pytest.approx(prob.factors(x), rel=1e-12)
    rotor = prob.rotor()
    i = int(np.argmin(np.abs(e.curve_speeds - 500.0)))
    z = steady_state(rotor, e.curve_speeds[i], prob.unbalances(rotor)).amplitude
    assert e.data["curve_amplitude"][i] == pytest.approx(float(z), rel=1e-9)


def test_orbit_warns_when_a_journal_exceeds_the_air_gap():
    """The air gap limits the AMBs' journals, not disc 1: the warning reads the journals' largest radii over the
    box's samples.  At e = 2e-3 m (unbalance on discs 1 and 2) AMB 2's journal moves farther than the gap; with the
    unbalance on discs 3 and 4 at e = 2.5e-4 m disc 1's orbit is larger than the gap but no journal reaches it, so
    there is no warning.  The dashed orbit drawn is the deterministic orbit of the worst journal, checked against
    the harmonic response at that AMB's node."""
    from msds.parameters import MagneticBearing
    from msds.presets import load_preset
    from msds.solvers.harmonic import common_period, excitation_ratios, harmonic_response, orbit_maximum

    e = w.orbit_explorer()
    gap = load_preset()["assumptions"]["amb_air_gap"]["value"]
    e.controls["eccentricity"].value = 2e-5
    assert not e.data["exceeds_air_gap"] and "warning" not in e.status.value
    e.controls["eccentricity"].value = 2e-3
    assert e.data["journal_max"]["AMB2"] > gap and e.data["exceeds_air_gap"] and e.data["journal_worst"] == "AMB2"
    assert e.data["gap_fraction"] == pytest.approx(e.data["journal_max"]["AMB2"] / gap, rel=1e-12)
    assert "warning" in e.status.value and "AMB2" in e.status.value and "air gap" in e.status.value
    assert e.orbit_note.get_text() and e.gap_circle.get_visible()
    assert "air gap" in e.caption().static
    # The drawn journal orbit: the nominal rotor's at AMB 2's node, independently looked up.
    prob = e._problem(e.values(), e.values()["ratio"], e.values()["model"], 0.5)
    rotor = prob.rotor()
    b = next(b for b in rotor.model.bearings if isinstance(b, MagneticBearing) and b.name == "AMB2")
    node = rotor.dofs.node_offset[rotor.dofs.shaft_names.index(b.shaft)] + b.node
    ub = prob.unbalances(rotor)
    speed = e.values()["speed"]
    resp = harmonic_response(rotor, np.array([speed]), ub)
    X = np.stack([Q[0, 4 * node] for _, Q in resp.values()])
    Y = np.stack([Q[0, 4 * node + 1] for _, Q in resp.values()])
    revs = common_period(excitation_ratios(rotor, ub))
    r_nom = 2e-3 * float(orbit_maximum(X, Y, [float(Om[0]) for Om, _ in resp.values()], 2 * np.pi * revs / speed))
    jx, jy = e.journal.get_data()
    assert 1e-6 * np.hypot(jx, jy).max() == pytest.approx(r_nom, rel=2e-3)  # the drawn orbit's 64 points a turn
    # The largest over the box's samples (collocation points, nominal, vertices), each sample's sleeves assembled.
    from dataclasses import replace

    from msds.uncertainty import collocation_points, vertices

    Xs = np.vstack([collocation_points(3, e.order + 1), np.zeros((1, 3)), vertices(3)])
    F = replace(prob, degree=e.values()["degree"]).factors(Xs)
    resp = harmonic_response(rotor, np.array([speed]), ub, F)
    X = np.stack([Q[:, 0, 4 * node] for _, Q in resp.values()], axis=-1)
    Y = np.stack([Q[:, 0, 4 * node + 1] for _, Q in resp.values()], axis=-1)
    r_all = 2e-3 * orbit_maximum(X, Y, [float(Om[0]) for Om, _ in resp.values()], 2 * np.pi * revs / speed)
    assert r_all.min() < r_nom < r_all.max()
    # sampled at 64 points a revolution: within 1 - cos(1.2 pi / 64) = 0.17 % of the exact largest radius, below it
    assert float(r_all.max()) * (1 - 1.8e-3) <= e.data["journal_max"]["AMB2"] <= float(r_all.max()) * (1 + 1e-12)
    # Disc 1 beyond the gap, the journals within it: no warning.
    e.controls["unbalance"].value = "discs 3 and 4 (outer)"
    e.controls["eccentricity"].value = 10 ** -3.6
    assert e.data["upper"] > gap and max(e.data["journal_max"].values()) < gap
    assert not e.data["exceeds_air_gap"] and "warning" not in e.status.value


# ---------------------------------------------------------------- run-up


def test_runup_explorer_band_and_progress(runup):
    e = runup
    seen = []
    e.progress.observe(lambda ch: seen.append(ch["new"]), names="value")
    e.controls["degree"].value = 0.3
    lo, nom, hi = (np.array(e.data[k]) for k in ("lower", "nominal", "upper"))
    assert np.all(lo <= nom + 1e-15) and np.all(nom <= hi + 1e-15)
    assert e.data["evaluations"] == (RUNUP_ORDER + 1) ** 3 + 1
    assert seen == []  # a new degree is read off the surrogate: no run-ups
    e.check()
    assert len(seen) > 10 and seen[-1] == 1.0  # a direct computation: one batch, the bar moved


def test_runup_band_widens_with_the_degree(runup):
    e = runup
    e.controls["degree"].value = 0.2
    w2 = np.array(e.data["upper"]) - np.array(e.data["lower"])
    e.controls["degree"].value = 0.8
    w8 = np.array(e.data["upper"]) - np.array(e.data["lower"])
    assert w8.max() > 2 * w2.max()


def test_runup_surrogate_within_its_stated_error_of_a_direct_computation(runup):
    from dataclasses import replace

    from msds.uncertainty import interval_analysis

    e = runup
    e.controls["degree"].value = 0.45
    c = e.check()
    assert e.data["check"] is c and "measured" in e.status.value
    assert e.tolerance == w.RUNUP_SURROGATE_TOLERANCE[RUNUP_ORDER]
    assert c["error"] <= e.tolerance["bounds"]
    # the direct computation is the library's interval analysis at that degree
    prob = replace(e.problem(e.values(), 0.45), target="peak")
    direct = interval_analysis(prob, prob.r, order=RUNUP_ORDER)
    assert c["lambda_peak"] == pytest.approx(direct.lambda_peak, rel=1e-9)
    assert abs(c["lambda_peak_surrogate"] - c["lambda_peak"]) <= e.tolerance["lambda_peak"]


# ---------------------------------------------------------------- what is drawn (the figure's artists)


def test_interference_figure_draws_the_api_at_the_controls():
    """Each mark sits on its own curve, the curves are the API's for the chosen reading and sleeve (here
    diametral), and the Lame lines are the stress field (radial: -P at the interface b, 0 at the free surface c)."""
    from msds.fit import bending_stiffness, stress_field

    e = w.interference_explorer()
    e.controls["reading"].value = "diametral"
    e.controls["sleeve_mm"].value = 25.0
    e.controls["delta_um"].value = 12.0
    d = 1e-6 * np.maximum(e.delta_um, 1e-9)
    many = InterferenceFit(delta=d, sleeve_outer_radius=25e-3, reading="diametral")
    i = int(np.argmin(np.abs(e.delta_um - 12.0)))
    for (model, opts, _), line, mark in zip(w._FIT_MODELS, e.k_lines, e.k_marks):
        k = bending_stiffness(many, model, **opts)
        assert line.get_ydata() == pytest.approx(100 * (k / k[0] - 1), rel=1e-9, abs=1e-12)
        assert mark.get_ydata()[0] == pytest.approx(line.get_ydata()[i], rel=1e-9, abs=1e-12)
    fit = InterferenceFit(delta=12e-6, sleeve_outer_radius=25e-3, reading="diametral")
    s, p = stress_field(fit), float(fit_state(fit).contact_pressure)
    shaft_r, sleeve_r = e.s_lines["r"]
    shaft_t, sleeve_t = e.s_lines["t"]
    assert sleeve_r.get_xdata() == pytest.approx(1e3 * s.r_sleeve, rel=1e-12)  # mm
    assert sleeve_r.get_ydata() == pytest.approx(1e-6 * s.sigma_r_sleeve, rel=1e-9, abs=1e-9)  # MPa
    assert sleeve_t.get_ydata() == pytest.approx(1e-6 * s.sigma_theta_sleeve, rel=1e-9)
    assert shaft_t.get_ydata() == pytest.approx(1e-6 * s.sigma_theta_shaft, rel=1e-9)
    assert (sleeve_r.get_ydata()[0], sleeve_r.get_ydata()[-1]) == pytest.approx((-1e-6 * p, 0.0), abs=1e-6 * p * 1e-6)
    assert e.p_mark.get_ydata()[0] == pytest.approx(1e-6 * p, rel=1e-12)
    assert list(e.c_line.get_xdata()) == pytest.approx([25.0, 25.0])  # the sleeve surface, mm


def test_campbell_excitation_lines_have_the_slopes_of_the_speed_ratio():
    """The inner line is 1 x omega_L, the outer r_u x omega_L (exactly; not 1/r_u), r_u from the slider."""
    e = w.campbell_explorer()
    e.controls["ratio"].value = 1.5
    x, y = (np.asarray(a) for a in e.lines["outer"].get_data())
    assert x == pytest.approx(e.speeds) and y == pytest.approx(1.5 * e.speeds, rel=1e-12)
    assert e.lines["inner"].get_ydata() == pytest.approx(e.speeds, rel=1e-12)


def test_orbit_figure_draws_the_data_in_its_units():
    """The nominal orbit's largest radius is Z (to the 64-point sampling, cos(pi/64) = 0.9988), the errorbar
    spans [lower, upper] in um, and the box-vertex orbits (drawn at the slider's eccentricity, not the unit one)
    peak within the interval (1 % for the surrogate's error at the vertices)."""
    e = w.orbit_explorer()
    e.controls["eccentricity"].value = 2e-5
    d = e.data
    line, caps, _ = e.here.lines
    assert line.get_ydata()[0] == pytest.approx(1e6 * d["amplitude"], rel=1e-12)
    assert (caps[0].get_ydata()[0], caps[1].get_ydata()[0]) == pytest.approx((1e6 * d["lower"], 1e6 * d["upper"]),
                                                                             rel=1e-12)
    assert e.orbit_ax.get_xlabel() == "x (µm)"  # 2e-5 m: an orbit of micrometres
    r_nom = np.hypot(*e.nominal.get_data())
    assert r_nom.max() == pytest.approx(1e6 * d["amplitude"], rel=2e-3)
    for b in e.band:
        r = np.hypot(*b.get_data()).max()
        assert 0.99 * 1e6 * d["lower"] <= r <= 1.01 * 1e6 * d["upper"]
    assert e.curve.get_ydata() == pytest.approx(1e6 * np.array(d["curve_amplitude"]), rel=1e-12)


def test_runup_reads_the_surrogate_at_the_right_degree(runup):
    """At beta = beta_max the sub-box is the surrogate's own box: its bounds and lambda are the direct
    computation's (the same batch) up to the bounds' scan (0.5 % of the peak; 0.13 % measured; a surrogate read
    on the wrong sub-box is 6 % off).  The air-gap lines are at +/- the gap in um."""
    e = runup
    e.controls["degree"].value = e.beta_max
    c = e.check()
    assert c["error"] <= 5e-3
    assert c["lambda_peak_surrogate"] == pytest.approx(c["lambda_peak"], rel=1e-6)
    assert [line.get_ydata()[0] for line in e.gap_lines] == pytest.approx([1e6 * e.gap, -1e6 * e.gap], rel=1e-12)


def test_runup_explorer_warns_on_the_journals_not_on_disc_1(monkeypatch):
    """The air gap limits the AMBs' journals, not disc 1: the run-up explorer compares the upper bound (at the
    chosen degree) of each journal's largest radius over the run-up with the gap.  On the preset's run-up disc 1
    peaks at about 110 um and the journals at about 57 um (AMB 3): with a gap of 80 um only disc 1 passes it and
    nothing is flagged; with 50 um AMB 3's journal does and is named.  The journals' values are the nominal run's
    journal trace (computed here again, in a run of its own) and, at the box's full width, the interval method's
    own bounds (the check's direct computation)."""
    from msds.solvers.runup import envelope

    monkeypatch.setattr(w, "_air_gap", lambda: 8e-5)
    e = w.runup_explorer(order=RUNUP_ORDER)
    assert max(e.data["nominal"]) > 8e-5 > max(e.data["journal_max"].values())
    assert not e.data["exceeds_air_gap"] and e.warnings == [] and "warning" not in e.status.value
    assert "journals" in e.status.value and "not disc 1" in e.status.value
    # The nominal journal peaks: the nominal sample's own run-up, its journals traced.
    prob = e.problem(e.values())
    run = prob.run(np.zeros((1, 3)), journals=True)
    assert run.journals == ("AMB1", "AMB2", "AMB3")
    for k, name in enumerate(run.journals):
        assert e.data["journal_nominal"][name] == pytest.approx(float(run.journal_peak_amplitude[0, k]), rel=1e-9)
    assert e.data["journal_worst"] == "AMB3"
    assert e.data["gap_fraction"] == pytest.approx(e.data["journal_max"]["AMB3"] / 8e-5, rel=1e-12)
    # The dashed line drawn: +/- the nominal journals' largest radius per window.
    top = envelope(run, revolutions=prob.revolutions, journals=True).amplitude[0].max(axis=0)
    hi, lo = (line.get_ydata() for line in e.journal_lines)
    assert np.asarray(hi) == pytest.approx(1e6 * top, rel=1e-9) and np.asarray(lo) == pytest.approx(-1e6 * top)
    # At beta_max the surrogate's bounds are the direct computation's (the same batch), up to the scan; at another
    # degree within the stated tolerance; and the bounds are read at the chosen degree (they widen with it).
    e.controls["degree"].value = e.beta_max
    c = e.check()
    for name, u in c["journal_max"].items():
        assert e.data["journal_max"][name] == pytest.approx(u, rel=5e-3)
    wide = e.data["journal_max"]["AMB3"] - e.data["journal_nominal"]["AMB3"]
    e.controls["degree"].value = 0.2
    assert 0 <= e.data["journal_max"]["AMB3"] - e.data["journal_nominal"]["AMB3"] < 0.5 * wide
    e.controls["degree"].value = 0.45
    assert e.check()["journal_error"] <= e.tolerance["journals"]

    monkeypatch.setattr(w, "_air_gap", lambda: 5e-5)
    e = w.runup_explorer(order=RUNUP_ORDER)
    assert e.data["exceeds_air_gap"] and e.data["journal_worst"] == "AMB3"
    assert e.data["journal_max"]["AMB3"] > 5e-5 > max(e.data["journal_max"]["AMB1"], e.data["journal_max"]["AMB2"])
    assert len(e.warnings) == 1 and "AMB3" in e.warnings[0] and "air gap" in e.warnings[0]
    assert "warning" in e.status.value and "AMB3" in e.status.value
    assert [line.get_ydata()[0] for line in e.gap_lines] == pytest.approx([50.0, -50.0], rel=1e-12)
