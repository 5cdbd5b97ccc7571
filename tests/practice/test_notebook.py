"""Practice notebooks executed for real (nbclient, a real kernel; and nbval in a subprocess), as
``planar3r practice`` writes them: as written they print only "not answered yet"; filled with the
answers of ``planar3r practice --key`` every line is a ✓; each answer perturbed in turn turns
that line, and only that line, into a ✗ whose hint holds no correct value."""

from __future__ import annotations

import copy
import json
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient
from support import pace
from support.practice_truth import NAMES, answer_names, check_lines, fill, leaks, perturbations

from planar3r.exam.variant import draw_variant

#: The variant whose notebook is perturbed answer by answer (a disk and an annulus in its
#: secondary workspace, no hole in its primary one), and others filled with their key.
SEED = 2027
MORE_SEEDS = (7, 31)


def planar3r(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    result = subprocess.run([sys.executable, "-m", "planar3r", *args], capture_output=True,
                            text=True, timeout=pace.seconds(120), cwd=cwd)
    assert result.returncode == 0, result.stderr
    return result


def write(seed: int, folder: Path):
    planar3r("practice", "--seed", str(seed), "--out", str(folder))
    path = folder / f"practice-{seed}.ipynb"
    return path, nbformat.read(path, as_version=4)


def key(seed: int) -> dict:
    return json.loads(planar3r("practice", "--seed", str(seed), "--key").stdout)


def execute(nb, folder: Path):
    """Run every cell top to bottom in a fresh kernel (a cell's error fails the test)."""
    nb = copy.deepcopy(nb)
    NotebookClient(nb, kernel_name="python3", timeout=int(pace.seconds(120)),
                   resources={"metadata": {"path": str(folder)}}).execute()
    return nb


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    folder = tmp_path_factory.mktemp("practice")
    return {seed: write(seed, folder) for seed in (SEED, *MORE_SEEDS)}, folder


def test_the_notebook_is_tidy_statement_then_questions_with_answer_and_check_cells(written):
    notebooks, _ = written
    _, nb = notebooks[SEED]
    variant = planar3r("variant", "--seed", str(SEED)).stdout
    assert nb.cells[0].source.startswith(f"# Practice exam — planar 3R arm, variant {SEED}\n")
    assert "How to use it" in nb.cells[0].source
    statement = next(c.source for c in nb.cells if c.id == "statement")
    for line in variant.splitlines():  # the statement that `planar3r variant` prints
        assert (line if not line.startswith("#") else "#" + line) in statement.splitlines()
    headings = [c.source.splitlines()[0] for c in nb.cells
                if c.cell_type == "markdown" and c.source.startswith("### Question")]
    assert [h.split(" — ")[0] for h in headings] == [f"### Question {k}" for k in range(1, 6)]
    named = []
    for k, cell in enumerate(nb.cells):
        if "answer" in cell.metadata.get("tags", []):
            names = answer_names(cell.source)
            assert nb.cells[k - 1].source.startswith("### Question"), "an answer after a question"
            after = nb.cells[k + 1]
            assert after.cell_type == "code" and after.source.startswith("check(")
            assert all(f"{n}={n}" in after.source for n in names)
            assert len(after.source.splitlines()) == 1  # a check cell is one short line
            named += names
    assert named == list(NAMES)
    table = next(c.source for c in nb.cells if c.id == "answers")
    for name, unit in zip(NAMES, ["m", "m", "m", "deg", "m²", "deg", "s", "deg"], strict=True):
        assert f"| `{name}` |" in table and f"| {unit} |" in table
    assert "a disk is (0, hi), empty is []" in table
    nbformat.validate(nb)


def test_the_same_seed_writes_the_same_file(written, tmp_path):
    notebooks, _ = written
    path, _ = notebooks[SEED]
    again, _ = write(SEED, tmp_path)
    assert again.read_bytes() == path.read_bytes()


def test_as_written_the_notebook_runs_and_prints_only_not_answered_yet(written):
    notebooks, folder = written
    _, nb = notebooks[SEED]
    lines = check_lines(execute(nb, folder))
    assert lines == {name: f"… {name} not answered yet" for name in NAMES}


@pytest.mark.parametrize("seed", (SEED, *MORE_SEEDS))
def test_filled_with_the_keys_answers_every_line_is_right(written, seed):
    notebooks, folder = written
    _, nb = notebooks[seed]
    nb = copy.deepcopy(nb)
    fill(nb, key(seed))
    lines = check_lines(execute(nb, folder))
    assert sorted(lines) == sorted(NAMES)
    assert all(line.startswith(f"✓ {name} ") for name, line in lines.items()), lines


@pytest.mark.slow
def test_each_answer_perturbed_in_turn_is_wrong_on_its_line_only_without_the_answer(written):
    notebooks, folder = written
    _, nb = notebooks[SEED]
    answers = key(SEED)
    cases = perturbations(answers, draw_variant(SEED))

    def run(case: str) -> dict[str, str]:
        name, value = cases[case]
        filled = copy.deepcopy(nb)
        fill(filled, {**answers, name: value})
        return check_lines(execute(filled, folder))

    with ThreadPoolExecutor(max_workers=2) as pool:
        results = dict(zip(cases, pool.map(run, cases), strict=True))
    for case, lines in results.items():
        name = cases[case][0]
        assert sorted(lines) == sorted(NAMES), case
        assert lines[name].startswith(f"✗ {name} "), (case, lines[name])
        assert not leaks(lines[name], name, answers), (case, lines[name])
        others = {n: line for n, line in lines.items() if n != name}
        assert all(line.startswith(f"✓ {n} ") for n, line in others.items()), (case, others)


def test_a_practice_notebook_runs_under_nbval(written, tmp_path):
    notebooks, _ = written
    path, nb = notebooks[MORE_SEEDS[0]]
    filled = copy.deepcopy(nb)
    fill(filled, {"r1": 0.0, "T": "not yet"})  # a right answer and a wrong kind run cleanly too
    target = tmp_path / path.name
    nbformat.write(filled, target)
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env", "-p",
         "no:cacheprovider", "-q", str(target)],
        capture_output=True, text=True, timeout=pace.seconds(300), cwd=tmp_path)
    assert result.returncode == 0, result.stdout + result.stderr
    assert f"{len([c for c in nb.cells if c.cell_type == 'code'])} passed" in result.stdout


