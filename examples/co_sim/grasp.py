"""Grasping, co-simulated: TorqueProfile.fmu ramps the natural finger's torques, Finger.fmu closes the prosthetic finger.

    python examples/co_sim/grasp.py [--fmus build/native] [--out results/grasp] [--step 1e-3] [--tau 1.0 0.6 0.3]
                                    [--ramp 2] [--hold 1] [--ratios 0.5 1 2] [--pinch-ramp 3] [--pinch-tau 2.2]
                                    [--K_S 1e4] [--anatomical-limits] [--no-figures]

Two scenarios, each a fixed-step fmpy co-simulation (finger_fmu.cosim) of TorqueProfile.tau[i] ->
Finger.tau_A[i], with the torques as ramps (TorqueProfile kind 3):

1. The fixed 40 mm cylinder (object = 1, the default R_O = 20 mm at r_O's start, in the passive finger's
   palm): the three torques ramp from 0 to --tau (N m, default 1.0, 0.6, 0.3: the natural finger's
   maximal MCP and PIP flexion moments, docs/grasping.md) over --ramp s and are held for --hold s.
   Writes cylinder.csv, and the figures grasp_wrap.png (the passive finger wrapping the cylinder, the
   natural finger beside it), grasp_forces.png (torques, contact and grip force over time),
   grasp_advantage.png (grip and pinch force against input torque) and grasp_work.png (input work), and
   its animation in animation/ (VRML, X3D, HTML, GIF: the cylinder, the contact forces as arrows).
2. A pinch against a plate (object = 3, normal +x through (-0.01, -0.1, 0)) with joints 2 and 3 of both
   fingers held by end stops, at each pulley ratio r_P/r_A of --ratios: tau_A[1] ramps from 0 to
   --pinch-tau / ratio over --pinch-ramp s. The torque for a 10 N and a 15 N fingertip force is read off
   a least-squares line tau(F) through the ramp (F from 5 N up), and compared with the statics of the
   lever: tau = F lever / (r_P/r_A). Writes pinch_<ratio>.csv and pinch_torques.csv, the table.

The results go to --out (default results/grasp/ of the repository, wherever the script is run from).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from finger_fmu.errors import Parser, RunError, UsageError, one_line, warn_coarse
from finger_fmu.models.finger.tables import FingerParams

ROOT = Path(__file__).resolve().parents[2]  # the repository: the default folders are its build/, results/

PINCH_FORCES = (10.0, 15.0)  # N, the fingertip forces asked for
SAME_POSE = 2e-3  # m: snapshots of the wrap whose links all stay this close are drawn as one
PLATE = (-0.01, -0.1, 0.0)  # m, a point of the pinch plate (normal +x): 10 mm beyond the passive fingertip
DEFAULTS = FingerParams()
R_A = float(DEFAULTS["r_pulley_A"][0, 0])  # m, the active pulleys (sec. 3.1.1)
TABLE = (
    "r_P/r_A",
    "F_tip_N",
    "tau_A1_Nm",
    "tau_lever_Nm",
    "deviation",
    "lever_m",
    "dtheta_A1_rad",
    "W_in_J",
    "F_S_peak_N",
)


def ramps(heights, duration: float) -> dict:
    """TorqueProfile start values: every channel a ramp (kind 3) from 0 at t = 0 to heights[i] (N m) at duration s."""
    values = {}
    for i, h in enumerate(heights, start=1):
        values.update(
            {
                f"kind[{i}]": 3,
                f"offset[{i}]": 0.0,
                f"height[{i}]": float(h),
                f"t_start[{i}]": 0.0,
                f"duration[{i}]": float(duration),
            }
        )
    return values


def cylinder_start_values(tau, ramp: float, anatomical_limits: bool = False) -> dict:
    """The fixed 40 mm cylinder (object 1 at r_O's start) and the three torque ramps; with anatomical_limits the
    end stops of all six joints at their anatomical ranges."""
    finger = {"object": 1, **({"anatomical_limits": True} if anatomical_limits else {})}
    return {"TorqueProfile": ramps(tau, ramp), "Finger": finger}


def pinch_start_values(ratio: float, tau_max: float, ramp: float) -> dict:
    """The plate pinch at pulley ratio r_P/r_A: joints 2 and 3 of both fingers held at their initial angles by end
    stops (a rigid prosthetic finger; with free distal joints one fingertip force cannot balance three joint
    torques), and tau_A[1] ramped to tau_max."""
    finger = {"object": 3, "phi_O": 0.0}
    finger.update({f"r_O[{k + 1}]": v for k, v in enumerate(PLATE)})
    finger.update({f"r_pulley_P[{i},{j}]": R_A * ratio for i in (1, 2, 3) for j in (1, 2)})
    for side in "AP":
        for i in (2, 3):
            theta0 = float(DEFAULTS[f"theta0_{side}"][i - 1])
            finger.update(
                {
                    f"stop_{side}[{i}]": True,
                    f"theta_min_{side}[{i}]": theta0,
                    f"theta_max_{side}[{i}]": theta0,
                    f"k_stop_{side}[{i}]": 100.0,
                    f"R_stop_{side}[{i}]": 0.05,
                }
            )
    return {"TorqueProfile": ramps((tau_max, 0.0, 0.0), ramp), "Finger": finger}


def col(res, name: str) -> np.ndarray:
    return np.asarray(res[name], dtype=float)


def vectors(res, name: str, i: int) -> np.ndarray:
    """Output name[i,1..3] as rows (n, 3)."""
    return np.column_stack([col(res, f"{name}[{i},{k}]") for k in (1, 2, 3)])


def lever_arm(res, k: int, normal) -> float:
    """Lever arm (m) about passive joint 1 (r_base_P) of a force along normal at the fingertip's contact point in row k."""
    arm = vectors(res, "r_c_P", 3)[k] - DEFAULTS["r_base_P"]
    return abs(float(np.cross(arm, normal)[2]))


def pinch_torques(res, ratio: float, forces=PINCH_FORCES) -> list:
    """One TABLE row per fingertip force: the torque tau_A[1] for it, from the line tau = a F + b fitted through
    the ramp's samples with F_grip >= 5 N (the quasi-static part: the fit averages out the string mode's ringing),
    the lever's statics, and at the first sample reaching F: the active joint 1's travel, the work put in and the
    largest string tension so far. NaN where the ramp did not reach F."""
    F, tau = col(res, "F_grip"), col(res, "tau_A[1]")
    use = F >= 0.5 * min(forces)
    a, b = np.polyfit(F[use], tau[use], 1) if use.sum() >= 2 else (math.nan, math.nan)
    normal = np.array([1.0, 0.0, 0.0])
    rows = []
    for f in forces:
        reached = np.flatnonzero(F >= f)
        if not reached.size:
            rows.append(dict(zip(TABLE, [ratio, f] + [math.nan] * (len(TABLE) - 2))))
            continue
        k = int(reached[0])
        lever = lever_arm(res, k, normal)
        tau_f, tau_lever = a * f + b, f * lever / ratio
        F_S = max(np.abs(col(res, f"F_S[{i},{j}]")[: k + 1]).max() for i in (1, 2, 3) for j in (1, 2))
        rows.append(
            dict(
                zip(
                    TABLE,
                    [
                        ratio,
                        f,
                        tau_f,
                        tau_lever,
                        tau_f / tau_lever - 1.0,
                        lever,
                        col(res, "theta_A[1]")[k] - col(res, "theta_A[1]")[0],
                        col(res, "W_in")[k],
                        F_S,
                    ],
                )
            )
        )
    return rows


def write_table(rows: list, path: Path) -> None:
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=TABLE)
        w.writeheader()
        w.writerows({k: f"{v:.6g}" for k, v in r.items()} for r in rows)


