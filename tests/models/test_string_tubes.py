"""Real string-tubes and joints (one-way strings, pretension, capstan friction, end stops), tested by invariants.
(That the defaults give the ideal model's recorded run is a regression pin: tests/fmi/test_regression_pins.py.)"""

import numpy as np
import pytest
from conftest import held_chain, paper_torques, run

from finger_fmu.models.finger.tables import ANATOMICAL, FingerParams


def test_stops_that_are_never_reached_change_nothing():
    _, ideal = run(T=1.0)
    wide = FingerParams(stop_A=True, stop_P=True, theta_min_A=-6.0, theta_max_A=6.0, theta_min_P=-6.0, theta_max_P=6.0)
    _, out = run(wide, T=1.0)
    np.testing.assert_array_equal(out["theta_A"], ideal["theta_A"])
    np.testing.assert_array_equal(out["theta_P"], ideal["theta_P"])
    assert not out["tau_stop_A"].any() and not out["tau_stop_P"].any()


@pytest.fixture(scope="module")
def slack():
    """The paper scenario with one-way strings and no pretension: one string of a pair goes slack."""
    return run(FingerParams(one_way=True), T=2.0)


def test_a_slack_string_carries_exactly_no_tension(slack):
    _, out = slack
    taut = out["taut_S"][1:]
    assert set(np.unique(taut)) == {0.0, 1.0}
    assert (taut == 0.0).mean() > 0.2  # strings are slack much of the time
    assert np.all(out["F_S"][1:][taut == 0.0] == 0.0) and np.all(out["F_S_P"][1:][taut == 0.0] == 0.0)
    assert out["F_S"].min() >= 0.0  # a one-way string never pushes


def test_energy_balance_closes_with_slack_friction_and_stops():
    p = FingerParams(one_way=True, T0_S=0.05, mu_S=0.3, dwrap_S=0.5, anatomical_limits=True)
    t, out = run(p, T=3.0, torques=lambda t: 10 * paper_torques(t))
    assert np.abs(out["tau_stop_A"]).max() > 0.0 and np.abs(out["tau_stop_P"]).max() > 0.0
    assert out["E_fric"][-1] > 0.05 * out["E_diss"][-1]
    assert out["P_fric"].min() >= 0.0 and np.all(np.diff(out["E_fric"]) >= 0.0)
    gap = out["W_in"] - out["E_kin"] - (out["E_stored"] - out["E_stored"][0]) - out["E_diss"]
    assert np.abs(gap).max() < 1e-4 * out["E_diss"][-1]


def test_quasi_static_pull_through_the_tube_loses_exp_minus_mu_theta():
    mu, wrap = 0.3, 2.0
    # quasi-static: a slow ramp, the load critically damped, slip speeds far above v_eps_S
    p = held_chain(R_load=0.025, mu_S=mu, wrap_S=wrap, v_eps_S=1e-5)
    ramp = lambda t: np.outer(t, [0.02, 0.0, 0.0])  # noqa: E731  N m
    t, out = run(p, T=2.0, torques=ramp)
    k = slice(1000, None)  # the pull is under way
    tau_in, tau_load = out["tau_A"][k, 0], out["tau_stop_P"][k, 0]  # the lower stop pushes up
    assert np.all(out["taut_S"][k, 0, 0] == 1.0) and np.all(out["taut_S"][k, 0, 1] == 0.0)
    v = -p["r_pulley_P"][0, 0] * out["dtheta_P"][k, 0]  # string 1's speed in the tube towards the active end
    assert v.min() > 5 * p["v_eps_S"]
    ratio = (tau_load / p["r_pulley_P"][0, 0]) / (tau_in / p["r_pulley_A"][0, 0])  # T_out / T_in
    np.testing.assert_allclose(ratio, np.exp(-mu * wrap), rtol=1e-2)
    np.testing.assert_allclose(out["eta_S"][k, 0], np.exp(-mu * wrap), rtol=1e-3)
    _, ideal = run(held_chain(R_load=0.025, v_eps_S=1e-5), T=2.0, torques=ramp)
    np.testing.assert_allclose(ideal["eta_S"], 1.0)
    ideal_ratio = ideal["tau_stop_P"][k, 0] / ideal["tau_A"][k, 0]
    np.testing.assert_allclose(ideal_ratio, 1.0, rtol=1e-2)  # without friction the whole pull arrives


