"""The scene in the X3D XML encoding (.x3d, ISO/IEC 19776-1), X3D 3.3, Interchange profile."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from .scene import MF, TITLE, Node, Scene, number, quoted, vector

VERSION = "3.3"
PROFILE = "Interchange"
PROLOGUE = (
    '<?xml version="1.0" encoding="UTF-8"?>\n'
    f'<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D {VERSION}//EN" '
    f'"http://www.web3d.org/specifications/x3d-{VERSION}.dtd">\n'
)


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return v
    if isinstance(v, MF):
        if all(isinstance(x, str) for x in v.values):
            return " ".join(quoted(x) for x in v.values)
        return ", ".join(vector(r) for r in np.asarray(v.values, dtype=float))
    if isinstance(v, np.ndarray):
        return vector(v)
    return number(v)


def _element(node: Node, parent: ET.Element) -> None:
    e = ET.SubElement(parent, node.type)
    if node.DEF:
        e.set("DEF", node.DEF)
    if node.USE:
        e.set("USE", node.USE)
    for name, v in node.fields.items():
        e.set(name, _value(v))
    for child in node.nodes.values():
        for c in child if isinstance(child, list) else [child]:
            _element(c, e)


def scene_element(scene: Scene) -> ET.Element:
    """The <Scene> element: the nodes, then the ROUTEs."""
    root = ET.Element("Scene")
    for n in scene.nodes:
        _element(n, root)
    for r in scene.routes:
        ET.SubElement(
            root,
            "ROUTE",
            fromNode=r.source,
            fromField=r.source_field,
            toNode=r.destination,
            toField=r.destination_field,
        )
    return root


def x3d(scene: Scene) -> str:
    """The .x3d document: XML declaration, X3D doctype, <X3D> with head and Scene."""
    root = ET.Element("X3D", profile=PROFILE, version=VERSION)
    root.set("xmlns:xsd", "http://www.w3.org/2001/XMLSchema-instance")
    root.set("xsd:noNamespaceSchemaLocation", f"http://www.web3d.org/specifications/x3d-{VERSION}.xsd")
    ET.SubElement(ET.SubElement(root, "head"), "meta", name="title", content=TITLE)
    root.append(scene_element(scene))
    ET.indent(root)
    return PROLOGUE + ET.tostring(root, encoding="unicode") + "\n"
