"""One check per answer of a practice exam: what the answer means, to the tolerances of :mod:`.key`,
and a hint that never gives the correct value away."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from ..core.formats import number
from ..core.tolerances import (
    CHECK_EDGE_DEG,
    CHECK_EDGE_RTOL,
    NEGATIVE_LENGTH_RTOL,
)
from ..core.workspace import merge_intervals
from ..exam import GRID_STEP, answers
from .key import ANGLE_TOL_DEG, H_MAX_DIGITS, T_TOL_S, Truth
from .values import (
    FULL_TURN_RAD,
    WrongKindError,
    angle_gap,
    as_number,
    as_numbers,
    as_pairs,
    as_pieces,
    close,
    count_words,
    describe,
    is_sequence,
    length_text,
    ordinal,
    same_angles,
    same_to_digits,
    significant_digits,
    written_decimal,
)


class Verdict(NamedTuple):
    """The check of one answer.

    Attributes
    ----------
    name : str
        The answer's name, e.g. ``'R1'``.
    status : str
        ``'right'``, ``'wrong'``, ``'unanswered'`` or ``'not run'`` (the cell that gives the
        answer did not run through: its value is not the one written there).
    message : str
        What follows the name on the printed line: why it is right, or a hint.
    """

    name: str
    status: str
    message: str

    @property
    def line(self) -> str:
        """The printed line: ``✓ NAME ...``, ``✗ NAME ...``, ``… NAME not answered yet`` or
        ``… NAME not checked: ...``."""
        mark = {"right": "✓", "wrong": "✗", "unanswered": "…", "not run": "…"}[self.status]
        return f"{mark} {self.name} {self.message}"


def right(name: str, why: str) -> Verdict:
    return Verdict(name, "right", f"is right {why}")


def wrong(name: str, hint: str) -> Verdict:
    return Verdict(name, "wrong", f"is not right: {hint}")


_HALF_DEGREE = "half a degree" if ANGLE_TOL_DEG == 0.5 else f"{number(ANGLE_TOL_DEG)} deg"


def _mm(truth: Truth) -> str:
    return f"(to within {length_text(truth.length_tol)})"


def _negative(x: float, truth: Truth) -> bool:
    """Below zero by more than round-off (a tiny ``-1e-17`` from ``l3 - (l1 - l2)`` is 0)."""
    return x < -NEGATIVE_LENGTH_RTOL * sum(truth.data.lengths_m)


def _length_slip(x: float, correct: float, tol: float) -> str | None:
    """The unit a length ``x`` seems to be written in, if not m (``'cm'`` or ``'mm'``)."""
    for factor, unit in ((100.0, "cm"), (1000.0, "mm")):
        if correct != 0 and close(x / factor, correct, tol):
            return unit
    return None


def _check_radius(name: str, value: Any, truth: Truth) -> Verdict:
    x = as_number(value)
    correct = getattr(truth.key, name)
    tol = truth.length_tol
    if _negative(x, truth):
        return wrong(name, "a radius is never negative.")
    if close(x, correct, tol):
        return right(name, _mm(truth))
    unit = _length_slip(x, correct, tol)
    if unit:
        return wrong(name, f"lengths in metres, please (your value looks like {unit}).")
    return wrong(name, RADIUS_HINTS[name])


#: The hints of a wrong radius: the question to ask, never the formula that answers it.
RADIUS_HINTS = {
    "R1": "how far from the base can the tip get? Picture the configuration that takes it "
          "farthest.",
    "r1": "how close to the base can the tip come? It reaches the base when the three links "
          "can close up into a triangle (the triangle inequality); when one link is too long "
          "for that, a hole is left around the base — picture the arm folded as far as it goes.",
}


_SECONDARY_RULE = ("every orientation φ is reached at a distance ρ when the wrist can be "
                   "anywhere on the circle of radius l3 around the tip: find the ρ for which that "
                   "whole circle lies in the workspace of the first two links.")

#: Said when a list of plain numbers was read as that many pieces of zero width (it may have
#: been meant as one interval).
_PLAIN_NUMBERS = (" (A list of plain numbers is read as that many pieces of zero width, a point "
                  "or a circle each; an interval is written (lo, hi).)")


def _plain_numbers(value: Any) -> bool:
    return (isinstance(value, list) or (isinstance(value, np.ndarray) and value.ndim == 1)) \
        and len(value) > 1 and not any(is_sequence(v) for v in value)


def _check_secondary(name: str, value: Any, truth: Truth) -> Verdict:
    verdict = _secondary(name, value, truth)
    if verdict.status == "wrong" and _plain_numbers(value):
        return verdict._replace(message=verdict.message + _PLAIN_NUMBERS)
    return verdict


def _secondary(name: str, value: Any, truth: Truth) -> Verdict:
    pieces = as_pieces(value)
    tol = truth.length_tol
    if len(pieces):
        backwards = np.flatnonzero(pieces[:, 0] > pieces[:, 1] + tol)
        if len(backwards):
            return wrong(name, f"write each interval as (lo, hi) with lo ≤ hi (your "
                                f"{ordinal(int(backwards[0]))} is not).")
        if _negative(float(pieces.min()), truth):
            return wrong(name, "ρ is a distance from the base, never negative.")
        pieces = np.sort(pieces, axis=1)  # lo a round-off above hi: the same point or circle
    mine = merge_intervals(pieces, tol)  # as a workspace's annuli are
    correct = merge_intervals(np.array(truth.key.secondary, dtype=float).reshape(-1, 2), tol)

    def same(p: tuple[float, float], c: tuple[float, float]) -> bool:
        return close(p[0], c[0], tol) and close(p[1], c[1], tol)

    if len(mine) == len(correct) and all(same(p, c) for p, c in zip(mine, correct,
                                                                     strict=True)):
        return right(name, f"{_mm(truth)[:-1]}, every piece)")
    if len(mine) == len(correct) and correct and _length_slip(mine[-1][1], correct[-1][1], tol):
        unit = _length_slip(mine[-1][1], correct[-1][1], tol)
        return wrong(name, f"lengths in metres, please (your values look like {unit}).")

    def at_base(p: tuple[float, float]) -> bool:
        return p[0] <= tol

    def thin(p: tuple[float, float]) -> bool:
        return p[1] - p[0] <= tol

    mine_base = [p for p in mine if at_base(p)]
    true_base = [p for p in correct if at_base(p)]
    mine_away = [p for p in mine if not at_base(p)]
    true_away = [p for p in correct if not at_base(p)]
    if bool(mine_base) != bool(true_base):
        if true_base and thin(true_base[0]):
            lead = ("a piece around the base is missing, a single point: when l3 = |l1 − l2| "
                    "exactly, the base itself is reached with every orientation")
        elif true_base:
            lead = "a piece around the base (a disk) is missing"
        else:
            lead = "there is no piece around the base"
        return wrong(name, f"{lead}; {_SECONDARY_RULE}")
    if len(mine_away) != len(true_away):
        if len(mine_away) > len(true_away):
            lead = "you have more pieces away from the base than there are"
        elif any(thin(p) for p in true_away):
            lead = ("a piece of zero width away from the base is missing: lengths that balance "
                    "exactly leave a single circle where every orientation is reached")
        else:
            lead = "a piece away from the base (an annulus) is missing"
        return wrong(name, f"{lead}; {_SECONDARY_RULE}")
    off = [k for k, (p, c) in enumerate(zip(mine, correct, strict=True)) if not same(p, c)]
    if not off:  # pragma: no cover -- the counts agree and every piece matched: right above
        return wrong(name, _SECONDARY_RULE)
    k = off[0]
    inner, outer = (not close(mine[k][i], correct[k][i], tol) for i in (0, 1))
    which = "both ends" if inner and outer else "the inner end" if inner else "the outer end"
    return wrong(name, f"the right pieces, but {which} of your {ordinal(k)} piece "
                        f"{'are' if inner and outer else 'is'} off: {_SECONDARY_RULE}")


def _check_singular(name: str, value: Any, truth: Truth) -> Verdict:
    pairs = as_pairs(value, allow_bare=False)
    correct = np.array(truth.key.singular, dtype=float).reshape(-1, 2)

    def verdict_for(candidates: np.ndarray) -> tuple[list[int], int]:
        # match[i, j]: candidate i is the singular pair j (both angles, modulo a full turn)
        gap = angle_gap(candidates[:, None, :], correct[None, :, :])
        match = np.all(gap <= ANGLE_TOL_DEG + CHECK_EDGE_DEG, axis=2)
        extra = np.flatnonzero(~match.any(axis=1))
        missing = int(np.sum(~match.any(axis=0)))
        return [int(extra[0])] if len(extra) else [], missing

    extra, missing = verdict_for(pairs)
    if not extra and not missing:
        return right(name, f"(every singular (q2, q3), and nothing else, to within "
                            f"{_HALF_DEGREE})")
    if len(pairs) and verdict_for(np.degrees(pairs)) == ([], 0):
        return wrong(name, "angles in degrees, please (your pairs look like radians).")
    rule = ("H² = det(J Jᵀ) is a sum of squares, one per 2×2 minor of J (eq. (1)), so H "
            "vanishes only where every one of them does: find each (q2, q3) where they all "
            "vanish, and list each once modulo a full turn.")
    if extra:
        which = ordinal(extra[0])
        return wrong(name, f"your {which} pair is not singular (H does not vanish there); {rule}")
    lead = "a singular pair is missing" if missing == 1 else "some singular pairs are missing"
    return wrong(name, f"{lead}: {rule}")


_DIGITS = count_words(H_MAX_DIGITS)
_STEP = f"{number(GRID_STEP)} rad"  # the exam's grid's


def _check_H_max(name: str, value: Any, truth: Truth, text: str | None = None) -> Verdict:
    x = as_number(value)
    correct = truth.key.H_max
    if x < 0:
        return wrong(name, "H = √det(J Jᵀ) is never negative.")
    written = written_decimal(value, text)
    if same_to_digits(written, correct, H_MAX_DIGITS):
        return right(name, f"(H* to {_DIGITS} significant digits, rounded or cut)")
    digits = significant_digits(written)
    if digits < H_MAX_DIGITS and x > 0 and same_to_digits(written, correct, digits):
        return wrong(name, f"the digits you give are right, but too few: give H* to {_DIGITS} "
                            f"significant digits (a zero at the end counts when you write it).")
    if x > 0 and same_to_digits(written_decimal(math.sqrt(x)), correct, H_MAX_DIGITS):
        return wrong(name, "that looks like det(J Jᵀ) = H²: take its square root.")
    # No "too large" or "too small": a direction would let the answer be found by bisection.
    return wrong(name, "H* is the largest value of H(q2, q3) = √det(J Jᵀ): check your formula "
                        "for H, search it on a fine grid of (q2, q3), then refine around the "
                        "grid's best point.")


def is_maximiser(q: np.ndarray, truth: Truth) -> bool:
    """Whether ``q`` (deg) is what the exam's method gives: within half a degree
    (:data:`ANGLE_TOL_DEG`, in each angle) of an exact maximiser or of the exam grid's best
    point near it, or anywhere ``H`` is within what the best point of a grid of the exam's step
    can miss ``H*`` by for this arm (:func:`~planar3r.practice.key.grid_miss`, worst over the
    grid's placements). Closeness alone would not do: where ``H`` is flat along a direction
    the grid's best point can be more than half a step from the maximiser."""
    if any(same_angles(q, m, ANGLE_TOL_DEG) for m in (*truth.maximisers, *truth.grid_points)):
        return True
    if same_angles(q, truth.grid_maximiser, ANGLE_TOL_DEG):
        return True
    h = float(truth.data.arm.manipulability(*np.radians(np.mod(q + 180.0, 360.0) - 180.0)))
    return math.isfinite(h) and h >= truth.key.H_max - truth.grid_miss * (1 + CHECK_EDGE_RTOL)


def _check_q_max(name: str, value: Any, truth: Truth) -> Verdict:
    try:
        q = as_numbers(value, 2)
    except WrongKindError:
        if is_sequence(value) and len(value) == 3:
            raise WrongKindError(f"{describe(value)} (H does not depend on q1: give (q2, q3) "
                                  f"only)") from None
        raise
    if is_maximiser(q, truth):
        return right(name, f"(a maximiser of H, to what the best point of a grid of step "
                           f"{_STEP} can miss for this arm)")
    if np.all(np.abs(q) <= FULL_TURN_RAD) and is_maximiser(np.degrees(q), truth):
        return wrong(name, "angles in degrees, please (your values look like radians).")
    return wrong(name, "H there is lower than H* by more than the best point of the exam's "
                        "grid can miss: look where the map of H(q2, q3) peaks (there are "
                        f"two maximisers: {answers.MAXIMISER_SYMMETRY}).")


def _check_T(name: str, value: Any, truth: Truth) -> Verdict:
    x = as_number(value)
    correct = truth.key.T
    if x < 0:
        return wrong(name, "a time is never negative.")
    if close(x, correct, T_TOL_S):
        return right(name, f"(to within {number(T_TOL_S * 1000)} ms)")
    if correct != 0 and close(x / 1000, correct, T_TOL_S):
        return wrong(name, "times in seconds, please (your value looks like ms).")
    rule = ("which joint is the slowest? compare Δ with V²/A for each joint (cases a–d), take "
            "each candidate's largest joint time, then the smallest over the candidates.")
    if any(close(x, m.T, T_TOL_S) for m in truth.plan.candidates):
        return wrong(name, "that is the time of a slower candidate: the minimum is over every "
                            "pairing of a start and a goal inverse-kinematics solution.")
    best = truth.plan.best
    moving = [t for t in best.joint_times if t > 0] if best is not None else []
    if moving and close(x, min(moving), T_TOL_S):
        return wrong(name, "a motion ends when its slowest joint arrives: a candidate takes the "
                            "largest of its joints' times.")
    return wrong(name, rule)  # no "too short" or "too long": that would allow bisection


def _goal_solution(q: np.ndarray, truth: Truth) -> np.ndarray | None:
    """The exact goal configuration (deg) that ``q`` (deg) is, to :data:`ANGLE_TOL_DEG` in each
    angle: one of the goal's inverse-kinematics solutions or, when the goal's q1 is free, the
    member ``(q1, 180, phi_B - q1 - 180)`` of the family with ``q``'s q1; None if it is none."""
    plan = truth.plan
    for solution in plan.q_goal_solutions:
        exact = np.degrees(np.asarray(solution, dtype=float))
        if same_angles(q, exact):
            return exact
    if plan.goal_free_q1:
        phi = math.degrees(truth.data.r_goal[2])
        if same_angles(q[1], 180.0) and same_angles(q.sum(), phi):
            return np.array([q[0], 180.0, phi - q[0] - 180.0])
    return None


def _time_to(q: np.ndarray, truth: Truth) -> float:
    """The minimum time (s) of a motion from the start (any of its solutions, over its family
    when its q1 is free) to the goal configuration ``q`` (deg)."""
    from ..core.planning import fastest_member

    plan, data = truth.plan, truth.data
    qb = np.radians(np.mod(q + 180.0, 360.0) - 180.0)
    V, A = data.V, data.A
    return min(fastest_member(np.asarray(qa), qb, plan.start_free_q1, False, data.r_start[2],
                               data.r_goal[2], V, A).T for qa in plan.q_start_solutions)


def _fastest_goal(q: np.ndarray, truth: Truth) -> tuple[bool, bool]:
    """Whether ``q`` (deg) is a goal configuration, and whether the motion to it can take the
    minimum time (every such configuration, also any q1 of a free-q1 goal). The time is that of
    the exact configuration ``q`` stands for (an angle rounded to a tenth of a degree would
    change it by more than :data:`T_TOL_S`)."""
    exact = _goal_solution(q, truth)
    if exact is None:
        return False, False
    return True, close(_time_to(exact, truth), truth.key.T, T_TOL_S)


def _check_q_goal(name: str, value: Any, truth: Truth) -> Verdict:
    q = as_numbers(value, 3)
    reached, fastest = _fastest_goal(q, truth)
    if fastest:
        return right(name, f"(a goal configuration reached in the minimum time, to within "
                            f"{_HALF_DEGREE})")
    if reached:
        return wrong(name, "that configuration reaches the goal, but a motion to another "
                            "inverse-kinematics solution of the goal is faster.")
    if np.all(np.abs(q) <= FULL_TURN_RAD) and _fastest_goal(np.degrees(q), truth)[1]:
        return wrong(name, "angles in degrees, please (your values look like radians).")
    goal = truth.data.r_goal
    x, y, phi = truth.data.arm.fk(np.radians(np.mod(q + 180.0, 360.0) - 180.0))
    if angle_gap(np.degrees(phi), np.degrees(goal[2])) > ANGLE_TOL_DEG:
        return wrong(name, "q1 + q2 + q3 must be the goal orientation φ_B (modulo a full turn).")
    if math.hypot(x - goal[0], y - goal[1]) > truth.length_tol:
        return wrong(name, "with that configuration the tip is not at p_B: check it with the "
                            "direct kinematics.")
    return wrong(name, f"close, but not an inverse-kinematics solution of the goal to within "
                        f"{_HALF_DEGREE}.")


#: The check of each answer: ``CHECKS[name](name, value, truth)``; ``H_max``'s also takes the
#: text its number was written with (``text=``), for its digits.
CHECKS: dict[str, Callable[..., Verdict]] = {
    "r1": _check_radius, "R1": _check_radius, "secondary": _check_secondary,
    "singular": _check_singular, "H_max": _check_H_max, "q_max": _check_q_max,
    "T": _check_T, "q_goal": _check_q_goal,
}
