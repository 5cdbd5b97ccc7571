"""The global maximum of ``H`` (the bonus exercise): the exam's grid, then a Newton ascent with
the analytic Hessian; and the best point of a shifted grid against the exact maximiser."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from ..angles import wrap
from ..kinematics import arm_scale
from ..tolerances import (
    MAXIMISER_GTOL,
)
from ..validation import finite_array, link_lengths
from .derivatives import derivatives_of_squared
from .index import GRID_STEP, checked_grid_step, manipulability_grid, manipulability_squared


@dataclass(frozen=True)
class ManipulabilityMaximum:
    """The global maximum of ``H`` over ``(q2, q3)``.

    Attributes
    ----------
    value : float
        ``H*`` in m^2.
    configurations : ndarray, shape (2, 2)
        The two symmetric maximisers ``(q2*, q3*)`` and ``(-q2*, -q3*)`` in rad, wrapped to
        (-pi, pi]; the one with ``q2* > 0`` first.
    accuracy : float
        An estimate of ``|H* - value|`` in m^2: how much ``H`` still changes under a last Newton
        step from the reported maximiser (the error of ``value`` is of that order or smaller).
    grid_value : float
        The best value found on the starting grid (the exam's method), in m^2.
    grid_configuration : ndarray, shape (2,)
        Where on the grid that value was found, in rad.
    """

    value: float
    configurations: np.ndarray
    accuracy: float
    grid_value: float
    grid_configuration: np.ndarray


def max_manipulability(
    l1: float, l2: float, l3: float, step: float = GRID_STEP
) -> ManipulabilityMaximum:
    """Global maximum of ``H(q2, q3)``: the best point of a grid, refined by Newton's method.

    The grid (step ``step`` rad over [-pi, pi]^2, the exam's 0.02 by default) finds the basin
    of the global maximum; a Newton ascent on ``H^2`` with its analytic gradient and Hessian
    (:func:`_ascend`: a step halved until ``H^2`` grows, the gradient's direction where the
    Hessian is not negative definite) then converges to the maximiser to machine precision.
    Symmetry ``H(q2, q3) = H(-q2, -q3)`` gives the second maximiser. (numpy alone: SciPy's
    optimiser cost a live explorer's kernel 30 MB and a notebook's start a second.)

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    step : float
        Spacing of the starting grid in rad, in [:data:`MIN_GRID_STEP`, pi].

    Returns
    -------
    ManipulabilityMaximum

    Raises
    ------
    ValueError
        If a length is not positive and finite, or ``step`` is out of its range.

    Examples
    --------
    >>> best = max_manipulability(1, 0.5, 0.25)
    >>> round(best.value, 6), round(best.grid_value, 4)
    (0.795537, 0.7955)
    >>> best.accuracy < 1e-8
    True
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    return _maximum(l1, l2, l3, checked_grid_step(step))


#: How many arms' maxima are remembered: a live explorer asks for the same arm's at every step
#: (its verdict, its readout) and a slider visits a few dozen lengths.
REMEMBERED = 256


@lru_cache(maxsize=REMEMBERED)
def _maximum(l1: float, l2: float, l3: float, step: float) -> ManipulabilityMaximum:
    """:func:`max_manipulability` of checked lengths and step, computed once per arm: the
    result is immutable (a frozen dataclass of read-only arrays), so it is shared."""
    best = _compute_maximum(l1, l2, l3, step)
    for array in (best.configurations, best.grid_configuration):
        array.flags.writeable = False
    return best


def forget_maxima() -> None:
    """Forget every remembered maximum (:func:`max_manipulability` computes the next anew)."""
    _maximum.cache_clear()


def _compute_maximum(l1: float, l2: float, l3: float, step: float) -> ManipulabilityMaximum:
    scale = arm_scale(l1, l2, l3)
    if scale != 1.0:  # computed at size 1 (exactly: a power of two), H scaled back as length^2
        unit = _maximum(l1 / scale, l2 / scale, l3 / scale, step)
        return ManipulabilityMaximum(unit.value * scale * scale, unit.configurations,
                                     unit.accuracy * scale * scale,
                                     unit.grid_value * scale * scale, unit.grid_configuration)
    axis, grid = manipulability_grid(l1, l2, l3, step)
    grid = grid**2
    i, j = np.unravel_index(np.argmax(grid), grid.shape)
    start = np.array([axis[i], axis[j]])
    scale = max(float(grid[i, j]), np.finfo(float).tiny)
    q_best, f_best = _ascend(l1, l2, l3, start, scale)
    q_best = q_best if f_best >= grid[i, j] else start
    h_best = float(np.sqrt(manipulability_squared(l1, l2, l3, *q_best)))
    accuracy = _newton_gain(l1, l2, l3, q_best, h_best)
    q_best = wrap(q_best)
    if q_best[0] < 0 or (q_best[0] == 0 and q_best[1] < 0):
        q_best = -q_best
    configurations = np.array([q_best, -q_best])
    grid_best = float(np.sqrt(grid[i, j]))
    return ManipulabilityMaximum(h_best, configurations, float(accuracy), grid_best, start)


def _ascend(l1: float, l2: float, l3: float, start: np.ndarray, scale: float,
            max_steps: int = 200) -> tuple[np.ndarray, float]:
    """The maximiser of ``H^2`` near ``start`` and ``H^2`` there, by Newton's method on
    ``H^2 / scale``: the Newton step where the Hessian is negative definite, else the gradient
    (as long as the Newton step in rad), each halved until ``H^2`` grows; until the scaled
    gradient is below :data:`planar3r.core.tolerances.MAXIMISER_GTOL` (or nothing grows)."""
    q = np.array(start, dtype=float)
    f, g, hessian = derivatives_of_squared(l1, l2, l3, q[0], q[1])
    f, g, hessian = float(f) / scale, g / scale, hessian / scale
    for _ in range(max_steps):
        if np.max(np.abs(g)) <= MAXIMISER_GTOL:
            break
        try:
            step = np.linalg.solve(hessian, -g)
        except np.linalg.LinAlgError:
            step = np.full(2, np.nan)
        if not (np.all(np.isfinite(step)) and g @ step > 0
                and np.all(np.linalg.eigvalsh(hessian) < 0)):
            step = g * min(1.0, 0.1 / max(float(np.max(np.abs(g))), np.finfo(float).tiny))
        for _ in range(60):  # halved until H^2 grows
            q_new = q + step
            f_new = float(manipulability_squared(l1, l2, l3, q_new[0], q_new[1])) / scale
            if f_new > f:
                break
            step = step / 2
        else:
            break  # nothing grows any more: at the maximum to round-off
        q = q_new
        f, g, hessian = derivatives_of_squared(l1, l2, l3, q[0], q[1])
        f, g, hessian = float(f) / scale, g / scale, hessian / scale
    return q, f * scale


def _newton_gain(l1: float, l2: float, l3: float, q: np.ndarray, h: float) -> float:
    """How much ``H`` would change under one more Newton step from ``q`` (the analytic gradient
    and Hessian of ``H^2``): an estimate of the remaining error in the maximum value, in m^2."""
    _, g, hessian = derivatives_of_squared(l1, l2, l3, q[0], q[1])
    try:
        dq = np.linalg.solve(hessian, -g)
    except np.linalg.LinAlgError:
        dq = np.zeros(2)
    f_new = float(manipulability_squared(l1, l2, l3, *(q + dq)))
    gain = abs(np.sqrt(max(f_new, 0.0)) - h)
    # Quadratic model of the gain, robust when the step itself is round-off.
    model = abs(float(g @ dq)) / (2 * max(h, np.finfo(float).tiny))
    return max(gain, model, 4 * np.finfo(float).eps * max(h, 1.0))


class GridMaximum(NamedTuple):
    """The best point of a (shifted) grid of ``(q2, q3)`` and how far it is from the maximiser.

    Fields have the leading shape ``s`` of the shifts asked for (``()`` for one shift).

    Attributes
    ----------
    value : ndarray, shape s
        The largest ``H`` on the grid, in m^2.
    configuration : ndarray, shape s + (2,)
        Where on the grid it is, ``(q2, q3)`` in rad, wrapped to (-pi, pi].
    offset : ndarray, shape s + (2,)
        ``configuration`` minus the nearer exact maximiser, per axis, in rad (wrapped).
    steps : ndarray, shape s + (2,)
        ``offset`` in grid steps: beyond +-0.5 on an axis, the best point is not the grid
        point of the maximiser's cell.
    """

    value: np.ndarray
    configuration: np.ndarray
    offset: np.ndarray
    steps: np.ndarray


def grid_maximum(l1: float, l2: float, l3: float, step: float = GRID_STEP, shift=(0.0, 0.0),
                 maximum: ManipulabilityMaximum | None = None) -> GridMaximum:
    """The exam's method on a shifted grid: its best point, and its distance to the maximiser.

    The grid is ``q2 = -pi + shift[0] + k step``, ``q3 = -pi + shift[1] + k step`` with as
    many points per axis as :func:`manipulability_grid` (``shift = (0, 0)`` is the exam's grid).
    Near the maximiser ``H ~ H* + dq^T K dq / 2`` with ``K`` the Hessian of ``H``: the best
    grid point is the one nearest the maximiser in the metric of ``-K``, not in plain distance.
    Where ``H`` is elongated (eigenvalues of ``K`` of different size, axes tilted from the
    grid's), the best point can be more than half a step away on an axis.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    step : float
        Grid step in rad, in [:data:`MIN_GRID_STEP`, pi].
    shift : array_like, shape s + (2,)
        Offsets of the grid along ``q2`` and ``q3`` in rad, each in [0, step]; a leading shape
        ``s`` asks for several grids at once.
    maximum : ManipulabilityMaximum, optional
        The exact maximum for these lengths (:func:`max_manipulability`), if already known.

    Returns
    -------
    GridMaximum

    Examples
    --------
    >>> g = grid_maximum(1, 0.5, 0.25)             # the exam's grid: (1.4784, 0.2384) rad
    >>> g.configuration.round(4).tolist(), bool(abs(g.steps).max() < 0.5)
    ([1.4784, 0.2384], True)
    >>> g = grid_maximum(1, 0.5, 0.25, shift=(0.0017, 0.0116))   # shifted: almost a step away
    >>> g.steps.round(2).tolist(), round(float(np.hypot(*g.steps)), 2)
    ([-0.48, 0.87], 0.99)
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    step = checked_grid_step(step)
    shift = finite_array("shift", shift, "rad", last=2)
    if np.any(shift < 0) or np.any(shift > step):
        raise ValueError(f"shift must have both entries in [0, step] = [0, {step:g}] rad, "
                         f"got {shift.tolist()!r}")
    if maximum is None:
        maximum = max_manipulability(l1, l2, l3, step)
    k = np.arange(manipulability_grid(l1, l2, l3, step)[0].size) * step - np.pi
    flat = shift.reshape(-1, 2)
    value = np.empty(len(flat))
    best = np.empty((len(flat), 2))
    for n, (s2, s3) in enumerate(flat):  # one grid per shift, each evaluated without loops
        H2 = manipulability_squared(l1, l2, l3, (k + s2)[:, None], (k + s3)[None, :])
        i, j = np.unravel_index(np.argmax(H2), H2.shape)
        value[n], best[n] = np.sqrt(H2[i, j]), (k[i] + s2, k[j] + s3)
    best = wrap(best)
    offsets = wrap(best[:, None, :] - maximum.configurations[None, :, :])  # (n, 2 maximisers, 2)
    nearer = np.argmin(np.hypot(*np.moveaxis(offsets, -1, 0)), axis=1)
    offset = offsets[np.arange(len(flat)), nearer]
    lead = shift.shape[:-1]
    return GridMaximum(value.reshape(lead), best.reshape(lead + (2,)),
                       offset.reshape(lead + (2,)), (offset / step).reshape(lead + (2,)))
