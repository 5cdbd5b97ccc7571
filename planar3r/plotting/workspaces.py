"""Pictures of the workspaces: regions as filled patches, the primary and secondary workspaces
with the arm on their rims, and the checks of notebook 01 (sampled configurations, the circle of
wrist positions, the share of orientations reached along a ray)."""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import PathPatch
from matplotlib.path import Path

from ..core.arm import Planar3R
from ..core.formats import interval, length, listed, vector
from ..core.workspace import Region, orientations_reached
from .basics import (
    SECONDARY_COLOR,
    WORKSPACE_COLOR,
    circle_points,
    circle_xy,
    draw_arm,
    draw_links,
    figure,
    finish,
    legend_below,
    square_axes,
)

#: The colours of the arm on successive rims of a workspace.
RIM_COLORS = ("#0072B2", "#E69F00", "#009E73", "#D55E00")


def region_path(region: Region) -> Path:
    """One compound path for all annuli of a region (outer rim anticlockwise, hole clockwise),
    so a single patch draws it and :meth:`PathPatch.set_path` updates it."""
    vertices, codes = [], []
    for inner, outer in region.annuli:
        for radius, reverse in ((outer, False), (inner, True)):
            if radius <= 0:
                continue
            ring = circle_points(radius, reverse=reverse)
            vertices.append(ring)
            codes.append([Path.MOVETO] + [Path.LINETO] * (len(ring) - 2) + [Path.CLOSEPOLY])
    if not vertices:
        return Path(np.zeros((1, 2)), [Path.MOVETO])
    return Path(np.concatenate(vertices), np.concatenate(codes))


def draw_region(ax: Axes, region: Region, **style: Any) -> PathPatch:
    """Add a region as one filled patch; ``style`` goes to :class:`PathPatch`."""
    style = {"facecolor": WORKSPACE_COLOR, "edgecolor": "0.3", "linewidth": 0.8} | style
    patch = PathPatch(region_path(region), **style)
    ax.add_patch(patch)
    return patch


def _radius_label(region: Region) -> str:
    if region.is_empty:
        return "empty"
    return ", ".join(interval(a, b) for a, b in region.annuli)


def _lengths_label(arm: Planar3R) -> str:
    return f"$\\ell$ = {vector(arm.lengths, length)}"


def plot_primary_workspace(arm: Planar3R, ax: Axes,
                           title: str = "Primary workspace\nstretched: outer rim; "
                                        "folded: inner rim",
                           legend: bool = True) -> None:
    """The primary workspace with the arm stretched onto its outer rim (along ``+x0``) and
    folded onto its inner rim, link by link (:func:`~.basics.draw_links`: a link folded back
    onto another is drawn beside it, dashed).

    With ``legend`` the legend goes under the figure (:func:`~.basics.legend_below`)."""
    region = arm.primary_workspace()
    draw_region(ax, region, label=f"primary workspace {_radius_label(region)}")
    draw_links(ax, arm, [0.0, 0.0, 0.0])
    folded = np.array(arm.innermost_configuration(), dtype=float)
    if region.annuli[0][0] == 0:   # tip on the base: turn the triangle away from the other arm
        folded[0] += np.pi
    draw_links(ax, arm, folded, labels=False, numbered=(2, 3))
    square_axes(ax, sum(arm.lengths), title)
    if legend:
        legend_below(ax.figure, ax, ncols=3)


def plot_primary_workspaces(lengths) -> Figure:
    """The primary workspaces of several arms side by side (two per row), each titled with its
    lengths and its radii ``r1``, ``R1``, the arm stretched (outer rim) and folded (inner)."""
    arms = [Planar3R(*l) for l in lengths]
    rows = (len(arms) + 1) // 2
    fig = figure(8.2, 3.9 * rows + 0.5)
    axes = np.atleast_1d(fig.subplots(rows, 2)).ravel()
    for ax, arm in zip(axes, arms, strict=False):
        (r1, R1), = arm.primary_workspace().annuli
        plot_primary_workspace(arm, ax, f"{_lengths_label(arm)}\n$r_1$ = {length(r1)}, "
                               f"$R_1$ = {length(R1)}", legend=False)
    for ax in axes[len(arms):]:
        ax.set_visible(False)
    legend_below(fig, axes[:len(arms)], ncols=3)
    return finish(fig)


