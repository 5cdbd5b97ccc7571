"""How long the tests may wait here: every deadline is a figure for the reference machine
stretched by this machine's factor, measured once per session.

The factor is the benchmark's baseline (``benchmarks/baseline.py``: the exam's double loop in
Python) timed alone and on every core at once, over the reference machine's figure (74.2 ms),
and never less than 1. A machine 3x slower, or one with another CPU-bound job beside the suite
(the loops on every core at once then take longer), gets deadlines 3x longer. A test whose
outcome depends on time says so in its failure message with :func:`describe`.

``PLANAR3R_PACE=<factor>`` sets the factor instead of measuring it (the session exports what it
measured, so that the processes it starts agree with it).

>>> seconds(10.0) >= 10.0
True
"""

from __future__ import annotations

import functools
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ENV = "PLANAR3R_PACE"


@functools.cache
def _measured() -> tuple[float, str]:
    given = os.environ.get(ENV, "").strip()
    if given:
        try:
            factor = float(given)
        except ValueError:
            factor = float("nan")
        if not factor >= 1.0 or factor == float("inf"):
            raise ValueError(f"{ENV} must be a number >= 1 (the machine's slowness against the "
                             f"reference machine), not {given!r}")
        return factor, f"{ENV}={given}"
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    from benchmarks.baseline import measure

    baseline = measure(repeats=5, together=True)
    factor = baseline.busy_factor
    os.environ[ENV] = f"{factor:.3f}"
    return factor, baseline.describe()


def factor() -> float:
    """How many times longer than on the reference machine anything may take here (>= 1)."""
    return _measured()[0]


def seconds(reference: float) -> float:
    """A deadline of ``reference`` s on the reference machine, stretched to this machine."""
    return reference * factor()


def seconds_now(reference: float) -> tuple[float, str]:
    """A deadline of ``reference`` s stretched by the larger of the session's factor and the
    machine's pace measured now (the baseline again, on every core at once: what a test that
    runs beside the rest of the suite meets), and how it was stretched."""
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    from benchmarks.baseline import measure

    now = max(1.0, measure(repeats=3, together=True).busy_factor)
    stretch = max(factor(), now)
    return reference * stretch, f"{describe()}; measured again as the test began: {now:.2f}"


def ms(reference: float) -> int:
    """A deadline of ``reference`` ms on the reference machine, stretched (for Playwright)."""
    return int(round(reference * factor()))


def describe() -> str:
    """E.g. ``'machine factor 1.3 (the exam's double loop ... took b = 97 ms ...)'``."""
    value, how = _measured()
    return f"machine factor {value:.2f} ({how})"
