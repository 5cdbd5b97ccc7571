"""Notebook 04's interactive section: bound and goal sliders replan the minimum-time motion.

Sliders set the joint bounds ``V1..V3`` (deg/s) and ``A1..A3`` (deg/s^2) and the goal pose
``(x_B, y_B, phi_B)`` (m, m, deg); on every change :func:`planar3r.plan_rest_to_rest` plans every
inverse-kinematics candidate again, and :func:`planar3r.exam.answers.choose` names them, picks the
fastest and finds ties. The figure shows the arm at the start and at the goal, the end-effector's
path and where a goal with orientation ``phi_B`` can be reached (left), and the velocity and
acceleration of each joint of the fastest candidate (or of a chosen one) with their bounds
(right). The readout formats the answer objects: the candidates with their times and cases, each
joint's case decided by ``Delta`` against ``V^2/A``, ties and why, joints that finish early, a
free ``q1``, and a goal (or start) out of reach -- none of them raises. With the answers hidden,
the figure shows the task and the bounds, and the readout the data and the question.

Scales: each profile's axis holds its bound (1.15 times it, a round value kept while the bound
fills 60 % of it, :func:`planar3r.plotting.snap_limit`), and the time axis the slowest
candidate's time, whichever candidate is shown (with the answers hidden, the time of the
slowest joint turning half a turn, which answers nothing). When a scale must change, only the
axes that changed are drawn again (:meth:`planar3r.ui.live.Explorer.redraw_axes`), never the
whole figure.

>>> from planar3r.ui.explorers.trajectory import TrajectoryExplorer
>>> ex = TrajectoryExplorer(show_answers=True)
>>> "T = min{T', T''} = 1.5 s" in ex.readout.value
True
>>> ex.set(x_B=2.1)
>>> "out of reach" in ex.readout.value
True
"""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np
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
from ..live import (
    LIVE_DPI,
    Explorer,
    angle_slider,
    bound_slider,
    figure_html,
    narrow_page,
    question_html,
    refuse_renamed,
    text,
    triple,
)

