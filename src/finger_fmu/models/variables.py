"""What every model's tables are made of: a parameter row (ParamSpec) and the FMI names of its elements."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ParamSpec:
    """One (array) parameter: FMI name, shape, default, unit, description, check and range.

    check: "positive" (> 0), "nonnegative" (>= 0), "finite", "integer" (a whole number) or "boolean"; every
    real value must also
    lie in [low, high], the range in which the integrator represents the model faithfully.
    """

    name: str
    shape: tuple
    default: tuple
    unit: str
    description: str
    check: str
    low: float = 0.0
    high: float = 0.0

    def default_array(self) -> np.ndarray:
        dtype = bool if self.check == "boolean" else float
        return np.broadcast_to(np.asarray(self.default, dtype=dtype), self.shape).copy()


def element_names(spec: ParamSpec) -> list:
    """FMI structured names of the scalar elements, 1-based: 'K_S[2,1]'."""
    if spec.shape == ():
        return [spec.name]
    return [f"{spec.name}[{','.join(str(i + 1) for i in idx)}]" for idx in np.ndindex(*spec.shape)]
