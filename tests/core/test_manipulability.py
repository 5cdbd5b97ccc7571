"""The manipulability index H and its global maximum, checked against sqrt(det(J J^T)) of the
Jacobian, the exam's eq. (1) written out again, and dense brute-force grids."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from support.arms import SEED, angle, angle_difference, exam_H, lengths, random_lengths, same_angles

from planar3r import Planar3R
from planar3r.core.manipulability import manipulability, manipulability_squared, max_manipulability


def sqrt_det_J_JT(arm: Planar3R, q) -> np.ndarray:
    J = arm.jacobian(q)
    return np.sqrt(np.clip(np.linalg.det(J @ np.swapaxes(J, -1, -2)), 0.0, None))


def fine_grid_maximum(l1, l2, l3, n: int = 901) -> float:
    """Brute force: the largest H on an n x n grid over [-pi, pi]^2 (step 0.007 rad for 901)."""
    axis = np.linspace(-np.pi, np.pi, n)
    return float(exam_H(l1, l2, l3, axis[:, None], axis[None, :]).max())


# --------------------------------------------------------------------------- the index H


def test_closed_form_H_equals_sqrt_det_J_JT_for_random_lengths_and_configurations():
    rng = np.random.default_rng(SEED + 10)
    for l in random_lengths(rng, 40):
        arm = Planar3R(*l)
        q = rng.uniform(-np.pi, np.pi, size=(200, 3))
        H = arm.manipulability(q[:, 1], q[:, 2])
        scale = (l.sum()) ** 2
        np.testing.assert_allclose(H, sqrt_det_J_JT(arm, q), rtol=1e-7, atol=1e-7 * scale)
        np.testing.assert_allclose(H, exam_H(*l, q[:, 1], q[:, 2]), rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(manipulability_squared(*l, q[:, 1], q[:, 2]), H**2,
                                   rtol=1e-12, atol=1e-14 * scale**2)


def test_H_squared_is_the_sum_of_the_squared_2x2_minors_of_J():
    # footnote 2 of the exam (Cauchy-Binet): det(J J^T) = m12^2 + m13^2 + m23^2
    rng = np.random.default_rng(SEED + 11)
    arm = Planar3R(0.9, 1.4, 0.35)
    q = rng.uniform(-np.pi, np.pi, size=(300, 3))
    J = arm.jacobian(q)
    pairs = ((0, 1), (0, 2), (1, 2))
    minors = [J[:, 0, i] * J[:, 1, j] - J[:, 0, j] * J[:, 1, i] for i, j in pairs]
    H2 = manipulability_squared(*arm.lengths, q[:, 1], q[:, 2])
    np.testing.assert_allclose(H2, sum(m**2 for m in minors), rtol=1e-10, atol=1e-14)


@given(lengths, angle, angle)
def test_H_from_the_jacobian_does_not_depend_on_q1(l, q2, q3):
    arm = Planar3R(*l)
    q1 = np.linspace(-np.pi, np.pi, 25)
    q = np.column_stack([q1, np.full_like(q1, q2), np.full_like(q1, q3)])
    H = sqrt_det_J_JT(arm, q)
    scale = sum(l) ** 2
    np.testing.assert_allclose(H, H[0], rtol=0, atol=1e-7 * scale)
    assert float(arm.manipulability(q2, q3)) == pytest.approx(float(H[0]), abs=1e-7 * scale)


@given(lengths, angle, angle)
def test_H_is_symmetric_under_negating_q2_and_q3(l, q2, q3):
    H = manipulability(*l, q2, q3)
    assert float(manipulability(*l, -q2, -q3)) == pytest.approx(float(H), rel=1e-12, abs=1e-15)


def test_manipulability_broadcasts_a_grid_of_q2_and_q3():
    q2 = np.linspace(-np.pi, np.pi, 7)
    q3 = np.linspace(-1, 1, 5)
    H = Planar3R(1, 0.5, 0.25).manipulability(q2[:, None], q3[None, :])
    assert H.shape == (7, 5)
    np.testing.assert_allclose(H, exam_H(1, 0.5, 0.25, q2[:, None], q3[None, :]), atol=1e-15)


def test_manipulability_rejects_nan_angles_naming_them():
    arm = Planar3R(1, 0.5, 0.25)
    with pytest.raises(ValueError, match=r"^q2 must be finite"):
        arm.manipulability(np.nan, 0.0)
    with pytest.raises(ValueError, match=r"^q3 must be finite"):
        arm.manipulability(0.0, [0.0, np.inf])


# --------------------------------------------------------------------------- singularities


def test_the_jacobian_loses_rank_exactly_at_the_four_singular_configurations_for_any_lengths():
    rng = np.random.default_rng(SEED + 12)
    axis = np.linspace(-np.pi, np.pi, 121)
    Q2, Q3 = np.meshgrid(axis, axis, indexing="ij")
    grid = np.stack([np.zeros_like(Q2), Q2, Q3], axis=-1)
    near = np.zeros(Q2.shape, dtype=bool)  # within 0.1 rad of one of {0, pi}^2
    for q2, q3 in [(0, 0), (0, np.pi), (np.pi, 0), (np.pi, np.pi)]:
        near |= (np.abs(angle_difference(Q2, q2)) < 0.1) & (np.abs(angle_difference(Q3, q3)) < 0.1)
    for l in random_lengths(rng, 12):
        arm = Planar3R(*l)
        singular = arm.singular_configurations()
        assert {tuple(np.round(np.degrees(s)).astype(int)) for s in singular} == {
            (0, 0), (0, 180), (180, 0), (180, 180)}
        for q2, q3 in singular:
            for q23 in [(q2, q3), (-q2, -q3)]:  # -pi is the same angle as pi
                q = np.array([rng.uniform(-np.pi, np.pi), *q23])
                sigma = np.linalg.svd(arm.jacobian(q), compute_uv=False)
                assert sigma[-1] < 1e-12 * l.sum()
                assert float(arm.manipulability(*q23)) < 1e-12 * l.sum() ** 2
        # and nowhere else: on a grid, H is small only near {0, pi}^2
        H = sqrt_det_J_JT(arm, grid)
        assert not np.any((H < 1e-4 * H.max()) & ~near)


# --------------------------------------------------------------------------- global maximum


def test_max_manipulability_is_at_least_a_dense_grid_and_within_1e_4_of_it_for_random_lengths():
    rng = np.random.default_rng(SEED + 13)
    for l in random_lengths(rng, 10):
        best = max_manipulability(*l)
        grid = fine_grid_maximum(*l)
        assert best.value >= grid - 1e-12 * best.value
        assert best.value - grid <= 1e-4 * best.value
        assert best.value >= best.grid_value
        assert best.accuracy <= 1e-8
        # the reported value is H at the reported configurations (by the exam's formula)
        for q2, q3 in best.configurations:
            assert exam_H(*l, q2, q3) == pytest.approx(best.value, rel=1e-12)


def test_max_manipulability_is_a_local_maximum_to_its_stated_accuracy():
    # brute force around the optimum: no nearby point beats the value by more than `accuracy`
    rng = np.random.default_rng(SEED + 14)
    for l in [(1.0, 0.5, 0.25), *random_lengths(rng, 5)]:
        best = max_manipulability(*l)
        q2, q3 = best.configurations[0]
        for radius in (1e-2, 1e-4, 1e-6):
            offsets = np.linspace(-radius, radius, 41)
            H = exam_H(*l, q2 + offsets[:, None], q3 + offsets[None, :])
            assert H.max() <= best.value + best.accuracy + 1e-15


def test_max_manipulability_reports_the_two_symmetric_maximisers_positive_q2_first():
    rng = np.random.default_rng(SEED + 15)
    for l in random_lengths(rng, 8):
        best = max_manipulability(*l)
        assert best.configurations.shape == (2, 2)
        np.testing.assert_allclose(best.configurations[1], -best.configurations[0], atol=0)
        assert best.configurations[0, 0] >= 0
        assert np.all(np.abs(best.configurations) <= np.pi)
        # the grid point it started from is in the basin of one of the two
        start = best.grid_configuration
        distance = min(np.abs(angle_difference(start, c)).max() for c in best.configurations)
        assert distance < 0.2


@pytest.mark.parametrize("ell", [0.1, 0.5, 2.0, 7.3])
def test_equal_links_have_a_maximiser_independent_of_the_length_and_H_scaling_as_its_square(ell):
    unit = max_manipulability(1.0, 1.0, 1.0)
    scaled = max_manipulability(ell, ell, ell)
    assert same_angles(scaled.configurations, unit.configurations, atol=1e-6)
    assert scaled.value == pytest.approx(ell**2 * unit.value, rel=1e-12)
    assert fine_grid_maximum(ell, ell, ell) == pytest.approx(ell**2 * unit.value, rel=1e-4)


def test_a_coarser_starting_grid_finds_the_same_maximum():
    l = (0.8, 1.1, 0.6)
    fine = max_manipulability(*l)
    coarse = max_manipulability(*l, step=0.2)
    assert coarse.value == pytest.approx(fine.value, rel=1e-12)
    assert same_angles(coarse.configurations, fine.configurations, atol=1e-6)



def test_a_remembered_maximum_is_the_one_computed_afresh_and_cannot_be_changed():
    # A live explorer asks for the same arm's maximum at every step: it is remembered. What it
    # hands back must be what a fresh computation gives, for each arm and step apart.
    from planar3r.core.manipulability import maximum

    arms = [(0.9, 0.7, 0.35), (0.9, 0.7, 0.36), (0.9 * 2.0**40, 0.7 * 2.0**40, 0.35 * 2.0**40)]
    first = [max_manipulability(*l) for l in arms] + [max_manipulability(*arms[0], step=0.1)]
    maximum.forget_maxima()
    fresh = [max_manipulability(*l) for l in arms] + [max_manipulability(*arms[0], step=0.1)]
    for was, now, l in zip(first, fresh, [*arms, arms[0]], strict=True):
        assert (was.value, was.accuracy, was.grid_value) == (now.value, now.accuracy,
                                                             now.grid_value)
        assert np.array_equal(was.configurations, now.configurations)
        assert np.array_equal(was.grid_configuration, now.grid_configuration)
        assert exam_H(*l, *was.configurations[0]) == pytest.approx(was.value, rel=1e-12)
    assert first[0].value != first[1].value  # a length 1 cm apart: another arm
    assert first[3].grid_value != first[0].grid_value  # another starting grid
    assert max_manipulability(*arms[0]) is max_manipulability(*arms[0])
    with pytest.raises(ValueError, match="read-only"):
        first[0].configurations[0, 0] = 0.0
    with pytest.raises(ValueError, match="read-only"):
        first[0].grid_configuration[0] = 0.0


# -- how round the ellipse is: condition number and isotropy ----------------------------------

def test_condition_number_and_isotropy_are_the_ratio_of_the_semi_axes_from_J_JT():
    """sigma_1^2, sigma_2^2 are the eigenvalues of J J^T: (tr -+ sqrt(tr^2 - 4 det)) / 2, so the
    ratio comes from the trace (the sum of the squared entries) and H^2 = det, without an SVD."""
    from planar3r.core.manipulability import condition_number, isotropy

    rng = np.random.default_rng(SEED + 41)
    L = random_lengths(rng, 200, high=2.0)
    q = rng.uniform(-np.pi, np.pi, (200, 3))
    J = np.stack([Planar3R(*l).jacobian(qq) for l, qq in zip(L, q, strict=True)])
    trace = (J**2).sum(axis=(-1, -2))
    det = exam_H(*L.T, q[:, 1], q[:, 2]) ** 2
    root = np.sqrt(np.maximum(trace**2 - 4 * det, 0))
    ratio = np.sqrt((trace - root) / (trace + root))
    np.testing.assert_allclose(isotropy(J), ratio, atol=1e-7)
    np.testing.assert_allclose(condition_number(J) * isotropy(J), 1.0, rtol=1e-12)
    assert condition_number(J).min() >= 1 and isotropy(J).max() <= 1
    # scale-free: doubling every link changes H by 4 and the ratio not at all
    np.testing.assert_allclose(isotropy(2 * J), isotropy(J), rtol=1e-12)


def test_the_ellipse_is_a_segment_exactly_at_the_singular_pairs_for_any_arm():
    from planar3r.core.manipulability import condition_number, isotropy

    rng = np.random.default_rng(SEED + 42)
    for l in random_lengths(rng, 30, high=2.0):
        arm = Planar3R(*l)
        for q2, q3 in arm.singular_configurations():
            J = arm.jacobian([0.3, q2, q3])
            assert isotropy(J) < 1e-12 and condition_number(J) > 1e11
