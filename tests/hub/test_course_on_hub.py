"""A course on a real JupyterHub (``tests/support/hub.py``: the recipe of ``deploy/``, the
local-process spawner, 10 students), end to end with the commands an instructor runs and the
instructor role's token only: hand out to the class; a student logs in through the hub's form in
Chromium, opens their notebook, answers, runs its check cells and saves; collect (one student's
server stopped first; one notebook holding code that would leave a trace if it ran: it never
does); grade; return (the feedback file appears in each student's server); export (Canvas's and
Moodle's files checked against their layouts).
"""

from __future__ import annotations

import csv
import datetime
import json
import os
import subprocess
import sys

import nbformat
import pytest
from support import pace
from support.browser import PageWatch, assert_no_errors_on_page, wait_kernel_idle
from support.practice_truth import NAMES

from planar3r.practice.csvsafe import read_dicts

pytestmark = [pytest.mark.hub, pytest.mark.slow]

#: Where the notebooks go in each home (the commands' default).
NOTEBOOK = "planar3r-practice.ipynb"


def planar3r(hub, *args: str) -> subprocess.CompletedProcess:
    """The command line, as the instructor runs it: their token in JUPYTERHUB_API_TOKEN."""
    env = {**os.environ, "JUPYTERHUB_API_TOKEN": hub.instructor_token}
    return subprocess.run([sys.executable, "-m", "planar3r", *args], capture_output=True,
                          text=True, env=env, timeout=pace.seconds(600))


def running(hub, name: str) -> bool:
    return hub.server_model(name) is not None


#: The students this module's scenario singles out (the recipe's tests use s01..s04): one who
#: answers in Chromium, one whose server is stopped before collect, one whose notebook holds
#: code, and those whose servers are stopped before the hand-out.
STUDENT, STOPPED, HOSTILE, OFF = "s05", "s06", "s07", ("s09", "s10")


@pytest.fixture(scope="module")
def course(hub, tmp_path_factory):
    """The class handed out: the roster names each id's hub user; most servers run, two are
    stopped (hand-out starts those and stops them again)."""
    base = tmp_path_factory.mktemp("course")
    roster = base / "class.csv"
    roster.write_text("id,hub_user\n" + "".join(f"id-{name},{name}\n" for name in hub.students))
    folder = base / "class"
    made = planar3r(hub, "practice", "--roster", str(roster), "--out", str(folder))
    assert made.returncode == 0, made.stderr
    up = [name for name in hub.students if name not in OFF]
    hub.start_servers(up)
    hub.stop_servers(list(OFF))
    handed = planar3r(hub, "practice", "hand-out", str(folder), "--hub", hub.url, "--jobs", "5")
    due = datetime.datetime.now(datetime.timezone.utc)
    return folder, handed, up, due


def test_hand_out_puts_each_students_notebook_in_their_server_and_stops_what_it_started(
        hub, course):
    folder, handed, up, _ = course
    assert handed.returncode == 0, handed.stderr
    assert f"{len(hub.students)} handed out" in handed.stdout
    for name in hub.students:
        path = hub.home(name) / NOTEBOOK
        assert path.read_bytes() == (folder / f"id-{name}.ipynb").read_bytes(), name
        assert running(hub, name) == (name in up), name  # started for it, stopped again
    log = {r["id"]: r for r in read_dicts((folder / "handed-out.csv").read_text())[1]}
    assert {r["status"] for r in log.values()} == {"handed out"}
    again = planar3r(hub, "practice", "hand-out", str(folder), "--hub", hub.url)
    assert again.returncode == 0 and f"{len(hub.students)} there already" in again.stdout


def run_cell(page, cell, text: str | None = None) -> None:
    """Select ``cell``, replace its text by ``text`` (if given), run it with Shift+Enter."""
    cell.scroll_into_view_if_needed()
    cell.locator(".cm-content").click()
    if text is not None:
        page.keyboard.press("Control+A")
        page.keyboard.insert_text(text)
    page.keyboard.press("Shift+Enter")
    wait_kernel_idle(page)


@pytest.fixture(scope="module")
def student_page(hub_browser):
    watch = PageWatch(hub_browser)
    yield watch
    watch.close()


@pytest.fixture(scope="module")
def answered(hub, course, student_page):
    """The first student, in Chromium through the hub: answers question 1 (r1 right, R1 not)
    and question 5 (T right), runs their check cells, saves."""
    hub_page = student_page
    folder, *_ = course
    student = STUDENT
    key = {r["id"]: r for r in read_dicts((folder / "key.csv").read_text())[1]}[f"id-{student}"]
    answers = {n: json.loads(key[n]) for n in NAMES}
    nb = nbformat.read(folder / f"id-{student}.ipynb", as_version=4)
    index = {cell.id: k for k, cell in enumerate(nb.cells)}
    page = hub_page.page
    hub.log_in(page, student, f"lab/tree/{NOTEBOOK}")
    panel = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden)")
    panel.wait_for(timeout=pace.ms(120_000))
    wait_kernel_idle(page)
    cells = panel.locator(".jp-Notebook .jp-Cell")
    run_cell(page, cells.nth(index["setup"]))
    run_cell(page, cells.nth(index["answer-1"]),
             f"r1 = {answers['r1']!r}\nR1 = {answers['R1'] * 1.1!r}")
    run_cell(page, cells.nth(index["check-1"]))
    cells.nth(index["check-1"]).locator(".jp-OutputArea-output").filter(
        has_text="✓ r1").wait_for()
    run_cell(page, cells.nth(index["answer-5"]), f"T = {answers['T']!r}\nq_goal = ...")
    run_cell(page, cells.nth(index["check-5"]))
    cells.nth(index["check-5"]).locator(".jp-OutputArea-output").filter(
        has_text="✓ T").wait_for()
    page.keyboard.press("Control+s")
    page.locator(".jp-mod-dirty").first.wait_for(state="detached", timeout=pace.ms(30_000))
    assert_no_errors_on_page(hub_page, panel)
    saved = nbformat.read(hub.home(student) / NOTEBOOK, as_version=4)
    assert any("✓ T" in "".join(o.get("text", "") for o in c.get("outputs", []))
               for c in saved.cells if c.cell_type == "code")
    return student


