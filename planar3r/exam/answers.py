"""The exam's answers, each together with the facts that explain it.

Every explanation the project prints -- the solution sheet, its JSON, the explorers' readouts,
the notebooks' text -- formats one of these frozen objects; none writes its own. Each object
holds the numbers that decide its answer (an interval and its ends, a distance and the range it
is compared with, a displacement and ``V^2/A``) and says, in one sentence (``reason``), what
decides it, with those numbers. An output that wants less (a readout that holds the answers back)
formats fewer fields; it never rephrases them.

- :func:`primary_workspace` -- its radii and which link leaves a hole;
- :func:`secondary_workspace` -- its two pieces (:class:`SecondaryPiece`: the annulus between the
  sub-arm's rims, the disk around its hole), each with its interval and the condition that
  decides whether it is empty;
- :func:`reachability` -- whether a pose is reached, and where its wrist point lies against the
  sub-arm's annulus (outside, in the hole, on a rim, on the base: any ``q1``);
- :func:`singular_configurations` -- the four singular ``(q2, q3)`` and what the arm looks like;
- :func:`singularities` -- how they follow from eq. (1): ``H²`` a sum of three squares that does
  not depend on ``q1`` (:data:`SUM_OF_SQUARES`), zero iff each square is
  (:data:`VANISHING_RULE`);
- :func:`max_manipulability` -- ``H*``, its two maximisers (:data:`MAXIMISER_SYMMETRY`), the
  exam's grid value and the ascent's accuracy;
- :func:`joint_case` -- a joint's profile case (a-d), decided by ``Delta`` against ``V^2/A``;
- :func:`motion_times` -- a motion's time, the joints that set it and those with slack;
- :func:`choose` -- the candidate motions of a task, the fastest, and ties (one tolerance,
  :data:`~planar3r.core.tolerances.TIME_RTOL`);
- :func:`uniqueness` -- whether the minimum-time trajectory is unique, and why (and
  :func:`free_q1`, the sentence for a pose whose wrist is on the base).

Lengths in m, angles in rad, times in s, as everywhere in the package; sentences show degrees.
Every number in a sentence is written by the formatter of its quantity
(:mod:`planar3r.core.formats`).

>>> answer = secondary_workspace(1, 1, 1.5)
>>> [(p.piece, p.empty) for p in answer.pieces], answer.region.annuli
([('annulus', True), ('disk', False)], ((0.0, 0.5),))
>>> import textwrap
>>> print(textwrap.fill(answer.pieces[1].reason, 96))
Disk piece [0, min(l3 − |l1 − l2|, l1 + l2 − l3)] = [0, 0.5] m: the wrist circle goes round the
sub-arm's hole, since |l1 − l2| = 0 m ≤ l3 = 1.5 m ≤ l1 + l2 = 2 m.
"""

from __future__ import annotations

import decimal
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..core import formats, kinematics, manipulability, workspace
from ..core._checks import finite_scalar, link_lengths
from ..core.angles import wrap
from ..core.formats import angle, interval, length, time, vector
from ..core.manipulability import GRID_STEP, ManipulabilityMaximum
from ..core.planning import RestToRestPlan
from ..core.tolerances import HALF_TURN_RTOL, RADIUS_RTOL, TIME_RTOL
from ..core.trajectory import JointProfile, Motion, case_b_displacement
from ..core.workspace import Region

# TIME_RTOL (:mod:`planar3r.core.tolerances`): two times within this fraction of the larger one are
# the same time, for ties between candidates and for the joints that finish exactly at ``T``.


def same_time(a: float, b: float) -> bool:
    """Whether two durations (s) are the same to :data:`TIME_RTOL`.

    >>> same_time(1.5, 1.5 + 1e-12), same_time(1.5, 1.75)
    (True, False)
    """
    return abs(a - b) <= TIME_RTOL * max(abs(a), abs(b))


# -- numbers in sentences: planar3r.core.formats ------------------------------------------------
def fmt(x: float, digits: int = 4) -> str:
    """The old name of :func:`planar3r.core.formats.number` (the one rule for a number in a
    sentence); the package writes each quantity with its own formatter of that module.

    >>> fmt(0.75), fmt(1.0), fmt(-0.0), fmt(1.19029), fmt(180, 0), fmt(1e200), fmt(math.inf)
    ('0.75', '1', '0', '1.1903', '180', '1e+200', '∞')
    """
    return formats.number(x, digits)


def fmt_deg(angle: float, digits: int = formats.ANGLE_DECIMALS) -> str:
    """The old name of :func:`planar3r.core.formats.angle`: an angle in rad as degrees, e.g.
    ``'53.13°'`` (to ``digits`` decimals).

    >>> fmt_deg(math.pi / 2), fmt_deg(2 * math.atan(0.5))
    ('90°', '53.13°')
    """
    return formats.number(math.degrees(angle), digits) + "°"


