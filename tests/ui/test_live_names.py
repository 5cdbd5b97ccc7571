"""planar3r.ui.live was split by job (layers, reveal, sliders, markup): every name it had is
still importable from it, the same object as in its new module (tests/test_old_imports.py
checks the old path, planar3r.live, and the names of before the layers)."""

from __future__ import annotations

import pytest

from planar3r.ui import layers, live, markup, reveal, sliders

MOVED = {
    reveal: ("HIDE_ANSWERS", "HIDE_ITS", "HIDE_SOLUTION", "SHOW_ANSWERS", "SHOW_ITS",
             "SHOW_SOLUTION"),
    sliders: ("RENAMED", "RenamedKeywordError", "SliderRangeError", "angle_slider",
              "bound_slider", "length_slider", "refuse_renamed", "spoken_name", "triple",
              "wrap_degrees"),
    markup: ("figure_html", "html_table", "question_html", "text"),
}


@pytest.mark.parametrize(("module", "name"),
                         [(m, n) for m, names in MOVED.items() for n in names],
                         ids=lambda x: getattr(x, "__name__", x))
def test_a_moved_name_is_the_same_object_in_live(module, name):
    assert getattr(live, name) is getattr(module, name)
    assert name in live.__all__


def test_live_keeps_its_own_names_and_those_it_handed_on():
    for name in ("Explorer", "LIVE_DPI", "BODY_TEXT_PX"):
        assert name in live.__all__ and hasattr(live, name)
    for name in ("app_mode", "display_scale", "live_figure", "positive_scalar"):
        assert hasattr(live, name)


def test_the_explorer_holds_the_parts_and_hands_on_to_them():
    import ipywidgets as widgets

    class Line(live.Explorer):
        layers = {"slope": 1}
        questions = ("Question 1", "Question 2")

        def build(self):
            (self.line,) = self.fig.subplots().plot([0, 1], [0, 1])
            self.animate(self.line)

        def update(self, slope):
            self.line.set_ydata([0, slope])
            return f"slope {slope:.1f}"

    explorer = Line({"slope": widgets.FloatSlider(value=1.0)}, 3, 2, show_answers=False)
    assert isinstance(explorer.drawing, layers.LayeredCanvas)
    assert isinstance(explorer.reveal, reveal.Reveal)
    assert explorer.answers_button is explorer.reveal.answers_button
    assert explorer.reveal_buttons is explorer.reveal.reveal_buttons
    assert explorer.drawing.numbers == [1] and explorer.line.get_animated()
    explorer.reveal_buttons[0].value = True
    assert explorer.revealed(0) and not explorer.revealed(1) and not explorer.answers_shown
    explorer.reveal_buttons[1].value = True
    assert explorer.answers_shown and explorer.answers_button.description == "Hide answers"

