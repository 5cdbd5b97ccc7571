"""Notebook 02, live: joint sliders move the arm and its velocity manipulability ellipse.

Left panel: the arm in the plane ``(x0, y0)``, the ellipse ``{J qd : |qd| <= 1 rad/s}`` drawn
around the tip (scaled to fit) and the line through the base and the tip, dashed. Right panel:
``H(q2, q3) / H*`` (``H*`` its maximum) as a colour map with the singular configurations marked
and a marker at the current ``(q2, q3)``. At a singularity every joint lies on the dashed line.
Question 3's view shows the ellipse, the map and whether the configuration is singular
(:func:`planar3r.exam.answers.configuration_verdict`); question 4's, ``H`` and eq. (1), the sum
of squares that does not depend on ``q1`` (:func:`planar3r.exam.answers.singularities`).

Every slider change is blitted, in two layers (:class:`planar3r.ui.live.Explorer`): the map
(layer 1) changes only with the lengths, the arm, ellipse and marker (layer 2) with every slider.
A length change that needs a wider or narrower view of the arm draws the arm's axes again (not
the whole figure): the view's half-width snaps to round values (:func:`view_half_width`), so
that happens rarely, and the map is normalised by ``H*`` so that its colour bar never changes.

>>> from planar3r.ui.explorers.singularities import SingularityExplorer
>>> explorer = SingularityExplorer(q_deg=(30, 0, 0))
>>> "singular" in explorer.readout.value
True
"""

from __future__ import annotations

import numpy as np
from matplotlib import colormaps

from ... import exam, plotting
from ...core import formats
from ...core.arm import Planar3R
from ...core.formats import length, listed, manipulability, percentage, speed, vector
from ...core.manipulability import manipulability_grid, singular_points_deg, velocity_ellipse
from ...exam import answers
from ..live import LIVE_DPI, Explorer, narrow_page
from ..sliders import angle_slider, length_sliders, positive_keyword, refuse_renamed, triple
from ..views import Question, Solution, stand_in

#: Default drawing scale of the ellipse, in m of plot per m/s of tip speed (i.e. the tip's
#: displacement in 0.3 s): the stretched exam arm's 1.92 m/s long axis becomes 0.58 m.
ELLIPSE_SCALE = 0.3

#: Step of the H map in the right panel, in rad (2 deg: 181 x 181 cells, cheap to recompute).
MAP_STEP = np.radians(2.0)


def view_half_width(lengths) -> float:
    """Half-width (m) of the arm panel for link lengths ``lengths``: ``1.1 (l1 + l2 + l3)``
    rounded up to a round value (:func:`planar3r.plotting.round_up`), so that the view changes
    only every few steps of a length slider.

    >>> view_half_width((1, 0.5, 0.25))
    2.0
    """
    return plotting.round_up(1.1 * float(sum(lengths)))


