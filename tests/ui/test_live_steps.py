"""One step of any slider changes the live figure's pixels (issue #14: "one key press on a
slider -> the figure's pixels changed"), in every explorer of the collection, with the answers
hidden (as an app opens) and shown.

A step is what one arrow key does in the browser: the slider's increment, up and back down. The
pixels compared are the Agg buffer that the next frame sends (``benchmarks/browser.py`` times
the same in a real browser).
"""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np
import pytest

from planar3r.ui.collection import NOTEBOOKS

#: One key press after another: +1, +1, -1, -1 increments (a drag there and back).
STEPS = (1, 1, -1, -1)


def pixels(explorer) -> np.ndarray:
    return np.asarray(explorer.fig.canvas.get_renderer().buffer_rgba()).copy()


@pytest.mark.slow
@pytest.mark.parametrize("answers", [False, True], ids=["answers hidden", "answers shown"])
@pytest.mark.parametrize("number", [n.number for n in NOTEBOOKS])
def test_every_slider_step_changes_the_figures_pixels(number, answers):
    entry = next(n for n in NOTEBOOKS if n.number == number)
    explorer = entry.explorer_class()(show_answers=answers)
    unchanged = []
    for name, control in explorer.controls.items():
        if not isinstance(control, widgets.FloatSlider):
            continue  # a choice, not a slider (04's "profiles of")
        # towards the farther end of the range first, as a student would drag
        sign = 1 if control.max - control.value >= control.value - control.min else -1
        for step in STEPS:
            target = round(control.value + sign * step * control.step, 10)
            before = pixels(explorer)
            control.value = target
            assert control.value == pytest.approx(target), f"{name} refused {target}"
            if np.array_equal(pixels(explorer), before):
                unchanged.append(f"{name} → {target:g}")
    assert not unchanged, f"these steps left the figure unchanged: {unchanged}"
