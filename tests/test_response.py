"""Unbalance response: run-up and steady state against independent solutions."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from msds._validate import ParameterError
from msds.fe import assemble
from msds.parameters import Disc, LinearBearing, Material, RotorModel, Shaft
from msds.solvers.harmonic import Unbalance, harmonic_response, steady_state, unbalance_set
from msds.solvers.runup import RunUp, StepAccuracyWarning, envelope, reduce, runup, transient, window_centres


@pytest.fixture(scope="module")
def ub(paper_rotor):
    return unbalance_set(paper_rotor, ("disc2", "disc3"), 2e-5)


def full_model_ivp(rotor, ub, w0, w1, alpha, rtol=1e-9):
    """Reference: the full model in first-order form, scipy DOP853, from the steady state at w0; a function of
    time giving the displacement of every DOF (an array, one row a DOF)."""
    n = rotor.n_dof
    Minv = np.linalg.inv(rotor.M)
    G = rotor.gyroscopic(1.0)
    pats = []
    for u in ub:
        s = 0 if u.disc in ("disc1", "disc2") else 1
        ix, iy = rotor.disc_dofs[rotor.disc_index(u.disc)]
        pats.append((rotor.speed_ratios[s], ix, iy, u.moment))

    def rhs(t, z):
        q, qd = z[:n], z[n:]
        w = w0 + alpha * t
        F = np.zeros(n)
        for rs, ix, iy, me in pats:
            ph = rs * (w0 * t + 0.5 * alpha * t * t)
            pd, pdd = rs * w, rs * alpha
            F[ix] += me * (pd**2 * np.cos(ph) + pdd * np.sin(ph))
            F[iy] += me * (pd**2 * np.sin(ph) - pdd * np.cos(ph))
        return np.concatenate([qd, Minv @ (F - (rotor.C + w * G) @ qd - rotor.K @ q)])

    resp = harmonic_response(rotor, [w0], ub)
    q0 = sum(np.real(Q[0]) for _, (Om, Q) in resp.items())
    v0 = sum(np.real(1j * Om[0] * Q[0]) for _, (Om, Q) in resp.items())
    t_end = (w1 - w0) / alpha
    sol = solve_ivp(rhs, (0, t_end), np.concatenate([q0, v0]), method="DOP853", rtol=rtol, atol=1e-14,
                    dense_output=True)
    return lambda t: sol.sol(t)[:n]


@pytest.fixture(scope="module")
def resonance_ivp(paper_rotor, ub):
    """The full model's run-up 500 -> 660 rad/s through the 580 rad/s critical (every DOF), shared by the disc's and
    the journals' tests below: one DOP853 solve (8 s) instead of one per test."""
    return full_model_ivp(paper_rotor, ub, 500.0, 660.0, 500.0)


def test_runup_matches_solve_ivp_through_resonance(paper_rotor, ub, resonance_ivp):
    """Segment 500 -> 660 rad/s through the 580 rad/s critical: within 0.5 % of the peak."""
    r = paper_rotor
    ours = runup(r, ub, speed_start=500.0, speed_end=660.0, alpha=500.0, initial="steady")
    ix, iy = r.disc_dofs[0]
    q = resonance_ivp(ours.t)  # the reference's dense output at our time points
    x, y = q[ix], q[iy]
    peak = np.hypot(x, y).max()
    assert np.abs(np.hypot(ours.x, ours.y) - np.hypot(x, y)).max() < 0.005 * peak
    assert np.abs(ours.x - x).max() < 0.005 * peak and np.abs(ours.y - y).max() < 0.005 * peak
    from msds.solvers.runup import RunUp
    ref = RunUp(ours.t, ours.speed, x, y, ours.dt, r.n_dof, "disc1", phase=ours.phase)
    a_ref = envelope(ref).amplitude
    a_our = envelope(ours).amplitude
    assert np.abs(a_our - a_ref).max() < 0.005 * a_ref.max()
    assert ours.peak_speed == pytest.approx(ref.peak_speed, rel=2e-3)


def test_etd_equals_rk4_with_every_mode(paper_rotor, ub):
    """The exponential integrator and classical RK4 (each inside its own stability limit) agree through a
    resonance, all modes kept, with sleeve factors away from 1 (the explicit part of the ETD scheme)."""
    f = np.array([[1.0, 1.0, 1.0], [0.8, 1.2, 0.9]])
    kw = dict(speed_start=500.0, speed_end=600.0, alpha=500.0, initial="steady", factors=f, cutoff=np.inf)
    a = runup(paper_rotor, ub, method="etd", **kw)
    b = runup(paper_rotor, ub, method="rk4", **kw)
    assert b.dt < 0.1 * a.dt  # RK4 is held back by the stiff, damped modes; ETD is not
    bx = np.array([np.interp(a.t, b.t, b.x[i]) for i in range(2)])
    # The default ETD step (12 per period of the top excitation, shortened for stability) is within
    # 2.5e-4 of the peak here; RK4's much smaller stable step is far more accurate.
    assert np.abs(a.x - bx).max() < 5e-4 * np.abs(bx).max()


