"""The grasp master (examples/co_sim/grasp.py) and the grasp metrics of the sweep, on both builds: outputs exist,
the grip is positive in contact, and the pinch torques and metrics follow the lever and the pulley ratio."""

import csv
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import example
from figure_checks import check_all

from finger_fmu import cosim, plots, results
from finger_fmu.models.finger.tables import FingerParams
from finger_fmu.sweep.metrics import GRASP_METRICS, METRICS, grasp_metrics, metrics

ROOT = Path(__file__).resolve().parents[2]
GRASP = ROOT / "examples" / "co_sim" / "grasp.py"
FIGURES = ("grasp_wrap.png", "grasp_forces.png", "grasp_advantage.png", "grasp_work.png")
J1 = FingerParams()["r_base_P"]  # m, passive joint 1


def fmu_set(fmus) -> dict:
    return {name: fmus[name] for name in ("TorqueProfile", "Finger")}


@pytest.fixture(scope="module")
def grasp_run(builds, tmp_path_factory):
    """grasp.py with fast settings on each build: {build: output folder}."""
    out = {}
    for build, fmus in builds.items():
        folder = tmp_path_factory.mktemp(f"grasp-{build}")
        proc = subprocess.run(
            [
                sys.executable,
                str(GRASP),
                "--fmus",
                str(fmus["Finger"].parent),
                "--out",
                str(folder),
                "--ramp",
                "0.6",
                "--hold",
                "0.2",
                "--ratios",
                "1",
                "2",
                "--pinch-ramp",
                "1.5",
            ],
            capture_output=True,
            text=True,
            timeout=600,
            cwd=folder,
        )
        assert proc.returncode == 0, proc.stderr
        out[build] = folder, proc.stdout
    return out


@pytest.fixture(params=["pythonfmu", "native"])
def grasp_out(request, grasp_run):
    return grasp_run[request.param]


