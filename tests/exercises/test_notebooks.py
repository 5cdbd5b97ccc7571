"""The exercise notebooks (notebooks/exercises/) and their solutions (notebooks/exercises/
solutions/): one pair per notebook of the collection, in step with each other; committed
executed (the solutions' checks ✓, the stubs' "not written yet"; nbval collects them all:
tests/notebooks/test_collected.py); executed by make notebooks; the
solutions hidden in app mode; no solution code in a student's notebook; and, in a real kernel, a
student notebook filled with wrong solutions says ✗ with a counterexample at every check."""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient
from nbconvert.preprocessors import TagRemovePreprocessor
from support import pace
from support.wrong_solutions import SOURCES

from planar3r.exercises import EXERCISES

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = ROOT / "notebooks"
EXERCISE_DIR = NOTEBOOKS / "exercises"
SOLUTION_DIR = EXERCISE_DIR / "solutions"
NAMES = sorted(p.name for p in NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))
CHECK_TAG, HIDE_TAG = "nbval-check-output", "hide-in-app"
DEF = re.compile(r"^def (\w+)\(", re.M)
CHECK_CALL = re.compile(r"^check_(\w+)\((\w+)\)$")


def cells(path: Path) -> list[dict]:
    return json.loads(path.read_text())["cells"]


def source(cell: dict) -> str:
    return "".join(cell["source"])


def text_output(cell: dict) -> str:
    return "".join("".join(o.get("text", "")) for o in cell.get("outputs", [])
                   if o["output_type"] == "stream")


def check_cells(path: Path) -> list[dict]:
    return [c for c in cells(path) if c["cell_type"] == "code" and CHECK_CALL.match(source(c))]


def test_there_is_an_exercise_notebook_and_its_solutions_for_every_notebook():
    assert NAMES == sorted(p.name for p in EXERCISE_DIR.glob("*.ipynb"))
    assert NAMES == sorted(p.name for p in SOLUTION_DIR.glob("*.ipynb"))
    assert len(NAMES) == 4


@pytest.mark.parametrize("name", NAMES)
def test_title_links_to_the_notebook_exercised_and_the_solutions_and_every_link_resolves(name):
    for path, expected in ((EXERCISE_DIR / name, {f"../{name}", f"solutions/{name}"}),
                           (SOLUTION_DIR / name, {f"../{name}", f"../../{name}"})):
        title = source(cells(path)[0])
        assert title.startswith("# "), path
        links = set(re.findall(r"\]\(([^)]+)\)", title))
        assert expected <= links, (path, links)
        for cell in cells(path):
            for link in re.findall(r"\]\(([^)#]+)\)", source(cell)):
                if "://" not in link:
                    assert (path.parent / link).exists(), f"{path.name}: broken link {link}"


@pytest.mark.parametrize("name", NAMES)
def test_each_exercise_has_a_heading_hints_in_stages_a_stub_and_a_check(name):
    student = cells(EXERCISE_DIR / name)
    code = [c for c in student if c["cell_type"] == "code"]
    assert "from planar3r.ui.cells import setup\nsetup()" in source(code[0])
    headings = [source(c) for c in student if source(c).startswith("## Exercise ")]
    checks = check_cells(EXERCISE_DIR / name)
    assert len(headings) == len(checks) >= 2
    for k, heading in enumerate(headings, start=1):
        assert heading.startswith(f"## Exercise {k} — ")
    for check in checks:
        function, argument = CHECK_CALL.match(source(check)).groups()
        assert function == argument and function in EXERCISES
        k = student.index(check)
        stub = source(student[k - 1])
        assert DEF.findall(stub) == [function] and "    ...  # your code" in stub
        hints = source(student[k - 2])
        assert hints.count("<details>") >= 2 and "Hint 1 — the idea" in hints
        assert "Hint 2 — the shape" in hints


@pytest.mark.parametrize("name", NAMES)
def test_the_solutions_notebook_is_the_exercise_notebook_with_the_stubs_written_in(name):
    student, solution = cells(EXERCISE_DIR / name), cells(SOLUTION_DIR / name)
    tasks = [source(c) for c in student if c["cell_type"] == "markdown"][2:-1]
    solution_markdown = [source(c) for c in solution if c["cell_type"] == "markdown"]
    for task in tasks:
        assert task in solution_markdown, task[:80]
    assert [source(c) for c in check_cells(EXERCISE_DIR / name)] == [
        source(c) for c in check_cells(SOLUTION_DIR / name)]
    for cell in solution:
        defined = DEF.findall(source(cell))
        if cell["cell_type"] == "code" and defined:
            assert HIDE_TAG in cell["metadata"].get("tags", []), defined


@pytest.mark.parametrize("name", NAMES)
def test_no_solution_code_is_in_the_student_notebook(name):
    body = set()
    for cell in cells(SOLUTION_DIR / name):
        text = source(cell)
        if cell["cell_type"] == "code" and DEF.search(text):
            body |= {line.strip() for line in text.splitlines()
                     if len(line.strip()) >= 12 and not line.strip().startswith(('"""', "def "))}
    student = "\n".join(source(c) for c in cells(EXERCISE_DIR / name))
    leaked = [line for line in body if line in student]
    assert not leaked, leaked


