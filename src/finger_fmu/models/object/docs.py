"""The Object's page of its FMU's documentation: the hooks fmu_docs, the generic builder, calls.

TEXT: what the model is (HTML); TABLES: the page's variable tables, (title, doc_tables name); REFERENCE: None, the
reference result records every output; REFERENCE_TEXT: the words after the reference result's name;
plot(result, plt): the figure of the default experiment; icon(canvas): model.png, a disc on a zigzag spring to a
wall.
"""

from __future__ import annotations

import numpy as np

REFERENCE = None
REFERENCE_TEXT = ": with F_O = 0 the object rests on its anchor; connect the Finger's force on it."
TABLES = (
    ("Parameters (fixed; checked at fmi2ExitInitializationMode)", "object-parameters"),
    ("Input and outputs", "object-variables"),
)

TEXT = """
<p>A rigid object that the finger grasps (a cylinder, sphere or plate), translating in 3D without rotation, free
or held by a spring-damper mount per inertial axis k: <code>m_O dv_O/dt = F_O + m_O g &minus; k_mount (r_O &minus;
r_anchor) &minus; d_mount v_O</code>, <code>dr_O/dt = v_O</code>; <code>k_mount,k = d_mount,k = 0</code>: free along k.
The input <code>F_O</code> is the force the finger exerts on the object (inertial frame), the outputs its centre
<code>r_O</code>, velocity <code>v_O</code> and the energy bookkeeping: <code>E_kin_O + E_mount_O + E_diss_O = W_F_O +
W_g_O</code> + the energy at the start.</p>
<p>Each axis is linear: a communication step is its exact solution, the matrix exponential of the axis with
<code>F_O</code> held over the step, or linear in time where the host passes its first derivative
(<code>fmi2SetRealInputDerivatives</code>, native build); the energies are integrated exactly with it (Van Loan's
integral). The object adds no integration error to a co-simulation. No output depends directly on the input.
A non-finite <code>F_O</code> refuses the step (fmi2Discard, the outputs kept).</p>
"""


def plot(result, plt):
    """The object's displacement from its start in the default experiment."""
    t = result["time"]
    fig, ax = plt.subplots(figsize=(6, 3), layout="constrained")
    for i, style in zip(range(1, 4), ("-", "--", ":")):  # dashed: equal curves stay visible
        ax.plot(t, 1e3 * (result[f"r_O[{i}]"] - result[f"r_O[{i}]"][0]), style, label=f"r_O[{i}]")
    ax.set(
        title="the default experiment: F_O = 0, the object rests on its anchor",
        xlabel="t (s)",
        ylabel="r_O - r0_O (mm)",
    )
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)
    return fig


def icon(canvas) -> None:
    """A disc on a zigzag spring to a wall."""
    size = canvas.size
    wall = 0.15 * size
    canvas.stroke(np.array([[wall, 0.2 * size], [wall, 0.8 * size]]), size / 40, (40, 40, 40, 255))
    zig = np.linspace(wall, 0.5 * size, 9)
    spring = np.column_stack([zig, size / 2 + 0.07 * size * np.array([0, 1, -1, 1, -1, 1, -1, 1, 0])])
    canvas.stroke(spring, size / 60, (90, 90, 90, 255))
    canvas.disc(np.array([0.68 * size, size / 2]), 0.2 * size, (60, 120, 170, 255))
