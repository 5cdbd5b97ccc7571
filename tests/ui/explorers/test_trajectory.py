"""The live explorer of notebook 04: bound and goal sliders replan the minimum-time motion.

Truth comes from the exam (its inverse-kinematics solutions in closed form) and from the
bang-coast-bang formulas written out again here, not from the code under test.
"""

from __future__ import annotations

import html
import math
import re

import numpy as np
import pytest

from planar3r import exam
from planar3r.core import formats
from planar3r.ui.explorers.trajectory import TrajectoryExplorer

#: The exam's goal solutions in degrees, from geometry: q_B' = (0, 90, -90) and
#: q_B'' = (2 atan 0.5, -90, -(2 atan 0.5 - 90)).
Q_B1_DEG = np.array([0.0, 90.0, -90.0])
_Q1 = math.degrees(2 * math.atan(0.5))
Q_B2_DEG = np.array([_Q1, -90.0, 90.0 - _Q1])


def closed_form_time(delta_deg: float, V: float, A: float) -> float:
    """Minimum time (s) of one joint: eqs. (2) and (4) of the exam, in degree units."""
    D = abs(delta_deg)
    if D == 0:
        return 0.0
    if D >= V * V / A:
        return D / V + V / A
    return 2 * math.sqrt(D / A)


def closed_form_velocity(delta_deg: float, V: float, A: float, t) -> np.ndarray:
    """The velocity (deg/s) of the fastest profile at times ``t``: rise at A, cap, fall at A."""
    T = closed_form_time(delta_deg, V, A)
    t = np.asarray(t, dtype=float)
    speed = np.minimum.reduce([A * t, np.full_like(t, V), A * (T - t)])
    speed = np.where((t >= 0) & (t <= T), np.clip(speed, 0, None), 0.0)
    return np.sign(delta_deg) * speed


def candidate_times(V, A) -> tuple[float, float]:
    """T' and T'' (s) of the exam's two candidates under the bounds ``V``, ``A`` (degrees)."""
    return tuple(max(closed_form_time(d, v, a) for d, v, a in zip(q, V, A, strict=True))
                 for q in (Q_B1_DEG, Q_B2_DEG))


@pytest.fixture(scope="module")
def explorer():
    return TrajectoryExplorer()


def plain(ex) -> str:
    """The readout as a page shows it: tags removed, entities read."""
    return html.unescape(re.sub(r"<[^>]+>", " ", ex.readout.value))


#: The exam's names of the two candidates (q_B' and q_B'').
LABELS = {1: "A -> B'", 2: "A -> B''"}


def test_starts_with_the_exams_numbers(explorer):
    text = explorer.readout.value
    assert "Minimum time T = min{T', T''} = 1.5 s, by A -> B''." in plain(explorer)
    cells = re.findall(r"<td[^>]*>([^<]*)</td>", text)
    for needle in ("1.75", "1.5", "2 ★", "A -&gt; B''"):
        assert needle in cells
    assert "T' = max{0, 1.5, 1.75} = 1.75 s." in plain(explorer)
    assert "T'' = max{1.1903, 1.5, 0.8645} = 1.5 s." in plain(explorer)
    assert np.allclose(np.degrees(explorer.shown.q_goal), Q_B2_DEG)


