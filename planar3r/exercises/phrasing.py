"""How a check says what it found: the verdict line, the counterexample in the units a person
reads (:mod:`planar3r.core.formats`), the call that reproduces it, and a diagnosis of a few
common slips. Never the expected function, nor any of its code: only values at one input.

>>> print(Verdict("jacobian", "wrong", "differs from the package: ...").line)
✗ jacobian differs from the package: ...
>>> differing([1.0, 0.25], [1.0, 0.2500004])
('(1, 0.25)', '(1, 0.2500004)')
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from ..core import formats

#: How near a student's numbers must be to the expected ones, transformed by a common slip
#: (the opposite sign, degrees, the reverse order, a square or a root), relative to the
#: expected values' size, for the slip to be named: a diagnosis, not a verdict.
DIAGNOSIS_RTOL = 1e-6

#: The marks of the three verdicts, as the practice checker prints them.
MARKS = {"right": "✓", "wrong": "✗", "unwritten": "…"}


class Counterexample(NamedTuple):
    """The smallest input found on which the student's function and the package disagree.

    Attributes
    ----------
    case : tuple of float
        The input, as the check's case (SI units, rad).
    args : tuple
        The arguments the function was called with.
    got : object
        What the function returned (``None`` if it raised).
    expected : object
        What the package gives there.
    error : str
        The exception it raised there, as a person reads it ('' if it returned).
    minimal : bool
        Whether the shrinking finished (:mod:`.shrinking`): then no simpler input fails.
    """

    case: tuple[float, ...]
    args: tuple
    got: Any
    expected: Any
    error: str = ""
    minimal: bool = True


class Verdict(NamedTuple):
    """The check of one exercise.

    Attributes
    ----------
    name : str
        The student's function's name, e.g. ``'jacobian'``.
    status : str
        ``'right'``, ``'wrong'`` or ``'unwritten'``.
    message : str
        What follows the name on the printed line.
    counterexample : Counterexample or None
        The smallest failing input, when ``status == 'wrong'``.
    """

    name: str
    status: str
    message: str
    counterexample: Counterexample | None = None

    @property
    def line(self) -> str:
        """The printed text: ``✓ NAME ...``, ``✗ NAME ...`` or ``… NAME not written yet``."""
        return f"{MARKS[self.status]} {self.name} {self.message}"


def describe(value: Any) -> str:
    """What a returned value is, in words: ``'None'``, ``'a number'``, ``'a list of 3 items'``,
    ``'an array of shape (3, 2)'``, ``'a string'``.

    >>> describe(None), describe([1, 2, 3]), describe(np.zeros((3, 2))), describe("a")
    ('None', 'a list of 3 items', 'an array of shape (3, 2)', 'a string')
    """
    if value is None:
        return "None"
    if isinstance(value, (bool, np.bool_)):
        return "a truth value"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, np.ndarray):
        return "a number (an array of shape ())" if value.ndim == 0 else \
            f"an array of shape {value.shape}"
    if isinstance(value, (list, tuple)):
        kind = "a list" if isinstance(value, list) else "a tuple"
        return f"{kind} of {len(value)} item{'' if len(value) == 1 else 's'}"
    if isinstance(value, complex):
        return "a complex number"
    if isinstance(value, (numbers.Real, np.number)):
        return "a number"
    return f"an object of type {type(value).__name__}"


def _numbers(values: np.ndarray, decimals: int) -> str:
    parts = [formats.number(v, decimals) for v in values]
    return parts[0] if len(parts) == 1 else "(" + ", ".join(parts) + ")"


def differing(got: Any, expected: Any, decimals: int = formats.LENGTH_DECIMALS,
              ) -> tuple[str, str]:
    """Two numbers, or two equally long sequences of numbers, as texts that differ: with
    ``decimals`` decimals, or more where those print the same (up to 15).

    >>> differing(0.5, 0.625), differing(1.0, 1.0 + 1e-7)
    (('0.5', '0.625'), ('1', '1.0000001'))
    """
    a = np.atleast_1d(np.asarray(got, dtype=float)).ravel()
    b = np.atleast_1d(np.asarray(expected, dtype=float)).ravel()
    for d in range(decimals, 16):
        left, right = _numbers(a, d), _numbers(b, d)
        if left != right:
            return left, right
    return _numbers(a, 17), _numbers(b, 17)


def literal(value: Any, angles: bool = False) -> str:
    """A value as Python source a student can paste: floats by their shortest exact ``repr``;
    with ``angles`` (a value in rad, rad/s or rad/s^2), one that is a simple number of degrees
    (per second) as ``np.radians(...)``, a sequence of them as ``np.radians([...])``.

    >>> literal([0.0, math.radians(90), 0.0], angles=True), literal([1.0, 0.3])
    ('np.radians([0, 90, 0])', '[1.0, 0.3]')
    >>> literal(math.radians(37.123456789), angles=True)
    '0.6479265506898919'
    """
    if isinstance(value, (list, tuple, np.ndarray)):
        items = [float(v) if np.ndim(v) == 0 else v for v in value]
        if angles and all(np.ndim(v) == 0 for v in items):
            degrees = [d for d in map(_simple_degrees, items) if d is not None]
            if len(degrees) == len(items):
                return "np.radians([" + ", ".join(degrees) + "])"
        return "[" + ", ".join(literal(v, angles) for v in items) + "]"
    if isinstance(value, str):
        return repr(value)
    x = float(value)
    if angles and x != 0:
        d = _simple_degrees(x)
        if d is not None:
            return f"np.radians({d})"
    return repr(x)


def _simple_degrees(x: float) -> str | None:
    """``x`` (rad) as a number of degrees with at most 3 decimals whose ``np.radians`` is
    exactly ``x``, or None."""
    d = round(math.degrees(x), 3)
    if math.radians(d) != x:
        return None
    text = f"{d:.3f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def call_text(name: str, args: Sequence[Any], angles: Sequence[bool] = ()) -> str:
    """The call ``name(args...)`` as Python source; ``angles[i]`` says argument ``i`` is in
    radians (an angle, a bound in rad/s or rad/s^2, or a list of them), written as
    ``np.radians`` of degrees where that is exact.

    >>> call_text("jacobian", (1.0, 0.5, 0.25, [0.0, math.pi / 2, 0.0]),
    ...           (False, False, False, True))
    'jacobian(1.0, 0.5, 0.25, np.radians([0, 90, 0]))'
    """
    flags = list(angles) + [False] * (len(args) - len(angles))
    return f"{name}(" + ", ".join(literal(a, f) for a, f in zip(args, flags, strict=True)) + ")"


def diagnosis(got: Any, expected: Any, rtol: float = DIAGNOSIS_RTOL) -> str:
    """A sentence on a common slip, when the numbers ``got`` are the ``expected`` ones (of the
    same shape) with the opposite sign, in degrees where radians are expected, or in reverse
    order; '' otherwise.

    >>> diagnosis([-1.0, 2.0], [1.0, -2.0])
    ' (they are the expected values with the opposite sign)'
    >>> diagnosis(math.degrees(0.3), 0.3)
    ' (it is the expected value in degrees: angles are in radians here)'
    >>> diagnosis([1.0, 0.5], [1.0, 0.6])
    ''
    """
    try:
        a = np.asarray(got, dtype=float)
        b = np.asarray(expected, dtype=float)
    except (TypeError, ValueError):
        return ""
    if a.shape != b.shape or not np.all(np.isfinite(a)) or not np.any(b):
        return ""
    scale = float(np.abs(b).max())

    def same(x: np.ndarray) -> bool:
        return bool(np.allclose(x, b, rtol=rtol, atol=rtol * scale))

    they = "it is the expected value" if a.size == 1 else "they are the expected values"
    if same(-a):
        return f" ({they} with the opposite sign)"
    if same(np.radians(a)):
        return f" ({they} in degrees: angles are in radians here)"
    if a.ndim >= 1 and a.shape[-1] > 1 and same(np.flip(a, axis=-1)):
        return " (they are the expected values in reverse order)"
    return ""
