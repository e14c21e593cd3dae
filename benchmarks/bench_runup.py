"""Benchmark: the interval run-up of Fig. 5-7 (125 run-ups of the calibrated preset, 0-1500 rad/s).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_runup.py [--repeats 3] [--degree 0.9]

Prints, from one run (this machine is noisy: read medians and ratios, not single times):

* the median time of the 125 + 1 run-ups at the Chebyshev points (the uniform-step exponential
  integrator, ``method="etd"``, ``N_MODES`` Ritz modes), and the classical-RK4 reference solver on the same basis;
* the banded integrator (``method="etd-bands"``, the default; double and single precision), timed in the same
  loop as the uniform one (alternating, medians, the load average), its step count and speed ratio;
* their accuracy against a converged reference (every mode of the model, a 10x smaller step):
  lambda of the peak amplitude, the peak, and the largest envelope error relative to the peak (on each
  solver's own grid, and with the reference interpolated onto that grid, which leaves out the windows'
  sampling); and against RK4 on the same basis (the time-step error alone);
* the converged configuration of the benchmarks page (``benchmarks/basis_static.py``): 24 modes plus the sleeves'
  static correction vectors (the default's 36 vectors), the banded march, double and single, in the same loop;
  and single on both of the machine's cores: the same problem (``RotorProblem``) split over a pool of
  ``--workers`` processes by the interval method's executor (``msds.uncertainty.evaluate``; each process
  computes the basis and the step of the whole problem, so its samples are the in-process ones), with the
  largest difference from the in-process peaks; and single with ``--few-steps`` steps per period (default 7, the
  fewest of the benchmarks page's sweep that is converged by the criterion below; its step error is of about second
  order in the samples whose sleeves deviate, fourth in the nominal one, so the margin shrinks fast below it);
* the arithmetic of a step (multiply-adds per sample), the rate achieved, and the rate of one GEMM of
  the step's shape measured in the same run (the limit of this formulation on this machine);
* 125 two-frequency steady states at 580 rad/s.
"""

import argparse
import dataclasses
import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from msds.solvers.harmonic import harmonic_response  # noqa: E402
from msds.solvers.runup import ETD_BANDS, RunUp, envelope, reduce, runup, speed_bands  # noqa: E402
from msds.uncertainty import RotorProblem, evaluate, interval_from_values, interval_points  # noqa: E402


def lambda_of(peaks):
    """lambda of the peak amplitude from the 125 collocation values and the nominal (last)."""
    return interval_from_values(peaks, 3).lambda_peak


def on_grid(t_ref, x_ref, t):
    """``x_ref`` (n, n_t) sampled at uniform ``t_ref``, at the times ``t``: 4-point Lagrange (error ~ (h w)^4)."""
    h = t_ref[1] - t_ref[0]
    i = np.clip(np.floor(t / h).astype(np.int64) - 1, 0, t_ref.size - 4)
    s = t / h - i
    w = [-(s - 1) * (s - 2) * (s - 3) / 6, s * (s - 2) * (s - 3) / 2,
         -s * (s - 1) * (s - 3) / 2, s * (s - 1) * (s - 2) / 6]
    return sum(wk * x_ref[:, i + k] for k, wk in enumerate(w))


#: The converged reference's march: uniform steps, a tenth of the compared run's step, every mode of the model.
REFERENCE_METHOD = "etd"


def output_disc(prob, rotor):
    """The disc whose response is read: the problem's, else the model's first (as ``runup`` chooses)."""
    return prob.disc or rotor.disc_names[0]


def interval_runup(degree, **problem):
    """The interval run-up of Fig. 5-7 that these benchmarks share: the problem (``RotorProblem`` with ``problem``'s
    settings), the factors of its Chebyshev samples (125 + 1 for three variables), its nominal rotor and
    unbalances, and the run-up's keywords (0-1500 rad/s at 500 rad/s^2, the output disc, the factors)."""
    prob = RotorProblem(response="runup", target="peak", degree=degree, **problem)
    f = prob.factors(interval_points(prob.r))
    rotor = prob.rotor()
    kw = dict(speed_end=1500.0, alpha=500.0, factors=f, disc=output_disc(prob, rotor))
    return prob, f, rotor, prob.unbalances(rotor), kw


def converged_reference(rotor, ub, dt, kw):
    """The run-ups on every mode of the model with a tenth of the step ``dt``: ``(basis, run-ups, seconds)``."""
    full = reduce(rotor, max_frequency=np.inf)
    t0 = time.perf_counter()
    ref = runup(rotor, ub, reduced=full, method=REFERENCE_METHOD, dt=dt / 10, max_steps=10**7, **kw)
    return full, ref, time.perf_counter() - t0


