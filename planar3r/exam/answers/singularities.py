"""Exercise 1, questions 3 and 4: the singular configurations and how they follow from eq. (1)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ...core import formats, kinematics, manipulability
from ...core.formats import angle, length, vector
from ...core.tolerances import SINGULAR_FRACTION
from ...core.validation import link_lengths
from .common import capital_first


# -- Exercise 1: singular configurations -----------------------------------------------------
@dataclass(frozen=True)
class SingularConfiguration:
    """One singular ``(q2, q3)`` (rad, any ``q1``) and what the arm looks like there.

    Attributes
    ----------
    q2, q3 : float
        0 or pi.
    kind : str
        What the arm looks like: 'stretched', 'link 3 folded back onto link 2', ...
    """

    q2: float
    q3: float
    kind: str

    @property
    def reason(self) -> str:
        """The pair and the arm's shape there, e.g. ``'(q2, q3) = (0°, 180°): link 3 folded back
        onto link 2'``."""
        return f"(q2, q3) = {vector((self.q2, self.q3))}: {self.kind}"


#: Why every singular configuration is singular, in words (the same for all four).
SINGULAR_REASON = ("s2 = s3 = s23 = 0: every link lies on one line through the base, so all "
                   "three joints move the tip across that line and none along it (J has rank 1)")


#: What the arm looks like at each singular pair, by whether ``q2`` and ``q3`` are half a turn.
_KINDS = {(False, False): "stretched, all three links along one ray from the base",
          (False, True): "link 3 folded back onto link 2",
          (True, False): "links 2 and 3 folded back onto link 1",
          (True, True): "link 2 folded back onto link 1, link 3 forward again"}


def singular_configurations() -> tuple[SingularConfiguration, ...]:
    """The four singular configurations of :func:`planar3r.core.manipulability.
    singular_configurations` (the same for every set of positive lengths), each with what the
    arm looks like there.

    ``H^2`` of eq. (1) is a sum of three squares; it vanishes iff ``s3 = 0``, ``s23 = 0`` and
    ``s2 = 0``: ``q2, q3`` in ``{0, pi}`` (-pi being the same angle).

    >>> [s.kind for s in singular_configurations()][1:3]
    ['link 3 folded back onto link 2', 'links 2 and 3 folded back onto link 1']
    """
    return tuple(SingularConfiguration(float(q2), float(q3),
                                       _KINDS[(math.cos(q2) < 0, math.cos(q3) < 0)])
                 for q2, q3 in manipulability.singular_configurations())


def nearest_singular(q2: float, q3: float) -> SingularConfiguration:
    """The singular configuration nearest ``(q2, q3)`` (rad): which one a configuration with
    ``H = 0`` is.

    >>> nearest_singular(math.pi, 0.0).kind
    'links 2 and 3 folded back onto link 1'
    """
    def distance(s: SingularConfiguration) -> float:
        return abs(math.cos(q2) - math.cos(s.q2)) + abs(math.cos(q3) - math.cos(s.q3))

    return min(singular_configurations(), key=distance)


#: Eq. (1) of the exam, squared: ``H²`` as the sum of the squares of J's three 2×2 minors.
SUM_OF_SQUARES = ("H² = det(J Jᵀ) = (l1 (l2 s2 + l3 s23))² + (l3 (l1 s23 + l2 s3))² + "
                  "(l2 l3 s3)²")

#: When that sum vanishes, without the configurations it gives and without a number (the sheet
#: and the explorer say it; a practice hint only names the sum of squares: it would give the
#: configurations away).
VANISHING_RULE = ("H² is a sum of three squares, so H vanishes iff each of them does: iff s3, "
                  "s23 and s2 all vanish, for any q1 and any positive lengths")

#: What the four singular configurations have in common, seen from the base.
SINGULAR_SHAPE = "the arm stretched or folded along a ray from the base"


