r"""Interference fit of an AMB sleeve on a hollow shaft, and the bending-stiffness models.

Numerical front end to the generated code in :mod:`msds.generated.interference_fit`
(derived in :mod:`msds.symbolic.interference_fit`).  Everything broadcasts:
pass an array of interference values and get arrays back.

Readings of the paper's Eq. (5)
-------------------------------
Eq. (5) is the textbook shrink-fit pressure

.. math::

    P = \frac{\delta}{\frac{b}{E_2}\left(\frac{c^2+b^2}{c^2-b^2}+\nu_2\right)
        + \frac{b}{E_1}\left(\frac{b^2+a^2}{b^2-a^2}-\nu_1\right)}

with radii and the **radial** interference.  ``reading="radial"`` (the
default) takes the given ``delta`` as the radial interference;
``reading="diametral"`` takes it as the diametral interference, so the radial
one is ``delta/2`` and ``P`` halves.

Stiffness models (the coefficient :math:`K_i` of Eq. 13, N m^2)
---------------------------------------------------------------
* ``shaft``: the sleeve carried as mass only, :math:`E_1 I_1` (lower bound of Sec. 4.1).
* ``bonded``: shaft and sleeve as one section, :math:`E_1 I_1 + E_2 I_2` (upper bound).
* ``partial``: :math:`E_1 I_1 + \eta E_2 I_2` with ``0 <= eta <= 1``.
* ``contracted``: :math:`E_1 I` of the shaft section contracted by the fit (consistent, about -0.2 %).
* ``literal``: Eq. (13) as printed, :math:`EI + \pi b \sigma u_o`, with ``section`` ``"pi/64"``
  (as printed) or ``"pi/4"``, and ``units`` ``"SI"`` or ``"mm-N-MPa"`` (the unit system the sum
  is evaluated in).  Flagged as dimensionally inconsistent.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import _validate as v
from .generated import interference_fit as g
from .parameters import Material

__all__ = [
    "Material",
    "InterferenceFit",
    "FitState",
    "STIFFNESS_MODELS",
    "fit_state",
    "StressField",
    "stress_field",
    "bending_stiffness",
    "stiffness_table",
]

#: Names accepted by :func:`bending_stiffness`.
STIFFNESS_MODELS = ("shaft", "bonded", "partial", "contracted", "literal")

@dataclass(frozen=True)
class InterferenceFit:
    """A sleeve shrunk on a hollow shaft.

    Parameters
    ----------
    delta : float or array_like
        Interference, m (> 0); radial or diametral according to ``reading``.
        An array gives a batch of fits.
    shaft_inner_radius, shaft_outer_radius : float
        Shaft bore ``a`` and interface radius ``b``, m (``0 <= a < b``).
    sleeve_outer_radius : float
        Sleeve outer radius ``c``, m (``c > b``).
    shaft, sleeve : Material
        Materials of shaft (E1, nu1) and sleeve (E2, nu2).
    reading : {"radial", "diametral"}
        How ``delta`` is read (see the module docstring).
    """

    delta: object
    shaft_inner_radius: float = 0.0075
    shaft_outer_radius: float = 0.0125
    sleeve_outer_radius: float = 0.030
    shaft: Material = field(default_factory=Material)
    sleeve: Material = field(default_factory=Material)
    reading: str = "radial"

    def __post_init__(self):
        v.positive("delta", self.delta)
        v.nonnegative("shaft_inner_radius", self.shaft_inner_radius)
        v.positive("shaft_outer_radius", self.shaft_outer_radius)
        v.positive("sleeve_outer_radius", self.sleeve_outer_radius)
        if not self.shaft_inner_radius < self.shaft_outer_radius:
            raise v.ParameterError(
                f"shaft_inner_radius must be < shaft_outer_radius={self.shaft_outer_radius!r}, "
                f"got {self.shaft_inner_radius!r}"
            )
        if not self.sleeve_outer_radius > self.shaft_outer_radius:
            raise v.ParameterError(
                f"sleeve_outer_radius must be > shaft_outer_radius={self.shaft_outer_radius!r}, "
                f"got {self.sleeve_outer_radius!r}"
            )
        v.choice("reading", self.reading, ("radial", "diametral"))
        for name in ("shaft", "sleeve"):
            if not isinstance(getattr(self, name), Material):
                raise v.ParameterError(f"{name} must be a Material (E, nu, rho), got {getattr(self, name)!r}")
        # A radial interference of a sizeable fraction of the radius is no longer small-strain.
        rad = np.asarray(self.radial_interference)
        if np.any(rad >= 0.01 * self.shaft_outer_radius):
            raise v.ParameterError(
                f"delta must give a radial interference below 1 % of shaft_outer_radius "
                f"({0.01 * self.shaft_outer_radius!r} m) for the linear Lame solution, got {self.delta!r}"
            )

    @property
    def radial_interference(self):
        """Radial interference, m."""
        d = np.asarray(self.delta, dtype=float)
        return d if self.reading == "radial" else d / 2

    def _args(self):
        return dict(
            delta=self.radial_interference,
            a=self.shaft_inner_radius,
            b=self.shaft_outer_radius,
            c=self.sleeve_outer_radius,
            E1=self.shaft.E,
            nu1=self.shaft.nu,
            E2=self.sleeve.E,
            nu2=self.sleeve.nu,
        )


@dataclass(frozen=True)
class FitState:
    """Stresses and displacements of a fit (arrays shaped like ``delta``).

    Attributes
    ----------
    contact_pressure : ndarray
        P, Pa (> 0).
    sigma_outer : ndarray
        Radial stress in the shaft at ``r = b``, Pa (``= -P``).
    u_outer, u_inner : ndarray
        Radial displacement of the shaft at ``r = b`` and ``r = a``, m (< 0).
    u_sleeve : ndarray
        Radial displacement of the sleeve bore at ``r = b``, m (> 0).
    """

    contact_pressure: np.ndarray
    sigma_outer: np.ndarray
    u_outer: np.ndarray
    u_inner: np.ndarray
    u_sleeve: np.ndarray


def _fit_args(fit):
    """The generated functions' arguments of ``fit``, refused unless it is an :class:`InterferenceFit`."""
    if not isinstance(fit, InterferenceFit):
        raise v.ParameterError(f"fit must be an InterferenceFit (e.g. InterferenceFit(delta=1.5e-5)), got {fit!r}")
    return fit._args()


