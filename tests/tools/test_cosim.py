"""The co-simulation of TorqueProfile.fmu and Finger.fmu (the paper scenario) and the shipped inputs."""

import numpy as np
import pytest
from conftest import example, paper_torques, run
from figure_checks import check_all

from finger_fmu import cosim, plots, results
from finger_fmu.models.finger.tables import INPUTS, U_START

ROOT = __import__("pathlib").Path(__file__).resolve().parents[2]


def test_shipped_torques_are_eqs_7_to_9():
    table = results.read_csv(ROOT / "examples" / "paper_torques.csv")
    assert len(table) == 5001 and table["time"][-1] == 5.0
    tau = paper_torques(table["time"])
    for i in range(3):
        np.testing.assert_allclose(table[f"tau_A[{i + 1}]"], tau[:, i], rtol=1e-15, atol=1e-20)
    # every other input of the Finger has a column (fmpy warns of an input without one), at its start value
    names = [f"{name}[{i}]" for name, *_ in INPUTS[1:] for i in (1, 2, 3)]
    assert list(table.dtype.names) == ["time", *[f"tau_A[{i}]" for i in (1, 2, 3)], *names]
    for name, start in zip(names, U_START[3:]):
        assert np.all(table[name] == start), name


@pytest.fixture(scope="module")
def paper_cosim(fmus):
    """The paper scenario with the torques held over each step (zero-order hold), as conftest.run drives it."""
    return cosim.run(
        {"TorqueProfile": fmus["TorqueProfile"], "Finger": fmus["Finger"]},
        stop_time=2.0,
        step_size=1e-3,
        derivatives=False,
    )


def test_cosimulation_equals_the_finger_driven_directly(paper_cosim):
    t, direct = run(T=2.0)
    np.testing.assert_allclose(paper_cosim["time"], t, atol=1e-12)
    for k in (1, 2, 3):
        # the profile computes sin(2 pi f t) with f = 0.5 Hz: the same as sin(pi t) to rounding
        np.testing.assert_allclose(paper_cosim[f"tau_A[{k}]"], paper_torques(t)[:, k - 1], rtol=1e-12, atol=1e-20)
        np.testing.assert_allclose(paper_cosim[f"theta_A[{k}]"], direct["theta_A"][:, k - 1], atol=1e-9)
        np.testing.assert_allclose(paper_cosim[f"theta_P[{k}]"], direct["theta_P"][:, k - 1], atol=1e-9)


@pytest.mark.slow
def test_communication_steps_converge(fmus):
    pair = {"TorqueProfile": fmus["TorqueProfile"], "Finger": fmus["Finger"]}
    runs = {h: cosim.run(pair, stop_time=1.0, step_size=h, derivatives=False) for h in (1e-2, 1e-3, 1e-4)}
    ref = runs[1e-4]

    def deviation(h):
        sel = np.searchsorted(ref["time"], runs[h]["time"] - 1e-12)
        return max(np.abs(runs[h][f"theta_A[{i}]"] - ref[f"theta_A[{i}]"][sel]).max() for i in (1, 2, 3))

    assert deviation(1e-3) < 2e-3
    assert 5.0 < deviation(1e-2) / deviation(1e-3) < 20.0  # first order: the zero-order hold of the torques


def _with_special_values(result):
    """result and columns of the doubles a writer could get wrong: NaN, infinities, -0.0 (constant, and mixed
    with 0.0), the smallest subnormal, the largest double, 17-digit values, a constant column."""
    n = len(result)
    special = np.array(
        [
            np.nan,
            np.inf,
            -np.inf,
            -0.0,
            0.0,
            5e-324,
            1.7976931348623157e308,
            0.1,
            1 / 3,
            -2.2250738585072014e-308,
            123456789.12345679,
            1e22,
            2.0**-1074 * 3,
        ]
    )
    extra = {
        "special": np.resize(special, n),
        "minus_zero": np.full(n, -0.0),
        "constant": np.full(n, np.pi),
        "zeros": np.where(np.arange(n) % 2, 0.0, -0.0),
        "nan": np.full(n, np.nan),
        "tiny": np.full(n, 5e-324),
    }
    out = np.zeros(n, dtype=result.dtype.descr + [(k, float) for k in extra])
    for name in result.dtype.names:
        out[name] = result[name]
    for name, values in extra.items():
        out[name] = values
    return out


