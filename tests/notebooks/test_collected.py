"""Every notebook in notebooks/ is re-executed by the test command, and is committed executed."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from support import pace

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def collected_as_configured(config) -> list[str] | None:
    """The node ids this run collected (the root conftest records them), when it collected
    what the configuration names -- its testpaths, as the README's test command does -- and
    nothing else; None when it was asked for other paths."""
    asked = sorted(os.path.relpath(os.path.abspath(a.split("::")[0]), ROOT) for a in config.args)
    if asked != sorted(config.getini("testpaths")):
        return None
    return getattr(config, "planar3r_collected", None)


def test_every_notebook_is_part_of_the_nbval_run(request):
    # Collect as the README's test command does (same configuration), without running: the
    # collection's notebooks, and the exercises' (notebooks/exercises/, their solutions/). A
    # run of that command (make test) has just done so: its own collection is read; any other
    # run collects in a pytest of its own.
    ids = collected_as_configured(request.config)
    if ids is None:
        result = subprocess.run(
            [sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:randomly"],
            cwd=ROOT, capture_output=True, text=True, timeout=pace.seconds(300),
        )
        assert result.returncode == 0, result.stdout + result.stderr
        ids = [line for line in result.stdout.splitlines() if "::" in line]
    collected = {nodeid.split("::")[0] for nodeid in ids}
    assert NOTEBOOKS, "no notebooks found in notebooks/"
    # every notebook of the tree, but JupyterLab's checkpoints (``.ipynb_checkpoints/``, which
    # a saved notebook leaves beside it: copies, git-ignored, not the collection's)
    everything = sorted(nb for nb in (ROOT / "notebooks").rglob("*.ipynb")
                        if ".ipynb_checkpoints" not in nb.parts)
    assert len(everything) >= 3 * len(NOTEBOOKS), "the exercises and their solutions are missing"
    missing = [nb.relative_to(ROOT).as_posix() for nb in everything
               if nb.relative_to(ROOT).as_posix() not in collected]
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


#: The cell tag that makes nbval compare a cell's outputs under --nbval-lax (invisible when the
#: notebook is rendered, unlike the comment ``# NBVAL_CHECK_OUTPUT``).
CHECK_TAG = "nbval-check-output"


def code_cells(path: Path) -> list[dict]:
    nb = json.loads(path.read_text())
    return [c for c in nb["cells"] if c["cell_type"] == "code" and "".join(c["source"]).strip()]


def test_nbval_compares_the_headline_answers_of_every_notebook_through_a_cell_tag():
    for path in NOTEBOOKS:
        checked = [c for c in code_cells(path) if CHECK_TAG in c["metadata"].get("tags", [])]
        assert len(checked) >= 5, f"{path.name} marks only {len(checked)} cells for nbval"
        assert all(c["outputs"] for c in checked), f"{path.name}: a checked cell has no output"
        for cell in code_cells(path):
            assert "NBVAL_CHECK_OUTPUT" not in "".join(cell["source"]), \
                f"{path.name}: a cell a student reads still carries the nbval comment"


def test_no_code_cell_a_student_reads_is_longer_than_15_lines():
    for path in NOTEBOOKS:
        for cell in code_cells(path):
            lines = "".join(cell["source"]).strip().count("\n") + 1
            assert lines <= 15, f"{path.name}: a code cell of {lines} lines: {cell['source'][:2]}"


def test_every_worked_answer_is_preceded_by_a_predict_prompt_with_a_collapsed_answer():
    for path in NOTEBOOKS:
        nb = json.loads(path.read_text())
        text = "".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
        assert text.count("**Predict.**") >= 3, f"{path.name} asks too few questions first"
        assert text.count("<details>") >= text.count("**Predict.**"), \
            f"{path.name}: a Predict prompt without a collapsed answer"
        assert "## Question 1 — " in text or "## Question 3 — " in text, \
            f"{path.name}: headings do not name the exam's questions as 'Question N — ...'"
        assert "## Where to read more" in text, f"{path.name} has no references"


@pytest.mark.slow
def test_the_check_tag_makes_nbval_compare_and_a_corrupted_committed_number_fails(tmp_path):
    # A copy of notebook 04 cut to its set-up and its first checked cell (the task's poses):
    # as committed it passes nbval in lax mode; with one digit of the committed output
    # changed, it fails -- so the tag really makes nbval compare, and strictly.
    nb = json.loads((ROOT / "notebooks" / "04_minimum_time_trajectory.ipynb").read_text())
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    checked = next(c for c in code if CHECK_TAG in c["metadata"].get("tags", []))
    nb["cells"] = [code[0], checked]
    for k, cell in enumerate(nb["cells"], start=1):
        cell["execution_count"] = k
    env = dict(os.environ, PLANAR3R_UNDER_TEST="1", MPLBACKEND="Agg")

    def nbval(name: str) -> subprocess.CompletedProcess:
        path = tmp_path / name
        path.write_text(json.dumps(nb))
        return subprocess.run([sys.executable, "-m", "pytest", "--nbval-lax",
                               "--nbval-current-env", "-p", "no:cacheprovider", "-q", str(path)],
                              cwd=tmp_path, env=env, capture_output=True, text=True,
                              timeout=pace.seconds(300))

    intact = nbval("intact.ipynb")
    assert intact.returncode == 0, intact.stdout + intact.stderr
    text = checked["outputs"][0]["data"]["text/plain"]
    joined = "".join(text)
    assert "1.25" in joined, joined
    checked["outputs"][0]["data"]["text/plain"] = joined.replace("1.25", "1.26", 1)
    corrupted = nbval("corrupted.ipynb")
    assert corrupted.returncode != 0, "nbval did not notice a changed number in a checked cell"
    assert "1.26" in corrupted.stdout and "1.25" in corrupted.stdout, corrupted.stdout


def test_every_registered_explorer_is_importable_from_planar3r_explorers_and_is_its_notebooks():
    import planar3r.ui.explorers as explorers
    from planar3r.ui.collection import NOTEBOOKS as REGISTRY

    assert sorted(explorers.__all__) == sorted(n.explorer.split(":")[1] for n in REGISTRY)
    for entry in REGISTRY:
        module, name = entry.explorer.split(":")
        assert getattr(explorers, name) is entry.explorer_class()
        source = (ROOT / "notebooks" / entry.filename).read_text()
        assert f"from planar3r.ui.explorers.{module} import {name}" in source, entry.filename
