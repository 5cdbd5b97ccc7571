"""Notebook 01, live: link-length sliders redraw the primary and secondary workspaces.

Left panel: the primary workspace with the arm stretched (outer rim) and folded (inner rim).
Right panel: the secondary workspace over the primary, the two-link sub-arm's annulus dashed,
and the arm on each rim of the secondary workspace with the circle of its wrist positions dotted.
Each question's view (:attr:`WorkspaceExplorer.views`) formats the answer objects of
:mod:`planar3r.exam.answers` (the radii, the two candidate pieces of the secondary workspace with
the condition that decides each, the shape), so an empty secondary workspace is explained rather
than just drawn empty. Question 2 builds on question 1 (the secondary workspace is drawn over
the primary one): revealing it shows both. With a question's answers hidden its panel shows only
the arm, and the readout asks it.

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

import textwrap

import numpy as np

from ... import exam, plotting
from ...core import formats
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
from ..live import LIVE_DPI, Explorer
from ..sliders import length_slider, positive_keyword, refuse_renamed, triple
from ..views import Question, Solution, stand_in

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
        Initial link lengths in m (default: the exam's ``(1, 0.5, 0.25)``), positive and finite:
        any size, as the package computes (an arm of 1e155 m or 1e-300 m draws).
    max_length : float
        Largest length a slider offers, m, positive and finite (raised to the longest initial
        length if needed). The axes are fixed once to the reach ``3 * max_length``, so nothing
        jumps while sliding.
    step : float
        Slider step and smallest length, m, positive and finite (lowered to the shortest initial
        length if needed).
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

    figure_name = ("Figure: the primary workspace (left) and the secondary workspace (right) of "
                   "the arm, described in words below it")

    def __init__(self, lengths=exam.LENGTHS, max_length: float = 1.0, step: float = 0.05,
                 show_answers: bool | None = None, width: float = 8.0, height: float = 4.6,
                 dpi: float = LIVE_DPI, **renamed) -> None:
        refuse_renamed(type(self).__name__, renamed)
        self.arm = Planar3R(*triple("lengths", lengths, "m"))  # validates the lengths
        step = positive_keyword("step", step, "m")
        self.max_length = max(positive_keyword("max_length", max_length, "m"),
                              *self.arm.lengths)
        step = min(step, *self.arm.lengths)
        controls = {name: length_slider(name, value, low=step, high=self.max_length, step=step)
                    for name, value in zip(("l1", "l2", "l3"), self.arm.lengths, strict=True)}
        super().__init__(controls, width=width, height=height, dpi=dpi,
                         show_answers=show_answers)

    # -- drawing once --------------------------------------------------------------------------
    def build(self) -> None:
        self.ax_primary, self.ax_secondary = self.fig.subplots(1, 2)
        reach = 3 * self.max_length
        empty = Region(())
        ax = self.ax_primary
        square_axes(ax, reach)
        self.primary_patch = draw_region(ax, empty, label="primary workspace")
        self.stretched = draw_arm(ax, self.arm, [0.0, 0.0, 0.0], label="stretched: outer rim")
        self.folded = draw_arm(ax, self.arm, [0.0, 0.0, 0.0], color="#E69F00",
                               linestyle="--", label="folded: inner rim")

        ax = self.ax_secondary
        square_axes(ax, reach)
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
        # The secondary workspace's reason, on the panel, when it is empty.
        self.empty_note = ax.text(0.5, 0.97, "", transform=ax.transAxes, ha="center", va="top",
                                  fontsize="small", color="#D55E00",
                                  bbox={"facecolor": "white", "edgecolor": "#D55E00"})
        # While a question's answers are hidden: the arm in some configuration, and a note.
        self.samples = [draw_arm(axis, self.arm, _SAMPLE_Q, color="0.35", linewidth=2,
                                 markersize=4) for axis in (self.ax_primary, self.ax_secondary)]
        # On a narrow page (a large SCALE) the titles take two lines, the legend two columns:
        # the panels keep their room.
        self._title_sep = "\n" if self.narrow else " "
        self.question_notes = [
            axis.text(0.5, 0.97, stand_in(question), transform=axis.transAxes, ha="center",
                      va="top", fontsize="small", bbox={"facecolor": "white", "edgecolor": "0.5"})
            for axis, question in zip((self.ax_primary, self.ax_secondary), self.views,
                                      strict=True)]
        # One legend below both panels, outside the axes, listing what is drawn: part of the
        # cached background, and no workspace, however large, can cover it.
        handles = [self.primary_patch, self.stretched, self.folded, self.secondary_patch,
                   self.aux_circles[0], self.rim_arms[0], self.wrist_circles[0]]
        self.legend = self.key(lambda shown: self.fig.legend(
            handles=shown, loc="outside lower center", ncols=2 if self.narrow else 4,
            fontsize="small"), handles)
        sep = self._title_sep
        self.title(self.ax_primary.title, "Primary workspace:",
                   {0: lambda: f"{sep}{interval(self.primary.r1, self.primary.R1)}"}, f"{sep}?")
        self.title(self.ax_secondary.title, "Secondary workspace:",
                   {1: lambda: f"{sep}{self.secondary.shape}"}, f"{sep}?")
        self.drawing.animate(self.primary_patch, self.stretched, self.folded,
                             self.primary_shadow, self.secondary_patch, *self.aux_circles,
                             *self.rim_arms, *self.wrist_circles, self.empty_note,
                             *self.samples, *self.question_notes, self.ax_primary.title,
                             self.ax_secondary.title)
        # Question 1's answers on the left panel, question 2's on the right one.
        self.reveal.answer_artists(self.primary_patch, self.stretched, self.folded, question=0)
        self.reveal.answer_artists(self.primary_shadow, self.secondary_patch, *self.aux_circles,
                                   *self.rim_arms, *self.wrist_circles, self.empty_note,
                                   question=1)
        for k in (0, 1):
            self.reveal.question_artists(self.samples[k], self.question_notes[k], question=k)

    # -- moving in place -----------------------------------------------------------------------
    def update(self, l1: float, l2: float, l3: float) -> None:
        arm = self.arm = Planar3R(l1, l2, l3)
        self.primary = answers.primary_workspace(l1, l2, l3)
        self.secondary = answers.secondary_workspace(l1, l2, l3)
        self.auxiliary = arm.auxiliary_workspace()
        for line in self.samples:
            set_arm(line, arm, _SAMPLE_Q)
        primary_path = region_path(self.primary.region)
        self.primary_patch.set_path(primary_path)
        set_arm(self.stretched, arm, [0.0, 0.0, 0.0])
        set_arm(self.folded, arm, arm.innermost_configuration())
        self.primary_shadow.set_path(primary_path)
        self.secondary_patch.set_path(region_path(self.secondary.region))
        for line, radius in zip(self.aux_circles, (self.secondary.ra, self.secondary.Ra),
                                strict=True):
            line.set_data(*circle_xy(radius))
        poses = arm.secondary_rim_configurations()
        for k, (line, circle) in enumerate(zip(self.rim_arms, self.wrist_circles, strict=True)):
            if k < len(poses):
                set_arm(line, arm, poses[k].q)
                circle.set_data(*circle_xy(l3, arm.fk(poses[k].q)[:2]))
            else:
                line.set_data([], [])
                circle.set_data([], [])
        empty = self.secondary.region.is_empty
        self.empty_note.set_text(textwrap.fill(self.secondary.reason, 34) if empty else "")

    def givens(self):
        return [("l1, l2, l3", listed(self.arm.lengths))]

    def scene(self):
        return [f"Link lengths l1, l2, l3 = {listed(self.arm.lengths)}. Left panel: the primary "
                "workspace's plane, right panel: the secondary workspace's; a panel whose "
                "question's answers are hidden shows the arm in one configuration."]

    # -- question 1: the primary workspace ------------------------------------------------------
    def _primary_fields(self):
        p = self.primary
        return [("primary [r1, R1]", interval(p.r1, p.R1)),
                ("primary shape", p.region.describe()),
                ("hole", p.hole)]

    def _primary_sentences(self):
        return [answers.sentence(self.primary.reason)]

    def _primary_words(self):
        p = self.primary
        return [f"Left panel: the {p.summary}, shaded; the arm drawn stretched (outer rim, "
                f"{length(p.R1)}) and folded (inner rim, {length(p.r1)})."]

    def _primary_solution(self):
        from matplotlib.figure import Figure

        p = self.primary
        fig = Figure(figsize=(4.6, 4.6), layout="constrained")
        plotting.plot_primary_workspace(self.arm, fig.subplots())
        return Solution(tuple(answers.sentence(s) for s in (p.formula, p.reason, p.summary)),
                        fig)

    # -- question 2: the secondary workspace ----------------------------------------------------
    def _secondary_fields(self):
        p, s = self.primary, self.secondary
        annulus, disk = s.pieces
        return [("sub-arm [|l1 − l2|, l1 + l2]", interval(s.ra, s.Ra)),
                ("annulus piece", annulus.status),
                ("disk piece", disk.status),
                ("secondary", s.union),
                ("secondary shape", s.shape),
                ("secondary area", f"{formats.area(s.region.area)} of "
                                   f"{formats.area(p.region.area)}"),
                ("exam's formula", s.exam_formula)]

    def _secondary_sentences(self):
        s = self.secondary
        return [*(piece.reason for piece in s.pieces), answers.sentence(s.reason)]

    def _secondary_words(self):
        s = self.secondary
        pieces = "; ".join(f"the {p.piece} piece {p.status}" for p in s.pieces)
        return [f"Right panel: the {s.summary}, shaded dark over the primary one; {pieces}; "
                f"the sub-arm's annulus {interval(s.ra, s.Ra)} dashed, and the arm on each "
                "rim of the secondary workspace with its wrist's circle dotted."]

    def _secondary_solution(self):
        from matplotlib.figure import Figure

        s = self.secondary
        fig = Figure(figsize=(4.6, 4.6), layout="constrained")
        plotting.plot_secondary_workspace(self.arm, fig.subplots(), wrist_circles=True)
        steps = (answers.sentence(s.construction), *(p.reason for p in s.pieces),
                 answers.sentence(s.summary))
        return Solution(steps, fig)

    views = (
        Question("Question 1 — the primary workspace",
                 prompt="which points of the plane can the end-effector reach (the primary "
                        "workspace)? Give its radii.",
                 fields=_primary_fields, sentences=_primary_sentences, words=_primary_words,
                 solution=_primary_solution),
        Question("Question 2 — the secondary workspace",
                 prompt="which ones can it reach with every orientation φ (the secondary "
                        "workspace)? Give its radii.",
                 fields=_secondary_fields, sentences=_secondary_sentences,
                 words=_secondary_words, solution=_secondary_solution, presupposes=(0,)),
    )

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
            button = widgets.Button(description=name if self.reveal.shown(1) else hidden_name,
                                    tooltip="set the three link lengths to this arm's",
                                    layout=widgets.Layout(width="auto"))
            button.on_click(lambda _, name=name: self.use_preset(name))
            buttons.append(button)

            def rename(change, button=button, name=name, hidden_name=hidden_name):
                button.description = name if self.reveal.shown(1) else hidden_name

            for toggle in self.reveal_buttons:
                toggle.observe(rename, names="value")
        return widgets.VBox([super().controls_box(), widgets.HBox(buttons)])


__all__ = ["PRESETS", "WorkspaceExplorer"]
