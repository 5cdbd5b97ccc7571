"""Pictures of the manipulability index H: over (q2, q3) as level curves and a 3D surface (drawn so
that the live explorers can move them in place) with its critical points, the whole figure of the
bonus exercise, and the pictures of notebook 02 and 03 (the velocity ellipse, the singular
configurations link by link, H along q1, the optimum for other proportions)."""

from __future__ import annotations

import math
from typing import Any, cast

import contourpy
import numpy as np
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.layout_engine import ConstrainedLayoutEngine
from matplotlib.ticker import MaxNLocator

from ..core import formats
from ..core.angles import wrap
from ..core.arm import Planar3R
from ..core.formats import length, listed, speed, vector
from ..core.kinematics import arm_scale
from ..core.manipulability import (
    GRID_STEP,
    manipulability_grid,
    singular_points_deg,
    velocity_ellipse,
)
from .basics import (
    draw_arm,
    draw_links,
    ellipse_xy,
    figure,
    finish,
    legend_below,
    square_axes,
)
from .lines import SimplifiedLines
from .surfaces import HeightField

#: Colour map of H everywhere (surface, level curves, colour bars).
MANIPULABILITY_CMAP = "viridis"

#: The two symmetric maximisers of H: the one with q2* > 0 in red, its mirror in blue.
OPTIMUM_COLORS = ("#D55E00", "#0072B2")

#: How the saddles of H (the passes between its peaks) are marked.
SADDLE_STYLE: dict[str, Any] = {"marker": "^", "color": "white", "markeredgecolor": "k",
                                "markersize": 8, "markeredgewidth": 1.5, "linestyle": "none"}

#: The colour of the velocity ellipse.
ELLIPSE_COLOR = "#D55E00"


def area_unit(lengths) -> tuple[tuple[float, float, float], float, str]:
    """How ``H`` of the arm ``lengths`` (m) is drawn: the arm at size 1
    (:func:`planar3r.core.kinematics.arm_scale`), the scale ``s`` by which its lengths were
    divided, and the unit of the drawn ``H`` for an axis label: ``m$^2$`` for an arm near size 1,
    ``$2^{2k}$ m$^2$`` (``s = 2^k``) otherwise, where ``H`` in m² would overflow or underflow.

    >>> area_unit((1, 0.5, 0.25))
    ((1, 0.5, 0.25), 1.0, 'm$^2$')
    >>> area_unit((1e155, 5e154, 2.5e154))[2]
    '$2^{1030}$ m$^2$'
    """
    scale = arm_scale(*lengths)
    if scale == 1:
        l1, l2, l3 = lengths
        return (l1, l2, l3), 1.0, "m$^2$"
    l1, l2, l3 = (float(v) / scale for v in lengths)
    return (l1, l2, l3), scale, f"$2^{{{2 * (math.frexp(scale)[1] - 1)}}}$ m$^2$"


def h_limit(h_max: float) -> float:
    """The top of an ``H`` axis holding ``h_max`` (m²): a little above it, or 1 when ``H`` is
    0 everywhere (an arm whose links' ratios exceed what floats hold).

    >>> h_limit(0.7955), h_limit(0.0)
    (0.835275, 1.0)
    """
    return 1.05 * h_max if h_max > 0 else 1.0


def manipulability_levels(h_max: float, n: int = 30) -> np.ndarray:
    """``n`` evenly spaced levels of ``H`` strictly between 0 and ``h_max`` (m^2).

    0 is left out (there ``H`` vanishes only at isolated points, the singularities) and so is
    ``h_max`` (reached only at the maximisers).

    >>> manipulability_levels(0.8, 3).tolist()
    [0.2, 0.4, 0.6000000000000001]
    """
    return np.linspace(0.0, h_max, n + 2)[1:-1]

