r"""Whirl of a spinning, simply supported Timoshenko shaft: the FE model against the shaft's PDEs.

Shear, rotary inertia and gyroscopic coupling are all active at once, so the Timoshenko element's
gyroscopic matrix is checked where its shear parameter is far from 0 (the element Phi is 2.2 to 141 on
the meshes below), against a reference that shares nothing with the element's derivation: the frequency
equation is derived here from the Newton-Euler equations of a spinning shaft slice (forces and angular
momentum), not from the energies of :mod:`msds.symbolic.timoshenko_element`, and in its own variables.

Sign conventions
----------------
Spin :math:`+\Omega` about :math:`+z` (the shaft axis), right-handed axes, as in msds.  The fields are the
deflection :math:`(x, y)` of the axis and the tilt :math:`(\beta_x, \beta_y)` of the section's normal,
:math:`\mathbf n \approx (\beta_x, \beta_y, 1)`; for an Euler-Bernoulli beam :math:`\beta = (x', y')`.  (In
msds's DOFs :math:`\beta_x = \theta_y` and :math:`\beta_y = -\theta_x`; nothing below uses that.)  Per unit
length, with :math:`\kappa GA` the shear stiffness:

* shear force on the face whose outward normal is :math:`+z`, exerted by the part beyond it,
  :math:`\mathbf Q = \kappa GA\,(x' - \beta_x,\ y' - \beta_y,\ 0)`;
* bending moment on that face (Kirchhoff), :math:`\mathbf M = EI\,\mathbf n\times\mathbf n'
  = EI\,(-\beta_y',\ \beta_x',\ 0)`;
* angular momentum of the slice, spin about its own normal plus the transverse rate
  :math:`\mathbf n\times\dot{\mathbf n}`:
  :math:`\mathbf H = \rho I_d\,(-\dot\beta_y,\ \dot\beta_x,\ 0) + \rho I_p\,\Omega\,\mathbf n`;
* balances: :math:`\rho A\,(\ddot x, \ddot y) = \mathbf Q'` and
  :math:`\dot{\mathbf H} = \mathbf M' + \mathbf e_z\times\mathbf Q` (no axial force).

In the complex coordinates :math:`u = x + iy`, :math:`\beta = \beta_x + i\beta_y` these are
:math:`\rho A\ddot u = \kappa GA(u'' - \beta')` and
:math:`\rho I_d\ddot\beta - i\rho I_p\Omega\dot\beta = EI\beta'' + \kappa GA(u' - \beta)`.  Simply supported
(:math:`u = 0` and :math:`EI\beta' = 0` at both ends) the modes are exactly
:math:`u = U\sin(az)e^{i\omega t}`, :math:`\beta = B\cos(az)e^{i\omega t}`, :math:`a = n\pi/L`, and each
:math:`n` gives a quartic in :math:`\omega`,

.. math::

    (\kappa GA\,a^2 - \rho A\,\omega^2)(EI\,a^2 + \kappa GA - \rho I_d\,\omega^2 + \rho I_p\,\Omega\,\omega)
    - (\kappa GA\,a)^2 = 0,

whose real roots :math:`\omega > 0` are forward whirls (the orbit :math:`x + iy` turns counter-clockwise seen
from :math:`+z`, with the spin) and :math:`\omega < 0` backward ones, of frequency :math:`|\omega|`: the
forward whirl is stiffened by the spin.  The derivation works on the real fields and checks that the mode
shapes solve the PDEs for every ``z`` and ``t``; the equation is then checked at rest against Timoshenko's
(1921) and, with a rigid shear, against the spinning Rayleigh beam.  The lowest root of each sign is the
bending branch (the second, shear branch is near :math:`\sqrt{\kappa GA/\rho I_d} \approx 1.2\times10^5`
rad/s here).

The finite-element side uses only msds's API: a uniform :class:`~msds.parameters.Shaft` of Timoshenko elements
with the default (Cowper) shear coefficient, pinned by two stiff isotropic
:class:`~msds.parameters.LinearBearing` at its end nodes, :func:`msds.assemble` and :func:`msds.modes` (whose
whirl labels pick forward and backward).
"""

