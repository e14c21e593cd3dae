r"""Campbell diagram with mode tracking, and critical speeds.

Modes are computed on a grid of inner-rotor (reference) speeds, batched over the speeds, in
blocks of speeds solved at the same time on ``workers`` threads (see :mod:`msds.solvers.modes`;
the result does not depend on ``workers``), and followed from one speed to the next by the
modal assurance criterion (MAC) with an optimal assignment (plus a mild penalty on frequency
jumps), so a branch keeps its identity where frequencies cross (a forward and a backward
branch, or two modes of different shape) and follows the continuous curve through a
veering that the grid resolves.

Branch order
    ``Campbell.frequencies[i, j]`` is branch ``j`` at speed ``i``: the columns are tracked
    branches, numbered in ascending frequency at the *first* speed, so at later speeds a
    row is in general not ascending.  :meth:`Campbell.ascending` gives the per-speed order
    by frequency.

Excitation lines
    Every shaft ``s`` turns at :math:`r_s\,\omega_L`; its unbalance excites
    :math:`\omega = r_s\,\omega_L`.  ``Campbell.excitations`` holds one line per distinct
    ratio, labelled by the name(s) of the shaft(s) at that ratio (joined by ``"+"``), taken
    from the shafts themselves and not from their order.  A critical speed is a speed where
    a branch meets a line; it is located by linear interpolation between the grid speeds that
    bracket the sign change, so its accuracy is set by the grid.  Rigid-body (zero-frequency)
    branches are never critical speeds.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import linear_sum_assignment

from .. import _validate as v
from ..fe.assembly import AssembledRotor
from .modes import _classify, _count, _options, _solve, _workers

__all__ = ["Campbell", "CriticalSpeed", "campbell", "critical_speeds", "first_bending_critical", "excitation_lines"]

CRITICAL_ORDERS = ("speed", "forward-first")


@dataclass(frozen=True)
class Campbell:
    """Tracked modes over speed.

    Attributes
    ----------
    speeds : ndarray (n_speeds,)
        Inner-rotor (reference) speeds, rad/s.
    frequencies : ndarray (n_speeds, n_modes)
        Damped natural frequency of each tracked branch, rad/s (columns are branches; see the
        module docstring for their order).
    damping_ratios, forward_fraction, shaft_energy_fraction : ndarray (n_speeds, n_modes)
    whirl, mode_type : ndarray of str (n_speeds, n_modes)
        As in :class:`~msds.solvers.modes.Modes`.
    speed_ratio : float
        The shaft speed ratio farthest from 1 (for the paper's rotor, the outer/inner ratio r_u,
        also when r_u < 1; 1 when every shaft turns at the reference speed); kept for backward
        compatibility: use ``excitations``.
    excitations : dict
        ``{label: ratio}``, one excitation line per distinct shaft speed ratio, ascending.
    excitation_shafts : dict
        ``{label: (shaft names)}`` for the same lines.
    eigenvalues : ndarray (n_speeds, n_modes), complex
        Tracked eigenvalues, 1/s.
    shapes : ndarray (n_speeds, n_dof, n_modes), complex, or None
        Tracked mode shapes (only with ``campbell(..., keep_shapes=True)``).
    warnings : tuple of str
        Notes, e.g. that fewer modes exist than were asked for.
    """

    speeds: np.ndarray
    frequencies: np.ndarray
    damping_ratios: np.ndarray
    forward_fraction: np.ndarray
    shaft_energy_fraction: np.ndarray
    whirl: np.ndarray
    mode_type: np.ndarray
    speed_ratio: float
    excitations: dict = None
    excitation_shafts: dict = None
    eigenvalues: np.ndarray = None
    shapes: np.ndarray = None
    warnings: tuple = field(default=())

    @property
    def n_modes(self):
        return self.frequencies.shape[1]

    def ascending(self):
        """Per-speed branch indices in ascending frequency, shape (n_speeds, n_modes)."""
        return np.argsort(self.frequencies, axis=1, kind="stable")


@dataclass(frozen=True)
class CriticalSpeed:
    """A crossing of a tracked branch with an excitation line (located by linear interpolation on the grid)."""

    speed: float  #: inner-rotor speed, rad/s
    frequency: float  #: natural frequency there, rad/s
    excitation: str  #: the line's label: the name(s) of the shaft(s) at its ratio, e.g. "inner"
    branch: int  #: the tracked branch (column of ``Campbell.frequencies``)
    whirl: str  #: "forward" or "backward" at the crossing
    mode_type: str  #: "bending", "rigid" or "rigid-body" (see :class:`~msds.solvers.modes.Modes`)
    shaft_energy_fraction: float  #: share of the mode's strain energy in the shafts' bending (0-1)
    ratio: float = None  #: the line's speed ratio (frequency = ratio * speed)
    shafts: tuple = ()  #: names of the shafts whose unbalance excites the line

    def to_dict(self, *, lines=False):
        """Plain data; ``lines=True`` adds ``ratio`` and ``shafts`` (left out by default, so that stored results
        written before they existed still compare equal)."""
        out = {}
        for k, x in self.__dict__.items():
            if k in ("ratio", "shafts") and not lines:
                continue
            if isinstance(x, (float, np.floating)):
                x = float(x)
            elif isinstance(x, tuple):
                x = list(x)
            out[k] = x
        return out


def excitation_lines(rotor: AssembledRotor, rtol=1e-9):
    """One excitation line per distinct shaft speed ratio.

    Parameters
    ----------
    rotor : AssembledRotor
    rtol : float
        Ratios closer than this (relative) are one line.

    Returns
    -------
    (dict, dict)
        ``{label: ratio}`` and ``{label: (shaft names)}``, ascending in ratio; a label is the
        shaft names at that ratio, sorted and joined by ``"+"``.
    """
    groups = []
    for name, r in zip(rotor.dofs.shaft_names, np.asarray(rotor.speed_ratios, dtype=float)):
        for g in groups:
            if abs(r - g[0]) <= rtol * max(abs(r), abs(g[0])):
                g[1].append(name)
                break
        else:
            groups.append([float(r), [name]])
    groups.sort(key=lambda g: (g[0], sorted(g[1])))
    ratios, shafts = {}, {}
    for r, names in groups:
        label = "+".join(sorted(names))
        ratios[label] = r
        shafts[label] = tuple(sorted(names))
    return ratios, shafts


def _speeds(speeds):
    try:
        speeds = np.asarray(speeds, dtype=float)
    except (TypeError, ValueError):
        raise v.ParameterError(f"speeds must be numbers (rad/s), got {speeds!r}") from None
    if speeds.ndim == 0:
        speeds = speeds[None]
    if speeds.ndim != 1 or speeds.size < 1:
        raise v.ParameterError(f"speeds must be a 1-D array of at least one speed (rad/s), got shape {speeds.shape}")
    v.nonnegative("speeds", speeds)
    if np.any(np.diff(speeds) <= 0):
        i = int(np.nonzero(np.diff(speeds) <= 0)[0][0])
        raise v.ParameterError(f"speeds must be strictly increasing, got {speeds[i]!r} then {speeds[i + 1]!r}")
    return speeds


def _track(freq, shapes, valid, n_track):
    """Branch -> candidate index at every speed (S, n_track), by MAC with the previous speed's tracked shapes."""
    S, _, k = shapes.shape
    sel = np.zeros((S, n_track), int)
    sel[0] = np.arange(n_track)
    if S == 1:
        return sel
    nrm = np.linalg.norm(shapes, axis=1, keepdims=True)
    u = shapes / np.where(nrm > 0, nrm, 1.0)
    mac = np.abs(np.matmul(u[:-1].conj().transpose(0, 2, 1), u[1:])) ** 2  # (S-1, k, k): candidates i at s, j at s+1
    lf = np.log(np.maximum(freq, 1e-300))
    jump = 0.1 * np.abs(lf[1:, None, :] - lf[:-1, :, None])
    zero = freq <= 0
    # A zero-frequency (rigid-body) candidate and an oscillating one: the largest penalty, bounded.
    jump = np.where(zero[:-1, :, None] ^ zero[1:, None, :], 10.0, np.where(zero[:-1, :, None], 0.0, jump))
    cost = np.where(valid[1:, None, :], -mac + np.minimum(jump, 10.0), 1e6)
    for s in range(1, S):
        _, sel[s] = linear_sum_assignment(cost[s - 1][sel[s - 1]])
    return sel


