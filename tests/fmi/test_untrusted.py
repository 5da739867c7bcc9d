"""Untrusted input to Finger.fmu: serialized states from a file, value references, extreme parameters, and
steps that fail.  Every damaged state is refused with a message and the instance goes on as before."""

import os
import struct
import zlib

import numpy as np
import pytest
from conftest import paper_torques
from fmpy.fmi1 import FMICallException
from fmu_host import Host
from fmu_host import outputs as output_references

from finger_fmu.models.finger.tables import N_PAR

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
HEADER = 48  # models/finger/c/fp_state.c: magic, version, n_par, NX, NU, flags, integrator flags, start time, time
NX, NQUAD, NU = 114, 3, 12


def outputs(host):
    return host.slave.getReal(output_references(host))


def step_paper(host, k0, n, h=1e-3):
    """n paper steps from k0 h; the statuses (OK, or the status of the refusal)."""
    vrs = [host.vr[f"tau_A[{i}]"] for i in (1, 2, 3)]
    statuses = []
    for k in range(k0, k0 + n):
        status = host.status(host.slave.setReal, vrs, list(paper_torques([k * h])[0]))
        if status > WARNING:  # the native build in its error state (a refused initialization)
            statuses.append(status)
            continue
        try:
            host.slave.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            statuses.append(OK)
        except FMICallException as e:
            statuses.append(e.status)
    return statuses


def with_crc(blob: bytes) -> bytes:
    """The state with its CRC-32 made right again (a crafted, not a damaged, state)."""
    return blob[:-4] + struct.pack("<I", zlib.crc32(blob[:-4]))


def put_f64(blob: bytes, index: int, value: float) -> bytes:
    """Replace the index-th double after the header."""
    at = HEADER + 8 * index
    return with_crc(blob[:at] + struct.pack("<d", value) + blob[at + 8 :])


# doubles after the header: par[N_PAR], x[NX], quad, u, h, h_lu, eta, h_k, x_jac, u_jac, k_prev,
# then 7 counters; per link x holds 12 doubles, its position (3) and then its rotation matrix (9)
PAR, X, QUAD, U = 0, N_PAR, N_PAR + NX, N_PAR + NX + NQUAD
H = U + NU
XJ = H + 4


def negated(blob: bytes, index: int) -> bytes:
    """The state with the three doubles from index on (a row or column of a rotation matrix) negated: still
    orthonormal, of determinant -1, a reflection."""
    values = struct.unpack_from("<3d", blob, HEADER + 8 * index)
    for k, v in enumerate(values):
        blob = put_f64(blob, index + k, -v)
    return blob


@pytest.fixture
def saved(fmus):
    """An initialized instance 200 steps into the paper scenario, and its serialized state."""
    host = Host(fmus["Finger"])
    host.initialize()
    step_paper(host, 0, 200)
    state = host.slave.getFMUstate()
    blob = host.slave.serializeFMUstate(state)
    host.slave.freeFMUstate(state)
    yield host, bytes(blob)
    host.close()


def try_state(host, blob):
    """Restore blob; True when the FMU took it, False when it refused it (logged error or error status)."""
    n = len(host.messages)
    try:
        host.slave.setFMUstate(host.slave.deSerializeFMUstate(blob))
    except FMICallException as e:
        assert e.status in (ERROR, DISCARD), e.status
        return False
    refused = [m for s, m in host.messages[n:] if s >= ERROR]
    assert all(s < FATAL for s, _ in host.messages[n:])
    return not refused


def test_the_state_format_is_the_documented_one(saved):
    host, blob = saved
    assert blob[:8] == b"FINGERST" and struct.unpack_from("<II", blob, 8) == (3, N_PAR)
    assert struct.unpack_from("<II", blob, 16) == (NX, NU)
    assert len(blob) == HEADER + 8 * (N_PAR + NX + NQUAD + NU + 4 + NX + NU + 5 * NX) + 8 * 7 + 4
    assert struct.unpack("<I", blob[-4:])[0] == zlib.crc32(blob[:-4])
    par = np.frombuffer(blob, dtype="<f8", count=N_PAR, offset=HEADER)
    assert par[0] == 0.05  # M_A[1], value reference 0


