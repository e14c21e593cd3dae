"""Modes and Campbell diagrams: tracking against closed forms, rigid-body modes, shaft roles, the reference solver."""

import dataclasses

import numpy as np
import pytest

from msds._validate import ParameterError
from msds.fe import assemble
from msds.fe.assembly import AssembledRotor, DofMap
from msds.generated import beam_element as gb
from msds.parameters import Disc, LinearBearing, Material, RotorModel, Shaft, ShaftBearing
from msds.solvers import Campbell, campbell, critical_speeds, first_bending_critical, modes
from msds.solvers._reference import reference_campbell, reference_modes

STEEL = Material(E=211e9, nu=0.3, rho=7810.0)


# ---------------------------------------------------------------- a rigid rotor in closed form

def rigid_rotor(m=10.0, Id=0.2, Ip=0.3, bearings=((1e5, 0.2), (1e5, -0.2)), c=0.0):
    """A rigid rotor with its centre of mass at z = 0 on isotropic bearings ``(k, z)``: 4 DOFs [x, y, theta_x, theta_y].

    Built directly from the generated disc matrices and the rigid-body kinematics x(z) = x + z theta_y,
    y(z) = y - z theta_x, independently of the shaft elements and of the assembly.
    """
    K = np.zeros((4, 4))
    C = np.zeros((4, 4))
    for k, z in bearings:
        T = np.array([[1.0, 0, 0, z], [0, 1.0, -z, 0]])
        K += k * T.T @ T
        C += c * T.T @ T
    return AssembledRotor(
        M=gb.disc_mass(m, Id), K_base=K, K_sleeves=np.zeros((0, 4, 4)), K_bearings=K, C=C,
        G=gb.disc_gyroscopic(Ip)[None], speed_ratios=np.array([1.0]), dofs=DofMap(("rotor",), (0,), 1),
        node_z=np.array([0.0]), disc_dofs=np.array([[0, 1]]), disc_names=("rotor",), disc_mass=np.array([m]),
        sleeve_names=(), sleeve_K_i=np.zeros(0), stiffness_model="rigid", model=None)


def whirl_roots(speed, m, Id, Ip, bearings):
    """Roots of det [[k_tt - m w^2, k_tr], [k_tr, k_rr - Id w^2 + Ip speed w]] = 0 in the complex coordinates
    x + i y, theta_y - i theta_x: w > 0 forward, w < 0 backward (frequency |w|)."""
    ktt = sum(k for k, z in bearings)
    ktr = sum(k * z for k, z in bearings)
    krr = sum(k * z * z for k, z in bearings)
    coeffs = [m * Id, -m * Ip * speed, -(m * krr + Id * ktt), ktt * Ip * speed, ktt * krr - ktr ** 2]
    w = np.roots(coeffs)
    assert np.all(np.abs(w.imag) < 1e-9 * np.abs(w))
    w = np.sort(w.real)
    shapes = []
    for x in w:  # null vector (W, Psi) -> physical [X, Y, Theta_x, Theta_y] of the positive-frequency motion
        W, Psi = krr - Id * x * x + Ip * speed * x, -ktr
        if abs(W) + abs(Psi) < 1e-9 * (krr + ktt):
            W, Psi = -ktr, ktt - m * x * x
        if abs(W) + abs(Psi) < 1e-12 * (krr + ktt):  # decoupled (k_tr = 0): pure translation or pure tilt
            W, Psi = (1.0, 0.0) if abs(ktt - m * x * x) < abs(krr - Id * x * x + Ip * speed * x) else (0.0, 1.0)
        phi = np.array([W, -1j * W, 1j * Psi, Psi])
        shapes.append(phi if x > 0 else phi.conj())
    return np.abs(w), w > 0, np.array(shapes).T


def mac(a, b):
    return np.abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real)


def test_rigid_rotor_modes_match_the_closed_form():
    bear = ((1e5, 0.2), (1.3e5, -0.15))
    r = rigid_rotor(bearings=bear)
    for speed in (0.0, 80.0, 400.0):
        m = modes(r, speed)
        f, fwd, _ = whirl_roots(speed, 10.0, 0.2, 0.3, bear)
        order = np.lexsort((~fwd, f))
        np.testing.assert_allclose(m.natural_frequencies, f[order], rtol=1e-10)
        if speed > 0:
            assert m.whirl == tuple("forward" if x else "backward" for x in fwd[order])


