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
``n_modes`` (:data:`N_MODES`) and every mode below ``cutoff`` times the largest excitation
frequency.  One basis serves every sample (a Ritz basis need not be modal for
the perturbed ones), so a sample's response does not depend on its batch;
``cutoff=numpy.inf`` keeps every mode and is exact (a test checks it against
``scipy.integrate.solve_ivp``).

*Time march.* An exponential fourth-order
Runge-Kutta scheme (Krogstad 2005): the nominal linear part (stiffness with every
sleeve factor 1, bearing damping) is integrated exactly through its matrix
exponential and :math:`\varphi`-functions, and the forcing, the gyroscopic term
and each sample's sleeve-stiffness deviation explicitly.  The step gives the
largest excitation frequency :data:`ETD_STEPS_PER_PERIOD` steps and is shortened
until the free one-step map is stable (:func:`etd_growth`); stiff, heavily damped
modes cost nothing in step size.  On uniform steps it is ``method="etd"``; the default
(:data:`DEFAULT_METHOD`) is the same scheme on steps that follow the speed (below).  The
reference (``method="rk4"``) is classical fourth-order Runge-Kutta with a step inside its
stability region for every eigenvalue of the reduced, damped, spinning system (:func:`stable_step`).  Every
stage is a handful of matrix products over the whole batch of samples; both
methods' observed order is 4 (a test checks it).

*Banded steps (the default).* ``method="etd-bands"`` (:func:`speed_bands`) runs the same scheme with a step
that follows the excitation frequency: the run is cut into speed bands, each with a constant step set by
its top speed (:data:`ETD_BANDS_STEPS_PER_PERIOD` steps per period) and its own matrices, computed from
one eigendecomposition of a linear part that also holds the gyroscopic term at the band's middle speed
(so only the small remainder is explicit and the high-speed stability limit goes away).  The step count
follows the accumulated phase instead of the top speed times the duration: on the preset's 0-1500 rad/s
run-up 0.29x the uniform march's steps.  The trace between the steps is the quintic Hermite interpolant of the
output disc's displacement, velocity and acceleration (:func:`_dense_output`), so the peak and the
envelope are read on a grid about as fine as the uniform march's.  ``precision="single"`` marches it in float32.
See :data:`DEFAULT_METHOD` for why it is the default.

*Envelope and peak.* The result is the time trace of the output disc.  Its
peak (:attr:`RunUp.peak_speed`, :attr:`RunUp.peak_amplitude`) is the largest
radius of the trace and the reference speed at that instant; its envelope
(:func:`envelope`) the largest radius in each revolution of the reference
shaft, which follows the peaks of the trace without steps.

*AMB journals.* An AMB's air gap limits the motion of its journal (the shaft node it acts on), not a disc's.
``journals=True`` (or the names of some AMBs) traces the journals too, in the same march: their rows of the
Ritz basis join the output disc's in the products that give the output (and in the dense output), so they
come from the same modal state at every step (:attr:`RunUp.journal_x`, :attr:`RunUp.journal_radius`,
``envelope(..., journals=True)``).  Off by default: the default march computes the disc's trace only, unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import scipy.linalg as sla

from .. import _validate as v
from ..fe.assembly import AssembledRotor
from .harmonic import harmonic_response, unbalance_loads

#: Default number of Ritz modes (a floor; see :func:`transient`).
N_MODES = 36

#: Sleeve-factor deviation below which the exponential integrator's step does not depend on the factors.
ETD_DEVIATION = 0.25

#: Default time steps per period of the largest excitation frequency for the exponential integrator
#: (chosen by convergence: see the book's page on the run-up solver).
ETD_STEPS_PER_PERIOD = 12

#: The time-march methods of :func:`transient`.
METHODS = ("etd", "rk4", "etd-bands")

#: The default time march of :func:`transient` and of everything built on it (the interval problems, the
#: command line): the exponential integrator on steps that follow the speed, about 4x faster than on uniform
#: steps on the preset's interval run-up.  In the convergence study in the step (benchmarks/march_convergence.py,
#: on the book's benchmarks page) its error in the step is within the 1e-3 asked of a converged run-up (3e-4 in
#: lambda, 2e-4 of the peak in the envelope) though about ten times the uniform march's, and below the error of
#: the default basis itself (about 1.7e-3 of the peak in the envelope, benchmarks/basis_static.py); on a wide
#: factor box (the stiffness itself uncertain, factors 0.14-1.86) it still takes 0.8x the uniform march's steps.
#: ``"etd"`` (uniform steps) stays for the smaller error in the step; the calibration pins it
#: (:data:`msds.calibration.MARCH`), so that the assumptions register reproduces what it was fitted with.
DEFAULT_METHOD = "etd-bands"

__all__ = ["N_MODES", "ETD_DEVIATION", "ETD_STEPS_PER_PERIOD", "ETD_BANDS", "ETD_BANDS_STEPS_PER_PERIOD",
           "ETD_OUTPUT_PER_PERIOD", "METHODS", "DEFAULT_METHOD", "RunUp", "Envelope", "ReducedRotor", "MarchGrid",
           "reduce", "time_grid", "march_grid", "min_steps", "speed_bands", "dense_times", "stable_step",
           "etd_growth", "window_centres", "runup", "transient", "envelope", "ETD_VERIFIED", "StepAccuracyWarning"]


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


def reduce(rotor: AssembledRotor, *, max_frequency=np.inf, n_modes=None, static_discs=(), static=()):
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
        output disc.
    static : sequence of {"sleeves", "bearings"}
        Static correction vectors for the parameters and the supports: ``"sleeves"`` adds
        ``K^{-1} R_j`` with ``R_j`` the range of each sleeve span's stiffness (the first-order
        change of every displacement field when a fit's stiffness changes); ``"bearings"`` adds
        the static deflections under unit forces at every bearing DOF (where the damping acts).
        The enlarged basis is re-orthogonalised by a Rayleigh-Ritz solve, so it stays
        mass-normalised with diagonal stiffness.

    Notes
    -----
    Static vectors bring stiff Ritz vectors (up to about 1.8e5 rad/s on the preset with
    ``static=("sleeves", "bearings")``) that the exponential marches' default steps keep stable but
    do not resolve when they are excited (``benchmarks/static_vectors.py``).  On the preset at a constant
    580 rad/s, 0.1 s from the projected steady state (discs 1 and 2, e = 1e-4 m, 12 modes plus these
    vectors), the start of the run, where the projection excites them, sets the largest radius:
    +0.75 % above the steady amplitude with ``"rk4"`` and with ``"etd-bands"`` at 40 steps per period,
    +1.9 % with ``"etd"`` and +7.2 % with ``"etd-bands"`` at their default steps (its dense output
    overshoots between the steps); the last 10 ms agree with the steady amplitude within 0.1 % for
    all of them.  On the default 36-mode basis without static vectors every march is within 0.02 %.
    With static vectors, check the step (``dt``, ``steps_per_period``) on the quantity you read.
    """
    for name in static:
        v.choice("static", name, ("sleeves", "bearings"))
    w2, phi = sla.eigh(rotor.K, rotor.M)
    w = np.sqrt(np.clip(w2, 0.0, None))
    keep = w <= max_frequency
    if n_modes is not None:
        keep[: min(int(n_modes), w.size)] = True
    X = phi[:, keep]
    loads = []
    for d in dict.fromkeys(static_discs):
        loads += [np.eye(rotor.n_dof)[i] for i in rotor.disc_dofs[rotor.disc_index(d)]]
    if "sleeves" in static:
        for Kj in rotor.K_sleeves:
            lam, U = np.linalg.eigh(Kj)
            loads += list((U[:, np.abs(lam) > 1e-9 * np.abs(lam).max()]).T)
    if "bearings" in static:
        dofs = np.nonzero(np.abs(np.diag(rotor.K_bearings)) + np.abs(np.diag(rotor.C)) > 0)[0]
        loads += [np.eye(rotor.n_dof)[i] for i in dofs]
    if loads and keep.sum() < w.size:
        S = np.linalg.solve(rotor.K, np.array(loads).T)
        # Drop what the modes already span, then orthonormalise (with M) before the Rayleigh-Ritz solve.
        S -= X @ (X.T @ rotor.M @ S)
        Lm = np.linalg.cholesky(rotor.M)
        Q, R = np.linalg.qr(Lm.T @ S)
        good = np.abs(np.diag(R)) > 1e-8 * np.abs(np.diag(R)).max()
        S = np.linalg.solve(Lm.T, Q[:, good])
        X = np.column_stack([X, S])
        lam, Y = sla.eigh(X.T @ rotor.K @ X, X.T @ rotor.M @ X)
        X = X @ Y
        w_kept = np.sqrt(np.clip(lam, 0.0, None))
    else:
        w_kept = w[keep]
    P = lambda A: X.T @ A @ X  # noqa: E731  (X is mass-normalised: X^T M X = I)
    K_sl = np.array([P(k) for k in rotor.K_sleeves]).reshape(-1, X.shape[1], X.shape[1])
    return ReducedRotor(X, w_kept, P(rotor.K_base), K_sl, P(rotor.C), P(rotor.gyroscopic(1.0)), rotor)


class StepAccuracyWarning(UserWarning):
    """An exponential march ran sleeve factors outside :data:`ETD_VERIFIED` (relative to its linear part), where
    the explicit sleeve term's error exceeds the checked range: compare with ``method="rk4"``."""


