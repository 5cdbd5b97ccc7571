"""Exercise 1, questions 1 and 2: the primary and secondary workspaces, with what decides each
piece."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...core import formats, workspace
from ...core.formats import interval, length
from ...core.validation import link_lengths
from ...core.workspace import Region
from .common import WEAK_RELATION, compare_lengths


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
    def hole(self) -> str:
        """``'made by link 1'`` (the longest link, longer than the other two together) or
        ``'none'``."""
        return f"made by link {self.longest}" if self.has_hole else "none"

    @property
    def summary(self) -> str:
        """The workspace's shape and its bounds on ``ρ``, e.g. ``'primary workspace: annulus,
        0.25 ≤ ρ ≤ 1.75 m'``."""
        return f"primary workspace: {self.region.describe()}, {region_text(self.region)}"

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
    t1, t2, t3 = (workspace.snap(t, scale) for t in
                  (abs(l1 - l2) - l3, abs(l2 - l3) - l1, abs(l1 - l3) - l2))
    longest = int(np.argmax([l1, l2, l3])) + 1
    return PrimaryWorkspace((l1, l2, l3), workspace.primary_workspace(l1, l2, l3), (t1, t2, t3),
                            longest)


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

    @property
    def status(self) -> str:
        """The interval and whether it holds points, e.g. ``'[0.75, 1.25] m: holds points'``."""
        return f"{interval(self.lo, self.hi)}: " + ("empty" if self.empty else "holds points")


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
    def union(self) -> str:
        """The region as a union of intervals of ``ρ``, e.g. ``'[0, 0.5] ∪ [0.75, 1.25] m'``
        (``'none'`` when empty)."""
        return " ∪ ".join(interval(a, b) for a, b in self.region.annuli) or "none"

    @property
    def exam_radii(self) -> tuple[float, float]:
        """The exam's radii ``r2 = l1 - l2 + l3``, ``R2 = l1 + l2 - l3`` (m), its answer for its
        own arm."""
        l1, l2, l3 = self.lengths
        return (l1 - l2 + l3, l1 + l2 - l3)

    @property
    def exam_agrees(self) -> bool:
        """Whether the region is the one annulus of the exam's radii (to round-off of the
        arm's size, :data:`~planar3r.core.tolerances.RADIUS_RTOL`)."""
        annuli, scale = self.region.annuli, sum(self.lengths)
        return len(annuli) == 1 and all(compare_lengths(a, b, scale) == "="
                                        for a, b in zip(annuli[0], self.exam_radii, strict=True))

    @property
    def exam_formula(self) -> str:
        """The exam's formula for these lengths and whether it gives this workspace, e.g.
        ``"[l1 − l2 + l3, l1 + l2 − l3] = [0.75, 1.25] m: agrees"``."""
        return (f"[l1 − l2 + l3, l1 + l2 − l3] = {interval(*self.exam_radii)}: "
                + ("agrees" if self.exam_agrees else "does not agree"))

    @property
    def summary(self) -> str:
        """The workspace's shape, its bounds on ``ρ`` and why, e.g. ``'secondary workspace:
        annulus: 0.75 ≤ ρ ≤ 1.25 m (only the annulus piece holds points)'``."""
        return (f"secondary workspace: {self.shape}: {region_text(self.region)} "
                f"({self.reason})")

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
                   f"2 l3 = {length(2 * l3)} {WEAK_RELATION[ring]} 2 min(l1, l2) = {length(width)}"
                   + (" (exactly: the piece is a circle)." if ring == "=" else "."))
    head = f"Disk piece [0, min(l3 − |l1 − l2|, l1 + l2 − l3)] = {interval(d_lo, d_hi)}"
    if d_empty and l3 < ra:
        disk = (f"{head} is empty: the wrist circle is too small to go round the sub-arm's "
                f"hole, l3 = {length(l3)} < |l1 − l2| = {length(ra)}.")
    elif d_empty:
        disk = (f"{head} is empty: around the base the wrist circle leaves the sub-arm's "
                f"reach, l3 = {length(l3)} > l1 + l2 = {length(Ra)}.")
    else:
        low, high = compare_lengths(ra, l3, scale), compare_lengths(l3, Ra, scale)
        disk = (f"{head}: the wrist circle goes round the sub-arm's hole, since "
                f"|l1 − l2| = {length(ra)} {WEAK_RELATION[low]} l3 = {length(l3)} "
                f"{WEAK_RELATION[high]} "
                f"l1 + l2 = {length(Ra)}"
                + (" (exactly: the piece is the base point alone)." if d_hi == 0 else "."))
    pieces = (SecondaryPiece("annulus", a_lo, a_hi, a_empty, annulus),
              SecondaryPiece("disk", d_lo, d_hi, d_empty, disk))
    return SecondaryWorkspace((l1, l2, l3), ra, Ra, pieces,
                              workspace.secondary_workspace(l1, l2, l3))