def reference_on_grid(x, ref):
    """The reference run-ups ``ref`` (uniform steps) interpolated onto the grid of ``x``, as a RunUp."""
    return RunUp(x.t, x.speed, on_grid(ref.t, ref.x, x.t), on_grid(ref.t, ref.y, x.t), x.dt, ref.n_modes, x.disc,
                 phase=x.phase)


def envelope_error(x, ref):
    """Largest envelope error of the run-ups ``x`` relative to the reference's peak, with the reference ``ref``
    (uniform steps) interpolated onto ``x``'s grid: the same windows, so only the solvers differ."""
    er = envelope(reference_on_grid(x, ref)).amplitude
    return float(np.abs(envelope(x).amplitude - er).max() / er.max())


def gemm_rate(B, r, dtype, repeats=2000):
    """Multiply-adds per second of one (B x 2r) @ (2r x 2r) product, the step's largest, median of 5."""
    a, b = np.ones((B, 2 * r), dtype), np.ones((2 * r, 2 * r), dtype)
    ts = []
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(repeats):
            a @ b
        ts.append((time.perf_counter() - t0) / repeats)
    return B * (2 * r) ** 2 / float(np.median(ts))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--degree", type=float, default=0.9)
    ap.add_argument("--few-steps", type=int, default=7, help="steps per period of the converged run with fewer steps")
    ap.add_argument("--workers", type=int, default=2, help="processes of the pooled run (default 2, the cores here)")
    ns = ap.parse_args()
    prob, f, rotor, ub, kw = interval_runup(ns.degree)
    red = prob.reduced()
    X = interval_points(prob.r)
    # The converged configuration: the same size of basis, 24 modes and the sleeves' static vectors.
    prob_c = interval_runup(ns.degree, n_modes=24, static=("sleeves",))[0]
    red_c = prob_c.reduced()
    prob_p = dataclasses.replace(prob_c, precision="single")  # the pooled run: peaks, in single
    # fork: the workers start with this process's imports (a spawned one would import msds in the timed call)
    pool = ProcessPoolExecutor(ns.workers, mp_context=multiprocessing.get_context("fork"))
    evaluate(prob_p, X[:2 * ns.workers], pool)  # starts the workers
    times, fast_times, conv_times = [], {"double": [], "single": []}, {"double": [], "single": [], "pool": [], "few": []}
    for _ in range(ns.repeats):  # the uniform and the banded march alternate, so they see the same load
        t0 = time.perf_counter()
        res = runup(rotor, ub, reduced=red, method="etd", **kw)
        times.append(time.perf_counter() - t0)
        fast, conv = {}, {}
        for prec in fast_times:
            t0 = time.perf_counter()
            fast[prec] = runup(rotor, ub, reduced=red, method="etd-bands", precision=prec, **kw)
            fast_times[prec].append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            conv[prec] = runup(rotor, ub, reduced=red_c, method="etd-bands", precision=prec, **kw)
            conv_times[prec].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        conv["few"] = runup(rotor, ub, reduced=red_c, method="etd-bands", precision="single",
                            steps_per_period=ns.few_steps, **kw)
        conv_times["few"].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        pooled = evaluate(prob_p, X, pool)
        conv_times["pool"].append(time.perf_counter() - t0)
    pool.shutdown()
    load = os.getloadavg()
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
    g64, g32 = gemm_rate(len(X), r, np.float64), gemm_rate(len(X), r, np.float32)
    print(f"  arithmetic: {macs:,} multiply-adds per sample and step, {macs * steps / 3.0:.3g} per sample per "
          f"simulated second; achieved {rate / 1e9:.2f} G multiply-adds/s ({rate / g64:.0%} of one "
          f"{len(X)}x{2 * r} @ {2 * r}x{2 * r} GEMM here, {g64 / 1e9:.1f} G/s; float32 {g32 / 1e9:.1f} G/s)")
    # The fast path: the same stages plus the output disc's displacement, velocity and acceleration per step.
    fsteps = sum(b["n"] for b in speed_bands(red, speed_start=0.0, alpha=500.0, t_end=3.0, factors=f)[1])
    fmacs = macs + 2 * r * 2 * 2 + 2 * r * 2 + r * 2
    print(f"fast path (method='etd-bands', {fsteps} steps in {ETD_BANDS} speed bands, {fsteps / steps:.2f}x the "
          f"uniform march's; {fmacs * fsteps / 3.0:.3g} multiply-adds per sample per simulated second), load average "
          f"{load[0]:.2f}:")
    for prec, ts in fast_times.items():
        tf = float(np.median(ts))
        g = g64 if prec == "double" else g32
        frate = fmacs * fsteps * len(X) / tf
        print(f"  {prec}: median {tf:.2f} s of {ns.repeats} ({', '.join(f'{x:.2f}' for x in ts)}), "
              f"{tf / t_etd:.3f}x the uniform march's time (uniform {', '.join(f'{x:.2f}' for x in times)}); "
              f"{frate / 1e9:.2f} G multiply-adds/s, {frate / g:.0%} of the GEMM rate")
    print(f"converged configuration (24 modes + the sleeves' static vectors, {red_c.basis.shape[1]} vectors; "
          f"etd-bands, {conv['double'].steps} steps):")
    for prec, ts in conv_times.items():
        name = {"pool": f"single on {ns.workers} processes",
                "few": f"single, {ns.few_steps} steps per period ({conv['few'].steps} steps)"}.get(prec, prec)
        print(f"  {name}: median {float(np.median(ts)):.2f} s of {ns.repeats} ({', '.join(f'{x:.2f}' for x in ts)})")
    diff = np.abs(pooled / conv["single"].peak_amplitude - 1).max()
    print(f"  pooled peaks against the in-process single run's: largest relative difference {diff:.1e}; "
          f"{np.median(conv_times['single']) / np.median(conv_times['pool']):.2f}x the in-process speed "
          f"(of the ideal {ns.workers}x)")
    t0 = time.perf_counter()
    rk = runup(rotor, ub, reduced=red, method="rk4", **kw)
    t_rk4 = time.perf_counter() - t0
    print(f"reference solver (classical RK4, same basis, its stable step {rk.dt:.3g} s, {rk.t.size - 1} steps): "
          f"{t_rk4:.2f} s, {t_rk4 / t_etd:.1f}x the uniform march")
    # Converged reference: every mode of the model and a 10x smaller step.
    full, ref, t_ref = converged_reference(rotor, ub, res.dt, kw)
    lam_ref, lam_rk = lambda_of(ref.peak_amplitude), lambda_of(rk.peak_amplitude)
    e0 = envelope(ref).amplitude
    print(f"converged reference ({full.basis.shape[1]} modes, dt/10; {t_ref:.0f} s): lambda {lam_ref:.4%}")
    for name, x in (("uniform", res), ("RK4", rk), ("bands", fast["double"]), ("bands32", fast["single"]),
                    ("conv", conv["double"]), ("conv32", conv["single"]),
                    (f"conv32/{ns.few_steps}", conv["few"])):
        lm = lambda_of(x.peak_amplitude)
        pk = x.peak_amplitude[-1] / ref.peak_amplitude[-1] - 1
        pks = np.abs(x.peak_amplitude / ref.peak_amplitude - 1).max()
        e = envelope(x).amplitude
        n = min(e.shape[-1], e0.shape[-1])
        own = np.abs(e[:, :n] - e0[:, :n]).max() / e0.max()
        # The reference on this solver's grid: the same windows, so only the solvers differ.
        on = reference_on_grid(x, ref)
        er = envelope(on).amplitude
        common = np.abs(e - er).max() / er.max()
        trace = np.abs(x.radius - on.radius).max() / er.max()
        basis_note = "vs RK4 on its basis" if not name.startswith("conv") else f"vs RK4 on the {r}-mode basis"
        print(f"  {name:8s}: lambda {lm:.4%} ({lm - lam_ref:+.2e}; {lm - lam_rk:+.2e} {basis_note}), nominal "
              f"peak {pk:+.2e}, largest peak error {pks:.2e}, peak speed {x.peak_speed[-1]:.2f} vs "
              f"{ref.peak_speed[-1]:.2f} rad/s;")
        print(f"            largest envelope error over the 126 samples {own:.2e} of the peak (own grid), {common:.2e} "
              f"(reference on the same grid); trace {trace:.2e}")
    # The time-step error alone: the fast path against RK4 (its stable step, 3.5x the uniform march's steps) on one basis.
    for name, x in (("uniform", res), ("bands", fast["double"])):
        rr = reference_on_grid(x, rk).radius
        print(f"  {name} vs RK4 on the same basis: trace {np.abs(x.radius - rr).max() / rr.max():.2e} of the peak, "
              f"largest peak error {np.abs(x.peak_amplitude / rk.peak_amplitude - 1).max():.2e}")
    st = []
    for _ in range(max(ns.repeats, 5)):
        t0 = time.perf_counter()
        harmonic_response(rotor, [580.0], ub, f[:125])
        st.append(time.perf_counter() - t0)
    print(f"steady state, 125 samples at 580 rad/s (two frequencies): median {1e3 * float(np.median(st)):.2f} ms")


if __name__ == "__main__":
    main()
