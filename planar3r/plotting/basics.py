"""Building blocks shared by every picture: the collection's colours and sizes, the arm as a line
through its joints (or link by link, with numbered joints), circles, the velocity ellipse, and
square axes in metres.

Static figures are sized for a notebook cell or a projector: at most :data:`MAX_WIDTH` inches
wide at :data:`DPI` dots per inch (960 px), every text at least 10 pt.
"""

from __future__ import annotations

import decimal
import math
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure, FigureBase
from matplotlib.lines import Line2D

from ..core.arm import Planar3R
from ..core.formats import length, vector
from ..core.manipulability import velocity_ellipse
from ..core.tolerances import (
    DRAWN_ZERO_RTOL,
    LINK_OVERLAP_RTOL,
    ROUND_LIMIT_RTOL,
    TIP_ON_BASE_RTOL,
)

#: The Okabe-Ito palette (Okabe and Ito, 2008): colours that readers with any common colour-vision
#: deficiency tell apart; the figures use these (and line styles, markers and labels besides).
OKABE_ITO = {"orange": "#E69F00", "sky blue": "#56B4E9", "bluish green": "#009E73",
             "yellow": "#F0E442", "blue": "#0072B2", "vermillion": "#D55E00",
             "reddish purple": "#CC79A7", "black": "#000000"}

WORKSPACE_COLOR = "0.8"
SECONDARY_COLOR = "0.45"
ARM_COLOR = "#0072B2"

#: One colour per link (1, 2, 3), in the pictures that tell the links apart.
LINK_COLORS = ("#0072B2", "#E69F00", "#009E73")

#: Resolution of the static figures (notebooks and README), dots per inch.
DPI = 100

#: The widest static figure, in inches: 960 px at :data:`DPI`, as wide as a notebook cell.
MAX_WIDTH = 9.6


def figure(width: float, height: float) -> Figure:
    """An empty static figure of ``width`` x ``height`` inches (at most :data:`MAX_WIDTH` wide)
    with constrained layout, at :data:`DPI`, made without pyplot."""
    return Figure(figsize=(min(width, MAX_WIDTH), height), dpi=DPI, layout="constrained")


