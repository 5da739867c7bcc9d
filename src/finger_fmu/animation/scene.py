"""The animated scene as a small node graph, written by vrml.py (classic encoding) and x3d.py (XML).

Per link a Transform (DEF A1..P3) whose translation is the centre of mass and whose rotation is
the body frame's axis-angle, holding a Box of the link's size (l_x, t_y, t_z) and a cylinder
marking its proximal joint; a fixed grey plate (DEF BASES) through both fingers' joint 1, behind them, as a
landmark (it is not part of the model); one TimeSensor (DEF CLOCK) drives per link a PositionInterpolator
(DEF A1_POS) and an OrientationInterpolator (DEF A1_ROT).  Lengths in m, inertial frame.

Where the result has them (keys.Extras), also: the two strings of each joint pair (DEF S11..S32, a thin
cylinder each, green while taut, grey while slack), each joint's colour (red while at an end stop), the object
(DEF OBJECT: cylinder, sphere or plate) and the contact force on each passive link (DEF F1..F3, a magenta
rod ending at the contact point).  Without them the scene is the paper scenario's, node for node.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ..models.finger.tables import FingerParams
from .keys import LINKS, Extras, Keys, base_plate, joint_points, link_sizes, segment_frames

COLOURS = {"A": (0.9, 0.45, 0.1), "P": (0.1, 0.35, 0.85)}  # diffuse RGB: active orange, passive blue
COLOUR_NAMES = {"A": "orange", "P": "blue"}
SIDE_NAMES = {"A": "active (natural)", "P": "passive (prosthetic)"}
JOINT_COLOUR = (0.25, 0.25, 0.25)
BASE_COLOUR = (0.6, 0.6, 0.6)
TAUT_COLOUR = (0.1, 0.6, 0.25)  # a string carrying tension: green
SLACK_COLOUR = (0.65, 0.65, 0.65)  # a slack string: grey
STOP_COLOUR = (0.85, 0.1, 0.1)  # a joint at an end stop: red
OBJECT_COLOUR = (0.85, 0.75, 0.55)  # the object: sand
CONTACT_COLOUR = (0.8, 0.0, 0.6)  # the contact forces: magenta
OBJECT_NAMES = {1: "cylinder", 2: "sphere", 3: "plate"}
PLATE_THICKNESS = 0.002  # m, as drawn (the model's plate is a half-space)
FIELD_OF_VIEW = math.pi / 4  # rad, the VRML/X3D default
TITLE = "finger-fmu: the finger pair"


@dataclass(frozen=True)
class MF:
    """A multiple-valued field: numbers (n,), vectors (n, m) or strings."""

    values: np.ndarray | Sequence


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
    caption: str = ""  # what the colours mean (legend()); "" for the fingers' colours only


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
    points = np.vstack([joint_points(keys, params).reshape(-1, 3), object_points(keys.extras)])
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = 0.5 * (lo + hi)
    half = 0.5 * max(hi[0] - lo[0], hi[1] - lo[1]) + link_sizes(params)[:, 1].max()
    distance = 1.3 * half / math.tan(FIELD_OF_VIEW / 2) + hi[2]
    return Node(
        "Viewpoint",
        {
            "position": np.array([centre[0], centre[1], distance]),
            "fieldOfView": FIELD_OF_VIEW,
            "description": "both fingers",
        },
    )


def _bases(params: FingerParams | None, used: set) -> Node:
    """The base plate of keys.base_plate: a Box turned from its x axis onto the bases' line."""
    centre, size, axis = base_plate(params)
    turn = np.cross([1.0, 0.0, 0.0], axis)
    angle = math.atan2(np.linalg.norm(turn), axis[0])
    turn = turn / np.linalg.norm(turn) if np.linalg.norm(turn) > 0.0 else np.array([0.0, 0.0, 1.0])
    return Node(
        "Transform",
        {"translation": centre, "rotation": np.append(turn, angle)},
        {"children": [_shape(Node("Box", {"size": size}), _material("MAT_BASE", BASE_COLOUR, used))]},
        DEF="BASES",
    )


def object_points(extras: Extras) -> np.ndarray:
    """Points (m, 3) the view must hold to show the object: its outline in the x-y plane (its centre for a plate)."""
    if not extras.object:
        return np.zeros((0, 3))
    assert extras.centre is not None  # set with the object (keys.extras)
    if extras.object == 3:
        return extras.centre
    ring = extras.R_O * np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], dtype=float)
    return (extras.centre[:, None, :] + ring).reshape(-1, 3)


