"""The README's Python quick start runs as written (every ``python`` block, in order, in one namespace), with no
warning, and its last lines give what the comments say: finite numbers in SI units."""

import math
import re
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_the_quick_start_runs_as_written():
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), flags=re.S)
    assert blocks, "the README has no python block"
    ns = {}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for code in blocks:
            exec(compile(code, "README.md", "exec"), ns)  # noqa: S102 - the README's own code
    assert 500.0 < ns["run"].peak_speed < 700.0 and math.isfinite(ns["run"].peak_amplitude) and ns["run"].peak_amplitude > 0
    assert all(p > 0 for p in ns["msds"].fit_state(ns["fit"]).contact_pressure)
