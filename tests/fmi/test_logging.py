"""Log text is data, never a format (issue 14, item 1).

fmpy's logger proxy (fmpy.logging.addLoggerProxy, as cosim.Session and most C hosts do) applies every
message as a printf format, as the FMI 2.0 logger contract says.  Host-provided strings with printf
conversions go into everything an FMU may echo: a TorqueProfile table (fmi2SetString, then
fmi2ExitInitializationMode), an instance name, the fields of a serialized state.  Each must arrive
once formatted exactly as given (every '%' shown once), and never crash the host.

Each group of checks runs in its own process (this file is also the child script): a check that
crashes the process is recorded with the return code and the process is started again after it,
so one crash never hides another.  The `fmus` fixture runs every check against both builds (pythonfmu and
native); a call an FMU refuses with fmi2Error (the native build can, pythonfmu only logs) is part of the check.
"""

from __future__ import annotations

import json
import struct
import subprocess
import sys
import zlib
from pathlib import Path

import pytest

from finger_fmu.models.registry import MODELS  # (not conftest's MODEL_NAMES: this file is also the light child)

# every printf conversion, flag, length modifier, width and precision; none contains ';', ',' or a newline,
# so that a table echoes each whole
PRINTF = [
    "%s%s%s%s",
    "%x %p %n %d %f %c %%",
    "%999999999s",
    "%n%n%n%n%hn%hhn%ln%lln",
    "%d %i %o %u %X %e %E %F %g %G %a %A %C %S %ls %lc",
    "%hhd %hd %ld %lld %jd %zd %td %Lf %qd",
    "%*d %.*s %-*.*f %1$s %2$n %3$*4$d",
    "%#-+ 0'20.10lf %#o %+.999999999e",
    "%%%%%% 100% sure %",
    "%",
]
OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
# a start value each model refuses at fmi2ExitInitializationMode, and the words of the refusal (the instance name
# is part of the words where the model says it)
REFUSED = {
    "Finger": ("M_A[1]", -1.0, "invalid parameter: M_A[1] = -1.0 kg must be > 0"),
    "TorqueProfile": ("kind[1]", 9, "TorqueProfile instance '{s}' refuses to initialise"),
    "Object": ("m_O", -1.0, "Object instance '{s}' refuses to initialise"),
}
# every model: its instance name and its state; the model with a String parameter (a table) also that
GROUPS = {m.name: (["table"] if m.name == "TorqueProfile" else []) + ["instance_name", "state"] for m in MODELS}
FAST = ("TorqueProfile", "table")  # the fast tier's group (pytest -m "not slow"); every group runs in the full suite


# -- the parent: pytest ----------------------------------------------------------------------------------------
def run_group(fmu: Path, group: str) -> dict:
    """Run the checks of a group in child processes: {index: (ok, detail)}, a crash as (False, 'crashed ...')."""
    n = len(checks(Path(fmu).stem, group))
    results, start = {}, 0
    while start < n:
        proc = subprocess.run(
            [sys.executable, __file__, str(fmu), group, str(start)],
            capture_output=True,
            text=True,
            timeout=300,
            cwd=Path(__file__).parent,
        )
        for line in proc.stdout.splitlines():
            if line.startswith("{"):
                r = json.loads(line)
                results[r["i"]] = (r["ok"], r["detail"])
        done = [i for i in results if i >= start]
        if len(done) == n - start:
            if proc.returncode != 0:  # every check ran, then the process died
                results["exit"] = (False, f"the process ended with {proc.returncode}: {proc.stderr[-1500:]}")
            break
        crashed = max(done, default=start - 1) + 1
        results[crashed] = (False, f"crashed the host: return code {proc.returncode}; {proc.stderr[-1500:]}")
        start = crashed + 1
    return results


@pytest.mark.parametrize(
    "name, group",
    [pytest.param(n, g, marks=() if (n, g) == FAST else pytest.mark.slow) for n, gs in GROUPS.items() for g in gs],
)
def test_printf_conversions_in_host_strings_arrive_literally_and_never_crash(fmus, name, group):
    results = run_group(fmus[name], group)
    labels = [label for label, _ in checks(name, group)]
    failed = {labels[i] if i != "exit" else i: detail for i, (ok, detail) in results.items() if not ok}
    assert not failed, "\n".join(f"{k}: {v}" for k, v in failed.items())
    assert sorted(results) == list(range(len(labels)))  # every check ran


