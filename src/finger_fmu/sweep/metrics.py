"""Per-case metrics of a co-simulation result (a structured array of cosim.Session.run)."""

from __future__ import annotations

import numpy as np

JOINTS = (1, 2, 3)

# column, unit, meaning
METRICS = tuple(
    [
        (f"theta_{s}_end[{i}]", "rad", f"angle of {w} joint i at the end")
        for s, w in (("A", "active"), ("P", "passive"))
        for i in JOINTS
    ]
    + [
        (
            f"ratio_P_A[{i}]",
            "1",
            "passive over active angle change of joint i, start to end (NaN if the active joint did not move)",
        )
        for i in JOINTS
    ]
    + [
        ("F_S_peak", "N", "largest |F_S[i,j]| over time, joint pairs and strings"),
        ("F_J_A_peak", "N", "largest |F_J_A[i,:]| (Euclidean) over time and active joints"),
        ("F_J_P_peak", "N", "largest |F_J_P[i,:]| (Euclidean) over time and passive joints"),
        ("F_J_peak", "N", "largest joint reaction |F_J| over time and all six joints"),
        ("W_in_end", "J", "work put in by the torques at the end"),
        ("E_diss_end", "J", "energy dissipated at the end"),
    ]
    + [
        (
            f"eta_tube[{i}]",
            "1",
            "work efficiency of the string-tubes of joint pair i: the work that leaves them over "
            "the work that enters them (tube_efficiency; NaN if they carried none)",
        )
        for i in JOINTS
    ]
    + [(f"rom_P[{i}]", "rad", "range of motion of passive joint i: largest minus smallest angle") for i in JOINTS]
    + [(f"slack_S[{i}]", "1", "fraction of the run during which a string of joint pair i is slack") for i in JOINTS]
)


def metrics(result: np.ndarray) -> dict:
    """{column of METRICS: value} of one result."""
    out = {}
    for side in "AP":
        for i in JOINTS:
            out[f"theta_{side}_end[{i}]"] = float(result[f"theta_{side}[{i}]"][-1])
    for i in JOINTS:
        d_a = result[f"theta_A[{i}]"][-1] - result[f"theta_A[{i}]"][0]
        d_p = result[f"theta_P[{i}]"][-1] - result[f"theta_P[{i}]"][0]
        out[f"ratio_P_A[{i}]"] = float(d_p / d_a) if d_a != 0.0 else float("nan")
    out["F_S_peak"] = float(max(np.abs(result[f"F_S[{i},{j}]"]).max() for i in JOINTS for j in (1, 2)))
    for side in "AP":
        out[f"F_J_{side}_peak"] = float(
            max(np.sqrt(sum(result[f"F_J_{side}[{i},{k}]"] ** 2 for k in (1, 2, 3))).max() for i in JOINTS)
        )
    out["F_J_peak"] = max(out["F_J_A_peak"], out["F_J_P_peak"])
    out["W_in_end"] = float(result["W_in"][-1])
    out["E_diss_end"] = float(result["E_diss"][-1])
    out.update(string_tube_metrics(result))
    out.update(grasp_metrics(result))
    return out


# -- the real string-tubes (docs/string_tubes.md): efficiency, range of motion, slack -------------------------


def _weights(time) -> np.ndarray:
    """Trapezoidal quadrature weights (s) of the rows of a result."""
    dt = np.diff(np.asarray(time, dtype=float))
    return np.concatenate([dt, [0.0]]) / 2 + np.concatenate([[0.0], dt]) / 2


def tube_efficiency(result, i: int) -> float:
    """Work efficiency of the two string-tubes of joint pair i over a result: work out of the tubes / work in.

    The tubes take power c r_P θ̇_P ΔF at their active ends and give c r_P θ̇_P ΔF_P at their passive ends
    (ΔF = F_S[i,1] - F_S[i,2], ΔF_P the same of F_S_P; string_tube.h), the difference being the friction
    power, >= 0.  Power enters where the active end pulls in (or the passive end drives back) and leaves at
    the other end; where both ends feed power in (friction of pretensioned strings) nothing leaves.  The
    common factor r_P cancels in the ratio, and the sign of c is the one that makes the friction power
    positive, so only outputs are needed.  1 without friction; e^(-mu θ_wrap) for a pull through a tube at
    a slip speed well above v_eps_S; NaN if the tubes carried no power.
    """
    w = _weights(result["time"])
    rate = np.asarray(result[f"dtheta_P[{i}]"], dtype=float)
    a = rate * (result[f"F_S[{i},1]"] - result[f"F_S[{i},2]"])  # the active end's power / (c r_P)
    b = rate * (result[f"F_S_P[{i},1]"] - result[f"F_S_P[{i},2]"])  # the passive end's
    if np.dot(w, a - b) < 0.0:  # c r_P < 0 (the unlike configuration)
        a, b = -a, -b
    power_in = np.dot(w, np.maximum(a, 0.0) + np.maximum(-b, 0.0))
    power_out = np.dot(w, np.maximum(b, 0.0) + np.maximum(-a, 0.0))
    return float(power_out / power_in) if power_in > 0.0 else float("nan")


