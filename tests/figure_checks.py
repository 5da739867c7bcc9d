"""Checks that a matplotlib figure reads at a glance, for the figures of the package and of every example.

Each check takes a figure drawn once (fig.canvas.draw()) and fails with what is wrong:
- texts_inside: no title, label, legend entry or annotation clipped by the figure's edge;
- legends_and_titles_outside: a legend, and no legend or title on any plot area;
- no_curve_hidden: every line and outline shows at least VISIBLE_SHARE of its pixels, each artist rendered
  alone (a curve under one drawn exactly over it, or under a wider one, is hidden; a wide band under a narrow
  line shows);
- one_prefix_per_unit: the axis labels of one unit (the last "(...)" of a label: mm, µJ, mN m) share one
  SI prefix across the figure;
- title_centred: the figure's title centred over its plot areas (not over the legend beside them);
- legend_entries_distinct: two entries of one legend drawn alike (line style, marker, width) differ in colour by
  at least DISTINCT in CIELAB (CIE76).
check_all runs them all; text_px is the size of a figure's smallest word, in pixels.
"""

from __future__ import annotations

import itertools
import re

import numpy as np
from matplotlib.backends.backend_agg import RendererAgg
from matplotlib.colors import to_hex, to_rgba
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

VISIBLE_SHARE = 0.1  # of a curve's opaque pixels at least this share not under the opaque pixels drawn after it
UNIT = re.compile(r"\(([pnµumkMG]?)(N m|W|J|N|m|s|Pa|Hz)\)$")
CENTRED = 0.02  # of the figure's width: how far the title's centre may lie from the plot areas'
DISTINCT = 25.0  # CIE76: the closest colours of matplotlib's tab10 are 28 apart, neighbours of 7 viridis shades 20


def extent(artist, fig):
    return artist.get_window_extent(fig.canvas.get_renderer())


def texts(fig) -> list:
    """The figure's words: suptitle, panel titles, axis labels, legend entries and titles, annotations."""
    legends = fig.legends + [ax.get_legend() for ax in fig.axes if ax.get_legend()]
    found = [fig._suptitle, *fig.texts]
    for legend in legends:
        found += [legend.get_title(), *legend.get_texts()]
    for ax in fig.axes:
        found += [ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label, *ax.texts]
    return [t for t in found if t is not None and t.get_visible() and t.get_text().strip()]


def texts_inside(fig) -> None:
    page = fig.bbox
    for t in texts(fig):
        box = extent(t, fig)
        assert page.x0 - 1 <= box.x0 and box.x1 <= page.x1 + 1 and page.y0 - 1 <= box.y0 and box.y1 <= page.y1 + 1, (
            f"{t.get_text()!r} is clipped"
        )


def legends_and_titles_outside(fig) -> None:
    areas = [ax.get_window_extent() for ax in fig.axes]
    legends = fig.legends + [ax.get_legend() for ax in fig.axes if ax.get_legend()]
    assert legends, "no legend"
    titles = [t for ax in fig.axes for t in (ax.title, ax._left_title, ax._right_title)] + [fig._suptitle]
    for artist in legends + [t for t in titles if t is not None and t.get_text()]:
        box = extent(artist, fig)
        for area in areas:
            assert not box.overlaps(area), f"{artist} overlaps a plot area"


def _alpha(fig, artists) -> np.ndarray:
    """The opacity (0..255) of artists drawn alone on a blank canvas of the figure's size."""
    renderer = RendererAgg(int(fig.bbox.width), int(fig.bbox.height), fig.dpi)
    for artist in artists:
        artist.draw(renderer)
    return np.asarray(renderer.buffer_rgba())[..., 3]


def _is_curve(artist) -> bool:
    return isinstance(artist, Line2D) or (isinstance(artist, Patch) and not artist.get_fill())


def _name(curve, n: int) -> str:
    colour = to_hex(curve.get_edgecolor() if isinstance(curve, Patch) else curve.get_color())
    label = curve.get_label()
    return f"{label!r} ({colour})" if not label.startswith("_") else f"the {colour} curve drawn {n + 1}."


