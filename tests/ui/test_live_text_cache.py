"""The live canvas's renderer keeps the pictures of the texts it draws
(:func:`planar3r.ui.canvas.renderer_class`): a figure drawn through it looks as Agg draws it
(every text, turned, clipped, translucent, in mathtext), and drawing it again, from the kept
pictures, gives exactly the same pixels."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.backends.backend_agg import RendererAgg
from matplotlib.figure import Figure

from planar3r.ui import canvas


def busy_figure(dpi: float) -> Figure:
    fig = Figure(figsize=(4, 3), dpi=dpi)
    ax = fig.subplots()
    ax.plot([0, 1], [0, 1])
    ax.set_title("Primary workspace: [0.25, 1.75] m")
    ax.set_xlabel("$x_0$ [m]")
    ax.set_ylabel("$\\dot q_1$ [deg/s]")  # turned 90 degrees
    ax.text(0.5, 0.5, "joint 3: case a\n$T_3$ = 0.8645 s", ha="center", color="#D55E00")
    ax.text(0.1, 0.2, "translucent, turned", rotation=30, alpha=0.5)
    ax.text(0.9, 0.95, "clipped at the axes' edge", clip_on=True, fontsize="large")  # as Agg
    fig.suptitle("Velocity (top) and acceleration (bottom)")
    return fig


def draw(fig: Figure, renderer) -> np.ndarray:
    fig.draw(renderer)
    return np.asarray(renderer.buffer_rgba()).astype(int)


@pytest.mark.parametrize("dpi", [72, 121, 181.5])
def test_texts_drawn_from_their_pictures_look_as_agg_draws_them(dpi):
    fig = busy_figure(dpi)
    width, height = (round(v) for v in fig.bbox.size)
    plain = draw(fig, RendererAgg(width, height, dpi))
    kept = canvas.renderer_class()(width, height, dpi)
    first = draw(fig, kept)
    difference = np.abs(first - plain)
    # the same pixels but for the rounding of a blend done once instead of glyph by glyph
    # (a translucent text's the most: its alpha is rounded into its picture first)
    assert difference.max() <= 6, f"pixels differ by up to {difference.max()}"
    assert (difference > 0).mean() < 0.01
    assert len(kept.texts) >= 8, "the texts were not kept"
    again = draw(fig, kept)
    np.testing.assert_array_equal(again, first)


def test_the_kept_pictures_stay_within_their_budget(monkeypatch):
    monkeypatch.setattr(canvas, "TEXT_CACHE_BYTES", 20_000)
    fig = Figure(figsize=(3, 1), dpi=100)
    text = fig.text(0.1, 0.5, "")
    renderer = canvas.renderer_class()(300, 100, 100)
    for k in range(40):
        text.set_text(f"H = 0.{k:04d} m²")
        fig.draw(renderer)
    kept = sum(p[0].nbytes for p in renderer.texts.values() if p is not None)
    assert 0 < kept <= 20_000 and len(renderer.texts) < 40
