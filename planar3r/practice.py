"""Practice mode: an exam of their own for every student, with answers checked for correctness.

A practice notebook holds the statement of one variant (:func:`planar3r.variant.draw_variant`),
the questions that have a numerical answer, and after each question an *answer cell* (lines
``NAME = ...``) and a *check cell* (``check(my_exam, NAME=NAME, ...)``). :func:`check` prints one
line per answer:

- ``✓ NAME ...`` when the answer is right, to the tolerances below;
- ``✗ NAME ...`` with a hint when it is wrong (or of the wrong kind: what was expected);
- ``… NAME not answered yet`` while it is still the Ellipsis ``...``.

Answers are checked for what they mean, not compared as strings: intervals and radii to
:data:`LENGTH_TOL_M`, angles modulo 360 deg to :data:`ANGLE_TOL_DEG` (so 180 and -180 are the
same), sets in any order, ``H_max`` to :data:`AREA_TOL_M2`, ``T`` to :data:`TIME_TOL_S`, and
``q_goal`` right when it is an inverse-kinematics solution of the goal whose candidate motion
takes the minimum time. A hint never contains the correct value (nor echoes the student's
numbers, which may be the correct ones in another unit).

The answer key (:func:`answer_key`) comes from the package's own functions: the workspaces,
singular configurations and maximum manipulability of :class:`~planar3r.arm.Planar3R`, and the
best candidate of :func:`~planar3r.planning.plan_rest_to_rest`. A class gets one notebook per
student id (:func:`write_roster`), each from a seed derived from the id by SHA-256
(:func:`student_seed`): the same id gives the same exam on any machine.

Examples
--------
>>> from planar3r.exam import EXAM
>>> key = answer_key(EXAM)
>>> key.R1, key.secondary, key.T
(1.75, ((0.75, 1.25),), 1.5)
>>> check(EXAM, R1=1.75, T=..., q_goal=(413.1, 270, 36.9), singular=[(0, 0), (180, 0)])
✓ R1 is right (to within 1 mm)
… T not answered yet
✓ q_goal is right (a goal configuration reached in the minimum time, to within half a degree)
✗ singular is not right: some singular pairs are missing: H vanishes only where s3, s23 and \
s2 all vanish (any q1): list every pair (q2, q3) where they do, each once modulo a full turn.
"""

from __future__ import annotations

import csv
import functools
import hashlib
import json
import math
import numbers
import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from .angles import wrap
from .exam import GRID_STEP, DataError, ExamData
from .planning import RestToRestPlan
from .variant import draw_variant, statement_markdown

#: Radii and interval ends are right to within this, in m.
LENGTH_TOL_M = 1e-3

#: ``H_max`` is right to within this, in m^2.
AREA_TOL_M2 = 1e-3

#: Angles are right to within this, modulo 360 deg, in deg.
ANGLE_TOL_DEG = 0.5

#: ``T`` is right to within this, in s.
TIME_TOL_S = 1e-3

#: The tag of the cells that hold the answers (``NAME = ...``), and of those that check them.
ANSWER_TAG = "answer"
CHECK_TAG = "check"

#: The name of the exam's data in a practice notebook (given to :func:`check`).
EXAM_VARIABLE = "my_exam"


class Answer(NamedTuple):
    """What one answer is, for the notebook and for the checker.

    ``form`` is what a value of the wrong kind hears was expected, so it holds no number (it
    could be a correct value); ``note`` completes it in the notebook; ``comment`` follows
    ``NAME = ...`` in the answer cell.
    """

    what: str
    unit: str
    form: str
    comment: str
    note: str = ""


