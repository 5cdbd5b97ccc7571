"""Exercises of notebook 03: the exam's grid search for the largest ``H``, and one refinement
step, written by the student and checked against :mod:`planar3r.core.manipulability`.

- ``grid_search(l1, l2, l3, step) -> (H, q2, q3)``: the largest ``H`` (m^2) on the grid
  ``-pi, -pi + step, ...`` up to ``pi`` (rad) on both axes, and a grid point ``(q2, q3)`` (rad)
  where it is reached;
- ``refine(l1, l2, l3, q2, q3, step) -> (H, q2, q3)``: the same on the grid ten times finer
  centred on ``(q2, q3)``: ``q2 + k step / 10``, ``q3 + m step / 10`` for ``k, m = -10 ... 10``
  (21 x 21 points, from ``q - step`` to ``q + step`` on each axis).

Where several grid points share the largest ``H`` (the grid can hold both maximisers
``+-(q2*, q3*)``), any of them is right.

>>> import numpy as np
>>> from planar3r.core.manipulability import manipulability
>>> def grid_search(l1, l2, l3, step):
...     q = np.arange(-np.pi, np.pi + step / 2, step)
...     q = q[q <= np.pi + 1e-12]
...     H = manipulability(l1, l2, l3, q[:, None], q[None, :])
...     i, j = np.unravel_index(np.argmax(H), H.shape)
...     return H[i, j], q[i], q[j]
>>> check_grid_search(grid_search)
✓ grid_search agrees with the package on all 58 arms and grid steps (the exam's 0.02 rad, \
equal links, and steps that put pi on the grid among them).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, NamedTuple

import numpy as np

from ..core import formats
from ..core.manipulability import GRID_STEP, manipulability, manipulability_grid
from .cases import ANGLE, EDGE_ARMS, LENGTH, STEP, generator, random_arms
from .checking import RTOL, Exercise
from .phrasing import DIAGNOSIS_RTOL, describe, differing
from .shrinking import Case

#: How near a whole number of steps a point must be to be a point of the grid (in steps).
ON_GRID_STEPS = 1e-6


class Grid(NamedTuple):
    """A grid of ``H`` and its largest value: what a student's search is compared with."""

    q2: np.ndarray          # the axis of q2, rad
    q3: np.ndarray          # the axis of q3, rad
    H: np.ndarray           # H[i, j] at (q2[i], q3[j]), m^2
    best: float             # H.max(), m^2
    at: tuple[float, float]  # a point where it is reached, rad


def _grid(q2: np.ndarray, q3: np.ndarray, lengths: Sequence[float]) -> Grid:
    l1, l2, l3 = lengths
    H = manipulability(l1, l2, l3, q2[:, None], q3[None, :])
    i, j = np.unravel_index(np.argmax(H), H.shape)
    return Grid(q2, q3, H, float(H[i, j]), (float(q2[i]), float(q3[j])))


def _arm_text(lengths) -> str:
    return f"ℓ = {formats.vector(lengths, formats.length)}"


def _index(x: float, axis: np.ndarray) -> int | None:
    """The index of ``x`` on the evenly spaced ``axis``, if it is one of its points."""
    step = axis[1] - axis[0] if len(axis) > 1 else 1.0
    k = (x - axis[0]) / step
    n = round(k)
    if abs(k - n) <= ON_GRID_STEPS and 0 <= n < len(axis):
        return n
    return None


def _compare_search(lengths, got: Any, grid: Grid, which: str) -> str:
    """What is wrong with a student's ``(H, q2, q3)`` on ``grid`` ('' if nothing)."""
    try:
        value = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        value = None
    if value is None or value.shape != (3,):
        return f"it returned {describe(got)}, expected (H, q2, q3): H in m², q2 and q3 in rad"
    H, q2, q3 = (float(v) for v in value)
    scale = (lengths[0] * lengths[1] + lengths[0] * lengths[2] + lengths[1] * lengths[2])
    tol = RTOL * scale
    i, j = _index(q2, grid.q2), _index(q3, grid.q3)
    if i is None or j is None:
        if None not in (_index(np.radians(q2), grid.q2), _index(np.radians(q3), grid.q3)):
            return (f"its (q2, q3) are a point of {which} in degrees: angles are in radians "
                    f"here")
        return f"its (q2, q3) = {formats.vector((q2, q3))} is not a point of {which}"
    if not abs(H - grid.best) <= tol:
        mine, theirs = differing(H, grid.best)
        square = " (it is the square of the expected value: H is the root of det(J Jᵀ))" \
            if abs(H - grid.best**2) <= DIAGNOSIS_RTOL * scale**2 else ""
        return f"its H is {mine} m², expected {theirs} m², the largest on {which}{square}"
    if not abs(float(grid.H[i, j]) - grid.best) <= tol:
        there = formats.manipulability(float(grid.H[i, j]))
        swapped = " (are q2 and q3 swapped?)" if abs(float(grid.H[j, i]) - grid.best) <= tol \
            and grid.q2.shape == grid.q3.shape else ""
        return (f"its H is the largest, but at its (q2, q3) = {formats.vector((q2, q3))} H is "
                f"{there}{swapped}")
    return ""


# -- the grid search ---------------------------------------------------------------------------
def _search_grid(case: Case) -> Grid:
    l1, l2, l3, step = case
    q, _ = manipulability_grid(l1, l2, l3, step)
    return _grid(q, q, (l1, l2, l3))


