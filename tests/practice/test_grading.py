"""``planar3r practice grade DIR``: a class graded end to end (``--roster``, notebooks filled in
and handed back, ``grade``), run as an instructor runs it, and handed-in notebooks that try to
run code, are broken, blank, foreign or huge -- never run, always a row."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient
from support.practice_truth import NAMES, fill, perturbations

from planar3r.exam import ExamData
from planar3r.practice.evaluating import UnreadableError, evaluate
from planar3r.practice.reading import answers_in_source, read_notebook

COLUMNS = ["id", *NAMES, "score", "of", "problem", "saved", "late",
           "H_expression", "profiles", "uniqueness", "override"]


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "planar3r", *args], capture_output=True,
                          text=True, timeout=300)


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def key_rows(folder: Path) -> dict[str, dict]:
    return {r["id"]: r for r in read_csv(folder / "key.csv")}


def answers_of(row: dict) -> dict:
    return {n: json.loads(row[n]) for n in NAMES}


def hand_in(folder: Path, student: str, edit) -> None:
    """The student's notebook as handed back: ``edit(nb)`` changes it in place."""
    path = folder / f"{student}.ipynb"
    nb = nbformat.read(path, as_version=4)
    edit(nb)
    nbformat.write(nb, path)


def answer_cells(nb):
    return [c for c in nb.cells if "answer" in c.metadata.get("tags", [])]


IDS = [f"s{k:03d}" for k in range(1, 9)]


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """A class of eight, each handing back something else, graded once."""
    base = tmp_path_factory.mktemp("class")
    roster = base / "class.csv"
    roster.write_text("student_id\n" + "\n".join(IDS) + "\n")
    folder = base / "class"
    written = run("practice", "--roster", str(roster), "--out", str(folder))
    assert written.returncode == 0, written.stderr
    keys = key_rows(folder)
    marker = base / "pwned.txt"

    # s001: every answer right, written as the key has it
    hand_in(folder, "s001", lambda nb: fill(nb, answers_of(keys["s001"])))

    # s002: right answers written as a student writes them (arithmetic, math functions)
    def by_hand(nb):
        k = answers_of(keys["s002"])
        fill(nb, k)
        cells = answer_cells(nb)
        cells[0].source = (f"r1 = {k['r1']!r} * 1  # m\nR1 = {k['R1'] / 2!r} + "
                           f"{k['R1'] / 2!r}")
        cells[3].source = (f"H_max = round({k['H_max']!r}, 3)\n"
                           f"q_max = (np.degrees(np.radians({k['q_max'][0]!r})), "
                           f"math.degrees({__import__('math').radians(k['q_max'][1])!r}))")
    hand_in(folder, "s002", by_hand)

    # s003: answer cells that try to run code; the file they would create never appears
    def attack(nb):
        k = answers_of(keys["s003"])
        fill(nb, k)
        cells = answer_cells(nb)
        cells[0].source = (f"r1 = open({str(marker)!r}, 'w').write('x')\n"
                           f"R1 = __import__('os').system('touch {marker}')")
        cells[1].source = f"import os\nsecondary = os.system('touch {marker}')"
        cells[2].source = f"singular = (lambda: open({str(marker)!r}, 'w'))()"
        cells[3].source = f"H_max = exec(\"open({str(marker)!r}, 'w')\")\nq_max = {k['q_max']!r}"
    hand_in(folder, "s003", attack)

    # s004: a broken (truncated) notebook
    path = folder / "s004.ipynb"
    path.write_text(path.read_text()[:500])
    # s005: blank, as handed out
    # s006: a wrong answer per question, with hints; and its q_goal computed by its own code,
    # run by the student, so only the check cell's recorded value tells it
    data = ExamData.from_dict(json.loads(keys["s006"]["exam"]))
    wrong = perturbations(answers_of(keys["s006"]), data)

    def with_code(nb):
        k = answers_of(keys["s006"])
        fill(nb, {**k, "R1": wrong["R1 +10 %"][1], "T": wrong["T +10 %"][1]})
        cells = answer_cells(nb)
        q_goal = k["q_goal"]
        cells[-1].source = (f"def my_goal():\n    return {q_goal!r}\n\nT = {wrong['T +10 %'][1]!r}"
                            f"\nq_goal = my_goal()")
        NotebookClient(nb, timeout=300, kernel_name="python3").execute()
        assert not marker.exists()
    hand_in(folder, "s006", with_code)
    # s007: a notebook of another kind (a foreign one): no answer cell
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("1 + 1")]),
                   folder / "s007.ipynb")
    # s008: not handed back at all
    (folder / "s008.ipynb").unlink()
    # someone not in the key
    nbformat.write(nbformat.v4.new_notebook(), folder / "intruder.ipynb")

    result = run("practice", "grade", str(folder))
    return folder, result, marker, keys


