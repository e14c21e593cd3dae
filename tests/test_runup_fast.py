"""The banded exponential integrator (``method="etd-bands"``, the default march) against the uniform one
(``method="etd"``) and converged references.

Timings are never asserted here (benchmarks/bench_runup.py measures them); these tests check the grid, the
agreement with the uniform march and with converged references, the order, and the validation.
"""

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from msds._validate import ParameterError
from msds.solvers.harmonic import unbalance_set
from msds.solvers.runup import (DEFAULT_METHOD, ETD_BANDS, ETD_BANDS_STEPS_PER_PERIOD, _dense_output, reduce, runup,
                                speed_bands, time_grid, transient)
from msds.uncertainty import RotorProblem, collocation_points, interval_from_values, interval_points


@pytest.fixture(scope="module")
def preset():
    """The calibrated preset of the interval run-up (benchmarks/bench_runup.py), its basis, unbalances and
    factors at 9 of the 126 points (the nominal, and the corners of the 3x3x3 Chebyshev sub-grid)."""
    prob = RotorProblem(response="runup", target="peak", degree=0.9)
    red = prob.reduced()
    X = np.vstack([np.zeros((1, 3)), collocation_points(3, 2)])
    return red, prob.unbalances(red.rotor), prob.factors(X)


@pytest.fixture(scope="module")
def ub(paper_rotor):
    return unbalance_set(paper_rotor, ("disc2", "disc3"), 2e-5)


def _on(res, t):
    """The trace of ``res`` (fine steps) at the times ``t`` (cubic spline: negligible error at its step)."""
    x = CubicSpline(res.t, res.x, axis=-1)(t)
    y = CubicSpline(res.t, res.y, axis=-1)(t)
    return np.hypot(x, y), x, y


def test_steps_follow_the_phase(preset):
    """The step count follows the accumulated phase of the top excitation, not w_max * t_end: within 12 % of
    the phase count at ETD_BANDS_STEPS_PER_PERIOD and well under the default grid's; the grid tiles the run."""
    red, _, f = preset
    kw = dict(speed_start=0.0, alpha=500.0, t_end=3.0, factors=f)
    t, bands = speed_bands(red, **kw)
    _, n_default = time_grid(red, **kw)
    ratio = max(red.rotor.speed_ratios.max(), 1.0)
    phase_count = ETD_BANDS_STEPS_PER_PERIOD * ratio * (0.5 * 500.0 * 3.0**2) / (2 * np.pi)
    n = t.size - 1
    assert len(bands) == ETD_BANDS
    assert phase_count <= n < 1.12 * phase_count
    assert n < 0.35 * n_default
    assert t[0] == 0.0 and t[-1] == 3.0 and np.all(np.diff(t) > 0)
    edges = np.linspace(0.0, 3.0, ETD_BANDS + 1)
    for b, band in enumerate(bands):
        steps = np.diff(t[band["k0"]:band["k0"] + band["n"] + 1])
        np.testing.assert_allclose(steps, band["h"], rtol=1e-9)  # each band's matrices are for its step
        assert t[band["k0"]] == pytest.approx(edges[b], abs=1e-12)
        # The gyroscopic term is linearised at the band's middle speed (the explicit remainder at most half its width).
        assert band["w"] == pytest.approx(250.0 * (edges[b] + edges[b + 1]), rel=1e-12)
        # The step gives the band's top excitation at least the requested steps per period.
        w_top = 500.0 * edges[b + 1] * ratio
        assert band["h"] <= 2 * np.pi / (ETD_BANDS_STEPS_PER_PERIOD * w_top) * (1 + 1e-9)


def test_agrees_with_the_uniform_march_and_a_fine_step(preset):
    """Through the 577 rad/s peak (0-800 rad/s, 9 samples): the banded integrator against the uniform march
    at its own step and against it with a 4x finer step (same basis): trace and peak."""
    red, ub, f = preset
    kw = dict(speed_start=0.0, speed_end=800.0, alpha=500.0, factors=f, disc="disc1", reduced=red)
    fast = runup(red.rotor, ub, method="etd-bands", **kw)
    default = runup(red.rotor, ub, method="etd", **kw)
    fine = runup(red.rotor, ub, method="etd", steps_per_period=48, **kw)
    r_fine, _, _ = _on(fine, fast.t)
    peak = r_fine.max()
    assert np.abs(fast.radius - r_fine).max() < 5e-4 * peak  # measured 2.4e-4 on the full run-up
    np.testing.assert_allclose(fast.peak_amplitude, fine.peak_amplitude, rtol=5e-4)
    np.testing.assert_allclose(fast.peak_amplitude, default.peak_amplitude, rtol=5e-4)
    np.testing.assert_allclose(fast.peak_speed, default.peak_speed, atol=0.5)
    assert 540 < fast.peak_speed.min() and fast.peak_speed.max() < 620
    # The uniform march itself is this close to the fine step.
    assert np.abs(_on(default, fast.t)[0] - r_fine).max() < 5e-4 * peak


