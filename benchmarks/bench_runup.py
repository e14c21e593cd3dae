"""Benchmark: the interval run-up of Fig. 5-7 (125 run-ups of the calibrated preset, 0-1500 rad/s).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_runup.py [--repeats 3] [--degree 0.9]

Prints, from one run (this machine is noisy: read medians and ratios, not single times):

* the median time of the 125 + 1 run-ups at the Chebyshev points (the default solver: exponential
  integrator, ``N_MODES`` Ritz modes), and the classical-RK4 reference solver on the same basis;
* their accuracy against a converged reference (every mode of the model, a 10x smaller step):
  lambda of the peak amplitude, the peak, and the largest envelope error relative to the peak;
* the arithmetic of a step (multiply-adds per sample) and the rate achieved;
* 125 two-frequency steady states at 580 rad/s.
"""

import argparse
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from msds.solvers.harmonic import harmonic_response  # noqa: E402
from msds.solvers.runup import envelope, reduce, runup  # noqa: E402
from msds.uncertainty import RotorProblem, collocation_points, interval_analysis  # noqa: E402


def lambda_of(peaks):
    """lambda of the peak amplitude from the 125 collocation values and the nominal (last)."""
    return interval_analysis(lambda x: peaks if len(x) == len(peaks) else peaks[:-1], 3).lambda_peak


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--degree", type=float, default=0.9)
    ns = ap.parse_args()
    prob = RotorProblem(response="runup", target="peak", degree=ns.degree)
    X = np.vstack([collocation_points(3, 5), np.zeros((1, 3))])
    f = prob.factors(X)
    red = prob.reduced()
    rotor, ub = red.rotor, prob.unbalances(red.rotor)
    kw = dict(speed_end=1500.0, alpha=500.0, factors=f, disc="disc1")
    times = []
    for _ in range(ns.repeats):
        t0 = time.perf_counter()
        res = runup(rotor, ub, reduced=red, **kw)
        times.append(time.perf_counter() - t0)
    t_etd = float(np.median(times))
    r = red.basis.shape[1]
    steps = res.t.size - 1
    print(f"interval run-up, {len(X)} samples, 0-1500 rad/s at 500 rad/s^2, degree {ns.degree:.0%}: median "
          f"{t_etd:.2f} s of {ns.repeats} (exponential RK4, {r} modes, {steps} steps of {res.dt:.3g} s)")
    # Arithmetic: per step 2 products with the (2r x 2r) exponentials, 7 with (r x 2r) phi blocks, and 4 explicit
    # evaluations of (r x r) gyroscopic and the sleeves' low-rank terms, per sample.
    nu = sum(np.linalg.matrix_rank(k) for k in red.K_sleeves)
    macs = 2 * (2 * r) ** 2 + 7 * r * 2 * r + 4 * (r * r + 2 * r * nu) + 2 * r
    rate = macs * steps * len(X) / t_etd
    print(f"  arithmetic: {macs:,} multiply-adds per sample and step, {macs * steps / 3.0:.3g} per sample per "
          f"simulated second; achieved {rate / 1e9:.2f} G multiply-adds/s")
    t0 = time.perf_counter()
    rk = runup(rotor, ub, reduced=red, method="rk4", **kw)
    t_rk4 = time.perf_counter() - t0
    print(f"reference solver (classical RK4, same basis, its stable step {rk.dt:.3g} s, {rk.t.size - 1} steps): "
          f"{t_rk4:.2f} s, {t_rk4 / t_etd:.1f}x the default")
    # Converged reference: every mode of the model and a 10x smaller step.
    full = reduce(rotor, max_frequency=np.inf)
    t0 = time.perf_counter()
    ref = runup(rotor, ub, reduced=full, dt=res.dt / 10, max_steps=10**7, **kw)
    t_ref = time.perf_counter() - t0
    lam, lam_rk, lam_ref = (lambda_of(x.peak_amplitude) for x in (res, rk, ref))
    e, e0 = envelope(res).amplitude, envelope(ref).amplitude
    print(f"converged reference ({full.basis.shape[1]} modes, dt/10; {t_ref:.0f} s): lambda {lam_ref:.4%}")
    for name, x, lm in (("default", res, lam), ("RK4", rk, lam_rk)):
        pk = x.peak_amplitude[-1] / ref.peak_amplitude[-1] - 1
        print(f"  {name:8s}: lambda {lm:.4%} ({lm - lam_ref:+.2e}), nominal peak {pk:+.2e}, peak speed "
              f"{x.peak_speed[-1]:.2f} vs {ref.peak_speed[-1]:.2f} rad/s")
    print(f"  default: largest envelope error over the 126 samples {np.abs(e - e0).max() / e0.max():.2e} of the peak")
    st = []
    for _ in range(max(ns.repeats, 5)):
        t0 = time.perf_counter()
        harmonic_response(rotor, [580.0], ub, f[:125])
        st.append(time.perf_counter() - t0)
    print(f"steady state, 125 samples at 580 rad/s (two frequencies): median {1e3 * float(np.median(st)):.2f} ms")


if __name__ == "__main__":
    main()
