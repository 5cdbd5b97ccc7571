"""The velocity manipulability ellipse ``{J qd : |qd| <= 1}``: its semi-axes and their
directions."""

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
