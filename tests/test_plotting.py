"""msds.plotting: what each view draws, read off its artists, against the inputs (closed forms)."""

from types import SimpleNamespace

import numpy as np
import pytest
from matplotlib.figure import Figure

from msds import plotting


def _ax():
    return Figure().add_subplot()


def test_campbell_diagram_excitation_lines_are_r_times_speed():
    w = np.linspace(0.0, 1000.0, 11)
    cmp = SimpleNamespace(speeds=w, frequencies=np.column_stack([300 + 0.1 * w, 300 - 0.1 * w]),
                          whirl=np.array([["forward", "backward"]] * w.size), excitations={"inner": 1.0, "outer": 1.5},
                          speed_ratio=1.5)
    ax = plotting.campbell_diagram(cmp, ax=_ax())
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    assert lines["1x inner"].get_ydata() == pytest.approx(w)
    assert lines["1.5x (outer)"].get_ydata() == pytest.approx(1.5 * w)
    assert np.nanmax(ax.get_lines()[0].get_ydata()) == pytest.approx(400.0)  # the forward branch, drawn first


def test_response_curve_and_orbit_are_in_micrometres():
    s, a = np.array([100.0, 200.0, 300.0]), np.array([1e-6, 5e-6, 2e-6])
    ax = plotting.response_curve(s, a, ax=_ax())
    assert ax.get_lines()[0].get_ydata() == pytest.approx([1.0, 5.0, 2.0]) and "µm" in ax.get_ylabel()
    ax = plotting.orbit(a, 2 * a, ax=_ax())
    assert ax.get_lines()[0].get_xydata() == pytest.approx(np.column_stack([[1, 5, 2], [2, 10, 4]]))


def test_interval_band_fills_between_lower_and_upper():
    s = np.linspace(0.0, 10.0, 6)
    lo, hi = 1e-6 * (1 + s), 1e-6 * (3 + s)
    ax = plotting.interval_band(s, lo, hi, nominal=2e-6 + 1e-6 * s, ax=_ax())
    y = ax.collections[0].get_paths()[0].vertices[:, 1]
    assert y.min() == pytest.approx(1.0) and y.max() == pytest.approx(13.0)
    assert set(np.round(y, 9)) >= set(np.round(1e6 * hi, 9)) | set(np.round(1e6 * lo, 9))
    assert ax.get_lines()[0].get_ydata() == pytest.approx(2.0 + s)


def test_runup_trace_draws_the_chosen_samples_trace_and_envelope():
    """Three circular orbits of radii 1, 3 and 2 um: sample 1's trace and its envelope (+/- its radius, exactly).
    The air gap is drawn with what it limits, the journals' radius: two journals of sample 1 on circles of 5 and
    7 um (the other samples' larger, so a wrong sample shows), +/- the larger per window, named with its fraction
    of the gap."""
    from msds.solvers.runup import RunUp

    t = np.linspace(0.0, 1.0, 2001)
    speed = 100.0 + 200.0 * t
    phase = 100.0 * t + 100.0 * t ** 2
    r = np.array([[1e-6], [3e-6], [2e-6]])
    rj = np.array([[[9e-6], [8e-6]], [[5e-6], [7e-6]], [[9e-6], [1e-5]]])  # (sample, journal, 1)
    run = RunUp(t=t, speed=speed, x=r * np.cos(phase), y=r * np.sin(phase), dt=t[1], n_modes=1, disc="disc1",
                phase=phase, journals=("AMB1", "AMB2"), journal_x=rj * np.cos(phase), journal_y=rj * np.sin(phase))
    ax = plotting.runup_trace(run, ax=_ax(), sample=1, air_gap=4e-4)
    trace, env_hi, env_lo = ax.get_lines()[:3]
    assert trace.get_ydata() == pytest.approx(3.0 * np.cos(phase))
    assert env_hi.get_ydata() == pytest.approx(3.0, rel=1e-9) and env_lo.get_ydata() == pytest.approx(-3.0, rel=1e-9)
    assert sorted(ln.get_ydata()[0] for ln in ax.get_lines()[3:5]) == pytest.approx([-400.0, 400.0])
    j_hi, j_lo = ax.get_lines()[5:7]
    assert j_hi.get_ydata() == pytest.approx(7.0, rel=1e-9) and j_lo.get_ydata() == pytest.approx(-7.0, rel=1e-9)
    assert "AMB2" in j_hi.get_label() and "2%" in j_hi.get_label()  # 7 um of 400 um


def test_runup_trace_air_gap_needs_the_journals():
    """The gap limits the journals: without their trace (the default run-up) the air gap is refused, by name."""
    from msds._validate import ParameterError
    from msds.solvers.runup import RunUp

    t = np.linspace(0.0, 1.0, 101)
    run = RunUp(t=t, speed=100.0 + t, x=np.cos(t), y=np.sin(t), dt=t[1], n_modes=1, disc="disc1", phase=100 * t)
    with pytest.raises(ParameterError, match="air_gap.*journals=True"):
        plotting.runup_trace(run, ax=_ax(), air_gap=4e-4)
    with pytest.raises(ParameterError, match="air_gap must be > 0"):
        plotting.runup_trace(run, ax=_ax(), air_gap=-1.0)
    assert len(plotting.runup_trace(run, ax=_ax()).get_lines()) == 3  # no gap asked: the trace and its envelope