@pytest.mark.parametrize("folder", [EXERCISE_DIR, SOLUTION_DIR])
@pytest.mark.parametrize("name", NAMES)
def test_committed_executed_in_order_the_checks_printing_their_verdict(folder, name):
    path = folder / name
    code = [c for c in cells(path) if c["cell_type"] == "code"]
    assert [c["execution_count"] for c in code] == list(range(1, len(code) + 1))
    for cell in code:
        assert source(cell).count("\n") + 1 <= 15, source(cell)[:60]
        for output in cell["outputs"]:
            assert output["output_type"] != "error" and output.get("name") != "stderr"
    for cell in check_cells(path):
        assert CHECK_TAG in cell["metadata"]["tags"]
        function = CHECK_CALL.match(source(cell)).group(1)
        printed = text_output(cell).strip()
        if folder == SOLUTION_DIR:
            assert printed.startswith(f"✓ {function} agrees with the package on all ")
            assert HIDE_TAG in cell["metadata"]["tags"]
        else:
            assert printed.startswith(f"… {function} not written yet")
        assert "\n" not in printed


def test_voila_hides_the_same_tags_in_the_exercise_folders():
    config = json.loads((NOTEBOOKS / "voila.json").read_text())
    for folder in (EXERCISE_DIR, SOLUTION_DIR):
        assert json.loads((folder / "voila.json").read_text()) == config


@pytest.mark.parametrize("name", NAMES)
def test_in_app_mode_a_solutions_notebook_shows_the_tasks_and_hints_but_no_solution(name):
    config = json.loads((SOLUTION_DIR / "voila.json").read_text())["TagRemovePreprocessor"]
    nb = nbformat.read(SOLUTION_DIR / name, as_version=4)
    shown, _ = TagRemovePreprocessor(enabled=True, **config).preprocess(nb, {})
    code = [c for c in shown.cells if c.cell_type == "code" and c.source.strip()]
    assert [c.source for c in code] == [source(cells(EXERCISE_DIR / name)[2])]  # the set-up
    markdown = "\n".join(c.source for c in shown.cells if c.cell_type == "markdown")
    assert "## Exercise 1 — " in markdown and "Hint 1 — the idea" in markdown
    assert "About this solution" not in markdown


def test_make_notebooks_executes_the_exercises_and_their_solutions_too():
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        import execute_notebooks
    finally:
        sys.path.remove(str(ROOT / "tools"))
    listed = [p.relative_to(ROOT).as_posix() for p in execute_notebooks.notebooks([])]
    assert listed == [f"notebooks/{n}" for n in NAMES] + [
        f"notebooks/exercises/{n}" for n in NAMES] + [
        f"notebooks/exercises/solutions/{n}" for n in NAMES]
    assert [p.name for p in execute_notebooks.notebooks([str(EXERCISE_DIR)])] == NAMES * 2


@pytest.mark.slow
def test_student_notebooks_with_wrong_solutions_say_wrong_in_a_real_kernel(tmp_path):
    # The four exercise notebooks, each stub replaced by a slip (support/wrong_solutions.py),
    # run one after the other in one kernel, as a student runs them.
    filled = nbformat.v4.new_notebook(metadata=nbformat.read(EXERCISE_DIR / NAMES[0],
                                                               as_version=4).metadata)
    for name in NAMES:
        for cell in nbformat.read(EXERCISE_DIR / name, as_version=4).cells:
            defined = DEF.findall(cell.source) if cell.cell_type == "code" else []
            if defined and "...  # your code" in cell.source:
                cell.source = SOURCES[name][defined[0]]
            filled.cells.append(cell)
    NotebookClient(filled, kernel_name="python3", timeout=int(pace.seconds(120)),
                   resources={"metadata": {"path": str(tmp_path)}}).execute()
    wrong = {f: code for sources in SOURCES.values() for f, code in sources.items()}
    seen = set()
    for cell in filled.cells:
        if cell.cell_type != "code":
            continue
        for output in cell.outputs:
            assert output.output_type != "error" and output.get("name") != "stderr", output
        found = CHECK_CALL.match(cell.source)
        if not found:
            continue
        function = found.group(1)
        seen.add(function)
        printed = "".join(o.get("text", "") for o in cell.outputs)
        if "NotImplementedError" in wrong[function]:
            assert printed.strip() == f"… {function} not written yet"
            continue
        assert printed.startswith(f"✗ {function} is not right on "), printed
        assert "The smallest: " in printed and f"\n  Try it: {function}(" in printed
        if function == "min_time":    # an exception: its line in the student's cell
            assert "it raised ValueError: math domain error (line 8 of its cell: " \
                "`return 2 * math.sqrt(delta / A), 'c'`)" in printed, printed
    assert seen == set(EXERCISES)
