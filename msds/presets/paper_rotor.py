"""Build the paper's dual rotor from ``paper.toml`` (Table 1 + the assumptions register).

Layout
------
The paper numbers nine nodes (Eq. 1, Eq. 3) but gives no positions and no sleeve
geometry.  Every AMB rotor (sleeve) is a 40 mm ring whose bending stiffness acts over
its own length, so each sleeve gets a node at each end.  By default (the register's
``amb_position = "end"``, the paper's "AMB 1 at node 1") the AMB force acts at the sleeve's
shaft-end node, and the inner shaft has 7 nodes (increasing z)::

    0  AMB 1 (paper node 1), shaft end   1  sleeve 1 inner end      2  disc 1 (paper node 2)
    3  inter-shaft bearing (paper node 3)                            4  disc 2 (paper node 4)
    5  sleeve 2 inner end                6  AMB 2 (paper node 5), shaft end

and the outer shaft 5, from the inter-shaft bearing to its AMB at the far end::

    0  inter-shaft bearing (paper node 9)   1  disc 4 (paper node 8)   2  disc 3 (paper node 7)
    3  sleeve 3 inner end                   4  AMB 3 (paper node 6), shaft end

(:data:`PAPER_NODES_END`).  With ``amb_position = "centre"`` the AMB acts at a middle node of its
sleeve instead: 9 nodes on the inner shaft (0 sleeve 1 end, 1 AMB 1, 2 sleeve 1 end, 3 disc 1,
4 inter-shaft bearing, 5 disc 2, 6 sleeve 2 end, 7 AMB 2, 8 sleeve 2 end) and 6 on the outer
(0 inter-shaft bearing, 1 disc 4, 2 disc 3, 3 sleeve 3 end, 4 AMB 3, 5 sleeve 3 end;
:data:`PAPER_NODES`).

Positions come from the register (``z_disc1``, ``z_intershaft``, ``z_disc2_from_end``,
``outer_disc4_offset``, ``outer_disc3_offset``, ``sleeve_length``); :func:`paper_model`
checks that every element is at least ``min_element_length`` long.
"""

from __future__ import annotations

from .. import _validate as v
from ..parameters import Disc, Material, MagneticBearing, RotorModel, Shaft, ShaftBearing, Sleeve
from . import load_preset

__all__ = ["paper_model", "paper_stiffness", "paper_nodes", "PAPER_NODES", "PAPER_NODES_END", "PAPER_NODES_ELEMENT",
           "AMB_PHYSICS_KEYS"]

#: Default shortest element the layout may create, m (the register's ``min_element_length`` rules).
MIN_ELEMENT = 0.02

#: Paper node number -> (shaft, node index) in msds (shaft nodes in increasing z).
PAPER_NODES = {1: ("inner", 1), 2: ("inner", 3), 3: ("inner", 4), 4: ("inner", 5), 5: ("inner", 7),
               6: ("outer", 4), 7: ("outer", 2), 8: ("outer", 1), 9: ("outer", 0)}
PAPER_NODES_END = {1: ("inner", 0), 2: ("inner", 2), 3: ("inner", 3), 4: ("inner", 4), 5: ("inner", 6),
                   6: ("outer", 4), 7: ("outer", 2), 8: ("outer", 1), 9: ("outer", 0)}
#: The same for ``sleeve_span = "element"``: the paper's nine nodes and nothing else.
PAPER_NODES_ELEMENT = {1: ("inner", 0), 2: ("inner", 1), 3: ("inner", 2), 4: ("inner", 3), 5: ("inner", 4),
                       6: ("outer", 3), 7: ("outer", 2), 8: ("outer", 1), 9: ("outer", 0)}

#: Register names of the AMB physics, in the order of :meth:`MagneticBearing.from_physics`.
AMB_PHYSICS_KEYS = {"air_gap": "amb_air_gap", "pole_area": "amb_pole_area", "turns": "amb_turns",
                    "bias_current": "amb_bias_current", "sensor_gain": "amb_sensor_gain",
                    "amplifier_gain": "amb_amplifier_gain", "kp": "amb_kp", "kd": "amb_kd",
                    "pole_half_angle": "amb_pole_half_angle"}


