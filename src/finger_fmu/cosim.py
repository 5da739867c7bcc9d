"""A fixed-step co-simulation master for FMI 2.0 co-simulation FMUs, on fmpy.

At every communication point t the outputs of each connection's source are
copied to the destination's input, then every FMU steps from t to t + h (a
Jacobi master; the inputs are held over the step, as FMI co-simulation
prescribes).  Needs the 'fmu' extra (fmpy).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

# the paper scenario: TorqueProfile.tau[i] drives Finger.tau_A[i]
PAPER_CONNECTIONS = tuple(("TorqueProfile", f"tau[{i}]", "Finger", f"tau_A[{i}]") for i in (1, 2, 3))


class Instance:
    """One instantiated FMU: its variables by name and an FMU2Slave."""

    def __init__(self, name: str, fmu: Path, start_values: dict | None = None):
        self.name = name
        self.md = read_model_description(str(fmu))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.unzip_dir = extract(str(fmu))
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate()
        self.start_values = dict(start_values or {})

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def initialize(self, start_time: float) -> None:
        self.slave.setupExperiment(startTime=start_time)
        self.slave.enterInitializationMode()
        for name, value in self.start_values.items():
            kind = self.variables[name].type
            if kind == "Real":
                self.slave.setReal([self.vr(name)], [float(value)])
            elif kind == "Boolean":
                self.slave.setBoolean([self.vr(name)], [bool(value)])
            elif kind == "Integer":
                self.slave.setInteger([self.vr(name)], [int(value)])
            else:
                self.slave.setString([self.vr(name)], [str(value)])
        self.slave.exitInitializationMode()

    def outputs(self) -> list:
        return [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]

    def inputs(self) -> list:
        return [v.name for v in self.md.modelVariables if v.causality == "input" and v.type == "Real"]

    def close(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()


def run(fmus: dict, connections=PAPER_CONNECTIONS, stop_time=5.0, step_size=1e-3, start_values=None,
        record: str = "Finger", start_time=0.0) -> np.ndarray:
    """Co-simulate; returns a structured array: time, then the inputs and outputs of FMU `record`.

    fmus: {instance name: path to .fmu}; connections: (source, output, destination, input) tuples;
    start_values: {instance name: {variable: value}}.
    """
    start_values = start_values or {}
    inst = {n: Instance(n, Path(p), start_values.get(n)) for n, p in fmus.items()}
    try:
        for i in inst.values():
            i.initialize(start_time)
        links = [(inst[a].slave, inst[a].vr(va), inst[b].slave, inst[b].vr(vb)) for a, va, b, vb in connections]
        rec = inst[record]
        names = rec.inputs() + rec.outputs()
        vrs = [rec.vr(n) for n in names]
        n_steps = int(round((stop_time - start_time) / step_size))
        rows = np.empty((n_steps + 1, len(names) + 1))
        for k in range(n_steps + 1):
            t = start_time + k * step_size
            for src, vs, dst, vd in links:
                dst.setReal([vd], src.getReal([vs]))
            rows[k, 0] = t
            rows[k, 1:] = rec.slave.getReal(vrs)
            if k == n_steps:
                break
            for i in inst.values():
                i.slave.doStep(currentCommunicationPoint=t, communicationStepSize=step_size)
    finally:
        for i in inst.values():
            i.close()
    result = np.zeros(n_steps + 1, dtype=[("time", float)] + [(n, float) for n in names])
    for j, n in enumerate(["time"] + names):
        result[n] = rows[:, j]
    return result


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
