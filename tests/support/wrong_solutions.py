"""Typical wrong solutions of the exercises of notebooks/exercises/, as students write them: a
sign, a swapped link, degrees for radians, the wrong case, an off-by-one grid, a missing abs,
and a few more. Each is a function with the exercise's name and signature; :data:`WRONG` maps
a short description of the slip to the exercise's name and the function.

:data:`SOURCES` holds the same slips as the source of a notebook cell (for the test that fills
a student notebook in and runs it in a real kernel).
"""

from __future__ import annotations

import math

import numpy as np


def _H(l1, l2, l3, q2, q3):
    s2, s3, s23 = np.sin(q2), np.sin(q3), np.sin(q2 + q3)
    return np.sqrt((l1 * (l2 * s2 + l3 * s23)) ** 2 + (l3 * (l1 * s23 + l2 * s3)) ** 2
                   + (l2 * l3 * s3) ** 2)


def _tips(l1, l2, l3, q):
    """(x, y) from each joint to the tip, joints 1, 2, 3."""
    a = np.cumsum(q)
    x, y = np.array([l1, l2, l3]) * np.cos(a), np.array([l1, l2, l3]) * np.sin(a)
    return np.cumsum(x[::-1])[::-1], np.cumsum(y[::-1])[::-1]


# -- 01 ----------------------------------------------------------------------------------------
def primary_forgets_the_last_link(l1, l2, l3):
    return max(2 * max(l1, l2, l3) - (l1 + l2 + l3), 0.0), l1 + l2


def primary_assumes_the_first_link_is_longest(l1, l2, l3):
    return max(l1 - l2 - l3, 0.0), l1 + l2 + l3


def primary_without_the_clip_at_zero(l1, l2, l3):
    return 2 * max(l1, l2, l3) - (l1 + l2 + l3), l1 + l2 + l3


def secondary_the_exam_formula(l1, l2, l3):
    return [(l1 - l2 + l3, l1 + l2 - l3)]


def _secondary(l1, l2, l3, ra, keep_thin=True, merge=True):
    Ra = l1 + l2
    pieces = []
    at_least = (lambda a, b: a >= b) if keep_thin else (lambda a, b: a > b)
    if at_least(l3, ra) and at_least(Ra, l3):
        pieces.append((0.0, min(l3 - ra, Ra - l3)))
    if at_least(Ra - l3, l3 + ra):
        pieces.append((l3 + ra, Ra - l3))
    if merge and len(pieces) == 2 and pieces[0][1] >= pieces[1][0]:
        pieces = [(0.0, pieces[1][1])]
    return pieces


def secondary_missing_abs(l1, l2, l3):
    return _secondary(l1, l2, l3, l1 - l2)


def secondary_drops_thin_pieces(l1, l2, l3):
    return _secondary(l1, l2, l3, abs(l1 - l2), keep_thin=False)


def secondary_never_merges(l1, l2, l3):
    return _secondary(l1, l2, l3, abs(l1 - l2), merge=False)


# -- 02 ----------------------------------------------------------------------------------------
def jacobian_first_row_sign(l1, l2, l3, q):
    x, y = _tips(l1, l2, l3, q)
    return np.array([y, x])


def jacobian_degrees_for_radians(l1, l2, l3, q):
    x, y = _tips(l1, l2, l3, np.radians(q))
    return np.array([-y, x])


def jacobian_swapped_links(l1, l2, l3, q):
    x, y = _tips(l1, l3, l2, q)
    return np.array([-y, x])


def jacobian_transposed(l1, l2, l3, q):
    x, y = _tips(l1, l2, l3, q)
    return np.array([-y, x]).T


def jacobian_divides_by_an_angle(l1, l2, l3, q):
    x, y = _tips(l1, l2, l3, q)
    return np.array([-y, x]) * q[1] / q[1]          # NaN at a straight joint (0 / 0)


def jacobian_raises(l1, l2, l3, q):
    q1, q2 = q                                      # ValueError: three angles, not two
    return np.zeros((2, 3))


def det_returns_H(l1, l2, l3, q2, q3):
    return float(_H(l1, l2, l3, q2, q3))


def det_sign_inside_a_minor(l1, l2, l3, q2, q3):
    s2, s3, s23 = np.sin(q2), np.sin(q3), np.sin(q2 + q3)
    return float((l1 * (l2 * s2 - l3 * s23)) ** 2 + (l3 * (l1 * s23 + l2 * s3)) ** 2
                 + (l2 * l3 * s3) ** 2)


def singular_a_pair_missing(l1, l2, l3):
    return [(0.0, 0.0), (0.0, np.pi), (np.pi, 0.0)]


def singular_both_signs_of_pi(l1, l2, l3):
    return [(a, b) for a in (0.0, np.pi, -np.pi) for b in (0.0, np.pi)]


def singular_in_degrees(l1, l2, l3):
    return [(a, b) for a in (0.0, 180.0) for b in (0.0, 180.0)]