def joints_text(joints: Sequence[int]) -> str:
    """'joint 1', 'joints 1 and 3', 'joints 1, 2 and 3' (1-based numbers).

    >>> joints_text([2]), joints_text([1, 3]), joints_text([1, 2, 3])
    ('joint 2', 'joints 1 and 3', 'joints 1, 2 and 3')
    """
    names = [str(k) for k in joints]
    if len(names) == 1:
        return f"joint {names[0]}"
    return f"joints {', '.join(names[:-1])} and {names[-1]}"


def _compare(a: float, b: float, scale: float) -> str:
    """'<', '=' or '>' between two lengths (m), equal to round-off of ``scale``."""
    if abs(a - b) <= RADIUS_RTOL * scale:
        return "="
    return "<" if a < b else ">"


_WEAK = {"<": "≤", "=": "=", ">": "≥"}


# -- Exercise 1: workspaces ------------------------------------------------------------------
@dataclass(frozen=True)
class PrimaryWorkspace:
    """The primary workspace ``[r1, R1]`` and what makes its hole.

    Attributes
    ----------
    lengths : (float, float, float)
        ``l1, l2, l3`` in m.
    region : Region
        The annulus (a disk when ``r1 = 0``).
    terms : (float, float, float)
        ``|l1 - l2| - l3``, ``|l2 - l3| - l1``, ``|l1 - l3| - l2`` in m (the exam's formula takes
        the largest of them and 0).
    longest : int
        The longest link, 1-based (the only one that can leave a hole).
    """

    lengths: tuple[float, float, float]
    region: Region
    terms: tuple[float, float, float]
    longest: int

    @property
    def r1(self) -> float:
        """Inner radius, m."""
        return self.region.annuli[0][0]

    @property
    def R1(self) -> float:
        """Outer radius, m."""
        return self.region.annuli[0][1]

    @property
    def has_hole(self) -> bool:
        """True when the tip cannot reach the base (``r1 > 0``)."""
        return self.r1 > 0

    @property
    def formula(self) -> str:
        """The radii by the exam's formula, with the numbers."""
        terms = ", ".join(length(t, unit=False) for t in self.terms)
        return (f"R1 = l1 + l2 + l3 = {length(self.R1)}; r1 = max{{|l1 − l2| − l3, "
                f"|l2 − l3| − l1, |l1 − l3| − l2, 0}} = max{{{terms}, 0}} = {length(self.r1)}")

    @property
    def reason(self) -> str:
        """Why there is a hole (or none), with the numbers."""
        k = self.longest
        others = [i + 1 for i in range(3) if i + 1 != k]
        rest = sum(self.lengths) - self.lengths[k - 1]
        if self.has_hole:
            return (f"link {k} ({length(self.lengths[k - 1])}) is longer than links "
                    f"{others[0]} and {others[1]} together ({length(rest)}), so the tip stays at "
                    f"least r1 = {length(self.lengths[k - 1], unit=False)} − "
                    f"{length(rest, unit=False)} = {length(self.r1)} from the base")
        return (f"no link is longer than the other two together (the longest, link {k}, "
                f"{length(self.lengths[k - 1])} ≤ {length(rest)}), so the links can close a "
                f"triangle and bring the tip onto the base: no hole")


