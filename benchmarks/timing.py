"""What one row of the benchmark table holds, how it is measured and how it is printed.

Every timing row is also given as a multiple of the run's baseline ``b`` (the exam's double loop
in Python, measured first, see :mod:`benchmarks.baseline`), and a budget is judged on that
multiple: a budget of 30 ms, set on the reference machine where ``b`` was 74.2 ms, is 0.404 b,
so a machine twice as slow (``b`` = 148 ms) meets it at 60 ms. Tables from slow and fast machines
then agree on what is within budget.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from .baseline import REFERENCE_MS

#: A time unit's size in ms: the rows in these units are compared with the baseline.
MS_PER = {"ns": 1e-6, "µs": 1e-3, "ms": 1.0, "s": 1e3}


@dataclass(frozen=True)
class Budget:
    """A limit from the issue: ``value`` in the row's unit, ``at_most`` (``<=``) or at least,
    on the row's ``statistic``: ``'median'`` or ``'p90'`` (the 90th percentile).

    For a time (a row in ms, s, ns) the value is the issue's figure on the reference machine,
    where the baseline took :data:`~benchmarks.baseline.REFERENCE_MS`: the budget is
    ``value / REFERENCE_MS`` times the baseline, and is judged on that ratio."""

    value: float
    at_most: bool = True
    statistic: str = "median"

    def holds(self, value: float) -> bool:
        return value <= self.value if self.at_most else value >= self.value

    def ratio(self, unit: str) -> float | None:
        """The budget as a multiple of the baseline (None for a row that is not a time)."""
        return self.value * MS_PER[unit] / REFERENCE_MS if unit in MS_PER else None

    def __str__(self) -> str:
        return f"{'≤' if self.at_most else '≥'} {_number(self.value)}"

    def describe(self, unit: str) -> str:
        """E.g. ``'≤ 1.35 b (p90; 100 ms at b = 74.2 ms)'``, or ``'≥ 100 × '`` for a row that
        is not a time."""
        where = "" if self.statistic == "median" else f"{self.statistic}; "
        ratio = self.ratio(unit)
        if ratio is None:
            return f"{self} {unit}" + (f" ({self.statistic})" if where else "")
        sign = "≤" if self.at_most else "≥"
        return (f"{sign} {_number(ratio)} b ({where}{sign} {_number(self.value)} {unit} at "
                f"b = {REFERENCE_MS} ms)")


@dataclass(frozen=True)
class EveryGroup:
    """Limits from the issue on the median **and** the 90th percentile of every group of a row's
    samples (a browser row's presses, slider by slider), in the row's unit on the reference
    machine, judged, like :class:`Budget`, on their multiples of the baseline."""

    median: float
    p90: float
    group: str = "slider"
    at_most: bool = True

    def ratio(self, unit: str) -> float | None:
        """The p90 limit as a multiple of the baseline (None for a row that is not a time)."""
        return self.p90 * MS_PER[unit] / REFERENCE_MS if unit in MS_PER else None

    def holds(self, groups, unit: str, baseline_ms: float) -> bool:
        """Whether every group's median and p90, as times on the reference machine (scaled by
        its baseline over this run's ``baseline_ms``), are within the limits."""
        scale = REFERENCE_MS / baseline_ms
        return all(float(np.median(g)) * scale <= self.median
                   and float(np.percentile(g, 90)) * scale <= self.p90
                   for g in groups.values() if len(g))

    def describe(self, unit: str) -> str:
        median, p90 = (v * MS_PER[unit] / REFERENCE_MS for v in (self.median, self.p90))
        return (f"every {self.group}: median ≤ {_number(median)} b, p90 ≤ {_number(p90)} b "
                f"(≤ {_number(self.median)} and {_number(self.p90)} {unit} at b = "
                f"{REFERENCE_MS} ms)")


@dataclass(frozen=True)
class Row:
    """One measured quantity: its samples (all taken in this run), unit and optional budget.

    ``cpu`` holds the process's CPU time for the same samples, where it was measured: on a
    machine busy with other work the wall time grows, the CPU time much less. ``note`` is
    printed in the last column: what the number includes, or why it is missing.
    """

    name: str
    samples: Sequence[float]
    unit: str
    budget: Budget | EveryGroup | None = None
    note: str = ""
    cpu: Sequence[float] = ()
    #: The samples by group (a browser row's presses by slider), for an :class:`EveryGroup`.
    groups: dict[str, Sequence[float]] | None = None

    @property
    def median(self) -> float:
        return float(np.median(self.samples)) if len(self.samples) else float("nan")

    @property
    def p90(self) -> float:
        """The 90th percentile of the samples."""
        return float(np.percentile(self.samples, 90)) if len(self.samples) else float("nan")

    @property
    def worst(self) -> float:
        """The largest sample (the smallest for an at-least budget)."""
        if not len(self.samples):
            return float("nan")
        return float(min(self.samples) if self.budget and not self.budget.at_most
                     else max(self.samples))

    def spread(self) -> str:
        """The interquartile range p25–p75 (min–max below 4 samples)."""
        if not len(self.samples):
            return "—"
        if len(self.samples) < 4:
            low, high = min(self.samples), max(self.samples)
        else:
            low, high = np.percentile(self.samples, [25, 75])
        return f"{_number(low)}–{_number(high)}"

    def ratio(self, value: float, baseline_ms: float) -> float | None:
        """``value`` (in the row's unit) as a multiple of the baseline; None if not a time."""
        return value * MS_PER[self.unit] / baseline_ms if self.unit in MS_PER else None

    def within(self, baseline_ms: float = REFERENCE_MS) -> bool | None:
        """Whether the budget holds for its statistic, on the ratio to ``baseline_ms`` (the
        run's baseline) for a time; ``None`` without a budget."""
        if self.budget is None or not len(self.samples):
            return None
        if isinstance(self.budget, EveryGroup):
            return self.budget.holds(self.groups or {"all": self.samples}, self.unit,
                                     baseline_ms)
        value = self.p90 if self.budget.statistic == "p90" else self.median
        ratio, limit = self.ratio(value, baseline_ms), self.budget.ratio(self.unit)
        if ratio is None or limit is None:
            return self.budget.holds(value)
        return ratio <= limit if self.budget.at_most else ratio >= limit

    def cells(self, baseline_ms: float = REFERENCE_MS) -> list[str]:
        budget = self.budget.describe(self.unit) if self.budget else "—"
        if not len(self.samples):
            return [self.name, "—", "—", "—", "—", "—", "0", "—", budget, "—", self.note]
        within = {None: "—", True: "yes", False: "**no**"}[self.within(baseline_ms)]
        cpu = f"{_number(float(np.median(self.cpu)))} {self.unit}" if len(self.cpu) else "—"
        ratios = [self.ratio(v, baseline_ms) for v in (self.median, self.p90)]
        multiple = "—" if ratios[0] is None else "; ".join(f"{_number(r)} b" for r in ratios)
        return [self.name, f"{_number(self.median)} {self.unit}", f"{self.spread()} {self.unit}",
                f"{_number(self.p90)} {self.unit}", f"{_number(self.worst)} {self.unit}", cpu,
                str(len(self.samples)), multiple, budget, within, self.note]


HEADER = ["row", "median", "spread (p25–p75)", "p90", "worst", "CPU time (median)", "n",
          "× baseline b (median; p90)", "budget", "within budget", "includes / note"]


def markdown_table(rows: Sequence[Row], baseline_ms: float = REFERENCE_MS) -> str:
    """The rows as a GitHub Markdown table, every time also as a multiple of ``baseline_ms``
    (the run's baseline), on which the budgets are judged."""
    lines = ["| " + " | ".join(HEADER) + " |",
             "|" + "|".join(["---", "--:", "--:", "--:", "--:", "--:", "--:", "--:", "--:",
                             ":-:", "---"]) + "|"]
    lines += ["| " + " | ".join(row.cells(baseline_ms)) + " |" for row in rows]
    return "\n".join(lines)


def repeat(function: Callable[[], object], n: int,
           warmup: int = 1) -> tuple[list[float], list[float]]:
    """Wall and CPU times in ms of ``n`` calls of ``function`` after ``warmup`` untimed ones."""
    for _ in range(warmup):
        function()
    wall, cpu = [], []
    for _ in range(n):
        start, start_cpu = time.perf_counter(), time.process_time()
        function()
        wall.append(1e3 * (time.perf_counter() - start))
        cpu.append(1e3 * (time.process_time() - start_cpu))
    return wall, cpu


def _number(x: float) -> str:
    """Three significant digits, without scientific notation for the table's usual range."""
    if x != x:  # nan
        return "—"
    if abs(x) >= 100:
        return f"{x:,.0f}"
    if abs(x) >= 10:
        return f"{x:.1f}"
    if abs(x) >= 1:
        return f"{x:.2f}"
    return f"{x:.3g}"
