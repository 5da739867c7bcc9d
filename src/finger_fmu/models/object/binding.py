"""ctypes binding of the Object model in C (ob_model.h): a rigid object translating in 3D, free or spring-mounted.

The library is the extension module ``_object`` built beside this file from the same C files the native
Object.fmu is compiled from; it has no Python API and is loaded by path.  The model's parameter and output
tables are read from the library (the C side is their one source) into params.ParamSpec rows, the machinery
of the Finger's parameters (element names, start arrays, the documentation's tables).
"""
from __future__ import annotations

import ctypes
from pathlib import Path
from typing import NamedTuple

from ...clib import load
from ..model import LOGGER, signatures
from ..variables import ParamSpec

CHECKS = ("positive", "nonnegative", "finite")  # OB_POSITIVE .. OB_FINITE


class _Param(ctypes.Structure):  # ob_param
    _fields_ = [("name", ctypes.c_char_p), ("size", ctypes.c_int), ("unit", ctypes.c_char_p),
                ("description", ctypes.c_char_p), ("check", ctypes.c_int), ("low", ctypes.c_double),
                ("high", ctypes.c_double), ("start", ctypes.c_double * 3)]


class _Output(ctypes.Structure):  # ob_output_info
    _fields_ = [("name", ctypes.c_char_p), ("size", ctypes.c_int), ("unit", ctypes.c_char_p),
                ("description", ctypes.c_char_p)]


def _load() -> ctypes.CDLL:
    P, I, D, L = ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_long
    functions = {
        **signatures("ob"),
        "ob_spec": (None, [ctypes.POINTER(L)]),
        "ob_param_row": (ctypes.POINTER(_Param), [I]),
        "ob_output_row": (ctypes.POINTER(_Output), [I]),
        "ob_par": (D, [P, I]),
        "ob_input": (D, [P, I]),
        "ob_output": (D, [P, I]),
        "ob_set_par": (I, [P, I, D, I]),
        "ob_set_input": (I, [P, I, D]),
        "ob_set_input_derivative": (I, [P, I, D]),
        "ob_axis_step": (I, [D, D, D, D, D, D, D, ctypes.POINTER(D)]),
    }
    return load(Path(__file__).parent, "_object", "the compiled Object model", functions)


LIB = _load()

_spec = (ctypes.c_long * 7)()
LIB.ob_spec(_spec)
N_PARAMS, N_PAR, N_OUTPUTS, N_OUT, STATE_VERSION, STATE_BYTES, SHOWN = (int(v) for v in _spec)
STATE_MAGIC = b"OBJECTST"


class Variable(NamedTuple):
    """An input or output block: FMI name, shape (() or (3,)), unit, description (its element names:
    params.element_names)."""

    name: str
    shape: tuple
    unit: str
    description: str


def _parameter(j: int) -> ParamSpec:
    p = LIB.ob_param_row(j).contents
    shape = () if p.size == 1 else (p.size,)
    default = p.start[0] if p.size == 1 else tuple(p.start[:p.size])
    return ParamSpec(p.name.decode(), shape, default, p.unit.decode(), p.description.decode(), CHECKS[p.check],
                     p.low, p.high)


def _output(j: int) -> Variable:
    o = LIB.ob_output_row(j).contents
    return Variable(o.name.decode(), () if o.size == 1 else (o.size,), o.unit.decode(), o.description.decode())


PARAMETERS: tuple = tuple(_parameter(j) for j in range(N_PARAMS))  # m_O, r0_O, v0_O, k_mount, d_mount, r_anchor, g
OUTPUTS: tuple = tuple(_output(j) for j in range(N_OUTPUTS))  # r_O, v_O, E_kin_O, E_mount_O, E_diss_O, W_F_O, W_g_O
INPUTS = (Variable("F_O", (3,), "N", "force on the object (what the finger exerts on it), component k, inertial "
                   "frame"),)
if sum(max(1, sum(s.shape)) for s in PARAMETERS) != N_PAR or sum(max(1, sum(o.shape)) for o in OUTPUTS) != N_OUT:
    raise ImportError("Object: the C model's tables do not add up to its counts")


def axis_step(kappa: float, delta: float, h: float, e: float, v: float, c0: float, c1: float = 0.0) -> tuple:
    """The exact step of one axis (ob_axis_step): e (m) and v (m/s) after h (s) under e'' = -kappa e - delta e' + c0
    + c1 tau (kappa 1/s^2, delta 1/s, c0 m/s^2, c1 m/s^3), and the integrals of e (m s) and v^2 (m^2/s) over it;
    ValueError when an argument or the result is not finite."""
    out = (ctypes.c_double * 4)()
    if LIB.ob_axis_step(kappa, delta, h, e, v, c0, c1, out):
        raise ValueError("ob_axis_step: an argument or the result is not finite")
    return tuple(out)
