"""TorqueProfile.fmu: prescribed joint torques tau[1..3] (N m), the pythonfmu facade of the model in C.

Per channel i a profile kind and its numbers (all FMI parameters):
  kind 1, sine:   offset + amplitude sin(2 pi frequency t + phase)   (default: eqs 7-9)
  kind 2, step:   offset, and offset + height from t_start on
  kind 3, ramp:   offset until t_start, then linearly to offset + height over duration, then held
  kind 4, table:  piecewise-linear through the points of the string table[i],
                  "t1,v1; t2,v2; ..." (s, N m), held constant outside them
The outputs are exactly the profile value at the communication point reached
(after doStep(t, h): profile(t + h); before the first step: profile(start time)).

A thin adapter, as slave.py is over the finger: the variables are declared once from CHANNEL_PARAMETERS;
the profiles, the checks of parameters, steps and restored states, their messages and the serialized state
are the C model of profile/ (tq_model.h), the same code as the native TorqueProfile.fmu's, so that the two
builds give the same outputs bit for bit, the same messages and the same state bytes.  The C model's
messages, life cycle and FMU state go through the shared base class (pythonfmu.slave_base.CModelSlave: '%'
escaped, every entry point guarded).  pythonfmu cannot return fmi2Error: a refusal here is fmi2OK with an
error message (fmi2Discard for doStep), where the native build returns fmi2Error.

Knows nothing of the finger: the two FMUs meet only through their variables.
"""
from __future__ import annotations

import ctypes
import weakref

import numpy as np
from pythonfmu import DefaultExperiment, Fmi2Causality, Fmi2Variability, Integer, String

from . import binding as profile
from ... import __version__
from ...pythonfmu.slave_base import CModelSlave, UnitReal
from .binding import KINDS, LIB, MAX_TABLE_CHARS, N_NUMBERS, NUMBER_NAMES, START_NUMBERS, STATE_MAGIC, text

__all__ = ["KINDS", "MAX_TABLE_CHARS", "STATE_MAGIC", "CHANNEL_PARAMETERS", "VARIABLE_TEXT", "Profile", "parse_table",
           "TorqueProfile"]

# name -> unit, description of the FMI variables; the names, their order and the start values are the C model's
_UNITS = {
    "amplitude": ("N.m", "sine amplitude of channel i"),
    "frequency": ("Hz", "sine frequency of channel i"),
    "phase": ("rad", "sine phase of channel i"),
    "offset": ("N.m", "constant part of channel i (all kinds but table)"),
    "height": ("N.m", "step or ramp height of channel i"),
    "t_start": ("s", "time of the step, or start of the ramp, of channel i"),
    "duration": ("s", "duration of the ramp of channel i"),
}
if set(_UNITS) != set(NUMBER_NAMES):
    raise ImportError(f"TorqueProfile: the C model's numbers {NUMBER_NAMES} are not the variables {tuple(_UNITS)}")
# name, unit, start value per channel, description
CHANNEL_PARAMETERS = tuple((n, _UNITS[n][0], START_NUMBERS[n], _UNITS[n][1]) for n in NUMBER_NAMES)
VALUE_NAMES = NUMBER_NAMES
# description of the other variables (every channel i = 1..3)
VARIABLE_TEXT = {
    "kind": "profile of channel i: " + ", ".join(f"{k} = {v}" for k, v in KINDS.items()),
    "table": "piecewise-linear points 't1,v1; t2,v2; ...' (s, N m) of channel i",
    "tau": "torque of channel i at the current communication point",
}


