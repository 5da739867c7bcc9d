"""Speed and memory of Finger.fmu, both builds, on the paper scenario (5 s, 1 ms steps, 5000 doStep).

    python benchmarks/bench_finger.py [--fmus build] [--repeat 3]

Prints, for the pythonfmu build (FMUS/Finger.fmu) and the native build (FMUS/native/Finger.fmu), each in a
fresh process: the first instantiation (imports, extraction to a new folder, instantiate, initialise), the
fmpy FMU2Slave loop (torques of eqs 7-9 set every step, all outputs read every step) and its peak memory,
the whole paper scenario in the C host of tests/c_host (process start to exit, 7 outputs recorded per
step, the pythonfmu build with the environment of `finger-fmu host-env`, the native one with none), and the co-simulation of the two FMUs of
the build with finger_fmu.cosim (per communication step, all inputs and outputs recorded).  Then the same
fmpy loop with a trivial pythonfmu FMU of the same interface (the floor of pythonfmu's FMI overhead) and
the model alone without FMI.
"""

import argparse
import json
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

FIRST_INSTANTIATION = r"""
import sys, time, tempfile, json
t0 = time.perf_counter()
from fmpy import read_model_description, extract
from fmpy.fmi2 import FMU2Slave
fmu = sys.argv[1]
md = read_model_description(fmu)
d = extract(fmu, tempfile.mkdtemp(prefix="fmu_fresh_"))
s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="f")
s.instantiate()
s.setupExperiment(startTime=0.0)
s.enterInitializationMode()
s.exitInitializationMode()
print(json.dumps({"first_instantiation_s": time.perf_counter() - t0}))
s.terminate(); s.freeInstance()
import shutil; shutil.rmtree(d, ignore_errors=True)
"""

FMU_LOOP = r"""
import sys, time, json, resource, math
from fmpy import read_model_description, extract
from fmpy.fmi2 import FMU2Slave
fmu, n, h = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
md = read_model_description(fmu)
vr = {v.name: v.valueReference for v in md.modelVariables}
tau = [vr[f"tau_A[{i}]"] for i in (1, 2, 3)]
outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
d = extract(fmu)
s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="f")
s.instantiate(); s.setupExperiment(startTime=0.0); s.enterInitializationMode(); s.exitInitializationMode()
amp = (0.001, 0.00025, 0.00005)
t0 = time.perf_counter()
for k in range(n):
    t = k * h
    st = math.sin(math.pi * t)
    s.setReal(tau, [a * st for a in amp])
    s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    y = s.getReal(outs)
wall = time.perf_counter() - t0
print(json.dumps({"wall_s": wall, "peak_rss_MB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                  "n_outputs": len(outs)}))
s.terminate(); s.freeInstance()
import shutil; shutil.rmtree(d, ignore_errors=True)
"""

MODEL_LOOP = r"""
import sys, time, json, math
from finger_fmu.models.finger.pair import FingerPair
n, h = int(sys.argv[1]), float(sys.argv[2])
f = FingerPair()
amp = (0.001, 0.00025, 0.00005)
t0 = time.perf_counter()
for k in range(n):
    st = math.sin(math.pi * k * h)
    f.u[0], f.u[1], f.u[2] = amp[0] * st, amp[1] * st, amp[2] * st
    f.advance(h)
print(json.dumps({"wall_s": time.perf_counter() - t0, "stats": f.stats()}))
"""

# The floor: pythonfmu with the same variables, nothing computed.
TRIVIAL_SLAVE = """
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real
from finger_fmu.models.finger.tables import OUTPUTS
from finger_fmu.models.variables import element_names


class Trivial(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = [0.0] * 6
        for k, name in enumerate([f"tau_A[{i}]" for i in (1, 2, 3)] + [f"F_tip[{i}]" for i in (1, 2, 3)]):
            self.register_variable(Real(name, causality=Fmi2Causality.input, variability=Fmi2Variability.continuous,
                                        getter=lambda k=k: self.u[k], setter=lambda v, k=k: self.u.__setitem__(k, v)))
        first = len(self.vars)
        for block in OUTPUTS:
            for name in element_names(block):
                self.register_variable(Real(name, causality=Fmi2Causality.output, getter=lambda: 0.0))
        self.values = [0.0] * len(self.vars)

    def get_real(self, vrs):
        v = self.values
        return [v[i] for i in vrs]

    def do_step(self, current_time, step_size):
        return True
"""


COSIM = r"""
import sys, time, json
from finger_fmu import cosim
fmus = {"TorqueProfile": sys.argv[1], "Finger": sys.argv[2]}
n, h = int(sys.argv[3]), float(sys.argv[4])
with cosim.Session(fmus) as s:
    s.run(stop_time=10 * h, step_size=h)  # instantiated, warm
    t0 = time.perf_counter()
    s.run(stop_time=n * h, step_size=h)
    print(json.dumps({"per_step_s": (time.perf_counter() - t0) / n}))
"""


