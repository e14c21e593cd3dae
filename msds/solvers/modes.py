r"""Damped complex modes of an assembled rotor, at one speed or at many speeds in one call.

The first-order form of :math:`M\ddot q + (C + \omega_L G_\Sigma)\dot q + K q = 0`
with :math:`G_\Sigma = \sum_s r_s G_s` is solved for eigenvalues
:math:`\lambda = -\zeta\omega_n \pm i\omega_d`.  Each mode is reported once, with
:math:`\omega_d \ge 0`; :func:`modes` lists them in ascending :math:`\omega_d`.

How they are computed
    The mass matrix is reduced once by its Cholesky factor :math:`M = LL^H` (no inverse of
    :math:`M` is formed): :math:`\hat K = L^{-1}KL^{-H}` and likewise :math:`\hat C`,
    :math:`\hat G`, so the state matrix is
    :math:`\begin{bmatrix}0 & I\\ -\hat K & -(\hat C + \omega_L\hat G)\end{bmatrix}`.
    When the rotor is isotropic (every matrix unchanged by a 90 degree turn about the spin
    axis, as for the paper's rotor: isotropic bearings, no cross-coupling) the problem is
    written in the complex coordinates :math:`x + iy` (and :math:`\theta_x + i\theta_y`) of
    half the size: its eigenvalues with :math:`\mathrm{Im}\,\lambda > 0` are the forward
    modes, those with :math:`\mathrm{Im}\,\lambda < 0` the backward ones (frequency
    :math:`|\mathrm{Im}\,\lambda|`), exactly, with no degenerate pairs at rest.  Otherwise the
    real problem is solved.  The eigenvalues of every speed come from one batched
    ``numpy.linalg.eigvals``; eigenvectors are computed only for the modes kept, by one step
    of inverse iteration on the quadratic :math:`(\lambda^2 I + \lambda\hat D + \hat K)p = b`,
    batched over all speeds and modes and checked by its residual.  At a speed where two kept
    eigenvalues (nearly) coincide, or the residual check fails, the full eigen-decomposition
    of that speed is used instead.

    What runs in parallel
        For many speeds (:func:`~msds.solvers.campbell`) the speeds are dealt out to
        ``workers`` blocks (default 2, or 1 on a one-core machine) solved at the
        same time on threads of a pool that lives for that call only: each block's
        eigenvalues, the choice of its kept modes and their inverse-iteration eigenvectors,
        about 90 % of the work (the LAPACK calls release the GIL).  Each speed's matrices
        are solved on their own, so the result does not depend on the blocks, bit for bit.
        The rest (the mass reduction before; the cluster check, fallback, back-transform,
        classification and tracking after) runs on the calling thread.  BLAS threads would
        compete with these (and are slower for such small matrices): set
        ``OPENBLAS_NUM_THREADS=1``.

    Why every speed is solved densely
        Three methods that avoid most dense solves were measured as prototypes
        (``benchmarks/campbell_methods.py``, on the book's benchmarks page): continuation between
        dense anchors by Rayleigh quotient iteration, a reduced basis of modes at a few speeds, and
        the roots of a secular equation on the undamped modes (for a definite stiffness and a
        low-rank semidefinite damping, as bearings give).  With NumPy on a two-core machine none
        beats the threaded dense solve by much at equal accuracy: forming the continuation's
        matrices and its many small operations around the solves cost about as much as the solves,
        and the small ones contend for the GIL, so two threads do not speed it up (its batched LU
        solves and the dense eigen-solves do run in parallel); the reduced basis is accurate only
        once refined on the full problem, and neither can show that no mode was missed.  The
        secular method does (each eigenvalue in a disc that holds exactly one) and beats the dense
        solve on one thread, but its root-finding is a run of array passes that two threads barely
        split, and it covers only that class of rotors.

Rigid-body modes
    A free (or partly free) rotor has rigid-body motions at zero frequency.  They are found
    from the model, not from a threshold on the eigenvalues (which would depend on the mesh
    and on how light a DOF is): the shafts' bending stores no energy exactly on each
    shaft's rigid translations and rotations, so the rigid-body motions are those of them
    that the bearings' stiffness does not resist, the null space of
    :math:`R^T K_{bearings} R` (a matrix of bearing stiffnesses alone; singular values at or
    below ``rigid_body_tolerance``, default 1e-10, times the largest are null).  A rotor on
    soft supports is therefore not free, however soft they are against the shaft (only a
    support 1e-10 times as stiff as the stiffest bearing counts as absent).  Rigid-body modes are reported
    with frequency 0, damping ratio 0, whirl ``"none"``, strain-energy share 0 and mode type
    ``"rigid-body"``, their shapes a real, mass-orthonormal basis of that null space, and
    their subspace is deflated from the eigenvalue problem, so that no rounding noise around
    zero (of order the square root of the machine precision for these defective
    eigenvalues) is listed as a mode.  Any other mode whose shape lies in the rigid-body
    motions to that tolerance (share of its kinetic energy outside them), such as the
    nutation of a free rotor, is also ``"rigid-body"``.

Whirl direction
    With :math:`x = \mathrm{Re}(X e^{i\omega t})`, :math:`y = \mathrm{Re}(Y e^{i\omega t})`,
    the forward (counter-clockwise, with the +z spin) part of a node's orbit
    has radius :math:`|X + iY|/2` and the backward part :math:`|X - iY|/2`.
    ``forward_fraction`` sums their squares over all nodes; a mode is
    ``"forward"`` above 0.5, ``"backward"`` below (``"none"`` for zero-frequency modes).

Mode type
    ``shaft_energy_fraction`` is the share of the mode's strain energy
    :math:`\tfrac12\phi^H K(f)\phi` (with the sleeve factors ``f``) stored in the shafts'
    bending (the rest is in the bearings); it is 0 for rigid-body modes (no strain energy), so
    it is never undefined.
    ``mode_type`` is ``"rigid-body"`` as above, else ``"bending"`` when the share exceeds
    ``bending_threshold`` (0.5), else ``"rigid"`` (bearing-dominated).
"""