#: Every answer of a practice exam, in the order of the exam. The notebook's table, its answer
#: cells' comments and the checker's "expected ..." all come from here.
ANSWERS: dict[str, Answer] = {
    "r1": Answer("inner radius of the primary workspace", "m", "a number",
                 "inner radius of the primary workspace"),
    "R1": Answer("outer radius of the primary workspace", "m", "a number",
                 "outer radius of the primary workspace"),
    "secondary": Answer("the secondary workspace, as the distances ρ from the base it holds", "m",
                        "a list of (lo, hi) intervals of ρ", "a list of (lo, hi) intervals of ρ; "
                        "a disk is (0, hi), empty is []", "a disk is (0, hi), empty is []"),
    "singular": Answer("every singular configuration", "deg", "a list of (q2, q3) pairs",
                       "a list of (q2, q3) pairs"),
    "H_max": Answer("the maximum H* of the manipulability index H", "m²", "a number",
                    "the maximum of H"),
    "q_max": Answer("a configuration where H = H* (either of the two)", "deg", "a pair (q2, q3)",
                    "a pair (q2, q3) where H = H_max"),
    "T": Answer("the minimum time of the rest-to-rest motion", "s", "a number",
                "the minimum time"),
    "q_goal": Answer("the goal configuration that the minimum-time motion reaches", "deg",
                     "a triple (q1, q2, q3)", "a triple (q1, q2, q3): the goal configuration"),
}

#: The answer names, in the order of the exam.
NAMES = tuple(ANSWERS)


class Question(NamedTuple):
    """One question of a practice notebook: its heading, its text, and the answers it asks."""

    title: str
    text: str
    names: tuple[str, ...]


#: The questions of a practice notebook, with their place in the exam's statement.
QUESTIONS = (
    Question("primary workspace",
             "Exercise 1, question 1: the radii of the primary workspace, the annulus (or disk) "
             "of the points the end-effector reaches with at least one orientation.",
             ("r1", "R1")),
    Question("secondary workspace",
             "Exercise 1, question 2: the secondary workspace, the points reached with every "
             "orientation φ. It is a union of annuli around the base: give the intervals of the "
             "distance ρ = √(x² + y²) it holds, outwards.",
             ("secondary",)),
    Question("singular configurations",
             "Exercise 1, question 3: every configuration where the 2×3 Jacobian J(q) loses rank. "
             "They do not depend on q1: give the pairs (q2, q3), each once (angles modulo a full "
             "turn, in any order).",
             ("singular",)),
    Question("maximum manipulability",
             "The bonus exercise: the maximum H* of H = √det(J Jᵀ) over all configurations, and "
             "a configuration (q2, q3) where it is reached (either of the two).",
             ("H_max", "q_max")),
    Question("minimum time",
             "Exercise 2, question 1: the minimum time T of the rest-to-rest motion from r_A to "
             "r_B (joints not coordinated, each turning the shorter way round), and the goal "
             "configuration (q1, q2, q3) that the fastest motion ends in.",
             ("T", "q_goal")),
)


# --- the answer key ---------------------------------------------------------------------------


@dataclass(frozen=True)
class PracticeKey:
    """The answers of one practice exam, in the units of the notebook.

    Attributes
    ----------
    r1, R1 : float
        Radii of the primary workspace in m.
    secondary : tuple of (float, float)
        The secondary workspace as intervals ``(lo, hi)`` of ``rho`` in m, outwards.
    singular : tuple of (float, float)
        The singular ``(q2, q3)`` in deg.
    H_max : float
        The maximum manipulability in m^2.
    q_max : (float, float)
        One maximiser ``(q2, q3)`` in deg (the one with ``q2 > 0``).
    T : float
        The minimum time in s.
    q_goal : (float, float, float)
        The goal configuration of the fastest candidate, in deg, each in (-180, 180].
    """

    r1: float
    R1: float
    secondary: tuple[tuple[float, float], ...]
    singular: tuple[tuple[float, float], ...]
    H_max: float
    q_max: tuple[float, float]
    T: float
    q_goal: tuple[float, float, float]

    def as_json(self) -> dict[str, Any]:
        """The answers as JSON-ready data: numbers, and lists for the pairs and intervals.

        >>> from planar3r.exam import EXAM
        >>> answer_key(EXAM).as_json()["secondary"]
        [[0.75, 1.25]]
        """
        return {
            "r1": self.r1, "R1": self.R1,
            "secondary": [list(piece) for piece in self.secondary],
            "singular": [list(pair) for pair in self.singular],
            "H_max": self.H_max, "q_max": list(self.q_max),
            "T": self.T, "q_goal": list(self.q_goal),
        }

    def answers(self) -> dict[str, Any]:
        """The answers as a student writes them: ``{name: value}``, pairs as tuples."""
        return {name: getattr(self, name) for name in NAMES}


