"""Real string-tubes and joints: the paper scenario with anatomical limits, pretensioned one-way strings and tube
friction, next to the paper's ideal model, co-simulated with fmpy (TorqueProfile.fmu drives Finger.fmu).

    python examples/co_sim/string_tubes.py [--step 1e-3] [--stop 5] [--fmus build/native] [--out results/string_tubes]
                                           [--scale 1] [--T0 0.05] [--mu 0.15] [--wrap 1.5708] [--no-figures]

The settings (docs/string_tubes.md, "Examples"):
- torques: the paper's eqs 7-9 times --scale (default 1, the paper's own, so that the ideal run is the
  paper's scenario; 10 makes every joint reach its stops, at about three times the integrator's work);
- anatomical_limits: the end stops of all six joints at the AAOS ranges (MCP -45..90 deg, PIP 0..100 deg,
  DIP 0..90 deg; the passive finger mirrored);
- one_way strings with the pretension T0_S = --T0 (default 0.05 N): a pair stays taut while its string
  torque is below 2 r T0_S = 0.5 mN m, between the paper's peak torques of joint 1 (1 mN m) and joint 2
  (0.25 mN m), so pair 1 goes slack where it pulls hardest and pairs 2 and 3 stay taut;
- tube friction mu_S = --mu (default 0.15) over the wrap angle wrap_S = --wrap (default pi/2, a quarter turn
  of tube bend and pulley wrap): e^(-0.15 pi/2) = 0.79, the 79 % transmission Li Xin et al. measured on
  on-body Bowden cables.

Writes into --out: result.csv (the real model, every input and output of the Finger), ideal.csv (the paper's
ideal model), angles.png (joint angles against the ideal model, with the anatomical ranges), tensions.png
(string tensions at both ends, slack intervals shaded), efficiency.png (the transmission efficiency eta_S)
and the animation of the real run (finger.wrl, finger.x3d, finger.html, finger.gif: slack strings grey,
joints at a stop red).  Prints the ranges of motion, slack fractions and tube efficiencies.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from finger_fmu.errors import Parser, RunError, UsageError, check_run, one_line, warn_coarse

ROOT = Path(__file__).resolve().parents[2]  # the repository: the default folders are its build/, results/

AMPLITUDES = (0.001, 0.00025, 0.00005)  # N m, eqs 7-9 (TorqueProfile's defaults)
JOINTS = (1, 2, 3)
SIDES = (("A", "active (natural)"), ("P", "passive (prosthetic)"))


def real_parameters(T0: float, mu: float, wrap: float) -> dict:
    """The Finger's parameters of the real run, by name (arrays broadcast to every element)."""
    return {"anatomical_limits": True, "one_way": True, "T0_S": T0, "mu_S": mu, "wrap_S": wrap}


def run_label(T0: float, mu: float, wrap: float, scale: float) -> str:
    """The real run's settings in words, for the figures' legends."""
    label = f"anatomical limits, one-way strings, T0_S = {T0:g} N, mu_S = {mu:g}, wrap_S = {wrap:.3g} rad"
    return label + (f", {scale:g} x the paper's torques" if scale != 1.0 else "")


def start_values(parameters: dict) -> dict:
    """{FMI variable: value} of parameters given by name, an array name set on all its elements."""
    from finger_fmu.models.finger.tables import SPECS, FingerParams
    from finger_fmu.models.variables import element_names

    p = FingerParams(**parameters)
    return {
        element: value.item()
        for name in parameters
        for element, value in zip(element_names(SPECS[name]), p[name].ravel())
    }


def torques(scale: float) -> dict:
    return {f"amplitude[{i}]": scale * a for i, a in zip(JOINTS, AMPLITUDES)}


def co_simulate(fmus: dict, stop: float, step: float, scale: float, parameters: dict, progress=None) -> tuple:
    """(real, ideal): the two runs of one cosim.Session, structured arrays of the Finger's inputs and outputs."""
    from finger_fmu import cosim

    with cosim.Session(fmus) as session:
        runs = []
        for finger in (start_values(parameters), {}):
            runs.append(session.run(stop, step, {"TorqueProfile": torques(scale), "Finger": finger}, progress=progress))
        return tuple(runs)


def _col(res, name) -> np.ndarray:
    return np.asarray(res[name], dtype=float)


def _shade(ax, t, where, colour, alpha=0.18):
    """Shade the time intervals where `where` (bool per row) holds."""
    return ax.fill_between(
        t, 0, 1, where=where, transform=ax.get_xaxis_transform(), color=colour, alpha=alpha, linewidth=0, step="mid"
    )


