"""Timoshenko shaft element: the published matrices, closed-form beam frequencies (at rest and spinning),
convergence to Euler-Bernoulli, and the model option."""

import numpy as np
import pytest
import scipy.linalg as sla
import sympy as sp

import msds
from msds._validate import ParameterError
from msds.fe.assembly import shear_parameter
from msds.generated import beam_element as gb
from msds.generated import timoshenko_element as gt
from msds.model_file import dump_model, loads_model
from msds.parameters import LinearBearing, Material, RotorModel, Shaft
from msds.symbolic import beam_element as sb
from msds.symbolic import timoshenko_element as st

RNG = np.random.default_rng(5)


def test_zero_shear_parameter_is_the_euler_bernoulli_element_exactly():
    s = st.symbols()
    tim, eb = st.element_matrices(), sb.element_matrices()
    for k in ("K", "M_T", "M_R", "G"):
        assert (tim[k].subs(s["Phi"], 0) - eb[k]).applyfunc(sp.simplify) == sp.zeros(8, 8), k


def test_shape_functions_solve_the_static_timoshenko_equations():
    s = st.symbols()
    z, L, Phi = s["z"], s["L"], s["Phi"]
    Nw, Np = st.shape_functions(z, L, Phi)
    for k in range(4):
        gam = sp.diff(Nw[k], z) - Np[k]
        assert sp.simplify(sp.diff(gam, z)) == 0  # constant shear force
        assert sp.simplify(Phi * L**2 * sp.diff(Np[k], z, 2) + 12 * gam) == 0  # moment equilibrium
    ends = [(Nw[k].subs(z, 0), Np[k].subs(z, 0), Nw[k].subs(z, L), Np[k].subs(z, L)) for k in range(4)]
    assert sp.Matrix(ends).applyfunc(sp.simplify) == sp.eye(4)