#: Decimals kept in the key: round-off below this (a radius of 1e-16 m for a zero one, 0.4 m
#: printed 0.4000000000000001) is left out, far below every tolerance.
KEY_DECIMALS = 12


def _clean(x: float) -> float:
    """``x`` as a plain float to :data:`KEY_DECIMALS` decimals (and no ``-0.0``)."""
    return round(float(x), KEY_DECIMALS) + 0.0


def _deg(angles) -> tuple[float, ...]:
    """Radians to degrees in (-180, 180], as a tuple of clean floats."""
    return tuple(_clean(a) for a in np.degrees(wrap(np.asarray(angles, dtype=float))))


@dataclass(frozen=True)
class _Truth:
    """What the checker needs: the key, both maximisers, and the candidate motions."""

    data: ExamData
    key: PracticeKey
    maximisers: tuple[tuple[float, float], ...]
    plan: RestToRestPlan


@functools.lru_cache(maxsize=64)
def _truth(data: ExamData) -> _Truth:
    arm = data.arm
    ((r1, R1),) = arm.primary_workspace().annuli
    secondary = tuple((_clean(lo), _clean(hi)) for lo, hi in arm.secondary_workspace().annuli)
    singular = tuple(_deg(pair) for pair in arm.singular_configurations())
    best_h = arm.max_manipulability(step=GRID_STEP)
    maximisers = tuple(_deg(q) for q in best_h.configurations)
    plan = data.plan()
    if plan.best is None:
        option = "start" if len(plan.q_start_solutions) == 0 else "goal"
        raise DataError(option, "the pose is out of reach: it has no inverse-kinematics solution")
    key = PracticeKey(_clean(r1), _clean(R1), secondary, singular, _clean(best_h.value),
                      maximisers[0], _clean(plan.T), _deg(plan.best.q_goal))
    return _Truth(data, key, maximisers, plan)


def answer_key(data: ExamData) -> PracticeKey:
    """The answers of the practice exam for ``data``, computed by the package.

    Parameters
    ----------
    data : ExamData
        A variant whose poses are reachable.

    Returns
    -------
    PracticeKey
        ``r1, R1`` (m) from :meth:`Planar3R.primary_workspace`, ``secondary`` (m) from
        :meth:`Planar3R.secondary_workspace`, ``singular`` (deg) from
        :meth:`Planar3R.singular_configurations`, ``H_max`` (m^2) and ``q_max`` (deg) from
        :meth:`Planar3R.max_manipulability` on the exam's grid, ``T`` (s) and ``q_goal`` (deg)
        from the best candidate of :meth:`ExamData.plan`.

    Raises
    ------
    DataError
        If the start or the goal pose is out of reach.

    Examples
    --------
    >>> from planar3r.exam import EXAM
    >>> key = answer_key(EXAM)
    >>> key.r1, round(key.H_max, 4), [round(q, 2) for q in key.q_goal]
    (0.25, 0.7955, [53.13, -90.0, 36.87])
    """
    return _truth(data).key


