r"""Frozen, validating dataclasses that describe a multi-shaft rotor.

A :class:`RotorModel` is a set of :class:`Shaft` objects (each with its own
speed ratio) carrying :class:`Disc`, :class:`Sleeve` (AMB rotors), and
supported by :class:`LinearBearing`, :class:`MagneticBearing` (to ground)
and :class:`ShaftBearing` (shaft to shaft).  Every component refers to a
shaft by name and to a node by its index on that shaft (0-based).

Units: SI throughout (m, kg, N, s, Pa).  Speeds: the reference speed is the
inner-rotor speed :math:`\omega_L`; shaft ``s`` spins at
``speed_ratio[s] * omega_L``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from . import _validate as v

__all__ = [
    "Material",
    "Shaft",
    "Disc",
    "Sleeve",
    "LinearBearing",
    "MagneticBearing",
    "ShaftBearing",
    "RotorModel",
    "MU0",
    "BEAMS",
]

#: Vacuum permeability, H/m.
MU0 = 4e-7 * math.pi

#: Shaft element theories (:attr:`Shaft.beam`).
BEAMS = ("euler-bernoulli", "timoshenko")


def _names(kind, comp, *shaft_fields):
    """The component's own name and the shaft names it refers to are non-empty strings."""
    v.text(f"{kind} name", comp.name)
    for f in shaft_fields:
        v.text(f"{kind} {comp.name!r} {f}", getattr(comp, f))


@dataclass(frozen=True)
class Material:
    """Isotropic linear-elastic material.

    Parameters
    ----------
    E : float
        Young's modulus, Pa (> 0).
    nu : float
        Poisson ratio, in (-1, 0.5).
    rho : float
        Density, kg/m^3 (> 0).
    """

    E: float = 2.1e11
    nu: float = 0.3
    rho: float = 7850.0

    def __post_init__(self):
        v.positive("E", self.E)
        v.in_range("nu", self.nu, -1.0, 0.5, low_open=True, high_open=True)
        v.positive("rho", self.rho)


def _per_element(name, value, n):
    v.finite(name, value)
    arr = np.broadcast_to(np.asarray(value, dtype=float), (n,)) if np.ndim(value) == 0 else np.asarray(value, float)
    if arr.shape != (n,):
        raise v.ParameterError(f"{name} must be a scalar or have one value per element ({n}), got {arr.shape[0]}")
    return tuple(float(x) for x in arr)


