"""The example design study: passive/active angle ratio and peak string tension over pulley ratio and K_S.

    python examples/sweep/pulley_stiffness.py [--fmus build] [--out results/sweep] [--scheduler ADDRESS | --workers N]

Runs pulley_stiffness.toml (beside this script) on Dask into OUT/pulley_stiffness.parquet, resuming what an
earlier run finished, and plots OUT/pulley_stiffness.png: per string stiffness, the joint-1 angle ratio
Δθ_P/Δθ_A (with -r_A/r_P, the ratio of inextensible strings, eq. 3) and the peak string tension, over
the pulley ratio r_P/r_A.
"""

from pathlib import Path

import numpy as np

from finger_fmu.sweep.example import study_script

STUDY = Path(__file__).with_name("pulley_stiffness.toml")
R_A = 0.005  # m, "Finger.r_pulley_A" of the study


def figure(table):
    """The study's figure from its results table (finger_fmu.sweep.read_results)."""
    from finger_fmu.plots import pyplot

    plt = pyplot()

    rows = [r for r in table.to_pylist() if r["status"] == "ok"]
    fig, (ax_ratio, ax_tension) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    for k in sorted({r["Finger.K_S"] for r in rows}):
        line = sorted(
            (r["Finger.r_pulley_P"] / R_A, r["ratio_P_A[1]"], r["F_S_peak"]) for r in rows if r["Finger.K_S"] == k
        )
        x, ratio, tension = np.array(line).T
        ax_ratio.plot(x, ratio, "o-", label=f"K_S = {k:.0f} N/m")
        ax_tension.plot(x, tension, "o-", label=f"K_S = {k:.0f} N/m")
    x = np.linspace(*ax_ratio.get_xlim(), 100)
    ax_ratio.plot(x, -1.0 / x, "k--", lw=1, label="inextensible: $-r_A/r_P$")
    ax_ratio.set(
        xlabel="pulley ratio $r_P/r_A$",
        ylabel=r"$\Delta\theta_P/\Delta\theta_A$, joint 1",
        title="passive over active angle change, 0-5 s",
    )
    ax_tension.set(xlabel="pulley ratio $r_P/r_A$", ylabel="N", title="peak string tension max|F_S|, 0-5 s")
    for ax in (ax_ratio, ax_tension):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return fig


main = study_script(__file__, STUDY, figure, __doc__)

if __name__ == "__main__":  # the local cluster's worker processes are spawned: they import this file
    raise SystemExit(main())