def test_single_precision_agrees_with_double(preset):
    red, ub, f = preset
    kw = dict(speed_start=400.0, speed_end=700.0, alpha=500.0, factors=f, disc="disc1", reduced=red,
              method="etd-bands")
    a = runup(red.rotor, ub, **kw)
    b = runup(red.rotor, ub, precision="single", **kw)
    assert b.x.dtype == b.y.dtype == b.state.dtype == np.float64 and np.array_equal(a.t, b.t)
    assert np.abs(b.radius - a.radius).max() < 2e-5 * a.radius.max()
    np.testing.assert_allclose(b.peak_amplitude, a.peak_amplitude, rtol=2e-5)


def test_a_batch_far_from_one_runs_on_the_middle_of_its_box(paper_rotor, ub):
    """A batch of soft sleeves (factors 0.5-0.65, a box not around 1): the march's linear part is at the box's middle
    f_m and the explicit sleeve term (f - f_m) K; a lone sample runs on its own stiffness exactly, with no explicit
    sleeve term at all.  The same model two ways: each sample of the batch equals its lone run within 2e-4 of the
    peak along the trace (the step error of a +/-10 % explicit term: 2e-5 measured, so 10x margin); a factor
    deviation taken wrongly (f / f_m - 1 scaled by f_m twice, say) moves the sleeves' stiffness by 2-5 % here and the
    trace by 1 % of its peak."""
    f = np.array([[0.5, 0.55, 0.6], [0.6, 0.65, 0.5]])
    kw = dict(speed_start=300.0, speed_end=600.0, alpha=500.0)  # through the soft rotor's peak near 382 rad/s
    batch = runup(paper_rotor, ub, factors=f, **kw)
    for i in range(2):
        one = runup(paper_rotor, ub, factors=f[i], **kw)
        assert 350 < one.peak_speed < 420  # the peak is inside the run
        np.testing.assert_array_equal(batch.t, one.t)
        assert np.abs(batch.radius[i] - one.radius).max() < 2e-4 * one.peak_amplitude


def test_a_wide_box_is_marched_on_its_stable_step(paper_rotor, ub):
    """A wide factor box (0.4 and 2.5: the stiffness itself uncertain) makes the explicit sleeve term (f - f_m) K
    large: at the step its excitation alone would set (47 steps to 100 rad/s) the uniform march's one-step map
    grows for the stiffest sample (measured with the stability check skipped: its trace reaches 10 times the true
    one by 100 rad/s), and the grid's stability check shortens the step (226 steps).  Each sample of the batch must
    equal its lone run (its own stiffness in the linear part, no explicit sleeve term, stable at its excitation's
    step) within 3 % of that run's largest radius: the step error of an explicit term of -/+ 73 % of the linear
    part (1.4 % measured, so 2x margin; the accuracy warning says the accuracy is not checked this far from 1).
    The banded march's own check: test_wide_boxes_are_marched_on_stable_band_steps."""
    from msds.solvers.runup import StepAccuracyWarning

    f = np.array([[0.4] * 3, [2.5] * 3])
    kw = dict(speed_start=0.0, speed_end=100.0, alpha=500.0, method="etd")
    with pytest.warns(StepAccuracyWarning):
        batch = runup(paper_rotor, ub, factors=f, **kw)
    for i in range(2):
        one = runup(paper_rotor, ub, factors=f[i], **kw)
        assert batch.t.size > 2 * one.t.size  # the batch's step is the shortened one
        assert np.abs(batch.radius[i] - _on(one, batch.t)[0]).max() < 3e-2 * one.radius.max()


