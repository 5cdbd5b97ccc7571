"""``PLANAR3R_SCALE`` (``make present SCALE=``) draws every explorer's figure and readout larger by
its factor -- larger text, not a wider canvas than the page: the figure's resolution and the
readout's font are multiplied by it, its width kept within what a 1280 px window leaves it
(``canvas.MAX_WIDTH_PX``), its layout made for a narrow page where it would not fit, and every
text inside the figure; unset, nothing changes."""

from __future__ import annotations

import pytest
from matplotlib.legend import Legend
from matplotlib.text import Text

from planar3r.ui import canvas
from planar3r.ui.collection import NOTEBOOKS
from planar3r.ui.environment import SCALE_VARIABLE
from planar3r.ui.explorers.singularities import SingularityExplorer
from planar3r.ui.live import LIVE_DPI

EXPLORERS = [pytest.param(entry, id=entry.number) for entry in NOTEBOOKS]


def drawn_boxes(fig, renderer):
    """(what, pixel box) of everything a draw of ``fig`` puts on the canvas and could run out
    of it: every visible axes with all it draws (its tight box: drawn ticks, labels, title,
    legend), every visible legend and text of the figure itself."""
    from matplotlib.axes import Axes

    boxes = []
    for artist in fig.get_children():
        if not artist.get_visible() or artist is fig.patch:
            continue
        if isinstance(artist, Axes):
            box = artist.get_tightbbox(renderer)
            if box is not None:
                boxes.append((f"axes {artist.get_title() or artist.get_label()!r}", box))
        elif isinstance(artist, (Legend, Text)) and (not isinstance(artist, Text)
                                                      or artist.get_text().strip()):
            boxes.append((type(artist).__name__, artist.get_window_extent(renderer)))
    return boxes


@pytest.mark.parametrize("entry", EXPLORERS)
@pytest.mark.parametrize("scale", ["1", "1.5", "2"])
def test_scale_enlarges_text_within_a_canvas_no_wider_than_the_page(entry, scale, monkeypatch):
    monkeypatch.setenv(SCALE_VARIABLE, scale)
    for shown in (False, True):
        explorer = entry.explorer_class()(show_answers=shown)
        explorer.png()  # drawn as a page shows it
        fig = explorer.fig
        width, height = fig.canvas.get_width_height()
        assert width <= canvas.MAX_WIDTH_PX, f"{width} px wide at SCALE={scale}"
        assert fig.dpi == pytest.approx(float(scale) * LIVE_DPI)
        outside = [(what, [round(v) for v in box.extents])
                   for what, box in drawn_boxes(fig, fig.canvas.get_renderer())
                   if box.x0 < -1 or box.y0 < -1 or box.x1 > width + 1 or box.y1 > height + 1]
        assert not outside, f"out of the {width} x {height} px figure: {outside}"
        expected = "" if scale == "1" else f"{float(scale):g}em"
        assert (explorer.readout.style.font_size or "") == expected


@pytest.mark.parametrize("entry", EXPLORERS)
def test_without_a_scale_the_figure_is_as_designed(entry, monkeypatch):
    monkeypatch.delenv(SCALE_VARIABLE, raising=False)
    plain = entry.explorer_class()()
    monkeypatch.setenv(SCALE_VARIABLE, "1")
    assert plain.fig.canvas.get_width_height() == \
        entry.explorer_class()().fig.canvas.get_width_height()
    assert not plain.narrow and plain.fig.dpi == LIVE_DPI


def test_a_scale_out_of_range_is_refused_naming_the_variable(monkeypatch):
    monkeypatch.setenv(SCALE_VARIABLE, "0.1")
    with pytest.raises(ValueError, match=r"PLANAR3R_SCALE \(SCALE\) must be a number from 0.5"):
        SingularityExplorer()


def panel_pictures(html_text: str):
    """The PNG pictures embedded in a solution panel's HTML, decoded (PIL images)."""
    import base64
    import io
    import re

    from PIL import Image

    return [Image.open(io.BytesIO(base64.b64decode(data)))
            for data in re.findall(r'src="data:image/png;base64,([^"]+)"', html_text)]


@pytest.mark.parametrize("scale", ["1", "2"])
def test_the_solution_panels_pictures_follow_the_scale_within_the_page(scale, monkeypatch):
    # Drawn at the static figures' resolution (text of 10 pt at least: 14 px) times the scale,
    # as wide as the page allows at most, shown at their own size.
    from planar3r.plotting.basics import DPI

    monkeypatch.setenv(SCALE_VARIABLE, scale)
    for entry in NOTEBOOKS:
        explorer = entry.explorer_class()(show_answers=True)
        for k in range(len(explorer.questions)):
            html_text = explorer.solution_html(k)
            (picture,) = panel_pictures(html_text)
            assert picture.info["dpi"][0] == pytest.approx(DPI * float(scale), abs=0.01)
            assert picture.size[0] <= canvas.MAX_WIDTH_PX, (entry.number, k, picture.size)
            assert "max-width:100%" in html_text