def paper_stiffness(preset="paper"):
    """The sleeve stiffness reading the preset is calibrated with (and every figure uses).

    Returns
    -------
    dict
        Keyword arguments of :func:`msds.assemble`: ``stiffness_model`` and its options
        (``section``, ``units``, ``reading``), from the register's ``stiffness_reading``,
        ``stiffness_section``, ``stiffness_units`` and ``interference_reading``.
    """
    a = {k: x["value"] for k, x in load_preset(preset)["assumptions"].items()}
    return {"stiffness_model": a["stiffness_reading"], "section": a["stiffness_section"],
            "units": a["stiffness_units"], "reading": a["interference_reading"]}


def paper_nodes(overrides=None, *, preset="paper"):
    """Paper node number -> (shaft, node index) for the register's layout options (``amb_position``,
    ``sleeve_span``), with ``overrides`` as in :func:`paper_model`."""
    _, a = _register(preset, overrides)
    if a.get("sleeve_span", "sleeve") == "element":
        return dict(PAPER_NODES_ELEMENT)
    return dict(PAPER_NODES_END if a.get("amb_position", "centre") == "end" else PAPER_NODES)


def _register(preset, overrides):
    d = load_preset(preset)
    a = {k: x["value"] for k, x in d["assumptions"].items()}
    for k, x in (overrides or {}).items():
        if k not in a:
            raise v.ParameterError(f"unknown assumption {k!r} (see the assumptions register)")
        a[k] = x
    return d["table1"], a


