"""Exercises of notebook 01: the radii of the primary workspace, and the secondary workspace for
any link lengths, written by the student and checked against
:mod:`planar3r.core.workspace`.

- ``primary_radii(l1, l2, l3) -> (r1, R1)``: the inner and outer radius of the primary
  workspace, in m;
- ``secondary_annuli(l1, l2, l3) -> [(inner, outer), ...]``: the secondary workspace as disjoint
  closed annuli sorted outwards, in m (``inner = 0``: a disk; ``inner = outer``: a circle, or
  the base point; pieces that touch are one; no piece at all: ``[]``).

>>> def primary_radii(l1, l2, l3):
...     return max(2 * max(l1, l2, l3) - (l1 + l2 + l3), 0.0), l1 + l2 + l3
>>> check_primary_radii(primary_radii)
✓ primary_radii agrees with the package on all 220 arms (equal links, each link the longest \
in turn, and a longest link as long as the two others together among them).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ..core import formats
from ..core.workspace import primary_workspace, secondary_workspace
from .cases import LENGTH, arms, generator
from .checking import RTOL, Exercise, compare_numbers
from .phrasing import describe, diagnosis, differing


def _where(case) -> str:
    return f"at ℓ = {formats.vector(case, formats.length)}"


def _primary(case) -> tuple[float, float]:
    return primary_workspace(*case).annuli[0]


def _compare_primary(case, got: Any, expected: tuple[float, float]) -> str:
    scale = sum(case)
    if compare_numbers(got, expected, scale):
        return ""
    try:
        values = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        values = None
    if values is None or values.shape != (2,):
        return f"it returned {describe(got)}, expected the two radii (r1, R1) in m"
    mine, theirs = differing(values, expected)
    return f"(r1, R1) is {mine} m, expected {theirs} m{diagnosis(values, expected)}"


#: ``primary_radii(l1, l2, l3) -> (r1, R1)`` against
#: :func:`~planar3r.core.workspace.primary_workspace`.
PRIMARY = Exercise(
    name="primary_radii", what="arms", kinds=(LENGTH,) * 3,
    draw=lambda: arms(generator(1), 200), arguments=lambda case: case,
    expected=_primary, compare=_compare_primary, where=_where,
    edges="equal links, each link the longest in turn, and a longest link as long as the two "
          "others together among them")


def _pieces(value: Any) -> np.ndarray | None:
    """A student's pieces as an ``(n, 2)`` array sorted by inner radius, or None if they are
    not pairs of numbers."""
    try:
        pieces = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return None
    if pieces.size == 0:
        return np.empty((0, 2))
    if pieces.ndim != 2 or pieces.shape[1] != 2:
        return None
    return pieces[np.argsort(pieces[:, 0], kind="stable")]


def _pieces_text(pieces: np.ndarray, decimals: int) -> str:
    if len(pieces) == 0:
        return "[] (empty)"
    inner = ", ".join("(" + ", ".join(formats.number(x, decimals) for x in p) + ")"
                      for p in pieces)
    return f"[{inner}] m"


def _compare_secondary(case, got: Any, expected: tuple[tuple[float, float], ...]) -> str:
    truth = np.asarray(expected, dtype=float).reshape(-1, 2)
    pieces = _pieces(got)
    if pieces is None:
        return (f"it returned {describe(got)}, expected a list of (inner, outer) pairs in m "
                f"([] when there is none)")
    if pieces.shape == truth.shape and compare_numbers(pieces, truth, sum(case)):
        return ""
    for decimals in range(formats.LENGTH_DECIMALS, 17):
        mine, theirs = _pieces_text(pieces, decimals), _pieces_text(truth, decimals)
        if mine != theirs:
            break
    count = ""
    if len(pieces) < len(truth):
        count = " (a piece is missing)" if len(truth) - len(pieces) == 1 else \
            " (pieces are missing)"
    elif len(pieces) > len(truth):
        count = " (a piece too many)" if len(pieces) - len(truth) == 1 else \
            " (pieces too many)"
    return f"it returned {mine}, expected {theirs}{count}"


#: ``secondary_annuli(l1, l2, l3) -> [(inner, outer), ...]`` against
#: :func:`~planar3r.core.workspace.secondary_workspace`.
SECONDARY = Exercise(
    name="secondary_annuli", what="arms", kinds=(LENGTH,) * 3,
    draw=lambda: arms(generator(2), 200), arguments=lambda case: case,
    expected=lambda case: secondary_workspace(*case).annuli,
    compare=_compare_secondary, where=_where,
    edges="l1 = l2, l3 = min(l1, l2), l3 = |l1 - l2|, l3 beyond l1 + l2 and equal links "
          "among them")


def check_primary_radii(primary_radii: Callable) -> None:
    """Print whether ``primary_radii(l1, l2, l3) -> (r1, R1)`` (m) agrees with the package on
    every arm of :data:`PRIMARY`, or its smallest counterexample."""
    PRIMARY.check(primary_radii)


def check_secondary_annuli(secondary_annuli: Callable) -> None:
    """Print whether ``secondary_annuli(l1, l2, l3)`` (a list of ``(inner, outer)`` in m)
    agrees with the package on every arm of :data:`SECONDARY`, or its smallest
    counterexample.

    >>> check_secondary_annuli(lambda l1, l2, l3: [(l1 - l2 + l3, l1 + l2 - l3)])  # the exam's
    ✗ secondary_annuli is not right on 198 of 220 arms. The smallest: at ℓ = (1, 1, 1) m, \
it returned [(1, 1)] m, expected [(0, 1)] m.
      Try it: secondary_annuli(1.0, 1.0, 1.0)
    """
    SECONDARY.check(secondary_annuli)


__all__ = ["PRIMARY", "RTOL", "SECONDARY", "check_primary_radii", "check_secondary_annuli"]