def angles_figure(real, ideal, label: str):
    """Joint angles of both fingers against the ideal model, one panel per joint and finger, with the anatomical
    range shaded."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    from finger_fmu import plots
    from finger_fmu.models.finger.tables import FingerParams

    p = FingerParams()
    fig = plots.figure(12, 7.5)
    axes = fig.subplots(3, 2, sharex=True)
    t = _col(real, "time")
    for col, (side, word) in enumerate(SIDES):
        for row, i in enumerate(JOINTS):
            ax = axes[row, col]
            lo, hi = np.degrees([p[f"theta_min_{side}"][i - 1], p[f"theta_max_{side}"][i - 1]])
            ax.axhspan(lo, hi, color="tab:green", alpha=0.12, linewidth=0)
            ax.plot(t, np.degrees(_col(ideal, f"theta_{side}[{i}]")), "--", color="0.45", lw=1.2)
            ax.plot(t, np.degrees(_col(real, f"theta_{side}[{i}]")), "-", color=f"C{row}", lw=1.6)
            at_stop = _col(real, f"tau_stop_{side}[{i}]") != 0.0
            ax.plot(t[at_stop], np.degrees(_col(real, f"theta_{side}[{i}]"))[at_stop], "|", color="tab:red", ms=5)
            ax.set(title=f"{word} joint {i}", ylabel="angle (deg)")
            ax.grid(alpha=0.3)
        axes[-1, col].set_xlabel("time (s)")
    key = [
        Line2D([], [], color="C0", lw=1.6, label=label.replace(", ", ",\n")),
        Line2D([], [], color="0.45", ls="--", label="ideal (the paper's)"),
        Line2D([], [], color="tab:red", ls="", marker="|", label="at an end stop"),
        Patch(color="tab:green", alpha=0.25, label="anatomical range\n(AAOS 1965)"),
    ]
    fig.legend(handles=key, loc="outside right upper", fontsize=8)
    fig.suptitle("Joint angles: real string-tubes and joints against the ideal model (colour: joint)")
    return fig


def tensions_figure(real, label: str):
    """Both strings' tension at the active and the passive end, per joint pair, the slack intervals shaded."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    from finger_fmu import plots

    fig = plots.figure(12, 7.5)
    axes = fig.subplots(3, 1, sharex=True)
    t = _col(real, "time")
    colours = ("C0", "C3")
    for ax, i in zip(axes, JOINTS):
        for j, c in zip((1, 2), colours):
            _shade(ax, t, _col(real, f"taut_S[{i},{j}]") == 0.0, c)
            ax.plot(t, 1e3 * _col(real, f"F_S[{i},{j}]"), "-", color=c, lw=1.4)
            ax.plot(t, 1e3 * _col(real, f"F_S_P[{i},{j}]"), ":", color=c, lw=1.4)
        slack = [100 * np.mean(_col(real, f"taut_S[{i},{j}]") == 0.0) for j in (1, 2)]
        ax.set(
            title=f"joint pair {i}: string 1 slack {slack[0]:.0f} %, string 2 slack {slack[1]:.0f} % of the time",
            ylabel="tension (mN)",
        )
        ax.set_ylim(bottom=0.0)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    key = []
    for j, c in zip((1, 2), colours):
        key += [
            Line2D([], [], color=c, label=f"string {j}, active end F_S"),
            Line2D([], [], color=c, ls=":", label=f"string {j}, passive end F_S_P"),
            Patch(color=c, alpha=0.3, label=f"string {j} slack"),
        ]
    fig.legend(handles=key, loc="outside right upper", fontsize=8, title=label.replace(", ", ",\n"), title_fontsize=8)
    fig.suptitle("String tensions at both ends of the tubes, slack intervals shaded")
    return fig


def efficiency_figure(real, mu: float, wrap: float):
    """eta_S of each joint pair over time, the capstan value e^(-mu wrap), and each pair's work efficiency."""
    from matplotlib.lines import Line2D

    from finger_fmu import plots
    from finger_fmu.sweep.metrics import tube_efficiency

    fig = plots.figure(12, 6.5)
    axes = fig.subplots(3, 1, sharex=True, sharey=True)
    t = _col(real, "time")
    capstan = math.exp(-mu * wrap)
    for ax, i in zip(axes, JOINTS):
        ax.axhline(capstan, color="k", lw=0.8, ls="--", zorder=3)  # over eta_S, which lies on it while taut
        ax.plot(t, _col(real, f"eta_S[{i}]"), color=f"C{i - 1}", lw=1.4)
        ax.set(
            title=f"joint pair {i}: work efficiency of both its tubes over the run {tube_efficiency(real, i):.0%} "
            "(the friction of the slacker string included)",
            ylabel="eta_S",
        )
        ax.grid(alpha=0.3)
    axes[0].set_ylim(min(0.7, capstan - 0.05), 1.02)
    axes[-1].set_xlabel("time (s)")
    key = [Line2D([], [], color=f"C{i - 1}", label=f"eta_S[{i}]") for i in JOINTS]
    key.append(
        Line2D(
            [],
            [],
            color="k",
            lw=0.8,
            ls="--",
            label=f"capstan law e^(-mu_S wrap_S)\n= {capstan:.3f} (mu_S = {mu:g},\nwrap_S = {wrap:.3g} rad)",
        )
    )
    fig.legend(handles=key, loc="outside right upper", fontsize=8)
    fig.suptitle("Transmission efficiency: the tension ratio along the tube of each pair's tauter string")
    return fig