# --- reading an answer ------------------------------------------------------------------------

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
    if _close(x, correct, TIME_TOL_S):
        return _right(name, f"(to within {TIME_TOL_S * 1000:g} ms)")
    if x < 0:
        return _wrong(name, "a time is never negative.")
    if correct != 0 and _close(x / 1000, correct, TIME_TOL_S):
        return _wrong(name, "times in seconds, please (your value looks like ms).")
    rule = ("which joint is the slowest? compare Δ with V²/A for each joint (cases a–d), take "
            "each candidate's largest joint time, then the smallest over the candidates.")
    if any(_close(x, m.T, TIME_TOL_S) for m in truth.plan.candidates):
        return _wrong(name, "that is the time of a slower candidate: the minimum is over every "
                            "pairing of a start and a goal inverse-kinematics solution.")
    best = truth.plan.best
    moving = [t for t in best.joint_times if t > 0]
    if moving and _close(x, min(moving), TIME_TOL_S):
        return _wrong(name, "a motion ends when its slowest joint arrives: a candidate takes the "
                            "largest of its joints' times.")
    return _wrong(name, rule)  # no "too short" or "too long": that would allow bisection


def _fastest_goal(q: np.ndarray, truth: _Truth) -> tuple[bool, bool]:
    """Whether ``q`` (deg) is a goal IK solution, and whether its motion takes the minimum time."""
    reached = fastest = False
    for motion in truth.plan.candidates:
        if _same_angles(q, np.degrees(motion.q_goal)):
            reached = True
            fastest |= _close(motion.T, truth.key.T, TIME_TOL_S)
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


# --- the notebook -----------------------------------------------------------------------------


def _demoted(markdown: str) -> str:
    """Every heading one level deeper (the statement sits under the notebook's title)."""
    return re.sub(r"^(#+) ", r"#\1 ", markdown, flags=re.MULTILINE)


def _tuple(values: Iterable[float]) -> str:
    return "(" + ", ".join(repr(float(v) + 0.0) for v in values) + ")"


def setup_source(data: ExamData) -> str:
    """The set-up cell: the checker imported, and the exam's data as ``my_exam``.

    >>> from planar3r.exam import EXAM
    >>> print(setup_source(EXAM).splitlines()[4])
    my_exam = ExamData(
    """
    fields = [("lengths_m", data.lengths_m, "l1, l2, l3 in m"),
              ("start", data.start, "r_A: x, y in m, phi in deg"),
              ("goal", data.goal, "r_B: x, y in m, phi in deg"),
              ("vmax_deg_s", data.vmax_deg_s, "V1, V2, V3 in deg/s"),
              ("amax_deg_s2", data.amax_deg_s2, "A1, A2, A3 in deg/s^2")]
    width = max(len(f"    {f}={_tuple(v)},") for f, v, _ in fields)
    lines = ["# Run this cell first. The data of your exam: leave them as they are.",
             "from planar3r.exam import ExamData",
             "from planar3r.practice import check",
             "",
             f"{EXAM_VARIABLE} = ExamData("]
    lines += [f"{f'    {f}={_tuple(v)},':<{width}}  # {what}" for f, v, what in fields]
    lines.append(")")
    return "\n".join(lines)


def answer_source(names: Sequence[str]) -> str:
    """An answer cell: one line ``NAME = ...`` per answer, its unit and form in a comment.

    >>> print(answer_source(["T", "q_goal"]))
    T      = ...  # [s] the minimum time
    q_goal = ...  # [deg] a triple (q1, q2, q3): the goal configuration
    """
    width = max(len(n) for n in names)
    return "\n".join(f"{n:<{width}} = ...  # [{ANSWERS[n].unit}] {ANSWERS[n].comment}"
                     for n in names)


def check_source(names: Sequence[str]) -> str:
    """A check cell, one short line: ``check(my_exam, r1=r1, R1=R1)``."""
    return f"check({EXAM_VARIABLE}, " + ", ".join(f"{n}={n}" for n in names) + ")"


def _answers_table() -> str:
    rows = ["| name | what | unit | how to write it |", "|---|---|---|---|"]
    rows += [f"| `{n}` | {a.what} | {a.unit} | {a.form}{'; ' + a.note if a.note else ''} |"
             for n, a in ANSWERS.items()]
    return "\n".join(rows)


