"""The manipulability index ``H = sqrt(det(J J^T))`` of the planar 3R arm and its global maximum.

Eq. (1) of the exam writes ``det(J J^T)`` as the sum of the squares of the three 2x2 minors of the
position Jacobian, each a function of ``q2`` and ``q3`` only:

    H^2 = (l1 (l2 s2 + l3 s23))^2 + (l3 (l1 s23 + l2 s3))^2 + (l2 l3 s3)^2.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from ._checks import finite_array, link_lengths, positive_scalar
from .angles import wrap
from .kinematics import arm_scale
from .tolerances import (
    CRITICAL_MERGE_RAD,
    CRITICAL_RTOL,
    CRITICAL_ZERO_RAD,
    GRID_END_RAD,
    MAXIMISER_GTOL,
)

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
        for _ in range(2 if root else 4):  # length^2 or length^4, without overflowing scale^4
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


def _gradient_of_squared(l1: float, l2: float, l3: float, q) -> np.ndarray:
    """Gradient of ``H^2`` with respect to ``(q2, q3)``, in m^4/rad."""
    q2, q3 = q
    s2, c2, s3, c3 = np.sin(q2), np.cos(q2), np.sin(q3), np.cos(q3)
    s23, c23 = np.sin(q2 + q3), np.cos(q2 + q3)
    m12 = l1 * (l2 * s2 + l3 * s23)
    m13 = l3 * (l1 * s23 + l2 * s3)
    m23 = l2 * l3 * s3
    d_q2 = 2 * m12 * l1 * (l2 * c2 + l3 * c23) + 2 * m13 * l3 * l1 * c23
    d_q3 = 2 * m12 * l1 * l3 * c23 + 2 * m13 * l3 * (l1 * c23 + l2 * c3) + 2 * m23 * l2 * l3 * c3
    return np.array([d_q2, d_q3])


def singular_configurations() -> np.ndarray:
    """The ``(q2, q3)`` pairs where ``H = 0``, shape ``(4, 2)`` in rad, for any ``q1`` and any
    positive link lengths.

    ``H = 0`` needs all three minors of eq. (1) to vanish: ``s3 = 0``, then ``s23 = 0``, then
    ``s2 = 0``, so ``q2, q3`` in ``{0, pi}`` (``-pi`` being the same angle): the arm stretched or
    folded along a ray from the base.

    Examples
    --------
    >>> np.degrees(singular_configurations()).tolist()
    [[0.0, 0.0], [0.0, 180.0], [180.0, 0.0], [180.0, 180.0]]
    """
    return np.array([[0.0, 0.0], [0.0, np.pi], [np.pi, 0.0], [np.pi, np.pi]])


def singular_points_deg() -> np.ndarray:
    """Every singular ``(q2, q3)`` in the square [-180, 180]^2 deg, shape (9, 2) in deg: the four
    pairs of :func:`singular_configurations` with their copies at -180 deg (for drawing).

    >>> singular_points_deg().shape
    (9, 2)
    """
    sing = np.degrees(singular_configurations())
    sing = np.concatenate([sing, sing * [-1, 1], sing * [1, -1], -sing])
    return np.unique(sing, axis=0)


def _grid_step(step: float) -> float:
    step = positive_scalar("step", step, "rad")
    if not MIN_GRID_STEP <= step <= np.pi:
        raise ValueError(f"step must be in [{MIN_GRID_STEP:.6g}, pi] rad (a grid of at most "
                         f"8001 x 8001 points), got {step!r}")
    return step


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
    step = _grid_step(step)
    q = np.arange(-np.pi, np.pi + step / 2, step)
    q = q[q <= np.pi + GRID_END_RAD]
    return q, manipulability(l1, l2, l3, q[:, None], q[None, :])


def velocity_ellipse(J) -> tuple[np.ndarray, np.ndarray]:
    """Semi-axes and their directions of the velocity manipulability ellipse ``{J qd : |qd| <= 1}``.

    From the singular value decomposition ``J = U S V^T``: the semi-axes are the singular values
    ``S`` (m/s per rad/s) along the columns of ``U``. Their product is ``H``; at a singularity
    the smaller one is 0 and the ellipse collapses to a segment.

    Parameters
    ----------
    J : array_like, shape (..., 2, 3)
        Position Jacobians.

    Returns
    -------
    semi_axes : ndarray, shape (..., 2)
        Largest first.
    directions : ndarray, shape (..., 2, 2)
        Unit vectors, one per column.

    Examples
    --------
    >>> s, U = velocity_ellipse([[0.0, 0.0, 0.0], [1.75, 0.75, 0.25]])   # stretched arm
    >>> s.round(4).tolist()
    [1.9203, 0.0]
    """
    U, S, _ = np.linalg.svd(np.asarray(J, dtype=float), full_matrices=False)
    return S, U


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
    """Global maximum of ``H(q2, q3)``: the best point of a grid, refined by ``scipy.optimize``.

    The grid (step ``step`` rad over [-pi, pi]^2, the exam's 0.02 by default) finds the basin
    of the global maximum; a quasi-Newton ascent on ``H^2`` with its analytic gradient then
    converges to the maximiser to machine precision. Symmetry ``H(q2, q3) = H(-q2, -q3)`` gives
    the second maximiser.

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
    from scipy import optimize  # here, not at import: it is most of a command's start-up time

    l1, l2, l3 = link_lengths(l1, l2, l3)
    scale = arm_scale(l1, l2, l3)
    if scale != 1.0:  # computed at size 1 (exactly: a power of two), H scaled back as length^2
        unit = max_manipulability(l1 / scale, l2 / scale, l3 / scale, step)
        return ManipulabilityMaximum(unit.value * scale * scale, unit.configurations,
                                     unit.accuracy * scale * scale,
                                     unit.grid_value * scale * scale, unit.grid_configuration)
    axis, grid = manipulability_grid(l1, l2, l3, step)
    grid = grid**2
    i, j = np.unravel_index(np.argmax(grid), grid.shape)
    start = np.array([axis[i], axis[j]])
    scale = max(float(grid[i, j]), np.finfo(float).tiny)

    def negative(q):
        return -float(manipulability_squared(l1, l2, l3, q[0], q[1])) / scale

    def negative_gradient(q):
        return -_gradient_of_squared(l1, l2, l3, q) / scale

    result = optimize.minimize(negative, start, jac=negative_gradient, method="BFGS",
                               options={"gtol": MAXIMISER_GTOL, "maxiter": 500})
    q_best = result.x if -result.fun >= grid[i, j] / scale else start
    h_best = float(np.sqrt(manipulability_squared(l1, l2, l3, *q_best)))
    accuracy = _newton_gain(l1, l2, l3, q_best, h_best)
    q_best = wrap(q_best)
    if q_best[0] < 0 or (q_best[0] == 0 and q_best[1] < 0):
        q_best = -q_best
    configurations = np.array([q_best, -q_best])
    grid_best = float(np.sqrt(grid[i, j]))
    return ManipulabilityMaximum(h_best, configurations, float(accuracy), grid_best, start)


def _newton_gain(l1: float, l2: float, l3: float, q: np.ndarray, h: float) -> float:
    """How much ``H`` would change under one more Newton step from ``q`` (central-difference
    Hessian of ``H^2``): an estimate of the remaining error in the maximum value, in m^2."""
    step = 1e-5
    g = _gradient_of_squared(l1, l2, l3, q)
    hessian = np.empty((2, 2))
    for k in range(2):
        e = np.zeros(2)
        e[k] = step
        hessian[:, k] = (_gradient_of_squared(l1, l2, l3, q + e)
                         - _gradient_of_squared(l1, l2, l3, q - e)) / (2 * step)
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
    step = _grid_step(step)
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


# -- critical points of H over the torus ------------------------------------------------------


def _derivatives_of_squared(l1: float, l2: float, l3: float, q2, q3):
    """``H^2``, its gradient and its Hessian with respect to ``(q2, q3)``, from the minors.

    With ``H^2 = m12^2 + m13^2 + m23^2`` (eq. (1)), ``grad H^2 = 2 sum m grad m`` and
    ``hess H^2 = 2 sum (grad m grad m^T + m hess m)``; every derivative of a minor is again a
    short sum of sines and cosines of ``q2``, ``q3`` and ``q2 + q3``.

    Returns ``f`` (shape ``s``, m^4), ``g`` (shape ``s + (2,)``, m^4/rad) and ``h`` (shape
    ``s + (2, 2)``, m^4/rad^2) for ``q2``, ``q3`` of broadcast shape ``s``.
    """
    q2, q3 = np.broadcast_arrays(np.asarray(q2, dtype=float), np.asarray(q3, dtype=float))
    s2, c2, s3, c3 = np.sin(q2), np.cos(q2), np.sin(q3), np.cos(q3)
    s23, c23 = np.sin(q2 + q3), np.cos(q2 + q3)
    zero = np.zeros_like(s2)
    m = np.stack([l1 * (l2 * s2 + l3 * s23), l3 * (l1 * s23 + l2 * s3), l2 * l3 * s3])
    d2 = np.stack([l1 * (l2 * c2 + l3 * c23), l1 * l3 * c23, zero])          # dm / dq2
    d3 = np.stack([l1 * l3 * c23, l3 * (l1 * c23 + l2 * c3), l2 * l3 * c3])   # dm / dq3
    d22 = np.stack([-m[0], -l1 * l3 * s23, zero])
    d23 = np.stack([-l1 * l3 * s23, -l1 * l3 * s23, zero])
    d33 = np.stack([-l1 * l3 * s23, -m[1], -m[2]])
    f = (m * m).sum(axis=0)
    g = 2 * np.stack([(m * d2).sum(axis=0), (m * d3).sum(axis=0)], axis=-1)
    h22 = 2 * (d2 * d2 + m * d22).sum(axis=0)
    h23 = 2 * (d2 * d3 + m * d23).sum(axis=0)
    h33 = 2 * (d3 * d3 + m * d33).sum(axis=0)
    h = np.stack([np.stack([h22, h23], axis=-1), np.stack([h23, h33], axis=-1)], axis=-2)
    return f, g, h


def gradient_and_hessian_of_squared(l1: float, l2: float, l3: float, q2, q3
                                    ) -> tuple[np.ndarray, np.ndarray]:
    """The gradient and the Hessian of ``H^2 = det(J J^T)`` with respect to ``(q2, q3)``.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    q2, q3 : array_like
        Joint angles in rad, broadcast together to a shape ``s``.

    Returns
    -------
    gradient : ndarray, shape ``s + (2,)``
        ``(dH^2/dq2, dH^2/dq3)`` in m^4/rad.
    hessian : ndarray, shape ``s + (2, 2)``
        Second derivatives in m^4/rad^2, symmetric.

    Examples
    --------
    At the stretched arm ``H^2`` has a minimum (0): no slope, positive curvatures.

    >>> g, h = gradient_and_hessian_of_squared(1, 0.5, 0.25, 0.0, 0.0)
    >>> g.tolist(), bool(np.all(np.linalg.eigvalsh(h) > 0))
    ([0.0, 0.0], True)
    """
    _, g, h = _derivatives_of_squared(l1, l2, l3, q2, q3)
    return g, h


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
        _, g, h = _derivatives_of_squared(l1, l2, l3, q[:, 0], q[:, 1])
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
    _, g, _ = _derivatives_of_squared(l1, l2, l3, q[:, 0], q[:, 1])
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
    f, _, h = _derivatives_of_squared(l1, l2, l3, q[:, 0], q[:, 1])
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
    w, v = np.linalg.eigh(_derivatives_of_squared(l1, l2, l3, centres[:, 0], centres[:, 1])[2])
    up = np.take_along_axis(v, np.argmax(w, axis=-1)[:, None, None], axis=-1)[..., 0]
    q = np.concatenate([centres + 2 * step * up, centres - 2 * step * up])      # (2k, 2)
    limit = int(np.ceil(8 * np.pi / step))   # longer than any line on the torus
    trace = np.empty((limit + 1, len(q), 2))
    trace[0] = q
    ends = np.full(len(q), -1)
    length = np.full(len(q), limit + 1)

    def direction(points):
        _, g, _ = _derivatives_of_squared(l1, l2, l3, points[:, 0], points[:, 1])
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
