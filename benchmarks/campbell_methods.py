"""Benchmark: what the Campbell diagram costs, where its floor is, and what three faster methods would give.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/campbell_methods.py            # about 1 minute here
    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/campbell_methods.py --quick    # a smoke run, seconds

writes ``book/data/campbell_methods.json`` (``--out`` another path), which the book's benchmarks page
(``notebooks/10_benchmarks.ipynb``) reads.  After a new run, regenerate that notebook's test reference
(``.venv/bin/python tests/regenerate_references.py 10``) and review it.  The paper preset's Campbell diagram:
50 inner-rotor speeds 0-1500 rad/s, 12 tracked modes (16 computed at every speed: ``extra_modes=4``).

a. ``timings``: ``msds.campbell`` on two threads (the default) and on one, and its modal solve alone on one
   (``modes_serial``: eigenvalues, kept modes' eigenvectors, back to the DOFs; the rest of ``campbell_serial`` is
   the classification and the tracking); its floor, the batched dense
   eigenvalues of every speed (``numpy.linalg.eigvals``, serial and on the same two threads), and the same
   eigenvalues of the state matrices formed beforehand, in double and in single precision (``stack_eigenvalues``,
   ``_single``: whether single precision, refined afterwards, could lower the floor); and three
   alternatives, measured as prototypes kept in this file (not in the package):

   * ``continuation``: the dense eigenvalues at every ``EVERY``-th speed only (the anchors); between them every
     mode of the anchor below a cutoff (the 16th frequency of either anchor plus ``||G||`` times the interval's
     speed span, the largest rate at which an undamped gyroscopic frequency can move) is followed by Rayleigh
     quotient iteration on the quadratic problem (one LU solve of the ``m x m`` complex matrix per step and mode),
     predicted by linear extrapolation from the two speeds before; at the next anchor every followed mode must
     land on a distinct dense eigenvalue and the anchor's 16 kept modes must all be hit (else that interval
     would be solved densely).  Two acceptances: the backward error of the dense path's eigenvectors (1e-9,
     ``modes._RESIDUAL_TOL``), and, in addition, a change of the eigenvalue below 1e-7 in the last step
     (eigenvalues as accurate as the dense ones);
   * ``secular``: the undamped gyroscopic modes of every speed (one real symmetric eigen-solve each, all batched),
     then the damped eigenvalues as the roots of a secular equation in the rank-``p`` damping, all ``2m`` of them
     by the Ehrlich-Aberth iteration, each certified by a disc that holds exactly one eigenvalue (see
     :class:`Secular`); ``secular_undamped`` times its eigen-solves alone (``_threaded``: on two threads);
   * ``reduced basis``: one Galerkin basis of the displacement parts of the modes below the cutoff at a few
     anchor speeds (orthonormalised, singular values below ``tol`` dropped), and the dense eigenvalues of the
     projected problem at every speed.

b. ``accuracy``: the 16 kept eigenvalues of each method against a refined reference (the dense eigenpairs
   improved by two Rayleigh quotient steps), the largest relative error, and how many are wrong (relative
   error above ``WRONG``, 1e-2: another mode's eigenvalue, or a mode missed).
c. ``units``: the cost of one dense eigenvalue solve of the state matrix and of one batched LU solve, from
   which the arithmetic floor of each method is its count of them; and how work scales on two threads: the
   dense eigenvalues of the speeds split between them, the same batch of LU solves on each, and the same run
   of small NumPy operations on each (40 Rayleigh quotients of one speed's followed modes).
d. ``mesh``: ``msds.campbell`` and the dense eigenvalues alone on the preset with every shaft element split
   into 1, 2, 3, 4 (``RotorModel.subdivided``): the growth against the DOFs (a dense eigen-solve is cubic).

The repeats are the outer loop, every method in turn, so that a change of the machine's load falls on all.
"""

import argparse
import datetime
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import msds  # noqa: E402
from msds.solvers.modes import (_RESIDUAL_TOL, _eigenvalues, _full_state, _in_parallel, _reduce,  # noqa: E402
                                _solve, _speed_blocks, _state_matrices)

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_scaling import log, machine, slope, timed  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUT = ROOT / "book" / "data" / "campbell_methods.json"
#: Version of the file's layout (the book page and tests/test_campbell_methods.py read it).
SCHEMA = 1
#: The Campbell diagram timed: the benchmark of issue 13 (50 speeds, 12 tracked modes, 16 computed).
SPEEDS, N_MODES, EXTRA = (0.0, 1500.0, 50), 12, 4
#: Every how many speeds the continuation solves the dense problem.
EVERY = 7
#: The continuation's second acceptance: relative change of the eigenvalue in its last step.
LAMBDA_TOL = 1e-7
#: The secular prototype's certified radius of a kept eigenvalue, and of the others (relative to the modulus).
SECULAR_TOL, SECULAR_LOOSE = 1e-12, 1e-3
#: Relative error above which a kept eigenvalue counts as wrong (another mode's, or a mode missed).
WRONG = 1e-2
FULL = dict(repeats=21, subdivisions=(1, 2, 3, 4), mesh_repeats=5,
            bases=(((0.0, 1500.0), 1e-3), ((0.0, 750.0, 1500.0), 1e-3), ((0.0, 750.0, 1500.0), 1e-6)))
