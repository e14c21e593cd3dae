"""Interval method: known functions, convergence, references on the full model, executors."""

from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from msds._validate import ParameterError
from msds.uncertainty import (RotorProblem, collocation_points, fit, fit_sparse, interval_analysis, lambda_metrics,
                              monte_carlo, scan_model, sparse_points, uncertain, vertices)
from msds.uncertainty.analysis import narrower


def peaked(x):
    """A resonance-like response: an interior peak at x = 0.2 in the first variable."""
    x = np.atleast_2d(x)
    return 1.0 / (0.05 + (x[:, 0] - 0.2) ** 2) + 0.3 * x[:, 1]


def test_chebyshev_points_and_exactness():
    X = collocation_points(2, 5)
    assert X.shape == (25, 2)
    np.testing.assert_allclose(np.unique(X[:, 0]), np.sort(np.cos((2 * np.arange(1, 6) - 1) * np.pi / 10)), atol=1e-15)
    poly = lambda x: 1 + 2 * x[:, 0] - x[:, 1] ** 3 + x[:, 0] ** 2 * x[:, 1] ** 2  # noqa: E731
    s = fit(poly(X), 2, 4, 5)
    Z = np.random.default_rng(0).uniform(-1, 1, (200, 2))
    np.testing.assert_allclose(s(Z), poly(Z), atol=1e-13)


def test_half_factor_and_coefficients_of_a_known_series():
    """f = T0 + 3 T1(x) T2(y): the stored coefficients (with the (1/2)^l factor) are exactly 1 and 3."""
    X = collocation_points(2, 6)
    f = 1.0 + 3 * X[:, 0] * (2 * X[:, 1] ** 2 - 1)
    c = fit(f, 2, 5, 6).coefficients
    assert c[0, 0] == pytest.approx(1.0, abs=1e-13)
    assert c[1, 2] == pytest.approx(3.0, abs=1e-13)
    c[0, 0] = c[1, 2] = 0
    assert np.abs(c).max() < 1e-13


def test_vertex_method_misses_interior_peak_but_chebyshev_scan_finds_it():
    exact_max = peaked(np.array([[0.2, 1.0]]))[0]
    at_vertices = peaked(vertices(2)).max()
    assert at_vertices < 0.2 * exact_max  # the vertex method is badly wrong here
    errs = []
    for n in (4, 8, 12, 16):
        res = interval_analysis(peaked, 2, order=n, points=n + 1)
        errs.append(abs(res.upper - exact_max) / exact_max)
    assert errs[-1] < 0.02
    assert errs[-1] < errs[0]  # converges with the order


def test_inclusion_bounds_are_exactly_c0_minus_plus_the_sum_of_the_other_coefficients():
    """f = -1 + 2 T1(x) - 3 T2(y) + 0.5 T1(x) T1(y) is its own surrogate (order 2): c0 = -1 and
    sum_{k != 0} |c_k| = 5.5, so the inclusion function is exactly [-6.5, 4.5].  The true range is
    [-6.5, 4 + 1/96] (f = 2 + 2x - 6y^2 + xy/2): tight below, 0.49 too wide above."""
    def f(x):
        t2y = 2 * x[:, 1] ** 2 - 1
        return -1.0 + 2 * x[:, 0] - 3 * t2y + 0.5 * x[:, 0] * x[:, 1]

    inc = interval_analysis(f, 2, order=2, points=3, bounds="inclusion")
    assert float(inc.lower) == pytest.approx(-6.5, abs=1e-12)
    assert float(inc.upper) == pytest.approx(4.5, abs=1e-12)
    lo, hi = fit(f(collocation_points(2, 3)), 2, 2, 3).inclusion_bounds()
    assert (float(lo), float(hi)) == pytest.approx((-6.5, 4.5), abs=1e-12)
    scan = interval_analysis(f, 2, order=2, points=3)
    assert float(scan.lower) == pytest.approx(-6.5, abs=1e-12)
    assert 4.0 < float(scan.upper) <= 4 + 1 / 96 + 1e-12


