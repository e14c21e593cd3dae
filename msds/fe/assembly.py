r"""Assemble M, K, C and one gyroscopic matrix per shaft.

Global DOFs: the nodes of the shafts in model order (shaft 0 first), four
DOFs per node ``[x, y, theta_x, theta_y]`` (see :mod:`msds.symbolic.beam_element`).
The equation of motion at inner-rotor speed :math:`\omega_L` is

.. math::

    M\ddot q + \Big(C + \omega_L \sum_s r_s G_s\Big)\dot q + K q = f,

with :math:`r_s` the speed ratio of shaft ``s``.  The stiffness is stored as

.. math::

    K(f) = K_{base} + \sum_j f_j\,K^{(j)}_{sleeve},

where :math:`K^{(j)}_{sleeve}` is the assembled bending stiffness of the
elements in sleeve ``j``'s span at its nominal coefficient :math:`K_i` and
:math:`f_j` a stiffness factor (1 nominally).  A batch of factors of shape
``(..., n_sleeves)`` gives a batch of stiffness matrices in one call.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..fit import STIFFNESS_MODELS, InterferenceFit, bending_stiffness
from ..generated import beam_element as gb
from ..generated import timoshenko_element as gt
from ..parameters import RotorModel, ShaftBearing

__all__ = ["DofMap", "AssembledRotor", "assemble", "sleeve_stiffness", "shear_parameter"]

NDOF_NODE = 4


@dataclass(frozen=True)
class DofMap:
    """Where each shaft's nodes sit in the global DOF vector."""

    shaft_names: tuple
    node_offset: tuple  #: global index of each shaft's first node
    n_nodes: int

    def node(self, shaft, node):
        """Global node index of ``node`` on ``shaft``."""
        return self.node_offset[self.shaft_names.index(shaft)] + node

    def dof(self, shaft, node, component):
        """Global DOF index; ``component`` is 0..3 or one of "x", "y", "theta_x", "theta_y"."""
        if isinstance(component, str):
            component = ("x", "y", "theta_x", "theta_y").index(component)
        return NDOF_NODE * self.node(shaft, node) + component

    @property
    def n_dof(self):
        return NDOF_NODE * self.n_nodes


@dataclass(frozen=True)
class AssembledRotor:
    """Assembled matrices of a :class:`~msds.parameters.RotorModel` (SI units).

    Attributes
    ----------
    M : ndarray (n, n)
        Mass (shafts, discs, sleeves), kg / kg m^2.
    K_base : ndarray (n, n)
        Stiffness of everything but the sleeve spans' shaft elements, N/m.
    K_sleeves : ndarray (n_sleeves, n, n)
        Nominal stiffness of each sleeve span's elements.
    K_bearings : ndarray (n, n)
        The bearings' part of ``K_base`` (for strain-energy shares).
    C : ndarray (n, n)
        Damping (bearings), N s/m.
    G : ndarray (n_shafts, n, n)
        Gyroscopic matrix of each shaft per unit of its own spin speed.
    speed_ratios : ndarray (n_shafts,)
    dofs : DofMap
    node_z : ndarray (n_nodes,)
        Axial position of every global node, m.
    disc_dofs : ndarray (n_discs, 2)
        Global x and y DOF of each disc, in model order.
    disc_names, sleeve_names : tuple of str
    disc_mass : ndarray (n_discs,)
    sleeve_K_i : ndarray (n_sleeves,)
        The nominal K_i (N m^2) used in each sleeve span.
    stiffness_model : str
    model : RotorModel
    """

    M: np.ndarray
    K_base: np.ndarray
    K_sleeves: np.ndarray
    K_bearings: np.ndarray
    C: np.ndarray
    G: np.ndarray
    speed_ratios: np.ndarray
    dofs: DofMap
    node_z: np.ndarray
    disc_dofs: np.ndarray
    disc_names: tuple
    disc_mass: np.ndarray
    sleeve_names: tuple
    sleeve_K_i: np.ndarray
    stiffness_model: str
    model: RotorModel

    @property
    def n_dof(self):
        return self.M.shape[0]

    @property
    def K(self):
        """Nominal stiffness matrix (all sleeve factors 1)."""
        return self.K_base + self.K_sleeves.sum(axis=0)

    def stiffness(self, factors=None):
        """Stiffness for sleeve factors of shape ``(..., n_sleeves)``; returns ``(..., n, n)``."""
        if factors is None:
            return self.K
        v.finite("factors", factors)
        f = np.asarray(factors, dtype=float)
        if f.shape[-1:] != (len(self.sleeve_names),):
            raise v.ParameterError(
                f"factors must have a last axis of length {len(self.sleeve_names)} (one per sleeve: "
                f"{', '.join(self.sleeve_names)}), got shape {f.shape}")
        v.positive("factors", f)
        return self.K_base + np.einsum("...j,jab->...ab", f, self.K_sleeves)

    def gyroscopic(self, speed=1.0):
        """Total gyroscopic matrix at inner speed ``speed`` (rad/s): ``speed * sum_s r_s G_s``."""
        return np.asarray(speed, dtype=float)[..., None, None] * np.einsum("s,sab->ab", self.speed_ratios, self.G)

    @property
    def K_shafts(self):
        """The shafts' bending part of the nominal stiffness."""
        return self.K - self.K_bearings

    def disc_index(self, name):
        if name not in self.disc_names:
            raise v.ParameterError(f"unknown disc {name!r} (discs: {', '.join(self.disc_names)})")
        return self.disc_names.index(name)


