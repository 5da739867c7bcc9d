"""ctypes binding of the TorqueProfile model in C (tq_model.h, torque_profile.h).

The library is the extension module ``_torque_profile`` built beside this file from the same C files the native
TorqueProfile.fmu is compiled from; it has no Python API and is loaded by path, so it needs nothing but the C
runtime.  Its names and start values are tables.py's (the C header c/tq_tables.h is made from them; the
library's counts are checked against them), its limits the C model's (read from the library).
"""

from __future__ import annotations

import ctypes
from pathlib import Path

from ...clib import load
from ..model import signatures
from .tables import CHANNELS, KINDS, NUMBERS


def _load() -> ctypes.CDLL:
    P, I, D, L, S = ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_long, ctypes.c_size_t
    functions = {
        **signatures("tq"),
        "tq_spec": (None, [ctypes.POINTER(L)]),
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

_spec = (ctypes.c_long * 4)()
LIB.tq_spec(_spec)
N_CHANNELS, N_KINDS, N_NUMBERS, MAX_TABLE_CHARS = (int(v) for v in _spec)
if (N_CHANNELS, N_KINDS, N_NUMBERS) != (CHANNELS, len(KINDS), len(NUMBERS)):
    raise ImportError(
        f"the compiled TorqueProfile model has {N_CHANNELS, N_KINDS, N_NUMBERS} channels, kinds and "
        f"numbers, its tables {CHANNELS, len(KINDS), len(NUMBERS)}: reinstall finger-fmu"
    )
NUMBER_NAMES = tuple(n.name for n in NUMBERS)  # "amplitude" ... "duration", the model's numbers j
STATE_MAGIC = b"TQPROFST"


def text(value) -> str:
    """Text from the model (UTF-8; every table it holds was checked to be)."""
    return value.decode("utf-8", errors="replace") if value is not None else ""