def _level_lines(x, y, Z, levels: np.ndarray, line_type: contourpy.LineType) -> list:
    """contourpy's lines of ``Z`` at every level at once (``multi_lines``), in ``line_type``'s
    layout; the grid as in :func:`level_curves`."""
    generator = contourpy.contour_generator(np.asarray(x, dtype=float),
                                            np.asarray(y, dtype=float),
                                            np.asarray(Z, dtype=float), name="serial",
                                            line_type=line_type)
    return list(generator.multi_lines(levels))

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
    levels = np.asarray(levels, dtype=float)
    lines = _level_lines(x, y, Z, levels, contourpy.LineType.Separate)
    segments: list[np.ndarray] = []
    values: list[float] = []
    # LineType.Separate: for each level, a list of (n, 2) arrays
    for level, curves in zip(levels, cast("list[list[np.ndarray]]", lines), strict=True):
        segments.extend(curves)
        values.extend([float(level)] * len(curves))
    return segments, np.array(values)

def level_paths(x, y, Z, levels) -> tuple[list[np.ndarray], np.ndarray]:
    """The level curves of ``Z`` (as :func:`level_curves`), one polyline per level: its curves
    one after the other, a row of NaN between two (where a drawn line is lifted).

    What :func:`draw_level_curves` draws: one path per level, not per curve (for 03's 30 levels
    on the exam's grid, 30 paths instead of about 150), which matplotlib makes and draws faster.
    Levels without a curve are left out.

    Returns
    -------
    paths : list of ndarray of shape (m, 2)
    values : ndarray, shape (len(paths),)
        The level of each path.

    >>> x = np.arange(4.0)
    >>> Z = np.abs(x[None, :] - 1.5) + np.abs(x[:, None] - 1.5)  # a pyramid upside down
    >>> paths, values = level_paths(x, x, Z, [1.0, 9.0])
    >>> values.tolist(), len(paths[0]), np.isnan(paths[0]).any()
    ([1.0], 9, np.False_)
    """
    levels = np.asarray(levels, dtype=float)
    # LineType.ChunkCombinedNan, one chunk: for each level, ([points or None],)
    lines = cast("list[tuple[list[np.ndarray | None]]]",
                 _level_lines(x, y, Z, levels, contourpy.LineType.ChunkCombinedNan))
    paths: list[np.ndarray] = []
    values: list[float] = []
    for level, (chunks,) in zip(levels, lines, strict=True):
        if chunks[0] is not None:
            paths.append(chunks[0])
            values.append(float(level))
    return paths, np.array(values)

def draw_level_curves(ax: Axes, x, y, Z, levels, **style: Any) -> LineCollection:
    """Add the level curves of ``Z`` as one collection of lines coloured by level, a path per
    level (:func:`level_paths`), each path drawn simplified as a ``Line2D`` is
    (:class:`planar3r.plotting.lines.SimplifiedLines`).

    ``style`` goes to the collection (``cmap``, ``norm``, ``linewidths``...). Unlike
    ``ax.contour`` the result can be updated in place by :func:`set_level_curves`, which a live
    figure needs. Grid layout as in :func:`level_curves`.
    """
    defaults: dict[str, Any] = {"cmap": MANIPULABILITY_CMAP, "linewidths": 0.8}
    style = defaults | style
    lines = SimplifiedLines([], **style)
    set_level_curves(lines, x, y, Z, levels)
    ax.add_collection(lines, autolim=False)
    return lines

def set_level_curves(lines: LineCollection, x, y, Z, levels) -> None:
    """Replace the curves of a :func:`draw_level_curves` collection by those of a new ``Z``."""
    paths, values = level_paths(x, y, Z, levels)
    lines.set_segments(paths)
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

def draw_surface(ax, x, y, Z, **style) -> HeightField:
    """Add the surface ``z = Z`` (grid layout as in :func:`level_curves`, ``x`` and ``y``
    increasing) to 3D axes, each cell coloured by its mean height through ``cmap`` and ``norm``:
    a :class:`~planar3r.plotting.surfaces.HeightField`, its cells drawn in one pass from far to
    near; :func:`set_surface` moves it.

    Its cells, ``(nx - 1) (ny - 1)``, set the cost of drawing it: a live figure keeps the grid
    coarse (e.g. 41 x 41, every 9 deg) while its contour map stays fine.
    """
    style = {"cmap": MANIPULABILITY_CMAP} | style
    surface = HeightField(x, y, Z, **style)
    ax.add_collection(surface, autolim=False)
    return surface