def test_heavy_damping_is_stable(ub):
    """Bearing damping of 1e5 N s/m: the step accounts for the damped eigenvalues (RK4) or treats them
    exactly (ETD); both agree with an implicit full-model reference (scipy Radau)."""
    L, d, m = 0.8, 0.02, 12.0
    sh = Shaft("s", tuple(np.linspace(0, L, 7)), d / 2, 0.0)
    model = RotorModel((sh,), (Disc("d", "s", 3, m, 0.05, 0.1),),
                       bearings=(LinearBearing("a", "s", 0, 5e5, 5e5, 1e5, 1e5),
                                 LinearBearing("b", "s", 6, 5e5, 5e5, 1e5, 1e5)))
    r = assemble(model)
    u = [Unbalance("d", m, 1e-5)]
    kw = dict(speed_start=100.0, speed_end=300.0, alpha=2000.0, disc="d", cutoff=np.inf, initial="steady")
    a = runup(r, u, method="etd", **kw)
    # RK4's stable step is set by the damped eigenvalues (150,000 steps to 300 rad/s, 8 s of the suite): its first
    # quarter (100-150 rad/s, about 38,000 steps) shows the same stability and accuracy.
    b = runup(r, u, method="rk4", **dict(kw, speed_end=150.0))
    assert np.all(np.isfinite(a.x)) and np.all(np.isfinite(b.x))
    n = r.n_dof
    Minv = np.linalg.inv(r.M)
    ix = r.disc_dofs[0]
    # z' = (A0 + w(t) A1) z + f(t), the matrices formed once (the right-hand side is called 50,000 times)
    A0 = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ r.K, -Minv @ r.C]])
    A1 = np.block([[np.zeros((n, n)), np.zeros((n, n))], [np.zeros((n, n)), -Minv @ r.gyroscopic(1.0)]])
    mx, my = Minv[:, ix[0]], Minv[:, ix[1]]

    def rhs(t, z):
        w = 100.0 + 2000.0 * t
        ph = 100.0 * t + 1000.0 * t * t
        dz = A0 @ z + w * (A1 @ z)
        dz[n:] += m * 1e-5 * ((w**2 * np.cos(ph) + 2000.0 * np.sin(ph)) * mx
                              + (w**2 * np.sin(ph) - 2000.0 * np.cos(ph)) * my)
        return dz

    resp = harmonic_response(r, [100.0], u)
    z0 = np.concatenate([np.real(resp[0][1][0]), np.real(1j * 100.0 * resp[0][1][0])])
    # rtol 1e-8: within 6e-12 (relative to the peak) of the solution at 1e-10, far inside the 1e-4 compared below
    sol = solve_ivp(rhs, (0, 0.1), z0, method="Radau", rtol=1e-8, atol=1e-16, t_eval=a.t)
    ref = sol.y[ix[0]]
    assert np.abs(a.x - ref).max() < 1e-4 * np.abs(ref).max()
    early = a.t <= b.t[-1]
    assert early.sum() > 10 and np.abs(np.interp(a.t[early], b.t, b.x) - ref[early]).max() < 1e-4 * np.abs(ref).max()


def test_order_four(paper_rotor, ub):
    """Observed order of the time march (plain truncation so no stiff Ritz vectors limit the step)."""
    red = reduce(paper_rotor, max_frequency=1500.0)
    kw = dict(speed_start=500.0, speed_end=560.0, alpha=500.0, reduced=red, initial="steady")
    hs = [4e-4, 2e-4, 1e-4]
    for method in ("rk4", "etd"):
        ref = runup(paper_rotor, ub, dt=1e-5, method=method, **kw)
        errs = []
        for h in hs:
            res = runup(paper_rotor, ub, dt=h, method=method, **kw)
            errs.append(abs(res.x[..., -1] - ref.x[..., -1]) + abs(res.y[..., -1] - ref.y[..., -1]))
        rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
        assert np.all(rates > 3.5), (method, rates)


def test_energy_conserved_without_damping():
    """Free vibration at constant speed with C = 0: gyroscopic forces do no work, so T + U stays constant.

    Our RK4 march (all modes, so the reduced energy is the full one) from a static deflection."""
    sh = Shaft("s", tuple(np.linspace(0, 0.6, 7)), 0.015)
    d = Disc.from_geometry("d", "s", 4, density=7800, thickness=0.03, outer_radius=0.12, inner_radius=0.015)
    model = RotorModel((sh,), (d,), (), (LinearBearing("a", "s", 0, 1e6, 1e6), LinearBearing("b", "s", 6, 1e6, 1e6)))
    r = assemble(model)
    red = reduce(r)
    q0 = np.linalg.solve(r.K, np.eye(r.n_dof)[4 * 4])  # static deflection under a unit force at the disc
    res = transient(r, [], speed_start=800.0, alpha=0.0, t_end=0.05, reduced=red, dt=5e-6, disc="d", method="etd",
                    initial_state=(q0, np.zeros_like(q0)))
    n = red.basis.shape[1]

    def energy(z):
        return 0.5 * z[n:] @ z[n:] + 0.5 * z[:n] @ red.K_base @ z[:n] + 0.5 * z[:n] @ red.K_sleeves.sum(0) @ z[:n]

    z0 = np.concatenate([red.basis.T @ r.M @ q0, np.zeros(n)])
    assert energy(res.state) == pytest.approx(energy(z0), rel=1e-6)
    assert np.abs(res.x).max() > 0  # it did vibrate


def test_static_enrichment_options(paper_rotor, ub):
    """Static correction vectors: the "basis" option (unit loads at the loaded and output discs) adds 6 vectors;
    the sleeve and bearing vectors of ``reduce(static=...)`` bring a 12-mode basis within 0.5 % of the exact
    steady amplitude at constant speed, where 12 modes alone are 1 % off.  On the uniform march: the banded one's
    dense output overshoots between its steps where the start excites the stiff static vectors (see ``reduce``)."""
    ss = steady_state(paper_rotor, 580.0, ub, points_per_rev=400)
    tr = transient(paper_rotor, ub, speed_start=580.0, alpha=0.0, t_end=0.1, initial="steady", n_modes=12,
                   static_correction="basis")
    assert tr.n_modes == 12 + 6
    plain = transient(paper_rotor, ub, speed_start=580.0, alpha=0.0, t_end=0.1, initial="steady",
                      reduced=reduce(paper_rotor, max_frequency=0.0, n_modes=12))
    red = reduce(paper_rotor, max_frequency=0.0, n_modes=12, static=("sleeves", "bearings"))
    rich = transient(paper_rotor, ub, speed_start=580.0, alpha=0.0, t_end=0.1, initial="steady", reduced=red,
                     method="etd")
    assert abs(plain.radius.max() / ss.amplitude - 1) > 0.005
    assert rich.radius.max() == pytest.approx(ss.amplitude, rel=0.005)


def test_static_basis_is_mass_normalised_with_diagonal_stiffness(paper_rotor):
    """reduce's promise for an enriched basis (the Rayleigh-Ritz solve after the static vectors): X^T M X = I and
    X^T K X = diag(frequencies^2), column by column, so that ``frequencies[i]`` is the Ritz value of ``basis[:, i]``
    (without the solve the static columns are M-orthonormal but couple through K).  Within 1e-9: rounding of
    eigh on a matrix with eigenvalues from 1e3 to 1e10 (rad/s)^2."""
    red = reduce(paper_rotor, max_frequency=0.0, n_modes=12, static=("sleeves", "bearings"), static_discs=("disc1",))
    X, w2 = red.basis, red.frequencies**2
    assert X.shape[1] > 12 and np.all(np.diff(w2) >= 0)
    np.testing.assert_allclose(X.T @ paper_rotor.M @ X, np.eye(X.shape[1]), rtol=0, atol=1e-9)
    scale = np.sqrt(np.outer(w2, w2))  # a relative measure for both the diagonal and the coupling terms
    np.testing.assert_allclose((X.T @ paper_rotor.K @ X) / scale, np.eye(X.shape[1]), rtol=0, atol=1e-9)


