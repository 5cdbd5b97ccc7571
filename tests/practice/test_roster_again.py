"""A class's roster written again (issue 26, "nothing lost at class scale"): late enrolees are
added without touching anyone's exam or answers, and ``--force`` never destroys a notebook with
answers in it -- it keeps it in ``kept/``."""

from __future__ import annotations

from pathlib import Path

from support.command import run

from planar3r.practice.csvsafe import read_dicts


def files(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}


def test_late_enrolees_join_without_force_and_nothing_of_the_others_changes(tmp_path, capsys):
    roster, folder = tmp_path / "class.csv", tmp_path / "class"
    roster.write_text("id\ns001\ns002\n")
    assert run(capsys, "practice", "--roster", str(roster), "--out", str(folder))[0] == 0
    answered = (folder / "s001.ipynb").read_text().replace("r1 = ...", "r1 = 0.3")
    (folder / "s001.ipynb").write_text(answered)
    before = files(folder)
    roster.write_text("id\ns001\ns002\nlate1\nlate2\n")
    code, out, err = run(capsys, "practice", "--roster", str(roster), "--out", str(folder))
    assert code == 0, err
    assert "wrote 2 practice notebooks" in out and "2 already there" in out
    after = files(folder)
    for name in ("s001.ipynb", "s002.ipynb", "secret.txt"):
        assert after[name] == before[name], name
    keys = read_dicts(after["key.csv"].decode())[1]
    old = read_dicts(before["key.csv"].decode())[1]
    assert keys[:2] == old and [k["id"] for k in keys[2:]] == ["late1", "late2"]
    assert len({k["seed"] for k in keys}) == 4
    assert not (folder / "kept").exists()


def test_force_keeps_every_notebook_it_replaces_and_the_old_key(tmp_path, capsys):
    roster, folder = tmp_path / "class.csv", tmp_path / "class"
    roster.write_text("s001\ns002\n")
    assert run(capsys, "practice", "--roster", str(roster), "--out", str(folder))[0] == 0
    answered = (folder / "s001.ipynb").read_text().replace("r1 = ...", "r1 = 0.3")
    (folder / "s001.ipynb").write_text(answered)
    old_key = (folder / "key.csv").read_bytes()
    roster.write_text("s001\nother\n")  # another roster: s002 is not in it
    code, _, err = run(capsys, "practice", "--roster", str(roster), "--out", str(folder))
    assert code == 2 and "'s002'" in err and "--force" in err
    code, out, err = run(capsys, "practice", "--roster", str(roster), "--out", str(folder),
                         "--force")
    assert code == 0, err
    assert "r1 = 0.3" not in (folder / "s001.ipynb").read_text()  # a blank one again ...
    kept = {p.name.split("-", 1)[1]: p.read_bytes() for p in (folder / "kept").iterdir()}
    assert kept["s001.ipynb"] == answered.encode()  # ... and the answers kept
    assert kept["key.csv"] == old_key
    assert [k["id"] for k in read_dicts((folder / "key.csv").read_text())[1]] == ["s001",
                                                                                "other"]
    # a student's own notebook (--seed) replaced by --force: kept too
    code, _, _ = run(capsys, "practice", "--seed", "5", "--out", str(tmp_path / "me"))
    mine = tmp_path / "me" / "practice-5.ipynb"
    mine.write_text(mine.read_text().replace("r1 = ...", "r1 = 0.4"))
    assert run(capsys, "practice", "--seed", "5", "--out", str(tmp_path / "me"))[0] == 2
    assert run(capsys, "practice", "--seed", "5", "--out", str(tmp_path / "me"),
               "--force")[0] == 0
    assert [p.read_text().count("r1 = 0.4") for p in (tmp_path / "me" / "kept").iterdir()] == [1]
