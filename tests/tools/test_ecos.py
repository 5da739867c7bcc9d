"""The native FingerPaper.ssp in Ecos (ecospy, a C++ co-simulation engine from PyPI with its own binaries; on
Debian it needs libtbb12), issue 9 item 7: the paper scenario's motion, as the fmpy master gives it.

Ecos holds the inputs over each step: the master runs with derivatives=False, from the SSP's parameter
bindings (finger_fmu.ssp.simulate_ecos sets them; Ecos would apply only one named parameter set).  The two
agree to 1e-8 rad over 5 s at 1 ms (measured 9.9e-9), not bit for bit: Ecos's time is the sum of its steps
(5.000000000000004 s at the end), so TorqueProfile's torques differ from the master's by up to 1e-15 N.m, and
one ulp of torque moves the model by 3.4e-8 rad over 5 s (tests/bindings/test_win64.py).  Asserted: 1e-7 rad.

The `ecos` command of the wheel (the engine as a C++ executable) runs the same SSP with no Python in its
process: no PYTHON* variables, no LD_PRELOAD, no libpython among its libraries.  Its CSV has 6 decimals.
"""

import os
import shutil
import stat
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd

from finger_fmu import cosim, ssp

try:
    import ecospy
except OSError as e:  # its engine, libecosc.so, links Debian's libtbb.so.12
    pytest.skip(f"ecospy cannot load its engine (Debian: apt-get install libtbb12): {e}", allow_module_level=True)
except ImportError:
    pytest.skip("ecospy is not installed (pip install '.[ssp]')", allow_module_level=True)

pytestmark = pytest.mark.slow  # a C++ engine, its own process for the command

T, H = 5.0, 1e-3
ANGLES = [f"theta_{s}[{i}]" for s in "AP" for i in (1, 2, 3)]
TOL = 1e-7  # rad: inputs that differ in the last bits (measured 9.9e-9; one ulp of torque: 3.4e-8)


def bindings(path) -> dict:
    """The SSP's parameter bindings as start values: {component: {parameter: value}}."""
    convert = {"Real": float, "Integer": int, "Boolean": lambda v: v in ("true", "1"), "String": str}
    return {
        c.name: {
            p.name: convert[p.type](p.value)
            for b in c.parameterBindings
            for ps in b.parameterValues
            for p in ps.parameters
        }
        for c in read_ssd(str(path)).system.elements
    }


@pytest.fixture(scope="module")
def master(native_fmus):
    fmus = {n: native_fmus[n] for n in ("TorqueProfile", "Finger")}
    return cosim.run(
        fmus, stop_time=T, step_size=H, start_values=bindings(native_fmus["FingerPaper"]), derivatives=False
    )


@pytest.fixture(scope="module")
def ecos(native_fmus):
    t0 = time.perf_counter()
    result = ssp.simulate_ecos(native_fmus["FingerPaper"], stop_time=T, step_size=H)
    print(f"\nEcos {ecospy.EcosLib.version()}: {T:g} s at {H:g} s in {time.perf_counter() - t0:.2f} s wall")
    return result


def test_ecos_gives_the_masters_motion(ecos, master):
    assert len(ecos) == len(master) == int(round(T / H)) + 1
    np.testing.assert_allclose(ecos["time"], master["time"], atol=1e-12, rtol=0)  # a sum of steps
    np.testing.assert_allclose(ecos["tau_A[1]"], master["tau_A[1]"], atol=1e-14, rtol=0)  # the held inputs
    dev = max(np.abs(ecos[n] - master[n]).max() for n in ANGLES)
    print(f"\nEcos vs the fmpy master (derivatives=False): joint angles {dev:.2e} rad over {T:g} s")
    assert dev < TOL
    for n in ("r_P[3,1]", "r_P[3,2]"):
        np.testing.assert_allclose(ecos[n], master[n], atol=TOL * 0.1, rtol=0, err_msg=n)  # m, 10 cm links
    assert abs(ecos["theta_P[1]"][-1] - ecos["theta_P[1]"][0]) > 1e-3  # the finger moved


