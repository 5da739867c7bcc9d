"""Both builds' modelDescriptions are written from the models' tables (model_description.py): the writer gives the
committed modeldescription/ files, the pythonfmu build refuses a slave that declares other variables, and the
native build needs no pythonfmu."""

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy.validation import validate_fmu

from finger_fmu.build import check_variables
from finger_fmu.model_description import model_description
from finger_fmu.models.registry import BY_NAME, MODELS

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("build", ["pythonfmu", "native"])
@pytest.mark.parametrize("model", MODELS, ids=[m.name for m in MODELS])
def test_the_writer_gives_the_committed_model_description(model, build):
    committed = ROOT / "modeldescription" / ("native" if build == "native" else "") / f"{model.name}.xml"
    assert model_description(model, build) == committed.read_bytes(), f"{committed} is not the writer's"


def test_a_slave_declaring_other_variables_than_the_tables_is_refused():
    xml = model_description(BY_NAME["TorqueProfile"], "pythonfmu")
    check_variables(xml, xml, "TorqueProfile")  # the same variables: accepted
    for changed in (
        xml.replace(b'<Real start="0.001" unit="N.m" />', b'<Real start="0.002" unit="N.m" />'),  # a start value
        xml.replace(b'name="tau[3]"', b'name="tau[4]"'),  # a name
        xml.replace(b'causality="output"', b'causality="local"', 1),  # a causality
    ):
        assert changed != xml
        with pytest.raises(ValueError, match="does not declare the variables of its tables"):
            check_variables(changed, xml, "TorqueProfile")


# run first in a subprocess: `import pythonfmu` (and of any module below it) fails there
NO_PYTHONFMU = """
import sys

class NoPythonfmu:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] == "pythonfmu":
            raise ImportError(f"no {name} here: the native build must not need it")

sys.meta_path.insert(0, NoPythonfmu())
try:
    import pythonfmu
except ImportError:
    pass
else:
    raise SystemExit("pythonfmu is importable")
"""


def without_pythonfmu(code: str, tmp_path: Path) -> None:
    """Run code in a Python where pythonfmu cannot be imported; it must not import it either."""
    script = tmp_path / "no_pythonfmu.py"
    script.write_text(NO_PYTHONFMU + code + "\nassert not any(m.split('.')[0] == 'pythonfmu' for m in sys.modules)\n")
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr[-3000:]


def test_the_native_sources_are_written_without_pythonfmu(tmp_path):
    without_pythonfmu(
        "from pathlib import Path\n"
        "from finger_fmu.model_description import model_description\n"
        "from finger_fmu.models.registry import MODELS\n"
        "from finger_fmu.native.build import write_sources\n"
        "for m in MODELS:\n"
        "    (Path(m.name)).mkdir()\n"
        "    write_sources(m, model_description(m, 'native'), Path(m.name))\n",
        tmp_path,
    )
    for m in MODELS:
        assert set(m.native_sources) | {f"{m.room}_vars.h"} <= {p.name for p in (tmp_path / m.name).rglob("*")}


@pytest.mark.slow  # the native build: compiles every model for every toolchain, runs the default experiments
def test_the_native_fmus_build_without_pythonfmu_and_validate(tmp_path):
    dest, md = tmp_path / "build", tmp_path / "modeldescription"
    without_pythonfmu(
        "from finger_fmu.cli import main\n"
        f"assert main(['build', '--native-only', '--dest', {str(dest)!r}, '--model-description', {str(md)!r}]) in (0, None)\n",
        tmp_path,
    )
    assert not any(dest.glob("*.fmu")), "the pythonfmu FMUs were built too"
    for m in MODELS:
        fmu = dest / "native" / f"{m.name}.fmu"
        assert validate_fmu(str(fmu)) == [], m.name
        with zipfile.ZipFile(fmu) as z:
            assert (
                z.read("modelDescription.xml") == (ROOT / "modeldescription" / "native" / f"{m.name}.xml").read_bytes()
            )
        assert (md / "native" / f"{m.name}.xml").read_bytes() == model_description(m, "native")
    assert {p.name for p in (dest / "native").glob("*.ssp")} == {"FingerPaper.ssp", "FingerGrasp.ssp"}
