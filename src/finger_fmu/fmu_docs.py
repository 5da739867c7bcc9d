"""What each FMU carries besides its model, in the layout of FMI 2.0.4 sec. 2.3 that the Modelica
Reference-FMUs use: ``model.png`` (the icon), ``documentation/index.html`` (what it is, the equations, the
variable tables generated from the code's own tables, a plot of the default experiment),
``documentation/licenses/`` (entry point ``license.txt``), for the pythonfmu build
``documentation/externalDependencies.html`` (what the host must provide, as the standard asks of a
``needsExecutionTool="true"`` FMU), and the reference result of the default experiment,
``extra/finger-fmu/<Name>_ref.csv``, run on the built FMU at build time.

``members(name, build, fmu)`` returns these files for the FMU at ``fmu``; both builds (build.py and
native/build.py) add them.  The plot needs matplotlib at build time (never in the host): without it the page
says so.  Everything is deterministic: the same FMU gives the same bytes.
"""
from __future__ import annotations

import html
import io
import re
import struct
import xml.etree.ElementTree as ET
import zipfile
import zlib
from pathlib import Path

import numpy as np

LICENSE_FILE = Path(__file__).parent / "LICENSE.txt"  # the project's license (MIT)
EXTRA_DIR = "extra/finger-fmu"  # the project's own subfolder of extra/ (FMI 2.0.4 sec. 2.3, Extra Directory)
# what the reference result of the Finger records (all 150 outputs at 1 ms would be 15 MB)
FINGER_REFERENCE = ("theta_A", "theta_P", "e_S", "E_kin", "E_stored", "W_in", "E_diss")
PAPER = ("<i>Modeling and Simulation of a Three-Joint Prosthetic Finger Actuated by Remaining Functional "
         "Natural Fingers: A Bond Graph Approach</i>")


# -- the reference result ----------------------------------------------------------------------------------
def reference_names(name: str, model_description: bytes) -> list:
    """The variables the reference result of FMU name records: Finger a selection, the others every output."""
    root = ET.fromstring(model_description)
    outputs = [sv.get("name") for sv in root.iter("ScalarVariable") if sv.get("causality") == "output"]
    if name != "Finger":
        return outputs
    return [n for n in outputs if n.split("[")[0] in FINGER_REFERENCE]


def run_default_experiment(fmu: Path, names: list) -> np.ndarray:
    """The FMU's default experiment in fmpy, recorded at every communication step (the experiment's stepSize)."""
    from fmpy import read_model_description, simulate_fmu

    step = float(read_model_description(str(fmu)).defaultExperiment.stepSize)
    return simulate_fmu(str(fmu), output_interval=step, output=names)


def csv_text(result: np.ndarray) -> bytes:
    """The result as CSV: a header of the variable names, every number in 17 significant digits (round trip)."""
    names = result.dtype.names
    lines = [",".join(f'"{n}"' if "," in n else n for n in names)]
    columns = [result[n].astype(float) for n in names]
    lines += [",".join(repr(float(v)) for v in row) for row in zip(*columns)]
    return ("\n".join(lines) + "\n").encode()


