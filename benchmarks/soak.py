"""Long runs of Finger.fmu through fmpy: memory and time per step must stay flat.

    python benchmarks/soak.py [--fmu build/Finger.fmu] [--steps 100000] [--runs 200]

1. One instance, --steps communication steps of 1 ms (torques of eqs 7-9 set and all outputs
   read every step): resident memory and time per step in blocks of 10 000 steps.
2. One instance, the paper scenario (5 s) --runs times, fmi2Reset in between.
Prints the memory growth after warm-up (target < 5 MB) and the time-per-step ratio last/first.
"""

import argparse
import math
import os
import time
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[1]
AMP = (0.001, 0.00025, 0.00005)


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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", type=Path, default=ROOT / "build" / "Finger.fmu")
    ap.add_argument("--steps", type=int, default=100_000)
    ap.add_argument("--runs", type=int, default=200)
    a = ap.parse_args()
    md = read_model_description(str(a.fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    tau = [vr[f"tau_A[{i}]"] for i in (1, 2, 3)]
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(a.fmu)), modelIdentifier="Finger", instanceName="soak")
    slave.instantiate()
    start(slave)

    block = 10_000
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


if __name__ == "__main__":
    main()
