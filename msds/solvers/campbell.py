r"""Campbell diagram with mode tracking, and critical speeds.

Modes are computed on a grid of inner-rotor speeds and followed from one
speed to the next by the modal assurance criterion (MAC) with an optimal
assignment, so a branch keeps its identity where frequencies cross.  A
critical speed is a speed where a branch meets an excitation line
:math:`\omega = r\,\omega_L` (``r = 1`` for inner-rotor unbalance, ``r = r_u``
for the outer rotor); it is located by linear interpolation between the
grid speeds that bracket the sign change, so its accuracy is set by the grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from .. import _validate as v
from ..fe.assembly import AssembledRotor
from .modes import modes

__all__ = ["Campbell", "CriticalSpeed", "campbell", "critical_speeds", "first_bending_critical"]


@dataclass(frozen=True)
class Campbell:
    """Tracked modes over speed.

    Attributes
    ----------
    speeds : ndarray (n_speeds,)
        Inner-rotor speeds, rad/s.
    frequencies : ndarray (n_speeds, n_modes)
        Damped natural frequency of each tracked branch, rad/s.
    damping_ratios, forward_fraction, shaft_energy_fraction : ndarray (n_speeds, n_modes)
    whirl, mode_type : ndarray of str (n_speeds, n_modes)
    speed_ratio : float
        The outer/inner speed ratio of the rotor.
    """

    speeds: np.ndarray
    frequencies: np.ndarray
    damping_ratios: np.ndarray
    forward_fraction: np.ndarray
    shaft_energy_fraction: np.ndarray
    whirl: np.ndarray
    mode_type: np.ndarray
    speed_ratio: float


@dataclass(frozen=True)
class CriticalSpeed:
    """A crossing of a tracked branch with an excitation line."""

    speed: float  #: inner-rotor speed, rad/s
    frequency: float  #: natural frequency there, rad/s
    excitation: str  #: "inner" or "outer"
    branch: int
    whirl: str
    mode_type: str
    shaft_energy_fraction: float

    def to_dict(self):
        return {k: (float(x) if isinstance(x, (float, np.floating)) else x) for k, x in self.__dict__.items()}


def _mac(a, b):
    num = np.abs(a.conj().T @ b) ** 2
    return num / np.outer(np.sum(np.abs(a) ** 2, 0), np.sum(np.abs(b) ** 2, 0))


def campbell(rotor: AssembledRotor, speeds, *, n_modes=8, factors=None, bending_threshold=0.5) -> Campbell:
    """Track the lowest ``n_modes`` modes over ``speeds`` (rad/s, increasing); see :func:`msds.solvers.modes`."""
    speeds = np.asarray(speeds, dtype=float)
    if speeds.ndim != 1 or speeds.size < 2 or np.any(np.diff(speeds) <= 0):
        raise v.ParameterError("speeds must be an increasing 1-D array of at least 2 speeds")
    v.nonnegative("speeds", speeds)
    # Compute a few extra modes so that branches entering from above can be matched.
    extra = n_modes + 4
    fields = ("natural_frequencies", "damping_ratios", "forward_fraction", "shaft_energy_fraction")
    out = {f: np.zeros((speeds.size, n_modes)) for f in fields}
    whirl = np.empty((speeds.size, n_modes), dtype=object)
    mtype = np.empty((speeds.size, n_modes), dtype=object)
    prev = None
    for i, w in enumerate(speeds):
        m = modes(rotor, w, n_modes=extra, factors=factors, bending_threshold=bending_threshold)
        if prev is None:
            sel = np.arange(n_modes)
        else:
            # Match by mode shape, with a mild penalty on frequency jumps.
            cost = -_mac(prev, m.shapes) + 0.1 * np.abs(np.log(m.natural_frequencies[None, :] /
                                                                out["natural_frequencies"][i - 1][:, None]))
            _, sel = linear_sum_assignment(cost)
        for f in fields:
            out[f][i] = getattr(m, f)[sel]
        whirl[i] = [m.whirl[j] for j in sel]
        mtype[i] = [m.mode_type[j] for j in sel]
        prev = m.shapes[:, sel]
    ratio = float(rotor.speed_ratios[1]) if rotor.speed_ratios.size > 1 else 1.0
    return Campbell(speeds, out["natural_frequencies"], out["damping_ratios"], out["forward_fraction"],
                    out["shaft_energy_fraction"], whirl, mtype, ratio)


def critical_speeds(cmp: Campbell, *, excitations=None, forward_only=False):
    """Crossings of every branch with the excitation lines.

    Parameters
    ----------
    cmp : Campbell
    excitations : dict, optional
        ``{label: ratio}``; default ``{"inner": 1, "outer": speed_ratio}``.
    forward_only : bool
        Keep only forward-whirl crossings (the ones unbalance excites in an
        isotropic rotor).

    Returns
    -------
    list of CriticalSpeed, sorted by speed
    """
    if excitations is None:
        excitations = {"inner": 1.0}
        if cmp.speed_ratio != 1.0:
            excitations["outer"] = cmp.speed_ratio
    out = []
    for label, r in excitations.items():
        g = cmp.frequencies - r * cmp.speeds[:, None]
        for j in range(g.shape[1]):
            s = np.sign(g[:, j])
            for i in np.nonzero(s[:-1] * s[1:] < 0)[0]:
                t = g[i, j] / (g[i, j] - g[i + 1, j])
                w = cmp.speeds[i] + t * (cmp.speeds[i + 1] - cmp.speeds[i])
                k = i if t < 0.5 else i + 1
                cs = CriticalSpeed(float(w), float(r * w), label, j, cmp.whirl[k, j], cmp.mode_type[k, j],
                                   float(cmp.shaft_energy_fraction[k, j]))
                if not forward_only or cs.whirl == "forward":
                    out.append(cs)
    return sorted(out, key=lambda c: c.speed)


def first_bending_critical(criticals, excitation="inner"):
    """Lowest forward-whirl critical speed of a bending mode excited by ``excitation`` (or None)."""
    for c in criticals:
        if c.excitation == excitation and c.whirl == "forward" and c.mode_type == "bending":
            return c
    return None
