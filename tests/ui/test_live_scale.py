"""``PLANAR3R_SCALE`` (``make present SCALE=``) enlarges every explorer's figure and readout by the
same factor, the picture otherwise the same, without the explorers knowing: set, it multiplies
the figures' resolution and the readouts' font; unset, nothing changes."""

from __future__ import annotations

import numpy as np
import pytest

from planar3r.ui.environment import SCALE_VARIABLE
from planar3r.ui.explorers.singularities import SingularityExplorer
from planar3r.ui.explorers.trajectory import TrajectoryExplorer


def layout(explorer) -> list[np.ndarray]:
    """Where each axes sits, as fractions of the figure (after a draw, constrained layout)."""
    return [np.asarray(ax.get_position().bounds) for ax in explorer.fig.axes]


@pytest.mark.parametrize("explorer_class", [SingularityExplorer, TrajectoryExplorer])
def test_scale_enlarges_figure_and_readout_by_its_factor_and_keeps_the_picture(
        explorer_class, monkeypatch):
    monkeypatch.delenv(SCALE_VARIABLE, raising=False)
    plain = explorer_class()
    monkeypatch.setenv(SCALE_VARIABLE, "1.5")
    large = explorer_class()

    width, height = plain.fig.canvas.get_width_height()
    assert large.fig.canvas.get_width_height() == (round(1.5 * width), round(1.5 * height))
    assert large.fig.dpi == pytest.approx(1.5 * plain.fig.dpi)
    assert plain.readout.style.font_size in (None, "")
    assert large.readout.style.font_size == "1.5em"
    for a, b in zip(layout(plain), layout(large), strict=True):
        assert b == pytest.approx(a, abs=0.01), "the layout changed with the scale"
    assert large.readout.value == plain.readout.value


def test_a_scale_out_of_range_is_refused_naming_the_variable(monkeypatch):
    monkeypatch.setenv(SCALE_VARIABLE, "0.1")
    with pytest.raises(ValueError, match=r"PLANAR3R_SCALE \(SCALE\) must be a number from 0.5"):
        SingularityExplorer()
