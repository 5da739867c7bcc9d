"""The C hosts of tests/c_host/ compiled for linux64: cc, fmpy's FMI 2.0 headers, warnings as errors."""

from __future__ import annotations

import subprocess
from pathlib import Path

import fmpy

HOSTS = Path(__file__).parent / "c_host"
FMI_HEADERS = Path(fmpy.__file__).parent / "c-code"
STRICT = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-D_DEFAULT_SOURCE", f"-I{FMI_HEADERS}")


def compile_host(source: str, exe: Path, *flags: str, cc: str = "cc") -> Path:
    """tests/c_host/<source> compiled into exe with flags (optimisation, -g, ...); returns exe."""
    subprocess.run([cc, *flags, *STRICT, "-o", str(exe), str(HOSTS / source), "-ldl", "-lm"], check=True)
    return exe


def threads_host_run(exe: Path, fmus: dict, threads: int, steps: int, h: float, params, values, outs, env=None):
    """tests/c_host/threads_host.c (compiled into exe with -pthread): one case per value in values, set on the
    Finger parameters params, on `threads` threads, the FMUs {"Finger": dir, "TorqueProfile": dir} unzipped (env:
    the pythonfmu build's host-env); returns ([the outputs outs at the end, per case], wall time of all cases in s)."""
    md = {name: fmpy.read_model_description(str(d)) for name, d in fmus.items()}
    vr = {name: {v.name: v.valueReference for v in m.modelVariables} for name, m in md.items()}
    # the torques' derivatives passed where both ends support them, as finger_fmu.cosim does
    derivatives = (
        md["Finger"].coSimulation.canInterpolateInputs and md["TorqueProfile"].coSimulation.maxOutputDerivativeOrder
    )
    args = [str(threads), str(steps), repr(h), "1" if derivatives else "0"]
    for name in ("Finger", "TorqueProfile"):
        args += [str(fmus[name]), md[name].guid]
    args += [str(vr["TorqueProfile"][f"tau[{i}]"]) for i in (1, 2, 3)]
    args += [str(vr["Finger"][f"tau_A[{i}]"]) for i in (1, 2, 3)]
    for names in (params, outs):
        args += [str(len(names))] + [str(vr["Finger"][n]) for n in names]
    res = subprocess.run([str(exe), *args, *map(repr, values)], capture_output=True, text=True, env=env, check=True)
    lines = res.stdout.splitlines()
    return [[float.fromhex(x) for x in line.split()[1:]] for line in lines[:-1]], float(lines[-1].split()[1])