def _introduction(seed: int, student: str | None) -> str:
    who = f" for {student}" if student else ""
    lines = [
        f"# Practice exam{who} — planar 3R arm, variant {seed}",
        "",
        "An exam of your own: the Robotics I exam on the planar 3R arm (January 11, 2012) with "
        f"new numbers, drawn from the seed {seed} (`planar3r variant --seed {seed}` prints the "
        "same statement). Solve it, and let this notebook tell you, answer by answer, whether "
        "you are right.",
        "",
        "**How to use it**",
        "",
        "1. Run the set-up cell below (Shift+Enter): it holds the data of your exam.",
        "2. Solve a question — on paper, or with code in cells you add.",
        "3. In the answer cell under the question, replace each `...` by your answer, in the "
        "unit its comment names, then run it.",
        "4. Run the check cell below it. It prints one line per answer: `✓` right, `✗` not yet "
        "(with a hint), `…` not answered yet. (A `NameError` there: run the set-up cell and "
        "the answer cell first.)",
        "",
        "Change an answer and check again as often as you like: the check says whether an answer "
        "is right, never what it is. Numbers are checked, not strings: lengths to "
        f"{LENGTH_TOL_M * 1000:g} mm, H* to {AREA_TOL_M2:g} m², T to {TIME_TOL_S * 1000:g} ms, "
        f"angles to {ANGLE_TOL_DEG:g} deg modulo a full turn (180 and −180 are the same), lists "
        "of pairs in any order.",
        "",
        "The questions that ask for a sketch or an explanation (Exercise 1, question 4; "
        "Exercise 2, questions 2 and 3) are not checked here. The worked solution: "
        f"`planar3r practice --seed {seed} --key --markdown`.",
    ]
    return "\n".join(lines)


def practice_notebook(data: ExamData, seed: int, student: str | None = None):
    """The practice notebook for ``data`` (drawn from ``seed``), as an nbformat notebook.

    Cells: the title and how to use it; the set-up cell (tag ``setup``); the statement
    (:func:`planar3r.variant.statement_markdown`); the table of the answers' names and units;
    then for each of :data:`QUESTIONS` a heading ``Question N — ...``, an answer cell (tag
    :data:`ANSWER_TAG`) and a check cell (tag :data:`CHECK_TAG`). Cell ids are fixed, so the
    same arguments give the same file.

    Parameters
    ----------
    data : ExamData
        The exam.
    seed : int
        The seed it was drawn from (shown in the title).
    student : str, optional
        The student's id, shown in the title.

    Examples
    --------
    >>> from planar3r.variant import draw_variant
    >>> nb = practice_notebook(draw_variant(7), 7)
    >>> [c.source for c in nb.cells if "answer" in c.metadata.get("tags", [])][0].split()[:3]
    ['r1', '=', '...']
    """
    import nbformat
    from nbformat import v4

    cells = [
        v4.new_markdown_cell(_introduction(seed, student), id="title"),
        v4.new_code_cell(setup_source(data), id="setup", metadata={"tags": ["setup"]}),
        v4.new_markdown_cell(_demoted(statement_markdown(data, seed)).strip(), id="statement"),
        v4.new_markdown_cell("## Your answers\n\nEach answer has a name; write it in the answer "
                             "cell of its question, in its unit:\n\n" + _answers_table(),
                             id="answers"),
    ]
    for k, question in enumerate(QUESTIONS, start=1):
        names = ", ".join(f"`{n}` [{ANSWERS[n].unit}]" for n in question.names)
        cells += [
            v4.new_markdown_cell(f"### Question {k} — {question.title}\n\n{question.text}\n\n"
                                 f"Answer: {names}.", id=f"question-{k}"),
            v4.new_code_cell(answer_source(question.names), id=f"answer-{k}",
                             metadata={"tags": [ANSWER_TAG]}),
            v4.new_code_cell(check_source(question.names), id=f"check-{k}",
                             metadata={"tags": [CHECK_TAG]}),
        ]
    practice = {"seed": int(seed)}
    if student is not None:
        practice["student"] = student
    nb = v4.new_notebook(cells=cells, metadata={
        "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
        "language_info": {"name": "python"},
        "planar3r": {"practice": practice},
    })
    nbformat.validate(nb)
    return nb


