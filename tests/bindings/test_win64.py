"""binaries/win64 of the native FMUs under Debian's wine, in a C host cross-compiled with mingw-w64 (issue 9
item 3): the paper scenario gives the model's result.

The host is tests/c_host/win_host.c, built from the same source with x86_64-w64-mingw32-gcc (LoadLibrary on
binaries/win64/<id>.dll, run under wine) and with cc (dlopen on binaries/linux64/<id>.so, the reference).
One wine prefix per session, initialized once, with a wineserver kept between the runs: after the ~10 s of
wineboot each run of the host costs well under a second.

What agreement to expect.  The DLL's math (sin, cos, sqrt, ... statically linked from mingw-w64's libm, the
DLL imports only KERNEL32 and msvcrt) differs from glibc's in the last bits:
- fed the same torque bits as the model (the paper's eqs 7-9 from numpy), Finger.dll gives the joint angles
  of the Linux build to 3e-13 rad over the first second and 1.6e-11 rad over 5 s (measured; asserted: 1e-9
  rad, 60x the measurement, still 30x below what a changed step-size decision of the integrator makes);
- driven by TorqueProfile.dll, whose sine differs from glibc's by at most an ulp in some steps, the result
  moves by 1e-9 rad from the same host on linux64 and by 1.3e-8 rad from the model (the linux64 host itself
  is 1.4e-8 rad from the model: TorqueProfile computes sin(2 pi f t + phase), not numpy's sin(pi t)).  That
  is the model's own sensitivity to the last bit of its input: one ulp more torque moves the Linux model by
  3.4e-8 rad over 5 s (the adaptive SDIRK4 with atol 1e-8 takes other steps), checked here too.
  Asserted: 1e-7 rad.
"""

import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from conftest import MODEL_NAMES, paper_torques, run
from fmpy import read_model_description

HERE = Path(__file__).parents[1]  # tests/
MINGW = shutil.which("x86_64-w64-mingw32-gcc")
OBJDUMP = shutil.which("x86_64-w64-mingw32-objdump")
WINE = next(
    (w for w in (shutil.which("wine"), shutil.which("wine64"), "/usr/lib/wine/wine64") if w and Path(w).is_file()), None
)
WINESERVER = next(
    (w for w in (shutil.which("wineserver"), "/usr/lib/wine/wineserver64") if w and Path(w).is_file()), None
)
CC = shutil.which("cc")
T, H = 5.0, 1e-3
STEPS = int(round(T / H))
ANGLES = [f"theta_{s}[{i}]" for s in "AP" for i in (1, 2, 3)]
RECORD = ANGLES + ["r_P[3,1]", "r_P[3,2]", "W_in"]
SAME_BITS_TOL = 1e-9  # rad: Finger.dll fed the model's torque bits (measured 1.6e-11 over 5 s)
ULP_TOL = 1e-7  # rad: inputs that differ in the last bit (measured 1e-9 / 1.3e-8; one ulp: 3.4e-8)

pytestmark = [
    pytest.mark.slow,  # wine: a prefix booted per session
    pytest.mark.skipif(
        MINGW is None, reason="mingw-w64 is not installed (Debian: apt-get install gcc-mingw-w64-x86-64)"
    ),
    pytest.mark.skipif(
        WINE is None or WINESERVER is None, reason="wine is not installed (Debian: apt-get install wine wine64)"
    ),
    pytest.mark.skipif(CC is None, reason="needs a C compiler (cc) for the linux64 reference host"),
]


def windows_path(p) -> str:
    """The path under wine's drive Z: (the Unix root)."""
    return "Z:" + str(Path(p).resolve()).replace("/", "\\")


def run_logged(cmd, env, log, timeout):
    """Run with stdout and stderr to a file: the processes wine starts inherit them and outlive the command,
    so pipes would not close."""
    with open(log, "w") as f:
        return subprocess.run(
            cmd, env=env, stdin=subprocess.DEVNULL, stdout=f, stderr=subprocess.STDOUT, timeout=timeout
        )


