"""Grades an instructor can stand behind, into the LMS: a roster read from a Canvas or Moodle
export as it is; a re-grade keeps the old grades and the instructor's own columns; ``practice
export`` writes Canvas's gradebook CSV and Moodle's grade import CSV with the points of every
answer, the total and the percentage -- computed here again from the points given."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import nbformat
from support.command import run
from support.practice_truth import NAMES, fill

from planar3r.practice.csvsafe import csv_text, read_dicts

CANVAS_EXPORT = """\
Student,ID,SIS User ID,SIS Login ID,Section,Notes,Quiz 1 (48213),Assignments Current Score,\
Current Score,Final Score
,,,,,,Manual Posting,,,
    Points Possible,,,,,(read only),10.00,(read only),(read only),(read only)
"Okafor, Ada",3011,S1001,ada.okafor,Robotics I,,8.50,79.6,79.6,79.6
"Ng, Bo",3012,S1002,bo.ng,Robotics I,,,61.1,61.1,61.1
"Student, Test",3099,,b3c1d2,Robotics I,,,,,
"""

MOODLE_EXPORT = """\
First name,Last name,ID number,Institution,Department,Email address,\
"Assignment: Lab 1 (Real)","Last downloaded from this course"
Ada,Okafor,S1001,Uni,Engineering,ada.okafor@uni.example,8.00,1700000000
Bo,Ng,S1002,Uni,Engineering,bo.ng@uni.example,-,1700000000
"""


def rows_of(path: Path) -> list[list[str]]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.reader(f))


def class_from(tmp_path: Path, capsys, export: str) -> tuple[Path, dict[str, dict]]:
    roster = tmp_path / "export.csv"
    roster.write_text(export)
    folder = tmp_path / "class"
    code, _, err = run(capsys, "practice", "--roster", str(roster), "--out", str(folder))
    assert code == 0, err
    return folder, {r["id"]: r for r in read_dicts((folder / "key.csv").read_text())[1]}


def hand_in(folder: Path, student: str, answers: dict) -> None:
    path = folder / f"{student}.ipynb"
    nb = nbformat.read(path, as_version=4)
    fill(nb, answers)
    nbformat.write(nb, path)


def test_a_canvas_export_is_a_roster_as_it_is(tmp_path, capsys):
    folder, keys = class_from(tmp_path, capsys, CANVAS_EXPORT)
    assert list(keys) == ["ada.okafor", "bo.ng"]  # SIS Login IDs; no points row, no test student
    roster = {r["id"]: r for r in read_dicts((folder / "roster.csv").read_text())[1]}
    assert roster["ada.okafor"]["name"] == "Okafor, Ada"
    assert (roster["ada.okafor"]["canvas_id"], roster["ada.okafor"]["sis_user_id"],
            roster["ada.okafor"]["section"]) == ("3011", "S1001", "Robotics I")
    # another column as the ids
    other = tmp_path / "other"
    code, _, err = run(capsys, "practice", "--roster", str(tmp_path / "export.csv"), "--out",
                       str(other), "--id-column", "SIS User ID")
    assert code == 0, err
    assert [r["id"] for r in read_dicts((other / "key.csv").read_text())[1]] == ["S1001",
                                                                                   "S1002"]
    code, _, err = run(capsys, "practice", "--roster", str(tmp_path / "export.csv"), "--out",
                       str(tmp_path / "x"), "--id-column", "Matricola")
    assert code == 2 and "no column 'Matricola'" in err


def test_a_regrade_keeps_the_old_grades_and_the_instructors_columns_and_exports_to_canvas(
        tmp_path, capsys):
    folder, keys = class_from(tmp_path, capsys, CANVAS_EXPORT)
    right = {n: json.loads(keys["ada.okafor"][n]) for n in NAMES}
    blank = (folder / "ada.okafor.ipynb").read_bytes()
    hand_in(folder, "ada.okafor", {**right, "T": right["T"] * 1.5})  # all right but T
    (folder / "bo.ng.ipynb").unlink()  # bo hands nothing in
    assert run(capsys, "practice", "grade", str(folder))[0] == 0
    first = (folder / "grades.csv").read_text()
    header, rows = read_dicts(first)
    assert header[-4:] == ["H_expression", "profiles", "uniqueness", "override"]
    # the instructor's points for the explanation of H, a total for bo, a note of their own
    for row in rows:
        row["H_expression"] = {"ada.okafor": "2", "bo.ng": ""}[row["id"]]
        row["override"] = {"ada.okafor": "", "bo.ng": "1.5"}[row["id"]]
        row["notes"] = "=1+1 seen in class" if row["id"] == "ada.okafor" else ""
    edited = csv_text([*header, "notes"], ([r[c] for c in [*header, "notes"]] for r in rows))
    (folder / "grades.csv").write_text(edited)
    (folder / "ada.okafor.ipynb").write_bytes(blank)
    hand_in(folder, "ada.okafor", right)  # she fixed T: the re-grade sees it
    assert run(capsys, "practice", "grade", str(folder))[0] == 0
    header, rows = read_dicts((folder / "grades.csv").read_text())
    by_id = {r["id"]: r for r in rows}
    assert by_id["ada.okafor"]["score"] == "8"
    assert (by_id["ada.okafor"]["H_expression"], by_id["bo.ng"]["override"],
            by_id["ada.okafor"]["notes"]) == ("2", "1.5", "=1+1 seen in class")
    kept = [p for p in (folder / "kept").iterdir() if p.name.endswith("-grades.csv")]
    assert [p.read_text() for p in kept] == [edited]  # the grades before, kept whole
    feedback = (folder / "feedback" / "ada.okafor.md").read_text()
    assert "8 of 8" in feedback and "H\\_expression 2" in feedback

    code, out, err = run(capsys, "practice", "export", str(folder), "--lms", "canvas",
                         "--points", "r1=2,H_expression=3", "--assignment", "Practice 1")
    assert code == 0, err
    table = rows_of(folder / "canvas.csv")
    assert table[0][:6] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section",
                            "Practice 1"]
    assert table[1][0] == "    Points Possible"
    possible = 2 + (len(NAMES) - 1) * 1 + 3  # r1 is worth 2, the others 1, H's explanation 3
    assert float(table[1][5]) == possible
    assert set(table[1][6:]) == {"(read only)"}
    ada, bo = ({row[3]: row for row in table[2:]}[k] for k in ("ada.okafor", "bo.ng"))
    assert ada[:5] == ["Okafor, Ada", "3011", "S1001", "ada.okafor", "Robotics I"]
    assert float(ada[5]) == 2 + 7 + 2  # every answer right, and 2 of 3 for H's explanation
    assert float(bo[5]) == 1.5  # the override
    columns = dict(zip(table[0], ada, strict=True))
    assert float(columns["Practice 1: r1 Current Points"]) == 2
    assert float(columns["Practice 1: H_expression Current Points"]) == 2
    assert abs(float(columns["Practice 1 Current Score"]) - 100 * 11 / possible) < 1e-3
    # the points an instructor gave with no points possible: refused, saying which
    code, _, err = run(capsys, "practice", "export", str(folder), "--lms", "canvas")
    assert code == 2 and "H_expression" in err and "--points" in err


def test_a_moodle_export_is_a_roster_and_its_grades_go_back_keyed_by_email(tmp_path, capsys):
    folder, keys = class_from(tmp_path, capsys, MOODLE_EXPORT)
    assert list(keys) == ["ada.okafor@uni.example", "bo.ng@uni.example"]
    student = "ada.okafor@uni.example"
    hand_in(folder, student, {n: json.loads(keys[student][n]) for n in ("r1", "R1", "T")})
    assert run(capsys, "practice", "grade", str(folder))[0] == 0
    code, _, err = run(capsys, "practice", "export", str(folder), "--lms", "moodle",
                       "--points", "T=5")
    assert code == 0, err
    reader = csv.DictReader(io.StringIO((folder / "moodle.csv").read_text()))
    rows = {r["Email address"]: r for r in reader}
    assert reader.fieldnames[:4] == ["First name", "Last name", "ID number", "Email address"]
    ada = rows[student]
    assert (ada["First name"], ada["Last name"], ada["ID number"]) == ("Ada", "Okafor", "S1001")
    assert float(ada["Practice exam"]) == 1 + 1 + 5
    assert float(ada["Practice exam: T"]) == 5 and float(ada["Practice exam: r1"]) == 1
    assert abs(float(ada["Practice exam (%)"]) - 100 * 7 / (len(NAMES) - 1 + 5)) < 1e-3
    assert float(rows["bo.ng@uni.example"]["Practice exam"]) == 0