@pytest.mark.parametrize("box, kw", [
    ((0.4, 2.5), dict(alpha=500.0)),  # the uniform test's box and run-up, on the default 16 bands
    ((0.6, 3.0), dict(alpha=10.0, n_bands=1)),  # a slow run-up on one band: 4164 steps of a mild growth
], ids=["fast-16-bands", "slow-one-band"])
def test_wide_boxes_are_marched_on_stable_band_steps(paper_rotor, ub, box, kw):
    """The banded march's stability check, by what it protects: each sample of a wide batch equals its lone run.

    Two samples at the ends of a wide factor box (all three sleeves at the box's low, then its high factor) are
    marched together with ``method="etd-bands"`` from rest to 100 rad/s.  The batch's linear part has the sleeves
    at the box's middle f_m, so each sample's deviation (f - f_m) K is explicit: -/+ 72 % of the linear part's
    sleeve stiffness for (0.4, 2.5), -/+ 67 % for (0.6, 3.0).  Below 218 rad/s a band's step is set for accuracy
    by the lowest natural frequency (261.6 rad/s at 10 steps per period), and at that step the stiff sample's free
    one-step map grows (through the stiff Ritz modes, up to 1.2e5 rad/s on the 36-mode basis), so the check must
    shorten the step.  Each sample run alone is linearised at its own stiffness (no explicit sleeve term; its step,
    checked at the 0.75 and 1.25 corners only, is the accuracy step, never shortened here), so it is the
    reference: the batch's trace must equal it within 5e-3 of its largest radius, the step error of the explicit
    sleeve term (measured at most 1.2e-3 on the 16 bands, 2.2e-4 on the one band).  The observable is the trace;
    ``batch.steps > one.steps`` only guards that the case still needs the check, checked after the trace.

    Notes
    -----
    Spectral radii of the free one-step map (``_etd_growth_m``) and traces, measured:

    - (0.4, 2.5), 500 rad/s^2, 16 bands of 12.5 ms: the accuracy step (6 per band) grows by 1.18 per step, the
      check's next tries (7 to 13 per band) by 1.11 to 1.51, and it takes 14 (0.9991).  With the check skipped
      (or its threshold loosened to 1.2) the stiff sample's trace reaches 35 times its lone run's largest radius
      by 100 rad/s; with the threshold at 1.12 (which passes 8 steps per band) 3 times.
    - (0.6, 3.0), 10 rad/s^2, one band of 10 s: 4164 steps grow by 1.043 per step, 4289 by 1.0099, and the check
      takes 4418 (0.9985).  With the check skipped the stiff trace reaches 1e69 times its lone run's largest
      radius; with the threshold loosened to 1.01 (which passes the 4289 steps), 8e10 times.

    Which speeds of a band the check reads does not show here: inside a band the speed enters the map only
    through the explicit gyroscopic remainder (w - w_b) G, which moves the growing radii above by at most 5e-4 of
    their distance from 1 between the band's two ends; the growth is the sleeve term's.
    """
    from msds.solvers.runup import StepAccuracyWarning

    f = np.array([[box[0]] * 3, [box[1]] * 3])
    kw = dict(speed_start=0.0, speed_end=100.0, method="etd-bands", **kw)
    with pytest.warns(StepAccuracyWarning):  # beyond ETD_VERIFIED relative to the batch's linear part
        batch = runup(paper_rotor, ub, factors=f, **kw)
    ones = [runup(paper_rotor, ub, factors=row, **kw) for row in f]
    for i, one in enumerate(ones):
        assert np.abs(batch.radius[i] - _on(one, batch.t)[0]).max() < 5e-3 * one.radius.max(), i
    # Only then the guard: the check shortened the batch's band steps (see the docstring).
    assert all(batch.steps > one.steps for one in ones)


def test_dense_output_of_a_gyroscopic_rotor_on_a_truncated_basis():
    """The dense output interpolates with the output disc's acceleration, which holds the linear part's gyroscopic
    term w_b G: on a truncated basis (4 modes of an overhung disc with Ip = 0.06 kg m^2, the forward critical near
    430 rad/s) that term reaches the disc's translation.  The banded trace against the uniform march (gyroscopic
    term wholly explicit, no interpolation) at 48 steps per period on the same basis: within 3e-4 of the peak, the
    banded march's step error at 10 steps per period being 1.2e-4 (with w_b G of the wrong sign: 9.5e-4)."""
    from msds.fe import assemble
    from msds.parameters import Disc, LinearBearing, RotorModel, Shaft
    from msds.solvers.harmonic import Unbalance

    sh = Shaft("s", tuple(np.linspace(0, 0.5, 5)), 0.01, 0.0)
    r = assemble(RotorModel((sh,), (Disc("d", "s", 4, 4.0, 0.03, 0.06),),
                            bearings=(LinearBearing("a", "s", 0, 2e6, 2e6, 200.0, 200.0),
                                      LinearBearing("b", "s", 3, 2e6, 2e6, 200.0, 200.0))))
    kw = dict(speed_start=0.0, speed_end=500.0, alpha=1000.0, disc="d", reduced=reduce(r, max_frequency=0, n_modes=4))
    u = [Unbalance("d", 4.0, 1e-4)]
    fast = runup(r, u, method="etd-bands", **kw)
    fine = runup(r, u, method="etd", steps_per_period=48, **kw)
    assert 400 < fast.peak_speed < 460  # through the forward critical
    assert np.abs(fast.radius - _on(fine, fast.t)[0]).max() < 3e-4 * fast.peak_amplitude


