r"""Calibration of the paper preset's unknowns to the two numbers the paper reports.

Targets (both are the paper's own observables, under the one stiffness reading every figure uses,
:func:`msds.presets.paper_rotor.paper_stiffness`):

1. **The run-up peak.** Disc 1's run-up in the Fig. 4 case (unbalance on discs 2 and 3,
   :math:`e = 2\times10^{-5}` m, :math:`r_u = 1.2`, :math:`\alpha = 500` rad/s², 0-1500 rad/s)
   has its largest radius at :math:`\omega^* = 580` rad/s (Sec. 4.2: "the resonance peak point"),
   within ``peak_tolerance`` (1 %).
2. **The response uncertainty.** :math:`\lambda` on that peak (Eq. 22) at a 90 % uncertain degree
   of the three interference fits is close to 5 % (Fig. 7: "the maximum uncertain degree of the
   rotor response is close to 5 %"), within ``lambda_tolerance`` (10 % of 5 %, i.e. 4.5-5.5 %).

Free parameters (:data:`CALIBRATED`): the layout (node positions), the AMBs' physics (air gap,
pole area, turns, bias current, sensor and amplifier gains, PD gains; one design for all three)
and the inter-shaft bearing, each inside its register range; the layout is sampled inside the
polytope of feasible layouts (every clearance at least ``min_element_length``).

Procedure (:func:`calibrate`, seeded and re-runnable):

1. **Screen** ``n_screen`` scrambled-Sobol points by the steady-state disc-1 response (cheap): keep
   those whose largest steady radius lies within ``screen_band`` of the target (a run-up peak lags
   the steady one by a few per cent).
2. **Run up** the kept ones (nominal, the Fig. 4 case) and keep those whose run-up peak is within
   ``3 * peak_tolerance`` of the target.
3. **Bound** each survivor's :math:`\lambda` at 90 % (Chebyshev, n = 4, 125 run-ups) and rank by
   :math:`J = (\Delta\omega/(\omega^*\,tol_\omega))^2 + (\Delta\lambda/(\lambda^*\,tol_\lambda))^2`.
4. **Refine** the best by Nelder-Mead in the normalised coordinates of ``refine`` (default: kp, kd
   and the disc-1 position), clipped to the ranges.

``success`` is true only when both targets are met within their tolerances.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from . import _validate as v
from .presets import load_preset

__all__ = ["CALIBRATED", "LAYOUT", "TARGET_PEAK", "TARGET_LAMBDA", "MARCH", "Calibration", "from_unit", "to_unit",
           "screen", "steady_peak", "runup_peak", "lambda_at", "evaluate", "calibrate", "check", "write_register"]

#: Layout parameters (sampled inside the feasible polytope, see :func:`from_unit`).
LAYOUT = ("z_disc1", "z_intershaft", "z_disc2_from_end", "outer_disc4_offset", "outer_disc3_offset")
#: Every parameter the calibration varies (names in the assumptions register), in the order of the
#: coordinates of :func:`from_unit` (and of the Sobol points).
CALIBRATED = LAYOUT + ("amb_air_gap", "amb_pole_area", "amb_turns", "amb_bias_current", "amb_sensor_gain",
                       "amb_amplifier_gain", "amb_kp", "amb_kd", "intershaft_k", "intershaft_c")
#: Parameters sampled on a log scale (they span a decade or more).
_LOG = {"intershaft_k", "amb_kd", "amb_sensor_gain", "amb_amplifier_gain", "amb_pole_area", "amb_turns"}

TARGET_PEAK = 580.0  #: rad/s, Sec. 4.2
TARGET_LAMBDA = 0.05  #: Fig. 7, at a 90 % uncertain degree
#: The run-up march of every calibration run-up (and so of :mod:`msds.identifiability`, which evaluates the
#: calibration's candidates): the uniform-step exponential integrator the committed register was fitted with,
#: named here so that the calibration and its record keep reproducing exactly whatever the package's default
#: march (:data:`msds.solvers.runup.DEFAULT_METHOD`, since 2026-12-12 the banded one) is.
MARCH = "etd"

#: The Fig. 4 case: unbalanced discs, eccentricity (m), acceleration (rad/s^2), end speed (rad/s).
FIG4 = {"unbalance": ("disc2", "disc3"), "eccentricity": 2e-5, "alpha": 500.0, "speed_end": 1500.0}


def _register():
    d = load_preset("paper")
    return d["table1"], d["assumptions"]


def from_unit(u):
    """Parameters from a point ``u`` of the unit cube (one coordinate per name of :data:`CALIBRATED`).

    Box parameters map linearly (log-linearly for :data:`_LOG`) onto their register ranges.  The
    layout coordinates are fractions of the feasible interval of each position given the ones
    before it (intershaft bearing, then disc 1, disc 2, disc 4, disc 3), so every point is a valid
    layout: each component clears its neighbours and the sleeves by ``min_element_length``.
    """
    u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    if u.shape != (len(CALIBRATED),):
        raise v.ParameterError(f"u must have {len(CALIBRATED)} coordinates in [0, 1], got shape {u.shape}")
    t, reg = _register()
    p = {}
    for k, x in zip(CALIBRATED, u):
        lo, hi = reg[k]["range"]
        p[k] = float(np.exp(np.log(lo) + x * np.log(hi / lo))) if k in _LOG else float(lo + x * (hi - lo))
    for k, lo, hi in _layout_bounds(dict(zip(CALIBRATED, u))):
        p[k] = lo + dict(zip(CALIBRATED, u))[k] * (hi - lo)
    return p


def _layout_bounds(u_or_p, *, from_values=False):
    """``(name, lo, hi)`` of each layout position given the previous ones (generator)."""
    t, reg = _register()
    Li, Lo = t["inner_shaft_length"], t["outer_shaft_length"]
    Ls, g = reg["sleeve_length"]["value"], reg["min_element_length"]["value"]
    lo, hi = Ls + 2 * g, Li - Lo - Ls - 2 * g
    yield "z_intershaft", lo, hi
    z3 = u_or_p["z_intershaft"] if from_values else lo + u_or_p["z_intershaft"] * (hi - lo)
    yield "z_disc1", Ls + g, z3 - g
    yield "z_disc2_from_end", Ls + g, Li - Lo - z3 - g
    lo4, hi4 = g, Lo - Ls - 2 * g
    yield "outer_disc4_offset", lo4, hi4
    d4 = u_or_p["outer_disc4_offset"] if from_values else lo4 + u_or_p["outer_disc4_offset"] * (hi4 - lo4)
    yield "outer_disc3_offset", d4 + g, Lo - Ls - g


def to_unit(p):
    """Inverse of :func:`from_unit` for a parameter dict."""
    _, reg = _register()
    u = {}
    for k in CALIBRATED:
        lo, hi = reg[k]["range"]
        u[k] = np.log(p[k] / lo) / np.log(hi / lo) if k in _LOG else (p[k] - lo) / (hi - lo)
    for k, lo, hi in _layout_bounds(p, from_values=True):
        u[k] = (p[k] - lo) / (hi - lo) if hi > lo else 0.0
    return np.clip(np.array([u[k] for k in CALIBRATED]), 0.0, 1.0)


def _rotor(p):
    from .fe import assemble
    from .presets.paper_rotor import paper_model, paper_stiffness

    return assemble(paper_model(p), **paper_stiffness())


def steady_peak(p, speeds=None):
    """The steady disc-1 response in the Fig. 4 case: ``(speed, size, maxima)`` of its largest radius.

    The radius of the two-frequency steady orbit is at most the sum of the two components'
    circular radii; that sum is the screen's measure (exact for isotropic bearings' circular
    orbits).  ``maxima`` lists ``(speed, size)`` of every local maximum on the grid (rad/s, m).
    """
    from .solvers.harmonic import harmonic_response, unbalance_set

    speeds = np.linspace(5.0, FIG4["speed_end"], 300) if speeds is None else speeds
    r = _rotor(p)
    resp = harmonic_response(r, speeds, unbalance_set(r, FIG4["unbalance"], FIG4["eccentricity"]))
    ix, iy = r.disc_dofs[r.disc_index("disc1")]
    amp = sum(np.sqrt((np.abs(Q[:, ix]) ** 2 + np.abs(Q[:, iy]) ** 2) / 2) for _, Q in resp.values())
    k = int(np.argmax(amp))
    loc = [i for i in range(1, amp.size - 1) if amp[i] > amp[i - 1] and amp[i] >= amp[i + 1]]
    return float(speeds[k]), float(amp[k]), [(float(speeds[i]), float(amp[i])) for i in loc]


def runup_peak(p, *, n_modes=None):
    """Speed (rad/s) and size (m) of the largest radius of disc 1's run-up in the Fig. 4 case."""
    from .uncertainty import RotorProblem

    prob = _problem(p, 0.9, n_modes)
    res = prob.run(np.zeros((1, prob.r)))
    return float(res.peak_speed[0]), float(res.peak_amplitude[0])


