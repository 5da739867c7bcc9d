"""Physics of the finger pair, tested by invariants and by an independent formulation."""

import joint_space
import numpy as np
import pytest
from conftest import paper_torques, run
from scipy.spatial.transform import Rotation

from finger_fmu.models.finger.binding import NQ, NX, X_ROT
from finger_fmu.models.finger.pair import FingerPair
from finger_fmu.models.finger.tables import FingerParams


def H_about_base(out, side, params, base):
    """Angular momentum of one finger about the +z axis through its base (planar case), kg m^2/s."""
    m, izz = params[f"M_{side}"], params.inertia(side)[:, 2]
    r, v, w = out[f"r_{side}"], out[f"v_{side}"], out[f"omega_{side}"]
    d = r - np.asarray(base)
    return (m * (d[..., 0] * v[..., 1] - d[..., 1] * v[..., 0]) + izz * w[..., 2]).sum(axis=-1)


def test_zero_input_stays_at_rest():
    t, out = run(T=1.0, torques=lambda t: np.zeros((len(t), 3)))
    assert np.abs(out["theta_A"] - out["theta_A"][0]).max() < 1e-12
    assert np.abs(out["theta_P"] - out["theta_P"][0]).max() < 1e-12
    assert np.abs(out["v_A"]).max() < 1e-12 and np.abs(out["omega_P"]).max() < 1e-9
    assert np.abs(out["e_S"]).max() < 1e-15


def test_initial_configuration_is_the_papers():
    f = FingerPair()
    np.testing.assert_allclose(f.output("theta_A"), np.radians([60, 30, 30]), atol=1e-15)
    np.testing.assert_allclose(f.output("theta_P"), np.radians([-60, -30, -30]), atol=1e-15)
    # link 1 of each finger points at +-60 deg from the base x axis: centre of mass at l/2 along it
    r = f.output("r_A")[0] - FingerParams()["r_base_A"]
    np.testing.assert_allclose(r, 0.025 * np.array([np.cos(np.pi / 3), np.sin(np.pi / 3), 0.0]), atol=1e-15)


@pytest.fixture(scope="module")
def paper():
    return run()


def test_energy_balance_closes(paper):
    t, out = paper
    lhs = out["W_in"]
    rhs = out["E_kin"] + out["E_stored"] - out["E_stored"][0] + out["E_diss"]
    assert out["W_in"][-1] > 1e-4  # the scenario does put in work
    assert np.abs(lhs - rhs).max() < 1e-4 * np.abs(out["W_in"]).max()


def test_energy_balance_closes_to_tolerance():
    p = FingerParams(rtol=1e-8, atol=1e-11)
    t, out = run(p, T=2.0)
    gap = out["W_in"] - out["E_kin"] - (out["E_stored"] - out["E_stored"][0]) - out["E_diss"]
    assert np.abs(gap).max() < 1e-6 * np.abs(out["W_in"]).max()


def test_input_power_is_torque_times_joint_rate(paper):
    t, out = paper
    np.testing.assert_allclose(out["P_in"], (out["tau_A"] * out["dtheta_A"]).sum(axis=1), atol=1e-15)


def test_no_string_damping_no_string_dissipation():
    p = FingerParams(R_S=0.0)
    t, out = run(p, T=2.0)
    # tension is the C element alone
    np.testing.assert_allclose(out["F_S"], p["K_S"] * out["e_S"], rtol=1e-12, atol=1e-18)
    with_damping = run(T=2.0)[1]
    # what the strings dissipated with R_S = 20 is gone: only the couplings dissipate now
    assert out["E_diss"][-1] < with_damping["E_diss"][-1]
    gap = out["W_in"] - out["E_kin"] - (out["E_stored"] - out["E_stored"][0]) - out["E_diss"]
    assert np.abs(gap).max() < 1e-4 * out["W_in"].max()


@pytest.mark.parametrize("like", [False, True])
def test_angular_momentum_relation(like):
    p = FingerParams(like=like, rtol=1e-8, atol=1e-11)
    t, out = run(p, T=2.0)
    r_A, r_P = p["r_pulley_A"][0, 0], p["r_pulley_P"][0, 0]
    H_A = H_about_base(out, "A", p, p["r_base_A"])
    H_P = H_about_base(out, "P", p, p["r_base_P"])
    combo = r_P * H_A + (r_A * H_P if like else -r_A * H_P)
    impulse = r_P * np.concatenate([[0.0], np.cumsum(out["tau_A"][1:, 0] * np.diff(t))])
    assert np.abs(impulse).max() > 1e-7
    np.testing.assert_allclose(combo - combo[0], impulse, atol=1e-6 * np.abs(impulse).max())


