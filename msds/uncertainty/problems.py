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
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import _validate as v
from ..fe import assemble
from ..fe.assembly import sleeve_stiffness
from ..fit import STIFFNESS_MODELS
from ..presets.paper_rotor import paper_model
from ..solvers.harmonic import steady_state, unbalance_set
from ..solvers.runup import envelope, runup
from .intervals import uncertain

__all__ = ["VARIABLES", "RotorProblem"]

VARIABLES = ("fits", "shared", "stiffness")


@dataclass(frozen=True)
class RotorProblem:
    """The paper's rotor as a function of normalised interval variables.

    Parameters
    ----------
    response : {"runup", "steady"}
        ``"runup"`` returns the disc-1 envelope against inner speed, shape
        (N, n_points); ``"steady"`` the steady amplitude Z at ``speed``, shape (N,).
    variables : {"fits", "shared", "stiffness"}
    degree : float
        Uncertain degree :math:`\\beta` of the interference (or of the stiffness), in (0, 1).
    delta : float
        Nominal interference :math:`\\delta_c`, m.
    stiffness_model : str
        Sleeve stiffness model (see :mod:`msds.fit`); ``stiffness_options`` are passed on
        (e.g. ``(("section", "pi/4"),)``).
    unbalance : tuple of str
        Unbalanced discs (each disc's own mass at ``eccentricity``, m).
    speed_ratio : float
    alpha, speed_start, speed_end, n_points : run-up settings (rad/s^2, rad/s, rad/s, -)
    speed : float
        Steady-state inner speed, rad/s.
    overrides : tuple of (name, value)
        Assumption-register overrides for the preset.
    disc : str, optional
        The output disc (default: the preset's first disc).
    """

    response: str = "runup"
    variables: str = "fits"
    degree: float = 0.6
    delta: float = 1.5e-5
    stiffness_model: str = "contracted"
    stiffness_options: tuple = ()
    unbalance: tuple = ("disc2", "disc3")
    eccentricity: float = 2e-5
    speed_ratio: float = 1.2
    alpha: float = 500.0
    speed_start: float = 0.0
    speed_end: float = 1500.0
    n_points: int = 300
    speed: float = 580.0
    overrides: tuple = field(default=())
    disc: str = None

    def __post_init__(self):
        v.choice("response", self.response, ("runup", "steady"))
        v.choice("variables", self.variables, VARIABLES)
        v.in_range("uncertain degree", self.degree, 0.0, 1.0, low_open=True, high_open=True)
        v.positive("delta", self.delta)
        v.choice("stiffness_model", self.stiffness_model, STIFFNESS_MODELS)
        v.nonnegative("eccentricity", self.eccentricity)
        v.positive("speed_ratio", self.speed_ratio)
        if self.response == "runup":
            v.positive("alpha", self.alpha)
            if not self.speed_end > self.speed_start:
                raise v.ParameterError(f"speed_end must be > speed_start={self.speed_start!r}, got {self.speed_end!r}")
        else:
            v.positive("speed", self.speed)

    @property
    def r(self):
        """Number of interval variables."""
        return 1 if self.variables == "shared" else 3

    def model(self):
        return paper_model(dict(self.overrides)).with_speed_ratio(self.speed_ratio)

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
        ki = np.stack([sleeve_stiffness(m, self.stiffness_model, interference=list(row), **dict(self.stiffness_options))
                       for row in d])
        k0 = sleeve_stiffness(m, self.stiffness_model, interference=[self.delta] * len(m.sleeves),
                              **dict(self.stiffness_options))
        return ki / k0

    def intervals(self):
        """The physical intervals: interference (m) or stiffness factor (-)."""
        mid = 1.0 if self.variables == "stiffness" else self.delta
        return [uncertain(mid, self.degree)] * self.r

    def axis(self):
        """The abscissa of a run-up response (inner speed, rad/s) or None."""
        if self.response != "runup":
            return None
        return np.linspace(self.speed_start, self.speed_end, self.n_points)

    def __call__(self, x, progress=None):
        """Responses at normalised samples ``x`` (N, r); ``progress(fraction)`` is reported for run-ups."""
        rotor = self.rotor()
        f = self.factors(x)
        ub = unbalance_set(rotor, self.unbalance, self.eccentricity)
        if self.response == "steady":
            return steady_state(rotor, self.speed, ub, factors=f, disc=self.disc).amplitude
        res = runup(rotor, ub, speed_start=self.speed_start, speed_end=self.speed_end, alpha=self.alpha, factors=f,
                    progress=progress, disc=self.disc or rotor.disc_names[0])
        return envelope(res, n_points=self.n_points, speed_ratio=self.speed_ratio)[1]
