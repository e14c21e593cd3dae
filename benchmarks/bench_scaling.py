"""Benchmark: how the cost of the interval run-up grows (samples, Ritz basis, mesh, interval order and variables).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_scaling.py            # 3-5 minutes here
    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_scaling.py --quick    # a smoke run, seconds

writes ``book/data/benchmarks.json`` (``--out`` another path), which the book's benchmarks page
(``notebooks/10_benchmarks.ipynb``) reads; the book build never re-runs the measurements.  After
a new run, regenerate that notebook's test reference (``.venv/bin/python tests/regenerate_references.py 10``)
and review it.  Measured on the calibrated paper preset (``RotorProblem(response="runup", target="peak",
degree=0.9)``, the run-up of Fig. 5-7: 0-1500 rad/s at 500 rad/s^2; (a)-(c) with the exponential integrator on
uniform steps, ``SCALING_METHOD``, whose step count does not depend on the batch and is set by one rule, so that
the growth is the step's work):

a. ``samples``: the run-up of a batch of 1 ... 126 samples (rows of the order-4 tensor grid plus
   the nominal, one common time step) -> log-log slope, and a straight line ``fixed + per_sample * N``;
b. ``basis``: the run-up of 27 samples on 12 ... 48 Ritz modes (each basis with its own stable step)
   -> slopes of the time and of the time per step;
c. ``mesh``: every shaft element split into 1 ... 48 (``RotorModel.subdivided``): assembly, the
   Ritz reduction (a dense generalised eigen-solve of the whole model) and an 8-sample run-up on
   ``N_MODES`` modes (on some of the meshes) -> slopes against the DOFs (fitted from ``mesh_fit_from`` DOFs);
e. ``march``: the full batch of (a) with each time march, ``"etd"`` (uniform steps) and the default
   ``"etd-bands"`` (steps that follow the speed) in double and in single precision, their steps, their
   times relative to the uniform march's, and the lambda of the peak each gives, against a converged
   reference (every mode of the model, a tenth of the uniform march's step; computed once, not timed as a
   series);
d. ``interval``: the deterministic solves of a tensor grid (order n) and of a sparse grid (level L) in
   r variables (``msds.uncertainty.n_evaluations``), the wall time of ``interval_analysis`` (fit and
   bounds) of a cheap analytic function and its surrogate's largest error, and for the rotor the
   solves times the per-sample cost of (a).

Each time is measured ``--repeats`` times (default 3; the cheap interval timings 5 times as many);
the repeats are the outer loop, so a change of the machine's load falls on every size alike.  The
file keeps every repeat and their median; the slopes are fitted to the medians.  Timings of a shared
machine are noisy: read the medians and the slopes, not single times.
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
import scipy  # noqa: E402

from msds.fe import assemble  # noqa: E402
from msds.solvers.runup import DEFAULT_METHOD, N_MODES, reduce, runup, time_grid  # noqa: E402
from msds.uncertainty import (RotorProblem, collocation_points, interval_analysis, interval_from_values,  # noqa: E402
                              interval_points, n_evaluations)

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUT = ROOT / "book" / "data" / "benchmarks.json"
#: Version of the file's layout (the book page and tests/test_bench_scaling.py read it).
SCHEMA = 2

#: The sizes of each series: full run and --quick.
FULL = dict(speed_end=1500.0, samples=(1, 8, 27, 64, 126), basis=(12, 20, 28, 36, 48), basis_samples=27,
            subdivisions=(1, 2, 4, 8, 12, 16, 24, 32, 48), runup_subdivisions=(1, 2, 4, 16, 48), mesh_samples=8,
            mesh_fit_from=328, interval_r=(1, 2, 3, 4, 5, 6),
            orders=(2, 3, 4, 5, 6), levels=(1, 2, 3, 4), max_tensor=20000, rotor_r=(1, 3))
QUICK = dict(speed_end=300.0, samples=(1, 4, 9), basis=(12, 20), basis_samples=4, subdivisions=(1, 2, 4),
             runup_subdivisions=(1, 2), mesh_samples=2, mesh_fit_from=48, interval_r=(1, 2), orders=(2, 3),
             levels=(1, 2), max_tensor=20000,
             rotor_r=(3,))
ALPHA = 500.0
DEGREE = 0.9
#: The march of the scaling studies (a)-(c): uniform steps, one step rule for every size.
SCALING_METHOD = "etd"


def test_function(x):
    """The cheap analytic response of (d): smooth, not a polynomial, every variable active (weights 0.6/i)."""
    x = np.atleast_2d(np.asarray(x, dtype=float))
    w = 0.6 / np.arange(1, x.shape[1] + 1)
    return np.exp(x @ w) / (1.0 + 0.25 * x[:, 0] ** 2)


TEST_FUNCTION = "exp(sum_i 0.6 x_i / i) / (1 + 0.25 x_1^2)"


def log(msg):
    print(msg, flush=True)


def timed(f):
    t = time.perf_counter()
    out = f()
    return time.perf_counter() - t, out


def slope(x, y):
    """Least-squares slope of log y against log x (the growth exponent)."""
    return float(np.polyfit(np.log(np.asarray(x, float)), np.log(np.asarray(y, float)), 1)[0])


def series(cases, repeats, label, brief=False):
    """Time every case ``repeats`` times, the repeats outermost; return (times per case, last result per case).

    Prints a line per repeat: every case's time, or (``brief``) their number and total."""
    times = [[] for _ in cases]
    results = [None] * len(cases)
    for k in range(repeats):
        for i, (name, f) in enumerate(cases):
            t, results[i] = timed(f)
            times[i].append(t)
        each = (f"{len(cases)} cases, {sum(t[-1] for t in times):.3g} s in all" if brief else
                ", ".join(f"{name} {t[-1]:.3g} s" for (name, _), t in zip(cases, times)))
        log(f"  {label}: repeat {k + 1}/{repeats} done ({each})")
    return times, results


