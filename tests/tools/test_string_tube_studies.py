"""The studies of the real string-tubes (issue 11, items 5 and 6): the co-simulation example
examples/co_sim/string_tubes.py on both builds, and the sweep metrics on cases whose answer is known."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import as_result, example, held_chain, run
from figure_checks import check_all

from finger_fmu import results
from finger_fmu.models.finger.tables import FingerParams
from finger_fmu.sweep.metrics import METRICS, metrics, range_of_motion, slack_fraction, tube_efficiency

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "co_sim" / "string_tubes.py"


# -- the metrics, on known cases ----------------------------------------------------------------------------


def quasi_static_pull(mu: float, wrap: float = 2.0):
    """held_chain of test_string_tubes: joint pair 1 pulled slowly through its tube against a spring load."""
    return as_result(
        *run(
            held_chain(R_load=0.025, mu_S=mu, wrap_S=wrap, v_eps_S=1e-5),
            T=2.0,
            torques=lambda t: np.outer(t, [0.02, 0.0, 0.0]),
        )
    )


def test_without_friction_the_tubes_lose_nothing():
    for result in (quasi_static_pull(0.0), as_result(*run(FingerParams(one_way=True, T0_S=0.05), T=2.0))):
        for i in (1, 2, 3):
            assert tube_efficiency(result, i) == 1.0


@pytest.mark.parametrize("mu, wrap", [(0.3, 2.0), (0.15, math.pi / 2)])
def test_a_quasi_static_pull_transmits_exp_minus_mu_wrap(mu, wrap):
    result = quasi_static_pull(mu, wrap)
    assert tube_efficiency(result, 1) == pytest.approx(math.exp(-mu * wrap), rel=1e-2)


def test_pretension_costs_efficiency_through_the_slacker_strings_friction():
    """With pretension both strings rub in their tubes while only their difference drives the joint: the pair's
    work efficiency falls below the tauter string's tension ratio e^(-mu wrap)."""
    capstan = math.exp(-0.15 * math.pi / 2)
    etas = [
        tube_efficiency(as_result(*run(FingerParams(one_way=True, T0_S=T0, mu_S=0.15), T=2.0)), 1)
        for T0 in (0.0, 0.05, 0.2)
    ]
    assert etas[0] == pytest.approx(capstan, rel=1e-2)  # one string slack: only the pulling one rubs
    assert capstan > etas[1] > etas[2] > 0.0


def test_range_of_motion_and_slack_fraction():
    t = np.linspace(0.0, 2.0, 2001)
    result = {
        "time": t,
        "theta_P[1]": np.sin(np.pi * t),
        "taut_S[1,1]": (t < 0.5).astype(float),
        "taut_S[1,2]": np.ones_like(t),
    }
    assert range_of_motion(result, "P", 1) == pytest.approx(2.0, rel=1e-6)
    assert slack_fraction(result, 1) == pytest.approx(0.75, abs=1e-3)  # slack from 0.5 s to 2 s


def test_the_sweep_metrics_hold_the_string_tube_columns():
    result = as_result(*run(FingerParams(one_way=True), T=0.5))
    row = metrics(result)
    assert sorted(row) == sorted(name for name, _, _ in METRICS)
    for i in (1, 2, 3):
        assert row[f"eta_tube[{i}]"] == 1.0 and 0.0 < row[f"slack_S[{i}]"] < 1.0 and row[f"rom_P[{i}]"] > 0.0


# -- the co-simulation example --------------------------------------------------------------------------------


