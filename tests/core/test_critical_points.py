"""The critical points of H over the torus (q2, q3): the exam's arm's numbers, and for any
lengths a vanishing gradient, the Hessian's signature, the Morse count, the symmetry
H(-q) = H(q) and a brute-force search of the whole torus -- all from eq. (1) written out again
(tests/support/arms.py) and finite differences, not from the package's derivatives."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from scipy import ndimage
from support.arms import NAMED_LENGTHS, SEED, angle_difference, exam_H, lengths, random_lengths

from planar3r import Planar3R
from planar3r.core.manipulability import (
    critical_points,
    gradient_and_hessian_of_squared,
    max_manipulability,
    saddle_ridges,
)


def exam_H2(l, q2, q3):
    return exam_H(*l, q2, q3) ** 2


def fd_gradient(l, q, h=1e-5):
    """Central differences of eq. (1) squared, m^4/rad."""
    q2, q3 = q
    return np.array([(exam_H2(l, q2 + h, q3) - exam_H2(l, q2 - h, q3)) / (2 * h),
                     (exam_H2(l, q2, q3 + h) - exam_H2(l, q2, q3 - h)) / (2 * h)])


def fd_hessian(l, q, h=1e-4):
    columns = [(fd_gradient(l, q + e) - fd_gradient(l, q - e)) / (2 * h)
               for e in (np.array([h, 0.0]), np.array([0.0, h]))]
    return np.column_stack(columns)


def scale_of(l):
    l1, l2, l3 = l
    return (l1 * l2 + l1 * l3 + l2 * l3) ** 2


def gradient_indices(l, n=400):
    """Brute force over the whole torus: the index (winding number of the gradient of H^2,
    by finite differences of eq. (1) on an n x n periodic grid) of every grid cell.
    A cell of index +1 holds a maximum or a minimum, -1 a saddle, 0 (usually) none."""
    step = 2 * np.pi / n
    axis = np.linspace(-np.pi, np.pi, n, endpoint=False) + step / 3  # no node on 0 or pi
    f = exam_H2(l, axis[:, None], axis[None, :])
    g2 = (np.roll(f, -1, 0) - np.roll(f, 1, 0)) / (2 * step)
    g3 = (np.roll(f, -1, 1) - np.roll(f, 1, 1)) / (2 * step)
    theta = np.arctan2(g3, g2)
    corners = [theta, np.roll(theta, -1, 0), np.roll(np.roll(theta, -1, 0), -1, 1),
               np.roll(theta, -1, 1), theta]
    turn = sum(angle_difference(b, a) for a, b in zip(corners[:-1], corners[1:], strict=True))
    return axis, np.rint(turn / (2 * np.pi)).astype(int)


# ------------------------------------------------------------------ the exam's arm, by number


def test_the_exam_arm_has_two_peaks_six_saddles_and_the_four_singular_zeros():
    points = critical_points(1.0, 0.5, 0.25)
    expected_saddles = [((35.65, -110.19), 0.380), ((84.44, 156.39), 0.330),
                        ((150.92, 123.27), 0.179)]
    assert [p.kind for p in points.points] == ["maximum"] * 2 + ["saddle"] * 6 + ["minimum"] * 4
    for k, ((q2, q3), H) in enumerate(expected_saddles):
        for sign, saddle in zip((1, -1), points.saddles[2 * k: 2 * k + 2], strict=True):
            np.testing.assert_allclose(np.degrees(saddle.q), [sign * q2, sign * q3], atol=0.005)
            assert saddle.value == pytest.approx(H, abs=0.0005)
            assert exam_H(1.0, 0.5, 0.25, *saddle.q) == pytest.approx(saddle.value, rel=1e-12)
    best = max_manipulability(1.0, 0.5, 0.25)
    for peak, q in zip(points.maxima, best.configurations, strict=True):
        np.testing.assert_allclose(peak.q, q, atol=1e-7)
        assert peak.value == pytest.approx(best.value, rel=1e-12)
    zeros = {tuple(np.round(np.degrees(p.q)).astype(int)) for p in points.minima}
    assert zeros == {(0, 0), (0, 180), (180, 0), (180, 180)}
    assert all(p.value < 1e-15 for p in points.minima)


def test_on_the_line_q2_0_the_only_critical_points_are_the_zeros():
    points = critical_points(1.0, 0.5, 0.25)
    on_line = [p for p in points.points if abs(angle_difference(p.q[0], 0.0)) < 1e-9]
    assert {p.kind for p in on_line} == {"minimum"}
    assert all(p.value < 1e-15 for p in on_line)


def test_the_highest_pass_between_the_exam_peaks_is_the_saddle_pair_at_H_0_380():
    points = critical_points(1.0, 0.5, 0.25)
    ridges = points.ridges()
    assert [r.is_pass for r in ridges] == [True, True, False, False, True, True]
    # Independent truth: the superlevel set {H >= c} on a fine periodic grid joins the two
    # peaks just below the highest pass and separates them just above it.
    highest = max(r.saddle.value for r in ridges if r.is_pass)
    assert highest == pytest.approx(0.3804, abs=1e-4)
    assert peaks_connected((1.0, 0.5, 0.25), points.maxima, highest - 0.005)
    assert not peaks_connected((1.0, 0.5, 0.25), points.maxima, highest + 0.005)


def peaks_connected(l, maxima, level, n=720) -> bool:
    """Whether the two maxima lie in one connected piece of {H >= level} on the torus."""
    axis = np.linspace(-np.pi, np.pi, n, endpoint=False)
    labels, count = ndimage.label(exam_H(*l, axis[:, None], axis[None, :]) >= level)
    parent = list(range(count + 1))

    def root(a):
        while parent[a] != a:
            a = parent[a]
        return a

    edges = np.concatenate([np.column_stack([labels[0], labels[-1]]),
                            np.column_stack([labels[:, 0], labels[:, -1]])])
    for a, b in np.unique(edges[(edges > 0).all(axis=1)], axis=0):  # pairs of pieces
        parent[root(a)] = root(b)
    ends = [labels[np.argmin(np.abs(angle_difference(axis, p.q[0]))),
                   np.argmin(np.abs(angle_difference(axis, p.q[1])))] for p in maxima]
    return root(ends[0]) == root(ends[1])


def test_every_ridge_climbs_from_its_saddle_to_a_peak_and_never_below_the_saddle():
    l = (1.0, 0.5, 0.25)
    points = critical_points(*l)
    for ridge in points.ridges():
        for path, peak in zip(ridge.paths, ridge.peaks, strict=True):
            assert peak >= 0
            H = exam_H(*l, path[:, 0], path[:, 1])
            assert np.all(np.diff(H) > -1e-9)            # uphill all the way
            assert H[0] == pytest.approx(ridge.saddle.value, rel=1e-12)
            np.testing.assert_allclose(angle_difference(path[-1], points.maxima[peak].q), 0,
                                       atol=1e-12)
            assert np.abs(np.diff(path, axis=0)).max() < 0.05   # continuous, not wrapped


# ------------------------------------------------------------------ any lengths, by property


@given(lengths)
def test_critical_points_have_no_slope_the_right_curvature_and_satisfy_the_morse_count(l):
    points = critical_points(*l)
    scale = scale_of(l)
    assert points.euler_characteristic == 0
    assert not points.of_kind("degenerate")
    assert len(points.minima) >= 4 and len(points.maxima) >= 2
    for p in points.points:
        assert np.abs(fd_gradient(l, p.q)).max() < 1e-6 * scale
        assert p.value == pytest.approx(exam_H(*l, *p.q), rel=1e-9, abs=1e-12 * np.sqrt(scale))
        curv = np.linalg.eigvalsh(fd_hessian(l, p.q))
        signs = {"maximum": (-1, -1), "saddle": (-1, 1), "minimum": (1, 1)}[p.kind]
        assert tuple(np.sign(curv)) == signs, (p, curv)
        np.testing.assert_allclose(p.curvatures, curv, atol=1e-5 * scale)


@given(lengths)
def test_critical_points_come_in_pairs_q_and_minus_q_of_equal_H_and_kind(l):
    points = critical_points(*l)
    for p in points.points:
        mirrors = [m for m in points.points
                   if np.abs(angle_difference(m.q, -p.q)).max() < 1e-7]
        assert len(mirrors) == 1
        assert mirrors[0].kind == p.kind
        assert mirrors[0].value == pytest.approx(p.value, rel=1e-9, abs=1e-15)


@pytest.mark.parametrize("name", ["exam", "equal", "long-last-link", "l1-shorter-than-l2",
                                  "long-middle-link", "secondary-disk-and-annulus"])
def test_a_brute_force_search_of_the_torus_finds_no_critical_point_that_was_missed(name):
    l = NAMED_LENGTHS[name]
    check_against_brute_force(l)


def test_brute_force_agrees_for_random_lengths():
    rng = np.random.default_rng(SEED + 40)
    for l in random_lengths(rng, 6):
        check_against_brute_force(tuple(l))


def check_against_brute_force(l):
    axis, index = gradient_indices(l)
    step = 2 * np.pi / len(axis)
    points = critical_points(*l)
    assert np.count_nonzero(index) == len(points.points), (l, np.count_nonzero(index))
    assert index.sum() == points.euler_characteristic == 0
    cells = np.argwhere(index != 0)
    for p in points.points:
        # the cell holding p (its lower-left corner within one step below p on each axis)
        offsets = np.mod(p.q[None, :] - axis[cells], 2 * np.pi)
        inside = np.all((offsets >= -1e-9) & (offsets <= step * (1 + 1e-9)), axis=1)
        assert inside.any(), (l, p)
        i, j = cells[np.argmax(inside)]
        assert index[i, j] == (-1 if p.kind == "saddle" else 1), (l, p)


def test_the_highest_maximum_is_the_global_maximum_of_max_manipulability():
    rng = np.random.default_rng(SEED + 41)
    for l in random_lengths(rng, 10):
        points = critical_points(*l)
        best = max_manipulability(*l)
        assert points.maxima[0].value == pytest.approx(best.value, rel=1e-10)


def test_gradient_and_hessian_match_finite_differences_of_eq_1():
    rng = np.random.default_rng(SEED + 42)
    for l in random_lengths(rng, 5):
        q = rng.uniform(-np.pi, np.pi, size=(20, 2))
        g, h = gradient_and_hessian_of_squared(*l, q[:, 0], q[:, 1])
        for k in range(len(q)):
            np.testing.assert_allclose(g[k], fd_gradient(l, q[k]), atol=1e-6 * scale_of(l))
            np.testing.assert_allclose(h[k], fd_hessian(l, q[k]), atol=1e-5 * scale_of(l))


def test_the_arm_offers_its_critical_points_and_bad_arguments_are_named():
    arm = Planar3R(1.0, 0.5, 0.25)
    assert len(arm.manipulability_critical_points().saddles) == 6
    with pytest.raises(ValueError, match=r"^starts must be an integer of at least 8"):
        critical_points(1.0, 0.5, 0.25, starts=4)
    with pytest.raises(ValueError, match=r"^l2 must be a positive finite length"):
        critical_points(1.0, -0.5, 0.25)
    points = critical_points(1.0, 0.5, 0.25)
    with pytest.raises(ValueError, match=r"^step must be"):
        saddle_ridges(1.0, 0.5, 0.25, points.saddles[0], points.maxima, step=0.0)
