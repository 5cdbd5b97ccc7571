"""Pictures of the manipulability index H over (q2, q3): level curves and the 3D surface, drawn so
that the live explorers can move them in place, and the whole figure of the bonus exercise."""

from __future__ import annotations

import contourpy
import numpy as np
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from ..arm import Planar3R
from ..manipulability import GRID_STEP, manipulability_grid, singular_points_deg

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

def plot_manipulability(arm: Planar3R, step: float = GRID_STEP, levels: int = 30,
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
    sing = singular_points_deg()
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
