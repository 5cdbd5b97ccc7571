"""Notebook 04's interactive section: bound and goal sliders replan the minimum-time motion.

Sliders set the joint bounds ``V1..V3`` (deg/s) and ``A1..A3`` (deg/s^2) and the goal pose
``(x_B, y_B, phi_B)`` (m, m, deg); on every change :func:`planar3r.plan_rest_to_rest` plans every
inverse-kinematics candidate again. The figure shows the arm at the start and at the goal, the
end-effector's path and where a goal with orientation ``phi_B`` can be reached (left), and the
velocity and acceleration of each joint of the fastest candidate (or of a chosen one) with their
bounds (right). The readout lists the candidates with their times and cases and explains the
special ones: a joint that does not move (case d), a bang-bang joint (case b), joints that finish
early, ties, and a goal (or start) out of reach -- none of them raises.

>>> from planar3r.explorers.trajectory import TrajectoryExplorer
>>> ex = TrajectoryExplorer()
>>> "T = 1.5000 s" in ex.readout.value
True
>>> ex.set(x_B=3.0)
>>> "unreachable goal" in ex.readout.value
True
"""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np
from matplotlib.path import Path
from matplotlib.ticker import MaxNLocator

from .. import exam, plotting
from ..arm import Planar3R
from ..live import Explorer, angle_slider, bound_slider
from ..planning import RestToRestPlan, plan_rest_to_rest
from ..trajectory import Motion

#: Two candidate times closer than this (s) are a tie.
TIE_S = 1e-9

#: What each case means, for the readout.
CASE_TEXT = {
    "a": "accelerate at A, coast at V, decelerate",
    "b": "bang-bang: V reached only at mid-time",
    "c": "triangular: peak √(ΔA) below V",
    "d": "no displacement: the joint stays still (flat line)",
}

_RED = "#c0392b"


def _coordinate_slider(name: str, value: float, reach: float) -> widgets.FloatSlider:
    """A slider for a goal coordinate in m, wide enough to leave the workspace."""
    high = max(np.ceil(1.15 * reach * 10) / 10, abs(value))
    return widgets.FloatSlider(value=value, min=-high, max=high, step=0.01,
                               description=f"{name} [m]", readout_format=".2f",
                               continuous_update=True, style={"description_width": "initial"})


#: Axis limits snap up to these values (times a power of ten): while a slider moves within a
#: step of the ladder, the axes stay put and only the curves and the bound lines move.
LIMIT_LADDER = (1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0)


def snap_up(x: float) -> float:
    """The smallest value of :data:`LIMIT_LADDER` times a power of ten that is ``>= x > 0``.

    >>> snap_up(103.5), snap_up(1.575), snap_up(0.3)
    (125.0, 2.0, 0.3)
    """
    exponent = int(np.floor(np.log10(x)))
    step = next(v for v in LIMIT_LADDER if v * 10.0**exponent >= x * (1 - 1e-12))
    return round(step * 10.0**exponent, 12 - exponent)


def _index(candidates, motion) -> int:
    """1-based position of ``motion`` among ``candidates`` (by identity: motions hold arrays)."""
    return next(k for k, m in enumerate(candidates, start=1) if m is motion)


def _deg(values) -> str:
    return "(" + ", ".join(f"{v:.2f}°" for v in np.degrees(values)) + ")"


