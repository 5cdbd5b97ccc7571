"""Every critical point of ``H`` over the torus ``(q2, q3)`` -- maxima, saddles, minima -- and the
ridges of steepest ascent that join the saddles to the peaks."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from ..angles import wrap
from ..kinematics import arm_scale
from ..tolerances import (
    CRITICAL_MERGE_RAD,
    CRITICAL_RTOL,
    CRITICAL_ZERO_RAD,
)
from ..validation import link_lengths, positive_scalar
from .derivatives import derivatives_of_squared
from .singular import singular_configurations


@dataclass(frozen=True)
class CriticalPoint:
    """A point of the torus ``(q2, q3)`` where the gradient of ``H^2`` vanishes.

    Attributes
    ----------
    q : ndarray, shape (2,)
        ``(q2, q3)`` in rad, wrapped to (-pi, pi].
    value : float
        ``H`` there, m^2.
    kind : str
        ``'maximum'``, ``'saddle'`` or ``'minimum'`` by the signs of the Hessian's eigenvalues
        (``'degenerate'`` if one of them is zero to round-off). The minima with ``H = 0`` are
        the singular configurations.
    curvatures : ndarray, shape (2,)
        The eigenvalues of the Hessian of ``H^2`` there, ascending, in m^4/rad^2.
    """

    q: np.ndarray
    value: float
    kind: str
    curvatures: np.ndarray


@dataclass(frozen=True)
class CriticalPoints:
    """Every critical point of ``H(q2, q3)`` over the torus, for one set of link lengths.

    Attributes
    ----------
    lengths : tuple of float
        ``(l1, l2, l3)`` in m.
    points : tuple of CriticalPoint
        The maxima, then the saddles, then the minima (then any degenerate point), each group
        by ``H`` decreasing; the two members of a symmetric pair ``q``, ``-q`` are adjacent,
        the one with ``q2 > 0`` (or ``q2 = 0``, ``q3 > 0``) first.
    """

    lengths: tuple[float, float, float]
    points: tuple[CriticalPoint, ...]

    def of_kind(self, kind: str) -> tuple[CriticalPoint, ...]:
        """The points of one kind (``'maximum'``, ``'saddle'``, ``'minimum'``, ``'degenerate'``)."""
        return tuple(p for p in self.points if p.kind == kind)

    @property
    def maxima(self) -> tuple[CriticalPoint, ...]:
        """The local maxima (for the exam's arm: the two global ones, ``+-(q2*, q3*)``)."""
        return self.of_kind("maximum")

    @property
    def saddles(self) -> tuple[CriticalPoint, ...]:
        """The saddle points: the lowest points of the ridges between maxima."""
        return self.of_kind("saddle")

    @property
    def minima(self) -> tuple[CriticalPoint, ...]:
        """The local minima (among them the four singular configurations, ``H = 0``)."""
        return self.of_kind("minimum")

    @property
    def euler_characteristic(self) -> int:
        """``#maxima - #saddles + #minima``: 0 on the torus when no point is degenerate
        (the Morse relation), a check that none was missed."""
        return len(self.maxima) - len(self.saddles) + len(self.minima)

    def ridges(self, step: float = 0.01) -> tuple[Ridge, ...]:
        """The two steepest-ascent lines out of every saddle, in the order of :attr:`saddles`.
        See :func:`saddle_ridges`."""
        return _ridges(*self.lengths, self.saddles, self.maxima, step)


class Ridge(NamedTuple):
    """The ridge through a saddle of ``H``: the two lines of steepest ascent that leave it.

    Attributes
    ----------
    saddle : CriticalPoint
    paths : tuple of two ndarray, shape (n, 2)
        Each line from the saddle up to the maximum it reaches, ``(q2, q3)`` in rad, *not*
        wrapped (a line that crosses +-pi continues past it; wrap it to draw it).
    peaks : tuple of two int
        The index, in the maxima it was given, of the maximum at the end of each line (-1 if it
        reached none).
    """

    saddle: CriticalPoint
    paths: tuple[np.ndarray, np.ndarray]
    peaks: tuple[int, int]

    @property
    def is_pass(self) -> bool:
        """True when the two lines end on two different maxima: the saddle is a pass between
        them, the lowest point of the best way over the ridge from one to the other."""
        return min(self.peaks) >= 0 and self.peaks[0] != self.peaks[1]


def _torus_distance(a, b) -> np.ndarray:
    """Distance on the torus between ``(q2, q3)`` points ``a`` and ``b`` (rad, broadcast)."""
    d = np.abs(wrap(np.asarray(a, dtype=float) - np.asarray(b, dtype=float)))
    return np.hypot(d[..., 0], d[..., 1])


def _newton(l1: float, l2: float, l3: float, q: np.ndarray, iterations: int,
            max_step: float = 0.5) -> np.ndarray:
    """Newton's method on ``grad H^2 = 0`` from every row of ``q`` (shape (n, 2), rad) at once,
    each step shortened to at most ``max_step`` rad; singular Hessians take no step."""
    for _ in range(iterations):
        _, g, h = derivatives_of_squared(l1, l2, l3, q[:, 0], q[:, 1])
        det = h[:, 0, 0] * h[:, 1, 1] - h[:, 0, 1] * h[:, 1, 0]
        ok = np.abs(det) > np.finfo(float).tiny
        safe = np.where(ok, det, 1.0)
        step = np.stack([h[:, 1, 1] * g[:, 0] - h[:, 0, 1] * g[:, 1],
                         h[:, 0, 0] * g[:, 1] - h[:, 1, 0] * g[:, 0]], axis=-1) / safe[:, None]
        step[~ok] = 0.0
        norm = np.hypot(step[:, 0], step[:, 1])
        step *= np.minimum(1.0, max_step / np.maximum(norm, np.finfo(float).tiny))[:, None]
        q = q - step
    return q


def critical_points(l1: float, l2: float, l3: float, starts: int = 48) -> CriticalPoints:
    """All critical points of ``H(q2, q3)`` on the torus ``(q2, q3) in (-pi, pi]^2``.

    ``H`` is not differentiable where it vanishes, ``H^2 = det(J J^T)`` is: the critical points
    with ``H > 0`` are those of ``H^2``, and the zeros of ``H`` (the four singular
    configurations) are minima of both. Newton's method on ``grad H^2 = 0``, with the analytic
    Hessian, runs from a ``starts x starts`` grid of starting points; the points it converges
    to are merged modulo ``2 pi``, polished, and classified by the eigenvalues of the Hessian
    of ``H^2``: both negative, a maximum; opposite signs, a saddle; both positive, a minimum.
    On the torus, ``#maxima - #saddles + #minima = 0`` when none is degenerate.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    starts : int
        Starting points per axis (at least 8).

    Returns
    -------
    CriticalPoints

    Raises
    ------
    ValueError
        If a length is not positive and finite, or ``starts`` is below 8.

    Examples
    --------
    The exam's arm: two peaks, six saddles, four zeros.

    >>> points = critical_points(1, 0.5, 0.25)
    >>> [len(points.maxima), len(points.saddles), len(points.minima)]
    [2, 6, 4]
    >>> [(np.degrees(p.q).round(2).tolist(), round(p.value, 3)) for p in points.saddles[::2]]
    [([35.65, -110.19], 0.38), ([84.44, 156.39], 0.33), ([150.92, 123.27], 0.179)]
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    if int(starts) != starts or starts < 8:
        raise ValueError(f"starts must be an integer of at least 8, got {starts!r}")
    starts = int(starts)
    size = arm_scale(l1, l2, l3)
    if size != 1.0:  # the same points as at size 1 (exactly: a power of two); H as length^2
        unit = critical_points(l1 / size, l2 / size, l3 / size, starts)
        with np.errstate(over="ignore", under="ignore"):
            points = tuple(replace(p, value=p.value * size * size,
                                   curvatures=p.curvatures * size * size * size * size)
                           for p in unit.points)
        return CriticalPoints((l1, l2, l3), points)
    scale = (l1 * l2 + l1 * l3 + l2 * l3) ** 2   # size of H^2, m^4
    axis = np.linspace(-np.pi, np.pi, starts, endpoint=False) + np.pi / starts
    q = np.stack(np.meshgrid(axis, axis, indexing="ij"), axis=-1).reshape(-1, 2)
    q = _newton(l1, l2, l3, q, iterations=60)
    _, g, _ = derivatives_of_squared(l1, l2, l3, q[:, 0], q[:, 1])
    q = wrap(q[np.hypot(g[:, 0], g[:, 1]) < CRITICAL_RTOL * scale])
    # The zeros of H are known exactly (all three minors vanish): put them in as they are.
    q = np.concatenate([singular_configurations(), q])
    # Merge the copies of a point: round its position on the torus (cos, sin of both angles),
    # then join what lies within CRITICAL_MERGE_RAD (rounding may split a point across a boundary).
    keys = np.round(np.column_stack([np.cos(q), np.sin(q)]), 7)
    _, first = np.unique(keys, axis=0, return_index=True)
    q = q[np.sort(first)]
    near = _torus_distance(q[:, None], q[None, :]) < CRITICAL_MERGE_RAD
    q = q[~np.triu(near, 1).any(axis=0)]
    exact = np.arange(len(q)) < 4    # the singular configurations come first and stay exact
    q[~exact] = wrap(_newton(l1, l2, l3, q[~exact], iterations=3))
    f, _, h = derivatives_of_squared(l1, l2, l3, q[:, 0], q[:, 1])
    curvatures = np.linalg.eigvalsh(h)
    flat = np.abs(curvatures) <= CRITICAL_RTOL * scale
    kinds = np.where(flat.any(axis=1), "degenerate",
                     np.where(curvatures[:, 1] < 0, "maximum",
                              np.where(curvatures[:, 0] > 0, "minimum", "saddle")))
    order = {"maximum": 0, "saddle": 1, "minimum": 2, "degenerate": 3}
    # Symmetric pairs next to each other: sort by H (rounded to merge the pair), then q2 > 0.
    lead = np.where(np.abs(q[:, 0]) > CRITICAL_ZERO_RAD, q[:, 0] < 0, q[:, 1] < 0)
    value = np.sqrt(f)
    rank = sorted(range(len(q)), key=lambda k: (order[str(kinds[k])],
                                                -round(float(value[k]) / np.sqrt(scale), 9),
                                                bool(lead[k]), q[k, 0], q[k, 1]))
    points = tuple(CriticalPoint(q[k].copy(), float(value[k]), str(kinds[k]), curvatures[k])
                   for k in rank)
    return CriticalPoints((l1, l2, l3), points)


def saddle_ridges(l1: float, l2: float, l3: float, saddle: CriticalPoint,
                  maxima: tuple[CriticalPoint, ...], step: float = 0.01) -> Ridge:
    """The two lines of steepest ascent of ``H`` out of a saddle, followed up to the maxima.

    They leave the saddle along the eigenvector of the Hessian's positive curvature, one on
    each side, and climb along the gradient of ``H^2`` (which points where ``H`` rises) in
    steps of ``step`` rad (Heun's method on the normalised gradient) until they are within
    0.05 rad of one of ``maxima``. A saddle whose two lines end on different maxima is a *pass*
    between them: along the ridge ``H`` is lowest at the saddle.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    saddle : CriticalPoint
        A saddle of :func:`critical_points`.
    maxima : tuple of CriticalPoint
        The maxima the lines may end on.
    step : float
        Step length along the lines, rad.

    Returns
    -------
    Ridge

    Examples
    --------
    >>> points = critical_points(1, 0.5, 0.25)
    >>> [saddle_ridges(1, 0.5, 0.25, s, points.maxima).is_pass for s in points.saddles[::2]]
    [True, False, True]
    """
    return _ridges(l1, l2, l3, (saddle,), maxima, step)[0]


def _ridges(l1: float, l2: float, l3: float, saddles, maxima, step: float) -> tuple[Ridge, ...]:
    """:func:`saddle_ridges` for several saddles, all their lines climbing at once."""
    step = positive_scalar("step", step, "rad")
    if not saddles:
        return ()
    size = arm_scale(l1, l2, l3)  # the lines depend on the lengths' ratios only
    l1, l2, l3 = l1 / size, l2 / size, l3 / size
    peaks_q = np.array([p.q for p in maxima], dtype=float).reshape(-1, 2)
    centres = np.array([s.q for s in saddles], dtype=float)                    # (k, 2)
    w, v = np.linalg.eigh(derivatives_of_squared(l1, l2, l3, centres[:, 0], centres[:, 1])[2])
    up = np.take_along_axis(v, np.argmax(w, axis=-1)[:, None, None], axis=-1)[..., 0]
    q = np.concatenate([centres + 2 * step * up, centres - 2 * step * up])      # (2k, 2)
    limit = int(np.ceil(8 * np.pi / step))   # longer than any line on the torus
    trace = np.empty((limit + 1, len(q), 2))
    trace[0] = q
    ends = np.full(len(q), -1)
    length = np.full(len(q), limit + 1)

    def direction(points):
        _, g, _ = derivatives_of_squared(l1, l2, l3, points[:, 0], points[:, 1])
        return g / np.maximum(np.hypot(g[:, 0], g[:, 1]), np.finfo(float).tiny)[:, None]

    for n in range(1, limit + 1):
        active = ends < 0
        if not active.any() or not len(peaks_q):
            break
        k1 = direction(q[active])
        k2 = direction(q[active] + step * k1)
        q[active] += step * (k1 + k2) / 2
        trace[n] = q
        distance = _torus_distance(q[:, None], peaks_q[None, :])               # (2k, peaks)
        arrived = active & (distance.min(axis=1) < 0.05)
        ends[arrived] = np.argmin(distance[arrived], axis=1)
        length[arrived] = n + 1
    ridges = []
    for k, saddle in enumerate(saddles):   # a loop over saddles (at most a dozen), not points
        paths = []
        for line in (k, k + len(saddles)):
            path = trace[:length[line], line]
            if ends[line] >= 0:   # finish on the peak itself, continuous with the line
                path = np.concatenate([path, path[-1:] + wrap(peaks_q[ends[line]] - path[-1])])
            paths.append(np.concatenate([saddle.q[None, :], path]))
        peaks = (int(ends[k]), int(ends[k + len(saddles)]))
        ridges.append(Ridge(saddle, (paths[0], paths[1]), peaks))
    return tuple(ridges)
