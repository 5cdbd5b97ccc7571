"""Primary, auxiliary and secondary workspaces against brute force: sampled configurations for the
primary one, reachability of the whole wrist circle for the secondary one."""

from __future__ import annotations

import numpy as np
import pytest
from support.arms import (
    NAMED_LENGTHS,
    SEED,
    every_orientation_reachable,
    exam_fk,
    random_lengths,
    runs_of_true,
)

from planar3r import Planar3R, Region
from planar3r.core.workspace import primary_workspace, secondary_workspace, two_link_workspace

RANDOM_LENGTHS = [tuple(l) for l in random_lengths(np.random.default_rng(SEED + 20), 10)]
ALL_LENGTHS = list(NAMED_LENGTHS.values()) + RANDOM_LENGTHS
IDS = list(NAMED_LENGTHS) + [f"random-{i}" for i in range(len(RANDOM_LENGTHS))]


def sampled_radii(l1, l2, l3, rng, n: int = 400) -> tuple[np.ndarray, float]:
    """Distances from the base of the end-effector over ``n x n`` configurations, one random
    ``(q2, q3)`` in each cell of a grid over [-pi, pi]^2 (stratified sampling), random ``q1``.

    Also returns how far (m) any reachable distance can be from the nearest sample: every
    ``(q2, q3)`` is within a cell diagonal ``sqrt(2) h`` of a sample, and the tip moves by at most
    ``hypot(l2 + l3, l3)`` per radian of ``(q2, q3)`` (Cauchy-Schwarz on the Jacobian columns).
    """
    cell = 2 * np.pi / n
    corner = -np.pi + cell * np.arange(n)
    q2 = corner[:, None] + cell * rng.random((n, n))
    q3 = corner[None, :] + cell * rng.random((n, n))
    q1 = rng.uniform(-np.pi, np.pi, size=(n, n))
    pose = exam_fk(l1, l2, l3, np.stack([q1, q2, q3], axis=-1))
    resolution = np.hypot(l2 + l3, l3) * np.sqrt(2) * cell
    return np.hypot(pose[..., 0], pose[..., 1]).ravel(), float(resolution)


def assert_sampled_radii_fill(radii: np.ndarray, resolution: float, region: Region) -> None:
    """All sampled radii inside the single annulus of ``region`` (to round-off), and filling it:
    min and max within ``resolution`` of its bounds, no gap wider than twice that."""
    assert len(region.annuli) == 1
    inner, outer = region.annuli[0]
    tol = 1e-12 * max(outer, 1.0)
    assert radii.min() >= inner - tol
    assert radii.max() <= outer + tol
    assert radii.min() - inner <= resolution
    assert outer - radii.max() <= resolution
    assert np.diff(np.sort(radii)).max() <= 2 * resolution
    assert np.all(region.contains(radii, 0.0))


# --------------------------------------------------------------------------- primary workspace


@pytest.mark.parametrize("l", ALL_LENGTHS, ids=IDS)
def test_primary_workspace_matches_brute_force_sampling_for_any_lengths(l):
    rng = np.random.default_rng(SEED + 21)
    region = Planar3R(*l).primary_workspace()
    radii, resolution = sampled_radii(*l, rng)
    assert resolution < 0.03 * sum(l)
    assert_sampled_radii_fill(radii, resolution, region)


@pytest.mark.parametrize("l", ALL_LENGTHS[:8], ids=IDS[:8])
def test_two_link_auxiliary_workspace_matches_brute_force_sampling(l):
    rng = np.random.default_rng(SEED + 22)
    l1, l2 = l[0], l[1]
    q = rng.uniform(-np.pi, np.pi, size=(50_000, 2))
    q[:8] = [[0, 0], [0, np.pi], [1, 0], [1, np.pi], [2, 1e-3], [2, np.pi - 1e-3], [-1, 2], [3, 3]]
    radii = np.hypot(l1 * np.cos(q[:, 0]) + l2 * np.cos(q[:, 0] + q[:, 1]),
                     l1 * np.sin(q[:, 0]) + l2 * np.sin(q[:, 0] + q[:, 1]))
    region = two_link_workspace(l1, l2)
    assert region == Planar3R(*l).auxiliary_workspace()
    (inner, outer), = region.annuli
    assert radii.min() == pytest.approx(inner, abs=1e-12) and radii.max() == pytest.approx(outer)
    assert np.all(region.contains(radii, 0.0))


def test_primary_workspace_has_no_hole_for_equal_links_and_a_hole_for_one_long_link():
    assert primary_workspace(1, 1, 1).annuli == ((0.0, 3.0),)
    (inner, outer), = primary_workspace(0.1, 0.2, 2.0).annuli  # long last link: 2 - 0.3
    assert (inner, outer) == (pytest.approx(1.7), pytest.approx(2.3))
    (inner, _), = primary_workspace(0.2, 1.5, 0.3).annuli  # long middle link: 1.5 - 0.5
    assert inner == pytest.approx(1.0)


# --------------------------------------------------------------------------- secondary workspace


@pytest.mark.parametrize("l", ALL_LENGTHS, ids=IDS)
def test_secondary_workspace_matches_brute_force_for_any_lengths(l):
    rng = np.random.default_rng(SEED + 23)
    region = Planar3R(*l).secondary_workspace()
    rho = np.concatenate([np.linspace(0, sum(l) + 0.1, 501), rng.uniform(0, sum(l), 100)])
    margin = every_orientation_reachable(*l, rho)
    clear = np.abs(margin) > 1e-9 * sum(l)  # skip radii on a boundary, up to round-off
    assert clear.mean() > 0.95
    theta = rng.uniform(-np.pi, np.pi, size=rho.shape)  # rotational symmetry around the base
    contains = region.contains(rho * np.cos(theta), rho * np.sin(theta))
    np.testing.assert_array_equal(contains[clear], margin[clear] >= 0)