def test_steady_state_matches_long_transient(paper_rotor, ub):
    """From rest at constant speed, long enough for the slowest excited free mode to decay by e^-6 (21 s at
    300 rad/s, 66 s at 580); at 900 rad/s that would be 213 s (730,000 steps, 13 s of the suite), so there the
    march starts on the steady state and must keep it for 2 s (290 revolutions): a forcing or a phase that differs
    from the harmonic solution's sets the slowly decaying free modes going, a beat far above the 1 %."""
    from msds.solvers import modes

    for w, initial in ((300.0, "rest"), (580.0, "rest"), (900.0, "steady")):
        if initial == "rest":
            m = modes(paper_rotor, w)
            low = m.natural_frequencies < 3000  # the modes a 0-1080 rad/s forcing excites
            t_end = 6.0 / np.min(m.damping_ratios[low] * m.natural_frequencies[low])
        else:
            t_end = 2.0
        ss = steady_state(paper_rotor, w, ub, points_per_rev=400)
        tr = transient(paper_rotor, ub, speed_start=w, alpha=0.0, t_end=t_end, initial=initial)
        late = tr.radius[tr.t > t_end - 10 * 2 * np.pi / w]  # the last 10 revolutions (two common periods)
        assert late.max() == pytest.approx(ss.amplitude, rel=0.01), w


def test_isotropic_synchronous_orbit_is_circular_and_forward(paper_rotor):
    ub1 = unbalance_set(paper_rotor, ("disc2",), 2e-4)  # inner unbalance only: one frequency
    ss = steady_state(paper_rotor, 580.0, ub1, points_per_rev=256)
    rad = np.hypot(ss.x, ss.y)
    assert np.ptp(rad) < 1e-9 * rad.max()  # circular
    ang = np.unwrap(np.arctan2(ss.y, ss.x))
    assert ang[-1] - ang[0] == pytest.approx(2 * np.pi, rel=1e-6)  # one forward (counter-clockwise) turn
    rs = harmonic_response(paper_rotor, [580.0], ub1)[0][1][0]
    ix, iy = paper_rotor.disc_dofs[0]
    assert abs(rs[ix] - 1j * rs[iy]) < 1e-9 * abs(rs[ix])  # Y = -i X: forward



def test_jeffcott_unbalance_response_is_the_closed_form():
    """A 10 kg disc (no inertia) on one isotropic damped bearing (k, c) at its node, the shaft nearly massless: the
    disc's own unbalance m e at phase phi gives X = m e Omega^2 e^{i phi} / (k - m_t Omega^2 + i c Omega),
    Y = -i X (m_t adds the shaft's 1.6e-4 kg, which moves with the disc), below, at and far above the critical
    (where X -> -e e^{i phi}: the disc turns about its centre of mass).  The orbit starts at (Re X, Re Y) and its
    radius is |X|.  Within 1e-7: the FE model's only other terms are the shaft's tilt inertia and rounding (6e-9)."""
    m, k, zeta, e, phi = 10.0, 1e6, 0.05, 1e-4, 0.7
    c, wn = 2 * zeta * np.sqrt(k * m), np.sqrt(k / m)
    sh = Shaft("s", (0.0, 0.25, 0.5), 0.01, 0.0, Material(rho=1.0))
    r = assemble(RotorModel((sh,), (Disc("d", "s", 1, m, 0.0, 0.0),), (),
                            (LinearBearing("b", "s", 1, k, k, cxx=c, cyy=c),)))
    ub = unbalance_set(r, ("d",), e, phases=(phi,))
    w = np.array([0.5, 1.0, 2.0, 10.0]) * wn
    X = m * e * w**2 * np.exp(1j * phi) / (k - (m + np.pi * 0.01**2 * 0.5) * w**2 + 1j * c * w)
    Q = harmonic_response(r, w, ub)[0][1]
    ix, iy = r.disc_dofs[0]
    np.testing.assert_allclose(Q[:, ix], X, rtol=1e-7)
    np.testing.assert_allclose(Q[:, iy], -1j * X, rtol=1e-7)
    ss = steady_state(r, wn, ub)
    np.testing.assert_allclose([ss.x[0], ss.y[0], ss.amplitude], [X[1].real, (-1j * X[1]).real, abs(X[1])],
                               rtol=1e-7)


def test_two_frequency_orbit_period(paper_rotor, ub):
    ss = steady_state(paper_rotor, 580.0, ub, points_per_rev=100)
    assert ss.t[-1] == pytest.approx(5 * 2 * np.pi / 580.0)  # r_u = 6/5: 5 inner revolutions
    assert abs(ss.x[0] - ss.x[-1]) < 1e-6 * np.abs(ss.x).max()