@dataclass(frozen=True)
class Singularities:
    """Question 3 and 4 of Exercise 1 derived: ``H²`` as a sum of three squares that does not
    depend on ``q1``, when it vanishes, and the four singular configurations.

    Attributes
    ----------
    lengths : (float, float, float)
        ``l1, l2, l3`` in m.
    configurations : tuple of SingularConfiguration
        The four singular ``(q2, q3)``, the same for every set of positive lengths.
    """

    lengths: tuple[float, float, float]
    configurations: tuple[SingularConfiguration, ...]

    @property
    def squares(self) -> str:
        """Eq. (1) squared, a sum of three squares."""
        return f"{SUM_OF_SQUARES} (eq. (1)), independent of q1"

    @property
    def rule(self) -> str:
        """When it vanishes, and the angles that follows for."""
        return (f"{VANISHING_RULE}, so q2, q3 ∈ {{{angle(0.0)}, {angle(math.pi)}}} "
                f"({angle(-math.pi)} being the same angle as {angle(math.pi)})")

    @property
    def pairs(self) -> str:
        """The singular pairs, e.g. ``'(0°, 0°), (0°, 180°), (180°, 0°), (180°, 180°)'``."""
        return ", ".join(vector((s.q2, s.q3)) for s in self.configurations)

    @property
    def reason(self) -> str:
        """Why each of them is singular (:data:`SINGULAR_REASON`)."""
        return SINGULAR_REASON

    @property
    def steps(self) -> tuple[str, ...]:
        """Question 3 derived, one sentence each: the squares, the rule, each configuration,
        and why they are singular."""
        return (f"{self.squares}.", f"{capital_first(self.rule)}.",
                *(f"{s.reason}." for s in self.configurations), f"In each, {self.reason}.")

    @property
    def frame(self) -> str:
        """Why ``det(J Jᵀ)`` does not depend on ``q1``."""
        return ("Seen from link 1, ¹J = ¹R₀ J depends on q2 and q3 only, and rotating the "
                "velocities by ¹R₀ (det = 1) does not change det(J Jᵀ)")

    @property
    def minors(self) -> str:
        """The sum of squares by Cauchy-Binet."""
        return ("By Cauchy–Binet, det(J Jᵀ) is the sum of the squares of J's three 2×2 minors: "
                "l1 (l2 s2 + l3 s23), l3 (l1 s23 + l2 s3) and l2 l3 s3")

    @property
    def with_numbers(self) -> str:
        """The sum of squares for these lengths, e.g. ``'With l = (1, 0.5, 0.25) m: H² = (0.5
        s2 + 0.25 s23)² + ...'``."""
        l1, l2, l3 = self.lengths

        def f(x: float) -> str:
            return formats.manipulability(x, unit=False)

        return (f"With l = {vector(self.lengths, length)}: H² = ({f(l1 * l2)} s2 + "
                f"{f(l1 * l3)} s23)² + ({f(l1 * l3)} s23 + {f(l2 * l3)} s3)² + "
                f"({f(l2 * l3)} s3)² [m⁴]")

    @property
    def independence(self) -> tuple[str, ...]:
        """Question 4 derived, one sentence each: the frame of link 1, the minors, the sum of
        squares with the numbers."""
        return (f"{self.frame}.", f"{self.minors}.", f"{self.with_numbers}.")


def singularities(l1: float, l2: float, l3: float) -> Singularities:
    """The derivation of the singular configurations for the arm ``l1, l2, l3`` (m).

    >>> answer = singularities(1, 0.5, 0.25)
    >>> answer.pairs
    '(0°, 0°), (0°, 180°), (180°, 0°), (180°, 180°)'
    >>> import textwrap
    >>> print(textwrap.fill(answer.with_numbers, 80))
    With l = (1, 0.5, 0.25) m: H² = (0.5 s2 + 0.25 s23)² + (0.25 s23 + 0.125 s3)² +
    (0.125 s3)² [m⁴]
    """
    return Singularities(link_lengths(l1, l2, l3), singular_configurations())


