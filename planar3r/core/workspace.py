"""Workspaces of the planar 3R arm as unions of concentric annuli around the base.

Every workspace here is rotationally symmetric (``q1`` turns the whole arm), so it is described by
the distances ``rho = sqrt(x^2 + y^2)`` it contains: a union of closed intervals
``[inner, outer]``, each one an annulus in the plane (a disk when ``inner = 0``).

- Primary workspace (any orientation): ``[r1, R1]`` with ``R1 = l1 + l2 + l3`` and
  ``r1 = max(|l1 - l2| - l3, |l2 - l3| - l1, |l1 - l3| - l2, 0)``.
- Secondary workspace (every orientation ``phi``): the end-effector at distance ``rho`` can take
  every orientation iff the whole circle of radius ``l3`` around it -- the wrist positions --
  lies in the two-link sub-arm's annulus ``[ra, Ra] = [|l1 - l2|, l1 + l2]``. The distances of
  that circle from the base fill ``[|rho - l3|, rho + l3]``, so the condition is
  ``rho + l3 <= Ra`` and ``|rho - l3| >= ra``, that is

      rho in [l3 + ra, Ra - l3]            (an annulus: the exam's case)
      or rho in [0, min(l3 - ra, Ra - l3)]  (a disk, when l3 >= ra).

  Either piece may be empty; when they touch they merge. So the secondary workspace is empty, an
  annulus, a disk, or a disk plus an annulus, depending on the lengths.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from . import kinematics
from .angles import wrap
from .tolerances import CONTAINS_RTOL, FOLDED_TIP_RTOL, RADIUS_RTOL
from .validation import link_lengths


@dataclass(frozen=True)
class Region:
    """A rotationally symmetric region of the plane: a union of closed annuli around the base.

    Attributes
    ----------
    annuli : tuple of (float, float)
        Disjoint ``(inner, outer)`` radius pairs in m, sorted outwards; ``inner = 0`` is a disk,
        ``inner = outer`` a circle (or the single point at the base). Empty: no point at all.
    """

    annuli: tuple[tuple[float, float], ...]

    def __post_init__(self) -> None:
        try:
            annuli = tuple((float(inner), float(outer)) for inner, outer in self.annuli)
        except (TypeError, ValueError):
            raise ValueError(f"annuli must be (inner, outer) pairs of radii in m, got "
                             f"{self.annuli!r}") from None
        previous = -np.inf
        for inner, outer in annuli:
            if not (np.isfinite(inner) and np.isfinite(outer) and 0 <= inner <= outer):
                raise ValueError(f"annuli must have finite radii 0 <= inner <= outer in m, got "
                                 f"{(inner, outer)!r}")
            if inner <= previous:
                raise ValueError(f"annuli must be disjoint and sorted outwards, got "
                                 f"{self.annuli!r}")
            previous = outer
        object.__setattr__(self, "annuli", annuli)

    @property
    def is_empty(self) -> bool:
        """True when the region holds no point."""
        return not self.annuli

    @property
    def area(self) -> float:
        """Area in m^2: the sum of ``pi (outer^2 - inner^2)`` over the annuli, computed as
        ``pi (outer - inner) (outer + inner)``: infinite beyond the largest float (an annulus of
        1e155 m), never an OverflowError, and without the cancellation of two squares.

        >>> Region(((0.75, 1.25),)).area == np.pi * (1.25**2 - 0.75**2)
        True
        >>> Region(((0.0, 1e300),)).area
        inf
        """
        return float(sum(np.pi * (outer - inner) * (outer + inner)
                         for inner, outer in self.annuli))

    def contains(self, x, y) -> np.ndarray:
        """Whether the points ``(x, y)`` (m, broadcast together) lie in the region, boundaries
        included (to :data:`~planar3r.core.tolerances.CONTAINS_RTOL` of the outermost radius, at
        least 1 m).

        Examples
        --------
        >>> Region(((0.75, 1.25),)).contains([0.0, 0.75, 1.0, 1.3], 0.0).tolist()
        [False, True, True, False]
        """
        rho = np.hypot(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        inside = np.zeros(rho.shape, dtype=bool)
        if self.annuli:
            tol = CONTAINS_RTOL * max(1.0, self.annuli[-1][1])
            for inner, outer in self.annuli:  # at most two annuli: a loop over pieces, not points
                inside |= (rho >= inner - tol) & (rho <= outer + tol)
        return inside

    @property
    def shapes(self) -> tuple[str, ...]:
        """Each piece's shape, outwards: a 'disk' (inner radius 0), an 'annulus', or, for exactly
        balanced lengths only, a 'circle' (inner = outer > 0) or a 'point' (the base alone).

        Two radii are equal to :data:`~planar3r.core.tolerances.RADIUS_RTOL` of the outermost
        radius: the workspaces here have already snapped radii equal up to round-off of the arm's
        size (:func:`snap`), so a piece is a circle or a point exactly when its radii are equal, and
        every sentence that names a shape (:meth:`describe`,
        :func:`planar3r.exam.answers.region_text`) takes it from here.

        >>> Region(((0.0, 0.0), (1.0, 1.0))).shapes, Region(((1.0 - 1e-11, 1.0 + 1e-11),)).shapes
        (('point', 'circle'), ('annulus',))
        """
        thin = RADIUS_RTOL * (self.annuli[-1][1] if self.annuli else 0.0)
        return tuple("point" if outer <= thin else "circle" if outer - inner <= thin
                     else "disk" if inner <= thin else "annulus"
                     for inner, outer in self.annuli)

    def describe(self) -> str:
        """A short name of the region's shape, e.g. 'empty', 'disk', 'annulus' or 'disk + annulus':
        its :attr:`shapes` joined, e.g. ``secondary_workspace(1, 0.5, 0.5)`` is 'point + circle'.

        Examples
        --------
        >>> Region(((0.0, 0.3), (0.7, 1.3))).describe()
        'disk + annulus'
        """
        return " + ".join(self.shapes) if self.annuli else "empty"


def interval_is_empty(lo: float, hi: float, scale: float) -> bool:
    """Whether the radii ``[lo, hi]`` (m; ``lo`` clipped at 0) hold no point, for radii that are
    sums of lengths of size ``scale`` (m): an interval whose ends are equal up to round-off
    (``hi < lo`` by a few ulps, e.g. ``0.45 - 0.15 < 0.15 + 0.15``) is the circle it is meant to
    be, not empty.

    >>> interval_is_empty(0.75, 1.25, 1.75), interval_is_empty(0.5, -0.25, 1.75)
    (False, True)
    """
    return bool(hi < max(lo, 0.0) - RADIUS_RTOL * scale)


def snap(x: float, scale: float, to: float = 0.0) -> float:
    """``x`` (m), or ``to`` when within round-off of it (:data:`RADIUS_RTOL` times ``scale``):
    a radius such as ``0.35 - (1.35 - 1) = -1.1e-16`` m is the 0 it is meant to be, so that no
    sheet prints round-off.

    >>> snap(0.35 - (1.35 - 1), 2.7), snap(0.25, 1.75)
    (0.0, 0.25)
    """
    return float(to) if abs(float(x) - float(to)) <= RADIUS_RTOL * scale else float(x)


def merge_intervals(pieces, tol: float = 0.0) -> list[tuple[float, float]]:
    """The union of closed intervals: ``pieces`` ``(n, 2)`` of ``(low, high)`` with
    ``low <= high``, sorted and merged where they overlap or come within ``tol`` (vectorised:
    100 000 pieces take milliseconds). The one interval union of the package: a workspace's
    annuli and a practice answer's pieces are merged by it.

    >>> merge_intervals([(0.75, 1.25), (0.2, 0.5), (0.5, 0.6)])
    [(0.2, 0.6), (0.75, 1.25)]
    >>> merge_intervals([(0, 1), (1.001, 2)], tol=0.01), merge_intervals([])
    ([(0.0, 2.0)], [])
    """
    pieces = np.asarray(pieces, dtype=float).reshape(-1, 2)
    if len(pieces) == 0:
        return []
    order = np.argsort(pieces[:, 0], kind="stable")
    lo, hi = pieces[order, 0], pieces[order, 1]
    reach = np.maximum.accumulate(hi)
    starts = np.ones(len(lo), dtype=bool)
    starts[1:] = lo[1:] > reach[:-1] + tol
    first = np.flatnonzero(starts)
    last = np.r_[first[1:] - 1, len(lo) - 1]
    return [(float(lo[a]), float(reach[b])) for a, b in zip(first, last, strict=True)]


def _union(intervals, scale: float) -> Region:
    """The union of closed intervals ``(inner, outer)``, dropping empty ones (see
    :func:`interval_is_empty`); pieces that touch up to round-off merge."""
    kept = [(max(a, 0.0), max(a, b, 0.0)) for a, b in intervals
            if not interval_is_empty(a, b, scale)]
    return Region(tuple(merge_intervals(kept, RADIUS_RTOL * scale)))


def two_link_workspace(l1: float, l2: float) -> Region:
    """Workspace of a two-link arm: the annulus ``[|l1 - l2|, l1 + l2]`` (m).

    Examples
    --------
    >>> two_link_workspace(1, 0.5).annuli
    ((0.5, 1.5),)
    """
    l1, l2 = link_lengths(l1, l2, 1.0)[:2]
    return _union([(abs(l1 - l2), l1 + l2)], l1 + l2)


def primary_workspace(l1: float, l2: float, l3: float) -> Region:
    """Primary workspace: the points the end-effector reaches with at least one orientation.

    ``[r1, R1]`` with ``R1 = l1 + l2 + l3`` and
    ``r1 = max(|l1 - l2| - l3, |l2 - l3| - l1, |l1 - l3| - l2, 0)`` (the exam's formula; it equals
    ``max(0, 2 max(l_i) - (l1 + l2 + l3))``: only the longest link can leave a hole).

    Examples
    --------
    >>> primary_workspace(1, 0.5, 0.25).annuli
    ((0.25, 1.75),)
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    scale = l1 + l2 + l3
    r1 = snap(max(abs(l1 - l2) - l3, abs(l2 - l3) - l1, abs(l1 - l3) - l2, 0.0), scale)
    return _union([(r1, scale)], scale)


