"""Long runs through fmpy: memory and time per step must stay flat, the energy balance and the state must hold.

    python benchmarks/soak.py [--fmu build/Finger.fmu] [--steps 100000] [--runs 200]
                              [--fmus build/native] [--grasp-steps 1000000] [--grasp-only] [--json]

1. One instance, --steps communication steps of 1 ms (torques of eqs 7-9 set and all outputs
   read every step): resident memory and time per step in blocks of 10 000 steps.
2. One instance, the paper scenario (5 s) --runs times, fmi2Reset in between.
3. The long hold: --grasp-steps steps of 1 ms of the grasp scenario (scenarios.GRASP, FingerGrasp.ssp: the
   torques ramp in 1 s and are held, the Finger closes on the spring-mounted cylinder of Object.fmu and holds
   it) with the FMUs of --fmus, coupled as cosim.Session couples them. Every 10 000 steps: resident memory,
   the Finger's energy balance W_in - (E_kin - E_kin(0)) - (E_stored - E_stored(0)) - E_diss, and the state of
   the three instances serialized and restored into a second set of instances, which steps 100 steps beside
   the first: every output of both sets must be the same bit for bit. Once at rest (50 s) the balance may change
   by no more than the rounding of the sum of the steps' work. --json prints its figures as JSON.
Prints the memory growth after warm-up (target < 5 MB) and the time-per-step ratio last/first.
"""

import argparse
import json
import math
import os
import sys
import time
from array import array
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2True

from finger_fmu import cosim
from finger_fmu.scenarios import GRASP

ROOT = Path(__file__).resolve().parents[1]
AMP = (0.001, 0.00025, 0.00005)
BLOCK = 10_000  # steps between two samples of memory and time, and between two checks of the state
CHECK = 100  # steps that a restored state is stepped beside the run it was saved from
SETTLED = 5  # blocks (50 s) after which the grasp is at rest: the closing, the object's swing have died out
ENERGY = ("W_in", "E_kin", "E_stored", "E_diss")


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def start(slave):
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()


def steps(slave, tau, outs, k0, n, h=1e-3):
    for k in range(k0, k0 + n):
        s = math.sin(math.pi * k * h)
        slave.setReal(tau, [a * s for a in AMP])
        slave.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        slave.getReal(outs)


class Coupled:
    """The instances of a cosim.Session of the grasp scenario, initialised with its parameters, whose steps transfer
    the connections (derivatives where both ends have them) and step every FMU, as Session.run does, recording
    nothing."""

    def __init__(self, session: cosim.Session):
        self.instances = session.instances
        for name, instance in self.instances.items():
            instance.initialize(0.0, GRASP.parameters.get(name))
        self.calls = [c for pair in cosim._transfers(self.instances, GRASP.connections, True) for c in pair]
        self.steppers = [(i.dll.fmi2DoStep, i.slave.component) for i in self.instances.values()]
        self.outputs = {n: [i.vr(v) for v in i.outputs()] for n, i in self.instances.items()}

    def step(self, k0: int, n: int, h: float = 1e-3) -> None:
        for k in range(k0, k0 + n):
            for _, function, args in self.calls:
                status = function(*args)
                if status > 1:  # fmi2Discard or worse
                    raise FMICallException(function.__name__, status)
            for do_step, component in self.steppers:
                status = do_step(component, k * h, h, fmi2True)
                if status > 1:
                    raise FMICallException("fmi2DoStep", status)

    def values(self) -> bytes:
        """Every output of every instance, as bytes."""
        return b"".join(array("d", i.slave.getReal(self.outputs[n])).tobytes() for n, i in self.instances.items())

    def energy(self) -> float:
        """W_in - E_kin - E_stored - E_diss of the Finger, J."""
        finger = self.instances["Finger"]
        w, kin, stored, diss = finger.slave.getReal([finger.vr(n) for n in ENERGY])
        return w - kin - stored - diss

    def save(self) -> list:
        """The serialized state of every instance."""
        states = []
        for i in self.instances.values():
            state = i.slave.getFMUstate()
            states.append(i.slave.serializeFMUstate(state))
            i.slave.freeFMUstate(state)
        return states

    def restore(self, states: list) -> None:
        for i, blob in zip(self.instances.values(), states):
            state = i.slave.deSerializeFMUstate(blob)
            i.slave.setFMUstate(state)
            i.slave.freeFMUstate(state)


