"""What a student's answer is: one real number, a list of them, pairs; and how two of them compare
(angles modulo a full turn, lengths to a tolerance) -- described in words that never show its
digits (they may be a correct value)."""

from __future__ import annotations

import math
import numbers
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal, InvalidOperation
from typing import Any

import numpy as np

from ..core.formats import area, number
from ..core.tolerances import (
    CHECK_EDGE_DEG,
    CHECK_EDGE_RTOL,
    RADIANS_SLACK_RAD,
)
from .key import ANGLE_TOL_DEG

_WORDS = ("none", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")


_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
             "ninth", "tenth")


def count_words(n: int) -> str:
    """``n`` in words (``'three'``): a hint holds no digit that could be a correct value."""
    return _WORDS[n] if n < len(_WORDS) else "more than ten"


def ordinal(k: int) -> str:
    """The ``k``-th (from 0) in words: ``'first'``, ``'second'``, ..."""
    return _ORDINALS[k] if k < len(_ORDINALS) else "eleventh or later"


class WrongKindError(Exception):
    """An answer that is not of the expected kind; the message says what it was instead."""


def describe(value: Any) -> str:
    """What ``value`` is, in words, without its digits (it may be a correct value)."""
    if value is None:
        return "None"
    if isinstance(value, (bool, np.bool_)):
        return "a truth value (True or False)"
    if isinstance(value, (str, bytes)):
        return "a string"
    if isinstance(value, dict):
        return "a dict"
    if isinstance(value, (set, frozenset)):
        return "a set (it has no order)"
    if isinstance(value, complex):
        return "a complex number"
    if isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim > 0):
        kind = "a list" if isinstance(value, list) else \
            "a tuple" if isinstance(value, tuple) else "an array"
        n = len(value)
        return f"{kind} of {count_words(n)} item{'' if n == 1 else 's'}"
    if isinstance(value, (numbers.Number, np.number)):
        return "a number"
    return f"an object of type {type(value).__name__}"


def is_complex(value: Any) -> bool:
    return isinstance(value, (complex, np.complexfloating)) or (
        isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real))


