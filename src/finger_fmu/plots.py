"""The paper's figures (9-11) and the bookkeeping plots, from a result (never the model).

A result is a structured array with the finger's variable names (as written by
results.write_csv or `fmpy simulate`).  Needs the 'plot' extra (matplotlib).

Every figure is laid out by matplotlib's constrained layout (figure: its title centred over the panels), keeps
its legends outside the axes, gives each kind of quantity one unit prefix, and draws the active (natural) and the
passive (prosthetic) finger in panels of their own wherever their curves would lie on top of each other.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any

import numpy as np

SIDES = (("A", "active (natural)"), ("P", "passive (prosthetic)"))
PREFIXES = ((1e-12, "p"), (1e-9, "n"), (1e-6, "µ"), (1e-3, "m"), (1.0, ""))


def pyplot():
    """matplotlib.pyplot on the non-interactive Agg backend (files only)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _col(res, name):
    return np.asarray(res[name], dtype=float)


@functools.cache
def _title_over_panels():
    """The class of constrained layout that then centres the figure's title over its axes (a legend beside them
    would pull a title centred over the whole figure off the panels)."""
    from matplotlib.layout_engine import ConstrainedLayoutEngine

    class TitleOverPanels(ConstrainedLayoutEngine):
        def execute(self, fig):
            super().execute(fig)
            if fig._suptitle is not None and fig.axes:
                boxes = [ax.get_position() for ax in fig.axes]
                fig._suptitle.set_x(0.5 * (min(b.x0 for b in boxes) + max(b.x1 for b in boxes)))

    return TitleOverPanels


def figure(width: float, height: float):
    """A width x height inch figure in constrained layout, its title (suptitle) centred over its panels."""
    return pyplot().figure(figsize=(width, height), layout=_title_over_panels()())


def _prefix(values: np.ndarray, unit: str):
    """The largest SI prefix (p .. none) that keeps the peak of values at or above 1: (scale, 'µJ')."""
    finite = np.abs(values[np.isfinite(values)])
    peak = float(finite.max()) if finite.size else 0.0
    return next(((s, f"{p}{unit}") for s, p in reversed(PREFIXES) if peak >= s), (PREFIXES[0][0], f"p{unit}"))


def _key(fig, handles):
    """One legend for the whole figure, right of every panel."""
    fig.legend(handles=handles, loc="outside right upper", fontsize=8)


def _colour_key(what: str, n=3):
    """Legend handles: colour Ci is `what` i+1 (link or joint)."""
    from matplotlib.lines import Line2D

    return [Line2D([], [], color=f"C{i}", label=f"{what} {i + 1}") for i in range(n)]


def fig9_centres_of_mass(res):
    """Left: both fingers' centre-of-mass paths in the x-y plane; right: x and y over time, one row per finger."""
    from matplotlib.lines import Line2D

    t = _col(res, "time")
    fig = figure(14, 6.2)
    grid = fig.add_gridspec(2, 3, width_ratios=(1.0, 1.2, 1.2))
    path_ax = fig.add_subplot(grid[:, 0])
    time_ax: dict[tuple[str, str], Any] = {}  # matplotlib Axes
    for row, (side, label) in enumerate(SIDES):
        for col, k in ((1, "x"), (2, "y")):
            ax = fig.add_subplot(grid[row, col], sharex=time_ax.get(("A", "x")))
            ax.set(title=f"{label}: {k} of the centre of mass", ylabel=f"{k} (mm)")
            ax.grid(alpha=0.3)
            time_ax[side, k] = ax
    for (side, _label), ls in zip(SIDES, ("-", "--")):
        for i in range(3):
            x, y = (1e3 * _col(res, f"r_{side}[{i + 1},{k}]") for k in (1, 2))
            path_ax.plot(x, y, ls, color=f"C{i}")
            path_ax.plot(x[:1], y[:1], "o", color=f"C{i}")
            time_ax[side, "x"].plot(t, x, color=f"C{i}")
            time_ax[side, "y"].plot(t, y, color=f"C{i}")
    low = min(time_ax[s, "x"].get_ylim()[0] for s, _ in SIDES)  # x of both fingers on one scale
    high = max(time_ax[s, "x"].get_ylim()[1] for s, _ in SIDES)
    for s, _ in SIDES:
        time_ax[s, "x"].set_ylim(low, high)
    for k in ("x", "y"):
        time_ax["P", k].set_xlabel("time (s)")
    path_ax.set(title="paths in the x-y plane", xlabel="x (mm)", ylabel="y (mm)", aspect="equal")
    path_ax.grid(alpha=0.3)
    _key(
        fig,
        _colour_key("link")
        + [
            Line2D([], [], color="k", ls="-", label="active (path)"),
            Line2D([], [], color="k", ls="--", label="passive (path)"),
            Line2D([], [], color="k", ls="", marker="o", label="start"),
        ],
    )
    fig.suptitle("Fig. 9: centre of mass of the three links, active and passive finger")
    return fig


