r"""Damped complex modes of an assembled rotor at a given speed.

The first-order form of :math:`M\ddot q + (C + \omega_L G_\Sigma)\dot q + K q = 0`
with :math:`G_\Sigma = \sum_s r_s G_s` is solved for eigenvalues
:math:`\lambda = -\zeta\omega_n \pm i\omega_d`.  Each mode with
:math:`\omega_d > 0` is reported once, in ascending :math:`\omega_d`.

Whirl direction
    With :math:`x = \mathrm{Re}(X e^{i\omega t})`, :math:`y = \mathrm{Re}(Y e^{i\omega t})`,
    the forward (counter-clockwise, with the +z spin) part of a node's orbit
    has radius :math:`|X + iY|/2` and the backward part :math:`|X - iY|/2`.
    ``forward_fraction`` sums their squares over all nodes; a mode is
    ``"forward"`` above 0.5, ``"backward"`` below.

Mode type
    ``shaft_energy_fraction`` is the share of the mode's strain energy
    :math:`\tfrac12\phi^H K \phi` stored in the shafts' bending (the rest is in
    the bearings).  ``mode_type`` is ``"bending"`` when the share exceeds
    ``bending_threshold`` (0.5), else ``"rigid"`` (bearing-dominated).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .. import _validate as v
from ..fe.assembly import AssembledRotor

__all__ = ["Modes", "modes", "state_matrix"]


@dataclass(frozen=True)
class Modes:
    """Modes at one speed (arrays over modes, ascending damped frequency).

    Attributes
    ----------
    speed : float
        Inner-rotor speed, rad/s.
    eigenvalues : ndarray, complex
        :math:`\\lambda`, 1/s.
    natural_frequencies : ndarray
        Damped natural frequencies :math:`\\omega_d = \\mathrm{Im}\\,\\lambda`, rad/s.
    damping_ratios : ndarray
        :math:`\\zeta = -\\mathrm{Re}\\,\\lambda / |\\lambda|`.
    forward_fraction : ndarray
        Share of forward whirl (0..1).
    whirl : tuple of str
        "forward" or "backward".
    shaft_energy_fraction : ndarray
        Share of strain energy in the shafts' bending (0..1).
    mode_type : tuple of str
        "bending" or "rigid".
    shapes : ndarray (n_dof, n_modes), complex
        Displacement part of the eigenvectors, each scaled to unit largest translation.
    """

    speed: float
    eigenvalues: np.ndarray
    natural_frequencies: np.ndarray
    damping_ratios: np.ndarray
    forward_fraction: np.ndarray
    whirl: tuple
    shaft_energy_fraction: np.ndarray
    mode_type: tuple
    shapes: np.ndarray

    def to_dict(self):
        return {
            "speed": float(self.speed),
            "natural_frequencies": self.natural_frequencies.tolist(),
            "damping_ratios": self.damping_ratios.tolist(),
            "whirl": list(self.whirl),
            "mode_type": list(self.mode_type),
            "shaft_energy_fraction": self.shaft_energy_fraction.tolist(),
        }


def state_matrix(rotor: AssembledRotor, speed, factors=None):
    """First-order system matrix ``A`` (2n x 2n) with ``z = [q, q_dot]``, ``z_dot = A z``."""
    K = rotor.stiffness(factors)
    D = rotor.C + rotor.gyroscopic(speed)
    n = rotor.n_dof
    Minv = np.linalg.inv(rotor.M)
    return np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ D]])


def _circularise(lam, phi, rtol=1e-7):
    """Within each degenerate pair (isotropic rotor at rest) choose the pure forward and backward
    combinations, so that the whirl labels are well defined rather than arbitrary."""
    n = phi.shape[0]
    idx = np.arange(n // 4)
    u = np.zeros((n // 4, n), complex)  # row k: X_k + i Y_k = u_k . phi
    u[idx, 4 * idx] = 1.0
    u[idx, 4 * idx + 1] = 1j
    A = np.conj(u).T @ u  # phi^H A phi = sum_k |X_k + i Y_k|^2
    i = 0
    phi = phi.copy()
    while i < len(lam) - 1:
        if abs(lam[i + 1] - lam[i]) <= rtol * abs(lam[i]):
            V = phi[:, i:i + 2]
            F = V.conj().T @ A @ V
            S = V.conj().T @ V
            w, c = sla.eigh(F, S)  # ascending: backward first, then forward
            phi[:, i:i + 2] = V @ c
            i += 2
        else:
            i += 1
    return phi


def _whirl(rotor, phi):
    X = phi[0::4]
    Y = phi[1::4]
    f = np.sum(np.abs(X + 1j * Y) ** 2, axis=0)
    b = np.sum(np.abs(X - 1j * Y) ** 2, axis=0)
    return f / (f + b)


def modes(rotor: AssembledRotor, speed=0.0, *, n_modes=None, factors=None, bending_threshold=0.5,
          min_frequency=1e-6):
    """Damped modes of ``rotor`` at inner-rotor speed ``speed`` (rad/s).

    Parameters
    ----------
    rotor : AssembledRotor
    speed : float
        Inner-rotor speed, rad/s (>= 0).
    n_modes : int, optional
        Keep the lowest ``n_modes`` (default: all oscillatory modes).
    factors : array_like (n_sleeves,), optional
        Sleeve stiffness factors (see :meth:`AssembledRotor.stiffness`).
    bending_threshold : float
        Shaft strain-energy share above which a mode is called "bending".
    min_frequency : float
        Modes with damped frequency below this (rad/s) are dropped (rigid or overdamped).

    Returns
    -------
    Modes
    """
    v.nonnegative("speed", speed)
    v.in_range("bending_threshold", bending_threshold, 0.0, 1.0)
    n = rotor.n_dof
    lam, vec = sla.eig(state_matrix(rotor, speed, factors))
    keep = lam.imag > min_frequency
    lam, vec = lam[keep], vec[:n, keep]
    order = np.argsort(lam.imag)
    lam, phi = lam[order], vec[:, order]
    phi = _circularise(lam, phi)
    if n_modes is not None:
        lam, phi = lam[:n_modes], phi[:, :n_modes]
    # Scale each shape to unit largest translation with real phase there.
    trans = np.zeros(n, bool)
    trans[0::4] = trans[1::4] = True
    idx = np.argmax(np.abs(phi * trans[:, None]), axis=0)
    phi = phi / phi[idx, np.arange(phi.shape[1])]
    Ksh = rotor.stiffness(factors) - rotor.K_bearings
    u_sh = np.real(np.einsum("im,ij,jm->m", phi.conj(), Ksh, phi))
    u_b = np.real(np.einsum("im,ij,jm->m", phi.conj(), rotor.K_bearings, phi))
    share = u_sh / (u_sh + u_b)
    ff = _whirl(rotor, phi)
    return Modes(
        speed=float(speed),
        eigenvalues=lam,
        natural_frequencies=lam.imag.copy(),
        damping_ratios=-lam.real / np.abs(lam),
        forward_fraction=ff,
        whirl=tuple("forward" if f > 0.5 else "backward" for f in ff),
        shaft_energy_fraction=share,
        mode_type=tuple("bending" if s > bending_threshold else "rigid" for s in share),
        shapes=phi,
    )
