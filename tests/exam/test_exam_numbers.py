"""Every number of the worked solution of the Robotics I exam of January 11, 2012, in one place.

The expected values are the exam's (or its formulas evaluated here); the package must reproduce
them. Angles in rad unless the name says deg.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import optimize
from support.arms import exam_fk, exam_H, exam_jacobian, same_angles

from planar3r import Planar3R, coordinated_motion, exam, min_time_motion, plan_rest_to_rest

l1, l2, l3 = 1.0, 0.5, 0.25
ARM = Planar3R(l1, l2, l3)
V_DEG = np.array([90.0, 120.0, 60.0])
A_DEG = np.array([150.0, 160.0, 240.0])
V, A = np.radians(V_DEG), np.radians(A_DEG)
R_A = (1.75, 0.0, 0.0)
R_B = (1.25, 0.5, 0.0)
Q_A = np.array([0.0, 0.0, 0.0])
Q_B1 = np.radians([0.0, 90.0, -90.0])  # q_B'
Q_B2 = np.array([2 * np.arctan(0.5), -np.pi / 2, -(2 * np.arctan(0.5) - np.pi / 2)])  # q_B''


def test_the_exam_data_module_holds_the_statement_in_si_units():
    assert exam.LENGTHS == (l1, l2, l3)
    assert exam.ARM == ARM
    np.testing.assert_array_equal(exam.R_A, R_A)
    np.testing.assert_array_equal(exam.R_B, R_B)
    np.testing.assert_allclose(np.degrees(exam.V), V_DEG)
    np.testing.assert_allclose(np.degrees(exam.A), A_DEG)
    assert exam.GRID_STEP == 0.02


# --------------------------------------------------------------------------- Exercise 1


def test_primary_workspace_is_the_annulus_from_0_25_to_1_75_m():
    # r1 = max(|l1 - l2| - l3, |l2 - l3| - l1, |l1 - l3| - l2, 0), R1 = l1 + l2 + l3
    r1 = max(abs(l1 - l2) - l3, abs(l2 - l3) - l1, abs(l1 - l3) - l2, 0)
    assert (r1, l1 + l2 + l3) == (0.25, 1.75)
    (inner, outer), = ARM.primary_workspace().annuli
    assert (inner, outer) == (pytest.approx(0.25, abs=1e-15), pytest.approx(1.75, abs=1e-15))
    assert ARM.primary_workspace().describe() == "annulus"
    # the stretched and the folded arm reach the two boundaries (Fig. 1)
    assert np.hypot(*ARM.fk([0, 0, 0])[:2]) == pytest.approx(1.75)
    assert np.hypot(*ARM.fk([0, np.pi, 0])[:2]) == pytest.approx(0.25)


def test_auxiliary_two_link_workspace_is_the_annulus_from_0_5_to_1_5_m():
    (inner, outer), = ARM.auxiliary_workspace().annuli
    assert (inner, outer) == (pytest.approx(0.5), pytest.approx(1.5))


def test_secondary_workspace_is_the_annulus_from_0_75_to_1_25_m():
    (inner, outer), = ARM.secondary_workspace().annuli
    assert inner == pytest.approx(l1 - l2 + l3) == 0.75
    assert outer == pytest.approx(l1 + l2 - l3) == 1.25
    assert ARM.secondary_workspace().describe() == "annulus"
    # the boundaries: the third link folded by +-pi with the wrist on the auxiliary boundaries
    # (Fig. 2); there, every orientation has a solution, just outside some has none
    phis = np.linspace(-np.pi, np.pi, 73)
    for rho in (0.75, 1.0, 1.25):
        assert all(len(ARM.ik(rho, 0.0, phi)) > 0 for phi in phis)
    for rho in (0.74, 1.26):
        assert any(len(ARM.ik(rho, 0.0, phi)) == 0 for phi in phis)


def test_the_jacobian_is_the_exam_2x3_matrix():
    rng = np.random.default_rng(0)
    q = rng.uniform(-np.pi, np.pi, size=(20, 3))
    np.testing.assert_allclose(ARM.jacobian(q), exam_jacobian(l1, l2, l3, q), atol=1e-15)


def test_singularities_are_q2_q3_in_0_0_0_pi_pi_0_pi_pi():
    singular = ARM.singular_configurations()
    np.testing.assert_array_equal(singular, [[0, 0], [0, np.pi], [np.pi, 0], [np.pi, np.pi]])
    for q2, q3 in singular:
        assert exam_H(l1, l2, l3, q2, q3) < 1e-15
        for q1 in (0.0, 1.0, -2.5):  # at any q1
            J = ARM.jacobian([q1, q2, q3])
            assert np.linalg.matrix_rank(J, tol=1e-12) == 1


def test_manipulability_is_the_closed_form_of_eq_1_and_independent_of_q1():
    q2, q3 = np.meshgrid(np.linspace(-np.pi, np.pi, 41), np.linspace(-np.pi, np.pi, 41))
    H = ARM.manipulability(q2, q3)
    np.testing.assert_allclose(H, exam_H(l1, l2, l3, q2, q3), atol=1e-15)
    for q1 in (0.0, 0.7, -3.0):
        J = ARM.jacobian(np.stack([np.full_like(q2, q1), q2, q3], axis=-1))
        det = np.linalg.det(J @ np.swapaxes(J, -1, -2))
        np.testing.assert_allclose(H, np.sqrt(np.clip(det, 0, None)), atol=1e-7)
    # the exam's example value at (pi/2, 0): H^2 = (l1 (l2 + l3))^2 + (l3 l1)^2 = 0.625
    assert float(ARM.manipulability(np.pi / 2, 0.0)) ** 2 == pytest.approx(0.625)


# --------------------------------------------------------------------------- Exercise 2


def test_inverse_kinematics_at_r_a_is_the_unique_stretched_configuration():
    solutions = ARM.ik(*R_A)
    assert solutions.shape == (1, 3)
    np.testing.assert_allclose(solutions[0], Q_A, atol=1e-12)


def test_inverse_kinematics_at_r_b_gives_q_b_prime_and_q_b_double_prime():
    solutions = ARM.ik(*R_B)
    assert solutions.shape == (2, 3)
    np.testing.assert_allclose(solutions[0], Q_B1, atol=1e-12)
    np.testing.assert_allclose(solutions[1], Q_B2, atol=1e-12)
    np.testing.assert_allclose(np.degrees(solutions).round(2), [[0, 90, -90], [53.13, -90, 36.87]])
    for q in (Q_B1, Q_B2):  # both really reach r_B, with phi_B = q1 + q2 + q3 = 0
        np.testing.assert_allclose(exam_fk(l1, l2, l3, q), R_B, atol=1e-15)


def test_minimum_time_to_q_b_prime_is_1_75_s_with_cases_d_b_a():
    m = min_time_motion(Q_A, Q_B1, V, A)
    np.testing.assert_allclose(m.joint_times, [0.0, 1.5, 1.75], atol=1e-12)
    assert m.cases == ("d", "b", "a")
    assert m.T == pytest.approx(1.75)
    # eq. (2) for joint 3: T3 = Delta3 / V3 + V3 / A3 = 90 / 60 + 60 / 240
    assert m.joint_times[2] == pytest.approx(90 / 60 + 60 / 240)


def test_minimum_time_to_q_b_double_prime_is_1_5_s_with_cases_c_b_a():
    m = min_time_motion(Q_A, Q_B2, V, A)
    np.testing.assert_allclose(m.joint_times, [1.1903, 1.5, 0.8645], atol=5e-5)
    assert m.cases == ("c", "b", "a")
    assert m.T == pytest.approx(1.5)
    # eq. (4) for joint 1: T1 = 2 sqrt(Delta1 / A1); eq. (2) for joint 3
    assert m.joint_times[0] == pytest.approx(2 * np.sqrt(2 * np.arctan(0.5) / A[0]))
    assert m.joint_times[2] == pytest.approx(abs(Q_B2[2]) / V[2] + V[2] / A[2])
    # case b for joint 2: Delta2 = V2^2 / A2 = 90 deg exactly, velocity peaks at V2 at T / 2
    assert np.degrees(V[1] ** 2 / A[1]) == pytest.approx(90.0)
    assert m.profiles[1].peak_velocity == pytest.approx(V[1])


def test_the_minimum_time_of_the_task_is_1_5_s_reached_at_q_b_double_prime():
    plan = plan_rest_to_rest(ARM, R_A, R_B, V, A)
    assert [m.T for m in plan.candidates] == [pytest.approx(1.75), pytest.approx(1.5)]
    assert plan.T == pytest.approx(1.5)
    np.testing.assert_allclose(plan.best.q_goal, Q_B2, atol=1e-12)
    np.testing.assert_allclose(plan.best.joint_times, [1.1903, 1.5, 0.8645], atol=5e-5)


def test_the_minimum_time_trajectory_does_not_keep_the_orientation_and_is_not_unique():
    fastest = min_time_motion(Q_A, Q_B2, V, A)
    t = np.linspace(0, fastest.T, 301)
    q, qd, qdd = fastest.sample(t)
    # Fig. 3: within the bounds; the joint velocities do not add up to zero, so phi changes
    assert np.all(np.abs(qd) <= V * (1 + 1e-9)) and np.all(np.abs(qdd) <= A * (1 + 1e-9))
    assert np.abs(qd.sum(axis=1)).max() > 0.1
    assert np.ptp(exam_fk(l1, l2, l3, q)[:, 2]) > 0.1
    # another trajectory of the same duration: joints 1 and 3 slowed to end at T = 1.5 s
    other = coordinated_motion(Q_A, Q_B2, V, A)
    assert other.T == fastest.T and other.within_bounds(V, A)
    np.testing.assert_allclose(other.joint_times, 1.5)
    q_other, qd_other, _ = other.sample(t)
    np.testing.assert_allclose(q_other[-1], q[-1], atol=1e-12)
    np.testing.assert_allclose(qd_other[-1], 0, atol=1e-12)
    assert np.abs(q_other - q).max() > 0.05
    assert same_angles(q_other[-1], Q_B2, atol=1e-12)


# --------------------------------------------------------------------------- Bonus exercise


def matlab_grid_maximum():
    """The exam's Matlab program: q2 = q3 = [-pi:0.02:pi], the first strict maximum over rows."""
    axis = np.arange(-np.pi, np.pi + 1e-9, 0.02)
    axis = axis[axis <= np.pi]
    H = exam_H(l1, l2, l3, axis[:, None], axis[None, :])
    best, J, K = 0.0, 0, 0
    for j in range(len(axis)):
        k = int(np.argmax(H[j]))
        if H[j, k] > best:
            best, J, K = H[j, k], j, k
    return float(best), np.array([axis[J], axis[K]])