def set_surface(surface: HeightField, x, y, Z) -> None:
    """Move a :func:`draw_surface` surface to new heights ``Z`` over the same grid ``x`` by
    ``y``, in place."""
    if not (np.array_equal(surface.x, np.asarray(x, dtype=float))
            and np.array_equal(surface.y, np.asarray(y, dtype=float))):
        raise ValueError("set_surface moves a surface over its own grid: x and y must be the "
                         "ones it was drawn over")
    surface.set_heights(Z)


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
    ax.set_zlim(0, h_limit(h_max))
    ax.set_xticks(np.arange(-180, 181, 90))
    ax.set_yticks(np.arange(-180, 181, 90))
    ax.zaxis.set_major_locator(MaxNLocator(4))
    ax.set_xlabel("$q_2$ [deg]")
    ax.set_ylabel("$q_3$ [deg]")
    ax.set_zlabel("$H$ [m$^2$]")
    if title:
        ax.set_title(title)

def wrapped_path_deg(path) -> tuple[np.ndarray, np.ndarray]:
    """A path of ``(q2, q3)`` (rad, shape (n, 2), not wrapped) in degrees, wrapped into
    [-180, 180]^2 and cut (NaN) where it leaves one side of the square to come in on the
    other, for ``ax.plot(*wrapped_path_deg(path))``."""
    d = np.degrees(wrap(np.asarray(path, dtype=float)))
    jump = np.abs(np.diff(d, axis=0)).max(axis=1) > 180
    cut = np.insert(d, np.flatnonzero(jump) + 1, np.nan, axis=0)
    return cut[:, 0], cut[:, 1]


