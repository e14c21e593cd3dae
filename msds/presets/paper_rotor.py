"""Build the paper's dual rotor from ``paper.toml`` (Table 1 + the assumptions register)."""

from __future__ import annotations

from .. import _validate as v
from ..parameters import Disc, Material, MagneticBearing, RotorModel, Shaft, ShaftBearing, Sleeve
from . import load_preset

__all__ = ["paper_model", "PAPER_NODES"]

#: Default shortest element the layout may create, m (the register's ``min_element_length`` rules).
MIN_ELEMENT = 0.02

#: Paper node number -> (shaft, node index) in msds (shaft nodes in increasing z).
PAPER_NODES = {1: ("inner", 0), 2: ("inner", 1), 3: ("inner", 2), 4: ("inner", 3), 5: ("inner", 4),
               6: ("outer", 3), 7: ("outer", 2), 8: ("outer", 1), 9: ("outer", 0)}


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
        Shafts ``"inner"`` (5 nodes) and ``"outer"`` (4 nodes), discs
        ``disc1``-``disc4``, sleeves ``amb1``-``amb3`` and bearings ``AMB1``-``AMB3``
        and ``intershaft``.
    """
    d = load_preset(preset)
    t = d["table1"]
    a = {k: x["value"] for k, x in d["assumptions"].items()}
    for k, x in (overrides or {}).items():
        if k not in a:
            raise v.ParameterError(f"unknown assumption {k!r} (see the assumptions register)")
        a[k] = x
    Li, Lo = t["inner_shaft_length"], t["outer_shaft_length"]
    z3 = a["z_intershaft"]
    z6 = z3 + Lo
    z4 = Li - a["z_disc2_from_end"]
    if not z6 < z4:
        raise v.ParameterError(
            f"z_intershaft={z3!r} leaves no room: the outer shaft ends at {z6:.4g} m, beyond disc 2 at {z4:.4g} m")
    if not 0 < a["z_disc1"] < z3:
        raise v.ParameterError(f"z_disc1 must be in (0, z_intershaft={z3!r}), got {a['z_disc1']!r}")
    if not 0 < a["outer_disc4_offset"] < a["outer_disc3_offset"] < Lo:
        raise v.ParameterError("outer disc offsets must satisfy 0 < outer_disc4_offset < outer_disc3_offset "
                               f"< {Lo}, got {a['outer_disc4_offset']!r}, {a['outer_disc3_offset']!r}")
    for label, zs in (("inner", (0.0, a["z_disc1"], z3, z4, Li)),
                      ("outer", (z3, z3 + a["outer_disc4_offset"], z3 + a["outer_disc3_offset"], z6))):
        short = min(b - a_ for a_, b in zip(zs, zs[1:]))
        min_len = a.get("min_element_length", MIN_ELEMENT)
        if short < min_len:
            raise v.ParameterError(f"layout gives a {label}-shaft element of {short:.4g} m; every element must be "
                                   f">= min_element_length = {min_len} m (nodes {tuple(round(z, 4) for z in zs)})")
    inner_mat = Material(t["inner_shaft_E"], t["inner_shaft_nu"], t["inner_shaft_density"])
    outer_mat = Material(t["outer_shaft_E"], t["outer_shaft_nu"], t["outer_shaft_density"])
    inner = Shaft("inner", (0.0, a["z_disc1"], z3, z4, Li), t["inner_shaft_outer_radius"],
                  t["inner_shaft_inner_radius"], inner_mat, 1.0)
    outer = Shaft("outer", (z3, z3 + a["outer_disc4_offset"], z3 + a["outer_disc3_offset"], z6),
                  t["outer_shaft_outer_radius"], t["outer_shaft_inner_radius"], outer_mat, a["speed_ratio"])
    disc = lambda name, paper_node, ri: Disc.from_geometry(  # noqa: E731
        name, *PAPER_NODES[paper_node], density=t["disc_density"], thickness=t["disc_thickness"],
        outer_radius=t["disc_outer_radius"], inner_radius=ri)
    discs = (disc("disc1", 2, t["disc1_inner_radius"]), disc("disc2", 4, t["disc2_inner_radius"]),
             disc("disc3", 7, t["disc3_inner_radius"]), disc("disc4", 8, t["disc4_inner_radius"]))
    sleeve_mat = Material(a["sleeve_E"], a["sleeve_nu"], a["sleeve_density"])
    zi, zo = inner.nodes, outer.nodes
    sleeves = (
        Sleeve("amb1", "inner", 0, a["sleeve_length"], a["sleeve_outer_radius"], sleeve_mat, 1.5e-5, (zi[0], zi[1])),
        Sleeve("amb2", "inner", 4, a["sleeve_length"], a["sleeve_outer_radius"], sleeve_mat, 1.5e-5, (zi[3], zi[4])),
        Sleeve("amb3", "outer", 3, a["sleeve_length"], a["outer_sleeve_outer_radius"], sleeve_mat, 1.5e-5,
               (zo[2], zo[3])),
    )
    amb = dict(air_gap=a["amb_air_gap"], pole_area=a["amb_pole_area"], turns=a["amb_turns"],
               bias_current=a["amb_bias_current"], sensor_gain=a["amb_sensor_gain"],
               amplifier_gain=a["amb_amplifier_gain"], kp=a["amb_kp"], kd=a["amb_kd"],
               pole_half_angle=a["amb_pole_half_angle"])
    bearings = (
        MagneticBearing.from_physics("AMB1", *PAPER_NODES[1], **amb),
        MagneticBearing.from_physics("AMB2", *PAPER_NODES[5], **amb),
        MagneticBearing.from_physics("AMB3", *PAPER_NODES[6], **amb),
        ShaftBearing("intershaft", *PAPER_NODES[3], *PAPER_NODES[9], a["intershaft_k"], a["intershaft_c"]),
    )
    return RotorModel((inner, outer), discs, sleeves, bearings, name="paper")