def test_true_crossing_of_forward_and_backward_branches():
    """Symmetric rigid rotor: cylindrical (translation) and conical (tilt) modes are decoupled. The backward conical
    branch falls through both cylindrical branches (forward and backward, at sqrt(k/m)) near 94 rad/s; every tracked
    branch must stay on its own closed-form curve, shape and whirl across the crossing."""
    bear = ((1e5, 0.2), (1e5, -0.2))
    r = rigid_rotor(bearings=bear)
    speeds = np.linspace(0.0, 300.0, 61)
    c = campbell(r, speeds, n_modes=4, keep_shapes=True)
    assert c.frequencies.shape == (61, 4) and c.warnings == ()
    crossing = [j for j in range(4) if c.frequencies[0, j] > c.frequencies[-1, j] + 1.0]
    assert len(crossing) == 1  # the backward conical branch, the only one that falls
    j = crossing[0]
    assert c.frequencies[0, j] > np.sqrt(2e5 / 10.0) > c.frequencies[-1, j]  # it does cross the cylindrical level
    for i, w in enumerate(speeds):
        f, fwd, shapes = whirl_roots(w, 10.0, 0.2, 0.3, bear)
        for b in range(4):
            if i == 0:
                continue  # at rest forward and backward are degenerate
            # the closed-form mode this branch must be: same shape family and whirl as at the previous speed
            macs = [mac(c.shapes[i, :, b], shapes[:, q]) for q in range(4)]
            q = int(np.argmax(macs))
            assert macs[q] > 1 - 1e-9
            assert c.frequencies[i, b] == pytest.approx(f[q], rel=1e-9)
            assert c.whirl[i, b] == ("forward" if fwd[q] else "backward")
    for b in range(4):  # each branch keeps one whirl and one shape family (tilt or translation) all along
        assert len(set(c.whirl[1:, b])) == 1
        tilt = np.abs(c.shapes[1:, 3, b]) > np.abs(c.shapes[1:, 0, b])
        assert tilt.all() or not tilt.any()
    bw_cyl = [b for b in range(4) if c.whirl[-1, b] == "backward" and b != j]
    assert len(bw_cyl) == 1
    np.testing.assert_allclose(c.frequencies[:, bw_cyl[0]], np.sqrt(2e5 / 10.0), rtol=1e-10)


def test_veering_follows_the_continuous_branch():
    """Slightly asymmetric rigid rotor: the rising forward conical branch and the flat forward cylindrical one are
    weakly coupled and veer near 94 rad/s. On a grid that resolves the veering the tracked branches follow the
    closed-form roots without crossing, and their shapes turn into each other's (tilt <-> translation)."""
    bear = ((1e5, 0.2), (1e5, -0.18))
    m, Id, Ip = 10.0, 0.6, 0.3
    r = rigid_rotor(m, Id, Ip, bear)
    speeds = np.linspace(0.0, 300.0, 151)
    c = campbell(r, speeds, n_modes=4, keep_shapes=True)
    fw = [b for b in range(4) if c.whirl[-1, b] == "forward"]
    assert len(fw) == 2
    lo, hi = sorted(fw, key=lambda b: c.frequencies[-1, b])
    gap = []
    for i, w in enumerate(speeds[1:], start=1):
        f, fwd, shapes = whirl_roots(w, m, Id, Ip, bear)
        ff, sf = f[fwd], shapes[:, fwd]  # ascending forward roots
        assert c.frequencies[i, lo] == pytest.approx(ff[0], rel=1e-9)
        assert c.frequencies[i, hi] == pytest.approx(ff[1], rel=1e-9)
        assert mac(c.shapes[i, :, lo], sf[:, 0]) > 1 - 1e-9
        gap.append(ff[1] - ff[0])
    # It is a veering: the gap closes to a few per cent of the frequency somewhere inside the range, not at an end
    k = int(np.argmin(gap))
    assert 5 < k < len(gap) - 5 and gap[k] < 0.1 * c.frequencies[k + 1, lo]
    # and the lower branch starts as a tilt and ends as a translation
    s0, s1 = c.shapes[1, :, lo], c.shapes[-1, :, lo]
    assert abs(s0[3]) > 3 * abs(s0[0]) and abs(s1[0]) > 3 * abs(s1[3])


# ---------------------------------------------------------------- the paper preset against the reference solver