@pytest.mark.parametrize("like", [False, True])
def test_pulley_ratio_sets_the_angle_ratio(like):
    p = FingerParams(like=like, r_pulley_P=0.010)  # r_P = 2 r_A on every joint
    t, out = run(p, T=2.0)
    d_A = out["theta_A"][-1] - out["theta_A"][0]
    d_P = out["theta_P"][-1] - out["theta_P"][0]
    expected = (1.0 if like else -1.0) * 0.5
    assert np.abs(d_A).min() > 0.1
    np.testing.assert_allclose(d_P / d_A, expected, rtol=2e-3)


def test_like_and_unlike_turn_the_passive_joint_in_opposite_senses():
    for like, sense in ((False, -1.0), (True, 1.0)):
        t, out = run(FingerParams(like=like), T=1.0)
        d_A = out["theta_A"][-1] - out["theta_A"][0]
        d_P = out["theta_P"][-1] - out["theta_P"][0]
        assert np.all(np.sign(d_P) == sense * np.sign(d_A))
        np.testing.assert_allclose(d_P, sense * d_A, rtol=1e-3)


def test_unlike_mirrors_the_active_finger(paper):
    t, out = paper
    r = FingerParams()["r_pulley_A"][:, 0]
    # with equal pulleys the mirror error is exactly the string extension over the radius ...
    np.testing.assert_allclose(out["theta_P"] + out["theta_A"], out["e_S"][:, :, 0] / r, atol=1e-12)
    # ... which stays small: the strings are stiff
    assert np.abs(out["e_S"][:, :, 0] / r).max() < 2e-3
    assert np.abs(out["theta_A"][:, 0] - out["theta_A"][0, 0]).max() > 1.0  # it does move


@pytest.mark.slow
def test_converges_to_the_exact_constraint_model_as_K_t_grows():
    T, H = 1.0, 5e-3
    times = np.arange(0.0, T + H / 2, H)
    tau = paper_torques(times[:-1])
    ref = joint_space.simulate(FingerParams(), times, tau, rtol=1e-9, atol=1e-12)
    gaps = []
    for K in (1e4, 1e5, 1e6):
        p = FingerParams(K_t_A=K, K_t_P=K, rtol=1e-8, atol=1e-11)
        _, out = run(p, T=T, H=H, torques=paper_torques)
        theta = np.concatenate([out["theta_A"], out["theta_P"]], axis=1)
        gaps.append(np.abs(theta - ref).max())
    assert gaps[0] < 1e-3
    for coarse, fine in zip(gaps, gaps[1:]):
        assert 7.0 < coarse / fine < 14.0, gaps


@pytest.mark.slow
def test_default_tolerance_agrees_with_a_much_tighter_run(paper):
    _, out = paper
    _, tight = run(FingerParams(rtol=1e-9, atol=1e-12))
    assert np.abs(out["theta_A"] - tight["theta_A"]).max() < 1e-3
    assert np.abs(out["r_P"] - tight["r_P"]).max() < 1e-5  # m


def test_out_of_plane_tip_force_stays_within_the_joint_compliance():
    p = FingerParams()
    t, out = run(p, T=1.0, F_tip=(0.0, 0.0, 0.02))
    assert np.abs(out["r_P"][..., 2]).max() > 1e-7  # the passive finger leaves the plane
    f = out["model"]
    x = f.x
    for side, base, links in (("A", p["r_base_A"], range(3)), ("P", p["r_base_P"], range(3, 6))):
        prev_tip, prev_z = np.asarray(base), np.array([0.0, 0.0, 1.0])
        for b in links:
            R = x[X_ROT[b] : X_ROT[b] + 9].reshape(3, 3)
            half = 0.5 * p[f"l_x_{side}"][b % 3] * R[:, 0]
            r = x[12 * b : 12 * b + 3]
            assert np.linalg.norm(r - half - prev_tip) < 1e-5  # joint gap: compliance of K_t
            tilt = np.arccos(np.clip(prev_z @ R[:, 2], -1, 1))
            assert tilt < 1e-3  # bending of the rotational coupling
            prev_tip, prev_z = r + half, R[:, 2]
    gap = out["W_in"] - out["E_kin"] - (out["E_stored"] - out["E_stored"][0]) - out["E_diss"]
    assert np.abs(gap).max() < 1e-4 * np.abs(out["W_in"]).max()


