"""Notebook 01, live: link-length sliders redraw the primary and secondary workspaces.

Left panel: the primary workspace with the arm stretched (outer rim) and folded (inner rim).
Right panel: the secondary workspace over the primary, the two-link sub-arm's annulus dashed,
and the arm on each rim of the secondary workspace with the circle of its wrist positions dotted.
The readout formats the answer objects of :mod:`planar3r.exam.answers` (the radii, the two candidate
pieces of the secondary workspace with the condition that decides each, the shape), so an empty
secondary workspace is explained rather than just drawn empty. With the answers hidden the
panels show only the arm and the readout only the lengths and the questions.

Every artist is made once and moved in place (``set_path`` for the regions, ``set_data`` for
circles and arms); the axis limits are fixed once for the longest reach the sliders allow.

>>> from planar3r.ui.explorers.workspaces import WorkspaceExplorer
>>> explorer = WorkspaceExplorer(show_answers=True)
>>> explorer.secondary.region.annuli
((0.75, 1.25),)
>>> explorer.set(l1=1.0, l2=1.0, l3=0.5)
>>> explorer.secondary.shape
'disk'
"""

from __future__ import annotations

import numpy as np

from ... import exam, plotting
from ...core import formats, tolerances
from ...core.arm import Planar3R
from ...core.formats import interval, length, listed
from ...core.workspace import Region
from ...exam import answers
from ...plotting import (
    SECONDARY_COLOR,
    circle_xy,
    draw_arm,
    draw_region,
    region_path,
    set_arm,
    square_axes,
)
from ..live import (
    LIVE_DPI,
    Explorer,
    figure_html,
    html_table,
    length_slider,
    question_html,
    refuse_renamed,
    text,
    triple,
)

#: Link lengths (m) that show each shape of the secondary workspace, one click away, with what
#: sets them apart (if anything besides their shape).
_PRESET_ARMS = (
    ("exam", (1.0, 0.5, 0.25)),
    ("l1 = l2", (1.0, 1.0, 0.5)),
    ("", (1.0, 0.8, 0.5)),
    ("", (1.0, 0.25, 0.5)),
    ("l3 > l1 + l2", (0.5, 0.25, 1.0)),
)

#: The presets by name, each named after the shape its secondary workspace has (computed), e.g.
#: ``"l1 = l2: disk"``.
PRESETS = {(f"{lead}: " if lead else "") + answers.secondary_workspace(*lengths).shape: lengths
           for lead, lengths in _PRESET_ARMS}

#: Names of the presets while the answers are hidden (they would give the shapes away).
PRESET_QUESTIONS = ("arm A (the exam's)", "arm B", "arm C", "arm D", "arm E")

#: Colours of the arms drawn on the rims of the secondary workspace, outermost rim first.
_RIM_COLORS = ("#0072B2", "#E69F00", "#009E73")

#: A configuration (rad) that shows the arm's three links while the answers are hidden.
_SAMPLE_Q = np.radians([35.0, 60.0, -75.0])