#: Sleeve factors (relative to the exponential march's linear part, see :func:`_linearised`) within which its
#: accuracy is checked: at the default step the run-up peak is within 1.7e-3 of RK4's at every corner of this box
#: (the soft corner (0.75, 0.75, 0.75) the farthest), and within 2.1e-4 over the book's interval studies (0.91-1.23,
#: the benchmarks page).  Beyond it the explicit sleeve term grows: 1 % at (0.6, 0.6, 0.6), 2.5 % at (0.5, 0.5, 0.5).
ETD_VERIFIED = (0.75, 1.25)


def time_grid(red: ReducedRotor, *, speed_start, alpha, t_end, factors=None, method="etd", steps_per_period=None,
              dt=None):
    """The time step and step count of a march: ``(dt, n_steps)`` with ``n_steps * dt == t_end``.

    The step gives the largest excitation frequency (the top speed times the largest speed ratio)
    ``steps_per_period`` steps (default :data:`ETD_STEPS_PER_PERIOD` for ``"etd"``, 20 for ``"rk4"``),
    within the stability limit of ``method``: for ``"rk4"`` :func:`stable_step`; for ``"etd"`` the
    step is shortened until the free one-step map is stable (:func:`etd_growth`) at rest and at the
    top speed for the corners of the factor box, and for each sample of a batch wider than
    ``1 +/- ETD_DEVIATION`` (see :func:`_rows_to_check`).  An explicit ``dt`` is checked, not changed.
    """
    rotor = red.rotor
    fb = np.ones((1, len(rotor.sleeve_names))) if factors is None else np.atleast_2d(np.asarray(factors, float))
    w_top = speed_start + alpha * t_end
    w_max = max(w_top * max(rotor.speed_ratios.max(), 1.0), 1.0)
    v.choice("method", method, ("etd", "rk4"))  # the uniform marches; "etd-bands" has speed_bands
    spp = _steps_per_period(method, steps_per_period)
    v.positive("steps_per_period", spp)
    if method == "rk4":
        # Stability at rest and at the top speed for the batch's extreme factors (the eigenvalues move
        # monotonically with each sleeve's stiffness, so the corners of the batch's box bound them).
        h_stable = stable_step(red, (speed_start, w_top), np.vstack([fb.min(axis=0), fb.max(axis=0)]))
        if dt is None:
            dt = min(2 * np.pi / (w_max * spp), h_stable)
        else:
            v.positive("dt", dt)
            if dt > h_stable / 0.9:
                raise v.ParameterError(f"dt must be <= {h_stable / 0.9:.4g} s for RK4 stability with the retained "
                                       f"modes (highest {red.frequencies.max():.4g} rad/s) and the damping, got {dt!r}")
        n_steps = int(np.ceil(t_end / dt - 1e-9))
        return t_end / n_steps, n_steps
    # The corners of the factor box, widened to 1 +/- ETD_DEVIATION so that every batch inside it gets the
    # same step (and a wider batch's own samples); shorten the step until the free one-step map is stable there.
    corners, rows = _box_corners(fb), _rows_to_check(fb)
    explicit = dt is not None
    dt = 2 * np.pi / (w_max * spp) if dt is None else dt
    v.positive("dt", dt)
    if dt > 2 * np.pi / (4 * w_max):  # fewer than 4 steps per period cannot resolve the forcing
        raise v.ParameterError(f"dt must be <= {2 * np.pi / (4 * w_max):.4g} s (4 steps per period of the largest "
                               f"excitation frequency, {w_max:.4g} rad/s), got {dt!r}")
    n_steps = int(np.ceil(t_end / dt - 1e-9))
    for _ in range(40):
        if _contracts(red, _etd_matrices(red, t_end / n_steps), (corners, rows), (speed_start, w_top)):
            return t_end / n_steps, n_steps
        if explicit:
            raise v.ParameterError(f"dt={dt!r} is unstable for the exponential integrator with these modes and "
                                   "factors; use a smaller dt")
        n_steps = int(np.ceil(n_steps * 1.25))
    raise v.ParameterError("no stable step found for the exponential integrator (40 reductions)")


@dataclass(frozen=True)
class MarchGrid:
    """The time grid of one march (:func:`march_grid`); times in s.

    Attributes
    ----------
    t : ndarray (n_steps + 1,)
        Step times (uniform for ``"etd"`` and ``"rk4"``).
    bands : list of dict or None
        ``"etd-bands"``: the bands of :func:`speed_bands` (with their step matrices); otherwise None.
    dt : float
        The (largest) step.
    n_steps : int
        Time steps of the march.
    n_points : int
        Intervals of the output trace: ``n_steps`` for the uniform marches, the dense output's for ``"etd-bands"``
        (its ``RunUp.t`` has ``n_points + 1`` entries).
    dt_out : float or None
        Target spacing of the dense output (``"etd-bands"`` only).
    """

    t: np.ndarray
    bands: list | None
    dt: float
    n_steps: int
    n_points: int
    dt_out: float | None = None


def march_grid(red: ReducedRotor, *, speed_start, alpha, t_end, factors=None, method=DEFAULT_METHOD,
               steps_per_period=None, dt=None, n_bands=None):
    """The grid :func:`transient` marches on for ``method``: :func:`time_grid` for the uniform marches,
    :func:`speed_bands` and the dense output's point count for ``"etd-bands"``.  The command line's work estimate
    (steps and memory before a run) uses the same function, so the two cannot disagree."""
    v.choice("method", method, METHODS)
    if method == "etd-bands":
        w_max = max((speed_start + alpha * t_end) * max(red.rotor.speed_ratios.max(), 1.0), 1.0)
        t, bands = speed_bands(red, speed_start=speed_start, alpha=alpha, t_end=t_end, factors=factors,
                               steps_per_period=steps_per_period, n_bands=n_bands)
        dt_out = 2 * np.pi / (w_max * ETD_OUTPUT_PER_PERIOD)
        n_points = sum(b["n"] * _sub_steps(b, dt_out) for b in bands)  # see _dense_output
        return MarchGrid(t, bands, float(max(b["h"] for b in bands)), int(t.size - 1), int(n_points), float(dt_out))
    h, n_steps = time_grid(red, speed_start=speed_start, alpha=alpha, t_end=t_end, factors=factors, method=method,
                           steps_per_period=steps_per_period, dt=dt)
    return MarchGrid(np.linspace(0.0, t_end, n_steps + 1), None, float(h), int(n_steps), int(n_steps))


def min_steps(rotor, *, speed_start, alpha, t_end, method=DEFAULT_METHOD, steps_per_period=None):
    """A lower bound of :func:`march_grid`'s step count without a basis: the excitation's accumulated phase
    (largest speed ratio) times the method's steps per period, ``/ 2 pi``; for the uniform marches the phase
    at the top speed over the whole run.  Lets a caller refuse a hopeless run before any eigen-solve."""
    ratio = max(float(np.max(rotor.speed_ratios)), 1.0)
    if method == "etd-bands":
        phase = ratio * (speed_start * t_end + 0.5 * alpha * t_end**2)
    else:
        phase = max((speed_start + alpha * t_end) * ratio, 1.0) * t_end
    spp = _steps_per_period(method, steps_per_period)
    return int(min(np.ceil(phase * spp / (2 * np.pi) - 1e-9), 10**18))


def _steps_per_period(method, steps_per_period=None):
    """Steps per period of the largest excitation frequency: ``steps_per_period`` if given, else the method's
    default (:data:`ETD_STEPS_PER_PERIOD`, 20 for ``"rk4"``, :data:`ETD_BANDS_STEPS_PER_PERIOD`)."""
    if steps_per_period is not None:
        return steps_per_period
    return {"etd": ETD_STEPS_PER_PERIOD, "rk4": 20, "etd-bands": ETD_BANDS_STEPS_PER_PERIOD}[method]


def _rk4_growth(z):
    """|R(z)| of classical RK4, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24."""
    return np.abs(1 + z * (1 + z * (1 / 2 + z * (1 / 6 + z / 24))))


