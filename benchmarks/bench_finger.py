"""Speed and memory of Finger.fmu on the paper scenario (issue: 5 s, 1 ms steps, 5000 doStep).

    python benchmarks/bench_finger.py [--fmu build/Finger.fmu] [--repeat 3]

Prints, each in a fresh process: the first instantiation (imports, extraction to
a new folder, instantiate, initialise), the fmpy FMU2Slave loop (torques of
eqs 7-9 set every step, all outputs read every step), the same loop with a
trivial pythonfmu FMU of the same interface (the FMI overhead floor), the model
alone without FMI, and the peak memory of the FMU loop.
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
s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier=md.coSimulation.modelIdentifier,
              instanceName="f")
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
"""

MODEL_LOOP = r"""
import sys, time, json, math
from finger_fmu.finger import FingerPair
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
TRIVIAL_SLAVE = '''
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real
from finger_fmu.finger import OUTPUTS
from finger_fmu.params import element_names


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
'''


def run(code, *args):
    out = subprocess.run([sys.executable, "-c", code, *map(str, args)], capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(ROOT / "build" / "Finger.fmu"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--h", type=float, default=1e-3)
    a = ap.parse_args()
    from pythonfmu.builder import FmuBuilder

    with tempfile.TemporaryDirectory() as tmp:
        script = Path(tmp) / "finger_fmu_bench_trivial.py"
        script.write_text(textwrap.dedent(TRIVIAL_SLAVE))
        trivial = FmuBuilder.build_FMU(script, dest=tmp)
        first = [run(FIRST_INSTANTIATION, a.fmu)["first_instantiation_s"] for _ in range(a.repeat)]
        fmu = [run(FMU_LOOP, a.fmu, a.steps, a.h) for _ in range(a.repeat)]
        floor = [run(FMU_LOOP, trivial, a.steps, a.h)["wall_s"] for _ in range(a.repeat)]
        model = [run(MODEL_LOOP, a.steps, a.h) for _ in range(a.repeat)]
    wall = min(r["wall_s"] for r in fmu)
    sim = a.steps * a.h
    print(f"paper scenario: {a.steps} steps of {a.h} s ({sim:g} s simulated), {fmu[0]['n_outputs']} outputs read per step")
    print(f"first instantiation (fresh process, new folder): {min(first):.3f} s (max {max(first):.3f} s)")
    print(f"Finger.fmu through fmpy FMU2Slave:  {wall:.3f} s wall, real-time factor {sim / wall:.1f}x")
    print(f"overhead floor (trivial pythonfmu): {min(floor):.3f} s  -> Finger.fmu is {wall / min(floor):.2f}x the floor")
    print(f"model alone (FingerPair, no FMI):   {min(r['wall_s'] for r in model):.3f} s  {model[0]['stats']}")
    print(f"peak memory of the FMU loop process: {max(r['peak_rss_MB'] for r in fmu):.0f} MB")


if __name__ == "__main__":
    main()
