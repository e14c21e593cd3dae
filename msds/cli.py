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


# ---------------------------------------------------------------- main
def build_parser():
    parser = _Parser(prog="python -m msds", description="msds: the magnetically suspended dual-rotor companion")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    _add_stiffness(sub)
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
    return 0
