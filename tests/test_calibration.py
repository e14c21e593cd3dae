"""The calibration, the mode behind a peak, the identifiability study and the reproduction table.

The calibration's full run (about an hour) is not repeated here; the register's values are checked
against both targets (the quick re-run the issue asks for), the search's building blocks are tested
on their own, and its record is checked to agree with the register.
"""

import json

import numpy as np
import pytest

from msds import _validate as v
from msds.calibration import (CALIBRATED, TARGET_LAMBDA, TARGET_PEAK, check, from_unit, screen, to_unit,
                              write_register)
from msds.presets import load_preset
from msds.presets.paper_rotor import paper_model


@pytest.fixture(scope="module")
def register_check():
    """The quick re-run of the calibration's targets with the register's values (about 8 s), shared."""
    return check()


def test_register_values_meet_both_targets(register_check):
    """The quick re-run: disc 1's run-up peak within 1 % of 580 rad/s and lambda(90 %) within 10 % of 5 %."""
    out = register_check
    assert out["success"]
    assert abs(out["peak_speed"] / TARGET_PEAK - 1) <= 0.01
    assert abs(out["lambda_peak"] / TARGET_LAMBDA - 1) <= 0.1


def test_check_reports_failure_off_target():
    """The same check on a model far from the calibration (stiffer AMBs: the peak moves) says so."""
    reg = load_preset()["assumptions"]
    values = {k: reg[k]["value"] for k in CALIBRATED}
    values["amb_kp"] = 4.0
    out = check(values)
    assert not out["success"] and abs(out["peak_speed"] / TARGET_PEAK - 1) > 0.01


def test_unit_cube_maps_to_feasible_layouts_and_back():
    """Every point of the unit cube is a valid model (the layout polytope), and to_unit inverts from_unit."""
    rng = np.random.default_rng(3)
    for u in rng.uniform(0, 1, (40, len(CALIBRATED))):
        p = from_unit(u)
        reg = load_preset()["assumptions"]
        for k in CALIBRATED:  # inside the register's ranges
            lo, hi = reg[k]["range"]
            assert lo - 1e-12 <= p[k] <= hi + 1e-12, (k, p[k])
        try:
            paper_model(p)
        except v.ParameterError as exc:  # only the AMB gain may be too small for the negative stiffness
            assert "too small to overcome the negative stiffness" in str(exc)
        np.testing.assert_allclose(to_unit(p), u, atol=1e-12)


def test_screen_is_seeded():
    a, b = screen(8, 5), screen(8, 5)
    assert [x["values"] for x in a] == [x["values"] for x in b] and len(a) > 0
    assert all(set(x) >= {"u", "values", "steady_speed", "kept"} for x in a)


def test_write_register_changes_only_the_value_lines(tmp_path):
    from importlib import resources

    src = resources.files("msds.presets").joinpath("paper.toml").read_text()
    p = tmp_path / "paper.toml"
    p.write_text(src)
    text = write_register({"amb_kp": 2.5, "z_disc1": 0.07}, p)
    changed = [(a, b) for a, b in zip(src.splitlines(), text.splitlines()) if a != b]
    assert len(changed) == 2 and all(a.startswith("value = ") for a, _ in changed)
    assert "value = 2.5" in text and "value = 0.07" in text
    with pytest.raises(v.ParameterError, match=r"amb_kp = 9\.0 is outside its register range \[1\.3, 4\.0\]"):
        write_register({"amb_kp": 9.0}, p)


def test_the_record_agrees_with_the_register():
    """The committed record of the calibration run produced the register's values (to their 6 digits)."""
    from msds.presets import calibration_record

    rec = calibration_record()
    reg = load_preset()["assumptions"]
    assert rec["success"]
    for k in CALIBRATED:
        assert reg[k]["value"] == pytest.approx(rec["values"][k], rel=1e-5), k
    assert rec["settings"]["seed"] == 2 and rec["candidates"]


# ---- the calibration's logic on toy problems (no rotor: the targets are known functions of the coordinates)


