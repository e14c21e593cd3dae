"""benchmarks/campbell_methods.py: the stored book/data/campbell_methods.json and a fresh ``--quick`` run have the
layout the book's benchmarks page reads, and the prototypes it times compute what they claim (so that their times
compare like with like).  No timing is asserted (the machine is shared)."""

import datetime
import importlib.util
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import msds

from msds.fe import assemble
from msds.parameters import LinearBearing, Material, RotorModel, Shaft
from msds.solvers.modes import _eigenvalues, _reduce

ROOT = Path(__file__).resolve().parent.parent
STORED = ROOT / "book" / "data" / "campbell_methods.json"
SCRIPT = ROOT / "benchmarks" / "campbell_methods.py"
TIMINGS = ("campbell", "campbell_serial", "modes_serial", "dense_eigenvalues", "dense_eigenvalues_threaded",
           "continuation", "continuation_threaded", "continuation_tight", "secular", "secular_threaded",
           "secular_undamped", "secular_undamped_threaded", "stack_eigenvalues", "stack_eigenvalues_single")


def check(d):
    """Every field the book page reads, with consistent values; returns the file."""
    assert d["schema"] == 1 and isinstance(d["quick"], bool)
    assert d["command"].startswith("OPENBLAS_NUM_THREADS=1 ") and "benchmarks/campbell_methods.py" in d["command"]
    assert datetime.datetime.strptime(d["taken_utc"], "%Y-%m-%dT%H:%M:%SZ").year >= 2024
    assert d["machine"]["cores"] >= 1 and len(d["machine"]["load_average_end"]) == 3
    assert d["speeds"] == {"start": 0.0, "stop": 1500.0, "n": 50} and d["n_modes"] + d["extra_modes"] == 16
    reps = d["repeats"]
    names = set(TIMINGS) | {b["timing"] for b in d["reduced_basis"]} | {b["timing"] + "_refined"
                                                                          for b in d["reduced_basis"]}
    assert set(d["timings"]) == names
    for name, t in d["timings"].items():
        assert len(t["times_ms"]) == reps and all(math.isfinite(x) and x > 0 for x in t["times_ms"]), name
        assert t["median_ms"] == pytest.approx(float(np.median(t["times_ms"])), rel=1e-12), name
    u = d["units"]
    assert u["dense_eigenvalues_per_speed_ms"] == pytest.approx(d["timings"]["dense_eigenvalues"]["median_ms"] / 50)
    assert u["state_size"] == 2 * u["complex_size"] == d["n_dof"] and u["lu_solve_us"] > 0
    assert u["dense_two_threads_ratio"] == pytest.approx(d["timings"]["dense_eigenvalues_threaded"]["median_ms"]
                                                         / d["timings"]["dense_eigenvalues"]["median_ms"])
    assert 0 < u["lu_two_threads_ratio"] < 10 and 0 < u["small_ops_two_threads_ratio"] < 10
    c = d["continuation"]
    assert c["anchors"] == len(set(range(0, 50, c["every"])) | {49})
    assert 16 <= c["followed"] < u["state_size"] and c["solves"] >= 50 * 16 and c["solves_tight"] > c["solves"]
    # The prototypes compute the dense path's eigenvalues (so their times compare like with like).
    acc = d["accuracy"]
    assert acc["dense"]["max_relative_error"] <= 1e-10
    assert c["failed_intervals"] == 0 and acc["continuation"]["max_relative_error"] <= 1e-8
    assert acc["continuation_tight"]["max_relative_error"] <= 1e-10
    # Single precision: the same eigenvalues to its own rounding (each the nearest of a reference one), far less exact.
    assert acc["single"]["wrong"] == 0 and 1e3 * acc["dense"]["max_relative_error"] < acc["single"]["max_relative_error"]
    sec = d["secular"]
    assert sec["rank"] == 4 and sec["roots"] == 50 * u["state_size"] and sec["certified_speeds"] == 50
    assert sec["root_evaluations"] >= sec["roots"] and 1 <= sec["iterations"] < 40
    assert sec["largest_kept_radius"] <= sec["tol"] and acc["secular"]["max_relative_error"] <= 1e-10
    assert all(a["wrong"] == 0 for a in acc.values())
    for b in d["reduced_basis"]:
        assert 0 < b["size"] <= u["complex_size"] and b["projected"]["max_relative_error"] <= 1e-3
        assert b["refined"]["max_relative_error"] <= 1e-10 and b["refined_largest_residual"] <= 1e-9
    me = d["mesh"]
    assert me["subdivisions"][0] == 1 and me["n_dof"][0] == d["n_dof"] and me["n_dof"] == sorted(me["n_dof"])
    assert len(me["campbell_ms"]) == len(me["eigenvalues_ms"]) == len(me["n_dof"]) >= 2
    assert math.isfinite(me["exponent_campbell"]) and math.isfinite(me["exponent_eigenvalues"])
    return d