SLOW = pytest.mark.slow  # the fast tier keeps a damage of each kind: the size, the CRC, a parameter
DAMAGES = [
    pytest.param(lambda b: b[:-1], "wrong size", id="truncated"),
    pytest.param(lambda b: b + b"\0", "wrong size", id="extended", marks=SLOW),
    pytest.param(lambda b: b"NOTSTATE" + b[8:], "not a serialized Finger state", id="magic", marks=SLOW),
    pytest.param(
        lambda b: with_crc(b[:8] + struct.pack("<I", 1) + b[12:]), "format version 1", id="version", marks=SLOW
    ),
    pytest.param(lambda b: b[:100] + bytes([b[100] ^ 1]) + b[101:], "CRC-32", id="bit flip"),
    pytest.param(lambda b: with_crc(b[:24] + struct.pack("<I", 9) + b[28:]), "unknown flags", id="flags", marks=SLOW),
    pytest.param(lambda b: put_f64(b, X + 5, float("nan")), "model state is not finite", id="nan", marks=SLOW),
    pytest.param(
        lambda b: put_f64(b, X + 3, 2.0), "orientation of link 1 is not a rotation", id="not a rotation", marks=SLOW
    ),
    pytest.param(lambda b: negated(b, X + 3), "orientation of link 1 is not a rotation", id="reflection"),
    pytest.param(
        lambda b: negated(b, XJ + 3 + 12), "orientation of link 2 is not a rotation", id="reflection in x_jac"
    ),
    pytest.param(lambda b: put_f64(b, H, -1e-3), "step sizes are out of range", id="negative h", marks=SLOW),
    pytest.param(lambda b: put_f64(b, H + 1, 2.0), "step sizes are out of range", id="h_lu 2 s", marks=SLOW),
    pytest.param(
        lambda b: put_f64(b, H + 1, 1e300), "integrator data is not finite or out of range", id="huge h_lu", marks=SLOW
    ),
    pytest.param(lambda b: put_f64(b, PAR, -1.0), "M_A[1] = -1.0 kg must be > 0", id="negative mass"),
    pytest.param(lambda b: put_f64(b, PAR + 1, 1e300), "M_A[2] = 1e+300 kg is outside", id="huge mass", marks=SLOW),
    pytest.param(lambda b: b"", "not a serialized Finger state", id="empty", marks=SLOW),
]
_CLEAN = {}


def clean_run(fmu):
    """The paper scenario in an instance no state was restored into, once per FMU: the statuses of steps 200 to
    249 and the outputs after them."""
    if str(fmu) not in _CLEAN:
        clean = Host(fmu, instance_name="clean")
        clean.initialize()
        step_paper(clean, 0, 200)
        _CLEAN[str(fmu)] = step_paper(clean, 200, 50), outputs(clean)
        clean.close()
    return _CLEAN[str(fmu)]


@pytest.mark.parametrize("damage, reason", DAMAGES)
def test_a_damaged_or_crafted_state_is_refused_with_its_reason_and_the_instance_goes_on(saved, fmus, damage, reason):
    host, blob = saved
    before = outputs(host)
    assert not try_state(host, damage(blob))
    assert reason in host.messages[-1][1], host.messages[-1]
    assert outputs(host) == before  # bit for bit: nothing of the refused state was used
    statuses, clean_outputs = clean_run(fmus["Finger"])
    assert step_paper(host, 200, 50) == statuses == [OK] * 50
    assert outputs(host) == clean_outputs


def with_flags(blob: bytes, flags: int) -> bytes:
    """The state with other flags (bit 0 initialized, bit 1 parameters refused) and its CRC made right again."""
    return with_crc(blob[:24] + struct.pack("<I", flags) + blob[28:])