from __future__ import annotations

import operator
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .. import _validate as v
from ..fe.assembly import AssembledRotor

__all__ = ["Modes", "modes", "state_matrix"]

#: Kept eigenvalues of one speed closer than this (relative) use the full eigen-decomposition.
_CLUSTER_RTOL = 1e-6
#: Largest accepted relative residual of an inverse-iteration eigenvector.
_RESIDUAL_TOL = 1e-9


@dataclass(frozen=True)
class Modes:
    """Modes at one speed (arrays over modes, ascending damped frequency).

    Attributes
    ----------
    speed : float
        Inner-rotor (reference) speed, rad/s.
    eigenvalues : ndarray, complex
        :math:`\\lambda` with :math:`\\mathrm{Im}\\,\\lambda \\ge 0`, 1/s.
    natural_frequencies : ndarray
        Damped natural frequencies :math:`\\omega_d = \\mathrm{Im}\\,\\lambda`, rad/s.
    damping_ratios : ndarray
        :math:`\\zeta = -\\mathrm{Re}\\,\\lambda / |\\lambda|` (0 for zero-frequency rigid-body modes).
    forward_fraction : ndarray
        Share of forward whirl (0..1).
    whirl : tuple of str
        "forward", "backward" or "none" (zero frequency).
    shaft_energy_fraction : ndarray
        Share of strain energy in the shafts' bending (0..1; 0 without strain energy).
    mode_type : tuple of str
        "bending", "rigid" (bearing-dominated) or "rigid-body".
    shapes : ndarray (n_dof, n_modes), complex
        Displacement part of the eigenvectors, each scaled to unit largest translation.
    warnings : tuple of str
        Notes on the result, e.g. that fewer modes exist than were asked for.
    """

    speed: float
    eigenvalues: np.ndarray
    natural_frequencies: np.ndarray
    damping_ratios: np.ndarray
    forward_fraction: np.ndarray
    whirl: tuple
    shaft_energy_fraction: np.ndarray
    mode_type: tuple
    shapes: np.ndarray
    warnings: tuple = ()

    def to_dict(self):
        return {
            "speed": float(self.speed),
            "natural_frequencies": self.natural_frequencies.tolist(),
            "damping_ratios": self.damping_ratios.tolist(),
            "whirl": list(self.whirl),
            "mode_type": list(self.mode_type),
            "shaft_energy_fraction": self.shaft_energy_fraction.tolist(),
        }


def state_matrix(rotor: AssembledRotor, speed, factors=None):
    """First-order system matrix ``A`` (2n x 2n) with ``z = [q, q_dot]``, ``z_dot = A z``.

    Formed with a solve against ``M`` (no explicit inverse).  The modal solvers do not use it
    (they work on the Cholesky-reduced form); it is kept for users and tests.

    Parameters
    ----------
    rotor : AssembledRotor
    speed : float
        Inner-rotor (reference) speed, rad/s.
    factors : array_like (n_sleeves,), optional
        Sleeve stiffness factors.

    Returns
    -------
    ndarray (2 n_dof, 2 n_dof), 1/s and 1/s^2 blocks
    """
    K = _stiffness(rotor, factors)
    D = rotor.C + rotor.gyroscopic(speed)
    n = rotor.n_dof
    MK = np.linalg.solve(rotor.M, np.hstack([K, D]))
    return np.block([[np.zeros((n, n)), np.eye(n)], [-MK[:, :n], -MK[:, n:]]])