def sleeve_stiffness(model: RotorModel, stiffness_model="contracted", *, interference=None, eta=0.5,
                     section="pi/64", units="SI", reading="radial"):
    """Nominal K_i (N m^2) of every sleeve span under ``stiffness_model``.

    Parameters
    ----------
    model : RotorModel
    stiffness_model : str
        See :func:`msds.fit.bending_stiffness`.
    interference : sequence of float, optional
        Interference per sleeve (m, read per ``reading``); default: each sleeve's own.
    eta, section, units : optional
        Passed to :func:`msds.fit.bending_stiffness`.
    reading : {"radial", "diametral"}

    Returns
    -------
    ndarray (n_sleeves, ...)
    """
    v.choice("stiffness_model", stiffness_model, STIFFNESS_MODELS)
    out = []
    if interference is not None and (np.ndim(interference) == 0 or isinstance(interference, str)):
        raise v.ParameterError(f"interference must have one value per sleeve ({len(model.sleeves)}: "
                               f"{', '.join(s.name for s in model.sleeves)}), m, got {interference!r}")
    deltas = [s.interference for s in model.sleeves] if interference is None else list(interference)
    if len(deltas) != len(model.sleeves):
        raise v.ParameterError(f"interference must have one value per sleeve ({len(model.sleeves)}), got {len(deltas)}")
    for s, d in zip(model.sleeves, deltas):
        sh = model.shaft(s.shaft)
        e = model.sleeve_elements(s)[0]
        fit = InterferenceFit(delta=d, shaft_inner_radius=sh.inner_radius[e], shaft_outer_radius=sh.outer_radius[e],
                              sleeve_outer_radius=s.outer_radius, shaft=sh.material, sleeve=s.material,
                              reading=reading)
        out.append(bending_stiffness(fit, stiffness_model, eta=eta, section=section, units=units))
    return np.array(out)


def _section(ro, ri, mat):
    A = np.pi * (ro**2 - ri**2)
    I = np.pi / 4 * (ro**4 - ri**4)
    return mat.E * I, mat.rho * A, mat.rho * I