def test_ecos_applies_the_ssp_parameter_bindings(native_fmus, tmp_path):
    like = ssp.build_ssp(
        {n: native_fmus[n] for n in ("TorqueProfile", "Finger")},
        tmp_path / "like.ssp",
        parameters={"Finger": {"like[1]": True, "like[2]": True, "like[3]": True}},
    )
    r = ssp.simulate_ecos(like, stop_time=0.5, step_size=H)
    d_A, d_P = r["theta_A[1]"][-1] - r["theta_A[1]"][0], r["theta_P[1]"][-1] - r["theta_P[1]"][0]
    assert d_A > 0.01 and d_P == pytest.approx(d_A, rel=1e-2)  # like: the passive joint turns the same way


def test_the_ecos_command_runs_the_ssp_with_no_python_in_its_process(native_fmus, ecos, tmp_path):
    # the wheel's C++ executable (ecospy 0.7.2 installs it without the executable bit: a copy gets it)
    exe = tmp_path / "ecos"
    shutil.copy(Path(ecospy.__file__).parent / "binaries" / "ecos", exe)
    exe.chmod(exe.stat().st_mode | stat.S_IXUSR)
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON") and k != "LD_PRELOAD"}
    env["TMPDIR"] = str(tmp_path)  # where it unpacks the SSP (and leaves it)
    cmd = [
        str(exe),
        "simulate",
        "--path",
        str(native_fmus["FingerPaper"]),
        "--stepSize",
        repr(H),
        "--stopTime",
        repr(T),
        "--parameterSet",
        "Finger_bindings",
        "--rtf",
        "20",
        "-l",
        "warn",
    ]
    log = tmp_path / "ecos.log"
    with open(log, "w") as f:
        proc = subprocess.Popen(cmd, cwd=tmp_path, env=env, stdin=subprocess.DEVNULL, stdout=f, stderr=f)
    libs, environ = None, None
    try:
        while proc.poll() is None and libs is None:  # the process, once it has loaded the Finger
            try:
                maps = Path(f"/proc/{proc.pid}/maps").read_text()
                if "Finger.so" in maps:
                    libs = {line.split()[-1] for line in maps.splitlines() if ".so" in line}
                    environ = Path(f"/proc/{proc.pid}/environ").read_bytes().split(b"\0")
            except OSError:
                break
            time.sleep(0.01)
        assert proc.wait(timeout=300) == 0, log.read_text()[-2000:]
    finally:
        if proc.poll() is None:
            proc.kill()
    assert libs is not None, "did not see the ecos process with the Finger loaded"
    assert any(p.endswith("/binaries/linux64/Finger.so") for p in libs), sorted(libs)
    assert not [p for p in libs if "python" in Path(p).name.lower()], sorted(libs)
    assert not [e for e in environ if e.startswith(b"PYTHON") or e.startswith(b"LD_PRELOAD=")]
    # its CSV separates by ", " (names such as r_P[3,1] and the tables hold bare commas)
    lines = (tmp_path / "FingerPaper.csv").read_text().splitlines()
    header = lines[0].split(", ")
    cols = [header.index("time")] + [header.index(f"Finger::{n}[REAL]") for n in ANGLES]
    rows = np.array([[float(f[c]) for c in cols] for f in (line.split(", ") for line in lines[1:])])
    idx = np.searchsorted(ecos["time"], rows[:, 0] - 1e-9)
    np.testing.assert_allclose(rows[:, 0], ecos["time"][idx], atol=1e-9, rtol=0)
    assert rows[-1, 0] > T - 2 * H
    for j, n in enumerate(ANGLES):
        np.testing.assert_allclose(rows[:, 1 + j], ecos[n][idx], atol=1e-6, rtol=0, err_msg=n)  # 6 decimals
