"""The check of one exercise: the student's function against the package on every drawn case,
and on a mismatch the smallest counterexample, phrased for a person.

An :class:`Exercise` says what the student's function is called with (:attr:`Exercise.arguments`
of a case), what the package answers (:attr:`Exercise.expected`), and how the two are compared
(:attr:`Exercise.compare`, which returns '' when they agree and otherwise says, at that input
only, what differs). :meth:`Exercise.verdict`:

1. calls the function on the first case: a stub (``NotImplementedError``, or ``None`` returned)
   is *not written yet*;
2. calls it on every case: a case *fails* when the function raises, or returns something that
   does not agree with the package (:data:`RTOL`);
3. takes the failing case of least complexity (the first drawn among equals) and shrinks it
   (:func:`~planar3r.exercises.shrinking.shrink`) to the smallest counterexample;
4. says where it fails, what the function gave and what was expected there, a diagnosis of a
   common slip if one fits, and the call that reproduces it.

It runs in the student's own kernel: nothing is sent anywhere, nothing but the student's
function is run.

>>> from planar3r.exercises.cases import LENGTH
>>> double = Exercise(
...     name="double", what="lengths", kinds=(LENGTH,),
...     draw=lambda: [(1.0,), (0.7,), (3.3,)], arguments=lambda case: case,
...     expected=lambda case: 2 * case[0],
...     compare=lambda case, got, expected: "" if got == expected else f"it gave {got}",
...     where=lambda case: f"at x = {case[0]}", edges="")
>>> print(double.verdict(lambda x: x + x).line)
✓ double agrees with the package on all 3 lengths.
>>> print(double.verdict(lambda x: x * x).line)
✗ double is not right on 3 of 3 lengths. The smallest: at x = 1.0, it gave 1.0.
  Try it: double(1.0)
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from .cases import Kind
from .phrasing import Counterexample, Verdict, call_text
from .running import Outcome, call
from .shrinking import Case, complexity, shrink

#: Two numbers agree when they differ by at most this, relative to the scale of the quantity
#: (the arm's size for a length, ``H*``'s size for ``H``, the time itself for a time): far above
#: the round-off of any way of computing them, far below any slip.
RTOL = 1e-9


@dataclass(frozen=True)
class Exercise:
    """One function a student writes, and how it is checked.

    Attributes
    ----------
    name : str
        The function's name in the notebook, e.g. ``'jacobian'``.
    what : str
        What a case is, in the plural, for the verdict ('arms', 'arms and configurations').
    kinds : tuple of Kind
        The kind of each coordinate of a case (:mod:`.cases`).
    draw : callable
        ``draw() -> list of cases``: the cases tried, edges first (drawn once, then kept).
    arguments : callable
        ``arguments(case) -> tuple``: the function's arguments for a case.
    expected : callable
        ``expected(case)``: the package's answer.
    compare : callable
        ``compare(case, got, expected) -> str``: '' when ``got`` agrees with ``expected``, else
        what differs, as a clause ("row 2 is (...), expected (...)").
    where : callable
        ``where(case) -> str``: the input for a person ("at ℓ = (1, 0.5, 0.25) m, ...").
    edges : str
        The edges among the cases, for the verdict ("equal links and a folded arm among them").
    angles : tuple of bool
        Which arguments are in radians (angles, bounds in rad/s or rad/s^2, or lists of them),
        written as ``np.radians`` of degrees in the call to try.
    """

    name: str
    what: str
    kinds: tuple[Kind, ...]
    draw: Callable[[], Sequence[Case]]
    arguments: Callable[[Case], tuple]
    expected: Callable[[Case], Any]
    compare: Callable[[Case, Any, Any], str]
    where: Callable[[Case], str]
    edges: str
    angles: tuple[bool, ...] = ()
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    @property
    def cases(self) -> list[Case]:
        """The drawn cases (drawn on first use, then kept)."""
        if "cases" not in self._cache:
            self._cache["cases"] = [tuple(float(x) for x in c) for c in self.draw()]
        return self._cache["cases"]

    def _expected(self, case: Case) -> Any:
        memo = self._cache.setdefault("expected", {})
        if case not in memo:
            memo[case] = self.expected(case)
        return memo[case]

    def failure(self, func: Callable, case: Case) -> tuple[Outcome, str]:
        """The outcome of ``func`` on ``case`` and what is wrong with it ('' if nothing)."""
        outcome = call(func, *self.arguments(case))
        if outcome.error is not None:
            return outcome, outcome.error_text
        expected = self._expected(case)
        try:
            return outcome, self.compare(case, outcome.value, expected)
        except Exception as error:  # a value so odd that comparing it fails: say what it is
            return outcome, f"it returned a value that cannot be compared ({error})"

    def verdict(self, func: Callable) -> Verdict:
        """Check ``func`` on every case; see the module's docstring."""
        if not callable(func):
            return Verdict(self.name, "wrong", f"is not a function: it is {type(func).__name__}")
        cases = self.cases
        first = call(func, *self.arguments(cases[0]))
        if first.unwritten:
            why = "" if first.error is not None else \
                " (it returns None: replace the ... by your code, and return the result)"
            return Verdict(self.name, "unwritten", f"not written yet{why}")
        failing = [i for i, case in enumerate(cases) if self.failure(func, case)[1]]
        if not failing:
            edges = f" ({self.edges})" if self.edges else ""
            return Verdict(self.name, "right",
                           f"agrees with the package on all {len(cases)} {self.what}{edges}.")
        start = min(failing, key=lambda i: (complexity(cases[i], self.kinds), i))
        shrunk = shrink(cases[start], lambda case: bool(self.failure(func, case)[1]),
                        self.kinds)
        case = shrunk.case
        outcome, wrong = self.failure(func, case)
        args = self.arguments(case)
        counterexample = Counterexample(case, args, outcome.value, self._expected(case),
                                        outcome.error_text, shrunk.complete)
        if outcome.error is not None:
            line = f" ({outcome.line})" if outcome.line else ""
            clause = f"it raised {outcome.error_text}{line}"
        else:
            clause = wrong
        smallest = "The smallest" if shrunk.complete else "The smallest found in the time given"
        message = (f"is not right on {len(failing)} of {len(cases)} {self.what}. {smallest}: "
                   f"{self.where(case)}, {clause}.\n"
                   f"  Try it: {call_text(self.name, args, self.angles)}")
        return Verdict(self.name, "wrong", message, counterexample)

    def check(self, func: Callable) -> None:
        """Print :meth:`verdict`'s line: the check cell of an exercise."""
        print(self.verdict(func).line)


def compare_numbers(got: Any, expected: npt.ArrayLike, scale: float,
                    ) -> bool:
    """Whether ``got`` is numbers of the shape of ``expected``, each within :data:`RTOL` times
    ``scale`` of it.

    >>> compare_numbers((1.0, 0.5 + 1e-12), (1.0, 0.5), 1.75), compare_numbers("x", 1.0, 1.0)
    (True, False)
    """
    try:
        a = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        return False
    b = np.asarray(expected, dtype=float)
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= RTOL * scale))
