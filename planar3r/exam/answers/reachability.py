"""Exercise 2: whether a pose is reached, and where its wrist point lies against the sub-arm's
annulus (outside, in the hole, on a rim, on the base: any ``q1``)."""

from __future__ import annotations

import decimal
import math
from dataclasses import dataclass

import numpy as np

from ...core import formats, kinematics
from ...core.formats import interval, length
from ...core.validation import finite_scalar, link_lengths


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
    _, _, r, _ = kinematics.wrist_point(l1, l2, l3, x, y, phi)
    free = kinematics.wrist_on_base(l1, l2, l3, x, y, phi)
    return Reachability((x, y, phi), (l1, l2, l3), r, abs(l1 - l2), l1 + l2, solutions, free)