import functools

import numpy as np
import pytest
import sympy as sp

import msds
from msds.fe.assembly import shear_parameter
from msds.parameters import LinearBearing, Material, RotorModel, Shaft

# Solid steel shaft, D = 0.1 m, L/D = 6: Phi = 12 EI / (kappa G A L^2) = 0.061 over the whole span, n^2 times that
# over a half wave of mode n, and 0.061 n_el^2 per element.  At rest shear lowers modes 1, 2, 3 by 2.3, 7.9 and
# 14 % from the Rayleigh beam's frequencies (with the rotary inertia, 3.2, 11 and 20 % from Euler-Bernoulli's).
E, NU, RHO = 2.1e11, 0.3, 7850.0  # Pa, -, kg/m^3
RADIUS, LENGTH = 0.05, 0.6  # m
KAPPA = 6 * (1 + NU) / (7 + 6 * NU)  # Cowper (1966), solid circular section; typed here, not msds's
#: A high spin speed: 5000 rad/s (47 700 rpm, 250 m/s at the surface), above the first critical speed.
SPIN = 5000.0
#: Pinning bearings, N/m.  The support's compliance lowers a frequency by about 5e8 N/m / K_PIN relative
#: (measured against the pinned DOFs struck out of the same matrices), 5e-9 here, far below every error
#: checked; stiffer supports start to lose digits to rounding in the eigen-solve.
K_PIN = 1e17
MESHES = (6, 12, 24, 48)  # elements over the span; the element Phi runs from 2.2 to 141
MODES = (1, 2, 3)


@functools.lru_cache(maxsize=None)
def frequency_equation():
    """The simply supported spinning Timoshenko shaft's frequency equation, derived from the Newton-Euler PDEs.

    Returns
    -------
    D : sympy.Expr
        The determinant of the 2x2 system for the amplitudes ``(U, B)``, a quartic polynomial in ``omega``
        (rad/s) whose real roots are the whirl frequencies of mode ``a = n pi / L`` (see the module docstring).
    s : dict
        Its symbols: ``EI`` (N m^2), ``kGA`` (N), ``rA`` (kg/m), ``rId``, ``rIp`` (kg m), ``Om`` (spin, rad/s),
        ``a`` (1/m) and ``w`` (omega, rad/s; > 0 forward).
    """
    z, t = sp.symbols("z t", real=True)
    EI, kGA, rA, rId, rIp, Om, a = sp.symbols("EI kGA rho_A rho_Id rho_Ip Omega a", positive=True)
    w = sp.Symbol("omega", real=True)
    U, B = sp.symbols("U B")
    x, y, bx, by = (sp.Function(n, real=True)(z, t) for n in ("x", "y", "beta_x", "beta_y"))
    d = sp.diff
    ez = sp.Matrix([0, 0, 1])
    n = sp.Matrix([bx, by, 1])  # the section's normal, to first order
    Q = kGA * sp.Matrix([d(x, z) - bx, d(y, z) - by, 0])
    M = EI * n.cross(d(n, z))
    H = rId * n.cross(d(n, t)) + rIp * Om * n
    force = rA * sp.Matrix([d(x, t, 2), d(y, t, 2), 0]) - d(Q, z)  # = 0
    moment = d(H, t) - d(M, z) - ez.cross(Q)  # = 0
    # A circular whirl of either sense (omega > 0: counter-clockwise) in the simply supported mode shapes.
    mode = {x: U * sp.sin(a * z) * sp.cos(w * t), y: U * sp.sin(a * z) * sp.sin(w * t),
            bx: B * sp.cos(a * z) * sp.cos(w * t), by: B * sp.cos(a * z) * sp.sin(w * t)}
    # Two real equations make one complex one (x + i y; the moment about y + i (minus the one about x)): each is
    # zero for all t only if its complex coefficient of the shape's e^{i omega t} is.
    eq_u = sp.expand((force[0] + sp.I * force[1]).subs(mode).doit())
    eq_b = sp.expand((moment[1] - sp.I * moment[0]).subs(mode).doit())
    c_u = sp.simplify((eq_u / (sp.sin(a * z) * sp.exp(sp.I * w * t))).rewrite(sp.exp))
    c_b = sp.simplify((eq_b / (sp.cos(a * z) * sp.exp(sp.I * w * t))).rewrite(sp.exp))
    # The shapes separate exactly (no z or t left): sin(n pi z / L) is a mode, as the boundary conditions need.
    assert not ({z, t} & (c_u.free_symbols | c_b.free_symbols)), (c_u, c_b)
    assert sp.simplify(force[2]) == 0 and sp.simplify(moment[2].subs(mode).doit()) == 0  # nothing axial
    A, _ = sp.linear_eq_to_matrix([c_u, c_b], [U, B])
    D = sp.expand(A.det())
    assert sp.Poly(D, w).degree() == 4
    return D, {"EI": EI, "kGA": kGA, "rA": rA, "rId": rId, "rIp": rIp, "Om": Om, "a": a, "w": w}


