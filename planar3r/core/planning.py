"""Rest-to-rest motion tasks given in Cartesian terms: every inverse-kinematics pairing is a
candidate joint motion, and the fastest one solves the task.

A pose whose wrist is on the base (possible only when ``l1 = l2``) has a one-parameter family of
solutions, ``(theta, pi, phi - theta - pi)`` for every ``theta``. A candidate with such an end is
planned over its whole family: with the sub-arm folded at that end, joint 2's displacement
``Delta2`` is fixed and only the split of ``Delta1 + Delta3 = wrap(Delta_phi - Delta2)`` between
joints 1 and 3 depends on ``theta``. Each joint's time grows with its own ``|Delta_i|``, so the
fastest split gives both the same sign and the total ``D = |wrap(Delta_phi - Delta2)|``, and
balances ``T1(|Delta1|) = T3(D - |Delta1|)`` (found by bisection to machine precision); then
``T = max(T2, T1 = T3)`` is the exact minimum over the family.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .angles import wrap
from .arm import Planar3R
from .kinematics import wrist_on_base
from .trajectory import Motion, min_time_motion, min_time_profile
from .validation import finite_array, positive_bounds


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
        order start-major; empty when the start or the goal is out of reach. At an end whose
        ``q1`` is free (:attr:`start_free_q1`, :attr:`goal_free_q1`) the candidate's
        configuration is the member of the family that makes it fastest (see the module's
        docstring), not the reported solution with ``q1 = 0``.
    start_free_q1, goal_free_q1 : bool
        Whether that pose puts the wrist on the base (``l1 = l2``): every ``q1`` is a solution.
    """

    r_start: np.ndarray
    r_goal: np.ndarray
    q_start_solutions: np.ndarray
    q_goal_solutions: np.ndarray
    candidates: tuple[Motion, ...]
    start_free_q1: bool = False
    goal_free_q1: bool = False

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
    if not isinstance(arm, Planar3R):
        raise ValueError(f"arm must be a Planar3R, got {arm!r}")
    r_start = finite_array("r_start", r_start, "(m, m, rad)", last=3).reshape(3)
    r_goal = finite_array("r_goal", r_goal, "(m, m, rad)", last=3).reshape(3)
    V = positive_bounds("V", V, "rad/s", size=3)
    A = positive_bounds("A", A, "rad/s^2", size=3)
    starts = arm.ik(*r_start)
    goals = arm.ik(*r_goal)
    free_start = len(starts) > 0 and wrist_on_base(*arm.lengths, *r_start)
    free_goal = len(goals) > 0 and wrist_on_base(*arm.lengths, *r_goal)
    candidates = tuple(fastest_member(qa, qb, free_start, free_goal, r_start[2], r_goal[2], V, A)
                       for qa in starts for qb in goals)
    return RestToRestPlan(r_start, r_goal, starts, goals, candidates, free_start, free_goal)


def fastest_member(qa: np.ndarray, qb: np.ndarray, free_start: bool, free_goal: bool,
                    phi_a: float, phi_b: float, V: np.ndarray, A: np.ndarray) -> Motion:
    """The fastest motion from ``qa`` to ``qb`` (rad), each taken over its family when its ``q1``
    is free (the sub-arm folded, ``q2 = pi``; ``phi_a``, ``phi_b`` the poses' orientations in rad),
    under the bounds ``V`` (rad/s), ``A`` (rad/s^2); see the module's docstring."""
    if not (free_start or free_goal):
        return min_time_motion(qa, qb, V, A)
    delta2 = float(wrap(qb[1] - qa[1]))
    s = float(wrap(phi_b - phi_a - delta2))  # Delta1 + Delta3, the shorter way round
    D = abs(s)
    sign = 1.0 if s >= 0 else -1.0

    def times(a: float) -> tuple[float, float]:
        return (min_time_profile(a, V[0], A[0]).T, min_time_profile(D - a, V[2], A[2]).T)

    lo, hi = 0.0, D  # T1(a) - T3(D - a) grows with a: bisect for the balance
    if times(lo)[0] >= times(lo)[1]:
        hi = lo
    elif times(hi)[0] <= times(hi)[1]:
        lo = hi
    while hi - lo > 0:
        mid = (lo + hi) / 2
        if mid in (lo, hi):
            break
        t1, t3 = times(mid)
        if t1 < t3:
            lo = mid
        else:
            hi = mid
    a = min((lo, hi), key=lambda x: max(times(x)))
    delta1 = sign * a
    if free_start:  # start (theta, pi, phi_a - theta - pi) with theta = q1_goal - Delta1
        theta = (qb[0] - delta1) if not free_goal else qa[0]
        qa = wrap(np.array([theta, np.pi, phi_a - theta - np.pi]))
    if free_goal:  # goal (psi, pi, phi_b - psi - pi) with psi = q1_start + Delta1
        psi = qa[0] + delta1
        qb = wrap(np.array([psi, np.pi, phi_b - psi - np.pi]))
    return min_time_motion(qa, qb, V, A)