def test_inclusion_function_encloses_the_surrogate():
    f = lambda x: np.exp(0.7 * x[:, 0]) * np.cos(2 * x[:, 1])  # noqa: E731
    scan = interval_analysis(f, 2, order=6, points=7)
    inc = interval_analysis(f, 2, order=6, points=7, bounds="inclusion")
    assert inc.lower <= scan.lower + 1e-12 and inc.upper >= scan.upper - 1e-12
    assert inc.upper - inc.lower > scan.upper - scan.lower  # wider, as documented


def test_sparse_grid_counts_and_accuracy():
    assert [len(sparse_points(4, 2)), len(sparse_points(4, 3)), len(sparse_points(7, 2)), len(sparse_points(7, 3))] \
        == [41, 137, 113, 589]  # NOTES.md
    f = lambda x: np.exp(0.3 * x.sum(axis=1)) + x[:, 0] * x[:, 3]  # noqa: E731
    res = interval_analysis(f, 4, grid="sparse", level=3)
    hi, lo = np.exp(1.2) + 1, np.exp(-0.6) - 1  # at (1,1,1,1) and (-1,-1,-1,1)
    # Sparse grids are least accurate at the corners: within 0.5 % of the range at level 3.
    assert abs(res.upper - hi) < 0.005 * (hi - lo) and abs(res.lower - lo) < 0.005 * (hi - lo)
    assert res.evaluations == 138


def test_lambda_definition():
    pw, pk = lambda_metrics(np.array([1.0, 2.0]), np.array([0.9, 1.9]), np.array([1.05, 2.3]))
    np.testing.assert_allclose(pw, [0.1, 0.15])
    assert pk == pytest.approx(0.15)


def test_lambda_uses_both_deviations():
    """Eq. (22): Delta Z = max(Z^c - lower, upper - Z^c), pointwise and at the peak: here the lower one wins."""
    nominal, lower, upper = np.array([1.0, 4.0, 2.0]), np.array([0.7, 3.0, 1.9]), np.array([1.1, 4.2, 2.5])
    pw, pk = lambda_metrics(nominal, lower, upper)
    np.testing.assert_allclose(pw, [0.3, 0.25, 0.25], rtol=1e-14)
    assert pk == pytest.approx((4.0 - 3.0) / 4.0, rel=1e-14)  # peaks 4.0, 3.0, 4.2: the lower deviation is larger
    _, pk_up = lambda_metrics(nominal, nominal - 0.01, upper + 1.0)
    assert pk_up == pytest.approx((5.2 - 4.0) / 4.0, rel=1e-14)  # ... and here the upper one


def test_uncertain_interval():
    i = uncertain(1.5e-5, 0.6)
    assert (i.lower, i.upper) == pytest.approx((0.6e-5, 2.4e-5))
    assert i.degree == pytest.approx(0.6)
    with pytest.raises(ParameterError, match="uncertain degree"):
        uncertain(1.0, 1.0)


def test_points_must_exceed_order():
    with pytest.raises(ParameterError, match=r"points \(m\) must be >= order \+ 1 = 5, got 4"):
        interval_analysis(peaked, 2, order=4, points=4)


# ---- the rotor


@pytest.fixture(scope="module")
def steady_problem():
    return RotorProblem(response="steady", variables="fits", degree=0.6, stiffness_model="literal",
                        unbalance=("disc1", "disc2"), eccentricity=2e-4)


def test_chebyshev_matches_scanning_full_model_steady(steady_problem):
    p = steady_problem
    cheb = interval_analysis(p, p.r)
    scan = scan_model(p, p.r, per_dim=9)
    peak = scan.nominal.max()
    assert abs(cheb.upper - scan.upper) < 0.01 * peak and abs(cheb.lower - scan.lower) < 0.01 * peak
    mc = monte_carlo(p, p.r, n=100, seed=1)
    assert mc.lower >= scan.lower - 1e-15 and mc.upper <= scan.upper + 1e-15  # inner bounds


