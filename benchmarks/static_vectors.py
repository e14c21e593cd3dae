"""Accuracy of the time marches on a Ritz basis with static correction vectors (the numbers in the Notes of
``msds.solvers.runup.reduce``).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/static_vectors.py

The preset (printed Eq. 13) at a constant 580 rad/s for 0.1 s from the projected steady state, unbalance on
discs 1 and 2 (e = 1e-4 m); disc 1's largest radius over the whole run and over its last 10 ms, against the
steady amplitude (msds.solvers.harmonic.steady_state), for each march, on 12 modes plus the sleeve and bearing
static vectors and on the default 36-mode basis.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from msds.fe import assemble  # noqa: E402
from msds.presets.paper_rotor import paper_model  # noqa: E402
from msds.solvers.harmonic import steady_state, unbalance_set  # noqa: E402
from msds.solvers.runup import N_MODES, reduce, transient  # noqa: E402


def main():
    rotor = assemble(paper_model())
    ub = unbalance_set(rotor, ("disc1", "disc2"), 1e-4)
    ss = steady_state(rotor, 580.0, ub, points_per_rev=400).amplitude
    kw = dict(speed_start=580.0, alpha=0.0, t_end=0.1, initial="steady")
    rich = reduce(rotor, max_frequency=0.0, n_modes=12, static=("sleeves", "bearings"))
    plain = reduce(rotor, max_frequency=0.0, n_modes=N_MODES)
    h = transient(rotor, ub, reduced=rich, method="etd", **kw).dt
    for name, red, cases in (
            (f"12 modes + static vectors (highest {rich.frequencies.max():.3g} rad/s)", rich,
             [("etd", {}), ("etd, a quarter of its step", {"method": "etd", "dt": h / 4}), ("etd-bands", {}),
              ("etd-bands, 40 steps per period", {"steps_per_period": 40}), ("rk4", {})]),
            (f"{N_MODES} modes (highest {plain.frequencies.max():.3g} rad/s)", plain,
             [("etd", {}), ("etd-bands", {}), ("rk4", {})])):
        print(name)
        for label, extra in cases:
            march = {"method": label.split(",")[0], **extra}
            tr = transient(rotor, ub, reduced=red, **{**kw, **march})
            late = tr.radius[tr.t > 0.09].max()
            print(f"  {label:32s} {tr.steps:6d} steps: largest radius {tr.radius.max() / ss - 1:+.2%}, "
                  f"last 10 ms {late / ss - 1:+.3%}")


if __name__ == "__main__":
    main()
