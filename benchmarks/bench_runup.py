"""Benchmark: 125 run-ups (paper preset, each sample its own sleeve stiffness) and 125 steady states.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_runup.py [--repeats 3] [--baseline-samples 2]

Prints medians of ``--repeats`` runs, the ratio to a straightforward baseline measured in the same
run (scipy.integrate.solve_ivp on the full model, one sample at a time; its time for 125 samples
is extrapolated from ``--baseline-samples``), and the accuracy against a converged reference
(all modes, a 10x smaller step) for one sample.
"""

import argparse
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from msds.fe import assemble  # noqa: E402
from msds.presets.paper_rotor import paper_model  # noqa: E402
from msds.solvers.harmonic import harmonic_response, unbalance_set  # noqa: E402
from msds.solvers.runup import envelope, runup  # noqa: E402


def samples(n=125, seed=0):
    """Chebyshev-like spread of sleeve factors: 5 x 5 x 5 over [0.4, 1.6]."""
    x = np.cos((2 * np.arange(1, 6) - 1) * np.pi / 10)
    g = np.stack(np.meshgrid(x, x, x, indexing="ij"), -1).reshape(-1, 3)
    return 1.0 + 0.6 * g[:n]


def baseline_one(rotor, ub, f, speed_end=1500.0, alpha=500.0):
    """Full model, first-order form, solve_ivp (RK45, rtol 1e-6): the straightforward way."""
    n = rotor.n_dof
    K = rotor.stiffness(f)
    Minv = np.linalg.inv(rotor.M)
    G = rotor.gyroscopic(1.0)
    a = np.zeros(n, complex)
    b = np.zeros(n, complex)
    rat = []
    for u in ub:
        s = rotor.dofs.shaft_names.index(next(d.shaft for d in rotor.model.discs if d.name == u.disc))
        ix, iy = rotor.disc_dofs[rotor.disc_index(u.disc)]
        vx = np.zeros(n, complex)
        vy = np.zeros(n, complex)
        vx[ix] = vy[iy] = u.moment
        rat.append((rotor.speed_ratios[s], vx, vy))

    def rhs(t, z):
        q, qd = z[:n], z[n:]
        w = alpha * t
        F = np.zeros(n)
        for rs, vx, vy in rat:
            e = np.exp(1j * rs * 0.5 * alpha * t * t) * ((rs * w) ** 2 - 1j * rs * alpha)
            F += np.real(vx * e) + np.imag(vy * e)
        return np.concatenate([qd, Minv @ (F - rotor.C @ qd - w * (G @ qd) - K @ q)])

    return solve_ivp(rhs, (0, speed_end / alpha), np.zeros(2 * n), method="RK45", rtol=1e-6, atol=1e-12,
                     max_step=1e-4)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--baseline-samples", type=int, default=1)
    ns = ap.parse_args()
    rotor = assemble(paper_model())
    ub = unbalance_set(rotor, ("disc2", "disc3"), 2e-5)
    f = samples()
    times = []
    for _ in range(ns.repeats):
        t0 = time.perf_counter()
        res = runup(rotor, ub, speed_end=1500.0, alpha=500.0, factors=f)
        times.append(time.perf_counter() - t0)
    t_fast = float(np.median(times))
    print(f"run-up, 125 samples, 0-1500 rad/s at 500 rad/s^2: median {t_fast:.2f} s of {ns.repeats} "
          f"(dt = {res.dt:.3g} s, {res.t.size - 1} steps, {res.n_modes} Ritz vectors)")
    # accuracy for sample 0 against a converged reference: all modes, a much smaller step
    ref = runup(rotor, ub, speed_end=1500.0, alpha=500.0, factors=f[:1], cutoff=np.inf, dt=1.0e-5)
    c, a = envelope(res, speed_ratio=1.2)
    c0, a0 = envelope(ref, speed_ratio=1.2)
    print(f"  accuracy (sample 0): peak amplitude error {a[0].max() / a0[0].max() - 1:+.2e}, largest envelope "
          f"error {np.abs(a[0] - a0[0]).max() / a0[0].max():.2e} of the peak, peak speed {c[np.argmax(a[0])]:.1f} "
          f"vs {c0[np.argmax(a0[0])]:.1f} rad/s")
    bt = []
    for i in range(ns.baseline_samples):
        t0 = time.perf_counter()
        sol = baseline_one(rotor, ub, f[i])
        bt.append(time.perf_counter() - t0)
    per = float(np.median(bt))
    print(f"baseline solve_ivp (full model, RK45 rtol 1e-6): {per:.1f} s per sample, x125 = {125 * per:.0f} s "
          f"(extrapolated from {ns.baseline_samples}); speed-up {125 * per / t_fast:.0f}x")
    # steady state
    st = []
    for _ in range(max(ns.repeats, 5)):
        t0 = time.perf_counter()
        harmonic_response(rotor, [580.0], ub, f)
        st.append(time.perf_counter() - t0)
    ts = float(np.median(st))
    print(f"steady state, 125 samples at 580 rad/s (two frequencies): median {1e3 * ts:.2f} ms")


if __name__ == "__main__":
    main()
