"""Pictures of the workspaces: regions as filled patches, and the primary and secondary workspaces
with the arm on their rims."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import PathPatch
from matplotlib.path import Path

from ..arm import Planar3R
from ..workspace import Region
from .basics import SECONDARY_COLOR, WORKSPACE_COLOR, _circle, circle_xy, draw_arm, square_axes


def region_path(region: Region) -> Path:
    """One compound path for all annuli of a region (outer rim anticlockwise, hole clockwise),
    so a single patch draws it and :meth:`PathPatch.set_path` updates it."""
    vertices, codes = [], []
    for inner, outer in region.annuli:
        for radius, reverse in ((outer, False), (inner, True)):
            if radius <= 0:
                continue
            ring = _circle(radius, reverse=reverse)
            vertices.append(ring)
            codes.append([Path.MOVETO] + [Path.LINETO] * (len(ring) - 2) + [Path.CLOSEPOLY])
    if not vertices:
        return Path(np.zeros((1, 2)), [Path.MOVETO])
    return Path(np.concatenate(vertices), np.concatenate(codes))

def draw_region(ax: Axes, region: Region, **style) -> PathPatch:
    """Add a region as one filled patch; ``style`` goes to :class:`PathPatch`."""
    style = {"facecolor": WORKSPACE_COLOR, "edgecolor": "0.3", "linewidth": 0.8} | style
    return ax.add_patch(PathPatch(region_path(region), **style))

def _radius_label(region: Region) -> str:
    if region.is_empty:
        return "empty"
    return ", ".join(f"[{a:.3g}, {b:.3g}] m" for a, b in region.annuli)

def plot_primary_workspace(arm: Planar3R, ax: Axes) -> None:
    """The primary workspace with the arm stretched (outer rim) and folded (inner rim)."""
    region = arm.primary_workspace()
    draw_region(ax, region, label=f"primary workspace {_radius_label(region)}")
    draw_arm(ax, arm, [0.0, 0.0, 0.0], label="stretched: outer rim")
    draw_arm(ax, arm, arm.innermost_configuration(), color="tab:orange", label="folded: inner rim")
    square_axes(ax, sum(arm.lengths), "Primary workspace")
    ax.legend(loc="lower left", fontsize="small")

def plot_secondary_workspace(arm: Planar3R, ax: Axes, wrist_circles: bool = False) -> None:
    """The secondary workspace over the primary, with the auxiliary two-link annulus dashed and
    the arm on each rim of the secondary workspace, its last link along the ray (see
    :meth:`planar3r.Planar3R.secondary_rim_configurations`).

    With ``wrist_circles``, the circle of radius ``l3`` around each rim point is drawn dotted:
    the wrist positions for all orientations there, touching a dashed circle from inside.
    """
    primary, secondary = arm.primary_workspace(), arm.secondary_workspace()
    draw_region(ax, primary, alpha=0.5, label="primary")
    draw_region(ax, secondary, facecolor=SECONDARY_COLOR,
                label=f"secondary {_radius_label(secondary)}")
    for k, radius in enumerate(sorted(set(arm.auxiliary_workspace().annuli[0]))):
        ax.plot(*circle_xy(radius), "k--", linewidth=1,
                label="two-link sub-arm $(\\ell_1, \\ell_2)$" if k == 0 else None)
    colors = ["tab:blue", "tab:orange", "tab:green", "tab:red"]
    for k, pose in enumerate(arm.secondary_rim_configurations()):
        color = colors[k % len(colors)]
        draw_arm(ax, arm, pose.q, color=color, linewidth=2, label=f"rim at {pose.radius:.3g} m")
        if wrist_circles:
            tip = arm.fk(pose.q)[:2]
            ax.plot(*circle_xy(arm.l3, tip), ":", color=color, linewidth=1.2,
                    label="wrist for every $\\phi$" if k == 0 else None)
    square_axes(ax, sum(arm.lengths), f"Secondary workspace: {secondary.describe()}")
    ax.legend(loc="lower left", fontsize="small")

def plot_workspaces(arm: Planar3R) -> Figure:
    """Primary and secondary workspace side by side."""
    fig = Figure(figsize=(10, 5), layout="constrained")
    left, right = fig.subplots(1, 2)
    plot_primary_workspace(arm, left)
    plot_secondary_workspace(arm, right)
    l1, l2, l3 = arm.lengths
    fig.suptitle(f"Planar 3R arm, $\\ell$ = ({l1:g}, {l2:g}, {l3:g}) m")
    return fig


#: Colour map of H everywhere (surface, level curves, colour bars).
