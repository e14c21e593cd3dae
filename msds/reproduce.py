"""Every number the paper states, recomputed: ``python -m msds reproduce [--quick] --out DIR``.

:func:`reproduction` returns a list of rows ``{figure, quantity, paper, ours, unit, model}`` and
the data behind each figure; :func:`write` saves ``DIR/reproduction.json`` and one PNG per figure.
The book's reproduction table is rendered from :func:`reproduction`, so it cannot drift from the code.

The default reading for Fig. 5-9 is the one that reproduces the paper's magnitudes: three
independent fits at 60 % mapped through Eq. (13) as printed (``literal``, pi/64); the consistent
``contracted`` model is reported beside it.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np

from . import _validate as v

__all__ = ["reproduction", "write", "PAPER"]

#: The paper's numbers: (figure, quantity, value, unit).
PAPER = [
    ("Fig. 3", "contact pressure at delta = 0.015 mm (textbook, NOTES.md)", None, "Pa"),
    ("Fig. 3", "K_i grows with delta over 0.005-0.02 mm", "increases", "-"),
    ("Sec. 4.2", "first-order bending resonance of disc 1", 580.0, "rad/s"),
    ("Fig. 4", "nominal response enveloped by the shaft-only and bonded bounds", "yes", "-"),
    ("Fig. 5", "speed where the 60 % band is widest (the resonance near 580 rad/s)", 580.0, "rad/s"),
    ("Sec. 4.3.1", "disc 1: inner unbalance (discs 1-2) dominates outer (discs 3-4), amplitude ratio", "much greater",
     "-"),
    ("Fig. 7", "largest lambda over uncertain degrees 10-90 %", 0.05, "-"),
    ("Fig. 7", "lambda grows like a power of the uncertain degree", "power law", "-"),
    ("Fig. 8a", "lambda, discs 1-2, e = 2e-4 m", 0.043, "-"),
    ("Fig. 8b", "lambda, discs 1-2, e = 2e-3 m", 0.044, "-"),
    ("Fig. 8c", "lambda, discs 3-4, e = 2e-4 m", 0.049, "-"),
    ("Fig. 8d", "lambda, discs 3-4, e = 2e-3 m", 0.049, "-"),
    ("Fig. 9a", "lambda, r_u = 1.2", 0.044, "-"),
    ("Fig. 9b", "lambda, r_u = 1.4", 0.042, "-"),
    ("Fig. 9c", "lambda, r_u = 1.6", 0.043, "-"),
]


def _row(figure, quantity, paper, ours, unit, model):
    return {"figure": figure, "quantity": quantity, "paper": paper, "ours": ours, "unit": unit, "model": model}


def reproduction(quick=False):
    """Recompute every number of :data:`PAPER`.

    Returns
    -------
    (rows, data)
        ``rows`` as in :data:`PAPER` with ``ours`` and ``model`` filled in; ``data`` the curves per figure.
    """
    from .calibration import critical_near
    from .fe import assemble
    from .fit import InterferenceFit, bending_stiffness, fit_state
    from .presets.paper_rotor import paper_model
    from .solvers.harmonic import unbalance_set
    from .solvers.runup import envelope, runup
    from .uncertainty import RotorProblem, interval_analysis

    rows, data = [], {}
    # Fig. 3
    fit = InterferenceFit(delta=1.5e-5)
    rows.append(_row("Fig. 3", PAPER[0][1], None, float(fit_state(fit).contact_pressure), "Pa",
                     "Lame, radial delta, radii (Shigley)"))
    deltas = np.linspace(0.005e-3, 0.02e-3, 7 if quick else 31)
    f = InterferenceFit(delta=deltas)
    lit, con = bending_stiffness(f, "literal"), bending_stiffness(f, "contracted")
    data["fig3"] = {"delta": deltas, "literal": lit, "contracted": con}
    rows.append(_row("Fig. 3", PAPER[1][1], "increases", f"literal: {lit[-1] / lit[0] - 1:+.1%}; "
                     f"consistent: {con[-1] / con[0] - 1:+.2%}", "-", "literal (pi/64) vs contracted"))
    # Anchor
    wc, share, _ = critical_near(None, speeds=np.linspace(0, 1200, 61 if quick else 241))
    rows.append(_row("Sec. 4.2", PAPER[2][1], 580.0, float(wc), "rad/s",
                     f"calibrated preset; shaft strain-energy share {share:.2f} (bending if > 0.5)"))
    # Fig. 4
    model = paper_model()
    speed_end = 700.0 if quick else 1500.0
    curves = {}
    for name, kw in (("shaft", dict(stiffness_model="shaft")), ("bonded", dict(stiffness_model="bonded")),
                     ("contracted", dict(stiffness_model="contracted", interference=[1.5e-5] * 3)),
                     ("literal", dict(stiffness_model="literal", interference=[1.5e-5] * 3))):
        rotor = assemble(model, **kw)
        res = runup(rotor, unbalance_set(rotor, ("disc2", "disc3"), 2e-5), speed_end=speed_end, alpha=500.0)
        c, a = envelope(res, speed_ratio=1.2, n_points=150 if quick else 300)
        curves[name] = a
    data["fig4"] = {"speed": c, **curves}
    lo, hi = np.minimum(curves["shaft"], curves["bonded"]), np.maximum(curves["shaft"], curves["bonded"])
    inside = {k: float(np.mean((curves[k] >= lo * (1 - 1e-3)) & (curves[k] <= hi * (1 + 1e-3))))
              for k in ("contracted", "literal")}
    rows.append(_row("Fig. 4", PAPER[3][1], "yes", f"contracted: {inside['contracted']:.0%} of speeds; "
                     f"literal: {inside['literal']:.0%}", "-", "run-up, alpha = 500, r_u = 1.2"))
    # Fig. 5-7
    base = RotorProblem(response="runup", variables="fits", degree=0.6, stiffness_model="literal",
                        speed_end=speed_end, n_points=150 if quick else 300)
    fig5 = interval_analysis(base, 3)
    degrees = (0.1, 0.5, 0.9) if quick else tuple(np.round(np.arange(0.1, 0.91, 0.1), 2))
    sweep = {b: interval_analysis(dataclasses.replace(base, degree=float(b)), 3) for b in degrees}
    b = np.array(degrees)
    lp = np.array([sweep[x].lambda_peak for x in degrees])
    p, a = np.polyfit(np.log(b), np.log(lp), 1)
    data["fig5"] = {"speed": base.axis(), "nominal": fig5.nominal, "lower": fig5.lower, "upper": fig5.upper}
    data["fig6"] = {"speed": base.axis(), **{f"{x:.1f}": (sweep[x].lower, sweep[x].upper) for x in degrees}}
    data["fig7"] = {"degree": b, "lambda_peak": lp, "lambda_max": np.array([sweep[x].lambda_max for x in degrees])}
    width = fig5.upper - fig5.lower
    wl, sl, _ = critical_near(None, speeds=np.linspace(0, 1200, 61 if quick else 241), stiffness_model="literal")
    rows.append(_row("Fig. 5", PAPER[4][1], 580.0, float(base.axis()[np.argmax(width)]), "rad/s",
                     "literal, 3 fits at 60 %, widest absolute band; the preset is calibrated with the consistent "
                     f"model, and the literal formula's 15x softer sleeve spans move the critical near 580 to "
                     f"{wl:.0f} rad/s"))
    rows.append(_row("Fig. 7", PAPER[6][1], 0.05, float(lp.max()), "-",
                     "literal, 3 fits; lambda on the peak (pointwise max: "
                     f"{max(s.lambda_max for s in sweep.values()):.1%})"))
    rows.append(_row("Fig. 7", PAPER[7][1], "power law", f"lambda = {np.exp(a):.3f} beta^{p:.2f}", "-",
                     "literal, 3 fits, lambda on the peak"))
    # Fig. 8
    steady = RotorProblem(response="steady", variables="fits", degree=0.6, stiffness_model="literal", speed=580.0)
    data["fig8"] = {}
    for (fig, q, val, unit), (discs, e) in zip(PAPER[8:12], ((("disc1", "disc2"), 2e-4), (("disc1", "disc2"), 2e-3),
                                                             (("disc3", "disc4"), 2e-4), (("disc3", "disc4"), 2e-3))):
        pr = dataclasses.replace(steady, unbalance=discs, eccentricity=e)
        res = interval_analysis(pr, 3)
        cons = interval_analysis(dataclasses.replace(pr, stiffness_model="contracted"), 3).lambda_peak
        data["fig8"][fig] = float(res.lambda_peak)
        data.setdefault("fig8_Z", {})[fig] = float(res.nominal)
        rows.append(_row(fig, q, val, float(res.lambda_peak), unit,
                         f"literal, 3 fits at 60 %, 580 rad/s (contracted: {cons:.3%})"))
    z = data["fig8_Z"]
    rows.insert(5, _row("Sec. 4.3.1", PAPER[5][1], "much greater", float(z["Fig. 8a"] / z["Fig. 8c"]), "-",
                        "steady 580 rad/s, e = 2e-4 m, Z(discs 1-2) / Z(discs 3-4)"))
    # Fig. 9
    data["fig9"] = {}
    for (fig, q, val, unit), ru in zip(PAPER[12:15], (1.2, 1.4, 1.6)):
        pr = dataclasses.replace(steady, unbalance=("disc1", "disc2", "disc3"), eccentricity=2e-4, speed_ratio=ru)
        lam = float(interval_analysis(pr, 3).lambda_peak)
        data["fig9"][fig] = lam
        rows.append(_row(fig, q, val, lam, unit, "literal, 3 fits at 60 %, discs 1-3, e = 2e-4 m"))
    return rows, data


def _plots(data, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []

    def save(fig, name):
        p = out / f"{name}.png"
        fig.savefig(p, dpi=100, metadata={"Software": None})
        plt.close(fig)
        files.append(p)

    d = data["fig3"]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(d["delta"] * 1e3, d["literal"], label="Eq. (13) as printed")
    ax.set_xlabel("δ (mm)"); ax.set_ylabel("K_i (N m²)"); ax.legend(); save(fig, "fig3")  # noqa: E702
    d = data["fig4"]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for k in ("shaft", "bonded", "contracted", "literal"):
        ax.plot(d["speed"], d[k] * 1e6, label=k)
    ax.set_xlabel("ω_L (rad/s)"); ax.set_ylabel("disc 1 (µm)"); ax.legend(); save(fig, "fig4")  # noqa: E702
    d = data["fig5"]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.fill_between(d["speed"], d["lower"] * 1e6, d["upper"] * 1e6, alpha=0.3)
    ax.plot(d["speed"], d["nominal"] * 1e6, "k-")
    ax.set_xlabel("ω_L (rad/s)"); ax.set_ylabel("disc 1 (µm)"); save(fig, "fig5")  # noqa: E702
    d = data["fig6"]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for k in sorted((k for k in d if k != "speed"), reverse=True):
        ax.fill_between(d["speed"], d[k][0] * 1e6, d[k][1] * 1e6, alpha=0.4, label=f"{float(k):.0%}")
    ax.set_xlabel("ω_L (rad/s)"); ax.set_ylabel("disc 1 (µm)"); ax.legend(fontsize=7); save(fig, "fig6")  # noqa: E702
    d = data["fig7"]
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(d["degree"] * 100, d["lambda_peak"] * 100, "o-", label="on the peak")
    ax.plot(d["degree"] * 100, d["lambda_max"] * 100, "s-", label="pointwise max")
    ax.set_xlabel("uncertain degree (%)"); ax.set_ylabel("λ (%)"); ax.legend(); save(fig, "fig7")  # noqa: E702
    for key in ("fig8", "fig9"):
        fig, ax = plt.subplots(figsize=(5, 3.5))
        names = list(data[key])
        ax.bar(names, [data[key][n] * 100 for n in names])
        ax.set_ylabel("λ (%)"); save(fig, key)  # noqa: E702
    return files


def write(out, quick=False):
    """Compute everything and write ``out/reproduction.json`` and ``out/fig*.png``; returns the rows."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise v.ParameterError(f"--out must be a folder, got the file {str(out)!r}")
    out.mkdir(parents=True, exist_ok=True)
    rows, data = reproduction(quick=quick)
    (out / "reproduction.json").write_text(json.dumps(rows, indent=1) + "\n")
    _plots(data, out)
    return rows