def save_png(fig: Figure, path, dpi: float = DPI) -> None:
    """Write ``fig`` to ``path`` (a file name or a binary file) as a PNG at ``dpi``, through the
    Agg canvas whatever the default backend, without the software's name in its metadata (the
    same bytes on every machine with the same libraries). The one writer of the collection's
    static figures: the README's (:mod:`planar3r.figures`) and a solution's (``planar3r solve
    --figures``).

    >>> import io
    >>> buffer = io.BytesIO()
    >>> save_png(figure(2, 1), buffer)
    >>> buffer.getvalue()[:4]
    b'\x89PNG'
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    fig.savefig(path, format="png", dpi=dpi, metadata={"Software": None})


def finish(fig: Figure) -> Figure:
    """Lay the figure out once before it is shown: constrained layout needs the size of a legend
    placed outside the axes, known only after a first draw (a notebook draws a figure once)."""
    fig.draw_without_rendering()
    return fig


def circle_points(radius: float, n: int = 181, reverse: bool = False) -> np.ndarray:
    """``n`` points of the circle of ``radius`` (m) about the origin, shape ``(n, 2)``, the
    first and last the same (counter-clockwise; clockwise if ``reverse``: a hole in a path).

    >>> circle_points(2.0, 5).round(12).tolist()
    [[2.0, 0.0], [0.0, 2.0], [-2.0, 0.0], [-0.0, -2.0], [2.0, -0.0]]
    """
    t = np.linspace(0, 2 * np.pi, n)
    if reverse:
        t = t[::-1]
    return radius * np.column_stack([np.cos(t), np.sin(t)])

def circle_xy(radius: float, center=(0.0, 0.0), n: int = 181) -> tuple[np.ndarray, np.ndarray]:
    """Points of a circle, for ``ax.plot(*circle_xy(r))``."""
    ring = circle_points(radius, n) + np.asarray(center, dtype=float)
    return ring[:, 0], ring[:, 1]

def draw_arm(ax: Axes, arm: Planar3R, q, **style: Any) -> Line2D:
    """Add the arm at configuration ``q`` (rad) as a line through base, joints and tip."""
    defaults: dict[str, Any] = {"color": ARM_COLOR, "marker": "o", "linewidth": 3,
                                "markersize": 6, "markerfacecolor": "white",
                                "solid_capstyle": "round"}
    style = defaults | style
    points = arm.joint_positions(q)
    (line,) = ax.plot(points[:, 0], points[:, 1], **style)
    return line

def set_arm(line: Line2D, arm: Planar3R, q) -> None:
    """Move an arm drawn by :func:`draw_arm` to configuration ``q`` (rad)."""
    points = arm.joint_positions(q)
    line.set_data(points[:, 0], points[:, 1])

def _lanes(points: np.ndarray) -> list[int]:
    """For each link (segment ``points[k] -> points[k + 1]``), the lowest "lane" (0, 1, ...) in
    which it overlaps no earlier link lying in that lane: links folded back onto one another get
    different lanes, so that they can be drawn side by side."""
    lanes: list[int] = []
    scale = max(float(np.abs(points).max()), DRAWN_ZERO_RTOL)
    for k in range(len(points) - 1):
        a, b = points[k], points[k + 1]
        taken = set()
        for j in range(k):
            c, d = points[j], points[j + 1]
            u = b - a
            length = float(np.hypot(*u))
            if length < DRAWN_ZERO_RTOL * scale:
                continue
            u = u / length
            cross = [abs(u[0] * (p[1] - a[1]) - u[1] * (p[0] - a[0])) for p in (c, d)]
            if max(cross) > LINK_OVERLAP_RTOL * scale:
                continue  # not on the same line
            s0, s1 = sorted(float(u @ (p - a)) for p in (c, d))
            if min(s1, length) - max(s0, 0.0) > LINK_OVERLAP_RTOL * scale:  # a piece, not a point
                taken.add(lanes[j])
        lanes.append(next(n for n in range(len(points)) if n not in taken))
    return lanes


def draw_links(ax: Axes, arm: Planar3R, q, lane_width: float | None = None,
               labels: bool = True, numbered=True) -> list[Line2D]:
    """Add the arm at ``q`` (rad) link by link, each in its colour of :data:`LINK_COLORS`, with
    the joints numbered 1, 2, 3 and the end-effector dotted.

    A link folded back onto an earlier one is drawn beside it, shifted by ``lane_width`` (m,
    default 4 % of the reach) across the line and dashed, with thin ties to the joints it
    actually connects: in a folded configuration one still sees which link goes where.
    ``numbered`` is True (all joints), False, or the joint numbers to mark, e.g. ``(2, 3)``.
    Returns the three links' lines (labelled 'link 1', 'link 2', 'link 3' when ``labels``).
    """
    points = arm.joint_positions(q)
    lane_width = 0.04 * sum(arm.lengths) if lane_width is None else lane_width
    lanes = _lanes(points)
    direction = points[1] - points[0]
    span = max(float(np.hypot(*direction)), DRAWN_ZERO_RTOL)
    normal = np.array([-direction[1], direction[0]]) / span
    lines = []
    for k in range(3):
        shift = lanes[k] * lane_width * normal
        a, b = points[k] + shift, points[k + 1] + shift
        style: dict[str, Any] = {"linestyle": (0, (4, 1.5))} if lanes[k] else {}
        (line,) = ax.plot([a[0], b[0]], [a[1], b[1]], color=LINK_COLORS[k], linewidth=3.5,
                          solid_capstyle="round", zorder=3 + k,
                          label=f"link {k + 1}" if labels else None, **style)
        lines.append(line)
        for end, shifted in ((points[k], a), (points[k + 1], b)):
            if lanes[k]:
                ax.plot([end[0], shifted[0]], [end[1], shifted[1]], color=LINK_COLORS[k],
                        linewidth=1, zorder=3 + k)
    marked = (1, 2, 3) if numbered is True else tuple(numbered or ())
    for k in range(3):
        if k + 1 in marked:
            at = points[k] + lanes[k] * lane_width * normal
            ax.text(at[0], at[1], str(k + 1), ha="center", va="center", fontsize=10, zorder=10,
                    bbox={"boxstyle": "circle,pad=0.18", "facecolor": "white",
                          "edgecolor": LINK_COLORS[k], "linewidth": 1.5})
    ax.plot(*points[3], "o", color="k", markersize=5, zorder=10,
            label="end-effector" if labels else None)
    return lines


def ellipse_xy(arm: Planar3R, q, scale: float = 1.0, n: int = 121) -> np.ndarray:
    """Outline of the velocity manipulability ellipse at ``q``, centred on the tip, shape (n, 2).

    The ellipse is ``{J qd : |qd| <= 1}`` (m/s for 1 rad/s), times ``scale`` to fit a drawing.
    """
    semi_axes, directions = velocity_ellipse(arm.jacobian(q))
    t = np.linspace(0, 2 * np.pi, n)
    unit = np.stack([np.cos(t), np.sin(t)])
    outline = (directions @ (semi_axes[:, None] * unit)).T * scale
    return outline + arm.fk(q)[:2]

def base_tip_line(arm: Planar3R, q, extent: float = 1.1) -> np.ndarray:
    """The line through the base and the tip at ``q`` (rad), ``extent`` times the reach on each
    side of the base, shape (2, 2): its two ends. With the tip on the base (the arm folded onto
    it, to :data:`~planar3r.core.tolerances.TIP_ON_BASE_RTOL` of the reach), the line along link
    1. At a singular configuration every joint lies on it.

    >>> base_tip_line(Planar3R(1, 0.5, 0.25), [np.pi / 2, 0, 0]).round(3).tolist()
    [[-0.0, -1.925], [0.0, 1.925]]
    """
    reach = sum(arm.lengths)
    tip = arm.fk(q)[:2]
    distance = float(np.hypot(*tip))
    if distance > TIP_ON_BASE_RTOL * reach:
        direction = tip / distance
    else:
        direction = np.array([np.cos(q[0]), np.sin(q[0])])
    end = extent * reach * direction
    return np.array([-end, end])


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

def legend_below(fig: FigureBase, axes=None, ncols: int = 2, **options: Any):
    """One legend for the labelled artists of ``axes`` (default: all of the figure's), under
    the figure's axes, outside them so that it hides nothing; 10 pt, duplicates merged."""
    axes = fig.axes if axes is None else np.atleast_1d(axes).ravel()
    entries: dict[str, Any] = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            entries.setdefault(label, handle)
    return fig.legend(list(entries.values()), list(entries), loc="outside lower center",
                      ncols=ncols, fontsize=10, frameon=False, **options)


def plot_configurations(arm: Planar3R, qs, labels, colors=None, title: str = "") -> Figure:
    """The arm drawn in several configurations (rad) on one plane, the legend below it."""
    fig = figure(5.6, 6.2)
    ax = fig.subplots()
    colors = colors or [None] * len(qs)
    for q, label, color in zip(qs, labels, colors, strict=True):
        draw_arm(ax, arm, q, label=label, **({"color": color} if color else {}))
    square_axes(ax, sum(arm.lengths), title)
    legend_below(fig, ncols=1)
    return finish(fig)


def _angle_arc(ax: Axes, center, radius: float, start: float, end: float, label: str,
               color: str, label_radius: float | None = None) -> None:
    """An arc from the direction ``start`` to ``end`` (rad, anticlockwise if ``end > start``)
    about ``center``, with an arrowhead at ``end`` and ``label`` beside its middle."""
    t = np.linspace(start, end, 60)
    xy = np.asarray(center) + radius * np.column_stack([np.cos(t), np.sin(t)])
    ax.plot(xy[:-1, 0], xy[:-1, 1], color=color, linewidth=1.3)
    ax.annotate("", xy=xy[-1], xytext=xy[-4],
                arrowprops={"arrowstyle": "-|>", "color": color, "linewidth": 1.3,
                            "mutation_scale": 12, "shrinkA": 0, "shrinkB": 0})
    middle = (start + end) / 2
    at = np.asarray(center) + (label_radius or 1.45 * radius) * np.array(
        [np.cos(middle), np.sin(middle)])
    ax.text(at[0], at[1], label, color=color, fontsize=13, ha="center", va="center")


def plot_dh_frames(arm: Planar3R, q, axis_length: float | None = None) -> Figure:
    """The Denavit-Hartenberg frames of the arm at ``q`` (rad): frame 0 at the base, frame ``i``
    at the end of link ``i`` with ``x_i`` along the link (``z_i`` out of the page); the joint
    angle ``q_i`` turns ``x_{i-1}`` into ``x_i`` about ``z_{i-1}``, so that ``x_3`` points at
    the end-effector's orientation ``phi = q1 + q2 + q3`` from ``x_0``."""
    q = np.asarray(q, dtype=float)
    points = arm.joint_positions(q)
    heading = np.concatenate([[0.0], np.cumsum(q)])   # direction of x_0, x_1, x_2, x_3
    reach = sum(arm.lengths)
    axis_length = 0.07 * reach if axis_length is None else axis_length
    fig = figure(7.2, 6.6)
    ax = fig.subplots()
    draw_links(ax, arm, q, labels=True, numbered=True)
    for i in range(4):
        origin, theta = points[i], heading[i]
        for name, direction, color in (("x", theta, "#D55E00"),
                                       ("y", theta + np.pi / 2, "#CC79A7")):
            unit = np.array([np.cos(direction), np.sin(direction)])
            ax.annotate("", xy=origin + axis_length * unit, xytext=origin, zorder=12,
                        arrowprops={"arrowstyle": "-|>", "color": color, "linewidth": 1.6,
                                    "mutation_scale": 14, "shrinkA": 0, "shrinkB": 0})
            at = origin + 1.3 * axis_length * unit
            ax.text(at[0], at[1], f"${name}_{i}$", color=color,
                    fontsize=12, ha="center", va="center", zorder=12)
    for i in range(3):  # q_{i+1} turns x_i (prolonged, dotted) into x_{i+1}, at joint i + 1
        origin, theta = points[i], heading[i]
        radius = max(0.55 * arm.lengths[i], 1.8 * axis_length)
        unit = np.array([np.cos(theta), np.sin(theta)])
        ax.plot(*np.column_stack([origin + 1.5 * axis_length * unit,
                                  origin + 1.15 * radius * unit]), ":", color="#D55E00",
                linewidth=1)
        _angle_arc(ax, origin, radius, theta, heading[i + 1], f"$q_{i + 1}$", "k",
                   label_radius=radius + 0.05 * reach)
    ax.set_aspect("equal")
    margin = 0.2 * reach
    low, high = points.min(axis=0) - margin, points.max(axis=0) + margin
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_xlabel("$x_0$ [m]")
    ax.set_ylabel("$y_0$ [m]")
    ax.grid(True, linewidth=0.3)
    ax.set_title(f"Denavit–Hartenberg frames, $\\ell$ = {vector(arm.lengths, length)}, "
                 f"q = {vector(q)}"
                 "\n$z_0, \\dots, z_3$ point out of the page; $\\phi = q_1 + q_2 + q_3$")
    legend_below(fig, ncols=2)
    return finish(fig)


#: Round values (times a power of 10) to which axis limits are rounded up: consecutive ones
#: differ by at most a third, so a new limit is filled to at least three quarters, and a limit
#: that follows a slider changes only every few steps.
ROUND_LIMITS = (1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0)

#: A limit is kept while what it holds fills at least this fraction of it (hysteresis: a drag
#: back and forth across a round value does not change the limit at every step).
MIN_FILL = 0.6


def round_up(x: float) -> float:
    """The smallest ``v * 10**k`` (``v`` in :data:`ROUND_LIMITS`) not below ``x > 0``.

    >>> round_up(0.835), round_up(1.925), round_up(0.0041), round_up(103.5)
    (1.0, 2.0, 0.005, 125.0)
    >>> round_up(1e-300), round_up(1.7e308)  # a round value beyond the largest float: x itself
    (1e-300, 1.7e+308)
    """
    x = float(x)
    if not (math.isfinite(x) and x > 0):
        raise ValueError(f"x must be a positive finite number, got {x!r}")
    exponent = math.floor(math.log10(x))
    power = 10.0**exponent
    step = next(v for v in ROUND_LIMITS if v * power >= x * (1 - ROUND_LIMIT_RTOL))
    if not math.isfinite(step * power):
        return x
    return float(decimal.Decimal(step) * decimal.Decimal(10) ** exponent)


def snap_limit(needed: float, current: float | None, min_fill: float = MIN_FILL) -> float:
    """The limit of an axis that must hold ``needed``: ``current`` while ``needed`` is between
    ``min_fill`` times it and it, else :func:`round_up` of ``needed``.

    >>> snap_limit(0.835, None), snap_limit(0.9, 1.0), snap_limit(1.1, 1.0), snap_limit(0.5, 1.0)
    (1.0, 1.0, 1.25, 0.5)
    """
    if current is not None and min_fill * current <= needed <= current:
        return current
    return round_up(needed)