@dataclass(frozen=True)
class Shaft:
    r"""A straight shaft of beam elements (Euler-Bernoulli by default) between consecutive nodes.

    Parameters
    ----------
    name : str
        Unique name (e.g. ``"inner"``).
    nodes : sequence of float
        Axial node positions z, m, strictly increasing (at least 2).
    outer_radius, inner_radius : float or sequence of float
        Section radii per element, m (stepped hollow sections allowed);
        ``0 <= inner < outer``.
    material : Material
    speed_ratio : float
        Spin speed divided by the reference (inner-rotor) speed, > 0.
    beam : {"euler-bernoulli", "timoshenko"}
        Element theory: Euler-Bernoulli (default) or Timoshenko (shear deformation and section
        rotations, :mod:`msds.symbolic.timoshenko_element`).
    shear_coefficient : float, optional
        Timoshenko shear coefficient :math:`\kappa` in (0, 1]; default (None): Cowper's value for
        each element's hollow circular section.
    """

    name: str
    nodes: tuple
    outer_radius: object
    inner_radius: object = 0.0
    material: Material = field(default_factory=Material)
    speed_ratio: float = 1.0
    beam: str = "euler-bernoulli"
    shear_coefficient: float = None

    def __post_init__(self):
        v.text("shaft name", self.name)
        if not isinstance(self.nodes, (tuple, list, np.ndarray)) or np.ndim(self.nodes) != 1:
            raise v.ParameterError(f"shaft {self.name!r} nodes must be a sequence of axial positions (m), got "
                                   f"{self.nodes!r}")
        v.finite(f"shaft {self.name!r} nodes", self.nodes)
        if not isinstance(self.material, Material):
            raise v.ParameterError(f"shaft {self.name!r} material must be a Material, got {self.material!r}")
        nodes = tuple(float(z) for z in self.nodes)
        if len(nodes) < 2:
            raise v.ParameterError(f"shaft {self.name!r}: nodes must hold at least 2 positions, got {len(nodes)}")
        v.finite(f"shaft {self.name!r} nodes", nodes)
        if not all(b > a for a, b in zip(nodes, nodes[1:])):
            raise v.ParameterError(f"shaft {self.name!r}: nodes must be strictly increasing, got {nodes}")
        n = len(nodes) - 1
        ro = _per_element(f"shaft {self.name!r} outer_radius", self.outer_radius, n)
        ri = _per_element(f"shaft {self.name!r} inner_radius", self.inner_radius, n)
        v.positive(f"shaft {self.name!r} outer_radius", ro)
        v.nonnegative(f"shaft {self.name!r} inner_radius", ri)
        if any(i >= o for i, o in zip(ri, ro)):
            raise v.ParameterError(f"shaft {self.name!r}: inner_radius must be < outer_radius, got {ri} vs {ro}")
        v.positive(f"shaft {self.name!r} speed_ratio", self.speed_ratio)
        v.choice(f"shaft {self.name!r} beam", self.beam, BEAMS)
        if self.shear_coefficient is not None:
            v.in_range(f"shaft {self.name!r} shear_coefficient", self.shear_coefficient, 0.0, 1.0, low_open=True)
        object.__setattr__(self, "nodes", nodes)
        object.__setattr__(self, "outer_radius", ro)
        object.__setattr__(self, "inner_radius", ri)

    @property
    def n_elements(self):
        return len(self.nodes) - 1

    @property
    def lengths(self):
        return np.diff(self.nodes)

    def node_index(self, z, tol=1e-9):
        """Index of the node at axial position ``z`` (m)."""
        d = np.abs(np.asarray(self.nodes) - z)
        i = int(np.argmin(d))
        if d[i] > tol:
            raise v.ParameterError(f"shaft {self.name!r} has no node at z={z!r} (nodes {self.nodes})")
        return i

    def subdivided(self, n):
        """The same shaft with every element split into ``n`` equal elements."""
        if int(n) != n or n < 1:
            raise v.ParameterError(f"subdivision must be an integer >= 1, got {n!r}")
        n = int(n)
        z = np.asarray(self.nodes)
        new = np.concatenate([np.linspace(a, b, n + 1)[:-1] for a, b in zip(z[:-1], z[1:])] + [z[-1:]])
        rep = lambda t: tuple(np.repeat(t, n))  # noqa: E731
        return replace(self, nodes=tuple(new), outer_radius=rep(self.outer_radius), inner_radius=rep(self.inner_radius))


@dataclass(frozen=True)
class Disc:
    """A rigid disc on a shaft node.

    Parameters
    ----------
    name : str
    shaft : str
        Name of the shaft.
    node : int
        Node index on that shaft.
    mass : float
        kg (> 0).
    Id, Ip : float
        Diametral and polar moments of inertia, kg m^2 (>= 0).
    """

    name: str
    shaft: str
    node: int
    mass: float
    Id: float
    Ip: float

    def __post_init__(self):
        _names("disc", self, "shaft")
        v.integer(f"disc {self.name!r} node", self.node, 0)
        v.positive(f"disc {self.name!r} mass", self.mass)
        v.nonnegative(f"disc {self.name!r} Id", self.Id)
        v.nonnegative(f"disc {self.name!r} Ip", self.Ip)

    @classmethod
    def from_geometry(cls, name, shaft, node, *, density, thickness, outer_radius, inner_radius=0.0):
        r"""A uniform annular disc: :math:`m = \rho\pi(r_o^2-r_i^2)t`,
        :math:`I_p = \frac{m}{2}(r_o^2+r_i^2)`, :math:`I_d = \frac{m}{12}[3(r_o^2+r_i^2) + t^2]`."""
        v.positive("density", density)
        v.positive("thickness", thickness)
        v.positive("outer_radius", outer_radius)
        v.in_range("inner_radius", inner_radius, 0.0, outer_radius, high_open=True)
        ro2, ri2 = outer_radius**2, inner_radius**2
        m = density * math.pi * (ro2 - ri2) * thickness
        return cls(name, shaft, node, m, m / 12 * (3 * (ro2 + ri2) + thickness**2), m / 2 * (ro2 + ri2))


