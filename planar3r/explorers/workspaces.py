"""Notebook 01, live: link-length sliders redraw the primary and secondary workspaces.

Left panel: the primary workspace with the arm stretched (outer rim) and folded (inner rim).
Right panel: the secondary workspace over the primary, the two-link sub-arm's annulus dashed,
and the arm on each rim of the secondary workspace with the circle of its wrist positions dotted.
The readout prints the radii, the shapes, and which of the two conditions of the secondary
workspace hold, so an empty secondary workspace is explained rather than just drawn empty.

Every artist is made once and moved in place (``set_path`` for the regions, ``set_data`` for
circles and arms); the axis limits are fixed once for the longest reach the sliders allow.

>>> from planar3r.explorers.workspaces import WorkspaceExplorer
>>> explorer = WorkspaceExplorer()
>>> explorer.secondary.annuli
((0.75, 1.25),)
>>> explorer.set(l1=1.0, l2=1.0, l3=0.5)
>>> explorer.secondary.describe()
'disk'
"""

from __future__ import annotations

import numpy as np

from .. import exam
from ..arm import Planar3R
from ..live import Explorer, html_table, length_slider
from ..plotting import (
    SECONDARY_COLOR,
    circle_xy,
    draw_arm,
    draw_region,
    region_path,
    set_arm,
    square_axes,
)
from ..workspace import Region

#: Link lengths (m) that show each shape of the secondary workspace, one click away.
PRESETS = {
    "exam: annulus": (1.0, 0.5, 0.25),
    "l1 = l2: disk": (1.0, 1.0, 0.5),
    "disk + annulus": (1.0, 0.8, 0.5),
    "empty": (1.0, 0.25, 0.5),
    "l3 > l1 + l2: empty": (0.5, 0.25, 1.0),
}

#: Colours of the arms drawn on the rims of the secondary workspace, outermost rim first.
_RIM_COLORS = ("tab:blue", "tab:orange", "tab:green")


def pieces_text(region: Region) -> str:
    """The pieces of a region as radius intervals in m, e.g. ``'[0.750, 1.250] m'``."""
    if region.is_empty:
        return "none"
    return " ∪ ".join(f"[{a:.3f}, {b:.3f}]" for a, b in region.annuli) + " m"


def secondary_conditions(l1: float, l2: float, l3: float) -> list[tuple[str, str]]:
    """The two ways a point can be reached with every orientation, each checked for the lengths
    (m), as readout rows ``(condition, verdict)``.

    The wrist circle of radius ``l3`` must lie inside the sub-arm's annulus
    ``[|l1 - l2|, l1 + l2]``: either between its rims, possible iff its diameter ``2 l3`` is at
    most the ring's width ``2 min(l1, l2)`` (the annulus piece), or around its hole, possible
    iff ``|l1 - l2| <= l3 <= l1 + l2`` (the disk piece).

    >>> [verdict for _, verdict in secondary_conditions(1, 0.25, 0.5)]
    ['no: 0.500 > 0.250', 'no: 0.500 < 0.750']
    """
    ra, Ra, width = abs(l1 - l2), l1 + l2, min(l1, l2)
    if l3 <= width:
        ring = f"yes: {l3:.3f} ≤ {width:.3f}"
    else:
        ring = f"no: {l3:.3f} > {width:.3f}"
    if l3 < ra:
        hole = f"no: {l3:.3f} < {ra:.3f}"
    elif l3 > Ra:
        hole = f"no: {l3:.3f} > {Ra:.3f}"
    else:
        hole = f"yes: {ra:.3f} ≤ {l3:.3f} ≤ {Ra:.3f}"
    return [("annulus piece: l3 ≤ min(l1, l2)?", ring),
            ("disk piece: |l1 − l2| ≤ l3 ≤ l1 + l2?", hole)]


