"""A class through a real Jupyter server's contents API (the one a hub proxies to each student's
server): hand-out (resumed, late enrolees, a notebook with answers never replaced), collect (as
bytes, never run: a notebook holding code that would leave a trace; saved times against the due
time; a student without a server is missing, their earlier copy kept), grade, return.

The hub's part (starting and stopping servers, the users) is tested on a real hub in
``tests/hub/``; here every student's server is a folder of one ``jupyter server``
(:mod:`support.one_server`).
"""

from __future__ import annotations

import json
import time

import nbformat
import pytest
from support import pace
from support.one_server import jupyter_server
from support.practice_truth import NAMES, fill

from planar3r.cli import main
from planar3r.practice.collect import collect, parse_time
from planar3r.practice.csvsafe import read_dicts
from planar3r.practice.handout import SERVER_PATH, hand_out
from planar3r.practice.returning import return_feedback

pytestmark = pytest.mark.slow


def run(*args: str) -> int:
    try:
        return main(list(args))
    except SystemExit as stop:
        return stop.code


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    root = tmp_path_factory.mktemp("homes")
    with jupyter_server(root) as one:
        yield one


@pytest.fixture(scope="module")
def course(server, tmp_path_factory):
    """A class of three handed out, then a late enrolee; one student answers in between."""
    base = tmp_path_factory.mktemp("course")
    roster = base / "class.csv"
    roster.write_text("id,hub_user\ns001,ada\ns002,alan\ns003,grace\n")
    folder = base / "class"
    assert run("practice", "--roster", str(roster), "--out", str(folder)) == 0
    first = hand_out(server, folder)
    again = hand_out(server, folder)
    # ada answers every question, saving through her server
    keys = {r["id"]: r for r in read_dicts((folder / "key.csv").read_text())[1]}
    ada = server.home("ada") / SERVER_PATH
    nb = nbformat.read(ada, as_version=4)
    fill(nb, {n: json.loads(keys["s001"][n]) for n in NAMES})
    nbformat.write(nb, ada)
    answered = ada.read_bytes()
    # a late enrolee
    roster.write_text("id,hub_user\ns001,ada\ns002,alan\ns003,grace\ns004,barbara\n")
    assert run("practice", "--roster", str(roster), "--out", str(folder)) == 0
    late = hand_out(server, folder)
    return folder, keys, first, again, late, answered


def test_each_student_gets_their_own_notebook_in_their_server_readable_and_writable(
        course, server):
    folder, _, first, again, _, _ = course
    assert [(h.id, h.hub_user, h.status) for h in first] == [
        ("s001", "ada", "handed out"), ("s002", "alan", "handed out"),
        ("s003", "grace", "handed out")]
    assert {h.status for h in again} == {"there already"}
    for student, user in (("s002", "alan"), ("s003", "grace")):
        path = server.home(user) / SERVER_PATH
        assert path.read_bytes() == (folder / f"{student}.ipynb").read_bytes()
        assert path.stat().st_mode & 0o600 == 0o600  # its owner (the server's user) reads, writes
        nb = nbformat.read(path, as_version=4)
        assert nb.metadata["planar3r"]["practice"] == {"student": student}
    with server.seat("alan") as contents:
        assert contents.get(SERVER_PATH)["writable"] is True
    log = read_dicts((folder / "handed-out.csv").read_text())[1]
    assert [r["status"] for r in log][-1] in ("handed out", "there already")


def test_a_late_enrolee_is_handed_out_and_nobody_elses_notebook_is_touched(course, server):
    folder, _, _, _, late, answered = course
    assert {h.id: h.status for h in late} == {
        "s001": "left as it was", "s002": "there already", "s003": "there already",
        "s004": "handed out"}
    assert (server.home("ada") / SERVER_PATH).read_bytes() == answered  # answers kept
    assert (server.home("barbara") / SERVER_PATH).read_bytes() == \
        (folder / "s004.ipynb").read_bytes()


@pytest.fixture(scope="module")
def collected(course, server, tmp_path_factory):
    """grace's notebook holds code that would leave a trace if it ran; barbara has no server;
    alan saves after the due time, set to grace's last save (ada's is before)."""
    folder, keys, *_ = course
    marker = tmp_path_factory.mktemp("trace") / "pwned.txt"
    grace = server.home("grace") / SERVER_PATH
    nb = nbformat.read(grace, as_version=4)
    fill(nb, {n: json.loads(keys["s003"][n]) for n in NAMES})
    for cell in nb.cells:
        if "answer" in cell.metadata.get("tags", []):
            cell.source = f"import os; os.system('touch {marker}')\n" + cell.source
            break
    nb.cells.insert(0, nbformat.v4.new_code_cell(f"open({str(marker)!r}, 'w').write('ran')"))
    nbformat.write(nb, grace)
    with server.seat("grace") as contents:  # saved after ada's: the due time
        due = parse_time(contents.get(SERVER_PATH)["last_modified"])
    alan = server.home("alan") / SERVER_PATH
    deadline = time.monotonic() + pace.seconds(30)
    while True:  # saved strictly after the due time, as the server tells it
        nb = nbformat.read(alan, as_version=4)
        fill(nb, {"r1": 0.1})
        with server.seat("alan") as contents:
            contents.write_bytes(SERVER_PATH, nbformat.writes(nb).encode())
            if parse_time(contents.get(SERVER_PATH)["last_modified"]) > due:
                break
        assert time.monotonic() < deadline
    # an earlier collected copy of barbara's, then she has no server
    (folder / "s004.ipynb").write_text((folder / "s004.ipynb").read_text())
    before = (folder / "s004.ipynb").read_bytes()
    server.absent.add("barbara")
    rows = collect(server, folder, due=due)
    return folder, rows, marker, before, due


