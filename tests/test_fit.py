"""Interference fit against the textbook shrink-fit formula and its own compatibility condition."""

import numpy as np
import pytest

from msds.fit import InterferenceFit, Material, bending_stiffness, fit_state, stiffness_table
from msds._validate import ParameterError
from msds.symbolic import units_check


def shigley_pressure(delta_r, a, b, c, E1, nu1, E2, nu2):
    """Budynas & Nisbett, Shigley's MED 10th ed., eq. (3-56), typed in independently (radii, radial delta)."""
    outer = b / E2 * ((c**2 + b**2) / (c**2 - b**2) + nu2)
    inner = b / E1 * ((b**2 + a**2) / (b**2 - a**2) - nu1)
    return delta_r / (outer + inner)


def test_pressure_matches_shigley_and_notes_value():
    fit = InterferenceFit(delta=1.5e-5)
    P = fit_state(fit).contact_pressure
    assert P == pytest.approx(shigley_pressure(1.5e-5, 0.0075, 0.0125, 0.03, 2.1e11, 0.3, 2.1e11, 0.3), rel=1e-12)
    assert P == pytest.approx(71e6, rel=0.01)  # NOTES.md: about 71 MPa


def test_dissimilar_materials_and_solid_shaft():
    fit = InterferenceFit(delta=1e-5, shaft_inner_radius=0.0, shaft=Material(E=2.0e11, nu=0.29),
                          sleeve=Material(E=1.1e11, nu=0.34))
    P = fit_state(fit).contact_pressure
    assert P == pytest.approx(shigley_pressure(1e-5, 0.0, 0.0125, 0.03, 2.0e11, 0.29, 1.1e11, 0.34), rel=1e-12)
    # Solid shaft: uniform compression, u(r) = -(1 - nu) P r / E.
    assert fit_state(fit).u_outer == pytest.approx(-(1 - 0.29) * P * 0.0125 / 2.0e11, rel=1e-12)


@pytest.mark.parametrize("delta", [5e-6, 1.5e-5, 2e-5])
def test_compatibility_to_round_off(delta):
    fit = InterferenceFit(delta=delta)
    st = fit_state(fit)
    assert st.u_sleeve - st.u_outer - delta == pytest.approx(0, abs=1e-15 * delta + 1e-20)


def test_signs():
    st = fit_state(InterferenceFit(delta=1e-5))
    assert st.contact_pressure > 0
    assert st.sigma_outer == pytest.approx(-st.contact_pressure, rel=1e-14)
    assert st.u_outer < 0 and st.u_inner < 0 and st.u_sleeve > 0


def test_diametral_reading_halves_pressure():
    r = fit_state(InterferenceFit(delta=1.5e-5)).contact_pressure
    d = fit_state(InterferenceFit(delta=1.5e-5, reading="diametral")).contact_pressure
    assert d == pytest.approx(r / 2, rel=1e-14)


def test_model_values_and_bounds():
    fit = InterferenceFit(delta=1.5e-5)
    a, b, c, E = 0.0075, 0.0125, 0.03, 2.1e11
    I1, I2 = np.pi / 4 * (b**4 - a**4), np.pi / 4 * (c**4 - b**4)
    assert bending_stiffness(fit, "shaft") == pytest.approx(E * I1, rel=1e-14)
    assert bending_stiffness(fit, "shaft") == pytest.approx(3505, rel=1e-3)  # NOTES.md
    assert bending_stiffness(fit, "bonded") == pytest.approx(E * (I1 + I2), rel=1e-14)
    assert bending_stiffness(fit, "partial", eta=0.0) == pytest.approx(E * I1, rel=1e-14)
    assert bending_stiffness(fit, "partial", eta=1.0) == pytest.approx(E * (I1 + I2), rel=1e-14)
    # The fit contracts the section: about -0.2 % (NOTES.md).
    rel = bending_stiffness(fit, "contracted") / (E * I1) - 1
    assert -0.003 < rel < -0.001
    # pi/64 with radii is 16 times too small: EI = 219 (NOTES.md).
    lit = bending_stiffness(fit, "literal") - (bending_stiffness(fit, "literal", section="pi/4")
                                                - bending_stiffness(fit, "contracted"))
    assert lit == pytest.approx(bending_stiffness(fit, "contracted") / 16, rel=1e-12)
    assert lit == pytest.approx(219, rel=0.01)


