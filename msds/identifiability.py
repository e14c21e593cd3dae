r"""How far the paper's numbers pin the model down.

The calibration (:mod:`msds.calibration`) fits two numbers of the paper, disc 1's run-up peak at
580 rad/s and :math:`\lambda` of that peak at a 90 % uncertain degree, with fifteen unknown
parameters.  Many parameter sets put the peak near 580 rad/s; :func:`study` takes such a
population (the calibration's ranked candidates, every one inside the register's ranges) and
computes for each, with the converged run-up basis, the quantities the paper reports:
:math:`\lambda` of the run-up peak at 90 %, the Fig. 8 and Fig. 9 :math:`\lambda` (steady state
at 580 rad/s), and the mode behind the peak.  :func:`sensitivity` ranks the parameters by how
strongly each quantity depends on them (Spearman rank correlation over the population).

``python -m msds identifiability --out FILE.json`` runs the study and writes the table the book's
identifiability page shows.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from . import _validate as v

__all__ = ["QUANTITIES", "evaluate_model", "study", "sensitivity"]

#: The quantities of :func:`evaluate_model`, with their meaning.
QUANTITIES = {
    "peak_speed": "disc 1's run-up peak, rad/s (Fig. 4 case)",
    "lambda_90": "lambda of the run-up peak at 90 % (Fig. 7)",
    "fig8a": "lambda, steady 580 rad/s, discs 1-2, e = 2e-4 m (Fig. 8a)",
    "fig8c": "lambda, steady 580 rad/s, discs 3-4, e = 2e-4 m (Fig. 8c)",
    "fig9a": "lambda, steady 580 rad/s, discs 1-3, r_u = 1.2 (Fig. 9a)",
    "fig9b": "lambda, steady 580 rad/s, discs 1-3, r_u = 1.4 (Fig. 9b)",
    "fig9c": "lambda, steady 580 rad/s, discs 1-3, r_u = 1.6 (Fig. 9c)",
    "mode_frequency": "damped frequency of the mode behind the peak, rad/s",
    "mode_damping": "its damping ratio",
    "mode_shaft_share": "its shaft strain-energy share",
}


def evaluate_model(values, *, n_modes=None):
    """Every quantity of :data:`QUANTITIES` for one parameter set (register names -> values)."""
    from .calibration import FIG4, lambda_at
    from .fe import assemble
    from .presets import load_preset
    from .presets.paper_rotor import paper_model, paper_stiffness
    from .reproduce import FIG8, FIG9
    from .solvers.harmonic import unbalance_set
    from .solvers.participation import mode_behind
    from .uncertainty import RotorProblem, interval_analysis

    out = {}
    lam = lambda_at(values, 0.9, n_modes=n_modes)
    out["peak_speed"], out["lambda_90"] = lam["peak_speed"], lam["lambda_peak"]
    reg = load_preset("paper")["assumptions"]
    over = tuple(sorted(values.items()))
    steady = RotorProblem(response="steady", degree=float(reg["steady_uncertain_degree"]["value"]), speed=580.0,
                          overrides=over)
    for key in ("fig8a", "fig8c"):
        discs, e, ru = FIG8[key]
        pr = dataclasses.replace(steady, unbalance=discs, eccentricity=e, speed_ratio=ru)
        out[key] = float(interval_analysis(pr, pr.r).lambda_peak)
    for key, ru in FIG9.items():
        pr = dataclasses.replace(steady, unbalance=("disc1", "disc2", "disc3"),
                                 eccentricity=float(reg["fig9_eccentricity"]["value"]), speed_ratio=ru)
        out[key] = float(interval_analysis(pr, pr.r).lambda_peak)
    rotor = assemble(paper_model(values), **paper_stiffness())
    mb = mode_behind(rotor, out["peak_speed"], unbalance_set(rotor, FIG4["unbalance"], FIG4["eccentricity"]))
    out["mode_frequency"], out["mode_damping"] = mb.frequency, mb.damping_ratio
    out["mode_shaft_share"] = mb.shaft_energy_fraction
    return {k: float(x) for k, x in out.items()}


def study(candidates, *, peak_window=0.03, n_modes=None, progress=None):
    """Evaluate a population of parameter sets; keep those whose run-up peak is within ``peak_window`` of 580.

    Parameters
    ----------
    candidates : sequence of dict
        Each with ``"values"`` (register names -> values), e.g. ``Calibration.candidates``.
    peak_window : float
        Relative window around the paper's 580 rad/s for the converged run-up peak.

    Returns
    -------
    list of dict
        ``{"values", **quantities}`` for every kept candidate, in input order.
    """
    from .calibration import TARGET_PEAK

    v.in_range("peak_window", peak_window, 0.0, 1.0, low_open=True)
    if isinstance(candidates, (str, dict)) or not hasattr(candidates, "__len__"):
        raise v.ParameterError(f"candidates must be a list of objects with \"values\", got {type(candidates).__name__}")
    for i, c in enumerate(candidates):
        if not (isinstance(c, dict) and isinstance(c.get("values"), dict)):
            raise v.ParameterError(f"candidates[{i}] must be an object with \"values\" (register names -> values), "
                                   f"got {c!r}"[:300])
    say = progress or (lambda msg: None)
    rows = []
    for i, c in enumerate(candidates):
        q = evaluate_model(c["values"], n_modes=n_modes)
        keep = abs(q["peak_speed"] / TARGET_PEAK - 1) <= peak_window
        say(f"{i + 1}/{len(candidates)}: peak {q['peak_speed']:.1f} rad/s, lambda {q['lambda_90']:.2%}"
            + ("" if keep else " (outside the window)"))
        if keep:
            rows.append({"values": dict(c["values"]), **q})
    return rows


def sensitivity(rows, quantities=None):
    """Spearman rank correlation of each quantity with each calibrated parameter over the population.

    The parameters enter in the calibration's normalised coordinates (:func:`msds.calibration.to_unit`),
    so the layout positions count as fractions of their feasible intervals.

    Returns
    -------
    dict
        ``{quantity: {parameter: rho}}``.
    """
    from scipy.stats import spearmanr

    from .calibration import CALIBRATED, to_unit

    if len(rows) < 3:
        raise v.ParameterError(f"rows must hold at least 3 models for a rank correlation, got {len(rows)}")
    quantities = list(QUANTITIES) if quantities is None else list(quantities)
    U = np.array([to_unit(r["values"]) for r in rows])
    out = {}
    for q in quantities:
        y = np.array([r[q] for r in rows])
        out[q] = {}
        for j, name in enumerate(CALIBRATED):
            rho = spearmanr(U[:, j], y)[0] if np.ptp(U[:, j]) > 0 and np.ptp(y) > 0 else 0.0
            out[q][name] = float(rho)
    return out
