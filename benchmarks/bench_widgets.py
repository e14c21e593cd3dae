"""Response time of the explorers: ``OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_widgets.py``.

Builds the four explorers, then moves one control of each to several fresh values, the explorers
interleaved (one move of each in turn, so that a change of the machine's load falls on all of them
alike), and prints per explorer the median, min and max time of an update as a control change runs
it (compute and render to PNG: ``Explorer.last_ms``).  Targets (issue 13): 50 ms for the interference,
Campbell and orbit explorers; 200 ms for the run-up explorer, or instant on a surrogate.

It also prints each explorer's construction time (the run-up explorer builds its surrogate then) and,
when the run-up explorer has one, the time of its check against a direct computation.
``--repeat N`` runs the moves N times over (default 1); ``--all`` also moves every other slider of every
explorer through five values across its range and prints a median per control.
"""

import argparse
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from msds import widgets as w  # noqa: E402

#: (explorer, control, values): every value differs from the control's initial value and from the others,
#: so no move is served by a cache of an earlier one.
CASES = [
    ("interference_explorer", "delta_um", [10, 11, 12, 13, 14, 16, 17, 18, 19]),
    ("campbell_explorer", "ratio", [1.25, 1.3, 1.35, 1.4, 1.45, 1.5, 1.55, 1.6, 1.22]),
    ("orbit_explorer", "speed", [500, 520, 540, 560, 600, 620, 640, 660, 680]),
    ("runup_explorer", "degree", [0.3, 0.4, 0.5, 0.35, 0.45, 0.55, 0.25, 0.65, 0.7]),
]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1, help="run the moves this many times over")
    ap.add_argument("--all", action="store_true", help="also time every other slider of every explorer")
    args = ap.parse_args(argv)
    explorers, built = {}, {}
    for name, _, _ in CASES:
        t0 = time.perf_counter()
        explorers[name] = getattr(w, name)()
        built[name] = time.perf_counter() - t0
    times = {name: [] for name, _, _ in CASES}
    for rep in range(args.repeat):
        for k in range(max(len(v) for _, _, v in CASES)):
            for name, control, values in CASES:
                if k < len(values):
                    # A repeat visits values already seen: offset them by a fresh fraction of a step.
                    c = explorers[name].controls[control]
                    x = values[k] + rep * getattr(c, "step", 0) / (args.repeat + 1) if rep else values[k]
                    c.value = x
                    times[name].append(explorers[name].last_ms)
    print(f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}, load average "
          f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    for name, control, _ in CASES:
        t = times[name]
        print(f"{name:24s} {control:9s} median {np.median(t):7.1f} ms  (min {min(t):.1f}, max {max(t):.1f}, "
              f"{len(t)} updates; built in {built[name]:.2f} s)")
    if args.all:
        every_slider(explorers)
    e = explorers["runup_explorer"]
    if hasattr(e, "check"):
        t0 = time.perf_counter()
        e.check()
        print(f"runup_explorer check against a direct computation: {time.perf_counter() - t0:.2f} s")


def every_slider(explorers):
    """Five values across each slider's range (ends excluded), every explorer in turn; medians per control."""
    import ipywidgets as W

    for name, main_control, _ in CASES:
        e = explorers[name]
        for control, c in e.controls.items():
            if control == main_control or not isinstance(c, (W.FloatSlider, W.FloatLogSlider)):
                continue
            start, lo, hi = c.value, c.min, c.max
            t = []
            for f in (0.15, 0.35, 0.55, 0.75, 0.95):
                x = lo + f * (hi - lo)
                c.value = c.base ** x if isinstance(c, W.FloatLogSlider) else x
                t.append(e.last_ms)
            c.value = start
            print(f"  {name:22s} {control:12s} median {np.median(t):7.1f} ms  (min {min(t):.1f}, max {max(t):.1f})")


if __name__ == "__main__":
    main()
