"""``planar3r practice`` run as a user runs it (``python -m planar3r`` in a subprocess): the key
as JSON and as the worked solution, a roster's notebooks and key.csv, and bad input."""

from __future__ import annotations

import csv
import hashlib
import hmac
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
from support import pace
from support.practice_truth import NAMES

from planar3r.exam.variant import draw_variant
from planar3r.practice import roster_seeds, student_seed


def run(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "planar3r", *args], capture_output=True,
                          text=True, timeout=pace.seconds(300), env=env)


def ok(*args: str, env: dict | None = None) -> str:
    result = run(*args, env=env)
    assert result.returncode == 0, result.stderr
    return result.stdout


# --- one seed -------------------------------------------------------------------------------


def test_key_prints_every_answer_as_json_in_the_issues_shape():
    key = json.loads(ok("practice", "--seed", "2027", "--key"))
    assert list(key) == list(NAMES)
    for name in ("r1", "R1", "H_max", "T"):
        assert isinstance(key[name], float) and math.isfinite(key[name])
    assert all(len(piece) == 2 for piece in key["secondary"])
    assert sorted(map(tuple, key["singular"])) == [(0, 0), (0, 180), (180, 0), (180, 180)]
    assert len(key["q_max"]) == 2 and len(key["q_goal"]) == 3


def test_key_markdown_is_the_worked_solution_that_solve_prints_for_the_same_data():
    data = json.loads(ok("variant", "--seed", "2027", "--json"))["data"]
    options = []
    for option, field in (("--lengths", "lengths_m"), ("--start", "start"), ("--goal", "goal"),
                          ("--vmax", "vmax_deg_s"), ("--amax", "amax_deg_s2")):
        options += [option, *(repr(float(v)) for v in data[field])]
    solution = ok("solve", *options)
    assert ok("practice", "--seed", "2027", "--key", "--markdown") == solution
    assert solution.startswith("# Solution")


def test_out_writes_practice_n_and_keeps_a_students_answers_unless_forced(tmp_path):
    folder = tmp_path / "new" / "folder"
    assert ok("practice", "--seed", "5", "--out", str(folder)) == \
        f"wrote {folder / 'practice-5.ipynb'}\n"
    path = folder / "practice-5.ipynb"
    path.write_text(path.read_text().replace("r1 = ...", "r1 = 0.3"))
    again = run("practice", "--seed", "5", "--out", str(folder))
    assert again.returncode == 2 and "--force" in again.stderr
    assert "r1 = 0.3" in path.read_text()
    ok("practice", "--seed", "5", "--out", str(folder), "--force")
    assert "r1 = 0.3" not in path.read_text()


# --- a roster -------------------------------------------------------------------------------

ROSTER = "student_id,name\ns001,Ada\nada.lovelace@uni.example,Ada L.\nS-003,Alan\n  tb_4 ,Tim\n\n"
IDS = ["s001", "ada.lovelace@uni.example", "S-003", "tb_4"]


@pytest.fixture(scope="module")
def roster(tmp_path_factory):
    base = tmp_path_factory.mktemp("roster")
    path = base / "class.csv"
    path.write_text(ROSTER)
    out = base / "out"
    env = {**os.environ, "PYTHONHASHSEED": "1"}
    stdout = ok("practice", "--roster", str(path), "--out", str(out), env=env)
    return path, out, stdout


