"""planar3r.ui.layers.LayeredCanvas alone, on a plain Agg figure (no widget, no explorer): every
way a change is drawn -- a blit from some layer up, a patched background, axes drawn again after
their limits moved (2D and 3D, with the axes, legends and texts a blank reaches) -- gives, pixel
for pixel, what a full draw of the same figure gives."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from planar3r.ui.layers import LayeredCanvas, extent


def figure(width: float = 3.0, height: float = 2.0, dpi: float = 50) -> Figure:
    fig = Figure(figsize=(width, height), dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


def pixels(fig) -> np.ndarray:
    return np.asarray(fig.canvas.get_renderer().buffer_rgba()).copy()


def full_draw(fig) -> np.ndarray:
    fig.canvas.draw()
    return pixels(fig)


def counted_draws(fig) -> list:
    draws = []
    fig.canvas.mpl_connect("draw_event", draws.append)
    return draws


@pytest.fixture
def two_layers():
    """A static axes, a thick line in layer 1 and a dot in layer 2 over it."""
    fig = figure()
    drawing = LayeredCanvas(fig)
    ax = fig.subplots()
    ax.set_xlim(0, 5)
    ax.set_ylim(0, 5)
    (line,) = ax.plot([0, 1], [0, 4], linewidth=4)
    (dot,) = ax.plot([0.5], [2.0], "ro", markersize=12)
    drawing.animate(line, layer=1)
    drawing.animate(dot, layer=2)
    fig.canvas.draw()
    return fig, drawing, ax, line, dot


@pytest.mark.parametrize("lowest", [1, 2, None])
def test_a_blit_from_any_layer_up_equals_a_full_draw(two_layers, lowest):
    fig, drawing, _, line, dot = two_layers
    draws = counted_draws(fig)
    drawing.begin()
    dot.set_data([3.0], [2.0])
    if lowest == 1:
        line.set_data([0, 4], [0, 4])
    assert drawing.redraw(lowest) is True
    assert draws == []
    assert np.array_equal(pixels(fig), full_draw(fig))


def test_layer_zero_a_full_request_and_a_first_change_draw_the_whole_figure():
    fig = figure()
    drawing = LayeredCanvas(fig)
    (line,) = fig.subplots().plot([0, 1], [0, 1])
    drawing.animate(line)
    draws = counted_draws(fig)
    drawing.begin()
    assert drawing.redraw(1) is False  # nothing cached before the first draw
    drawing.begin()
    assert drawing.redraw(0) is False
    drawing.begin(full=True)
    assert drawing.redraw(1) is False
    drawing.begin()
    drawing.request_full_redraw()
    assert drawing.redraw(1) is False
    assert len(draws) == 4
    drawing.begin()  # a new change forgets the request
    assert drawing.redraw(1) is True


def test_a_patched_background_is_drawn_under_every_layer(two_layers):
    fig, drawing, ax, _, dot = two_layers
    static = ax.axhline(1.0, color="green", linewidth=3)
    fig.canvas.draw()
    drawing.begin()
    static.set_ydata([3.0, 3.0])
    blank = Rectangle((0, 0), 1, 1, transform=fig.transFigure, facecolor="white")
    blank.set_figure(fig)
    drawing.redraw_background(blank, ax)
    dot.set_data([1.0], [1.0])
    assert drawing.redraw(2) is True  # from layer 1 up: the patch is below it
    assert np.array_equal(pixels(fig), full_draw(fig))


def test_saving_caches_nothing(two_layers):
    import io

    fig, drawing, _, _, dot = two_layers
    fig.savefig(io.BytesIO(), format="png")  # draws the animated artists too
    drawing.begin()
    dot.set_data([4.0], [4.0])
    drawing.redraw(2)
    assert np.array_equal(pixels(fig), full_draw(fig))


def test_layer_zero_cannot_be_animated():
    drawing = LayeredCanvas(figure())
    with pytest.raises(ValueError, match="layer must be 1 or more"):
        drawing.animate(Rectangle((0, 0), 1, 1), layer=0)


def test_axes_extents_are_none_before_the_first_draw_and_then_nothing_is_patched():
    fig = figure()
    drawing = LayeredCanvas(fig)
    ax = fig.subplots()
    assert drawing.axes_extents([ax]) is None
    assert drawing.axes_patch([ax], None) == []


def redraw_axes_after(fig, drawing, change, *axes) -> None:
    """One change that moves the limits of ``axes`` (``change()``), their axes drawn again."""
    drawing.begin()
    before = drawing.axes_extents(axes)
    change()
    drawing.redraw_axes(axes, before)
    assert drawing.redraw(1) is True


def test_axes_drawn_again_with_the_neighbours_and_the_figure_legend_a_blank_reaches():
    fig = figure(4, 2.4)
    drawing = LayeredCanvas(fig)
    left, right = fig.subplots(1, 2)
    left.plot([0, 1], [0, 1], label="static")
    right.plot([0, 1], [1, 0], label="other")
    (moving,) = left.plot([0.2], [0.5], "ko")
    drawing.animate(moving)
    left.set_xlabel("a long label that spills over")
    fig.legend(loc="center left", bbox_to_anchor=(0.1, 0.5), fontsize="small")  # over `left`
    fig.subplots_adjust(wspace=0.05, bottom=0.3)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    assert extent(left, renderer).overlaps(extent(right, renderer))  # the blank reaches right
    assert extent(left, renderer).overlaps(fig.legends[0].get_window_extent(renderer))

    def change():
        left.set_ylim(-10, 10)
        left.set_xlim(-100, 1000)
        moving.set_data([3.0], [2.0])

    redraw_axes_after(fig, drawing, change, left)
    assert np.array_equal(pixels(fig), full_draw(fig))


def test_overlapping_axes_are_drawn_again_in_the_order_of_a_full_draw():
    fig = figure()
    drawing = LayeredCanvas(fig)
    under = fig.add_axes([0.1, 0.1, 0.6, 0.6])
    over = fig.add_axes([0.4, 0.4, 0.5, 0.5])
    under.plot([0, 1], [0, 1], linewidth=6)
    over.plot([0, 1], [1, 0], linewidth=6)
    (moving,) = over.plot([0.5], [0.5], "ro")
    drawing.animate(moving)
    fig.canvas.draw()
    redraw_axes_after(fig, drawing, lambda: over.set_ylim(-3, 3), over)  # reaches `under`
    assert np.array_equal(pixels(fig), full_draw(fig))


def surface_figure():
    """A 3D axes with long axis labels, beside a 2D axes: a marker on it in layer 1."""
    fig = figure(5, 2.4, dpi=60)
    drawing = LayeredCanvas(fig)
    ax = fig.add_subplot(1, 2, 1, projection="3d", computed_zorder=False)
    side = fig.add_subplot(1, 2, 2)
    q = np.linspace(-1, 1, 9)
    ax.plot_surface(*np.meshgrid(q, q), np.outer(1 - q**2, 1 - q**2), cmap="viridis")
    ax.set_xlabel("$q_2$ [deg]")
    ax.set_ylabel("$q_3$ [deg]")
    ax.set_zlabel("$H$ [m$^2$], a long label")
    side.plot(q, q**2)
    (marker,) = ax.plot([0.0], [0.0], [0.5], "kD")
    drawing.animate(marker)
    fig.canvas.draw()
    return fig, drawing, ax, marker


def test_the_extent_of_a_3d_axes_holds_its_axis_labels():
    fig, _, ax, _ = surface_figure()
    renderer = fig.canvas.get_renderer()
    box = extent(ax, renderer)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        label = axis.label.get_window_extent(renderer)
        assert box.x0 <= label.x0 and box.y0 <= label.y0, axis.axis_name
        assert label.x1 <= box.x1 and label.y1 <= box.y1, axis.axis_name


@pytest.mark.parametrize("top", [0.8, 2.5, 40.0, 1.0])
def test_a_3d_axes_drawn_again_after_its_limits_moved_equals_a_full_draw(top):
    fig, drawing, ax, marker = surface_figure()

    def change():
        ax.set_zlim(0, top)
        marker.set_data_3d([0.3], [-0.2], [0.5 * top])

    redraw_axes_after(fig, drawing, change, ax)
    assert np.array_equal(pixels(fig), full_draw(fig)), top


def test_an_axes_a_change_drew_again_itself_is_measured_again_before_the_next_blank():
    """Extents are kept from change to change, but not that of an artist that a change drew
    again itself (redraw_background): it may have grown since, into the next blank."""
    fig = figure(4, 2.4)
    drawing = LayeredCanvas(fig)
    left, right = fig.subplots(1, 2)
    fig.subplots_adjust(wspace=0.5, top=0.75)
    left.plot([0, 1], [0, 1])
    left.set_title("left")
    (moving,) = right.plot([0.5], [0.5], "ro")
    drawing.animate(moving)
    fig.canvas.draw()
    redraw_axes_after(fig, drawing, lambda: left.set_ylim(-2, 2), left)  # `right` measured

    drawing.begin()  # `right` grows a title over `left`, drawn again by the change itself
    right.set_title("a long title that reaches over the left axes", loc="right")
    blank = Rectangle((0, 0), 1, 1, transform=fig.transFigure, facecolor="white")
    blank.set_figure(fig)
    drawing.redraw_background(blank, left, right)
    assert drawing.redraw(1) is True

    redraw_axes_after(fig, drawing, lambda: left.set_ylim(-3, 3), left)  # reaches the title
    assert np.array_equal(pixels(fig), full_draw(fig))


def test_from_change_to_change_only_the_axes_whose_limits_moved_are_measured(monkeypatch):
    """Measuring an axes costs about as much as drawing it: the others' extents are kept."""
    from planar3r.ui import layers

    fig = figure(4, 2.4)
    drawing = LayeredCanvas(fig)
    left, right = fig.subplots(1, 2)
    (moving,) = right.plot([0.5], [0.5], "ro")
    drawing.animate(moving)
    fig.canvas.draw()
    measured = []

    def counted(artist, renderer):
        measured.append(artist)
        return extent(artist, renderer)

    monkeypatch.setattr(layers, "extent", counted)
    redraw_axes_after(fig, drawing, lambda: left.set_ylim(-2, 2), left)
    assert measured == [left, left, right]  # before, after; its neighbour once
    measured.clear()
    for top in (3, 4):
        redraw_axes_after(fig, drawing, lambda top=top: left.set_ylim(-top, top), left)
    assert measured == [left, left]  # after each change; before: as it was drawn
    assert np.array_equal(pixels(fig), full_draw(fig))