# -- the child: one FMU, one group of checks -------------------------------------------------------------------
class Recorder:
    """One fmpy host in this process; every message (instance name, status, text) through fmpy's proxy."""

    def __init__(self, fmu: Path):
        from ctypes import byref

        from fmpy import read_model_description
        from fmpy.fmi1 import calloc, free
        from fmpy.fmi2 import (
            FMU2Slave,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )
        from fmpy.logging import addLoggerProxy
        from fmu_host import extract_fmu

        self.md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.outputs = [v.valueReference for v in self.md.modelVariables if v.causality == "output"]
        self.messages = []

        def logger(_env, instance, status, _category, message):
            self.messages.append((instance.decode(errors="replace"), status, message.decode(errors="replace")))

        self._logger = fmi2CallbackLoggerTYPE(logger)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))  # the proxy formats every message as printf does
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=extract_fmu(fmu),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName="host",
        )
        self.instantiate("host")

    def instantiate(self, name):
        self.slave.instanceName = name
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=True)

    def free(self):
        self.slave.fmi2FreeInstance(self.slave.component)

    def fresh(self, initialize=True, **start):
        """fmi2Reset, then setup, the start values and (unless initialize is False) the end of initialization."""
        from fmu_host import set_start_values

        self.slave.reset()
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        set_start_values(self.slave, self.vr, start)
        if initialize:
            self.slave.exitInitializationMode()
        self.messages.clear()

    @staticmethod
    def refusable(call, *args, **kwargs) -> int:
        """The status of a call the FMU may refuse (fmi2Error, fmi2Discard); fmi2Fatal still raises."""
        from fmpy.fmi1 import FMICallException

        try:
            call(*args, **kwargs)
            return OK
        except FMICallException as e:
            if e.status >= FATAL:
                raise
            return e.status

    def restore(self, blob: bytes) -> None:
        """fmi2DeSerializeFMUstate + fmi2SetFMUstate of untrusted bytes (refused or taken, never fatal)."""
        from ctypes import POINTER, byref, c_char, cast

        from fmpy.fmi2 import fmi2FMUstate

        state = fmi2FMUstate()
        buffer = (c_char * len(blob)).from_buffer_copy(blob)
        if (
            self.refusable(
                self.slave.fmi2DeSerializeFMUstate,
                self.slave.component,
                cast(buffer, POINTER(c_char)),
                len(blob),
                byref(state),
            )
            == OK
        ):
            self.refusable(self.slave.fmi2SetFMUstate, self.slave.component, state)
            self.slave.fmi2FreeFMUstate(self.slave.component, byref(state))

    def bits(self) -> bytes:
        return struct.pack(f"<{len(self.outputs)}d", *self.slave.getReal(self.outputs))


def literal(messages, text, expect, status=ERROR, instance=None):
    """(ok, detail): a message of `status` holds `expect` (which holds text); every '%' in any message is text's."""
    for inst, _, m in messages:
        if "%" in m.replace(text, ""):
            return False, f"a '%' that is not the host's text, or the text changed: {m!r}"
        if instance is not None and inst != instance:
            return False, f"instance name {inst!r} instead of {instance!r}"
    if expect is None:  # any outcome, as long as the text stayed text
        return True, "no message required"
    hits = [m for _, s, m in messages if s == status and expect in m]
    return (True, hits[0]) if hits else (False, f"no message with {expect!r}: {messages!r}")


def _table_checks():
    def at_initialization(host, s):
        host.fresh(initialize=False, **{"kind[1]": 4, "table[1]": s})
        host.refusable(host.slave.exitInitializationMode)
        return literal(host.messages, s, f"invalid parameter: channel 1: point '{s}' is not 't,value'")

    def set_after_initialization(host, s):
        host.fresh()
        host.slave.setString([host.vr["table[1]"]], [s])
        return literal(
            host.messages,
            s,
            f"table[1] is a fixed parameter: set it before initialization; the value '{s}' is ignored",
            status=WARNING,
        )

    return [(f"table {s!r} at fmi2ExitInitializationMode", at_initialization) for s in PRINTF] + [
        (f"table {s!r} by fmi2SetString after initialization", set_after_initialization) for s in PRINTF
    ]


