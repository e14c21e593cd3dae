"""The FE model and modal solvers against independent truths."""

import math

import numpy as np
import pytest

from msds._validate import ParameterError
from msds.fe import assemble
from msds.parameters import (Disc, LinearBearing, MagneticBearing, Material, RotorModel, Shaft, ShaftBearing,
                             Sleeve)
from msds.solvers import campbell, critical_speeds, modes

STEEL = Material(E=211e9, nu=0.3, rho=7810.0)


def single_shaft(n_el=6, length=1.5, d=0.05, k=1e6, discs=True, rho=7810.0):
    mat = Material(E=211e9, nu=0.3, rho=rho)
    z = np.linspace(0, length, n_el + 1)
    sh = Shaft("s", tuple(z), d / 2, 0.0, mat)
    ds = ()
    if discs:
        ds = (Disc.from_geometry("d1", "s", n_el // 3, density=7810, thickness=0.07, outer_radius=0.14,
                                 inner_radius=0.025),
              Disc.from_geometry("d2", "s", 2 * n_el // 3, density=7810, thickness=0.07, outer_radius=0.175,
                                 inner_radius=0.025))
    brg = (LinearBearing("b1", "s", 0, k, k), LinearBearing("b2", "s", n_el, k, k))
    return RotorModel((sh,), ds, (), brg)


def test_friswell_example_5_9_1():
    """Friswell et al. (2010) Example 5.9.1, values computed by ROSS (docs/examples/example_05_09_01.rst).

    ROSS uses Timoshenko elements (shear and rotary inertia); ours are Euler-Bernoulli with rotary
    inertia, so ours are slightly higher: within 0.5 % for the two bearing-dominated pairs and 3 % for
    the third (bending) pair, where shear matters.
    """
    r = assemble(single_shaft())
    m0 = modes(r, 0.0, n_modes=6).natural_frequencies
    ross0 = np.array([86.65811435, 86.65811435, 274.31285391, 274.31285391, 716.78631221, 716.78631221])
    rel = m0 / ross0 - 1
    assert np.all(rel >= -1e-4)
    assert np.all(np.abs(rel[:4]) < 0.005) and np.all(np.abs(rel[4:]) < 0.03)
    m4 = modes(r, 4000 * np.pi / 30, n_modes=6).natural_frequencies
    ross4 = np.array([85.389467, 87.7958637, 251.78460413, 294.71333087, 600.17936195, 827.07536193])
    rel4 = m4 / ross4 - 1
    assert np.all(np.abs(rel4[:4]) < 0.005) and np.all(np.abs(rel4[4:]) < 0.03)


def test_simply_supported_limit():
    """Very stiff end bearings, no discs: (n pi)^2 sqrt(EI/(rho A L^4)), rotary inertia a tiny correction."""
    L, d = 1.0, 0.01
    r = assemble(single_shaft(n_el=20, length=L, d=d, k=1e12, discs=False))
    w = modes(r, 0.0, n_modes=6).natural_frequencies[::2]
    EI, mu = 211e9 * np.pi * d**4 / 64, 7810 * np.pi * d**2 / 4
    exact = np.array([(k * np.pi) ** 2 * np.sqrt(EI / (mu * L**4)) for k in (1, 2, 3)])
    np.testing.assert_allclose(w, exact, rtol=2e-3)


def test_jeffcott_rotor():
    """Light shaft, central disc, flexible supports: w^2 = k_eff / m, 1/k_eff = L^3/(48 EI) + 1/(2 k_b)."""
    L, d, kb, m = 0.8, 0.02, 5e5, 12.0
    mat = Material(E=2.0e11, nu=0.3, rho=1e-3)  # massless shaft
    sh = Shaft("s", tuple(np.linspace(0, L, 9)), d / 2, 0.0, mat)
    model = RotorModel((sh,), (Disc("d", "s", 4, m, 0.05, 0.1),),
                       bearings=(LinearBearing("a", "s", 0, kb, kb), LinearBearing("b", "s", 8, kb, kb)))
    EI = 2.0e11 * np.pi * d**4 / 64
    k_eff = 1 / (L**3 / (48 * EI) + 1 / (2 * kb))
    for speed in (0.0, 1000.0):  # the central disc does not tilt in this mode: no gyroscopic shift
        w = modes(assemble(model), speed, n_modes=2).natural_frequencies
        np.testing.assert_allclose(w, np.sqrt(k_eff / m), rtol=1e-6)


