"""TorqueProfile.fmu: prescribed joint torques tau[1..3] (N m), a model of its own.

Per channel i a profile kind and its numbers (all FMI parameters):
  kind 1, sine:   offset + amplitude sin(2 pi frequency t + phase)   (default: eqs 7-9)
  kind 2, step:   offset, and offset + height from t_start on
  kind 3, ramp:   offset until t_start, then linearly to offset + height over duration, then held
  kind 4, table:  piecewise-linear through the points of the string table[i],
                  "t1,v1; t2,v2; ..." (s, N m), held constant outside them
The outputs are exactly the profile value at the communication point reached
(after doStep(t, h): profile(t + h); before the first step: profile(start time)).

Nothing the host hands over is trusted: parameters are checked when the instance is
initialised, a doStep at a non-finite point or of a non-finite size is refused, a
restored state is checked completely before any of it is used (see pack_state), and
no exception reaches pythonfmu (which would turn it into fmi2Fatal).

Knows nothing of the finger: the two FMUs meet only through their variables.
"""
from __future__ import annotations

import json
import math
import struct
import zlib

import numpy as np
from pythonfmu import DefaultExperiment, Fmi2Causality, Fmi2Variability, Integer, String
from pythonfmu.enums import Fmi2Status

from .exit_guard import install as guard_exit
from .fmi_variables import Fmi2Slave, UnitReal

KINDS = {1: "sine", 2: "step", 3: "ramp", 4: "table"}
PAPER_AMPLITUDES = (0.001, 0.00025, 0.00005)  # N m, eqs 7-9: tau = A sin(pi t)
MAX_TABLE_CHARS = 1_000_000  # longest table[i] string (about 50 000 points)

# name, unit, default per channel, description
CHANNEL_PARAMETERS = (
    ("amplitude", "N.m", PAPER_AMPLITUDES, "sine amplitude of channel i"),
    ("frequency", "Hz", (0.5, 0.5, 0.5), "sine frequency of channel i"),
    ("phase", "rad", (0.0, 0.0, 0.0), "sine phase of channel i"),
    ("offset", "N.m", (0.0, 0.0, 0.0), "constant part of channel i (all kinds but table)"),
    ("height", "N.m", (0.0, 0.0, 0.0), "step or ramp height of channel i"),
    ("t_start", "s", (0.0, 0.0, 0.0), "time of the step, or start of the ramp, of channel i"),
    ("duration", "s", (1.0, 1.0, 1.0), "duration of the ramp of channel i"),
)
VALUE_NAMES = tuple(name for name, *_ in CHANNEL_PARAMETERS)


def shown(text, limit: int = 80) -> str:
    """Host text as it is echoed in a message: at most `limit` characters."""
    text = str(text)
    return text if len(text) <= limit else text[:limit] + f"... ({len(text)} characters)"


def parse_table(text: str) -> np.ndarray:
    """'t1,v1; t2,v2; ...' -> array (n, 2) with strictly increasing times; ValueError says what is wrong."""
    if len(text) > MAX_TABLE_CHARS:
        raise ValueError(f"the table has {len(text)} characters, more than {MAX_TABLE_CHARS}")
    rows = [r for r in text.replace("\n", ";").split(";") if r.strip()]
    if not rows:
        raise ValueError("the table is empty")
    pts = []
    for r in rows:
        parts = r.replace(" ", "").split(",")
        if len(parts) != 2:
            raise ValueError(f"point '{shown(r.strip())}' is not 't,value'")
        try:
            t, v = float(parts[0]), float(parts[1])
        except ValueError:
            raise ValueError(f"point '{shown(r.strip())}' is not two numbers") from None
        if not (math.isfinite(t) and math.isfinite(v)):
            raise ValueError(f"point '{shown(r.strip())}' is not finite")
        pts.append((t, v))
    pts = np.array(pts)
    if np.any(np.diff(pts[:, 0]) <= 0.0):
        raise ValueError("the times of the table must increase strictly")
    return pts


