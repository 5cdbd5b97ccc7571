"""Argument checks shared by the package: every bad input becomes a ``ValueError`` that names
the argument and says what is allowed."""

from __future__ import annotations

import math

import numpy as np


def positive_length(name: str, value: float) -> float:
    """Return ``value`` as a float if it is a positive finite length in metres."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        x = math.nan
    if not (math.isfinite(x) and x > 0):
        raise ValueError(f"{name} must be a positive finite length in metres, got {value!r}")
    return x


def link_lengths(l1, l2, l3) -> tuple[float, float, float]:
    """``(l1, l2, l3)`` as floats if each is a positive finite length in metres."""
    return (positive_length("l1", l1), positive_length("l2", l2), positive_length("l3", l3))


def positive_bounds(name: str, value, unit: str, size: int | None = None) -> np.ndarray:
    """Return ``value`` as a float array whose entries are all positive and finite.

    ``size`` (if given) is the length a 1-D argument must have; a scalar is broadcast to it.
    """
    try:
        x = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        message = f"{name} must be positive finite numbers in {unit}, got {value!r}"
        raise ValueError(message) from None
    if size is not None:
        if x.ndim == 0:
            x = np.full(size, float(x))
        elif x.shape != (size,):
            raise ValueError(f"{name} must hold {size} values in {unit}, got shape {x.shape}")
    if not np.all(np.isfinite(x) & (x > 0)):
        raise ValueError(f"{name} must be positive finite numbers in {unit}, got {value!r}")
    return x


def finite_array(name: str, value, unit: str, last: int | None = None) -> np.ndarray:
    """Return ``value`` as a float array if every entry is finite (and, if ``last`` is given,
    its last axis has that length)."""
    try:
        x = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be finite numbers in {unit}, got {value!r}") from None
    if last is not None and (x.ndim == 0 or x.shape[-1] != last):
        raise ValueError(f"{name} must have shape (..., {last}) in {unit}, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        message = f"{name} must be finite numbers in {unit} (no NaN or infinity), got {value!r}"
        raise ValueError(message)
    return x


def finite_scalar(name: str, value, unit: str) -> float:
    """Return ``value`` as a float if it is one finite number (in ``unit``), not an array."""
    x = finite_array(name, value, unit)
    if x.ndim:
        raise ValueError(f"{name} must be a single finite number in {unit}, got {value!r}")
    return float(x)


def configuration(name: str, value, unit: str = "rad") -> np.ndarray:
    """Return ``value`` as a float array of shape (3,) if its entries are finite."""
    x = finite_array(name, value, unit)
    if x.shape != (3,):
        raise ValueError(f"{name} must be 3 finite numbers (q1, q2, q3) in {unit}, got shape "
                         f"{x.shape}")
    return x


def positive_scalar(name: str, value, unit: str) -> float:
    """Return ``value`` as a float if it is one positive finite number (in ``unit``)."""
    try:
        x = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        x = np.array(np.nan)
    if x.ndim or not (np.isfinite(x) and x > 0):
        raise ValueError(f"{name} must be a positive finite number in {unit}, got {value!r}")
    return float(x.reshape(()))
