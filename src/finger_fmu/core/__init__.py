"""ctypes binding of the compiled finger pair (finger_core.c).

The library is the extension module ``_core`` built beside this file; it has no
Python API and is loaded by path, so it needs nothing but the C runtime.
"""
from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np

from ..clib import load

NB, NJ, NPAIR = 6, 6, 3
NQ = NB * 12 + NJ
NV = NB * 6
NX = NQ + NV
NQUAD = 3
NU = 12
N_OUT = 211

# finger_types.h layout of the state vector
X_R = [12 * b for b in range(NB)]
X_ROT = [12 * b + 3 for b in range(NB)]
X_THETA = [NB * 12 + j for j in range(NJ)]
X_V = [NQ + 6 * b for b in range(NB)]
X_W = [NQ + 6 * b + 3 for b in range(NB)]

FP_ERRORS = {-1: "the integrator step size fell below its minimum", -2: "the state became non-finite",
             -3: "the integrator needed more internal steps than one communication step may take",
             -4: "the time is outside the model's range"}

_d = ctypes.c_double


class FpParams(ctypes.Structure):
    """Mirror of fp_params in finger_types.h (checked against the library's size)."""

    _fields_ = [
        ("mass", _d * NB),
        ("inertia", (_d * 3) * NB),
        ("length", _d * NB),
        ("K_t", _d * NJ),
        ("R_t", _d * NJ),
        ("k_r", (_d * 2) * NJ),
        ("R_r", (_d * 2) * NJ),
        ("K_S", (_d * 2) * NPAIR),
        ("R_S", (_d * 2) * NPAIR),
        ("r_A", (_d * 2) * NPAIR),
        ("r_P", (_d * 2) * NPAIR),
        ("c", _d * NPAIR),
        ("T0_S", (_d * 2) * NPAIR),
        ("one_way", (_d * 2) * NPAIR),
        ("mu_S", (_d * 2) * NPAIR),
        ("wrap_S", (_d * 2) * NPAIR),
        ("dwrap_S", (_d * 2) * NPAIR),
        ("eps_F", _d),
        ("v_eps", _d),
        ("object", ctypes.c_int),
        ("R_O", _d),
        ("phi_O", _d),
        ("k_c", _d),
        ("R_c", _d),
        ("mu_c", _d),
        ("v_eps_c", _d),
        ("rho", _d * NB),
        ("stop", _d * NJ),
        ("theta_min", _d * NJ),
        ("theta_max", _d * NJ),
        ("k_stop", _d * NJ),
        ("R_stop", _d * NJ),
        ("theta0", _d * NJ),
        ("base", (_d * 3) * 2),
        ("gravity", _d * 3),
        ("rtol", _d),
        ("atol", _d),
        ("h_max", _d),
    ]


def _load() -> ctypes.CDLL:
    lib = load(Path(__file__).parent, "_core", "the compiled finger core")
    P = ctypes.c_void_p
    lib.fp_sizes.argtypes = [P]
    lib.fp_initial_state.argtypes = [P, P]
    lib.fp_rhs.argtypes = [P, P, P, P, P]
    lib.fp_jacobian.argtypes = [P, P, P, P]
    lib.fp_outputs.argtypes = [P, P, P, P, P, P]
    lib.fp_reset_work.argtypes = [P]
    lib.fp_advance.argtypes = [P, P, P, P, _d, _d, P, P, P]
    lib.fp_advance.restype = ctypes.c_int
    lib.fp_state_size.argtypes = [ctypes.c_int]
    lib.fp_state_size.restype = ctypes.c_long
    lib.fp_state_write.argtypes = [P, _d, P, P, P, P, ctypes.c_int, ctypes.c_int, _d, P, ctypes.c_long]
    lib.fp_state_write.restype = ctypes.c_long
    lib.fp_state_read.argtypes = [P, ctypes.c_long, ctypes.c_int, P, P, P, P, P, P, P, P, P, ctypes.c_int]
    lib.fp_state_read.restype = ctypes.c_int
    lib.fp_work_rebuild.argtypes = [P, P, P, ctypes.c_int]
    lib.fp_work_rebuild.restype = ctypes.c_int
    lib.fp_stats.argtypes = [P, P]
    lib.fp_time_limit.restype = _d
    sizes = np.zeros(6, dtype=np.intc)
    lib.fp_sizes(sizes.ctypes.data)
    expected = (NX, NQUAD, NU, ctypes.sizeof(FpParams), None, N_OUT)
    for got, want in zip(sizes, expected):
        if want is not None and got != want:
            raise ImportError(f"finger core layout mismatch: library {list(sizes)}, binding {expected}")
    lib.work_size = int(sizes[4])
    lib.max_steps = int(lib.fp_max_steps())
    lib.time_limit = float(lib.fp_time_limit())
    return lib


LIB = _load()
