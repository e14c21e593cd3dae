"""Every number the paper states, recomputed: ``python -m msds reproduce [--quick] --out DIR``.

:func:`compute` runs every study once (one model: the calibrated preset under its stiffness reading,
:func:`msds.presets.paper_rotor.paper_stiffness`); :func:`rows` turns the results into the
reproduction table, one row per number or claim of the paper with our value and a verdict;
:func:`write` saves ``DIR/reproduction.json`` and one PNG per figure.  The book's reproduction
table is rendered from the same functions, so it cannot drift from the code.

Kinds of rows: ``calibrated`` (a target of :mod:`msds.calibration`: met or missed, never a
prediction), ``prediction`` (computed from the calibrated model, compared within the row's stated
tolerance), ``check`` (a qualitative claim, tested by the computation named in the row).
"""

from __future__ import annotations

import dataclasses
import json
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from . import _validate as v

__all__ = ["compute", "rows", "reproduction", "write", "PAPER", "LAMBDA_TOLERANCE", "SPEED_TOLERANCE",
           "POWER_LAW_DEVIATION"]

#: Relative tolerance under which a predicted lambda "agrees" with the paper's.
LAMBDA_TOLERANCE = 0.25
#: Relative tolerance under which a predicted speed "agrees" with the paper's 580 rad/s.
SPEED_TOLERANCE = 0.05
#: Fig. 7's "power-function relationship" holds for a reading of lambda (the table's criterion) when the power law
#: fitted on log-log axes is within this relative deviation of every degree's lambda.  The local slopes are reported
#: beside it, not judged: between neighbouring degrees 0.1 apart a 5 % scatter moves them by about 0.8.
POWER_LAW_DEVIATION = 0.1

#: The paper's numbers and claims: (key, figure, quantity, paper value, unit, kind).
PAPER = [
    ("pressure", "Fig. 3", "contact pressure at delta = 0.015 mm (Lamé, radial delta, radii)", None, "Pa", "check"),
    ("ki_grows", "Fig. 3", "K_i grows with delta over 0.005-0.02 mm", "increases", "-", "check"),
    ("peak", "Sec. 4.2, Fig. 4-6", "disc 1's run-up peak (largest radius of the trace)", 580.0, "rad/s",
     "calibrated"),
    ("crossing", "Sec. 4.2", "Campbell crossing of the mode behind the peak (its excitation line)", 580.0, "rad/s",
     "prediction"),
    ("bending", "Sec. 4.2", "the peak is the first-order bending mode (shaft strain-energy share > 0.5)", "bending",
     "-", "check"),
    ("fig4_inside", "Fig. 4", "the nominal run-up lies between the shaft-only and bonded bounds", "everywhere", "-",
     "check"),
    ("fig5_widest", "Fig. 5", "speed where the 60 % band (envelope) is widest", 580.0, "rad/s", "prediction"),
    ("fig6_grows", "Fig. 6", "the band widens as the uncertain degree grows (at the peak)", "grows", "-", "check"),
    ("fig6_below", "Fig. 6", "the band is concentrated below 1000 rad/s (share of its area)", "mostly", "-", "check"),
    ("fig7_lambda", "Fig. 7", "lambda on the peak at 90 % (the largest)", 0.05, "-", "calibrated"),
    ("fig7_power", "Fig. 7", "lambda grows like a power of the uncertain degree", "power law", "-", "check"),
    ("inner_dominates", "Sec. 4.3.1", "inner unbalance (discs 1-2) dominates outer (discs 3-4): Z ratio inner/outer",
     "much greater", "ratio", "check"),
    ("fig8a", "Fig. 8a", "lambda, discs 1-2, e = 2e-4 m", 0.043, "-", "prediction"),
    ("fig8b", "Fig. 8b", "lambda, discs 1-2, e = 2e-3 m", 0.044, "-", "prediction"),
    ("fig8c", "Fig. 8c", "lambda, discs 3-4, e = 2e-4 m", 0.049, "-", "prediction"),
    ("fig8d", "Fig. 8d", "lambda, discs 3-4, e = 2e-3 m", 0.049, "-", "prediction"),
    ("fig8_whirl", "Fig. 8", "the uncertain rotor whirls the same way as the deterministic one", "same", "-",
     "check"),
    ("fig9a", "Fig. 9a", "lambda, discs 1-3, r_u = 1.2", 0.044, "-", "prediction"),
    ("fig9b", "Fig. 9b", "lambda, discs 1-3, r_u = 1.4", 0.042, "-", "prediction"),
    ("fig9c", "Fig. 9c", "lambda, discs 1-3, r_u = 1.6", 0.043, "-", "prediction"),
    ("fig9_period", "Fig. 9", "the motion period decreases as r_u increases (1.2, 1.4, 1.6)", "decreases", "-",
     "check"),
]