def shear_parameter(shaft, EI=None):
    r"""Timoshenko shear parameter :math:`\Phi = 12 EI / (\kappa G A L^2)` of every element of ``shaft`` (-).

    ``G = E / (2 (1 + nu))``, ``A`` the element's annulus and :math:`\kappa` ``shaft.shear_coefficient`` or
    Cowper's value for the section; ``EI`` (N m^2, per element) defaults to the section's own.  Zero for an
    Euler-Bernoulli shaft.
    """
    ro, ri = np.array(shaft.outer_radius), np.array(shaft.inner_radius)
    if shaft.beam != "timoshenko":
        return np.zeros(shaft.n_elements)
    mat = shaft.material
    kappa = gt.shear_coefficient(mat.nu, ri / ro) if shaft.shear_coefficient is None else shaft.shear_coefficient
    kGA = kappa * mat.E / (2 * (1 + mat.nu)) * np.pi * (ro**2 - ri**2)
    EI = _section(ro, ri, mat)[0] if EI is None else np.asarray(EI, dtype=float)
    return 12 * EI / (kGA * shaft.lengths**2)


def _elements(shaft):
    """The element functions of the shaft's beam theory: ``(stiffness, mass, gyroscopic)`` of ``(L, value, phi)``."""
    if shaft.beam == "timoshenko":
        return (gt.shaft_stiffness, lambda L, mu, rId, phi: gt.shaft_translational_mass(L, mu, phi)
                + gt.shaft_rotary_inertia(L, rId, phi), gt.shaft_gyroscopic)
    return (lambda L, EI, phi: gb.shaft_stiffness(L, EI),
            lambda L, mu, rId, phi: gb.shaft_translational_mass(L, mu) + gb.shaft_rotary_inertia(L, rId),
            lambda L, rIp, phi: gb.shaft_gyroscopic(L, rIp))


