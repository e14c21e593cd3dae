"""Response time of the explorers: ``OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_widgets.py``.

For each explorer, sets one control to several values in turn and prints the median time of an update
(compute and render to PNG, as a control change does), from one run.  Target: 150 ms for the first three.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from msds import widgets as w  # noqa: E402

CASES = [
    ("interference_explorer", "delta_um", [10, 11, 12, 13, 14, 15, 16]),
    ("campbell_explorer", "ratio", [1.25, 1.3, 1.35, 1.4, 1.45, 1.5, 1.55]),
    ("orbit_explorer", "speed", [500, 520, 540, 560, 600, 620, 640]),
    ("runup_explorer", "degree", [0.3, 0.4, 0.5]),
]


def main():
    for name, control, values in CASES:
        e = getattr(w, name)()
        times = []
        for x in values:
            e.controls[control].value = x
            times.append(e.last_ms)
        print(f"{name:24s} {control:10s} median {np.median(times):7.1f} ms  (min {min(times):.1f}, max {max(times):.1f}, "
              f"{len(times)} updates)")


if __name__ == "__main__":
    main()
