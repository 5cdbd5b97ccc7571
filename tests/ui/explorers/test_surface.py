"""The live explorer of notebook 03: the surface, level curves and maximum of H, live.

Expected numbers come from elsewhere than the code under test: the exam's answers, eq. (1) written
out again (``support.exam_H``), the joint positions summed link by link, a brute-force search on
a fine grid for the maximum, and -- for the layered drawing -- a full redraw of the same figure.
"""

from __future__ import annotations

import io
import re

import numpy as np
import pytest
from PIL import Image
from support.arms import exam_H

from planar3r.core import formats
from planar3r.exam import answers
from planar3r.plotting import round_up
from planar3r.ui.explorers.surface import SurfaceExplorer

EXAM = (1.0, 0.5, 0.25)


@pytest.fixture(scope="module")
def explorer():
    return SurfaceExplorer()


def pixels(explorer) -> np.ndarray:
    """What the live canvas shows now, as an (h, w, 4) array."""
    return np.asarray(explorer.fig.canvas.get_renderer().buffer_rgba()).copy()


def full_redraw(explorer) -> np.ndarray:
    explorer.fig.canvas.draw()
    return pixels(explorer)


def joint_points(lengths, q) -> np.ndarray:
    """Base, elbow, wrist and tip, link by link, at absolute angles q1, q1 + q2, q1 + q2 + q3."""
    angles = np.cumsum(q)
    points = [np.zeros(2)]
    for length, angle in zip(lengths, angles, strict=True):
        points.append(points[-1] + length * np.array([np.cos(angle), np.sin(angle)]))
    return np.array(points)


def row(readout: str, label: str) -> str:
    """The value the readout's table prints in the row ``label``."""
    match = re.search(rf"<td>{re.escape(label)}</td><td[^>]*><b>([^<]*)</b>", readout)
    assert match, f"no row {label!r} in {readout}"
    return match.group(1)


def brute_force_maximum(lengths):
    """max of eq. (1) on a fine grid: the whole square every 0.5 deg, then +-2 deg around the
    best point every 0.05 deg; returns (H*, (q2*, q3*))."""
    step, window = np.radians(0.05), np.radians(2.0)
    q = np.radians(np.arange(-180, 180, 0.5))
    H = exam_H(*lengths, q[:, None], q[None, :])
    i, j = np.unravel_index(np.argmax(H), H.shape)
    a = q[i] + np.arange(-window, window, step)
    b = q[j] + np.arange(-window, window, step)
    H = exam_H(*lengths, a[:, None], b[None, :])
    i, j = np.unravel_index(np.argmax(H), H.shape)
    return float(H[i, j]), (a[i], b[j])


def test_starts_with_the_exam_answer_in_the_readout():
    explorer = SurfaceExplorer()
    text = explorer.readout.value
    assert row(text, "H* (refined)") == "0.7955 m²"    # H*, as the sheet prints it
    assert "(84.24°, 14.17°)" in text and "(-84.24°, -14.17°)" in text
    assert "0.7955 m² at (84.71°, 13.66°)" in text     # the exam's grid answer, in degrees
    assert explorer.best.value == pytest.approx(brute_force_maximum(EXAM)[0], abs=1e-6)
    H = exam_H(*EXAM, np.radians(60.0), np.radians(45.0))
    assert formats.manipulability(H) in text           # at the initial (60°, 45°)


def test_pose_sliders_move_the_arm_and_the_markers_and_print_H(explorer):
    explorer.set(l1=1.0, l2=0.5, l3=0.25, q2=30.0, q3=-40.0)
    q = np.radians([0.0, 30.0, -40.0])
    expected = joint_points(EXAM, q)
    assert np.allclose(np.column_stack(explorer.arm_line.get_data()), expected)
    assert explorer.map_marker.get_data() == ([30.0], [-40.0])
    H = exam_H(*EXAM, q[1], q[2])
    xs, ys, zs = explorer.surface_marker.get_data_3d()
    assert (xs[0], ys[0]) == (30.0, -40.0) and zs[0] == pytest.approx(H, abs=1e-12)
    assert formats.manipulability(H) in explorer.readout.value
    assert formats.percentage(H / explorer.best.value) in explorer.readout.value
    assert f"H = {formats.manipulability(H)}" in explorer.h_text.get_text()


@pytest.mark.parametrize("lengths", [(1.0, 1.0, 1.0), (0.5, 1.0, 0.25), (0.05, 2.0, 0.05),
                                     (2.0, 0.05, 0.05), (1.0, 0.5, 0.6)])
