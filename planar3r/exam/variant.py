"""New variants of the exam, drawn from a seed: round numbers that make a good exam.

A variant keeps the exam's structure -- a start pose with a single inverse-kinematics solution
(the sub-arm stretched or folded, as the exam's fully stretched arm), a goal pose with two, so
that there are exactly two candidate motions -- and draws new numbers for it:

- link lengths, multiples of 0.05 m: ``l1`` in [0.5, 1.5], ``l2`` in [0.25, 1], ``l3`` in
  [0.1, 0.6];
- the start configuration with ``q1, q3`` multiples of 90 deg and ``q2`` 0 or 180 deg, so that
  the start pose has round coordinates (sums of the lengths) and a single solution;
- the goal pose rounded to 0.05 m and 5 deg;
- bounds, multiples of 10: ``V_i`` in [40, 150] deg/s, ``A_i`` in [60, 300] deg/s^2.

A draw is kept when :func:`good_exam_problems` finds nothing wrong with it; draws come from
``numpy.random.default_rng(seed)`` in a fixed order, so the same seed gives the same variant.
"""

from __future__ import annotations

import numpy as np

from ..core import formats
from ..core.angles import wrap
from ..core.kinematics import fk
from ..core.trajectory import case_b_displacement
from .data import ExamData

#: Two candidate times must differ by at least this (s) to tell them apart on paper.
MIN_TIME_GAP_S = 0.05

#: A displacement within this fraction of ``V^2/A`` (but not equal to it) would make cases a and
#: c hard to tell apart by hand; such draws are rejected.
MIN_CASE_MARGIN = 0.01

#: The two goal solutions must differ visibly: ``|q2|`` of the goal between these bounds (deg).
GOAL_Q2_RANGE_DEG = (10.0, 170.0)

#: Joint displacements must be 0 or at least this (deg), and at most 180 minus it (no half-turn,
#: which could be done either way round).
MIN_DISPLACEMENT_DEG = 1.0

#: Every piece of the secondary workspace must be at least this fraction of the arm's reach
#: ``l1 + l2 + l3`` wide (no point, no single circle, no sliver to sketch its radii on), also
#: measured from its ends as a key writes them (:data:`KEY_DIGITS`).
MIN_SECONDARY_WIDTH = 0.05

#: A key writes a radius to this many significant digits (``planar3r.practice.key``): a width
#: measured from two such ends, ``1.0 - 0.9 = 0.09999999999999998``, can fall a few ulps short
#: of the exact one.
KEY_DIGITS = 12

#: How many draws :func:`draw_variant` tries before giving up.
MAX_TRIES = 10_000


def _round(x: float, step: float) -> float:
    """``x`` to the nearest multiple of ``step``, as the shortest decimal (0.35, not 0.35000..1)."""
    return round(round(float(x) / step) * step, 6) + 0.0


def _draw(rng: np.random.Generator) -> ExamData:
    """One candidate variant: every number drawn, nothing checked yet."""
    l1, l2, l3 = (0.05 * int(rng.integers(lo, hi + 1)) for lo, hi in ((10, 30), (5, 20), (2, 12)))
    lengths = (_round(l1, 0.05), _round(l2, 0.05), _round(l3, 0.05))
    q_start = np.radians([90.0 * rng.integers(-1, 3), 180.0 * rng.integers(0, 2),
                          90.0 * rng.integers(-1, 3)])
    q_goal = np.radians(rng.uniform(-180.0, 180.0, size=3))
    V1, V2, V3 = (10.0 * int(v) for v in rng.integers(4, 16, size=3))
    A1, A2, A3 = (10.0 * int(a) for a in rng.integers(6, 31, size=3))

    def pose(q: np.ndarray, step_m: float, step_deg: float) -> tuple[float, float, float]:
        x, y, phi = fk(*lengths, q)
        phi = _round(np.degrees(wrap(phi)), step_deg)
        return (_round(x, step_m), _round(y, step_m), 180.0 if phi == -180.0 else phi)

    return ExamData(lengths, pose(q_start, 0.05, 90.0), pose(q_goal, 0.05, 5.0), (V1, V2, V3),
                    (A1, A2, A3))


