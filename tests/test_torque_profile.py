"""TorqueProfile: the profile model, and its FMU's outputs exactly at the communication points."""
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from fmu_host import Host
from finger_fmu.torque_profile import Profile, parse_table


def test_profiles():
    sine = Profile(1, amplitude=2.0, frequency=0.5, phase=0.1, offset=0.3)
    assert sine.value(0.7) == 0.3 + 2.0 * math.sin(math.pi * 0.7 + 0.1)
    step = Profile(2, offset=1.0, height=0.5, t_start=0.2)
    assert (step.value(0.1999), step.value(0.2)) == (1.0, 1.5)
    ramp = Profile(3, offset=1.0, height=2.0, t_start=1.0, duration=2.0)
    assert [ramp.value(t) for t in (0.5, 1.0, 2.0, 3.0, 9.0)] == [1.0, 1.0, 2.0, 3.0, 3.0]
    table = Profile(4, table="0,0; 1,2; 3,-2")
    assert [table.value(t) for t in (-1.0, 0.5, 1.0, 2.0, 5.0)] == [0.0, 1.0, 2.0, 0.0, -2.0]


@pytest.mark.parametrize("text, message", [("", "empty"), ("0,1; 0,2", "increase"), ("0;1", "not 't,value'"),
                                           ("0,nan", "not finite")])
def test_bad_tables_are_refused(text, message):
    with pytest.raises(ValueError, match=message):
        parse_table(text)


def test_fmu_validates(fmus):
    assert validate_fmu(str(fmus["TorqueProfile"])) == []


def test_default_is_the_papers_eqs_7_to_9_exactly_at_the_communication_points(fmus):
    res = simulate_fmu(str(fmus["TorqueProfile"]), stop_time=2.0, step_size=1e-3, output_interval=1e-3)
    t = res["time"]
    for i, a in enumerate((0.001, 0.00025, 0.00005)):
        assert np.array_equal(res[f"tau[{i + 1}]"], a * np.sin(2 * np.pi * 0.5 * t))


def test_step_ramp_and_table_through_the_fmu(fmus):
    start = {"kind[1]": 2, "height[1]": 0.5, "t_start[1]": 0.25,
             "kind[2]": 3, "height[2]": 2.0, "t_start[2]": 0.25, "duration[2]": 0.5,
             "kind[3]": 4, "table[3]": "0,0; 0.5,1; 1,0"}
    res = simulate_fmu(str(fmus["TorqueProfile"]), stop_time=1.0, step_size=0.125, output_interval=0.125,
                       start_values=start)
    np.testing.assert_array_equal(res["tau[1]"], np.where(res["time"] >= 0.25, 0.5, 0.0))
    np.testing.assert_array_equal(res["tau[2]"], np.clip((res["time"] - 0.25) / 0.5, 0, 1) * 2.0)
    np.testing.assert_array_equal(res["tau[3]"], np.interp(res["time"], [0, 0.5, 1], [0, 1, 0]))


def test_bad_table_is_logged_and_refused(fmus):
    host = Host(fmus["TorqueProfile"])
    host.slave.setupExperiment(startTime=0.0)
    host.slave.enterInitializationMode()
    host.slave.setInteger([host.vr["kind[2]"]], [4])
    host.slave.setString([host.vr["table[2]"]], ["0,1; 0,2"])
    host.slave.exitInitializationMode()
    assert "channel 2: the times of the table must increase strictly" in host.text()
    with pytest.raises(FMICallException) as e:
        host.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    assert e.value.status == 2
    host.close()