def stable_step(red: ReducedRotor, speeds, factors=None, *, margin=0.9):
    r"""Largest RK4 step (s) for which the reduced system is stable at every speed in ``speeds``.

    The eigenvalues :math:`\lambda` of the first-order reduced system
    :math:`\dot z = A z`, :math:`A = [[0, I], [-K(f), -(C + \omega G)]]`, are computed at each
    reference speed in ``speeds`` (rad/s) and each row of ``factors`` (sleeve stiffness factors;
    default the nominal), and the step is the largest ``h`` with :math:`|R(h\lambda)| \le 1` for
    all of them, times ``margin``.  Undamped modes give the familiar :math:`h\omega \le 2\sqrt2`;
    heavily damped ones (real :math:`\lambda` beyond :math:`-2.785/h`) shorten it.
    """
    r = red.basis.shape[1]
    f = np.ones((1, red.K_sleeves.shape[0])) if factors is None else np.atleast_2d(np.asarray(factors, float))
    lam = []
    for row in f:
        K = red.K_base + np.einsum("j,jab->ab", row, red.K_sleeves)
        for w in np.atleast_1d(speeds):
            A = np.block([[np.zeros((r, r)), np.eye(r)], [-K, -(red.C + w * red.G)]])
            lam.append(np.linalg.eigvals(A))
    lam = np.concatenate(lam)
    lam = lam[np.abs(lam) > 0]
    # For each eigenvalue, the first h along the ray h*lambda that leaves the stability region
    # (RK4's region reaches 2.83 on the imaginary axis and 2.79 on the negative real axis).
    s = np.linspace(1e-3, 3.0, 3000)
    grow = _rk4_growth(s[:, None] * (lam / np.abs(lam))[None, :]) > 1 + 1e-12
    first = np.where(grow.any(axis=0), s[np.argmax(grow, axis=0)], s[-1])
    return float(margin * np.min(first / np.abs(lam)))


@dataclass(frozen=True)
class RunUp:
    r"""A batch of run-up (or constant-speed) transients of one disc.

    Attributes
    ----------
    t : ndarray (n_t,)
        Time, s.
    speed : ndarray (n_t,)
        Reference (inner-rotor) speed at each time, rad/s.
    phase : ndarray (n_t,)
        Reference-shaft rotation angle :math:`\omega_0 t + \alpha t^2/2`, rad.
    x, y : ndarray (..., n_t)
        Displacement of the output disc, m (leading axes: the samples).
    dt : float
        Time step, s.
    n_modes : int
        Retained Ritz vectors.
    disc : str
    state : ndarray (..., 2 n_modes)
        Final modal state [eta, eta_dot].
    steps : int
        Time steps of the march (for ``method="etd-bands"`` fewer than the trace's ``t.size - 1`` points,
        which are its dense output).
    journals : tuple of str
        The AMBs whose journals were traced (``transient(..., journals=...)``), in the order of the journal
        axis of ``journal_x``; empty when they were not asked for (the default).
    journal_x, journal_y : ndarray (..., n_journals, n_t) or None
        Displacement of each journal (the shaft node its AMB acts on), m, from the same march as ``x, y``
        (the same modal state, mapped through the journal's rows of the Ritz basis); None without journals.
        The AMB air gap limits these, not the disc's.
    """

    t: np.ndarray
    speed: np.ndarray
    x: np.ndarray
    y: np.ndarray
    dt: float
    n_modes: int
    disc: str
    state: np.ndarray = None
    phase: np.ndarray = None
    steps: int = None
    journals: tuple = ()
    journal_x: np.ndarray = None
    journal_y: np.ndarray = None

    @property
    def radius(self):
        """Radial displacement sqrt(x^2 + y^2) of the output disc, m."""
        return np.hypot(self.x, self.y)

    @property
    def journal_radius(self):
        """Radial displacement of each journal, m, shape (..., n_journals, n_t).

        Raises ParameterError when the run-up did not trace the journals (``journals=False``, the default)."""
        if self.journal_x is None:
            raise v.ParameterError("journals: this run-up has no journal output (run it with journals=True, or a "
                                   "tuple of AMB names)")
        return np.hypot(self.journal_x, self.journal_y)

    @property
    def journal_peak_amplitude(self):
        """Largest radius of each journal over the trace, m, shape (..., n_journals)."""
        return np.max(self.journal_radius, axis=-1)

    @property
    def peak_index(self):
        """Index of the largest radius of each trace, shape (...)."""
        return np.argmax(self.radius, axis=-1)

    @property
    def peak_amplitude(self):
        """Largest radius of each trace, m, shape (...)."""
        return np.max(self.radius, axis=-1)

    @property
    def peak_speed(self):
        """Reference speed at the largest radius of each trace, rad/s, shape (...)."""
        return self.speed[self.peak_index]


@dataclass(frozen=True)
class Envelope:
    """Largest radius of a run-up trace in consecutive windows of the reference shaft's revolutions.

    Attributes
    ----------
    speed : ndarray (n_w,)
        Reference speed at the middle of each window (its mean phase), rad/s; at constant
        speed, the time at the middle of each window, s.  Common to every sample.
    amplitude : ndarray (..., n_w)
        Largest radius in each window, m.
    speed_at_max : ndarray (..., n_w)
        Reference speed at which each window's largest radius occurs, rad/s (at constant speed the time, s).
    revolutions : float
        Window length in reference revolutions.
    """

    speed: np.ndarray
    amplitude: np.ndarray
    speed_at_max: np.ndarray
    revolutions: float


def _window_index(phase, revolutions):
    """The window each phase falls in: whole multiples of ``2 pi revolutions`` passed (the window's first edge)."""
    return np.floor(phase / (2 * np.pi * revolutions) + 1e-12).astype(np.int64)


