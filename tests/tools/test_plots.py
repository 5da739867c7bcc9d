"""The figures of plots.ALL on the paper scenario read at a glance: every check of figure_checks (words inside and
off the data, no curve hidden under another, one prefix per unit, the title centred, legend entries told apart)."""

import pytest
from conftest import as_result, run
from figure_checks import CHECKS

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


@pytest.mark.parametrize("check", CHECKS, ids=lambda c: c.__name__)
def test_the_figure_reads_at_a_glance(figure, check):
    check(figure)


def test_power_and_energy_share_one_prefix_chosen_from_the_data(paper):
    fig = plots.power_bookkeeping(paper)
    labels = {ax.yaxis.label.get_text() for ax in fig.axes}
    plots.pyplot().close(fig)
    assert labels == {"power (µW)", "energy (µJ)"}  # P_in peaks at 0.7 mW, W_in at 0.33 mJ


@pytest.mark.slow
def test_plot_all_writes_every_figure(paper, tmp_path):
    paths = plots.plot_all(paper[:1001], tmp_path / "figures")
    assert [p.name for p in paths] == [name for name, _ in plots.ALL]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in paths)