class Profile:
    """The torque profile of one channel; value(t) in N m (ValueError if it is not finite at t)."""

    def __init__(self, kind=1, amplitude=0.0, frequency=0.5, phase=0.0, offset=0.0, height=0.0, t_start=0.0,
                 duration=1.0, table="0,0"):
        if kind not in KINDS:
            raise ValueError(f"kind = {shown(kind)} is not one of "
                             + ", ".join(f"{k} ({v})" for k, v in KINDS.items()))
        for name, v in (("amplitude", amplitude), ("frequency", frequency), ("phase", phase), ("offset", offset),
                        ("height", height), ("t_start", t_start), ("duration", duration)):
            if not math.isfinite(v):
                raise ValueError(f"{name} = {v} is not a finite number")
        if kind == 3 and duration <= 0.0:
            raise ValueError(f"duration = {duration} s must be > 0 for a ramp")
        if len(table) > MAX_TABLE_CHARS:
            raise ValueError(f"the table has {len(table)} characters, more than {MAX_TABLE_CHARS}")
        self.kind, self.amplitude, self.frequency, self.phase = kind, amplitude, frequency, phase
        self.offset, self.height, self.t_start, self.duration = offset, height, t_start, duration
        self.points = parse_table(table) if kind == 4 else None

    def value(self, t: float) -> float:
        try:
            v = self._value(t)
        except (ValueError, OverflowError):  # math.sin(inf)
            v = math.nan
        if not math.isfinite(v):
            raise ValueError(f"the {KINDS[self.kind]} profile is not a finite number at t = {t} s")
        return v

    def _value(self, t: float) -> float:
        if self.kind == 1:
            return self.offset + self.amplitude * math.sin(2.0 * math.pi * self.frequency * t + self.phase)
        if self.kind == 2:
            return self.offset + (self.height if t >= self.t_start else 0.0)
        if self.kind == 3:
            s = min(max((t - self.t_start) / self.duration, 0.0), 1.0)
            return self.offset + self.height * s
        return float(np.interp(t, self.points[:, 0], self.points[:, 1]))


def build_profiles(kind, values, table, time):
    """(the three Profiles and their values at time, []) or (None, the problems, one string per channel)."""
    profiles, problems = [], []
    for i in range(3):
        try:
            p = Profile(kind[i], table=table[i], **{n: values[n][i] for n in VALUE_NAMES})
            p.value(time)
            profiles.append(p)
        except Exception as e:  # ValueError says what; anything else is reported the same way
            problems.append(f"channel {i + 1}: {e}")
    if problems:
        return None, problems
    return profiles, []


# -- the serialized state -------------------------------------------------------------
# magic (20 bytes) | format version, payload length, CRC-32 of the payload (<HII) | payload
# The payload is UTF-8 JSON: {"kind": [3 int], "values": {name: [3 float]}, "table": [3 str],
# "time": float, "initialized": bool, "tau": [3 float]}.  Floats are written by repr (NaN and
# Infinity as JSON's common extension), so a round trip is exact.
STATE_MAGIC = b"TORQUEPROFILE-STATE\0"
STATE_VERSION = 1
_HEADER = struct.Struct("<HII")
STATE_KEYS = ("kind", "values", "table", "time", "initialized", "tau")
FMI2_INTEGER = range(-2**31, 2**31)
# the largest payload a valid state can have: three tables of MAX_TABLE_CHARS, each character
# JSON-escaped to at most 6 bytes, plus the numbers
MAX_PAYLOAD_BYTES = 3 * 6 * MAX_TABLE_CHARS + 65536


class StateError(ValueError):
    """Why a state is refused."""


class RefusedState:
    """What fmi2DeSerializeFMUstate gives for bytes that are not a valid TorqueProfile state.

    fmi2SetFMUstate refuses it with its reason; it serializes again (as a state that says it was
    refused), so a host may treat it like any other state without an error.
    """

    def __init__(self, reason: str):
        self.reason = reason

    def __repr__(self):
        return f"RefusedState({self.reason!r})"