# ---------------------------------------------------------------- the batched solver

def _stiffness(rotor, factors):
    K = rotor.stiffness(factors)
    if K.ndim != 2:
        raise v.ParameterError(f"factors must be one value per sleeve (shape ({len(rotor.sleeve_names)},)) for the "
                               f"modal solvers, got shape {np.shape(factors)}")
    return K


def _turned(A):
    """``R A R^T`` for the 90 degree turn R about z: (x, y, theta_x, theta_y) -> (-y, x, -theta_y, theta_x)."""
    n = A.shape[-1]
    src = (np.arange(n) ^ 1)  # x <-> y, theta_x <-> theta_y within each node
    sign = np.where(np.arange(n) % 2 == 0, -1.0, 1.0)
    return sign[:, None] * A[np.ix_(src, src)] * sign[None, :]


def _is_isotropic(mats, rtol=1e-12):
    return all(np.abs(_turned(A) - A).max() <= rtol * max(np.abs(A).max(), 1e-300) for A in mats)


def _forward_part(A):
    """The matrix on the complex coordinates ``v = U^H q = (x + i y) / sqrt 2`` (per node: translation, rotation).

    ``U^H A U`` for ``U`` with columns ``(e_even - i e_odd) / sqrt 2`` (even DOFs ``x``, ``theta_x``; odd ``y``,
    ``theta_y``): the invariant subspace of the turn with eigenvalue ``i``, where the motion ``U v e^{i w t}`` is a
    forward whirl for ``w > 0``.  Exact (the problem splits) for a real ``A`` that commutes with the turn.
    """
    e, o = slice(0, None, 2), slice(1, None, 2)
    return 0.5 * (A[e, e] + A[o, o] + 1j * (A[o, e] - A[e, o]))


@dataclass(frozen=True)
class _Reduced:
    """The mass-reduced matrices of a rotor (see the module docstring); ``m`` = reduced size."""

    isotropic: bool
    L: np.ndarray  # Cholesky factor of M (or of its forward part), m x m
    K: np.ndarray  # hat K, m x m
    C: np.ndarray  # hat C
    G: np.ndarray  # hat G_Sigma (per unit inner speed)
    rigid: np.ndarray  # (n_dof, n_rigid) real rigid-body motions (null space of K), mass-orthonormal
    N: np.ndarray  # (m, m_rigid) orthonormal rigid-body subspace in the reduced coordinates
    E: np.ndarray  # (m, m - m_rigid) its orthonormal complement


def _shaft_rigid_motions(rotor):
    """(n_dof, 4 n_shafts): each shaft's rigid translations in x, y and rotations about y, x.

    Exact null vectors of every shaft element's stiffness (cubic Hermite elements represent them exactly)."""
    n, d = rotor.n_dof, rotor.dofs
    R = np.zeros((n, 4 * len(d.shaft_names)))
    ends = list(d.node_offset[1:]) + [d.n_nodes]
    for s, (a, b) in enumerate(zip(d.node_offset, ends)):
        k = np.arange(a, b)
        z = rotor.node_z[a:b] - np.mean(rotor.node_z[a:b])
        R[4 * k, 4 * s] = 1.0  # x
        R[4 * k + 1, 4 * s + 1] = 1.0  # y
        R[4 * k, 4 * s + 2] = z  # theta_y = 1: x = z (x' = theta_y)
        R[4 * k + 3, 4 * s + 2] = 1.0
        R[4 * k + 1, 4 * s + 3] = -z  # theta_x = 1: y = -z (y' = -theta_x)
        R[4 * k + 2, 4 * s + 3] = 1.0
    return R