def assemble(model: RotorModel, stiffness_model="contracted", **stiffness_options) -> AssembledRotor:
    """Assemble ``model`` under a sleeve stiffness model.

    Parameters
    ----------
    model : RotorModel
    stiffness_model : str
        How the fitted sleeves stiffen their span (see :mod:`msds.fit`):
        ``"shaft"`` (sleeve as mass only), ``"bonded"``, ``"partial"``,
        ``"contracted"`` (default: the consistent effect of the fit) or
        ``"literal"`` (Eq. 13 as printed).
    **stiffness_options
        ``interference``, ``eta``, ``section``, ``units``, ``reading``: see
        :func:`sleeve_stiffness`.

    Returns
    -------
    AssembledRotor
    """
    if not isinstance(model, RotorModel):
        raise v.ParameterError(f"model must be a RotorModel, got {type(model).__name__}")
    names = tuple(s.name for s in model.shafts)
    offsets, k = [], 0
    for s in model.shafts:
        offsets.append(k)
        k += len(s.nodes)
    dofs = DofMap(names, tuple(offsets), k)
    n = dofs.n_dof
    M = np.zeros((n, n))
    K_base = np.zeros((n, n))
    K_bear = np.zeros((n, n))
    C = np.zeros((n, n))
    G = np.zeros((len(names), n, n))
    ki = sleeve_stiffness(model, stiffness_model, **stiffness_options)
    K_sl = np.zeros((len(model.sleeves), n, n))
    span_of = {}
    for j, s in enumerate(model.sleeves):
        for e in model.sleeve_elements(s):
            if (s.shaft, e) in span_of:
                raise v.ParameterError(f"sleeves {model.sleeves[span_of[(s.shaft, e)]].name!r} and {s.name!r} "
                                       f"overlap on element {e} of shaft {s.shaft!r}")
            span_of[(s.shaft, e)] = j

    # A Timoshenko element's shape functions depend on its shear parameter; in a sleeve span it is that of the
    # span's bending stiffness K_i with the shaft section's shear stiffness (a sleeve factor then scales the
    # whole element stiffness, Phi fixed at the nominal K_i).
    phi_of = {}
    for s in model.shafts:
        EI_e = _section(np.array(s.outer_radius), np.array(s.inner_radius), s.material)[0].copy()
        for (name, e), j in span_of.items():
            if name == s.name:
                EI_e[e] = ki[j]
        phi_of[s.name] = shear_parameter(s, EI_e)
    for si, s in enumerate(model.shafts):
        ro, ri = np.array(s.outer_radius), np.array(s.inner_radius)
        EI, mu, rId = _section(ro, ri, s.material)
        L = s.lengths
        stiff, mass, gyro = _elements(s)
        phi = phi_of[s.name]
        Ke = stiff(L, EI, shear_parameter(s))
        Me = mass(L, mu, rId, phi)
        Ge = gyro(L, 2 * rId, phi)
        for e in range(s.n_elements):
            g0 = NDOF_NODE * (offsets[si] + e)
            sl = slice(g0, g0 + 2 * NDOF_NODE)
            M[sl, sl] += Me[e]
            G[si, sl, sl] += Ge[e]
            j = span_of.get((s.name, e))
            if j is None:
                K_base[sl, sl] += Ke[e]
            else:
                K_sl[j, sl, sl] += stiff(L[e], ki[j], phi[e])

    for d in model.discs:
        g0 = dofs.dof(d.shaft, d.node, 0)
        sl = slice(g0, g0 + NDOF_NODE)
        M[sl, sl] += gb.disc_mass(d.mass, d.Id)
        G[names.index(d.shaft), sl, sl] += gb.disc_gyroscopic(d.Ip)

    # A sleeve spanning its own extent has its mass and inertia distributed over it as an annular beam
    # of its material (consistent mass, rotary and polar inertia: the ring's mass, diametral inertia
    # about its centre and polar inertia exactly, wherever the AMB node is); a sleeve whose stiffness
    # span is wider than itself is a rigid ring at its node.
    for s in model.sleeves:
        sh = model.shaft(s.shaft)
        si = names.index(s.shaft)
        if not s.distributed:
            m, Id, Ip = s.ring(sh.outer_radius[model.sleeve_elements(s)[0]])
            g0 = dofs.dof(s.shaft, s.node, 0)
            sl = slice(g0, g0 + NDOF_NODE)
            M[sl, sl] += gb.disc_mass(m, Id)
            G[si, sl, sl] += gb.disc_gyroscopic(Ip)
            continue
        _, mass, gyro = _elements(sh)
        for e in model.sleeve_elements(s):
            _, mu, rId = _section(np.array(s.outer_radius), np.array(sh.outer_radius[e]), s.material)
            L = sh.lengths[e]
            g0 = NDOF_NODE * (offsets[si] + e)
            sl = slice(g0, g0 + 2 * NDOF_NODE)
            M[sl, sl] += mass(L, mu, rId, phi_of[sh.name][e])
            G[si, sl, sl] += gyro(L, 2 * rId, phi_of[sh.name][e])

    for b in model.bearings:
        if isinstance(b, ShaftBearing):
            for comp in (0, 1):
                ia, ib = dofs.dof(b.shaft_a, b.node_a, comp), dofs.dof(b.shaft_b, b.node_b, comp)
                for mat, val in ((K_bear, b.k), (C, b.c)):
                    mat[ia, ia] += val
                    mat[ib, ib] += val
                    mat[ia, ib] -= val
                    mat[ib, ia] -= val
        else:
            Kb, Cb = b.coefficients()
            ix = [dofs.dof(b.shaft, b.node, 0), dofs.dof(b.shaft, b.node, 1)]
            K_bear[np.ix_(ix, ix)] += Kb
            C[np.ix_(ix, ix)] += Cb
    K_base += K_bear

    node_z = np.concatenate([np.asarray(s.nodes) for s in model.shafts])
    disc_dofs = np.array([[dofs.dof(d.shaft, d.node, 0), dofs.dof(d.shaft, d.node, 1)] for d in model.discs],
                         dtype=int).reshape(-1, 2)
    return AssembledRotor(
        M=M, K_base=K_base, K_sleeves=K_sl, K_bearings=K_bear, C=C, G=G,
        speed_ratios=np.array([s.speed_ratio for s in model.shafts]), dofs=dofs, node_z=node_z,
        disc_dofs=disc_dofs, disc_names=tuple(d.name for d in model.discs),
        disc_mass=np.array([d.mass for d in model.discs]), sleeve_names=tuple(s.name for s in model.sleeves),
        sleeve_K_i=np.asarray(ki, dtype=float), stiffness_model=stiffness_model, model=model,
    )