def test_the_class_is_graded_into_grades_csv_with_the_columns_of_the_issue(graded):
    folder, result, _, _ = graded
    assert result.returncode == 1, result.stderr  # some notebooks could not be read
    assert "Traceback" not in result.stderr
    rows = read_csv(folder / "grades.csv")
    assert list(rows[0]) == COLUMNS
    assert [r["id"] for r in rows] == IDS
    for row in rows:
        assert {row[n] for n in NAMES} <= {"right", "wrong", "missing", "unreadable"}
        assert row["score"] == str(sum(row[n] == "right" for n in NAMES))
        assert row["of"] == str(len(NAMES))


def test_right_answers_in_any_written_form_are_right(graded):
    folder, _, _, _ = graded
    rows = {r["id"]: r for r in read_csv(folder / "grades.csv")}
    for student in ("s001", "s002"):
        assert [rows[student][n] for n in NAMES] == ["right"] * 8, rows[student]
        assert rows[student]["problem"] == ""


def test_answer_cells_that_try_to_run_code_are_unreadable_and_nothing_runs(graded):
    folder, _, marker, _ = graded
    row = {r["id"]: r for r in read_csv(folder / "grades.csv")}["s003"]
    assert not marker.exists()
    assert [row[n] for n in ("r1", "R1", "secondary", "singular", "H_max")] == \
        ["unreadable"] * 5
    assert row["q_max"] == "right" and row["T"] == "right"
    for words in ("r1: calls open", "R1: calls", "secondary: calls os.system",
                  "singular: calls", "H_max: calls exec"):
        assert words in row["problem"], row["problem"]


def test_a_broken_foreign_or_missing_notebook_is_a_row_with_its_problem(graded):
    folder, result, _, _ = graded
    rows = {r["id"]: r for r in read_csv(folder / "grades.csv")}
    assert [rows["s004"][n] for n in NAMES] == ["unreadable"] * 8
    assert "broken or truncated" in rows["s004"]["problem"]
    assert [rows["s005"][n] for n in NAMES] == ["missing"] * 8 and rows["s005"]["problem"] == ""
    assert [rows["s007"][n] for n in NAMES] == ["unreadable"] * 8
    assert "not a practice notebook" in rows["s007"]["problem"]
    assert [rows["s008"][n] for n in NAMES] == ["missing"] * 8
    assert "no notebook" in rows["s008"]["problem"]
    assert "intruder" in result.stderr and "not in the key" in result.stderr
    assert "intruder" not in (folder / "grades.csv").read_text()


def test_a_value_the_grader_cannot_compute_is_taken_from_the_check_cells_record(graded):
    folder, _, _, _ = graded
    row = {r["id"]: r for r in read_csv(folder / "grades.csv")}["s006"]
    assert row["q_goal"] == "right", row  # my_goal() was not run: its recorded value
    assert row["R1"] == "wrong" and row["T"] == "wrong"
    assert row["score"] == "6"