@pytest.mark.slow
def test_the_example_runs_on_both_builds_and_its_outputs_make_sense(fmus, tmp_path):
    figures = fmus["build"] == "native"  # figures and animation once; the CSVs on both builds
    out = tmp_path / "out"
    args = [sys.executable, EXAMPLE, "--fmus", fmus["Finger"].parent, "--stop", "3.0", "--out", out]
    proc = subprocess.run(
        [str(a) for a in args + ([] if figures else ["--no-figures"])],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    assert "joint pair 1: passive range of motion" in proc.stdout
    real, ideal = results.read_csv(out / "result.csv"), results.read_csv(out / "ideal.csv")
    assert real["time"][-1] == ideal["time"][-1] == 3.0
    capstan = math.exp(-0.15 * math.pi / 2)
    slack = 0
    for i in (1, 2, 3):
        eta = real[f"eta_S[{i}]"]
        assert np.all((eta > 0.0) & (eta <= 1.0)) and eta.min() == pytest.approx(capstan, rel=1e-3)
        assert np.all(ideal[f"eta_S[{i}]"] == 1.0)
        for j in (1, 2):
            taut = real[f"taut_S[{i},{j}]"]
            assert set(np.unique(taut)) <= {0.0, 1.0} and np.all(ideal[f"taut_S[{i},{j}]"] == 1.0)
            assert np.all(real[f"F_S[{i},{j}]"][taut == 0.0] == 0.0)  # a slack string carries nothing
            assert np.all(real[f"F_S_P[{i},{j}]"][taut == 0.0] == 0.0) and real[f"F_S[{i},{j}]"].min() >= 0.0
            slack += np.count_nonzero(taut == 0.0)
    assert slack > 0.1 * len(real)  # pair 1 slackens where it pulls hardest
    lo, hi = FingerParams()["theta_min_A"], FingerParams()["theta_max_A"]
    assert np.any(real["tau_stop_A[1]"] < 0.0)  # joint 1 reaches 90 deg of flexion and is held there
    for i in (1, 2, 3):
        theta = real[f"theta_A[{i}]"]
        assert lo[i - 1] - 1e-3 < theta.min() and theta.max() < hi[i - 1] + 1e-3
        assert np.all(ideal[f"tau_stop_A[{i}]"] == 0.0)
    assert ideal["theta_A[1]"].max() > math.radians(150)  # the ideal model leaves the anatomical range
    if figures:
        for name in ("angles.png", "tensions.png", "efficiency.png", "finger.gif", "finger.x3d"):
            assert (out / name).stat().st_size > 1000, name
        assert (out / "angles.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    else:
        assert sorted(p.name for p in out.iterdir()) == ["ideal.csv", "result.csv"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]  # nothing written beside it


@pytest.fixture(scope="module")
def example_figures():
    """The example's three figures of a 3 s run of the model (the same settings as the example's)."""
    tubes = example("co_sim/string_tubes.py")
    parameters = tubes.real_parameters(0.05, 0.15, math.pi / 2)
    real, ideal = as_result(*run(FingerParams(**parameters), T=3.0)), as_result(*run(T=3.0))
    label = tubes.run_label(0.05, 0.15, math.pi / 2, 10.0)  # the longest label: with the torques' scale
    figs = [
        tubes.angles_figure(real, ideal, label),
        tubes.tensions_figure(real, label),
        tubes.efficiency_figure(real, 0.15, math.pi / 2),
    ]
    for fig in figs:
        fig.canvas.draw()
    yield figs
    from finger_fmu.plots import pyplot

    for fig in figs:
        pyplot().close(fig)


@pytest.mark.slow
def test_the_example_figures_read_at_a_glance(example_figures):
    for fig in example_figures:
        check_all(fig)


@pytest.mark.parametrize("script", ["co_sim/string_tubes.py", "sweep/tube_friction.py", "sweep/pulley_stiffness.py"])
@pytest.mark.slow
def test_the_examples_name_missing_fmus_in_one_line(script, tmp_path):
    (tmp_path / "empty").mkdir()
    proc = subprocess.run(
        [sys.executable, str(ROOT / "examples" / script), "--fmus", str(tmp_path / "empty")],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2 and "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert "missing" in proc.stderr and "Finger.fmu" in proc.stderr and "build_fmu.py" in proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty"]


# -- the design study examples/sweep/tube_friction.* ---------------------------------------------------------

STUDY = ROOT / "examples" / "sweep" / "tube_friction.toml"


@pytest.mark.slow
def test_the_tube_friction_study_maps_friction_and_pretension_to_efficiency_and_motion(fmus, tmp_path):
    """The study file as shipped (48 cases, one-way strings and anatomical limits in every case), and a smaller
    grid of it run on Dask: the metrics where the answer is known, and its figure reads at a glance."""
    from finger_fmu import sweep
    from finger_fmu.sweep.study import builds, model_variables, parse_study

    tomllib = pytest.importorskip("tomllib")
    pair = {"Finger": fmus["Finger"], "TorqueProfile": fmus["TorqueProfile"]}
    text = STUDY.read_text()
    doc = tomllib.loads(text)
    study = parse_study(doc, model_variables(pair), text, builds(pair))
    assert len(study.cases) == 48
    assert all(
        c.start_values["Finger"][f"one_way[{i},{j}]"] is True and c.start_values["Finger"]["anatomical_limits"] is True
        for c in study.cases
        for i in (1, 2, 3)
        for j in (1, 2)
    )
    doc["scenario"]["stop_time"] = 1.0
    doc["vary"]["parameters"] = {"Finger.mu_S": [0.0, 0.3], "Finger.wrap_S": [math.pi / 2], "Finger.T0_S": [0.0, 0.05]}
    small = parse_study(doc, model_variables(pair), text, builds(pair))
    with sweep.client_for(workers=1) as client:
        counts = sweep.run_study(small, pair, tmp_path / "out", client=client, progress=None)
    assert counts["failed"] == 0 and counts["ran"] == 4
    table = sweep.read_results(tmp_path / "out")
    rows = {(r["Finger.mu_S"], r["Finger.T0_S"]): r for r in table.to_pylist()}
    assert rows[0.0, 0.0]["eta_tube[1]"] == rows[0.0, 0.05]["eta_tube[1]"] == 1.0
    capstan = math.exp(-0.3 * math.pi / 2)
    assert rows[0.3, 0.0]["eta_tube[1]"] == pytest.approx(capstan, rel=0.05)  # one string pulls at a time
    assert rows[0.3, 0.05]["eta_tube[1]"] < rows[0.3, 0.0]["eta_tube[1]"]  # pretension rubs both strings
    assert rows[0.3, 0.05]["rom_P[3]"] < rows[0.0, 0.05]["rom_P[3]"]  # friction holds the passive finger back
    assert rows[0.0, 0.0]["slack_S[1]"] > rows[0.0, 0.05]["slack_S[1]"]  # pretension keeps strings taut
    fig = example("sweep/tube_friction.py").figure(table)
    check_all(fig)
    from finger_fmu.plots import pyplot

    pyplot().close(fig)
