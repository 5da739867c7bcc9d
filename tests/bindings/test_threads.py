"""Many instances on many threads: 8 threads, each co-simulating the paper scenario (TorqueProfile -> Finger, 5 s,
1 ms) on its own instances with its own K_S, give each case bit for bit what it gives alone: in a C host (pthreads)
and from Python threads through finger_fmu.cosim, both builds (the pythonfmu one serialised by the GIL)."""

import os
import shutil
import sysconfig
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from c_hosts import compile_host, threads_host_run
from fmpy import read_model_description
from fmu_host import threaded_runs

from finger_fmu import cosim
from finger_fmu.host_env import host_environment

K_S = [4e3 + 1.5e3 * k for k in range(8)]  # N/m, one per thread: the strings of every joint pair
STRINGS = [f"K_S[{i},{j}]" for i in (1, 2, 3) for j in (1, 2)]
CASES = [{"Finger": dict.fromkeys(STRINGS, k)} for k in K_S]


def finger_outputs(fmus) -> list:
    return [v.name for v in read_model_description(str(fmus["Finger"])).modelVariables if v.causality == "output"]


def alone(fmus) -> list:
    """Each case's last row of the paper scenario, one case after the other on one thread."""
    return [cosim.run({n: fmus[n] for n in ("TorqueProfile", "Finger")}, start_values=c)[-1] for c in CASES]


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("cc") is None, reason="needs a C compiler")
def test_eight_pthreads_give_each_case_bit_for_bit(fmus, tmp_path):
    if fmus["build"] == "pythonfmu" and not sysconfig.get_config_var("INSTSONAME"):
        pytest.skip("the pythonfmu build in a C host needs a shared libpython")
    exe = compile_host("threads_host.c", tmp_path / "threads_host", "-O2", "-pthread")
    unzipped = {}
    for name in ("Finger", "TorqueProfile"):
        unzipped[name] = tmp_path / name
        zipfile.ZipFile(fmus[name]).extractall(unzipped[name])
    env = dict(os.environ, **host_environment()) if fmus["build"] == "pythonfmu" else None
    outs = finger_outputs(fmus)
    together, _ = threads_host_run(exe, unzipped, 8, 5000, 1e-3, STRINGS, K_S, outs, env)
    one_by_one, _ = threads_host_run(exe, unzipped, 1, 5000, 1e-3, STRINGS, K_S, outs, env)
    assert np.array(together).tobytes() == np.array(one_by_one).tobytes()
    assert len({row[outs.index("theta_P[1]")] for row in together}) == len(K_S)  # the cases differ
    # and the C host's case is the fmpy master's, bit for bit
    expected = np.array([[row[n] for n in outs] for row in alone(fmus)])
    assert np.array(together).tobytes() == expected.tobytes()


@pytest.mark.slow
def test_eight_python_threads_give_each_case_bit_for_bit(fmus):
    pair = {n: fmus[n] for n in ("TorqueProfile", "Finger")}
    rows, _ = threaded_runs(pair, CASES, 8)
    assert [r.tobytes() for r in rows] == [r.tobytes() for r in alone(fmus)]


@pytest.mark.slow
def test_instances_made_in_many_threads_at_once_leave_the_working_directory(fmus):
    """fmpy's FMU2Slave changes into the library's folder while it loads it: cosim.Instance makes them one at a time,
    so that no thread returns into another's folder (removed when that instance closes)."""
    log: list = []
    cwd = os.getcwd()

    def cycle(k):
        for j in range(25):
            cosim.Instance(f"i{k}-{j}", Path(fmus["TorqueProfile"]), log).close()

    with ThreadPoolExecutor(8) as pool:
        list(pool.map(cycle, range(8)))
    assert os.getcwd() == cwd
