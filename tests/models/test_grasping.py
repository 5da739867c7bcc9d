"""Contact of the passive finger with an object (cylinder, sphere, plate), tested by statics, energy and geometry."""

import numpy as np
import pytest
from conftest import paper_torques, run

from finger_fmu.models.finger.pair import OUTPUT_SLICES, U_START, FingerPair
from finger_fmu.models.finger.tables import FingerParams

CLOSE = np.array([0.01, 0.004, 0.001])  # N m on the active joints: closes the passive finger (unlike pairs)


def hold(T, params, tau=CLOSE, r_O=None, v_O=(0.0, 0.0, 0.0), H=1e-3):
    """Constant torques tau for T s, the object at r_O (default: the input's start) moving at v_O (the
    inputs' derivatives carry r_O linearly over each step); returns the FingerPair and the rows of outputs."""
    f = FingerPair(params)
    f.u[:3] = tau
    if r_O is not None:
        f.u[6:9] = r_O
    f.u[9:12] = v_O
    du = np.zeros(12)
    du[6:9] = v_O
    f.update_outputs()
    rows = [f.out.copy()]
    for _ in range(int(round(T / H))):
        f.advance(H, du=du)
        f.u[6:9] += np.asarray(v_O) * H
        rows.append(f.out.copy())
    return f, np.array(rows)


def col(rows, name):
    return rows[:, OUTPUT_SLICES[name]]


def joint_points_P(out):
    """Proximal joint point of each passive link, from its centre and axis (m, inertial), rows (3, 3)."""
    f_params = FingerParams()
    r = out[OUTPUT_SLICES["r_P"]].reshape(3, 3)
    theta = np.cumsum(out[OUTPUT_SLICES["theta_P"]])
    e = np.stack([np.cos(theta), np.sin(theta), np.zeros(3)], axis=1)  # planar chain: link axis from the angles
    return r - 0.5 * f_params["l_x_P"][:, None] * e


def test_an_object_out_of_reach_gives_exactly_the_free_motion():
    _, free = run(T=1.0)
    for shape in (1, 2, 3):
        far = FingerParams(object=shape, phi_O=np.pi / 2)
        f = FingerPair(far)
        f.u[6:9] = (1.0, -1.0, 0.0) if shape != 3 else (0.0, -1.0, 0.0)  # a plate 1 m below faces up
        tau = paper_torques(np.arange(1000) * 1e-3)
        for k in range(1000):
            f.u[:3] = tau[k]
            f.advance(1e-3)
        np.testing.assert_array_equal(f.out[OUTPUT_SLICES["theta_P"]], free["theta_P"][-1])
        assert f.out[OUTPUT_SLICES["F_grip"]] == 0.0


@pytest.fixture(scope="module")
def grasp():
    """The passive finger closed on the default cylinder (r_O's start, R_O = 20 mm) and come to rest."""
    return hold(3.0, FingerParams(object=1))


def test_the_finger_closes_on_the_cylinder_and_comes_to_rest(grasp):
    _, rows = grasp
    assert col(rows, "F_grip")[0] == 0.0  # 10 mm away at the start
    end = rows[-1]
    assert end[OUTPUT_SLICES["contact_P"]].sum() >= 1
    assert np.abs(end[OUTPUT_SLICES["dtheta_P"]]).max() < 1e-2  # at rest but for the creep of regularised friction


def test_a_static_grasp_balances_by_virtual_work(grasp):
    """At rest the string torque on each passive joint balances the moments of the contact forces on the links
    beyond it about the joint: tau_S_P = -(J^T F_contact)."""
    _, rows = grasp
    end = rows[-1]
    J = joint_points_P(end)
    F = (end[OUTPUT_SLICES["F_cn_P"]] + end[OUTPUT_SLICES["F_ct_P"]]).reshape(3, 3)
    pc = end[OUTPUT_SLICES["r_c_P"]].reshape(3, 3)
    tau_S = end[OUTPUT_SLICES["tau_S_P"]]
    for j in range(3):
        moment = sum(np.cross(pc[k] - J[j], F[k])[2] for k in range(j, 3))
        assert abs(tau_S[j] + moment) <= 1e-2 * np.abs(tau_S).max(), j
    np.testing.assert_allclose(end[OUTPUT_SLICES["F_O"]], -F.sum(axis=0), atol=1e-15)


