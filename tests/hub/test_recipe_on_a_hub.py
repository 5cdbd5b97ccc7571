"""This repository's ``deploy/`` recipe on a real JupyterHub (``tests/support/hub.py``): the
settings take effect behind the hub, not only in ``make present``.

- A login storm: all the students' servers asked for at once all become ready (the recipe's
  ``http_timeout``/``start_timeout``; JupyterHub's defaults lost one of 20 here).
- The Voila app of notebook 04 under ``/user/NAME/voila/render/...`` shows none of the cells the
  notebook tags ``hide-in-app`` (read from the notebook, not listed here) and every other one;
  a student's own HTML export of it keeps them all (the setting is Voila's exporter's only).
  (The same file in ``jupyter_server_config.d/`` is not read: there, every one is shown.)
- Kernels talk to their server over ipc, their sockets in the recipe's short runtime folder.
- The instructor's token does what the course commands need and nothing more.
- A student logs in through the hub's form in Chromium, lands where the recipe's nbgitpuller
  link sends them (the collection's first notebook in JupyterLab), runs it, and a slider
  moved with the keyboard changes the live ipympl figure through the proxy.
"""

from __future__ import annotations

import json
import re
import stat
import urllib.parse

import nbformat
import pytest
from support import pace
from support.browser import (
    ExplorerView,
    assert_no_errors_on_page,
    lab_run_all,
    wait_kernel_idle,
)
from support.hub import INSTRUCTOR_SCOPES, NOTEBOOKS, request

pytestmark = [pytest.mark.hub, pytest.mark.slow]

APP = "04_minimum_time_trajectory.ipynb"
HIDDEN = "hide-in-app"
#: The longest a kernel's socket path may be (sun_path: 108 bytes with its terminating NUL).
SOCKET_PATH_MAX = 107


@pytest.fixture(scope="module")
def everyone_ready(hub):
    """Every student's server, asked for at once from none running (the group's other tests
    may have left some running); the seconds each took to be ready."""
    hub.stop_servers(hub.students)
    took = hub.start_servers(hub.students)
    print(f"\n{len(took)} servers asked for at once, ready after "
          f"{min(took.values()):.1f}-{max(took.values()):.1f} s ({pace.describe()})")
    return took


def test_a_whole_class_asking_for_its_servers_at_once_gets_every_one(hub, everyone_ready):
    assert sorted(everyone_ready) == sorted(hub.students)
    users = {user["name"]: user for user in hub.call("GET", "users")}
    for name in hub.students:
        assert users[name]["servers"][""]["ready"], f"{name}'s server is not ready"


def visible_text(html: str) -> str:
    """The text a person reads on an HTML page, whitespace collapsed."""
    from bs4 import BeautifulSoup

    soup = BeautifulSoup(html, "html.parser")
    for tag in soup(["script", "style"]):
        tag.decompose()
    return " ".join(soup.get_text(" ").split())


def markdown_sample(source: str) -> str:
    """A stretch of a markdown cell's text as a page shows it: its longest rendered line that
    holds no mathematics (MathJax typesets that in the browser), cut to 60 characters."""
    from nbconvert.filters.markdown_mistune import markdown2html_mistune

    lines = [" ".join(line.split()) for line in
             visible_text(markdown2html_mistune(source)).split("  ")]
    lines = [line for line in re.split(r"(?<=[.:?!])\s+", " ".join(lines))
             if "$" not in line and "\\" not in line]
    return max(lines, key=len)[:60] if lines else ""


def test_the_voila_app_behind_the_hub_shows_no_hide_in_app_cell(hub, everyone_ready):
    student = hub.students[0]
    hub.pull_course(student)
    path = f"voila/render/planar3r/notebooks/{APP}"
    page = request("GET", hub.server_url(student, path), hub.instructor_token,
                   timeout=pace.seconds(180))
    assert page.status == 200, f"HTTP {page.status}: {page.body[-2000:]!r}"
    text = visible_text(page.body.decode())
    assert "Traceback" not in text and "There was an error" not in text, text[-2000:]

    notebook = nbformat.read(NOTEBOOKS / APP, as_version=4)
    hidden = [cell for cell in notebook.cells if HIDDEN in cell.metadata.get("tags", [])]
    shown = [cell for cell in notebook.cells if HIDDEN not in cell.metadata.get("tags", [])]
    assert hidden and shown, "notebook 04 tags some cells hide-in-app and not others"
    samples = [(markdown_sample(cell.source), cell) for cell in notebook.cells
               if cell.cell_type == "markdown"]
    for sample, cell in samples:
        if not sample:
            continue
        if HIDDEN in cell.metadata.get("tags", []):
            assert sample not in text, f"a hide-in-app cell is on the app's page: {sample!r}"
        else:
            assert sample in text, f"a cell of the app is missing from its page: {sample!r}"
    # and no code cell's output of the tagged ones: Voila did not even run them
    rendered = sum("jp-Cell" in classes.split()
                   for classes in re.findall(r'class="([^"]*)"', page.body.decode()))
    assert rendered == len(shown), \
        f"the page holds {rendered} cells, the notebook {len(shown)} not tagged {HIDDEN}"
    print(f"\nthe app's page behind the hub: {len(page.body) / 1e3:.0f} kB, {rendered} cells")

    # Only Voila's exporter leaves them out: a student's own export of the notebook from
    # JupyterLab (File > Save and Export Notebook As > HTML) keeps the worked solution.
    export = request("GET", hub.server_url(student, f"nbconvert/html/planar3r/notebooks/{APP}"),
                     hub.instructor_token, timeout=pace.seconds(180))
    assert export.status == 200, export.body[-2000:]
    exported = visible_text(export.body.decode())
    missing = [sample for sample, cell in samples if sample and sample not in exported]
    assert not missing, f"the HTML export lost cells: {missing}"


