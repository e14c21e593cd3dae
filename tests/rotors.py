"""Small rotors shared by the tests (as model-file text, so the loader is exercised too)."""

import dataclasses


def single_shaft_toml(speed_ratio=1.0, c=100.0):
    """A hollow-free steel shaft on two linear bearings with one bored disc at mid-span."""
    bearing = """[[bearing]]
kind = "linear"
name = "{name}"
shaft = "s"
node = {node}
kxx = 1e6
kyy = 1e6
cxx = {c}
cyy = {c}
"""
    return f"""name = "one shaft"

[[shaft]]
name = "s"
nodes = [0.0, 0.25, 0.5, 0.75, 1.0]
outer_radius = 0.02
speed_ratio = {speed_ratio!r}
material = {{ E = 2.1e11, nu = 0.3, rho = 7800.0 }}

[[disc]]
name = "d"
shaft = "s"
node = 2
density = 7800.0
thickness = 0.03
outer_radius = 0.1
inner_radius = 0.02

""" + bearing.format(name="b1", node=0, c=c) + "\n" + bearing.format(name="b2", node=4, c=c)


def reversed_shafts(model):
    """The same rotor with its shafts listed in the opposite order (so every global DOF moves)."""
    return dataclasses.replace(model, shafts=model.shafts[::-1])
