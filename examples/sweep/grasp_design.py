"""The grasp design study: pinch force per input torque and closing on a 40 mm cylinder over r_P/r_A, T0_S and mu_S.

    python examples/sweep/grasp_design.py [--fmus build] [--out results/sweep] [--scheduler ADDRESS | --workers N]

Runs grasp_pinch.toml and grasp_cylinder.toml (beside this script) on Dask into OUT/grasp_pinch.parquet and
OUT/grasp_cylinder.parquet, resuming what an earlier run finished, and plots OUT/grasp_design.png: one
column per string pretension T0_S, one curve per tube friction mu_S, over the pulley ratio r_P/r_A:
  - the fingertip force per unit input torque of the pinch (pinch_per_tau, N per N m), with the lever's
    statics of an ideal drive, (r_P/r_A) / lever;
  - on the cylinder, at the end: how far the prosthetic finger closes (closing_P_end), how far the natural
    finger flexes for it (closing_A_end, against its anatomical range) and the grip force (F_grip_end).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from finger_fmu.models.finger.tables import FingerParams
from finger_fmu.sweep.example import study_script

HERE = Path(__file__).parent
STUDIES = ("grasp_pinch", "grasp_cylinder")
R_A = 0.005  # m, "Finger.r_pulley_A" of both studies
DEFAULTS = FingerParams()
J1_Y = float(DEFAULTS["r_base_P"][1])  # m, passive joint 1 (the pinch's lever arm is along y)
# rad: the natural finger's flexion left from its start to the anatomical limits (sum over the joints)
ANATOMICAL_LEFT = float((DEFAULTS["theta_max_A"] - DEFAULTS["theta0_A"]).sum())


def by_design(table) -> dict:
    """{(T0_S, mu_S): rows sorted by r_P/r_A} of the finished cases."""
    out = {}
    for r in table.to_pylist():
        if r["status"] == "ok":
            out.setdefault((r["Finger.T0_S"], r["Finger.mu_S"]), []).append(r)
    return {k: sorted(v, key=lambda r: r["Finger.r_pulley_P"]) for k, v in out.items()}


def figure(pinch, cylinder):
    """The figure of the two studies' results tables."""
    from matplotlib.lines import Line2D

    from finger_fmu import plots

    pinch, cylinder = by_design(pinch), by_design(cylinder)
    T0s = sorted({k[0] for k in pinch} | {k[0] for k in cylinder})
    mus = sorted({k[1] for k in pinch} | {k[1] for k in cylinder})
    fig = plots.figure(4.2 * len(T0s) + 1.5, 12.5)
    axes = fig.subplots(4, len(T0s), sharex=True, sharey="row", squeeze=False)
    levers = []
    for c, T0 in enumerate(T0s):
        for n, mu in enumerate(mus):
            style = dict(color=f"C{n}", marker="o", ms=4)
            rows = pinch.get((T0, mu), [])
            if rows:
                x = np.array([r["Finger.r_pulley_P"] / R_A for r in rows])
                axes[0, c].plot(x, [r["pinch_per_tau"] for r in rows], **style)
                levers += [abs(r["series.r_c_P[3,2]"][-1] - J1_Y) for r in rows]
            rows = cylinder.get((T0, mu), [])
            if rows:
                x = np.array([r["Finger.r_pulley_P"] / R_A for r in rows])
                axes[1, c].plot(x, np.degrees([r["closing_P_end"] for r in rows]), **style)
                axes[2, c].plot(x, np.degrees([r["closing_A_end"] for r in rows]), **style)
                axes[3, c].plot(x, [r["F_grip_end"] for r in rows], **style)
        axes[2, c].axhline(math.degrees(ANATOMICAL_LEFT), color="k", ls="--", lw=1)
        axes[0, c].set_title(f"string pretension T0_S = {T0:g} N")
        axes[3, c].set_xlabel("pulley ratio r_P/r_A")
    if levers:
        x = np.linspace(*axes[0, 0].get_xlim(), 50)
        for ax in axes[0]:
            ax.plot(x, x / np.mean(levers), color="k", ls=":", lw=1)
    axes[0, 0].set_ylabel("pinch force per input torque\n(N per N m)")
    axes[1, 0].set_ylabel("prosthetic finger's closing\non the 40 mm cylinder (deg)")
    axes[2, 0].set_ylabel("natural finger's flexion\nto grip it (deg)")
    axes[3, 0].set_ylabel("grip force on the cylinder\n(N)")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    key = [
        Line2D([], [], color=f"C{n}", marker="o", ms=4, label=f"tube friction mu_S = {mu:g}")
        for n, mu in enumerate(mus)
    ]
    key.append(
        Line2D(
            [],
            [],
            color="k",
            ls=":",
            lw=1,
            label="pinch: ideal drive, (r_P/r_A) / lever" + (f" ({1e3 * np.mean(levers):.0f} mm)" if levers else ""),
        )
    )
    key.append(
        Line2D(
            [],
            [],
            color="k",
            ls="--",
            lw=1,
            label="natural finger: its anatomical range left\nfrom the start (MCP 90, PIP 100, DIP 90 deg)",
        )
    )
    fig.legend(handles=key, loc="outside lower center", ncol=3, fontsize=9)
    fig.suptitle(
        "Grasp design: force against the natural finger's range of motion (one-way strings, wrap pi/2 "
        "per tube, K_S = 1e4 N/m)\npinch: tau_A[1] ramped to 1 N m, joints 2, 3 held; cylinder: tau_A ramped to "
        "1, 0.6, 0.3 N m; values at the end (2.5 s)"
    )
    return fig


main = study_script(__file__, [HERE / f"{name}.toml" for name in STUDIES], figure, __doc__)

if __name__ == "__main__":  # the local cluster's worker processes are spawned: they import this file
    raise SystemExit(main())