def paper_model(overrides=None, *, preset="paper"):
    """The paper's magnetically suspended dual rotor.

    Parameters
    ----------
    overrides : dict, optional
        ``{assumption name: value}`` replacing entries of the assumptions
        register (e.g. ``{"amb_kp": 2.5}``); unknown names raise.

    Returns
    -------
    RotorModel
        Shafts ``"inner"`` (7 nodes, speed ratio 1) and ``"outer"`` (5 nodes, speed ratio
        ``speed_ratio``; 9 and 6 nodes with ``amb_position = "centre"``), discs ``disc1``-``disc4``,
        sleeves ``amb1``-``amb3`` (each spanning its own length) and bearings ``AMB1``-``AMB3`` and
        ``intershaft``; see the module docstring.
    """
    t, a = _register(preset, overrides)
    Li, Lo, Ls = t["inner_shaft_length"], t["outer_shaft_length"], a["sleeve_length"]
    v.positive("sleeve_length", Ls)
    z3 = a["z_intershaft"]
    z6 = z3 + Lo
    z1, z4 = a["z_disc1"], Li - a["z_disc2_from_end"]
    pos = a.get("amb_position", "centre")
    v.choice("amb_position", pos, ("centre", "end"))
    if pos == "centre":  # the AMB force at the sleeve's middle, the sleeve flush with the shaft end
        zi = (0.0, Ls / 2, Ls, z1, z3, z4, Li - Ls, Li - Ls / 2, Li)
        zo = (z3, z3 + a["outer_disc4_offset"], z3 + a["outer_disc3_offset"], z6 - Ls, z6 - Ls / 2, z6)
        nodes = PAPER_NODES
    else:  # the paper's reading: the AMB at the shaft's end node, the sleeve running inboard from it
        zi = (0.0, Ls, z1, z3, z4, Li - Ls, Li)
        zo = (z3, z3 + a["outer_disc4_offset"], z3 + a["outer_disc3_offset"], z6 - Ls, z6)
        nodes = PAPER_NODES_END
    span = a.get("sleeve_span", "sleeve")
    v.choice("sleeve_span", span, ("sleeve", "element"))
    if span == "element":
        if pos != "end":
            raise v.ParameterError("sleeve_span='element' needs amb_position='end' (the paper's element at node 1)")
        # The paper's literal reading: K_i on the whole element at the AMB node, the paper's 5 + 4 nodes.
        zi = (0.0, z1, z3, z4, Li)
        zo = (z3, z3 + a["outer_disc4_offset"], z3 + a["outer_disc3_offset"], z6)
        nodes = PAPER_NODES_ELEMENT
    min_len = a.get("min_element_length", MIN_ELEMENT)
    # Clearances between neighbouring components (sleeve halves are exempt: they are the sleeve itself).
    gaps = {"sleeve 1 to disc 1": z1 - Ls, "disc 1 to the inter-shaft bearing": z3 - z1,
            "outer shaft end to disc 2": z4 - z6, "disc 2 to sleeve 2": (Li - Ls) - z4,
            "inter-shaft bearing to disc 4": zo[1] - zo[0], "disc 4 to disc 3": zo[2] - zo[1],
            "disc 3 to sleeve 3": zo[3] - zo[2]}
    for what, gap in gaps.items():
        if not gap >= min_len - 1e-12:
            raise v.ParameterError(
                f"layout: the clearance {what} is {gap:.4g} m; it must be >= min_element_length = {min_len} m "
                f"(inner nodes {tuple(round(z, 4) for z in zi)}, outer nodes {tuple(round(z, 4) for z in zo)})")
    inner_mat = Material(t["inner_shaft_E"], t["inner_shaft_nu"], t["inner_shaft_density"])
    outer_mat = Material(t["outer_shaft_E"], t["outer_shaft_nu"], t["outer_shaft_density"])
    inner = Shaft("inner", zi, t["inner_shaft_outer_radius"], t["inner_shaft_inner_radius"], inner_mat, 1.0)
    outer = Shaft("outer", zo, t["outer_shaft_outer_radius"], t["outer_shaft_inner_radius"], outer_mat,
                  a["speed_ratio"])
    disc = lambda name, paper_node, ri: Disc.from_geometry(  # noqa: E731
        name, *nodes[paper_node], density=t["disc_density"], thickness=t["disc_thickness"],
        outer_radius=t["disc_outer_radius"], inner_radius=ri)
    discs = (disc("disc1", 2, t["disc1_inner_radius"]), disc("disc2", 4, t["disc2_inner_radius"]),
             disc("disc3", 7, t["disc3_inner_radius"]), disc("disc4", 8, t["disc4_inner_radius"]))
    sleeve_mat = Material(a["sleeve_E"], a["sleeve_nu"], a["sleeve_density"])
    # The stiffness spans: each sleeve's own extent, or (the paper's literal reading) the element at its AMB.
    spans = (((0.0, zi[1]), (zi[-2], Li), (zo[-2], z6)) if span == "element" else
             ((0.0, Ls), (Li - Ls, Li), (z6 - Ls, z6)))
    delta = a["interference"]
    sleeves = (
        Sleeve("amb1", "inner", nodes[1][1], Ls, a["sleeve_outer_radius"], sleeve_mat, delta, spans[0]),
        Sleeve("amb2", "inner", nodes[5][1], Ls, a["sleeve_outer_radius"], sleeve_mat, delta, spans[1]),
        Sleeve("amb3", "outer", nodes[6][1], Ls, a["outer_sleeve_outer_radius"], sleeve_mat, delta, spans[2]),
    )
    amb = {arg: a[key] for arg, key in AMB_PHYSICS_KEYS.items()}
    bearings = (
        MagneticBearing.from_physics("AMB1", *nodes[1], **amb),
        MagneticBearing.from_physics("AMB2", *nodes[5], **amb),
        MagneticBearing.from_physics("AMB3", *nodes[6], **amb),
        ShaftBearing("intershaft", *nodes[3], *nodes[9], a["intershaft_k"], a["intershaft_c"]),
    )
    return RotorModel((inner, outer), discs, sleeves, bearings, name="paper")