def section():
    """``EI`` (N m^2), ``kGA`` (N), ``rho A`` (kg/m), ``rho I_d``, ``rho I_p`` (kg m) of the solid steel section."""
    A, I = np.pi * RADIUS**2, np.pi * RADIUS**4 / 4
    return {"EI": E * I, "kGA": KAPPA * E / (2 * (1 + NU)) * A, "rA": RHO * A, "rId": RHO * I, "rIp": RHO * 2 * I}


def whirl_frequencies(n, spin):
    """``(forward, backward)`` bending whirl frequencies (rad/s) of mode ``n`` at ``spin`` (rad/s), from the PDEs."""
    D, s = frequency_equation()
    values = {s[k]: v for k, v in section().items()} | {s["Om"]: spin, s["a"]: n * np.pi / LENGTH}
    coeffs = [float(c) for c in sp.Poly(D.subs(values), s["w"]).all_coeffs()]
    roots = np.roots(coeffs)
    # A conservative gyroscopic system: four real roots, two of each sign.
    assert np.all(np.abs(roots.imag) <= 1e-9 * np.abs(roots)), roots
    r = np.sort(roots.real)
    assert np.sum(r > 0) == 2, r
    fw, bw = r[r > 0].min(), -r[r < 0].max()
    # one Newton step on the quartic itself (np.roots may lose a few digits)
    p = np.polynomial.Polynomial(coeffs[::-1])
    fw, bw_neg = (x - p(x) / p.deriv()(x) for x in (fw, -bw))
    return float(fw), float(-bw_neg)


def leading_error(n, spin, h):
    r"""``(forward, backward)`` relative frequency errors of the FE model of mode ``n`` at ``spin`` (rad/s) on
    elements of length ``h`` (m), to leading order in ``h``: predicted from the PDEs' mode and the element's
    interpolation, not from its matrices.

    In every element the model's shear strain :math:`\gamma_h` is constant and its section rotation obeys the
    element's static equation :math:`EI\psi_h'' = -\kappa GA\,\gamma_h`.  The mode has :math:`u = U\sin az`,
    :math:`\beta = B\cos az`, shear strain :math:`\gamma = (aU - B)\cos az` and, by the moment balance,
    :math:`EI\beta'' + \kappa GA\,\gamma = (\rho I_p\Omega\omega - \rho I_d\omega^2)\beta =: m_g\beta`.  The best
    fit in an element matches :math:`\gamma` and :math:`\beta'` at its centre and misses their slopes,
    :math:`\gamma'` and :math:`\beta'' - \psi_h'' = m_g\beta/EI`: a strain energy
    :math:`a(e) = \frac{h^2}{12}\int_0^L\big[\kappa GA\,\gamma'^2 + (m_g\beta)^2/EI\big]dz`.  The whirl
    frequency is the root of :math:`F(\omega) = k - \omega^2 m + \Omega\omega g` (the mode's strain energy,
    mass and gyroscopic forms), stationary at the mode, so a Galerkin model errs by
    :math:`a(e)/|\partial F/\partial\omega| = a(e)/|2\omega m - \Omega g|` (the leading term: the rest is
    O(h^4)).  The gyroscopic moment enters the error itself, so this checks the element's gyroscopic matrix on
    every mesh, where the element's Phi is finite, and not only in the limit.
    """
    p = section()
    a = n * np.pi / LENGTH
    out = []
    for w in whirl_frequencies(n, spin) * np.array([1, -1]):  # signed: forward > 0, backward < 0
        U = 1.0
        B = U * (p["kGA"] * a**2 - p["rA"] * w**2) / (p["kGA"] * a)  # the force balance
        mg = p["rIp"] * spin * w - p["rId"] * w**2
        ae = h**2 / 12 * (p["kGA"] * a**2 * (a * U - B) ** 2 + (mg * B) ** 2 / p["EI"])  # sin^2 and cos^2: L/2 both
        m, g = p["rA"] * U**2 + p["rId"] * B**2, p["rIp"] * B**2
        out.append(ae / abs(w * (2 * w * m - spin * g)))
    return np.array(out)


