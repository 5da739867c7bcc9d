"""Many instances on many threads: the speed-up of threads for the paper scenario (TorqueProfile -> Finger, 5 s, 1 ms).

    python benchmarks/bench_threads.py [--fmus build/native] [--cases 8] [--threads 2] [--repeat 3] [--dask-cases 32]

One case per K_S value, each on its own instances; every figure is the best of --repeat, the two sides of a ratio
measured in turn:
1. the C host tests/c_host/threads_host.c (pthreads): all cases on 1 thread, then on --threads threads;
2. finger_fmu.cosim (fmpy) from Python threads, one cosim.Session per thread: 1 thread, then --threads;
3. a Dask study of --dask-cases cases (sweep.run_study): a LocalCluster of --threads single-threaded worker
   processes (sweep.client_for's default), then one worker process with --threads threads.
Prints the wall times, the speed-ups (1 thread / N threads) and the ratio Dask threads / processes (cases per s),
from the cluster's start to its end and for the study alone.
For the pythonfmu build (--fmus build) the C host runs with `finger-fmu host-env`'s libpython.
"""

import argparse
import os
import sys
import tempfile
import time
import zipfile
from pathlib import Path

from fmpy import read_model_description

from finger_fmu import sweep
from finger_fmu.host_env import host_environment

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from c_hosts import compile_host, threads_host_run  # noqa: E402 - the tests' C host and its runner
from fmu_host import threaded_runs  # noqa: E402

STRINGS = [f"K_S[{i},{j}]" for i in (1, 2, 3) for j in (1, 2)]


def k_s(n: int) -> list:
    return [4e3 + 12e3 * k / max(n - 1, 1) for k in range(n)]


def best(repeat: int, *runs):
    """The best result of each run (a function returning its wall time, or a tuple of them: the best by the first),
    the runs interleaved."""
    results = [[] for _ in runs]
    for _ in range(repeat):
        for r, run in zip(results, runs):
            r.append(run())
    return [min(r) for r in results]


def c_host(fmus: dict, a, tmp: Path) -> tuple:
    exe = compile_host("threads_host.c", tmp / "threads_host", "-O2", "-pthread")
    unzipped = {}
    for name in ("Finger", "TorqueProfile"):
        unzipped[name] = tmp / name
        zipfile.ZipFile(fmus[name]).extractall(unzipped[name])
    env = dict(os.environ, **host_environment()) if native(fmus) is False else None
    values = k_s(a.cases)

    def run(threads):
        return lambda: threads_host_run(exe, unzipped, threads, 5000, 1e-3, STRINGS, values, ["W_in"], env)[1]

    return tuple(best(a.repeat, run(1), run(a.threads)))


def python_threads(fmus: dict, a) -> tuple:
    cases = [{"Finger": dict.fromkeys(STRINGS, k)} for k in k_s(a.cases)]
    return tuple(best(a.repeat, *(lambda n=n: threaded_runs(fmus, cases, n)[1] for n in (1, a.threads))))


def dask(fmus: dict, a) -> tuple:
    doc = {
        "scenario": {"stop_time": 5.0, "step_size": 1e-3},
        "vary": {"method": "grid", "parameters": {"Finger.K_S": k_s(a.dask_cases)}},
    }
    study = sweep.parse_study(doc, sweep.model_variables(fmus))

    def run(threads):
        def once():
            t0 = time.perf_counter()
            with sweep.client_for(workers=a.threads, threads=threads) as client, tempfile.TemporaryDirectory() as out:
                t1 = time.perf_counter()
                counts = sweep.run_study(study, fmus, Path(out) / "r", client=client, progress=None)
                assert counts["ran"] == len(study.cases) and not counts["failed"], counts
                t2 = time.perf_counter()
            return t2 - t0, t2 - t1  # with the cluster's start and end, the study alone

        return once

    return tuple(best(a.repeat, run(False), run(True)))


def native(fmus: dict) -> bool:
    return read_model_description(str(fmus["Finger"])).coSimulation.needsExecutionTool is False


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmus", type=Path, default=ROOT / "build" / "native", help="folder of the two FMUs")
    ap.add_argument("--cases", type=int, default=8)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--dask-cases", type=int, default=32)
    a = ap.parse_args(argv)
    fmus = {name: a.fmus / f"{name}.fmu" for name in ("TorqueProfile", "Finger")}
    build = "native" if native(fmus) else "pythonfmu"
    print(f"{build} build ({a.fmus}), {a.cases} cases, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}")
    with tempfile.TemporaryDirectory() as tmp:
        one, many = c_host(fmus, a, Path(tmp))
    print(f"1. C host: 1 thread {one:.3f} s, {a.threads} threads {many:.3f} s: speed-up {one / many:.2f}")
    one, many = python_threads(fmus, a)
    print(f"2. fmpy, Python threads: 1 thread {one:.3f} s, {a.threads} threads {many:.3f} s: speed-up {one / many:.2f}")
    (procs, procs_study), (threads, threads_study) = dask(fmus, a)
    print(
        f"3. Dask, {a.dask_cases} cases, cluster start to end (the study alone): {a.threads} processes x 1 thread "
        f"{procs:.2f} s ({procs_study:.2f} s), 1 process x {a.threads} threads {threads:.2f} s ({threads_study:.2f} s): "
        f"threads / processes {procs / threads:.2f} ({procs_study / threads_study:.2f}; > 1: threads faster)"
    )
    print(f"load at the end {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":  # the local cluster's worker processes are spawned: they import this file
    main()
