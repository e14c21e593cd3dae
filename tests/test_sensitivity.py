"""Sensitivity and the probabilistic view: exact indices of known functions, published Ishigami values, the
sampling estimate on the full model, and the distributions on the surrogate."""

import numpy as np
import pytest
from numpy.polynomial import chebyshev as npc
from numpy.polynomial import legendre as npl
from scipy.stats import truncnorm

from msds._validate import ParameterError
from msds.uncertainty import RotorProblem, collocation_points, fit, fit_sparse, interval_analysis, sparse_points
from msds.uncertainty.sensitivity import (InputDistribution, chebyshev_to_legendre, jansen_indices, one_at_a_time,
                                          response_distribution, sample_inputs, sleeve_energy_shares, sobol_indices)


def poly(x):
    """x1 + x2^2 + x1 x3: exact Sobol indices in closed form for any symmetric law."""
    x = np.atleast_2d(x)
    return x[:, 0] + x[:, 1] ** 2 + x[:, 0] * x[:, 2]


def poly_exact(m2, m4):
    """Indices of :func:`poly` for a symmetric law with moments E[x^2] = m2, E[x^4] = m4."""
    D1, D2, D13 = m2, m4 - m2**2, m2**2
    D = D1 + D2 + D13
    return np.array([D1, D2, 0.0]) / D, np.array([D1 + D13, D2, D13]) / D


def surrogate_of(f, r, n):
    X = collocation_points(r, n + 1)
    return fit(f(X), r, n, n + 1)


def test_chebyshev_to_legendre_reproduces_every_T_k():
    A = chebyshev_to_legendre(9)
    x = np.linspace(-1, 1, 37)
    np.testing.assert_allclose(npl.legvander(x, 9) @ A, npc.chebvander(x, 9), atol=1e-13)
    assert np.allclose(np.tril(A, -1), 0)  # T_k needs P_j with j <= k only


@pytest.mark.parametrize("method", ["legendre", "quadrature"])
def test_uniform_indices_of_a_polynomial_are_exact(method):
    s = sobol_indices(surrogate_of(poly, 3, 4), method=method)
    S, T = poly_exact(1 / 3, 1 / 5)
    np.testing.assert_allclose(s.first_order, S, atol=1e-12)
    np.testing.assert_allclose(s.total, T, atol=1e-12)
    assert s.variance == pytest.approx(1 / 3 + 4 / 45 + 1 / 9, rel=1e-12)
    assert s.mean == pytest.approx(1 / 3, rel=1e-12)
    assert sum(float(p) for p in s.partial.values()) == pytest.approx(1.0, abs=1e-12)
    assert float(s.partial[(0, 2)]) == pytest.approx((1 / 9) / (1 / 3 + 4 / 45 + 1 / 9), abs=1e-12)


def test_truncated_normal_indices_match_the_moments_of_the_law():
    law = truncnorm(-3.0, 3.0, scale=1 / 3)
    S, T = poly_exact(law.moment(2), law.moment(4))
    s = sobol_indices(surrogate_of(poly, 3, 4), "truncnorm", sigma=1 / 3)
    np.testing.assert_allclose(s.first_order, S, atol=1e-10)
    np.testing.assert_allclose(s.total, T, atol=1e-10)
    with pytest.raises(ParameterError, match="uniform law only"):
        sobol_indices(surrogate_of(poly, 3, 4), "truncnorm", method="legendre")


def test_ishigami_published_indices():
    """Ishigami (a = 7, b = 0.1) on [-pi, pi]^3: S = (0.3139, 0.4424, 0), S_T = (0.5576, 0.4424, 0.2437)
    (Saltelli et al. 2008, Global Sensitivity Analysis: The Primer, Sec. 4.9; the closed form below)."""
    a, b = 7.0, 0.1

    def ishigami(x):
        z = np.pi * np.atleast_2d(x)
        return np.sin(z[:, 0]) + a * np.sin(z[:, 1]) ** 2 + b * z[:, 2] ** 4 * np.sin(z[:, 0])

    D1 = 0.5 * (1 + b * np.pi**4 / 5) ** 2
    D2 = a**2 / 8
    D13 = b**2 * np.pi**8 * (1 / 18 - 1 / 50)
    D = D1 + D2 + D13
    s = sobol_indices(surrogate_of(ishigami, 3, 22))
    np.testing.assert_allclose(s.first_order, [D1 / D, D2 / D, 0.0], atol=2e-4)
    np.testing.assert_allclose(s.total, [(D1 + D13) / D, D2 / D, D13 / D], atol=2e-4)
    np.testing.assert_allclose(s.first_order, [0.3139, 0.4424, 0.0], atol=1e-4)  # the published digits
    np.testing.assert_allclose(s.total, [0.5576, 0.4424, 0.2437], atol=1e-4)