def run(code, *args):
    out = subprocess.run([sys.executable, "-c", code, *map(str, args)], capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


# what the C host records at every communication point (as tests/bindings/test_c_host.py): a host's CSV of all 154
# outputs would time fprintf, not the FMU
C_HOST_RECORD = ["theta_A[1]", "theta_A[3]", "theta_P[1]", "theta_P[2]", "r_P[3,1]", "r_P[3,2]", "W_in"]


def c_host_seconds(fmu: Path, steps: int, h: float, tmp: Path, repeat: int) -> float:
    """Best wall time of the whole paper scenario in tests/c_host/finger_host.c (start to exit), s."""
    import os
    import time
    import zipfile

    from fmpy import read_model_description

    from finger_fmu.host_env import host_environment

    sys.path.insert(0, str(ROOT / "tests"))
    from c_hosts import compile_host  # the tests' build of their C hosts

    exe = tmp / "finger_host"
    if not exe.exists():
        compile_host("finger_host.c", exe, "-O2")
    md = read_model_description(str(fmu))
    unzipped = tmp / f"unzipped_{md.guid.strip('{}')}"
    zipfile.ZipFile(fmu).extractall(unzipped)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outs = [str(vr[n]) for n in C_HOST_RECORD]
    native = md.coSimulation.needsExecutionTool is False
    env = (
        {k: v for k, v in os.environ.items() if not k.startswith("PYTHON") and k != "LD_PRELOAD"}
        if native
        else dict(os.environ, **host_environment())
    )
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run(
            [
                str(exe),
                str(unzipped),
                md.guid,
                str(tmp / "c.csv"),
                str(steps),
                str(h),
                *[str(vr[f"tau_A[{i}]"]) for i in (1, 2, 3)],
                *outs,
            ],
            env=env,
            check=True,
            capture_output=True,
        )
        best = min(best, time.perf_counter() - t0)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmus", type=Path, default=ROOT / "build", help="folder of the builds (default: build)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--h", type=float, default=1e-3)
    a = ap.parse_args()
    from pythonfmu.builder import FmuBuilder

    builds = {"pythonfmu": a.fmus, "native": a.fmus / "native"}
    sim = a.steps * a.h
    figures = {}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for build, folder in builds.items():
            finger = folder / "Finger.fmu"
            first = [run(FIRST_INSTANTIATION, finger)["first_instantiation_s"] for _ in range(a.repeat)]
            fmu = [run(FMU_LOOP, finger, a.steps, a.h) for _ in range(a.repeat)]
            figures[build] = {
                "first": min(first),
                "loop": min(r["wall_s"] for r in fmu),
                "rss": max(r["peak_rss_MB"] for r in fmu),
                "n_outputs": fmu[0]["n_outputs"],
                "c_host": c_host_seconds(finger, a.steps, a.h, tmp, a.repeat),
                "cosim": min(
                    run(COSIM, folder / "TorqueProfile.fmu", finger, a.steps, a.h)["per_step_s"]
                    for _ in range(a.repeat)
                ),
            }
        script = tmp / "finger_fmu_bench_trivial.py"
        script.write_text(textwrap.dedent(TRIVIAL_SLAVE))
        trivial = FmuBuilder.build_FMU(script, dest=tmp)
        floor = [run(FMU_LOOP, trivial, a.steps, a.h)["wall_s"] for _ in range(a.repeat)]
        model = [run(MODEL_LOOP, a.steps, a.h) for _ in range(a.repeat)]
    py, nat = figures["pythonfmu"], figures["native"]
    print(
        f"paper scenario: {a.steps} steps of {a.h} s ({sim:g} s simulated), {py['n_outputs']} outputs read per step; "
        f"best of {a.repeat}, each in a fresh process"
    )
    print(f"{'':44} {'pythonfmu':>10} {'native':>10} {'native/pythonfmu':>17}")
    for key, label, unit, scale in (
        ("first", "first instantiation (fresh process, new folder)", "s", 1),
        ("loop", "fmpy FMU2Slave loop", "s", 1),
        ("loop", "  per step", "us", 1e6 / a.steps),
        ("c_host", "C host, whole scenario (start to exit)", "s", 1),
        ("cosim", "co-simulation with TorqueProfile, per step", "us", 1e6),
        ("rss", "peak memory of the fmpy loop process", "MB", 1),
    ):
        print(
            f"{label + ' (' + unit + ')':44} {py[key] * scale:10.3f} {nat[key] * scale:10.3f} "
            f"{nat[key] / py[key]:17.2f}"
        )
    print(f"real-time factor of the fmpy loop: pythonfmu {sim / py['loop']:.1f}x, native {sim / nat['loop']:.1f}x")
    print(
        f"overhead floor (trivial pythonfmu FMU, same loop): {min(floor):.3f} s -> pythonfmu Finger.fmu is "
        f"{py['loop'] / min(floor):.2f}x the floor"
    )
    print(f"model alone (FingerPair, no FMI): {min(r['wall_s'] for r in model):.3f} s  {model[0]['stats']}")


if __name__ == "__main__":
    main()
