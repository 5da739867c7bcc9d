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
from dataclasses import dataclass

import numpy as np

from .binding import DOUBLES, ERROR, FP_ERRORS, LIB, LOGGER, N_OUT, N_VARS, NQUAD, NU, NX, WORK, FpParams
from .tables import PARAMETERS, FingerParams
from ..variables import element_names


@dataclass(frozen=True)
class OutputBlock:
    """One (array) output: FMI name, shape, unit (or one unit per last index), description."""

    name: str
    shape: tuple
    unit: object
    description: str

    def units(self) -> list:
        """The unit of every element, in the order of params.element_names."""
        n = int(np.prod(self.shape))
        if isinstance(self.unit, str):
            return [self.unit] * n
        return list(self.unit) * (n // len(self.unit))


_LINK = "link i (1 = proximal)"
CALCULATED: tuple = tuple(  # calculated parameters: Table 1's cuboid inertias of the current parameters
    OutputBlock(f"I_{side}", (3, 3), "kg.m2", f"principal moment of inertia of {word} link i about its body axis k "
                "through the centre of mass (Table 1)") for side, word in (("A", "active"), ("P", "passive")))
# The order and shapes are those fp_outputs (finger_core.c) writes.
INPUTS: tuple = (  # name, unit, description, start: 3-vectors, in the order of the core's u
    ("tau_A", "N.m", "torque applied by the natural finger about active joint i (+z: flexes the joint)", (0.0,) * 3),
    ("F_tip", "N", "external force on the distal end of passive link 3 (grasp load), component k, inertial frame",
     (0.0,) * 3),
    ("r_O", "m", "centre of the object (a point of the cylinder's axis, the sphere's centre, a point of the plate), "
     "inertial frame; the start is in the palm of the passive finger, 10 mm from it at rest", (-0.01, -0.075, 0.0)),
    ("v_O", "m/s", "velocity of the object, inertial frame (0: a fixed object)", (0.0,) * 3),
)
U_START = np.concatenate([start for *_, start in INPUTS])
assert len(U_START) == NU

OUTPUTS: tuple = (
    OutputBlock("theta_A", (3,), "rad", "angle of active joint i (Denavit-Hartenberg, relative to the previous "
                "link; joint 1 to the base x axis), continuous"),
    OutputBlock("theta_P", (3,), "rad", "angle of passive joint i, as theta_A"),
    OutputBlock("dtheta_A", (3,), "rad/s", "rate of active joint i"),
    OutputBlock("dtheta_P", (3,), "rad/s", "rate of passive joint i"),
    OutputBlock("r_A", (3, 3), "m", f"centre of mass of active {_LINK}, component k, inertial frame"),
    OutputBlock("r_P", (3, 3), "m", f"centre of mass of passive {_LINK}, component k, inertial frame"),
    OutputBlock("rot_A", (3, 4), ("1", "1", "1", "rad"), f"orientation of active {_LINK} as VRML/X3D rotation: unit axis "
                "(k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])"),
    OutputBlock("rot_P", (3, 4), ("1", "1", "1", "rad"), f"orientation of passive {_LINK} as VRML/X3D rotation: unit axis "
                "(k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])"),
    OutputBlock("v_A", (3, 3), "m/s", f"velocity of the centre of mass of active {_LINK}, inertial frame"),
    OutputBlock("v_P", (3, 3), "m/s", f"velocity of the centre of mass of passive {_LINK}, inertial frame"),
    OutputBlock("omega_A", (3, 3), "rad/s", f"angular velocity of active {_LINK}, inertial frame"),
    OutputBlock("omega_P", (3, 3), "rad/s", f"angular velocity of passive {_LINK}, inertial frame"),
    OutputBlock("e_S", (3, 2), "m", "extension of string j of joint pair i (0 at the initial angles)"),
    OutputBlock("F_S", (3, 2), "N", "tension of string j of joint pair i at the active end: T0_S + K_S e + "
                "R_S de/dt (one-way strings: never below 0)"),
    OutputBlock("F_S_P", (3, 2), "N", "tension of string j of joint pair i at the passive end, after the tube's "
                "capstan friction (= F_S when mu_S = 0)"),
    OutputBlock("taut_S", (3, 2), "1", "1 while string j of joint pair i carries tension (always for a two-way "
                "string), 0 while a one-way string is slack"),
    OutputBlock("eta_S", (3,), "1", "transmission efficiency of joint pair i: the tension ratio along the tube of "
                "its tauter string, in the direction it transmits (1 without friction)"),
    OutputBlock("F_J_A", (3, 3), "N", "force of the translational coupling of active joint i on link i "
                "(reaction from the previous link or the base), inertial frame"),
    OutputBlock("F_J_P", (3, 3), "N", "force of the translational coupling of passive joint i on link i, "
                "inertial frame"),
    OutputBlock("T_J_A", (3, 3), "N.m", "torque of the rotational coupling of active joint i on link i, "
                "inertial frame"),
    OutputBlock("T_J_P", (3, 3), "N.m", "torque of the rotational coupling of passive joint i on link i, "
                "inertial frame"),
    OutputBlock("tau_S_A", (3,), "N.m", "torque of the string-tubes about active joint i on link i"),
    OutputBlock("tau_S_P", (3,), "N.m", "torque of the string-tubes about passive joint i on link i"),
    OutputBlock("tau_stop_A", (3,), "N.m", "torque of the end stops about active joint i on link i (0 within "
                "its range or with its stops off)"),
    OutputBlock("tau_stop_P", (3,), "N.m", "torque of the end stops about passive joint i on link i"),
    OutputBlock("F_cn_P", (3, 3), "N", "normal contact force of the object on passive link i, component k, "
                "inertial frame (docs/grasping.md)"),
    OutputBlock("F_ct_P", (3, 3), "N", "tangential (friction) contact force of the object on passive link i, "
                "inertial frame"),
    OutputBlock("r_c_P", (3, 3), "m", "contact point of passive link i: its surface point closest to the object "
                "(force-weighted over the two ends on a plate), inertial frame; 0 without an object"),
    OutputBlock("contact_P", (3,), "1", "1 while passive link i touches the object, else 0"),
    OutputBlock("F_O", (3,), "N", "total force of the finger on the object, inertial frame (for an object model)"),
    OutputBlock("F_grip", (), "N", "grip force: the sum of the magnitudes of the normal contact forces"),
    OutputBlock("P_in", (), "W", "power put in by tau_A, F_tip and a moving object (-F_O . v_O)"),
    OutputBlock("P_diss", (), "W", "power dissipated in all R elements (couplings, strings, tube friction, "
                "end stops)"),
    OutputBlock("P_fric", (), "W", "power dissipated by the capstan friction of the tubes (part of P_diss)"),
    OutputBlock("E_kin", (), "J", "kinetic energy of the six links"),
    OutputBlock("E_stored", (), "J", "energy stored in all C elements (couplings, strings, end stops) plus the "
                "gravitational potential -sum m g.r_C"),
    OutputBlock("W_in", (), "J", "work put in since the start, integral of P_in"),
    OutputBlock("E_diss", (), "J", "energy dissipated since the start, integral of P_diss"),
    OutputBlock("E_fric", (), "J", "energy dissipated by tube friction since the start, integral of P_fric"),
    OutputBlock("n_steps", (), "1", "integrator: internal steps accepted since the start (what a setting costs)"),
    OutputBlock("n_rejected", (), "1", "integrator: internal steps rejected by its error control since the start"),
    OutputBlock("n_newton", (), "1", "integrator: Newton iterations since the start (one right-hand side "
                "evaluation and one linear solve each)"),
    OutputBlock("n_jacobians", (), "1", "integrator: Jacobian evaluations since the start (114 complex-step "
                "right-hand sides each)"),
)
assert sum(int(np.prod(b.shape)) for b in OUTPUTS) == N_OUT


def variables() -> list:
    """(name, type, causality) of every variable of Finger.fmu by value reference, in the order slave.Finger
    declares them: the parameters (params.PARAMETERS; type "Boolean" or "Real"), the calculated parameters
    (CALCULATED), the inputs (INPUTS) and the outputs (OUTPUTS), arrays row-major; the C table
    models/finger/c/finger_table.h is generated from it (native/codegen.py)."""
    rows = [(name, "Boolean" if spec.check == "boolean" else "Real", "parameter")
            for spec in PARAMETERS for name in element_names(spec)]
    rows += [(name, "Real", "calculatedParameter") for block in CALCULATED for name in element_names(block)]
    rows += [(f"{name}[{i}]", "Real", "input") for name, *_ in INPUTS for i in (1, 2, 3)]
    rows += [(name, "Real", "output") for block in OUTPUTS for name in element_names(block)]
    return rows


@functools.lru_cache(maxsize=None)
def check_library() -> None:
    """ImportError unless the compiled Finger model (models/finger/c/finger_model.c) was built from the table these Python
    tables make (models/finger/c/finger_table.h): the same variables by value reference."""
    names = [LIB.fg_name(vr).decode() for vr in range(N_VARS)]
    if names != [name for name, *_ in variables()]:
        raise ImportError("the compiled Finger model's variables are not those of params.PARAMETERS and finger's "
                          "tables: run `python -m finger_fmu.native.codegen` if a table changed, and reinstall "
                          "finger-fmu")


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
            raise ValueError(f"FingerPair.{self.name} holds {self.shape[0]} values in place (the C core reads them "
                             f"there); got shape {values.shape}: assign {self.shape[0]} values or set elements")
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
        pointers = [DOUBLES() for _ in range(4)] + [ctypes.c_void_p(), ctypes.c_void_p()]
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
        LIB.fp_rhs(self._p, x.ctypes.data_as(DOUBLES), self._ptr[2], xd.ctypes.data_as(DOUBLES),
                   qd.ctypes.data_as(DOUBLES))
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
        return dict(zip(("steps", "rejected", "newton_failures", "jacobians", "factorisations", "rhs",
                         "newton_iterations"), list(v)))
