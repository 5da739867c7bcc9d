"""The shipped modelDescription of every model in both builds: valid for fmpy, the committed one, complete, every
variable documented."""

import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest
from conftest import MODEL_NAMES
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_fmpy_validate_finds_no_problems(fmus, name):
    assert validate_fmu(str(fmus[name])) == []


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_committed_model_description_is_the_built_one(fmus, name):
    shipped = Path("modeldescription", *(["native"] if fmus["build"] == "native" else []), f"{name}.xml")
    built = (fmus["modeldescription"] / f"{name}.xml").read_bytes()
    committed = (ROOT / shipped).read_bytes()
    assert built == committed, f"{shipped} is stale: run python build_fmu.py and commit it"
    with zipfile.ZipFile(fmus[name]) as z:
        assert z.read("modelDescription.xml") == committed


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_every_variable_has_unit_description_and_start(name):
    root = ET.parse(ROOT / "modeldescription" / f"{name}.xml").getroot()
    units = {u.get("name") for u in root.iter("Unit")}
    variables = list(root.find("ModelVariables"))
    assert len(variables) > 20
    for sv in variables:
        assert sv.get("description"), sv.get("name")
        real = sv.find("Real")
        if real is not None:
            assert real.get("unit") in units, sv.get("name")
        if sv.get("causality") in ("parameter", "input"):
            assert next(iter(sv)).get("start") is not None, sv.get("name")
    outputs = [i for i, sv in enumerate(variables, 1) if sv.get("causality") == "output"]
    initial = [int(u.get("index")) for u in root.find("ModelStructure/InitialUnknowns")]
    assert set(outputs) <= set(initial)
    assert root.find("DefaultExperiment").get("stopTime") == "5.0"


def test_paper_defaults_are_the_start_values():
    root = ET.parse(ROOT / "modeldescription" / "Finger.xml").getroot()
    start = {sv.get("name"): next(iter(sv)).get("start") for sv in root.find("ModelVariables")}
    assert float(start["M_A[3]"]) == 0.0281 and float(start["K_t_P[2]"]) == 1e4
    assert float(start["K_S[1,2]"]) == 1e4 and float(start["r_pulley_A[3,2]"]) == 0.005
    assert float(start["theta0_P[1]"]) == -1.0471975511965976  # -pi/3 exactly
    assert start["like[1]"] == "false" and float(start["tau_A[1]"]) == 0.0


def test_every_start_value_reads_back_as_the_models_own_number():
    """pythonfmu writes 16 digits; pi/3 needs 17: a host applying the declared starts must start where the model
    does, bit for bit."""
    from finger_fmu.models.finger.tables import PARAMETERS, FingerParams
    from finger_fmu.models.variables import element_names

    for path in (ROOT / "modeldescription" / "Finger.xml", ROOT / "modeldescription" / "native" / "Finger.xml"):
        root = ET.parse(path).getroot()
        start = {sv.get("name"): next(iter(sv)).get("start") for sv in root.find("ModelVariables")}
        names = [n for spec in PARAMETERS for n in element_names(spec)]
        for name, value in zip(names, FingerParams().vector()):
            declared = start[name]
            assert (declared == "true") == bool(value) if declared in ("true", "false") else float(declared) == value, (
                path.name,
                name,
                declared,
                value,
            )
