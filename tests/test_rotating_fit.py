"""Centrifugal loosening: rotating-disc stresses against Timoshenko and Goodier, the static fit at rest, the
loss of interference and the opening speed, the sleeve factors and the loosened run-up."""

import re

import numpy as np
import pytest
import sympy as sp

from msds._validate import ParameterError
from msds.fit import InterferenceFit, Material, bending_stiffness, fit_state
from msds.generated import interference_fit as gf
from msds.generated import rotating_fit as gr
from msds.presets.paper_rotor import paper_model, paper_stiffness
from msds.rotating_fit import (effective_interference, interference_loss, loosened_runup, loosening_factors,
                               opening_speed, rotating_fit_state, sleeve_fits)
from msds.symbolic import interference_fit as sf
from msds.symbolic import rotating_fit as sr

STEEL = dict(E=2.1e11, nu=0.3, rho=7850.0)


def test_solid_rotating_disc_stresses_at_a_point():
    """Timoshenko and Goodier (1970), Sec. 32, Eq. (a)-(b) with a = 0: sigma_r = (3+nu)/8 rho w^2 (b^2 - r^2),
    sigma_t = (3+nu)/8 rho w^2 b^2 - (1+3nu)/8 rho w^2 r^2."""
    nu, rho, w, b, r = 0.3, 7850.0, 900.0, 0.2, 0.07
    sr_ = gr.annulus_radial_stress(r, 0.0, b, 0.0, 0.0, w, nu, rho)
    st_ = gr.annulus_hoop_stress(r, 0.0, b, 0.0, 0.0, w, nu, rho)
    assert sr_ == pytest.approx((3 + nu) / 8 * rho * w**2 * (b**2 - r**2), rel=1e-12)
    assert st_ == pytest.approx((3 + nu) / 8 * rho * w**2 * b**2 - (1 + 3 * nu) / 8 * rho * w**2 * r**2, rel=1e-12)


def test_hollow_rotating_disc_stresses_and_growth_at_a_point():
    """Timoshenko and Goodier, Sec. 32 (disc with a central hole, free surfaces):
    sigma_r = (3+nu)/8 rho w^2 (b^2 + a^2 - a^2 b^2 / r^2 - r^2),
    sigma_t = (3+nu)/8 rho w^2 (b^2 + a^2 + a^2 b^2 / r^2 - (1+3nu)/(3+nu) r^2); at the rim
    u(b) = rho w^2 b / (4E) [(3+nu) a^2 + (1-nu) b^2]."""
    E, nu, rho, w, a, b, r = 2.1e11, 0.3, 7850.0, 1500.0, 0.0125, 0.03, 0.021
    k = (3 + nu) / 8 * rho * w**2
    assert gr.annulus_radial_stress(r, a, b, 0.0, 0.0, w, nu, rho) == pytest.approx(
        k * (b**2 + a**2 - a**2 * b**2 / r**2 - r**2), rel=1e-12)
    assert gr.annulus_hoop_stress(r, a, b, 0.0, 0.0, w, nu, rho) == pytest.approx(
        k * (b**2 + a**2 + a**2 * b**2 / r**2 - (1 + 3 * nu) / (3 + nu) * r**2), rel=1e-12)
    assert gr.annulus_radial_displacement(b, a, b, 0.0, 0.0, w, E, nu, rho) == pytest.approx(
        rho * w**2 * b / (4 * E) * ((3 + nu) * a**2 + (1 - nu) * b**2), rel=1e-12)
    # the bore's hoop stress is the largest: (3+nu)/4 rho w^2 (b^2 + (1-nu)/(3+nu) a^2)
    assert gr.annulus_hoop_stress(a, a, b, 0.0, 0.0, w, nu, rho) == pytest.approx(
        (3 + nu) / 4 * rho * w**2 * (b**2 + (1 - nu) / (3 + nu) * a**2), rel=1e-12)