def test_length_sliders_recompute_the_maximum_surface_and_level_curves(explorer, lengths):
    explorer.set(l1=lengths[0], l2=lengths[1], l3=lengths[2], q2=10.0, q3=20.0)
    h_star, (a, b) = brute_force_maximum(lengths)
    best = explorer.best
    assert best.value == pytest.approx(h_star, rel=1e-6)  # refined: at least the fine grid's
    assert best.value >= h_star - 1e-12
    maximiser = best.configurations[0] if best.configurations[0] @ [a, b] > 0 \
        else best.configurations[1]
    assert np.allclose(maximiser, [a, b], atol=np.radians(0.1))
    assert row(explorer.readout.value, "H* (refined)") == formats.manipulability(best.value)
    # The maxima on both panels sit at the two maximisers, at height H* on the surface.
    for k, (q2, q3) in enumerate(np.degrees(best.configurations)):
        assert explorer.map_optima[k].get_data() == ([q2], [q3])
        assert explorer.surface_optima[k].get_data_3d()[2][0] == best.value
    # The surface: every vertex on eq. (1), coloured by H / H*.
    verts = explorer.surface.nodes().reshape(-1, 3)  # the 3D nodes the surface is drawn from
    assert len(verts) == 41 * 41
    assert np.allclose(verts[:, 2], exam_H(*lengths, np.radians(verts[:, 0]),
                                           np.radians(verts[:, 1])), atol=1e-12)
    assert explorer.ax_surface.get_zlim()[1] >= best.value
    # The level curves: 30 levels strictly between 0 and 1 (H / H*), a path per level (its
    # curves apart, a row of NaN between two), every point on its level.
    levels = np.unique(explorer.curves.get_array())
    assert len(levels) == 30 and levels.min() > 0 and levels.max() < 1
    assert len(explorer.curves.get_paths()) == 30
    for path, level in zip(explorer.curves.get_paths()[::7], explorer.curves.get_array()[::7],
                           strict=False):
        v = np.radians(path.vertices)
        v = v[~np.isnan(v).any(axis=1)]
        assert np.allclose(exam_H(*lengths, v[:, 0], v[:, 1]) / best.value, level, atol=2e-3)
    # The optimal arm, dashed, at q1 = 0 and the first maximiser.
    expected = joint_points(lengths, [0.0, *best.configurations[0]])
    assert np.allclose(np.column_stack(explorer.optimal_arm.get_data()), expected)



def test_the_surface_hidden_while_the_lengths_change_is_that_of_the_new_lengths_once_revealed():
    # Hidden, question 1's surface and level curves are not recomputed at a length step (they
    # are not drawn); revealed, they must be those of the lengths the sliders show, as drawn.
    explorer = SurfaceExplorer(show_answers=False)
    lengths = (0.6, 1.2, 0.45)
    explorer.set(l1=lengths[0], l2=lengths[1], l3=lengths[2], q2=10.0, q3=20.0)
    explorer.reveal_buttons[0].value = True
    h_star, _ = brute_force_maximum(lengths)
    verts = explorer.surface.nodes().reshape(-1, 3)
    assert np.allclose(verts[:, 2], exam_H(*lengths, np.radians(verts[:, 0]),
                                           np.radians(verts[:, 1])), atol=1e-12)
    for path, level in zip(explorer.curves.get_paths()[::5], explorer.curves.get_array()[::5],
                           strict=False):
        v = np.radians(path.vertices)
        v = v[~np.isnan(v).any(axis=1)]  # (between two curves of a level)
        assert np.allclose(exam_H(*lengths, v[:, 0], v[:, 1]) / h_star, level, atol=2e-3)
    # and what the canvas shows is what a full draw of the same state shows
    shown = pixels(explorer)
    assert np.array_equal(shown, full_redraw(explorer))


def test_equal_links_keep_the_maximiser_and_scale_H_star_as_the_square():
    explorer = SurfaceExplorer(lengths=(0.5, 0.5, 0.5))
    small = explorer.best
    explorer.set(l1=1.5, l2=1.5, l3=1.5)
    large = explorer.best
    assert np.allclose(small.configurations, large.configurations, atol=1e-7)
    assert large.value == pytest.approx(9 * small.value, rel=1e-10)
    assert "equal links" in explorer.readout.value.lower()
    assert f"{formats.manipulability(large.value / 1.5**2, unit=False)} ℓ²" in \
        explorer.readout.value


@pytest.mark.parametrize(("q2", "q3"), [(0, 0), (0, 180), (180, 0), (180, 180), (-180, 0),
                                        (0, -180), (-180, -180), (180, -180)])
