r"""Steady-state unbalance response at constant speed (exact, frequency domain).

Unbalance and sign convention
-----------------------------
Every shaft spins about +z.  An unbalance ``m e`` at phase ``phi`` on a disc
of shaft ``s`` (spin :math:`\Omega_s = r_s\,\omega_L`) produces the rotating force

.. math::

    F_x = m e\,\Omega_s^2 \cos(\Omega_s t + \varphi), \qquad
    F_y = m e\,\Omega_s^2 \sin(\Omega_s t + \varphi),

i.e. complex amplitudes :math:`\hat F_x = m e \Omega_s^2 e^{i\varphi}`,
:math:`\hat F_y = -i\,\hat F_x` on :math:`x = \mathrm{Re}(\hat x e^{i\Omega_s t})`.
Each excitation frequency is solved exactly,

.. math::

    \left[K - \Omega^2 M + i\Omega\,(C + \omega_L G_\Sigma)\right]\hat q = \hat F,

and the responses to the inner-rotor and outer-rotor unbalances are
superposed in time.  The paper's Eq. (3) puts ``sin`` in x and ``cos`` in y,
which is the same force spinning the other way; ``msds`` keeps the spin and
the unbalance in one sense (see the errata page).

All functions take a batch of stiffness factors of shape ``(..., n_sleeves)``
and broadcast the speeds against it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..fe.assembly import AssembledRotor

__all__ = ["Unbalance", "unbalance_set", "unbalance_loads", "harmonic_response", "SteadyState", "steady_state",
           "journal_amplitudes", "orbit_window", "common_period", "excitation_ratios", "orbit_maximum"]


@dataclass(frozen=True)
class Unbalance:
    """An unbalance on a disc: ``mass * eccentricity`` (kg m) at ``phase`` (rad)."""

    disc: str
    mass: float
    eccentricity: float
    phase: float = 0.0

    def __post_init__(self):
        v.text("unbalance disc", self.disc)
        v.nonnegative(f"unbalance mass on {self.disc!r}", self.mass)
        v.nonnegative("eccentricity", self.eccentricity)
        v.finite("phase", self.phase)

    @property
    def moment(self):
        return self.mass * self.eccentricity


def unbalance_set(rotor: AssembledRotor, discs, eccentricity, phases=None):
    """Unbalances with each disc's own mass at eccentricity ``e`` (the paper's ``m_2 e``).

    Parameters
    ----------
    discs : sequence of str
        Disc names, e.g. ``("disc2", "disc3")``.
    eccentricity : float
        m (>= 0).
    phases : sequence of float, optional
        rad; default all 0 (in phase).
    """
    v.nonnegative("eccentricity", eccentricity)
    if isinstance(discs, str):  # one name, not its letters
        discs = (discs,)
    discs = tuple(discs)
    phases = (0.0,) * len(discs) if phases is None else tuple(phases)
    if len(phases) != len(discs):
        raise v.ParameterError(f"phases must have one value per disc ({len(discs)}), got {len(phases)}")
    out = []
    for d, ph in zip(discs, phases):
        i = rotor.disc_index(d)
        out.append(Unbalance(d, float(rotor.disc_mass[i]), float(eccentricity), float(ph)))
    return tuple(out)


def _shaft_of_disc(rotor, name):
    """The shaft a disc sits on; an unknown disc is refused by :meth:`AssembledRotor.disc_index`."""
    return rotor.model.shaft(rotor.model.discs[rotor.disc_index(name)].shaft).name


def unbalance_loads(rotor, unbalances):
    """Per shaft, in order of first appearance: ``{shaft index: (a_x, a_y)}``, complex load vectors with
    ``a = m e exp(i phi0)`` at each unbalanced disc's x (resp. y) DOF.

    The rotating force of the shaft's unbalances is ``F_x + i F_y = a exp(i phi)(phi_dot^2 - i phi_ddot)``;
    at constant speed the complex amplitude on ``x = Re(X exp(i Omega t))`` is ``Omega^2 (a_x - i a_y)``.
    """
    names = rotor.dofs.shaft_names
    if isinstance(unbalances, (str, Unbalance)) or not hasattr(unbalances, "__iter__"):
        raise v.ParameterError(f"unbalances must be a sequence of Unbalance (see unbalance_set), got {unbalances!r}")
    per = {}
    for u in unbalances:
        if not isinstance(u, Unbalance):
            raise v.ParameterError(f"unbalances must hold Unbalance objects (see unbalance_set), got {u!r}")
        s = names.index(_shaft_of_disc(rotor, u.disc))
        ax, ay = per.setdefault(s, (np.zeros(rotor.n_dof, complex), np.zeros(rotor.n_dof, complex)))
        ix, iy = rotor.disc_dofs[rotor.disc_index(u.disc)]
        a = u.moment * np.exp(1j * u.phase)
        ax[ix] += a
        ay[iy] += a
    return per


def harmonic_response(rotor: AssembledRotor, speeds, unbalances, factors=None):
    r"""Complex amplitudes per excitation frequency.

    Parameters
    ----------
    speeds : array_like, shape (n_speeds,)
        Inner-rotor speeds, rad/s (>= 0).
    unbalances : sequence of Unbalance
    factors : array_like (..., n_sleeves), optional

    Returns
    -------
    dict
        ``{shaft index: (Omega, Q)}`` with ``Omega`` the excitation
        frequencies (n_speeds,) and ``Q`` the amplitudes of shape
        ``(..., n_speeds, n_dof)`` (complex, m).
    """
    v.nonnegative("speeds", speeds)
    if np.ndim(speeds) > 1:
        raise v.ParameterError(f"speeds must be one speed or a 1-D array of speeds (rad/s), got shape "
                               f"{np.shape(speeds)}")
    w = np.atleast_1d(np.asarray(speeds, dtype=float))
    K = rotor.stiffness(factors)[..., None, :, :]  # (..., 1, n, n)
    Gs = rotor.gyroscopic(1.0)
    out = {}
    for s, (ax, ay) in unbalance_loads(rotor, unbalances).items():
        f = ax - 1j * ay  # F_x = a Omega^2, F_y = -i a Omega^2 per unit Omega^2
        Om = rotor.speed_ratios[s] * w
        Z = (K - (Om**2)[:, None, None] * rotor.M
             + 1j * Om[:, None, None] * (rotor.C + w[:, None, None] * Gs))
        F = (Om**2)[:, None] * f  # (n_speeds, n)
        Q = np.linalg.solve(Z, np.broadcast_to(F, Z.shape[:-1])[..., None])[..., 0]
        out[s] = (Om, Q)
    return out


def _period(ratios, max_denominator, max_revolutions, n_periods_irrational):
    """``(revolutions, periodic)``: the common period of the ratios, or the fallback window and False."""
    from fractions import Fraction
    from math import gcd, lcm

    rs = sorted({float(r) for r in ratios})
    for r in rs:
        v.positive("speed ratio", r)
    if not rs:
        return 1, True
    fracs = [Fraction(r).limit_denominator(max_denominator) for r in rs]
    if any(abs(float(f) - r) > 1e-9 * r for f, r in zip(fracs, rs)):
        return n_periods_irrational, False
    n = Fraction(lcm(*(f.denominator for f in fracs)), gcd(*(f.numerator for f in fracs)))
    if n > max_revolutions:
        return n_periods_irrational, False
    return (int(n) if n.denominator == 1 else float(n)), True


def common_period(ratios, *, max_denominator=20, max_revolutions=400, n_periods_irrational=40):
    r"""Common period of the excitation frequencies :math:`r_k\,\omega`, in revolutions of the reference speed.

    Each ratio is read as a fraction :math:`p_k/q_k` in lowest terms (:math:`q_k \le` ``max_denominator``,
    to 1e-9 relative); every :math:`r_k N` is an integer for :math:`N = \mathrm{lcm}(q_k)/\gcd(p_k)`, the
    smallest such :math:`N`, so the motion repeats after :math:`2\pi N/\omega`.  Examples: ``{1, 1.2}``
    gives 5 (the paper's outer rotor alone, ``{1.2}``, gives 5/6), ``{2}`` gives 1/2, ``{1, 2}`` gives 1.
    Ratios that are not such fractions, or a period above ``max_revolutions``, give the fallback
    window of ``n_periods_irrational`` revolutions (then the motion is quasi-periodic and the window
    only samples it).  The order of the ratios, and which shaft they belong to, do not matter.

    Parameters
    ----------
    ratios : iterable of float
        Speed ratios of the excited shafts (> 0); an empty set gives 1.

    Returns
    -------
    int or float
        Revolutions of the reference speed: an int when whole, else a float (e.g. 0.5).
    """
    return _period(ratios, max_denominator, max_revolutions, n_periods_irrational)[0]


def orbit_window(speed_ratio, *, max_denominator=20, n_periods_irrational=40):
    """Time window (in inner-rotor revolutions) covering the common period of the frequencies 1 and ``speed_ratio``.

    The two-shaft special case of :func:`common_period` (ratios ``{1, speed_ratio}``): for
    ``r_u = p/q`` in lowest terms (q <= ``max_denominator``) the motion repeats after ``q`` inner
    revolutions; otherwise a window of ``n_periods_irrational`` revolutions is used.
    """
    return common_period((1.0, speed_ratio), max_denominator=max_denominator, max_revolutions=max_denominator,
                         n_periods_irrational=n_periods_irrational)


def excitation_ratios(rotor: AssembledRotor, unbalances):
    """The distinct speed ratios of the shafts that carry an unbalance (sorted), whatever their order or names."""
    return tuple(sorted({float(rotor.speed_ratios[s]) for s in unbalance_loads(rotor, unbalances)}))


@dataclass(frozen=True)
class SteadyState:
    """Steady-state orbit of one disc.

    Attributes
    ----------
    speed : float
        Inner-rotor speed, rad/s.
    t : ndarray (n_t,)
        Time over the window, s.
    x, y : ndarray (..., n_t)
        Disc displacement, m.
    amplitude : ndarray (...)
        Z: the largest radial displacement over the window, m (the orbit's exact maximum, see
        :func:`orbit_maximum`, not the largest of the samples ``x, y``).
    disc : str
        The output disc (or, for ``steady_state(..., journal=...)``, the AMB whose journal this is).
    revolutions : float
        The window, in revolutions of the reference speed.
    """

    speed: float
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    amplitude: np.ndarray
    disc: str = ""
    revolutions: float = 1.0


def _harmonics(X, Y, Om, t):
    """x, y and their first two time derivatives at times ``t`` for ``x = Re(sum_k X_k exp(i Om_k t))``.

    ``X, Y`` (..., n_freq) complex; ``t`` broadcasts against the leading axes with a trailing time axis.
    """
    e = np.exp(1j * Om * t[..., None])  # (..., n_t, n_freq)
    out = []
    for A in (X, Y):
        a = A[..., None, :] * e
        out.append((np.real(a.sum(-1)), np.real((1j * Om * a).sum(-1)), np.real((-(Om**2) * a).sum(-1))))
    return out


def orbit_maximum(X, Y, frequencies, window, *, periodic=True, samples_per_period=16, max_iterations=60):
    r"""Exact largest radius of the orbit :math:`x = \mathrm{Re}\sum_k X_k e^{i\Omega_k t}`, :math:`y` alike,
    over :math:`t \in [0, T]`.

    :math:`r^2(t)` is a trigonometric polynomial whose highest frequency is :math:`2\max_k\Omega_k`.  It is
    sampled with ``samples_per_period`` points per period of that frequency (so every local maximum is
    isolated in one sampling interval), and each interval where :math:`\tfrac12 (r^2)' = x x' + y y'` falls
    through zero is refined by a safeguarded Newton iteration (bisection whenever a Newton step leaves the
    bracket), to the last bit.  The result is the largest of the refined maxima and the samples (the
    samples include both ends of the window, which is all a non-periodic window needs).

    Parameters
    ----------
    X, Y : array_like, complex (..., n_freq)
        Complex amplitudes of x and y at each frequency (leading axes: a batch), m.
    frequencies : array_like (n_freq,)
        Angular frequencies :math:`\Omega_k`, rad/s (>= 0).
    window : float
        :math:`T`, s (> 0).
    periodic : bool
        Informational: whether ``window`` is a common period (the search is the same either way).

    Returns
    -------
    ndarray (...)
        The largest radius, m.
    """
    X, Y = np.asarray(X, complex), np.asarray(Y, complex)
    Om = np.asarray(frequencies, dtype=float)
    v.nonnegative("frequencies", Om)
    v.positive("window", window)
    if X.shape[-1:] != Om.shape or Y.shape != X.shape:
        raise v.ParameterError(f"X and Y must have shape (..., {Om.size}), got {X.shape} and {Y.shape}")
    batch = X.shape[:-1]
    if Om.size == 0:
        return np.zeros(batch)
    X, Y = X.reshape(-1, Om.size), Y.reshape(-1, Om.size)  # (B, n_freq): one flat batch axis
    w_top = 2.0 * Om.max()
    n_s = max(8, int(np.ceil(window * w_top / (2 * np.pi) * samples_per_period)))
    ts = np.linspace(0.0, window, n_s + 1)
    (x, x1, _), (y, y1, _) = _harmonics(X, Y, Om, ts)
    r2 = x * x + y * y  # (B, n_s + 1)
    best = r2.max(axis=-1)
    f = x * x1 + y * y1  # (r^2)'/2
    # Interior maxima: f goes from + to - over a sampling interval (flattened over the batch).
    bi, ji = np.nonzero((f[:, :-1] > 0) & (f[:, 1:] <= 0))
    if bi.size:
        lo, hi = ts[ji], ts[ji + 1]
        Xc, Yc = X[bi], Y[bi]  # (n_c, n_freq)
        t = 0.5 * (lo + hi)
        active = np.ones(t.shape, bool)  # each candidate stops on its own, so a result never depends on its batch
        for _ in range(int(max_iterations)):
            (x, x1, x2), (y, y1, y2) = (tuple(a[:, 0] for a in c) for c in _harmonics(Xc, Yc, Om, t[:, None]))
            fc = x * x1 + y * y1
            fp = x1 * x1 + x * x2 + y1 * y1 + y * y2
            up = fc > 0
            lo, hi = np.where(up, t, lo), np.where(up, hi, t)
            step = np.divide(fc, fp, out=np.zeros_like(fc), where=fp < 0)  # Newton only where r^2 is concave
            tn = t - step
            tn = np.where((fp < 0) & (tn > lo) & (tn < hi), tn, 0.5 * (lo + hi))
            moved = np.abs(tn - t) > 4 * np.finfo(float).eps * window
            t = np.where(active, tn, t)
            active &= moved
            if not active.any():
                break
        (x, _, _), (y, _, _) = _harmonics(Xc, Yc, Om, t[:, None])
        np.maximum.at(best, bi, (x * x + y * y)[:, 0])
    best = best.reshape(batch)
    return np.sqrt(best)


def _first_disc(rotor):
    if not rotor.disc_names:
        raise v.ParameterError("disc: the model has no discs, so there is no output disc")
    return rotor.disc_names[0]


def _window(rotor, resp, revolutions):
    """The orbit's window in reference revolutions and whether it is an exact period (see :func:`steady_state`)."""
    if revolutions is None:
        return _period((rotor.speed_ratios[s] for s in resp), 20, 400, 40)
    v.positive("revolutions", revolutions)
    return revolutions, False


def _amb_journals(rotor):
    """``(name, x DOF, y DOF)`` of every AMB's journal (the shaft node the AMB acts on), in model order."""
    from ..parameters import MagneticBearing

    return [(b.name, rotor.dofs.dof(b.shaft, b.node, "x"), rotor.dofs.dof(b.shaft, b.node, "y"))
            for b in rotor.model.bearings if isinstance(b, MagneticBearing)]


def journal_amplitudes(rotor: AssembledRotor, speed, unbalances, *, factors=None, revolutions=None):
    """Largest orbit radius of every AMB's journal at reference speed ``speed`` (rad/s), m.

    The journal is the shaft node an AMB acts on; its orbit, not a disc's, is what the AMB's air gap limits.
    Same window and exact maximum (:func:`orbit_maximum`) as :func:`steady_state`.

    Returns
    -------
    dict
        AMB name -> amplitude (m), of the batch shape of ``factors`` (a float without).
    """
    v.positive("speed", speed)
    v.single("speed", speed, "rad/s")
    resp = harmonic_response(rotor, [speed], unbalances, factors)
    revolutions, periodic = _window(rotor, resp, revolutions)
    journals = _amb_journals(rotor)
    sx, sy = [j[1] for j in journals], [j[2] for j in journals]
    if resp:  # every journal in one call: a leading axis like the samples'
        Om = np.array([o[0] for o, _ in resp.values()])
        X = np.stack([Q[..., 0, sx] for _, Q in resp.values()], axis=-1)
        Y = np.stack([Q[..., 0, sy] for _, Q in resp.values()], axis=-1)
        amp = orbit_maximum(X, Y, Om, 2 * np.pi * revolutions / speed, periodic=periodic)
    else:
        amp = np.zeros(np.shape(rotor.stiffness(factors))[:-2] + (len(journals),))
    return {j[0]: (float(a) if np.ndim(a) == 0 else a) for j, a in zip(journals, np.moveaxis(amp, -1, 0))}


def steady_state(rotor: AssembledRotor, speed, unbalances, *, disc=None, factors=None, points_per_rev=64,
                 revolutions=None, journal=None):
    """Orbit and amplitude Z of ``disc`` (or of an AMB's ``journal``) at reference speed ``speed`` (rad/s) under
    ``unbalances``.

    Parameters
    ----------
    rotor : AssembledRotor
    speed : float
        Reference (inner-rotor) speed, rad/s (> 0).
    unbalances : sequence of Unbalance
    disc : str, optional
        The output disc (default: the model's first disc).
    factors : array_like (..., n_sleeves), optional
        Sleeve stiffness factors (a batch).
    points_per_rev : int
        Orbit samples per revolution of the reference speed (the amplitude does not depend on it).
    revolutions : float, optional
        Window in reference revolutions; default the common period of the excited shafts' frequencies
        (:func:`common_period` of :func:`excitation_ratios`), e.g. 5 for the paper's ``{1, 1.2}``.
    journal : str, optional
        An AMB's name: the orbit of its journal (the shaft node the AMB acts on, whose radius its air gap limits)
        instead of a disc's; ``SteadyState.disc`` then holds the AMB's name.  Not together with ``disc``.

    Returns
    -------
    SteadyState
        ``amplitude`` is the exact maximum radius of the orbit over the window (:func:`orbit_maximum`).
    """
    v.positive("speed", speed)
    v.single("speed", speed, "rad/s", "use harmonic_response for many speeds")
    v.integer("points_per_rev", points_per_rev, 2, 10_000)
    if journal is not None:
        if disc is not None:
            raise v.ParameterError(f"give disc or journal, not both (disc={disc!r}, journal={journal!r})")
        found = {name: (ix, iy) for name, ix, iy in _amb_journals(rotor)}
        if journal not in found:
            raise v.ParameterError(f"journal must be the name of one of the model's AMBs {sorted(found)}, got "
                                   f"{journal!r}")
        disc, (ix, iy) = journal, found[journal]
    else:
        disc = _first_disc(rotor) if disc is None else disc
        ix, iy = rotor.disc_dofs[rotor.disc_index(disc)]
    resp = harmonic_response(rotor, [speed], unbalances, factors)
    revolutions, periodic = _window(rotor, resp, revolutions)
    n_t = max(int(round(points_per_rev * revolutions)), 2) + 1
    T = 2 * np.pi * revolutions / speed
    t = np.linspace(0.0, T, n_t)
    batch = np.shape(rotor.stiffness(factors))[:-2]
    if resp:
        Om = np.array([o[0] for o, _ in resp.values()])
        X = np.stack([Q[..., 0, ix] for _, Q in resp.values()], axis=-1)
        Y = np.stack([Q[..., 0, iy] for _, Q in resp.values()], axis=-1)
        (x, _, _), (y, _, _) = _harmonics(X, Y, Om, t)
        amp = orbit_maximum(X, Y, Om, T, periodic=periodic)
    else:
        x = y = np.zeros(batch + t.shape)
        amp = np.zeros(batch)
    return SteadyState(float(speed), t, x, y, amp, disc, float(revolutions))