def _toy_targets(peak=lambda u: TARGET_PEAK * (1 + 0.1 * (u["amb_kp"] - 0.5)),
                 lam=lambda u: TARGET_LAMBDA * (1 + 0.5 * (u["amb_kd"] - 0.5))):
    """evaluate / runup_peak of a toy whose peak speed depends on amb_kp's unit coordinate only and lambda on amb_kd's:
    both targets are met exactly at 0.5, and the peak within 1 % exactly when |u_kp - 0.5| <= 0.1."""
    def coords(p):
        return dict(zip(CALIBRATED, to_unit(p)))

    def evaluate(p, *, n_modes=None):
        u = coords(p)
        s, la = peak(u), lam(u)
        return {"peak_speed": s, "peak_amplitude": 1e-5, "lambda_peak": la,
                "objective": ((s / TARGET_PEAK - 1) / 0.01) ** 2 + ((la / TARGET_LAMBDA - 1) / 0.1) ** 2}

    return evaluate, lambda p, *, n_modes=None: (evaluate(p)["peak_speed"], 1e-5)


def _toy_screen(points):
    def screen(n, seed, **kw):
        out = []
        for kp, kd in points:
            u = np.full(len(CALIBRATED), 0.5)
            u[CALIBRATED.index("amb_kp")], u[CALIBRATED.index("amb_kd")] = kp, kd
            out.append({"u": u.tolist(), "values": from_unit(u), "steady_speed": TARGET_PEAK,
                        "steady_amplitude": 1e-5, "kept": True})
        return out

    return screen


def test_calibrate_refines_a_toy_onto_both_targets(monkeypatch):
    """Screened points 3 % off the peak target (u_kp = 0.2, 0.8: within the 5 % run-up window, 17 rad/s of the
    30 rad/s ranking one); the refinement of (kp, kd) must reach u_kp within 0.1 of 0.5 (the 1 % band), report the
    targets of the values it returns, and leave every other parameter at the best screened point's."""
    import msds.calibration as cal

    evaluate, runup_peak = _toy_targets()
    monkeypatch.setattr(cal, "evaluate", evaluate)
    monkeypatch.setattr(cal, "runup_peak", runup_peak)
    monkeypatch.setattr(cal, "screen", _toy_screen([(0.2, 0.3), (0.8, 0.7)]))
    res = cal.calibrate(n_screen=2, refine=("amb_kp", "amb_kd"), max_refine=80)
    u = dict(zip(CALIBRATED, to_unit(res.values)))
    assert res.success and abs(u["amb_kp"] - 0.5) <= 0.1
    again = evaluate(res.values)
    assert (res.peak_speed, res.lambda_peak) == pytest.approx((again["peak_speed"], again["lambda_peak"]), rel=1e-9)
    for k in CALIBRATED:
        if k not in ("amb_kp", "amb_kd"):
            assert u[k] == pytest.approx(0.5, abs=1e-9), k  # both screened points have 0.5 there
    assert len(res.candidates) == 2


def test_calibrate_refines_from_the_best_screened_point(monkeypatch):
    """The refinement starts at the best ranked point (u_kp = 0.5, u_kd = 0.1: the peak met, lambda 20 % low, J = 4)
    and can only improve on it: with just the initial simplex (3 evaluations) the result's J is at most 4.  The
    point with the two coordinates swapped has J = 16 (peak 4 % off) and its simplex no better."""
    import msds.calibration as cal

    evaluate, runup_peak = _toy_targets()
    monkeypatch.setattr(cal, "evaluate", evaluate)
    monkeypatch.setattr(cal, "runup_peak", runup_peak)
    monkeypatch.setattr(cal, "screen", _toy_screen([(0.8, 0.5), (0.5, 0.1)]))
    res = cal.calibrate(n_screen=2, refine=("amb_kp", "amb_kd"), max_refine=3)
    assert evaluate(res.values)["objective"] <= 4.0 + 1e-9