@dataclass(frozen=True)
class Sleeve:
    """An AMB rotor (sleeve) shrunk on a shaft.

    Its bending contribution depends on the stiffness model chosen at assembly
    and acts on the shaft elements inside ``span`` (axial interval, m).  When
    the span is the sleeve's own extent (``span[1] - span[0] == length``) its
    mass and inertia are distributed over it as an annulus (inner radius the
    shaft's outer radius); when the span is wider (the paper's reading: the
    fitted stiffness on the whole element at the AMB node) they are lumped at
    ``node`` as a rigid ring.

    Parameters
    ----------
    name : str
    shaft : str
    node : int
        The sleeve's node (its AMB's), inside or at an end of ``span``; it carries the
        lumped ring when the span is wider than the sleeve.
    length : float
        Axial length, m (> 0).
    outer_radius : float
        Sleeve outer radius c, m (larger than the shaft's outer radius there).
    material : Material
    interference : float
        Nominal radial interference, m (> 0).
    span : (float, float)
        Axial interval (z0, z1), m, whose shaft elements take the fitted stiffness;
        both ends are nodes of the shaft, ``z1 - z0 >= length``.  Normally the
        sleeve's own extent.
    """

    name: str
    shaft: str
    node: int
    length: float
    outer_radius: float
    material: Material = field(default_factory=Material)
    interference: float = 1.5e-5
    span: tuple = (0.0, 0.0)

    def __post_init__(self):
        _names("sleeve", self, "shaft")
        v.integer(f"sleeve {self.name!r} node", self.node, 0)
        v.positive(f"sleeve {self.name!r} length", self.length)
        v.positive(f"sleeve {self.name!r} outer_radius", self.outer_radius)
        v.positive(f"sleeve {self.name!r} interference", self.interference)
        if not isinstance(self.material, Material):
            raise v.ParameterError(f"sleeve {self.name!r} material must be a Material, got {self.material!r}")
        if not isinstance(self.span, (tuple, list, np.ndarray)) or np.shape(self.span) != (2,):
            raise v.ParameterError(f"sleeve {self.name!r} span must be two axial positions (z0, z1) in m, got "
                                   f"{self.span!r}")
        v.finite(f"sleeve {self.name!r} span", self.span)
        z0, z1 = (float(x) for x in self.span)
        if not z1 > z0:
            raise v.ParameterError(f"sleeve {self.name!r}: span must be (z0, z1) with z1 > z0, got {self.span}")
        object.__setattr__(self, "span", (z0, z1))

    @property
    def distributed(self):
        """Whether the span is the sleeve's own extent (mass distributed) rather than wider (mass lumped)."""
        return abs((self.span[1] - self.span[0]) - self.length) <= 1e-9 + 1e-9 * self.length

    def ring(self, shaft_outer_radius):
        """Mass, Id, Ip of the sleeve as a rigid ring on a shaft of outer radius ``shaft_outer_radius``."""
        d = Disc.from_geometry(self.name, self.shaft, self.node, density=self.material.rho, thickness=self.length,
                               outer_radius=self.outer_radius, inner_radius=shaft_outer_radius)
        return d.mass, d.Id, d.Ip


