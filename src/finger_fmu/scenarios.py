"""The co-simulation scenarios in one place: which FMUs, how they are connected, the parameters they are
bound to and the experiment. The masters (cosim), the SSP packages (ssp) and the sweeps read them from here.

A connection is (source component, output, destination component, input); parameters are
{component: {variable: value}} over the FMUs' own start values.
"""

from __future__ import annotations

from dataclasses import dataclass, field

AXES = (1, 2, 3)


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str
    components: tuple
    connections: tuple
    parameters: dict = field(default_factory=dict)
    stop_time: float = 5.0  # s
    step_size: float = 1e-3  # s, the communication step


PAPER = Scenario(
    "FingerPaper",
    "The paper scenario: TorqueProfile (eqs 7-9) drives the finger pair",
    ("TorqueProfile", "Finger"),
    tuple(("TorqueProfile", f"tau[{i}]", "Finger", f"tau_A[{i}]") for i in AXES),
)

# The finger closes on a 40 mm cylinder held by a spring mount (Object.fmu): the torques ramp in 1 s to
# ten, twenty and forty times the amplitudes of eqs 7-9 and are held; the finger's contact force moves
# the object, whose pose the finger sees (docs/grasping.md).
GRASP_CENTRE = (-0.01, -0.075, 0.0)  # m: the start of Finger.r_O, in the passive finger's palm
GRASP = Scenario(
    "FingerGrasp",
    "The natural finger closes the prosthetic finger on a spring-mounted cylinder (Object.fmu)",
    ("TorqueProfile", "Finger", "Object"),
    PAPER.connections
    + tuple(("Finger", f"F_O[{k}]", "Object", f"F_O[{k}]") for k in AXES)
    + tuple(("Object", f"{q}[{k}]", "Finger", f"{q}[{k}]") for q in ("r_O", "v_O") for k in AXES),
    parameters={
        "TorqueProfile": {
            **{f"kind[{i}]": 3 for i in AXES},
            **{f"height[{i}]": h for i, h in zip(AXES, (0.01, 0.005, 0.002))},
            **{f"duration[{i}]": 1.0 for i in AXES},
        },
        "Finger": {"object": 1.0, "R_O": 0.02},
        "Object": {
            **{f"r0_O[{k}]": c for k, c in zip(AXES, GRASP_CENTRE)},
            **{f"r_anchor[{k}]": c for k, c in zip(AXES, GRASP_CENTRE)},
        },
    },
    stop_time=3.0,
)
