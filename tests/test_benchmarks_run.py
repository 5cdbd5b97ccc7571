"""The benchmark (``make bench``) runs and prints its whole table; it asserts nothing about time,
and neither does this test."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pace
import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.slow
def test_quick_benchmark_prints_a_markdown_row_for_every_measurement():
    result = subprocess.run([sys.executable, "-m", "benchmarks", "--quick"], cwd=ROOT,
                            capture_output=True, text=True, timeout=pace.seconds(600))
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "- CPU: " in out and "- BLAS: " in out and "- Python " in out
    assert "| row | median | spread (p25–p75) |" in out
    rows = [line for line in out.splitlines() if line.startswith("| ") and "---" not in line]
    names = " ".join(line.split(" | ")[0] for line in rows)
    for expected in ["double loop", "manipulability_grid`, 315", "manipulability_grid`, 1000",
                     "speed-up", "per grid point, 1000"]:
        assert expected in names
    for notebook, kind in [("01", "link lengths"), ("02", "pose"), ("03", "pose"),
                           ("03", "link lengths"), ("04", "bounds")]:
        assert any(line.startswith(f"| {notebook} ") and f": {kind} (" in line for line in rows), \
            f"no row for the {kind} sliders of notebook {notebook}"
    measured = [line for line in rows[1:] if " | — | — | — | 0 | " not in line]
    assert len(measured) == len(rows) - 1, "a row was not measured"
    assert result.stderr == "", result.stderr


@pytest.mark.slow
@pytest.mark.browser
def test_quick_present_benchmark_times_a_page_of_make_present_warm_and_cold():
    from browser.browser_support import chromium_or_skip

    chromium_or_skip()
    result = subprocess.run([sys.executable, "-m", "benchmarks", "--quick", "--only", "present"],
                            cwd=ROOT, capture_output=True, text=True, timeout=pace.seconds(900))
    assert result.returncode == 0, result.stderr
    rows = {line.split(" | ")[0].removeprefix("| "): line.split(" | ")
            for line in result.stdout.splitlines() if line.startswith("| time to interactive")}
    for name in ["`make present NB=01`: cold start", "`make present NB=01`: warm server",
                 "`make present NB=01 POOL=0`: a kernel per page"]:
        cells = rows.get(f"time to interactive, {name}")
        assert cells, f"no row {name!r}:\n{result.stdout}"
        assert cells[1].endswith(" s") and float(cells[1].removesuffix(" s")) > 0, cells
    assert "≤ 2.50 s" in rows["time to interactive, `make present NB=01`: warm server"][7]