def test_the_cached_pictures_cover_what_their_layers_can_draw_into_and_no_more():
    """A layer of artists clipped to one small axes caches only that axes' box (padded), not the
    figure; a blit over it still equals a full draw."""
    fig = figure(4.0, 3.0)
    drawing = LayeredCanvas(fig)
    small = fig.add_axes((0.1, 0.1, 0.3, 0.3))
    fig.add_axes((0.6, 0.6, 0.3, 0.3)).plot([0, 1], [1, 0])
    (line,) = small.plot([0, 1], [0, 1], linewidth=3)
    drawing.animate(line)
    fig.canvas.draw()
    box, axes = drawing.reach()[1], small.bbox
    assert box.x0 <= axes.x0 and box.y0 <= axes.y0 and axes.x1 <= box.x1 and axes.y1 <= box.y1
    assert box.width * box.height < 0.2 * fig.bbox.width * fig.bbox.height
    drawing.begin()
    line.set_ydata([1, 0.2])
    assert drawing.redraw() is True
    assert np.array_equal(pixels(fig), full_draw(fig))


def test_an_unclipped_text_moved_out_of_its_room_is_drawn_in_full_and_within_it_blitted():
    fig = figure(4.0, 3.0)
    drawing = LayeredCanvas(fig)
    ax = fig.add_axes((0.1, 0.1, 0.4, 0.4))
    (line,) = ax.plot([0, 1], [0, 1])
    label = fig.text(0.3, 0.6, "q2 = 10 deg", fontsize=12)  # unclipped: a text of the figure
    drawing.animate(line, label)
    fig.canvas.draw()
    draws = counted_draws(fig)
    drawing.begin()
    label.set_position((0.6, 0.6))  # across: within its room (the figure's width)
    label.set_text("q2 = 120 deg, longer")
    assert drawing.redraw() is True and draws == []
    assert np.array_equal(pixels(fig), full_draw(fig))
    drawing.begin()
    label.set_position((0.3, 0.9))  # up, out of its room: a full draw
    assert drawing.redraw() is False
    shown = pixels(fig)
    assert np.array_equal(shown, full_draw(fig))
    drawing.begin()  # the boxes were made again around where it is now: blitted again
    label.set_text("q2 = 30 deg")
    assert drawing.redraw() is True
    assert np.array_equal(pixels(fig), full_draw(fig))


def test_an_unclipped_line_that_leaves_its_axes_is_drawn_in_full():
    fig = figure(4.0, 3.0)
    drawing = LayeredCanvas(fig)
    ax = fig.add_axes((0.1, 0.1, 0.3, 0.3))
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    (dot,) = ax.plot([0.5], [0.5], "o", markersize=10, clip_on=False)
    drawing.animate(dot)
    fig.canvas.draw()
    drawing.begin()
    dot.set_data([0.9], [0.1])  # still over its axes
    assert drawing.redraw() is True
    assert np.array_equal(pixels(fig), full_draw(fig))
    drawing.begin()
    dot.set_data([2.5], [2.0])  # far outside them
    assert drawing.redraw() is False
    assert np.array_equal(pixels(fig), full_draw(fig))
