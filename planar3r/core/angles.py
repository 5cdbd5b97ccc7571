"""Angle conventions: radians everywhere in the API, wrapped to the interval (-pi, pi].

Huge angles are reduced exactly, in the unit they were given, before any arithmetic: degrees by
``math.fmod(x, 360)`` (exact for every float), radians by the correctly reduced sine and cosine
(``2 pi`` is not a float, so ``x mod 2 pi`` in floats is off by ``x / 2 pi`` times its error:
0.4 rad at ``x = 1e16``).
"""

from __future__ import annotations

import math

import numpy as np

#: Beyond this (rad) an angle is reduced modulo the true 2 pi, through its sine and cosine; up to
#: it, modulo the float 2 pi (off by at most 2 * 2.4e-16 rad).
_EXACT_BEYOND = 4 * np.pi


def wrap(angle):
    """Wrap angles to (-pi, pi], elementwise.

    Parameters
    ----------
    angle : array_like
        Angles in rad, any shape.

    Returns
    -------
    ndarray or float
        The same angles shifted by multiples of 2*pi into (-pi, pi]; -pi maps to +pi. An angle
        in (-pi, pi] is kept as it is, one within two turns shifted by the float ``2 pi`` (so
        that ``wrap(3 * np.pi)`` is ``np.pi``), and one beyond 4 pi reduced exactly, modulo the
        true 2 pi (as ``atan2(sin a, cos a)``: the sine and cosine reduce exactly), so that
        ``wrap(1e16)`` is the angle whose sine and cosine are those of 1e16.

    Examples
    --------
    >>> float(wrap(3 * np.pi / 2))
    -1.5707963267948966
    >>> float(wrap(-np.pi)), float(wrap(np.pi + 4e-16))
    (3.141592653589793, 3.141592653589793)
    >>> round(float(wrap(1e16)), 12)   # 1e16 mod the float 2 pi would be 2.64...
    2.247425249162
    """
    a = np.asarray(angle, dtype=float)
    size = np.abs(a)
    # Within a few turns, multiples of the float 2 pi are what a user builds angles from
    # (3 * np.pi is pi): the float residue; within [-pi, pi] the angle itself.
    w = np.where(size <= np.pi, a, np.pi - np.mod(np.pi - a, 2 * np.pi))
    huge = size > _EXACT_BEYOND
    if huge.any():  # beyond, the float 2 pi drifts (0.4 rad at 1e16): the exact residue
        big = a[huge]
        w[huge] = np.arctan2(np.sin(big), np.cos(big))  # the C library reduces exactly
    # -pi itself (and an angle within round-off above pi, whose residue rounds to -pi) is pi,
    # the end the interval keeps.
    w = np.where(w <= -np.pi, np.pi, w)
    return w if w.ndim else float(w)


def wrap_degrees(value: float) -> float:
    """An angle in deg wrapped to (-180, 180], reduced exactly (``math.fmod`` before any
    arithmetic), so that ``3.6e17`` deg is 0 and ``1e20`` deg is -80.

    Raises ``ValueError`` for a value that is not a finite number.

    >>> wrap_degrees(400), wrap_degrees(-180), wrap_degrees(180)
    (40.0, 180.0, 180.0)
    >>> wrap_degrees(3.6e17), wrap_degrees(1e20)
    (0.0, -80.0)
    """
    try:
        x = float(value)
    except (TypeError, ValueError):
        x = math.nan
    if not math.isfinite(x):
        raise ValueError(f"angle must be a finite number in deg, got {value!r}")
    x = math.fmod(x, 360.0)  # exact: now |x| < 360
    if x > 180.0:
        x -= 360.0  # exact (Sterbenz), as is the sum below
    elif x <= -180.0:
        x += 360.0
    return x + 0.0  # no -0.0


def radians_of_degrees(value: float) -> float:
    """An angle in deg, reduced exactly to (-180, 180] (:func:`wrap_degrees`), in rad.

    >>> radians_of_degrees(3.6e17), round(radians_of_degrees(-270), 12)
    (0.0, 1.570796326795)
    """
    return math.radians(wrap_degrees(value))
