"""Every input at the edges gets the exact answer or a clear error: far poses, extreme bounds,
extreme length ratios, a free q1, huge durations, arguments of the wrong kind.

Each reproducer of the review is here, next to its family under hypothesis. Truth: exact
arithmetic (mpmath at 50 digits), the exam's formulas written out again (tests/support/arms.py),
brute-force searches.
"""

from __future__ import annotations

import math
import warnings

import mpmath
import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from support.arms import exam_fk

from planar3r import (
    Planar3R,
    Region,
    coordinated_motion,
    min_time_motion,
    min_time_profile,
    plan_rest_to_rest,
    timed_profile,
)
from planar3r.core import kinematics, manipulability, workspace
from planar3r.core.trajectory import case_b_displacement

V_EXAM, A_EXAM = np.radians([90, 120, 60]), np.radians([150, 160, 240])


@pytest.fixture(autouse=True)
def warnings_are_errors():
    """No RuntimeWarning (overflow, invalid value) at any edge: each one is an error here."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


# -- far poses -----------------------------------------------------------------------------------

@pytest.mark.parametrize("x", [1e155, 1e200, 1.7e308, -1e300])
def test_ik_of_a_far_pose_has_no_solution_and_no_overflow(x):
    assert Planar3R(1, 0.5, 0.25).ik(x, 0, 0).shape == (0, 3)
    assert Planar3R(1, 0.5, 0.25).ik(0.5, x, 1.0).shape == (0, 3)


@given(st.floats(1.76, 1e300), st.floats(-math.pi, math.pi), st.floats(-math.pi, math.pi))
def test_ik_of_any_pose_beyond_the_stretched_arm_is_empty(distance, direction, phi):
    x, y = distance * math.cos(direction), distance * math.sin(direction)
    assume(math.hypot(x, y) > 1.75 * (1 + 1e-12))
    assert len(Planar3R(1, 0.5, 0.25).ik(x, y, phi)) == 0


# -- IK round trips at extreme ratios and near the folds ---------------------------------------

ratios = st.floats(1e-6, 1e6)
angles = st.floats(-math.pi, math.pi)


@given(ratios, ratios, angles, angles, angles)
def test_ik_round_trips_to_1e_12_of_the_arms_size_for_length_ratios_up_to_a_million(a, b, q1, q2,
                                                                                   q3):
    lengths, q = (1.0, a, b), (q1, q2, q3)
    arm = Planar3R(*lengths)
    pose = exam_fk(*lengths, q)  # the exam's formulas, written out again
    solutions = arm.ik(*pose)
    size = sum(lengths)
    assert len(solutions) >= 1
    for s in solutions:
        back = exam_fk(*lengths, s)
        assert np.hypot(*(back[:2] - pose[:2])) <= 1e-12 * size
        assert abs(math.remainder(back[2] - pose[2], 2 * math.pi)) <= 1e-12 * max(1, size / b)


def test_ik_at_the_extreme_ratio_of_the_review_finds_the_configuration():
    arm = Planar3R(1, 1e-9, 70368)
    q = arm.ik(*arm.fk([1.0, 0.0, 0.0]))
    assert len(q) == 1 and abs(q[0, 0] - 1.0) < 1e-9
    assert np.abs(arm.fk(q[0])[:2] - arm.fk([1, 0, 0])[:2]).max() <= 1e-12 * 70369


@pytest.mark.parametrize("gap", [1e-3, 1e-5, 1e-7, 1e-9, 1e-11])
def test_ik_near_the_fold_with_equal_links_gives_two_precise_solutions(gap):
    # l1 = l2: the wrist 2 l sin(gap / 2) ~ gap m from the base, q2 = pi - gap.
    arm = Planar3R(1, 1, 0.5)
    q = np.array([0.3, np.pi - gap, 0.2])
    solutions = arm.ik(*arm.fk(q))
    assert len(solutions) == 2
    for s in solutions:
        assert np.abs(exam_fk(1, 1, 0.5, s)[:2] - exam_fk(1, 1, 0.5, q)[:2]).max() < 1e-14
    assert np.isclose(np.abs(solutions[:, 1]), np.pi - gap, atol=1e-13 / gap ** 0).all()


# -- extreme bounds, huge durations ------------------------------------------------------------

bounds = st.floats(1e-300, 1e300)


@given(st.floats(0, math.pi), bounds, bounds)
def test_min_time_profile_is_finite_and_exact_for_any_positive_bounds(delta, V, A):
    p = min_time_profile(delta, V, A)
    assert all(math.isfinite(v) for v in (p.T, p.Ts, p.peak_velocity))
    if delta == 0:
        assert p.case == "d" and p.T == 0
        return
    d, v, a = mpmath.mpf(delta), mpmath.mpf(V), mpmath.mpf(A)
    with mpmath.workdps(50):
        exact = d / v + v / a if d >= v * v / a else 2 * mpmath.sqrt(d / a)
        assert abs(mpmath.mpf(p.T) - exact) <= 1e-12 * exact
    assert p.peak_velocity <= V * (1 + 1e-12)


def exact_coast_velocity(delta: float, T: float, A: float) -> mpmath.mpf:
    """The smaller root of v^2 / A - v T + Delta = 0, with enough digits for the difference of
    the two terms of the quadratic formula (50 more than A T^2 / Delta has)."""
    with mpmath.workdps(50 + int(max(0, math.log10(A) + 2 * math.log10(T) - math.log10(delta)))):
        d, t, a = mpmath.mpf(delta), mpmath.mpf(T), mpmath.mpf(A)
        return (a * t - mpmath.sqrt(a * a * t * t - 4 * a * d)) / 2


@pytest.mark.parametrize("delta, T, V, A", [(1, 1e4, 1, 1e6), (1, 1e9, 1, 1), (1, 1e200, 1, 1),
                                            (1e-12, 1e6, 1e3, 1e3), (3, 1e160, 1e-3, 1e-300)])
def test_timed_profiles_keep_their_digits_at_the_reviews_ratios(delta, T, V, A):
    p = timed_profile(delta, T, V, A)
    exact = exact_coast_velocity(delta, T, A)
    assert abs(mpmath.mpf(p.peak_velocity) - exact) <= 1e-13 * exact
    assert p.T == T and p.Ts > 0 and math.isfinite(p.Ts)
    # The profile ends where it should, without a jump at T.
    q, qd, _ = p.sample([T * (1 - 1e-15), T, T * 2])
    assert q[1] == pytest.approx(delta, rel=1e-9) and q[2] == delta and qd[2] == 0


@given(st.floats(1e-6, math.pi), st.floats(1e-3, 1e3), st.floats(1e-3, 1e3),
       st.floats(1.0, 1e12))
def test_timed_profiles_match_exact_arithmetic_at_any_stretch(delta, V, A, stretch):
    fastest = min_time_profile(delta, V, A)
    p = timed_profile(delta, fastest.T * stretch, V, A)
    if p.T > fastest.T * (1 + 1e-12):
        exact = exact_coast_velocity(delta, p.T, A)
        assert abs(mpmath.mpf(p.peak_velocity) - exact) <= 1e-11 * exact
    assert p.peak_velocity <= V * (1 + 1e-12)
    # The area under the velocity is the displacement: v (T - Ts) = Delta.
    assert p.peak_velocity * (p.T - p.Ts) == pytest.approx(delta, rel=1e-9)


def test_a_coordinated_motion_over_a_huge_time_is_finite():
    m = coordinated_motion([0, 0, 0], np.radians([53.13, -90, 36.87]), V_EXAM, A_EXAM, T=1e200)
    assert all(math.isfinite(p.Ts) and p.Ts > 0 for p in m.profiles)
    assert m.within_bounds(V_EXAM, A_EXAM)


def test_v2_over_a_beyond_a_float_is_infinite_not_an_overflow_warning():
    assert case_b_displacement(1e300, 1e-300) == math.inf
    assert min_time_profile(1.0, 1e300, 1e-300).case == "c"


# -- a free q1: the wrist on the base ------------------------------------------------------------

def brute_force_free_start_time(lengths, r_start, q_goal, V, A, n=20001):
    """min over q1 of the uncoordinated time from (q1, pi, phi - q1 - pi), by sampling q1 and
    eqs. (2)-(4) written out (no planar3r)."""
    theta = np.linspace(-np.pi, np.pi, n)
    q_start = np.stack([theta, np.full(n, np.pi), r_start[2] - theta - np.pi], axis=-1)
    delta = np.abs(np.mod(q_goal - q_start + np.pi, 2 * np.pi) - np.pi)
    T = np.where(delta >= V**2 / A, delta / V + V / A, 2 * np.sqrt(delta / A)).max(axis=1)
    return T.min()


def test_a_free_q1_at_the_start_is_minimised_over_its_family():
    # The review's case: l1 = l2, the start's wrist on the base. T was 1.6888 s with q1 = 0.
    arm = Planar3R(1, 1, 0.5)
    r_a, r_b = np.array([0.5, 0, 0]), np.array([1.2, 0.3, np.radians(30)])
    plan = plan_rest_to_rest(arm, r_a, r_b, V_EXAM, A_EXAM)
    assert plan.start_free_q1 and not plan.goal_free_q1
    assert plan.T == pytest.approx(1.0630, abs=5e-5)
    for motion, q_goal in zip(plan.candidates, plan.q_goal_solutions, strict=True):
        brute = brute_force_free_start_time(arm.lengths, r_a, q_goal, V_EXAM, A_EXAM)
        assert brute - 1e-4 <= motion.T <= brute + 1e-12  # never worse than any sampled q1
        assert np.allclose(arm.fk(motion.q_start), r_a, atol=1e-12)


@given(st.floats(0.2, 2.0), st.floats(0.05, 1.0), angles, angles, angles, angles)
def test_free_q1_plans_never_lose_to_any_member_of_the_family(l, l3, phi_a, q1b, q2b, q3b):
    arm = Planar3R(l, l, l3)
    r_a = np.array([l3 * math.cos(phi_a), l3 * math.sin(phi_a), phi_a])  # wrist on the base
    q_goal = np.array([q1b, q2b, q3b])
    r_b = arm.fk(q_goal)
    plan = plan_rest_to_rest(arm, r_a, r_b, V_EXAM, A_EXAM)
    assert plan.start_free_q1
    for motion, qb in zip(plan.candidates, plan.q_goal_solutions, strict=True):
        brute = brute_force_free_start_time(arm.lengths, r_a, qb, V_EXAM, A_EXAM, n=4001)
        assert motion.T <= brute + 1e-9


def test_the_command_line_says_any_q1_and_plans_the_family(tmp_path):
    from planar3r.cli import main
    from planar3r.exam import ExamData
    from planar3r.exam.solution import build_solution, solution_markdown

    data = ExamData((1, 1, 0.5), (0.5, 0, 0), (1.2, 0.3, 30), (90, 120, 60), (150, 160, 240))
    sol = build_solution(data)
    text = solution_markdown(sol)
    assert "r_A: any q1: the wrist is on the base" in text
    assert sol.T == pytest.approx(1.0630, abs=5e-5)
    payload = sol.as_dict()
    assert payload["ik_start_free_q1"] is True and payload["candidates"][0]["free_q1"] == "start"
    assert main(["solve", "--lengths", "1", "1", "0.5", "--start", "0.5", "0", "0", "--goal",
                 "1.2", "0.3", "30", "--json"]) == 0


def test_no_variant_lands_on_a_pose_with_a_free_q1():
    from planar3r.exam.variant import draw_variant

    for seed in range(60):
        plan = draw_variant(seed).plan()
        assert not plan.start_free_q1 and not plan.goal_free_q1


# -- every public entry point validates -------------------------------------------------------

@pytest.mark.parametrize("call, name", [
    (lambda: workspace.secondary_workspace(1, 0.5, -1), "l3"),
    (lambda: workspace.primary_workspace(0, 0.5, 1), "l1"),
    (lambda: workspace.two_link_workspace(1, math.nan), "l2"),
    (lambda: manipulability.manipulability_grid(1, 0.5, 0.25, step=0), "step"),
    (lambda: manipulability.manipulability_grid(1, 0.5, 0.25, step=1e-9), "step"),
    (lambda: manipulability.max_manipulability(math.nan, 0.5, 0.25), "l1"),
    (lambda: manipulability.manipulability(1, 0.5, 0.25, math.nan, 0), "q2"),
    (lambda: kinematics.ik(0, 0.5, 0.25, 1, 0, 0), "l1"),
    (lambda: coordinated_motion([0, 0, 0], [1, 1, 1], V_EXAM, A_EXAM, T=[1]), "T"),
    (lambda: coordinated_motion([0, 0, 0], [1, 1, 1], V_EXAM, A_EXAM, T=1j), "T"),
    (lambda: plan_rest_to_rest("x", [1, 0, 0], [1, 0, 0], V_EXAM, A_EXAM), "arm"),
    (lambda: min_time_motion(np.ones((2, 3)), [0, 0, 0], V_EXAM, A_EXAM), "q_start"),
    (lambda: min_time_motion([0, 0, 0], [1, 1, 1], V_EXAM, A_EXAM).sample(math.nan), "t"),
    (lambda: Region(((0.5, 0.2),)), "annuli"),
    (lambda: Region(((0.0, 1.0), (0.5, 2.0))), "annuli"),
])
def test_public_functions_refuse_bad_input_naming_the_argument(call, name):
    with pytest.raises(ValueError, match=rf"^{name} must"):
        call()