def _interpolated(name: str, kind: str, fraction, values, target: str, field: str) -> tuple:
    """An interpolator DEF name of kind (Position, Orientation, Color) driven by CLOCK and driving target.field."""
    node = Node(f"{kind}Interpolator", {"key": MF(fraction), "keyValue": MF(values)}, DEF=name)
    return [node], [
        Route("CLOCK", "fraction_changed", name, "set_fraction"),
        Route(name, "value_changed", target, f"set_{field}"),
    ]


def _rod(name: str, ends: np.ndarray, radius: float, colour, fraction, shown=None) -> tuple:
    """A cylinder DEF name stretched over the segment ends (n, 2, 3) at each key (hidden where shown is False),
    its Material DEF MAT_name: (nodes, routes)."""
    centre, rotation, length = segment_frames(ends)
    width = np.ones(len(length)) if shown is None else np.asarray(shown, dtype=float)
    scale = np.column_stack([width, length, width])
    material = Node("Material", {"diffuseColor": np.array(colour)}, DEF=f"MAT_{name}")
    nodes = [
        Node(
            "Transform",
            {"translation": centre[0], "rotation": rotation[0], "scale": scale[0]},
            {"children": [_shape(Node("Cylinder", {"radius": radius, "height": 1.0}), material)]},
            DEF=name,
        )
    ]
    routes = []
    for suffix, kind, values, target in (
        ("POS", "Position", centre, "translation"),
        ("ROT", "Orientation", rotation, "rotation"),
        ("SCALE", "Position", scale, "scale"),
    ):
        more, links = _interpolated(f"{name}_{suffix}", kind, fraction, values, name, target)
        nodes += more
        routes += links
    return nodes, routes


def _extras(keys: Keys, params: FingerParams | None, used: set) -> tuple:
    """The strings, the object and the contact forces of keys.extras: (nodes, routes)."""
    extras, fraction, nodes, routes = keys.extras, keys.fraction, [], []
    thin = 0.08 * link_sizes(params)[:, 1].max()
    if extras.strings is not None:
        assert extras.taut is not None  # set with the strings (keys.extras)
        for i in range(3):
            for j in range(2):
                name = f"S{i + 1}{j + 1}"
                more, links = _rod(name, extras.strings[i, j], thin, TAUT_COLOUR, fraction)
                colours = np.where(extras.taut[i, j][:, None] != 0.0, TAUT_COLOUR, SLACK_COLOUR)
                more2, links2 = _interpolated(f"{name}_COL", "Color", fraction, colours, f"MAT_{name}", "diffuseColor")
                nodes += more + more2
                routes += links + links2
    if extras.object:
        assert extras.centre is not None  # set with the object (keys.extras)
        depth = 1.2 * link_sizes(params)[:, 2].max()  # its front face behind the strings and forces (keys.FRONT)
        if extras.object == 1:
            geometry, turn = Node("Cylinder", {"radius": extras.R_O, "height": depth}), [1.0, 0.0, 0.0, math.pi / 2]
        elif extras.object == 2:
            geometry, turn = Node("Sphere", {"radius": extras.R_O}), [0.0, 0.0, 1.0, 0.0]
        else:  # a plate through the centre, its normal (cos phi_O, sin phi_O, 0) towards the finger
            width = 2.0 * float(np.sum(link_sizes(params)[3:, 0]))  # twice the passive finger's length
            geometry = Node("Box", {"size": np.array([PLATE_THICKNESS, width, depth])})
            turn = [0.0, 0.0, 1.0, extras.phi_O]
        normal = np.array([math.cos(extras.phi_O), math.sin(extras.phi_O), 0.0]) if extras.object == 3 else 0.0
        centre = extras.centre - 0.5 * PLATE_THICKNESS * normal  # a plate's face through the centre
        inner = Node(
            "Transform",
            {"rotation": np.array(turn)},
            {"children": [_shape(geometry, _material("MAT_OBJECT", OBJECT_COLOUR, used))]},
        )
        nodes.append(Node("Transform", {"translation": centre[0]}, {"children": [inner]}, DEF="OBJECT"))
        if np.ptp(centre, axis=0).max() > 0.0:  # a moving object
            more, links = _interpolated("OBJECT_POS", "Position", fraction, centre, "OBJECT", "translation")
            nodes += more
            routes += links
        if extras.contact is not None:
            assert extras.touching is not None  # set with the contact forces (keys.extras)
            for k in range(3):
                more, links = _rod(
                    f"F{k + 1}", extras.contact[k], 1.5 * thin, CONTACT_COLOUR, fraction, extras.touching[k]
                )
                nodes += more
                routes += links
    return nodes, routes