# -- 03 ----------------------------------------------------------------------------------------
def _best(l1, l2, l3, a2, a3):
    H = _H(l1, l2, l3, a2[:, None], a3[None, :])
    i, j = np.unravel_index(np.argmax(H), H.shape)
    return float(H[i, j]), float(a2[i]), float(a3[j])


def grid_off_by_one(l1, l2, l3, step):
    q = np.linspace(-np.pi, np.pi, int(round(2 * np.pi / step)))   # one point short: a wrong step
    return _best(l1, l2, l3, q, q)


def grid_degrees_out(l1, l2, l3, step):
    q = np.arange(-np.pi, np.pi + step / 2, step)
    H, q2, q3 = _best(l1, l2, l3, q[q <= np.pi + 1e-12], q[q <= np.pi + 1e-12])
    return H, math.degrees(q2), math.degrees(q3)


def grid_swaps_q2_and_q3(l1, l2, l3, step):
    q = np.arange(-np.pi, np.pi + step / 2, step)
    H, q2, q3 = _best(l1, l2, l3, q[q <= np.pi + 1e-12], q[q <= np.pi + 1e-12])
    return H, q3, q2


def grid_returns_H_squared(l1, l2, l3, step):
    q = np.arange(-np.pi, np.pi + step / 2, step)
    H, q2, q3 = _best(l1, l2, l3, q[q <= np.pi + 1e-12], q[q <= np.pi + 1e-12])
    return H**2, q2, q3


def refine_off_by_one(l1, l2, l3, q2, q3, step):
    k = np.arange(-10, 10) * (step / 10)          # stops one short of +step
    return _best(l1, l2, l3, q2 + k, q3 + k)


def refine_step_not_divided(l1, l2, l3, q2, q3, step):
    k = np.arange(-10, 11) * step
    return _best(l1, l2, l3, q2 + k, q3 + k)


# -- 04 ----------------------------------------------------------------------------------------
def min_time_missing_abs(delta, V, A):
    if delta == 0:
        return 0.0, "d"
    if math.isclose(delta / V, V / A, rel_tol=1e-9):
        return 2 * V / A, "b"
    if delta > V * V / A:
        return delta / V + V / A, "a"
    return 2 * math.sqrt(delta / A), "c"


def min_time_the_wrong_case(delta, V, A):
    D = abs(delta)
    if D == 0:
        return 0.0, "d"
    if math.isclose(D / V, V / A, rel_tol=1e-9):
        return 2 * V / A, "b"
    if D > V * V / A:
        return D / V + V / A, "c"                  # the letters of a and c swapped
    return 2 * math.sqrt(D / A), "a"


def min_time_exact_tie(delta, V, A):
    D = abs(delta)
    if D == 0:
        return 0.0, "d"
    if D == V**2 / A:                              # round-off misses the tie
        return 2 * V / A, "b"
    if D > V**2 / A:
        return D / V + V / A, "a"
    return 2 * math.sqrt(D / A), "c"


def min_time_displacement_in_degrees(delta, V, A):
    # (degrees for all three would cancel out: T = D/V + V/A does not change with the unit)
    return min_time_the_right_way(math.radians(delta), V, A)


def min_time_the_right_way(delta, V, A):
    D = abs(delta)
    if D == 0:
        return 0.0, "d"
    if math.isclose(D / V, V / A, rel_tol=1e-9):
        return 2 * V / A, "b"
    if D > V * V / A:
        return D / V + V / A, "a"
    return 2 * math.sqrt(D / A), "c"


def candidates_without_the_shorter_way(q_start, goals, V, A):
    return [max(min_time_the_right_way(g - s, v, a)[0]
                for g, s, v, a in zip(goal, q_start, V, A, strict=True)) for goal in goals]


def candidates_add_the_joints_times(q_start, goals, V, A):
    times = []
    for goal in goals:
        delta = (np.asarray(goal) - np.asarray(q_start) + np.pi) % (2 * np.pi) - np.pi
        times.append(sum(min_time_the_right_way(d, v, a)[0]
                         for d, v, a in zip(delta, V, A, strict=True)))
    return times


def candidates_with_a_missing_abs(q_start, goals, V, A):
    times = []
    for goal in goals:
        delta = (np.asarray(goal) - np.asarray(q_start) + np.pi) % (2 * np.pi) - np.pi
        times.append(max(min_time_missing_abs(d, v, a)[0]
                         for d, v, a in zip(delta, V, A, strict=True)))
    return times