def test_the_stored_measurements_have_the_fields_the_book_reads():
    d = check(json.loads(STORED.read_text()))
    assert not d["quick"] and d["repeats"] >= 11, "the book's numbers come from a full run"


def test_a_quick_run_writes_a_valid_file(tmp_path):
    out = tmp_path / "campbell.json"
    r = subprocess.run([sys.executable, str(SCRIPT), "--quick", "--out", str(out)], capture_output=True, text=True,
                       cwd=str(tmp_path), env=dict(os.environ, OPENBLAS_NUM_THREADS="1"), timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    d = check(json.loads(out.read_text()))
    assert d["quick"] and d["machine"]["openblas_num_threads"] == "1"
    stored = json.loads(STORED.read_text())
    assert set(d) == set(stored) and set(d["accuracy"]) == set(stored["accuracy"])
    for part in ("continuation", "secular", "units", "mesh", "machine"):
        assert set(d[part]) == set(stored[part]), part
    assert set(d["reduced_basis"][0]) == set(stored["reduced_basis"][0])


@pytest.fixture(scope="module")
def script():
    sys.path.insert(0, str(SCRIPT.parent))
    try:
        spec = importlib.util.spec_from_file_location("campbell_methods", SCRIPT)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        yield mod
    finally:
        sys.path.remove(str(SCRIPT.parent))


def test_the_continuation_guard_catches_a_wrong_landing(script, paper_rotor):
    """Followed on a problem whose gyroscopic term has the wrong sign, the modes land at the next anchor (solved
    densely with the right one) on no eigenvalue: every interval is flagged, and the answer is wrong."""
    red = _reduce(paper_rotor, paper_rotor.K, 1e-10)
    speeds = np.linspace(0.0, 1500.0, 50)
    sym = script.Symmetric(red)
    good = {}
    right = script.continuation(sym, red, speeds, 16, stats=good)
    dense = script.kept(_eigenvalues(red, speeds), 16)
    assert good["failed_intervals"] == 0 and np.abs(right - dense).max() <= 1e-8 * np.abs(dense).max()
    sym.G = -sym.G
    bad = {}
    wrong = script.continuation(sym, red, speeds, 16, stats=bad)
    assert bad["failed_intervals"] == bad["anchors"] - 1
    assert np.nanmax(np.abs(wrong - dense) / np.abs(dense)) > 1e-2


def test_the_prototypes_need_the_symmetric_form(script):
    """A rotor on anisotropic bearings has no complex-symmetric form: the prototypes refuse it."""
    steel = Material(E=2.1e11, nu=0.3, rho=7800.0)
    model = RotorModel((Shaft("s", tuple(np.linspace(0.0, 1.0, 9)), 0.02, 0.0, steel),), (),
                       bearings=(LinearBearing("a", "s", 0, 1e6, 2e6, cxx=100.0, cyy=100.0),
                                 LinearBearing("b", "s", 8, 1e6, 2e6, cxx=100.0, cyy=100.0)))
    rot = assemble(model)
    with pytest.raises(ValueError, match="isotropic"):
        script.Symmetric(_reduce(rot, rot.K, 1e-10))


def test_the_secular_prototype_finds_every_eigenvalue_and_certifies_it(script, paper_rotor):
    """Every dense eigenvalue of every speed lies in exactly one of the secular prototype's discs, and each disc
    holds exactly one: the certificate's claim, checked against the dense solve; the kept ones agree to 1e-10."""
    red = _reduce(paper_rotor, paper_rotor.K, 1e-10)
    speeds = np.linspace(0.0, 1500.0, 50)
    sec = script.Secular(script.Symmetric(red))
    assert sec.p == len(msds.paper_model().bearings) == 4  # one per damped bearing (3 AMBs, the inter-shaft one)
    z, rad, certified = sec.discs(speeds, 16)
    assert certified.all()
    dense = _eigenvalues(red, speeds)
    # The dense eigenvalues carry their own rounding (about 1e-11 of their modulus): widen the discs by that.
    inside = np.abs(dense[:, :, None] - z[:, None, :]) <= rad[:, None, :] + 1e-10 * np.abs(z[:, None, :])
    assert (inside.sum(axis=2) == 1).all() and (inside.sum(axis=1) == 1).all()
    lam, _ = sec.roots(speeds, 16)
    ref = script.kept(dense, 16)
    assert np.abs(lam - ref).max() <= 1e-10 * np.abs(ref).max()


def test_the_secular_certificate_refuses_unconverged_roots(script, paper_rotor):
    """Stopped after two Aberth steps, no speed is certified (the kept discs are too wide), though every disc still
    holds an eigenvalue; with the gyroscopic term's sign reversed the roots are another rotor's: certified for it,
    and far from this one's."""
    red = _reduce(paper_rotor, paper_rotor.K, 1e-10)
    speeds = np.linspace(0.0, 1500.0, 50)
    sym = script.Symmetric(red)
    z, rad, certified = script.Secular(sym).discs(speeds, 16, iters=2)
    assert not certified.any()
    dense = _eigenvalues(red, speeds)
    assert (np.min(np.abs(z[:, :, None] - dense[:, None, :]), axis=2) <= rad * (1 + 1e-9)).all()
    sym.G = -sym.G
    lam, certified = script.Secular(sym).roots(speeds, 16)
    ref = script.kept(dense, 16)
    assert certified.all() and np.abs(lam[1:] - ref[1:]).max() > 1e-2 * np.abs(ref).max()


def test_the_secular_prototype_needs_a_definite_stiffness(script, paper_rotor):
    red = _reduce(paper_rotor, paper_rotor.K, 1e-10)
    sym = script.Symmetric(red)
    sym.K = sym.K - 2 * np.linalg.eigvalsh(sym.K)[0] * np.eye(sym.m)
    with pytest.raises(ValueError, match="positive definite"):
        script.Secular(sym)


def test_the_secular_certificate_needs_disjoint_narrow_discs_above_the_kept_range(script):
    """Synthetic discs: one speed each that is certified, or not for one reason only."""
    z = np.array([-1 + 1j, -1 - 2j, -1 + 3j, -1 - 4j])
    tight = np.full(4, 1e-14)
    cases = {"certified": (z, tight, True),
             # |z[2] - z[3]| = 0.54 < 0.3 + 0.3; both above the kept range
             "two discs overlap": (np.array([-1 + 1j, -1 - 2j, -1 + 3j, -1.5 + 3.2j]),
                                   np.array([1e-14, 1e-14, 0.3, 0.3]), False),
             "a kept disc too wide": (z, np.array([1e-6, 1e-14, 1e-14, 1e-14]), False),
             "another disc reaches into the kept range": (np.array([-1 + 1j, -1 - 2j, -3 + 2.4j, -1 - 4j]),
                                                        np.array([1e-14, 1e-14, 0.5, 1e-14]), False)}
    for name, (zz, rr, want) in cases.items():
        assert bool(script.certify(zz[None], rr[None], 2)[0]) is want, name