@pytest.mark.parametrize(
    "craft, why",
    [
        (lambda b, vr: put_f64(b, PAR + vr["like[2]"], 2.0), "its like[2] = 2.0 is not a Boolean (0 or 1)"),
        (
            lambda b, vr: with_flags(put_f64(b, PAR + vr["stop_P[1]"], -1.0), 0),
            "its stop_P[1] = -1.0 is not a Boolean (0 or 1)",
        ),
        (lambda b, vr: with_flags(b, 3), "the Finger state's parameters (0 refused) contradict its flags (3)"),
        (lambda b, vr: with_flags(b, 0), "a Finger state from before initialization has integrator history"),
        (lambda b, vr: with_flags(b, 2), "a Finger state from before initialization has integrator history"),
    ],
    ids=[
        "Boolean 2.0",
        "Boolean -1.0 before initialization",
        "initialized and refused",
        "history before initialization",
        "history in a refused state",
    ],
)
def test_both_builds_refuse_a_crafted_state_in_the_same_words(saved, craft, why):
    """One C model checks a restored state in both builds (models/finger/c/finger_model.c): a state whose CRC is right but
    that no instance can have been in is refused with the same message, and the instance goes on unchanged."""
    host, blob = saved
    before = outputs(host)
    assert not try_state(host, craft(blob, host.vr))
    assert host.messages[-1] == (
        ERROR,
        f"fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: {why}; the instance keeps its state",
    )
    assert outputs(host) == before
    assert step_paper(host, 200, 5) == [OK] * 5


def test_a_refused_state_may_hold_parameters_that_pass_and_restores_as_refused(fmus):
    """The pythonfmu build refuses to initialise after a start time it could not refuse in fmi2SetupExperiment:
    its state says refused, with parameters that pass.  Both builds take such a state, as refused."""
    host = Host(fmus["Finger"])
    host.slave.setupExperiment(startTime=0.0)
    host.slave.enterInitializationMode()
    refused = with_flags(bytes(host.slave.serializeFMUstate(host.slave.getFMUstate())), 2)
    host.close()
    other = Host(fmus["Finger"], instance_name="other")
    other.initialize()
    assert try_state(other, refused)
    with pytest.raises(FMICallException) as e:
        other.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    assert e.value.status in (DISCARD, ERROR)  # pythonfmu: discard; native: a call in the error state
    assert other.messages[-1] == (
        ERROR,
        "doStep refused: its parameters were refused (see the errors logged at "
        "fmi2ExitInitializationMode); correct them after fmi2Reset",
    )
    other.close()


def run_forked(host, blobs):
    """Restore each blob in a child process of its own and step it on; per blob (exit status, taken, statuses,
    outputs finite).  A crash of the host shows as a signal in the exit status."""
    results = []
    for blob in blobs:
        r, w = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: restore, step, report, and leave without any clean-up
            os.close(r)
            code = 0
            try:
                taken = try_state(host, blob)
                statuses = step_paper(host, 200, 20)
                report = f"{int(taken)} {max(statuses)} {int(np.all(np.isfinite(outputs(host))))}"
            except BaseException as e:  # noqa: BLE001 - an FMI fatal or an assertion: report it
                report, code = f"exception {e!r}", 3
            os.write(w, report.encode())
            os._exit(code)
        os.close(w)
        report = b""
        while chunk := os.read(r, 4096):
            report += chunk
        os.close(r)
        _, status = os.waitpid(pid, 0)
        results.append((status, report.decode()))
    return results


