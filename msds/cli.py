"""Command line: ``python -m msds SUBCOMMAND ... [--json]``.

JSON goes to stdout, human-readable text to stderr.  Exit status 0 on
success, 2 on bad input with exactly one line on stderr (no traceback).
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from ._validate import ParameterError

__all__ = ["main"]


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors become one line and exit status 2."""

    def error(self, message):
        raise _UsageError(f"{self.prog}: {message}")


def _jsonable(obj):
    if isinstance(obj, dict):
        return {k: _jsonable(x) for k, x in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(x) for x in obj]
    if isinstance(obj, np.ndarray):
        return _jsonable(obj.tolist())
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def _emit(payload, as_json, human):
    if as_json:
        json.dump(_jsonable(payload), sys.stdout, indent=2, sort_keys=False)
        sys.stdout.write("\n")
    print(human, file=sys.stderr)


# ---------------------------------------------------------------- stiffness
def _add_stiffness(sub):
    from .presets import paper_fit_defaults

    d = paper_fit_defaults()
    p = sub.add_parser(
        "stiffness",
        help="interference fit at an AMB sleeve: contact pressure, displacements, K_i for every model",
        description="Interference fit of the AMB sleeve on the inner shaft (Sec. 3.1, Eq. 5-13). "
        "Defaults: the inner shaft of Table 1 and the preset's sleeve.",
    )
    p.add_argument("--delta", type=float, required=True, help="interference, m (radial or diametral, see --reading)")
    p.add_argument("--reading", choices=("radial", "diametral"), default="radial", help="how delta is read")
    p.add_argument("--sleeve-outer-radius", type=float, default=d["sleeve_outer_radius"], help="c, m")
    p.add_argument("--shaft-inner-radius", type=float, default=d["shaft_inner_radius"], help="a, m")
    p.add_argument("--shaft-outer-radius", type=float, default=d["shaft_outer_radius"], help="b, m")
    p.add_argument("--E-shaft", type=float, default=d["E_shaft"], help="Pa")
    p.add_argument("--nu-shaft", type=float, default=d["nu_shaft"])
    p.add_argument("--E-sleeve", type=float, default=d["E_sleeve"], help="Pa")
    p.add_argument("--nu-sleeve", type=float, default=d["nu_sleeve"])
    p.add_argument("--eta", type=float, default=0.5, help="partial-composite factor in [0, 1]")
    p.add_argument("--json", action="store_true", help="print JSON on stdout")
    p.set_defaults(run=_run_stiffness)


def _run_stiffness(ns):
    from . import _validate as v
    from .fit import InterferenceFit, Material, fit_state, stiffness_table

    # Check the materials here so that the message names the flag the user typed.
    for flag, val in (("--E-shaft", ns.E_shaft), ("--E-sleeve", ns.E_sleeve)):
        v.positive(flag, val)
    for flag, val in (("--nu-shaft", ns.nu_shaft), ("--nu-sleeve", ns.nu_sleeve)):
        v.in_range(flag, val, -1.0, 0.5, low_open=True, high_open=True)

    fit = InterferenceFit(
        delta=ns.delta,
        shaft_inner_radius=ns.shaft_inner_radius,
        shaft_outer_radius=ns.shaft_outer_radius,
        sleeve_outer_radius=ns.sleeve_outer_radius,
        shaft=Material(E=ns.E_shaft, nu=ns.nu_shaft),
        sleeve=Material(E=ns.E_sleeve, nu=ns.nu_sleeve),
        reading=ns.reading,
    )
    st = fit_state(fit)
    table = stiffness_table(fit, eta=ns.eta)
    payload = {
        "inputs": {
            "delta": ns.delta,
            "reading": ns.reading,
            "radial_interference": float(fit.radial_interference),
            "shaft_inner_radius": ns.shaft_inner_radius,
            "shaft_outer_radius": ns.shaft_outer_radius,
            "sleeve_outer_radius": ns.sleeve_outer_radius,
            "E_shaft": ns.E_shaft,
            "nu_shaft": ns.nu_shaft,
            "E_sleeve": ns.E_sleeve,
            "nu_sleeve": ns.nu_sleeve,
            "eta": ns.eta,
        },
        "contact_pressure": float(st.contact_pressure),
        "sigma_outer": float(st.sigma_outer),
        "u_outer": float(st.u_outer),
        "u_inner": float(st.u_inner),
        "u_sleeve": float(st.u_sleeve),
        "models": {
            name: {"K_i": float(k), "unit": "N m^2", "dimensionally_consistent": ok, "description": desc}
            for name, (k, ok, desc) in table.items()
        },
    }
    lines = [f"contact pressure P = {st.contact_pressure / 1e6:.3f} MPa, u_o = {st.u_outer * 1e6:.3f} um"]
    lines += [f"  {n:12s} K_i = {k:12.4f} N m^2{'' if ok else '  (dimensionally inconsistent)'}"
              for n, (k, ok, _) in table.items()]
    _emit(payload, ns.json, "\n".join(lines))