def test_batched_equals_looped(paper_rotor, ub):
    """Inside 1 +/- ETD_DEVIATION a sample's run-up does not depend on its batch (one grid, one linear part for
    every such batch); outside it a lone sample's exponential march is linearised at its own factors (no explicit
    sleeve term) and the batch's at the middle of its box (here 1): both within the two marches' step errors of
    the RK4 reference (7e-4 on the nominal sample of this short run-up)."""
    f = np.array([[1.0, 1.0, 1.0], [0.8, 1.2, 0.9], [1.2, 0.8, 1.1]])
    kw = dict(speed_start=400.0, speed_end=450.0, alpha=500.0)
    batch = runup(paper_rotor, ub, factors=f, **kw)
    for i in range(3):
        one = runup(paper_rotor, ub, factors=f[i], **kw)
        np.testing.assert_allclose(batch.x[i], one.x, rtol=1e-10, atol=1e-18)
    wide = np.array([[1.0, 1.0, 1.0], [0.6, 1.3, 0.9], [1.4, 0.7, 1.1]])
    with pytest.warns(StepAccuracyWarning):
        batch = runup(paper_rotor, ub, factors=wide, **kw)
    ref = runup(paper_rotor, ub, factors=wide, method="rk4", **kw)
    for i in range(3):
        one = runup(paper_rotor, ub, factors=wide[i], **kw)
        assert one.peak_amplitude == pytest.approx(ref.peak_amplitude[i], rel=1.5e-3), i
        assert batch.peak_amplitude[i] == pytest.approx(ref.peak_amplitude[i], rel=1.5e-3), i
    # A lone sample far from 1 (one sleeve stiffer, one much softer): linearised at itself it is within 1e-4 of RK4
    # (6.6e-5 measured); linearised at 1, as before, its peak was 5 % low on this run (33 % on 0-1500 rad/s).
    far = [[1.53, 0.144, 1.0]]
    kw_far = dict(speed_start=0.0, speed_end=600.0, alpha=500.0)
    one = runup(paper_rotor, ub, factors=far, **kw_far).peak_amplitude[0]
    assert one == pytest.approx(runup(paper_rotor, ub, factors=far, method="rk4", **kw_far).peak_amplitude[0],
                                rel=2e-4)
    f = wide
    hb = harmonic_response(paper_rotor, [580.0, 600.0], ub, f)
    for i in range(3):
        h1 = harmonic_response(paper_rotor, [580.0, 600.0], ub, f[i])
        for s in hb:
            np.testing.assert_allclose(hb[s][1][i], h1[s][1], rtol=1e-12)


def test_paper_forcing_resonates_at_half_speed():
    """Eq. (3)'s sin(w(t) t) has phase w t = 2 x (alpha t^2 / 2): a resonance at w_n shows at about w_n / 2."""
    L, d, kb, m = 0.8, 0.02, 5e5, 12.0
    sh = Shaft("s", tuple(np.linspace(0, L, 5)), d / 2, 0.0)
    model = RotorModel((sh,), (Disc("d", "s", 2, m, 0.05, 0.1),),
                       bearings=(LinearBearing("a", "s", 0, kb, kb, 150.0, 150.0),
                                 LinearBearing("b", "s", 4, kb, kb, 150.0, 150.0)))
    r = assemble(model)
    from msds.solvers import modes

    wn = modes(r, 0.0, n_modes=1).natural_frequencies[0]  # includes the shaft's own mass
    u = [Unbalance("d", m, 1e-5)]
    # A slow sweep keeps the run-up lag small: about 2.3 sqrt(alpha) / wn ~ 5 % at alpha = 5.
    ex = runup(r, u, speed_end=1.6 * wn, alpha=5.0, disc="d", n_modes=4)
    pp = runup(r, u, speed_end=1.6 * wn, alpha=5.0, forcing="paper", disc="d", n_modes=4)
    assert ex.peak_speed == pytest.approx(wn, rel=0.06)
    # The doubled phase also sweeps the forcing frequency at 2 alpha (the lag grows like sqrt(sweep rate)
    # over frequency: about 2 sqrt(2) times the exact case's relative lag), so its peak lags more.
    assert wn / 2 < pp.peak_speed < 1.12 * wn / 2
    assert pp.peak_speed < 0.6 * ex.peak_speed


@pytest.mark.parametrize("kw,needle", [
    (dict(alpha=-1.0), "alpha"), (dict(speed_end=-5.0), "speed_end"), (dict(forcing="sin"), "forcing"),
    (dict(dt=1.0), "dt"), (dict(factors=[1.0, 1.0]), "factors"), (dict(initial="hot"), "initial"),
    (dict(speed_start=-1.0), "speed_start must be >= 0"), (dict(factors=[1.0, 0.0, 1.0]), "factors must be > 0"),
])
def test_runup_bad_input(paper_rotor, ub, kw, needle):
    with pytest.raises(ParameterError, match=needle):
        runup(paper_rotor, ub, **{"speed_end": 100.0, **kw})


def test_unknown_disc_and_negative_eccentricity(paper_rotor):
    with pytest.raises(ParameterError, match="disc9"):
        unbalance_set(paper_rotor, ("disc9",), 1e-5)
    with pytest.raises(ParameterError, match="eccentricity"):
        unbalance_set(paper_rotor, ("disc1",), -1e-5)


def test_envelope_follows_the_trace(paper_rotor, ub):
    """One-revolution windows: the envelope's maximum is the trace's largest radius, each window's value is a
    sample of the trace at the instant it reports or the radius interpolated at one of its edges, never below
    its samples, and the windows tile the trace by whole revolutions."""
    res = runup(paper_rotor, ub, speed_start=0.0, speed_end=700.0, alpha=500.0)
    env = envelope(res)
    assert env.amplitude.max() == res.radius.max() == res.peak_amplitude
    assert res.peak_speed == res.speed[np.argmax(res.radius)]
    starts, ends, _ = window_centres(res.t, res.speed, res.phase)
    np.testing.assert_array_equal(env.amplitude >= np.maximum.reduceat(res.radius, starts), True)
    on_sample = np.isin(env.speed_at_max, res.speed)
    at = np.searchsorted(res.speed, env.speed_at_max[on_sample])
    np.testing.assert_array_equal(res.radius[at], env.amplitude[on_sample])
    # The others are read at an edge: between the last sample of a window and the first of the next.
    edges = res.speed[starts[1:] - 1], res.speed[starts[1:]]
    for w in np.nonzero(~on_sample)[0]:
        assert any(lo <= env.speed_at_max[w] <= hi for lo, hi in zip(*edges)), w
    assert 0 < on_sample.mean() < 1  # both happen on this run-up
    n_rev = res.phase[-1] / (2 * np.pi)
    assert env.speed.size == int(np.floor(n_rev)) + 1
    # Window centres: the speed at the mean phase of each revolution (w = sqrt(2 alpha phi) from rest).
    np.testing.assert_allclose(env.speed[:-1], np.sqrt(2 * 500.0 * 2 * np.pi * (np.arange(env.speed.size - 1) + 0.5)),
                               rtol=5e-3)  # the windows' ends are time steps: within one step's phase
    # A longer window can only raise each value, and its maximum is the same.
    env5 = envelope(res, revolutions=5)
    assert env5.amplitude.max() == env.amplitude.max()
    assert env5.speed.size == int(np.floor(n_rev / 5)) + 1