def range_of_motion(result, side: str, i: int) -> float:
    """Range of motion of joint i of finger side 'A' or 'P' over a result, rad: largest minus smallest angle."""
    theta = np.asarray(result[f"theta_{side}[{i}]"], dtype=float)
    return float(theta.max() - theta.min())


def slack_fraction(result, i: int) -> float:
    """Fraction of the run (by time) during which at least one string of joint pair i is slack (taut_S = 0)."""
    w = _weights(result["time"])
    slack = (np.asarray(result[f"taut_S[{i},1]"]) == 0.0) | (np.asarray(result[f"taut_S[{i},2]"]) == 0.0)
    return float(np.dot(w, slack) / w.sum())


def string_tube_metrics(result) -> dict:
    """The columns eta_tube[i], rom_P[i], slack_S[i] of METRICS."""
    out = {}
    for i in JOINTS:
        out[f"eta_tube[{i}]"] = tube_efficiency(result, i)
        out[f"rom_P[{i}]"] = range_of_motion(result, "P", i)
        out[f"slack_S[{i}]"] = slack_fraction(result, i)
    return out


# -- grasping (docs/grasping.md): pinch force per input torque, closing of the fingers on an object --------------
GRASP_METRICS = (
    ("F_grip_end", "N", "grip force F_grip (the sum of the normal contact forces) at the end"),
    (
        "pinch_per_tau",
        "N/(N.m)",
        "F_grip over the input torque tau_A[1] at the end: in a pinch (one contact) the "
        "fingertip force per unit torque of the natural finger's joint 1 (NaN if tau_A[1] "
        "is 0)",
    ),
    ("t_contact", "s", "first communication point at which a passive link touches the object (NaN: never)"),
    (
        "closing_A_contact",
        "rad",
        "flexion of the natural finger at first contact, sum over its joints of "
        "theta_A - theta_A(start): its travel to close the prosthesis on the object (NaN: "
        "never)",
    ),
    (
        "closing_P_contact",
        "rad",
        "closing of the passive finger at first contact, -(sum over its joints of "
        "theta_P - theta_P(start)) (it flexes with negative angles; NaN: never)",
    ),
    (
        "closing_A_end",
        "rad",
        "flexion of the natural finger at the end, sum over its joints of theta_A - theta_A(start)",
    ),
    (
        "closing_P_end",
        "rad",
        "closing of the passive finger at the end, as closing_P_contact: the rotation of its distal link",
    ),
)
METRICS = METRICS + GRASP_METRICS


def pinch_per_tau(result: np.ndarray) -> float:
    """F_grip / tau_A[1] at the end of the result (N per N m); NaN if tau_A[1] is 0 there."""
    tau = float(result["tau_A[1]"][-1])
    return float(result["F_grip"][-1]) / tau if tau != 0.0 else float("nan")


def flexion(result: np.ndarray, side: str) -> np.ndarray:
    """Sum over the joints of theta - theta(start) of side 'A' or 'P' at every row (rad): the rotation of the
    distal link from its start."""
    return np.sum([result[f"theta_{side}[{i}]"] - result[f"theta_{side}[{i}]"][0] for i in JOINTS], axis=0)


def first_contact(result: np.ndarray) -> int | None:
    """Index of the first row at which a passive link touches the object, None if none does."""
    touching = np.flatnonzero(sum(result[f"contact_P[{i}]"] for i in JOINTS) > 0)
    return int(touching[0]) if touching.size else None


def closing_angles(result: np.ndarray) -> dict:
    """t_contact and the closing angles of GRASP_METRICS of one result."""
    k = first_contact(result)
    active, passive = flexion(result, "A"), -flexion(result, "P")
    at_contact = (lambda v: float(v[k])) if k is not None else (lambda v: float("nan"))
    return {
        "t_contact": at_contact(result["time"]),
        "closing_A_contact": at_contact(active),
        "closing_P_contact": at_contact(passive),
        "closing_A_end": float(active[-1]),
        "closing_P_end": float(passive[-1]),
    }


def grasp_metrics(result: np.ndarray) -> dict:
    """{column of GRASP_METRICS: value} of one result."""
    return {"F_grip_end": float(result["F_grip"][-1]), "pinch_per_tau": pinch_per_tau(result), **closing_angles(result)}