def test_vector_output_pointwise_and_aggregated():
    def f(x):
        x = np.atleast_2d(x)
        return np.stack([x[:, 0], 2 * x[:, 1], x[:, 0] + x[:, 1]], axis=1)

    s = sobol_indices(surrogate_of(f, 2, 2))
    np.testing.assert_allclose(s.first_order[:, 0], [1, 0], atol=1e-12)
    np.testing.assert_allclose(s.first_order[:, 1], [0, 1], atol=1e-12)
    np.testing.assert_allclose(s.first_order[:, 2], [0.5, 0.5], atol=1e-12)
    # variances 1/3, 4/3, 2/3: x1 carries 1/3 + 1/3 of the total 7/3
    np.testing.assert_allclose(s.aggregated_first_order, [2 / 7, 5 / 7], atol=1e-12)
    d = s.to_dict(["amb1", "amb2"])
    assert d["variables"] == ["amb1", "amb2"] and len(d["first_order_pointwise"]) == 3


def test_jansen_estimator_converges_on_the_polynomial():
    S, T = poly_exact(1 / 3, 1 / 5)
    j = jansen_indices(poly, 3, 4096, seed=1)
    assert j.evaluations == 4096 * 5
    np.testing.assert_allclose(j.first_order, S, atol=0.01)
    np.testing.assert_allclose(j.total, T, atol=0.01)


def test_surrogate_indices_match_sampling_on_the_full_model():
    """The steady amplitude at 580 rad/s, 90 % uncertain degree: indices from the 125-point surrogate against
    the Saltelli/Jansen estimate from 5120 full-model solves.  Tolerance 0.002 on S_i and S_T (the estimators'
    sampling error at n = 1024 with centred outputs, measured 3e-4)."""
    prob = RotorProblem(response="steady", degree=0.9)
    res = interval_analysis(prob, prob.r)
    s = sobol_indices(res.surrogate)
    j = jansen_indices(prob, prob.r, 1024, seed=0)
    np.testing.assert_allclose(s.first_order, j.first_order, atol=0.002)
    np.testing.assert_allclose(s.total, j.total, atol=0.002)
    assert s.total[1] > 0.5  # the AMB 2 fit dominates here


def test_surrogate_indices_of_the_runup_peak_match_sampling():
    """The run-up peak of disc 1 (to 600 rad/s, past the peak), 90 %: surrogate indices against 2560 full run-ups
    (n = 512).  Tolerance 0.03: measured on the calibrated preset, the order-4 surrogate is within 0.017 of
    the n = 512 estimate and order 6 within 0.01, while n = 128 itself is 0.06 off (its sampling error).
    Both sides march with etd-bands (the test is of the indices, not of the march; 3.4x faster here): its
    differences are 0.018 and 0.015 against the uniform march's 0.017 and 0.014."""
    prob = RotorProblem(response="runup", target="peak", degree=0.9, speed_end=600.0, method="etd-bands")
    s = sobol_indices(interval_analysis(prob, prob.r).surrogate)
    j = jansen_indices(prob, prob.r, 512, seed=0)
    np.testing.assert_allclose(s.first_order, j.first_order, atol=0.03)
    np.testing.assert_allclose(s.total, j.total, atol=0.03)


def test_one_at_a_time_bands_of_a_separable_function():
    f = lambda x: 2.0 + 0.1 * x[:, 0] - 0.05 * x[:, 1] ** 2 + 0 * x[:, 2]  # noqa: E731
    o = one_at_a_time(surrogate_of(f, 3, 3), points=41)
    np.testing.assert_allclose(o.lower, [1.9, 1.95, 2.0], atol=1e-12)
    np.testing.assert_allclose(o.upper, [2.1, 2.0, 2.0], atol=1e-12)
    np.testing.assert_allclose(o.lambda_peak, [0.05, 0.025, 0.0], atol=1e-12)
    with pytest.raises(ParameterError, match="odd"):
        one_at_a_time(surrogate_of(f, 3, 3), points=40)


