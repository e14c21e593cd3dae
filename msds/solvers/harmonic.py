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

__all__ = ["Unbalance", "unbalance_set", "unbalance_loads", "harmonic_response", "SteadyState", "steady_state", "orbit_window"]


@dataclass(frozen=True)
class Unbalance:
    """An unbalance on a disc: ``mass * eccentricity`` (kg m) at ``phase`` (rad)."""

    disc: str
    mass: float
    eccentricity: float
    phase: float = 0.0

    def __post_init__(self):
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
    return rotor.model.shaft(next(d.shaft for d in rotor.model.discs if d.name == name)).name


def unbalance_loads(rotor, unbalances):
    """Per shaft, in order of first appearance: ``{shaft index: (a_x, a_y)}``, complex load vectors with
    ``a = m e exp(i phi0)`` at each unbalanced disc's x (resp. y) DOF.

    The rotating force of the shaft's unbalances is ``F_x + i F_y = a exp(i phi)(phi_dot^2 - i phi_ddot)``;
    at constant speed the complex amplitude on ``x = Re(X exp(i Omega t))`` is ``Omega^2 (a_x - i a_y)``.
    """
    names = rotor.dofs.shaft_names
    per = {}
    for u in unbalances:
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
    w = np.atleast_1d(np.asarray(speeds, dtype=float))
    v.nonnegative("speeds", w)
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


def orbit_window(speed_ratio, *, max_denominator=20, n_periods_irrational=40):
    """Time window (in inner-rotor revolutions) covering the common period of the two frequencies.

    For ``r_u = p/q`` in lowest terms (q <= ``max_denominator``) the motion
    repeats after ``q`` inner revolutions; otherwise a window of
    ``n_periods_irrational`` revolutions is used.
    """
    from fractions import Fraction

    fr = Fraction(float(speed_ratio)).limit_denominator(max_denominator)
    if abs(float(fr) - speed_ratio) < 1e-9:
        return fr.denominator
    return n_periods_irrational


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
        Z: the largest radial displacement over the window, m.
    """

    speed: float
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    amplitude: np.ndarray


def steady_state(rotor: AssembledRotor, speed, unbalances, *, disc="disc1", factors=None, points_per_rev=64,
                 revolutions=None):
    """Orbit and amplitude Z of ``disc`` at inner speed ``speed`` (rad/s) under ``unbalances``.

    The window spans the common period of the inner and outer unbalance
    frequencies (see :func:`orbit_window`) or ``revolutions`` inner revolutions.
    """
    v.positive("speed", speed)
    v.positive("points_per_rev", points_per_rev)
    i = rotor.disc_index(disc)
    ix, iy = rotor.disc_dofs[i]
    resp = harmonic_response(rotor, [speed], unbalances, factors)
    if revolutions is None:
        revolutions = orbit_window(rotor.speed_ratios[1]) if (len(resp) > 1 and rotor.speed_ratios.size > 1) else 1
    n_t = int(points_per_rev * revolutions) + 1
    t = np.linspace(0.0, 2 * np.pi * revolutions / speed, n_t)
    x = 0.0
    y = 0.0
    for Om, Q in resp.values():
        e = np.exp(1j * Om[0] * t)
        x = x + np.real(Q[..., 0, ix, None] * e)
        y = y + np.real(Q[..., 0, iy, None] * e)
    x = np.asarray(x) + np.zeros_like(t)
    y = np.asarray(y) + np.zeros_like(t)
    return SteadyState(float(speed), t, x, y, np.max(np.hypot(x, y), axis=-1))
