"""What one row of the benchmark table holds, how it is measured and how it is printed."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Budget:
    """A limit from the issue: ``value`` in the row's unit, ``at_most`` (``<=``) or at least,
    on the row's ``statistic``: ``'median'`` or ``'p90'`` (the 90th percentile)."""

    value: float
    at_most: bool = True
    statistic: str = "median"

    def holds(self, value: float) -> bool:
        return value <= self.value if self.at_most else value >= self.value

    def __str__(self) -> str:
        return f"{'≤' if self.at_most else '≥'} {_number(self.value)}"

    def describe(self, unit: str) -> str:
        """E.g. ``'≤ 100 ms (p90)'``."""
        where = "" if self.statistic == "median" else f" ({self.statistic})"
        return f"{self} {unit}{where}"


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
    budget: Budget | None = None
    note: str = ""
    cpu: Sequence[float] = ()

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

    def within(self) -> bool | None:
        """Whether the budget holds for its statistic; ``None`` without a budget."""
        if self.budget is None or not len(self.samples):
            return None
        return self.budget.holds(self.p90 if self.budget.statistic == "p90" else self.median)

    def cells(self) -> list[str]:
        budget = self.budget.describe(self.unit) if self.budget else "—"
        if not len(self.samples):
            return [self.name, "—", "—", "—", "—", "—", "0", budget, "—", self.note]
        within = {None: "—", True: "yes", False: "**no**"}[self.within()]
        cpu = f"{_number(float(np.median(self.cpu)))} {self.unit}" if len(self.cpu) else "—"
        return [self.name, f"{_number(self.median)} {self.unit}", f"{self.spread()} {self.unit}",
                f"{_number(self.p90)} {self.unit}", f"{_number(self.worst)} {self.unit}", cpu,
                str(len(self.samples)), budget, within, self.note]


HEADER = ["row", "median", "spread (p25–p75)", "p90", "worst", "CPU time (median)", "n",
          "budget", "within budget", "includes / note"]


def markdown_table(rows: Sequence[Row]) -> str:
    """The rows as a GitHub Markdown table."""
    lines = ["| " + " | ".join(HEADER) + " |",
             "|" + "|".join(["---", "--:", "--:", "--:", "--:", "--:", "--:", "--:", ":-:",
                             "---"]) + "|"]
    lines += ["| " + " | ".join(row.cells()) + " |" for row in rows]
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
