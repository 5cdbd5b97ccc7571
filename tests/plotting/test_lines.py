"""``plotting.SimplifiedLines``: a LineCollection drawn path by path with matplotlib's path
simplification, checked against matplotlib's own LineCollection drawing the same curves: the
same picture to what simplification may change (a fraction of a pixel along a line), in the
same colours; what a path-by-path draw would not honour (dashes, offsets) drawn by
LineCollection."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

from planar3r.plotting import SimplifiedLines


def _curves(seed: int = 7) -> list[np.ndarray]:
    """Wavy closed curves of 300 to 600 points, a row of NaN splitting one of them."""
    rng = np.random.default_rng(seed)
    curves = []
    for k in range(6):
        t = np.linspace(0.0, 2 * np.pi, rng.integers(300, 600))
        r = 0.3 + 0.1 * k + 0.02 * np.sin(rng.integers(3, 9) * t)
        curves.append(np.c_[r * np.cos(t), r * np.sin(t)])
    curves[2][100] = np.nan
    return curves


def _pixels(kind, **style) -> np.ndarray:
    fig = Figure(figsize=(4, 4), dpi=120)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set(xlim=(-1, 1), ylim=(-1, 1))
    ax.set_axis_off()
    lines = kind(_curves(), **style)
    ax.add_collection(lines)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba(), dtype=float)


@pytest.mark.parametrize("style", [
    {"colors": "k", "linewidths": 0.8},
    {"array": np.arange(6.0), "cmap": "viridis", "norm": Normalize(0, 5), "linewidths": 1.5},
])
def test_the_same_curves_in_the_same_colours_as_matplotlibs_line_collection(style):
    mine, truth = _pixels(SimplifiedLines, **style), _pixels(LineCollection, **style)
    inked = (truth[..., :3] < 250).any(axis=-1) | (mine[..., :3] < 250).any(axis=-1)
    assert inked.sum() > 3000  # there is something drawn to compare
    difference = np.abs(mine - truth)[inked]
    # simplification moves a line by at most 1/9 px: a few pixels' antialiasing changes
    assert difference.mean() < 3.0
    assert np.quantile(difference.max(axis=-1), 0.99) < 80
    # the colours: each curve's ink is where matplotlib's is, in its colour
    for channel in range(3):
        assert mine[..., channel][inked].mean() == pytest.approx(
            truth[..., channel][inked].mean(), abs=1.5)


def test_each_path_is_drawn_by_draw_path_where_simplification_applies():
    fig = Figure()
    ax = fig.add_subplot()
    lines = ax.add_collection(SimplifiedLines(_curves(), colors="k"))
    renderer = FigureCanvasAgg(fig).get_renderer()
    drawn = []
    original = renderer.draw_path

    def spy(gc, path, transform, rgbFace=None):  # noqa: N803 -- matplotlib's name
        drawn.append(path)
        return original(gc, path, transform, rgbFace)

    renderer.draw_path = spy
    lines.draw(renderer)
    assert drawn == list(lines.get_paths())
    assert all(path.should_simplify for path in drawn)  # long paths of lines only


@pytest.mark.parametrize("style", [
    {"colors": "k", "linewidths": 1.0, "linestyles": "dashed"},
    {"colors": "k", "offsets": [(0.2, -0.1)]},  # shifted in data units
])
def test_what_a_path_by_path_draw_would_not_honour_is_drawn_by_line_collection_itself(style):
    mine, truth = _pixels(SimplifiedLines, **style), _pixels(LineCollection, **style)
    assert np.array_equal(mine, truth)


def test_a_hidden_collection_draws_nothing():
    style = {"colors": "k", "visible": False}
    blank = _pixels(SimplifiedLines, **style)
    assert (blank[..., :3] == 255).all()


def test_clipped_to_its_axes_as_a_line_collection_is():
    pictures = []
    for kind in (SimplifiedLines, LineCollection):
        fig = Figure(figsize=(4, 4), dpi=100)
        ax = fig.add_axes((0.25, 0.25, 0.5, 0.5))
        ax.set(xlim=(-0.4, 0.4), ylim=(-0.4, 0.4))  # most curves run out of it
        ax.set_axis_off()
        ax.add_collection(kind(_curves(), colors="k"))
        canvas = FigureCanvasAgg(fig)
        canvas.draw()
        pictures.append(np.asarray(canvas.buffer_rgba(), dtype=float))
    mine, truth = pictures
    outside = np.ones(mine.shape[:2], bool)
    outside[100:300, 100:300] = False  # the axes: 200 x 200 px in the middle
    assert (truth[outside][:, :3] == 255).all() and (mine[outside][:, :3] == 255).all()
    assert (mine[~outside][:, :3] < 250).any()