def test_forward_backward_split_and_conical_asymptote():
    """Overhung disc: forward branch rises, backward falls; the forward conical one tends to (Ip/Id) Omega."""
    sh = Shaft("s", (0.0, 0.2, 0.4, 0.5), 0.02, 0.0, STEEL)
    disc = Disc.from_geometry("d", "s", 3, density=7810, thickness=0.03, outer_radius=0.15, inner_radius=0.02)
    model = RotorModel((sh,), (disc,), (),
                       (LinearBearing("a", "s", 0, 1e8, 1e8), LinearBearing("b", "s", 2, 1e8, 1e8)))
    r = assemble(model)
    c = campbell(r, np.linspace(0, 3000, 61), n_modes=4)
    f0, f1 = c.frequencies[0], c.frequencies[-1]
    fw = np.array([w == "forward" for w in c.whirl[-1]])
    assert np.all(f1[fw] > f0[fw]) and np.all(f1[~fw] < f0[~fw])
    # At very high speed one forward mode's frequency grows in proportion to speed, with slope Ip/Id
    # (shaft polar inertia is small against the disc's).
    a, b = modes(r, 1e5), modes(r, 2e5)
    slope = [fb / 2e5 for fb, wb in zip(b.natural_frequencies, b.whirl)
             if wb == "forward" and np.min(np.abs(a.natural_frequencies / fb - 0.5)) < 0.01]
    assert len(slope) == 1
    assert slope[0] == pytest.approx(disc.Ip / disc.Id, rel=0.02)


def test_gyroscopic_skew_and_matrices_symmetric(paper_rotor):
    r = paper_rotor
    for G in r.G:
        np.testing.assert_allclose(G, -G.T, atol=0)
    for A in (r.M, r.K, r.C):
        np.testing.assert_allclose(A, A.T, atol=1e-9 * np.abs(A).max())
    assert np.all(np.linalg.eigvalsh(r.M) > 0)
    assert np.all(np.linalg.eigvalsh(r.K) > 0)  # the AMBs hold every rigid-body motion


def test_node_renumbering_invariance(paper_model):
    m = paper_model
    swapped = RotorModel(m.shafts[::-1], m.discs[::-1], m.sleeves, m.bearings[::-1], name=m.name)
    for speed in (0.0, 580.0):
        a = modes(assemble(m), speed, n_modes=12).eigenvalues
        b = modes(assemble(swapped), speed, n_modes=12).eigenvalues
        np.testing.assert_allclose(a, b, rtol=1e-9)


def test_total_mass(paper_model, paper_rotor):
    """Rigid translation in x: q^T M q equals the total mass (shafts + discs + sleeves)."""
    m = paper_model
    total = sum(s.material.rho * np.pi * np.sum(s.lengths * (np.array(s.outer_radius) ** 2
                                                          - np.array(s.inner_radius) ** 2)) for s in m.shafts)
    total += sum(d.mass for d in m.discs)
    total += sum(sl.ring(m.shaft(sl.shaft).outer_radius[m.sleeve_elements(sl)[0]])[0] for sl in m.sleeves)
    q = np.zeros(paper_rotor.n_dof)
    q[0::4] = 1.0
    assert q @ paper_rotor.M @ q == pytest.approx(total, rel=1e-12)
    assert 1.7 < m.shafts[0].material.rho * np.pi * 0.706 * (0.0125**2 - 0.0075**2) < 1.8  # NOTES: 1.74 kg


