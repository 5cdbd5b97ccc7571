"""Direct kinematics, Jacobian and inverse kinematics of the planar 3R arm.

Joint variables follow the Denavit-Hartenberg convention of the exam: ``q1`` is measured from the
base axis ``x0``, ``q2`` and ``q3`` relative to the previous link, so that the orientation of the
end-effector is ``phi = q1 + q2 + q3``. Shorthands as in the exam: ``c12 = cos(q1 + q2)``,
``s123 = sin(q1 + q2 + q3)``.

These are the plain functions of the link lengths; :class:`planar3r.Planar3R` wraps them.
"""

from __future__ import annotations

import math

import numpy as np

from .angles import wrap
from .tolerances import RIM_RTOL
from .validation import finite_scalar, link_lengths


def fk(l1: float, l2: float, l3: float, q) -> np.ndarray:
    """End-effector pose ``[x, y, phi]`` of the arm at configuration ``q``.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    q : array_like, shape (..., 3)
        Joint angles ``(q1, q2, q3)`` in rad.

    Returns
    -------
    ndarray, shape (..., 3)
        ``x = l1 c1 + l2 c12 + l3 c123``, ``y = l1 s1 + l2 s12 + l3 s123`` (m) and
        ``phi = q1 + q2 + q3`` wrapped to (-pi, pi] (rad).

    Examples
    --------
    >>> fk(1, 0.5, 0.25, [0, np.pi / 2, -np.pi / 2]).round(12).tolist()
    [1.25, 0.5, 0.0]
    """
    q = np.asarray(q, dtype=float)
    q1, q12, q123 = np.moveaxis(np.cumsum(q, axis=-1), -1, 0)  # keeps the leading axes' order
    x = l1 * np.cos(q1) + l2 * np.cos(q12) + l3 * np.cos(q123)
    y = l1 * np.sin(q1) + l2 * np.sin(q12) + l3 * np.sin(q123)
    return np.stack([x, y, wrap(q123)], axis=-1)


def joint_positions(l1: float, l2: float, l3: float, q) -> np.ndarray:
    """Positions of the base, the elbow (joint 2), the wrist (joint 3) and the tip.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    q : array_like, shape (..., 3)
        Joint angles in rad.

    Returns
    -------
    ndarray, shape (..., 4, 2)
        Points in m, in the base frame, from the base ``(0, 0)`` to the end-effector.

    Examples
    --------
    >>> joint_positions(1, 0.5, 0.25, [0, 0, 0]).tolist()
    [[0.0, 0.0], [1.0, 0.0], [1.5, 0.0], [1.75, 0.0]]
    """
    q = np.asarray(q, dtype=float)
    angles = np.cumsum(q, axis=-1)  # q1, q1+q2, q1+q2+q3
    lengths = np.array([l1, l2, l3], dtype=float)
    steps = lengths[:, None] * np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    points = np.cumsum(steps, axis=-2)
    base = np.zeros(points.shape[:-2] + (1, 2))
    return np.concatenate([base, points], axis=-2)


def jacobian(l1: float, l2: float, l3: float, q) -> np.ndarray:
    """The exam's 2x3 position Jacobian ``J(q)`` with ``(vx, vy) = J(q) qdot``.

    Only the two position rows: the third (orientation) row ``[1, 1, 1]`` is left out, as in the
    exam, so ``sqrt(det(J J^T))`` is the manipulability for the planar positioning task.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    q : array_like, shape (..., 3)
        Joint angles in rad.

    Returns
    -------
    ndarray, shape (..., 2, 3)
        ``[[-(l1 s1 + l2 s12 + l3 s123), -(l2 s12 + l3 s123), -l3 s123],
        [l1 c1 + l2 c12 + l3 c123, l2 c12 + l3 c123, l3 c123]]`` in m/rad.

    Examples
    --------
    >>> jacobian(1, 0.5, 0.25, [0, 0, 0]).tolist()
    [[-0.0, -0.0, -0.0], [1.75, 0.75, 0.25]]
    """
    q = np.asarray(q, dtype=float)
    angles = np.cumsum(q, axis=-1)
    lengths = np.array([l1, l2, l3], dtype=float)
    # Column i collects the links from i to 3: reverse cumulative sums of l_k c_k and l_k s_k.
    lc = lengths * np.cos(angles)
    ls = lengths * np.sin(angles)
    col_c = np.flip(np.cumsum(np.flip(lc, -1), -1), -1)
    col_s = np.flip(np.cumsum(np.flip(ls, -1), -1), -1)
    return np.stack([-col_s, col_c], axis=-2)


