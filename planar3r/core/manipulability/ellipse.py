"""The velocity manipulability ellipse ``{J qd : |qd| <= 1}``: its semi-axes and their
directions, and how round it is -- the condition number and the isotropy of ``J``."""

from __future__ import annotations

import numpy as np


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


def condition_number(J) -> np.ndarray:
    """The condition number ``kappa = sigma_max / sigma_min`` of the Jacobians ``J``: how much
    more the tip can move in its easiest direction than in its hardest, for the same joint speed.

    ``kappa >= 1``; ``1`` for an isotropic ``J`` (its ellipse a circle), ``inf`` at a
    singularity (``sigma_min = 0``). Unlike ``H = sigma_1 sigma_2`` it has no unit and does not
    change when the arm is scaled. (For a Jacobian whose rows have different units, such as the
    pose Jacobian's m/rad and rad/rad, it depends on the unit chosen for length.)

    Parameters
    ----------
    J : array_like, shape (..., m, n)
        Jacobians.

    Returns
    -------
    ndarray, shape (...)

    Examples
    --------
    >>> condition_number([[1.0, 0.0, 0.0], [0.0, 0.5, 0.0]]).item()
    2.0
    >>> condition_number([[0.0, 0.0, 0.0], [1.75, 0.75, 0.25]]).item()    # stretched arm
    inf
    """
    S = np.linalg.svd(np.asarray(J, dtype=float), compute_uv=False)
    largest, smallest = S[..., 0], S[..., -1]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(smallest > 0, largest / np.where(smallest > 0, smallest, 1.0), np.inf)


def isotropy(J) -> np.ndarray:
    """The isotropy ``sigma_min / sigma_max`` of the Jacobians ``J`` (the inverse of the
    :func:`condition_number`): ``1`` when the velocity ellipse is a circle, ``0`` when it is a
    segment (a singularity), the ratio of its semi-axes in between.

    Parameters
    ----------
    J : array_like, shape (..., m, n)
        Jacobians, not all zero.

    Returns
    -------
    ndarray, shape (...)
        In [0, 1].

    Examples
    --------
    >>> isotropy([[1.0, 0.0, 0.0], [0.0, 0.5, 0.0]]).item()
    0.5
    >>> isotropy([[0.0, 0.0, 0.0], [1.75, 0.75, 0.25]]).item()
    0.0
    """
    S = np.linalg.svd(np.asarray(J, dtype=float), compute_uv=False)
    return S[..., -1] / S[..., 0]