def _bits(result):
    return np.column_stack([result[n] for n in result.dtype.names]).view(np.uint64)


def test_result_csv_round_trips_bit_for_bit(paper_cosim, tmp_path):
    """write_csv (csv_text: Ryu's digits) writes what pyarrow's CSV writer makes of the whole table in one call,
    and read_csv gives back every double bit for bit."""
    import pyarrow as pa
    import pyarrow.csv as pacsv

    result = _with_special_values(paper_cosim)
    results.write_csv(result, tmp_path / "r.csv")
    pacsv.write_csv(
        pa.table({n: np.ascontiguousarray(result[n]) for n in result.dtype.names}), str(tmp_path / "writer.csv")
    )
    assert (tmp_path / "r.csv").read_bytes() == (tmp_path / "writer.csv").read_bytes()
    assert (tmp_path / "r.csv").read_bytes().startswith(b'"time","tau_A[1]"')
    back = results.read_csv(tmp_path / "r.csv")
    assert back.dtype.names == result.dtype.names
    np.testing.assert_array_equal(_bits(back), _bits(result))
    results.write_csv(result[:1], tmp_path / "one.csv")
    np.testing.assert_array_equal(_bits(results.read_csv(tmp_path / "one.csv")), _bits(result[:1]))


def test_result_parquet_round_trips_bit_for_bit(paper_cosim, tmp_path):
    result = _with_special_values(paper_cosim)
    results.write_result(result, tmp_path / "r.parquet")
    back = results.read_result(tmp_path / "r.parquet")
    assert back.dtype.names == result.dtype.names
    np.testing.assert_array_equal(_bits(back), _bits(result))
    results.write_result(result[:0], tmp_path / "empty.csv")  # the header only
    assert results.read_result(tmp_path / "empty.csv").dtype.names == result.dtype.names


