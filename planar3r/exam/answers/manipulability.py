"""The bonus exercise: the maximum of ``H``, its two maximisers and their symmetry."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...core import formats, kinematics, manipulability
from ...core.angles import wrap
from ...core.formats import angle, vector
from ...core.manipulability import GRID_STEP, ManipulabilityMaximum, grid_axis
from ...core.validation import link_lengths
from .common import capital_first, compare_lengths
from .singularities import singularities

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
    lengths : (float, float, float), optional
        ``l1, l2, l3`` in m, when known.
    """

    maximum: ManipulabilityMaximum
    step: float = GRID_STEP
    lengths: tuple[float, float, float] | None = None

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
        accuracy = self.accuracy
        if not math.isfinite(accuracy) or accuracy <= 0:
            return formats.manipulability(max(accuracy, 0.0))  # ∞ beyond floats, or 0
        bound = 10.0 ** math.ceil(math.log10(accuracy))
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
    def equal_links(self) -> bool:
        """Whether the three links are equal (to round-off of the arm's size)."""
        if self.lengths is None:
            return False
        l1, l2, l3 = self.lengths
        scale = l1 + l2 + l3
        return compare_lengths(l1, l2, scale) == compare_lengths(l2, l3, scale) == "="

    @property
    def per_square(self) -> float:
        """``H* / l1²`` (dimensionless): with equal links ``ℓ``, ``H* = per_square ℓ²``."""
        if self.lengths is None:
            raise ValueError("per_square needs the lengths (max_manipulability gives them)")
        scale = kinematics.arm_scale(*self.lengths)
        if scale == 1:
            return self.value / self.lengths[0] ** 2
        l1, l2, l3 = (length / scale for length in self.lengths)  # H*/l1² is the same at size 1
        return manipulability.max_manipulability(l1, l2, l3, step=self.step).value / l1**2

    @property
    def scaling(self) -> str:
        """For equal links ``ℓ``, how the maximum scales (empty otherwise): ``H`` is homogeneous
        of degree 2 in the lengths, so the maximisers do not depend on ``ℓ``, and ``H* = k ℓ²``."""
        if not self.equal_links:
            return ""
        return (f"equal links ℓ: H is ℓ² times that of links of 1 m, so the maximisers do not "
                f"depend on ℓ and H* = {formats.manipulability(self.per_square, unit=False)} ℓ²")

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
    l1, l2, l3 = link_lengths(l1, l2, l3)
    return MaxManipulability(manipulability.max_manipulability(l1, l2, l3, step=step), step,
                             (l1, l2, l3))


@dataclass(frozen=True)
class ManipulabilitySurface:
    """Question 1 of the bonus exercise: ``H`` plotted over ``(q2, q3)``, on the exam's grid, and
    where it vanishes.

    Attributes
    ----------
    lengths : (float, float, float)
        ``l1, l2, l3`` in m.
    step : float
        The grid's step in rad (the exam's 0.02).
    """

    lengths: tuple[float, float, float]
    step: float = GRID_STEP

    @property
    def points(self) -> int:
        """Points per axis of the grid."""
        return len(grid_axis(self.step))

    @property
    def size(self) -> str:
        """The grid's size, e.g. ``'315 × 315, step 0.02 rad'``."""
        return f"{self.points} × {self.points}, step {formats.radians(self.step)}"

    @property
    def grid(self) -> str:
        """The exam's grid of ``(q2, q3)``."""
        n = self.points
        return (f"H is computed on the exam's grid: {n} × {n} = {n * n} configurations (q2, q3) "
                f"over [{angle(-math.pi)}, {angle(math.pi)}]², step {formats.radians(self.step)}")

    @property
    def broadcast(self) -> str:
        """How the grid is computed without a loop."""
        return ("eq. (1) needs only the sines and cosines of the two axes (s23 = s2 c3 + c2 s3), "
                "so the whole table is broadcast from them, without a loop")

    @property
    def pairs(self) -> str:
        """The singular pairs, where ``H = 0``."""
        return singularities(*self.lengths).pairs

    @property
    def zeros(self) -> str:
        """Where the surface touches 0, for any lengths."""
        return (f"H = 0 at the singular pairs (q2, q3) = {self.pairs} and nowhere else: the "
                "surface touches 0 at the centre of the square, the middle of each side and "
                "its corners")

    @property
    def steps(self) -> tuple[str, ...]:
        """The grid, its computation and the zeros, each a sentence."""
        return tuple(f"{capital_first(step)}." for step in (self.grid, self.broadcast,
                                                             self.zeros))


def manipulability_surface(l1: float, l2: float, l3: float,
                           step: float = GRID_STEP) -> ManipulabilitySurface:
    """``H`` over ``(q2, q3)`` for the arm ``l1, l2, l3`` (m) on the grid of step ``step`` rad.

    >>> manipulability_surface(1, 0.5, 0.25).size
    '315 × 315, step 0.02 rad'
    """
    return ManipulabilitySurface(link_lengths(l1, l2, l3), float(step))