def result_svg(name: str, result: np.ndarray) -> bytes | None:
    """documentation/result.svg: the default experiment plotted; None without matplotlib."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    with matplotlib.rc_context({"svg.hashsalt": "finger-fmu", "font.size": 9}):
        t = result["time"]
        if name == "Finger":
            fig, axes = plt.subplots(1, 2, figsize=(8, 3), sharex=True, layout="constrained")
            for ax, side, word in zip(axes, "AP", ("active", "passive")):
                for i, style in zip(range(1, 4), ("-", "--", ":")):  # dashed: equal angles stay visible
                    ax.plot(t, np.degrees(result[f"theta_{side}[{i}]"]), style, label=f"joint {i}")
                ax.set(title=f"{word} joint angles", xlabel="t (s)", ylabel=f"theta_{side} (deg)")
                ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)
        elif name == "Object":
            fig, ax = plt.subplots(figsize=(6, 3), layout="constrained")
            for i, style in zip(range(1, 4), ("-", "--", ":")):  # dashed: equal curves stay visible
                ax.plot(t, 1e3 * (result[f"r_O[{i}]"] - result[f"r_O[{i}]"][0]), style, label=f"r_O[{i}]")
            ax.set(title="the default experiment: F_O = 0, the object rests on its anchor", xlabel="t (s)",
                   ylabel="r_O - r0_O (mm)")
            ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)
        else:
            fig, ax = plt.subplots(figsize=(6, 3), layout="constrained")
            for i in range(1, 4):
                ax.plot(t, 1e3 * result[f"tau[{i}]"], label=f"tau[{i}]")
            ax.set(title="torques of the default experiment (eqs 7-9)", xlabel="t (s)", ylabel="tau (mN m)")
            ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)
        out = io.BytesIO()
        fig.savefig(out, format="svg", metadata={"Date": None})
        plt.close(fig)
    return out.getvalue()


# -- the icon ----------------------------------------------------------------------------------------------
def _png(rgba: np.ndarray) -> bytes:
    """An RGBA uint8 image (h, w, 4) as PNG bytes."""
    h, w, _ = rgba.shape
    raw = b"".join(b"\x00" + rgba[y].tobytes() for y in range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def _joints(base, lengths, angles) -> np.ndarray:
    """Joint points (4, 2) of a planar 3-link chain: base, then each link's distal end (relative angles)."""
    points, phi, p = [np.asarray(base[:2], float)], 0.0, np.asarray(base[:2], float)
    for length, angle in zip(lengths, angles):
        phi += angle
        p = p + length * np.array([np.cos(phi), np.sin(phi)])
        points.append(p)
    return np.array(points)


def icon_png(name: str, size: int = 128) -> bytes:
    """model.png: the two fingers at their initial angles (the paper's defaults) for Finger, the default
    torque curves for TorqueProfile, a disc on a zigzag spring to a wall for Object; drawn here, so that the build
    needs no image library."""
    from .models.finger.tables import FingerParams

    y, x = np.mgrid[0:size, 0:size] + 0.5
    image = np.zeros((size, size, 4), np.uint8)
    image[...] = (255, 255, 255, 255)

    def stroke(points, radius, colour):
        for a, b in zip(points[:-1], points[1:]):
            d = b - a
            s = np.clip(((x - a[0]) * d[0] + (y - a[1]) * d[1]) / max(d @ d, 1e-12), 0.0, 1.0)
            near = (x - a[0] - s * d[0]) ** 2 + (y - a[1] - s * d[1]) ** 2 <= radius ** 2
            image[near] = colour

    if name == "Finger":
        p = FingerParams()
        chains = [_joints(p[f"r_base_{s}"], p[f"l_x_{s}"], p[f"theta0_{s}"]) for s in "AP"]
        every = np.vstack(chains)
        lo, hi = every.min(axis=0), every.max(axis=0)
        scale = 0.8 * size / max(hi - lo)
        for chain, colour in zip(chains, ((200, 120, 90, 255), (60, 90, 160, 255))):
            pixels = (chain - (lo + hi) / 2) * scale * np.array([1, -1]) + size / 2  # y up
            stroke(pixels, size / 24, colour)
            for q in pixels:  # the joints
                stroke(np.array([q, q]), size / 60, (255, 255, 255, 255))
    elif name == "Object":
        wall = 0.15 * size
        stroke(np.array([[wall, 0.2 * size], [wall, 0.8 * size]]), size / 40, (40, 40, 40, 255))
        zig = np.linspace(wall, 0.5 * size, 9)
        spring = np.column_stack([zig, size / 2 + 0.07 * size * np.array([0, 1, -1, 1, -1, 1, -1, 1, 0])])
        stroke(spring, size / 60, (90, 90, 90, 255))
        centre = np.array([0.68 * size, size / 2])
        image[(x - centre[0]) ** 2 + (y - centre[1]) ** 2 <= (0.2 * size) ** 2] = (60, 120, 170, 255)
    else:
        t = np.linspace(0.0, 2.0, 200)
        for k, (amplitude, colour) in enumerate(zip((1.0, 0.6, 0.3), ((200, 60, 60, 255), (60, 150, 60, 255),
                                                                        (60, 90, 200, 255)))):
            curve = np.column_stack([0.1 * size + 0.8 * size * t / 2.0,
                                     size / 2 - 0.35 * size * amplitude * np.sin(np.pi * t)])
            stroke(curve, size / 40, colour)
        stroke(np.array([[0.1 * size, size / 2], [0.9 * size, size / 2]]), size / 80, (40, 40, 40, 255))
    return _png(image)


