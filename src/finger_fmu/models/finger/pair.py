"""The finger pair: the tables of its inputs and outputs, and FingerPair, the Finger's C model in Python terms.

FingerPair is the model both FMU builds run (models/finger/c/finger_model.h: the parameters' checks, the initial
configuration, the integrator), without FMI.  Frames: inertial frame 0 with the fingers' plane x-y
and joint axes along +z; the body frame of a link has its origin at the centre
of mass, x along the link from the proximal to the distal joint, z along the
joint axis.
"""

from __future__ import annotations

import ctypes
import functools
import weakref
from typing import Any

import numpy as np

from ..model import ERROR, LOGGER
from .binding import DOUBLES, LIB, N_OUT, N_VARS, NQUAD, NU, NX, WORK, FpParams
from .tables import FP_ERRORS, OUTPUTS, U_START, FingerParams, variables

# the tables and the compiled core agree on the layout of the inputs and outputs
assert len(U_START) == NU and sum(int(np.prod(b.shape)) for b in OUTPUTS) == N_OUT


@functools.cache
def check_library() -> None:
    """ImportError unless the compiled Finger model (models/finger/c/finger_model.c) was built from the table these Python
    tables make (models/finger/c/finger_table.h): the same variables by value reference."""
    names = [LIB.fg_name(vr).decode() for vr in range(N_VARS)]
    if names != [name for name, *_ in variables()]:
        raise ImportError(
            "the compiled Finger model's variables are not those of params.PARAMETERS and finger's "
            "tables: run `python -m finger_fmu.models.codegen` if a table changed, and reinstall "
            "finger-fmu"
        )


def output_slices() -> dict:
    """name -> slice of the flat output vector."""
    out, k = {}, 0
    for b in OUTPUTS:
        n = int(np.prod(b.shape))
        out[b.name] = slice(k, k + n)
        k += n
    return out


OUTPUT_SLICES = output_slices()


def _state(x) -> np.ndarray:
    """x as a contiguous array of the NX doubles of a state; ValueError for another shape."""
    x = np.ascontiguousarray(x, dtype=float)
    if x.shape != (NX,):
        raise ValueError(f"a state holds {NX} values; got shape {x.shape}")
    return x


class StepError(RuntimeError):
    """The integrator could not complete a communication step; the state is unchanged."""


class _Buffer:
    """An array attribute of FingerPair over the C model's own array, which the core reads or writes in place:
    the array is never replaced.  Assigning copies into it (`pair.u = values`, the shape checked), or, for a
    buffer only the model writes, raises AttributeError."""

    def __init__(self, shape: tuple, dtype=float, writable: bool = True):
        self.shape, self.dtype, self.writable = shape, dtype, writable

    def __set_name__(self, owner, name):
        self.name = name

    def __get__(self, pair, owner=None):
        return self if pair is None else pair.__dict__[self.name]

    def bind(self, pair, address: int, owner) -> None:
        """The pair's array: the model's memory at address, which it keeps alive through owner (FingerPair.__init__,
        once)."""
        memory = (ctypes.c_char * (int(np.prod(self.shape)) * np.dtype(self.dtype).itemsize)).from_address(address)
        memory.owner = owner
        pair.__dict__[self.name] = np.frombuffer(memory, dtype=self.dtype).reshape(self.shape)

    def __set__(self, pair, values):
        if not self.writable:
            raise AttributeError(f"FingerPair.{self.name} is written by the model only; it cannot be assigned")
        values = np.asarray(values, dtype=float)
        if values.shape != self.shape:
            raise ValueError(
                f"FingerPair.{self.name} holds {self.shape[0]} values in place (the C core reads them "
                f"there); got shape {values.shape}: assign {self.shape[0]} values or set elements"
            )
        pair.__dict__[self.name][:] = values


class _Model:
    """An instance of the Finger's C model (models/finger/c/finger_model.h), freed with the last of its owners: the
    FingerPair and the arrays over its memory.  `messages` collects what it logs."""

    def __init__(self):
        self.messages = messages = []
        self._logger = LOGGER(lambda _env, _status, text: messages.append(text.decode("utf-8", "replace")))
        self.m = LIB.fg_new(b"FingerPair", self._logger, None)
        if not self.m:
            raise MemoryError("FingerPair: out of memory")
        self._free = weakref.finalize(self, LIB.fg_free, self.m)