QUICK = dict(repeats=2, subdivisions=(1, 2), mesh_repeats=1, bases=(((0.0, 750.0, 1500.0), 1e-3),))


class Symmetric:
    r"""The mass-reduced quadratic problem :math:`(\lambda^2 I + \lambda(C + \omega G) + K)x = 0` of an isotropic
    rotor in complex coordinates whose rotations are turned by ``i``: ``K`` and ``C`` real symmetric, ``G``
    imaginary symmetric, so the problem is complex symmetric and its left eigenvectors are the transposed right
    ones (the Rayleigh quotient :math:`x^T Q(\lambda) x = 0` is then stationary: cubic convergence)."""

    def __init__(self, red):
        if not red.isotropic or red.N.shape[1]:
            raise ValueError("the prototypes need an isotropic rotor without rigid-body modes")
        m = red.K.shape[0]
        d = np.where(np.arange(m) % 2 == 0, 1.0, 1j)
        turn = lambda A: d.conj()[:, None] * A * d[None, :]  # noqa: E731
        K, C, self.G = turn(red.K), turn(red.C), turn(red.G)
        assert np.abs(K.imag).max() <= 1e-12 * np.abs(K).max() and np.abs(C.imag).max() <= 1e-12 * np.abs(C).max()
        assert np.abs(self.G.real).max() <= 1e-12 * np.abs(self.G).max()
        self.K, self.C, self.m = K.real.copy(), C.real.copy(), m
        self.K_norm = np.linalg.norm(self.K)
        self.cc, self.cg, self.gg = (np.real(np.vdot(a, b)) for a, b in ((self.C, self.C), (self.C, self.G),
                                                                          (self.G, self.G)))
        self.gamma = np.linalg.norm(self.G, 2)  # |d omega / d speed| <= ||G|| for an undamped gyroscopic mode
        self.solves = 0

    def products(self, x, w):
        """``K x`` and ``(C + w G) x`` for rows ``x`` (B, m) at speeds ``w`` (B,)."""
        return x @ self.K.T, x @ self.C.T + w[:, None] * (x @ self.G.T)

    def quotient(self, x, w, near):
        """The root of ``x^T Q(lam) x = 0`` nearest ``near`` (the stable form of the quadratic formula)."""
        Kx, Dx = self.products(x, w)
        a, b, c = np.sum(x * x, axis=1), np.sum(x * Dx, axis=1), np.sum(x * Kx, axis=1)
        s = np.sqrt(b * b - 4 * a * c)
        s = np.where(np.real(np.conj(b) * s) >= 0, s, -s)
        q = -0.5 * (b + s)
        r1, r2 = q / a, c / q
        return np.where(np.abs(r1 - near) <= np.abs(r2 - near), r1, r2)

    def residual(self, x, lam, w):
        """``||Q(lam) x|| / (|lam|^2 + |lam| ||C + w G|| + ||K||)`` for unit ``x``: the backward error."""
        Kx, Dx = self.products(x, w)
        r = lam[:, None] ** 2 * x + lam[:, None] * Dx + Kx
        Dn = np.sqrt(np.maximum(self.cc + 2 * w * self.cg + w * w * self.gg, 0.0))
        return np.linalg.norm(r, axis=1) / (np.abs(lam) ** 2 + np.abs(lam) * Dn + self.K_norm)

    def step(self, x, lam0, w):
        """One Rayleigh quotient step: solve ``Q(lam0) y = Q'(lam0) x``, then the quotient of ``y``."""
        B, m = x.shape
        mu = lam0 * (1 + 1e-13)  # off the eigenvalue by a few roundings: an exact shift still factorises
        Q = mu[:, None, None] * (self.C + w[:, None, None] * self.G) + self.K
        Q.reshape(B, -1)[:, ::m + 1] += (mu * mu)[:, None]
        _, Dx = self.products(x, w)
        y = np.linalg.solve(Q, (Dx + 2 * lam0[:, None] * x)[..., None])[..., 0]
        self.solves += B
        y /= np.linalg.norm(y, axis=1, keepdims=True)
        lam1 = self.quotient(y, w, lam0)
        return y, lam1, self.residual(y, lam1, w)


