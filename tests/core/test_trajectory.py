"""Minimum-time rest-to-rest profiles: sampled densely, they must respect the bounds, start and end
at rest, integrate to the displacement, and last the closed-form minimum time of the exam's
eqs. (2)-(4), recomputed here."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from support.arms import SEED, angle, same_angles

from planar3r import coordinated_motion, min_time_motion, min_time_profile, timed_profile
from planar3r.core.trajectory import CASE_B_RTOL

displacement = st.floats(min_value=-20.0, max_value=20.0, allow_nan=False)
bound = st.floats(min_value=0.05, max_value=20.0, allow_nan=False)
bounds3 = st.tuples(bound, bound, bound)
configuration = st.tuples(angle, angle, angle)


def closed_form(delta: float, V: float, A: float) -> tuple[float, str]:
    """Minimum time (s) and case letter of the exam for a rest-to-rest displacement ``delta``."""
    D = abs(delta)
    if D == 0:
        return 0.0, "d"
    if D > V * V / A:
        return D / V + V / A, "a"  # eq. (2)
    if D == V * V / A:
        return 2 * V / A, "b"
    return 2 * np.sqrt(D / A), "c"  # eq. (4)


def check_rest_to_rest(sample, delta: float, T: float, V: float, A: float, n: int = 5001):
    """Sample a profile (a function t -> (q, qd, qdd)) densely and check the physics."""
    scale = abs(delta) + V * max(T, 1e-300)
    t = np.linspace(0.0, T, n)
    q, qd, qdd = sample(t)
    # within the bounds
    assert np.all(np.abs(qd) <= V * (1 + 1e-9))
    assert np.all(np.abs(qdd) <= A * (1 + 1e-9))
    # starts and ends at rest, at 0 and at delta
    assert q[0] == pytest.approx(0.0, abs=1e-12 * scale) and qd[0] == 0.0
    assert q[-1] == pytest.approx(delta, abs=1e-12 * scale)
    assert qd[-1] == pytest.approx(0.0, abs=1e-9 * V)
    # ... and stays there before and after
    q_out, qd_out, qdd_out = sample(np.array([-1.0, -1e-9, T + 1e-9, T + 1.0]))
    np.testing.assert_allclose(q_out, [0, 0, delta, delta], atol=1e-9 * scale)
    np.testing.assert_array_equal(qd_out, 0.0)
    np.testing.assert_array_equal(qdd_out, 0.0)
    if T == 0:
        return
    h = t[1] - t[0]
    # the velocity integrates (trapezoid rule) to the position, the acceleration to the velocity;
    # the rule errs only where a sampling interval straddles a kink of qd (at most 4 of them,
    # each by at most A h^2 / 8) or a jump of qdd (at most 4, each by at most 2 A h / 2)
    q_integrated = np.concatenate([[0.0], np.cumsum((qd[1:] + qd[:-1]) / 2 * h)])
    np.testing.assert_allclose(q_integrated, q, rtol=0, atol=A * h * h / 2 + 1e-9 * scale)
    assert q_integrated[-1] == pytest.approx(delta, abs=A * h * h / 2 + 1e-9 * scale)
    qd_integrated = np.concatenate([[0.0], np.cumsum((qdd[1:] + qdd[:-1]) / 2 * h)])
    np.testing.assert_allclose(qd_integrated, qd, rtol=0, atol=4 * A * h + 1e-9 * V)
    # a minimum-time profile never turns back
    assert np.all(qd * np.sign(delta) >= 0)


# --------------------------------------------------------------------------- one joint


@given(displacement, bound, bound)
def test_min_time_profile_stays_within_bounds_rests_at_both_ends_and_integrates_to_delta(
        delta, V, A):
    p = min_time_profile(delta, V, A)
    check_rest_to_rest(p.sample, delta, p.T, V, A)


@given(displacement, bound, bound)
def test_min_time_profile_lasts_the_closed_form_minimum_time_with_the_sign_of_delta(delta, V, A):
    p = min_time_profile(delta, V, A)
    T, case = closed_form(delta, V, A)
    assert p.T == pytest.approx(T, rel=1e-12, abs=1e-300)
    assert p.delta == delta
    if abs(abs(delta) - V * V / A) > 1e-6 * V * V / A:  # away from the a/b/c boundary
        assert p.case == case
    assert p.peak_velocity <= V * (1 + 1e-12)
    assert p.acceleration == (pytest.approx(A) if delta != 0 else 0.0)
    assert p.T == pytest.approx(2 * p.Ts + max(abs(delta) / V - V / A, 0.0) if delta else 0.0,
                                rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("sign", [1.0, -1.0])
@pytest.mark.parametrize(
    ("delta", "V", "A", "case"),
    [
        (2.0, 1.0, 1.0, "a"),  # coast at V for 1 s
        (0.5, 1.0, 1.0, "c"),  # triangle, peak sqrt(0.5)
        (1.0, 1.0, 1.0, "b"),  # exactly V^2 / A
        (0.0, 1.0, 1.0, "d"),
        (np.radians(36.87), np.radians(60), np.radians(240), "a"),
        (np.radians(53.13), np.radians(90), np.radians(150), "c"),
    ],
)
def test_min_time_profile_covers_the_four_cases_of_the_exam_in_both_directions(
        sign, delta, V, A, case):
    p = min_time_profile(sign * delta, V, A)
    T, expected_case = closed_form(delta, V, A)
    assert (p.case, expected_case) == (case, case)
    assert p.T == pytest.approx(T, rel=1e-12)
    check_rest_to_rest(p.sample, sign * delta, p.T, V, A)
    if case == "c":
        assert p.peak_velocity == pytest.approx(np.sqrt(delta * A)) and p.peak_velocity < V
    if case in "ab":
        assert p.peak_velocity == V and p.Ts == pytest.approx(V / A)


@pytest.mark.parametrize(("V", "A"), [(1.0, 1.0), (np.radians(120), np.radians(160)),
                                      (0.3, 7.0), (13.0, 0.2), (np.pi, np.e)])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_min_time_profile_is_bang_bang_case_b_exactly_at_delta_equal_v_squared_over_a(V, A, sign):
    delta = sign * V * V / A
    p = min_time_profile(delta, V, A)
    assert p.case == "b"
    assert p.T == pytest.approx(2 * V / A, rel=1e-12)
    assert p.Ts == pytest.approx(V / A, rel=1e-12)
    assert p.peak_velocity == V
    check_rest_to_rest(p.sample, delta, p.T, V, A)
    # the velocity peaks at V only at the mid-point: no coast phase
    _, qd, _ = p.sample(np.array([p.T / 2, p.T / 2 * (1 - 1e-3), p.T / 2 * (1 + 1e-3)]))
    assert abs(qd[0]) == pytest.approx(V) and np.all(np.abs(qd[1:]) < V)
    # just off the threshold, by more than the tolerance, the cases are a and c
    assert min_time_profile(delta * (1 + 100 * CASE_B_RTOL), V, A).case == "a"
    assert min_time_profile(delta * (1 - 100 * CASE_B_RTOL), V, A).case == "c"


def test_min_time_profile_of_zero_displacement_takes_no_time():
    p = min_time_profile(0.0, 1.0, 2.0)
    assert (p.case, p.T, p.Ts, p.peak_velocity) == ("d", 0.0, 0.0, 0.0)
    q, qd, qdd = p.sample(np.linspace(-1, 1, 11))
    assert not (q.any() or qd.any() or qdd.any())


@pytest.mark.parametrize("bad", [0.0, -1.0, np.nan, np.inf, -np.inf])
def test_min_time_profile_rejects_bounds_that_are_not_positive_and_finite(bad):
    with pytest.raises(ValueError, match=r"^V must be a positive finite number in rad/s"):
        min_time_profile(1.0, bad, 1.0)
    with pytest.raises(ValueError, match=r"^A must be a positive finite number in rad/s\^2"):
        min_time_profile(1.0, 1.0, bad)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_min_time_profile_rejects_a_displacement_that_is_not_finite(bad):
    with pytest.raises(ValueError, match=r"^delta must be finite numbers in rad"):
        min_time_profile(bad, 1.0, 1.0)


@given(displacement, bound, bound, st.floats(min_value=1.0, max_value=5.0))
def test_timed_profile_lasts_exactly_T_within_bounds(delta, V, A, stretch):
    T = min_time_profile(delta, V, A).T * stretch + (0.5 if delta == 0 else 0.0)
    p = timed_profile(delta, T, V, A)
    assert p.T == T
    check_rest_to_rest(p.sample, delta, T, V, A)


def test_timed_profile_at_the_minimum_time_is_the_minimum_time_profile():
    for delta, V, A in [(2.0, 1.0, 1.0), (-0.5, 1.0, 1.0), (1.0, 1.0, 1.0)]:
        fastest = min_time_profile(delta, V, A)
        timed = timed_profile(delta, fastest.T, V, A)
        assert timed.case == fastest.case
        assert timed.peak_velocity == pytest.approx(fastest.peak_velocity, rel=1e-6)
        assert timed.Ts == pytest.approx(fastest.Ts, rel=1e-6)


def test_timed_profile_rejects_a_time_shorter_than_the_minimum():
    with pytest.raises(ValueError, match=r"^T must be at least the minimum time 3 s"):
        timed_profile(2.0, 2.9, 1.0, 1.0)
    with pytest.raises(ValueError, match=r"^T must be finite"):
        timed_profile(2.0, np.nan, 1.0, 1.0)


# --------------------------------------------------------------------------- three joints


def test_min_time_motion_turns_each_joint_the_shorter_way_round():
    V, A = 1.0, 1.0
    forward = min_time_motion(np.radians([170, 0, -90]), np.radians([-170, 350, 180]), V, A)
    np.testing.assert_allclose(np.degrees(forward.delta), [20, -10, -90], atol=1e-12)
    backward = min_time_motion(np.radians([-170, 0, 0]), np.radians([170, 0, 0]), V, A)
    np.testing.assert_allclose(np.degrees(backward.delta), [-20, 0, 0], atol=1e-12)
    for m in (forward, backward):
        q_end, qd_end, _ = m.sample([m.T])
        assert same_angles(q_end[0], m.q_goal, atol=1e-12)
        np.testing.assert_array_equal(qd_end, 0.0)
        assert np.all(np.abs(m.delta) <= np.pi)


@given(configuration, configuration, bounds3, bounds3)
def test_min_time_motion_runs_every_joint_at_its_own_fastest_and_lasts_the_longest(qa, qb, V, A):
    m = min_time_motion(qa, qb, V, A)
    expected = []
    for i in range(3):
        delta = np.mod(qb[i] - qa[i] + np.pi, 2 * np.pi) - np.pi  # the shorter way round
        assert same_angles(m.delta[i], delta, atol=1e-12) and abs(m.delta[i]) <= np.pi
        expected.append(closed_form(m.delta[i], V[i], A[i])[0])
    np.testing.assert_allclose(m.joint_times, expected, rtol=1e-12)
    assert m.T == max(m.joint_times)
    assert m.within_bounds(V, A)
    t = np.linspace(0, m.T, 4001)
    q, qd, qdd = m.sample(t)
    assert q.shape == qd.shape == qdd.shape == (len(t), 3)
    assert np.all(np.abs(qd) <= np.array(V) * (1 + 1e-9))
    assert np.all(np.abs(qdd) <= np.array(A) * (1 + 1e-9))
    assert same_angles(q[-1], qb, atol=1e-9)
    np.testing.assert_allclose(q[0], qa, atol=0)


@given(configuration, configuration, bounds3, bounds3)
def test_coordinated_motion_ends_every_joint_at_the_common_minimum_time_in_the_same_place(
        qa, qb, V, A):
    fastest = min_time_motion(qa, qb, V, A)
    m = coordinated_motion(qa, qb, V, A)
    assert m.T == fastest.T
    np.testing.assert_array_equal(m.joint_times, fastest.T)
    assert m.within_bounds(V, A)
    for profile, d, v, a in zip(m.profiles, fastest.delta, V, A, strict=True):
        check_rest_to_rest(profile.sample, d, m.T, v, a, n=2001)
    # the joint that sets the time is not slowed: it keeps its own fastest profile and case
    slowest = int(np.argmax(fastest.joint_times))
    assert m.profiles[slowest].case == fastest.profiles[slowest].case
    t = np.linspace(0, m.T, 2001)
    q_fast, _, _ = fastest.sample(t)
    q_coord, qd_coord, _ = m.sample(t)
    # the same final configuration, at the same (minimum) time ...
    np.testing.assert_allclose(q_coord[-1], q_fast[-1], atol=1e-9)
    np.testing.assert_allclose(qd_coord[-1], 0.0, atol=1e-9 * max(V))
    # ... along a different trajectory whenever some moving joint had time to spare: the
    # minimum-time trajectory is not unique
    slack = (fastest.joint_times < fastest.T * (1 - 1e-6)) & (fastest.delta != 0)
    if slack.any():
        assert np.abs(q_coord - q_fast)[:, slack].max() > 0


def test_coordinated_motion_with_a_longer_time_and_its_rejection_of_a_shorter_one():
    V, A = np.array([1.0, 2.0, 3.0]), np.array([1.0, 1.0, 1.0])
    qa, qb = [0.0, 0.0, 0.0], [1.0, -2.0, 0.5]
    fastest = min_time_motion(qa, qb, V, A)
    slow = coordinated_motion(qa, qb, V, A, T=2 * fastest.T)
    np.testing.assert_array_equal(slow.joint_times, 2 * fastest.T)
    for profile, d, v, a in zip(slow.profiles, fastest.delta, V, A, strict=True):
        check_rest_to_rest(profile.sample, d, slow.T, v, a)
    with pytest.raises(ValueError, match=r"^T must be at least the minimum time"):
        coordinated_motion(qa, qb, V, A, T=0.9 * fastest.T)


def test_within_bounds_is_false_against_tighter_bounds():
    V, A = np.array([1.0, 1.0, 1.0]), np.array([2.0, 2.0, 2.0])
    m = min_time_motion([0, 0, 0], [2.0, 0.1, -1.0], V, A)
    assert m.within_bounds(V, A)
    assert not m.within_bounds(V * 0.9, A)
    assert not m.within_bounds(V, A * 0.9)


@pytest.mark.parametrize("function", [min_time_motion, coordinated_motion])
def test_motions_reject_bad_configurations_and_bounds_naming_the_argument(function):
    good = ([0.0, 0.0, 0.0], [1.0, 1.0, 1.0], 1.0, 1.0)
    cases = [
        ((np.nan, 0, 0), None, None, None, r"^q_start must be finite"),
        (None, (0, np.inf, 0), None, None, r"^q_goal must be finite"),
        (None, (0, 0), None, None, r"^q_goal must be 3 finite numbers"),
        (None, None, 0.0, None, r"^V must be positive finite"),
        (None, None, [1.0, -1.0, 1.0], None, r"^V must be positive finite"),
        (None, None, [1.0, 1.0], None, r"^V must hold 3 values"),
        (None, None, None, np.nan, r"^A must be positive finite"),
        (None, None, None, [1.0, 1.0, np.inf], r"^A must be positive finite"),
    ]
    for *arguments, message in cases:
        args = [g if a is None else a for a, g in zip(arguments, good, strict=True)]
        with pytest.raises(ValueError, match=message):
            function(*args)


def test_motion_sample_is_vectorised_over_time():
    rng = np.random.default_rng(SEED + 30)
    m = min_time_motion(rng.uniform(-3, 3, 3), rng.uniform(-3, 3, 3), 1.0, 1.0)
    t = np.linspace(0, m.T, 50)
    q, qd, qdd = m.sample(t)
    for k, tk in enumerate(t):
        qk, qdk, qddk = m.sample(tk)
        np.testing.assert_array_equal(qk[0], q[k])
        np.testing.assert_array_equal(qdk[0], qd[k])
        np.testing.assert_array_equal(qddk[0], qdd[k])