def _problem(p, degree, n_modes):
    from .solvers.runup import N_MODES
    from .uncertainty import RotorProblem

    return RotorProblem(response="runup", target="peak", degree=degree, unbalance=FIG4["unbalance"],
                        eccentricity=FIG4["eccentricity"], alpha=FIG4["alpha"], speed_end=FIG4["speed_end"],
                        n_modes=N_MODES if n_modes is None else n_modes, overrides=tuple(sorted(p.items())),
                        method=MARCH)


def lambda_at(p, degree=0.9, *, n_modes=None, order=4):
    """:math:`\\lambda` on disc 1's run-up peak (Fig. 4 case) at uncertain ``degree``, and the nominal peak.

    Returns
    -------
    dict
        ``lambda_peak``, ``peak_speed`` (rad/s), ``peak_amplitude`` (m).
    """
    from .uncertainty import interval_analysis

    prob = _problem(p, degree, n_modes)
    peaks = []

    def f(x, progress=None):
        res = prob.run(x)
        peaks.append((res.peak_speed, res.peak_amplitude))
        return res.peak_amplitude

    res = interval_analysis(f, prob.r, order=order)
    speed = float(peaks[-1][0][-1])  # the nominal is the last point of the batch
    return {"lambda_peak": res.lambda_peak, "peak_speed": speed, "peak_amplitude": float(res.nominal)}


