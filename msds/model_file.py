"""Declarative rotor model files (TOML): read with :func:`load_model`, write with :func:`dump_model`.

Format (SI units; every table is an array of tables)::

    name = "my rotor"                # optional, default "rotor"

    [[shaft]]
    name = "inner"
    nodes = [0.0, 0.1, 0.3]          # axial positions, m, strictly increasing (at least 2)
    outer_radius = 0.0125            # m, scalar or one per element
    inner_radius = 0.0075            # m, scalar or one per element (optional, default 0: solid)
    speed_ratio = 1.0                # spin / reference speed (optional, default 1)
    material = { E = 2.1e11, nu = 0.3, rho = 7850.0 }   # required: Pa, -, kg/m^3
    beam = "euler-bernoulli"         # or "timoshenko" (optional; default euler-bernoulli)
    shear_coefficient = 0.53         # Timoshenko kappa (optional; default Cowper's for the section)

    [[disc]]                         # either mass + Id + Ip ...
    name = "disc1"
    shaft = "inner"
    node = 1                         # node index on the shaft, 0-based
    mass = 10.5                      # kg
    Id = 0.042                       # kg m^2, diametral
    Ip = 0.083                       # kg m^2, polar
    # ... or geometry: density (kg/m^3), thickness (m), outer_radius (m),
    #     inner_radius (m, the bore; optional, default 0 = no bore)

    [[sleeve]]
    name = "amb1"
    shaft = "inner"
    node = 0                         # node carrying the sleeve's mass
    length = 0.04                    # m
    outer_radius = 0.03              # m
    interference = 1.5e-5            # radial, m (required)
    span = [0.0, 0.07]               # z-interval (m) whose elements take the fitted stiffness
    material = { E = 2.1e11, nu = 0.3, rho = 7850.0 }   # required

    [[bearing]]
    kind = "amb"                     # "amb" | "linear" | "intershaft"
    name = "AMB1"
    shaft = "inner"
    node = 0
    k_eq = 1.6e6                     # N/m; or the physics: air_gap, pole_area, turns, bias_current,
    c_eq = 1.7e3                     #   N s/m (default 0); sensor_gain, amplifier_gain, kp, kd (pole_half_angle)

    [[bearing]]
    kind = "linear"
    name = "B1"
    shaft = "inner"
    node = 2
    kxx = 1e6                        # N/m (required)
    kyy = 1e6                        # N/m (required)
    cxx = 100.0                      # N s/m; cxx, cyy, kxy, kyx, cxy, cyx default 0
    cyy = 100.0

    [[bearing]]
    kind = "intershaft"
    name = "IS"
    shaft_a = "inner"
    node_a = 2
    shaft_b = "outer"
    node_b = 0
    k = 5e7                          # N/m (required)
    c = 200.0                        # N s/m (optional, default 0)

Unknown keys are errors, so a typo never passes silently: the message names the file, the TOML path
(``rotor.toml: disc[2].mas``) and the closest known key.  Numbers must be TOML numbers (not strings
or booleans), node indices integers, and every value finite.  A file is at most
:data:`MAX_FILE_BYTES` long and nests at most :data:`MAX_DEPTH` levels.
"""

from __future__ import annotations

import difflib
import math
import tomllib
from pathlib import Path

from . import _validate as v
from .parameters import Disc, LinearBearing, MagneticBearing, Material, RotorModel, Shaft, ShaftBearing, Sleeve

__all__ = ["load_model", "loads_model", "dump_model", "MAX_FILE_BYTES", "MAX_DEPTH"]

#: Largest model file read, bytes (1 MiB: about 50,000 elements, far beyond what the dense solvers handle).
MAX_FILE_BYTES = 1 << 20
#: Deepest nesting of tables and arrays accepted (the format itself needs 4: [[shaft]] array -> table ->
#: material table -> value).
MAX_DEPTH = 6

_AMB_PHYSICS = ("air_gap", "pole_area", "turns", "bias_current", "sensor_gain", "amplifier_gain", "kp", "kd",
                "pole_half_angle")
_MATERIAL = ("E", "nu", "rho")
_TOP = ("name", "shaft", "disc", "sleeve", "bearing")