def cylinder_summary(res, K_S: float, limits: bool = False) -> list:
    """Lines: when and which links touch, the grip force and its ratio to tau_A[1], the natural finger's travel
    (limits: the anatomical end stops were on), the string stretch and the work."""
    t, F, tau1 = col(res, "time"), col(res, "F_grip"), col(res, "tau_A[1]")
    contact = np.column_stack([col(res, f"contact_P[{i}]") for i in (1, 2, 3)]) > 0
    first = np.flatnonzero(contact.any(axis=1))
    if not first.size:
        return ["cylinder: the passive finger never touched the cylinder"]
    k0 = int(first[0])
    slope = np.polyfit(tau1[k0:][F[k0:] > 0], F[k0:][F[k0:] > 0], 1)[0] if (F[k0:] > 0).sum() >= 2 else math.nan
    theta_A1 = col(res, "theta_A[1]")
    mcp = float(DEFAULTS["theta_max_A"][0])
    beyond = np.flatnonzero(theta_A1 > mcp)
    stretch = max(np.abs(col(res, f"e_S[{i},{j}]")).max() for i in (1, 2, 3) for j in (1, 2))
    closing_P = -sum(col(res, f"theta_P[{i}]")[-1] - col(res, f"theta_P[{i}]")[0] for i in (1, 2, 3))
    links = [str(i + 1) for i in range(3) if contact[-1, i]]
    torques = ", ".join(f"{col(res, f'tau_A[{i}]')[-1]:.3g}" for i in (1, 2, 3))
    lines = [
        f"cylinder: first contact at t = {t[k0]:.3f} s (tau_A[1] = {tau1[k0]:.3f} N m), links touching at the end: "
        f"{', '.join(links) or 'none'}",
        f"cylinder: F_grip = {F[-1]:.2f} N at tau_A = {torques} N m; F_grip / tau_A[1] = {F[-1] / tau1[-1]:.1f} N per N m (slope over the ramp {slope:.1f})",
        f"cylinder: the passive finger closed by {math.degrees(closing_P):.1f} deg; the natural finger's joint 1 "
        f"turned to {math.degrees(theta_A1.max()):.0f} deg"
        + (
            ""
            if not beyond.size
            else ", held by its anatomical end stop at 90 deg (a stiff spring: a few degrees past it)"
            if limits
            else f", past its anatomical 90 deg at tau_A[1] = {tau1[beyond[0]]:.3f} N m: the paper's soft strings "
            f"(K_S = {K_S:g} N/m) stretch and the model has no stops on it; --anatomical-limits stops it there, "
            "--K_S 1e5 keeps it within range (docs/grasping.md)"
        ),
        f"cylinder: largest string extension {1e3 * stretch:.1f} mm (K_S = {K_S:g} N/m); "
        f"W_in = {col(res, 'W_in')[-1]:.3f} J, of it stored {col(res, 'E_stored')[-1] - col(res, 'E_stored')[0]:.3f} J, "
        f"dissipated {col(res, 'E_diss')[-1]:.3f} J",
    ]
    return lines