def _published(L, phi, EI=1.0, mu=1.0, rI=1.0):
    """Friswell, Penny, Garvey and Lees (2010), Sec. 5.4.2 (Nelson 1980), for a uniform element, in the 8x8 layout
    and signs of ROSS (petrobras/ross, ross/shaft_element.py, the same DOF convention as msds)."""
    c = 1 + phi
    m1, m2, m3, m4 = 468 + 882 * phi + 420 * phi**2, 66 + 115.5 * phi + 52.5 * phi**2, \
        162 + 378 * phi + 210 * phi**2, 39 + 94.5 * phi + 52.5 * phi**2
    m5, m7 = 12 + 21 * phi + 10.5 * phi**2, 9 + 21 * phi + 10.5 * phi**2
    m6, m8, m9, m10 = m4, m1, m2, m5
    Mt = mu * L / (1260 * c**2) * np.array([
        [m1, 0, 0, L * m2, m3, 0, 0, -L * m4],
        [0, m1, -L * m2, 0, 0, m3, L * m4, 0],
        [0, -L * m2, L**2 * m5, 0, 0, -L * m6, -L**2 * m7, 0],
        [L * m2, 0, 0, L**2 * m5, L * m6, 0, 0, -L**2 * m7],
        [m3, 0, 0, L * m6, m8, 0, 0, -L * m9],
        [0, m3, -L * m6, 0, 0, m8, L * m9, 0],
        [0, L * m4, -L**2 * m7, 0, 0, L * m9, L**2 * m10, 0],
        [-L * m4, 0, 0, -L**2 * m7, -L * m9, 0, 0, L**2 * m10]])
    g1, g2 = 252.0, 21 - 105 * phi
    g3, g4, g5 = g2, 28 + 35 * phi + 70 * phi**2, 7 + 35 * phi - 35 * phi**2
    g6 = g4
    Mr = rI / (210 * L * c**2) * np.array([
        [g1, 0, 0, L * g2, -g1, 0, 0, L * g3],
        [0, g1, -L * g2, 0, 0, -g1, -L * g3, 0],
        [0, -L * g2, L**2 * g4, 0, 0, L * g2, -L**2 * g5, 0],
        [L * g2, 0, 0, L**2 * g4, -L * g2, 0, 0, -L**2 * g5],
        [-g1, 0, 0, -L * g2, g1, 0, 0, -L * g3],
        [0, -g1, L * g2, 0, 0, g1, L * g3, 0],
        [0, -L * g3, -L**2 * g5, 0, 0, L * g3, L**2 * g6, 0],
        [L * g3, 0, 0, -L**2 * g5, -L * g3, 0, 0, L**2 * g6]])
    G = 2 * rI / (210 * L * c**2) * np.array([
        [0, g1, -L * g2, 0, 0, -g1, -L * g3, 0],
        [-g1, 0, 0, -L * g2, g1, 0, 0, -L * g3],
        [L * g2, 0, 0, L**2 * g4, -L * g2, 0, 0, -L**2 * g5],
        [0, L * g2, -L**2 * g4, 0, 0, -L * g2, L**2 * g5, 0],
        [0, -g1, L * g2, 0, 0, g1, L * g3, 0],
        [g1, 0, 0, L * g2, -g1, 0, 0, L * g3],
        [L * g3, 0, 0, -L**2 * g5, -L * g3, 0, 0, L**2 * g6],
        [0, L * g3, L**2 * g5, 0, 0, -L * g3, -L**2 * g6, 0]])
    k4 = 420 + 210 * phi + 105 * phi**2
    k5 = 210 - 210 * phi - 105 * phi**2
    K1 = np.array([
        [1260, 0, 0, L * 630, -1260, 0, 0, L * 630],
        [0, 1260, -L * 630, 0, 0, -1260, -L * 630, 0],
        [0, -L * 630, L**2 * k4, 0, 0, L * 630, L**2 * k5, 0],
        [L * 630, 0, 0, L**2 * k4, -L * 630, 0, 0, L**2 * k5],
        [-1260, 0, 0, -L * 630, 1260, 0, 0, -L * 630],
        [0, -1260, L * 630, 0, 0, 1260, L * 630, 0],
        [0, -L * 630, L**2 * k5, 0, 0, L * 630, L**2 * k4, 0],
        [L * 630, 0, 0, L**2 * k5, -L * 630, 0, 0, L**2 * k4]])
    K2 = np.array([
        [12, 0, 0, L * 6, -12, 0, 0, L * 6],
        [0, 12, -L * 6, 0, 0, -12, -L * 6, 0],
        [0, -L * 6, L**2 * 3, 0, 0, L * 6, L**2 * 3, 0],
        [L * 6, 0, 0, L**2 * 3, -L * 6, 0, 0, L**2 * 3],
        [-12, 0, 0, -L * 6, 12, 0, 0, -L * 6],
        [0, -12, L * 6, 0, 0, 12, L * 6, 0],
        [0, -L * 6, L**2 * 3, 0, 0, L * 6, L**2 * 3, 0],
        [L * 6, 0, 0, L**2 * 3, -L * 6, 0, 0, L**2 * 3]])
    K = EI / (105 * L**3 * c**2) * (K1 + 105 * phi * K2)
    return K, Mt, Mr, G


@pytest.mark.parametrize("phi", [0.0, 0.07, 0.6, 2.5])
def test_generated_matrices_equal_the_published_ones(phi):
    L, EI, mu, rI = RNG.uniform(0.02, 0.5), RNG.uniform(1e2, 1e5), RNG.uniform(1, 50), RNG.uniform(1e-5, 1e-2)
    K, Mt, Mr, G = _published(L, phi, EI, mu, rI)
    for got, ref in ((gt.shaft_stiffness(L, EI, phi), K), (gt.shaft_translational_mass(L, mu, phi), Mt),
                     (gt.shaft_rotary_inertia(L, rI, phi), Mr), (gt.shaft_gyroscopic(L, 2 * rI, phi), G)):
        np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())