@pytest.mark.parametrize(
    ("l", "shape"),
    [
        (NAMED_LENGTHS["secondary-annulus"], "annulus"),
        (NAMED_LENGTHS["l1-shorter-than-l2"], "annulus"),
        (NAMED_LENGTHS["secondary-disk"], "disk"),
        (NAMED_LENGTHS["equal-unit"], "disk"),
        (NAMED_LENGTHS["secondary-disk-and-annulus"], "disk + annulus"),
        (NAMED_LENGTHS["secondary-empty"], "empty"),
        (NAMED_LENGTHS["long-last-link"], "empty"),
        (NAMED_LENGTHS["secondary-empty-wrist-circle-too-wide"], "empty"),
    ],
)
def test_secondary_workspace_takes_each_of_its_four_shapes_as_brute_force_sees_it(l, shape):
    region = secondary_workspace(*l)
    assert region.describe() == shape
    # the shape the brute force sees: runs of radii where every orientation is reachable
    rho = np.linspace(0, sum(l), 1001)
    runs = runs_of_true(every_orientation_reachable(*l, rho) >= -1e-12)
    brute = ["disk" if rho[a] == 0 else "annulus" for a, _ in runs]
    assert (" + ".join(brute) or "empty") == shape
    assert len(runs) == len(region.annuli)
    for (a, b), (inner, outer) in zip(runs, region.annuli, strict=True):
        step = rho[1]
        assert rho[a] == pytest.approx(inner, abs=step) and rho[b] == pytest.approx(outer, abs=step)


@pytest.mark.parametrize("l", list(NAMED_LENGTHS.values()), ids=list(NAMED_LENGTHS))
def test_secondary_workspace_points_have_inverse_kinematics_for_every_orientation(l):
    arm = Planar3R(*l)
    region = arm.secondary_workspace()
    phis = np.linspace(-np.pi, np.pi, 49)
    for inner, outer in region.annuli:
        for rho in np.linspace(inner, outer, 4):
            for phi in phis:
                solutions = arm.ik(rho, 0.0, phi)
                assert len(solutions) >= 1, (rho, phi)
                np.testing.assert_allclose(arm.fk(solutions)[:, :2], [[rho, 0.0]] * len(solutions),
                                           atol=1e-9 * sum(l))
    # and just outside it, some orientation is out of reach
    edges = [r for a, b in region.annuli for r in (a - 1e-3, b + 1e-3) if r > 0]
    for rho in edges:
        if not region.contains(rho, 0.0):
            assert any(len(arm.ik(rho, 0.0, phi)) == 0 for phi in phis), rho


@pytest.mark.parametrize("l", ALL_LENGTHS, ids=IDS)
def test_secondary_workspace_lies_inside_the_primary_workspace(l):
    primary, secondary = primary_workspace(*l), secondary_workspace(*l)
    for inner, outer in secondary.annuli:
        rho = np.linspace(inner, outer, 101)
        assert np.all(primary.contains(rho, 0.0))
    assert secondary.area <= primary.area


# --------------------------------------------------------------------------- Region


@pytest.mark.parametrize("l", ALL_LENGTHS[:13], ids=IDS[:13])
def test_workspace_area_matches_monte_carlo(l):
    rng = np.random.default_rng(SEED + 24)
    n = 200_000
    for region in (primary_workspace(*l), secondary_workspace(*l)):
        R = sum(l)
        xy = rng.uniform(-R, R, size=(n, 2))
        fraction = region.contains(xy[:, 0], xy[:, 1]).mean()
        sigma = np.sqrt(max(fraction * (1 - fraction), 1 / n) / n) * 4 * R**2
        assert region.area == pytest.approx(fraction * 4 * R**2, abs=5 * sigma)


def test_area_of_the_exam_workspaces_in_closed_form():
    arm = Planar3R(1, 0.5, 0.25)
    assert arm.primary_workspace().area == pytest.approx(np.pi * (1.75**2 - 0.25**2))  # 3 pi
    assert arm.secondary_workspace().area == pytest.approx(np.pi * (1.25**2 - 0.75**2))  # pi
    assert secondary_workspace(0.5, 0.25, 1).area == 0.0


def test_region_contains_its_boundaries_and_broadcasts():
    region = Region(((0.0, 0.3), (0.7, 1.3)))
    x = np.array([[0.0, 0.3, 0.3 + 1e-9, 0.5], [0.7 - 1e-9, 0.7, 1.3, 1.3 + 1e-9]])
    expected = [[True, True, False, False], [False, True, True, False]]
    np.testing.assert_array_equal(region.contains(x, 0.0), expected)
    assert region.contains(0.0, 1.0).shape == ()
    assert Region(()).is_empty and not Region(()).contains([0.0, 1.0], 0.0).any()
    assert not region.is_empty


def test_exactly_balanced_lengths_keep_their_zero_width_pieces_despite_round_off():
    # l3 + |l1 - l2| = l1 + l2 - l3 exactly in decimals (0.3), but not in binary floating point.
    # Independent truth: at rho = 0.3 the wrist circle spans [0.15, 0.45] = [ra, Ra] exactly, and
    # at the base it is the circle of radius 0.15 = ra: both are in the secondary workspace.
    region = Planar3R(0.3, 0.15, 0.15).secondary_workspace()
    assert region.contains([0.0, 0.3], [0.0, 0.0]).all()
    assert not region.contains([0.1, 0.2], [0.0, 0.0]).any()
    assert region.describe() == "point + circle"