def fe_whirl_frequencies(n_elements, spin):
    """The msds model's lowest three forward and three backward frequencies (rad/s), each ascending."""
    shaft = Shaft("s", tuple(np.linspace(0.0, LENGTH, n_elements + 1)), RADIUS, 0.0, Material(E, NU, RHO),
                  beam="timoshenko")
    pins = tuple(LinearBearing(f"pin{i}", "s", i, K_PIN, K_PIN) for i in (0, n_elements))
    m = msds.modes(msds.assemble(RotorModel((shaft,), bearings=pins)), spin, n_modes=8)
    f = np.asarray(m.natural_frequencies)
    fw, bw = (f[np.array(m.whirl) == w][:3] for w in ("forward", "backward"))
    return fw, bw


def test_the_frequency_equation_at_rest_is_timoshenkos():
    r"""At rest the derived equation over :math:`\kappa GA` is the classical one of a simply supported Timoshenko
    beam (Timoshenko 1921; e.g. Han, Benaroya and Wei 1999, hinged-hinged):
    :math:`\frac{\rho^2 I}{\kappa G}\omega^4 - \big(\rho A + \rho I a^2 + \frac{E}{\kappa G}\rho I a^2\big)\omega^2
    + EI a^4 = 0`."""
    D, s = frequency_equation()
    E_, G_, k_, rho_, A_, I_ = sp.symbols("E G kappa rho A I", positive=True)
    w, a = s["w"], s["a"]
    material = {s["EI"]: E_ * I_, s["kGA"]: k_ * G_ * A_, s["rA"]: rho_ * A_, s["rId"]: rho_ * I_,
                s["rIp"]: 2 * rho_ * I_}
    classical = (rho_**2 * I_ / (k_ * G_) * w**4 - (rho_ * A_ + rho_ * I_ * a**2 + E_ / (k_ * G_) * rho_ * I_ * a**2)
                 * w**2 + E_ * I_ * a**4)
    assert sp.simplify((D / s["kGA"]).subs(s["Om"], 0).subs(material) - classical) == 0
    # and numerically, mode n = 2: forward = backward = the lower root of the quadratic in omega^2
    A, I, G, a = np.pi * RADIUS**2, np.pi * RADIUS**4 / 4, E / (2 * (1 + NU)), 2 * np.pi / LENGTH
    w2 = np.roots([RHO**2 * I / (KAPPA * G), -(RHO * A + RHO * I * a**2 * (1 + E / (KAPPA * G))), E * I * a**4])
    np.testing.assert_allclose(whirl_frequencies(2, 0.0), np.sqrt(w2.min()), rtol=1e-13)


def test_the_frequency_equation_rigid_in_shear_is_the_spinning_rayleigh_beam():
    r"""With :math:`\kappa GA\to\infty` it is the spinning Rayleigh beam (rotary inertia and gyroscopic moment,
    no shear), :math:`EI a^4 - (\rho A + \rho I_d a^2)\omega^2 + \rho I_p a^2\Omega\omega = 0`: the spin raises
    the forward (:math:`\omega > 0`) root and lowers the backward one."""
    D, s = frequency_equation()
    w, a = s["w"], s["a"]
    rayleigh = s["EI"] * a**4 - (s["rA"] + s["rId"] * a**2) * w**2 + s["rIp"] * a**2 * s["Om"] * w
    assert sp.simplify(sp.limit(D / s["kGA"], s["kGA"], sp.oo) - rayleigh) == 0