def test_collect_copies_each_notebook_back_as_data_with_its_saved_time_and_lateness(
        collected, server):
    folder, rows, marker, before, due = collected
    by_id = {r.id: r for r in rows}
    assert [by_id[s].status for s in ("s001", "s002", "s003", "s004")] == \
        ["collected", "collected", "collected", "missing"]
    for student, user in (("s001", "ada"), ("s002", "alan"), ("s003", "grace")):
        assert (folder / f"{student}.ipynb").read_bytes() == \
            (server.home(user) / SERVER_PATH).read_bytes()
    assert by_id["s001"].late == "no" and by_id["s002"].late == "yes"
    assert parse_time(by_id["s002"].saved) > due
    assert "no hub user 'barbara'" in by_id["s004"].problem and "kept" in by_id["s004"].problem
    assert (folder / "s004.ipynb").read_bytes() == before
    kept = sorted(p.name for p in (folder / "kept").iterdir())
    assert any(k.endswith("-s001.ipynb") for k in kept)  # the blank it replaced, kept
    assert not marker.exists()
    table = {r["id"]: r for r in read_dicts((folder / "collected.csv").read_text())[1]}
    assert table["s002"]["late"] == "yes" and table["s004"]["status"] == "missing"


def test_graded_then_returned_each_feedback_file_lands_in_its_students_server(
        collected, server):
    folder, _, marker, _, _ = collected
    assert run("practice", "grade", str(folder)) == 0
    assert not marker.exists()  # grading never runs it either
    grades = {r["id"]: r for r in read_dicts((folder / "grades.csv").read_text())[1]}
    assert grades["s001"]["score"] == "8" and grades["s002"]["late"] == "yes"
    summary = (folder / "grades.md").read_text()
    assert "Late (1, saved after the due time): s002" in summary
    server.absent.discard("barbara")
    returned = return_feedback(server, folder)
    assert {r.status for r in returned} == {"returned"}
    for student, user in (("s001", "ada"), ("s004", "barbara")):
        landed = server.home(user) / "planar3r-practice-feedback.md"
        assert landed.read_bytes() == (folder / "feedback" / f"{student}.md").read_bytes()
    assert "8 of 8" in (server.home("ada") / "planar3r-practice-feedback.md").read_text()
    # only their own: no other student's id in it
    text = (server.home("alan") / "planar3r-practice-feedback.md").read_text()
    assert "s002" in text and not any(s in text for s in ("s001", "s003", "s004"))


def test_a_folder_or_another_file_at_the_path_is_never_replaced(course, server, tmp_path):
    folder = course[0]
    other = server.home("alan") / "elsewhere.ipynb"
    other.write_text('{"cells": [], "metadata": {}, "nbformat": 4, "nbformat_minor": 5}')
    rows = hand_out(server, folder, path="elsewhere.ipynb")
    assert {r.id: r.status for r in rows}["s002"] == "left as it was"
    assert "cells" in other.read_text() and "planar3r" not in other.read_text()
    (server.home("ada") / "afolder.ipynb").mkdir()
    rows = hand_out(server, folder, path="afolder.ipynb")
    assert {r.id: r.status for r in rows}["s001"] == "left as it was"
    rows = hand_out(server, folder, path="deep/er/nb.ipynb")
    assert (server.home("grace") / "deep" / "er" / "nb.ipynb").exists()
    assert {r.status for r in rows} == {"handed out"}


def test_the_hub_commands_refuse_bad_input_in_one_line(tmp_path, capsys, monkeypatch):
    folder = tmp_path / "class"
    (tmp_path / "r.csv").write_text("s001\n")
    assert run("practice", "--roster", str(tmp_path / "r.csv"), "--out", str(folder)) == 0
    capsys.readouterr()
    monkeypatch.delenv("JUPYTERHUB_API_TOKEN", raising=False)
    for args, words in (
            (["hand-out", str(folder), "--hub", "http://127.0.0.1:9"], "JUPYTERHUB_API_TOKEN"),
            (["collect", str(tmp_path), "--hub", "http://127.0.0.1:9"], "key.csv not found"),
            (["collect", str(folder), "--hub", "x", "--due", "soon"], "--due"),
    ):
        assert run("practice", *args) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and words in err[0], err
    monkeypatch.setenv("JUPYTERHUB_API_TOKEN", "t")
    for args, words in (
            (["return", str(folder), "--hub", "ftp://x"], "--hub"),
            (["hand-out", str(folder), "--hub", "http://127.0.0.1:9"], "cannot connect"),
            (["hand-out", str(folder), "--hub", "http://127.0.0.1:9", "--path", "../x"],
             "--path"),
    ):
        assert run("practice", *args) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and words in err[0], err