def plot_manipulability(arm: Planar3R, step: float = GRID_STEP, levels: int = 30,
                        surface_step: float = 0.06, saddles: bool = True,
                        ridges: bool = True, maxima: bool = True) -> Figure:
    """``H(q2, q3)`` as a 3D surface and as a contour map, with its critical points.

    The contour map uses the grid of step ``step`` (rad) and ``levels`` evenly spaced levels
    between 0 and ``H*``; the surface a coarser grid of about ``surface_step`` (rad, rounded
    so that 0 and +-pi are nodes and the surface touches 0 at the singularities), enough for
    the eye. On both, the singular pairs (``H = 0``) are crossed and the two maximisers dotted
    (red, blue); with ``saddles`` the saddle points of
    :func:`planar3r.core.manipulability.critical_points` are marked by diamonds, and with ``ridges``
    the contour map shows the lines of steepest ascent from each saddle to the peaks (the
    ridges whose lowest points the saddles are). Without ``maxima`` neither the maximisers nor
    the value of ``H*`` are marked (the surface and the level curves alone, for the question of
    plotting ``H``).
    """
    true_best = arm.max_manipulability()
    # drawn for the arm at size 1, its H in units of the scale squared (area_unit)
    lengths, _, unit = area_unit(arm.lengths)
    arm = Planar3R(*lengths)
    q, H = manipulability_grid(*arm.lengths, step)
    qs = np.linspace(-np.pi, np.pi, 2 * round(np.pi / surface_step) + 1)
    Hs = arm.manipulability(qs[:, None], qs[None, :])
    best = arm.max_manipulability()
    critical = arm.manipulability_critical_points() if saddles or ridges else None
    norm = Normalize(0.0, h_limit(best.value) / 1.05)
    d = np.degrees
    sing = singular_points_deg()
    optima = d(best.configurations)
    fig = figure(9.6, 5.3)
    layout = fig.get_layout_engine()
    assert isinstance(layout, ConstrainedLayoutEngine)  # plotting.figure's
    layout.set(wspace=0.1)
    grid = fig.add_gridspec(1, 2, width_ratios=(1.05, 1))

    # Drawn in zorder, not by depth: the crosses under the surface (seen only where nothing
    # hides them), the maxima and saddles, on the surface, over it.
    ax3 = fig.add_subplot(grid[0], projection="3d", computed_zorder=False)
    ax3.plot(sing[:, 0], sing[:, 1], np.zeros(len(sing)), "kx", markersize=7,
             markeredgewidth=2, zorder=1)
    draw_surface(ax3, d(qs), d(qs), Hs.T, norm=norm, zorder=2)
    for (q2, q3), color in zip(optima if maxima else (), OPTIMUM_COLORS, strict=False):
        ax3.plot([q2], [q3], [best.value], "o", color=color, markeredgecolor="white",
                 markersize=8, zorder=3)
    if saddles and critical is not None:
        for p in critical.saddles:
            ax3.plot(*d(p.q)[:, None], [p.value], zorder=3, **SADDLE_STYLE)
    surface_axes(ax3, best.value, "Manipulability $H(q_2, q_3)$")
    ax3.set_zlabel(f"$H$ [{unit}]")
    # Where the two horizontal axes meet, -180 of one would touch 180 of the other: q3 starts
    # at -90. The H label is upright and the axis labels kept clear of the tick labels.
    ax3.set_yticks(np.arange(-90, 181, 90))
    ax3.view_init(elev=30, azim=-60)
    ax3.zaxis.set_rotate_label(False)
    ax3.xaxis.labelpad = ax3.yaxis.labelpad = 12
    ax3.zaxis.labelpad = 10

    ax = fig.add_subplot(grid[1])
    draw_level_curves(ax, d(q), d(q), H.T, manipulability_levels(best.value, levels),
                      norm=norm)
    fig.colorbar(ScalarMappable(norm, MANIPULABILITY_CMAP), ax=ax, label=f"$H$ [{unit}]",
                 shrink=0.85)
    if ridges and critical is not None:
        for k, ridge in enumerate(critical.ridges()):
            for path in ridge.paths:
                ax.plot(*wrapped_path_deg(path), "--", color="0.25", linewidth=1.1,
                        label="ridges: steepest ascent from a saddle" if k == 0 else None)
    ax.plot(sing[:, 0], sing[:, 1], "kx", markersize=8, markeredgewidth=2, clip_on=False,
            label="singular: $H = 0$", zorder=5)
    if saddles and critical is not None and critical.saddles:
        points = d(np.array([p.q for p in critical.saddles]))
        ax.plot(points[:, 0], points[:, 1], zorder=5, label="saddles", **SADDLE_STYLE)
    for (q2, q3), color in zip(optima if maxima else (), OPTIMUM_COLORS, strict=False):
        ax.plot(q2, q3, "o", color=color, markersize=9, markeredgecolor="white", zorder=6,
                label=f"$H^*$ = {formats.manipulability(true_best.value)} at "
                      f"{vector(np.radians([q2, q3]))}")
    manipulability_axes(ax, f"Level curves of $H$ ({levels} levels)")
    legend_below(fig, ax, ncols=2)
    return finish(fig)


def plot_H_along_q1(arm: Planar3R, shapes_deg) -> Figure:
    """``sqrt(det(J J^T))`` from the full Jacobian while ``q1`` turns a full circle, for a few
    shapes ``(q2, q3)`` (deg), each next to eq. (1)'s value (dashed): flat lines."""
    q1 = np.radians(np.linspace(-180, 180, 73))
    fig = figure(9.0, 4.0)
    ax = fig.subplots()
    for k, (q2, q3) in enumerate(shapes_deg):
        color = f"C{k}"
        qs = np.column_stack([q1, np.full_like(q1, np.radians(q2)),
                              np.full_like(q1, np.radians(q3))])
        J = arm.jacobian(qs)
        H = float(arm.manipulability(np.radians(q2), np.radians(q3)))
        ax.plot(np.degrees(q1), np.sqrt(np.linalg.det(J @ J.swapaxes(-1, -2))), "o",
                color=color, markersize=4,
                label=f"$\\sqrt{{\\det JJ^T}}$ at $(q_2, q_3)$ = {vector(np.radians([q2, q3]))}"
                      f": H = {formats.manipulability(H)}")
        ax.axhline(H, color=color, linewidth=1.2, linestyle="--")
    ax.plot([], [], "k--", linewidth=1.2, label="eq. (1), no $q_1$ in it")
    ax.set_xlabel("$q_1$ [deg]")
    ax.set_ylabel("$H$ [m$^2$]")
    ax.set_xticks(np.arange(-180, 181, 90))
    ax.set_xlim(-185, 185)
    ax.set_ylim(0, 1.0)
    ax.grid(True, linewidth=0.3)
    ax.set_title("H does not change when the whole arm turns with $q_1$")
    legend_below(fig, ncols=2)
    return finish(fig)


