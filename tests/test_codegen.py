"""Generated code: up to date, deterministic, equal to the SymPy expressions, batched like looped."""

import inspect
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from msds.generated import beam_element as gb
from msds.generated import interference_fit as gf
from msds.symbolic import beam_element as sb
from msds.symbolic import codegen
from msds.symbolic import interference_fit as sf

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def generated():
    """One in-process generation (about 8 s), shared: under this process's own hash seed."""
    return codegen.generate()


def test_checked_in_code_is_up_to_date(generated):
    assert codegen.differences(generated, ROOT / "msds" / "generated") == ([], [])


def test_check_fails_on_stale_code(generated, tmp_path, monkeypatch, capsys):
    """--check exits 1 naming an edited, a missing and an extra file, and 0 once they are mended."""
    monkeypatch.setattr(codegen, "generate", lambda: generated)  # main's logic, without regenerating
    for name, src in generated.items():
        (tmp_path / name).write_text(src)
    assert codegen.main(["--check", "--out", str(tmp_path)]) == 0
    (tmp_path / "beam_element.py").write_text(generated["beam_element.py"] + "# edited\n")
    (tmp_path / "rotating_fit.py").unlink()
    (tmp_path / "leftover.py").write_text("")
    assert codegen.main(["--check", "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert "stale: " in err and "beam_element.py" in err and "rotating_fit.py" in err
    assert "not generated: " in err and "leftover.py" in err
    (tmp_path / "beam_element.py").write_text(generated["beam_element.py"])
    (tmp_path / "rotating_fit.py").write_text(generated["rotating_fit.py"])
    (tmp_path / "leftover.py").unlink()
    assert codegen.main(["--check", "--out", str(tmp_path)]) == 0


def test_output_independent_of_hash_seed(generated, tmp_path):
    """The command line under a fixed hash seed writes the same bytes as the in-process generation under this
    process's (random, unless PYTHONHASHSEED is set) seed, and as the checked-in files."""
    env = dict(os.environ, PYTHONHASHSEED="0" if os.environ.get("PYTHONHASHSEED") != "0" else "12345")
    r = subprocess.run([sys.executable, "-m", "msds.symbolic.codegen", "--out", str(tmp_path)], cwd=ROOT,
                       env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in tmp_path.glob("*.py")) == sorted(generated)
    for name, src in generated.items():
        assert (tmp_path / name).read_text() == src, name
    for p in (ROOT / "msds" / "generated").glob("*.py"):
        assert (tmp_path / p.name).read_bytes() == p.read_bytes(), p.name


def test_header_says_generated():
    for p in (ROOT / "msds" / "generated").glob("*.py"):
        assert "Do not edit" in p.read_text().splitlines()[0]


RNG = np.random.default_rng(20240133)


@pytest.mark.parametrize("name,key,arg", [
    ("shaft_stiffness", "K", "EI"),
    ("shaft_translational_mass", "M_T", "mu"),
    ("shaft_rotary_inertia", "M_R", "rId"),
    ("shaft_gyroscopic", "G", "rIp"),
])
def test_element_matrices_match_sympy(name, key, arg):
    s = sb.symbols()
    mats = sb.element_matrices()
    for _ in range(5):
        L, p = RNG.uniform(0.01, 1.0), RNG.uniform(0.1, 1e4)
        ref = np.array(mats[key].subs({s["L"]: L, s[arg]: p}), dtype=float)
        got = getattr(gb, name)(L, p)
        np.testing.assert_allclose(got, ref, rtol=1e-13, atol=1e-13 * np.abs(ref).max())


def _fit_point():
    return dict(delta=RNG.uniform(1e-6, 3e-5), a=RNG.uniform(0.0, 0.01), b=RNG.uniform(0.011, 0.02),
                c=RNG.uniform(0.021, 0.05), E1=RNG.uniform(1e11, 2.2e11), nu1=RNG.uniform(0.2, 0.35),
                E2=RNG.uniform(1e11, 2.2e11), nu2=RNG.uniform(0.2, 0.35), eta=RNG.uniform(0, 1))


@pytest.mark.parametrize("model", ["shaft", "sleeve", "bonded", "partial", "contracted", "literal",
                                   "literal_pi4", "prestress"])
def test_stiffness_functions_match_sympy(model):
    s = sf.symbols()
    expr = sf.stiffness_coefficients()[model]
    f = getattr(gf, f"stiffness_{model}")
    for _ in range(5):
        pt = _fit_point()
        ref = float(expr.subs({s[k]: val for k, val in pt.items()}))
        got = f(**{k: pt[k] for k in inspect.signature(f).parameters})
        assert got == pytest.approx(ref, rel=1e-11)


def test_pressure_and_fields_match_sympy():
    s = sf.symbols()
    P = sf.contact_pressure()
    sig_r, sig_t, u = sf.shaft_fields()
    for _ in range(5):
        pt = _fit_point()
        subs = {s[k]: val for k, val in pt.items()}
        Pn = gf.contact_pressure(**{k: pt[k] for k in ("delta", "a", "b", "c", "E1", "nu1", "E2", "nu2")})
        assert Pn == pytest.approx(float(P.subs(subs)), rel=1e-12)
        r = RNG.uniform(pt["a"] + 1e-4, pt["b"])
        subs.update({s["P"]: Pn, s["r"]: r})
        assert gf.shaft_radial_stress(pt["a"], pt["b"], Pn, r) == pytest.approx(float(sig_r.subs(subs)), rel=1e-12)
        assert gf.shaft_hoop_stress(pt["a"], pt["b"], Pn, r) == pytest.approx(float(sig_t.subs(subs)), rel=1e-12)
        assert gf.shaft_radial_displacement(pt["a"], pt["b"], pt["E1"], pt["nu1"], Pn, r) == pytest.approx(
            float(u.subs(subs)), rel=1e-12)


def test_batched_equals_looped():
    L = RNG.uniform(0.05, 0.3, size=(3, 4))
    EI = RNG.uniform(1e3, 1e5, size=(4,))
    batch = gb.shaft_stiffness(L, EI)
    assert batch.shape == (3, 4, 8, 8)
    for i in range(3):
        for j in range(4):
            np.testing.assert_allclose(batch[i, j], gb.shaft_stiffness(L[i, j], EI[j]), rtol=1e-15, atol=0)
    deltas = RNG.uniform(5e-6, 2e-5, size=7)
    args = dict(a=0.0075, b=0.0125, c=0.03, E1=2.1e11, nu1=0.3, E2=2.1e11, nu2=0.3)
    kb = gf.stiffness_literal(deltas, **args)
    assert kb.shape == (7,)
    np.testing.assert_allclose(kb, [gf.stiffness_literal(d, **args) for d in deltas], rtol=1e-14, atol=0)
