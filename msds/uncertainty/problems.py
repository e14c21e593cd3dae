r"""Deterministic rotor problems as picklable functions ``x -> response`` of normalised interval variables.

The interval method sees only ``problem(x)`` with ``x`` of shape ``(N, r)`` in
:math:`[-1, 1]^r`; nothing here is specific to Chebyshev.  Three readings of
the uncertain parameters (``variables``):

* ``"fits"``: three independent interference intervals
  :math:`\delta_j \in \delta_c[1-\beta, 1+\beta]`, one per AMB sleeve, mapped through the
  stiffness model: the sleeve factor is :math:`K_i(\delta_j) / K_i(\delta_c)` (r = 3).
* ``"shared"``: one interference interval shared by all three fits (r = 1).
* ``"stiffness"``: the paper's Eq. (15) read directly: each sleeve span's stiffness
  :math:`K_j \in K_c[1-\beta, 1+\beta]` (r = 3).

Two readings of what Eq. (17) expands for a run-up (``target``):

* ``"envelope"``: the envelope of disc 1's trace (largest radius per window of ``revolutions``
  reference revolutions, :func:`msds.solvers.runup.envelope`), shape (N, n_windows);
* ``"trace"``: the displacement :math:`x(t)` itself at every time step, shape (N, n_t);
* ``"peak"``: the largest radius of the trace, shape (N,).

Every sample of one problem shares the Ritz basis of the nominal rotor and the time step, so a
sample's response is the same whichever batch (or executor chunk) computes it, and the same as
:func:`msds.solvers.runup.runup` with the sample's factors on the nominal rotor.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .. import _validate as v
from ..fe import assemble
from ..fe.assembly import sleeve_stiffness
from ..fit import STIFFNESS_MODELS
from ..presets.paper_rotor import paper_model, paper_stiffness
from ..solvers.harmonic import steady_state, unbalance_set
from ..solvers.runup import (DEFAULT_METHOD, METHODS, N_MODES, dense_times, envelope, march_grid, reduce, runup,
                             window_centres)
from .intervals import uncertain, vertices

__all__ = ["VARIABLES", "TARGETS", "RotorProblem", "runup_bands"]

VARIABLES = ("fits", "shared", "stiffness")
TARGETS = ("envelope", "trace", "peak")
#: The keyword options of :func:`msds.fe.assembly.sleeve_stiffness` that ``stiffness_options`` may set.
STIFFNESS_OPTIONS = ("eta", "section", "units", "reading")


@dataclass(frozen=True)
class RotorProblem:
    """The paper's rotor as a function of normalised interval variables.

    Parameters
    ----------
    response : {"runup", "steady"}
        ``"runup"``: disc 1's run-up, expanded as ``target``; ``"steady"``: the steady amplitude
        Z (largest radius of the orbit) at ``speed``, shape (N,).
    target : {"envelope", "trace", "peak"}
        What a run-up returns (see the module docstring).
    variables : {"fits", "shared", "stiffness"}
    degree : float
        Uncertain degree :math:`\\beta` of the interference (or of the stiffness), in (0, 1).
    delta : float, optional
        Nominal interference :math:`\\delta_c`, m (default: the preset's, 0.015 mm).
    stiffness_model : str, optional
        Sleeve stiffness model (see :mod:`msds.fit`); default: the preset's calibrated reading
        (:func:`msds.presets.paper_rotor.paper_stiffness`: Eq. 13 as printed).  ``stiffness_options``
        are passed on (e.g. ``(("section", "pi/4"),)``); with the default model, the preset's options.
    unbalance : tuple of str
        Unbalanced discs (each disc's own mass at ``eccentricity``, m).
    disc : str, optional
        Output disc (default: the preset's first disc).
    speed_ratio : float
    alpha, speed_start, speed_end : run-up settings (rad/s^2, rad/s, rad/s)
    revolutions : float
        Envelope window in reference revolutions (``target="envelope"``).
    n_modes : int
        Ritz modes of the run-up basis.
    static : tuple of {"sleeves", "bearings"}
        Static correction vectors added to that basis (:func:`msds.solvers.runup.reduce`; default none).
        ``("sleeves",)`` adds the first-order change of every displacement with each fit's stiffness, what
        lambda measures: on the preset's interval run-up 24 modes with them (36 vectors, the default's size)
        are within 1e-3 of every mode in lambda and in the envelope, where the default 36 modes are off by
        about 1.7e-3 of the peak in the envelope (the benchmarks page, ``benchmarks/basis_static.py``).
    method : {"etd", "rk4", "etd-bands"}
        Time march of the run-ups (:func:`msds.solvers.runup.transient`; default
        :data:`~msds.solvers.runup.DEFAULT_METHOD`, ``"etd-bands"``, whose steps follow the speed: its trace is a
        dense output on a non-uniform time grid).  ``"etd"`` is the same scheme on uniform steps, about 4x slower
        and with a smaller error in the step.
    precision : {"double", "single"}
        Arithmetic of the ``"etd-bands"`` march (``"single"`` only with that method).
    speed : float
        Steady-state inner speed, rad/s.
    overrides : tuple of (name, value)
        Assumption-register overrides for the preset.
    """

    response: str = "runup"
    variables: str = "fits"
    degree: float = 0.6
    delta: float = None
    stiffness_model: str = None
    stiffness_options: tuple = ()
    unbalance: tuple = ("disc2", "disc3")
    eccentricity: float = 2e-5
    speed_ratio: float = 1.2
    alpha: float = 500.0
    speed_start: float = 0.0
    speed_end: float = 1500.0
    target: str = "envelope"
    revolutions: float = 1.0
    n_modes: int = N_MODES
    static: tuple = ()
    method: str = DEFAULT_METHOD
    precision: str = "double"
    disc: str = None
    speed: float = 580.0
    overrides: tuple = field(default=())

    def __post_init__(self):
        v.choice("response", self.response, ("runup", "steady"))
        v.choice("variables", self.variables, VARIABLES)
        v.choice("target", self.target, TARGETS)
        v.in_range("uncertain degree", self.degree, 0.0, 1.0, low_open=True, high_open=True)
        if self.stiffness_model is None:
            st = paper_stiffness()
            object.__setattr__(self, "stiffness_model", st.pop("stiffness_model"))
            object.__setattr__(self, "stiffness_options", tuple(sorted({**st, **dict(self.stiffness_options)}.items())))
        v.choice("stiffness_model", self.stiffness_model, STIFFNESS_MODELS)
        unknown = sorted(set(dict(self.stiffness_options)) - set(STIFFNESS_OPTIONS))
        if unknown:
            raise v.ParameterError(f"stiffness_options may set {', '.join(STIFFNESS_OPTIONS)}, got {unknown}")
        model = self.model()
        if self.delta is None:
            object.__setattr__(self, "delta", float(model.sleeves[0].interference))
        v.in_range("delta", self.delta, 0.0, v.INTERFERENCE_MAX, low_open=True)
        v.nonnegative("eccentricity", self.eccentricity)
        v.positive("speed_ratio", self.speed_ratio)
        if isinstance(self.unbalance, str) or not self.unbalance:
            raise v.ParameterError(f"unbalance must be a tuple of one or more disc names, got {self.unbalance!r}")
        discs = [d.name for d in model.discs]
        for name in tuple(self.unbalance) + (() if self.disc is None else (self.disc,)):
            if name not in discs:
                raise v.ParameterError(f"unknown disc {name!r} (discs: {', '.join(discs)})")
        if self.response == "runup":
            v.positive("alpha", self.alpha)
            v.nonnegative("speed_start", self.speed_start)
            v.finite("speed_end", self.speed_end)
            if not self.speed_end > self.speed_start:
                raise v.ParameterError(f"speed_end must be > speed_start={self.speed_start!r}, got {self.speed_end!r}")
            v.positive("revolutions", self.revolutions)
            v.integer("n_modes", self.n_modes, 1, 10000)
            if isinstance(self.static, str):
                raise v.ParameterError(f"static must be a tuple of names (e.g. ('sleeves',)), got {self.static!r}")
            object.__setattr__(self, "static", tuple(dict.fromkeys(self.static)))
            for name in self.static:
                v.choice("static", name, ("sleeves", "bearings"))
            v.choice("method", self.method, METHODS)
            v.choice("precision", self.precision, ("double", "single"))
            if self.precision != "double" and self.method != "etd-bands":
                raise v.ParameterError(f"precision={self.precision!r} needs method='etd-bands', got "
                                       f"method={self.method!r}")
        else:
            v.positive("speed", self.speed)

    @property
    def r(self):
        """Number of interval variables."""
        return 1 if self.variables == "shared" else 3

    def model(self):
        return paper_model(dict(self.overrides)).with_speed_ratio(self.speed_ratio, shaft="outer")

    def rotor(self):
        """The nominal assembled rotor (all fits at ``delta``)."""
        m = self.model()
        return assemble(m, self.stiffness_model, interference=[self.delta] * len(m.sleeves),
                        **dict(self.stiffness_options))

    def factors(self, x):
        """Sleeve stiffness factors (N, n_sleeves) for normalised samples ``x`` (N, r)."""
        x = np.atleast_2d(np.asarray(x, dtype=float))
        if x.shape[-1] != self.r:
            raise v.ParameterError(f"x must have {self.r} columns for variables={self.variables!r}, got {x.shape}")
        if np.any(np.abs(x) > 1 + 1e-12):
            raise v.ParameterError("x must lie in [-1, 1]")
        if self.variables == "stiffness":
            return 1.0 + self.degree * x
        m = self.model()
        d = self.delta * (1.0 + self.degree * (x if self.variables == "fits" else np.repeat(x, 3, axis=1)))
        opts = dict(self.stiffness_options)
        # One call: each sleeve's interference as an array over the samples (the fit broadcasts).
        ki = np.asarray(sleeve_stiffness(m, self.stiffness_model, interference=list(d.T), **opts)).T
        k0 = sleeve_stiffness(m, self.stiffness_model, interference=[self.delta] * len(m.sleeves), **opts)
        return ki / k0

    def intervals(self):
        """The physical intervals: interference (m) or stiffness factor (-)."""
        mid = 1.0 if self.variables == "stiffness" else self.delta
        return [uncertain(mid, self.degree)] * self.r

    def unbalances(self, rotor):
        return unbalance_set(rotor, self.unbalance, self.eccentricity)

    def reduced(self):
        """The nominal rotor's Ritz reduction (``n_modes`` lowest modes and the ``static`` vectors), shared by
        every sample."""
        return reduce(self.rotor(), max_frequency=0.0, n_modes=self.n_modes, static=self.static)

    def run(self, x, progress=None, *, journals=False):
        """The run-ups (:class:`~msds.solvers.runup.RunUp`) at normalised samples ``x`` (N, r); ``journals``: also
        trace the AMB journals in the same march (True, or AMB names; see :func:`msds.solvers.runup.transient`)."""
        red = self.reduced()
        return runup(red.rotor, self.unbalances(red.rotor), speed_start=self.speed_start, speed_end=self.speed_end,
                     alpha=self.alpha, factors=self.factors(x), disc=self.disc, reduced=red, progress=progress,
                     method=self.method, precision=self.precision, journals=journals)

    def time(self):
        """Time steps (s) and reference speeds (rad/s) of the run-ups, as :func:`run` computes them (for
        ``method="etd-bands"`` the times of its dense output), from the march's own grid without a run.

        The same for every batch of the exponential marches whose sleeve factors lie within
        ``1 +/- ETD_DEVIATION``; beyond it (and for ``"rk4"``) a batch's grid depends on its samples (each is
        checked for stability), and the runs' own times (``RunUp.t``) are the ones to use."""
        red = self.reduced()
        t_end = (self.speed_end - self.speed_start) / self.alpha
        box = self.factors(vertices(self.r))
        grid = march_grid(red, speed_start=self.speed_start, alpha=self.alpha, t_end=t_end, factors=box,
                          method=self.method)
        t = grid.t if grid.bands is None else dense_times(grid.t, grid.bands, grid.dt_out)
        return t, self.speed_start + self.alpha * t

    def axis(self):
        """The abscissa of a run-up response: inner speed, rad/s (window centres or time steps), or None."""
        if self.response != "runup" or self.target == "peak":
            return None
        t, speed = self.time()
        if self.target == "trace":
            return speed
        phase = self.speed_start * t + 0.5 * self.alpha * t * t
        return window_centres(t, speed, phase, self.revolutions)[2]

    def __call__(self, x, progress=None):
        """Responses at normalised samples ``x`` (N, r); ``progress(fraction)`` is reported for run-ups."""
        if self.response == "steady":
            rotor = self.rotor()
            return steady_state(rotor, self.speed, self.unbalances(rotor), factors=self.factors(x),
                                disc=self.disc).amplitude
        res = self.run(x, progress=progress)
        if self.target == "peak":
            return res.peak_amplitude
        if self.target == "trace":
            return res.x
        return envelope(res, revolutions=self.revolutions).amplitude


def runup_bands(prob, *, order=4, targets=("envelope", "trace", "peak")):
    """Interval bounds of a run-up problem for the three expansion targets from ONE batch of run-ups.

    ``prob.target`` is ignored: each of ``targets`` (the envelope, the trace x(t), the peak) is expanded
    (Chebyshev, tensor grid of order ``order``) from the same deterministic solves.

    Returns
    -------
    dict
        ``{"envelope", "trace", "peak"}`` -> :class:`~msds.uncertainty.IntervalResult`, plus
        ``"speed"`` (window centres, rad/s), ``"trace_speed"`` (time steps' speeds, rad/s),
        ``"nominal_run"`` (the nominal :class:`~msds.solvers.runup.RunUp`) and ``"problem"`` (``prob``, so that
        a later study can tell whether it would repeat these run-ups).
    """
    from .analysis import interval_from_values, interval_points

    for t in targets:
        v.choice("targets", t, TARGETS)
    res = prob.run(interval_points(prob.r, order=order))
    env = envelope(res, revolutions=prob.revolutions)
    values = {"envelope": env.amplitude, "trace": res.x, "peak": res.peak_amplitude}
    out = {name: interval_from_values(values[name], prob.r, order=order, signed=(name == "trace")) for name in targets}
    last = replace(res, x=res.x[-1], y=res.y[-1], state=None)
    return {**out, "speed": env.speed, "trace_speed": res.speed, "nominal_run": last, "problem": prob}