def secondary_workspace(l1: float, l2: float, l3: float) -> Region:
    """Secondary (dexterous) workspace: the points reached with every orientation ``phi``.

    Exact for any positive lengths (see the module's docstring for the derivation): the union of
    ``[l3 + ra, Ra - l3]`` and ``[0, min(l3 - ra, Ra - l3)]``, with ``ra = |l1 - l2|`` and
    ``Ra = l1 + l2``. The exam's ``[l1 - l2 + l3, l1 + l2 - l3]`` is the first piece when
    ``l1 >= l2``.

    Examples
    --------
    >>> secondary_workspace(1, 0.5, 0.25).annuli        # the exam: an annulus
    ((0.75, 1.25),)
    >>> secondary_workspace(1, 1, 0.5).annuli           # equal l1, l2: a disk
    ((0.0, 1.5),)
    >>> secondary_workspace(1, 0.8, 0.5).describe()     # a disk and an annulus
    'disk + annulus'
    >>> secondary_workspace(0.5, 0.25, 1).is_empty      # the last link is too long
    True
    """
    return _union(secondary_pieces(l1, l2, l3), l1 + l2 + l3)


def secondary_pieces(l1: float, l2: float, l3: float) -> tuple[tuple[float, float],
                                                                 tuple[float, float]]:
    """The two candidate pieces of the secondary workspace, before emptiness is decided:
    ``(annulus, disk)`` as ``(lo, hi)`` radii in m, a piece with ``hi < lo`` being empty (see
    :func:`interval_is_empty`).

    - annulus: ``[l3 + ra, Ra - l3]``, the wrist circle between the sub-arm's rims; empty iff
      ``2 l3 > Ra - ra = 2 min(l1, l2)``;
    - disk: ``[0, min(l3 - ra, Ra - l3)]``, the wrist circle around the sub-arm's hole; empty
      iff ``l3 < ra`` or ``l3 > Ra``;

    with ``ra = |l1 - l2|``, ``Ra = l1 + l2`` (see the module's docstring).

    Examples
    --------
    >>> secondary_pieces(1, 0.5, 0.25)
    ((0.75, 1.25), (0.0, -0.25))
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    ra, Ra = abs(l1 - l2), l1 + l2
    scale = l1 + l2 + l3
    lo, hi = l3 + ra, Ra - l3
    disk = snap(min(l3 - ra, Ra - l3), scale)  # 0 up to round-off: the base point alone
    return ((lo, snap(hi, scale, lo)), (0.0, disk))


# -- configurations on the rims ----------------------------------------------------------------
def innermost_configuration(l1: float, l2: float, l3: float) -> np.ndarray:
    """A configuration (rad) that puts the tip on the inner rim of the primary workspace.

    With a hole (``r1 > 0``) the arm is folded onto the ray ``q1 = pi``; without one, the tip is
    on the base, the links closing a triangle (found by inverse kinematics).

    Returns
    -------
    ndarray, shape (3,)
        ``(q1, q2, q3)`` in rad.

    Examples
    --------
    >>> innermost_configuration(1, 0.5, 0.25).tolist()   # tip at (-0.25, 0)
    [3.141592653589793, 3.141592653589793, 0.0]
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    inner = primary_workspace(l1, l2, l3).annuli[0][0]
    for q in ([np.pi, 0.0, np.pi], [np.pi, np.pi, 0.0], [np.pi, np.pi, np.pi],
              [np.pi, 0.0, 0.0]):
        tip = np.hypot(*kinematics.fk(l1, l2, l3, q)[:2])
        if abs(tip - inner) < FOLDED_TIP_RTOL * (l1 + l2 + l3):
            return np.array(q)
    # The inner rim is the base itself: bend the last links so the tip lands on it.
    for phi in np.linspace(-np.pi, np.pi, 73):
        solutions = kinematics.ik(l1, l2, l3, 0.0, 0.0, phi)
        if len(solutions):
            return solutions[0]
    return np.array([np.pi, np.pi, 0.0])


