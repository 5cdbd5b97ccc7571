"""Cartesian rest-to-rest tasks: every pairing of inverse-kinematics solutions is a candidate, the
fastest one is the plan."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given
from support.arms import SEED, configuration, exam_fk, lengths, same_angles

from planar3r import Planar3R, min_time_motion, plan_rest_to_rest

V_EXAM = np.radians([90.0, 120.0, 60.0])
A_EXAM = np.radians([150.0, 160.0, 240.0])


@given(lengths, configuration, configuration)
def test_plan_pairs_every_start_solution_with_every_goal_solution_and_picks_the_fastest(l, qa, qb):
    assume(abs(np.sin(qa[1])) > 1e-3 and abs(np.sin(qb[1])) > 1e-3)
    arm = Planar3R(*l)
    r_start, r_goal = exam_fk(*l, qa), exam_fk(*l, qb)
    plan = plan_rest_to_rest(arm, r_start, r_goal, V_EXAM, A_EXAM)
    assert plan.reachable
    assert len(plan.q_start_solutions) == len(plan.q_goal_solutions) == 2
    assert len(plan.candidates) == 4
    pairs = [(a, b) for a in plan.q_start_solutions for b in plan.q_goal_solutions]  # start-major
    for motion, (a, b) in zip(plan.candidates, pairs, strict=True):
        np.testing.assert_array_equal(motion.q_start, a)
        np.testing.assert_array_equal(motion.q_goal, b)
        assert motion.T == min_time_motion(a, b, V_EXAM, A_EXAM).T
        # every candidate starts at r_start and ends at r_goal, at rest
        q, qd, _ = motion.sample([0.0, motion.T])
        for qk, r in zip(q, (r_start, r_goal), strict=True):
            pose = exam_fk(*l, qk)
            np.testing.assert_allclose(pose[:2], r[:2], atol=1e-9 * sum(l))
            assert same_angles(pose[2], r[2], atol=1e-9)
        np.testing.assert_array_equal(qd, 0.0)
    assert plan.best is min(plan.candidates, key=lambda m: m.T)
    assert plan.T == min(m.T for m in plan.candidates)
    # the configurations we started from are one of the candidates, so the plan is no slower
    assert plan.T <= min_time_motion(qa, qb, V_EXAM, A_EXAM).T * (1 + 1e-9) + 1e-12


def test_plan_of_the_exam_task_has_two_candidates_and_the_fastest_goes_to_q_b_double_prime():
    plan = plan_rest_to_rest(Planar3R(1, 0.5, 0.25), [1.75, 0, 0], [1.25, 0.5, 0], V_EXAM, A_EXAM)
    assert plan.q_start_solutions.shape == (1, 3)
    assert plan.q_goal_solutions.shape == (2, 3)
    assert [round(m.T, 4) for m in plan.candidates] == [1.75, 1.5]
    assert plan.best is plan.candidates[1]
    np.testing.assert_allclose(np.degrees(plan.best.q_goal), [53.1301, -90, 36.8699], atol=1e-4)


def test_plan_with_the_goal_at_the_start_stays_put_choosing_the_first_of_the_tied_candidates():
    # two solutions at the pose: pairing a solution with itself takes no time, with the other not
    arm = Planar3R(1, 0.5, 0.25)
    plan = plan_rest_to_rest(arm, [1.25, 0.5, 0], [1.25, 0.5, 0], V_EXAM, A_EXAM)
    assert [m.T == 0 for m in plan.candidates] == [True, False, False, True]
    assert plan.best is plan.candidates[0] and plan.T == 0.0


@pytest.mark.parametrize(
    ("r_start", "r_goal"),
    [([1.75, 0, 0], [3.0, 0, 0]), ([0.0, 0.1, 0], [1.25, 0.5, 0]), ([5, 5, 0], [-5, 5, 1])],
)
def test_plan_with_a_pose_out_of_reach_has_no_candidate_and_no_time(r_start, r_goal):
    plan = plan_rest_to_rest(Planar3R(1, 0.5, 0.25), r_start, r_goal, V_EXAM, A_EXAM)
    assert not plan.reachable
    assert plan.candidates == ()
    assert plan.best is None
    assert np.isnan(plan.T)


def test_plan_rejects_bad_poses_and_bounds_naming_the_argument():
    arm = Planar3R(1, 0.5, 0.25)
    good = ([1.75, 0, 0], [1.25, 0.5, 0], V_EXAM, A_EXAM)
    cases = [
        (0, [np.nan, 0, 0], r"^r_start must be finite"),
        (1, [1.25, np.inf, 0], r"^r_goal must be finite"),
        (1, [1.25, 0.5], r"^r_goal must have shape \(\.\.\., 3\)"),
        (2, [1.0, 0.0, 1.0], r"^V must be positive finite"),
        (2, [1.0, 1.0], r"^V must hold 3 values"),
        (3, -1.0, r"^A must be positive finite"),
        (3, [1.0, np.nan, 1.0], r"^A must be positive finite"),
    ]
    for position, bad, message in cases:
        args = list(good)
        args[position] = bad
        with pytest.raises(ValueError, match=message):
            plan_rest_to_rest(arm, *args)


def test_plan_between_random_reachable_poses_is_never_slower_than_any_joint_pairing():
    rng = np.random.default_rng(SEED + 40)
    arm = Planar3R(0.8, 0.6, 0.3)
    for _ in range(50):
        qa, qb = rng.uniform(-np.pi, np.pi, size=(2, 3))
        plan = plan_rest_to_rest(arm, arm.fk(qa), arm.fk(qb), V_EXAM, A_EXAM)
        for a in plan.q_start_solutions:
            for b in plan.q_goal_solutions:
                assert plan.T <= min_time_motion(a, b, V_EXAM, A_EXAM).T
