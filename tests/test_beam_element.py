"""Element properties and beam benchmarks with analytic solutions."""

import numpy as np
import pytest
import scipy.linalg as sla

from msds.generated import beam_element as gb

L, EI, MU, RID, RIP = 0.2, 3.5e3, 2.4, 1.3e-4, 2.6e-4


def test_symmetry_and_skew():
    for M in (gb.shaft_stiffness(L, EI), gb.shaft_translational_mass(L, MU), gb.shaft_rotary_inertia(L, RID)):
        np.testing.assert_allclose(M, M.T, atol=0)
    G = gb.shaft_gyroscopic(L, RIP)
    np.testing.assert_allclose(G + G.T, 0, atol=0)
    assert np.abs(G).max() > 0
    Gd = gb.disc_gyroscopic(0.3)
    np.testing.assert_allclose(Gd + Gd.T, 0, atol=0)


def test_positive_semidefinite_with_four_rigid_modes():
    w = np.linalg.eigvalsh(gb.shaft_stiffness(L, EI))
    assert np.sum(np.abs(w) < 1e-9 * w.max()) == 4
    assert np.all(w > -1e-9 * w.max())
    assert np.all(np.linalg.eigvalsh(gb.shaft_translational_mass(L, MU)) > 0)


@pytest.mark.parametrize("mode", ["x", "y", "tilt_xz", "tilt_yz"])
def test_rigid_body_motion_has_no_strain_energy(mode):
    # Node DOFs [x, y, theta_x, theta_y]; theta_y = dx/dz, theta_x = -dy/dz.
    q = {
        "x": [1, 0, 0, 0, 1, 0, 0, 0],
        "y": [0, 1, 0, 0, 0, 1, 0, 0],
        "tilt_xz": [0, 0, 0, 1, L, 0, 0, 1],      # x = z, slope +1
        "tilt_yz": [0, 0, -1, 0, 0, L, -1, 0],    # y = z, slope +1 -> theta_x = -1
    }[mode]
    q = np.array(q, dtype=float)
    assert q @ gb.shaft_stiffness(L, EI) @ q == pytest.approx(0, abs=1e-9 * EI)


def test_wrong_sign_rotation_is_not_rigid():
    q = np.array([0, 0, 1, 0, 0, L, 1, 0], dtype=float)  # y = z with theta_x = +1 bends
    assert q @ gb.shaft_stiffness(L, EI) @ q > 1.0


def test_total_mass_and_inertia():
    M = gb.shaft_translational_mass(L, MU)
    ones_x = np.array([1, 0, 0, 0, 1, 0, 0, 0], dtype=float)
    assert ones_x @ M @ ones_x == pytest.approx(MU * L, rel=1e-14)
    # Rigid rotation about the element midpoint in XOZ: x = z - L/2, theta_y = 1.
    q = np.array([-L / 2, 0, 0, 1, L / 2, 0, 0, 1])
    expected = MU * L**3 / 12 + RID * L  # translational + rotary inertia
    assert q @ (M + gb.shaft_rotary_inertia(L, RID)) @ q == pytest.approx(expected, rel=1e-13)


def test_disc_gyroscopic_sign_gives_forward_frequency_ip_over_id():
    """A free spinning disc with conical stiffness: forward whirl tends to (Ip/Id) Omega."""
    Id, Ip, k, Om = 0.05, 0.1, 1e3, 5000.0
    M = gb.disc_mass(1.0, Id)[2:, 2:]
    G = gb.disc_gyroscopic(Ip)[2:, 2:]
    K = k * np.eye(2)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), -np.linalg.solve(M, Om * G)]])
    lam, vec = np.linalg.eig(A)
    wmax = np.abs(lam.imag).max()
    assert wmax == pytest.approx(Ip / Id * Om, rel=1e-3)
    # q(t) = Re(v e^{i w t}) with w > 0.  The axis direction is (a, b) = (theta_y, -theta_x);
    # counter-clockwise (forward, with the +z spin) means a = cos, b = sin, i.e. complex
    # amplitudes B = -i A, so the backward component A - iB vanishes.
    i = np.argmax(lam.imag)
    A, B = vec[1, i], -vec[0, i]
    assert abs(A - 1j * B) < 1e-8 * abs(A + 1j * B)
    # ... and the slowest positive-frequency mode whirls backward.
    j = np.argmin(np.where(lam.imag > 0, lam.imag, np.inf))
    A, B = vec[1, j], -vec[0, j]
    assert abs(A + 1j * B) < 1e-8 * abs(A - 1j * B)


def _plane_beam(n_el, length, ei, mu, bc):
    """Assemble one bending plane (DOFs [w, w'] per node) from the generated XOZ entries."""
    idx = [0, 3, 4, 7]  # x1, theta_y1, x2, theta_y2
    le = length / n_el
    ke = gb.shaft_stiffness(le, ei)[np.ix_(idx, idx)]
    me = gb.shaft_translational_mass(le, mu)[np.ix_(idx, idx)]
    n = 2 * (n_el + 1)
    K, M = np.zeros((n, n)), np.zeros((n, n))
    for e in range(n_el):
        s = slice(2 * e, 2 * e + 4)
        K[s, s] += ke
        M[s, s] += me
    keep = np.ones(n, bool)
    if bc == "pinned":
        keep[[0, n - 2]] = False
    K, M = K[np.ix_(keep, keep)], M[np.ix_(keep, keep)]
    w2 = sla.eigh(K, M, eigvals_only=True)
    return np.sqrt(np.clip(w2, 0, None))


def _rate(errors, ns):
    """Observed order from the two finest meshes (coarser ones are pre-asymptotic for high modes)."""
    return np.log(errors[-2] / errors[-1]) / np.log(ns[-1] / ns[-2])


def test_simply_supported_convergence_rate_four():
    length, ei, mu = 0.706, 3504.84, 7850 * np.pi * (0.0125**2 - 0.0075**2)
    exact = np.array([(k * np.pi) ** 2 * np.sqrt(ei / (mu * length**4)) for k in (1, 2, 3)])
    ns = np.array([4, 8, 16, 32])
    errs = np.array([[abs(_plane_beam(n, length, ei, mu, "pinned")[k] / exact[k] - 1) for k in range(3)] for n in ns])
    assert errs[-1].max() < 2e-5
    for k in range(3):
        assert _rate(errs[:, k], ns) == pytest.approx(4.0, abs=0.3)


def test_free_free_convergence_rate_four():
    length, ei, mu = 1.0, 1e4, 10.0
    betal = np.array([4.730040745, 7.853204624, 10.995607838])
    exact = betal**2 * np.sqrt(ei / (mu * length**4))
    ns = np.array([4, 8, 16, 32])
    errs = []
    for n in ns:
        w = _plane_beam(n, length, ei, mu, "free")
        assert np.all(w[:2] < 1e-4 * exact[0])  # two rigid modes per plane
        errs.append(np.abs(w[2:5] / exact - 1))
    errs = np.array(errs)
    assert errs[-1].max() < 2e-5
    for k in range(3):
        assert _rate(errs[:, k], ns) == pytest.approx(4.0, abs=0.3)