def read_key(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_a_roster_gives_one_notebook_per_id_and_the_key_for_the_instructor(roster):
    path, out, stdout = roster
    assert sorted(p.name for p in out.iterdir()) == sorted([f"{i}.ipynb" for i in IDS] +
                                                          ["key.csv", "roster.csv",
                                                           "secret.txt"])
    assert stdout.startswith(f"wrote 4 practice notebooks to {out}, and the key "
                             f"{out / 'key.csv'} (with the class's secret beside it")
    rows = read_key(out / "key.csv")
    assert [r["id"] for r in rows] == IDS and list(rows[0]) == ["id", "seed", *NAMES, "exam"]
    for row in rows[:2]:  # each row: the answers `practice --seed SEED --key` prints
        seed = row["seed"]
        key = json.loads(ok("practice", "--seed", seed, "--key"))
        assert {n: json.loads(row[n]) for n in NAMES} == key
        assert json.loads(row["exam"]) == {
            k: v for k, v in draw_variant(int(seed)).as_dict().items()
            if k in ("lengths_m", "start", "goal", "vmax_deg_s", "amax_deg_s2")}
        nb = nbformat.read(out / f"{row['id']}.ipynb", as_version=4)
        assert nb.metadata["planar3r"]["practice"] == {"student": row["id"]}
        assert nb.cells[0].source.startswith(f"# Practice exam for {row['id']} — ")


def test_a_roster_notebook_holds_no_seed_no_key_command_and_no_secret(roster):
    _, out, _ = roster
    secret = (out / "secret.txt").read_text().strip()
    assert len(secret) >= 32
    for private in ("secret.txt", "key.csv", "roster.csv"):  # the owner's only
        assert (out / private).stat().st_mode & 0o077 == 0, private
    for student in IDS:  # a student receives it: readable by all, not only its owner
        assert (out / f"{student}.ipynb").stat().st_mode & 0o777 == 0o644, student
    for row in read_key(out / "key.csv"):
        text = (out / f"{row['id']}.ipynb").read_text()
        assert row["seed"] not in text and secret not in text
        assert "--key" not in text and "--seed" not in text and "variant " not in text


def test_a_roster_gives_distinct_exams(roster):
    _, out, _ = roster
    statements = {next(c.source for c in nbformat.read(out / f"{i}.ipynb", 4).cells
                       if c.id == "statement").split("\n", 1)[1] for i in IDS}
    assert len(statements) == len(IDS)  # the data differ
    seeds = roster_seeds([f"student{k:03d}" for k in range(300)], secret="5" * 64)
    assert len(set(seeds.values())) == 300
    assert len({draw_variant(s) for s in seeds.values()}) == 300


def test_the_same_id_and_secret_get_the_same_exam_on_any_run_machine_and_roster(roster,
                                                                                 tmp_path):
    _, out, _ = roster
    other = tmp_path / "other.csv"
    other.write_text("tb_4\nnewcomer\ns001\n")  # no header, other order, another id
    env = {**os.environ, "PYTHONHASHSEED": "2"}  # Python's salted hash() would differ
    ok("practice", "--roster", str(other), "--out", str(tmp_path / "out"), "--secret",
       str(out / "secret.txt"), env=env)
    for student in ("tb_4", "s001"):
        assert (tmp_path / "out" / f"{student}.ipynb").read_bytes() == \
            (out / f"{student}.ipynb").read_bytes()
    secret = (out / "secret.txt").read_text().strip()
    assert (tmp_path / "out" / "secret.txt").read_text().strip() == secret
    seeds = {r["id"]: int(r["seed"]) for r in read_key(out / "key.csv")}
    assert seeds == {i: student_seed(i, secret=secret) for i in IDS}
    # the seed is an HMAC of the id under the secret: worked out again with hashlib
    digest = hmac.new(secret.encode(), b"planar3r practice:s001", hashlib.sha256).digest()
    assert seeds["s001"] == int.from_bytes(digest[:8], "big") % 10**12
    # another class, another secret: the same id gets another exam
    ok("practice", "--roster", str(other), "--out", str(tmp_path / "third"))
    third = {r["id"]: int(r["seed"]) for r in read_key(tmp_path / "third" / "key.csv")}
    assert third["s001"] != seeds["s001"]


def test_a_second_roster_into_the_folder_of_a_first_is_refused_and_changes_nothing(tmp_path):
    first, second = tmp_path / "first.csv", tmp_path / "second.csv"
    first.write_text("s001\ns002\n")
    second.write_text("x1\nx2\n")
    out = tmp_path / "class"
    ok("practice", "--roster", str(first), "--out", str(out))
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    one_line_error(run("practice", "--roster", str(second), "--out", str(out)), "--out",
                   "key.csv", "--force")
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    # forced: the key is replaced, the secret kept, so an id in both rosters keeps its exam
    second.write_text("s002\nx1\n")
    ok("practice", "--roster", str(second), "--out", str(out), "--force")
    assert (out / "secret.txt").read_bytes() == before["secret.txt"]
    assert (out / "s002.ipynb").read_bytes() == before["s002.ipynb"]
    assert [r["id"] for r in read_key(out / "key.csv")] == ["s002", "x1"]
    assert not [p for p in out.iterdir() if p.name.startswith(".")]  # no temporary file left


def test_a_large_roster_draws_a_progress_bar_on_a_terminal():
    from io import StringIO

    from planar3r.cli import progress_bar

    class Terminal(StringIO):
        def isatty(self) -> bool:
            return True

    assert progress_bar("writing", 5, Terminal()) is None  # a small class: no bar
    assert progress_bar("writing", 300, StringIO()) is None  # not a terminal: no bar
    stream = Terminal()
    draw = progress_bar("writing", 300, stream)
    for k in range(1, 301):
        draw(k, 300)
    text = stream.getvalue()
    assert text.count("\r") == 300 and text.endswith("] 300/300\n")
    assert "[" + "#" * 15 + "." * 15 + "] 150/300" in text


def test_ids_whose_exams_collide_are_given_new_ones_whatever_the_order():
    def colliding(student: str, attempt: int) -> int:  # every id starts on the same seed
        return 11 + attempt

    seeds = roster_seeds(["c", "a", "b"], seed_of=colliding)
    assert seeds == {"a": 11, "b": 12, "c": 13}
    assert roster_seeds(["b", "c", "a"], seed_of=colliding) == seeds
    with pytest.raises(ValueError, match="secret"):
        roster_seeds(["a"])


# --- bad input ------------------------------------------------------------------------------


def one_line_error(result: subprocess.CompletedProcess, *words: str) -> None:
    assert result.returncode == 2, (result.returncode, result.stderr)
    assert result.stdout == "" and "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("planar3r practice: error: "), lines[0]
    for word in words:
        assert word in lines[0], (word, lines[0])


BAD_ROSTERS = {
    "duplicate id": ("id\ns001\ns002\ns001\n", ["lines 2 and 4", "'s001' appears twice"]),
    "ids differing in case": ("Ada\nada\n", ["differ only in case"]),
    "empty id, a blank line": ("s001\n\ns002\n", ["line 2: empty student id"]),
    "empty id, an empty first cell": ("s001,x\n,Bob\n", ["line 2: empty student id"]),
    "id that is a path": ("s001\n../evil\n", ["line 2", "'../evil'", "file"]),
    "no id": ("student\n\n", ["has no student ids"]),
    "a quoted line break in an id": ('s001\n"s0\n01"\n', ["line 3", "'s0\\n01'"]),
    "a U+2028 in an id": ("s001\ns0\u202801\n", ["line 2", "'s0\\u202801'"]),
    "a trailing line break in a quoted id": ('"s001\n"\n', ["line 2", "'s001\\n'"]),
}


@pytest.mark.parametrize("case", BAD_ROSTERS)
def test_a_bad_roster_is_one_line_saying_what_is_wrong_and_writes_nothing(case, tmp_path):
    text, words = BAD_ROSTERS[case]
    path = tmp_path / "class.csv"
    path.write_text(text)
    one_line_error(run("practice", "--roster", str(path), "--out", str(tmp_path / "out")),
                   "--roster", *words)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("args, words", [
    (["--seed", "abc", "--key"], ["--seed", "non-negative integer", "abc"]),
    (["--seed", "1.5", "--key"], ["--seed", "non-negative integer", "1.5"]),
    (["--seed", "-3", "--key"], ["--seed", "non-negative integer", "-3"]),
    (["--seed", "\u0663", "--key"], ["--seed", "digits 0-9", "\\u0663"]),
    (["--seed", "1_000", "--key"], ["--seed", "digits 0-9", "1_000"]),
    (["--seed", " 7", "--key"], ["--seed", "digits 0-9", "' 7'"]),
    (["--seed", "+7", "--key"], ["--seed", "digits 0-9", "+7"]),
    (["--seed", "9" * 5000, "--key"], ["--seed", "at most 40 digits", "(5000 characters)"]),
    (["--seed", "3", "--out", ""], ["--out", "empty string"]),
    (["--roster", "class.csv", "--out", ""], ["--out", "empty string"]),
    (["--seed", "3", "--key", "--secret", "x"], ["--secret goes with --roster"]),
    (["--seed", "3"], ["--out DIR", "--key"]),
    (["--seed", "3", "--markdown"], ["--markdown goes with --key"]),
    ([], ["--seed", "--roster"]),
    (["--seed", "3", "--roster", "x.csv"], ["not allowed with"]),
    (["--roster", "class.csv", "--key", "--out", "x"], ["--key goes with --seed"]),
    (["--roster", "class.csv"], ["--roster needs --out"]),
    (["--roster", "missing.csv", "--out", "x"], ["--roster", "cannot read", "No such file"]),
])
def test_bad_options_are_one_line_and_exit_status_2(args, words, tmp_path):
    (tmp_path / "class.csv").write_text("s001\n")
    args = [str(tmp_path / a) if a.endswith(".csv") or a == "x" else a for a in args]
    result = run("practice", *args)
    one_line_error(result, *words)
    assert len(result.stderr) < 300  # a 5000-digit value is not echoed in full


@pytest.mark.parametrize("source", [["--seed", "3"], ["--roster", "class.csv"]])
def test_an_unwritable_out_is_one_line_and_exit_status_2(source, tmp_path):
    (tmp_path / "class.csv").write_text("s001\n")
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    source = [str(tmp_path / s) if s.endswith(".csv") else s for s in source]
    one_line_error(run("practice", *source, "--out", str(blocker / "out")), "--out",
                   str(blocker / "out"))
    one_line_error(run("practice", *source, "--out", str(blocker)), "--out", "is a file")


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() == 0,
                    reason="root may write into a read-only folder")
def test_a_read_only_out_is_one_line_and_exit_status_2(tmp_path):
    folder = tmp_path / "read-only"
    folder.mkdir(mode=0o500)
    one_line_error(run("practice", "--seed", "3", "--out", str(folder)), "--out",
                   "permission denied")
