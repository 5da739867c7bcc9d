"""The paper scenario (sec. 3.1): TorqueProfile.fmu drives Finger.fmu for 5 s, co-simulated with fmpy.

    python examples/co_sim/paper_scenario.py [--step 1e-3] [--stop 5] [--fmus build/native] [--out results/paper]
                                             [--format csv|parquet] [--no-figures]

Connects TorqueProfile.tau[i] -> Finger.tau_A[i] (eqs 7-9 are the profile's
defaults), steps both FMUs at a fixed communication step, writes every input
and output of the finger to result.csv (or result.parquet) and the paper's figures (9-11) plus
torques, joint reactions and the power bookkeeping as PNG, and the animation
(finger.wrl, finger.x3d, finger.html with X3DOM, finger.gif; `npm ci --prefix
viewer` first, for the HTML viewer).
"""

import math
import sys
from pathlib import Path

from finger_fmu.errors import Parser, RunError, check_run, one_line, warn_coarse

ROOT = Path(__file__).resolve().parents[2]  # the repository: the default folders are its build/, results/


@one_line("paper_scenario.py")
def main(argv=None):
    ap = Parser(doc=__doc__)
    ap.add_run_options(ROOT, "results/paper")
    ap.add_argument("--format", choices=("csv", "parquet"), default="csv", help="of the result: csv (default), parquet")
    ap.add_argument(
        "--fmpy-names",
        action="store_true",
        help="CSV column names fmpy's read_csv can read: r_A[1;2] for r_A[1,2] (docs/results.md)",
    )
    a, fmus = ap.parse_run(argv)
    check_run(a.stop, a.step)
    warn_coarse(a.step)
    from finger_fmu import cosim, results
    from finger_fmu.progress import ProgressBar

    bar = ProgressBar("co-simulation", a.stop, " s")
    try:
        result = cosim.run(fmus, stop_time=a.stop, step_size=a.step, progress=bar)
    except cosim.CoSimulationError as e:
        raise RunError(str(e)) from None
    finally:
        bar.done()
    turned = {s: result[f"theta_{s}[1]"][-1] - result[f"theta_{s}[1]"][0] for s in "AP"}
    print(
        f"co-simulated {result['time'][-1]:g} s at a communication step of {a.step:g} s ({len(result) - 1} steps): "
        f"joint 1 turned by {math.degrees(turned['A']):.1f} deg (active) and {math.degrees(turned['P']):.1f} deg "
        f"(passive), a ratio of {turned['P'] / turned['A']:.4f} (eq. 3: -r_A/r_P for an unlike pair, -1 with equal pulleys)"
    )
    a.out.mkdir(parents=True, exist_ok=True)
    path = a.out / f"result.{a.format}"
    results.write_result(result, path, a.fmpy_names)
    figures, animations = [], []
    if not a.no_figures:
        from finger_fmu import animation, plots

        print(f"writing the figures and the animation into {a.out} ...", file=sys.stderr, flush=True)
        figures = plots.plot_all(result, a.out)
        animations = animation.export_all(result, a.out)
    print(f"results: {path}")
    for f in figures:
        print(f"figure:  {f}")
    for f in animations:
        print(f"animation: {f}")


if __name__ == "__main__":
    raise SystemExit(main())
