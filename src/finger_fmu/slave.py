"""Finger.fmu: the pythonfmu facade of the finger pair (FMI 2.0 co-simulation).

A thin adapter: every variable is declared once from the tables of
``params.PARAMETERS`` and ``finger.OUTPUTS``; the physics is
``finger.FingerPair``.  Nothing here raises into the host: bad values are
logged through the FMI logger and the step is refused (fmi2Discard).
"""
from __future__ import annotations

import math
import operator

import numpy as np
from pythonfmu import Boolean, DefaultExperiment, Fmi2Causality, Fmi2Variability, Real
from pythonfmu.enums import Fmi2Status

from . import __version__
from .models.finger.binding import LIB
from .pythonfmu.exit_guard import install as guard_exit
from .models.finger.pair import INPUTS, OUTPUTS, STATE_INITIALIZED, STATE_PARAMETERS_REFUSED, FingerPair, StateError, StepError
from .pythonfmu.slave_base import Fmi2Slave, UnitReal
from .models.finger.tables import PARAMETERS, FingerParams, element_names

class Finger(Fmi2Slave):
    """Three-joint prosthetic finger driven by a natural finger through string-tubes."""

    author = "finger-fmu"
    description = ("Three-joint prosthetic finger actuated by the remaining natural finger through string-tube "
                   "(Bowden cable) mechanisms: multibond graph of two 3-link chains with compliant joints")
    version = __version__
    license = "MIT"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=5.0, step_size=1e-3)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        guard_exit(self.resources)
        self.params = FingerParams()
        self.model = FingerPair(self.params)
        self.initialized = False
        self.start_time = 0.0
        self.failed = False  # parameters were refused at initialization
        self.bad_start = False  # fmi2SetupExperiment was given a start time out of range
        self.bad_inputs = {}  # input name -> non-finite value, until replaced
        self._params_changed = False
        self._outputs_stale = False  # model.out must be recomputed (inputs or parameters changed)
        self._copy_pending = False  # model.out is current (a step wrote it), self._values not yet
        self._read_vrs, self._read = None, None  # the last getReal request and how to answer it (_reader)
        self._declare()
        # value of every Real by value reference (None for Booleans): getReal reads this list
        self._values = [float(v.getter()) if isinstance(v, Real) and vr < self._first_output else None
                        for vr, v in self.vars.items()]
        self._store_outputs()

    # -- variables ---------------------------------------------------------
    def _declare(self):
        for spec in PARAMETERS:
            for idx, name in zip(np.ndindex(*spec.shape), element_names(spec)):
                getter = (lambda s=spec.name, i=idx: self.params[s][i])
                setter = (lambda v, s=spec.name, i=idx, n=name, vr=len(self.vars): self._set_parameter(s, i, n, vr, v))
                common = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed,
                              description=spec.description, getter=getter, setter=setter)
                if spec.check == "boolean":
                    self.register_variable(Boolean(name, **common))
                else:
                    self.register_variable(UnitReal(name, unit=spec.unit, **common))
        self._calculated = []
        for side in "AP":
            for i in range(3):
                for k in range(3):
                    self.register_variable(UnitReal(
                        f"I_{side}[{i + 1},{k + 1}]", unit="kg.m2",
                        causality=Fmi2Causality.calculatedParameter, variability=Fmi2Variability.fixed,
                        description=f"principal moment of inertia of {'active' if side == 'A' else 'passive'} "
                                    f"link i about its body axis k through the centre of mass (Table 1)",
                        getter=lambda s=side, i=i, k=k: self.params.inertia(s)[i, k]))
                    self._calculated.append(len(self.vars) - 1)
        k = 0
        for name, unit, description, _start in INPUTS:
            for i in range(3):
                self.register_variable(UnitReal(
                    f"{name}[{i + 1}]", unit=unit, causality=Fmi2Causality.input,
                    variability=Fmi2Variability.continuous, description=description,
                    getter=lambda k=k: self.model.u[k],
                    setter=lambda v, k=k, vr=len(self.vars), n=f"{name}[{i + 1}]": self._set_input(k, vr, n, v)))
                k += 1
        self._first_output = len(self.vars)
        k = 0
        for block in OUTPUTS:
            for name, unit in zip(element_names(block), block.units()):
                self.register_variable(UnitReal(
                    name, unit=unit, causality=Fmi2Causality.output, variability=Fmi2Variability.continuous,
                    description=block.description, getter=lambda k=k: self._outputs()[k]))
                k += 1

    def _set_parameter(self, spec_name, idx, name, vr, value):
        if self.initialized:
            self.log(f"{name} is a fixed parameter: it can only be set before initialization; "
                     f"the value {value} is ignored", Fmi2Status.warning)
            return
        self.params.values[spec_name][idx] = value
        if self._values[vr] is not None:
            self._values[vr] = float(value)
        self._params_changed = True
        self._outputs_stale = True

    def _set_input(self, k, vr, name, value):
        self.model.u[k] = value
        self._values[vr] = float(value)
        if math.isfinite(value):
            self.bad_inputs.pop(name, None)
        else:
            self.bad_inputs[name] = value
        self._outputs_stale = True

    def _current(self) -> list:
        """The value of every Real by value reference, outputs up to date (recomputed only when something
        changed, copied from the model only when read)."""
        if self._outputs_stale:
            self._refresh()
        elif self._copy_pending:
            self._store_outputs()
        return self._values

    def _outputs(self) -> list:
        """Current output values (python floats)."""
        return self._current()[self._first_output:]

    def _refresh(self):
        if self._params_changed and not self.initialized:
            if not self.params.problems():
                self._rebuild()
            for vr in self._calculated:
                self._values[vr] = float(self.vars[vr].getter())
        self.model.update_outputs()
        self._store_outputs()

    def _store_outputs(self):
        self._values[self._first_output:] = self.model.out.tolist()
        self._outputs_stale = self._copy_pending = False

    def get_real(self, vrs):
        # one refresh for the whole request, and the values taken by a reader made once for the references a
        # host asks for every step (pythonfmu passes a new list each call), instead of a getter per variable
        values = self._current()
        if vrs != self._read_vrs:
            self._read_vrs, self._read = list(vrs), self._reader(vrs)
        if self._read is None:
            return super().get_real(vrs)  # Booleans asked for as Reals, or references outside the model
        return self._read(values)

    def _reader(self, vrs):
        """A function values -> [values[vr] for vr in vrs], a slice where vrs are consecutive; None unless every
        vr is a Real of the model."""
        if not vrs or not self.references(Real).issuperset(vrs):
            return None
        first, end = vrs[0], vrs[0] + len(vrs)
        if vrs == list(range(first, end)):
            return lambda values: values[first:end]
        pick = operator.itemgetter(*vrs)
        return (lambda values: [pick(values)]) if len(vrs) == 1 else (lambda values: list(pick(values)))

    def _rebuild(self):
        u = self.model.u.copy()
        self.model = FingerPair(self.params)
        self.model.u[:] = u
        self.model.time = self.start_time
        self._params_changed = False

    # -- FMI life cycle ------------------------------------------------------
    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        # pythonfmu 0.7.0 passes the start time only: a host's tolerance never reaches (nor loosens) rtol
        if not abs(start_time) <= LIB.time_limit:
            self.log(f"fmi2SetupExperiment: start time {start_time} s is not a finite number within "
                     f"+-{LIB.time_limit:g} s; Finger refuses to initialise", Fmi2Status.error)
            self.bad_start = True
            return
        self.bad_start = False
        self.start_time = self.model.time = float(start_time)

    def exit_initialization_mode(self):
        problems = [f"invalid parameter: {p}" for p in self.params.problems()]
        if self.bad_start:
            problems.append(f"the start time is outside +-{LIB.time_limit:g} s (see fmi2SetupExperiment)")
        if problems:
            for p in problems:
                self.log(p, Fmi2Status.error)
            self.log("Finger refuses to initialise: correct the parameters above after fmi2Reset (or in a new "
                     "instance)", Fmi2Status.error)
            self.failed = True
            return
        for w in self.params.warnings():
            self.log(w, Fmi2Status.warning)
        if self._params_changed:
            self._refresh()
        self._set_largest_step()
        self.initialized = True

    def _set_largest_step(self):
        """The longest communication step one doStep may take, s."""
        self._largest_step = LIB.max_steps * float(self.params["h_max"])

    def do_step(self, current_time: float, step_size: float) -> bool:
        if not self.initialized:
            why = "its parameters were refused" if self.failed else "it has not been initialised"
            self.log(f"doStep refused: {why}", Fmi2Status.error)
            return False
        if not (math.isfinite(step_size) and step_size > 0.0):
            self.log(f"doStep refused: communication step size {step_size} must be a finite number > 0",
                     Fmi2Status.error)
            return False
        largest = self._largest_step
        if step_size > largest:
            self.log(f"doStep refused: communication step size {step_size} s is larger than one call can take "
                     f"({LIB.max_steps} internal steps of at most h_max = {float(self.params['h_max'])} s = "
                     f"{largest} s); split it into smaller steps", Fmi2Status.error)
            return False
        if self.bad_inputs:
            bad = ", ".join(f"{n} = {v}" for n, v in self.bad_inputs.items())
            self.log(f"doStep refused: non-finite input {bad}; set finite values and step again", Fmi2Status.error)
            return False
        try:
            self.model.advance(step_size)
        except StepError as e:
            self.log(f"doStep refused at t = {current_time} over {step_size} s: {e}; the state is kept. "
                     "Reduce the inputs or the communication step, or loosen rtol/atol", Fmi2Status.error)
            return False
        self._copy_pending = True  # the step wrote model.out; self._values takes it when read
        return True

    # -- FMU state: the bytes of models/finger/c/fp_state.h, the same as the native Finger.fmu's ------------------
    def _get_fmu_state(self) -> bytes:
        flags = STATE_INITIALIZED * self.initialized | STATE_PARAMETERS_REFUSED * self.failed
        return self.model.get_state(self.params, flags, self.start_time)

    def _set_fmu_state(self, state):
        try:
            model, params, flags, start_time = FingerPair.from_state(state)
        except StateError as e:
            self.log(f"fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: {e}; the instance keeps its state",
                     Fmi2Status.error)
            return
        self.params, self.model = params, model
        self.initialized, self.failed = bool(flags & STATE_INITIALIZED), bool(flags & STATE_PARAMETERS_REFUSED)
        self.start_time = start_time
        names = [f"{name}[{i + 1}]" for name, *_ in INPUTS for i in range(3)]
        self.bad_inputs = {n: float(v) for n, v in zip(names, model.u) if not math.isfinite(v)}
        self._set_largest_step()
        for vr, var in self.vars.items():
            if self._values[vr] is not None and vr < self._first_output:
                self._values[vr] = float(var.getter())
        self._store_outputs()
        # before initialization the model is made from the parameters (as the native build does), not the state
        self._params_changed = self._outputs_stale = not self.initialized

    @staticmethod
    def _fmu_state_to_bytes(state) -> bytes:
        return state if isinstance(state, bytes) else b""  # never raise: that would be fmi2Fatal

    @staticmethod
    def _fmu_state_from_bytes(data) -> bytes:
        return bytes(data)  # checked, completely, by _set_fmu_state