def test_envelope_reads_a_window_at_its_edges():
    """A radius that grows linearly in time on a coarse grid: each window's largest radius is at its end edge, which
    falls between two samples; the envelope reads it there (exact for a linear radius), where the largest sample of
    the window is up to a step's growth below it."""
    alpha, h = 40.0, 0.013
    t = np.arange(0.0, 2.0 + h / 2, h)
    phase = 0.5 * alpha * t * t
    rad = 1.0 + 0.5 * t
    res = RunUp(t, alpha * t, rad * np.cos(3 * phase), rad * np.sin(3 * phase), h, 4, "d", phase=phase)
    env = envelope(res)
    n_edges = env.amplitude.size - 1
    t_edge = np.sqrt(2 * 2 * np.pi * np.arange(1, n_edges + 1) / alpha)  # where the phase passes 2 pi k
    # The edge's radius is linear in the phase between the samples, the radius linear in t: within (h omega)^2.
    np.testing.assert_allclose(env.amplitude[:-1], 1.0 + 0.5 * t_edge, rtol=1e-4)
    np.testing.assert_allclose(env.speed_at_max[:-1], alpha * t_edge, rtol=1e-3)
    assert env.amplitude[-1] == rad[-1]  # the last window ends with the trace
    starts, _, _ = window_centres(t, alpha * t, phase)
    plain = np.maximum.reduceat(rad, starts)
    assert np.all(env.amplitude[:-1] > plain[:-1])  # the samples alone read every window low


@pytest.mark.parametrize("revolutions", [1.0, 5.0])
def test_window_centres_are_the_windows_own_and_not_the_samples(revolutions):
    """A window's centre is the speed at the mean of its edges' phases (the trace's ends for the partial first and
    last windows), exact against omega(phi) = sqrt(omega_0^2 + 2 alpha phi) and the same on a coarse and on a fine
    grid of samples, started and ended off the edges: a run-up marched on other steps has the same centres."""
    w0, alpha, t_end = 30.0, 40.0, 2.0
    width = 2 * np.pi * revolutions
    cents = []
    for h in (0.0131, 0.0017):
        t = np.arange(0.0, t_end + h / 2, h)
        phase = w0 * t + 0.5 * alpha * t * t
        starts, ends, centre = window_centres(t, w0 + alpha * t, phase, revolutions)
        k = np.floor(phase[starts] / width + 1e-12)
        lo, hi = np.maximum(k * width, phase[0]), np.minimum((k + 1) * width, phase[-1])
        exact = np.sqrt(w0 ** 2 + alpha * (lo + hi))  # omega at the mean phase (lo + hi) / 2
        np.testing.assert_allclose(centre, exact, rtol=0, atol=0.5 * alpha * h * (alpha * h / w0))
        assert lo[0] == 0.0 and hi[-1] == phase[-1] and np.all(hi[:-1] == lo[1:])
        cents.append((centre[:-1], k[:-1]))  # the last window ends with each grid's own last sample
    (c1, k1), (c2, k2) = cents
    np.testing.assert_array_equal(k1, k2)
    h = 0.0131
    np.testing.assert_allclose(c1, c2, rtol=0, atol=alpha * h * (alpha * h / w0))  # both within the bound above


def test_sample_independent_of_batch(paper_rotor, ub):
    """A sample's run-up does not depend on the batch it is computed in (same basis, same step)."""
    f = np.array([[1.0, 1.0, 1.0], [0.9, 1.1, 1.0], [1.2, 0.95, 0.92]])
    kw = dict(speed_start=400.0, speed_end=500.0, alpha=500.0)
    batch = runup(paper_rotor, ub, factors=f, **kw)
    one = runup(paper_rotor, ub, factors=f[1], **kw)
    assert one.dt == batch.dt
    np.testing.assert_allclose(batch.x[1], one.x, rtol=0, atol=1e-12 * np.abs(one.x).max())


# ---- the steady amplitude is the orbit's exact maximum


def _dense_maximum(rotor, speed, ub, disc="disc1", revolutions=5, n=200_001):
    """Independent reference: the orbit summed on a dense grid, the best sample polished by bounded Brent."""
    from scipy.optimize import minimize_scalar

    resp = harmonic_response(rotor, [speed], ub)
    ix, iy = rotor.disc_dofs[rotor.disc_index(disc)]

    def r2(t):
        x = sum(np.real(Q[0, ix] * np.exp(1j * Om[0] * t)) for Om, Q in resp.values())
        y = sum(np.real(Q[0, iy] * np.exp(1j * Om[0] * t)) for Om, Q in resp.values())
        return x * x + y * y

    t = np.linspace(0.0, 2 * np.pi * revolutions / speed, n)
    k = int(np.argmax(r2(t)))
    lo, hi = t[max(k - 1, 0)], t[min(k + 1, n - 1)]
    best = minimize_scalar(lambda s: -r2(s), bounds=(lo, hi), method="bounded", options={"xatol": 1e-14})
    return np.sqrt(max(-best.fun, r2(t[k])))


@pytest.mark.parametrize("speed", [200.0, 430.0, 580.0, 1000.0])
def test_steady_amplitude_is_the_exact_orbit_maximum(paper_rotor, ub, speed):
    ss = steady_state(paper_rotor, speed, ub)
    assert ss.revolutions == 5.0
    assert float(ss.amplitude) == pytest.approx(_dense_maximum(paper_rotor, speed, ub), rel=1e-9)
    # The largest of the orbit's own samples is never above it, and does not set it.
    assert np.hypot(ss.x, ss.y).max() <= ss.amplitude * (1 + 1e-15)


def test_sampled_maximum_reads_low_where_the_exact_one_does_not(paper_rotor, ub):
    """At 200 rad/s 64 samples per revolution miss the peak by 7e-7 (relative); the amplitude does not depend
    on the sampling at all."""
    coarse = steady_state(paper_rotor, 200.0, ub, points_per_rev=64)
    fine = steady_state(paper_rotor, 200.0, ub, points_per_rev=4)
    assert float(coarse.amplitude) == pytest.approx(float(fine.amplitude), rel=1e-13)
    assert np.hypot(coarse.x, coarse.y).max() < coarse.amplitude * (1 - 1e-7)


