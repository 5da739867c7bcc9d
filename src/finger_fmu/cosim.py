"""A fixed-step co-simulation master for FMI 2.0 co-simulation FMUs, on fmpy.

At every communication point t the outputs of each connection's source are
copied to the destination's input, then every FMU steps from t to t + h (a
Jacobi master).  The inputs are held over the step (zero-order hold), unless
the destination can interpolate its inputs (canInterpolateInputs) and the
source gives the first derivatives of its outputs (maxOutputDerivativeOrder
>= 1): then the derivatives are passed too (fmi2SetRealInputDerivatives), the
inputs are linear over the step and the coupling is second order in the step.
`Session` instantiates the FMUs once and re-uses them (fmi2Reset between
runs); `run` is one session of one run.  Needs the 'fmu' extra (fmpy).
"""
from __future__ import annotations

import itertools
import os
import shutil
import tempfile
from ctypes import POINTER, byref, c_void_p
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException, calloc, free
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Integer, fmi2Real, fmi2True,
                       fmi2ValueReference)

from .scenarios import PAPER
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
    """One instantiated FMU: its variables by name, an FMU2Slave; its log messages go to `log`.  It is extracted
    into a new folder of `scratch` (default: the temporary directory), which close() removes."""

    def __init__(self, name: str, fmu: Path, log: list, scratch: Path | None = None):
        self.name = name
        self.md = read_model_description(str(fmu))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.unzip_dir = extract(str(fmu), tempfile.mkdtemp(dir=scratch) if scratch else None)
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.dll = self.slave.dll  # its functions as fmpy typed them, called without fmpy's wrapper in run()
        self._callbacks = logging_callbacks(lambda status, _category, message: log.append((name, status, message)))
        # this master reads every message through the logger: the pythonfmu slaves' copy of their errors on
        # stderr (fmi_variables.Fmi2Slave.log) would only repeat them
        os.environ.setdefault("FINGER_FMU_STDERR", "0")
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
            try:
                self.slave.terminate()
            except FMICallException:  # an instance in its error state (fmi2Error earlier): free it all the same
                pass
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
    record: the instance whose inputs and outputs run() returns; scratch: the folder to extract the FMUs into
    (default: the temporary directory; a process that may end without close() passes one that is removed
    anyway).  `log` holds the (instance, fmi2Status, message) the FMUs logged during the last run.  A
    context manager: leaving it frees the instances.
    """

    def __init__(self, fmus: dict, connections=PAPER.connections, record: str = "Finger",
                 scratch: Path | None = None):
        self.log = []
        self.instances = {}
        self.connections, self.record = tuple(connections), record
        try:
            for name, path in fmus.items():
                self.instances[name] = Instance(name, Path(path), self.log, scratch)
        except BaseException:
            self.close()
            raise

    def run(self, stop_time=5.0, step_size=1e-3, start_values=None, start_time=0.0,
            derivatives: bool = True, progress=None) -> np.ndarray:
        """Co-simulate; a structured array: time, then the inputs and outputs of the recorded instance.

        start_values: {instance name: {variable: value}}; derivatives: pass first derivatives over the
        connections whose two ends support it (False: hold every input); progress: called with the time
        reached after every step.  The steps are step_size s; when it does not divide the run, the last one
        is shortened to end at stop_time exactly.  A refused FMI call raises CoSimulationError; a step that
        is not a finite number > 0, or a stop time before the start, ValueError.
        """
        times = communication_points(start_time, stop_time, step_size)
        # the last step: step_size itself when it divides the run, else what is left to stop_time
        last_step = step_size if np.isclose(times[-1] - times[-2], step_size, rtol=1e-9, atol=0) \
            else times[-1] - times[-2]
        self.log.clear()
        _install_dispatcher()
        start_values = start_values or {}
        inst = self.instances
        current, t = None, start_time
        try:
            for current, i in inst.items():
                i.initialize(start_time, start_values.get(current))
            rec = inst[self.record]
            names = rec.inputs() + rec.outputs()
            n_steps = len(times) - 1
            # each row: time, then the recorded values, written in place; the result is a view of these rows
            rows = np.empty((n_steps + 1, len(names) + 1))
            recorded = _Values(rec, [rec.vr(n) for n in names])
            # one sequence of FMI calls per communication point: the transfers, then the record
            calls = [c for transfer in _transfers(inst, self.connections, derivatives) for c in transfer]
            calls.append(recorded.get_call())
            steppers = [(name, i.dll.fmi2DoStep, i.slave.component) for name, i in inst.items()]
            buffer, points = recorded.buffer, times.tolist()
            for k in range(n_steps + 1):
                t = points[k]
                for current, function, args in calls:
                    status = function(*args)
                    if status > 1:  # fmi2Discard or worse; warnings are in the log
                        raise FMICallException(function.__name__, status)
                row = rows[k]
                row[0] = t
                row[1:] = buffer
                if k == n_steps:
                    break
                h = last_step if k == n_steps - 1 else step_size
                for current, do_step, component in steppers:
                    status = do_step(component, t, h, fmi2True)
                    if status > 1:
                        raise FMICallException("fmi2DoStep", status)
                if progress is not None:
                    progress(points[k + 1])
        except FMICallException as e:
            raise CoSimulationError(current, t, e, self.log) from e
        return rows.view([("time", float)] + [(n, float) for n in names])[:, 0]

    def close(self) -> None:
        for i in self.instances.values():
            i.close()
        self.instances = {}

    def __enter__(self) -> "Session":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class _Values:
    """Real values of one instance read or written in one FMI call each, through arrays made once."""

    def __init__(self, instance: Instance, vrs: list, order: int = 0, buffer: np.ndarray | None = None):
        self.name, self.dll, self.component, self.n = instance.name, instance.dll, instance.slave.component, len(vrs)
        self.vrs = (fmi2ValueReference * self.n)(*vrs)
        self.buffer = np.zeros(self.n) if buffer is None else buffer  # a destination shares its source's
        self.values = self.buffer.ctypes.data_as(POINTER(fmi2Real))
        self.order = (fmi2Integer * self.n)(*[order] * self.n)

    def get_call(self) -> tuple:
        """(instance name, function, arguments) of the fmi2GetReal of the values into the buffer."""
        return self.name, self.dll.fmi2GetReal, (self.component, self.vrs, self.n, self.values)

    def set_call(self) -> tuple:
        return self.name, self.dll.fmi2SetReal, (self.component, self.vrs, self.n, self.values)

    def get_derivatives_call(self) -> tuple:
        return (self.name, self.dll.fmi2GetRealOutputDerivatives,
                (self.component, self.vrs, self.n, self.order, self.values))

    def set_derivatives_call(self) -> tuple:
        return (self.name, self.dll.fmi2SetRealInputDerivatives,
                (self.component, self.vrs, self.n, self.order, self.values))


def _transfers(instances: dict, connections, derivatives: bool) -> list:
    """Per (source, destination) pair of instances the FMI calls that copy all its connections: one
    fmi2GetReal and one fmi2SetReal (and, where both ends support it and derivatives is true, one
    fmi2GetRealOutputDerivatives and one fmi2SetRealInputDerivatives), each (instance, function, arguments)."""
    pairs = {}
    for a, va, b, vb in connections:
        pairs.setdefault((a, b), []).append((instances[a].vr(va), instances[b].vr(vb)))
    out = []
    for (a, b), links in pairs.items():
        src, dst = instances[a], instances[b]
        get = _Values(src, [v for v, _ in links])
        out.append((get.get_call(), _Values(dst, [v for _, v in links], buffer=get.buffer).set_call()))
        if derivatives and dst.md.coSimulation.canInterpolateInputs and \
                (src.md.coSimulation.maxOutputDerivativeOrder or 0) >= 1:
            dget = _Values(src, [v for v, _ in links], order=1)
            dput = _Values(dst, [v for _, v in links], order=1, buffer=dget.buffer)
            out.append((dget.get_derivatives_call(), dput.set_derivatives_call()))
    return out


def communication_points(start_time: float, stop_time: float, step_size: float) -> np.ndarray:
    """start_time + k step_size up to stop_time; when the step does not divide the run (beyond 1e-9 of a step),
    one more point, stop_time itself, so that the run ends there and its last step is shorter."""
    if not (np.isfinite(step_size) and step_size > 0):
        raise ValueError(f"the communication step {step_size} s must be a finite number > 0")
    if not stop_time > start_time:
        raise ValueError(f"the stop time {stop_time} s must come after the start time {start_time} s")
    n = whole_steps(stop_time - start_time, step_size)
    if n is None:
        n = int(np.ceil((stop_time - start_time) / step_size))
        return np.append(start_time + np.arange(n) * step_size, stop_time)
    return start_time + np.arange(n + 1) * step_size


def whole_steps(duration: float, step_size: float) -> int | None:
    """The number of steps of step_size in duration when they fill it (to 1e-9 of a step), else None."""
    steps = duration / step_size
    n = int(round(steps))
    return n if abs(steps - n) <= 1e-9 * max(1.0, steps) else None


def run(fmus: dict, connections=PAPER.connections, stop_time=5.0, step_size=1e-3, start_values=None,
        record: str = "Finger", start_time=0.0, derivatives: bool = True, progress=None) -> np.ndarray:
    """Co-simulate once; returns a structured array: time, then the inputs and outputs of FMU `record`.

    fmus: {instance name: path to .fmu}; connections: (source, output, destination, input) tuples;
    start_values: {instance name: {variable: value}}; derivatives, progress: see Session.run.
    """
    with Session(fmus, connections, record) as session:
        return session.run(stop_time, step_size, start_values, start_time, derivatives, progress)


def write_csv(result: np.ndarray, path: Path) -> None:
    """The result as CSV with a header of the quoted variable names, as fmpy writes it: every number in its
    shortest form that reads back as the same double (csv_text: Ryu's digits, the same bytes as pyarrow's CSV
    writer makes of the table; 0.03 s for the paper scenario, benchmarks/bench_results.py)."""
    from numpy.lib.recfunctions import structured_to_unstructured

    from .csv_text import write_rows

    names = result.dtype.names
    header = ",".join('"' + n.replace('"', '""') + '"' for n in names) + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as f:
        f.write(header.encode())
        write_rows(structured_to_unstructured(result, dtype=np.float64), f)  # a view where it can


def read_csv(path: Path) -> np.ndarray:
    """A result CSV of write_csv or of `fmpy simulate` as a structured array (names may contain commas).  Every
    column is read as doubles (a column of "0" and "-0" left to pyarrow's inference would become integers
    and lose the sign of zero)."""
    import csv

    import pyarrow as pa
    import pyarrow.csv as pacsv

    with open(path, newline="") as f:
        names = next(csv.reader(f), [])
    doubles = pacsv.ConvertOptions(column_types={n: pa.float64() for n in names})
    return _structured(pacsv.read_csv(str(path), convert_options=doubles))


def write_parquet(result: np.ndarray, path: Path) -> None:
    """The result as a Parquet file, one double column per variable, exact (snappy, no dictionary: 0.01-0.02 s and
    3.7 MB for the paper scenario)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    path.parent.mkdir(parents=True, exist_ok=True)
    pq.write_table(pa.table({n: np.ascontiguousarray(result[n], dtype=float) for n in result.dtype.names}),
                   str(path), use_dictionary=False)


def read_parquet(path: Path) -> np.ndarray:
    """A result of write_parquet as a structured array."""
    import pyarrow.parquet as pq

    return _structured(pq.read_table(str(path)))


def write_result(result: np.ndarray, path: Path) -> None:
    """write_parquet for a path ending in .parquet, write_csv otherwise."""
    (write_parquet if Path(path).suffix == ".parquet" else write_csv)(result, Path(path))


def read_result(path: Path) -> np.ndarray:
    """read_parquet for a path ending in .parquet, read_csv otherwise."""
    return (read_parquet if Path(path).suffix == ".parquet" else read_csv)(Path(path))


def _structured(table) -> np.ndarray:
    """A pyarrow table of numbers as a structured array of doubles, one field per column."""
    result = np.zeros(table.num_rows, dtype=[(n, float) for n in table.column_names])
    for n in table.column_names:
        result[n] = table.column(n).to_numpy().astype(float)
    return result
