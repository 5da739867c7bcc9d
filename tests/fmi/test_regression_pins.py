"""The regression pins: recordings of the project's own output, which show that nothing changed, not that anything
is right (the physics is checked by invariants and independent references: test_physics.py, test_string_tubes.py,
test_grasping.py, test_accuracy.py, test_object.py).  Two of them:

- the FMUs' pins: what a user sees of the FMUs this session builds (both builds) is, bit for bit, what the FMUs
  gave at the commit the pins were recorded from (tests/data/regression_pins.json, made by
  tests/regression/pins.py, which imports nothing of finger_fmu: it pins the FMUs, not the package's layout);
- the model's pin: the paper scenario of the Finger's model (no FMI) is what the ideal model gave before the real
  string-tubes, joints and contact existed (tests/data/regression_pin_paper_scenario_ideal_model.npz, committed
  with them in 98d5e6a), to 1e-12.

(The reference result each FMU carries, extra/finger-fmu/<Name>_ref.csv, is a pin of the same kind, recorded
when the FMU is built: tests/tools/test_packaging.py.)

Of the FMUs' pins, each case of each build is a test of its own; a difference names the case, the part (an output
block and the time from which the rows differ, a state, a call and its status, a message) and both values.  When a
change is meant (e.g. the pythonfmu build's wording made the native build's, see build_differences in the pins'
header), record the pins again and commit them:

    python build_fmu.py --dest /tmp/fmus && python tests/regression/pins.py --record /tmp/fmus
"""

import json
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import MODEL_NAMES, run

from finger_fmu.models.registry import MODELS

sys.path.insert(0, str(Path(__file__).parents[1] / "regression"))

import pins  # noqa: E402

PINNED = json.loads(pins.PINS.read_text())
CASES = [(build, case) for build in pins.BUILDS for case in PINNED["builds"].get(build, {})]
IDEAL_MODEL = Path(__file__).parents[1] / "data" / "regression_pin_paper_scenario_ideal_model.npz"


def test_the_paper_scenario_of_the_model_is_the_ideal_models_pinned_run():
    """Every output of the paper scenario as the ideal model (before the real string-tubes, joints and contact
    existed) gave it, recorded every 0.25 s: mu_S = 0, T0_S = 0, two-way strings and no stops change nothing."""
    ref = np.load(IDEAL_MODEL)
    t, out = run()
    rows = slice(0, None, 250)
    np.testing.assert_array_equal(t[rows], ref["time"])
    names = [n for n in ref.files if n != "time"]
    assert len(names) == 30
    for name in names:
        scale = max(1.0, np.abs(ref[name]).max())
        np.testing.assert_allclose(out[name][rows], ref[name], rtol=0, atol=1e-12 * scale, err_msg=name)


@pytest.fixture(scope="module")
def recorded(builds):
    """The recording of the session's FMUs (both builds, 5-10 s), as it would read back from its JSON."""
    return pins.normalised(pins.record({build: {m: builds[build][m] for m in pins.MODELS} for build in pins.BUILDS}))


def test_the_pins_say_what_they_are():
    header = PINNED["header"]
    assert header["what"].startswith("REGRESSION PIN of the project's own output")
    assert header["recorded_from"] == pins.RECORDED_FROM and header["format"] == pins.FORMAT
    assert set(PINNED["builds"]) == set(pins.BUILDS)
    assert sorted(pins.MODELS) == sorted(MODEL_NAMES)  # the recorder's own list (it imports no finger_fmu)
    # at least 20 refused inputs across every model, in each build
    for build in pins.BUILDS:
        refusals = [c for c in PINNED["builds"][build] if c.startswith("refusal/")]
        assert len(refusals) >= 20 and {c.split("/")[1] for c in refusals} == {m.room for m in MODELS}


@pytest.mark.slow
def test_no_case_is_new_or_missing(recorded):
    for build in pins.BUILDS:
        assert sorted(recorded[build]) == sorted(PINNED["builds"][build]), build


@pytest.mark.slow
@pytest.mark.parametrize("build, case", CASES, ids=[f"{b}:{c}" for b, c in CASES])
def test_the_fmus_give_the_pinned_case(recorded, build, case):
    if case not in recorded[build]:
        pytest.fail(f"{build} / {case}: not recorded (test_no_case_is_new_or_missing)")
    found = pins.differences(
        {build: {case: PINNED["builds"][build][case]}},
        {build: {case: recorded[build][case]}},
        PINNED["header"].get("build_differences"),
    )
    assert not found, f"{build} / {case} differs from the pins:\n" + "\n".join(found)