# -- the documentation -------------------------------------------------------------------------------------
def _variables(model_description: bytes) -> dict:
    """{name: (value reference, causality, start)} of every ScalarVariable."""
    root = ET.fromstring(model_description)
    return {sv.get("name"): (sv.get("valueReference"), sv.get("causality", "local"), next(iter(sv)).get("start"))
            for sv in root.iter("ScalarVariable")}


def _cell(text: str) -> str:
    """A cell of doc_tables (Markdown: `name`) as HTML."""
    return re.sub(r"`([^`]*)`", r"<code>\1</code>", html.escape(str(text), quote=False))


def _table(name: str, variables: dict) -> str:
    """doc_tables.TABLES[name] (the docs' table from the code's own tables) as HTML, with a column of the
    value references of each row's elements (from the modelDescription)."""
    from .doc_tables import TABLES

    header, rows = TABLES[name]()
    lines = ["<table>", "<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in (header[0], "value references",
                                                                              *header[1:])) + "</tr>"]
    for row in rows:
        base = re.match(r"`(\w+)`", row[0]).group(1)
        vrs = [int(vr) for n, (vr, _, _) in variables.items() if n.split("[")[0] == base]
        shown = "-" if not vrs else str(vrs[0]) if len(vrs) == 1 else f"{min(vrs)}..{max(vrs)}"
        cells = (row[0], shown, *row[1:])
        lines.append("<tr>" + "".join(f"<td>{_cell(c)}</td>" for c in cells) + "</tr>")
    return "\n".join(lines + ["</table>"])


def _tables(name: str, variables: dict) -> list:
    """(title, html table) of FMU name: its inputs, parameters and outputs, and the calculated parameters."""
    if name == "Finger":
        tables = [("Inputs", _table("finger-inputs", variables)),
                  ("Parameters (fixed; checked at fmi2ExitInitializationMode)", _table("finger-parameters", variables)),
                  ("Outputs", _table("finger-outputs", variables))]
    elif name == "Object":
        tables = [("Parameters (fixed; checked at fmi2ExitInitializationMode)", _table("object-parameters", variables)),
                  ("Input and outputs", _table("object-variables", variables))]
    else:
        tables = [("Parameters (fixed; checked at fmi2ExitInitializationMode)",
                   _table("torque-profile-parameters", variables)),
                  ("Outputs", _table("torque-profile-outputs", variables))]
    derived = sorted({n.split("[")[0] for n, (_, causality, _) in variables.items() if causality == "calculatedParameter"})
    if derived:
        rows = "\n".join(f"<tr><td><code>{n}</code></td><td>calculated parameter (from the parameters at "
                         "initialisation; see the modelDescription)</td></tr>" for n in derived)
        tables.append(("Calculated parameters", f"<table>\n<tr><th>name</th><th>what</th></tr>\n{rows}\n</table>"))
    return tables


