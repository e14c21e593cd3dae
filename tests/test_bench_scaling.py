"""benchmarks/bench_scaling.py writes a file of the layout the book's benchmarks page reads: the stored
book/data/benchmarks.json and a fresh ``--quick`` run.  No timing is asserted (the machine is shared)."""

import datetime
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from msds.uncertainty import n_evaluations

ROOT = Path(__file__).resolve().parent.parent
STORED = ROOT / "book" / "data" / "benchmarks.json"
SCRIPT = ROOT / "benchmarks" / "bench_scaling.py"
MACHINE = ("cpu_model", "cores", "python", "numpy", "scipy", "openblas_num_threads", "load_average_start",
           "load_average_end")


def _timed(entry, repeats, path):
    """``times_s`` holds every repeat (positive, finite) and ``median_s`` is their median."""
    t = entry["times_s"]
    assert isinstance(t, list) and len(t) == repeats, path
    assert all(isinstance(x, float) and math.isfinite(x) and x > 0 for x in t), path
    assert entry["median_s"] == pytest.approx(float(np.median(t)), rel=1e-12), path


def _series(s, sizes_key, repeats, path):
    sizes = s[sizes_key]
    assert len(sizes) >= 2 and sizes == sorted(sizes) and len(set(sizes)) == len(sizes), path
    assert len(s["times_s"]) == len(s["median_s"]) == len(sizes), path
    for k, (t, m) in enumerate(zip(s["times_s"], s["median_s"])):
        _timed({"times_s": t, "median_s": m}, repeats, f"{path}[{k}]")
    assert math.isfinite(s["exponent"]), path