def campbell(rotor: AssembledRotor, speeds, *, n_modes=8, factors=None, bending_threshold=0.5, min_frequency=1e-6,
             rigid_body_tolerance=1e-10, extra_modes=4, keep_shapes=False, workers=None) -> Campbell:
    """Track the lowest ``n_modes`` modes over ``speeds``.

    Parameters
    ----------
    rotor : AssembledRotor
    speeds : array_like (n_speeds,)
        Inner-rotor (reference) speeds, rad/s, >= 0 and strictly increasing; one speed is
        allowed (no tracking then).
    n_modes : int
        Branches to track (>= 1).  When fewer modes exist at some speed, that many are
        tracked and ``warnings`` says so.
    factors : array_like (n_sleeves,), optional
        Sleeve stiffness factors (see :meth:`AssembledRotor.stiffness`).
    bending_threshold, min_frequency, rigid_body_tolerance : float
        See :func:`msds.solvers.modes`.
    extra_modes : int
        Candidates computed beyond ``n_modes`` at every speed, so that a branch entering from
        above can be matched (>= 0).
    keep_shapes : bool
        Store the tracked shapes in ``Campbell.shapes``.
    workers : int, optional
        Threads that solve blocks of speeds at the same time (>= 1; at most one per speed).  Default
        ``None``: 2, or 1 on a one-core machine.  ``workers=1`` solves everything on the calling thread.
        The result does not depend on it, bit for bit (each speed's matrices are solved on their own);
        use 1 when the caller already runs several solves in parallel.

    Returns
    -------
    Campbell
    """
    speeds = _speeds(speeds)
    wanted = _count("n_modes", n_modes)
    extra = _count("extra_modes", extra_modes, low=0)
    _options(bending_threshold, min_frequency, rigid_body_tolerance)
    workers = _workers(workers)
    sol = _solve(rotor, speeds, wanted + extra, factors, min_frequency=min_frequency,
                 rigid_body_tolerance=rigid_body_tolerance, workers=workers)
    c = _classify(rotor, sol, bending_threshold, rigid_body_tolerance)
    avail = sol["valid"].sum(axis=1)
    n_track = int(min(wanted, avail.min()))
    notes = ()
    if n_track < wanted:
        i = int(np.argmin(avail))
        notes = (f"asked for {wanted} modes, the model has {n_track} at {speeds[i]:g} rad/s "
                 f"({rotor.n_dof} DOFs; overdamped modes are not counted); tracking {n_track}",)
    sel = _track(np.where(sol["valid"], c["natural_frequencies"], 0.0), c["shapes"], sol["valid"], n_track)

    def pick(a):
        return np.take_along_axis(a, sel, axis=1)

    ratios, shafts = excitation_lines(rotor)
    return Campbell(
        speeds=speeds, frequencies=pick(c["natural_frequencies"]), damping_ratios=pick(c["damping_ratios"]),
        forward_fraction=pick(c["forward_fraction"]), shaft_energy_fraction=pick(c["shaft_energy_fraction"]),
        whirl=pick(c["whirl"]), mode_type=pick(c["mode_type"]),
        speed_ratio=max(ratios.values(), key=lambda r: abs(np.log(r))),
        excitations=ratios, excitation_shafts=shafts, eigenvalues=pick(c["eigenvalues"]),
        shapes=np.take_along_axis(c["shapes"], sel[:, None, :], axis=2) if keep_shapes else None,
        warnings=notes)