@dataclass(frozen=True)
class LinearBearing:
    """A linear bearing from a shaft node to ground: force = -K q - C q_dot on (x, y).

    Parameters
    ----------
    kxx, kyy, kxy, kyx : float
        Stiffness, N/m (kxx, kyy >= 0).
    cxx, cyy, cxy, cyx : float
        Damping, N s/m (cxx, cyy >= 0).
    """

    name: str
    shaft: str
    node: int
    kxx: float
    kyy: float
    cxx: float = 0.0
    cyy: float = 0.0
    kxy: float = 0.0
    kyx: float = 0.0
    cxy: float = 0.0
    cyx: float = 0.0

    def __post_init__(self):
        _names("bearing", self, "shaft")
        v.integer(f"bearing {self.name!r} node", self.node, 0)
        for n in ("kxx", "kyy", "cxx", "cyy"):
            v.nonnegative(f"bearing {self.name!r} {n}", getattr(self, n))
        for n in ("kxy", "kyx", "cxy", "cyx"):
            v.finite(f"bearing {self.name!r} {n}", getattr(self, n))

    @property
    def kind(self):
        return "linear"

    def coefficients(self):
        """``(K, C)`` as 2x2 arrays on (x, y)."""
        return (np.array([[self.kxx, self.kxy], [self.kyx, self.kyy]]),
                np.array([[self.cxx, self.cxy], [self.cyx, self.cyy]]))


@dataclass(frozen=True)
class MagneticBearing:
    r"""An active magnetic bearing under PD control, linearised: F = -k_eq x - c_eq x_dot.

    Build it from given ``k_eq`` and ``c_eq`` or from its physics with
    :meth:`from_physics`.  The bearing is isotropic in x and y.
    """

    name: str
    shaft: str
    node: int
    k_eq: float
    c_eq: float
    physics: tuple = ()  #: ((name, value), ...) when built by from_physics

    def __post_init__(self):
        _names("AMB", self, "shaft")
        v.integer(f"AMB {self.name!r} node", self.node, 0)
        v.positive(f"AMB {self.name!r} k_eq", self.k_eq)
        v.nonnegative(f"AMB {self.name!r} c_eq", self.c_eq)

    @property
    def kind(self):
        return "amb"

    @staticmethod
    def linearise(*, air_gap, pole_area, turns, bias_current, pole_half_angle=math.pi / 8):
        r"""Current and position stiffness of a differential radial AMB axis.

        With :math:`k = \mu_0 N^2 A \cos\alpha / 4` (Schweitzer and Maslen 2009,
        ch. 4), :math:`k_i = 4 k i_0 / s_0^2` (N/A) and
        :math:`k_s = 4 k i_0^2 / s_0^3` (N/m, a negative stiffness).

        Returns
        -------
        (float, float)
            ``(k_i, k_s)``.
        """
        v.positive("air_gap", air_gap)
        v.positive("pole_area", pole_area)
        v.positive("turns", turns)
        v.positive("bias_current", bias_current)
        v.in_range("pole_half_angle", pole_half_angle, 0.0, math.pi / 2, high_open=True)
        k = MU0 * turns**2 * pole_area * math.cos(pole_half_angle) / 4
        return 4 * k * bias_current / air_gap**2, 4 * k * bias_current**2 / air_gap**3

    @classmethod
    def from_physics(cls, name, shaft, node, *, air_gap, pole_area, turns, bias_current, sensor_gain,
                     amplifier_gain, kp, kd, pole_half_angle=math.pi / 8):
        r"""PD-controlled AMB: :math:`k_{eq} = k_i k_a k_s^{sens} k_p - k_s`,
        :math:`c_{eq} = k_i k_a k_s^{sens} k_d`.

        Parameters
        ----------
        air_gap : float  (m)
        pole_area : float  (m^2)
        turns : float  (per coil)
        bias_current : float  (A)
        sensor_gain : float  (V/m)
        amplifier_gain : float  (A/V)
        kp : float  (-)
        kd : float  (s)
        pole_half_angle : float  (rad; pi/8 for an 8-pole stator)
        """
        v.positive("sensor_gain", sensor_gain)
        v.positive("amplifier_gain", amplifier_gain)
        v.positive("kp", kp)
        v.nonnegative("kd", kd)
        ki, ks = cls.linearise(air_gap=air_gap, pole_area=pole_area, turns=turns, bias_current=bias_current,
                               pole_half_angle=pole_half_angle)
        loop = ki * amplifier_gain * sensor_gain
        k_eq = loop * kp - ks
        if k_eq <= 0:
            raise v.ParameterError(
                f"AMB {name!r}: kp={kp!r} is too small to overcome the negative stiffness k_s={ks:.4g} N/m "
                f"(needs kp > {ks / loop:.4g})")
        phys = (("air_gap", air_gap), ("pole_area", pole_area), ("turns", turns), ("bias_current", bias_current),
                ("sensor_gain", sensor_gain), ("amplifier_gain", amplifier_gain), ("kp", kp), ("kd", kd),
                ("pole_half_angle", pole_half_angle), ("k_i", ki), ("k_s", ks))
        return cls(name, shaft, node, k_eq, loop * kd, phys)

    def coefficients(self):
        return self.k_eq * np.eye(2), self.c_eq * np.eye(2)


