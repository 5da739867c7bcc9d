"""Object.fmu: a rigid object the finger grasps, translating in 3D, free or spring-mounted; the pythonfmu facade
of the model in C (models/object/c/ob_model.h).

Per inertial axis k (no rotation: the cylinders, spheres and plates of the grasp studies are symmetric
enough that the finger's contact forces need only the centre):
    m_O dv_O/dt = F_O + m_O g - k_mount (r_O - r_anchor) - d_mount v_O,    dr_O/dt = v_O
with per-axis k_mount, d_mount (0 and 0: free).  The input F_O is the force the finger exerts on the object;
over each communication step it is held (this build) and the step is the exact solution of the linear axis
(the matrix exponential), so the object adds no integration error.  The outputs are the pose, the velocity
and the energy bookkeeping: E_kin_O + E_mount_O + E_diss_O = W_F_O + W_g_O + the energy at the start.

A thin adapter, as torque_profile.py is: the variables are declared from the C model's tables
(finger_fmu.models.object.binding.PARAMETERS, OUTPUTS, as params.ParamSpec rows); the checks of parameters, steps and restored
states, their messages and the serialized state are the C model's (through pythonfmu.slave_base.CModelSlave), the same
code as the native Object.fmu's, so the two builds give the same outputs bit for bit, the same messages and the
same state bytes. pythonfmu cannot return fmi2Error: a refusal here is fmi2OK with an error message (fmi2Discard
for doStep), where the native build returns fmi2Error.
"""
from __future__ import annotations

from pythonfmu import DefaultExperiment, Fmi2Causality, Fmi2Variability

from . import binding as object_model
from ... import __version__
from ...pythonfmu.slave_base import CModelSlave, UnitReal
from .binding import INPUTS, LIB, OUTPUTS, PARAMETERS
from ..variables import element_names

__all__ = ["Object", "PARAMETERS", "INPUTS", "OUTPUTS"]


class Object(CModelSlave):
    """A rigid object translating in 3D under the finger's force F_O, free or spring-mounted per axis."""

    author = "finger-fmu"
    description = ("Rigid object for grasping: translates in 3D (no rotation) under the force F_O of the finger, "
                   "free or on a spring-damper mount per axis; exact steps")
    version = __version__
    license = "MIT"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=5.0, step_size=1e-3)

    binding, prefix = object_model, "ob"  # the C model: life cycle, checks, messages and FMU state

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        m = self._m
        fixed = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        k = 0
        for spec in PARAMETERS:
            for name in element_names(spec):
                self.register_variable(UnitReal(
                    name, unit=spec.unit, description=spec.description, getter=lambda k=k: LIB.ob_par(m, k),
                    setter=lambda v, k=k: LIB.ob_set_par(m, k, float(v), self.initialized), **fixed))
                k += 1
        for block in INPUTS:  # F_O[1..3]: the model's input i
            for i, name in enumerate(element_names(block)):
                self.register_variable(UnitReal(
                    name, unit=block.unit, description=block.description, causality=Fmi2Causality.input,
                    variability=Fmi2Variability.continuous, getter=lambda i=i: LIB.ob_input(m, i),
                    setter=lambda v, i=i: LIB.ob_set_input(m, i, float(v))))
        names = [name for block in OUTPUTS for name in element_names(block)]
        blocks = [block for block in OUTPUTS for _ in element_names(block)]
        for j, (name, block) in enumerate(zip(names, blocks)):  # the model's output j
            self.register_variable(UnitReal(
                name, unit=block.unit, description=block.description, causality=Fmi2Causality.output,
                variability=Fmi2Variability.continuous, getter=lambda j=j: LIB.ob_output(m, j)))