def fit_state(fit: InterferenceFit) -> FitState:
    """Contact pressure, signed stress and displacements of ``fit`` (Eq. 5-7, signs restored)."""
    k = _fit_args(fit)
    P = g.contact_pressure(**k)
    a, b = k["a"], k["b"]
    return FitState(
        contact_pressure=P,
        sigma_outer=g.shaft_radial_stress(a, b, P, b),
        u_outer=g.shaft_radial_displacement(a, b, k["E1"], k["nu1"], P, b),
        u_inner=g.shaft_radial_displacement(a, b, k["E1"], k["nu1"], P, a) if a > 0 else np.zeros_like(P),
        u_sleeve=g.sleeve_radial_displacement(b, k["c"], k["E2"], k["nu2"], P, b),
    )


@dataclass(frozen=True)
class StressField:
    """Lame stresses across shaft and sleeve (plane stress, signed: tension > 0), Pa.

    Arrays of radii are shaped ``(n_points,)``; stresses ``delta.shape + (n_points,)``.  The hoop
    stress jumps at the interface ``r = b`` (compression in the shaft, tension in the sleeve); the
    radial stress is continuous there (``-P``) and vanishes at the free surfaces.
    """

    r_shaft: np.ndarray
    sigma_r_shaft: np.ndarray
    sigma_theta_shaft: np.ndarray
    r_sleeve: np.ndarray
    sigma_r_sleeve: np.ndarray
    sigma_theta_sleeve: np.ndarray


