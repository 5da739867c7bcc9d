"""What the communication step costs: the paper scenario co-simulated at 1e-2, 1e-3 and 1e-4 s.

    python examples/co_sim/step_study.py [--fmus build] [--out results/step_study] [--stop 5]

Each run couples TorqueProfile.fmu to Finger.fmu with fmpy; the finger holds
each torque over a step (zero-order hold), which delays the input by about
half a step.  The study prints the deviation of the joint angles from the
finest run, the observed order of convergence, and the wall time, and plots
theta_A[1] and the deviations.
"""
import argparse
import time
from pathlib import Path

import numpy as np

from finger_fmu import cosim

STEPS = (1e-2, 1e-3, 1e-4)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmus", type=Path, default=Path("build"))
    ap.add_argument("--out", type=Path, default=Path("results/step_study"))
    ap.add_argument("--stop", type=float, default=5.0)
    a = ap.parse_args(argv)
    fmus = {name: a.fmus / f"{name}.fmu" for name in ("TorqueProfile", "Finger")}
    runs = {}
    for h in STEPS:
        t0 = time.perf_counter()
        runs[h] = (cosim.run(fmus, stop_time=a.stop, step_size=h), time.perf_counter() - t0)
    ref = runs[STEPS[-1]][0]
    names = [f"theta_{s}[{i}]" for s in "AP" for i in (1, 2, 3)]
    coarse_t = runs[STEPS[0]][0]["time"]
    print(f"{'step (s)':>9} {'max |theta - theta_ref| (rad)':>30} {'at t = ' + format(a.stop, 'g') + ' s':>14} "
          f"{'order':>6} {'wall (s)':>9}")
    errors = {}
    for h in STEPS[:-1]:
        res, wall = runs[h]
        idx = np.searchsorted(ref["time"], coarse_t - 1e-12)  # compare on the coarsest grid
        sel = np.searchsorted(res["time"], coarse_t - 1e-12)
        err = max(np.abs(res[n][sel] - ref[n][idx]).max() for n in names)
        final = max(abs(res[n][-1] - ref[n][-1]) for n in names)
        errors[h] = err
        order = "" if h == STEPS[0] else f"{np.log10(errors[STEPS[0]] / err) / np.log10(STEPS[0] / h):6.2f}"
        print(f"{h:9.0e} {err:30.3e} {final:14.3e} {order:>6} {wall:9.2f}")
    print(f"{STEPS[-1]:9.0e} {'(reference)':>30} {'':>14} {'':>6} {runs[STEPS[-1]][1]:9.2f}")

    from finger_fmu.plots import pyplot

    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(13, 4.5))
    for h in STEPS:
        res = runs[h][0]
        ax[0].plot(res["time"], np.degrees(res["theta_A[1]"]), label=f"step {h:g} s")
    for h in STEPS[:-1]:
        res = runs[h][0]
        sel = np.searchsorted(ref["time"], res["time"] - 1e-12)
        ax[1].semilogy(res["time"], np.abs(res["theta_A[1]"] - ref["theta_A[1]"][sel]) + 1e-16,
                       label=f"step {h:g} s")
    ax[0].set(title="theta_A[1] co-simulated at three communication steps", xlabel="time (s)",
              ylabel="theta_A[1] (deg)")
    ax[1].set(title="deviation from the 1e-4 s run (zero-order hold of the torques)", xlabel="time (s)",
              ylabel="|theta_A[1] - theta_ref| (rad)")
    for x in ax:
        x.legend()
        x.grid(alpha=0.3)
    a.out.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(a.out / "step_study.png", dpi=120)
    print(f"figure: {a.out / 'step_study.png'}")


if __name__ == "__main__":
    main()
