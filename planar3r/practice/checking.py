"""Checking a student's answers: what each one means, to the tolerances of :mod:`.key`, with a
hint that never gives the correct value away."""

from __future__ import annotations

import math
import numbers
import sys
import warnings
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from ..core.formats import area, number
from ..core.tolerances import (
    CHECK_EDGE_DEG,
    CHECK_EDGE_RTOL,
    NEGATIVE_LENGTH_RTOL,
    RADIANS_SLACK_RAD,
)
from ..core.workspace import merge_intervals
from ..exam import GRID_STEP, ExamData, answers
from .key import ANGLE_TOL_DEG, ANSWERS, H_MAX_DIGITS, NAMES, T_TOL_S, _Truth, _truth

_WORDS = ("none", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
             "ninth", "tenth")


def _count(n: int) -> str:
    """``n`` in words (``'three'``): a hint holds no digit that could be a correct value."""
    return _WORDS[n] if n < len(_WORDS) else "more than ten"


def _ordinal(k: int) -> str:
    """The ``k``-th (from 0) in words: ``'first'``, ``'second'``, ..."""
    return _ORDINALS[k] if k < len(_ORDINALS) else "eleventh or later"


class _WrongKindError(Exception):
    """An answer that is not of the expected kind; the message says what it was instead."""


def _describe(value: Any) -> str:
    """What ``value`` is, in words, without its digits (it may be a correct value)."""
    if value is None:
        return "None"
    if isinstance(value, (bool, np.bool_)):
        return "a truth value (True or False)"
    if isinstance(value, (str, bytes)):
        return "a string"
    if isinstance(value, dict):
        return "a dict"
    if isinstance(value, (set, frozenset)):
        return "a set (it has no order)"
    if isinstance(value, complex):
        return "a complex number"
    if isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim > 0):
        kind = "a list" if isinstance(value, list) else \
            "a tuple" if isinstance(value, tuple) else "an array"
        n = len(value)
        return f"{kind} of {_count(n)} item{'' if n == 1 else 's'}"
    if isinstance(value, (numbers.Number, np.number)):
        return "a number"
    return f"an object of type {type(value).__name__}"


def _is_complex(value: Any) -> bool:
    return isinstance(value, (complex, np.complexfloating)) or (
        isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real))