def test_generated_matrices_equal_the_sympy_derivation():
    s = st.symbols()
    mats = st.element_matrices()
    for name, key, arg in (("shaft_stiffness", "K", "EI"), ("shaft_translational_mass", "M_T", "mu"),
                           ("shaft_rotary_inertia", "M_R", "rId"), ("shaft_gyroscopic", "G", "rIp")):
        L, p, phi = RNG.uniform(0.01, 1.0), RNG.uniform(0.1, 1e4), RNG.uniform(0, 3)
        ref = np.array(mats[key].subs({s["L"]: L, s[arg]: p, s["Phi"]: phi}), dtype=float)
        np.testing.assert_allclose(getattr(gt, name)(L, p, phi), ref, rtol=1e-13, atol=1e-13 * np.abs(ref).max())
    nu, mm = sp.symbols("nu m", real=True)
    for nu_, m_ in ((0.3, 0.0), (0.29, 0.6), (0.0, 0.95)):
        ref = float(st.shear_coefficient_cowper().subs({nu: nu_, mm: m_}))
        assert gt.shear_coefficient(nu_, m_) == pytest.approx(ref, rel=1e-14)
    # Cowper (1966): solid 6(1+nu)/(7+6nu); a thin tube tends to 2(1+nu)/(4+3nu)
    assert float(st.shear_coefficient_cowper().subs({nu: 0.3, mm: 0})) == pytest.approx(7.8 / 8.8, rel=1e-14)
    assert float(st.shear_coefficient_cowper().subs({nu: 0.3, mm: 1})) == pytest.approx(2.6 / 4.9, rel=1e-14)


def test_shear_parameter_and_cowper_coefficient_match_ross():
    """ROSS's docstring: steel (E 2.11e11, G 8.12e10), L 0.5 m, bore 0.05 m, outer diameter 0.1 m:
    phi = 0.15712684729."""
    E, G = 2.11e11, 8.12e10
    sh = Shaft("s", (0.0, 0.5), 0.05, 0.025, Material(E, E / (2 * G) - 1, 7810.0), beam="timoshenko")
    assert shear_parameter(sh)[0] == pytest.approx(0.1571268472906404, rel=1e-12)
    assert gt.shear_coefficient(0.3, 0.0) == pytest.approx(6 * 1.3 / (7 + 1.8), rel=1e-14)  # solid section
    assert shear_parameter(Shaft("e", (0.0, 0.5), 0.05, 0.025))[0] == 0.0  # Euler-Bernoulli


def _beam(L, r, n, beam, kappa=None, E=2.1e11, nu=0.3, rho=7850.0):
    sh = Shaft("b", tuple(np.linspace(0.0, L, n + 1)), r, 0.0, Material(E, nu, rho), beam=beam, shear_coefficient=kappa)
    return RotorModel((sh,))


def _pinned_frequencies(model, k=4):
    """Lowest ``k`` distinct undamped frequencies with x = y = 0 at both ends (rotations free), rad/s."""
    rot = msds.assemble(model)
    n = rot.n_dof
    fixed = [0, 1, n - 4, n - 3]
    free = np.setdiff1d(np.arange(n), fixed)
    w2 = sla.eigh(rot.K[np.ix_(free, free)], rot.M[np.ix_(free, free)], eigvals_only=True)
    return np.sqrt(w2[::2][:k])  # each frequency twice (x and y planes)


def _timoshenko_ss(n, L, r, kappa, E=2.1e11, nu=0.3, rho=7850.0, spin=0.0):
    r"""Closed form for a simply supported uniform Timoshenko shaft, mode n: with u = U sin(a z), psi = P cos(a z)
    (a = n pi / L), det [[kGA a^2 - rho A w^2, -kGA a], [-kGA a, EI a^2 + kGA - rho I w^2 + s rho Ip Spin w]] = 0;
    s = +1 forward, -1 backward whirl (at rest: Timoshenko 1921, the two-root frequency equation)."""
    A, I = np.pi * r**2, np.pi * r**4 / 4
    kGA = kappa * E / (2 * (1 + nu)) * A
    a = n * np.pi / L
    out = []
    for s in (1, -1):
        p1 = np.poly1d([-rho * A, 0, kGA * a**2])
        p2 = np.poly1d([-rho * I, s * rho * 2 * I * spin, E * I * a**2 + kGA])
        roots = (p1 * p2 - kGA**2 * a**2).roots
        out.append(min(x.real for x in roots if abs(x.imag) < 1e-6 * abs(x) and x.real > 0))
    return out  # (forward, backward)


