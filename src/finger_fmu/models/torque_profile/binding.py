"""ctypes binding of the TorqueProfile model in C (tq_model.h, torque_profile.h).

The library is the extension module ``_profile`` built beside this file from the same C files the native
TorqueProfile.fmu is compiled from; it has no Python API and is loaded by path, so it needs nothing but
the C runtime.  The model's names and limits are read from the library (the C side is their one source).
"""
from __future__ import annotations

import ctypes
from pathlib import Path

from ...clib import load
from ..model import LOGGER, signatures


def _load() -> ctypes.CDLL:
    P, I, D, L, S = ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_long, ctypes.c_size_t
    functions = {
        **signatures("tq"),
        "tq_spec": (None, [ctypes.POINTER(L)]),
        "tq_kind_name": (ctypes.c_char_p, [I]),
        "tq_number_name": (ctypes.c_char_p, [I]),
        "tq_kind": (I, [P, I]),
        "tq_number": (D, [P, I, I]),
        "tq_table": (ctypes.c_char_p, [P, I]),
        "tq_tau": (D, [P, I]),
        "tq_slope": (D, [P, I]),
        "tq_set_kind": (I, [P, I, I, I]),
        "tq_set_number": (I, [P, I, I, D, I]),
        "tq_set_table": (I, [P, I, ctypes.c_char_p, S, I]),
        "tp_new": (P, [I, ctypes.POINTER(D), ctypes.c_char_p, ctypes.c_char_p, S]),
        "tp_free": (None, [P]),
        "tp_eval": (I, [P, D, ctypes.POINTER(D), ctypes.c_char_p, S]),
        "tp_derivative": (D, [P, D]),
        "tp_points": (L, [P, ctypes.POINTER(D), ctypes.POINTER(D)]),
    }
    return load(Path(__file__).parent, "_torque_profile", "the compiled TorqueProfile model", functions)


LIB = _load()

_spec = (ctypes.c_long * 6)()
LIB.tq_spec(_spec)
N_CHANNELS, N_KINDS, N_NUMBERS, MAX_TABLE_CHARS, SHOWN, STATE_VERSION = (int(v) for v in _spec)
KINDS = {k: LIB.tq_kind_name(k).decode() for k in range(1, N_KINDS + 1)}  # 1: "sine" ...
NUMBER_NAMES = tuple(LIB.tq_number_name(j).decode() for j in range(N_NUMBERS))  # "amplitude" ... "duration"
STATE_MAGIC = b"TQPROFST"


def _start_values() -> tuple:
    """(kinds, {number name: values}, tables) of a new model, per channel."""
    m = LIB.tq_new(b"", LOGGER(), None)
    if not m:
        raise MemoryError("tq_new")
    try:
        return ([LIB.tq_kind(m, i) for i in range(N_CHANNELS)],
                {n: tuple(LIB.tq_number(m, j, i) for i in range(N_CHANNELS)) for j, n in enumerate(NUMBER_NAMES)},
                [LIB.tq_table(m, i).decode() for i in range(N_CHANNELS)])
    finally:
        LIB.tq_free(m)


START_KINDS, START_NUMBERS, START_TABLES = _start_values()


def text(value) -> str:
    """Text from the model (UTF-8; every table it holds was checked to be)."""
    return value.decode("utf-8", errors="replace") if value is not None else ""