class TrajectoryExplorer(Explorer):
    """Live minimum-time rest-to-rest planning: bounds and goal on sliders.

    Parameters
    ----------
    V, A : sequence of 3 float, optional
        Initial velocity (deg/s) and acceleration (deg/s^2) bounds; the exam's by default.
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
    width, height, dpi
        Size of the live figure (in, in, dots per inch).

    Examples
    --------
    >>> ex = TrajectoryExplorer(V=(30, 120, 60))  # a slow joint 1: the other elbow wins
    >>> ex.shown.cases, round(ex.shown.T, 4)
    (('d', 'b', 'a'), 1.75)
    """

    #: Every control only moves animated artists (one layer), unless axis limits change.
    layers = dict.fromkeys(["V1", "V2", "V3", "A1", "A2", "A3",
                            "x_B", "y_B", "phi_B", "show"], 1)

    def __init__(self, V=exam.V_DEG_S, A=exam.A_DEG_S2, goal=exam.GOAL, start=exam.START,
                 lengths=exam.LENGTHS, show: int = 0, samples: int = 241, width: float = 10.0,
                 height: float = 4.4, dpi: float = 80) -> None:
        self.arm = Planar3R(*lengths)
        self.r_start = np.array([start[0], start[1], np.radians(start[2])], dtype=float)
        self.samples = int(samples)
        reach = sum(self.arm.lengths)
        controls: dict[str, widgets.ValueWidget] = {}
        for i, v in enumerate(V):
            controls[f"V{i + 1}"] = bound_slider(f"V{i + 1}", v, "deg/s", high=max(360.0, v))
        for i, a in enumerate(A):
            controls[f"A{i + 1}"] = bound_slider(f"A{i + 1}", a, "deg/s²", high=max(360.0, a))
        controls["x_B"] = _coordinate_slider("x_B", goal[0], reach)
        controls["y_B"] = _coordinate_slider("y_B", goal[1], reach)
        controls["phi_B"] = angle_slider("φ_B", goal[2])
        controls["show"] = widgets.Dropdown(
            options=[("fastest", 0)] + [(f"candidate {k}", k) for k in range(1, 5)],
            value=show, description="profiles of", style={"description_width": "initial"},
            layout=widgets.Layout(width="14em"))
        self.plan: RestToRestPlan | None = None
        self.shown: Motion | None = None
        super().__init__(controls, width=width, height=height, dpi=dpi)
        # The layout is computed once, at the first draw: later tick labels have the same
        # widths, and skipping the layout engine halves the cost of every redraw.
        self.fig.set_layout_engine("none")

    # -- figure ------------------------------------------------------------------------------
    def build(self) -> None:
        fig, arm = self.fig, self.arm
        fig.get_layout_engine().set(w_pad=0.06, h_pad=0.04)
        grid = fig.add_gridspec(1, 2, width_ratios=[1.35, 2.6])
        left = grid[0, 0].subgridspec(2, 1, height_ratios=[3.6, 1.0])
        ax = self.ax_arm = fig.add_subplot(left[0])
        key = fig.add_subplot(left[1])  # holds the arm panel's legend, below it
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
        (self.other_line,) = ax.plot([], [], color="tab:blue", linestyle="--", linewidth=1,
                                     alpha=0.6, label="other goal solution")
        (self.path_line,) = ax.plot([], [], color="tab:orange", linewidth=1.8,
                                    label="end-effector path")
        (self.goal_heading,) = ax.plot([], [], color="tab:green", linewidth=2)
        (self.goal_marker,) = ax.plot([], [], "o", color="tab:green", markersize=7,
                                      label="goal $p_B$, $\\phi_B$")
        self.unreachable_text = ax.text(0.5, 0.96, "unreachable goal", transform=ax.transAxes,
                                        ha="center", va="top", color=_RED, fontweight="bold",
                                        visible=False)
        self.time_text = ax.text(0.5, 0.96, "", transform=ax.transAxes, ha="center", va="top")
        plotting.square_axes(ax, reach, "Task in the plane")
        ax.set_axisbelow(True)  # grid under the shaded region, as in the blitted background
        view = max(1.1 * reach, self.controls["x_B"].max, self.controls["y_B"].max) + 0.1
        ax.set_xlim(-view, view)
        ax.set_ylim(-view, view)
        key.legend(*ax.get_legend_handles_labels(), loc="center", ncols=2, fontsize="x-small",
                   handlelength=1.5, columnspacing=0.8, frameon=False)
        ax.xaxis.set_major_locator(MaxNLocator(nbins=4, symmetric=True))
        ax.yaxis.set_major_locator(MaxNLocator(nbins=4, symmetric=True))
        self.axes = plotting.profile_grid(fig, grid[0, 1])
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
        fig.suptitle("Velocity (top) and acceleration (bottom) of each joint: bounds dashed, "
                     "T dotted", fontsize="medium")
        # Everything a slider moves is animated (one layer, see `layers`): drawn over a cached
        # background that holds the axes, their ticks and the legend. Only when axis limits
        # change is all redrawn (_draw_profiles).
        self.animate(self.reachable_patch, self.other_line, self.start_line, self.path_line,
                     self.goal_line, self.goal_heading, self.goal_marker, self.time_text,
                     self.unreachable_text)
        for (row, i), _ in np.ndenumerate(self.axes):
            self.animate(*self.bound_lines[row, i], self.end_lines[3 * row + i],
                         self.profile_lines[row, i])
        self.animate(*self.titles)

    def update(self, V1, V2, V3, A1, A2, A3, x_B, y_B, phi_B, show) -> str:
        V = np.radians([V1, V2, V3])
        A = np.radians([A1, A2, A3])
        r_goal = np.array([x_B, y_B, np.radians(phi_B)])
        plan = self.plan = plan_rest_to_rest(self.arm, self.r_start, r_goal, V, A)
        shown, note = self._choose(plan, int(show))
        self.shown = shown
        self._draw_task(plan, shown)
        self._draw_profiles(shown, V, A)
        return self._readout(plan, shown, note, V, A)

    def _choose(self, plan: RestToRestPlan, show: int) -> tuple[Motion | None, str]:
        if not plan.reachable:
            return None, ""
        if show == 0:
            return plan.best, ""
        if show <= len(plan.candidates):
            return plan.candidates[show - 1], ""
        n = len(plan.candidates)
        return plan.best, (f"There is no candidate {show} here (only {n}): "
                           "the fastest is shown.")

    def _draw_task(self, plan: RestToRestPlan, shown: Motion | None) -> None:
        arm = self.arm
        x, y, phi = plan.r_goal
        l3 = arm.l3
        offset = l3 * np.array([np.cos(phi), np.sin(phi)])
        self.reachable_patch.set_path(Path(self._aux_path.vertices + offset,
                                           self._aux_path.codes))
        ok = plan.reachable
        color = "tab:green" if ok else _RED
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
            plotting.set_arm(self.start_line, arm, plan.q_start_solutions[0])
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

    def _draw_profiles(self, shown: Motion | None, V, A) -> None:
        before = [axis.get_ylim() for axis in self.axes.flat] + [self.axes[0, 0].get_xlim()]
        plotting.set_bounds(self.bound_lines, V, A)
        bounds = np.degrees(np.concatenate([V, A]))
        for axis, b in zip(self.axes.flat, bounds, strict=True):
            top = snap_up(1.15 * b)
            axis.set_ylim(-top, top)
        T = shown.T if shown is not None else 0.0
        span = snap_up(1.05 * T) if T > 0 else 1.0
        self.axes[0, 0].set_xlim(0, span)
        after = [axis.get_ylim() for axis in self.axes.flat] + [self.axes[0, 0].get_xlim()]
        if after != before:  # new ticks: the whole figure is drawn, and cached anew
            self.request_full_redraw()
        self.t = np.linspace(0, span, self.samples)
        plotting.set_profiles(self.profile_lines, shown, self.t)
        for line in self.end_lines:
            line.set_xdata([T, T])
            line.set_visible(shown is not None)
        for i, title in enumerate(self.titles):
            if shown is None:
                title.set_text(f"joint {i + 1}: no motion")
            else:
                p = shown.profiles[i]
                title.set_text(f"joint {i + 1}: case {p.case}, $T_{i + 1}$ = {p.T:.3g} s")
        self.time_text.set_visible(shown is not None)
        self.time_text.set_text(f"T = {T:.4g} s")

    # -- readout -----------------------------------------------------------------------------
    def _readout(self, plan: RestToRestPlan, shown: Motion | None, note: str, V, A) -> str:
        x, y, phi = plan.r_goal
        head = (f"<b>Goal</b> r<sub>B</sub> = ({x:.2f} m, {y:.2f} m, {np.degrees(phi):.0f}°): "
                f"{len(plan.q_goal_solutions)} IK solution(s)<br>")
        if not len(plan.q_start_solutions):
            xa, ya, pa = plan.r_start
            return head + self._unreachable("start", xa, ya, pa)
        if not plan.reachable:
            return head + self._unreachable("goal", x, y, phi)
        best = plan.best
        rows = []
        for k, m in enumerate(plan.candidates, start=1):
            mark = " ★" if m is best else ""
            style = ' style="font-weight:bold"' if m is best else ""
            times = " / ".join(f"{t:.4f}{c}" for t, c in zip(m.joint_times, m.cases,
                                                            strict=True))
            rows.append(f"<tr{style}><td>{k}{mark}</td><td>{_deg(m.q_goal)}</td>"
                        f"<td>{times}</td><td>{m.T:.4f}</td></tr>")
        candidates = ("<table><tr><th>#</th><th>q<sub>B</sub></th>"
                      "<th>T<sub>i</sub> [s] and case</th><th>T [s]</th></tr>"
                      + "".join(rows) + "</table>")
        k_best = _index(plan.candidates, best)
        lines = [head, candidates,
                 f"<b>Minimum time T = {plan.T:.4f} s</b> (candidate {k_best})<br>"]
        ties = [k for k, m in enumerate(plan.candidates, start=1)
                if abs(m.T - best.T) <= TIE_S and m is not best]
        if ties:
            lines.append(f"Candidate(s) {', '.join(map(str, ties))} tie with it: either is a "
                         "minimum-time solution.<br>")
        if note:
            lines.append(f"<i>{note}</i><br>")
        lines.append(self._joints(shown, _index(plan.candidates, shown), V, A))
        return "".join(lines)

    def _joints(self, m: Motion, k: int, V, A) -> str:
        """Per joint of the shown candidate: Delta, V^2/A, case, T_i, and what is special."""
        rows = []
        notes = []
        for i, p in enumerate(m.profiles):
            rows.append(f"<tr><td>{i + 1}</td><td>{np.degrees(p.delta):.2f}</td>"
                        f"<td>{np.degrees(V[i] ** 2 / A[i]):.2f}</td><td>{p.case}</td>"
                        f"<td>{p.T:.4f}</td></tr>")
            if p.case == "d":
                notes.append(f"joint {i + 1} does not move (Δ = 0): case d, T<sub>{i + 1}</sub>"
                             " = 0, its velocity and acceleration stay 0 (flat lines).")
            elif p.case == "b":
                notes.append(f"joint {i + 1}: Δ = V²/A exactly, case b: it reaches "
                             f"V<sub>{i + 1}</sub> only at mid-time (no coast).")
            elif p.case == "c":
                notes.append(f"joint {i + 1}: Δ &lt; V²/A, case c: peak "
                             f"{np.degrees(p.peak_velocity):.1f}°/s &lt; "
                             f"V<sub>{i + 1}</sub> = {np.degrees(V[i]):.0f}°/s.")
        slack = [str(i + 1) for i, p in enumerate(m.profiles) if p.T < m.T - TIE_S]
        if slack and m.T > 0:
            notes.append(f"joint(s) {', '.join(slack)} finish before T: their slack allows "
                         "other minimum-time trajectories.")
        if m.T == 0:
            notes.append("the goal is the start: no joint moves, T = 0.")
        table = ("<table><tr><th>joint</th><th>Δ [deg]</th><th>V²/A [deg]</th><th>case</th>"
                 "<th>T<sub>i</sub> [s]</th></tr>" + "".join(rows) + "</table>")
        items = "".join(f"<li>{n}</li>" for n in notes)
        return (f"<b>Profiles shown: candidate {k}</b>{table}"
                + (f"<ul style='margin:0;padding-left:1.2em'>{items}</ul>" if items else ""))

    def _unreachable(self, which: str, x: float, y: float, phi: float) -> str:
        arm = self.arm
        wx, wy = x - arm.l3 * np.cos(phi), y - arm.l3 * np.sin(phi)
        ra, Ra = abs(arm.l1 - arm.l2), arm.l1 + arm.l2
        where = "outside" if np.hypot(wx, wy) > Ra else "inside the hole of"
        return (f"<b style='color:{_RED}'>unreachable {which}</b>: for φ = "
                f"{np.degrees(phi):.0f}° the wrist would be at distance "
                f"{np.hypot(wx, wy):.3f} m from the base, {where} the annulus "
                f"[{ra:.3g}, {Ra:.3g}] m that links 1 and 2 reach. No inverse kinematics "
                "solution, so no motion to plan"
                + (": move the goal into the shaded region or change φ<sub>B</sub>."
                   if which == "goal" else "."))

    # -- layout ------------------------------------------------------------------------------
    @property
    def widget(self) -> widgets.Widget:
        """Three rows of sliders (V, A, goal), then the figure and the readout (wrapping below
        the figure on a narrow screen)."""
        c = self.controls
        rows = [widgets.HBox([c[f"{k}{i}"] for i in (1, 2, 3)]) for k in ("V", "A")]
        rows.append(widgets.HBox([c["x_B"], c["y_B"], c["phi_B"], c["show"]]))
        body = widgets.HBox([self.fig.canvas, self.readout],
                            layout=widgets.Layout(flex_flow="row wrap"))
        return widgets.VBox([*rows, body])
