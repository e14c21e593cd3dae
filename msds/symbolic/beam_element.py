r"""Euler-Bernoulli rotor element from Hermite shape functions (SymPy only).

DOF order and sign convention (used everywhere in msds)
--------------------------------------------------------
Each node carries four DOFs, in this order::

    [x, y, theta_x, theta_y]

with the shaft axis along +z and the spin vector along +z (counter-clockwise
seen from +z).  ``theta_x`` and ``theta_y`` are small rotations of the cross
section about +x and +y (right-hand rule).  A rotation about +y tilts the
axis towards +x and a rotation about +x tilts it towards -y, so the slopes are

.. math::

    \theta_y = \frac{\partial x}{\partial z}, \qquad
    \theta_x = -\frac{\partial y}{\partial z}.

The paper's split planes (Eq. 1) are ``q1 = [x, theta_y]`` (XOZ) and
``q2 = [y, -theta_x]`` (YOZ); in both planes the pair is (deflection, slope),
so one Hermite interpolation serves both.

The element DOF vector is ``[x1, y1, tx1, ty1, x2, y2, tx2, ty2]``.  With
this convention the equation of motion is

.. math::

    M \ddot q + (C + \Omega G) \dot q + K q = f,

where ``G`` is skew-symmetric and follows from the kinetic energy term
:math:`\Omega \int \rho I_p\, \dot\theta_x \theta_y \, dz` (see
:func:`gyroscopic_matrix`).  A rigid disc then obeys
:math:`I_d \ddot\theta_x + I_p \Omega \dot\theta_y = M_x` and
:math:`I_d \ddot\theta_y - I_p \Omega \dot\theta_x = M_y`, which makes the
forward conical whirl frequency tend to :math:`(I_p/I_d)\,\Omega`.

All matrices are derived from energies, never typed in.
"""

from __future__ import annotations

import sympy as sp

__all__ = [
    "DOF_NAMES",
    "symbols",
    "hermite_shape_functions",
    "field_interpolation",
    "stiffness_matrix",
    "translational_mass_matrix",
    "rotary_inertia_matrix",
    "gyroscopic_matrix",
    "element_matrices",
    "disc_matrices",
]

#: Element DOF names in order.
DOF_NAMES = ("x1", "y1", "theta_x1", "theta_y1", "x2", "y2", "theta_x2", "theta_y2")


def symbols():
    """Return the SymPy symbols used by the element derivation.

    Returns
    -------
    dict
        ``z`` (axial coordinate, m), ``L`` (element length, m), ``EI``
        (bending stiffness, N m^2), ``mu`` (mass per length rho*A, kg/m),
        ``rId`` (diametral inertia per length rho*I, kg m), ``rIp`` (polar
        inertia per length, kg m) and ``q`` (the 8 element DOFs).
    """
    z, L = sp.symbols("z L", positive=True)
    EI, mu, rId, rIp = sp.symbols("EI mu rho_Id rho_Ip", positive=True)
    q = sp.symbols(" ".join(DOF_NAMES), real=True)
    return {"z": z, "L": L, "EI": EI, "mu": mu, "rId": rId, "rIp": rIp, "q": q}


def hermite_shape_functions(z, L):
    r"""Cubic Hermite shape functions on ``0 <= z <= L``.

    ``w(z) = N1 w1 + N2 w1' + N3 w2 + N4 w2'`` interpolates deflection and
    slope at both ends exactly.  Derived by solving the 4x4 interpolation
    conditions for a cubic, so no formula is typed in.
    """
    c = sp.symbols("c0:4")
    w = sum(ci * z**i for i, ci in enumerate(c))
    dw = sp.diff(w, z)
    funcs = []
    for k in range(4):
        targets = [0, 0, 0, 0]
        targets[k] = 1
        eqs = [
            sp.Eq(w.subs(z, 0), targets[0]),
            sp.Eq(dw.subs(z, 0), targets[1]),
            sp.Eq(w.subs(z, L), targets[2]),
            sp.Eq(dw.subs(z, L), targets[3]),
        ]
        sol = sp.solve(eqs, c, dict=True)[0]
        funcs.append(sp.expand(w.subs(sol)))
    return sp.Matrix(funcs)


def field_interpolation(z, L, q):
    """Return ``(x, y, theta_x, theta_y)`` along the element as SymPy expressions.

    ``x`` uses the XOZ pair ``(x, theta_y)``; ``y`` uses the YOZ pair
    ``(y, -theta_x)`` (slope ``dy/dz = -theta_x``).
    """
    N = hermite_shape_functions(z, L)
    x1, y1, tx1, ty1, x2, y2, tx2, ty2 = q
    x = (N.T * sp.Matrix([x1, ty1, x2, ty2]))[0]
    y = (N.T * sp.Matrix([y1, -tx1, y2, -tx2]))[0]
    theta_y = sp.diff(x, z)
    theta_x = -sp.diff(y, z)
    return x, y, theta_x, theta_y