def test_paper_preset_matches_the_reference_solver(paper_rotor):
    speeds = np.linspace(0.0, 1500.0, 50)
    new = campbell(paper_rotor, speeds, n_modes=12)
    old = reference_campbell(paper_rotor, speeds, n_modes=12)
    np.testing.assert_allclose(new.frequencies, old["frequencies"], rtol=1e-9)
    # The damping ratio -Re(lambda)/|lambda| inherits the eigenvalues' absolute error (about 1e-9 of |lambda|
    # here), so lightly damped modes (zeta ~ 1e-4) agree to an absolute 1e-9, not to a relative 1e-7.
    np.testing.assert_allclose(new.damping_ratios, old["damping_ratios"], rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(new.shaft_energy_fraction, old["shaft_energy_fraction"], atol=1e-9)
    assert (new.whirl == old["whirl"]).all() and (new.mode_type == old["mode_type"]).all()
    for w in (0.0, 580.0):
        a, b = modes(paper_rotor, w, n_modes=14), reference_modes(paper_rotor, w, n_modes=14)
        np.testing.assert_allclose(a.eigenvalues, b["eigenvalues"], rtol=1e-9)
        assert a.whirl == b["whirl"]
        assert min(mac(a.shapes[:, j], b["shapes"][:, j]) for j in range(14)) > 1 - 1e-9


def test_sleeve_factors_enter_the_strain_energy_share(paper_rotor):
    f = np.array([0.3, 2.0, 1.0])
    m = modes(paper_rotor, 580.0, n_modes=12, factors=f)
    K = paper_rotor.stiffness(f)
    phi = m.shapes
    u = np.real(np.einsum("im,ij,jm->m", phi.conj(), K, phi))
    ub = np.real(np.einsum("im,ij,jm->m", phi.conj(), paper_rotor.K_bearings, phi))
    np.testing.assert_allclose(m.shaft_energy_fraction, (u - ub) / u, atol=1e-12)
    nominal = np.real(np.einsum("im,ij,jm->m", phi.conj(), paper_rotor.K - paper_rotor.K_bearings, phi))
    nominal /= nominal + ub
    assert np.abs(nominal - m.shaft_energy_fraction).max() > 0.01  # the check above can tell the two apart


# ---------------------------------------------------------------- any model: rigid-body modes, few modes, one speed

def free_shaft(n_el=20, length=1.0, d=0.05, bearings=()):
    sh = Shaft("s", tuple(np.linspace(0.0, length, n_el + 1)), d / 2, 0.0, STEEL)
    return RotorModel((sh,), (), (), bearings)


def test_free_free_shaft_at_rest():
    """A free-free shaft: exactly four rigid-body modes at zero frequency (share 0, type rigid-body, no whirl), then
    the first bending pair at the Euler-Bernoulli free-free value (beta L = 4.7300; a slender shaft, so that rotary
    inertia lowers it by only ~1e-4)."""
    r = assemble(free_shaft(d=0.01))
    m = modes(r, 0.0, n_modes=8)
    np.testing.assert_array_equal(m.natural_frequencies[:4], 0.0)
    assert m.mode_type[:4] == ("rigid-body",) * 4 and m.whirl[:4] == ("none",) * 4
    assert m.mode_type[4:] == ("bending",) * 4
    np.testing.assert_array_equal(m.shaft_energy_fraction[:4], 0.0)
    np.testing.assert_array_equal(m.damping_ratios[:4], 0.0)
    EI, mu = STEEL.E * np.pi * 0.01 ** 4 / 64, STEEL.rho * np.pi * 0.01 ** 2 / 4
    exact = 4.730040745 ** 2 * np.sqrt(EI / mu)
    np.testing.assert_allclose(m.natural_frequencies[4:6], exact, rtol=5e-4)
    # the rigid-body shapes really are free motions: no strain energy
    np.testing.assert_allclose(r.K @ m.shapes[:, :4].real, 0.0, atol=1e-9 * np.abs(r.K).max())


def test_free_free_shaft_spinning():
    """Spinning, the free shaft keeps its four zero-frequency rigid-body modes and nutates forward at
    (Ip / Id) speed like a free rigid body (also rigid-body: no strain energy); every number is finite."""
    r = assemble(free_shaft(d=0.01))
    speed = 500.0
    m = modes(r, speed, n_modes=9)
    np.testing.assert_array_equal(m.natural_frequencies[:4], 0.0)
    assert m.mode_type[:5] == ("rigid-body",) * 5 and "rigid-body" not in m.mode_type[5:]
    assert m.whirl[:5] == ("none",) * 4 + ("forward",)
    ro, L = 0.005, 1.0
    assert m.natural_frequencies[4] == pytest.approx(speed * (ro ** 2 / 2) / (L ** 2 / 12 + ro ** 2 / 4), rel=1e-3)
    for arr in (m.natural_frequencies, m.damping_ratios, m.shaft_energy_fraction, m.forward_fraction):
        assert np.all(np.isfinite(arr))
    assert np.all(m.shaft_energy_fraction[5:] > 0.99)


def test_free_rotor_with_a_disc_nutates_at_ip_over_id():
    """Massless free shaft carrying a disc (Ip / Id = 2): zero-frequency rigid-body modes and forward nutation at
    2 x speed; with min_frequency = 0 nothing else appears near zero (the deflated zeros are not listed again)."""
    sh = Shaft("s", tuple(np.linspace(0.0, 1.0, 33)), 0.01, 0.0, Material(E=2e11, nu=0.3, rho=1e-3))
    r = assemble(RotorModel((sh,), (Disc("d", "s", 10, 12.0, 0.05, 0.1),)))
    m = modes(r, 300.0, n_modes=6, min_frequency=0.0)
    np.testing.assert_array_equal(m.natural_frequencies[:4], 0.0)
    assert m.natural_frequencies[4] == pytest.approx(600.0, rel=1e-5) and m.whirl[4] == "forward"
    assert m.natural_frequencies[5] > 1e4


def test_rigid_body_count_follows_the_supports():
    """Free: 4; one bearing (a pivot): 2 (the tilts about it); two shafts joined by one inter-shaft bearing and
    otherwise free: 6; a rotor on very soft supports (1e-8 of the shaft's stiffness) is not free."""
    def n_rb(model):
        m = modes(assemble(model), 100.0)
        zero = m.natural_frequencies == 0
        assert all(t == "rigid-body" for t in np.array(m.mode_type)[zero])
        return int(zero.sum())

    assert n_rb(free_shaft()) == 4
    assert n_rb(free_shaft(bearings=(LinearBearing("b", "s", 10, 1e6, 1e6),))) == 2
    a = Shaft("a", (0.0, 0.5, 1.0), 0.02, 0.0, STEEL)
    b = Shaft("b", (0.2, 0.6, 0.9), 0.04, 0.03, STEEL, speed_ratio=1.5)
    assert n_rb(RotorModel((a, b), (), (), (ShaftBearing("i", "a", 1, "b", 1, 1e7),))) == 6
    soft = free_shaft(bearings=(LinearBearing("b1", "s", 0, 1e-1, 1e-1), LinearBearing("b2", "s", 20, 1e-1, 1e-1)))
    ms = modes(assemble(soft), 0.0, n_modes=4)
    assert "rigid-body" not in ms.mode_type and np.all(ms.natural_frequencies > 0)


def test_free_shaft_has_no_critical_speed_at_rest():
    r = assemble(free_shaft())
    c = campbell(r, np.linspace(0.0, 3000.0, 31), n_modes=8)
    crit = critical_speeds(c)
    assert all(x.speed > 100.0 for x in crit)
    assert all(x.mode_type != "rigid-body" for x in crit)
    assert np.all(np.isfinite(c.shaft_energy_fraction)) and np.all(np.isfinite(c.damping_ratios))


def test_more_modes_than_exist_returns_what_exists():
    model = RotorModel((Shaft("s", (0.0, 0.5), 0.02, 0.0, STEEL),), (),
                       bearings=(LinearBearing("a", "s", 0, 1e6, 1e6), LinearBearing("b", "s", 1, 1e6, 1e6)))
    r = assemble(model)  # one element: 8 DOFs, 8 modes
    m = modes(r, 100.0, n_modes=40)
    assert m.natural_frequencies.size == 8 and len(m.warnings) == 1 and "40" in m.warnings[0]
    assert modes(r, 100.0, n_modes=8).warnings == ()
    c = campbell(r, np.linspace(0.0, 1000.0, 11), n_modes=40)
    assert c.frequencies.shape == (11, 8) and "40" in c.warnings[0]
    with pytest.raises(ParameterError, match="n_modes"):
        modes(r, 0.0, n_modes=0)
    with pytest.raises(ParameterError, match="n_modes"):
        campbell(r, [0.0, 1.0], n_modes=2.5)


def test_single_speed_campbell(paper_rotor):
    c = campbell(paper_rotor, [580.0], n_modes=12)
    m = modes(paper_rotor, 580.0, n_modes=12)
    assert c.frequencies.shape == (1, 12)
    np.testing.assert_allclose(c.frequencies[0], m.natural_frequencies, rtol=1e-12)
    assert critical_speeds(c) == []
    for bad in ([], [[1.0, 2.0]], [5.0, 5.0], [3.0, 1.0], [-1.0, 2.0], [0.0, np.nan]):
        with pytest.raises(ParameterError, match="speeds"):
            campbell(paper_rotor, bad)


def test_campbell_and_critical_speeds_check_their_options():
    """campbell refuses the same out-of-range options as modes (bending_threshold in [0, 1], min_frequency >= 0,
    rigid_body_tolerance in [0, 1e-2]); critical_speeds refuses a line whose ratio is not > 0."""
    r = rigid_rotor()
    for name, bad in (("bending_threshold", 1.5), ("min_frequency", -1.0), ("rigid_body_tolerance", 0.1)):
        with pytest.raises(ParameterError, match=name):
            campbell(r, [0.0, 100.0], **{name: bad})
        with pytest.raises(ParameterError, match=name):
            modes(r, 100.0, **{name: bad})
    c = campbell(r, np.linspace(0.0, 300.0, 7), n_modes=4)
    for bad in (0.0, -1.0, np.nan):
        with pytest.raises(ParameterError, match="excitations"):
            critical_speeds(c, excitations={"x": bad})


def test_failed_residual_check_falls_back_to_the_full_decomposition(monkeypatch):
    """When an inverse-iteration eigenvector fails its residual check the speed is solved again by the full
    eigen-decomposition: with every vector replaced by a random one flagged as failed, the shapes still match the
    closed form (MAC to 1e-9: rounding of a 4-DOF problem) and so do the whirl labels."""
    import importlib

    mod = importlib.import_module("msds.solvers.modes")
    orig = mod._inverse_iteration
    rng = np.random.default_rng(7)

    def broken(*args):
        p, res = orig(*args)
        q = rng.standard_normal(p.shape) + 1j * rng.standard_normal(p.shape)
        return q / np.linalg.norm(q, axis=1, keepdims=True), np.ones_like(res)

    monkeypatch.setattr(mod, "_inverse_iteration", broken)
    bear = ((1e5, 0.2), (1.3e5, -0.15))
    speed = 80.0
    m = modes(rigid_rotor(bearings=bear), speed)
    f, fwd, shapes = whirl_roots(speed, 10.0, 0.2, 0.3, bear)
    order = np.lexsort((~fwd, f))
    np.testing.assert_allclose(m.natural_frequencies, f[order], rtol=1e-10)
    assert m.whirl == tuple("forward" if x else "backward" for x in fwd[order])
    for j, q in enumerate(order):
        assert mac(m.shapes[:, j], shapes[:, q]) > 1 - 1e-9


# ---------------------------------------------------------------- threads

CAMPBELL_FIELDS = ("frequencies", "damping_ratios", "forward_fraction", "shaft_energy_fraction", "whirl", "mode_type",
                   "eigenvalues", "shapes")


def test_threaded_campbell_is_bit_identical_to_serial(paper_rotor):
    """Blocks of speeds solved on threads give the serial result bit for bit: every speed's matrices are solved on
    their own, whatever block (and thread) they fall in; also for uneven blocks and one speed per block."""
    for n_speeds in (50, 7):
        speeds = np.linspace(0.0, 1500.0, n_speeds)
        serial = campbell(paper_rotor, speeds, n_modes=12, keep_shapes=True, workers=1)
        for workers in (None, 2, 3, n_speeds, 2 * n_speeds):
            threaded = campbell(paper_rotor, speeds, n_modes=12, keep_shapes=True, workers=workers)
            for f in CAMPBELL_FIELDS:
                assert np.array_equal(getattr(threaded, f), getattr(serial, f)), (n_speeds, workers, f)
            assert threaded.warnings == serial.warnings


def test_threaded_blocks_with_fewer_modes_are_padded_as_invalid():
    """Heavily damped rigid rotor: at rest two of its four modes are overdamped, above it all four oscillate, so a
    block holding only the first speed finds fewer modes than the others; its extra columns must come out exactly as
    in one serial solve (invalid, zero)."""
    from msds.solvers.modes import _solve

    r = rigid_rotor(c=1000.0)
    speeds = np.linspace(0.0, 3000.0, 41)
    serial = _solve(r, speeds, 8, workers=1)
    assert serial["valid"].sum(axis=1)[0] < serial["valid"].sum(axis=1)[1:].min()  # the case this test is about
    for workers in (2, 41):
        threaded = _solve(r, speeds, 8, workers=workers)
        for f in ("lam", "shapes", "valid", "rigid"):
            assert np.array_equal(threaded[f], serial[f]), (workers, f)


def test_workers_split_the_speeds_between_threads(paper_rotor, monkeypatch):
    """workers=2 really solves two blocks of speeds, one on the calling thread and one on another (so that the
    bit-for-bit test above compares two groupings, not the serial path with itself); workers=1 starts no thread."""
    import importlib
    import threading

    mod = importlib.import_module("msds.solvers.modes")  # the module (msds.solvers.modes is also the function)
    seen = []
    block = mod._block_modes

    def spy(red, speeds, *args):
        seen.append((threading.current_thread().name, speeds.size))
        return block(red, speeds, *args)

    monkeypatch.setattr(mod, "_block_modes", spy)
    campbell(paper_rotor, np.linspace(0.0, 1500.0, 50), n_modes=4, workers=2)
    assert sorted(n for _, n in seen) == [25, 25] and len({name for name, _ in seen}) == 2
    seen.clear()
    campbell(paper_rotor, np.linspace(0.0, 1500.0, 50), n_modes=4, workers=1)
    assert seen == [(threading.current_thread().name, 50)]


def test_workers_is_checked_and_no_thread_outlives_the_call(paper_rotor):
    import threading

    for bad in (0, -2, 1.5, True, "2"):
        with pytest.raises(ParameterError, match=f"workers must be a whole number >= 1, got {bad!r}"):
            campbell(paper_rotor, [0.0, 100.0], workers=bad)
    campbell(paper_rotor, np.linspace(0.0, 1500.0, 20), n_modes=4, workers=2)
    assert not [t for t in threading.enumerate() if t.name.startswith("msds-modes")]


# ---------------------------------------------------------------- shaft roles and excitation lines

def test_reversed_shafts_give_the_same_critical_speeds(paper_model):
    speeds = np.linspace(0.0, 1500.0, 76)
    a = campbell(assemble(paper_model), speeds, n_modes=12)
    b = campbell(assemble(dataclasses.replace(paper_model, shafts=paper_model.shafts[::-1])), speeds, n_modes=12)
    assert a.excitations == b.excitations == {"inner": 1.0, "outer": 1.2}
    assert a.speed_ratio == b.speed_ratio == 1.2
    ca, cb = critical_speeds(a), critical_speeds(b)
    assert len(ca) == len(cb) > 10
    np.testing.assert_allclose([c.speed for c in ca], [c.speed for c in cb], rtol=1e-9)
    assert [(c.excitation, c.whirl, c.mode_type) for c in ca] == [(c.excitation, c.whirl, c.mode_type) for c in cb]
    assert {c.excitation for c in ca} == {"inner", "outer"}


def test_single_shaft_at_ratio_two_gets_its_2x_line():
    """Jeffcott rotor (massless shaft, central disc, no gyroscopic shift) turning at twice the reference speed:
    its only excitation line is 2x, so the critical reference speed is w_n / 2 (exact: the branch is flat)."""
    L, d, kb, m = 0.8, 0.02, 5e5, 12.0
    mat = Material(E=2.0e11, nu=0.3, rho=1e-3)
    sh = Shaft("s", tuple(np.linspace(0, L, 9)), d / 2, 0.0, mat, speed_ratio=2.0)
    model = RotorModel((sh,), (Disc("d", "s", 4, m, 0.05, 0.1),),
                       bearings=(LinearBearing("a", "s", 0, kb, kb), LinearBearing("b", "s", 8, kb, kb)))
    r = assemble(model)
    wn = modes(r, 0.0, n_modes=1).natural_frequencies[0]
    c = campbell(r, np.linspace(0.0, 400.0, 41), n_modes=2)
    assert c.excitations == {"s": 2.0} and c.speed_ratio == 2.0
    fwd = critical_speeds(c, forward_only=True)
    assert len(fwd) == 1 and fwd[0].excitation == "s" and fwd[0].ratio == 2.0 and fwd[0].shafts == ("s",)
    assert fwd[0].speed == pytest.approx(wn / 2, rel=1e-6)
    assert fwd[0].frequency == pytest.approx(wn, rel=1e-6)


def test_shafts_at_one_ratio_share_one_line(paper_model):
    together = paper_model.with_speed_ratio(1.0)
    speeds = np.linspace(0.0, 2500.0, 101)
    c = campbell(assemble(together), speeds, n_modes=12)
    assert c.excitations == {"inner+outer": 1.0} and c.speed_ratio == 1.0
    crit = critical_speeds(c, forward_only=True)
    assert crit and all(x.excitation == "inner+outer" and x.shafts == ("inner", "outer") for x in crit)
    # first_bending_critical finds the line by a shaft's name
    fb = first_bending_critical(crit, "inner")
    assert fb is not None and fb is first_bending_critical(crit, "inner+outer") and fb.mode_type == "bending"
    rev = campbell(assemble(dataclasses.replace(together, shafts=together.shafts[::-1])), speeds, n_modes=12)
    assert rev.excitations == {"inner+outer": 1.0}  # the label does not depend on the shaft order


def test_rigid_body_branches_are_never_critical():
    """Even a (hand-made) rigid-body branch that crosses a line is not a critical speed."""
    w = np.array([0.0, 100.0, 200.0])
    f = np.array([[50.0, 50.0], [80.0, 150.0], [250.0, 150.0]])  # rows: speeds; branch 0 crosses 1x twice, 1 once
    typ = np.array([["rigid-body", "rigid"]] * 3, dtype=object)
    whirl = np.array([["forward", "forward"]] * 3, dtype=object)
    c = Campbell(w, f, np.zeros_like(f), np.ones_like(f), np.zeros_like(f), whirl, typ, 1.0, excitations={"s": 1.0})
    crit = critical_speeds(c)
    assert [x.branch for x in crit] == [1]
    # A branch that is rigid-body at one end of the bracket only (here the nearer one, t = 50/130): not critical
    # either, else a "rigid-body" critical speed would be reported.
    f2 = np.column_stack([f, [50.0, 20.0, 20.0]])
    typ2 = np.column_stack([typ, ["rigid-body", "rigid", "rigid"]])
    whirl2 = np.column_stack([whirl, ["forward"] * 3])
    c2 = Campbell(w, f2, np.zeros_like(f2), np.ones_like(f2), np.zeros_like(f2), whirl2, typ2, 1.0,
                  excitations={"s": 1.0})
    assert [x.branch for x in critical_speeds(c2)] == [1]


def test_critical_speed_takes_the_labels_of_the_nearer_grid_speed():
    """Hand-made branches that turn from a backward rigid mode (share 0.3) to a forward bending one (0.7) between
    100 and 200 rad/s: one meets the 1x line near 100 (t = 1/6), the other near 200 (t = 5/9); each crossing reports
    the whirl, type and share of the grid speed nearer to it (the better estimate of the mode there)."""
    w = np.array([0.0, 100.0, 200.0])
    f = np.array([[50.0, 50.0], [110.0, 150.0], [150.0, 160.0]])
    share = np.array([[0.3, 0.3], [0.3, 0.3], [0.7, 0.7]])
    typ = np.array([["rigid", "rigid"], ["rigid", "rigid"], ["bending", "bending"]], dtype=object)
    whirl = np.array([["backward", "backward"], ["backward", "backward"], ["forward", "forward"]], dtype=object)
    c = Campbell(w, f, np.zeros_like(f), np.ones_like(f), share, whirl, typ, 1.0, excitations={"s": 1.0})
    crit = sorted(critical_speeds(c), key=lambda x: x.branch)
    assert [x.branch for x in crit] == [0, 1]
    assert crit[0].speed == pytest.approx(100.0 + 100.0 / 6, rel=1e-12)
    assert crit[1].speed == pytest.approx(100.0 + 500.0 / 9, rel=1e-12)
    assert (crit[0].whirl, crit[0].mode_type, crit[0].shaft_energy_fraction) == ("backward", "rigid", 0.3)
    assert (crit[1].whirl, crit[1].mode_type, crit[1].shaft_energy_fraction) == ("forward", "bending", 0.7)


def test_forward_first_order(paper_rotor):
    c = campbell(paper_rotor, np.linspace(0.0, 1500.0, 76), n_modes=12)
    by_speed = critical_speeds(c)
    grouped = critical_speeds(c, order="forward-first")
    assert sorted(by_speed, key=lambda x: x.speed) == by_speed
    assert sorted(grouped, key=lambda x: x.speed) == by_speed
    w = [x.whirl for x in grouped]
    assert w == sorted(w, key=lambda s: s != "forward") and "backward" in w and "forward" in w
    fwd = [x for x in grouped if x.whirl == "forward"]
    assert fwd == sorted(fwd, key=lambda x: x.speed)
    with pytest.raises(ParameterError, match="order"):
        critical_speeds(c, order="whirl")
    # first_bending_critical on the full list (as the CLI calls it): the lowest *forward* bending one, although
    # backward bending crossings of the same line lie below it (the gyroscopic effect lowers the backward branches)
    fb = first_bending_critical(by_speed, "inner")
    assert fb.whirl == "forward" and fb.mode_type == "bending" and fb.excitation == "inner"
    assert any(x.whirl == "backward" and x.mode_type == "bending" and x.excitation == "inner" and x.speed < fb.speed
               for x in by_speed)
    assert fb == min((x for x in by_speed if x.whirl == "forward" and x.mode_type == "bending"
                      and x.excitation == "inner"), key=lambda x: x.speed)


# ---------------------------------------------------------------- anisotropic rotors (the real formulation)

def anisotropic(kyy=4e5):
    return RotorModel((Shaft("s", tuple(np.linspace(0.0, 1.2, 13)), 0.025, 0.0, STEEL),),
                      (Disc.from_geometry("d", "s", 4, density=7810, thickness=0.05, outer_radius=0.12,
                                          inner_radius=0.025),),
                      bearings=(LinearBearing("a", "s", 0, 1e6, kyy, kxy=2e4, kyx=-1e4, cxx=300.0, cyy=100.0),
                                LinearBearing("b", "s", 12, 1e6, kyy, cxx=200.0, cyy=200.0)))


def test_anisotropic_rotor_matches_the_reference_solver():
    """Anisotropic, cross-coupled, damped bearings: the real formulation, elliptical whirl."""
    r = assemble(anisotropic())
    for w in (0.0, 300.0, 2000.0):
        a, b = modes(r, w, n_modes=10), reference_modes(r, w, n_modes=10)
        np.testing.assert_allclose(a.eigenvalues, b["eigenvalues"], rtol=1e-9)
        np.testing.assert_allclose(a.forward_fraction, b["forward_fraction"], atol=1e-9)
        assert a.whirl == b["whirl"] and a.mode_type == b["mode_type"]
        np.testing.assert_allclose(a.shaft_energy_fraction, b["shaft_energy_fraction"], atol=1e-9)
        assert min(mac(a.shapes[:, j], b["shapes"][:, j]) for j in range(10)) > 1 - 1e-9
    assert np.any((a.forward_fraction > 0.01) & (a.forward_fraction < 0.99))  # elliptical orbits
    speeds = np.linspace(0.0, 2000.0, 41)
    new, old = campbell(r, speeds, n_modes=8), reference_campbell(r, speeds, n_modes=8)
    np.testing.assert_allclose(new.frequencies, old["frequencies"], rtol=1e-9)
    assert (new.whirl == old["whirl"]).all()


def test_rigid_body_modes_of_a_partly_held_anisotropic_rotor():
    """One bearing stiff in x only: free in y (translation and tilt) and free to tilt about the bearing in x: 3."""
    model = RotorModel((Shaft("s", tuple(np.linspace(0.0, 1.0, 11)), 0.02, 0.0, STEEL),), (),
                       bearings=(LinearBearing("a", "s", 3, 1e6, 0.0),))
    for speed in (0.0, 200.0):
        m = modes(assemble(model), speed, n_modes=8)
        zero = m.natural_frequencies == 0
        assert zero.sum() == 3 and all(t == "rigid-body" for t in np.array(m.mode_type)[zero])
        assert np.all(np.isfinite(m.shaft_energy_fraction)) and np.all(np.isfinite(m.damping_ratios))
    at_rest = modes(assemble(model), 0.0, n_modes=8).natural_frequencies
    assert np.all(at_rest[3:] > 100.0)  # nothing else near zero at rest (no leftover rounding noise)


def test_isotropic_cross_coupled_bearings_match_the_reference_solver():
    """k_xy = -k_yx (a circulatory, isotropic cross-coupling): isotropic, so the complex formulation is used, with a
    stiffness matrix that is not symmetric; it must not be symmetrised away (it moves the damping ratios)."""
    model = dataclasses.replace(anisotropic(), bearings=(
        LinearBearing("a", "s", 0, 1e6, 1e6, kxy=5e4, kyx=-5e4, cxx=300.0, cyy=300.0),
        LinearBearing("b", "s", 12, 1e6, 1e6, cxx=200.0, cyy=200.0)))
    r = assemble(model)
    assert np.abs(r.K - r.K.T).max() > 0
    for w in (0.0, 300.0):
        a, b = modes(r, w, n_modes=10), reference_modes(r, w, n_modes=10)
        np.testing.assert_allclose(a.eigenvalues, b["eigenvalues"], rtol=1e-9)
        assert a.whirl == b["whirl"]


def test_nearly_isotropic_rotor_gets_pure_whirl_at_rest():
    """Bearings anisotropic by 1e-8: the real formulation, with (nearly) degenerate forward/backward pairs at rest.
    Those speeds fall back to the full eigen-decomposition and pure circular combinations, so the whirl labels are
    the isotropic rotor's, not an arbitrary mix."""
    iso = free_shaft(n_el=12, d=0.03, bearings=(LinearBearing("a", "s", 0, 1e6, 1e6),
                                                LinearBearing("b", "s", 12, 1e6, 1e6)))
    near = free_shaft(n_el=12, d=0.03, bearings=(LinearBearing("a", "s", 0, 1e6, 1e6 * (1 + 1e-8)),
                                                 LinearBearing("b", "s", 12, 1e6, 1e6)))
    a, b = modes(assemble(iso), 0.0, n_modes=8), modes(assemble(near), 0.0, n_modes=8)
    np.testing.assert_allclose(b.natural_frequencies, a.natural_frequencies, rtol=1e-8)  # split ~2e-9
    assert np.all((b.forward_fraction > 1 - 1e-6) | (b.forward_fraction < 1e-6))
    assert b.whirl == a.whirl == ("backward", "forward") * 4


def test_exactly_degenerate_pairs_of_a_pivoted_rotor_in_the_real_formulation():
    """A shaft on one bearing (two rigid-body tilts, deflated) whose damping is anisotropic by 1e-11: the real
    formulation (the isotropy test sees the difference), with forward/backward pairs equal to rounding at rest.
    Each mode of a pair must get its own eigenvector in the fallback, so the result is the isotropic rotor's: the
    perturbation moves the eigenvalues by about 1e-11 of their size, so they agree to 1e-9, the shapes to MAC 1e-9."""
    from msds.solvers.modes import _reduce

    def pivoted(cyy):
        return assemble(free_shaft(n_el=12, d=0.03, bearings=(
            LinearBearing("a", "s", 0, 1e6, 1e6, cxx=100.0, cyy=cyy),)))

    iso, near = pivoted(100.0), pivoted(100.0 * (1 + 1e-11))
    assert not _reduce(near, near.K, 1e-10).isotropic and _reduce(iso, iso.K, 1e-10).isotropic
    a, b = modes(iso, 0.0, n_modes=10), modes(near, 0.0, n_modes=10)
    assert a.mode_type[:2] == b.mode_type[:2] == ("rigid-body",) * 2
    np.testing.assert_allclose(b.eigenvalues, a.eigenvalues, rtol=1e-9)
    assert b.whirl == a.whirl and b.whirl[2:] == ("backward", "forward") * 4
    np.testing.assert_allclose(b.forward_fraction, a.forward_fraction, atol=1e-6)
    assert min(mac(a.shapes[:, j], b.shapes[:, j]) for j in range(2, 10)) > 1 - 1e-9


def test_critical_speed_to_dict_keeps_its_keys(paper_rotor):
    """Stored results (notebook references, widget data) compare the keys: the default dict is unchanged."""
    c = critical_speeds(campbell(paper_rotor, np.linspace(0.0, 800.0, 41), n_modes=8))[0]
    assert set(c.to_dict()) == {"speed", "frequency", "excitation", "branch", "whirl", "mode_type",
                                "shaft_energy_fraction"}
    d = c.to_dict(lines=True)
    assert d["ratio"] in (1.0, 1.2) and d["shafts"] == [d["excitation"]]


def test_outer_slower_than_inner(paper_model):
    """r_u = 0.8: the lines are 0.8x (outer) and 1x (inner), ascending; speed_ratio is still r_u."""
    c = campbell(assemble(paper_model.with_speed_ratio(0.8)), np.linspace(0.0, 1500.0, 31), n_modes=8)
    assert list(c.excitations.items()) == [("outer", 0.8), ("inner", 1.0)] and c.speed_ratio == 0.8


def test_mild_anisotropy_is_not_taken_for_isotropy():
    """kyy = kxx (1 + 1e-4): the split of the pairs (about 1e-6 here) must be resolved, not rounded away by treating
    the rotor as isotropic."""
    model = free_shaft(n_el=12, d=0.03, bearings=(LinearBearing("a", "s", 0, 1e6, 1e6 * (1 + 1e-4)),
                                                  LinearBearing("b", "s", 12, 1e6, 1e6)))
    r = assemble(model)
    a, b = modes(r, 0.0, n_modes=8), reference_modes(r, 0.0, n_modes=8)
    np.testing.assert_allclose(a.natural_frequencies, b["natural_frequencies"], rtol=1e-10)
    assert np.min(np.diff(a.natural_frequencies)[::2]) > 1e-7 * a.natural_frequencies[0]