def write_notebook(path: Path, data: ExamData, seed: int, student: str | None = None) -> Path:
    """Write :func:`practice_notebook` to ``path`` (its folder must exist); return ``path``.

    Raises
    ------
    OSError
        If the file cannot be written.
    """
    import nbformat

    text = nbformat.writes(practice_notebook(data, seed, student))
    Path(path).write_text(text + "\n" if not text.endswith("\n") else text, encoding="utf-8")
    return Path(path)


# --- a class: a roster of student ids ---------------------------------------------------------

#: A first row whose first cell is one of these (case, spaces, '_' and '-' ignored) is a header.
HEADER_NAMES = frozenset({"id", "ids", "studentid", "student", "students", "login", "user",
                          "username", "userid", "email", "mail", "name", "matricola",
                          "matriculation", "matrikelnummer", "studentnumber", "number"})

#: A student id names the notebook file: letters, digits and ``. _ - @ +``, not starting with ``.``.
STUDENT_ID = re.compile(r"^[A-Za-z0-9_@+\-][A-Za-z0-9._@+\-]{0,99}$")

#: The column names of ``key.csv``: the id, the seed, then every answer (lists as JSON).
KEY_COLUMNS = ("id", "seed", *NAMES)

#: Seeds derived from ids are below this (twelve decimal digits).
SEED_MODULUS = 10**12


class RosterError(ValueError):
    """A roster that cannot make a class's practice exams: says which line and why."""


def read_roster(path: Path) -> list[str]:
    """The student ids of a roster: the first column of a CSV file, a header row allowed.

    A first row whose first cell is a column name (:data:`HEADER_NAMES`: ``id``, ``student``,
    ``login``, ``email``, ...) is skipped. Blank lines at the end are ignored.

    Raises
    ------
    RosterError
        If an id is empty (a blank line or an empty first cell), is not a file name
        (:data:`STUDENT_ID`), or appears twice (also when two differ only in case, as their
        notebooks would be one file on some systems); if there is no id at all.
    OSError
        If the file cannot be read.

    Examples
    --------
    >>> import tempfile, os
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     roster = Path(folder) / "class.csv"
    ...     _ = roster.write_text("student_id,name\\ns001,Ada\\ns002,Alan\\n")
    ...     read_roster(roster)
    ['s001', 's002']
    """
    try:
        text = Path(path).read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise RosterError(f"{path} is not UTF-8 text") from None
    rows = list(csv.reader(text.splitlines()))
    while rows and not any(cell.strip() for cell in rows[-1]):
        rows.pop()
    ids: list[str] = []
    seen: dict[str, tuple[str, int]] = {}
    for line, row in enumerate(rows, start=1):
        first = row[0].strip() if row else ""
        if line == 1 and re.sub(r"[\s_\-]", "", first.lower()) in HEADER_NAMES:
            continue
        if not first:
            raise RosterError(f"{path}, line {line}: empty student id")
        if not STUDENT_ID.match(first):
            raise RosterError(f"{path}, line {line}: student id {first!r} must be letters, "
                              f"digits and . _ - @ + (not starting with '.'), at most 100 of "
                              f"them: it names the student's notebook file")
        folded = first.casefold()
        if folded in seen:
            other, other_line = seen[folded]
            same = "appears twice" if other == first else f"and {other!r} differ only in case"
            raise RosterError(f"{path}, lines {other_line} and {line}: student id {first!r} "
                              f"{same}")
        seen[folded] = (first, line)
        ids.append(first)
    if not ids:
        raise RosterError(f"{path} has no student ids (one per line, in the first column)")
    return ids


