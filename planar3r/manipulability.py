"""The manipulability index ``H = sqrt(det(J J^T))`` of the planar 3R arm and its global maximum.

Eq. (1) of the exam writes ``det(J J^T)`` as the sum of the squares of the three 2x2 minors of the
position Jacobian, each a function of ``q2`` and ``q3`` only:

    H^2 = (l1 (l2 s2 + l3 s23))^2 + (l3 (l1 s23 + l2 s3))^2 + (l2 l3 s3)^2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._checks import finite_array, link_lengths, positive_scalar
from .angles import wrap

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
    """``H^2`` (or ``H`` if ``root``) by eq. (1); a large grid by :func:`_grid_squared`."""
    l1, l2, l3 = link_lengths(l1, l2, l3)
    q2 = finite_array("q2", q2, "rad")
    q3 = finite_array("q3", q3, "rad")
    if q2.size * q3.size > _BLOCK:
        if q2.shape == (q2.size, 1) and q3.shape in ((1, q3.size), (q3.size,)):
            return _grid_squared(l1, l2, l3, q2[:, 0], q3.ravel(), root)
        if q3.shape == (q3.size, 1) and q2.shape in ((1, q2.size), (q2.size,)):
            return _grid_squared(l1, l2, l3, q2.ravel(), q3[:, 0], root).T
    s2, c2, s3, c3 = np.sin(q2), np.cos(q2), np.sin(q3), np.cos(q3)
    s23 = s2 * c3 + c2 * s3
    H2 = (l1 * (l2 * s2 + l3 * s23)) ** 2 + (l3 * (l1 * s23 + l2 * s3)) ** 2 + (l2 * l3 * s3) ** 2
    return np.sqrt(H2) if root else H2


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
    q = q[q <= np.pi + 1e-12]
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
        A bound on ``|H* - value|`` in m^2: how much ``H`` still changes under a last Newton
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
                               options={"gtol": 1e-14, "maxiter": 500})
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
