"""Building blocks shared by every picture: the collection's colours, the arm as a line through its
joints, circles, the velocity ellipse, and square axes in metres."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..arm import Planar3R
from ..manipulability import velocity_ellipse

WORKSPACE_COLOR = "0.8"
SECONDARY_COLOR = "0.45"
ARM_COLOR = "tab:blue"


def _circle(radius: float, n: int = 181, reverse: bool = False) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n)
    if reverse:
        t = t[::-1]
    return radius * np.column_stack([np.cos(t), np.sin(t)])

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
    """
    exponent = int(np.floor(np.log10(x)))
    power = 10.0**exponent
    step = next(v for v in ROUND_LIMITS if v * power >= x * (1 - 1e-12))
    return round(step * power, 12 - exponent)


def snap_limit(needed: float, current: float | None, min_fill: float = MIN_FILL) -> float:
    """The limit of an axis that must hold ``needed``: ``current`` while ``needed`` is between
    ``min_fill`` times it and it, else :func:`round_up` of ``needed``.

    >>> snap_limit(0.835, None), snap_limit(0.9, 1.0), snap_limit(1.1, 1.0), snap_limit(0.5, 1.0)
    (1.0, 1.0, 1.25, 0.5)
    """
    if current is not None and min_fill * current <= needed <= current:
        return current
    return round_up(needed)
