"""Generated from msds/symbolic/beam_element.py by ``python -m msds.symbolic.codegen``. Do not edit.

Every function broadcasts over leading batch axes: pass arrays of shape
``(...)`` for any argument and get results of shape ``(...)`` (scalars) or
``(..., n, n)`` (matrices).
"""

# fmt: off
import numpy as np

__all__ = ["shaft_stiffness", "shaft_translational_mass", "shaft_rotary_inertia", "shaft_gyroscopic", "disc_mass", "disc_gyroscopic"]


def shaft_stiffness(length, EI):
    r"""Euler-Bernoulli bending stiffness matrix K of a shaft element.

    :math:`U = \frac12 \int_0^L EI\,(x''^2 + y''^2)\,dz`, cubic Hermite interpolation.

    Parameters
    ----------
    length : array_like
        Element length, m (> 0).
    EI : array_like
        Bending stiffness E*I, N m^2.

    Returns
    -------
    ndarray
        Shape ``(..., 8, 8)``; DOF order ``[x1, y1, theta_x1, theta_y1, x2, y2, theta_x2, theta_y2]``.
    """
    length = np.asarray(length, dtype=float)
    EI = np.asarray(EI, dtype=float)
    length, EI = np.broadcast_arrays(length, EI)
    out = np.zeros(length.shape + (8, 8))
    out[..., 0, 0] = 12*EI/length**3
    out[..., 0, 3] = 6*EI/length**2
    out[..., 0, 4] = -12*EI/length**3
    out[..., 0, 7] = 6*EI/length**2
    out[..., 1, 1] = 12*EI/length**3
    out[..., 1, 2] = -6*EI/length**2
    out[..., 1, 5] = -12*EI/length**3
    out[..., 1, 6] = -6*EI/length**2
    out[..., 2, 1] = -6*EI/length**2
    out[..., 2, 2] = 4*EI/length
    out[..., 2, 5] = 6*EI/length**2
    out[..., 2, 6] = 2*EI/length
    out[..., 3, 0] = 6*EI/length**2
    out[..., 3, 3] = 4*EI/length
    out[..., 3, 4] = -6*EI/length**2
    out[..., 3, 7] = 2*EI/length
    out[..., 4, 0] = -12*EI/length**3
    out[..., 4, 3] = -6*EI/length**2
    out[..., 4, 4] = 12*EI/length**3
    out[..., 4, 7] = -6*EI/length**2
    out[..., 5, 1] = -12*EI/length**3
    out[..., 5, 2] = 6*EI/length**2
    out[..., 5, 5] = 12*EI/length**3
    out[..., 5, 6] = 6*EI/length**2
    out[..., 6, 1] = -6*EI/length**2
    out[..., 6, 2] = 2*EI/length
    out[..., 6, 5] = 6*EI/length**2
    out[..., 6, 6] = 4*EI/length
    out[..., 7, 0] = 6*EI/length**2
    out[..., 7, 3] = 2*EI/length
    out[..., 7, 4] = -6*EI/length**2
    out[..., 7, 7] = 4*EI/length
    return out


def shaft_translational_mass(length, mu):
    r"""Consistent translational mass matrix of a shaft element.

    :math:`T = \frac12 \int_0^L \mu\,(\dot x^2 + \dot y^2)\,dz`.

    Parameters
    ----------
    length : array_like
        Element length, m (> 0).
    mu : array_like
        Mass per unit length rho*A, kg/m.

    Returns
    -------
    ndarray
        Shape ``(..., 8, 8)``; DOF order ``[x1, y1, theta_x1, theta_y1, x2, y2, theta_x2, theta_y2]``.
    """
    length = np.asarray(length, dtype=float)
    mu = np.asarray(mu, dtype=float)
    length, mu = np.broadcast_arrays(length, mu)
    out = np.zeros(length.shape + (8, 8))
    out[..., 0, 0] = (13/35)*length*mu
    out[..., 0, 3] = (11/210)*length**2*mu
    out[..., 0, 4] = (9/70)*length*mu
    out[..., 0, 7] = -13/420*length**2*mu
    out[..., 1, 1] = (13/35)*length*mu
    out[..., 1, 2] = -11/210*length**2*mu
    out[..., 1, 5] = (9/70)*length*mu
    out[..., 1, 6] = (13/420)*length**2*mu
    out[..., 2, 1] = -11/210*length**2*mu
    out[..., 2, 2] = (1/105)*length**3*mu
    out[..., 2, 5] = -13/420*length**2*mu
    out[..., 2, 6] = -1/140*length**3*mu
    out[..., 3, 0] = (11/210)*length**2*mu
    out[..., 3, 3] = (1/105)*length**3*mu
    out[..., 3, 4] = (13/420)*length**2*mu
    out[..., 3, 7] = -1/140*length**3*mu
    out[..., 4, 0] = (9/70)*length*mu
    out[..., 4, 3] = (13/420)*length**2*mu
    out[..., 4, 4] = (13/35)*length*mu
    out[..., 4, 7] = -11/210*length**2*mu
    out[..., 5, 1] = (9/70)*length*mu
    out[..., 5, 2] = -13/420*length**2*mu
    out[..., 5, 5] = (13/35)*length*mu
    out[..., 5, 6] = (11/210)*length**2*mu
    out[..., 6, 1] = (13/420)*length**2*mu
    out[..., 6, 2] = -1/140*length**3*mu
    out[..., 6, 5] = (11/210)*length**2*mu
    out[..., 6, 6] = (1/105)*length**3*mu
    out[..., 7, 0] = -13/420*length**2*mu
    out[..., 7, 3] = -1/140*length**3*mu
    out[..., 7, 4] = -11/210*length**2*mu
    out[..., 7, 7] = (1/105)*length**3*mu
    return out


