"""A quick-look GIF: the links as rectangles l_x by t_y in the x-y plane, with matplotlib's PillowWriter.

Needs the 'plot' extra (matplotlib, which brings Pillow).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..params import FingerParams
from .keys import LINKS, joint_points, link_sizes, sample, to_inertial
from .scene import COLOURS, JOINT_COLOUR, SIDE_NAMES


def write_gif(result, path: Path, params: FingerParams | None = None, fps: float = 25.0, speed: float = 1.0) -> Path:
    """GIF of result at fps frames per second of play, speed simulated seconds per second of play."""
    from matplotlib.animation import PillowWriter

    from ..plots import pyplot

    plt = pyplot()

    keys = sample(result, rate=fps / speed)
    half = 0.5 * link_sizes(params)
    signs = np.array([(-1, -1), (1, -1), (1, 1), (-1, 1)])
    corners = to_inertial(keys, np.stack([np.column_stack([signs * h[:2], np.zeros(4)]) for h in half]))[..., :2]
    lo, hi = corners.reshape(-1, 2).min(axis=0), corners.reshape(-1, 2).max(axis=0)
    margin = 0.05 * (hi - lo).max()
    fig, ax = plt.subplots(figsize=(6, 4.5), dpi=80)
    ax.set(xlim=(1e3 * (lo[0] - margin), 1e3 * (hi[0] + margin)), ylim=(1e3 * (lo[1] - margin), 1e3 * (hi[1] + margin)),
           aspect="equal", xlabel="x (mm)", ylabel="y (mm)")
    ax.grid(alpha=0.3)
    links = [ax.add_patch(plt.Polygon(1e3 * corners[j, 0], closed=True, facecolor=COLOURS[link[0]],
                                      edgecolor=JOINT_COLOUR, label=f"{SIDE_NAMES[link[0]]} finger" if link[1] == "1"
                                      else None))
             for j, link in enumerate(LINKS)]
    proximal = 1e3 * joint_points(keys, params)[:, :, 0, :2]  # (6, n, 2) mm
    joints, = ax.plot(proximal[:, 0, 0], proximal[:, 0, 1], "o", color=JOINT_COLOUR, markersize=4, label="joints")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)
    title = ax.set_title(f"t = {keys.time[0]:.2f} s")
    fig.tight_layout()

    path = Path(path)
    writer = PillowWriter(fps=fps)
    with writer.saving(fig, path, dpi=fig.dpi):
        for n in range(len(keys.time)):
            for j, patch in enumerate(links):
                patch.set_xy(1e3 * corners[j, n])
            joints.set_data(proximal[:, n, 0], proximal[:, n, 1])
            title.set_text(f"t = {keys.time[n]:.2f} s")
            writer.grab_frame()
    plt.close(fig)
    return path
