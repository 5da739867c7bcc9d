"""A C host (tests/c_host/finger_host.c) runs Finger.fmu of both builds: same result as fmpy, clean exits every time;
the native build with no Python in the environment at all, the pythonfmu build with what host-env supplies."""

import os
import shutil
import subprocess
import sysconfig
import zipfile
from pathlib import Path

import numpy as np
import pytest
from c_hosts import compile_host
from conftest import run
from fmpy import read_model_description

from finger_fmu.host_env import host_environment

HERE = Path(__file__).parents[1]  # tests/
RECORD = ["theta_A[1]", "theta_A[3]", "theta_P[1]", "theta_P[2]", "r_P[3,1]", "r_P[3,2]", "W_in"]

pytestmark = pytest.mark.skipif(
    shutil.which("cc") is None or not sysconfig.get_config_var("INSTSONAME"),
    reason="needs a C compiler and a shared libpython",
)


def environment(fmus, preload=True) -> dict:
    """The host's environment: the pythonfmu build's Python (host-env), or for the native build none at all."""
    if fmus["build"] == "native":
        return {k: v for k, v in os.environ.items() if not k.startswith("PYTHON") and k != "LD_PRELOAD"}
    env = dict(os.environ, **host_environment())
    if not preload:
        env["FINGER_FMU_LIBPYTHON"] = env.pop("LD_PRELOAD")
    return env


@pytest.fixture(scope="module")
def host(tmp_path_factory, fmus):
    d = tmp_path_factory.mktemp("c_host")
    exe = compile_host("finger_host.c", d / "finger_host", "-O2")
    unzipped = d / "Finger"
    zipfile.ZipFile(fmus["Finger"]).extractall(unzipped)
    md = read_model_description(str(fmus["Finger"]))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    args = [str(vr[f"tau_A[{i}]"]) for i in (1, 2, 3)] + [str(vr[n]) for n in RECORD]
    return exe, unzipped, md.guid, args


def run_host(host, out, steps, env):
    exe, unzipped, guid, args = host
    return subprocess.run(
        [str(exe), str(unzipped), guid, str(out), str(steps), "0.001", *args],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )


@pytest.mark.slow
def test_c_host_gives_the_fmpy_result(host, fmus, tmp_path):
    res = run_host(host, tmp_path / "c.csv", 2000, environment(fmus))
    assert res.returncode == 0, res.stderr
    c = np.loadtxt(tmp_path / "c.csv", delimiter=",")
    t, direct = run(T=2.0)
    np.testing.assert_allclose(c[:, 0], t, atol=1e-12)
    np.testing.assert_allclose(c[:, 1], direct["theta_A"][:, 0], atol=1e-9)
    np.testing.assert_allclose(c[:, 3], direct["theta_P"][:, 0], atol=1e-9)
    np.testing.assert_allclose(c[:, 5], direct["r_P"][:, 2, 0], atol=1e-11)


@pytest.mark.parametrize("preload", [True, False], ids=["LD_PRELOAD", "dlopen RTLD_GLOBAL"])
@pytest.mark.slow
def test_c_host_exits_cleanly_20_times_in_a_row(host, fmus, tmp_path, preload):
    if fmus["build"] == "native" and not preload:
        pytest.skip("the native build needs no libpython to preload or dlopen")
    env = environment(fmus, preload)
    codes = [run_host(host, tmp_path / f"c{i}.csv", 200, env).returncode for i in range(20)]
    assert codes == [0] * 20


def test_host_env_names_what_exists():
    env = host_environment()
    assert Path(env["LD_PRELOAD"]).is_file() and Path(env["PYTHONHOME"], "lib").is_dir()
    assert any(Path(p, "numpy").is_dir() for p in env["PYTHONPATH"].split(os.pathsep))
