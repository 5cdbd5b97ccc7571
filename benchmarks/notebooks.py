"""Row 3: the wall time of re-executing every notebook through nbval, as CI does.

``python -m pytest notebooks -q -p no:randomly`` in a subprocess, with the project's pytest
configuration (``--nbval-lax --nbval-current-env``): kernel start-up, every cell, and the
comparison of the checked outputs, for all notebooks in one run. The CPU time is that of the
subprocess and the kernels it started. Below the total, each notebook's share: the sum of
pytest's durations (set-up, cells, tear-down) of its items.
"""

from __future__ import annotations

import re
import resource
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path

from .timing import Budget, Row

ROOT = Path(__file__).resolve().parents[1]

#: A line of ``pytest --durations=0``: "12.34s call     notebooks/01_x.ipynb::Cell 3".
DURATION = re.compile(r"^\s*([\d.]+)s\s+(?:setup|call|teardown)\s+(notebooks/[^:\s]+)")


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def rows(repeats: int = 1) -> list[Row]:
    # the collection's notebooks, and the exercises' (notebooks/exercises/, their solutions)
    notebooks = sorted(p for p in (ROOT / "notebooks").rglob("*.ipynb")
                       if ".ipynb_checkpoints" not in p.parts)
    name = f"nbval: all {len(notebooks)} notebooks re-executed"
    if not notebooks:
        return [Row(name, [], "s", Budget(60.0), note="no notebooks yet")]
    samples, cpu, note = [], [], "subprocess `pytest notebooks`, kernel start-up included"
    shares: dict[str, list[float]] = defaultdict(list)
    for _ in range(repeats):
        start, start_cpu = time.perf_counter(), _children_cpu()
        result = subprocess.run([sys.executable, "-m", "pytest", "notebooks", "-q",
                                 "-p", "no:randomly", "--durations=0", "--durations-min=0"],
                                cwd=ROOT, capture_output=True, text=True)
        samples.append(time.perf_counter() - start)
        cpu.append(_children_cpu() - start_cpu)
        if result.returncode != 0:
            last = (result.stdout.strip().splitlines() or ["?"])[-1]
            note = f"**nbval failed** (exit {result.returncode}: {last})"
        run: dict[str, float] = defaultdict(float)
        for line in result.stdout.splitlines():
            match = DURATION.match(line)
            if match:
                run[match.group(2)] += float(match.group(1))
        for notebook, seconds in run.items():
            shares[notebook].append(seconds)
    out = [Row(name, samples, "s", Budget(60.0), note=note, cpu=cpu)]
    out += [Row(f"nbval: {Path(nb).relative_to('notebooks')}", seconds, "s",
                note="its items' set-up, cells, tear-down")
            for nb, seconds in sorted(shares.items())]
    return out
