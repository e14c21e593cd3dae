"""Generated from msds/symbolic/rotating_fit.py by ``python -m msds.symbolic.codegen``. Do not edit.

Every function broadcasts over leading batch axes: pass arrays of shape
``(...)`` for any argument and get results of shape ``(...)`` (scalars) or
``(..., n, n)`` (matrices).
"""

# fmt: off
import numpy as np

__all__ = ["annulus_radial_stress", "annulus_hoop_stress", "annulus_radial_displacement", "contact_pressure", "interference_loss", "opening_speed"]


def annulus_radial_stress(r, r_in, r_out, p_in, p_out, omega, nu, rho):
    r"""Radial stress of a spinning plane-stress annulus with surface pressures.

    Lame with the body force :math:`\rho\omega^2 r`: :math:`\sigma_r(r_{in}) = -p_{in}`, :math:`\sigma_r(r_{out}) = -p_{out}`.

    Parameters
    ----------
    r : array_like
        Radius, m (r_in <= r <= r_out, > 0).
    r_in : array_like
        Inner radius, m (>= 0).
    r_out : array_like
        Outer radius, m.
    p_in : array_like
        Pressure on the inner surface, Pa (> 0 compresses).
    p_out : array_like
        Pressure on the outer surface, Pa.
    omega : array_like
        Spin speed, rad/s.
    nu : array_like
        Poisson ratio, -.
    rho : array_like
        Density, kg/m^3.

    Returns
    -------
    ndarray
        Pa (> 0 in tension).
    """
    r = np.asarray(r, dtype=float)
    r_in = np.asarray(r_in, dtype=float)
    r_out = np.asarray(r_out, dtype=float)
    p_in = np.asarray(p_in, dtype=float)
    p_out = np.asarray(p_out, dtype=float)
    omega = np.asarray(omega, dtype=float)
    nu = np.asarray(nu, dtype=float)
    rho = np.asarray(rho, dtype=float)
    r, r_in, r_out, p_in, p_out, omega, nu, rho = np.broadcast_arrays(r, r_in, r_out, p_in, p_out, omega, nu, rho)
    return -1/8*(nu*omega**2*r**4*r_in**2*rho - nu*omega**2*r**4*r_out**2*rho - nu*omega**2*r**2*r_in**4*rho + nu*omega**2*r**2*r_out**4*rho + nu*omega**2*r_in**4*r_out**2*rho - nu*omega**2*r_in**2*r_out**4*rho + 3*omega**2*r**4*r_in**2*rho - 3*omega**2*r**4*r_out**2*rho - 3*omega**2*r**2*r_in**4*rho + 3*omega**2*r**2*r_out**4*rho + 3*omega**2*r_in**4*r_out**2*rho - 3*omega**2*r_in**2*r_out**4*rho + 8*p_in*r**2*r_in**2 - 8*p_in*r_in**2*r_out**2 - 8*p_out*r**2*r_out**2 + 8*p_out*r_in**2*r_out**2)/(r**2*(r_in - r_out)*(r_in + r_out)) + np.zeros_like(r)


def annulus_hoop_stress(r, r_in, r_out, p_in, p_out, omega, nu, rho):
    r"""Hoop stress of a spinning plane-stress annulus with surface pressures.

    Lame with the body force :math:`\rho\omega^2 r`.

    Parameters
    ----------
    r : array_like
        Radius, m (r_in <= r <= r_out, > 0).
    r_in : array_like
        Inner radius, m (>= 0).
    r_out : array_like
        Outer radius, m.
    p_in : array_like
        Pressure on the inner surface, Pa (> 0 compresses).
    p_out : array_like
        Pressure on the outer surface, Pa.
    omega : array_like
        Spin speed, rad/s.
    nu : array_like
        Poisson ratio, -.
    rho : array_like
        Density, kg/m^3.

    Returns
    -------
    ndarray
        Pa (> 0 in tension).
    """
    r = np.asarray(r, dtype=float)
    r_in = np.asarray(r_in, dtype=float)
    r_out = np.asarray(r_out, dtype=float)
    p_in = np.asarray(p_in, dtype=float)
    p_out = np.asarray(p_out, dtype=float)
    omega = np.asarray(omega, dtype=float)
    nu = np.asarray(nu, dtype=float)
    rho = np.asarray(rho, dtype=float)
    r, r_in, r_out, p_in, p_out, omega, nu, rho = np.broadcast_arrays(r, r_in, r_out, p_in, p_out, omega, nu, rho)
    return -1/8*(3*nu*omega**2*r**4*r_in**2*rho - 3*nu*omega**2*r**4*r_out**2*rho - nu*omega**2*r**2*r_in**4*rho + nu*omega**2*r**2*r_out**4*rho - nu*omega**2*r_in**4*r_out**2*rho + nu*omega**2*r_in**2*r_out**4*rho + omega**2*r**4*r_in**2*rho - omega**2*r**4*r_out**2*rho - 3*omega**2*r**2*r_in**4*rho + 3*omega**2*r**2*r_out**4*rho - 3*omega**2*r_in**4*r_out**2*rho + 3*omega**2*r_in**2*r_out**4*rho + 8*p_in*r**2*r_in**2 + 8*p_in*r_in**2*r_out**2 - 8*p_out*r**2*r_out**2 - 8*p_out*r_in**2*r_out**2)/(r**2*(r_in - r_out)*(r_in + r_out)) + np.zeros_like(r)