def shaft_rotary_inertia(length, rho_Id):
    r"""Consistent rotary-inertia mass matrix of a shaft element.

    :math:`T = \frac12 \int_0^L \rho I_d\,(\dot\theta_x^2 + \dot\theta_y^2)\,dz`.

    Parameters
    ----------
    length : array_like
        Element length, m (> 0).
    rho_Id : array_like
        Diametral inertia per unit length rho*I, kg m.

    Returns
    -------
    ndarray
        Shape ``(..., 8, 8)``; DOF order ``[x1, y1, theta_x1, theta_y1, x2, y2, theta_x2, theta_y2]``.
    """
    length = np.asarray(length, dtype=float)
    rho_Id = np.asarray(rho_Id, dtype=float)
    length, rho_Id = np.broadcast_arrays(length, rho_Id)
    out = np.zeros(length.shape + (8, 8))
    out[..., 0, 0] = (6/5)*rho_Id/length
    out[..., 0, 3] = (1/10)*rho_Id
    out[..., 0, 4] = -6/5*rho_Id/length
    out[..., 0, 7] = (1/10)*rho_Id
    out[..., 1, 1] = (6/5)*rho_Id/length
    out[..., 1, 2] = -1/10*rho_Id
    out[..., 1, 5] = -6/5*rho_Id/length
    out[..., 1, 6] = -1/10*rho_Id
    out[..., 2, 1] = -1/10*rho_Id
    out[..., 2, 2] = (2/15)*length*rho_Id
    out[..., 2, 5] = (1/10)*rho_Id
    out[..., 2, 6] = -1/30*length*rho_Id
    out[..., 3, 0] = (1/10)*rho_Id
    out[..., 3, 3] = (2/15)*length*rho_Id
    out[..., 3, 4] = -1/10*rho_Id
    out[..., 3, 7] = -1/30*length*rho_Id
    out[..., 4, 0] = -6/5*rho_Id/length
    out[..., 4, 3] = -1/10*rho_Id
    out[..., 4, 4] = (6/5)*rho_Id/length
    out[..., 4, 7] = -1/10*rho_Id
    out[..., 5, 1] = -6/5*rho_Id/length
    out[..., 5, 2] = (1/10)*rho_Id
    out[..., 5, 5] = (6/5)*rho_Id/length
    out[..., 5, 6] = (1/10)*rho_Id
    out[..., 6, 1] = -1/10*rho_Id
    out[..., 6, 2] = -1/30*length*rho_Id
    out[..., 6, 5] = (1/10)*rho_Id
    out[..., 6, 6] = (2/15)*length*rho_Id
    out[..., 7, 0] = (1/10)*rho_Id
    out[..., 7, 3] = -1/30*length*rho_Id
    out[..., 7, 4] = -1/10*rho_Id
    out[..., 7, 7] = (2/15)*length*rho_Id
    return out


