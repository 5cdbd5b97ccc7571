"""Independent truth for the exercises' tests: whether a student's answer at one input is wrong,
decided from the exam's formulas written out again (:mod:`support.arms`), finite differences,
brute-force loops over grids and over orientations -- never with :mod:`planar3r.exercises` nor
the package functions its checks compare with.

:func:`is_wrong` takes an exercise's name, the arguments of one call and the student's
function, and says whether the function's answer there is wrong (an exception is wrong too).
"""

from __future__ import annotations

import cmath
import math
import warnings

import numpy as np

from support.arms import every_orientation_reachable, exam_fk, exam_H

#: Relative tolerance of the comparisons: looser than the checks' 1e-9 (a counterexample
#: differs by far more), tighter than any slip.
RTOL = 1e-7


def _close(a: float, b: float, scale: float) -> bool:
    return abs(a - b) <= RTOL * max(scale, abs(b))


# -- 01 ----------------------------------------------------------------------------------------
def primary_wrong(args, got) -> bool:
    l1, l2, l3 = args
    L = l1 + l2 + l3
    truth = (max(0.0, 2 * max(l1, l2, l3) - L), L)   # only the longest link leaves a hole
    values = np.asarray(got, dtype=float)
    return values.shape != (2,) or not all(_close(a, b, L) for a, b in zip(values, truth,
                                                                          strict=True))


def secondary_wrong(args, got) -> bool:
    """Wrong when some distance is in the pieces but not reached with every orientation (by
    brute force over the orientations every 5 degrees, 0 and +-pi among them, where the
    wrist's distance from the base is extreme), or the other way round; the distances tried
    are a fine grid, the pieces' ends and midpoints."""
    l1, l2, l3 = args
    L = l1 + l2 + l3
    pieces = np.asarray(got, dtype=float).reshape(-1, 2)
    if len(pieces) and (np.any(pieces[:, 0] > pieces[:, 1]) or np.any(pieces < 0)):
        return True
    order = np.argsort(pieces[:, 0])
    pieces = pieces[order]
    if np.any(pieces[1:, 0] <= pieces[:-1, 1]):       # overlapping or touching: not disjoint
        return True
    rho = np.concatenate([np.linspace(0, L, 701), pieces.ravel(), pieces.mean(axis=1)])
    inside = np.zeros(rho.shape, bool)
    for lo, hi in pieces:
        inside |= (rho >= lo - 1e-12 * L) & (rho <= hi + 1e-12 * L)
    reached = every_orientation_reachable(l1, l2, l3, rho, n_phi=73) >= -1e-12 * L
    return bool(np.any(inside != reached))


# -- 02 ----------------------------------------------------------------------------------------
def finite_difference_jacobian(l1, l2, l3, q, h: float = 1e-6) -> np.ndarray:
    """The 2 x 3 Jacobian of the exam's (x, y) by central differences."""
    q = np.asarray(q, dtype=float)
    columns = []
    for i in range(3):
        e = np.zeros(3)
        e[i] = h
        columns.append((exam_fk(l1, l2, l3, q + e)[:2] - exam_fk(l1, l2, l3, q - e)[:2]) / (2 * h))
    return np.stack(columns, axis=-1)


def jacobian_wrong(args, got) -> bool:
    l1, l2, l3, q = args
    J = np.asarray(got, dtype=float)
    return J.shape != (2, 3) or not np.allclose(J, finite_difference_jacobian(l1, l2, l3, q),
                                                atol=1e-6 * (l1 + l2 + l3))


def det_wrong(args, got) -> bool:
    l1, l2, l3, q2, q3 = args
    J = finite_difference_jacobian(l1, l2, l3, [0.7, q2, q3])   # any q1
    truth = float(np.linalg.det(J @ J.T))
    scale = (l1 * l2 + l1 * l3 + l2 * l3) ** 2
    return not abs(float(got) - truth) <= 1e-6 * scale