def test_orbit_maximum_of_two_co_rotating_circles():
    """|r1 e^{i t} + r2 e^{i (1.2 t + phi)}| peaks at exactly r1 + r2 within the common period (phases align)."""
    from msds.solvers.harmonic import orbit_maximum

    r1, r2 = np.array([1.0, 0.3, 2.0]), np.array([0.5, 0.3, 1e-3])
    phi = np.array([0.3, 2.0, -1.0])
    X = np.stack([r1, r2 * np.exp(1j * phi)], axis=-1)
    got = orbit_maximum(X, -1j * X, [1.0, 1.2], 2 * np.pi * 5)
    np.testing.assert_allclose(got, r1 + r2, rtol=1e-13)
    # An ellipse (x = a cos t, y = b sin t) peaks at max(a, b), at a point no sample need hit.
    a, b, e = 2.0, 0.7, np.exp(0.123j)  # x = a cos(t + 0.123), y = b sin(t + 0.123): largest at t = pi - 0.123
    assert orbit_maximum([[a * e]], [[-1j * b * e]], [1.0], 2 * np.pi)[0] == pytest.approx(a, rel=1e-14)
    assert orbit_maximum([[b * e]], [[-1j * a * e]], [3.0], 2 * np.pi / 3)[0] == pytest.approx(a, rel=1e-14)


def test_exact_amplitude_batched_equals_looped(paper_rotor, ub):
    f = np.random.default_rng(3).uniform(0.5, 1.5, (9, 3))
    batch = steady_state(paper_rotor, 430.0, ub, factors=f).amplitude
    loop = np.array([steady_state(paper_rotor, 430.0, ub, factors=row).amplitude for row in f])
    np.testing.assert_array_equal(batch, loop)  # bit for bit: no sample's refinement depends on the others


def test_envelope_window_spans_the_beat(paper_rotor, ub):
    """At constant speed the two-frequency orbit beats; a window of the common period (5 inner revolutions for
    r_u = 1.2) sees the whole beat, so that envelope is flat at the steady amplitude (to 0.1 %: the Ritz
    truncation and the time step).  The default one-revolution window follows the beat down to the smaller
    radii, and its largest value is still the steady amplitude."""
    from msds.solvers.harmonic import common_period

    ss = steady_state(paper_rotor, 430.0, ub)
    tr = transient(paper_rotor, ub, speed_start=430.0, alpha=0.0, t_end=1.0, initial="steady")
    a = envelope(tr, revolutions=common_period((1.0, 1.2))).amplitude
    np.testing.assert_allclose(a[:-1], ss.amplitude, rtol=0.001)  # the last window is partial
    one = envelope(tr).amplitude
    assert one.min() < 0.95 * ss.amplitude  # the beat is real (about 10 % deep here): one revolution follows it
    assert one.max() == pytest.approx(float(ss.amplitude), rel=0.001)


@pytest.mark.parametrize("unbalances,needle", [
    ("disc1", r"unbalances must be a sequence of Unbalance \(see unbalance_set\), got 'disc1'"),
    ([1, 2], r"unbalances must hold Unbalance objects \(see unbalance_set\), got 1"),
    (Unbalance("disc1", 1.0, 1e-5), r"unbalances must be a sequence of Unbalance"),
])
def test_unbalances_of_the_wrong_type_are_named(paper_rotor, unbalances, needle):
    with pytest.raises(ParameterError, match=needle):
        steady_state(paper_rotor, 500.0, unbalances)
    with pytest.raises(ParameterError, match=r"unbalance disc must be a non-empty string, got 3"):
        Unbalance(3, 1.0, 1e-5)
    assert len(unbalance_set(paper_rotor, "disc1", 1e-5)) == 1  # one name, not four letters


def _journal_dofs(rotor):
    """(name, x DOF, y DOF) of each AMB's journal, looked up from the node offsets (4 DOFs a node [x, y, ...])."""
    from msds.parameters import MagneticBearing

    out = []
    for b in rotor.model.bearings:
        if isinstance(b, MagneticBearing):
            node = rotor.dofs.node_offset[rotor.dofs.shaft_names.index(b.shaft)] + b.node
            out.append((b.name, 4 * node, 4 * node + 1))
    return out


def test_journal_amplitudes_are_the_orbits_of_the_amb_nodes(paper_rotor):
    """Each AMB's journal amplitude is the largest radius of the orbit of the shaft node it acts on (looked up here
    from the node offsets, 4 DOFs a node), over the same window as steady_state; batched over sleeve factors."""
    from msds.solvers.harmonic import common_period, excitation_ratios, journal_amplitudes, orbit_maximum

    ub = unbalance_set(paper_rotor, ("disc1", "disc2"), 2e-4)
    J = journal_amplitudes(paper_rotor, 580.0, ub)
    ambs = _journal_dofs(paper_rotor)
    assert list(J) == [name for name, _, _ in ambs] == ["AMB1", "AMB2", "AMB3"]
    resp = harmonic_response(paper_rotor, [580.0], ub)
    T = 2 * np.pi * common_period(excitation_ratios(paper_rotor, ub)) / 580.0
    oms = [float(Om[0]) for Om, _ in resp.values()]
    for name, ix, iy in ambs:
        X = np.array([Q[0, ix] for _, Q in resp.values()])
        Y = np.array([Q[0, iy] for _, Q in resp.values()])
        assert J[name] == pytest.approx(float(orbit_maximum(X, Y, oms, T)), rel=1e-9), name
    # Not a disc's amplitude: disc 1 moves otherwise.
    assert abs(J["AMB1"] / steady_state(paper_rotor, 580.0, ub).amplitude - 1) > 0.05
    f = np.array([[0.9, 1.0, 1.1], [1.2, 0.8, 1.0]])
    Jb = journal_amplitudes(paper_rotor, 580.0, ub, factors=f)
    assert Jb["AMB2"].shape == (2,)
    assert Jb["AMB2"][1] == pytest.approx(journal_amplitudes(paper_rotor, 580.0, ub, factors=f[1])["AMB2"], rel=1e-12)


