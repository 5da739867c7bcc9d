"""Object.fmu: a rigid object the finger grasps, translating in 3D, free or spring-mounted; the pythonfmu facade
of the model in C (models/object/c/ob_model.h).

Per inertial axis k (no rotation: the cylinders, spheres and plates of the grasp studies are symmetric
enough that the finger's contact forces need only the centre):
    m_O dv_O/dt = F_O + m_O g - k_mount (r_O - r_anchor) - d_mount v_O,    dr_O/dt = v_O
with per-axis k_mount, d_mount (0 and 0: free).  The input F_O is the force the finger exerts on the object;
over each communication step it is held (this build) and the step is the exact solution of the linear axis
(the matrix exponential), so the object adds no integration error.  The outputs are the pose, the velocity
and the energy bookkeeping: E_kin_O + E_mount_O + E_diss_O = W_F_O + W_g_O + the energy at the start.

A thin adapter, as the TorqueProfile's slave is: the variables are declared from the model's tables
(tables.VARIABLES) by the shared base class (pythonfmu/slave_base.py CModelSlave); the checks of parameters,
steps and restored states, their messages and the serialized state are the C model's, the same code as the
native Object.fmu's, so the two builds give the same outputs bit for bit, the same messages and the same state
bytes. pythonfmu cannot return fmi2Error: a refusal here is fmi2OK with an error message (fmi2Discard for
doStep), where the native build returns fmi2Error.
"""

from __future__ import annotations

from ...pythonfmu.slave_base import CModelSlave
from . import binding as object_model
from .binding import LIB
from .tables import VARIABLES

__all__ = ["Object"]


class Object(CModelSlave):
    """A rigid object translating in 3D under the finger's force F_O, free or spring-mounted per axis."""

    binding, prefix, variables = object_model, "ob", VARIABLES  # the C model and its tables

    def access(self, scalar) -> tuple:
        m, n = self._m, scalar.n  # the model's parameter, input or output n
        if scalar.block.causality == "parameter":
            return (lambda: LIB.ob_par(m, n)), (lambda v: LIB.ob_set_par(m, n, float(v), self.initialized))
        if scalar.block.causality == "input":
            return (lambda: LIB.ob_input(m, n)), (lambda v: LIB.ob_set_input(m, n, float(v)))
        return (lambda: LIB.ob_output(m, n)), None
