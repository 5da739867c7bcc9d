"""Reliability of both FMUs: whole-state save and restore, reset, many instances, bad input."""
import math
import time

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from fmu_host import Host, outputs, step_paper

DISCARD, ERROR, FATAL = 2, 3, 4


def test_finger_state_restores_bitwise(fmus):
    host = Host(fmus["Finger"])
    host.initialize()
    step_paper(host, 0, 300)
    state = host.slave.getFMUstate()
    first = step_paper(host, 300, 300)
    host.slave.setFMUstate(state)
    assert step_paper(host, 300, 300) == first  # every output, bit for bit
    blob = host.slave.serializeFMUstate(state)
    host.slave.freeFMUstate(state)
    other = Host(fmus["Finger"], instance_name="other")
    other.initialize()
    other.slave.setFMUstate(other.slave.deSerializeFMUstate(blob))
    assert other.slave.serializeFMUstate(other.slave.getFMUstate()) == blob  # the same state, byte for byte
    assert step_paper(other, 300, 300) == first
    other.close()
    host.close()


def test_torque_profile_state_restores(fmus):
    host = Host(fmus["TorqueProfile"])
    host.initialize()
    vrs = [host.vr[f"tau[{i}]"] for i in (1, 2, 3)]
    for k in range(100):
        host.slave.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    state = host.slave.getFMUstate()
    blob = host.slave.serializeFMUstate(state)
    at = host.slave.getReal(vrs)
    for k in range(100, 200):
        host.slave.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    host.slave.setFMUstate(host.slave.deSerializeFMUstate(blob))
    assert host.slave.getReal(vrs) == at
    host.close()


def test_damaged_state_is_refused_and_the_instance_goes_on(fmus):
    host = Host(fmus["Finger"])
    host.initialize()
    before = step_paper(host, 0, 50)
    for _ in range(100):
        assert not host.restore(b"not a state" * 3)
    assert "not a serialized Finger state" in host.text()
    assert host.slave.getReal(outputs(host)) == before
    host.close()


def test_reset_gives_a_fresh_instance(fmus):
    fresh = Host(fmus["Finger"], instance_name="fresh")
    fresh.initialize(**{"like[1]": True})
    expected = step_paper(fresh, 0, 200)
    fresh.close()
    host = Host(fmus["Finger"])
    host.initialize()
    step_paper(host, 0, 200)
    host.slave.reset()
    host.initialize(**{"like[1]": True})
    assert step_paper(host, 0, 200) == expected
    host.close()


def test_instances_are_independent(fmus):
    hosts = [Host(fmus["Finger"], instance_name=f"finger{i}") for i in range(3)]
    profile = Host(fmus["TorqueProfile"], instance_name="profile")
    profile.initialize()
    for i, h in enumerate(hosts):
        h.initialize(**{"K_S[1,1]": 1e4 * (i + 1)})
    for k in range(100):  # interleaved
        profile.slave.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        for h in hosts:
            step_paper(h, k, 1)
    interleaved = [h.slave.getReal(outputs(h)) for h in hosts]
    for h in hosts + [profile]:
        h.close()
    for i in range(3):
        alone = Host(fmus["Finger"], instance_name="alone")
        alone.initialize(**{"K_S[1,1]": 1e4 * (i + 1)})
        assert step_paper(alone, 0, 100) == interleaved[i]
        alone.close()
    assert interleaved[0] != interleaved[1]


def expect_refused(host, t, h, text):
    with pytest.raises(FMICallException) as e:
        host.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    assert e.value.status in (DISCARD, ERROR)
    assert text in host.messages[-1][1], host.messages[-1]
    assert host.messages[-1][0] == ERROR


def test_repeated_bad_calls_do_not_harm_the_instance(fmus):
    clean = Host(fmus["Finger"], instance_name="clean")
    clean.initialize()
    step_paper(clean, 0, 20)
    expected = step_paper(clean, 20, 20)
    clean.close()

    host = Host(fmus["Finger"])
    host.initialize()
    step_paper(host, 0, 20)
    good = host.slave.getReal(outputs(host))
    inputs = [f"tau_A[{i}]" for i in (1, 2, 3)] + [f"F_tip[{i}]" for i in (1, 2, 3)]
    held = dict(zip(inputs, host.get(inputs)))
    t = 20e-3
    for n in range(120):
        bad = n % 6
        if bad == 0:
            host.set_named({"tau_A[2]": float("nan")})
            expect_refused(host, t, 1e-3, "tau_A[2] = nan")
        elif bad == 1:
            host.set_named({"F_tip[3]": float("inf")})
            expect_refused(host, t, 1e-3, "F_tip[3] = inf")
        elif bad == 2:
            expect_refused(host, t, 0.0, "step size 0.0 must be a finite number > 0")
        elif bad == 3:
            expect_refused(host, t, -1e-3, "step size -0.001")
        elif bad == 4:
            expect_refused(host, t, 1e9, "larger than one call can take")
        else:
            host.set_named({"M_A[1]": -1.0})  # a fixed parameter after initialization: ignored, warned
            assert host.messages[-1][0] == 1 and "fixed parameter" in host.messages[-1][1]
        host.set_named(held)  # the bad values replaced by the ones held before
        assert host.slave.getReal(outputs(host)) == good  # nothing lost
    assert step_paper(host, 20, 20) == expected
    host.close()


def test_out_of_order_and_bad_parameters_are_refused(fmus):
    host = Host(fmus["Finger"])
    for _ in range(100):  # doStep before initialization
        with pytest.raises(FMICallException) as e:
            host.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
        assert e.value.status in (DISCARD, ERROR)  # pythonfmu: discard; native: a call in the wrong state
    assert "not been initialised" in host.messages[-1][1] or "fmi2DoStep" in host.messages[-1][1]
    host.initialize(**{"r_pulley_A[2,1]": 0.0, "K_t_P[3]": float("inf"), "R_S[1,1]": -5.0})
    text = host.text()
    for problem in ("r_pulley_A[2,1] = 0.0 m must be > 0", "K_t_P[3] = inf is not a finite number",
                    "R_S[1,1] = -5.0 N.s/m must be >= 0"):
        assert problem in text
    expect_refused(host, 0.0, 1e-3, "parameters were refused")
    host.close()


def test_a_torque_too_large_for_the_integrator_is_refused_and_the_state_kept(fmus):
    host = Host(fmus["Finger"])
    host.initialize()
    step_paper(host, 0, 10)
    held = host.get(["tau_A[1]"])[0]
    good = host.slave.getReal(outputs(host))
    host.set_named({"tau_A[1]": 1e6})
    t0 = time.perf_counter()
    with pytest.raises(FMICallException) as e:
        for k in range(10, 1000):
            host.slave.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
            good = host.slave.getReal(outputs(host))
    assert time.perf_counter() - t0 < 60  # refused, not ground on for ever
    assert e.value.status == DISCARD and "doStep refused" in host.text()
    print(host.messages[-1][1])
    host.set_named({"tau_A[1]": held})
    assert host.slave.getReal(outputs(host)) == good  # the last good state
    assert all(math.isfinite(v) for v in good)
    host.close()