def test_order_four(paper_rotor, ub):
    """Observed order: halving every band's step (doubling steps_per_period) divides the error by about 16,
    at the end of the run and along the interpolated trace (plain truncation, no stiff Ritz vectors)."""
    red = reduce(paper_rotor, max_frequency=1500.0)
    kw = dict(speed_start=500.0, speed_end=560.0, alpha=500.0, reduced=red, initial="steady", method="etd-bands",
              n_bands=3, factors=[[1.0, 1.0, 1.0], [0.85, 1.1, 0.95]])
    ref = runup(paper_rotor, ub, steps_per_period=192, **kw)
    end, trace = [], []
    for spp in (12, 24, 48):
        res = runup(paper_rotor, ub, steps_per_period=spp, **kw)
        end.append(np.abs(res.x[..., -1] - ref.x[..., -1]) + np.abs(res.y[..., -1] - ref.y[..., -1]))
        trace.append(np.abs(_on(ref, res.t)[1] - res.x).max())
    for errs in (np.array(end), np.array(trace)[:, None]):
        rates = np.log2(errs[:-1] / errs[1:])
        assert np.all(rates > 3.5), rates


def test_dense_output_is_sixth_order():
    """The quintic Hermite interpolation between steps (displacement, velocity, acceleration at the ends)."""
    w = 3.0
    errs = []
    for n in (8, 16, 32):
        t = np.linspace(0.0, 2.0, n + 1)
        pva = np.stack([np.sin(w * t), w * np.cos(w * t), -w * w * np.sin(w * t)], axis=1)[:, :, None, None]
        pva = np.repeat(pva, 2, axis=3)
        bands = [{"k0": 0, "n": n, "h": 2.0 / n}]
        tt, x = _dense_output(t, bands, pva, 0.01)
        errs.append(np.abs(x[0, 0] - np.sin(w * tt)).max())
        assert np.all(np.diff(tt) > 0) and tt[-1] == 2.0
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(rates > 5.5), rates


def test_dense_output_of_the_journals_is_that_of_their_columns():
    """The journals' columns (after the disc's x, y) are interpolated as the disc's are: each journal's x and y, per
    sample, equal the disc's dense output of the same column, and converge at sixth order to the closed form."""
    errs = []
    for n in (8, 16, 32):
        t = np.linspace(0.0, 2.0, n + 1)
        w = np.array([3.0, 2.0, 4.0, 5.0, 1.5, 2.5])  # the disc's x, y; journal 1's x, y; journal 2's x, y
        p = np.sin(w[None, :] * t[:, None])
        pva = np.stack([p, w * np.cos(w * t[:, None]), -w * w * p], axis=1)[:, :, None, :]  # (n + 1, 3, 1, 6)
        pva = np.concatenate([pva, 2 * pva], axis=2)  # two samples
        bands = [{"k0": 0, "n": n, "h": 2.0 / n}]
        tt, xy, (jx, jy) = _dense_output(t, bands, pva, 0.01, journals=True)
        assert jx.shape == jy.shape == (2, 2, tt.size)
        for k in range(2):
            _, alone = _dense_output(t, bands, np.ascontiguousarray(pva[..., [2 + 2 * k, 3 + 2 * k]]), 0.01)
            assert np.array_equal(jx[:, k], alone[0]) and np.array_equal(jy[:, k], alone[1])
        errs.append(max(np.abs(jx[1, k] - 2 * np.sin(w[2 + 2 * k] * tt)).max() for k in range(2)))
        assert np.array_equal(xy, _dense_output(t, bands, np.ascontiguousarray(pva[..., :2]), 0.01)[1])
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(rates > 5.5), rates