# -- single profiles (the tests, plots): thin wrappers over the C functions ------------------------------------
class Profile:
    """The torque profile of one channel, made by the C model; value(t) in N m, slope(t) in N m/s.
    ValueError (the model's words) for parameters it refuses, or a value that is not finite at t."""

    def __init__(self, kind=1, amplitude=0.0, frequency=0.5, phase=0.0, offset=0.0, height=0.0, t_start=0.0,
                 duration=1.0, table="0,0"):
        given = dict(amplitude=amplitude, frequency=frequency, phase=phase, offset=offset, height=height,
                     t_start=t_start, duration=duration)
        numbers = (ctypes.c_double * N_NUMBERS)(*(float(given[n]) for n in NUMBER_NAMES))
        why = ctypes.create_string_buffer(1024)
        self._p = LIB.tp_new(int(kind), numbers, str(table).encode("utf-8", "surrogatepass"), why, len(why))
        if not self._p:
            raise ValueError(text(why.value))
        self._free = weakref.finalize(self, LIB.tp_free, self._p)
        self.kind = int(kind)

    def value(self, t: float) -> float:
        v, why = ctypes.c_double(), ctypes.create_string_buffer(1024)
        if LIB.tp_eval(self._p, float(t), ctypes.byref(v), why, len(why)):
            raise ValueError(text(why.value))
        return v.value

    def slope(self, t: float) -> float:
        return LIB.tp_derivative(self._p, float(t))

    @property
    def points(self) -> np.ndarray | None:
        """(n, 2) times (s) and values (N m) of a table, None for the other kinds."""
        n = LIB.tp_points(self._p, None, None)
        if n == 0:
            return None
        t, v = np.zeros(n), np.zeros(n)
        doubles = ctypes.POINTER(ctypes.c_double)
        LIB.tp_points(self._p, t.ctypes.data_as(doubles), v.ctypes.data_as(doubles))
        return np.column_stack([t, v])


def parse_table(text: str) -> np.ndarray:
    """'t1,v1; t2,v2; ...' -> array (n, 2) with strictly increasing times; ValueError says what is wrong."""
    return Profile(4, table=text).points


# -- the FMU -----------------------------------------------------------------------------------------------
class TorqueProfile(CModelSlave):
    """Prescribed active-joint torques for the finger: sine (the paper's eqs 7-9), step, ramp or table."""

    author = "finger-fmu"
    description = "Prescribed joint torques tau[1..3]: sine (default: the paper's eqs 7-9), step, ramp or table"
    version = __version__
    license = "MIT"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=5.0, step_size=1e-3)

    binding, prefix = profile, "tq"  # the C model: life cycle, checks, messages and FMU state

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        m = self._m
        fixed = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        for i in range(3):
            self.register_variable(Integer(
                f"kind[{i + 1}]", description=VARIABLE_TEXT["kind"],
                getter=lambda i=i: LIB.tq_kind(m, i),
                setter=lambda v, i=i: LIB.tq_set_kind(m, i, int(v), self.initialized), **fixed))
        for j, (name, unit, _, description) in enumerate(CHANNEL_PARAMETERS):
            for i in range(3):
                self.register_variable(UnitReal(
                    f"{name}[{i + 1}]", unit=unit, description=description,
                    getter=lambda j=j, i=i: LIB.tq_number(m, j, i),
                    setter=lambda v, j=j, i=i: LIB.tq_set_number(m, j, i, float(v), self.initialized), **fixed))
        for i in range(3):
            self.register_variable(String(
                f"table[{i + 1}]", description=VARIABLE_TEXT["table"],
                getter=lambda i=i: text(LIB.tq_table(m, i)), setter=lambda v, i=i: self._set_table(i, v), **fixed))
        for i in range(3):
            self.register_variable(UnitReal(
                f"tau[{i + 1}]", unit="N.m", causality=Fmi2Causality.output, variability=Fmi2Variability.continuous,
                description=VARIABLE_TEXT["tau"],
                getter=lambda i=i: LIB.tq_tau(m, i)))

    def _set_table(self, i, value):
        data = str(value).encode("utf-8", "surrogatepass")  # not UTF-8: the model refuses it with a message
        LIB.tq_set_table(self._m, i, data, len(data), self.initialized)
