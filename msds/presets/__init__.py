"""Presets: models as data (TOML), with the source of every assumed number.

``paper.toml`` holds Table 1 of the paper exactly and, under
``[assumptions]``, every number the paper does not give (value, unit,
source or reasoning, plausible range): the assumptions register.
"""

from __future__ import annotations

import functools
import tomllib
from importlib import resources

__all__ = ["load_preset", "assumptions_register", "paper_fit_defaults", "calibration_record", "PRESETS"]

#: Names accepted by :func:`load_preset`.
PRESETS = ("paper",)


def load_preset(name="paper"):
    """Return the raw preset dictionary parsed from ``msds/presets/<name>.toml`` (a fresh copy each call)."""
    if name not in PRESETS:
        from .._validate import ParameterError

        raise ParameterError(f"preset must be one of {', '.join(map(repr, PRESETS))}; got {name!r}")
    import copy

    return copy.deepcopy(_parsed(name))


@functools.lru_cache(maxsize=None)
def _parsed(name):
    # The file is part of the installed package and never changes while it runs: parse it once.
    with resources.files(__package__).joinpath(f"{name}.toml").open("rb") as fh:
        return tomllib.load(fh)


def assumptions_register(name="paper"):
    """The assumptions register as a list of dicts ``{name, value, unit, source, range}``."""
    data = load_preset(name)["assumptions"]
    return [{"name": k, **v} for k, v in data.items()]


def paper_fit_defaults():
    """Inputs of the AMB-sleeve fit on the paper's inner shaft (Table 1 + register), SI."""
    d = load_preset("paper")
    t, a = d["table1"], d["assumptions"]
    return {
        "shaft_inner_radius": t["inner_shaft_inner_radius"],
        "shaft_outer_radius": t["inner_shaft_outer_radius"],
        "sleeve_outer_radius": a["sleeve_outer_radius"]["value"],
        "E_shaft": t["inner_shaft_E"],
        "nu_shaft": t["inner_shaft_nu"],
        "E_sleeve": a["sleeve_E"]["value"],
        "nu_sleeve": a["sleeve_nu"]["value"],
    }


def calibration_record(name="paper"):
    """The record of the run that produced the preset's calibrated values (``<name>_calibration.json``):
    the output of ``python -m msds calibrate --json``, with its settings and ranked candidates."""
    import json

    with resources.files(__package__).joinpath(f"{name}_calibration.json").open("r") as fh:
        return json.load(fh)