# -- figures ----------------------------------------------------------------------------------------------------
def chain(res, side: str, k: int) -> list:
    """The three links of side 'A' or 'P' in row k as (proximal end, distal end), m, x-y plane."""
    theta = np.cumsum([col(res, f"theta_{side}[{i}]")[k] for i in (1, 2, 3)])
    out = []
    for i in range(3):
        centre = vectors(res, f"r_{side}", i + 1)[k][:2]
        e = 0.5 * DEFAULTS[f"l_x_{side}"][i] * np.array([math.cos(theta[i]), math.sin(theta[i])])
        out.append((centre - e, centre + e))
    return out


def capsule(p0, p1, rho: float, n: int = 12) -> np.ndarray:
    """Outline (m, x-y) of the capsule around the segment p0-p1 of radius rho."""
    d = np.asarray(p1) - np.asarray(p0)
    a = math.atan2(d[1], d[0])
    arc1 = [p1 + rho * np.array([math.cos(a + s), math.sin(a + s)]) for s in np.linspace(-np.pi / 2, np.pi / 2, n)]
    arc0 = [p0 + rho * np.array([math.cos(a + s), math.sin(a + s)]) for s in np.linspace(np.pi / 2, 3 * np.pi / 2, n)]
    return np.array(arc1 + arc0)