def primary_workspace(l1: float, l2: float, l3: float) -> PrimaryWorkspace:
    """The primary workspace of the arm with its explanation.

    >>> answer = primary_workspace(1, 0.5, 0.25)
    >>> answer.r1, answer.R1, answer.longest
    (0.25, 1.75, 1)
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    scale = l1 + l2 + l3
    terms = tuple(workspace.snap(t, scale) for t in
                  (abs(l1 - l2) - l3, abs(l2 - l3) - l1, abs(l1 - l3) - l2))
    longest = int(np.argmax([l1, l2, l3])) + 1
    return PrimaryWorkspace((l1, l2, l3), workspace.primary_workspace(l1, l2, l3), terms, longest)


@dataclass(frozen=True)
class SecondaryPiece:
    """One of the two candidate pieces of the secondary workspace.

    Attributes
    ----------
    piece : str
        ``'annulus'`` (the wrist circle between the sub-arm's rims) or ``'disk'`` (the wrist
        circle around the sub-arm's hole).
    lo, hi : float
        The piece's radii before emptiness is decided, m (``lo > hi``: empty).
    empty : bool
        Whether the piece holds no point (to round-off, :func:`planar3r.core.workspace.
        interval_is_empty`).
    reason : str
        The interval and the condition that decides it, with the numbers.
    """

    piece: str
    lo: float
    hi: float
    empty: bool
    reason: str

    @property
    def interval(self) -> tuple[float, float]:
        """``(lo, hi)`` in m."""
        return (self.lo, self.hi)


@dataclass(frozen=True)
class SecondaryWorkspace:
    """The secondary workspace, its two pieces and the sub-arm's annulus they come from.

    Attributes
    ----------
    lengths : (float, float, float)
        ``l1, l2, l3`` in m.
    ra, Ra : float
        The two-link sub-arm's annulus ``[|l1 - l2|, l1 + l2]``, m: where the wrist can be.
    pieces : (SecondaryPiece, SecondaryPiece)
        The annulus piece and the disk piece.
    region : Region
        Their union (:func:`planar3r.core.workspace.secondary_workspace`): touching pieces merge.
    """

    lengths: tuple[float, float, float]
    ra: float
    Ra: float
    pieces: tuple[SecondaryPiece, SecondaryPiece]
    region: Region

    @property
    def shape(self) -> str:
        """'empty', 'annulus', 'disk', 'disk + annulus', ... (:meth:`Region.describe`)."""
        return self.region.describe()

    @property
    def merged(self) -> bool:
        """True when both pieces hold points but touch, so the region is one piece."""
        return all(not p.empty for p in self.pieces) and len(self.region.annuli) == 1

    @property
    def construction(self) -> str:
        """The construction, in one sentence with the numbers."""
        l3 = self.lengths[2]
        return (f"With every orientation φ the wrist runs round the circle of radius l3 = "
                f"{length(l3)} about the end-effector, so that whole circle must lie in the "
                f"sub-arm's annulus [|l1 − l2|, l1 + l2] = {interval(self.ra, self.Ra)}; "
                f"at distance ρ from the base the circle spans [|ρ − l3|, ρ + l3]")

    @property
    def reason(self) -> str:
        """What the region is, from its pieces."""
        kept = [p for p in self.pieces if not p.empty]
        if not kept:
            return "both pieces are empty: no point is reached with every orientation"
        if self.merged:
            annulus, disk = self.pieces
            return (f"both pieces hold points, and they touch at ρ = {length(disk.hi)}, so they "
                    f"merge into one {self.shape}")
        if len(kept) == 2:
            return "both pieces hold points"
        return f"only the {kept[0].piece} piece holds points"


def region_text(region: Region) -> str:
    """The region as bounds on ``ρ = sqrt(x² + y²)`` (m), e.g. ``'0.75 ≤ ρ ≤ 1.25 m'``
    (:func:`planar3r.core.formats.bounds`: ``ρ = 1 m`` for an annulus thinner than the printed
    decimals).

    >>> region_text(Region(((0.0, 0.5), (0.75, 1.25))))
    'ρ ≤ 0.5 m or 0.75 ≤ ρ ≤ 1.25 m'
    >>> region_text(Region(((0.99999999, 1.00000001),)))
    'ρ = 1 m'
    """
    if region.is_empty:
        return "no point"
    parts = []
    for (inner, outer), shape in zip(region.annuli, region.shapes, strict=True):
        if shape == "point":
            parts.append("only the base itself (ρ = 0, a single point)")
        elif shape == "circle":
            parts.append(f"only the circle ρ = {length(outer)} (a single circle)")
        elif shape == "disk":
            parts.append(f"ρ ≤ {length(outer)}")
        else:
            parts.append(formats.bounds(inner, outer, "ρ", length))
    return " or ".join(parts)


def secondary_workspace(l1: float, l2: float, l3: float) -> SecondaryWorkspace:
    """The secondary workspace of the arm with its two pieces explained.

    The annulus piece ``[l3 + ra, Ra - l3]`` holds points iff the wrist circle's diameter
    ``2 l3`` fits in the sub-arm's ring, of width ``Ra - ra = 2 min(l1, l2)``; the disk piece
    ``[0, min(l3 - ra, Ra - l3)]`` iff the circle can go round the sub-arm's hole and stay within
    its reach, ``ra <= l3 <= Ra`` (see :mod:`planar3r.core.workspace`).

    Examples
    --------
    >>> answer = secondary_workspace(1, 0.5, 0.25)
    >>> [(p.piece, p.interval, p.empty) for p in answer.pieces]
    [('annulus', (0.75, 1.25), False), ('disk', (0.0, -0.25), True)]
    >>> import textwrap
    >>> print(textwrap.fill(answer.pieces[1].reason, 90))
    Disk piece [0, min(l3 − |l1 − l2|, l1 + l2 − l3)] = [0, -0.25] m is empty: the wrist
    circle is too small to go round the sub-arm's hole, l3 = 0.25 m < |l1 − l2| = 0.5 m.
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    scale = l1 + l2 + l3
    ra, Ra = abs(l1 - l2), l1 + l2
    (a_lo, a_hi), (d_lo, d_hi) = workspace.secondary_pieces(l1, l2, l3)
    a_empty = workspace.interval_is_empty(a_lo, a_hi, scale)
    d_empty = workspace.interval_is_empty(d_lo, d_hi, scale)

    width = Ra - ra  # 2 min(l1, l2)
    # A piece's radii were snapped equal up to RADIUS_RTOL of the arm (workspace.snap): the same
    # test as the region's shapes, so "exactly" here is said when, and only when, the shape says
    # 'circle' or 'point'.
    ring = "=" if a_hi == a_lo else "<"
    head = f"Annulus piece [l3 + |l1 − l2|, l1 + l2 − l3] = {interval(a_lo, a_hi)}"
    if a_empty:
        annulus = (f"{head} is empty: the wrist circle is wider than the sub-arm's ring, "
                   f"2 l3 = {length(2 * l3)} > 2 min(l1, l2) = {length(width)}.")
    else:
        annulus = (f"{head}: the wrist circle fits between the sub-arm's rims, since "
                   f"2 l3 = {length(2 * l3)} {_WEAK[ring]} 2 min(l1, l2) = {length(width)}"
                   + (" (exactly: the piece is a circle)." if ring == "=" else "."))
    head = f"Disk piece [0, min(l3 − |l1 − l2|, l1 + l2 − l3)] = {interval(d_lo, d_hi)}"
    if d_empty and l3 < ra:
        disk = (f"{head} is empty: the wrist circle is too small to go round the sub-arm's "
                f"hole, l3 = {length(l3)} < |l1 − l2| = {length(ra)}.")
    elif d_empty:
        disk = (f"{head} is empty: around the base the wrist circle leaves the sub-arm's "
                f"reach, l3 = {length(l3)} > l1 + l2 = {length(Ra)}.")
    else:
        low, high = _compare(ra, l3, scale), _compare(l3, Ra, scale)
        disk = (f"{head}: the wrist circle goes round the sub-arm's hole, since "
                f"|l1 − l2| = {length(ra)} {_WEAK[low]} l3 = {length(l3)} {_WEAK[high]} "
                f"l1 + l2 = {length(Ra)}"
                + (" (exactly: the piece is the base point alone)." if d_hi == 0 else "."))
    pieces = (SecondaryPiece("annulus", a_lo, a_hi, a_empty, annulus),
              SecondaryPiece("disk", d_lo, d_hi, d_empty, disk))
    return SecondaryWorkspace((l1, l2, l3), ra, Ra, pieces,
                              workspace.secondary_workspace(l1, l2, l3))


# -- Exercise 2: reachability of a pose ------------------------------------------------------
@dataclass(frozen=True)
class Reachability:
    """Whether a pose ``(x, y, phi)`` is reached, and where its wrist point lies.

    Attributes
    ----------
    pose : (float, float, float)
        ``x, y`` in m, ``phi`` in rad.
    lengths : (float, float, float)
        ``l1, l2, l3`` in m.
    wrist_distance : float
        ``|p - l3 (cos phi, sin phi)|`` in m; ``inf`` for a pose beyond the stretched arm.
    ra, Ra : float
        The sub-arm's annulus, m.
    solutions : ndarray, shape (n, 3)
        The inverse-kinematics solutions in rad (:func:`planar3r.core.kinematics.ik`).
    free_q1 : bool
        True when the wrist is on the base (``l1 = l2``): every ``q1`` is a solution.
    """

    pose: tuple[float, float, float]
    lengths: tuple[float, float, float]
    wrist_distance: float
    ra: float
    Ra: float
    solutions: np.ndarray
    free_q1: bool

    @property
    def reachable(self) -> bool:
        """True when the pose has a solution."""
        return len(self.solutions) > 0

    @property
    def where(self) -> str:
        """'beyond reach', 'in the hole', 'on the outer rim', 'on the inner rim', 'on the base'
        or 'inside': the wrist point against the sub-arm's annulus."""
        if self.free_q1:
            return "on the base"
        if not self.reachable:
            return "beyond reach" if self.wrist_distance > self.Ra else "in the hole"
        q2 = self.solutions[:, 1]
        if len(self.solutions) == 2:
            return "inside"
        return "on the outer rim" if abs(q2[0]) < 1 else "on the inner rim"

    @property
    def count(self) -> str:
        """'no solution', 'one solution', 'two solutions' or 'any q1'."""
        if self.free_q1:
            return "any q1"
        return ("no solution", "one solution", "two solutions")[len(self.solutions)]

    @property
    def reason(self) -> str:
        """Why the pose has its solutions, with the numbers."""
        r, ra, Ra = self.wrist_distance, self.ra, self.Ra
        if math.isinf(r):
            x, y, _ = self.pose
            return (f"out of reach: the end-effector would be {_distance_text(x, y)} from "
                    f"the base, beyond the stretched arm's l1 + l2 + l3 = "
                    f"{length(sum(self.lengths))}")
        wrist = f"the wrist point (x − l3 cos φ, y − l3 sin φ) is {length(r)} from the base"
        annulus = f"[|l1 − l2|, l1 + l2] = {interval(ra, Ra)}"
        where = self.where
        if where == "beyond reach":
            return (f"out of reach: {wrist}, beyond the l1 + l2 = {length(Ra)} that links 1 and 2 "
                    f"reach")
        if where == "in the hole":
            return (f"out of reach: {wrist}, inside the hole of the annulus {annulus} that "
                    f"links 1 and 2 reach")
        if where == "on the base":
            return ("any q1: the wrist is on the base (l1 = l2, links 1 and 2 folded), so the "
                    "arm can turn about it; q2 = 180°, q3 = φ − q1 − 180°")
        if where == "inside":
            return (f"two solutions (elbow one way or the other): {wrist}, inside the annulus "
                    f"{annulus} of links 1 and 2")
        stretched = where == "on the outer rim"
        return (f"one solution: {wrist}, on the {'outer' if stretched else 'inner'} rim of the "
                f"annulus {annulus}, with links 1 and 2 {'stretched' if stretched else 'folded'}")


def _distance_text(x: float, y: float) -> str:
    """``length(hypot(x, y))``, also for a distance beyond the largest float (as a decimal, to
    the significant digits of :func:`planar3r.core.formats.number`).

    >>> _distance_text(3, 4), _distance_text(1.7e308, 1.7e308)
    ('5 m', '2.404e+308 m')
    """
    d = math.hypot(x, y)
    if math.isfinite(d):
        return length(d)
    half = decimal.Decimal(math.hypot(x / 2, y / 2))
    return f"{half * 2:.{formats.SIGNIFICANT}g} m"


def reachability(l1: float, l2: float, l3: float, x: float, y: float,
                 phi: float) -> Reachability:
    """Whether the pose ``(x, y, phi)`` (m, m, rad) is reached, with its solutions and why.

    Examples
    --------
    >>> answer = reachability(1, 0.5, 0.25, 3.0, 0.0, 0.0)
    >>> answer.reachable, answer.where
    (False, 'beyond reach')
    >>> reachability(1, 1, 0.5, 0.5, 0.0, 0.0).count
    'any q1'
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    x, y = finite_scalar("x", x, "m"), finite_scalar("y", y, "m")
    phi = finite_scalar("phi", phi, "rad")
    solutions = kinematics.ik(l1, l2, l3, x, y, phi)
    _, _, r, _ = kinematics._wrist(l1, l2, l3, x, y, phi)
    free = kinematics.wrist_on_base(l1, l2, l3, x, y, phi)
    return Reachability((x, y, phi), (l1, l2, l3), r, abs(l1 - l2), l1 + l2, solutions, free)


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


def singular_configurations() -> tuple[SingularConfiguration, ...]:
    """The four singular configurations, the same for every set of positive lengths.

    ``H^2`` of eq. (1) is a sum of three squares; it vanishes iff ``s3 = 0``, ``s23 = 0`` and
    ``s2 = 0``: ``q2, q3`` in ``{0, pi}`` (-pi being the same angle).

    >>> [s.kind for s in singular_configurations()][1:3]
    ['link 3 folded back onto link 2', 'links 2 and 3 folded back onto link 1']
    """
    kinds = {(0, 0): "stretched, all three links along one ray from the base",
             (0, 1): "link 3 folded back onto link 2",
             (1, 0): "links 2 and 3 folded back onto link 1",
             (1, 1): "link 2 folded back onto link 1, link 3 forward again"}
    return tuple(SingularConfiguration(a * math.pi, b * math.pi, kind)
                 for (a, b), kind in kinds.items())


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

#: When that sum vanishes, without the configurations it gives and without a number (a practice
#: hint says it).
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


def capital_first(text: str) -> str:
    """``text`` with a capital first letter (a sentence of its own)."""
    return text[:1].upper() + text[1:]


def free_q1(ends: str) -> str:
    """The sentence for a free ``q1`` at ``ends`` (``'start'``, ``'goal'`` or ``'start and
    goal'``, as :attr:`Candidate.free_q1`): the wrist on the base, any ``q1`` reaching the pose.

    >>> free_q1("goal")
    "the goal's q1 is free (the wrist is on the base: every q1 reaches the pose)"
    >>> free_q1("start and goal")
    "the start's and the goal's q1 are free (the wrist is on the base: every q1 reaches the pose)"
    """
    named = " and ".join(f"the {end}'s" for end in ends.split(" and "))
    verb = "are" if " and " in ends else "is"
    return f"{named} q1 {verb} free (the wrist is on the base: every q1 reaches the pose)"


# -- Exercise 2: profile cases, motions, candidates ------------------------------------------
@dataclass(frozen=True)
class CaseRule:
    """What one of the exam's cases a-d means: its condition, its profile, its time.

    ``condition`` and ``time`` are templates with ``{i}`` for the joint's number:
    :meth:`for_joint` fills it in, :attr:`generic` leaves it out.
    """

    condition: str
    profile: str
    time: str

    def for_joint(self, i: int | str) -> tuple[str, str]:
        """``(condition, time)`` for joint ``i``, e.g. ``('Δ2 = V2²/A2', 'T2 = 2 V2/A2')``."""
        return self.condition.format(i=i), self.time.format(i=i)

    @property
    def generic(self) -> str:
        """The rule without joint numbers, e.g. ``'Δ > V²/A: accelerate ...; T = Δ/V + V/A'``."""
        condition, time = self.for_joint("")
        return f"{condition}: {self.profile}; {time}"


#: The exam's four cases of a joint's fastest rest-to-rest profile (eqs. (2)-(4)).
CASES = {
    "a": CaseRule("Δ{i} > V{i}²/A{i}", "accelerate at A, coast at V, decelerate at A",
                  "T{i} = Δ{i}/V{i} + V{i}/A{i}"),
    "b": CaseRule("Δ{i} = V{i}²/A{i}", "bang-bang, V reached only at mid-time (no coast)",
                  "T{i} = 2 V{i}/A{i}"),
    "c": CaseRule("Δ{i} < V{i}²/A{i}", "triangular, peak √(Δ A) below V at mid-time",
                  "T{i} = 2 √(Δ{i}/A{i})"),
    "d": CaseRule("Δ{i} = 0", "no motion, the joint stays still", "T{i} = 0"),
}


@dataclass(frozen=True)
class JointCase:
    """A joint's fastest profile, its case, and the comparison that decides it.

    Attributes
    ----------
    joint : int
        1, 2 or 3.
    profile : JointProfile
        The joint's profile.
    threshold : float
        ``V^2 / A`` in rad (``inf`` beyond any float).
    """

    joint: int
    profile: JointProfile

    @property
    def threshold(self) -> float:
        """``V^2/A`` in rad: the displacement of the bang-bang profile."""
        return case_b_displacement(self.profile.V, self.profile.A)

    @property
    def case(self) -> str:
        """'a', 'b', 'c' or 'd'."""
        return self.profile.case

    @property
    def rule(self) -> CaseRule:
        """The meaning of the case (:data:`CASES`)."""
        return CASES[self.case]

    @property
    def comparison(self) -> str:
        """``Delta`` against ``V^2/A`` with the numbers, e.g. ``'Δ = 53.13° < V²/A = 54°'``."""
        p, i = self.profile, self.joint
        delta = abs(p.delta)
        if self.case == "d":
            return f"Δ{i} = 0"
        sign = {"a": ">", "b": "=", "c": "<"}[self.case]
        return (f"Δ{i} = {angle(delta)} {sign} V{i}²/A{i} = "
                f"{formats.velocity(p.V, unit=False)}²/{formats.acceleration(p.A, unit=False)} = "
                f"{angle(self.threshold)}")

    @property
    def reason(self) -> str:
        """The case, why, and the joint's time, e.g. for the exam's joint 2 towards ``q_B'``:
        ``'joint 2: Δ2 = 90° = V2²/A2 = 120²/160 = 90°, case b: bang-bang, ...; T2 = 1.5 s'``."""
        p, i = self.profile, self.joint
        _, time = self.rule.for_joint(i)
        if self.case == "d":
            return f"joint {i}: {self.comparison}, case d: {self.rule.profile}; {time} s"
        return (f"joint {i}: {self.comparison}, case {self.case}: {self.rule.profile}; "
                f"{time} = {formats.time(p.T)}")


def joint_case(joint: int, profile: JointProfile) -> JointCase:
    """The explained case of ``profile``, the fastest profile of joint ``joint`` (1-3).

    >>> from planar3r.core.trajectory import min_time_profile
    >>> import textwrap
    >>> print(textwrap.fill(joint_case(2, min_time_profile(math.pi / 2, math.radians(120),
    ...                                                    math.radians(160))).reason, 90))
    joint 2: Δ2 = 90° = V2²/A2 = 120²/160 = 90°, case b: bang-bang, V reached only at mid-time
    (no coast); T2 = 2 V2/A2 = 1.5 s
    """
    return JointCase(int(joint), profile)


@dataclass(frozen=True)
class MotionTimes:
    """A motion's time ``T = max(T_i)``: the joints that set it and those with slack."""

    motion: Motion
    joints: tuple[JointCase, JointCase, JointCase]

    @property
    def T(self) -> float:
        """The motion's time, s."""
        return self.motion.T

    @property
    def deciding(self) -> tuple[int, ...]:
        """The joints (1-based) whose own time is ``T``; none when nothing moves."""
        if self.T == 0:
            return ()
        return tuple(j.joint for j in self.joints if same_time(j.profile.T, self.T))

    @property
    def slack(self) -> tuple[int, ...]:
        """The joints (1-based) that could finish before ``T``."""
        return tuple(j.joint for j in self.joints if not same_time(j.profile.T, self.T))

    def formula(self, name: str = "T") -> str:
        """``T = max{T1, T2, T3}`` with the numbers, under the time's ``name`` (e.g. ``"T'"``)."""
        times = ", ".join(time(j.profile.T, unit=False) for j in self.joints)
        return f"{name} = max{{{times}}} = {time(self.T)}"

    def explain(self, name: str = "T") -> str:
        """:meth:`formula` and the joints that set the time (and those that finish early)."""
        if self.T == 0:
            return f"{self.formula(name)}: no joint moves"
        text = f"{self.formula(name)}, set by {joints_text(self.deciding)}"
        if self.slack:
            verb = "finishes" if len(self.slack) == 1 else "finish"
            text += f"; {joints_text(self.slack)} {verb} early"
        return text

    @property
    def reason(self) -> str:
        """:meth:`explain` under the name ``T``."""
        return self.explain()


def motion_times(motion: Motion) -> MotionTimes:
    """The explained time of an uncoordinated minimum-time motion (each joint as fast as it can).

    >>> import numpy as np
    >>> from planar3r import min_time_motion
    >>> m = min_time_motion([0, 0, 0], np.radians([0, 90, -90]), np.radians([90, 120, 60]),
    ...                     np.radians([150, 160, 240]))
    >>> print(motion_times(m).reason)
    T = max{0, 1.5, 1.75} = 1.75 s, set by joint 3; joints 1 and 2 finish early
    """
    joints = tuple(joint_case(i + 1, p) for i, p in enumerate(motion.profiles))
    return MotionTimes(motion, joints)  # type: ignore[arg-type]


@dataclass(frozen=True)
class Candidate:
    """One candidate motion of a Cartesian task: a start solution to a goal solution.

    Attributes
    ----------
    start_name, goal_name : str
        ``'A'``, ``"A'"``, ... and ``'B'``, ``"B'"``, ``"B''"``: primes number the solutions
        when a pose has two.
    start_index, goal_index : int
        Positions among the start's and the goal's inverse-kinematics solutions (0-based).
    times : MotionTimes
        The motion, its joints' cases and its time.
    time_name : str
        How the sheet names its time: ``"T'"``, ``"T''"`` (one start solution) or
        ``"T(A' -> B'')"``.
    free_q1 : str
        '' or the end(s) whose ``q1`` is free and was chosen to make the motion fastest:
        'start', 'goal' or 'start and goal'.
    """

    start_name: str
    goal_name: str
    start_index: int
    goal_index: int
    times: MotionTimes
    time_name: str
    free_q1: str = ""

    @property
    def label(self) -> str:
        """E.g. ``"A -> B''"``."""
        return f"{self.start_name} -> {self.goal_name}"

    @property
    def motion(self) -> Motion:
        """The motion."""
        return self.times.motion

    @property
    def T(self) -> float:
        """Its time, s."""
        return self.times.T


@dataclass(frozen=True)
class Choice:
    """The candidates of a task and the fastest one.

    Attributes
    ----------
    candidates : tuple of Candidate
        Start-major, as :attr:`planar3r.RestToRestPlan.candidates`; empty when a pose is out of
        reach.
    best : int
        Index of the fastest (the first of equally fast ones); -1 without candidates.
    """

    candidates: tuple[Candidate, ...]
    best: int

    @property
    def fastest(self) -> Candidate | None:
        """The chosen candidate, or ``None``."""
        return self.candidates[self.best] if self.candidates else None

    @property
    def T(self) -> float:
        """The minimum time, s (``nan`` without candidates)."""
        return self.fastest.T if self.fastest is not None else math.nan

    @property
    def ties(self) -> tuple[int, ...]:
        """Indices of the other candidates that take the same time (:func:`same_time`)."""
        return tuple(k for k, c in enumerate(self.candidates)
                     if k != self.best and same_time(c.T, self.T))

    @property
    def formula(self) -> str:
        """``T = min{T', T''} = 1.5 s``-style, as the exam writes it."""
        names = ", ".join(c.time_name for c in self.candidates)
        return f"T = min{{{names}}} = {time(self.T)}"

    @property
    def tie_reason(self) -> str:
        """Why candidates tie (empty when none does), e.g. both set by joint 2 moving by 90°."""
        if not self.ties:
            return ""
        best = self.fastest
        others = [self.candidates[k] for k in self.ties]
        names = " and ".join([best.label] + [c.label for c in others])
        shared = [j for j in best.times.deciding
                  if all(j in c.times.deciding for c in others)]
        every = "both" if len(others) == 1 else "all"
        if shared:
            j = shared[0]
            deltas = {angle(abs(c.times.joints[j - 1].profile.delta)) for c in [best, *others]}
            why = (f"{every} are set by joint {j}, which turns by {deltas.pop()} in each"
                   if len(deltas) == 1 else
                   f"{every} are set by joint {j}, whose profiles take the same time")
        else:
            why = "their slowest joints take the same time"
        return (f"{names} take the same time T = {time(self.T)} (within "
                f"{formats.number(TIME_RTOL)} of it): {why}; either is a minimum-time solution")


def _primes(n: int) -> list[str]:
    return [""] if n == 1 else ["'" * (k + 1) for k in range(n)]


def choose(plan: RestToRestPlan) -> Choice:
    """The candidates of a plan, named as the exam names them, and the fastest.

    >>> import numpy as np
    >>> from planar3r import Planar3R, plan_rest_to_rest
    >>> plan = plan_rest_to_rest(Planar3R(1, 0.5, 0.25), [1.75, 0, 0], [1.25, 0.5, 0],
    ...                          np.radians([90, 120, 60]), np.radians([150, 160, 240]))
    >>> choice = choose(plan)
    >>> [c.label for c in choice.candidates], choice.formula
    (["A -> B'", "A -> B''"], "T = min{T', T''} = 1.5 s")
    """
    n_start, n_goal = len(plan.q_start_solutions), len(plan.q_goal_solutions)
    starts, goals = _primes(n_start), _primes(n_goal)
    free = " and ".join(end for end, is_free in (("start", plan.start_free_q1),
                                                 ("goal", plan.goal_free_q1)) if is_free)
    candidates = []
    for k, motion in enumerate(plan.candidates):
        i, j = divmod(k, n_goal)
        start, goal = f"A{starts[i]}", f"B{goals[j]}"
        name = f"T{starts[i]}{goals[j]}" if n_start == 1 else f"T({start} -> {goal})"
        candidates.append(Candidate(start, goal, i, j, motion_times(motion), name, free))
    best = min(range(len(candidates)), key=lambda k: candidates[k].T) if candidates else -1
    return Choice(tuple(candidates), best)


@dataclass(frozen=True)
class Uniqueness:
    """Whether the minimum-time trajectory is unique, and why.

    Attributes
    ----------
    unique : bool
    reason : str
        One or two sentences.
    """

    unique: bool
    reason: str


def uniqueness(choice: Choice) -> Uniqueness:
    """Whether the fastest candidate's trajectory is the only minimum-time one.

    It is not when another candidate ties, when a joint has slack (it may move more slowly or
    with extra motion and still stop by ``T``), when a joint turns by half a turn (either way
    round takes the same time), or when a free ``q1`` leaves a whole family of fastest starts.

    >>> import numpy as np
    >>> from planar3r import Planar3R, plan_rest_to_rest
    >>> plan = plan_rest_to_rest(Planar3R(1, 0.5, 0.25), [1.75, 0, 0], [1.25, 0.5, 0],
    ...                          np.radians([90, 120, 60]), np.radians([150, 160, 240]))
    >>> uniqueness(choose(plan)).unique
    False
    """
    best = choice.fastest
    if best is None:
        return Uniqueness(True, "No trajectory: a pose is out of reach.")
    if best.T == 0:
        return Uniqueness(True, "Unique: the goal configuration is the start one, no motion is "
                                "needed.")
    reasons = []
    if choice.ties:
        others = " and ".join(choice.candidates[k].label for k in choice.ties)
        reasons.append(f"the motion {others} reaches another goal configuration in the same "
                       f"time T")
    slack = best.times.slack
    if slack:
        one = len(slack) == 1
        reasons.append(
            f"{joints_text(slack)} of {best.label} finish{'es' if one else ''} before T, so "
            f"{'it' if one else 'they'} can move more slowly or with some extra motion and still "
            f"stop at {'its' if one else 'their'} goal by T: infinitely many trajectories take "
            f"the minimum time (for instance all joints coordinated to end together at T)")
    half = [j.joint for j in best.times.joints
            if abs(abs(j.profile.delta) - math.pi) <= HALF_TURN_RTOL * math.pi]
    if half:
        one = len(half) == 1
        reasons.append(f"{joints_text(half)} turn{'s' if one else ''} by 180°, which takes the "
                       f"same time either way round")
    if best.free_q1 and {1, 3} & set(slack):
        them = "them" if " and " in best.free_q1 else "it"
        reasons.append(f"{free_q1(best.free_q1)}, and other values of {them} keep every joint "
                       f"within T")
    if reasons:
        return Uniqueness(False, "Not unique: " + "; ".join(reasons) + ".")
    return Uniqueness(True, "Unique: every joint needs exactly T, and each joint's "
                            "bang-coast-bang (or bang-bang) profile is its only fastest "
                            "rest-to-rest motion.")
