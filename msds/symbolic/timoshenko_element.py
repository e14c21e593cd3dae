r"""Timoshenko rotor element: shear deformation and rotary inertia, with gyroscopics (SymPy only).

DOFs and signs are those of :mod:`msds.symbolic.beam_element`: each node carries
``[x, y, theta_x, theta_y]`` and the element vector is
``[x1, y1, tx1, ty1, x2, y2, tx2, ty2]``.  In a Timoshenko beam the rotations are those
of the cross section, no longer the slopes of the axis: in the plane XOZ the pair is
``(x, psi_x)`` with :math:`\psi_x = \theta_y` and the shear strain
:math:`\gamma_x = x' - \theta_y`; in YOZ the pair is ``(y, psi_y)`` with
:math:`\psi_y = -\theta_x` and :math:`\gamma_y = y' + \theta_x` (for an Euler-Bernoulli
beam :math:`\gamma = 0` and the two conventions coincide).

Shape functions
---------------
Interdependent interpolation (Friswell, Penny, Garvey and Lees 2010, Sec. 5.4.2; Nelson
1980): in each plane the deflection ``w`` is cubic and the section rotation :math:`\psi`
quadratic, and together they solve the homogeneous static equations of the element,

.. math::

    EI\,\psi'' + \kappa G A\,(w' - \psi) = 0, \qquad \big(\kappa G A\,(w' - \psi)\big)' = 0,

for the four nodal values :math:`(w_1, \psi_1, w_2, \psi_2)`.  With the shear parameter

.. math::

    \Phi = \frac{12\,EI}{\kappa G A\,L^2}

the derivation below solves these conditions for the seven polynomial coefficients, so no
shape function is typed in; :math:`\Phi = 0` recovers the cubic Hermite functions of the
Euler-Bernoulli element.

Energies
--------
.. math::

    U = \tfrac12\int_0^L \big[EI(\psi_x'^2 + \psi_y'^2) + \kappa GA(\gamma_x^2 + \gamma_y^2)\big]dz,\qquad
    T = \tfrac12\int_0^L \big[\mu(\dot x^2 + \dot y^2) + \rho I_d(\dot\theta_x^2 + \dot\theta_y^2)\big]dz
        + \Omega\int_0^L \rho I_p\,\dot\theta_x\theta_y\,dz,

with :math:`\kappa GA = 12 EI/(\Phi L^2)`, so every matrix is a function of ``L``, ``Phi``
and one section property (``EI``, ``mu``, ``rho_Id`` or ``rho_Ip``).
"""

from __future__ import annotations

import sympy as sp

from .beam_element import DOF_NAMES, _quadratic_form_matrix

__all__ = ["symbols", "shape_functions", "field_interpolation", "stiffness_matrix", "translational_mass_matrix",
           "rotary_inertia_matrix", "gyroscopic_matrix", "element_matrices", "shear_coefficient_cowper"]


def symbols():
    """SymPy symbols of the derivation: those of :func:`msds.symbolic.beam_element.symbols` plus ``Phi``.

    ``Phi`` is the shear parameter :math:`12 EI/(\\kappa G A L^2)` (dimensionless, >= 0).
    """
    z, L = sp.symbols("z L", positive=True)
    EI, mu, rId, rIp = sp.symbols("EI mu rho_Id rho_Ip", positive=True)
    Phi = sp.Symbol("Phi", nonnegative=True)
    q = sp.symbols(" ".join(DOF_NAMES), real=True)
    return {"z": z, "L": L, "EI": EI, "mu": mu, "rId": rId, "rIp": rIp, "Phi": Phi, "q": q}