def test_symbolic_solution_solves_the_rotating_equilibrium():
    s = sr.symbols()
    r, E, nu, rho, w = s["r"], s["E"], s["nu"], s["rho"], s["omega"]
    sig_r, sig_t, u = sr.annulus_fields()
    assert sp.simplify(sp.diff(sig_r, r) + (sig_r - sig_t) / r + rho * w**2 * r) == 0
    assert sp.simplify(sig_r - E / (1 - nu**2) * (sp.diff(u, r) + nu * u / r)) == 0
    assert sp.simplify(sig_r.subs(r, s["r_in"]) + s["p_in"]) == 0
    assert sp.simplify(sig_r.subs(r, s["r_out"]) + s["p_out"]) == 0


def test_at_rest_the_static_fit_is_reproduced():
    s, f = sr.symbols(), sf.symbols()
    P0 = sf.contact_pressure().subs({f[k]: s[k] for k in ("a", "b", "c", "E1", "E2", "nu1", "nu2", "delta")},
                                    simultaneous=True)
    assert sp.simplify(sr.contact_pressure().subs(s["omega"], 0) - P0) == 0
    fit = InterferenceFit(delta=1.5e-5)
    st, st0 = rotating_fit_state(fit, 0.0), fit_state(fit)
    assert st.contact_pressure == pytest.approx(st0.contact_pressure, rel=1e-13)
    assert st.interference_loss == 0.0 and st.effective_interference == pytest.approx(1.5e-5, rel=1e-15)
    P, b, c, a = st0.contact_pressure, 0.0125, 0.03, 0.0075
    assert st.sleeve_hoop_stress == pytest.approx(P * (c**2 + b**2) / (c**2 - b**2), rel=1e-12)  # Lame, hub bore
    assert st.shaft_hoop_stress == pytest.approx(gf.shaft_hoop_stress(a, b, P, b), rel=1e-12)


def test_rotating_fit_is_a_static_fit_with_the_effective_interference():
    fit = InterferenceFit(delta=np.array([1e-5, 1.5e-5, 2e-5]), sleeve=Material(2.0e11, 0.29, 7600.0))
    w = 1300.0
    st = rotating_fit_state(fit, w)
    static = fit_state(InterferenceFit(delta=st.effective_interference, sleeve=fit.sleeve)).contact_pressure
    np.testing.assert_allclose(st.contact_pressure, static, rtol=1e-12)
    # the loss is the difference of the free growths (Timoshenko and Goodier's free-ring displacements)
    a, b, c = 0.0075, 0.0125, 0.03
    u_bore = 7600.0 * w**2 * b / (4 * 2.0e11) * ((3 + 0.29) * c**2 + (1 - 0.29) * b**2)  # sleeve, inner rim
    u_shaft = 7850.0 * w**2 * b / (4 * 2.1e11) * ((3 + 0.3) * a**2 + (1 - 0.3) * b**2)  # shaft, outer rim
    assert st.interference_loss[0] == pytest.approx(u_bore - u_shaft, rel=1e-12)


def test_opening_speed_zeroes_the_pressure_and_scales_with_the_root_of_delta():
    fit = InterferenceFit(delta=1.5e-5)
    w = float(opening_speed(fit))
    assert rotating_fit_state(fit, w).contact_pressure == pytest.approx(0.0, abs=1e-6 * fit_state(fit).contact_pressure)
    assert float(opening_speed(InterferenceFit(delta=6e-6 / 4 * 10))) == pytest.approx(w, rel=1e-12)
    assert float(opening_speed(InterferenceFit(delta=1.5e-5 / 4))) == pytest.approx(w / 2, rel=1e-12)
    assert interference_loss(fit, w) == pytest.approx(1.5e-5, rel=1e-12)
    # a shaft heavier than its sleeve grows faster: the fit tightens and never opens
    tight = InterferenceFit(delta=1.5e-5, shaft_inner_radius=0.0, shaft=Material(rho=20000.0),
                            sleeve=Material(rho=500.0))
    assert interference_loss(tight, 1000.0) < 0 and np.isinf(opening_speed(tight))