@pytest.mark.parametrize("V1", [30.0, 60.0, 90.0, 200.0])
def test_bound_slider_replans_and_readout_shows_closed_form_times(V1):
    ex = TrajectoryExplorer()
    fig, n_lines = ex.fig, [len(ax.lines) for ax in ex.fig.axes]
    ex.set(V1=V1)
    V = (V1, 120.0, 60.0)
    A = exam_A = (150.0, 160.0, 240.0)
    T1, T2 = candidate_times(V, A)
    best, T = (1, T1) if T1 < T2 - 1e-9 else (2, T2)
    assert f"= {formats.time(T)}, by {LABELS[best]}." in plain(ex)
    cells = re.findall(r"<td[^>]*>([^<]*)</td>", ex.readout.value)
    assert formats.time(T1, unit=False) in cells and formats.time(T2, unit=False) in cells
    # The same figure, updated in place: no new axes, no new lines.
    assert ex.fig is fig and [len(ax.lines) for ax in ex.fig.axes] == n_lines
    # The velocity lines are the closed-form trapezoids of the best candidate.
    q_goal = Q_B1_DEG if best == 1 else Q_B2_DEG
    for i in range(3):
        t, v = ex.profile_lines[0, i].get_data()
        expected = closed_form_velocity(q_goal[i], V[i], exam_A[i], t)
        assert np.allclose(v, expected, atol=1e-6 * max(V))
    # The bound lines and the y-limits follow the sliders.
    upper, lower = ex.bound_lines[0, 0]
    assert np.allclose(upper.get_ydata(), V1) and np.allclose(lower.get_ydata(), -V1)
    low, high = ex.axes[0, 0].get_ylim()  # holds the bound, filled to at least 60 %
    assert low == -high and 1.15 * V1 <= high and 1.15 * V1 >= 0.6 * high
    start, end = ex.axes[1, 0].get_xlim()  # holds the slowest candidate, whichever is shown
    slowest = max(T1, T2)
    assert start == 0 and 1.05 * slowest <= end and 1.05 * slowest >= 0.6 * end


def test_blitted_canvas_equals_a_full_redraw():
    ex = TrajectoryExplorer()
    ex.png()  # saving the still picture must not spoil the background of later blits
    for change in (dict(V1=85), dict(V1=80), dict(x_B=1.9), dict(x_B=1.25, V3=100), dict(show=1)):
        ex.set(**change)
        shown = np.asarray(ex.fig.canvas.get_renderer().buffer_rgba()).copy()
        ex.fig.canvas.draw()
        full = np.asarray(ex.fig.canvas.get_renderer().buffer_rgba())
        assert np.array_equal(shown, full), change


def test_bound_changes_never_redraw_the_whole_figure_and_rescale_only_their_axes():
    ex = TrajectoryExplorer()
    canvas = ex.fig.canvas
    draws, original = [], canvas.draw
    canvas.draw = lambda: (draws.append(1), original())
    try:
        ex.set(V1=80)
        ylim = ex.axes[0, 0].get_ylim()
        others = [a.get_ylim() for a in ex.axes.flat[1:]]
        ex.set(V1=75)  # within the snapped limit: nothing but curves moves
        assert ex.axes[0, 0].get_ylim() == ylim
        ex.set(V1=30)  # a new limit for V1's axes only
        assert ex.axes[0, 0].get_ylim() != ylim
        assert [a.get_ylim() for a in ex.axes.flat[1:]] == others
        for show in (1, 2, 0):  # another candidate: the time axis holds every candidate
            ex.set(show=show)
    finally:
        del canvas.draw
    assert draws == []
    shown = np.asarray(canvas.get_renderer().buffer_rgba()).copy()
    canvas.draw()
    assert np.array_equal(shown, np.asarray(canvas.get_renderer().buffer_rgba()))


def test_acceleration_slider_moves_bounds_and_acceleration_lines():
    ex = TrajectoryExplorer()
    ex.set(A3=100.0)
    upper, lower = ex.bound_lines[1, 2]
    assert np.allclose(upper.get_ydata(), 100.0) and np.allclose(lower.get_ydata(), -100.0)
    _, acc = ex.profile_lines[1, 2].get_data()
    assert np.abs(acc).max() == pytest.approx(100.0)
    T3 = closed_form_time(Q_B2_DEG[2], 60.0, 100.0)
    assert (f"case a: accelerate at A, coast at V, decelerate at A; T3 = Δ3/V3 + V3/A3 = "
            f"{formats.time(T3)}") in plain(ex)


