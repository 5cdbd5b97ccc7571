"""Drawing exam variants (in-process, many seeds): every variant is a good exam by checks that do
not use the drawing code, and the same seed always gives the same variant."""

from __future__ import annotations

import json
import re
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support.cli_truth import fk, ik_count, min_time, wrap_deg

from planar3r.exam import DataError, ExamData
from planar3r.exam.solution import build_solution
from planar3r.exam.variant import draw_variant, good_exam_problems, statement_markdown

SEEDS = range(40)


@pytest.fixture(scope="module")
def drawn() -> dict[int, ExamData]:
    return {seed: draw_variant(seed) for seed in SEEDS}


def test_the_same_seed_gives_the_same_variant_and_seeds_differ(drawn):
    assert all(draw_variant(seed) == drawn[seed] for seed in (0, 17, 39))
    assert len({data for data in drawn.values()}) == len(drawn)


@pytest.mark.parametrize("seed", SEEDS)
def test_every_variant_is_a_good_exam_by_independent_checks(drawn, seed):
    data = drawn[seed]
    lengths, V, A = data.lengths_m, data.vmax_deg_s, data.amax_deg_s2
    # Round numbers: lengths to 0.05 m, bounds to 10, poses to 0.05 m and 5 deg.
    for value, step in [(v, 0.05) for v in lengths + data.start[:2] + data.goal[:2]] + [
            (v, 10.0) for v in V + A] + [(data.start[2], 5.0), (data.goal[2], 5.0)]:
        assert abs(value / step - round(value / step)) < 1e-9, (value, step)
    assert min(lengths) > 0 and min(V + A) > 0
    # Reachable, the start with one solution (like the exam's), the goal with two.
    assert ik_count(lengths, data.start) == 1
    assert ik_count(lengths, data.goal, tol=1e-6) == 2
    # The two candidate motions, from the solutions the package reports -- each checked by the
    # direct kinematics written out in the test -- timed by eqs. (2)-(4) written out too.
    solution = build_solution(data).as_dict()
    for pose, key in ((data.start, "ik_start_deg"), (data.goal, "ik_goal_deg")):
        for q in solution[key]:
            x, y, phi = fk(lengths, q)
            assert (x, y) == pytest.approx(pose[:2], abs=1e-9)
            assert abs(wrap_deg(phi - pose[2])) < 1e-9
    (qa,) = solution["ik_start_deg"]
    totals, cases = [], []
    for qb in solution["ik_goal_deg"]:
        delta = wrap_deg(np.subtract(qb, qa))
        by_hand = [min_time(d, v, a) for d, v, a in zip(delta, V, A, strict=True)]
        totals.append(max(t for t, _ in by_hand))
        cases.append({case for _, case in by_hand})
    assert abs(totals[0] - totals[1]) >= 0.05
    assert len(cases[int(np.argmin(totals))]) >= 2
    assert solution["T_s"] == pytest.approx(min(totals), abs=1e-12)


def test_good_exam_problems_names_what_is_wrong():
    exam = ExamData((1, 0.5, 0.25), (1.75, 0, 0), (1.25, 0.5, 0), (90, 120, 60), (150, 160, 240))
    assert good_exam_problems(exam) == []
    equal_times = ExamData((1, 0.5, 0.25), (1.75, 0, 0), (1.25, 0.5, 0), (90, 120, 200),
                           (150, 160, 1000))  # joint 3 faster: both candidates take 1.5 s
    assert any("differ by less than" in p for p in good_exam_problems(equal_times))
    two_start_solutions = ExamData((1, 0.5, 0.25), (1.25, 0.5, 0), (1.75, 0, 0), (90, 120, 60),
                                   (150, 160, 240))
    assert good_exam_problems(two_start_solutions)[0].startswith("the start has 2")


def test_variant_data_round_trip_through_json_unchanged(drawn):
    for data in drawn.values():
        text = json.dumps(data.as_dict())
        assert ExamData.from_dict(json.loads(text)) == data
        assert (build_solution(ExamData.from_dict(json.loads(text))).as_dict()
                == build_solution(data).as_dict())


def test_statement_names_every_number_of_the_variant(drawn):
    data = drawn[3]
    text = statement_markdown(data, seed=3)
    assert text.startswith("# Robotics I -- planar 3R arm (variant 3)")
    for value in data.lengths_m + data.vmax_deg_s + data.amax_deg_s2:
        assert f"{value:g}" in text


@pytest.mark.parametrize("seed", [-1, 1.5, "3", True])
def test_draw_variant_rejects_a_seed_that_is_not_a_non_negative_integer(seed):
    with pytest.raises(ValueError, match="non-negative integer"):
        draw_variant(seed)


def test_exam_data_errors_name_the_field_and_the_allowed_values():
    with pytest.raises(DataError, match="vmax: V1 must be a positive velocity bound") as error:
        ExamData((1, 1, 1), (1, 0, 0), (1, 0, 0), (-90, 1, 1), (1, 1, 1))
    assert error.value.option == "vmax"
    with pytest.raises(DataError, match="start: expected 3 values X Y PHI, got 2"):
        ExamData((1, 1, 1), (1, 0), (1, 0, 0), (1, 1, 1), (1, 1, 1))


