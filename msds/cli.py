"""Command line: ``python -m msds SUBCOMMAND ... [--json]``.

JSON goes to stdout, human-readable text to stderr.  Exit status 0 on
success, 2 on bad input with exactly one line on stderr (no traceback).

One error boundary (:func:`main`) turns every input-caused failure into that one line: a
:class:`~msds.ParameterError`, an unreadable or undecodable file, an overflow, a NaN (NumPy's
floating-point warnings are errors inside a command), memory or recursion exhaustion.  The JSON
holds finite numbers only: a NaN or an infinity anywhere in a result is an error naming the
quantity, never ``NaN`` in the output (which is not JSON) nor a silent ``null``.

Every number on the command line is checked against a physical range (the constants below) before
any work, and the expensive commands estimate their work first and refuse past a limit that the
message names with the option that raises it.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings

import numpy as np

from ._validate import INTERFERENCE_MAX, ParameterError

__all__ = ["main", "MAX_DOFS", "MAX_STEPS", "MAX_MEMORY_GIB", "MAX_SAMPLES"]

#: Largest model (degrees of freedom) the commands accept.  The dense eigen-solves are cubic in the
#: DOFs: at 800 DOFs one state-space solve takes about 2 s here, a default 151-speed Campbell run 5 min.
MAX_DOFS = 800
#: Default ceiling on the time steps of one run-up (``--max-steps``); the paper's run-up takes 17,189.
MAX_STEPS = 1_000_000
#: Default ceiling on the memory of one run-up, steady batch or interval study, GiB (``--max-memory``).
MAX_MEMORY_GIB = 2.0
#: Most rows a ``--samples`` file may hold (each is one deterministic solve in one batch).
MAX_SAMPLES = 10_000
_MAX_SAMPLE_FILE_BYTES = 16 << 20

# Physical ranges of the command-line numbers (SI).  Beyond them the model is meaningless and the
# arithmetic overflows; the bounds are generous, not tight.
_SPEED_MAX = 1e5          # rad/s (about 955,000 rpm)
_ALPHA_MAX = 1e6          # rad/s^2
_LENGTH_MAX = 10.0        # m: radii
_ECCENTRICITY_MAX = 1.0   # m
_INTERFERENCE_MAX = INTERFERENCE_MAX  # m
_MODULUS_MAX = 1e13       # Pa (diamond: 1.2e12)
_RATIO_MAX = 100.0        # speed ratio
_FACTOR_MAX = 1e6         # sleeve stiffness factor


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


def _nonfinite(obj):
    """``(path, value)`` of the first NaN or infinity in a payload, or None (iterative walk)."""
    stack = [("", obj)]
    while stack:
        path, x = stack.pop()
        if isinstance(x, dict):
            stack.extend((f"{path}.{k}" if path else str(k), y) for k, y in reversed(list(x.items())))
        elif isinstance(x, (list, tuple)):
            stack.extend((f"{path}[{i}]", y) for i, y in reversed(list(enumerate(x))))
        elif isinstance(x, np.ndarray):
            if x.dtype.kind in "fc":
                bad = ~np.isfinite(x)
                if bad.any():
                    i = np.unravel_index(np.argmax(bad), x.shape)
                    return f"{path}[{', '.join(map(str, i))}]", x[i].item()
            elif x.dtype.kind == "O":
                stack.append((path, x.tolist()))
        elif isinstance(x, (float, complex, np.floating, np.complexfloating)) and not np.isfinite(x):
            return path, x
    return None


def _emit(payload, as_json, human):
    """Print ``payload`` as JSON (stdout, with ``--json``) and ``human`` (stderr); a non-finite number is an error."""
    bad = _nonfinite(payload)
    if bad is not None:
        raise ParameterError(f"the result {bad[0]} is {bad[1]!r}, not a finite number: an input is outside the "
                             "range the model represents")
    if as_json:
        json.dump(_jsonable(payload), sys.stdout, indent=2, sort_keys=False, allow_nan=False)
        sys.stdout.write("\n")
    print(human, file=sys.stderr)


def _range(flag, value, low, high, *, low_open=False, unit=""):
    """``low <= value <= high`` with a message naming the flag and the physical range."""
    from . import _validate as v

    return v.in_range(flag + (f" ({unit})" if unit else ""), value, low, high, low_open=low_open)


def _work_options(p, *, steps=False, solves=False):
    """The options that raise the work guards (see :func:`_guard_memory`)."""
    if steps:
        p.add_argument("--max-steps", type=int, default=MAX_STEPS,
                       help=f"refuse a run-up of more time steps than this (default {MAX_STEPS:,})")
    if solves:
        from .uncertainty.analysis import MAX_EVALUATIONS

        p.add_argument("--max-solves", type=int, default=MAX_EVALUATIONS,
                       help=f"refuse an interval study of more deterministic solves (default {MAX_EVALUATIONS})")
    p.add_argument("--max-memory", type=float, default=MAX_MEMORY_GIB, metavar="GIB",
                   help=f"refuse a computation estimated to need more memory, GiB (default {MAX_MEMORY_GIB:g})")


def _guard_memory(ns, nbytes, what):
    from . import _validate as v

    v.positive("--max-memory", ns.max_memory)
    if nbytes > ns.max_memory * 2**30:
        raise v.ParameterError(f"{what} needs about {nbytes / 2**30:.3g} GiB, more than --max-memory "
                               f"{ns.max_memory:g} GiB; make it smaller or raise --max-memory")


def _runup_work(rotor, speed_start, speed_end, alpha, batch, n_modes=None, factors=None, method=None):
    """``(steps, bytes, t_end, dt)``: the run-up's time steps and memory, by the solver's own step rule.

    The grid comes from :func:`msds.solvers.runup.march_grid` for ``method`` on the same Ritz basis the
    run-up uses (``n_modes`` lowest modes of the nominal rotor), with the batch's stiffness factors; per step
    the solver keeps the modal forcing on the half-step grid and the load history, and per point of the output
    trace every sample's trace.  A lower bound (:func:`~msds.solvers.runup.min_steps`) comes first, so that a
    hopeless request is refused before any eigen-solve.
    """
    from .solvers.runup import DEFAULT_METHOD, N_MODES, march_grid, min_steps, reduce

    method = DEFAULT_METHOD if method is None else method
    t_end = (speed_end - speed_start) / alpha
    floor = min_steps(rotor, speed_start=speed_start, alpha=alpha, t_end=t_end, method=method)
    if floor > 10 * MAX_STEPS:
        return floor, 8.0 * floor * (2 + 3 * batch), t_end, t_end / floor
    red = reduce(rotor, max_frequency=0.0, n_modes=N_MODES if n_modes is None else n_modes)
    grid = march_grid(red, speed_start=speed_start, alpha=alpha, t_end=t_end, factors=factors, method=method)
    n_patterns = 4 * rotor.speed_ratios.size
    r = red.basis.shape[1]
    # Per step: the modal forcing and load history (shared); per trace point and sample, the march's trace and
    # its contiguous copies (x, y) and the radius the envelope takes: about 5 doubles (etd-bands: its
    # displacement, velocity and acceleration per step, 6 values, and the dense trace).
    per_step = 2 * (1 + n_patterns + r) + (6 * batch if grid.bands is not None else 0)
    return grid.n_steps, 8.0 * (grid.n_steps * per_step + grid.n_points * 5 * batch), t_end, grid.dt


def _steady_bytes(rotor, batch, revolutions, points_per_rev, ratios):
    """Memory of a batch of steady states: the batched stiffness and complex dynamic matrices (with the
    solver's copy), and the orbit and search grids (complex, per excitation frequency)."""
    n_t = points_per_rev * revolutions + 1
    n_s = revolutions * 2 * max(ratios, default=1.0) * 16 + 1
    return float(batch) * (40.0 * rotor.n_dof**2 + 64.0 * max(len(ratios), 1) * (n_t + n_s) + 16.0 * n_t)


def _guard_runup(ns, rotor, batch, what="runup", *, n_modes=None, factors=None):
    from . import _validate as v

    v.in_range("--max-steps", ns.max_steps, 1, 10**12)
    steps, nbytes, t_end, dt = _runup_work(rotor, ns.speed_start, ns.speed_end, ns.alpha, batch, n_modes, factors,
                                           method=ns.method)
    if steps > ns.max_steps:
        raise v.ParameterError(
            f"{what}: {t_end:.4g} s of run-up in steps of {'at most ' if ns.method == 'etd-bands' else ''}"
            f"{dt:.3g} s needs at least "
            f"{f'{steps:,}' if steps < 10**12 else f'{t_end / dt:.3g}'} time steps, more "
            f"than --max-steps {ns.max_steps:,}; raise --alpha, lower --speed-end, or raise --max-steps")
    _guard_memory(ns, nbytes, f"{what}: {steps:,} time steps" + (f" for {batch} samples" if batch > 1 else ""))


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

    # Check the inputs here so that the message names the flag the user typed.
    for flag, val in (("--E-shaft", ns.E_shaft), ("--E-sleeve", ns.E_sleeve)):
        _range(flag, val, 0.0, _MODULUS_MAX, low_open=True, unit="Pa")
    for flag, val in (("--nu-shaft", ns.nu_shaft), ("--nu-sleeve", ns.nu_sleeve)):
        v.in_range(flag, val, -1.0, 0.5, low_open=True, high_open=True)
    _range("--delta", ns.delta, 0.0, _INTERFERENCE_MAX, low_open=True, unit="m")
    for flag, val in (("--sleeve-outer-radius", ns.sleeve_outer_radius), ("--shaft-outer-radius",
                      ns.shaft_outer_radius)):
        _range(flag, val, 0.0, _LENGTH_MAX, low_open=True, unit="m")
    _range("--shaft-inner-radius", ns.shaft_inner_radius, 0.0, _LENGTH_MAX, unit="m")
    v.in_range("--eta", ns.eta, 0.0, 1.0)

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
    p.add_argument("--subdivide", type=int, default=1,
                   help=f"split every element into N (mesh studies; the model may have at most {MAX_DOFS} DOFs)")
    p.add_argument("--speed-ratio", type=float, default=None,
                   help="set a shaft's speed ratio (its spin over the reference speed, in (0, 100]): the shaft "
                   "named by --shaft, by default the one shaft whose ratio is not 1 (the paper's outer rotor) or "
                   "the only shaft")
    p.add_argument("--shaft", default=None, metavar="NAME", help="the shaft --speed-ratio sets")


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
    names = [s.name for s in model.shafts]
    if ns.shaft is not None and ns.speed_ratio is None:
        raise v.ParameterError("--shaft names the shaft --speed-ratio sets; give --speed-ratio too")
    if ns.speed_ratio is not None:
        _range("--speed-ratio", ns.speed_ratio, 0.0, _RATIO_MAX, low_open=True)
        if ns.shaft is not None and ns.shaft not in names:
            raise v.ParameterError(f"--shaft: unknown shaft {ns.shaft!r} (shafts: {', '.join(names)})")
        if ns.shaft is None and len([s for s in model.shafts if s.speed_ratio != 1.0 or len(names) == 1]) != 1:
            ratios = ", ".join(f"{s.name}={s.speed_ratio:g}" for s in model.shafts)
            raise v.ParameterError(f"--speed-ratio is ambiguous for this model (speed ratios {ratios}): name the "
                                   "shaft with --shaft NAME")
        model = model.with_speed_ratio(ns.speed_ratio, shaft=ns.shaft)
    v.in_range("--subdivide", ns.subdivide, 1, 64)
    n_dof = 4 * sum(ns.subdivide * (len(s.nodes) - 1) + 1 for s in model.shafts)
    if n_dof > MAX_DOFS:
        src = f"--subdivide {ns.subdivide}" if ns.subdivide != 1 else (f"--model {ns.model}" if ns.model else "model")
        raise v.ParameterError(f"{src}: the model would have {n_dof} DOFs, more than the {MAX_DOFS} the command "
                               "line handles (the dense eigen-solves grow with the cube of the DOFs)")
    if ns.subdivide != 1:
        model = model.subdivided(ns.subdivide)
    ns.stiffness = _stiffness_reading(ns)
    return model, assemble(model, **ns.stiffness)


def _stiffness_reading(ns):
    """The sleeve stiffness model and options: the flag, else the preset's reading, else 'contracted'."""
    from .presets.paper_rotor import paper_stiffness

    if ns.stiffness_model is not None:
        return {"stiffness_model": ns.stiffness_model}
    return paper_stiffness() if getattr(ns, "model", None) is None else {"stiffness_model": "contracted"}


def _disc(ns, rotor):
    """The output disc: ``--disc`` or the model's first disc."""
    from . import _validate as v

    if not rotor.disc_names:
        raise v.ParameterError("--disc: the model has no discs, so there is no output disc")
    if ns.disc is None:
        return rotor.disc_names[0]
    if ns.disc not in rotor.disc_names:
        raise v.ParameterError(f"--disc: unknown disc {ns.disc!r} (discs: {', '.join(rotor.disc_names)})")
    return ns.disc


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


def matrices(rotor):
    """The arrays ``model --matrices`` writes, with a ``README`` (array of lines) stating their conventions."""
    names = rotor.dofs.shaft_names
    readme = [
        "msds assembled rotor matrices (SI units).",
        "DOFs: per node [x, y, theta_x, theta_y]; nodes shaft by shaft in shaft_names order, each shaft's nodes "
        "in increasing z.",
        "M (kg, kg m^2), K (N/m, N m/rad), C (N s/m): the nominal matrices, sleeve stiffness factors 1.",
        "G_<shaft>: that shaft's gyroscopic matrix per unit of its OWN spin speed (rad/s).",
        "speed_ratios[s]: spin speed of shaft_names[s] over the reference speed omega; at reference speed omega "
        "the equation of motion is M q'' + (C + omega * sum_s speed_ratios[s] * G_<shaft_names[s]>) q' + K q = f.",
        "disc_dofs[d] = global (x, y) DOF of disc_names[d]; disc_mass in kg.",
    ]
    arrays = {"M": rotor.M, "K": rotor.K, "C": rotor.C, "disc_dofs": rotor.disc_dofs, "disc_mass": rotor.disc_mass,
              "disc_names": np.array(rotor.disc_names, dtype=str), "shaft_names": np.array(names, dtype=str),
              "speed_ratios": np.asarray(rotor.speed_ratios, dtype=float), "README": np.array(readme, dtype=str)}
    for i, s in enumerate(names):
        arrays[f"G_{s}"] = rotor.G[i]
    return arrays


def _add_model(sub):
    p = sub.add_parser("model", help="the assembled rotor model (nodes, elements, discs, bearings) or its matrices",
                       description="Print the assembled model as JSON, or write its matrices to an .npz file.")
    _add_model_source(p)
    p.add_argument("--matrices", metavar="FILE.npz", default=None,
                   help="write M, K, C, G_<shaft> (per unit of that shaft's own spin speed), speed_ratios, "
                   "shaft_names, disc_dofs, disc_mass, disc_names and a README to FILE.npz")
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
        if not out.parent.is_dir():
            raise v.ParameterError(f"--matrices: folder {str(out.parent)!r} does not exist")
        if out.is_dir():
            raise v.ParameterError(f"--matrices: {ns.matrices!r} is a folder, not a file")
        arrays = matrices(rotor)
        try:
            with open(out, "wb") as fh:
                np.savez(fh, **arrays)
        except OSError as exc:
            raise v.ParameterError(f"--matrices: cannot write {ns.matrices!r} ({exc.strerror or exc})") from None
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
    _range("--speeds START", a, 0.0, _SPEED_MAX, unit="rad/s")
    _range("--speeds STOP", b, 0.0, _SPEED_MAX, unit="rad/s")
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
    _range("--speeds START", a, 0.0, _SPEED_MAX, unit="rad/s")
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
    p.add_argument("--disc", default=None, metavar="NAME", help="output disc (default: the model's first disc)")
    p.add_argument("--unbalance", default=None, help="comma-separated discs carrying unbalance (default: disc2,disc3 "
                   "for the preset, the Fig. 4 case; every disc of a --model file)")
    p.add_argument("--eccentricity", type=float, default=2e-5,
                   help="e, m in [0, 1] (default 2e-5); each disc's own mass")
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

    _range("--eccentricity", ns.eccentricity, 0.0, _ECCENTRICITY_MAX, unit="m")
    model, rotor = _load(ns)
    n_sl = len(model.sleeves)
    factors = None
    if ns.delta is not None:
        if not n_sl:
            raise v.ParameterError("--delta: the model has no AMB sleeves")
        d = _floats(ns.delta, "--delta", n_sl)
        d = d * n_sl if len(d) == 1 else d
        _range("--delta", d, 0.0, _INTERFERENCE_MAX, low_open=True, unit="m")
        # Factors on the nominal rotor (not a rebuilt one): the Ritz basis, and so the answer, is the
        # same as the interval analysis computes for the same sample.
        from .fe.assembly import sleeve_stiffness

        opts = {k: x for k, x in ns.stiffness.items() if k != "stiffness_model"}
        factors = sleeve_stiffness(model, ns.stiffness["stiffness_model"], interference=d, **opts) / rotor.sleeve_K_i
    elif ns.stiffness_factor is not None:
        if not n_sl:
            raise v.ParameterError("--stiffness-factor: the model has no AMB sleeves")
        f = _floats(ns.stiffness_factor, "--stiffness-factor", n_sl)
        factors = (f * n_sl if len(f) == 1 else f)
        _range("--stiffness-factor", factors, 0.0, _FACTOR_MAX, low_open=True)
    if ns.unbalance is None:
        ns.unbalance = ",".join(rotor.disc_names) if ns.model is not None else "disc2,disc3"
    discs = [x.strip() for x in ns.unbalance.split(",") if x.strip()]
    if not discs:
        raise v.ParameterError("--unbalance must name at least one disc")
    for d in discs:
        if d not in rotor.disc_names:
            raise v.ParameterError(f"--unbalance: unknown disc {d!r} (discs: {', '.join(rotor.disc_names)})")
    ub = unbalance_set(rotor, discs, ns.eccentricity)
    return model, rotor, ub, factors


def _add_march_options(p):
    """--method and --precision of a run-up's time march (msds.solvers.runup.transient)."""
    from .solvers.runup import DEFAULT_METHOD, METHODS

    p.add_argument("--method", choices=METHODS, default=DEFAULT_METHOD,
                   help=f"time march (default {DEFAULT_METHOD}): etd-bands, exponential RK4 whose steps follow the "
                   "speed (its trace is a dense output); etd, the same on uniform steps (about 4x slower, a smaller "
                   "error in the step); rk4, classical RK4 (the reference)")
    p.add_argument("--precision", choices=("double", "single"), default="double",
                   help="arithmetic of the etd-bands march (single: only with --method etd-bands)")


def _march_kw(ns):
    """transient() keywords of --method/--precision, with the one-line error of a bad combination."""
    from . import _validate as v

    if ns.precision != "double" and ns.method != "etd-bands":
        raise v.ParameterError(f"--precision {ns.precision} needs --method etd-bands, got --method {ns.method}")
    return {"method": ns.method, "precision": ns.precision}


def _add_runup(sub):
    p = sub.add_parser("runup", help="run-up transient of disc 1: its peak, envelope and (optionally) time trace",
                       description="Run-up from --speed-start to --speed-end at --alpha (Sec. 4.1, Fig. 4). "
                       "Defaults: the Fig. 4 case (unbalance on discs 2 and 3, e = 2e-5 m, r_u = 1.2, "
                       "alpha = 500 rad/s^2, delta = 0.015 mm) with the preset's calibrated stiffness reading. "
                       "The peak is the largest radius of the trace; the envelope the largest radius in each "
                       "window of --revolutions inner revolutions.")
    p.add_argument("--alpha", type=float, default=500.0, help="angular acceleration, rad/s^2, in (0, 1e6]")
    p.add_argument("--speed-start", type=float, default=0.0, help="rad/s, in [0, 1e5]")
    p.add_argument("--speed-end", type=float, default=1500.0, help="rad/s (> start, <= 1e5)")
    p.add_argument("--forcing", choices=("exact", "paper"), default="exact",
                   help="exact run-up force (default) or Eq. (3) as printed")
    p.add_argument("--revolutions", type=float, default=None,
                   help="envelope window, reference revolutions (default: one revolution of the slowest unbalanced "
                   "shaft, 1 for the paper's rotor; 5 = the common period at r_u = 1.2)")
    p.add_argument("--n-modes", type=int, default=None, help="Ritz modes (default: msds.solvers.runup.N_MODES)")
    p.add_argument("--trace", action="store_true", help="include the time trace t, speed, x, y in the JSON")
    _add_march_options(p)
    _add_response_options(p)
    _work_options(p, steps=True)
    p.set_defaults(run=_run_runup)


def _check_runup_speeds(ns):
    from . import _validate as v

    _range("--alpha", ns.alpha, 0.0, _ALPHA_MAX, low_open=True, unit="rad/s^2")
    _range("--speed-start", ns.speed_start, 0.0, _SPEED_MAX, unit="rad/s")
    _range("--speed-end", ns.speed_end, 0.0, _SPEED_MAX, unit="rad/s")
    if not ns.speed_end > ns.speed_start:
        raise v.ParameterError(f"--speed-end must be > --speed-start={ns.speed_start!r}, got {ns.speed_end!r}")


def _run_runup(ns):
    from . import _validate as v
    from .solvers.harmonic import _amb_journals, excitation_ratios
    from .solvers.runup import N_MODES, envelope, runup

    _check_runup_speeds(ns)
    if ns.revolutions is not None:
        v.positive("--revolutions", ns.revolutions)
    n_modes = N_MODES if ns.n_modes is None else ns.n_modes
    v.in_range("--n-modes", n_modes, 1, 10000)
    model, rotor, ub, factors = _response_setup(ns)
    disc = _disc(ns, rotor)
    ratios = excitation_ratios(rotor, ub)
    revolutions = 1.0 / min(ratios) if ns.revolutions is None else ns.revolutions
    march = _march_kw(ns)
    _guard_runup(ns, rotor, 1, n_modes=n_modes, factors=factors)
    # The AMB journals are traced too (the air gap limits them, not the disc): one run, a few tenths more time.
    journals = bool(_amb_journals(rotor))
    res = runup(rotor, ub, speed_start=ns.speed_start, speed_end=ns.speed_end, alpha=ns.alpha, factors=factors,
                forcing=ns.forcing, n_modes=n_modes, cutoff=1e-9, disc=disc, journals=journals, **march)
    env = envelope(res, revolutions=revolutions)
    amp, at = (env.amplitude, env.speed_at_max) if factors is None else (env.amplitude[0], env.speed_at_max[0])
    peak_speed, peak_amp = float(np.ravel(res.peak_speed)[0]), float(np.ravel(res.peak_amplitude)[0])
    payload = {"peak_speed": peak_speed, "peak_amplitude": peak_amp, "speed": env.speed, "amplitude": amp,
               "speed_at_max": at, "revolutions": revolutions, "excitation_ratios": list(ratios), "disc": disc,
               **ns.stiffness,
               "forcing": ns.forcing, "method": ns.method, "precision": ns.precision, "dt": res.dt,
               "steps": int(res.steps), "time_points": int(res.t.size), "ritz_modes": res.n_modes}
    if ns.trace:
        payload["trace"] = {"t": res.t, "speed": res.speed, "x": np.ravel(res.x), "y": np.ravel(res.y)}
    journal_peaks = {name: float(np.ravel(res.journal_peak_amplitude[..., k])[0]) for k, name in enumerate(res.journals)}
    payload["journal_peak_amplitudes"] = journal_peaks
    payload["warnings"] = _air_gap_warnings(rotor, journal_peaks, "the run-up")
    for w in payload["warnings"]:
        print(f"warning: {w}", file=sys.stderr)
    _emit(payload, ns.json, f"run-up {ns.speed_start:g}-{ns.speed_end:g} rad/s at {ns.alpha:g} rad/s^2: peak "
          f"{peak_amp * 1e6:.3f} um at {peak_speed:.1f} rad/s ({res.steps} steps of "
          f"{'at most ' if ns.method == 'etd-bands' else ''}{res.dt:.3g} s, "
          f"{res.n_modes} Ritz modes; stiffness {_reading_label(ns.stiffness)})")


def _reading_label(st):
    if st["stiffness_model"] != "literal":
        return st["stiffness_model"]
    return (f"literal = Eq. (13) as printed ({st.get('section', 'pi/64')}, {st.get('units', 'SI')}), "
            "dimensionally inconsistent")


def _warning_line(message, category, filename, lineno, file=None, line=None):
    """A library warning (e.g. :class:`msds.solvers.runup.StepAccuracyWarning`) as one line on stderr."""
    print(f"warning: {message}", file=sys.stderr)


def _air_gap_warnings(rotor, journal_radii, where):
    """Warnings for every AMB journal whose largest radius (m; ``journal_radii``: AMB name -> radius, or an array
    of a batch's radii) exceeds that AMB's air gap (the linearised bearing's limit).  The gap limits the journal,
    the shaft node the AMB acts on, not a disc: a disc's orbit may be larger than the gap without any contact."""
    gaps = {b.name: dict(b.physics)["air_gap"] for b in rotor.model.bearings
            if "air_gap" in dict(getattr(b, "physics", ()) or ())}
    out = []
    for name, radius in journal_radii.items():
        if name not in gaps:
            continue
        r, gap = float(np.max(radius)), gaps[name]
        if r > gap:
            out.append(f"{where}: the journal at {name} reaches {r * 1e3:.3g} mm, beyond its AMB air gap "
                       f"{gap * 1e3:.3g} mm: the rotor would touch the stator, and the linearised bearing model "
                       "does not hold there")
    return out


def _add_steady(sub):
    p = sub.add_parser("steady", help="steady-state orbit and amplitude of one disc (default disc 1) at constant speed",
                       description="Steady-state response at --speed (every unbalance frequency superposed) over "
                       "the common period of the excited shafts' frequencies; the amplitude is the orbit's exact "
                       "largest radius.")
    p.add_argument("--speed", type=float, required=True, help="inner-rotor (reference) speed, rad/s, in (0, 1e5]")
    p.add_argument("--points-per-rev", type=int, default=64, help="orbit samples per reference revolution "
                   "(4-10000; the amplitude does not depend on it)")
    _add_response_options(p, samples=True)
    _work_options(p)
    p.set_defaults(run=_run_steady)


def _read_samples(path, n_cols):
    from pathlib import Path

    from . import _validate as v

    pth = Path(path)
    if not pth.is_file():
        raise v.ParameterError(f"--samples file {path!r} does not exist" if not pth.exists() else
                               f"--samples {path!r} is not a file")
    try:
        if pth.stat().st_size > _MAX_SAMPLE_FILE_BYTES:
            raise v.ParameterError(f"--samples {path}: larger than {_MAX_SAMPLE_FILE_BYTES >> 20} MiB")
        text = pth.read_bytes().decode("utf-8")
    except OSError as exc:
        raise v.ParameterError(f"--samples {path}: cannot read it ({exc.strerror or exc})") from None
    except UnicodeDecodeError as exc:
        raise v.ParameterError(f"--samples {path}: not UTF-8 text (offset {exc.start})") from None
    rows = []
    for i, line in enumerate(text.splitlines(), 1):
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
        if len(rows) > MAX_SAMPLES:
            raise v.ParameterError(f"--samples {path}: more than {MAX_SAMPLES} rows (MAX_SAMPLES)")
    if not rows:
        raise v.ParameterError(f"--samples {path}: no rows")
    return np.array(rows)


def _run_steady(ns):
    from . import _validate as v
    from .fe.assembly import sleeve_stiffness
    from .solvers.harmonic import common_period, excitation_ratios, journal_amplitudes, steady_state

    _range("--speed", ns.speed, 0.0, _SPEED_MAX, low_open=True, unit="rad/s")
    v.in_range("--points-per-rev", ns.points_per_rev, 4, 10000)
    if getattr(ns, "factors_file", False) and ns.samples is None:
        raise v.ParameterError("--factors-file needs --samples")
    model, rotor, ub, factors = _response_setup(ns)
    disc = _disc(ns, rotor)
    revs = common_period(excitation_ratios(rotor, ub))
    if ns.samples is not None:
        if not model.sleeves:
            raise v.ParameterError("--samples: the model has no AMB sleeves")
        rows = _read_samples(ns.samples, len(model.sleeves))
        _guard_memory(ns, _steady_bytes(rotor, rows.shape[0], revs, ns.points_per_rev, excitation_ratios(rotor, ub)),
                      f"steady: {rows.shape[0]} samples")
        if ns.factors_file:
            _range("--samples values (stiffness factors)", rows, 0.0, _FACTOR_MAX, low_open=True)
            f = rows
        else:  # interference rows: each sleeve's K_i(delta) over the nominal K_i
            _range("--samples values (interference)", rows, 0.0, _INTERFERENCE_MAX, low_open=True, unit="m")
            opts = {k: x for k, x in ns.stiffness.items() if k != "stiffness_model"}
            ki = np.array([sleeve_stiffness(model, ns.stiffness["stiffness_model"], interference=row, **opts)
                           for row in rows])
            f = ki / rotor.sleeve_K_i
        ss = steady_state(rotor, ns.speed, ub, factors=f, points_per_rev=ns.points_per_rev, disc=disc)
        payload = {"speed": ns.speed, "amplitudes": ss.amplitude, "n_samples": int(f.shape[0]), "disc": disc,
                   **ns.stiffness}
        human = f"{f.shape[0]} samples at {ns.speed:g} rad/s: amplitude {ss.amplitude.min() * 1e6:.4f}-" \
                f"{ss.amplitude.max() * 1e6:.4f} um"
    else:
        ss = steady_state(rotor, ns.speed, ub, factors=factors, points_per_rev=ns.points_per_rev, disc=disc)
        payload = {"speed": ns.speed, "amplitude": float(ss.amplitude), "orbit": {"t": ss.t, "x": ss.x, "y": ss.y},
                   "disc": disc, "revolutions": ss.revolutions, **ns.stiffness}
        human = f"steady state at {ns.speed:g} rad/s: amplitude Z = {float(ss.amplitude) * 1e6:.4f} um"
    f_all = f if ns.samples is not None else factors
    journals = journal_amplitudes(rotor, ns.speed, ub, factors=f_all)
    payload["journal_amplitudes"] = journals
    payload["warnings"] = _air_gap_warnings(rotor, journals, "the steady orbit")
    for w in payload["warnings"]:
        print(f"warning: {w}", file=sys.stderr)
    _emit(payload, ns.json, human)



# ---------------------------------------------------------------- interval
def _add_interval(sub):
    p = sub.add_parser("interval", help="Chebyshev interval analysis of a run-up or a steady state",
                       description="Bounds of one disc's response (default disc 1) when the interference fits "
                       "are intervals (Sec. 3.2, 4.2, 4.3), on the paper's rotor.")
    kinds = p.add_subparsers(dest="kind", required=True, parser_class=_Parser)
    for kind in ("runup", "steady"):
        q = kinds.add_parser(kind, help=f"interval {kind}")
        q.add_argument("--uncertainty", type=float, required=True, help="uncertain degree U in (0, 1)")
        q.add_argument("--variables", choices=("fits", "shared", "stiffness"), default="fits",
                       help="three independent fits (default), one shared fit, or Eq. (15) on the stiffness")
        q.add_argument("--order", type=int, default=4, help="expansion order n (default 4)")
        q.add_argument("--points", type=int, default=None, help="points per variable m >= n + 1 (default n + 1); "
                       "a tensor study makes m^r + 1 solves (r = 3 variables, 1 for --variables shared)")
        q.add_argument("--grid", choices=("tensor", "sparse"), default="tensor")
        q.add_argument("--level", type=int, default=None, help="sparse-grid level (with --grid sparse; default 2)")
        q.add_argument("--bounds", choices=("scan", "inclusion"), default="scan")
        q.add_argument("--delta", type=float, default=None, help="nominal interference, m (default: the preset's "
                       "1.5e-5)")
        q.add_argument("--stiffness-model", default=None,
                       choices=("shaft", "bonded", "partial", "contracted", "literal"),
                       help="default: the preset's calibrated reading (literal = Eq. 13 as printed, pi/64, SI)")
        q.add_argument("--section", choices=("pi/64", "pi/4"), default=None,
                       help="for --stiffness-model literal (default pi/64)")
        q.add_argument("--speed-ratio", type=float, default=1.2, help="the outer rotor's speed ratio, in (0, 100]")
        q.add_argument("--disc", default=None, metavar="NAME", help="output disc (default disc1, the first)")
        q.add_argument("--unbalance", default="disc2,disc3", help="comma-separated discs (at least one)")
        q.add_argument("--eccentricity", type=float, default=2e-5, help="e, m, in (0, 1]")
        if kind == "runup":
            q.add_argument("--alpha", type=float, default=500.0, help="rad/s^2, in (0, 1e6]")
            q.add_argument("--speed-start", type=float, default=0.0, help="rad/s, in [0, 1e5]")
            q.add_argument("--speed-end", type=float, default=1500.0, help="rad/s (> start, <= 1e5)")
            q.add_argument("--target", choices=("envelope", "trace", "peak"), default="envelope",
                           help="what Eq. (17) expands: the envelope (default), x(t) itself, or the peak alone")
            q.add_argument("--revolutions", type=float, default=1.0, help="envelope window, inner revolutions")
            q.add_argument("--n-modes", type=int, default=None, help="Ritz modes (default N_MODES)")
            _add_march_options(q)
        else:
            q.add_argument("--speed", type=float, default=580.0, help="rad/s, in (0, 1e5]")
        q.add_argument("--sensitivity", action="store_true",
                       help="add Sobol indices and one-at-a-time bands of each fit (from the surrogate, no solves)")
        _work_options(q, steps=kind == "runup", solves=True)
        q.add_argument("--json", action="store_true")
        q.set_defaults(run=_run_interval)


def _run_interval(ns):
    from . import _validate as v
    from .uncertainty import RotorProblem, interval_analysis, n_evaluations, vertices

    v.in_range("--uncertainty", ns.uncertainty, 0.0, 1.0, low_open=True, high_open=True)
    v.in_range("--order", ns.order, 1, 63)
    points = ns.order + 1 if ns.points is None else ns.points
    if points < ns.order + 1:
        raise v.ParameterError(f"--points must be >= --order + 1 = {ns.order + 1}, got {points}")
    v.in_range("--points", points, 1, 64)
    if ns.level is not None and ns.grid != "sparse":
        raise v.ParameterError("--level needs --grid sparse (the tensor grid has --order and --points)")
    ns.level = 2 if ns.level is None else ns.level
    v.in_range("--level", ns.level, 1, 6)
    v.in_range("--max-solves", ns.max_solves, 1, 10**9)
    if ns.delta is not None:
        _range("--delta", ns.delta, 0.0, _INTERFERENCE_MAX, low_open=True, unit="m")
    _range("--speed-ratio", ns.speed_ratio, 0.0, _RATIO_MAX, low_open=True)
    # e = 0 makes every response zero, and lambda = 0/0.
    _range("--eccentricity", ns.eccentricity, 0.0, _ECCENTRICITY_MAX, low_open=True, unit="m")
    discs = tuple(x.strip() for x in ns.unbalance.split(",") if x.strip())
    if not discs:
        raise v.ParameterError(f"--unbalance must name at least one disc, got {ns.unbalance!r}")
    from .presets.paper_rotor import paper_model

    known = tuple(d.name for d in paper_model().discs)
    for d in discs:
        if d not in known:
            raise v.ParameterError(f"--unbalance: unknown disc {d!r} (discs: {', '.join(known)})")
    disc = known[0] if ns.disc is None else ns.disc
    if disc not in known:
        raise v.ParameterError(f"--disc: unknown disc {disc!r} (discs: {', '.join(known)})")
    if ns.bounds == "inclusion" and ns.grid == "sparse":
        raise v.ParameterError("--bounds inclusion needs --grid tensor")
    if ns.sensitivity and ns.grid != "tensor":
        raise v.ParameterError("--sensitivity needs --grid tensor (the indices come from the tensor surrogate)")
    if ns.section is not None and ns.stiffness_model != "literal":
        raise v.ParameterError("--section needs --stiffness-model literal")
    opts = (("section", ns.section),) if ns.section is not None else ()
    kw = dict(response=ns.kind, variables=ns.variables, degree=ns.uncertainty, delta=ns.delta,
              stiffness_model=ns.stiffness_model, stiffness_options=opts, unbalance=discs,
              eccentricity=ns.eccentricity, speed_ratio=ns.speed_ratio, disc=disc)
    if ns.kind == "runup":
        from .solvers.runup import N_MODES

        _check_runup_speeds(ns)
        v.positive("--revolutions", ns.revolutions)
        kw.update(alpha=ns.alpha, speed_start=ns.speed_start, speed_end=ns.speed_end, target=ns.target,
                  revolutions=ns.revolutions, n_modes=N_MODES if ns.n_modes is None else ns.n_modes, **_march_kw(ns))
    else:
        _range("--speed", ns.speed, 0.0, _SPEED_MAX, low_open=True, unit="rad/s")
        kw.update(speed=ns.speed)
    prob = RotorProblem(**kw)
    n = n_evaluations(prob.r, order=ns.order, points=points, grid=ns.grid, level=ns.level)
    if n > ns.max_solves:
        how = f"{points}^{prob.r} + 1" if ns.grid == "tensor" else f"level {ns.level} in {prob.r} variables"
        raise v.ParameterError(f"interval: the study needs {n:,} deterministic solves ({how}), more than --max-solves "
                               f"{ns.max_solves}; lower --order/--points/--level or raise --max-solves")
    rotor = prob.rotor()  # the nominal: its size and speed ratios set the work
    if ns.kind == "runup":
        _guard_runup(ns, rotor, n, "interval runup", n_modes=prob.n_modes,
                     factors=prob.factors(vertices(prob.r)))
    else:
        from .solvers.harmonic import common_period

        ratios = sorted({1.0, ns.speed_ratio})
        _guard_memory(ns, _steady_bytes(rotor, n, common_period(ratios), 64, ratios), f"interval steady: {n} solves")
    by_target, axis = {}, None
    if ns.kind == "runup" and ns.grid == "tensor" and points == ns.order + 1:
        # One batch of run-ups gives every reading of Eq. (17): the envelope, x(t) and the peak itself.
        from .uncertainty import runup_bands

        bands = runup_bands(prob, order=ns.order, targets=tuple(dict.fromkeys(("peak", ns.target))))
        res = bands[ns.target]
        # The abscissa of the runs themselves: beyond 1 +/- ETD_DEVIATION a batch's time grid depends on its samples
        # (each is checked for stability), so the problem's own grid (RotorProblem.time, from the box's vertices)
        # need not be theirs.
        axis = bands["trace_speed"] if ns.target == "trace" else bands["speed"]
        by_target = {k: bands[k].alternatives[ns.bounds]["lambda_peak"] for k in bands if k in ("peak", ns.target)}
        if ns.bounds != "scan":
            res = _with_bounds(res, ns.bounds)
    else:
        signed = ns.kind == "runup" and ns.target == "trace"
        res = interval_analysis(prob, prob.r, order=ns.order, points=points, grid=ns.grid, level=ns.level,
                                bounds=ns.bounds, signed=signed, max_evaluations=ns.max_solves)
    by = {k: a["lambda_peak"] for k, a in res.alternatives.items()}
    st = {"stiffness_model": prob.stiffness_model, **dict(prob.stiffness_options)}
    base = {"variables": ns.variables, "uncertainty": ns.uncertainty, **st, "delta": prob.delta, "disc": disc,
            "method": res.method, "evaluations": res.evaluations, "bounds": ns.bounds, "lambda_by_bounds": by}
    if ns.kind == "runup":
        base["time_march"] = {"method": ns.method, "precision": ns.precision}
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
        lam = by_target.get("peak", res.lambda_peak)
        axis = prob.axis() if axis is None else axis
        if np.shape(axis) != np.shape(res.nominal):
            raise v.ParameterError(f"interval runup --target {ns.target}: the runs' time grid ({np.size(res.nominal)} "
                                   f"points) is not the problem's ({np.size(axis)}): the sleeve factors reach beyond "
                                   "the range where every batch shares one grid; use --grid tensor with --points = "
                                   "--order + 1 (the default), which reports the runs' own grid")
        payload = {"speed": axis, "nominal": res.nominal, "lower": res.lower, "upper": res.upper,
                   "lambda_peak": lam, "lambda_of_bands": res.lambda_peak, "lambda_max": res.lambda_max,
                   "lambda_by_target": by_target, "target": ns.target, "revolutions": ns.revolutions, **base}
        human = (f"run-up: lambda of the peak amplitude = {lam:.4%}; {ns.target} bands: peak of the bounds "
                 f"{res.lambda_peak:.4%}, largest pointwise {res.lambda_max:.4%} (bounds: {others}; "
                 f"{res.evaluations} solves)")
    if ns.sensitivity:
        from .uncertainty.sensitivity import sensitivity_summary

        names = ["all fits"] if ns.variables == "shared" else [s.name for s in prob.model().sleeves]
        payload["sensitivity"] = sens = sensitivity_summary(res, names)
        sob = sens["sobol"]
        human += "\nSobol (uniform): " + ", ".join(
            f"{n} S={a:.3f} S_T={b:.3f}" for n, a, b in zip(names, sob["first_order"], sob["total"]))
    _emit(payload, ns.json, human)


def _with_bounds(res, bounds):
    """The same interval result with the bounds of another method (from ``res.alternatives``)."""
    import dataclasses

    a = res.alternatives[bounds]
    return dataclasses.replace(res, lower=a["lower"], upper=a["upper"], lambda_pointwise=a["lambda_pointwise"],
                               lambda_peak=a["lambda_peak"], lambda_max=a["lambda_max"],
                               method=res.method.replace("bounds=scan", f"bounds={bounds}"))


# ---------------------------------------------------------------- reproduce
def _add_reproduce(sub):
    p = sub.add_parser("reproduce", help="recompute every figure and number of the paper, without Jupyter",
                       description="Write every paper figure (PNG) and DIR/reproduction.json: a list of "
                       "{figure, quantity, paper, ours, unit, model}.")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (created; not empty)")
    p.add_argument("--quick", action="store_true", help="short run-ups and fewer points (about 30 s)")
    p.add_argument("--json", action="store_true", help="also print the rows as JSON on stdout")
    p.set_defaults(run=_run_reproduce)


def _check_out_dir(flag, path):
    """A folder we may create or write into: not empty, not a file, not under a file."""
    from pathlib import Path

    from . import _validate as v

    if not path.strip():
        raise v.ParameterError(f"{flag} must name a folder, got {path!r}")
    p = Path(path)
    for q in (p, *p.parents):
        if q.exists():
            if not q.is_dir():
                raise v.ParameterError(f"{flag} {path!r}: {str(q)!r} is a file, not a folder" if q == p else
                                       f"{flag} {path!r}: {str(q)!r} is a file, so no folder can be made under it")
            break
    return p


def _run_reproduce(ns):
    from . import _validate as v
    from .reproduce import write

    _check_out_dir("--out", ns.out)
    try:
        rows = write(ns.out, quick=ns.quick)
    except OSError as exc:
        raise v.ParameterError(f"--out {ns.out!r}: cannot write {exc.filename or ''} ({exc.strerror or exc})") from None
    _emit(rows, ns.json, f"wrote {len(rows)} rows to {ns.out}/reproduction.json and the figures to {ns.out}/")


# ---------------------------------------------------------------- calibrate
def _add_calibrate(sub):
    p = sub.add_parser("calibrate", help="calibrate the preset to the paper's run-up peak and lambda (or check it)",
                       description="Calibrate the unknown layout, AMB physics and inter-shaft bearing so that disc 1's "
                       "run-up peak sits at 580 rad/s and lambda of that peak at a 90 % uncertain degree is 5 % "
                       "(msds.calibration).  --check evaluates both targets at the register's values (about 10 s); "
                       "the full run (Sobol screen, run-ups, lambda ranking, Nelder-Mead) takes about 30-60 min.")
    p.add_argument("--check", action="store_true", help="only evaluate the targets at the register's values")
    p.add_argument("--n-screen", type=int, default=4096, help="Sobol points of the screen (default 4096)")
    p.add_argument("--seed", type=int, default=2, help="Sobol seed (default 2: the register's values)")
    p.add_argument("--write-preset", action="store_true", help="write the result into msds/presets/paper.toml")
    p.add_argument("--json", action="store_true", help="print JSON on stdout")
    p.set_defaults(run=_run_calibrate)


def _run_calibrate(ns):
    from . import _validate as v
    from .calibration import calibrate, check, write_register

    if ns.check:
        out = check()
        _emit(out, ns.json, f"peak {out['peak_speed']:.2f} rad/s, lambda(90 %) {out['lambda_peak']:.3%}: "
              + ("both targets met" if out["success"] else "a target is MISSED"))
        return
    v.in_range("--n-screen", ns.n_screen, 16, 2**16)
    res = calibrate(n_screen=ns.n_screen, seed=ns.seed, progress=lambda msg: print(msg, file=sys.stderr, flush=True))
    if ns.write_preset:
        write_register(res.values)
    _emit(res.to_dict(), ns.json, f"calibrated: peak {res.peak_speed:.2f} rad/s, lambda(90 %) {res.lambda_peak:.3%}, "
          f"success {res.success}" + ("; written to the preset" if ns.write_preset else ""))


# ---------------------------------------------------------------- identifiability
def _add_identifiability(sub):
    p = sub.add_parser("identifiability", help="how far the paper's numbers pin the model down",
                       description="Evaluate every calibration candidate whose converged run-up peak lies within "
                       "--window of 580 rad/s: lambda of the peak at 90 %, the Fig. 8-9 lambdas, the mode behind "
                       "the peak (msds.identifiability); write the table to --out.")
    p.add_argument("--candidates", metavar="FILE.json", default=None,
                   help="a calibration record (python -m msds calibrate --json); default: the preset's")
    p.add_argument("--window", type=float, default=0.03, help="relative window around 580 rad/s (default 0.03)")
    p.add_argument("--out", required=True, metavar="FILE.json", help="where to write the table")
    p.add_argument("--json", action="store_true", help="also print the table as JSON on stdout")
    p.set_defaults(run=_run_identifiability)


def _run_identifiability(ns):
    from pathlib import Path

    from . import _validate as v
    from .identifiability import sensitivity, study
    from .presets import calibration_record

    v.in_range("--window", ns.window, 0.0, 1.0, low_open=True)
    out = Path(ns.out)
    if not out.parent.is_dir():  # before the study, which takes minutes, not after it
        raise v.ParameterError(f"--out: the folder {str(out.parent)!r} does not exist")
    if ns.candidates is None:
        record = calibration_record()
    else:
        try:
            record = json.loads(Path(ns.candidates).read_text())
        except json.JSONDecodeError as exc:
            raise v.ParameterError(f"--candidates: {ns.candidates!r} is not JSON ({exc})") from None
        if not isinstance(record, dict) or "candidates" not in record:
            raise v.ParameterError(f"--candidates: {ns.candidates!r} must hold an object with a \"candidates\" list "
                                   "(as the calibration record does)")
    rows = study(record["candidates"], peak_window=ns.window,
                 progress=lambda msg: print(msg, file=sys.stderr, flush=True))
    table = {"window": ns.window, "rows": rows, "sensitivity": sensitivity(rows) if len(rows) >= 3 else {}}
    out.write_text(json.dumps(_jsonable(table), indent=1) + "\n")
    _emit(table, ns.json, f"{len(rows)} models within {ns.window:.0%} of 580 rad/s; table written to {ns.out}")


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
    _add_calibrate(sub)
    _add_identifiability(sub)
    return parser


def _given(argv, limit=160):
    """The command line as typed (for messages that cannot name one parameter)."""
    text = " ".join(argv)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def main(argv=None):
    """Run the command line; returns the exit status.

    The one error boundary: whatever an input makes fail ends here as exit status 2 and one line on
    stderr; NumPy floating-point warnings (overflow, invalid, division by zero) are errors inside it,
    so none is printed before that line.
    """
    argv = sys.argv[1:] if argv is None else [str(a) for a in argv]
    prog = "python -m msds"
    try:
        ns = build_parser().parse_args(argv)
        with np.errstate(over="raise", invalid="raise", divide="raise", under="ignore"), \
                warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)
            warnings.showwarning = _warning_line  # restored on leaving catch_warnings
            ns.run(ns)
    except _UsageError as exc:
        msg = str(exc)
    except BrokenPipeError:  # e.g. piped into head: not an error of ours
        sys.stderr.close()
        return 0
    except ParameterError as exc:
        msg = f"{prog}: error: {exc}"
    except UnicodeError as exc:
        msg = f"{prog}: error: an input is not valid text ({exc}) in: {_given(argv)}"
    except np.linalg.LinAlgError as exc:
        msg = (f"{prog}: error: the model's equations are singular ({exc}): is every shaft supported? in: "
               f"{_given(argv)}")
    except (FloatingPointError, OverflowError, RuntimeWarning, ZeroDivisionError) as exc:
        msg = (f"{prog}: error: a computation left the floating-point range ({exc}); bring the inputs into "
               f"physical ranges: {_given(argv)}")
    except MemoryError:
        msg = f"{prog}: error: not enough memory; make the model, the run or the study smaller: {_given(argv)}"
    except RecursionError:
        msg = f"{prog}: error: an input is nested too deeply: {_given(argv)}"
    except OSError as exc:
        what = f"{exc.filename!s}: " if exc.filename else ""
        msg = f"{prog}: error: {what}{exc.strerror or exc}"
    except ValueError as exc:
        msg = f"{prog}: error: {exc}"
    else:
        return 0
    print(msg.replace("\r", " ").replace("\n", " "), file=sys.stderr)
    return 2