def test_literal_unit_system_dependence():
    fit = InterferenceFit(delta=1.5e-5)
    ei = bending_stiffness(fit, "contracted")
    si = bending_stiffness(fit, "literal", section="pi/4", units="SI") / ei - 1
    mm = bending_stiffness(fit, "literal", section="pi/4", units="mm-N-MPa") / ei - 1
    assert si == pytest.approx(0.006, rel=0.05)       # +0.6 % in SI (NOTES.md)
    assert mm == pytest.approx(6e-9, rel=0.05)        # +6e-9 in mm-N-MPa
    assert si / mm == pytest.approx(1e6, rel=1e-6)  # mm is a 6e-9 difference of O(1) numbers


def test_units_of_eq13_terms():
    dims = units_check.term_dimensions()
    assert dims["EI"] == {"mass": 1, "length": 3, "time": -2}          # N m^2
    assert dims["pi b sigma u_o"] == {"mass": 1, "length": 1, "time": -2}  # N
    units = units_check.term_units()
    import sympy.physics.units as u
    assert units["EI"].has(u.newton) and units["EI"].has(u.meter)
    assert not units["pi b sigma u_o"].has(u.meter)


def test_literal_grows_consistent_shrinks_with_delta():
    f = InterferenceFit(delta=np.linspace(5e-6, 2e-5, 5))
    assert np.all(np.diff(bending_stiffness(f, "literal")) > 0)
    assert np.all(np.diff(bending_stiffness(f, "contracted")) < 0)


def test_table_flags():
    t = stiffness_table(InterferenceFit(delta=1e-5))
    assert {k for k, (_, ok, _) in t.items() if not ok} == {"literal", "literal_pi4", "literal_mm"}


@pytest.mark.parametrize("kwargs,name", [
    (dict(delta=0.0), r"^delta must be > 0, got 0.0"),
    (dict(delta=-1e-5), r"^delta must be > 0, got -1e-05"),
    (dict(delta=float("nan")), r"^delta must be finite, got nan"),
    (dict(delta="1e-5"), r"^delta must be a number, got a string"),
    (dict(delta=1e-5, sleeve_outer_radius=0.0125), r"^sleeve_outer_radius must be > shaft_outer_radius=0.0125"),
    (dict(delta=1e-5, shaft_inner_radius=0.02), r"^shaft_inner_radius must be < shaft_outer_radius=0.0125, got 0.02"),
    (dict(delta=1e-5, reading="diameter"), r"^reading must be one of 'radial', 'diametral'; got 'diameter'"),
    (dict(delta=1e-3), r"^delta must give a radial interference below 1 % of shaft_outer_radius"),
])
def test_bad_fit_input_names_parameter(kwargs, name):
    with pytest.raises(ParameterError, match=name):
        InterferenceFit(**kwargs)


@pytest.mark.parametrize("kwargs,name", [(dict(E=0), r"^E must be > 0, got 0"),
                                         (dict(nu=0.5), r"^nu must be in \(-1.0, 0.5\), got 0.5"),
                                         (dict(nu=-1.0), r"^nu must be in \(-1.0, 0.5\), got -1.0"),
                                         (dict(rho=-1), r"^rho must be > 0, got -1"),
                                         (dict(E="2e11"), r"^E must be a number, got a string"),
                                         (dict(rho=True), r"^rho must be a number, got a boolean")])
def test_bad_material(kwargs, name):
    with pytest.raises(ParameterError, match=name):
        Material(**kwargs)


def test_bad_model_options():
    fit = InterferenceFit(delta=1e-5)
    with pytest.raises(ParameterError, match=r"^model must be one of 'shaft', .*; got 'diameter'"):
        bending_stiffness(fit, "diameter")
    with pytest.raises(ParameterError, match=r"^eta must be in \[0.0, 1.0\], got 1.5"):
        bending_stiffness(fit, "partial", eta=1.5)
    with pytest.raises(ParameterError, match=r"^section must be one of 'pi/64', 'pi/4'; got 'pi/2'"):
        bending_stiffness(fit, "literal", section="pi/2")
    with pytest.raises(ParameterError, match=r"^units must be one of 'SI', 'mm-N-MPa'; got 'cgs'"):
        bending_stiffness(fit, "literal", units="cgs")


