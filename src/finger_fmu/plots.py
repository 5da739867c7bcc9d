"""The paper's figures (9-11) and the bookkeeping plots, from a result (never the model).

A result is a structured array with the finger's variable names (as written by
cosim.write_csv or `fmpy simulate`).  Needs the 'plot' extra (matplotlib).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

SIDES = (("A", "active (natural)", "-"), ("P", "passive (prosthetic)", "--"))


def pyplot():
    """matplotlib.pyplot on the non-interactive Agg backend (files only)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _col(res, name):
    return np.asarray(res[name], dtype=float)


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    pyplot().close(fig)
    return path


def fig9_centres_of_mass(res, path: Path) -> Path:
    plt = pyplot()
    t = _col(res, "time")
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for side, label, ls in SIDES:
        for i in range(3):
            x, y = _col(res, f"r_{side}[{i + 1},1]"), _col(res, f"r_{side}[{i + 1},2]")
            c = f"C{i}"
            ax[0].plot(1e3 * x, 1e3 * y, ls, color=c)
            ax[0].plot(1e3 * x[:1], 1e3 * y[:1], "o", color=c)
            ax[1].plot(t, 1e3 * x, ls, color=c, label=f"{label} link {i + 1}")
            ax[2].plot(t, 1e3 * y, ls, color=c, label=f"{label} link {i + 1}")
    ax[0].set(title="Centre-of-mass paths (o: start; solid active, dashed passive)", xlabel="x (mm)", ylabel="y (mm)", aspect="equal")
    ax[1].set(title="Centre of mass, x", xlabel="time (s)", ylabel="x (mm)")
    ax[2].set(title="Centre of mass, y", xlabel="time (s)", ylabel="y (mm)")
    ax[2].legend(fontsize=7, ncol=2)
    fig.suptitle("Fig. 9: position of the centre of mass of the three links, active and passive side")
    return _save(fig, path)


def _time_plot(res, path: Path, series, title: str, ylabel: str, ncol=2) -> Path:
    """One panel over time; series: (column, scale, line style, colour index, label)."""
    plt = pyplot()
    t = _col(res, "time")
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for column, scale, ls, c, label in series:
        ax.plot(t, scale(_col(res, column)), ls, color=f"C{c}", label=label)
    ax.set(title=title, xlabel="time (s)", ylabel=ylabel)
    ax.legend(fontsize=8, ncol=ncol)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def fig10_string_extensions(res, path: Path) -> Path:
    micro = lambda v: 1e6 * v  # noqa: E731
    series = [(f"e_S[{i + 1},{j}]", micro, ls, i, f"joint pair {i + 1}, string {j}")
              for i in range(3) for j, ls in ((1, "-"), (2, "--"))]
    return _time_plot(res, path, series, "Fig. 10: extension in the string-tubes", "extension e_S (µm)", ncol=3)


def fig11_joint_angles(res, path: Path) -> Path:
    series = [(f"theta_{side}[{i + 1}]", np.degrees, ls, i, f"{label} joint {i + 1}")
              for side, label, ls in SIDES for i in range(3)]
    return _time_plot(res, path, series, "Fig. 11: angular trajectories of the active and passive joints",
                      "joint angle theta (deg)")


def input_torques(res, path: Path) -> Path:
    milli = lambda v: 1e3 * v  # noqa: E731
    series = [(f"tau_A[{i + 1}]", milli, "-", i, f"tau_A[{i + 1}] (eq. {7 + i})") for i in range(3)]
    return _time_plot(res, path, series, "Torques applied at the active joints", "torque (mN m)", ncol=1)


def joint_reactions(res, path: Path) -> Path:
    plt = pyplot()
    t = _col(res, "time")
    fig, ax = plt.subplots(1, 2, figsize=(13, 4.5))
    for side, label, ls in SIDES:
        for i in range(3):
            F = np.linalg.norm([_col(res, f"F_J_{side}[{i + 1},{k}]") for k in (1, 2, 3)], axis=0)
            ax[0].plot(t, 1e3 * F, ls, color=f"C{i}", label=f"{label} joint {i + 1}")
            ax[1].plot(t, 1e3 * _col(res, f"tau_S_{side}[{i + 1}]"), ls, color=f"C{i}",
                       label=f"{label} joint {i + 1}")
    ax[0].set(title="Joint reaction force |F_J| (translational coupling)", xlabel="time (s)", ylabel="force (mN)")
    ax[1].set(title="String-tube torque about each joint", xlabel="time (s)", ylabel="torque (mN m)")
    for a in ax:
        a.legend(fontsize=7, ncol=2)
        a.grid(alpha=0.3)
    return _save(fig, path)


def power_bookkeeping(res, path: Path) -> Path:
    plt = pyplot()
    t = _col(res, "time")
    W, K, S, D = (_col(res, n) for n in ("W_in", "E_kin", "E_stored", "E_diss"))
    fig, ax = plt.subplots(1, 2, figsize=(13, 4.5))
    ax[0].plot(t, 1e3 * _col(res, "P_in"), label="input power P_in")
    ax[0].plot(t, 1e3 * _col(res, "P_diss"), label="dissipated power P_diss")
    ax[0].plot(t[1:], 1e3 * np.diff(K + S) / np.diff(t), label="d(E_kin + E_stored)/dt")
    ax[0].set(title="Power of the bond graph", xlabel="time (s)", ylabel="power (mW)")
    ax[1].plot(t, 1e6 * W, label="work in W_in")
    ax[1].plot(t, 1e6 * K, label="kinetic E_kin")
    ax[1].plot(t, 1e6 * (S - S[0]), label="stored E_stored")
    ax[1].plot(t, 1e6 * D, label="dissipated E_diss")
    ax[1].plot(t, 1e6 * (W - K - (S - S[0]) - D), "k:", label="balance W_in - E_kin - E_stored - E_diss")
    ax[1].set(title="Energy", xlabel="time (s)", ylabel="energy (µJ)")
    for a in ax:
        a.legend(fontsize=8)
        a.grid(alpha=0.3)
    return _save(fig, path)


ALL = (("fig09_centres_of_mass.png", fig9_centres_of_mass), ("fig10_string_extensions.png", fig10_string_extensions),
       ("fig11_joint_angles.png", fig11_joint_angles), ("input_torques.png", input_torques),
       ("joint_reactions.png", joint_reactions), ("power_bookkeeping.png", power_bookkeeping))


def plot_all(res, folder: Path) -> list:
    """Write every figure into folder; returns the paths."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    return [fn(res, folder / name) for name, fn in ALL]
