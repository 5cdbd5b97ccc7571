"""Rows 1: H on the exam's grid and on larger ones, against the exam's double loop in Python.

The baseline is the exam's Matlab program written literally in Python, as a student would: two
``for`` loops over the grid's indices and ``math.sin`` for every point (and ``sin(q2 + q3)``
twice, as in the exam): :func:`benchmarks.baseline.literal_double_loop`, the same that measures
the machine first. ``planar3r.manipulability_grid`` computes the same grid from the sines
and cosines of its two 1-D axes. Both are timed in the same run, interleaved, and their ratio is
taken repeat by repeat.
"""

from __future__ import annotations

import math

import numpy as np

from planar3r import Planar3R, exam
from planar3r.core.manipulability import manipulability_grid

from .baseline import literal_double_loop
from .timing import Budget, Row, repeat

#: The exam's grid step (rad) and the steps that give 1000 x 1000 and 2000 x 2000 grids.
STEPS = {315: exam.GRID_STEP, 1000: 2 * math.pi / 999, 2000: 2 * math.pi / 1999}


def naive_numpy(l1: float, l2: float, l3: float, Q2: np.ndarray, Q3: np.ndarray) -> np.ndarray:
    """Eq. (1) as a student writes it in numpy, on the full arrays of ``np.meshgrid``."""
    s2, s3, s23 = np.sin(Q2), np.sin(Q3), np.sin(Q2 + Q3)
    return np.sqrt((l1 * (l2 * s2 + l3 * s23)) ** 2 + (l3 * (l1 * s23 + l2 * s3)) ** 2
                   + (l2 * l3 * s3) ** 2)


def meshgrid_rows(n: int, repeats: int) -> list[Row]:
    """``Planar3R.manipulability(Q2, Q3)`` on a full ``n x n`` meshgrid beside the naive numpy
    eq. (1) on the same arrays, interleaved call by call, and their ratio call by call."""
    l1, l2, l3 = exam.LENGTHS
    arm = Planar3R(l1, l2, l3)
    Q2, Q3 = np.meshgrid(*[np.linspace(-math.pi, math.pi, n)] * 2, indexing="ij")
    if not np.allclose(arm.manipulability(Q2, Q3), naive_numpy(l1, l2, l3, Q2, Q3),
                       rtol=1e-12, atol=1e-15):
        raise RuntimeError("naive numpy and Planar3R.manipulability disagree on the meshgrid")
    ours, naive, ratios = ([], []), ([], []), []
    for _ in range(repeats):
        for (wall, cpu), f in ((ours, lambda: arm.manipulability(Q2, Q3)),
                               (naive, lambda: naive_numpy(l1, l2, l3, Q2, Q3))):
            w, c = repeat(f, 1, warmup=0)
            wall += w
            cpu += c
        ratios.append(ours[0][-1] / naive[0][-1])
    where = f"full `np.meshgrid` arrays, {n} × {n}"
    return [Row(f"H, `Planar3R.manipulability(Q2, Q3)`, {where}", ours[0], "ms",
                note="angle checks included", cpu=ours[1]),
            Row(f"H, naive numpy eq. (1) on the same {where}", naive[0], "ms",
                note="3 `np.sin` per point, no checks", cpu=naive[1]),
            Row(f"H, Planar3R / naive numpy on the meshgrid, {n} × {n}", ratios, "×",
                Budget(1.0), note="call by call, interleaved, same run")]


def rows(quick: bool = False) -> list[Row]:
    """The H rows: the loop and planar3r on 315^2, their ratio, planar3r on 1000^2 and 2000^2
    (not in ``quick`` mode), and the cost per grid point of each."""
    l1, l2, l3 = exam.LENGTHS
    sizes = [315, 1000] if quick else [315, 1000, 2000]
    repeats = {315: 7 if quick else 41, 1000: 7 if quick else 41, 2000: 15}
    loops = 1 if quick else 5

    q, H = manipulability_grid(l1, l2, l3, STEPS[315])
    if not np.allclose(literal_double_loop(l1, l2, l3, q, q), H, rtol=1e-12, atol=1e-15):
        raise RuntimeError("the literal double loop and planar3r disagree: nothing to compare")

    # The ratio, repeat by repeat: one loop, then planar3r's median of a few calls.
    loop_ms, loop_cpu, ratios, ratios_cpu = [], [], [], []
    for _ in range(loops):
        wall, cpu = repeat(lambda: literal_double_loop(l1, l2, l3, q, q), 1, warmup=0)
        fast, fast_cpu = repeat(lambda: manipulability_grid(l1, l2, l3, STEPS[315]), 5)
        loop_ms += wall
        loop_cpu += cpu
        ratios.append(wall[0] / float(np.median(fast)))
        ratios_cpu.append(cpu[0] / max(float(np.median(fast_cpu)), 1e-3))

    out = [Row("H, exam's double loop in Python (`math.sin`), 315 × 315", loop_ms, "ms",
               note="the baseline a student would write", cpu=loop_cpu)]
    per_point = []
    for n in sizes:
        wall, cpu = repeat(lambda n=n: manipulability_grid(l1, l2, l3, STEPS[n]), repeats[n])
        assert manipulability_grid(l1, l2, l3, STEPS[n])[1].shape == (n, n)
        budget = Budget(10.0) if n == 1000 else None
        out.append(Row(f"H, `planar3r.manipulability_grid`, {n} × {n}", wall, "ms", budget,
                       note="float64, axis included", cpu=cpu))
        per_point.append(Row(f"H per grid point, {n} × {n}", [1e6 * t / n**2 for t in wall],
                             "ns", note="flat as the grid grows",
                             cpu=[1e6 * t / n**2 for t in cpu]))
        if n == 315:
            out.append(Row("H, speed-up of planar3r over the double loop, 315 × 315", ratios,
                           "×", Budget(100.0, at_most=False),
                           note="loop / planar3r, repeat by repeat, same run", cpu=ratios_cpu))
    for n in sizes[:2]:
        out += meshgrid_rows(n, 7 if quick else 21)
    return out + per_point