def critical_speeds(cmp: Campbell, *, excitations=None, forward_only=False, order="speed"):
    """Crossings of every branch with the excitation lines.

    Parameters
    ----------
    cmp : Campbell
    excitations : dict, optional
        ``{label: ratio}``; default ``cmp.excitations`` (one line per distinct shaft speed
        ratio, labelled by shaft name).
    forward_only : bool
        Keep only forward-whirl crossings (the ones unbalance excites in an
        isotropic rotor).
    order : {"speed", "forward-first"}
        ``"speed"`` (default): all sorted by speed.  ``"forward-first"``: the forward-whirl
        ones (sorted by speed), then the backward ones (sorted by speed).

    Returns
    -------
    list of CriticalSpeed
        Rigid-body (zero-frequency) branches are never included (nor a crossing with a rigid-body
        end); each one's whirl, mode type and strain-energy share are those of the grid speed
        nearer the crossing.
    """
    v.choice("order", order, CRITICAL_ORDERS)
    shafts = cmp.excitation_shafts or {}
    if excitations is None:
        excitations = cmp.excitations
    if excitations is None:  # a Campbell built by hand, without lines
        excitations = {"inner": 1.0}
        if cmp.speed_ratio != 1.0:
            excitations["outer"] = cmp.speed_ratio
    out = []
    for label, r in excitations.items():
        v.positive(f"excitations[{label!r}]", r)
        g = cmp.frequencies - r * cmp.speeds[:, None]
        s = np.sign(g)
        for i, j in zip(*np.nonzero(s[:-1] * s[1:] < 0)):
            t = g[i, j] / (g[i, j] - g[i + 1, j])
            w = cmp.speeds[i] + t * (cmp.speeds[i + 1] - cmp.speeds[i])
            k = i if t < 0.5 else i + 1
            if cmp.mode_type[i, j] == "rigid-body" or cmp.mode_type[i + 1, j] == "rigid-body":
                continue
            cs = CriticalSpeed(float(w), float(r * w), label, int(j), cmp.whirl[k, j], cmp.mode_type[k, j],
                               float(cmp.shaft_energy_fraction[k, j]), float(r), tuple(shafts.get(label, ())))
            if not forward_only or cs.whirl == "forward":
                out.append(cs)
    out.sort(key=lambda c: c.speed)
    if order == "forward-first":
        out.sort(key=lambda c: c.whirl != "forward")
    return out


def first_bending_critical(criticals, excitation="inner"):
    """Lowest forward-whirl critical speed of a bending mode excited by ``excitation`` (or None).

    ``excitation`` is a line's label or the name of a shaft on it (so ``"inner"`` also finds
    the line ``"inner+outer"`` of a rotor whose shafts turn together).
    """
    for c in sorted(criticals, key=lambda c: c.speed):
        if ((c.excitation == excitation or excitation in c.shafts) and c.whirl == "forward"
                and c.mode_type == "bending"):
            return c
    return None