# ---------------------------------------------------------------- model / modes
def _add_model_source(p):
    g = p.add_mutually_exclusive_group()
    g.add_argument("--preset", default=None, help="named preset (default: paper)")
    g.add_argument("--model", default=None, metavar="FILE", help="model file (TOML; format in the book)")
    p.add_argument("--stiffness-model", default=None,
                   choices=("shaft", "bonded", "partial", "contracted", "literal"),
                   help="how the fitted AMB sleeves stiffen the shaft (default: with --preset, the preset's "
                   "calibrated reading, 'literal' = Eq. 13 as printed, pi/64, SI; with --model, 'contracted')")
    p.add_argument("--subdivide", type=int, default=1, help="split every element into N (mesh studies)")
    p.add_argument("--speed-ratio", type=float, default=None, help="outer/inner speed ratio r_u (> 0)")


def _load(ns):
    from . import _validate as v
    from .fe import assemble
    from .model_file import load_model
    from .presets import PRESETS

    if ns.model is not None:
        model = load_model(ns.model)
    else:
        name = ns.preset or "paper"
        if name not in PRESETS:
            raise v.ParameterError(f"--preset must be one of {', '.join(PRESETS)}; got {name!r}")
        from .presets.paper_rotor import paper_model

        model = paper_model()
    if ns.speed_ratio is not None:
        v.positive("--speed-ratio", ns.speed_ratio)
        if len(model.shafts) < 2:
            raise v.ParameterError("--speed-ratio needs a model with at least two shafts")
        model = model.with_speed_ratio(ns.speed_ratio, shaft=model.shafts[1].name)
    if ns.subdivide != 1:
        v.in_range("--subdivide", ns.subdivide, 1, 64)
        model = model.subdivided(ns.subdivide)
    ns.stiffness = _stiffness_reading(ns)
    return model, assemble(model, **ns.stiffness)


def _stiffness_reading(ns):
    """The sleeve stiffness model and options: the flag, else the preset's reading, else 'contracted'."""
    from .presets.paper_rotor import paper_stiffness

    if ns.stiffness_model is not None:
        return {"stiffness_model": ns.stiffness_model}
    return paper_stiffness() if getattr(ns, "model", None) is None else {"stiffness_model": "contracted"}


def model_summary(rotor):
    """The assembled model as plain data, complete enough to rebuild it elsewhere (SI units)."""
    from .parameters import ShaftBearing

    m, d = rotor.model, rotor.dofs
    nodes = [{"index": d.node(s.name, i), "shaft": s.name, "shaft_node": i, "z": z}
             for s in m.shafts for i, z in enumerate(s.nodes)]
    span = {}
    for j, sl in enumerate(m.sleeves):
        for e in m.sleeve_elements(sl):
            span[(sl.shaft, e)] = j
    elements = []
    for s in m.shafts:
        for e in range(s.n_elements):
            ro, ri = s.outer_radius[e], s.inner_radius[e]
            EI = s.material.E * np.pi / 4 * (ro**4 - ri**4)
            j = span.get((s.name, e))
            elements.append({"shaft": s.name, "nodes": [d.node(s.name, e), d.node(s.name, e + 1)],
                             "length": s.nodes[e + 1] - s.nodes[e], "outer_radius": ro, "inner_radius": ri,
                             "E": s.material.E, "density": s.material.rho,
                             "EI": float(rotor.sleeve_K_i[j]) if j is not None else EI,
                             "sleeve": m.sleeves[j].name if j is not None else None})
    discs = [{"name": x.name, "node": d.node(x.shaft, x.node), "mass": x.mass, "Id": x.Id, "Ip": x.Ip}
             for x in m.discs]
    sleeves = []
    for j, sl in enumerate(m.sleeves):
        sh = m.shaft(sl.shaft)
        mass, Id, Ip = sl.ring(sh.outer_radius[m.sleeve_elements(sl)[0]])
        sleeves.append({"name": sl.name, "node": d.node(sl.shaft, sl.node), "mass": mass, "Id": Id, "Ip": Ip,
                        "length": sl.length, "outer_radius": sl.outer_radius, "interference": sl.interference,
                        "K_i": float(rotor.sleeve_K_i[j]),
                        "elements": [elements.index(next(el for el in elements if el["shaft"] == sl.shaft
                                                         and el["nodes"][0] == d.node(sl.shaft, e)))
                                     for e in m.sleeve_elements(sl)]})
    bearings = []
    for b in m.bearings:
        if isinstance(b, ShaftBearing):
            bearings.append({"kind": b.kind, "name": b.name, "nodes": [d.node(b.shaft_a, b.node_a),
                                                                       d.node(b.shaft_b, b.node_b)],
                             "kxx": b.k, "kyy": b.k, "cxx": b.c, "cyy": b.c})
        else:
            K, C = b.coefficients()
            entry = {"kind": b.kind, "name": b.name, "nodes": [d.node(b.shaft, b.node)], "kxx": K[0, 0],
                     "kyy": K[1, 1], "cxx": C[0, 0], "cyy": C[1, 1], "kxy": K[0, 1], "kyx": K[1, 0],
                     "cxy": C[0, 1], "cyx": C[1, 0]}
            if getattr(b, "physics", ()):
                entry["physics"] = dict(b.physics)
            bearings.append(entry)
    return {"name": m.name, "stiffness_model": rotor.stiffness_model,
            "dof_order": "per node [x, y, theta_x, theta_y]; nodes in the order listed",
            "n_dof": rotor.n_dof, "nodes": nodes, "elements": elements, "discs": discs, "sleeves": sleeves,
            "bearings": bearings, "speed_ratios": {s.name: s.speed_ratio for s in m.shafts}}


