r"""The interference fit as a function of speed: centrifugal loosening (optional; off in the reproduction).

Numerical front end to :mod:`msds.generated.rotating_fit` (derived in
:mod:`msds.symbolic.rotating_fit`).  A shaft and its sleeve spinning at :math:`\omega` grow
radially by the centrifugal body force :math:`\rho\omega^2 r`; the sleeve's bore grows faster
than the shaft's surface, so the contact pressure falls as that of a static fit with the
smaller interference

.. math::

    \delta_{eff}(\omega) = \delta - \Delta(\omega), \qquad \Delta(\omega) = k\,\omega^2,

and the fit opens at :math:`\omega_{open} = \sqrt{\delta/k}`.  Every stiffness reading of
:mod:`msds.fit` depends on the fit through its contact pressure (Eq. 5-13), so the sleeve's
stiffness at speed is the reading at :math:`\delta_{eff}`: a sleeve factor
:math:`f_j(\omega) = K_i(\delta_{eff,j}(\omega)) / K_i(\delta_{c})` that the solvers take like
any other (:func:`loosening_factors`).  Each sleeve turns with its shaft, at that shaft's speed
ratio times the reference speed.

:func:`loosened_runup` marches a run-up whose sleeve factors follow the speed (piecewise
constant over ``segments`` equal speed intervals, the state and the unbalance phase carried
across), for any sample of the interval problem.  The paper's reproduction keeps the fits
static (register entry ``centrifugal_loosening = false``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from . import _validate as v
from .fit import InterferenceFit
from .generated import rotating_fit as g

#: Interference (m) that stands for an opened fit (``opened="clip"``): the readings' limit of no contact pressure.
OPEN_INTERFERENCE = 1e-12

__all__ = ["OPEN_INTERFERENCE", "RotatingFitState", "rotating_fit_state", "opening_speed", "interference_loss",
           "sleeve_fits", "sleeve_speeds", "effective_interference", "loosening_factors", "loosened_runup"]


def _args(fit: InterferenceFit):
    return dict(a=fit.shaft_inner_radius, b=fit.shaft_outer_radius, c=fit.sleeve_outer_radius, E1=fit.shaft.E,
                nu1=fit.shaft.nu, rho1=fit.shaft.rho, E2=fit.sleeve.E, nu2=fit.sleeve.nu, rho2=fit.sleeve.rho)


def interference_loss(fit: InterferenceFit, speed):
    r"""Loss of radial interference :math:`\Delta(\omega)` at spin speed ``speed`` (rad/s), m (broadcasts)."""
    v.nonnegative("speed", speed)
    return g.interference_loss(np.asarray(speed, dtype=float), **_args(fit))


def opening_speed(fit: InterferenceFit):
    r"""Spin speed (rad/s) at which the fit opens, shaped like ``fit.delta``; ``inf`` when it never loosens."""
    k = g.interference_loss(1.0, **_args(fit))
    delta = fit.radial_interference
    if k <= 0:
        return np.full(np.shape(delta), np.inf)
    return g.opening_speed(delta, **_args(fit))


@dataclass(frozen=True)
class RotatingFitState:
    """A fit spinning at ``speed`` (arrays broadcast over ``speed`` and ``fit.delta``).

    Attributes
    ----------
    speed : ndarray
        Spin speed of shaft and sleeve, rad/s.
    contact_pressure : ndarray
        Pa (<= 0 means the fit has opened).
    interference_loss : ndarray
        :math:`\\Delta(\\omega)`, radial, m.
    effective_interference : ndarray
        The static interference with the same contact pressure, in the fit's reading (radial or
        diametral), m.
    opening_speed : ndarray
        rad/s.
    sleeve_hoop_stress, shaft_hoop_stress : ndarray
        Hoop stress at the interface radius ``b`` in the sleeve and in the shaft, Pa.
    shaft_bore_hoop_stress : ndarray
        Hoop stress at the shaft bore ``a``, Pa.
    """

    speed: np.ndarray
    contact_pressure: np.ndarray
    interference_loss: np.ndarray
    effective_interference: np.ndarray
    opening_speed: np.ndarray
    sleeve_hoop_stress: np.ndarray
    shaft_hoop_stress: np.ndarray
    shaft_bore_hoop_stress: np.ndarray


def rotating_fit_state(fit: InterferenceFit, speed) -> RotatingFitState:
    """Contact pressure, loss of interference and interface stresses of ``fit`` spinning at ``speed`` (rad/s)."""
    v.nonnegative("speed", speed)
    w = np.asarray(speed, dtype=float)
    k = _args(fit)
    d = fit.radial_interference
    P = g.contact_pressure(d, w, **k)
    loss = g.interference_loss(w, **k) + np.zeros_like(P)
    scale = 1.0 if fit.reading == "radial" else 2.0
    a, b, c = k["a"], k["b"], k["c"]
    sl = g.annulus_hoop_stress(b, b, c, P, 0.0, w, k["nu2"], k["rho2"])
    sh = g.annulus_hoop_stress(b, a, b, 0.0, P, w, k["nu1"], k["rho1"])
    # A solid shaft (a = 0): its "bore" is the axis, where the formula is 0/0 (1e-300 squared underflows to 0);
    # a radius of 1e-9 b gives the limit to rounding, as in msds.fit.stress_field.
    bore = g.annulus_hoop_stress(max(a, 1e-9 * b), a, b, 0.0, P, w, k["nu1"], k["rho1"])
    return RotatingFitState(w + np.zeros_like(P), P, loss, scale * (d - loss), opening_speed(fit) + np.zeros_like(P),
                            sl, sh, bore)


# ---------------------------------------------------------------- the fits of a rotor model

def sleeve_fits(model, *, interference=None, reading="radial"):
    """The :class:`~msds.fit.InterferenceFit` of every sleeve of ``model`` (as :func:`msds.fe.assembly.sleeve_stiffness`
    builds them), with ``interference`` per sleeve (m, read per ``reading``; default each sleeve's own)."""
    deltas = [s.interference for s in model.sleeves] if interference is None else list(interference)
    if len(deltas) != len(model.sleeves):
        raise v.ParameterError(f"interference must have one value per sleeve ({len(model.sleeves)}), got {len(deltas)}")
    out = []
    for s, d in zip(model.sleeves, deltas):
        sh = model.shaft(s.shaft)
        e = model.sleeve_elements(s)[0]
        out.append(InterferenceFit(delta=d, shaft_inner_radius=sh.inner_radius[e],
                                   shaft_outer_radius=sh.outer_radius[e], sleeve_outer_radius=s.outer_radius,
                                   shaft=sh.material, sleeve=s.material, reading=reading))
    return out


def sleeve_speeds(model, speed):
    """Spin speed of every sleeve (its shaft's ratio times the reference ``speed``), rad/s.

    Shape ``speed.shape + (n_sleeves,)``.
    """
    ratio = np.array([model.shaft(s.shaft).speed_ratio for s in model.sleeves])
    return np.asarray(speed, dtype=float)[..., None] * ratio


def effective_interference(model, speed, *, interference=None, reading="radial", opened="refuse"):
    """Static-equivalent interference of every sleeve at reference speed ``speed`` (rad/s), m, in ``reading``.

    ``interference`` may be (n_sleeves,) or a batch (N, n_sleeves); for S speeds the result has shape
    (S, n_sleeves) or (S, N, n_sleeves).

    ``opened="refuse"`` (default) raises :class:`~msds._validate.ParameterError` where a fit would open;
    ``opened="clip"`` holds an opened fit at zero interference (no contact pressure: the reading's limit at
    :data:`OPEN_INTERFERENCE`), a sleeve that has lost its grip but still turns with the shaft.
    """
    v.nonnegative("speed", speed)
    v.choice("opened", opened, ("refuse", "clip"))
    w = sleeve_speeds(model, speed)  # (..., n_sleeves)
    base = np.array([s.interference for s in model.sleeves]) if interference is None else \
        np.asarray(interference, dtype=float)
    fits = sleeve_fits(model, reading=reading)
    scale = 1.0 if reading == "radial" else 2.0
    k = np.array([g.interference_loss(1.0, **_args(f)) for f in fits])  # m s^2
    loss = scale * k * w**2
    if base.ndim == 2:
        loss = loss[..., None, :]
    out = base - loss
    if opened == "clip":
        return np.maximum(out, OPEN_INTERFERENCE)
    if np.any(out <= 0):
        j = int(np.argwhere(out <= 0)[0][-1])
        ratio = model.shaft(model.sleeves[j].shaft).speed_ratio
        smallest = float(np.min(base.reshape(-1, base.shape[-1])[:, j]))
        w_open = np.sqrt(smallest / (scale * k[j])) / ratio
        raise v.ParameterError(f"speed must stay below {w_open:.6g} rad/s (reference speed), where the fit of sleeve "
                               f"{model.sleeves[j].name!r} opens; got up to {float(np.max(speed))!r}")
    return out


def loosening_factors(model, speeds, stiffness_model="contracted", *, interference=None, base_interference=None,
                      opened="refuse", **stiffness_options):
    r"""Sleeve stiffness factors with centrifugal loosening: :math:`K_i(\delta_{eff}(\omega)) / K_i(\delta_c)`.

    Parameters
    ----------
    model : RotorModel
    speeds : array_like (S,)
        Reference speeds, rad/s (each sleeve at its shaft's ratio times these).
    stiffness_model, stiffness_options
        As for :func:`msds.assemble` (``section``, ``units``, ``reading``, ``eta``).
    interference : array_like (n_sleeves,) or (N, n_sleeves), optional
        The interference of each fit at rest (default: each sleeve's own).
    base_interference : array_like (n_sleeves,), optional
        The interference the factors are relative to (default: each sleeve's own), i.e. that of
        the assembled rotor the factors are applied to.
    opened : {"refuse", "clip"}
        See :func:`effective_interference`.

    Returns
    -------
    ndarray (S, n_sleeves) or (S, N, n_sleeves)
        1 at rest for ``interference = base_interference``.
    """
    from .fe.assembly import sleeve_stiffness

    reading = stiffness_options.get("reading", "radial")
    sp_ = np.atleast_1d(np.asarray(speeds, dtype=float))
    d_eff = effective_interference(model, sp_, interference=interference, reading=reading, opened=opened)
    base = [s.interference for s in model.sleeves] if base_interference is None else list(base_interference)
    k0 = sleeve_stiffness(model, stiffness_model, interference=base, **stiffness_options)
    flat = d_eff.reshape(-1, d_eff.shape[-1])
    ki = sleeve_stiffness(model, stiffness_model, interference=list(flat.T), **stiffness_options)  # (n_sleeves, M)
    return (ki / k0[:, None]).T.reshape(d_eff.shape)


# ---------------------------------------------------------------- a run-up with speed-dependent fits

def loosened_runup(problem, x=None, *, segments=30, loosening=True, opened="refuse", progress=None):
    r"""Run-ups of the interval problem's samples with the fits loosening along the run-up.

    The speed range is cut into ``segments`` equal intervals; in each, every sample's sleeve factors
    are those at the interval's middle speed (:func:`loosening_factors` for the sample's
    interferences), and the march (:func:`msds.solvers.runup.transient`, on the problem's shared
    Ritz basis) continues from the previous interval's final state with the unbalance phases
    advanced by the shafts' rotation so far.  ``loosening=False`` runs the same segmented march
    with static fits (a check of the segmentation: it reproduces the one-piece run-up).

    Parameters
    ----------
    problem : RotorProblem
        With ``response="runup"`` and ``variables`` ``"fits"`` or ``"shared"``.
    x : array_like (N, r), optional
        Normalised samples (default: the nominal, one sample).
    segments : int
        Speed intervals (>= 1); the factors change by :math:`O(\omega\,\Delta\omega)` between them.
    loosening : bool
        False: static fits (the same segmented march).
    opened : {"refuse", "clip"}
        Where a sample's fit opens before the end speed (see :func:`effective_interference`).
    progress : callable, optional
        Called with the fraction of segments done.

    Returns
    -------
    RunUp
        Time, speed, phase and the traces of all samples, shape (N, n_t).
    """
    from .solvers.runup import RunUp, transient

    if problem.response != "runup":
        raise v.ParameterError(f"problem.response must be 'runup', got {problem.response!r}")
    if problem.variables not in ("fits", "shared"):
        raise v.ParameterError(f"problem.variables must be 'fits' or 'shared' (loosening acts on interferences), got "
                               f"{problem.variables!r}")
    v.in_range("segments", segments, 1, 10000)
    segments = int(segments)
    x = np.zeros((1, problem.r)) if x is None else np.atleast_2d(np.asarray(x, dtype=float))
    problem.factors(x)  # validates x
    model = problem.model()
    red = problem.reduced()
    rotor = red.rotor
    n_s = len(model.sleeves)
    xs = x if problem.variables == "fits" else np.repeat(x, n_s, axis=1)
    deltas = problem.delta * (1.0 + problem.degree * xs)  # (N, n_sleeves)
    opts = dict(problem.stiffness_options)
    edges = np.linspace(problem.speed_start, problem.speed_end, segments + 1)
    mids = 0.5 * (edges[:-1] + edges[1:])
    if loosening:
        f_all = loosening_factors(model, mids, problem.stiffness_model, interference=deltas, opened=opened,
                                  base_interference=[problem.delta] * n_s, **opts)  # (segments, N, n_sleeves)
    else:
        f_all = np.broadcast_to(problem.factors(x), (segments,) + deltas.shape)
    alpha, w0 = problem.alpha, problem.speed_start
    ub = problem.unbalances(rotor)
    march = {"method": problem.method, "precision": problem.precision}
    if problem.method != "etd-bands":  # the one-piece run-up's uniform step, so that both resolve the trace alike
        t_one, _ = problem.time()
        march["dt"] = float(t_one[1] - t_one[0])
    ratio = {d.name: model.shaft(d.shaft).speed_ratio for d in model.discs}
    state = None
    parts = []
    for k in range(segments):
        t0 = (edges[k] - w0) / alpha
        ref_phase = w0 * t0 + 0.5 * alpha * t0 * t0
        ub_k = tuple(replace(u, phase=u.phase + ratio[u.disc] * ref_phase) for u in ub)
        res = transient(rotor, ub_k, speed_start=edges[k], alpha=alpha, t_end=(edges[k + 1] - edges[k]) / alpha,
                        factors=f_all[k], disc=problem.disc, reduced=red, initial_state=state, **march)
        if progress is not None:
            progress((k + 1) / segments)
        parts.append((res.t + t0, res.speed, res.phase + ref_phase, res.x, res.y))
        r = red.basis.shape[1]
        state = (res.state[..., :r] @ red.basis.T, res.state[..., r:] @ red.basis.T)  # one row per sample
    # Join, dropping each later segment's first point (the previous segment's last).
    cat = lambda i, axis=-1: np.concatenate([p[i] if j == 0 else p[i][..., 1:]  # noqa: E731
                                             for j, p in enumerate(parts)], axis=axis)
    t = cat(0)
    return RunUp(t, cat(1), cat(3), cat(4), float(np.max(np.diff(t))), int(red.basis.shape[1]), problem.disc,
                 None, cat(2))