def _time_panels(res, rows, title: str, key, width=10.0, height_per_row=2.6):
    """Panels stacked over one time axis; rows: (panel title, ylabel, series), series: (column, scale, style, Ci)."""
    t = _col(res, "time")
    fig = figure(width, 1.2 + height_per_row * len(rows))
    axes = fig.subplots(len(rows), 1, sharex=True, sharey=True, squeeze=False)[:, 0]
    for ax, (panel, ylabel, series) in zip(axes, rows):
        for column, scale, ls, c in series:
            ax.plot(t, scale(_col(res, column)), ls, color=f"C{c}")
        ax.set(title=panel, ylabel=ylabel)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    _key(fig, key)
    fig.suptitle(title)
    return fig


def fig10_string_extensions(res):
    """e_S of both strings of each joint pair over time (string 2 mirrors string 1 for equal radii)."""
    from matplotlib.lines import Line2D

    micro = lambda v: 1e6 * v  # noqa: E731
    series = [(f"e_S[{i + 1},{j}]", micro, ls, i) for i in range(3) for j, ls in ((1, "-"), (2, "--"))]
    key = _colour_key("joint pair") + [
        Line2D([], [], color="k", ls=ls, label=f"string {j}") for j, ls in ((1, "-"), (2, "--"))
    ]
    return _time_panels(
        res, [("", "extension e_S (µm)", series)], "Fig. 10: extension in the string-tubes", key, height_per_row=3.6
    )


def fig11_joint_angles(res):
    """The joint angles over time, one panel per finger (unlike pairs mirror each other)."""
    rows = [
        (f"{label} joints", f"theta_{side} (deg)", [(f"theta_{side}[{i + 1}]", np.degrees, "-", i) for i in range(3)])
        for side, label in SIDES
    ]
    return _time_panels(
        res, rows, "Fig. 11: angular trajectories of the active and passive joints", _colour_key("joint")
    )


def input_torques(res):
    """tau_A over time (eqs 7-9 in the paper scenario)."""
    from matplotlib.lines import Line2D

    milli = lambda v: 1e3 * v  # noqa: E731
    series = [(f"tau_A[{i + 1}]", milli, "-", i) for i in range(3)]
    key = [Line2D([], [], color=f"C{i}", label=f"tau_A[{i + 1}] (eq. {7 + i})") for i in range(3)]
    return _time_panels(
        res, [("", "torque (mN m)", series)], "Torques applied at the active joints", key, height_per_row=3.6
    )


