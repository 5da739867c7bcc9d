"""The figures read at a glance: legends and titles never on the data and never clipped, and no curve hidden
under another (curves that coincide by design, such as the work put in and the kinetic energy, are drawn as a
wide band under the narrow one), for every figure of plots.ALL on the paper scenario."""

import itertools

import numpy as np
import pytest
from conftest import as_result, run

from finger_fmu import plots


@pytest.fixture(scope="module")
def paper():
    return as_result(*run(T=5.0))


SLOWEST = ("fig09_centres_of_mass.png", "power_bookkeeping.png", "joint_reactions.png")  # the fast tier draws the rest


@pytest.fixture(
    scope="module",
    params=[pytest.param(name, marks=pytest.mark.slow if name in SLOWEST else ()) for name, _ in plots.ALL],
)
def figure(request, paper):
    fig = dict(plots.ALL)[request.param](paper)
    fig.canvas.draw()
    yield fig
    plots.pyplot().close(fig)


def extent(artist, fig):
    return artist.get_window_extent(fig.canvas.get_renderer())


def texts(fig):
    """The figure's words: suptitle, panel titles, axis labels, legend entries."""
    found = [fig._suptitle] + [t for legend in fig.legends for t in legend.get_texts()]
    for ax in fig.axes:
        found += [ax.title, ax.xaxis.label, ax.yaxis.label]
        found += ax.get_legend().get_texts() if ax.get_legend() else []
    return [t for t in found if t is not None and t.get_visible() and t.get_text().strip()]


def test_every_text_is_inside_the_figure(figure):
    page = figure.bbox
    for t in texts(figure):
        box = extent(t, figure)
        assert page.x0 - 1 <= box.x0 and box.x1 <= page.x1 + 1 and page.y0 - 1 <= box.y0 and box.y1 <= page.y1 + 1, (
            f"{t.get_text()!r} is clipped"
        )


def test_legends_and_titles_are_outside_every_plot_area(figure):
    areas = [ax.get_window_extent() for ax in figure.axes]
    legends = figure.legends + [ax.get_legend() for ax in figure.axes if ax.get_legend()]
    assert legends, "no legend"
    titles = [ax.title for ax in figure.axes] + [figure._suptitle]
    for artist in legends + [t for t in titles if t is not None and t.get_text()]:
        box = extent(artist, figure)
        for area in areas:
            assert not box.overlaps(area), f"{artist} overlaps a plot area"


def test_no_curve_lies_hidden_under_another(figure):
    for ax in figure.axes:
        low, high = ax.get_ylim()
        curves = [line for line in ax.get_lines() if len(line.get_xdata()) > 10]
        for a, b in itertools.combinations(curves, 2):
            if len(a.get_xdata()) != len(b.get_xdata()) or not np.array_equal(a.get_xdata(), b.get_xdata()):
                continue
            gap = np.max(np.abs(np.asarray(a.get_ydata()) - np.asarray(b.get_ydata()))) / (high - low)
            band = max(a.get_linewidth(), b.get_linewidth()) >= 3 * min(a.get_linewidth(), b.get_linewidth())
            assert gap > 0.01 or band, f"{ax.get_title()!r}: {a.get_label()} hides {b.get_label()}"


@pytest.mark.slow
def test_plot_all_writes_every_figure(paper, tmp_path):
    paths = plots.plot_all(paper[:1001], tmp_path / "figures")
    assert [p.name for p in paths] == [name for name, _ in plots.ALL]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in paths)