def stress_field(fit: InterferenceFit, n_points: int = 41) -> StressField:
    """Radial and hoop stress against radius in the shaft (``a <= r <= b``) and the sleeve (``b <= r <= c``).

    Parameters
    ----------
    fit : InterferenceFit
        The fit (``delta`` may be an array: the stresses get its shape as leading axes).
    n_points : int
        Radii per part (>= 2), evenly spaced, both ends included.

    Returns
    -------
    StressField
    """
    v.in_range("n_points", n_points, 2, 100000)
    k = _fit_args(fit)
    P = np.asarray(g.contact_pressure(**k))[..., None]
    a, b, c = k["a"], k["b"], k["c"]
    r1 = np.linspace(float(a), float(b), int(n_points))
    r2 = np.linspace(float(b), float(c), int(n_points))
    # A solid shaft (a = 0): the Lame field is uniform, but its formula is 0/0 on the axis itself.
    q = np.maximum(r1, 1e-9 * float(b))
    return StressField(r1, g.shaft_radial_stress(a, b, P, q), g.shaft_hoop_stress(a, b, P, q),
                       r2, g.sleeve_radial_stress(b, c, P, r2), g.sleeve_hoop_stress(b, c, P, r2))


def bending_stiffness(fit: InterferenceFit, model: str = "contracted", *, eta=0.5, section="pi/64", units="SI"):
    """Bending-stiffness coefficient K_i at a fitted section, N m^2.

    Parameters
    ----------
    fit : InterferenceFit
        The fit (``delta`` may be an array).
    model : str
        One of :data:`STIFFNESS_MODELS` (see the module docstring).
    eta : float or array_like
        Partial-composite factor for ``model="partial"``, in [0, 1].
    section : {"pi/64", "pi/4"}
        Section formula for ``model="literal"``: as printed (Eq. 9) or consistent.
    units : {"SI", "mm-N-MPa"}
        Unit system in which ``model="literal"`` adds its two terms.  The result
        is always returned as the SI number of ``EI`` plus the prestress term
        converted as the paper's sum would be (``N mm^2 -> N m^2``).

    Returns
    -------
    ndarray
        K_i shaped like ``fit.delta``.
    """
    v.choice("model", model, STIFFNESS_MODELS)
    k = _fit_args(fit)
    shape = np.shape(k["delta"])
    zero = np.zeros(shape)
    if model == "shaft":
        return g.stiffness_shaft(k["a"], k["b"], k["E1"]) + zero
    if model == "bonded":
        return g.stiffness_bonded(k["a"], k["b"], k["c"], k["E1"], k["E2"]) + zero
    if model == "partial":
        v.in_range("eta", eta, 0.0, 1.0)
        return g.stiffness_partial(k["a"], k["b"], k["c"], k["E1"], k["E2"], eta) + zero
    if model == "contracted":
        return g.stiffness_contracted(**k)
    v.choice("section", section, ("pi/64", "pi/4"))
    v.choice("units", units, ("SI", "mm-N-MPa"))
    ei = g.stiffness_literal(**k) - g.stiffness_prestress(**k) if section == "pi/64" else g.stiffness_contracted(**k)
    # In mm-N-MPa, EI is a number in N mm^2 (1e6 times the SI number) and the
    # prestress term keeps its number in N: converting the sum back to N m^2
    # divides the prestress term by 1e6.
    scale = 1.0 if units == "SI" else 1e-6
    return ei + scale * g.stiffness_prestress(**k)


def stiffness_table(fit: InterferenceFit, *, eta=0.5):
    """Every model's K_i for ``fit``, as ``{name: (K_i, consistent, description)}``.

    Includes the literal formula in its three printed variants (pi/64 in SI,
    pi/4 in SI, pi/64 in mm-N-MPa) and the prestress term alone.
    """
    rows = {
        "shaft": (bending_stiffness(fit, "shaft"), True, "shaft section only (sleeve as mass)"),
        "bonded": (bending_stiffness(fit, "bonded"), True, "shaft and sleeve bonded, E1 I1 + E2 I2"),
        "partial": (bending_stiffness(fit, "partial", eta=eta), True, f"E1 I1 + eta E2 I2, eta = {eta}"),
        "contracted": (bending_stiffness(fit, "contracted"), True, "E1 I of the contracted shaft section"),
        "literal": (bending_stiffness(fit, "literal"), False, "Eq. (13) as printed: pi/64 section, SI"),
        "literal_pi4": (
            bending_stiffness(fit, "literal", section="pi/4"),
            False,
            "Eq. (13) with the pi/4 section, SI",
        ),
        "literal_mm": (
            bending_stiffness(fit, "literal", units="mm-N-MPa"),
            False,
            "Eq. (13) as printed, evaluated in mm-N-MPa",
        ),
    }
    return rows
