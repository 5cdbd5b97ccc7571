"""Pictures of trajectories: joint velocity and acceleration profiles with their bounds, joint
positions, the end-effector's path, and the arm animated."""

from __future__ import annotations

from typing import Any

import matplotlib
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..core.arm import Planar3R
from ..core.formats import acceleration, angle, time, velocity
from ..core.tolerances import MIN_DRAWN_DURATION_S
from ..core.trajectory import SLOWED, Motion, min_time_profile
from .basics import draw_arm, figure, finish, legend_below, set_arm, square_axes

BOUND_STYLE = {"color": "#D55E00", "linestyle": "--", "linewidth": 0.8}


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
    return np.linspace(0, max(motion.T, MIN_DRAWN_DURATION_S) * 1.05, n)

def draw_profiles(axes: np.ndarray, motion: Motion | None, t, **style) -> np.ndarray:
    """Add each joint's velocity and acceleration (deg/s, deg/s^2) at the times ``t`` (s) to a
    :func:`profile_grid`; return the lines, shape (2, 3), for :func:`set_profiles`."""
    style = {"color": "#0072B2"} | style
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

def case_text(profile) -> str:
    """A profile's case as a title says it: ``'case c'`` for one of the exam's fastest profiles,
    ``'slowed'`` for a profile made to last longer than its fastest (it coasts below ``V``: none
    of the exam's cases, :data:`planar3r.core.trajectory.SLOWED`)."""
    return "slowed" if profile.case == SLOWED else f"case {profile.case}"


def joint_title(motion: Motion, i: int) -> str:
    """``'joint 1: case c, $T_1$ = 1.1903 s'``: joint ``i`` (0-based) of a motion."""
    return f"joint {i + 1}: {case_text(motion.profiles[i])}, $T_{i + 1}$ = " \
           f"{time(motion.profiles[i].T)}"

def plot_profile_cases(deltas_deg, V: float, A: float) -> Figure:
    """The fastest rest-to-rest velocity profile of one joint with bounds ``V`` (rad/s) and
    ``A`` (rad/s^2) for each displacement in ``deltas_deg`` (deg), side by side, each titled
    with its case (a, b, c, d) and time, the bound ``V`` dashed."""
    deltas_deg = list(deltas_deg)
    profiles = [min_time_profile(np.radians(d), V, A) for d in deltas_deg]
    fig = figure(9.6, 3.6)
    axes = np.atleast_1d(fig.subplots(1, len(profiles), sharey=True))
    t = np.linspace(0, 1.1 * max(max(p.T for p in profiles), MIN_DRAWN_DURATION_S), 721)
    for ax, delta, p in zip(axes, deltas_deg, profiles, strict=True):
        _, qd, _ = p.sample(t)
        ax.plot(t, np.degrees(qd), label="velocity $\\dot q(t)$")
        ax.axhline(np.degrees(V), label="bound $V$", **BOUND_STYLE)
        ax.set_title(f"case {p.case}: $\\Delta$ = {angle(np.radians(delta))}\nT = {time(p.T)}")
        ax.set_xlabel("t [s]")
        ax.grid(True, linewidth=0.3)
    axes[0].set_ylabel("velocity [deg/s]")
    axes[0].set_ylim(-0.05 * np.degrees(V), 1.15 * np.degrees(V))
    legend_below(fig, axes[:1], ncols=2)
    fig.suptitle(f"One joint, V = {velocity(V)}, A = {acceleration(A)}, "
                 f"$V^2/A$ = {angle(V ** 2 / A)}")
    return finish(fig)


def plot_profiles(motion: Motion, V, A, n: int = 601, title: str = "") -> Figure:
    """Velocity (top row) and acceleration (bottom row) of each joint, one column per joint,
    in deg/s and deg/s^2, with the bounds dashed."""
    fig = figure(9.6, 5.6)
    axes = profile_grid(fig)
    draw_profiles(axes, motion, profile_times(motion, n))
    draw_bounds(axes, V, A)
    for i in range(3):
        axes[0, i].set_title(joint_title(motion, i))
    fig.suptitle(title or f"Minimum-time motion, T = {time(motion.T)} (bounds dashed)")
    return finish(fig)

def plot_profiles_compared(motions, labels, V, A, n: int = 601, title: str = "") -> Figure:
    """The profiles of several motions overlaid on one :func:`profile_grid` (the first solid,
    the second dashed, the others dotted), each joint's case and time per motion in its
    column's title."""
    motions, labels = list(motions), list(labels)
    fig = figure(9.6, 6.0)
    axes = profile_grid(fig)
    t = profile_times(max(motions, key=lambda m: m.T), n)
    styles: list[dict[str, Any]] = [{"linewidth": 2.2}, {"linestyle": "--", "linewidth": 1.6},
                                    {"linestyle": ":"}]
    for k, (motion, label) in enumerate(zip(motions, labels, strict=True)):
        lines = draw_profiles(axes, motion, t, color=f"C{k}", **styles[min(k, 2)])
        lines[0, 0].set_label(label)
    draw_bounds(axes, V, A)
    names = ["solid", "dashed", "dotted"]
    for i in range(3):
        parts = [f"{names[min(k, 2)]}: {case_text(m.profiles[i])}, {time(m.profiles[i].T)}"
                 for k, m in enumerate(motions)]
        axes[0, i].set_title(f"joint {i + 1}\n" + "\n".join(parts))
    fig.legend(loc="outside lower center", ncols=len(motions), fontsize=10, frameon=False)
    fig.suptitle(title or "Profiles compared (bounds: thin red dashes)")
    return finish(fig)

