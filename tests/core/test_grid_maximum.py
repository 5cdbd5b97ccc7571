"""grid_maximum: the exam's method on a shifted grid, against a brute-force scan of eq. (1)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import optimize

from planar3r.core.manipulability import grid_maximum


def eq1(l1, l2, l3, q2, q3):
    """Eq. (1) of the exam, typed from the exam, with sin(q2 + q3) evaluated as it stands."""
    s2, s3, s23 = np.sin(q2), np.sin(q3), np.sin(q2 + q3)
    return np.sqrt((l1 * (l2 * s2 + l3 * s23)) ** 2 + (l3 * (l1 * s23 + l2 * s3)) ** 2
                   + (l2 * l3 * s3) ** 2)


def brute_force(lengths, step, shift):
    """Best point of the shifted grid by a full meshgrid scan, and the maximisers by
    Nelder-Mead from it (no gradients, no package code)."""
    n = np.arange(-np.pi, np.pi + step / 2, step)
    n = n[n <= np.pi + 1e-12].size
    axis = -np.pi + np.arange(n) * step
    Q2, Q3 = np.meshgrid(axis + shift[0], axis + shift[1], indexing="ij")
    H = eq1(*lengths, Q2, Q3)
    i, j = np.unravel_index(np.argmax(H), H.shape)
    start = np.array([Q2[i, j], Q3[i, j]])
    res = optimize.minimize(lambda q: -eq1(*lengths, *q), start, method="Nelder-Mead",
                            options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 4000})
    return H[i, j], start, res.x


@pytest.mark.parametrize("lengths", [(1, 0.5, 0.25), (1, 1, 1), (0.5, 1, 0.25), (2, 0.3, 0.7)])
@pytest.mark.parametrize("shift", [(0.0, 0.0), (0.0019, 0.0114), (0.013, 0.002)])
def test_best_point_and_offset_match_a_brute_force_scan(lengths, shift):
    g = grid_maximum(*lengths, 0.02, shift)
    value, best, q_star = brute_force(lengths, 0.02, shift)
    assert float(g.value) == pytest.approx(value, rel=1e-12)
    d = (g.configuration - best + np.pi) % (2 * np.pi) - np.pi
    assert np.abs(d).max() < 1e-9
    # the offset is to the nearer of q* and -q*; Nelder-Mead climbed to the one near `best`
    assert np.abs(g.offset - ((best - q_star + np.pi) % (2 * np.pi) - np.pi)).max() < 1e-6
    assert np.allclose(g.steps, g.offset / 0.02)


def test_the_exam_grid_is_within_half_a_step_a_shifted_one_is_not():
    exam_grid = grid_maximum(1, 0.5, 0.25)
    assert exam_grid.configuration.round(4).tolist() == [1.4784, 0.2384]   # the exam's (1.48, 0.24)
    assert np.abs(exam_grid.steps).max() < 0.5
    shifted = grid_maximum(1, 0.5, 0.25, shift=(0.0019, 0.0114))
    assert np.abs(shifted.steps).max() > 0.5 and np.hypot(*shifted.steps) > 0.9


def test_many_shifts_at_once_equal_one_at_a_time():
    shifts = np.random.default_rng(3).uniform(0, 0.05, size=(2, 3, 2))
    together = grid_maximum(1, 0.5, 0.25, 0.05, shifts)
    assert together.value.shape == (2, 3) and together.offset.shape == (2, 3, 2)
    for idx in np.ndindex(2, 3):
        one = grid_maximum(1, 0.5, 0.25, 0.05, shifts[idx])
        assert float(one.value) == float(together.value[idx])
        assert np.array_equal(one.configuration, together.configuration[idx])


def test_the_offset_obeys_the_second_order_bound():
    """To second order the best point loses at most what the nearest grid point loses, so
    d^T (-K) d <= |kappa_1| step^2 / 2 with K the Hessian of H at the maximiser."""
    shifts = np.random.default_rng(5).uniform(0, 0.02, size=(200, 2))
    g = grid_maximum(1, 0.5, 0.25, 0.02, shifts)
    q = brute_force((1, 0.5, 0.25), 0.02, (0.0, 0.0))[2]   # the maximiser, by Nelder-Mead
    h = 1e-4                                        # Hessian of eq. (1) by central differences
    K = np.empty((2, 2))
    for a in range(2):
        for b in range(2):
            ea, eb = np.eye(2)[a] * h, np.eye(2)[b] * h
            K[a, b] = (eq1(1, 0.5, 0.25, *(q + ea + eb)) - eq1(1, 0.5, 0.25, *(q + ea - eb))
                       - eq1(1, 0.5, 0.25, *(q - ea + eb))
                       + eq1(1, 0.5, 0.25, *(q - ea - eb))) / (4 * h * h)
    kappa = np.linalg.eigvalsh(K)
    loss = -np.einsum("ni,ij,nj->n", g.offset, K, g.offset)
    assert np.all(loss <= abs(kappa[0]) * 0.02**2 / 2 * 1.05)


@pytest.mark.parametrize("shift", [(-0.001, 0.0), (0.0, 0.03), (np.nan, 0.0), (0.1,)])
def test_a_shift_out_of_range_is_refused_by_name(shift):
    with pytest.raises(ValueError, match="shift"):
        grid_maximum(1, 0.5, 0.25, 0.02, shift)
