"""Generated from msds/symbolic/timoshenko_element.py by ``python -m msds.symbolic.codegen``. Do not edit.

Every function broadcasts over leading batch axes: pass arrays of shape
``(...)`` for any argument and get results of shape ``(...)`` (scalars) or
``(..., n, n)`` (matrices).
"""

# fmt: off
import numpy as np

__all__ = ["shaft_stiffness", "shaft_translational_mass", "shaft_rotary_inertia", "shaft_gyroscopic", "shear_coefficient"]


def shaft_stiffness(length, EI, phi):
    r"""Timoshenko bending-and-shear stiffness matrix K of a shaft element.

    :math:`U = \frac12 \int_0^L [EI\,(\psi_x'^2 + \psi_y'^2) + \kappa GA\,(\gamma_x^2 + \gamma_y^2)]\,dz`, interdependent interpolation, :math:`\kappa GA = 12 EI / (\Phi L^2)`.

    Parameters
    ----------
    length : array_like
        Element length, m (> 0).
    EI : array_like
        Bending stiffness E*I, N m^2.
    phi : array_like
        Shear parameter Phi = 12 EI / (kappa G A L^2), - (>= 0; 0 gives Euler-Bernoulli).

    Returns
    -------
    ndarray
        Shape ``(..., 8, 8)``; DOF order ``[x1, y1, theta_x1, theta_y1, x2, y2, theta_x2, theta_y2]``.
    """
    length = np.asarray(length, dtype=float)
    EI = np.asarray(EI, dtype=float)
    phi = np.asarray(phi, dtype=float)
    length, EI, phi = np.broadcast_arrays(length, EI, phi)
    out = np.zeros(length.shape + (8, 8))
    out[..., 0, 0] = 12*EI/(length**3*(phi + 1))
    out[..., 0, 3] = 6*EI/(length**2*(phi + 1))
    out[..., 0, 4] = -12*EI/(length**3*(phi + 1))
    out[..., 0, 7] = 6*EI/(length**2*(phi + 1))
    out[..., 1, 1] = 12*EI/(length**3*(phi + 1))
    out[..., 1, 2] = -6*EI/(length**2*(phi + 1))
    out[..., 1, 5] = -12*EI/(length**3*(phi + 1))
    out[..., 1, 6] = -6*EI/(length**2*(phi + 1))
    out[..., 2, 1] = -6*EI/(length**2*(phi + 1))
    out[..., 2, 2] = EI*(phi + 4)/(length*(phi + 1))
    out[..., 2, 5] = 6*EI/(length**2*(phi + 1))
    out[..., 2, 6] = -EI*(phi - 2)/(length*(phi + 1))
    out[..., 3, 0] = 6*EI/(length**2*(phi + 1))
    out[..., 3, 3] = EI*(phi + 4)/(length*(phi + 1))
    out[..., 3, 4] = -6*EI/(length**2*(phi + 1))
    out[..., 3, 7] = -EI*(phi - 2)/(length*(phi + 1))
    out[..., 4, 0] = -12*EI/(length**3*(phi + 1))
    out[..., 4, 3] = -6*EI/(length**2*(phi + 1))
    out[..., 4, 4] = 12*EI/(length**3*(phi + 1))
    out[..., 4, 7] = -6*EI/(length**2*(phi + 1))
    out[..., 5, 1] = -12*EI/(length**3*(phi + 1))
    out[..., 5, 2] = 6*EI/(length**2*(phi + 1))
    out[..., 5, 5] = 12*EI/(length**3*(phi + 1))
    out[..., 5, 6] = 6*EI/(length**2*(phi + 1))
    out[..., 6, 1] = -6*EI/(length**2*(phi + 1))
    out[..., 6, 2] = -EI*(phi - 2)/(length*(phi + 1))
    out[..., 6, 5] = 6*EI/(length**2*(phi + 1))
    out[..., 6, 6] = EI*(phi + 4)/(length*(phi + 1))
    out[..., 7, 0] = 6*EI/(length**2*(phi + 1))
    out[..., 7, 3] = -EI*(phi - 2)/(length*(phi + 1))
    out[..., 7, 4] = -6*EI/(length**2*(phi + 1))
    out[..., 7, 7] = EI*(phi + 4)/(length*(phi + 1))
    return out


