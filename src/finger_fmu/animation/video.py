"""A quick-look GIF: the links as rectangles l_x by t_y in the x-y plane, the base plate behind them, and the
simulated time, with matplotlib's PillowWriter; the frame holds the whole motion.

Needs the 'plot' extra (matplotlib, which brings Pillow).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..params import FingerParams
from ..progress import Progress
from .keys import LINKS, base_plate, joint_points, link_sizes, sample, to_inertial
from .scene import BASE_COLOUR, COLOURS, JOINT_COLOUR, SIDE_NAMES


def gif_frames(keys, params: FingerParams | None = None):
    """The GIF's figure at keys' first frame and a function draw(n) that moves it to frame n: (fig, draw)."""
    from ..plots import pyplot

    plt = pyplot()
    half = 0.5 * link_sizes(params)
    signs = np.array([(-1, -1), (1, -1), (1, 1), (-1, 1)])
    corners = to_inertial(keys, np.stack([np.column_stack([signs * h[:2], np.zeros(4)]) for h in half]))[..., :2]
    centre, size, axis = base_plate(params)
    across = np.array([-axis[1], axis[0]])  # in the x-y plane
    plate = centre[:2] + 0.5 * (signs[:, :1] * size[0] * axis[:2] + signs[:, 1:] * size[1] * across)
    every = np.vstack([corners.reshape(-1, 2), plate])
    lo, hi = every.min(axis=0), every.max(axis=0)
    margin = 0.05 * (hi - lo).max()
    lo, hi = 1e3 * (lo - margin), 1e3 * (hi + margin)  # mm
    width = float(np.clip(4.0 * (hi[0] - lo[0]) / (hi[1] - lo[1]), 2.5, 8.0))  # in: the motion's aspect
    fig = plt.figure(figsize=(width + 0.9, 4.9), dpi=80, layout="constrained")
    ax = fig.add_subplot()
    ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), aspect="equal", xlabel="x (mm)", ylabel="y (mm)")
    ax.grid(alpha=0.3)
    ax.add_patch(plt.Polygon(1e3 * plate, closed=True, facecolor=BASE_COLOUR, edgecolor="none", label="bases"))
    links = [ax.add_patch(plt.Polygon(1e3 * corners[j, 0], closed=True, facecolor=COLOURS[link[0]],
                                      edgecolor=JOINT_COLOUR, label=SIDE_NAMES[link[0]].split()[0] if link[1] == "1"
                                      else None))
             for j, link in enumerate(LINKS)]
    proximal = 1e3 * joint_points(keys, params)[:, :, 0, :2]  # (6, n, 2) mm
    joints, = ax.plot(proximal[:, 0, 0], proximal[:, 0, 1], "o", color=JOINT_COLOUR, markersize=3, label="joints")
    fig.legend(loc="outside lower center", ncol=4, fontsize=7, frameon=False, handlelength=1.0, columnspacing=1.0)
    title = ax.set_title(f"t = {keys.time[0]:.2f} s", loc="left", fontsize=11)

    def draw(n: int) -> None:
        for j, patch in enumerate(links):
            patch.set_xy(1e3 * corners[j, n])
        joints.set_data(proximal[:, n, 0], proximal[:, n, 1])
        title.set_text(f"t = {keys.time[n]:.2f} s")

    return fig, draw


def write_gif(result, path: Path, params: FingerParams | None = None, fps: float = 25.0, speed: float = 1.0) -> Path:
    """GIF of result at fps frames per second of play, speed simulated seconds per second of play."""
    from matplotlib.animation import PillowWriter

    from ..plots import pyplot

    keys = sample(result, rate=fps / speed)
    fig, draw = gif_frames(keys, params)
    path = Path(path)
    writer = PillowWriter(fps=fps)
    bar = Progress(path.name, len(keys.time), " frames")  # about 10 s for the paper scenario's 5 s
    with writer.saving(fig, path, dpi=fig.dpi):
        for n in range(len(keys.time)):
            draw(n)
            writer.grab_frame()
            bar(n + 1)
    bar.done()
    pyplot().close(fig)
    return path