def _add_model(sub):
    p = sub.add_parser("model", help="the assembled rotor model (nodes, elements, discs, bearings) or its matrices",
                       description="Print the assembled model as JSON, or write its matrices to an .npz file.")
    _add_model_source(p)
    p.add_argument("--matrices", metavar="FILE.npz", default=None,
                   help="write M, K, C, G_<shaft>, disc_dofs, disc_mass to FILE.npz")
    p.add_argument("--json", action="store_true", help="print JSON on stdout")
    p.set_defaults(run=_run_model)


def _run_model(ns):
    model, rotor = _load(ns)
    if ns.matrices:
        from pathlib import Path

        from . import _validate as v

        out = Path(ns.matrices)
        if out.suffix != ".npz":
            raise v.ParameterError(f"--matrices must name an .npz file, got {ns.matrices!r}")
        if not out.parent.exists():
            raise v.ParameterError(f"--matrices: folder {str(out.parent)!r} does not exist")
        arrays = {"M": rotor.M, "K": rotor.K, "C": rotor.C, "disc_dofs": rotor.disc_dofs,
                  "disc_mass": rotor.disc_mass}
        for i, s in enumerate(model.shafts):
            arrays[f"G_{s.name}"] = rotor.G[i]
        np.savez(out, **arrays)
    summary = model_summary(rotor)
    human = (f"{model.name}: {len(summary['nodes'])} nodes, {len(summary['elements'])} elements, {rotor.n_dof} DOFs, "
             f"{len(model.discs)} discs, {len(model.sleeves)} sleeves, {len(model.bearings)} bearings"
             + (f"; matrices written to {ns.matrices}" if ns.matrices else ""))
    _emit(summary, ns.json, human)


def _speeds(text):
    from . import _validate as v

    try:
        a, b, n = text.split(":")
        a, b, n = float(a), float(b), int(n)
    except ValueError:
        raise v.ParameterError(f"--speeds must be START:STOP:N (rad/s, rad/s, count), got {text!r}") from None
    v.nonnegative("--speeds START", a)
    if not b > a:
        raise v.ParameterError(f"--speeds STOP must be > START={a!r}, got {b!r}")
    v.in_range("--speeds N", n, 2, 100000)
    return np.linspace(a, b, n)


def _modes_speeds(text):
    """``--speeds`` of ``modes``: ``START:STOP:N`` as for the other commands, or one speed ``S:S:1``."""
    from . import _validate as v

    parts = text.split(":")
    try:
        one = len(parts) == 3 and int(parts[2]) == 1
        a, b = float(parts[0]), float(parts[1])
    except ValueError:
        one = False
    if not one:
        return _speeds(text)
    v.nonnegative("--speeds START", a)
    if b != a:
        raise v.ParameterError(f"--speeds with N=1 is a single speed: STOP must equal START={a!r}, got {b!r}")
    return np.array([a])


def _add_modes(sub):
    p = sub.add_parser("modes", help="damped modes over speed, Campbell data, critical speeds (forward first)",
                       description="Damped natural frequencies, whirl and mode type over a speed range, and the "
                       "critical speeds where they cross the excitation lines: one line per distinct shaft speed "
                       "ratio r_s (frequency = r_s x inner speed), named after its shaft(s). Critical speeds are "
                       "listed forward whirl first (the ones unbalance excites), then backward; rigid-body "
                       "(zero-frequency) modes of a free rotor are reported but are never critical speeds.")
    _add_model_source(p)
    p.add_argument("--speeds", default="0:1500:151",
                   help="START:STOP:N inner speeds, rad/s (default 0:1500:151; one speed: S:S:1)")
    p.add_argument("--n-modes", type=int, default=12,
                   help="modes tracked per speed (default 12; when the model has fewer, those are given and a "
                   "note says so)")
    p.add_argument("--bending-threshold", type=float, default=0.5,
                   help="shaft strain-energy share above which a mode is 'bending' (default 0.5)")
    p.add_argument("--sort", choices=("frequency", "tracked"), default="frequency",
                   help="order of the modes at each speed: 'frequency' ascending (default) or 'tracked' (Campbell "
                   "branch order, the same branch in the same place at every speed); each row has a 'branch' list")
    p.add_argument("--critical-order", choices=("forward-first", "speed"), default="forward-first",
                   help="order of the critical speeds: forward whirl first, each group by speed (default), or all "
                   "by speed")
    p.add_argument("--json", action="store_true", help="print JSON on stdout")
    p.set_defaults(run=_run_modes)


