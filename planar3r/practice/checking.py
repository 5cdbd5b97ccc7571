"""Checking a student's answers: what each one means, to the tolerances of :mod:`.key`, with a
hint that never gives the correct value away."""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from ..exam import ExamData
from .key import ANGLE_TOL_DEG, ANSWERS, AREA_TOL_M2, LENGTH_TOL_M, NAMES, T_TOL_S, _Truth, _truth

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


def _number(value: Any) -> float:
    """``value`` as a finite float, if it is one real number (not a string, bool or list)."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value.item()
    if isinstance(value, (bool, np.bool_, str, bytes, list, tuple, dict, set, frozenset,
                          np.ndarray)) or value is None or value is Ellipsis:
        raise _WrongKindError(_describe(value))
    try:
        x = float(value)
    except OverflowError:
        raise _WrongKindError("a number too large for a float") from None
    except Exception:  # any object at all: say what it is, never a traceback
        raise _WrongKindError(_describe(value)) from None
    if math.isnan(x):
        raise _WrongKindError("NaN")
    if math.isinf(x):
        raise _WrongKindError("an infinite number")
    return x


def _is_sequence(value: Any) -> bool:
    return isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim > 0)


def _numbers(value: Any, n: int) -> np.ndarray:
    """``value`` as ``n`` finite floats, if it is a list, tuple or array of ``n`` numbers."""
    if not _is_sequence(value):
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


def _pairs(value: Any, allow_bare: bool) -> list[np.ndarray]:
    """``value`` as a list of pairs of numbers; a bare pair is one pair when ``allow_bare``."""
    if not _is_sequence(value):
        raise _WrongKindError(_describe(value))
    items = list(value)
    if allow_bare and len(items) == 2 and not any(_is_sequence(v) for v in items):
        items = [items]
    pairs = []
    for k, item in enumerate(items):
        try:
            pairs.append(_numbers(item, 2))
        except _WrongKindError as error:
            raise _WrongKindError(f"{_describe(value)}; its {_ordinal(k)} item is not a pair "
                                  f"of numbers ({error})") from None
    return pairs


def _angle_gap(a, b) -> np.ndarray:
    """``|a - b|`` modulo 360 deg, in [0, 180] deg, elementwise."""
    d = np.mod(np.asarray(a, dtype=float) - np.asarray(b, dtype=float) + 180.0, 360.0) - 180.0
    return np.abs(d)


def _same_angles(a, b) -> bool:
    """Whether the angles ``a`` and ``b`` (deg) agree modulo 360 to :data:`ANGLE_TOL_DEG`."""
    return bool(np.all(_angle_gap(a, b) <= ANGLE_TOL_DEG + 1e-9))


def _close(a: float, b: float, tol: float) -> bool:
    return abs(a - b) <= tol * (1 + 1e-9)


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


_MM = f"(to within {LENGTH_TOL_M * 1000:g} mm)"
_HALF_DEGREE = "half a degree" if ANGLE_TOL_DEG == 0.5 else f"{ANGLE_TOL_DEG:g} deg"


def _length_slip(x: float, correct: float) -> str | None:
    """The unit a length ``x`` seems to be written in, if not m (``'cm'`` or ``'mm'``)."""
    for factor, unit in ((100.0, "cm"), (1000.0, "mm")):
        if correct != 0 and _close(x / factor, correct, LENGTH_TOL_M):
            return unit
    return None


def _check_radius(name: str, value: Any, truth: _Truth) -> Verdict:
    x = _number(value)
    correct = getattr(truth.key, name)
    if _close(x, correct, LENGTH_TOL_M):
        return _right(name, _MM)
    if x < 0:
        return _wrong(name, "a radius is never negative.")
    unit = _length_slip(x, correct)
    if unit:
        return _wrong(name, f"lengths in metres, please (your value looks like {unit}).")
    if name == "R1":
        return _wrong(name, "the stretched arm reaches farthest — add up the link lengths.")
    return _wrong(name, "how close to the base can the tip come? If one link is longer than the "
                        "other two together, a hole is left around the base (the longest link "
                        "minus the other two); otherwise the arm can fold its tip onto the base.")


def _merged(pieces: list[np.ndarray]) -> list[tuple[float, float]]:
    """Intervals sorted, and merged where they overlap or touch."""
    out: list[list[float]] = []
    for lo, hi in sorted((float(p[0]), float(p[1])) for p in pieces):
        if out and lo <= out[-1][1]:
            out[-1][1] = max(out[-1][1], hi)
        else:
            out.append([lo, hi])
    return [(lo, hi) for lo, hi in out]


_SECONDARY_RULE = ("at distance ρ the wrist circle (radius l3 around the tip) spans "
                   "[|ρ − l3|, ρ + l3], and every orientation is reached where that stays inside "
                   "the sub-arm's annulus [|l1 − l2|, l1 + l2].")


def _check_secondary(name: str, value: Any, truth: _Truth) -> Verdict:
    pieces = _pairs(value, allow_bare=True)
    for k, (lo, hi) in enumerate(pieces):
        if lo > hi:
            return _wrong(name, f"write each interval as (lo, hi) with lo ≤ hi (your "
                                f"{_ordinal(k)} is not).")
        if lo < 0:
            return _wrong(name, "ρ is a distance from the base, never negative.")
    mine = _merged(pieces)
    correct = list(truth.key.secondary)
    if len(mine) == len(correct) and all(
            _close(a, c, LENGTH_TOL_M) and _close(b, d, LENGTH_TOL_M)
            for (a, b), (c, d) in zip(mine, correct, strict=True)):
        return _right(name, f"{_MM[:-1]}, every piece)")
    unit = None
    if len(mine) == len(correct) and correct:
        unit = _length_slip(mine[-1][1], correct[-1][1])
    if unit:
        return _wrong(name, f"lengths in metres, please (your values look like {unit}).")

    def at_base(p: tuple[float, float]) -> bool:
        return p[0] <= LENGTH_TOL_M

    def thin(p: tuple[float, float]) -> bool:
        return p[1] - p[0] <= LENGTH_TOL_M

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
    k = next(k for k, (p, c) in enumerate(zip(mine, correct, strict=True))
             if not (_close(p[0], c[0], LENGTH_TOL_M) and _close(p[1], c[1], LENGTH_TOL_M)))
    inner, outer = (not _close(mine[k][i], correct[k][i], LENGTH_TOL_M) for i in (0, 1))
    which = "both ends" if inner and outer else "the inner end" if inner else "the outer end"
    return _wrong(name, f"the right pieces, but {which} of your {_ordinal(k)} piece "
                        f"{'are' if inner and outer else 'is'} off: {_SECONDARY_RULE}")


def _check_singular(name: str, value: Any, truth: _Truth) -> Verdict:
    pairs = _pairs(value, allow_bare=False)
    correct = [np.array(p) for p in truth.key.singular]

    def verdict_for(candidates: list[np.ndarray]) -> tuple[list[int], int]:
        extra = [k for k, p in enumerate(candidates)
                 if not any(_same_angles(p, c) for c in correct)]
        missing = sum(not any(_same_angles(p, c) for p in candidates) for c in correct)
        return extra, missing

    extra, missing = verdict_for(pairs)
    if not extra and not missing:
        return _right(name, f"(every singular (q2, q3), and nothing else, to within "
                            f"{_HALF_DEGREE})")
    if pairs and verdict_for([np.degrees(p) for p in pairs]) == ([], 0):
        return _wrong(name, "angles in degrees, please (your pairs look like radians).")
    rule = ("H vanishes only where s3, s23 and s2 all vanish (any q1): list every pair "
            "(q2, q3) where they do, each once modulo a full turn.")
    if extra:
        which = _ordinal(extra[0])
        return _wrong(name, f"your {which} pair is not singular (H does not vanish there); {rule}")
    lead = "a singular pair is missing" if missing == 1 else "some singular pairs are missing"
    return _wrong(name, f"{lead}: {rule}")


def _check_H_max(name: str, value: Any, truth: _Truth) -> Verdict:
    x = _number(value)
    correct = truth.key.H_max
    if _close(x, correct, AREA_TOL_M2):
        return _right(name, f"(to within {AREA_TOL_M2:g} m²)")
    if x < 0:
        return _wrong(name, "H = √det(J Jᵀ) is never negative.")
    if _close(math.sqrt(x), correct, AREA_TOL_M2):
        return _wrong(name, "that looks like det(J Jᵀ) = H²: take its square root.")
    # No "too large" or "too small": a direction would let the answer be found by bisection.
    return _wrong(name, "H* is the largest value of H(q2, q3) = √det(J Jᵀ): check your formula "
                        "for H, search it on a fine grid of (q2, q3), then refine around the "
                        "grid's best point.")


def _check_q_max(name: str, value: Any, truth: _Truth) -> Verdict:
    try:
        q = _numbers(value, 2)
    except _WrongKindError:
        if _is_sequence(value) and len(value) == 3:
            raise _WrongKindError(f"{_describe(value)} (H does not depend on q1: give (q2, q3) "
                             f"only)") from None
        raise
    if any(_same_angles(q, m) for m in truth.maximisers):
        return _right(name, f"(a maximiser of H, to within {_HALF_DEGREE})")
    if any(_same_angles(np.degrees(q), m) for m in truth.maximisers):
        return _wrong(name, "angles in degrees, please (your values look like radians).")
    arm = truth.data.arm
    h = float(arm.manipulability(*np.radians(q)))
    if _close(h, truth.key.H_max, AREA_TOL_M2):
        return _wrong(name, f"H there is nearly its maximum, but the maximiser is more than "
                            f"{_HALF_DEGREE} away: H is flat near its top, refine (the "
                            f"gradient of H² vanishes at the maximiser).")
    return _wrong(name, "H is lower there than its maximum: look where the map of H(q2, q3) "
                        "peaks (there are two maximisers, (q2*, q3*) and (−q2*, −q3*)).")


def _check_T(name: str, value: Any, truth: _Truth) -> Verdict:
    x = _number(value)
    correct = truth.key.T
    if _close(x, correct, T_TOL_S):
        return _right(name, f"(to within {T_TOL_S * 1000:g} ms)")
    if x < 0:
        return _wrong(name, "a time is never negative.")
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


def _fastest_goal(q: np.ndarray, truth: _Truth) -> tuple[bool, bool]:
    """Whether ``q`` (deg) is a goal IK solution, and whether its motion takes the minimum time."""
    reached = fastest = False
    for motion in truth.plan.candidates:
        if _same_angles(q, np.degrees(motion.q_goal)):
            reached = True
            fastest |= _close(motion.T, truth.key.T, T_TOL_S)
    return reached, fastest


def _check_q_goal(name: str, value: Any, truth: _Truth) -> Verdict:
    q = _numbers(value, 3)
    reached, fastest = _fastest_goal(q, truth)
    if fastest:
        return _right(name, f"(a goal configuration reached in the minimum time, to within "
                            f"{_HALF_DEGREE})")
    if reached:
        return _wrong(name, "that configuration reaches the goal, but a motion to another "
                            "inverse-kinematics solution of the goal is faster.")
    if _fastest_goal(np.degrees(q), truth)[1]:
        return _wrong(name, "angles in degrees, please (your values look like radians).")
    goal = truth.data.r_goal
    x, y, phi = truth.data.arm.fk(np.radians(q))
    if _angle_gap(np.degrees(phi), np.degrees(goal[2])) > ANGLE_TOL_DEG:
        return _wrong(name, "q1 + q2 + q3 must be the goal orientation φ_B (modulo a full turn).")
    if math.hypot(x - goal[0], y - goal[1]) > LENGTH_TOL_M:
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
    truth = _truth(data)
    out = []
    for name, value in answers.items():
        if value is Ellipsis:
            out.append(Verdict(name, "unanswered", "not answered yet"))
            continue
        try:
            out.append(_CHECKS[name](name, value, truth))
        except _WrongKindError as error:
            out.append(Verdict(name, "wrong", f"expected {_expected(name)}; got {error}"))
    return out


def check(data: ExamData, **answers: Any) -> None:
    """Print one line per answer: ``✓ NAME ...``, ``✗ NAME ...`` (a hint), ``… NAME ...``.

    The check cell of a practice notebook: ``check(my_exam, T=T, q_goal=q_goal)``. See
    :func:`verdicts` for the parameters.

    Examples
    --------
    >>> from planar3r.exam import EXAM
    >>> check(EXAM, R1=2, q_goal=...)
    ✗ R1 is not right: the stretched arm reaches farthest — add up the link lengths.
    … q_goal not answered yet
    """
    for verdict in verdicts(data, **answers):
        print(verdict.line)