def shape_functions(z, L, Phi):
    r"""``(Nw, Npsi)``: deflection and rotation shape functions, each a 4-vector over ``(w1, psi1, w2, psi2)``.

    Solved from the static Timoshenko equations (see the module docstring): ``w`` cubic, ``psi``
    quadratic, :math:`w' - \psi` constant and :math:`EI\psi'' + \kappa GA(w' - \psi) = 0`, with
    :math:`\kappa GA = 12EI/(\Phi L^2)`, i.e. :math:`\Phi L^2\psi'' + 12(w' - \psi) = 0`.
    """
    a = sp.symbols("a0:4")
    b = sp.symbols("b0:3")
    w = sum(ai * z**i for i, ai in enumerate(a))
    psi = sum(bi * z**i for i, bi in enumerate(b))
    gamma = sp.expand(sp.diff(w, z) - psi)
    eq_static = sp.Poly(sp.expand(Phi * L**2 * sp.diff(psi, z, 2) + 12 * gamma), z).all_coeffs()
    eq_const = sp.Poly(gamma, z).all_coeffs()[:-1]  # gamma' = 0: all but the constant coefficient vanish
    Nw, Npsi = [], []
    for k in range(4):
        t = [0, 0, 0, 0]
        t[k] = 1
        nodal = [w.subs(z, 0) - t[0], psi.subs(z, 0) - t[1], w.subs(z, L) - t[2], psi.subs(z, L) - t[3]]
        sol = sp.solve(list(eq_static) + list(eq_const) + nodal, list(a) + list(b), dict=True)[0]
        Nw.append(sp.factor(w.subs(sol)))
        Npsi.append(sp.factor(psi.subs(sol)))
    return sp.Matrix(Nw), sp.Matrix(Npsi)


def field_interpolation(z, L, Phi, q):
    """``(x, y, theta_x, theta_y)`` along the element: deflections and section rotations.

    XOZ uses ``(x, theta_y)`` as ``(w, psi)``; YOZ uses ``(y, -theta_x)``.
    """
    Nw, Np = shape_functions(z, L, Phi)
    qx, qy = _plane_dofs(q)
    return (Nw.T * qx)[0], (Nw.T * qy)[0], -(Np.T * qy)[0], (Np.T * qx)[0]


def _plane_dofs(q):
    """The two planes' ``(w1, psi1, w2, psi2)`` from the element DOFs: XOZ ``(x, theta_y)``, YOZ ``(y, -theta_x)``."""
    x1, y1, tx1, ty1, x2, y2, tx2, ty2 = q
    return sp.Matrix([x1, ty1, x2, ty2]), sp.Matrix([y1, -tx1, y2, -tx2])


def _plane_maps():
    """``(Px, Py)``, 4x8 with ``Px q = (x1, ty1, x2, ty2)`` and ``Py q = (y1, -tx1, y2, -tx2)``."""
    s = symbols()
    qx, qy = _plane_dofs(s["q"])
    return (sp.Matrix(4, 8, lambda i, j: sp.diff(qx[i], s["q"][j])),
            sp.Matrix(4, 8, lambda i, j: sp.diff(qy[i], s["q"][j])))


def _gram(f, g, z, L):
    """``int_0^L f g^T dz`` (4x4) for vectors of polynomials in ``z`` (entry by entry, as polynomials)."""
    return sp.Matrix(4, 4, lambda i, j: sp.Poly(sp.expand(f[i] * g[j]), z).integrate().as_expr().subs(z, L))


def _simplify(A):
    return A.applyfunc(lambda e: sp.factor(sp.cancel(e)))