def _run_modes(ns):
    from . import _validate as v
    from .solvers import campbell, critical_speeds, first_bending_critical

    speeds = _modes_speeds(ns.speeds)
    v.in_range("--n-modes", ns.n_modes, 1, 200)
    v.in_range("--bending-threshold", ns.bending_threshold, 0.0, 1.0)
    model, rotor = _load(ns)
    cmp = campbell(rotor, speeds, n_modes=ns.n_modes, bending_threshold=ns.bending_threshold)
    for what, x in (("natural frequencies", cmp.frequencies), ("damping ratios", cmp.damping_ratios),
                    ("strain-energy shares", cmp.shaft_energy_fraction)):
        if not np.all(np.isfinite(x)):  # the JSON must stay valid: refuse rather than write NaN
            raise v.ParameterError(f"modes: the model gives non-finite {what} (check its stiffness, mass and "
                                   "damping values for overflow)")
    crit = critical_speeds(cmp, order=ns.critical_order)
    # The reference line (ratio 1: the inner speed itself) for the first bending critical; else the slowest line.
    ref = min(cmp.excitations, key=lambda k: (abs(cmp.excitations[k] - 1.0) > 1e-12, cmp.excitations[k]))
    fb = first_bending_critical(crit, ref)
    tracked = np.broadcast_to(np.arange(cmp.n_modes), cmp.frequencies.shape)
    order = cmp.ascending() if ns.sort == "frequency" else tracked
    rows = []
    for i, w in enumerate(speeds):
        o = order[i]
        rows.append({"speed": float(w), "branch": o.tolist(), "natural_frequencies": cmp.frequencies[i, o].tolist(),
                     "damping_ratios": cmp.damping_ratios[i, o].tolist(),
                     "whirl": [cmp.whirl[i, j] for j in o], "mode_type": [cmp.mode_type[i, j] for j in o],
                     "shaft_energy_fraction": cmp.shaft_energy_fraction[i, o].tolist()})

    def entry(c):
        return {"speed": c.speed, "frequency": c.frequency, "excitation": c.excitation, "ratio": c.ratio,
                "shafts": list(c.shafts), "whirl": c.whirl, "mode_type": c.mode_type, "branch": c.branch,
                "shaft_energy_fraction": c.shaft_energy_fraction}

    payload = {"speed_ratio": cmp.speed_ratio, "excitations": dict(cmp.excitations),
               "excitation_shafts": {k: list(x) for k, x in cmp.excitation_shafts.items()},
               "sort": ns.sort, "critical_order": ns.critical_order, "n_modes": cmp.n_modes,
               "warnings": list(cmp.warnings), "speeds": rows,
               "critical_speeds": [entry(c) for c in crit],
               "first_bending_critical": fb.speed if fb is not None else None,
               "first_bending_excitation": ref,
               "bending_threshold": ns.bending_threshold}
    lines = [f"note: {w}" for w in cmp.warnings]
    if speeds.size == 1:
        r = rows[0]
        lines.append(f"{cmp.n_modes} modes at {speeds[0]:g} rad/s:")
        lines += [f"  {f:10.2f} rad/s  {w:8s} {t:10s} damping {z:.4f}  shaft energy {e:.2f}"
                  for f, w, t, z, e in zip(r["natural_frequencies"], r["whirl"], r["mode_type"], r["damping_ratios"],
                                           r["shaft_energy_fraction"])]
    span = f"{speeds[0]:g}-{speeds[-1]:g} rad/s" if speeds.size > 1 else f"{speeds[0]:g} rad/s (one speed: none)"
    lines.append(f"{len(crit)} critical speeds in {span}; excitation lines "
                 + ", ".join(f"{r:g}x ({k})" for k, r in cmp.excitations.items()) + ":")
    groups = ((("forward", "backward"), ("forward whirl", "backward whirl")) if ns.critical_order == "forward-first"
              else ((None,), (None,)))
    for key, title in zip(*groups):
        sel = [c for c in crit if key is None or c.whirl == key]
        if title is not None:
            lines.append(f" {title} ({len(sel)}):")
        lines += [f"  {c.speed:8.1f} rad/s  {c.excitation:11s} {c.whirl:8s} {c.mode_type:10s} "
                  f"shaft energy {c.shaft_energy_fraction:.2f}" for c in sel]
    lines.append(f"first bending critical ({ref} excitation): " + (f"{fb.speed:.1f} rad/s" if fb else "none in range"))
    _emit(payload, ns.json, "\n".join(lines))