@pytest.mark.parametrize("kind", ["uniform", "truncnorm"])
def test_distribution_quantiles_of_a_linear_response(kind):
    f = lambda x: 1.0 + 0.1 * x[:, 0] + 0 * x[:, 1]  # noqa: E731
    s = surrogate_of(f, 2, 2)
    d = response_distribution(s, distribution=kind, n=200000, seed=3, quantiles=(0.05, 0.95), bounds=(0.9, 1.1))
    law = InputDistribution(kind)
    np.testing.assert_allclose(d.quantiles_change, 0.1 * law.ppf(np.array([0.05, 0.95])), atol=1e-3)
    assert d.std_change == pytest.approx(0.1 * np.sqrt(law.variance()), rel=1e-2)
    assert d.envelope == pytest.approx((-0.1, 0.1))
    assert d.change.min() >= d.envelope[0] - 1e-12 and d.change.max() <= d.envelope[1] + 1e-12


def test_truncated_normal_samples_stay_in_the_box_and_have_its_variance():
    x = sample_inputs(100000, 2, "truncnorm", sigma=0.5, seed=0)
    assert np.abs(x).max() <= 1.0
    assert np.var(x) == pytest.approx(truncnorm(-2, 2, scale=0.5).var(), rel=2e-2)


def test_bad_inputs_are_refused():
    with pytest.raises(ParameterError, match="distribution"):
        InputDistribution("normal")
    with pytest.raises(ParameterError, match="sigma"):
        InputDistribution("truncnorm", sigma=0.0)
    X = sparse_points(3, 2)
    with pytest.raises(ParameterError, match="tensor"):
        sobol_indices(fit_sparse(poly(X), X, 3, 2))


def test_sleeve_energy_shares_are_the_rayleigh_derivative():
    """For an undamped, (nearly) non-rotating rotor the strain-energy share of a span is exactly
    d(omega^2)/omega^2 per relative change of its stiffness (Rayleigh's quotient); checked by a finite
    difference of 1e-5 (tolerance 1e-3 relative).  With the AMB damping and the gyroscopics at 580 rad/s it is
    only indicative (the notebook says so)."""
    import dataclasses

    from msds.solvers.harmonic import unbalance_set
    from msds.solvers.modes import modes

    prob = RotorProblem(response="steady", degree=0.9)
    rotor = dataclasses.replace(prob.rotor(), C=np.zeros_like(prob.rotor().C))
    ub = unbalance_set(rotor, prob.unbalance, 2e-5)
    e, mb = sleeve_energy_shares(rotor, 1e-3, ub)
    assert e.sum() == pytest.approx(mb.sleeve_energy_fraction, rel=1e-9)
    assert e.min() > 0
    w0 = mb.frequency
    for j in range(3):  # a central difference of omega^2 in the sleeve's factor (second-order accurate)
        w2 = []
        for h in (1e-5, -1e-5):
            f = np.ones(3)
            f[j] = 1 + h
            m = modes(rotor, 1e-3, factors=f)
            w2.append(m.natural_frequencies[np.argmin(np.abs(m.natural_frequencies - w0))] ** 2)
        assert (w2[0] - w2[1]) / (2e-5 * w0**2) == pytest.approx(e[j], rel=1e-3)


def test_truncated_normal_quadrature_is_converged_by_default():
    """An order-8 surrogate of a smooth function: the default quadrature equals 128 nodes per axis to 1e-12."""
    X = collocation_points(3, 9)
    s = fit(np.exp(X[:, 0]) * np.cos(2 * X[:, 1]) + X[:, 2] ** 3, 3, 8, 9)
    a, b = sobol_indices(s, "truncnorm"), sobol_indices(s, "truncnorm", quad_points=128)
    np.testing.assert_allclose(a.first_order, b.first_order, atol=1e-12)
    np.testing.assert_allclose(a.total, b.total, atol=1e-12)


