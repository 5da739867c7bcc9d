"""The scene in the VRML97 classic encoding (.wrl, ISO/IEC 14772-1)."""

from __future__ import annotations

import numpy as np

from .scene import MF, Node, Scene, number, quoted, vector

HEADER = "#VRML V2.0 utf8"


def _value(v, indent: str) -> str:
    if isinstance(v, bool):
        return "TRUE" if v else "FALSE"
    if isinstance(v, str):
        return quoted(v)
    if isinstance(v, MF):
        if all(isinstance(x, str) for x in v.values):
            return "[ " + " ".join(quoted(x) for x in v.values) + " ]"
        rows = np.asarray(v.values, dtype=float)
        if rows.ndim == 1:
            return "[ " + ", ".join(number(x) for x in rows) + " ]"
        return "[\n" + ",\n".join(f"{indent}  {vector(r)}" for r in rows) + f"\n{indent}]"
    if isinstance(v, np.ndarray):
        return vector(v)
    return number(v)


def _node(node: Node, indent: str = "") -> str:
    if node.USE:
        return f"USE {node.USE}"
    inner = indent + "  "
    lines = [f"{inner}{name} {_value(v, inner)}" for name, v in node.fields.items()]
    for name, child in node.nodes.items():
        if isinstance(child, list):
            items = "\n".join(f"{inner}  {_node(c, inner + '  ')}" for c in child)
            lines.append(f"{inner}{name} [\n{items}\n{inner}]")
        else:
            lines.append(f"{inner}{name} {_node(child, inner)}")
    head = f"DEF {node.DEF} {node.type}" if node.DEF else node.type
    return head + " {\n" + "\n".join(lines) + f"\n{indent}}}"


def vrml(scene: Scene) -> str:
    """The .wrl text: header, the nodes, then the ROUTEs."""
    routes = [f"ROUTE {r.source}.{r.source_field} TO {r.destination}.{r.destination_field}" for r in scene.routes]
    return "\n".join([HEADER, *(_node(n) for n in scene.nodes), *routes]) + "\n"
