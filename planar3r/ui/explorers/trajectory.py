"""Notebook 04's interactive section: bound and goal sliders replan the minimum-time motion.

Sliders set the joint bounds ``V1..V3`` (deg/s) and ``A1..A3`` (deg/s^2) and the goal pose
``(x_B, y_B, phi_B)`` (m, m, deg); on every change :func:`planar3r.plan_rest_to_rest` plans every
inverse-kinematics candidate again, and :func:`planar3r.exam.answers.choose` names them, picks the
fastest and finds ties. The figure shows the arm at the start and at the goal, the end-effector's
path and where a goal with orientation ``phi_B`` can be reached (left), and the velocity and
acceleration of each joint of the fastest candidate (or of a chosen one) with their bounds
(right). Each question's view formats the answer objects: question 1 the candidates with their
times, the fastest, ties and a free ``q1``, and a goal (or start) out of reach -- none of them
raises; question 2 each joint's profile, its case decided by ``Delta`` against ``V^2/A``;
question 3 whether the motion is unique, and why. Questions 2 and 3 build on question 1 (the
profiles, and the uniqueness, are those of its fastest motion): revealing either shows it too.

Scales: each profile's axis holds its bound (1.15 times it, a round value kept while the bound
fills 60 % of it, :func:`planar3r.plotting.snap_limit`), and the time axis the slowest
candidate's time, whichever candidate is shown (with question 1's answers hidden, the time of
the slowest joint turning half a turn, which answers nothing). When a scale must change, only the
axes that changed are drawn again (:meth:`planar3r.ui.layers.LayeredCanvas.redraw_axes`), never
the whole figure.

>>> from planar3r.ui.explorers.trajectory import TrajectoryExplorer
>>> ex = TrajectoryExplorer(show_answers=True)
>>> "T = min{T', T''} = 1.5 s" in ex.readout.value
True
>>> ex.set(x_B=2.1)
>>> "out of reach" in ex.readout.value
True
"""

from __future__ import annotations

from typing import cast

import ipywidgets as widgets
import numpy as np
from matplotlib.layout_engine import ConstrainedLayoutEngine
from matplotlib.path import Path
from matplotlib.ticker import MaxNLocator

from ... import exam, plotting
from ...core.angles import radians_of_degrees
from ...core.arm import Planar3R
from ...core.formats import acceleration, angle, length, time, vector, velocity
from ...core.planning import RestToRestPlan, plan_rest_to_rest
from ...core.trajectory import Motion, coordinated_motion, min_time_profile
from ...exam import answers
from .. import a11y
from ..canvas import check_figure_size
from ..live import LIVE_DPI, Explorer, narrow_page
from ..sliders import angle_slider, bound_slider, refuse_renamed, triple, whole_keyword
from ..views import Question, Solution, Table

_RED = "#c0392b"

#: The most sample times per profile: far more than a figure's pixels across.
MAX_SAMPLES = 100_000


def _coordinate_slider(name: str, value: float, reach: float) -> widgets.FloatSlider:
    """A slider for a goal coordinate in m, wide enough to leave the workspace."""
    high = max(np.ceil(1.15 * reach * 10) / 10, abs(value))
    slider = widgets.FloatSlider(value=value, min=-high, max=high, step=0.01,
                                 description=f"{name} [m]", readout_format=".2f",
                                 continuous_update=True,
                                 style={"description_width": "initial"})
    return a11y.name_control(slider, f"goal {name[0]} coordinate {name}", "m")