class Secular:
    r"""The damped eigenvalues of every speed as the roots of a secular equation on the undamped modes.

    In the turned coordinates of :class:`Symmetric` (``K`` real symmetric, positive definite here; ``G = iH`` with
    ``H`` real symmetric; ``C`` real symmetric, positive semidefinite, of rank ``p``: the bearings' damping, one per
    bearing, ``p = 4`` for the preset's three AMBs and inter-shaft bearing) the undamped problem
    :math:`(\lambda^2 I + \lambda\Omega G + K)x = 0` with :math:`K = LL^T` is the real symmetric eigenproblem of
    :math:`\begin{bmatrix}0 & -L^T\\ -L & \Omega H\end{bmatrix}` (eigenvalues :math:`\theta_j`, orthonormal
    eigenvectors :math:`Q`): undamped eigenvalues :math:`-i\theta_j`, all of them.
    With :math:`C = RR^T`, the damped eigenvalues are those of :math:`\mathrm{diag}(-i\theta) - FF^T`,
    :math:`F = Q_v^T R` (``n x p``, ``Q_v`` the velocity rows of ``Q``), so by the determinant lemma the roots of
    the monic polynomial of degree ``n = 2m``

    .. math:: p(z) = \prod_j (z + i\theta_j)\,\det\bigl(I_p + F^T (z + i\Theta)^{-1} F\bigr),

    found all at once by the Ehrlich-Aberth iteration (``p'/p`` from the ``p x p`` matrix, no ``n x n`` solve),
    started from the second-order perturbation estimates.  A certificate comes free: for any ``z`` the disc
    :math:`|w - z| \le n|p(z)/p'(z)|` holds a root (else :math:`|p'/p| = |\sum 1/(z - w_k)| < |p'/p|`), so ``n``
    pairwise disjoint discs hold one root each: every eigenvalue is found, none twice.  The kept roots are
    iterated until their disc's radius is ``SECULAR_TOL`` of their modulus, the others until ``SECULAR_LOOSE``
    (enough to place them above the kept range); a speed is certified when its discs are disjoint, the kept ones
    that small, and every other disc lies above the kept range.  A speed that is not would be solved densely.
    """

    def __init__(self, sym):
        self.sym, m = sym, sym.m
        try:
            self.L = np.linalg.cholesky(sym.K)
        except np.linalg.LinAlgError:
            raise ValueError("the secular prototype needs a positive definite stiffness") from None
        w, U = np.linalg.eigh(sym.C)
        if w.min() < -1e-12 * max(w.max(), 1e-300):
            raise ValueError("the secular prototype needs a positive semidefinite damping")
        keep = w > 1e-12 * w.max()
        self.R = U[:, keep] * np.sqrt(w[keep])  # C = R R^T
        self.H = sym.G.imag.copy()
        self.p, self.m = int(keep.sum()), m

    def undamped(self, speeds):
        """``theta`` (S, n) ascending and ``Q`` (S, n, n): the undamped eigenvalues ``-i theta`` and modes."""
        m = self.m
        A = np.zeros((speeds.size, 2 * m, 2 * m))
        A[:, :m, m:] = -self.L.T
        A[:, m:, :m] = -self.L
        A[:, m:, m:] = speeds[:, None, None] * self.H
        return np.linalg.eigh(A)

    def roots(self, speeds, k, iters=40, stats=None):
        """The ``k`` kept eigenvalues of every speed (S, k) and whether each speed is certified (S,)."""
        z, _, certified = self.discs(speeds, k, iters, stats)
        return kept(z, k), certified

    def discs(self, speeds, k, iters=40, stats=None):
        """Every eigenvalue of every speed (S, n), the radius of its disc (S, n) and the certificate (S,)."""
        th, Q = self.undamped(speeds)
        m, p = self.m, self.p
        F = Q[:, m:, :].transpose(0, 2, 1) @ self.R  # (S, n, p)
        S, n = th.shape
        P = (F[..., :, None] * F[..., None, :]).reshape(S, n, p * p)  # F_j F_j^T, flattened
        c = F @ F.transpose(0, 2, 1)
        t = -1j * th - np.einsum("sjj->sj", c)  # the diagonal of diag(-i theta) - F F^T
        gap = t[:, :, None] - t[:, None, :]
        np.einsum("sjj->sj", gap)[...] = np.inf
        z = t + (c * c / gap).sum(-1)  # second-order perturbation estimates
        x, y = z.real.copy(), z.imag.copy()  # the roots as two real arrays: cheaper than complex division
        rad = np.full((S, n), np.inf)
        active = np.ones((S, n), bool)
        rows, eye = np.arange(S)[:, None], np.eye(p)
        evaluations, it = 0, 0
        for it in range(iters):
            width = int(active.sum(1).max())
            if width == 0:
                break
            evaluations += int(active.sum())
            at = np.argsort(~active, axis=1, kind="stable")[:, :width]  # each speed's active roots first
            on = np.take_along_axis(active, at, 1)
            xa, ya = x[rows, at], y[rows, at]
            a = np.broadcast_to(xa[:, :, None], (S, width, n))
            b = ya[:, :, None] + th[:, None, :]
            r2 = a * a + b * b
            dr, di = a / r2, -b / r2  # 1 / (z + i theta_j)
            M = (dr @ P + 1j * (di @ P)).reshape(S, width, p, p) + eye
            dM = -((dr * dr - di * di) @ P + 1j * ((2 * dr * di) @ P)).reshape(S, width, p, p)
            dlog = dr.sum(-1) + 1j * di.sum(-1) + np.einsum("skii->sk", np.linalg.solve(M, dM))  # p'/p
            N = 1.0 / dlog
            ex, ey = xa[:, :, None] - x[:, None, :], ya[:, :, None] - y[:, None, :]
            e2 = ex * ex + ey * ey
            e2[rows, np.arange(width)[None, :], at] = np.inf
            step = N / (1.0 - N * ((ex / e2).sum(-1) - 1j * (ey / e2).sum(-1)))  # Aberth
            step = np.where(on, step, 0.0)
            za = xa + 1j * ya - step
            x[rows, at], y[rows, at] = za.real, za.imag
            r = n * np.abs(N) + np.abs(step)  # a root within n |p/p'| of the old z, so within r of the new one
            rad[rows, at] = np.where(on, r, rad[rows, at])
            cut = np.partition(np.abs(y), k - 1, axis=1)[:, k - 1]
            low = np.abs(za.imag) - r <= 1.01 * cut[:, None]  # may be among the kept
            active[rows, at] = on & (r > np.where(low, SECULAR_TOL, SECULAR_LOOSE) * np.abs(za))
        z = x + 1j * y
        certified = certify(z, rad, k) & ~active.any(1)
        lowest = np.argsort(np.abs(y), axis=1, kind="stable")[:, :k]
        kept_z, kept_r = np.take_along_axis(z, lowest, 1), np.take_along_axis(rad, lowest, 1)
        if stats is not None:
            stats.update(rank=self.p, iterations=it + 1 if width else it, root_evaluations=evaluations,
                         roots=int(S * n), certified_speeds=int(certified.sum()),
                         largest_kept_radius=float((kept_r / np.abs(kept_z)).max()))
        return z, rad, certified

    def threaded(self, speeds, k):
        """The same on two threads, the speeds dealt out as ``msds.campbell`` deals them."""
        blocks = _speed_blocks(speeds.size, 2)
        parts = _in_parallel(lambda b: self.roots(speeds[b], k), blocks, 2)
        lam, ok = np.empty((speeds.size, k), complex), np.empty(speeds.size, bool)
        for b, (lam_b, ok_b) in zip(blocks, parts):
            lam[b], ok[b] = lam_b, ok_b
        return lam, ok