def test_chebyshev_matches_scanning_full_model_runup():
    """The Fig. 5 case (shortened to 0-800 rad/s): the envelope's bounds within 1 % of the nominal peak of a
    5^3 full-model scan, and the peak's bounds within 5 % of the band's width there."""
    p = RotorProblem(response="runup", variables="fits", degree=0.6, speed_end=800.0)
    cheb = interval_analysis(p, p.r)
    scan = scan_model(p, p.r, per_dim=5)  # 125 points + vertices
    peak = scan.nominal.max()
    assert np.abs(cheb.upper - scan.upper).max() < 0.01 * peak
    assert np.abs(cheb.lower - scan.lower).max() < 0.01 * peak
    import dataclasses

    q = dataclasses.replace(p, target="peak")
    cp, sp = interval_analysis(q, q.r), scan_model(q, q.r, per_dim=5)
    width = float(sp.upper - sp.lower)
    assert width > 0
    assert abs(float(cp.upper - sp.upper)) < 0.05 * width and abs(float(cp.lower - sp.lower)) < 0.05 * width


def test_runup_problem_reads_its_disc_window_and_start():
    """A short run-up (200 -> 300 rad/s) at the nominal: disc3's peak is the solver's for disc3 (the module's
    promise: a sample equals runup with its factors on the nominal rotor) and not disc1's; windows of 2
    revolutions give the windows axis() reports for them, about half those of 1 (the run turns
    (300^2 - 200^2)/(2 alpha) / 2 pi = 8 revolutions); the speed axis starts at speed_start and ends at speed_end."""
    from msds.solvers.runup import runup

    kw = dict(response="runup", degree=0.5, speed_start=200.0, speed_end=300.0)
    x = np.zeros((1, 3))
    p3 = RotorProblem(target="peak", disc="disc3", **kw)
    red = p3.reduced()
    solo = runup(red.rotor, p3.unbalances(red.rotor), speed_start=200.0, speed_end=300.0, alpha=p3.alpha,
                 disc="disc3", reduced=red, method=p3.method).peak_amplitude
    assert p3(x) == pytest.approx(solo, rel=1e-12)
    assert p3(x)[0] != pytest.approx(RotorProblem(target="peak", **kw)(x)[0], rel=1e-3)
    one, two = RotorProblem(**kw), RotorProblem(revolutions=2.0, **kw)
    e1, e2 = one(x), two(x)
    assert e2.shape == (1, len(two.axis())) and e1.shape == (1, len(one.axis()))
    assert abs(e2.shape[1] - e1.shape[1] / 2) <= 1
    speed = RotorProblem(target="trace", **kw).axis()
    assert (speed[0], speed[-1]) == pytest.approx((200.0, 300.0), rel=1e-9)


def test_runup_bands_are_the_interval_analyses_of_each_target():
    """runup_bands expands the three targets from one batch of run-ups; each equals interval_analysis of the
    problem with that target (the trace's lambda read as a signed signal, the envelope in the problem's
    windows of 2 revolutions) to rounding (1e-12)."""
    import dataclasses

    from msds.uncertainty.problems import runup_bands

    prob = RotorProblem(response="runup", degree=0.5, speed_start=200.0, speed_end=300.0, revolutions=2.0)
    bands = runup_bands(prob, order=2)
    for target in ("envelope", "trace", "peak"):
        ref = interval_analysis(dataclasses.replace(prob, target=target), 3, order=2, signed=target == "trace")
        np.testing.assert_allclose(bands[target].upper, ref.upper, rtol=1e-12, atol=0)
        assert bands[target].lambda_peak == pytest.approx(ref.lambda_peak, rel=1e-12), target
    assert len(bands["speed"]) == len(prob.axis())


