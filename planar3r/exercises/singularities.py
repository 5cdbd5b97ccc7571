"""Exercises of notebook 02: the Jacobian, ``det(J J^T)`` and the singular pairs, written by the
student and checked against :mod:`planar3r.core.kinematics` and
:mod:`planar3r.core.manipulability`.

- ``jacobian(l1, l2, l3, q) -> J``: the 2 x 3 position Jacobian (rows ``vx``, ``vy``) at the
  configuration ``q = (q1, q2, q3)`` in rad, in m/rad;
- ``det_JJT(l1, l2, l3, q2, q3) -> float``: ``det(J J^T)`` in m^4, from ``q2`` and ``q3`` alone;
- ``singular_pairs(l1, l2, l3) -> [(q2, q3), ...]``: every pair where ``J`` loses rank, in rad,
  each once modulo a full turn.

>>> import numpy as np
>>> def jacobian(l1, l2, l3, q):
...     a = np.cumsum(q)
...     l = np.array([l1, l2, l3])
...     x, y = l * np.cos(a), l * np.sin(a)
...     return np.array([-np.cumsum(y[::-1])[::-1], np.cumsum(x[::-1])[::-1]])
>>> check_jacobian(jacobian)
✓ jacobian agrees with the package on all 318 arms and configurations (stretched and folded \
arms, equal links and angles beyond a full turn among them).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ..core import formats
from ..core.angles import wrap
from ..core.kinematics import jacobian as package_jacobian
from ..core.manipulability import manipulability, manipulability_squared, singular_configurations
from ..core.tolerances import RADIANS_SLACK_RAD
from .cases import (
    ANGLE,
    EDGE_ARMS,
    EDGE_CONFIGURATIONS,
    LENGTH,
    arms,
    generator,
    random_arms,
    random_configurations,
)
from .checking import RTOL, Exercise, compare_numbers
from .phrasing import DIAGNOSIS_RTOL, describe, diagnosis, differing
from .shrinking import Case


def _arm_text(lengths) -> str:
    return f"ℓ = {formats.vector(lengths, formats.length)}"


def _h2_scale(l1: float, l2: float, l3: float) -> float:
    """The size of ``det(J J^T)``, m^4: ``(l1 l2 + l1 l3 + l2 l3)^2``."""
    return (l1 * l2 + l1 * l3 + l2 * l3) ** 2


# -- the Jacobian ------------------------------------------------------------------------------
def _jacobian_cases() -> list[tuple[float, ...]]:
    rng = generator(3)
    edges = [arm + q for arm in EDGE_ARMS[:6] for q in EDGE_CONFIGURATIONS]
    drawn = zip(random_arms(rng, 240), random_configurations(rng, 240), strict=True)
    return edges + [arm + q for arm, q in drawn]


def _compare_jacobian(case, got: Any, expected: np.ndarray) -> str:
    scale = sum(case[:3])
    if compare_numbers(got, expected, scale):
        return ""
    try:
        J = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        J = None
    if J is None or J.shape != (2, 3):
        transposed = " (the transpose: J has one row per velocity component, one column " \
            "per joint)" if J is not None and J.shape == (3, 2) else ""
        return f"it returned {describe(got)}, expected a 2 × 3 matrix{transposed}"
    rows = [k for k in range(2) if not compare_numbers(J[k], expected[k], scale)]
    k = rows[0]
    mine, theirs = differing(J[k], expected[k])
    also = " (row 2 differs too)" if len(rows) == 2 else ""
    return (f"row {k + 1} is {mine} m/rad, expected {theirs} m/rad"
            f"{diagnosis(J[k], expected[k])}{also}")


def _package_jacobian(case: Case) -> np.ndarray:
    """The package's Jacobian at the case ``(l1, l2, l3, q1, q2, q3)``, m/rad."""
    l1, l2, l3, *q = case
    return package_jacobian(l1, l2, l3, np.array(q))


#: ``jacobian(l1, l2, l3, q)`` against :func:`planar3r.core.kinematics.jacobian`.
JACOBIAN = Exercise(
    name="jacobian", what="arms and configurations", kinds=(LENGTH,) * 3 + (ANGLE,) * 3,
    draw=_jacobian_cases, arguments=lambda case: (*case[:3], list(case[3:])),
    expected=_package_jacobian,
    compare=_compare_jacobian,
    where=lambda case: f"at {_arm_text(case[:3])}, q = {formats.vector(case[3:])}",
    edges="stretched and folded arms, equal links and angles beyond a full turn among them",
    angles=(False, False, False, True))


# -- det(J J^T) --------------------------------------------------------------------------------
def _det_cases() -> list[tuple[float, ...]]:
    return [case[:3] + case[4:] for case in _jacobian_cases()]


def _compare_det(case, got: Any, expected: float) -> str:
    scale = _h2_scale(*case[:3])
    if compare_numbers(got, expected, scale):
        return ""
    try:
        value = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        value = None
    if value is None or value.shape != ():
        return f"it returned {describe(got)}, expected one number in m⁴"
    mine, theirs = differing(value, expected)
    hint = diagnosis(value, expected)
    if not hint and value > 0 and abs(value**2 - expected) <= DIAGNOSIS_RTOL * scale:
        hint = " (it is the square root of the expected value: det(J Jᵀ) is H², not H)"
    return f"it returned {mine} m⁴, expected {theirs} m⁴{hint}"


