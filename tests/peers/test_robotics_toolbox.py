"""The same numbers from a peer library: Peter Corke's Robotics Toolbox for Python builds the
exam's arm as a ``DHRobot`` of three ``RevoluteDH`` links (``a = l_i``, every twist, offset and
``d`` zero), and its forward kinematics, Jacobian, manipulability and inverse kinematics agree
with planar3r's for random arms and configurations (hypothesis, derandomized by the suite's
profile: the same examples on every run).

The toolbox works in 3D: its Jacobian ``jacob0`` is 6 x 3, rows ``(vx, vy, vz, wx, wy, wz)``.
For a planar arm the rows ``vz``, ``wx``, ``wy`` are zero, so its Yoshikawa measure over the
translational rows, ``manipulability(q, axes="trans")``, is the root of the determinant of a
3 x 3 matrix with a zero row and column: 0 for every configuration. The exam's ``H`` is the
measure of the two rows ``(vx, vy)`` alone: computed here from the toolbox's Jacobian, and
through the toolbox's own ``axes`` mask (a list of booleans; a list of 0 and 1 is not read as a
mask, and gives 0 again).
"""

from __future__ import annotations

import numpy as np
import pytest
import roboticstoolbox as rtb
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from planar3r import Planar3R
from planar3r.core.angles import wrap
from planar3r.core.kinematics import joint_positions
from planar3r.core.manipulability import manipulability

LENGTHS = st.tuples(*[st.floats(0.05, 3.0, allow_nan=False, allow_infinity=False)] * 3)
ANGLE = st.floats(-np.pi, np.pi, allow_nan=False, allow_infinity=False)
CONFIGURATIONS = st.tuples(ANGLE, ANGLE, ANGLE)

#: The rows of the toolbox's 6 x 3 Jacobian that the exam's 2 x 3 one is: vx and vy.
XY = [0, 1]
#: The planar task (x, y, phi): vx, vy and the rotation about z.
PLANAR_TASK = [0, 1, 5]
#: The toolbox's mask of the rows (vx, vy) for its manipulability: booleans.
XY_MASK = [True, True, False, False, False, False]


def dh_robot(l1: float, l2: float, l3: float) -> rtb.DHRobot:
    """The exam's arm in the toolbox: three revolute links of lengths ``a``, in the plane."""
    return rtb.DHRobot([rtb.RevoluteDH(a=l1), rtb.RevoluteDH(a=l2), rtb.RevoluteDH(a=l3)],
                       name="planar 3R")


@given(LENGTHS, CONFIGURATIONS)
def test_forward_kinematics_and_every_joint_agree_with_the_toolbox(lengths, q):
    robot, arm = dh_robot(*lengths), Planar3R(*lengths)
    size = sum(lengths)
    T = robot.fkine(q).A
    x, y, phi = arm.fk(q)
    assert np.allclose([T[0, 3], T[1, 3], T[2, 3]], [x, y, 0.0], atol=1e-12 * size)
    assert abs(wrap(np.arctan2(T[1, 0], T[0, 0]) - phi)) <= 1e-12   # x3 at phi = q1 + q2 + q3
    assert np.allclose(T[:3, 2], [0.0, 0.0, 1.0], atol=1e-12)        # z3 out of the plane
    frames = robot.fkine_all(q)                                      # base, then each link
    points = np.array([frame.t[:2] for frame in frames])
    assert np.allclose(points, joint_positions(*lengths, q), atol=1e-12 * size)


@given(LENGTHS, CONFIGURATIONS)
def test_jacobian_rows_agree_with_the_toolbox_and_the_rest_are_the_plane(lengths, q):
    J = dh_robot(*lengths).jacob0(q)
    size = sum(lengths)
    assert J.shape == (6, 3)
    assert np.allclose(J[XY], Planar3R(*lengths).jacobian(q), atol=1e-12 * size)
    assert np.allclose(J[2:5], 0.0, atol=1e-12 * size)       # no vz, wx, wy in the plane
    assert np.allclose(J[5], [1.0, 1.0, 1.0], atol=1e-12)    # phi = q1 + q2 + q3