OBJECT_TEXT = """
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

FINGER_TEXT = f"""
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
frame); <code>I d&omega;_B/dt = &tau;_B &minus; &omega;_B &times; I&omega;_B</code> (body frame); <code>dr/dt = v</code>,
<code>dR/dt = R[&omega;_B]&times;</code></td></tr>
<tr><td>translational coupling (each joint)</td><td>Table 2</td><td><code>&Delta; = (r_c + R_c b) &minus; (r_p + R_p a)</code>,
<code>F = &minus;K_t &Delta; &minus; R_t d&Delta;/dt</code> on the child link, <code>&minus;F</code> on the parent</td></tr>
<tr><td>rotational coupling (each joint)</td><td>Table 3</td><td><code>u = R_p<sup>T</sup>R_c e_z</code>; stiffness
<code>V = (k_x u_y&sup2; + k_y u_x&sup2;)/2</code>, damping <code>R_r</code> on the relative rate about x and y; free
about z: <code>d&theta;/dt = &omega;_r,z</code></td></tr>
<tr><td>string-tube (string s of joint pair i, &sigma; = &plusmn;1)</td><td>Fig. 4, eq. 3</td><td><code>e = &sigma;(r_A(&theta;_A
&minus; &theta;_A0) &minus; c r_P(&theta;_P &minus; &theta;_P0))</code>, c = +1 like, &minus;1 unlike; <code>F_S = K_S e + R_S de/dt</code>;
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

TORQUE_PROFILE_TEXT = f"""
<p>Prescribed joint torques <code>tau[1..3]</code> (N m) for the three active joints of Finger.fmu, connected
<code>TorqueProfile.tau[i] &rarr; Finger.tau_A[i]</code> (the paper scenario of {PAPER}). Per channel i a profile
kind and its numbers:</p>
<table>
<tr><th>kind</th><th>profile</th></tr>
<tr><td>1 sine (default)</td><td><code>offset + amplitude sin(2&pi; frequency t + phase)</code>; the defaults are the
paper's eqs 7-9: amplitudes 1, 0.25, 0.05 mN m at 0.5 Hz, <code>tau = amplitude sin(&pi; t)</code></td></tr>
<tr><td>2 step</td><td><code>offset</code>, and <code>offset + height</code> from <code>t_start</code> on</td></tr>
<tr><td>3 ramp</td><td><code>offset</code> until <code>t_start</code>, then linearly to <code>offset + height</code> over
<code>duration</code>, then held</td></tr>
<tr><td>4 table</td><td>piecewise-linear through the points of <code>table[i]</code> = <code>"t1,v1; t2,v2; ..."</code>
(s, N m), held constant outside them</td></tr>
</table>
<p>The outputs are exactly the profile at the communication point reached (before the first step: at the start
time). The native build also gives their first derivatives (<code>fmi2GetRealOutputDerivatives</code>).</p>
"""

STYLE = ("body{font-family:sans-serif;max-width:60em;margin:1em auto;padding:0 1em;line-height:1.4}"
         "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;"
         "vertical-align:top;font-size:90%}th{background:#eee;text-align:left}code{font-size:95%}")