@pytest.fixture(scope="module")
def collected(hub, course, answered, tmp_path_factory):
    """The second student's server stopped; the third student's notebook holding code that
    would leave a trace if it ran; then collect, with the due time set before the first
    student saved."""
    folder, _, _, due = course
    stopped, hostile = STOPPED, HOSTILE
    marker = tmp_path_factory.mktemp("trace") / "ran.txt"
    path = hub.home(hostile) / NOTEBOOK
    nb = nbformat.read(path, as_version=4)
    answers = [cell for cell in nb.cells if "answer" in cell.metadata.get("tags", [])]
    answers[0].source = (f"r1 = __import__('os').system('touch {marker}')\n"
                         f"R1 = open({str(marker)!r}, 'w').write('ran')")
    answers[1].source = f"import os\nos.system('touch {marker}')\nsecondary = [(0, 1)]"
    nb.cells.insert(0, nbformat.v4.new_code_cell(f"open({str(marker)!r}, 'w').write('ran')"))
    nbformat.write(nb, path)
    hub.stop_servers([stopped])
    result = planar3r(hub, "practice", "collect", str(folder), "--hub", hub.url, "--due",
                      due.isoformat(), "--jobs", "5")
    return folder, result, stopped, hostile, marker


def test_collect_copies_every_notebook_back_as_data_even_from_a_stopped_server(
        hub, collected, answered):
    folder, result, stopped, hostile, marker = collected
    assert result.returncode == 0, result.stderr
    for name in hub.students:
        assert (folder / f"id-{name}.ipynb").read_bytes() == \
            (hub.home(name) / NOTEBOOK).read_bytes(), name
    assert not running(hub, stopped)  # started for the copy, stopped again
    assert not marker.exists()  # the hostile notebook was never run
    rows = {r["id"]: r for r in read_dicts((folder / "collected.csv").read_text())[1]}
    assert {r["status"] for r in rows.values()} == {"collected"}
    assert rows[f"id-{answered}"]["late"] == "yes"  # saved after the due time
    assert rows[f"id-{stopped}"]["late"] == "no"
    assert f"late (2): id-{answered}, id-{hostile}" in result.stdout  # hostile: edited after


@pytest.fixture(scope="module")
def graded(hub, collected):
    folder, *_ = collected
    result = planar3r(hub, "practice", "grade", str(folder))
    assert result.returncode == 0, result.stderr
    return folder


def test_grade_then_return_puts_each_feedback_file_into_its_students_server(
        hub, graded, answered, collected):
    folder = graded
    marker = collected[4]
    grades = {r["id"]: r for r in read_dicts((folder / "grades.csv").read_text())[1]}
    first = grades[f"id-{answered}"]
    assert (first["r1"], first["R1"], first["T"], first["score"]) == \
        ("right", "wrong", "right", "2")
    hostile = grades[f"id-{HOSTILE}"]
    assert (hostile["r1"], hostile["R1"]) == ("unreadable", "unreadable"), hostile
    assert "calls" in hostile["problem"] and not marker.exists()
    returned = planar3r(hub, "practice", "return", str(folder), "--hub", hub.url, "--jobs", "5")
    assert returned.returncode == 0, returned.stderr
    for name in hub.students:
        landed = hub.home(name) / "planar3r-practice-feedback.md"
        assert landed.read_bytes() == (folder / "feedback" / f"id-{name}.md").read_bytes()
    assert "2 of 8" in (hub.home(answered) / "planar3r-practice-feedback.md").read_text()


def test_export_writes_canvas_and_moodle_files_in_their_layouts(hub, graded, answered):
    folder = graded
    for lms in ("canvas", "moodle"):
        result = planar3r(hub, "practice", "export", str(folder), "--lms", lms,
                          "--assignment", "Practice 1")
        assert result.returncode == 0, result.stderr
    with open(folder / "canvas.csv", newline="") as f:
        canvas = list(csv.reader(f))
    assert canvas[0][:6] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section",
                             "Practice 1"]
    assert canvas[1][0] == "    Points Possible" and float(canvas[1][5]) == len(NAMES)
    totals = {row[3]: float(row[5]) for row in canvas[2:]}
    assert totals[f"id-{answered}"] == 2 and len(totals) == len(hub.students)
    with open(folder / "moodle.csv", newline="") as f:
        moodle = list(csv.DictReader(f))
    assert {r["Username"]: float(r["Practice 1"]) for r in moodle}[f"id-{answered}"] == 2
    assert float({r["Username"]: r for r in moodle}[f"id-{answered}"]["Practice 1 (%)"]) == 25
