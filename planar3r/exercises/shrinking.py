"""Shrinking a failing case to the smallest counterexample: the one a person can check by hand.

A case is a tuple of numbers, each coordinate of a :class:`~planar3r.exercises.cases.Kind` with
its ladder of simple values. Its **complexity** is the sum of its coordinates' ranks on their
ladders (0 for a case made of the simplest values only).

A **move** makes a case simpler: it replaces one coordinate, or every coordinate of one kind
that holds one same value (so that a tie such as equal links is kept), by a value of strictly
lower rank on that kind's ladder. Every move lowers the complexity by at least 1.

:func:`shrink` starts from a failing case and takes, again and again, the first move (in the
order of :func:`moves`) whose case still fails, until none does. What it returns is
**minimal** in this sense:

1. it fails;
2. its complexity is at most that of the case it started from (strictly less if any move was
   taken);
3. no move from it gives a case that fails: every single value, and every group of equal values
   of one kind, already is the simplest value of its ladder with which the case still fails.

(That is the local minimality of delta debugging and of hypothesis' shrinking, over these
moves; a case that fails only where two coordinates change together can be simpler still.) A
shrink that runs out of its budget of calls returns the simplest failing case found so far,
with ``complete = False``: properties 1 and 2 then hold, 3 may not.

>>> from planar3r.exercises.cases import LENGTH
>>> fails = lambda case: case[0] > case[1]          # the first length longer than the second
>>> shrink((1.5, 0.7361), fails, (LENGTH, LENGTH))
Shrunk(case=(1.0, 0.5), complete=True, calls=4)
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from typing import NamedTuple

from .cases import Kind

#: At most this many calls of the predicate in one shrink (a student's function can be slow).
BUDGET = 2000

Case = tuple[float, ...]


class Shrunk(NamedTuple):
    """The result of :func:`shrink`.

    Attributes
    ----------
    case : tuple of float
        The smallest failing case found.
    complete : bool
        True when no move from ``case`` fails (it is minimal); False when the budget ran out.
    calls : int
        How many cases were tried.
    """

    case: Case
    complete: bool
    calls: int


def complexity(case: Sequence[float], kinds: Sequence[Kind]) -> int:
    """The sum of the coordinates' ranks on their kinds' ladders.

    >>> from planar3r.exercises.cases import LENGTH
    >>> complexity((1.0, 0.5, 0.25), (LENGTH,) * 3), complexity((1.0, 0.3, 0.3), (LENGTH,) * 3)
    (3, 14)
    """
    return sum(kind.rank(x) for x, kind in zip(case, kinds, strict=True))


def moves(case: Sequence[float], kinds: Sequence[Kind]) -> Iterator[Case]:
    """Every case one move simpler than ``case``, in the order :func:`shrink` tries them: first
    each group of two or more equal values of one kind, all replaced together, then each single
    coordinate; each by the values of lower rank on its ladder, simplest first.

    >>> from planar3r.exercises.cases import LENGTH
    >>> list(moves((0.5, 0.5), (LENGTH, LENGTH)))
    [(1.0, 1.0), (1.0, 0.5), (0.5, 1.0)]
    """
    case = tuple(float(x) for x in case)
    groups: dict[tuple[int, float], list[int]] = {}
    for i, (x, kind) in enumerate(zip(case, kinds, strict=True)):
        groups.setdefault((id(kind), x), []).append(i)
    for (_, x), where in groups.items():
        if len(where) < 2:
            continue
        kind = kinds[where[0]]
        for simpler in kind.ladder[: kind.rank(x)]:
            yield tuple(simpler if i in where else v for i, v in enumerate(case))
    for i, (x, kind) in enumerate(zip(case, kinds, strict=True)):
        for simpler in kind.ladder[: kind.rank(x)]:
            yield case[:i] + (simpler,) + case[i + 1:]


def shrink(case: Sequence[float], fails: Callable[[Case], bool], kinds: Sequence[Kind],
           budget: int = BUDGET) -> Shrunk:
    """The smallest failing case reached from ``case`` (which must fail) by moves that keep it
    failing: see the module's docstring for what is minimal about it.

    Parameters
    ----------
    case : sequence of float
        A failing case.
    fails : callable
        ``fails(case) -> bool``: whether a case is a counterexample.
    kinds : sequence of Kind
        The kind of each coordinate.
    budget : int
        At most this many calls of ``fails``.
    """
    current = tuple(float(x) for x in case)
    calls = 0
    while True:
        for candidate in moves(current, kinds):
            if calls >= budget:
                return Shrunk(current, False, calls)
            calls += 1
            if fails(candidate):
                current = candidate
                break
        else:
            return Shrunk(current, True, calls)
