"""Property-based tests (hypothesis) of the model-file loader and the public API.

Random valid rotors (one to three shafts at rational speed ratios, discs, sleeves, linear, magnetic and
inter-shaft bearings) must load, assemble and solve without error to finite numbers, and their steady
response must not depend on the order of the shafts or on the numbering of the nodes (the rotor
mirrored end for end, which reverses every shaft's node numbering).  Random invalid input must raise
:class:`~msds.ParameterError` naming the parameter (and, for files, the file and the key).

Deterministic: ``derandomize=True`` fixes the examples, so CI sees the same ones every run; no example
database is written.  Run time: a few seconds.
"""

import dataclasses
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from msds._validate import ParameterError
from msds.fe import assemble
from msds.model_file import dump_model, loads_model
from msds.parameters import Disc, LinearBearing, MagneticBearing, Material, RotorModel, Shaft, ShaftBearing, Sleeve
from msds.solvers.harmonic import common_period, excitation_ratios, steady_state, unbalance_set

SETTINGS = dict(deadline=None, derandomize=True, database=None, suppress_health_check=[HealthCheck.too_slow])
#: Reordering the DOFs changes the rounding of the linear solves: a few 1e-12 on the paper rotor, more on a
#: random rotor near a lightly damped resonance (condition numbers up to about 1e8 here).
RTOL = 1e-7

RATIOS = (1.0, 1.2, 1.5, 2.0, 0.75)
STEEL = dict(E=2.1e11, nu=0.3, rho=7800.0)


@st.composite
def rotors(draw):
    """A supported rotor: every shaft on two grounded bearings, neighbours joined by an inter-shaft bearing."""
    n_shafts = draw(st.integers(1, 3))
    shafts, discs, sleeves, bearings = [], [], [], []
    for i in range(n_shafts):
        name = f"s{i}"
        lengths = draw(st.lists(st.floats(0.05, 0.4), min_size=1, max_size=5))
        z0 = draw(st.floats(0.0, 0.3))
        nodes = tuple(np.round(z0 + np.concatenate([[0.0], np.cumsum(lengths)]), 6))
        ro = draw(st.floats(0.01, 0.05))
        ri = draw(st.sampled_from([0.0, 0.5 * ro]))
        mat = Material(draw(st.floats(7e10, 2.2e11)), draw(st.floats(0.25, 0.35)), draw(st.floats(2700.0, 8000.0)))
        shafts.append(Shaft(name, nodes, ro, ri, mat, draw(st.sampled_from(RATIOS))))
        n = len(nodes)
        for j in sorted(draw(st.sets(st.integers(0, n - 1), max_size=2))):
            if draw(st.booleans()):
                discs.append(Disc.from_geometry(f"d{i}{j}", name, j, density=7800.0, thickness=draw(st.floats(0.01, 0.05)),
                                                outer_radius=draw(st.floats(2 * ro, 0.2)), inner_radius=ro))
            else:
                discs.append(Disc(f"d{i}{j}", name, j, draw(st.floats(0.5, 20.0)), draw(st.floats(0.0, 0.1)),
                                  draw(st.floats(0.0, 0.2))))
        if draw(st.booleans()):
            sleeves.append(Sleeve(f"amb{i}", name, 0, 0.04, ro * draw(st.floats(1.5, 3.0)), Material(**STEEL),
                                  draw(st.floats(5e-6, 2e-5)), (nodes[0], nodes[1])))
        for j, node in (("a", 0), ("b", n - 1)):
            k, c = draw(st.floats(1e5, 1e8)), draw(st.floats(10.0, 2e3))
            if draw(st.booleans()):
                bearings.append(MagneticBearing(f"B{i}{j}", name, node, k, c))
            else:
                bearings.append(LinearBearing(f"B{i}{j}", name, node, k, k * draw(st.floats(0.5, 2.0)), c, c))
        if i:
            bearings.append(ShaftBearing(f"IS{i}", f"s{i - 1}", len(shafts[i - 1].nodes) - 1, name, 0,
                                         draw(st.floats(1e6, 1e8)), draw(st.floats(0.0, 500.0))))
    if not discs:  # at least one output disc
        discs.append(Disc("d_only", "s0", 0, 2.0, 0.01, 0.02))
    return RotorModel(tuple(shafts), tuple(discs), tuple(sleeves), tuple(bearings), name="random")


