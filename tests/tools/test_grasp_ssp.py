"""FingerGrasp.ssp: TorqueProfile, Finger and Object with the force and pose coupled across FMUs, in the
master, fmpy's SSP support and libcosim, and its convergence with the communication step."""

import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

from finger_fmu import cosim, ssp
from finger_fmu.scenarios import GRASP

THETA_P = [f"theta_P[{i}]" for i in (1, 2, 3)]


def master(fmus, step_size):
    return cosim.run(
        {n: fmus[n] for n in GRASP.components},
        GRASP.connections,
        stop_time=GRASP.stop_time,
        step_size=step_size,
        start_values=GRASP.parameters,
    )


@pytest.fixture(scope="module")
def grasp_1ms(fmus):
    return master(fmus, 1e-3)


def test_the_ssp_holds_the_three_fmus_and_the_grasp_connections(fmus):
    with zipfile.ZipFile(fmus["FingerGrasp"]) as z:
        names = set(z.namelist())
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    assert {f"resources/{n}.fmu" for n in GRASP.components} <= names
    q = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
    wired = {
        (c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
        for c in root.iter(q + "Connection")
    }
    assert wired == set(GRASP.connections)
    assert ("Finger", "F_O[2]", "Object", "F_O[2]") in wired and ("Object", "r_O[1]", "Finger", "r_O[1]") in wired


@pytest.mark.slow
def test_the_master_grasps_the_mounted_cylinder(grasp_1ms):
    r = grasp_1ms
    assert r["F_grip"][0] == 0.0 and r["F_grip"][-1] > 0.1  # it touches only once closed, and holds
    shift = np.hypot(r["r_O[1]"] - r["r_O[1]"][0], r["r_O[2]"] - r["r_O[2]"][0])
    assert 0.0 < shift.max() < 1e-3  # the finger pushes the spring-mounted cylinder, by less than a millimetre
    # the object's mount holds the finger's push at rest: k_mount x shift = |F_O|
    F_O = np.hypot(r["F_O[1]"][-1], r["F_O[2]"][-1])
    np.testing.assert_allclose(1000.0 * shift[-1], F_O, rtol=2e-2)


@pytest.mark.slow
def test_libcosim_runs_the_grasp_as_the_master(fmus, grasp_1ms):
    pytest.importorskip("libcosimpy")
    r = ssp.simulate_libcosim(fmus["FingerGrasp"], stop_time=GRASP.stop_time, step_size=1e-3)
    m = grasp_1ms
    # libcosim hands each output on one step later than the master: the coupling error is O(step)
    np.testing.assert_allclose(r["F_grip"][-1], m["F_grip"][-1], rtol=1e-2)
    for name in THETA_P:
        assert abs(r[name][-1] - m[name][-1]) < 5e-3, name


@pytest.mark.slow
def test_fmpy_ssp_support_runs_the_grasp(fmus, grasp_1ms):
    """fmpy's simulate_ssp starts every connection at 0 (it reads no output before the first step), so the
    finger's first step sees the cylinder at the origin and is kicked; the grasp still closes and holds."""
    r = ssp.simulate_fmpy(fmus["FingerGrasp"], stop_time=GRASP.stop_time, step_size=1e-3)
    assert r["F_grip"][0] > 10.0  # the kick of the first step: the object at the origin
    np.testing.assert_allclose(r["F_grip"][-1], grasp_1ms["F_grip"][-1], rtol=5e-2)


@pytest.mark.slow
def test_the_grasp_converges_with_the_communication_step(native_fmus):
    """Against a 0.25 ms run: the impact's peak grip force and the passive angles converge as the step
    shrinks, and from 1 ms on the held grasp agrees to 1 %."""
    ref = master(native_fmus, 2.5e-4)
    peak, theta, final = [], [], []
    for H in (2e-3, 1e-3, 5e-4):
        r = master(native_fmus, H)
        peak.append(abs(r["F_grip"].max() - ref["F_grip"].max()))
        theta.append(max(np.abs(np.interp(r["time"], ref["time"], ref[n]) - r[n]).max() for n in THETA_P))
        final.append(abs(r["F_grip"][-1] - ref["F_grip"][-1]) / ref["F_grip"][-1])
    assert peak[0] > peak[1] > peak[2] and theta[0] > theta[1] > theta[2]
    assert final[1] < 1e-2 and final[2] < 1e-2