def test_calibrate_reports_failure_when_a_target_is_out_of_reach(monkeypatch):
    """The same toy with lambda 50 % above its target everywhere: the peak is met, success must still be false."""
    import msds.calibration as cal

    evaluate, runup_peak = _toy_targets(lam=lambda u: 1.5 * TARGET_LAMBDA)
    monkeypatch.setattr(cal, "evaluate", evaluate)
    monkeypatch.setattr(cal, "runup_peak", runup_peak)
    monkeypatch.setattr(cal, "screen", _toy_screen([(0.45, 0.5)]))
    res = cal.calibrate(n_screen=1, refine=("amb_kp",), max_refine=20)
    assert abs(res.peak_speed / TARGET_PEAK - 1) <= 0.01 and not res.success


@pytest.mark.parametrize("peak, lam, ok", [(1.0, 1.0, True), (1.009, 1.09, True), (1.02, 1.0, False),
                                           (1.0, 1.15, False), (0.97, 0.8, False)])
def test_check_needs_both_targets_within_their_tolerances(monkeypatch, peak, lam, ok):
    """check()'s verdict from given targets (relative to 580 rad/s and 5 %; tolerances 1 % and 10 %)."""
    import msds.calibration as cal

    monkeypatch.setattr(cal, "evaluate", lambda p, *, n_modes=None: {"peak_speed": peak * TARGET_PEAK,
                                                                      "lambda_peak": lam * TARGET_LAMBDA})
    assert check({})["success"] is ok


def test_objective_is_the_documented_sum_of_squares():
    """J = (dw / (w* tol_w))^2 + (dl / (l* tol_l))^2 with tol_w = 1 %, tol_l = 10 %: one tolerance off is J = 1."""
    from msds.calibration import _objective

    assert _objective(TARGET_PEAK, TARGET_LAMBDA) == 0.0
    assert _objective(1.01 * TARGET_PEAK, TARGET_LAMBDA) == pytest.approx(1.0, rel=1e-9)
    assert _objective(TARGET_PEAK, 0.9 * TARGET_LAMBDA) == pytest.approx(1.0, rel=1e-9)
    assert _objective(0.98 * TARGET_PEAK, 1.1 * TARGET_LAMBDA) == pytest.approx(5.0, rel=1e-9)


def test_steady_screen_reads_disc_1(monkeypatch):
    """steady_peak measures disc 1: on a toy whose disc 1 sits on a shaft of its own, not coupled to the unbalanced
    discs 2 and 3, that response is exactly zero (block-diagonal system), and no resonance is found."""
    import msds.calibration as cal
    from msds.fe import assemble
    from msds.parameters import Disc, LinearBearing, RotorModel, Shaft

    nodes = tuple(np.linspace(0.0, 0.6, 4))
    model = RotorModel((Shaft("a", nodes, 0.01), Shaft("b", nodes, 0.01)),
                       (Disc("disc1", "a", 1, 2.0, 0.01, 0.02), Disc("disc2", "b", 1, 2.0, 0.01, 0.02),
                        Disc("disc3", "b", 2, 2.0, 0.01, 0.02)),
                       bearings=tuple(LinearBearing(f"{s}{n}", s, n, 1e6, 1e6, 20.0, 20.0)
                                      for s in "ab" for n in (0, 3)))
    monkeypatch.setattr(cal, "_rotor", lambda p: assemble(model))
    speed, size, maxima = cal.steady_peak({})
    assert size == 0.0 and maxima == []


# ---- the mode behind a peak


def test_modal_contributions_add_up_to_the_harmonic_response(preset_rotor):
    from msds.solvers.harmonic import harmonic_response, unbalance_set
    from msds.solvers.participation import contributions

    ub = unbalance_set(preset_rotor, ("disc2", "disc3"), 2e-5)
    _, terms = contributions(preset_rotor, 577.0, ub)
    resp = harmonic_response(preset_rotor, [577.0], ub)
    ix, iy = preset_rotor.disc_dofs[0]
    for s, (Om, c) in terms.items():
        Q = resp[s][1][0]
        assert c.sum() == pytest.approx(0.5 * (Q[ix] + 1j * Q[iy]), rel=1e-8)