def shaft_gyroscopic(length, rho_Ip):
    r"""Gyroscopic matrix G of a shaft element per unit spin speed (skew-symmetric).

    From :math:`\Omega\int_0^L \rho I_p\,\dot\theta_x\theta_y\,dz`; the equation of motion holds :math:`+\Omega G \dot q`.

    Parameters
    ----------
    length : array_like
        Element length, m (> 0).
    rho_Ip : array_like
        Polar inertia per unit length rho*J = 2 rho*I, kg m.

    Returns
    -------
    ndarray
        Shape ``(..., 8, 8)``; DOF order ``[x1, y1, theta_x1, theta_y1, x2, y2, theta_x2, theta_y2]``.
    """
    length = np.asarray(length, dtype=float)
    rho_Ip = np.asarray(rho_Ip, dtype=float)
    length, rho_Ip = np.broadcast_arrays(length, rho_Ip)
    out = np.zeros(length.shape + (8, 8))
    out[..., 0, 1] = (6/5)*rho_Ip/length
    out[..., 0, 2] = -1/10*rho_Ip
    out[..., 0, 5] = -6/5*rho_Ip/length
    out[..., 0, 6] = -1/10*rho_Ip
    out[..., 1, 0] = -6/5*rho_Ip/length
    out[..., 1, 3] = -1/10*rho_Ip
    out[..., 1, 4] = (6/5)*rho_Ip/length
    out[..., 1, 7] = -1/10*rho_Ip
    out[..., 2, 0] = (1/10)*rho_Ip
    out[..., 2, 3] = (2/15)*length*rho_Ip
    out[..., 2, 4] = -1/10*rho_Ip
    out[..., 2, 7] = -1/30*length*rho_Ip
    out[..., 3, 1] = (1/10)*rho_Ip
    out[..., 3, 2] = -2/15*length*rho_Ip
    out[..., 3, 5] = -1/10*rho_Ip
    out[..., 3, 6] = (1/30)*length*rho_Ip
    out[..., 4, 1] = -6/5*rho_Ip/length
    out[..., 4, 2] = (1/10)*rho_Ip
    out[..., 4, 5] = (6/5)*rho_Ip/length
    out[..., 4, 6] = (1/10)*rho_Ip
    out[..., 5, 0] = (6/5)*rho_Ip/length
    out[..., 5, 3] = (1/10)*rho_Ip
    out[..., 5, 4] = -6/5*rho_Ip/length
    out[..., 5, 7] = (1/10)*rho_Ip
    out[..., 6, 0] = (1/10)*rho_Ip
    out[..., 6, 3] = -1/30*length*rho_Ip
    out[..., 6, 4] = -1/10*rho_Ip
    out[..., 6, 7] = (2/15)*length*rho_Ip
    out[..., 7, 1] = (1/10)*rho_Ip
    out[..., 7, 2] = (1/30)*length*rho_Ip
    out[..., 7, 5] = -1/10*rho_Ip
    out[..., 7, 6] = -2/15*length*rho_Ip
    return out


def disc_mass(m, I_d):
    r"""Mass matrix of a rigid disc at a node.

    :math:`T = \frac12 m(\dot x^2+\dot y^2) + \frac12 I_d(\dot\theta_x^2+\dot\theta_y^2)`.

    Parameters
    ----------
    m : array_like
        Disc mass, kg.
    I_d : array_like
        Diametral moment of inertia, kg m^2.

    Returns
    -------
    ndarray
        Shape ``(..., 4, 4)``; DOF order ``[x, y, theta_x, theta_y]``.
    """
    m = np.asarray(m, dtype=float)
    I_d = np.asarray(I_d, dtype=float)
    m, I_d = np.broadcast_arrays(m, I_d)
    out = np.zeros(m.shape + (4, 4))
    out[..., 0, 0] = m
    out[..., 1, 1] = m
    out[..., 2, 2] = I_d
    out[..., 3, 3] = I_d
    return out


def disc_gyroscopic(I_p):
    r"""Gyroscopic matrix of a rigid disc per unit spin speed (skew-symmetric).

    From :math:`\Omega I_p \dot\theta_x\theta_y`; the equation of motion holds :math:`+\Omega G \dot q`.

    Parameters
    ----------
    I_p : array_like
        Polar moment of inertia, kg m^2.

    Returns
    -------
    ndarray
        Shape ``(..., 4, 4)``; DOF order ``[x, y, theta_x, theta_y]``.
    """
    I_p = np.asarray(I_p, dtype=float)
    out = np.zeros(I_p.shape + (4, 4))
    out[..., 2, 3] = I_p
    out[..., 3, 2] = -I_p
    return out