def student_seed(student_id: str, attempt: int = 0) -> int:
    """The seed of a student's exam: SHA-256 of the id, the same on every machine.

    ``seed = int(sha256("planar3r practice:" + id [+ "#attempt"])[:8 bytes]) mod 10^12``;
    ``attempt > 0`` gives further seeds, for the rare id whose exam another id already has.

    Examples
    --------
    >>> student_seed("s001") == student_seed("s001") != student_seed("s002")
    True
    >>> 0 <= student_seed("s001") < SEED_MODULUS
    True
    """
    text = f"planar3r practice:{student_id}" + (f"#{attempt}" if attempt else "")
    digest = hashlib.sha256(text.encode("utf-8")).digest()
    return int.from_bytes(digest[:8], "big") % SEED_MODULUS


def roster_seeds(ids: Sequence[str],
                 seed_of: Callable[[str, int], int] = student_seed) -> dict[str, int]:
    """The seed of each id's exam, no two exams the same.

    Each id gets ``seed_of(id, 0)``; should two ids come to the same exam (the same seed, or
    the same drawn data), the one later in sorted order takes ``seed_of(id, 1)``, ``2``, ...
    until its exam is new. So an id's seed depends on the other ids only in that (astronomically
    rare) case, never on their order.

    Examples
    --------
    >>> seeds = roster_seeds(["s002", "s001"])
    >>> seeds["s001"] == student_seed("s001"), len(set(seeds.values()))
    (True, 2)
    """
    taken: dict[ExamData, str] = {}
    used: set[int] = set()
    seeds: dict[str, int] = {}
    for student in sorted(ids):
        attempt = 0
        while True:
            seed = seed_of(student, attempt)
            if seed not in used:
                data = draw_variant(seed)
                if data not in taken:
                    break
            attempt += 1
        used.add(seed)
        taken[data] = student
        seeds[student] = seed
    return {student: seeds[student] for student in ids}


def _csv_value(value: Any) -> str:
    if isinstance(value, float):
        return repr(value)
    return json.dumps(value)


def key_rows(seeds: dict[str, int]) -> list[list[str]]:
    """The rows of ``key.csv`` (after its header :data:`KEY_COLUMNS`): id, seed, answers."""
    rows = []
    for student, seed in seeds.items():
        key = answer_key(draw_variant(seed)).as_json()
        rows.append([student, str(seed), *(_csv_value(key[name]) for name in NAMES)])
    return rows


def write_roster(ids: Sequence[str], folder: Path) -> tuple[list[Path], Path]:
    """Write ``folder/<id>.ipynb`` for each id and the instructor's ``folder/key.csv``.

    Parameters
    ----------
    ids : sequence of str
        Student ids (as :func:`read_roster` gives them).
    folder : Path
        An existing folder.

    Returns
    -------
    notebooks : list of Path
        In the order of ``ids``.
    key : Path
        ``key.csv``: a header :data:`KEY_COLUMNS`, then one row per id (numbers at full
        precision; lists of pairs as JSON; units as in :data:`ANSWERS`).

    Raises
    ------
    OSError
        If a file cannot be written.
    """
    folder = Path(folder)
    seeds = roster_seeds(ids)
    notebooks = [write_notebook(folder / f"{student}.ipynb", draw_variant(seed), seed, student)
                 for student, seed in seeds.items()]
    key = folder / "key.csv"
    with open(key, "w", encoding="utf-8", newline="") as out:
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(KEY_COLUMNS)
        writer.writerows(key_rows(seeds))
    return notebooks, key


def notebook_name(seed: int) -> str:
    """The file name of the practice notebook for a seed: ``practice-N.ipynb``."""
    return f"practice-{int(seed)}.ipynb"