def medians(times):
    return [float(np.median(t)) for t in times]


def machine():
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        cpu = platform.processor() or "unknown"
    return {"cpu_model": cpu, "cores": os.cpu_count(), "platform": platform.platform(),
            "python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__,
            "openblas_num_threads": os.environ.get("OPENBLAS_NUM_THREADS"),
            "load_average_start": [round(x, 2) for x in os.getloadavg()]}


def bench_samples(prob, red, ub, cfg, repeats):
    """(a) Run-up cost against the batch size, one common time step (the full 126-sample batch's)."""
    X = interval_points(3)
    f_all = prob.factors(X)
    t_end = (cfg["speed_end"] - prob.speed_start) / ALPHA
    dt, steps = time_grid(red, speed_start=prob.speed_start, alpha=ALPHA, t_end=t_end, factors=f_all)
    kw = dict(reduced=red, speed_start=prob.speed_start, speed_end=cfg["speed_end"], alpha=ALPHA, disc="disc1", dt=dt,
              method=SCALING_METHOD)
    cases = []
    for n in cfg["samples"]:
        rows = np.unique(np.linspace(0, len(X) - 1, n).round().astype(int))
        assert rows.size == n
        cases.append((f"N={n}", lambda f=f_all[rows]: runup(red.rotor, ub, factors=f, **kw)))
    cases[0][1]()  # warm up
    times, res = series(cases, repeats, "samples")
    med = medians(times)
    a, b = np.polyfit(np.array(cfg["samples"], float), med, 1)[::-1]  # t = a + b N
    out = {"n_samples": list(cfg["samples"]), "steps": int(steps), "dt_s": float(dt),
           "n_modes": int(red.basis.shape[1]),
           "times_s": times, "median_s": med, "exponent": slope(cfg["samples"], med),
           "fixed_s": float(a), "per_sample_s": float(b)}
    assert all(r.t.size == steps + 1 for r in res)
    log(f"(a) samples {cfg['samples']}: medians " + ", ".join(f"{m:.3g}" for m in med)
        + f" s; slope {out['exponent']:.2f}; t = {a:.3g} s + {b:.3g} s per sample ({steps} steps)")
    return out


