"""The example design study: passive/active angle ratio and peak string tension over pulley ratio and K_S.

    python examples/sweep/pulley_stiffness.py [--fmus build] [--out results/sweep] [--scheduler ADDRESS | --workers N]

Runs pulley_stiffness.toml (beside this script) on Dask into OUT/pulley_stiffness.parquet, resuming what an
earlier run finished, and plots OUT/pulley_stiffness.png: per string stiffness, the joint-1 angle ratio
Δθ_P/Δθ_A (with -r_A/r_P, the ratio of inextensible strings, eq. 3) and the peak string tension, over
the pulley ratio r_P/r_A.
"""
import argparse
from pathlib import Path

import numpy as np

from finger_fmu import sweep

STUDY = Path(__file__).with_name("pulley_stiffness.toml")
R_A = 0.005  # m, "Finger.r_pulley_A" of the study


def plot(table, path: Path) -> Path:
    from finger_fmu.plots import pyplot

    plt = pyplot()

    rows = [r for r in table.to_pylist() if r["status"] == "ok"]
    fig, (ax_ratio, ax_tension) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    for k in sorted({r["Finger.K_S"] for r in rows}):
        line = sorted((r["Finger.r_pulley_P"] / R_A, r["ratio_P_A[1]"], r["F_S_peak"]) for r in rows
                      if r["Finger.K_S"] == k)
        x, ratio, tension = np.array(line).T
        ax_ratio.plot(x, ratio, "o-", label=f"K_S = {k:.0f} N/m")
        ax_tension.plot(x, tension, "o-", label=f"K_S = {k:.0f} N/m")
    x = np.linspace(*ax_ratio.get_xlim(), 100)
    ax_ratio.plot(x, -1.0 / x, "k--", lw=1, label="inextensible: $-r_A/r_P$")
    ax_ratio.set(xlabel="pulley ratio $r_P/r_A$", ylabel=r"$\Delta\theta_P/\Delta\theta_A$, joint 1",
                 title="passive over active angle change, 0-5 s")
    ax_tension.set(xlabel="pulley ratio $r_P/r_A$", ylabel="N", title="peak string tension max|F_S|, 0-5 s")
    for ax in (ax_ratio, ax_tension):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmus", type=Path, default=Path("build"), help="folder with Finger.fmu, TorqueProfile.fmu")
    ap.add_argument("--out", type=Path, default=Path("results/sweep"), help="folder for the results and the plot")
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler (default: a local cluster)")
    where.add_argument("--workers", type=int, help="worker processes of the local cluster (default: one per core)")
    a = ap.parse_args(argv)
    fmus = {name: a.fmus / f"{name}.fmu" for name in ("Finger", "TorqueProfile")}
    missing = [str(p) for p in fmus.values() if not p.exists()]
    if missing:
        raise SystemExit(f"missing {', '.join(missing)}: run `python build_fmu.py` first")
    results = a.out / "pulley_stiffness.parquet"
    counts = sweep.run_study(sweep.load_study(STUDY, fmus), fmus, results, scheduler=a.scheduler, workers=a.workers,
                             resume=True)
    print(f"{counts['cases']} cases: {counts['skipped']} finished before, {counts['ran']} ran, {counts['failed']} failed")
    print(f"results: {results}")
    print(f"figure:  {plot(sweep.read_results(results), a.out / 'pulley_stiffness.png')}")


if __name__ == "__main__":  # the local cluster's worker processes are spawned: they import this file
    main()