def test_sleeve_factors_follow_the_reading_at_the_effective_interference():
    m = paper_model()
    st = paper_stiffness()
    speeds = np.array([0.0, 580.0, 1200.0])
    f = loosening_factors(m, speeds, **st)
    np.testing.assert_allclose(f[0], 1.0, rtol=0, atol=0)
    opts = {k: st[k] for k in ("section", "units")}
    for j, (fit, s) in enumerate(zip(sleeve_fits(m), m.sleeves)):
        w = speeds[2] * m.shaft(s.shaft).speed_ratio
        d_eff = fit.delta - interference_loss(fit, w)
        ref = bending_stiffness(InterferenceFit(**{**fit.__dict__, "delta": d_eff}), st["stiffness_model"], **opts) \
            / bending_stiffness(fit, st["stiffness_model"], **opts)
        assert f[2, j] == pytest.approx(float(ref), rel=1e-12)
    # the outer sleeve turns at r_u: its loss is that of the same fit at r_u times the speed
    d = effective_interference(m, [1000.0])[0]
    fit3 = sleeve_fits(m)[2]
    assert d[2] == pytest.approx(fit3.delta - interference_loss(fit3, 1000.0 * m.shaft("outer").speed_ratio), rel=1e-14)
    assert d[0] > d[2]  # the larger, faster outer sleeve loosens more


def test_an_opening_fit_is_refused_or_clipped():
    m = paper_model()
    w_open = float(opening_speed(sleeve_fits(m)[2])) / m.shaft("outer").speed_ratio
    with pytest.raises(ParameterError, match="opens") as err:
        effective_interference(m, [1.01 * w_open])
    # the message names the reference speed at which the outer sleeve (at r_u times it) opens
    assert float(re.search(r"below (\S+) rad/s", str(err.value)).group(1)) == pytest.approx(w_open, rel=1e-5)
    d = effective_interference(m, [1.01 * w_open], opened="clip")
    assert d[0, 2] == pytest.approx(1e-12) and d[0, 0] > 0


def test_loosened_runup():
    """The segmented march with static fits reproduces the one-piece run-up's peak (1e-4; measured 6e-6); with
    loosening the peak moves, by less than 1e-3 on the preset (its peak lies at low speed)."""
    from msds.uncertainty import RotorProblem

    p = RotorProblem(response="runup", target="peak", degree=0.6, speed_end=800.0)
    x = np.array([[0.0, 0.0, 0.0], [1.0, -1.0, 0.5]])
    ref = p.run(x).peak_amplitude
    s0 = loosened_runup(p, x, segments=8, loosening=False)
    np.testing.assert_allclose(s0.peak_amplitude, ref, rtol=1e-4)
    s1 = loosened_runup(p, x, segments=8)
    change = s1.peak_amplitude / s0.peak_amplitude - 1
    assert np.all(change != 0) and np.all(np.abs(change) < 1e-3)
    assert s1.x.shape == (2, s1.t.size) and np.all(np.diff(s1.t) > 0)
    with pytest.raises(ParameterError, match="variables"):
        loosened_runup(RotorProblem(response="runup", variables="stiffness"), None)


def test_diametral_reading_loses_twice_the_radial_loss():
    m = paper_model()
    rad = effective_interference(m, [900.0])
    dia = effective_interference(m, [900.0], interference=[2 * s.interference for s in m.sleeves], reading="diametral")
    np.testing.assert_allclose(dia, 2 * rad, rtol=1e-14)
    f = loosening_factors(m, [900.0], "contracted", reading="diametral",
                          interference=[2 * s.interference for s in m.sleeves],
                          base_interference=[2 * s.interference for s in m.sleeves])
    g = loosening_factors(m, [900.0], "contracted")
    np.testing.assert_allclose(f, g, rtol=1e-12)