def snapshot_rows(res, ramp: float) -> list:
    """Rows of the snapshots: the passive finger closed by 0, 1/2 and all of its closing at the first contact, and the
    ramp at 1/4, 1/2 and its end, and the last row."""
    t = col(res, "time")
    closing = -sum(col(res, f"theta_P[{i}]") - col(res, f"theta_P[{i}]")[0] for i in (1, 2, 3))
    touch = np.flatnonzero(sum(col(res, f"contact_P[{i}]") for i in (1, 2, 3)) > 0)
    k0 = int(touch[0]) if touch.size else len(res) - 1
    rows = [0, int(np.argmax(closing >= 0.5 * closing[k0])), k0]
    rows += [int(np.argmin(np.abs(t - q * ramp))) for q in (0.25, 0.5, 1.0)]
    return sorted(set(rows + [len(res) - 1]))


def snapshots(res, ramp: float) -> list:
    """(row, label) of the snapshots (snapshot_rows), a run of rows whose poses stay within SAME_POSE of each other
    drawn once, at its last row."""
    t = col(res, "time")
    runs: list = []
    for k in snapshot_rows(res, ramp):
        pose = np.array([chain(res, side, k) for side in "AP"])
        if runs and np.abs(pose - runs[-1][2]).max() < SAME_POSE:
            runs[-1][1] = k
        else:
            runs.append([k, k, pose])
    return [
        (
            last,
            f"t = {t[first]:.2f} s"
            if first == last
            else f"t = {t[first]:.2f}-{t[last]:.2f} s (moves < {1e3 * SAME_POSE:g} mm)",
        )
        for first, last, _ in runs
    ]