class TrajectoryExplorer(Explorer):
    """Live minimum-time rest-to-rest planning: bounds and goal on sliders.

    Parameters
    ----------
    V_deg_s, A_deg_s2 : sequence of 3 float, optional
        Initial velocity (deg/s) and acceleration (deg/s^2) bounds, positive; the exam's by
        default (in deg/s and deg/s^2, the sliders' units, unlike the rad/s of
        :func:`planar3r.min_time_motion`: the unit is in the name).
    goal : (float, float, float), optional
        Initial goal pose ``(x_B, y_B, phi_B)`` in m, m, deg; the exam's ``(1.25, 0.5, 0)``.
    start : (float, float, float), optional
        Start pose ``(x_A, y_A, phi_A)`` in m, m, deg (fixed); the exam's ``(1.75, 0, 0)``.
    lengths : (float, float, float), optional
        Link lengths in m; the exam's ``(1, 0.5, 0.25)``.
    show : int, optional
        Whose profiles are drawn: 0 the fastest candidate (default), ``k`` candidate ``k``.
    samples : int, optional
        Sample times per profile, from 2 to :data:`MAX_SAMPLES`.
    show_answers : bool, optional
        Whether the answers are shown at first (default: not in app mode). The first
        releases' ``answers=`` (and ``q=``, ``V=``, ``A=``) work until planar3r 0.2.0, with a
        DeprecationWarning naming the new keyword (:func:`planar3r.ui.sliders.accepts_renamed`).
    width, height, dpi
        Size of the live figure (in, in, dots per inch): positive, and at most
        :data:`planar3r.ui.canvas.MAX_PIXELS` pixels.

    Examples
    --------
    >>> ex = TrajectoryExplorer(V_deg_s=(30, 120, 60))  # a slow joint 1: the other elbow wins
    >>> ex.shown.cases, round(ex.shown.T, 4)
    (('d', 'b', 'a'), 1.75)
    """

    #: Every control only moves animated artists (one layer); a scale that must change redraws
    #: its axes only.
    layers = dict.fromkeys(["V1", "V2", "V3", "A1", "A2", "A3",
                            "x_B", "y_B", "phi_B", "show"], 1)

    figure_name = ("Figure: the task in the plane (left) and each joint's velocity and "
                   "acceleration over time (right), described in words below it")

    def __init__(self, V_deg_s=exam.V_DEG_S, A_deg_s2=exam.A_DEG_S2, goal=exam.GOAL,
                 start=exam.START, lengths=exam.LENGTHS, show: int = 0, samples: int = 241,
                 show_answers: bool | None = None, width: float = 10.0,
                 height: float | None = None, dpi: float = LIVE_DPI, **renamed) -> None:
        refuse_renamed(type(self).__name__, renamed)
        V_deg_s = triple("V_deg_s", V_deg_s, "deg/s")
        A_deg_s2 = triple("A_deg_s2", A_deg_s2, "deg/s^2")
        goal, start = triple("goal", goal, "(m, m, deg)"), triple("start", start, "(m, m, deg)")
        self.arm = Planar3R(*triple("lengths", lengths, "m"))
        if show not in range(5):
            raise ValueError(f"show must be 0 (the fastest) or a candidate 1 to 4, got {show!r}")
        self.r_start = np.array([start[0], start[1], radians_of_degrees(start[2])], dtype=float)
        self.samples = whole_keyword("samples", samples, 2, MAX_SAMPLES,
                                     "sample times per profile")
        reach = sum(self.arm.lengths)
        controls: dict[str, widgets.ValueWidget] = {}
        for i, v in enumerate(V_deg_s):
            controls[f"V{i + 1}"] = bound_slider(f"V{i + 1}", v, "deg/s")
        for i, a in enumerate(A_deg_s2):
            controls[f"A{i + 1}"] = bound_slider(f"A{i + 1}", a, "deg/s²")
        controls["x_B"] = _coordinate_slider("x_B", goal[0], reach)
        controls["y_B"] = _coordinate_slider("y_B", goal[1], reach)
        controls["phi_B"] = angle_slider("φ_B", goal[2], label="goal orientation φ_B")
        controls["show"] = widgets.Dropdown(
            options=[("fastest", 0)] + [(f"candidate {k}", k) for k in range(1, 5)],
            value=show, description="profiles of", style={"description_width": "initial"},
            tooltip="whose velocity and acceleration profiles are drawn",
            layout=widgets.Layout(width="14em"))
        self.plan: RestToRestPlan | None = None
        self.choice: answers.Choice | None = None
        self.shown: Motion | None = None
        self._tops: list[float | None] = [None] * 6  # the profiles' y-limits, by axes
        self._span: float | None = None  # the time axis' limit, s
        if height is None:  # on a narrow page (a large SCALE) the task goes above: taller
            width, _, dpi = check_figure_size(width, 4.4, dpi)
            height = 7.2 if narrow_page(width, dpi) else 4.4
        super().__init__(controls, width=width, height=height, dpi=dpi,
                         show_answers=show_answers)

    # -- figure ------------------------------------------------------------------------------
    def build(self) -> None:
        fig, arm = self.fig, self.arm
        cast(ConstrainedLayoutEngine, fig.get_layout_engine()).set(w_pad=0.06, h_pad=0.04)
        if self.narrow:  # the task and its legend side by side above, the profiles below
            grid = fig.add_gridspec(2, 1, height_ratios=[1.0, 1.45])
            top = grid[0, 0].subgridspec(1, 2, width_ratios=[1.0, 1.0])
            task, keyed, profiles = top[0], top[1], grid[1, 0]
        else:
            grid = fig.add_gridspec(1, 2, width_ratios=[1.35, 2.6])
            left = grid[0, 0].subgridspec(2, 1, height_ratios=[3.6, 1.0])
            task, keyed, profiles = left[0], left[1], grid[0, 1]
        ax = self.ax_arm = fig.add_subplot(task)
        key = fig.add_subplot(keyed)  # holds the arm panel's legend, below it (or beside it)
        key.set_axis_off()
        reach = sum(arm.lengths)
        ax.plot(*plotting.circle_xy(reach), color="0.5", linestyle=":", linewidth=0.8)
        self.reachable_patch = plotting.draw_region(
            ax, arm.auxiliary_workspace(), facecolor="0.88", edgecolor="0.6",
            label="reachable with $\\phi_B$")
        self._aux_path = plotting.region_path(arm.auxiliary_workspace())
        q0 = np.zeros(3)
        self.start_line = plotting.draw_arm(ax, arm, q0, color="0.55", linewidth=2,
                                            markersize=4, label="start")
        self.goal_line = plotting.draw_arm(ax, arm, q0, linewidth=2.5, markersize=4,
                                           label="goal (profiles shown)")
        (self.other_line,) = ax.plot([], [], color="#0072B2", linestyle="--", linewidth=1,
                                     alpha=0.6, label="other goal solution")
        (self.path_line,) = ax.plot([], [], color="#E69F00", linewidth=1.8,
                                    label="end-effector path")
        (self.goal_heading,) = ax.plot([], [], color="#009E73", linewidth=2)
        (self.goal_marker,) = ax.plot([], [], "o", color="#009E73", markersize=7,
                                      label="goal $p_B$, $\\phi_B$")
        # Not snapped to whole pixels: a 0.01 m step of x_B or y_B moves the goal by 0.6 px,
        # which a snapped marker (and a level heading) would not show every other step.
        self.goal_marker.set_snap(False)
        self.goal_heading.set_snap(False)
        self.unreachable_text = ax.text(0.5, 0.96, "", transform=ax.transAxes,
                                        ha="center", va="top", color=_RED, fontweight="bold")
        self.time_text = ax.text(0.5, 0.96, "", transform=ax.transAxes, ha="center", va="top")
        plotting.square_axes(ax, reach, "Task in the plane")
        ax.set_axisbelow(True)  # grid under the shaded region, as in the blitted background
        view = max(1.1 * reach, self.controls["x_B"].max, self.controls["y_B"].max) + 0.1
        ax.set_xlim(-view, view)
        ax.set_ylim(-view, view)
        # The key lists what is drawn: the task, and question 1's answers once shown.
        self.legend = self.key(
            lambda shown: key.legend(handles=shown, loc="center", ncols=1 if self.narrow else 2,
                                     fontsize="small", handlelength=1.5, columnspacing=0.8,
                                     frameon=False),
            [self.reachable_patch, self.start_line, self.goal_line, self.other_line,
             self.path_line, self.goal_marker])
        ax.xaxis.set_major_locator(MaxNLocator(nbins=4, symmetric=True))
        ax.yaxis.set_major_locator(MaxNLocator(nbins=4, symmetric=True))
        self.axes = plotting.profile_grid(fig, profiles)
        for axis in self.axes.flat:
            # Few ticks: tick labels are most of the cost of a redraw.
            axis.xaxis.set_major_locator(MaxNLocator(nbins=3))
            axis.yaxis.set_major_locator(MaxNLocator(nbins=4, symmetric=True))
            axis.tick_params(labelsize="small")
            axis.yaxis.label.set_size("small")
            axis.xaxis.label.set_size("small")
        self.t = np.linspace(0, 1, self.samples)
        self.profile_lines = plotting.draw_profiles(self.axes, None, self.t, linewidth=1.5)
        self.bound_lines = plotting.draw_bounds(self.axes, exam.V, exam.A)
        self.end_lines = [axis.axvline(0.0, color="0.4", linestyle=":", linewidth=0.8)
                          for axis in self.axes.flat]
        self.titles = [self.axes[0, i].set_title("", fontsize="small") for i in range(3)]
        suptitle = fig.suptitle("", fontsize="medium")
        self.title(suptitle, "Velocity (top) and acceleration (bottom) of each joint:"
                   + ("\n" if self.narrow else " ") + "bounds dashed", {0: lambda: ", T dotted"})
        # Two lines either way: the layout (frozen at the first draw) is the same.
        for i, title in enumerate(self.titles):
            self.title(title, f"joint {i + 1}", {1: lambda i=i: self._joint_title(i)}, "\n ")
        # The time axis: the slowest candidate once question 1 is answered, before a time that
        # answers nothing (the slowest joint turning half a turn).
        self.time_span = self.drawn_as(0, self._slowest_candidate, self._half_turn)
        # Everything a slider moves is animated (one layer, see `layers`): drawn over a cached
        # background that holds the axes, their ticks and the key.
        self.drawing.animate(self.reachable_patch, self.other_line, self.start_line,
                             self.path_line, self.goal_line, self.goal_heading,
                             self.goal_marker, self.time_text, self.unreachable_text)
        for (row, i), _ in np.ndenumerate(self.axes):
            self.drawing.animate(*self.bound_lines[row, i], self.end_lines[3 * row + i],
                                 self.profile_lines[row, i])
        self.drawing.animate(*self.titles)
        # The answers: which goal solution is fastest, its path and times; its profiles.
        self.reveal.answer_artists(self.goal_line, self.other_line, self.path_line,
                                   self.time_text, *self.end_lines, question=0)
        self.reveal.answer_artists(*self.profile_lines.flat, question=1)

    def update(self, V1, V2, V3, A1, A2, A3, x_B, y_B, phi_B, show) -> None:
        self.V = V = np.radians([V1, V2, V3])
        self.A = A = np.radians([A1, A2, A3])
        r_goal = np.array([x_B, y_B, np.radians(phi_B)])
        plan = self.plan = plan_rest_to_rest(self.arm, self.r_start, r_goal, V, A)
        # Each pose's reachability, once: the readout, the text and the solution format it.
        self.reaches = {which: answers.reachability(*self.arm.lengths, *r)
                        for which, r in (("start", plan.r_start), ("goal", plan.r_goal))}
        choice = self.choice = answers.choose(plan)
        self.requested = int(show)
        self.candidate = self._chosen(choice, self.requested)
        self.shown = self.candidate.motion if self.candidate is not None else None
        self._draw_task(plan, self.shown)
        self._scale(V, A)
        self._draw_profiles(self.candidate)

    def _chosen(self, choice: answers.Choice, show: int) -> answers.Candidate | None:
        if choice.fastest is None:
            return None
        if 0 < show <= len(choice.candidates):
            return choice.candidates[show - 1]
        return choice.fastest

    @property
    def unreachable(self) -> str:
        """'' or the pose out of reach, 'start' or 'goal'."""
        return next((which for which, reach in self.reaches.items() if not reach.reachable), "")

    def _draw_task(self, plan: RestToRestPlan, shown: Motion | None) -> None:
        arm = self.arm
        x, y, phi = plan.r_goal
        offset = arm.l3 * np.array([np.cos(phi), np.sin(phi)])
        self.reachable_patch.set_path(Path(self._aux_path.vertices + offset,
                                           self._aux_path.codes))
        ok = plan.reachable
        color = "#009E73" if ok else _RED
        self.goal_marker.set_data([x], [y])
        self.goal_marker.set_color(color)
        self.goal_marker.set_marker("o" if ok else "X")
        tick = 0.12 * sum(arm.lengths)
        self.goal_heading.set_data([x, x + tick * np.cos(phi)], [y, y + tick * np.sin(phi)])
        self.goal_heading.set_color(color)
        self.unreachable_text.set_text(f"unreachable {self.unreachable}" if self.unreachable
                                       else "")
        if len(plan.q_start_solutions):
            q_start = shown.q_start if shown is not None else plan.q_start_solutions[0]
            plotting.set_arm(self.start_line, arm, q_start)
        else:
            self.start_line.set_data([], [])
        if shown is None:
            for line in (self.goal_line, self.path_line, self.other_line):
                line.set_data([], [])
            return
        plotting.set_arm(self.goal_line, arm, shown.q_goal)
        others = [q for q in plan.q_goal_solutions if not np.allclose(q, shown.q_goal)]
        arms = [np.vstack([arm.joint_positions(q), [np.nan, np.nan]]) for q in others]
        pts = np.concatenate(arms) if arms else np.empty((0, 2))
        self.other_line.set_data(pts[:, 0], pts[:, 1])
        q, _, _ = shown.sample(np.linspace(0, shown.T, 121))
        tip = arm.fk(q)
        self.path_line.set_data(tip[:, 0], tip[:, 1])

    # -- scales ------------------------------------------------------------------------------
    def _slowest_candidate(self) -> float:
        """The slowest candidate's time, s: any candidate is shown on the same scale."""
        assert self.choice is not None  # (update chose)
        return max((c.T for c in self.choice.candidates), default=0.0)

    def _half_turn(self) -> float:
        """The slowest joint's time to turn half a turn, s: a time that answers nothing."""
        return max(min_time_profile(np.pi, v, a).T for v, a in zip(self.V, self.A, strict=True))

    def _scale(self, V, A) -> None:
        """Each profile axis holds its bound, the time axis :attr:`time_span`; an axis whose
        limits must change is drawn again, alone (with any axes its redraw would cover)."""
        plotting.set_bounds(self.bound_lines, V, A)  # also sets y-limits: restored below
        bounds = np.degrees(np.concatenate([V, A]))
        tops = [plotting.snap_limit(1.15 * b, old) for b, old in zip(bounds, self._tops,
                                                                        strict=True)]
        slowest = self.time_span()
        span = (plotting.snap_limit(1.05 * slowest, self._span) if slowest > 0
                else self._span or 1.0)
        changed = [axis for axis, top, old in zip(self.axes.flat, tops, self._tops, strict=True)
                   if top != old]
        if span != self._span:
            changed = list(self.axes.flat)
        before = self.drawing.axes_extents(changed)
        for axis, top in zip(self.axes.flat, tops, strict=True):
            axis.set_ylim(-top, top)
        self.axes[0, 0].set_xlim(0, span)
        self._tops, self._span = list(tops), span
        self.t = np.linspace(0, span, self.samples)
        if changed:
            self.drawing.redraw_axes(changed, before)

    def _draw_profiles(self, shown: answers.Candidate | None) -> None:
        motion = shown.motion if shown is not None else None
        plotting.set_profiles(self.profile_lines, motion, self.t)
        T = motion.T if motion is not None else np.nan  # no motion: no dotted T
        for line in self.end_lines:
            line.set_xdata([T, T])
        self.time_text.set_text(f"T = {time(T)}" if motion is not None else "")

    def _joint_title(self, i: int) -> str:
        if self.candidate is None:
            return "\nno motion"
        j = self.candidate.times.joints[i]
        # T with a subscript digit, not mathtext: a new value would be parsed anew
        return f": case {j.case}\nT{'₁₂₃'[i]} = {time(j.profile.T)}"

    # -- what is always shown ----------------------------------------------------------------
    def _bounds(self, sep: str = ", ") -> str:
        """The sliders' bounds, ``'V = (90, 120, 60) deg/s, A = (150, 160, 240) deg/s²'``."""
        return f"V = {vector(self.V, velocity)}{sep}A = {vector(self.A, acceleration)}"

    def givens(self):
        x, y, phi = self.plan.r_goal
        goal = f"({length(x)}, {length(y)}, {angle(phi)})"
        rows = [("goal r_B", goal), ("bounds V", vector(self.V, velocity)),
                ("bounds A", vector(self.A, acceleration))]
        if self.unreachable:  # what the figure says; why is question 1's answer
            rows.append(("pose", f"unreachable {self.unreachable}"))
        return rows

    def scene(self):
        x, y, phi = self.plan.r_goal
        # The start pose is not a slider: its numbers are left out (an answer could match one).
        return [f"Left panel, the task: the arm at its start pose, grey; the goal p_B = "
                f"{vector((x, y), length)} with heading φ_B = {angle(phi)}, "
                + ("inside" if self.plan.reachable else "outside: unreachable,")
                + " the shaded region where a goal with this orientation is reachable. "
                f"Right panel: each joint's bounds, {self._bounds(' and ')}, dashed."]

    # -- question 1: the minimum-time trajectory and T ----------------------------------------
    def _trajectory_prompt(self) -> str:
        if self.unreachable:
            return f"why can the arm not reach this {self.unreachable} pose?"
        return ("which goal configuration gives the fastest rest-to-rest motion under these "
                "bounds, and in what minimum time T?")

    def _trajectory_fields(self):
        choice = self.choice
        if self.unreachable:
            return []
        rows = tuple((str(k), c.label, vector(c.motion.q_goal), time(c.T, unit=False))
                     for k, c in enumerate(choice.candidates, start=1))
        return [("IK solutions at the goal", self.reaches["goal"].count),
                Table(("#", "motion", "q_B", "T [s]"), rows, marked=choice.best)]

    def _trajectory_sentences(self):
        if self.unreachable:
            return [answers.sentence(self.reaches[self.unreachable].reason)]
        choice = self.choice  # each candidate's time (the joints' own, Question 2), the least
        return [*(f"{c.times.formula(c.time_name)}." for c in choice.candidates),
                *(answers.sentence(s) for s in (choice.minimum, choice.tie_reason,
                                                choice.free_q1_reason) if s)]

    def _trajectory_words(self):
        choice = self.choice
        if self.unreachable:
            return [answers.sentence(self.reaches[self.unreachable].reason)]
        times = "; ".join(f"candidate {k} in {time(c.T)}"
                          for k, c in enumerate(choice.candidates, start=1))
        return [f"Drawn: the arm at the goal for the profiles shown, the other goal solution "
                f"dashed and the end-effector's path; {times}; the fastest, candidate "
                f"{choice.best + 1}, takes T = {time(choice.T)} (dotted on the profiles)."]

    def _trajectory_solution(self):
        choice, plan = self.choice, self.plan
        if choice.fastest is None:
            return Solution((answers.sentence(answers.NO_MOTION),))
        best = choice.fastest
        steps = []
        for name, which in (("r_A", "start"), ("r_B", "goal")):
            reach = self.reaches[which]
            solutions = "; ".join(vector(q) for q in reach.solutions)
            steps.append(f"{name}: {reach.reason}: {solutions}.")
        for c in choice.candidates:
            cases = "; ".join(j.reason for j in c.times.joints)
            steps.append(f"{c.label}: {cases}; {c.times.explain(c.time_name)}.")
        steps.append(f"{choice.formula}, going to {vector(best.motion.q_goal)}."
                     + (f" {choice.tie_reason}." if choice.tie_reason else ""))
        fig = plotting.plot_configurations(
            self.arm, [best.motion.q_start, *plan.q_goal_solutions],
            ["start", *(f"goal {c.goal_name}" for c in choice.candidates[:len(
                plan.q_goal_solutions)])],
            title="Start and goal configurations")
        return Solution(tuple(steps), fig)

    # -- question 2: the profiles -------------------------------------------------------------
    def _profiles_fields(self):
        c = self.candidate
        if c is None:
            return []
        k = self.choice.candidates.index(c) + 1
        rows = [("profiles shown", f"candidate {k}, {c.label}")]
        if self.requested > len(self.choice.candidates):
            rows.append(("", f"no candidate {self.requested}: the fastest"))
        return rows

    def _profiles_sentences(self):
        c = self.candidate
        if c is None:
            return [answers.sentence(answers.NO_MOTION)]
        return [answers.sentence(j.reason) for j in c.times.joints]

    def _profiles_words(self):
        c = self.candidate
        if c is None:
            return [answers.sentence(answers.NO_MOTION)]
        joints = "; ".join(f"joint {i}: case {j.case}, T{i} = {time(j.profile.T)}"
                           for i, j in enumerate(c.times.joints, start=1))
        return [f"Profiles drawn (velocity top, acceleration bottom): {joints}."]

    def _profiles_solution(self):
        best = self.choice.fastest
        if best is None:
            return Solution((answers.sentence(answers.NO_MOTION),))
        return Solution(tuple(answers.sentence(j.reason) for j in best.times.joints),
                        plotting.plot_profiles(best.motion, self.V, self.A))

    # -- question 3: is it unique? ------------------------------------------------------------
    def _uniqueness_fields(self):
        if self.unreachable:
            return []
        return [("unique?", "yes" if answers.uniqueness(self.choice).unique else "no")]

    def _uniqueness_sentences(self):
        return [answers.uniqueness(self.choice).reason]

    def _uniqueness_solution(self):
        best = self.choice.fastest
        if best is None:
            return Solution((answers.sentence(answers.NO_MOTION),))
        coordinated = coordinated_motion(best.motion.q_start, best.motion.q_goal, self.V, self.A)
        fig = plotting.plot_profiles_compared(
            [best.motion, coordinated],
            ["each joint as fast as it can", "all joints ending together at T"], self.V, self.A)
        return Solution((answers.uniqueness(self.choice).reason,), fig)

    views = (
        Question("Question 1 — the minimum-time trajectory and T", prompt=_trajectory_prompt,
                 fields=_trajectory_fields, sentences=_trajectory_sentences,
                 words=_trajectory_words, solution=_trajectory_solution),
        Question("Question 2 — the velocity and acceleration profiles",
                 prompt="what do the joints' velocity and acceleration profiles look like?",
                 fields=_profiles_fields, sentences=_profiles_sentences, words=_profiles_words,
                 solution=_profiles_solution, presupposes=(0,)),
        Question("Question 3 — is it unique?", prompt="is the minimum-time trajectory unique?",
                 fields=_uniqueness_fields, sentences=_uniqueness_sentences,
                 words=_uniqueness_sentences, solution=_uniqueness_solution, presupposes=(0,)),
    )

    # -- layout ------------------------------------------------------------------------------
    def controls_box(self) -> widgets.Widget:
        """Three rows of sliders: V, A, and the goal with the candidate shown."""
        c = self.controls
        rows = [widgets.HBox([c[f"{k}{i}"] for i in (1, 2, 3)]) for k in ("V", "A")]
        rows.append(widgets.HBox([c["x_B"], c["y_B"], c["phi_B"], c["show"]]))
        return widgets.VBox(rows)