def certify(z, rad, k, tol=SECULAR_TOL):
    """Whether the discs ``|w - z| <= rad`` (S, n), each known to hold an eigenvalue, prove the ``k`` kept ones (S,).

    They do when the discs are pairwise disjoint (then each holds exactly one of the ``n`` eigenvalues, so none is
    missed), the kept discs (the ``k`` lowest ``|Im z|``) have radii at most ``tol`` of their modulus, and every
    other disc lies wholly above the kept range in ``|Im|`` (so the kept set is the true one).
    """
    order = np.argsort(np.abs(z.imag), axis=1, kind="stable")
    kz, kr = np.take_along_axis(z, order[:, :k], 1), np.take_along_axis(rad, order[:, :k], 1)
    oz, orad = np.take_along_axis(z, order[:, k:], 1), np.take_along_axis(rad, order[:, k:], 1)
    top = (np.abs(kz.imag) + kr).max(1)
    above = np.all(np.abs(oz.imag) - orad > top[:, None], axis=1)
    gap = np.abs(z[:, :, None] - z[:, None, :]) - rad[:, :, None] - rad[:, None, :]
    np.einsum("sii->si", gap)[...] = np.inf
    return (gap > 0).all(axis=(1, 2)) & above & (kr <= tol * np.abs(kz)).all(1)