def test_disc_from_geometry_inertia_of_an_annulus():
    """Ip = integral of r^2 dm = rho t 2 pi (ro^4 - ri^4) / 4; Id = Ip / 2 + m t^2 / 12 (perpendicular axes, plus
    the thickness); both to rounding (rel 1e-12)."""
    rho, t, ro, ri = 7810.0, 0.07, 0.14, 0.025
    d = Disc.from_geometry("d", "s", 0, density=rho, thickness=t, outer_radius=ro, inner_radius=ri)
    assert d.mass == pytest.approx(rho * t * np.pi * (ro**2 - ri**2), rel=1e-12)
    assert d.Ip == pytest.approx(rho * t * 2 * np.pi * (ro**4 - ri**4) / 4, rel=1e-12)
    assert d.Id == pytest.approx(d.Ip / 2 + d.mass * t**2 / 12, rel=1e-12)


def test_paper_discs_from_table1(paper_model):
    d1 = paper_model.discs[0]
    assert d1.mass == pytest.approx(10.5, rel=0.01)          # NOTES.md: about 10.5 kg
    assert d1.Ip / d1.Id == pytest.approx(2.0, rel=0.02)       # Ip/Id about 2


def test_amb_linearisation_matches_notes():
    ki, ks = MagneticBearing.linearise(air_gap=4e-4, pole_area=3e-4, turns=200, bias_current=2.0)
    assert ki == pytest.approx(174, rel=0.01)
    assert ks == pytest.approx(8.7e5, rel=0.01)
    b = MagneticBearing.from_physics("a", "s", 0, air_gap=4e-4, pole_area=3e-4, turns=200, bias_current=2.0,
                                     sensor_gain=1e4, amplifier_gain=0.5, kp=2.0, kd=2e-3)
    assert b.k_eq == pytest.approx(ki * 0.5 * 1e4 * 2.0 - ks, rel=1e-12)
    assert b.c_eq == pytest.approx(1.7e3, rel=0.03)
    with pytest.raises(ParameterError, match=r"AMB 'a': kp=0.9 is too small to overcome the negative stiffness"):
        MagneticBearing.from_physics("a", "s", 0, air_gap=4e-4, pole_area=3e-4, turns=200, bias_current=2.0,
                                     sensor_gain=1e4, amplifier_gain=0.5, kp=0.9, kd=2e-3)


def test_isotropic_amb_gives_pure_whirl(paper_rotor):
    m = modes(paper_rotor, 300.0, n_modes=12)
    assert np.all((m.forward_fraction > 1 - 1e-8) | (m.forward_fraction < 1e-8))


def test_strain_energy_share_limits():
    """Stiff shaft on soft bearings -> rigid; soft shaft on stiff bearings -> bending."""
    rigid = modes(assemble(single_shaft(d=0.2, k=1e5, discs=False)), 0.0, n_modes=2)
    assert np.all(rigid.shaft_energy_fraction < 0.01) and rigid.mode_type == ("rigid", "rigid")
    bend = modes(assemble(single_shaft(d=0.01, k=1e10, discs=False)), 0.0, n_modes=2)
    assert np.all(bend.shaft_energy_fraction > 0.99) and bend.mode_type == ("bending", "bending")


def test_strain_energy_share_uses_the_sleeve_factors(paper_rotor):
    """With factors, the shafts' strain energy is phi^H (K(f) - K_bearings) phi over phi^H K(f) phi."""
    f = np.array([4.0, 0.25, 2.0])
    m = modes(paper_rotor, 300.0, n_modes=8, factors=f)
    K = paper_rotor.stiffness(f)
    phi = m.shapes
    total = np.real(np.einsum("im,ij,jm->m", phi.conj(), K, phi))
    shaft = np.real(np.einsum("im,ij,jm->m", phi.conj(), K - paper_rotor.K_bearings, phi))
    np.testing.assert_allclose(m.shaft_energy_fraction, shaft / total, rtol=1e-10)
    nominal = np.real(np.einsum("im,ij,jm->m", phi.conj(), paper_rotor.K - paper_rotor.K_bearings, phi)) / \
        np.real(np.einsum("im,ij,jm->m", phi.conj(), paper_rotor.K, phi))
    assert np.abs(m.shaft_energy_fraction - nominal).max() > 0.01  # the factors matter at this size