def as_number(value: Any) -> float:
    """``value`` as a finite float, if it is one real number (not a string, bool, complex or
    list)."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value.item()
    if isinstance(value, (bool, np.bool_, str, bytes, list, tuple, dict, set, frozenset,
                          np.ndarray)) or value is None or value is Ellipsis:
        raise WrongKindError(describe(value))
    if is_complex(value):
        raise WrongKindError("a complex number")
    try:
        x = float(value)
    except OverflowError:
        raise WrongKindError("a number too large for a float") from None
    except Exception:  # any object at all: say what it is, never a traceback
        raise WrongKindError(describe(value)) from None
    if math.isnan(x):
        raise WrongKindError("NaN")
    if math.isinf(x):
        raise WrongKindError("an infinite number" if not isinstance(value, numbers.Integral)
                              else "a number too large for a float")
    return x


def is_sequence(value: Any) -> bool:
    return isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim > 0)


#: Lists longer than this are read as one numpy array (fast) when they hold only real numbers;
#: shorter ones item by item, so that a wrong item is named.
_FAST_LEN = 256


_REAL_TYPES = frozenset({int, float, np.float64, np.float32, np.int64, np.int32})


def _fast_array(value: Any, shape_tail: tuple[int, ...]) -> np.ndarray | None:
    """``value`` as a float array of shape ``(n, k)`` (``shape_tail == (k,)``) when it is a long
    list of k-item lists or tuples of plain real numbers, or an array of real numbers, all
    finite; None when it must be read item by item (which names a wrong item)."""
    (k,) = shape_tail
    if isinstance(value, np.ndarray):
        if value.dtype.kind not in "iuf" or value.ndim != 2 or value.shape[1] != k:
            return None
        array = value.astype(float)
    elif isinstance(value, (list, tuple)) and len(value) > _FAST_LEN:
        if not all(type(p) in (list, tuple) and len(p) == k for p in value):
            return None
        if not {type(x) for p in value for x in p} <= _REAL_TYPES:
            return None
        try:
            array = np.array(value, dtype=float)
        except (OverflowError, ValueError):
            return None
    else:
        return None
    if not np.all(np.isfinite(array)):
        return None
    return array


def as_numbers(value: Any, n: int) -> np.ndarray:
    """``value`` as ``n`` finite floats, if it is a list, tuple or array of ``n`` numbers."""
    if not is_sequence(value):
        raise WrongKindError(describe(value))
    if isinstance(value, np.ndarray) and value.ndim != 1:
        raise WrongKindError(describe(value))
    items = list(value)
    if len(items) != n:
        raise WrongKindError(describe(value))
    out = []
    for item in items:
        try:
            out.append(as_number(item))
        except WrongKindError as error:
            raise WrongKindError(f"{describe(value)}, one of them {error}") from None
    return np.array(out)


def as_pairs(value: Any, allow_bare: bool, allow_numbers: bool = False) -> np.ndarray:
    """``value`` as an ``(n, 2)`` array of pairs of numbers; a bare pair is one pair when
    ``allow_bare``; with ``allow_numbers`` a number ``x`` (alone or as an item) is the pair
    ``(x, x)`` (a point or a circle piece), and so is a one-item list ``[x]``."""
    if allow_numbers and not is_sequence(value):
        x = as_number(value)
        return np.array([[x, x]])
    if not is_sequence(value):
        raise WrongKindError(describe(value))
    fast = _fast_array(value, (2,))
    if fast is not None:
        return fast.reshape(-1, 2)
    items = list(value)
    if allow_bare and len(items) == 2 and not any(is_sequence(v) for v in items):
        items = [items]
    elif allow_numbers and len(items) == 1 and not is_sequence(items[0]):
        items = [items]
    pairs = []
    for k, item in enumerate(items):
        try:
            if allow_numbers and not is_sequence(item):
                x = as_number(item)
                pairs.append((x, x))
            elif allow_numbers and is_sequence(item) and len(item) == 1:
                x = as_number(list(item)[0])
                pairs.append((x, x))
            else:
                pairs.append(tuple(as_numbers(item, 2)))
        except WrongKindError as error:
            raise WrongKindError(f"{describe(value)}; its {ordinal(k)} item is not a pair "
                                  f"of numbers ({error})") from None
    return np.array(pairs, dtype=float).reshape(-1, 2)


def as_pieces(value: Any) -> np.ndarray:
    """The pieces of a secondary workspace as written, an ``(n, 2)`` array of ``(lo, hi)``.

    The answer is a list of pieces; a piece is ``(lo, hi)`` (in parentheses or brackets) or a
    single number ``r``, the point or circle ``(r, r)``. So ``[0, 1]`` is two pieces, the point
    0 and the circle 1, while a bare pair in parentheses, ``(0, 1)``, is the one interval, as is
    ``[(0, 1)]``; a number alone is one piece.

    >>> as_pieces([0, 1]).tolist(), as_pieces((0, 1)).tolist(), as_pieces([(0, 1), 2]).tolist()
    ([[0.0, 0.0], [1.0, 1.0]], [[0.0, 1.0]], [[0.0, 1.0], [2.0, 2.0]])
    """
    bare = isinstance(value, tuple) and len(value) == 2 and not any(is_sequence(v)
                                                                    for v in value)
    return as_pairs(value, allow_bare=bare, allow_numbers=True)


#: Angles within a full turn (rad) may be an answer given in radians instead of degrees.
FULL_TURN_RAD = 2 * math.pi + RADIANS_SLACK_RAD


def angle_gap(a, b) -> np.ndarray:
    """``|a - b|`` modulo 360 deg, in [0, 180] deg, elementwise."""
    d = np.mod(np.asarray(a, dtype=float) - np.asarray(b, dtype=float) + 180.0, 360.0) - 180.0
    return np.abs(d)


def same_angles(a, b, tol: float = ANGLE_TOL_DEG) -> bool:
    """Whether the angles ``a`` and ``b`` (deg) agree modulo 360 to ``tol``."""
    return bool(np.all(angle_gap(a, b) <= tol + CHECK_EDGE_DEG))


def close(a: float, b: float, tol: float) -> bool:
    return abs(a - b) <= tol * (1 + CHECK_EDGE_RTOL)


def length_text(tol: float) -> str:
    """A length tolerance for a sentence: ``'1 mm'``, ``'0.571 µm'``, ``'2.5 m'``."""
    for factor, unit in ((1.0, "m"), (1e-3, "mm"), (1e-6, "µm")):
        if tol >= factor or unit == "µm":
            return f"{number(tol / factor)} {unit}"
    raise AssertionError  # pragma: no cover


def area_text(tol: float) -> str:
    """An area tolerance for a sentence: ``'0.01 m²'``."""
    return area(tol)


# --- digits --------------------------------------------------------------------------------------


def written_decimal(value: Any, text: str | None = None) -> Decimal:
    """``value`` (a finite number) as the decimal its writer wrote: ``text`` when it is the
    literal the value was written as (``'0.80'``: two significant digits, though the float is
    ``0.8``), a :class:`~decimal.Decimal` as it is, else the shortest decimal that is the float
    (its ``repr``: ``0.8`` has one).

    >>> written_decimal(0.8), written_decimal(0.8, "0.80"), written_decimal(0.8, "0.7")
    (Decimal('0.8'), Decimal('0.80'), Decimal('0.8'))
    >>> written_decimal(1), written_decimal(1.0)
    (Decimal('1'), Decimal('1.0'))
    """
    if isinstance(value, Decimal) and value.is_finite():
        return value
    x = as_number(value)
    if text is not None:
        try:
            written = Decimal(text.strip().replace("_", ""))
        except (InvalidOperation, ValueError):
            written = None
        if written is not None and written.is_finite() and float(written) == x:
            return written
    if isinstance(value, (int, np.integer)) and abs(int(value)) < 2**53:
        return Decimal(int(value))  # 1 is one digit (its float's repr, 1.0, two)
    return Decimal(repr(x))


def significant_digits(x: Decimal) -> int:
    """How many significant digits ``x`` is written with (trailing zeros count).

    >>> [significant_digits(Decimal(t)) for t in ("0.80", "0.8", "0.0795", "1", "1.0e3")]
    [2, 1, 3, 1, 2]
    """
    return len(x.as_tuple().digits) if x else 1


def to_digits(x: Decimal, digits: int, cut: bool = False) -> Decimal:
    """``x`` to ``digits`` significant digits, rounded half up or (``cut``) truncated.

    >>> to_digits(Decimal("0.7955"), 2), to_digits(Decimal("0.7955"), 2, cut=True)
    (Decimal('0.80'), Decimal('0.79'))
    """
    if not x:
        return x
    exponent = x.adjusted() - (digits - 1)
    return x.quantize(Decimal(1).scaleb(exponent), rounding=ROUND_DOWN if cut else ROUND_HALF_UP)


def same_to_digits(x: Decimal, truth: float, digits: int) -> bool:
    """Whether ``x`` is ``truth`` to ``digits`` significant digits, rounded or cut: written
    with that many digits, ``x`` is one of them; written with more, ``x`` is ``truth`` rounded
    or cut to its own digits, or rounds to one of them. Written with fewer, it is not.

    >>> [same_to_digits(Decimal(t), 0.7955, 2) for t in ("0.79", "0.80", "0.8", "0.796")]
    [True, True, False, True]
    >>> [same_to_digits(Decimal(t), 0.8202, 2) for t in ("0.82", "0.83", "0.8195", "0.829")]
    [True, False, True, False]
    """
    exact = Decimal(repr(float(truth)))
    right = {to_digits(exact, digits), to_digits(exact, digits, cut=True)}
    mine = significant_digits(x)
    if mine < digits:
        return False
    if mine == digits:
        return x in right
    return (x in {to_digits(exact, mine), to_digits(exact, mine, cut=True)}
            or to_digits(x, digits) in right)
