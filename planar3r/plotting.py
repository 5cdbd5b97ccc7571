"""Pictures of the arm, its workspaces, its manipulability and its trajectories.

Two layers: small drawing functions that add artists to given axes and can later move them in
place (used by the live explorers too), and ``plot_*`` functions that return a whole labelled
:class:`~matplotlib.figure.Figure` (used by the notebooks' static figures, the command line and
the README's pictures). Figures are made without pyplot, so none is left open in a global state;
in a notebook a returned figure is displayed as an image. Angles shown are in degrees.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import PathPatch
from matplotlib.path import Path

from .arm import Planar3R
from .manipulability import manipulability_grid, velocity_ellipse
from .trajectory import Motion
from .workspace import Region

#: Colours used across the collection.
WORKSPACE_COLOR = "0.8"
SECONDARY_COLOR = "0.45"
ARM_COLOR = "tab:blue"


# -- building blocks ------------------------------------------------------------------------
def _circle(radius: float, n: int = 181, reverse: bool = False) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n)
    if reverse:
        t = t[::-1]
    return radius * np.column_stack([np.cos(t), np.sin(t)])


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


def circle_xy(radius: float, center=(0.0, 0.0), n: int = 181) -> tuple[np.ndarray, np.ndarray]:
    """Points of a circle, for ``ax.plot(*circle_xy(r))``."""
    ring = _circle(radius, n) + np.asarray(center, dtype=float)
    return ring[:, 0], ring[:, 1]


def draw_arm(ax: Axes, arm: Planar3R, q, **style) -> Line2D:
    """Add the arm at configuration ``q`` (rad) as a line through base, joints and tip."""
    style = {"color": ARM_COLOR, "marker": "o", "linewidth": 3, "markersize": 6,
             "markerfacecolor": "white", "solid_capstyle": "round"} | style
    points = arm.joint_positions(q)
    (line,) = ax.plot(points[:, 0], points[:, 1], **style)
    return line


def set_arm(line: Line2D, arm: Planar3R, q) -> None:
    """Move an arm drawn by :func:`draw_arm` to configuration ``q`` (rad)."""
    points = arm.joint_positions(q)
    line.set_data(points[:, 0], points[:, 1])


def ellipse_xy(arm: Planar3R, q, scale: float = 1.0, n: int = 121) -> np.ndarray:
    """Outline of the velocity manipulability ellipse at ``q``, centred on the tip, shape (n, 2).

    The ellipse is ``{J qd : |qd| <= 1}`` (m/s for 1 rad/s), times ``scale`` to fit a drawing.
    """
    semi_axes, directions = velocity_ellipse(arm.jacobian(q))
    t = np.linspace(0, 2 * np.pi, n)
    unit = np.stack([np.cos(t), np.sin(t)])
    outline = (directions @ (semi_axes[:, None] * unit)).T * scale
    return outline + arm.fk(q)[:2]


def square_axes(ax: Axes, reach: float, title: str = "") -> None:
    """Equal scales, a square view of +-1.1 reach, and axes labelled in m."""
    ax.set_aspect("equal")
    ax.set_xlim(-1.1 * reach, 1.1 * reach)
    ax.set_ylim(-1.1 * reach, 1.1 * reach)
    ax.set_xlabel("$x_0$ [m]")
    ax.set_ylabel("$y_0$ [m]")
    ax.grid(True, linewidth=0.3)
    if title:
        ax.set_title(title)


def _radius_label(region: Region) -> str:
    if region.is_empty:
        return "empty"
    return ", ".join(f"[{a:.3g}, {b:.3g}] m" for a, b in region.annuli)


# -- whole figures --------------------------------------------------------------------------
def plot_primary_workspace(arm: Planar3R, ax: Axes) -> None:
    """The primary workspace with the arm stretched (outer rim) and folded (inner rim)."""
    region = arm.primary_workspace()
    draw_region(ax, region, label=f"primary workspace {_radius_label(region)}")
    draw_arm(ax, arm, [0.0, 0.0, 0.0], label="stretched: outer rim")
    draw_arm(ax, arm, _innermost_configuration(arm), color="tab:orange", label="folded: inner rim")
    square_axes(ax, sum(arm.lengths), "Primary workspace")
    ax.legend(loc="lower left", fontsize="small")


def _innermost_configuration(arm: Planar3R) -> np.ndarray:
    """A configuration that puts the tip as close to the base as possible, on the ray q1 = pi."""
    l1, l2, l3 = arm.lengths
    inner = arm.primary_workspace().annuli[0][0]
    for q in ([np.pi, 0.0, np.pi], [np.pi, np.pi, 0.0], [np.pi, np.pi, np.pi],
              [np.pi, 0.0, 0.0]):
        if abs(np.hypot(*arm.fk(q)[:2]) - inner) < 1e-9:
            return np.array(q)
    # The inner rim is the base itself: bend the last links so the tip lands on it.
    solutions = arm.ik(0.0, 0.0, 0.0)
    for phi in np.linspace(-np.pi, np.pi, 73):
        solutions = arm.ik(0.0, 0.0, phi)
        if len(solutions):
            return solutions[0]
    return np.array([np.pi, np.pi, 0.0])


def plot_secondary_workspace(arm: Planar3R, ax: Axes) -> None:
    """The secondary workspace over the primary, with the auxiliary two-link annulus dashed and
    the arm in the configurations that reach the secondary workspace's rims with the last link
    folded back (``q3 = pi``)."""
    primary, secondary = arm.primary_workspace(), arm.secondary_workspace()
    draw_region(ax, primary, alpha=0.5, label="primary")
    draw_region(ax, secondary, facecolor=SECONDARY_COLOR,
                label=f"secondary {_radius_label(secondary)}")
    for k, radius in enumerate(sorted(set(arm.auxiliary_workspace().annuli[0]))):
        ax.plot(*circle_xy(radius), "k--", linewidth=1,
                label="two-link sub-arm $(\\ell_1, \\ell_2)$" if k == 0 else None)
    colors = iter(["tab:blue", "tab:orange", "tab:green", "tab:red"])
    for inner, outer in secondary.annuli:
        for radius, angle in ((outer, 0.0), (inner, np.pi)):
            if radius <= 0:
                continue
            sol = arm.ik(radius * np.cos(angle), radius * np.sin(angle), angle + np.pi)
            if len(sol):
                draw_arm(ax, arm, sol[0], color=next(colors, "tab:purple"), linewidth=2,
                         label=f"rim at {radius:.3g} m")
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


def plot_manipulability(arm: Planar3R, step: float = 0.02, levels: int = 30,
                        surface_step: float = 0.06) -> Figure:
    """``H(q2, q3)`` as a 3D surface and as a contour map, with the maxima and singularities.

    The contour map uses the grid of step ``step`` (rad); the surface a coarser one
    (``surface_step``), enough for the eye.
    """
    q, H = manipulability_grid(*arm.lengths, step)
    qs, Hs = manipulability_grid(*arm.lengths, surface_step)
    best = arm.max_manipulability()
    fig = Figure(figsize=(12, 5), layout="constrained")
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    d = np.degrees
    Q2, Q3 = np.meshgrid(d(qs), d(qs), indexing="ij")
    ax3.plot_surface(Q2, Q3, Hs, cmap="viridis", linewidth=0, antialiased=False)
    ax3.scatter(*d(best.configurations).T, [best.value] * 2, color=["red", "blue"], s=40,
                depthshade=False)
    ax3.set_xlabel("$q_2$ [deg]")
    ax3.set_ylabel("$q_3$ [deg]")
    ax3.set_zlabel("$H$ [m$^2$]")
    ax3.set_xticks([-180, -90, 0, 90, 180])
    ax3.set_yticks([-180, -90, 0, 90, 180])
    ax3.set_title("Manipulability $H(q_2, q_3)$")
    ax = fig.add_subplot(1, 2, 2)
    contours = ax.contour(d(q), d(q), H.T, levels=levels, cmap="viridis", linewidths=0.8)
    fig.colorbar(contours, ax=ax, label="$H$ [m$^2$]")
    sing = d(arm.singular_configurations())
    sing = np.concatenate([sing, sing * [-1, 1], sing * [1, -1], -sing])
    ax.plot(sing[:, 0], sing[:, 1], "kx", markersize=8, label="singular: $H = 0$")
    for (q2, q3), color in zip(d(best.configurations), ["red", "blue"], strict=True):
        ax.plot(q2, q3, "o", color=color, markersize=8,
                label=f"$H^* = {best.value:.4f}$ at ({q2:.1f}°, {q3:.1f}°)")
    ax.set_xlabel("$q_2$ [deg]")
    ax.set_ylabel("$q_3$ [deg]")
    ax.set_aspect("equal")
    ax.set_xticks(np.arange(-180, 181, 45))
    ax.set_yticks(np.arange(-180, 181, 45))
    ax.set_title(f"Level curves of $H$ ({levels} levels)")
    ax.legend(loc="lower left", fontsize="small", framealpha=0.9)
    return fig


def plot_configurations(arm: Planar3R, qs, labels, colors=None, title: str = "") -> Figure:
    """The arm drawn in several configurations (rad) on one plane."""
    fig = Figure(figsize=(5, 5), layout="constrained")
    ax = fig.subplots()
    colors = colors or [None] * len(qs)
    for q, label, color in zip(qs, labels, colors, strict=True):
        draw_arm(ax, arm, q, label=label, **({"color": color} if color else {}))
    square_axes(ax, sum(arm.lengths), title)
    ax.legend(loc="lower left", fontsize="small")
    return fig


def plot_profiles(motion: Motion, V, A, n: int = 601, title: str = "") -> Figure:
    """Velocity (top row) and acceleration (bottom row) of each joint, one column per joint,
    in deg/s and deg/s^2, with the bounds dashed."""
    V = np.degrees(np.broadcast_to(V, (3,)))
    A = np.degrees(np.broadcast_to(A, (3,)))
    T = max(motion.T, 1e-9)
    t = np.linspace(0, T * 1.05, n)
    _, qd, qdd = motion.sample(t)
    fig = Figure(figsize=(12, 5.5), layout="constrained")
    axes = fig.subplots(2, 3, sharex=True)
    for i in range(3):
        case = motion.cases[i]
        for row, values, bound, unit in ((0, qd, V[i], "deg/s"), (1, qdd, A[i], "deg/s$^2$")):
            ax = axes[row, i]
            ax.plot(t, np.degrees(values[:, i]), color="tab:blue")
            ax.axhline(bound, color="tab:red", linestyle="--", linewidth=0.8)
            ax.axhline(-bound, color="tab:red", linestyle="--", linewidth=0.8)
            ax.set_ylim(-1.15 * bound, 1.15 * bound)
            ax.grid(True, linewidth=0.3)
            name = "\\dot q" if row == 0 else "\\ddot q"
            ax.set_ylabel(f"${name}_{i + 1}$ [{unit}]")
            if row == 0:
                T_i = motion.profiles[i].T
                ax.set_title(f"joint {i + 1}: case {case}, $T_{i + 1}$ = {T_i:.4g} s")
            else:
                ax.set_xlabel("t [s]")
    fig.suptitle(title or f"Minimum-time motion, T = {motion.T:.4g} s (bounds dashed)")
    return fig