def pose_jacobian(l1: float, l2: float, l3: float, q) -> np.ndarray:
    """The 3x3 Jacobian of the whole pose ``(x, y, phi)``: ``(vx, vy, phidot) = J_r(q) qdot``.

    The exam's position Jacobian (:func:`jacobian`) with the orientation row ``[1, 1, 1]`` under
    it (``phi = q1 + q2 + q3``). For the pose task the arm is not redundant (``m = n = 3``), and

        det J_r = l1 l2 s2,

    so ``s2 = 0`` (the sub-arm ``(l1, l2)`` stretched or folded) is the only singularity of
    pose control, whatever ``q3``: with the wrist's distance from the base at an extreme, the
    wrist cannot move along that line, and a fixed ``phi`` holds the tip to the wrist.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m.
    q : array_like, shape (..., 3)
        Joint angles in rad.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Rows ``vx``, ``vy`` (m/rad) and ``phidot`` (rad/rad, all ones).

    Examples
    --------
    >>> J = pose_jacobian(1, 0.5, 0.25, np.radians([30, 90, 0]))
    >>> J[2].tolist(), round(float(np.linalg.det(J)), 12)
    ([1.0, 1.0, 1.0], 0.5)
    >>> round(float(np.linalg.det(pose_jacobian(1, 0.5, 0.25, np.radians([0, 0, 90])))), 12)
    0.0
    """
    J = jacobian(l1, l2, l3, q)
    ones = np.ones(J.shape[:-2] + (1, 3))
    return np.concatenate([J, ones], axis=-2)


def pose_jacobian_determinant(l1: float, l2: float, q2) -> np.ndarray:
    """``det J_r = l1 l2 sin(q2)``, in m^2 (two rows in m/rad, one in rad/rad): the determinant
    of :func:`pose_jacobian`, which depends on ``q2`` alone (and not on ``l3``).

    Seen from link 1 (turning the position rows by ``-q1`` leaves the determinant alone), the
    columns of ``J_r`` are ``c1 = (-u, l1 + w, 1)``, ``c2 = (-u, w, 1)``, ``c3 = (-l3 s23, l3 c23,
    1)`` with ``u = l2 s2 + l3 s23``, ``w = l2 c2 + l3 c23``. Then ``c1 - c2 = (0, l1, 0)`` and
    ``c2 - c3 = (-l2 s2, l2 c2, 0)``, and ``det(c1, c2, c3) = det(c1 - c2, c2 - c3, c3)``, which
    expanded along the last row is ``0 * l2 c2 - (-l2 s2) l1 = l1 l2 s2``.

    Parameters
    ----------
    l1, l2 : float
        Link lengths in m.
    q2 : array_like
        The elbow angle in rad, any shape.

    Examples
    --------
    >>> [float(pose_jacobian_determinant(1, 0.5, q2)) for q2 in (np.pi / 2, 0.0)]
    [0.5, 0.0]
    """
    return l1 * l2 * np.sin(np.asarray(q2, dtype=float))


