"""A quick-look GIF: the links as rectangles l_x by t_y in the x-y plane, the base plate behind them, and the
simulated time, with matplotlib's PillowWriter; the frame holds the whole motion.  Where the result has them
(keys.Extras): the strings as lines (green, grey while slack), joints at a stop red, the object and the contact
forces as magenta arrows ending at the contact points.

Needs the 'plot' extra (matplotlib, which brings Pillow).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np

from ..models.finger.tables import FingerParams
from ..progress import ProgressBar
from .keys import LINKS, base_plate, joint_points, link_sizes, sample, to_inertial
from .scene import (
    BASE_COLOUR,
    COLOURS,
    CONTACT_COLOUR,
    JOINT_COLOUR,
    OBJECT_COLOUR,
    OBJECT_NAMES,
    SIDE_NAMES,
    SLACK_COLOUR,
    STOP_COLOUR,
    TAUT_COLOUR,
    object_points,
)

PLOT_HEIGHT = 6.0  # in: the plot's height; its width follows the motion's aspect (3.5 to 12 in)
DPI = 100  # the frames at least 660 x 690 px
FONT_SIZE = 11  # pt: the legend's words (15 px at DPI), the time's 3 pt larger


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
    extras = keys.extras
    every = np.vstack([corners.reshape(-1, 2), plate, object_points(extras)[:, :2]])
    lo, hi = every.min(axis=0), every.max(axis=0)
    margin = 0.05 * (hi - lo).max()
    lo, hi = 1e3 * (lo - margin), 1e3 * (hi + margin)  # mm
    width = float(np.clip(PLOT_HEIGHT * (hi[0] - lo[0]) / (hi[1] - lo[1]), 3.5, 2.0 * PLOT_HEIGHT))  # the aspect
    fig = plt.figure(figsize=(width + 3.2, PLOT_HEIGHT + 0.9), dpi=DPI, layout="constrained")
    ax = fig.add_subplot()
    ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), aspect="equal", xlabel="x (mm)", ylabel="y (mm)")
    ax.grid(alpha=0.3)
    ax.add_patch(plt.Polygon(1e3 * plate, closed=True, facecolor=BASE_COLOUR, edgecolor="none", label="bases"))
    links = [
        ax.add_patch(
            plt.Polygon(
                1e3 * corners[j, 0],
                closed=True,
                facecolor=COLOURS[link[0]],
                edgecolor=JOINT_COLOUR,
                label=SIDE_NAMES[link[0]].split()[0] if link[1] == "1" else None,
            )
        )
        for j, link in enumerate(LINKS)
    ]
    proximal = 1e3 * joint_points(keys, params)[:, :, 0, :2]  # (6, n, 2) mm
    stopped = extras.at_stop if extras.at_stop is not None else np.zeros(proximal.shape[:2], dtype=bool)
    (joints,) = ax.plot(  # over the strings that end at them; a joint at a stop is drawn red instead (_extras)
        *proximal[~stopped[:, 0], 0].T, "o", color=JOINT_COLOUR, markersize=4, zorder=3.5, label="joints"
    )
    moves = _extras(ax, extras, proximal, (lo, hi), plt) if extras else []
    fig.legend(loc="outside right upper", fontsize=FONT_SIZE, frameon=False, handlelength=1.2)
    title = ax.set_title(f"t = {keys.time[0]:.2f} s", loc="left", fontsize=FONT_SIZE + 3)

    def draw(n: int) -> None:
        for j, patch in enumerate(links):
            patch.set_xy(1e3 * corners[j, n])
        joints.set_data(*proximal[~stopped[:, n], n].T)
        for move in moves:
            move(n)
        title.set_text(f"t = {keys.time[n]:.2f} s")

    return fig, draw


def _extras(ax, extras, proximal, frame, plt) -> list:
    """Draw extras (keys.Extras) on ax at frame 0; the functions move(n) that move them to frame n."""
    moves: list[Callable[[int], None]] = []
    if extras.object:
        centre = 1e3 * extras.centre[:, :2]  # mm
        if extras.object == 3:  # the plate's face through the centre, across the whole frame
            normal = np.array([np.cos(extras.phi_O), np.sin(extras.phi_O)])
            along = np.array([-normal[1], normal[0]])
            span = 2.0 * np.linalg.norm(frame[1] - frame[0])
            patch = ax.add_patch(
                plt.Polygon(
                    np.zeros((4, 2)),
                    closed=True,
                    facecolor=OBJECT_COLOUR,
                    edgecolor="none",
                    label=OBJECT_NAMES[3],
                    zorder=0.5,
                )
            )
            back = np.array([span * along, -span * along, -span * along - span * normal, span * along - span * normal])

            def place(n, patch=patch):
                patch.set_xy(centre[n] + back)  # clipped by the axes
        else:
            patch = ax.add_patch(
                plt.Circle(
                    centre[0],
                    1e3 * extras.R_O,
                    facecolor=OBJECT_COLOUR,
                    edgecolor="none",
                    label=OBJECT_NAMES[extras.object],
                    zorder=0.5,
                )
            )

            def place(n, patch=patch):
                patch.set_center(centre[n])

        place(0)
        moves.append(place)
    if extras.strings is not None:
        ends = 1e3 * extras.strings[..., :2]  # (3, 2, n, 2, 2) mm
        lines = [
            [
                ax.plot(
                    *ends[i, j, 0].T,
                    "-",
                    color=TAUT_COLOUR,
                    lw=1.2,
                    zorder=3,
                    label="string" if (i, j) == (0, 0) else None,
                )[0]
                for j in range(2)
            ]
            for i in range(3)
        ]
        ax.plot([], [], "-", color=SLACK_COLOUR, lw=1.2, label="slack string")

        def strings(n):
            for i in range(3):
                for j in range(2):
                    lines[i][j].set_data(*ends[i, j, n].T)
                    lines[i][j].set_color(TAUT_COLOUR if extras.taut[i, j, n] else SLACK_COLOUR)

        moves.append(strings)
    if extras.at_stop is not None:
        (stopped,) = ax.plot([], [], "o", color=STOP_COLOUR, markersize=6, zorder=4, label="joint at a stop")

        def stops(n):
            at = extras.at_stop[:, n]
            stopped.set_data(proximal[at, n, 0], proximal[at, n, 1])

        stops(0)
        moves.append(stops)
    if extras.contact is not None:
        arrows = 1e3 * extras.contact[..., :2]  # (3, n, 2, 2) mm
        quiver = ax.quiver(
            arrows[:, 0, 0, 0],
            arrows[:, 0, 0, 1],
            *(arrows[:, 0, 1] - arrows[:, 0, 0]).T,
            angles="xy",
            scale_units="xy",
            scale=1.0,
            color=CONTACT_COLOUR,
            width=0.012,
            zorder=5,
            label=f"contact force ({1e3 * extras.contact_scale:.3g} mm/N)",
        )

        def forces(n):
            quiver.set_offsets(arrows[:, n, 0])
            quiver.set_UVC(*(arrows[:, n, 1] - arrows[:, n, 0]).T)

        moves.append(forces)
    return moves


def write_gif(result, path: Path, params: FingerParams | None = None, fps: int = 25, speed: float = 1.0) -> Path:
    """GIF of result at fps frames per second of play, speed simulated seconds per second of play."""
    from matplotlib.animation import PillowWriter

    from ..plots import pyplot

    keys = sample(result, rate=fps / speed, params=params)
    fig, draw = gif_frames(keys, params)
    path = Path(path)
    writer = PillowWriter(fps=fps)
    bar = ProgressBar(path.name, len(keys.time), " frames")  # about 10 s for the paper scenario's 5 s
    with writer.saving(fig, path, dpi=fig.dpi):
        for n in range(len(keys.time)):
            draw(n)
            writer.grab_frame()
            bar(n + 1)
    bar.done()
    pyplot().close(fig)
    return path
