"""Practice verdicts that mean what they say (issue 27, point 4), against independent truth: eq. (1)
of the exam written out (support.arms.exam_H), the exam's grid method run on shifted grids, and
the curvature of H at its maximum by finite differences.

``q_max`` is right where H is within what the best point of a grid of the exam's step can miss
for that arm -- not within a fixed 0.01 m²: the exam's grid answer and every shifted grid's best
point pass, a point where H falls by more than any such grid can miss does not (the issue's
(94.1°, −5.5°) and (75°, 25°) for the exam's arm). ``secondary`` pieces are read as written."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support.arms import exam_H

from planar3r.exam import EXAM, ExamData
from planar3r.exam.variant import draw_variant
from planar3r.practice import answer_key, verdicts
from planar3r.practice.grading import grade_notebook

STEP = 0.02  # the exam's grid step, rad


def status(data: ExamData, name: str, value) -> str:
    (verdict,) = verdicts(data, **{name: value})
    return verdict.status


def shifted_grid_best(lengths, shift) -> tuple[float, np.ndarray]:
    """The exam's method on the grid ``-pi + shift + k 0.02`` (k = 0..314, each axis): its best
    H and where, in deg."""
    k = np.arange(315) * STEP - np.pi
    q2, q3 = k + shift[0], k + shift[1]
    H = exam_H(*lengths, q2[:, None], q3[None, :])
    i, j = np.unravel_index(np.argmax(H), H.shape)
    return float(H[i, j]), np.degrees([q2[i], q3[j]])


def maximum_by_newton(lengths) -> tuple[float, np.ndarray, np.ndarray]:
    """H*, its maximiser (rad) and the Hessian of H there: the best point of a fine grid, then
    Newton's method on finite differences of eq. (1)."""
    q = np.linspace(-np.pi, np.pi, 721)
    H = exam_H(*lengths, q[:, None], q[None, :])
    i, j = np.unravel_index(np.argmax(H), H.shape)
    x = np.array([q[i], q[j]])
    h = 1e-4

    def f(p):
        return float(exam_H(*lengths, p[0], p[1]))

    def derivatives(p):
        e = np.eye(2) * h
        g = np.array([(f(p + e[k]) - f(p - e[k])) / (2 * h) for k in range(2)])
        hess = np.array([[(f(p + e[a] + e[b]) - f(p + e[a] - e[b]) - f(p - e[a] + e[b])
                           + f(p - e[a] - e[b])) / (4 * h * h) for b in range(2)]
                         for a in range(2)])
        return g, hess

    for _ in range(20):
        g, hess = derivatives(x)
        x = x - np.linalg.solve(hess, g)
    return f(x), x, derivatives(x)[1]


def point_below(lengths, q_star, direction, drop) -> np.ndarray:
    """A point (deg) on the ray from the maximiser ``q_star`` (rad) along ``direction`` where H
    is H* minus ``drop``, by bisection on eq. (1)."""
    h_star = float(exam_H(*lengths, *q_star))
    lo, hi = 0.0, 1.0
    for _ in range(60):
        mid = (lo + hi) / 2
        if exam_H(*lengths, *(q_star + mid * direction)) > h_star - drop:
            lo = mid
        else:
            hi = mid
    return np.degrees(q_star + hi * direction)


# --- q_max ------------------------------------------------------------------------------------


def test_the_issues_q_max_reproducers_for_the_exams_arm():
    _, grid_q = shifted_grid_best(EXAM.lengths_m, (0.0, 0.0))  # the exam's own grid
    for q in [(84.8, 13.7), (-84.8, -13.7), tuple(grid_q), (84.2373, 14.1721)]:
        assert status(EXAM, "q_max", q) == "right", q
    # 22 deg from the maximiser, H = 0.7857 (within 0.01 of H* = 0.7955): not a maximiser
    for q in [(94.1, -5.5), (75.0, 25.0), (-94.1, 5.5)]:
        assert status(EXAM, "q_max", q) == "wrong", q


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**40), s2=st.floats(0, STEP, exclude_max=True),
       s3=st.floats(0, STEP, exclude_max=True))
def test_the_best_point_of_any_shifted_grid_of_the_exams_step_is_right(seed, s2, s3):
    data = draw_variant(seed)
    _, q = shifted_grid_best(data.lengths_m, (s2, s3))
    assert status(data, "q_max", tuple(q)) == "right", (seed, q)
    assert status(data, "q_max", (-q[0], -q[1])) == "right", (seed, q)  # the other maximiser