def build(keys: Keys, params: FingerParams | None = None, speed: float = 1.0) -> Scene:
    """The scene of keys; the cycle lasts keys.duration / speed seconds and loops."""
    if speed <= 0.0:
        raise ValueError(f"speed = {speed} must be > 0")
    sizes = link_sizes(params)
    used: set[str] = set()
    info = (
        f"{legend(keys.extras)}; joints dark grey; the bases (joint 1) on a light grey plate",
        f"simulated {keys.time[0]:g} to {keys.time[-1]:g} s, {len(keys.time)} keys, played at {speed:g} x real time",
    )
    nodes = [
        Node("WorldInfo", {"title": TITLE, "info": MF(info)}),
        Node("NavigationInfo", {"type": MF(("EXAMINE", "ANY"))}),
        Node("Background", {"skyColor": MF(np.ones((1, 3)))}),
        _viewpoint(keys, params),
        _bases(params, used),
    ]
    routes, extra_nodes = [], []
    fraction = keys.fraction
    for j, link in enumerate(LINKS):
        l_x, t_y, t_z = sizes[j]
        box = _shape(Node("Box", {"size": sizes[j]}), _material(f"MAT_{link[0]}", COLOURS[link[0]], used))
        if keys.extras.at_stop is None:
            joint_material = _material("MAT_JOINT", JOINT_COLOUR, used)
        else:  # its own colour: red while at a stop
            joint_material = Node("Material", {"diffuseColor": np.array(JOINT_COLOUR)}, DEF=f"MAT_J{link}")
            colours = np.where(keys.extras.at_stop[j][:, None], STOP_COLOUR, JOINT_COLOUR)
            more, links = _interpolated(f"{link}_STOP", "Color", fraction, colours, f"MAT_J{link}", "diffuseColor")
            extra_nodes += more
            routes += links
        joint = Node(
            "Transform",
            {
                "translation": np.array([-0.5 * l_x, 0.0, 0.0]),
                "rotation": np.array([1.0, 0.0, 0.0, math.pi / 2]),
            },  # cylinder axis y -> z
            {"children": [_shape(Node("Cylinder", {"radius": 0.4 * t_y, "height": 1.2 * t_z}), joint_material)]},
        )
        nodes.append(
            Node(
                "Transform",
                {"translation": keys.position[j, 0], "rotation": keys.rotation[j, 0]},
                {"children": [box, joint]},
                DEF=link,
            )
        )
        nodes.append(
            Node("PositionInterpolator", {"key": MF(fraction), "keyValue": MF(keys.position[j])}, DEF=f"{link}_POS")
        )
        nodes.append(
            Node("OrientationInterpolator", {"key": MF(fraction), "keyValue": MF(keys.rotation[j])}, DEF=f"{link}_ROT")
        )
        routes += [
            Route("CLOCK", "fraction_changed", f"{link}_POS", "set_fraction"),
            Route("CLOCK", "fraction_changed", f"{link}_ROT", "set_fraction"),
            Route(f"{link}_POS", "value_changed", link, "set_translation"),
            Route(f"{link}_ROT", "value_changed", link, "set_rotation"),
        ]
    more, links = _extras(keys, params, used)
    nodes += extra_nodes + more
    routes += links
    nodes.append(Node("TimeSensor", {"cycleInterval": keys.duration / speed, "loop": True}, DEF="CLOCK"))
    return Scene(nodes, routes, float(keys.time[0]), keys.duration, speed, legend(keys.extras))


def legend(extras: Extras = Extras()) -> str:
    """Which colour is which finger, and what the extras mean where there are any."""
    words = [", ".join(f"{SIDE_NAMES[s]} finger {COLOUR_NAMES[s]}" for s in SIDE_NAMES)]
    if extras.strings is not None:
        words.append("strings green, grey while slack")
    if extras.at_stop is not None:
        words.append("a joint red while at an end stop")
    if extras.object:
        words.append(f"the {OBJECT_NAMES[extras.object]} sand")
    if extras.contact is not None:
        words.append(f"contact forces magenta, {1e3 * extras.contact_scale:.3g} mm per N")
    return "; ".join(words)


def number(v: float) -> str:
    """A number as written in both encodings: 9 significant digits (1e-9 m at 1 m)."""
    return f"{float(v):.9g}"


def vector(v) -> str:
    return " ".join(number(x) for x in np.ravel(v))


def quoted(s: str) -> str:
    """A string in double quotes, with backslash escapes (both encodings' MFString)."""
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'
