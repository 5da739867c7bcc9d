"""A fixed-step co-simulation master for FMI 2.0 co-simulation FMUs, on fmpy.

At every communication point t the outputs of each connection's source are
copied to the destination's input, then every FMU steps from t to t + h (a
Jacobi master; the inputs are held over the step, as FMI co-simulation
prescribes).  `Session` instantiates the FMUs once and re-uses them (fmi2Reset
between runs); `run` is one session of one run.  Needs the 'fmu' extra (fmpy).
"""
from __future__ import annotations

import itertools
import shutil
from ctypes import byref, c_void_p
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException, calloc, free
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

# the paper scenario: TorqueProfile.tau[i] drives Finger.tau_A[i]
PAPER_CONNECTIONS = tuple(("TorqueProfile", f"tau[{i}]", "Finger", f"tau_A[{i}]") for i in (1, 2, 3))
STATUS = ("ok", "warning", "discard", "error", "fatal", "pending")  # fmi2Status by value


class CoSimulationError(FMICallException):
    """An FMI call of one instance failed: which instance, when, and what the FMUs logged in the run."""

    def __init__(self, instance: str, time: float, cause: FMICallException, log: list):
        super().__init__(cause.function, cause.status)
        self.instance, self.time, self.log = instance, time, list(log)

    def __str__(self):
        logged = "; ".join(f"{name} [{STATUS[status]}] {text}" for name, status, text in self.log if status > 0)
        return (f"{self.instance}: {super().__str__()[:-1]} at t = {self.time} s"
                + (f"; the FMUs logged: {logged}" if logged else ""))


class Instance:
    """One instantiated FMU: its variables by name, an FMU2Slave; its log messages go to `log`."""

    def __init__(self, name: str, fmu: Path, log: list):
        self.name = name
        self.md = read_model_description(str(fmu))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.unzip_dir = extract(str(fmu))
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self._callbacks = logging_callbacks(lambda status, _category, message: log.append((name, status, message)))
        try:
            self.slave.instantiate(callbacks=self._callbacks, loggingOn=True)
        except BaseException:
            release_callbacks(self._callbacks)
            shutil.rmtree(self.unzip_dir, ignore_errors=True)
            raise
        self.fresh = True  # False once initialised: the next initialize() resets first

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def initialize(self, start_time: float, start_values: dict | None = None) -> None:
        """fmi2Reset (unless fresh), setup, the start values {variable: value}, initialisation."""
        if not self.fresh:
            self.slave.reset()
        self.fresh = False
        self.slave.setupExperiment(startTime=start_time)
        self.slave.enterInitializationMode()
        by_type = {}
        for name, value in (start_values or {}).items():
            by_type.setdefault(self.variables[name].type, []).append((self.vr(name), value))
        for kind, pairs in by_type.items():
            vrs = [vr for vr, _ in pairs]
            if kind == "Real":
                self.slave.setReal(vrs, [float(v) for _, v in pairs])
            elif kind == "Boolean":
                self.slave.setBoolean(vrs, [bool(v) for _, v in pairs])
            elif kind == "Integer":
                self.slave.setInteger(vrs, [int(v) for _, v in pairs])
            else:
                self.slave.setString(vrs, [str(v) for _, v in pairs])
        self.slave.exitInitializationMode()

    def outputs(self) -> list:
        return [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]

    def inputs(self) -> list:
        return [v.name for v in self.md.modelVariables if v.causality == "input" and v.type == "Real"]

    def close(self) -> None:
        try:
            self.slave.terminate()
            self.slave.freeInstance()
        finally:
            release_callbacks(self._callbacks)
            shutil.rmtree(self.unzip_dir, ignore_errors=True)  # as fmpy's simulate_fmu does


# -- log messages, attributed to the instance that logged them ------------------------------
# fmpy's addLoggerProxy replaces the logger of a callbacks struct by one C function that formats the
# message (as the printf format the FMI 2.0 logger contract makes it) and hands it to ONE
# process-wide Python logger: the one of the struct proxied last.  A logger closure per instance
# therefore receives every instance's messages once a later instance has been created.  Instead
# every struct made here points to the same dispatcher, and tells its instance apart by the
# fmi2ComponentEnvironment it carries (an FMU passes it back with every message).
_SINKS: dict = {}  # componentEnvironment -> sink(status, category, message)
_ENVIRONMENTS = itertools.count(1)


def _dispatch(env, instance_name, status, category, message):
    sink = _SINKS.get(env)
    if sink is None:  # not an instance of ours: print it as fmpy's default logger would
        from fmpy.fmi2 import printLogMessage

        printLogMessage(env, instance_name, status, category, message)
        return
    sink(int(status), (category or b"").decode(errors="replace"), (message or b"").decode(errors="replace"))


_DISPATCH = fmi2CallbackLoggerTYPE(_dispatch)