def _plane_matrices():
    r"""Per-plane 4x4 matrices over ``(w1, psi1, w2, psi2)``, from the energy densities:
    ``K`` from :math:`EI\psi'^2 + \kappa GA\gamma^2`, ``M_T`` from :math:`\mu w^2`, ``R`` from :math:`\psi^2`
    (times ``rho_Id`` or ``rho_Ip``)."""
    s = symbols()
    z, L, Phi, EI = s["z"], s["L"], s["Phi"], s["EI"]
    Nw, Np = shape_functions(z, L, Phi)
    # Clear the common denominator (1 + Phi) so that every integrand is a polynomial in z.
    c = 1 + Phi
    Nw_, Np_ = (sp.expand(Nw * c).applyfunc(sp.cancel), sp.expand(Np * c).applyfunc(sp.cancel))
    dNp = Np_.diff(z)
    gam = (Nw_.diff(z) - Np_).applyfunc(sp.cancel)  # (1 + Phi) times the shear strain of each shape function
    # kGA gamma^2 = 12 EI/(Phi L^2) gamma^2 and gamma is proportional to Phi: divide it out exactly.
    gam_over_phi = gam.applyfunc(lambda e: sp.cancel(e / Phi))
    K = (EI * _gram(dNp, dNp, z, L) + 12 * EI * Phi / L**2 * _gram(gam_over_phi, gam_over_phi, z, L)) / c**2
    MT = s["mu"] * _gram(Nw_, Nw_, z, L) / c**2
    R = _gram(Np_, Np_, z, L) / c**2
    return _simplify(K), _simplify(MT), _simplify(R)


def stiffness_matrix():
    r"""Bending and shear stiffness from :math:`U` of the module docstring (8x8)."""
    K, _, _ = _plane_matrices()
    Px, Py = _plane_maps()
    return _simplify(Px.T * K * Px + Py.T * K * Py)


def translational_mass_matrix():
    r"""Consistent translational mass from :math:`\tfrac12\int\mu(\dot x^2+\dot y^2)dz` (8x8)."""
    _, MT, _ = _plane_matrices()
    Px, Py = _plane_maps()
    return _simplify(Px.T * MT * Px + Py.T * MT * Py)


def rotary_inertia_matrix():
    r"""Rotary inertia from :math:`\tfrac12\int\rho I_d(\dot\theta_x^2+\dot\theta_y^2)dz` (8x8)."""
    _, _, R = _plane_matrices()
    Px, Py = _plane_maps()
    rId = symbols()["rId"]
    return _simplify(rId * (Px.T * R * Px + Py.T * R * Py))


def gyroscopic_matrix():
    r"""Gyroscopic matrix per unit spin, ``G = B - B^T`` from :math:`\Omega\int\rho I_p\dot\theta_x\theta_y dz`.

    With :math:`\theta_y = N_\psi^T P_x q` and :math:`\theta_x = -N_\psi^T P_y q` the term is
    :math:`-\dot q^T P_y^T R P_x q\,\rho I_p`, so :math:`B = -\rho I_p P_y^T R P_x`.
    """
    _, _, R = _plane_matrices()
    Px, Py = _plane_maps()
    B = -symbols()["rIp"] * (Py.T * R * Px)
    return _simplify(B - B.T)


def element_matrices():
    """All four element matrices as a dict ``{"K", "M_T", "M_R", "G"}`` in the symbols of :func:`symbols`.

    The same as the four functions above, with the per-plane integrals done once.
    """
    K, MT, R = _plane_matrices()
    Px, Py = _plane_maps()
    s = symbols()
    B = -s["rIp"] * (Py.T * R * Px)
    return {"K": _simplify(Px.T * K * Px + Py.T * K * Py), "M_T": _simplify(Px.T * MT * Px + Py.T * MT * Py),
            "M_R": _simplify(s["rId"] * (Px.T * R * Px + Py.T * R * Py)), "G": _simplify(B - B.T)}


def shear_coefficient_cowper():
    r"""Cowper's (1966) shear coefficient of a hollow circular section, in ``nu`` and ``m = r_i / r_o``.

    .. math::

        \kappa = \frac{6(1+\nu)(1+m^2)^2}{(7+6\nu)(1+m^2)^2 + (20+12\nu)m^2}

    (a published formula, not derived here: 6(1+nu)/(7+6nu) for a solid section, about 0.5 for a thin tube).
    """
    nu, m = sp.symbols("nu m", real=True)
    return 6 * (1 + nu) * (1 + m**2) ** 2 / ((7 + 6 * nu) * (1 + m**2) ** 2 + (20 + 12 * nu) * m**2)