def plot_sampled_workspace(arm: Planar3R, q) -> Figure:
    """End-effector positions of the configurations ``q`` (rad, shape (n, 3)) over the primary
    workspace, with its rims ``r1``, ``R1``."""
    region = arm.primary_workspace()
    (r1, R1), = region.annuli
    tips = arm.fk(q)[..., :2].reshape(-1, 2)
    fig = figure(5.8, 6.4)
    ax = fig.subplots()
    draw_region(ax, region, label=f"primary workspace {interval(r1, R1)}")
    ax.scatter(tips[:, 0], tips[:, 1], s=0.6, color="#0072B2", alpha=0.4, linewidths=0,
               label=f"{len(tips):,} random configurations".replace(",", " "), rasterized=True)
    for k, radius in enumerate((r1, R1)):
        ax.plot(*circle_xy(radius), "r-", linewidth=1, label="$r_1$, $R_1$" if k == 0 else None)
    square_axes(ax, R1, "Sampled end-effector positions")
    legend_below(fig, ncols=2, markerscale=12)
    return finish(fig)


def plot_wrist_circles(arm: Planar3R, rhos, phis) -> Figure:
    """The construction of the secondary workspace: candidate points on the ``x0`` axis at the
    distances ``rhos`` (m), each with the circle of its wrist positions (radius ``l3``), green
    where the sub-arm ``(l1, l2)`` holds the wrist, red where it cannot; each title counts the
    orientations ``phis`` (rad) that have an inverse-kinematics solution there."""
    auxiliary = arm.auxiliary_workspace()
    (ra, Ra), = auxiliary.annuli
    rhos = list(rhos)
    rows = (len(rhos) + 1) // 2
    fig = figure(9.0, 2.3 * rows + 1.0)
    axes = np.atleast_1d(fig.subplots(rows, 2, sharex=True, sharey=True)).ravel()
    reached = orientations_reached(*arm.lengths, rhos, phis)
    for ax, rho, count in zip(axes, rhos, reached, strict=False):
        draw_region(ax, auxiliary, facecolor="0.9", label="where the sub-arm puts the wrist")
        for k, radius in enumerate(sorted({ra, Ra})):
            ax.plot(*circle_xy(radius, n=721), "k--", linewidth=1,
                    label=f"its rims $r_a$, $R_a$ = {listed((ra, Ra), length)}" if k == 0
                    else None)
        wx, wy = circle_xy(arm.l3, (rho, 0.0), n=721)
        held = auxiliary.contains(wx, wy)
        ax.plot(np.where(held, wx, np.nan), np.where(held, wy, np.nan), "-",
                color="#009E73", linewidth=3, label="wrist reachable")
        ax.plot(np.where(held, np.nan, wx), np.where(held, np.nan, wy), "-",
                color="#D55E00", linewidth=3, label="wrist out of reach")
        ax.plot(rho, 0.0, "ko", markersize=5, label="candidate point")
        ax.set_title(f"ρ = {length(rho)}: {count} of {len(phis)} orientations")
        ax.set_aspect("equal")
        ax.grid(True, linewidth=0.3)
    for ax in axes[len(rhos):]:
        ax.set_visible(False)
    axes[0].set_xlim(max(0.0, min(rhos) - arm.l3 - 0.25), max(rhos) + arm.l3 + 0.25)
    axes[0].set_ylim(-arm.l3 - 0.2, arm.l3 + 0.2)
    for ax in axes[-2:]:
        ax.set_xlabel("$x_0$ [m]")
    for ax in axes[::2]:
        ax.set_ylabel("$y_0$ [m]")
    legend_below(fig, axes[:len(rhos)], ncols=3)
    return finish(fig)


def plot_secondary_workspace(arm: Planar3R, ax: Axes, wrist_circles: bool = False,
                             legend: bool = True, title: str | None = None) -> None:
    """The secondary workspace over the primary, with the auxiliary two-link annulus dashed and
    the arm on each rim of the secondary workspace, its last link along the ray (see
    :meth:`planar3r.Planar3R.secondary_rim_configurations`).

    With ``wrist_circles``, the circle of radius ``l3`` around each rim point is drawn dotted:
    the wrist positions for all orientations there, touching a dashed circle from inside. With
    ``legend`` the legend goes under the figure; the title (default: the shape) names the radii.
    """
    primary, secondary = arm.primary_workspace(), arm.secondary_workspace()
    rims = sorted(set(arm.auxiliary_workspace().annuli[0]))
    # with its own legend, each entry says its numbers (a shared legend, none: the titles do)
    numbers = {"primary": f" {_radius_label(primary)}", "secondary": f" {_radius_label(secondary)}",
               "rims": f" at {listed(rims, length, sep=' and ')}"} if legend else {}
    draw_region(ax, primary, alpha=0.5, label="primary workspace" + numbers.get("primary", ""))
    draw_region(ax, secondary, facecolor=SECONDARY_COLOR,
                label="secondary workspace" + numbers.get("secondary", ""))
    for k, radius in enumerate(rims):
        ax.plot(*circle_xy(radius), "k--", linewidth=1,
                label="rims of the sub-arm $(\\ell_1, \\ell_2)$" + numbers.get("rims", "")
                if k == 0 else None)
    for k, pose in enumerate(arm.secondary_rim_configurations()):
        color = RIM_COLORS[k % len(RIM_COLORS)]
        draw_arm(ax, arm, pose.q, color=color, linewidth=2.5,
                 label=f"arm on the rim at {length(pose.radius)}" if legend else
                 ("arm on a rim" if k == 0 else None))
        if wrist_circles:
            tip = arm.fk(pose.q)[:2]
            ax.plot(*circle_xy(arm.l3, tip), ":", color=color, linewidth=2,
                    label="its wrist for every $\\phi$" if k == 0 else None)
    if title is None:
        title = f"Secondary workspace: {secondary.describe()}\n{_radius_label(secondary)}"
    square_axes(ax, sum(arm.lengths), title)
    if legend:
        legend_below(ax.figure, ax, ncols=2)


