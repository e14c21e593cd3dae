r"""Centrifugal loosening of a shrink fit: the Lame problem with the rotating body force (SymPy only).

A hollow shaft (bore ``a``, outer radius ``b``; ``E1, nu1, rho1``) carries a sleeve (``b`` to
``c``; ``E2, nu2, rho2``) shrunk on with the radial interference ``delta``; both spin at
``omega`` (rad/s).  Plane stress, as in :mod:`msds.symbolic.interference_fit` (which this
reduces to at ``omega = 0``); stresses positive in tension, displacements positive outwards.

Derivation
----------
In a thin annulus spinning at :math:`\omega` the radial equilibrium with the body force
:math:`\rho\omega^2 r` and plane-stress Hooke's law,

.. math::

    \frac{d\sigma_r}{dr} + \frac{\sigma_r - \sigma_\theta}{r} + \rho\omega^2 r = 0, \qquad
    \sigma_r = \frac{E}{1-\nu^2}\Big(u' + \nu\frac{u}{r}\Big), \quad
    \sigma_\theta = \frac{E}{1-\nu^2}\Big(\frac{u}{r} + \nu u'\Big),

give :math:`u'' + u'/r - u/r^2 = -(1-\nu^2)\rho\omega^2 r / E`, solved here by ``sympy.dsolve``
(:math:`u = C_1 r + C_2/r - (1-\nu^2)\rho\omega^2 r^3/(8E)`; Timoshenko and Goodier 1970,
Sec. 32).  The constants follow from the surface pressures :math:`\sigma_r(r_i) = -p_i`,
:math:`\sigma_r(r_o) = -p_o`.  The fit: shaft :math:`\sigma_r(a) = 0`, :math:`\sigma_r(b) = -P`;
sleeve :math:`\sigma_r(b) = -P`, :math:`\sigma_r(c) = 0`; compatibility
:math:`u_{sleeve}(b) - u_{shaft}(b) = \delta` gives the contact pressure :math:`P(\delta, \omega)`,
which is linear in :math:`\delta` and in :math:`\omega^2`:

.. math::

    P(\delta, \omega) = \frac{\delta - \Delta(\omega)}{C}, \qquad
    \Delta(\omega) = u^{free}_{sleeve}(b) - u^{free}_{shaft}(b) \propto \omega^2,

with :math:`C` the static compliance of Eq. (5) and :math:`\Delta` the difference of the free
(unpressed) centrifugal growths of the sleeve bore and the shaft surface: the loss of
interference.  The fit opens at :math:`\Delta(\omega) = \delta`.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

__all__ = ["symbols", "annulus_fields", "fit_fields", "contact_pressure", "interference_loss", "loss_coefficient",
           "opening_speed"]


def symbols():
    """Symbols: annulus ``r, r_in, r_out, p_in, p_out`` (m, Pa), ``omega`` (rad/s), ``E, nu, rho``; the fit's ``a, b, c,
    E1, nu1, rho1, E2, nu2, rho2, delta`` (m, Pa, -, kg/m^3) and ``P`` (Pa)."""
    r, r_out, omega, E, rho = sp.symbols("r r_out omega E rho", positive=True)
    r_in = sp.Symbol("r_in", nonnegative=True)
    p_in, p_out, nu = sp.symbols("p_in p_out nu", real=True)
    a = sp.Symbol("a", nonnegative=True)
    b, c, E1, E2, rho1, rho2, delta, P = sp.symbols("b c E1 E2 rho1 rho2 delta P", positive=True)
    nu1, nu2 = sp.symbols("nu1 nu2", real=True)
    return dict(r=r, r_in=r_in, r_out=r_out, p_in=p_in, p_out=p_out, omega=omega, E=E, nu=nu, rho=rho, a=a, b=b,
                c=c, E1=E1, nu1=nu1, rho1=rho1, E2=E2, nu2=nu2, rho2=rho2, delta=delta, P=P)


# The derivations take no arguments and return immutable SymPy expressions (tuples of them), and each builds on
# the last: computed once per process (``cache``) instead of once per caller, which took the generated code's
# derivation (msds.symbolic.codegen) from 5 solutions of the same ODE and its boundary conditions to 1.


@cache
def _general_displacement():
    """General solution ``u(r)`` of the rotating plane-stress annulus, with its two constants ``(C1, C2)``."""
    s = symbols()
    r, omega, E, nu, rho = s["r"], s["omega"], s["E"], s["nu"], s["rho"]
    u = sp.Function("u")
    ode = sp.Eq(u(r).diff(r, 2) + u(r).diff(r) / r - u(r) / r**2, -(1 - nu**2) * rho * omega**2 * r / E)
    sol = sp.dsolve(ode, u(r)).rhs
    C1, C2 = sp.Symbol("C1"), sp.Symbol("C2")
    return sp.expand(sol), C1, C2


@cache
def annulus_fields():
    r"""``(sigma_r, sigma_theta, u)`` of a spinning annulus ``r_in <= r <= r_out`` with surface pressures.

    :math:`\sigma_r(r_{in}) = -p_{in}`, :math:`\sigma_r(r_{out}) = -p_{out}`; Pa, Pa, m.
    """
    s = symbols()
    r, E, nu = s["r"], s["E"], s["nu"]
    u, C1, C2 = _general_displacement()
    k = E / (1 - nu**2)
    sig_r = k * (sp.diff(u, r) + nu * u / r)
    sig_t = k * (u / r + nu * sp.diff(u, r))
    bc = sp.solve([sp.Eq(sig_r.subs(r, s["r_in"]), -s["p_in"]), sp.Eq(sig_r.subs(r, s["r_out"]), -s["p_out"])],
                  [C1, C2], dict=True)[0]
    return tuple(sp.factor(sp.simplify(f.subs(bc))) for f in (sig_r, sig_t, u))


def fit_fields():
    """``(sigma_r, sigma_theta, u)`` of the shaft (``a..b``) and of the sleeve (``b..c``) as functions of ``P``.

    Returns ``{"shaft": (...), "sleeve": (...)}`` in the symbols of :func:`symbols` (``r`` the radius); a new dict
    at every call.
    """
    shaft, sleeve = _fit_fields()
    return {"shaft": shaft, "sleeve": sleeve}


@cache
def _fit_fields():
    s = symbols()
    f = annulus_fields()
    sh = {s["r_in"]: s["a"], s["r_out"]: s["b"], s["p_in"]: 0, s["p_out"]: s["P"], s["E"]: s["E1"],
          s["nu"]: s["nu1"], s["rho"]: s["rho1"]}
    sl = {s["r_in"]: s["b"], s["r_out"]: s["c"], s["p_in"]: s["P"], s["p_out"]: 0, s["E"]: s["E2"],
          s["nu"]: s["nu2"], s["rho"]: s["rho2"]}
    return tuple(x.subs(sh, simultaneous=True) for x in f), tuple(x.subs(sl, simultaneous=True) for x in f)


@cache
def contact_pressure():
    """``P(delta, omega)`` from :math:`u_{sleeve}(b) - u_{shaft}(b) = \\delta` (Pa; <= 0 once the fit has opened)."""
    s = symbols()
    f = fit_fields()
    gap = (f["sleeve"][2] - f["shaft"][2]).subs(s["r"], s["b"])
    return sp.factor(sp.solve(sp.Eq(gap, s["delta"]), s["P"], dict=True)[0][s["P"]])


@cache
def interference_loss():
    r""":math:`\Delta(\omega)`: the free centrifugal growth of the sleeve bore minus that of the shaft surface (m).

    The rotating fit carries the pressure of a static fit with the interference :math:`\delta - \Delta`.
    """
    s = symbols()
    f = fit_fields()
    free = (f["sleeve"][2] - f["shaft"][2]).subs({s["r"]: s["b"], s["P"]: 0})
    return sp.factor(sp.simplify(free))


def loss_coefficient():
    r""":math:`\Delta(\omega)/\omega^2` (m s^2): positive when the sleeve bore grows faster than the shaft."""
    s = symbols()
    return sp.factor(sp.cancel(interference_loss() / s["omega"] ** 2))


def opening_speed():
    r"""The speed :math:`\omega_{open} = \sqrt{\delta / (\Delta/\omega^2)}` (rad/s) at which
    :math:`\Delta(\omega) = \delta` and the contact pressure vanishes (for a positive loss coefficient).

    The positive root of :math:`\Delta(\omega) = \delta`; a test checks that it zeroes :func:`contact_pressure`.
    """
    s = symbols()
    k = loss_coefficient()
    if sp.simplify(interference_loss() - k * s["omega"] ** 2) != 0:
        raise RuntimeError("the interference loss is not proportional to omega^2")
    return sp.sqrt(s["delta"] / k)
