"""TorqueProfile: the profile model, and its FMU's outputs exactly at the communication points."""
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from fmu_host import Host
from finger_fmu.torque_profile import Profile, parse_table


def test_profiles():
    sine = Profile(1, amplitude=2.0, frequency=0.5, phase=0.1, offset=0.3)
    assert sine.value(0.7) == 0.3 + 2.0 * math.sin(math.pi * 0.7 + 0.1)
    step = Profile(2, offset=1.0, height=0.5, t_start=0.2)
    assert (step.value(0.1999), step.value(0.2)) == (1.0, 1.5)
    ramp = Profile(3, offset=1.0, height=2.0, t_start=1.0, duration=2.0)
    assert [ramp.value(t) for t in (0.5, 1.0, 2.0, 3.0, 9.0)] == [1.0, 1.0, 2.0, 3.0, 3.0]
    table = Profile(4, table="0,0; 1,2; 3,-2")
    assert [table.value(t) for t in (-1.0, 0.5, 1.0, 2.0, 5.0)] == [0.0, 1.0, 2.0, 0.0, -2.0]


@pytest.mark.parametrize("text, message", [("", "empty"), ("0,1; 0,2", "increase"), ("0;1", "not 't,value'"),
                                           ("0,nan", "not finite")])
def test_bad_tables_are_refused(text, message):
    with pytest.raises(ValueError, match=message):
        parse_table(text)


def test_fmu_validates(fmus):
    assert validate_fmu(str(fmus["TorqueProfile"])) == []


def test_default_is_the_papers_eqs_7_to_9_exactly_at_the_communication_points(fmus):
    res = simulate_fmu(str(fmus["TorqueProfile"]), stop_time=2.0, step_size=1e-3, output_interval=1e-3)
    t = res["time"]
    for i, a in enumerate((0.001, 0.00025, 0.00005)):
        assert np.array_equal(res[f"tau[{i + 1}]"], a * np.sin(2 * np.pi * 0.5 * t))


def test_step_ramp_and_table_through_the_fmu(fmus):
    start = {"kind[1]": 2, "height[1]": 0.5, "t_start[1]": 0.25,
             "kind[2]": 3, "height[2]": 2.0, "t_start[2]": 0.25, "duration[2]": 0.5,
             "kind[3]": 4, "table[3]": "0,0; 0.5,1; 1,0"}
    res = simulate_fmu(str(fmus["TorqueProfile"]), stop_time=1.0, step_size=0.125, output_interval=0.125,
                       start_values=start)
    np.testing.assert_array_equal(res["tau[1]"], np.where(res["time"] >= 0.25, 0.5, 0.0))
    np.testing.assert_array_equal(res["tau[2]"], np.clip((res["time"] - 0.25) / 0.5, 0, 1) * 2.0)
    np.testing.assert_array_equal(res["tau[3]"], np.interp(res["time"], [0, 0.5, 1], [0, 1, 0]))


def test_bad_table_is_logged_and_refused(fmus):
    host = Host(fmus["TorqueProfile"])
    host.slave.setupExperiment(startTime=0.0)
    host.slave.enterInitializationMode()
    host.slave.setInteger([host.vr["kind[2]"]], [4])
    host.slave.setString([host.vr["table[2]"]], ["0,1; 0,2"])
    host.slave.exitInitializationMode()
    assert "channel 2: the times of the table must increase strictly" in host.text()
    with pytest.raises(FMICallException) as e:
        host.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    assert e.value.status == 2
    host.close()


# -- untrusted input (issue 14): non-finite steps, kinds, restored states ------------------------------------
import json  # noqa: E402
import random  # noqa: E402
import struct  # noqa: E402
import zlib  # noqa: E402

from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

from finger_fmu import cosim  # noqa: E402
from finger_fmu.torque_profile import MAX_TABLE_CHARS, STATE_MAGIC, pack_state  # noqa: E402

OK, DISCARD, ERROR = 0, 2, 3
TAU = [f"tau[{i}]" for i in (1, 2, 3)]


