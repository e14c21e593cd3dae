"""Convergence of the run-up's time marches in their step: the interval run-up of Fig. 5-7 (126 samples).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/march_convergence.py [--out book/data/march_convergence.json]

For each march (``"etd"``, uniform steps; ``"etd-bands"``, steps that follow the speed) and each number of steps
per period of the largest excitation frequency, on the calibrated preset's interval run-up at a 90 % uncertain
degree (the three fits, Chebyshev order 4: 125 + 1 run-ups, 0-1500 rad/s at 500 rad/s^2, ``N_MODES`` Ritz modes):

* lambda of the peak amplitude and its error against a reference on the same basis with a tenth of the uniform
  march's step (so only the time step differs; the basis truncation is the benchmarks page's subject);
* the largest envelope error over the samples, relative to the reference's peak, with the reference
  interpolated onto the march's own grid (the same windows, so only the marches differ);
* the largest relative error of the 126 peak amplitudes, the step count and one wall time (informational);
* the step count of both marches on a wide factor box (the stiffness itself uncertain), where stability sets it.

Writes the table as JSON (with the machine, the date and the load) and prints it.  The numbers are a
convergence study, not a timing: the times come from single runs.
"""

import argparse
import datetime
import json
import os
import platform
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_runup import envelope_error, interval_runup, lambda_of  # noqa: E402

from msds.solvers.runup import ETD_BANDS_STEPS_PER_PERIOD, ETD_STEPS_PER_PERIOD, N_MODES, runup  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
CASES = [("etd", s) for s in (8, 12, 16, 24)] + [("etd-bands", s) for s in (5, 7, 10, 14, 20)]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--degree", type=float, default=0.9)
    ap.add_argument("--out", default=str(ROOT / "book" / "data" / "march_convergence.json"))
    ns = ap.parse_args(argv)
    prob, f, rotor, ub, kw = interval_runup(ns.degree)
    red = prob.reduced()
    kw["reduced"] = red
    load0 = os.getloadavg()[0]
    default = runup(rotor, ub, method="etd", **kw)  # the uniform march: its step sets the reference's
    t0 = time.perf_counter()
    ref = runup(rotor, ub, method="etd", dt=default.dt / 10, max_steps=10**7, **kw)
    t_ref = time.perf_counter() - t0
    lam_ref = lambda_of(ref.peak_amplitude)
    print(f"reference: {ref.steps} steps of {ref.dt:.3g} s (a tenth of the default's), {N_MODES} modes, "
          f"{t_ref:.0f} s: lambda {lam_ref:.5%}")
    rows = []
    for method, spp in CASES:
        t0 = time.perf_counter()
        x = runup(rotor, ub, method=method, steps_per_period=spp, **kw)
        wall = time.perf_counter() - t0
        lam = lambda_of(x.peak_amplitude)
        env_err = envelope_error(x, ref)
        peak_err = float(np.abs(x.peak_amplitude / ref.peak_amplitude - 1).max())
        default_spp = ETD_STEPS_PER_PERIOD if method == "etd" else ETD_BANDS_STEPS_PER_PERIOD
        rows.append({"method": method, "steps_per_period": spp, "default": spp == default_spp, "steps": int(x.steps),
                     "lambda": float(lam), "lambda_error": float(lam - lam_ref), "envelope_error": env_err,
                     "peak_error": peak_err, "seconds": wall})
        print(f"{method:9s} {spp:3d} steps/period{' (default)' if spp == default_spp else '          '}: "
              f"{x.steps:6d} steps, lambda {lam:.5%} ({lam - lam_ref:+.1e}), envelope {env_err:.1e}, "
              f"peaks {peak_err:.1e}, {wall:.2f} s")
    # A wide factor box: the stiffness itself uncertain (variables="stiffness", factors far from 1), where the
    # stable step, not the steps per period, sets each march's step count.
    wide, fw, rotor_w, ub_w, kw_w = interval_runup(ns.degree, variables="stiffness")
    red_w = wide.reduced()
    wide_rows = []
    for method in ("etd", "etd-bands"):
        t0 = time.perf_counter()
        x = runup(rotor_w, ub_w, reduced=red_w, method=method, **kw_w)
        wide_rows.append({"method": method, "steps": int(x.steps), "seconds": time.perf_counter() - t0})
        print(f"wide box (stiffness factors {fw.min():.2f}-{fw.max():.2f}), {method}: {x.steps} steps, "
              f"{wide_rows[-1]['seconds']:.1f} s")
    out = {"schema": 1, "taken": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
           "machine": f"{platform.machine()}, {os.cpu_count()} cores, {platform.python_version()}",
           "load": [load0, os.getloadavg()[0]], "degree": ns.degree, "samples": int(f.shape[0]),
           "n_modes": int(red.basis.shape[1]),
           "reference": {"steps": int(ref.steps), "dt": float(ref.dt), "lambda": float(lam_ref), "seconds": t_ref},
           "rows": rows, "wide_box": {"variables": "stiffness", "factor_range": [float(fw.min()), float(fw.max())],
                                      "rows": wide_rows}}
    Path(ns.out).write_text(json.dumps(out, indent=1) + "\n")
    print(f"written to {ns.out}")


if __name__ == "__main__":
    main()
