"""Notebook 03, live: the manipulability surface ``H(q2, q3)``, its level curves and its maximum.

Left panel: ``H`` as a 3D surface on a coarse grid (41 x 41 nodes, every 9 deg: what the eye
needs), with the two maximisers dotted and the current ``(q2, q3)`` marked. Middle panel: the
level curves of ``H`` on the exam's grid (step 0.02 rad, 315 x 315 points), 30 levels evenly
spaced between 0 and ``H*``, coloured by ``H / H*``, the singular pairs crossed. Right panel: the
arm at ``q1 = 0`` in the current configuration, over the optimal one (dashed).

A link-length slider recomputes ``H`` on both grids from their 1-D axes
(:func:`planar3r.core.manipulability.manipulability_grid`), re-runs
:func:`planar3r.core.manipulability.max_manipulability` and updates the level curves and the surface
in place (:func:`planar3r.plotting.set_level_curves`, :func:`planar3r.plotting.set_surface`).

Drawing is done in the layers of :class:`planar3r.ui.live.Explorer`, so that a change redraws only
what it changed:

0. the decorations (axes, ticks, labels, the legend, the colour bar, the crosses on the
   surface): drawn by the first, full draw of the figure. They rarely change: colours and levels
   are fractions of ``H*``, and the limits of the ``H`` axis and of the arm's plane are round
   values kept while they are filled enough (:func:`planar3r.plotting.snap_limit`). When one
   does change, only that panel's axes are drawn again, over blanks of what they covered and
   will cover (:meth:`~planar3r.ui.live.Explorer.redraw_axes`, 3D axes too);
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

import numpy as np
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize

from ... import exam, plotting
from ...core import formats, tolerances
from ...core.arm import Planar3R
from ...core.formats import length, listed, percentage, vector
from ...core.manipulability import (
    manipulability,
    manipulability_grid,
    max_manipulability,
    singular_points_deg,
)
from ...exam import answers
from .. import live

#: Nodes per axis of the 3D surface: 41 covers [-180, 180] deg every 9 deg, with 0 and +-180
#: among the nodes, so the surface touches 0 at every singular pair. 40 x 40 = 1600 polygons.
SURFACE_POINTS = 41

#: Number of level curves, as in the exam's contour plot.
LEVELS = 30

def _equal(lengths) -> bool:
    return max(lengths) - min(lengths) <= tolerances.EQUAL_LENGTHS_RTOL * max(lengths)


class SurfaceExplorer(live.Explorer):
    """Sliders ``q2, q3`` (deg) and ``l1, l2, l3`` (m): ``H`` at the current configuration, the
    surface, its level curves and its maximum, live.

    Parameters
    ----------
    q_deg : (float, float)
        Initial ``(q2, q3)`` in deg (the sliders' unit), wrapped to (-180, 180].
    lengths : (float, float, float)
        Initial link lengths in m; the exam's by default (a slider's range widens to hold it).
    surface_points : int
        Nodes per axis of the 3D surface (odd, so that 0 is a node).
    step : float
        Step of the level curves' grid in rad.
    levels : int
        Number of level curves.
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
        (both grids of ``H``), ``maximum``, ``level_curves``, ``surface``.
    """

    #: A pose slider moves the markers and the arm (layer 2), a length slider layer 1 too.
    layers = {"q2": 2, "q3": 2, "l1": 1, "l2": 1, "l3": 1}

    questions = ("Bonus question — the maximum of H",)

    figure_name = ("Figure: the surface H(q2, q3) (left), its level curves (middle) and the arm "
                   "(right), described in words below it")

    def __init__(self, q_deg=(60.0, 45.0), lengths=exam.LENGTHS,
                 surface_points: int = SURFACE_POINTS, step: float = exam.GRID_STEP,
                 levels: int = LEVELS, show_answers: bool | None = None,
                 **renamed) -> None:
        live.refuse_renamed(type(self).__name__, renamed)
        try:
            q2, q3 = (float(v) for v in q_deg)
        except (TypeError, ValueError):
            raise ValueError(f"q_deg must be 2 numbers (q2, q3) in deg, got {q_deg!r}") from None
        lengths = Planar3R(*live.triple("lengths", lengths, "m")).lengths
        self.surface_axis = np.linspace(-np.pi, np.pi, int(surface_points))
        self.step = float(step)
        self.levels = int(levels)
        self.timings: dict[str, float] = {}
        self._lengths = None
        self._limits = None
        controls = {"q2": live.angle_slider("q2", q2), "q3": live.angle_slider("q3", q3)}
        controls |= live.length_sliders(lengths)
        super().__init__(controls, width=9.6, height=3.4, dpi=live.LIVE_DPI,
                         show_answers=show_answers)
        # The first draw (in super().__init__) ran the constrained layout; keep its positions.
        self.fig.set_layout_engine("none")

    # -- figure ------------------------------------------------------------------------------
    def build(self) -> None:
        fig = self.fig
        fig.get_layout_engine().set(wspace=0.12)  # room for the 3D axes' labels
        grid = fig.add_gridspec(1, 3, width_ratios=[1.25, 1.1, 0.85])
        self.ax_surface = fig.add_subplot(grid[0], projection="3d", computed_zorder=False)
        self.ax_map = fig.add_subplot(grid[1])
        self.ax_arm = fig.add_subplot(grid[2])
        self.norm = Normalize(0.0, 1.0)  # colours show H / H*, whatever the lengths
        d = np.degrees
        sing = singular_points_deg()  # the same pairs for every set of lengths
        qs = d(self.surface_axis)
        optimum = {"marker": "o", "markeredgecolor": "white", "linestyle": "none"}
        current = {"marker": "D", "color": "black", "markerfacecolor": "white",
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
        self.surface_title = ax.set_title("H(q2, q3)", y=1.0)
        ax.tick_params(labelsize="small", pad=0)
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.labelpad = 0

        ax = self.ax_map
        self.curves = plotting.draw_level_curves(ax, [0, 1], [0, 1], np.zeros((2, 2)), [],
                                                 norm=self.norm, zorder=2.6)  # over the frame
        colorbar = fig.colorbar(ScalarMappable(self.norm, plotting.MANIPULABILITY_CMAP),
                                cax=ax.inset_axes([1.04, 0.0, 0.05, 1.0]), label="$H / H^*$")
        colorbar.set_ticks([0, 0.25, 0.5, 0.75, 1])
        (self.map_singular,) = ax.plot(sing[:, 0], sing[:, 1], "kx", markersize=7,
                                       markeredgewidth=2, clip_on=False, zorder=3,
                                       label="singular: $H = 0$")
        self.map_optima = [ax.plot([], [], color=c, markersize=7, zorder=3, **optimum,
                                   label="maxima $\\pm(q_2^*, q_3^*)$" if k == 0 else None)[0]
                           for k, c in enumerate(plotting.OPTIMUM_COLORS)]
        (self.map_marker,) = ax.plot([], [], label="current $(q_2, q_3)$", zorder=4, **current)
        plotting.manipulability_axes(ax)
        ax.set_title(f"Level curves ({self.levels}) of $H$", y=1.0, pad=9)

        ax = self.ax_arm
        self.optimal_arm = plotting.draw_arm(ax, exam.ARM, [0.0, 0.0, 0.0],
                                             color=plotting.OPTIMUM_COLORS[0], linestyle="--",
                                             linewidth=1.5, markersize=3, label="optimal arm")
        self.arm_line = plotting.draw_arm(ax, exam.ARM, [0.0, 0.0, 0.0], markersize=5,
                                          label="arm at $(0, q_2, q_3)$")
        plotting.square_axes(ax, 1.0)
        self.h_text = ax.set_title("arm at q1 = 0\nH", fontsize="small", y=1.0)
        # One legend for the three panels, under them, where no moving artist goes.
        self.legend = fig.legend(loc="outside lower center", ncols=5, fontsize="small",
                                 frameon=False, columnspacing=1.5)

        # In drawing order (the surface under its markers): layer 1, then layer 2.
        self.animate(self.surface, *self.surface_optima, self.surface_title, self.curves,
                     self.map_singular, *self.map_optima, self.optimal_arm, layer=1)
        self.animate(self.surface_marker, self.map_marker, self.arm_line, self.h_text, layer=2)
        # What answers the bonus question: the maxima, the optimal arm (and the zeros).
        self.answer_artists(*self.surface_optima, *self.map_optima, self.optimal_arm,
                            self.map_singular, surface_singular, self.legend)

    def _set_lengths(self, lengths: tuple[float, float, float]) -> None:
        """Work done only when a link length changed: both grids of H, the maximum, the level
        curves, the surface, the optimal arm and, if they must change, the limits."""
        self._lengths = lengths
        self.arm = Planar3R(*lengths)
        t0 = time.perf_counter()
        q_map, H = manipulability_grid(*lengths, self.step)
        qs = self.surface_axis
        H_surface = manipulability(*lengths, qs[:, None], qs[None, :])
        t1 = time.perf_counter()
        self.best = best = max_manipulability(*lengths, step=self.step)
        t2 = time.perf_counter()
        h_star = best.value
        d = np.degrees
        plotting.set_level_curves(self.curves, d(q_map), d(q_map), H.T / h_star,
                                  plotting.manipulability_levels(1.0, self.levels))
        t3 = time.perf_counter()
        old = self._limits or (None, None)
        limits = (plotting.snap_limit(1.05 * h_star, old[0]),
                  plotting.snap_limit(1.1 * sum(lengths), old[1]))
        self._limits = limits
        # The decorations of a panel whose limit changes are drawn again (layer 0), alone.
        changed = [ax for ax, new, was in zip((self.ax_surface, self.ax_arm), limits, old,
                                              strict=True) if new != was]
        before = self.axes_extents(changed)
        if limits[0] != old[0]:
            self.ax_surface.set_zlim(0.0, limits[0])
        if limits[1] != old[1]:
            self.ax_arm.set_xlim(-limits[1], limits[1])
            self.ax_arm.set_ylim(-limits[1], limits[1])
        if changed:
            self.redraw_axes(changed, before)
        plotting.set_surface(self.surface, d(qs), d(qs), H_surface.T)
        self.surface.set_array(self.surface.get_array() / h_star)  # colour: H / H*
        t4 = time.perf_counter()
        self.timings = {"grid": 1e3 * (t1 - t0), "maximum": 1e3 * (t2 - t1),
                        "level_curves": 1e3 * (t3 - t2), "surface": 1e3 * (t4 - t3)}
        for k, (q2, q3) in enumerate(d(best.configurations)):
            self.surface_optima[k].set_data_3d([q2], [q3], [h_star])
            self.map_optima[k].set_data([q2], [q3])
        plotting.set_arm(self.optimal_arm, self.arm, [0.0, *best.configurations[0]])
        self._h_star_title = f"H(q2, q3), H* = {formats.manipulability(h_star)}"

    def update(self, q2, q3, l1, l2, l3) -> str:
        lengths = (float(l1), float(l2), float(l3))
        if lengths != self._lengths:
            self._set_lengths(lengths)
        q = np.radians([0.0, q2, q3])
        H = float(self.arm.manipulability(q[1], q[2]))
        plotting.set_arm(self.arm_line, self.arm, q)
        self.map_marker.set_data([float(q2)], [float(q3)])
        self.surface_marker.set_data_3d([float(q2)], [float(q3)], [H])
        fraction = H / self.best.value
        self.q, self.H = q, H
        if not self.revealed(0):
            self.surface_title.set_text("H(q2, q3): where is it largest?")
            self.h_text.set_text(f"arm at q1 = 0\nH = {self._H_text(H)}")
            return self._question(q, H)
        self.surface_title.set_text(self._h_star_title)
        self.h_text.set_text(f"arm at q1 = 0\nH = {self._H_text(H)} = {percentage(fraction)} of "
                             "H*")
        return self._readout(q, H, fraction)

    def _H_text(self, H: float) -> str:
        """``H`` in m², its round-off (of ``H*``, at a singular configuration) printed 0."""
        return formats.manipulability(H, scale=self.best.value)

    def _question(self, q, H: float) -> str:
        rows = [("(q2, q3)", vector(q[1:])),
                ("H = √det(J Jᵀ)", self._H_text(H)),
                ("ℓ", vector(self._lengths, length))]
        return live.html_table(rows) + live.question_html(
            "which configuration (q2*, q3*) makes H largest, and what is its value H*? How many "
            "such configurations are there?")

    def _readout(self, q, H: float, fraction: float) -> str:
        best, lengths = answers.MaxManipulability(self.best, self.step), self._lengths
        rows = [
            ("(q2, q3)", vector(q[1:])),
            ("H = √det(J Jᵀ)", self._H_text(H)),
            ("H / H*", percentage(fraction)),
            ("H* (refined)", formats.manipulability(best.value)),
            ("", f"± {best.accuracy_bound}"),
            ("maximisers (q2*, q3*)", vector(best.configurations[0])),
            ("", vector(best.configurations[1])),
            (f"grid max ({formats.radians(self.step)})",
             f"{formats.manipulability(best.grid_value)} at {vector(best.grid_configuration)}"),
            ("ℓ", vector(lengths, length)),
        ]
        per_square = formats.manipulability(best.value / lengths[0] ** 2, unit=False)  # H* / ℓ²
        if _equal(lengths):
            rows.append(("equal links: H*/ℓ²", per_square))
        table = live.html_table(rows)
        if fraction < tolerances.SINGULAR_FRACTION:
            singular = answers.nearest_singular(q[1], q[2])
            note = (f"<p><b style='color:#c00'>singular</b>: H = 0, "
                    f"{live.text(singular.reason)}.<br>"
                    f"Here {answers.SINGULAR_REASON}.</p>")
        elif fraction >= 1 - tolerances.AT_MAXIMUM_RTOL:
            note = "<p><b>at the maximum</b>, to the sliders' 1° resolution.</p>"
        else:
            note = ("<p>regular: J has rank 2. Colours and level curves show H / H*; "
                    "H is the same for every q1.</p>")
        if _equal(lengths):
            note += ("<p>Equal links: the maximisers do not depend on ℓ and H* = "
                     f"{per_square} ℓ².</p>")
        return table + note

    def describe(self) -> list[str]:
        """The three panels in words: the current configuration and its H, and, with the
        answers shown, the maximum H* and its two maximisers."""
        q, H = self.q, self.H
        lines = [f"Link lengths {listed(self._lengths)}. Left: the surface H(q2, q3) over −180° "
                 f"to 180°; middle: its level curves; right: the arm at q1 = 0. The current "
                 f"(q2, q3) = {vector(q[1:])}, where H = {self._H_text(H)}, is marked on both "
                 "maps."]
        if self.revealed(0):
            best = self.best
            first, second = (vector(c) for c in best.configurations)
            lines.append(f"Marked too: the two maxima, H* = {formats.manipulability(best.value)} "
                         f"at (q2*, q3*) = {first} and {second}; here H is "
                         f"{percentage(H / best.value)} of H*; the optimal arm is drawn dashed "
                         "and the singular pairs (H = 0) crossed.")
        else:
            lines.append("Asked: where is H largest, and how large? (answers hidden)")
        return lines

    # -- the worked solution -------------------------------------------------------------------
    def solution_html(self, k: int) -> str:
        best = answers.MaxManipulability(self.best, self.step)
        fig = plotting.plot_manipulability(self.arm)
        steps = best.steps
        items = "".join(f"<li>{live.text(step)}</li>" for step in steps)
        return f"<ol>{items}</ol>{live.figure_html(fig, '720px')}"