def plot_ellipses(arm: Planar3R, qs_deg, scale: float = 0.3, title: str = "") -> Figure:
    """The arm in a few configurations (deg) with its velocity manipulability ellipse
    ``{J qd : |qd| <= 1 rad/s}`` around the tip, drawn at ``scale`` m per m/s; the legend gives
    each one's semi-axes ``sigma1``, ``sigma2`` (m/s) and ``H = sigma1 sigma2`` (m^2)."""
    fig = figure(6.4, 7.4)
    ax = fig.subplots()
    reach = sum(arm.lengths)  # the scale of a semi-axis's round-off (m/s per rad/s), printed 0
    for k, q_deg in enumerate(qs_deg):
        color = f"C{k}"
        q = np.radians(q_deg)
        sigma, _ = velocity_ellipse(arm.jacobian(q))
        draw_arm(ax, arm, q, color=color, markersize=5,
                 label=f"q = {vector(q)}: σ = {listed(sigma, speed, scale=reach)}, "
                       f"H = {formats.manipulability(sigma[0] * sigma[1], scale=reach**2)}")
        ax.plot(*ellipse_xy(arm, q, scale=scale).T, color=color, linewidth=2)
    square_axes(ax, sum(arm.lengths),
                title or f"Velocity manipulability ellipses (drawn ×{formats.number(scale)})")
    legend_below(fig, ncols=1)
    return finish(fig)


def pair_label(q2: float, q3: float) -> str:
    """A pair of angles (rad) in whole degrees, +-180 for the angle pi (the same as -pi).

    >>> pair_label(0.0, np.pi)
    '(0°, ±180°)'
    """
    parts = []
    for a in (q2, q3):
        deg = round(float(np.degrees(wrap(a))))
        parts.append("±180°" if abs(deg) == 180 else f"{deg}°")
    return f"({parts[0]}, {parts[1]})"


def plot_singular_configurations(arm: Planar3R, q1: float = 0.0,
                                 ellipse_scale: float = 0.2) -> Figure:
    """The four singular configurations of
    :func:`planar3r.core.manipulability.singular_configurations` at the base angle ``q1`` (rad),
    link by link (:func:`~.basics.draw_links`: each link in its colour, joints numbered, a link
    folded back onto another drawn beside it, dashed), with the line through the base dashed and the
    velocity ellipse -- a segment across that line."""
    reach = sum(arm.lengths)
    fig = figure(9.0, 5.6)
    axes = fig.subplots(2, 2, sharex=True, sharey=True).ravel()
    c1, s1 = np.cos(q1), np.sin(q1)
    shown: list[np.ndarray] = []
    for ax, (q2, q3) in zip(axes, arm.singular_configurations(), strict=True):
        q = np.array([q1, q2, q3])
        ax.plot([-1.2 * reach * c1, 1.2 * reach * c1], [-1.2 * reach * s1, 1.2 * reach * s1],
                "k--", linewidth=1, label="line through the base")
        outline = ellipse_xy(arm, q, scale=ellipse_scale)
        ax.plot(outline[:, 0], outline[:, 1], color=ELLIPSE_COLOR, linewidth=2.5,
                label=f"velocity ellipse (×{formats.number(ellipse_scale)}): a segment")
        draw_links(ax, arm, q, lane_width=0.045 * reach)
        H = float(arm.manipulability(q2, q3))
        H_text = formats.manipulability(H, scale=reach**2)  # round-off printed 0
        ax.set_title(f"$(q_2, q_3)$ = {pair_label(q2, q3)}: H = {H_text}")
        ax.set_aspect("equal")
        ax.grid(True, linewidth=0.3)
        shown.append(np.vstack([arm.joint_positions(q), outline]))
    extent = np.vstack(shown)
    low, high = extent.min(axis=0) - 0.08 * reach, extent.max(axis=0) + 0.08 * reach
    axes[0].set_xlim(low[0], high[0])
    axes[0].set_ylim(low[1], high[1])
    for ax in axes[2:]:
        ax.set_xlabel("$x_0$ [m]")
    for ax in axes[::2]:
        ax.set_ylabel("$y_0$ [m]")
    fig.suptitle(f"$\\ell$ = {vector(arm.lengths, length)}, $q_1$ = {formats.angle(q1)}: the "
                 "four singular configurations")
    legend_below(fig, axes[:1], ncols=3)
    return finish(fig)