def why_empty(l1: float, l2: float, l3: float) -> str:
    """A sentence explaining an empty secondary workspace for the lengths (m).

    >>> why_empty(0.5, 0.25, 1.0).startswith("No point is reached with every orientation")
    True
    """
    ra, Ra, width = abs(l1 - l2), l1 + l2, min(l1, l2)
    if l3 < ra:
        around = (f"and it is too small to go round the sub-arm's hole "
                  f"(l3 = {l3:.2f} m < |l1 − l2| = {ra:.2f} m)")
    else:
        around = (f"and going round the hole would put its far side out of the sub-arm's reach "
                  f"(l3 = {l3:.2f} m > l1 + l2 = {Ra:.2f} m)")
    return (f"No point is reached with every orientation: the circle of wrist positions "
            f"(diameter 2·l3 = {2 * l3:.2f} m) is wider than the sub-arm's ring "
            f"(width 2·min(l1, l2) = {2 * width:.2f} m), so it never fits between the rims, "
            f"{around}.")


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
        Slider step and smallest length, m.
    width, height, dpi
        Size of the live figure (inches, dots per inch).

    Attributes
    ----------
    arm : Planar3R
        The arm for the current slider values.
    primary, secondary, auxiliary : Region
        Its workspaces, and the two-link sub-arm's annulus.
    """

    #: The axes never change (fixed limits), so every slider only moves animated artists (one
    #: layer): the axes, ticks and the legend are a cached background and each change is blitted.
    layers = {"l1": 1, "l2": 1, "l3": 1}

    def __init__(self, lengths=exam.LENGTHS, max_length: float = 1.0, step: float = 0.05,
                 width: float = 8.0, height: float = 4.6, dpi: float = 80) -> None:
        self.arm = Planar3R(*lengths)  # validates the lengths
        self.max_length = max(float(max_length), *self.arm.lengths)
        controls = {name: length_slider(name, value, low=step, high=self.max_length, step=step)
                    for name, value in zip(("l1", "l2", "l3"), self.arm.lengths, strict=True)}
        super().__init__(controls, width=width, height=height, dpi=dpi)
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
        self.folded = draw_arm(ax, self.arm, [0.0, 0.0, 0.0], color="tab:orange",
                               label="folded: inner rim")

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
                                  fontsize="small", color="tab:red", visible=False,
                                  bbox={"facecolor": "white", "edgecolor": "tab:red"})
        # One legend below both panels, outside the axes: it is part of the cached background
        # and no workspace, however large, can cover it.
        self.fig.legend(loc="outside lower center", ncols=4, fontsize="x-small")
        self.animate(self.primary_patch, self.stretched, self.folded, self.primary_shadow,
                     self.secondary_patch, *self.aux_circles, *self.rim_arms,
                     *self.wrist_circles, self.empty_note, self.ax_primary.title,
                     self.ax_secondary.title)

    # -- moving in place -----------------------------------------------------------------------
    def update(self, l1: float, l2: float, l3: float) -> str:
        arm = self.arm = Planar3R(l1, l2, l3)
        self.primary = arm.primary_workspace()
        self.secondary = arm.secondary_workspace()
        self.auxiliary = arm.auxiliary_workspace()
        r1, R1 = self.primary.annuli[0]
        ra, Ra = self.auxiliary.annuli[0]

        primary_path = region_path(self.primary)
        self.primary_patch.set_path(primary_path)
        self.primary_shadow.set_path(primary_path)
        self.secondary_patch.set_path(region_path(self.secondary))
        set_arm(self.stretched, arm, [0.0, 0.0, 0.0])
        set_arm(self.folded, arm, arm.innermost_configuration())
        for line, radius in zip(self.aux_circles, (ra, Ra), strict=True):
            line.set_data(*circle_xy(radius))

        poses = arm.secondary_rim_configurations()
        for k, (line, circle) in enumerate(zip(self.rim_arms, self.wrist_circles, strict=True)):
            if k < len(poses):
                set_arm(line, arm, poses[k].q)
                circle.set_data(*circle_xy(l3, arm.fk(poses[k].q)[:2]))
            else:
                line.set_data([], [])
                circle.set_data([], [])

        shape = self.secondary.describe()
        self.ax_primary.set_title(f"Primary workspace: [{r1:.2f}, {R1:.2f}] m")
        self.ax_secondary.set_title(f"Secondary workspace: {shape}")
        self.empty_note.set_visible(self.secondary.is_empty)
        return self._readout(l1, l2, l3)

    def _readout(self, l1: float, l2: float, l3: float) -> str:
        r1, R1 = self.primary.annuli[0]
        ra, Ra = self.auxiliary.annuli[0]
        longest = int(np.argmax([l1, l2, l3]))
        hole = (f"by l{longest + 1}: 2·max − sum = {r1:.3f} m" if r1 > 0
                else "none: longest ≤ sum of the others")
        exam_r2, exam_R2 = l1 - l2 + l3, l1 + l2 - l3
        exam_agrees = (len(self.secondary.annuli) == 1
                       and np.allclose(self.secondary.annuli[0], (exam_r2, exam_R2), atol=1e-12))
        rows = [
            ("l1, l2, l3", f"{l1:.2f}, {l2:.2f}, {l3:.2f} m"),
            ("primary [r1, R1]", f"[{r1:.3f}, {R1:.3f}] m"),
            ("primary shape", self.primary.describe()),
            ("hole", hole),
            ("sub-arm [|l1 − l2|, l1 + l2]", f"[{ra:.3f}, {Ra:.3f}] m"),
            *secondary_conditions(l1, l2, l3),
            ("secondary", pieces_text(self.secondary)),
            ("secondary shape", self.secondary.describe()),
            ("secondary area", f"{self.secondary.area:.3f} m² of {self.primary.area:.3f} m²"),
            ("exam's [l1 − l2 + l3, l1 + l2 − l3]",
             f"[{exam_r2:.3f}, {exam_R2:.3f}] m: " + ("agrees" if exam_agrees else "does not")),
        ]
        note = f"<p style='color:#b00'>{why_empty(l1, l2, l3)}</p>" if self.secondary.is_empty \
            else ""
        return html_table(rows) + note

    # -- presets -------------------------------------------------------------------------------
    def use_preset(self, name: str) -> None:
        """Set the three sliders to one of :data:`PRESETS` (a single redraw)."""
        self.set(**dict(zip(("l1", "l2", "l3"), PRESETS[name], strict=True)))

    @property
    def widget(self):
        """The sliders, a row of preset buttons, and the figure beside the readout."""
        import ipywidgets as widgets

        buttons = []
        for name in PRESETS:
            button = widgets.Button(description=name, layout=widgets.Layout(width="auto"))
            button.on_click(lambda _, name=name: self.use_preset(name))
            buttons.append(button)
        base = super().widget
        return widgets.VBox([base.children[0], widgets.HBox(buttons), *base.children[1:]])


__all__ = ["PRESETS", "WorkspaceExplorer", "why_empty"]
