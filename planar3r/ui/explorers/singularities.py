"""Notebook 02, live: joint sliders move the arm and its velocity manipulability ellipse.

Left panel: the arm in the plane ``(x0, y0)``, the ellipse ``{J qd : |qd| <= 1 rad/s}`` drawn
around the tip (scaled to fit) and the line through the base and the tip, dashed. Right panel:
``H(q2, q3) / H*`` (``H*`` its maximum) as a colour map with the singular configurations marked
and a marker at the current ``(q2, q3)``. At a singularity every joint lies on the dashed line.
The readout prints ``H``, ``H*``, the semi-axes and, at a singularity, which one it is.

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
from ...core import formats, tolerances
from ...core.arm import Planar3R
from ...core.formats import length, listed, manipulability, percentage, speed, vector
from ...core.manipulability import manipulability_grid, singular_points_deg, velocity_ellipse
from ...exam import answers
from .. import live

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


class SingularityExplorer(live.Explorer):
    """Sliders ``q1, q2, q3`` (deg) and ``l1, l2, l3`` (m): the arm, its velocity ellipse and
    ``H``, live.

    Parameters
    ----------
    q_deg : (float, float, float)
        Initial joint angles in deg (the sliders' unit), wrapped to (-180, 180].
    lengths : (float, float, float)
        Initial link lengths in m; the exam's by default.
    ellipse_scale : float
        Drawing scale of the ellipse, m of plot per m/s of tip speed.
    show_answers : bool, optional
        Whether the answers are shown at first (default: not in app mode). The first
        releases' ``answers=`` (and ``q=``, ``V=``, ``A=``) work until planar3r 0.2.0, with a
        DeprecationWarning naming the new keyword (:func:`planar3r.ui.sliders.accepts_renamed`).
    """

    #: A pose slider moves the pose artists (layer 2); a length slider the map too (layer 1).
    layers = {"q1": 2, "q2": 2, "q3": 2, "l1": 1, "l2": 1, "l3": 1}

    questions = ("Question 3 — the singular configurations",
                 "Question 4 — H, independent of q1")

    figure_name = ("Figure: the arm with its velocity ellipse (left) and the map of H over "
                   "(q2, q3) (right), described in words below it")

    def __init__(self, q_deg=(30.0, 90.0, 0.0), lengths=exam.LENGTHS,
                 ellipse_scale: float = ELLIPSE_SCALE, show_answers: bool | None = None,
                 **renamed) -> None:
        live.refuse_renamed(type(self).__name__, renamed)
        q_deg = live.triple("q_deg", q_deg, "deg")
        lengths = Planar3R(*live.triple("lengths", lengths, "m")).lengths
        self.ellipse_scale = float(ellipse_scale)
        self._lengths = None
        self._view = None
        controls = {f"q{i + 1}": live.angle_slider(f"q{i + 1}", v) for i, v in enumerate(q_deg)}
        controls |= live.length_sliders(lengths)
        super().__init__(controls, width=8.0, height=4.0, dpi=live.LIVE_DPI,
                         show_answers=show_answers)
        # The first draw laid the panels out; keep that layout, so that a redraw after a change
        # of view does not pay for the constrained-layout solver again.
        self.fig.set_layout_engine("none")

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
        arm_legend = ax.legend(loc="lower left", fontsize="small", framealpha=0.8)
        plotting.square_axes(ax, 1.0, "Arm and velocity ellipse")

        # Ten flat colour bands, drawn cell by cell: they read as level sets, and a flat-coloured
        # figure is quicker to encode as PNG (the canvas sends one on every change).
        ax = self.ax_map
        self.image = ax.imshow(np.zeros((2, 2)), origin="lower", extent=(-180, 180, -180, 180),
                               cmap=colormaps["viridis"].resampled(10), interpolation="nearest",
                               vmin=0.0, vmax=1.0)
        colorbar = self.fig.colorbar(self.image, ax=ax, label="$H / H^*$", shrink=0.9)
        singular = singular_points_deg()  # the same for every set of lengths
        (self.singular,) = ax.plot(*singular.T, "wx", markersize=7, markeredgewidth=2,
                                   clip_on=False, label="singular: $H = 0$")
        (self.marker,) = ax.plot([], [], "o", color="#D55E00", markeredgecolor="white",
                                 markersize=8, clip_on=False, label="current $(q_2, q_3)$")
        plotting.manipulability_axes(ax, "$H / H^*$ over $(q_2, q_3)$, any $q_1$")
        legend = ax.legend(loc="center left", bbox_to_anchor=(0.0, 0.75), fontsize="small",
                           framealpha=0.8)
        self.hidden_note = ax.text(0.5, 0.5, "Where is H = 0?\n(answers hidden)",
                                   transform=ax.transAxes, ha="center", va="center",
                                   bbox={"facecolor": "white", "edgecolor": "0.5"})
        # Layer 1 changes with the lengths only, layer 2 with every slider.
        self.animate(self.image, self.singular, legend, self.hidden_note, layer=1)
        self.animate(self.marker, self.radial_line, self.ellipse, self.arm_line, layer=2)
        # The map, its zeros and the collapsing ellipse are the answers of question 3.
        self.answer_artists(self.image, self.singular, legend, self.marker, self.radial_line,
                            self.ellipse, arm_legend, colorbar.ax, question=0)
        self.question_artists(self.hidden_note, question=0)

    def _set_lengths(self, lengths: tuple[float, float, float]) -> None:
        """Work done only when a link length changed: the arm, the view and the H map."""
        self._lengths = lengths
        self.arm = Planar3R(*lengths)
        view = view_half_width(lengths)
        if view != self._view:  # the arm's axes change: drawn again, alone
            self._view = view
            before = self.axes_extents([self.ax_arm])
            self.ax_arm.set_xlim(-view, view)
            self.ax_arm.set_ylim(-view, view)
            self.redraw_axes([self.ax_arm], before)
        self.H_max = self.arm.max_manipulability().value
        _, H = manipulability_grid(*lengths, MAP_STEP)
        self.image.set_data(H.T / self.H_max)  # rows are q3, columns q2

    def update(self, q1, q2, q3, l1, l2, l3) -> str:
        lengths = (float(l1), float(l2), float(l3))
        if lengths != self._lengths:
            self._set_lengths(lengths)
        arm = self.arm
        q = np.radians([q1, q2, q3])
        points = arm.joint_positions(q)
        tip = points[-1]
        self.arm_line.set_data(points[:, 0], points[:, 1])
        distance = float(np.hypot(*tip))
        on_base = distance <= tolerances.TIP_ON_BASE_RTOL * sum(lengths)
        direction = np.array([np.cos(q[0]), np.sin(q[0])]) if on_base else tip / distance
        end = 1.1 * sum(lengths) * direction
        self.radial_line.set_data([-end[0], end[0]], [-end[1], end[1]])
        self.semi_axes, _ = velocity_ellipse(arm.jacobian(q))
        outline = plotting.ellipse_xy(arm, q, scale=self.ellipse_scale)
        self.ellipse.set_data(outline[:, 0], outline[:, 1])
        self.marker.set_data([float(q2)], [float(q3)])
        self.q, self.tip = q, tip
        self.H = float(arm.manipulability(q[1], q[2]))
        if not self.revealed():
            return self._question(q, tip)
        return self._readout(q, tip, self.H, self.semi_axes)

    def _tip(self, tip) -> str:
        """The tip ``(x, y)`` in m, its round-off (of the arm's reach) printed 0."""
        return vector(tip[:2], length, scale=sum(self._lengths))

    def _question(self, q, tip) -> str:
        rows = [("q", vector(q)),
                ("l1, l2, l3", listed(self._lengths)),
                ("tip (x, y)", self._tip(tip))]
        return live.html_table(rows) + live.question_html(
            "can the tip move in every direction here? For which (q2, q3) does the Jacobian "
            "lose rank? Write H = √det(J Jᵀ) so that it shows it does not depend on q1.")

    #: Each question as the readout asks it while its answers are hidden.
    ASKED = ("can the tip move in every direction here? For which (q2, q3) does the Jacobian "
             "lose rank?",
             "write H = √det(J Jᵀ) so that it shows it does not depend on q1.")

    def singular_here(self) -> bool:
        """Whether the sliders' configuration is singular (H below a tiny fraction of H*)."""
        return self.H < tolerances.SINGULAR_FRACTION * self.H_max

    def _readout(self, q, tip, H: float, semi_axes) -> str:
        """The configuration, then question 4's answers (H, independent of q1) and question
        3's (the ellipse, singular or regular), each if shown, its question if not."""
        s1, s2 = (float(s) for s in semi_axes)
        reach, H_max = sum(self._lengths), self.H_max
        rows = [
            ("q", vector(q)),
            ("tip (x, y)", self._tip(tip)),
        ]
        if self.revealed(1):
            rows += [("H = √det(J Jᵀ)", manipulability(H, scale=H_max)),
                     ("", "independent of q1")]
        if not self.revealed(0):
            return live.html_table(rows) + live.question_html(self.ASKED[0])
        rows += [
            ("H* = max of H", manipulability(H_max)),
            ("H / H*", percentage(H / H_max)),
            ("semi-axes σ1, σ2 (|q̇| ≤ 1 rad/s)", listed((s1, s2), speed, scale=reach)),
            ("σ1 · σ2", manipulability(s1 * s2, scale=H_max)
             + (" (= H)" if self.revealed(1) else "")),
        ]
        table = live.html_table(rows)
        if not self.revealed(1):
            table += live.question_html(self.ASKED[1])
        if self.singular_here():
            singular = answers.nearest_singular(q[1], q[2])
            note = (f"<p><b style='color:#c00'>singular</b>: {live.text(singular.reason)}.<br>"
                    f"Here {answers.SINGULAR_REASON}: the ellipse collapses to a segment across "
                    "the dashed line.</p>")
        else:
            note = ("<p>regular: J has rank 2, the tip can move in every direction.<br>"
                    f"Ellipse drawn x{formats.number(self.ellipse_scale)} (semi-axes in m/s per "
                    "rad/s).</p>")
        return table + note

    def describe(self) -> list[str]:
        """Both panels in words: the arm's configuration and tip, then the ellipse and the map
        (question 3) and H (question 4) if their answers are shown."""
        q, tip, H_max = self.q, self.tip, self.H_max
        lines = [f"Left panel: the arm at q = {vector(q)}, links {listed(self._lengths)}, its "
                 f"tip at {self._tip(tip)}."]
        if self.revealed(0):
            s1, s2 = (float(s) for s in self.semi_axes)
            shape = ("collapsed to a segment across the dashed line through base and tip: the "
                     "configuration is singular" if self.singular_here()
                     else "a true ellipse: the configuration is regular")
            axes = listed((s1, s2), speed, " and ", scale=sum(self._lengths))
            lines.append(f"Around the tip, the velocity ellipse (semi-axes {axes}, drawn "
                         f"x{formats.number(self.ellipse_scale)}), {shape}.")
            lines.append(f"Right panel: H / H* over (q2, q3) from −180° to 180°, H* = "
                         f"{manipulability(H_max)}, in ten bands; H = 0 (crosses) at q2, q3 ∈ "
                         f"{{0°, 180°}}; the current (q2, q3) marked, at H / H* = "
                         f"{percentage(self.H / H_max)}.")
        else:
            lines.append("Right panel: asked: where is H = 0? (answers hidden)")
        if self.revealed(1):
            lines.append(f"H = √det(J Jᵀ) = {manipulability(self.H, scale=H_max)} here, the same "
                         "for every q1.")
        return lines

    # -- the worked solution -------------------------------------------------------------------
    def solution_html(self, k: int) -> str:
        from matplotlib.figure import Figure

        arm = self.arm
        derivation = answers.singularities(*arm.lengths)
        if k == 0:
            singular = derivation.configurations
            q1 = np.radians(30.0)
            fig = plotting.plot_configurations(
                arm, [[q1, s.q2, s.q3] for s in singular], [s.kind for s in singular],
                title=f"The singular configurations at q1 = {formats.angle(q1)}")
            steps = list(derivation.steps)
        else:
            fig = Figure(figsize=(4.4, 3.8), layout="constrained")
            ax = fig.subplots()
            q_axis, H = manipulability_grid(*arm.lengths, MAP_STEP)
            image = ax.imshow(H.T, origin="lower", extent=(-180, 180, -180, 180),
                              cmap="viridis")
            fig.colorbar(image, ax=ax, label="H [m²]")
            plotting.manipulability_axes(ax, "H over (q2, q3): the same for every q1")
            H_here = float(arm.manipulability(*np.radians([self.controls["q2"].value,
                                                           self.controls["q3"].value])))
            steps = [*derivation.independence,
                     f"At the sliders' (q2, q3): H = "
                     f"{manipulability(H_here, scale=self.H_max)}, for any q1."]
        items = "".join(f"<li>{live.text(step)}</li>" for step in steps)
        return f"<ol>{items}</ol>{live.figure_html(fig, '520px')}"
