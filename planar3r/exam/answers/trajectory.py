"""Exercise 2: each joint's profile case, a motion's time, the candidates of a task and the
fastest, and whether the minimum-time trajectory is unique (and a free ``q1``)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ...core import formats
from ...core.formats import angle, time
from ...core.planning import RestToRestPlan
from ...core.tolerances import HALF_TURN_RTOL, TIME_RTOL
from ...core.trajectory import JointProfile, Motion, case_b_displacement
from .common import capital_first, joints_text, same_time


def free_q1(ends: str) -> str:
    """The sentence for a free ``q1`` at ``ends`` (``'start'``, ``'goal'`` or ``'start and
    goal'``, as :attr:`Candidate.free_q1`): the wrist on the base, any ``q1`` reaching the pose.

    >>> free_q1("goal")
    "the goal's q1 is free (the wrist is on the base: every q1 reaches the pose)"
    >>> free_q1("start and goal")
    "the start's and the goal's q1 are free (the wrist is on the base: every q1 reaches the pose)"
    """
    named = " and ".join(f"the {end}'s" for end in ends.split(" and "))
    verb = "are" if " and " in ends else "is"
    return f"{named} q1 {verb} free (the wrist is on the base: every q1 reaches the pose)"


#: What there is to say of a task with a pose out of reach.
NO_MOTION = "no motion to plan: a pose is out of reach"


# -- Exercise 2: profile cases, motions, candidates ------------------------------------------
@dataclass(frozen=True)
class CaseRule:
    """What one of the exam's cases a-d means: its condition, its profile, its time.

    ``condition`` and ``time`` are templates with ``{i}`` for the joint's number:
    :meth:`for_joint` fills it in, :attr:`generic` leaves it out.
    """

    condition: str
    profile: str
    time: str

    def for_joint(self, i: int | str) -> tuple[str, str]:
        """``(condition, time)`` for joint ``i``, e.g. ``('Δ2 = V2²/A2', 'T2 = 2 V2/A2')``."""
        return self.condition.format(i=i), self.time.format(i=i)

    @property
    def generic(self) -> str:
        """The rule without joint numbers, e.g. ``'Δ > V²/A: accelerate ...; T = Δ/V + V/A'``."""
        condition, time = self.for_joint("")
        return f"{condition}: {self.profile}; {time}"


#: The exam's four cases of a joint's fastest rest-to-rest profile (eqs. (2)-(4)).
CASES = {
    "a": CaseRule("Δ{i} > V{i}²/A{i}", "accelerate at A, coast at V, decelerate at A",
                  "T{i} = Δ{i}/V{i} + V{i}/A{i}"),
    "b": CaseRule("Δ{i} = V{i}²/A{i}", "bang-bang, V reached only at mid-time (no coast)",
                  "T{i} = 2 V{i}/A{i}"),
    "c": CaseRule("Δ{i} < V{i}²/A{i}", "triangular, peak √(Δ A) below V at mid-time",
                  "T{i} = 2 √(Δ{i}/A{i})"),
    "d": CaseRule("Δ{i} = 0", "no motion, the joint stays still", "T{i} = 0"),
}


@dataclass(frozen=True)
class JointCase:
    """A joint's fastest profile, its case, and the comparison that decides it.

    Attributes
    ----------
    joint : int
        1, 2 or 3.
    profile : JointProfile
        The joint's profile.
    threshold : float
        ``V^2 / A`` in rad (``inf`` beyond any float).
    """

    joint: int
    profile: JointProfile

    @property
    def threshold(self) -> float:
        """``V^2/A`` in rad: the displacement of the bang-bang profile."""
        return case_b_displacement(self.profile.V, self.profile.A)

    @property
    def case(self) -> str:
        """'a', 'b', 'c' or 'd'."""
        return self.profile.case

    @property
    def rule(self) -> CaseRule:
        """The meaning of the case (:data:`CASES`)."""
        return CASES[self.case]

    @property
    def comparison(self) -> str:
        """``Delta`` against ``V^2/A`` with the numbers, e.g. ``'Δ = 53.13° < V²/A = 54°'``."""
        p, i = self.profile, self.joint
        delta = abs(p.delta)
        if self.case == "d":
            return f"Δ{i} = 0"
        sign = {"a": ">", "b": "=", "c": "<"}[self.case]
        return (f"Δ{i} = {angle(delta)} {sign} V{i}²/A{i} = "
                f"{formats.velocity(p.V, unit=False)}²/{formats.acceleration(p.A, unit=False)} = "
                f"{angle(self.threshold)}")

    @property
    def reason(self) -> str:
        """The case, why, and the joint's time, e.g. for the exam's joint 2 towards ``q_B'``:
        ``'joint 2: Δ2 = 90° = V2²/A2 = 120²/160 = 90°, case b: bang-bang, ...; T2 = 1.5 s'``."""
        p, i = self.profile, self.joint
        _, time = self.rule.for_joint(i)
        if self.case == "d":
            return f"joint {i}: {self.comparison}, case d: {self.rule.profile}; {time} s"
        return (f"joint {i}: {self.comparison}, case {self.case}: {self.rule.profile}; "
                f"{time} = {formats.time(p.T)}")


def joint_case(joint: int, profile: JointProfile) -> JointCase:
    """The explained case of ``profile``, the fastest profile of joint ``joint`` (1-3).

    >>> from planar3r.core.trajectory import min_time_profile
    >>> import textwrap
    >>> print(textwrap.fill(joint_case(2, min_time_profile(math.pi / 2, math.radians(120),
    ...                                                    math.radians(160))).reason, 90))
    joint 2: Δ2 = 90° = V2²/A2 = 120²/160 = 90°, case b: bang-bang, V reached only at mid-time
    (no coast); T2 = 2 V2/A2 = 1.5 s
    """
    return JointCase(int(joint), profile)


@dataclass(frozen=True)
class MotionTimes:
    """A motion's time ``T = max(T_i)``: the joints that set it and those with slack."""

    motion: Motion
    joints: tuple[JointCase, JointCase, JointCase]

    @property
    def T(self) -> float:
        """The motion's time, s."""
        return self.motion.T

    @property
    def deciding(self) -> tuple[int, ...]:
        """The joints (1-based) whose own time is ``T``; none when nothing moves."""
        if self.T == 0:
            return ()
        return tuple(j.joint for j in self.joints if same_time(j.profile.T, self.T))

    @property
    def slack(self) -> tuple[int, ...]:
        """The joints (1-based) that could finish before ``T``."""
        return tuple(j.joint for j in self.joints if not same_time(j.profile.T, self.T))

    def formula(self, name: str = "T") -> str:
        """``T = max{T1, T2, T3}`` with the numbers, under the time's ``name`` (e.g. ``"T'"``)."""
        times = ", ".join(time(j.profile.T, unit=False) for j in self.joints)
        return f"{name} = max{{{times}}} = {time(self.T)}"

    def explain(self, name: str = "T") -> str:
        """:meth:`formula` and the joints that set the time (and those that finish early)."""
        if self.T == 0:
            return f"{self.formula(name)}: no joint moves"
        text = f"{self.formula(name)}, set by {joints_text(self.deciding)}"
        if self.slack:
            verb = "finishes" if len(self.slack) == 1 else "finish"
            text += f"; {joints_text(self.slack)} {verb} early"
        return text

    @property
    def reason(self) -> str:
        """:meth:`explain` under the name ``T``."""
        return self.explain()


def motion_times(motion: Motion) -> MotionTimes:
    """The explained time of an uncoordinated minimum-time motion (each joint as fast as it can).

    >>> import numpy as np
    >>> from planar3r import min_time_motion
    >>> m = min_time_motion([0, 0, 0], np.radians([0, 90, -90]), np.radians([90, 120, 60]),
    ...                     np.radians([150, 160, 240]))
    >>> print(motion_times(m).reason)
    T = max{0, 1.5, 1.75} = 1.75 s, set by joint 3; joints 1 and 2 finish early
    """
    j1, j2, j3 = (joint_case(i + 1, p) for i, p in enumerate(motion.profiles))
    return MotionTimes(motion, (j1, j2, j3))


@dataclass(frozen=True)
class Candidate:
    """One candidate motion of a Cartesian task: a start solution to a goal solution.

    Attributes
    ----------
    start_name, goal_name : str
        ``'A'``, ``"A'"``, ... and ``'B'``, ``"B'"``, ``"B''"``: primes number the solutions
        when a pose has two.
    start_index, goal_index : int
        Positions among the start's and the goal's inverse-kinematics solutions (0-based).
    times : MotionTimes
        The motion, its joints' cases and its time.
    time_name : str
        How the sheet names its time: ``"T'"``, ``"T''"`` (one start solution) or
        ``"T(A' -> B'')"``.
    free_q1 : str
        '' or the end(s) whose ``q1`` is free and was chosen to make the motion fastest:
        'start', 'goal' or 'start and goal'.
    """

    start_name: str
    goal_name: str
    start_index: int
    goal_index: int
    times: MotionTimes
    time_name: str
    free_q1: str = ""

    @property
    def label(self) -> str:
        """E.g. ``"A -> B''"``."""
        return f"{self.start_name} -> {self.goal_name}"

    @property
    def motion(self) -> Motion:
        """The motion."""
        return self.times.motion

    @property
    def T(self) -> float:
        """Its time, s."""
        return self.times.T


@dataclass(frozen=True)
class Choice:
    """The candidates of a task and the fastest one.

    Attributes
    ----------
    candidates : tuple of Candidate
        Start-major, as :attr:`planar3r.RestToRestPlan.candidates`; empty when a pose is out of
        reach.
    best : int
        Index of the fastest (the first of equally fast ones); -1 without candidates.
    """

    candidates: tuple[Candidate, ...]
    best: int

    @property
    def fastest(self) -> Candidate | None:
        """The chosen candidate, or ``None``."""
        return self.candidates[self.best] if self.candidates else None

    @property
    def T(self) -> float:
        """The minimum time, s (``nan`` without candidates)."""
        return self.fastest.T if self.fastest is not None else math.nan

    @property
    def ties(self) -> tuple[int, ...]:
        """Indices of the other candidates that take the same time (:func:`same_time`)."""
        return tuple(k for k, c in enumerate(self.candidates)
                     if k != self.best and same_time(c.T, self.T))

    @property
    def formula(self) -> str:
        """``T = min{T', T''} = 1.5 s``-style, as the exam writes it."""
        names = ", ".join(c.time_name for c in self.candidates)
        return f"T = min{{{names}}} = {time(self.T)}"

    @property
    def minimum(self) -> str:
        """The minimum time and the motion that takes it, e.g. ``"minimum time T = min{T',
        T''} = 1.5 s, by A -> B''"`` (:data:`NO_MOTION` without candidates)."""
        if self.fastest is None:
            return NO_MOTION
        return f"minimum time {self.formula}, by {self.fastest.label}"

    @property
    def free_q1(self) -> str:
        """'' or the end(s) whose ``q1`` is free ('start', 'goal' or 'start and goal')."""
        return self.candidates[0].free_q1 if self.candidates else ""

    @property
    def free_q1_reason(self) -> str:
        """For a free ``q1`` (empty otherwise): which, and how each candidate takes it."""
        if not self.free_q1:
            return ""
        return f"{free_q1(self.free_q1)}: each candidate uses the value that makes it fastest"

    @property
    def tie_reason(self) -> str:
        """Why candidates tie (empty when none does), e.g. both set by joint 2 moving by 90°."""
        best = self.fastest
        if not self.ties or best is None:
            return ""
        others = [self.candidates[k] for k in self.ties]
        names = " and ".join([best.label] + [c.label for c in others])
        shared = [j for j in best.times.deciding
                  if all(j in c.times.deciding for c in others)]
        every = "both" if len(others) == 1 else "all"
        if shared:
            j = shared[0]
            deltas = {angle(abs(c.times.joints[j - 1].profile.delta)) for c in [best, *others]}
            why = (f"{every} are set by joint {j}, which turns by {deltas.pop()} in each"
                   if len(deltas) == 1 else
                   f"{every} are set by joint {j}, whose profiles take the same time")
        else:
            why = "their slowest joints take the same time"
        return (f"{names} take the same time T = {time(self.T)} (within "
                f"{formats.number(TIME_RTOL)} of it): {why}; either is a minimum-time solution")


def prime_marks(n: int) -> list[str]:
    """The exam's marks for ``n`` solutions of one pose: none for one, else ', '', ...

    >>> prime_marks(1), prime_marks(2)
    ([''], ["'", "''"])
    """
    return [""] if n == 1 else ["'" * (k + 1) for k in range(n)]


def choose(plan: RestToRestPlan) -> Choice:
    """The candidates of a plan, named as the exam names them, and the fastest.

    >>> import numpy as np
    >>> from planar3r import Planar3R, plan_rest_to_rest
    >>> plan = plan_rest_to_rest(Planar3R(1, 0.5, 0.25), [1.75, 0, 0], [1.25, 0.5, 0],
    ...                          np.radians([90, 120, 60]), np.radians([150, 160, 240]))
    >>> choice = choose(plan)
    >>> [c.label for c in choice.candidates], choice.formula
    (["A -> B'", "A -> B''"], "T = min{T', T''} = 1.5 s")
    """
    n_start, n_goal = len(plan.q_start_solutions), len(plan.q_goal_solutions)
    starts, goals = prime_marks(n_start), prime_marks(n_goal)
    free = " and ".join(end for end, is_free in (("start", plan.start_free_q1),
                                                 ("goal", plan.goal_free_q1)) if is_free)
    candidates = []
    for k, motion in enumerate(plan.candidates):
        i, j = divmod(k, n_goal)
        start, goal = f"A{starts[i]}", f"B{goals[j]}"
        name = f"T{starts[i]}{goals[j]}" if n_start == 1 else f"T({start} -> {goal})"
        candidates.append(Candidate(start, goal, i, j, motion_times(motion), name, free))
    best = min(range(len(candidates)), key=lambda k: candidates[k].T) if candidates else -1
    return Choice(tuple(candidates), best)


@dataclass(frozen=True)
class Uniqueness:
    """Whether the minimum-time trajectory is unique, and why.

    Attributes
    ----------
    unique : bool
    reason : str
        One or two sentences.
    """

    unique: bool
    reason: str


def uniqueness(choice: Choice) -> Uniqueness:
    """Whether the fastest candidate's trajectory is the only minimum-time one.

    It is not when another candidate ties, when a joint has slack (it may move more slowly or
    with extra motion and still stop by ``T``), when a joint turns by half a turn (either way
    round takes the same time), or when a free ``q1`` leaves a whole family of fastest starts.

    >>> import numpy as np
    >>> from planar3r import Planar3R, plan_rest_to_rest
    >>> plan = plan_rest_to_rest(Planar3R(1, 0.5, 0.25), [1.75, 0, 0], [1.25, 0.5, 0],
    ...                          np.radians([90, 120, 60]), np.radians([150, 160, 240]))
    >>> uniqueness(choose(plan)).unique
    False
    """
    best = choice.fastest
    if best is None:
        return Uniqueness(True, f"{capital_first(NO_MOTION)}.")
    if best.T == 0:
        return Uniqueness(True, "Unique: the goal configuration is the start one, no motion is "
                                "needed.")
    reasons = []
    if choice.ties:
        others = " and ".join(choice.candidates[k].label for k in choice.ties)
        reasons.append(f"the motion {others} reaches another goal configuration in the same "
                       f"time T")
    slack = best.times.slack
    if slack:
        one = len(slack) == 1
        reasons.append(
            f"{joints_text(slack)} of {best.label} finish{'es' if one else ''} before T, so "
            f"{'it' if one else 'they'} can move more slowly or with some extra motion and still "
            f"stop at {'its' if one else 'their'} goal by T: infinitely many trajectories take "
            f"the minimum time (for instance all joints coordinated to end together at T)")
    half = [j.joint for j in best.times.joints
            if abs(abs(j.profile.delta) - math.pi) <= HALF_TURN_RTOL * math.pi]
    if half:
        one = len(half) == 1
        reasons.append(f"{joints_text(half)} turn{'s' if one else ''} by 180°, which takes the "
                       f"same time either way round")
    if best.free_q1 and {1, 3} & set(slack):
        them = "them" if " and " in best.free_q1 else "it"
        reasons.append(f"{free_q1(best.free_q1)}, and other values of {them} keep every joint "
                       f"within T")
    if reasons:
        return Uniqueness(False, "Not unique: " + "; ".join(reasons) + ".")
    return Uniqueness(True, "Unique: every joint needs exactly T, and each joint's "
                            "bang-coast-bang (or bang-bang) profile is its only fastest "
                            "rest-to-rest motion.")
