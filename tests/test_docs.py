"""The README's tables say what the code does: the parameter table's units and ranges are the code's."""
import math
import re
from pathlib import Path

from finger_fmu.params import PARAMETERS

ROOT = Path(__file__).resolve().parents[1]


def table(text: str, header: str) -> list:
    """The rows (lists of cell texts) of the Markdown table that starts with header."""
    start = text.index(header)
    lines = text[start:].split("\n\n", 1)[0].splitlines()[2:]
    return [[c.strip() for c in line.strip("|").split("|")] for line in lines]


def number(text: str) -> float:
    """'1e-06', '-2π' -> float."""
    return float(eval(text.replace("π", "*math.pi"), {"math": math}))


def test_the_readme_parameter_table_has_every_parameter_with_its_unit_and_range():
    rows = table((ROOT / "README.md").read_text(), "| name | unit | default | range | meaning |")
    listed = {}
    for name_cell, unit, _default, rng, _meaning in rows:
        for name in re.findall(r"`([^`\[]+)`", name_cell):
            listed[name] = (unit, rng)
    assert set(listed) == {s.name for s in PARAMETERS}
    for spec in PARAMETERS:
        unit, rng = listed[spec.name]
        assert unit == spec.unit, spec.name
        if spec.check == "boolean":
            assert rng == ""
            continue
        low, high = (number(v) for v in rng.strip("[]").split(","))
        assert math.isclose(low, spec.low) and math.isclose(high, spec.high), spec.name