def plot_secondary_shapes(shapes: dict) -> Figure:
    """The secondary workspace of several arms, two per row: ``shapes`` maps a name (the
    shape, for the title) to link lengths in m."""
    rows = (len(shapes) + 1) // 2
    fig = figure(8.4, 4.0 * rows + 0.7)
    axes = np.atleast_1d(fig.subplots(rows, 2)).ravel()
    for ax, (name, lengths) in zip(axes, shapes.items(), strict=False):
        arm = Planar3R(*lengths)
        secondary = arm.secondary_workspace()
        plot_secondary_workspace(arm, ax, wrist_circles=True, legend=False,
                                 title=f"{_lengths_label(arm)}: {name}\n"
                                       f"{_radius_label(secondary)}")
        if secondary.is_empty:  # the wrist positions about the middle of the sub-arm's ring
            (ra, Ra), = arm.auxiliary_workspace().annuli
            ax.plot(*circle_xy(arm.l3, ((ra + Ra) / 2, 0.0)), ":", color="#D55E00",
                    linewidth=2, label="wrist positions at mid-ring: too wide")
    for ax in axes[len(shapes):]:
        ax.set_visible(False)
    legend_below(fig, axes[:len(shapes)], ncols=3)
    return finish(fig)


def plot_orientation_coverage(shapes: dict[str, tuple[float, float, float]], phis,
                              n: int = 121) -> Figure:
    """Along a ray, the share of the orientations ``phis`` (rad) that have an inverse-kinematics
    solution, for each arm of ``shapes`` (name -> lengths in m), over its secondary workspace
    shaded: 100 % exactly on the shaded pieces."""
    rows = (len(shapes) + 1) // 2
    fig = figure(9.0, 2.9 * rows + 0.7)
    axes = np.atleast_1d(fig.subplots(rows, 2, sharey=True)).ravel()
    for ax, (name, lengths) in zip(axes, shapes.items(), strict=False):
        arm = Planar3R(*lengths)
        rhos = np.linspace(0, sum(lengths) + 0.1, n)
        share = 100 * orientations_reached(*lengths, rhos, phis) / len(phis)
        for k, (inner, outer) in enumerate(arm.secondary_workspace().annuli):
            ax.axvspan(inner, max(outer, inner + 0.005), color=SECONDARY_COLOR, alpha=0.5,
                       label="secondary workspace" if k == 0 else None)
        ax.plot(rhos, share, ".-", color="#0072B2", markersize=4,
                label="orientations reached")
        ax.set_title(f"{_lengths_label(arm)}: {name}")
        ax.set_ylim(-5, 105)
        ax.set_yticks([0, 50, 100])
        ax.grid(True, linewidth=0.3)
    for ax in axes[len(shapes):]:
        ax.set_visible(False)
    for ax in axes[-2:]:
        ax.set_xlabel("distance from the base ρ [m]")
    for ax in axes[::2]:
        ax.set_ylabel("reached [%]")
    legend_below(fig, axes[:len(shapes)], ncols=2)
    return finish(fig)


def plot_workspaces(arm: Planar3R) -> Figure:
    """Primary and secondary workspace side by side."""
    fig = figure(9.6, 5.6)
    left, right = fig.subplots(1, 2)
    plot_primary_workspace(arm, left, legend=False)
    plot_secondary_workspace(arm, right, legend=False)
    legend_below(fig, ncols=3)
    fig.suptitle(f"Planar 3R arm, {_lengths_label(arm)}")
    return finish(fig)