# --- no degenerate variant, no round-off on a sheet (issue 18) ------------------------------


@pytest.mark.parametrize("seed", range(200))
def test_no_variant_has_a_secondary_piece_narrower_than_5_percent_of_the_reach(seed):
    from support.practice_truth import secondary_by_sampling

    data = draw_variant(seed)
    reach = sum(data.lengths_m)
    step = 2e-3
    # sampled on a grid of step 2 mm: a piece of zero width (a point, a circle) is one sample
    for lo, hi in secondary_by_sampling(data.lengths_m, step=step):
        assert hi - lo >= 0.05 * reach - 2 * step, (seed, data.lengths_m, lo, hi)


#: Lengths (multiples of 0.05 m) whose pieces are a point or a circle up to round-off:
#: 1.15 - 1 = 0.15 = l3 (seed 34 before), 1.35 - 1 = 0.35 (81), 0.55 - 0.25 = 0.3 (153).
DEGENERATE = [(1.15, 1.0, 0.15), (1.35, 1.0, 0.35), (0.55, 0.25, 0.3), (1.0, 0.5, 0.5),
              (0.7, 0.35, 0.35), (0.45, 0.3, 0.15), (0.3, 0.1, 0.2)]

ROUND_OFF = re.compile(r"\d(?:\.\d+)?e-(?:0[5-9]|[1-9]\d)")


def sheet(lengths) -> str:
    from planar3r.exam.solution import solution_markdown

    l1, l2, l3 = lengths
    # a reachable start and goal: the arm stretched, then folded back at the elbow
    data = ExamData(lengths, (l1 + l2 + l3, 0, 0), (l1 - l2 + l3 * 0.0, l3, 90),
                    (90, 120, 60), (150, 160, 240))
    # the ascent's stated accuracy (e.g. 1.2e-15 m^2) is a bound, not a value with round-off
    return re.sub(r"accuracy \S+", "accuracy", solution_markdown(build_solution(data)))


@pytest.mark.parametrize("lengths", DEGENERATE)
def test_a_sheet_prints_no_round_off_and_says_a_point_or_circle_in_words(lengths):
    text = sheet(lengths)
    assert not ROUND_OFF.findall(text), ROUND_OFF.findall(text)
    assert "ρ ≤ 0 m" not in text and "-0 m" not in text
    l1, l2, l3 = lengths
    if abs(l3 - abs(l1 - l2)) < 1e-9:
        assert "only the base itself (ρ = 0, a single point)" in text
    if abs(2 * l3 - 2 * min(l1, l2)) < 1e-9:
        assert "(a single circle)" in text


@settings(max_examples=60, deadline=None)
@given(k=st.tuples(st.integers(2, 40), st.integers(2, 40), st.integers(2, 40)))
def test_no_sheet_prints_round_off_for_lengths_in_steps_of_5_cm(k):
    text = sheet(tuple(round(0.05 * v, 2) for v in k))
    assert not ROUND_OFF.findall(text), (k, ROUND_OFF.findall(text))
    assert "ρ ≤ 0 m" not in text


def secondary_pieces_exactly(lengths) -> list[tuple[Fraction, Fraction]]:
    """The secondary workspace's intervals of rho, in exact arithmetic from the decimal lengths
    (every orientation where the wrist circle, radius l3 around the tip, stays in the sub-arm's
    annulus [|l1 - l2|, l1 + l2]): the disk up to min(l3 - |l1 - l2|, l1 + l2 - l3) when
    l3 >= |l1 - l2|, the annulus from l3 + |l1 - l2| to l1 + l2 - l3 when that is not empty."""
    l1, l2, l3 = (Fraction(repr(v)) for v in lengths)
    d, outer = abs(l1 - l2), l1 + l2 - l3
    pieces = []
    if outer >= 0 and l3 >= d:
        pieces.append((Fraction(0), min(l3 - d, outer)))
    if l3 + d <= outer:
        pieces.append((l3 + d, outer))
    return pieces


@pytest.mark.parametrize("seeds", [range(0, 200), range(200, 400)])
def test_no_drawn_variant_has_a_secondary_piece_thinner_than_5_percent_of_its_reach(seeds):
    # measured exactly and as a float subtraction of the ends written as numbers (the issue's
    # seed 139 drew (0.95, 0.55, 0.5): an annulus from 0.9 to 1.0 of a 2 m arm, exactly 5 %,
    # where 1.0 - 0.9 = 0.09999999999999998 in floats)
    for seed in [*seeds, 139, 1108]:
        lengths = draw_variant(seed).lengths_m
        reach = sum(Fraction(repr(v)) for v in lengths)
        for lo, hi in secondary_pieces_exactly(lengths):
            assert hi - lo >= reach / 20, (seed, lengths)
            assert float(hi) - float(lo) >= 0.05 * sum(lengths), (seed, lengths, lo, hi)
    assert draw_variant(139).lengths_m != (0.95, 0.55, 0.5)
