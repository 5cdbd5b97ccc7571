"""The level curves as a live figure draws them (``plotting.level_paths``: one path per level,
NaN rows between its curves), checked against a closed form whose level curves are known
circles, and against the same curves one by one (``plotting.level_curves``)."""

from __future__ import annotations

import numpy as np
import pytest

from planar3r import plotting


def _cone(n: int = 121):
    """``Z = |(x, y) - c|`` for two centres c: level r is two circles of radius r (while they
    stay apart and inside the grid), ``Z`` the distance to the nearer centre."""
    x = np.linspace(-4.0, 4.0, n)
    y = np.linspace(-2.0, 2.0, n // 2)
    X, Y = np.meshgrid(x, y)
    Z = np.minimum(np.hypot(X + 2.0, Y), np.hypot(X - 2.0, Y))
    return x, y, Z


def test_each_level_is_one_path_of_its_curves_split_by_nan_rows_every_point_on_its_level():
    x, y, Z = _cone()
    levels = [0.5, 1.0, 1.5, 9.0]  # 9: above every value, no curve
    paths, values = plotting.level_paths(x, y, Z, levels)
    assert values.tolist() == [0.5, 1.0, 1.5]  # the empty level left out
    for path, level in zip(paths, values, strict=True):
        lifted = np.isnan(path).any(axis=1)
        assert np.isnan(path[lifted]).all()  # a separator is a whole row of NaN
        curves = np.split(path, np.flatnonzero(lifted))
        curves = [c[~np.isnan(c).any(axis=1)] for c in curves]
        assert len(curves) == 2  # two circles, one round each centre
        for curve in curves:
            centre = -2.0 if curve[:, 0].mean() < 0 else 2.0
            radius = np.hypot(curve[:, 0] - centre, curve[:, 1])
            # on the circle, to the linear interpolation's error on this grid
            assert radius == pytest.approx(level, abs=2e-3)
            assert np.allclose(curve[0], curve[-1])  # closed
            angles = np.unwrap(np.arctan2(curve[:, 1], curve[:, 0] - centre))
            assert abs(angles[-1] - angles[0]) == pytest.approx(2 * np.pi, abs=1e-9)


def test_the_paths_hold_the_curves_of_level_curves_in_their_order():
    x, y, Z = _cone()
    levels = np.linspace(0.1, 1.9, 10)
    paths, values = plotting.level_paths(x, y, Z, levels)
    curves, curve_values = plotting.level_curves(x, y, Z, levels)
    for path, level in zip(paths, values, strict=True):
        expected = [c for c, v in zip(curves, curve_values, strict=True) if v == level]
        joined = np.concatenate([np.vstack([c, [[np.nan, np.nan]]]) for c in expected])[:-1]
        assert np.array_equal(path, joined, equal_nan=True)
