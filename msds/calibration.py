r"""Calibration of the paper preset's unknowns to the paper's one anchor.

The paper's only dynamic number is the resonance of disc 1 near
:math:`\omega^* = 580` rad/s, which it calls the first-order bending critical
speed.  The layout (node positions), the AMB proportional gain and the
inter-shaft bearing stiffness are unknown.  The procedure, run by
:func:`calibrate`, is:

1. **Search.** Draw ``n_samples`` seeded variants around a start point
   (normal steps of ``spread`` in each parameter's range normalised to
   [0, 1], clipped to the range).  For each, find the forward critical speed
   :math:`\omega_c` for inner-rotor excitation nearest :math:`\omega^*`, the
   share :math:`s_c` of its mode's strain energy stored in the shafts, and the
   largest share :math:`s_{low}` among the lower forward criticals.
2. **Select** the variant with :math:`|\omega_c - \omega^*| < 5\,\%` that
   maximises :math:`s_c - \max(s_{low} - s_c, 0)`: the 580 rad/s mode as
   shaft-dominated as possible, and no lower mode more shaft-dominated.
3. **Refine** the AMB proportional gain alone (Brent's method, inside its
   range) so that :math:`\omega_c = \omega^*`.

No parameter leaves its register range, elements are at least
:data:`msds.presets.paper_rotor.MIN_ELEMENT` long, and the AMB derivative gain
is not a knob (it stays nominal, so the AMB damping stays moderate; larger
gains make the resonance overdamped).  A mode is called "bending" when
:math:`s_c > 0.5`; whether the 580 rad/s mode qualifies is a finding.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _validate as v
from .fe import assemble
from .presets import load_preset
from .presets.paper_rotor import paper_model
from .solvers import campbell, critical_speeds, first_bending_critical

__all__ = ["CALIBRATED", "CALIBRATION_START", "Calibration", "critical_near", "explore", "calibrate"]

#: The parameters the calibration varies (names in the assumptions register).
CALIBRATED = ("z_disc1", "z_intershaft", "z_disc2_from_end", "outer_disc4_offset", "outer_disc3_offset",
              "amb_kp", "intershaft_k")
_LOG = {"intershaft_k"}

#: The start of the search that produced the register's calibrated values (seed 7, 400 samples, spread 0.25).
CALIBRATION_START = {"z_disc1": 0.09, "z_intershaft": 0.13, "z_disc2_from_end": 0.025, "outer_disc4_offset": 0.22,
                     "outer_disc3_offset": 0.26, "amb_kp": 3.3, "intershaft_k": 8e7}


@dataclass(frozen=True)
class Calibration:
    """Result of :func:`calibrate`.

    Attributes
    ----------
    values : dict
        Calibrated value of each parameter.
    start : dict
        Where the search started.
    critical : float
        The forward inner-excitation critical nearest the target at ``values``, rad/s.
    shaft_energy_fraction : float
        Share of that mode's strain energy in the shafts.
    first_bending : float
        The first critical whose mode has more than half its strain energy in the
        shafts (rad/s, nan if none below the grid's end).
    target : float
        rad/s.
    objective : float
        Relative miss of the target after refinement.
    evaluations : int
        Valid variants examined in the search.
    success : bool
        Whether the kp refinement bracketed the target.
    """

    values: dict
    start: dict
    critical: float
    shaft_energy_fraction: float
    first_bending: float
    target: float
    objective: float
    evaluations: int
    success: bool


def critical_near(overrides=None, target=580.0, *, speeds=None, n_modes=12, stiffness_model="contracted"):
    """The forward inner-excitation critical speed nearest ``target`` for a preset variant.

    Returns
    -------
    (float, float, CriticalSpeed or None)
        ``(speed, shaft_energy_fraction, first_bending)``; ``(nan, 0, None)``
        when the variant is invalid or has no forward inner critical below the grid's end.
    """
    speeds = np.linspace(0.0, 1200.0, 61) if speeds is None else speeds
    try:
        rotor = assemble(paper_model(overrides), stiffness_model)
    except v.ParameterError:
        return np.nan, 0.0, None
    crit = critical_speeds(campbell(rotor, speeds, n_modes=n_modes), forward_only=True)
    inner = [c for c in crit if c.excitation == "inner"]
    if not inner:
        return np.nan, 0.0, None
    c = min(inner, key=lambda c: abs(c.speed - target))
    return c.speed, c.shaft_energy_fraction, first_bending_critical(crit)


def _ranges():
    reg = load_preset("paper")["assumptions"]
    return {k: tuple(reg[k]["range"]) for k in CALIBRATED}, {k: reg[k]["value"] for k in CALIBRATED}


def _to_unit(name, x, lo, hi):
    if name in _LOG:
        return (np.log(x) - np.log(lo)) / (np.log(hi) - np.log(lo))
    return (x - lo) / (hi - lo)


def _from_unit(name, u, lo, hi):
    u = float(np.clip(u, 0.0, 1.0))
    if name in _LOG:
        return float(np.exp(np.log(lo) + u * (np.log(hi) - np.log(lo))))
    return float(lo + u * (hi - lo))


def explore(start, *, target=580.0, n_samples=400, seed=7, spread=0.25, speeds=None, stiffness_model="contracted"):
    """Step 1 of :func:`calibrate`: seeded variants around ``start``.

    Returns
    -------
    list of dict
        ``{"values", "critical", "share", "lower_share"}`` for every valid variant
        (the first is ``start`` itself).
    """
    v.positive("n_samples", n_samples)
    ranges, _ = _ranges()
    names = list(CALIBRATED)
    u0 = np.array([_to_unit(n, start[n], *ranges[n]) for n in names])
    rng = np.random.default_rng(seed)
    speeds = np.linspace(0.0, 1200.0, 61) if speeds is None else speeds
    out = []
    for i in range(int(n_samples)):
        u = u0 if i == 0 else np.clip(u0 + rng.normal(0.0, spread, u0.size), 0.0, 1.0)
        p = {n: _from_unit(n, x, *ranges[n]) for n, x in zip(names, u)}
        try:
            rotor = assemble(paper_model(p), stiffness_model)
        except v.ParameterError:
            continue
        crit = [c for c in critical_speeds(campbell(rotor, speeds, n_modes=12), forward_only=True)
                if c.excitation == "inner"]
        if not crit:
            continue
        c = min(crit, key=lambda c: abs(c.speed - target))
        low = max([x.shaft_energy_fraction for x in crit if x.speed < c.speed - 1e-9] + [0.0])
        out.append({"values": p, "critical": c.speed, "share": c.shaft_energy_fraction, "lower_share": low})
    return out


def calibrate(target=580.0, *, start=None, n_samples=400, seed=7, spread=0.25, speeds=None,
              stiffness_model="contracted"):
    """Run the three-step calibration described in the module docstring.

    Parameters
    ----------
    target : float
        rad/s (> 0).
    start : dict, optional
        Centre of the search (default: the register's current values).
    n_samples, seed, spread :
        See :func:`explore`.

    Returns
    -------
    Calibration
    """
    from scipy.optimize import brentq

    v.positive("target", target)
    ranges, current = _ranges()
    start = dict(current if start is None else start)
    cands = explore(start, target=target, n_samples=n_samples, seed=seed, spread=spread, speeds=speeds,
                    stiffness_model=stiffness_model)
    near = [c for c in cands if abs(c["critical"] - target) < 0.05 * target]
    if not near:
        raise v.ParameterError(f"no variant within 5 % of target={target!r} rad/s; widen spread or move start")
    best = max(near, key=lambda c: c["share"] - max(c["lower_share"] - c["share"], 0.0))
    fine = np.linspace(0.0, 1200.0, 241) if speeds is None else speeds
    values = dict(best["values"])

    def miss(kp):
        return critical_near({**values, "amb_kp": kp}, target, speeds=fine, stiffness_model=stiffness_model)[0] - target

    lo, hi = ranges["amb_kp"]
    grid = np.linspace(lo, hi, 12)
    g = np.array([miss(k) for k in grid])
    ok = np.nonzero(np.isfinite(g[:-1]) & np.isfinite(g[1:]) & (np.sign(g[:-1]) != np.sign(g[1:])))[0]
    if ok.size:
        i = ok[np.argmin(np.abs(grid[ok] - values["amb_kp"]))]
        values["amb_kp"] = float(round(brentq(miss, grid[i], grid[i + 1], xtol=1e-5), 4))
    wc, share, fb = critical_near(values, target, speeds=fine, stiffness_model=stiffness_model)
    return Calibration(values=values, start=start, critical=float(wc), shaft_energy_fraction=float(share),
                       first_bending=float(fb.speed) if fb is not None else float("nan"), target=float(target),
                       objective=float(abs(wc - target) / target), evaluations=len(cands), success=bool(ok.size))