def test_aggregated_indices_of_a_vector_output_by_both_methods():
    """f = (x1 + x2, x1 x3), uniform: variances 2/3 (1/3 from each of x1, x2) and 1/9 (all of it the x1-x3
    interaction), summed 7/9, so the aggregated S = (3/7, 3/7, 0) and S_T = (4/7, 3/7, 1/7).  Exact from the
    surrogate (1e-12); from 4096 x 5 samples within 0.01 (the estimators' error at this n, as for the scalar
    polynomial above)."""
    def f(x):
        x = np.atleast_2d(x)
        return np.stack([x[:, 0] + x[:, 1], x[:, 0] * x[:, 2]], axis=1)

    S, T = np.array([3, 3, 0]) / 7, np.array([4, 3, 1]) / 7
    s = sobol_indices(surrogate_of(f, 3, 2))
    np.testing.assert_allclose(s.aggregated_first_order, S, atol=1e-12)
    np.testing.assert_allclose(s.aggregated_total, T, atol=1e-12)
    j = jansen_indices(f, 3, 4096, seed=1)
    np.testing.assert_allclose(j.aggregated_first_order, S, atol=0.01)
    np.testing.assert_allclose(j.aggregated_total, T, atol=0.01)
    d = j.to_dict()
    assert d["total"] == pytest.approx(T.tolist(), abs=0.01)


def test_interactions_in_the_plain_data_are_the_shares_of_two_or_more_variables():
    """poly = x1 + x2^2 + x1 x3: its one interaction is x1-x3, D_13 / D = (1/9) / (1/3 + 4/45 + 1/9); the
    first-order shares are not interactions (they are ``first_order``)."""
    d = sobol_indices(surrogate_of(poly, 3, 4)).to_dict()
    assert set(d["interactions"]) == {"x1+x2", "x1+x3", "x2+x3", "x1+x2+x3"}
    expected = {"x1+x2": 0.0, "x1+x3": (1 / 9) / (1 / 3 + 4 / 45 + 1 / 9), "x2+x3": 0.0, "x1+x2+x3": 0.0}
    for k, val in expected.items():
        assert d["interactions"][k] == pytest.approx(val, abs=1e-12), k


def test_distribution_of_the_peak_of_a_vector_response():
    """The peak of (1 + 0.1 x1, 1 + 0.1 x2) is 1 + 0.1 max(x1, x2); for independent uniforms
    P(max <= t) = ((t + 1)/2)^2, so the q-quantile of the change is 0.1 (2 sqrt(q) - 1).  2e5 samples: the
    quantiles within 1e-3 (their sampling error is about 3e-4 here)."""
    f = lambda x: 1.0 + 0.1 * x[:, :2]  # noqa: E731
    q = np.array([0.05, 0.5, 0.95])
    d = response_distribution(surrogate_of(f, 2, 1), n=200000, seed=3, quantiles=q)
    np.testing.assert_allclose(d.quantiles_change, 0.1 * (2 * np.sqrt(q) - 1), atol=1e-3)


def test_truncated_normal_sigma_reaches_the_samples():
    """sigma = 0.5 (a 2-sigma band): the quantiles of 1 + 0.1 x1 are 0.1 times scipy's truncnorm(-2, 2, scale=0.5)
    quantiles and its std 0.1 times that law's (not the default sigma = 1/3's: std 0.440 against 0.329 half-widths,
    5 % quantile -0.736 against -0.544).  2e5 samples: 1e-3 on the quantiles, 1 % on the std."""
    f = lambda x: 1.0 + 0.1 * x[:, 0] + 0 * x[:, 1]  # noqa: E731
    law = truncnorm(-2.0, 2.0, scale=0.5)
    d = response_distribution(surrogate_of(f, 2, 2), distribution="truncnorm", sigma=0.5, n=200000, seed=3,
                              quantiles=(0.05, 0.95))
    np.testing.assert_allclose(d.quantiles_change, 0.1 * law.ppf([0.05, 0.95]), atol=1e-3)
    assert d.std_change == pytest.approx(0.1 * law.std(), rel=1e-2)
    assert InputDistribution("truncnorm", 0.5).variance() == pytest.approx(law.var(), rel=1e-12)


def test_one_at_a_time_bands_hold_a_given_nominal():
    """A nominal (e.g. the full model's) above the surrogate's range: every band reaches up to it (documented),
    and lambda_peak is Eq. (22) with it, max(Z^c - lower, upper - Z^c) / Z^c."""
    f = lambda x: 2.0 + 0.1 * x[:, 0] + 0 * x[:, 1]  # noqa: E731
    o = one_at_a_time(surrogate_of(f, 2, 2), nominal=2.2, points=41)
    np.testing.assert_allclose(o.lower, [1.9, 2.0], atol=1e-12)
    np.testing.assert_allclose(o.upper, [2.2, 2.2], atol=1e-12)
    np.testing.assert_allclose(o.lambda_peak, [0.3 / 2.2, 0.2 / 2.2], atol=1e-12)