def mirrored(model):
    """The rotor turned end for end (z -> Z - z): every shaft's nodes are numbered the other way round."""
    Z = max(s.nodes[-1] for s in model.shafts)
    n = {s.name: len(s.nodes) for s in model.shafts}
    flip = lambda shaft, i: n[shaft] - 1 - i  # noqa: E731
    shafts = tuple(dataclasses.replace(s, nodes=tuple(Z - z for z in s.nodes[::-1]), outer_radius=s.outer_radius[::-1],
                                       inner_radius=s.inner_radius[::-1]) for s in model.shafts)
    discs = tuple(dataclasses.replace(d, node=flip(d.shaft, d.node)) for d in model.discs)
    sleeves = tuple(dataclasses.replace(s, node=flip(s.shaft, s.node), span=(Z - s.span[1], Z - s.span[0]))
                    for s in model.sleeves)
    bearings = tuple(dataclasses.replace(b, node_a=flip(b.shaft_a, b.node_a), node_b=flip(b.shaft_b, b.node_b))
                     if isinstance(b, ShaftBearing) else dataclasses.replace(b, node=flip(b.shaft, b.node))
                     for b in model.bearings)
    return dataclasses.replace(model, shafts=shafts, discs=discs, sleeves=sleeves, bearings=bearings)


def _steady(model, speed, disc):
    r = assemble(model)
    ub = unbalance_set(r, [d.name for d in model.discs], 1e-4)
    return steady_state(r, speed, ub, disc=disc)


@settings(max_examples=40, **SETTINGS)
@given(rotors())
def test_model_file_round_trip(model):
    assert loads_model(dump_model(model), source="random.toml") == model


@settings(max_examples=25, **SETTINGS)
@given(rotors(), st.floats(20.0, 800.0), st.data())
def test_random_rotors_solve_to_finite_numbers_independent_of_shaft_order_and_numbering(model, speed, data):
    r = assemble(model)
    for A in (r.M, r.K, r.C):
        assert np.all(np.isfinite(A))
        np.testing.assert_allclose(A, A.T, rtol=0, atol=1e-12 * np.abs(A).max())
    for G in r.G:
        np.testing.assert_array_equal(G, -G.T)
    disc = data.draw(st.sampled_from([d.name for d in model.discs]))
    ref = _steady(model, speed, disc)
    assert np.isfinite(ref.amplitude) and ref.amplitude > 0
    ratios = excitation_ratios(r, unbalance_set(r, [d.name for d in model.discs], 1e-4))
    assert ref.revolutions == common_period(ratios)
    perm = data.draw(st.permutations(range(len(model.shafts))))
    shuffled = dataclasses.replace(model, shafts=tuple(model.shafts[i] for i in perm))
    for other in (shuffled, mirrored(model)):
        got = _steady(other, speed, disc)
        assert float(got.amplitude) == pytest.approx(float(ref.amplitude), rel=RTOL)


# ---- invalid input


_NUMERIC_BAD = ("'1.5'", "true", "nan", "inf", "[1.0, 'a']", "{ a = 1 }")


@settings(max_examples=60, **SETTINGS)
@given(rotors(), st.data())
def test_a_corrupted_model_file_names_the_file_and_the_key(model, data):
    """Replace one value of a dumped file with a wrong type: the message starts with the file, names the key."""
    lines = dump_model(model).splitlines()
    slots = [i for i, line in enumerate(lines) if " = " in line]
    i = data.draw(st.sampled_from(slots))
    key, value = lines[i].split(" = ", 1)
    bad = "1" if value.startswith('"') else data.draw(st.sampled_from(_NUMERIC_BAD))
    lines[i] = f"{key} = {bad}"
    with pytest.raises(ParameterError) as info:
        loads_model("\n".join(lines), source="rotor.toml")
    msg = str(info.value)
    assert msg.startswith("rotor.toml: ") and key in msg, (lines[i], msg)