@pytest.mark.parametrize("spin", [0.0, SPIN])
def test_fe_whirl_frequencies_converge_to_the_pde_at_second_order(spin):
    r"""Modes n = 1..3, forward and backward, on 6, 12, 24 and 48 elements (element Phi 2.2 to 141).

    The element's shear strain is constant along it (its shape functions solve the static equations), so a
    mode's shear strain is approximated to O(h) and the frequencies converge as h^2, not as the
    Euler-Bernoulli element's h^4; :func:`leading_error` predicts the h^2 term.  Measured (``K_PIN`` 1e17):
    fitted orders 2.02-2.04 (of the forward-backward splitting 1.97-2.02); errors on 48 elements 8.3e-6 to
    9.0e-6, 1.09e-4 to 1.15e-4 and 4.35e-4 to 4.56e-4 for n = 1, 2, 3; extrapolated (Richardson, order 2) from
    24 and 48 elements at most 1.8e-6 (of the splitting 3.0e-6); the errors on 48 elements within 1.3e-3 of
    the predicted leading term (8.5e-2 on 6 elements: the rest falls as h^4).

    Asserted: every error positive (a conforming Galerkin model with consistent mass gives upper bounds, also
    spinning, by the min-max principle of each whirl direction's Rayleigh functional; the supports' -5e-9 is
    far inside); fitted orders 2 +- 0.1; errors on 48 elements below 6e-4; the extrapolated frequencies within
    5e-6; the errors on 48 elements within 3e-3 of :func:`leading_error`.  Spinning, also the splitting (2.8 to
    4.4 % of the frequency, so the gyroscopic part alone): order 2 +- 0.1 and extrapolated within 1e-5 of
    itself, a few 1e-7 of the frequency.  At rest, forward and backward coincide.
    """
    ref = np.array([whirl_frequencies(n, spin) for n in MODES]).T  # (2, 3): forward, backward
    fe = np.array([fe_whirl_frequencies(n_el, spin) for n_el in MESHES])  # (4, 2, 3)
    h = LENGTH / np.array(MESHES)
    # the elements really have shear (and the FE model the default Cowper coefficient typed above)
    coarse = Shaft("s", tuple(np.linspace(0.0, LENGTH, MESHES[0] + 1)), RADIUS, 0.0, Material(E, NU, RHO),
                   beam="timoshenko")
    assert shear_parameter(coarse) == pytest.approx(12 * section()["EI"] / (section()["kGA"] * h[0] ** 2),
                                                    rel=1e-12)
    assert shear_parameter(coarse).min() > 1  # far from Euler-Bernoulli

    err = fe / ref - 1
    assert np.all(err > 0), err
    order = np.polyfit(np.log(h), np.log(err.reshape(len(MESHES), -1)), 1)[0]
    np.testing.assert_allclose(order, 2.0, atol=0.1)
    assert np.all(err[-1] < 6e-4), err[-1]
    extrapolated = (4 * fe[-1] - fe[-2]) / 3
    np.testing.assert_allclose(extrapolated, ref, rtol=5e-6, atol=0)
    # the error itself is the predicted leading term (the rest is O(h^4))
    predicted = np.array([leading_error(n, spin, h[-1]) for n in MODES]).T
    np.testing.assert_allclose(err[-1], predicted, rtol=3e-3)

    if spin:
        split, split_ref = fe[:, 0] - fe[:, 1], ref[0] - ref[1]
        assert np.all(split_ref > 0.02 * ref[0])  # the spin matters, and forward is above backward
        split_err = np.abs(split / split_ref - 1)
        np.testing.assert_allclose(np.polyfit(np.log(h), np.log(split_err), 1)[0], 2.0, atol=0.1)
        np.testing.assert_allclose((4 * split[-1] - split[-2]) / 3, split_ref, rtol=1e-5, atol=0)
    else:
        np.testing.assert_allclose(fe[:, 0], fe[:, 1], rtol=1e-9)  # at rest forward and backward coincide
