"""Rest-to-rest motion tasks given in Cartesian terms: every inverse-kinematics pairing is a
candidate joint motion, and the fastest one solves the task."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._checks import finite_array, positive_bounds
from .arm import Planar3R
from .trajectory import Motion, min_time_motion


@dataclass(frozen=True)
class RestToRestPlan:
    """All candidate minimum-time motions for a Cartesian rest-to-rest task.

    Attributes
    ----------
    r_start, r_goal : ndarray, shape (3,)
        The task vectors ``(x, y, phi)`` in m, m, rad.
    q_start_solutions, q_goal_solutions : ndarray, shape (n, 3)
        The inverse-kinematics solutions at start and goal, in rad.
    candidates : tuple of Motion
        One uncoordinated minimum-time motion per pair (start solution, goal solution), in the
        order start-major; empty when the start or the goal is out of reach.
    """

    r_start: np.ndarray
    r_goal: np.ndarray
    q_start_solutions: np.ndarray
    q_goal_solutions: np.ndarray
    candidates: tuple[Motion, ...]

    @property
    def reachable(self) -> bool:
        """True when both poses have at least one inverse-kinematics solution."""
        return bool(self.candidates)

    @property
    def best(self) -> Motion | None:
        """The fastest candidate (the first of equally fast ones); ``None`` if there is none."""
        if not self.candidates:
            return None
        return min(self.candidates, key=lambda m: m.T)

    @property
    def T(self) -> float:
        """The minimum time of the task in s (``nan`` when a pose is out of reach)."""
        best = self.best
        return best.T if best is not None else float("nan")


def plan_rest_to_rest(arm: Planar3R, r_start, r_goal, V, A) -> RestToRestPlan:
    """Minimum-time rest-to-rest motion between two Cartesian poses, joints uncoordinated.

    The arm is not redundant for a planar pose, so each pose has at most two joint solutions;
    every pairing is planned with :func:`planar3r.min_time_motion` and the fastest is
    :attr:`RestToRestPlan.best`.

    Parameters
    ----------
    arm : Planar3R
    r_start, r_goal : array_like, shape (3,)
        Task vectors ``(x, y, phi)`` in m, m, rad.
    V, A : float or array_like, shape (3,)
        Joint velocity (rad/s) and acceleration (rad/s^2) bounds.

    Examples
    --------
    >>> from planar3r import Planar3R
    >>> V, A = np.radians([90, 120, 60]), np.radians([150, 160, 240])
    >>> plan = plan_rest_to_rest(Planar3R(1, 0.5, 0.25), [1.75, 0, 0], [1.25, 0.5, 0], V, A)
    >>> [round(m.T, 4) for m in plan.candidates], round(plan.T, 4)
    ([1.75, 1.5], 1.5)
    >>> np.degrees(plan.best.q_goal).round(2).tolist()
    [53.13, -90.0, 36.87]
    """
    r_start = finite_array("r_start", r_start, "(m, m, rad)", last=3).reshape(3)
    r_goal = finite_array("r_goal", r_goal, "(m, m, rad)", last=3).reshape(3)
    V = positive_bounds("V", V, "rad/s", size=3)
    A = positive_bounds("A", A, "rad/s^2", size=3)
    starts = arm.ik(*r_start)
    goals = arm.ik(*r_goal)
    candidates = tuple(min_time_motion(qa, qb, V, A) for qa in starts for qb in goals)
    return RestToRestPlan(r_start, r_goal, starts, goals, candidates)
