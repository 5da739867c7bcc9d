"""Per-case metrics of a co-simulation result (a structured array of cosim.Session.run)."""
from __future__ import annotations

import numpy as np

JOINTS = (1, 2, 3)

# column, unit, meaning
METRICS = tuple(
    [(f"theta_{s}_end[{i}]", "rad", f"angle of {w} joint i at the end") for s, w in (("A", "active"), ("P", "passive"))
     for i in JOINTS]
    + [(f"ratio_P_A[{i}]", "1", "passive over active angle change of joint i, start to end (NaN if the active "
                                "joint did not move)") for i in JOINTS]
    + [("F_S_peak", "N", "largest |F_S[i,j]| over time, joint pairs and strings"),
       ("F_J_A_peak", "N", "largest |F_J_A[i,:]| (Euclidean) over time and active joints"),
       ("F_J_P_peak", "N", "largest |F_J_P[i,:]| (Euclidean) over time and passive joints"),
       ("F_J_peak", "N", "largest joint reaction |F_J| over time and all six joints"),
       ("W_in_end", "J", "work put in by the torques at the end"),
       ("E_diss_end", "J", "energy dissipated at the end")]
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
        out[f"F_J_{side}_peak"] = float(max(
            np.sqrt(sum(result[f"F_J_{side}[{i},{k}]"] ** 2 for k in (1, 2, 3))).max() for i in JOINTS))
    out["F_J_peak"] = max(out["F_J_A_peak"], out["F_J_P_peak"])
    out["W_in_end"] = float(result["W_in"][-1])
    out["E_diss_end"] = float(result["E_diss"][-1])
    return out
