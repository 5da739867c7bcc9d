"""Accuracy of the Finger's default integrator settings across the documented envelope (issue 10).

Every case is the tests' paper scenario (0-5 s, the torques of eqs 7-9 held over each 1 ms communication
step, as a host without input derivatives feeds them) with one change: initial joint angles, torques up to
10x, gravity in any direction, fingertip forces up to 0.1 N, K_t 1e3..1e6, pulley ratio 0.5..2, R_S = 0,
like.  Its error is the largest joint-angle difference between the default settings (rtol 1e-6, atol 1e-8)
and a reference (rtol 1e-8, atol 1e-10), which agrees with atol 1e-11 to well below the 0.01 deg allowed
(test_the_reference_is_converged; benchmarks/work_precision.py for every case) and costs 0.3-1.3 s a case.

Chaotic cases.  An in-plane fingertip force makes the passive finger whirl (the distal joint turns
through several revolutions), and 10x the torques with gravity swing both fingers through large angles;
these motions amplify a change of 1e-9 rad in an initial angle to 5e-3 .. 2 deg within 5 s, so no
tolerance gives their angles to 0.01 deg over 5 s at a reasonable cost (the references themselves part).
For them the error is measured up to the horizon of the physics: the time at which the reference and a
reference whose theta0_P[3] is 1e-9 rad larger have separated by 1e-5 deg (a 170-fold amplification).

The runs go to two worker processes (spawned, so the test session's threads do not matter).
"""

import multiprocessing
from concurrent.futures import ProcessPoolExecutor

import joint_space
import numpy as np
import pytest
from conftest import paper_torques, run

from finger_fmu.models.finger.tables import DEG, FingerParams

pytestmark = pytest.mark.slow  # the accuracy envelope: 21 cases of 5 s, each at two tolerances

T = 5.0
DEFAULT = {}  # the parameters' own defaults: rtol 1e-6, atol 1e-8
REFERENCE = {"rtol": 1e-8, "atol": 1e-10}
LIMIT_DEG = 0.01
HORIZON_DEG = 1e-5  # chaotic cases: separation of a 1e-9 rad perturbation that ends the horizon

# name: (parameters, torque scale, fingertip force N, chaotic)
CASES = {
    "paper": ({}, 1.0, (0.0, 0.0, 0.0), False),
    "other initial angles": (
        {"theta0_A": [10 * DEG, 80 * DEG, 45 * DEG], "theta0_P": [-20 * DEG, -70 * DEG, -10 * DEG]},
        1.0,
        (0.0, 0.0, 0.0),
        False,
    ),
    "straight fingers": ({"theta0_A": [0.0, 0.0, 0.0], "theta0_P": [0.0, 0.0, 0.0]}, 1.0, (0.0, 0.0, 0.0), False),
    "flexed fingers": (
        {"theta0_A": [80 * DEG, 90 * DEG, 90 * DEG], "theta0_P": [-80 * DEG, -90 * DEG, -90 * DEG]},
        1.0,
        (0.0, 0.0, 0.0),
        False,
    ),
    "gravity in-plane": ({"g": [0.0, -9.81, 0.0]}, 1.0, (0.0, 0.0, 0.0), False),
    "gravity out of plane": ({"g": [0.0, 0.0, -9.81]}, 1.0, (0.0, 0.0, 0.0), False),
    "gravity diagonal": ({"g": [5.66, -5.66, -5.66]}, 1.0, (0.0, 0.0, 0.0), False),
    "10x torques": ({}, 10.0, (0.0, 0.0, 0.0), False),
    "-10x torques": ({}, -10.0, (0.0, 0.0, 0.0), False),
    "K_t 1e3": ({"K_t_A": 1e3, "K_t_P": 1e3}, 1.0, (0.0, 0.0, 0.0), False),
    "K_t 1e6": ({"K_t_A": 1e6, "K_t_P": 1e6}, 1.0, (0.0, 0.0, 0.0), False),
    "r_P/r_A 2": ({"r_pulley_P": 0.01}, 1.0, (0.0, 0.0, 0.0), False),
    "r_P/r_A 0.5": ({"r_pulley_P": 0.0025}, 1.0, (0.0, 0.0, 0.0), False),
    "R_S 0": ({"R_S": 0.0}, 1.0, (0.0, 0.0, 0.0), False),
    "like": ({"like": True}, 1.0, (0.0, 0.0, 0.0), False),
    "tip 0.1 N x": ({}, 1.0, (0.1, 0.0, 0.0), False),
    "tip 0.1 N z": ({}, 1.0, (0.0, 0.0, 0.1), False),
    "tip 0.1 N -x-y": ({}, 1.0, (-0.0707, -0.0707, 0.0), False),
    "tip 5 mN y": ({}, 1.0, (0.0, 0.005, 0.0), True),
    "tip 0.1 N y": ({}, 1.0, (0.0, 0.1, 0.0), True),
    "10x torques, gravity": ({"g": [0.0, -9.81, 0.0]}, 10.0, (0.0, 0.0, 0.0), True),
}


def simulate(name, tolerances, perturb=0.0):
    """Joint angles (5001 x 6), energy-balance residual and dissipated energy of one case."""
    over, scale, tip, _ = CASES[name]
    p = FingerParams(**over, **tolerances)
    if perturb:
        p["theta0_P"] = p["theta0_P"] + np.array([0.0, 0.0, perturb])
    _, out = run(p, T=T, torques=lambda t: scale * paper_torques(t), F_tip=tip)
    theta = np.concatenate([out["theta_A"], out["theta_P"]], axis=1)
    gap = out["W_in"] - out["E_kin"] - (out["E_stored"] - out["E_stored"][0]) - out["E_diss"]
    return {
        "theta": theta,
        "gap": np.abs(gap).max(),
        "E_diss": out["E_diss"][-1],
        "W_in": np.abs(out["W_in"]).max(),
        "stats": out["model"].stats(),
    }


