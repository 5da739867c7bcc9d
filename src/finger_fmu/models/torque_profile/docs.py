"""TorqueProfile's page of its FMU's documentation: the hooks fmu_docs, the generic builder, calls.

TEXT: what the model is (HTML); TABLES: the page's variable tables, (title, doc_tables name); REFERENCE: None, the
reference result records every output; REFERENCE_TEXT: the words after the reference result's name;
plot(result, plt): the figure of the default experiment; icon(canvas): model.png, the default torque curves.
"""

from __future__ import annotations

import numpy as np

from ..finger.docs import PAPER  # the paper whose scenario it drives

REFERENCE = None
REFERENCE_TEXT = "."
TABLES = (
    ("Parameters (fixed; checked at fmi2ExitInitializationMode)", "torque-profile-parameters"),
    ("Outputs", "torque-profile-outputs"),
)

# HTML; a backslash ending a line joins it to the next (short source lines, the page's lines as they are)
TEXT = f"""
<p>Prescribed joint torques <code>tau[1..3]</code> (N m) for the three active joints of Finger.fmu, connected
<code>TorqueProfile.tau[i] &rarr; Finger.tau_A[i]</code> (the paper scenario of {PAPER}). Per channel i a profile
kind and its numbers:</p>
<table>
<tr><th>kind</th><th>profile</th></tr>
<tr><td>1 sine (default)</td><td><code>offset + amplitude sin(2&pi; frequency t + phase)</code>; the defaults are the
paper's eqs 7-9: amplitudes 1, 0.25, 0.05 mN m at 0.5 Hz, <code>tau = amplitude sin(&pi; t)</code></td></tr>
<tr><td>2 step</td><td><code>offset</code>, and <code>offset + height</code> from <code>t_start</code> on</td></tr>
<tr><td>3 ramp</td><td><code>offset</code> until <code>t_start</code>, then linearly to \
<code>offset + height</code> over
<code>duration</code>, then held</td></tr>
<tr><td>4 table</td><td>piecewise-linear through the points of <code>table[i]</code> = <code>"t1,v1; t2,v2; ..."</code>
(s, N m), held constant outside them</td></tr>
</table>
<p>The outputs are exactly the profile at the communication point reached (before the first step: at the start
time). The native build also gives their first derivatives (<code>fmi2GetRealOutputDerivatives</code>).</p>
"""


def plot(result, plt):
    """The three torques of the default experiment (the paper's eqs 7-9)."""
    t = result["time"]
    fig, ax = plt.subplots(figsize=(6, 3), layout="constrained")
    for i in range(1, 4):
        ax.plot(t, 1e3 * result[f"tau[{i}]"], label=f"tau[{i}]")
    ax.set(title="torques of the default experiment (eqs 7-9)", xlabel="t (s)", ylabel="tau (mN m)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)
    return fig


def icon(canvas) -> None:
    """Three sine half-waves of decreasing amplitude over a time axis."""
    size = canvas.size
    t = np.linspace(0.0, 2.0, 200)
    for amplitude, colour in zip((1.0, 0.6, 0.3), ((200, 60, 60, 255), (60, 150, 60, 255), (60, 90, 200, 255))):
        curve = np.column_stack(
            [0.1 * size + 0.8 * size * t / 2.0, size / 2 - 0.35 * size * amplitude * np.sin(np.pi * t)]
        )
        canvas.stroke(curve, size / 40, colour)
    canvas.stroke(np.array([[0.1 * size, size / 2], [0.9 * size, size / 2]]), size / 80, (40, 40, 40, 255))
