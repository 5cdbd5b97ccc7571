"""Every notebook in notebooks/ is re-executed by the test command, and is committed executed."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def test_every_notebook_is_part_of_the_nbval_run():
    # Collect as the README's test command does (same configuration), without running.
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:randomly"],
        cwd=ROOT, capture_output=True, text=True, timeout=300,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    collected = {line.split("::")[0] for line in result.stdout.splitlines() if "::" in line}
    assert NOTEBOOKS, "no notebooks found in notebooks/"
    missing = [nb.name for nb in NOTEBOOKS if f"notebooks/{nb.name}" not in collected]
    assert not missing, f"notebooks not collected by nbval: {missing}"


def test_notebooks_are_numbered_and_committed_with_outputs_in_order():
    for path in NOTEBOOKS:
        assert path.name[:3].rstrip("_").isdigit(), f"{path.name} is not named NN_topic.ipynb"
        nb = json.loads(path.read_text())
        code = [c for c in nb["cells"] if c["cell_type"] == "code" and "".join(c["source"]).strip()]
        counts = [c["execution_count"] for c in code]
        assert None not in counts, f"{path.name} has cells that were not executed"
        assert counts == list(range(1, len(code) + 1)), f"{path.name} not run top to bottom"
        for cell in code:
            for output in cell["outputs"]:
                assert output["output_type"] != "error", f"{path.name} has an error output"
                assert output.get("name") != "stderr", f"{path.name} has a warning or stderr"
        assert path.stat().st_size < 3_000_000, f"{path.name} is larger than 3 MB"


def test_nbval_compares_the_headline_answers_of_every_notebook():
    for path in NOTEBOOKS:
        nb = json.loads(path.read_text())
        checked = [c for c in nb["cells"]
                   if c["cell_type"] == "code" and "# NBVAL_CHECK_OUTPUT" in "".join(c["source"])]
        assert checked, f"{path.name} marks no cell for nbval to compare"
        assert all(c["outputs"] for c in checked), f"{path.name}: a checked cell has no output"