def no_curve_hidden(fig) -> None:
    for ax in fig.axes:
        drawn = sorted((a for a in ax._children if a.get_visible()), key=lambda a: a.get_zorder())  # the draw order
        for n, curve in enumerate(drawn):
            if not _is_curve(curve):
                continue
            own = _alpha(fig, [curve]) > 127
            if not own.any():
                continue  # empty: a legend's proxy, a marker set of no points
            above = _alpha(fig, drawn[n + 1 :]) > 127
            share = np.count_nonzero(own & ~above) / np.count_nonzero(own)
            assert share >= VISIBLE_SHARE, (
                f"panel {ax.get_title()!r}: {_name(curve, n)} lies hidden under the curves drawn after it "
                f"({share:.0%} of it shows)"
            )


def units(fig) -> dict:
    """{unit: {prefixes}} of the figure's axis labels."""
    found: dict = {}
    for ax in fig.axes:
        for label in (ax.xaxis.label, ax.yaxis.label):
            match = UNIT.search(label.get_text().strip()) if label.get_visible() else None
            if match:
                found.setdefault(match[2], set()).add(match[1])
    return found


def one_prefix_per_unit(fig) -> None:
    mixed = {unit: sorted(prefixes) for unit, prefixes in units(fig).items() if len(prefixes) > 1}
    assert not mixed, f"one quantity in several prefixes: {mixed}"


def title_centred(fig) -> None:
    title = fig._suptitle
    if title is None or not title.get_text():
        return
    boxes = [ax.get_window_extent() for ax in fig.axes if ax.get_visible()]
    centre = 0.5 * (min(b.x0 for b in boxes) + max(b.x1 for b in boxes))
    box = extent(title, fig)
    off = abs(0.5 * (box.x0 + box.x1) - centre)
    assert off <= CENTRED * fig.bbox.width, f"the title is {off:.0f} px off the plot areas' centre"


def _lab(rgb) -> np.ndarray:
    """CIELAB (D65) of sRGB colours in 0..1."""
    rgb = np.asarray(rgb, dtype=float)
    linear = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    xyz = linear @ np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]).T
    xyz /= np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])], axis=-1)


def _looks(handle):
    """(how a legend handle is drawn but its colour, its colour on white), or None for other handles."""
    if isinstance(handle, Line2D):
        style = (handle.get_linestyle(), handle.get_marker(), round(handle.get_linewidth(), 1))
        colour = handle.get_color()
    elif isinstance(handle, Patch):
        style, colour = ("patch", handle.get_hatch()), handle.get_facecolor()
    else:
        return None
    r, g, b, a = to_rgba(colour, handle.get_alpha())
    return style, a * np.array([r, g, b]) + (1 - a)


def legend_entries_distinct(fig) -> None:
    for legend in fig.legends + [ax.get_legend() for ax in fig.axes if ax.get_legend()]:
        entries = [(text.get_text(), _looks(h)) for text, h in zip(legend.get_texts(), legend.legend_handles)]
        entries = [(label, looks) for label, looks in entries if looks is not None]
        for (a, (style_a, rgb_a)), (b, (style_b, rgb_b)) in itertools.combinations(entries, 2):
            if style_a == style_b:
                apart = float(np.linalg.norm(_lab(rgb_a) - _lab(rgb_b)))
                assert apart >= DISTINCT, f"legend entries {a!r} and {b!r} look alike (colours {apart:.0f} apart)"


def text_px(fig) -> float:
    """The height (px) of the figure's smallest font among its words and tick labels."""
    ticks = [t for ax in fig.axes for t in ax.get_xticklabels() + ax.get_yticklabels() if t.get_text()]
    return min(t.get_fontsize() for t in texts(fig) + ticks) * fig.dpi / 72


CHECKS = (
    texts_inside,
    legends_and_titles_outside,
    no_curve_hidden,
    one_prefix_per_unit,
    title_centred,
    legend_entries_distinct,
)


def check_all(fig) -> None:
    """Every check of CHECKS on fig, drawn here."""
    fig.canvas.draw()
    for check in CHECKS:
        check(fig)
