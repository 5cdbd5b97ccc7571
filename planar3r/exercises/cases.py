"""The inputs an exercise's check tries: each input is a *case*, a tuple of numbers, and each of
its coordinates is of a *kind* (a link length, a joint angle, a velocity or acceleration bound, a
grid step) that has a **ladder** of simple values, simplest first.

The ladders say what "simple" means for a person reading a counterexample: a length of 1 m is
simpler than 0.5 m, which is simpler than 0.7361 m; an angle of 0 is simpler than 90°, which is
simpler than 37.2°. A value's **rank** is its place on its kind's ladder (0 for the simplest),
and every value that is not on the ladder has the same rank, the ladder's length. The
shrinking (:mod:`.shrinking`) only ever moves a coordinate down its ladder.

The cases of one exercise are drawn with a fixed seed (:func:`generator`), so a check tries the
same inputs on every run and machine; its *edges* (equal links, a folded or stretched arm, a tie
between two cases of a profile, no displacement at all) come first, then random draws. Every
value is in SI units and radians, as the package's functions take them.

>>> LENGTH.rank(1.0), LENGTH.rank(0.5), LENGTH.rank(0.7361)
(0, 1, 7)
>>> [round(math.degrees(a)) for a in ANGLE.ladder[:4]]
[0, 90, -90, 180]
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: The seed of every check's draws: the same cases on every run, in every kernel.
SEED = 2012


@dataclass(frozen=True)
class Kind:
    """What one coordinate of a case is.

    Attributes
    ----------
    name : str
        What it is, for a person ('length', 'angle', ...).
    unit : str
        Its SI unit ('m', 'rad', 'rad/s', 'rad/s^2').
    ladder : tuple of float
        Its simple values, simplest first, in that unit: every one a valid input.
    """

    name: str
    unit: str
    ladder: tuple[float, ...]

    def rank(self, x: float) -> int:
        """The place of ``x`` on the ladder (0: the simplest), or the ladder's length when it
        is not on it (every other value is equally complicated).

        >>> ANGLE.rank(math.radians(90)), ANGLE.rank(1.0)
        (1, 16)
        """
        try:
            return self.ladder.index(float(x))
        except ValueError:
            return len(self.ladder)


def _degrees(values) -> tuple[float, ...]:
    """Angles given in degrees, in rad (``math.radians``: the same float as ``np.radians``)."""
    return tuple(math.radians(v) for v in values)


def _configuration(q1: float, q2: float, q3: float) -> tuple[float, float, float]:
    """A configuration given in degrees, in rad (as :func:`_degrees`)."""
    return math.radians(q1), math.radians(q2), math.radians(q3)


#: A link length in m: 1 m first, then halves and quarters (dyadic: sums and differences of
#: them are exact, so an edge such as ``l3 = |l1 - l2|`` holds exactly in floats).
LENGTH = Kind("length", "m", (1.0, 0.5, 0.25, 2.0, 0.75, 1.5, 0.125))

#: A joint angle (or a displacement) in rad: 0, the right angles, the half turn, then the
#: multiples of 45° and 30°.
ANGLE = Kind("angle", "rad", _degrees((0, 90, -90, 180, 45, -45, 135, -135,
                                        30, -30, 60, -60, 120, -120, 150, -150)))

#: A joint velocity bound in rad/s, round numbers of deg/s.
VELOCITY = Kind("velocity bound", "rad/s", _degrees((90, 60, 120, 180, 30, 45, 240, 360)))

#: A joint acceleration bound in rad/s^2, round numbers of deg/s^2.
ACCELERATION = Kind("acceleration bound", "rad/s^2",
                    _degrees((90, 180, 60, 120, 240, 360, 30, 45)))

#: A grid step in rad: the coarser, the simpler (fewer points to look at), down to the exam's
#: 0.02 rad.
STEP = Kind("grid step", "rad", (1.0, 0.5, 0.25, 0.2, 0.1, 0.05, 0.02))


def generator(salt: int = 0) -> np.random.Generator:
    """The random generator of one exercise's draws: seeded with :data:`SEED` and the
    exercise's own ``salt``, so two exercises do not try the same numbers.

    >>> float(generator(1).uniform()) == float(generator(1).uniform())
    True
    """
    return np.random.default_rng([SEED, salt])


#: Arms whose lengths sit on the edges of the workspaces' cases, and the exam's: equal links;
#: ``l1 = l2`` (the sub-arm has no hole); ``l3`` equal to ``min(l1, l2)`` (an annulus that is a
#: circle) or to ``|l1 - l2|`` (a disk that is the base point); the longest link equal to the
#: two others together (no hole, just); the last link longer than the two others (nothing
#: reached with every orientation); the same links in every order. Dyadic, so every edge holds
#: exactly in floats.
EDGE_ARMS: tuple[tuple[float, float, float], ...] = (
    (1.0, 0.5, 0.25), (1.0, 1.0, 1.0), (0.5, 0.5, 0.5), (1.0, 1.0, 0.5), (1.0, 1.0, 0.25),
    (1.0, 0.5, 0.5), (2.0, 1.0, 1.0), (1.0, 0.75, 0.25), (1.0, 0.25, 0.5), (0.5, 0.25, 1.0),
    (0.5, 0.25, 0.75), (1.0, 0.75, 0.5), (0.25, 0.5, 1.0), (0.5, 1.0, 0.25), (0.25, 1.0, 0.5),
    (0.75, 0.5, 0.5), (0.5, 1.0, 0.5), (1.0, 0.5, 1.5), (0.125, 1.0, 1.0), (1.0, 0.125, 0.125),
)


def random_arms(rng: np.random.Generator, n: int) -> list[tuple[float, float, float]]:
    """``n`` random arms: half with lengths on a grid of 1/16 m (so that ties between them
    happen), half with any lengths, every length in [1/16, 2] m.

    >>> drawn = random_arms(generator(), 10)
    >>> len(drawn), all(0 < l <= 2 for arm in drawn for l in arm)
    (10, True)
    """
    dyadic = rng.integers(1, 33, size=(n // 2, 3)) / 16
    anything = rng.uniform(1 / 16, 2.0, size=(n - n // 2, 3))
    return [(float(a), float(b), float(c)) for a, b, c in np.concatenate([dyadic, anything])]


def arms(rng: np.random.Generator, n: int) -> list[tuple[float, float, float]]:
    """:data:`EDGE_ARMS`, then ``n`` :func:`random_arms`.

    >>> len(arms(generator(), 10)) == len(EDGE_ARMS) + 10
    True
    """
    return list(EDGE_ARMS) + random_arms(rng, n)


#: Configurations at the edges: stretched, folded at either joint, the exam's poses, and right
#: angles (``q1`` is turned too, so that a Jacobian's first row is not zero).
EDGE_CONFIGURATIONS: tuple[tuple[float, float, float], ...] = tuple(
    _configuration(q1, q2, q3) for q1, q2, q3 in (
        (0, 0, 0), (0, 180, 0), (0, 0, 180), (0, 180, 180), (90, 0, 0), (0, 90, -90),
        (53.13010235415598, -90, 36.86989764584402), (30, 90, 0), (-90, 180, 180), (180, 0, 0),
        (45, 45, 45), (0, 84.237, 14.172), (120, -150, 60)))


def random_configurations(rng: np.random.Generator, n: int) -> list[tuple[float, float, float]]:
    """``n`` random configurations, each angle uniform in (-pi, pi], a tenth of them scaled to
    beyond a full turn (the same configurations, which the functions must take as well).

    >>> len(random_configurations(generator(), 5))
    5
    """
    q = rng.uniform(-np.pi, np.pi, size=(n, 3))
    q[: n // 10] *= 3
    return [(float(a), float(b), float(c)) for a, b, c in q]


def configurations(rng: np.random.Generator, n: int) -> list[tuple[float, float, float]]:
    """:data:`EDGE_CONFIGURATIONS`, then ``n`` :func:`random_configurations`.

    >>> len(configurations(generator(), 5)) == len(EDGE_CONFIGURATIONS) + 5
    True
    """
    return list(EDGE_CONFIGURATIONS) + random_configurations(rng, n)