def annulus_radial_displacement(r, r_in, r_out, p_in, p_out, omega, E, nu, rho):
    r"""Radial displacement of a spinning plane-stress annulus.

    :math:`u = C_1 r + C_2/r - (1-\nu^2)\rho\omega^2 r^3/(8E)`.

    Parameters
    ----------
    r : array_like
        Radius, m (r_in <= r <= r_out, > 0).
    r_in : array_like
        Inner radius, m (>= 0).
    r_out : array_like
        Outer radius, m.
    p_in : array_like
        Pressure on the inner surface, Pa (> 0 compresses).
    p_out : array_like
        Pressure on the outer surface, Pa.
    omega : array_like
        Spin speed, rad/s.
    E : array_like
        Young's modulus, Pa.
    nu : array_like
        Poisson ratio, -.
    rho : array_like
        Density, kg/m^3.

    Returns
    -------
    ndarray
        m (> 0 outwards).
    """
    r = np.asarray(r, dtype=float)
    r_in = np.asarray(r_in, dtype=float)
    r_out = np.asarray(r_out, dtype=float)
    p_in = np.asarray(p_in, dtype=float)
    p_out = np.asarray(p_out, dtype=float)
    omega = np.asarray(omega, dtype=float)
    E = np.asarray(E, dtype=float)
    nu = np.asarray(nu, dtype=float)
    rho = np.asarray(rho, dtype=float)
    r, r_in, r_out, p_in, p_out, omega, E, nu, rho = np.broadcast_arrays(r, r_in, r_out, p_in, p_out, omega, E, nu, rho)
    return (1/8)*(nu**2*omega**2*r**4*r_in**2*rho - nu**2*omega**2*r**4*r_out**2*rho - nu**2*omega**2*r**2*r_in**4*rho + nu**2*omega**2*r**2*r_out**4*rho + nu**2*omega**2*r_in**4*r_out**2*rho - nu**2*omega**2*r_in**2*r_out**4*rho - 2*nu*omega**2*r**2*r_in**4*rho + 2*nu*omega**2*r**2*r_out**4*rho + 4*nu*omega**2*r_in**4*r_out**2*rho - 4*nu*omega**2*r_in**2*r_out**4*rho + 8*nu*p_in*r**2*r_in**2 - 8*nu*p_in*r_in**2*r_out**2 - 8*nu*p_out*r**2*r_out**2 + 8*nu*p_out*r_in**2*r_out**2 - omega**2*r**4*r_in**2*rho + omega**2*r**4*r_out**2*rho + 3*omega**2*r**2*r_in**4*rho - 3*omega**2*r**2*r_out**4*rho + 3*omega**2*r_in**4*r_out**2*rho - 3*omega**2*r_in**2*r_out**4*rho - 8*p_in*r**2*r_in**2 - 8*p_in*r_in**2*r_out**2 + 8*p_out*r**2*r_out**2 + 8*p_out*r_in**2*r_out**2)/(E*r*(r_in - r_out)*(r_in + r_out)) + np.zeros_like(r)