@pytest.mark.slow
def test_hysteresis_loop_area_is_the_friction_dissipation():
    """A slow sine torque through a tube with friction against a spring load: the input-work loop
    (tau_A against theta_A over one period) closes, and its area is what friction dissipated in that period."""
    p = held_chain(mu_S=0.3, wrap_S=2.0)
    period = 4.0  # ten times the load's natural period
    sine = lambda t: np.outer(0.01 * (1 - np.cos(2 * np.pi * t / period)), [1.0, 0.0, 0.0])  # noqa: E731
    t, out = run(p, T=3 * period, torques=sine)
    one = slice(int(round(period / 1e-3)), int(round(2 * period / 1e-3)) + 1)  # the second period
    theta, tau = out["theta_A"][one, 0], out["tau_A"][one, 0]
    dtheta = np.diff(theta)
    area = np.sum(tau[1:] * dtheta)  # tau_A is held over the step before each row: exact for the held input
    assert abs(theta[-1] - theta[0]) < 1e-3 * np.ptp(theta)  # the loop closes
    friction = out["E_fric"][one][-1] - out["E_fric"][one][0]
    assert friction > 0.05 * np.ptp(theta) * tau.max()  # a real loop, not a line
    np.testing.assert_allclose(area, friction, rtol=1e-2)
    np.testing.assert_allclose(area, out["W_in"][one][-1] - out["W_in"][one][0], rtol=1e-6)


def test_a_stop_holds_its_joint_within_theta_max_plus_tau_over_k():
    tau, k = 0.002, 10.0
    p = FingerParams(stop_A=(True, False, False), k_stop_A=k, R_stop_A=0.002)
    p["theta_max_A"] = p["theta0_A"]
    push = lambda t: np.outer(np.ones_like(t), [tau, 0.0, 0.0])  # noqa: E731  a step torque at t = 0
    t, out = run(p, T=2.0, torques=push)
    over = out["theta_A"][:, 0] - p["theta_max_A"][0]
    assert over.max() <= 2 * tau / k * (1 + 1e-3)  # a step load on the spring: at most twice the static deflection
    np.testing.assert_allclose(over[-200:], tau / k, rtol=0.05)  # and settles at tau / k_stop
    np.testing.assert_allclose(out["tau_stop_A"][-200:, 0], -tau, rtol=0.05)
    assert np.all(out["tau_stop_A"][:, 0] <= 0.0)  # an upper stop only pushes back


@pytest.mark.slow
def test_anatomical_limits_keep_the_joints_in_their_ranges():
    p = FingerParams(anatomical_limits=True)
    t, out = run(p, torques=lambda t: 10 * paper_torques(t))
    lo, hi = np.array(ANATOMICAL[0]), np.array(ANATOMICAL[1])
    tau_max = max(np.abs(out["tau_stop_A"]).max(), np.abs(out["tau_stop_P"]).max())
    margin = 10 * tau_max / p["k_stop_A"][0]  # a few tau / k_stop beyond a stop
    assert np.all(out["theta_A"] <= hi + margin) and np.all(out["theta_A"] >= lo - margin)
    assert np.all(-out["theta_P"] <= hi + margin) and np.all(-out["theta_P"] >= lo - margin)
    _, free = run(torques=lambda t: 10 * paper_torques(t))
    assert np.any(free["theta_A"] > hi + 0.5)  # without them the fingers leave the anatomical ranges


@pytest.mark.parametrize("like", [False, True])
def test_pulley_ratio_holds_while_both_strings_are_taut(like):
    p = FingerParams(like=like, r_pulley_P=0.010, one_way=True, T0_S=2.0)
    t, out = run(p, T=2.0)
    assert np.all(out["taut_S"] == 1.0)
    d_A = out["theta_A"][-1] - out["theta_A"][0]
    d_P = out["theta_P"][-1] - out["theta_P"][0]
    np.testing.assert_allclose(d_P / d_A, (1.0 if like else -1.0) * 0.5, rtol=2e-3)


def test_one_way_string_with_pretension_behaves_as_two_way_while_taut():
    """With enough pretension neither string of a pair goes slack, and the pair acts as the ideal one (the
    pretensions of its two strings cancel in the joint torques)."""
    _, ideal = run(T=1.0)
    _, out = run(FingerParams(one_way=True, T0_S=2.0), T=1.0)
    np.testing.assert_allclose(out["theta_A"], ideal["theta_A"], atol=1e-9)
    np.testing.assert_allclose(out["F_S"] - 2.0, ideal["F_S"], atol=1e-6)
