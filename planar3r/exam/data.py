"""The data of an exam: the type of a variant's numbers (:class:`ExamData`), and the numbers of
the Robotics I exam of January 11, 2012 itself.

The exam's numbers are given once in the statement's units (m, deg, deg/s, deg/s^2), as a person
reads them, and once in the package's SI units (radians), which the rest of the package works in;
:data:`EXAM` holds them as an :class:`ExamData`, the input of a solution sheet or a variant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core import formats, manipulability
from ..core.angles import radians_of_degrees
from ..core.arm import Planar3R
from ..core.planning import RestToRestPlan, plan_rest_to_rest

#: Link lengths (m).
LENGTHS = (1.0, 0.5, 0.25)

#: The exam's arm.
ARM = Planar3R(*LENGTHS)

#: Start and goal poses of Exercise 2 as stated: ``(x, y, phi)`` in m, m, deg.
START = (1.75, 0.0, 0.0)
GOAL = (1.25, 0.5, 0.0)

#: Joint velocity bounds as stated, deg/s.
V_DEG_S = (90.0, 120.0, 60.0)

#: Joint acceleration bounds as stated, deg/s^2.
A_DEG_S2 = (150.0, 160.0, 240.0)

#: Start task vector ``(x, y, phi)`` in m, m, rad.
R_A = np.array([START[0], START[1], np.radians(START[2])])

#: Goal task vector ``(x, y, phi)`` in m, m, rad.
R_B = np.array([GOAL[0], GOAL[1], np.radians(GOAL[2])])

#: Joint velocity bounds in rad/s.
V = np.radians(V_DEG_S)

#: Joint acceleration bounds in rad/s^2.
A = np.radians(A_DEG_S2)

#: Step of the exam's grid for the bonus exercise, in rad (0.02, stated once in
#: :mod:`planar3r.core.manipulability`).
GRID_STEP = manipulability.GRID_STEP


class DataError(ValueError):
    """Data that do not make an exam: names the offending option and says what is allowed.

    Attributes
    ----------
    option : str
        The field (and command-line option) at fault: ``'lengths'``, ``'start'``, ``'goal'``,
        ``'vmax'`` or ``'amax'``.
    detail : str
        What is wrong with it and what is allowed.
    """

    def __init__(self, option: str, detail: str) -> None:
        super().__init__(f"{option}: {detail}")
        self.option = option
        self.detail = detail


#: The range of a length (m) or a bound (deg/s, deg/s^2) in an exam's data: wide enough for any
#: arm and motor, narrow enough that every answer (``V^2/A``, a time) is a printable number.
DATA_RANGE = (1e-6, 1e6)


def _number(option: str, what: str, value: Any, positive: bool) -> float:
    """``value`` as a float if it is a finite number (and, when ``positive``, in
    :data:`DATA_RANGE`)."""
    try:
        x = float(value)
        shown = value if isinstance(value, str) else repr(value)  # a number, as typed
    except (TypeError, ValueError):
        x = math.nan
        shown = repr(value)  # not a number: quoted
    low, high = DATA_RANGE
    if not math.isfinite(x) or (positive and not low <= x <= high):
        where = f" from {formats.number(low)} to {formats.number(high)}" if positive else ""
        raise DataError(option, f"{what}{where}, got {shown}")
    return x


def _triple(option: str, names: tuple[str, str, str], what: tuple[str, str, str], values,
            positive: bool) -> tuple[float, float, float]:
    try:
        values = list(values)
    except TypeError:
        values = [values]
    if len(values) != 3:
        raise DataError(option, f"expected 3 values {' '.join(names)}, got {len(values)}")
    a, b, c = (_number(option, f"{n} must be {w}", v, positive)
               for n, w, v in zip(names, what, values, strict=True))
    return (a, b, c)


@dataclass(frozen=True)
class ExamData:
    """The numbers of one variant, in the units of the exam's statement.

    Parameters
    ----------
    lengths_m : sequence of 3 floats
        ``l1, l2, l3`` in m, positive, within :data:`DATA_RANGE` (1e-6 to 1e6).
    start, goal : sequence of 3 floats
        Task vectors ``(x, y, phi)`` in m, m, deg, finite (a pose out of reach is a valid
        datum; :func:`planar3r.exam.solution.build_solution` refuses it).
    vmax_deg_s : sequence of 3 floats
        Joint velocity bounds ``V1, V2, V3`` in deg/s, within :data:`DATA_RANGE`.
    amax_deg_s2 : sequence of 3 floats
        Joint acceleration bounds ``A1, A2, A3`` in deg/s^2, within :data:`DATA_RANGE`.

    Values may be given as numbers or as strings of numbers (as typed on a command line); they
    are stored as floats, exactly as given, so that :meth:`as_dict` returns them unchanged.

    Raises
    ------
    DataError
        If a value is not a number, or not finite, or (lengths, bounds) out of
        :data:`DATA_RANGE`.

    Examples
    --------
    >>> data = ExamData((1, 0.5, 0.25), (1.75, 0, 0), (1.25, 0.5, 0), (90, 120, 60),
    ...                 (150, 160, 240))
    >>> data.arm, data.V.round(4).tolist()
    (Planar3R(l1=1.0, l2=0.5, l3=0.25), [1.5708, 2.0944, 1.0472])
    >>> try:
    ...     ExamData((1, -1, 0.25), (1.75, 0, 0), (1.25, 0.5, 0), (90, 120, 60), (150, 160, 240))
    ... except DataError as error:
    ...     print(f"{type(error).__name__}: {error}")
    DataError: lengths: L2 must be a positive length in m from 1e-06 to 1e+06, got -1
    """

    lengths_m: tuple[float, float, float]
    start: tuple[float, float, float]
    goal: tuple[float, float, float]
    vmax_deg_s: tuple[float, float, float]
    amax_deg_s2: tuple[float, float, float]

    def __post_init__(self) -> None:
        length = "a positive length in m"
        pose = ("a finite coordinate in m", "a finite coordinate in m", "a finite angle in deg")
        fields = {
            "lengths_m": ("lengths", ("L1", "L2", "L3"), (length,) * 3, True),
            "start": ("start", ("X", "Y", "PHI"), pose, False),
            "goal": ("goal", ("X", "Y", "PHI"), pose, False),
            "vmax_deg_s": ("vmax", ("V1", "V2", "V3"),
                           ("a positive velocity bound in deg/s",) * 3, True),
            "amax_deg_s2": ("amax", ("A1", "A2", "A3"),
                            ("a positive acceleration bound in deg/s^2",) * 3, True),
        }
        for field, (option, names, what, positive) in fields.items():
            value = _triple(option, names, what, getattr(self, field), positive)
            object.__setattr__(self, field, value)

    @classmethod
    def from_dict(cls, data: dict) -> ExamData:
        """The inverse of :meth:`as_dict` (the ``data`` of ``planar3r variant --json``); the
        poses from ``start`` / ``goal`` or from their unit-named keys."""
        start, goal = (tuple(data[end]) if end in data
                       else (*data[f"{end}_xy_m"], data[f"{end}_phi_deg"])
                       for end in ("start", "goal"))
        return cls(data["lengths_m"], start, goal, data["vmax_deg_s"], data["amax_deg_s2"])

    def as_dict(self) -> dict[str, Any]:
        """The data as JSON-ready lists, keyed with their units: ``lengths_m``, the poses as
        ``start_xy_m`` / ``start_phi_deg`` and ``goal_xy_m`` / ``goal_phi_deg``, ``vmax_deg_s``,
        ``amax_deg_s2``; and, for scripts written before those keys, ``start`` and ``goal``
        (``[x_m, y_m, phi_deg]``).

        >>> ExamData((1, 0.5, 0.25), (1.75, 0, 0), (1.25, 0.5, 0), (90,) * 3,
        ...          (150,) * 3).as_dict()["goal_phi_deg"]
        0.0
        """
        return {"lengths_m": list(self.lengths_m),
                "start_xy_m": list(self.start[:2]), "start_phi_deg": self.start[2],
                "goal_xy_m": list(self.goal[:2]), "goal_phi_deg": self.goal[2],
                "vmax_deg_s": list(self.vmax_deg_s), "amax_deg_s2": list(self.amax_deg_s2),
                "start": list(self.start), "goal": list(self.goal)}

    @property
    def arm(self) -> Planar3R:
        """The arm with these link lengths."""
        return Planar3R(*self.lengths_m)

    @property
    def r_start(self) -> np.ndarray:
        """Start task vector ``(x, y, phi)`` in m, m, rad."""
        return np.array([self.start[0], self.start[1], radians_of_degrees(self.start[2])])

    @property
    def r_goal(self) -> np.ndarray:
        """Goal task vector ``(x, y, phi)`` in m, m, rad."""
        return np.array([self.goal[0], self.goal[1], radians_of_degrees(self.goal[2])])

    @property
    def V(self) -> np.ndarray:
        """Joint velocity bounds in rad/s, shape (3,)."""
        return np.radians(self.vmax_deg_s)

    @property
    def A(self) -> np.ndarray:
        """Joint acceleration bounds in rad/s^2, shape (3,)."""
        return np.radians(self.amax_deg_s2)

    def plan(self) -> RestToRestPlan:
        """All candidate minimum-time motions of the task (see :func:`plan_rest_to_rest`)."""
        return plan_rest_to_rest(self.arm, self.r_start, self.r_goal, self.V, self.A)


#: The exam's own data, as an :class:`ExamData`.
EXAM = ExamData(LENGTHS, START, GOAL, V_DEG_S, A_DEG_S2)