def test_simply_supported_thick_beam_converges_to_the_closed_form():
    """A solid steel shaft, L/d = 5: with 80 elements the first three frequencies are within 3e-4 of the Timoshenko
    closed form, and the error falls fourfold from 40 to 80 elements (second order, within 10 %); Euler-Bernoulli
    is 3.5 % to 22 % too high (so the test discriminates)."""
    L, r, kappa = 0.5, 0.05, 0.85
    ref = np.array([_timoshenko_ss(n, L, r, kappa)[0] for n in (1, 2, 3)])
    e40 = _pinned_frequencies(_beam(L, r, 40, "timoshenko", kappa), 3) / ref - 1
    e80 = _pinned_frequencies(_beam(L, r, 80, "timoshenko", kappa), 3) / ref - 1
    assert np.all(np.abs(e80) < 3e-4)
    np.testing.assert_allclose(e40 / e80, 4.0, rtol=0.1)
    eb = _pinned_frequencies(_beam(L, r, 80, "euler-bernoulli"), 3)
    assert np.all(eb / ref - 1 > 0.03)


def test_spinning_shaft_forward_and_backward_match_the_closed_form():
    """Gyroscopic coupling with shear: at 3000 rad/s the first two forward and backward frequencies of a pinned
    (stiff end bearings, 1e13 N/m) thick shaft within 0.1 % of the closed form."""
    L, r, kappa, spin = 0.5, 0.05, 0.85, 3000.0
    sh = Shaft("b", tuple(np.linspace(0.0, L, 41)), r, 0.0, Material(), beam="timoshenko", shear_coefficient=kappa)
    bear = [LinearBearing(f"b{i}", "b", i, 1e13, 1e13) for i in (0, 40)]
    m = msds.modes(msds.assemble(RotorModel((sh,), bearings=bear)), spin, n_modes=8)
    fw = [f for f, w in zip(m.natural_frequencies, m.whirl) if w == "forward"]
    bw = [f for f, w in zip(m.natural_frequencies, m.whirl) if w == "backward"]
    for n in (1, 2):
        f_ref, b_ref = _timoshenko_ss(n, L, r, kappa, spin=spin)
        assert fw[n - 1] == pytest.approx(f_ref, rel=1e-3)
        assert bw[n - 1] == pytest.approx(b_ref, rel=1e-3)
        assert fw[n - 1] > bw[n - 1]


@pytest.mark.parametrize("r", [0.01, 0.005])
def test_slender_beam_converges_to_euler_bernoulli(r):
    """Against Euler-Bernoulli (which has the rotary inertia too), shear lowers mode n by
    (1/2) (a r_g)^2 E / (kappa G) to first order, a = n pi / L, r_g^2 = r^2 / 4: within 3 % of that at L/r = 200
    and 400 (so the difference vanishes like (r/L)^2), and below 1e-3."""
    L, n_el = 2.0, 30
    tim = _pinned_frequencies(_beam(L, r, n_el, "timoshenko"), 3)
    eb = _pinned_frequencies(_beam(L, r, n_el, "euler-bernoulli"), 3)
    kappa = gt.shear_coefficient(0.3, 0.0)
    est = 0.5 * (np.arange(1, 4) * np.pi / L * r / 2) ** 2 * 2 * 1.3 / kappa
    np.testing.assert_allclose(1 - tim / eb, est, rtol=0.03)
    assert np.all(1 - tim / eb < 1e-3)


