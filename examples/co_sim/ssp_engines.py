"""The paper scenario from build/FingerPaper.ssp in three SSP engines, against the fmpy master.

    python examples/co_sim/ssp_engines.py [--ssp build/FingerPaper.ssp] [--step 1e-3] [--stop 5]

Runs the .ssp in fmpy's SSP support, in libcosim (libcosimpy) and in Ecos (ecospy; both C++ engines,
`pip install '.[ssp]'`; Ecos needs Debian's libtbb12), co-simulates the same FMUs with
finger_fmu.cosim (with the inputs held over each step, as the SSP engines hold them; the native FMUs
could take derivatives, see step_study.py), and prints the largest deviation of the joint angles and
fingertip position between the hosts.  --ssp build/native/FingerPaper.ssp runs the native build.
"""

import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np

from finger_fmu import cosim, ssp
from finger_fmu.errors import Parser, UsageError, check_run, existing, missing_extra, one_line, step_size

NAMES = [f"theta_{s}[{i}]" for s in "AP" for i in (1, 2, 3)] + [f"r_P[3,{k}]" for k in (1, 2)]


def deviation(result, reference):
    idx = np.searchsorted(reference["time"], result["time"] - 1e-9)
    return max(np.abs(result[n] - reference[n][idx]).max() for n in NAMES)


@one_line("ssp_engines.py")
def main(argv=None):
    ap = Parser(doc=__doc__)
    ap.add_argument("--ssp", type=Path, default=Path("build/FingerPaper.ssp"))
    ap.add_argument("--step", type=step_size, default=1e-3)
    ap.add_argument("--stop", type=float, default=5.0)
    a = ap.parse_args(argv)
    existing(a.ssp)
    check_run(a.stop, a.step)
    if cosim.whole_steps(a.stop, a.step) is None:  # libcosim and Ecos step at one fixed size to the end
        raise UsageError(
            f"--step {a.step:g} does not divide --stop {a.stop:g}: the SSP engines take fixed steps "
            "only; choose a step that divides the stop time (e.g. 1e-3)"
        )
    with tempfile.TemporaryDirectory(prefix="finger_fmu_ssp_") as tmp:
        # the master co-simulates the FMUs the SSP carries (resources/), wherever the SSP lies
        try:
            with zipfile.ZipFile(a.ssp) as z:
                names = {n: f"resources/{n}.fmu" for n in ("TorqueProfile", "Finger")}
                absent = [m for m in names.values() if m not in z.namelist()]
                if absent:
                    raise UsageError(f"{a.ssp}: no {', '.join(absent)} inside: not an SSP of build_fmu.py")
                fmus = {n: Path(z.extract(m, tmp)) for n, m in names.items()}
        except zipfile.BadZipFile:
            raise UsageError(f"{a.ssp}: not an SSP (not a zip archive)") from None
        return compare(a, fmus)


def compare(a, fmus: dict) -> int:
    """Run the engines on a.ssp and the master on fmus; 1 when an engine could not run (a missing
    package, or a system library its package needs)."""
    runs, skipped = {}, []
    engines = {
        "fmpy master (finger_fmu.cosim)": lambda: cosim.run(
            fmus, stop_time=a.stop, step_size=a.step, derivatives=False
        ),
        "fmpy SSP support": lambda: ssp.simulate_fmpy(a.ssp, a.stop, a.step),
        "libcosim (libcosimpy)": lambda: ssp.simulate_libcosim(a.ssp, a.stop, a.step),
        "Ecos (ecospy)": lambda: ssp.simulate_ecos(a.ssp, a.stop, a.step),
    }
    for label, fn in engines.items():
        t0 = time.perf_counter()
        try:
            runs[label] = fn()
        except (ModuleNotFoundError, ssp.EngineUnavailable) as e:
            why = missing_extra(e) if isinstance(e, ModuleNotFoundError) else str(e)
            if why is None:
                raise
            print(f"{label:32s} skipped: {why}")
            skipped.append(label)
            continue
        print(
            f"{label:32s} {time.perf_counter() - t0:6.2f} s wall, theta_A[1](end) = "
            f"{runs[label]['theta_A[1]'][-1]:.9f} rad at t = {runs[label]['time'][-1]:.3f} s"
        )
    ref = runs["fmpy master (finger_fmu.cosim)"]
    for label, r in runs.items():
        if r is not ref:
            print(f"largest deviation from the master, {label}: {deviation(r, ref):.2e} (rad, m)")
    return 1 if skipped else 0


if __name__ == "__main__":
    raise SystemExit(main())