def _instance_name_checks(name):
    from fmu_host import set_start_values

    def check(host, s):
        host.free()
        host.messages.clear()
        host.instantiate(s)
        host.slave.setupExperiment(startTime=0.0)
        host.slave.enterInitializationMode()
        variable, value, words = REFUSED[name]
        set_start_values(host.slave, host.vr, {variable: value})
        expect = words.replace("{s}", s)
        host.refusable(host.slave.exitInitializationMode)
        result = literal(host.messages, s, expect, instance=s)
        host.free()
        host.instantiate("host")
        return result

    return [(f"instance name {s!r}", check) for s in PRINTF]


def _state_checks(name):
    """Every FMU's state is binary and CRC-checked, one format per FMU for both builds (the Finger's
    models/finger/c/fp_state.c, TorqueProfile's models/torque_profile/c/tq_model.c, Object's models/object/c/ob_model.c)."""

    def crc(blob):
        return blob[:-4] + struct.pack("<I", zlib.crc32(blob[:-4]))

    def into(blob, s, fix):
        b = blob[:32] + s.encode() + blob[32 + len(s.encode()) :]
        return crc(b) if fix else b

    def state(make, says):
        def check(host, s):
            host.fresh()
            host.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
            blob = host.slave.serializeFMUstate(host.slave.getFMUstate())
            kept = host.bits()
            host.messages.clear()
            host.restore(make(blob, s))
            ok, detail = literal(host.messages, s, says(s))
            refused = any(st == ERROR for _, st, _ in host.messages)
            return (ok, detail) if host.bits() == kept or not (ok and refused) else (False, "the outputs changed")

        return check

    # a crafted state with its CRC right may be a valid state (the text lands in numbers): accepted or refused
    cases = [
        ("the bytes", lambda b, s: s.encode(), lambda s: "refused"),
        ("after the magic", lambda b, s: b[:8] + s.encode() * 8, lambda s: "refused"),
        ("inside a state", lambda b, s: into(b, s, False), lambda s: "refused"),
        ("inside a state, its CRC made right", lambda b, s: into(b, s, True), lambda s: None),
    ]
    if name == "TorqueProfile":  # a field the refusal echoes, crafted with tests/tq_state.py (length, CRC right)
        import tq_state

        cases.append(
            (
                "a table of an initialised state",
                lambda b, s: tq_state.edit(b, kind=[4, 1, 1], tables=[s.encode(), b"0,0", b"0,0"]),
                lambda s: f"channel 1: point '{s}' is not 't,value'",
            )
        )
    return [(f"{s!r} in {what}", state(make, says)) for what, make, says in cases for s in PRINTF]


def checks(name: str, group: str) -> list:
    """[(label, check(host, text) -> (ok, detail))] of a group; the text of check i is PRINTF[i % len(PRINTF)]."""
    return {
        "table": _table_checks,
        "instance_name": lambda: _instance_name_checks(name),
        "state": lambda: _state_checks(name),
    }[group]()


def child(fmu: Path, group: str, start: int) -> None:
    host = Recorder(fmu)
    for i, (label, check) in enumerate(checks(fmu.stem, group)):
        if i < start:
            continue
        try:
            ok, detail = check(host, PRINTF[i % len(PRINTF)])
        except Exception as e:  # noqa: BLE001 - an FMI call failed (fmi2Fatal): recorded, and the next check runs on a new host
            ok, detail = False, f"{label}: {e!r}; messages {host.messages!r}"
            host = Recorder(fmu)
        print(json.dumps({"i": i, "ok": ok, "detail": detail}), flush=True)
    host.free()


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).parents[1]))  # tests/: fmu_host, tq_state (conftest's path, for the child)
    child(Path(sys.argv[1]), sys.argv[2], int(sys.argv[3]))