def _rigid_body_basis(rotor, tol):
    """Real null space of the stiffness (rigid-body motions), mass-orthonormal, shape (n_dof, n_rigid).

    The shafts' bending stores no energy exactly on each shaft's rigid motions, so the null space is the
    part of those motions the bearings do not hold: the null space of ``R^T K_bearings R`` (a matrix of
    size 4 n_shafts in bearing stiffnesses alone, independent of the mesh), scaled to a unit diagonal;
    singular values at or below ``tol`` times the largest are null.
    """
    R = _shaft_rigid_motions(rotor)
    Kr = R.T @ rotor.K_bearings @ R
    dg = np.abs(np.diag(Kr))
    sc = 1.0 / np.sqrt(np.where(dg > 0, dg, 1.0))
    _, sv, Vh = np.linalg.svd(sc[:, None] * Kr * sc[None, :])  # cross-coupled bearings: K is not symmetric
    sv = np.concatenate([sv, np.zeros(Kr.shape[0] - sv.size)])
    Rn = R @ (sc[:, None] * Vh.T[:, sv <= tol * sv[0]]) if sv[0] > 0 else R
    if Rn.shape[1]:
        c = np.linalg.cholesky(Rn.T @ rotor.M @ Rn)
        Rn = sla.solve_triangular(c, Rn.T, lower=True).T
    return Rn


def _reduce(rotor, K, rigid_body_tolerance):
    G = np.einsum("s,sab->ab", rotor.speed_ratios, rotor.G)
    mats = (rotor.M, K, rotor.C, G)
    iso = rotor.n_dof % 4 == 0 and _is_isotropic(mats)
    if iso:
        mats = tuple(_forward_part(A) for A in mats)
    try:
        L = np.linalg.cholesky(mats[0])
    except np.linalg.LinAlgError:
        raise v.ParameterError("the mass matrix is not positive definite (every DOF needs mass or inertia; "
                               "check shaft densities and disc inertias)") from None

    def red(A):
        X = sla.solve_triangular(L, A, lower=True, check_finite=False)
        return sla.solve_triangular(L, X.conj().T, lower=True, check_finite=False).conj().T

    Kh, Ch, Gh = (red(A) for A in mats[1:])
    rigid = _rigid_body_basis(rotor, rigid_body_tolerance)
    m = Kh.shape[0]
    N = np.zeros((m, 0), Kh.dtype)
    E = np.eye(m, dtype=Kh.dtype)
    if rigid.shape[1]:
        Rm = rigid[0::2] + 1j * rigid[1::2] if iso else rigid  # the forward part U^H R (up to a factor)
        Q, sv, _ = np.linalg.svd(L.conj().T @ Rm)
        k = int(np.sum(sv > 1e-8 * sv[0]))
        N, E = Q[:, :k], Q[:, k:]
    return _Reduced(iso, L, Kh, Ch, Gh, rigid, N, E)