def plot_equal_link_optima(ells) -> Figure:
    """The optimal configuration (at ``q1 = 0``) of arms with three equal links of each length
    in ``ells`` (m): scaled copies of one another."""
    fig = figure(6.0, 6.6)
    ax = fig.subplots()
    for k, ell in enumerate(ells):
        equal = Planar3R(ell, ell, ell)
        best = equal.max_manipulability()
        draw_arm(ax, equal, [0.0, *best.configurations[0]], color=f"C{k + 2}",
                 label=f"$\\ell$ = {length(ell)}: {vector(best.configurations[0])}, $H^*$ = "
                       f"{formats.manipulability(best.value)}")
    square_axes(ax, 3 * max(ells), "Optimal arms with equal links, at $q_1 = 0$")
    legend_below(fig, ncols=1)
    return finish(fig)


def plot_maximiser_path(l1: float, l2: float, l3_values, mark_l3: float | None = None) -> Figure:
    """Where the maximiser ``(q2*, q3*)`` (deg) goes as ``l3`` runs over ``l3_values`` (m) with
    ``l1``, ``l2`` fixed, coloured by ``l3``; ``mark_l3`` (e.g. the exam's) is ringed, and the
    optimum of equal links is a square for comparison."""
    l3_values = np.asarray(l3_values, dtype=float)
    path = np.degrees([Planar3R(l1, l2, l3).max_manipulability().configurations[0]
                       for l3 in l3_values])
    fig = figure(6.6, 6.0)
    ax = fig.subplots()
    points = ax.scatter(path[:, 0], path[:, 1], c=l3_values, cmap="plasma", s=28,
                        label=f"$(q_2^*, q_3^*)$ for $\\ell$ = ({length(l1, unit=False)}, "
                              f"{length(l2, unit=False)}, $\\ell_3$) m")
    fig.colorbar(points, ax=ax, label="$\\ell_3$ [m]")
    if mark_l3 is not None:
        mark = np.degrees(Planar3R(l1, l2, mark_l3).max_manipulability().configurations[0])
        ax.plot(*mark, "o", color=OPTIMUM_COLORS[0], markersize=11, markeredgecolor="white",
                label=f"$\\ell_3$ = {length(mark_l3)}")
    unit = np.degrees(Planar3R(1, 1, 1).max_manipulability().configurations[0])
    ax.plot(*unit, "s", color="#E69F00", markersize=9, label="equal links, any length")
    ax.set_xlim(0, 120)
    ax.set_ylim(0, 120)
    ax.set_xticks(np.arange(0, 121, 30))
    ax.set_yticks(np.arange(0, 121, 30))
    ax.set_aspect("equal")
    ax.set_xlabel("$q_2^*$ [deg]")
    ax.set_ylabel("$q_3^*$ [deg]")
    ax.grid(True, linewidth=0.3)
    ax.set_title("The maximiser moves with the proportions")
    legend_below(fig, ncols=1)
    return finish(fig)