#: slip -> (exercise name, function)
WRONG = {
    "R1 forgets the last link": ("primary_radii", primary_forgets_the_last_link),
    "r1 assumes the first link is the longest (a swapped link)":
        ("primary_radii", primary_assumes_the_first_link_is_longest),
    "r1 not clipped at zero": ("primary_radii", primary_without_the_clip_at_zero),
    "the exam's formula for every arm": ("secondary_annuli", secondary_the_exam_formula),
    "a missing abs in |l1 - l2|": ("secondary_annuli", secondary_missing_abs),
    "thin pieces dropped": ("secondary_annuli", secondary_drops_thin_pieces),
    "touching pieces not merged": ("secondary_annuli", secondary_never_merges),
    "a sign: the first row": ("jacobian", jacobian_first_row_sign),
    "degrees for radians": ("jacobian", jacobian_degrees_for_radians),
    "a swapped link": ("jacobian", jacobian_swapped_links),
    "transposed": ("jacobian", jacobian_transposed),
    "NaN at a straight joint": ("jacobian", jacobian_divides_by_an_angle),
    "an exception: q unpacked into two": ("jacobian", jacobian_raises),
    "H for det(J J^T)": ("det_JJT", det_returns_H),
    "a sign inside a minor": ("det_JJT", det_sign_inside_a_minor),
    "a singular pair missing": ("singular_pairs", singular_a_pair_missing),
    "-pi and pi both listed": ("singular_pairs", singular_both_signs_of_pi),
    "pairs in degrees": ("singular_pairs", singular_in_degrees),
    "an off-by-one grid": ("grid_search", grid_off_by_one),
    "the point in degrees": ("grid_search", grid_degrees_out),
    "q2 and q3 swapped": ("grid_search", grid_swaps_q2_and_q3),
    "H squared": ("grid_search", grid_returns_H_squared),
    "an off-by-one finer grid": ("refine", refine_off_by_one),
    "the step not divided by ten": ("refine", refine_step_not_divided),
    "a missing abs": ("min_time", min_time_missing_abs),
    "the wrong case": ("min_time", min_time_the_wrong_case),
    "an exact test for the tie": ("min_time", min_time_exact_tie),
    "the displacement read as degrees": ("min_time", min_time_displacement_in_degrees),
    "not the shorter way round": ("candidate_times", candidates_without_the_shorter_way),
    "the joints' times added": ("candidate_times", candidates_add_the_joints_times),
    "a missing abs in its min_time": ("candidate_times", candidates_with_a_missing_abs),
}

#: notebook -> {function name: source of its cell} with one slip each, for a real kernel.
SOURCES = {
    "01_workspaces.ipynb": {
        "primary_radii": "def primary_radii(l1, l2, l3):\n    return max(l1 - l2 - l3, 0.0), "
                         "l1 + l2 + l3",
        "secondary_annuli": "def secondary_annuli(l1, l2, l3):\n"
                            "    return [(l1 - l2 + l3, l1 + l2 - l3)]",
    },
    "02_singularities.ipynb": {
        "jacobian": "def jacobian(l1, l2, l3, q):\n    a = np.cumsum(np.radians(q))\n"
                    "    x = np.array([l1, l2, l3]) * np.cos(a)\n"
                    "    y = np.array([l1, l2, l3]) * np.sin(a)\n"
                    "    x, y = np.cumsum(x[::-1])[::-1], np.cumsum(y[::-1])[::-1]\n"
                    "    return np.array([-y, x])",
        "det_JJT": "def det_JJT(l1, l2, l3, q2, q3):\n    return 1 / np.sin(q2)",
        "singular_pairs": "def singular_pairs(l1, l2, l3):\n"
                          "    return [(0, 0), (0, np.pi), (np.pi, 0)]",
    },
    "03_manipulability_surface.ipynb": {
        "grid_search": "def grid_search(l1, l2, l3, step):\n"
                       "    q = np.linspace(-np.pi, np.pi, int(round(2 * np.pi / step)))\n"
                       "    s2, s3 = np.sin(q)[:, None], np.sin(q)[None, :]\n"
                       "    s23 = np.sin(q[:, None] + q[None, :])\n"
                       "    H = np.sqrt((l1 * (l2 * s2 + l3 * s23))**2 + (l3 * (l1 * s23 + l2 * "
                       "s3))**2 + (l2 * l3 * s3)**2)\n"
                       "    i, j = np.unravel_index(np.argmax(H), H.shape)\n"
                       "    return H[i, j], q[i], q[j]",
        "refine": "def refine(l1, l2, l3, q2, q3, step):\n    raise NotImplementedError",
    },
    "04_minimum_time_trajectory.ipynb": {
        "min_time": "def min_time(delta, V, A):\n    if delta == 0:\n        return 0.0, 'd'\n"
                    "    if math.isclose(delta / V, V / A, rel_tol=1e-9):\n"
                    "        return 2 * V / A, 'b'\n"
                    "    if delta > V * V / A:\n        return delta / V + V / A, 'a'\n"
                    "    return 2 * math.sqrt(delta / A), 'c'",
        "candidate_times": "def candidate_times(q_start, goals, V, A):\n"
                           "    return [max(min_time(g - s, v, a)[0] for g, s, v, a in "
                           "zip(goal, q_start, V, A)) for goal in goals]",
    },
}