def _search_cases() -> list[tuple[float, ...]]:
    """The exam's arm and grid, equal links, steps that divide a full turn (then pi is a point
    of the grid, and its last), then random arms and steps."""
    rng = generator(5)
    cases = [(1.0, 0.5, 0.25, GRID_STEP), (1.0, 1.0, 1.0, 0.1), (0.5, 0.5, 0.5, 0.25)]
    cases += [arm + (step,) for arm in EDGE_ARMS[:8] for step in (1.0, 0.5)]
    dividing = [2 * np.pi / n for n in (8, 25, 60)] * 2
    steps = dividing + rng.choice(STEP.ladder[1:-1], 16).tolist() + \
        rng.uniform(0.1, 1.0, 17).tolist()
    return cases + [arm + (float(s),) for arm, s in zip(random_arms(rng, len(steps)), steps,
                                                         strict=True)]


#: ``grid_search(l1, l2, l3, step)`` against :func:`planar3r.core.manipulability.manipulability`
#: on the exam's grid (:func:`planar3r.core.manipulability.manipulability_grid`).
GRID_SEARCH = Exercise(
    name="grid_search", what="arms and grid steps", kinds=(LENGTH,) * 3 + (STEP,),
    draw=_search_cases, arguments=lambda case: case, expected=_search_grid,
    compare=lambda case, got, grid: _compare_search(case[:3], got, grid,
                                                    "the grid -π, -π + step, ... up to π"),
    where=lambda case: f"at {_arm_text(case[:3])}, step = {formats.radians(case[3])}",
    edges="the exam's 0.02 rad, equal links, and steps that put pi on the grid among them")


# -- one refinement step -----------------------------------------------------------------------
def _fine_grid(case) -> Grid:
    q2, q3, step = case[3:]
    k = np.arange(-10, 11) * (step / 10)
    return _grid(q2 + k, q3 + k, case[:3])


def _refine_cases() -> list[tuple[float, ...]]:
    """From the best point of the exam's grid, from the grid points of other arms and steps,
    around a singular pair (where the fine grid holds two equal maxima), then anywhere."""
    rng = generator(6)
    cases = []
    for case in _search_cases()[:40]:
        grid = _search_grid(case)
        cases.append(case[:3] + grid.at + (case[3],))
    cases += [(1.0, 0.5, 0.25, 0.0, 0.0, 0.1), (1.0, 1.0, 1.0, 0.0, 0.0, 0.5),
              (1.0, 0.5, 0.25, np.pi, 0.0, 0.2)]
    q = rng.uniform(-np.pi, np.pi, size=(40, 2))
    steps = rng.uniform(0.01, 0.5, 40)
    return cases + [arm + (float(a), float(b), float(s))
                    for arm, (a, b), s in zip(random_arms(rng, 40), q, steps, strict=True)]


#: ``refine(l1, l2, l3, q2, q3, step)`` against :func:`planar3r.core.manipulability.manipulability`
#: on the finer grid around ``(q2, q3)``.
REFINE = Exercise(
    name="refine", what="arms, points and steps",
    kinds=(LENGTH,) * 3 + (ANGLE,) * 2 + (STEP,),
    draw=_refine_cases, arguments=lambda case: case, expected=_fine_grid,
    compare=lambda case, got, grid: _compare_search(
        case[:3], got, grid, "the finer grid q + k step/10, k = -10 ... 10, around (q2, q3)"),
    where=lambda case: (f"at {_arm_text(case[:3])}, (q2, q3) = {formats.vector(case[3:5])}, "
                        f"step = {formats.radians(case[5])}"),
    edges="the exam's grid point, a singular pair where two points tie, and the grids' best "
          "points of other arms among them",
    angles=(False, False, False, True, True, False))


def check_grid_search(grid_search: Callable) -> None:
    """Print whether ``grid_search(l1, l2, l3, step)`` finds the largest ``H`` of the grid and
    a point where it is reached, for every case of :data:`GRID_SEARCH`, or its smallest
    counterexample."""
    GRID_SEARCH.check(grid_search)


def check_refine(refine: Callable) -> None:
    """Print whether ``refine(l1, l2, l3, q2, q3, step)`` finds the largest ``H`` of the finer
    grid around ``(q2, q3)`` and a point where it is reached, for every case of
    :data:`REFINE`, or its smallest counterexample.

    >>> def refine(l1, l2, l3, q2, q3, step):       # 20 points per axis: not centred
    ...     k = np.linspace(-step, step, 20)
    ...     H = manipulability(l1, l2, l3, (q2 + k)[:, None], (q3 + k)[None, :])
    ...     i, j = np.unravel_index(np.argmax(H), H.shape)
    ...     return H[i, j], q2 + k[i], q3 + k[j]
    >>> check_refine(refine)
    ✗ refine is not right on 49 of 83 arms, points and steps. The smallest: at ℓ = (1, 1, 1) m, \
(q2, q3) = (0°, 0°), step = 1 rad, its (q2, q3) = (-51.26°, -57.3°) is not a point of the finer \
grid q + k step/10, k = -10 ... 10, around (q2, q3).
      Try it: refine(1.0, 1.0, 1.0, 0.0, 0.0, 1.0)
    """
    REFINE.check(refine)


__all__ = ["GRID_SEARCH", "ON_GRID_STEPS", "REFINE", "check_grid_search", "check_refine"]
