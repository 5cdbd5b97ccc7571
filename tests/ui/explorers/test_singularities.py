"""The live explorer of notebook 02: sliders move the arm and its velocity ellipse, the readout
prints H and the semi-axes, and singular poses are reported, never raised.

Expected numbers come from the exam's formulas written out again in ``tests/support/arms.py`` and
from numpy's SVD of that Jacobian, not from the code under test.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from support.arms import exam_fk, exam_H, exam_jacobian

from planar3r.core import formats
from planar3r.ui.environment import SCALE_VARIABLE
from planar3r.ui.explorers.singularities import ELLIPSE_SCALE, SingularityExplorer


@pytest.fixture(scope="module")
def explorer():
    return SingularityExplorer()


def readout_number(explorer, key: str) -> str:
    """The bold value printed in the readout row whose label starts with ``key``."""
    match = re.search(rf"<td>{re.escape(key)}[^<]*</td><td[^>]*><b>([^<]*)</b>",
                      explorer.readout.value)
    assert match, f"no row {key!r} in {explorer.readout.value}"
    return match.group(1)


def joint_points(l1, l2, l3, q):
    """Base, elbow, wrist and tip from the exam's direct kinematics of growing sub-arms."""
    q1, q2, q3 = q
    return np.array([[0.0, 0.0], exam_fk(l1, 0, 0, [q1, 0, 0])[:2],
                     exam_fk(l1, l2, 0, [q1, q2, 0])[:2], exam_fk(l1, l2, l3, q)[:2]])


@pytest.mark.parametrize("q_deg", [(30, 90, 0), (-120, 45, -135), (170, -60, 20)])
def test_pose_sliders_move_arm_ellipse_and_marker_and_print_H(explorer, q_deg):
    lengths = (1.0, 0.5, 0.25)
    explorer.set(q1=q_deg[0], q2=q_deg[1], q3=q_deg[2], l1=1.0, l2=0.5, l3=0.25)
    q = np.radians(q_deg)

    points = np.column_stack(explorer.arm_line.get_data())
    np.testing.assert_allclose(points, joint_points(*lengths, q), atol=1e-12)

    H = exam_H(*lengths, q[1], q[2])
    assert readout_number(explorer, "H =") == formats.manipulability(H)  # 4 decimals

    sigma = np.linalg.svd(exam_jacobian(*lengths, q), compute_uv=False)
    assert readout_number(explorer, "semi-axes") == formats.listed(sigma, formats.speed)
    outline = np.column_stack(explorer.ellipse.get_data())
    radii = np.hypot(*(outline - points[-1]).T) / ELLIPSE_SCALE
    np.testing.assert_allclose([radii.max(), radii.min()], sigma, rtol=1e-9, atol=1e-12)

    assert explorer.marker.get_data() == ([q_deg[1]], [q_deg[2]])
    assert "regular" in explorer.readout.value


def test_moving_q1_leaves_H_and_semi_axes_unchanged(explorer):
    explorer.set(q1=0, q2=75, q3=-40, l1=1.0, l2=0.5, l3=0.25)
    before = (readout_number(explorer, "H ="), readout_number(explorer, "semi-axes"))
    for q1 in (-150, -45, 60, 180):
        explorer.set(q1=q1)
        assert (readout_number(explorer, "H ="), readout_number(explorer, "semi-axes")) == before
    assert "independent of q1" in explorer.readout.value


@pytest.mark.parametrize(("q2", "q3", "kind"), [
    (0, 0, "stretched"), (0, 180, "link 3 folded back"), (180, 0, "links 2 and 3 folded back"),
    (-180, 180, "link 2 folded back onto link 1"), (180, -180, "link 2 folded back onto link 1"),
])
def test_singular_pose_is_reported_with_its_kind_and_a_collapsed_ellipse(explorer, q2, q3, kind):
    explorer.set(q1=30, q2=q2, q3=q3, l1=1.0, l2=0.5, l3=0.25)
    text = explorer.readout.value
    assert "singular" in text and kind in text
    assert readout_number(explorer, "H =") == "0 m²"  # its round-off, of H*, printed 0
    # The ellipse is a segment across the line through the base and the tip: every point of it
    # lies on the line through the tip perpendicular to the tip's direction.
    points = np.column_stack(explorer.arm_line.get_data())
    tip = points[-1]
    outline = np.column_stack(explorer.ellipse.get_data())
    radial = (outline - tip) @ (tip / np.linalg.norm(tip))
    assert np.abs(radial).max() < 1e-9
    line_end = np.column_stack(explorer.radial_line.get_data())[-1]
    cross = line_end[0] * points[1:, 1] - line_end[1] * points[1:, 0]
    assert np.abs(cross).max() < 1e-12  # every joint lies on the dashed line


def test_changes_are_blitted_and_a_new_view_of_the_arm_redraws_only_its_axes(explorer):
    fig = explorer.fig
    explorer.set(q1=10, q2=20, q3=30, l1=1.0, l2=0.5, l3=0.25)
    full_draws = []
    connection = fig.canvas.mpl_connect("draw_event", full_draws.append)
    try:
        explorer.set(q2=25)
        explorer.set(l2=0.4)  # reach 1.65 m: still fits the 2 m view
        assert full_draws == []  # both blitted over a cached background
        explorer.set(l2=0.8)  # reach 2.05 m: a wider view, its axes alone drawn again
        assert full_draws == []
    finally:
        fig.canvas.mpl_disconnect(connection)
    assert explorer.fig is fig and explorer.fig.canvas.figure is fig
    assert explorer.ax_arm.get_xlim() == (-2.5, 2.5)
    shown = np.asarray(fig.canvas.get_renderer().buffer_rgba()).copy()
    fig.canvas.draw()  # the patched picture is what a full redraw gives
    assert np.array_equal(shown, np.asarray(fig.canvas.get_renderer().buffer_rgba()))


