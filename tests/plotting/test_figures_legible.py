"""The static pictures of the notebooks and the README are legible at the size they are shown:
at most 9.6 in (960 px) wide at 100 dpi, every text at least 10 pt, and no two texts (tick
labels, axis labels, titles, legends, annotations) overlapping -- as drawn once, the way a
notebook draws them, with the notebooks' own settings."""

from __future__ import annotations

import matplotlib
import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.text import Text

import planar3r
from planar3r import Planar3R, exam, figures, plotting
from planar3r.ui.cells import setup

PHIS = np.radians(np.arange(-180, 180, 5))
SHAPES = {"annulus": (1, 0.5, 0.25), "empty": (1, 0.25, 0.5), "disk": (1, 1, 0.5),
          "disk + annulus": (1, 0.8, 0.5)}


def _plan():
    return planar3r.plan_rest_to_rest(exam.ARM, exam.R_A, exam.R_B, exam.V, exam.A)


def _single(draw, *args, size=(6.4, 7.4), **kwargs):
    fig = plotting.figure(*size)
    draw(exam.ARM, fig.subplots(), *args, **kwargs)
    return plotting.finish(fig)


FIGURES = {
    "primary workspace": lambda: _single(plotting.plot_primary_workspace, size=(5.8, 6.4)),
    "secondary workspace": lambda: _single(plotting.plot_secondary_workspace, wrist_circles=True),
    "primary workspaces": lambda: plotting.plot_primary_workspaces(
        [(1, 0.5, 0.25), (0.25, 0.5, 1), (7 / 12, 7 / 12, 7 / 12), (0.75, 0.5, 0.5)]),
    "sampled workspace": lambda: plotting.plot_sampled_workspace(
        exam.ARM, np.random.default_rng(0).uniform(-np.pi, np.pi, (2000, 3))),
    "wrist circles": lambda: plotting.plot_wrist_circles(exam.ARM, (0.6, 0.75, 1.25, 1.4), PHIS),
    "secondary shapes": lambda: plotting.plot_secondary_shapes(SHAPES),
    "orientation coverage": lambda: plotting.plot_orientation_coverage(SHAPES, PHIS, n=31),
    "workspaces": lambda: plotting.plot_workspaces(exam.ARM),
    "DH frames": lambda: plotting.plot_dh_frames(exam.ARM, np.radians([30, 40, 50])),
    "H along q1": lambda: plotting.plot_H_along_q1(exam.ARM, [(90, 0), (45, -90), (20, 10)]),
    "ellipses": lambda: plotting.plot_ellipses(
        exam.ARM, [(120, 90, 0), (60, 30, 20), (10, 8, 4), (-45, 0, 0)]),
    "singular configurations": lambda: plotting.plot_singular_configurations(exam.ARM),
    "singular, other arm": lambda: plotting.plot_singular_configurations(Planar3R(0.6, 0.9, 0.5)),
    "manipulability": lambda: plotting.plot_manipulability(exam.ARM),
    "optimal configurations": lambda: plotting.plot_configurations(
        exam.ARM, [[0, 1.47, 0.25], [0, -1.47, -0.25]], ["optimum", "its mirror"],
        title="Optimal configurations"),
    "equal-link optima": lambda: plotting.plot_equal_link_optima((0.5, 1.0, 2.0)),
    "maximiser path": lambda: plotting.plot_maximiser_path(1.0, 0.5, np.linspace(0.05, 1.5, 8),
                                                           mark_l3=0.25),
    "profile cases": lambda: plotting.plot_profile_cases([90, 54, 30, 0], np.radians(90),
                                                         np.radians(150)),
    "profiles": lambda: plotting.plot_profiles(_plan().best, exam.V, exam.A),
    "joint positions": lambda: plotting.plot_joint_positions(_plan().best),
    "tip path": lambda: plotting.plot_tip_path(exam.ARM, _plan().best),
    "profiles compared": lambda: plotting.plot_profiles_compared(
        [_plan().best, planar3r.coordinated_motion(_plan().best.q_start, _plan().best.q_goal,
                                                   exam.V, exam.A)],
        ["each joint as fast as it can", "coordinated"], exam.V, exam.A),
    "README ellipses": lambda: plotting.plot_ellipses(exam.ARM, figures.ELLIPSE_POSES),
}


def drawn_texts(fig) -> list[tuple[Text, object]]:
    """Every non-empty text drawn in one draw of ``fig``, with its box in pixels."""
    seen = []
    original = Text.draw

    def recording(self, renderer):
        original(self, renderer)
        if self.get_visible() and self.get_text().strip():
            seen.append((self, self.get_window_extent(renderer)))

    Text.draw = recording
    try:
        FigureCanvasAgg(fig).draw()
    finally:
        Text.draw = original
    return seen


def overlap(a, b, margin: float = 1.0) -> bool:
    return (a.x0 + margin < b.x1 - margin and b.x0 + margin < a.x1 - margin
            and a.y0 + margin < b.y1 - margin and b.y0 + margin < a.y1 - margin)


@pytest.fixture
def notebook_settings():
    with matplotlib.rc_context(), np.printoptions():
        setup()
        yield


@pytest.mark.parametrize("name", sorted(FIGURES))
def test_static_figures_are_at_most_960_px_wide_with_10_pt_text_and_no_overlapping_labels(
        name, notebook_settings):
    fig = FIGURES[name]()
    width, _ = fig.get_size_inches()
    assert width <= plotting.MAX_WIDTH + 1e-9 and fig.dpi == plotting.DPI
    texts = drawn_texts(fig)
    assert texts, "nothing written on the figure"
    small = [(t.get_text(), t.get_fontsize()) for t, _ in texts if t.get_fontsize() < 10]
    assert not small, f"{name}: texts below 10 pt: {small}"
    clashes = [(a.get_text(), b.get_text()) for i, (a, box_a) in enumerate(texts)
               for b, box_b in texts[i + 1:] if overlap(box_a, box_b)]
    assert not clashes, f"{name}: overlapping texts {clashes}"
    inside = fig.bbox.expanded(1.02, 1.02)
    outside = [t.get_text() for t, box in texts if not inside.contains(box.x0, box.y0)
               or not inside.contains(box.x1, box.y1)]
    assert not outside, f"{name}: texts cut off at the edge: {outside}"


@pytest.mark.parametrize("ticks_of", ["level curves", "H along q1", "surface"])
def test_angle_axes_are_ticked_in_multiples_of_90_degrees(ticks_of, notebook_settings):
    if ticks_of == "H along q1":
        axes = [plotting.plot_H_along_q1(exam.ARM, [(90, 0)]).axes[0]]
        ticks = [axes[0].get_xticks()]
    else:
        fig = plotting.plot_manipulability(exam.ARM)
        ax = fig.axes[0] if ticks_of == "surface" else fig.axes[1]
        ticks = [ax.get_xticks(), ax.get_yticks()]
    for values in ticks:
        assert len(values) >= 3
        assert np.all(np.mod(values, 90) == 0), values
