"""The variable and parameter tables of docs/, generated from the code's own tables.

    python -m finger_fmu.doc_tables [DOCS_FOLDER]          (default: ./docs) rewrites every generated block
    python -m finger_fmu.doc_tables --check [DOCS_FOLDER]  exits 1, naming the stale blocks, if one is out of date

A generated block in a Markdown file is everything between the two lines

    <!-- BEGIN GENERATED TABLE finger-parameters: python -m finger_fmu.doc_tables -->
    <!-- END GENERATED TABLE finger-parameters -->

and TABLES names what goes in it: params.PARAMETERS, finger.INPUTS, finger.OUTPUTS, TorqueProfile's tables
(models/torque_profile/tables.py) and Object's (models/object/tables.py). Add a
parameter or an output there, run the command, and commit the .md files with the code (tests/tools/test_docs.py fails
until they agree).
"""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import numpy as np

COMMAND = "python -m finger_fmu.doc_tables"
BEGIN = "<!-- BEGIN GENERATED TABLE {name}: " + COMMAND + " -->"
END = "<!-- END GENERATED TABLE {name} -->"
BLOCK = re.compile(
    r"<!-- BEGIN GENERATED TABLE (?P<name>[\w-]+): [^>]*-->\n(?P<body>.*?)"
    r"<!-- END GENERATED TABLE (?P=name) -->",
    re.S,
)


def _index(shape: tuple) -> str:
    """'[1..3,1..2]' of an array shape, '' of a scalar."""
    return "[" + ",".join(f"1..{n}" for n in shape) + "]" if shape else ""


def _number(v: float, unit: str = "") -> str:
    """A value as the tables write it: 6 significant digits; an angle (unit rad) of whole degrees in degrees."""
    v = float(v)
    if unit == "rad" and v != 0.0 and abs(math.degrees(v) - round(math.degrees(v))) < 1e-9:
        return f"{round(math.degrees(v))}°"
    return f"{v:.6g}"


def _range_end(v: float) -> str:
    """One end of a parameter's range; multiples of pi as '2π'."""
    k = v / math.pi
    if round(k) != 0 and abs(k - round(k)) < 1e-12 and abs(k) < 10:
        return f"{'-' if k < 0 else ''}{abs(round(k)) if abs(round(k)) != 1 else ''}π"
    return f"{v:g}"


def _values(values, unit: str = "") -> str:
    """The element values of an array: one value when all are equal, else all of them."""
    text = [_number(v, unit) for v in np.ravel(values)]
    return text[0] if len(set(text)) == 1 else ", ".join(text)


def _values_text(values) -> str:  # strings as they are, one when all are equal
    values = [str(v) for v in values]
    return values[0] if len(set(values)) == 1 else ", ".join(values)


def finger_parameters() -> tuple:
    """(header, rows) of the Finger's parameters: params.PARAMETERS."""
    from .models.finger.tables import PARAMETERS

    return _parameter_table(PARAMETERS)


def _parameter_table(specs) -> tuple:
    """(header, rows) of ParamSpec rows (models/variables.py): name, unit, default, range, meaning."""
    rows = []
    for spec in specs:
        if spec.check == "boolean":
            default, limits = _values_text("true" if v else "false" for v in spec.default_array().ravel()), ""
        else:
            default = _values(spec.default_array(), spec.unit)
            limits = f"[{_range_end(spec.low)}, {_range_end(spec.high)}]"
        rows.append((f"`{spec.name}`{_index(spec.shape)}", spec.unit, default, limits, spec.description))
    return ("name", "unit", "default", "range", "meaning"), rows


def finger_inputs() -> tuple:
    """(header, rows) of the Finger's inputs: finger.INPUTS."""
    from .models.finger.tables import INPUTS

    return ("name", "unit", "start", "meaning"), [
        (f"`{name}`[1..3]", unit, _values(np.asarray(start), unit), text) for name, unit, text, start in INPUTS
    ]


def finger_outputs() -> tuple:
    """(header, rows) of the Finger's outputs: finger.OUTPUTS, in the order of their value references."""
    from .models.finger.tables import OUTPUTS

    rows = [
        (f"`{b.name}`{_index(b.shape)}", b.unit if isinstance(b.unit, str) else ", ".join(b.unit), b.description)
        for b in OUTPUTS
    ]
    return ("name", "unit", "meaning"), rows