@pytest.fixture(scope="module")
def wine_env(tmp_path_factory):
    """A fresh wine prefix for this session, its wineserver kept running between the runs of the host;
    no PYTHON* variables and no LD_PRELOAD."""
    prefix = tmp_path_factory.mktemp("wineprefix")
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "WINE")) and k != "LD_PRELOAD"}
    env.update(WINEPREFIX=str(prefix), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=", WINEARCH="win64")
    log = prefix.parent / f"{prefix.name}.log"
    boot = run_logged([WINE, "wineboot", "--init"], env, log, timeout=600)
    assert boot.returncode == 0, f"wineboot failed in {prefix}: {log.read_text()[-2000:]}"
    subprocess.run([WINESERVER, "--wait"], env=env, timeout=300)  # wineboot's server and services are gone
    # a server for the runs of the host, kept 60 s after its last client (so gone even without the teardown)
    subprocess.run(
        [WINESERVER, "--persistent=60"],
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        timeout=60,
    )
    try:
        yield env
    finally:
        subprocess.run([WINESERVER, "--kill"], env=env, timeout=60)  # this prefix's server only
        shutil.rmtree(prefix, ignore_errors=True)  # ~700 MB


@pytest.fixture(scope="module")
def hosts(tmp_path_factory):
    """win_host.c for win64 (mingw) and for linux64 (cc), the same source."""
    d = tmp_path_factory.mktemp("win_host")
    headers = Path(fmpy.__file__).parent / "c-code"
    src = str(HERE / "c_host" / "win_host.c")
    warn = ["-O2", "-std=c99", "-Wall", "-Wextra", "-Werror", f"-I{headers}"]
    exe, ref = d / "win_host.exe", d / "win_host"
    subprocess.run([MINGW, *warn, "-D__USE_MINGW_ANSI_STDIO=1", "-static-libgcc", "-o", str(exe), src], check=True)
    subprocess.run([CC, *warn, "-D_DEFAULT_SOURCE", "-o", str(ref), src, "-ldl"], check=True)
    return {"win64": exe, "linux64": ref}


@pytest.fixture(scope="module")
def unzipped(native_fmus, tmp_path_factory):
    """{name: (unzipped dir, GUID, {variable: value reference})} of every native FMU."""
    d = tmp_path_factory.mktemp("native_unzipped")
    out = {}
    for name in MODEL_NAMES:
        with zipfile.ZipFile(native_fmus[name]) as z:
            if f"binaries/win64/{name}.dll" not in z.namelist():
                pytest.skip(f"the native {name}.fmu has no binaries/win64 (mingw-w64 missing when it was built)")
            z.extractall(d / name)
        md = read_model_description(str(native_fmus[name]))
        out[name] = (d / name, md.guid, {v.name: v.valueReference for v in md.modelVariables})
    return out


@pytest.fixture(scope="module")
def model():
    """The paper scenario on the model (the compiled core through Python, linux64): times, joint angles."""
    t, out = run(T=T, H=H)
    return t, out


def host_env(env):
    """env, or this process's without PYTHON* variables and LD_PRELOAD."""
    return (
        env
        if env is not None
        else {k: v for k, v in os.environ.items() if not k.startswith("PYTHON") and k != "LD_PRELOAD"}
    )


def run_host(platform, hosts, unzipped, out_csv, env=None, torques_csv=None):
    """The paper scenario in the host: torques from torques_csv, else from TorqueProfile; returns
    (times, torques fed to the finger, {recorded output: values})."""
    win = platform == "win64"
    path = windows_path if win else str
    fdir, guid, vr = unzipped["Finger"]
    if torques_csv is not None:
        source = ["-tau", path(torques_csv)]
    else:
        tdir, tguid, tvr = unzipped["TorqueProfile"]
        source = ["-tp", path(tdir), tguid] + [str(tvr[f"tau[{i}]"]) for i in (1, 2, 3)]
    args = [
        *source,
        path(fdir),
        guid,
        path(out_csv),
        str(STEPS),
        repr(H),
        *(str(vr[f"tau_A[{i}]"]) for i in (1, 2, 3)),
        *(str(vr[n]) for n in RECORD),
    ]
    cmd = [WINE, str(hosts["win64"]), *args] if win else [str(hosts["linux64"]), *args]
    log = Path(out_csv).with_suffix(".log")
    res = run_logged(cmd, host_env(env), log, timeout=300)
    assert res.returncode == 0, f"{platform} host exited {res.returncode}: {log.read_text()[-2000:]}"
    rows = np.loadtxt(out_csv, delimiter=",")
    return rows[:, 0], rows[:, 1:4], {n: rows[:, 4 + i] for i, n in enumerate(RECORD)}


@pytest.fixture(scope="module")
def paper_csv(model, tmp_path_factory):
    """The model's torques at every communication point, %.17g (read back bit for bit)."""
    path = tmp_path_factory.mktemp("torques") / "paper_torques.csv"
    np.savetxt(path, paper_torques(model[0]), fmt="%.17g", delimiter=",")
    return path


def deviation(result, reference, names=ANGLES):
    return max(np.abs(result[n] - reference[n]).max() for n in names)


def angles(out):
    return {f"theta_{s}[{i}]": out[f"theta_{s}"][:, i - 1] for s in "AP" for i in (1, 2, 3)}


def test_win64_binaries_import_only_system_dlls(unzipped):
    # what a Windows machine without mingw has: no libgcc_s_seh-1.dll, no libwinpthread-1.dll
    if OBJDUMP is None:
        pytest.skip("x86_64-w64-mingw32-objdump is not installed (Debian: binutils-mingw-w64-x86-64)")
    for name, (d, _guid, _vr) in unzipped.items():
        dump = subprocess.run(
            [OBJDUMP, "-p", str(d / "binaries" / "win64" / f"{name}.dll")], capture_output=True, text=True, check=True
        ).stdout
        dlls = {line.split(":", 1)[1].strip().lower() for line in dump.splitlines() if "DLL Name:" in line}
        assert dlls <= {"kernel32.dll", "msvcrt.dll"}, f"{name}.dll imports {sorted(dlls)}"
        assert "fmi2DoStep" in dump and "fmi2Instantiate" in dump


def test_the_linux64_host_is_the_model_bit_for_bit(hosts, unzipped, model, paper_csv, tmp_path):
    # the reference: the same host source on binaries/linux64, so that what differs under wine is the platform
    t, tau, out = run_host("linux64", hosts, unzipped, tmp_path / "linux64.csv", torques_csv=paper_csv)
    np.testing.assert_array_equal(t, model[0])
    np.testing.assert_array_equal(tau, paper_torques(model[0]))
    for n, v in angles(model[1]).items():
        np.testing.assert_array_equal(out[n], v, err_msg=n)


def test_finger_dll_under_wine_gives_the_model_result(hosts, unzipped, model, paper_csv, wine_env, tmp_path):
    t, tau, out = run_host("win64", hosts, unzipped, tmp_path / "win64.csv", wine_env, torques_csv=paper_csv)
    np.testing.assert_array_equal(t, model[0])  # the host's strtod, k*h and printf are exact
    np.testing.assert_array_equal(tau, paper_torques(model[0]))  # the same torque bits as the model
    ref = angles(model[1])
    dev = deviation(out, ref)
    print(
        f"\nFinger.dll under wine vs the model, {T:g} s at {H:g} s: joint angles {dev:.2e} rad "
        f"(first second {deviation({n: v[:1001] for n, v in out.items()}, {n: v[:1001] for n, v in ref.items()}):.1e})"
    )
    assert dev < SAME_BITS_TOL
    direct = model[1]
    np.testing.assert_allclose(out["r_P[3,1]"], direct["r_P"][:, 2, 0], atol=1e-11, rtol=0)
    np.testing.assert_allclose(out["r_P[3,2]"], direct["r_P"][:, 2, 1], atol=1e-11, rtol=0)
    np.testing.assert_allclose(out["W_in"], direct["W_in"], atol=1e-14, rtol=0)
    assert abs(out["theta_P[1]"][-1] - out["theta_P[1]"][0]) > 1e-3  # the finger moved


def test_torque_profile_dll_drives_finger_dll_under_wine(hosts, unzipped, model, wine_env, tmp_path):
    t, tau, out = run_host("win64", hosts, unzipped, tmp_path / "win64_tp.csv", wine_env)
    t_l, tau_l, out_l = run_host("linux64", hosts, unzipped, tmp_path / "linux64_tp.csv")
    np.testing.assert_array_equal(t, t_l)
    # TorqueProfile.dll's sine against TorqueProfile.so's and numpy's: an ulp or so (1e-18 N.m is 5 ulp of 1 mN.m)
    np.testing.assert_allclose(tau, tau_l, atol=1e-18, rtol=0)
    np.testing.assert_allclose(tau, paper_torques(t), atol=1e-17, rtol=0)
    dev_linux, dev_model = deviation(out, out_l), deviation(out, angles(model[1]))
    print(
        f"\nTorqueProfile.dll -> Finger.dll under wine: joint angles {dev_linux:.2e} rad from the linux64 "
        f"FMUs in the same host, {dev_model:.2e} rad from the model"
    )
    assert dev_linux < ULP_TOL and dev_model < ULP_TOL


def test_one_ulp_of_torque_moves_the_model_by_less_than_the_tolerance(model):
    # the justification of ULP_TOL, on Linux: the model's response to the last bit of its input
    t, out = run(T=T, H=H, torques=lambda s: np.nextafter(paper_torques(s), np.inf))
    dev = deviation(angles(out), angles(model[1]))
    print(f"\none ulp more torque: joint angles move by {dev:.2e} rad over {T:g} s")
    assert 0 < dev < ULP_TOL / 2


OBJECT_OUT = [
    "r_O[1]",
    "r_O[2]",
    "r_O[3]",
    "v_O[1]",
    "v_O[2]",
    "v_O[3]",
    "E_kin_O",
    "E_mount_O",
    "E_diss_O",
    "W_F_O",
    "W_g_O",
]


def object_in_host(platform, hosts, unzipped, forces_csv, out_csv, env, steps, h):
    """Object driven by the forces of forces_csv (held over each step) in the host: rows of time, F_O, OBJECT_OUT."""
    path = windows_path if platform == "win64" else str
    d, guid, vr = unzipped["Object"]
    args = [
        "-id",
        "Object",
        "-tau",
        path(forces_csv),
        path(d),
        guid,
        path(out_csv),
        str(steps),
        repr(h),
        *(str(vr[f"F_O[{k}]"]) for k in (1, 2, 3)),
        *(str(vr[n]) for n in OBJECT_OUT),
    ]
    cmd = [WINE, str(hosts["win64"]), *args] if platform == "win64" else [str(hosts["linux64"]), *args]
    log = Path(out_csv).with_suffix(".log")
    res = run_logged(cmd, host_env(env), log, timeout=300)
    assert res.returncode == 0, f"{platform} host exited {res.returncode}: {log.read_text()[-2000:]}"
    return np.loadtxt(out_csv, delimiter=",")


def test_object_dll_under_wine_gives_the_linux64_bits(hosts, unzipped, wine_env, tmp_path):
    """Object's exact steps use arithmetic and sqrt only (correctly rounded on both platforms): Object.dll gives
    the linux64 binary's outputs and the compiled model's (the pythonfmu build's library) bit for bit."""
    from finger_fmu.models.model import LOGGER
    from finger_fmu.models.object.binding import LIB

    steps, h = 2000, 1e-3
    forces = np.random.default_rng(11).normal(0.0, 2.0, (steps + 1, 3))
    forces_csv = tmp_path / "forces.csv"
    np.savetxt(forces_csv, forces, fmt="%.17g", delimiter=",")
    win = object_in_host("win64", hosts, unzipped, forces_csv, tmp_path / "win64.csv", wine_env, steps, h)
    linux = object_in_host("linux64", hosts, unzipped, forces_csv, tmp_path / "linux64.csv", None, steps, h)
    np.testing.assert_array_equal(win, linux)
    np.testing.assert_array_equal(win[:, 1:4], forces)
    m = LIB.ob_new(b"model", LOGGER(), None)
    assert LIB.ob_exit_init(m) == 0
    model = []
    for k in range(steps + 1):
        for i in range(3):
            LIB.ob_set_input(m, i, forces[k, i])
        model.append([LIB.ob_output(m, j) for j in range(len(OBJECT_OUT))])
        if k < steps:
            assert LIB.ob_do_step(m, k * h, h) == 0
    LIB.ob_free(m)
    np.testing.assert_array_equal(win[:, 4:], np.array(model))
    assert np.ptp(win[:, 4]) > 1e-4  # the object moved
