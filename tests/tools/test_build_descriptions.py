"""Both builds' modelDescriptions are written from the models' tables (model_description.py): the writer gives the
committed modeldescription/ files, the pythonfmu build refuses a slave that declares other variables."""

from pathlib import Path

import pytest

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
