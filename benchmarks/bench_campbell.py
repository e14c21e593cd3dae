"""Benchmark: the Campbell diagram of the paper preset (50 speeds 0-1500 rad/s, 12 tracked modes).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_campbell.py [--repeats 21] [--speeds 50] [--n-modes 12]

Times ``msds.campbell`` (batched eigenvalues, inverse-iteration eigenvectors, vectorised MAC
tracking) against the original per-speed solver kept in ``msds.solvers._reference`` (one dense
``scipy.linalg.eig`` of the explicit state matrix per speed) and against the batched eigenvalue
solve alone (``numpy.linalg.eigvals`` on all speeds: the floor of this method, about 70 % of its
time), interleaved in the same run so that all see the same machine load.  Prints the median (and
minimum) of ``--repeats`` runs of each, the ratios, and how far new and old agree.
"""

import argparse
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import msds  # noqa: E402
from msds.solvers import critical_speeds  # noqa: E402
from msds.solvers.modes import _eigenvalues, _reduce  # noqa: E402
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
    a = ap.parse_args(argv)
    rotor = msds.assemble(msds.paper_model())
    speeds = np.linspace(0.0, 1500.0, a.speeds)

    def new():
        return msds.campbell(rotor, speeds, n_modes=a.n_modes)

    def old():
        return reference_campbell(rotor, speeds, n_modes=a.n_modes)

    red = _reduce(rotor, rotor.K, 1e-10)

    def floor():  # the batched eigenvalue solve alone: the arithmetic floor of this method
        return _eigenvalues(red, speeds)

    new(), old(), floor()  # warm up
    t_new, t_old, t_floor = [], [], []
    for _ in range(a.repeats):
        t_new.append(timed(new))
        t_old.append(timed(old))
        t_floor.append(timed(floor))
    t_new, t_old, t_floor = np.array(t_new) * 1e3, np.array(t_old) * 1e3, np.array(t_floor) * 1e3
    c, r = new(), old()
    crit = [x.speed for x in critical_speeds(c)]
    print(f"Campbell diagram, paper preset ({rotor.n_dof} DOFs), {a.speeds} speeds, {a.n_modes} modes, "
          f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}, {a.repeats} runs each:")
    print(f"  new (msds.campbell)          median {np.median(t_new):7.2f} ms   min {t_new.min():7.2f} ms")
    print(f"  old (_reference, per speed)  median {np.median(t_old):7.2f} ms   min {t_old.min():7.2f} ms")
    print(f"  eigenvalues alone (floor)    median {np.median(t_floor):7.2f} ms   min {t_floor.min():7.2f} ms   "
          f"({red.K.shape[0]}-DOF {'complex' if red.isotropic else 'real'} quadratic problem, all speeds batched)")
    print(f"  speed-up: {np.median(t_old) / np.median(t_new):.1f}x (medians), "
          f"{t_old.min() / t_new.min():.1f}x (minima); "
          f"new is {np.median(t_new) / np.median(t_floor):.2f}x its eigenvalue floor")
    print(f"  agreement: max |f_new - f_old| = {np.abs(c.frequencies - r['frequencies']).max():.2e} rad/s; "
          f"{len(crit)} critical speeds")


if __name__ == "__main__":
    main()
