"""Issue 30, items 2, 3 and 5, with its reproducers: every CSV the project writes is safe to open
in a spreadsheet and read back right; names from handed-in files are escaped in ``grades.md``
and on the terminal; a roster's writing interrupted at any write can be run again without
``--force``, losing or changing nothing; the README says what a practice grade certifies.

Run in-process (``planar3r.cli.main``), a spreadsheet's rule as the independent truth: a cell
is a formula when it starts with ``=``, ``+``, ``-`` or ``@`` (or a tab or a carriage return)
and is not a plain number.
"""

from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import nbformat
import pytest
from support.command import run
from support.practice_truth import NAMES, fill

from planar3r.cli import main

ROOT = Path(__file__).resolve().parents[2]

#: The issue's ids that a spreadsheet would evaluate.
FORMULA_IDS = ["+1+1", "-2+3", "@A1", "-A1+B1"]

#: The issue's names of handed-in files (a line break in one of them, escape sequences in
#: another).
HOSTILE_NAMES = ["<img src=x onerror=alert(1)>", "[click](https:evil.example)",
                 "| a | b |\n# injected heading", "\x1b[2J\x1b]0;pwned\x07"]


def is_formula(cell: str) -> bool:
    """A spreadsheet's rule (LibreOffice, Excel, Google Sheets), written out here."""
    if not cell or cell[0] not in "=+-@\t\r":
        return False
    return not re.fullmatch(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", cell)


def raw_cells(path: Path) -> list[str]:
    with open(path, newline="", encoding="utf-8") as f:
        return [cell for row in csv.reader(f) for cell in row]


def answers_of(key_row: dict) -> dict:
    return {n: json.loads(key_row[n]) for n in NAMES}


def test_ids_a_spreadsheet_would_evaluate_are_written_as_text_and_read_back_exactly(
        tmp_path, capsys):
    roster = tmp_path / "class.csv"
    roster.write_text("id\n" + "\n".join(FORMULA_IDS) + "\n")
    folder = tmp_path / "class"
    assert run(capsys, "practice", "--roster", str(roster), "--out", str(folder))[0] == 0
    assert sorted(p.stem for p in folder.glob("*.ipynb")) == sorted(FORMULA_IDS)
    # each handed back with every answer right: the grader finds each id's key row again
    from planar3r.practice.csvsafe import read_dicts

    _, keys = read_dicts((folder / "key.csv").read_text())
    assert [k["id"] for k in keys] == FORMULA_IDS
    for k in keys:
        path = folder / f"{k['id']}.ipynb"
        nb = nbformat.read(path, as_version=4)
        fill(nb, answers_of(k))
        nbformat.write(nb, path)
    code, out, _ = run(capsys, "practice", "grade", str(folder))
    assert code == 0
    for name in ("key.csv", "grades.csv", "roster.csv"):
        cells = raw_cells(folder / name)
        assert not [c for c in cells if is_formula(c)], name
        assert "'+1+1" in cells and "'-A1+B1" in cells, name  # marked as text
    _, grades = read_dicts((folder / "grades.csv").read_text())
    assert {g["id"]: g["score"] for g in grades} == dict.fromkeys(FORMULA_IDS, "8")


def test_an_id_starting_with_equals_is_refused_naming_it(tmp_path, capsys):
    roster = tmp_path / "class.csv"
    roster.write_text("=1+1\n")
    code, out, err = run(capsys, "practice", "--roster", str(roster), "--out",
                         str(tmp_path / "c"))
    assert code == 2 and "'=1+1'" in err and not (tmp_path / "c").exists()


def test_names_of_hostile_handed_in_files_are_escaped_in_grades_md_and_on_the_terminal(
        tmp_path, capsys):
    roster = tmp_path / "class.csv"
    roster.write_text("s001\n")
    folder = tmp_path / "class"
    assert run(capsys, "practice", "--roster", str(roster), "--out", str(folder))[0] == 0
    blank = (folder / "s001.ipynb").read_bytes()
    for name in HOSTILE_NAMES:
        (folder / f"{name}.ipynb").write_bytes(blank)
    # and text from inside a notebook: the student it says it is
    nb = nbformat.reads(blank.decode(), as_version=4)
    nb.metadata["planar3r"]["practice"]["student"] = HOSTILE_NAMES[0] + HOSTILE_NAMES[3]
    fill(nb, {"r1": 0.5})
    nbformat.write(nb, folder / "s001.ipynb")
    code, out, err = run(capsys, "practice", "grade", str(folder))
    assert code == 0
    markdown = (folder / "grades.md").read_text()
    feedback = (folder / "feedback" / "s001.md").read_text()
    for text in (markdown, feedback, out):
        assert "<img" not in text and "](https" not in text and "[click]" not in text
        assert not re.search(r"^\s*#+ injected", text, re.MULTILINE)
        assert not re.search(r"^\s*\| a \| b \|", text, re.MULTILINE)
        assert "\x1b" not in text and "\x07" not in text
    for text in (out, err):
        assert not [ch for ch in text if not ch.isprintable() and ch != "\n"], repr(text)
    # still named, as the characters they are
    assert "onerror" in markdown and "evil" in markdown and "pwned" in markdown
    assert "&lt;img src\\=x onerror\\=alert\\(1\\)&gt;" in markdown
    assert "pwned" in err and "not in the key" in err


def interrupted_at(k: int, monkeypatch):
    """Make the ``k``-th atomic replacement of a file (0 first) stop the run, as Ctrl-C would."""
    import planar3r.practice.files as files

    real = files.os.replace
    calls = [0]

    def replace(src, dst):
        if calls[0] == k:
            calls[0] += 1
            raise KeyboardInterrupt(f"interrupted at write {k}: {dst}")
        calls[0] += 1
        return real(src, dst)

    monkeypatch.setattr(files.os, "replace", replace)
    return calls


def state(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file()}


def test_a_roster_interrupted_at_every_write_runs_again_without_force_changing_nothing(
        tmp_path, capsys, monkeypatch):
    roster = tmp_path / "class.csv"
    roster.write_text("id\ns001\ns002\ns003\n")
    secret = tmp_path / "secret.txt"
    secret.write_text("ab" * 32 + "\n")
    args = ["practice", "--roster", str(roster), "--secret", str(secret), "--out"]
    reference = tmp_path / "reference"
    calls = interrupted_at(-1, monkeypatch)  # counts only
    assert run(capsys, *args, str(reference))[0] == 0
    writes = calls[0]
    assert writes >= 6  # the secret, roster.csv, three notebooks, the key
    monkeypatch.undo()
    for k in range(writes):
        folder = tmp_path / f"cut-{k}"
        interrupted_at(k, monkeypatch)
        with pytest.raises(KeyboardInterrupt):
            main([*args, str(folder)])
        monkeypatch.undo()
        capsys.readouterr()
        before = state(folder)
        assert not [p for p in before if Path(p).name.startswith(".")]  # no temporary file
        code, out, err = run(capsys, *args, str(folder))  # no --force
        assert code == 0, (k, err)
        after = state(folder)
        assert {p: after[p] for p in before} == before, k  # nothing written was changed
        assert after == state(reference), k  # and the class is whole


def test_the_readme_says_what_a_practice_grade_can_and_cannot_certify():
    readme = (ROOT / "README.md").read_text()
    section = readme.split("### Practice exams for a class", 1)[1].split("\n## ", 1)[0]
    section = " ".join(section.split())
    for words in ("cannot certify", "answer_key(my_exam)", "planar3r solve",
                  "not an exam under supervision"):
        assert words in section, words
    assert "reads back" in section and "'" in section  # how a marked cell reads back