def test_interface_and_bore_hoop_stresses_at_speed_superpose_lame_and_the_rotating_disc():
    """Linear elasticity superposes: each hoop stress is Lame's for the contact pressure P plus the free rotating
    annulus's (Timoshenko and Goodier, Sec. 32, k = (3 + nu)/8 rho w^2):
    sleeve at b: P (c^2 + b^2)/(c^2 - b^2) + k2 (2 c^2 + b^2 - (1 + 3 nu2)/(3 + nu2) b^2);
    shaft at b: -P (b^2 + a^2)/(b^2 - a^2) + k1 (2 a^2 + b^2 - (1 + 3 nu1)/(3 + nu1) b^2);
    shaft bore: -2 P b^2/(b^2 - a^2) + k1 (2 b^2 + 2 (1 - nu1)/(3 + nu1) a^2).
    Dissimilar densities and Poisson ratios, so that a material mixed up shows (1e-12: rounding)."""
    a, b, c, w = 0.0075, 0.0125, 0.03, 1300.0
    nu1, rho1, nu2, rho2 = 0.3, 7850.0, 0.29, 7600.0
    fit = InterferenceFit(delta=1.5e-5, shaft=Material(2.1e11, nu1, rho1), sleeve=Material(2.0e11, nu2, rho2))
    st = rotating_fit_state(fit, w)
    P = float(st.contact_pressure)
    k1, k2 = (3 + nu1) / 8 * rho1 * w**2, (3 + nu2) / 8 * rho2 * w**2
    assert st.sleeve_hoop_stress == pytest.approx(
        P * (c**2 + b**2) / (c**2 - b**2) + k2 * (2 * c**2 + b**2 - (1 + 3 * nu2) / (3 + nu2) * b**2), rel=1e-12)
    assert st.shaft_hoop_stress == pytest.approx(
        -P * (b**2 + a**2) / (b**2 - a**2) + k1 * (2 * a**2 + b**2 - (1 + 3 * nu1) / (3 + nu1) * b**2), rel=1e-12)
    assert st.shaft_bore_hoop_stress == pytest.approx(
        -2 * P * b**2 / (b**2 - a**2) + k1 * (2 * b**2 + 2 * (1 - nu1) / (3 + nu1) * a**2), rel=1e-12)


def test_a_diametral_fit_is_the_radial_fit_of_half_its_interference():
    """The same fit given as 2 delta diametral or delta radial: the same pressure and opening speed at speed,
    and an effective interference twice the radial one (the loss is radial; 1e-13: rounding)."""
    rad, dia = InterferenceFit(delta=1.5e-5), InterferenceFit(delta=3e-5, reading="diametral")
    sr_, sd = rotating_fit_state(rad, 2500.0), rotating_fit_state(dia, 2500.0)
    assert sd.contact_pressure == pytest.approx(sr_.contact_pressure, rel=1e-13)
    assert sd.effective_interference == pytest.approx(2 * sr_.effective_interference, rel=1e-13)
    assert float(opening_speed(dia)) == pytest.approx(float(opening_speed(rad)), rel=1e-13)
    assert sd.opening_speed == pytest.approx(float(opening_speed(rad)), rel=1e-13)



def test_a_loosened_segment_takes_the_factors_of_its_middle_speed():
    """One segment from 2000 to 2100 rad/s is the one-piece run-up (RotorProblem.run, with the sleeve factors
    given as a stiffness sample) at the factors of the fits at 2050 rad/s, as documented: the same march, so to
    rounding (1e-9 of the trace's largest value); the factors at 2000 rad/s would move the trace by about 1e-5."""
    import dataclasses

    from msds.uncertainty import RotorProblem

    p = RotorProblem(response="runup", target="peak", degree=0.6, speed_start=2000.0, speed_end=2100.0)
    f = loosening_factors(p.model(), [2050.0], p.stiffness_model, **dict(p.stiffness_options))[0]
    ref = dataclasses.replace(p, variables="stiffness").run((f - 1) / p.degree).x
    x = loosened_runup(p, None, segments=1).x
    np.testing.assert_allclose(x, ref, rtol=0, atol=1e-9 * np.abs(ref).max())


def test_a_solid_shaft_s_centre_hoop_stress_is_finite():
    """A solid shaft under the contact pressure is in uniform compression -P, and a spinning solid disc has the
    hoop stress (3 + nu)/8 rho w^2 b^2 at its centre (Timoshenko and Goodier, Sec. 32): their sum at the axis
    (1e-9: the axis is taken at 1e-9 b)."""
    b, w, nu, rho = 0.0125, 1300.0, 0.3, 7850.0
    st = rotating_fit_state(InterferenceFit(delta=1e-5, shaft_inner_radius=0.0), w)
    assert st.shaft_bore_hoop_stress == pytest.approx(
        -float(st.contact_pressure) + (3 + nu) / 8 * rho * w**2 * b**2, rel=1e-9)
