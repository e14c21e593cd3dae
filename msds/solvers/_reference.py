"""The original per-speed modal solver and Campbell tracker, kept as a reference.

This is the implementation :mod:`msds.solvers.modes` and :mod:`msds.solvers.campbell`
replaced (one dense ``scipy.linalg.eig`` of the explicit first-order matrix
``[[0, I], [-M^-1 K, -M^-1 D]]`` per speed, then an assignment by MAC).  It is not
part of the public API: the tests compare the fast solver against it and
``benchmarks/bench_campbell.py`` times both.  Known limits, fixed in the new
solver and deliberately left here: it assumes shaft 1 is the outer shaft, needs
at least two speeds, raises IndexError when fewer modes exist than asked, and
gives a NaN strain-energy share for rigid-body modes.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
from scipy.optimize import linear_sum_assignment

__all__ = ["reference_modes", "reference_campbell"]


def _state_matrix(rotor, speed, factors=None):
    K = rotor.stiffness(factors)
    D = rotor.C + rotor.gyroscopic(speed)
    n = rotor.n_dof
    Minv = np.linalg.inv(rotor.M)
    return np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ D]])


def _circularise(lam, phi, rtol=1e-7):
    n = phi.shape[0]
    idx = np.arange(n // 4)
    u = np.zeros((n // 4, n), complex)
    u[idx, 4 * idx] = 1.0
    u[idx, 4 * idx + 1] = 1j
    A = np.conj(u).T @ u
    i = 0
    phi = phi.copy()
    while i < len(lam) - 1:
        if abs(lam[i + 1] - lam[i]) <= rtol * abs(lam[i]):
            V = phi[:, i:i + 2]
            F = V.conj().T @ A @ V
            S = V.conj().T @ V
            _, c = sla.eigh(F, S)
            phi[:, i:i + 2] = V @ c
            i += 2
        else:
            i += 1
    return phi


def reference_modes(rotor, speed=0.0, *, n_modes=None, factors=None, bending_threshold=0.5, min_frequency=1e-6):
    """Modes at one speed, the original way: a dict of arrays (ascending damped frequency)."""
    n = rotor.n_dof
    lam, vec = sla.eig(_state_matrix(rotor, speed, factors))
    keep = lam.imag > min_frequency
    lam, vec = lam[keep], vec[:n, keep]
    order = np.argsort(lam.imag)
    lam, phi = lam[order], vec[:, order]
    phi = _circularise(lam, phi)
    if n_modes is not None:
        lam, phi = lam[:n_modes], phi[:, :n_modes]
    trans = np.zeros(n, bool)
    trans[0::4] = trans[1::4] = True
    idx = np.argmax(np.abs(phi * trans[:, None]), axis=0)
    phi = phi / phi[idx, np.arange(phi.shape[1])]
    Ksh = rotor.stiffness(factors) - rotor.K_bearings
    u_sh = np.real(np.einsum("im,ij,jm->m", phi.conj(), Ksh, phi))
    u_b = np.real(np.einsum("im,ij,jm->m", phi.conj(), rotor.K_bearings, phi))
    share = u_sh / (u_sh + u_b)
    X, Y = phi[0::4], phi[1::4]
    f = np.sum(np.abs(X + 1j * Y) ** 2, axis=0)
    b = np.sum(np.abs(X - 1j * Y) ** 2, axis=0)
    ff = f / (f + b)
    return {"eigenvalues": lam, "natural_frequencies": lam.imag.copy(), "damping_ratios": -lam.real / np.abs(lam),
            "forward_fraction": ff, "whirl": tuple("forward" if x > 0.5 else "backward" for x in ff),
            "shaft_energy_fraction": share,
            "mode_type": tuple("bending" if s > bending_threshold else "rigid" for s in share), "shapes": phi}


def _mac(a, b):
    num = np.abs(a.conj().T @ b) ** 2
    return num / np.outer(np.sum(np.abs(a) ** 2, 0), np.sum(np.abs(b) ** 2, 0))


def reference_campbell(rotor, speeds, *, n_modes=8, factors=None, bending_threshold=0.5):
    """Tracked modes over ``speeds`` the original way: a dict of (n_speeds, n_modes) arrays."""
    speeds = np.asarray(speeds, dtype=float)
    extra = n_modes + 4
    fields = ("natural_frequencies", "damping_ratios", "forward_fraction", "shaft_energy_fraction")
    out = {f: np.zeros((speeds.size, n_modes)) for f in fields}
    whirl = np.empty((speeds.size, n_modes), dtype=object)
    mtype = np.empty((speeds.size, n_modes), dtype=object)
    prev = None
    for i, w in enumerate(speeds):
        m = reference_modes(rotor, w, n_modes=extra, factors=factors, bending_threshold=bending_threshold)
        if prev is None:
            sel = np.arange(n_modes)
        else:
            cost = -_mac(prev, m["shapes"]) + 0.1 * np.abs(np.log(m["natural_frequencies"][None, :] /
                                                                  out["natural_frequencies"][i - 1][:, None]))
            _, sel = linear_sum_assignment(cost)
        for f in fields:
            out[f][i] = m[f][sel]
        whirl[i] = [m["whirl"][j] for j in sel]
        mtype[i] = [m["mode_type"][j] for j in sel]
        prev = m["shapes"][:, sel]
    ratio = float(rotor.speed_ratios[1]) if rotor.speed_ratios.size > 1 else 1.0
    out.update(speeds=speeds, frequencies=out.pop("natural_frequencies"), whirl=whirl, mode_type=mtype,
               speed_ratio=ratio)
    return out