def test_steady_traces_draw_x_and_y_and_the_range_of_x_over_the_batch():
    """A steady state on a circle of 2 um at 100 rad/s, over 0.1 s: x and y in um against t in ms; a batch of six
    (2 x 3) of radii 1-6 um, so that at each instant the band (the range of x over all six) runs from cos to 6 cos
    (in um) where cos > 0 and from 6 cos to cos where cos < 0, exactly; drawn behind the traces, last in the
    legend."""
    from msds.solvers.harmonic import SteadyState

    t = np.linspace(0.0, 0.1, 201)
    c, s = np.cos(100 * t), np.sin(100 * t)
    nom = SteadyState(100.0, t, 2e-6 * c, 2e-6 * s, np.array(2e-6), "disc1", 1.0)
    r = 1e-6 * np.arange(1.0, 7.0).reshape(2, 3, 1)
    band = SteadyState(100.0, t, r * c, r * s, r[..., 0], "disc1", 1.0)
    ax = plotting.steady_traces(nom, band, ax=_ax(), band_label="the box")
    x, y = ax.get_lines()
    assert x.get_xdata() == pytest.approx(1e3 * t) and x.get_ydata() == pytest.approx(2.0 * c)
    assert y.get_xdata() == pytest.approx(1e3 * t) and y.get_ydata() == pytest.approx(2.0 * s)
    lo, hi = np.where(c > 0, c, 6 * c), np.where(c > 0, 6 * c, c)  # radius 1 to 6 times cos, whichever sign
    v = ax.collections[0].get_paths()[0].vertices
    expect = {(round(tk, 9), round(b, 9)) for tk, b in zip(1e3 * t, lo)} | {(round(tk, 9), round(b, 9))
                                                                          for tk, b in zip(1e3 * t, hi)}
    assert {(round(a, 9), round(b, 9)) for a, b in v} == expect
    assert ax.collections[0].get_zorder() < min(x.get_zorder(), y.get_zorder())
    assert ax.get_legend_handles_labels()[1] == ["x(t), nominal", "y(t), nominal", "the box"]
    assert ax.get_ylabel() == "disc 1 (µm)" and ax.get_xlabel() == "t (ms)"
    ax = plotting.steady_traces(nom, ax=_ax(), xlabel=None, ylabel="x, y (µm)")  # no batch: the traces alone
    assert not ax.collections and len(ax.get_lines()) == 2 and ax.get_xlabel() == "" and ax.get_ylabel() == "x, y (µm)"


def test_steady_traces_bad_input():
    from msds._validate import ParameterError
    from msds.solvers.harmonic import SteadyState

    t = np.linspace(0.0, 1.0, 11)
    one = SteadyState(1.0, t, np.cos(t), np.sin(t), np.array(1.0), "disc1")
    batch = SteadyState(1.0, t, np.cos(t) * [[1.0], [2.0]], np.sin(t) * [[1.0], [2.0]], np.ones(2), "disc1")
    with pytest.raises(ParameterError, match=r"nominal: one steady state .*shape \(2, 11\)"):
        plotting.steady_traces(batch, ax=_ax())
    other = SteadyState(1.0, 2 * t, batch.x, batch.y, np.ones(2), "disc1")
    with pytest.raises(ParameterError, match="band: its times must be nominal's"):
        plotting.steady_traces(one, other, ax=_ax())


def test_stiffness_readings_draws_each_reading_s_relative_change():
    """The landing figure: one line per reading, the relative change of K_i (%) from the first interference, against
    the interference in mm; the title's EI is the bare shaft's."""
    from msds.fit import InterferenceFit, bending_stiffness

    d = np.array([0.01e-3, 0.015e-3, 0.02e-3])
    ax = plotting.stiffness_readings(deltas=d, ax=_ax())
    lines = ax.get_lines()
    assert [ln.get_label() for ln in lines] == [label for label, _ in plotting.STIFFNESS_READINGS]
    for ln, (_, kw) in zip(lines, plotting.STIFFNESS_READINGS):
        k = bending_stiffness(InterferenceFit(delta=d), **kw)
        np.testing.assert_allclose(ln.get_xdata(), d * 1e3, rtol=1e-15)
        np.testing.assert_allclose(ln.get_ydata(), 100 * (k / k[0] - 1), rtol=1e-12, atol=1e-12)
    assert ln.get_ydata()[0] == 0 and "δ = 0.01 mm" in ax.get_ylabel()
    ei = float(bending_stiffness(InterferenceFit(delta=d[0]), "shaft"))
    assert f"EI = {ei:.0f} N m²" in ax.get_title()


def test_the_readme_figure_is_what_its_script_writes(tmp_path):
    """book/_static/readme_figure.png (the README's figure) is, byte for byte, what scripts/readme_figure.py writes
    with the pinned matplotlib: regenerate it with that command after a change of the figure."""
    import importlib.util
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    spec = importlib.util.spec_from_file_location("readme_figure", root / "scripts" / "readme_figure.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    out = script.main(tmp_path / "figure.png")
    assert out.read_bytes() == (root / "book" / "_static" / "readme_figure.png").read_bytes()
