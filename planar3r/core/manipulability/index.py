"""The manipulability index ``H = sqrt(det(J J^T))`` by eq. (1), and ``H`` on a grid of
``(q2, q3)``.

Eq. (1) of the exam writes ``det(J J^T)`` as the sum of the squares of the three 2x2 minors of the
position Jacobian, each a function of ``q2`` and ``q3`` only:

    H^2 = (l1 (l2 s2 + l3 s23))^2 + (l3 (l1 s23 + l2 s3))^2 + (l2 l3 s3)^2.
"""

from __future__ import annotations

import numpy as np

from ..kinematics import arm_scale
from ..tolerances import (
    GRID_END_RAD,
)
from ..validation import finite_array, link_lengths, positive_scalar

#: The exam's grid step for the bonus exercise, rad (its Matlab program's ``delta``).
GRID_STEP = 0.02


#: Finest grid step accepted, rad: a grid of at most 8001 x 8001 points (half a GB of float64).
MIN_GRID_STEP = 2 * np.pi / 8000


#: Grids of more points than this are evaluated by :func:`_grid_squared`, in blocks of rows of
#: about this many points (small enough to stay in the processor's cache).
_BLOCK = 1 << 14


def manipulability_squared(l1: float, l2: float, l3: float, q2, q3) -> np.ndarray:
    """``H^2 = det(J J^T)`` by eq. (1) of the exam; ``q2``, ``q3`` in rad, broadcast together.

    ``s23`` is expanded as ``s2 c3 + c2 s3`` so that a grid needs only the sines and cosines of
    its two 1-D axes: ``manipulability_squared(l1, l2, l3, q2[:, None], q3[None, :])`` evaluates
    the whole grid at the cost of four trigonometric calls per axis point.

    Returns an array of the broadcast shape, in m^4.

    Examples
    --------
    >>> float(manipulability_squared(1, 0.5, 0.25, np.pi / 2, 0.0))
    0.625
    """
    return _squared_or_root(l1, l2, l3, q2, q3, root=False)


def manipulability(l1: float, l2: float, l3: float, q2, q3) -> np.ndarray:
    """Manipulability index ``H(q2, q3) = sqrt(det(J J^T))`` in m^2 (eq. (1) of the exam).

    Independent of ``q1``; ``q2``, ``q3`` in rad, broadcast together (pass ``q2[:, None]`` and
    ``q3[None, :]`` for a grid).

    Examples
    --------
    >>> round(float(manipulability(1, 0.5, 0.25, 1.48, 0.24)), 4)
    0.7955
    >>> float(manipulability(1, 0.5, 0.25, np.pi, 0.0)) < 1e-15  # folded: singular
    True
    """
    return _squared_or_root(l1, l2, l3, q2, q3, root=True)


