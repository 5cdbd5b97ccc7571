"""The practice checker, in-process: its key against independent truth (the exam's printed numbers,
and for variants the answers worked out again), and its verdicts as properties over many variants
(the key's answers and their equivalents pass, perturbed ones fail with a hint that holds no correct
value, values of the wrong kind never raise)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support.arms import exam_H, reach_by_sampling
from support.practice_truth import (
    NAMES,
    angle_gap_deg,
    candidate_times,
    equivalents,
    fk_deg,
    ik_deg,
    leaks,
    max_H_by_grid,
    perturbations,
    secondary_by_sampling,
)

from planar3r.exam import EXAM, DataError, ExamData
from planar3r.exam.variant import draw_variant
from planar3r.practice import ANSWERS, answer_key, check, verdicts

SEEDS = st.integers(min_value=0, max_value=2**40)


def key_of(data: ExamData) -> dict:
    return answer_key(data).as_json()


def statuses(data: ExamData, **answers) -> dict[str, str]:
    return {v.name: v.status for v in verdicts(data, **answers)}


# --- the key --------------------------------------------------------------------------------


def test_key_of_the_exam_is_the_exams_printed_answers():
    key = key_of(EXAM)
    assert list(key) == list(NAMES)
    assert (key["r1"], key["R1"]) == pytest.approx((0.25, 1.75))
    assert np.allclose(key["secondary"], [[0.75, 1.25]])
    assert sorted(map(tuple, key["singular"])) == [(0, 0), (0, 180), (180, 0), (180, 180)]
    assert key["H_max"] == pytest.approx(0.7955, abs=1e-4)  # the exam's grid value
    assert key["T"] == pytest.approx(1.5)  # T'' = 1.5 s beats T' = 1.75 s
    assert key["q_goal"] == pytest.approx([53.13, -90.0, 36.87], abs=0.01)


@pytest.mark.parametrize("seed", [0, 1, 7, 42, 2027, 123456789])
def test_key_of_a_variant_matches_the_answers_worked_out_again(seed):
    data = draw_variant(seed)
    key = key_of(data)
    lengths = data.lengths_m
    low, high = reach_by_sampling(lengths)
    assert key["R1"] == pytest.approx(sum(lengths)) and high == pytest.approx(key["R1"], abs=1e-5)
    assert key["r1"] == pytest.approx(max(0.0, 2 * max(lengths) - sum(lengths)), abs=1e-12)
    assert low == pytest.approx(key["r1"], abs=2e-3)
    sampled = secondary_by_sampling(lengths)
    assert len(sampled) == len(key["secondary"])
    for (a, b), (c, d) in zip(sampled, key["secondary"], strict=True):
        assert (a, b) == pytest.approx((c, d), abs=2e-3)
    for q2, q3 in key["singular"]:
        assert exam_H(*lengths, math.radians(q2), math.radians(q3)) < 1e-12
    H_grid, _ = max_H_by_grid(lengths)
    assert H_grid <= key["H_max"] + 1e-12 and key["H_max"] - H_grid < 1e-4
    assert exam_H(*lengths, *np.radians(key["q_max"])) == pytest.approx(key["H_max"], abs=1e-9)
    times = candidate_times(data)
    assert key["T"] == pytest.approx(min(T for T, _ in times), abs=1e-6)
    assert fk_deg(lengths, key["q_goal"])[:2] == pytest.approx(data.goal[:2], abs=1e-9)
    assert any(np.all(angle_gap_deg(q, key["q_goal"]) < 1e-6) and abs(T - key["T"]) < 1e-6
               for T, q in times)


def test_key_of_an_unreachable_goal_is_a_data_error():
    data = ExamData(EXAM.lengths_m, EXAM.start, (3.0, 0.0, 0.0), EXAM.vmax_deg_s,
                    EXAM.amax_deg_s2)
    with pytest.raises(DataError, match="goal"):
        answer_key(data)


# --- properties of the verdicts -------------------------------------------------------------


@settings(max_examples=40)
@given(seed=SEEDS)
def test_the_keys_answers_and_their_equivalents_are_right_for_any_variant(seed):
    data = draw_variant(seed)
    key = key_of(data)
    assert set(statuses(data, **key).values()) == {"right"}
    for case, (name, value) in equivalents(key).items():
        assert statuses(data, **{name: value}) == {name: "right"}, case


@settings(max_examples=40)
@given(seed=SEEDS)
def test_a_perturbed_answer_is_wrong_and_its_hint_holds_no_correct_value(seed):
    data = draw_variant(seed)
    key = key_of(data)
    for case, (name, value) in perturbations(key, data).items():
        (verdict,) = verdicts(data, **{name: value})
        assert verdict.status == "wrong", (case, verdict)
        assert verdict.line.startswith(f"✗ {name} "), verdict.line
        assert not leaks(verdict.line, name, key), (case, verdict.line)


#: Values that are no answer to any question.
NOT_AN_ANSWER = st.one_of(
    st.text(), st.binary(), st.none(), st.booleans(), st.complex_numbers(),
    st.just(math.nan), st.just(-math.inf), st.just(np.nan), st.just(np.array([np.nan, 1.0])),
    st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
    st.sets(st.integers(), max_size=3), st.builds(object),
    st.lists(st.text(min_size=1), min_size=1, max_size=3),
    st.just([1.0, "2"]), st.just([(0.0, 1.0, 2.0)]), st.just([[0.1, math.nan]]),
)

#: Anything at all a student could write: numbers, nested lists and tuples, arrays, strings.
ANYTHING = st.recursive(
    st.one_of(st.floats(), st.integers(), st.text(max_size=4), st.none(), st.booleans()),
    lambda inner: st.one_of(st.lists(inner, max_size=4), st.tuples(inner, inner),
                            st.tuples(inner, inner, inner)),
    max_leaves=10,
)


@given(name=st.sampled_from(NAMES), value=NOT_AN_ANSWER)
def test_a_value_of_the_wrong_kind_says_what_was_expected_and_never_raises(name, value):
    (verdict,) = verdicts(EXAM, **{name: value})
    assert verdict.status == "wrong"
    assert verdict.line.startswith(f"✗ {name} expected {ANSWERS[name].form}, in "), verdict.line
    assert "\n" not in verdict.line and "Traceback" not in verdict.line


@settings(max_examples=150)
@given(name=st.sampled_from(NAMES), value=ANYTHING)
def test_any_value_at_all_gets_one_line_and_never_raises(name, value):
    (verdict,) = verdicts(EXAM, **{name: value})
    assert verdict.line.startswith((f"✓ {name} ", f"✗ {name} ", f"… {name} "))
    assert "\n" not in verdict.line
    assert not leaks(verdict.line, name, key_of(EXAM)) or verdict.status == "right"


@pytest.mark.parametrize("value, expected", [
    ("1.75", "a string"), ([1.75], "a list of one item"), ((1.0, 2.0), "a tuple of two items"),
    (math.nan, "NaN"), (None, "None"), (True, "a truth value"),
])
def test_wrong_kinds_are_named_without_their_digits(value, expected):
    (verdict,) = verdicts(EXAM, R1=value)
    assert verdict.line == f"✗ R1 expected a number, in m; got {expected}" or \
        verdict.line.startswith(f"✗ R1 expected a number, in m; got {expected}")
    assert "1.75" not in verdict.line


# --- what is right, and the hints -----------------------------------------------------------


def test_angles_are_compared_modulo_a_full_turn_and_180_is_minus_180():
    key = key_of(EXAM)
    assert statuses(EXAM, singular=[(-180, -180), (0, 360), (180, 0), (0, -180), (720, 0)],
                    q_goal=[53.13 - 360, 270.0, 36.87 + 720]) == {
        "singular": "right", "q_goal": "right"}
    nudged = [key["q_max"][0] + 0.49 - 360, key["q_max"][1] - 0.49 + 720]
    assert statuses(EXAM, q_max=nudged) == {"q_max": "right"}
    # H falls by far more than the precision asked of H* (a unit of its second digit) there
    assert statuses(EXAM, q_max=[key["q_max"][0] + 40, key["q_max"][1]]) == {"q_max": "wrong"}


def test_singular_is_a_set_a_pair_too_many_is_wrong():
    assert statuses(EXAM, singular=[(0, 0), (0, 180), (180, 0), (180, 180), (90, 0)]) == {
        "singular": "wrong"}
    assert statuses(EXAM, singular=[]) == {"singular": "wrong"}


def test_either_goal_solution_is_right_when_the_two_motions_tie():
    # From the stretched arm along x0, a goal on the x0 axis has two mirrored solutions whose
    # motions take the same time.
    data = ExamData(EXAM.lengths_m, (1.75, 0.0, 0.0), (1.5, 0.0, 0.0), EXAM.vmax_deg_s,
                    EXAM.amax_deg_s2)
    solutions = ik_deg(data.lengths_m, data.goal)
    times = [T for T, _ in candidate_times(data)]
    assert len(solutions) == 2 and times[0] == pytest.approx(times[1], abs=1e-12)
    for q in solutions:
        assert statuses(data, q_goal=list(q)) == {"q_goal": "right"}


def test_the_other_goal_solution_is_wrong_and_told_it_is_slower():
    key = key_of(EXAM)
    other = next(q for q in ik_deg(EXAM.lengths_m, EXAM.goal)
                 if np.any(angle_gap_deg(q, key["q_goal"]) > 0.5))
    (verdict,) = verdicts(EXAM, q_goal=list(other))
    assert verdict.status == "wrong" and "faster" in verdict.line


@pytest.mark.parametrize("name, value, words", [
    ("R1", 1.9, ["farthest"]),
    ("R1", 175.0, ["metres"]),
    ("T", 1.75, ["slower candidate"]),
    ("T", 1.2, ["which joint is the slowest? compare Δ with V²/A"]),
    ("H_max", 0.6, ["check your formula"]),
    ("T", 1500.0, ["seconds"]),
    ("H_max", 0.7955370837652548**2, ["square root"]),
    ("q_max", list(np.radians([84.2373, 14.1721])), ["degrees"]),
    ("q_max", [84.2373, 14.1721, 0.0], ["does not depend on q1"]),
    ("singular", [(0, 0), (0, math.pi), (math.pi, 0), (math.pi, math.pi)], ["degrees"]),
    ("singular", [(0, 0), (0, 180), (180, 0)], ["missing"]),
    ("secondary", [(0.0, 1.25)], ["no piece around the base"]),
    ("secondary", [(1.25, 0.75)], ["lo ≤ hi"]),
    ("q_goal", [53.13, -90.0, 40.0], ["orientation"]),
])
def test_hints_point_at_the_mistake_without_the_answer(name, value, words):
    (verdict,) = verdicts(EXAM, **{name: value})
    assert verdict.status == "wrong"
    for word in words:
        assert word in verdict.line, verdict.line
    assert not leaks(verdict.line, name, key_of(EXAM)), verdict.line


def test_check_prints_one_line_per_answer_in_the_order_given(capsys):
    check(EXAM, T=..., r1=0.25, secondary="0.75..1.25")
    lines = capsys.readouterr().out.splitlines()
    assert [line.split()[:2] for line in lines] == [["…", "T"], ["✓", "r1"], ["✗", "secondary"]]
    assert lines[0] == "… T not answered yet"


def test_an_unknown_answer_name_is_a_type_error_naming_the_names():
    with pytest.raises(TypeError, match="unknown answer name 'r2'.*r1, R1, secondary"):
        verdicts(EXAM, r2=1.0)


def test_the_readmes_example_is_what_the_checker_prints():
    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text()
    example = re.search(r"For the exam's own numbers, `r1 = 0.25` and `R1 = 2` with `T` not "
                        r"answered yet print\s+```text\n(.*?)```", readme, re.DOTALL)
    assert example, "the README's example of a check cell's output"
    lines = [v.line for v in verdicts(EXAM, r1=0.25, R1=2, T=...)]
    assert example.group(1).splitlines() == lines


@pytest.mark.parametrize("name, below, above", [("T", 1.2, 1.9), ("H_max", 0.5, 0.9),
                                                ("R1", 1.5, 2.0), ("r1", 0.1, 0.4)])
def test_a_hint_does_not_say_which_way_the_answer_lies(name, below, above):
    # "too small" / "too large" would let a student find the answer by bisection
    (low,), (high,) = verdicts(EXAM, **{name: below}), verdicts(EXAM, **{name: above})
    assert low.status == high.status == "wrong"
    assert low.line == high.line