def check(d):
    """Every field the book page reads, with consistent shapes; returns the file for further checks."""
    assert d["schema"] == 2
    assert isinstance(d["quick"], bool)
    assert d["command"].startswith("OPENBLAS_NUM_THREADS=1 ") and "benchmarks/bench_scaling.py" in d["command"]
    taken = datetime.datetime.strptime(d["taken_utc"], "%Y-%m-%dT%H:%M:%SZ")
    assert taken.year >= 2024
    m = d["machine"]
    for k in MACHINE:
        assert k in m, k
    assert isinstance(m["cpu_model"], str) and m["cpu_model"] and m["cores"] >= 1
    assert len(m["load_average_start"]) == len(m["load_average_end"]) == 3
    reps = d["repeats"]
    assert isinstance(reps, int) and reps >= 1
    if not d["quick"]:
        assert reps >= 3, "the stored measurements are medians of at least 3 repeats"
    ru = d["runup"]
    assert ru["speed_end"] > ru["speed_start"] >= 0 and ru["alpha"] > 0 and ru["n_dof"] > 0 and ru["n_modes"] > 0

    s = d["samples"]
    _series(s, "n_samples", reps, "samples")
    assert s["steps"] > 0 and s["dt_s"] > 0 and s["n_modes"] == ru["n_modes"]
    assert math.isfinite(s["fixed_s"]) and math.isfinite(s["per_sample_s"])

    b = d["basis"]
    _series(b, "n_modes", reps, "basis")
    assert len(b["steps"]) == len(b["median_per_step_s"]) == len(b["n_modes"]) and all(x > 0 for x in b["steps"])
    assert b["median_per_step_s"] == pytest.approx([t / n for t, n in zip(b["median_s"], b["steps"])])
    assert math.isfinite(b["exponent_per_step"])

    me = d["mesh"]
    assert me["n_dof"] == sorted(me["n_dof"]) and len(me["n_dof"]) == len(me["subdivisions"]) >= 2
    assert me["n_dof"][0] == ru["n_dof"] and me["subdivisions"][0] == 1
    assert any(n >= me["fit_from_dof"] for n in me["n_dof"])
    ru_mesh = me["runup"]
    assert set(ru_mesh["n_dof"]) <= set(me["n_dof"]) and len(ru_mesh["n_dof"]) == len(ru_mesh["subdivisions"]) >= 2
    for part, r in (("assemble", me["repeats_cheap"]), ("reduce", me["repeats_cheap"]), ("runup", reps)):
        p = me[part]
        assert len(p["times_s"]) == len(p.get("n_dof", me["n_dof"])), part
        for k, (t, med) in enumerate(zip(p["times_s"], p["median_s"])):
            _timed({"times_s": t, "median_s": med}, r, f"mesh.{part}[{k}]")
        assert math.isfinite(p["exponent"]), part
    assert len(ru_mesh["steps"]) == len(ru_mesh["median_per_step_s"]) == len(ru_mesh["n_dof"])

    ma = d["march"]
    assert ma["methods"] == ["etd", "etd-bands", "etd-bands single"] and ma["n_samples"] == 126
    assert len(ma["times_s"]) == len(ma["median_s"]) == len(ma["steps"]) == len(ma["lambda_peak"]) == 3
    for k, (t, med) in enumerate(zip(ma["times_s"], ma["median_s"])):
        _timed({"times_s": t, "median_s": med}, reps, f"march[{k}]")
    assert ma["ratio_to_uniform"] == pytest.approx([m / ma["median_s"][0] for m in ma["median_s"]])
    assert ma["default"] in ma["methods"]
    assert ma["steps"][0] == s["steps"]  # the uniform march is (a)'s
    assert ma["steps"][1] == ma["steps"][2] < ma["steps"][0]  # the banded march: fewer steps, either precision
    ref = ma["reference"]
    assert ref["n_modes"] > ru["n_modes"] and ref["steps"] >= 10 * ma["steps"][0] - 1
    assert ma["lambda_error"] == pytest.approx([x - ref["lambda_peak"] for x in ma["lambda_peak"]], abs=1e-15)
    assert all(0 < x < 1 for x in ma["lambda_peak"] + [ref["lambda_peak"]])

    iv = d["interval"]
    assert iv["test_function"] and iv["analytic"] and iv["rotor"]
    grids = {x["grid"] for x in iv["analytic"]}
    assert grids == {"tensor", "sparse"}
    for k, x in enumerate(iv["analytic"]):
        key = {"order": x["order"]} if x["grid"] == "tensor" else {"level": x["level"]}
        assert x["evaluations"] == n_evaluations(x["r"], grid=x["grid"], **key), x  # the code's own count
        _timed(x, iv["repeats"], f"interval.analytic[{k}]")
        assert math.isfinite(x["max_error"]) and x["max_error"] >= 0
    for x in iv["rotor"]:
        key = {"order": x["order"]} if x["grid"] == "tensor" else {"level": x["level"]}
        assert x["evaluations"] == n_evaluations(x["r"], grid=x["grid"], **key), x
        assert x["estimated_s"] == pytest.approx(s["fixed_s"] + s["per_sample_s"] * x["evaluations"])
    return d


def test_the_stored_benchmarks_have_the_fields_the_book_reads():
    d = check(json.loads(STORED.read_text()))
    assert not d["quick"], "the book's benchmarks come from a full run"


def test_a_quick_run_writes_a_valid_file(tmp_path):
    out = tmp_path / "bench.json"
    r = subprocess.run([sys.executable, str(SCRIPT), "--quick", "--out", str(out)], capture_output=True, text=True,
                       cwd=str(tmp_path), env=dict(os.environ, OPENBLAS_NUM_THREADS="1"), timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "wrote" in r.stdout and "(a) samples" in r.stdout
    d = check(json.loads(out.read_text()))
    assert d["quick"] and d["machine"]["openblas_num_threads"] == "1"
    # The stored file and a quick run share one layout.
    stored = json.loads(STORED.read_text())
    assert set(d) == set(stored) and set(d["machine"]) == set(stored["machine"])
    for part in ("samples", "basis", "mesh", "march", "interval"):
        assert set(d[part]) == set(stored[part]), part
