"""Legible on a projector and colour-safe (issue #19), for every explorer's live figure, with the
answers hidden and shown: every text drawn at least as high as the notebook's body text (14 px,
JupyterLab's and Voila's ``--jp-content-font-size1``) at ``SCALE=1``, and every line drawn in a
colour of the Okabe-Ito palette or a grey (nothing else to tell apart by hue)."""

from __future__ import annotations

import pytest
from matplotlib.colors import to_rgb
from matplotlib.lines import Line2D
from matplotlib.text import Text

from planar3r.ui.collection import NOTEBOOKS

#: Okabe & Ito (2008), "Color Universal Design": the eight colours, as published.
OKABE_ITO = ["#E69F00", "#56B4E9", "#009E73", "#F0E442", "#0072B2", "#D55E00", "#CC79A7",
             "#000000"]
BODY_TEXT_PX = 14.0


def explorers():
    return [pytest.param(entry.explorer_class(), id=entry.number) for entry in NOTEBOOKS]


def drawn(fig, kind):
    return [a for a in fig.findobj(kind) if a.get_visible() and
            all(p.get_visible() for p in _parents(a))]


def _parents(artist):
    out, a = [], artist
    while getattr(a, "axes", None) is not None and a.axes is not a:
        a = a.axes
        out.append(a)
    return out


@pytest.mark.parametrize("cls", explorers())
@pytest.mark.parametrize("shown", [False, True])
def test_every_text_of_a_live_figure_is_as_large_as_the_body_text(cls, shown):
    explorer = cls(show_answers=shown)
    explorer.png()
    fig = explorer.fig
    small = [(t.get_text(), round(t.get_fontsize() * fig.dpi / 72, 1))
             for t in drawn(fig, Text) if t.get_text().strip()
             and t.get_fontsize() * fig.dpi / 72 < BODY_TEXT_PX - 0.15]
    assert not small, f"texts under {BODY_TEXT_PX} px: {small}"


def _grey(rgb) -> bool:
    return max(rgb) - min(rgb) < 0.02


@pytest.mark.parametrize("cls", explorers())
def test_every_line_is_an_okabe_ito_colour_or_a_grey(cls):
    explorer = cls(show_answers=True)
    palette = [to_rgb(c) for c in OKABE_ITO]
    for line in drawn(explorer.fig, Line2D):
        rgb = to_rgb(line.get_color())
        assert _grey(rgb) or any(max(abs(a - b) for a, b in zip(rgb, c, strict=True)) < 0.01
                                 for c in palette), \
            f"{line.get_label()!r} is drawn in {line.get_color()}, not an Okabe-Ito colour"
