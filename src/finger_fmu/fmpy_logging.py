"""Log messages of FMI 2.0 instances under fmpy, each handed to the sink of the instance that logged it.

fmpy's addLoggerProxy replaces the logger of a callbacks struct by one C function that formats the message (as
the printf format the FMI 2.0 logger contract makes it) and hands it to ONE process-wide Python logger: the one
of the struct proxied last.  A logger closure per instance therefore receives every instance's messages once a
later instance has been created.  Instead every struct made here points to the same dispatcher, and tells its
instance apart by the fmi2ComponentEnvironment it carries (an FMU passes it back with every message).

    callbacks = logging_callbacks(lambda status, category, message: ...)  # before fmi2Instantiate
    ...
    release_callbacks(callbacks)  # after fmi2FreeInstance

The master (cosim.Session) and the tests' FMU hosts use it.  Needs the 'fmu' extra (fmpy).
"""

from __future__ import annotations

import itertools
from ctypes import byref, c_void_p

from fmpy.fmi1 import calloc, free
from fmpy.fmi2 import (
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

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


def install_dispatcher() -> None:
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
