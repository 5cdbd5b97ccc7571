"""Independent truth for the tests: the exam's formulas written out again, brute-force
reachability, and the hypothesis strategies shared by the test modules.

Nothing here calls the code under test, so a test comparing against these functions compares two
independent implementations.
"""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

#: Seeds of the numpy generators used by the tests (one per test, so each is reproducible alone).
SEED = 20120111

#: Link lengths, in m, drawn by the property tests: wide enough for every shape of workspace.
length = st.floats(min_value=0.05, max_value=3.0, allow_nan=False, allow_infinity=False)
lengths = st.tuples(length, length, length)

#: Joint angles in rad.
angle = st.floats(min_value=-np.pi, max_value=np.pi, allow_nan=False, allow_infinity=False)
configuration = st.tuples(angle, angle, angle)

#: Link-length triples of every kind the issue names, in m: the exam, equal lengths, a long last
#: link (l3 > l1 + l2), l1 < l2, and the four shapes of the secondary workspace.
NAMED_LENGTHS = {
    "exam": (1.0, 0.5, 0.25),
    "equal": (0.7, 0.7, 0.7),
    "equal-unit": (1.0, 1.0, 1.0),
    "long-last-link": (0.3, 0.4, 1.0),
    "very-long-last-link": (0.1, 0.2, 2.0),
    "l1-shorter-than-l2": (0.5, 1.0, 0.25),
    "long-middle-link": (0.2, 1.5, 0.3),
    "secondary-annulus": (1.0, 0.5, 0.25),
    "secondary-disk": (1.0, 1.0, 0.5),
    "secondary-disk-and-annulus": (1.0, 0.8, 0.5),
    "secondary-empty": (0.5, 0.25, 1.0),
    "secondary-empty-wrist-circle-too-wide": (1.0, 0.2, 0.5),
    "sub-arm-folds-onto-base": (0.6, 0.6, 0.2),
}


def random_lengths(rng: np.random.Generator, n: int, low: float = 0.05, high: float = 3.0):
    """``n`` link-length triples, log-uniform in [low, high] m (all ratios equally likely)."""
    return np.exp(rng.uniform(np.log(low), np.log(high), size=(n, 3)))


def exam_fk(l1, l2, l3, q):
    """The exam's direct kinematics, term by term; ``phi = q1 + q2 + q3`` NOT wrapped."""
    q = np.asarray(q, dtype=float)
    q1, q2, q3 = q[..., 0], q[..., 1], q[..., 2]
    x = l1 * np.cos(q1) + l2 * np.cos(q1 + q2) + l3 * np.cos(q1 + q2 + q3)
    y = l1 * np.sin(q1) + l2 * np.sin(q1 + q2) + l3 * np.sin(q1 + q2 + q3)
    return np.stack([x, y, q1 + q2 + q3], axis=-1)


def exam_jacobian(l1, l2, l3, q):
    """The exam's 2x3 Jacobian, entry by entry, shape (..., 2, 3)."""
    q = np.asarray(q, dtype=float)
    q1, q2, q3 = q[..., 0], q[..., 1], q[..., 2]
    s1, s12, s123 = np.sin(q1), np.sin(q1 + q2), np.sin(q1 + q2 + q3)
    c1, c12, c123 = np.cos(q1), np.cos(q1 + q2), np.cos(q1 + q2 + q3)
    row_x = [-(l1 * s1 + l2 * s12 + l3 * s123), -(l2 * s12 + l3 * s123), -l3 * s123]
    row_y = [l1 * c1 + l2 * c12 + l3 * c123, l2 * c12 + l3 * c123, l3 * c123]
    return np.stack([np.stack(row_x, axis=-1), np.stack(row_y, axis=-1)], axis=-2)


def exam_H(l1, l2, l3, q2, q3):
    """Eq. (1) of the exam as printed, with ``s23 = sin(q2 + q3)``, in m^2."""
    s2, s3, s23 = np.sin(q2), np.sin(q3), np.sin(q2 + q3)
    return np.sqrt((l1 * (l2 * s2 + l3 * s23)) ** 2 + (l3 * (l1 * s23 + l2 * s3)) ** 2
                   + (l2 * l3 * s3) ** 2)


def angle_difference(a, b):
    """``a - b`` reduced to [-pi, pi), elementwise (for comparisons modulo 2 pi)."""
    return np.mod(np.asarray(a) - np.asarray(b) + np.pi, 2 * np.pi) - np.pi


def same_angles(a, b, atol: float) -> bool:
    """Whether two arrays of angles agree modulo 2 pi to ``atol`` rad."""
    return bool(np.all(np.abs(angle_difference(a, b)) <= atol))


def wrist_margin(l1, l2, l3, rho, phi):
    """Signed margin (m) by which the wrist of an end-effector at ``(rho, 0)`` with orientation
    ``phi`` lies inside the two-link annulus ``[|l1 - l2|, l1 + l2]`` (negative: outside).

    ``rho`` and ``phi`` broadcast together.
    """
    wx = rho - l3 * np.cos(phi)
    wy = -l3 * np.sin(phi)
    d = np.hypot(wx, wy)
    return np.minimum(d - abs(l1 - l2), (l1 + l2) - d)


def every_orientation_reachable(l1, l2, l3, rho, n_phi: int = 721):
    """Brute force of the secondary workspace: for each distance in ``rho`` (1-D, m), the smallest
    wrist margin over a fine grid of orientations in [-pi, pi] (``>= 0``: every orientation has
    an inverse-kinematics solution)."""
    phi = np.linspace(-np.pi, np.pi, n_phi)
    return wrist_margin(l1, l2, l3, np.asarray(rho, dtype=float)[:, None], phi[None, :]).min(axis=1)


def runs_of_true(flags) -> list[tuple[int, int]]:
    """Index ranges ``(first, last)`` of the maximal runs of True in a 1-D boolean array."""
    flags = np.asarray(flags, dtype=bool)
    padded = np.concatenate([[False], flags, [False]]).astype(int)
    edges = np.flatnonzero(np.diff(padded))
    return [(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def reach_by_sampling(lengths, n: int = 1500) -> tuple[float, float]:
    """Smallest and largest distance of the tip from the base over a grid of (q2, q3) (``q1``
    only turns the arm): the primary workspace's radii, by brute force."""
    l1, l2, l3 = lengths
    q = np.linspace(-np.pi, np.pi, n)
    q2, q3 = q[:, None], q[None, :]
    x = l1 + l2 * np.cos(q2) + l3 * np.cos(q2 + q3)
    y = l2 * np.sin(q2) + l3 * np.sin(q2 + q3)
    rho = np.hypot(x, y)
    return float(rho.min()), float(rho.max())
