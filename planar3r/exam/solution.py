"""The whole solution of one variant of the exam, as frozen objects -- and as JSON and Markdown.

An instructor states a variant in the exam's units (:class:`planar3r.exam.ExamData`);
:func:`build_solution` answers every question of the exam and returns a :class:`Solution` made
of the answer objects of :mod:`planar3r.exam.answers`, each with the facts that explain it.
:meth:`Solution.as_dict` writes it as plain data for :func:`json.dumps` (units in the key names,
angles in degrees) and :func:`solution_markdown` as a solution sheet, in the exam's order; both
only read its fields.

>>> from planar3r import exam
>>> sol = build_solution(exam.EXAM)
>>> sol.primary.region.annuli, sol.secondary.region.annuli, sol.T
(((0.25, 1.75),), ((0.75, 1.25),), 1.5)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core import angles, formats, manipulability
from ..core.deprecation import module_getattr
from ..core.formats import acceleration, angle, interval, length, time, vector, velocity
from ..core.workspace import Region
from . import answers
from .data import GRID_STEP, DataError, ExamData

#: Names the module had from others before its sentences moved to the answer objects, kept for
#: the old module path ``planar3r.solution`` until planar3r 0.2.0 (each warns).
__getattr__ = module_getattr(__name__, {
    "wrap": ("planar3r.core.angles.wrap", angles.wrap),
    "ManipulabilityMaximum": ("planar3r.core.manipulability.ManipulabilityMaximum",
                              manipulability.ManipulabilityMaximum),
    "fmt": ("planar3r.core.formats.number", formats.number),
})


@dataclass(frozen=True)
class Solution:
    """Every answer of the exam for one variant, each with its explanation.

    Attributes
    ----------
    data : ExamData
        The variant.
    primary, secondary : answers.PrimaryWorkspace, answers.SecondaryWorkspace
        The workspaces of Exercise 1 with what decides them.
    auxiliary : Region
        The two-link sub-arm's annulus ``[|l1 - l2|, l1 + l2]``.
    singularities : answers.Singularities
        The four singular ``(q2, q3)`` (also :attr:`singular`) and how eq. (1) gives them.
    maximum : answers.MaxManipulability
        ``H*``, its maximisers and the exam's grid value, with the sentences that explain them.
    start, goal : answers.Reachability
        The two poses of Exercise 2, their inverse-kinematics solutions and why.
    choice : answers.Choice
        The candidate motions, their cases and times, the fastest and ties.
    uniqueness : answers.Uniqueness
        Whether the minimum-time trajectory is unique, and why.
    """

    data: ExamData
    primary: answers.PrimaryWorkspace
    secondary: answers.SecondaryWorkspace
    auxiliary: Region
    singularities: answers.Singularities
    maximum: answers.MaxManipulability
    start: answers.Reachability
    goal: answers.Reachability
    choice: answers.Choice
    uniqueness: answers.Uniqueness

    @property
    def singular(self) -> tuple[answers.SingularConfiguration, ...]:
        """The four singular ``(q2, q3)``."""
        return self.singularities.configurations

    @property
    def best(self) -> answers.Candidate:
        """The fastest candidate motion."""
        return self.choice.candidates[self.choice.best]

    @property
    def T(self) -> float:
        """The minimum time, s."""
        return float(self.choice.T)

    def as_dict(self) -> dict[str, Any]:
        """The solution as JSON-ready data: units in the key names, angles in degrees, full
        precision.

        - ``data``: the input, :meth:`ExamData.as_dict`;
        - ``primary_workspace_m``, ``secondary_workspace_m``, ``auxiliary_workspace_m``: lists of
          ``[inner, outer]`` radii (an empty list for an empty region), and the matching
          ``*_shape`` ('annulus', 'disk', 'disk + annulus', 'empty', ...);
        - ``secondary_workspace_pieces``: the two candidate pieces, each ``{"piece": "annulus" |
          "disk", "interval_m": [lo, hi], "empty": bool, "reason": str}``, ``interval_m`` taken
          before emptiness is decided (``lo > hi``: empty);
        - ``singular_configurations_deg``: the ``[q2, q3]`` pairs with ``H = 0``;
        - ``max_manipulability``: ``{"H_m2": H*, "q2_q3_deg": [[q2*, q3*], [-q2*, -q3*]],
          "accuracy_m2": ..., "grid_step_rad": ..., "grid_H_m2": ..., "grid_q2_q3_deg":
          [...]}`` (and, for older scripts, the same numbers as ``H``, ``accuracy``, ``grid_H``);
        - ``ik_start_deg``, ``ik_goal_deg``: the inverse-kinematics solutions (with ``q1 = 0``
          for a free ``q1``), ``ik_start_free_q1``, ``ik_goal_free_q1`` and ``ik_start_reason``,
          ``ik_goal_reason``;
        - ``candidates``: one per pair of solutions, with ``label`` (e.g. ``"A -> B''"``),
          ``q_start_deg``, ``q_goal_deg``, ``delta_deg``, ``case_b_displacement_deg``,
          ``cases``, ``case_reasons``, ``accel_times_s``, ``peak_velocity_deg_s``,
          ``joint_times_s``, ``T_s``, ``free_q1``;
        - ``best_candidate`` (index), ``T_s``, ``q_start_deg`` and ``q_goal_deg`` of the best,
          ``ties`` (indices) and ``tie_reason``;
        - ``unique`` (bool) and ``uniqueness`` (the reason, a sentence).
        """
        mh = self.maximum
        best = self.best
        return {
            "data": self.data.as_dict(),
            "primary_workspace_m": _annuli(self.primary.region),
            "primary_workspace_shape": self.primary.region.describe(),
            "secondary_workspace_m": _annuli(self.secondary.region),
            "secondary_workspace_shape": self.secondary.shape,
            "secondary_workspace_pieces": [
                {"piece": p.piece, "interval_m": [float(p.lo), float(p.hi)], "empty": p.empty,
                 "reason": p.reason} for p in self.secondary.pieces],
            "auxiliary_workspace_m": _annuli(self.auxiliary),
            "auxiliary_workspace_shape": self.auxiliary.describe(),
            "singular_configurations_deg": [_deg([s.q2, s.q3]) for s in self.singular],
            "max_manipulability": {
                "H_m2": mh.value,
                "q2_q3_deg": _deg(mh.configurations),
                "accuracy_m2": mh.accuracy,
                "grid_step_rad": GRID_STEP,
                "grid_H_m2": mh.grid_value,
                "grid_q2_q3_deg": _deg(mh.grid_configuration),  # wrapped to (-180, 180]
                "H": mh.value,  # the keys without a unit, kept for scripts written before
                "accuracy": mh.accuracy,
                "grid_H": mh.grid_value,
            },
            "ik_start_deg": _deg(self.start.solutions),
            "ik_goal_deg": _deg(self.goal.solutions),
            "ik_start_free_q1": self.start.free_q1,
            "ik_goal_free_q1": self.goal.free_q1,
            "ik_start_reason": self.start.reason,
            "ik_goal_reason": self.goal.reason,
            "candidates": [_candidate_dict(c) for c in self.choice.candidates],
            "best_candidate": self.choice.best,
            "T_s": self.T,
            "q_start_deg": _deg(best.motion.q_start),
            "q_goal_deg": _deg(best.motion.q_goal),
            "ties": list(self.choice.ties),
            "tie_reason": self.choice.tie_reason,
            "unique": self.uniqueness.unique,
            "uniqueness": self.uniqueness.reason,
        }


def _deg(a) -> Any:
    """Radians to degrees as plain floats (lists for arrays), ``-0.0`` turned into ``0.0``."""
    d = np.degrees(np.asarray(a, dtype=float)) + 0.0
    return d.tolist()


def _annuli(region: Region) -> list[list[float]]:
    return [[float(inner), float(outer)] for inner, outer in region.annuli]


def _candidate_dict(c: answers.Candidate) -> dict[str, Any]:
    m = c.motion
    return {
        "label": c.label,
        "start_solution": c.start_index,
        "goal_solution": c.goal_index,
        "q_start_deg": _deg(m.q_start),
        "q_goal_deg": _deg(m.q_goal),
        "delta_deg": _deg(m.delta),
        "case_b_displacement_deg": _deg([j.threshold for j in c.times.joints]),
        "cases": list(m.cases),
        "case_reasons": [j.reason for j in c.times.joints],
        "accel_times_s": [p.Ts for p in m.profiles],
        "peak_velocity_deg_s": _deg([p.peak_velocity for p in m.profiles]),
        "joint_times_s": m.joint_times.tolist(),
        "T_s": float(m.T),
        "free_q1": c.free_q1,
    }


def _reachability(data: ExamData, option: str) -> answers.Reachability:
    """The answer for the start or the goal; :class:`DataError` when it is out of reach."""
    pose, r = (data.start, data.r_start) if option == "start" else (data.goal, data.r_goal)
    answer = answers.reachability(*data.lengths_m, *r)
    if not answer.reachable:
        x, y, phi = answer.pose
        raise DataError(option, f"pose (x={length(x)}, y={length(y)}, phi={angle(phi)}) is "
                                f"{answer.reason}; choose x, y, phi that put the wrist point "
                                f"within [|l1 - l2|, l1 + l2] = {interval(answer.ra, answer.Ra)} "
                                f"of the base")
    return answer


def build_solution(data: ExamData) -> Solution:
    """Solve every question of the exam for ``data``.

    Raises
    ------
    DataError
        If the start or the goal pose is out of reach (option ``'start'`` or ``'goal'``).

    Examples
    --------
    >>> from planar3r import exam
    >>> sol = build_solution(exam.EXAM)
    >>> [(c.label, round(c.T, 4), c.motion.cases) for c in sol.choice.candidates]
    [("A -> B'", 1.75, ('d', 'b', 'a')), ("A -> B''", 1.5, ('c', 'b', 'a'))]
    >>> np.degrees(sol.best.motion.q_goal).round(2).tolist(), sol.uniqueness.unique
    ([53.13, -90.0, 36.87], False)
    """
    start = _reachability(data, "start")
    goal = _reachability(data, "goal")
    arm = data.arm
    choice = answers.choose(data.plan())
    return Solution(
        data=data,
        primary=answers.primary_workspace(*arm.lengths),
        secondary=answers.secondary_workspace(*arm.lengths),
        auxiliary=arm.auxiliary_workspace(),
        singularities=answers.singularities(*arm.lengths),
        maximum=answers.max_manipulability(*arm.lengths, step=GRID_STEP),  # the exam's grid
        start=start,
        goal=goal,
        choice=choice,
        uniqueness=answers.uniqueness(choice),
    )


# --- Markdown -------------------------------------------------------------------------------


def solution_markdown(sol: Solution) -> str:
    """The solution sheet for ``sol``, in the exam's order: every sentence is a field of an
    answer object (:mod:`planar3r.exam.answers`), every number written by the formatter of its
    quantity (:mod:`planar3r.core.formats`: lengths and times to 4 decimals, angles in degrees
    to 2).

    Examples
    --------
    >>> from planar3r import exam
    >>> text = solution_markdown(build_solution(exam.EXAM))
    >>> "T = min{T', T''} = 1.5 s" in text
    True
    """
    d = sol.data
    l1, l2, l3 = d.lengths_m
    out: list[str] = []
    add = out.append
    add("# Solution")
    add("")
    (xa, ya, pa), (xb, yb, pb) = d.r_start, d.r_goal
    add(f"Data: l1 = {length(l1)}, l2 = {length(l2)}, l3 = {length(l3)}; "
        f"r_A = (x, y, φ) = ({length(xa)}, {length(ya)}, {angle(pa)}), "
        f"r_B = ({length(xb)}, {length(yb)}, {angle(pb)}); V = {vector(d.V, velocity)}, "
        f"A = {vector(d.A, acceleration)}.")
    add("")
    add("## Exercise 1")
    add("")
    add("### Primary workspace")
    add("")
    primary = sol.primary
    add(f"Points reached with at least one orientation. {primary.formula}.")
    add("")
    add(f"Primary workspace: **{primary.region.describe()}**, "
        f"{answers.region_text(primary.region)} (ρ = √(x² + y²), the distance from the base): "
        f"{primary.reason}.")
    add("")
    add("### Secondary workspace")
    add("")
    secondary = sol.secondary
    add("Points reached with every orientation φ in (−180°, 180°].")
    add("")
    add(f"{secondary.construction}. So ρ is in one of two pieces:")
    add("")
    for piece in secondary.pieces:
        add(f"- {piece.reason}")
    add("")
    where = ("no point is reached with every orientation" if secondary.region.is_empty
             else answers.region_text(secondary.region))
    add(f"Secondary workspace: **{secondary.shape}**: {where} ({secondary.reason}).")
    add("")
    add("### Singular configurations")
    add("")
    singular = sol.singularities
    add(f"{singular.squares}. {answers.capital_first(singular.rule)}. The singular (q2, q3) are")
    add("")
    add(f"{singular.pairs}: {answers.SINGULAR_SHAPE}.")
    add("")
    for s in singular.configurations:
        add(f"- {s.reason}.")
    add("")
    add(f"In each, {singular.reason}.")
    add("")
    add("### Maximum manipulability")
    add("")
    add(sol.maximum.reason)
    add("")
    add("## Exercise 2")
    add("")
    add("### Inverse kinematics")
    add("")
    for name, pose in (("A", sol.start), ("B", sol.goal)):
        names = [f"{name}{p}" for p in answers.prime_marks(len(pose.solutions))]
        listed = "; ".join(f"q_{n} = {vector(q)}" for n, q in zip(names, pose.solutions,
                                                                    strict=True))
        if pose.free_q1:
            half = angle(np.pi)
            listed = f"q_{name} = (q1, {half}, {angle(pose.pose[2])} − q1 − {half})"
        add(f"- r_{name}: {pose.reason}. {listed}.")
    add("")
    add("Every pairing of a start and a goal solution is a candidate; each joint moves on its "
        "own fastest rest-to-rest profile (joints not coordinated), turning the shorter way "
        "round (Δi = |qi(T) − qi(0)| ≤ 180°), and a candidate takes T = max{T1, T2, T3}.")
    for pose, end in ((sol.start, "start"), (sol.goal, "goal")):
        if pose.free_q1:
            add("")
            add(f"{answers.capital_first(answers.free_q1(end))}, so each candidate is a "
                f"one-parameter family: joint 2's displacement is fixed and only the split of "
                f"Δ1 + Δ3 between joints 1 and 3 changes with q1. Each candidate below is the "
                f"member that is fastest, found exactly (both joints turning the same way, "
                f"balanced so that T1 = T3).")
    add("")
    add("### Candidate motions")
    for c in sol.choice.candidates:
        m = c.motion
        add("")
        add(f"**{c.label}**: from {vector(m.q_start)} to {vector(m.q_goal)}.")
        add("")
        add("| joint | Δ (°) | V²/A (°) | case | Ts (s) | peak velocity (deg/s) | Ti (s) |")
        add("|---|---|---|---|---|---|---|")
        for j in c.times.joints:
            p = j.profile
            add(f"| {j.joint} | {angle(abs(p.delta), unit=False)} | "
                f"{angle(j.threshold, unit=False)} | {j.case} | {time(p.Ts, unit=False)} | "
                f"{velocity(p.peak_velocity, unit=False)} | {time(p.T, unit=False)} |")
        add("")
        for j in c.times.joints:
            add(f"- {j.reason}.")
        add("")
        add(f"{c.times.explain(c.time_name)}.")
    add("")
    add("Cases (eqs. (2)-(4) of the exam):")
    add("")
    for letter in sorted({x for c in sol.choice.candidates for x in c.motion.cases}):
        add(f"- {letter}: {answers.CASES[letter].generic}.")
    add("")
    add("### Minimum time")
    add("")
    best = sol.best
    add(f"{sol.choice.formula}, with the motion {best.label}: from q(0) = "
        f"{vector(best.motion.q_start)} to the goal configuration q(T) = "
        f"{vector(best.motion.q_goal)} "
        f"(joint cases {', '.join(best.motion.cases)}).")
    if sol.choice.tie_reason:
        add("")
        add(f"{answers.capital_first(sol.choice.tie_reason)}.")
    add("")
    add("### Uniqueness")
    add("")
    add(sol.uniqueness.reason)
    return "\n".join(out) + "\n"
