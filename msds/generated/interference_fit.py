"""Generated from msds/symbolic/interference_fit.py by ``python -m msds.symbolic.codegen``. Do not edit.

Every function broadcasts over leading batch axes: pass arrays of shape
``(...)`` for any argument and get results of shape ``(...)`` (scalars) or
``(..., n, n)`` (matrices).
"""

# fmt: off
import numpy as np

__all__ = ["contact_pressure", "shaft_radial_stress", "shaft_hoop_stress", "shaft_radial_displacement", "sleeve_radial_displacement", "sleeve_radial_stress", "sleeve_hoop_stress", "stiffness_shaft", "stiffness_sleeve", "stiffness_bonded", "stiffness_partial", "stiffness_contracted", "stiffness_literal", "stiffness_literal_pi4", "stiffness_prestress"]


def contact_pressure(delta, a, b, c, E1, nu1, E2, nu2):
    r"""Contact pressure of the shrink fit (Eq. 5 with radii and radial interference).

    From :math:`u_{sleeve}(b) - u_{shaft}(b) = \delta` with plane-stress Lame fields.

    Parameters
    ----------
    delta : array_like
        Radial interference, m (> 0).
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    E1 : array_like
        Shaft Young's modulus, Pa.
    nu1 : array_like
        Shaft Poisson ratio, -.
    E2 : array_like
        Sleeve Young's modulus, Pa.
    nu2 : array_like
        Sleeve Poisson ratio, -.

    Returns
    -------
    ndarray
        Pa (> 0).
    """
    delta = np.asarray(delta, dtype=float)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    nu1 = np.asarray(nu1, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    nu2 = np.asarray(nu2, dtype=float)
    delta, a, b, c, E1, nu1, E2, nu2 = np.broadcast_arrays(delta, a, b, c, E1, nu1, E2, nu2)
    return delta/(b*(nu2 + (b**2 + c**2)/(-b**2 + c**2))/E2 + b*(-nu1 + (a**2 + b**2)/(-a**2 + b**2))/E1) + np.zeros_like(delta)


def shaft_radial_stress(a, b, P, r):
    r"""Signed radial stress in the shaft (Eq. 6, sign restored).

    :math:`\sigma_r = -\frac{P b^2}{b^2-a^2}(1 - a^2/r^2)`.

    Parameters
    ----------
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    P : array_like
        Contact pressure, Pa (> 0 in compression).
    r : array_like
        Radius, m.

    Returns
    -------
    ndarray
        Pa (<= 0: compression).
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    P = np.asarray(P, dtype=float)
    r = np.asarray(r, dtype=float)
    a, b, P, r = np.broadcast_arrays(a, b, P, r)
    return P*b**2*(-a**2 + r**2)/(r**2*(a**2 - b**2)) + np.zeros_like(a)


def shaft_hoop_stress(a, b, P, r):
    r"""Signed hoop stress in the shaft.

    :math:`\sigma_\theta = -\frac{P b^2}{b^2-a^2}(1 + a^2/r^2)`.

    Parameters
    ----------
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    P : array_like
        Contact pressure, Pa (> 0 in compression).
    r : array_like
        Radius, m.

    Returns
    -------
    ndarray
        Pa (< 0).
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    P = np.asarray(P, dtype=float)
    r = np.asarray(r, dtype=float)
    a, b, P, r = np.broadcast_arrays(a, b, P, r)
    return P*b**2*(a**2 + r**2)/(r**2*(a**2 - b**2)) + np.zeros_like(a)


def shaft_radial_displacement(a, b, E1, nu1, P, r):
    r"""Signed radial displacement of the shaft (Eq. 6-7, sign restored).

    :math:`u = \frac{r}{E_1}(\sigma_\theta - \nu_1 \sigma_r)`.

    Parameters
    ----------
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    E1 : array_like
        Shaft Young's modulus, Pa.
    nu1 : array_like
        Shaft Poisson ratio, -.
    P : array_like
        Contact pressure, Pa (> 0 in compression).
    r : array_like
        Radius, m.

    Returns
    -------
    ndarray
        m (< 0: contraction).
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    nu1 = np.asarray(nu1, dtype=float)
    P = np.asarray(P, dtype=float)
    r = np.asarray(r, dtype=float)
    a, b, E1, nu1, P, r = np.broadcast_arrays(a, b, E1, nu1, P, r)
    return P*b**2*(a**2 + nu1*(a**2 - r**2) + r**2)/(E1*r*(a**2 - b**2)) + np.zeros_like(a)


def sleeve_radial_displacement(b, c, E2, nu2, P, r):
    r"""Signed radial displacement of the sleeve.

    :math:`u = \frac{r}{E_2}(\sigma_\theta - \nu_2 \sigma_r)`.

    Parameters
    ----------
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    E2 : array_like
        Sleeve Young's modulus, Pa.
    nu2 : array_like
        Sleeve Poisson ratio, -.
    P : array_like
        Contact pressure, Pa (> 0 in compression).
    r : array_like
        Radius, m.

    Returns
    -------
    ndarray
        m (> 0: expansion).
    """
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    nu2 = np.asarray(nu2, dtype=float)
    P = np.asarray(P, dtype=float)
    r = np.asarray(r, dtype=float)
    b, c, E2, nu2, P, r = np.broadcast_arrays(b, c, E2, nu2, P, r)
    return P*b**2*(-c**2 - nu2*(c**2 - r**2) - r**2)/(E2*r*(b**2 - c**2)) + np.zeros_like(b)


def sleeve_radial_stress(b, c, P, r):
    r"""Signed radial stress in the sleeve.

    :math:`\sigma_r = \frac{P b^2}{c^2-b^2}(1 - c^2/r^2)`.

    Parameters
    ----------
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    P : array_like
        Contact pressure, Pa (> 0 in compression).
    r : array_like
        Radius, m.

    Returns
    -------
    ndarray
        Pa (<= 0: compression).
    """
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    P = np.asarray(P, dtype=float)
    r = np.asarray(r, dtype=float)
    b, c, P, r = np.broadcast_arrays(b, c, P, r)
    return P*b**2*(c**2 - r**2)/(r**2*(b**2 - c**2)) + np.zeros_like(b)


def sleeve_hoop_stress(b, c, P, r):
    r"""Signed hoop stress in the sleeve.

    :math:`\sigma_\theta = \frac{P b^2}{c^2-b^2}(1 + c^2/r^2)`.

    Parameters
    ----------
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    P : array_like
        Contact pressure, Pa (> 0 in compression).
    r : array_like
        Radius, m.

    Returns
    -------
    ndarray
        Pa (> 0: tension).
    """
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    P = np.asarray(P, dtype=float)
    r = np.asarray(r, dtype=float)
    b, c, P, r = np.broadcast_arrays(b, c, P, r)
    return P*b**2*(-c**2 - r**2)/(r**2*(b**2 - c**2)) + np.zeros_like(b)


def stiffness_shaft(a, b, E1):
    r"""Bending-stiffness coefficient K_i, model ``shaft``.

    Shaft section only, E1 pi/4 (b^4 - a^4) (sleeve as mass).

    Parameters
    ----------
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    E1 : array_like
        Shaft Young's modulus, Pa.

    Returns
    -------
    ndarray
        N m^2.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    a, b, E1 = np.broadcast_arrays(a, b, E1)
    return (1/4)*E1*np.pi*(-a**4 + b**4) + np.zeros_like(a)


def stiffness_sleeve(b, c, E2):
    r"""Bending-stiffness coefficient K_i, model ``sleeve``.

    The sleeve's own section, E2 pi/4 (c^4 - b^4).

    Parameters
    ----------
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    E2 : array_like
        Sleeve Young's modulus, Pa.

    Returns
    -------
    ndarray
        N m^2.
    """
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    b, c, E2 = np.broadcast_arrays(b, c, E2)
    return (1/4)*E2*np.pi*(-b**4 + c**4) + np.zeros_like(b)


def stiffness_bonded(a, b, c, E1, E2):
    r"""Bending-stiffness coefficient K_i, model ``bonded``.

    Shaft and sleeve perfectly bonded, E1 I1 + E2 I2.

    Parameters
    ----------
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    E1 : array_like
        Shaft Young's modulus, Pa.
    E2 : array_like
        Sleeve Young's modulus, Pa.

    Returns
    -------
    ndarray
        N m^2.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    a, b, c, E1, E2 = np.broadcast_arrays(a, b, c, E1, E2)
    return (1/4)*E1*np.pi*(-a**4 + b**4) + (1/4)*E2*np.pi*(-b**4 + c**4) + np.zeros_like(a)


def stiffness_partial(a, b, c, E1, E2, eta):
    r"""Bending-stiffness coefficient K_i, model ``partial``.

    Partial composite, E1 I1 + eta E2 I2.

    Parameters
    ----------
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    E1 : array_like
        Shaft Young's modulus, Pa.
    E2 : array_like
        Sleeve Young's modulus, Pa.
    eta : array_like
        Partial-composite factor, 0 <= eta <= 1.

    Returns
    -------
    ndarray
        N m^2.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    eta = np.asarray(eta, dtype=float)
    a, b, c, E1, E2, eta = np.broadcast_arrays(a, b, c, E1, E2, eta)
    return (1/4)*E1*np.pi*(-a**4 + b**4) + (1/4)*E2*eta*np.pi*(-b**4 + c**4) + np.zeros_like(a)


def stiffness_contracted(delta, a, b, c, E1, nu1, E2, nu2):
    r"""Bending-stiffness coefficient K_i, model ``contracted``.

    Shaft section contracted by the fit, ``E1 pi/4 [(b+u_o)^4 - (a+u_i)^4]``.

    Parameters
    ----------
    delta : array_like
        Radial interference, m (> 0).
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    E1 : array_like
        Shaft Young's modulus, Pa.
    nu1 : array_like
        Shaft Poisson ratio, -.
    E2 : array_like
        Sleeve Young's modulus, Pa.
    nu2 : array_like
        Sleeve Poisson ratio, -.

    Returns
    -------
    ndarray
        N m^2.
    """
    delta = np.asarray(delta, dtype=float)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    nu1 = np.asarray(nu1, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    nu2 = np.asarray(nu2, dtype=float)
    delta, a, b, c, E1, nu1, E2, nu2 = np.broadcast_arrays(delta, a, b, c, E1, nu1, E2, nu2)
    P = delta/(b*(nu2 + (b**2 + c**2)/(-b**2 + c**2))/E2 + b*(-nu1 + (a**2 + b**2)/(-a**2 + b**2))/E1)
    u_o = P*b*(a**2 + b**2 + nu1*(a**2 - b**2))/(E1*(a**2 - b**2))
    u_i = 2*P*a*b**2/(E1*(a**2 - b**2))
    return (1/4)*E1*np.pi*(-(a + u_i)**4 + (b + u_o)**4) + np.zeros_like(delta)


def stiffness_literal(delta, a, b, c, E1, nu1, E2, nu2):
    r"""Bending-stiffness coefficient K_i, model ``literal``.

    Eq. (13) as printed: ``E1 pi/64 [(b-|u_o|)^4 - (a-|u_i|)^4] + pi b |sigma| |u_o|`` (dimensionally inconsistent).

    Parameters
    ----------
    delta : array_like
        Radial interference, m (> 0).
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    E1 : array_like
        Shaft Young's modulus, Pa.
    nu1 : array_like
        Shaft Poisson ratio, -.
    E2 : array_like
        Sleeve Young's modulus, Pa.
    nu2 : array_like
        Sleeve Poisson ratio, -.

    Returns
    -------
    ndarray
        The SI number of the sum, labelled N m^2 (dimensionally inconsistent).
    """
    delta = np.asarray(delta, dtype=float)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    nu1 = np.asarray(nu1, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    nu2 = np.asarray(nu2, dtype=float)
    delta, a, b, c, E1, nu1, E2, nu2 = np.broadcast_arrays(delta, a, b, c, E1, nu1, E2, nu2)
    P = delta/(b*(nu2 + (b**2 + c**2)/(-b**2 + c**2))/E2 + b*(-nu1 + (a**2 + b**2)/(-a**2 + b**2))/E1)
    u_o = P*b*(a**2 + b**2 + nu1*(a**2 - b**2))/(E1*(a**2 - b**2))
    u_i = 2*P*a*b**2/(E1*(a**2 - b**2))
    sigma_b = -P
    return (1/64)*E1*np.pi*(-(a + u_i)**4 + (b + u_o)**4) + b*np.pi*sigma_b*u_o + np.zeros_like(delta)


def stiffness_literal_pi4(delta, a, b, c, E1, nu1, E2, nu2):
    r"""Bending-stiffness coefficient K_i, model ``literal_pi4``.

    Eq. (13) with the pi/4 section: ``E1 I_contracted + pi b |sigma| |u_o|`` (dimensionally inconsistent).

    Parameters
    ----------
    delta : array_like
        Radial interference, m (> 0).
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    E1 : array_like
        Shaft Young's modulus, Pa.
    nu1 : array_like
        Shaft Poisson ratio, -.
    E2 : array_like
        Sleeve Young's modulus, Pa.
    nu2 : array_like
        Sleeve Poisson ratio, -.

    Returns
    -------
    ndarray
        The SI number of the sum, labelled N m^2 (dimensionally inconsistent).
    """
    delta = np.asarray(delta, dtype=float)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    nu1 = np.asarray(nu1, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    nu2 = np.asarray(nu2, dtype=float)
    delta, a, b, c, E1, nu1, E2, nu2 = np.broadcast_arrays(delta, a, b, c, E1, nu1, E2, nu2)
    P = delta/(b*(nu2 + (b**2 + c**2)/(-b**2 + c**2))/E2 + b*(-nu1 + (a**2 + b**2)/(-a**2 + b**2))/E1)
    u_o = P*b*(a**2 + b**2 + nu1*(a**2 - b**2))/(E1*(a**2 - b**2))
    u_i = 2*P*a*b**2/(E1*(a**2 - b**2))
    sigma_b = -P
    return (1/4)*E1*np.pi*(-(a + u_i)**4 + (b + u_o)**4) + b*np.pi*sigma_b*u_o + np.zeros_like(delta)


def stiffness_prestress(delta, a, b, c, E1, nu1, E2, nu2):
    r"""Bending-stiffness coefficient K_i, model ``prestress``.

    The term ``pi b |sigma_r(b)| |u_o|`` of Eq. (13) alone.

    Parameters
    ----------
    delta : array_like
        Radial interference, m (> 0).
    a : array_like
        Shaft bore radius, m (0 <= a < b).
    b : array_like
        Shaft outer (interface) radius, m.
    c : array_like
        Sleeve outer radius, m (> b).
    E1 : array_like
        Shaft Young's modulus, Pa.
    nu1 : array_like
        Shaft Poisson ratio, -.
    E2 : array_like
        Sleeve Young's modulus, Pa.
    nu2 : array_like
        Sleeve Poisson ratio, -.

    Returns
    -------
    ndarray
        N (a force, not N m^2).
    """
    delta = np.asarray(delta, dtype=float)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    nu1 = np.asarray(nu1, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    nu2 = np.asarray(nu2, dtype=float)
    delta, a, b, c, E1, nu1, E2, nu2 = np.broadcast_arrays(delta, a, b, c, E1, nu1, E2, nu2)
    P = delta/(b*(nu2 + (b**2 + c**2)/(-b**2 + c**2))/E2 + b*(-nu1 + (a**2 + b**2)/(-a**2 + b**2))/E1)
    u_o = P*b*(a**2 + b**2 + nu1*(a**2 - b**2))/(E1*(a**2 - b**2))
    sigma_b = -P
    return b*np.pi*sigma_b*u_o + np.zeros_like(delta)
