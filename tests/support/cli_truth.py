"""The exam's formulas written out again for the command line's tests (direct kinematics, eq. (1),
eqs. (2)-(4) in degrees), and brute-force checks of the workspaces' definitions: truth that does
not come from the package."""

from __future__ import annotations

import math

import numpy as np


def wrap_deg(a):
    """Angles in deg to [-180, 180)."""
    return (np.asarray(a, dtype=float) + 180.0) % 360.0 - 180.0


def fk(lengths, q_deg):
    l1, l2, l3 = lengths
    q1, q2, q3 = np.radians(q_deg)
    x = l1 * math.cos(q1) + l2 * math.cos(q1 + q2) + l3 * math.cos(q1 + q2 + q3)
    y = l1 * math.sin(q1) + l2 * math.sin(q1 + q2) + l3 * math.sin(q1 + q2 + q3)
    return x, y, math.degrees(q1 + q2 + q3)


def H(lengths, q2, q3):
    """Eq. (1) of the exam, q2, q3 in rad."""
    l1, l2, l3 = lengths
    s2, s3, s23 = np.sin(q2), np.sin(q3), np.sin(q2 + q3)
    return np.sqrt((l1 * (l2 * s2 + l3 * s23)) ** 2 + (l3 * (l1 * s23 + l2 * s3)) ** 2
                   + (l2 * l3 * s3) ** 2)


def wrist_distance(lengths, pose):
    x, y, phi = pose
    l3 = lengths[2]
    return math.hypot(x - l3 * math.cos(math.radians(phi)), y - l3 * math.sin(math.radians(phi)))


def ik_count(lengths, pose, tol=1e-9):
    """0, 1 or 2: the wrist strictly inside, on, or outside the sub-arm's annulus."""
    l1, l2, _ = lengths
    r = wrist_distance(lengths, pose)
    lo, hi = abs(l1 - l2), l1 + l2
    if r < lo - tol or r > hi + tol:
        return 0
    return 1 if min(abs(r - lo), abs(r - hi)) <= tol else 2


def min_time(delta_deg, V_deg, A_deg):
    """Eqs. (2)-(4): the minimum time (s) and the case of one joint."""
    delta, V, A = abs(math.radians(delta_deg)), math.radians(V_deg), math.radians(A_deg)
    if delta < 1e-9:
        return 0.0, "d"
    if math.isclose(delta, V * V / A, rel_tol=1e-9):
        return 2 * V / A, "b"
    if delta > V * V / A:
        return delta / V + V / A, "a"
    return 2 * math.sqrt(delta / A), "c"


def every_orientation_by_sampling(lengths, rho):
    """For each distance ``rho``: is the point (rho, 0) reached with every orientation? A pose is
    reached iff its wrist is within reach of links 1 and 2; 720 orientations are tried."""
    l1, l2, l3 = lengths
    phi = np.linspace(-np.pi, np.pi, 720, endpoint=False)
    wx = rho[:, None] - l3 * np.cos(phi)[None, :]
    wy = -l3 * np.sin(phi)[None, :]
    w = np.hypot(wx, wy)
    return np.all((w >= abs(l1 - l2)) & (w <= l1 + l2), axis=1)


def in_annuli(annuli, rho):
    inside = np.zeros(rho.shape, dtype=bool)
    for inner, outer in annuli:
        inside |= (rho >= inner) & (rho <= outer)
    return inside


# --- the exam ------------------------------------------------------------------------------
