"""Where ``H`` vanishes: the singular configurations ``(q2, q3)``, the same for every arm."""

from __future__ import annotations

import numpy as np


def singular_configurations() -> np.ndarray:
    """The ``(q2, q3)`` pairs where ``H = 0``, shape ``(4, 2)`` in rad, for any ``q1`` and any
    positive link lengths.

    ``H = 0`` needs all three minors of eq. (1) to vanish: ``s3 = 0``, then ``s23 = 0``, then
    ``s2 = 0``, so ``q2, q3`` in ``{0, pi}`` (``-pi`` being the same angle): the arm stretched or
    folded along a ray from the base.

    Examples
    --------
    >>> np.degrees(singular_configurations()).tolist()
    [[0.0, 0.0], [0.0, 180.0], [180.0, 0.0], [180.0, 180.0]]
    """
    return np.array([[0.0, 0.0], [0.0, np.pi], [np.pi, 0.0], [np.pi, np.pi]])


def singular_points_deg() -> np.ndarray:
    """Every singular ``(q2, q3)`` in the square [-180, 180]^2 deg, shape (9, 2) in deg: the four
    pairs of :func:`singular_configurations` with their copies at -180 deg (for drawing).

    >>> singular_points_deg().shape
    (9, 2)
    """
    sing = np.degrees(singular_configurations())
    sing = np.concatenate([sing, sing * [-1, 1], sing * [1, -1], -sing])
    return np.unique(sing, axis=0)
