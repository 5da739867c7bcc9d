"""Design study: transmission efficiency and passive range of motion over tube friction, wrap angle and pretension.

    python examples/sweep/tube_friction.py [--fmus build] [--out results/sweep] [--scheduler ADDRESS | --workers N]

Runs tube_friction.toml (beside this script: the paper scenario with one-way strings and anatomical limits,
mu_S x wrap_S x T0_S on a grid of 48 cases) on Dask into OUT/tube_friction.parquet, resuming what an earlier
run finished, and plots OUT/tube_friction.png: per joint pair, the work efficiency of its tubes (eta_tube) and
the range of motion of its passive joint (rom_P), over mu_S wrap_S, one colour per pretension, one marker per
wrap angle; the capstan law e^(-mu_S wrap_S) for comparison.  Without dwrap_S the friction depends on
mu_S and wrap_S only through their product, so the markers of one product coincide.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from finger_fmu.sweep.example import study_script

STUDY = Path(__file__).with_name("tube_friction.toml")
MARKERS = ("o", "s", "^", "D", "v")


def figure(table):
    """The study's figure from its results table (finger_fmu.sweep.read_results)."""
    from matplotlib.lines import Line2D

    from finger_fmu import plots

    rows = [r for r in table.to_pylist() if r["status"] == "ok"]
    pretensions = sorted({r["Finger.T0_S"] for r in rows})
    wraps = sorted({r["Finger.wrap_S"] for r in rows})
    fig = plots.figure(13, 7)
    axes = fig.subplots(2, 3, sharex=True, sharey="row")
    x_max = max(r["Finger.mu_S"] * r["Finger.wrap_S"] for r in rows)
    x = np.linspace(0.0, x_max, 100)
    for col, i in enumerate((1, 2, 3)):
        eff, rom = axes[0, col], axes[1, col]
        eff.plot(x, np.exp(-x), "k--", lw=1)
        for c, T0 in enumerate(pretensions):
            mine = [r for r in rows if r["Finger.T0_S"] == T0]
            product = np.array([r["Finger.mu_S"] * r["Finger.wrap_S"] for r in mine])
            for name, ax, scale in ((f"eta_tube[{i}]", eff, 1.0), (f"rom_P[{i}]", rom, 180 / math.pi)):
                values = np.array([r[name] for r in mine], dtype=float) * scale
                line = sorted({(round(p, 12), v) for p, v in zip(product, values)})  # one point per product
                keys = sorted({p for p, _ in line})
                ax.plot(keys, [np.mean([v for p, v in line if p == k]) for k in keys], "-", color=f"C{c}", lw=1.2)
                for m, wrap in zip(MARKERS, wraps):
                    pick = [k for k, r in enumerate(mine) if r["Finger.wrap_S"] == wrap]
                    ax.plot(product[pick], values[pick], m, color=f"C{c}", ms=5, mfc="none")
        eff.set(title=f"joint pair {i}: work efficiency of its tubes", ylim=(0.0, 1.05))
        rom.set(title=f"passive joint {i}: range of motion", xlabel="mu_S x wrap_S (rad)")
        for ax in (eff, rom):
            ax.grid(alpha=0.3)
    axes[0, 0].set_ylabel("eta_tube (work out / work in)")
    axes[1, 0].set_ylabel("range of motion (deg)")
    key = [
        Line2D([], [], color=f"C{c}", marker="o", mfc="none", label=f"T0_S = {T0:g} N")
        for c, T0 in enumerate(pretensions)
    ]
    key += [
        Line2D(
            [], [], color="0.3", ls="", marker=m, mfc="none", label=f"wrap_S = {w:.3g} rad ({math.degrees(w):.0f} deg)"
        )
        for m, w in zip(MARKERS, wraps)
    ]
    key.append(Line2D([], [], color="k", ls="--", lw=1, label="capstan law e^(-mu_S wrap_S)"))
    fig.legend(
        handles=key,
        loc="outside right upper",
        fontsize=8,
        title="pretension (colour)\nwrap angle (marker)",
        title_fontsize=8,
    )
    fig.suptitle("Tube friction and pretension: the paper's torques, one-way strings, anatomical limits, 0-5 s")
    return fig


main = study_script(__file__, STUDY, figure, __doc__)

if __name__ == "__main__":  # the local cluster's worker processes are spawned: they import this file
    raise SystemExit(main())