def contact_pressure(delta, omega, a, b, c, E1, nu1, rho1, E2, nu2, rho2):
    r"""Contact pressure of a shrink fit spinning at omega.

    From :math:`u_{sleeve}(b) - u_{shaft}(b) = \delta` with the rotating Lame fields; :math:`P = (\delta - \Delta(\omega))/C`.

    Parameters
    ----------
    delta : array_like
        Radial interference at rest, m (> 0).
    omega : array_like
        Spin speed, rad/s.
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
    rho1 : array_like
        Shaft density, kg/m^3.
    E2 : array_like
        Sleeve Young's modulus, Pa.
    nu2 : array_like
        Sleeve Poisson ratio, -.
    rho2 : array_like
        Sleeve density, kg/m^3.

    Returns
    -------
    ndarray
        Pa (<= 0 once the fit has opened).
    """
    delta = np.asarray(delta, dtype=float)
    omega = np.asarray(omega, dtype=float)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    nu1 = np.asarray(nu1, dtype=float)
    rho1 = np.asarray(rho1, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    nu2 = np.asarray(nu2, dtype=float)
    rho2 = np.asarray(rho2, dtype=float)
    delta, omega, a, b, c, E1, nu1, rho1, E2, nu2, rho2 = np.broadcast_arrays(delta, omega, a, b, c, E1, nu1, rho1, E2, nu2, rho2)
    return (1/4)*(a - b)*(a + b)*(b - c)*(b + c)*(4*E1*E2*delta + E1*b**3*nu2*omega**2*rho2 - E1*b**3*omega**2*rho2 - E1*b*c**2*nu2*omega**2*rho2 - 3*E1*b*c**2*omega**2*rho2 + E2*a**2*b*nu1*omega**2*rho1 + 3*E2*a**2*b*omega**2*rho1 - E2*b**3*nu1*omega**2*rho1 + E2*b**3*omega**2*rho1)/(b*(E1*a**2*b**2*nu2 - E1*a**2*b**2 - E1*a**2*c**2*nu2 - E1*a**2*c**2 - E1*b**4*nu2 + E1*b**4 + E1*b**2*c**2*nu2 + E1*b**2*c**2 - E2*a**2*b**2*nu1 - E2*a**2*b**2 + E2*a**2*c**2*nu1 + E2*a**2*c**2 + E2*b**4*nu1 - E2*b**4 - E2*b**2*c**2*nu1 + E2*b**2*c**2)) + np.zeros_like(delta)


def interference_loss(omega, a, b, c, E1, nu1, rho1, E2, nu2, rho2):
    r"""Centrifugal loss of radial interference.

    :math:`\Delta(\omega) = u^{free}_{sleeve}(b) - u^{free}_{shaft}(b)`, proportional to :math:`\omega^2`.

    Parameters
    ----------
    omega : array_like
        Spin speed, rad/s.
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
    rho1 : array_like
        Shaft density, kg/m^3.
    E2 : array_like
        Sleeve Young's modulus, Pa.
    nu2 : array_like
        Sleeve Poisson ratio, -.
    rho2 : array_like
        Sleeve density, kg/m^3.

    Returns
    -------
    ndarray
        m (> 0: the fit loosens).
    """
    omega = np.asarray(omega, dtype=float)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    nu1 = np.asarray(nu1, dtype=float)
    rho1 = np.asarray(rho1, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    nu2 = np.asarray(nu2, dtype=float)
    rho2 = np.asarray(rho2, dtype=float)
    omega, a, b, c, E1, nu1, rho1, E2, nu2, rho2 = np.broadcast_arrays(omega, a, b, c, E1, nu1, rho1, E2, nu2, rho2)
    return -1/4*b*omega**2*(E1*b**2*nu2*rho2 - E1*b**2*rho2 - E1*c**2*nu2*rho2 - 3*E1*c**2*rho2 + E2*a**2*nu1*rho1 + 3*E2*a**2*rho1 - E2*b**2*nu1*rho1 + E2*b**2*rho1)/(E1*E2) + np.zeros_like(omega)


def opening_speed(delta, a, b, c, E1, nu1, rho1, E2, nu2, rho2):
    r"""Speed at which the fit opens (contact pressure zero).

    :math:`\omega_{open} = \sqrt{\delta\,\omega^2/\Delta(\omega)}`; defined for a positive loss (the sleeve grows faster than the shaft).

    Parameters
    ----------
    delta : array_like
        Radial interference at rest, m (> 0).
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
    rho1 : array_like
        Shaft density, kg/m^3.
    E2 : array_like
        Sleeve Young's modulus, Pa.
    nu2 : array_like
        Sleeve Poisson ratio, -.
    rho2 : array_like
        Sleeve density, kg/m^3.

    Returns
    -------
    ndarray
        rad/s.
    """
    delta = np.asarray(delta, dtype=float)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    E1 = np.asarray(E1, dtype=float)
    nu1 = np.asarray(nu1, dtype=float)
    rho1 = np.asarray(rho1, dtype=float)
    E2 = np.asarray(E2, dtype=float)
    nu2 = np.asarray(nu2, dtype=float)
    rho2 = np.asarray(rho2, dtype=float)
    delta, a, b, c, E1, nu1, rho1, E2, nu2, rho2 = np.broadcast_arrays(delta, a, b, c, E1, nu1, rho1, E2, nu2, rho2)
    return 2*np.sqrt(E1)*np.sqrt(E2)*np.sqrt(delta)*np.sqrt(-1/(E1*b**2*nu2*rho2 - E1*b**2*rho2 - E1*c**2*nu2*rho2 - 3*E1*c**2*rho2 + E2*a**2*nu1*rho1 + 3*E2*a**2*rho1 - E2*b**2*nu1*rho1 + E2*b**2*rho1))/np.sqrt(b) + np.zeros_like(delta)