# ---------------------------------------------------------------- response: runup / steady
def _floats(text, flag, n=None):
    from . import _validate as v

    try:
        vals = [float(x) for x in text.split(",")]
    except ValueError:
        raise v.ParameterError(f"{flag} must be comma-separated numbers, got {text!r}") from None
    if n is not None and len(vals) not in (1, n):
        raise v.ParameterError(f"{flag} needs 1 or {n} values (one per AMB sleeve), got {len(vals)}")
    return vals


def _add_response_options(p, *, samples=False):
    _add_model_source(p)
    p.add_argument("--unbalance", default="disc2,disc3", help="comma-separated discs carrying unbalance "
                   "(default disc2,disc3: the Fig. 4 case)")
    p.add_argument("--eccentricity", type=float, default=2e-5, help="e, m (default 2e-5); each disc's own mass")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--delta", default=None, help="interference of the AMB sleeves, m: one value or d1,d2,d3 "
                   "(default: the preset's 1.5e-5 for all)")
    g.add_argument("--stiffness-factor", default=None, help="sleeve stiffness factors f1,f2,f3 on the nominal K_i")
    if samples:
        g.add_argument("--samples", default=None, metavar="FILE.csv",
                       help="one row per sample: interference values (or factors with --factors-file)")
        p.add_argument("--factors-file", action="store_true", help="--samples rows are stiffness factors")
    p.add_argument("--json", action="store_true", help="print JSON on stdout")


def _response_setup(ns):
    from . import _validate as v
    from .solvers.harmonic import unbalance_set

    v.nonnegative("--eccentricity", ns.eccentricity)
    model, rotor = _load(ns)
    n_sl = len(model.sleeves)
    factors = None
    if ns.delta is not None:
        # Factors on the nominal rotor (not a rebuilt one): the Ritz basis, and so the answer, is the
        # same as the interval analysis computes for the same sample.
        from .fe.assembly import sleeve_stiffness

        d = _floats(ns.delta, "--delta", n_sl)
        d = d * n_sl if len(d) == 1 else d
        v.positive("--delta", d)
        opts = {k: x for k, x in ns.stiffness.items() if k != "stiffness_model"}
        factors = sleeve_stiffness(model, ns.stiffness["stiffness_model"], interference=d, **opts) / rotor.sleeve_K_i
    elif ns.stiffness_factor is not None:
        f = _floats(ns.stiffness_factor, "--stiffness-factor", n_sl)
        factors = (f * n_sl if len(f) == 1 else f)
        v.positive("--stiffness-factor", factors)
    discs = [x.strip() for x in ns.unbalance.split(",") if x.strip()]
    if not discs:
        raise v.ParameterError("--unbalance must name at least one disc")
    for d in discs:
        if d not in rotor.disc_names:
            raise v.ParameterError(f"--unbalance: unknown disc {d!r} (discs: {', '.join(rotor.disc_names)})")
    ub = unbalance_set(rotor, discs, ns.eccentricity)
    return model, rotor, ub, factors


def _add_runup(sub):
    p = sub.add_parser("runup", help="run-up transient of disc 1: its peak, envelope and (optionally) time trace",
                       description="Run-up from --speed-start to --speed-end at --alpha (Sec. 4.1, Fig. 4). "
                       "Defaults: the Fig. 4 case (unbalance on discs 2 and 3, e = 2e-5 m, r_u = 1.2, "
                       "alpha = 500 rad/s^2, delta = 0.015 mm) with the preset's calibrated stiffness reading. "
                       "The peak is the largest radius of the trace; the envelope the largest radius in each "
                       "window of --revolutions inner revolutions.")
    p.add_argument("--alpha", type=float, default=500.0, help="angular acceleration, rad/s^2 (> 0)")
    p.add_argument("--speed-start", type=float, default=0.0, help="rad/s (>= 0)")
    p.add_argument("--speed-end", type=float, default=1500.0, help="rad/s (> start)")
    p.add_argument("--forcing", choices=("exact", "paper"), default="exact",
                   help="exact run-up force (default) or Eq. (3) as printed")
    p.add_argument("--revolutions", type=float, default=1.0,
                   help="envelope window, inner revolutions (default 1; 5 = the common period at r_u = 1.2)")
    p.add_argument("--n-modes", type=int, default=None, help="Ritz modes (default: msds.solvers.runup.N_MODES)")
    p.add_argument("--trace", action="store_true", help="include the time trace t, speed, x, y in the JSON")
    _add_response_options(p)
    p.set_defaults(run=_run_runup)