def shaft_translational_mass(length, mu, phi):
    r"""Consistent translational mass matrix of a Timoshenko shaft element.

    :math:`T = \frac12 \int_0^L \mu\,(\dot x^2 + \dot y^2)\,dz`.

    Parameters
    ----------
    length : array_like
        Element length, m (> 0).
    mu : array_like
        Mass per unit length rho*A, kg/m.
    phi : array_like
        Shear parameter Phi = 12 EI / (kappa G A L^2), - (>= 0; 0 gives Euler-Bernoulli).

    Returns
    -------
    ndarray
        Shape ``(..., 8, 8)``; DOF order ``[x1, y1, theta_x1, theta_y1, x2, y2, theta_x2, theta_y2]``.
    """
    length = np.asarray(length, dtype=float)
    mu = np.asarray(mu, dtype=float)
    phi = np.asarray(phi, dtype=float)
    length, mu, phi = np.broadcast_arrays(length, mu, phi)
    out = np.zeros(length.shape + (8, 8))
    out[..., 0, 0] = (1/210)*length*mu*(70*phi**2 + 147*phi + 78)/(phi + 1)**2
    out[..., 0, 3] = (1/840)*length**2*mu*(35*phi**2 + 77*phi + 44)/(phi + 1)**2
    out[..., 0, 4] = (1/210)*length*mu*(35*phi**2 + 63*phi + 27)/(phi + 1)**2
    out[..., 0, 7] = -1/840*length**2*mu*(35*phi**2 + 63*phi + 26)/(phi + 1)**2
    out[..., 1, 1] = (1/210)*length*mu*(70*phi**2 + 147*phi + 78)/(phi + 1)**2
    out[..., 1, 2] = -1/840*length**2*mu*(35*phi**2 + 77*phi + 44)/(phi + 1)**2
    out[..., 1, 5] = (1/210)*length*mu*(35*phi**2 + 63*phi + 27)/(phi + 1)**2
    out[..., 1, 6] = (1/840)*length**2*mu*(35*phi**2 + 63*phi + 26)/(phi + 1)**2
    out[..., 2, 1] = -1/840*length**2*mu*(35*phi**2 + 77*phi + 44)/(phi + 1)**2
    out[..., 2, 2] = (1/840)*length**3*mu*(7*phi**2 + 14*phi + 8)/(phi + 1)**2
    out[..., 2, 5] = -1/840*length**2*mu*(35*phi**2 + 63*phi + 26)/(phi + 1)**2
    out[..., 2, 6] = -1/840*length**3*mu*(7*phi**2 + 14*phi + 6)/(phi + 1)**2
    out[..., 3, 0] = (1/840)*length**2*mu*(35*phi**2 + 77*phi + 44)/(phi + 1)**2
    out[..., 3, 3] = (1/840)*length**3*mu*(7*phi**2 + 14*phi + 8)/(phi + 1)**2
    out[..., 3, 4] = (1/840)*length**2*mu*(35*phi**2 + 63*phi + 26)/(phi + 1)**2
    out[..., 3, 7] = -1/840*length**3*mu*(7*phi**2 + 14*phi + 6)/(phi + 1)**2
    out[..., 4, 0] = (1/210)*length*mu*(35*phi**2 + 63*phi + 27)/(phi + 1)**2
    out[..., 4, 3] = (1/840)*length**2*mu*(35*phi**2 + 63*phi + 26)/(phi + 1)**2
    out[..., 4, 4] = (1/210)*length*mu*(70*phi**2 + 147*phi + 78)/(phi + 1)**2
    out[..., 4, 7] = -1/840*length**2*mu*(35*phi**2 + 77*phi + 44)/(phi + 1)**2
    out[..., 5, 1] = (1/210)*length*mu*(35*phi**2 + 63*phi + 27)/(phi + 1)**2
    out[..., 5, 2] = -1/840*length**2*mu*(35*phi**2 + 63*phi + 26)/(phi + 1)**2
    out[..., 5, 5] = (1/210)*length*mu*(70*phi**2 + 147*phi + 78)/(phi + 1)**2
    out[..., 5, 6] = (1/840)*length**2*mu*(35*phi**2 + 77*phi + 44)/(phi + 1)**2
    out[..., 6, 1] = (1/840)*length**2*mu*(35*phi**2 + 63*phi + 26)/(phi + 1)**2
    out[..., 6, 2] = -1/840*length**3*mu*(7*phi**2 + 14*phi + 6)/(phi + 1)**2
    out[..., 6, 5] = (1/840)*length**2*mu*(35*phi**2 + 77*phi + 44)/(phi + 1)**2
    out[..., 6, 6] = (1/840)*length**3*mu*(7*phi**2 + 14*phi + 8)/(phi + 1)**2
    out[..., 7, 0] = -1/840*length**2*mu*(35*phi**2 + 63*phi + 26)/(phi + 1)**2
    out[..., 7, 3] = -1/840*length**3*mu*(7*phi**2 + 14*phi + 6)/(phi + 1)**2
    out[..., 7, 4] = -1/840*length**2*mu*(35*phi**2 + 77*phi + 44)/(phi + 1)**2
    out[..., 7, 7] = (1/840)*length**3*mu*(7*phi**2 + 14*phi + 8)/(phi + 1)**2
    return out


