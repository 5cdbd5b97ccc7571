"""Angle conventions: radians everywhere in the API, wrapped to the interval (-pi, pi]."""

from __future__ import annotations

import numpy as np


def wrap(angle):
    """Wrap angles to (-pi, pi], elementwise.

    Parameters
    ----------
    angle : array_like
        Angles in rad, any shape.

    Returns
    -------
    ndarray or float
        The same angles shifted by multiples of 2*pi into (-pi, pi]; -pi maps to +pi.

    Examples
    --------
    >>> float(wrap(3 * np.pi / 2))
    -1.5707963267948966
    >>> float(wrap(-np.pi)), float(wrap(np.pi + 4e-16))
    (3.141592653589793, 3.141592653589793)
    """
    a = np.asarray(angle, dtype=float)
    w = np.pi - np.mod(np.pi - a, 2 * np.pi)
    # np.mod of a tiny negative number rounds up to 2 pi itself (pi + 4e-16 gave -pi): such
    # angles are pi, the end the interval keeps.
    w = np.where(w <= -np.pi, np.pi, w)
    return w if w.ndim else float(w)