def bench_basis(prob, ub, cfg, repeats):
    """(b) Run-up cost against the Ritz basis size at a fixed batch (each basis with its own stable step)."""
    rotor = prob.rotor()
    X = collocation_points(3, 5)
    rows = np.unique(np.linspace(0, len(X) - 1, cfg["basis_samples"]).round().astype(int))
    f = prob.factors(X[rows])
    cases = []
    for m in cfg["basis"]:
        red = reduce(rotor, max_frequency=0.0, n_modes=m)
        cases.append((f"{m} modes", lambda red=red: runup(rotor, ub, reduced=red, speed_start=prob.speed_start,
                                                          speed_end=cfg["speed_end"], alpha=ALPHA, factors=f,
                                                          disc="disc1", method=SCALING_METHOD)))
    cases[0][1]()
    times, res = series(cases, repeats, "basis")
    med = medians(times)
    steps = [int(r.t.size - 1) for r in res]
    per_step = [m / s for m, s in zip(med, steps)]
    out = {"n_modes": list(cfg["basis"]), "n_samples": int(rows.size), "steps": steps, "times_s": times,
           "median_s": med, "median_per_step_s": per_step, "exponent": slope(cfg["basis"], med),
           "exponent_per_step": slope(cfg["basis"], per_step)}
    log(f"(b) basis {cfg['basis']}: medians " + ", ".join(f"{m:.3g}" for m in med)
        + f" s, steps {steps}; slope {out['exponent']:.2f} (per step {out['exponent_per_step']:.2f})")
    return out


def bench_mesh(prob, cfg, repeats):
    """(c) Model cost against the mesh: assembly, the dense Ritz reduction, and a run-up on N_MODES modes."""
    model = prob.model()
    opts = dict(prob.stiffness_options)
    X = collocation_points(3, 5)
    rows = np.unique(np.linspace(0, len(X) - 1, cfg["mesh_samples"]).round().astype(int))
    f = prob.factors(X[rows])

    def build(n):
        return assemble(model.subdivided(n), prob.stiffness_model, interference=[prob.delta] * 3, **opts)

    rotors = {n: build(n) for n in cfg["subdivisions"]}
    dofs = [int(rotors[n].n_dof) for n in cfg["subdivisions"]]
    reds = {n: reduce(rotors[n], max_frequency=0.0, n_modes=N_MODES) for n in cfg["subdivisions"]}
    unb = {n: prob.unbalances(rotors[n]) for n in cfg["subdivisions"]}
    cheap = [(f"assemble {d}", lambda n=n: build(n)) for n, d in zip(cfg["subdivisions"], dofs)]
    cheap += [(f"reduce {d}", lambda n=n: reduce(rotors[n], max_frequency=0.0, n_modes=N_MODES))
              for n, d in zip(cfg["subdivisions"], dofs)]
    cheap[0][1]()
    t_cheap, _ = series(cheap, 5 * repeats, "mesh (assembly, reduction)", brief=True)
    k = len(dofs)
    sub_run = list(cfg["runup_subdivisions"])
    run_dofs = [int(rotors[n].n_dof) for n in sub_run]
    run_cases = [(f"run-up {d}", lambda n=n: runup(rotors[n], unb[n], reduced=reds[n], speed_start=prob.speed_start,
                                                   speed_end=cfg["speed_end"], alpha=ALPHA, factors=f, disc="disc1",
                                                   method=SCALING_METHOD))
                 for n, d in zip(sub_run, run_dofs)]
    t_run, res = series(run_cases, repeats, "mesh (run-up)")
    m_as, m_red, m_run = medians(t_cheap[:k]), medians(t_cheap[k:]), medians(t_run)
    steps = [int(r.t.size - 1) for r in res]
    fit = [i for i, d in enumerate(dofs) if d >= cfg["mesh_fit_from"]]
    fit_run = [i for i, d in enumerate(run_dofs) if d >= cfg["mesh_fit_from"]]
    out = {"subdivisions": list(cfg["subdivisions"]), "n_dof": dofs, "fit_from_dof": int(cfg["mesh_fit_from"]),
           "n_modes": N_MODES, "n_samples": int(rows.size), "repeats_cheap": 5 * repeats,
           "assemble": {"times_s": t_cheap[:k], "median_s": m_as, "exponent": slope([dofs[i] for i in fit],
                                                                                    [m_as[i] for i in fit])},
           "reduce": {"times_s": t_cheap[k:], "median_s": m_red, "exponent": slope([dofs[i] for i in fit],
                                                                                  [m_red[i] for i in fit])},
           "runup": {"subdivisions": sub_run, "n_dof": run_dofs, "times_s": t_run, "median_s": m_run, "steps": steps,
                     "median_per_step_s": [m / s for m, s in zip(m_run, steps)],
                     "exponent": slope([run_dofs[i] for i in fit_run], [m_run[i] for i in fit_run])}}
    log(f"(c) mesh, DOFs {dofs}: reduction medians " + ", ".join(f"{m * 1e3:.3g}" for m in m_red)
        + f" ms, slope {out['reduce']['exponent']:.2f} from {cfg['mesh_fit_from']} DOFs; run-up medians "
        + ", ".join(f"{m:.3g}" for m in m_run) + f" s ({steps} steps), slope {out['runup']['exponent']:.2f}")
    return out