@pytest.mark.parametrize("seed", [None, 0, 1, 7, 47, 2027, 139, 31])
def test_q_max_is_judged_on_what_a_grid_of_the_exams_step_can_miss_for_that_arm(seed):
    data = EXAM if seed is None else draw_variant(seed)
    lengths = data.lengths_m
    h_star, q_star, hessian = maximum_by_newton(lengths)
    k_min, k_max = np.linalg.eigvalsh(-hessian)
    # every point of the plane is within half a cell's diagonal (step / sqrt 2) of a grid point,
    # so the best point of any grid misses H* by at most k_max step² / 4 (to third order); and
    # some placement (the maximiser at a cell's centre) makes it miss by at least k_min step² / 4
    most, least = k_max * STEP**2 / 4, k_min * STEP**2 / 4
    for k, direction in enumerate(np.linalg.eigh(-hessian)[1].T):
        for sign in (1, -1):
            far = point_below(lengths, q_star, sign * direction, 2 * most)
            assert status(data, "q_max", tuple(far)) == "wrong", (k, far)
            near = point_below(lengths, q_star, sign * direction, 0.5 * least)
            assert status(data, "q_max", tuple(near)) == "right", (k, near)
    # not the fixed 0.01 m² of before: H* - 0.005 is far from a maximiser for every arm here
    for direction in ((1.0, 0.0), (0.0, 1.0), (1.0, -1.0)):
        q = point_below(lengths, q_star, np.array(direction) / np.hypot(*direction), 0.005)
        assert status(data, "q_max", tuple(q)) == "wrong", q


def test_q_max_graded_from_the_key_is_judged_alike():
    # grading takes the maximiser from key.csv instead of computing it again
    import nbformat

    data = draw_variant(7)
    key = answer_key(data).as_json()
    _, grid_q = shifted_grid_best(data.lengths_m, (0.011, 0.003))
    for q, mark in [(grid_q, "right"), (grid_q + 20.0, "wrong")]:
        nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(
            f"q_max = ({q[0]!r}, {q[1]!r})", metadata={"tags": ["answer"]})])
        row = grade_notebook(nbformat.writes(nb).encode(), "s1", data, key)
        assert row.marks["q_max"] == mark, (q, row)


# --- secondary: pieces as written ---------------------------------------------------------------


def test_thin_pieces_written_just_r_are_read_as_written_and_a_bare_pair_as_one_interval():
    # l3 = |l1 - l2| and l1 + l2 - l3 = l3 + |l1 - l2|: the base point and the circle rho = 1
    data = ExamData((1, 0.5, 0.5), (2, 0, 0), (1.2, 0.3, 30), (90, 120, 60), (150, 160, 240))
    assert status(data, "secondary", [0, 1]) == "right"
    assert status(data, "secondary", (0, 1)) == "wrong"  # (lo, hi): the interval [0, 1]
    (verdict,) = verdicts(data, secondary=[0.25, 1])
    assert "pieces of zero width" in verdict.message  # says how the list was read
    # the exam's annulus: (0.75, 1.25) and [(0.75, 1.25)] are the interval, [0.75, 1.25] two
    # circles
    assert status(EXAM, "secondary", (0.75, 1.25)) == "right"
    assert status(EXAM, "secondary", [(0.75, 1.25)]) == "right"
    (verdict,) = verdicts(EXAM, secondary=[0.75, 1.25])
    assert verdict.status == "wrong" and "an interval is written (lo, hi)" in verdict.message


def test_the_grader_reads_thin_pieces_as_the_checker_does():
    import nbformat

    data = ExamData((1, 0.5, 0.5), (2, 0, 0), (1.2, 0.3, 30), (90, 120, 60), (150, 160, 240))
    for source, mark in [("secondary = [0, 1]", "right"), ("secondary = (0, 1)", "wrong"),
                         ("secondary = [(0, 0), (1, 1)]", "right")]:
        nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(
            source, metadata={"tags": ["answer"]})])
        row = grade_notebook(nbformat.writes(nb).encode(), "s1", data)
        assert row.marks["secondary"] == mark, (source, row)
    # what a check cell records is the pieces as it read them ([lo, hi] pairs): JSON has no
    # tuples, so [0.75, 1.25] and (0.75, 1.25) would otherwise be recorded alike
    from planar3r.practice.checking import recorded_value

    assert recorded_value("secondary", (0.75, 1.25)) == [[0.75, 1.25]]
    assert recorded_value("secondary", [0.75, 1.25]) == [[0.75, 0.75], [1.25, 1.25]]
    assert math.isclose(recorded_value("r1", 0.25), 0.25)


@pytest.mark.parametrize("seed", [None, 7, 1, 2027])
def test_what_the_grid_can_miss_is_its_worst_over_placements_by_brute_force(seed):
    # eq. (1) on the grid points around the maximiser, the grid placed on a 60 x 60 set of
    # offsets within a cell: the checker's figure bounds every one, and is no looser than
    # the sampling's few per cent
    from planar3r.practice.key import grid_miss

    data = EXAM if seed is None else draw_variant(seed)
    h_star, q_star, _ = maximum_by_newton(data.lengths_m)
    u = (np.arange(60) + 0.5) / 60
    n = np.arange(-6, 7)
    offsets = STEP * (u[:, None] + n[None, :])  # (60 placements, 13 grid points) per axis
    H = exam_H(*data.lengths_m, q_star[0] + offsets[:, None, :, None],
               q_star[1] + offsets[None, :, None, :])
    worst = float((h_star - H.max(axis=(2, 3))).max())
    figure = grid_miss(data, tuple(np.degrees(q_star)), h_star)
    assert worst <= figure <= 1.05 * worst, (worst, figure)