class Instance:
    """A TorqueProfile instance whose messages (status, text) are its own (cosim.logging_callbacks)."""

    def __init__(self, fmu, name="tp"):
        md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.messages = []
        self.callbacks = cosim.logging_callbacks(lambda status, _c, text: self.messages.append((status, text)))
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu)),
                               modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=True)

    def initialize(self, start_time=0.0, **start):
        self.slave.setupExperiment(startTime=start_time)
        self.slave.enterInitializationMode()
        for name, value in start.items():
            if isinstance(value, str):
                self.slave.setString([self.vr[name]], [value])
            elif isinstance(value, int):
                self.slave.setInteger([self.vr[name]], [value])
            else:
                self.slave.setReal([self.vr[name]], [value])
        self.slave.exitInitializationMode()

    def step(self, t, h):
        """The status of fmi2DoStep(t, h)."""
        try:
            self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            return OK
        except FMICallException as e:
            return e.status

    def tau(self) -> bytes:
        """The outputs, bitwise."""
        return struct.pack("<3d", *self.slave.getReal([self.vr[n] for n in TAU]))

    def errors(self):
        return [m for s, m in self.messages if s == ERROR]

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()
        cosim.release_callbacks(self.callbacks)


@pytest.fixture
def tp(fmus):
    inst = Instance(fmus["TorqueProfile"])
    yield inst
    inst.close()


def test_non_finite_communication_points_and_steps_are_refused_and_the_outputs_kept(tp):
    tp.initialize()
    assert tp.step(0.0, 0.25) == OK
    kept = tp.tau()
    for t, h, says in [(math.nan, 1e-3, "the communication point nan is not a finite number"),
                       (math.inf, 1e-3, "the communication point inf is not a finite number"),
                       (-math.inf, 1e-3, "the communication point -inf is not a finite number"),
                       (0.25, math.nan, "communication step size nan must be a finite number > 0"),
                       (0.25, math.inf, "communication step size inf must be a finite number > 0"),
                       (0.25, 0.0, "communication step size 0.0 must be a finite number > 0"),
                       (1.7e308, 1.7e308, "the communication point reached, 1.7e+308 + 1.7e+308, is not finite")]:
        tp.messages.clear()
        assert tp.step(t, h) == DISCARD, (t, h)
        assert tp.tau() == kept, (t, h)  # bit for bit
        assert len(tp.errors()) == 1 and says in tp.errors()[0], (t, h, tp.messages)
    assert tp.step(0.25, 0.25) == OK  # the instance goes on, from the point it had reached
    assert struct.unpack("<3d", tp.tau()) == tuple(a * math.sin(math.pi * 0.5) for a in (0.001, 0.00025, 0.00005))


def test_a_profile_that_is_not_finite_refuses_the_step(tp):
    tp.initialize(**{"kind[2]": 2, "offset[2]": 1e308, "height[2]": 1e308, "t_start[2]": 0.5})
    assert tp.step(0.0, 0.25) == OK
    kept = tp.tau()
    assert tp.step(0.25, 0.25) == DISCARD and tp.tau() == kept
    assert "the step profile is not a finite number at t = 0.5 s; the outputs are kept" in tp.errors()[-1]


@pytest.mark.parametrize("kind", [0, 5, 9, -1, 2**31 - 1])
def test_kind_outside_1_to_4_is_refused_at_initialization(tp, kind):
    tp.initialize(**{"kind[2]": kind})
    assert tp.errors()[0] == (f"invalid parameter: channel 2: kind = {kind} is not one of 1 (sine), 2 (step), "
                              "3 (ramp), 4 (table)")
    assert "TorqueProfile instance 'tp' refuses to initialise" in tp.errors()[1]
    assert tp.step(0.0, 1e-3) == DISCARD