def test_the_summary_is_printed_and_written_beside_grades_csv_with_a_chart(graded):
    folder, result, _, _ = graded
    markdown = (folder / "grades.md").read_text()
    # over the seven handed in (s008 is not): r1: s001, s002, s006; q_goal: those and s003
    # (whose last cell was left alone)
    assert "Graded 7 of 8 notebooks" in markdown and "Not handed in (1): s008." in markdown
    assert "| `r1` | 3 of 7 |" in markdown and "| `q_goal` | 4 of 7 |" in markdown
    assert "| `R1` | 2 of 7 | 1 |" in markdown
    # scores handed in: s001 8, s002 8, s003 3, s004 0, s005 0, s006 6, s007 0
    assert ("mean 3.6, median 3, lowest 0, highest 8, standard deviation 3.46"
            in markdown), markdown
    assert "Most common hints" in markdown and "takes it farthest" in markdown
    assert "![Share of the class right per answer](grades.png)" in markdown
    assert (folder / "grades.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for line in ("| `r1` | 3 of 7 |", "Most common hints", "intruder"):
        assert line in result.stdout


def test_grading_again_elsewhere_with_out_gives_the_same_grades(graded, tmp_path):
    folder, _, _, _ = graded
    out = tmp_path / "marks.csv"
    result = run("practice", "grade", str(folder), "--out", str(out))
    assert result.returncode == 1
    assert out.read_text() == (folder / "grades.csv").read_text()
    assert (tmp_path / "marks.md").exists() and (tmp_path / "marks.png").exists()


def test_a_class_all_read_exits_0(tmp_path):
    roster = tmp_path / "class.csv"
    roster.write_text("a1\na2\n")
    assert run("practice", "--roster", str(roster), "--out", str(tmp_path / "c")).returncode == 0
    result = run("practice", "grade", str(tmp_path / "c"))
    assert result.returncode == 0, result.stderr
    assert [r["score"] for r in read_csv(tmp_path / "c" / "grades.csv")] == ["0", "0"]


@pytest.mark.parametrize("args, words", [
    (["nowhere"], ["is not a folder"]),
    ([""], ["empty string"]),
    (["{empty}"], ["key.csv not found"]),
    (["{empty}", "--out", ""], ["--out", "empty string"]),
])
def test_bad_grade_input_is_one_line_and_exit_status_2(args, words, tmp_path):
    args = [a.replace("{empty}", str(tmp_path)) for a in args]
    result = run("practice", "grade", *args)
    assert result.returncode == 2, result
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("planar3r practice grade: error: "), lines
    assert all(w in lines[0] for w in words), lines[0]


# --- reading, in-process ----------------------------------------------------------------------


@pytest.mark.parametrize("source, value", [
    ("1 + 0.5 + 0.25", 1.75),
    ("round(1.5012, 3)", 1.501),
    ("np.degrees(1.2)", 68.75493541569878),
    ("(math.pi / 2, -np.pi)", (1.5707963267948966, -3.141592653589793)),
    ("[(0, 0.5), (0.75, 1.25)]", [(0, 0.5), (0.75, 1.25)]),
    ("sqrt(2) ** 2", 2.0000000000000004),
    ("np.array([1.0, 2.0]).tolist()", None),
])
def test_the_evaluator_computes_literals_arithmetic_and_math_only(source, value):
    import ast

    node = ast.parse(source, mode="eval").body
    if value is None:
        with pytest.raises(Exception, match="attribute|grader"):
            evaluate(node, {})
    else:
        assert evaluate(node, {}) == value


@pytest.mark.parametrize("source", [
    "r1 = 10 ** 10 ** 10", "r1 = 9 ** 999999", "r1 = [1] * 10 ** 9", "r1 = 'a' * 10 ** 9",
    "r1 = ().__class__.__base__.__subclasses__()", "r1 = getattr(math, 'sqrt')(2)",
    "r1 = (lambda: 1)()", "r1 = [x for x in range(10)]", "r1 = __import__('os')",
    "r1 = np.load('x.npy')", "r1 = " + "(" * 500 + "1" + ")" * 500,
    "r1 = " + " + ".join(["1"] * 20000),
])
def test_the_evaluator_refuses_what_would_run_code_or_take_forever(source):
    try:
        found = answers_in_source(source)
    except UnreadableError:  # not even parsed (Python's own limits): the whole cell
        return
    assert found["r1"].status == "unreadable", found


def test_a_huge_or_deep_notebook_is_a_problem_not_a_crash():
    for raw in (b"[" * 100000, b"\xff\xfe", b'{"cells": 3}', b'{"nbformat": 3, "cells": []}',
                b" " * (65 * 2**20)):
        with pytest.raises(Exception) as caught:
            read_notebook(raw)
        assert type(caught.value).__name__ == "NotebookError"


def test_an_answer_changed_in_part_or_by_a_statement_is_unreadable():
    found = answers_in_source("q_max = [1, 2]\nq_max[0] = 5\nfor T in range(3): pass\n"
                              "import math as R1")
    assert {n: a.status for n, a in found.items()} == {
        "q_max": "unreadable", "T": "unreadable", "R1": "unreadable"}


def test_answers_may_use_the_answers_before_them_and_unpack():
    found = answers_in_source("R1 = 1 + 0.5 + 0.25\nr1, T = R1 - 1.5, ...\nq_max: tuple = (1, 2)")
    assert found["R1"].value == 1.75 and found["r1"].value == 0.25
    assert found["T"].status == "missing" and found["q_max"].value == (1, 2)


def test_a_value_the_grader_cannot_compute_comes_from_the_record_of_the_check_cell():
    nb = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_code_cell("T = f()", metadata={"tags": ["answer"]}),
        nbformat.v4.new_code_cell("check(my_exam, T=T)", metadata={"tags": ["check"]}),
    ])
    nb.cells[1].outputs = [nbformat.v4.new_output(
        "display_data", data={"application/vnd.planar3r.answers+json": {"answers": {"T": 1.5}},
                              "text/plain": ""})]
    answers, _ = read_notebook(nbformat.writes(nb).encode())
    assert answers["T"].value == 1.5 and answers["r1"].status == "missing"