def test_mode_behind_a_jeffcott_resonance():
    """A disc on a massless-ish shaft: the mode behind the response near its critical is that one forward mode."""
    from msds.fe import assemble
    from msds.parameters import Disc, LinearBearing, RotorModel, Shaft
    from msds.solvers import modes
    from msds.solvers.harmonic import Unbalance
    from msds.solvers.participation import mode_behind

    sh = Shaft("s", tuple(np.linspace(0, 0.8, 5)), 0.01, 0.0)
    model = RotorModel((sh,), (Disc("d", "s", 2, 12.0, 0.05, 0.1),),
                       bearings=(LinearBearing("a", "s", 0, 5e6, 5e6, 50.0, 50.0),
                                 LinearBearing("b", "s", 4, 5e6, 5e6, 50.0, 50.0)))
    r = assemble(model)
    wn = modes(r, 0.0, n_modes=1).natural_frequencies[0]
    mb = mode_behind(r, wn, [Unbalance("d", 12.0, 1e-5)])
    assert mb.whirl == "forward" and mb.frequency == pytest.approx(wn, rel=0.02)
    assert mb.shaft_energy_fraction > 0.5 and mb.share == pytest.approx(1.0, abs=0.05)



def test_mode_behind_a_jeffcott_off_resonance_has_the_closed_form_share():
    """A point-mass disc mid-span on a nearly massless shaft: its forward amplitude is F / (m (i W - lam)(i W - lam*)),
    two modal terms, and the forward mode lam's share of it is |i W - lam*| / |lam - lam*| (about 0.75 at half the
    critical, 1.5 at twice it, where the other term cancels part of it).  lam is rebuilt from the reported frequency and damping ratio
    (w_d = w_n sqrt(1 - zeta^2)); within 1e-4, the shaft's own mass (1e-5 of the disc's) and modes.  The mode's
    shape is a forward circle (Y = -i X at every node, unit largest), symmetric about the disc."""
    from msds.fe import assemble
    from msds.parameters import Disc, LinearBearing, Material, RotorModel, Shaft
    from msds.solvers.harmonic import unbalance_set
    from msds.solvers.participation import mode_behind

    k, c = 5e5, 300.0
    sh = Shaft("s", (0.0, 0.25, 0.5), 0.01, 0.0, Material(rho=1.0))
    r = assemble(RotorModel((sh,), (Disc("d", "s", 1, 10.0, 0.0, 0.0),),
                            bearings=(LinearBearing("a", "s", 0, k, k, c, c), LinearBearing("b", "s", 2, k, k, c, c))))
    ub = unbalance_set(r, ("d",), 1e-4)
    wd = mode_behind(r, 100.0, ub).frequency
    for speed in (0.5 * wd, 2.0 * wd):
        mb = mode_behind(r, speed, ub)
        assert mb.whirl == "forward" and mb.frequency == pytest.approx(wd, rel=1e-6)  # the shaft's tiny gyroscopics
        z = mb.damping_ratio
        lam = mb.frequency / np.sqrt(1 - z * z) * (-z + 1j * np.sqrt(1 - z * z))
        assert mb.share == pytest.approx(abs(1j * speed - lam.conjugate()) / abs(lam - lam.conjugate()), rel=1e-4)
        np.testing.assert_allclose(mb.shape[:, 1], -1j * mb.shape[:, 0], atol=1e-12)
        np.testing.assert_allclose(mb.shape[0], mb.shape[2], atol=1e-9)
        assert np.abs(mb.shape).max() == pytest.approx(1.0, rel=1e-12)
    assert mode_behind(r, 2.0 * wd, ub).share > 1.5  # the cancelling term is large far from the critical


def test_sleeve_energy_fraction_is_the_frequency_sensitivity(preset_rotor):
    """Rayleigh: for a lightly damped mode of a rotor hardly turning (1 rad/s, no gyroscopic split), scaling every
    sleeve stiffness by s changes w^2 by phi^H K_sl phi / phi^H K phi per unit ln s: the sleeve energy fraction
    is d ln w^2 / d ln s, here by central differences of the modal solver at s = 1 +/- 1e-5, with the sleeve
    factors at 1 and away from it.  Within 1e-3: zeta^2 ~ 1e-5 and the difference error are far below it."""
    from msds.solvers import modes
    from msds.solvers.harmonic import unbalance_set
    from msds.solvers.participation import mode_behind

    ub = unbalance_set(preset_rotor, ("disc2", "disc3"), 2e-5)
    h = 1e-5
    for f in (np.ones(3), np.array([1.3, 0.8, 1.1])):
        mb = mode_behind(preset_rotor, 1.0, ub, factors=f)
        w2 = []
        for s in (1 + h, 1 - h):
            m = modes(preset_rotor, 1.0, factors=s * f)
            w2.append(m.natural_frequencies[np.argmin(np.abs(m.natural_frequencies - mb.frequency))] ** 2)
        assert mb.sleeve_energy_fraction == pytest.approx(np.log(w2[0] / w2[1]) / (2 * h), rel=1e-3)