def _squared_or_root(l1: float, l2: float, l3: float, q2, q3, root: bool) -> np.ndarray:
    """``H^2`` (or ``H`` if ``root``) by eq. (1); a large grid by :func:`_grid_squared`.

    A grid is recognised whether it comes as two axes (``q2[:, None]``, ``q3[None, :]``) or as
    the full arrays of ``np.meshgrid`` (either indexing): then only its axes are checked and
    only their sines and cosines computed. An arm far from size 1 is computed at size 1
    (:func:`planar3r.core.kinematics.arm_scale`, exact) and scaled back: ``H`` goes as length^2.
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    q2, q3 = _float_array("q2", q2), _float_array("q3", q3)
    scale = arm_scale(l1, l2, l3)
    if scale != 1.0:
        l1, l2, l3 = l1 / scale, l2 / scale, l3 / scale
    axes = _grid_axes(q2, q3)
    if axes is not None:
        a2, a3, transposed = axes
        finite_array("q2", a2, "rad"), finite_array("q3", a3, "rad")
        H2 = _grid_squared(l1, l2, l3, a2, a3, root)
        H2 = H2.T if transposed else H2
    else:
        finite_array("q2", q2, "rad"), finite_array("q3", q3, "rad")
        H2 = _formula(l1, l2, l3, q2, q3, root)
    if scale != 1.0:
        # length^2 or length^4, without overflowing scale^4; beyond the largest float the value
        # is infinite, below the smallest it is 0 (as the README's "Limits" say), not a warning
        with np.errstate(over="ignore", under="ignore"):
            for _ in range(2 if root else 4):
                H2 = H2 * scale
    return H2


def _float_array(name: str, value) -> np.ndarray:
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be finite numbers in rad, got {value!r}") from None


def _grid_axes(q2: np.ndarray, q3: np.ndarray):
    """``(axis2, axis3, transposed)`` if ``q2``, ``q3`` broadcast to a grid of more than
    :data:`_BLOCK` points with ``q2`` varying along one axis only and ``q3`` along the other
    (``H`` is then ``grid(axis2, axis3)``, transposed if ``transposed``), else ``None``.

    The full arrays of ``np.meshgrid`` are recognised by comparing them with their first row or
    column: one pass of comparisons, a fraction of the cost of the formula (NaN compares unequal,
    so such an array takes the general path, whose check refuses it).
    """
    if q2.size * q3.size <= _BLOCK or q2.ndim > 2 or q3.ndim > 2:
        return None
    if q2.shape == (q2.size, 1) and q3.shape in ((1, q3.size), (q3.size,)):
        return q2[:, 0], q3.ravel(), False
    if q3.shape == (q3.size, 1) and q2.shape in ((1, q2.size), (q2.size,)):
        return q2.ravel(), q3[:, 0], True
    if q2.ndim != 2 or q2.shape != q3.shape or q2.size <= _BLOCK:
        return None
    # indexing="ij": q2[i, j] = a[i], q3[i, j] = b[j]; indexing="xy": q2[i, j] = a[j], q3 = b[i].
    # The last row and column first: a cheap test before the full comparison.
    if (q2[-1] == q2[-1, 0]).all() and (q3[:, -1] == q3[0, -1]).all():
        if (q2 == q2[:, :1]).all() and (q3 == q3[:1, :]).all():
            return q2[:, 0], q3[0, :], False
    elif (q2[:, -1] == q2[0, -1]).all() and (q3[-1] == q3[-1, 0]).all():
        if (q2 == q2[:1, :]).all() and (q3 == q3[:, :1]).all():
            return q2[0, :], q3[:, 0], True
    return None


def _formula(l1: float, l2: float, l3: float, q2: np.ndarray, q3: np.ndarray,
             root: bool) -> np.ndarray:
    """Eq. (1) elementwise. Where ``q2``, ``q3`` broadcast to more points than they hold, ``s23``
    is expanded as ``s2 c3 + c2 s3`` (trigonometry on the inputs only), else it is
    ``sin(q2 + q3)`` (three trigonometric calls per point, as eq. (1) reads)."""
    shape = np.broadcast_shapes(q2.shape, q3.shape)
    s2, s3 = np.sin(q2), np.sin(q3)
    if q2.size + q3.size < 2 * np.prod(shape, dtype=float):
        s23 = s2 * np.cos(q3) + np.cos(q2) * s3
    else:
        s23 = np.sin(q2 + q3)
    m12 = l2 * s2 + l3 * s23
    m12 *= l1
    m13 = l1 * s23 + l2 * s3
    m13 *= l3
    m12 *= m12
    m13 *= m13
    m12 += m13
    m23 = (l2 * l3) * s3
    m23 *= m23
    if not isinstance(m12, np.ndarray):  # one point: numpy scalars
        return np.sqrt(m12 + m23) if root else m12 + m23
    H2 = np.add(m12, m23, out=m12)  # m12 has the broadcast shape (s23 has)
    return np.sqrt(H2, out=H2) if root else H2


def _grid_squared(l1: float, l2: float, l3: float, q2: np.ndarray, q3: np.ndarray,
                  root: bool) -> np.ndarray:
    """``H^2[i, j]`` (or ``H``) at ``q2[i], q3[j]`` (1-D axes, rad), by matrix products.

    With ``s23 = s2 c3 + c2 s3`` each minor is linear in ``(1, c3, s3)``, with coefficients
    that depend on ``q2`` only:

        m12 = (l1 l2 s2) + (l1 l3 s2) c3 + (l1 l3 c2) s3
        m13 =              (l1 l3 s2) c3 + (l1 l3 c2 + l2 l3) s3
        m23 = l2 l3 s3

    so both minors of a block of rows are one matrix product of shape ``(2, rows, 3) @ (3, n3)``;
    they are then squared and summed in place, while the block is in the cache.
    """
    s2, c2, s3, c3 = np.sin(q2), np.cos(q2), np.sin(q3), np.cos(q3)
    n2, n3 = len(q2), len(q3)
    coefficients = np.zeros((2, n2, 3))
    coefficients[0] = np.column_stack([(l1 * l2) * s2, (l1 * l3) * s2, (l1 * l3) * c2])
    coefficients[1, :, 1:] = np.column_stack([(l1 * l3) * s2, (l1 * l3) * c2 + l2 * l3])
    basis = np.stack([np.ones(n3), c3, s3])
    m23_squared = ((l2 * l3) * s3) ** 2
    H2 = np.empty((n2, n3))
    rows = max(1, _BLOCK // n3)
    minors = np.empty((2, min(rows, n2), n3))
    for start in range(0, n2, rows):
        out = H2[start:start + rows]
        m12_m13 = minors[:, : out.shape[0]]
        np.matmul(coefficients[:, start:start + rows], basis, out=m12_m13)
        np.multiply(m12_m13, m12_m13, out=m12_m13)
        np.add(m12_m13[0], m12_m13[1], out=out)
        out += m23_squared  # m12^2 + m13^2 + m23^2
        if root:
            np.sqrt(out, out=out)
    return H2


def checked_grid_step(step: float) -> float:
    """``step`` (rad) if it is a grid step this module accepts, in [:data:`MIN_GRID_STEP`, pi]; else
    a ``ValueError`` naming it and its range."""
    step = positive_scalar("step", step, "rad")
    if not MIN_GRID_STEP <= step <= np.pi:
        raise ValueError(f"step must be in [{MIN_GRID_STEP:.6g}, pi] rad (a grid of at most "
                         f"8001 x 8001 points), got {step!r}")
    return step


def grid_axis(step: float = GRID_STEP) -> np.ndarray:
    """The axis of the exam's grid, rad: ``-pi, -pi + step, ...`` up to ``pi`` (the same for
    ``q2`` and ``q3``); ``step`` in [:data:`MIN_GRID_STEP`, pi].

    >>> grid_axis().shape, grid_axis(np.pi).tolist() == [-np.pi, 0.0, np.pi]
    ((315,), True)
    """
    step = checked_grid_step(step)
    q = np.arange(-np.pi, np.pi + step / 2, step)
    return q[q <= np.pi + GRID_END_RAD]


def manipulability_grid(
    l1: float, l2: float, l3: float, step: float = GRID_STEP
) -> tuple[np.ndarray, np.ndarray]:
    """``H`` on the exam's grid: ``q = -pi, -pi + step, ...`` up to ``pi`` on both axes.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    step : float
        Grid step in rad, in [:data:`MIN_GRID_STEP`, pi]; the exam's 0.02 by default.

    Returns
    -------
    q : ndarray, shape (n,)
        The grid axis in rad (the same for ``q2`` and ``q3``).
    H : ndarray, shape (n, n)
        ``H[i, j] = H(q2 = q[i], q3 = q[j])`` in m^2.

    Examples
    --------
    >>> q, H = manipulability_grid(1, 0.5, 0.25)
    >>> q.shape, H.shape, round(float(H.max()), 2)
    ((315,), (315, 315), 0.8)
    """
    q = grid_axis(step)
    return q, manipulability(l1, l2, l3, q[:, None], q[None, :])
