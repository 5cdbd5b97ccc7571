"""The benchmark (``make bench``) runs and prints its whole table; it asserts nothing about time,
and neither does this test."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest
from support import pace

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_quick_benchmark_prints_a_markdown_row_for_every_measurement():
    # One display scale, make present's (1.5), not the default two: the slider rows at a
    # second scale are the same code measuring the same steps, at twice the cost.
    result = subprocess.run([sys.executable, "-m", "benchmarks", "--quick", "--scales", "1.5"],
                            cwd=ROOT, capture_output=True, text=True,
                            timeout=pace.seconds(600))
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "- CPU: " in out and "- BLAS: " in out and "- Python " in out
    assert "| row | median | spread (p25–p75) |" in out
    rows = [line for line in out.splitlines() if line.startswith("| ") and "---" not in line]
    names = " ".join(line.split(" | ")[0] for line in rows)
    for expected in ["double loop", "manipulability_grid`, 315", "manipulability_grid`, 1000",
                     "speed-up", "per grid point, 1000"]:
        assert expected in names
    # the machine measured first (its factor in the header, the baseline the first row) and
    # again last (the second row); every timing row also as a multiple of the smaller of the
    # two, on which the budgets are judged
    factor = re.search(r"^- machine factor: \*\*(\d+\.\d+)\*\* \(the baseline b, .*took "
                       r"b = (\d+\.\d) ms", out, re.M)
    assert factor, out
    first = float(factor.group(2))
    assert float(factor.group(1)) == pytest.approx(first / 74.2, abs=0.01)
    header = rows[0].strip("| ").split(" | ")
    column = {name: k for k, name in enumerate(header)}
    table = [line.strip("| ").split(" | ") for line in rows[1:]]
    assert table[0][0].startswith("machine: baseline b")
    assert table[1][0] == "machine: baseline b again, measured last"
    last = float(table[1][column["median"]].removesuffix(" ms").replace(",", ""))
    b = float(re.search(r"b as judged: the smaller of the two, (\d+\.\d) ms",
                        table[1][column["includes / note"]]).group(1))
    assert b == pytest.approx(min(first, last), rel=0.01)
    for cells in table:
        median, unit = cells[column["median"]].rsplit(" ", 1)
        multiple = cells[column["× baseline b (median; p90)"]]
        if unit in ("ms", "s"):
            value = float(median.replace(",", "")) * (1000 if unit == "s" else 1)
            assert float(multiple.split(" b;")[0]) == pytest.approx(value / b, rel=0.02), cells
    loop_1000 = next(c for c in table if c[0].endswith("manipulability_grid`, 1000 × 1000"))
    assert loop_1000[column["budget"]] == "≤ 0.135 b (≤ 10.0 ms at b = 74.2 ms)"
    ratio = float(loop_1000[column["× baseline b (median; p90)"]].split(" b;")[0])
    assert loop_1000[column["within budget"]] == ("yes" if ratio <= 10.0 / 74.2 else "**no**")
    for notebook, kind in [("01", "link lengths"), ("02", "pose"), ("03", "pose"),
                           ("03", "link lengths"), ("04", "bounds")]:
        assert any(line.startswith(f"| {notebook} ") and f": {kind} (" in line
                   and "SCALE 1.5" in line for line in rows), \
            f"no row for the {kind} sliders of notebook {notebook} at SCALE 1.5"
    measured = [line for line in rows[1:] if " | — | — | — | 0 | " not in line]
    assert len(measured) == len(rows) - 1, "a row was not measured"
    assert result.stderr == "", result.stderr


@pytest.mark.slow
@pytest.mark.browser
def test_quick_present_benchmark_times_a_page_of_make_present_warm_and_cold():
    from support.browser import chromium_or_skip

    chromium_or_skip()
    result = subprocess.run([sys.executable, "-m", "benchmarks", "--quick", "--only", "present"],
                            cwd=ROOT, capture_output=True, text=True, timeout=pace.seconds(900))
    assert result.returncode == 0, result.stderr
    rows = {line.split(" | ")[0].removeprefix("| "): line.split(" | ")
            for line in result.stdout.splitlines() if line.startswith("| time to interactive")}
    for name in ["`make present NB=01`: cold start to `present: ready`",
                 "`make present NB=01`: warm server",
                 "`make present NB=01 POOL=0`: a kernel per page"]:
        cells = rows.get(f"time to interactive, {name}")
        assert cells, f"no row {name!r}:\n{result.stdout}"
        assert cells[1].endswith(" s") and float(cells[1].removesuffix(" s")) > 0, cells
    assert "≤ 27.0 b (≤ 2.00 s at b = 74.2 ms)" in \
        rows["time to interactive, `make present NB=01`: warm server"][8]
    assert "≤ 135 b (≤ 10.0 s at b = 74.2 ms)" in \
        rows["time to interactive, `make present NB=01`: cold start to `present: ready`"][8]