def arm_scale(l1: float, l2: float, l3: float) -> float:
    """The power of two nearest below ``l1 + l2 + l3`` (m) if the arm is far from size 1 (outside
    [2^-64, 2^64] m), else 1: dividing lengths and positions by it is exact and brings the arm to
    a size in [1, 2), where nothing in a formula overflows or underflows; a length is then the
    size-1 result times the scale.

    >>> arm_scale(1, 0.5, 0.25), arm_scale(1e155, 5e154, 2.5e154) == 2.0 ** 515
    (1.0, True)
    """
    size = l1 + l2 + l3
    if 2.0 ** -64 <= size <= 2.0 ** 64:
        return 1.0
    if math.isinf(size):  # three lengths near the largest float: their sum overflows
        return math.ldexp(1.0, 1023)
    return math.ldexp(1.0, math.frexp(size)[1] - 1)


def wrist_point(l1: float, l2: float, l3: float, x: float, y: float,
                phi: float) -> tuple[float, float, float, float]:
    """The wrist point ``(wx, wy)`` of the pose ``(x, y, phi)`` (m, m, rad), its distance ``r``
    from the base, and the tolerance ``tol`` (m) within which ``r`` is on a rim; ``r = inf`` for
    a pose beyond the arm's reach (so that nothing overflows for a pose such as ``x = 1e200``).
    The lengths are not checked (the public entries check them first).

    >>> [round(float(v), 6) for v in wrist_point(1, 0.5, 0.25, 1.25, 0.5, 0.0)[:3]]
    [1.0, 0.5, 1.118034]
    """
    size = l1 + l2 + l3
    tol = RIM_RTOL * size
    with np.errstate(over="ignore"):  # |p| beyond the largest float: inf, out of reach
        far = np.hypot(x, y) > size + tol
    if far:  # farther than the stretched arm: no need for the wrist
        return np.nan, np.nan, np.inf, tol
    wx = x - l3 * np.cos(phi)
    wy = y - l3 * np.sin(phi)
    return wx, wy, float(np.hypot(wx, wy)), tol