#: ``det_JJT(l1, l2, l3, q2, q3)`` against
#: :func:`planar3r.core.manipulability.manipulability_squared`.
DET_JJT = Exercise(
    name="det_JJT", what="arms and configurations", kinds=(LENGTH,) * 3 + (ANGLE,) * 2,
    draw=_det_cases, arguments=lambda case: case,
    expected=lambda case: float(manipulability_squared(*case)),
    compare=_compare_det,
    where=lambda case: f"at {_arm_text(case[:3])}, (q2, q3) = {formats.vector(case[3:])}",
    edges="the singular pairs, equal links and angles beyond a full turn among them",
    angles=(False, False, False, True, True))


# -- the singular pairs ------------------------------------------------------------------------
def _pair_text(pair) -> str:
    return formats.vector(pair)


def _compare_singular(case, got: Any, expected: np.ndarray) -> str:
    try:
        pairs = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        pairs = None
    if pairs is None or pairs.ndim != 2 or pairs.shape[1] != 2:
        if pairs is not None and pairs.size == 0:
            return "it returned no pair at all"
        return f"it returned {describe(got)}, expected a list of (q2, q3) pairs in rad"
    tol = RTOL * np.pi
    l1, l2, l3 = case
    H_scale = np.sqrt(_h2_scale(l1, l2, l3))
    if np.any(np.abs(pairs) > 2 * np.pi + RADIANS_SLACK_RAD) and np.all(
            manipulability(l1, l2, l3, *np.radians(pairs).T) <= RTOL * H_scale):
        return "its pairs are singular pairs in degrees: angles are in radians here"
    wrapped = wrap(pairs)
    for i in range(len(pairs)):
        for j in range(i):
            if np.all(np.abs(wrap(wrapped[i] - wrapped[j])) <= tol):
                return (f"it lists {_pair_text(pairs[j])} and {_pair_text(pairs[i])}, the same "
                        f"pair modulo a full turn: list each pair once")
    H = manipulability(l1, l2, l3, pairs[:, 0], pairs[:, 1])
    for pair, h in zip(pairs, np.atleast_1d(H), strict=True):
        if h > RTOL * H_scale:
            return (f"{_pair_text(pair)} is not singular: H = {formats.manipulability(h)} "
                    f"there")
    for pair in expected:
        if not np.any(np.all(np.abs(wrap(wrapped - pair)) <= tol, axis=1)):
            return f"a singular pair is missing: {_pair_text(pair)}, where H = 0"
    return ""


#: ``singular_pairs(l1, l2, l3)`` against
#: :func:`planar3r.core.manipulability.singular_configurations`.
SINGULAR = Exercise(
    name="singular_pairs", what="arms", kinds=(LENGTH,) * 3,
    draw=lambda: arms(generator(4), 100), arguments=lambda case: case,
    expected=lambda case: singular_configurations(), compare=_compare_singular,
    where=lambda case: f"at {_arm_text(case)}",
    edges="equal links and every link the longest in turn among them")


def check_jacobian(jacobian: Callable) -> None:
    """Print whether ``jacobian(l1, l2, l3, q)`` agrees with the package on every case of
    :data:`JACOBIAN`, or its smallest counterexample.

    >>> def jacobian(l1, l2, l3, q):       # the first row's sign forgotten
    ...     J = package_jacobian(l1, l2, l3, q)
    ...     return np.array([-J[0], J[1]])
    >>> check_jacobian(jacobian)
    ✗ jacobian is not right on 288 of 318 arms and configurations. The smallest: at ℓ = \
(1, 1, 1) m, q = (90°, 0°, 0°), row 1 is (3, 2, 1) m/rad, expected (-3, -2, -1) m/rad (they \
are the expected values with the opposite sign).
      Try it: jacobian(1.0, 1.0, 1.0, np.radians([90, 0, 0]))
    """
    JACOBIAN.check(jacobian)


def check_det_JJT(det_JJT: Callable) -> None:
    """Print whether ``det_JJT(l1, l2, l3, q2, q3)`` agrees with the package on every case of
    :data:`DET_JJT`, or its smallest counterexample."""
    DET_JJT.check(det_JJT)


def check_singular_pairs(singular_pairs: Callable) -> None:
    """Print whether ``singular_pairs(l1, l2, l3)`` lists exactly the singular pairs, each
    once, for every arm of :data:`SINGULAR`, or its smallest counterexample.

    >>> check_singular_pairs(lambda l1, l2, l3: [(0, 0), (np.pi, 0), (-np.pi, 0)])
    ✗ singular_pairs is not right on 120 of 120 arms. The smallest: at ℓ = (1, 1, 1) m, it \
lists (180°, 0°) and (-180°, 0°), the same pair modulo a full turn: list each pair once.
      Try it: singular_pairs(1.0, 1.0, 1.0)
    """
    SINGULAR.check(singular_pairs)


__all__ = ["DET_JJT", "JACOBIAN", "SINGULAR", "check_det_JJT", "check_jacobian",
           "check_singular_pairs"]