def index_html(name: str, build: str, model_description: bytes, plotted: bool, reference: str | None,
               compiled: dict | None = None) -> bytes:
    """documentation/index.html of FMU name of build ("pythonfmu" or "native"); compiled: {platform: compiler
    and flags} of the native binaries (the implementers' guide asks a binary FMU to document them)."""
    root = ET.fromstring(model_description)
    variables = _variables(model_description)
    experiment = root.find("DefaultExperiment")
    tables = _tables(name, variables)
    text = {"Finger": FINGER_TEXT, "TorqueProfile": TORQUE_PROFILE_TEXT, "Object": OBJECT_TEXT}[name]
    if build == "pythonfmu":
        build_text = ("<p>This is the <b>pythonfmu build</b> (<code>needsExecutionTool=\"true\"</code>): the binary "
                      "runs the model in a Python interpreter of the host process. What the host must provide is in "
                      "<a href=\"externalDependencies.html\">externalDependencies.html</a>. pythonfmu 0.7.0 cannot "
                      "return fmi2Error and drops every log message while debug logging is off: a refused parameter "
                      "is logged as an error (with logging on) and also written to the host's standard error, and "
                      "the first <code>fmi2DoStep</code> after it returns fmi2Discard.</p>")
    else:
        build_text = ("<p>This is the <b>native build</b> (<code>needsExecutionTool=\"false\"</code>): plain C, no "
                      "Python; binaries for the platforms under <code>binaries/</code> and the C sources under "
                      "<code>sources/</code> (C99, libm only) to compile for any other. A refused parameter makes "
                      "<code>fmi2ExitInitializationMode</code> return fmi2Error, with its message logged also while "
                      "debug logging is off.</p>")
        if compiled:
            build_text += ("<p>How the binaries were compiled (the same flags build <code>sources/</code> for another "
                           "platform; <code>-ffp-contract=off</code> keeps every build's results the same bits):</p>"
                           "<ul>" + "".join(f"<li><code>binaries/{html.escape(p)}</code>: <code>{html.escape(c)}</code>"
                                            "</li>" for p, c in sorted(compiled.items())) + "</ul>")
    start, stop, step = (experiment.get(k) for k in ("startTime", "stopTime", "stepSize"))
    if reference is None:
        result = "<p>fmpy was not installed when this FMU was built: there is no reference result.</p>"
    else:
        result = (f"<p>The default experiment, {start} to {stop} s with a communication step of {step} s (the "
                  f"output interval; inputs at their start values), run on this FMU with fmpy when it was built; "
                  f"its result is <code>{reference}</code>"
                  + (" (the joint angles, string extensions and energies; the other outputs are left out to keep "
                     "the FMU small). With zero torques and no tip force the fingers stay at their initial angles: "
                     "connect TorqueProfile.fmu for the paper scenario." if name == "Finger" else
                     ": with F_O = 0 the object rests on its anchor; connect the Finger's force on it."
                     if name == "Object" else ".") + "</p>")
        result += ('<p><img src="result.svg" alt="plot of the default experiment"></p>' if plotted else
                   "<p>matplotlib was not installed when this FMU was built: no plot (plot the CSV above).</p>")
    sections = "\n".join(f"<h3>{html.escape(title)}</h3>\n{table}" for title, table in tables)
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{name}</title><style>{STYLE}</style></head>
<body>
<h1><img src="../model.png" alt="" width="64" style="vertical-align:middle"> {name}</h1>
<p>{html.escape(root.get("description", ""))}. FMI {root.get("fmiVersion")} co-simulation, version
{html.escape(root.get("version", ""))}, generated by {html.escape(root.get("generationTool", ""))},
GUID <code>{html.escape(root.get("guid", ""))}</code>.</p>
{build_text}
{text}
<h2>Variables</h2>
<p>Array elements are structured names, 1-based (<code>K_S[2,1]</code>), with consecutive value references in the
order of the elements (the last index fastest).</p>
{sections}
<h2>Default experiment</h2>
{result}
<h2>Licenses</h2>
<p>See <a href="licenses/license.txt">licenses/license.txt</a>.</p>
</body></html>
"""
    return page.encode()


def external_dependencies_html(name: str) -> bytes:
    """documentation/externalDependencies.html of the pythonfmu build: what the host must provide."""
    import sys

    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{name}: external dependencies</title><style>{STYLE}</style></head>
<body>
<h1>{name} (pythonfmu build): what the host must provide</h1>
<p>This FMU has <code>needsExecutionTool="true"</code>: its binary
(<code>binaries/linux64/{name}.so</code>, pythonfmu 0.7.0's wrapper) embeds a Python interpreter in the host process
and runs the model's Python code from <code>resources/</code>, which carries everything of the model: the
project's package (vendored under a name unique to this FMU), pythonfmu's slave class and the compiled model
(a Linux x86-64 shared library). The host must provide:</p>
<ul>
<li><b>Linux x86-64</b> (the only binary inside; for other platforms use the native build of this FMU, plain C
with its sources).</li>
<li><b>Python 3 with numpy</b> (numpy &ge; 1.22; built with Python {sys.version_info.major}.{sys.version_info.minor}).
pythonfmu itself need not be installed: it travels inside the FMU.</li>
<li>No licence: nothing of it needs a runtime licence (its parts are under the MIT License, see
<a href="licenses/license.txt">licenses/</a>).</li>
<li><b>A Python host</b> (fmpy, the project's co-simulation master, Dask sweeps) already has the interpreter: the FMU
runs in it. <b>A C or C++ host</b> (OMSimulator, libcosim, the FMU compliance checker) must make libpython loadable
and tell the embedded interpreter where its packages are: run it in the environment <code>finger-fmu
host-env</code> prints (or <code>finger-fmu host-env HOST-COMMAND ...</code>), which sets the library path and
<code>PYTHONHOME</code>/<code>PYTHONPATH</code> of the Python that has numpy.</li>
</ul>
<p>Log messages: pythonfmu 0.7.0 passes the model's messages to the host's logger only while debug logging is on
(<code>loggingOn</code> of <code>fmi2Instantiate</code>, or <code>fmi2SetDebugLogging</code>); the model writes its
errors also to the standard error of the host process, so that a refused parameter is seen with logging off.</p>
</body></html>
""".encode()