def singular_wrong(args, got) -> bool:
    """Wrong unless the pairs are exactly {0, pi}^2, each once modulo 2 pi (the exam's answer:
    every pair listed has H = 0 and every pair with H = 0 is listed)."""
    l1, l2, l3 = args
    pairs = np.asarray(got, dtype=float).reshape(-1, 2)
    keys = {(round(float(np.mod(a, 2 * np.pi)) / np.pi) % 2, round(float(np.mod(b, 2 * np.pi))
                                                                  / np.pi) % 2)
            for a, b in pairs}
    scale = l1 * l2 + l1 * l3 + l2 * l3
    all_zero = all(exam_H(l1, l2, l3, a, b) <= 1e-9 * scale for a, b in pairs)
    return not (all_zero and len(pairs) == 4 and len(keys) == 4)


# -- 03 ----------------------------------------------------------------------------------------
def _best_on(l1, l2, l3, axis2, axis3):
    """The largest of eq. (1) over every point of the grid (all of them evaluated)."""
    return float(exam_H(l1, l2, l3, np.asarray(axis2)[:, None], np.asarray(axis3)[None, :]).max())


def _search_wrong(l1, l2, l3, got, axis2, axis3) -> bool:
    H, q2, q3 = (float(v) for v in got)
    scale = l1 * l2 + l1 * l3 + l2 * l3
    best = _best_on(l1, l2, l3, axis2, axis3)
    on_grid = (np.min(np.abs(axis2 - q2)) <= 1e-9 and np.min(np.abs(axis3 - q3)) <= 1e-9)
    return not (on_grid and _close(H, best, scale)
                and _close(exam_H(l1, l2, l3, q2, q3), best, scale))


def grid_search_wrong(args, got) -> bool:
    l1, l2, l3, step = args
    n = int(math.floor(2 * math.pi / step + 1e-9)) + 1      # -pi + k step <= pi
    axis = np.array([-math.pi + k * step for k in range(n)])
    return _search_wrong(l1, l2, l3, got, axis, axis)


def refine_wrong(args, got) -> bool:
    l1, l2, l3, q2, q3, step = args
    k = np.array([m * step / 10 for m in range(-10, 11)])
    return _search_wrong(l1, l2, l3, got, q2 + k, q3 + k)


# -- 04 ----------------------------------------------------------------------------------------
def exam_min_time(delta: float, V: float, A: float) -> tuple[float, str]:
    """Eqs. (2)-(4) of the exam: cases a, b (to a relative 1e-9), c and d."""
    D = abs(delta)
    if D == 0:
        return 0.0, "d"
    if abs(D / V - V / A) <= 1e-9 * max(D / V, V / A):
        return 2 * V / A, "b"
    if D > V**2 / A:
        return D / V + V / A, "a"
    return 2 * math.sqrt(D / A), "c"


def min_time_wrong(args, got) -> bool:
    T_truth, case = exam_min_time(*args)
    T, letter = got
    return not (abs(float(T) - T_truth) <= max(RTOL * T_truth, 1e-12) and letter == case)


def candidates_wrong(args, got) -> bool:
    start, goals, V, A = args
    truth = []
    for goal in goals:
        delta = [cmath.phase(cmath.exp(1j * (g - s))) for g, s in zip(goal, start, strict=True)]
        truth.append(max(exam_min_time(d, v, a)[0] for d, v, a in zip(delta, V, A, strict=True)))
    times = np.asarray(got, dtype=float)
    return times.shape != (len(truth),) or not all(
        abs(t - e) <= max(RTOL * e, 1e-6) for t, e in zip(times, truth, strict=True))


JUDGES = {"primary_radii": primary_wrong, "secondary_annuli": secondary_wrong,
          "jacobian": jacobian_wrong, "det_JJT": det_wrong, "singular_pairs": singular_wrong,
          "grid_search": grid_search_wrong, "refine": refine_wrong, "min_time": min_time_wrong,
          "candidate_times": candidates_wrong}


def is_wrong(name: str, args, func) -> bool:
    """Whether ``func(*args)`` is a wrong answer to the exercise ``name`` (raising is wrong)."""
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            got = func(*args)
            return bool(JUDGES[name](args, got))
    except Exception:
        return True
