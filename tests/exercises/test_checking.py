"""The checks' behaviour around the mathematics: a stub says it is not written yet, without a
traceback; anything a student's function returns or raises becomes a verdict, never an
exception or a warning; the checks are deterministic; and the edges each ✓ line claims are
among the cases it tries (judged by the package's own answers)."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from planar3r.core.trajectory import min_time_profile
from planar3r.core.workspace import secondary_workspace
from planar3r.exercises import EXERCISES, JACOBIAN, MIN_TIME, SECONDARY
from planar3r.exercises.running import call

NAMES = list(EXERCISES)


def stub_with_ellipsis(*args):
    ...


def stub_raising(*args):
    raise NotImplementedError


@pytest.mark.parametrize("name", NAMES)
def test_a_stub_says_not_written_yet_in_one_line_without_a_traceback(name, capsys):
    EXERCISES[name].check(stub_with_ellipsis)
    EXERCISES[name].check(stub_raising)
    out, err = capsys.readouterr()
    assert out.splitlines() == [
        f"… {name} not written yet (it returns None: replace the ... by your code, and return "
        f"the result)",
        f"… {name} not written yet"]
    assert err == "" and "Traceback" not in out


ODD = ["a string", {"a": 1}, object(), math.nan, complex(1, 2), [1.0, 2.0, 3.0, 4.0],
       np.full((4, 4), np.inf), (None, None), [[1.0, math.nan]], -1]


@pytest.mark.parametrize("name", NAMES)
def test_any_returned_value_is_a_verdict_never_an_exception_or_a_warning(name):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for value in ODD:
            verdict = EXERCISES[name].verdict(lambda *args, value=value: value)
            assert verdict.status == "wrong", (value, verdict.line)
            assert verdict.counterexample is not None
            assert "Traceback" not in verdict.line


def test_an_exception_names_its_type_its_message_the_input_and_the_line_of_the_cell():
    def jacobian(l1, l2, l3, q):
        c2 = np.cos(q[1])
        return np.zeros((2, 3)) / (1 - c2) ** 0 + 1 / int(c2 - 1)   # int(0) at q2 = 0

    line = JACOBIAN.verdict(jacobian).line
    assert "it raised ZeroDivisionError: division by zero" in line
    assert "q = (0°, 0°, 0°)" in line and "Try it: jacobian(" in line
    assert " of its cell: `return np.zeros((2, 3))" in line


def test_what_is_not_a_function_gets_a_verdict():
    assert JACOBIAN.verdict(3.0).line == "✗ jacobian is not a function: it is float"


def test_keyboard_interrupt_still_stops_a_check():
    def jacobian(l1, l2, l3, q):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        JACOBIAN.verdict(jacobian)


def test_call_silences_the_warnings_of_a_student_s_numpy():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        outcome = call(lambda x: np.sqrt(x) / np.zeros(1), -1.0)
    assert outcome.error is None and np.isnan(outcome.value).all()


@pytest.mark.parametrize("name", NAMES)
def test_the_cases_are_drawn_the_same_every_time(name):
    exercise = EXERCISES[name]
    assert exercise.cases == exercise.draw()
    assert 50 <= len(exercise.cases) <= 400, "a few hundred cases at most: the check is fast"


def test_the_secondary_cases_hold_every_shape_the_verdict_claims():
    shapes = {secondary_workspace(*case).describe() for case in SECONDARY.cases}
    assert {"empty", "disk", "annulus", "disk + annulus", "point", "circle"} <= {
        part for shape in shapes for part in shape.split(" + ")} | shapes
    lengths = np.array(SECONDARY.cases)
    l1, l2, l3 = lengths.T
    assert np.any(l1 == l2) and np.any(l3 == np.minimum(l1, l2))
    assert np.any(l3 == np.abs(l1 - l2)) and np.any(l3 > l1 + l2)
    assert np.any((l1 == l2) & (l2 == l3))


def test_the_jacobian_cases_hold_stretched_and_folded_arms_and_angles_beyond_a_turn():
    q = np.array([case[3:] for case in JACOBIAN.cases])
    assert np.any(np.all(q == 0, axis=1))                            # stretched
    assert np.any(np.isclose(np.abs(q[:, 1]), np.pi) & (q[:, 2] == 0))  # folded at joint 2
    assert np.any(np.abs(q) > 2 * np.pi)


def test_the_min_time_cases_hold_every_case_and_ties_of_case_b_of_either_sign():
    cases = [min_time_profile(*c).case for c in MIN_TIME.cases]
    assert {"a", "b", "c", "d"} <= set(cases)
    ties = [c for c, letter in zip(MIN_TIME.cases, cases, strict=True) if letter == "b"]
    assert len(ties) >= 20 and any(c[0] < 0 for c in ties)
    # and the exam's six joint motions are the first cases
    assert [min_time_profile(*c).case for c in MIN_TIME.cases[:6]] == list("dbacba")


def test_the_readme_prints_what_the_check_prints():
    from pathlib import Path

    from support.wrong_solutions import jacobian_first_row_sign

    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text()
    after = readme.split("A `jacobian` whose first row has the wrong sign gets:", 1)[1]
    shown = after.split("```text\n", 1)[1].split("\n```", 1)[0]
    assert shown == JACOBIAN.verdict(jacobian_first_row_sign).line


def test_the_grid_cases_hold_the_exam_s_grid_and_steps_that_put_pi_on_the_grid():
    from planar3r.exercises import GRID_SEARCH, REFINE

    steps = [case[3] for case in GRID_SEARCH.cases]
    assert GRID_SEARCH.cases[0] == (1.0, 0.5, 0.25, 0.02)
    assert any(abs(2 * np.pi / s - round(2 * np.pi / s)) < 1e-9 for s in steps)
    assert any(case[3:5] == (0.0, 0.0) for case in REFINE.cases)    # a singular pair: ties


def test_the_candidate_cases_hold_the_shorter_way_round_a_half_turn_a_full_turn_and_no_motion():
    from planar3r.exercises import CANDIDATES

    displacements = []
    for case in CANDIDATES.cases:
        start = np.array(case[0:3])
        displacements += [np.array(case[3:6]) - start, np.array(case[6:9]) - start]
    d = np.abs(np.array(displacements))
    assert np.any((d > np.pi + 0.1) & (d < 2 * np.pi - 0.1))          # the other way is shorter
    assert np.any(np.isclose(d, np.pi)) and np.any(np.isclose(d, 2 * np.pi))
    assert np.any(np.all(d == 0, axis=1))                            # a goal that is the start
