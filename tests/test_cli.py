"""Command line: JSON on stdout, one-line errors with exit status 2."""

import json

import pytest

from cli_helpers import assert_usage_error, run, run_process

from test_fit import shigley_pressure


def test_stiffness_json_matches_textbook_for_echoed_inputs():
    r = run_process("stiffness", "--delta", "1.5e-5", "--json")  # the real entry point once; in-process elsewhere
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    i = out["inputs"]
    for key in ("delta", "reading", "shaft_inner_radius", "shaft_outer_radius", "sleeve_outer_radius",
                "E_shaft", "nu_shaft", "E_sleeve", "nu_sleeve"):
        assert key in i
    P = shigley_pressure(i["delta"], i["shaft_inner_radius"], i["shaft_outer_radius"], i["sleeve_outer_radius"],
                         i["E_shaft"], i["nu_shaft"], i["E_sleeve"], i["nu_sleeve"])
    assert out["contact_pressure"] == pytest.approx(P, rel=1e-12)
    assert out["u_outer"] < 0 and out["u_inner"] < 0
    assert out["models"]["literal"]["dimensionally_consistent"] is False
    assert out["models"]["shaft"]["dimensionally_consistent"] is True
    assert out["models"]["shaft"]["K_i"] == pytest.approx(3504.84, rel=1e-5)


def test_diametral_and_sleeve_options():
    r = json.loads(run("stiffness", "--delta", "3e-5", "--reading", "diametral", "--sleeve-outer-radius", "0.025",
                       "--json").stdout)
    assert r["inputs"]["radial_interference"] == pytest.approx(1.5e-5)
    P = shigley_pressure(1.5e-5, 0.0075, 0.0125, 0.025, 2.1e11, 0.3, 2.1e11, 0.3)
    assert r["contact_pressure"] == pytest.approx(P, rel=1e-12)


def test_human_text_goes_to_stderr_only_without_json():
    r = run("stiffness", "--delta", "1e-5")
    assert r.returncode == 0 and r.stdout == "" and "contact pressure" in r.stderr


@pytest.mark.parametrize("args,needle", [
    (["stiffness", "--delta", "0"], "delta"),
    (["stiffness", "--delta", "-1e-5"], "delta"),
    (["stiffness", "--delta", "1e-5", "--sleeve-outer-radius", "0.012"], "sleeve_outer_radius"),
    (["stiffness", "--delta", "1e-5", "--nu-shaft", "0.5"], "--nu-shaft"),
    (["stiffness", "--delta", "1e-5", "--nu-sleeve", "-1.2"], "--nu-sleeve"),
    (["stiffness", "--delta", "1e-5", "--E-shaft", "0"], "--E-shaft"),
    (["stiffness", "--delta", "1e-5", "--E-sleeve", "-2e11"], "--E-sleeve"),
    (["stiffness", "--delta", "x"], "--delta"),
    (["stiffness", "--delta", "1e-5", "--reading", "both"], "--reading"),
    (["stiffness"], "--delta"),
    (["nonsense"], "nonsense"),
])
def test_bad_input_exits_2_with_one_line(args, needle):
    assert_usage_error(run(*args), needle)