#: Fig. 8 and 9 cases: (unbalanced discs, eccentricity m, speed ratio).
FIG8 = {"fig8a": (("disc1", "disc2"), 2e-4, 1.2), "fig8b": (("disc1", "disc2"), 2e-3, 1.2),
        "fig8c": (("disc3", "disc4"), 2e-4, 1.2), "fig8d": (("disc3", "disc4"), 2e-3, 1.2)}
FIG9 = {"fig9a": 1.2, "fig9b": 1.4, "fig9c": 1.6}


def _register_value(name):
    from .presets import load_preset

    return load_preset("paper")["assumptions"][name]["value"]


def _cache_key(quick):
    """A digest of everything the results depend on: the package's source, its presets, and ``quick``."""
    import hashlib

    root = Path(__file__).resolve().parent
    h = hashlib.sha256(f"quick={bool(quick)}".encode())
    for f in sorted(root.rglob("*")):
        if f.suffix in (".py", ".toml") and "__pycache__" not in f.parts:
            h.update(str(f.relative_to(root)).encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:20]


def compute(quick=False, progress=None, cache=None):
    """Run every study of the paper on the calibrated preset; returns a dict of results (SI units).

    ``quick`` shortens the run-ups to 0-800 rad/s and the degree sweep to 10/60/90 %.  ``cache`` (a
    folder; default the environment variable ``MSDS_CACHE_DIR``, unset: no cache) keeps the results
    of one computation keyed by a digest of the package's source and presets, so the book's pages
    that show them (the reproduction table, notebooks 03-06) compute them once per build.
    """
    import os
    import pickle

    cache = os.environ.get("MSDS_CACHE_DIR") if cache is None else cache
    if cache:
        path = Path(cache) / f"reproduce-{_cache_key(quick)}.pkl"
        path.parent.mkdir(parents=True, exist_ok=True)
        # One computation per cache entry, also when several processes ask at once (the book's pages run
        # in parallel, scripts/execute_book.py): the others wait on this lock, then read the file.
        with _locked(path.with_suffix(".lock")):
            if path.is_file():
                with path.open("rb") as fh:
                    return pickle.load(fh)
            d = _compute(quick, progress)
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            with tmp.open("wb") as fh:
                pickle.dump(d, fh)
            tmp.replace(path)  # atomic: a reader that does not lock sees all or nothing
            return d
    return _compute(quick, progress)


