"""What the communication step costs, with and without input derivatives: the paper scenario co-simulated at
steps from 2e-2 to 1e-3 s against a 1e-4 s run.

    python examples/co_sim/step_study.py [--fmus build/native] [--out results/step_study] [--stop 5] [--atol 1e-10]

Each run couples TorqueProfile.fmu to Finger.fmu with finger_fmu.cosim.  Held
torques (zero-order hold) delay the input by half a step: first order in the
step.  With the first derivatives passed (the native FMUs: TorqueProfile gives
them, Finger interpolates its inputs) the torques are linear over each step:
second order.  The reference is the 1e-4 s run with derivatives.  The finger's
integrator runs at --atol (default 1e-10, a hundredth of the FMU's default) so that
the coupling error is what is measured.  Prints the maximum joint-angle deviation, the observed order and
the wall time per mode and step, and plots them.
"""

import time
from pathlib import Path

import numpy as np

from finger_fmu import cosim
from finger_fmu.errors import Parser, one_line
from finger_fmu.progress import ProgressBar

ROOT = Path(__file__).resolve().parents[2]  # the repository: the default folders are its build/, results/

STEPS = (2e-2, 1e-2, 5e-3, 2e-3, 1e-3)
REFERENCE_STEP = 1e-4
MODES = {"held (zero-order hold)": False, "with input derivatives": True}
ANGLES = [f"theta_{s}[{i}]" for s in "AP" for i in (1, 2, 3)]
SLOPE_BELOW = 2.0  # the figure's slope lines: this factor under the curves, so that they hide no point


def deviation(res, ref) -> float:
    """Max over time and joints of |theta - theta_ref| (rad), on the run's own communication points."""
    idx = np.searchsorted(ref["time"], res["time"] - 1e-12)
    return max(np.abs(res[n] - ref[n][idx]).max() for n in ANGLES)


def figure(errors: dict, stop: float, atol: float):
    """The deviation over the step, one curve per mode of MODES (errors: {mode: {step: deviation}}), with the
    slopes 1 and 2 drawn a factor SLOPE_BELOW under the curves they belong to."""
    from matplotlib.lines import Line2D

    from finger_fmu import plots

    fig = plots.figure(8.5, 4.5)
    ax = fig.subplots()
    h = np.array(STEPS)
    key = []
    for n, (mode, derivatives) in enumerate(MODES.items()):
        order = 2 if derivatives else 1
        ax.loglog(h, [errors[mode][s] for s in STEPS], "o-", color=f"C{n}")
        scale = errors[mode][STEPS[-1]] / STEPS[-1] ** order / SLOPE_BELOW
        ax.loglog(h, scale * h**order, ":", color=f"C{n}", lw=1.2)
        key += [
            Line2D([], [], color=f"C{n}", marker="o", label=mode),
            Line2D([], [], color=f"C{n}", ls=":", lw=1.2, label=f"slope {order}, for comparison"),
        ]
    ax.set(
        title=f"Coupling error of the paper scenario (0-{stop:g} s, atol {atol:g})",
        xlabel="communication step (s)",
        ylabel="max joint-angle deviation\nfrom a 1e-4 s run (rad)",
    )
    ax.grid(alpha=0.3, which="both")
    fig.legend(handles=key, loc="outside right upper", fontsize=8)
    return fig


@one_line("step_study.py")
def main(argv=None):
    ap = Parser(doc=__doc__)
    ap.add_run_options(ROOT, "results/step_study", step=False, figures=False)
    ap.add_argument("--atol", type=float, default=1e-10, help="the finger's integrator tolerance (default 1e-10)")
    a, fmus = ap.parse_run(argv)
    start = {"Finger": {"atol": a.atol}}
    errors = {mode: {} for mode in MODES}
    with cosim.Session(fmus) as session:
        bar = ProgressBar(f"reference run at {REFERENCE_STEP:g} s", a.stop, " s")
        ref = session.run(a.stop, REFERENCE_STEP, start, derivatives=True, progress=bar)
        bar.done()
        print(f"{'mode':>24} {'step (s)':>9} {'max |theta - theta_ref| (rad)':>30} {'order':>6} {'wall (s)':>9}")
        for mode, derivatives in MODES.items():
            for h in STEPS:
                t0 = time.perf_counter()
                res = session.run(a.stop, h, start, derivatives=derivatives)
                wall = time.perf_counter() - t0
                errors[mode][h] = err = deviation(res, ref)
                coarser = STEPS[STEPS.index(h) - 1] if h != STEPS[0] else None
                order = f"{np.log(errors[mode][coarser] / err) / np.log(coarser / h):6.2f}" if coarser else ""
                print(f"{mode:>24} {h:9.0e} {err:30.3e} {order:>6} {wall:9.2f}")

    a.out.mkdir(parents=True, exist_ok=True)
    from finger_fmu.plots import pyplot

    fig = figure(errors, a.stop, a.atol)
    fig.savefig(a.out / "step_study.png", dpi=120)
    pyplot().close(fig)
    print(f"figure: {a.out / 'step_study.png'}")


if __name__ == "__main__":
    raise SystemExit(main())
