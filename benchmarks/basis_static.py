"""A smaller Ritz basis with static correction vectors: is it converged?  The interval run-up of Fig. 5-7.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/basis_static.py [--out book/data/basis_static.json]

The run-up's cost grows with the square of the basis size (benchmarks page).  Static correction vectors
(``msds.solvers.runup.reduce``: ``static=("sleeves",)``, the first-order change of the displacements with each
fit's stiffness, and ``static_discs``, the static deflections under the unbalance forces and at the output disc)
carry the quasi-static part of the truncated modes, so a few of them might replace many modes.  For fewer modes
with and without those vectors, on the calibrated preset's interval run-up at a 90 % uncertain degree (the three
fits, Chebyshev order 4: 125 + 1 run-ups, 0-1500 rad/s at 500 rad/s^2), with both exponential marches (uniform
steps, ``"etd"``, and the default, ``"etd-bands"``):

* the basis size (modes plus vectors) and its highest Ritz frequency;
* against a converged reference (every mode of the model, the uniform march with a tenth of its step on the
  default basis): the error of lambda of the peak amplitude, the largest envelope error over the 126 samples relative to
  the reference's peak (the reference interpolated onto the march's own grid, as in ``bench_runup.py``), and the
  largest error of the 126 peak amplitudes;
* the step count and one wall time (informational: single runs).

Then, for the converged configuration (``CONVERGED``: 24 modes and the sleeve vectors, the banded march), the same
errors against the steps per period of the banded march (``STEPS_PER_PERIOD``: what a shorter run would cost in
accuracy, single precision), with the error of the step alone: each run's trace against the same basis marched
with the reference's step (uniform, double), largest over the samples and for the nominal sample (whose sleeves are
at their nominal stiffness, so that the explicit sleeve term vanishes), relative to the peak; and the step count and time of both bases and both marches on a wide factor box
(``variables="stiffness"``, the fits' stiffness itself uncertain, factors far from 1), where the stability of the
explicit sleeve term on the stiff Ritz vectors sets the step.

Writes the tables as JSON (with the machine, the date and the load) and prints them (about 9 minutes).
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
from bench_runup import (REFERENCE_METHOD, converged_reference, envelope_error, interval_runup, lambda_of,  # noqa: E402
                         output_disc, reference_on_grid)

from msds.solvers.runup import DEFAULT_METHOD, N_MODES, reduce, runup  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
#: (modes, static, with the unbalanced and output discs' static deflections)
CASES = ([(k, s, d) for k in (20, 24, 28) for s, d in (((), False), (("sleeves",), False), ((), True),
                                                          (("sleeves",), True))]
         + [(32, (), False), (N_MODES, (), False)])
#: The marches compared: uniform steps and steps that follow the speed (the default, DEFAULT_METHOD, is one of them).
MARCHES = ("etd", "etd-bands")
#: The converged configuration of the study (modes, static, disc vectors) and its march.
CONVERGED = (24, ("sleeves",), False)
#: Steps per period of the banded march tried on the converged configuration (its default is 10).
STEPS_PER_PERIOD = (7, 8, 9, 10, 12, 15, 20)


def basis(rotor, prob, modes, static, discs):
    """The Ritz basis of a case: ``modes`` lowest modes plus the chosen static vectors."""
    sd = tuple(dict.fromkeys([u.disc for u in prob.unbalances(rotor)] + [output_disc(prob, rotor)])) if discs else ()
    return reduce(rotor, max_frequency=0.0, n_modes=modes, static=static, static_discs=sd)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--degree", type=float, default=0.9)
    ap.add_argument("--out", default=str(ROOT / "book" / "data" / "basis_static.json"))
    ns = ap.parse_args(argv)
    prob, f, rotor, ub, kw = interval_runup(ns.degree)
    load0 = os.getloadavg()[0]
    default = runup(rotor, ub, reduced=prob.reduced(), method="etd", **kw)  # its step sets the reference's
    full, ref, t_ref = converged_reference(rotor, ub, default.dt, kw)
    lam_ref = lambda_of(ref.peak_amplitude)
    print(f"reference: every mode ({full.basis.shape[1]}), {ref.steps} steps (a tenth of the default's step): "
          f"lambda {lam_ref:.4%} ({t_ref:.0f} s)", flush=True)
    rows = []
    for modes, static, discs in CASES:
        red = basis(rotor, prob, modes, static, discs)
        for method in MARCHES:
            t0 = time.perf_counter()
            res = runup(rotor, ub, reduced=red, method=method, **kw)
            sec = time.perf_counter() - t0
            lam = lambda_of(res.peak_amplitude)
            row = {"modes": modes, "static": list(static), "disc_vectors": bool(discs), "size": int(red.basis.shape[1]),
                   "top_frequency": float(red.frequencies.max()), "method": method, "lambda": lam,
                   "lambda_error": lam - lam_ref,
                   "envelope_error": envelope_error(res, ref),
                   "peak_error": float(np.abs(res.peak_amplitude / ref.peak_amplitude - 1).max()),
                   "steps": int(res.steps), "seconds": sec,
                   "default": modes == N_MODES and not static and not discs and method == DEFAULT_METHOD}
            rows.append(row)
            print(f"  {modes:2d} modes{' + sleeves' if static else ''}{' + discs' if discs else ''} ({row['size']} "
                  f"vectors, top {row['top_frequency']:.3g} rad/s), {method}: lambda {lam:.4%} "
                  f"({row['lambda_error']:+.2e}), envelope {row['envelope_error']:.2e}, peaks {row['peak_error']:.1e}, "
                  f"{res.steps} steps, {sec:.1f} s", flush=True)
    # The converged configuration against the banded march's step (single precision, as bench_runup.py times it).
    red_c = basis(rotor, prob, *CONVERGED)
    # The same basis with the reference's step: what the banded march converges to as its step shrinks.
    same = runup(rotor, ub, reduced=red_c, method=REFERENCE_METHOD, dt=ref.dt, max_steps=10**7, **kw)
    sweep = []
    for spp in STEPS_PER_PERIOD:
        t0 = time.perf_counter()
        res = runup(rotor, ub, reduced=red_c, method="etd-bands", steps_per_period=spp, precision="single", **kw)
        sec = time.perf_counter() - t0
        on = reference_on_grid(res, same).radius
        step_error = np.abs(res.radius - on).max(axis=-1) / on.max()  # per sample; the nominal is the last
        sweep.append({"steps_per_period": spp, "steps": int(res.steps), "seconds": sec,
                      "lambda_error": lambda_of(res.peak_amplitude) - lam_ref,
                      "envelope_error": envelope_error(res, ref),
                      "peak_error": float(np.abs(res.peak_amplitude / ref.peak_amplitude - 1).max()),
                      "step_error": float(step_error.max()), "step_error_nominal": float(step_error[-1])})
        print(f"  converged configuration, etd-bands single, {spp} steps per period: {res.steps} steps, lambda "
              f"{sweep[-1]['lambda_error']:+.2e}, envelope {sweep[-1]['envelope_error']:.2e}, step error "
              f"{step_error.max():.2e} (nominal sample {step_error[-1]:.2e}), {sec:.2f} s", flush=True)
    # A wide factor box: the stability of the explicit sleeve term sets the step, and the stiff Ritz vectors of the
    # sleeves make it short.
    wide, fw, rotor_w, ub_w, kw_w = interval_runup(ns.degree, variables="stiffness")
    wide_rows = []
    for modes, static, discs in ((N_MODES, (), False), CONVERGED):
        red_w = basis(rotor_w, wide, modes, static, discs)
        for method in MARCHES:
            t0 = time.perf_counter()
            x = runup(rotor_w, ub_w, reduced=red_w, method=method, **kw_w)
            wide_rows.append({"modes": modes, "static": list(static), "disc_vectors": bool(discs),
                              "size": int(red_w.basis.shape[1]), "method": method, "steps": int(x.steps),
                              "seconds": time.perf_counter() - t0})
            print(f"  wide box (factors {fw.min():.2f}-{fw.max():.2f}), {modes} modes{' + sleeves' if static else ''}, "
                  f"{method}: {x.steps} steps, {wide_rows[-1]['seconds']:.1f} s", flush=True)
    out = {"schema": 3, "taken": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
           "machine": f"{platform.machine()}, {os.cpu_count()} cores, {platform.python_version()}",
           "load": [load0, os.getloadavg()[0]], "degree": ns.degree, "samples": int(f.shape[0]),
           "default_method": DEFAULT_METHOD, "n_modes_default": N_MODES,
           "reference": {"size": int(full.basis.shape[1]), "method": REFERENCE_METHOD, "dt": float(ref.dt),
                         "lambda": float(lam_ref), "steps": int(ref.steps), "seconds": t_ref},
           "rows": rows,
           "converged": {"modes": CONVERGED[0], "static": list(CONVERGED[1]), "disc_vectors": CONVERGED[2],
                         "method": "etd-bands", "precision": "single", "steps_per_period": sweep,
                         "same_basis": {"method": REFERENCE_METHOD, "dt": float(same.dt), "steps": int(same.steps)}},
           "wide_box": {"variables": "stiffness", "factor_range": [float(fw.min()), float(fw.max())],
                        "rows": wide_rows}}
    Path(ns.out).write_text(json.dumps(out, indent=1) + "\n")
    print(f"written to {ns.out}")


if __name__ == "__main__":
    main()
