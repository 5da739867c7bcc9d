"""The Finger's page of its FMU's documentation: the hooks fmu_docs, the generic builder, calls.

TEXT: what the model is (HTML); TABLES: the page's variable tables, (title, doc_tables name); REFERENCE: the output
blocks the reference result records (a selection); REFERENCE_TEXT: the words after the reference result's name;
plot(result, plt): the figure of the default experiment; icon(canvas): model.png, the two fingers at their
initial angles.
"""

from __future__ import annotations

import numpy as np

from .tables import FingerParams

PAPER = (
    "<i>Modeling and Simulation of a Three-Joint Prosthetic Finger Actuated by Remaining Functional "
    "Natural Fingers: A Bond Graph Approach</i>"
)

# what the reference result records: 16 columns, 1.1 MB at 1 ms (all 211 outputs would be 12 MB)
REFERENCE = ("theta_A", "theta_P", "e_S", "E_kin", "E_stored", "W_in", "E_diss")
REFERENCE_TEXT = (
    " (the joint angles, string extensions and energies; the other outputs are left out to keep the FMU "
    "small). With zero torques and no tip force the fingers stay at their initial angles: connect "
    "TorqueProfile.fmu for the paper scenario."
)
TABLES = (
    ("Inputs", "finger-inputs"),
    ("Parameters (fixed; checked at fmi2ExitInitializationMode)", "finger-parameters"),
    ("Outputs", "finger-outputs"),
)

# HTML; a backslash ending a line joins it to the next (short source lines, the page's lines as they are)
TEXT = f"""
<p>An active (natural) finger of three links drives a passive (prosthetic) finger of three links through
string-tube (Bowden cable) mechanisms, after {PAPER}. Each joint pair is coupled by two strings over 5 mm pulleys,
each string a spring <code>K_S</code> with a damper <code>R_S</code>, in the <i>like</i> (same sense) or
<i>unlike</i> (opposite sense) configuration. Every link is a rigid body in 3D (Newton-Euler), every joint a
compliant multibond coupling (the paper's Tables 2-3). The inputs are the torques of the natural finger
<code>tau_A</code> and a force on the passive fingertip <code>F_tip</code>; the outputs the joint angles, link
positions, orientations and velocities, string extensions and tensions, joint reactions and the energy balance.</p>
<h2>Equations</h2>
<table>
<tr><th>element</th><th>paper</th><th>equations</th></tr>
<tr><td>rigid body (each link)</td><td>sec. 1.2.1, eqs 1-2</td><td><code>M dv/dt = &Sigma;F + M g</code> (inertial
frame); <code>I d&omega;_B/dt = &tau;_B &minus; &omega;_B &times; I&omega;_B</code> (body frame); \
<code>dr/dt = v</code>,
<code>dR/dt = R[&omega;_B]&times;</code></td></tr>
<tr><td>translational coupling (each joint)</td><td>Table 2</td><td>\
<code>&Delta; = (r_c + R_c b) &minus; (r_p + R_p a)</code>,
<code>F = &minus;K_t &Delta; &minus; R_t d&Delta;/dt</code> on the child link, \
<code>&minus;F</code> on the parent</td></tr>
<tr><td>rotational coupling (each joint)</td><td>Table 3</td><td><code>u = R_p<sup>T</sup>R_c e_z</code>; stiffness
<code>V = (k_x u_y&sup2; + k_y u_x&sup2;)/2</code>, damping <code>R_r</code> on the relative rate about x and y; free
about z: <code>d&theta;/dt = &omega;_r,z</code></td></tr>
<tr><td>string-tube (string s of joint pair i, &sigma; = &plusmn;1)</td><td>Fig. 4, eq. 3</td><td>\
<code>e = &sigma;(r_A(&theta;_A
&minus; &theta;_A0) &minus; c r_P(&theta;_P &minus; &theta;_P0))</code>, c = +1 like, &minus;1 unlike; \
<code>F_S = K_S e + R_S de/dt</code>;
torques <code>&minus;&sigma; r_A F_S</code> (active joint), <code>+&sigma; c r_P F_S</code> (passive joint)</td></tr>
<tr><td>the paper scenario (TorqueProfile's default)</td><td>eqs 7-9</td><td><code>tau_A = (1, 0.25, 0.05) mN m &middot;
sin(&pi; t)</code></td></tr>
</table>
<p>Frames: inertial frame with the fingers in its x-y plane and every joint axis along +z; joint angles are
Denavit-Hartenberg angles relative to the previous link (joint 1 to the base x axis), positive about +z, continuous.
114 states (per link position, orientation, velocity, angular velocity; the six joint angles), integrated by an
implicit integrator with error control inside each communication step (parameters <code>rtol</code>,
<code>atol</code>, <code>h_max</code>). Optional and off by default: string pretension, one-way (slack) strings
and capstan friction in the tubes, joint end stops, contact of the passive links with one object (a cylinder, a
sphere or a plate), gravity (<code>g = 0</code>). Not modelled: contact between the links, friction about the
joint axes, rigid joints (the joints are the compliant couplings above).</p>
<p>The inputs are held over each communication step (zero-order hold); the native build also accepts first
derivatives (<code>fmi2SetRealInputDerivatives</code>). The communication step is free; 1 ms is the default
experiment's and the one the paper's figures use.</p>
"""


def plot(result, plt):
    """The active and the passive joint angles of the default experiment."""
    t = result["time"]
    fig, axes = plt.subplots(1, 2, figsize=(8, 3), sharex=True, layout="constrained")
    for ax, side, word in zip(axes, "AP", ("active", "passive")):
        for i, style in zip(range(1, 4), ("-", "--", ":")):  # dashed: equal angles stay visible
            ax.plot(t, np.degrees(result[f"theta_{side}[{i}]"]), style, label=f"joint {i}")
        ax.set(title=f"{word} joint angles", xlabel="t (s)", ylabel=f"theta_{side} (deg)")
        ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)
    return fig


def _joints(base, lengths, angles) -> np.ndarray:
    """Joint points (4, 2) of a planar 3-link chain: base, then each link's distal end (relative angles)."""
    points, phi, p = [np.asarray(base[:2], float)], 0.0, np.asarray(base[:2], float)
    for length, angle in zip(lengths, angles):
        phi += angle
        p = p + length * np.array([np.cos(phi), np.sin(phi)])
        points.append(p)
    return np.array(points)


def icon(canvas) -> None:
    """The two fingers at their initial angles (the paper's defaults), active orange, passive blue."""
    size = canvas.size
    p = FingerParams()
    chains = [_joints(p[f"r_base_{s}"], p[f"l_x_{s}"], p[f"theta0_{s}"]) for s in "AP"]
    every = np.vstack(chains)
    lo, hi = every.min(axis=0), every.max(axis=0)
    scale = 0.8 * size / max(hi - lo)
    for chain, colour in zip(chains, ((200, 120, 90, 255), (60, 90, 160, 255))):
        pixels = (chain - (lo + hi) / 2) * scale * np.array([1, -1]) + size / 2  # y up
        canvas.stroke(pixels, size / 24, colour)
        for q in pixels:  # the joints
            canvas.stroke(np.array([q, q]), size / 60, (255, 255, 255, 255))
