"""What every model's tables are made of: a parameter row (ParamSpec), an input or output row (Variable), the
blocks of FMI variables they make in value-reference order (Block, layout) and the FMI names of their elements."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np


@dataclass(frozen=True)
class ParamSpec:
    """One (array) parameter: FMI name, shape, default, unit, description, check and range.

    check: "positive" (> 0), "nonnegative" (>= 0), "finite", "integer" (a whole number), "boolean" or "text" (a
    string, checked by its model); every real value must also lie in [low, high], the range in which the model
    represents the physics faithfully.
    """

    name: str
    shape: tuple
    default: Any  # a value for every element, or one value per element (a tuple or nested tuples)
    unit: str
    description: str
    check: str
    low: float = 0.0
    high: float = 0.0

    def default_array(self) -> np.ndarray:
        dtype = {"boolean": bool, "text": object}.get(self.check, float)
        return np.broadcast_to(np.asarray(self.default, dtype=dtype), self.shape).copy()


class Variable(NamedTuple):
    """An input or output: FMI name, shape (() or (3,)), unit, description (its element names: element_names)."""

    name: str
    shape: tuple
    unit: str
    description: str


class Block(NamedTuple):
    """The FMI variables of one row (ParamSpec or Variable), consecutive in value-reference order: their FMI type
    ("Real", "Integer", "Boolean", "String") and causality ("parameter", "input", "output")."""

    row: ParamSpec | Variable
    type: str
    causality: str


class Scalar(NamedTuple):
    """One FMI variable of a layout: value reference, name, its block, the element i of the block's row and its
    index n among the variables of its causality."""

    vr: int
    name: str
    block: Block
    i: int
    n: int


def layout(blocks) -> list:
    """The Scalars of the blocks, value references 0, 1, 2, ... in the order of the blocks and their elements."""
    out: list[Scalar] = []
    counts: dict[str, int] = {}
    for block in blocks:
        for i, name in enumerate(element_names(block.row)):
            n = counts.get(block.causality, 0)
            counts[block.causality] = n + 1
            out.append(Scalar(len(out), name, block, i, n))
    return out


def element_names(spec: ParamSpec | Variable) -> list:
    """FMI structured names of the scalar elements, 1-based: 'K_S[2,1]'."""
    if spec.shape == ():
        return [spec.name]
    return [f"{spec.name}[{','.join(str(i + 1) for i in idx)}]" for idx in np.ndindex(*spec.shape)]