def _job(args):
    return args, simulate(*args)


@pytest.fixture(scope="module")
def runs():
    """Every run the tests below compare, computed once on two worker processes."""
    jobs = [(name, DEFAULT) for name in CASES] + [(name, REFERENCE) for name in CASES]
    jobs += [(name, REFERENCE, 1e-9) for name, case in CASES.items() if case[3]]
    jobs += [("paper", {"rtol": 1e-9, "atol": 1e-11}), ("gravity diagonal", {"rtol": 1e-9, "atol": 1e-11})]
    with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as pool:
        done = list(pool.map(_job, jobs))
    return {(args[0], args[1].get("atol", 1e-8), args[2] if len(args) > 2 else 0.0): r for args, r in done}


def error_deg(a, b, upto=None):
    """Largest joint-angle difference, deg, over the first upto + 1 samples (all by default)."""
    d = np.abs(a["theta"] - b["theta"]).max(axis=1)
    return np.degrees(d[: None if upto is None else upto + 1].max())


def horizon(runs, name):
    """Sample index up to which the error is measured: the end, or for a chaotic case the first sample at
    which a 1e-9 rad perturbation of theta0_P[3] has grown to HORIZON_DEG."""
    if not CASES[name][3]:
        return len(runs[name, REFERENCE["atol"], 0.0]["theta"]) - 1
    ref, pert = runs[name, REFERENCE["atol"], 0.0], runs[name, REFERENCE["atol"], 1e-9]
    apart = np.degrees(np.maximum.accumulate(np.abs(ref["theta"] - pert["theta"]).max(axis=1)))
    beyond = np.nonzero(apart > HORIZON_DEG)[0]
    return int(beyond[0]) if len(beyond) else len(apart) - 1


@pytest.mark.parametrize("name", list(CASES))
def test_the_default_joint_angles_are_within_0_01_degree(runs, name):
    k = horizon(runs, name)
    err = error_deg(runs[name, 1e-8, 0.0], runs[name, REFERENCE["atol"], 0.0], upto=k)
    print(f"{name}: {err:.2e} deg over 0-{k * 1e-3:.2f} s, {runs[name, 1e-8, 0.0]['stats']['steps']} steps")
    assert err <= LIMIT_DEG
    if CASES[name][3]:
        assert k >= 1000  # the horizon is at least 1 s: the error is measured over a real motion


@pytest.mark.parametrize("name", list(CASES))
def test_the_default_energy_balance_closes_to_1_percent_of_the_dissipated_energy(runs, name):
    r = runs[name, 1e-8, 0.0]
    assert r["E_diss"] > 0.0 and r["gap"] <= 0.01 * r["E_diss"], (r["gap"], r["E_diss"])


def test_the_reference_is_converged(runs):
    """The reference agrees with one a decade tighter to far below 0.01 deg, also in the sensitive diagonal
    gravity case (a 1e-9 rad perturbation grows 5000-fold there within 5 s)."""
    for name in ("paper", "gravity diagonal"):
        assert error_deg(runs[name, 1e-10, 0.0], runs[name, 1e-11, 0.0]) < 1e-3


def test_the_chaotic_cases_are_chaotic(runs):
    """What makes them exceptions: a 1e-9 rad change of an initial angle grows beyond 1e-3 deg within 5 s
    (in the other cases it stays below 3e-4 deg; benchmarks/work_precision.py)."""
    for name, case in CASES.items():
        if case[3]:
            assert error_deg(runs[name, 1e-10, 0.0], runs[name, 1e-10, 1e-9]) > 1e-3, name


def test_energy_where_almost_nothing_is_dissipated():
    """Without string damping and with stiff joints the model dissipates almost nothing (E_diss 1e-7 of
    the work put in), and 1 % of E_diss would ask for energy conservation to 1e-9: the residual of the
    default is then measured against the work, and stays below 1e-7 of it."""
    p = FingerParams(R_S=0.0, K_t_A=1e5, K_t_P=1e5)
    _, out = run(p, T=T)
    gap = out["W_in"] - out["E_kin"] - (out["E_stored"] - out["E_stored"][0]) - out["E_diss"]
    assert out["E_diss"][-1] < 1e-6 * np.abs(out["W_in"]).max()
    assert np.abs(gap).max() < 1e-7 * np.abs(out["W_in"]).max()


def test_the_reference_converges_to_the_joint_space_model_with_gravity_and_a_tip_force():
    """The compliant model at the reference tolerance approaches the exact-constraint model (tests/
    joint_space.py, independent code) as K_t grows, under in-plane gravity and a fingertip force: the gap
    falls tenfold per decade of K_t (the joint compliance), so the reference integrates the physics."""
    T_js, H = 0.5, 5e-3
    times = np.arange(0.0, T_js + H / 2, H)
    tau = paper_torques(times[:-1])
    g, tip = (0.0, -9.81, 0.0), (0.05, 0.0, 0.0)
    exact = joint_space.simulate(FingerParams(g=g), times, tau, rtol=1e-10, atol=1e-13, F_tip=tip)
    gaps = []
    for K in (1e4, 1e5, 1e6):
        _, out = run(FingerParams(K_t_A=K, K_t_P=K, g=g, **REFERENCE), T=T_js, H=H, F_tip=tip)
        gaps.append(np.abs(np.concatenate([out["theta_A"], out["theta_P"]], axis=1) - exact).max())
    for coarse, fine in zip(gaps, gaps[1:]):
        assert 8.0 < coarse / fine < 12.0, gaps