def plot_joint_positions(motion: Motion, n: int = 301, title: str = "") -> Figure:
    """Each joint's position over time (deg), with its goal dotted and its end time marked."""
    fig = figure(8.0, 4.6)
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
    low, high = np.degrees(q).min(), np.degrees(q).max()
    ax.set_yticks(np.arange(90 * np.floor(low / 90), 90 * np.ceil(high / 90) + 1, 90))
    ax.set_yticks(np.arange(30 * np.floor(low / 30), 30 * np.ceil(high / 30) + 1, 30),
                  minor=True)
    ax.grid(True, linewidth=0.3)
    ax.grid(True, which="minor", linewidth=0.2, linestyle=":")
    legend_below(fig, ncols=3)
    ax.set_title(title or "Joint positions (dots: each joint's end time $T_i$)")
    return finish(fig)

def plot_tip_path(arm: Planar3R, motion: Motion, n: int = 301, ghosts: int = 6) -> Figure:
    """Where the motion takes the end-effector: its path in the plane (with the arm at a few
    instants) and its orientation ``phi(t)`` in degrees."""
    fig = figure(9.6, 5.0)
    plane, orient = fig.subplots(1, 2)
    t = profile_times(motion, n)
    q, _, _ = motion.sample(t)
    pose = arm.fk(q)
    instants = np.linspace(0, motion.T, ghosts)
    colors = matplotlib.colormaps["viridis"](np.linspace(0, 0.9, ghosts))
    for tk, color in zip(instants, colors, strict=True):
        qk = motion.sample([tk])[0][0]
        draw_arm(plane, arm, qk, color=color, linewidth=1.5, markersize=3, alpha=0.8,
                 label=f"arm at t = {time(tk)}" if tk in (instants[0], instants[-1]) else None)
    plane.plot(pose[:, 0], pose[:, 1], color="#E69F00", linewidth=2.5,
               label="end-effector path")
    plane.plot(*pose[0, :2], "o", color="#009E73", label="start $p_A$")
    plane.plot(*pose[-1, :2], "s", color="#D55E00", label="goal $p_B$")
    square_axes(plane, sum(arm.lengths), "End-effector path")
    zoom_on_motion(plane, arm, q)
    phi = np.degrees(np.unwrap(pose[:, 2]))
    orient.plot(t, phi, color="#CC79A7", label="$\\phi(t) = q_1 + q_2 + q_3$")
    orient.axhline(np.degrees(pose[0, 2]), color="0.4", linestyle=":", label="$\\phi_A$")
    k = int(np.argmax(np.abs(phi - phi[0])))
    orient.plot(t[k], phi[k], "o", color="#CC79A7",
                label=f"largest deviation {angle(np.radians(phi[k] - phi[0]))} at "
                      f"t = {time(t[k])}")
    orient.set_xlabel("t [s]")
    orient.set_ylabel("$\\phi$ [deg]")
    orient.grid(True, linewidth=0.3)
    orient.set_title("End-effector orientation")
    legend_below(fig, ncols=3)
    return finish(fig)

def zoom_on_motion(ax: Axes, arm: Planar3R, q, margin: float = 0.1) -> None:
    """Square limits around everything the arm touches at the configurations ``q`` (rad,
    shape (n, 3)), base included, plus ``margin`` times its reach."""
    points = arm.joint_positions(q).reshape(-1, 2)
    low, high = points.min(axis=0), points.max(axis=0)
    center, half = (low + high) / 2, (high - low).max() / 2 + margin * sum(arm.lengths)
    ax.set_xlim(center[0] - half, center[0] + half)
    ax.set_ylim(center[1] - half, center[1] + half)

def motion_animation(arm: Planar3R, motion: Motion, frames: int = 40, dpi: float = 100,
                     size: float = 4.6):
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
    (trace,) = ax.plot([], [], color="#E69F00", linewidth=1.5, label="end-effector path")
    title = ax.set_title("")
    ax.legend(loc="upper left", fontsize=10)

    def frame(k: int):
        set_arm(line, arm, q[k])
        trace.set_data(tip[: k + 1, 0], tip[: k + 1, 1])
        title.set_text(f"t = {time(times[k])} of T = {time(motion.T)}")
        return line, trace, title

    return FuncAnimation(fig, frame, frames=frames, interval=1000 * motion.T / max(frames - 1, 1))
