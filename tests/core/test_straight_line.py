"""The straight line in joint space with one time scaling (Modern Robotics, sect. 9.2), beside
the exam's motions, and the names of a slowed profile's case.

Truth: the line's time by hand for the exam's two candidates, the scaling's bounds and time
recomputed from their definitions, the path's straightness from the samples, the profiles'
physics sampled densely (``check_rest_to_rest``), and the exam's definition of case a (a coast
at ``V``) tried on every profile a motion labels ``'a'``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from support.arms import angle

from planar3r import coordinated_motion, min_time_motion, min_time_profile
from planar3r.core.trajectory import (
    SLOWED,
    displacement_fractions,
    straight_line_motion,
    straight_line_scaling,
)

from .test_trajectory import check_rest_to_rest

V_EXAM = np.radians([90.0, 120.0, 60.0])
A_EXAM = np.radians([150.0, 160.0, 240.0])
Q_B1 = np.radians([0.0, 90.0, -90.0])                                   # q_B'
Q_B2 = np.array([2 * math.atan(0.5), -math.pi / 2, math.pi / 2 - 2 * math.atan(0.5)])  # q_B''

bound = st.floats(min_value=0.05, max_value=20.0, allow_nan=False)
bounds3 = st.tuples(bound, bound, bound)
configuration = st.tuples(angle, angle, angle)


def scaling_by_definition(delta, V, A) -> tuple[float, float, float]:
    """``V_s``, ``A_s`` and the time of the fastest trapezoidal ``s`` from 0 to 1, written out."""
    moving = [i for i in range(3) if delta[i] != 0]
    V_s = min(V[i] / abs(delta[i]) for i in moving)
    A_s = min(A[i] / abs(delta[i]) for i in moving)
    if V_s * V_s / A_s < 1:
        return V_s, A_s, 1 / V_s + V_s / A_s          # a coast at V_s
    return V_s, A_s, 2 / math.sqrt(A_s)                # a triangle (or bang-bang)


def test_the_exams_straight_lines_take_1_5_and_1_875_s_by_hand():
    # towards q_B'': V_s = 120/90 = 4/3 per s, A_s = 160/90 = 16/9 per s^2, both set by joint
    # 2; V_s^2 / A_s = 1: bang-bang, T = 2 V_s / A_s = 1.5 s -- the uncoordinated minimum.
    line = straight_line_motion([0, 0, 0], Q_B2, V_EXAM, A_EXAM)
    assert line.T == pytest.approx(1.5, rel=1e-12)
    assert line.T == pytest.approx(min_time_motion([0, 0, 0], Q_B2, V_EXAM, A_EXAM).T, rel=1e-12)
    assert line.cases == (SLOWED, "b", SLOWED)
    # towards q_B': V_s = 60/90 = 2/3 (joint 3), A_s = 160/90 = 16/9 (joint 2): a coast,
    # T = 1 / V_s + V_s / A_s = 1.5 + 0.375 = 1.875 s, later than T' = 1.75 s.
    line = straight_line_motion([0, 0, 0], Q_B1, V_EXAM, A_EXAM)
    assert line.T == pytest.approx(1.875, rel=1e-12)
    assert line.cases == ("d", SLOWED, SLOWED)
    s = straight_line_scaling(line.delta, V_EXAM, A_EXAM)
    assert (s.V, s.A) == (pytest.approx(2 / 3), pytest.approx(16 / 9))


@given(configuration, configuration, bounds3, bounds3)
def test_the_straight_line_is_straight_fastest_of_its_kind_and_within_the_bounds(qa, qb, V, A):
    line = straight_line_motion(qa, qb, V, A)
    delta = line.delta
    fastest = min_time_motion(qa, qb, V, A)
    np.testing.assert_array_equal(delta, fastest.delta)        # the shorter way round, as there
    if not np.any(delta):
        assert line.T == 0 and line.cases == ("d", "d", "d")
        return
    V_s, A_s, T = scaling_by_definition(delta, V, A)
    assert line.T == pytest.approx(T, rel=1e-9)
    assert line.T >= fastest.T * (1 - 1e-12)                   # one trajectory among all
    for profile, d, v, a in zip(line.profiles, delta, V, A, strict=True):
        check_rest_to_rest(profile.sample, d, line.T, v, a, n=1001)
    t = np.linspace(0, line.T, 801)
    q, qd, qdd = line.sample(t)
    moving = delta != 0
    fractions = displacement_fractions(line, t)[:, moving]
    np.testing.assert_allclose(fractions, fractions[:, :1].repeat(moving.sum(), 1), atol=1e-9)
    # the line uses a bound to the full: some joint reaches V (if it coasts) and one reaches A
    assert np.max(np.abs(qdd) / np.array(A)) == pytest.approx(1.0, rel=1e-9)
    assert np.max(np.abs(qd) / np.array(V)) <= 1 + 1e-9


def test_the_straight_line_matches_finite_differences_of_its_own_positions():
    line = straight_line_motion([0, 0, 0], Q_B1, V_EXAM, A_EXAM)
    h = 1e-6
    t = np.linspace(0.05, line.T - 0.05, 57)
    q_plus, _, _ = line.sample(t + h)
    q_minus, _, _ = line.sample(t - h)
    _, qd, _ = line.sample(t)
    np.testing.assert_allclose((q_plus - q_minus) / (2 * h), qd, atol=1e-6)


def test_a_straight_line_of_a_given_duration_keeps_its_path_and_its_bounds():
    line = straight_line_motion([0, 0, 0], Q_B2, V_EXAM, A_EXAM, T=2.0)
    assert line.T == 2.0 and line.within_bounds(V_EXAM, A_EXAM)
    assert line.cases == (SLOWED, SLOWED, SLOWED)
    fractions = displacement_fractions(line, np.linspace(0, 2, 101))
    np.testing.assert_allclose(fractions, fractions[:, :1].repeat(3, 1), atol=1e-12)
    with pytest.raises(ValueError, match="^T must be at least the minimum time"):
        straight_line_motion([0, 0, 0], Q_B2, V_EXAM, A_EXAM, T=1.4)


def test_the_exams_coordinated_motion_is_not_a_straight_line():
    """Only its end times are shared: its ramps last 0.29, 0.75 and 0.11 s, so the joints'
    fractions of their displacements part from one another on the way."""
    m = coordinated_motion([0, 0, 0], Q_B2, V_EXAM, A_EXAM)
    np.testing.assert_allclose([p.Ts for p in m.profiles], [0.2936, 0.75, 0.1106], atol=5e-5)
    fractions = displacement_fractions(m, np.linspace(0, m.T, 301))
    assert np.ptp(fractions, axis=1).max() > 0.05
    np.testing.assert_allclose(fractions[-1], 1.0, atol=1e-12)


@given(configuration, configuration, bounds3, bounds3,
       st.sampled_from(["fastest", "coordinated", "line"]))
def test_a_profile_labelled_case_a_coasts_at_v_and_a_slowed_one_is_slower_than_its_fastest(
        qa, qb, V, A, kind):
    """The exam's case a is a coast at ``V`` after ramps at ``A``: every profile a motion calls
    'a' is that; every 'slowed' one takes longer than the joint's fastest, below ``V``."""
    motion = {"fastest": min_time_motion, "coordinated": coordinated_motion,
              "line": straight_line_motion}[kind](qa, qb, V, A)
    for p, v, a in zip(motion.profiles, V, A, strict=True):
        if p.case == "a":
            assert p.peak_velocity == pytest.approx(v, rel=1e-12)
            assert p.acceleration == pytest.approx(a, rel=1e-9)
            assert p.T - 2 * p.Ts > 0
        elif p.case == SLOWED:
            assert p.T > min_time_profile(p.delta, v, a).T
            assert p.peak_velocity < v * (1 + 1e-12)
        assert p.case in {"a", "b", "c", "d", SLOWED}
