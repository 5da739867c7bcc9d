"""The documentation says what the code does: every variable and parameter table in docs/ is generated from the
code's own tables (finger_fmu.doc_tables) and up to date, and the generated parameter table has every parameter
with its unit and range; the README's two fresh-machine commands are those .ci/run runs."""

import math
import re
from pathlib import Path

import pytest

from finger_fmu import doc_tables
from finger_fmu.models.finger.tables import PARAMETERS

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
FIX = f"run `{doc_tables.COMMAND}` in the repository's root and commit the docs/ it rewrites"


def tables(text: str) -> list:
    """(first line number, header cells) of every Markdown table in text."""
    out, previous = [], ""
    for n, line in enumerate(text.splitlines(), 1):
        if line.startswith("|") and not previous.startswith("|"):
            out.append((n, [c.strip() for c in line.strip().strip("|").split("|")]))
        previous = line
    return out


def test_every_generated_table_in_docs_is_up_to_date():
    assert doc_tables.stale(DOCS) == [], FIX


def test_every_table_of_variables_or_parameters_in_docs_is_a_generated_one():
    for path in DOCS.glob("*.md"):
        text = path.read_text(encoding="utf-8")
        generated = [
            (text[: m.start()].count("\n") + 1, text[: m.end()].count("\n") + 1)
            for m in doc_tables.BLOCK.finditer(text)
        ]
        for line, header in tables(text):
            if header[0] == "name":  # a table of variables or parameters
                assert any(a < line < b for a, b in generated), (
                    f"{path.name}:{line}: a table of names written by hand; generate it ({FIX})"
                )


def test_each_of_the_code_tables_is_in_docs():
    found = {m["name"] for path in DOCS.glob("*.md") for m in doc_tables.BLOCK.finditer(path.read_text("utf-8"))}
    assert found == set(doc_tables.TABLES)


def test_a_stale_block_is_found_and_rewritten(tmp_path):
    good = doc_tables.block("finger-outputs")
    (tmp_path / "x.md").write_text(f"# x\n\n{good.replace('| `P_in` | W |', '| `P_in` | kW |')}\n")
    assert doc_tables.stale(tmp_path) == [f"{tmp_path / 'x.md'}: finger-outputs"]
    assert doc_tables.main(["--check", str(tmp_path)]) == 1
    assert doc_tables.main([str(tmp_path)]) == 0
    assert doc_tables.stale(tmp_path) == [] and (tmp_path / "x.md").read_text() == f"# x\n\n{good}\n"


def number(text: str) -> float:
    """'1e-06', '-2π' -> float."""
    text = re.sub(r"(?<![\d.])π", "1π", text)
    return float(eval(text.replace("π", "*math.pi"), {"math": math}))


def test_the_parameter_table_has_every_parameter_with_its_unit_and_range():
    text = (DOCS / "model.md").read_text(encoding="utf-8")
    start = text.index("| name | unit | default | range | meaning |")
    rows = [
        [c.strip() for c in re.split(r"(?<!\\)\|", line.strip("|"))]  # '\|' is a '|' in a cell
        for line in text[start:].split("\n\n")[0].splitlines()[2:]
        if line.startswith("|")
    ]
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


def test_the_readme_commands_are_the_ones_ci_runs():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    commands = re.findall(r"```sh\n(npm ci --prefix viewer && .*)\n```", readme)
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    assert len(commands) == 2 and all(c in ci for c in commands)


def anchor(heading: str) -> str:
    """GitHub's anchor of a Markdown heading: lower case, punctuation dropped, spaces to hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def test_every_relative_link_in_the_readme_and_docs_leads_somewhere():
    pages = [ROOT / "README.md", *sorted(DOCS.glob("*.md"))]
    for page in pages:
        text = page.read_text(encoding="utf-8")
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+:", target):  # http:, https:, mailto:
                continue
            path, _, fragment = target.partition("#")
            linked = (page.parent / path).resolve() if path else page
            assert linked.exists(), f"{page.name}: {target} does not exist"
            if fragment and linked.suffix == ".md":
                headings = re.findall(r"^#+ (.+)$", linked.read_text(encoding="utf-8"), re.M)
                assert fragment in {anchor(h) for h in headings}, f"{page.name}: no heading #{fragment} in {path}"


def test_the_readme_names_every_input_of_the_finger_and_only_real_outputs():
    """The README's 'Connecting Finger.fmu' tables: every input is in the input table; every name in the
    output table (its first column, `a_*` for the A and P twins) is an output of the Finger."""
    from finger_fmu.models.finger.tables import INPUTS, OUTPUTS

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text[text.index("## Connecting Finger.fmu") :]
    section = section[: section.index("\n## ", 1)]
    inputs_table, outputs_table = section.split("Outputs (", 1)
    named = lambda table: {  # noqa: E731 - the names in `backticks` of the first column, indices dropped
        re.sub(r"\[.*", "", n)
        for line in table.splitlines()
        if line.startswith("| `")
        for n in re.findall(r"`([^`]+)`", line.split("|")[1])
    }
    assert named(inputs_table) == {name for name, *_ in INPUTS}
    outputs = {o.name for o in OUTPUTS}
    for name in named(outputs_table):
        want = {name.replace("*", s) for s in "AP"} if "*" in name else {name}
        assert want <= outputs, name


def test_the_schematic_is_drawn_by_its_script(tmp_path):
    """docs/schematic.py draws the README's schematic from the paper's parameters."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("schematic", DOCS / "schematic.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert module.main(["--out", str(tmp_path / "s.png")]) == 0
    assert (tmp_path / "s.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "(docs/schematic.png)" in (ROOT / "README.md").read_text(encoding="utf-8")


def test_the_repository_has_its_licence_and_the_readme_points_fmpy_at_the_native_build():
    assert (ROOT / "LICENSE").read_text() == (ROOT / "src/finger_fmu/LICENSE.txt").read_text()
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    commands = [line for line in readme.splitlines() if "fmpy simulate" in line and line.strip().startswith(".venv")]
    assert commands and all("build/native/Finger.fmu" in c for c in commands), commands


@pytest.mark.slow
def test_every_example_describes_itself_in_whole_sentences():
    """--help of each example: the description is its docstring's first paragraph, not a line cut mid-sentence."""
    import subprocess
    import sys

    scripts = sorted((ROOT / "examples").glob("*/*.py"))
    assert len(scripts) >= 8
    for script in scripts:
        help_text = subprocess.run([sys.executable, script, "--help"], capture_output=True, text=True).stdout
        description = " ".join(help_text.split("\n\n")[1].split())
        first = " ".join(script.read_text().split('"""')[1].strip().split("\n\n")[0].split())
        assert description == first and description.endswith((".", ")")), (script.name, description)