def wrist_on_base(l1: float, l2: float, l3: float, x: float, y: float, phi: float) -> bool:
    """Whether the pose puts the wrist on the base with ``l1 = l2`` (to round-off): then every
    ``q1`` is a solution, with the sub-arm folded (``q2 = pi``) and ``q3 = phi - q1 - pi``.

    Examples
    --------
    >>> wrist_on_base(1, 1, 0.5, 0.5, 0.0, 0.0), wrist_on_base(1, 0.5, 0.25, 1.25, 0.5, 0.0)
    (True, False)
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    x, y = finite_scalar("x", x, "m"), finite_scalar("y", y, "m")
    phi = wrap(finite_scalar("phi", phi, "rad"))
    l1, l2, l3, x, y = _scaled(l1, l2, l3, x, y)
    _, _, r, tol = wrist_point(l1, l2, l3, x, y, phi)
    return bool(abs(l1 - l2) <= tol and r <= tol)


def _scaled(l1: float, l2: float, l3: float, x: float, y: float):
    """Lengths and position divided by :func:`arm_scale` (exactly: a power of two); a position
    so far that it overflows is infinitely far, out of reach."""
    s = arm_scale(l1, l2, l3)
    if s == 1.0:
        return l1, l2, l3, x, y
    with np.errstate(over="ignore"):
        return l1 / s, l2 / s, l3 / s, float(np.float64(x) / s), float(np.float64(y) / s)


def ik(l1: float, l2: float, l3: float, x: float, y: float, phi: float) -> np.ndarray:
    """All joint configurations that put the end-effector at ``(x, y)`` with orientation ``phi``.

    The wrist is at ``w = p - l3 (cos phi, sin phi)``, at distance ``r = |w|`` from the base; the
    two-link sub-arm (l1, l2) reaches it iff ``|l1 - l2| <= r <= l1 + l2``. Then, by the law of
    cosines, ``c2 = (r^2 - l1^2 - l2^2) / (2 l1 l2)``, ``q2 = +-acos(c2)``,
    ``q1 = atan2(wy, wx) - atan2(l2 s2, l1 + l2 c2)``, and ``q3 = phi - q1 - q2``.

    Both angles are computed in their half-angle forms, which keep every digit near the rims
    (where ``acos`` and the sum ``l1 + l2 c2`` lose half of them):

        tan^2(q2 / 2) = (Ra - r)(Ra + r) / ((r - ra)(r + ra)),    ra = |l1 - l2|, Ra = l1 + l2,
        tan^2(a / 2)  = (r + l2 - l1)(Ra - r) / ((r + l1 - l2)(r + Ra)),   q1 = atan2(wy, wx) -+ a,

    ``a`` being the angle at the base between link 1 and the wrist. A wrist within round-off
    (:data:`RIM_RTOL` times ``l1 + l2 + l3``) of a rim gives the single stretched or folded
    solution.

    Parameters
    ----------
    l1, l2, l3 : float
        Link lengths in m, positive.
    x, y : float
        End-effector position in m.
    phi : float
        End-effector orientation in rad, measured from ``x0``.

    Returns
    -------
    ndarray, shape (n, 3)
        The ``n`` solutions in rad, each angle wrapped to (-pi, pi], the one with ``q2 >= 0``
        first: ``n = 2`` inside the sub-arm's annulus, ``n = 1`` on its boundary (sub-arm
        stretched or folded), ``n = 0`` when the pose is out of reach (not an error).

        When ``l1 = l2`` and the wrist falls on the base, every ``q1`` is a solution (with
        ``q2 = pi``, ``q3 = phi - q1 - pi``): this one-parameter family is reported by its member
        with ``q1 = 0``, and :func:`wrist_on_base` tells the case apart.

    Raises
    ------
    ValueError
        If a length is not positive and finite, or ``x``, ``y`` or ``phi`` is not finite.

    Examples
    --------
    >>> np.degrees(ik(1, 0.5, 0.25, 1.25, 0.5, 0.0)).round(2).tolist()
    [[0.0, 90.0, -90.0], [53.13, -90.0, 36.87]]
    >>> ik(1, 0.5, 0.25, 3.0, 0.0, 0.0).shape
    (0, 3)
    """
    l1, l2, l3 = link_lengths(l1, l2, l3)
    x, y = finite_scalar("x", x, "m"), finite_scalar("y", y, "m")
    # phi reduced exactly first (phi - q1 - q2 at phi = 1e16 would lose q1 + q2), and the arm
    # brought to size 1 (angles do not depend on the scale; (Ra - r)(Ra + r) would overflow).
    phi = wrap(finite_scalar("phi", phi, "rad"))
    l1, l2, l3, x, y = _scaled(l1, l2, l3, x, y)
    wx, wy, r, tol = wrist_point(l1, l2, l3, x, y, phi)
    ra, Ra = abs(l1 - l2), l1 + l2
    if r > Ra + tol or r < ra - tol:
        return np.empty((0, 3))
    if r <= tol and ra <= tol:  # wrist on the base (l1 = l2): any q1, report q1 = 0
        q = np.array([[0.0, np.pi, phi - np.pi]])
        return wrap(q)
    heading = np.arctan2(wy, wx)
    if r >= Ra - tol:  # sub-arm stretched
        q1, q2 = np.array([heading]), np.zeros(1)
    elif r <= ra + tol:  # sub-arm folded: the wrist is on link 1's side if l1 > l2
        q1, q2 = np.array([heading if l1 > l2 else heading + np.pi]), np.array([np.pi])
    else:
        half_q2 = np.arctan(np.sqrt((Ra - r) * (Ra + r) / ((r - ra) * (r + ra))))
        half_a = np.arctan(np.sqrt((r + l2 - l1) * (Ra - r) / ((r + l1 - l2) * (r + Ra))))
        q2 = 2 * half_q2 * np.array([1.0, -1.0])
        q1 = heading - 2 * half_a * np.array([1.0, -1.0])
    solutions = np.stack([q1, q2, phi - q1 - q2], axis=-1)
    return wrap(solutions)