def kept(lam, k, min_frequency=1e-6):
    """The ``k`` lowest-frequency eigenvalues of every row (as ``msds.solvers.modes`` keeps them), (S, k)."""
    f = np.abs(lam.imag)
    key = np.where((f > min_frequency) & np.isfinite(f), f * (1 + 1e-9 * (lam.imag > 0)), np.inf)
    return np.take_along_axis(lam, np.argsort(key, axis=1, kind="stable")[:, :k], axis=1)


def continuation(sym, red, speeds, k, every=EVERY, lambda_tol=None, stats=None):
    """The ``k`` kept eigenvalues at every speed by continuation between dense anchors (see the module docstring).

    The followed modes of every interval form one flat batch of (interval, mode) pairs, marched together."""
    S = speeds.size
    anchors = np.unique(np.r_[np.arange(0, S, every), S - 1])
    lam_a = _eigenvalues(red, speeds[anchors])
    f_a = np.abs(lam_a.imag)
    ok_a = f_a > 1e-6
    f_k = np.sort(np.where(ok_a, f_a, np.inf), axis=1)[:, k - 1]
    a_i, b_i = anchors[:-1], anchors[1:]
    cut = np.maximum(f_k[:-1], f_k[1:]) + sym.gamma * (speeds[b_i] - speeds[a_i])
    iv, ev = np.nonzero(ok_a[:-1] & (f_a[:-1] < cut[:, None]))  # the pairs, grouped by interval
    slot = np.arange(iv.size) - np.searchsorted(iv, iv)  # a pair's place among its interval's modes
    a_p, b_p = a_i[iv], b_i[iv]
    rng = np.random.default_rng(20240417)
    x0 = np.broadcast_to(rng.standard_normal(sym.m) + 1j * rng.standard_normal(sym.m), (iv.size, sym.m))
    x, lam, res = sym.step(x0, lam_a[iv, ev], speeds[a_p])  # the anchors' eigenvectors: exact shift
    out = np.full((S, max(int(slot.max()) + 1, lam_a.shape[1])), np.nan + 0j)
    out[anchors, :lam_a.shape[1]] = lam_a
    x_prev = lam_prev = None
    failed = np.zeros(a_i.size, bool)
    for j in range(1, int((b_i - a_i).max()) + 1):
        act = np.nonzero(b_p - a_p >= j)[0]  # the pairs whose interval reaches this far
        w = speeds[a_p[act] + j]
        if x_prev is None:
            xp, lp = x[act], lam[act]
        else:  # linear extrapolation from the two speeds before (the sign of the previous vector aligned)
            sg = np.sign(np.real(np.sum(x_prev[act].conj() * x[act], axis=1)))
            xp = 2 * x[act] - sg[:, None] * x_prev[act]
            xp /= np.linalg.norm(xp, axis=1, keepdims=True)
            lp = 2 * lam[act] - lam_prev[act]
        l0 = sym.quotient(xp, w, lp)
        xn, ln, res = sym.step(xp, l0, w)
        moved = np.abs(ln - l0) > lambda_tol * np.abs(ln) if lambda_tol else np.zeros(ln.size, bool)
        for _ in range(4):
            again = (res > _RESIDUAL_TOL) | moved
            if not again.any():
                break
            xb, lb, rb = sym.step(xn[again], ln[again], w[again])
            moved = np.zeros(ln.size, bool)
            if lambda_tol:
                moved[again] = np.abs(lb - ln[again]) > lambda_tol * np.abs(lb)
            xn[again], ln[again], res[again] = xb, lb, rb
        x_prev, lam_prev = x.copy(), lam.copy()
        x[act], lam[act] = xn, ln
        inside = a_p[act] + j < b_p[act]
        out[(a_p[act] + j)[inside], slot[act][inside]] = ln[inside]
        for i in np.unique(iv[act][~inside]):  # arrival at the next anchor
            got = lam[iv == i]
            dist = np.abs(got[:, None] - lam_a[i + 1][None, :])
            hit = dist.argmin(axis=1)
            kept_b = np.argsort(np.where(ok_a[i + 1], f_a[i + 1], np.inf))[:k]
            failed[i] = not ((dist.min(axis=1) <= 1e-8 * np.abs(got)).all() and np.unique(hit).size == hit.size
                             and np.isin(kept_b, hit).all())
    if stats is not None:
        stats.update(followed=int(np.bincount(iv).max()), anchors=int(anchors.size),
                     failed_intervals=int(failed.sum()))
    return kept(out, k)