@dataclass(frozen=True)
class ConfigurationVerdict:
    """Whether a configuration ``(q2, q3)`` (rad, any ``q1``) is singular: ``H`` there against
    the arm's maximum ``H*``.

    Attributes
    ----------
    q2, q3 : float
        The configuration, rad.
    H, H_max : float
        ``H`` there and the arm's ``H*``, m² (as far as floats hold them: 0 below 1e-308 m²,
        infinite beyond 1.8e308 m²).
    fraction : float
        ``H / H*``, computed for the arm at size 1 (the same for every size).
    """

    q2: float
    q3: float
    H: float
    H_max: float
    fraction: float

    @property
    def decided(self) -> bool:
        """Whether floats decide the verdict: not when ``H`` is below the smallest float
        everywhere, even at size 1 (links in ratios beyond what floats hold, 1e300 to 1)."""
        return not math.isnan(self.fraction)

    @property
    def singular(self) -> bool:
        """Whether ``H`` is zero, to round-off: below
        :data:`~planar3r.core.tolerances.SINGULAR_FRACTION` of ``H*``."""
        return self.fraction < SINGULAR_FRACTION

    @property
    def nearest(self) -> SingularConfiguration:
        """The singular configuration nearest this one (which one it is, when singular)."""
        return nearest_singular(self.q2, self.q3)

    @property
    def word(self) -> str:
        """``'singular'``, ``'regular'`` or (not :attr:`decided`) ``'undecided'``."""
        if not self.decided:
            return "undecided"
        return "singular" if self.singular else "regular"

    @property
    def reason(self) -> str:
        """The verdict and why, e.g. ``'singular: (q2, q3) = (0°, 0°): stretched, ...; s2 = s3 =
        s23 = 0: ...'`` or ``'regular: J has rank 2, so the tip can move in every direction'``."""
        if not self.decided:
            return ("undecided: H is below the smallest float at every configuration of this arm, "
                    "whose links' ratios exceed what floats hold")
        if self.singular:
            return f"singular: {self.nearest.reason}; {SINGULAR_REASON}"
        return "regular: J has rank 2, so the tip can move in every direction"

    @property
    def ellipse(self) -> str:
        """What the velocity ellipse ``{J q̇ : |q̇| ≤ 1}`` is here."""
        if not self.decided:
            return "too thin for floats to tell its shape"
        if self.singular:
            return ("collapsed to a segment across the line through the base and the tip: "
                    "the configuration is singular")
        return "a true ellipse: the configuration is regular"


def configuration_verdict(l1: float, l2: float, l3: float, q2: float, q3: float,
                          H_max: float | None = None) -> ConfigurationVerdict:
    """Whether the configuration ``(q2, q3)`` (rad) of the arm ``l1, l2, l3`` (m) is singular;
    ``H_max``, the arm's ``H*`` (m²), computed when not given. The verdict is decided at size 1
    (:func:`planar3r.core.kinematics.arm_scale`), so an arm of any size gets it.

    >>> configuration_verdict(1, 0.5, 0.25, 0.0, math.pi).reason.split(";")[0]
    'singular: (q2, q3) = (0°, 180°): link 3 folded back onto link 2'
    >>> configuration_verdict(1, 0.5, 0.25, math.pi / 2, 0.0).word
    'regular'
    >>> configuration_verdict(1e-300, 1e-300, 1e-300, math.pi / 2, 0.0).word
    'regular'
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    scale = kinematics.arm_scale(l1, l2, l3)
    unit = (l1 / scale, l2 / scale, l3 / scale)
    unit_max = manipulability.max_manipulability(*unit).value
    H_unit = float(manipulability.manipulability(*unit, q2, q3))
    fraction = H_unit / unit_max if unit_max > 0 else math.nan
    if H_max is None:
        H_max = unit_max * scale * scale
    H = float(manipulability.manipulability(l1, l2, l3, q2, q3))
    return ConfigurationVerdict(float(q2), float(q3), H, float(H_max), fraction)