class FingerPair:
    """The active and passive finger coupled by string-tubes, integrated in time: the Finger's C model
    (models/finger/c/finger_model.h) that both FMU builds run, without FMI.

    ``FingerPair(params)`` checks the parameters as fmi2ExitInitializationMode does (ValueError with the refused
    ones) and starts at rest in the initial configuration at t = 0.  ``u`` holds the inputs (INPUTS):
    tau_A[1..3] (N m, about the active joints), F_tip[1..3] (N, on the passive fingertip, inertial frame), the
    object's centre r_O[1..3] (m) and velocity v_O[1..3] (m/s); ``advance(H)`` integrates over H seconds with
    them held (or, given ``du``, linear in time).  The whole integrator state is kept between calls.  ``x``,
    ``quad``, ``u`` and ``out`` are the model's arrays, which the C core works on: set their elements or assign
    whole arrays of the same shape (copied in); ``out`` is the model's to write.
    """

    x = _Buffer((NX,))
    quad = _Buffer((NQUAD,))
    u = _Buffer((NU,))
    out = _Buffer((N_OUT,), writable=False)
    work = _Buffer((LIB.work_size,), np.uint8)  # fp_work, the integrator's carried state

    def __init__(self, params: FingerParams | None = None):
        check_library()
        self.params = params if params is not None else FingerParams()
        model = _Model()
        self._m = model.m
        for vr, value in enumerate(self.params.vector().tolist()):  # Booleans as 0.0 or 1.0
            LIB.fg_set_real(self._m, vr, value, 0)
        if LIB.fg_exit_init(self._m) == ERROR:
            raise ValueError("FingerPair: " + "; ".join(m for m in model.messages if m.startswith("invalid parameter")))
        model.messages.clear()  # the pulley-ratio warnings: params.FingerParams.warnings()
        pointers: list[Any] = [DOUBLES() for _ in range(4)] + [ctypes.c_void_p(), ctypes.c_void_p()]
        LIB.fg_arrays(self._m, *(ctypes.byref(p) for p in pointers))
        x, quad, u, out = (ctypes.cast(p, ctypes.c_void_p).value for p in pointers[:4])
        for name, address in (("x", x), ("quad", quad), ("u", u), ("out", out), ("work", pointers[4].value)):
            getattr(FingerPair, name).bind(self, address, model)
        self._struct = FpParams.from_address(pointers[5].value)  # the model's parameters, made by fp_params_from
        self._struct.owner = model
        self._p = ctypes.pointer(self._struct)
        self._ptr = (pointers[0], pointers[1], pointers[2], ctypes.cast(pointers[4], WORK), pointers[3])

    @property
    def time(self) -> float:
        """The time reached, s."""
        return LIB.fg_time(self._m)

    def advance(self, H: float, du=None) -> None:
        """Integrate over H seconds with the inputs self.u (+ du (t - t0) if du, the inputs' derivatives, is
        given); raise StepError on failure, with the state and the integrator exactly as before."""
        du_ptr = None
        if du is not None:
            du = np.ascontiguousarray(du, dtype=float)
            if du.shape != (NU,):
                raise ValueError(f"du holds the {NU} inputs' derivatives; got shape {du.shape}")
            du_ptr = du.ctypes.data_as(DOUBLES)
        status = LIB.fg_advance(self._m, H, du_ptr)
        if status != 0:
            raise StepError(FP_ERRORS.get(status, f"status {status}"))

    def update_outputs(self) -> None:
        """Recompute self.out (after changing the inputs or the state by hand)."""
        LIB.fp_outputs(self._p, self._ptr[3], self._ptr[0], self._ptr[1], self._ptr[2], self._ptr[4])

    def output(self, name: str) -> np.ndarray:
        """One output block, shaped as declared in OUTPUTS (a copy)."""
        block = next(b for b in OUTPUTS if b.name == name)
        return self.out[OUTPUT_SLICES[name]].reshape(block.shape).copy()

    def rhs(self, x=None) -> tuple:
        """(dx/dt, d quad/dt) at state x (default: the current state) and the current inputs."""
        x = _state(self.x if x is None else x)
        xd, qd = np.zeros(NX), np.zeros(NQUAD)
        LIB.fp_rhs(
            self._p, x.ctypes.data_as(DOUBLES), self._ptr[2], xd.ctypes.data_as(DOUBLES), qd.ctypes.data_as(DOUBLES)
        )
        return xd, qd

    def jacobian(self, x=None) -> np.ndarray:
        """d(dx/dt)/dx by complex-step differentiation, NX x NX."""
        x = _state(self.x if x is None else x)
        J = np.zeros((NX, NX))
        LIB.fp_jacobian(self._p, x.ctypes.data_as(DOUBLES), self._ptr[2], J.ctypes.data_as(DOUBLES))
        return J

    def stats(self) -> dict:
        """Integrator counters since the start."""
        v = (ctypes.c_long * 7)()
        LIB.fp_stats(self._ptr[3], v)
        return dict(
            zip(
                ("steps", "rejected", "newton_failures", "jacobians", "factorisations", "rhs", "newton_iterations"),
                list(v),
            )
        )
