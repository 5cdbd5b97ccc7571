"""The machine's speed: the exam's double loop in Python, timed, against the reference machine.

The baseline ``b`` is the exam's Matlab program written literally in Python, as a student would
(two ``for`` loops over the 315 x 315 grid's indices, ``math.sin`` at every point): pure
interpreter work, the same code on every machine. On the reference machine (the README's table
of 2026-12-15: an Intel Xeon, 2 cores, Python 3.11) it took :data:`REFERENCE_MS`. A machine's
**factor** is its baseline over that figure: 2.0 means that here the same Python runs half as
fast (a slower CPU, or a busy one).

Both the benchmark (every timing row is also given as a multiple of ``b``, and the budgets are
judged on that multiple) and the tests (every deadline is stretched by the factor, see
``tests/support/pace.py``) measure it once, at their start, with :func:`measure`.

Nothing here imports planar3r: the baseline must not change when the package does.
"""

from __future__ import annotations

import math
import os
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

import numpy as np

#: The baseline on the reference machine, in ms (the README's table of 2026-12-15, median of 5).
REFERENCE_MS = 74.2
REFERENCE_MACHINE = "the README's table of 2026-12-15 (Intel Xeon, 2 cores, Python 3.11)"
#: The exam's grid step, in rad: 315 points from -pi to pi.
STEP = 0.02
#: The exam's link lengths, in m.
LENGTHS = (1.0, 0.5, 0.25)


def exam_axis(step: float = STEP) -> np.ndarray:
    """The exam's grid axis ``-pi, -pi + step, ...`` up to ``pi`` (rad), 315 points."""
    q = np.arange(-np.pi, np.pi + step / 2, step)
    return q[q <= np.pi + 1e-12]


def literal_double_loop(l1: float, l2: float, l3: float, q2: np.ndarray, q3: np.ndarray):
    """The exam's Matlab double loop, line by line, in Python: ``H`` in m², shape
    ``(len(q2), len(q3))``.

    >>> q = exam_axis()
    >>> literal_double_loop(*LENGTHS, q, q).shape
    (315, 315)
    """
    H = np.zeros((len(q2), len(q3)))
    for J in range(len(q2)):
        for K in range(len(q3)):
            H[J, K] = math.sqrt((l1 * (l2 * math.sin(q2[J]) + l3 * math.sin(q2[J] + q3[K]))) ** 2
                                + (l3 * (l1 * math.sin(q2[J] + q3[K]) + l2 * math.sin(q3[K]))) ** 2
                                + (l2 * l3 * math.sin(q3[K])) ** 2)
    return H


def time_loop_ms(_: object = None) -> tuple[float, float]:
    """Wall and CPU time, in ms, of one :func:`literal_double_loop` on the exam's grid."""
    q = exam_axis()
    start, start_cpu = time.perf_counter(), time.process_time()
    literal_double_loop(*LENGTHS, q, q)
    return 1e3 * (time.perf_counter() - start), 1e3 * (time.process_time() - start_cpu)


@dataclass(frozen=True)
class Baseline:
    """The baseline measured here: ``alone`` (ms, one loop after the other in this process) and
    ``together`` (ms, one loop on every usable core at once: what a machine shared with other
    jobs leaves to a test that runs a server, a kernel and a browser side by side)."""

    alone: tuple[float, ...]
    cpu: tuple[float, ...]
    together: tuple[float, ...] = ()
    cores: int = 1

    @property
    def ms(self) -> float:
        """The baseline ``b``: the median of the loops timed alone, in ms."""
        return float(np.median(self.alone))

    @property
    def together_ms(self) -> float:
        return float(np.median(self.together)) if self.together else float("nan")

    @property
    def factor(self) -> float:
        """``b`` over :data:`REFERENCE_MS` (more than 1: slower than the reference machine)."""
        return self.ms / REFERENCE_MS

    @property
    def busy_factor(self) -> float:
        """The larger of the factors alone and on every core at once, at least 1: how much
        longer than on the reference machine anything here may take."""
        together = self.together_ms / REFERENCE_MS if self.together else 0.0
        return max(1.0, self.factor, together)

    def describe(self) -> str:
        text = (f"the exam's double loop in Python took b = {self.ms:.1f} ms (median of "
                f"{len(self.alone)})")
        if self.together:
            text += f", {self.together_ms:.1f} ms with one on each of {self.cores} cores at once"
        return text + f", against {REFERENCE_MS} ms on {REFERENCE_MACHINE}"


def usable_cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else \
        (os.cpu_count() or 1)


def measure(repeats: int = 5, warmup: int = 1, together: bool = False) -> Baseline:
    """Time the double loop ``repeats`` times after ``warmup`` untimed runs; with ``together``,
    also one loop on every usable core at once (``repeats`` rounds, in worker processes)."""
    for _ in range(warmup):
        time_loop_ms()
    timed = [time_loop_ms() for _ in range(repeats)]
    cores = usable_cores()
    rounds: list[float] = []
    if together and cores > 1:
        try:
            with ProcessPoolExecutor(cores) as pool:
                list(pool.map(time_loop_ms, range(cores)))  # warm the workers up
                for _ in range(repeats):
                    rounds.append(max(w for w, _ in pool.map(time_loop_ms, range(cores))))
        except (OSError, RuntimeError):  # no processes allowed here: alone only
            rounds = []
    return Baseline(tuple(w for w, _ in timed), tuple(c for _, c in timed), tuple(rounds), cores)