@settings(max_examples=40, **SETTINGS)
@given(rotors(), st.data())
def test_a_misspelt_key_gets_a_suggestion(model, data):
    lines = dump_model(model).splitlines()
    slots = [i for i, line in enumerate(lines) if " = " in line and not line.startswith("material")]
    i = data.draw(st.sampled_from(slots))
    key, value = lines[i].split(" = ", 1)
    typo = key[:-1] + ("x" if key[-1] != "x" else "y") if len(key) > 3 else key + "s"
    lines[i] = f"{typo} = {value}"
    with pytest.raises(ParameterError, match=rf"^rotor\.toml: .*{re.escape(typo)}: unknown key"):
        loads_model("\n".join(lines), source="rotor.toml")


_POSITIVE = object()  # marker: the field must be > 0 (so 0 and negatives are bad too)
FIELDS = {
    Material: (dict(E=2e11, nu=0.3, rho=7800.0), {"E": _POSITIVE, "nu": None, "rho": _POSITIVE}),
    Shaft: (dict(name="s", nodes=(0.0, 0.5, 1.0), outer_radius=0.02, inner_radius=0.0, speed_ratio=1.0),
            {"outer_radius": _POSITIVE, "inner_radius": None, "speed_ratio": _POSITIVE, "nodes": None}),
    Disc: (dict(name="d", shaft="s", node=1, mass=2.0, Id=0.01, Ip=0.02),
           {"mass": _POSITIVE, "Id": None, "Ip": None, "node": None}),
    LinearBearing: (dict(name="b", shaft="s", node=0, kxx=1e6, kyy=1e6, cxx=10.0, cyy=10.0, kxy=0.0),
                    {"kxx": None, "kyy": None, "cxx": None, "kxy": None, "node": None}),
    MagneticBearing: (dict(name="a", shaft="s", node=0, k_eq=1e6, c_eq=100.0),
                      {"k_eq": _POSITIVE, "c_eq": None, "node": None}),
    ShaftBearing: (dict(name="i", shaft_a="s", node_a=0, shaft_b="t", node_b=0, k=1e7, c=10.0),
                   {"k": _POSITIVE, "c": None, "node_a": None}),
    Sleeve: (dict(name="amb", shaft="s", node=0, length=0.04, outer_radius=0.03, interference=1e-5, span=(0.0, 0.5)),
             {"length": _POSITIVE, "outer_radius": _POSITIVE, "interference": _POSITIVE, "span": None}),
}
_ALWAYS_BAD = ["1.5", "abc", True, False, None, float("nan"), float("inf"), 1 + 2j, [1.0, "x"]]


@settings(max_examples=150, **SETTINGS)
@given(st.sampled_from(sorted(FIELDS, key=lambda c: c.__name__)), st.data())
def test_wrong_values_raise_a_parameter_error_naming_the_parameter(cls, data):
    good, fields = FIELDS[cls]
    field = data.draw(st.sampled_from(sorted(fields)))
    bad = list(_ALWAYS_BAD) + ([0.0, -1.0] if fields[field] is _POSITIVE else [])
    if field in ("node", "node_a"):
        bad = [1.0, "1", True, -1, None]
    value = data.draw(st.sampled_from(bad))
    with pytest.raises(ParameterError) as info:
        cls(**{**good, field: value})
    assert isinstance(info.value, ValueError) and field in str(info.value), (cls.__name__, field, value, info.value)


@settings(max_examples=40, **SETTINGS)
@given(st.sampled_from(["speed", "points_per_rev", "revolutions", "disc", "factors"]),
       st.sampled_from(["580", True, None, float("nan"), -3.0, [1.0, "a"]]))
def test_solver_arguments_are_checked(paper_rotor, name, value):
    if value is None and name in ("revolutions", "factors", "disc"):
        return  # None means the default for these
    ub = unbalance_set(paper_rotor, ("disc2",), 1e-5)
    kw = {"speed": 580.0, name: value}
    if name == "disc" and not isinstance(value, str):
        value = str(value)
        kw["disc"] = value
    with pytest.raises(ParameterError, match=name.split("_")[0]):
        steady_state(paper_rotor, kw.pop("speed"), ub, **kw)
