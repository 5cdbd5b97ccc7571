"""The bonus exercise: the maximum of ``H``, its two maximisers and their symmetry."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...core import formats, manipulability
from ...core.angles import wrap
from ...core.formats import angle, vector
from ...core.manipulability import GRID_STEP, ManipulabilityMaximum
from .common import capital_first

# -- Bonus exercise: the maximum of H --------------------------------------------------------
#: The symmetry of ``H`` that gives the second maximiser (no number: a practice hint says it).
MAXIMISER_SYMMETRY = ("H(q2, q3) = H(−q2, −q3) (sines are odd, squares even), so (−q2*, −q3*) "
                      "is a maximum too, for any q1")


@dataclass(frozen=True)
class MaxManipulability:
    """The maximum ``H*`` of ``H``, its two maximisers, and how the exam's method finds them.

    Attributes
    ----------
    maximum : ManipulabilityMaximum
        :func:`planar3r.core.manipulability.max_manipulability` on the grid of step ``step``.
    step : float
        The grid's step in rad (the exam's 0.02).
    """

    maximum: ManipulabilityMaximum
    step: float = GRID_STEP

    @property
    def value(self) -> float:
        """``H*``, m²."""
        return self.maximum.value

    @property
    def configurations(self) -> np.ndarray:
        """The maximisers ``(q2*, q3*)`` and ``(-q2*, -q3*)`` in rad, ``q2* > 0`` first."""
        return self.maximum.configurations

    @property
    def accuracy(self) -> float:
        """An estimate of ``|H* - value|``, m²."""
        return self.maximum.accuracy

    @property
    def grid_value(self) -> float:
        """The best value on the grid, m²."""
        return self.maximum.grid_value

    @property
    def grid_configuration(self) -> np.ndarray:
        """Where on the grid, in rad, wrapped to (-pi, pi]."""
        return wrap(self.maximum.grid_configuration)

    @property
    def accuracy_bound(self) -> str:
        """:attr:`accuracy` as the power of ten it stays below, e.g. ``'1e-15 m²'`` (an estimate
        of an error, not a value: its leading digits would be round-off)."""
        bound = 10.0 ** math.ceil(math.log10(self.accuracy)) if self.accuracy > 0 else 0.0
        return formats.manipulability(bound)

    @property
    def grid(self) -> str:
        """The exam's method: the grid and its best point."""
        return (f"on the exam's grid (step {formats.radians(self.step)} over "
                f"[{angle(-math.pi)}, {angle(math.pi)}]²) the largest value of H is "
                f"{formats.manipulability(self.grid_value)}, at (q2, q3) = "
                f"{vector(self.grid_configuration)}")

    @property
    def refinement(self) -> str:
        """The ascent from the grid's best point: ``H*``, its maximiser and its accuracy."""
        return (f"a quasi-Newton ascent on H² from there gives H* = "
                f"{formats.manipulability(self.value)} at (q2*, q3*) = "
                f"{vector(self.configurations[0])} (accuracy {self.accuracy_bound})")

    @property
    def symmetry(self) -> str:
        """The second maximiser (:data:`MAXIMISER_SYMMETRY`, with its numbers)."""
        head, tail = MAXIMISER_SYMMETRY.split(" is ", 1)
        return f"{head} = {vector(self.configurations[1])} is {tail}"

    @property
    def steps(self) -> tuple[str, ...]:
        """The grid, the ascent and the symmetry, each a sentence."""
        return tuple(f"{capital_first(step)}."
                     for step in (self.grid, self.refinement, self.symmetry))

    @property
    def reason(self) -> str:
        """:attr:`steps` in one paragraph."""
        return " ".join(self.steps)


def max_manipulability(l1: float, l2: float, l3: float,
                       step: float = GRID_STEP) -> MaxManipulability:
    """The maximum of ``H`` for the arm ``l1, l2, l3`` (m), found as the exam does (a grid of
    step ``step`` rad, then refined), with its explanation.

    >>> import textwrap
    >>> answer = max_manipulability(1, 0.5, 0.25)
    >>> print(textwrap.fill(answer.steps[1], 90))
    A quasi-Newton ascent on H² from there gives H* = 0.7955 m² at (q2*, q3*) = (84.24°,
    14.17°) (accuracy 1e-15 m²).
    >>> print(textwrap.fill(answer.symmetry, 90))
    H(q2, q3) = H(−q2, −q3) (sines are odd, squares even), so (−q2*, −q3*) = (-84.24°,
    -14.17°) is a maximum too, for any q1
    """
    return MaxManipulability(manipulability.max_manipulability(l1, l2, l3, step=step), step)