def test_steady_state_of_a_journal(paper_rotor):
    """steady_state(journal=...) is the orbit of the AMB's node, x = Re(sum X_k e^{i Omega_k t}) from the harmonic
    response looked up by node offset, and its amplitude is journal_amplitudes'; bad names and disc+journal refused."""
    from msds.solvers.harmonic import journal_amplitudes

    ub = unbalance_set(paper_rotor, ("disc1", "disc2", "disc3"), 2e-4)  # two frequencies
    ss = steady_state(paper_rotor, 580.0, ub, journal="AMB3", points_per_rev=32)
    ix, iy = next(d for name, *d in _journal_dofs(paper_rotor) if name == "AMB3")
    resp = harmonic_response(paper_rotor, [580.0], ub)
    x = sum(np.real(Q[0, ix] * np.exp(1j * Om[0] * ss.t)) for Om, Q in resp.values())
    y = sum(np.real(Q[0, iy] * np.exp(1j * Om[0] * ss.t)) for Om, Q in resp.values())
    scale = np.hypot(x, y).max()
    assert np.abs(ss.x - x).max() < 1e-12 * scale and np.abs(ss.y - y).max() < 1e-12 * scale
    assert ss.disc == "AMB3" and len(resp) == 2
    assert ss.amplitude == pytest.approx(journal_amplitudes(paper_rotor, 580.0, ub)["AMB3"], rel=1e-12)
    with pytest.raises(ValueError, match="journal must be the name of one of the model's AMBs"):
        steady_state(paper_rotor, 580.0, ub, journal="AMB9")
    with pytest.raises(ValueError, match="not both"):
        steady_state(paper_rotor, 580.0, ub, journal="AMB3", disc="disc1")


# ---------------------------------------------------------------- the AMB journals of a run-up


@pytest.mark.parametrize("method,tol", [("rk4", 1e-8), ("etd", 5e-4), ("etd-bands", 3e-3)])
def test_journal_traces_are_the_steady_state_at_constant_speed(paper_rotor, ub, method, tol):
    """At a constant 580 rad/s from the steady state, every mode kept, each journal's trace is the harmonic steady
    state of its node, x = Re(sum_k X_k exp(i Omega_k t)), at every output time, for two samples of sleeve
    factors: within ``tol`` of the orbit's radius (measured: 1.2e-10 RK4, 8.7e-5 and 6.3e-4 the exponential
    marches at their default steps)."""
    f = np.array([[1.0, 1.0, 1.0], [1.2, 0.9, 1.1]])
    res = transient(paper_rotor, ub, speed_start=580.0, alpha=0.0, t_end=0.03, initial="steady", cutoff=np.inf,
                    factors=f, journals=True, method=method)
    assert res.journals == ("AMB1", "AMB2", "AMB3") and res.journal_x.shape == (2, 3, res.t.size)
    resp = harmonic_response(paper_rotor, [580.0], ub, f)
    for k, (name, ix, iy) in enumerate(_journal_dofs(paper_rotor)):
        x = sum(np.real(Q[:, 0, ix, None] * np.exp(1j * Om[0] * res.t)) for Om, Q in resp.values())
        y = sum(np.real(Q[:, 0, iy, None] * np.exp(1j * Om[0] * res.t)) for Om, Q in resp.values())
        scale = np.hypot(x, y).max()
        assert np.abs(res.journal_x[:, k] - x).max() < tol * scale, name
        assert np.abs(res.journal_y[:, k] - y).max() < tol * scale, name
        assert res.journal_radius[:, k] == pytest.approx(np.hypot(x, y), abs=2 * tol * scale)


def test_journal_traces_match_solve_ivp_through_resonance(paper_rotor, ub, resonance_ivp):
    """The default run-up (36 modes, banded steps) from 500 to 660 rad/s through the 580 rad/s critical: each
    journal's trace against the full model's (scipy DOP853, every DOF) at that node, within 0.5 % of the
    journal's largest radius, and its envelope too (the disc's tolerance in the test above)."""
    n = paper_rotor.n_dof
    res = runup(paper_rotor, ub, speed_start=500.0, speed_end=660.0, alpha=500.0, initial="steady", journals=True)
    q = resonance_ivp(res.t)
    env = envelope(res, journals=True).amplitude
    for k, (name, ix, iy) in enumerate(_journal_dofs(paper_rotor)):
        x, y = q[ix], q[iy]
        peak = np.hypot(x, y).max()
        assert np.abs(res.journal_x[k] - x).max() < 5e-3 * peak, name
        assert np.abs(res.journal_y[k] - y).max() < 5e-3 * peak, name
        a_ref = envelope(RunUp(res.t, res.speed, x, y, res.dt, n, name, phase=res.phase)).amplitude
        assert np.abs(env[k] - a_ref).max() < 5e-3 * peak, name
    # Not the disc's trace: the journals move otherwise.
    assert abs(res.journal_peak_amplitude[0] / res.peak_amplitude - 1) > 0.05


@pytest.mark.parametrize("method", ["etd-bands", "etd", "rk4"])
def test_journals_come_from_the_same_march_and_leave_the_disc_unchanged(paper_rotor, ub, method):
    """Asking for the journals changes nothing else: the times and the final modal state are bit for bit the
    default run's, the disc's trace too up to rounding (the output products have more columns: 1e-15 of the
    trace measured, for the banded march); a subset of the journals, in another order, is the same traces; the
    batch axes lead."""
    f = np.array([[[1.0, 1.0, 1.0], [0.9, 1.1, 1.05]], [[1.1, 0.95, 1.0], [1.0, 1.2, 0.8]]])
    kw = dict(speed_start=300.0, speed_end=360.0, alpha=500.0, factors=f, method=method)
    a = runup(paper_rotor, ub, **kw)
    b = runup(paper_rotor, ub, journals=True, **kw)
    c = runup(paper_rotor, ub, journals=("AMB3", "AMB1"), **kw)
    assert a.journals == () and a.journal_x is None and a.journal_y is None
    for attr in ("t", "state", "speed"):
        assert np.array_equal(getattr(a, attr), getattr(b, attr)), attr
    for attr in ("x", "y"):
        assert np.abs(getattr(a, attr) - getattr(b, attr)).max() <= 1e-13 * np.abs(a.x).max(), attr
    assert b.journal_x.shape == (2, 2, 3, a.t.size) and c.journal_y.shape == (2, 2, 2, a.t.size)
    assert c.journals == ("AMB3", "AMB1")
    scale = np.abs(b.journal_x).max()
    for ci, bi in ((0, 2), (1, 0)):
        assert np.abs(c.journal_x[..., ci, :] - b.journal_x[..., bi, :]).max() <= 1e-12 * scale
        assert np.abs(c.journal_y[..., ci, :] - b.journal_y[..., bi, :]).max() <= 1e-12 * scale
    # The journals' envelope is each journal's trace enveloped alone.
    from dataclasses import replace

    env = envelope(b, journals=True)
    one = envelope(replace(b, x=b.journal_x[..., 1, :], y=b.journal_y[..., 1, :]))
    assert np.array_equal(env.amplitude[..., 1, :], one.amplitude) and np.array_equal(env.speed, one.speed)
    assert np.array_equal(b.journal_peak_amplitude, b.journal_radius.max(axis=-1))