@given(LENGTHS, CONFIGURATIONS)
def test_yoshikawa_measure_from_the_toolbox_rows_vx_vy_is_H_while_its_trans_axes_give_zero(
        lengths, q):
    robot = dh_robot(*lengths)
    J = robot.jacob0(q)
    scale = (lengths[0] * lengths[1] + lengths[0] * lengths[2] + lengths[1] * lengths[2])
    H = float(manipulability(*lengths, q[1], q[2]))
    J_xy = J[XY]
    from_rows = np.sqrt(max(np.linalg.det(J_xy @ J_xy.T), 0.0))
    assert abs(from_rows - H) <= 1e-9 * scale
    assert abs(robot.manipulability(q, axes=XY_MASK) - H) <= 1e-9 * scale
    # The pitfall: the translational rows include vz, all zero, so the measure is 0.
    assert abs(robot.manipulability(q, axes="trans")) <= 1e-6 * scale


@given(LENGTHS, CONFIGURATIONS)
def test_the_planar_task_jacobian_of_x_y_phi_has_determinant_l1_l2_s2(lengths, q):
    # The 3 x 3 Jacobian of (x, y, phi): its determinant is l1 l2 sin q2 (closed form), so for a
    # pose task only s2 = 0 is singular.
    J = dh_robot(*lengths).jacob0(q)[PLANAR_TASK]
    expected = lengths[0] * lengths[1] * np.sin(q[1])
    assert abs(np.linalg.det(J) - expected) <= 1e-9 * sum(lengths) ** 2


@given(LENGTHS, CONFIGURATIONS)
def test_every_inverse_kinematics_solution_puts_the_toolbox_arm_on_the_pose(lengths, q):
    robot, arm = dh_robot(*lengths), Planar3R(*lengths)
    pose = arm.fk(q)
    solutions = arm.ik(*pose)
    assert len(solutions) >= 1
    for solution in solutions:
        T = robot.fkine(solution).A
        assert np.allclose(T[:2, 3], pose[:2], atol=1e-9 * sum(lengths))
        assert abs(wrap(np.arctan2(T[1, 0], T[0, 0]) - pose[2])) <= 1e-9


@settings(max_examples=30)
@given(LENGTHS, CONFIGURATIONS, st.integers(0, 2**16))
def test_the_toolbox_inverse_kinematics_finds_one_of_the_package_solutions(lengths, q, seed):
    # Away from the singular q2 = 0, pi (there the two solutions merge): Levenberg-Marquardt
    # on the planar task (x, y, phi), from random starts, lands on the pose and next to one of
    # the (at most two) exact solutions -- to its own accuracy: it stops when its residual
    # E = e^T e / 2 is below tol, so the pose is off by at most |e| = sqrt(2 E) (m and rad),
    # and the angles by at most |e| over the task Jacobian's smallest singular value.
    assume(abs(np.sin(q[1])) > 0.1)
    robot, arm = dh_robot(*lengths), Planar3R(*lengths)
    pose = arm.fk(q)
    found = robot.ikine_LM(robot.fkine(q), mask=[1, 1, 0, 0, 0, 1], tol=1e-20, seed=seed,
                           joint_limits=False)
    assert found.success, found.reason
    error = np.sqrt(2 * found.residual) + 1e-12 * sum(lengths)
    reached = arm.fk(found.q)
    assert np.linalg.norm(reached[:2] - pose[:2]) <= error
    assert abs(wrap(reached[2] - pose[2])) <= error
    task = np.vstack([arm.jacobian(found.q), np.ones(3)])       # rows vx, vy, wz
    in_joints = 2 * error / np.linalg.svd(task, compute_uv=False).min()
    gaps = sorted(np.abs(wrap(np.asarray(found.q) - s)).max() for s in arm.ik(*pose))
    assert gaps[0] <= in_joints, (found.q, arm.ik(*pose))
    assert len(gaps) == 1 or gaps[1] > 10 * in_joints   # and the other solution is far


def test_the_toolbox_gives_the_exam_s_numbers():
    robot = dh_robot(1.0, 0.5, 0.25)
    assert robot.fkine([0, 0, 0]).t[:2] == pytest.approx([1.75, 0.0], abs=1e-15)
    q_example = np.radians([30, 90, 0])                       # H = sqrt(0.625) m^2 there
    assert robot.manipulability(q_example, axes=XY_MASK) == pytest.approx(np.sqrt(0.625))
    goal = rtb.DHRobot.fkine(robot, np.radians([0, 90, -90])).A   # the goal pose p_B
    assert goal[:2, 3] == pytest.approx([1.25, 0.5], abs=1e-12)