def test_lambda_independent_of_eccentricity(steady_problem):
    """Linear model: the response scales with e, so lambda does not depend on it (NOTES.md)."""
    import dataclasses
    a = interval_analysis(steady_problem, 3).lambda_peak
    b = interval_analysis(dataclasses.replace(steady_problem, eccentricity=2e-3), 3).lambda_peak
    assert a == pytest.approx(b, rel=1e-9)


def test_consistent_model_barely_moves(steady_problem):
    """The contracted model changes K_i by 0.2 %: lambda is small but not zero.  Here the amplitude is
    monotone in each fit, so lambda equals the largest relative change at the box's vertices, computed on the
    full model (an independent number)."""
    import dataclasses
    p = dataclasses.replace(steady_problem, stiffness_model="contracted")
    res = interval_analysis(p, 3)
    z0 = p(np.zeros((1, 3)))[0]
    at_vertices = np.abs(p(vertices(3)) - z0).max() / z0
    assert res.lambda_peak == pytest.approx(at_vertices, rel=1e-6)
    assert 1e-4 < res.lambda_peak < 0.002


def test_process_pool_gives_identical_results(steady_problem):
    serial = interval_analysis(steady_problem, 3)
    with ProcessPoolExecutor(2) as ex:
        pooled = interval_analysis(steady_problem, 3, executor=ex)
    np.testing.assert_array_equal(serial.upper, pooled.upper)
    np.testing.assert_array_equal(serial.lower, pooled.lower)


def test_dask_executor_optional(steady_problem):
    distributed = pytest.importorskip("distributed", reason="dask.distributed is an optional extra")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c, \
            distributed.Client(c) as client:
        res = interval_analysis(steady_problem, 3, executor=client.get_executor())
    assert res.upper == pytest.approx(interval_analysis(steady_problem, 3).upper, rel=1e-12)


@pytest.mark.parametrize("kw,needle", [(dict(variables="all"), "variables"), (dict(degree=1.2), "degree"),
                                       (dict(response="orbit"), "response"), (dict(stiffness_model="x"), "stiffness"),
                                       (dict(speed_start=100.0, speed_end=100.0), "speed_end")])
def test_problem_validation(kw, needle):
    with pytest.raises(ParameterError, match=needle):
        RotorProblem(**kw)


def test_sleeve_factors_are_the_rotor_assembled_at_each_fits_interference():
    """x = (1, -1, 0.5) means amb1 at the top of its interval, amb2 at the bottom, amb3 at three quarters
    (x -> lower + (x + 1)/2 (upper - lower), the intervals of ``intervals()``): the rotor assembled afresh with
    those three interferences has the stiffness of the nominal rotor with ``factors(x)`` (1e-12 relative:
    the element stiffness is linear in each span's K_i, so only rounding separates the two paths).  The same
    for "shared" (all three at once) and "stiffness" (Eq. 15: the factor itself is the interval variable)."""
    from msds.fe import assemble

    x = np.array([[1.0, -1.0, 0.5]])
    p = RotorProblem(response="steady", degree=0.6)
    deltas = [iv.lower + (xj + 1) / 2 * (iv.upper - iv.lower) for iv, xj in zip(p.intervals(), x[0])]
    assert deltas == pytest.approx([2.4e-5, 0.6e-5, 1.95e-5], rel=1e-12)  # delta_c = 15 um, beta = 0.6
    direct = assemble(p.model(), p.stiffness_model, interference=deltas, **dict(p.stiffness_options)).K
    via = p.rotor().stiffness(p.factors(x))[0]
    np.testing.assert_allclose(via, direct, rtol=0, atol=1e-12 * np.abs(direct).max())
    shared = RotorProblem(response="steady", degree=0.6, variables="shared")
    np.testing.assert_allclose(shared.factors([[0.5]]), p.factors([[0.5, 0.5, 0.5]]), rtol=1e-14)
    stiff = RotorProblem(response="steady", degree=0.6, variables="stiffness")
    lo, hi = stiff.intervals()[0].lower, stiff.intervals()[0].upper
    np.testing.assert_allclose(stiff.factors(x), [[hi, lo, lo + 0.75 * (hi - lo)]], rtol=1e-14)