def joint_reactions(res):
    """Joint reaction force and string-tube torque per joint; one row per finger (they nearly coincide)."""
    t = _col(res, "time")
    fig = figure(13, 6.2)
    axes = fig.subplots(2, 2, sharex=True, sharey="col")
    for row, (side, label) in enumerate(SIDES):
        for i in range(3):
            F = np.linalg.norm([_col(res, f"F_J_{side}[{i + 1},{k}]") for k in (1, 2, 3)], axis=0)
            axes[row, 0].plot(t, 1e3 * F, color=f"C{i}")
            axes[row, 1].plot(t, 1e3 * _col(res, f"tau_S_{side}[{i + 1}]"), color=f"C{i}")
        axes[row, 0].set(title=f"{label}: joint reaction |F_J_{side}|", ylabel="force (mN)")
        axes[row, 1].set(title=f"{label}: string-tube torque tau_S_{side}", ylabel="torque (mN m)")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("time (s)")
    _key(fig, _colour_key("joint"))
    fig.suptitle("Joint reactions (translational couplings) and string-tube torques")
    return fig


def power_bookkeeping(res):
    """The bond graph's power and energy: what goes in, where it goes, and the balance residual on its own axis."""
    t = _col(res, "time")
    W, K, S, D = (_col(res, n) for n in ("W_in", "E_kin", "E_stored", "E_diss"))
    dS = S - S[0]
    residual = W - K - dS - D
    fig = figure(15, 6.2)
    grid = fig.add_gridspec(2, 3)
    ax = {
        name: fig.add_subplot(grid[cell])
        for name, cell in (
            ("P_in", (0, 0)),
            ("P_diss", (0, 1)),
            ("W", (1, 0)),
            ("small", (1, 1)),
            ("residual", (slice(None), 2)),
        )
    }
    P_in, P_diss = _col(res, "P_in"), _col(res, "P_diss")
    scale, unit = _prefix(np.concatenate([P_in, P_diss]), "W")  # one prefix for both powers, one for every energy
    for name, values, title, c in (
        ("P_in", P_in, "input power P_in", "C0"),
        ("P_diss", P_diss, "dissipated power P_diss", "C3"),
    ):
        ax[name].plot(t, values / scale, color=c)
        ax[name].set(title=title, ylabel=f"power ({unit})")
    scale, unit = _prefix(np.concatenate([W, K, dS, D, residual]), "J")
    ax["W"].plot(t, W / scale, color="0.75", lw=5, label="work in W_in")
    ax["W"].plot(t, K / scale, color="C1", label="kinetic E_kin")
    ax["W"].set(title="work in, and the kinetic energy it became")
    ax["small"].plot(t, dS / scale, color="C2", label="stored E_stored - E_stored(0)")
    ax["small"].plot(t, D / scale, color="C3", label="dissipated E_diss")
    ax["small"].set(title="stored and dissipated energy")
    ax["residual"].plot(t, residual / scale, color="k")
    ax["residual"].ticklabel_format(axis="y", style="sci", scilimits=(-2, 3), useMathText=True)
    relative = np.nanmax(np.abs(residual)) / max(abs(D[-1]), 1e-300)
    ax["residual"].set(
        title=f"balance residual W_in - E_kin - ΔE_stored - E_diss\n(largest: {relative:.1e} of the final E_diss)"
    )
    for name in ("W", "small", "residual"):
        ax[name].set_ylabel(f"energy ({unit})")
    for name in ("W", "small"):
        ax[name].legend(loc="upper left", bbox_to_anchor=(0.0, -0.22), ncol=2, fontsize=8, borderaxespad=0.0)
    for a in ax.values():
        a.grid(alpha=0.3)
        a.set_xlabel("time (s)")
    fig.suptitle("Power and energy bookkeeping of the bond graph")
    return fig


ALL = (
    ("fig09_centres_of_mass.png", fig9_centres_of_mass),
    ("fig10_string_extensions.png", fig10_string_extensions),
    ("fig11_joint_angles.png", fig11_joint_angles),
    ("input_torques.png", input_torques),
    ("joint_reactions.png", joint_reactions),
    ("power_bookkeeping.png", power_bookkeeping),
)


def plot_all(res, folder: Path) -> list:
    """Write every figure of ALL into folder as PNG (120 dpi); returns the paths."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, draw in ALL:
        fig = draw(res)
        fig.savefig(folder / name, dpi=120)
        pyplot().close(fig)
        paths.append(folder / name)
    return paths
