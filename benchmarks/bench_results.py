"""Writing and reading the paper scenario's result, and the paper scenario in a fresh process.

    python benchmarks/bench_results.py [--fmus build] [--repeat 5]

Prints, for the result of the paper scenario (5 s at 1 ms: 5001 rows of time and every input and output of the
Finger): results.write_csv (csv_text: Ryu's digits in C, one thread), pyarrow's CSV writer on the whole table in
one call (the same bytes; what write_csv did before), read_csv, write_parquet and read_parquet, each the best wall time of --repeat, with its CPU time.  Then
`examples/co_sim/paper_scenario.py --no-figures` (CSV written) in fresh processes, start to exit, for the
pythonfmu build (FMUS) and the native one (FMUS/native): the best wall time of --repeat and that process's
CPU time.  The load average of the machine is printed before and after: on a loaded machine the wall times
are what is left of the CPU.
"""

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def best(function, repeat: int) -> tuple:
    """(best wall time, CPU time of that run) of function(), s."""
    runs = []
    for _ in range(repeat):
        c0, t0 = time.process_time(), time.perf_counter()
        function()
        runs.append((time.perf_counter() - t0, time.process_time() - c0))
    return min(runs)


def fresh_process(folder: Path, out: Path, repeat: int) -> tuple:
    """(best wall time, its CPU time) of paper_scenario.py --no-figures in a new process, s."""
    script = ROOT / "examples" / "co_sim" / "paper_scenario.py"
    runs = []
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(
            [sys.executable, str(script), "--no-figures", "--fmus", str(folder), "--out", str(out)],
            check=True,
            capture_output=True,
        )
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        runs.append((wall, after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime))
    return min(runs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmus", type=Path, default=ROOT / "build", help="folder of the builds (default: build)")
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    import pyarrow as pa
    import pyarrow.csv as pacsv

    from finger_fmu import cosim, results

    load = os.getloadavg()[0]
    builds = {"pythonfmu": a.fmus, "native": a.fmus / "native"}
    result = cosim.run({n: builds["pythonfmu"] / f"{n}.fmu" for n in ("TorqueProfile", "Finger")})
    print(
        f"the paper scenario's result: {len(result)} rows x {len(result.dtype.names)} columns; "
        f"{os.cpu_count()} cores, load average {load:.2f}; best of {a.repeat}"
    )
    with tempfile.TemporaryDirectory(prefix="finger_fmu_bench_") as tmp:
        tmp = Path(tmp)
        one_call = lambda: pacsv.write_csv(  # noqa: E731
            pa.table({n: np.ascontiguousarray(result[n]) for n in result.dtype.names}), str(tmp / "w.csv")
        )
        rows = [
            ("results.write_csv", lambda: results.write_csv(result, tmp / "r.csv")),
            ("pyarrow write_csv of the table, one call", one_call),
            ("results.read_csv", lambda: results.read_csv(tmp / "r.csv")),
            ("results.write_parquet", lambda: results.write_parquet(result, tmp / "r.parquet")),
            ("results.read_parquet", lambda: results.read_parquet(tmp / "r.parquet")),
        ]
        print(f"{'':48} {'wall (s)':>9} {'CPU (s)':>9}")
        for label, function in rows:
            wall, cpu = best(function, a.repeat)
            print(f"{label:48} {wall:9.3f} {cpu:9.3f}")
        print(
            f"{'CSV size':48} {(tmp / 'r.csv').stat().st_size / 1e6:8.1f} MB; Parquet "
            f"{(tmp / 'r.parquet').stat().st_size / 1e6:.1f} MB"
        )
        for build, folder in builds.items():
            wall, cpu = fresh_process(folder, tmp / f"paper_{build}", a.repeat)
            print(f"{'paper_scenario.py --no-figures, ' + build:48} {wall:9.3f} {cpu:9.3f}")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