def test_default_is_euler_bernoulli_and_unchanged():
    m = msds.paper_model()
    assert all(s.beam == "euler-bernoulli" and s.shear_coefficient is None for s in m.shafts)
    a = msds.assemble(m, "literal")
    b = msds.assemble(m.with_beam("euler-bernoulli"), "literal")
    for name in ("M", "K_base", "K_sleeves", "C", "G"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    # the element functions themselves: Phi = 0 is the Euler-Bernoulli element to rounding
    L, EI = 0.04, 3.5e3
    np.testing.assert_allclose(gt.shaft_stiffness(L, EI, 0.0), gb.shaft_stiffness(L, EI), rtol=1e-15, atol=0)


def test_the_paper_rotor_with_timoshenko_shafts():
    """Shear only softens: every frequency at rest drops, by less than 10 % for the lowest six; the sleeve span's
    Phi uses its own K_i."""
    from msds.presets.paper_rotor import paper_stiffness

    st_ = paper_stiffness()
    m = msds.paper_model()
    fa = msds.modes(msds.assemble(m, **st_), 0.0).natural_frequencies[::2][:6]
    fb = msds.modes(msds.assemble(m.with_beam("timoshenko"), **st_), 0.0).natural_frequencies[::2][:6]
    assert np.all(fb < fa) and np.all(fb > 0.9 * fa)


def test_model_files_keep_the_beam_and_stay_backward_compatible():
    m = msds.paper_model()
    text = dump_model(m)
    assert "beam" not in text and "shear_coefficient" not in text  # the defaults are not written
    t = m.with_beam("timoshenko", 0.6)
    back = loads_model(dump_model(t))
    assert all(s.beam == "timoshenko" and s.shear_coefficient == 0.6 for s in back.shafts)
    assert back == t


def test_bad_beam_options_are_refused():
    with pytest.raises(ParameterError, match="beam must be one of"):
        Shaft("s", (0.0, 1.0), 0.01, beam="rayleigh")
    with pytest.raises(ParameterError, match="shear_coefficient"):
        Shaft("s", (0.0, 1.0), 0.01, beam="timoshenko", shear_coefficient=0.0)


def test_a_sleeve_span_uses_its_own_bending_stiffness_in_phi():
    """In a span, Phi = 12 K_i / (kappa G A L^2) with the shaft section's shear stiffness kappa G A."""
    from msds.presets.paper_rotor import paper_stiffness

    m = msds.paper_model().with_beam("timoshenko")
    rot = msds.assemble(m, **paper_stiffness())
    sh = m.shaft("inner")
    e = m.sleeve_elements(m.sleeves[0])[0]
    ro, ri = sh.outer_radius[e], sh.inner_radius[e]
    kGA = gt.shear_coefficient(sh.material.nu, ri / ro) * sh.material.E / 2.6 * np.pi * (ro**2 - ri**2)
    L, Ki = sh.lengths[e], rot.sleeve_K_i[0]
    phi = 12 * Ki / (kGA * L**2)
    Ke = gt.shaft_stiffness(L, Ki, phi)
    g0 = 4 * e
    np.testing.assert_allclose(rot.K_sleeves[0][g0:g0 + 8, g0:g0 + 8], Ke, rtol=1e-12)
    # the mass of shaft and sleeve on the span uses the same shape functions: the coupling block between the
    # span's two nodes (no other element contributes to it)
    c, rho_s, rho = m.sleeves[0].outer_radius, m.sleeves[0].material.rho, sh.material.rho
    Me = (gt.shaft_translational_mass(L, rho * np.pi * (ro**2 - ri**2), phi)
          + gt.shaft_rotary_inertia(L, rho * np.pi / 4 * (ro**4 - ri**4), phi)
          + gt.shaft_translational_mass(L, rho_s * np.pi * (c**2 - ro**2), phi)
          + gt.shaft_rotary_inertia(L, rho_s * np.pi / 4 * (c**4 - ro**4), phi))
    np.testing.assert_allclose(rot.M[g0:g0 + 4, g0 + 4:g0 + 8], Me[:4, 4:], rtol=1e-12)