def test_goal_arm_and_path_end_at_the_goal(explorer):
    arm = exam.ARM
    x, y = explorer.goal_line.get_data()
    assert np.allclose(np.column_stack([x, y]), arm.joint_positions(np.radians(Q_B2_DEG)))
    px, py = explorer.path_line.get_data()
    assert (px[0], py[0]) == pytest.approx((1.75, 0.0))
    assert (px[-1], py[-1]) == pytest.approx((1.25, 0.5))
    # The other goal solution (q_B') is drawn dashed.
    ox, oy = explorer.other_line.get_data()
    other = arm.joint_positions(np.radians(Q_B1_DEG))
    assert np.allclose(np.column_stack([ox, oy])[:4], other)


def test_slow_joint_1_makes_the_other_elbow_win_with_a_flat_case_d_line():
    ex = TrajectoryExplorer(V_deg_s=(30, 120, 60))
    assert ex.controls["V1"].value == 30
    assert ex.shown.cases == ("d", "b", "a")
    assert "Joint 1: Δ1 = 0, case d: no motion, the joint stays still" in plain(ex)
    for row in range(2):
        _, values = ex.profile_lines[row, 0].get_data()
        assert np.all(values == 0)


def test_choosing_a_candidate_shows_its_profiles():
    ex = TrajectoryExplorer()
    ex.set(show=1)
    assert np.allclose(np.degrees(ex.shown.q_goal), Q_B1_DEG)
    assert "profiles shown   candidate 1, A -> B'" in plain(ex)
    _, v1 = ex.profile_lines[0, 0].get_data()
    assert np.all(v1 == 0)
    ex.set(show=4)  # there are only two candidates: the fastest is shown, and the readout says so
    assert "no candidate 4" in ex.readout.value and ex.shown.T == pytest.approx(1.5)


@pytest.mark.parametrize("goal", [dict(x_B=2.1), dict(x_B=0.0, y_B=0.0), dict(x_B=-2.0, y_B=2.0),
                                  dict(x_B=1.75, y_B=0.0, phi_B=90.0)])
def test_unreachable_goal_is_shown_not_raised(goal):
    ex = TrajectoryExplorer()
    ex.set(**goal)
    assert "unreachable goal" in ex.readout.value
    assert ex.unreachable_text.get_visible() and ex.unreachable_text.get_text() == \
        "unreachable goal"
    assert ex.shown is None
    for line in ex.profile_lines.flat:
        assert len(line.get_xdata()) == 0
    assert ex.goal_marker.get_marker() == "X"
    ex.set(x_B=1.25, y_B=0.5, phi_B=0.0)  # and back: the motion comes back too
    assert ex.unreachable_text.get_text() == "" and ex.shown.T == pytest.approx(1.5)


def test_goal_equal_to_start_has_every_joint_in_case_d():
    ex = TrajectoryExplorer(goal=(1.75, 0.0, 0.0))
    assert ex.shown.cases == ("d", "d", "d") and ex.shown.T == 0.0
    assert "Unique: the goal configuration is the start one, no motion is needed." in plain(ex)
    assert ex.axes[0, 0].get_xlim() == (0.0, 1.0)


def test_variant_lengths_with_unreachable_start():
    ex = TrajectoryExplorer(lengths=(0.5, 0.5, 0.25))
    assert "unreachable start" in ex.readout.value
    assert len(ex.start_line.get_xdata()) == 0


def test_variant_lengths_and_goal_match_their_own_inverse_kinematics():
    ex = TrajectoryExplorer(lengths=(1.0, 0.8, 0.5), start=(2.3, 0.0, 0.0), goal=(1.0, 0.6, 45))
    x, y = ex.goal_line.get_data()
    tip = np.array([x[-1], y[-1]])
    assert tip == pytest.approx([1.0, 0.6])
    phi = np.arctan2(y[-1] - y[-2], x[-1] - x[-2])
    assert math.degrees(phi) == pytest.approx(45.0)


def test_extreme_slider_values_do_not_raise(explorer):
    for name, control in explorer.controls.items():
        if name == "show":
            continue
        for value in (control.min, control.max):
            explorer.set(**{name: value})
            assert explorer.readout.value
    explorer.set(V1=90, V2=120, V3=60, A1=150, A2=160, A3=240, x_B=1.25, y_B=0.5, phi_B=0)
    assert "T = min{T', T''} = 1.5 s" in explorer.readout.value
