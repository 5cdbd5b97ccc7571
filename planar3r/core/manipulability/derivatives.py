"""The derivatives of ``H^2`` with respect to ``(q2, q3)``, from the minors of eq. (1): one function
for the gradient and the Hessian, used by the maximum and the critical points alike."""

from __future__ import annotations

import numpy as np


def derivatives_of_squared(l1: float, l2: float, l3: float, q2, q3):
    """``H^2``, its gradient and its Hessian with respect to ``(q2, q3)``, from the minors.

    With ``H^2 = m12^2 + m13^2 + m23^2`` (eq. (1)), ``grad H^2 = 2 sum m grad m`` and
    ``hess H^2 = 2 sum (grad m grad m^T + m hess m)``; every derivative of a minor is again a
    short sum of sines and cosines of ``q2``, ``q3`` and ``q2 + q3``.

    Returns ``f`` (shape ``s``, m^4), ``g`` (shape ``s + (2,)``, m^4/rad) and ``h`` (shape
    ``s + (2, 2)``, m^4/rad^2) for ``q2``, ``q3`` of broadcast shape ``s``.

    >>> f, g, h = derivatives_of_squared(1, 0.5, 0.25, 0.0, np.pi / 2)
    >>> round(float(f), 6), g.round(6).tolist()
    (0.21875, [0.25, 0.0])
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
    _, g, h = derivatives_of_squared(l1, l2, l3, q2, q3)
    return g, h