def test_kernels_talk_to_their_server_over_ipc_in_a_short_runtime_folder(hub, everyone_ready):
    student = hub.students[1]
    kernels = hub.server_url(student, "api/kernels")
    started = request("POST", kernels, hub.instructor_token, {"name": "python3"})
    assert started.status == 201, started.body
    kernel = started.json()["id"]
    try:
        # a client of our own over the connection file's sockets: the kernel answers there
        hub.kernel_client(student, kernel).stop_channels()
        connection = hub.runtime_dir(student) / f"kernel-{kernel}.json"
        info = json.loads(connection.read_text())
        assert info["transport"] == "ipc", info
        sockets = [f"{info['ip']}-{info[port]}" for port in
                   ("shell_port", "iopub_port", "stdin_port", "control_port", "hb_port")]
        for socket_path in sockets:
            assert len(socket_path.encode()) <= SOCKET_PATH_MAX, socket_path
            assert stat.S_ISSOCK((hub.base / socket_path).stat().st_mode), socket_path
        assert oct(hub.runtime_dir(student).stat().st_mode & 0o777) == "0o700"
    finally:
        request("DELETE", f"{kernels}/{kernel}", hub.instructor_token)


def test_the_instructor_token_can_run_the_course_commands_and_nothing_more(hub, everyone_ready):
    token, student = hub.instructor_token, hub.students[2]
    assert sorted(INSTRUCTOR_SCOPES) == ["access:servers", "list:users", "servers"]
    # what the course commands do: list the users, read a server's state, its contents API
    users = request("GET", hub.api("users"), token)
    assert users.status == 200 and {u["name"] for u in users.json()} >= set(hub.students)
    assert request("GET", hub.api(f"users/{student}"), token).json()["servers"][""]["ready"]
    listing = request("GET", hub.server_url(student, "api/contents"), token)
    assert listing.status == 200, listing.body
    # and what they never do
    assert request("POST", hub.api("users"), token, {"usernames": ["intruder"]}).status == 403
    assert request("DELETE", hub.api(f"users/{student}"), token).status == 403
    assert request("GET", hub.api(f"users/{student}/tokens"), token).status in (403, 404)
    assert request("POST", hub.api(f"users/{student}/tokens"), token, {}).status in (403, 404)
    assert request("PATCH", hub.api(f"users/{student}"), token,
                   {"admin": True}).status == 403
    # the idle culler runs as the recipe's hub service
    services = hub.call("GET", "services")
    assert "idle-culler" in services
    assert any("jupyterhub_idle_culler" in command for command in hub.server_pids().values())


def test_a_student_logs_in_and_moves_a_live_slider_in_jupyterlab(hub, everyone_ready,
                                                                 hub_page):
    student, page = hub.students[3], hub_page.page
    page.set_viewport_size({"width": 1280, "height": 1400})  # room for the whole explorer
    hub.log_in(page, student)
    # the recipe's link: nbgitpuller pulls the course, then JupyterLab opens its first notebook
    first = urllib.parse.quote("planar3r/notebooks/01_workspaces.ipynb")
    page.wait_for_url(re.compile(rf"/user/{student}/lab/tree/{re.escape(first)}"))
    panel = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden)")
    panel.wait_for()
    wait_kernel_idle(page)
    lab_run_all(page, panel)
    slider = "l3 [m]"
    label = page.locator(".widget-slider .widget-label").filter(has_text=slider)
    explorer = ExplorerView(page, panel.locator(".jp-OutputArea-output").filter(
        has=page.locator(".jupyter-matplotlib")).filter(has=label).last)
    explorer.scope.scroll_into_view_if_needed()  # JupyterLab draws only the cells in view
    explorer.wait_shown()
    before_png, before_text = explorer.canvas_png(), explorer.readout_text()
    explorer.press(slider, "ArrowRight", 2)
    explorer.wait_for_change(before_png, before_text)
    assert_no_errors_on_page(hub_page, panel)
