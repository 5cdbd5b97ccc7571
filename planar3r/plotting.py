"""Pictures of the arm, its workspaces, its manipulability and its trajectories.

Two layers: small drawing functions that add artists to given axes and can later move them in
place (used by the live explorers too), and ``plot_*`` functions that return a whole labelled
:class:`~matplotlib.figure.Figure` (used by the notebooks' static figures, the command line and
the README's pictures). Figures are made without pyplot, so none is left open in a global state;
in a notebook a returned figure is displayed as an image. Angles shown are in degrees.
"""

from __future__ import annotations

from typing import NamedTuple

import contourpy
import matplotlib
import numpy as np
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import PathPatch
from matplotlib.path import Path
from matplotlib.ticker import MaxNLocator
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from .angles import wrap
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
    draw_arm(ax, arm, innermost_configuration(arm), color="tab:orange", label="folded: inner rim")
    square_axes(ax, sum(arm.lengths), "Primary workspace")
    ax.legend(loc="lower left", fontsize="small")


def innermost_configuration(arm: Planar3R) -> np.ndarray:
    """A configuration (rad) that puts the tip on the inner rim of the primary workspace.

    With a hole (``r1 > 0``) the arm is folded onto the ray ``q1 = pi``; without one, the tip is
    on the base, the links closing a triangle (found by inverse kinematics).

    Examples
    --------
    >>> innermost_configuration(Planar3R(1, 0.5, 0.25)).tolist()   # tip at (-0.25, 0)
    [3.141592653589793, 3.141592653589793, 0.0]
    """
    inner = arm.primary_workspace().annuli[0][0]
    for q in ([np.pi, 0.0, np.pi], [np.pi, np.pi, 0.0], [np.pi, np.pi, np.pi],
              [np.pi, 0.0, 0.0]):
        if abs(np.hypot(*arm.fk(q)[:2]) - inner) < 1e-9:
            return np.array(q)
    # The inner rim is the base itself: bend the last links so the tip lands on it.
    for phi in np.linspace(-np.pi, np.pi, 73):
        solutions = arm.ik(0.0, 0.0, phi)
        if len(solutions):
            return solutions[0]
    return np.array([np.pi, np.pi, 0.0])


class RimPose(NamedTuple):
    """The arm with its tip on one rim of the secondary workspace.

    Attributes
    ----------
    radius : float
        Distance of the tip from the base, m.
    angle : float
        Direction of the ray from the base through the tip, rad.
    q : ndarray, shape (3,)
        The configuration, rad.
    """

    radius: float
    angle: float
    q: np.ndarray


def secondary_rim_configurations(arm: Planar3R) -> list[RimPose]:
    """One configuration per rim of the secondary workspace, with the orientation that is only
    just reachable there: the last link lies along the ray through the tip and the wrist sits
    on a circle of the sub-arm's annulus ``[|l1 - l2|, l1 + l2]`` (dashed in the figures).

    On a rim at distance ``rho`` the wrist is at ``rho + l3`` from the base (last link pointing
    back at the base, ``phi = angle + pi``) or at ``|rho - l3|`` (last link pointing outwards,
    ``phi = angle``); the one that lands on the sub-arm's boundary is chosen. Rims are placed,
    from the outermost in, on the rays at 0, 180, 90 and -90 deg, so their drawings don't overlap.
    The base itself (a rim of radius 0) is left out.

    Examples
    --------
    >>> [(p.radius, round(float(np.degrees(p.angle)))) for p in
    ...  secondary_rim_configurations(Planar3R(1, 0.5, 0.25))]
    [(1.25, 0), (0.75, 180)]
    >>> arm = Planar3R(1, 0.5, 0.25)
    >>> [float(np.hypot(*arm.joint_positions(p.q)[2]).round(12))     # the wrists: on ra, Ra
    ...  for p in secondary_rim_configurations(arm)]
    [1.5, 0.5]
    """
    l3 = arm.l3
    ra, Ra = arm.auxiliary_workspace().annuli[0]
    rims = sorted({r for piece in arm.secondary_workspace().annuli for r in piece if r > 0},
                  reverse=True)
    poses = []
    for radius, angle in zip(rims, (0.0, np.pi, np.pi / 2, -np.pi / 2), strict=False):
        # (distance of the wrist from the base, orientation) for the two last-link directions
        options = [(radius + l3, angle + np.pi), (abs(radius - l3), angle)]
        _, phi = min(options, key=lambda o: min(abs(o[0] - ra), abs(o[0] - Ra)))
        solutions = arm.ik(radius * np.cos(angle), radius * np.sin(angle), wrap(phi))
        if len(solutions):
            poses.append(RimPose(float(radius), float(angle), solutions[0]))
    return poses