def test_non_finite_start_time_is_refused_at_initialization_and_an_over_long_table_when_set(tp):
    tp.slave.setupExperiment(startTime=math.inf)
    tp.slave.enterInitializationMode()
    tp.slave.setInteger([tp.vr["kind[3]"]], [4])
    tp.slave.setString([tp.vr["table[3]"]], ["0,0;" * (MAX_TABLE_CHARS // 4 + 1)])
    assert tp.slave.getString([tp.vr["table[3]"]]) == [b"0,0; 1,0"]
    tp.slave.exitInitializationMode()
    assert tp.errors() == [
        "the start time inf of fmi2SetupExperiment is not a finite number",
        f"table[3] refused: {MAX_TABLE_CHARS + 4} characters, more than {MAX_TABLE_CHARS}; the value '0,0; 1,0' is "
        "kept",
        "invalid parameter: the start time inf of fmi2SetupExperiment is not a finite number",
        "TorqueProfile instance 'tp' refuses to initialise: correct the parameters above after fmi2Reset (or in a new "
        "instance)"]
    assert tp.step(0.0, 1e-3) == DISCARD


def _state_at(tp, t=0.5):
    tp.initialize(**{"kind[3]": 4, "table[3]": "0,0; 1,2"})
    assert tp.step(0.0, t) == OK
    return tp.slave.serializeFMUstate(tp.slave.getFMUstate())


def test_state_round_trip_into_another_instance_is_exact(fmus, tp):
    blob = _state_at(tp)
    assert blob.startswith(STATE_MAGIC)
    other = Instance(fmus["TorqueProfile"], "other")
    other.initialize()
    other.slave.setFMUstate(other.slave.deSerializeFMUstate(blob))
    assert other.tau() == tp.tau() and other.errors() == []
    assert other.step(0.5, 0.25) == OK and tp.step(0.5, 0.25) == OK
    assert other.tau() == tp.tau() and struct.unpack("<3d", tp.tau())[2] == 1.5
    other.close()


def _payload(blob):
    return json.loads(blob[len(STATE_MAGIC) + 10:])


def _raw(body: bytes, version=1):
    return STATE_MAGIC + struct.pack("<HII", version, len(body), zlib.crc32(body)) + body


INIT = "an initialised state with parameters that do not initialise: "


def _refused(tp, blob, says):
    """Set the state of blob: it must be refused with `says` in the message, the instance unchanged."""
    kept = tp.tau()
    tp.messages.clear()
    tp.slave.setFMUstate(tp.slave.deSerializeFMUstate(blob))
    errors = tp.errors()
    assert len(errors) == 1 and says in errors[0] and errors[0].startswith(
        "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: "), (says, tp.messages)
    assert errors[0].endswith("TorqueProfile instance 'tp' keeps its state")
    assert tp.tau() == kept


def test_damaged_states_are_refused_and_the_instance_keeps_its_state(tp):
    blob = _state_at(tp)
    good = _payload(blob)

    def edit(**changes):
        p = json.loads(json.dumps(good))
        for k, v in changes.items():
            if v is KeyError:
                del p[k]
            else:
                p[k] = v
        return pack_state(p)

    body = blob[len(STATE_MAGIC) + 10:]
    cases = [
        (b"not a state", "the bytes are not a serialized TorqueProfile state"),
        (b"", "the bytes are not a serialized TorqueProfile state"),
        (STATE_MAGIC + b"\x01\x00", "the serialized state is truncated"),
        (_raw(body, version=2), "state format version 2, this TorqueProfile reads version 1"),
        (blob + b" ", f"holds {len(body) + 1} bytes after its header, its header says {len(body)}"),
        (blob[:-1], f"holds {len(body) - 1} bytes after its header"),
        (STATE_MAGIC + struct.pack("<HII", 1, 2**32 - 1, 0) + body, "more than a TorqueProfile state can have"),
        (blob[:-2] + bytes([blob[-2] ^ 1]) + blob[-1:], "the checksum does not match: the state is damaged"),
        (_raw(b"\xff\xfe{}"), "the state is not readable"),
        (_raw(b"[" * 100000 + b"]" * 100000), "the state is nested too deeply"),
        (_raw(body[:-1] + b',"time":1}'), "key 'time' appears twice"),
        (_raw(body.replace(b'"time":0.5', b'"time":NaN')), "time = nan is not a finite number"),
        (edit(tau=[math.inf, 0.0, 1.0]), "tau[1] = inf is not a finite number"),
        (_raw(body.replace(b'"time":0.5', b'"time":1e999')), "time = inf is not a finite number"),
        (_raw(b"[1, 2, 3]"), "the state is not a JSON object"),
        (edit(extra=1), "unknown key 'extra'"),
        (edit(time=KeyError), "the key 'time' is missing"),
        (edit(kind=[1, 9, 1]), INIT + "channel 2: kind = 9 is not one of 1 (sine), 2 (step), 3 (ramp), 4 (table)"),
        (edit(kind=[1, 1.0, 1]), "kind[2] = 1.0 is not an fmi2Integer"),
        (edit(kind=[True, 1, 1]), "kind[1] = True is not an fmi2Integer"),
        (edit(kind=[1, 2**31, 1], initialized=False), "kind[2] = 2147483648 is not an fmi2Integer"),
        (edit(kind=[1, 1]), "kind must be a list of 3 fmi2Integers"),
        (edit(kind={"1": 1}), "kind must be a list of 3 fmi2Integers"),
        (edit(values={**good["values"], "amplitude": [0.1, 0.2]}), "amplitude must be a list of 3 numbers"),
        (edit(values={**good["values"], "phase": [0.1, [0.2], 0.3]}), "phase[2] = [0.2] is not a number"),
        (edit(values={**good["values"], "offset": [0.1, "0.2", 0.3]}), "offset[2] = '0.2' is not a number"),
        (edit(values={**good["values"], "amplitude": [math.nan, 0.1, 0.1]}),
         INIT + "channel 1: amplitude = nan is not a finite number"),
        (edit(values={**good["values"], "mass": [1, 2, 3]}), "unknown parameter 'mass' in values"),
        (edit(values={k: v for k, v in good["values"].items() if k != "height"}), "height must be a list of 3"),
        (edit(values=[1, 2, 3]), "values must be an object"),
        (edit(table=["0,0", "0,0", 5]), "table[3] = 5 is not a string"),
        (edit(table=["0,0", "0,0", "0,1; 0,2"]), INIT + "channel 3: the times of the table must increase strictly"),
        (edit(table=["0,0", "0,0", "x" * (MAX_TABLE_CHARS + 1)]), "table[3] = 'xxxx"),
        (edit(kind=[3, 1, 4], values={**good["values"], "duration": [0.0, 1.0, 1.0]}),
         "channel 1: duration = 0.0 s must be > 0 for a ramp"),
        (edit(values={**good["values"], "frequency": [1e308, 0.5, 0.5]}),
         "channel 1: the sine profile is not a finite number at t = 0.5 s"),
        (edit(time="0.5"), "time = '0.5' is not a finite number"),
        (edit(initialized=1), "initialized = 1 is not true or false"),
        (edit(tau=[good["tau"][0], good["tau"][1], 1.25]), "tau[3] = 1.25 is not the profile at t = 0.5 s (1.0)"),
        (edit(tau=KeyError), "the key 'tau' is missing"),
        (pack_state({"refused": "something"}), "it was serialized from a refused state (something)"),
    ]
    for data, says in cases:
        _refused(tp, data, says)
    assert tp.step(0.5, 0.25) == OK and struct.unpack("<3d", tp.tau())[2] == 1.5  # still the original instance


def test_the_parameters_in_a_state_get_the_checks_of_initialization(fmus, tp):
    """The same ramp refused by fmi2ExitInitializationMode is refused inside a state, with the same words."""
    blob = _state_at(tp)
    p = _payload(blob)
    p["kind"][0], p["values"]["duration"][0] = 3, -1.0
    _refused(tp, pack_state(p), "channel 1: duration = -1.0 s must be > 0 for a ramp")
    other = Instance(fmus["TorqueProfile"], "other")
    other.initialize(**{"kind[1]": 3, "duration[1]": -1.0})
    assert other.errors()[0] == "invalid parameter: channel 1: duration = -1.0 s must be > 0 for a ramp"
    other.close()


def test_a_state_before_initialization_holds_what_the_setters_accept_and_restores_exactly(fmus, tp):
    """kind 9, NaN, a table that does not parse: refused at initialization, not in the state (issue 14: a state
    with kind = 9 was accepted and the next doStep was fmi2Fatal; now the next doStep is a refusal)."""
    tp.slave.setupExperiment(startTime=0.25)
    tp.slave.enterInitializationMode()
    tp.slave.setReal([tp.vr["offset[1]"]], [0.5])
    tp.slave.setInteger([tp.vr["kind[1]"], tp.vr["kind[3]"]], [9, 4])
    tp.slave.setReal([tp.vr["amplitude[2]"]], [math.nan])
    tp.slave.setString([tp.vr["table[3]"]], ["not a table"])
    blob = tp.slave.serializeFMUstate(tp.slave.getFMUstate())
    assert b'"kind":[9,1,4]' in blob and b"NaN" in blob
    other = Instance(fmus["TorqueProfile"], "other")
    other.initialize()
    other.slave.setFMUstate(other.slave.deSerializeFMUstate(blob))
    assert other.errors() == [] and other.tau() == tp.tau()  # the outputs of before the bad values, bit for bit
    assert struct.unpack("<d", other.tau()[:8])[0] == 0.5 + 0.001 * math.sin(math.pi * 0.25)
    other.slave.exitInitializationMode()
    tp.slave.exitInitializationMode()
    assert other.errors()[:3] == tp.errors()[:3] == [
        "invalid parameter: channel 1: kind = 9 is not one of 1 (sine), 2 (step), 3 (ramp), 4 (table)",
        "invalid parameter: channel 2: amplitude = nan is not a finite number",
        "invalid parameter: channel 3: point 'not a table' is not 't,value'"]
    assert other.step(0.25, 1e-3) == DISCARD and other.tau() == tp.tau()
    other.close()


def test_garbage_gives_a_placeholder_that_serializes_and_is_refused(tp):
    _state_at(tp)
    kept = tp.tau()
    placeholder = tp.slave.deSerializeFMUstate(b"\x00garbage" * 10)
    again = tp.slave.serializeFMUstate(placeholder)  # no error: the placeholder is a state like any other
    assert again.startswith(STATE_MAGIC)
    tp.slave.setFMUstate(placeholder)
    tp.slave.setFMUstate(tp.slave.deSerializeFMUstate(again))
    assert tp.errors() == [
        "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: the bytes are not a serialized TorqueProfile state; "
        "TorqueProfile instance 'tp' keeps its state",
        "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: it was serialized from a refused state (the bytes are not "
        "a serialized TorqueProfile state); TorqueProfile instance 'tp' keeps its state"]
    assert tp.tau() == kept
    tp.slave.freeFMUstate(placeholder)


def test_every_mutation_of_a_state_is_refused(tp):
    blob = _state_at(tp)
    kept = tp.tau()
    rng = random.Random(14)
    n = 300
    for _ in range(n):
        data = bytearray(blob)
        for _ in range(rng.choice((1, 1, 2, 8))):
            data[rng.randrange(len(data))] = rng.randrange(256)
        if bytes(data) == blob:
            data.append(0)
        tp.slave.setFMUstate(tp.slave.deSerializeFMUstate(bytes(data)))
    assert len(tp.errors()) == n and all("refused" in m for m in tp.errors())
    assert tp.tau() == kept


@pytest.mark.parametrize("name", ["TorqueProfile", "Finger"])
def test_instantiations_keep_no_copy_of_the_slave_class(fmus, name):
    """pythonfmu's binary re-executes the slave module per fmi2Instantiate; the built module creates no class."""
    import subprocess
    import sys
    from pathlib import Path

    bench = Path(__file__).resolve().parents[1] / "benchmarks" / "bench_instantiate.py"
    res = subprocess.run([sys.executable, str(bench), "--child", str(fmus[name]), "--cycles", "30"],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr  # 100 instances: the module's dict is still alive
    assert json.loads(res.stdout)["classes"] == 1