def evaluate(p, *, n_modes=None):
    """Both targets for a parameter set: ``{peak_speed, peak_amplitude, lambda_peak, objective}``."""
    out = lambda_at(p, 0.9, n_modes=n_modes)
    out["objective"] = _objective(out["peak_speed"], out["lambda_peak"])
    return out


def _objective(speed, lam, peak_tolerance=0.01, lambda_tolerance=0.1):
    return float(((speed / TARGET_PEAK - 1) / peak_tolerance) ** 2 + ((lam / TARGET_LAMBDA - 1) / lambda_tolerance) ** 2)


def screen(n, seed, *, band=(500.0, 660.0)):
    """Step 1: ``n`` scrambled-Sobol points (seeded); the valid ones with their steady response.

    A point is kept when its steady disc-1 response has a local maximum inside ``band`` (rad/s):
    a resonance near the target (the run-up's largest peak need not be the steady one's: a fast
    passage attenuates lightly damped resonances more).

    Returns
    -------
    list of dict
        ``{"u", "values", "steady_speed", "steady_amplitude", "kept"}``.
    """
    from scipy.stats import qmc

    v.in_range("n", n, 1, 10**6)
    U = qmc.Sobol(len(CALIBRATED), seed=seed).random(int(n))
    out = []
    for u in U:
        p = from_unit(u)
        try:
            ws, a, maxima = steady_peak(p)
        except v.ParameterError:  # e.g. a PD gain below the negative stiffness
            continue
        out.append({"u": u.tolist(), "values": p, "steady_speed": ws, "steady_amplitude": a,
                    "kept": any(band[0] <= w <= band[1] for w, _ in maxima)})
    return out