def _chunks(n, size, budget=1 << 22):
    """Slices of ``range(n)`` with at most ``budget`` array elements each (``size`` elements per item)."""
    step = max(1, budget // max(size, 1))
    return [slice(i, min(i + step, n)) for i in range(0, n, step)]


def _damping(red, speeds):
    """hat C + speed * hat G for every speed, (S, m, m)."""
    return red.C[None] + np.asarray(speeds)[:, None, None] * red.G[None]


def _eigenvalues(red, speeds):
    """All eigenvalues at every speed, (S, size): of the first-order form with the rigid-body subspace deflated.

    With ``p = N a + E b`` (``N`` the rigid-body directions, where hat K vanishes) the state
    ``[b, b_dot, a_dot]`` obeys a system of size ``2 (m - m_r) + m_r`` whose eigenvalues are the nonzero
    ones of the full problem plus well-conditioned zeros (the rigid-body velocities) in place of the
    defective (Jordan) zeros, whose rounding noise would be of order sqrt(machine epsilon).
    Batched over the speeds (in chunks of bounded memory).
    """
    m, size = red.K.shape[0], _state_size(red)
    out = np.empty((speeds.size, size), complex)
    for sl in _chunks(speeds.size, size * size + m * m):
        out[sl] = np.linalg.eigvals(_state_matrices(red, speeds[sl]))
    return out


def _state_size(red):
    """Size of :func:`_state_matrices`' matrices: ``2 (m - m_r) + m_r``."""
    return 2 * red.K.shape[0] - red.N.shape[1]


def _state_matrices(red, speeds):
    """The first-order matrices whose eigenvalues :func:`_eigenvalues` computes, (S, size, size), for ``speeds``."""
    N, E = red.N, red.E
    m, mr = red.K.shape[0], N.shape[1]
    me, size = m - mr, _state_size(red)
    D = _damping(red, speeds)
    Z = np.zeros((D.shape[0], size, size), red.K.dtype if mr == 0 else complex)
    if mr == 0:
        Z[:, :m, m:] = np.eye(m)
        Z[:, m:, :m] = -red.K
        Z[:, m:, m:] = -D
    else:
        Eh, Nh = E.conj().T, N.conj().T
        Z[:, :me, me:2 * me] = np.eye(me)
        Z[:, me:2 * me, :me] = -(Eh @ red.K @ E)
        Z[:, me:2 * me, me:2 * me] = -(Eh @ D @ E)
        Z[:, me:2 * me, 2 * me:] = -(Eh @ D @ N)
        Z[:, 2 * me:, me:2 * me] = -(Nh @ D @ E)
        Z[:, 2 * me:, 2 * me:] = -(Nh @ D @ N)
    return Z


def _full_state(red, speed):
    m = red.K.shape[0]
    return np.block([[np.zeros((m, m)), np.eye(m)], [-red.K, -(red.C + speed * red.G)]])


def _inverse_iteration(red, lam, D, D_norm, K_norm):
    """One step of inverse iteration on ``(lam^2 I + lam D + hat K) p = b`` for every eigenvalue ``lam[p]`` with its
    damping-and-gyroscopic matrix ``D[p]`` (overwritten); returns unit vectors (P, m) and relative residuals (P,).

    The shift is moved a few roundings off the eigenvalue, so that an exactly singular matrix (a decoupled model
    whose eigenvalue is exact) still factorises; the step is dominated by the wanted eigenvector all the same.
    """
    m = red.K.shape[0]
    mu = lam * (1 + 1e-13)
    Q = D if np.iscomplexobj(D) else D.astype(complex)
    Q *= mu[:, None, None]
    Q += red.K
    Q.reshape(mu.size, -1)[:, ::m + 1] += (mu * mu)[:, None]
    rng = np.random.default_rng(20240417)
    b = rng.standard_normal(m) + 1j * rng.standard_normal(m)
    try:
        p = np.linalg.solve(Q, np.broadcast_to(b, mu.shape + (m,))[..., None])
    except np.linalg.LinAlgError:  # still singular: the null vector from the SVD
        p = np.linalg.svd(Q)[2][:, -1, :].conj()[..., None]
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    scale = np.abs(mu) ** 2 + np.abs(mu) * D_norm + K_norm
    res = np.linalg.norm(np.matmul(Q, p)[..., 0], axis=-1) / scale
    return p[..., 0], res


def _circular_pairs(lam, phi, rtol=1e-7):
    """Within each degenerate pair of the real problem (an isotropic rotor at rest that the isotropy test missed)
    choose the pure forward and backward combinations, so that the whirl labels are well defined."""
    n = phi.shape[0]
    A = np.zeros((n, n), complex)  # phi^H A phi = sum_k |X_k + i Y_k|^2
    A[0::4, 0::4] = np.eye(n // 4)
    A[1::4, 1::4] = np.eye(n // 4)
    A[0::4, 1::4] = 1j * np.eye(n // 4)
    A[1::4, 0::4] = -1j * np.eye(n // 4)
    phi = phi.copy()
    i = 0
    while i < len(lam) - 1:
        if abs(lam[i + 1] - lam[i]) <= rtol * abs(lam[i]):
            V = phi[:, i:i + 2]
            _, c = sla.eigh(V.conj().T @ A @ V, V.conj().T @ V)  # ascending: backward first, then forward
            phi[:, i:i + 2] = V @ c
            i += 2
        else:
            i += 1
    return phi


def _default_workers():
    """Threads for a many-speed solve when none is asked for: 2, or 1 where this process may use one core only.

    Two, not every core: the gain was measured on two cores only, and a caller that already runs several solves in
    parallel (processes, or its own threads) should not multiply them; ask for more with ``workers``.
    """
    try:
        n = len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        n = os.cpu_count() or 1
    return min(2, n)


def _workers(workers):
    """``workers`` checked (a whole number >= 1), or the default for ``None``."""
    return _default_workers() if workers is None else _count("workers", workers)


def _in_parallel(fn, parts, workers):
    """``[fn(p) for p in parts]``, the first part on this thread and the others on ``workers - 1`` more threads.

    The pool lives for this call only (no threads outlive it, nothing is shared between calls); starting its thread
    costs about 0.3 ms (measured: the first part starts 0.3-0.5 ms after the call) against the ~25 ms of work each
    part carries for the preset.  The LAPACK calls release the GIL, so the parts run at the same time.  An exception
    in any part is raised here (after every part has finished).
    """
    if workers <= 1 or len(parts) <= 1:
        return [fn(p) for p in parts]
    with ThreadPoolExecutor(max_workers=min(workers, len(parts)) - 1, thread_name_prefix="msds-modes") as pool:
        rest = [pool.submit(fn, p) for p in parts[1:]]
        first = fn(parts[0])
        return [first] + [f.result() for f in rest]


def _speed_blocks(n_speeds, workers):
    """The speed indices dealt out to ``workers`` blocks (at most one per speed): 0, w, 2w, ... to the first.

    Dealt, not cut into contiguous runs: the eigenvalue iterations take longer at high speed (about 12 % more for the
    upper half of the preset's grid), and every block gets its share of each range this way.
    """
    w = min(workers, n_speeds)
    return [np.arange(i, n_speeds, w) for i in range(w)]


def _block_modes(red, speeds, k_max, min_frequency, D_norm, K_norm):
    """Eigenvalues, choice of the kept modes and their eigenvectors for a block of speeds (independent of the others).

    Returns ``lam`` (s, k), ``valid`` (s, k), ``P`` (s, m, k) reduced eigenvectors and ``bad`` (s,) (a failed
    residual check), with ``k = min(k_max, most modes found at one of these speeds)``.  Every number depends only on
    its own speed (each matrix is solved on its own), so the blocks may be computed in any grouping, on any thread.
    """
    S, m, n_rb = speeds.size, red.K.shape[0], red.rigid.shape[1]
    lam = _eigenvalues(red, speeds)
    freq = np.abs(lam.imag) if red.isotropic else lam.imag
    ok = freq > min_frequency
    if n_rb:  # the rigid-body velocities: zeros to rounding
        ok &= np.abs(lam) > 1e-10 * (np.sqrt(K_norm) + D_norm)[:, None]
    k = int(min(k_max, ok.sum(axis=1).max()))
    # Ascending frequency; of two (nearly) equal ones the backward first (an isotropic rotor at rest).
    key = freq * (1 + 1e-9 * (lam.imag > 0)) if red.isotropic else freq
    order = np.argsort(np.where(ok, key, np.inf), axis=1, kind="stable")[:, :k]
    lam = np.take_along_axis(lam, order, axis=1)
    valid = np.take_along_axis(ok, order, axis=1)
    # Eigenvectors of the kept modes, in the reduced coordinates.
    P = np.zeros((S, m, k), complex)
    si, ji = np.nonzero(valid)
    bad = np.zeros(S, bool)
    for sl in _chunks(si.size, 3 * m * m):
        s_, j_ = si[sl], ji[sl]
        u, at = np.unique(s_, return_inverse=True)  # C + speed G once per speed, then gathered per mode
        p, res = _inverse_iteration(red, lam[s_, j_], _damping(red, speeds[u])[at], D_norm[s_], K_norm)
        P[s_, :, j_] = p
        bad[s_[res > _RESIDUAL_TOL]] = True
    return lam, valid, P, bad


def _solve(rotor, speeds, n_keep, factors=None, *, min_frequency=1e-6, rigid_body_tolerance=1e-10, workers=1):
    """Lowest ``n_keep`` modes at every speed.

    The speeds are split into ``workers`` blocks solved at the same time on threads (see :func:`_block_modes`);
    the result does not depend on ``workers``, bit for bit.

    Returns
    -------
    dict
        ``lam`` (S, k) complex physical eigenvalues (Im >= 0), ``shapes`` (S, n, k) complex (unscaled),
        ``valid`` (S, k) bool (False past the modes that exist at that speed), ``rigid`` (k,) bool
        (the zero-frequency rigid-body slots), ``K`` the stiffness used, ``R`` the rigid-body basis.
    """
    K = _stiffness(rotor, factors)
    red = _reduce(rotor, K, rigid_body_tolerance)
    S, n, m = speeds.size, rotor.n_dof, red.K.shape[0]
    n_rb = red.rigid.shape[1]
    # Frobenius norm of hat C + speed hat G, without forming it
    cc, cg, gg = (np.real(np.vdot(a, b)) for a, b in ((red.C, red.C), (red.C, red.G), (red.G, red.G)))
    D_norm = np.sqrt(np.maximum(cc + 2 * speeds * cg + speeds ** 2 * gg, 0.0))
    K_norm = np.linalg.norm(red.K)
    k_max = max(n_keep - n_rb, 0)
    index = _speed_blocks(S, workers)
    blocks = _in_parallel(lambda b: _block_modes(red, speeds[b], k_max, min_frequency, D_norm[b], K_norm),
                          index, workers)
    # Back in speed order.  A block's columns past its own most modes are invalid at all its speeds: they stay so
    # (lam 0, P 0), as in one solve of all speeds.
    k_osc = max(b[0].shape[1] for b in blocks)
    lam, valid = np.zeros((S, k_osc), complex), np.zeros((S, k_osc), bool)
    P, bad = np.zeros((S, m, k_osc), complex), np.zeros(S, bool)
    for at, (lam_b, valid_b, P_b, bad_b) in zip(index, blocks):
        k = lam_b.shape[1]
        lam[at, :k], valid[at, :k], P[at, :, :k], bad[at] = lam_b, valid_b, P_b, bad_b
    lv = np.where(valid, lam, np.nan)
    diff = np.abs(lv[:, :, None] - lv[:, None, :])
    np.einsum("sii->si", diff)[...] = np.inf
    tol = _CLUSTER_RTOL * np.maximum(np.abs(lv[:, :, None]), np.abs(lv[:, None, :]))
    bad |= np.any(diff <= tol, axis=(1, 2))
    for s in np.nonzero(bad)[0]:
        w, V = np.linalg.eig(_full_state(red, speeds[s]))
        taken = np.zeros(w.size, bool)
        for j in np.nonzero(valid[s])[0]:
            i = int(np.argmin(np.where(taken, np.inf, np.abs(w - lam[s, j]))))
            taken[i] = True
            P[s, :, j] = V[:m, i]
    # Back to the physical DOFs.
    X = sla.solve_triangular(red.L, P.transpose(1, 0, 2).reshape(m, -1), lower=True, trans="C")
    X = X.reshape(m, S, k_osc).transpose(1, 0, 2)
    if red.isotropic:
        phi = np.zeros((S, n, k_osc), complex)
        phi[:, 0::2] = X
        phi[:, 1::2] = -1j * X
        back = lam.imag < 0
        phi = np.where(back[:, None, :], phi.conj(), phi)
        lam = np.where(back, lam.conj(), lam)
    else:
        phi = X.astype(complex)
        for s in np.nonzero(bad)[0]:
            j = np.nonzero(valid[s])[0]
            phi[s][:, j] = _circular_pairs(lam[s, j], phi[s][:, j])
    lam = np.where(valid, lam, 0.0)
    k_rb = min(n_rb, n_keep)
    lam = np.concatenate([np.zeros((S, k_rb), complex), lam], axis=1)
    phi = np.concatenate([np.broadcast_to(red.rigid[None, :, :k_rb].astype(complex), (S, n, k_rb)), phi], axis=2)
    valid = np.concatenate([np.ones((S, k_rb), bool), valid], axis=1)
    rigid = np.arange(lam.shape[1]) < k_rb
    return {"lam": lam, "shapes": phi, "valid": valid, "rigid": rigid, "K": K, "R": red.rigid}


def _unit_translation(phi):
    """``phi`` (S, n, k) scaled so that in every shape the largest translation (x or y) is 1 (the first of equal
    ones); a shape with no translation is scaled by its largest entry, an all-zero one is left zero."""
    S, n, k = phi.shape
    at = np.flatnonzero(np.arange(n) % 4 < 2)  # x and y of every node
    amp = np.abs(phi[:, at])
    idx = at[np.argmax(amp, axis=1)]
    none = amp.max(axis=1) == 0
    if none.any():  # rare (a pure tilt): only then the magnitudes of all DOFs
        idx = np.where(none, np.argmax(np.abs(phi), axis=1), idx)
    ref = np.take_along_axis(phi, idx[:, None, :], axis=1)
    return phi / np.where(ref == 0, 1.0, ref)


def _classify(rotor, sol, bending_threshold, rigid_body_tolerance):
    """Scale the shapes and derive frequencies, damping, whirl, energy shares and types; arrays (S, k)."""
    lam, phi = sol["lam"], _unit_translation(sol["shapes"])
    S, n, k = phi.shape
    flat = phi.transpose(1, 0, 2).reshape(n, S * k)
    # phi^H A phi for the stiffness and the bearings' part of it, every speed and mode: one product for both
    KK = np.concatenate([sol["K"], rotor.K_bearings]).astype(complex)
    AF = (KK @ flat).reshape(2, n, S * k)
    u_tot, u_b = np.real(np.sum(flat.conj()[None] * AF, axis=1)).reshape(2, S, k)
    # Rigid-body content: the mass-weighted share of the shape in the rigid-body motions.
    R = sol["R"]
    if R.shape[1]:
        Mflat = rotor.M @ flat
        kin = np.real(np.sum(flat.conj() * Mflat, axis=0)).reshape(S, k)
        in_rb = np.sum(np.abs(R.T @ Mflat) ** 2, axis=0).reshape(S, k)
        rigid_body = sol["rigid"][None, :] | (kin - in_rb <= rigid_body_tolerance * kin)
    else:
        rigid_body = np.zeros((S, k), bool)
    strained = ~rigid_body & (u_tot > 0)
    share = np.where(strained, np.clip((u_tot - u_b) / np.where(strained, u_tot, 1.0), 0.0, 1.0), 0.0)
    X, Y = phi[:, 0::4], phi[:, 1::4]
    f = np.sum(np.abs(X + 1j * Y) ** 2, axis=1)
    b = np.sum(np.abs(X - 1j * Y) ** 2, axis=1)
    ff = np.where(f + b > 0, f / np.where(f + b > 0, f + b, 1.0), 0.5)
    freq = lam.imag.copy()
    mag = np.abs(lam)
    zeta = np.where(mag > 0, -lam.real / np.where(mag > 0, mag, 1.0), 0.0)
    zero = sol["rigid"][None, :] | (freq == 0)
    whirl = np.array(["backward", "forward", "none"], dtype=object)[np.where(zero, 2, ff > 0.5)]
    mtype = np.array(["rigid", "bending", "rigid-body"], dtype=object)[
        np.where(rigid_body, 2, share > bending_threshold)]
    return {"eigenvalues": lam, "natural_frequencies": freq, "damping_ratios": zeta, "forward_fraction": ff,
            "whirl": whirl, "shaft_energy_fraction": share, "mode_type": mtype, "shapes": phi}


def _count(name, value, low=1):
    try:
        i = operator.index(value)
    except TypeError:
        raise v.ParameterError(f"{name} must be a whole number >= {low}, got {value!r}") from None
    if isinstance(value, bool) or i < low:
        raise v.ParameterError(f"{name} must be a whole number >= {low}, got {value!r}")
    return i


def _options(bending_threshold, min_frequency, rigid_body_tolerance):
    v.in_range("bending_threshold", bending_threshold, 0.0, 1.0)
    v.nonnegative("min_frequency", min_frequency)
    v.in_range("rigid_body_tolerance", rigid_body_tolerance, 0.0, 1e-2)


def modes(rotor: AssembledRotor, speed=0.0, *, n_modes=None, factors=None, bending_threshold=0.5,
          min_frequency=1e-6, rigid_body_tolerance=1e-10):
    """Damped modes of ``rotor`` at inner-rotor speed ``speed`` (rad/s), in ascending damped frequency.

    Parameters
    ----------
    rotor : AssembledRotor
    speed : float
        Inner-rotor (reference) speed, rad/s (>= 0); shaft ``s`` turns at ``r_s * speed``.
    n_modes : int, optional
        Keep the lowest ``n_modes`` (>= 1; default: all).  When fewer exist, all are returned
        and ``warnings`` says so.
    factors : array_like (n_sleeves,), optional
        Sleeve stiffness factors (see :meth:`AssembledRotor.stiffness`); they enter the
        eigenproblem and the strain-energy shares.
    bending_threshold : float
        Shaft strain-energy share above which a mode is called "bending" (0..1).
    min_frequency : float
        Modes with damped frequency at or below this (rad/s) are dropped (overdamped); the
        zero-frequency rigid-body modes are reported regardless.
    rigid_body_tolerance : float
        Generalised eigenvalues of ``(K, M)`` at or below this times the largest count as
        rigid-body (zero) modes (see the module docstring); 1/s^2 relative, in [0, 1e-2].

    Returns
    -------
    Modes
    """
    v.nonnegative("speed", speed)
    v.single("speed", speed, "rad/s", "use campbell() for many speeds")
    _options(bending_threshold, min_frequency, rigid_body_tolerance)
    wanted = None if n_modes is None else _count("n_modes", n_modes)
    n_keep = 2 * rotor.n_dof if wanted is None else wanted
    sol = _solve(rotor, np.array([float(speed)]), n_keep, factors, min_frequency=min_frequency,
                 rigid_body_tolerance=rigid_body_tolerance)
    keep = sol["valid"][0]
    c = _classify(rotor, sol, bending_threshold, rigid_body_tolerance)
    notes = ()
    if wanted is not None and keep.sum() < wanted:
        notes = (f"asked for {wanted} modes, the model has {int(keep.sum())} at {float(speed):g} rad/s "
                 f"({rotor.n_dof} DOFs; overdamped modes are not counted); returning those",)
    return Modes(
        speed=float(speed),
        eigenvalues=c["eigenvalues"][0, keep],
        natural_frequencies=c["natural_frequencies"][0, keep],
        damping_ratios=c["damping_ratios"][0, keep],
        forward_fraction=c["forward_fraction"][0, keep],
        whirl=tuple(c["whirl"][0, keep]),
        shaft_energy_fraction=c["shaft_energy_fraction"][0, keep],
        mode_type=tuple(c["mode_type"][0, keep]),
        shapes=c["shapes"][0][:, keep],
        warnings=notes,
    )