def good_exam_problems(data: ExamData) -> list[str]:
    """What keeps ``data`` from being a good exam; an empty list when it is one.

    A good exam has: every piece of the secondary workspace at least
    :data:`MIN_SECONDARY_WIDTH` of the reach wide (no point, no circle), as computed and as
    measured from its ends written to :data:`KEY_DIGITS` digits; both poses reachable,
    the start with one inverse-kinematics solution (its
    wrist off the base, where with ``l1 = l2`` every ``q1`` would be one) and the goal with two
    clearly different ones (``|q2|`` within :data:`GOAL_Q2_RANGE_DEG`); the two candidate times
    at least :data:`MIN_TIME_GAP_S` apart; more than one of the cases a-d among
    the joints of the fastest candidate; every displacement 0 or visibly non-zero, and no
    half-turn; no displacement within :data:`MIN_CASE_MARGIN` of ``V^2/A`` unless exactly equal
    (case b).

    Examples
    --------
    >>> exam = ExamData((1, 0.5, 0.25), (1.75, 0, 0), (1.25, 0.5, 0), (90, 120, 60),
    ...                 (150, 160, 240))
    >>> good_exam_problems(exam)
    []
    >>> good_exam_problems(ExamData((1, 0.5, 0.25), (1.75, 0, 0), (1.75, 0, 0), (90, 120, 60),
    ...                             (150, 160, 240)))
    ['the goal has 1 inverse-kinematics solution(s), not 2']
    """
    problems = []
    reach = sum(data.lengths_m)
    region = data.arm.secondary_workspace()
    for (lo, hi), kind in zip(region.annuli, region.shapes, strict=True):
        as_written = float(f"{hi:.{KEY_DIGITS}g}") - float(f"{lo:.{KEY_DIGITS}g}")
        if min(hi - lo, as_written) < MIN_SECONDARY_WIDTH * reach:
            shape = ("a single point" if kind == "point" else "a single circle"
                     if kind == "circle" else "narrower than 5 % of the reach")
            problems.append(f"a piece of the secondary workspace is {shape}")
    if problems:
        return problems
    plan = data.plan()
    if len(plan.q_start_solutions) != 1:
        problems.append(f"the start has {len(plan.q_start_solutions)} inverse-kinematics "
                        f"solution(s), not 1")
    if len(plan.q_goal_solutions) != 2:
        problems.append(f"the goal has {len(plan.q_goal_solutions)} inverse-kinematics "
                        f"solution(s), not 2")
    if problems:
        return problems
    l1, l2, l3 = data.lengths_m
    xa, ya, phia = data.r_start
    if np.hypot(xa - l3 * np.cos(phia), ya - l3 * np.sin(phia)) < 0.05:
        problems.append("the start's wrist is at the base: every q1 would be a solution")
    lo, hi = GOAL_Q2_RANGE_DEG
    if not lo <= abs(np.degrees(plan.q_goal_solutions[0, 1])) <= hi:
        problems.append("the two goal solutions are nearly the same (sub-arm almost stretched "
                        "or folded)")
    times = sorted(m.T for m in plan.candidates)
    if times[1] - times[0] < MIN_TIME_GAP_S:
        problems.append(f"the candidate times {times} differ by less than {MIN_TIME_GAP_S} s")
    best = plan.best
    assert best is not None  # one start and two goal solutions: two candidates
    if len(set(best.cases)) < 2:
        problems.append(f"the fastest candidate has a single case {best.cases[0]!r}")
    threshold = np.array([case_b_displacement(v, a) for v, a in zip(data.V, data.A,
                                                                      strict=True)])
    for m in plan.candidates:
        delta = np.degrees(np.abs(m.delta))
        if np.any((delta > 0) & (delta < MIN_DISPLACEMENT_DEG)):
            problems.append("a joint moves by less than a degree")
        if np.any(delta > 180 - MIN_DISPLACEMENT_DEG):
            problems.append("a joint turns by about half a turn")
        ratio = np.abs(m.delta) / threshold
        near = (np.abs(ratio - 1) < MIN_CASE_MARGIN) & np.array([c != "b" for c in m.cases])
        if np.any(near):
            problems.append("a displacement is close to, but not at, V^2/A")
    return problems