def _number(value: Any) -> float:
    """``value`` as a finite float, if it is one real number (not a string, bool, complex or
    list)."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value.item()
    if isinstance(value, (bool, np.bool_, str, bytes, list, tuple, dict, set, frozenset,
                          np.ndarray)) or value is None or value is Ellipsis:
        raise _WrongKindError(_describe(value))
    if _is_complex(value):
        raise _WrongKindError("a complex number")
    try:
        x = float(value)
    except OverflowError:
        raise _WrongKindError("a number too large for a float") from None
    except Exception:  # any object at all: say what it is, never a traceback
        raise _WrongKindError(_describe(value)) from None
    if math.isnan(x):
        raise _WrongKindError("NaN")
    if math.isinf(x):
        raise _WrongKindError("an infinite number" if not isinstance(value, numbers.Integral)
                              else "a number too large for a float")
    return x


def _is_sequence(value: Any) -> bool:
    return isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim > 0)


#: Lists longer than this are read as one numpy array (fast) when they hold only real numbers;
#: shorter ones item by item, so that a wrong item is named.
_FAST_LEN = 256


_REAL_TYPES = frozenset({int, float, np.float64, np.float32, np.int64, np.int32})


def _fast_array(value: Any, shape_tail: tuple[int, ...]) -> np.ndarray | None:
    """``value`` as a float array of shape ``(n, k)`` (``shape_tail == (k,)``) when it is a long
    list of k-item lists or tuples of plain real numbers, or an array of real numbers, all
    finite; None when it must be read item by item (which names a wrong item)."""
    (k,) = shape_tail
    if isinstance(value, np.ndarray):
        if value.dtype.kind not in "iuf" or value.ndim != 2 or value.shape[1] != k:
            return None
        array = value.astype(float)
    elif isinstance(value, (list, tuple)) and len(value) > _FAST_LEN:
        if not all(type(p) in (list, tuple) and len(p) == k for p in value):
            return None
        if not {type(x) for p in value for x in p} <= _REAL_TYPES:
            return None
        try:
            array = np.array(value, dtype=float)
        except (OverflowError, ValueError):
            return None
    else:
        return None
    if not np.all(np.isfinite(array)):
        return None
    return array


def _numbers(value: Any, n: int) -> np.ndarray:
    """``value`` as ``n`` finite floats, if it is a list, tuple or array of ``n`` numbers."""
    if not _is_sequence(value):
        raise _WrongKindError(_describe(value))
    if isinstance(value, np.ndarray) and value.ndim != 1:
        raise _WrongKindError(_describe(value))
    items = list(value)
    if len(items) != n:
        raise _WrongKindError(_describe(value))
    out = []
    for item in items:
        try:
            out.append(_number(item))
        except _WrongKindError as error:
            raise _WrongKindError(f"{_describe(value)}, one of them {error}") from None
    return np.array(out)


def _pairs(value: Any, allow_bare: bool, allow_numbers: bool = False) -> np.ndarray:
    """``value`` as an ``(n, 2)`` array of pairs of numbers; a bare pair is one pair when
    ``allow_bare``; with ``allow_numbers`` a number ``x`` (alone or as an item) is the pair
    ``(x, x)`` (a point or a circle piece), and so is a one-item list ``[x]``."""
    if allow_numbers and not _is_sequence(value):
        x = _number(value)
        return np.array([[x, x]])
    if not _is_sequence(value):
        raise _WrongKindError(_describe(value))
    fast = _fast_array(value, (2,))
    if fast is not None:
        return fast.reshape(-1, 2)
    items = list(value)
    if allow_bare and len(items) == 2 and not any(_is_sequence(v) for v in items):
        items = [items]
    elif allow_numbers and len(items) == 1 and not _is_sequence(items[0]):
        items = [items]
    pairs = []
    for k, item in enumerate(items):
        try:
            if allow_numbers and not _is_sequence(item):
                x = _number(item)
                pairs.append((x, x))
            elif allow_numbers and _is_sequence(item) and len(item) == 1:
                x = _number(list(item)[0])
                pairs.append((x, x))
            else:
                pairs.append(tuple(_numbers(item, 2)))
        except _WrongKindError as error:
            raise _WrongKindError(f"{_describe(value)}; its {_ordinal(k)} item is not a pair "
                                  f"of numbers ({error})") from None
    return np.array(pairs, dtype=float).reshape(-1, 2)


#: Angles within a full turn (rad) may be an answer given in radians instead of degrees.
_FULL_TURN_RAD = 2 * math.pi + RADIANS_SLACK_RAD


def _angle_gap(a, b) -> np.ndarray:
    """``|a - b|`` modulo 360 deg, in [0, 180] deg, elementwise."""
    d = np.mod(np.asarray(a, dtype=float) - np.asarray(b, dtype=float) + 180.0, 360.0) - 180.0
    return np.abs(d)


def _same_angles(a, b, tol: float = ANGLE_TOL_DEG) -> bool:
    """Whether the angles ``a`` and ``b`` (deg) agree modulo 360 to ``tol``."""
    return bool(np.all(_angle_gap(a, b) <= tol + CHECK_EDGE_DEG))


def _close(a: float, b: float, tol: float) -> bool:
    return abs(a - b) <= tol * (1 + CHECK_EDGE_RTOL)


def _length_text(tol: float) -> str:
    """A length tolerance for a sentence: ``'1 mm'``, ``'0.571 µm'``, ``'2.5 m'``."""
    for factor, unit in ((1.0, "m"), (1e-3, "mm"), (1e-6, "µm")):
        if tol >= factor or unit == "µm":
            return f"{number(tol / factor)} {unit}"
    raise AssertionError  # pragma: no cover


def _area_text(tol: float) -> str:
    """An area tolerance for a sentence: ``'0.01 m²'``."""
    return area(tol)


# --- the verdicts -----------------------------------------------------------------------------


class Verdict(NamedTuple):
    """The check of one answer.

    Attributes
    ----------
    name : str
        The answer's name, e.g. ``'R1'``.
    status : str
        ``'right'``, ``'wrong'`` or ``'unanswered'``.
    message : str
        What follows the name on the printed line: why it is right, or a hint.
    """

    name: str
    status: str
    message: str

    @property
    def line(self) -> str:
        """The printed line: ``✓ NAME ...``, ``✗ NAME ...`` or ``… NAME not answered yet``."""
        mark = {"right": "✓", "wrong": "✗", "unanswered": "…"}[self.status]
        return f"{mark} {self.name} {self.message}"


def _right(name: str, why: str) -> Verdict:
    return Verdict(name, "right", f"is right {why}")


def _wrong(name: str, hint: str) -> Verdict:
    return Verdict(name, "wrong", f"is not right: {hint}")


_HALF_DEGREE = "half a degree" if ANGLE_TOL_DEG == 0.5 else f"{number(ANGLE_TOL_DEG)} deg"


def _mm(truth: _Truth) -> str:
    return f"(to within {_length_text(truth.length_tol)})"


def _negative(x: float, truth: _Truth) -> bool:
    """Below zero by more than round-off (a tiny ``-1e-17`` from ``l3 - (l1 - l2)`` is 0)."""
    return x < -NEGATIVE_LENGTH_RTOL * sum(truth.data.lengths_m)


def _length_slip(x: float, correct: float, tol: float) -> str | None:
    """The unit a length ``x`` seems to be written in, if not m (``'cm'`` or ``'mm'``)."""
    for factor, unit in ((100.0, "cm"), (1000.0, "mm")):
        if correct != 0 and _close(x / factor, correct, tol):
            return unit
    return None


def _check_radius(name: str, value: Any, truth: _Truth) -> Verdict:
    x = _number(value)
    correct = getattr(truth.key, name)
    tol = truth.length_tol
    if _negative(x, truth):
        return _wrong(name, "a radius is never negative.")
    if _close(x, correct, tol):
        return _right(name, _mm(truth))
    unit = _length_slip(x, correct, tol)
    if unit:
        return _wrong(name, f"lengths in metres, please (your value looks like {unit}).")
    if name == "R1":
        return _wrong(name, "the stretched arm reaches farthest — add up the link lengths.")
    return _wrong(name, "how close to the base can the tip come? If one link is longer than the "
                        "other two together, a hole is left around the base (the longest link "
                        "minus the other two); otherwise the arm can fold its tip onto the base.")


_SECONDARY_RULE = ("at distance ρ the wrist circle (radius l3 around the tip) spans "
                   "[|ρ − l3|, ρ + l3], and every orientation is reached where that stays inside "
                   "the sub-arm's annulus [|l1 − l2|, l1 + l2].")


def _check_secondary(name: str, value: Any, truth: _Truth) -> Verdict:
    pieces = _pairs(value, allow_bare=True, allow_numbers=True)
    tol = truth.length_tol
    if len(pieces):
        backwards = np.flatnonzero(pieces[:, 0] > pieces[:, 1] + tol)
        if len(backwards):
            return _wrong(name, f"write each interval as (lo, hi) with lo ≤ hi (your "
                                f"{_ordinal(int(backwards[0]))} is not).")
        if _negative(float(pieces.min()), truth):
            return _wrong(name, "ρ is a distance from the base, never negative.")
        pieces = np.sort(pieces, axis=1)  # lo a round-off above hi: the same point or circle
    mine = merge_intervals(pieces, tol)  # as a workspace's annuli are
    correct = merge_intervals(np.array(truth.key.secondary, dtype=float).reshape(-1, 2), tol)

    def same(p: tuple[float, float], c: tuple[float, float]) -> bool:
        return _close(p[0], c[0], tol) and _close(p[1], c[1], tol)

    if len(mine) == len(correct) and all(same(p, c) for p, c in zip(mine, correct,
                                                                     strict=True)):
        return _right(name, f"{_mm(truth)[:-1]}, every piece)")
    if len(mine) == len(correct) and correct and _length_slip(mine[-1][1], correct[-1][1], tol):
        unit = _length_slip(mine[-1][1], correct[-1][1], tol)
        return _wrong(name, f"lengths in metres, please (your values look like {unit}).")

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
        return _wrong(name, f"{lead}; {_SECONDARY_RULE}")
    if len(mine_away) != len(true_away):
        if len(mine_away) > len(true_away):
            lead = "you have more pieces away from the base than there are"
        elif any(thin(p) for p in true_away):
            lead = ("a piece of zero width away from the base is missing: lengths that balance "
                    "exactly leave a single circle where every orientation is reached")
        else:
            lead = "a piece away from the base (an annulus) is missing"
        return _wrong(name, f"{lead}; {_SECONDARY_RULE}")
    off = [k for k, (p, c) in enumerate(zip(mine, correct, strict=True)) if not same(p, c)]
    if not off:  # pragma: no cover -- the counts agree and every piece matched: right above
        return _wrong(name, _SECONDARY_RULE)
    k = off[0]
    inner, outer = (not _close(mine[k][i], correct[k][i], tol) for i in (0, 1))
    which = "both ends" if inner and outer else "the inner end" if inner else "the outer end"
    return _wrong(name, f"the right pieces, but {which} of your {_ordinal(k)} piece "
                        f"{'are' if inner and outer else 'is'} off: {_SECONDARY_RULE}")


def _check_singular(name: str, value: Any, truth: _Truth) -> Verdict:
    pairs = _pairs(value, allow_bare=False)
    correct = np.array(truth.key.singular, dtype=float).reshape(-1, 2)

    def verdict_for(candidates: np.ndarray) -> tuple[list[int], int]:
        # match[i, j]: candidate i is the singular pair j (both angles, modulo a full turn)
        gap = _angle_gap(candidates[:, None, :], correct[None, :, :])
        match = np.all(gap <= ANGLE_TOL_DEG + CHECK_EDGE_DEG, axis=2)
        extra = np.flatnonzero(~match.any(axis=1))
        missing = int(np.sum(~match.any(axis=0)))
        return [int(extra[0])] if len(extra) else [], missing

    extra, missing = verdict_for(pairs)
    if not extra and not missing:
        return _right(name, f"(every singular (q2, q3), and nothing else, to within "
                            f"{_HALF_DEGREE})")
    if len(pairs) and verdict_for(np.degrees(pairs)) == ([], 0):
        return _wrong(name, "angles in degrees, please (your pairs look like radians).")
    rule = (f"{answers.VANISHING_RULE}: list every pair (q2, q3) where all three vanish, each "
            f"once modulo a full turn.")
    if extra:
        which = _ordinal(extra[0])
        return _wrong(name, f"your {which} pair is not singular (H does not vanish there); {rule}")
    lead = "a singular pair is missing" if missing == 1 else "some singular pairs are missing"
    return _wrong(name, f"{lead}: {rule}")


_DIGITS = _count(H_MAX_DIGITS)


def _check_H_max(name: str, value: Any, truth: _Truth) -> Verdict:
    x = _number(value)
    correct = truth.key.H_max
    tol = truth.area_tol
    if x < 0:
        return _wrong(name, "H = √det(J Jᵀ) is never negative.")
    if _close(x, correct, tol):
        return _right(name, f"(to {_DIGITS} significant digits, within {_area_text(tol)})")
    if _close(x, correct, 10 * tol):
        return _wrong(name, f"close, but give H* to {_DIGITS} significant digits (your value "
                            f"has fewer right).")
    if _close(math.sqrt(x), correct, tol):
        return _wrong(name, "that looks like det(J Jᵀ) = H²: take its square root.")
    # No "too large" or "too small": a direction would let the answer be found by bisection.
    return _wrong(name, "H* is the largest value of H(q2, q3) = √det(J Jᵀ): check your formula "
                        "for H, search it on a fine grid of (q2, q3), then refine around the "
                        "grid's best point.")


def _is_maximiser(q: np.ndarray, truth: _Truth) -> bool:
    """Whether ``q`` (deg) is what the exam's method gives: within one step of the exam's grid
    (in each angle) of an exact maximiser, or at least as good as the grid's best point, or
    anywhere H is within the stated precision of H* (:data:`H_MAX_DIGITS`). The grid's best
    point can be more than half a step from the maximiser where H is flat along a direction
    (its error follows the curvature of H along each axis), so closeness alone would not do."""
    step_deg = math.degrees(GRID_STEP)
    if any(_same_angles(q, m, step_deg) for m in truth.maximisers):
        return True
    if _same_angles(q, truth.grid_maximiser, ANGLE_TOL_DEG):
        return True
    h = float(truth.data.arm.manipulability(*np.radians(np.mod(q + 180.0, 360.0) - 180.0)))
    return math.isfinite(h) and h >= truth.key.H_max - truth.area_tol * (1 + CHECK_EDGE_RTOL)


def _check_q_max(name: str, value: Any, truth: _Truth) -> Verdict:
    try:
        q = _numbers(value, 2)
    except _WrongKindError:
        if _is_sequence(value) and len(value) == 3:
            raise _WrongKindError(f"{_describe(value)} (H does not depend on q1: give (q2, q3) "
                                  f"only)") from None
        raise
    if _is_maximiser(q, truth):
        return _right(name, f"(a maximiser of H: H there is H* to {_DIGITS} significant "
                            f"digits)")
    if np.all(np.abs(q) <= _FULL_TURN_RAD) and _is_maximiser(np.degrees(q), truth):
        return _wrong(name, "angles in degrees, please (your values look like radians).")
    return _wrong(name, "H is lower there than its maximum: look where the map of H(q2, q3) "
                        f"peaks (there are two maximisers: {answers.MAXIMISER_SYMMETRY}).")


def _check_T(name: str, value: Any, truth: _Truth) -> Verdict:
    x = _number(value)
    correct = truth.key.T
    if x < 0:
        return _wrong(name, "a time is never negative.")
    if _close(x, correct, T_TOL_S):
        return _right(name, f"(to within {number(T_TOL_S * 1000)} ms)")
    if correct != 0 and _close(x / 1000, correct, T_TOL_S):
        return _wrong(name, "times in seconds, please (your value looks like ms).")
    rule = ("which joint is the slowest? compare Δ with V²/A for each joint (cases a–d), take "
            "each candidate's largest joint time, then the smallest over the candidates.")
    if any(_close(x, m.T, T_TOL_S) for m in truth.plan.candidates):
        return _wrong(name, "that is the time of a slower candidate: the minimum is over every "
                            "pairing of a start and a goal inverse-kinematics solution.")
    best = truth.plan.best
    moving = [t for t in best.joint_times if t > 0]
    if moving and _close(x, min(moving), T_TOL_S):
        return _wrong(name, "a motion ends when its slowest joint arrives: a candidate takes the "
                            "largest of its joints' times.")
    return _wrong(name, rule)  # no "too short" or "too long": that would allow bisection


def _goal_solution(q: np.ndarray, truth: _Truth) -> np.ndarray | None:
    """The exact goal configuration (deg) that ``q`` (deg) is, to :data:`ANGLE_TOL_DEG` in each
    angle: one of the goal's inverse-kinematics solutions or, when the goal's q1 is free, the
    member ``(q1, 180, phi_B - q1 - 180)`` of the family with ``q``'s q1; None if it is none."""
    plan = truth.plan
    for solution in plan.q_goal_solutions:
        exact = np.degrees(np.asarray(solution, dtype=float))
        if _same_angles(q, exact):
            return exact
    if plan.goal_free_q1:
        phi = math.degrees(truth.data.r_goal[2])
        if _same_angles(q[1], 180.0) and _same_angles(q.sum(), phi):
            return np.array([q[0], 180.0, phi - q[0] - 180.0])
    return None


