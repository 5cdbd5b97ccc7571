"""Row 3: the wall time of re-executing every notebook through nbval, as CI does.

``python -m pytest notebooks -q -p no:randomly`` in a subprocess, with the project's pytest
configuration (``--nbval-lax --nbval-current-env``): kernel start-up, every cell, and the
comparison of the checked outputs, for all notebooks in one run.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

from .timing import Budget, Row

ROOT = Path(__file__).resolve().parents[1]


def rows(repeats: int = 1) -> list[Row]:
    notebooks = sorted((ROOT / "notebooks").glob("*.ipynb"))
    name = f"nbval: all {len(notebooks)} notebooks re-executed"
    if not notebooks:
        return [Row(name, [], "s", Budget(60.0), note="no notebooks yet")]
    samples, note = [], "subprocess `pytest notebooks`, kernel start-up included"
    for _ in range(repeats):
        start = time.perf_counter()
        result = subprocess.run([sys.executable, "-m", "pytest", "notebooks", "-q",
                                 "-p", "no:randomly"],
                                cwd=ROOT, capture_output=True, text=True)
        samples.append(time.perf_counter() - start)
        if result.returncode != 0:
            last = (result.stdout.strip().splitlines() or ["?"])[-1]
            note = f"**nbval failed** (exit {result.returncode}: {last})"
    return [Row(name, samples, "s", Budget(60.0), note=note)]
