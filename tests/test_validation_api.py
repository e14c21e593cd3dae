"""Bad input to the Python API is refused with a ParameterError naming the parameter (found by an audit of the
public entry points): never a StopIteration or AttributeError from inside, never a silent NaN read as lambda = 0."""

import numpy as np
import pytest

import msds
from msds.uncertainty import RotorProblem, interval_analysis, interval_from_values, interval_points, monte_carlo


def _raises(match, f):
    with pytest.raises(msds.ParameterError, match=match):
        f()


def test_interval_analysis_refuses_non_finite_responses_and_empty_expansions():
    _raises(r"non-finite responses \(NaN or inf\) at 3 of 3 points", lambda: interval_analysis(
        lambda x: np.full(len(x), np.nan), 1, order=1))
    half = lambda x: np.where(x[:, 0] > 0, np.inf, 1.0)  # noqa: E731
    _raises(r"at 1 of 3 points, the first at x = \[0.707107\]", lambda: interval_analysis(half, 1, order=1))
    X = interval_points(1, order=2)
    _raises("non-finite", lambda: interval_from_values(np.r_[np.ones(len(X) - 1), np.nan], 1, order=2))
    _raises("one response per point", lambda: interval_analysis(lambda x: np.ones(len(x) + 1), 1, order=1))
    _raises(r"order must be an integer in \[1, inf\], got 0", lambda: interval_analysis(lambda x: x[:, 0], 1, order=0))
    _raises(r"level must be an integer in \[1, 8\], got 0",
            lambda: interval_analysis(lambda x: x[:, 0], 1, grid="sparse", level=0))
    _raises("scan_max_points must be an integer", lambda: interval_analysis(lambda x: x[:, 0], 1, scan_max_points=0))
    _raises("n must be an integer, got 2.5", lambda: monte_carlo(lambda x: x[:, 0], 1, n=2.5))
    _raises("seed must be an integer", lambda: monte_carlo(lambda x: x[:, 0], 1, n=4, seed=-1))
    assert interval_analysis(lambda x: 1 + 0.1 * x[:, 0], 1, order=2).lambda_peak == pytest.approx(0.1)


def test_unknown_discs_and_wrong_types_are_named(paper_rotor):
    ub = msds.unbalance_set(paper_rotor, ("disc1",), 1e-5)
    _raises(r"unknown disc 'nodisc' \(discs: disc1, disc2, disc3, disc4\)", lambda: msds.steady_state(
        paper_rotor, 580.0, [msds.Unbalance("nodisc", 1.0, 1e-5)]))
    _raises("speed must be a single number", lambda: msds.steady_state(paper_rotor, [500.0, 600.0], ub))
    _raises("points_per_rev must be an integer", lambda: msds.steady_state(paper_rotor, 500.0, ub, points_per_rev=2.5))
    _raises("n_modes must be an integer, got 2.5", lambda: msds.runup(paper_rotor, ub, speed_end=100.0, n_modes=2.5))
    _raises("progress must be a callable", lambda: msds.runup(paper_rotor, ub, speed_end=100.0, progress=5))
    _raises("initial_state must be finite", lambda: msds.transient(
        paper_rotor, ub, t_end=0.01, initial_state=(np.full(paper_rotor.n_dof, np.nan), np.zeros(paper_rotor.n_dof))))
    _raises(r"initial_state must be \(q0, v0\)", lambda: msds.transient(paper_rotor, ub, t_end=0.01, initial_state=5))
    _raises("fit must be an InterferenceFit", lambda: msds.bending_stiffness(1.5e-5))
    _raises("fit must be an InterferenceFit", lambda: msds.fit_state("x"))
    _raises("shaft must be a Material", lambda: msds.InterferenceFit(1e-5, shaft="steel"))
    _raises(r"interference must have one value per sleeve \(3: amb1, amb2, amb3\)",
            lambda: msds.assemble(msds.paper_model(), interference=1.5e-5))


@pytest.mark.parametrize("kw,match", [
    (dict(delta=1.0), r"delta must be in \(0.0, 0.01\], got 1.0"),
    (dict(disc="nodisc"), "unknown disc 'nodisc'"),
    (dict(unbalance=("disc9",)), "unknown disc 'disc9'"),
    (dict(unbalance="disc2"), "unbalance must be a tuple of one or more disc names"),
    (dict(speed_end=np.inf), "speed_end must be finite"),
    (dict(n_modes=2.5), "n_modes must be an integer"),
    (dict(stiffness_options=(("bogus", 1),)), "stiffness_options may set eta, section, units, reading"),
])
def test_a_rotor_problem_is_checked_when_made_not_when_solved(kw, match):
    _raises(match, lambda: RotorProblem(**kw))


def test_speeds_and_explorer_orders_are_checked(paper_rotor):
    from msds import widgets

    ub = msds.unbalance_set(paper_rotor, ("disc1",), 1e-5)
    _raises("speeds must be one speed or a 1-D array", lambda: msds.harmonic_response(paper_rotor, [[1.0, 2.0]], ub))
    _raises("speed must be a single number", lambda: msds.journal_amplitudes(paper_rotor, [1.0, 2.0], ub))
    _raises(r"order must be an integer in \[1, 8\], got -1", lambda: widgets.runup_explorer(order=-1))