def window_centres(t, speed, phase, revolutions=1.0):
    """Windows of ``revolutions`` reference revolutions on a trace: ``(starts, ends, centres)``.

    ``starts``/``ends`` are index bounds (half-open) of consecutive windows; ``centres`` the reference
    speed (rad/s) at each window's mean phase, or the time (s) at constant speed: the mean of the window's own
    edges (multiples of ``2 pi revolutions``; the trace's ends for the first and last, partial windows), so that a
    window's centre does not depend on where the march put its samples (a run-up marched to a higher final speed,
    on other steps, has the same windows with the same centres).
    """
    v.positive("revolutions", revolutions)
    axis = t if np.ptp(speed) == 0 else speed
    k = _window_index(phase, revolutions)
    starts = np.concatenate([[0], np.nonzero(np.diff(k))[0] + 1])
    ends = np.concatenate([starts[1:], [t.size]])
    width = 2 * np.pi * revolutions
    lo = np.maximum(k[starts] * width, phase[0])
    hi = np.minimum((k[starts] + 1) * width, phase[-1])
    mid_phase = 0.5 * (lo + hi)
    centre = np.interp(mid_phase, phase, axis) if np.all(np.diff(phase) > 0) else axis[(starts + ends - 1) // 2]
    return starts, ends, centre


def envelope(result: RunUp, *, revolutions=1.0, journals=False):
    r"""Envelope of a run-up: the largest radius in each window of ``revolutions`` reference revolutions.

    The windows tile the trace without overlap, cut where the reference phase
    :math:`\varphi = \omega_0 t + \alpha t^2/2` passes multiples of
    :math:`2\pi\,\mathrm{revolutions}` (the last, partial window included).  With one revolution
    (the default) the envelope follows every peak of the trace: for a circular orbit it is the
    radius itself to within its change over one revolution, for an elliptic one the semi-major
    axis, and for the two-frequency orbit of a dual rotor it follows the beat.  The largest value
    of the envelope is the largest radius of the trace exactly (:attr:`RunUp.peak_amplitude`).

    A window's edges fall between the trace's samples.  Its value is the largest of its samples and of
    the radius at its two edges, interpolated linearly in the phase between the samples on either side
    (the radius varies slowly against the samples: it follows the beat, not the whirl), so that where
    the radius rises or falls through a window its value is read at the edge and not at the last
    sample before it.  On the preset's interval run-up this takes the envelope read on the march's own
    grid from 8e-3 to 1.7e-3 of the peak off an all-mode reference with a tenth of the step (what is
    left is the basis's truncation, the same as with the reference interpolated onto the grid).
    Longer windows (for example the common period of the two frequencies, 5 revolutions at
    :math:`r_u = 1.2`, see :func:`msds.solvers.harmonic.orbit_window`) smooth the beat away at the
    price of resolution: the envelope becomes a staircase as wide as the window.

    Parameters
    ----------
    result : RunUp
    revolutions : float
        Window length in reference revolutions (> 0).
    journals : bool
        False (default): the output disc's envelope.  True: each traced journal's
        (:attr:`RunUp.journal_radius`, the run-up computed with ``journals=...``), the amplitude of shape
        ``(..., n_journals, n_w)`` in the order of :attr:`RunUp.journals`; the same windows as the disc's.

    Returns
    -------
    Envelope
    """
    v.positive("revolutions", revolutions)
    if not isinstance(journals, (bool, np.bool_)):
        raise v.ParameterError(f"journals must be True or False, got {journals!r}")
    if result.phase is None:
        raise v.ParameterError("result has no phase (build it with msds.solvers.runup.transient)")
    r = result.journal_radius if journals else result.radius
    starts, ends, centre = window_centres(result.t, result.speed, result.phase, revolutions)
    amp = np.maximum.reduceat(r, starts, axis=-1)
    # The instant of each window's maximum: argmax within each window (windows are contiguous).
    idx = np.empty(r.shape[:-1] + (starts.size,), dtype=np.int64)
    for w, (a, b) in enumerate(zip(starts, ends)):
        idx[..., w] = a + np.argmax(r[..., a:b], axis=-1)
    axis = result.t if np.ptp(result.speed) == 0 else result.speed
    at = axis[idx]
    if starts.size > 1:
        # The radius at each edge (between samples a - 1 and a), linear in the phase; it belongs to both windows.
        # The window index rises from a - 1 to a, so the phase does too: no division by zero.
        a = starts[1:]
        phase = result.phase
        edge = 2 * np.pi * revolutions * _window_index(phase[a], revolutions)
        s = np.clip((edge - phase[a - 1]) / (phase[a] - phase[a - 1]), 0.0, 1.0)
        r_edge = r[..., a - 1] + s * (r[..., a] - r[..., a - 1])
        at_edge = axis[a - 1] + s * (axis[a] - axis[a - 1])
        for win in (slice(0, -1), slice(1, None)):  # each edge ends window w and starts window w + 1
            higher = r_edge > amp[..., win]
            amp[..., win] = np.where(higher, r_edge, amp[..., win])
            at[..., win] = np.where(higher, at_edge, at[..., win])
    return Envelope(centre, amp, at, float(revolutions))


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


def _sleeve_low_rank(red, fb):
    """The sleeve stiffness as low-rank terms: modal K_j = U_j S_j U_j^T (rank <= 4 per element).

    Returns ``(U, V, f)``: ``U`` (r, nu) and ``V = S U^T`` (nu, r) stacked over the sleeves, and the
    factor of each column per sample ``f`` (B, nu), so that ``sum_j f_j K_j eta = ((eta U) * f) V``.
    """
    r = red.basis.shape[1]
    Us, Vs = [], []
    for Kj in red.K_sleeves:
        lam, U = np.linalg.eigh(Kj)
        keep = np.abs(lam) > 1e-12 * max(np.abs(lam).max(), 1e-300)
        Us.append(U[:, keep])
        Vs.append((U[:, keep] * lam[keep]).T)
    if not Us:
        return np.zeros((r, 0)), np.zeros((0, r)), np.zeros((fb.shape[0], 0))
    return (np.concatenate(Us, axis=1), np.concatenate(Vs, axis=0),
            np.repeat(fb, [u.shape[1] for u in Us], axis=1))


def _march_rk4(red, low_rank, F, wh, z, out, h, n_steps, progress):
    """Classical RK4 on the reduced system (the reference method).  Returns the (n_t, B, 2) traces and the state."""
    r = red.basis.shape[1]
    U_all, V_all, f_cols = low_rank
    nu = U_all.shape[1]
    # One GEMM per stage: [eta | eta_dot] @ W = [eta K_base + eta_dot C, eta_dot G, eta U_j].
    # Row-vector form, hence the transposes.
    W = np.zeros((2 * r, 2 * r + nu))
    W[:r, :r] = red.K_base.T
    W[r:, :r] = red.C.T
    W[r:, r:2 * r] = red.G.T  # eta_dot @ G^T = (G eta_dot)^T; G is skew
    W[:r, 2 * r:] = U_all

    def acc(j, z):
        cols = z @ W
        a = F[j] - cols[:, :r] - wh[j] * cols[:, r:2 * r]
        if nu:
            a -= (f_cols * cols[:, 2 * r:]) @ V_all
        return a

    def step(k, z):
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
        return z + (h / 6) * np.concatenate([v1 + 2 * v2 + 2 * v3 + z4[:, r:], a1 + 2 * a2 + 2 * a3 + a4], axis=1)

    return _march_uniform(step, z, out, n_steps, progress)


def _march_uniform(step, z, out, n_steps, progress):
    """``n_steps`` of ``z = step(k, z)`` from ``z`` (B, 2r); returns the output trace (n_steps + 1, B, n_out)
    (``z[:, :r] @ out``, ``out`` (r, n_out): the output disc's x, y, then each journal's) and the final state,
    reporting ``progress(fraction)`` about 50 times."""
    r = out.shape[0]
    xy = np.empty((n_steps + 1, z.shape[0], out.shape[1]))
    xy[0] = z[:, :r] @ out
    every = max(1, n_steps // 50)
    for k in range(n_steps):
        if progress is not None and k % every == 0:
            progress(k / n_steps)
        z = step(k, z)
        xy[k + 1] = z[:, :r] @ out
    return xy, z


def _phi_functions(A, k_max=3):
    r"""``[exp(A), phi_1(A), ..., phi_k(A)]`` from one exponential of an augmented block matrix.

    With ``Z = [[A, I, 0, ..], [0, 0, I, ..], ..]`` (block size n, k_max + 1 block rows),
    ``expm(Z)``'s first block row is ``[e^A, phi_1(A), ..., phi_k(A)]``, where
    :math:`\varphi_k(A) = \int_0^1 e^{(1-s)A} s^{k-1}/(k-1)!\,ds` (Saad 1992; Al-Mohy and Higham 2011).
    """
    n = A.shape[0]
    Z = np.zeros(((k_max + 1) * n, (k_max + 1) * n))
    Z[:n, :n] = A
    for i in range(k_max):
        Z[i * n:(i + 1) * n, (i + 1) * n:(i + 2) * n] = np.eye(n)
    E = sla.expm(Z)[:n]
    return [E[:, i * n:(i + 1) * n] for i in range(k_max + 1)]


def _etd_matrices(red, h, L=None):
    """The constant matrices of one Krogstad ETD4 step of size ``h`` (row-vector form); ``L``, the linear part,
    defaults to the nominal non-rotating ``[[0, I], [-K(1), -C]]``."""
    r = red.basis.shape[1]
    if L is None:
        K1 = red.K_base + red.K_sleeves.sum(axis=0)
        L = np.block([[np.zeros((r, r)), np.eye(r)], [-K1, -red.C]])
    e_h, p1, p2, p3 = _phi_functions(h * L)
    e_2, q1, q2, _ = _phi_functions(0.5 * h * L)
    # u @ M.T applies M; N has a zero upper half, so only the lower-half columns of the phi matrices act on it.
    return {"E": e_h.T, "E2": e_2.T, "A1": (0.5 * h * q1[:, r:]).T, "B2": (h * q2[:, r:]).T,
            "C1": (h * p1[:, r:]).T, "C2": (2 * h * p2[:, r:]).T, "b1": (h * (p1 - 3 * p2 + 4 * p3)[:, r:]).T,
            "b2": (h * (2 * p2 - 4 * p3)[:, r:]).T, "b4": (h * (4 * p3 - p2)[:, r:]).T}


def _etd_step(m, nl, z, j):
    """One Krogstad step from ``z`` at half-step index ``j`` (``nl(j, u)`` is the explicit part, a new array).

    The sums accumulate in place into each product's result, in the order of the plain expression
    ``zE + Nu b1 + (Na + Nb) b2 + Nc b4`` (bit for bit the same), as in :func:`_march_etd_bands`."""
    Nu = nl(j, z)
    a = z @ m["E2"]
    a += Nu @ m["A1"]
    Na = nl(j + 1, a)
    b = (Na - Nu) @ m["B2"]
    b += a
    Nb = nl(j + 1, b)
    zE = z @ m["E"]
    c = Nu @ m["C1"]
    c += zE
    c += (Nb - Nu) @ m["C2"]
    Nc = nl(j + 2, c)
    Na += Nb
    out = Nu @ m["b1"]
    out += zE
    out += Na @ m["b2"]
    out += Nc @ m["b4"]
    return out


def _etd_explicit(red, low_rank, F, wh):
    """The explicit part ``N(j, u)``: forcing, gyroscopic and sleeve-perturbation terms (lower half)."""
    U_all, V_all, f_cols = low_rank
    return _explicit_part(red.G.T, U_all, V_all, f_cols - 1.0, F, wh)


def _explicit_part(Gt, U_all, V_all, fm1, F, speed):
    """``N(j, u) = F[j] - speed[j] (v G^T) - ((eta U) * fm1) V`` (``u = [eta, v]``, a new array), with the arrays
    as given (their dtype is the march's): of :func:`_etd_explicit`, and of each band of :func:`_march_etd_bands`
    with ``speed`` the remainder of the band's linearisation speed."""
    r = Gt.shape[0]

    def nl(j, u):
        g = u[:, r:] @ Gt
        g *= -speed[j]
        g += F[j]
        if U_all.shape[1]:
            p = u[:, :r] @ U_all
            p *= fm1
            g -= p @ V_all
        return g

    return nl


def etd_growth(red: ReducedRotor, h, factors, speeds):
    """Largest spectral radius of the free (unforced) one-step map of :func:`_march_etd` over the
    rows of ``factors`` and the reference speeds ``speeds`` (held constant over the step); <= 1 is stable."""
    return _etd_growth_m(red, _etd_matrices(red, h), np.atleast_2d(np.asarray(factors, float)), speeds)


def _march_etd(red, low_rank, F, wh, z, out, h, n_steps, progress):
    r"""Exponential RK4 (Krogstad 2005) on the reduced system; returns the (n_t, B, 2) traces and the state.

    The nominal, non-rotating linear part :math:`L = [[0, I], [-K(1), -C]]` (every sleeve factor 1, the
    bearing damping) is integrated exactly through :math:`e^{hL}` and the :math:`\varphi_k(hL)`; the rest,
    :math:`N = [0;\, F(t) - \omega(t) G\dot\eta - \sum_j (f_j - 1) K_j \eta]`, explicitly with
    Krogstad's fourth-order stages.  Stiff, heavily damped modes therefore cost nothing in step size;
    the step is set by the forcing, and checked for the stability of the explicit part (:func:`etd_growth`).
    """
    m = _etd_matrices(red, h)
    nl = _etd_explicit(red, low_rank, F, wh)
    return _march_uniform(lambda k, z: _etd_step(m, nl, z, 2 * k), z, out, n_steps, progress)


# ---- the banded exponential integrator (method="etd-bands"): steps that follow the excitation frequency

#: Output samples per period of the largest excitation frequency of ``method="etd-bands"`` (its trace is
#: interpolated between the steps, see :func:`_dense_output`).
ETD_OUTPUT_PER_PERIOD = 20

#: Default number of speed bands of ``method="etd-bands"`` (equal widths in speed, hence in time).
ETD_BANDS = 16

#: Default steps per period of the largest excitation frequency at each band's top speed for
#: ``method="etd-bands"`` (chosen on the interval run-up of the calibrated preset, benchmarks/bench_runup.py:
#: lambda of the peak within 4e-4 of the same basis with a fine step, the trace within 3e-4 of its peak).
ETD_BANDS_STEPS_PER_PERIOD = 10


def _phi_scalar(z, k_max=3):
    """``[exp(z), phi_1(z), .., phi_k(z)]`` element-wise for complex ``z``: the recurrence
    :math:`\\varphi_{k+1}(z) = (\\varphi_k(z) - 1/k!)/z` for ``|z| >= 1``, the Taylor series below (no cancellation)."""
    z = np.asarray(z, dtype=complex)
    small = np.abs(z) < 1.0
    zs = np.where(small, 1.0, z)
    out = [np.exp(z)]
    fact = 1.0  # (k - 1)!
    for k in range(1, k_max + 1):
        rec = (out[-1] - 1.0 / fact) / zs
        fact *= k
        ser = np.zeros_like(z)
        term = np.full_like(z, 1.0 / fact)  # z^n / (n + k)!, n = 0
        for n in range(1, 30):
            ser += term
            term = term * z / (n + k)
        out.append(np.where(small, ser, rec))
    return out


def _linear_part_eig(red, speed=0.0):
    """``(L, lam, V, V^-1)`` of the linear part ``L = [[0, I], [-K(1), -(C + speed G)]]``: what
    :func:`_etd_matrices_eig` needs of ``L`` for every step ``h`` (a band tries many steps at one speed)."""
    r = red.basis.shape[1]
    K1 = red.K_base + red.K_sleeves.sum(axis=0)
    L = np.block([[np.zeros((r, r)), np.eye(r)], [-K1, -(red.C + speed * red.G)]])
    lam, V = np.linalg.eig(L)
    return L, lam, V, np.linalg.inv(V)


def _etd_matrices_eig(red, h, speed=0.0, eig=None):
    """:func:`_etd_matrices` for the linear part ``L = [[0, I], [-K(1), -(C + speed G)]]`` through one
    eigendecomposition of ``L`` (about 20x cheaper than the augmented exponentials; ``eig``, from
    :func:`_linear_part_eig` at the same ``speed``, saves even that); falls back to those when the eigenvectors
    are ill-conditioned."""
    r = red.basis.shape[1]
    L, lam, V, Vi = _linear_part_eig(red, speed) if eig is None else eig
    if np.linalg.norm(V, 1) * np.linalg.norm(Vi, 1) > 1e8:  # ill-conditioned eigenvectors
        return _etd_matrices(red, h, L=L)
    Vl = Vi[:, r:]  # N has a zero upper half: only these columns act on it
    e_h, p1, p2, p3 = _phi_scalar(h * lam)
    e_2, q1, q2, _ = _phi_scalar(0.5 * h * lam)

    def mat(d, w=Vi):
        return np.real((V * d) @ w).T

    return {"E": mat(e_h), "E2": mat(e_2), "A1": mat(0.5 * h * q1, Vl), "B2": mat(h * q2, Vl),
            "C1": mat(h * p1, Vl), "C2": mat(2 * h * p2, Vl), "b1": mat(h * (p1 - 3 * p2 + 4 * p3), Vl),
            "b2": mat(h * (2 * p2 - 4 * p3), Vl), "b4": mat(h * (4 * p3 - p2), Vl)}


def speed_bands(red: ReducedRotor, *, speed_start, alpha, t_end, factors=None, steps_per_period=None,
                n_bands=None):
    """The time grid of ``method="etd-bands"``: ``(t, bands)``.

    The run is cut into ``n_bands`` (default :data:`ETD_BANDS`) equal intervals of time (equal widths in
    speed).  Band ``b`` integrates the gyroscopic term at its middle speed ``w_b`` exactly (in the linear part
    ``L_b = [[0, I], [-K(1), -(C + w_b G)]]``) and only the remainder ``(w - w_b) G`` explicitly, with a constant
    step giving the largest excitation frequency at the band's top speed ``steps_per_period`` steps (default
    :data:`ETD_BANDS_STEPS_PER_PERIOD`), shortened until the free one-step map is stable (:func:`etd_growth`) at the
    band's two end speeds for the corners of the factor box (widened as in :func:`time_grid`), and for each sample
    of a batch wider than that box (see :func:`_rows_to_check`).  The step count
    thus follows the accumulated phase of the excitation instead of ``w_max * t_end``.  The slowest band's
    reference frequency is at least the lowest natural frequency of the basis.

    Returns ``t`` (n_steps + 1,), the step times, and ``bands``, one dict per band with its first step
    index ``k0``, step count ``n``, step ``h``, linearisation speed ``w`` and ETD matrices ``m``.
    """
    rotor = red.rotor
    fb = np.ones((1, len(rotor.sleeve_names))) if factors is None else np.atleast_2d(np.asarray(factors, float))
    spp = _steps_per_period("etd-bands", steps_per_period)
    v.positive("steps_per_period", spp)
    n_bands = ETD_BANDS if n_bands is None else v.integer("n_bands", n_bands, 1)
    if alpha == 0:
        n_bands = 1
    corners, rows = _box_corners(fb), _rows_to_check(fb)
    ratio = max(rotor.speed_ratios.max(), 1.0)
    w_floor = max(float(red.frequencies.min()), 1.0)
    edges = np.linspace(0.0, t_end, n_bands + 1)
    ts, bands, k0 = [np.zeros(1)], [], 0
    for b in range(n_bands):
        ta, tb = edges[b], edges[b + 1]
        wa, wb = speed_start + alpha * ta, speed_start + alpha * tb
        w_lin = 0.5 * (wa + wb)
        w_ref = max(wb * ratio, w_floor)
        n = int(np.ceil((tb - ta) * w_ref * spp / (2 * np.pi) - 1e-9))
        # The free map's instabilities come in narrow windows of the step (resonances of the explicit sleeve
        # term with the stiff modes) and at high speed: shorten the step by small increments.
        # A wide factor box (the stiffness itself uncertain, factors far from 1) needs several times the steps:
        # after 20 small increments the step shrinks geometrically, as in time_grid.
        eig = _linear_part_eig(red, w_lin)  # the same linear part for every step tried in this band
        for it in range(60):
            m = _etd_matrices_eig(red, (tb - ta) / n, w_lin, eig)
            if _contracts(red, m, (corners, rows), (wa, wb), w_lin):
                break
            n = int(np.ceil(n * (1.03 if it < 20 else 1.25)))
        else:
            raise v.ParameterError("no stable step found for the exponential integrator (60 reductions)")
        h = (tb - ta) / n
        bands.append({"k0": k0, "n": n, "h": h, "w": w_lin, "m": m})
        ts.append(ta + h * np.arange(1, n + 1))
        ts[-1][-1] = tb
        k0 += n
    return np.concatenate(ts), bands


def _warn_caller(message, category):
    """``warnings.warn`` attributed to the first caller outside the msds package (the user's script or notebook),
    however deep inside msds (runup, an interval problem's run) the warning arises."""
    import os
    import sys
    import warnings

    package = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    frame, level = sys._getframe(1), 2  # stacklevel 1 is this function, 2 its caller
    while frame is not None and os.path.abspath(frame.f_code.co_filename).startswith(package + os.sep):
        frame, level = frame.f_back, level + 1
    warnings.warn(message, category, stacklevel=level)


def _linearised(red, fb, widen=ETD_DEVIATION):
    """The reduced rotor and factor rows an exponential march runs on: ``(red, fb)`` itself for a batch inside
    ``1 +/- widen`` (its linear part at the nominal stiffness, the same for every such batch), else the linear part
    at the middle ``f_m`` of the batch's box, with the factors measured relative to it.

    ``K(f) = K_base + sum_j f_j K_j = K_base + sum_j (f_j / f_mj) (f_mj K_j)``: the march on the sleeve stiffnesses
    ``f_m K`` and the factors ``f / f_m`` is the same model, with an explicit sleeve term ``(f - f_m) K`` instead of
    ``(f - 1) K``: none for a single sample, half the box's width for a box far from 1 on one side, unchanged for a
    box centred on 1 (the interval method's)."""
    if _inside(fb, 1 - widen, 1 + widen):
        return red, fb
    mid = 0.5 * (fb.min(axis=0) + fb.max(axis=0))
    if np.allclose(mid, 1.0, rtol=0.0, atol=1e-12):
        return red, fb
    return replace(red, K_sleeves=red.K_sleeves * mid[:, None, None]), fb / mid


def _box_corners(fb, widen=ETD_DEVIATION):
    """The two corners of the box of factor rows ``fb`` (B, n_sleeves) where every sleeve is softest or stiffest,
    the box widened to ``1 +/- widen`` so that every batch inside that box gets the same step: (2, n_sleeves)."""
    return np.vstack([np.minimum(fb.min(axis=0), 1 - widen), np.maximum(fb.max(axis=0), 1 + widen)])


def _rows_to_check(fb, widen=ETD_DEVIATION):
    """The batch's own distinct factor rows when its box is wider than ``1 +/- widen``, else an empty (0, n) array.

    Inside the widened box the step is set by the forcing and the physical damping keeps every sample's map
    contracting (measured for all 126 samples of the preset's interval run-up at 90 %, on the default and the
    converged basis; tests/test_runup_fast.py checks its nominal and extreme samples); the two corners suffice.
    Beyond it the explicit sleeve term is large, and the map's instabilities come in narrow windows of the
    factors as well as of the step: on the wide box of the stiffness reading a step stable at every corner of
    the box let an interior sample (one sleeve stiffer, one softer) grow by e^37 over one band.  So a wide batch
    is checked sample by sample."""
    if _inside(fb, 1 - widen, 1 + widen):
        return fb[:0]
    return np.unique(fb, axis=0)


def _inside(fb, lo, hi):
    """Whether every factor of the rows ``fb`` lies in ``[lo, hi]`` (True for a rotor without sleeves)."""
    return bool(np.all((fb >= lo) & (fb <= hi)))


def _contracts(red, m, row_sets, speeds, w_lin=0.0):
    """Whether the free one-step maps with matrices ``m`` contract (spectral radius <= 1 + 1e-9) for every row of
    each array in ``row_sets`` (the box's corners, then the rows to check; an empty array is skipped), in turn,
    at each of ``speeds`` in turn: the first map that grows ends the check (most steps a wide box tries fail)."""
    return all(_etd_growth_m(red, m, rows, (w,), w_lin) <= 1 + 1e-9
               for rows in row_sets if rows.shape[0] for w in np.atleast_1d(speeds))


def _etd_growth_m(red, m, rows, speeds, w_lin=0.0):
    """:func:`etd_growth` with given step matrices ``m`` whose linear part holds the gyroscopic term at ``w_lin``,
    for the factor rows ``rows`` (n, n_sleeves): one batched step of the identity per speed gives every row's map,
    and one batched eigenvalue solve their spectral radii."""
    r = red.basis.shape[1]
    rho = 0.0
    for i in range(0, rows.shape[0], 128):  # chunks of rows: bounded memory for a large batch
        chunk = rows[i:i + 128]
        n = chunk.shape[0]
        low = _sleeve_low_rank(red, np.repeat(chunk, 2 * r, axis=0))  # row block k: the map of factor row k
        eye = np.tile(np.eye(2 * r), (n, 1))
        maps = []
        for w in np.atleast_1d(speeds):
            nl = _etd_explicit(red, low, np.zeros((3, r)), np.full(3, float(w) - w_lin))
            maps.append(_etd_step(m, nl, eye, 0).reshape(n, 2 * r, 2 * r))
        rho = max(rho, float(np.max(np.abs(np.linalg.eigvals(np.concatenate(maps))))))
    return rho


def _march_etd_bands(red, low_rank, F, wh, z, out, bands, progress, dtype=np.float64):
    """Krogstad ETD4 (the stages of :func:`_etd_step`) band by band, each band with its own step and matrices.

    ``F`` and ``wh`` are on the half-step grid of the nonuniform steps.  The explicit part of a band is
    ``F - (w - w_b) G v - sum_j (f_j - 1) K_j eta`` (``w_b`` in the band's linear part); the output disc's
    displacement and velocity come with the products of the explicit part, its acceleration from the linear
    part and the explicit part at the step's start.  Returns them as ``(n_steps + 1, 3, B, n_out)`` (for
    :func:`_dense_output`; ``out`` (r, n_out) maps the modal coordinates to the outputs: the output disc's x, y,
    then each journal's x, y) and the final state.  ``dtype=numpy.float32`` marches in single precision."""
    r = red.basis.shape[1]
    U_all, V_all, f_cols = low_rank
    nu = U_all.shape[1]
    B = z.shape[0]
    cast = lambda a: np.ascontiguousarray(a, dtype=dtype)  # noqa: E731
    fm1, U_all, V_all, F, z = cast(f_cols - 1.0), cast(U_all), cast(V_all), cast(F), cast(z)
    n_steps = bands[-1]["k0"] + bands[-1]["n"]
    K1 = red.K_base + red.K_sleeves.sum(axis=0)
    Gt = cast(red.G.T)
    Gto = cast(np.concatenate([red.G.T, out], axis=1))  # v @ Gto = [v G^T, v out]
    Uo = cast(np.concatenate([U_all, out], axis=1))  # eta @ Uo = [eta U, eta out]
    out_c = cast(out)
    pva = np.empty((n_steps + 1, 3, B, out.shape[1]), dtype=dtype)
    every = max(1, n_steps // 50)
    for band in bands:
        m, w_lin = band["m"], band["w"]
        E, B2, C1, C2, b1, b2, b4 = (cast(m[key]) for key in ("E", "B2", "C1", "C2", "b1", "b2", "b4"))
        # z @ Acc + N @ out: the output disc's acceleration (the linear part's and the explicit part's); it comes
        # with the first stage's products, z @ [E2 | Acc] + Nu @ [A1 | out].
        Acc = np.vstack([-K1.T @ out, -(red.C + w_lin * red.G).T @ out])
        E2a = cast(np.concatenate([m["E2"], Acc], axis=1))
        A1o = cast(np.concatenate([m["A1"], out], axis=1))
        dl = cast(wh - w_lin)  # the gyroscopic remainder's speed, on the half-step grid
        nl = _explicit_part(Gt, U_all, V_all, fm1, F, dl)
        # The sums below accumulate in place into each product's result: the same operations in the same order
        # (the results are bit for bit those of the plain expressions), without a temporary per operation, which
        # takes about a tenth of the march's time off at this size (the stacked products were slower).

        for k in range(band["k0"], band["k0"] + band["n"]):
            if progress is not None and k % every == 0:
                progress(k / n_steps)
            j = 2 * k
            pv = z[:, r:] @ Gto
            pu = z[:, :r] @ Uo
            Nu = pv[:, :r] * -dl[j]
            Nu += F[j]
            if nu:
                p = pu[:, :nu] * fm1
                Nu -= p @ V_all
            pva[k, 0] = pu[:, nu:]
            pva[k, 1] = pv[:, r:]
            a2 = z @ E2a
            a2 += Nu @ A1o
            pva[k, 2] = a2[:, 2 * r:]
            a = a2[:, :2 * r]
            Na = nl(j + 1, a)
            b = (Na - Nu) @ B2
            b += a
            Nb = nl(j + 1, b)
            zE = z @ E
            c = Nu @ C1
            c += zE
            c += (Nb - Nu) @ C2
            Nc = nl(j + 2, c)
            Na += Nb
            z = Nu @ b1
            z += zE
            z += Na @ b2
            z += Nc @ b4
    pva[n_steps, 0] = z[:, :r] @ out_c
    pva[n_steps, 1] = z[:, r:] @ out_c
    pva[n_steps, 2] = z @ cast(Acc) + nl(2 * n_steps, z) @ out_c
    return pva, z.astype(np.float64)


def _dense_output(t, bands, pva, dt_out, journals=False):
    """The output disc's trace between the steps: quintic Hermite interpolation of the displacement, velocity
    and acceleration at each step's ends (error of order (h omega)^6), ``m_b = ceil(h_b / dt_out)`` points per
    step of band ``b``.  Returns the output times and the trace, ``(2, B, n_out + 1)``: x and y of each sample.

    ``pva`` ``(n_steps + 1, 3, B, n_c)``: its first two output columns are the disc's x and y; with
    ``journals=True`` the rest (x, y of each journal, in pairs) are interpolated alike and returned third, as
    ``(journal_x, journal_y)``, each ``(B, n_journals, n_out + 1)``."""
    n1, _, B, n_c = pva.shape
    n_j = (n_c - 2) // 2 if journals else 0
    P = pva.reshape(n1, 3, n_c * B)
    mbs = [_sub_steps(band, dt_out) for band in bands]
    n_out = 1 + sum(band["n"] * mb for band, mb in zip(bands, mbs))
    xy = np.empty((2, B, n_out))
    xy[:, :, 0] = pva[0, 0, :, :2].T
    if n_j:
        jx, jy = np.empty((B, n_j, n_out)), np.empty((B, n_j, n_out))
        jx[:, :, 0], jy[:, :, 0] = pva[0, 0, :, 2::2], pva[0, 0, :, 3::2]
    i = 1
    for band, mb in zip(bands, mbs):
        k0, n, h = band["k0"], band["n"], band["h"]
        th = np.arange(1, mb + 1) / mb
        # Weights of [p0, v0, a0] and [p1, v1, a1] at the fractions th of a step.
        Hs = np.array([1 - 10 * th**3 + 15 * th**4 - 6 * th**5, h * (th - 6 * th**3 + 8 * th**4 - 3 * th**5),
                       h * h * (th**2 / 2 - 1.5 * th**3 + 1.5 * th**4 - th**5 / 2)]).T
        He = np.array([10 * th**3 - 15 * th**4 + 6 * th**5, h * (-4 * th**3 + 7 * th**4 - 3 * th**5),
                       h * h * (th**3 / 2 - th**4 + th**5 / 2)]).T
        x = np.matmul(Hs, P[k0:k0 + n]) + np.matmul(He, P[k0 + 1:k0 + n + 1])  # (n, mb, n_c B)
        x = x.reshape(n * mb, B, n_c)
        xy[:, :, i:i + n * mb] = x[:, :, :2].transpose(2, 1, 0)
        if n_j:
            jx[:, :, i:i + n * mb] = x[:, :, 2::2].transpose(1, 2, 0)
            jy[:, :, i:i + n * mb] = x[:, :, 3::2].transpose(1, 2, 0)
        i += n * mb
    if journals:
        return dense_times(t, bands, dt_out), xy, ((jx, jy) if n_j else (None, None))
    return dense_times(t, bands, dt_out), xy


def _sub_steps(band, dt_out):
    """Output points per step of a band of :func:`speed_bands` in the dense output of spacing ``dt_out``."""
    return max(1, int(np.ceil(band["h"] / dt_out - 1e-9)))


def dense_times(t, bands, dt_out):
    """The times of :func:`_dense_output`'s trace (``RunUp.t`` of ``method="etd-bands"``): ``m_b`` equal
    sub-steps in each step of band ``b``, from the step times ``t`` and the bands of :func:`speed_bands`."""
    ts = [t[:1]]
    for band in bands:
        k0, n = band["k0"], band["n"]
        mb = _sub_steps(band, dt_out)
        th = np.arange(1, mb + 1) / mb
        tt = t[k0:k0 + n, None] + (t[k0 + 1:k0 + n + 1] - t[k0:k0 + n])[:, None] * th[None, :]
        ts.append(tt.reshape(-1))
    return np.concatenate(ts)


def transient(rotor: AssembledRotor, unbalances, *, speed_start=0.0, alpha=500.0, t_end=None, speed_end=None,
              factors=None, disc=None, forcing="exact", initial="rest", steps_per_period=None, cutoff=1.5,
              n_modes=N_MODES, reduced=None, dt=None, static_correction=None, initial_state=None, progress=None,
              max_steps=2_000_000, max_memory=2 * 2**30, method=DEFAULT_METHOD, n_bands=None, precision="double",
              journals=False):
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
    disc : str, optional
        Output disc (default: the model's first disc).
    journals : bool or sequence of str
        Also trace the AMB journals, the shaft nodes the magnetic bearings act on (whose radius, not a
        disc's, the AMB air gap limits): True for every AMB of the model (in model order), or the names of
        some AMBs; False (default) for none.  They come from the same march, from the same modal state as the
        output disc's trace (one more output column pair per journal in the march's output products and the
        dense output), into :attr:`RunUp.journal_x`, :attr:`RunUp.journal_y` (``(..., n_journals, n_t)``, m);
        :func:`envelope` with ``journals=True`` gives their envelopes.  Off, the march is the default's, bit for
        bit and at its cost.
    forcing : {"exact", "paper"}
        The exact run-up force (default) or Eq. (3) as printed.
    initial : {"rest", "steady"}
        Start from rest or from the steady state at ``speed_start``.
    initial_state : (q0, v0), optional
        Physical displacement and velocity (n_dof,) to start from instead
        (projected mass-orthogonally on the basis).
    progress : callable, optional
        Called as ``progress(fraction)`` about 50 times during the march (0 < fraction <= 1).
    method : {"etd", "rk4", "etd-bands"}
        ``"etd"``: exponential fourth-order Runge-Kutta (Krogstad) on uniform steps, the nominal linear part
        exact, so damping and stiff modes do not limit the step.  ``"rk4"``: classical RK4 with a step inside
        its stability region (:func:`stable_step`), the reference method.  ``"etd-bands"`` (the default,
        :data:`DEFAULT_METHOD`, about 4x faster than ``"etd"``): the same scheme with a step that follows the
        excitation frequency, constant in each of
        ``n_bands`` speed bands, the gyroscopic term at each band's middle speed in the exact linear part
        (:func:`speed_bands`); its result's ``t`` is non-uniform and ``dt`` is the largest step.  ``dt`` can be
        set only for the uniform marches.  The exponential marches treat the sleeves' deviation from their nominal
        stiffness explicitly: outside the factors :data:`ETD_VERIFIED` they warn (:class:`StepAccuracyWarning`),
        and ``"rk4"`` is the method to use or to compare with there.
    n_bands : int, optional
        Speed bands of ``method="etd-bands"`` (default :data:`ETD_BANDS`); only with that method.
    precision : {"double", "single"}
        Arithmetic of the ``"etd-bands"`` march (the matrices are computed in double precision either way);
        ``"single"`` is about 1.5x faster and changes lambda of the preset's run-up peak by about 1e-6.
    max_steps, max_memory : int
        Refuse (ParameterError, with the estimate) a march of more time steps or whose traces
        need more bytes than these.
    steps_per_period : float, optional
        Time steps per period of the largest excitation frequency (default
        :data:`ETD_STEPS_PER_PERIOD` for ``"etd"``, 20 for ``"rk4"``; for ``"etd-bands"`` per period of
        the largest excitation frequency at each band's top speed, default :data:`ETD_BANDS_STEPS_PER_PERIOD`).
    cutoff : float
        Keep Ritz modes up to ``cutoff`` times the largest excitation frequency
        (``numpy.inf`` keeps all: exact).
    n_modes : int
        Keep at least this many modes (default :data:`N_MODES`, chosen on the paper preset by the
        convergence of lambda of the run-up peak against every mode of the model: see the book's
        chapter 4 and benchmarks/bench_runup.py).
    reduced : ReducedRotor, optional
        A precomputed reduction (reused across calls).
    dt : float, optional
        Override the time step, s (must satisfy the RK4 stability limit).
    static_correction : {None, "basis"}
        ``"basis"``: enrich the Ritz basis with the static deflections under
        unit loads at the unbalanced discs and the output disc (re-orthogonalised
        by a Rayleigh-Ritz solve, see :func:`reduce`, which also offers vectors
        for the sleeves' stiffness and the bearings).  It restores the truncated
        modes' quasi-static part; on the paper preset the truncation error is
        mostly dynamic coupling through the AMB damping and gyroscopics, so more
        true modes (the default) do better per unit of work.  ``None`` (default):
        modal truncation.

    Returns
    -------
    RunUp
    """
    v.nonnegative("speed_start", speed_start)
    v.nonnegative("alpha", alpha)
    v.integer("n_modes", n_modes, 1)
    if progress is not None and not callable(progress):
        raise v.ParameterError(f"progress must be a callable of the fraction done (or None), got {progress!r}")
    if speed_end is not None:
        v.finite("speed_end", speed_end)
    v.choice("forcing", forcing, ("exact", "paper"))
    v.choice("initial", initial, ("rest", "steady"))
    v.choice("static_correction", static_correction, ("basis", None))
    v.choice("method", method, METHODS)
    if n_bands is not None:
        if method != "etd-bands":
            raise v.ParameterError(f"n_bands is used only with method='etd-bands', got n_bands={n_bands!r} with "
                                   f"method={method!r}")
        v.integer("n_bands", n_bands, 1)
    v.choice("precision", precision, ("double", "single"))
    if precision != "double" and method != "etd-bands":
        raise v.ParameterError(f"precision is used only with method='etd-bands', got precision={precision!r} with "
                               f"method={method!r}")
    if method == "etd-bands" and dt is not None:
        raise v.ParameterError(f"dt cannot be set with method='etd-bands' (its steps follow the speed; use "
                               f"steps_per_period, or method='etd' for uniform steps), got dt={dt!r}")
    if steps_per_period is not None:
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
    if not rotor.disc_names:
        raise v.ParameterError("the model has no disc to report (the output disc)")
    disc = rotor.disc_names[0] if disc is None else disc
    di = rotor.disc_index(disc)
    journal_names, journal_rows = _journal_rows(rotor, journals)
    w_max = max((speed_start + alpha * t_end) * max(rotor.speed_ratios.max(), 1.0), 1.0)
    if reduced is None:
        static = tuple(u.disc for u in unbalances) + (disc,) if static_correction == "basis" else ()
        # n_modes is a floor: at low speed the cutoff alone would keep too few modes.
        red = reduce(rotor, max_frequency=cutoff * w_max, n_modes=n_modes, static_discs=static)
    else:
        red = reduced
    f = None if factors is None else np.asarray(factors, dtype=float)
    if f is not None:
        if f.shape[-1:] != (len(rotor.sleeve_names),):
            raise v.ParameterError(f"factors must have a last axis of length {len(rotor.sleeve_names)}, got {f.shape}")
        v.positive("factors", f)
    batch = () if f is None else f.shape[:-1]
    fb = np.ones((1, len(rotor.sleeve_names))) if f is None else f.reshape(-1, f.shape[-1])
    red_m, fb_m = red, fb  # the march's: the exponential marches' linear part may be moved (below)
    if method != "rk4":
        red_m, fb_m = _linearised(red, fb)
    grid = march_grid(red_m, speed_start=speed_start, alpha=alpha, t_end=t_end, factors=fb_m, method=method,
                      steps_per_period=steps_per_period, dt=dt, n_bands=n_bands)
    if method != "rk4" and not _inside(fb_m, *ETD_VERIFIED):
        _warn_caller(f"sleeve factors from {fb.min():.3g} to {fb.max():.3g} ({fb_m.min():.3g} to {fb_m.max():.3g} "
                     f"of the exponential march's linear part), outside {ETD_VERIFIED[0]}-{ETD_VERIFIED[1]} where "
                     f"the accuracy of method={method!r} is checked (the explicit sleeve term's error grows beyond, "
                     "and a wide box's step is set by its stability, not its accuracy); compare with method='rk4'",
                     StepAccuracyWarning)
    t, bands, dt, n_steps, n_points = grid.t, grid.bands, grid.dt, grid.n_steps, grid.n_points
    B = fb.shape[0]
    need = 16 * B * (n_points + 1) * (1 + len(journal_names))  # the x, y traces of every sample, bytes
    if n_steps > max_steps or need > max_memory:
        raise v.ParameterError(
            f"the run-up needs {n_steps} time steps and {need / 2**30:.2f} GiB for {B} traces"
            f"{f' (and {len(journal_names)} journals each)' if journal_names else ''} (limits: max_steps="
            f"{max_steps}, max_memory={max_memory / 2**30:.2f} GiB); shorten it, raise alpha, or raise the limits")
    r = red.basis.shape[1]
    low_rank = _sleeve_low_rank(red_m, fb_m)
    if method == "etd-bands":
        th = np.empty(2 * n_steps + 1)  # half-step grid: the steps' ends and midpoints
        th[0::2] = t
        th[1::2] = 0.5 * (t[:-1] + t[1:])
    else:
        th = np.linspace(0.0, t_end, 2 * n_steps + 1)  # half-step grid
    wh = speed_start + alpha * th
    coefs, patterns = _load_history(rotor, unbalances, th, speed_start, alpha, forcing)
    F = coefs @ (patterns.T @ red.basis)  # modal forcing on the half-step grid (n_half, r)
    rows = list(rotor.disc_dofs[di]) + journal_rows  # the outputs: the disc's x, y, then each journal's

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
        try:
            q0, v0 = (np.asarray(a, dtype=float) for a in initial_state)
        except (TypeError, ValueError):
            raise v.ParameterError(f"initial_state must be (q0, v0), two arrays of length n_dof={rotor.n_dof} "
                                   f"(m or rad, and per second), got {initial_state!r}") from None
        if q0.shape[-1:] != (rotor.n_dof,) or v0.shape[-1:] != (rotor.n_dof,):
            raise v.ParameterError(f"initial_state must hold two arrays of length n_dof={rotor.n_dof}")
        v.finite("initial_state", np.concatenate([q0.ravel(), v0.ravel()]))
        Mphi = rotor.M @ red.basis
        z[:, :r] = q0 @ Mphi
        z[:, r:] = v0 @ Mphi
    if method == "etd-bands":
        pva, z = _march_etd_bands(red_m, low_rank, F, wh, z, red.basis[rows].T, bands, progress,
                                  np.float32 if precision == "single" else np.float64)
        if journal_names:
            t, (xs, ys), jxy = _dense_output(t, bands, pva, grid.dt_out, journals=True)
        else:
            t, (xs, ys) = _dense_output(t, bands, pva, grid.dt_out)
        march_steps, n_steps = n_steps, t.size - 1
    else:
        march = _march_rk4 if method == "rk4" else _march_etd
        xy, z = march(red_m, low_rank, F, wh, z, red.basis[rows].T, dt, n_steps, progress)  # (n_t, B, n_c)
        march_steps = n_steps
        xs = np.ascontiguousarray(xy[:, :, 0].T)
        ys = np.ascontiguousarray(xy[:, :, 1].T)
        if journal_names:
            jxy = tuple(np.ascontiguousarray(xy[:, :, c::2].transpose(1, 2, 0)) for c in (2, 3))  # (B, n_j, n_t)
    if progress is not None:
        progress(1.0)
    if not (np.all(np.isfinite(xs)) and np.all(np.isfinite(ys))):
        raise FloatingPointError("the transient diverged; use a smaller dt or more steps_per_period")
    shape = batch + (n_steps + 1,)
    journal_xy = (None, None)
    if journal_names:
        if not all(np.all(np.isfinite(a)) for a in jxy):
            raise FloatingPointError("the transient diverged; use a smaller dt or more steps_per_period")
        jshape = batch + (len(journal_names), n_steps + 1)
        journal_xy = tuple(a.reshape(jshape) for a in jxy)  # (B, n_j, n_t) -> (batch..., n_journals, n_t)
    return RunUp(t, speed_start + alpha * t, xs.reshape(shape), ys.reshape(shape), float(dt), int(r), disc,
                 z.reshape(batch + (2 * r,)), speed_start * t + 0.5 * alpha * t * t, int(march_steps),
                 journal_names, *journal_xy)


def _journal_rows(rotor, journals):
    """The traced journals of :func:`transient`'s ``journals``: ``(names, DOFs)``, the names of the AMBs (a tuple)
    and their journals' x and y DOFs, in pairs (a list), both empty for ``journals=False``."""
    from .harmonic import _amb_journals

    if isinstance(journals, np.bool_):
        journals = bool(journals)
    if journals is False or journals is None:
        return (), []
    amb = _amb_journals(rotor)
    known = [a[0] for a in amb]
    if journals is True:
        if not amb:
            raise v.ParameterError("journals=True: the model has no magnetic bearing, so there is no journal to trace")
        chosen = known
    else:
        if isinstance(journals, str):
            journals = (journals,)
        if not hasattr(journals, "__iter__"):  # (True and False, numpy's too, are handled above)
            raise v.ParameterError(f"journals must be True, False or a sequence of AMB names {known}, got {journals!r}")
        chosen = list(dict.fromkeys(journals))
        for name in chosen:
            if name not in known:
                raise v.ParameterError(f"journals must name magnetic bearings of the model, one of {known}, got "
                                       f"{name!r}")
    dofs = {a[0]: a[1:] for a in amb}
    return tuple(chosen), [d for name in chosen for d in dofs[name]]


def runup(rotor: AssembledRotor, unbalances, *, speed_start=0.0, speed_end=1500.0, alpha=500.0, **kw):
    """Run-up from ``speed_start`` to ``speed_end`` (rad/s) at ``alpha`` (rad/s^2 > 0); see :func:`transient`."""
    v.positive("alpha", alpha)
    return transient(rotor, unbalances, speed_start=speed_start, speed_end=speed_end, alpha=alpha, **kw)