@dataclass(frozen=True)
class ShaftBearing:
    """An isotropic bearing between two shaft nodes (e.g. the inter-shaft rolling bearing).

    Force on shaft a: ``-k (q_a - q_b) - c (q_a_dot - q_b_dot)`` on (x, y); opposite on b.
    """

    name: str
    shaft_a: str
    node_a: int
    shaft_b: str
    node_b: int
    k: float
    c: float = 0.0

    def __post_init__(self):
        _names("shaft bearing", self, "shaft_a", "shaft_b")
        v.integer(f"shaft bearing {self.name!r} node_a", self.node_a, 0)
        v.integer(f"shaft bearing {self.name!r} node_b", self.node_b, 0)
        v.positive(f"shaft bearing {self.name!r} k", self.k)
        v.nonnegative(f"shaft bearing {self.name!r} c", self.c)

    @property
    def kind(self):
        return "intershaft"


@dataclass(frozen=True)
class RotorModel:
    """A complete rotor: shafts, discs, sleeves and bearings.

    Validation checks that every component names an existing shaft and a
    node on it, that names are unique, and that every sleeve fits its shaft.
    """

    shafts: tuple
    discs: tuple = ()
    sleeves: tuple = ()
    bearings: tuple = ()
    name: str = "rotor"

    def __post_init__(self):
        for attr in ("shafts", "discs", "sleeves", "bearings"):
            object.__setattr__(self, attr, tuple(getattr(self, attr)))
        if not self.shafts:
            raise v.ParameterError("shafts must hold at least one Shaft")
        v.text("model name", self.name)
        for attr, kinds in (("shafts", (Shaft,)), ("discs", (Disc,)), ("sleeves", (Sleeve,)),
                            ("bearings", (LinearBearing, MagneticBearing, ShaftBearing))):
            for i, c in enumerate(getattr(self, attr)):
                if not isinstance(c, kinds):
                    raise v.ParameterError(f"{attr}[{i}] must be a {' or '.join(k.__name__ for k in kinds)}, got "
                                           f"{type(c).__name__}")
        names = [s.name for s in self.shafts]
        if len(set(names)) != len(names):
            raise v.ParameterError(f"shaft names must be unique, got {names}")
        by = {s.name: s for s in self.shafts}

        def check(kind, comp, shaft, node):
            if shaft not in by:
                raise v.ParameterError(f"{kind} {comp.name!r}: unknown shaft {shaft!r} (shafts: {', '.join(names)})")
            n = len(by[shaft].nodes)
            if not (isinstance(node, (int, np.integer)) and not isinstance(node, bool) and 0 <= node < n):
                raise v.ParameterError(
                    f"{kind} {comp.name!r}: node {node!r} is outside shaft {shaft!r} (valid 0..{n - 1})")

        for d in self.discs:
            check("disc", d, d.shaft, d.node)
        for s in self.sleeves:
            check("sleeve", s, s.shaft, s.node)
            sh = by[s.shaft]
            elems = self.sleeve_elements(s)
            if not elems:
                raise v.ParameterError(f"sleeve {s.name!r}: span {s.span} contains no element of shaft {s.shaft!r}")
            for z in s.span:
                if np.min(np.abs(np.asarray(sh.nodes) - z)) > 1e-9:
                    raise v.ParameterError(
                        f"sleeve {s.name!r}: span end z={z!r} m is not a node of shaft {s.shaft!r} (nodes {sh.nodes}); "
                        "put a node at each end of the sleeve so that its stiffness acts over its own extent")
            if (s.span[1] - s.span[0]) < s.length - 1e-9:
                raise v.ParameterError(
                    f"sleeve {s.name!r}: span {s.span} is shorter than the sleeve (length {s.length!r} m)")
            if not s.span[0] - 1e-9 <= sh.nodes[s.node] <= s.span[1] + 1e-9:
                raise v.ParameterError(f"sleeve {s.name!r}: node {s.node} (z={sh.nodes[s.node]!r} m) is outside its "
                                       f"span {s.span}")
            rmax = max(sh.outer_radius[e] for e in elems)
            if s.outer_radius <= rmax:
                raise v.ParameterError(
                    f"sleeve {s.name!r}: outer_radius must be > the shaft's outer radius {rmax!r}, got "
                    f"{s.outer_radius!r}")
        for b in self.bearings:
            if isinstance(b, ShaftBearing):
                check("shaft bearing", b, b.shaft_a, b.node_a)
                check("shaft bearing", b, b.shaft_b, b.node_b)
                if b.shaft_a == b.shaft_b:
                    raise v.ParameterError(f"shaft bearing {b.name!r} must join two different shafts")
            else:
                check("bearing", b, b.shaft, b.node)
        comp_names = [c.name for c in (*self.discs, *self.sleeves, *self.bearings)]
        dup = sorted({n for n in comp_names if comp_names.count(n) > 1})
        if dup:
            raise v.ParameterError(f"component names must be unique, repeated: {', '.join(dup)}")

    def shaft(self, name):
        for s in self.shafts:
            if s.name == name:
                return s
        raise v.ParameterError(f"unknown shaft {name!r} (shafts: {', '.join(s.name for s in self.shafts)})")

    def sleeve_elements(self, sleeve):
        """Indices of the elements of the sleeve's shaft whose midpoints lie inside its span."""
        z = np.asarray(self.shaft(sleeve.shaft).nodes)
        mid = 0.5 * (z[1:] + z[:-1])
        return tuple(int(i) for i in np.nonzero((mid > sleeve.span[0]) & (mid < sleeve.span[1]))[0])

    def with_beam(self, beam, shear_coefficient=None):
        """A copy with every shaft's element theory set to ``beam`` (see :attr:`Shaft.beam`)."""
        return replace(self, shafts=tuple(replace(s, beam=beam, shear_coefficient=shear_coefficient)
                                          for s in self.shafts))

    def with_speed_ratio(self, ratio, shaft=None):
        """A copy with the speed ratio of one shaft set to ``ratio``.

        Parameters
        ----------
        ratio : float
            The shaft's spin speed over the reference speed (> 0).
        shaft : str, optional
            The shaft's name.  By default, the only shaft of a single-shaft model, else the one shaft
            whose speed ratio is not 1 (the paper's outer rotor); a model with no such shaft or with
            several needs ``shaft``: the choice is never made by position or by name.
        """
        v.positive("speed_ratio", ratio)
        if shaft is None:
            others = [s.name for s in self.shafts if s.speed_ratio != 1.0 or len(self.shafts) == 1]
            if len(others) != 1:
                ratios = ", ".join(f"{s.name}={s.speed_ratio:g}" for s in self.shafts)
                raise v.ParameterError(
                    f"shaft must be given: with_speed_ratio sets the one shaft whose speed ratio is not 1, and this "
                    f"model has {len(others)} ({ratios})")
            shaft = others[0]
        self.shaft(shaft)
        return replace(self, shafts=tuple(replace(s, speed_ratio=ratio) if s.name == shaft else s
                                          for s in self.shafts))

    def subdivided(self, n):
        """The same rotor with every element split into ``n`` (node indices remapped)."""
        shafts = tuple(s.subdivided(n) for s in self.shafts)
        m = lambda node: node * int(n)  # noqa: E731
        discs = tuple(replace(d, node=m(d.node)) for d in self.discs)
        sleeves = tuple(replace(s, node=m(s.node)) for s in self.sleeves)
        bearings = tuple(replace(b, node_a=m(b.node_a), node_b=m(b.node_b)) if isinstance(b, ShaftBearing)
                         else replace(b, node=m(b.node)) for b in self.bearings)
        return replace(self, shafts=shafts, discs=discs, sleeves=sleeves, bearings=bearings)