def test_the_object_is_penetrated_by_f_over_k(grasp):
    _, rows = grasp
    end = rows[-1]
    p = FingerParams(object=1)
    pc = end[OUTPUT_SLICES["r_c_P"]].reshape(3, 3)
    f_n = np.linalg.norm(end[OUTPUT_SLICES["F_cn_P"]].reshape(3, 3), axis=1)
    depth = p["R_O"] - np.linalg.norm((pc - U_START[6:9])[:, :2], axis=1)  # of the link's surface point
    touching = f_n > 0
    np.testing.assert_allclose(depth[touching], f_n[touching] / p["k_c"], rtol=1e-3)
    assert np.all(depth[~touching] <= 0)


@pytest.mark.parametrize("ratio", [0.5, 1.0, 2.0])
def test_a_quasi_static_pinch_matches_the_lever_arm_and_the_pulley_ratio(ratio):
    """Joints 2 and 3 of both fingers held; the fingertip pinches a plate (normal +x) and comes to rest:
    the normal force times its lever arm about passive joint 1 is the passive torque, (r_P / r_A) tau_A1."""
    # frictionless (the force is normal), the string mode damped (R_S) so that the pinch comes to rest
    p = FingerParams(object=3, phi_O=0.0, r_pulley_P=0.005 * ratio, mu_c=0.0, R_S=500.0)
    for side in "AP":
        p[f"stop_{side}"] = (False, True, True)
        p[f"theta_min_{side}"] = p[f"theta0_{side}"]
        p[f"theta_max_{side}"] = p[f"theta0_{side}"]
        p[f"k_stop_{side}"] = 100.0
        p[f"R_stop_{side}"] = 0.05
    tau = 0.01
    _, rows = hold(3.0, p, tau=(tau, 0.0, 0.0), r_O=(-0.01, -0.1, 0.0))
    end = rows[-1]
    assert np.abs(end[OUTPUT_SLICES["dtheta_P"]]).max() < 1e-4
    F = end[OUTPUT_SLICES["F_cn_P"]].reshape(3, 3)
    k = int(np.argmax(np.linalg.norm(F, axis=1)))
    assert k == 2  # the fingertip link
    J1 = FingerParams()["r_base_P"]
    lever = abs(np.cross(end[OUTPUT_SLICES["r_c_P"]].reshape(3, 3)[k] - J1, [1.0, 0.0, 0.0])[2])
    f_n = np.linalg.norm(F[k])
    np.testing.assert_allclose(f_n * lever, ratio * tau, rtol=1e-2)


@pytest.mark.slow
def test_sliding_contact_friction_never_adds_energy_and_the_balance_closes():
    """The fingertip sweeps along a plate with friction, then a sphere moves into the finger (the object's
    work enters W_in); the energy balance closes and no R element ever gives power back."""
    plate = FingerParams(object=3, phi_O=0.0, mu_c=0.8)  # a plate facing +x beside the fingertip
    for p, r_O, v_O in (
        (plate, (-0.01, -0.1, 0.0), (0.0, 0.0, 0.0)),
        (FingerParams(object=2, mu_c=0.8), (-0.04, -0.075, 0.0), (0.02, 0.0, 0.0)),
    ):
        _, rows = hold(1.0, p, tau=(0.01, 0.0, 0.0), r_O=r_O, v_O=v_O)
        assert col(rows, "F_grip").max() > 0.05
        assert np.abs(col(rows, "F_ct_P")).max() > 0.01  # friction acted
        assert col(rows, "P_diss").min() >= 0.0
        W, E = col(rows, "W_in"), col(rows, "E_kin") + col(rows, "E_stored")
        gap = W - (E - E[0]) - col(rows, "E_diss")
        assert np.abs(gap).max() < 1e-3 * col(rows, "E_diss")[-1]


def test_the_object_choice_is_a_whole_number():
    assert any("object = 1.5 must be a whole number" in m for m in FingerParams(object=1.5).problems())
    assert any("object = 4.0" in m for m in FingerParams(object=4).problems())
    assert FingerParams(object=2).problems() == []