# Key sets per table: (required, optional).  The loader reads every value through a typed getter below.
_SHAFT = (("name", "nodes", "outer_radius", "material"), ("inner_radius", "speed_ratio", "beam", "shear_coefficient"))
_DISC_MASS = (("name", "shaft", "node", "mass", "Id", "Ip"), ())
_DISC_GEOMETRY = (("name", "shaft", "node", "density", "thickness", "outer_radius"), ("inner_radius",))
_SLEEVE = (("name", "shaft", "node", "length", "outer_radius", "interference", "span", "material"), ())
_AMB_EQ = (("kind", "name", "shaft", "node", "k_eq"), ("c_eq",))
_AMB_PHYS = (("kind", "name", "shaft", "node") + _AMB_PHYSICS[:-1], ("pole_half_angle",))
_LINEAR = (("kind", "name", "shaft", "node", "kxx", "kyy"), ("cxx", "cyy", "kxy", "kyx", "cxy", "cyx"))
_INTERSHAFT = (("kind", "name", "shaft_a", "node_a", "shaft_b", "node_b", "k"), ("c",))


def _type_name(x):
    return {bool: "a boolean", str: "a string", list: "an array", dict: "a table", int: "an integer",
            float: "a number"}.get(type(x), type(x).__name__)


class _Reader:
    """Typed access to one TOML table, every message prefixed with ``source: path``."""

    def __init__(self, source, path, table):
        self.source, self.path, self.t = source, path, table

    def error(self, key, msg):
        where = ".".join(p for p in (self.path, key) if p)
        return v.ParameterError(f"{self.source}: {where}: {msg}" if where else f"{self.source}: {msg}")

    def keys(self, required, optional=()):
        """Unknown keys first (with the closest known one), then missing keys."""
        known = tuple(required) + tuple(optional)
        for k in self.t:
            if k not in known:
                near = difflib.get_close_matches(k, known, n=1, cutoff=0.6)
                hint = f" (did you mean {near[0]!r}?)" if near else f" (known keys: {', '.join(known)})"
                raise self.error(k, f"unknown key{hint}")
        missing = [k for k in required if k not in self.t]
        if missing:
            raise self.error("", f"missing key{'s' if len(missing) > 1 else ''} {', '.join(missing)}")

    def number(self, key, default=None):
        x = self.t.get(key, default)
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            raise self.error(key, f"must be a number, got {_type_name(x)} ({x!r})")
        if not math.isfinite(x):
            raise self.error(key, f"must be finite, got {x!r}")
        return float(x)

    def numbers(self, key, default=None, *, scalar=False, length=None):
        x = self.t.get(key, default)
        if scalar and not isinstance(x, list):
            return self.number(key, default)
        if not isinstance(x, list):
            raise self.error(key, f"must be an array of numbers{' or a number' if scalar else ''}, got "
                                  f"{_type_name(x)} ({x!r})")
        if length is not None and len(x) != length:
            raise self.error(key, f"must hold {length} numbers, got {len(x)}")
        for i, y in enumerate(x):
            if isinstance(y, bool) or not isinstance(y, (int, float)):
                raise self.error(f"{key}[{i}]", f"must be a number, got {_type_name(y)} ({y!r})")
            if not math.isfinite(y):
                raise self.error(f"{key}[{i}]", f"must be finite, got {y!r}")
        return tuple(float(y) for y in x)

    def string(self, key, default=None):
        x = self.t.get(key, default)
        if not isinstance(x, str) or not x:
            raise self.error(key, f"must be a non-empty string, got {_type_name(x)} ({x!r})")
        return x

    def node(self, key, shafts, shaft):
        x = self.t[key]
        if isinstance(x, bool) or not isinstance(x, int):
            raise self.error(key, f"must be an integer node index (0-based), got {_type_name(x)} ({x!r})")
        n = shafts[shaft]
        if not 0 <= x < n:
            raise self.error(key, f"node {x} is outside shaft {shaft!r} (valid 0..{n - 1})")
        return x

    def shaft_ref(self, key, shafts):
        name = self.string(key)
        if name not in shafts:
            near = difflib.get_close_matches(name, list(shafts), n=1, cutoff=0.6)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            raise self.error(key, f"unknown shaft {name!r} (shafts: {', '.join(shafts)}){hint}")
        return name

    def material(self, key="material"):
        t = self.t[key]
        if not isinstance(t, dict):
            raise self.error(key, f"must be a table {{ E = Pa, nu = -, rho = kg/m^3 }}, got {_type_name(t)}")
        m = _Reader(self.source, f"{self.path}.{key}", t)
        m.keys(_MATERIAL)
        return m.build(Material, "", E=m.number("E"), nu=m.number("nu"), rho=m.number("rho"))

    def build(self, cls, key, *args, **kw):
        """``cls(*args, **kw)`` with its ParameterError prefixed by this table's path."""
        try:
            return cls(*args, **kw)
        except v.ParameterError as exc:
            raise self.error(key, str(exc)) from None


