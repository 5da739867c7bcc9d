"""The animated scene as a small node graph, written by vrml.py (classic encoding) and x3d.py (XML).

Per link a Transform (DEF A1..P3) whose translation is the centre of mass and whose rotation is
the body frame's axis-angle, holding a Box of the link's size (l_x, t_y, t_z) and a cylinder
marking its proximal joint; a fixed grey plate (DEF BASES) through both fingers' joint 1, behind them, as a
landmark (it is not part of the model); one TimeSensor (DEF CLOCK) drives per link a PositionInterpolator
(DEF A1_POS) and an OrientationInterpolator (DEF A1_ROT).  Lengths in m, inertial frame.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..params import FingerParams
from .keys import LINKS, Keys, base_plate, joint_points, link_sizes

COLOURS = {"A": (0.9, 0.45, 0.1), "P": (0.1, 0.35, 0.85)}  # diffuse RGB: active orange, passive blue
COLOUR_NAMES = {"A": "orange", "P": "blue"}
SIDE_NAMES = {"A": "active (natural)", "P": "passive (prosthetic)"}
JOINT_COLOUR = (0.25, 0.25, 0.25)
BASE_COLOUR = (0.6, 0.6, 0.6)
FIELD_OF_VIEW = math.pi / 4  # rad, the VRML/X3D default
TITLE = "finger-fmu: the finger pair"


@dataclass(frozen=True)
class MF:
    """A multiple-valued field: numbers (n,), vectors (n, m) or strings."""

    values: object


@dataclass
class Node:
    """One node: its type, fields (name -> bool, number, string, vector or MF) and node fields
    (name -> Node, or list of Node for MFNode).  Every node field used here is its node's default
    containerField in the X3D XML encoding."""

    type: str
    fields: dict = field(default_factory=dict)
    nodes: dict = field(default_factory=dict)
    DEF: str | None = None
    USE: str | None = None


@dataclass(frozen=True)
class Route:
    """ROUTE source.source_field TO destination.destination_field (DEF names)."""

    source: str
    source_field: str
    destination: str
    destination_field: str


@dataclass
class Scene:
    """The top-level nodes, the ROUTEs, and the clip they play."""

    nodes: list
    routes: list
    start: float  # simulated time of key 0, s
    duration: float  # simulated time of the cycle, s
    speed: float  # simulated seconds per second of play


def _material(name: str, colour, used: set) -> Node:
    """A Material DEF'd at its first use, USE'd after."""
    if name in used:
        return Node("Material", USE=name)
    used.add(name)
    return Node("Material", {"diffuseColor": np.array(colour)}, DEF=name)


def _shape(geometry: Node, material: Node) -> Node:
    return Node("Shape", nodes={"appearance": Node("Appearance", nodes={"material": material}), "geometry": geometry})


def _viewpoint(keys: Keys, params: FingerParams | None) -> Node:
    """Looking along -z at the middle of all joint points of the whole motion, far enough to see them all with
    a margin of a quarter of the view (the page's caption covers the top of it)."""
    points = joint_points(keys, params).reshape(-1, 3)
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = 0.5 * (lo + hi)
    half = 0.5 * max(hi[0] - lo[0], hi[1] - lo[1]) + link_sizes(params)[:, 1].max()
    distance = 1.3 * half / math.tan(FIELD_OF_VIEW / 2) + hi[2]
    return Node("Viewpoint", {"position": np.array([centre[0], centre[1], distance]), "fieldOfView": FIELD_OF_VIEW,
                              "description": "both fingers"})


def _bases(params: FingerParams | None, used: set) -> Node:
    """The base plate of keys.base_plate: a Box turned from its x axis onto the bases' line."""
    centre, size, axis = base_plate(params)
    turn = np.cross([1.0, 0.0, 0.0], axis)
    angle = math.atan2(np.linalg.norm(turn), axis[0])
    turn = turn / np.linalg.norm(turn) if np.linalg.norm(turn) > 0.0 else np.array([0.0, 0.0, 1.0])
    return Node("Transform", {"translation": centre, "rotation": np.append(turn, angle)},
                {"children": [_shape(Node("Box", {"size": size}), _material("MAT_BASE", BASE_COLOUR, used))]},
                DEF="BASES")


def build(keys: Keys, params: FingerParams | None = None, speed: float = 1.0) -> Scene:
    """The scene of keys; the cycle lasts keys.duration / speed seconds and loops."""
    if speed <= 0.0:
        raise ValueError(f"speed = {speed} must be > 0")
    sizes = link_sizes(params)
    used = set()
    info = (f"{legend()}; joints dark grey; the bases (joint 1) on a light grey plate", f"simulated {keys.time[0]:g} to {keys.time[-1]:g} s, {len(keys.time)} keys, "
            f"played at {speed:g} x real time")
    nodes = [Node("WorldInfo", {"title": TITLE, "info": MF(info)}),
             Node("NavigationInfo", {"type": MF(("EXAMINE", "ANY"))}),
             Node("Background", {"skyColor": MF(np.ones((1, 3)))}),
             _viewpoint(keys, params), _bases(params, used)]
    routes = []
    fraction = keys.fraction
    for j, link in enumerate(LINKS):
        l_x, t_y, t_z = sizes[j]
        box = _shape(Node("Box", {"size": sizes[j]}), _material(f"MAT_{link[0]}", COLOURS[link[0]], used))
        joint = Node("Transform", {"translation": np.array([-0.5 * l_x, 0.0, 0.0]),
                                   "rotation": np.array([1.0, 0.0, 0.0, math.pi / 2])},  # cylinder axis y -> z
                     {"children": [_shape(Node("Cylinder", {"radius": 0.4 * t_y, "height": 1.2 * t_z}),
                                          _material("MAT_JOINT", JOINT_COLOUR, used))]})
        nodes.append(Node("Transform", {"translation": keys.position[j, 0], "rotation": keys.rotation[j, 0]},
                          {"children": [box, joint]}, DEF=link))
        nodes.append(Node("PositionInterpolator", {"key": MF(fraction), "keyValue": MF(keys.position[j])},
                          DEF=f"{link}_POS"))
        nodes.append(Node("OrientationInterpolator", {"key": MF(fraction), "keyValue": MF(keys.rotation[j])},
                          DEF=f"{link}_ROT"))
        routes += [Route("CLOCK", "fraction_changed", f"{link}_POS", "set_fraction"),
                   Route("CLOCK", "fraction_changed", f"{link}_ROT", "set_fraction"),
                   Route(f"{link}_POS", "value_changed", link, "set_translation"),
                   Route(f"{link}_ROT", "value_changed", link, "set_rotation")]
    nodes.append(Node("TimeSensor", {"cycleInterval": keys.duration / speed, "loop": True}, DEF="CLOCK"))
    return Scene(nodes, routes, float(keys.time[0]), keys.duration, speed)


def legend() -> str:
    """Which colour is which finger."""
    return ", ".join(f"{SIDE_NAMES[s]} finger {COLOUR_NAMES[s]}" for s in SIDE_NAMES)


def number(v: float) -> str:
    """A number as written in both encodings: 9 significant digits (1e-9 m at 1 m)."""
    return f"{float(v):.9g}"


def vector(v) -> str:
    return " ".join(number(x) for x in np.ravel(v))


def quoted(s: str) -> str:
    """A string in double quotes, with backslash escapes (both encodings' MFString)."""
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'