def _run_runup(ns):
    from . import _validate as v
    from .solvers.runup import N_MODES, envelope, runup

    v.positive("--alpha", ns.alpha)
    v.nonnegative("--speed-start", ns.speed_start)
    if not ns.speed_end > ns.speed_start:
        raise v.ParameterError(f"--speed-end must be > --speed-start={ns.speed_start!r}, got {ns.speed_end!r}")
    v.positive("--revolutions", ns.revolutions)
    n_modes = N_MODES if ns.n_modes is None else ns.n_modes
    v.in_range("--n-modes", n_modes, 1, 10000)
    model, rotor, ub, factors = _response_setup(ns)
    res = runup(rotor, ub, speed_start=ns.speed_start, speed_end=ns.speed_end, alpha=ns.alpha, factors=factors,
                forcing=ns.forcing, n_modes=n_modes, cutoff=1e-9)
    env = envelope(res, revolutions=ns.revolutions)
    amp, at = (env.amplitude, env.speed_at_max) if factors is None else (env.amplitude[0], env.speed_at_max[0])
    peak_speed, peak_amp = float(np.ravel(res.peak_speed)[0]), float(np.ravel(res.peak_amplitude)[0])
    payload = {"peak_speed": peak_speed, "peak_amplitude": peak_amp, "speed": env.speed, "amplitude": amp,
               "speed_at_max": at, "revolutions": ns.revolutions, "disc": res.disc, **ns.stiffness,
               "forcing": ns.forcing, "dt": res.dt, "steps": int(res.t.size - 1), "ritz_modes": res.n_modes}
    if ns.trace:
        payload["trace"] = {"t": res.t, "speed": res.speed, "x": np.ravel(res.x), "y": np.ravel(res.y)}
    _emit(payload, ns.json, f"run-up {ns.speed_start:g}-{ns.speed_end:g} rad/s at {ns.alpha:g} rad/s^2: peak "
          f"{peak_amp * 1e6:.3f} um at {peak_speed:.1f} rad/s ({res.t.size - 1} steps of {res.dt:.3g} s, "
          f"{res.n_modes} Ritz modes; stiffness {_reading_label(ns.stiffness)})")


def _reading_label(st):
    if st["stiffness_model"] != "literal":
        return st["stiffness_model"]
    return (f"literal = Eq. (13) as printed ({st.get('section', 'pi/64')}, {st.get('units', 'SI')}), "
            "dimensionally inconsistent")


def _add_steady(sub):
    p = sub.add_parser("steady", help="steady-state orbit and amplitude of disc 1 at constant speed",
                       description="Steady-state response at --speed (both unbalance frequencies superposed).")
    p.add_argument("--speed", type=float, required=True, help="inner-rotor speed, rad/s (> 0)")
    p.add_argument("--points-per-rev", type=int, default=64)
    _add_response_options(p, samples=True)
    p.set_defaults(run=_run_steady)