def test_the_preset_peak_is_a_forward_bending_mode(preset_rotor, register_check):
    from msds.solvers.harmonic import unbalance_set
    from msds.solvers.participation import mode_behind

    mb = mode_behind(preset_rotor, register_check["peak_speed"], unbalance_set(preset_rotor, ("disc2", "disc3"), 2e-5))
    assert mb.whirl == "forward" and mb.excitation == "inner" and mb.shaft_energy_fraction > 0.5
    assert mb.frequency < TARGET_PEAK  # the run-up peak lags the mode behind it
    assert 0 < mb.sleeve_energy_fraction < mb.shaft_energy_fraction


# ---- identifiability


def test_sensitivity_ranks_a_planted_dependence():
    from msds.identifiability import sensitivity

    reg = load_preset()["assumptions"]
    base = {k: reg[k]["value"] for k in CALIBRATED}
    rng = np.random.default_rng(0)
    rows = []
    for _ in range(12):
        u = rng.uniform(0, 1, len(CALIBRATED))
        vals = from_unit(u)
        rows.append({"values": vals, "lambda_90": 0.01 + 0.05 * to_unit(vals)[CALIBRATED.index("amb_kd")]})
    s = sensitivity(rows, ["lambda_90"])["lambda_90"]
    assert s["amb_kd"] == pytest.approx(1.0) and max(abs(x) for k, x in s.items() if k != "amb_kd") < 0.9
    with pytest.raises(v.ParameterError, match="at least 3 models"):
        sensitivity(rows[:2], ["lambda_90"])
    del base


def test_study_keeps_the_models_inside_the_peak_window(monkeypatch):
    """study keeps, in input order, the models whose peak lies within peak_window (relative) of 580 rad/s: with a toy
    evaluate_model, peaks of 0 %, +1.7 %, -3.4 % and +2.9 % off at a 3 % window keep the first, second and fourth."""
    import msds.identifiability as ident

    monkeypatch.setattr(ident, "evaluate_model", lambda values, *, n_modes=None: {"peak_speed": values["w"],
                                                                                 "lambda_90": 0.05})
    rows = ident.study([{"values": {"w": w}} for w in (580.0, 590.0, 560.0, 597.0)], peak_window=0.03)
    assert [r["values"]["w"] for r in rows] == [580.0, 590.0, 597.0]
    assert rows[0] == {"values": {"w": 580.0}, "peak_speed": 580.0, "lambda_90": 0.05}


def test_stored_identifiability_table_is_this_code_s():
    """A regression check of the stored table (book/data/identifiability.json, from `python -m msds
    identifiability`): one of its rows recomputed now gives the same numbers."""
    from pathlib import Path

    from msds.identifiability import QUANTITIES, evaluate_model

    table = json.loads((Path(__file__).resolve().parent.parent / "book" / "data" / "identifiability.json").read_text())
    assert len(table["rows"]) >= 3
    row = table["rows"][0]
    again = evaluate_model(row["values"])
    for q in QUANTITIES:  # every one: each Fig. 8-9 case has its own discs, eccentricity and speed ratio
        assert again[q] == pytest.approx(row[q], rel=1e-6), q


# ---- the reproduction table


