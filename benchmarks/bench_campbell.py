"""Benchmark: the Campbell diagram of the paper preset (50 speeds 0-1500 rad/s, 12 tracked modes).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_campbell.py [--repeats 21] [--speeds 50] [--n-modes 12]
                                                                          [--workers 2]

Times ``msds.campbell`` (batched eigenvalues and inverse-iteration eigenvectors, blocks of speeds on
``--workers`` threads; vectorised MAC tracking), the same on one thread (``workers=1``), the original
per-speed solver kept in ``msds.solvers._reference`` (one dense ``scipy.linalg.eig`` of the explicit
state matrix per speed), and the batched eigenvalue solve alone (``numpy.linalg.eigvals`` on all
speeds: the floor of this method), serial and split over the same threads, all interleaved in the
same run so that all see the same machine load.  Prints the median (and minimum) of ``--repeats``
runs of each, the ratios, and how far new and old agree (and whether threaded and serial agree bit
for bit).
"""

import argparse
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import msds  # noqa: E402
from msds.solvers import critical_speeds  # noqa: E402
from msds.solvers.modes import _eigenvalues, _in_parallel, _reduce, _speed_blocks  # noqa: E402
from msds.solvers._reference import reference_campbell  # noqa: E402


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=21)
    ap.add_argument("--speeds", type=int, default=50)
    ap.add_argument("--n-modes", type=int, default=12)
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args(argv)
    rotor = msds.assemble(msds.paper_model())
    speeds = np.linspace(0.0, 1500.0, a.speeds)

    def new():
        return msds.campbell(rotor, speeds, n_modes=a.n_modes, workers=a.workers)

    def serial():
        return msds.campbell(rotor, speeds, n_modes=a.n_modes, workers=1)

    def old():
        return reference_campbell(rotor, speeds, n_modes=a.n_modes)

    red = _reduce(rotor, rotor.K, 1e-10)

    def floor():  # the batched eigenvalue solve alone: the arithmetic floor of this method
        return _eigenvalues(red, speeds)

    blocks = _speed_blocks(speeds.size, a.workers)

    def floor_threaded():  # the same, its blocks of speeds on the threads campbell uses
        return _in_parallel(lambda b: _eigenvalues(red, speeds[b]), blocks, a.workers)

    runs = {"new": new, "serial": serial, "old": old, "floor": floor, "floor_threaded": floor_threaded}
    for f in runs.values():  # warm up
        f()
    t = {k: [] for k in runs}
    for _ in range(a.repeats):
        for k, f in runs.items():
            t[k].append(timed(f))
    t = {k: np.array(x) * 1e3 for k, x in t.items()}
    t_new, t_old, t_floor = t["new"], t["old"], t["floor"]
    c, r, c1 = new(), old(), serial()
    same = all(np.array_equal(getattr(c, f), getattr(c1, f)) for f in
               ("frequencies", "damping_ratios", "forward_fraction", "shaft_energy_fraction", "whirl", "mode_type",
                "eigenvalues"))
    crit = [x.speed for x in critical_speeds(c)]
    print(f"Campbell diagram, paper preset ({rotor.n_dof} DOFs), {a.speeds} speeds, {a.n_modes} modes, "
          f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}, {a.repeats} runs each:")
    def row(label, x, note=""):
        print(f"  {label:40s} median {np.median(x):7.2f} ms   min {x.min():7.2f} ms{note}")

    row(f"new (msds.campbell, workers={a.workers})", t_new)
    row("new on one thread (workers=1)", t["serial"])
    row("old (_reference, per speed)", t_old)
    row("eigenvalues alone (serial floor)", t_floor,
        f"   ({red.K.shape[0]}-DOF {'complex' if red.isotropic else 'real'} quadratic problem, all speeds batched)")
    row(f"eigenvalues alone, {len(blocks)} threads (floor)", t["floor_threaded"])
    print(f"  speed-up: {np.median(t_old) / np.median(t_new):.1f}x (medians), "
          f"{t_old.min() / t_new.min():.1f}x (minima); threads: {np.median(t['serial']) / np.median(t_new):.2f}x; "
          f"new is {np.median(t_new) / np.median(t['floor_threaded']):.2f}x its threaded eigenvalue floor "
          f"(workers=1: {np.median(t['serial']) / np.median(t_floor):.2f}x the serial floor)")
    print(f"  threaded and serial results bit for bit equal: {same}")
    print(f"  agreement: max |f_new - f_old| = {np.abs(c.frequencies - r['frequencies']).max():.2e} rad/s; "
          f"{len(crit)} critical speeds")


if __name__ == "__main__":
    main()