def _read_samples(path, n_cols):
    from pathlib import Path

    from . import _validate as v

    pth = Path(path)
    if not pth.is_file():
        raise v.ParameterError(f"--samples file {path!r} does not exist")
    rows = []
    for i, line in enumerate(pth.read_text().splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        try:
            vals = [float(x) for x in line.replace(";", ",").split(",")]
        except ValueError:
            raise v.ParameterError(f"--samples {path}: line {i} is not comma-separated numbers: {line!r}") from None
        if len(vals) == 1:
            vals = vals * n_cols
        if len(vals) != n_cols:
            raise v.ParameterError(f"--samples {path}: line {i} has {len(vals)} values, expected 1 or {n_cols}")
        rows.append(vals)
    if not rows:
        raise v.ParameterError(f"--samples {path}: no rows")
    arr = np.array(rows)
    v.positive("--samples values", arr)
    return arr


def _run_steady(ns):
    from . import _validate as v
    from .fe.assembly import sleeve_stiffness
    from .solvers.harmonic import steady_state

    v.positive("--speed", ns.speed)
    v.in_range("--points-per-rev", ns.points_per_rev, 4, 100000)
    if getattr(ns, "factors_file", False) and ns.samples is None:
        raise v.ParameterError("--factors-file needs --samples")
    model, rotor, ub, factors = _response_setup(ns)
    if ns.samples is not None:
        rows = _read_samples(ns.samples, len(model.sleeves))
        if ns.factors_file:
            f = rows
        else:  # interference rows: each sleeve's K_i(delta) over the nominal K_i
            opts = {k: x for k, x in ns.stiffness.items() if k != "stiffness_model"}
            ki = np.array([sleeve_stiffness(model, ns.stiffness["stiffness_model"], interference=row, **opts)
                           for row in rows])
            f = ki / rotor.sleeve_K_i
        ss = steady_state(rotor, ns.speed, ub, factors=f, points_per_rev=ns.points_per_rev)
        payload = {"speed": ns.speed, "amplitudes": ss.amplitude, "n_samples": int(f.shape[0]), **ns.stiffness}
        human = f"{f.shape[0]} samples at {ns.speed:g} rad/s: amplitude {ss.amplitude.min() * 1e6:.4f}-" \
                f"{ss.amplitude.max() * 1e6:.4f} um"
    else:
        ss = steady_state(rotor, ns.speed, ub, factors=factors, points_per_rev=ns.points_per_rev)
        payload = {"speed": ns.speed, "amplitude": float(ss.amplitude), "orbit": {"t": ss.t, "x": ss.x, "y": ss.y},
                   **ns.stiffness}
        human = f"steady state at {ns.speed:g} rad/s: amplitude Z = {float(ss.amplitude) * 1e6:.4f} um"
    _emit(payload, ns.json, human)



# ---------------------------------------------------------------- interval
def _add_interval(sub):
    p = sub.add_parser("interval", help="Chebyshev interval analysis of a run-up or a steady state",
                       description="Bounds of disc 1's response when the interference fits are intervals "
                       "(Sec. 3.2, 4.2, 4.3).")
    kinds = p.add_subparsers(dest="kind", required=True, parser_class=_Parser)
    for kind in ("runup", "steady"):
        q = kinds.add_parser(kind, help=f"interval {kind}")
        q.add_argument("--uncertainty", type=float, required=True, help="uncertain degree U in (0, 1)")
        q.add_argument("--variables", choices=("fits", "shared", "stiffness"), default="fits",
                       help="three independent fits (default), one shared fit, or Eq. (15) on the stiffness")
        q.add_argument("--order", type=int, default=4, help="expansion order n (default 4)")
        q.add_argument("--points", type=int, default=None, help="points per variable m >= n + 1 (default n + 1)")
        q.add_argument("--grid", choices=("tensor", "sparse"), default="tensor")
        q.add_argument("--level", type=int, default=2, help="sparse-grid level (default 2)")
        q.add_argument("--bounds", choices=("scan", "inclusion"), default="scan")
        q.add_argument("--delta", type=float, default=None, help="nominal interference, m (default: the preset's "
                       "1.5e-5)")
        q.add_argument("--stiffness-model", default=None,
                       choices=("shaft", "bonded", "partial", "contracted", "literal"),
                       help="default: the preset's calibrated reading (literal = Eq. 13 as printed, pi/64, SI)")
        q.add_argument("--section", choices=("pi/64", "pi/4"), default=None,
                       help="for --stiffness-model literal (default pi/64)")
        q.add_argument("--speed-ratio", type=float, default=1.2)
        q.add_argument("--unbalance", default="disc2,disc3")
        q.add_argument("--eccentricity", type=float, default=2e-5)
        if kind == "runup":
            q.add_argument("--alpha", type=float, default=500.0)
            q.add_argument("--speed-start", type=float, default=0.0)
            q.add_argument("--speed-end", type=float, default=1500.0)
            q.add_argument("--target", choices=("envelope", "trace", "peak"), default="envelope",
                           help="what Eq. (17) expands: the envelope (default), x(t) itself, or the peak alone")
            q.add_argument("--revolutions", type=float, default=1.0, help="envelope window, inner revolutions")
            q.add_argument("--n-modes", type=int, default=None, help="Ritz modes (default N_MODES)")
        else:
            q.add_argument("--speed", type=float, default=580.0)
        q.add_argument("--sensitivity", action="store_true",
                       help="add Sobol indices and one-at-a-time bands of each fit (from the surrogate, no solves)")
        q.add_argument("--json", action="store_true")
        q.set_defaults(run=_run_interval)


def _run_interval(ns):
    from . import _validate as v
    from .uncertainty import RotorProblem, interval_analysis

    v.in_range("--uncertainty", ns.uncertainty, 0.0, 1.0, low_open=True, high_open=True)
    v.in_range("--order", ns.order, 0, 20)
    points = ns.order + 1 if ns.points is None else ns.points
    if points < ns.order + 1:
        raise v.ParameterError(f"--points must be >= --order + 1 = {ns.order + 1}, got {points}")
    v.in_range("--points", points, 1, 30)
    v.in_range("--level", ns.level, 0, 6)
    if ns.delta is not None:
        v.positive("--delta", ns.delta)
    v.positive("--speed-ratio", ns.speed_ratio)
    v.nonnegative("--eccentricity", ns.eccentricity)
    discs = tuple(x.strip() for x in ns.unbalance.split(",") if x.strip())
    from .presets.paper_rotor import paper_model

    known = tuple(d.name for d in paper_model().discs)
    if not discs:
        raise v.ParameterError("--unbalance must name at least one disc")
    for d in discs:
        if d not in known:
            raise v.ParameterError(f"--unbalance: unknown disc {d!r} (discs: {', '.join(known)})")
    if ns.bounds == "inclusion" and ns.grid == "sparse":
        raise v.ParameterError("--bounds inclusion needs --grid tensor")
    if ns.sensitivity and ns.grid != "tensor":
        raise v.ParameterError("--sensitivity needs --grid tensor (the indices come from the tensor surrogate)")
    if ns.section is not None and ns.stiffness_model != "literal":
        raise v.ParameterError("--section needs --stiffness-model literal")
    opts = (("section", ns.section),) if ns.section is not None else ()
    kw = dict(response=ns.kind, variables=ns.variables, degree=ns.uncertainty, delta=ns.delta,
              stiffness_model=ns.stiffness_model, stiffness_options=opts, unbalance=discs,
              eccentricity=ns.eccentricity, speed_ratio=ns.speed_ratio)
    if ns.kind == "runup":
        from .solvers.runup import N_MODES

        v.positive("--alpha", ns.alpha)
        v.nonnegative("--speed-start", ns.speed_start)
        if not ns.speed_end > ns.speed_start:
            raise v.ParameterError(f"--speed-end must be > --speed-start={ns.speed_start!r}, got {ns.speed_end!r}")
        v.positive("--revolutions", ns.revolutions)
        kw.update(alpha=ns.alpha, speed_start=ns.speed_start, speed_end=ns.speed_end, target=ns.target,
                  revolutions=ns.revolutions, n_modes=N_MODES if ns.n_modes is None else ns.n_modes)
    else:
        v.positive("--speed", ns.speed)
        kw.update(speed=ns.speed)
    prob = RotorProblem(**kw)
    signed = ns.kind == "runup" and ns.target == "trace"
    res = interval_analysis(prob, prob.r, order=ns.order, points=points, grid=ns.grid, level=ns.level,
                            bounds=ns.bounds, signed=signed)
    by = {k: a["lambda_peak"] for k, a in res.alternatives.items()}
    st = {"stiffness_model": prob.stiffness_model, **dict(prob.stiffness_options)}
    base = {"variables": ns.variables, "uncertainty": ns.uncertainty, **st, "delta": prob.delta,
            "method": res.method, "evaluations": res.evaluations, "bounds": ns.bounds, "lambda_by_bounds": by}
    others = ", ".join(f"{k} {x:.4%}" for k, x in by.items())
    if ns.kind == "steady":
        payload = {"nominal": float(res.nominal), "lower": float(res.lower), "upper": float(res.upper),
                   "lambda": res.lambda_peak, **base}
        human = (f"steady {ns.speed:g} rad/s: Z = {float(res.nominal) * 1e6:.4f} um in "
                 f"[{float(res.lower) * 1e6:.4f}, {float(res.upper) * 1e6:.4f}], lambda = {res.lambda_peak:.4%} "
                 f"(bounds: {others}; {res.evaluations} solves)")
    elif ns.target == "peak":
        payload = {"nominal": float(res.nominal), "lower": float(res.lower), "upper": float(res.upper),
                   "lambda_peak": res.lambda_peak, "target": ns.target, **base}
        human = f"run-up peak: lambda_peak = {res.lambda_peak:.4%} (bounds: {others}; {res.evaluations} solves)"
    else:
        payload = {"speed": prob.axis(), "nominal": res.nominal, "lower": res.lower, "upper": res.upper,
                   "lambda_peak": res.lambda_peak, "lambda_max": res.lambda_max, "target": ns.target,
                   "revolutions": ns.revolutions, **base}
        human = (f"run-up ({ns.target}): lambda_peak = {res.lambda_peak:.4%}, lambda_max = {res.lambda_max:.4%} "
                 f"(bounds: {others}; {res.evaluations} solves)")
    if ns.sensitivity:
        from .uncertainty.sensitivity import sensitivity_summary

        names = ["all fits"] if ns.variables == "shared" else [s.name for s in prob.model().sleeves]
        payload["sensitivity"] = sens = sensitivity_summary(res, names)
        sob = sens["sobol"]
        human += "\nSobol (uniform): " + ", ".join(
            f"{n} S={a:.3f} S_T={b:.3f}" for n, a, b in zip(names, sob["first_order"], sob["total"]))
    _emit(payload, ns.json, human)


# ---------------------------------------------------------------- reproduce
def _add_reproduce(sub):
    p = sub.add_parser("reproduce", help="recompute every figure and number of the paper, without Jupyter",
                       description="Write every paper figure (PNG) and DIR/reproduction.json: a list of "
                       "{figure, quantity, paper, ours, unit, model}.")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    p.add_argument("--quick", action="store_true", help="short run-ups and fewer points (about 30 s)")
    p.add_argument("--json", action="store_true", help="also print the rows as JSON on stdout")
    p.set_defaults(run=_run_reproduce)


def _run_reproduce(ns):
    from .reproduce import write

    rows = write(ns.out, quick=ns.quick)
    _emit(rows, ns.json, f"wrote {len(rows)} rows to {ns.out}/reproduction.json and the figures to {ns.out}/")


# ---------------------------------------------------------------- main
def build_parser():
    parser = _Parser(prog="python -m msds", description="msds: the magnetically suspended dual-rotor companion")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    _add_stiffness(sub)
    _add_model(sub)
    _add_modes(sub)
    _add_runup(sub)
    _add_steady(sub)
    _add_interval(sub)
    _add_reproduce(sub)
    return parser


def main(argv=None):
    """Run the command line; returns the exit status."""
    try:
        ns = build_parser().parse_args(argv)
        ns.run(ns)
    except _UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except (ParameterError, ValueError) as exc:
        print(f"python -m msds: error: {exc}".replace("\n", " "), file=sys.stderr)
        return 2
    except BrokenPipeError:  # e.g. piped into head: not an error of ours
        sys.stderr.close()
        return 0
    return 0