def shaft_rotary_inertia(length, rho_Id, phi):
    r"""Consistent rotary-inertia mass matrix of a Timoshenko shaft element (section rotations).

    :math:`T = \frac12 \int_0^L \rho I_d\,(\dot\theta_x^2 + \dot\theta_y^2)\,dz`.

    Parameters
    ----------
    length : array_like
        Element length, m (> 0).
    rho_Id : array_like
        Diametral inertia per unit length rho*I, kg m.
    phi : array_like
        Shear parameter Phi = 12 EI / (kappa G A L^2), - (>= 0; 0 gives Euler-Bernoulli).

    Returns
    -------
    ndarray
        Shape ``(..., 8, 8)``; DOF order ``[x1, y1, theta_x1, theta_y1, x2, y2, theta_x2, theta_y2]``.
    """
    length = np.asarray(length, dtype=float)
    rho_Id = np.asarray(rho_Id, dtype=float)
    phi = np.asarray(phi, dtype=float)
    length, rho_Id, phi = np.broadcast_arrays(length, rho_Id, phi)
    out = np.zeros(length.shape + (8, 8))
    out[..., 0, 0] = (6/5)*rho_Id/(length*(phi + 1)**2)
    out[..., 0, 3] = -1/10*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 0, 4] = -6/5*rho_Id/(length*(phi + 1)**2)
    out[..., 0, 7] = -1/10*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 1, 1] = (6/5)*rho_Id/(length*(phi + 1)**2)
    out[..., 1, 2] = (1/10)*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 1, 5] = -6/5*rho_Id/(length*(phi + 1)**2)
    out[..., 1, 6] = (1/10)*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 2, 1] = (1/10)*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 2, 2] = (1/30)*length*rho_Id*(10*phi**2 + 5*phi + 4)/(phi + 1)**2
    out[..., 2, 5] = -1/10*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 2, 6] = (1/30)*length*rho_Id*(5*phi**2 - 5*phi - 1)/(phi + 1)**2
    out[..., 3, 0] = -1/10*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 3, 3] = (1/30)*length*rho_Id*(10*phi**2 + 5*phi + 4)/(phi + 1)**2
    out[..., 3, 4] = (1/10)*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 3, 7] = (1/30)*length*rho_Id*(5*phi**2 - 5*phi - 1)/(phi + 1)**2
    out[..., 4, 0] = -6/5*rho_Id/(length*(phi + 1)**2)
    out[..., 4, 3] = (1/10)*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 4, 4] = (6/5)*rho_Id/(length*(phi + 1)**2)
    out[..., 4, 7] = (1/10)*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 5, 1] = -6/5*rho_Id/(length*(phi + 1)**2)
    out[..., 5, 2] = -1/10*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 5, 5] = (6/5)*rho_Id/(length*(phi + 1)**2)
    out[..., 5, 6] = -1/10*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 6, 1] = (1/10)*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 6, 2] = (1/30)*length*rho_Id*(5*phi**2 - 5*phi - 1)/(phi + 1)**2
    out[..., 6, 5] = -1/10*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 6, 6] = (1/30)*length*rho_Id*(10*phi**2 + 5*phi + 4)/(phi + 1)**2
    out[..., 7, 0] = -1/10*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 7, 3] = (1/30)*length*rho_Id*(5*phi**2 - 5*phi - 1)/(phi + 1)**2
    out[..., 7, 4] = (1/10)*rho_Id*(5*phi - 1)/(phi + 1)**2
    out[..., 7, 7] = (1/30)*length*rho_Id*(10*phi**2 + 5*phi + 4)/(phi + 1)**2
    return out


