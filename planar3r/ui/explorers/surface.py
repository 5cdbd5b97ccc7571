"""Notebook 03, live: the manipulability surface ``H(q2, q3)``, its level curves and its maximum.

Left panel: ``H`` as a 3D surface on a coarse grid (41 x 41 nodes, every 9 deg: what the eye
needs), with the two maximisers dotted and the current ``(q2, q3)`` marked. Middle panel: the
level curves of ``H`` on the exam's grid (step 0.02 rad, 315 x 315 points), 30 levels evenly
spaced between 0 and ``H*``, coloured by ``H / H*``, the singular pairs crossed. Right panel: the
arm at ``q1 = 0`` in the current configuration, over the optimal one (dashed).

The bonus exercise's two questions, each with its own toggle: question 1, ``H`` plotted in 3D
(the surface, the level curves and where ``H`` vanishes,
:func:`planar3r.exam.answers.manipulability_surface`), and question 2, the global maximum,
read from that plot and refined (:func:`planar3r.exam.answers.max_manipulability`), which builds
on question 1.

A link-length slider re-runs :func:`planar3r.core.manipulability.max_manipulability` and, while
question 1's answers are shown (they are what it draws), recomputes ``H`` on both grids from
their 1-D axes (:func:`planar3r.core.manipulability.manipulability_grid`) and updates the level
curves and the surface in place (:func:`planar3r.plotting.set_level_curves`,
:func:`planar3r.plotting.set_surface`); hidden, they are brought up to date when revealed.
An arm far from size 1 is drawn as the package computes it: at size 1
(:func:`planar3r.core.kinematics.arm_scale`), the surface's ``H`` axis in units of the scale
squared (``H [2^1030 m²]`` for an arm of 1e155 m).

Drawing is done in the layers of :class:`planar3r.ui.live.Explorer`, so that a change redraws only
what it changed:

0. the decorations (axes, ticks, labels, the legend, the colour bar, the crosses on the
   surface): drawn by the first, full draw of the figure. They rarely change: colours and levels
   are fractions of ``H*``, and the limits of the ``H`` axis and of the arm's plane are round
   values kept while they are filled enough (:func:`planar3r.plotting.snap_limit`). When one
   does change, only that panel's axes are drawn again, over blanks of what they covered and
   will cover (:meth:`~planar3r.ui.layers.LayeredCanvas.redraw_axes`, 3D axes too);
1. what the lengths change (surface, level curves, maxima, optimal arm, ``H*`` in the title):
   drawn over a copy of layer 0 after a length change;
2. what the pose changes (markers, arm, ``H`` in the title): drawn over a copy of layer 1 after
   a pose change.

The layout is computed once, at the first draw, and then frozen: the constrained layout would
otherwise cost more than the whole recomputation at every full draw.

>>> from planar3r.ui.explorers.surface import SurfaceExplorer
>>> explorer = SurfaceExplorer(q_deg=(0, 180))
>>> "singular" in explorer.readout.value
True
"""

from __future__ import annotations

import time
from typing import Any, cast

import numpy as np
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.layout_engine import ConstrainedLayoutEngine

from ... import exam, plotting
from ...core import formats
from ...core.arm import Planar3R
from ...core.formats import length, listed, percentage, vector
from ...core.manipulability import (
    checked_grid_step,
    manipulability,
    manipulability_grid,
    singular_points_deg,
)
from ...exam import answers
from ..live import LIVE_DPI, Explorer, narrow_page
from ..sliders import angle_slider, length_sliders, refuse_renamed, triple, whole_keyword
from ..views import Question, Solution

#: Nodes per axis of the 3D surface: 41 covers [-180, 180] deg every 9 deg, with 0 and +-180
#: among the nodes, so the surface touches 0 at every singular pair. 40 x 40 = 1600 cells.
SURFACE_POINTS = 41

#: The most nodes per axis of the surface: 200 x 200 cells, which a live figure redraws on every
#: length step (one mesh, :class:`planar3r.plotting.surfaces.HeightField`: some 20 ms more per
#: step than the default's, here).
MAX_SURFACE_POINTS = 201

#: The finest step of the level curves' grid, rad: 2001 x 2001 points (32 MB of H), the most a
#: length step recomputes in about a second.
MIN_STEP = 2 * np.pi / 2000

#: Number of level curves, as in the exam's contour plot.
LEVELS = 30

#: The most level curves: more than a figure's pixels could tell apart.
MAX_LEVELS = 1000


