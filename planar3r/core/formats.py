"""How a person reads each quantity: one formatter per quantity, for every text the package
writes -- the solution sheet, the explorers' readouts, their figures' titles and text
alternatives, the worked solutions, the practice checker's hints.

Each formatter takes the quantity in the package's units (m, rad, s, m², m/s, rad/s, rad/s², a
fraction) and shows it in the unit a person reads it in, with the precision the exam's answers
need, so that one value prints the same way wherever it appears:

- :func:`length`: m, 4 decimals (``r2 = 0.75 m``, a tip to a tenth of a millimetre);
- :func:`angle`: given in rad, shown in degrees to 2 decimals (``53.13°``, a slider's ``30°``);
- :func:`radians`: rad, 4 decimals, for an angle the exam states in rad (its grid's ``0.02 rad``);
- :func:`time`: s, 4 decimals (``T = 1.5 s``, ``T1'' = 1.1903 s``);
- :func:`manipulability`: ``H`` in m², 4 decimals (``H* = 0.7955 m²``), and :func:`area`, a
  workspace's area, the same way;
- :func:`speed`: a tip speed in m/s, 4 decimals (a semi-axis of the velocity ellipse);
- :func:`velocity`, :func:`acceleration`: joint bounds given in rad/s and rad/s², shown in
  deg/s and deg/s² to 2 decimals (``120 deg/s``, ``160 deg/s²``);
- :func:`percentage`: a fraction as a percentage, 1 decimal (``H / H* = 99.4 %``).

Every number goes through :func:`number`, the one rule: a fixed number of decimals without
trailing zeros (``1.5``, not ``1.5000``), never ``-0``, 4 significant digits in scientific
notation for numbers too small for those decimals or of a million and more (``1.2e-10``), and
``∞`` for an infinity. A value known to be round-off of a larger one is printed 0 when it is
below :data:`~planar3r.core.tolerances.PRINTED_ZERO_RTOL` of the ``scale`` it is given (an angle
of half a turn, a fraction of 1, by default; a tip of the arm's reach, ``H`` of ``H*`` in the
readouts). ``unit=False`` gives the number alone, for a formula (``V2²/A2 = 120²/160``) or a
table whose header holds the unit. :func:`listed`, :func:`vector`, :func:`interval` and
:func:`bounds` write several values of one quantity, its unit once.

Plotting's tick labels keep matplotlib's own formatters; a figure's title or annotation that
states a value uses these.

>>> length(0.75), angle(math.pi / 2), time(1.5), manipulability(0.79549)
('0.75 m', '90°', '1.5 s', '0.7955 m²')
>>> vector([1.75, 0.0], length), bounds(1.0, 1.0)
('(1.75, 0) m', 'ρ = 1 m')
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

from .tolerances import PRINTED_ZERO_RTOL

#: Decimals of each quantity: what the exam's answers need (``r2 = 0.75 m``, ``53.13°``,
#: ``T1'' = 1.1903 s``, ``H* = 0.7955 m²``), and enough for the readouts' live values (a tip
#: to a tenth of a millimetre, a slider's whole degree).
LENGTH_DECIMALS = 4
ANGLE_DECIMALS = 2
RADIAN_DECIMALS = 4
TIME_DECIMALS = 4
MANIPULABILITY_DECIMALS = 4
SPEED_DECIMALS = 4
BOUND_DECIMALS = 2
PERCENT_DECIMALS = 1

#: Significant digits of a number written in scientific notation (too small for its decimals,
#: or of :data:`LARGE` and more).
SIGNIFICANT = 4

#: From this magnitude on, numbers are written in scientific notation.
LARGE = 1e6

#: A formatter of one quantity: ``(value, unit=True, scale=None) -> str``.
Formatter = Callable[..., str]


def number(x: float, decimals: int = 4, scale: float | None = None) -> str:
    """``x`` for a sentence: ``decimals`` decimals without trailing zeros, never ``-0``;
    :data:`SIGNIFICANT` significant digits in scientific notation when ``x`` is not 0 and
    smaller than ``10**-decimals`` or of :data:`LARGE` and more; ``∞`` for an infinity. With a
    ``scale``, a value below :data:`~planar3r.core.tolerances.PRINTED_ZERO_RTOL` of it is
    round-off: 0.

    >>> number(0.75), number(1.0), number(-0.0), number(1.19029), number(180, 0)
    ('0.75', '1', '0', '1.1903', '180')
    >>> number(0.99995), number(-0.00004), number(1e-300), number(1e300), number(-math.inf)
    ('1', '-4e-05', '1e-300', '1e+300', '−∞')
    >>> number(6.1e-17, scale=1.75), number(1e-9, scale=1.75), number(999999.99999)
    ('0', '1e-09', '1e+06')
    """
    x = float(x)
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if math.isnan(x):
        return "nan"
    if scale is not None and abs(x) <= PRINTED_ZERO_RTOL * abs(float(scale)):
        x = 0.0
    if x != 0 and not 10.0 ** -decimals <= abs(x) < LARGE or abs(round(x, decimals)) >= LARGE:
        return f"{x:.{SIGNIFICANT}g}"  # (a number that rounds up to LARGE too: 1e+06)
    text = f"{round(x, decimals) + 0.0:.{decimals}f}"
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _with(text: str, unit: str, shown: bool) -> str:
    return text + unit if shown else text


def length(x: float, unit: bool = True, scale: float | None = None) -> str:
    """A length in m, to 4 decimals (a tenth of a millimetre); ``scale``: the arm's reach, for
    a computed point whose round-off should print 0.

    >>> length(0.75), length(1.118034), length(-0.25), length(1e-7), length(0.5, unit=False)
    ('0.75 m', '1.118 m', '-0.25 m', '1e-07 m', '0.5')
    >>> length(6.1e-17, scale=1.75)
    '0 m'
    """
    return _with(number(x, LENGTH_DECIMALS, scale), " m", unit)


def angle(x: float, unit: bool = True, scale: float | None = math.pi) -> str:
    """An angle given in rad, shown in degrees to 2 decimals; below ``1e-12`` of half a turn,
    round-off: 0.

    >>> angle(math.pi / 2), angle(2 * math.atan(0.5)), angle(-math.pi), angle(-1e-17)
    ('90°', '53.13°', '-180°', '0°')
    >>> angle(math.radians(1e-5)), angle(math.radians(30), unit=False)
    ('1e-05°', '30')
    """
    scale = None if scale is None else math.degrees(scale)
    return _with(number(math.degrees(x), ANGLE_DECIMALS, scale), "°", unit)


def radians(x: float, unit: bool = True, scale: float | None = None) -> str:
    """An angle in rad as the exam states one in rad (the grid's step), to 4 decimals.

    >>> radians(0.02), radians(math.pi)
    ('0.02 rad', '3.1416 rad')
    """
    return _with(number(x, RADIAN_DECIMALS, scale), " rad", unit)


def time(x: float, unit: bool = True, scale: float | None = None) -> str:
    """A duration in s, to 4 decimals (a tenth of a millisecond).

    >>> time(1.5), time(1.190290), time(0.0), time(0.864503, unit=False)
    ('1.5 s', '1.1903 s', '0 s', '0.8645')
    """
    return _with(number(x, TIME_DECIMALS, scale), " s", unit)


def manipulability(x: float, unit: bool = True, scale: float | None = None) -> str:
    """The manipulability index ``H`` (or another area) in m², to 4 decimals; an accuracy far
    below them in scientific notation; ``scale``: ``H*``, for ``H`` at a singular
    configuration (round-off: 0).

    >>> manipulability(0.795537), manipulability(0.0), manipulability(8.9e-16)
    ('0.7955 m²', '0 m²', '8.9e-16 m²')
    >>> manipulability(5.7e-17, scale=0.7955)
    '0 m²'
    """
    return _with(number(x, MANIPULABILITY_DECIMALS, scale), " m²", unit)


def area(x: float, unit: bool = True, scale: float | None = None) -> str:
    """An area in m² (a workspace's), as :func:`manipulability` writes ``H``: 4 decimals.

    >>> area(math.pi)
    '3.1416 m²'
    """
    return manipulability(x, unit, scale)


def speed(x: float, unit: bool = True, scale: float | None = None) -> str:
    """A speed of the tip in m/s (a semi-axis of the velocity ellipse), to 4 decimals;
    ``scale``: the arm's reach (times 1 rad/s).

    >>> speed(1.36), speed(0.581326), speed(3e-17, scale=1.75)
    ('1.36 m/s', '0.5813 m/s', '0 m/s')
    """
    return _with(number(x, SPEED_DECIMALS, scale), " m/s", unit)


def velocity(x: float, unit: bool = True, scale: float | None = None) -> str:
    """A joint velocity (a bound, a peak) given in rad/s, shown in deg/s to 2 decimals.

    >>> velocity(math.radians(120)), velocity(math.radians(89.2734))
    ('120 deg/s', '89.27 deg/s')
    """
    scale = None if scale is None else math.degrees(scale)
    return _with(number(math.degrees(x), BOUND_DECIMALS, scale), " deg/s", unit)


def acceleration(x: float, unit: bool = True, scale: float | None = None) -> str:
    """A joint acceleration (a bound) given in rad/s², shown in deg/s² to 2 decimals.

    >>> acceleration(math.radians(160))
    '160 deg/s²'
    """
    scale = None if scale is None else math.degrees(scale)
    return _with(number(math.degrees(x), BOUND_DECIMALS, scale), " deg/s²", unit)


def percentage(fraction: float, unit: bool = True, scale: float | None = 1.0) -> str:
    """A fraction (``H / H*``, a share of a class) as a percentage, to 1 decimal; below
    ``1e-12`` of the whole, round-off: 0.

    >>> percentage(0.99375), percentage(1.0), percentage(2 / 3), percentage(7e-17)
    ('99.4 %', '100 %', '66.7 %', '0 %')
    """
    scale = None if scale is None else 100.0 * scale
    return _with(number(100.0 * fraction, PERCENT_DECIMALS, scale), " %", unit)


# -- several values of one quantity ----------------------------------------------------------
def _split(text: str) -> tuple[str, str]:
    """A formatted value as ``(number, unit)`` when its unit follows a space (``'0.75 m'``);
    a unit written onto the number (``'90°'``) stays with it."""
    head, space, unit = text.rpartition(" ")
    return (head, space + unit) if space else (text, "")


def _joined(values: Iterable[float], quantity: Formatter, sep: str,
            options: dict) -> tuple[str, str]:
    """The values' numbers joined by ``sep``, and their unit when it follows a space and is the
    same for all (else each number keeps its own)."""
    parts = [_split(quantity(v, **options)) for v in values]
    units = {u for _, u in parts}
    if len(units) == 1:
        return sep.join(n for n, _ in parts), units.pop()
    return sep.join(n + u for n, u in parts), ""


def listed(values: Iterable[float], quantity: Formatter = length, sep: str = ", ",
           **options) -> str:
    """Values of one quantity, its unit once after the last (a degree sign on each);
    ``options`` (``scale=``) go to ``quantity``.

    >>> listed([1, 0.5, 0.25]), listed([0, math.pi / 2], angle)
    ('1, 0.5, 0.25 m', '0°, 90°')
    """
    text, unit = _joined(values, quantity, sep, options)
    return text + unit


def vector(values: Iterable[float], quantity: Formatter = angle, **options) -> str:
    """A tuple of values in parentheses: a configuration, a point, a set of bounds.

    >>> vector([0, math.pi / 2, -math.pi / 2]), vector([1.25, 6e-17], length, scale=1.75)
    ('(0°, 90°, -90°)', '(1.25, 0) m')
    """
    text, unit = _joined(values, quantity, ", ", options)
    return f"({text}){unit}"


def interval(lo: float, hi: float, quantity: Formatter = length, **options) -> str:
    """A closed interval ``[lo, hi]``, its unit once.

    >>> interval(0.75, 1.25), interval(0.0, -0.25)
    ('[0.75, 1.25] m', '[0, -0.25] m')
    """
    text, unit = _joined((lo, hi), quantity, ", ", options)
    return f"[{text}]{unit}"


def bounds(lo: float, hi: float, name: str = "ρ", quantity: Formatter = length,
           **options) -> str:
    """``lo ≤ name ≤ hi`` with the unit once; ``name = lo`` when both ends print the same.

    >>> bounds(0.75, 1.25), bounds(1.0, 1.0), bounds(0.99999999, 1.00000001)
    ('0.75 ≤ ρ ≤ 1.25 m', 'ρ = 1 m', 'ρ = 1 m')
    """
    (a, unit), (b, _) = _split(quantity(lo, **options)), _split(quantity(hi, **options))
    if a == b:
        return f"{name} = {a}{unit}"
    return f"{a} ≤ {name} ≤ {b}{unit}"


__all__ = [
    "acceleration",
    "angle",
    "area",
    "bounds",
    "interval",
    "length",
    "listed",
    "manipulability",
    "number",
    "percentage",
    "radians",
    "speed",
    "time",
    "vector",
    "velocity",
]