def lambda_of(peaks):
    """lambda of the peak from the 125 tensor-grid values and the nominal (last): Eq. (17)'s reading."""
    return float(interval_from_values(peaks, 3).lambda_peak)


def bench_march(prob, red, ub, cfg, repeats):
    """(e) The full batch with each time march, the repeats alternating so they see the same load."""
    X = interval_points(3)
    f = prob.factors(X)
    kw = dict(reduced=red, speed_start=prob.speed_start, speed_end=cfg["speed_end"], alpha=ALPHA, disc="disc1",
              factors=f)
    marches = (("etd", {"method": "etd"}), ("etd-bands", {"method": "etd-bands"}),
               ("etd-bands single", {"method": "etd-bands", "precision": "single"}))
    cases = [(name, lambda m=m: runup(red.rotor, ub, **kw, **m)) for name, m in marches]
    times, res = series(cases, repeats, "march")
    med = medians(times)
    full = reduce(red.rotor, max_frequency=np.inf)
    t_ref, ref = timed(lambda: runup(red.rotor, ub, **{**kw, "reduced": full}, method="etd", dt=res[0].dt / 10,
                                 max_steps=10**7))
    lam_ref = lambda_of(ref.peak_amplitude)
    out = {"methods": [name for name, _ in marches], "n_samples": len(X), "times_s": times, "median_s": med,
           "ratio_to_uniform": [m / med[0] for m in med], "default": DEFAULT_METHOD,
           "steps": [int(r.steps) for r in res],
           "lambda_peak": [lambda_of(r.peak_amplitude) for r in res],
           "reference": {"n_modes": int(full.basis.shape[1]), "dt_s": float(ref.dt), "steps": int(ref.steps),
                         "lambda_peak": lam_ref, "time_s": float(t_ref)}}
    out["lambda_error"] = [x - lam_ref for x in out["lambda_peak"]]
    log("(e) march: " + ", ".join(f"{n} {m:.3g} s ({k} steps, lambda {x:.4%}, {x - lam_ref:+.1e})" for n, m, k, x in
                                  zip(out["methods"], med, out["steps"], out["lambda_peak"]))
        + f"; reference {lam_ref:.4%} ({full.basis.shape[1]} modes, dt/10, {t_ref:.0f} s)")
    return out