class RimPose(NamedTuple):
    """The arm with its tip on one rim of the secondary workspace.

    Attributes
    ----------
    radius : float
        Distance of the tip from the base, m.
    angle : float
        Direction of the ray from the base through the tip, rad.
    q : ndarray, shape (3,)
        The configuration, rad.
    """

    radius: float
    angle: float
    q: np.ndarray


def secondary_rim_configurations(l1: float, l2: float, l3: float) -> list[RimPose]:
    """One configuration per rim of the secondary workspace, with the orientation that is only
    just reachable there: the last link lies along the ray through the tip and the wrist sits
    on a circle of the sub-arm's annulus ``[|l1 - l2|, l1 + l2]``.

    On a rim at distance ``rho`` the wrist is at ``rho + l3`` from the base (last link pointing
    back at the base, ``phi = angle + pi``) or at ``|rho - l3|`` (last link pointing outwards,
    ``phi = angle``); the one that lands on the sub-arm's boundary is chosen. Rims are placed,
    from the outermost in, on the rays at 0, 180, 90 and -90 deg, so their drawings don't overlap.
    The base itself (a rim of radius 0) is left out.

    Examples
    --------
    >>> [(p.radius, round(float(np.degrees(p.angle)))) for p in
    ...  secondary_rim_configurations(1, 0.5, 0.25)]
    [(1.25, 0), (0.75, 180)]
    >>> [float(np.hypot(*kinematics.joint_positions(1, 0.5, 0.25, p.q)[2]).round(12))
    ...  for p in secondary_rim_configurations(1, 0.5, 0.25)]   # the wrists: on ra, Ra
    [1.5, 0.5]
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    ra, Ra = abs(l1 - l2), l1 + l2
    rims = sorted({r for piece in secondary_workspace(l1, l2, l3).annuli for r in piece if r > 0},
                  reverse=True)
    poses = []
    for radius, angle in zip(rims, (0.0, np.pi, np.pi / 2, -np.pi / 2), strict=False):
        # (distance of the wrist from the base, orientation) for the two last-link directions
        options = [(radius + l3, angle + np.pi), (abs(radius - l3), angle)]
        _, phi = min(options, key=lambda o: min(abs(o[0] - ra), abs(o[0] - Ra)))
        solutions = kinematics.ik(l1, l2, l3, radius * np.cos(angle), radius * np.sin(angle),
                                  wrap(phi))
        if len(solutions):
            poses.append(RimPose(float(radius), float(angle), solutions[0]))
    return poses


def orientations_reached(l1: float, l2: float, l3: float, rho, phis) -> np.ndarray:
    """How many of the orientations ``phis`` the end-effector can take at distance ``rho`` from
    the base, by asking the inverse kinematics (:func:`planar3r.core.kinematics.ik`) for each pose
    ``(rho, 0, phi)``: a check of the secondary workspace that does not use its derivation.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    rho : array_like, shape (n,) or scalar
        Distances from the base in m (on the ``x0`` axis: by symmetry, any ray would do).
    phis : array_like, shape (m,)
        Orientations in rad.

    Returns
    -------
    ndarray of int, shape of ``rho``
        The number of orientations with at least one inverse-kinematics solution.

    Examples
    --------
    >>> phis = np.radians(np.arange(-180, 180, 5))          # 72 orientations
    >>> orientations_reached(1, 0.5, 0.25, [0.6, 1.0, 1.4], phis).tolist()
    [51, 72, 43]
    """
    rho = np.asarray(rho, dtype=float)
    phis = np.asarray(phis, dtype=float).ravel()
    # ik solves one pose at a time: a loop over poses, as a student would check them
    counts = [sum(len(kinematics.ik(l1, l2, l3, float(r), 0.0, float(phi))) > 0 for phi in phis)
              for r in rho.ravel()]
    return np.array(counts, dtype=int).reshape(rho.shape)