class SingularityExplorer(Explorer):
    """Sliders ``q1, q2, q3`` (deg) and ``l1, l2, l3`` (m): the arm, its velocity ellipse and
    ``H``, live.

    Parameters
    ----------
    q_deg : (float, float, float)
        Initial joint angles in deg (the sliders' unit), wrapped to (-180, 180].
    lengths : (float, float, float)
        Initial link lengths in m, positive and finite (any size: an arm of 1e-300 m draws);
        the exam's by default.
    ellipse_scale : float
        Drawing scale of the ellipse, m of plot per m/s of tip speed: positive and finite.
    show_answers : bool, optional
        Whether the answers are shown at first (default: not in app mode). The first
        releases' ``answers=`` (and ``q=``, ``V=``, ``A=``) work until planar3r 0.2.0, with a
        DeprecationWarning naming the new keyword (:func:`planar3r.ui.sliders.accepts_renamed`).
    """

    #: A pose slider moves the pose artists (layer 2); a length slider the map too (layer 1).
    layers = {"q1": 2, "q2": 2, "q3": 2, "l1": 1, "l2": 1, "l3": 1}

    figure_name = ("Figure: the arm with its velocity ellipse (left) and the map of H over "
                   "(q2, q3) (right), described in words below it")

    def __init__(self, q_deg=(30.0, 90.0, 0.0), lengths=exam.LENGTHS,
                 ellipse_scale: float = ELLIPSE_SCALE, show_answers: bool | None = None,
                 **renamed) -> None:
        refuse_renamed(type(self).__name__, renamed)
        q_deg = triple("q_deg", q_deg, "deg")
        lengths = Planar3R(*triple("lengths", lengths, "m")).lengths
        self.ellipse_scale = positive_keyword("ellipse_scale", ellipse_scale, "m per m/s")
        self._lengths: tuple[float, float, float] | None = None
        self._view: float | None = None
        controls = {f"q{i + 1}": angle_slider(f"q{i + 1}", v) for i, v in enumerate(q_deg)}
        controls |= length_sliders(lengths)
        # On a narrow page (a large SCALE) the legends go below both panels: taller.
        super().__init__(controls, width=8.0, height=4.6 if narrow_page(8.0) else 4.0,
                         dpi=LIVE_DPI, show_answers=show_answers)

    # -- figure ------------------------------------------------------------------------------
    def build(self) -> None:
        self.ax_arm, self.ax_map = self.fig.subplots(1, 2, width_ratios=[1, 1.1])
        ax = self.ax_arm
        (self.radial_line,) = ax.plot([], [], "k--", linewidth=1,
                                      label="line through base and tip")
        (self.ellipse,) = ax.plot([], [], color="#D55E00", linewidth=1.5,
                                  label=f"velocity ellipse (x{formats.number(self.ellipse_scale)})")
        self.arm_line = plotting.draw_arm(ax, exam.ARM, [0.0, 0.0, 0.0], label="arm",
                                          markersize=5)
        plotting.square_axes(ax, 1.0, "Arm and velocity ellipse")

        # Ten flat colour bands, drawn cell by cell: they read as level sets, and a flat-coloured
        # figure is quicker to encode as PNG (the canvas sends one on every change). Each cell
        # to pixels first, then coloured (interpolation_stage "data"): for a nearest-cell map
        # the same pixels as colouring first, which matplotlib's "auto" picks when a cell is
        # under 3 px, in about 3 ms instead of 8 at SCALE 1.5 (a length step draws it anew).
        ax = self.ax_map
        self.image = ax.imshow(np.zeros((2, 2)), origin="lower", extent=(-180, 180, -180, 180),
                               cmap=colormaps["viridis"].resampled(10), interpolation="nearest",
                               interpolation_stage="data", vmin=0.0, vmax=1.0)
        if self.narrow:  # beside the square map, as tall as it (the row is taller)
            colorbar = self.fig.colorbar(self.image, cax=ax.inset_axes((1.04, 0.0, 0.05, 1.0)),
                                         label="$H / H^*$")
        else:
            colorbar = self.fig.colorbar(self.image, ax=ax, label="$H / H^*$", shrink=0.9)
        singular = singular_points_deg()  # the same for every set of lengths
        (self.singular,) = ax.plot(*singular.T, "wx", markersize=7, markeredgewidth=2,
                                   clip_on=False, label="singular: $H = 0$")
        (self.marker,) = ax.plot([], [], "o", color="#D55E00", markeredgecolor="white",
                                 markersize=8, clip_on=False, label="current $(q_2, q_3)$")
        plotting.manipulability_axes(ax)
        self.title(ax.title, "", {0: lambda: "$H / H^*$ over $(q_2, q_3)$"})
        # The legends list what is drawn (question 3's entries only with its answers).
        arm_entries = [self.radial_line, self.ellipse, self.arm_line]
        map_entries = [self.singular, self.marker]
        if self.narrow:  # both panels' entries under them, outside the axes: static
            # (grey, so that the white crosses of the singular pairs show, as on the map)
            self.key(lambda shown: self.fig.legend(
                handles=shown, loc="outside lower center", ncols=2, fontsize="small",
                facecolor="0.8", edgecolor="0.5", framealpha=1.0), arm_entries + map_entries)
        else:  # the arm's in its panel; the map's over the map, drawn over it (layer 1)
            self.key(lambda shown, ax=self.ax_arm: ax.legend(
                handles=shown, loc="lower left", fontsize="small", framealpha=0.8), arm_entries)
            self.key(lambda shown, ax=ax: ax.legend(
                handles=shown, loc="center left", bbox_to_anchor=(0.0, 0.75), fontsize="small",
                framealpha=0.8), map_entries, layer=1)
        self.hidden_note = ax.text(0.5, 0.5, stand_in(self.views[0]), transform=ax.transAxes,
                                   ha="center", va="center",
                                   bbox={"facecolor": "white", "edgecolor": "0.5"})
        # Layer 1 changes with the lengths only, layer 2 with every slider.
        self.drawing.animate(self.image, self.singular, self.hidden_note, layer=1)
        self.drawing.animate(self.marker, self.radial_line, self.ellipse, self.arm_line, layer=2)
        # The map, its zeros and the collapsing ellipse are the answers of question 3.
        self.reveal.answer_artists(self.image, self.singular, self.marker, self.radial_line,
                                   self.ellipse, colorbar.ax, question=0)
        self.reveal.question_artists(self.hidden_note, question=0)

    def _set_lengths(self, lengths: tuple[float, float, float]) -> None:
        """Work done only when a link length changed: the arm, the view and the H map."""
        self._lengths = lengths
        self.arm = Planar3R(*lengths)
        view = view_half_width(lengths)
        if view != self._view:  # the arm's axes change: drawn again, alone
            self._view = view
            before = self.drawing.axes_extents([self.ax_arm])
            self.ax_arm.set_xlim(-view, view)
            self.ax_arm.set_ylim(-view, view)
            self.drawing.redraw_axes([self.ax_arm], before)
        self.derivation = answers.singularities(*lengths)
        self.H_max = answers.max_manipulability(*lengths).value
        # H / H* is the same for the arm at size 1, where nothing overflows or underflows
        unit, _, _ = plotting.area_unit(lengths)
        _, H = manipulability_grid(*unit, MAP_STEP)
        unit_max = answers.max_manipulability(*unit).value  # 0: below floats (1e300 : 1 links)
        self.image.set_data(H.T / unit_max if unit_max > 0 else np.full(H.shape, np.nan))

    def update(self, q1, q2, q3, l1, l2, l3) -> None:
        lengths = (float(l1), float(l2), float(l3))
        if lengths != self._lengths:
            self._set_lengths(lengths)
        arm = self.arm
        q = np.radians([q1, q2, q3])
        points = arm.joint_positions(q)
        self.arm_line.set_data(points[:, 0], points[:, 1])
        self.radial_line.set_data(*plotting.base_tip_line(arm, q).T)
        self.semi_axes, _ = velocity_ellipse(arm.jacobian(q))
        outline = plotting.ellipse_xy(arm, q, scale=self.ellipse_scale)
        self.ellipse.set_data(outline[:, 0], outline[:, 1])
        self.marker.set_data([float(q2)], [float(q3)])
        self.q, self.tip = q, points[-1]
        self.verdict = answers.configuration_verdict(*lengths, q[1], q[2], self.H_max)
        self.H = self.verdict.H

    def _tip(self) -> str:
        """The tip ``(x, y)`` in m, its round-off (of the arm's reach) printed 0."""
        return vector(self.tip[:2], length, scale=sum(self.arm.lengths))

    def singular_here(self) -> bool:
        """Whether the sliders' configuration is singular (H below a tiny fraction of H*)."""
        return self.verdict.singular

    def givens(self):
        return [("q", vector(self.q)), ("l1, l2, l3", listed(self.arm.lengths)),
                ("tip (x, y)", self._tip())]

    def scene(self):
        return [f"Left panel: the arm at q = {vector(self.q)}, links {listed(self.arm.lengths)}, "
                f"its tip at {self._tip()}."]

    # -- question 3: the singular configurations ----------------------------------------------
    def _semi_axes(self, sep: str = ", ") -> str:
        return listed(tuple(float(s) for s in self.semi_axes), speed, sep,
                      scale=sum(self.arm.lengths))

    def _singular_fields(self):
        s1, s2 = (float(s) for s in self.semi_axes)
        return [("H* = max of H", manipulability(self.H_max)),
                ("H / H*", percentage(self.verdict.fraction)),
                ("semi-axes σ1, σ2 (|q̇| ≤ 1 rad/s)", self._semi_axes()),
                ("σ1 · σ2", manipulability(s1 * s2, scale=self.H_max)),
                ("ellipse drawn", f"x{formats.number(self.ellipse_scale)}")]

    def _singular_sentences(self):
        return [f"{self.verdict.reason}."]  # "singular: ...", "regular: ...": the verdict first

    def _singular_words(self):
        v = self.verdict
        return [f"Around the tip, the velocity ellipse (semi-axes {self._semi_axes(' and ')}, "
                f"drawn x{formats.number(self.ellipse_scale)}), {v.ellipse}.",
                f"Right panel: H / H* over (q2, q3) from −180° to 180°, H* = "
                f"{manipulability(self.H_max)}, in ten bands; H = 0 (crosses) at the singular "
                f"pairs {self.derivation.pairs}; the current (q2, q3) marked, at H / H* = "
                f"{percentage(v.fraction)}."]

    def _singular_solution(self):
        singular = self.derivation.configurations
        q1 = np.radians(30.0)
        fig = plotting.plot_configurations(
            self.arm, [[q1, s.q2, s.q3] for s in singular], [s.kind for s in singular],
            title=f"The singular configurations at q1 = {formats.angle(q1)}")
        return Solution(self.derivation.steps, fig)

    # -- question 4: H, independent of q1 -----------------------------------------------------
    def _independence_fields(self):
        return [("H = √det(J Jᵀ)", manipulability(self.H, scale=self.H_max))]

    def _independence_sentences(self):
        return [answers.sentence(self.derivation.squares),
                answers.sentence(self.derivation.with_numbers)]

    def _independence_words(self):
        return [f"H = √det(J Jᵀ) = {manipulability(self.H, scale=self.H_max)} here, by "
                f"{self.derivation.squares}."]

    def _independence_solution(self):
        from matplotlib.figure import Figure

        fig = Figure(figsize=(4.4, 3.8), layout="constrained")
        ax = fig.subplots()
        unit, _, area = plotting.area_unit(self.arm.lengths)  # drawn at size 1, H in area
        _, H = manipulability_grid(*unit, MAP_STEP)
        image = ax.imshow(H.T, origin="lower", extent=(-180, 180, -180, 180), cmap="viridis",
                          vmin=0.0, vmax=plotting.h_limit(float(H.max())) / 1.05)
        fig.colorbar(image, ax=ax, label=f"$H$ [{area}]")
        plotting.manipulability_axes(ax, "H over (q2, q3): the same for every q1")
        steps = (*self.derivation.independence,
                 f"At the sliders' (q2, q3): H = {manipulability(self.H, scale=self.H_max)}.")
        return Solution(steps, fig)

    views = (
        Question("Question 3 — the singular configurations",
                 prompt="can the tip move in every direction here? For which (q2, q3) does the "
                        "Jacobian lose rank?",
                 fields=_singular_fields, sentences=_singular_sentences, words=_singular_words,
                 solution=_singular_solution),
        Question("Question 4 — H, independent of q1",
                 prompt="write H = √det(J Jᵀ) so that it shows it does not depend on q1.",
                 fields=_independence_fields, sentences=_independence_sentences,
                 words=_independence_words, solution=_independence_solution),
    )