_RED = "#c0392b"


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
        Sample times per profile.
    show_answers : bool, optional
        Whether the answers are shown at first (default: not in app mode). The first
        releases' ``answers=`` (and ``q=``, ``V=``, ``A=``) raise a TypeError naming the new
        keyword (:func:`planar3r.ui.sliders.refuse_renamed`).
    width, height, dpi
        Size of the live figure (in, in, dots per inch).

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

    questions = ("Question 1 — the minimum-time trajectory and T",
                 "Question 2 — the velocity and acceleration profiles",
                 "Question 3 — is it unique?")

    figure_name = ("Figure: the task in the plane (left) and each joint's velocity and "
                   "acceleration over time (right), described in words below it")

    #: Each question as the readout asks it while its answers are hidden.
    ASKED = ("which goal configuration gives the fastest rest-to-rest motion under these "
             "bounds, and in what minimum time T?",
             "what do the joints' velocity and acceleration profiles look like?",
             "is the minimum-time trajectory unique?")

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
        self.samples = int(samples)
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
        self._tops = [None] * 6  # the profiles' y-limits (deg/s, deg/s^2), by axes
        self._span: float | None = None  # the time axis' limit, s
        if height is None:  # on a narrow page (a large SCALE) the task goes above: taller
            height = 7.2 if narrow_page(width, dpi) else 4.4
        super().__init__(controls, width=width, height=height, dpi=dpi,
                         show_answers=show_answers)
        # The layout is computed once, at the first draw: later tick labels have the same
        # widths, and skipping the layout engine halves the cost of every redraw.
        self.fig.set_layout_engine("none")

    # -- figure ------------------------------------------------------------------------------
    def build(self) -> None:
        fig, arm = self.fig, self.arm
        fig.get_layout_engine().set(w_pad=0.06, h_pad=0.04)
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
        self.unreachable_text = ax.text(0.5, 0.96, "unreachable goal", transform=ax.transAxes,
                                        ha="center", va="top", color=_RED, fontweight="bold",
                                        visible=False)
        self.time_text = ax.text(0.5, 0.96, "", transform=ax.transAxes, ha="center", va="top")
        plotting.square_axes(ax, reach, "Task in the plane")
        ax.set_axisbelow(True)  # grid under the shaded region, as in the blitted background
        view = max(1.1 * reach, self.controls["x_B"].max, self.controls["y_B"].max) + 0.1
        ax.set_xlim(-view, view)
        ax.set_ylim(-view, view)
        legend_style = {"loc": "center", "ncols": 1 if self.narrow else 2, "fontsize": "small",
                        "handlelength": 1.5, "columnspacing": 0.8, "frameon": False}
        legend = key.legend(*ax.get_legend_handles_labels(), **legend_style)
        # While the answers are hidden: the same key without the answers' entries.
        shown = [self.reachable_patch, self.start_line, self.goal_marker]
        question_legend = key.legend(shown, [h.get_label() for h in shown], **legend_style)
        key.add_artist(legend)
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
        fig.suptitle("Velocity (top) and acceleration (bottom) of each joint:"
                     + ("\n" if self.narrow else " ") + "bounds dashed, T dotted",
                     fontsize="medium")
        # Everything a slider moves is animated (one layer, see `layers`): drawn over a cached
        # background that holds the axes, their ticks and the legend.
        self.animate(self.reachable_patch, self.other_line, self.start_line, self.path_line,
                     self.goal_line, self.goal_heading, self.goal_marker, self.time_text,
                     self.unreachable_text)
        for (row, i), _ in np.ndenumerate(self.axes):
            self.animate(*self.bound_lines[row, i], self.end_lines[3 * row + i],
                         self.profile_lines[row, i])
        self.animate(*self.titles)
        # The answers: which goal solution is fastest, its path, its profiles and times.
        self.answer_artists(self.goal_line, self.other_line, self.path_line, self.time_text,
                            *self.end_lines, question=0)
        self.answer_artists(*self.profile_lines.flat, question=1)
        self.answer_artists(legend)
        self.question_artists(question_legend)

    def update(self, V1, V2, V3, A1, A2, A3, x_B, y_B, phi_B, show) -> str:
        V = np.radians([V1, V2, V3])
        A = np.radians([A1, A2, A3])
        r_goal = np.array([x_B, y_B, np.radians(phi_B)])
        plan = self.plan = plan_rest_to_rest(self.arm, self.r_start, r_goal, V, A)
        choice = self.choice = answers.choose(plan)
        shown, note = self._choose(choice, int(show))
        self.shown = shown.motion if shown is not None else None
        self._draw_task(plan, self.shown)
        self._scale(choice, V, A)
        self._draw_profiles(shown)
        if not self.revealed():
            return self._question(plan)
        return self._readout(plan, choice, shown, note)

    def _choose(self, choice: answers.Choice, show: int) -> tuple[answers.Candidate | None, str]:
        if choice.fastest is None:
            return None, ""
        if show == 0:
            return choice.fastest, ""
        if show <= len(choice.candidates):
            return choice.candidates[show - 1], ""
        n = len(choice.candidates)
        return choice.fastest, (f"There is no candidate {show} here (only {n}): "
                                "the fastest is shown.")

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
        self.unreachable_text.set_visible(not ok)
        self.unreachable_text.set_text("unreachable start" if not len(plan.q_start_solutions)
                                       else "unreachable goal")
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
        pts = [np.vstack([arm.joint_positions(q), [np.nan, np.nan]]) for q in others]
        pts = np.concatenate(pts) if pts else np.empty((0, 2))
        self.other_line.set_data(pts[:, 0], pts[:, 1])
        q, _, _ = shown.sample(np.linspace(0, shown.T, 121))
        tip = arm.fk(q)
        self.path_line.set_data(tip[:, 0], tip[:, 1])

    # -- scales ------------------------------------------------------------------------------
    def _scale(self, choice: answers.Choice, V, A) -> None:
        """Each profile axis holds its bound, the time axis the slowest candidate; an axis whose
        limits must change is drawn again, alone (with any axes its redraw would cover)."""
        plotting.set_bounds(self.bound_lines, V, A)  # also sets y-limits: restored below
        bounds = np.degrees(np.concatenate([V, A]))
        tops = [plotting.snap_limit(1.15 * b, old) for b, old in zip(bounds, self._tops,
                                                                        strict=True)]
        if self.revealed():  # the slowest candidate: any is shown on the same scale
            slowest = max((c.T for c in choice.candidates), default=0.0)
        else:  # no time that answers: the slowest joint turning half a turn
            slowest = max(min_time_profile(np.pi, v, a).T for v, a in zip(V, A, strict=True))
        span = (plotting.snap_limit(1.05 * slowest, self._span) if slowest > 0
                else self._span or 1.0)
        changed = [axis for axis, top, old in zip(self.axes.flat, tops, self._tops, strict=True)
                   if top != old]
        if span != self._span:
            changed = list(self.axes.flat)
        before = self.axes_extents(changed)
        for axis, top in zip(self.axes.flat, tops, strict=True):
            axis.set_ylim(-top, top)
        self.axes[0, 0].set_xlim(0, span)
        self._tops, self._span = tops, span
        self.t = np.linspace(0, span, self.samples)
        if changed:
            self.redraw_axes(changed, before)

    def _draw_profiles(self, shown: answers.Candidate | None) -> None:
        motion = shown.motion if shown is not None else None
        plotting.set_profiles(self.profile_lines, motion, self.t)
        T = motion.T if motion is not None else 0.0
        for line in self.end_lines:
            line.set_xdata([T, T])
            line.set_visible(motion is not None and self.revealed(0))
        for i, title in enumerate(self.titles):
            if motion is None or not self.revealed(1):
                # two lines, as with the answers: the layout (frozen at the first draw) is the same
                title.set_text(f"joint {i + 1}\n" + (" " if motion is not None else "no motion"))
            else:
                j = shown.times.joints[i]
                # T with a subscript digit, not mathtext: a new value would be parsed anew
                title.set_text(f"joint {i + 1}: case {j.case}\nT{'₁₂₃'[i]} = {time(j.profile.T)}")
        self.time_text.set_text(f"T = {time(T)}")

    # -- readout -----------------------------------------------------------------------------
    def _goal_line(self, plan: RestToRestPlan, count: bool = True) -> str:
        x, y, phi = plan.r_goal
        # The number of IK solutions answers notebook 04's first Predict: only with the answers.
        solutions = f": {len(plan.q_goal_solutions)} IK solution(s)" if count else ""
        return (f"<b>Goal</b> r<sub>B</sub> = ({length(x)}, {length(y)}, {angle(phi)})"
                f"{solutions}<br>")

    def _bounds(self, sep: str = ", ") -> str:
        """The sliders' bounds, ``'V = (90, 120, 60) deg/s, A = (150, 160, 240) deg/s²'``."""
        V = np.radians([self.controls[f"V{i}"].value for i in (1, 2, 3)])
        A = np.radians([self.controls[f"A{i}"].value for i in (1, 2, 3)])
        return f"V = {vector(V, velocity)}{sep}A = {vector(A, acceleration)}"

    def _question(self, plan: RestToRestPlan) -> str:
        head = self._goal_line(plan, count=False)
        head += f"Bounds {self._bounds()}<br>"
        for which, r in (("start", plan.r_start), ("goal", plan.r_goal)):
            reach = answers.reachability(*self.arm.lengths, *r)
            if not reach.reachable:  # what the figure says; why is the room's question
                return head + (f"<b style='color:{_RED}'>unreachable {which}</b><br>"
                               + question_html(f"why can the arm not reach this {which} pose?"))
        return head + question_html(
            "which goal configuration gives the fastest rest-to-rest motion under these bounds, "
            "and in what minimum time T? What do the joints' velocity and acceleration profiles "
            "look like? Is the trajectory unique?")

    def _readout(self, plan: RestToRestPlan, choice: answers.Choice,
                 shown: answers.Candidate | None, note: str) -> str:
        head = self._goal_line(plan)
        for which, r in (("start", plan.r_start), ("goal", plan.r_goal)):
            reach = answers.reachability(*self.arm.lengths, *r)
            if not reach.reachable:
                action = (": move the goal into the shaded region or change φ<sub>B</sub>."
                          if which == "goal" else ".")
                return head + (f"<b style='color:{_RED}'>unreachable {which}</b>: "
                               f"{text(reach.reason)}. No motion to plan{action}")
        lines = [head]
        if self.revealed(0):
            lines.append(self._candidates(plan, choice))
        else:
            lines.append(question_html(self.ASKED[0]))
        if note:
            lines.append(f"<i>{note}</i><br>")
        if self.revealed(1):
            lines.append(self._joints(shown, choice.candidates.index(shown) + 1))
        else:
            lines.append(question_html(self.ASKED[1]))
        if self.revealed(2):
            lines.append(f"<p style='margin:0'><b>Unique?</b> "
                         f"{text(answers.uniqueness(choice).reason.rstrip('.'))}.</p>")
        else:
            lines.append(question_html(self.ASKED[2]))
        return "".join(lines)

    def _candidates(self, plan: RestToRestPlan, choice: answers.Choice) -> str:
        """Question 1's answers: every candidate with its times and cases, the fastest, ties
        and free q1s."""
        rows = []
        for k, c in enumerate(choice.candidates, start=1):
            best = k - 1 == choice.best
            mark = " ★" if best else ""
            style = ' style="font-weight:bold"' if best else ""
            times = " / ".join(f"{time(j.profile.T, unit=False)}{j.case}"
                               for j in c.times.joints)
            rows.append(f"<tr{style}><td>{k}{mark}</td><td>{vector(c.motion.q_goal)}</td>"
                        f"<td>{times}</td><td>{time(c.T, unit=False)}</td></tr>")
        table = ("<table><tr><th>#</th><th>q<sub>B</sub></th>"
                 "<th>T<sub>i</sub> [s] and case</th><th>T [s]</th></tr>"
                 + "".join(rows) + "</table>")
        lines = [table,
                 f"<b>Minimum time {choice.formula}</b> (candidate {choice.best + 1})<br>"]
        if choice.tie_reason:
            lines.append(f"{text(choice.tie_reason)}.<br>")
        for pose, end in ((plan.start_free_q1, "start"), (plan.goal_free_q1, "goal")):
            if pose:
                lines.append(f"{answers.capital_first(answers.free_q1(end))}: each candidate "
                             "uses the value that makes it fastest.<br>")
        return "".join(lines)

    def _joints(self, c: answers.Candidate, k: int) -> str:
        """Per joint of the shown candidate: its case, decided by Delta against V^2/A, and its
        time; then the joints that set T and those that finish early."""
        items = "".join(f"<li>{text(j.reason)}</li>" for j in c.times.joints)
        return (f"<b>Profiles shown: candidate {k}</b>"
                f"<ul style='margin:0;padding-left:1.2em'>{items}</ul>"
                f"<p style='margin:0'>{text(c.times.explain(c.time_name))}.</p>")

    def describe(self) -> list[str]:
        """The two panels in words: the task (start, goal, where a goal of this orientation is
        reachable, the bounds), then the fastest motion and its time (question 1), the profiles
        (question 2) and whether it is unique (question 3), each if its answers are shown."""
        plan, choice = self.plan, self.choice
        x, y, phi = plan.r_goal
        # The start pose is not a slider: its numbers are left out (an answer could match one).
        lines = [f"Left panel, the task: the arm at its start pose, grey; the goal p_B = "
                 f"{vector((x, y), length)} with heading φ_B = {angle(phi)}, "
                 + ("inside" if plan.reachable else "outside: unreachable,")
                 + " the shaded region where a goal with this orientation is reachable. "
                 f"Right panel: each joint's bounds, {self._bounds(' and ')}, "
                 "dashed."]
        if choice is None or choice.fastest is None or not plan.reachable:
            lines.append("No motion to plan: a pose is out of reach.")
            return lines
        shown = choice.fastest if self.shown is None else next(
            (k for k in choice.candidates if k.motion is self.shown), choice.fastest)
        if self.revealed(0):
            times = "; ".join(f"candidate {k} in {time(cand.T)}"
                              for k, cand in enumerate(choice.candidates, start=1))
            lines.append(f"Drawn: the arm at the goal for the profiles shown, the other goal "
                         f"solution dashed and the end-effector's path; {times}; the fastest, "
                         f"candidate {choice.best + 1}, takes T = {time(choice.T)} (dotted "
                         "on the profiles).")
        else:
            lines.append("Asked: the fastest goal configuration and its time T (answers "
                         "hidden).")
        if self.revealed(1):
            joints = "; ".join(f"joint {i}: case {j.case}, T{i} = {time(j.profile.T)}"
                               for i, j in enumerate(shown.times.joints, start=1))
            lines.append(f"Profiles drawn (velocity top, acceleration bottom): {joints}.")
        else:
            lines.append("Asked: the joints' velocity and acceleration profiles (answers "
                         "hidden).")
        if self.revealed(2):
            lines.append(f"Unique? {answers.uniqueness(choice).reason.rstrip('.')}.")
        return lines

    # -- the worked solution -----------------------------------------------------------------
    def solution_html(self, k: int) -> str:
        choice, plan = self.choice, self.plan
        if choice is None or choice.fastest is None:
            return "<p>A pose is out of reach: no motion to plan.</p>"
        best = choice.fastest
        V = np.radians([self.controls[f"V{i}"].value for i in (1, 2, 3)])
        A = np.radians([self.controls[f"A{i}"].value for i in (1, 2, 3)])
        if k == 0:
            steps = []
            for name, r in (("r_A", plan.r_start), ("r_B", plan.r_goal)):
                reach = answers.reachability(*self.arm.lengths, *r)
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
        elif k == 1:
            steps = [f"{j.reason}." for j in best.times.joints]
            fig = plotting.plot_profiles(best.motion, V, A)
        else:
            steps = [answers.uniqueness(choice).reason]
            coordinated = coordinated_motion(best.motion.q_start, best.motion.q_goal, V, A)
            fig = plotting.plot_profiles_compared(
                [best.motion, coordinated],
                ["each joint as fast as it can", "all joints ending together at T"], V, A)
        items = "".join(f"<li>{text(step)}</li>" for step in steps)
        return f"<ol>{items}</ol>{figure_html(fig)}"

    # -- layout ------------------------------------------------------------------------------
    def controls_box(self) -> widgets.Widget:
        """Three rows of sliders: V, A, and the goal with the candidate shown."""
        c = self.controls
        rows = [widgets.HBox([c[f"{k}{i}"] for i in (1, 2, 3)]) for k in ("V", "A")]
        rows.append(widgets.HBox([c["x_B"], c["y_B"], c["phi_B"], c["show"]]))
        return widgets.VBox(rows)