def summary(real, ideal) -> list:
    """Lines: ranges of motion (real, ideal), slack fractions, tube efficiencies, friction's share, cost."""
    from finger_fmu.sweep.metrics import range_of_motion, slack_fraction, tube_efficiency

    lines = []
    for i in JOINTS:
        rom = [math.degrees(range_of_motion(r, "P", i)) for r in (real, ideal)]
        lines.append(
            f"joint pair {i}: passive range of motion {rom[0]:6.1f} deg (ideal {rom[1]:6.1f} deg), "
            f"a string slack {slack_fraction(real, i):4.0%} of the time, tube efficiency "
            f"{tube_efficiency(real, i):4.0%}"
        )
    lines.append(
        f"energy: {1e3 * real['W_in'][-1]:.4g} mJ put in, {1e3 * real['E_fric'][-1]:.4g} mJ dissipated by "
        f"tube friction, {1e3 * real['E_diss'][-1]:.4g} mJ in all (ideal: {1e3 * ideal['W_in'][-1]:.4g} mJ "
        f"put in)"
    )
    lines.append(
        f"integrator: {real['n_steps'][-1]:.0f} steps, {real['n_rejected'][-1]:.0f} rejected "
        f"(ideal: {ideal['n_steps'][-1]:.0f}, {ideal['n_rejected'][-1]:.0f})"
    )
    return lines


@one_line("string_tubes.py")
def main(argv=None):
    ap = Parser(doc=__doc__)
    ap.add_run_options(ROOT, "results/string_tubes")
    ap.add_argument("--scale", type=float, default=1.0, help="the paper's torques times this (default 1)")
    ap.add_argument("--T0", type=float, default=0.05, help="pretension T0_S of every string, N (default 0.05)")
    ap.add_argument("--mu", type=float, default=0.15, help="tube friction coefficient mu_S (default 0.15)")
    ap.add_argument("--wrap", type=float, default=math.pi / 2, help="wrap angle wrap_S, rad (default pi/2)")
    a, fmus = ap.parse_run(argv)
    check_run(a.stop, a.step)
    parameters = real_parameters(a.T0, a.mu, a.wrap)
    from finger_fmu.models.finger.tables import FingerParams

    refused = FingerParams(**parameters).problems()
    if refused:
        raise UsageError(f"the Finger refuses {refused[0]}")
    warn_coarse(a.step)
    from finger_fmu import cosim, results
    from finger_fmu.progress import ProgressBar

    bar = ProgressBar("co-simulation", 2 * a.stop, " s")
    done = [0.0]

    def progress(t):
        bar(done[0] + t)
        if t >= a.stop:
            done[0] += a.stop

    try:
        real, ideal = co_simulate(fmus, a.stop, a.step, a.scale, parameters, progress)
    except cosim.CoSimulationError as e:
        raise RunError(str(e)) from None
    finally:
        bar.done()
    a.out.mkdir(parents=True, exist_ok=True)
    written = [a.out / "result.csv", a.out / "ideal.csv"]
    results.write_csv(real, written[0])
    results.write_csv(ideal, written[1])
    if not a.no_figures:
        from finger_fmu import animation
        from finger_fmu.plots import pyplot

        label = run_label(a.T0, a.mu, a.wrap, a.scale)
        for name, fig in (
            ("angles.png", angles_figure(real, ideal, label)),
            ("tensions.png", tensions_figure(real, label)),
            ("efficiency.png", efficiency_figure(real, a.mu, a.wrap)),
        ):
            fig.savefig(a.out / name, dpi=110)
            pyplot().close(fig)
            written.append(a.out / name)
        written += animation.export_all(real, a.out, params=FingerParams(**parameters))
    print(f"co-simulated {a.stop:g} s twice (real and ideal) at a communication step of {a.step:g} s")
    for line in summary(real, ideal):
        print(line)
    for path in written:
        print(f"wrote {path}")


if __name__ == "__main__":
    raise SystemExit(main())
