r"""Which mode is behind a resonance: modal contributions to a steady unbalance response.

At inner speed :math:`\omega_L` each shaft's unbalance drives the rotor at its own frequency
:math:`\Omega_s = r_s\omega_L`.  With the first-order form :math:`\dot z = A z + b\,e^{i\Omega t}`,
:math:`z = [q, \dot q]`, and the eigen-decomposition :math:`A = V \Lambda V^{-1}`, the steady
amplitude is the sum of modal terms

.. math::

    \hat z = \sum_k v_k \frac{(V^{-1} b)_k}{i\Omega - \lambda_k},

so the complex contribution of mode ``k`` to a disc's forward whirl amplitude
:math:`(\hat x + i\hat y)/2` is known exactly, and the terms add up to the harmonic response.
:func:`contributions` returns them for every mode and every excitation; :func:`mode_behind`
names the mode (and the shaft whose unbalance drives it) that contributes most at a speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .. import _validate as v
from ..fe.assembly import AssembledRotor
from .harmonic import unbalance_loads
from .modes import modes, state_matrix

__all__ = ["ModeContribution", "contributions", "mode_behind"]


@dataclass(frozen=True)
class ModeContribution:
    """The mode that contributes most to a disc's steady response at one speed.

    Attributes
    ----------
    speed : float
        Inner speed, rad/s.
    excitation : str
        Name of the shaft whose unbalance drives the contribution.
    excitation_frequency : float
        :math:`r_s\\omega_L`, rad/s.
    frequency : float
        The mode's damped natural frequency, rad/s.
    damping_ratio : float
    whirl : str
        "forward" or "backward".
    shaft_energy_fraction : float
        Share of the mode's strain energy in the shafts' bending (the rest in the bearings).
    sleeve_energy_fraction : float
        Share of the mode's strain energy in the fitted sleeve spans (part of the shafts' share).
    share : float
        The mode's contribution to the disc's forward amplitude over the total amplitude
        of that excitation (can exceed 1 where modes partly cancel).
    shape : ndarray (n_nodes, 2), complex
        The mode's translations (x, y) at every node, unit largest.
    node_z : ndarray (n_nodes,)
        Axial position of every node, m.
    """

    speed: float
    excitation: str
    excitation_frequency: float
    frequency: float
    damping_ratio: float
    whirl: str
    shaft_energy_fraction: float
    sleeve_energy_fraction: float
    share: float
    shape: np.ndarray
    node_z: np.ndarray

    def to_dict(self):
        d = {k: getattr(self, k) for k in ("speed", "excitation", "excitation_frequency", "frequency",
                                           "damping_ratio", "whirl", "shaft_energy_fraction",
                                           "sleeve_energy_fraction", "share")}
        return {k: (float(x) if not isinstance(x, str) else x) for k, x in d.items()}


def contributions(rotor: AssembledRotor, speed, unbalances, *, disc=None, factors=None):
    """Modal contributions to ``disc``'s forward whirl amplitude at inner speed ``speed``.

    Returns
    -------
    (eigenvalues, terms)
        ``eigenvalues`` (2n,) of the state matrix at ``speed`` and ``terms``, a dict
        ``{shaft index: (Omega, c)}`` with ``c`` (2n,) the complex contribution of each mode
        to :math:`(\\hat x + i\\hat y)/2` at the disc (m); ``c.sum()`` is the harmonic response's value.
    """
    v.positive("speed", speed)
    disc = rotor.disc_names[0] if disc is None else disc
    ix, iy = rotor.disc_dofs[rotor.disc_index(disc)]
    n = rotor.n_dof
    A = state_matrix(rotor, speed, factors)
    lam, V = sla.eig(A)
    Minv = np.linalg.inv(rotor.M)
    Vinv = np.linalg.inv(V)
    out = {}
    for s, (ax, ay) in unbalance_loads(rotor, unbalances).items():
        Om = float(rotor.speed_ratios[s] * speed)
        b = np.concatenate([np.zeros(n), Minv @ ((ax - 1j * ay) * Om**2)])
        coef = (Vinv @ b) / (1j * Om - lam)
        out[s] = (Om, 0.5 * (V[ix] + 1j * V[iy]) * coef)
    return lam, out


def mode_behind(rotor: AssembledRotor, speed, unbalances, *, disc=None, factors=None):
    """The mode and excitation that contribute most to ``disc``'s steady response at ``speed``.

    Returns
    -------
    ModeContribution
    """
    lam, terms = contributions(rotor, speed, unbalances, disc=disc, factors=factors)
    best = None
    for s, (Om, c) in terms.items():
        k = int(np.argmax(np.abs(c)))
        size = abs(c[k])
        if best is None or size > best[0]:
            best = (size, s, Om, k, abs(c[k]) / max(abs(c.sum()), 1e-300))
    _, s, Om, k, share = best
    wd = abs(lam[k].imag)
    m = modes(rotor, speed, factors=factors)
    j = int(np.argmin(np.abs(m.natural_frequencies - wd)))
    phi = m.shapes[:, j]
    K = rotor.stiffness(factors)
    u_all = np.real(phi.conj() @ (K - rotor.K_bearings) @ phi) + np.real(phi.conj() @ rotor.K_bearings @ phi)
    f = np.ones(len(rotor.sleeve_names)) if factors is None else np.asarray(factors, float)
    K_sl = np.einsum("j,jab->ab", f, rotor.K_sleeves) if rotor.K_sleeves.size else np.zeros_like(K)
    u_sl = np.real(phi.conj() @ K_sl @ phi)
    shape = np.stack([phi[0::4], phi[1::4]], axis=1)
    return ModeContribution(float(speed), rotor.dofs.shaft_names[s], Om, float(m.natural_frequencies[j]),
                            float(m.damping_ratios[j]), m.whirl[j], float(m.shaft_energy_fraction[j]),
                            float(u_sl / u_all) if u_all > 0 else 0.0, float(share), shape, rotor.node_z)