class WorkspaceExplorer(Explorer):
    """Sliders for ``l1, l2, l3`` (m) redrawing both workspaces of the planar 3R arm.

    Parameters
    ----------
    lengths : tuple of 3 float
        Initial link lengths in m (default: the exam's ``(1, 0.5, 0.25)``).
    max_length : float
        Largest length a slider offers, m (raised to the longest initial length if needed). The
        axes are fixed once to the reach ``3 * max_length``, so nothing jumps while sliding.
    step : float
        Slider step and smallest length, m, positive.
    show_answers : bool, optional
        Whether the answers are shown at first (default: not in app mode). The first
        releases' ``answers=`` (and ``q=``, ``V=``, ``A=``) work until planar3r 0.2.0, with a
        DeprecationWarning naming the new keyword (:func:`planar3r.ui.sliders.accepts_renamed`).
    width, height, dpi
        Size of the live figure (inches, dots per inch).

    Attributes
    ----------
    arm : Planar3R
        The arm for the current slider values.
    primary, secondary : answers.PrimaryWorkspace, answers.SecondaryWorkspace
        Its workspaces, with what decides them.
    auxiliary : Region
        The two-link sub-arm's annulus.
    """

    #: The axes never change (fixed limits), so every slider only moves animated artists (one
    #: layer): the axes, ticks and the legend are a cached background and each change is blitted.
    layers = {"l1": 1, "l2": 1, "l3": 1}

    questions = ("Question 1 — the primary workspace", "Question 2 — the secondary workspace")

    figure_name = ("Figure: the primary workspace (left) and the secondary workspace (right) of "
                   "the arm, described in words below it")

    def __init__(self, lengths=exam.LENGTHS, max_length: float = 1.0, step: float = 0.05,
                 show_answers: bool | None = None, width: float = 8.0, height: float = 4.6,
                 dpi: float = LIVE_DPI, **renamed) -> None:
        refuse_renamed(type(self).__name__, renamed)
        self.arm = Planar3R(*triple("lengths", lengths, "m"))  # validates the lengths
        try:
            step = float(step)
        except (TypeError, ValueError):
            step = float("nan")
        if not (np.isfinite(step) and step > 0):
            raise ValueError(f"step must be a positive length in m, got {step!r}")
        self.max_length = max(float(max_length), *self.arm.lengths)
        controls = {name: length_slider(name, value, low=step, high=self.max_length, step=step)
                    for name, value in zip(("l1", "l2", "l3"), self.arm.lengths, strict=True)}
        super().__init__(controls, width=width, height=height, dpi=dpi,
                         show_answers=show_answers)
        # The layout was computed by the first draw and nothing resizes: keep it, so a full
        # redraw (a new view of the widget) does not run the layout engine again.
        self.fig.set_layout_engine("none")

    # -- drawing once --------------------------------------------------------------------------
    def build(self) -> None:
        self.ax_primary, self.ax_secondary = self.fig.subplots(1, 2)
        reach = 3 * self.max_length
        empty = Region(())
        ax = self.ax_primary
        square_axes(ax, reach, "Primary workspace")
        self.primary_patch = draw_region(ax, empty, label="primary workspace")
        self.stretched = draw_arm(ax, self.arm, [0.0, 0.0, 0.0], label="stretched: outer rim")
        self.folded = draw_arm(ax, self.arm, [0.0, 0.0, 0.0], color="#E69F00",
                               linestyle="--", label="folded: inner rim")

        ax = self.ax_secondary
        square_axes(ax, reach, "Secondary workspace")
        self.primary_shadow = draw_region(ax, empty, alpha=0.5)
        self.secondary_patch = draw_region(ax, empty, facecolor=SECONDARY_COLOR,
                                           label="secondary workspace")
        self.aux_circles = [ax.plot([], [], "k--", linewidth=1, label=label)[0]
                            for label in ("sub-arm $(\\ell_1, \\ell_2)$ annulus", None)]
        self.rim_arms, self.wrist_circles = [], []
        for k, color in enumerate(_RIM_COLORS):
            self.rim_arms.append(draw_arm(ax, self.arm, [0.0, 0.0, 0.0], color=color,
                                          linewidth=2, markersize=4,
                                          label="arm on a secondary rim" if k == 0 else None))
            self.wrist_circles.append(ax.plot([], [], ":", color=color, linewidth=1.2,
                                              label="wrist for every $\\phi$" if k == 0
                                              else None)[0])
        self.empty_note = ax.text(0.5, 0.97, "empty: no point is reached\nwith every orientation",
                                  transform=ax.transAxes, ha="center", va="top",
                                  fontsize="small", color="#D55E00", visible=False,
                                  bbox={"facecolor": "white", "edgecolor": "#D55E00"})
        # While the answers are hidden: the arm in some configuration, and the question.
        self.samples = [draw_arm(axis, self.arm, _SAMPLE_Q, color="0.35", linewidth=2,
                                 markersize=4) for axis in (self.ax_primary, self.ax_secondary)]
        self.question_notes = [
            axis.text(0.5, 0.97, text, transform=axis.transAxes, ha="center", va="top",
                      fontsize="small", bbox={"facecolor": "white", "edgecolor": "0.5"})
            for axis, text in ((self.ax_primary, "Which points can the tip reach?"),
                               (self.ax_secondary, "Which ones with every orientation φ?"))]
        # One legend below both panels, outside the axes: it is part of the cached background
        # and no workspace, however large, can cover it.
        self.legend = self.fig.legend(loc="outside lower center", ncols=4, fontsize="small")
        self.animate(self.primary_patch, self.stretched, self.folded, self.primary_shadow,
                     self.secondary_patch, *self.aux_circles, *self.rim_arms,
                     *self.wrist_circles, self.empty_note, *self.samples, *self.question_notes,
                     self.ax_primary.title, self.ax_secondary.title)
        # Question 1 answers on the left panel, question 2 on the right one.
        self.answer_artists(self.primary_patch, self.stretched, self.folded, question=0)
        self.answer_artists(self.primary_shadow, self.secondary_patch, *self.aux_circles,
                            *self.rim_arms, *self.wrist_circles, question=1)
        self.answer_artists(self.legend)
        for k in (0, 1):
            self.question_artists(self.samples[k], self.question_notes[k], question=k)

    # -- moving in place -----------------------------------------------------------------------
    def update(self, l1: float, l2: float, l3: float) -> str:
        arm = self.arm = Planar3R(l1, l2, l3)
        self.primary = answers.primary_workspace(l1, l2, l3)
        self.secondary = answers.secondary_workspace(l1, l2, l3)
        self.auxiliary = arm.auxiliary_workspace()
        for line in self.samples:
            set_arm(line, arm, _SAMPLE_Q)
        primary_path = region_path(self.primary.region)
        if self.revealed(0):
            self.primary_patch.set_path(primary_path)
            set_arm(self.stretched, arm, [0.0, 0.0, 0.0])
            set_arm(self.folded, arm, arm.innermost_configuration())
            self.ax_primary.set_title(
                f"Primary workspace: {interval(self.primary.r1, self.primary.R1)}")
        else:
            self.ax_primary.set_title("Primary workspace: ?")
        if self.revealed(1):
            self.primary_shadow.set_path(primary_path)
            self.secondary_patch.set_path(region_path(self.secondary.region))
            for line, radius in zip(self.aux_circles, (self.secondary.ra, self.secondary.Ra),
                                    strict=True):
                line.set_data(*circle_xy(radius))
            poses = arm.secondary_rim_configurations()
            for k, (line, circle) in enumerate(zip(self.rim_arms, self.wrist_circles,
                                                   strict=True)):
                if k < len(poses):
                    set_arm(line, arm, poses[k].q)
                    circle.set_data(*circle_xy(l3, arm.fk(poses[k].q)[:2]))
                else:
                    line.set_data([], [])
                    circle.set_data([], [])
            self.ax_secondary.set_title(f"Secondary workspace: {self.secondary.shape}")
            self.empty_note.set_visible(self.secondary.region.is_empty)
        else:
            self.ax_secondary.set_title("Secondary workspace: ?")
            self.empty_note.set_visible(False)
        return self._readout(l1, l2, l3)

    #: Each question as the hidden readout asks it.
    ASKED = ("which points of the plane can the end-effector reach (the primary workspace)? "
             "Give its radii.",
             "which ones can it reach with every orientation φ (the secondary workspace)? Give "
             "its radii.")

    def _readout(self, l1: float, l2: float, l3: float) -> str:
        """The lengths, then each question's answers if shown (its question if not)."""
        head = html_table([("l1, l2, l3", listed((l1, l2, l3)))])
        if not self.revealed():  # the question as a whole, as before any answer is shown
            return head + question_html(
                "which points of the plane can the end-effector reach (the primary workspace), "
                "and which ones with every orientation φ (the secondary workspace)? Give their "
                "radii.")
        parts = [head]
        for k, (shown, asked) in enumerate(zip((self._primary_html, self._secondary_html),
                                               self.ASKED, strict=True)):
            parts.append(shown(l1, l2, l3) if self.revealed(k) else question_html(asked))
        return "".join(parts)

    def _primary_html(self, l1: float, l2: float, l3: float) -> str:
        primary = self.primary
        rows = [("primary [r1, R1]", interval(primary.r1, primary.R1)),
                ("primary shape", primary.region.describe()),
                ("hole", f"by link {primary.longest}" if primary.has_hole else "none")]
        return html_table(rows) + f"<p>Primary: {text(primary.reason)}.</p>"

    def _secondary_html(self, l1: float, l2: float, l3: float) -> str:
        primary, secondary = self.primary, self.secondary
        annulus, disk = secondary.pieces
        exam_r2, exam_R2 = l1 - l2 + l3, l1 + l2 - l3
        annuli = secondary.region.annuli
        exam_agrees = len(annuli) == 1 and np.allclose(
            annuli[0], (exam_r2, exam_R2), rtol=0, atol=tolerances.RADIUS_RTOL * (l1 + l2 + l3))

        def piece(p: answers.SecondaryPiece) -> str:
            return f"{interval(p.lo, p.hi)}: " + ("empty" if p.empty else "holds points")

        rows = [
            ("sub-arm [|l1 − l2|, l1 + l2]", interval(secondary.ra, secondary.Ra)),
            ("annulus piece", piece(annulus)),
            ("disk piece", piece(disk)),
            ("secondary", " ∪ ".join(interval(a, b) for a, b in annuli) if annuli else "none"),
            ("secondary shape", secondary.shape),
            ("secondary area", f"{formats.area(secondary.region.area)} of "
                               f"{formats.area(primary.region.area)}"),
            ("exam's [l1 − l2 + l3, l1 + l2 − l3]",
             f"{interval(exam_r2, exam_R2)}: " + ("agrees" if exam_agrees else "does not")),
        ]
        why = "".join(f"<li>{text(p.reason)}</li>" for p in secondary.pieces)
        color = " style='color:#b00'" if secondary.region.is_empty else ""
        return (html_table(rows) + f"<ul style='margin:0;padding-left:1.2em'>{why}</ul>"
                f"<p{color}>Secondary: {text(secondary.reason)}.</p>")

    def describe(self) -> list[str]:
        """The two panels in words: the arm's lengths, then each workspace's radii and shape if
        its question's answers are shown (what is asked if not)."""
        l1, l2, l3 = self.arm.lengths
        lines = [f"Link lengths l1, l2, l3 = {listed((l1, l2, l3))}."]
        if self.revealed(0):
            p = self.primary
            lines.append(f"Left panel: the primary workspace, {p.region.describe()} "
                         f"{answers.region_text(p.region)}, shaded; the arm drawn stretched "
                         f"(outer rim, {length(p.R1)}) and folded (inner rim, {length(p.r1)}).")
        else:
            lines.append("Left panel: the arm in one configuration; asked: which points can "
                         "the tip reach? (answers hidden)")
        if self.revealed(1):
            s = self.secondary
            pieces = "; ".join(f"the {name} piece {interval(p.lo, p.hi)} is "
                               + ("empty" if p.empty else "part of it")
                               for name, p in zip(("annulus", "disk"), s.pieces, strict=True))
            lines.append(f"Right panel: the secondary workspace, {s.shape}: "
                         f"{answers.region_text(s.region)}, shaded dark over the primary one; "
                         f"{pieces}; the sub-arm's annulus {interval(s.ra, s.Ra)} dashed, "
                         "and the arm on each rim of the secondary workspace with its wrist's "
                         "circle dotted.")
        else:
            lines.append("Right panel: the arm in one configuration; asked: which points can "
                         "the tip reach with every orientation φ? (answers hidden)")
        return lines

    # -- the worked solution -------------------------------------------------------------------
    def solution_html(self, k: int) -> str:
        from matplotlib.figure import Figure

        fig = Figure(figsize=(4.6, 4.6), layout="constrained")
        ax = fig.subplots()
        if k == 0:
            p = self.primary
            plotting.plot_primary_workspace(self.arm, ax)
            steps = [f"{p.formula}.", f"{p.reason[0].upper()}{p.reason[1:]}.",
                     f"Primary workspace: {p.region.describe()}, "
                     f"{answers.region_text(p.region)}."]
        else:
            s = self.secondary
            plotting.plot_secondary_workspace(self.arm, ax, wrist_circles=True)
            steps = [f"{s.construction}.", *(p.reason for p in s.pieces),
                     f"Secondary workspace: {s.shape}: {answers.region_text(s.region)} "
                     f"({s.reason})."]
        items = "".join(f"<li>{text(step)}</li>" for step in steps)
        return f"<ol>{items}</ol>{figure_html(fig, '420px')}"

    # -- presets -------------------------------------------------------------------------------
    def use_preset(self, name: str) -> None:
        """Set the three sliders to one of :data:`PRESETS` (a single redraw)."""
        self.set(**dict(zip(("l1", "l2", "l3"), PRESETS[name], strict=True)))

    def controls_box(self):
        """The sliders and a row of preset buttons (named by their shapes only while question
        2's answers are shown)."""
        import ipywidgets as widgets

        buttons = []
        for name, hidden_name in zip(PRESETS, PRESET_QUESTIONS, strict=True):
            button = widgets.Button(description=name if self.revealed(1) else hidden_name,
                                    tooltip="set the three link lengths to this arm's",
                                    layout=widgets.Layout(width="auto"))
            button.on_click(lambda _, name=name: self.use_preset(name))
            buttons.append(button)

            def rename(change, button=button, name=name, hidden_name=hidden_name):
                button.description = name if change["new"] else hidden_name

            self.reveal_buttons[1].observe(rename, names="value")
        return widgets.VBox([super().controls_box(), widgets.HBox(buttons)])


__all__ = ["PRESETS", "WorkspaceExplorer"]