def _depth(obj):
    """Nesting depth of parsed TOML (iterative, so no input can exhaust the Python stack here)."""
    deepest, stack = 0, [(obj, 0)]
    while stack:
        x, d = stack.pop()
        deepest = max(deepest, d)
        if deepest > MAX_DEPTH:
            break
        if isinstance(x, dict):
            stack.extend((y, d + 1) for y in x.values())
        elif isinstance(x, list):
            stack.extend((y, d + 1) for y in x)
    return deepest


def _tables(source, d, key):
    x = d.get(key, [])
    if not isinstance(x, list) or not all(isinstance(t, dict) for t in x):
        raise v.ParameterError(f"{source}: {key}: must be an array of tables ([[{key}]] sections), got "
                               f"{_type_name(x)}")
    return [_Reader(source, f"{key}[{i}]", t) for i, t in enumerate(x)]


def loads_model(text, source="<string>"):
    """Parse a model from TOML text (see the module docstring for the format).

    Every error is a :class:`~msds.ParameterError` whose message starts with ``source`` and the TOML
    path of the offending key.
    """
    if not isinstance(text, str):
        raise v.ParameterError(f"{source}: model text must be a string, got {type(text).__name__}")
    if len(text.encode("utf-8", "surrogatepass")) > MAX_FILE_BYTES:
        raise v.ParameterError(f"{source}: larger than {MAX_FILE_BYTES} bytes (MAX_FILE_BYTES); a model file "
                               "that size is beyond what the dense solvers handle")
    try:
        d = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise v.ParameterError(f"{source}: not valid TOML ({exc})") from None
    except RecursionError:
        raise v.ParameterError(f"{source}: nested too deeply to parse (the format nests at most {MAX_DEPTH} "
                               "levels)") from None
    if _depth(d) > MAX_DEPTH:
        raise v.ParameterError(f"{source}: nested deeper than {MAX_DEPTH} levels (MAX_DEPTH); the format needs 4")
    top = _Reader(source, "", d)
    top.keys(("shaft",), ("name", "disc", "sleeve", "bearing"))
    if not d["shaft"]:
        raise v.ParameterError(f"{source}: shaft: at least one [[shaft]] is needed")

    shafts, n_nodes = [], {}
    for t in _tables(source, d, "shaft"):
        t.keys(*_SHAFT)
        name = t.string("name")
        if name in n_nodes:
            raise t.error("name", f"shaft name {name!r} is used twice")
        nodes = t.numbers("nodes")
        kappa = t.number("shear_coefficient") if "shear_coefficient" in t.t else None
        shafts.append(t.build(Shaft, "", name, nodes, t.numbers("outer_radius", scalar=True),
                              t.numbers("inner_radius", 0.0, scalar=True), t.material(),
                              t.number("speed_ratio", 1.0), t.string("beam", "euler-bernoulli"), kappa))
        n_nodes[name] = len(nodes)

    def at(t, key="shaft", node="node"):
        s = t.shaft_ref(key, n_nodes)
        return s, t.node(node, n_nodes, s)

    discs = []
    for t in _tables(source, d, "disc"):
        if "mass" in t.t or "Id" in t.t or "Ip" in t.t:
            t.keys(*_DISC_MASS)
            discs.append(t.build(Disc, "", t.string("name"), *at(t), t.number("mass"), t.number("Id"),
                                 t.number("Ip")))
        else:
            t.keys(*_DISC_GEOMETRY)
            discs.append(t.build(Disc.from_geometry, "", t.string("name"), *at(t), density=t.number("density"),
                                 thickness=t.number("thickness"), outer_radius=t.number("outer_radius"),
                                 inner_radius=t.number("inner_radius", 0.0)))
    sleeves = []
    for t in _tables(source, d, "sleeve"):
        t.keys(*_SLEEVE)
        sleeves.append(t.build(Sleeve, "", t.string("name"), *at(t), t.number("length"), t.number("outer_radius"),
                               t.material(), t.number("interference"), t.numbers("span", length=2)))
    bearings = []
    every_bearing_key = tuple(dict.fromkeys(k for ks in (_AMB_EQ, _AMB_PHYS, _LINEAR, _INTERSHAFT)
                                            for g in ks for k in g))
    for t in _tables(source, d, "bearing"):
        kind = t.t.get("kind")
        if kind is None:  # a misspelt "kind" is reported as that, with the suggestion
            t.keys(("kind",), every_bearing_key)
        if kind == "amb":
            if "k_eq" in t.t or "c_eq" in t.t:
                t.keys(*_AMB_EQ)
                bearings.append(t.build(MagneticBearing, "", t.string("name"), *at(t), t.number("k_eq"),
                                        t.number("c_eq", 0.0)))
            else:
                t.keys(*_AMB_PHYS)
                phys = {k: t.number(k) for k in _AMB_PHYSICS if k in t.t}
                bearings.append(t.build(MagneticBearing.from_physics, "", t.string("name"), *at(t), **phys))
        elif kind == "linear":
            t.keys(*_LINEAR)
            coef = {k: t.number(k, 0.0) for k in _LINEAR[0][4:] + _LINEAR[1]}
            bearings.append(t.build(LinearBearing, "", t.string("name"), *at(t), **coef))
        elif kind == "intershaft":
            t.keys(*_INTERSHAFT)
            bearings.append(t.build(ShaftBearing, "", t.string("name"), *at(t, "shaft_a", "node_a"),
                                    *at(t, "shaft_b", "node_b"), t.number("k"), t.number("c", 0.0)))
        else:
            near = difflib.get_close_matches(str(kind), ("amb", "linear", "intershaft"), n=1, cutoff=0.5)
            hint = f" (did you mean {near[0]!r}?)" if near and isinstance(kind, str) else ""
            raise t.error("kind", f"must be 'amb', 'linear' or 'intershaft', got {kind!r}{hint}")
    name = top.string("name", "rotor")
    try:
        return RotorModel(tuple(shafts), tuple(discs), tuple(sleeves), tuple(bearings), name=name)
    except v.ParameterError as exc:
        raise v.ParameterError(f"{source}: {exc}") from None