def test_intershaft_damping_enters_C(paper_model):
    """The inter-shaft bearing's c joins the two nodes in C exactly as its k does in K (x and y)."""
    import dataclasses

    b = next(x for x in paper_model.bearings if isinstance(x, ShaftBearing))
    assert b.c > 0
    without = dataclasses.replace(paper_model, bearings=tuple(dataclasses.replace(x, c=0.0) if x is b else x
                                                              for x in paper_model.bearings))
    r, r0 = assemble(paper_model), assemble(without)
    dC = r.C - r0.C
    expected = np.zeros_like(dC)
    for comp in (0, 1):
        ia, ib = r.dofs.dof(b.shaft_a, b.node_a, comp), r.dofs.dof(b.shaft_b, b.node_b, comp)
        expected[ia, ia] = expected[ib, ib] = b.c
        expected[ia, ib] = expected[ib, ia] = -b.c
    np.testing.assert_array_equal(dC, expected)
    np.testing.assert_array_equal(r.K, r0.K)


def test_sleeve_factors_scale_the_span_stiffness(paper_rotor):
    r = paper_rotor
    f = np.array([[1.0, 1.0, 1.0], [2.0, 1.0, 1.0]])
    K = r.stiffness(f)
    assert K.shape == (2, r.n_dof, r.n_dof)
    np.testing.assert_allclose(K[0], r.K)
    np.testing.assert_allclose(K[1] - K[0], r.K_sleeves[0])
    with pytest.raises(ParameterError, match="factors"):
        r.stiffness([1.0, 1.0])
    with pytest.raises(ParameterError, match="factors"):  # a zero or negative factor is no stiffness
        r.stiffness([1.0, 0.0, 1.0])


def test_stiffness_models_order_the_frequencies(paper_model):
    """Rayleigh: a stiffer sleeve span raises every undamped natural frequency (literal pi/64 < contracted < shaft
    < bonded in K_i, so in every frequency)."""
    import scipy.linalg as sla

    def undamped(sm):
        r = assemble(paper_model, sm)
        return np.sqrt(sla.eigh(r.K, r.M, eigvals_only=True))

    f = {sm: undamped(sm) for sm in ("literal", "shaft", "contracted", "bonded")}
    assert np.all(f["literal"] <= f["shaft"] + 1e-9)
    assert np.all(f["contracted"] <= f["shaft"] + 1e-9)
    assert np.all(f["bonded"] >= f["shaft"] - 1e-9)


def test_mesh_convergence_of_preset(paper_model):
    """First six distinct frequencies converge under subdivision; the paper's mesh is within a few percent."""
    def first6(model):
        return modes(assemble(model), 0.0, n_modes=12).natural_frequencies[1::2][:6]
    ref = first6(paper_model.subdivided(32))
    errs = [np.abs(first6(paper_model.subdivided(n)) / ref - 1).max() for n in (1, 2, 4, 8)]
    assert errs[0] < 0.1
    assert all(e2 < e1 for e1, e2 in zip(errs, errs[1:]))
    rate = np.log(errs[2] / errs[3]) / np.log(2)
    assert rate > 3.0  # consistent-mass Euler-Bernoulli: about h^4