@dataclass(frozen=True)
class Calibration:
    """Result of :func:`calibrate`.

    Attributes
    ----------
    values : dict
        Calibrated value of each parameter of :data:`CALIBRATED`.
    peak_speed, peak_amplitude : float
        Disc 1's run-up peak (rad/s, m) at ``values``.
    lambda_peak : float
        :math:`\\lambda` on that peak at a 90 % uncertain degree.
    success : bool
        Both targets met within their tolerances.
    candidates : list of dict
        Every run-up survivor of step 2 with its targets (for the identifiability study).
    settings : dict
        The arguments of the run.
    """

    values: dict
    peak_speed: float
    peak_amplitude: float
    lambda_peak: float
    success: bool
    candidates: list
    settings: dict

    def to_dict(self):
        return dataclasses.asdict(self)


def calibrate(*, n_screen=4096, seed=2, n_modes=None, n_modes_screen=20, peak_tolerance=0.01,
              lambda_tolerance=0.1, refine=("amb_kp", "amb_kd", "z_disc1"), max_refine=40, runup_window=0.05,
              rank_window=30.0, progress=None):
    """Run the calibration described in the module docstring.

    Parameters
    ----------
    n_screen, seed : int
        Size and seed of the Sobol screen.
    n_modes : int, optional
        Ritz modes of the refinement and the final values (default :data:`msds.solvers.runup.N_MODES`,
        converged in lambda).
    n_modes_screen : int
        Ritz modes of the run-up screen and the ranking (cheaper; the peak speed hardly depends on it,
        lambda is biased low by about 10 % at 20 modes, which the refinement removes).
    peak_tolerance, lambda_tolerance : float
        Relative tolerances of the two targets.
    refine : tuple of str
        Parameters moved by the final Nelder-Mead refinement.
    max_refine : int
        Largest number of refinement evaluations.
    runup_window, rank_window : float
        Run-up survivors: peak within ``runup_window`` (relative) of the target; ranked: peak within
        ``rank_window`` rad/s.
    progress : callable, optional
        ``progress(message)`` for each stage.

    Returns
    -------
    Calibration
    """
    from scipy.optimize import minimize

    say = progress or (lambda msg: None)
    settings = dict(n_screen=n_screen, seed=seed, n_modes=n_modes, n_modes_screen=n_modes_screen,
                    peak_tolerance=peak_tolerance, lambda_tolerance=lambda_tolerance, refine=list(refine),
                    max_refine=max_refine, runup_window=runup_window, rank_window=rank_window)
    for k in refine:
        if k not in CALIBRATED:
            raise v.ParameterError(f"refine: unknown parameter {k!r} (one of {', '.join(CALIBRATED)})")
    pts = [c for c in screen(n_screen, seed) if c["kept"]]
    say(f"screen: {len(pts)} of {n_screen} points have a steady resonance near {TARGET_PEAK:g} rad/s")
    survivors = []
    for c in pts:
        ws, a = runup_peak(c["values"], n_modes=n_modes_screen)
        if abs(ws / TARGET_PEAK - 1) <= runup_window:
            survivors.append({**c, "runup_speed": ws, "runup_amplitude": a})
    say(f"run-up: {len(survivors)} peaks within {runup_window:.0%} of the target")
    ranked = [c for c in survivors if abs(c["runup_speed"] - TARGET_PEAK) < rank_window]
    if not ranked:
        raise v.ParameterError("no screened variant has its run-up peak near the target; raise n_screen")
    for c in ranked:
        c.update(evaluate(c["values"], n_modes=n_modes_screen))
    say(f"ranked {len(ranked)} by lambda at 90 %")
    best = min(ranked, key=lambda c: c["objective"])
    base_u = to_unit(best["values"])
    idx = [CALIBRATED.index(k) for k in refine]
    cache = {}

    def objective(w):
        u = base_u.copy()
        u[idx] = np.clip(w, 0.0, 1.0)
        key = tuple(np.round(u, 12))
        if key not in cache:
            try:
                cache[key] = (evaluate(from_unit(u), n_modes=n_modes), u)
            except v.ParameterError:
                cache[key] = ({"objective": 1e9}, u)
            e = cache[key][0]
            say(f"  refine: peak {e.get('peak_speed', float('nan')):.2f} rad/s, lambda "
                f"{e.get('lambda_peak', float('nan')):.3%}")
        return cache[key][0]["objective"]

    minimize(objective, base_u[idx], method="Nelder-Mead", options={"maxfev": int(max_refine), "xatol": 1e-4,
                                                                     "fatol": 0.01})
    out, u = min(cache.values(), key=lambda e: e[0]["objective"])
    values = from_unit(u)
    ok = (abs(out["peak_speed"] / TARGET_PEAK - 1) <= peak_tolerance
          and abs(out["lambda_peak"] / TARGET_LAMBDA - 1) <= lambda_tolerance)
    say(f"refined: peak {out['peak_speed']:.2f} rad/s, lambda {out['lambda_peak']:.3%}, success {ok}")
    return Calibration(values=values, peak_speed=float(out["peak_speed"]), peak_amplitude=float(out["peak_amplitude"]),
                       lambda_peak=float(out["lambda_peak"]), success=bool(ok),
                       candidates=[{k: c[k] for k in c if k != "u"} for c in ranked], settings=settings)