def test_blitted_canvas_equals_a_full_redraw_also_after_png():
    """png() (called when a notebook displays the explorer) draws every artist into the canvas's
    renderer: that picture must not become the background that later changes are blitted over."""
    explorer = SingularityExplorer()
    canvas = explorer.fig.canvas
    for change in (dict(q1=100), dict(l1=1.05), dict(q2=-40, l3=0.3), dict(l2=0.9)):
        explorer.png()
        explorer.set(**change)
        shown = np.asarray(canvas.get_renderer().buffer_rgba()).copy()
        canvas.draw()
        assert np.array_equal(shown, np.asarray(canvas.get_renderer().buffer_rgba())), change


def brute_force_H_max(lengths, n: int = 721) -> float:
    """The largest H of eq. (1) on an n x n grid over [-pi, pi]^2."""
    axis = np.linspace(-np.pi, np.pi, n)
    return float(exam_H(*lengths, axis[:, None], axis[None, :]).max())


def test_length_sliders_update_view_map_and_readout(explorer):
    lengths = (0.6, 1.2, 0.9)
    explorer.set(q1=45, q2=60, q3=-30, l1=lengths[0], l2=lengths[1], l3=lengths[2])
    reach = sum(lengths)
    low, high = explorer.ax_arm.get_xlim()
    assert low == -high and 1.1 * reach <= high <= 1.5 * reach  # the arm fits, not too small
    q = np.radians([45, 60, -30])
    H = exam_H(*lengths, q[1], q[2])
    assert readout_number(explorer, "H =") == formats.manipulability(H)
    np.testing.assert_allclose(np.column_stack(explorer.arm_line.get_data()),
                               joint_points(*lengths, q), atol=1e-12)
    H_star = float(readout_number(explorer, "H* =").split()[0])
    assert H_star == pytest.approx(brute_force_H_max(lengths), abs=1e-3)
    assert readout_number(explorer, "H / H*") == formats.percentage(H / H_star)
    image = np.asarray(explorer.image.get_array())
    axis = np.radians(np.arange(-180, 181, 2.0))
    expected = exam_H(*lengths, axis[None, :], axis[:, None])  # rows q3, columns q2
    np.testing.assert_allclose(image * H_star, expected, atol=1e-3)  # H* printed to 4 decimals
    assert 0.99 < image.max() <= 1.0 + 1e-12


@pytest.mark.parametrize("scale", ["1", "1.5"])
def test_the_map_is_the_picture_matplotlib_draws_colouring_each_cell_first(monkeypatch, scale):
    """The map takes each cell to pixels, then colours them (a cheaper way); matplotlib's other
    way, each cell coloured, then taken to pixels (what it picks for this map by itself), is
    the truth: the same pixels, at a notebook's scale and make present's, for the exam's arm,
    another, and a map of NaN (H below floats), drawn in the colour for no value."""
    monkeypatch.setenv(SCALE_VARIABLE, scale)
    explorer = SingularityExplorer(show_answers=True)
    assert explorer.image.get_interpolation_stage() == "data"  # the explorer's way
    renderer = explorer.fig.canvas.get_renderer()

    def pictures():
        out = []
        for stage in ("rgba", "data"):  # matplotlib's choice here, then the explorer's
            explorer.image.set_interpolation_stage(stage)
            explorer.fig.canvas.draw()
            out.append(np.asarray(explorer.image.make_image(renderer, unsampled=False)[0]))
        return out

    for lengths in [(1.0, 0.5, 0.25), (0.35, 1.7, 0.8)]:
        explorer.set(l1=lengths[0], l2=lengths[1], l3=lengths[2])
        by_colour, by_cell = pictures()
        assert by_cell.shape[0] > 181 and by_cell.shape[1] > 181  # more pixels than cells
        np.testing.assert_array_equal(by_cell, by_colour)
        colours = np.unique(by_cell.reshape(-1, 4), axis=0)
        assert 8 <= len(colours) <= 10  # the ten bands of H / H* (not every one is in view)
    explorer.image.set_data(np.full(np.shape(explorer.image.get_array()), np.nan))
    by_colour, by_cell = pictures()
    np.testing.assert_array_equal(by_cell, by_colour)
    assert (by_cell[..., 3] == 0).all()  # no value: transparent


@pytest.mark.parametrize("values", [
    {"l1": 0.05, "l2": 0.05, "l3": 0.05},                # the smallest lengths the sliders allow
    {"l1": 2.0, "l2": 0.05, "l3": 2.0},
    {"l1": 1.0, "l2": 0.5, "l3": 0.5, "q2": 180, "q3": 0},  # folded with the tip on the base
    {"q1": -180, "q2": -180, "q3": -180},
])
def test_extreme_slider_values_do_not_raise(explorer, values):
    explorer.set(**({"l1": 1.0, "l2": 0.5, "l3": 0.25, "q1": 0, "q2": 30, "q3": 30} | values))
    assert "H =" in explorer.readout.value
    assert np.isfinite(np.column_stack(explorer.radial_line.get_data())).all()


def test_initial_pose_and_lengths_come_from_keywords():
    explorer = SingularityExplorer(q_deg=(10, 0, 180), lengths=(1, 0.8, 0.5))
    assert [explorer.controls[k].value for k in ("q1", "q2", "q3", "l1", "l2", "l3")] == [
        10, 0, 180, 1, 0.8, 0.5]
    assert "singular" in explorer.readout.value
    assert "link 3 folded back" in explorer.readout.value
