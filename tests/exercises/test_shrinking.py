"""The shrinking to the smallest counterexample (planar3r/exercises/shrinking.py), against its
documented definition, by brute force over every case of small ladders and by hypothesis over
random failure predicates: what it returns fails, is no more complex than where it started, and
no move from it -- one coordinate, or one group of equal values of a kind, to a simpler value
of the ladder -- fails (it is minimal); the moves are exactly those."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given
from hypothesis import strategies as st

from planar3r.exercises.cases import ANGLE, LENGTH, Kind
from planar3r.exercises.shrinking import complexity, moves, shrink

SMALL = Kind("small", "m", (1.0, 2.0, 3.0))
OTHER = Kind("other", "rad", (0.0, 5.0))


def all_moves_by_definition(case, kinds):
    """Every case one move simpler, straight from the definition: change one coordinate, or
    every coordinate of one kind holding one value, to a value of strictly lower rank."""
    out = set()
    for i, (x, kind) in enumerate(zip(case, kinds, strict=True)):
        for w in kind.ladder:
            if kind.rank(w) < kind.rank(x):
                out.add(case[:i] + (w,) + case[i + 1:])
    for x, kind in zip(case, kinds, strict=True):
        group = [j for j, (y, k) in enumerate(zip(case, kinds, strict=True))
                 if k is kind and y == x]
        if len(group) < 2:
            continue
        for w in kind.ladder:
            if kind.rank(w) < kind.rank(x):
                out.add(tuple(w if j in group else y for j, y in enumerate(case)))
    return out


def check_minimal(result, start, fails, kinds):
    assert fails(result.case), "the shrunk case does not fail"
    assert complexity(result.case, kinds) <= complexity(start, kinds)
    if result.complete:
        simpler = [m for m in all_moves_by_definition(result.case, kinds) if fails(m)]
        assert not simpler, f"{result.case} is not minimal: {simpler[0]} fails too"


VALUES = (1.0, 2.0, 3.0, 7.5)   # on the ladder, and one off it


@pytest.mark.parametrize("values, n", [((1.0, 2.0, 3.0, 7.5), 2), ((1.0, 2.0, 7.5), 3)])
def test_shrink_is_minimal_for_every_start_and_every_failing_set_of_a_small_space(values, n):
    # Every case of the space as a start, with every failing set that holds it (each start's
    # sets sampled to 256 of them when there are more): each shrink checked by brute force.
    kinds = (SMALL,) * n
    space = list(itertools.product(values, repeat=n))
    for start in space:
        others = [c for c in space if c != start]
        count = 2 ** len(others)
        for bits in range(0, count, max(1, count // 256)):
            failing = {start} | {c for k, c in enumerate(others) if bits >> k & 1}
            result = shrink(start, failing.__contains__, kinds)
            assert result.complete
            check_minimal(result, start, failing.__contains__, kinds)


def test_the_moves_are_exactly_those_of_the_definition_in_the_documented_order():
    kinds = (SMALL, SMALL, OTHER)
    for case in itertools.product(VALUES, VALUES, (0.0, 5.0, 9.0)):
        listed = list(moves(case, kinds))
        assert set(listed) == all_moves_by_definition(case, kinds)
        groups = [m for m in listed if sum(a != b for a, b in zip(m, case, strict=True)) > 1]
        assert listed[:len(groups)] == groups, "group moves come first"


@given(st.lists(st.sampled_from(VALUES), min_size=1, max_size=4),
       st.sets(st.tuples(*[st.sampled_from(VALUES)] * 4), max_size=40))
def test_shrink_is_minimal_for_random_failing_sets(start, failing_more):
    kinds = (SMALL,) * len(start)
    start = tuple(start)
    failing = {start} | {c[:len(start)] for c in failing_more}
    result = shrink(start, failing.__contains__, kinds)
    check_minimal(result, start, failing.__contains__, kinds)


@given(st.lists(st.floats(-10, 10, allow_nan=False), min_size=2, max_size=5),
       st.lists(st.floats(-3, 3, allow_nan=False), min_size=2, max_size=5),
       st.floats(-20, 20, allow_nan=False))
def test_shrink_is_minimal_for_random_linear_predicates_over_the_real_ladders(
        start, weights, threshold):
    # fails iff sum(w_i x_i) > threshold, over coordinates of the package's own kinds
    n = min(len(start), len(weights))
    kinds = tuple((LENGTH, ANGLE)[i % 2] for i in range(n))
    start, weights = tuple(start[:n]), weights[:n]

    def fails(case):
        return sum(w * x for w, x in zip(weights, case, strict=True)) > threshold

    if not fails(start):
        return
    result = shrink(start, fails, kinds)
    check_minimal(result, start, fails, kinds)


def test_ties_are_kept_when_only_the_tie_fails():
    # (0.7, 0.7) fails because the two are equal: single moves break the tie, the group move
    # keeps it, and the simplest tie is (1, 1).
    def fails(case):
        return case[0] == case[1]

    result = shrink((0.7, 0.7), fails, (LENGTH, LENGTH))
    assert result.case == (1.0, 1.0) and result.complete


def test_a_shrink_out_of_budget_says_so_and_still_returns_a_failing_case_no_more_complex():
    def fails(case):
        return case[0] in (0.25, 0.7361)     # 1 m and 0.5 m pass, 0.25 m fails

    start = (0.7361,)
    result = shrink(start, fails, (LENGTH,), budget=2)
    assert not result.complete and result.calls == 2 and result.case == start
    assert shrink(start, fails, (LENGTH,)).case == (0.25,)
    assert fails(result.case) and complexity(result.case, (LENGTH,)) <= complexity(start, (LENGTH,))
