"""The example design study: passive/active angle ratio and peak string tension over pulley ratio and K_S.

    python examples/sweep/pulley_stiffness.py [--fmus build] [--out results/sweep] [--scheduler ADDRESS | --workers N]

Runs pulley_stiffness.toml (beside this script) on Dask into OUT/pulley_stiffness.parquet, resuming what an
earlier run finished, and plots OUT/pulley_stiffness.png: per string stiffness, over the pulley ratio r_P/r_A,
the joint-1 angle ratio Δθ_P/Δθ_A (with -r_A/r_P, the ratio of inextensible strings, eq. 3; the stiffnesses
agree to a few hundred ppm, drawn as nested rings), its deviation from eq. 3 and the peak string tension.
"""

from pathlib import Path

import numpy as np

from finger_fmu.sweep.example import study_script

STUDY = Path(__file__).with_name("pulley_stiffness.toml")
R_A = 0.005  # m, "Finger.r_pulley_A" of the study


def figure(table):
    """The study's figure from its results table (finger_fmu.sweep.read_results): per string stiffness, over the
    pulley ratio, the angle ratio (nested rings: the stiffnesses coincide), its deviation from eq. 3, and the
    peak string tension."""
    from matplotlib.lines import Line2D

    from finger_fmu import plots

    rows = [r for r in table.to_pylist() if r["status"] == "ok"]
    stiffnesses = sorted({r["Finger.K_S"] for r in rows})
    fig = plots.figure(15, 4.6)
    ax_ratio, ax_dev, ax_tension = fig.subplots(1, 3)
    ratios = {}
    for n, k in enumerate(stiffnesses):
        line = sorted(
            (r["Finger.r_pulley_P"] / R_A, r["ratio_P_A[1]"], r["F_S_peak"]) for r in rows if r["Finger.K_S"] == k
        )
        x, ratio, tension = np.array(line).T
        ratios[k] = dict(zip(x, ratio))
        ring = 5.0 + 4.0 * (len(stiffnesses) - 1 - n)  # the softest the outermost ring
        ax_ratio.plot(x, ratio, "o", color=f"C{n}", ms=ring, mfc="none", mew=1.5)
        ax_dev.plot(x, 1e6 * (1.0 + ratio * x), "o-", color=f"C{n}", ms=4)  # eq. 3: ratio = -1/x
        ax_tension.plot(x, 1e3 * tension, "o-", color=f"C{n}", ms=4)
    x = np.linspace(*ax_ratio.get_xlim(), 100)
    ax_ratio.plot(x, -1.0 / x, "k-", lw=1, zorder=1)
    ax_dev.axhline(0.0, color="k", lw=1, zorder=1)
    points = {p for values in ratios.values() for p in values}
    spread = max(np.ptp([v[p] * p for v in ratios.values() if p in v]) for p in points)  # relative to -1/x
    ax_ratio.set(
        xlabel="pulley ratio $r_P/r_A$",
        ylabel=r"$\Delta\theta_P/\Delta\theta_A$, joint 1",
        title=f"passive over active angle change:\nthe {len(stiffnesses)} K_S agree within {1e6 * spread:.0f} ppm",
    )
    ax_dev.set(
        xlabel="pulley ratio $r_P/r_A$",
        ylabel=r"1 - $(\Delta\theta_P/\Delta\theta_A)\,/\,(-r_A/r_P)$ (ppm)",
        title="how far the passive joint falls short of eq. 3:\nstiffer strings follow it closer",
    )
    ax_tension.set(xlabel="pulley ratio $r_P/r_A$", ylabel="tension (mN)", title="peak string tension max|F_S|")
    for ax in (ax_ratio, ax_dev, ax_tension):
        ax.grid(alpha=0.3)
    key = [
        Line2D([], [], color=f"C{n}", marker="o", ms=4, label=f"K_S = {k:.0f} N/m") for n, k in enumerate(stiffnesses)
    ]
    key.append(Line2D([], [], color="k", lw=1, label="inextensible strings:\n$-r_A/r_P$ (eq. 3)"))
    fig.legend(handles=key, loc="outside right upper", fontsize=8)
    fig.suptitle("Passive pulley radius and string stiffness: the paper scenario, 0-5 s")
    return fig


main = study_script(__file__, STUDY, figure, __doc__)

if __name__ == "__main__":  # the local cluster's worker processes are spawned: they import this file
    raise SystemExit(main())