def continuation_threaded(sym, red, speeds, k, lambda_tol=None):
    """The same on two threads, each with its half of the speeds (the middle anchor solved by both)."""
    h = (speeds.size // (2 * EVERY)) * EVERY or speeds.size // 2
    first, second = _in_parallel(lambda part: continuation(sym, red, part, k, EVERY, lambda_tol),
                                 [speeds[:h + 1], speeds[h:]], 2)
    return np.concatenate([first[:-1], second])


def reduced_basis(sym, red, speeds, k, anchors, tol):
    """The ``k`` kept eigenvalues of the Galerkin projection on the modes below the cutoff at ``anchors``.

    Returns the basis size and two functions: the projected eigenvalues alone, and the same refined on the full
    problem (a Rayleigh quotient step from a fixed vector with the projected eigenvalue as shift, then a second
    from the vector it gives: what it takes to reach the dense path's backward error and accuracy)."""
    m = red.K.shape[0]
    lam_a = _eigenvalues(red, np.asarray(anchors))
    cut = 1.2 * np.abs(kept(lam_a, k).imag).max()
    vecs = []
    for w in anchors:
        ev, V = np.linalg.eig(_full_state(red, w))
        sel = (np.abs(ev.imag) < cut) & (np.abs(ev.imag) > 1e-6)
        vecs.append(V[:m, sel] / np.linalg.norm(V[:m, sel], axis=0))
    U, sv, _ = np.linalg.svd(np.concatenate(vecs, axis=1), full_matrices=False)
    V = U[:, sv > tol * sv[0]]
    r = V.shape[1]
    Kr, Cr, Gr = (V.conj().T @ X @ V for X in (red.K, red.C, red.G))
    x0 = np.random.default_rng(20240417).standard_normal(m) * (1 + 1j)

    def projected():
        Z = np.zeros((speeds.size, 2 * r, 2 * r), complex)
        Z[:, :r, r:] = np.eye(r)
        Z[:, r:, :r] = -Kr
        Z[:, r:, r:] = -(Cr[None] + speeds[:, None, None] * Gr[None])
        return kept(np.linalg.eigvals(Z), k)

    def refined():
        lam = projected().reshape(-1)
        w = np.repeat(speeds, k)
        x = np.broadcast_to(x0, (lam.size, m))
        for _ in range(2):
            x, lam, res = sym.step(x, lam, w)
        return lam.reshape(speeds.size, k), res

    return r, projected, refined


def reference(sym, speeds, k, dense):
    """The dense kept eigenvalues, each improved by two Rayleigh quotient steps from its dense eigenvector."""
    m = sym.m
    out = np.empty_like(dense)
    for i, w in enumerate(speeds):
        A = np.block([[np.zeros((m, m)), np.eye(m)], [-sym.K, -(sym.C + w * sym.G)]])
        ev, V = np.linalg.eig(A)
        t = np.argmin(np.abs(ev[None, :] - dense[i][:, None]), axis=1)
        x = (V[:m, t] / np.linalg.norm(V[:m, t], axis=0)).T
        lam, ww = ev[t], np.full(t.size, w)
        for _ in range(2):
            x, lam, _ = sym.step(x, lam, ww)
        out[i] = lam
    return out


def nearest(lam, ref):
    """``lam`` (S, n) reordered to match ``ref`` (S, k) row by row: each reference eigenvalue's nearest (S, k)."""
    at = np.argmin(np.abs(lam[:, None, :] - ref[:, :, None]), axis=2)
    return np.take_along_axis(lam, at, axis=1)


def errors(lam, ref):
    e = np.abs(lam - ref) / np.abs(ref)
    return {"max_relative_error": float(e.max()), "wrong": int(np.sum(e > WRONG))}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a smoke run (seconds): 2 repeats, 2 meshes")
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output JSON (default {DEFAULT_OUT})")
    a = ap.parse_args(argv)
    cfg = QUICK if a.quick else FULL
    start = time.perf_counter()
    taken = datetime.datetime.now(datetime.timezone.utc)
    info = machine()
    rotor = msds.assemble(msds.paper_model())
    speeds = np.linspace(*SPEEDS)
    k = N_MODES + EXTRA
    red = _reduce(rotor, rotor.K, 1e-10)
    sym = Symmetric(red)
    blocks = _speed_blocks(speeds.size, 2)
    log(f"campbell_methods: {'quick' if a.quick else 'full'} run, {cfg['repeats']} repeats, {info['cpu_model']}, "
        f"{info['cores']} cores, load average {info['load_average_start']}")

    # (b) accuracy first (untimed), with the statistics of the continuation
    dense = kept(_eigenvalues(red, speeds), k)
    ref = reference(sym, speeds, k, dense)
    stats = {}
    sym.solves = 0
    cont = continuation(sym, red, speeds, k, stats=stats)
    stats["solves"] = sym.solves
    sym.solves = 0
    cont_tight = continuation(sym, red, speeds, k, lambda_tol=LAMBDA_TOL)
    stats["solves_tight"] = sym.solves
    threaded = continuation_threaded(sym, red, speeds, k)
    # the same numbers to rounding (the halves' batches differ in size, so their products may round differently)
    assert np.allclose(threaded, cont, rtol=1e-9, atol=0), "the threaded prototype computes the same numbers"
    sec = Secular(sym)
    sec_stats = {}
    lam_s, cert = sec.roots(speeds, k, stats=sec_stats)
    lam_s2, cert2 = sec.threaded(speeds, k)
    assert cert.all() and cert2.all(), "the secular prototype certifies every speed of the preset"
    assert np.allclose(lam_s2, lam_s, rtol=1e-9, atol=0), "the threaded secular prototype computes the same"
    Z2 = _state_matrices(red, speeds)  # _eigenvalues' own matrices, formed beforehand (one chunk: the same numbers)
    Z1 = Z2.astype(np.complex64)
    assert np.array_equal(np.linalg.eigvals(Z2), _eigenvalues(red, speeds)), "the stack is _eigenvalues' own matrices"
    single = nearest(np.linalg.eigvals(Z1).astype(complex), ref)  # each kept eigenvalue's single-precision one
    accuracy = {"dense": errors(dense, ref), "continuation": errors(cont, ref),
                "continuation_tight": errors(cont_tight, ref), "secular": errors(lam_s, ref),
                "single": errors(single, ref)}
    bases = []
    for anchors, tol in cfg["bases"]:
        r, projected, refined = reduced_basis(sym, red, speeds, k, anchors, tol)
        lam_r, res_r = refined()
        bases.append({"anchors": list(anchors), "tol": tol, "size": r, "projected": errors(projected(), ref),
                      "refined": errors(lam_r, ref), "refined_largest_residual": float(res_r.max()),
                      "runs": (projected, refined)})
    # (c) the units: one dense eigenvalue solve per speed, one batched LU solve
    m = red.K.shape[0]
    Q = np.random.default_rng(1).standard_normal((stats["solves"] // speeds.size * speeds.size, m, m)) * (1 + 1j)
    rhs = np.ones(Q.shape[:2] + (1,), complex)
    # Many small operations, as around the continuation's solves: 40 Rayleigh quotients of one speed's followed
    # modes (stats["followed"] vectors of m entries each).
    xs = np.random.default_rng(2).standard_normal((stats["followed"], m)) * (1 + 1j)
    ws, near = np.full(stats["followed"], 700.0), np.zeros(stats["followed"], complex)

    def small_ops():
        for _ in range(40):
            sym.quotient(xs, ws, near)

    # (a) the timings, interleaved
    runs = {
        "campbell": lambda: msds.campbell(rotor, speeds, n_modes=N_MODES, extra_modes=EXTRA, workers=2),
        "campbell_serial": lambda: msds.campbell(rotor, speeds, n_modes=N_MODES, extra_modes=EXTRA, workers=1),
        "modes_serial": lambda: _solve(rotor, speeds, k, workers=1),
        "dense_eigenvalues": lambda: _eigenvalues(red, speeds),
        "dense_eigenvalues_threaded": lambda: _in_parallel(lambda b: _eigenvalues(red, speeds[b]), blocks, 2),
        "stack_eigenvalues": lambda: np.linalg.eigvals(Z2),
        "stack_eigenvalues_single": lambda: np.linalg.eigvals(Z1),
        "continuation": lambda: continuation(sym, red, speeds, k),
        "continuation_threaded": lambda: continuation_threaded(sym, red, speeds, k),
        "continuation_tight": lambda: continuation(sym, red, speeds, k, lambda_tol=LAMBDA_TOL),
        "secular": lambda: sec.roots(speeds, k),
        "secular_threaded": lambda: sec.threaded(speeds, k),
        "secular_undamped": lambda: sec.undamped(speeds),
        "secular_undamped_threaded": lambda: _in_parallel(lambda b: sec.undamped(speeds[b]), blocks, 2),
        "lu_solves": lambda: np.linalg.solve(Q, rhs),
        "lu_solves_twice": lambda: (np.linalg.solve(Q, rhs), np.linalg.solve(Q, rhs)),
        "lu_solves_two_threads": lambda: _in_parallel(lambda _: np.linalg.solve(Q, rhs), [0, 1], 2),
        "small_ops_twice": lambda: (small_ops(), small_ops()),
        "small_ops_two_threads": lambda: _in_parallel(lambda _: small_ops(), [0, 1], 2),
    }
    for b in bases:
        b["timing"] = f"reduced_basis_{b['size']}_{len(b['anchors'])}"
        runs[b["timing"]], runs[b["timing"] + "_refined"] = b.pop("runs")
    for f in runs.values():  # warm up
        f()
    times = {name: [] for name in runs}
    for _ in range(cfg["repeats"]):
        for name, f in runs.items():
            times[name].append(timed(f)[0] * 1e3)
    timings = {name: {"times_ms": t, "median_ms": float(np.median(t))} for name, t in times.items()}
    lu = timings.pop("lu_solves")
    twice, two_threads = timings.pop("lu_solves_twice"), timings.pop("lu_solves_two_threads")
    small_twice, small_threads = timings.pop("small_ops_twice"), timings.pop("small_ops_two_threads")
    units = {"dense_eigenvalues_per_speed_ms": timings["dense_eigenvalues"]["median_ms"] / speeds.size,
             "lu_solve_us": 1e3 * lu["median_ms"] / Q.shape[0], "lu_batch": int(Q.shape[0]),
             "state_size": int(2 * m), "complex_size": int(m),
             # the same batch of LU solves twice, on two threads against one after the other (1: no gain)
             "lu_two_threads_ratio": two_threads["median_ms"] / twice["median_ms"],
             # 40 small Rayleigh quotients twice, likewise: the interpreter's share, which threads do not split
             "small_ops_two_threads_ratio": small_threads["median_ms"] / small_twice["median_ms"],
             "dense_two_threads_ratio": (timings["dense_eigenvalues_threaded"]["median_ms"]
                                         / timings["dense_eigenvalues"]["median_ms"])}
    for name, t in timings.items():
        log(f"  {name:32s} median {t['median_ms']:7.2f} ms")

    # (d) the mesh
    mesh = {"subdivisions": list(cfg["subdivisions"]), "n_dof": [], "campbell_ms": [], "eigenvalues_ms": []}
    for n in cfg["subdivisions"]:
        rot_n = msds.assemble(msds.paper_model().subdivided(n))
        red_n = _reduce(rot_n, rot_n.K, 1e-10)
        tc, te = [], []
        for _ in range(cfg["mesh_repeats"]):
            tc.append(timed(lambda: msds.campbell(rot_n, speeds, n_modes=N_MODES, extra_modes=EXTRA))[0] * 1e3)
            te.append(timed(lambda: _eigenvalues(red_n, speeds))[0] * 1e3)
        mesh["n_dof"].append(int(rot_n.n_dof))
        mesh["campbell_ms"].append(float(np.median(tc)))
        mesh["eigenvalues_ms"].append(float(np.median(te)))
        log(f"  mesh x{n}: {rot_n.n_dof} DOFs, campbell {np.median(tc):.1f} ms, eigenvalues {np.median(te):.1f} ms")
    mesh["exponent_campbell"] = slope(mesh["n_dof"], mesh["campbell_ms"])
    mesh["exponent_eigenvalues"] = slope(mesh["n_dof"], mesh["eigenvalues_ms"])

    info["load_average_end"] = [round(x, 2) for x in os.getloadavg()]
    out = {"schema": SCHEMA, "quick": bool(a.quick),
           "command": ("OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/campbell_methods.py"
                       + (" --quick" if a.quick else "")),
           "taken_utc": taken.strftime("%Y-%m-%dT%H:%M:%SZ"), "machine": info, "repeats": cfg["repeats"],
           "speeds": {"start": SPEEDS[0], "stop": SPEEDS[1], "n": SPEEDS[2]}, "n_modes": N_MODES,
           "extra_modes": EXTRA, "n_dof": int(rotor.n_dof), "target_ms": 20.0,
           "continuation": {"every": EVERY, "lambda_tol": LAMBDA_TOL, "residual_tol": _RESIDUAL_TOL,
                            "gamma": float(sym.gamma), **stats},
           "secular": {"tol": SECULAR_TOL, "loose": SECULAR_LOOSE, **sec_stats},
           "wrong_above": WRONG, "accuracy": accuracy, "reduced_basis": bases, "units": units, "timings": timings,
           "mesh": mesh, "duration_s": round(time.perf_counter() - start, 1)}
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(out, indent=1) + "\n")
    log(f"wrote {a.out} in {out['duration_s']:.0f} s")
    return out


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
