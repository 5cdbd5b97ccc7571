"""planar3r.ui.live was split by job (views, layers, reveal, sliders, markup), and the explorers
use those modules directly: live keeps its own names, and each name it handed on before the split
still works from it -- the same object as in its module -- with a DeprecationWarning naming that
module, until planar3r's REMOVED_IN. The explorer holds its parts and has no forwarding methods.
"""

from __future__ import annotations

import ipywidgets as widgets
import pytest

from planar3r.core import validation
from planar3r.core.deprecation import REMOVED_IN, Planar3RDeprecationWarning
from planar3r.ui import layers, live, markup, reveal, sliders

MOVED = {
    reveal: ("HIDE_ANSWERS", "HIDE_ITS", "HIDE_SOLUTION", "SHOW_ANSWERS", "SHOW_ITS",
             "SHOW_SOLUTION"),
    sliders: ("RENAMED", "RenamedKeywordError", "angle_slider", "bound_slider",
              "length_slider", "length_sliders", "spoken_name", "triple", "wrap_degrees"),
    markup: ("figure_html", "html_table", "question_html", "text"),
    validation: ("positive_scalar",),
}


@pytest.mark.parametrize(("module", "name"),
                         [(m, n) for m, names in MOVED.items() for n in names],
                         ids=lambda x: getattr(x, "__name__", x))
def test_a_moved_name_still_works_from_live_and_warns_naming_its_module(module, name):
    with pytest.warns(Planar3RDeprecationWarning) as caught:
        value = getattr(live, name)
    assert value is getattr(module, name)
    message = str(caught[0].message)
    assert f"planar3r.ui.live.{name}" in message and f"{module.__name__}.{name}" in message
    assert REMOVED_IN in message
    assert name not in live.__all__


def test_live_keeps_its_own_names():
    for name in ("Explorer", "LIVE_DPI", "BODY_TEXT_PX", "SliderRangeError"):
        assert name in live.__all__ and hasattr(live, name)
    assert live.SliderRangeError is sliders.SliderRangeError  # the README names it here
    with pytest.raises(AttributeError, match="no_such_name"):
        live.no_such_name  # noqa: B018


def test_the_explorers_import_from_live_only_what_live_defines():
    import ast
    from pathlib import Path

    import planar3r.ui.explorers as explorers

    for path in Path(explorers.__file__).parent.glob("*.py"):
        tree = ast.parse(path.read_text())
        through = [alias.name for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)
                   and (node.module or "").endswith("live") for alias in node.names]
        assert set(through) <= {"Explorer", "LIVE_DPI", "narrow_page"}, (path.name, through)
        assert all(name not in {n for names in MOVED.values() for n in names}
                   for name in through), (path.name, through)


def test_the_explorer_holds_the_parts_without_forwarding_methods():
    from planar3r.ui.views import Question

    class Line(live.Explorer):
        layers = {"slope": 1}
        views = (Question("Question 1 — a", prompt="a?"), Question("Question 2 — b", "b?"))

        def build(self):
            (self.line,) = self.fig.subplots().plot([0, 1], [0, 1])
            self.drawing.animate(self.line)

        def update(self, slope):
            self.line.set_ydata([0, slope])

    explorer = Line({"slope": widgets.FloatSlider(value=1.0)}, 3, 2, show_answers=False)
    assert explorer.questions == ("Question 1 — a", "Question 2 — b")
    assert isinstance(explorer.drawing, layers.LayeredCanvas)
    assert isinstance(explorer.reveal, reveal.Reveal)
    assert explorer.answers_button is explorer.reveal.answers_button
    assert explorer.reveal_buttons is explorer.reveal.reveal_buttons
    assert explorer.drawing.numbers == [1] and explorer.line.get_animated()
    for forwarded in ("animate", "answer_artists", "question_artists", "request_full_redraw",
                      "redraw_background", "axes_extents", "redraw_axes", "answers_shown",
                      "revealed"):
        assert not hasattr(explorer, forwarded), forwarded
    explorer.reveal_buttons[0].value = True
    assert explorer.reveal.revealed(0) and not explorer.reveal.revealed(1)
    explorer.reveal_buttons[1].value = True
    assert explorer.reveal.answers_shown
    assert explorer.answers_button.description == "Hide answers"


def test_set_refuses_with_the_sliders_error_and_sets_nothing():
    class Two(live.Explorer):
        def build(self):
            self.fig.subplots()

        def update(self, a, b):
            return f"{a} {b}"

    explorer = Two({"a": widgets.FloatSlider(value=1.0, min=0, max=2),
                    "b": widgets.FloatSlider(value=1.0, min=0, max=2)}, 3, 2)
    with pytest.raises(sliders.SliderRangeError, match=r"^b must be within its slider's range"):
        explorer.set(a=1.5, b=5.0)
    assert explorer.values() == {"a": 1.0, "b": 1.0}  # a was not set either
    with pytest.raises(sliders.SliderRangeError):
        explorer.set(a=float("nan"))
    explorer.set(a=1.5, b=0.5)
    assert explorer.readout.value == "1.5 0.5"