@pytest.mark.parametrize("build,needle", [
    (lambda: RotorModel((Shaft("s", (0, 1), 0.01),), (Disc("d", "t", 0, 1, 0, 0),)), "unknown shaft"),
    (lambda: RotorModel((Shaft("s", (0, 1), 0.01),), (Disc("d", "s", 5, 1, 0, 0),)), "node 5"),
    (lambda: RotorModel((Shaft("s", (0, 1), 0.01),), (Disc("d", "s", 2, 1, 0, 0),)), "node 2"),  # one past the end
    (lambda: RotorModel((Shaft("s", (0, 0.25, 0.5), 0.01),), sleeves=(Sleeve("a", "s", 0, 0.4, 0.03, span=(0, 0.25)),)),
     "shorter than the sleeve"),
    (lambda: Shaft("s", (0, 1, 0.5), 0.01), "increasing"),
    (lambda: Shaft("s", (0, 1), 0.01, 0.02), "inner_radius"),
    (lambda: Shaft("s", (0, 1), 0.01, speed_ratio=0), "speed_ratio"),
    (lambda: RotorModel((Shaft("s", (0, 1), 0.01), Shaft("s", (0, 1), 0.01))), "unique"),
    (lambda: RotorModel((Shaft("s", (0, 0.5, 1), 0.01),), sleeves=(Sleeve("a", "s", 0, 0.04, 0.005, span=(0, 0.5)),)),
     "outer_radius"),
    (lambda: ShaftBearing("i", "a", 0, "b", 0, k=-1), r"shaft bearing 'i' k must be > 0, got -1"),
    (lambda: RotorModel((Shaft("s", (0, 1), 0.01),), bearings=(ShaftBearing("i", "s", 0, "s", 1, k=1.0),)),
     "two different shafts"),
    (lambda: Disc("d", "s", True, 1.0, 0.0, 0.0), r"disc 'd' node must be an integer, got True"),
    (lambda: Disc("d", "s", 0, "1.5", 0.0, 0.0), r"disc 'd' mass must be a number, got a string \('1.5'\)"),
    (lambda: Shaft("s", (0, "1"), 0.01), r"shaft 's' nodes must be a number, got a sequence holding '1'"),
    (lambda: Sleeve("a", "s", 0, 0.04, 0.03, span=(0, 0.5, 1)), r"sleeve 'a' span must be two axial positions"),
    (lambda: Disc("d", "s", 0, True, 0.0, 0.0), r"disc 'd' mass must be a number, got a boolean \(True\)"),
    (lambda: Disc("d", "s", 0, math.inf, 0.0, 0.0), r"disc 'd' mass must be finite, got inf"),
    (lambda: Disc("d", "s", -1, 1.0, 0.0, 0.0), r"disc 'd' node must be an integer in \[0, inf\], got -1"),
])
def test_bad_models_are_named(build, needle):
    with pytest.raises(ParameterError, match=needle):
        build()


@pytest.mark.parametrize("options,nodes", [({}, 12), ({"amb_position": "centre"}, 15), ({"sleeve_span": "element"}, 9)])
def test_every_layout_option_builds(options, nodes):
    """The register's layout options: the AMB at the shaft end (default) or the sleeve's centre, the fitted
    stiffness over the sleeve (default) or the whole element at the AMB node (the paper's nine nodes)."""
    from msds.presets.paper_rotor import paper_model

    m = paper_model(options)
    assert sum(len(s.nodes) for s in m.shafts) == nodes
    for s in m.sleeves:
        z = m.shaft(s.shaft).nodes[s.node]
        assert s.span[0] <= z <= s.span[1]
        if options.get("sleeve_span", "sleeve") == "sleeve":
            assert s.distributed and s.span[1] - s.span[0] == pytest.approx(s.length)
        else:
            assert not s.distributed and s.span[1] - s.span[0] > s.length