def test_displacements_match_lame_with_dissimilar_materials():
    """Lame's thick cylinders (plane stress).  Shaft, bore a free and pressure P at b:
    u(r) = -P b^2 / (E1 (b^2 - a^2)) [(1 - nu1) r + (1 + nu1) a^2 / r], at the bore -2 P a b^2 / (E1 (b^2 - a^2)).
    Sleeve, pressure P at b: u(b) = P b / E2 [(c^2 + b^2) / (c^2 - b^2) + nu2].  The two surfaces then close
    the interference.  Dissimilar materials and a non-default bore, so that a radius or a material mixed up
    shows (1e-12: rounding)."""
    a, b, c, E, nu, E2, nu2 = 0.006, 0.0125, 0.03, 2.0e11, 0.29, 1.1e11, 0.34
    fit = InterferenceFit(delta=1.2e-5, shaft_inner_radius=a, shaft=Material(E=E, nu=nu),
                          sleeve=Material(E=E2, nu=nu2))
    st = fit_state(fit)
    P = st.contact_pressure
    u = lambda r: -P * b**2 / (E * (b**2 - a**2)) * ((1 - nu) * r + (1 + nu) * a**2 / r)  # noqa: E731
    assert st.u_outer == pytest.approx(u(b), rel=1e-12)
    assert st.u_inner == pytest.approx(u(a), rel=1e-12)
    assert st.u_inner == pytest.approx(-2 * P * a * b**2 / (E * (b**2 - a**2)), rel=1e-12)
    assert st.u_sleeve == pytest.approx(P * b / E2 * ((c**2 + b**2) / (c**2 - b**2) + nu2), rel=1e-12)
    assert st.u_sleeve - st.u_outer == pytest.approx(1.2e-5, rel=1e-12)


def test_table_partial_row_uses_the_given_eta():
    """The table's partial-composite row is E1 I1 + eta E2 I2 for the eta passed (0 and 1: the two bounds)."""
    fit = InterferenceFit(delta=1.5e-5)
    a, b, c, E = 0.0075, 0.0125, 0.03, 2.1e11
    I1, I2 = np.pi / 4 * (b**4 - a**4), np.pi / 4 * (c**4 - b**4)
    assert stiffness_table(fit, eta=0.0)["partial"][0] == pytest.approx(E * I1, rel=1e-14)
    assert stiffness_table(fit, eta=1.0)["partial"][0] == pytest.approx(E * (I1 + I2), rel=1e-14)


def test_contracted_and_literal_stiffness_use_lame_bore_and_surface_displacements():
    """The contracted section is pi/4 [(b + u(b))^4 - (a + u(a))^4] with Lame's u at the surface AND at the bore
    (u(a) = -2 P a b^2 / (E1 (b^2 - a^2))), and Eq. (13)'s term is pi b P |u(b)|.  Dissimilar materials and a
    non-default bore (1e-12: rounding): the audit found u(a) replaced by u(b) passing every other test."""
    a, b, c, E, nu, E2, nu2 = 0.006, 0.0125, 0.03, 2.0e11, 0.29, 1.1e11, 0.34
    fit = InterferenceFit(delta=1.2e-5, shaft_inner_radius=a, shaft=Material(E=E, nu=nu),
                          sleeve=Material(E=E2, nu=nu2))
    P = shigley_pressure(1.2e-5, a, b, c, E, nu, E2, nu2)
    u_b = -P * b / E * ((b**2 + a**2) / (b**2 - a**2) - nu)
    u_a = -2 * P * a * b**2 / (E * (b**2 - a**2))
    contracted = E * np.pi / 4 * ((b + u_b) ** 4 - (a + u_a) ** 4)
    assert bending_stiffness(fit, "contracted") == pytest.approx(contracted, rel=1e-12)
    assert bending_stiffness(fit, "literal", section="pi/4") == pytest.approx(
        contracted + np.pi * b * P * abs(u_b), rel=1e-12)
    assert bending_stiffness(fit, "literal") == pytest.approx(contracted / 16 + np.pi * b * P * abs(u_b), rel=1e-12)