def wrap_figure(res, ramp: float, K_S: float):
    """Snapshots of both fingers in the x-y plane, the passive one's outlines around the cylinder."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle, Polygon

    from finger_fmu import plots

    shots = snapshots(res, ramp)
    rho = min(DEFAULTS["t_y_P"][0], DEFAULTS["t_z_P"][0]) / 2
    t = col(res, "time")
    colours = [f"C{n}" for n in range(len(shots))]  # tab10: told apart where the outlines overlap
    fig = plots.figure(10, 7.0)
    ax, ax_a = fig.subplots(1, 2)
    centre = (col(res, "r_O[1]")[-1], col(res, "r_O[2]")[-1])
    ax.add_patch(Circle((1e3 * centre[0], 1e3 * centre[1]), 1e3 * float(DEFAULTS["R_O"]), color="0.75", zorder=0))
    for c, (k, _) in zip(colours, shots):
        for p0, p1 in chain(res, "P", k):
            ax.add_patch(Polygon(capsule(p0, p1, rho) * 1e3, closed=True, fill=False, ec=c, lw=1.4))
        for p0, p1 in chain(res, "A", k):
            ax_a.plot(1e3 * np.array([p0[0], p1[0]]), 1e3 * np.array([p0[1], p1[1]]), "-o", color=c, ms=3, lw=2)
    end = len(res) - 1
    F = np.array([vectors(res, "F_cn_P", i)[end] for i in (1, 2, 3)])
    pc = np.array([vectors(res, "r_c_P", i)[end] for i in (1, 2, 3)])
    touching = np.linalg.norm(F, axis=1) > 0
    scale = 15.0 / max(np.linalg.norm(F, axis=1).max(), 1e-12)  # mm per N: the largest arrow 15 mm
    ax.quiver(
        1e3 * pc[touching, 0],
        1e3 * pc[touching, 1],
        scale * F[touching, 0],
        scale * F[touching, 1],
        angles="xy",
        scale_units="xy",
        scale=1,
        color="k",
        width=0.006,
        zorder=3,
    )
    base = 1e3 * DEFAULTS["r_base_P"]
    for a in (ax, ax_a):
        a.plot(*(1e3 * DEFAULTS[f"r_base_{'P' if a is ax else 'A'}"][:2]), "ks", ms=6)
        a.set(aspect="equal", xlabel="x (mm)", ylabel="y (mm)")
        a.grid(alpha=0.3)
        a.autoscale_view()
    ax.set(title=f"passive (prosthetic) finger closing on the {2e3 * DEFAULTS['R_O']:.0f} mm cylinder")
    ax.set_xlim(min(ax.get_xlim()[0], 1e3 * (centre[0] - DEFAULTS["R_O"]) - 5), max(ax.get_xlim()[1], base[0] + 45))
    ax.set_ylim(min(ax.get_ylim()[0], 1e3 * (centre[1] - DEFAULTS["R_O"]) - 5), base[1] + 15)
    mcp = float(DEFAULTS["theta_max_A"][0])
    reach = 1e3 * DEFAULTS["l_x_A"][0]
    a_base = 1e3 * DEFAULTS["r_base_A"]
    ax_a.plot(
        [a_base[0], a_base[0] + reach * math.cos(mcp)],
        [a_base[1], a_base[1] + reach * math.sin(mcp)],
        color="0.4",
        ls="--",
        lw=1,
    )
    ax_a.set(title="natural finger at the same times")
    key = [Line2D([], [], color=c, lw=2, label=label) for c, (_, label) in zip(colours, shots)]
    key += [
        Line2D(
            [],
            [],
            color="k",
            lw=2,
            label=f"normal force on the link at t = {t[end]:.2f} s (15 mm = {15.0 / scale:.1f} N)",
        ),
        Line2D([], [], marker="s", color="k", ls="", label="joint 1 (base)"),
        Line2D(
            [], [], color="0.4", ls="--", lw=1, label=f"natural MCP's anatomical limit, {math.degrees(mcp):.0f} deg"
        ),
    ]
    fig.legend(handles=key, loc="outside lower center", ncol=3, fontsize=8)
    top = math.degrees(col(res, "theta_A[1]").max())
    fig.suptitle(
        "The natural finger's torque ramp closes the prosthetic finger around a fixed cylinder (x-y plane);\n"
        f"the strings (K_S = {K_S:g} N/m) stretch: the natural finger's joint 1 turns to {top:.0f} deg"
    )
    return fig


def forces_figure(res):
    """The natural finger's torques and the cylinder's contact forces on the passive links over time."""
    from finger_fmu import plots

    t = col(res, "time")
    fig = plots.figure(10, 6.4)
    ax_t, ax_f = fig.subplots(2, 1, sharex=True)
    for i in (1, 2, 3):
        ax_t.plot(t, col(res, f"tau_A[{i}]"), color=f"C{i - 1}", label=f"tau_A[{i}]")
        ax_f.plot(
            t, np.linalg.norm(vectors(res, "F_cn_P", i), axis=1), color=f"C{i - 1}", label=f"|F_cn_P[{i}]|, link {i}"
        )
    ax_f.plot(t, col(res, "F_grip"), color="k", lw=2.5, label="F_grip (sum of the normal forces)")
    friction = sum(np.linalg.norm(vectors(res, "F_ct_P", i), axis=1) for i in (1, 2, 3))
    ax_f.plot(t, friction, color="0.5", ls="--", label="sum of |F_ct_P| (friction)")
    ax_t.set(ylabel="torque (N m)", title="torques of the natural finger (TorqueProfile ramps)")
    ax_f.set(ylabel="force (N)", xlabel="time (s)", title="contact forces of the cylinder on the passive links")
    for a in (ax_t, ax_f):
        a.grid(alpha=0.3)
        a.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    return fig


def advantage_figure(res, pinches: dict, table: list):
    """Grip force of the cylinder and fingertip force of the pinches against tau_A[1], with the lever's statics."""
    from finger_fmu import plots

    fig = plots.figure(12, 4.8)
    ax_c, ax_p = fig.subplots(1, 2)
    tau1, F = col(res, "tau_A[1]"), col(res, "F_grip")
    ramp = np.r_[True, np.diff(tau1) > 0]
    ax_c.plot(tau1[ramp], F[ramp], color="k")
    ax_c.set(
        xlabel="tau_A[1] (N m); tau_A[2], tau_A[3] in proportion",
        ylabel="grip force F_grip (N)",
        title="40 mm cylinder: grip force over the torque ramp",
    )
    for n, (ratio, pres) in enumerate(pinches.items()):
        tp, Fp = col(pres, "tau_A[1]"), col(pres, "F_grip")
        ax_p.plot(tp, Fp, color=f"C{n}", label=f"r_P/r_A = {ratio:g}")
        rows = [r for r in table if r["r_P/r_A"] == ratio and math.isfinite(r["tau_A1_Nm"])]
        if rows:
            lever = rows[-1]["lever_m"]
            x = np.array([0.0, tp.max()])
            ax_p.plot(x, ratio * x / lever, color="k", ls=":", lw=1)
            ax_p.plot([r["tau_A1_Nm"] for r in rows], [r["F_tip_N"] for r in rows], "o", color=f"C{n}", ms=5)
    from matplotlib.lines import Line2D

    key = ax_p.get_legend_handles_labels()[0] + [
        Line2D([], [], color="k", ls=":", lw=1, label="lever statics: F = (r_P/r_A) tau_A[1] / lever"),
        Line2D([], [], color="0.3", marker="o", ls="", label="the torque for 10 N and 15 N (fit)"),
    ]
    for f in PINCH_FORCES:
        ax_p.axhline(f, color="0.6", lw=0.8)
    ax_p.set(
        xlabel="tau_A[1] (N m)", ylabel="fingertip force F_grip (N)", title="pinch on a plate, joints 2 and 3 held"
    )
    for a in (ax_c, ax_p):
        a.grid(alpha=0.3)
    ax_p.legend(handles=key, loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    fig.suptitle("Mechanical advantage of the finger-driven prosthesis")
    return fig


def work_figure(res):
    """The input work of the cylinder grasp and where it goes."""
    from finger_fmu import plots

    t = col(res, "time")
    W, S, D, K = (col(res, n) for n in ("W_in", "E_stored", "E_diss", "E_kin"))
    fig = plots.figure(10, 4.2)
    ax = fig.subplots()
    ax.plot(t, W, color="k", lw=4, alpha=0.35, label="W_in: work of the natural finger's torques")
    ax.plot(t, S - S[0], color="C0", label="stored (strings, couplings, contact pads)")
    ax.plot(t, D, color="C3", label="dissipated E_diss")
    ax.plot(t, K, color="C2", label="kinetic E_kin")
    ax.plot(t, K + S - S[0] + D, color="k", lw=1, ls="--", label="stored + dissipated + kinetic")
    ax.set(xlabel="time (s)", ylabel="energy (J)", title="input work and where it goes (cylinder grasp)")
    ax.grid(alpha=0.3)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    return fig


# -- the master -------------------------------------------------------------------------------------------------
def number(what: str, strict: bool = True):
    """argparse type of a finite number > 0 (strict) or >= 0 for the option `what`; UsageError otherwise."""

    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise UsageError(f"{what} {text}: not a number") from None
        if not (math.isfinite(value) and (value > 0 if strict else value >= 0)):
            raise UsageError(f"{what} {text}: must be a finite number {'>' if strict else '>='} 0")
        return value

    return parse


@one_line("grasp.py")
def main(argv=None):
    ap = Parser(doc=__doc__)
    ap.add_run_options(ROOT, "results/grasp", stop=False)
    ap.add_argument(
        "--tau",
        type=number("--tau", strict=False),
        nargs=3,
        default=[1.0, 0.6, 0.3],
        metavar="N_M",
        help="cylinder: the torques the ramps reach at joints 1, 2, 3, N m (default 1.0 0.6 0.3)",
    )
    ap.add_argument("--ramp", type=number("--ramp"), default=2.0, help="cylinder: ramp duration, s (default 2)")
    ap.add_argument(
        "--hold", type=number("--hold", strict=False), default=1.0, help="cylinder: then held for, s (default 1)"
    )
    ap.add_argument(
        "--ratios",
        type=number("--ratios"),
        nargs="+",
        default=[0.5, 1.0, 2.0],
        help="pinch: the pulley ratios r_P/r_A (default 0.5 1 2; the paper's is 1)",
    )
    ap.add_argument(
        "--pinch-ramp", type=number("--pinch-ramp"), default=3.0, help="pinch: ramp duration, s (default 3)"
    )
    ap.add_argument(
        "--pinch-tau",
        type=number("--pinch-tau"),
        default=2.2,
        help="pinch: tau_A[1] at the end of the ramp times r_P/r_A, N m (default 2.2: about 19 N)",
    )
    ap.add_argument(
        "--K_S",
        type=number("--K_S"),
        default=None,
        help="string stiffness of all six strings, N/m (default: the paper's 1e4)",
    )
    ap.add_argument(
        "--anatomical-limits",
        action="store_true",
        help="cylinder: end stops of all six joints at their anatomical ranges (default off, as in the paper)",
    )
    a, fmus = ap.parse_run(argv)
    for name, duration in (("--ramp", a.ramp + a.hold), ("--pinch-ramp", a.pinch_ramp)):
        if a.step > duration:
            raise UsageError(f"--step {a.step:g}: longer than the run ({name})")
    warn_coarse(a.step)
    if not a.no_figures:
        from finger_fmu.plots import pyplot

        plt = pyplot()  # a missing matplotlib is named before anything runs
    from finger_fmu import cosim
    from finger_fmu.results import write_csv

    a.out.mkdir(parents=True, exist_ok=True)
    strings = {} if a.K_S is None else {f"K_S[{i},{j}]": a.K_S for i in (1, 2, 3) for j in (1, 2)}
    runs = [("cylinder", a.ramp + a.hold, cylinder_start_values(a.tau, a.ramp, a.anatomical_limits))]
    runs += [(r, a.pinch_ramp, pinch_start_values(r, a.pinch_tau / r, a.pinch_ramp)) for r in a.ratios]
    results = {}
    try:
        with cosim.Session(fmus) as session:
            for key, stop, start in runs:
                start["Finger"].update(strings)
                results[key] = session.run(stop, a.step, start)
    except cosim.CoSimulationError as e:
        raise RunError(str(e)) from None
    cylinder = results.pop("cylinder")
    pinches = results
    write_csv(cylinder, a.out / "cylinder.csv")
    table = []
    for ratio, res in pinches.items():
        write_csv(res, a.out / f"pinch_{ratio:g}.csv")
        table += pinch_torques(res, ratio)
    write_table(table, a.out / "pinch_torques.csv")
    K_S = a.K_S or float(DEFAULTS["K_S"][0, 0])
    lines = cylinder_summary(cylinder, K_S, a.anatomical_limits)
    lines.append(
        f"pinch: the torque tau_A[1] for a fingertip force F (r_A = {1e3 * R_A:g} mm; lever statics: "
        "F lever / (r_P/r_A)):"
    )
    lines.append(
        f"{'r_P/r_A':>8} {'F (N)':>6} {'tau (N m)':>10} {'statics':>8} {'dev.':>7} {'lever (mm)':>10} "
        f"{'dtheta_A1':>10} {'W_in (J)':>9} {'F_S peak':>9}"
    )
    for r in table:
        lines.append(
            f"{r['r_P/r_A']:>8g} {r['F_tip_N']:>6g} {r['tau_A1_Nm']:>10.4f} {r['tau_lever_Nm']:>8.4f} "
            f"{100 * r['deviation']:>6.2f}% {1e3 * r['lever_m']:>10.2f} {r['dtheta_A1_rad']:>8.3f} rad "
            f"{r['W_in_J']:>9.3f} {r['F_S_peak_N']:>7.1f} N"
        )
    (a.out / "summary.txt").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"results: {a.out / 'cylinder.csv'}, {a.out / 'pinch_torques.csv'}, {a.out / 'summary.txt'}")
    if not a.no_figures:
        for name, fig in (
            ("grasp_wrap.png", wrap_figure(cylinder, a.ramp, K_S)),
            ("grasp_forces.png", forces_figure(cylinder)),
            ("grasp_advantage.png", advantage_figure(cylinder, pinches, table)),
            ("grasp_work.png", work_figure(cylinder)),
        ):
            fig.savefig(a.out / name, dpi=120)
            plt.close(fig)
            print(f"figure:  {a.out / name}")
        from finger_fmu.animation import export_all
        from finger_fmu.models.finger.tables import FingerParams

        # the cylinder grasp with the cylinder and the contact forces (arrows), keys every 20 ms, played at a quarter of real time
        params = FingerParams(object=1, **({"K_S": a.K_S} if a.K_S is not None else {}))
        for f in export_all(cylinder, a.out / "animation", params=params, rate=50.0, speed=0.25):
            print(f"animation: {f}")


if __name__ == "__main__":
    raise SystemExit(main())