def test_grid_search_of_the_bonus_gives_h_0_79_near_q2_1_48_q3_0_24():
    h_grid, q_grid = matlab_grid_maximum()
    assert 0.79 <= h_grid < 0.80  # the exam's H* = 0.79
    np.testing.assert_allclose(q_grid.round(2), [1.48, 0.24])
    np.testing.assert_allclose(np.degrees(q_grid), [84.8, 13.7], atol=0.1)
    best = ARM.max_manipulability(step=exam.GRID_STEP)
    assert best.grid_value == pytest.approx(h_grid, rel=1e-12)
    np.testing.assert_allclose(best.grid_configuration, q_grid, atol=1e-12)


def test_refined_maximum_of_the_bonus_is_at_least_the_grid_and_accurate_to_1e_8():
    h_grid, q_grid = matlab_grid_maximum()
    best = ARM.max_manipulability()
    assert best.value >= h_grid
    assert best.accuracy <= 1e-8
    # an independent refinement: Nelder-Mead on the exam's formula from the grid point
    result = optimize.minimize(lambda q: -exam_H(l1, l2, l3, *q), q_grid, method="Nelder-Mead",
                               options={"xatol": 1e-10, "fatol": 1e-15, "maxiter": 10_000})
    assert best.value == pytest.approx(-result.fun, abs=1e-8)
    assert best.value >= -result.fun - 1e-12
    np.testing.assert_allclose(best.configurations[0], result.x, atol=1e-5)
    assert round(best.value, 2) == 0.80 and 0.79 < best.value


def test_the_two_maximisers_of_the_bonus_are_symmetric():
    best = ARM.max_manipulability()
    (q2, q3), (p2, p3) = best.configurations
    assert (p2, p3) == (-q2, -q3)
    assert q2 > 0
    assert exam_H(l1, l2, l3, q2, q3) == pytest.approx(exam_H(l1, l2, l3, p2, p3), rel=1e-15)
    assert exam_H(l1, l2, l3, q2, q3) == pytest.approx(best.value, rel=1e-12)