def _time_to(q: np.ndarray, truth: _Truth) -> float:
    """The minimum time (s) of a motion from the start (any of its solutions, over its family
    when its q1 is free) to the goal configuration ``q`` (deg)."""
    from ..core.planning import _fastest_member

    plan, data = truth.plan, truth.data
    qb = np.radians(np.mod(q + 180.0, 360.0) - 180.0)
    V, A = data.V, data.A
    return min(_fastest_member(np.asarray(qa), qb, plan.start_free_q1, False, data.r_start[2],
                               data.r_goal[2], V, A).T for qa in plan.q_start_solutions)


def _fastest_goal(q: np.ndarray, truth: _Truth) -> tuple[bool, bool]:
    """Whether ``q`` (deg) is a goal configuration, and whether the motion to it can take the
    minimum time (every such configuration, also any q1 of a free-q1 goal). The time is that of
    the exact configuration ``q`` stands for (an angle rounded to a tenth of a degree would
    change it by more than :data:`T_TOL_S`)."""
    exact = _goal_solution(q, truth)
    if exact is None:
        return False, False
    return True, _close(_time_to(exact, truth), truth.key.T, T_TOL_S)


def _check_q_goal(name: str, value: Any, truth: _Truth) -> Verdict:
    q = _numbers(value, 3)
    reached, fastest = _fastest_goal(q, truth)
    if fastest:
        return _right(name, f"(a goal configuration reached in the minimum time, to within "
                            f"{_HALF_DEGREE})")
    if reached:
        return _wrong(name, "that configuration reaches the goal, but a motion to another "
                            "inverse-kinematics solution of the goal is faster.")
    if np.all(np.abs(q) <= _FULL_TURN_RAD) and _fastest_goal(np.degrees(q), truth)[1]:
        return _wrong(name, "angles in degrees, please (your values look like radians).")
    goal = truth.data.r_goal
    x, y, phi = truth.data.arm.fk(np.radians(np.mod(q + 180.0, 360.0) - 180.0))
    if _angle_gap(np.degrees(phi), np.degrees(goal[2])) > ANGLE_TOL_DEG:
        return _wrong(name, "q1 + q2 + q3 must be the goal orientation φ_B (modulo a full turn).")
    if math.hypot(x - goal[0], y - goal[1]) > truth.length_tol:
        return _wrong(name, "with that configuration the tip is not at p_B: check it with the "
                            "direct kinematics.")
    return _wrong(name, f"close, but not an inverse-kinematics solution of the goal to within "
                        f"{_HALF_DEGREE}.")