#: An inline code span of a notebook's text that is something to run (a call, an import, a
#: command line), not a name or a symbol.
COMMAND = re.compile(r"planar3r |^!|^%|^make |^python|^jupyter|\bimport\b|\w\(")


def commands(nb) -> list[str]:
    return [span for cell in nb.cells if cell.cell_type == "markdown"
            for span in re.findall(r"`([^`\n]+)`", cell.source) if COMMAND.search(span)]


def test_every_command_the_notebook_tells_a_student_to_run_works_as_written(written, tmp_path):
    # from the notebook's own folder, in a kernel started without the project's environment
    # on its PATH (JupyterLab opened by make practice, or by a hub, activates nothing)
    notebooks, _ = written
    path, nb = notebooks[SEED]
    folder = tmp_path / "student"
    folder.mkdir()
    (folder / path.name).write_bytes(path.read_bytes())
    told = commands(nb)
    assert told, "the notebook names the way to its worked solution"
    clean = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "LANG": "C.UTF-8"}
    setup = next(c for c in nb.cells if c.id == "setup")
    cells = [copy.deepcopy(setup)]
    for k, command in enumerate(told):
        python = re.search(r"\bimport\b|\w\(", command) and not command.startswith(("!", "%"))
        if not python:  # a command line: run where the student is, with nothing activated
            result = subprocess.run(command, shell=True, cwd=folder, env=clean, text=True,
                                    capture_output=True, timeout=pace.seconds(120))
            assert result.returncode == 0, (command, result.stderr)
            continue
        cells.append(nbformat.v4.new_code_cell(command, id=f"told-{k}"))
    run = nbformat.v4.new_notebook(cells=cells, metadata=nb.metadata)
    NotebookClient(run, kernel_name="python3", timeout=int(pace.seconds(120)),
                   resources={"metadata": {"path": str(folder)}}).execute(env=clean)
    shown = [o for cell in run.cells[1:] for o in cell.outputs]
    solution = planar3r("practice", "--seed", str(SEED), "--key", "--markdown").stdout
    assert any(o.get("data", {}).get("text/markdown") == solution for o in shown), shown


def test_a_class_notebook_names_no_way_to_its_key(tmp_path):
    from planar3r.practice import practice_notebook

    nb = practice_notebook(draw_variant(SEED), None, "s001")
    assert not commands(nb)
    assert "worked_solution" not in json.dumps(nb)