def licenses(build: str) -> dict:
    """documentation/licenses/: the entry point license.txt, the project's license and those of bundled parts."""
    files = {"documentation/licenses/finger-fmu.txt": LICENSE_FILE.read_bytes()}
    entry = ["The licenses of this FMU.", "",
             "finger-fmu (the model, its C and Python code, this documentation): MIT License, finger-fmu.txt."]
    if build == "pythonfmu":
        from importlib.metadata import distribution

        dist = distribution("pythonfmu")
        text = next((f for f in dist.files or [] if f.name.upper().startswith("LICENSE")), None)
        if text is None:
            raise RuntimeError("the license of pythonfmu is not installed with it: cannot bundle its wrapper")
        files["documentation/licenses/pythonfmu.txt"] = Path(dist.locate_file(text)).read_bytes()
        entry.append(f"pythonfmu {dist.version} (the binary under binaries/ and its Python slave class under "
                     "resources/): MIT License, pythonfmu.txt.")
    else:
        entry.append("The FMI 2.0 headers under sources/ (fmi2Functions.h, fmi2FunctionTypes.h, fmi2TypesPlatform.h, "
                     "Modelica Association Project FMI): 2-Clause BSD License, its text in each header's first "
                     "comment.")
    files["documentation/licenses/license.txt"] = ("\n".join(entry) + "\n").encode()
    return files


def members(name: str, build: str, fmu: Path, compiled: dict | None = None) -> dict:
    """{archive name: bytes} of everything above for the built FMU at fmu (its modelDescription is read from it,
    its default experiment run on it); compiled: see index_html."""
    with zipfile.ZipFile(fmu) as z:
        model_description = z.read("modelDescription.xml")
    files = {"model.png": icon_png(name), **licenses(build)}
    try:
        result = run_default_experiment(fmu, reference_names(name, model_description))
    except ImportError:
        result = None
    reference = None
    plot = None
    if result is not None:
        reference = f"{EXTRA_DIR}/{name}_ref.csv"
        files[reference] = csv_text(result)
        plot = result_svg(name, result)
        if plot is not None:
            files["documentation/result.svg"] = plot
    files["documentation/index.html"] = index_html(name, build, model_description, plot is not None, reference,
                                                   compiled)
    if build == "pythonfmu":
        files["documentation/externalDependencies.html"] = external_dependencies_html(name)
    return files