def _install_dispatcher() -> None:
    """Make the dispatcher the target of fmpy's logger proxy again (another host may have replaced it)."""
    from fmpy.logging import addLoggerProxy

    probe = fmi2CallbackFunctions()
    probe.logger = _DISPATCH
    addLoggerProxy(byref(probe))


def logging_callbacks(sink) -> fmi2CallbackFunctions:
    """fmi2 callbacks whose log messages, formatted by fmpy's proxy, go to sink(status, category, message).

    Each call gets its own componentEnvironment, so the messages of every instance instantiated with
    its own callbacks reach its own sink, however many instances the process has.  Keep the struct
    alive while the instance lives; release_callbacks() after fmi2FreeInstance.
    """
    from fmpy.logging import addLoggerProxy

    env = next(_ENVIRONMENTS)
    _SINKS[env] = sink
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _DISPATCH
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    callbacks.componentEnvironment = c_void_p(env)
    addLoggerProxy(byref(callbacks))
    return callbacks


def release_callbacks(callbacks: fmi2CallbackFunctions) -> None:
    """Forget the sink of callbacks made by logging_callbacks (its messages are then printed)."""
    _SINKS.pop(callbacks.componentEnvironment, None)


class Session:
    """The FMUs instantiated once; every run() resets them, sets its start values and co-simulates.

    fmus: {instance name: path to .fmu}; connections: (source, output, destination, input) tuples;
    record: the instance whose inputs and outputs run() returns.  `log` holds the (instance, fmi2Status,
    message) the FMUs logged during the last run.  A context manager: leaving it frees the instances.
    """

    def __init__(self, fmus: dict, connections=PAPER_CONNECTIONS, record: str = "Finger"):
        self.log = []
        self.instances = {}
        self.connections, self.record = tuple(connections), record
        try:
            for name, path in fmus.items():
                self.instances[name] = Instance(name, Path(path), self.log)
        except BaseException:
            self.close()
            raise

    def run(self, stop_time=5.0, step_size=1e-3, start_values=None, start_time=0.0) -> np.ndarray:
        """Co-simulate; a structured array: time, then the inputs and outputs of the recorded instance.

        start_values: {instance name: {variable: value}}.  A refused FMI call raises CoSimulationError.
        """
        self.log.clear()
        _install_dispatcher()
        start_values = start_values or {}
        inst = self.instances
        current, t = None, start_time
        try:
            for current, i in inst.items():
                i.initialize(start_time, start_values.get(current))
            links = [(inst[a].slave, inst[a].vr(va), inst[b].slave, inst[b].vr(vb))
                     for a, va, b, vb in self.connections]
            rec = inst[self.record]
            names = rec.inputs() + rec.outputs()
            vrs = [rec.vr(n) for n in names]
            n_steps = int(round((stop_time - start_time) / step_size))
            rows = np.empty((n_steps + 1, len(names) + 1))
            for k in range(n_steps + 1):
                t = start_time + k * step_size
                current = None
                for src, vs, dst, vd in links:
                    dst.setReal([vd], src.getReal([vs]))
                rows[k, 0] = t
                rows[k, 1:] = rec.slave.getReal(vrs)
                if k == n_steps:
                    break
                for current, i in inst.items():
                    i.slave.doStep(currentCommunicationPoint=t, communicationStepSize=step_size)
        except FMICallException as e:
            raise CoSimulationError(current or "connection", t, e, self.log) from e
        result = np.zeros(n_steps + 1, dtype=[("time", float)] + [(n, float) for n in names])
        for j, n in enumerate(["time"] + names):
            result[n] = rows[:, j]
        return result

    def close(self) -> None:
        for i in self.instances.values():
            i.close()
        self.instances = {}

    def __enter__(self) -> "Session":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def run(fmus: dict, connections=PAPER_CONNECTIONS, stop_time=5.0, step_size=1e-3, start_values=None,
        record: str = "Finger", start_time=0.0) -> np.ndarray:
    """Co-simulate once; returns a structured array: time, then the inputs and outputs of FMU `record`.

    fmus: {instance name: path to .fmu}; connections: (source, output, destination, input) tuples;
    start_values: {instance name: {variable: value}}.
    """
    with Session(fmus, connections, record) as session:
        return session.run(stop_time, step_size, start_values, start_time)


def write_csv(result: np.ndarray, path: Path) -> None:
    """The result as CSV with a header of the variable names (as fmpy writes it)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    header = ",".join(f'"{n}"' for n in result.dtype.names)
    np.savetxt(path, np.column_stack([result[n] for n in result.dtype.names]), delimiter=",", header=header,
               comments="", fmt="%.17g")


def read_csv(path: Path) -> np.ndarray:
    """A result CSV of write_csv or of `fmpy simulate` as a structured array (names may contain commas)."""
    import csv

    with open(path, newline="") as f:
        names = next(csv.reader(f))
        data = np.loadtxt(f, delimiter=",", ndmin=2)
    result = np.zeros(len(data), dtype=[(n, float) for n in names])
    for j, n in enumerate(names):
        result[n] = data[:, j]
    return result