def torque_profile_parameters() -> tuple:
    """(header, rows) of TorqueProfile's parameters: models/torque_profile/tables.py KIND, NUMBERS, TABLE."""
    from .models.torque_profile.tables import KIND, NUMBERS, TABLE

    rows = [(f"`{KIND.name}`[1..3]", KIND.unit, _values_text(int(k) for k in KIND.default_array()), KIND.description)]
    rows += [(f"`{n.name}`[1..3]", n.unit, _values(n.default_array()), n.description) for n in NUMBERS]
    tables = _values_text(f'"{t}"' for t in TABLE.default_array())
    rows.append((f"`{TABLE.name}`[1..3]", TABLE.unit, tables, TABLE.description))
    return ("name", "unit", "default", "meaning"), rows


def torque_profile_outputs() -> tuple:
    """(header, rows) of TorqueProfile's outputs: models/torque_profile/tables.py TAU."""
    from .models.torque_profile.tables import TAU

    return ("name", "unit", "meaning"), [(f"`{TAU.name}`[1..3]", TAU.unit, TAU.description)]


def object_parameters() -> tuple:
    """(header, rows) of Object's parameters: models/object/tables.py PARAMETERS."""
    from .models.object.tables import PARAMETERS

    return _parameter_table(PARAMETERS)


def object_variables() -> tuple:
    """(header, rows) of Object's input and outputs: models/object/tables.py INPUTS, OUTPUTS."""
    from .models.object.tables import INPUTS, OUTPUTS

    return ("name", "causality", "unit", "meaning"), [
        (f"`{b.name}`{_index(b.shape)}", causality, b.unit, b.description)
        for causality, blocks in (("input (start 0)", INPUTS), ("output", OUTPUTS))
        for b in blocks
    ]


TABLES = {
    "finger-inputs": finger_inputs,
    "finger-parameters": finger_parameters,
    "finger-outputs": finger_outputs,
    "torque-profile-parameters": torque_profile_parameters,
    "torque-profile-outputs": torque_profile_outputs,
    "object-parameters": object_parameters,
    "object-variables": object_variables,
}


def markdown(name: str) -> str:
    """The Markdown table TABLES[name] (lines ending in a newline); '|' in a cell is escaped."""
    header, rows = TABLES[name]()

    def line(cells):
        return "| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |"

    return "\n".join([line(header), "|" + "---|" * len(header)] + [line(r) for r in rows]) + "\n"


def block(name: str) -> str:
    """A whole generated block, markers included."""
    return f"{BEGIN.format(name=name)}\n{markdown(name)}{END.format(name=name)}"


def regenerate(text: str) -> str:
    """text with every generated block rewritten from the code; ValueError for a block of no known table."""

    def replace(match):
        if match["name"] not in TABLES:
            raise ValueError(f"generated block {match['name']!r} names no table (known: {', '.join(TABLES)})")
        return block(match["name"])

    return BLOCK.sub(replace, text)


def stale(folder: Path) -> list:
    """'file: block' of every generated block in folder/*.md that differs from the code's tables."""
    out = []
    for path in sorted(Path(folder).glob("*.md")):
        text = path.read_text(encoding="utf-8")
        for match in BLOCK.finditer(text):
            if match["name"] not in TABLES or match["body"] != markdown(match["name"]):
                out.append(f"{path}: {match['name']}")
    return out


def main(argv=None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    check = "--check" in args
    args = [a for a in args if a != "--check"]
    folder = Path(args[0] if args else "docs")
    if not folder.is_dir():
        print(f"{folder} is not a folder (run this in the repository's root, or name the docs folder)", file=sys.stderr)
        return 2
    if check:
        out = stale(folder)
        for line in out:
            print(f"out of date: {line}; run `{COMMAND}`", file=sys.stderr)
        return 1 if out else 0
    for path in sorted(folder.glob("*.md")):
        text = path.read_text(encoding="utf-8")
        new = regenerate(text)
        if new != text:
            path.write_text(new, encoding="utf-8")
            print(f"rewrote the generated tables of {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