def test_compiled_jacobian_matches_finite_differences():
    f = FingerPair()
    rng = np.random.default_rng(1)
    x = f.x.copy()
    x[NQ:] = 0.1 * rng.normal(size=NX - NQ)
    f.u[:6] = [1e-3, 2e-4, 5e-5, 0.01, -0.02, 0.03]
    J = f.jacobian(x)
    J_fd = np.zeros_like(J)
    for k in range(NX):
        h = 1e-7 * max(1.0, abs(x[k]))
        e = np.zeros(NX)
        e[k] = h
        J_fd[:, k] = (f.rhs(x + e)[0] - f.rhs(x - e)[0]) / (2 * h)
    assert np.abs(J - J_fd).max() < 1e-7 * np.abs(J).max()


def test_orientation_outputs_are_axis_angle_of_the_link_frames():
    p = FingerParams()
    t, out = run(p, T=0.5, F_tip=(0.0, 0.01, 0.02))
    f = out["model"]
    for side, rot in (("A", out["rot_A"][-1]), ("P", out["rot_P"][-1])):
        for i in range(3):
            b = i if side == "A" else 3 + i
            R = f.x[X_ROT[b] : X_ROT[b] + 9].reshape(3, 3)
            axis, angle = rot[i, :3], rot[i, 3]
            assert abs(np.linalg.norm(axis) - 1.0) < 1e-12 and 0.0 <= angle <= np.pi
            np.testing.assert_allclose(Rotation.from_rotvec(axis * angle).as_matrix(), R, atol=1e-9)


def test_parameters_are_checked():
    p = FingerParams(M_A=(0.05, 0.0, 0.0281), K_S=np.nan)
    p["r_pulley_P"] = -0.005
    text = "\n".join(p.problems())
    assert "M_A[2] = 0.0 kg must be > 0" in text
    assert "K_S[1,1] = nan is not a finite number" in text
    assert "r_pulley_P[3,2] = -0.005 m must be > 0" in text
    assert FingerParams().problems() == []


def test_inconsistent_string_ratios_warn_but_run():
    p = FingerParams()
    p["r_pulley_P"] = [[0.005, 0.006], [0.005, 0.005], [0.005, 0.005]]
    assert len(p.warnings()) == 1 and "joint pair 1" in p.warnings()[0]
    t, out = run(p, T=0.5)
    assert np.isfinite(out["theta_P"]).all()
    assert np.abs(out["e_S"][-1, 0]).max() > 1e-6  # the strings of pair 1 strain


def test_inertia_is_the_cuboid_formula():
    I = FingerParams().inertia("A")
    m, l, t = 0.05, 0.05, 0.01
    np.testing.assert_allclose(I[0], [m * (t**2 + t**2) / 12, m * (l**2 + t**2) / 12, m * (l**2 + t**2) / 12])


def test_gravity_does_work_through_the_stored_energy():
    p = FingerParams(g=(0.0, -9.81, 0.0))
    t, out = run(p, T=0.5, torques=lambda t: np.zeros((len(t), 3)))
    assert out["r_A"][-1, 2, 1] < out["r_A"][0, 2, 1] - 1e-3  # the free fingers fall
    assert out["W_in"][-1] == 0.0
    drop = out["E_stored"][0] - out["E_stored"][-1]  # potential energy given up
    assert drop > 1e-4
    np.testing.assert_allclose(out["E_kin"][-1] + out["E_diss"][-1], drop, rtol=1e-4)


def test_joint_angles_are_continuous_past_180_degrees(paper):
    t, out = paper
    theta = out["theta_A"][:, 0]
    assert theta.max() > np.pi  # joint 1 turns past 180 deg in the paper scenario ...
    assert np.abs(np.diff(theta)).max() < 0.05  # ... and reads on (190 deg, not -170 deg)