def test_lambda_verdict_uses_the_stated_tolerance():
    """A predicted lambda agrees with the paper's within LAMBDA_TOLERANCE (25 %): 0.05 against 0.043 is +16 %,
    0.06 is +40 %, 0.03 is -30 %."""
    from msds.reproduce import LAMBDA_TOLERANCE, _lambda_verdict

    assert LAMBDA_TOLERANCE == 0.25
    assert _lambda_verdict(0.05, 0.043).startswith("agrees (+16%")
    assert _lambda_verdict(0.06, 0.043).startswith("differs (+40%")
    assert _lambda_verdict(0.03, 0.043).startswith("differs (-30%")


def test_speed_verdict_starts_with_its_word_and_uses_the_stated_tolerance():
    """A predicted speed agrees with the paper's 580 rad/s within SPEED_TOLERANCE (5 %), and the verdict starts with
    "agrees" or "differs" (the book counts the agreements by that word): 600 rad/s is +3.4 %, 531 rad/s -8.4 %."""
    from msds.reproduce import SPEED_TOLERANCE, _speed_verdict

    assert SPEED_TOLERANCE == 0.05
    assert _speed_verdict(600.0) == "agrees: +3.4% from 580 rad/s (within ±5%)"
    assert _speed_verdict(531.0) == "differs: -8.4% from 580 rad/s (beyond ±5%)"
    assert _speed_verdict(580.0 * 1.049).startswith("agrees") and _speed_verdict(580.0 * 0.949).startswith("differs")


def test_power_law_criterion_is_the_fit_s_deviation():
    """Fig. 7's power-law row: an exact power law passes, and one with 5 % scatter; a law whose local slope falls from
    2.4 to 0.45 (like the envelope's reading in ch. 4, whose fit is off by 17 %) does not, nor one with a 25 % kink at
    the top; the fitted exponent and prefactor are the law's."""
    from msds.reproduce import POWER_LAW_DEVIATION, _is_power_law, _power_law

    assert POWER_LAW_DEVIATION == 0.1
    beta = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9])
    a, p, dev, slopes = _power_law(beta, 0.05 * beta ** 1.3)
    assert (a, p) == (pytest.approx(0.05, rel=1e-12), pytest.approx(1.3, rel=1e-12)) and dev < 1e-12
    np.testing.assert_allclose(slopes, 1.3, rtol=1e-12)
    assert _is_power_law(dev)
    scatter = 1 + 0.05 * np.cos(np.arange(beta.size) * 2.0)
    assert _is_power_law(_power_law(beta, 0.05 * beta * scatter)[2])
    bent = 0.05 * np.exp(np.cumsum(np.r_[0.0, np.array([1.1, 1.5, 2.4, 1.4, 1.2, 1.0, 0.75, 0.45]) *
                                     np.diff(np.log(beta))]))
    dev_b = _power_law(beta, bent)[2]
    assert 0.1 < dev_b < 0.2 and not _is_power_law(dev_b)
    dev_k = _power_law(beta, 0.05 * beta * np.where(beta > 0.85, 1.25, 1.0))[2]
    assert dev_k > POWER_LAW_DEVIATION and not _is_power_law(dev_k)


def test_bending_verdict_names_the_first_order_mode():
    """The Sec. 4.2 row: a bending mode that is the lowest forward one agrees; a higher one differs and names the
    lowest (the preset's case: 533 against 348 rad/s); a bearing-dominated mode differs; a backward one is not
    first-order."""
    from types import SimpleNamespace

    from msds.reproduce import _bending_verdict

    mode = SimpleNamespace(shaft_energy_fraction=0.79, whirl="forward", frequency=533.2)
    assert _bending_verdict(mode, 533.2) == "agrees: the lowest forward bending mode"
    assert _bending_verdict(mode, 348.4) == ("differs: a bending mode, but not the first-order one (the lowest forward "
                                             "mode with a shaft share above 0.5 is at 348 rad/s)")
    assert _bending_verdict(SimpleNamespace(shaft_energy_fraction=0.3, whirl="forward", frequency=533.2), 348.4) == (
        "differs: the mode is bearing-dominated")
    assert _bending_verdict(SimpleNamespace(shaft_energy_fraction=0.79, whirl="backward", frequency=348.4),
                            348.4).startswith("differs: a bending mode")
    assert _bending_verdict(mode, None) == "differs: a bending mode, but not the first-order one"