@contextmanager
def _locked(path):
    """An exclusive advisory lock on ``path`` (POSIX ``flock``; where there is none, no lock)."""
    try:
        import fcntl
    except ImportError:  # Windows: concurrent builds may compute twice, the atomic replace keeps files whole
        yield
        return
    with open(path, "a") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def _compute(quick, progress):
    from .calibration import FIG4
    from .fe import assemble
    from .fit import InterferenceFit, bending_stiffness, fit_state
    from .presets.paper_rotor import paper_model, paper_stiffness
    from .solvers import campbell, critical_speeds, modes
    from .solvers.harmonic import orbit_window, steady_state, unbalance_set
    from .solvers.participation import mode_behind
    from .solvers.runup import N_MODES, runup
    from .uncertainty import RotorProblem, interval_analysis, runup_bands

    say = progress or (lambda msg: None)
    d = {"quick": bool(quick)}
    st = paper_stiffness()
    opts = {k: x for k, x in st.items() if k != "stiffness_model"}
    # Fig. 3
    deltas = np.linspace(0.005e-3, 0.02e-3, 7 if quick else 31)
    fit = InterferenceFit(delta=deltas)
    d["fig3"] = {"delta": deltas, "literal": bending_stiffness(fit, "literal"),
                 "contracted": bending_stiffness(fit, "contracted"),
                 "pressure": float(fit_state(InterferenceFit(delta=1.5e-5)).contact_pressure)}
    # Fig. 4: nominal and the two bounds of Sec. 4.1
    speed_end = 800.0 if quick else FIG4["speed_end"]
    model = paper_model()
    runs = {}
    for name, kw in (("nominal", st), ("shaft", {"stiffness_model": "shaft"}),
                     ("bonded", {"stiffness_model": "bonded"}), ("contracted", {"stiffness_model": "contracted"})):
        rotor = assemble(model, **kw)
        runs[name] = runup(rotor, unbalance_set(rotor, FIG4["unbalance"], FIG4["eccentricity"]), speed_end=speed_end,
                           alpha=FIG4["alpha"], n_modes=N_MODES, cutoff=1e-9)
    d["fig4"] = runs
    say("Fig. 4 run-ups done")
    # The mode behind the peak, and its Campbell crossing
    rotor = assemble(model, **st)
    ub = unbalance_set(rotor, FIG4["unbalance"], FIG4["eccentricity"])
    peak_speed = float(runs["nominal"].peak_speed)
    mb = mode_behind(rotor, peak_speed, ub)
    cmp = campbell(rotor, np.linspace(0.0, 1500.0, 151), n_modes=16)
    crits = [c for c in critical_speeds(cmp, forward_only=True) if mb.excitation in getattr(c, "shafts", (c.excitation,))
             or c.excitation == mb.excitation]
    near = min(crits, key=lambda c: abs(c.frequency - mb.frequency)) if crits else None
    at_peak = modes(rotor, peak_speed)
    bending_forward = [f for f, w, s in zip(at_peak.natural_frequencies, at_peak.whirl, at_peak.shaft_energy_fraction)
                       if w == "forward" and s > 0.5]
    d["mode"] = {"behind": mb, "crossing": near, "campbell": cmp,
                 "lowest_forward_bending": float(min(bending_forward)) if bending_forward else None}
    # Fig. 5-7: one problem, every degree
    base = RotorProblem(response="runup", target="envelope", degree=0.6, unbalance=FIG4["unbalance"],
                        eccentricity=FIG4["eccentricity"], alpha=FIG4["alpha"], speed_end=speed_end)
    degrees = (0.1, 0.6, 0.9) if quick else tuple(np.round(np.arange(0.1, 0.91, 0.1), 2))
    sweep = {}
    for b in degrees:
        sweep[float(b)] = runup_bands(dataclasses.replace(base, degree=float(b)))
        say(f"degree {b:.0%} done")
    d["sweep"] = sweep
    # Fig. 8-9: steady state at 580 rad/s
    degree = float(_register_value("steady_uncertain_degree"))
    steady = RotorProblem(response="steady", degree=degree, speed=580.0)
    fig8 = {}
    for key, (discs, e, ru) in FIG8.items():
        pr = dataclasses.replace(steady, unbalance=discs, eccentricity=e, speed_ratio=ru)
        fig8[key] = {"interval": interval_analysis(pr, pr.r), "problem": pr}
    e9 = float(_register_value("fig9_eccentricity"))
    fig9 = {}
    for key, ru in FIG9.items():
        pr = dataclasses.replace(steady, unbalance=("disc1", "disc2", "disc3"), eccentricity=e9, speed_ratio=ru)
        fig9[key] = {"interval": interval_analysis(pr, pr.r), "problem": pr, "window": orbit_window(ru)}
    d["fig8"], d["fig9"] = fig8, fig9
    # Orbits of the deterministic rotor and of the box's vertices (whirl direction)
    from .uncertainty.intervals import vertices

    pr = fig8["fig8a"]["problem"]
    r8 = pr.rotor()
    orbits = steady_state(r8, 580.0, pr.unbalances(r8), factors=pr.factors(np.vstack([np.zeros(3), vertices(3)])),
                          disc=pr.disc)
    d["fig8_orbits"] = orbits
    say("Fig. 8-9 done")
    return d


