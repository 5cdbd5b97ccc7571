"""A checker that never turns down a right answer (issue 18): the exam's own answers, the exam's
grid method, every written form of a key's answers, free-q1 goals, degenerate pieces, arms of
any size -- and that refuses complex, negative, NaN, infinite and overflowing values with a line
and no warning. Truth is independent: the exam's printed numbers, eq. (1) on the exam's grid,
eqs. (2)-(4) from the inverse kinematics of the wrist (tests/support/practice_truth.py)."""

from __future__ import annotations

import math
import warnings
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support.arms import exam_H
from support.practice_truth import candidate_times, ik_deg, joint_time, wrap_deg

from planar3r.exam import EXAM, ExamData
from planar3r.exam.variant import draw_variant
from planar3r.practice import answer_key, verdicts

SEEDS = st.integers(min_value=0, max_value=2**40)
V, A = (90, 120, 60), (150, 160, 240)


def one(data: ExamData, name: str, value):
    """The verdict of one answer, asserting that checking it warns of nothing."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        (verdict,) = verdicts(data, **{name: value})
    assert not caught, [str(w.message) for w in caught]
    return verdict


def status(data: ExamData, name: str, value) -> str:
    return one(data, name, value).status


def exam_grid_best(lengths) -> tuple[float, tuple[float, float]]:
    """The exam's method: eq. (1) on the grid q = -pi:0.02:pi (Matlab's colon), its best point
    in deg."""
    q = np.arange(-np.pi, np.pi + 1e-12, 0.02)
    H = exam_H(*lengths, q[:, None], q[None, :])
    i, j = np.unravel_index(np.argmax(H), H.shape)
    return float(H[i, j]), (math.degrees(q[i]), math.degrees(q[j]))


# --- the exam's own answers -------------------------------------------------------------------


def test_the_exams_own_answers_are_right():
    for name, value in {"r1": 0.25, "R1": 1.75, "secondary": [(0.75, 1.25)],
                        "singular": [(0, 0), (0, 180), (180, 0), (180, 180)],
                        "H_max": 0.79, "q_max": (84.8, 13.7), "T": 1.5,
                        "q_goal": (53.13, -90, 36.87)}.items():
        assert status(EXAM, name, value) == "right", (name, value)
    assert status(EXAM, "q_max", (-84.8, -13.7)) == "right"


def test_the_exams_maximiser_in_radians_is_told_to_be_in_degrees():
    verdict = one(EXAM, "q_max", (1.48, 0.24))
    assert verdict.status == "wrong" and "degrees, please" in verdict.message


def test_h_max_is_right_to_two_digits_rounded_or_cut_and_too_few_digits_get_a_precision_hint():
    # H* = 0.79554: two significant digits, rounded (0.80) or cut (0.79), are right, and so
    # is H* to more digits; 0.8 gives right digits, too few; a wrong second digit is wrong
    for value in (0.79, Decimal("0.80"), 0.796, 0.7955, 0.79554, 0.7955370837652548):
        assert status(EXAM, "H_max", value) == "right", value
    for value in (0.8, 0.7):
        verdict = one(EXAM, "H_max", value)
        assert verdict.status == "wrong", value
        assert "too few" in verdict.message and "formula" not in verdict.message, verdict
    for value in (0.77, 0.78, 0.81, 0.88, 0.7849, 0.5, 0.9):
        verdict = one(EXAM, "H_max", value)
        assert verdict.status == "wrong", value
        assert "too few" not in verdict.message and "formula" in verdict.message, verdict


@pytest.mark.parametrize("seed, h_star, right, wrong, too_few", [
    (7, 0.8202, [0.82, Decimal("0.820"), 0.8195, 0.8202], [0.83, 0.81, 0.829], [0.8]),
    (47, 1.0011, [Decimal("1.0"), 1.001, 0.9995], [1.1, 0.99], [1]),
    (1, 1.2373, [1.2, 1.24, 1.237], [1.3, 1.25, 1.1], [1]),
    (2027, 0.4920, [0.49, Decimal("0.490"), 0.492], [0.41, 0.5002, Decimal("0.50"), 0.48],
     [0.5, 0.4]),
])
def test_the_issues_h_max_reproducers_a_wrong_second_digit_never_passes(seed, h_star, right,
                                                                        wrong, too_few):
    data = draw_variant(seed)
    assert answer_key(data).H_max == pytest.approx(h_star, abs=5e-5)
    for value in right:
        assert status(data, "H_max", value) == "right", value
    for value in wrong:
        verdict = one(data, "H_max", value)
        assert verdict.status == "wrong" and "too few" not in verdict.message, (value, verdict)
    for value in too_few:
        verdict = one(data, "H_max", value)
        assert verdict.status == "wrong" and "too few" in verdict.message, (value, verdict)
    verdict = one(data, "H_max", round(h_star * 1.3857, 4))  # five digits, far off: wrong
    assert verdict.status == "wrong" and "too few" not in verdict.message


def test_the_question_states_the_precision_it_wants():
    from planar3r.practice import ANSWERS, QUESTIONS

    question = next(q for q in QUESTIONS if "H_max" in q.names)
    assert "two significant digits" in question.text
    assert "two significant digits" in ANSWERS["H_max"].comment


# --- the exam's grid method, and every written form, over many variants -----------------------


@settings(max_examples=30, deadline=None)
@given(seed=SEEDS)
def test_the_exams_grid_method_is_right_for_any_variant(seed):
    data = draw_variant(seed)
    h, q = exam_grid_best(data.lengths_m)
    assert status(data, "q_max", q) == "right", (q, answer_key(data).q_max)
    assert status(data, "q_max", (-q[0], -q[1])) == "right"
    assert status(data, "H_max", Decimal(f"{h:#.2g}")) == "right"  # '0.80': its digits
    assert status(data, "H_max", h) == "right"


def test_seed_7_whose_grid_point_is_more_than_half_a_degree_from_the_maximiser():
    data = draw_variant(7)
    _, q = exam_grid_best(data.lengths_m)
    exact = answer_key(data).q_max
    assert status(data, "q_max", q) == "right", (q, exact)


def written_forms(key: dict) -> dict[str, tuple[str, object]]:
    """Every answer of the key as a careful student may write it."""
    def two_digits(x: float, rounding: str) -> Decimal:  # as written: '0.80', not 0.8
        exact = Decimal(repr(x))
        return exact.quantize(Decimal(1).scaleb(exact.adjusted() - 1), rounding=rounding)

    h = key["H_max"]
    secondary = [tuple(p) for p in key["secondary"]]
    forms = {
        "lengths to the millimetre": [("r1", round(key["r1"], 3)), ("R1", round(key["R1"], 3)),
                                      ("secondary", [(round(a, 3), round(b, 3))
                                                     for a, b in secondary])],
        "arrays": [("secondary", np.array(key["secondary"]).reshape(-1, 2)),
                   ("singular", np.array(key["singular"])), ("q_max", np.array(key["q_max"])),
                   ("q_goal", np.array(key["q_goal"])), ("R1", np.float32(key["R1"]))],
        "H to two digits, rounded and truncated": [("H_max", two_digits(h, ROUND_HALF_UP)),
                                                   ("H_max", two_digits(h, ROUND_DOWN))],
        "angles to a tenth of a degree": [("q_max", [round(v, 1) for v in key["q_max"]]),
                                          ("q_goal", [round(v, 1) for v in key["q_goal"]]),
                                          ("singular", [[round(v, 1) for v in p]
                                                        for p in key["singular"]])],
        "T to the millisecond": [("T", round(key["T"], 3))],
        "intervals backwards by round-off": [("secondary", [(b + 1e-15 * (1 + b), b)
                                                            if b - a < 1e-9 else (a, b)
                                                            for a, b in secondary])],
        "intervals in another order, one split in two": [
            ("secondary", list(reversed(secondary))
             + [((a + b) / 2, b) for a, b in secondary[:1]])],
        "ints and tuples": [("singular", [tuple(int(v) for v in p) for p in key["singular"]])],
    }
    return {f"{case} / {name}": (name, value) for case, pairs in forms.items()
            for name, value in pairs}


@settings(max_examples=40, deadline=None)
@given(seed=SEEDS)
def test_every_written_form_of_a_variants_key_is_right(seed):
    data = draw_variant(seed)
    key = answer_key(data).as_json()
    for case, (name, value) in written_forms(key).items():
        assert status(data, name, value) == "right", case


@settings(max_examples=25, deadline=None)
@given(seed=SEEDS)
def test_a_variants_key_in_radians_is_told_to_be_in_degrees(seed):
    data = draw_variant(seed)
    key = answer_key(data).as_json()
    for name in ("q_max", "q_goal"):
        verdict = one(data, name, np.radians(key[name]))
        assert verdict.status == "wrong" and "degrees, please" in verdict.message, name


# --- round-off in intervals, point and circle pieces ---------------------------------------------


def test_an_interval_typed_from_the_sheets_formulas_with_lo_a_few_ulps_above_hi_is_right():
    # l1 = 1, l2 = 0.5, l3 = 0.5: the annulus piece is the circle rho = 1 (l3 + |l1 - l2| =
    # l1 + l2 - l3), the disk piece the base point (l3 = |l1 - l2|)
    data = ExamData((1, 0.5, 0.5), (2, 0, 0), (1.2, 0.3, 30), V, A)
    l1, l2, l3 = 1.0, 0.5, 0.5
    typed = [(0, min(l3 - abs(l1 - l2), l1 + l2 - l3)), (l3 + (l1 - l2), l1 + l2 - l3)]
    for value in (typed, [(0, 0), (1, 1)], [0.0, (1.0,)], [[0], [1]], [0, 1], [1, 0],
                  np.array([0.0, 1.0]), [(1.0000000000000002, 1.0), 0],
                  [(0.0, 0.0), (0.9995, 1.0004)]):
        assert status(data, "secondary", value) == "right", value
    # (0, 1) in parentheses, alone or in a list, is the interval from 0 to 1
    for value in ([(0, 1)], (0, 1), [1], [(0, 0)], [(0.9, 1.1), (0, 0)]):
        assert status(data, "secondary", value) == "wrong", value


def test_pieces_within_a_millimetre_of_the_base_never_crash_the_checker():
    data = ExamData((1, 0.9998, 0.0006), (1.9998, 0, 0), (1, 1, 0), V, A)
    for value in ([(0, 0)], [], [(0, 0.0004), (0.0008, 1.9992)], [(0, 1.9992)], [0], 0):
        verdict = one(data, "secondary", value)
        assert verdict.status in ("right", "wrong")
    # pieces closer than the tolerance are one piece to a student's pencil
    assert status(data, "secondary", [(0, 1.9992)]) == "right"
    assert status(data, "secondary", [(0, 0.0004), (0.0008, 1.9992)]) == "right"


# --- a free q1 ---------------------------------------------------------------------------------


def test_with_a_free_q1_every_goal_configuration_reached_in_the_minimum_time_is_right():
    data = ExamData((1, 1, 0.5), (1.2, 0.3, 30), (0.5, 0, 0), V, A)
    key = answer_key(data).as_json()
    q_goal = (-102.1649, 180, -77.8351)
    # its time, from eqs. (2)-(4): the fastest over the start's solutions, joints independent
    times = [max(joint_time(d, v, a) for d, v, a in zip(
        wrap_deg(np.array(q_goal) - qa), data.vmax_deg_s, data.amax_deg_s2, strict=True))
        for qa in ik_deg(data.lengths_m, data.start)]
    assert min(times) == pytest.approx(1.0630, abs=1e-4) == pytest.approx(key["T"], abs=1e-4)
    assert status(data, "q_goal", q_goal) == "right"
    assert status(data, "q_goal", key["q_goal"]) == "right"
    # another member of the family, slower
    slower = (q_goal[0] + 40, 180, wrap_deg(data.goal[2] - (q_goal[0] + 40) - 180))
    assert status(data, "q_goal", slower) == "wrong"


# --- tolerances relative to the arm's size --------------------------------------------------------


@pytest.mark.parametrize("scale", [1e-3, 1e3, 1e-5])
def test_an_arm_of_any_size_is_judged_as_the_exams(scale):
    data = ExamData(tuple(v * scale for v in EXAM.lengths_m),
                    (EXAM.start[0] * scale, EXAM.start[1] * scale, EXAM.start[2]),
                    (EXAM.goal[0] * scale, EXAM.goal[1] * scale, EXAM.goal[2]), V, A)
    right = {"r1": 0.25 * scale, "R1": 1.75 * scale, "secondary": [(0.75 * scale, 1.25 * scale)],
             "H_max": 0.79 * scale**2, "q_max": (84.8, 13.7), "T": 1.5,
             "q_goal": (53.13, -90, 36.87)}
    for name, value in right.items():
        assert status(data, name, value) == "right", name
    assert status(data, "H_max", 0.0) == "wrong"
    assert status(data, "r1", 0.0) == "wrong"
    assert status(data, "R1", 1.75 * scale * 1.01) == "wrong"


# --- refused, with a line and no warning ------------------------------------------------------


@pytest.mark.parametrize("name, value, words", [
    ("r1", np.complex128(0.25 + 3j), "complex"),
    ("r1", 0.25 + 3j, "complex"),
    ("q_max", [np.complex128(84.8), 13.7], "complex"),
    ("H_max", float("nan"), "NaN"),
    ("T", float("inf"), "infinite"),
    ("R1", 10**400, "too large"),
    ("q_goal", [10**400, 0, 0], "too large"),
    ("secondary", [(0.75, float("nan"))], "NaN"),
])
def test_values_of_the_wrong_kind_are_refused_with_a_line_and_no_warning(name, value, words):
    verdict = one(EXAM, name, value)
    assert verdict.status == "wrong" and words in verdict.message, verdict


def test_a_negative_radius_is_wrong_even_where_the_truth_is_zero():
    data = ExamData((1, 1, 0.5), (1.2, 0.3, 30), (0.5, 0, 0), V, A)  # r1 = 0
    assert answer_key(data).r1 == 0
    assert status(data, "r1", 0.0) == "right"
    verdict = one(data, "r1", -0.0005)
    assert verdict.status == "wrong" and "never negative" in verdict.message
    assert status(data, "r1", -1e-17) == "right"  # round-off of l1 - l2, not a sign
    assert status(EXAM, "secondary", [(-0.0005, 1.25)]) == "wrong"
    assert status(EXAM, "H_max", -0.7955) == "wrong" and status(EXAM, "T", -1.5) == "wrong"


def test_a_list_of_100000_pairs_is_answered():
    singular = [(0, 0), (0, 180), (180, 0), (180, 180)] * 25_000
    assert status(EXAM, "singular", singular) == "right"
    assert status(EXAM, "singular", singular + [(90, 0)]) == "wrong"
    lo = np.linspace(0.75, 1.25, 100_000)
    pieces = list(zip(lo, np.minimum(lo + 1e-4, 1.25), strict=True))
    assert status(EXAM, "secondary", pieces) == "right"
    assert status(EXAM, "secondary", np.array(pieces) * 100) == "wrong"
    # the candidates' times as independent truth that both are reachable goals of the exam
    assert len(candidate_times(EXAM)) == 2
