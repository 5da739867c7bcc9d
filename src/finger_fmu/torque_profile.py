"""TorqueProfile.fmu: prescribed joint torques tau[1..3] (N m), a model of its own.

Per channel i a profile kind and its numbers (all FMI parameters):
  kind 1, sine:   offset + amplitude sin(2 pi frequency t + phase)   (default: eqs 7-9)
  kind 2, step:   offset, and offset + height from t_start on
  kind 3, ramp:   offset until t_start, then linearly to offset + height over duration, then held
  kind 4, table:  piecewise-linear through the points of the string table[i],
                  "t1,v1; t2,v2; ..." (s, N m), held constant outside them
The outputs are exactly the profile value at the communication point reached
(after doStep(t, h): profile(t + h); before the first step: profile(start time)).

Knows nothing of the finger: the two FMUs meet only through their variables.
"""
from __future__ import annotations

import json
import math

import numpy as np
from pythonfmu import DefaultExperiment, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, String
from pythonfmu.enums import Fmi2Status

from .exit_guard import install as guard_exit
from .fmi_variables import UnitReal

KINDS = {1: "sine", 2: "step", 3: "ramp", 4: "table"}
PAPER_AMPLITUDES = (0.001, 0.00025, 0.00005)  # N m, eqs 7-9: tau = A sin(pi t)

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


def parse_table(text: str) -> np.ndarray:
    """'t1,v1; t2,v2; ...' -> array (n, 2) with strictly increasing times; ValueError says what is wrong."""
    rows = [r for r in text.replace("\n", ";").split(";") if r.strip()]
    if not rows:
        raise ValueError("the table is empty")
    pts = []
    for r in rows:
        parts = r.replace(" ", "").split(",")
        if len(parts) != 2:
            raise ValueError(f"point '{r.strip()}' is not 't,value'")
        t, v = float(parts[0]), float(parts[1])
        if not (math.isfinite(t) and math.isfinite(v)):
            raise ValueError(f"point '{r.strip()}' is not finite")
        pts.append((t, v))
    pts = np.array(pts)
    if np.any(np.diff(pts[:, 0]) <= 0.0):
        raise ValueError("the times of the table must increase strictly")
    return pts


class Profile:
    """The torque profile of one channel; value(t) in N m."""

    def __init__(self, kind=1, amplitude=0.0, frequency=0.5, phase=0.0, offset=0.0, height=0.0, t_start=0.0,
                 duration=1.0, table="0,0"):
        if kind not in KINDS:
            raise ValueError(f"kind = {kind} is not one of {KINDS}")
        for name, v in (("amplitude", amplitude), ("frequency", frequency), ("phase", phase), ("offset", offset),
                        ("height", height), ("t_start", t_start), ("duration", duration)):
            if not math.isfinite(v):
                raise ValueError(f"{name} = {v} is not a finite number")
        if kind == 3 and duration <= 0.0:
            raise ValueError(f"duration = {duration} s must be > 0 for a ramp")
        self.kind, self.amplitude, self.frequency, self.phase = kind, amplitude, frequency, phase
        self.offset, self.height, self.t_start, self.duration = offset, height, t_start, duration
        self.points = parse_table(table) if kind == 4 else None

    def value(self, t: float) -> float:
        if self.kind == 1:
            return self.offset + self.amplitude * math.sin(2.0 * math.pi * self.frequency * t + self.phase)
        if self.kind == 2:
            return self.offset + (self.height if t >= self.t_start else 0.0)
        if self.kind == 3:
            s = min(max((t - self.t_start) / self.duration, 0.0), 1.0)
            return self.offset + self.height * s
        return float(np.interp(t, self.points[:, 0], self.points[:, 1]))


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
        self.initialized = False
        self.profiles = None
        self.tau = [0.0, 0.0, 0.0]
        fixed = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        for i in range(3):
            self.register_variable(Integer(
                f"kind[{i + 1}]", description=f"profile of channel i: {', '.join(f'{k} = {v}' for k, v in KINDS.items())}",
                getter=lambda i=i: self.kind[i], setter=lambda v, i=i: self._set(self.kind, i, int(v)), **fixed))
        for name, unit, _, description in CHANNEL_PARAMETERS:
            for i in range(3):
                self.register_variable(UnitReal(
                    f"{name}[{i + 1}]", unit=unit, description=description,
                    getter=lambda n=name, i=i: self.values[n][i],
                    setter=lambda v, n=name, i=i: self._set(self.values[n], i, float(v)), **fixed))
        for i in range(3):
            self.register_variable(String(
                f"table[{i + 1}]", description="piecewise-linear points 't1,v1; t2,v2; ...' (s, N m) of channel i",
                getter=lambda i=i: self.table[i], setter=lambda v, i=i: self._set(self.table, i, str(v)), **fixed))
        for i in range(3):
            self.register_variable(UnitReal(
                f"tau[{i + 1}]", unit="N.m", causality=Fmi2Causality.output, variability=Fmi2Variability.continuous,
                description="torque of channel i at the current communication point", getter=lambda i=i: self.tau[i]))
        self._build()

    def _set(self, target, i, value):
        if self.initialized:
            self.log("TorqueProfile parameters are fixed: set them before initialization; the value "
                     f"{value} is ignored", Fmi2Status.warning)
            return
        target[i] = value
        self._build()

    def _build(self) -> list:
        """Build the three profiles from the parameters; returns the problems (empty when all are fine)."""
        problems, profiles = [], []
        for i in range(3):
            try:
                profiles.append(Profile(self.kind[i], table=self.table[i],
                                        **{n: self.values[n][i] for n, *_ in CHANNEL_PARAMETERS}))
            except ValueError as e:
                problems.append(f"channel {i + 1}: {e}")
        self.profiles = profiles if not problems else None
        if self.profiles is not None:
            self.tau = [p.value(self.time) for p in self.profiles]
        return problems

    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        self.time = start_time
        self._build()

    def exit_initialization_mode(self):
        problems = self._build()
        for p in problems:
            self.log(f"invalid parameter: {p}", Fmi2Status.error)
        self.initialized = not problems

    def do_step(self, current_time, step_size):
        if not self.initialized:
            self.log("doStep refused: TorqueProfile is not initialised (see the parameter errors above)",
                     Fmi2Status.error)
            return False
        if not (math.isfinite(step_size) and step_size > 0.0):
            self.log(f"doStep refused: communication step size {step_size} must be a finite number > 0",
                     Fmi2Status.error)
            return False
        self.time = current_time + step_size
        self.tau = [p.value(self.time) for p in self.profiles]
        return True

    # -- FMU state: parameters, time and outputs (JSON, the pythonfmu default serialization) --
    def _get_fmu_state(self):
        return {"kind": list(self.kind), "values": {k: list(v) for k, v in self.values.items()},
                "table": list(self.table), "time": self.time, "initialized": self.initialized}

    def _set_fmu_state(self, state):
        try:
            self.kind, self.table = list(state["kind"]), list(state["table"])
            self.values = {k: list(v) for k, v in state["values"].items()}
            self.time, self.initialized = float(state["time"]), bool(state["initialized"])
        except (KeyError, TypeError, ValueError) as e:
            self.log(f"fmi2SetFMUstate refused: not a TorqueProfile state ({e!r})", Fmi2Status.error)
            return
        self._build()

    @staticmethod
    def _fmu_state_from_bytes(data: bytes):
        try:
            return json.loads(bytes(data).decode())
        except ValueError as e:  # raising here would be fmi2Fatal: _set_fmu_state reports it
            return {"invalid": str(e)}