def test_intershaft_bearing_couples_the_relative_motion():
    """Two identical shafts, each simply supported on springs k_b, joined at mid-span by an inter-shaft bearing k_c;
    a static force F on shaft a's mid-span node.  With k = 1/(L^3/(48 EI) + 1/(2 k_b)) each shaft's mid-span
    stiffness: x_a = F (k + k_c) / (k (k + 2 k_c)), x_b = F k_c / (k (k + 2 k_c)), the second shaft dragged along
    (same sign), whatever node index each shaft's mid-span has.  Frequencies cannot see the coupling's sign
    (flipping every DOF of shaft b maps one sign onto the other), the deflection does.  Cubic elements are exact
    for nodal loads: rtol 1e-9 (rounding only)."""
    L, d, kb, kc, F = 0.8, 0.02, 5e5, 2e5, 100.0
    mat = Material(E=2.0e11, nu=0.3, rho=7800.0)
    # shaft b meshed twice as finely, so that its mid-span node has another index than shaft a's
    shafts = (Shaft("a", tuple(np.linspace(0, L, 5)), d / 2, 0.0, mat),
              Shaft("b", tuple(np.linspace(0, L, 9)), d / 2, 0.0, mat))
    bearings = tuple(LinearBearing(f"{s}{n}", s, n, kb, kb) for s, n in (("a", 0), ("a", 4), ("b", 0), ("b", 8)))
    r = assemble(RotorModel(shafts, bearings=(*bearings, ShaftBearing("ab", "a", 2, "b", 4, k=kc))))
    f = np.zeros(r.n_dof)
    f[r.dofs.dof("a", 2, "x")] = F
    q = np.linalg.solve(r.K, f)
    k = 1 / (L**3 / (48 * 2.0e11 * np.pi * d**4 / 64) + 1 / (2 * kb))
    xa, xb = q[r.dofs.dof("a", 2, "x")], q[r.dofs.dof("b", 4, "x")]
    np.testing.assert_allclose([xa, xb], [F * (k + kc) / (k * (k + 2 * kc)), F * kc / (k * (k + 2 * kc))], rtol=1e-9)
    np.testing.assert_allclose(q[1::4], 0.0, atol=1e-12 * abs(xa))  # nothing in y


def test_cross_coupled_bearing_drives_the_forward_whirl():
    """Jeffcott rotor (central disc m, nearly massless shaft on end springs, mid-span stiffness k) with a bearing
    at the disc of k_xy = q, k_yx = -q: in z = x + i y, m z'' + (k - i q) z = 0, so the forward root is
    lambda = i sqrt((k - i q)/m) (a growing forward whirl for q > 0) and the backward one -conj of it (decaying).
    The shaft's mass (rho = 1e-3) moves them by ~1e-8: rtol 1e-6."""
    L, d, kb, m, q = 0.8, 0.02, 5e5, 12.0, 2e4
    sh = Shaft("s", tuple(np.linspace(0, L, 9)), d / 2, 0.0, Material(E=2.0e11, nu=0.3, rho=1e-3))
    model = RotorModel((sh,), (Disc("d", "s", 4, m, 0.05, 0.1),),
                       bearings=(LinearBearing("a", "s", 0, kb, kb), LinearBearing("b", "s", 8, kb, kb),
                                 LinearBearing("q", "s", 4, 0.0, 0.0, kxy=q, kyx=-q)))
    k = 1 / (L**3 / (48 * 2.0e11 * np.pi * d**4 / 64) + 1 / (2 * kb))
    lam_f = 1j * np.sqrt((k - 1j * q) / m)
    assert lam_f.real > 0
    res = modes(assemble(model), 0.0, n_modes=2)
    got = dict(zip(res.whirl, res.eigenvalues))
    np.testing.assert_allclose(got["forward"], lam_f, rtol=1e-6)
    np.testing.assert_allclose(got["backward"], -lam_f.conjugate(), rtol=1e-6)