def pack_state(payload: dict) -> bytes:
    """The bytes of a serialized state holding payload (which must be JSON-serializable)."""
    body = json.dumps(payload, separators=(",", ":")).encode()
    return STATE_MAGIC + _HEADER.pack(STATE_VERSION, len(body), zlib.crc32(body)) + body


def _unique_keys(pairs):
    out = {}
    for k, v in pairs:
        if k in out:
            raise StateError(f"key '{shown(k)}' appears twice")
        out[k] = v
    return out


def unpack_state(data) -> dict | RefusedState:
    """The checked payload of a serialized state, or a RefusedState saying what is wrong (never raises)."""
    try:
        data = bytes(data)
        n = len(STATE_MAGIC) + _HEADER.size
        if data[:len(STATE_MAGIC)] != STATE_MAGIC:
            raise StateError("the bytes are not a serialized TorqueProfile state")
        if len(data) < n:
            raise StateError("the serialized state is truncated")
        version, size, crc = _HEADER.unpack_from(data, len(STATE_MAGIC))
        if version != STATE_VERSION:
            raise StateError(f"state format version {version}, this TorqueProfile reads version {STATE_VERSION}")
        if size > MAX_PAYLOAD_BYTES:
            raise StateError(f"the state says it holds {size} bytes, more than a TorqueProfile state can have")
        if len(data) - n != size:
            raise StateError(f"the state holds {len(data) - n} bytes after its header, its header says {size}")
        body = data[n:]
        if zlib.crc32(body) != crc:
            raise StateError("the checksum does not match: the state is damaged")
        try:
            payload = json.loads(body.decode(), object_pairs_hook=_unique_keys)
        except RecursionError:
            raise StateError("the state is nested too deeply") from None
        except (UnicodeDecodeError, json.JSONDecodeError) as e:
            raise StateError(f"the state is not readable ({shown(e)})") from None
        if isinstance(payload, dict) and set(payload) == {"refused"} and isinstance(payload["refused"], str):
            return RefusedState(f"it was serialized from a refused state ({shown(payload['refused'], 200)})")
        return check_payload(payload)
    except StateError as e:
        return RefusedState(str(e))
    except Exception as e:  # anything unforeseen is a refusal too, never an exception into pythonfmu
        return RefusedState(f"the state could not be read ({shown(repr(e))})")


def _is_number(x) -> bool:
    return type(x) in (int, float)


def _triple(value, what, check, one, many):
    if not isinstance(value, list) or len(value) != 3:
        raise StateError(f"{what} must be a list of 3 {many}")
    for i, x in enumerate(value):
        if not check(x):
            raise StateError(f"{what}[{i + 1}] = {shown(repr(x))} is not {one}")
    return list(value)


def check_payload(payload) -> dict:
    """The payload with every field checked and normalised; StateError says what is wrong.

    A state holds only what the instance could have held.  Its parameters get the checks of the
    setters (fmi2SetInteger/-Real/-String: integers in the range of fmi2Integer, numbers, strings of at
    most MAX_TABLE_CHARS characters), and an initialised state also those of
    fmi2ExitInitializationMode (build_profiles: kinds 1..4, finite numbers, tables that parse,
    a finite profile at the state's time).  Its time and outputs are finite, and the outputs of
    parameters that build are the profile at that time, bit for bit.
    """
    if not isinstance(payload, dict):
        raise StateError("the state is not a JSON object")
    unknown = [k for k in payload if k not in STATE_KEYS]
    if unknown:
        raise StateError(f"unknown key '{shown(unknown[0])}'")
    missing = [k for k in STATE_KEYS if k not in payload]
    if missing:
        raise StateError(f"the key '{missing[0]}' is missing")
    kind = _triple(payload["kind"], "kind", lambda x: type(x) is int and x in FMI2_INTEGER, "an fmi2Integer",
                   "fmi2Integers")
    values = payload["values"]
    if not isinstance(values, dict):
        raise StateError("values must be an object")
    unknown = [k for k in values if k not in VALUE_NAMES]
    if unknown:
        raise StateError(f"unknown parameter '{shown(unknown[0])}' in values")
    values = {name: [float(x) for x in _triple(values.get(name), name, _is_number, "a number", "numbers")]
              for name in VALUE_NAMES}
    table = _triple(payload["table"], "table", lambda x: isinstance(x, str) and len(x) <= MAX_TABLE_CHARS,
                    f"a string of at most {MAX_TABLE_CHARS} characters", "strings")
    time = payload["time"]
    if not (_is_number(time) and math.isfinite(time)):
        raise StateError(f"time = {shown(repr(time))} is not a finite number")
    time = float(time)
    initialized = payload["initialized"]
    if type(initialized) is not bool:
        raise StateError(f"initialized = {shown(repr(initialized))} is not true or false")
    tau = [float(x) for x in _triple(payload["tau"], "tau", lambda x: _is_number(x) and math.isfinite(x),
                                     "a finite number", "finite numbers")]
    profiles, problems = build_profiles(kind, values, table, time)
    if problems and initialized:
        raise StateError("an initialised state with parameters that do not initialise: " + "; ".join(problems))
    if profiles is not None:
        for i, p in enumerate(profiles):
            if p.value(time) != tau[i]:
                raise StateError(f"tau[{i + 1}] = {tau[i]} is not the profile at t = {time} s ({p.value(time)})")
    return {"kind": kind, "values": values, "table": table, "time": time, "initialized": initialized, "tau": tau}


