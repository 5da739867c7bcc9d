"""The regression pins: what a user sees of the FMUs this session builds (both builds) is, bit for bit, what the
FMUs gave at the commit the pins were recorded from (tests/data/regression_pins.json, made by
tests/regression/pins.py, which imports nothing of finger_fmu: it pins the FMUs, not the package's layout).

Each case of each build is a test of its own; a difference names the case, the part (an output block and the
time from which the rows differ, a state, a call and its status, a message) and both values.  A pin shows that
nothing changed, not that anything is right.  When a change is meant (e.g. the pythonfmu build's wording made
the native build's, see build_differences in the pins' header), record the pins again and commit them:

    python build_fmu.py --dest /tmp/fmus && python tests/regression/pins.py --record /tmp/fmus
"""
import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent / "regression"))

import pins  # noqa: E402

pytestmark = pytest.mark.slow

PINNED = json.loads(pins.PINS.read_text())
CASES = [(build, case) for build in pins.BUILDS for case in PINNED["builds"].get(build, {})]


@pytest.fixture(scope="module")
def recorded(builds):
    """The recording of the session's FMUs (both builds, 5-10 s), as it would read back from its JSON."""
    return pins.normalised(pins.record({build: {m: builds[build][m] for m in pins.MODELS} for build in pins.BUILDS}))


def test_the_pins_say_what_they_are():
    header = PINNED["header"]
    assert header["what"].startswith("REGRESSION PIN of the project's own output")
    assert header["recorded_from"] == pins.RECORDED_FROM and header["format"] == pins.FORMAT
    assert set(PINNED["builds"]) == set(pins.BUILDS)
    # at least 20 refused inputs across the three models, in each build
    for build in pins.BUILDS:
        refusals = [c for c in PINNED["builds"][build] if c.startswith("refusal/")]
        assert len(refusals) >= 20 and {c.split("/")[1] for c in refusals} == {"finger", "torque_profile", "object"}


def test_no_case_is_new_or_missing(recorded):
    for build in pins.BUILDS:
        assert sorted(recorded[build]) == sorted(PINNED["builds"][build]), build


@pytest.mark.parametrize("build, case", CASES, ids=[f"{b}:{c}" for b, c in CASES])
def test_the_fmus_give_the_pinned_case(recorded, build, case):
    if case not in recorded[build]:
        pytest.fail(f"{build} / {case}: not recorded (test_no_case_is_new_or_missing)")
    found = pins.differences({build: {case: PINNED["builds"][build][case]}}, {build: {case: recorded[build][case]}},
                             PINNED["header"].get("build_differences"))
    assert not found, f"{build} / {case} differs from the pins:\n" + "\n".join(found)