@pytest.mark.slow
def test_the_master_writes_its_tables_and_figures(grasp_out):
    folder, stdout = grasp_out
    for name in ("cylinder.csv", "pinch_1.csv", "pinch_2.csv", "pinch_torques.csv", "summary.txt") + FIGURES:
        assert (folder / name).stat().st_size > 0, name
    for name in FIGURES:
        assert (folder / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "pinch: the torque tau_A[1]" in stdout


@pytest.mark.slow
def test_the_grip_is_positive_once_in_contact(grasp_out):
    res = results.read_csv(grasp_out[0] / "cylinder.csv")
    touching = sum(res[f"contact_P[{i}]"] for i in (1, 2, 3)) > 0
    first = int(np.argmax(touching))
    assert touching.any() and res["F_grip"][0] == 0.0
    assert np.all(res["F_grip"][touching] > 0)
    assert np.all(res["F_grip"][first + 100 :] > 1.0)  # held on: 0.1 s after the first touch and later
    assert np.all(res["F_grip"][~touching] == 0.0)


@pytest.mark.slow
def test_the_pinch_torques_follow_the_lever_and_the_pulley_ratio(grasp_out):
    with (grasp_out[0] / "pinch_torques.csv").open() as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    assert {(r["r_P/r_A"], r["F_tip_N"]) for r in rows} == {(1, 10), (1, 15), (2, 10), (2, 15)}
    for r in rows:  # the lever's statics: tau = F lever / (r_P/r_A)
        assert abs(r["tau_A1_Nm"] / (r["F_tip_N"] * r["lever_m"] / r["r_P/r_A"]) - 1) < 0.03, r
        assert 0.1 < r["lever_m"] < 0.12
    for force in (10, 15):  # twice the pulley ratio, half the torque
        tau = {r["r_P/r_A"]: r["tau_A1_Nm"] for r in rows if r["F_tip_N"] == force}
        assert abs(2 * tau[2] / tau[1] - 1) < 0.03, tau


@pytest.mark.slow
def test_the_figures_read_at_a_glance(grasp_run):
    """The master's four figures of its own results (the native build's run)."""
    folder, _ = grasp_run["native"]
    grasp = example("co_sim/grasp.py")
    cylinder = results.read_csv(folder / "cylinder.csv")
    pinches = {ratio: results.read_csv(folder / f"pinch_{ratio:g}.csv") for ratio in (1.0, 2.0)}
    table = [row for ratio, res in pinches.items() for row in grasp.pinch_torques(res, ratio)]
    K_S = float(FingerParams()["K_S"][0, 0])
    for fig in (
        grasp.wrap_figure(cylinder, 0.6, K_S),
        grasp.forces_figure(cylinder),
        grasp.advantage_figure(cylinder, pinches, table),
        grasp.work_figure(cylinder),
    ):
        check_all(fig)
        plots.pyplot().close(fig)


def test_the_master_answers_a_mistake_in_one_line(tmp_path):
    proc = subprocess.run(
        [sys.executable, str(GRASP), "--fmus", str(tmp_path / "nowhere")], capture_output=True, text=True, cwd=tmp_path
    )
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1 and "grasp.py: error:" in proc.stderr
    assert not any(tmp_path.iterdir())  # nothing written


@pytest.mark.parametrize("ratio", [0.5, 2.0])
@pytest.mark.slow
def test_pinch_per_tau_is_the_pulley_ratio_over_the_lever_arm(fmus, ratio):
    """A held pinch at rest (frictionless pads, the string mode damped): F_grip / tau_A[1] = (r_P/r_A) / lever."""
    grasp = example("co_sim/grasp.py")
    start = grasp.pinch_start_values(ratio, 0.01 / ratio * 40, 0.5)
    start["Finger"].update({"mu_c": 0.0, **{f"R_S[{i},{j}]": 500.0 for i in (1, 2, 3) for j in (1, 2)}})
    res = cosim.run(fmu_set(fmus), stop_time=3.0, start_values=start)
    m = grasp_metrics(res)
    assert np.abs(res["dtheta_P[1]"][-1]) < 1e-3
    lever = abs(res["r_c_P[3,2]"][-1] - J1[1])
    assert m["pinch_per_tau"] == pytest.approx(ratio / lever, rel=1e-2)
    assert m["F_grip_end"] == pytest.approx(0.4 / lever, rel=1e-2)  # 0.4 N m on the passive joint 1


@pytest.mark.slow
def test_the_closing_angles_follow_the_pulley_ratio_until_contact(fmus):
    """Two-way strings at r_P/r_A = 2 and a gentle ramp: up to the first contact the natural finger flexes twice as
    far as the passive finger closes (eq. 3, the strings barely stretched)."""
    grasp = example("co_sim/grasp.py")
    start = grasp.cylinder_start_values((0.05, 0.02, 0.005), 1.0)
    start["Finger"].update({f"r_pulley_P[{i},{j}]": 0.01 for i in (1, 2, 3) for j in (1, 2)})
    res = cosim.run(fmu_set(fmus), stop_time=1.0, start_values=start)
    m = metrics(res)
    assert set(m) == {name for name, _, _ in METRICS}
    assert 0 < m["t_contact"] < 1.0
    assert m["closing_A_contact"] == pytest.approx(2 * m["closing_P_contact"], rel=0.05)
    assert m["closing_P_end"] >= m["closing_P_contact"] > math.radians(5)
    flexion = sum(res[f"theta_A[{i}]"][-1] - res[f"theta_A[{i}]"][0] for i in (1, 2, 3))
    assert m["closing_A_end"] == pytest.approx(flexion)


def test_without_an_object_the_grasp_metrics_say_no_contact(fmus):
    res = cosim.run(fmu_set(fmus), stop_time=0.2)
    m = grasp_metrics(res)
    assert set(m) == {name for name, _, _ in GRASP_METRICS}
    assert m["F_grip_end"] == 0.0 and m["pinch_per_tau"] == 0.0
    assert all(math.isnan(m[k]) for k in ("t_contact", "closing_A_contact", "closing_P_contact"))


@pytest.mark.parametrize("name", ["grasp_pinch", "grasp_cylinder"])
def test_the_design_study_files_are_studies_of_the_built_fmus(pythonfmu_fmus, name):
    """45 cases each, over the pulley ratio, the pretension and the tube friction, with one-way strings."""
    from finger_fmu.sweep import load_study

    study = load_study(ROOT / "examples" / "sweep" / f"{name}.toml", fmu_set(pythonfmu_fmus))
    assert len(study.cases) == 45
    assert set(study.columns) == {"Finger.r_pulley_P", "Finger.T0_S", "Finger.mu_S"}
    case = study.cases[0].start_values
    assert case["Finger"]["one_way[1,1]"] is True and case["Finger"]["object"] in (1, 3)
    assert {case["TorqueProfile"][f"kind[{i}]"] for i in (1, 2, 3)} == {3}


@pytest.mark.slow
def test_with_anatomical_limits_the_natural_finger_stays_in_its_range(native_fmus, tmp_path):
    """The cylinder at the maximal torques: without stops the natural MCP turns past 90 deg and the summary says
    why; with --anatomical-limits its end stop holds it (a few degrees into the compliant stop)."""
    args = [sys.executable, str(GRASP), "--fmus", str(native_fmus["Finger"].parent), "--no-figures"]
    args += ["--ramp", "1.0", "--hold", "0.2", "--ratios", "1", "--pinch-ramp", "0.2"]
    free = subprocess.run([*args, "--out", str(tmp_path / "free")], capture_output=True, text=True, timeout=600)
    held = subprocess.run(
        [*args, "--out", str(tmp_path / "held"), "--anatomical-limits"], capture_output=True, text=True, timeout=600
    )
    assert free.returncode == held.returncode == 0, free.stderr + held.stderr
    assert "past its anatomical 90 deg" in free.stdout and "--anatomical-limits stops it there" in free.stdout
    assert "held by its anatomical end stop" in held.stdout
    theta = results.read_csv(tmp_path / "held" / "cylinder.csv")["theta_A[1]"]
    assert np.degrees(theta.max()) < 95.0