def draw_variant(seed: int) -> ExamData:
    """The variant of the exam for ``seed``: the first good draw from ``default_rng(seed)``.

    Parameters
    ----------
    seed : int
        A non-negative integer.

    Returns
    -------
    ExamData
        Lengths, poses and bounds for which :func:`good_exam_problems` is empty.

    Raises
    ------
    ValueError
        If ``seed`` is not a non-negative integer.
    RuntimeError
        If no good draw is found in :data:`MAX_TRIES` (not seen in practice).

    Examples
    --------
    >>> draw_variant(7) == draw_variant(7)
    True
    >>> good_exam_problems(draw_variant(7))
    []
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    rng = np.random.default_rng(int(seed))
    for _ in range(MAX_TRIES):
        data = _draw(rng)
        if not good_exam_problems(data):
            return data
    raise RuntimeError(f"no good variant found for seed {seed} in {MAX_TRIES} draws")


def _n(x: float) -> str:
    """A drawn number as written in the statement: ``1``, ``0.35``, ``-90`` (the data as drawn,
    to 6 decimals, in the statement's units).

    >>> _n(1.0), _n(0.35), _n(-90.0), _n(-0.0)
    ('1', '0.35', '-90', '0')
    """
    return formats.number(x, 6)


def statement_markdown(data: ExamData, seed: int | None = None) -> str:
    """The exam statement for ``data``, in Markdown (our wording of the exam's questions).

    Examples
    --------
    >>> data = ExamData((1, 0.5, 0.25), (1.75, 0, 0), (1.25, 0.5, 0), (90, 120, 60),
    ...                 (150, 160, 240))
    >>> print(statement_markdown(data).splitlines()[4])
    A planar 3R arm has link lengths l1 = 1 m, l2 = 0.5 m and l3 = 0.25 m.
    """
    l1, l2, l3 = data.lengths_m
    (xa, ya, pa), (xb, yb, pb) = data.start, data.goal
    V, A = data.vmax_deg_s, data.amax_deg_s2
    title = "# Robotics I -- planar 3R arm" + (f" (variant {seed})" if seed is not None else "")
    lines = [
        title,
        "",
        "## Exercise 1",
        "",
        f"A planar 3R arm has link lengths l1 = {_n(l1)} m, l2 = {_n(l2)} m and l3 = {_n(l3)} m.",
        "",
        "1. Sketch its primary workspace in the plane (x0, y0): the positions the end-effector "
        "can reach with at least one orientation. Give its radii.",
        "2. Sketch its secondary workspace: the positions the end-effector can reach with every "
        "orientation phi in the plane. Give its radii.",
        "3. With the joint variables q defined by the Denavit-Hartenberg convention, let J(q) be "
        "the 2x3 Jacobian with (vx, vy) = J(q) dq/dt. Find all the configurations where J(q) "
        "loses rank.",
        "4. Write the manipulability index H = sqrt(det(J J^T)) in a form that shows that it "
        "does not depend on q1.",
        "",
        "## Exercise 2",
        "",
        f"The same arm must take its end-effector, at rest at the start and at the end, from the "
        f"position p_A = ({_n(xa)}, {_n(ya)}) m with orientation phi_A = {_n(pa)} deg to the "
        f"position p_B = ({_n(xb)}, {_n(yb)}) m with orientation phi_B = {_n(pb)} deg "
        f"(orientations measured from the axis x0). The joints must satisfy |dq_i/dt| <= V_i "
        f"and |d2q_i/dt2| <= A_i, i = 1, 2, 3, with",
        "",
        f"- V1 = {_n(V[0])} deg/s, V2 = {_n(V[1])} deg/s, V3 = {_n(V[2])} deg/s;",
        f"- A1 = {_n(A[0])} deg/s^2, A2 = {_n(A[1])} deg/s^2, A3 = {_n(A[2])} deg/s^2.",
        "",
        "1. Plan a minimum-time trajectory for this task and give the minimum time T.",
        "2. Sketch the velocity and acceleration profiles of each joint along it.",
        "3. Is this minimum-time trajectory unique? Explain why.",
        "",
        "## Bonus exercise",
        "",
        "Write a program that plots the manipulability index H of this arm in 3D as a function "
        "of q2 and q3. Use it to find (at least approximately) a configuration that maximises H "
        "globally, and the maximum value H*.",
    ]
    return "\n".join(lines) + "\n"