def shaft_gyroscopic(length, rho_Ip, phi):
    r"""Gyroscopic matrix G of a Timoshenko shaft element per unit spin speed (skew-symmetric).

    From :math:`\Omega\int_0^L \rho I_p\,\dot\theta_x\theta_y\,dz`; the equation of motion holds :math:`+\Omega G \dot q`.

    Parameters
    ----------
    length : array_like
        Element length, m (> 0).
    rho_Ip : array_like
        Polar inertia per unit length rho*J = 2 rho*I, kg m.
    phi : array_like
        Shear parameter Phi = 12 EI / (kappa G A L^2), - (>= 0; 0 gives Euler-Bernoulli).

    Returns
    -------
    ndarray
        Shape ``(..., 8, 8)``; DOF order ``[x1, y1, theta_x1, theta_y1, x2, y2, theta_x2, theta_y2]``.
    """
    length = np.asarray(length, dtype=float)
    rho_Ip = np.asarray(rho_Ip, dtype=float)
    phi = np.asarray(phi, dtype=float)
    length, rho_Ip, phi = np.broadcast_arrays(length, rho_Ip, phi)
    out = np.zeros(length.shape + (8, 8))
    out[..., 0, 1] = (6/5)*rho_Ip/(length*(phi + 1)**2)
    out[..., 0, 2] = (1/10)*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 0, 5] = -6/5*rho_Ip/(length*(phi + 1)**2)
    out[..., 0, 6] = (1/10)*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 1, 0] = -6/5*rho_Ip/(length*(phi + 1)**2)
    out[..., 1, 3] = (1/10)*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 1, 4] = (6/5)*rho_Ip/(length*(phi + 1)**2)
    out[..., 1, 7] = (1/10)*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 2, 0] = -1/10*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 2, 3] = (1/30)*length*rho_Ip*(10*phi**2 + 5*phi + 4)/(phi + 1)**2
    out[..., 2, 4] = (1/10)*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 2, 7] = (1/30)*length*rho_Ip*(5*phi**2 - 5*phi - 1)/(phi + 1)**2
    out[..., 3, 1] = -1/10*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 3, 2] = -1/30*length*rho_Ip*(10*phi**2 + 5*phi + 4)/(phi + 1)**2
    out[..., 3, 5] = (1/10)*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 3, 6] = -1/30*length*rho_Ip*(5*phi**2 - 5*phi - 1)/(phi + 1)**2
    out[..., 4, 1] = -6/5*rho_Ip/(length*(phi + 1)**2)
    out[..., 4, 2] = -1/10*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 4, 5] = (6/5)*rho_Ip/(length*(phi + 1)**2)
    out[..., 4, 6] = -1/10*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 5, 0] = (6/5)*rho_Ip/(length*(phi + 1)**2)
    out[..., 5, 3] = -1/10*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 5, 4] = -6/5*rho_Ip/(length*(phi + 1)**2)
    out[..., 5, 7] = -1/10*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 6, 0] = -1/10*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 6, 3] = (1/30)*length*rho_Ip*(5*phi**2 - 5*phi - 1)/(phi + 1)**2
    out[..., 6, 4] = (1/10)*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 6, 7] = (1/30)*length*rho_Ip*(10*phi**2 + 5*phi + 4)/(phi + 1)**2
    out[..., 7, 1] = -1/10*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 7, 2] = -1/30*length*rho_Ip*(5*phi**2 - 5*phi - 1)/(phi + 1)**2
    out[..., 7, 5] = (1/10)*rho_Ip*(5*phi - 1)/(phi + 1)**2
    out[..., 7, 6] = -1/30*length*rho_Ip*(10*phi**2 + 5*phi + 4)/(phi + 1)**2
    return out


def shear_coefficient(nu, m):
    r"""Cowper's (1966) shear coefficient of a hollow circular section.

    :math:`\kappa = 6(1+\nu)(1+m^2)^2 / [(7+6\nu)(1+m^2)^2 + (20+12\nu)m^2]`.

    Parameters
    ----------
    nu : array_like
        Poisson ratio, -.
    m : array_like
        Radius ratio r_i / r_o, - (0 <= m < 1).

    Returns
    -------
    ndarray
        -, in (0, 1).
    """
    nu = np.asarray(nu, dtype=float)
    m = np.asarray(m, dtype=float)
    nu, m = np.broadcast_arrays(nu, m)
    return (m**2 + 1)**2*(6*nu + 6)/(m**2*(12*nu + 20) + (m**2 + 1)**2*(6*nu + 7)) + np.zeros_like(nu)