def test_a_journal_at_the_output_discs_node_is_the_discs_trace(paper_model):
    """An AMB moved to disc 1's node (inner node 2): its journal's trace is disc 1's, sample by sample, for the
    banded march (through its dense output) and the uniform one."""
    from dataclasses import replace

    from msds.parameters import MagneticBearing

    disc = next(d for d in paper_model.discs if d.name == "disc1")
    bearings = tuple(replace(b, node=disc.node) if isinstance(b, MagneticBearing) and b.name == "AMB1" else b
                     for b in paper_model.bearings)
    assert next(b for b in bearings if b.name == "AMB1").shaft == disc.shaft
    rotor = assemble(replace(paper_model, bearings=bearings))
    u = unbalance_set(rotor, ("disc2", "disc3"), 2e-5)
    f = np.array([[1.0, 1.0, 1.0], [0.9, 1.1, 1.05]])
    for method in ("etd-bands", "etd"):
        res = runup(rotor, u, speed_end=400.0, alpha=500.0, factors=f, journals=("AMB2", "AMB1"), method=method)
        scale = np.abs(res.x).max()
        assert np.abs(res.journal_x[:, 1] - res.x).max() <= 1e-12 * scale, method
        assert np.abs(res.journal_y[:, 1] - res.y).max() <= 1e-12 * scale, method
        assert np.abs(res.journal_x[:, 0] - res.x).max() > 0.05 * scale  # AMB 2's journal is elsewhere


def test_journal_output_bad_input(paper_rotor, ub):
    kw = dict(speed_end=50.0)
    with pytest.raises(ParameterError, match=r"journals must name magnetic bearings .*'AMB1'.*got 'AMB9'"):
        runup(paper_rotor, ub, journals=("AMB1", "AMB9"), **kw)
    with pytest.raises(ParameterError, match=r"journals must name .*got 'intershaft'"):
        runup(paper_rotor, ub, journals="intershaft", **kw)  # a bearing, but not an AMB
    with pytest.raises(ParameterError, match=r"journals must be True, False or a sequence of AMB names.*got 3"):
        runup(paper_rotor, ub, journals=3, **kw)
    res = runup(paper_rotor, ub, **kw)
    with pytest.raises(ParameterError, match="journals=True"):
        res.journal_radius
    with pytest.raises(ParameterError, match="journals=True"):
        envelope(res, journals=True)
    with pytest.raises(ParameterError, match="journals must be True or False, got 'AMB1'"):
        envelope(res, journals="AMB1")
    sh = Shaft("s", (0.0, 0.25, 0.5), 0.01, 0.0, Material(rho=7800.0))
    r = assemble(RotorModel((sh,), (Disc("d", "s", 1, 1.0, 0.0, 0.0),), (),
                            (LinearBearing("a", "s", 0, 1e6, 1e6, 100.0, 100.0),
                             LinearBearing("b", "s", 2, 1e6, 1e6, 100.0, 100.0))))
    with pytest.raises(ParameterError, match="no magnetic bearing"):
        runup(r, unbalance_set(r, ("d",), 1e-5), speed_end=50.0, journals=True)


def _steady_problem(case):
    """The steady problem of the book's case ``case`` of ``msds.reproduce.FIG8`` or ``FIG9`` (what ch. 5 and 6 plot)."""
    from msds.presets import load_preset
    from msds.reproduce import FIG8, FIG9
    from msds.uncertainty import RotorProblem

    if case in FIG8:
        discs, e, ru = FIG8[case]
    else:
        discs, ru = ("disc1", "disc2", "disc3"), FIG9[case]
        e = load_preset()["assumptions"]["fig9_eccentricity"]["value"]
    return RotorProblem(response="steady", unbalance=discs, eccentricity=e, speed_ratio=ru, speed=580.0)


def _settled_march_error(prob):
    """Largest difference of x(t) and y(t) of ``steady_state`` (``x = Re(X exp(i Omega t))``, one term a
    frequency) from the default march at the constant speed ``prob.speed`` from rest, settled (the slowest excited
    free mode decayed by e^-6, about 66 s), over the last of the march's whole common periods (so the same phase of
    every frequency), at the march's times; relative to the orbit's radius Z."""
    from msds.solvers import modes

    w = prob.speed
    rotor = prob.rotor()
    u = prob.unbalances(rotor)
    ss = steady_state(rotor, w, u, points_per_rev=2000)  # linear interpolation between: 1e-6 of the radius
    T = ss.t[-1]  # the common period of the excited frequencies
    m = modes(rotor, w)
    low = m.natural_frequencies < 3000
    n = int(np.ceil(6.0 / np.min(m.damping_ratios[low] * m.natural_frequencies[low]) / T)) + 1
    tr = transient(rotor, u, speed_start=w, alpha=0.0, t_end=n * T, initial="rest")
    last = tr.t >= (n - 1) * T
    tau = tr.t[last] - (n - 1) * T
    return (np.abs(tr.x[last] - np.interp(tau, ss.t, ss.x)).max() / ss.amplitude,
            np.abs(tr.y[last] - np.interp(tau, ss.t, ss.y)).max() / ss.amplitude)


@pytest.mark.parametrize("case", ["fig8a", "fig8c", "fig9b"])
def test_steady_time_traces_are_a_settled_march(case):
    """The time traces of ch. 5's Fig. 8 (one frequency: the inner unbalance, fig8a, or the outer, fig8c) and ch. 6's
    Fig. 9 (both, r_u = 1.4: over their common period of five inner revolutions) counterparts, from steady_state,
    against the default march at a constant 580 rad/s, settled from rest: within 1 % of the orbit's radius (2.4e-3
    measured for the inner unbalance, 4.9e-4 the outer, 6.2e-4 both).  A flipped phase or sign of the harmonic
    convention (a backward whirl, a mirrored trace) is off by up to twice the radius."""
    ex, ey = _settled_march_error(_steady_problem(case))
    assert ex < 0.01 and ey < 0.01