def _quadratic_form_matrix(energy, q):
    """Symmetric matrix A with energy = 1/2 q^T A q (energy quadratic in q)."""
    return sp.Matrix(len(q), len(q), lambda i, j: sp.diff(energy, q[i], q[j]))


def stiffness_matrix():
    r"""Bending stiffness from :math:`U = \tfrac12\int_0^L EI\,(x''^2 + y''^2)\,dz`."""
    s = symbols()
    z, L, q = s["z"], s["L"], s["q"]
    x, y, _, _ = field_interpolation(z, L, q)
    U = sp.Rational(1, 2) * s["EI"] * sp.integrate(sp.diff(x, z, 2) ** 2 + sp.diff(y, z, 2) ** 2, (z, 0, L))
    return sp.simplify(_quadratic_form_matrix(U, q))


def translational_mass_matrix():
    r"""Consistent mass from :math:`T = \tfrac12\int_0^L \mu (\dot x^2 + \dot y^2)\,dz`."""
    s = symbols()
    z, L, q = s["z"], s["L"], s["q"]
    x, y, _, _ = field_interpolation(z, L, q)
    T = sp.Rational(1, 2) * s["mu"] * sp.integrate(x**2 + y**2, (z, 0, L))
    return sp.simplify(_quadratic_form_matrix(T, q))


def rotary_inertia_matrix():
    r"""Rotary inertia from :math:`T = \tfrac12\int_0^L \rho I_d(\dot\theta_x^2 + \dot\theta_y^2)\,dz`."""
    s = symbols()
    z, L, q = s["z"], s["L"], s["q"]
    _, _, tx, ty = field_interpolation(z, L, q)
    T = sp.Rational(1, 2) * s["rId"] * sp.integrate(tx**2 + ty**2, (z, 0, L))
    return sp.simplify(_quadratic_form_matrix(T, q))


def gyroscopic_matrix():
    r"""Gyroscopic matrix per unit spin speed (skew-symmetric).

    The spin adds :math:`\Omega \int_0^L \rho I_p\,\dot\theta_x\,\theta_y\,dz
    = \Omega\,\dot q^T B q` to the Lagrangian.  Lagrange's equations turn it
    into :math:`\Omega (B - B^T)\dot q`, so ``G = B - B^T``.
    """
    s = symbols()
    z, L, q = s["z"], s["L"], s["q"]
    qd = sp.symbols(" ".join(n + "_dot" for n in DOF_NAMES), real=True)
    _, _, tx, ty = field_interpolation(z, L, q)
    txd = tx.subs(dict(zip(q, qd)), simultaneous=True)
    term = s["rIp"] * sp.integrate(sp.expand(txd * ty), (z, 0, L))
    B = sp.Matrix(8, 8, lambda i, j: sp.diff(term, qd[i], q[j]))
    return sp.simplify(B - B.T)


def element_matrices():
    """All four element matrices as a dict ``{"K", "M_T", "M_R", "G"}``."""
    return {
        "K": stiffness_matrix(),
        "M_T": translational_mass_matrix(),
        "M_R": rotary_inertia_matrix(),
        "G": gyroscopic_matrix(),
    }


def disc_matrices():
    r"""Rigid disc at a node: mass, and gyroscopic matrix per unit spin (4x4).

    From :math:`T = \tfrac12 m(\dot x^2+\dot y^2) + \tfrac12 I_d(\dot\theta_x^2
    + \dot\theta_y^2) + \Omega I_p \dot\theta_x \theta_y`, node DOFs
    ``[x, y, theta_x, theta_y]``.  Returns ``{"M": ..., "G": ...}`` in the
    symbols ``m``, ``I_d``, ``I_p``.
    """
    m, Id, Ip = sp.symbols("m I_d I_p", positive=True)
    q = sp.symbols("x y theta_x theta_y", real=True)
    qd = sp.symbols("x_dot y_dot theta_x_dot theta_y_dot", real=True)
    T = sp.Rational(1, 2) * (m * (qd[0] ** 2 + qd[1] ** 2) + Id * (qd[2] ** 2 + qd[3] ** 2))
    M = _quadratic_form_matrix(T, qd)
    B = sp.Matrix(4, 4, lambda i, j: sp.diff(Ip * qd[2] * q[3], qd[i], q[j]))
    return {"M": M, "G": B - B.T}
