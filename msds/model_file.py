"""Declarative rotor model files (TOML): read with :func:`load_model`, write with :func:`dump_model`.

Format (SI units; every table is an array of tables)::

    name = "my rotor"

    [[shaft]]
    name = "inner"
    nodes = [0.0, 0.1, 0.3]          # axial positions, m, increasing
    outer_radius = 0.0125            # m, scalar or one per element
    inner_radius = 0.0075            # m, scalar or one per element (default 0)
    speed_ratio = 1.0                # spin / reference speed (default 1)
    material = { E = 2.1e11, nu = 0.3, rho = 7850.0 }
    beam = "euler-bernoulli"         # or "timoshenko" (optional; default euler-bernoulli)
    shear_coefficient = 0.53         # Timoshenko kappa (optional; default Cowper's for the section)

    [[disc]]                         # either mass + Id + Ip ...
    name = "disc1"
    shaft = "inner"
    node = 1                         # node index on the shaft, 0-based
    mass = 10.5
    Id = 0.042
    Ip = 0.083
    # ... or geometry: density, thickness, outer_radius, inner_radius

    [[sleeve]]
    name = "amb1"
    shaft = "inner"
    node = 0
    length = 0.04
    outer_radius = 0.03
    interference = 1.5e-5            # radial, m
    span = [0.0, 0.07]               # z-interval whose elements take the fitted stiffness
    material = { E = 2.1e11, nu = 0.3, rho = 7850.0 }

    [[bearing]]
    kind = "amb"                     # "amb" | "linear" | "intershaft"
    name = "AMB1"
    shaft = "inner"
    node = 0
    k_eq = 1.6e6                     # or the physics: air_gap, pole_area, turns, bias_current,
    c_eq = 1.7e3                     #   sensor_gain, amplifier_gain, kp, kd (pole_half_angle)

    [[bearing]]
    kind = "linear"                  # kxx, kyy, cxx, cyy (kxy, kyx, cxy, cyx optional)
    ...

    [[bearing]]
    kind = "intershaft"              # shaft_a, node_a, shaft_b, node_b, k, c
    ...

Unknown keys are errors, so a typo never passes silently.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

from . import _validate as v
from .parameters import Disc, LinearBearing, MagneticBearing, Material, RotorModel, Shaft, ShaftBearing, Sleeve

__all__ = ["load_model", "loads_model", "dump_model"]

_AMB_PHYSICS = ("air_gap", "pole_area", "turns", "bias_current", "sensor_gain", "amplifier_gain", "kp", "kd",
                "pole_half_angle")


def _take(table, where, required, optional=()):
    missing = [k for k in required if k not in table]
    if missing:
        raise v.ParameterError(f"{where}: missing key(s) {', '.join(missing)}")
    extra = [k for k in table if k not in required and k not in optional]
    if extra:
        raise v.ParameterError(f"{where}: unknown key(s) {', '.join(extra)}")
    return table


def _material(t, where):
    if t is None:
        return Material()
    if not isinstance(t, dict):
        raise v.ParameterError(f"{where}: material must be a table {{E, nu, rho}}")
    _take(t, f"{where} material", (), ("E", "nu", "rho"))
    return Material(**{k: float(x) for k, x in t.items()})


def loads_model(text, source="<string>"):
    """Parse a model from TOML text (see the module docstring for the format)."""
    try:
        d = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise v.ParameterError(f"{source}: not valid TOML ({exc})") from None
    _take(d, source, ("shaft",), ("name", "disc", "sleeve", "bearing"))
    try:
        shafts = []
        for i, t in enumerate(d["shaft"]):
            w = f"{source}: shaft[{i}]"
            _take(t, w, ("name", "nodes", "outer_radius"),
                  ("inner_radius", "speed_ratio", "material", "beam", "shear_coefficient"))
            kappa = t.get("shear_coefficient")
            shafts.append(Shaft(t["name"], tuple(t["nodes"]), t["outer_radius"], t.get("inner_radius", 0.0),
                                _material(t.get("material"), w), float(t.get("speed_ratio", 1.0)),
                                t.get("beam", "euler-bernoulli"), None if kappa is None else float(kappa)))
        discs = []
        for i, t in enumerate(d.get("disc", [])):
            w = f"{source}: disc[{i}]"
            if "mass" in t:
                _take(t, w, ("name", "shaft", "node", "mass", "Id", "Ip"))
                discs.append(Disc(t["name"], t["shaft"], t["node"], float(t["mass"]), float(t["Id"]), float(t["Ip"])))
            else:
                _take(t, w, ("name", "shaft", "node", "density", "thickness", "outer_radius"), ("inner_radius",))
                discs.append(Disc.from_geometry(t["name"], t["shaft"], t["node"], density=t["density"],
                                                thickness=t["thickness"], outer_radius=t["outer_radius"],
                                                inner_radius=t.get("inner_radius", 0.0)))
        sleeves = []
        for i, t in enumerate(d.get("sleeve", [])):
            w = f"{source}: sleeve[{i}]"
            _take(t, w, ("name", "shaft", "node", "length", "outer_radius", "span"), ("interference", "material"))
            sleeves.append(Sleeve(t["name"], t["shaft"], t["node"], float(t["length"]), float(t["outer_radius"]),
                                  _material(t.get("material"), w), float(t.get("interference", 1.5e-5)),
                                  tuple(t["span"])))
        bearings = []
        for i, t in enumerate(d.get("bearing", [])):
            w = f"{source}: bearing[{i}]"
            kind = t.get("kind")
            body = {k: x for k, x in t.items() if k != "kind"}
            if kind == "amb":
                if "k_eq" in body:
                    _take(body, w, ("name", "shaft", "node", "k_eq"), ("c_eq",))
                    bearings.append(MagneticBearing(body["name"], body["shaft"], body["node"], float(body["k_eq"]),
                                                    float(body.get("c_eq", 0.0))))
                else:
                    _take(body, w, ("name", "shaft", "node") + _AMB_PHYSICS[:-1], ("pole_half_angle",))
                    phys = {k: float(body[k]) for k in _AMB_PHYSICS if k in body}
                    bearings.append(MagneticBearing.from_physics(body["name"], body["shaft"], body["node"], **phys))
            elif kind == "linear":
                _take(body, w, ("name", "shaft", "node", "kxx", "kyy"), ("cxx", "cyy", "kxy", "kyx", "cxy", "cyx"))
                bearings.append(LinearBearing(**{k: (x if k in ("name", "shaft", "node") else float(x))
                                                 for k, x in body.items()}))
            elif kind == "intershaft":
                _take(body, w, ("name", "shaft_a", "node_a", "shaft_b", "node_b", "k"), ("c",))
                bearings.append(ShaftBearing(body["name"], body["shaft_a"], body["node_a"], body["shaft_b"],
                                             body["node_b"], float(body["k"]), float(body.get("c", 0.0))))
            else:
                raise v.ParameterError(f"{w}: kind must be 'amb', 'linear' or 'intershaft', got {kind!r}")
        return RotorModel(tuple(shafts), tuple(discs), tuple(sleeves), tuple(bearings), name=d.get("name", "rotor"))
    except (TypeError, KeyError) as exc:
        raise v.ParameterError(f"{source}: malformed model ({exc})") from None
    except v.ParameterError as exc:
        msg = str(exc)
        raise v.ParameterError(msg if msg.startswith(source) else f"{source}: {msg}") from None


def load_model(path):
    """Read a model file (TOML) into a :class:`~msds.parameters.RotorModel`."""
    p = Path(path)
    if not p.is_file():
        raise v.ParameterError(f"model file {str(path)!r} does not exist")
    return loads_model(p.read_text(), source=str(path))


def _val(x):
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, str):
        return '"' + x.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(_val(y) for y in x) + "]"
    if isinstance(x, dict):
        return "{ " + ", ".join(f"{k} = {_val(y)}" for k, y in x.items()) + " }"
    if isinstance(x, int):
        return str(x)
    x = float(x)
    if not math.isfinite(x):
        raise v.ParameterError(f"cannot write non-finite value {x!r} to a model file")
    return repr(x)


def _mat(m):
    return {"E": m.E, "nu": m.nu, "rho": m.rho}


def dump_model(model: RotorModel) -> str:
    """Write ``model`` as TOML text that :func:`loads_model` reads back to an equal model."""
    lines = [f"name = {_val(model.name)}", ""]

    def table(kind, d):
        lines.append(f"[[{kind}]]")
        lines.extend(f"{k} = {_val(x)}" for k, x in d.items())
        lines.append("")

    for s in model.shafts:
        # beam and shear_coefficient only when not the defaults, so older files and their dumps stay identical
        beam = {} if s.beam == "euler-bernoulli" else {"beam": s.beam}
        kappa = {} if s.shear_coefficient is None else {"shear_coefficient": s.shear_coefficient}
        table("shaft", {"name": s.name, "nodes": list(s.nodes), "outer_radius": list(s.outer_radius),
                        "inner_radius": list(s.inner_radius), "speed_ratio": s.speed_ratio,
                        "material": _mat(s.material), **beam, **kappa})
    for d in model.discs:
        table("disc", {"name": d.name, "shaft": d.shaft, "node": int(d.node), "mass": d.mass, "Id": d.Id, "Ip": d.Ip})
    for s in model.sleeves:
        table("sleeve", {"name": s.name, "shaft": s.shaft, "node": int(s.node), "length": s.length,
                         "outer_radius": s.outer_radius, "interference": s.interference, "span": list(s.span),
                         "material": _mat(s.material)})
    for b in model.bearings:
        if isinstance(b, ShaftBearing):
            table("bearing", {"kind": "intershaft", "name": b.name, "shaft_a": b.shaft_a, "node_a": int(b.node_a),
                              "shaft_b": b.shaft_b, "node_b": int(b.node_b), "k": b.k, "c": b.c})
        elif isinstance(b, MagneticBearing):
            head = {"kind": "amb", "name": b.name, "shaft": b.shaft, "node": int(b.node)}
            phys = dict(b.physics)
            if phys:  # keep the physics so the file rebuilds the same bearing (k_i, k_s are derived)
                table("bearing", {**head, **{k: phys[k] for k in _AMB_PHYSICS}})
            else:
                table("bearing", {**head, "k_eq": b.k_eq, "c_eq": b.c_eq})
        else:
            table("bearing", {"kind": "linear", "name": b.name, "shaft": b.shaft, "node": int(b.node),
                              **{k: getattr(b, k) for k in ("kxx", "kyy", "cxx", "cyy", "kxy", "kyx", "cxy", "cyx")}})
    return "\n".join(lines)
