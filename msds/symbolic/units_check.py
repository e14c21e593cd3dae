r"""Dimensional analysis of the paper's Eq. (13), with :mod:`sympy.physics.units`.

The paper's stiffness coefficient is :math:`K_i = EI + \pi b \sigma u_o`.  We
substitute quantities carrying units and ask SymPy for the dimension of each
term: :math:`EI` is a force times a length squared (N m^2), whereas
:math:`\pi b \sigma u_o` is a force (N).  The sum therefore depends on the
unit system in which it is evaluated, which :func:`unit_system_dependence`
demonstrates numerically.
"""

from __future__ import annotations

import sympy as sp
from sympy.physics import units as u
from sympy.physics.units.systems.si import dimsys_SI

__all__ = ["term_dimensions", "term_units", "unit_system_dependence"]


def _terms():
    E = sp.Symbol("E", positive=True) * u.pascal
    I = sp.Symbol("I", positive=True) * u.meter**4
    b = sp.Symbol("b", positive=True) * u.meter
    sigma = sp.Symbol("sigma", positive=True) * u.pascal
    u_o = sp.Symbol("u_o", positive=True) * u.meter
    return {"EI": E * I, "pi b sigma u_o": sp.pi * b * sigma * u_o}


def term_units():
    """Each Eq. (13) term expressed in base SI units (newton and metre).

    Returns
    -------
    dict
        ``{"EI": <N m^2 expression>, "pi b sigma u_o": <N expression>}``.
    """
    return {k: u.convert_to(v, [u.newton, u.meter]) for k, v in _terms().items()}


def term_dimensions():
    """Dimensional dependencies of each term, e.g. ``{mass: 1, length: 3, time: -2}`` for EI."""
    out = {}
    for k, v in _terms().items():
        # Keep only the unit factors: numeric symbols and pi carry no dimension.
        unit_part = sp.Mul(*[f for f in sp.Mul.make_args(v) if f.atoms(u.Quantity)])
        dim = u.si.SI.get_dimensional_expr(unit_part)
        deps = dimsys_SI.get_dimensional_dependencies(dim)
        out[k] = {str(key.name): int(val) for key, val in deps.items()}
    return out


def unit_system_dependence(EI_SI, prestress_SI):
    """The relative change Eq. (13) gives to EI in SI and in mm-N-MPa units.

    Parameters
    ----------
    EI_SI : float
        Bending stiffness, N m^2.
    prestress_SI : float
        The term pi b sigma u_o evaluated in SI, N.

    Returns
    -------
    dict
        ``{"SI": prestress/EI, "mm-N-MPa": ...}``: in mm-N-MPa, EI is 1e6
        times larger as a number (N mm^2) while pi b sigma u_o keeps its
        number (N), so the relative change shrinks by 1e6.
    """
    return {"SI": prestress_SI / EI_SI, "mm-N-MPa": prestress_SI / (EI_SI * 1e6)}
