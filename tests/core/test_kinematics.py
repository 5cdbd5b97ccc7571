"""Direct kinematics, Jacobian and inverse kinematics, checked against the exam's formulas,
finite differences and round trips -- never against the code under test itself."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, example, given
from hypothesis import strategies as st
from support.arms import (
    NAMED_LENGTHS,
    SEED,
    angle,
    angle_difference,
    configuration,
    exam_fk,
    exam_jacobian,
    lengths,
    random_lengths,
    same_angles,
)

from planar3r import Planar3R
from planar3r.core import kinematics

# --------------------------------------------------------------------------- direct kinematics


def test_fk_matches_the_exam_direct_kinematics_for_random_lengths_and_configurations():
    rng = np.random.default_rng(SEED)
    for l1, l2, l3 in random_lengths(rng, 50):
        q = rng.uniform(-3 * np.pi, 3 * np.pi, size=(200, 3))
        pose = kinematics.fk(l1, l2, l3, q)
        truth = exam_fk(l1, l2, l3, q)
        np.testing.assert_allclose(pose[:, :2], truth[:, :2], rtol=0, atol=1e-13 * (l1 + l2 + l3))
        assert same_angles(pose[:, 2], truth[:, 2], atol=1e-12)


def test_fk_orientation_is_wrapped_to_minus_pi_exclusive_pi_inclusive():
    q = np.array([[np.pi, 0, 0], [-np.pi, 0, 0], [3, 1, 1], [-2, -1, -1], [0, 0, 0]])
    phi = kinematics.fk(1, 0.5, 0.25, q)[:, 2]
    assert np.all((phi > -np.pi) & (phi <= np.pi))
    assert phi[1] == pytest.approx(np.pi)  # -pi is reported as +pi
    assert same_angles(phi, q.sum(axis=1), atol=1e-12)


def test_fk_broadcasts_over_any_leading_axes():
    rng = np.random.default_rng(SEED + 1)
    q = rng.uniform(-np.pi, np.pi, size=(4, 5, 3))
    pose = kinematics.fk(1, 0.5, 0.25, q)
    assert pose.shape == (4, 5, 3)
    one_by_one = np.array([[kinematics.fk(1, 0.5, 0.25, q[i, j]) for j in range(5)]
                           for i in range(4)])
    np.testing.assert_allclose(pose, one_by_one, rtol=0, atol=1e-15)
    np.testing.assert_allclose(Planar3R(1, 0.5, 0.25).fk(q), one_by_one, rtol=0, atol=1e-15)


def test_joint_positions_are_links_of_the_given_lengths_ending_at_the_end_effector():
    rng = np.random.default_rng(SEED + 2)
    l1, l2, l3 = 0.8, 0.3, 1.1
    q = rng.uniform(-np.pi, np.pi, size=(3, 7, 3))
    points = kinematics.joint_positions(l1, l2, l3, q)
    assert points.shape == (3, 7, 4, 2)
    np.testing.assert_array_equal(points[..., 0, :], 0.0)
    links = np.linalg.norm(np.diff(points, axis=-2), axis=-1)
    np.testing.assert_allclose(links, np.broadcast_to([l1, l2, l3], links.shape), atol=1e-14)
    np.testing.assert_allclose(points[..., 3, :], exam_fk(l1, l2, l3, q)[..., :2], atol=1e-14)
    # the first link points along q1, the second along q1 + q2 (DH convention of the exam)
    elbow_direction = np.arctan2(points[..., 1, 1], points[..., 1, 0])
    assert same_angles(elbow_direction, q[..., 0], atol=1e-12)


# --------------------------------------------------------------------------- Jacobian


def test_jacobian_matches_central_finite_differences_of_fk():
    rng = np.random.default_rng(SEED + 3)
    step = 1e-6
    for l1, l2, l3 in random_lengths(rng, 40):
        q = rng.uniform(-np.pi, np.pi, size=(100, 3))
        J = kinematics.jacobian(l1, l2, l3, q)
        assert J.shape == (100, 2, 3)
        for i in range(3):
            e = np.zeros(3)
            e[i] = step
            column = (exam_fk(l1, l2, l3, q + e)[:, :2] - exam_fk(l1, l2, l3, q - e)[:, :2])
            column /= 2 * step
            # central differences: truncation ~ L step^2, round-off ~ L eps / step
            np.testing.assert_allclose(J[:, :, i], column, rtol=0, atol=1e-8 * (l1 + l2 + l3))


def test_jacobian_is_the_exam_matrix_entry_by_entry_and_broadcasts():
    rng = np.random.default_rng(SEED + 4)
    q = rng.uniform(-np.pi, np.pi, size=(6, 2, 3))
    J = Planar3R(1.3, 0.2, 0.9).jacobian(q)
    assert J.shape == (6, 2, 2, 3)
    np.testing.assert_allclose(J, exam_jacobian(1.3, 0.2, 0.9, q), rtol=0, atol=1e-14)


def test_jacobian_in_the_frame_of_link_1_does_not_depend_on_q1():
    # footnote 1 of the exam: R1(q1)^T J(q) = 1J(q2, q3)
    rng = np.random.default_rng(SEED + 5)
    q23 = rng.uniform(-np.pi, np.pi, size=(50, 2))
    reference = None
    for q1 in np.linspace(-np.pi, np.pi, 9):
        q = np.column_stack([np.full(len(q23), q1), q23])
        c, s = np.cos(q1), np.sin(q1)
        R1 = np.array([[c, -s], [s, c]])
        J1 = R1.T @ kinematics.jacobian(1, 0.5, 0.25, q)
        if reference is None:
            reference = J1
        np.testing.assert_allclose(J1, reference, rtol=0, atol=1e-14)


# --------------------------------------------------------------------------- inverse kinematics


@given(lengths, configuration)
@example((1.0, 0.5, 0.25), (0.0, np.pi / 2, -np.pi / 2))
@example((1.0, 0.5, 0.25), (2 * np.arctan(0.5), -np.pi / 2, np.pi / 2 - 2 * np.arctan(0.5)))
@example((0.3, 0.4, 1.0), (2.0, 1.0, -2.5))
@example((0.0732, 0.3417, 1.25), (np.pi - 2e-16, -0.75, 0.0))  # once gave -pi (round-off)
def test_ik_of_fk_returns_the_pose_and_includes_the_original_configuration(l, q):
    l1, l2, l3 = l
    # away from the sub-arm's singularities (q2 = 0 or pi: tested separately below), where the
    # inverse kinematics is well conditioned
    assume(abs(np.sin(q[1])) > 1e-3)
    pose = exam_fk(l1, l2, l3, q)
    solutions = kinematics.ik(l1, l2, l3, *pose)
    assert solutions.shape == (2, 3)
    assert np.all((solutions > -np.pi) & (solutions <= np.pi))
    for s in solutions:
        back = exam_fk(l1, l2, l3, s)
        np.testing.assert_allclose(back[:2], pose[:2], rtol=0, atol=1e-9 * (l1 + l2 + l3))
        assert same_angles(back[2], pose[2], atol=1e-9)
    errors = [np.abs(angle_difference(s, q)).max() for s in solutions]
    assert min(errors) < 1e-6
    # the two solutions are the elbow-up / elbow-down pair, listed q2 >= 0 first
    assert solutions[0, 1] > 0 > solutions[1, 1]
    np.testing.assert_allclose(solutions[0, 1], -solutions[1, 1], atol=1e-12)


@given(lengths, angle, angle, st.sampled_from([0.0, np.pi]))
def test_ik_gives_one_solution_when_the_sub_arm_is_stretched_or_folded(l, q1, q3, q2):
    l1, l2, l3 = l
    q = np.array([q1, q2, q3])
    pose = kinematics.fk(l1, l2, l3, q)
    solutions = kinematics.ik(l1, l2, l3, *pose)
    assert solutions.shape == (1, 3)
    assert same_angles(solutions[0, 1], q2, atol=1e-6)
    if not (np.isclose(l1, l2) and np.isclose(q2, np.pi)):  # else: wrist on the base, any q1
        assert same_angles(solutions[0], q, atol=1e-6)
    np.testing.assert_allclose(exam_fk(l1, l2, l3, solutions[0])[:2], pose[:2],
                               atol=1e-9 * (l1 + l2 + l3))


@pytest.mark.parametrize(
    ("l", "q"),
    [
        # a long last link: the wrist w = p - l3 (cos phi, sin phi) loses digits to cancellation
        ((0.0221, 0.0239, 8.4447), (2.0188, 0.0, 2.7276)),
        ((0.0131, 0.0141, 1.4523), (-2.3409, 0.0, -1.3744)),
        ((0.0285, 0.0122, 3.9694), (-1.0698, np.pi, 1.8049)),
    ],
)
def test_ik_boundary_poses_stay_reachable_with_a_last_link_much_longer_than_the_others(l, q):
    # the pose as fk reports it: phi wrapped to (-pi, pi], so known to its ulp only, which moves
    # the wrist by l3 times that -- far more than the round-off of a short sub-arm
    pose = kinematics.fk(*l, q)
    solutions = kinematics.ik(*l, *pose)
    assert solutions.shape == (1, 3)
    assert same_angles(solutions[0], q, atol=1e-6)


def test_ik_boundary_poses_give_one_solution_for_link_ratios_up_to_a_thousand():
    rng = np.random.default_rng(SEED + 6)
    for l1, l2, l3 in random_lengths(rng, 1500, low=0.01, high=10.0):
        q = rng.uniform(-np.pi, np.pi, size=3)
        q[1] = rng.choice([0.0, np.pi])
        for pose in (kinematics.fk(l1, l2, l3, q), exam_fk(l1, l2, l3, q)):
            solutions = kinematics.ik(l1, l2, l3, *pose)
            assert solutions.shape == (1, 3), (l1, l2, l3, q.tolist())


@given(st.floats(0.05, 3.0), st.floats(0.05, 3.0), angle)
def test_ik_with_l1_equal_l2_and_wrist_on_the_base_reports_the_q1_zero_member(l, l3, phi):
    # documented: every q1 solves it (q2 = pi, q3 = phi - q1 - pi); the member with q1 = 0 is
    # reported
    pose = (l3 * np.cos(phi), l3 * np.sin(phi), phi)
    solutions = kinematics.ik(l, l, l3, *pose)
    assert solutions.shape == (1, 3)
    assert solutions[0, 0] == 0.0
    assert same_angles(solutions[0, 1], np.pi, atol=1e-12)
    assert same_angles(solutions[0, 2], phi - np.pi, atol=1e-12)
    for q1 in np.linspace(-np.pi, np.pi, 7):  # the continuum the one member stands for
        member = exam_fk(l, l, l3, [q1, np.pi, phi - q1 - np.pi])
        np.testing.assert_allclose(member[:2], pose[:2], atol=1e-12 * (l + l3))


@pytest.mark.parametrize(
    ("l", "pose"),
    [
        ((1.0, 0.5, 0.25), (1.76, 0.0, 0.0)),  # beyond the outer radius
        ((1.0, 0.5, 0.25), (0.1, 0.0, 0.3)),  # in the hole of the primary workspace
        ((1.0, 0.5, 0.25), (1.75, 0.0, np.pi)),  # in the primary workspace, wrong orientation
        ((1.0, 0.5, 0.25), (0.0, 1.7, 0.0)),
        ((0.5, 0.25, 1.0), (0.0, 0.0, 1.0)),  # on the base, long last link
        ((0.3, 0.4, 1.0), (1e6, -1e6, 2.0)),  # far away
    ],
)
def test_ik_of_an_unreachable_pose_is_empty_not_an_error(l, pose):
    solutions = Planar3R(*l).ik(*pose)
    assert solutions.shape == (0, 3)
    assert solutions.dtype == float


def test_ik_finds_the_sampled_configurations_for_every_named_arm():
    rng = np.random.default_rng(SEED + 7)
    for name, l in NAMED_LENGTHS.items():
        arm = Planar3R(*l)
        for q in rng.uniform(-np.pi, np.pi, size=(100, 3)):
            if abs(np.sin(q[1])) < 1e-3:
                continue
            solutions = arm.ik(*arm.fk(q))
            assert min(np.abs(angle_difference(s, q)).max() for s in solutions) < 1e-6, name


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("bad", [0.0, -0.5, np.nan, np.inf, -np.inf, "long"])
@pytest.mark.parametrize("name", ["l1", "l2", "l3"])
def test_planar3r_rejects_a_link_length_that_is_not_positive_and_finite(name, bad):
    good = {"l1": 1.0, "l2": 0.5, "l3": 0.25}
    with pytest.raises(ValueError, match=rf"^{name} must be a positive finite length"):
        Planar3R(**{**good, name: bad})


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("position", [0, 1, 2])
def test_ik_rejects_a_pose_that_is_not_finite_naming_the_coordinate(position, bad):
    name = ("x", "y", "phi")[position]
    pose = [1.25, 0.5, 0.0]
    pose[position] = bad
    with pytest.raises(ValueError, match=rf"^{name} must be finite"):
        Planar3R(1, 0.5, 0.25).ik(*pose)
    with pytest.raises(ValueError, match=rf"^{name} must be finite"):
        kinematics.ik(1, 0.5, 0.25, *pose)


@pytest.mark.parametrize("method", ["fk", "jacobian", "joint_positions"])
def test_arm_rejects_configurations_with_nan_or_the_wrong_shape(method):
    arm = Planar3R(1, 0.5, 0.25)
    with pytest.raises(ValueError, match=r"^q must be finite numbers in rad"):
        getattr(arm, method)([0.0, np.nan, 0.0])
    with pytest.raises(ValueError, match=r"^q must be finite numbers in rad"):
        getattr(arm, method)([[0.0, 0.0, np.inf]])
    with pytest.raises(ValueError, match=r"^q must have shape \(\.\.\., 3\)"):
        getattr(arm, method)([0.0, 0.0])


# -- the 3x3 Jacobian of the pose task (x, y, phi) --------------------------------------------

def test_pose_jacobian_matches_central_finite_differences_of_the_whole_pose():
    rng = np.random.default_rng(SEED + 31)
    h = 1e-6
    for l, q in zip(random_lengths(rng, 40), rng.uniform(-np.pi, np.pi, (40, 3)), strict=True):
        J = kinematics.pose_jacobian(*l, q)
        steps = np.eye(3) * h
        numeric = np.stack([(exam_fk(*l, q + e) - exam_fk(*l, q - e)) / (2 * h) for e in steps],
                           axis=-1)
        np.testing.assert_allclose(J, numeric, atol=1e-7 * max(1.0, sum(l)))


@given(lengths, configuration)
def test_pose_jacobian_determinant_is_l1_l2_s2_for_any_arm(l, q):
    """det J_r = l1 l2 sin q2: numerically and by the closed form; s2 = 0 is the only pose
    singularity, whatever q3 (where the position Jacobian can still have full rank)."""
    J = kinematics.pose_jacobian(*l, q)
    scale = l[0] * l[1] * (l[0] + l[1] + l[2])
    assert np.linalg.det(J) == pytest.approx(l[0] * l[1] * np.sin(q[1]), abs=1e-12 * scale)
    assert kinematics.pose_jacobian_determinant(l[0], l[1], q[1]) == pytest.approx(
        l[0] * l[1] * np.sin(q[1]), abs=1e-15 * scale)


def test_the_pose_task_is_singular_where_the_position_task_is_not():
    """At q2 = 0 with q3 = 90 deg the tip can move in every direction (H > 0), but not with phi
    held: the 3x3 Jacobian has rank 2."""
    l = (1.0, 0.5, 0.25)
    q = np.radians([0.0, 0.0, 90.0])
    assert np.linalg.matrix_rank(kinematics.jacobian(*l, q)) == 2
    assert np.linalg.matrix_rank(kinematics.pose_jacobian(*l, q)) == 2
    assert np.linalg.matrix_rank(kinematics.pose_jacobian(*l, np.radians([0, 90, 0]))) == 3