class TorqueProfile(Fmi2Slave):
    """Prescribed active-joint torques for the finger: sine (the paper's eqs 7-9), step, ramp or table."""

    author = "finger-fmu"
    description = "Prescribed joint torques tau[1..3]: sine (default: the paper's eqs 7-9), step, ramp or table"
    version = "0.1.0"
    license = "MIT"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=5.0, step_size=1e-3)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        guard_exit(self.resources)
        self.kind = [1, 1, 1]
        self.values = {name: list(default) for name, _, default, _ in CHANNEL_PARAMETERS}
        self.table = ["0,0; 1,0", "0,0; 1,0", "0,0; 1,0"]
        self.time = 0.0
        self.start_problem = None  # why the start time of fmi2SetupExperiment was refused
        self.initialized = False
        self.profiles = None
        self.tau = [0.0, 0.0, 0.0]
        fixed = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        for i in range(3):
            self.register_variable(Integer(
                f"kind[{i + 1}]", description=f"profile of channel i: {', '.join(f'{k} = {v}' for k, v in KINDS.items())}",
                getter=lambda i=i: self.kind[i],
                setter=lambda v, i=i: self._set_parameter(f"kind[{i + 1}]", self.kind, i, int(v)), **fixed))
        for name, unit, _, description in CHANNEL_PARAMETERS:
            for i in range(3):
                self.register_variable(UnitReal(
                    f"{name}[{i + 1}]", unit=unit, description=description,
                    getter=lambda n=name, i=i: self.values[n][i],
                    setter=lambda v, n=name, i=i: self._set_parameter(f"{n}[{i + 1}]", self.values[n], i, float(v)),
                    **fixed))
        for i in range(3):
            self.register_variable(String(
                f"table[{i + 1}]", description="piecewise-linear points 't1,v1; t2,v2; ...' (s, N m) of channel i",
                getter=lambda i=i: self.table[i],
                setter=lambda v, i=i: self._set_parameter(f"table[{i + 1}]", self.table, i, str(v)), **fixed))
        for i in range(3):
            self.register_variable(UnitReal(
                f"tau[{i + 1}]", unit="N.m", causality=Fmi2Causality.output, variability=Fmi2Variability.continuous,
                description="torque of channel i at the current communication point", getter=lambda i=i: self.tau[i]))
        self._build()

    # -- parameters ------------------------------------------------------------------
    def _set_parameter(self, name, target, i, value):
        if self.initialized:
            self.log(f"{name} is a fixed parameter: set it before initialization; the value "
                     f"'{shown(value)}' is ignored", Fmi2Status.warning)
            return
        if isinstance(value, str) and len(value) > MAX_TABLE_CHARS:
            self.log(f"{name} refused: {len(value)} characters, more than {MAX_TABLE_CHARS}; the value "
                     f"'{shown(target[i])}' is kept", Fmi2Status.error)
            return
        target[i] = value
        self._build()

    def _build(self) -> list:
        """Build the three profiles from the parameters; returns the problems (empty when all are fine)."""
        self.profiles, problems = build_profiles(self.kind, self.values, self.table, self.time)
        if self.profiles is not None:
            self.tau = [p.value(self.time) for p in self.profiles]
        return problems

    # -- life cycle --------------------------------------------------------------------
    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        if not math.isfinite(start_time):
            self.start_problem = f"the start time {start_time} of fmi2SetupExperiment is not a finite number"
            self.log(self.start_problem, Fmi2Status.error)
            return
        self.start_problem = None
        self.time = float(start_time)
        self._build()

    def exit_initialization_mode(self):
        problems = self._build()
        if self.start_problem:
            problems.append(self.start_problem)
        for p in problems:
            self.log(f"invalid parameter: {p}", Fmi2Status.error)
        if problems:
            self.log(f"TorqueProfile instance '{shown(self.instance_name)}' refuses to initialise: correct the "
                     "parameters above after fmi2Reset (or in a new instance)", Fmi2Status.error)
        self.initialized = not problems

    def do_step(self, current_time, step_size):
        if not self.initialized:
            self.log("doStep refused: TorqueProfile is not initialised (see the parameter errors above)",
                     Fmi2Status.error)
            return False
        if not math.isfinite(current_time):
            self.log(f"doStep refused: the communication point {current_time} is not a finite number; "
                     "the outputs are kept", Fmi2Status.error)
            return False
        if not (math.isfinite(step_size) and step_size > 0.0):
            self.log(f"doStep refused: communication step size {step_size} must be a finite number > 0",
                     Fmi2Status.error)
            return False
        time = current_time + step_size
        try:
            if not math.isfinite(time):
                raise ValueError(f"the communication point reached, {current_time} + {step_size}, is not finite")
            tau = [p.value(time) for p in self.profiles]
        except ValueError as e:
            self.log(f"doStep refused at t = {current_time} over {step_size} s: {e}; the outputs are kept",
                     Fmi2Status.error)
            return False
        self.time, self.tau = time, tau
        return True

    # -- FMU state: parameters, time and outputs ---------------------------------------------------
    def _get_fmu_state(self):
        return {"kind": list(self.kind), "values": {k: list(v) for k, v in self.values.items()},
                "table": list(self.table), "time": self.time, "initialized": self.initialized,
                "tau": list(self.tau)}

    def _set_fmu_state(self, state):
        try:
            if isinstance(state, RefusedState):
                raise StateError(state.reason)
            state = check_payload(state)  # also an in-memory state: nothing of it is used unchecked
        except StateError as e:
            self.log(f"fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: {e}; TorqueProfile instance "
                     f"'{shown(self.instance_name)}' keeps its state", Fmi2Status.error)
            return
        profiles, _ = build_profiles(state["kind"], state["values"], state["table"], state["time"])
        self.kind, self.values, self.table = state["kind"], state["values"], state["table"]
        self.time, self.initialized, self.tau = state["time"], state["initialized"], state["tau"]
        self.profiles = profiles  # None: parameters that exitInitializationMode will refuse
        self.start_problem = None

    @staticmethod
    def _fmu_state_to_bytes(state) -> bytes:
        """Never raises (pythonfmu would make it fmi2Fatal): a state it cannot write becomes a refused one."""
        try:
            if isinstance(state, RefusedState):
                return pack_state({"refused": str(state.reason)})
            return pack_state(state)
        except Exception as e:
            try:
                return pack_state({"refused": f"the state could not be serialized ({shown(repr(e))})"})
            except Exception:
                return STATE_MAGIC  # reads back as a truncated, refused state

    @staticmethod
    def _fmu_state_from_bytes(data: bytes):
        """The checked state, or a RefusedState that fmi2SetFMUstate refuses with its reason (never raises)."""
        return unpack_state(data)