@pytest.mark.slow
def test_paper_scenario_script_writes_csv_and_figures(fmus, tmp_path):
    import subprocess
    import sys

    out = tmp_path / "paper"
    res = subprocess.run(
        [
            sys.executable,
            str(ROOT / "examples" / "co_sim" / "paper_scenario.py"),
            "--stop",
            "0.2",
            "--fmus",
            str(fmus["Finger"].parent),
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr
    assert (out / "result.csv").exists() and str(out / "result.csv") in res.stdout
    for name in (
        "fig09_centres_of_mass",
        "fig10_string_extensions",
        "fig11_joint_angles",
        "input_torques",
        "joint_reactions",
        "power_bookkeeping",
    ):
        png = (out / f"{name}.png").read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20000


def test_log_messages_carry_the_instance_that_logged_them(fmus):
    """fmpy's logger proxy calls one process-wide logger; the Session tells instances apart by their environment."""
    from fmu_host import Host

    pair = {"TorqueProfile": fmus["TorqueProfile"], "Finger": fmus["Finger"]}
    with cosim.Session(pair) as first, cosim.Session(pair) as second:
        other = Host(fmus["TorqueProfile"])  # another host in the process: its logger becomes the proxy's target
        with pytest.raises(cosim.CoSimulationError) as e:
            first.run(stop_time=0.01, start_values={"TorqueProfile": {"kind[1]": 4, "table[1]": "0,1; 0,2"}})
        assert (
            "TorqueProfile",
            cosim.STATUS.index("error"),
            "invalid parameter: channel 1: the times of the table must increase strictly",
        ) in first.log
        assert "TorqueProfile [error] invalid parameter: channel 1: the times of the table" in str(e.value)
        assert not [m for n, _, m in first.log if n != "TorqueProfile"]
        assert second.log == [] and other.messages == []  # nothing went to the session created last, or the host
        before = list(first.log)
        with pytest.raises(cosim.CoSimulationError) as e:
            second.run(stop_time=0.01, start_values={"Finger": {"K_S[2,1]": -5.0, "M_A[1]": -1.0}})
        assert e.value.instance == "Finger"
        assert {n for n, s, _ in second.log if s >= 3} == {"Finger"}
        assert any(
            n == "Finger" and s == 3 and m.startswith("invalid parameter: M_A[1] = -1.0 kg must be > 0")
            for n, s, m in second.log
        )
        assert any("K_S[2,1] = -5.0" in m for _, _, m in second.log)
        assert "Finger [error] invalid parameter: M_A[1] = -1.0 kg" in str(e.value)
        assert first.log == before and other.messages == []
        other.close()


@pytest.mark.slow
def test_input_derivatives_make_the_coupling_second_order(fmus):
    """Where TorqueProfile gives output derivatives and Finger interpolates its inputs (the native build), the
    master passes them: the coupling error falls by ~100 per tenfold smaller step (order 2), against ~10 held."""
    pair = {"TorqueProfile": fmus["TorqueProfile"], "Finger": fmus["Finger"]}
    start = {"Finger": {"rtol": 1e-8}}  # the integrator's error well below the coupling's
    with cosim.Session(pair) as session:
        supported = session.instances["Finger"].md.coSimulation.canInterpolateInputs
        ref = session.run(1.0, 1e-4, start)
        runs = {h: session.run(1.0, h, start) for h in (1e-2, 1e-3)}

    def deviation(h):
        sel = np.searchsorted(ref["time"], runs[h]["time"] - 1e-12)
        return max(np.abs(runs[h][f"theta_A[{i}]"] - ref[f"theta_A[{i}]"][sel]).max() for i in (1, 2, 3))

    ratio = deviation(1e-2) / deviation(1e-3)
    assert (60.0 < ratio < 140.0) if supported else (5.0 < ratio < 20.0), ratio


def test_the_step_study_figure_reads_at_a_glance():
    """examples/co_sim/step_study.py's figure of the deviations it measured (native build, 0-5 s, atol 1e-10)."""
    study = example("co_sim/step_study.py")
    measured = ((3.908e-2, 1.487e-2, 7.269e-3, 2.868e-3, 1.427e-3), (5.596e-2, 1.435e-2, 3.618e-3, 5.789e-4, 1.437e-4))
    fig = study.figure({mode: dict(zip(study.STEPS, e)) for mode, e in zip(study.MODES, measured)}, 5.0, 1e-10)
    check_all(fig)
    plots.pyplot().close(fig)


def plain_master(fmus, stop_time, h):
    """The paper scenario co-simulated the plain way, as a reference for the lean cosim.Session: fmpy's
    FMU2Slave methods, one variable per getReal and setReal (and per derivative call, where the builds pass
    them), every recorded value read on its own; the rows of Session.run (time, Finger's inputs, outputs)."""
    from fmu_host import Host

    tp, finger = Host(str(fmus["TorqueProfile"]), "TorqueProfile"), Host(str(fmus["Finger"]), "Finger")
    try:
        for host in (tp, finger):
            host.slave.setupExperiment(startTime=0.0)
            host.slave.enterInitializationMode()
            host.slave.exitInitializationMode()
        slopes = finger.md.coSimulation.canInterpolateInputs and (tp.md.coSimulation.maxOutputDerivativeOrder or 0) >= 1
        reals = [v for v in finger.md.modelVariables if v.type == "Real"]
        names = [v.name for v in reals if v.causality == "input"] + [v.name for v in reals if v.causality == "output"]
        rows = []
        n = int(round(stop_time / h))
        for k in range(n + 1):
            t = k * h
            for i in (1, 2, 3):
                src, dst = [tp.vr[f"tau[{i}]"]], [finger.vr[f"tau_A[{i}]"]]
                finger.slave.setReal(dst, tp.slave.getReal(src))
                if slopes:
                    finger.slave.setRealInputDerivatives(dst, [1], tp.slave.getRealOutputDerivatives(src, [1]))
            rows.append([t] + [finger.slave.getReal([finger.vr[name]])[0] for name in names])
            if k < n:
                tp.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                finger.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        return names, np.array(rows)
    finally:
        tp.close()
        finger.close()


@pytest.mark.slow
def test_lean_master_equals_a_plain_master(fmus):
    """The Session's one call per FMU and step, through arrays made once, changes nothing: the joint angles
    within 1e-12 rad of the plain master's (issue 10), and in fact every recorded value the same double."""
    pair = {"TorqueProfile": fmus["TorqueProfile"], "Finger": fmus["Finger"]}
    names, reference = plain_master(pair, 1.0, 1e-3)
    lean = cosim.run(pair, stop_time=1.0, step_size=1e-3)
    assert lean.dtype.names == ("time", *names)
    angles = [n for n in names if n.startswith(("theta_A[", "theta_P["))]
    assert len(angles) == 6
    for name in angles:
        assert np.abs(lean[name] - reference[:, names.index(name) + 1]).max() <= 1e-12
    got = np.column_stack([lean[n] for n in lean.dtype.names])
    np.testing.assert_array_equal(got.view(np.uint64), reference.view(np.uint64))


def test_a_result_loads_in_pandas_a_spreadsheet_and_the_projects_reader(paper_cosim, tmp_path):
    """result.csv (RFC 4180: names with commas quoted) in pandas (exact with dtype=float), in
    the csv module as a spreadsheet reads it, and result.parquet in pandas; fmpy's reader cannot read a name
    with a comma (docs/results.md, noted here so that the page is updated when fmpy can), and reads the CSV with
    fmpy_names exactly."""
    import csv

    import pandas as pd
    from fmpy.util import read_csv as fmpy_read_csv

    result = paper_cosim
    results.write_csv(result, tmp_path / "result.csv")
    results.write_result(result, tmp_path / "result.parquet")
    names = list(result.dtype.names)
    assert "r_A[1,1]" in names
    exact_parser = (
        {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}
    )  # pandas 3: default
    exact = [
        pd.read_csv(tmp_path / "result.csv", dtype=float, **exact_parser),
        pd.read_parquet(tmp_path / "result.parquet"),
    ]
    for frame in exact:
        assert list(frame.columns) == names
        np.testing.assert_array_equal(frame.to_numpy().view(np.uint64), _bits(result))
    plain = pd.read_csv(tmp_path / "result.csv")  # pandas' defaults: equal numbers (a column of 0 and -0: integers)
    assert list(plain.columns) == names
    np.testing.assert_allclose(plain.to_numpy(dtype=float), _bits(result).view(np.float64), rtol=2e-16, atol=0)
    with open(tmp_path / "result.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == names and len(rows) == len(result) + 1 and all(len(r) == len(names) for r in rows)
    assert float(rows[-1][names.index("r_A[1,1]")]) == result["r_A[1,1]"][-1]
    with pytest.raises(ValueError, match="occurs more than once"):
        fmpy_read_csv(tmp_path / "result.csv")
    # with fmpy_names (--fmpy-names): fmpy's reader loads it; the project's reader gives the FMI names back
    results.write_csv(result, tmp_path / "fmpy.csv", fmpy_names=True)
    loaded = fmpy_read_csv(tmp_path / "fmpy.csv")
    assert loaded.dtype.names == tuple(results.fmpy_name(n) for n in names) and "r_A[1;1]" in loaded.dtype.names
    np.testing.assert_array_equal(_bits(loaded), _bits(result))
    back = results.read_csv(tmp_path / "fmpy.csv")
    assert back.dtype.names == result.dtype.names
    np.testing.assert_array_equal(_bits(back), _bits(result))