def bench_interval(cfg, repeats, samples):
    """(d) Tensor against sparse grids: solves, wall time of interval_analysis on a cheap function, its error."""
    rng = np.random.default_rng(0)
    cases, meta = [], []
    for r in cfg["interval_r"]:
        check = rng.uniform(-1, 1, (2000, r))
        for grid, sizes in (("tensor", cfg["orders"]), ("sparse", cfg["levels"])):
            for s in sizes:
                key = {"order": s} if grid == "tensor" else {"level": s}
                n = n_evaluations(r, grid=grid, **key)
                if grid == "tensor" and n > cfg["max_tensor"]:
                    continue
                run = lambda r=r, grid=grid, key=key: interval_analysis(  # noqa: E731
                    test_function, r, grid=grid, max_evaluations=10**6, **key)
                cases.append((f"{grid} r={r} {key}", run))
                meta.append({"grid": grid, "r": r, **key, "evaluations": n, "check": check})
    cases[0][1]()
    times, res = series(cases, 5 * repeats, "interval (analytic function)", brief=True)
    rows = []
    for m, t, out in zip(meta, times, res):
        check = m.pop("check")
        err = float(np.max(np.abs(out.surrogate(check) - test_function(check))))
        assert out.evaluations == m["evaluations"]
        rows.append({**m, "times_s": t, "median_s": float(np.median(t)), "max_error": err})
    rotor = []
    for r in cfg["rotor_r"]:
        for grid, sizes in (("tensor", cfg["orders"]), ("sparse", cfg["levels"])):
            for s in sizes:
                key = {"order": s} if grid == "tensor" else {"level": s}
                n = n_evaluations(r, grid=grid, **key)
                rotor.append({"variables": "fits" if r == 3 else "shared" if r == 1 else f"{r} variables", "r": r,
                              "grid": grid, **key, "evaluations": n,
                              "estimated_s": samples["fixed_s"] + samples["per_sample_s"] * n})
    log(f"(d) interval: {len(rows)} analytic cases, largest median {max(x['median_s'] for x in rows) * 1e3:.3g} ms; "
        f"rotor estimates " + ", ".join(f"{x['grid'][0]}{x.get('order', x.get('level'))} r={x['r']}: "
                                        f"{x['evaluations']} solves {x['estimated_s']:.3g} s" for x in rotor))
    return {"test_function": TEST_FUNCTION, "repeats": 5 * repeats, "max_tensor_evaluations": cfg["max_tensor"],
            "check_points": 2000, "analytic": rows, "rotor": rotor,
            "rotor_estimate": "fixed_s + per_sample_s * evaluations, from the samples series (a)"}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a smoke run (seconds): short run-up, few sizes, 1 repeat")
    ap.add_argument("--repeats", type=int, default=None, help="repeats of each time (default 3, --quick 1)")
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output JSON (default {DEFAULT_OUT})")
    a = ap.parse_args(argv)
    cfg = QUICK if a.quick else FULL
    repeats = a.repeats or (1 if a.quick else 3)
    if repeats < 1:
        ap.error("--repeats must be >= 1")
    start = time.perf_counter()
    taken = datetime.datetime.now(datetime.timezone.utc)
    info = machine()
    log(f"bench_scaling: {'quick' if a.quick else 'full'} run, {repeats} repeats, {info['cpu_model']}, "
        f"{info['cores']} cores, OPENBLAS_NUM_THREADS={info['openblas_num_threads']}, "
        f"load average {info['load_average_start']}")
    prob = RotorProblem(response="runup", target="peak", degree=DEGREE, speed_end=cfg["speed_end"])
    red = prob.reduced()
    ub = prob.unbalances(red.rotor)
    samples = bench_samples(prob, red, ub, cfg, repeats)
    basis = bench_basis(prob, ub, cfg, repeats)
    mesh = bench_mesh(prob, cfg, repeats)
    march = bench_march(prob, red, ub, cfg, repeats)
    interval = bench_interval(cfg, repeats, samples)
    info["load_average_end"] = [round(x, 2) for x in os.getloadavg()]
    out = {"schema": SCHEMA, "quick": bool(a.quick),
           "command": ("OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_scaling.py"
                       + (" --quick" if a.quick else "")),
           "taken_utc": taken.strftime("%Y-%m-%dT%H:%M:%SZ"), "machine": info, "repeats": repeats,
           "runup": {"preset": "paper (calibrated)", "response": "run-up peak of disc1", "degree": DEGREE,
                     "speed_start": prob.speed_start, "speed_end": cfg["speed_end"], "alpha": ALPHA,
                     "method": SCALING_METHOD, "n_dof": int(red.rotor.n_dof), "n_modes": int(red.basis.shape[1])},
           "samples": samples, "basis": basis, "mesh": mesh, "march": march, "interval": interval,
           "duration_s": round(time.perf_counter() - start, 1)}
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(out, indent=1) + "\n")
    log(f"wrote {a.out} in {out['duration_s']:.0f} s (load average at the end {info['load_average_end']})")
    return out


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