def test_rigid_body_inertia(paper_model, paper_rotor):
    """Rigid tilt of everything about z = 0 in XOZ (x = z, theta_y = 1): q^T M q = sum over bodies of
    m z_c^2 + I_d (shaft annuli, discs, sleeves as annuli over their span); and per shaft, the gyroscopic
    coupling of the two rigid tilts, (tilt in YOZ)^T G_s (tilt in XOZ), is that shaft's total polar inertia
    (shaft annuli, discs, sleeves).  Closed forms of annuli: I_d = m (3 (r_o^2 + r_i^2) + l^2) / 12 about
    the centre, I_p = m (r_o^2 + r_i^2) / 2.  Consistent elements are exact for rigid motion: rtol 1e-12."""
    m, r = paper_model, paper_rotor

    def annulus(rho, ro, ri, z0, z1):
        mass = rho * np.pi * (ro**2 - ri**2) * (z1 - z0)
        zc = (z0 + z1) / 2
        return mass * zc**2 + mass * (3 * (ro**2 + ri**2) + (z1 - z0) ** 2) / 12, mass * (ro**2 + ri**2) / 2

    tilt, Ip = 0.0, {s.name: 0.0 for s in m.shafts}
    for s in m.shafts:
        for e in range(s.n_elements):
            t, p = annulus(s.material.rho, s.outer_radius[e], s.inner_radius[e], s.nodes[e], s.nodes[e + 1])
            tilt, Ip[s.name] = tilt + t, Ip[s.name] + p
    for dsc in m.discs:
        tilt += dsc.mass * m.shaft(dsc.shaft).nodes[dsc.node] ** 2 + dsc.Id
        Ip[dsc.shaft] += dsc.Ip
    for sl in m.sleeves:
        assert sl.distributed
        sh = m.shaft(sl.shaft)
        t, p = annulus(sl.material.rho, sl.outer_radius, sh.outer_radius[m.sleeve_elements(sl)[0]], *sl.span)
        tilt, Ip[sl.shaft] = tilt + t, Ip[sl.shaft] + p
    qx, qy = np.zeros(r.n_dof), np.zeros(r.n_dof)
    qx[0::4], qx[3::4] = r.node_z, 1.0     # x = z, theta_y = dx/dz = 1
    qy[1::4], qy[2::4] = r.node_z, -1.0    # y = z, theta_x = -dy/dz = -1
    assert qx @ r.M @ qx == pytest.approx(tilt, rel=1e-12)
    assert qy @ r.M @ qy == pytest.approx(tilt, rel=1e-12)
    for s, G in zip(m.shafts, r.G):
        assert qy @ G @ qx == pytest.approx(-Ip[s.name], rel=1e-12)


def test_subdivision_is_exact_for_static_nodal_loads():
    """Euler-Bernoulli cubic elements give the exact static deflection under nodal loads, so splitting every
    element of a stepped two-shaft rotor (bearings to ground and between the shafts at different node indices)
    must leave the deflection at the original nodes unchanged (rtol 1e-9, rounding only): a check that
    ``subdivided`` keeps each element's section and remaps every component's node."""
    mat = Material(E=2.0e11, nu=0.3, rho=7800.0)
    shafts = (Shaft("a", (0.0, 0.2, 0.5, 0.8), (0.012, 0.02, 0.015), 0.005, mat),
              Shaft("b", (0.1, 0.3, 0.7), (0.03, 0.025), 0.02, mat))
    bearings = (LinearBearing("a0", "a", 0, 1e6, 2e6), LinearBearing("a3", "a", 3, 3e6, 1e6),
                LinearBearing("b2", "b", 2, 5e5, 5e5), ShaftBearing("ab", "a", 2, "b", 1, k=4e5))
    model = RotorModel(shafts, bearings=bearings)
    f_at = {("a", 1, "x"): 100.0, ("b", 0, "y"): -50.0, ("b", 2, "theta_x"): 3.0}

    def deflection(mdl, n):
        r = assemble(mdl)
        f = np.zeros(r.n_dof)
        for (s, node, c), val in f_at.items():
            f[r.dofs.dof(s, n * node, c)] = val
        q = np.linalg.solve(r.K, f)
        return np.array([q[r.dofs.dof(s.name, n * i, c)] for s in shafts for i in range(len(s.nodes))
                         for c in range(4)])

    coarse = deflection(model, 1)
    for n in (2, 3):
        np.testing.assert_allclose(deflection(model.subdivided(n), n), coarse, rtol=1e-9,
                                   atol=1e-12 * np.abs(coarse).max())
