"""Every bad input gets one clear line: exit status 2, one stderr line naming the parameter (or the file
and its TOML key), no traceback, no warning before it, nothing on stdout.

Most probes run ``msds.cli.main`` in-process (a subprocess costs a second of imports each); a few run
``python -m msds`` for real, to see the whole stderr, warnings included.
"""

import json
import math

import re

import numpy as np
import pytest

from cli_helpers import assert_usage_error, run, run_process
from rotors import single_shaft_toml

from msds._validate import ParameterError
from msds.cli import MAX_DOFS, _emit, main
from msds.model_file import dump_model


@pytest.fixture(scope="module")
def files(tmp_path_factory, paper_model):
    d = tmp_path_factory.mktemp("inputs")
    text = dump_model(paper_model)
    (d / "paper.toml").write_text(text)
    (d / "latin.toml").write_bytes(b"name = 'caf\xe9'\n")
    (d / "deep.toml").write_text("a = " + "[" * 3000 + "]" * 3000 + "\n")
    (d / "typo.toml").write_text(text.replace("mass =", "mas =", 1))
    (d / "string.toml").write_text(text.replace("mass = ", "mass = 'a' #", 1))
    head, first_disc = text.split("[[disc]]", 1)  # disc[0]'s node index becomes a boolean
    (d / "bool.toml").write_text(head + "[[disc]]" + re.sub(r"node = \d+\n", "node = true\n", first_disc, count=1))
    (d / "ones.toml").write_text(dump_model(paper_model.with_speed_ratio(1.0)))
    (d / "one.toml").write_text(single_shaft_toml())
    (d / "big.toml").write_text(single_shaft_toml().replace("[0.0, 0.25, 0.5, 0.75, 1.0]",
                                                            str([float(z) for z in np.linspace(0, 1, MAX_DOFS // 4 + 1)])))
    (d / "bad.csv").write_bytes(b"\xff\xfe1,2\n")
    (d / "long.csv").write_text("1.0\n" * 10_001)
    (d / "folder.npz").mkdir()
    (d / "afile").write_text("not a folder")
    (d / "list.json").write_text("[1, 2]")
    (d / "novalues.json").write_text('{"candidates": [{"x": 1}]}')
    return d


PROBES = [
    # stiffness: physical ranges (the 1e80 sleeve gave NaN in the JSON)
    ("stiffness --delta 1e-5 --sleeve-outer-radius 1e80 --json", "--sleeve-outer-radius (m) must be in (0.0, 10.0]"),
    ("stiffness --delta 1e300", "--delta (m) must be in (0.0, 0.01], got 1e+300"),
    ("stiffness --delta nan", "--delta (m) must be finite, got nan"),
    ("stiffness --delta 1e-5 --E-shaft 1e300", "--E-shaft (Pa) must be in (0.0, 10000000000000.0]"),
    ("stiffness --delta 1e-5 --eta 2", "--eta must be in [0.0, 1.0], got 2.0"),
    # steady / runup: ranges, discs, files
    ("steady --speed 200 --eccentricity 1e300 --json", "--eccentricity (m) must be in [0.0, 1.0], got 1e+300"),
    ("steady --speed 1e300", "--speed (rad/s) must be in (0.0, 100000.0], got 1e+300"),
    ("steady --speed 200 --disc nope", "--disc: unknown disc 'nope' (discs: disc1, disc2, disc3, disc4)"),
    ("steady --speed 200 --unbalance ,", "--unbalance must name at least one disc"),
    ("steady --speed 200 --speed-ratio 1e300", "--speed-ratio must be in (0.0, 100.0], got 1e+300"),
    ("steady --speed 200 --model {d}/latin.toml", "model file '{d}/latin.toml': not UTF-8 text (byte 0xe9 at offset 11)"),
    ("steady --speed 200 --model {d}/deep.toml", "{d}/deep.toml: nested too deeply to parse"),
    ("steady --speed 200 --model {d}/typo.toml", "{d}/typo.toml: disc[0].mas: unknown key (did you mean 'mass'?)"),
    ("steady --speed 200 --model {d}/string.toml", "{d}/string.toml: disc[0].mass: must be a number, got a string"),
    ("steady --speed 200 --model {d}/bool.toml", "{d}/bool.toml: disc[0].node: must be an integer node index"),
    ("steady --speed 200 --model {d}/missing.toml", "model file '{d}/missing.toml' does not exist"),
    ("steady --speed 200 --model {d}", "model file '{d}' is not a file"),
    ("steady --speed 200 --model {d}/big.toml", f"--model {{d}}/big.toml: the model would have {MAX_DOFS + 4} DOFs"),
    ("steady --speed 200 --model {d}/ones.toml --speed-ratio 1.3", "--speed-ratio is ambiguous for this model"),
    ("steady --speed 200 --samples {d}/bad.csv", "--samples {d}/bad.csv: not UTF-8 text"),
    ("steady --speed 200 --samples {d}/long.csv --factors-file", "--samples {d}/long.csv: more than 10000 rows"),
    ("steady --speed 200 --samples {d}", "--samples '{d}' is not a file"),
    ("steady --speed 200 --samples {d}/paper.toml", "--samples {d}/paper.toml: line 1 is not comma-separated numbers"),
    ("steady --speed 200 --stiffness-factor 1e300", "--stiffness-factor must be in (0.0, 1000000.0]"),
    ("steady --speed 200 --delta 1", "--delta (m) must be in (0.0, 0.01], got 1.0"),
    ("steady --speed 200 --delta 1e-5,2e-5,1", "--delta (m) must be in (0.0, 0.01], got 1.0 (first offending element of "
                                              "an array of shape (3,))"),
    ("runup --revolutions inf", "--revolutions must be finite, got inf"),
    ("runup --speed-start 500 --speed-end 500", "--speed-end must be > --speed-start=500.0, got 500.0"),
    ("runup --alpha 1e300", "--alpha (rad/s^2) must be in (0.0, 1000000.0], got 1e+300"),
    ("runup --speed-end 1e300", "--speed-end (rad/s) must be in [0.0, 100000.0], got 1e+300"),
    ("runup --alpha 1e-3", "runup: 1.5e+06 s of run-up in steps of at most 0.000698 s needs at least 2,148,591,732 time "
                           "steps, more than --max-steps 1,000,000; raise --alpha, lower --speed-end, or raise --max-steps"),
    ("runup --method etd --alpha 1e-3", "runup: 1.5e+06 s of run-up in steps of 0.000291 s needs at least 5,156,620,157 "
                                        "time steps, more than --max-steps 1,000,000"),
    ("runup --max-memory 0.001", "runup: 4,642 time steps needs about 0.00404 GiB"),
    ("runup --method etd --max-memory 0.001", "runup: 16,117 time steps needs about 0.01"),
    ("runup --subdivide 64", f"--subdivide 64: the model would have 2568 DOFs, more than the {MAX_DOFS}"),
    ("runup --subdivide 65", "--subdivide must be in [1, 64], got 65"),
    ("runup --model {d}/one.toml --delta 1e-5", "--delta: the model has no AMB sleeves"),
    # interval
    ("interval steady --uncertainty 0.5 --unbalance ,", "--unbalance must name at least one disc, got ','"),
    ("interval runup --uncertainty 0.5 --unbalance ,", "--unbalance must name at least one disc, got ','"),
    ("interval steady --uncertainty 0.5 --order 20", "interval: the study needs 9,262 deterministic solves (21^3 + 1), "
                                                     "more than --max-solves 2000"),
    ("interval steady --uncertainty 0.5 --max-solves 100", "the study needs 126 deterministic solves (5^3 + 1)"),
    ("interval steady --uncertainty 0.5 --grid sparse --level 6 --max-solves 100", "(level 6 in 3 variables)"),
    ("interval runup --uncertainty 0.5 --order 8 --speed-end 5000", "interval runup: 51,578 time steps for 730 "
                                                                    "samples needs about 7.59 GiB, more than --max-memory 2 GiB"),
    ("interval runup --uncertainty 0.5 --order 8 --speed-end 5000 --method etd", "interval runup: 114,592 time steps "
                                                                    "for 730 samples needs about 3.19 GiB"),
    ("interval steady --uncertainty 0.5 --speed-ratio 1e300", "--speed-ratio must be in (0.0, 100.0], got 1e+300"),
    ("interval steady --uncertainty 0.5 --eccentricity 0", "--eccentricity (m) must be in (0.0, 1.0], got 0.0"),
    ("interval steady --uncertainty 0.5 --disc nope", "--disc: unknown disc 'nope'"),
    ("interval runup --uncertainty 0.5 --alpha 1e300", "--alpha (rad/s^2) must be in (0.0, 1000000.0]"),
    ("interval steady --uncertainty 0.5 --order 0", "--order must be in [1, 63], got 0"),
    ("interval steady --uncertainty 0.5 --level 3", "--level needs --grid sparse"),
    ("interval steady --uncertainty 0.5 --grid sparse --level 0", "--level must be in [1, 6], got 0"),
    # identifiability: the candidates file and --out are checked before the study
    ("identifiability --candidates {d}/paper.toml --out {d}/t.json", "--candidates: '{d}/paper.toml' is not JSON"),
    ("identifiability --candidates {d}/list.json --out {d}/t.json", "must hold an object with a \"candidates\" list"),
    ("identifiability --candidates {d}/novalues.json --out {d}/t.json", "candidates[0] must be an object with \"values\""),
    ("identifiability --out {d}/afile/t.json", "--out: the folder '{d}/afile' does not exist"),
    # model / modes / reproduce
    ("model --matrices {d}/folder.npz", "--matrices: '{d}/folder.npz' is a folder, not a file"),
    ("model --matrices {d}/afile/m.npz", "--matrices: folder '{d}/afile' does not exist"),
    ("model --matrices /proc/msds.npz", "--matrices: cannot write '/proc/msds.npz'"),
    ("modes --speeds 0:1e300:5", "--speeds STOP (rad/s) must be in [0.0, 100000.0], got 1e+300"),
    ("reproduce --out {d}/afile", "--out '{d}/afile': '{d}/afile' is a file, not a folder"),
    ("reproduce --out {d}/afile/sub", "--out '{d}/afile/sub': '{d}/afile' is a file, so no folder can be made"),
]


@pytest.mark.parametrize("cmd,needle", PROBES, ids=[c for c, _ in PROBES])
def test_bad_input_gives_one_line(cmd, needle, files, capsys):
    argv = [a.format(d=files) for a in cmd.split()]
    assert main(argv) == 2
    out, err = capsys.readouterr()
    lines = err.splitlines()
    assert out == "" and len(lines) == 1, err
    assert lines[0].startswith("python -m msds: error: ") and needle.format(d=files) in lines[0], lines[0]


@pytest.mark.parametrize("argv,needle", [
    (["reproduce", "--out", ""], "--out must name a folder, got ''"),
    (["reproduce", "--out", "  "], "--out must name a folder, got '  '"),
    (["interval", "steady", "--uncertainty", "0.5", "--unbalance", ""], "--unbalance must name at least one disc"),
    (["runup", "--unbalance", ""], "--unbalance must name at least one disc"),
])
def test_empty_arguments(argv, needle, capsys):
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1 and needle in err, err


def test_a_real_process_prints_one_line_and_no_warning(tmp_path):
    """Here the whole stderr is seen: a singular model (a shaft of radius 1e-200) reaches the solver."""
    p = tmp_path / "thin.toml"
    p.write_text(single_shaft_toml().replace("outer_radius = 0.02\n", "outer_radius = 1e-200\n", 1))
    assert_usage_error(run_process("steady", "--speed", "100", "--model", str(p)), "the model's equations are singular")
    assert_usage_error(run_process("stiffness", "--delta", "1e-5", "--sleeve-outer-radius", "1e80", "--json"),
                       "--sleeve-outer-radius")


def test_warnings_are_errors_inside_a_command_even_outside_pytest():
    """pytest turns RuntimeWarnings into errors itself (pyproject.toml); a plain interpreter does not, so the
    command's own filter is checked in one."""
    import subprocess
    import sys

    code = ("import warnings, numpy as np, msds.cli as c\n"
            "c._run_stiffness = lambda ns: (warnings.warn('lost precision', RuntimeWarning), np.float64(1e300) * 1e300)\n"
            "raise SystemExit(c.main(['stiffness', '--delta', '1e-5']))\n")
    r = subprocess.run([sys.executable, "-W", "default", "-c", code], capture_output=True, text=True)
    assert r.returncode == 2 and r.stdout == "", r.stderr
    assert r.stderr.count("\n") == 1 and "lost precision" in r.stderr and "Warning" not in r.stderr.split(":")[0]


def test_floating_point_trouble_is_an_error_not_a_warning(capsys, monkeypatch):
    """Inside a command NumPy's warnings are errors: an overflow ends as the one line, with the command line."""
    import msds.cli as cli

    def overflow(ns):
        np.array([1e300]) * 1e300

    monkeypatch.setattr(cli, "_run_stiffness", overflow)
    assert main(["stiffness", "--delta", "1e-5", "--json"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1
    assert "a computation left the floating-point range (overflow encountered in multiply)" in err
    assert "stiffness --delta 1e-5 --json" in err

    def warns(ns):
        import warnings
        warnings.warn("lost precision", RuntimeWarning)

    monkeypatch.setattr(cli, "_run_stiffness", warns)
    assert main(["stiffness", "--delta", "1e-5"]) == 2
    assert "lost precision" in capsys.readouterr().err


@pytest.mark.parametrize("exc,needle", [
    (MemoryError(), "not enough memory"), (RecursionError(), "nested too deeply"),
    (OverflowError("math range error"), "math range error"),
    (PermissionError(13, "Permission denied", "/x/y"), "/x/y: Permission denied"),
    (UnicodeDecodeError("utf-8", b"\xff", 0, 1, "invalid start byte"), "not valid text"),
])
def test_every_input_failure_class_is_one_line(exc, needle, capsys, monkeypatch):
    import msds.cli as cli

    def boom(ns):
        raise exc

    monkeypatch.setattr(cli, "_run_stiffness", boom)
    assert main(["stiffness", "--delta", "1e-5"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1 and needle in err, err


def test_a_bug_is_not_disguised_as_bad_input(monkeypatch):
    """An IndexError is ours, not the user's: it propagates (a traceback) rather than exit 2."""
    import msds.cli as cli

    monkeypatch.setattr(cli, "_run_stiffness", lambda ns: [][1])
    with pytest.raises(IndexError):
        main(["stiffness", "--delta", "1e-5"])


@pytest.mark.parametrize("payload,path", [
    ({"a": 1.0, "b": [1.0, float("nan")]}, "b[1]"), ({"x": {"y": np.array([[1.0, np.inf]])}}, "x.y[0, 1]"),
    ({"lambda": float("-inf")}, "lambda"), ([{"ours": np.float64("nan")}], "[0].ours"),
])
def test_json_never_holds_nan_or_infinity(payload, path, capsys):
    import re

    with pytest.raises(ParameterError, match=f"the result {re.escape(path)} is .* not a finite number"):
        _emit(payload, True, "text")
    assert capsys.readouterr().out == ""
    _emit({"a": [1.0, 2.5], "n": None, "s": "x"}, True, "text")
    assert json.loads(capsys.readouterr().out) == {"a": [1.0, 2.5], "n": None, "s": "x"}


def test_work_guards_report_their_estimate():
    """The run-up estimate is the solver's own step rule: the paper case's steps, exactly as the run takes them
    (the uniform march, whose step and memory rules are simple to state)."""
    from msds.cli import _runup_work
    from msds.fe import assemble
    from msds.presets.paper_rotor import paper_model, paper_stiffness

    rotor = assemble(paper_model(), **paper_stiffness())
    steps, nbytes, t_end, dt = _runup_work(rotor, 0.0, 1500.0, 500.0, 1, method="etd")
    assert t_end == 3.0 and dt == pytest.approx(t_end / steps, rel=1e-12)
    assert dt <= 2 * math.pi / (1800 * 12) * (1 + 1e-12)  # at least 12 steps per period of the top frequency
    assert 1e6 < nbytes < 1e8
    assert _runup_work(rotor, 0.0, 1500.0, 500.0, 101, method="etd")[1] - nbytes == 8.0 * steps * 5 * 100  # histories
    r = json.loads(run("runup", "--method", "etd", "--json").stdout)
    assert r["steps"] == steps and r["dt"] == pytest.approx(dt, rel=1e-12)  # the solver took the estimated steps
    from msds.uncertainty import n_evaluations, sparse_points

    assert n_evaluations(3, order=20) == 9262 and n_evaluations(1, order=4) == 6
    assert n_evaluations(3, grid="sparse", level=2) == len(sparse_points(3, 2)) + 1
    from msds.uncertainty import interval_analysis

    with pytest.raises(ParameterError, match="needs 9262 deterministic solves, more than max_evaluations=2000"):
        interval_analysis(lambda x: x[:, 0], 3, order=20)


@pytest.mark.parametrize("method", ["rk4", "etd", "etd-bands"])
def test_work_estimate_follows_the_method(method):
    """The pre-check takes the grid of the march the run will use: its steps are the solver's, and its memory
    covers the solver's own output trace (the dense output's points for etd-bands, not the step count)."""
    from msds.cli import _runup_work
    from msds.fe import assemble
    from msds.presets.paper_rotor import paper_model, paper_stiffness
    from msds.solvers.harmonic import unbalance_set
    from msds.solvers.runup import DEFAULT_METHOD, min_steps, runup

    rotor = assemble(paper_model(), **paper_stiffness())
    steps, nbytes, t_end, _ = _runup_work(rotor, 0.0, 400.0, 500.0, 1, method=method)
    res = runup(rotor, unbalance_set(rotor, ("disc1",), 1e-4), speed_end=400.0, method=method, cutoff=1e-9)
    assert steps == res.steps
    # Per extra sample at least its x, y trace and (etd-bands) the 6 values per step the dense output reads.
    extra = _runup_work(rotor, 0.0, 400.0, 500.0, 101, method=method)[1] - nbytes
    assert extra >= 100 * (16 * res.t.size + (48 * (res.steps + 1) if method == "etd-bands" else 0))
    assert min_steps(rotor, speed_start=0.0, alpha=500.0, t_end=t_end, method=method) <= steps
    uniform = _runup_work(rotor, 0.0, 400.0, 500.0, 1, method="etd")[0]
    assert {"rk4": steps > 2 * uniform, "etd": steps == uniform, "etd-bands": steps < uniform}[method]
    assert _runup_work(rotor, 0.0, 400.0, 500.0, 1)[0] == _runup_work(rotor, 0.0, 400.0, 500.0, 1,
                                                                      method=DEFAULT_METHOD)[0]


def test_max_steps_refuses_an_rk4_run_the_default_rule_would_let_through():
    """--max-steps between the default march's steps and RK4's: the RK4 run is refused before it starts."""
    from msds.cli import _runup_work
    from msds.fe import assemble
    from msds.presets.paper_rotor import paper_model, paper_stiffness

    rotor = assemble(paper_model(), **paper_stiffness())
    etd = _runup_work(rotor, 0.0, 1500.0, 500.0, 1)[0]
    rk4 = _runup_work(rotor, 0.0, 1500.0, 500.0, 1, method="rk4")[0]
    assert rk4 > 2 * etd
    limit = str((etd + rk4) // 2)
    assert_usage_error(run("runup", "--method", "rk4", "--max-steps", limit, "--json"), "--max-steps")