def plot_secondary_workspace(arm: Planar3R, ax: Axes, wrist_circles: bool = False) -> None:
    """The secondary workspace over the primary, with the auxiliary two-link annulus dashed and
    the arm on each rim of the secondary workspace, its last link along the ray (see
    :func:`secondary_rim_configurations`).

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
    for k, pose in enumerate(secondary_rim_configurations(arm)):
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


# -- manipulability: building blocks --------------------------------------------------------
#: Colour map of H everywhere (surface, level curves, colour bars).
MANIPULABILITY_CMAP = "viridis"

#: The two symmetric maximisers of H: the one with q2* > 0 in red, its mirror in blue.
OPTIMUM_COLORS = ("tab:red", "tab:blue")


def manipulability_levels(h_max: float, n: int = 30) -> np.ndarray:
    """``n`` evenly spaced levels of ``H`` strictly between 0 and ``h_max`` (m^2).

    0 is left out (there ``H`` vanishes only at isolated points, the singularities) and so is
    ``h_max`` (reached only at the maximisers).

    >>> manipulability_levels(0.8, 3).tolist()
    [0.2, 0.4, 0.6000000000000001]
    """
    return np.linspace(0.0, h_max, n + 2)[1:-1]


def level_curves(x, y, Z, levels) -> tuple[list[np.ndarray], np.ndarray]:
    """The level curves of ``Z`` over the grid ``x`` (columns) by ``y`` (rows).

    Parameters
    ----------
    x : array_like, shape (nx,)
    y : array_like, shape (ny,)
    Z : array_like, shape (ny, nx)
        Values on the grid, matplotlib's layout (``Z[i, j]`` at ``(x[j], y[i])``).
    levels : array_like, shape (n,)

    Returns
    -------
    segments : list of ndarray of shape (m, 2)
        Every curve as a polyline (closed ones repeat their first point).
    values : ndarray, shape (len(segments),)
        The level of each curve.
    """
    generator = contourpy.contour_generator(np.asarray(x, dtype=float),
                                            np.asarray(y, dtype=float),
                                            np.asarray(Z, dtype=float), name="serial",
                                            line_type=contourpy.LineType.Separate)
    levels = np.asarray(levels, dtype=float)
    segments: list[np.ndarray] = []
    values: list[float] = []
    for level, curves in zip(levels, generator.multi_lines(levels), strict=True):
        segments.extend(curves)
        values.extend([float(level)] * len(curves))
    return segments, np.array(values)


def draw_level_curves(ax: Axes, x, y, Z, levels, **style) -> LineCollection:
    """Add the level curves of ``Z`` as one :class:`LineCollection` coloured by level.

    ``style`` goes to the collection (``cmap``, ``norm``, ``linewidths``...). Unlike
    ``ax.contour`` the result can be updated in place by :func:`set_level_curves`, which a live
    figure needs. Grid layout as in :func:`level_curves`.
    """
    style = {"cmap": MANIPULABILITY_CMAP, "linewidths": 0.8} | style
    lines = LineCollection([], **style)
    set_level_curves(lines, x, y, Z, levels)
    ax.add_collection(lines, autolim=False)
    return lines


def set_level_curves(lines: LineCollection, x, y, Z, levels) -> None:
    """Replace the curves of a :func:`draw_level_curves` collection by those of a new ``Z``."""
    segments, values = level_curves(x, y, Z, levels)
    lines.set_segments(segments)
    lines.set_array(values)


def surface_quads(x, y, Z) -> np.ndarray:
    """The quadrilaterals of the surface ``z = Z`` over the grid ``x`` (columns) by ``y`` (rows).

    Returns an array of shape ``((ny - 1) * (nx - 1), 4, 3)``: corners ``(x, y, z)`` of each cell.

    >>> surface_quads([0, 1], [0, 2], [[0, 1], [2, 3]]).tolist()
    [[[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [1.0, 2.0, 3.0], [0.0, 2.0, 2.0]]]
    """
    X, Y = np.meshgrid(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
    P = np.stack([X, Y, np.asarray(Z, dtype=float)], axis=-1)
    corners = (P[:-1, :-1], P[:-1, 1:], P[1:, 1:], P[1:, :-1])
    return np.stack(corners, axis=-2).reshape(-1, 4, 3)


def draw_surface(ax, x, y, Z, **style) -> Poly3DCollection:
    """Add the surface ``z = Z`` (grid layout as in :func:`level_curves`) to 3D axes, each cell
    coloured by its mean height through ``cmap`` and ``norm``; :func:`set_surface` updates it.

    The polygon count, ``(nx - 1) (ny - 1)``, sets the cost of drawing it: a live figure keeps
    the grid coarse (e.g. 41 x 41, every 9 deg) while its contour map stays fine.
    """
    style = {"cmap": MANIPULABILITY_CMAP, "linewidths": 0, "edgecolors": "none",
             "antialiased": False} | style
    surface = Poly3DCollection(surface_quads(x, y, Z), **style)
    set_surface(surface, x, y, Z)
    ax.add_collection3d(surface, autolim=False)
    return surface


def set_surface(surface: Poly3DCollection, x, y, Z) -> None:
    """Move a :func:`draw_surface` surface to new heights ``Z``, in place."""
    quads = surface_quads(x, y, Z)
    surface.set_verts(quads)
    surface.set_array(quads[:, :, 2].mean(axis=1))


def singular_points(arm: Planar3R) -> np.ndarray:
    """Every singular ``(q2, q3)`` in the square [-180, 180]^2 deg, shape (9, 2) in deg: the
    four pairs of :meth:`Planar3R.singular_configurations` with their copies at -180 deg."""
    sing = np.degrees(arm.singular_configurations())
    sing = np.concatenate([sing, sing * [-1, 1], sing * [1, -1], -sing])
    return np.unique(sing, axis=0)


def manipulability_axes(ax: Axes, title: str = "", tick_step: float = 90) -> None:
    """The ``(q2, q3)`` plane in degrees, [-180, 180]^2, ticks every ``tick_step`` deg."""
    ax.set_xlim(-180, 180)
    ax.set_ylim(-180, 180)
    ax.set_aspect("equal")
    ax.set_xticks(np.arange(-180, 181, tick_step))
    ax.set_yticks(np.arange(-180, 181, tick_step))
    ax.set_xlabel("$q_2$ [deg]")
    ax.set_ylabel("$q_3$ [deg]")
    if title:
        ax.set_title(title)


def surface_axes(ax, h_max: float, title: str = "") -> None:
    """3D axes for ``H(q2, q3)``: ``q2, q3`` in degrees, ``H`` from 0 to a little above
    ``h_max`` in m^2."""
    ax.set_xlim(-180, 180)
    ax.set_ylim(-180, 180)
    ax.set_zlim(0, 1.05 * h_max)
    ax.set_xticks(np.arange(-180, 181, 90))
    ax.set_yticks(np.arange(-180, 181, 90))
    ax.zaxis.set_major_locator(MaxNLocator(4))
    ax.set_xlabel("$q_2$ [deg]")
    ax.set_ylabel("$q_3$ [deg]")
    ax.set_zlabel("$H$ [m$^2$]")
    if title:
        ax.set_title(title)


def plot_manipulability(arm: Planar3R, step: float = 0.02, levels: int = 30,
                        surface_step: float = 0.06) -> Figure:
    """``H(q2, q3)`` as a 3D surface and as a contour map, with the maxima and singularities.

    The contour map uses the grid of step ``step`` (rad) and ``levels`` evenly spaced levels
    between 0 and ``H*``; the surface a coarser grid of about ``surface_step`` (rad, rounded
    so that 0 and +-pi are nodes and the surface touches 0 at the singularities), enough for
    the eye. Singular pairs are crossed, the two maximisers dotted (red, blue), on both.
    """
    q, H = manipulability_grid(*arm.lengths, step)
    qs = np.linspace(-np.pi, np.pi, 2 * round(np.pi / surface_step) + 1)
    Hs = arm.manipulability(qs[:, None], qs[None, :])
    best = arm.max_manipulability()
    norm = Normalize(0.0, best.value)
    d = np.degrees
    sing = singular_points(arm)
    optima = d(best.configurations)
    fig = Figure(figsize=(12, 5), layout="constrained")

    # Drawn in zorder, not by depth: the crosses under the surface (seen only where nothing
    # hides them), the maxima, on the peaks, over it.
    ax3 = fig.add_subplot(1, 2, 1, projection="3d", computed_zorder=False)
    ax3.plot(sing[:, 0], sing[:, 1], np.zeros(len(sing)), "kx", markersize=7,
             markeredgewidth=2, zorder=1)
    draw_surface(ax3, d(qs), d(qs), Hs.T, norm=norm, zorder=2)
    for (q2, q3), color in zip(optima, OPTIMUM_COLORS, strict=True):
        ax3.plot([q2], [q3], [best.value], "o", color=color, markeredgecolor="white", zorder=3)
    surface_axes(ax3, best.value, "Manipulability $H(q_2, q_3)$")

    ax = fig.add_subplot(1, 2, 2)
    draw_level_curves(ax, d(q), d(q), H.T, manipulability_levels(best.value, levels),
                      norm=norm)
    fig.colorbar(ScalarMappable(norm, MANIPULABILITY_CMAP), ax=ax, label="$H$ [m$^2$]")
    ax.plot(sing[:, 0], sing[:, 1], "kx", markersize=8, markeredgewidth=2, clip_on=False,
            label="singular: $H = 0$")
    for (q2, q3), color in zip(optima, OPTIMUM_COLORS, strict=True):
        ax.plot(q2, q3, "o", color=color, markersize=8, markeredgecolor="white",
                label=f"$H^* = {best.value:.4f}$ m$^2$ at ({q2:.1f}°, {q3:.1f}°)")
    manipulability_axes(ax, f"Level curves of $H$ ({levels} levels)", tick_step=45)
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


# -- trajectories: building blocks ---------------------------------------------------------
BOUND_STYLE = {"color": "tab:red", "linestyle": "--", "linewidth": 0.8}


def profile_grid(fig: Figure, subplot_spec=None) -> np.ndarray:
    """A 2x3 grid of axes sharing the time axis: velocity (top row) and acceleration (bottom
    row), one column per joint, labelled in deg/s, deg/s^2 and s. Shape (2, 3).

    ``subplot_spec`` (e.g. ``gridspec[:, 1:]``) puts the grid inside part of a larger figure."""
    grid = subplot_spec.subgridspec(2, 3) if subplot_spec is not None else fig.add_gridspec(2, 3)
    axes = grid.subplots(sharex=True, squeeze=False)
    for i in range(3):
        for row, name, unit in ((0, "\\dot q", "deg/s"), (1, "\\ddot q", "deg/s$^2$")):
            axes[row, i].grid(True, linewidth=0.3)
            axes[row, i].set_ylabel(f"${name}_{i + 1}$ [{unit}]")
        axes[1, i].set_xlabel("t [s]")
    return axes


def profile_times(motion: Motion, n: int = 601) -> np.ndarray:
    """``n`` sample times (s) over ``[0, 1.05 T]``: the motion and a little rest after it."""
    return np.linspace(0, max(motion.T, 1e-9) * 1.05, n)


def draw_profiles(axes: np.ndarray, motion: Motion, t, **style) -> np.ndarray:
    """Add each joint's velocity and acceleration (deg/s, deg/s^2) at the times ``t`` (s) to a
    :func:`profile_grid`; return the lines, shape (2, 3), for :func:`set_profiles`."""
    style = {"color": "tab:blue"} | style
    lines = np.empty((2, 3), dtype=object)
    for row in range(2):
        for i in range(3):
            (lines[row, i],) = axes[row, i].plot([], [], **style)
    set_profiles(lines, motion, t)
    for ax in axes.flat:
        ax.relim()
        ax.autoscale_view()
    return lines


def set_profiles(lines: np.ndarray, motion: Motion | None, t) -> None:
    """Move lines drawn by :func:`draw_profiles` to ``motion`` (``None``: empty lines)."""
    if motion is None:
        for line in lines.flat:
            line.set_data([], [])
        return
    t = np.asarray(t, dtype=float)
    _, qd, qdd = motion.sample(t)
    for row, values in enumerate((qd, qdd)):
        for i in range(3):
            lines[row, i].set_data(t, np.degrees(values[:, i]))


def draw_bounds(axes: np.ndarray, V, A, **style) -> np.ndarray:
    """Add the bounds ``+-V_i`` and ``+-A_i`` (rad/s, rad/s^2; drawn in degrees) as dashed lines
    across a :func:`profile_grid`, and fit the y-limits; return the lines, shape (2, 3, 2)."""
    style = BOUND_STYLE | style
    lines = np.empty((2, 3, 2), dtype=object)
    for row in range(2):
        for i in range(3):
            for k in range(2):
                lines[row, i, k] = axes[row, i].axhline(0.0, **style)
    set_bounds(lines, V, A)
    return lines


def set_bounds(lines: np.ndarray, V, A) -> None:
    """Move the bound lines of :func:`draw_bounds` to new ``V``, ``A`` (rad/s, rad/s^2) and set
    each axes' y-limits to 1.15 times its bound."""
    bounds = np.degrees([np.broadcast_to(V, (3,)), np.broadcast_to(A, (3,))])
    for row in range(2):
        for i in range(3):
            b = float(bounds[row, i])
            lines[row, i, 0].set_ydata([b, b])
            lines[row, i, 1].set_ydata([-b, -b])
            lines[row, i, 0].axes.set_ylim(-1.15 * b, 1.15 * b)


def joint_title(motion: Motion, i: int) -> str:
    """``'joint 1: case c, $T_1$ = 1.19 s'``: joint ``i`` (0-based) of a motion."""
    return f"joint {i + 1}: case {motion.cases[i]}, $T_{i + 1}$ = {motion.profiles[i].T:.4g} s"


# -- trajectories: whole figures ------------------------------------------------------------
def plot_profiles(motion: Motion, V, A, n: int = 601, title: str = "") -> Figure:
    """Velocity (top row) and acceleration (bottom row) of each joint, one column per joint,
    in deg/s and deg/s^2, with the bounds dashed."""
    fig = Figure(figsize=(12, 5.5), layout="constrained")
    axes = profile_grid(fig)
    draw_profiles(axes, motion, profile_times(motion, n))
    draw_bounds(axes, V, A)
    for i in range(3):
        axes[0, i].set_title(joint_title(motion, i))
    fig.suptitle(title or f"Minimum-time motion, T = {motion.T:.4g} s (bounds dashed)")
    return fig


def plot_profiles_compared(motions, labels, V, A, n: int = 601, title: str = "") -> Figure:
    """The profiles of several motions overlaid on one :func:`profile_grid` (the first solid,
    the others dashed), each joint's case and time per motion in its column's title."""
    motions, labels = list(motions), list(labels)
    fig = Figure(figsize=(12, 5.8), layout="constrained")
    axes = profile_grid(fig)
    t = profile_times(max(motions, key=lambda m: m.T), n)
    styles = [{"linewidth": 2.2}, {"linestyle": "--", "linewidth": 1.6}, {"linestyle": ":"}]
    for k, (motion, label) in enumerate(zip(motions, labels, strict=True)):
        lines = draw_profiles(axes, motion, t, color=f"C{k}", **styles[min(k, 2)])
        lines[0, 0].set_label(label)
    draw_bounds(axes, V, A)
    for i in range(3):
        parts = [f"case {m.cases[i]}, {m.profiles[i].T:.4g} s" for m in motions]
        axes[0, i].set_title(f"joint {i + 1}: " + " | ".join(parts), fontsize="small")
    fig.legend(loc="outside lower center", ncols=len(motions), fontsize="small")
    fig.suptitle(title or "Profiles compared (bounds dashed); titles: case, $T_i$ per motion")
    return fig


def plot_joint_positions(motion: Motion, n: int = 301, title: str = "") -> Figure:
    """Each joint's position over time (deg), with its goal dotted and its end time marked."""
    fig = Figure(figsize=(7, 3.8), layout="constrained")
    ax = fig.subplots()
    t = profile_times(motion, n)
    q, _, _ = motion.sample(t)
    end = motion.q_start + motion.delta
    for i in range(3):
        color = f"C{i}"
        ax.plot(t, np.degrees(q[:, i]), color=color, label=f"$q_{i + 1}$")
        ax.axhline(np.degrees(end[i]), color=color, linestyle=":", linewidth=0.8)
        T_i = motion.profiles[i].T
        ax.plot([T_i], [np.degrees(end[i])], "o", color=color, markersize=5)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("joint angle [deg]")
    ax.grid(True, linewidth=0.3)
    ax.legend(loc="best", fontsize="small")
    ax.set_title(title or "Joint positions (dots: each joint's end time $T_i$)")
    return fig


def plot_tip_path(arm: Planar3R, motion: Motion, n: int = 301, ghosts: int = 6) -> Figure:
    """Where the motion takes the end-effector: its path in the plane (with the arm at a few
    instants) and its orientation ``phi(t)`` in degrees."""
    fig = Figure(figsize=(10, 4.2), layout="constrained")
    plane, orient = fig.subplots(1, 2)
    t = profile_times(motion, n)
    q, _, _ = motion.sample(t)
    pose = arm.fk(q)
    instants = np.linspace(0, motion.T, ghosts)
    colors = matplotlib.colormaps["viridis"](np.linspace(0, 0.9, ghosts))
    for tk, color in zip(instants, colors, strict=True):
        qk = motion.sample([tk])[0][0]
        draw_arm(plane, arm, qk, color=color, linewidth=1.5, markersize=3, alpha=0.8,
                 label=f"arm at t = {tk:.2f} s" if tk in (instants[0], instants[-1]) else None)
    plane.plot(pose[:, 0], pose[:, 1], color="tab:orange", linewidth=2.5,
               label="end-effector path")
    plane.plot(*pose[0, :2], "o", color="tab:green", label="start $p_A$")
    plane.plot(*pose[-1, :2], "s", color="tab:red", label="goal $p_B$")
    square_axes(plane, sum(arm.lengths), "End-effector path")
    zoom_on_motion(plane, arm, q)
    plane.legend(loc="lower left", fontsize="small")
    phi = np.degrees(np.unwrap(pose[:, 2]))
    orient.plot(t, phi, color="tab:purple", label="$\\phi(t) = q_1 + q_2 + q_3$")
    orient.axhline(np.degrees(pose[0, 2]), color="0.4", linestyle=":", label="$\\phi_A$")
    k = int(np.argmax(np.abs(phi - phi[0])))
    orient.plot(t[k], phi[k], "o", color="tab:purple",
                label=f"largest deviation {phi[k] - phi[0]:.1f}° at t = {t[k]:.2f} s")
    orient.set_xlabel("t [s]")
    orient.set_ylabel("$\\phi$ [deg]")
    orient.grid(True, linewidth=0.3)
    orient.legend(loc="best", fontsize="small")
    orient.set_title("End-effector orientation")
    return fig


def zoom_on_motion(ax: Axes, arm: Planar3R, q, margin: float = 0.1) -> None:
    """Square limits around everything the arm touches at the configurations ``q`` (rad,
    shape (n, 3)), base included, plus ``margin`` times its reach."""
    points = arm.joint_positions(q).reshape(-1, 2)
    low, high = points.min(axis=0), points.max(axis=0)
    center, half = (low + high) / 2, (high - low).max() / 2 + margin * sum(arm.lengths)
    ax.set_xlim(center[0] - half, center[0] + half)
    ax.set_ylim(center[1] - half, center[1] + half)


def motion_animation(arm: Planar3R, motion: Motion, frames: int = 40, dpi: float = 60,
                     size: float = 4.0):
    """A :class:`~matplotlib.animation.FuncAnimation` of the arm moving (``frames`` instants over
    ``[0, T]``), on a figure without pyplot; in a notebook show ``HTML(anim.to_jshtml())``.

    The end-effector's path so far is traced; the title gives the time."""
    from matplotlib.animation import FuncAnimation

    fig = Figure(figsize=(size, size), dpi=dpi, layout="constrained")
    ax = fig.subplots()
    times = np.linspace(0, motion.T, frames)
    q, _, _ = motion.sample(times)
    tip = arm.fk(q)[:, :2]
    square_axes(ax, sum(arm.lengths))
    zoom_on_motion(ax, arm, q)
    draw_arm(ax, arm, q[-1], color="0.75", linewidth=1.5, label="goal")
    line = draw_arm(ax, arm, q[0], label="arm")
    (trace,) = ax.plot([], [], color="tab:orange", linewidth=1.5, label="end-effector path")
    title = ax.set_title("")
    ax.legend(loc="upper left", fontsize="x-small")

    def frame(k: int):
        set_arm(line, arm, q[k])
        trace.set_data(tip[: k + 1, 0], tip[: k + 1, 1])
        title.set_text(f"t = {times[k]:.2f} s of T = {motion.T:.3g} s")
        return line, trace, title

    return FuncAnimation(fig, frame, frames=frames, interval=1000 * motion.T / max(frames - 1, 1))
