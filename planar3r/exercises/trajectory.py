"""Exercises of notebook 04: the minimum time of one joint with its case, then the time of
every candidate motion, written by the student and checked against
:mod:`planar3r.core.trajectory`.

- ``min_time(delta, V, A) -> (T, case)``: the shortest rest-to-rest time (s) of one joint
  turning by ``delta`` (rad, either sign) with ``|qd| <= V`` (rad/s) and ``|qdd| <= A``
  (rad/s^2), and the exam's case of its profile, ``'a'``, ``'b'``, ``'c'`` or ``'d'``
  (``Delta = V^2 / A`` is case ``'b'`` to a relative :data:`~planar3r.core.tolerances.CASE_B_RTOL`);
- ``candidate_times(q_start, goals, V, A) -> [T, ...]``: for each goal configuration, the
  minimum time (s) of the motion from ``q_start`` in which every joint moves on its own as fast
  as it can, the shorter way round; ``V`` and ``A`` hold one bound per joint.

>>> import math
>>> def min_time(delta, V, A):
...     D = abs(delta)
...     if D == 0:
...         return 0.0, "d"
...     if math.isclose(D / V, V / A, rel_tol=1e-9):
...         return 2 * V / A, "b"
...     if D > V * V / A:
...         return D / V + V / A, "a"
...     return 2 * math.sqrt(D / A), "c"
>>> check_min_time(min_time)
✓ min_time agrees with the package on all 166 displacements and bounds (the exam's six \
joints, ties Δ = V²/A, displacements of either sign and no displacement among them).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from ..core import formats
from ..core.trajectory import case_b_displacement, min_time_motion, min_time_profile
from .cases import ACCELERATION, ANGLE, VELOCITY, generator
from .checking import RTOL, Exercise
from .phrasing import describe, diagnosis, differing

#: A time agrees when it is within :data:`~planar3r.exercises.checking.RTOL` of the package's,
#: or within this many seconds (a joint whose displacement is round-off, 1e-16 rad, has no
#: motion to the package and 1e-8 s of motion to a student's formula).
TIME_ATOL_S = 1e-6

#: One joint's time agrees within this many seconds when it is near 0 (no motion, or round-off
#: of a tiny displacement), where a relative tolerance says nothing.
JOINT_TIME_ATOL_S = 1e-12

#: Round bounds for the simple cases, deg/s and deg/s^2.
VELOCITY_DEG = (30, 60, 90, 120, 180)
ACCELERATION_DEG = (60, 90, 120, 180, 240)


def _close(t: float, expected: float, atol: float) -> bool:
    return abs(t - expected) <= max(RTOL * abs(expected), atol)


# -- one joint ---------------------------------------------------------------------------------
def _bounds_text(V: float, A: float) -> str:
    return f"V = {formats.velocity(V)}, A = {formats.acceleration(A)}"


def _joint_cases() -> list[tuple[float, float, float]]:
    """The exam's six joints, ties ``Delta = V^2 / A`` (exactly as the package computes it,
    and off by round-off), displacements just either side of a tie, no displacement, then
    random displacements of either sign and random bounds."""
    deg = math.radians
    V, A = [deg(v) for v in (90, 120, 60)], [deg(a) for a in (150, 160, 240)]
    exam = [(0.0, V[0], A[0]), (deg(90), V[1], A[1]), (deg(90), V[2], A[2]),
            (2 * math.atan(0.5), V[0], A[0]), (-deg(90), V[1], A[1]),
            (deg(36.86989764584402), V[2], A[2])]
    rng = generator(7)
    V_drawn = np.radians(rng.uniform(10, 400, 120))
    A_drawn = np.radians(rng.uniform(10, 600, 120))
    sign = rng.choice([-1.0, 1.0], 120)
    ties = []
    for k, (v, a) in enumerate(zip(V_drawn[:40], A_drawn[:40], strict=True)):
        tie = case_b_displacement(v, a)
        factor = (1.0, 1 + 1e-12, 1 - 1e-12, 1 + 1e-6, 1 - 1e-6)[k % 5]
        ties.append((float(sign[k] * tie * factor), float(v), float(a)))
    still = [(0.0, float(v), float(a)) for v, a in zip(V_drawn[40:50], A_drawn[40:50],
                                                      strict=True)]
    delta = sign[50:] * rng.uniform(0, 2 * np.pi, 70)
    drawn = [(float(d), float(v), float(a))
             for d, v, a in zip(delta, V_drawn[50:], A_drawn[50:], strict=True)]
    simple = [(float(k * np.pi / 8), math.radians(float(v)), math.radians(float(a)))
              for k, v, a in zip(rng.integers(-8, 9, 40), rng.choice(VELOCITY_DEG, 40),
                                 rng.choice(ACCELERATION_DEG, 40), strict=True)]
    return exam + ties + still + drawn + simple


def _compare_joint(case, got: Any, expected) -> str:
    T_expected, case_expected = expected
    if not (isinstance(got, (tuple, list)) and len(got) == 2):
        return f"it returned {describe(got)}, expected (T, case): T in s, case 'a' to 'd'"
    T, letter = got
    try:
        T = float(T)
    except (TypeError, ValueError):
        return f"its T is {describe(T)}, expected a number of seconds"
    letter_ok = isinstance(letter, str) and letter.strip().lower() == case_expected
    if _close(T, T_expected, JOINT_TIME_ATOL_S) and letter_ok:
        return ""
    parts = []
    if not _close(T, T_expected, JOINT_TIME_ATOL_S):
        mine, theirs = differing(T, T_expected)
        parts.append(f"its T is {mine} s, expected {theirs} s{diagnosis(T, T_expected)}")
    if not letter_ok:
        shown = repr(letter) if isinstance(letter, str) else describe(letter)
        tie = " (here Δ = V²/A, to within a relative 1e-9)" if case_expected == "b" else ""
        parts.append(f"its case is {shown}, expected '{case_expected}'{tie}")
    return "; ".join(parts)


#: ``min_time(delta, V, A)`` against :func:`planar3r.core.trajectory.min_time_profile`.
MIN_TIME = Exercise(
    name="min_time", what="displacements and bounds", kinds=(ANGLE, VELOCITY, ACCELERATION),
    draw=_joint_cases, arguments=lambda case: case,
    expected=lambda case: (lambda p: (p.T, p.case))(min_time_profile(*case)),
    compare=_compare_joint,
    where=lambda case: f"at Δ = {formats.angle(case[0])}, {_bounds_text(*case[1:])}",
    edges="the exam's six joints, ties Δ = V²/A, displacements of either sign and no "
          "displacement among them",
    angles=(True, True, True))


# -- the candidates ----------------------------------------------------------------------------
def _motion_cases() -> list[tuple[float, ...]]:
    """The exam's two candidates; goals more than a half turn away on some joint (the shorter
    way round is the other way), exactly a half turn away, one full turn away, the start
    itself; then random starts, goals and bounds."""
    deg = math.radians
    V = tuple(deg(v) for v in (90, 120, 60))
    A = tuple(deg(a) for a in (150, 160, 240))
    exam = ((0.0, 0.0, 0.0), (0.0, deg(90), deg(-90)),
            (2 * math.atan(0.5), deg(-90), math.pi / 2 - 2 * math.atan(0.5)))
    q = [tuple(deg(x) for x in row) for row in (
        (170, 0, -90), (-170, 10, 80), (0, 0, 0), (90, -170, 0), (-90, 170, 180),
        (0, 0, 180), (360, 0, 0), (10, 20, 30), (10, 20, 30), (-180, 180, 0))]
    cases = [exam[0] + exam[1] + exam[2] + V + A]
    cases += [q[0] + q[1] + q[2] + V + A, q[3] + q[4] + q[5] + V + A,
              q[2] + q[6] + q[2] + V + A, q[7] + q[8] + q[9] + V + A]
    rng = generator(8)
    for _ in range(100):
        start, g1, g2 = (tuple(float(x) for x in rng.uniform(-np.pi, np.pi, 3))
                         for _ in range(3))
        if rng.uniform() < 0.2:
            g2 = tuple(float(x) for x in np.array(start) + rng.choice([-1, 1], 3) * np.pi)
        bounds = tuple(float(x) for x in np.radians(np.concatenate(
            [rng.uniform(10, 400, 3), rng.uniform(10, 600, 3)])))
        cases.append(start + g1 + g2 + bounds)
    return cases


def _motion_arguments(case) -> tuple:
    return (list(case[0:3]), [list(case[3:6]), list(case[6:9])], list(case[9:12]),
            list(case[12:15]))


def _motion_times(case) -> list[float]:
    start, goals, V, A = _motion_arguments(case)
    return [min_time_motion(start, goal, V, A).T for goal in goals]


def _compare_motions(case, got: Any, expected: list[float]) -> str:
    try:
        times = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        times = None
    if times is None or times.shape != (len(expected),):
        return f"it returned {describe(got)}, expected one time in s per goal ({len(expected)})"
    for k, (t, e) in enumerate(zip(times, expected, strict=True)):
        if not _close(float(t), e, TIME_ATOL_S):
            mine, theirs = differing(t, e)
            return f"its T for goal {k + 1} is {mine} s, expected {theirs} s{diagnosis(t, e)}"
    return ""


def _motion_where(case) -> str:
    start, (g1, g2), V, A = _motion_arguments(case)
    return (f"from q_start = {formats.vector(start)} to the goals {formats.vector(g1)} and "
            f"{formats.vector(g2)}, V = {formats.vector(V, formats.velocity)}, "
            f"A = {formats.vector(A, formats.acceleration)}")


#: ``candidate_times(q_start, goals, V, A)`` against
#: :func:`planar3r.core.trajectory.min_time_motion`.
CANDIDATES = Exercise(
    name="candidate_times", what="starts, goals and bounds",
    kinds=(ANGLE,) * 9 + (VELOCITY,) * 3 + (ACCELERATION,) * 3,
    draw=_motion_cases, arguments=_motion_arguments, expected=_motion_times,
    compare=_compare_motions, where=_motion_where,
    edges="the exam's two candidates, joints more than a half turn, exactly a half turn and a "
          "full turn away, and a goal that is the start among them",
    angles=(True, True, True, True))


def check_min_time(min_time: Callable) -> None:
    """Print whether ``min_time(delta, V, A) -> (T, case)`` agrees with the package on every
    case of :data:`MIN_TIME`, or its smallest counterexample.

    >>> def min_time(delta, V, A):           # no abs: a negative displacement
    ...     if delta == 0:
    ...         return 0.0, "d"
    ...     if math.isclose(delta, V * V / A, rel_tol=1e-9):
    ...         return 2 * V / A, "b"
    ...     if delta > V * V / A:
    ...         return delta / V + V / A, "a"
    ...     return 2 * math.sqrt(delta / A), "c"
    >>> check_min_time(min_time)
    ✗ min_time is not right on 81 of 166 displacements and bounds. The smallest: at Δ = -90°, \
V = 90 deg/s, A = 90 deg/s², it raised ValueError: math domain error (line 8 of its cell: \
`return 2 * math.sqrt(delta / A), "c"`).
      Try it: min_time(np.radians(-90), np.radians(90), np.radians(90))
    """
    MIN_TIME.check(min_time)


def check_candidate_times(candidate_times: Callable) -> None:
    """Print whether ``candidate_times(q_start, goals, V, A)`` agrees with the package on every
    case of :data:`CANDIDATES`, or its smallest counterexample."""
    CANDIDATES.check(candidate_times)


__all__ = ["CANDIDATES", "MIN_TIME", "TIME_ATOL_S", "check_candidate_times", "check_min_time"]