def _turning(x, y):
    """Net rotation of an orbit, in turns (positive: counter-clockwise, i.e. forward with the +z spin)."""
    ang = np.unwrap(np.arctan2(y, x), axis=-1)
    return (ang[..., -1] - ang[..., 0]) / (2 * np.pi)


def _row(key, ours, verdict, model, note=""):
    base = next(p for p in PAPER if p[0] == key)
    return {"key": key, "figure": base[1], "quantity": base[2], "paper": base[3], "ours": ours, "unit": base[4],
            "kind": base[5], "verdict": verdict, "model": model, "note": note}


def _power_law(beta, lam):
    """The least-squares power law ``lam = a beta^p`` of the log-log points: ``(a, p, deviation, slopes)``, with the
    largest relative deviation of a point from it and the local slopes between neighbouring degrees."""
    p, c = np.polyfit(np.log(beta), np.log(lam), 1)
    a = float(np.exp(c))
    return a, float(p), float(np.max(np.abs(lam / (a * beta ** p) - 1))), np.diff(np.log(lam)) / np.diff(np.log(beta))


def _is_power_law(deviation):
    """Whether points follow one power law: the fitted law within :data:`POWER_LAW_DEVIATION` of each of them."""
    return bool(deviation <= POWER_LAW_DEVIATION)


def _bending_verdict(mode, lowest):
    """The Sec. 4.2 claim "the first-order bending mode" for the mode behind the peak (a ``ModeContribution``):
    bending when more than half its strain energy is in the shafts; first-order when it is also the lowest forward
    mode that is (``lowest``, rad/s, or None when there is none)."""
    if mode.shaft_energy_fraction <= 0.5:
        return "differs: the mode is bearing-dominated"
    if lowest is not None and mode.whirl == "forward" and abs(mode.frequency / lowest - 1) < 1e-6:
        return "agrees: the lowest forward bending mode"
    at = "" if lowest is None else f" (the lowest forward mode with a shaft share above 0.5 is at {lowest:.0f} rad/s)"
    return f"differs: a bending mode, but not the first-order one{at}"


def _lambda_verdict(ours, paper):
    rel = ours / paper - 1
    ok = abs(rel) <= LAMBDA_TOLERANCE
    return (f"agrees ({rel:+.0%}, tolerance ±{LAMBDA_TOLERANCE:.0%})" if ok else
            f"differs ({rel:+.0%}, beyond ±{LAMBDA_TOLERANCE:.0%})")


def _speed_verdict(speed):
    """``"agrees: ..."`` or ``"differs: ..."`` for a predicted speed against the paper's 580 rad/s.

    Every prediction's verdict starts with its word, so that the book can count the agreements."""
    from .calibration import TARGET_PEAK

    rel = speed / TARGET_PEAK - 1
    ok = abs(rel) <= SPEED_TOLERANCE
    return (f"agrees: {rel:+.1%} from {TARGET_PEAK:g} rad/s (within ±{SPEED_TOLERANCE:.0%})" if ok else
            f"differs: {rel:+.1%} from {TARGET_PEAK:g} rad/s (beyond ±{SPEED_TOLERANCE:.0%})")


