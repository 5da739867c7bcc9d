"""docs/schematic.png: the two fingers with their pulleys and string-tubes, and the multibond graph's modules.

    .venv/bin/python docs/schematic.py [--out docs/schematic.png]

Left, to scale (mm, the x-y plane at the paper's initial angles and Table 1's lengths): the active (natural)
finger and the passive (prosthetic) one, a pulley of r_pulley at each joint and the two strings of each joint
pair in their tube (unlike: the strings cross, so the passive joint turns the other way).  Right: the object
modules of the bond graph as the model assembles them (docs/model.md): per finger the base, three rigid bodies
(Newton-Euler, eqs 1-2) and at each joint a translational and a rotational coupling (Tables 2-3); per joint
pair a string-tube coupling the two rotational couplings; the effort sources tau_A at the active joints.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from finger_fmu.models.finger.tables import FingerParams
from finger_fmu.plots import pyplot

HERE = Path(__file__).resolve().parent
COLOUR = {"A": "tab:blue", "P": "tab:orange"}
WORD = {"A": "active (natural)", "P": "passive (prosthetic)"}


def joints(p: FingerParams, side: str) -> np.ndarray:
    """The three joints and the tip of one finger, mm, x-y plane, at its initial angles."""
    points = [1e3 * np.asarray(p[f"r_base_{side}"][:2])]
    angle = 0.0
    for i in range(3):
        angle += float(p[f"theta0_{side}"][i])
        step = 1e3 * float(p[f"l_x_{side}"][i]) * np.array([math.cos(angle), math.sin(angle)])
        points.append(points[-1] + step)
    return np.array(points)


def mechanism(ax, p: FingerParams) -> None:
    """The fingers, their pulleys and the string-tubes of each joint pair."""
    chains = {side: joints(p, side) for side in "AP"}
    for side, pts in chains.items():
        ax.plot(pts[:, 0], pts[:, 1], "-", color=COLOUR[side], lw=6, solid_capstyle="round", label=WORD[side])
        for i in range(3):
            r = 1e3 * float(p[f"r_pulley_{side}"][i, 0])
            ax.add_patch(pyplot().Circle(pts[i], r, fill=False, color="k", lw=1.2))
            ax.annotate(
                f"{side}{i + 1}",
                pts[i],
                xytext=(-14 if side == "A" else 4, 4 if side == "A" else -12),
                textcoords="offset points",
                fontsize=8,
            )
    for i in range(3):  # the tube of joint pair i: from the active pulley round the palm to the passive one
        a, b = chains["A"][i], chains["P"][i]
        r = 1e3 * float(p["r_pulley_A"][i, 0])
        for j, sign in enumerate((1.0, -1.0)):
            far = -(18 + 9 * i) - 3 * j
            end = -sign if not p["like"][i] else sign  # unlike: string j leaves the other side of the pulley
            xs = [a[0] + sign * r * 0.0 - r, far, far, b[0] - r]
            ys = [a[1] + sign * r, a[1] + sign * r, b[1] + end * r, b[1] + end * r]
            ax.plot(
                xs,
                ys,
                color="0.35" if j == 0 else "0.6",
                lw=1.0,
                ls="-" if j == 0 else "--",
                label=("string 1 of a pair" if j == 0 else "string 2 of a pair") if i == 0 else None,
            )
    ax.set_aspect("equal")
    ax.set(xlabel="x, mm (inertial frame)", ylabel="y, mm", title="the fingers, pulleys and string-tubes (to scale)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(-0.1, -0.12), ncol=2, fontsize=8, frameon=False)


def box(ax, xy, text, colour) -> None:
    ax.text(
        *xy,
        text,
        ha="center",
        va="center",
        fontsize=8,
        bbox=dict(boxstyle="round,pad=0.35", fc="white", ec=colour, lw=1.4),
    )


def bond(ax, a, b, shrink=14) -> None:
    """A (multi)bond from a to b (data coordinates of the box edges), a line with a half-arrow at b."""
    ax.annotate(
        "", xy=b, xytext=a, arrowprops=dict(arrowstyle="-|>", lw=1.0, color="0.3", shrinkA=shrink, shrinkB=shrink)
    )


def bond_graph(ax) -> None:
    """The object modules and their bonds: one column per finger, one row per joint."""
    ax.set_xlim(-0.6, 10)
    ax.set_ylim(0, 10.5)
    ax.axis("off")
    ax.set_title("the multibond graph's modules")
    column = {"A": 2.0, "P": 8.0}
    for side, x in column.items():
        box(ax, (x, 9.7), f"base {side}\n(fixed: Sf = 0)", COLOUR[side])
        for i in range(3):
            y = 8.1 - 2.6 * i
            box(ax, (x, y), f"TC{side}{i + 1} + RC{side}{i + 1}\ncouplings (K_t, R_t, K_r, R_r)", COLOUR[side])
            box(ax, (x, y - 1.3), f"rigid body {side}{i + 1}\nNewton-Euler (eqs 1-2)", COLOUR[side])
            bond(ax, (x, y + (1.6 if i == 0 else 1.3)), (x, y))
            bond(ax, (x, y), (x, y - 1.3))
    for i in range(3):
        y = 8.1 - 2.6 * i
        box(ax, (5.0, y), f"string-tube {i + 1}\n2 strings (K_S, R_S),\npulleys r_A, r_P", "0.3")
        bond(ax, (4.05, y), (column["A"] + 1.32, y), shrink=0)  # from box edge to box edge
        bond(ax, (5.95, y), (column["P"] - 1.32, y), shrink=0)
        box(ax, (0.0, y + 0.75), f"Se\ntau_A[{i + 1}]", "tab:green")
        bond(ax, (0.45, y + 0.6), (column["A"] - 1.32, y + 0.2), shrink=0)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=HERE / "schematic.png")
    a = ap.parse_args(argv)
    plt = pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 6.0), gridspec_kw=dict(width_ratios=(0.75, 1.5)))
    mechanism(left, FingerParams())
    bond_graph(right)
    fig.subplots_adjust(left=0.07, right=0.99, top=0.93, bottom=0.2, wspace=0.08)
    fig.savefig(a.out, dpi=110)
    plt.close(fig)
    print(a.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
