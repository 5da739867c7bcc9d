"""Throughput of a design study on Dask: the paper scenario (5 s, 1 ms steps) for N Latin-hypercube cases.

    python benchmarks/bench_sweep.py [--fmus build] [--cases 200] [--workers 1 2]

Prints the bare co-simulation of one case (a re-used cosim.Session in this process: reset, start
values, 5000 steps), then per local cluster size: the cluster's start, the study's wall time and cases
per second (first instantiation on each worker included), the per-case overhead beyond the bare
co-simulation (wall time x workers / cases - bare; and inside the worker: its mean wall_s - bare),
the CPU this process (client and scheduler) spent per case, and the peak memory of each worker; last
the speed-up of the largest cluster over the smallest.
"""

import argparse
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from finger_fmu import cosim, sweep

DOC = {
    "scenario": {"stop_time": 5.0, "step_size": 1e-3},
    "vary": {
        "method": "lhs",
        "seed": 1,
        "parameters": {"Finger.K_S": {"low": 5e3, "high": 2e4}, "Finger.r_pulley_P": {"low": 0.0045, "high": 0.0055}},
    },
}


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def cpu_s() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def bare_case_s(fmus: dict, study, repeat: int = 3) -> float:
    """The fastest of `repeat` runs of the first case on a re-used session (after one warm-up run)."""
    case = study.cases[0]
    with cosim.Session(fmus) as session:
        session.run(study.stop_time, study.step_size, case.start_values)
        times = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            session.run(study.stop_time, study.step_size, case.start_values)
            times.append(time.perf_counter() - t0)
    return min(times)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmus", type=Path, default=Path("build"), help="folder with Finger.fmu, TorqueProfile.fmu")
    ap.add_argument("--cases", type=int, default=200, help="cases of the study (default 200)")
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2], help="local cluster sizes (default 1 2)")
    a = ap.parse_args(argv)
    fmus = {name: a.fmus / f"{name}.fmu" for name in ("TorqueProfile", "Finger")}
    doc = {**DOC, "vary": {**DOC["vary"], "samples": a.cases}}
    study = sweep.parse_study(doc, sweep.model_variables(fmus))
    bare = bare_case_s(fmus, study)
    print(
        f"{a.cases} cases of the paper scenario ({study.stop_time:g} s at {study.step_size:g} s), {os.cpu_count()} "
        f"cores; bare co-simulation of one case (re-used session): {bare:.3f} s"
    )
    rates = {}
    for n in a.workers:
        t0 = time.perf_counter()
        with sweep.client_for(workers=n) as client, tempfile.TemporaryDirectory() as out:
            started = time.perf_counter() - t0
            cpu0, t0 = cpu_s(), time.perf_counter()
            counts = sweep.run_study(study, fmus, Path(out) / "results", client=client, progress=sys.stderr)
            wall = time.perf_counter() - t0
            cpu = cpu_s() - cpu0
            in_worker = float(np.mean(sweep.read_results(Path(out) / "results", ["wall_s"])["wall_s"].to_numpy()))
            memory = sorted(client.run(peak_rss_mb).values())
        rates[n] = counts["ran"] / wall
        print(
            f"{n} worker(s): cluster start {started:.1f} s; {counts['ran']} cases ({counts['failed']} failed) in "
            f"{wall:.1f} s = {rates[n]:.3f} cases/s; overhead per case {wall * n / counts['ran'] - bare:+.3f} s "
            f"(in the worker {in_worker - bare:+.3f} s); client and scheduler CPU {cpu / counts['ran'] * 1e3:.1f} "
            f"ms per case; peak memory per worker {', '.join(f'{m:.0f}' for m in memory)} MB"
        )
    if len(rates) > 1:
        lo, hi = min(rates), max(rates)
        print(f"speed-up {hi} over {lo} worker(s): {rates[hi] / rates[lo]:.2f}")


if __name__ == "__main__":  # the local cluster's worker processes are spawned: they import this file
    main()
