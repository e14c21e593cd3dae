r"""Run-up transients, batched over parameter samples.

The inner rotor accelerates as :math:`\omega_L(t) = \omega_0 + \alpha t`, the
outer one at :math:`r_u\omega_L(t)`.  The phase of shaft ``s`` is
:math:`\varphi_s(t) = r_s(\omega_0 t + \alpha t^2/2)`, and an unbalance
:math:`m e` at phase offset :math:`\varphi_0` on that shaft exerts

.. math::

    F_x = m e\,(\dot\varphi^2\cos\varphi + \ddot\varphi\sin\varphi), \qquad
    F_y = m e\,(\dot\varphi^2\sin\varphi - \ddot\varphi\cos\varphi),
    \qquad \varphi = \varphi_s + \varphi_0,

the exact inertial force of a point mass at radius ``e`` spinning about +z
(``forcing="exact"``, the default).  ``forcing="paper"`` is Eq. (3) as printed,
:math:`F_x = m e\,\omega^2\sin(\omega t)`, :math:`F_y = m e\,\omega^2\cos(\omega t)`
with :math:`\omega = \omega(t)`: its phase :math:`\omega(t)t` grows twice as fast
as the true one (so a resonance appears at about half its speed) and it turns
the other way (see the errata page).

Method
------
*Ritz reduction.* The displacement is expanded on the lowest undamped modes
of the nominal, non-rotating rotor, :math:`q = \Phi\eta`: at least
``n_modes`` (20) and every mode below ``cutoff`` times the largest excitation
frequency.  One basis serves every sample (a Ritz basis need not be modal for
the perturbed ones); ``cutoff=numpy.inf`` keeps every mode and is exact (a
test checks it against ``scipy.integrate.solve_ivp``).  *Time march.* Classical fourth-order Runge-Kutta with a fixed step
chosen so that the largest excitation frequency gets ``steps_per_period``
steps and the highest retained mode satisfies :math:`h\omega_{max} \le 2`
(RK4 is stable to 2.78).  Every stage is a handful of matrix products over
the whole batch of samples.  The observed order is 4 (a test checks it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .. import _validate as v
from ..fe.assembly import AssembledRotor
from .harmonic import harmonic_response, unbalance_loads

__all__ = ["RunUp", "ReducedRotor", "reduce", "runup", "transient", "envelope"]


@dataclass(frozen=True)
class ReducedRotor:
    """Ritz-reduced matrices (modal coordinates of the nominal non-rotating rotor).

    ``K_base``, ``K_sleeves`` (n_sleeves, r, r), ``C``, ``G`` (gyroscopic per unit
    inner speed, all shafts summed with their ratios), ``basis`` (n_dof, r) and
    ``frequencies`` (rad/s) of the retained modes.  The mass matrix is the identity.
    """

    basis: np.ndarray
    frequencies: np.ndarray
    K_base: np.ndarray
    K_sleeves: np.ndarray
    C: np.ndarray
    G: np.ndarray
    rotor: AssembledRotor


def reduce(rotor: AssembledRotor, *, max_frequency=np.inf, n_modes=None, static_discs=()):
    """Ritz basis: undamped non-rotating modes below ``max_frequency`` plus static correction vectors.

    Parameters
    ----------
    max_frequency : float
        Keep modes up to this frequency, rad/s.
    n_modes : int, optional
        Keep at least this many modes (and at most all).
    static_discs : sequence of str
        For each disc, add the static deflections ``K^{-1} e_x`` and ``K^{-1} e_y``
        under a unit force at the disc: they carry the quasi-static part of the
        truncated modes for loads applied there (the unbalances) and for the
        output disc.  The enlarged basis is re-orthogonalised by a Rayleigh-Ritz
        solve, so it stays mass-normalised with diagonal stiffness.
    """
    w2, phi = sla.eigh(rotor.K, rotor.M)
    w = np.sqrt(np.clip(w2, 0.0, None))
    keep = w <= max_frequency
    if n_modes is not None:
        keep[: min(int(n_modes), w.size)] = True
    X = phi[:, keep]
    if static_discs and keep.sum() < w.size:
        cols = []
        for d in dict.fromkeys(static_discs):
            for i in rotor.disc_dofs[rotor.disc_index(d)]:
                e = np.zeros(rotor.n_dof)
                e[i] = 1.0
                cols.append(np.linalg.solve(rotor.K, e))
        X = np.column_stack([X] + cols)
        lam, Y = sla.eigh(X.T @ rotor.K @ X, X.T @ rotor.M @ X)
        X = X @ Y
        w_kept = np.sqrt(np.clip(lam, 0.0, None))
    else:
        w_kept = w[keep]
    P = lambda A: X.T @ A @ X  # noqa: E731  (X is mass-normalised: X^T M X = I)
    K_sl = np.array([P(k) for k in rotor.K_sleeves]).reshape(-1, X.shape[1], X.shape[1])
    return ReducedRotor(X, w_kept, P(rotor.K_base), K_sl, P(rotor.C), P(rotor.gyroscopic(1.0)), rotor)


@dataclass(frozen=True)
class RunUp:
    """A batch of run-up (or constant-speed) transients.

    Attributes
    ----------
    t : ndarray (n_t,)
        Time, s.
    speed : ndarray (n_t,)
        Inner-rotor speed at each time, rad/s.
    x, y : ndarray (..., n_t)
        Displacement of the output disc, m (leading axes: the samples).
    dt : float
        Time step, s.
    n_modes : int
        Retained Ritz modes.
    disc : str
    """

    t: np.ndarray
    speed: np.ndarray
    x: np.ndarray
    y: np.ndarray
    dt: float
    n_modes: int
    disc: str
    state: np.ndarray = None  #: final modal state [eta, eta_dot], shape (..., 2 * n_modes)

    @property
    def radius(self):
        """Radial displacement sqrt(x^2 + y^2), m."""
        return np.hypot(self.x, self.y)


def envelope(result: RunUp, *, n_points=300, revolutions=None, speed_ratio=None):
    """Amplitude against inner speed: the largest radial displacement over a window around each point.

    The window spans ``revolutions`` inner revolutions at the local speed:
    by default the common period of the inner and outer unbalance frequencies
    (5 revolutions for ``r_u = 1.2``, see :func:`msds.solvers.harmonic.orbit_window`),
    so that the beat between the two frequencies is not mistaken for a
    change of amplitude.  The price is resolution: at 500 rad/s^2 the window
    spans tens of rad/s, hence the flat steps of the curves.  (Adding the
    amplitudes of the inner and outer components computed separately is not
    a substitute: in a resonance passage the components carry free vibration
    at nearby frequencies and partly cancel; on the paper preset that sum
    overestimates the largest radius by 60 %.)  At constant speed the abscissa
    is time.

    Returns
    -------
    (centres, amplitude)
        ``centres`` (n_points,) in rad/s (or s at constant speed) and
        ``amplitude`` (..., n_points) in m.
    """
    from .harmonic import orbit_window

    v.positive("n_points", n_points)
    if revolutions is None:
        revolutions = 1 if speed_ratio in (None, 1.0) else orbit_window(speed_ratio)
    v.positive("revolutions", revolutions)
    t, s = result.t, result.speed
    r = result.radius
    const = np.ptp(s) == 0
    axis = t if const else s
    centres = np.linspace(axis[0], axis[-1], int(n_points))
    tc = centres if const else np.interp(centres, s, t)
    sc = np.interp(tc, t, s)
    half = np.where(sc > 0, np.pi * revolutions / np.maximum(sc, 1e-300), np.inf)
    half = np.minimum(half, 0.05 * (t[-1] - t[0]) + 0.5 * (t[1] - t[0]))
    lo = np.searchsorted(t, tc - half, side="left")
    hi = np.maximum(np.searchsorted(t, tc + half, side="right"), lo + 1)
    out = np.empty(r.shape[:-1] + (centres.size,))
    for k in range(centres.size):
        out[..., k] = r[..., lo[k]:hi[k]].max(axis=-1)
    return centres, out


def _load_history(rotor, unbalances, th, speed_start, alpha, forcing):
    """``F(t) = sum_k coef_k(t) P_k``: coefficients (n_t, n_p) on the times ``th`` and load patterns (n_dof, n_p)."""
    wh = speed_start + alpha * th
    coefs, patterns = [], []
    for s_idx, (ax, ay) in unbalance_loads(rotor, unbalances).items():
        rs = float(rotor.speed_ratios[s_idx])
        if forcing == "exact":
            # F = Re(a_x e) + Im(a_y e) with e = exp(i phi) (phi_dot^2 - i phi_ddot), phi = r_s (w0 t + alpha t^2/2).
            ph = rs * (speed_start * th + 0.5 * alpha * th * th)
            e = np.exp(1j * ph) * ((rs * wh) ** 2 - 1j * rs * alpha)
            coefs += [e.real, e.imag]
            patterns += [ax.real + ay.imag, ay.real - ax.imag]
        else:
            # Eq. (3) as printed: m e W^2 sin(W t) in x and m e W^2 cos(W t) in y, with W = W(t).
            W = rs * wh
            ex = W**2 * np.exp(1j * (W * th - np.pi / 2))
            ey = W**2 * np.exp(1j * W * th)
            coefs += [ex.real, -ex.imag, ey.real, -ey.imag]
            patterns += [ax.real, ax.imag, ay.real, ay.imag]
    if not coefs:
        return np.zeros((th.size, 0)), np.zeros((rotor.n_dof, 0))
    return np.array(coefs).T, np.array(patterns).T


def transient(rotor: AssembledRotor, unbalances, *, speed_start=0.0, alpha=500.0, t_end=None, speed_end=None,
              factors=None, disc="disc1", forcing="exact", initial="rest", steps_per_period=20, cutoff=1.5,
              n_modes=20, reduced=None, dt=None, static_correction=None, initial_state=None, progress=None):
    r"""Integrate :math:`M\ddot q + (C + \omega_L(t) G_\Sigma)\dot q + K q = F(t)` for a batch of samples.

    Parameters
    ----------
    rotor : AssembledRotor
    unbalances : sequence of Unbalance
    speed_start : float
        :math:`\omega_0`, rad/s (>= 0).
    alpha : float
        Angular acceleration, rad/s^2 (>= 0; 0 gives constant speed).
    t_end, speed_end : float
        Duration (s) or final inner speed (rad/s, needs ``alpha > 0``); give one.
    factors : array_like (..., n_sleeves), optional
        Sleeve stiffness factors, one row per sample (see :meth:`AssembledRotor.stiffness`).
    disc : str
        Output disc.
    forcing : {"exact", "paper"}
        The exact run-up force (default) or Eq. (3) as printed.
    initial : {"rest", "steady"}
        Start from rest or from the steady state at ``speed_start``.
    initial_state : (q0, v0), optional
        Physical displacement and velocity (n_dof,) to start from instead
        (projected mass-orthogonally on the basis).
    progress : callable, optional
        Called as ``progress(fraction)`` about 50 times during the march (0 < fraction <= 1).
    steps_per_period : float
        Time steps per period of the largest excitation frequency (default 20).
    cutoff : float
        Keep Ritz modes up to ``cutoff`` times the largest excitation frequency
        (``numpy.inf`` keeps all: exact).
    n_modes : int
        Keep at least this many modes (default 20: on the paper preset, 20 modes reach 6400 rad/s and keep
        the envelope within 0.3 % of the all-mode solution over 0-1500 rad/s; see benchmarks/bench_runup.py).
    reduced : ReducedRotor, optional
        A precomputed reduction (reused across calls).
    dt : float, optional
        Override the time step, s (must satisfy the RK4 stability limit).
    static_correction : {None, "basis"}
        ``"basis"``: enrich the Ritz basis with the static deflections under
        unit loads at the unbalanced discs and the output disc (re-orthogonalised
        by a Rayleigh-Ritz solve).  It restores the truncated modes'
        quasi-static part, but the enriched basis holds stiff Ritz vectors
        (about 24,000 rad/s here) that shorten the stable step, and on this
        rotor the truncation error is mostly dynamic coupling through the AMB
        damping and gyroscopics, so more true modes (the default) do better
        per unit of work.  ``None`` (default): modal truncation.

    Returns
    -------
    RunUp
    """
    v.nonnegative("speed_start", speed_start)
    v.nonnegative("alpha", alpha)
    v.choice("forcing", forcing, ("exact", "paper"))
    v.choice("initial", initial, ("rest", "steady"))
    v.choice("static_correction", static_correction, ("basis", None))
    v.positive("steps_per_period", steps_per_period)
    if not (isinstance(cutoff, (int, float)) and cutoff > 0):  # numpy.inf allowed: keep every mode
        raise v.ParameterError(f"cutoff must be > 0 (numpy.inf keeps every mode), got {cutoff!r}")
    if (t_end is None) == (speed_end is None):
        raise v.ParameterError("give exactly one of t_end (s) or speed_end (rad/s)")
    if speed_end is not None:
        if alpha <= 0:
            raise v.ParameterError(f"alpha must be > 0 with speed_end, got {alpha!r}")
        if not speed_end > speed_start:
            raise v.ParameterError(f"speed_end must be > speed_start={speed_start!r}, got {speed_end!r}")
        t_end = (speed_end - speed_start) / alpha
    v.positive("t_end", t_end)
    di = rotor.disc_index(disc)
    w_max = max((speed_start + alpha * t_end) * max(rotor.speed_ratios.max(), 1.0), 1.0)
    if reduced is None:
        static = tuple(u.disc for u in unbalances) + (disc,) if static_correction == "basis" else ()
        # n_modes is a floor: at low speed the cutoff alone would keep too few modes.
        red = reduce(rotor, max_frequency=cutoff * w_max, n_modes=n_modes, static_discs=static)
    else:
        red = reduced
    wr = red.frequencies.max()
    if dt is None:
        dt = min(2 * np.pi / (w_max * steps_per_period), 2.0 / wr)
    else:
        v.positive("dt", dt)
        if dt * wr > 2.78:  # RK4 is stable on the imaginary axis up to |h w| = 2.83
            raise v.ParameterError(f"dt must be <= {2.78 / wr:.4g} s for RK4 stability with the retained modes "
                                   f"(highest {wr:.4g} rad/s), got {dt!r}")
    n_steps = int(np.ceil(t_end / dt - 1e-9))
    dt = t_end / n_steps
    f = None if factors is None else np.asarray(factors, dtype=float)
    if f is not None:
        if f.shape[-1:] != (len(rotor.sleeve_names),):
            raise v.ParameterError(f"factors must have a last axis of length {len(rotor.sleeve_names)}, got {f.shape}")
        v.positive("factors", f)
    batch = () if f is None else f.shape[:-1]
    fb = np.ones((1, len(rotor.sleeve_names))) if f is None else f.reshape(-1, f.shape[-1])
    B, r = fb.shape[0], red.basis.shape[1]

    # One GEMM per stage: [eta | eta_dot] @ W = [eta K_base + eta_dot C, eta_dot G, eta U_j], where the modal
    # stiffness of sleeve span j is K_j = U_j S_j U_j^T (rank <= 4).  Row-vector form, hence the transposes.
    Us, Vs = [], []
    for Kj in red.K_sleeves:
        lam, U = np.linalg.eigh(Kj)
        keep = np.abs(lam) > 1e-12 * max(np.abs(lam).max(), 1e-300)
        Us.append(U[:, keep])
        Vs.append((U[:, keep] * lam[keep]).T)
    ranks = [u.shape[1] for u in Us]
    U_all = np.concatenate(Us, axis=1) if Us else np.zeros((r, 0))
    V_all = np.concatenate(Vs, axis=0) if Vs else np.zeros((0, r))
    nu = U_all.shape[1]
    W = np.zeros((2 * r, 2 * r + nu))
    W[:r, :r] = red.K_base.T
    W[r:, :r] = red.C.T
    W[r:, r:2 * r] = red.G.T  # eta_dot @ G^T = (G eta_dot)^T; G is skew
    W[:r, 2 * r:] = U_all
    f_cols = np.repeat(fb, ranks, axis=1) if Us else np.zeros((B, 0))

    th = np.linspace(0.0, t_end, 2 * n_steps + 1)  # half-step grid
    wh = speed_start + alpha * th
    coefs, patterns = _load_history(rotor, unbalances, th, speed_start, alpha, forcing)
    F = coefs @ (patterns.T @ red.basis)  # modal forcing on the half-step grid (n_half, r)
    rows = rotor.disc_dofs[di]

    def acc(j, z):
        cols = z @ W
        a = F[j] - cols[:, :r] - wh[j] * cols[:, r:2 * r]
        if nu:
            a -= (f_cols * cols[:, 2 * r:]) @ V_all
        return a

    z = np.zeros((B, 2 * r))  # [eta, eta_dot]
    if initial == "steady" and speed_start > 0:
        resp = harmonic_response(rotor, [speed_start], unbalances, None if f is None else fb)
        q, qd = 0.0, 0.0
        for _, (Om, Q) in resp.items():
            q = q + np.real(Q[..., 0, :])
            qd = qd + np.real(1j * Om[0] * Q[..., 0, :])
        Mphi = rotor.M @ red.basis  # mass-orthogonal projection on the basis
        z[:, :r] = np.asarray(q) @ Mphi
        z[:, r:] = np.asarray(qd) @ Mphi
    if initial_state is not None:
        q0, v0 = (np.asarray(a, dtype=float) for a in initial_state)
        if q0.shape[-1] != rotor.n_dof or v0.shape[-1] != rotor.n_dof:
            raise v.ParameterError(f"initial_state must hold two arrays of length n_dof={rotor.n_dof}")
        Mphi = rotor.M @ red.basis
        z[:, :r] = q0 @ Mphi
        z[:, r:] = v0 @ Mphi
    out = red.basis[rows].T  # (r, 2)
    xy = np.empty((n_steps + 1, B, 2))
    xy[0] = z[:, :r] @ out
    h = dt
    every = max(1, n_steps // 50)
    for k in range(n_steps):
        if progress is not None and k % every == 0:
            progress(k / n_steps)
        j = 2 * k
        v1 = z[:, r:]
        a1 = acc(j, z)
        z2 = np.concatenate([z[:, :r] + h / 2 * v1, v1 + h / 2 * a1], axis=1)
        a2 = acc(j + 1, z2)
        v2 = z2[:, r:]
        z3 = np.concatenate([z[:, :r] + h / 2 * v2, v1 + h / 2 * a2], axis=1)
        a3 = acc(j + 1, z3)
        v3 = z3[:, r:]
        z4 = np.concatenate([z[:, :r] + h * v3, v1 + h * a3], axis=1)
        a4 = acc(j + 2, z4)
        z = z + (h / 6) * np.concatenate([v1 + 2 * v2 + 2 * v3 + z4[:, r:], a1 + 2 * a2 + 2 * a3 + a4], axis=1)
        xy[k + 1] = z[:, :r] @ out
    if progress is not None:
        progress(1.0)
    xs = np.ascontiguousarray(xy[:, :, 0].T)
    ys = np.ascontiguousarray(xy[:, :, 1].T)
    if not (np.all(np.isfinite(xs)) and np.all(np.isfinite(ys))):
        raise FloatingPointError("the transient diverged; use a smaller dt or more steps_per_period")
    t = np.linspace(0.0, t_end, n_steps + 1)
    shape = batch + (n_steps + 1,)
    return RunUp(t, speed_start + alpha * t, xs.reshape(shape), ys.reshape(shape), float(dt), int(r), disc,
                 z.reshape(batch + (2 * r,)))


def runup(rotor: AssembledRotor, unbalances, *, speed_start=0.0, speed_end=1500.0, alpha=500.0, **kw):
    """Run-up from ``speed_start`` to ``speed_end`` (rad/s) at ``alpha`` (rad/s^2 > 0); see :func:`transient`."""
    v.positive("alpha", alpha)
    return transient(rotor, unbalances, speed_start=speed_start, speed_end=speed_end, alpha=alpha, **kw)
