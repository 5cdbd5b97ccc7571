"""Layered redrawing in planar3r.ui.live.Explorer: whatever path a change takes (a blit from some
layer up, a background patch, a full redraw), the canvas shows, pixel for pixel, what a full
redraw of the same figure shows, and full redraws happen only when asked for."""

from __future__ import annotations

import io

import ipywidgets as widgets
import numpy as np
import pytest
from matplotlib.patches import Rectangle
from PIL import Image

from planar3r.ui.live import Explorer


class Layered(Explorer):
    """A map line (layer 1) that ``width`` changes, a dot (layer 2) that ``x`` moves, a static
    axis whose limit ``zoom`` changes (not in a layer: a full redraw), and ``span``, whose large
    values ask for a full redraw and small ones patch the background."""

    layers = {"x": 2, "width": 1, "span": 1}

    def __init__(self) -> None:
        controls = {name: widgets.FloatSlider(value=1.0, min=0.1, max=5.0, step=0.1)
                    for name in ("x", "width", "zoom", "span")}
        self.patched = 0
        super().__init__(controls, width=3, height=2, dpi=50)

    def build(self) -> None:
        self.ax = self.fig.subplots()
        (self.curve,) = self.ax.plot([0, 1], [0, 1], linewidth=4)
        (self.dot,) = self.ax.plot([0.5], [0.5], "ro", markersize=12)
        self.static_line = self.ax.axhline(1.0, color="green", linewidth=3, zorder=1)
        self.drawing.animate(self.curve, layer=1)
        self.drawing.animate(self.dot, layer=2)
        self.ax.set_xlim(0, 5)
        self.ax.set_ylim(0, 5)

    def update(self, x, width, zoom, span) -> str:
        self.curve.set_data([0, width], [0, 4])
        self.dot.set_data([x], [2.0])
        self.ax.set_ylim(0, 5 * zoom)
        if span > 4:
            self.ax.set_xlim(0, span + 1)
            self.drawing.request_full_redraw()
        elif span != self.static_line.get_ydata()[0]:
            # Only the axes change: blank the whole figure, draw them again (a real explorer
            # blanks one panel's region and draws that axes only).
            self.static_line.set_ydata([span, span])
            blank = Rectangle((0, 0), 1, 1, transform=self.fig.transFigure, facecolor="white")
            blank.set_figure(self.fig)
            self.drawing.redraw_background(blank, self.ax)
            self.patched += 1
        return f"x = {x:.1f}"


def pixels(explorer) -> np.ndarray:
    return np.asarray(explorer.fig.canvas.get_renderer().buffer_rgba()).copy()


def full_redraw(explorer) -> np.ndarray:
    explorer.fig.canvas.draw()
    return pixels(explorer)


@pytest.fixture
def draws():
    """Full draws of the next explorer's figure, counted by its draw events."""
    counted = []

    def watch(explorer):
        explorer.fig.canvas.mpl_connect("draw_event", counted.append)
        return counted

    return watch


@pytest.mark.parametrize(("change", "full"), [
    ({"x": 2.0}, False),            # layer 2 over the cached layers 0 and 1
    ({"width": 3.0}, False),        # layers 1 and 2 over the cached layer 0
    ({"x": 3.0, "width": 0.5}, False),
    ({"span": 2.0}, False),         # layer 0 patched (redraw_background), then layers 1, 2
    ({"zoom": 2.0}, True),          # a slider in no layer
    ({"span": 4.5}, True),          # update asked for a full redraw
])
def test_each_redraw_path_shows_what_a_full_redraw_shows(change, full, draws):
    explorer = Layered()
    explorer.png()  # a save draws every artist: its picture must not become a background
    counted = draws(explorer)
    explorer.set(**change)
    assert len(counted) == int(full)
    assert np.array_equal(pixels(explorer), full_redraw(explorer)), change


def test_a_sequence_of_changes_keeps_every_cached_layer_right():
    explorer = Layered()
    for change in ({"width": 2.0}, {"x": 4.0}, {"span": 3.0}, {"x": 1.5}, {"zoom": 1.5},
                   {"width": 4.0}, {"span": 4.5}, {"x": 0.5}, {"span": 1.0}, {"x": 2.5}):
        explorer.png()
        explorer.set(**change)
        assert np.array_equal(pixels(explorer), full_redraw(explorer)), change
    assert explorer.patched >= 2


def test_png_shows_every_layer_in_place():
    explorer = Layered()
    explorer.set(x=3.0, width=2.0)
    picture = np.asarray(Image.open(io.BytesIO(explorer.png())).convert("RGBA"))
    assert np.array_equal(picture, pixels(explorer))


def test_layer_zero_cannot_be_animated():
    explorer = Layered()
    with pytest.raises(ValueError, match="layer must be 1 or more"):
        explorer.drawing.animate(explorer.static_line, layer=0)