def test_lambda_of_the_peak_against_every_mode(preset):
    """lambda of the peak over the 126 collocation points, 0-800 rad/s (through the peak), against every mode of
    the model with the uniform march at 3x its steps: within 1e-3 (the full 0-1500 rad/s run-up is in
    benchmarks/bench_runup.py)."""
    red, ub, _ = preset
    prob = RotorProblem(response="runup", target="peak", degree=0.9)
    f = prob.factors(interval_points(3))
    kw = dict(speed_start=0.0, speed_end=800.0, alpha=500.0, factors=f, disc="disc1")
    fast = runup(red.rotor, ub, reduced=red, method="etd-bands", precision="single", **kw)
    ref = runup(red.rotor, ub, reduced=reduce(red.rotor, max_frequency=np.inf), method="etd", steps_per_period=36,
                **kw)

    def lam(p):
        return interval_from_values(p, 3).lambda_peak

    assert abs(lam(fast.peak_amplitude) - lam(ref.peak_amplitude)) < 1e-3
    np.testing.assert_allclose(fast.peak_amplitude, ref.peak_amplitude, rtol=1e-3)


def test_sample_independent_of_batch(preset):
    red, ub, f = preset
    kw = dict(speed_start=400.0, speed_end=600.0, alpha=500.0, disc="disc1", reduced=red, method="etd-bands")
    batch = runup(red.rotor, ub, factors=f[:4], **kw)
    one = runup(red.rotor, ub, factors=f[2], **kw)
    np.testing.assert_array_equal(batch.t, one.t)
    np.testing.assert_allclose(batch.x[2], one.x, rtol=0, atol=1e-12 * np.abs(one.x).max())


def test_constant_speed_matches_the_uniform_march(paper_rotor, ub):
    """alpha = 0: one band, the gyroscopic term wholly in the exact linear part."""
    kw = dict(speed_start=580.0, alpha=0.0, t_end=0.05, initial="steady")
    fast = transient(paper_rotor, ub, method="etd-bands", **kw)
    default = transient(paper_rotor, ub, method="etd", steps_per_period=48, **kw)
    r, _, _ = _on(default, fast.t)
    assert np.abs(fast.radius - r).max() < 2e-4 * r.max()


@pytest.mark.parametrize("kw,needle", [
    (dict(method="etd-fast"), "method must be one of 'etd', 'rk4', 'etd-bands'; got 'etd-fast'"),
    (dict(method="etd", n_bands=4), "n_bands is used only with method='etd-bands'"),
    (dict(method="etd-bands", n_bands=0), "n_bands must be an integer in \\[1, inf\\], got 0"),
    (dict(method="etd-bands", n_bands=2.5), "n_bands must be an integer"),
    (dict(method="etd-bands", precision="half"), "precision must be one of 'double', 'single'; got 'half'"),
    (dict(method="etd", precision="single"), "precision is used only with method='etd-bands'"),
    (dict(dt=1e-4), "dt cannot be set with method='etd-bands'"),
    (dict(method="etd-bands", dt=1e-4), "dt cannot be set with method='etd-bands'"),
    (dict(method="etd-bands", steps_per_period=0), "steps_per_period must be > 0"),
])
def test_bad_input(paper_rotor, ub, kw, needle):
    with pytest.raises(ParameterError, match=needle):
        runup(paper_rotor, ub, speed_end=100.0, **kw)


# ---- the banded march through the interval problem and the command line


def test_rotor_problem_passes_the_march_on():
    """RotorProblem(method="etd-bands") runs the banded march: its time axis is the dense output's, the
    envelope target follows it, and the peak's lambda agrees with the uniform march's within 1e-3."""
    from msds.uncertainty import RotorProblem, interval_analysis

    kw = dict(response="runup", target="peak", degree=0.9, speed_end=800.0)
    fast = RotorProblem(method="etd-bands", precision="single", **kw)
    slow = RotorProblem(method="etd", **kw)
    lam_fast = interval_analysis(fast, 3).lambda_peak
    lam_slow = interval_analysis(slow, 3).lambda_peak
    assert abs(lam_fast - lam_slow) < 1e-3, (lam_fast, lam_slow)
    t, speed = fast.time()
    res = fast.run(np.zeros((1, 3)))
    assert np.array_equal(t, res.t) and res.steps < t.size - 1  # dense output: more points than steps
    env = RotorProblem(method="etd-bands", response="runup", degree=0.9, speed_end=400.0)
    assert env(np.zeros((2, 3))).shape[-1] == env.axis().size


