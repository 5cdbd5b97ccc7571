"""The angle convention of the package: radians wrapped to (-pi, pi]."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from planar3r import wrap


@given(st.floats(min_value=-1e4, max_value=1e4, allow_nan=False))
def test_wrap_lands_in_minus_pi_exclusive_pi_inclusive_on_the_same_angle(a):
    w = wrap(a)
    assert -np.pi < w <= np.pi
    turns = (a - w) / (2 * np.pi)
    assert abs(turns - round(turns)) < 1e-9
    assert abs(wrap(w) - w) <= 4 * np.finfo(float).eps  # idempotent, to round-off


def test_wrap_maps_minus_pi_to_pi_and_keeps_the_shape_of_arrays():
    assert wrap(-np.pi) == np.pi and wrap(np.pi) == np.pi and wrap(3 * np.pi) == np.pi
    a = np.array([[0.0, 2 * np.pi], [-np.pi / 2, 5 * np.pi / 2]])
    np.testing.assert_allclose(wrap(a), [[0, 0], [-np.pi / 2, np.pi / 2]], atol=1e-15)
    assert isinstance(wrap(1.0), float)


@pytest.mark.parametrize("angle", [np.pi + 4e-16, -np.pi, -np.pi - 4e-16, 3 * np.pi + 1e-15,
                                   np.nextafter(np.pi, 4)])
def test_wrap_never_returns_minus_pi_even_from_round_off_just_past_pi(angle):
    w = wrap(angle)
    assert -np.pi < w <= np.pi
    assert abs(np.remainder(w - angle + np.pi, 2 * np.pi) - np.pi) < 1e-14