def test_samples_outside_the_box_are_refused():
    p = RotorProblem(response="steady", degree=0.6)
    with pytest.raises(ParameterError, match=r"\[-1, 1\]"):
        p.factors([[0.0, 1.5, 0.0]])
    with pytest.raises(ParameterError, match="3 columns"):
        p.factors([[0.0, 0.5]])


def test_lambda_of_a_signed_signal():
    """For x(t) the bounds of |x| follow from [x_lo, x_hi]: the upper is max(|x_lo|, |x_hi|), the lower 0 where the
    interval holds 0.  Here Z_c = 2 (at the third instant), Z_up = 2.1, Z_lo = 1.0: lambda = (2 - 1) / 2."""
    x = np.array([0.0, 1.0, -2.0])
    lo, hi = np.array([-0.1, 0.9, -2.1]), np.array([0.1, 1.1, -1.0])
    _, peak = lambda_metrics(x, lo, hi, signed=True)
    assert peak == pytest.approx(0.5, rel=1e-12)
    _, unsigned = lambda_metrics(np.abs(x), np.abs(x), np.abs(x) * 1.05)
    assert unsigned == pytest.approx(0.05, rel=1e-12)


def test_interval_from_values_is_interval_analysis_of_the_same_solves():
    """Responses computed once at interval_points give interval_analysis's result exactly (tensor and sparse),
    and a batch of the wrong length is refused by name."""
    from msds.uncertainty import interval_from_values, interval_points

    def f(x):
        return (np.exp(0.3 * x[:, 0]) * np.cos(x[:, 1] - 0.2 * x[:, 2]))[:, None] * np.arange(1, 4)

    for kw in ({"order": 4}, {"order": 3, "points": 6}, {"grid": "sparse", "level": 3}):
        X = interval_points(3, **kw)
        a, b = interval_analysis(f, 3, **kw), interval_from_values(f(X), 3, **kw)
        assert a.method == b.method and a.evaluations == b.evaluations == len(X)
        for name in ("nominal", "lower", "upper", "lambda_pointwise"):
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
        assert a.lambda_peak == b.lambda_peak
    with pytest.raises(ValueError, match="values must have 126 rows"):
        interval_from_values(np.ones(125), 3)


@pytest.mark.parametrize("r, n, out", [(1, 4, (7,)), (2, 3, (11,)), (3, 4, (300,)), (3, 2, (4, 6)), (4, 2, (5,)),
                                       (6, 1, (3,))])
def test_sum_factorised_scan_equals_the_point_by_point_scan(r, n, out):
    """grid_bounds over scan_nodes^r gives the min and max of evaluating the surrogate at every scan point
    (to rounding), whatever the memory budget splits it into (output blocks, grid slabs)."""
    from msds.uncertainty.analysis import surrogate_bounds
    from msds.uncertainty.chebyshev import scan_nodes, scan_points

    rng = np.random.default_rng(r * 100 + n)
    s = fit(rng.standard_normal((len(collocation_points(r, n + 1)),) + out), r, n, n + 1)
    lo, hi = surrogate_bounds(s, scan_points(r, max_points=2000))
    for budget in (2e6, 40.0):
        glo, ghi = s.grid_bounds(scan_nodes(r, max_points=2000), max_numbers=budget)
        assert glo.shape == hi.shape == out
        np.testing.assert_allclose(glo, lo, rtol=0, atol=1e-13 * np.abs(lo).max())
        np.testing.assert_allclose(ghi, hi, rtol=0, atol=1e-13 * np.abs(hi).max())
    # A narrower box: the same for the scaled grid.
    lo, hi = surrogate_bounds(s, 0.5 * scan_points(r, max_points=2000))
    glo, ghi = s.grid_bounds(0.5 * scan_nodes(r, max_points=2000))
    np.testing.assert_allclose([glo, ghi], [lo, hi], rtol=0, atol=1e-13 * np.abs(hi).max())