_CHECKS: dict[str, Callable[[str, Any, _Truth], Verdict]] = {
    "r1": _check_radius, "R1": _check_radius, "secondary": _check_secondary,
    "singular": _check_singular, "H_max": _check_H_max, "q_max": _check_q_max,
    "T": _check_T, "q_goal": _check_q_goal,
}


def _expected(name: str) -> str:
    answer = ANSWERS[name]
    return f"{answer.form}, in {answer.unit}"


def verdicts(data: ExamData, **answers: Any) -> list[Verdict]:
    """Check answers to the practice exam for ``data``, one :class:`Verdict` per answer.

    Parameters
    ----------
    data : ExamData
        The exam (a practice notebook's ``my_exam``).
    **answers
        Answers by name (:data:`NAMES`), in the units of :data:`ANSWERS`; ``...`` (Ellipsis)
        for one not answered yet. Any value is accepted: one of the wrong kind gets a wrong
        verdict saying what was expected.

    Returns
    -------
    list of Verdict
        In the order of ``answers``.

    Raises
    ------
    TypeError
        If a name is not one of :data:`NAMES`.

    Examples
    --------
    >>> from planar3r.exam import EXAM
    >>> [v.status for v in verdicts(EXAM, r1=0.25, R1="1.75", T=...)]
    ['right', 'wrong', 'unanswered']
    """
    unknown = [name for name in answers if name not in ANSWERS]
    if unknown:
        raise TypeError(f"unknown answer name {unknown[0]!r}: the names are {', '.join(NAMES)}")
    return _verdicts(_truth(data), answers)