def mutations(blob: bytes, seed: int = 14, n_random: int = 300, n_crafted: int = 100):
    """Seeded mutations of a valid state: (kind, bytes).  'random' damages bytes and leaves the CRC;
    'crafted' writes extreme values into fields and makes the CRC right again."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n_random):
        b = bytearray(blob)
        how = rng.integers(4)
        if how == 0:
            for at in rng.integers(0, len(b), rng.integers(1, 9)):
                b[at] ^= int(rng.integers(1, 256))
        elif how == 1:
            b = b[: rng.integers(0, len(b))]
        elif how == 2:
            b += bytes(rng.integers(0, 256, rng.integers(1, 64), dtype=np.uint8))
        else:
            at = int(rng.integers(0, len(b) - 8))
            b[at : at + 8] = bytes(rng.integers(0, 256, 8, dtype=np.uint8))
        out.append(("random", bytes(b)))
    n_doubles = (len(blob) - HEADER - 4 - 48) // 8
    extremes = [float("nan"), float("inf"), -float("inf"), 1e308, -1e308, 1e-308, 0.0, -0.0, 1e10, -1.0]
    for _ in range(n_crafted):
        how = rng.integers(3)
        if how == 0:  # a double field
            b = put_f64(blob, int(rng.integers(0, n_doubles)), extremes[rng.integers(len(extremes))])
        elif how == 1:  # a header word or a counter
            at = int(rng.choice([8, 12, 16, 20, 24, 28, len(blob) - 52 + 8 * int(rng.integers(6))]))
            b = with_crc(blob[:at] + struct.pack("<I", int(rng.integers(0, 2**32))) + blob[at + 4 :])
        else:  # a whole run of bytes, with a correct CRC
            at = int(rng.integers(0, len(blob) - 40))
            b = with_crc(blob[:at] + bytes(rng.integers(0, 256, 32, dtype=np.uint8)) + blob[at + 32 :])
        out.append(("crafted", b))
    return out


@pytest.mark.skipif(not hasattr(os, "fork"), reason="needs fork")
@pytest.mark.slow
def test_fuzzed_states_never_crash_never_fatal_and_damage_is_always_refused(saved):
    host, blob = saved
    cases = mutations(blob)
    results = run_forked(host, [b for _, b in cases])
    crashed = [(k, s, r) for (k, _), (s, r) in zip(cases, results) if s != 0]
    assert not crashed, crashed[:5]
    taken = {"random": 0, "crafted": 0}
    for (kind, b), (_, report) in zip(cases, results):
        accepted, worst, finite = (int(v) for v in report.split())
        assert worst in (OK, DISCARD, ERROR)  # never fmi2Fatal
        if kind == "random" and b != blob:
            assert not accepted  # a damaged state is never taken
        if accepted:
            taken[kind] += 1
            changed = [i for i in range(len(b)) if b[i] != blob[i]]
            in_inputs = all(HEADER + 8 * U <= i < HEADER + 8 * H for i in changed[:-4])  # bytes of u, and the CRC
            # a crafted state that was taken has finite outputs, unless it holds inputs the host could have set
            assert finite or (in_inputs and worst == DISCARD), (changed, worst)
    print(f"{len(cases)} mutations in as many processes: 0 crashes, 0 fmi2Fatal, accepted {taken}")


@pytest.mark.slow
def test_a_refused_step_leaves_the_integrator_as_it_was(fmus):
    clean = Host(fmus["Finger"], instance_name="clean")
    clean.initialize()
    step_paper(clean, 0, 300)
    host = Host(fmus["Finger"])
    host.initialize()
    step_paper(host, 0, 100)
    held = host.slave.getReal([host.vr["tau_A[1]"]])
    host.set_named({"tau_A[1]": 1e6})  # far more than the integrator can follow in 20000 steps
    with pytest.raises(FMICallException) as e:
        host.slave.doStep(currentCommunicationPoint=0.1, communicationStepSize=1e-3)
    assert e.value.status == DISCARD
    host.set_named({"tau_A[1]": held[0]})
    assert step_paper(host, 100, 200) == [OK] * 200
    assert outputs(host) == outputs(clean)  # bit for bit: step size, predictor, factors and counters rolled back
    host.close()
    clean.close()


def test_a_tiny_step_does_not_poison_the_next_ones(fmus):
    host = Host(fmus["Finger"])
    host.initialize()
    step_paper(host, 0, 100)
    try:
        host.slave.doStep(currentCommunicationPoint=0.1, communicationStepSize=1e-300)
    except FMICallException as e:
        assert e.status == DISCARD
    assert step_paper(host, 100, 500) == [OK] * 500
    host.close()


@pytest.mark.parametrize("vr", [2**32 - 1, 2**32 - 279, 2**31, 100000])
def test_value_references_outside_the_model_are_errors_not_other_variables(fmus, vr):
    host = Host(fmus["Finger"])
    host.initialize()
    n = len(host.md.modelVariables)
    # the native build answers fmi2Error; pythonfmu, which cannot, answers NaN and logs the error
    status = host.status(host.slave.getReal, [vr])
    assert status == ERROR or np.isnan(host.slave.getReal([vr])[0])
    assert host.messages[-1][0] == ERROR and f"value reference {vr}" in host.messages[-1][1]
    assert f"0..{n - 1}" in host.messages[-1][1] or f"{n - 1}" in host.messages[-1][1], host.messages[-1]
    assert host.status(host.slave.setReal, [vr], [1.0]) in (OK, ERROR) and host.messages[-1][0] == ERROR
    e_diss = host.vr["E_diss"]
    assert host.status(host.slave.setReal, [e_diss], [5.0]) in (OK, ERROR)  # an output cannot be set
    assert host.messages[-1][0] == ERROR and "E_diss" in host.messages[-1][1]
    assert host.slave.getReal([e_diss]) == [0.0]
    assert step_paper(host, 0, 10) == [OK] * 10
    host.close()


@pytest.mark.parametrize(
    "name, value, text",
    [
        ("M_A[1]", 1e300, "M_A[1] = 1e+300 kg is outside [1e-06, 10] kg"),
        ("theta0_P[2]", -1e300, "theta0_P[2] = -1e+300 rad is outside"),
        ("r_base_A[1]", 1e300, "r_base_A[1] = 1e+300 m is outside [-1, 1] m"),
        ("K_t_A[2]", 1e12, "K_t_A[2] = 1000000000000.0 N/m is outside [1, 1e+09] N/m"),
    ],
)
def test_extreme_finite_parameters_are_refused_with_the_range(fmus, name, value, text):
    """Refused with the range in the message: at fmi2SetReal (fmi2Error, the value kept) or at initialization."""
    host = Host(fmus["Finger"])
    host.slave.setupExperiment(startTime=0.0)
    host.slave.enterInitializationMode()
    if host.status(host.slave.setReal, [host.vr[name]], [value]) == ERROR:  # refused when set: the value kept
        assert host.slave.getReal([host.vr[name]]) != [value]
        assert host.status(host.slave.exitInitializationMode) == OK
    else:
        host.status(host.slave.exitInitializationMode)
        assert any(s == ERROR and "refuses to initialise" in m for s, m in host.messages)
        assert step_paper(host, 0, 1)[0] in (DISCARD, ERROR)
    assert any(s == ERROR and text in m for s, m in host.messages), host.text()
    host.close()


@pytest.mark.parametrize("start", [1e300, float("nan"), -float("inf"), 2e6])
def test_a_start_time_outside_the_model_range_is_refused(fmus, start):
    """The native build answers fmi2SetupExperiment with fmi2Error; pythonfmu, which cannot, logs the error and
    refuses to initialise.  Either way the instance's own state stays its own."""
    host = Host(fmus["Finger"])
    refused_at_setup = host.status(host.slave.setupExperiment, startTime=start) == ERROR
    assert any(s == ERROR and "start time" in m for s, m in host.messages), host.text()
    if not refused_at_setup:
        host.slave.enterInitializationMode()
        host.status(host.slave.exitInitializationMode)
        assert any(s == ERROR and "refuses to initialise" in m for s, m in host.messages), host.text()
        assert step_paper(host, 0, 1)[0] in (DISCARD, ERROR)
    assert host.restore(host.slave.serializeFMUstate(host.slave.getFMUstate()))
    host.close()