def load_model(path):
    """Read a model file (TOML, UTF-8, at most :data:`MAX_FILE_BYTES`) into a :class:`~msds.parameters.RotorModel`.

    Every error (a missing, unreadable, oversized, non-UTF-8 or malformed file) is a
    :class:`~msds.ParameterError` naming the file.
    """
    p = Path(path)
    try:
        if not p.exists():
            raise v.ParameterError(f"model file {str(path)!r} does not exist")
        if not p.is_file():
            raise v.ParameterError(f"model file {str(path)!r} is not a file")
        size = p.stat().st_size
        if size > MAX_FILE_BYTES:
            raise v.ParameterError(f"model file {str(path)!r}: {size} bytes, more than the {MAX_FILE_BYTES} "
                                   "(MAX_FILE_BYTES) a model file may have")
        data = p.read_bytes()
    except OSError as exc:
        raise v.ParameterError(f"model file {str(path)!r}: cannot read it ({exc.strerror or exc})") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise v.ParameterError(f"model file {str(path)!r}: not UTF-8 text (byte {data[exc.start]:#04x} at offset "
                               f"{exc.start})") from None
    return loads_model(text, source=str(path))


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
    if not isinstance(model, RotorModel):
        raise v.ParameterError(f"model must be a RotorModel, got {type(model).__name__}")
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