def test_singular_poses_are_reported_not_raised(explorer, q2, q3):
    explorer.set(l1=1.0, l2=0.5, l3=0.25, q2=float(q2), q3=float(q3))
    text = explorer.readout.value
    assert "singular" in text
    # The kind from the signs of c2 and c3, independently of the explorer's matching.
    kind = {(1, 1): "stretched", (1, -1): "link 3 folded back onto link 2",
            (-1, 1): "links 2 and 3 folded back onto link 1",
            (-1, -1): "link 2 folded back onto link 1, link 3 forward again"}[
        (1 if q2 == 0 else -1, 1 if q3 == 0 else -1)]
    assert kind in text
    assert answers.nearest_singular(np.radians(q2), np.radians(q3)).kind.startswith(kind)
    assert row(text, "H = √det(J Jᵀ)") == "0 m²"  # its round-off, of H*, printed 0


def test_extreme_lengths_do_not_raise():
    explorer = SurfaceExplorer(q_deg=(0.0, 0.0))
    for lengths in [(0.05, 0.05, 0.05), (2.0, 2.0, 2.0), (0.05, 2.0, 2.0), (2.0, 0.05, 2.0)]:
        explorer.set(l1=lengths[0], l2=lengths[1], l3=lengths[2])
        assert "singular" in explorer.readout.value
        assert np.isfinite(explorer.best.value) and explorer.best.value > 0


def test_the_figure_is_updated_in_place(explorer):
    fig, axes = explorer.fig, list(explorer.fig.axes)
    surface, curves = explorer.surface, explorer.curves
    n_children = [len(ax.get_children()) for ax in axes]
    for name, value in [("l1", 1.35), ("q2", -70.0), ("l3", 0.9), ("q3", 120.0), ("l2", 0.1)]:
        explorer.controls[name].value = value
    assert explorer.fig is fig and list(fig.axes) == axes
    assert explorer.surface is surface and explorer.curves is curves
    assert surface in explorer.ax_surface.collections and curves in explorer.ax_map.collections
    assert [len(ax.get_children()) for ax in axes] == n_children


def test_keyword_arguments_set_the_initial_sliders():
    explorer = SurfaceExplorer(q_deg=(45, 65), lengths=(1, 0.8, 0.5))
    assert [c.value for c in explorer.controls.values()] == [45, 65, 1, 0.8, 0.5]
    assert "(1, 0.8, 0.5) m" in explorer.readout.value


def test_layered_drawing_shows_what_a_full_redraw_shows():
    """Pose changes (layer 3 over a cached layer 2), length changes (layer 2 over the cached
    decorations) and length changes that move a limit (a panel's decorations redrawn): the canvas
    must be, pixel for pixel, what a full redraw of the figure gives -- also after png(), which
    draws into the same renderer (a notebook calls it when it displays the explorer)."""
    explorer = SurfaceExplorer()
    explorer.png()
    steps = [("q2", 10.0), ("q3", -100.0), ("l1", 1.05), ("l3", 0.3), ("q2", 100.0)]
    steps += [("l3", float(v)) for v in np.round(np.arange(0.35, 1.01, 0.05), 2)]
    steps += [("l1", float(v)) for v in np.round(np.arange(1.0, 0.09, -0.1), 2)]
    limits = set()
    for k, (name, value) in enumerate(steps):
        explorer.controls[name].value = value
        limits.add(explorer._limits)
        if k % 6 == 5:
            explorer.png()
            assert np.array_equal(pixels(explorer), full_redraw(explorer)), (k, name, value)
    assert len(limits) > 4  # the drag did move the limits (panel redraws were exercised)
    assert np.array_equal(pixels(explorer), full_redraw(explorer))


def test_png_shows_the_live_canvas(explorer):
    explorer.set(l1=1.2, q2=-30.0)
    picture = np.asarray(Image.open(io.BytesIO(explorer.png())).convert("RGBA"))
    assert np.array_equal(picture, pixels(explorer))


def test_small_length_steps_do_not_redraw_the_whole_figure():
    explorer = SurfaceExplorer()
    canvas = explorer.fig.canvas
    draws = []
    original = canvas.draw
    canvas.draw = lambda: (draws.append(1), original())
    try:
        for name, value in [("l1", 1.05), ("l2", 0.45), ("l3", 0.3), ("q2", 0.0)]:
            explorer.controls[name].value = value
    finally:
        del canvas.draw
    assert draws == []


@pytest.mark.parametrize("x", [1e-4, 0.0041, 0.3, 0.835, 1.0, 1.925, 2.01, 7.9, 123.0])
def test_round_up_gives_a_round_limit_at_most_a_third_above(x):
    limit = round_up(x)
    assert x <= limit <= x * 4 / 3 + 1e-12
    mantissa = limit / 10 ** np.floor(np.log10(limit) + 1e-12)
    assert any(np.isclose(mantissa, v) for v in (1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10))