def rows(d):
    """The reproduction table from :func:`compute`'s results: a list of dicts
    ``{key, figure, quantity, paper, ours, unit, kind, verdict, model, note}``."""
    from .calibration import TARGET_LAMBDA, TARGET_PEAK

    out = []
    reading = "preset (calibrated), Eq. (13) as printed"
    f3 = d["fig3"]
    out.append(_row("pressure", f3["pressure"], "textbook value (Shigley): 71 MPa", "Lamé, radial delta, radii"))
    g_lit, g_con = f3["literal"][-1] / f3["literal"][0] - 1, f3["contracted"][-1] / f3["contracted"][0] - 1
    out.append(_row("ki_grows", g_lit, "agrees for the printed formula only" if g_lit > 0 > g_con else
                    "check the readings", "Eq. (13) as printed", f"change of K_i over 0.005-0.02 mm; the consistent "
                    f"(contracted) section: {g_con:+.2%}"))
    nom = d["fig4"]["nominal"]
    ps = float(nom.peak_speed)
    miss = ps / TARGET_PEAK - 1
    out.append(_row("peak", ps, f"calibrated: target {'met' if abs(miss) <= 0.01 else 'MISSED'} ({miss:+.2%}, "
                    "tolerance ±1 %)", reading, "a target of the calibration, not a prediction"))
    mb, near = d["mode"]["behind"], d["mode"]["crossing"]
    if near is not None:
        out.append(_row("crossing", float(near.speed), _speed_verdict(near.speed),
                        reading, f"{mb.whirl} mode at {mb.frequency:.0f} rad/s driven by the {mb.excitation} shaft's "
                        f"unbalance ({mb.excitation_frequency:.0f} rad/s at the peak); the run-up peak lags the "
                        "crossing"))
    out.append(_row("bending", f"{mb.shaft_energy_fraction:.2f} shaft share (of which "
                    f"{mb.sleeve_energy_fraction:.2f} in the sleeves), damping ratio {mb.damping_ratio:.3f}, at "
                    f"{mb.frequency:.0f} rad/s", _bending_verdict(mb, d["mode"]["lowest_forward_bending"]), reading))
    runs = d["fig4"]
    from .solvers.runup import envelope

    env = {k: envelope(r).amplitude for k, r in runs.items()}
    lo, hi = np.minimum(env["shaft"], env["bonded"]), np.maximum(env["shaft"], env["bonded"])
    inside = float(np.mean((env["nominal"] >= lo * (1 - 1e-3)) & (env["nominal"] <= hi * (1 + 1e-3))))
    inside_c = float(np.mean((env["contracted"] >= lo * (1 - 1e-3)) & (env["contracted"] <= hi * (1 + 1e-3))))
    out.append(_row("fig4_inside", inside, "agrees" if inside > 0.99 else f"differs: inside at {inside:.0%} of the "
                    "revolutions", reading, f"share of the revolutions inside the band; the consistent model: "
                    f"{inside_c:.0%}"))
    sweep = d["sweep"]
    s60 = sweep[0.6] if 0.6 in sweep else sweep[min(sweep, key=lambda b: abs(b - 0.6))]
    width = s60["envelope"].upper - s60["envelope"].lower
    w_at = float(s60["speed"][np.argmax(width)])
    out.append(_row("fig5_widest", w_at, _speed_verdict(w_at), reading,
                    "absolute band width of the per-revolution envelope"))
    degs = np.array(sorted(sweep))
    pk_width = np.array([sweep[b]["peak"].upper - sweep[b]["peak"].lower for b in degs])
    grows = bool(np.all(np.diff(pk_width) > 0))
    out.append(_row("fig6_grows", "monotone" if grows else "not monotone", "agrees" if grows else "differs", reading,
                    "width of the bounds of the peak, degree by degree"))
    sp = s60["speed"]
    share = float(np.trapezoid(np.where(sp < 1000, width, 0.0), sp) / np.trapezoid(width, sp))
    out.append(_row("fig6_below", f"{share:.0%} of the 60 % band's area below 1000 rad/s",
                    "agrees" if share > 0.5 else "differs", reading))
    lam = np.array([sweep[b]["peak"].lambda_peak for b in degs])
    l90 = float(lam[-1])
    miss = l90 / TARGET_LAMBDA - 1
    last = sweep[degs[-1]]
    out.append(_row("fig7_lambda", l90, f"calibrated: target {'met' if abs(miss) <= 0.1 else 'MISSED'} ({miss:+.0%}, "
                    "tolerance ±10 %)", reading, "Eq. (22) on the peak amplitude (scanned bounds); the other readings "
                    f"of the same run-ups: peak of the envelope's bounds {last['envelope'].lambda_peak:.2%}, of "
                    f"x(t)'s {last['trace'].lambda_peak:.2%}; inclusion bounds on the peak "
                    f"{last['peak'].alternatives['inclusion']['lambda_peak']:.2%}"))
    law = {t: _power_law(degs, np.array([sweep[b][t].lambda_peak for b in degs])) for t in ("peak", "envelope", "trace")}
    a, p, dev, slopes = law["peak"]
    others = "; ".join(f"{t}'s reading: off by up to {law[t][2]:.0%}, local slopes {law[t][3].min():.2f} to "
                       f"{law[t][3].max():.2f}{'' if _is_power_law(law[t][2]) else ', not one'}"
                       for t in ("envelope", "trace"))
    out.append(_row("fig7_power", f"lambda = {a:.3f} beta^{p:.2f} (off by up to {dev:.0%}, local slopes "
                    f"{slopes.min():.2f} to {slopes.max():.2f})",
                    "agrees" if _is_power_law(dev) else "differs: not a single power law", reading,
                    f"a power law: the fit within {POWER_LAW_DEVIATION:.0%} of every degree's lambda; {others}"))
    z8 = {k: float(x["interval"].nominal) for k, x in d["fig8"].items()}
    ratio = z8["fig8a"] / z8["fig8c"]
    out.append(_row("inner_dominates", ratio, "agrees" if ratio > 3 else "differs",
                    reading, f"steady Z at 580 rad/s, e = 2e-4 m; outer/inner {1 / ratio:.2g}"))
    for key in FIG8:
        lam8 = float(d["fig8"][key]["interval"].lambda_peak)
        out.append(_row(key, lam8, _lambda_verdict(lam8, next(p for p in PAPER if p[0] == key)[3]), reading,
                        f"steady state at 580 rad/s, {d['fig8'][key]['problem'].degree:.0%} uncertain degree"))
    turns = _turning(d["fig8_orbits"].x, d["fig8_orbits"].y)
    same = bool(np.all(np.sign(turns) == np.sign(turns[0])))
    out.append(_row("fig8_whirl", f"{turns[0]:+.2f} turns per window (nominal); same sign at all 8 vertices: {same}",
                    "agrees" if same else "differs", reading, "discs 1-2, e = 2e-4 m"))
    for key in FIG9:
        lam9 = float(d["fig9"][key]["interval"].lambda_peak)
        out.append(_row(key, lam9, _lambda_verdict(lam9, next(p for p in PAPER if p[0] == key)[3]), reading,
                        "steady state at 580 rad/s, discs 1-3"))
    wins = [d["fig9"][k]["window"] for k in FIG9]
    beats = [1.0 / (ru - 1.0) for ru in FIG9.values()]
    dec = bool(np.all(np.diff(wins) < 0))
    out.append(_row("fig9_period", f"common period {', '.join(str(w) for w in wins)} inner revolutions; beat "
                    f"{', '.join(f'{b:.2f}' for b in beats)}",
                    "agrees" if dec else f"differs: the orbit's exact period is {', '.join(str(w) for w in wins)} inner "
                    "revolutions, not decreasing; only the beat 1/(r_u - 1), the ring's lobes, decreases", reading))
    return out