class SurfaceExplorer(Explorer):
    """Sliders ``q2, q3`` (deg) and ``l1, l2, l3`` (m): ``H`` at the current configuration, the
    surface, its level curves and its maximum, live.

    Parameters
    ----------
    q_deg : (float, float)
        Initial ``(q2, q3)`` in deg (the sliders' unit), wrapped to (-180, 180].
    lengths : (float, float, float)
        Initial link lengths in m, positive and finite (any size); the exam's by default (a
        slider's range widens to hold it).
    surface_points : int
        Nodes per axis of the 3D surface, from 2 to :data:`MAX_SURFACE_POINTS` (odd, so that 0
        is a node).
    step : float
        Step of the level curves' grid in rad, from :data:`MIN_STEP` to pi.
    levels : int
        Number of level curves, from 1 to :data:`MAX_LEVELS`.
    show_answers : bool, optional
        Whether the answers are shown at first (default: not in app mode). The first
        releases' ``answers=`` (and ``q=``, ``V=``, ``A=``) work until planar3r 0.2.0, with a
        DeprecationWarning naming the new keyword (:func:`planar3r.ui.sliders.accepts_renamed`).

    Attributes
    ----------
    best : ManipulabilityMaximum
        The maximum of ``H`` for the current lengths.
    timings : dict of str to float
        Wall time (ms) of each piece of the last recomputation after a length change: ``grid``
        (both grids of ``H``), ``maximum``, ``level_curves``, ``surface`` (0 for those not
        recomputed: question 1's answer hidden).
    """

    #: A pose slider moves the markers and the arm (layer 2), a length slider layer 1 too.
    layers = {"q2": 2, "q3": 2, "l1": 1, "l2": 1, "l3": 1}

    figure_name = ("Figure: the surface H(q2, q3) (left), its level curves (middle) and the arm "
                   "(right), described in words below it")

    def __init__(self, q_deg=(60.0, 45.0), lengths=exam.LENGTHS,
                 surface_points: int = SURFACE_POINTS, step: float = exam.GRID_STEP,
                 levels: int = LEVELS, show_answers: bool | None = None,
                 **renamed) -> None:
        refuse_renamed(type(self).__name__, renamed)
        try:
            q2, q3 = (float(v) for v in q_deg)
        except (TypeError, ValueError):
            raise ValueError(f"q_deg must be 2 numbers (q2, q3) in deg, got {q_deg!r}") from None
        lengths = Planar3R(*triple("lengths", lengths, "m")).lengths
        points = whole_keyword("surface_points", surface_points, 2, MAX_SURFACE_POINTS,
                               "nodes per axis of the surface")
        self.surface_axis = np.linspace(-np.pi, np.pi, points)
        self.step = checked_grid_step(step)
        if self.step < MIN_STEP:
            raise ValueError(f"step must be in [{MIN_STEP:.6g}, pi] rad for a live figure (a grid "
                             f"of at most 2001 x 2001 points), got {step!r}")
        self.levels = whole_keyword("levels", levels, 1, MAX_LEVELS, "level curves")
        self.timings: dict[str, float] = {}
        self._lengths: tuple[float, float, float] | None = None
        self._surface_for: tuple[float, float, float] | None = None  # H drawn for these
        self._limits: tuple[float, float] | None = None
        self._z_label: str | None = None
        controls = {"q2": angle_slider("q2", q2), "q3": angle_slider("q3", q3)}
        controls |= length_sliders(lengths)
        # On a narrow page (a large SCALE) the panels take two rows: taller.
        super().__init__(controls, width=9.6, height=4.9 if narrow_page(9.6) else 3.4,
                         dpi=LIVE_DPI, show_answers=show_answers)

    # -- figure ------------------------------------------------------------------------------
    def build(self) -> None:
        fig = self.fig
        # room for the 3D axes' labels
        cast(ConstrainedLayoutEngine, fig.get_layout_engine()).set(wspace=0.12)
        if self.narrow:  # the surface and the map above, the arm and the legend below
            grid = fig.add_gridspec(2, 2, height_ratios=[1.25, 1.0])
            cells, key = (grid[0, 0], grid[0, 1], grid[1, 0]), fig.add_subplot(grid[1, 1])
            key.set_axis_off()
        else:
            grid = fig.add_gridspec(1, 3, width_ratios=[1.25, 1.1, 0.85])
            cells, key = (grid[0], grid[1], grid[2]), None
        self.ax_surface = fig.add_subplot(cells[0], projection="3d", computed_zorder=False)
        self.ax_map = fig.add_subplot(cells[1])
        self.ax_arm = fig.add_subplot(cells[2])
        self.norm = Normalize(0.0, 1.0)  # colours show H / H*, whatever the lengths
        d = np.degrees
        sing = singular_points_deg()  # the same pairs for every set of lengths
        qs = d(self.surface_axis)
        optimum: dict[str, Any] = {"marker": "o", "markeredgecolor": "white", "linestyle": "none"}
        current: dict[str, Any] = {"marker": "D", "color": "black", "markerfacecolor": "white",
                                   "markeredgewidth": 2, "markersize": 7, "linestyle": "none"}

        # Changing texts are plain Unicode (mathtext would be parsed anew at every change) and
        # titles sit at a fixed height (finding it costs a pass over the axes at every draw).
        ax = self.ax_surface
        # zorders as the layers are drawn, so that a saved picture (png()) looks the same.
        (surface_singular,) = ax.plot(sing[:, 0], sing[:, 1], np.zeros(len(sing)), "kx",
                                      markersize=6, markeredgewidth=2, zorder=1)  # under it
        self.surface = plotting.draw_surface(ax, qs, qs, np.zeros((len(qs), len(qs))),
                                             norm=self.norm, zorder=2)
        self.surface_optima = [ax.plot([0.0], [0.0], [0.0], color=c, zorder=3, **optimum)[0]
                               for c in plotting.OPTIMUM_COLORS]
        (self.surface_marker,) = ax.plot([0.0], [0.0], [0.0], zorder=4, **current)
        plotting.surface_axes(ax, 1.0)
        if self.narrow:  # larger tick labels: fewer of them
            ax.set_xticks([-180, 0, 180])
            ax.set_yticks([-180, 0, 180])
        self.surface_title = ax.set_title("H(q2, q3)", y=1.0)
        ax.tick_params(labelsize="small", pad=0)
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.labelpad = 0

        ax = self.ax_map
        self.curves = plotting.draw_level_curves(ax, [0, 1], [0, 1], np.zeros((2, 2)), [],
                                                 norm=self.norm, zorder=2.6)  # over the frame
        colorbar = fig.colorbar(ScalarMappable(self.norm, plotting.MANIPULABILITY_CMAP),
                                cax=ax.inset_axes((1.04, 0.0, 0.05, 1.0)), label="$H / H^*$")
        colorbar.set_ticks([0, 0.25, 0.5, 0.75, 1])
        (self.map_singular,) = ax.plot(sing[:, 0], sing[:, 1], "kx", markersize=7,
                                       markeredgewidth=2, clip_on=False, zorder=3,
                                       label="singular: $H = 0$")
        self.map_optima = [ax.plot([], [], color=c, markersize=7, zorder=3, **optimum,
                                   label="maxima $\\pm(q_2^*, q_3^*)$" if k == 0 else None)[0]
                           for k, c in enumerate(plotting.OPTIMUM_COLORS)]
        (self.map_marker,) = ax.plot([], [], label="current $(q_2, q_3)$", zorder=4, **current)
        plotting.manipulability_axes(ax, tick_step=180 if self.narrow else 90)
        ax.set_title(f"Level curves ({self.levels}) of $H$", y=1.0, pad=9)

        ax = self.ax_arm
        self.optimal_arm = plotting.draw_arm(ax, exam.ARM, [0.0, 0.0, 0.0],
                                             color=plotting.OPTIMUM_COLORS[0], linestyle="--",
                                             linewidth=1.5, markersize=3, label="optimal arm")
        self.arm_line = plotting.draw_arm(ax, exam.ARM, [0.0, 0.0, 0.0], markersize=5,
                                          label="arm at $(0, q_2, q_3)$")
        plotting.square_axes(ax, 1.0)
        self.h_text = ax.set_title("arm at q1 = 0\nH", fontsize="small", y=1.0)
        # One legend for the three panels, under them (on a narrow page, beside the arm), where
        # no moving artist goes, listing what is drawn.
        entries = [self.map_singular, self.map_optima[0], self.map_marker, self.optimal_arm,
                   self.arm_line]
        if key is None:
            self.legend = self.key(lambda shown: fig.legend(
                handles=shown, loc="outside lower center", ncols=5, fontsize="small",
                frameon=False, columnspacing=1.5), entries)
        else:
            self.legend = self.key(lambda shown, key=key: key.legend(
                handles=shown, loc="center", fontsize="small", frameon=False), entries)
        sep = "\n" if self.narrow else " "
        self.title(self.surface_title, "H(q2, q3)",
                   {1: lambda: f",{sep}H* = {formats.manipulability(self.best.value)}"})
        self.title(self.h_text, lambda: f"arm at q1 = 0\nH = {self._H_text(self.H)}",
                   {1: lambda: f" = {percentage(self.verdict.fraction)} of H*"})

        # In drawing order (the surface under its markers): layer 1, then layer 2.
        self.drawing.animate(self.surface, *self.surface_optima, self.surface_title,
                             self.curves, self.map_singular, *self.map_optima,
                             self.optimal_arm, layer=1)
        self.drawing.animate(self.surface_marker, self.map_marker, self.arm_line, self.h_text,
                             layer=2)
        # Question 1: H plotted, and where it vanishes; question 2: the maxima, the optimal arm.
        self.reveal.answer_artists(self.surface, self.curves, colorbar.ax, self.map_singular,
                                   surface_singular, self.surface_marker, question=0)
        self.reveal.answer_artists(*self.surface_optima, *self.map_optima, self.optimal_arm,
                                   question=1)

    def _set_lengths(self, lengths: tuple[float, float, float]) -> None:
        """Work done only when a link length changed: the maximum, the optimal arm and, if they
        must change, the limits; ``H`` on both grids, the level curves and the surface too
        while question 1's answers are shown (:meth:`_set_surface`)."""
        self._lengths = lengths
        self.arm = Planar3R(*lengths)
        # H and H* are those of the arm at size 1 times the scale squared (kinematics.arm_scale):
        # drawn so, in units of the scale squared, where nothing overflows or underflows.
        unit, scale, area = plotting.area_unit(lengths)
        t1 = time.perf_counter()
        self.answer = answers.max_manipulability(*lengths, step=self.step)
        self.best = self.answer.maximum
        self.surface_answer = answers.manipulability_surface(*lengths, step=self.step)
        h_star = answers.max_manipulability(*unit, step=self.step).value if scale != 1 \
            else self.best.value
        # links in ratios beyond floats (1e300 : 1): H is 0 everywhere, drawn on a unit scale
        self._h_star = h_star if h_star > 0 else 1.0
        t2 = time.perf_counter()
        old = self._limits or (None, None)
        limits = (plotting.snap_limit(1.05 * self._h_star, old[0]),
                  plotting.snap_limit(1.1 * sum(lengths), old[1]))
        self._limits = limits
        z_label = f"$H$ [{area}]"
        # The decorations of a panel whose limit changes are drawn again (layer 0), alone.
        changed = [ax for ax, new, was in zip((self.ax_surface, self.ax_arm), limits, old,
                                              strict=True) if new != was]
        if z_label != self._z_label and self.ax_surface not in changed:
            changed.append(self.ax_surface)
        before = self.drawing.axes_extents(changed)
        if limits[0] != old[0]:
            self.ax_surface.set_zlim(0.0, limits[0])
        if limits[1] != old[1]:
            self.ax_arm.set_xlim(-limits[1], limits[1])
            self.ax_arm.set_ylim(-limits[1], limits[1])
        if z_label != self._z_label:
            self.ax_surface.set_zlabel(z_label)
            self._z_label = z_label
        if changed:
            self.drawing.redraw_axes(changed, before)
        self.timings = {"grid": 0.0, "maximum": 1e3 * (t2 - t1), "level_curves": 0.0,
                        "surface": 0.0}
        d = np.degrees
        for k, (q2, q3) in enumerate(d(self.best.configurations)):
            self.surface_optima[k].set_data_3d([q2], [q3], [self._h_star])
            self.map_optima[k].set_data([q2], [q3])
        plotting.set_arm(self.optimal_arm, self.arm, [0.0, *self.best.configurations[0]])
        self._unit, self._scale = unit, scale

    def _set_surface(self) -> None:
        """``H`` on both grids from their 1-D axes, the level curves and the surface, for the
        current lengths: question 1's answer, computed only while it is shown (a length step
        with it hidden costs the maximum alone) and again when it is revealed."""
        t0 = time.perf_counter()
        q_map, H = manipulability_grid(*self._unit, self.step)
        qs = self.surface_axis
        H_surface = manipulability(*self._unit, qs[:, None], qs[None, :])
        t1 = time.perf_counter()
        d = np.degrees
        plotting.set_level_curves(self.curves, d(q_map), d(q_map), H.T / self._h_star,
                                  plotting.manipulability_levels(1.0, self.levels))
        t2 = time.perf_counter()
        plotting.set_surface(self.surface, d(qs), d(qs), H_surface.T)
        self.surface.set_array(np.asarray(self.surface.get_array()) / self._h_star)  # H / H*
        t3 = time.perf_counter()
        self.timings |= {"grid": 1e3 * (t1 - t0), "level_curves": 1e3 * (t2 - t1),
                         "surface": 1e3 * (t3 - t2)}
        self._surface_for = self._lengths

    def update(self, q2, q3, l1, l2, l3) -> None:
        lengths = (float(l1), float(l2), float(l3))
        if lengths != self._lengths:
            self._set_lengths(lengths)
        if self.reveal.shown(0) and self._surface_for != lengths:
            self._set_surface()
        q = np.radians([0.0, q2, q3])
        self.verdict = answers.configuration_verdict(*lengths, q[1], q[2], self.best.value)
        H = self.verdict.H
        plotting.set_arm(self.arm_line, self.arm, q)
        self.map_marker.set_data([float(q2)], [float(q3)])
        H_unit = float(manipulability(*self._unit, q[1], q[2]))
        self.surface_marker.set_data_3d([float(q2)], [float(q3)], [H_unit])
        self.q, self.H = q, H

    def _H_text(self, H: float) -> str:
        """``H`` in m², its round-off (of ``H*``, at a singular configuration) printed 0."""
        return formats.manipulability(H, scale=self.best.value)

    def givens(self):
        return [("(q2, q3)", vector(self.q[1:])), ("H = √det(J Jᵀ)", self._H_text(self.H)),
                ("ℓ", vector(self._lengths, length))]

    def scene(self):
        return [f"Link lengths {listed(self._lengths)}. Right: the arm at q1 = 0 in the current "
                f"(q2, q3) = {vector(self.q[1:])}, where H = {self._H_text(self.H)}."]

    # -- question 1: H in 3D ------------------------------------------------------------------
    def _surface_fields(self):
        return [("grid of H", self.surface_answer.size),
                ("H = 0 at (q2, q3)", self.surface_answer.pairs)]

    def _surface_sentences(self):
        return [f"{self.verdict.reason}."]  # "singular: ...", "regular: ...": the verdict first

    def _surface_words(self):
        n = len(self.surface_axis)
        return [f"Left: the surface H(q2, q3) over −180° to 180° ({n} × {n} nodes); middle: its "
                f"{self.levels} level curves on the exam's grid ({self.surface_answer.size}), "
                f"coloured by H / H*; the current (q2, q3) marked on both. "
                f"{answers.sentence(self.surface_answer.zeros)}"]

    def _surface_solution(self):
        fig = plotting.plot_manipulability(self.arm, self.step, self.levels, saddles=False,
                                           ridges=False, maxima=False)
        return Solution(self.surface_answer.steps, fig)

    # -- question 2: the global maximum -------------------------------------------------------
    def _maximum_fields(self):
        best = self.answer
        rows = [("H / H*", percentage(self.verdict.fraction)),
                ("H* (refined)", formats.manipulability(best.value)),
                ("", f"± {best.accuracy_bound}"),
                ("maximisers (q2*, q3*)", vector(best.configurations[0])),
                ("", vector(best.configurations[1])),
                (f"grid max ({formats.radians(self.step)})",
                 f"{formats.manipulability(best.grid_value)} at "
                 f"{vector(best.grid_configuration)}")]
        if best.equal_links:
            rows.append(("equal links: H*/ℓ²",
                         formats.manipulability(best.per_square, unit=False)))
        return rows

    def _maximum_sentences(self):
        scaling = self.answer.scaling
        return [answers.sentence(scaling)] if scaling else []

    def _maximum_words(self):
        best = self.answer
        first, second = (vector(c) for c in best.configurations)
        return [f"Marked too: the two maxima, H* = {formats.manipulability(best.value)} at "
                f"(q2*, q3*) = {first} and {second}; here H is "
                f"{percentage(self.verdict.fraction)} of H*; the optimal arm is drawn dashed."]

    def _maximum_solution(self):
        return Solution(self.answer.steps, plotting.plot_manipulability(self.arm))

    views = (
        Question("Question 1 — H in 3D",
                 prompt="what does H(q2, q3) look like over the whole square of (q2, q3)? "
                        "Where is it zero?",
                 fields=_surface_fields, sentences=_surface_sentences, words=_surface_words,
                 solution=_surface_solution),
        Question("Question 2 — the global maximum",
                 prompt="which configuration (q2*, q3*) makes H largest, and what is its value "
                        "H*? How many such configurations are there?",
                 fields=_maximum_fields, sentences=_maximum_sentences, words=_maximum_words,
                 solution=_maximum_solution, presupposes=(0,)),
    )