def check(values=None, *, n_modes=None, peak_tolerance=0.01, lambda_tolerance=0.1):
    """Both targets at ``values`` (default: the register's current values): the quick re-run of the result.

    Returns
    -------
    dict
        ``peak_speed``, ``lambda_peak``, ``objective``, ``success``.
    """
    _, reg = _register()
    p = {k: reg[k]["value"] for k in CALIBRATED} if values is None else dict(values)
    out = evaluate(p, n_modes=n_modes)
    out["success"] = bool(abs(out["peak_speed"] / TARGET_PEAK - 1) <= peak_tolerance
                          and abs(out["lambda_peak"] / TARGET_LAMBDA - 1) <= lambda_tolerance)
    return out


def write_register(values, path=None):
    """Write ``values`` into the ``value = ...`` lines of the register (``msds/presets/paper.toml``).

    Only the ``value`` line of each named ``[assumptions.NAME]`` table changes; comments, sources and
    ranges stay.  Every value must lie inside its register range.  Returns the new text.
    """
    import re
    from importlib import resources

    _, reg = _register()
    path = resources.files("msds.presets").joinpath("paper.toml") if path is None else path
    text = path.read_text()
    for k, x in values.items():
        if k not in reg:
            raise v.ParameterError(f"unknown assumption {k!r}")
        lo, hi = reg[k]["range"]
        if not lo - 1e-12 <= x <= hi + 1e-12:
            raise v.ParameterError(f"{k} = {x!r} is outside its register range [{lo}, {hi}]")
        pat = re.compile(rf"(\[assumptions\.{re.escape(k)}\]\nvalue = )([^\n]*)")
        if not pat.search(text):
            raise v.ParameterError(f"cannot find the value line of [assumptions.{k}]")
        text = pat.sub(lambda m: m.group(1) + repr(float(f"{x:.6g}")), text)
    path.write_text(text)
    from .presets import _parsed

    _parsed.cache_clear()  # the parsed register is cached: a rewritten file must be read again
    return text