@pytest.mark.parametrize("kw, needle", [({"method": "newmark"}, "method"),
                                        ({"precision": "half", "method": "etd-bands"}, "precision"),
                                        ({"precision": "single", "method": "etd"}, "precision")])
def test_rotor_problem_rejects_a_bad_march(kw, needle):
    from msds.uncertainty import RotorProblem

    with pytest.raises(ValueError, match=needle):
        RotorProblem(response="runup", **kw)


def test_cli_method_option():
    import json

    from cli_helpers import assert_usage_error, run

    r = run("runup", "--method", "etd-bands", "--speed-end", "600", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["method"] == "etd-bands" and d["steps"] < d["time_points"] - 1
    ref = json.loads(run("runup", "--method", "etd", "--speed-end", "600", "--json").stdout)
    assert ref["method"] == "etd" and ref["steps"] == ref["time_points"] - 1
    assert d["peak_amplitude"] == pytest.approx(ref["peak_amplitude"], rel=5e-4)
    assert json.loads(run("runup", "--speed-end", "600", "--json").stdout)["method"] == DEFAULT_METHOD
    assert_usage_error(run("runup", "--method", "etd", "--precision", "single"), "--precision")
    r = run("interval", "runup", "--uncertainty", "0.3", "--speed-end", "400", "--target", "peak",
            "--method", "etd-bands", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["time_march"] == {"method": "etd-bands", "precision": "double"}


def test_exponential_marches_warn_outside_their_verified_factors(preset):
    """Outside ETD_VERIFIED, relative to the march's linear part, the exponential marches warn; a lone sample far
    from 1 is linearised at itself (no warning), RK4 never warns."""
    import warnings

    from msds.solvers.runup import ETD_VERIFIED, StepAccuracyWarning

    red, ub_, _ = preset
    kw = dict(speed_start=0.0, speed_end=150.0, alpha=500.0, reduced=red)
    lo, hi = ETD_VERIFIED
    with warnings.catch_warnings():
        warnings.simplefilter("error", StepAccuracyWarning)
        runup(red.rotor, ub_, factors=[[lo, hi, 1.0]], **kw)  # the ends of the range are inside it
        runup(red.rotor, ub_, factors=[[1.0, 0.3, 1.0]], **kw)  # a lone sample: its own linear part
        runup(red.rotor, ub_, factors=[[0.9 * lo, 1.0, 1.0], [1.1 * hi, 1.0, 1.0]], method="rk4", **kw)
    for method in ("etd", "etd-bands"):
        with pytest.warns(StepAccuracyWarning, match=r"outside 0\.75-1\.25 .*method='rk4'") as rec:
            runup(red.rotor, ub_, factors=[[1.0, 0.9 * lo, 1.0], [1.0, 1.1 * hi, 1.0]], method=method, **kw)
        assert rec[0].filename == __file__  # attributed to the caller, not to a line inside msds


def test_cli_prints_the_accuracy_warning_on_one_line():
    """In a real process (Python's own warning display would be two lines with the source). Also: the trace's
    abscissa is the runs' own time grid, which on a wide box depends on the samples."""
    import json

    from cli_helpers import run_process

    r = run_process("interval", "runup", "--uncertainty", "0.9", "--variables", "stiffness", "--order", "1",
                    "--speed-end", "150", "--target", "trace", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert len(d["speed"]) == len(d["nominal"]) == len(d["upper"])
    warned = [line for line in r.stderr.splitlines() if "warning" in line.lower()]
    assert len(warned) == 1 and warned[0].startswith("warning: sleeve factors from "), r.stderr
    assert "method='rk4'" in warned[0] and "runup.py" not in r.stderr  # one line, not Python's two with the source


def test_the_narrow_box_s_samples_contract_in_every_band(preset):
    """Inside 1 +/- ETD_DEVIATION the banded march checks the box's two corners only: every sample of the preset's
    interval run-up (here the nominal and the extremes of the Chebyshev grid, the farthest from the linear part)
    has a contracting one-step map in every band of that grid, at both of the band's end speeds."""
    from msds.solvers.runup import _etd_growth_m

    red, _, f = preset
    t, bands = speed_bands(red, speed_start=0.0, alpha=500.0, t_end=3.0, factors=f)
    for b in bands:
        half = 0.5 * 500.0 * b["h"] * b["n"]
        assert _etd_growth_m(red, b["m"], f, (b["w"] - half, b["w"] + half), b["w"]) < 1.0, b["w"]