def test_fit_refuses_fewer_points_than_the_order_needs():
    """fit itself (a public function) checks m >= n + 1: with m = n Gauss-Chebyshev points T_n vanishes at every
    point, so the order-n coefficient would silently come out 0 (aliasing)."""
    with pytest.raises(ParameterError, match=r"m \(points per variable\) must be >= n \+ 1 = 5, got 4"):
        fit(np.zeros(16), 2, 4, 4)


def test_inclusion_bounds_need_a_tensor_grid():
    """The inclusion function is of tensor coefficients: with a sparse grid the request is refused by name."""
    with pytest.raises(ParameterError, match="bounds='inclusion' needs grid='tensor'"):
        interval_analysis(peaked, 4, grid="sparse", level=1, bounds="inclusion")


def test_sparse_grid_reproduces_a_polynomial_of_its_span():
    """Level 2 in 4 variables holds degree 4 in one variable (index 3: 5 points) and degree-2 products of two
    (indices 2, 2): this polynomial is interpolated exactly, as by the tensor surrogate of order 4 (a second
    method), at points off both grids; asymmetric in each variable, so a reflected grid fails (1e-12:
    round-off of O(1) terms)."""
    def poly(x):
        return 1 + x[:, 0] - 2 * x[:, 1] * x[:, 2] + 0.5 * x[:, 3] ** 2 + x[:, 0] ** 4 - x[:, 1] ** 3

    X = sparse_points(4, 2)
    s = fit_sparse(poly(X), X, 4, 2)
    Z = np.random.default_rng(3).uniform(-1, 1, (100, 4))
    np.testing.assert_allclose(s(Z), poly(Z), rtol=0, atol=1e-12)
    t = fit(poly(collocation_points(4, 5)), 4, 4, 5)
    np.testing.assert_allclose(s(Z), t(Z), rtol=0, atol=1e-12)


def test_sparse_scan_finds_the_extremes_of_a_linear_function():
    """-sum(x) is in every sparse grid's span and its range over [-1, 1]^4 is [-4, 4], at the vertices
    (-1, ..., -1) and (1, ..., 1), the first and last points of the scan: every chunk of the point-by-point
    scan counts, for the lower and the upper bound."""
    res = interval_analysis(lambda x: -x.sum(axis=1), 4, grid="sparse", level=2)
    assert (float(res.lower), float(res.upper)) == pytest.approx((-4.0, 4.0), abs=1e-12)


def test_bounds_contain_the_nominal_and_narrower_scales_the_box():
    """-(x^2 + y^2) is its own order-2 surrogate, with range [-2, 0] on [-1, 1]^2 and [-2 s^2, 0] on
    [-s, s]^2.  Its maximum is at the nominal, which the scan grid (an even number of nodes)
    misses: the bounds hold the nominal (the documented rule), on the full box and on the narrower one."""
    res = interval_analysis(lambda x: -(x[:, 0] ** 2 + x[:, 1] ** 2), 2, order=2)
    assert (float(res.lower), float(res.upper)) == pytest.approx((-2.0, 0.0), abs=1e-12)
    sub = narrower(res, 0.5)
    assert (float(sub.lower), float(sub.upper)) == pytest.approx((-0.5, 0.0), abs=1e-12)


def test_monte_carlo_includes_the_vertices():
    """Five random samples of x + y + z cannot reach its range [-3, 3]; with the vertices, as documented, the
    inner bounds are exact."""
    mc = monte_carlo(lambda x: x.sum(axis=1), 3, n=5)
    assert (float(mc.lower), float(mc.upper)) == (-3.0, 3.0)