def reproduction(quick=False, progress=None):
    """``(rows, data)``: :func:`rows` of :func:`compute`."""
    d = compute(quick=quick, progress=progress)
    return rows(d), d


def _plots(d, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from . import plotting

    files = []

    def save(fig, name):
        fig.tight_layout()
        p = out / f"{name}.png"
        fig.savefig(p, dpi=110, metadata={"Software": None})
        plt.close(fig)
        files.append(p)

    f3 = d["fig3"]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(f3["delta"] * 1e3, f3["literal"], label="Eq. (13) as printed")
    ax.set_xlabel("δ (mm)"); ax.set_ylabel("K_i (N m²)"); ax.legend(); save(fig, "fig3")  # noqa: E702
    gap = float(_register_value("amb_air_gap"))
    fig, ax = plt.subplots(figsize=(9, 4))
    plotting.runup_trace(d["fig4"]["nominal"], ax=ax, anchor=580.0, air_gap=None)
    save(fig, "fig4")
    s = d["sweep"]
    b60 = s[min(s, key=lambda b: abs(b - 0.6))]
    fig, ax = plt.subplots(figsize=(9, 4))
    plotting.interval_band(b60["speed"], b60["envelope"].lower, b60["envelope"].upper, b60["envelope"].nominal, ax=ax)
    ax.axvline(580.0, color="tab:green", ls="--", lw=0.8)
    ax.set_ylabel("disc 1 envelope (µm)"); save(fig, "fig5")  # noqa: E702
    fig, ax = plt.subplots(figsize=(9, 4))
    cmap = plt.get_cmap("viridis")
    for k, b in enumerate(sorted(s, reverse=True)):
        ax.fill_between(s[b]["speed"], s[b]["envelope"].lower * 1e6, s[b]["envelope"].upper * 1e6,
                        color=cmap(k / len(s)), alpha=0.6, label=f"{b:.0%}")
    ax.set_xlabel("ω_L (rad/s)"); ax.set_ylabel("disc 1 envelope (µm)"); ax.legend(fontsize=7, ncol=3)  # noqa: E702
    save(fig, "fig6")
    degs = np.array(sorted(s))
    fig, ax = plt.subplots(figsize=(5.5, 3.5))
    ax.plot(degs * 100, [s[b]["peak"].lambda_peak * 100 for b in degs], "o-", label="the peak amplitude")
    ax.plot(degs * 100, [s[b]["envelope"].lambda_peak * 100 for b in degs], "s--", label="peak of the envelope's bounds")
    ax.plot(degs * 100, [s[b]["trace"].lambda_peak * 100 for b in degs], "^:", label="peak of x(t)'s bounds")
    ax.axhline(5, color="tab:red", ls=":", label="paper: close to 5 %")
    ax.set_xlabel("uncertain degree (%)"); ax.set_ylabel("λ (%)"); ax.legend(fontsize=8); save(fig, "fig7")  # noqa: E702
    for key, cases in (("fig8", d["fig8"]), ("fig9", d["fig9"])):
        fig, ax = plt.subplots(figsize=(6, 3.5))
        names = list(cases)
        ours = [cases[n]["interval"].lambda_peak * 100 for n in names]
        paper = [next(p for p in PAPER if p[0] == n)[3] * 100 for n in names]
        x = np.arange(len(names))
        ax.bar(x - 0.2, paper, 0.4, label="paper")
        ax.bar(x + 0.2, ours, 0.4, label="msds")
        ax.set_xticks(x, [n.replace("fig", "Fig. ") for n in names])
        ax.set_ylabel("λ (%)"); ax.legend(fontsize=8); save(fig, key)  # noqa: E702
    del gap
    return files


def _jsonable_rows(rs):
    return [{k: (float(x) if isinstance(x, (np.floating, float)) else x) for k, x in r.items()} for r in rs]


def write(out, quick=False, progress=None):
    """Compute everything and write ``out/reproduction.json`` and ``out/fig*.png``; returns the rows."""
    out = Path(out)
    if str(out) == "" or str(out) == ".":
        raise v.ParameterError("--out must name a folder for the figures, got an empty path")
    if out.exists() and not out.is_dir():
        raise v.ParameterError(f"--out must be a folder, got the file {str(out)!r}")
    out.mkdir(parents=True, exist_ok=True)
    rs, d = reproduction(quick=quick, progress=progress)
    (out / "reproduction.json").write_text(json.dumps(_jsonable_rows(rs), indent=1) + "\n")
    _plots(d, out)
    return rs
