r"""Stability and damping: the lowest logarithmic decrement over AMB gains and speed, cross-coupling margins,
and the critical speeds against the speed ratio.

Logarithmic decrement
    A mode with eigenvalue :math:`\lambda = -\zeta\omega_n + i\omega_d` decays per period by

    .. math::

        \delta = \frac{2\pi\zeta}{\sqrt{1-\zeta^2}} = -2\pi\frac{\mathrm{Re}\,\lambda}{|\mathrm{Im}\,\lambda|},

    negative for an unstable mode.  :func:`lowest_log_decrement` takes the smallest over the
    ``n_modes`` lowest tracked modes (:func:`msds.solvers.campbell.campbell`, all speeds in one
    batched solve); overdamped and rigid-body modes are left out.

AMB gains
    Under ideal PD control each AMB is :math:`k_{eq} = k_i k_a k_{sens} k_p - k_s`,
    :math:`c_{eq} = k_i k_a k_{sens} k_d` (:meth:`msds.parameters.MagneticBearing.from_physics`; :math:`k_a`
    amplifier, :math:`k_{sens}` sensor gain, :math:`k_s` the negative stiffness).
    :func:`with_amb_gains` changes ``kp`` and ``kd`` of every AMB of an assembled rotor without
    re-assembling (both enter the matrices linearly); a ``kp`` at or below the negative-stiffness
    limit :math:`k_p = k_s/(k_i k_a k_{sens})` is refused, as the model refuses it.

Cross-coupling margin
    A destabilising cross-coupled stiffness :math:`q` (force :math:`F_x = -q y`,
    :math:`F_y = q x`, the tangential force of seals, rubs or rotating damping that pushes a
    forward whirl along) at chosen nodes; :func:`cross_coupling_threshold` finds the :math:`q` at
    which the lowest logarithmic decrement reaches zero.  For a Jeffcott rotor (mass :math:`m`,
    stiffness :math:`k`, damping :math:`c`) the threshold is :math:`q = c\sqrt{k/m}` exactly, and a
    rotating (internal) damping :math:`c_i` gives :math:`q = c_i\Omega`: instability above
    :math:`\Omega = \omega_n(1 + c_e/c_i)` (tests check both).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .. import _validate as v
from ..fe.assembly import AssembledRotor
from ..parameters import MagneticBearing
from .campbell import campbell, critical_speeds

__all__ = ["log_decrement", "lowest_log_decrement", "with_amb_gains", "amb_kp_limit", "with_cross_coupling",
           "cross_coupling_threshold", "StabilityMap", "stability_map", "CriticalSpeedMap", "critical_speed_map"]


def log_decrement(damping_ratio):
    r"""Logarithmic decrement :math:`2\pi\zeta/\sqrt{1-\zeta^2}` (``inf`` for :math:`\zeta \ge 1`)."""
    z = np.asarray(damping_ratio, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(z < 1, 2 * np.pi * z / np.sqrt(np.clip(1 - z * z, 0.0, None)), np.inf)


def lowest_log_decrement(rotor: AssembledRotor, speeds, *, n_modes=12, factors=None):
    """The smallest logarithmic decrement over the ``n_modes`` lowest modes at each reference speed.

    Parameters
    ----------
    rotor : AssembledRotor
    speeds : array_like (S,)
        Inner (reference) speeds, rad/s, increasing.
    n_modes : int
        Tracked modes considered.
    factors : array_like (n_sleeves,), optional

    Returns
    -------
    (ndarray (S,), ndarray (S,), ndarray (S,) of str)
        The lowest logarithmic decrement (-), the damped frequency of that mode (rad/s) and its whirl.
    """
    c = campbell(rotor, speeds, n_modes=n_modes, factors=factors)
    ld = np.where(c.mode_type == "rigid-body", np.inf, log_decrement(c.damping_ratios))
    j = np.argmin(ld, axis=1)
    rows = np.arange(ld.shape[0])
    return ld[rows, j], c.frequencies[rows, j], c.whirl[rows, j]


def _ambs(rotor):
    out = [b for b in rotor.model.bearings if isinstance(b, MagneticBearing)]
    if not out:
        raise v.ParameterError("the rotor has no magnetic bearing")
    for b in out:
        if not b.physics:
            raise v.ParameterError(f"AMB {b.name!r} was given as k_eq, c_eq, not from its physics: it has no gains")
    return out


def amb_kp_limit(rotor: AssembledRotor):
    """The smallest ``kp`` (-) that overcomes the negative stiffness of every AMB: max of ``k_s / (k_i k_a k_sens)``."""
    lim = []
    for b in _ambs(rotor):
        p = dict(b.physics)
        lim.append(p["k_s"] / (p["k_i"] * p["amplifier_gain"] * p["sensor_gain"]))
    return float(max(lim))


def with_amb_gains(rotor: AssembledRotor, kp=None, kd=None):
    """The same rotor with every AMB's PD gains set to ``kp`` (-) and ``kd`` (s); ``None`` keeps a gain.

    Only the AMBs' ``k_eq`` and ``c_eq`` change (linearly in the gains), so nothing is re-assembled.
    Refuses (ParameterError) a ``kp`` at or below the negative-stiffness limit (:func:`amb_kp_limit`).
    """
    K, Kb, C = rotor.K_base.copy(), rotor.K_bearings.copy(), rotor.C.copy()
    new = {}
    for b in _ambs(rotor):
        p = dict(b.physics)
        args = {k: p[k] for k in ("air_gap", "pole_area", "turns", "bias_current", "sensor_gain", "amplifier_gain",
                                  "kp", "kd", "pole_half_angle")}
        if kp is not None:
            args["kp"] = float(kp)
        if kd is not None:
            args["kd"] = float(kd)
        nb = MagneticBearing.from_physics(b.name, b.shaft, b.node, **args)
        new[b.name] = nb
        for comp in (0, 1):
            i = rotor.dofs.dof(b.shaft, b.node, comp)
            for A in (K, Kb):
                A[i, i] += nb.k_eq - b.k_eq
            C[i, i] += nb.c_eq - b.c_eq
    model = replace(rotor.model, bearings=tuple(new.get(b.name, b) for b in rotor.model.bearings))
    return replace(rotor, K_base=K, K_bearings=Kb, C=C, model=model)


def with_cross_coupling(rotor: AssembledRotor, q, nodes):
    r"""The rotor with a cross-coupled stiffness ``q`` (N/m) at each ``(shaft, node)`` of ``nodes``.

    Adds :math:`K_{xy} = q`, :math:`K_{yx} = -q` (force :math:`F_x = -q y`, :math:`F_y = q x`), which
    drives forward whirl for :math:`q > 0`; the rotor stays isotropic.
    """
    v.finite("q", q)
    K, Kb = rotor.K_base.copy(), rotor.K_bearings.copy()
    for shaft, node in nodes:
        ix, iy = rotor.dofs.dof(shaft, node, 0), rotor.dofs.dof(shaft, node, 1)
        for A in (K, Kb):
            A[ix, iy] += q
            A[iy, ix] -= q
    return replace(rotor, K_base=K, K_bearings=Kb)


def cross_coupling_threshold(rotor: AssembledRotor, speed, nodes, *, q_start=1.0, q_max=1e9, rtol=1e-4, n_modes=12):
    """The smallest cross-coupled stiffness (N/m) at ``nodes`` that makes the lowest log decrement zero at ``speed``.

    ``q`` grows tenfold from ``q_start`` until the lowest of the ``n_modes`` tracked modes is unstable, then the
    bracket is bisected (in ``log q``) to ``rtol``.  Returns ``inf`` when no ``q`` up to ``q_max`` destabilises
    them and 0 when the rotor is unstable without cross-coupling.

    Parameters
    ----------
    rotor : AssembledRotor
    speed : float
        Inner (reference) speed, rad/s.
    nodes : sequence of (str, int)
        ``(shaft, node)`` where the cross-coupling acts (the same ``q`` at each).
    q_start, q_max : float
        First and largest ``q`` tried, N/m.
    rtol : float
        Relative width of the final bracket.
    n_modes : int
        Modes whose stability counts (the lowest, tracked from rest).
    """
    v.nonnegative("speed", speed)
    v.positive("q_start", q_start)
    v.positive("q_max", q_max)
    v.in_range("rtol", rtol, 1e-12, 0.5)

    def ld(q):
        return float(lowest_log_decrement(with_cross_coupling(rotor, q, nodes), [float(speed)], n_modes=n_modes)[0][0])

    if ld(0.0) <= 0:
        return 0.0
    # The tenfold steps stop at q_max (not past it): a threshold between the last decade and q_max is found, one
    # above q_max is reported as none (inf), as documented.
    lo, hi = 0.0, min(float(q_start), float(q_max))
    while ld(hi) > 0:
        if hi >= q_max:
            return np.inf
        lo, hi = hi, min(10.0 * hi, float(q_max))
    lo = max(lo, hi * 1e-3) if lo > 0 else hi * 1e-12
    while hi / lo > 1 + rtol:
        mid = np.sqrt(lo * hi)
        if ld(mid) > 0:
            lo = mid
        else:
            hi = mid
    return float(np.sqrt(lo * hi))


@dataclass(frozen=True)
class StabilityMap:
    """The lowest logarithmic decrement over AMB gains and speed.

    Attributes
    ----------
    kp, kd : ndarray (n_kp,), (n_kd,)
        Gains (-, s).
    speeds : ndarray (S,)
        Reference speeds, rad/s.
    log_decrement : ndarray (n_kp, n_kd, S)
        Lowest logarithmic decrement; NaN where the model refuses ``kp`` (below the negative-stiffness limit).
    lowest : ndarray (n_kp, n_kd)
        Its minimum over the speeds.
    kp_limit : float
        The negative-stiffness limit of ``kp``.
    preset : dict
        ``kp``, ``kd`` of the rotor as given, its lowest log decrement over the speeds and where.
    """

    kp: np.ndarray
    kd: np.ndarray
    speeds: np.ndarray
    log_decrement: np.ndarray
    lowest: np.ndarray
    kp_limit: float
    preset: dict

    def to_dict(self):
        return {"kp": self.kp.tolist(), "kd": self.kd.tolist(), "speeds": self.speeds.tolist(),
                "lowest": np.where(np.isfinite(self.lowest), self.lowest, None).tolist(), "kp_limit": self.kp_limit,
                "preset": self.preset}


def stability_map(rotor: AssembledRotor, kp, kd, speeds, *, n_modes=12, progress=None):
    """:func:`lowest_log_decrement` for every ``(kp, kd)`` pair (one batched modal solve over the speeds each).

    Parameters
    ----------
    rotor : AssembledRotor
        With AMBs built from their physics (e.g. the paper preset).
    kp, kd : array_like
        Gains to map (-, s).
    speeds : array_like (S,)
        Reference speeds, rad/s.
    progress : callable, optional
        Called with the fraction done.

    Returns
    -------
    StabilityMap
    """
    kp, kd = np.atleast_1d(np.asarray(kp, float)), np.atleast_1d(np.asarray(kd, float))
    speeds = np.atleast_1d(np.asarray(speeds, float))
    lim = amb_kp_limit(rotor)
    out = np.full((kp.size, kd.size, speeds.size), np.nan)
    for i, p in enumerate(kp):
        if p > lim:  # at or below the limit the model refuses kp: the row stays NaN
            for j, d in enumerate(kd):
                out[i, j] = lowest_log_decrement(with_amb_gains(rotor, p, d), speeds, n_modes=n_modes)[0]
        if progress is not None:
            progress((i + 1) / kp.size)
    b = dict(_ambs(rotor)[0].physics)
    ld, f, w = lowest_log_decrement(rotor, speeds, n_modes=n_modes)
    k = int(np.argmin(ld))
    preset = {"kp": float(b["kp"]), "kd": float(b["kd"]), "lowest_log_decrement": float(ld[k]),
              "at_speed": float(speeds[k]), "frequency": float(f[k]), "whirl": str(w[k]),
              "kp_over_limit": float(b["kp"] / lim)}
    refused = np.all(np.isnan(out), axis=2)
    lowest = np.where(refused, np.nan, np.min(np.where(np.isnan(out), np.inf, out), axis=2))
    return StabilityMap(kp, kd, speeds, out, lowest, lim, preset)


@dataclass(frozen=True)
class CriticalSpeedMap:
    """Forward critical speeds against the outer/inner speed ratio.

    Attributes
    ----------
    ratios : ndarray (n_r,)
        Speed ratios r_u of the outer shaft.
    inner, outer : ndarray (n_r, n_crit)
        The lowest ``n_crit`` forward critical speeds (reference speed, rad/s) excited by the inner and by the
        outer shaft's unbalance (NaN where fewer lie in the speed range).
    mode_type_inner : ndarray of str (n_r, n_crit)
        ``"bending"`` or ``"rigid"`` (bearing-dominated) for each inner-line critical ("" where none).
    """

    ratios: np.ndarray
    inner: np.ndarray
    outer: np.ndarray
    mode_type_inner: np.ndarray

    def to_dict(self):
        nan = lambda a: np.where(np.isfinite(a), a, None).tolist()  # noqa: E731
        return {"ratios": self.ratios.tolist(), "inner": nan(self.inner), "outer": nan(self.outer),
                "mode_type_inner": self.mode_type_inner.tolist()}


def critical_speed_map(model, ratios, speeds, *, n_modes=12, n_crit=6, outer_shaft="outer", inner_shaft="inner",
                       progress=None, **assemble_options):
    """Forward critical speeds of ``model`` for every outer speed ratio in ``ratios``.

    Parameters
    ----------
    model : RotorModel
    ratios : array_like
        Speed ratios of ``outer_shaft`` (> 0).
    speeds : array_like
        Reference-speed grid of the Campbell diagrams, rad/s (sets the accuracy of the crossings).
    n_modes, n_crit : int
        Tracked branches; critical speeds kept per line.
    assemble_options
        Passed to :func:`msds.assemble` (``stiffness_model``, ``section``, ...).

    Returns
    -------
    CriticalSpeedMap
    """
    from ..fe.assembly import assemble

    ratios = np.atleast_1d(np.asarray(ratios, float))
    v.positive("ratios", ratios)
    inner = np.full((ratios.size, n_crit), np.nan)
    outer = np.full((ratios.size, n_crit), np.nan)
    kind = np.full((ratios.size, n_crit), "", dtype=object)
    for i, r in enumerate(ratios):
        rot = assemble(model.with_speed_ratio(float(r), shaft=outer_shaft), **assemble_options)
        cs = critical_speeds(campbell(rot, speeds, n_modes=n_modes), forward_only=True)
        for arr, name in ((inner, inner_shaft), (outer, outer_shaft)):
            sel = sorted((c for c in cs if name in c.shafts or c.excitation == name), key=lambda c: c.speed)[:n_crit]
            arr[i, :len(sel)] = [c.speed for c in sel]
            if name == inner_shaft:
                kind[i, :len(sel)] = [c.mode_type for c in sel]
        if progress is not None:
            progress((i + 1) / ratios.size)
    return CriticalSpeedMap(ratios, inner, outer, kind)