def grasp_hold(fmus_dir: Path, n_steps: int, report=print) -> dict:
    """Part 3: n_steps (a multiple of BLOCK, at least SETTLED blocks) of the grasp scenario, checked every BLOCK
    steps; its figures."""
    fmus = {name: fmus_dir / f"{name}.fmu" for name in GRASP.components}
    with cosim.Session(fmus, GRASP.connections) as one, cosim.Session(fmus, GRASP.connections) as two:
        run, beside = Coupled(one), Coupled(two)
        balance0 = run.energy()  # -E_kin(0) - E_stored(0): W_in and E_diss start at 0
        rss, per_step, balance, same = [], [], [], []
        report(f"   {'steps':>8} {'us/step':>8} {'RSS MB':>8} {'balance J':>16} {'restored':>8}")
        for k0 in range(0, n_steps, BLOCK):
            beside.restore(run.save())
            beside.step(k0, CHECK)
            t0 = time.perf_counter()
            run.step(k0, CHECK)
            t1 = time.perf_counter()
            same.append(run.values() == beside.values())
            t2 = time.perf_counter()
            run.step(k0 + CHECK, BLOCK - CHECK)
            per_step.append((time.perf_counter() - t2 + t1 - t0) / BLOCK * 1e6)
            rss.append(rss_mb())
            balance.append(run.energy() - balance0)
            report(f"   {k0 + BLOCK:8d} {per_step[-1]:8.1f} {rss[-1]:8.1f} {balance[-1]:16.9e} {same[-1]!s:>8}")
        w_in = run.instances["Finger"].slave.getReal([run.instances["Finger"].vr("W_in")])[0]
    return {
        "steps": n_steps,
        "us_per_step": [per_step[0], per_step[-1]],
        "rss_mb": [rss[0], rss[-1]],
        "rss_growth_mb": max(rss) - rss[0],
        "W_in": w_in,
        "balance": [balance[0], balance[SETTLED - 1], balance[-1]],  # J, after 10 s, once settled, at the end
        "drift": max(abs(b - balance[SETTLED - 1]) for b in balance[SETTLED - 1 :]),  # J, the largest change since
        # the rounding of a sum of that many steps' work: steps x machine epsilon x W_in
        "rounding": n_steps * sys.float_info.epsilon * w_in,
        "restored": [sum(same), len(same)],  # blocks whose restored state went on bit for bit, of all
    }


def one_instance(a) -> None:
    """Parts 1 and 2."""
    md = read_model_description(str(a.fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    tau = [vr[f"tau_A[{i}]"] for i in (1, 2, 3)]
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(a.fmu)), modelIdentifier="Finger", instanceName="soak")
    slave.instantiate()
    start(slave)

    block = BLOCK
    print(f"1. {a.steps} steps of 1 ms on one instance ({len(outs)} outputs read per step)")
    print(f"   {'steps':>8} {'us/step':>8} {'RSS MB':>8}")
    per_step, rss = [], []
    for k0 in range(0, a.steps, block):
        t0 = time.perf_counter()
        steps(slave, tau, outs, k0, block)
        per_step.append((time.perf_counter() - t0) / block * 1e6)
        rss.append(rss_mb())
        print(f"   {k0 + block:8d} {per_step[-1]:8.1f} {rss[-1]:8.1f}")
    print(
        f"   growth after warm-up (block 1 -> last): {rss[-1] - rss[0]:+.2f} MB; "
        f"time per step last/first block: {per_step[-1] / per_step[0]:.2f}"
    )

    print(f"2. the paper scenario {a.runs} times on one instance, fmi2Reset in between")
    run_s, rss = [], []
    for _ in range(a.runs):
        slave.reset()
        start(slave)
        t0 = time.perf_counter()
        steps(slave, tau, outs, 0, 5000)
        run_s.append(time.perf_counter() - t0)
        rss.append(rss_mb())
    first, last = sum(run_s[:10]) / 10, sum(run_s[-10:]) / 10
    print(
        f"   run 1: {run_s[0]:.3f} s, mean of runs 1-10: {first:.3f} s, of the last 10: {last:.3f} s "
        f"(ratio {last / first:.2f})"
    )
    print(
        f"   RSS after run 10: {rss[9]:.1f} MB, after run {a.runs}: {rss[-1]:.1f} MB "
        f"(growth {rss[-1] - rss[9]:+.2f} MB)"
    )
    slave.terminate()
    slave.freeInstance()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", type=Path, default=ROOT / "build" / "Finger.fmu", help="the Finger of parts 1 and 2")
    ap.add_argument("--steps", type=int, default=100_000)
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--fmus", type=Path, default=ROOT / "build" / "native", help="the FMUs of part 3")
    ap.add_argument("--grasp-steps", type=int, default=1_000_000, help="a multiple of 10 000")
    ap.add_argument("--grasp-only", action="store_true", help="part 3 only")
    ap.add_argument("--json", action="store_true", help="print part 3's figures as JSON, nothing else")
    a = ap.parse_args()
    if a.json:
        print(json.dumps(grasp_hold(a.fmus, a.grasp_steps, report=lambda _: None)))
        return
    if not a.grasp_only:
        one_instance(a)
    print(f"3. the grasp hold: {a.grasp_steps} steps of 1 ms, the FMUs of {a.fmus}")
    f = grasp_hold(a.fmus, a.grasp_steps)
    print(
        f"   RSS after the first block {f['rss_mb'][0]:.1f} MB, at the end {f['rss_mb'][1]:.1f} MB (largest growth "
        f"{f['rss_growth_mb']:+.2f} MB); us/step first/last block {f['us_per_step'][0]:.1f}/{f['us_per_step'][1]:.1f}"
    )
    print(
        "   energy balance after 10 s {:.9e} J, after {} s (at rest) {:.9e} J, at the end {:.9e} J: largest change "
        "since {:.3e} J (rounding bound, steps x eps x W_in: {:.3e} J; W_in {:.6e} J)".format(
            f["balance"][0], SETTLED * BLOCK // 1000, *f["balance"][1:], f["drift"], f["rounding"], f["W_in"]
        )
    )
    print(f"   restored states stepping on bit for bit: {f['restored'][0]} of {f['restored'][1]}")


if __name__ == "__main__":
    main()