def _verdicts(truth: _Truth, answers: dict[str, Any]) -> list[Verdict]:
    """:func:`verdicts` against a truth already at hand."""
    out = []
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")  # a value of any kind: a verdict, never a warning
        for name, value in answers.items():
            if value is Ellipsis:
                out.append(Verdict(name, "unanswered", "not answered yet"))
                continue
            try:
                out.append(_CHECKS[name](name, value, truth))
            except _WrongKindError as error:
                out.append(Verdict(name, "wrong", f"expected {_expected(name)}; got {error}"))
            except (OverflowError, ValueError, ArithmeticError):
                out.append(Verdict(name, "wrong", f"expected {_expected(name)}; got numbers "
                                                  f"too large to work with"))
    return out


#: The MIME type of the output in which a check cell records the answers it checked, as data
#: (JSON), for :func:`planar3r.practice.grade` to read without running the notebook.
ANSWERS_MIME = "application/vnd.planar3r.answers+json"

#: At most this many numbers of one answer are recorded (a longer list is not).
_RECORD_LIMIT = 200_000


def _as_data(value: Any, budget: list[int]) -> Any:
    """``value`` as JSON data (numbers, lists), or raise ValueError when it is not numbers."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return [_as_data(v, budget) for v in value]
    if isinstance(value, (bool, np.bool_)) or _is_complex(value):
        raise ValueError("not a real number")
    budget[0] -= 1
    if budget[0] < 0:
        raise ValueError("too long")
    if isinstance(value, (int, np.integer)) and abs(int(value)) < 2**63:
        return int(value)
    x = float(value)
    if not math.isfinite(x):
        raise ValueError("not finite")
    return x


def _record(answers: dict[str, Any]) -> None:
    """In a Jupyter kernel, an output of :data:`ANSWERS_MIME` with the answers that are numbers
    (an empty text for people: it shows nothing)."""
    try:
        from IPython import get_ipython
        from IPython.display import display
    except ImportError:  # pragma: no cover -- IPython comes with Jupyter
        return
    shell = get_ipython()
    if shell is None or not hasattr(shell, "kernel"):
        return
    recorded = {}
    for name, value in answers.items():
        if value is Ellipsis:
            continue
        try:
            recorded[name] = _as_data(value, [_RECORD_LIMIT])
        except (ValueError, TypeError, OverflowError, RecursionError):
            continue
    if recorded:
        sys.stdout.flush()  # the printed lines first, whole, then the data
        display({ANSWERS_MIME: {"answers": recorded}, "text/plain": ""}, raw=True)


def check(data: ExamData, **answers: Any) -> None:
    """Print one line per answer: ``✓ NAME ...``, ``✗ NAME ...`` (a hint), ``… NAME ...``.

    The check cell of a practice notebook: ``check(my_exam, T=T, q_goal=q_goal)``. See
    :func:`verdicts` for the parameters. In a Jupyter kernel it also records the answers that
    are numbers in an output of :data:`ANSWERS_MIME` (data, shown as nothing), from which a
    handed-in notebook is graded without running it.

    Examples
    --------
    >>> from planar3r.exam import EXAM
    >>> check(EXAM, R1=2, q_goal=...)
    ✗ R1 is not right: the stretched arm reaches farthest — add up the link lengths.
    … q_goal not answered yet
    """
    print("\n".join(verdict.line for verdict in verdicts(data, **answers)))
    _record(answers)
